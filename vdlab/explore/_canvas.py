"""The live figure in the browser: all of the explorers' contact with the renderer.

Why not a PNG per frame (ipympl, or ``interact`` with an inline figure)? Each
frame then costs an Agg render and a PNG encoded in the kernel and decoded in
the browser, and ipympl adds a round trip in which the browser asks for the
frame. While a slider is dragged that chain, not the physics, sets the frame
rate (6-15 frames/s measured on a 2-core machine).

Here matplotlib still draws everything that stands still: axes, ticks, labels,
legends, grids and pinned ghosts, once, into a PNG (the *background*). What
moves, the artists marked ``animated=True`` (matplotlib's own convention for
blitting), is sent as numbers: each line's points already converted to pixels,
each text's position and string. A small script in the page paints the
background and draws the lines and texts over it on a <canvas>. A slider move
then costs the solve plus a few kilobytes of float32, and the browser draws in
well under a millisecond.

The page keeps the frames it has (up to a thousand, by the sliders' step
numbers and the background they belong to), and the kernel sends it, unasked,
the frames for the values next to the slider last reached (``send_ahead``; see
vdlab.explore.engine). A slider moved onto one of those is drawn at once, with
no message to the kernel; only the values the page does not have are asked for.

The widget is an ``anywidget.AnyWidget`` (public API only: ``_esm`` and traits
tagged ``sync=True``). It works in JupyterLab, Notebook 7 and Voila. Every
frame's data lives in synced traits, so a page that connects late (Voila, a
re-opened notebook) draws the current frame. ``tests/test_explore_canvas.py``
checks what this module relies on, in anywidget and in matplotlib.
"""

from __future__ import annotations

import io

import anywidget
import ipywidgets as widgets
import matplotlib as mpl
import numpy as np
import traitlets
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.colors import to_hex, to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.text import Text
from PIL import Image

# Pixels beyond this are off every canvas; clamping keeps float32 and canvas paths sane.
_FAR = 1e6

# matplotlib's dash patterns, in multiples of the line width (rcParams lines.*_pattern).
_DASHES = {"--": "lines.dashed_pattern", ":": "lines.dotted_pattern",
           "-.": "lines.dashdot_pattern"}
_VERTICAL = {"top": "top", "bottom": "bottom", "center": "middle", "center_baseline": "middle",
             "baseline": "alphabetic"}

_ESM = r"""
function render({ model, el }) {
  const summary = document.createElement("div");  // a line of results above the figure
  summary.className = "vdlab-live-summary widget-html-content";
  el.appendChild(summary);
  const canvas = document.createElement("canvas");
  canvas.className = "vdlab-live-canvas";
  canvas.dataset.frames = "0";
  el.appendChild(canvas);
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
  function handKey() {  // as the kernel writes it: "name:step number", in the sliders' order
    const values = handValues();
    return [...sliders].map(([name, m]) =>
      name + ":" + Math.round((values[name] - m.get("min")) / m.get("step"))).join(",");
  }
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
      m.on("change:value", () => { delete live[name]; want(); });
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
  };
}
export default { render };
"""


class LiveCanvas(anywidget.AnyWidget):
    """A figure drawn in the browser: a background picture plus live lines and texts."""

    _esm = _ESM
    # faded while the figure waits for the kernel (the script's lagging()); the fade is
    # slow so a short wait does not flicker, and the return is at once
    _css = """
    .vdlab-live-lagging .vdlab-live-canvas { opacity: 0.45; transition: opacity 0.3s; }
    .vdlab-live-lagging { cursor: progress; }
    """
    width = traitlets.Int(0).tag(sync=True)
    height = traitlets.Int(0).tag(sync=True)
    background = traitlets.Bytes(b"").tag(sync=True)  # PNG of everything that stands still
    lines = traitlets.List().tag(sync=True)           # style and length of each live line
    points = traitlets.Bytes(b"").tag(sync=True)      # their pixels: float32 x0, y0, x1, y1...
    texts = traitlets.List().tag(sync=True)           # live texts: string, place, style
    # The sliders whose moves the page sends straight to the kernel, and the last request
    # a frame answers (see the script: at most IN_FLIGHT requests wait for a frame).
    controls = traitlets.Dict().tag(sync=True, **widgets.widget_serialization)
    # The CSS class of those sliders; each also has the class slider_class + "--" + its name.
    slider_class = traitlets.Unicode("").tag(sync=True)
    answered = traitlets.Int(0).tag(sync=True)
    # One line of HTML above the figure (the model's summary): sent with the frame.
    summary = traitlets.Unicode("").tag(sync=True)
    # The sliders' step numbers this frame shows ("L:12,b:3"), and the number of the
    # background it is drawn on: the page keeps frames by them (send_ahead).
    key = traitlets.Unicode("").tag(sync=True)
    gen = traitlets.Int(0).tag(sync=True)


def attach(fig: Figure) -> LiveCanvas:
    """Give ``fig`` an Agg canvas for its backgrounds and return its live widget."""
    FigureCanvasAgg(fig)
    width, height = (int(round(v)) for v in fig.bbox.size)
    return LiveCanvas(width=width, height=height, layout={"width": f"{width}px"})


def live_artists(fig: Figure) -> list:
    """The artists that move: those marked animated, in drawing order."""
    found = [a for ax in fig.axes for a in ax.get_children() if a.get_animated()]
    found += [a for a in fig.texts if a.get_animated()]
    for artist in found:
        if not isinstance(artist, Line2D | Text):
            raise TypeError(f"a live artist must be a Line2D or a Text, got {artist!r}")
    return sorted(found, key=lambda a: a.get_zorder())


def draw_background(fig: Figure) -> bytes:
    """Draw everything except the live artists; return it as a PNG."""
    fig.canvas.draw()  # Figure.draw leaves out animated artists unless it is saving
    return _png(fig)


def _png(fig: Figure) -> bytes:
    pixels = np.asarray(fig.canvas.buffer_rgba())
    with io.BytesIO() as png:
        Image.fromarray(pixels).save(png, format="png", compress_level=1)
        return png.getvalue()


class Backgrounds:
    """An explorer figure's still part, drawn as little as possible.

    Drawing the whole figure again (ticks and labels are most of it) costs far more
    than a frame. So each set of axes (a panel and its twin) is drawn into a layer of
    its own, and the background is the figure's colour with the layers laid over it:
    when some axes' limits change only their layers are drawn again. A state
    ``(limits of each axes, size)`` drawn before comes from a cache of PNGs (Reset, a
    choice toggled back). A new size draws every layer and empties the cache.
    """

    CACHED = 24  # states kept, about 20 kB of PNG each

    def __init__(self, fig: Figure) -> None:
        self.fig = fig
        self._cache: dict[tuple, bytes] = {}
        self._drawn: tuple | None = None  # the state the layers show
        self._layers: dict[int, Image.Image] = {}  # panel -> its picture, transparent around
        # for tests and benchmarks: backgrounds made, layers drawn, states from the cache
        self.made = self.layers_drawn = self.cached = 0
        self._renderer: RendererAgg | None = None

    def _panels(self) -> list[list]:
        """The axes, grouped by panel: a twin shares its host's place."""
        panels: dict[tuple, list] = {}
        for ax in self.fig.axes:
            panels.setdefault(tuple(ax.get_position().bounds), []).append(ax)
        return list(panels.values())

    def png(self, state: tuple) -> bytes:
        self.made += 1
        if state in self._cache:
            self.cached += 1
            self._cache[state] = self._cache.pop(state)  # most recently used last
            return self._cache[state]
        old, panels = self._drawn, self._panels()
        if old is None or old[1:] != state[1:] or len(old[0]) != len(state[0]):
            self._cache.clear()
            self._layers.clear()
        limits = dict(zip(self.fig.axes, state[0], strict=True))
        was = dict(zip(self.fig.axes, old[0], strict=True)) if self._layers else {}
        for k, axes in enumerate(panels):
            if k not in self._layers or any(was.get(ax) != limits[ax] for ax in axes):
                self._layers[k] = self._layer(axes)
        self._drawn = state
        self._cache[state] = png = self._compose(len(panels))
        while len(self._cache) > self.CACHED:
            self._cache.pop(next(iter(self._cache)))
        return png

    def _layer(self, axes: list) -> Image.Image:
        width, height = self.fig.canvas.get_width_height()  # Agg's own size
        renderer = self._renderer
        if renderer is None or (renderer.width, renderer.height, renderer.dpi) != (
                width, height, self.fig.dpi):
            self._renderer = renderer = RendererAgg(width, height, self.fig.dpi)
        renderer.clear()  # transparent
        for ax in axes:
            ax.draw(renderer)  # leaves out the animated artists
        self.layers_drawn += 1
        return Image.fromarray(np.asarray(renderer.buffer_rgba()).copy())

    def _compose(self, n: int) -> bytes:
        colour = tuple(int(round(255 * c)) for c in to_rgba(self.fig.get_facecolor()))
        out = Image.new("RGBA", self.fig.canvas.get_width_height(), colour)
        for k in range(n):  # "over", in drawing order
            out.alpha_composite(self._layers[k])
        with io.BytesIO() as png:
            out.save(png, format="png", compress_level=1)
            return png.getvalue()


def _top_left(fig: Figure, xy: np.ndarray) -> np.ndarray:
    """matplotlib's display pixels (origin bottom left) -> canvas pixels (top left)."""
    out = np.clip(xy, -_FAR, _FAR)
    out[:, 1] = fig.bbox.height - out[:, 1]
    return out


def _clip(fig: Figure, artist) -> list | None:
    box = artist.get_clip_box() if artist.get_clip_on() else None
    if box is None:
        return None
    x0, y0, w, h = box.bounds
    return [x0, fig.bbox.height - y0 - h, w, h]


def _line(fig: Figure, line: Line2D, scale: float) -> tuple[dict, np.ndarray]:
    xy = np.column_stack([np.asarray(line.get_xdata(), float),
                          np.asarray(line.get_ydata(), float)])
    pixels = _top_left(fig, line.get_transform().transform(xy)) if len(xy) else xy
    style = line.get_linestyle()
    lw = line.get_linewidth() * scale if style not in ("None", "", " ") else 0.0
    dash = []
    if style in _DASHES:
        dash = [d * lw for d in mpl.rcParams[_DASHES[style]]]
    marker = line.get_marker()
    spec = {
        "n": len(xy), "color": to_hex(line.get_color()), "lw": lw, "dash": dash,
        "alpha": 1.0 if line.get_alpha() is None else float(line.get_alpha()),
        "marker": marker == "o", "ms": line.get_markersize() * scale / 2,
        "mfc": to_hex(line.get_markerfacecolor()), "mec": to_hex(line.get_markeredgecolor()),
        "clip": _clip(fig, line),
    }
    if marker not in ("o", "None", None, ""):
        raise ValueError(f"a live line's marker must be 'o' or none, got {marker!r}")
    return spec, pixels


def _text(fig: Figure, text: Text, scale: float) -> dict:
    x, y = _top_left(fig, text.get_transform().transform([text.get_position()]))[0]
    patch = text.get_bbox_patch()
    box = None
    if patch is not None and text.get_text():
        box = {"fc": to_hex(patch.get_facecolor(), keep_alpha=True),
               "ec": to_hex(patch.get_edgecolor())}
    return {"s": text.get_text(), "x": float(x), "y": float(y), "color": to_hex(text.get_color()),
            "size": text.get_fontsize() * scale, "weight": str(text.get_fontweight()),
            "ha": text.get_horizontalalignment(), "va": _VERTICAL[text.get_verticalalignment()],
            "wrap": 0.9 * fig.bbox.width if text.get_wrap() else 0, "box": box}


def frame_data(fig: Figure) -> tuple[list, list, bytes]:
    """The live artists' current state: line styles, texts, and the lines' pixels (float32)."""
    scale = fig.dpi / 72  # points -> pixels
    lines, pixels, texts = [], [], []
    for artist in live_artists(fig):
        if not artist.get_visible():
            continue
        if isinstance(artist, Line2D):
            spec, xy = _line(fig, artist, scale)
            lines.append(spec)
            pixels.append(xy)
        else:
            texts.append(_text(fig, artist, scale))
    points = np.concatenate(pixels).astype(np.float32) if pixels else np.zeros((0, 2), np.float32)
    return lines, texts, points.tobytes()


def send_frame(canvas: LiveCanvas, fig: Figure, background: bytes | None,
               answered: int | None = None, summary: str | None = None,
               key: str = "", gen: int = 0) -> None:
    """Send the live artists' current state (and a new background, if given) in one message.

    ``answered``: the number of the page's request this frame answers, if any;
    ``summary``: new HTML for the line above the figure, if any; ``key`` and
    ``gen``: the sliders' steps this frame shows and the background it belongs to
    (see send_ahead).
    """
    lines, texts, points = frame_data(fig)
    with canvas.hold_sync():  # background and curves arrive together
        if background is not None:
            canvas.background = background
        canvas.lines = lines
        canvas.texts = texts
        canvas.points = points
        canvas.key = key
        canvas.gen = gen
        if answered is not None:
            canvas.answered = max(canvas.answered, answered)
        if summary is not None:
            canvas.summary = summary


def frame_ahead(fig: Figure, key: str, summary: str) -> tuple[dict, bytes]:
    """A frame the page keeps for later: the live artists as they are now, shown when
    the sliders reach ``key`` (send_ahead sends it)."""
    lines, texts, points = frame_data(fig)
    return {"key": key, "lines": lines, "texts": texts, "summary": summary}, points


def send_ahead(canvas: LiveCanvas, frames: list[tuple[dict, bytes]], gen: int, number: int,
               ack_every: int) -> None:
    """Send frames the page keeps for later (frame_ahead), drawn on background ``gen``.

    ``number`` counts the frames sent ahead so far; the page tells the kernel the last
    it has had ("seen") in each request, and every ``ack_every`` frames. Unlike
    send_frame this changes no trait: what the page shows now stays as it is.
    """
    canvas.send({"type": "frames", "frames": [f for f, _points in frames], "gen": gen,
                 "n": number, "ack": ack_every}, [points for _f, points in frames])
