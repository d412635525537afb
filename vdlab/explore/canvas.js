// A frame's name, as the kernel writes it (vdlab.explore.engine._key): "name:step number"
// for each slider, in the sliders' order, the step number rounded half up. `steps` is
// the kernel's [[name, minimum, step, label, unit], ...] (the canvas' key_steps).
export function frameKey(values, steps) {
  return steps.map(([name, low, step]) =>
    name + ":" + Math.floor((values[name] - low) / step + 0.5)).join(",");
}

// The figure for those who cannot see it: a table of each curve's key values (the
// kernel's vdlab.figures.key_values of the frame it sent last).
const COLUMNS = [["panel", "panel"], ["curve", "curve"], ["from", "from"], ["to", "to"],
                 ["start", "first value"], ["end", "last value"], ["min", "min"],
                 ["max", "max"]];
function fillTable(table, rows) {
  table.replaceChildren();
  const caption = table.createCaption();
  caption.textContent = "The curves shown: their range of the horizontal axis and their values";
  const head = table.createTHead().insertRow();
  for (const [, title] of COLUMNS) {
    const th = document.createElement("th");
    th.scope = "col"; th.textContent = title; head.appendChild(th);
  }
  const body = table.createTBody();
  for (const row of rows) {
    const tr = body.insertRow();
    for (const [key] of COLUMNS) tr.insertCell().textContent = row[key];
  }
}

// Each slider's handle (noUiSlider's, role="slider") named as its label shows it, with
// the unit: "L (m)". Views come and go (a re-rendered output), so every new one is named.
function nameHandles(model) {
  const mine = model.get("slider_class");
  for (const [name, , , label] of model.get("key_steps")) {
    for (const handle of document.querySelectorAll(`.${mine}--${name} .noUi-handle`)) {
      if (handle.getAttribute("aria-label") !== label) handle.setAttribute("aria-label", label);
    }
  }
}

function render({ model, el }) {
  const summary = document.createElement("div");  // a line of results above the figure
  summary.className = "vdlab-live-summary widget-html-content";
  el.appendChild(summary);
  // What a screen reader announces: the summary once the hand lets go of a slider (or a
  // key moved it), not at every frame of a drag.
  const status = document.createElement("div");
  status.className = "vdlab-live-status";
  status.setAttribute("role", "status");
  status.setAttribute("aria-live", "polite");
  el.appendChild(status);
  const canvas = document.createElement("canvas");
  canvas.className = "vdlab-live-canvas";
  canvas.dataset.frames = "0";
  canvas.setAttribute("role", "img");
  el.appendChild(canvas);
  const details = document.createElement("details");
  details.className = "vdlab-live-describe";
  const opener = document.createElement("summary");
  opener.textContent = "Describe the figure: a table of the curves' key values";
  const table = document.createElement("table");
  details.append(opener, table);
  el.appendChild(details);
  let announce = false;  // a slider's value was set (let go, a key): say the result
  // A slider's view drawn anew adds elements and then gets its classes; a drag changes
  // only texts (the readout) and this view's own summary and table: those need no
  // naming (the page looked through the whole document for handles at every frame).
  const mine = model.get("slider_class");
  const names = (r) => r.type === "attributes"
    ? String(r.target.getAttribute("class") || "").includes(mine)
    : !el.contains(r.target) &&
      [...r.addedNodes].some((node) => node.nodeType === Node.ELEMENT_NODE);
  const naming = new MutationObserver((records) => {
    if (records.some(names)) nameHandles(model);
  });
  naming.observe(document.body, { childList: true, subtree: true, attributes: true,
                                  attributeFilter: ["class"] });
  nameHandles(model);
  const ctx = canvas.getContext("2d");
  let background = null, loading = false, queued = false, frames = 0, fresh = true;

  const view = (name) => {
    const v = model.get(name);
    return v && v.byteLength ? v : null;
  };
  function loadBackground() {
    const v = view("background");
    if (!v) return;
    const bytes = new Uint8Array(v.buffer, v.byteOffset, v.byteLength);
    const url = URL.createObjectURL(new Blob([bytes], { type: "image/png" }));
    const next = new Image();
    loading = true;  // never draw new curves on the old axes
    next.onload = () => {
      URL.revokeObjectURL(url); background = next; loading = false; schedule();
    };
    next.onerror = () => { URL.revokeObjectURL(url); loading = false; };
    next.src = url;
  }
  function schedule() {
    if (!queued) { queued = true; requestAnimationFrame(draw); }
  }
  function drawLine(c, xy, start) {
    ctx.save();
    if (c.clip) { ctx.beginPath(); ctx.rect(...c.clip); ctx.clip(); }
    ctx.globalAlpha = c.alpha;
    if (c.lw > 0) {
      ctx.strokeStyle = c.color; ctx.lineWidth = c.lw; ctx.setLineDash(c.dash);
      ctx.lineJoin = "round"; ctx.lineCap = c.dash.length ? "butt" : "round";
      ctx.beginPath();
      let pen = false;
      for (let i = 0; i < c.n; i++) {
        const x = xy[start + 2 * i], y = xy[start + 2 * i + 1];
        if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
        if (pen) ctx.lineTo(x, y); else { ctx.moveTo(x, y); pen = true; }
      }
      ctx.stroke();
    }
    if (c.marker) {
      ctx.setLineDash([]); ctx.fillStyle = c.mfc; ctx.strokeStyle = c.mec; ctx.lineWidth = 1;
      for (let i = 0; i < c.n; i++) {
        const x = xy[start + 2 * i], y = xy[start + 2 * i + 1];
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        ctx.beginPath(); ctx.arc(x, y, c.ms, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      }
    }
    ctx.restore();
  }
  function wrap(text, width) {
    const out = [];
    for (const para of text.split("\n")) {
      let line = "";
      for (const word of para.split(" ")) {
        const trial = line ? line + " " + word : word;
        if (width > 0 && line && ctx.measureText(trial).width > width) {
          out.push(line); line = word;
        } else line = trial;
      }
      out.push(line);
    }
    return out;
  }
  function drawText(t) {
    if (!t.s) return;
    ctx.save();
    ctx.font = `${t.weight} ${t.size}px "DejaVu Sans", Verdana, sans-serif`;
    ctx.fillStyle = t.color; ctx.textAlign = t.ha; ctx.textBaseline = "middle";
    const lines = wrap(t.s, t.wrap), step = 1.25 * t.size, height = step * lines.length;
    const top = t.va === "top" ? t.y : t.va === "bottom" || t.va === "alphabetic" ? t.y - height
                : t.y - height / 2;
    if (t.box) {
      const width = Math.max(...lines.map((l) => ctx.measureText(l).width));
      const left = t.ha === "left" ? t.x : t.ha === "right" ? t.x - width : t.x - width / 2;
      const pad = 0.4 * t.size;
      ctx.fillStyle = t.box.fc; ctx.strokeStyle = t.box.ec; ctx.lineWidth = 1;
      ctx.fillRect(left - pad, top - pad, width + 2 * pad, height + 2 * pad);
      ctx.strokeRect(left - pad, top - pad, width + 2 * pad, height + 2 * pad);
      ctx.fillStyle = t.color;
    }
    lines.forEach((l, i) => ctx.fillText(l, t.x, top + step * (i + 0.5)));
    ctx.restore();
  }
  const floats = (v) => v && v.byteLength
    ? new Float32Array(v.buffer.slice(v.byteOffset, v.byteOffset + v.byteLength))
    : new Float32Array(0);
  // Frames by the sliders' step numbers: the synced one, and those the kernel sends
  // ahead (the values next to the slider last reached). Each belongs to one background
  // ("gen"); a newer background makes them all stale.
  const LIMIT = 1000;  // frames kept (12-32 kB each); the oldest go first
  let gen = -1, synced = null, shown = null;
  const drawn = { frame: {}, background: null };
  const kept = new Map();  // in the order they came
  function keep(key, g, frame) {
    if (g > gen) { gen = g; kept.clear(); }
    if (g < gen || !key) return;
    kept.delete(key);
    if (kept.size >= LIMIT) kept.delete(kept.keys().next().value);
    kept.set(key, frame);
  }
  function draw() {
    queued = false;
    if (fresh) {  // the synced frame changed
      fresh = false;
      synced = { key: model.get("key"), gen: model.get("gen"), lines: model.get("lines"),
                 texts: model.get("texts"), summary: model.get("summary"),
                 xy: floats(view("points")) };
      keep(synced.key, synced.gen, synced);
    }
    if (loading || !background || !synced) return;
    const frame = (model.get("gen") === gen && kept.get(handKey())) || synced;
    const width = model.get("width"), height = model.get("height");
    const ratio = window.devicePixelRatio || 1;
    const w = Math.round(width * ratio), h = Math.round(height * ratio);
    // the same values, choices and background: the same picture (the synced copy of a
    // frame drawn from the store, say), not a new frame
    const same = frame === drawn.frame ||
      (frame.key && frame.key === drawn.frame.key && frame.gen === drawn.frame.gen);
    if (same && background === drawn.background && w === canvas.width && h === canvas.height) {
      return;
    }
    drawn.frame = frame; drawn.background = background;
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w; canvas.height = h;
      canvas.style.width = width + "px"; canvas.style.height = height + "px";
    }
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.drawImage(background, 0, 0, width, height);
    let start = 0;
    for (const c of frame.lines) { drawLine(c, frame.xy, start); start += 2 * c.n; }
    for (const t of frame.texts) drawText(t);
    if (frame.summary !== shown) { shown = frame.summary; summary.innerHTML = shown; }
    if (!dragging()) describe();
    if (announce && frame.key === handKey()) {
      announce = false; status.textContent = (summary.textContent || "").trim();
    }
    if (frame.key === handKey()) el.classList.remove("vdlab-live-lagging");  // caught up
    // for tests and benchmarks: frames drawn, the values shown, frames drawn from the
    // store (not the synced frame), and of those the frames that were sent ahead
    frames += 1;
    canvas.dataset.frames = String(frames);
    canvas.dataset.key = frame.key;
    if (frame !== synced) canvas.dataset.kept = String(+(canvas.dataset.kept || 0) + 1);
    if (frame.ahead) canvas.dataset.ahead = String(+(canvas.dataset.ahead || 0) + 1);
  }
  // The sliders drive the kernel directly. ipywidgets' own sync of a slider dragged
  // with continuous_update costs the page about 20 ms per mouse move (a message, its
  // echo, the view updated again: 25 moves/s at most on a 2-core machine), and keeps
  // one message in flight until the kernel goes idle. So the explorers' sliders sync
  // only when let go (or moved by a key), and this script follows the drag itself:
  // noUiSlider's "slide" event gives the value under the hand, and every slider's
  // value goes to the kernel as one custom message. The next goes as soon as a frame
  // answers, with at most IN_FLIGHT unanswered.
  // The kernel also sends, unasked, the frames for the values next to the slider last
  // reached (send_ahead): a move onto one of them is drawn at once, with no message.
  const IN_FLIGHT = 2, PATIENCE = 1000;  // [ms] an unanswered request is given up after
  let sent = 0, wanted = false, lastSend = 0, touched = null, asked = null;
  let seen = 0, acked = 0;  // the last frame ahead that came, and the last one told
  const sliders = new Map(), live = {}, hooked = new WeakSet();
  function handValues() {
    const values = {};
    for (const [name, m] of sliders) values[name] = name in live ? live[name] : m.get("value");
    return values;
  }
  const handKey = () => frameKey(handValues(), model.get("key_steps"));
  let held = false;  // a pointer or a hand holds a slider's handle (noUiSlider's start..end)
  const dragging = () => held;
  // The picture in words, for the frame shown: the results and the values they are for
  // (the canvas' label), and the table of the curves' key values. While a hand drags they
  // wait: nobody reads them then, and the page rewrote both at every frame.
  let tableRows = null;
  function describe() {
    const rows = model.get("table") || [];
    if (rows !== tableRows) { tableRows = rows; fillTable(table, rows); }
    if (!drawn.frame.lines) return;  // no frame drawn yet: no label
    const values = handValues();
    const said = model.get("key_steps").map(([name, , , , unit]) =>
      name + " = " + String(Number(Number(values[name]).toPrecision(4))) + (unit ? " " + unit : ""))
      .join(", ");
    const words = (summary.textContent || "").trim();
    const label = (words ? words + ". " : "") + "Values: " + said + ".";
    if (canvas.getAttribute("aria-label") !== label) canvas.setAttribute("aria-label", label);
  }
  model.on("change:table", () => { if (!dragging()) describe(); });
  describe();  // the table now; the label comes with the first frame drawn
  function pump() {
    if (wanted && kept.has(handKey())) wanted = false;  // arrived ahead meanwhile
    const waiting = sent - model.get("answered");
    if (!wanted || (waiting >= IN_FLIGHT && performance.now() - lastSend < PATIENCE)) return;
    wanted = false; sent += 1; lastSend = performance.now(); acked = seen;
    asked = handKey();
    model.send({ type: "values", seq: sent, values: handValues(), seen });
    canvas.dataset.asked = String(sent);
    lagging(false);
  }
  function want() {
    schedule();
    const key = handKey();
    // a key press moves the slider, then syncs its value: the same values twice, asked once
    const onItsWay = key === asked && sent > model.get("answered");
    if (!kept.has(key) && !onItsWay) { wanted = true; pump(); }
  }
  // A figure behind its sliders says so: it fades when a request waits, the figure is
  // not for the sliders' values, and no answer has come for LAG (a slow function of your
  // own, a kernel busy with a cell). JupyterLab's kernel indicator does not show such
  // waits (jupyter-config/labconfig).
  const LAG = 300;  // [ms]
  let lagTimer = null;
  function lagging(answer) {
    const waiting = sent > model.get("answered");
    if (answer || !waiting) {
      clearTimeout(lagTimer); lagTimer = null;
      el.classList.remove("vdlab-live-lagging");
    }
    if (waiting && lagTimer === null) {
      lagTimer = setTimeout(() => {
        lagTimer = null;
        const behind = drawn.frame.key !== handKey();
        if (sent > model.get("answered") && behind) el.classList.add("vdlab-live-lagging");
      }, LAG);
    }
  }
  // A slider's noUiSlider exists once its view is drawn (and again when redrawn):
  // hook it when a pointer, a hand or a key first reaches it.
  function hook(event) {
    const mine = model.get("slider_class");
    const box = event.target.closest && event.target.closest("." + mine);
    const target = box && box.querySelector(".noUi-target");
    const api = target && target.noUiSlider;
    // a slider's classes: slider_class, and slider_class + "--" + its parameter's name
    const tag = box && [...box.classList].find((c) => c.startsWith(mine + "--"));
    const name = tag && tag.slice(mine.length + 2);
    if (!api || !sliders.has(name)) return;
    if (name !== touched) {  // the kernel sends frames ahead for this slider from now on
      touched = name;
      // a page that has only the synced frame (reloaded, or a second view) needs them all
      model.send({ type: "touch", name, fresh: kept.size <= 1 });
    }
    if (hooked.has(api)) return;
    hooked.add(api);
    api.on("slide.vdlab", (values, handle) => { live[name] = Number(values[handle]); want(); });
    api.on("start.vdlab", () => { held = true; });
    api.on("end.vdlab", () => { held = false; describe(); });  // the words catch up
  }
  // a pointer over a slider is a hand about to take it: the frames ahead start then
  const reached = ["pointerover", "pointerdown", "mousedown", "touchstart", "focusin"];
  for (const type of reached) document.addEventListener(type, hook, true);
  (async () => {
    const refs = model.get("controls") || {};
    for (const [name, ref] of Object.entries(refs)) {
      const m = await model.widget_manager.get_model(String(ref).replace("IPY_MODEL_", ""));
      sliders.set(name, m);
      // let go, a key, a typed value or Python: the slider's own value is the newest
      m.on("change:value", () => { delete live[name]; announce = true; want(); });
    }
    sent = Math.max(sent, model.get("answered"));
  })();
  model.on("change:answered", () => { lagging(true); pump(); });
  model.on("msg:custom", (msg, buffers) => {
    if (!msg || msg.type !== "frames") return;
    seen = Math.max(seen, msg.n);
    if (seen - acked >= msg.ack) {  // the kernel sends a few frames ahead, then waits
      acked = seen;
      model.send({ type: "ack", seen });
    }
    canvas.dataset.received = String(+(canvas.dataset.received || 0) + msg.frames.length);
    const hand = handKey();
    msg.frames.forEach((f, i) => {
      keep(f.key, msg.gen, { key: f.key, gen: msg.gen, lines: f.lines, texts: f.texts,
                             summary: f.summary, xy: floats(buffers && buffers[i]),
                             ahead: true });
      if (f.key === hand) schedule();
    });
  });
  const changed = () => { fresh = true; schedule(); };
  for (const name of ["points", "lines", "texts", "summary", "key", "gen"]) {
    model.on("change:" + name, changed);
  }
  model.on("change:background", loadBackground);
  loadBackground();
  return () => {
    for (const type of reached) document.removeEventListener(type, hook, true);
    clearTimeout(lagTimer);
    naming.disconnect();
  };
}
export default { render };
