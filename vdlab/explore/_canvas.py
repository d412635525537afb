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
from importlib.resources import files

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

from vdlab import figures

# The explorers' "C0", "C1"... and unstyled curves: the colour-blind-safe palette, each
# colour with its own line style (vdlab.figures).
figures.apply_style()

# The page's half: the script that draws the frames and follows the sliders, and its style.
PAGE_SCRIPT = (files("vdlab.explore") / "canvas.js").read_text(encoding="utf-8")
PAGE_STYLE = (files("vdlab.explore") / "canvas.css").read_text(encoding="utf-8")

# Pixels beyond this are off every canvas; clamping keeps float32 and canvas paths sane.
_FAR = 1e6

# matplotlib's dash patterns, in multiples of the line width (rcParams lines.*_pattern).
_DASHES = {"--": "lines.dashed_pattern", ":": "lines.dotted_pattern",
           "-.": "lines.dashdot_pattern"}
_VERTICAL = {"top": "top", "bottom": "bottom", "center": "middle", "center_baseline": "middle",
             "baseline": "alphabetic"}



class LiveCanvas(anywidget.AnyWidget):
    """A figure drawn in the browser: a background picture plus live lines and texts."""

    _esm = PAGE_SCRIPT
    _css = PAGE_STYLE
    width = traitlets.Int(0).tag(sync=True)
    height = traitlets.Int(0).tag(sync=True)
    background = traitlets.Bytes(b"").tag(sync=True)  # PNG of everything that stands still
    lines = traitlets.List().tag(sync=True)           # style and length of each live line
    points = traitlets.Bytes(b"").tag(sync=True)      # their pixels: float32 x0, y0, x1, y1...
    texts = traitlets.List().tag(sync=True)           # live texts: string, place, style
    # The sliders whose moves the page sends straight to the kernel, and the last request
    # a frame answers (see the script: at most IN_FLIGHT requests wait for a frame).
    controls = traitlets.Dict().tag(sync=True, **widgets.widget_serialization)
    # What the page needs to name a frame by the sliders' values as the kernel does
    # (Explorer._key), and to name each slider for a screen reader: each slider's name,
    # minimum, step, accessible label and unit, in the sliders' order. Set from
    # `controls`, so the page never reads them from ipywidgets' own slider models.
    key_steps = traitlets.List().tag(sync=True)
    # The curves' key values (vdlab.figures.key_values), the page's "describe" table.
    table = traitlets.List().tag(sync=True)
    # The CSS class of those sliders; each also has the class slider_class + "--" + its name.
    slider_class = traitlets.Unicode("").tag(sync=True)
    answered = traitlets.Int(0).tag(sync=True)
    # One line of HTML above the figure (the model's summary): sent with the frame.
    summary = traitlets.Unicode("").tag(sync=True)
    # The sliders' step numbers this frame shows ("L:12,b:3"), and the number of the
    # background it is drawn on: the page keeps frames by them (send_ahead).
    key = traitlets.Unicode("").tag(sync=True)
    gen = traitlets.Int(0).tag(sync=True)

    @traitlets.observe("controls")
    def _controls_changed(self, change) -> None:
        self.key_steps = [[name, s.min, s.step, _spoken(s), _unit(s)]
                          for name, s in change["new"].items()]


def _unit(slider) -> str:
    """The unit in a slider's label, "L (m)" -> "m"; none for a pure number, "B (-)"."""
    label = slider.description
    unit = label[label.rfind("(") + 1:-1] if label.endswith(")") and "(" in label else ""
    return "" if unit == "-" else unit


def _spoken(slider) -> str:
    """A slider's accessible name: its label with the unit, and what it means."""
    return f"{slider.description}: {slider.tooltip}" if slider.tooltip else slider.description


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
        canvas.table = figures.key_values(fig)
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
