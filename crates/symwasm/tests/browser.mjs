// Drives the demo page in headless Chromium (playwright-core) and checks it against the CLI.
//
//   node browser.mjs URL FILE_URL LOG_DIR
// Environment: PLAYWRIGHT_CORE (path of the playwright-core package), SYM_BIN (native `sym`),
// SYM_ROOT (repo root), SYM_SHARED (shared data folder), CHROMIUM (default /usr/bin/chromium).
//
// Checks: the page loads with no console error; a sample runs and its stats equal the native
// CLI's (axis angle and pair count once symmetrization is in the build, the shape summary
// otherwise); the SVG download parses and has one line per edge; the OBJ download equals
// `sym convert`; a polygon drawn with clicks loads; pasted text loads; the page also works from
// file://. Prints the page's own timer for the butterfly sweep and saves screenshots.
import { createRequire } from 'node:module';
import { spawnSync } from 'node:child_process';
import { readFileSync, existsSync, mkdtempSync } from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import assert from 'node:assert/strict';

const [url, fileUrl, logDir] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const { chromium } = require(process.env.PLAYWRIGHT_CORE || 'playwright-core');
const root = process.env.SYM_ROOT;
const symBin = process.env.SYM_BIN;
const shared = process.env.SYM_SHARED || join(root, '../shared/data');

// The butterfly-like asset: ours if it has landed, else the paper's.
const butterfly = [
  { label: 'butterfly.obj', path: join(root, 'assets/butterfly.obj') },
  { label: 'paper/butterfly.obj', path: join(shared, 'paper/butterfly.obj') },
].find((b) => existsSync(b.path));
assert.ok(butterfly, 'no butterfly sample (assets/butterfly.obj or the paper data)');

function cli(args) {
  const r = spawnSync(symBin, args, { encoding: 'utf8' });
  assert.equal(r.status, 0, `sym ${args.join(' ')}: ${r.stderr}`);
  return r.stdout;
}

// A fresh profile folder per run (playwright passes it as --user-data-dir).
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'symwasm-chromium-')), {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
  acceptDownloads: true,
  viewport: { width: 1280, height: 800 },
});
const problems = [];
try {
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));

  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 15000 });
  const hasSym = await page.evaluate(() => typeof wasm_bindgen.symmetrize === 'function');
  // The options the page sends with its default controls.
  const pageOptions = await page.evaluate(() => symmetrizeOptions());
  console.log(`page loaded: ${await page.textContent('#version')}; symmetrize in build: ${hasSym}`);

  // Load the butterfly through the sample menu and run.
  const runs = async () => Number(await page.getAttribute('body', 'data-runs') || 0);
  const value = await page.$eval('#sample', (s, label) => [...s.options].find((o) => o.textContent === label)?.value, butterfly.label);
  assert.ok(value, `sample ${butterfly.label} is not in the menu`);
  let before = await runs();
  await page.selectOption('#sample', value);
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
  before = await runs();
  await page.click('#run');
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);

  const info = JSON.parse(cli(['info', butterfly.path, '--json']));
  const shapeText = await page.textContent('#stat-shape');
  assert.equal(shapeText, `${info.input.rings} rings, ${info.input.vertices} vertices, ${info.input.edges} edges`);
  if (hasSym) {
    // The reference: the native CLI; while `sym symmetrize` is not in it, the Node build of the
    // same wasm (which the Node test checks against the reference optima).
    let report;
    const native = spawnSync(symBin, ['symmetrize', butterfly.path, '--report', '-'], { encoding: 'utf8' });
    if (native.status === 0) report = JSON.parse(native.stdout);
    else {
      const node = require(join(process.env.SYMWASM_NODE || join(root, 'target/symwasm/node'), 'symwasm.js'));
      console.log('sym symmetrize is not in the CLI: comparing with the Node build');
      report = node.symmetrize(readFileSync(butterfly.path, 'utf8'), 'obj', pageOptions);
    }
    const angle = Number(await page.getAttribute('#stat-axis', 'data-angle'));
    const pairs = Number(await page.getAttribute('#stat-pairs', 'data-count'));
    assert.ok(Math.abs(angle - report.axis.angle_deg) <= 1e-9 * Math.max(1, Math.abs(report.axis.angle_deg)),
      `axis ${angle} vs native ${report.axis.angle_deg}`);
    assert.equal(pairs, report.pairs.length, 'pair count');
    assert.equal(await page.locator('#view line.axis').count() >= 1, true, 'axis drawn');
    // The output is exactly mirror symmetric: exact detection finds at least one mirror.
    assert.match(await page.textContent('#stat-group'), /→ D\d+$/);
    // The page's own timer over a few full sweeps.
    const times = [];
    for (let i = 0; i < 5; i++) {
      before = await runs();
      await page.click('#run');
      await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
      times.push(Number(await page.getAttribute('#stat-page-time', 'data-ms')));
    }
    times.sort((a, b) => a - b);
    console.log(`butterfly sweep in the page: median ${times[2].toFixed(1)} ms (min ${times[0].toFixed(1)}, max ${times[4].toFixed(1)}; goal < 200 ms)`);
  } else {
    console.log('symmetrize is not in this build: checked the shape summary only');
  }
  await page.screenshot({ path: join(logDir, 'symwasm-page.png') });

  // SVG download: parses as SVG and draws each edge once (per panel).
  const [svgDl] = await Promise.all([page.waitForEvent('download'), page.click('[data-download="svg"]')]);
  const svgText = readFileSync(await svgDl.path(), 'utf8');
  const parsed = await page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
    return { error: doc.getElementsByTagName('parsererror').length, root: doc.documentElement.localName, lines: doc.querySelectorAll('line[data-edge]').length };
  }, svgText);
  assert.equal(parsed.error, 0, 'SVG download parses');
  assert.equal(parsed.root, 'svg');
  assert.ok(parsed.lines >= info.input.edges && parsed.lines % info.input.edges === 0, `SVG has ${parsed.lines} edge lines for ${info.input.edges} edges`);
  console.log(`SVG download: ${svgText.length} bytes, ${parsed.lines} edge lines`);

  // OBJ download equals the CLI's conversion (of the result when symmetrized: then check it reads back).
  const [objDl] = await Promise.all([page.waitForEvent('download'), page.click('[data-download="obj"]')]);
  const objText = readFileSync(await objDl.path(), 'utf8');
  if (!hasSym) assert.equal(objText, cli(['convert', butterfly.path, '-', '--to', 'obj']));
  assert.match(objText, /^f /m);

  const fetchDownload = async (kind) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-download="${kind}"]`)]);
    return { name: dl.suggestedFilename(), text: readFileSync(await dl.path(), 'utf8') };
  };
  if (hasSym) {
    // The other downloads: the result shape in each format (it reads back as the same shape
    // through the CLI), and the report the stats came from.
    const shown = await page.evaluate(() => state.result);
    const outTxt = await page.evaluate(() => wasm_bindgen.writeShape(state.result.output, 'txt'));
    for (const [kind, format] of [['obj', 'obj'], ['geojson', 'geojson'], ['wkt', 'wkt']]) {
      const dl = kind === 'obj' ? { text: objText } : await fetchDownload(kind);
      const back = await page.evaluate(([t, f]) => wasm_bindgen.convert(t, f, 'txt'), [dl.text, format]);
      assert.equal(back, outTxt, `${kind} download reads back as the result shape`);
    }
    const json = await fetchDownload('json');
    assert.match(json.name, /_sym\.json$/);
    const report = JSON.parse(json.text);
    assert.deepEqual(report.pairs, shown.pairs);
    assert.equal(report.axis.angle_deg, shown.axis.angle_deg);
    console.log('OBJ, GeoJSON, WKT and JSON downloads check');

    // Side by side: two panels, each with every edge and the axis.
    await page.check('input[name=layout][value=side]');
    assert.equal(await page.locator('#view g.before line[data-edge]').count(), info.input.edges);
    assert.equal(await page.locator('#view g.after line[data-edge]').count(), info.input.edges);
    assert.equal(await page.locator('#view line.axis').count(), 2);
    await page.screenshot({ path: join(logDir, 'symwasm-side.png') });
    // Overlay, then back to after.
    await page.check('input[name=layout][value=overlay]');
    assert.equal(await page.locator('#view g.ghost line[data-edge]').count(), info.input.edges);
    await page.check('input[name=layout][value=after]');

    // The λ slider re-runs: a huge λ pairs at least as many edges as a tiny one.
    const pairsAt = async (lambda) => {
      before = await runs();
      await page.$eval('#lambda', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, lambda);
      await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
      return Number(await page.getAttribute('#stat-pairs', 'data-count'));
    };
    const low = await pairsAt(10);
    const high = await pairsAt(2000);
    assert.ok(high >= low, `λ=2000 pairs ${high} < λ=10 pairs ${low}`);
    // Axis mode Y, H/V on: the stats follow.
    before = await runs();
    await page.selectOption('#axis-mode', 'y');
    await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
    assert.equal(Number(await page.getAttribute('#stat-axis', 'data-angle')), 0);
    before = await runs();
    await page.check('#hv');
    await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
    assert.equal(await page.evaluate(() => state.result.parameters.hv_deg), 10);
    console.log(`controls: λ 10 → ${low} pairs, λ 2000 → ${high} pairs; Y axis and H/V re-run`);
  }

  // The file button, then drag-and-drop of a file onto the page.
  before = await runs();
  await page.setInputFiles('#file', butterfly.path);
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
  assert.equal(await page.textContent('#source'), 'butterfly.obj (obj)');
  before = await runs();
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['POLYGON ((0 0, 4 0, 4 1, 2 3, 0 1, 0 0))'], 'dropped.wkt'));
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
  assert.equal(await page.textContent('#source'), 'dropped.wkt (wkt)');
  assert.equal(await page.textContent('#stat-shape'), '1 rings, 5 vertices, 5 edges');

  // Pasted `x y` text.
  await page.fill('#paste', '0 0\n3 0\n3 1\n0 1\n');
  before = await runs();
  await page.click('#paste-load');
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
  assert.equal(await page.textContent('#stat-shape'), '1 rings, 4 vertices, 4 edges');

  // A polygon drawn with clicks, closed by a double-click.
  await page.click('#draw');
  const box = await page.locator('#view').boundingBox();
  const at = (fx, fy) => ({ x: box.x + box.width * fx, y: box.y + box.height * fy });
  for (const [fx, fy] of [[0.3, 0.3], [0.6, 0.3], [0.6, 0.6], [0.45, 0.75]]) {
    const p = at(fx, fy);
    await page.mouse.click(p.x, p.y);
  }
  before = await runs();
  const last = at(0.3, 0.6);
  await page.mouse.dblclick(last.x, last.y);
  await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
  assert.equal(await page.textContent('#source'), 'drawn polygon (txt)');
  assert.equal(await page.textContent('#stat-shape'), '1 rings, 5 vertices, 5 edges');
  await page.screenshot({ path: join(logDir, 'symwasm-drawn.png') });

  // Paper mode at fixed angles reproduces the proven optima of the reference (paper butterfly).
  const refPath = join(shared, '../anchors/miqp/reference.jsonl');
  if (hasSym && existsSync(refPath)) {
    const rows = readFileSync(refPath, 'utf8').trim().split('\n').map((l) => JSON.parse(l))
      .filter((r) => r.shape === 'butterfly' && r.solver === 'gurobi-ind' && r.status === 'optimal'
        && [0, 40, 90].includes(r.theta_deg));
    const paperValue = await page.$eval('#sample', (sel) => [...sel.options].find((o) => o.textContent === 'paper/butterfly.obj')?.value);
    assert.ok(paperValue, 'paper/butterfly.obj is in the menu');
    const rerun = async (fn) => {
      before = await runs();
      await fn();
      await page.waitForFunction((n) => Number(document.body.dataset.runs || 0) > n, before);
    };
    await rerun(() => page.selectOption('#sample', paperValue));
    await rerun(() => page.uncheck('#hv'));
    await rerun(() => page.$eval('#lambda', (el) => { el.value = '300'; el.dispatchEvent(new Event('input')); }));
    await rerun(() => page.check('#paper'));
    await rerun(() => page.selectOption('#axis-mode', 'angle'));
    for (const r of rows) {
      await rerun(() => page.fill('#axis-angle', String(r.theta_deg)));
      const got = await page.evaluate(() => ({ objective: state.result.objective, pairs: state.result.pairs.length }));
      const rel = Math.abs(got.objective - r.obj_polished) / r.obj_polished;
      assert.ok(rel <= 1e-7, `paper butterfly at ${r.theta_deg}°: ${got.objective} vs reference ${r.obj_polished}`);
      assert.equal(got.pairs, r.n_selected);
    }
    console.log(`paper mode in the page matches the reference optima at ${rows.map((r) => r.theta_deg).join('°, ')}°`);
  }

  // From file:// too (no server).
  const filePage = await context.newPage();
  filePage.on('pageerror', (e) => problems.push(`file:// page error: ${e.message}`));
  await filePage.goto(fileUrl);
  await filePage.waitForSelector('body[data-ready="1"]', { timeout: 15000 });
  await filePage.waitForFunction(() => Number(document.body.dataset.runs || 0) >= 1);
  assert.notEqual(await filePage.textContent('#stat-shape'), '—');
  console.log('file:// page works');

  assert.deepEqual(problems, [], 'no console errors');
  console.log('browser test passed');
} finally {
  await context.close();
}
