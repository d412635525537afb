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

// The controls as a screen reader and a keyboard meet them (ipywidgets' DOM, reached by
// the classes the kernel gives them: slider_class + "--" + a slider's name, slider_class +
// "-choice" for a choice). Views come and go (a re-rendered output, a disabled control
// drawn anew), so every change of them is dressed again; setting an attribute to the
// value it has is skipped, so dressing twice changes nothing.
function set(node, name, value) {
  if (!node) return;
  if (value === null) { if (node.hasAttribute(name)) node.removeAttribute(name); }
  else if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}

// A slider's value as spoken: rounded to its step, with its unit ("3.05 m", "190000 N/m",
// "30°", "0.18" for a pure number). Digits without grouping: a screen reader says
// "190000" as one number, "190 000" not always.
const decimals = (step) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
export function spokenValue(value, step, unit) {
  let text = Number(value).toFixed(decimals(step));
  if (Number(text) === 0) text = (0).toFixed(decimals(step));  // no "-0.00"
  return !unit ? text : unit === "°" ? text + unit : text + " " + unit;
}

// Each slider's handle (noUiSlider's, role="slider"): named as its label shows it, with
// the unit ("L (m): length of the rod"); its value rounded to the step, with the unit
// (noUiSlider writes float noise and one decimal at every update: rewritten after it);
// off (the model's disabled) out of the Tab order, with the reason as its description;
// its editable readout named ("L value").
const voiced = new WeakSet();  // the noUiSliders whose updates are rewritten
function dressSliders(model) {
  const mine = model.get("slider_class");
  for (const [name, , step, label, unit] of model.get("key_steps")) {
    for (const box of document.querySelectorAll(`.${mine}--${name}`)) {
      const target = box.querySelector(".noUi-target");
      const handle = box.querySelector(".noUi-handle");
      if (!handle) continue;
      const off = !!target && target.hasAttribute("disabled");
      const why = off ? (box.querySelector(".widget-label") || {}).title || "not used now" : null;
      set(handle, "aria-label", label);
      set(handle, "aria-disabled", off ? "true" : null);
      set(handle, "tabindex", off ? "-1" : "0");
      set(handle, "aria-description", why);
      const readout = box.querySelector(".widget-readout");
      set(readout, "role", "textbox");
      set(readout, "aria-label", label.split(" (")[0] + " value");
      set(readout, "aria-disabled", off ? "true" : null);
      const api = target && target.noUiSlider;
      const say = (value) => {
        const number = String(Number(Number(value).toFixed(decimals(step))));
        set(handle, "aria-valuenow", number);
        set(handle, "aria-valuetext", spokenValue(value, step, unit));
      };
      if (!api) continue;
      const [low, high] = [api.options.range.min, api.options.range.max].map(Number);
      set(handle, "aria-valuemin", String(low));
      set(handle, "aria-valuemax", String(high));
      say(api.get(true));
      if (!voiced.has(api)) {
        voiced.add(api);
        api.on("update.vdlab-say", (_values, h, unencoded) => say(unencoded[h]));
      }
    }
  }
}

// Each choice (ipywidgets' ToggleButtons) as a radio group: named by its label, each
// option a radio that says whether it is checked, one Tab stop (the checked one) and the
// arrow keys to move the choice, as a radio group does; off with the reason as its
// description.
function dressChoices(model) {
  const mine = model.get("slider_class");
  for (const box of document.querySelectorAll(`.${mine}-choice`)) {
    const buttons = [...box.querySelectorAll("button")];
    if (!buttons.length) continue;
    const group = buttons[0].parentElement, label = box.querySelector(".widget-label");
    const name = label ? label.textContent.trim() : "";
    const off = buttons.every((b) => b.disabled);
    set(group, "role", "radiogroup");
    set(group, "aria-label", name || "choice");
    set(group, "aria-disabled", off ? "true" : null);
    set(group, "aria-description", off && label && label.title !== name ? label.title : null);
    const checked = buttons.find((b) => b.classList.contains("mod-active")) || buttons[0];
    for (const b of buttons) {
      set(b, "role", "radio");
      set(b, "aria-checked", String(b.classList.contains("mod-active")));
      set(b, "tabindex", b === checked ? "0" : "-1");
    }
  }
}

const dress = (model) => { dressSliders(model); dressChoices(model); };

// The arrow keys in a radio group: the next (previous) option that applies is chosen.
const ARROWS = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 };
function arrowKey(event, mine) {
  const b = event.target, box = b.closest && b.closest(`.${mine}-choice`);
  if (!box || !(event.key in ARROWS) || b.getAttribute("role") !== "radio") return false;
  const options = [...box.querySelectorAll("button")].filter((o) => !o.disabled);
  const next = options[(options.indexOf(b) + ARROWS[event.key] + options.length) % options.length];
  event.preventDefault();
  if (next && next !== b) { next.focus(); next.click(); }
  return true;
}

function render({ model, el }) {
  const summary = document.createElement("div");  // a line of results above the figure
  summary.className = "vdlab-live-summary widget-html-content";
  el.appendChild(summary);
  // What a screen reader announces (speak): the line above the figure once the values
  // rest, politely; what stopped the figure (an error in a student's function), at once.
  const status = document.createElement("div");
  status.className = "vdlab-live-status";
  status.setAttribute("role", "status");
  status.setAttribute("aria-live", "polite");
  const alarm = document.createElement("div");
  alarm.className = "vdlab-live-status";
  alarm.setAttribute("role", "alert");  // (aria-live assertive)
  el.append(status, alarm);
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
  // A control's view drawn anew adds elements and then gets its classes; one turned off or
  // on changes its "disabled" and its tooltip (a label's title); a choice made moves
  // "mod-active". A drag changes only texts (the readout) and this view's own summary
  // and table: those need no dressing (the page looked through the whole document for
  // handles at every frame).
  const mine = model.get("slider_class");
  const ours = `.${mine}, .${mine}-choice`;
  const names = (r) => r.type === "attributes"
    ? String(r.target.getAttribute("class") || "").includes(mine) ||
      !!(r.target.closest && r.target.closest(ours))
    : !el.contains(r.target) &&
      [...r.addedNodes].some((node) => node.nodeType === Node.ELEMENT_NODE);
  const naming = new MutationObserver((records) => {
    if (records.some(names)) dress(model);
  });
  naming.observe(document.body, { childList: true, subtree: true, attributes: true,
                                  attributeFilter: ["class", "disabled", "title"] });
  dress(model);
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
      fresh = false; syncs += 1;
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
      speak();  // (let go where the hand had been drawn already)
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
    speak();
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
  // Speaking (the status regions): once the values rest, SPEAK_AFTER after the last key
  // press, the drag let go or the choice made, and the figure shows them (the frame for
  // the hand's values; after a choice, a frame the kernel sent since), the line above the
  // figure is said, once: ten quick key presses say one sentence, not ten. A kernel that
  // has not answered SPEAK_WAIT later: what the figure shows is said.
  const SPEAK_AFTER = 400, SPEAK_WAIT = 3000;  // [ms]
  let speakFrom = null, syncs = 0, syncsBefore = null, speakTimer = null;
  function later(ms) { clearTimeout(speakTimer); speakTimer = setTimeout(speak, ms); }
  function toSpeak(choice) {
    speakFrom = performance.now() + SPEAK_AFTER;
    if (choice) syncsBefore = syncs;
    later(SPEAK_AFTER);
  }
  function speak() {
    if (speakFrom === null || dragging()) return;  // (the drag's end asks again)
    const wait = speakFrom - performance.now();
    if (wait > 0) { later(wait); return; }
    const shown = drawn.frame.key === handKey() && (syncsBefore === null || syncs > syncsBefore);
    if (!shown && wait > -SPEAK_WAIT) { later(SPEAK_WAIT + wait); return; }  // or a frame comes
    speakFrom = null; syncsBefore = null; clearTimeout(speakTimer);
    const words = (summary.textContent || "").trim();
    const error = !!summary.querySelector(".vdlab-live-error");
    (error ? alarm : status).textContent = words;
    (error ? status : alarm).textContent = "";
  }
  // a choice made (a click, a key on its radio): say the result once its frame comes
  function chosen(event) {
    const box = event.target.closest && event.target.closest(`.${mine}-choice`);
    if (!box) return;
    if (event.type === "keydown") arrowKey(event, mine);  // (its click comes here too)
    else if (event.target.closest("button")) toSpeak(true);
  }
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
    api.on("end.vdlab", () => { held = false; describe(); toSpeak(false); });  // the words catch up
  }
  // a pointer over a slider is a hand about to take it: the frames ahead start then
  const reached = ["pointerover", "pointerdown", "mousedown", "touchstart", "focusin"];
  for (const type of reached) document.addEventListener(type, hook, true);
  for (const type of ["click", "keydown"]) document.addEventListener(type, chosen, true);
  (async () => {
    const refs = model.get("controls") || {};
    for (const [name, ref] of Object.entries(refs)) {
      const m = await model.widget_manager.get_model(String(ref).replace("IPY_MODEL_", ""));
      sliders.set(name, m);
      // let go, a key, a typed value or Python: the slider's own value is the newest
      m.on("change:value", () => { delete live[name]; toSpeak(false); want(); });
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
    for (const type of ["click", "keydown"]) document.removeEventListener(type, chosen, true);
    clearTimeout(lagTimer); clearTimeout(speakTimer);
    naming.disconnect();
  };
}
export default { render };
