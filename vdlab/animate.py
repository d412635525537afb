"""Animations that play anywhere: in JupyterLab and in an exported HTML page.

Each animation is a small SVG drawing plus a few lines of JavaScript that move
its parts from precomputed positions, with a play/pause button and a time
slider, in real time. Nothing runs in the kernel while it plays, so it also
works in a static HTML export (nbconvert) with no kernel; 10 s at 25 frames per
second is built in milliseconds and adds a few tens of kB to the notebook.

Each animation is written in two halves, as in a matplotlib animation:
"build the artists" (the SVG elements, drawn at frame 0) and "update the
artists" (the ``draw(k)`` JavaScript that moves them to frame k).

Each session's animations live in its folder: ``vdlab/sessions/<name>/animation.py``
(the module its Session record names as ``animation``) builds the artists, and
``animation.js`` beside it updates them. They are found here by name, as before:

    pendulum_animation(theta, dot_theta, t, x, y)   # Session 1, the handout's call
    quarter_car_animation(t, Z, road)               # Session 2, 1 or 2 masses
    wheel_animation(t, Z, R)                        # Session 3, braking or driving

This module keeps what they share: the player (animate.js: play/pause, a time scrub, a
readout), the page (:class:`Animation`, :func:`animation_html`) and the checks and
resampling of their inputs (:func:`check_fps`, :func:`series`, :func:`frames`).
"""

from __future__ import annotations

import html
import json
import uuid
from importlib.resources import files

import numpy as np
from IPython.display import HTML

from vdlab import _validate, sessions

__all__ = ["Animation", "animation_html", "check_fps", "described", "frames", "series"]

# The player (play/pause, a time scrub, a readout, a real-time clock) is animate.js, the
# page's style animate.css; each animation's "update the artists" function is its
# session's animation.js, which animation_html writes into the player at _DRAW_HERE.
_PLAYER = (files("vdlab") / "animate.js").read_text(encoding="utf-8")
_STYLE = (files("vdlab") / "animate.css").read_text(encoding="utf-8")
_DRAW_HERE = "/* vdlab: the draw script */"
if _PLAYER.count(_DRAW_HERE) != 1:
    raise RuntimeError(f"vdlab/animate.js must hold the line {_DRAW_HERE} once")


def __getattr__(name: str) -> object:
    """A session's animation (``pendulum_animation``), from its folder's animation module."""
    return sessions.find("animation", name, __name__)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(sessions.names("animation")))


def frames(t: np.ndarray, fps: float) -> np.ndarray:
    """Evenly spaced frame times, so playback runs at real speed."""
    return np.arange(t[0], t[-1] + 0.5 / fps, 1.0 / fps)


class Animation(HTML):
    """An animation for a notebook output (IPython's HTML) that can also be a web page."""

    def __init__(self, data: str, title: str):
        super().__init__(data)
        self.title = title

    def page(self) -> str:
        """The animation as a standalone web page (a language and a title, as WCAG asks)."""
        return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
                f"<title>{html.escape(self.title)}</title></head>"
                f"<body><main><h1>{html.escape(self.title)}</h1>{self.data}</main></body>"
                "</html>\n")

    def save(self, path) -> None:
        """Write the animation as a standalone web page (page()) to ``path``."""
        with open(path, "w", encoding="utf-8") as out:
            out.write(self.page())


def animation_html(kind: str, svg: str, data: dict, fps: float, width: int,
                   geometry: dict | None = None, *, title: str, draw: str) -> Animation:
    """The animation's HTML: its drawing, the controls, its frames as JSON and the player.

    ``svg`` is the drawing at frame 0 (``described``), ``data`` the frames' series (one
    value per frame; ``data["t"]`` the frame times), ``width`` the drawing's width in
    pixels and ``title`` the animation's name (its page's title). ``draw`` is the source
    of its session's animation.js, which registers the draw function ``VDLAB_DRAW.<kind>``
    (see animate.js); ``geometry`` gives that function the drawing's fixed sizes (pixels),
    so each number has one home: where the SVG is built.
    """
    if "</script" in draw.lower():
        raise ValueError("a draw script must not contain </script: it would end the page's "
                         "<script> early")
    pid = "vd" + uuid.uuid4().hex[:10]
    rounded = {k: np.round(np.asarray(v, dtype=float), 3).tolist() for k, v in data.items()}
    config = {"kind": kind, "fps": float(fps), "geometry": geometry or {}, "data": rounded}
    # "</" cannot end the script early: JSON allows "<\/" for "</"
    config_json = json.dumps(config, separators=(",", ":")).replace("</", "<\\/")
    controls = (
        '<div class="vdlab-anim-controls">'
        f'<button type="button" id="{pid}-play" data-part="play">'
        '<span aria-hidden="true">&#9654;</span> <span class="vdlab-anim-word">play</span>'
        "</button>"
        f'<input id="{pid}-scrub" data-part="scrub" type="range" min="0" '
        f'max="{len(rounded["t"]) - 1}" value="0" step="1" aria-label="time" '
        f'style="width:{width - 190}px">'
        f'<span id="{pid}-time" data-part="time">t = 0.00 s</span>'
        '<span class="vdlab-anim-status" role="status" aria-live="polite" '
        'data-part="status"></span></div>'
    )
    player = _PLAYER.replace(_DRAW_HERE, draw.strip())
    return Animation(f'<div id="{pid}" class="vdlab-anim"><style>{_STYLE}</style>{svg}{controls}'
                f'<script type="application/json" class="vdlab-anim-data">{config_json}</script>'
                f"<script>{player}</script></div>", title)


def described(svg: str, about: str) -> str:
    """The drawing as one image for a screen reader, described in words."""
    return svg.replace("<svg ", f'<svg role="img" aria-label="{html.escape(about)}" ', 1)


def check_fps(fps: float) -> float:
    """``fps``, checked: a positive number of frames per second, at most 60."""
    fps = _validate.positive("fps", fps, "frames per second")
    if fps > 60:
        raise ValueError(f"fps must be at most 60 frames per second, got {fps!r}")
    return fps


def series(t, names_values: dict) -> tuple[np.ndarray, dict]:
    """t and the series to animate, in increasing time.

    t and a series of one value per time may be any vector (a list, a MATLAB column
    (N, 1), a row, an np.matrix); a trajectory Z has one row per time. Times that
    run backwards (ode45(f, [10, 0], z0)) are put in increasing order, all series
    with them.
    """
    t = _validate.times("t", t)
    out = {}
    for name, value in names_values.items():
        arr = _validate.array(name, value)
        if name != "Z":
            arr = _validate.vector(name, arr)
        if arr.shape[:1] != t.shape:
            raise ValueError(
                f"{name} must have one entry per time in t (t has shape {t.shape}), "
                f"got {name} of shape {arr.shape}"
            )
        out[name] = arr
    if t[0] > t[-1]:
        t, out = t[::-1], {name: arr[::-1] for name, arr in out.items()}
    if not (np.diff(t) > 0).all():
        k = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise ValueError(f"t must not repeat a time: t[{k}] = t[{k + 1}] = {t[k]:g} s "
                         "(an animation shows one state per time)")
    return t, out
