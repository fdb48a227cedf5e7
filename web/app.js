// landsite serve: the interactive map. Plain JavaScript, no build step. It draws the scenario in
// one SVG (the hazards as a single path, so that 12,000 of them stay fast), asks /api/solve when
// the map is clicked, and /api/verify while the proposed lander is dragged (FORMATS.md "Server
// API"). World coordinates are the scenario's (y up); #world maps them onto the screen.
'use strict';

// The map's styles, inside the SVG so that a downloaded picture looks the same.
const MAP_STYLE = `
  #world * { vector-effect: non-scaling-stroke; }
  #region { fill: #fff; stroke: #444; stroke-width: 1.5; }
  #hazards { fill: #7a7a7a; stroke: none; }
  #hazards-hit { fill: none; stroke: #e00000; stroke-width: 2.5; }
  .footprint { fill-opacity: 0.55; stroke: #111; stroke-width: 1; }
  .alternative .footprint { fill-opacity: 0.25; stroke-dasharray: 4 3; }
  .circle { fill: none; stroke: #000; stroke-width: 1; }
  .alternative .circle { stroke-opacity: 0.4; }
  #proposal .piece { fill: #ffd54f; fill-opacity: 0.15; stroke: #b07d00; stroke-width: 1.5;
                     stroke-dasharray: 5 3; cursor: move; }
  #proposal .piece.overlap { fill: #ff1744; fill-opacity: 0.8; stroke: #800; }
  #target { fill: none; stroke: #e00000; stroke-width: 2.5; }
  #scalebar-line { stroke: #000; stroke-width: 2; fill: none; }
  #scalebar-label { font: 12px sans-serif; }
`;

// Method colours until the server's method table gives them (`rgb`).
const FALLBACK_COLOURS = ['#1f5fd6', '#2e9e44', '#d6731f', '#8e3cc9', '#444444', '#c9306b'];

const state = {
  scenario: null,         // the document of GET /api/scenario
  landerRadius: 0,        // enclosing circle about F
  methods: [],            // [{name, rgb?, ...}]
  view: { s: 1, tx: 0, ty: 0 },  // screen = (s x + tx, -s y + ty)
  target: null,           // [x, y]
  records: [],            // [{method, json, text}] of the last solve
  proposal: null,         // {x, y, theta} of the draggable lander
  solveSeq: 0,            // answers to older clicks are dropped
};

const $ = (id) => document.getElementById(id);
const SVG_NS = 'http://www.w3.org/2000/svg';

function svgElement(tag, attrs, parent) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function showMessage(text, isError) {
  const m = $('message');
  m.textContent = text;
  m.className = isError ? 'error' : '';
}

// ---- The API ----------------------------------------------------------------------------

// GET when body is undefined, POST otherwise (a string is sent as it is). Resolves to
// {json, text}; rejects with the server's message for a status other than 200.
async function api(path, body) {
  const init = body === undefined ? {} : {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: typeof body === 'string' ? body : JSON.stringify(body),
  };
  const response = await fetch(path, init);
  const text = await response.text();
  let json = null;
  try { json = JSON.parse(text); } catch (e) { json = null; }
  if (!response.ok) throw new Error((json && json.error) || `HTTP ${response.status}`);
  return { json, text };
}

// ---- Geometry -----------------------------------------------------------------------------

function polygonPath(points) {
  const parts = new Array(points.length);
  for (let i = 0; i < points.length; ++i) parts[i] = points[i][0] + ' ' + points[i][1];
  return 'M' + parts.join('L') + 'Z';
}

// A shape of the scenario document (the shapes as given, which records index): a vertex list,
// or {outer, holes}.
function ringsOf(shape) {
  return Array.isArray(shape) ? [shape] : [shape.outer, ...shape.holes];
}

function signedArea(ring) {
  let a = 0;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    a += ring[j][0] * ring[i][1] - ring[i][0] * ring[j][1];
  }
  return a / 2;
}

// One subpath per ring, the outer ring counter-clockwise and the holes clockwise, so that the
// nonzero fill rule leaves the holes open where shapes overlap too.
function shapePath(shape, transform = (ring) => ring) {
  return ringsOf(shape).map((ring, i) => {
    const counterClockwise = signedArea(ring) > 0;
    const oriented = (i === 0) === counterClockwise ? ring : [...ring].reverse();
    return polygonPath(transform(oriented));
  }).join('');
}

function placed(points, pose) {
  const c = Math.cos(pose.theta), s = Math.sin(pose.theta);
  return points.map(([x, y]) => [c * x - s * y + pose.x, s * x + c * y + pose.y]);
}

function landerRadius(lander) {
  let r = 0;
  for (const shape of lander) {
    for (const [x, y] of ringsOf(shape)[0]) r = Math.max(r, Math.hypot(x, y));
  }
  return r;
}

function methodColour(name) {
  const i = state.methods.findIndex((m) => m.name === name);
  const m = state.methods[i];
  if (m && typeof m.rgb === 'number') return '#' + m.rgb.toString(16).padStart(6, '0');
  return FALLBACK_COLOURS[Math.max(i, 0) % FALLBACK_COLOURS.length];
}

// ---- View: pan, zoom, screen <-> world ----------------------------------------------------

function applyView() {
  const { s, tx, ty } = state.view;
  $('world').setAttribute('transform', `matrix(${s} 0 0 ${-s} ${tx} ${ty})`);
  drawScaleBar();
}

function fitView() {
  const box = $('map').getBoundingClientRect();
  const r = state.scenario.region;
  const w = r.max[0] - r.min[0], h = r.max[1] - r.min[1];
  const s = 0.92 * Math.min(box.width / w, box.height / h);
  state.view = {
    s,
    tx: box.width / 2 - s * (r.min[0] + w / 2),
    ty: box.height / 2 + s * (r.min[1] + h / 2),
  };
  applyView();
}

function toWorld(clientX, clientY) {
  const box = $('map').getBoundingClientRect();
  const { s, tx, ty } = state.view;
  return [(clientX - box.left - tx) / s, -(clientY - box.top - ty) / s];
}

function zoomAt(clientX, clientY, factor) {
  const box = $('map').getBoundingClientRect();
  const px = clientX - box.left, py = clientY - box.top;
  const v = state.view;
  v.tx = px - factor * (px - v.tx);
  v.ty = py - factor * (py - v.ty);
  v.s *= factor;
  applyView();
}

// A bar of 1, 2 or 5 x 10^k scenario units, about 120 pixels long, at the bottom left.
function drawScaleBar() {
  const box = $('map').getBoundingClientRect();
  const raw = 120 / state.view.s;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const length = [5, 2, 1].map((m) => m * p).find((l) => l <= raw) || p;
  const px = length * state.view.s, x0 = 16, y0 = box.height - 16;
  $('scalebar-line').setAttribute('d', `M${x0} ${y0 - 6}V${y0}H${x0 + px}V${y0 - 6}`);
  const label = $('scalebar-label');
  label.setAttribute('x', x0);
  label.setAttribute('y', y0 - 9);
  label.textContent = `${length} units`;
}

// ---- Drawing ------------------------------------------------------------------------------

function drawScenario() {
  const sc = state.scenario;
  const r = sc.region;
  const region = $('region');
  region.setAttribute('x', r.min[0]);
  region.setAttribute('y', r.min[1]);
  region.setAttribute('width', r.max[0] - r.min[0]);
  region.setAttribute('height', r.max[1] - r.min[1]);
  $('hazards').setAttribute('d', sc.hazards.map((h) => shapePath(h)).join(''));
  $('hazards-hit').setAttribute('d', '');
  $('scenario-name').textContent =
      `${sc.name || 'unnamed scenario'}: ${sc.hazards.length} hazards`;
  state.landerRadius = landerRadius(sc.lander);
}

function drawTarget() {
  const t = state.target;
  if (!t) { $('target').setAttribute('d', ''); return; }
  const a = 0.25 * state.landerRadius;
  $('target').setAttribute('d', `M${t[0] - a} ${t[1] - a}L${t[0] + a} ${t[1] + a}` +
                                `M${t[0] - a} ${t[1] + a}L${t[0] + a} ${t[1] - a}`);
}

// One footprint and its enclosing circle, in a group that says which pose it shows.
function drawFootprint(parent, pose, colour, cls, method) {
  const g = svgElement('g', { class: cls, 'data-method': method, 'data-x': pose.x,
                              'data-y': pose.y, 'data-theta': pose.theta }, parent);
  const d = state.scenario.lander.map((shape) => shapePath(shape, (r) => placed(r, pose))).join('');
  svgElement('path', { class: 'footprint', d, fill: colour }, g);
  svgElement('circle', { class: 'circle', cx: pose.x, cy: pose.y, r: state.landerRadius }, g);
  return g;
}

function drawResults() {
  const results = $('results');
  results.replaceChildren();
  // Alternatives first, so that the chosen poses are drawn over them.
  for (const { method, json } of state.records) {
    (json.alternatives || []).forEach((alt, i) => {
      drawFootprint(results, alt, methodColour(method), 'alternative', method).dataset.rank = i + 1;
    });
  }
  for (const { method, json } of state.records) {
    if (json.pose) drawFootprint(results, json.pose, methodColour(method), 'result', method);
  }
}

const fmt = (v, digits) => (v === null || v === undefined ? '-' : Number(v).toFixed(digits));

function showRecords() {
  const table = $('record-table');
  table.replaceChildren();
  const head = table.insertRow();
  for (const h of ['method', 'status', 'offset', 'bound', 'clearance', 'ms']) {
    const th = document.createElement('th');
    th.textContent = h;
    head.appendChild(th);
  }
  for (const { method, json } of state.records) {
    const row = table.insertRow();
    row.dataset.method = method;
    for (const v of [method, json.status, fmt(json.offset, 4) + (json.offset_pct !== null ?
                     ` (${fmt(json.offset_pct, 2)}%)` : ''), fmt(json.bound, 4),
                     fmt(json.clearance, 4), fmt(json.time_ms, 2)]) {
      row.insertCell().textContent = v;
    }
  }
  $('record').textContent = state.records.map((r) => r.text).join('\n');
  $('download-record').disabled = state.records.length === 0;
}

function drawProposal(overlapPieces) {
  const g = $('proposal');
  g.replaceChildren();
  const p = state.proposal;
  if (!p) return;
  g.setAttribute('data-x', p.x);
  g.setAttribute('data-y', p.y);
  g.setAttribute('data-theta', p.theta);
  state.scenario.lander.forEach((piece, i) => {
    const cls = overlapPieces && overlapPieces.has(i) ? 'piece overlap' : 'piece';
    svgElement('path', { class: cls, d: shapePath(piece, (r) => placed(r, p)), 'data-piece': i }, g);
  });
}

// ---- Solve and verify ---------------------------------------------------------------------

function solveOptions() {
  const body = {};
  const margin = $('margin').value.trim();
  const alternatives = $('alternatives').value.trim();
  const separation = $('separation').value.trim();
  if (margin !== '' && Number(margin) !== 0) body.margin = Number(margin);
  if (alternatives !== '' && Number(alternatives) !== 0) body.alternatives = Number(alternatives);
  if (separation !== '') body.separation = Number(separation);
  return body;
}

async function solveAt(target) {
  state.target = target;
  drawTarget();
  const seq = ++state.solveSeq;
  const choice = $('method').value;
  const methods = choice === 'compare' ? state.methods.map((m) => m.name) : [choice];
  const options = solveOptions();
  showMessage('solving...', false);
  try {
    const answers = await Promise.all(methods.map((method) =>
        api('/api/solve', { target, method, ...options })));
    if (seq !== state.solveSeq) return;
    state.records = answers.map((a, i) => ({ method: methods[i], json: a.json, text: a.text }));
    drawResults();
    showRecords();
    const first = state.records.find((r) => r.json.pose);
    showMessage(first ? '' : 'no safe pose for this target', false);
    if (first) setProposal({ ...first.json.pose });
  } catch (e) {
    if (seq === state.solveSeq) showMessage(e.message, true);
  }
}

// Live verify while dragging: one request in flight, and only the newest pose is sent next.
const verifier = { busy: false, pending: null };

function setProposal(pose) {
  state.proposal = pose;
  $('heading').value = (pose.theta * 180 / Math.PI).toFixed(1);
  drawProposal(null);
  verifier.pending = { ...pose };
  if (!verifier.busy) pumpVerify();
}

async function pumpVerify() {
  verifier.busy = true;
  while (verifier.pending) {
    const p = verifier.pending;
    verifier.pending = null;
    try {
      const { json } = await api('/api/verify', { pose: [p.x, p.y, p.theta] });
      if (!verifier.pending) showVerify(json);
    } catch (e) {
      showMessage(e.message, true);
    }
  }
  verifier.busy = false;
}

function showVerify(report) {
  const pieces = new Set(report.overlaps.map((o) => o.lander_piece));
  const hazards = [...new Set(report.overlaps.map((o) => o.hazard))];
  drawProposal(pieces);
  $('hazards-hit').setAttribute('d',
      hazards.map((h) => shapePath(state.scenario.hazards[h])).join(''));
  const status = $('verify-status');
  status.dataset.safe = String(report.safe);
  const clearance = report.clearance === null ? 'no hazards' : `clearance ${fmt(report.clearance, 4)}`;
  status.textContent = report.safe
      ? `safe, ${clearance}${report.in_region ? '' : ' (outside the region)'}`
      : `OVERLAPS: ${pieces.size} piece(s) on ${hazards.length} hazard(s)`;
}

// ---- Pointer: click sets the target, drag pans, drag on the lander moves it ---------------

const drag = { mode: null, startX: 0, startY: 0, moved: false, last: null, grab: null };

function onPointerDown(ev) {
  if (ev.button !== 0) return;
  const onLander = ev.target.classList && ev.target.classList.contains('piece');
  drag.mode = onLander ? 'lander' : 'pan';
  drag.startX = ev.clientX;
  drag.startY = ev.clientY;
  drag.moved = false;
  drag.last = [ev.clientX, ev.clientY];
  if (onLander) {
    const [wx, wy] = toWorld(ev.clientX, ev.clientY);
    drag.grab = [wx - state.proposal.x, wy - state.proposal.y];
  }
  $('map').setPointerCapture(ev.pointerId);
}

function onPointerMove(ev) {
  if (!drag.mode) return;
  if (Math.hypot(ev.clientX - drag.startX, ev.clientY - drag.startY) > 3) drag.moved = true;
  if (drag.mode === 'pan') {
    state.view.tx += ev.clientX - drag.last[0];
    state.view.ty += ev.clientY - drag.last[1];
    applyView();
  } else if (drag.moved) {
    const [wx, wy] = toWorld(ev.clientX, ev.clientY);
    setProposal({ x: wx - drag.grab[0], y: wy - drag.grab[1], theta: state.proposal.theta });
  }
  drag.last = [ev.clientX, ev.clientY];
}

function onPointerUp(ev) {
  if (!drag.mode) return;
  const wasClick = drag.mode === 'pan' && !drag.moved;
  if (drag.mode === 'lander' && drag.moved) onPointerMove(ev);
  drag.mode = null;
  if (wasClick) solveAt(toWorld(ev.clientX, ev.clientY));
}

function onWheel(ev) {
  ev.preventDefault();
  const onLander = ev.target.classList && ev.target.classList.contains('piece');
  if (ev.shiftKey && onLander && state.proposal) {
    const step = (ev.deltaY || ev.deltaX) > 0 ? -5 : 5;
    setProposal({ ...state.proposal, theta: state.proposal.theta + step * Math.PI / 180 });
    return;
  }
  zoomAt(ev.clientX, ev.clientY, ev.deltaY > 0 ? 1 / 1.2 : 1.2);
}

// ---- Files: upload a scenario, download the record and the picture ------------------------

async function loadScenario() {
  const { json } = await api('/api/scenario');
  state.scenario = json;
  state.target = null;
  state.records = [];
  state.proposal = null;
  drawScenario();
  drawTarget();
  drawResults();
  showRecords();
  drawProposal(null);
  $('verify-status').textContent = 'no pose proposed';
  $('verify-status').dataset.safe = '';
  fitView();
}

async function onUpload(ev) {
  const file = ev.target.files[0];
  if (!file) return;
  const text = await file.text();
  try {
    const { json } = await api('/api/scenario', text);
    await loadScenario();
    const warnings = json.warnings.length ? ` (warnings: ${json.warnings.join('; ')})` : '';
    showMessage(`loaded ${file.name}: ${json.hazards} hazards${warnings}`, false);
  } catch (e) {
    // As the command line says it: the file, then the item and the reason.
    showMessage(`${file.name}: ${e.message}`, true);
  }
  ev.target.value = '';
}

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function downloadSvg() {
  const svg = $('map').cloneNode(true);
  const box = $('map').getBoundingClientRect();
  svg.setAttribute('width', Math.round(box.width));
  svg.setAttribute('height', Math.round(box.height));
  svg.setAttribute('viewBox', `0 0 ${Math.round(box.width)} ${Math.round(box.height)}`);
  svg.removeAttribute('id');
  download('landing.svg', 'image/svg+xml',
           '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(svg));
}

// ---- Start --------------------------------------------------------------------------------

async function start() {
  $('map-style').textContent = MAP_STYLE;
  const map = $('map');
  map.addEventListener('pointerdown', onPointerDown);
  map.addEventListener('pointermove', onPointerMove);
  map.addEventListener('pointerup', onPointerUp);
  map.addEventListener('wheel', onWheel, { passive: false });
  window.addEventListener('resize', () => state.scenario && drawScaleBar());
  $('upload').addEventListener('change', onUpload);
  $('download-record').addEventListener('click', () =>
      download('record.json', 'application/json', $('record').textContent + '\n'));
  $('download-svg').addEventListener('click', downloadSvg);
  $('heading').addEventListener('change', () => {
    const deg = Number($('heading').value);
    if (state.proposal && Number.isFinite(deg)) {
      setProposal({ ...state.proposal, theta: deg * Math.PI / 180 });
    }
  });
  try {
    const { json } = await api('/api/methods');
    state.methods = json.methods;
    const select = $('method');
    for (const name of [...state.methods.map((m) => m.name), 'compare']) {
      const option = document.createElement('option');
      option.value = option.textContent = name;
      select.appendChild(option);
    }
    await loadScenario();
    document.body.dataset.ready = 'true';
  } catch (e) {
    showMessage(e.message, true);
  }
}

start();
