// The benchdragon explorer page: edits a scene's RON text (directly or
// through the controls and the spline's draggable points), asks the server
// to run it with the analytic model after every change (debounced), and
// draws the compact binary result (see src/serve/drawing.rs for its layout).
// `window.bd` holds the page's state, for people and for the browser tests.
"use strict";

const $ = (id) => document.getElementById(id);
const NUM = String.raw`(-?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)`;
const DEBOUNCE_MS = 150;

const bd = {
  client: Math.random().toString(36).slice(2) + Date.now().toString(36),
  sceneId: null, // catalog id of the open scene, or null
  stem: "untitled",
  seq: 0, // last edit sent
  shown: 0, // edit whose result is drawn
  answered: 0, // last edit answered (result or error)
  result: null, // {header, pos, ratio, path}
  error: null, // last error body, or null
  t: 0,
  playing: false,
  view: null, // {cx, cy, scale} world centre (m) and pixels per metre
  engine: null, // {state, fraction, done, error}
};
window.bd = bd;

// The fields people change most: a label and a pattern whose group 1 is the number.
const CONTROLS = [
  ["pitch", "pitch (m)", String.raw`\bpitch\s*:\s*` + NUM, 0.01],
  ["speed", "head speed (m/s)", String.raw`\bspeed\s*:\s*` + NUM, 0.1],
  ["start", "start (turns)", String.raw`\bTurn\(\s*` + NUM, 0.5],
  ["end", "time end (s)", String.raw`\btime\s*:\s*\([^)]*?\bend\s*:\s*` + NUM, 10],
  ["ratio", "S-curve ratio", String.raw`\bratio\s*:\s*` + NUM, 0.1],
  ["entry_radius", "entry radius (m)", String.raw`\bentry_radius\s*:\s*(?:Some\(\s*)?` + NUM, 0.1],
  ["circle_radius", "circle radius (m)", String.raw`\bcircle_radius\s*:\s*` + NUM, 0.1],
  ["radius", "formation radius (m)", String.raw`\bradius\s*:\s*` + NUM, 0.5],
  ["laps", "laps", String.raw`\blaps\s*:\s*` + NUM, 0.5],
];

// The first match of `pattern` in `text` not inside a `//` comment, with indices.
function findField(text, pattern) {
  const re = new RegExp(pattern, "dg");
  let m;
  while ((m = re.exec(text)) !== null) {
    const lineStart = text.lastIndexOf("\n", m.index) + 1;
    if (!text.slice(lineStart, m.index).includes("//")) return m;
  }
  return null;
}

function replaceRange(text, [a, b], value) {
  return text.slice(0, a) + value + text.slice(b);
}

function fmt(x) {
  return String(Math.round(x * 1000) / 1000);
}

// ---- the editor ----
const editor = $("editor");

function setText(text) {
  const top = editor.scrollTop;
  editor.value = text;
  editor.scrollTop = top;
  textChanged();
}

function textChanged() {
  updateGutter();
  syncControls();
  schedule();
}

function updateGutter() {
  const lines = Math.min(editor.value.split("\n").length, 20000);
  const g = $("gutter");
  const bad = bd.error && bd.error.line;
  let html = "";
  for (let i = 1; i <= lines; i++) html += `<div${i === bad ? ' class="bad"' : ""} data-line="${i}">${i}</div>`;
  g.innerHTML = html;
  g.scrollTop = editor.scrollTop;
}
editor.addEventListener("scroll", () => ($("gutter").scrollTop = editor.scrollTop));
editor.addEventListener("input", textChanged);

function buildControls() {
  const box = $("controls");
  box.innerHTML = "";
  for (const [id, label, pattern, step] of CONTROLS) {
    const m = findField(editor.value, pattern);
    if (!m) continue;
    const l = document.createElement("label");
    l.textContent = label;
    l.htmlFor = "ctl-" + id;
    const input = document.createElement("input");
    input.type = "number";
    input.id = "ctl-" + id;
    input.step = step;
    input.value = m[1];
    input.addEventListener("input", () => {
      if (input.value === "" || !isFinite(Number(input.value))) return;
      const cur = findField(editor.value, pattern);
      if (!cur) return;
      setText(replaceRange(editor.value, cur.indices[1], input.value));
    });
    box.append(l, input);
  }
}

function syncControls() {
  for (const [id, , pattern] of CONTROLS) {
    const input = $("ctl-" + id);
    if (!input || document.activeElement === input) continue;
    const m = findField(editor.value, pattern);
    if (m) input.value = m[1];
  }
}

// The spline's points as written: [{x, y, ix: [a, b], iy: [a, b]}], or null.
function splinePoints() {
  const text = editor.value;
  const list = findField(text, String.raw`\bpoints\s*:\s*\[([^\]]*)\]`);
  if (!list) return null;
  const base = list.indices[1][0];
  const re = new RegExp(String.raw`\(\s*` + NUM + String.raw`\s*,\s*` + NUM + String.raw`\s*\)`, "dg");
  const out = [];
  let m;
  while ((m = re.exec(list[1])) !== null) {
    out.push({
      x: Number(m[1]),
      y: Number(m[2]),
      ix: [base + m.indices[1][0], base + m.indices[1][1]],
      iy: [base + m.indices[2][0], base + m.indices[2][1]],
    });
  }
  return out;
}
bd.splinePoints = splinePoints;

function moveSplinePoint(k, x, y) {
  const pts = splinePoints();
  if (!pts || !pts[k]) return;
  const p = pts[k];
  // The later number first, so the earlier one's indices stay valid.
  let text = replaceRange(editor.value, p.iy, fmt(y));
  text = replaceRange(text, p.ix, fmt(x));
  setText(text);
}
bd.moveSplinePoint = moveSplinePoint;

// ---- talking to the server ----
let timer = null;
function schedule(delay = DEBOUNCE_MS) {
  clearTimeout(timer);
  timer = setTimeout(runNow, delay);
}

function headers() {
  const h = { "x-client": bd.client, "content-type": "text/plain; charset=utf-8" };
  if (bd.sceneId !== null) h["x-scene"] = String(bd.sceneId);
  return h;
}

async function runNow() {
  const seq = ++bd.seq;
  const text = editor.value;
  if (!text.trim()) return;
  let resp;
  try {
    resp = await fetch("/api/run", { method: "POST", headers: headers(), body: text });
  } catch (e) {
    if (seq === bd.seq) showError({ error: "the server did not answer: " + e, kind: "network" }, seq);
    return;
  }
  if (seq !== bd.seq) return; // a newer edit is on its way
  if (!resp.ok) {
    let body;
    try {
      body = await resp.json();
    } catch (e) {
      body = { error: `the server answered ${resp.status} without a JSON error`, kind: "internal" };
    }
    if (body.kind === "superseded") return;
    showError(body, seq);
    return;
  }
  const buf = await resp.arrayBuffer();
  if (seq !== bd.seq) return;
  try {
    bd.result = decode(buf);
  } catch (e) {
    showError({ error: "the drawing could not be read: " + e, kind: "internal" }, seq);
    return;
  }
  bd.error = null;
  $("error").textContent = "";
  bd.shown = bd.answered = seq;
  updateGutter();
  if (!bd.view) fitView();
  if (bd.wantT !== undefined) {
    bd.t = bd.wantT;
    delete bd.wantT;
  }
  const times = bd.result.header.times;
  if (times.length) bd.t = Math.min(Math.max(bd.t, times[0]), times[times.length - 1]);
  drawAll();
}

function showError(body, seq) {
  bd.error = body;
  bd.answered = seq;
  $("error").textContent = body.error + (bd.result ? "\n(the last good result is shown)" : "");
  updateGutter();
  drawSummary();
}

function decode(buf) {
  const magic = new TextDecoder().decode(new Uint8Array(buf, 0, 4));
  if (magic !== "BDR1") throw new Error("not a drawing");
  const dv = new DataView(buf);
  const n = dv.getUint32(4, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 8, n)));
  let off = 8 + n;
  const F = header.frames, H = header.handles;
  const pos = new Float32Array(buf, off, F * H * 2);
  off += F * H * 8;
  const ratio = new Float32Array(buf, off, H);
  off += H * 4;
  const path = new Float32Array(buf, off, header.path_points * 2);
  return { header, pos, ratio, path };
}

// ---- drawing ----
const view = $("view");

function sizeCanvas(c) {
  const r = c.getBoundingClientRect();
  const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
  if (c.width !== w || c.height !== h) {
    c.width = w;
    c.height = h;
  }
  return [w, h];
}

function fitView() {
  const r = bd.result;
  if (!r) return;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  const take = (arr) => {
    for (let i = 0; i + 1 < arr.length; i += 2) {
      x0 = Math.min(x0, arr[i]); x1 = Math.max(x1, arr[i]);
      y0 = Math.min(y0, arr[i + 1]); y1 = Math.max(y1, arr[i + 1]);
    }
  };
  take(r.path.length ? r.path : r.pos);
  if (!isFinite(x0)) return;
  const [w, h] = sizeCanvas(view);
  bd.view = { cx: (x0 + x1) / 2, cy: (y0 + y1) / 2, scale: 0.92 * Math.min(w / Math.max(x1 - x0, 1e-3), h / Math.max(y1 - y0, 1e-3)) };
}

// World (m) to canvas pixels and back.
function toPx(x, y) {
  const [w, h] = [view.width, view.height];
  return [w / 2 + (x - bd.view.cx) * bd.view.scale, h / 2 - (y - bd.view.cy) * bd.view.scale];
}
function toWorld(px, py) {
  const [w, h] = [view.width, view.height];
  return [bd.view.cx + (px - w / 2) / bd.view.scale, bd.view.cy - (py - h / 2) / bd.view.scale];
}
// A world point's position in the page (client coordinates), for the tests.
bd.clientOf = (x, y) => {
  const r = view.getBoundingClientRect();
  const [px, py] = toPx(x, y);
  return [r.left + px * (r.width / view.width), r.top + py * (r.height / view.height)];
};

// The frame pair and weight around time t.
function frameAt(t) {
  const times = bd.result.header.times;
  let i = 0;
  while (i + 1 < times.length && times[i + 1] <= t) i++;
  if (i + 1 >= times.length || times[i + 1] === times[i]) return [i, i, 0];
  return [i, i + 1, Math.min(1, Math.max(0, (t - times[i]) / (times[i + 1] - times[i])))];
}

function handleAt(frames, h) {
  const { pos, header } = bd.result;
  const H = header.handles;
  const [a, b, w] = frames;
  const ia = (a * H + h) * 2, ib = (b * H + h) * 2;
  return [pos[ia] * (1 - w) + pos[ib] * w, pos[ia + 1] * (1 - w) + pos[ib + 1] * w];
}

function drawView() {
  const [w, h] = sizeCanvas(view);
  const g = view.getContext("2d");
  g.clearRect(0, 0, w, h);
  const r = bd.result;
  if (!r || !bd.view) return;
  // The path.
  g.strokeStyle = "#bbb";
  g.lineWidth = 1;
  g.beginPath();
  for (let i = 0; i + 1 < r.path.length; i += 2) {
    const [px, py] = toPx(r.path[i], r.path[i + 1]);
    if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
  }
  g.stroke();
  const { header } = r;
  if (header.frames > 0) {
    const fr = frameAt(bd.t);
    const c = header.contact;
    const red = c && bd.t >= c.time - 1e-9 ? c.boards : null;
    const near = !c && header.clearance ? header.clearance.boards : null;
    for (let k = 0; k + 1 < header.handles && k < header.boards.length; k++) {
      const [len, width, hole] = header.boards[k];
      const p0 = handleAt(fr, k), p1 = handleAt(fr, k + 1);
      let ux = p1[0] - p0[0], uy = p1[1] - p0[1];
      const d = Math.hypot(ux, uy) || 1;
      ux /= d; uy /= d;
      const nx = -uy * width / 2, ny = ux * width / 2;
      const front = [p0[0] - ux * hole, p0[1] - uy * hole], back = [p0[0] + ux * (len - hole), p0[1] + uy * (len - hole)];
      const corners = [[front[0] + nx, front[1] + ny], [back[0] + nx, back[1] + ny], [back[0] - nx, back[1] - ny], [front[0] - nx, front[1] - ny]];
      g.beginPath();
      corners.forEach(([x, y], i) => { const [px, py] = toPx(x, y); if (i === 0) g.moveTo(px, py); else g.lineTo(px, py); });
      g.closePath();
      const hot = red && (k === red[0] || k === red[1]);
      const close = near && (k === near[0] || k === near[1]);
      g.fillStyle = hot ? "#e02020" : close ? "#f0a030" : k === 0 ? "#2a6df4" : "#9bb7e8";
      g.fill();
      g.strokeStyle = hot ? "#900" : "#3d5a8c";
      g.lineWidth = 0.6;
      g.stroke();
    }
    if (header.fastest) {
      const [x, y] = handleAt(fr, header.fastest.handle);
      const [px, py] = toPx(x, y);
      g.strokeStyle = "#8a2be2";
      g.lineWidth = 2;
      g.beginPath();
      g.arc(px, py, 7, 0, 2 * Math.PI);
      g.stroke();
    }
  }
  // The spline's points, draggable.
  const pts = splinePoints();
  if (pts) {
    for (const p of pts) {
      const [px, py] = toPx(p.x, p.y);
      g.fillStyle = "#0a7";
      g.beginPath();
      g.arc(px, py, 6, 0, 2 * Math.PI);
      g.fill();
    }
  }
  $("time-label").textContent = header.frames ? `t = ${bd.t.toFixed(2)} s` : "t = – s";
  const times = header.times;
  if (times.length > 1) {
    $("time").value = String(Math.round(1000 * (bd.t - times[0]) / (times[times.length - 1] - times[0])));
  }
}

function drawSummary() {
  const box = $("summary");
  const r = bd.result;
  if (!r) {
    box.innerHTML = bd.error ? "No result yet." : "Open a scene.";
    return;
  }
  const h = r.header;
  const parts = [];
  if (h.contact) {
    parts.push(`<span class="contact">first contact at t = <span id="contact-time">${h.contact.time.toFixed(6)}</span> s: boards ${h.contact.boards[0] + 1} and ${h.contact.boards[1] + 1}</span>`);
  } else if (h.study === "first_contact") {
    parts.push(`no contact up to time.end`);
  }
  if (h.clearance) {
    parts.push(`smallest clearance <span id="clearance">${h.clearance.gap.toFixed(4)}</span> m (boards ${h.clearance.boards[0] + 1} and ${h.clearance.boards[1] + 1}, t = ${h.clearance.t.toFixed(2)} s)`);
  } else if (!h.contact && h.frames) {
    parts.push(`no two boards within ${h.clearance_margin} m`);
  }
  if (h.fastest) {
    parts.push(`fastest handle ${h.fastest.handle} at ${h.fastest.speed.toFixed(4)} m/s (t = ${h.fastest.t.toFixed(2)} s, circled)`);
  }
  if (bd.error) parts.push(`<span class="stale">scene has an error: showing the last good result</span>`);
  box.innerHTML = `<b>${escapeHtml(h.name)}</b> (${h.study}): ` + parts.join("; ");
  const study = Object.assign({}, h.summary);
  for (const k of ["report", "scene", "name", "model", "handles", "samples", "study"]) delete study[k];
  $("study").textContent = h.frames && Object.keys(study).length <= 2 ? "" : JSON.stringify(study, null, 1);
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

// A line chart of series [[x, y], ...] with axis labels.
function chart(canvas, title, xlabel, series, opts = {}) {
  const [w, h] = sizeCanvas(canvas);
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, w, h);
  g.fillStyle = "#222";
  g.font = "11px sans-serif";
  g.fillText(title, 40, 12);
  g.fillText(xlabel, w - 8 - g.measureText(xlabel).width, h - 4);
  const all = series.flatMap((s) => s.points);
  if (!all.length) return;
  let x0 = Math.min(...all.map((p) => p[0])), x1 = Math.max(...all.map((p) => p[0]));
  let y0 = opts.y0 ?? Math.min(...all.map((p) => p[1])), y1 = Math.max(...all.map((p) => p[1]));
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1e-9 + Math.abs(y0) * 0.1;
  const L = 40, R = w - 8, T = 18, B = h - 18;
  const X = (x) => L + (x - x0) / (x1 - x0) * (R - L), Y = (y) => B - (y - y0) / (y1 - y0) * (B - T);
  g.strokeStyle = "#999";
  g.strokeRect(L, T, R - L, B - T);
  g.fillText(y1.toPrecision(3), 2, T + 8);
  g.fillText(y0.toPrecision(3), 2, B);
  for (const s of series) {
    g.strokeStyle = s.color;
    g.lineWidth = 1.5;
    g.beginPath();
    s.points.forEach(([x, y], i) => (i ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y))));
    g.stroke();
  }
}

function drawRatio() {
  const r = bd.result;
  const pts = r ? Array.from(r.ratio, (v, i) => [i, v]) : [];
  chart($("ratio"), "largest speed ÷ head speed, per handle", "handle", [{ points: pts, color: "#8a2be2" }]);
}

function drawCompare() {
  const e = bd.engine && bd.engine.done;
  const pts = e ? e.per_time.map(([t, p]) => [t, p]) : [];
  const sp = e ? e.per_time.map(([t, , v]) => [t, v]) : [];
  chart($("compare"), e ? "engine − analytic: position error (m, blue), speed error (m/s, red)" : "engine vs analytic (run the engine)", "t (s)",
    [{ points: pts, color: "#2a6df4" }, { points: sp, color: "#d33" }], { y0: 0 });
}

function drawAll() {
  drawView();
  drawSummary();
  drawRatio();
  drawCompare();
}
window.addEventListener("resize", drawAll);

// ---- time, play ----
$("time").addEventListener("input", () => {
  if (!bd.result) return;
  const times = bd.result.header.times;
  if (!times.length) return;
  bd.t = times[0] + (times[times.length - 1] - times[0]) * Number($("time").value) / 1000;
  drawView();
});
let lastFrame = null;
function tick(now) {
  if (!bd.playing) return;
  if (bd.result && bd.result.header.times.length > 1 && lastFrame !== null) {
    const times = bd.result.header.times;
    const span = times[times.length - 1] - times[0];
    bd.t += (now - lastFrame) / 1000 * span / 20; // the whole span in 20 s
    if (bd.t > times[times.length - 1]) bd.t = times[0];
    drawView();
  }
  lastFrame = now;
  requestAnimationFrame(tick);
}
$("play").addEventListener("click", () => {
  bd.playing = !bd.playing;
  $("play").textContent = bd.playing ? "pause" : "play";
  lastFrame = null;
  if (bd.playing) requestAnimationFrame(tick);
});

// ---- pan, zoom, drag the spline's points ----
let drag = null;
function eventPx(ev) {
  const r = view.getBoundingClientRect();
  return [(ev.clientX - r.left) * (view.width / r.width), (ev.clientY - r.top) * (view.height / r.height)];
}
view.addEventListener("mousedown", (ev) => {
  if (!bd.view) return;
  const [px, py] = eventPx(ev);
  const pts = splinePoints() || [];
  let best = -1, bestD = 10;
  pts.forEach((p, k) => {
    const [qx, qy] = toPx(p.x, p.y);
    const d = Math.hypot(qx - px, qy - py);
    if (d < bestD) { best = k; bestD = d; }
  });
  drag = best >= 0 ? { point: best } : { pan: [px, py, bd.view.cx, bd.view.cy] };
  ev.preventDefault();
});
window.addEventListener("mousemove", (ev) => {
  if (!drag) return;
  const [px, py] = eventPx(ev);
  if (drag.point !== undefined) {
    const [x, y] = toWorld(px, py);
    moveSplinePoint(drag.point, x, y);
    drawView();
  } else {
    const [sx, sy, cx, cy] = drag.pan;
    bd.view.cx = cx - (px - sx) / bd.view.scale;
    bd.view.cy = cy + (py - sy) / bd.view.scale;
    drawView();
  }
});
window.addEventListener("mouseup", () => (drag = null));
view.addEventListener("wheel", (ev) => {
  if (!bd.view) return;
  ev.preventDefault();
  const [px, py] = eventPx(ev);
  const [x, y] = toWorld(px, py);
  bd.view.scale *= Math.exp(-ev.deltaY * 0.001);
  const [nx, ny] = toWorld(px, py);
  bd.view.cx += x - nx;
  bd.view.cy += y - ny;
  drawView();
}, { passive: false });

// ---- the engine ----
async function runEngine() {
  if (bd.engine && bd.engine.controller) bd.engine.controller.abort();
  const controller = new AbortController();
  bd.engine = { state: "running", fraction: 0, done: null, error: null, controller };
  $("engine-cancel").disabled = false;
  $("engine-status").textContent = "waiting for the engine…";
  $("engine-progress").value = 0;
  drawCompare();
  const mine = bd.engine;
  try {
    const resp = await fetch("/api/engine", { method: "POST", headers: headers(), body: editor.value, signal: controller.signal });
    if (!resp.ok) {
      const body = await resp.json();
      throw Object.assign(new Error(body.error), { body });
    }
    const reader = resp.body.getReader();
    const dec = new TextDecoder();
    let buf = "";
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      buf += dec.decode(value, { stream: true });
      let nl;
      while ((nl = buf.indexOf("\n")) >= 0) {
        const msg = JSON.parse(buf.slice(0, nl));
        buf = buf.slice(nl + 1);
        engineMessage(mine, msg);
      }
    }
  } catch (e) {
    if (mine.state === "running") {
      mine.state = controller.signal.aborted ? "cancelled" : "error";
      mine.error = e.body || { error: String(e.message || e) };
      $("engine-status").textContent = mine.state === "cancelled" ? "engine run cancelled" : "engine: " + mine.error.error;
    }
  }
  if (mine.state === "running") {
    mine.state = "error";
    $("engine-status").textContent = "the engine's stream ended early";
  }
  $("engine-cancel").disabled = true;
}

function engineMessage(mine, msg) {
  if (msg.started) {
    $("engine-status").textContent = `engine running over t = ${msg.started.t0}…${msg.started.t1} s`;
  } else if (msg.progress !== undefined) {
    mine.fraction = msg.progress;
    $("engine-progress").value = msg.progress;
    $("engine-status").textContent = `engine at t = ${msg.t.toFixed(1)} s (${Math.round(100 * msg.progress)} %)`;
  } else if (msg.done) {
    mine.state = "done";
    mine.done = msg.done;
    $("engine-progress").value = 1;
    const d = msg.done;
    $("engine-status").innerHTML = `engine vs analytic over ${d.samples} samples: max position error <span id="engine-max-error">${d.max_position_error.toExponential(3)}</span> m (rms ${d.rms_position_error.toExponential(3)} m), max speed error ${d.max_speed_error.toExponential(3)} m/s`
      + (d.engine_contact_time !== null && d.engine_contact_time !== undefined ? `; contact at t = ${d.engine_contact_time.toFixed(3)} s (analytic ${d.analytic_contact_time.toFixed(3)} s)` : "");
    drawCompare();
  } else if (msg.error) {
    mine.state = msg.error.kind === "cancelled" ? "cancelled" : "error";
    mine.error = msg.error;
    $("engine-status").textContent = "engine: " + msg.error.error;
  }
}
$("engine-run").addEventListener("click", runEngine);
$("engine-cancel").addEventListener("click", () => {
  if (bd.engine && bd.engine.controller) {
    bd.engine.state = "cancelled";
    bd.engine.controller.abort();
    $("engine-status").textContent = "engine run cancelled";
    $("engine-cancel").disabled = true;
  }
});

// ---- downloads ----
function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}
$("download-scene").addEventListener("click", () => download(new Blob([editor.value], { type: "text/plain" }), bd.stem + ".ron"));
$("download-results").addEventListener("click", async () => {
  const resp = await fetch("/api/results", { method: "POST", headers: headers(), body: editor.value });
  if (!resp.ok) {
    const body = await resp.json();
    showError(body, bd.seq);
    return;
  }
  download(await resp.blob(), bd.stem + ".zip");
});

// ---- the scene list ----
async function openScene(entry) {
  const resp = await fetch(`/api/scenes/${entry.id}`);
  if (!resp.ok) {
    showError(await resp.json(), bd.seq);
    return;
  }
  const text = await resp.text();
  bd.sceneId = entry.id;
  bd.stem = entry.stem;
  bd.view = null;
  bd.result = null;
  bd.t = 0;
  bd.engine = null;
  $("engine-status").textContent = "";
  $("engine-progress").value = 0;
  for (const b of document.querySelectorAll("#scenes button")) b.classList.toggle("open", b.dataset.id === String(entry.id));
  editor.value = text;
  buildControls();
  updateGutter();
  schedule(0);
}
bd.openScene = (id) => openScene(bd.scenes.find((e) => e.id === id));

async function start() {
  const resp = await fetch("/api/scenes");
  bd.scenes = await resp.json();
  const box = $("scenes");
  for (const e of bd.scenes) {
    const b = document.createElement("button");
    b.textContent = e.stem;
    b.title = e.file;
    b.dataset.id = String(e.id);
    b.addEventListener("click", () => openScene(e));
    box.append(b);
  }
  const hash = new URLSearchParams(location.hash.slice(1));
  const wanted = hash.get("scene");
  if (hash.get("t") !== null && isFinite(Number(hash.get("t")))) bd.wantT = Number(hash.get("t"));
  const first = bd.scenes.find((e) => e.stem === wanted) || bd.scenes[0];
  if (first) await openScene(first);
  else drawAll();
  bd.ready = true;
}
start();
