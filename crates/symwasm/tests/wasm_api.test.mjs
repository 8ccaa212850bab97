// The wasm API against the native `sym` CLI, in Node (`node --test`).
//
// Environment (ci.sh sets it):
//   SYMWASM_NODE  the wasm-bindgen `--target nodejs` output folder (symwasm.js)
//   SYM_BIN       the native `sym` binary
//   SYM_ROOT      the repository root (assets/, tests/bad_inputs/)
//   SYM_SHARED    optional: the shared data folder (its paper/*.obj join the samples)
//
// Oracle: for every sample, each wasm export gives the same report as the CLI on the same
// file (numbers equal to 1e-9 relative, the rest exactly; timings ignored); where the CLI
// fails, the wasm throws an Error whose message the CLI's error line ends with.
// Bad inputs: every case throws a JS Error (never a WebAssembly.RuntimeError, i.e. an abort).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { spawnSync } from 'node:child_process';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { join, dirname, basename } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = process.env.SYM_ROOT || join(here, '../../..');
const pkg = process.env.SYMWASM_NODE || join(root, 'target/symwasm/node');
const symBin = process.env.SYM_BIN || join(root, 'target/debug/sym');
const shared = process.env.SYM_SHARED || join(root, '../shared/data');
const require = createRequire(import.meta.url);
const sym = require(join(pkg, 'symwasm.js'));

const FORMAT_OF_EXT = { obj: 'obj', txt: 'txt', xyz: 'txt', geojson: 'geojson', json: 'geojson', wkt: 'wkt', svg: 'svg' };

/** The bundled assets plus the paper's shapes when the shared folder is there. */
function samples() {
  const out = [];
  const add = (dir, filter) => {
    if (!existsSync(dir)) return;
    for (const f of readdirSync(dir).filter(filter).sort()) {
      const format = FORMAT_OF_EXT[f.split('.').pop()];
      if (format) out.push({ name: `${basename(dir)}/${f}`, path: join(dir, f), format });
    }
  };
  add(join(root, 'assets'), (f) => !f.endsWith('.md'));
  add(join(shared, 'paper'), (f) => f.endsWith('.obj'));
  return out;
}

/** Samples whose default symmetrization is not proven fast (the others all are, since the
 * sweep prunes the angles that cannot win: gear24 and arch_window took minutes in the debug
 * CLI before). */
const SYMMETRIZE_SLOW = /^paper\/Great_bell\.obj$/;

function cli(args) {
  const r = spawnSync(symBin, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  if (r.error) throw r.error;
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Keys whose values measure time, not results. */
const isTimeKey = (k) => /(^|_)time(_|$)|_ms$|_s$/.test(k) && k !== 'time_limit_s';

/** Deep comparison: numbers to 1e-9 relative (absolute below 1), timings and `input.path` skipped. */
function compare(got, want, path = '$', diffs = []) {
  if (typeof want === 'number' && typeof got === 'number') {
    // 1e-9 relative, and 1e-9 absolute below 1: wasm's libm (sin, cos, …) differs from the
    // native one in the last bit, which moves round-off-sized values (residuals ~1e-10,
    // deformations ~1e-11 of already symmetric shapes) by more than 1e-9 of themselves.
    // The continuous axis refinement (golden-section search) stops within its own tolerance,
    // so the refined axis and what is measured from it agree to ~1e-7, not to the last bits;
    // node counts are a search statistic that last-bit ties may shift. Objectives, pairs,
    // statuses and per-angle values stay at 1e-9.
    const loose = /^\$\.(axis|quality|mirror_certificate|symmetry_error)/.test(path);
    if (/\.nodes$/.test(path)) return diffs;
    const scale = Math.max(Math.abs(want), Math.abs(got), 1);
    if (!(got === want || Math.abs(got - want) <= (loose ? 1e-6 : 1e-9) * scale)) diffs.push(`${path}: ${got} vs native ${want}`);
  } else if (Array.isArray(want)) {
    if (!Array.isArray(got) || got.length !== want.length) {
      diffs.push(`${path}: length ${got && got.length} vs native ${want.length}`);
    } else want.forEach((w, i) => compare(got[i], w, `${path}[${i}]`, diffs));
  } else if (want && typeof want === 'object') {
    if (!got || typeof got !== 'object') diffs.push(`${path}: ${JSON.stringify(got)} vs native object`);
    else {
      for (const k of Object.keys(want)) {
        if (isTimeKey(k) || (path === '$.input' && k === 'path')) continue;
        compare(got[k], want[k], `${path}.${k}`, diffs);
      }
      for (const k of Object.keys(got)) {
        if (!(k in want) && !(path === '$' && k === 'output')) diffs.push(`${path}.${k}: only in wasm`);
      }
    }
  } else if (got !== want) diffs.push(`${path}: ${JSON.stringify(got)} vs native ${JSON.stringify(want)}`);
  return diffs;
}

/** Runs `fn`, requires a JS Error (not an abort), returns it. */
function mustThrow(fn, what) {
  try {
    fn();
  } catch (e) {
    assert.ok(e instanceof Error, `${what}: threw a non-Error ${e}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: the module aborted (${e.message})`);
    return e;
  }
  assert.fail(`${what}: accepted`);
}

/** Checks a wasm call against a CLI run on the same file. */
function againstCli(name, wasmCall, cliArgs, parse = JSON.parse) {
  const native = cli(cliArgs);
  if (native.code === 0) {
    let got;
    try {
      got = wasmCall();
    } catch (e) {
      assert.fail(`${name}: native succeeded, wasm threw ${e.name}: ${e.message}`);
    }
    return { got, want: parse(native.stdout) };
  }
  const e = mustThrow(wasmCall, name);
  const line = native.stderr.trim().split('\n').pop();
  // Input errors carry the typed error's message, which the CLI prints after the path; the
  // CLI words its usage errors itself (its flags), the wasm API names the option.
  if (e.name !== 'OptionError') {
    assert.ok(line.endsWith(e.message), `${name}: wasm message «${e.message}» vs native «${line}»`);
  }
  return null;
}

const all = samples();
// Until the symmetrize adapter is in the build, its tests are skipped (not passed).
const hasSym = typeof sym.symmetrize === 'function';

test('there are samples to compare', () => {
  assert.ok(all.length >= 8, `only ${all.length} samples in ${join(root, 'assets')} and ${join(shared, 'paper')} (SYM_SHARED)`);
});

test('version matches the CLI', () => {
  assert.equal(cli(['--version']).stdout.trim(), `sym ${sym.version()}`);
});

for (const s of all) {
  const text = readFileSync(s.path, 'utf8');
  // The page reads a GeoJSON FeatureCollection as one shape; the CLI does that with
  // --as-one (by default it takes a feature layer feature by feature).
  const asOne = s.format === 'geojson' ? ['--as-one'] : [];

  test(`info(${s.name}) equals sym info --json`, () => {
    const r = againstCli(s.name, () => sym.info(text, s.format), ['info', s.path, '--from', s.format, '--json', ...asOne]);
    if (r) assert.deepEqual(compare(r.got, r.want), []);
  });

  test(`convert(${s.name}) equals sym convert`, () => {
    for (const to of ['obj', 'txt']) {
      const r = againstCli(s.name, () => sym.convert(text, s.format, to),
        ['convert', s.path, '-', '--from', s.format, '--to', to], (x) => x);
      if (r) assert.equal(r.got, r.want, `${s.name} → ${to}`);
    }
  });

  test(`parseShape + writeShape(${s.name}) round-trips`, () => {
    let shape;
    try {
      shape = sym.parseShape(text, s.format);
    } catch (e) {
      mustThrow(() => sym.info(text, s.format), s.name);
      return;
    }
    assert.equal(sym.writeShape(shape, 'txt'), sym.convert(text, s.format, 'txt'));
  });

  // Every sample, with the defaults where the sweep is proven in well under a second; the
  // other (Great_bell, whose best angle alone takes ~500,000 nodes) would run for minutes in
  // the debug CLI, so it compares at a small node limit (deterministic, status node_limit) —
  // the same numbers either way. Per-angle statuses (`pruned` included) must agree too.
  const quick = !SYMMETRIZE_SLOW.test(s.name);
  const options = quick ? {} : { nodeLimit: 2000 };
  test(`symmetrize(${s.name}) equals sym symmetrize --report -`, { skip: !hasSym }, (t) => {
    const args = ['symmetrize', s.path, '--from', s.format, '--report', '-', ...asOne];
    if (!quick) args.push('--node-limit', '2000');
    const native = cli(args);
    if (native.code !== 0 && /unrecognized subcommand|being built/.test(native.stderr)) {
      t.diagnostic('sym symmetrize is not in the CLI yet: compared nothing');
      return;
    }
    const r = againstCli(s.name, () => sym.symmetrize(text, s.format, options), args);
    if (!r) return;
    // An exactly symmetric input (star5: D5) has several equally good axes whose keys differ
    // in the last bits of sin/cos, which wasm's libm and the native one round differently:
    // the choice among them may differ. Both must then be exact fixed points.
    if (r.got.deformation === 0 && r.want.deformation === 0 && r.got.mirror_certificate.holds
      && r.want.mirror_certificate.holds) {
      assert.equal(r.got.objective, r.want.objective);
      t.diagnostic(`${s.name}: exact fixed point, axis ${r.got.axis.angle_deg} vs native ${r.want.axis.angle_deg}`);
      return;
    }
    assert.deepEqual(compare(r.got, r.want), []);
    assert.ok(r.got.output && Array.isArray(r.got.output.rings), 'the result shape comes along');
  });

  test(`detect(${s.name}) equals sym detect --json`, (t) => {
    for (const mode of ['exact', 'approx']) {
      const args = ['detect', s.path, '--from', s.format, '--json', ...asOne, ...(mode === 'approx' ? ['--approx'] : [])];
      const native = cli(args);
      if (native.code !== 0 && /being built/.test(native.stderr)) {
        // The CLI's detect is not wired yet: the wasm must still answer or throw a typed Error.
        try {
          const r = sym.detect(text, s.format, { mode });
          assert.equal(r.command, 'detect');
          assert.equal(r.mode, mode);
        } catch (e) {
          assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), `${s.name}: ${e}`);
        }
        t.diagnostic(`${mode}: sym detect not built yet, compared nothing`);
        continue;
      }
      const r = againstCli(`${s.name} ${mode}`, () => sym.detect(text, s.format, { mode }), args);
      if (r) assert.deepEqual(compare(r.got, r.want), []);
    }
  });

  test(`renderSvg(${s.name}) equals sym render -o x.svg`, () => {
    const r = againstCli(s.name, () => sym.renderSvg(text, s.format, {}),
      ['render', s.path, '--from', s.format, '-o', '-', '--to', 'svg'], (x) => x);
    if (r) assert.equal(r.got, r.want);
  });
}

test('renderPng equals sym render -o x.png, byte for byte', () => {
  const s = all.find((x) => /butterfly/.test(x.name)) || all[0];
  assert.ok(s, 'no sample to render');
  const opts = { width: 320, height: 200, margin: 10, background: 'none', vertices: true };
  const got = sym.renderPng(readFileSync(s.path, 'utf8'), s.format, opts);
  assert.ok(got instanceof Uint8Array);
  const r = spawnSync(symBin, ['render', s.path, '--from', s.format, '-o', '-', '--to', 'png', '--size', '320x200',
    '--margin', '10', '--background', 'none', '--vertices']);
  assert.equal(r.status, 0, String(r.stderr));
  assert.ok(Buffer.from(got).equals(r.stdout), `PNG differs: ${got.length} vs native ${r.stdout.length} bytes`);
});

test('detect: shapes, 2D and 3D points, options', () => {
  const rect = '0 0\n2 0\n2 1\n0 1\n';
  const r = sym.detect(rect, 'txt', {});
  assert.equal(r.command, 'detect');
  assert.equal(r.mode, 'exact');
  assert.equal(r.group.name, 'D2');
  assert.equal(r.input.edges, 4);
  const pts = sym.detect(rect, 'txt', { points: true });
  assert.equal(pts.algorithm, 'points2d');
  assert.equal(pts.input.edges, 0);
  const a = sym.detect(rect, 'txt', { mode: 'approx' });
  assert.equal(a.mode, 'approx');
  assert.equal(a.dim, 2);
  assert.ok(a.groupings.some((g) => g.group && g.symmetries === 4), JSON.stringify(a.groupings.map((g) => g.symmetries)));
  const cube = '0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n';
  // Without an axis, a 3D set gets its whole point group.
  assert.equal(sym.detect(cube, 'txt', {}).group.name, 'Oh');
  const ax = sym.detect(cube, 'txt', { axis: [0.5, 0.5, 0, 0, 0, 1] });
  assert.equal(ax.group.name, 'C4v');
  for (const bad of [{ mode: 'fuzzy' }, { eps: -1 }, { eps: 2 }, { axis: [0, 0, 0, 0, 0, 0] }, { axis: [1, 2] }, { modes: 'exact' }]) {
    const err = mustThrow(() => sym.detect(cube, 'txt', bad), JSON.stringify(bad));
    assert.equal(err.name, 'OptionError', `${JSON.stringify(bad)}: ${err.message}`);
  }
});

test('render options are checked', () => {
  const tri = '0 0\n1 0\n0 1\n';
  for (const bad of [{ width: 0 }, { width: 100000 }, { background: 'mauve-ish' }, { size: 3 }, { width: -4 }]) {
    const err = mustThrow(() => sym.renderSvg(tri, 'txt', bad), JSON.stringify(bad));
    assert.equal(err.name, 'OptionError', `${JSON.stringify(bad)}: ${err.message}`);
  }
});

test('symmetrize in paper mode reaches the proven optima of the reference (butterfly, bird)', { skip: !hasSym }, () => {
  const ref = join(shared, '../anchors/miqp/reference.jsonl');
  if (!existsSync(ref)) return;
  const rows = readFileSync(ref, 'utf8').trim().split('\n').map((l) => JSON.parse(l))
    .filter((r) => r.solver === 'gurobi-ind' && r.status === 'optimal' && ['butterfly', 'bird'].includes(r.shape));
  assert.ok(rows.length >= 30, `${rows.length} reference rows`);
  for (const r of rows) {
    const text = readFileSync(join(shared, `paper/${r.shape}.obj`), 'utf8');
    const got = sym.symmetrize(text, 'obj', { paper: true, axis: r.theta_deg });
    const rel = Math.abs(got.objective - r.obj_polished) / Math.abs(r.obj_polished);
    assert.ok(rel <= 1e-7, `${r.shape} at ${r.theta_deg}°: ${got.objective} vs reference ${r.obj_polished}`);
    assert.equal(got.pairs.length, r.n_selected, `${r.shape} at ${r.theta_deg}°: pairs`);
    assert.equal(got.status, 'optimal');
  }
});

test('symmetrize allAngles equals sym symmetrize --all-angles, and pruning keeps the answer', { skip: !hasSym }, () => {
  const path = join(root, 'assets', 'butterfly.obj');
  const text = readFileSync(path, 'utf8');
  const args = ['symmetrize', path, '--from', 'obj', '--report', '-', '--all-angles'];
  const r = againstCli('butterfly --all-angles', () => sym.symmetrize(text, 'obj', { allAngles: true }), args);
  assert.deepEqual(compare(r.got, r.want), []);
  assert.equal(r.got.parameters.all_angles, true);
  assert.ok(r.got.per_angle.every((a) => a.status === 'optimal'));
  const pruned = sym.symmetrize(text, 'obj', {});
  assert.equal(pruned.parameters.all_angles, false);
  assert.ok(pruned.per_angle.some((a) => a.status === 'pruned'));
  assert.ok(pruned.nodes < r.got.nodes, `${pruned.nodes} vs ${r.got.nodes} nodes`);
  for (const k of ['axis', 'pairs', 'objective', 'deformation', 'status']) assert.deepEqual(pruned[k], r.got[k], k);
});

test('symmetrize options: defaults, axis modes, errors', { skip: !hasSym }, () => {
  const kite = '0 -2\n1.05 0\n0 1\n-1 0.02\n';
  const r = sym.symmetrize(kite, 'txt', undefined);
  assert.equal(r.command, 'symmetrize');
  assert.deepEqual(r.pairs, [[0, 3], [1, 2]]);
  assert.equal(r.parameters.lambda, 300);
  assert.equal(r.parameters.step_deg, 10);
  assert.ok(r.symmetry_error < 1e-9);
  assert.equal(r.output.rings[0].points.length, 4);
  assert.equal(sym.symmetrize(kite, 'txt', { axis: 'y' }).axis.angle_deg, 0);
  assert.ok(Math.abs(sym.symmetrize(kite, 'txt', { axis: 30 }).axis.angle_deg - 30) < 1e-9);
  const line = sym.symmetrize(kite, 'txt', { axis: { point: [0, 0], direction: [0, 1] } });
  assert.deepEqual(line.axis.point, [0, 0]);
  assert.equal(sym.symmetrize(kite, 'txt', { hv: true }).parameters.hv_deg, 10);
  assert.equal(sym.symmetrize(kite, 'txt', { hv: 5, step: 15, lambda: 50 }).parameters.hv_deg, 5);
  const bad = [{ lamda: 3 }, { lambda: -1 }, { lambda: 'big' }, { step: 0 }, { timeLimit: -2 }, { axis: 'x' },
    { axis: { point: [0, 0] } }, { axis: { point: [0, 0], direction: [0, 0] } }, { hv: 'yes' }, { hv: 60 }, { nodeLimit: 0 }];
  for (const opts of bad) {
    const err = mustThrow(() => sym.symmetrize(kite, 'txt', opts), JSON.stringify(opts));
    assert.equal(err.name, 'OptionError', `${JSON.stringify(opts)}: ${err.message}`);
  }
});

/**
 * Our table, plus the formats' catalogue `tests/bad_inputs/manifest.json` when present: its
 * `read_as: shape` cases must fail every shape entry point with the catalogued error (a
 * FormatError at `stage: read`, a GeometryError at `stage: validate`, kind `expect`); its
 * `read_as: points` cases must fail parsePoints and point detection.
 */
function badCases() {
  const own = JSON.parse(readFileSync(join(here, 'bad_inputs.json'), 'utf8')).cases.map((c) => ({ ...c, readAs: 'shape' }));
  const manifest = join(root, 'tests/bad_inputs/manifest.json');
  if (!existsSync(manifest)) return own;
  const extra = JSON.parse(readFileSync(manifest, 'utf8')).cases.map((c) => ({
    name: `manifest: ${c.file}`,
    format: c.format,
    text: readFileSync(join(dirname(manifest), c.file), 'utf8'),
    // Cases found at detection (meshes that are no polyhedron, 3D files): only `detect`
    // reaches them; a mesh defect must be a MeshError of its kind there.
    readAs: c.stage === 'detect' ? 'detect' : c.read_as,
    error: c.stage === 'detect' ? (String(c.expect).startsWith('Mesh/') ? 'MeshError' : undefined)
      : c.stage === 'validate' ? 'GeometryError' : 'FormatError',
    kind: c.stage === 'detect'
      ? (String(c.expect).startsWith('Mesh/') ? String(c.expect).slice(5).toLowerCase() : undefined)
      : String(c.expect).toLowerCase(),
  }));
  return own.concat(extra);
}

test('every bad input throws a typed JS Error from every export, never aborts', () => {
  const cases = badCases();
  assert.ok(cases.length >= 25);
  const names = new Set(['FormatError', 'GeometryError', 'OptionError', 'RenderError', 'MiqpError', 'MeshError']);
  for (const c of cases) {
    const calls = c.readAs === 'detect' ? (c.error ? {
      detectExact: () => sym.detect(c.text, c.format, { mode: 'exact' }),
    } : {}) : c.readAs === 'points' ? {
      parsePoints: () => sym.parsePoints(c.text, c.format),
      detectPoints: () => sym.detect(c.text, c.format, { points: true }),
    } : {
      info: () => sym.info(c.text, c.format),
      convert: () => sym.convert(c.text, c.format, 'obj'),
      parseShape: () => sym.parseShape(c.text, c.format),
      renderSvg: () => sym.renderSvg(c.text, c.format, {}),
    };
    if (hasSym && c.readAs === 'shape') calls.symmetrize = () => sym.symmetrize(c.text, c.format, {});
    // `convert` converts a text holding points (3D vertices, MultiPoint) as a point set.
    if (calls.convert && c.kind === 'unsupported') {
      try {
        sym.parsePoints(c.text, c.format);
        delete calls.convert;
      } catch (e) { /* not points either: convert must fail */ }
    }
    // Detection reads what is no valid shape as points: it may answer, but never abort.
    for (const mode of ['exact', 'approx']) {
      try {
        sym.detect(c.text, c.format, { mode });
      } catch (e) {
        assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), `${c.name} via detect ${mode}: ${e}`);
        assert.ok(names.has(e.name), `${c.name} via detect ${mode}: name ${e.name}`);
      }
    }
    for (const [entry, call] of Object.entries(calls)) {
      const e = mustThrow(call, `${c.name} via ${entry}`);
      assert.ok(names.has(e.name), `${c.name} via ${entry}: name ${e.name}`);
      if (c.error) assert.equal(e.name, c.error, `${c.name} via ${entry}: ${e.message}`);
      if (c.kind) assert.equal(e.kind, c.kind, `${c.name} via ${entry}: ${e.message}`);
      assert.ok(e.message.length > 0);
    }
  }
  // The module is still alive and correct after all of them.
  assert.equal(sym.info('0 0\n2 0\n2 2\n0 2\n', 'txt').area, 4);
});

test('bad options and shapes are OptionErrors', () => {
  const e = mustThrow(() => sym.writeShape({ rings: 3 }, 'obj'), 'writeShape');
  assert.equal(e.name, 'OptionError');
  assert.equal(e.kind, 'shape');
});
