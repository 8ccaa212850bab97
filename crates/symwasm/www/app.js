// The symmetry demo page: loads a shape, calls the wasm API, draws the result.
// Plain script (no modules, no bundler) so it also runs from file://.
// All computation is in the wasm module; this file only moves data and draws it.
'use strict';

const SVG_NS = 'http://www.w3.org/2000/svg';
const $ = (id) => document.getElementById(id);

/** The wasm API (wasm_bindgen's no-modules global), set by init(). */
let sym = null;

const state = {
  name: '',        // where the shape came from
  text: '',        // the input text
  format: 'txt',   // its format name
  kind: 'shape',   // 'shape' or 'points'
  shape: null,     // parseShape result
  points: null,    // parsePoints result
  info: null,      // info report
  result: null,    // symmetrize or detect report
  resultKind: '',  // 'symmetrize' | 'detect' | ''
  groups: null,    // exact group names [before, after] of a symmetrization
  pageMs: null,    // the page's own timer around the last engine call
  drawing: null,   // points of a polygon being drawn, or null
  view: null,      // current viewBox [x, y, w, h] (SVG coordinates, y down)
};

// ---------- start-up ----------

function init() {
  try {
    if (typeof wasm_bindgen === 'undefined' || typeof self.SYMWASM_WASM_BASE64 !== 'string') {
      throw new Error('pkg/ is missing: run crates/symwasm/build.sh first');
    }
    const bin = atob(self.SYMWASM_WASM_BASE64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    wasm_bindgen.initSync({ module: bytes });
    sym = wasm_bindgen;
  } catch (e) {
    $('version').textContent = 'failed to load the engine';
    showMessage(String(e.message || e));
    return;
  }
  $('version').textContent = `v${sym.version()}` + (hasSymmetrize() ? '' : ' (symmetrization not in this build)');
  const samples = self.SYM_SAMPLES || [];
  for (const [i, s] of samples.entries()) {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = s.name;
    $('sample').appendChild(o);
  }
  wireControls();
  document.body.dataset.ready = '1';
  const first = samples.findIndex((s) => /butterfly/.test(s.name));
  if (first >= 0) {
    $('sample').value = String(first);
    loadSample(first);
  }
}

const hasSymmetrize = () => typeof sym.symmetrize === 'function';
const hasDetect = () => typeof sym.detect === 'function';

// ---------- loading ----------

const FORMAT_OF_EXT = { obj: 'obj', txt: 'txt', xyz: 'txt', xy: 'txt', geojson: 'geojson', json: 'geojson', wkt: 'wkt', svg: 'svg' };

function formatOfName(name) {
  const ext = (name.split('.').pop() || '').toLowerCase();
  return FORMAT_OF_EXT[ext] || null;
}

/** Guesses the format of pasted text from its first characters. */
function sniffFormat(text) {
  const t = text.trimStart();
  if (t.startsWith('{') || t.startsWith('[')) return 'geojson';
  if (t.startsWith('<')) return 'svg';
  if (/^(MULTI)?(POLYGON|LINESTRING|POINT)\b/i.test(t)) return 'wkt';
  if (/^\s*v\s+[-+.\d]/m.test(t) && /^\s*[fl]\s+\d/m.test(t)) return 'obj';
  return 'txt';
}

function loadSample(i) {
  const s = (self.SYM_SAMPLES || [])[i];
  if (s) loadText(s.text, s.format, s.name);
}

/** Reads a shape (or, for point files, a point set) and runs the engine on it. */
function loadText(text, format, name) {
  showMessage('');
  const wantsPoints = /points/i.test(name) || /\.xyz$/i.test(name);
  let shape = null;
  let points = null;
  let shapeError = null;
  if (!wantsPoints) {
    try {
      shape = sym.parseShape(text, format);
    } catch (e) {
      shapeError = e;
    }
  }
  if (!shape) {
    try {
      points = sym.parsePoints(text, format);
    } catch (e) {
      showError(shapeError || e);
      return;
    }
  }
  Object.assign(state, {
    name, text, format, shape, points, kind: shape ? 'shape' : 'points',
    info: null, result: null, resultKind: '', pageMs: null, view: null,
  });
  if (shape) {
    try {
      state.info = sym.info(text, format);
    } catch (e) {
      showError(e);
    }
  }
  $('source').textContent = `${name} (${format})`;
  run();
}

// ---------- running ----------

/** The options object, spelled like the CLI's flags (camelCase), with the CLI's defaults. */
function symmetrizeOptions() {
  const mode = $('axis-mode').value;
  const axis = mode === 'angle' ? Number($('axis-angle').value) : mode;
  const group = $('group').value.trim() || 'D1';
  // A group other than the mirror sweeps its own frames (the axis, H/V and paper settings are the mirror's).
  if (group.toUpperCase() !== 'D1') {
    return { lambda: Number($('lambda').value), step: Number($('step').value), timeLimit: Number($('time-limit').value), group };
  }
  return {
    lambda: Number($('lambda').value),
    axis,
    step: Number($('step').value),
    hv: $('hv').checked ? Number($('hv-deg').value) : false,
    timeLimit: Number($('time-limit').value),
    paper: $('paper').checked,
  };
}

/** Exact detection for shapes and 2D points; approximate for 3D points (this page draws planar results; the wasm `detect` also gives a 3D point set's or polyhedron's exact group). */
function detectOptions() {
  if (state.kind === 'points' && state.points && state.points.dim === 'Three') {
    return { mode: 'approx', timeLimitS: Number($('time-limit').value) };
  }
  return { mode: 'exact' };
}

function run() {
  if (!sym || (!state.shape && !state.points)) return;
  state.result = null;
  state.resultKind = '';
  state.pageMs = null;
  const t0 = performance.now();
  try {
    if (state.kind === 'shape' && hasSymmetrize()) {
      state.result = sym.symmetrize(state.text, state.format, symmetrizeOptions());
      state.resultKind = 'symmetrize';
    } else if (hasDetect()) {
      state.result = sym.detect(state.text, state.format, detectOptions());
      state.resultKind = 'detect';
    } else {
      showMessage(state.kind === 'shape'
        ? 'Symmetrization is not in this build yet: showing the shape and its facts.'
        : 'Detection is not in this build yet: showing the points.', true);
    }
    state.pageMs = performance.now() - t0;
  } catch (e) {
    showError(e);
  }
  // The exact symmetry group before and after (outside the timer): a check the user can see.
  state.groups = null;
  if (state.resultKind === 'symmetrize' && state.result.output) {
    const out = state.result.output;
    state.groups = [groupOf(() => [state.text, state.format]), groupOf(() => [sym.writeShape(out, 'txt'), 'txt'])];
  }
  updateStats();
  draw();
  document.body.dataset.runs = String(Number(document.body.dataset.runs || 0) + 1);
}

// ---------- stats ----------

const fmt = (x, digits = 6) => (typeof x === 'number' && Number.isFinite(x) ? Number(x.toPrecision(digits)).toString() : '—');

function pairList(report) {
  const pairs = (report && report.pairs) || [];
  return pairs.map((p) => (Array.isArray(p) ? p : p.edges || [p.a, p.b]));
}

/** The exact symmetry group's name of the shape text `input()` gives, or '?' if that fails. */
function groupOf(input) {
  try {
    const [text, format] = input();
    return sym.detect(text, format, {}).group.name;
  } catch (e) {
    return '?';
  }
}

/** The group of an approximate detection's default grouping (see ApproxResult::default_grouping). */
function groupOfApprox(r) {
  const sym = r.groupings.filter((g) => g.symmetries > 1 && g.closed);
  if (!sym.length) return r.groupings[0].group;
  const most = Math.max(...sym.map((g) => g.points));
  const best = sym.filter((g) => g.points === most).reduce((a, b) => (b.symmetries > a.symmetries ? b : a));
  return best.group;
}

function updateStats() {
  const r = state.result;
  const info = state.info;
  const set = (id, v) => { $(id).textContent = v; };
  if (info) {
    set('stat-shape', `${info.input.rings} rings, ${info.input.vertices} vertices, ${info.input.edges} edges`);
  } else if (state.points) {
    set('stat-shape', `${state.points.points.length} points (${state.points.dim === 'Three' ? '3D' : '2D'})`);
  }
  const axis = r && (r.axis || mirrorAxes(r)[0]);
  const group = r && (r.group || (r.groupings && r.groupings.length && groupOfApprox(r)));
  if (state.groups) set('stat-group', `${state.groups[0]} → ${state.groups[1]}`);
  else set('stat-group', group && group.name ? `${group.name} (order ${group.order})` : '—');
  set('stat-axis', axis && typeof axis.angle_deg === 'number' ? `${fmt(axis.angle_deg, 5)}°` : '—');
  set('stat-objective', fmt(r && r.objective));
  set('stat-deformation', fmt(r && r.deformation));
  const edges = info ? info.input.edges : 0;
  const paired = r && r.pairs ? new Set(r.pairs.flat()).size : 0;
  set('stat-pairs', r && r.pairs ? `${r.pairs.length} pairs (${paired} of ${edges} edges)` : '—');
  set('stat-status', (r && r.status) || (r ? 'done' : '—'));
  set('stat-time', r && typeof r.time_ms === 'number' ? `${fmt(r.time_ms, 4)} ms` : '—');
  set('stat-page-time', state.pageMs != null && r ? `${fmt(state.pageMs, 4)} ms` : '—');
  $('stat-pairs').dataset.count = r && r.pairs ? String(r.pairs.length) : '';
  $('stat-axis').dataset.angle = axis && typeof axis.angle_deg === 'number' ? String(axis.angle_deg) : '';
  $('stat-page-time').dataset.ms = state.pageMs != null && r ? String(state.pageMs) : '';
}

function showMessage(text, ok = false) {
  $('message').textContent = text;
  $('message').className = ok ? 'ok' : '';
}

function showError(e) {
  const name = e && e.name ? `${e.name}: ` : '';
  showMessage(`${name}${e && e.message ? e.message : String(e)}`);
}

// ---------- drawing ----------

/** Distinct colours for many pairs: golden-angle hue steps, alternating lightness. */
function pairColour(i) {
  const hue = (i * 137.50776) % 360;
  const light = i % 2 === 0 ? 42 : 55;
  return `hsl(${hue.toFixed(1)}, 75%, ${light}%)`;
}

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

function bboxOf(shapes, pts) {
  let b = [Infinity, Infinity, -Infinity, -Infinity];
  const add = ([x, y]) => { b = [Math.min(b[0], x), Math.min(b[1], y), Math.max(b[2], x), Math.max(b[3], y)]; };
  for (const s of shapes) if (s) for (const r of s.rings) r.points.forEach(add);
  if (pts) pts.points.forEach(add);
  return Number.isFinite(b[0]) ? b : null;
}

/** Draws one shape: even-odd fill, then each edge coloured by its pair (black if unpaired). */
function drawShape(g, shape, { colours, ghost }) {
  let d = '';
  for (const r of shape.rings) {
    if (!r.closed || r.points.length < 3) continue;
    d += 'M' + r.points.map(([x, y]) => `${x},${-y}`).join('L') + 'Z';
  }
  if (d) el('path', { d, fill: ghost ? 'none' : '#e8eef7', 'fill-rule': 'evenodd', stroke: 'none' }, g);
  let id = 0;
  for (const r of shape.rings) {
    const n = r.points.length;
    const m = r.closed ? n : n - 1;
    for (let k = 0; k < m && n >= 2; k++, id++) {
      const [x1, y1] = r.points[k];
      const [x2, y2] = r.points[(k + 1) % n];
      const c = ghost ? '#aaa' : colours.get(id) || '#000';
      el('line', {
        x1, y1: -y1, x2, y2: -y2, stroke: c, 'stroke-width': ghost ? 1 : (colours.has(id) ? 2.5 : 1.5),
        'vector-effect': 'non-scaling-stroke', 'stroke-linecap': 'round', 'data-edge': id,
      }, g);
    }
  }
}

/** The axis as a dashed line through `point` along `direction`, long enough to cross the box. */
function drawAxis(g, axis, box) {
  if (!axis || !box) return;
  const dir = axis.direction || [-Math.sin(axis.angle_deg * Math.PI / 180), Math.cos(axis.angle_deg * Math.PI / 180)];
  const p = axis.point || [(box[0] + box[2]) / 2, (box[1] + box[3]) / 2];
  const len = Math.hypot(box[2] - box[0], box[3] - box[1]) * 0.75 + 1e-9;
  const [dx, dy] = Array.isArray(dir) ? dir : [dir.x, dir.y];
  const [px, py] = Array.isArray(p) ? p : [p.x, p.y];
  el('line', {
    x1: px - dx * len, y1: -(py - dy * len), x2: px + dx * len, y2: -(py + dy * len),
    stroke: '#c03', 'stroke-width': 1.5, 'stroke-dasharray': '8 5', 'vector-effect': 'non-scaling-stroke', class: 'axis',
  }, g);
}

/** The centre of a group as a small cross. */
function drawCenter(g, c, box) {
  const s = Math.max(box[2] - box[0], box[3] - box[1]) * 0.02 + 1e-9;
  for (const [dx, dy] of [[s, 0], [0, s]]) {
    el('line', {
      x1: c[0] - dx, y1: -(c[1] - dy), x2: c[0] + dx, y2: -(c[1] + dy),
      stroke: '#c03', 'stroke-width': 2, 'vector-effect': 'non-scaling-stroke', class: 'center',
    }, g);
  }
}

/** The mirror lines of an exact detection report, as axes `{point, direction}`. */
function mirrorAxes(r) {
  if (!r || !Array.isArray(r.operations)) return [];
  return r.operations.filter((o) => o.type === 'reflection' && o.point.length === 2)
    .map((o) => ({ point: o.point, direction: o.direction.slice(0, 2), angle_deg: o.angle_deg }));
}

function drawPoints(g, cloud, r) {
  const box = bboxOf([], cloud);
  const rad = box ? Math.max(box[2] - box[0], box[3] - box[1]) * 0.008 + 1e-9 : 1;
  for (const [x, y] of cloud.points) el('circle', { cx: x, cy: -y, r: rad, fill: '#234' }, g);
  for (const a of mirrorAxes(r)) drawAxis(g, a, box);
}

function layout() {
  return document.querySelector('input[name=layout]:checked').value;
}

function draw() {
  const svg = $('view');
  svg.replaceChildren();
  const root = el('g', { id: 'scene' }, svg);
  if (state.kind === 'points' && state.points) {
    drawPoints(root, state.points, state.result);
    fitIfNeeded(bboxOf([], state.points));
    return;
  }
  if (!state.shape) return;
  const r = state.resultKind === 'symmetrize' ? state.result : null;
  const colours = new Map();
  // A group run colours each orbit (the edges its relations join); the mirror, each pair.
  const orbits = r && Array.isArray(r.orbits) ? r.orbits : pairList(r);
  orbits.forEach((o, i) => { for (const e of o) colours.set(e, pairColour(i)); });
  const before = state.shape;
  const after = r && r.output ? r.output : null;
  const box = bboxOf([before, after]);
  const mode = after ? layout() : 'before';
  // Every mirror axis of a group run (none for Ck) and its centre; else the one axis.
  const axes = r ? (Array.isArray(r.axes) ? r.axes : (r.axis ? [r.axis] : [])) : [];
  const center = r && Array.isArray(r.center) ? r.center : null;
  const drawAxes = (g) => { for (const a of axes) drawAxis(g, a, box); if (center) drawCenter(g, center, box); };
  if (mode === 'side' && box) {
    const dx = (box[2] - box[0]) * 1.15;
    const left = el('g', { class: 'before' }, root);
    drawShape(left, before, { colours });
    drawAxes(left);
    const right = el('g', { class: 'after', transform: `translate(${dx},0)` }, root);
    drawShape(right, after, { colours });
    drawAxes(right);
    fitIfNeeded([box[0], box[1], box[2] + dx, box[3]]);
  } else {
    if (mode === 'overlay') drawShape(el('g', { class: 'ghost' }, root), before, { colours, ghost: true });
    const shown = mode === 'before' ? before : after;
    drawShape(el('g', { class: mode }, root), shown, { colours });
    drawAxes(root);
    if (state.resultKind === 'detect') for (const a of mirrorAxes(state.result)) drawAxis(root, a, box);
    fitIfNeeded(box);
  }
  if (state.drawing) drawInProgress();
}

// ---------- pan, zoom, fit ----------

function setView(v) {
  state.view = v;
  $('view').setAttribute('viewBox', v.map((x) => +x.toPrecision(12)).join(' '));
}

/** Fits a world box [minx, miny, maxx, maxy] (y up) with a margin, unless the user moved the view. */
function fitIfNeeded(box, force = false) {
  if (!box || (state.view && !force)) return;
  const w = Math.max(box[2] - box[0], 1e-9);
  const h = Math.max(box[3] - box[1], 1e-9);
  const m = 0.08 * Math.max(w, h);
  setView([box[0] - m, -box[3] - m, w + 2 * m, h + 2 * m]);
}

/** Screen point → SVG user coordinates (y down). */
function svgPoint(evt) {
  const svg = $('view');
  const p = svg.createSVGPoint();
  p.x = evt.clientX;
  p.y = evt.clientY;
  const m = svg.getScreenCTM();
  return m ? p.matrixTransform(m.inverse()) : p;
}

function wirePanZoom() {
  const svg = $('view');
  svg.addEventListener('wheel', (e) => {
    e.preventDefault();
    if (!state.view) return;
    const f = Math.exp(e.deltaY * 0.0015);
    const p = svgPoint(e);
    const [x, y, w, h] = state.view;
    setView([p.x - (p.x - x) * f, p.y - (p.y - y) * f, w * f, h * f]);
  }, { passive: false });
  let drag = null;
  svg.addEventListener('pointerdown', (e) => {
    if (state.drawing || !state.view) return;
    drag = { start: svgPoint(e), view: state.view.slice() };
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const p = svgPoint(e);
    // The viewBox moves with the pointer, so measure against the view at drag start.
    const scaleX = drag.view[2] / state.view[2];
    const dx = (p.x - drag.start.x) * scaleX;
    const dy = (p.y - drag.start.y) * scaleX;
    setView([drag.view[0] - dx, drag.view[1] - dy, drag.view[2], drag.view[3]]);
    drag.start = svgPoint(e);
    drag.view = state.view.slice();
  });
  svg.addEventListener('pointerup', () => { drag = null; });
  $('fit').addEventListener('click', () => { state.view = null; draw(); });
}

// ---------- drawing a polygon with clicks ----------

function toggleDrawing() {
  if (state.drawing) {
    state.drawing = null;
    $('draw').classList.remove('active');
    $('view').classList.remove('drawing');
    draw();
    return;
  }
  state.drawing = [];
  $('draw').classList.add('active');
  $('view').classList.add('drawing');
  if (!state.view) setView([0, -100, 100, 100]);
  showMessage('Click to add vertices; double-click to close the polygon.', true);
}

function drawInProgress() {
  const svg = $('view');
  svg.querySelector('#drawing')?.remove();
  const g = el('g', { id: 'drawing' }, svg);
  const pts = state.drawing.map(([x, y]) => `${x},${-y}`).join(' ');
  el('polyline', { points: pts, fill: 'none', stroke: '#26c', 'stroke-width': 2, 'vector-effect': 'non-scaling-stroke' }, g);
  const box = state.view;
  for (const [x, y] of state.drawing) el('circle', { cx: x, cy: -y, r: box[2] * 0.006, fill: '#26c' }, g);
}

function wireDrawing() {
  const svg = $('view');
  svg.addEventListener('click', (e) => {
    // The second click of a double-click is not a vertex.
    if (!state.drawing || e.detail > 1) return;
    const p = svgPoint(e);
    state.drawing.push([p.x, -p.y]);
    drawInProgress();
  });
  svg.addEventListener('dblclick', (e) => {
    if (!state.drawing) return;
    e.preventDefault();
    const pts = state.drawing;
    toggleDrawing();
    if (pts.length < 3) {
      showMessage('A polygon needs at least 3 vertices.');
      return;
    }
    state.view = null;
    loadText(pts.map(([x, y]) => `${x} ${y}`).join('\n') + '\n', 'txt', 'drawn polygon');
  });
  $('draw').addEventListener('click', toggleDrawing);
}

// ---------- downloads ----------

function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** The SVG of what the view shows, fitted to its content, as a standalone document. */
function exportSvg() {
  const svg = $('view').cloneNode(true);
  svg.querySelector('#drawing')?.remove();
  svg.setAttribute('xmlns', SVG_NS);
  svg.removeAttribute('id');
  svg.removeAttribute('class');
  const v = state.view || [0, -100, 100, 100];
  svg.setAttribute('width', '800');
  svg.setAttribute('height', String(Math.round(800 * v[3] / v[2])));
  svg.insertBefore(el('rect', { x: v[0], y: v[1], width: v[2], height: v[3], fill: '#fff' }), svg.firstChild);
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(svg) + '\n';
}

function onDownload(kind) {
  const base = (state.name || 'shape').replace(/^.*\//, '').replace(/\.[^.]*$/, '') || 'shape';
  const suffix = state.result && state.resultKind === 'symmetrize' ? '_sym' : '';
  try {
    if (kind === 'svg') return download(`${base}${suffix}.svg`, exportSvg(), 'image/svg+xml');
    if (kind === 'json') {
      const report = state.result || state.info;
      if (!report) throw new Error('nothing to report yet');
      return download(`${base}${suffix}.json`, JSON.stringify(report, null, 2) + '\n', 'application/json');
    }
    const shape = (state.result && state.result.output) || state.shape;
    if (!shape) throw new Error('no shape loaded');
    const ext = kind === 'geojson' ? 'geojson' : kind;
    download(`${base}${suffix}.${ext}`, sym.writeShape(shape, kind), 'text/plain');
  } catch (e) {
    showError(e);
  }
}

// ---------- controls ----------

function wireControls() {
  let timer = null;
  const changed = () => {
    $('lambda-out').textContent = $('lambda').value;
    if (!$('auto').checked) return;
    clearTimeout(timer);
    timer = setTimeout(run, 120);
  };
  for (const id of ['lambda', 'axis-mode', 'axis-angle', 'step', 'hv', 'hv-deg', 'time-limit', 'paper', 'group']) {
    $(id).addEventListener('input', changed);
  }
  $('run').addEventListener('click', run);
  $('sample').addEventListener('change', (e) => {
    if (e.target.value !== '') { state.view = null; loadSample(Number(e.target.value)); }
  });
  $('file').addEventListener('change', async (e) => {
    const f = e.target.files && e.target.files[0];
    if (f) await loadFile(f);
    e.target.value = '';
  });
  $('paste-load').addEventListener('click', () => {
    const text = $('paste').value;
    const chosen = $('paste-format').value;
    const format = chosen === 'auto' ? sniffFormat(text) : chosen;
    state.view = null;
    loadText(text, format, 'pasted text');
  });
  for (const b of document.querySelectorAll('[data-download]')) {
    b.addEventListener('click', () => onDownload(b.dataset.download));
  }
  for (const r of document.querySelectorAll('input[name=layout]')) {
    r.addEventListener('change', () => { state.view = null; draw(); });
  }
  // Drag and drop anywhere on the page.
  window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragover'); });
  window.addEventListener('dragleave', () => document.body.classList.remove('dragover'));
  window.addEventListener('drop', async (e) => {
    e.preventDefault();
    document.body.classList.remove('dragover');
    const f = e.dataTransfer && e.dataTransfer.files[0];
    if (f) await loadFile(f);
  });
  wirePanZoom();
  wireDrawing();
}

async function loadFile(file) {
  const text = await file.text();
  const format = formatOfName(file.name) || sniffFormat(text);
  state.view = null;
  $('sample').value = '';
  loadText(text, format, file.name);
}

init();
