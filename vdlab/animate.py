"""Animations that play anywhere: in JupyterLab and in an exported HTML page.

Each animation is a small SVG drawing plus a few lines of JavaScript that move
its parts from precomputed positions, with a play/pause button and a time
slider, in real time. Nothing runs in the kernel while it plays, so it also
works in a static HTML export (nbconvert) with no kernel; 10 s at 25 frames per
second is built in milliseconds and adds a few tens of kB to the notebook.

Each animation is written in two halves, as in a matplotlib animation:
"build the artists" (the SVG elements, drawn at frame 0) and "update the
artists" (the ``draw(k)`` JavaScript that moves them to frame k).

    pendulum_animation(theta, dot_theta, t, x, y)   # Session 1, the handout's call
    quarter_car_animation(t, Z, road)               # Session 2, 1 or 2 masses
    wheel_animation(t, Z, R)                        # Session 3, braking or driving
"""

from __future__ import annotations

import html
import json
import uuid
from importlib.resources import files

import numpy as np
from IPython.display import HTML

from vdlab import _validate

__all__ = ["Animation", "pendulum_animation", "quarter_car_animation", "wheel_animation"]

# The player (play/pause, a time scrub, a readout, a real-time clock) and each animation's
# "update the artists" function are in animate.js; the page's style in animate.css.
_PLAYER = (files("vdlab") / "animate.js").read_text(encoding="utf-8")
_STYLE = (files("vdlab") / "animate.css").read_text(encoding="utf-8")


def _frames(t: np.ndarray, fps: float) -> np.ndarray:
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


def _html(kind: str, svg: str, data: dict, fps: float, width: int,
          geometry: dict | None = None) -> Animation:
    """The animation's HTML: its drawing, the controls, its frames as JSON and the player.

    ``kind`` names the draw function in animate.js; ``geometry`` gives it the drawing's
    fixed sizes (pixels), so each number has one home: here, where the SVG is built.
    """
    pid = "vd" + uuid.uuid4().hex[:10]
    rounded = {k: np.round(np.asarray(v, dtype=float), 3).tolist() for k, v in data.items()}
    config = {"kind": kind, "fps": float(fps), "geometry": geometry or {}, "data": rounded}
    # "</" cannot end the script early: JSON allows "<\/" for "</"
    frames = json.dumps(config, separators=(",", ":")).replace("</", "<\\/")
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
    return Animation(f'<div id="{pid}" class="vdlab-anim"><style>{_STYLE}</style>{svg}{controls}'
                f'<script type="application/json" class="vdlab-anim-data">{frames}</script>'
                f"<script>{_PLAYER}</script></div>", _TITLES[kind])


_TITLES = {"pendulum": "Pendulum animation", "quarter_car": "Quarter car animation",
           "wheel": "Wheel animation"}


def _described(svg: str, about: str) -> str:
    """The drawing as one image for a screen reader, described in words."""
    return svg.replace("<svg ", f'<svg role="img" aria-label="{html.escape(about)}" ', 1)


def _check_fps(fps: float) -> float:
    fps = _validate.positive("fps", fps, "frames per second")
    if fps > 60:
        raise ValueError(f"fps must be at most 60 frames per second, got {fps!r}")
    return fps


def _series(t, names_values: dict) -> tuple[np.ndarray, dict]:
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


# ----------------------------------------------------------------------------- pendulum
def pendulum_animation(theta, dot_theta, t, x, y, *, fps: float = 25) -> Animation:
    """Animate the pendulum, with the handout's arguments and order.

    ``pendulum_animation(theta, dot_theta, t, x, y)``: theta [rad], dot_theta
    [rad/s], t [s], and the mass's position x, y [m] (pivot at the origin).
    """
    fps = _check_fps(fps)
    t, s = _series(t, {"theta": theta, "dot_theta": dot_theta, "x": x, "y": y})
    frames = _frames(t, fps)
    L = float(np.max(np.hypot(s["x"], s["y"]))) or 1.0
    scale = 140.0 / L  # pixels per metre; the pivot sits at (170, 30)
    px = 170 + scale * np.interp(frames, t, s["x"])
    py = 30 - scale * np.interp(frames, t, s["y"])
    data = {"t": frames, "px": px, "py": py,
            "th": np.degrees(np.interp(frames, t, s["theta"])),
            "om": np.degrees(np.interp(frames, t, s["dot_theta"]))}

    # Build the artists (drawn at frame 0).
    svg = f"""<svg width="340" height="200" viewBox="0 0 340 200">
  <line x1="120" y1="30" x2="220" y2="30" stroke="#333" stroke-width="5"/>
  <line x1="170" y1="30" x2="170" y2="185" stroke="#bbb" stroke-dasharray="4 4"/>
  <polyline data-part="trail" fill="none" stroke="#1f77b4" stroke-opacity="0.4" points=""/>
  <line data-part="rod" x1="170" y1="30" x2="{px[0]:.1f}" y2="{py[0]:.1f}" stroke="#222"
        stroke-width="2"/>
  <circle data-part="bob" cx="{px[0]:.1f}" cy="{py[0]:.1f}" r="10" fill="#d62728"/>
  <text data-part="label" x="8" y="190" font-size="12" font-family="sans-serif"></text>
</svg>"""
    # Update the artists for frame k: animate.js, VDLAB_DRAW.pendulum.
    about = (f"Pendulum animation, {frames[-1] - frames[0]:.1f} s: the bob swings from "
             f"theta = {data['th'][0]:.1f} degrees; the largest angle in the last second is "
             f"{np.max(np.abs(data['th'][frames >= frames[-1] - 1])):.1f} degrees.")
    return _html("pendulum", _described(svg, about), data, fps, 340,
                 geometry={"trail": int(round(2 * fps))})


# ----------------------------------------------------------------------------- quarter car
def quarter_car_animation(t, Z, road, *, fps: float = 25, exaggerate: float = 1.0) -> Animation:
    """Animate the quarter car riding over its road.

    ``t`` [s] and ``Z`` from ode45: 2 columns [x, xdot] (one mass) or 4
    [xs, xsdot, xu, xudot] (two masses). ``road(t) -> (y, ydot)``, as given to
    the EOM. The road scrolls past at a steady speed while the body, the wheel
    and the springs move; ``exaggerate`` magnifies the vertical motion.
    """
    fps = _check_fps(fps)
    exaggerate = _validate.positive("exaggerate", exaggerate)
    _validate.check_road(road)
    t, s = _series(t, {"Z": Z})
    Z = s["Z"]
    if Z.ndim != 2 or Z.shape[1] not in (2, 4):
        raise ValueError(f"Z must have 2 or 4 columns (one or two masses), got shape {Z.shape}")
    two = Z.shape[1] == 4
    frames = _frames(t, fps)
    k_px = 300.0 * exaggerate  # pixels per metre, vertically
    body = 110 - k_px * np.interp(frames, t, Z[:, 0])
    wheel = 175 - k_px * np.interp(frames, t, Z[:, 2]) if two else None
    # The road as a long profile that scrolls left at `speed` pixels per second.
    speed = 80.0
    fine = np.linspace(t[0] - 2.5, t[-1] + 2.5, int((t[-1] - t[0] + 5) * 40) + 1)
    try:
        road_y = 225 - k_px * _validate.road_on_times(road, fine)[0]
    except Exception:  # noqa: BLE001 - a road made for t >= t0 only (sqrt(t)): flat before
        road_y = 225 - k_px * _validate.road_on_times(road, np.maximum(fine, t[0]))[0]
    road_path = " ".join(f"{speed * (ti - t[0]):.1f},{yi:.1f}" for ti, yi in zip(fine, road_y,
                                                                               strict=True))
    data = {"t": frames, "body": body, "shift": 170 - speed * (frames - t[0]),
            "ground": 225 - k_px * _validate.road_on_times(road, frames)[0]}
    if two:
        data["wheel"] = wheel

    # Build the artists.
    wheel_svg = """<rect data-part="wheel" x="150" y="0" width="40" height="30" rx="6"
        fill="#ff7f0e" stroke="#333"/>
  <polyline data-part="tyre" fill="none" stroke="#333" stroke-width="2"
        points=""/>""" if two else ""
    svg = f"""<svg width="340" height="260" viewBox="0 0 340 260">
  <g data-part="road"><polyline fill="none" stroke="#555" stroke-width="3"
        points="{road_path}"/></g>
  <polyline data-part="spring" fill="none" stroke="#333" stroke-width="2" points=""/>
  <line data-part="rod" x1="200" x2="200" stroke="#333" stroke-width="2"/>
  <rect data-part="pot" x="192" width="16" height="26" fill="none" stroke="#333" stroke-width="2"/>
  {wheel_svg}
  <rect data-part="body" x="120" y="{body[0] - 40:.1f}" width="100" height="40" rx="4"
        fill="#1f77b4" stroke="#333"/>
  <text x="8" y="18" font-size="12" font-family="sans-serif">vertical motion x{exaggerate:g}</text>
</svg>"""
    # Update the artists: animate.js, VDLAB_DRAW.quarter_car, with the drawing's sizes.
    geometry = {"body_height": 40, "wheel_half": 15, "spring_x": 145, "spring_width": 16,
                "tyre_x": 170, "tyre_width": 10}
    travel = 1000 * (Z[:, 0].max() - Z[:, 0].min())
    about = (f"Quarter car animation with {'two masses' if two else 'one mass'}, "
             f"{frames[-1] - frames[0]:.1f} s: the body moves over {travel:.0f} mm "
             f"(drawn x{exaggerate:g}) as the road scrolls past.")
    return _html("quarter_car", _described(svg, about), data, fps, 340, geometry)


# ----------------------------------------------------------------------------- wheel
def wheel_animation(t, Z, R: float, *, fps: float = 25) -> Animation:
    """Animate the wheel of Session 3: rotation against translation.

    ``t`` [s], ``Z`` = [x, Vx, omega] from ode45, R [m]. The camera follows the
    wheel, so the ground marks show the car's speed and the spokes the wheel's:
    when they turn together the tyre rolls; a wheel turning slower (or
    backwards) than the ground passes by is slipping.
    """
    fps = _check_fps(fps)
    R = _validate.positive("R", R, "m")
    t, s = _series(t, {"Z": Z})
    Z = s["Z"]
    if Z.ndim != 2 or Z.shape[1] != 3:
        raise ValueError(f"Z must have 3 columns [x, Vx, omega], got shape {Z.shape}")
    frames = _frames(t, fps)
    # Wheel angle: the integral of omega (trapezoidal rule), in degrees clockwise.
    angle = np.concatenate([[0.0], np.cumsum(0.5 * (Z[1:, 2] + Z[:-1, 2]) * np.diff(t))])
    r_px = 70.0
    data = {"t": frames, "ang": np.degrees(np.interp(frames, t, angle)) % 360,
            "shift": -(np.interp(frames, t, Z[:, 0]) / R * r_px) % 30,
            "vx": np.interp(frames, t, Z[:, 1]), "wr": R * np.interp(frames, t, Z[:, 2])}
    marks = "".join(f'<line x1="{x}" y1="172" x2="{x - 12}" y2="186" stroke="#555"/>'
                    for x in range(-60, 420, 30))
    spokes = "".join(
        f'<line x1="0" y1="0" x2="{r_px * np.cos(a):.1f}" y2="{r_px * np.sin(a):.1f}" '
        f'stroke="{"#d62728" if i == 0 else "#333"}" stroke-width="{4 if i == 0 else 2}"/>'
        for i, a in enumerate(np.linspace(0, 2 * np.pi, 6, endpoint=False)))

    # Build the artists.
    svg = f"""<svg width="340" height="200" viewBox="0 0 340 200">
  <line x1="0" y1="170" x2="340" y2="170" stroke="#333" stroke-width="2"/>
  <g data-part="ground">{marks}</g>
  <g transform="translate(170,{170 - r_px})"><circle r="{r_px}" fill="#ddd" stroke="#333"
        stroke-width="3"/><g data-part="spokes">{spokes}</g></g>
  <text data-part="label" x="8" y="18" font-size="12" font-family="sans-serif"></text>
</svg>"""
    # Update the artists: spokes turn with the wheel, ground marks slide with the car
    # (animate.js, VDLAB_DRAW.wheel).
    about = (f"Wheel animation, {frames[-1] - frames[0]:.1f} s: car speed Vx from "
             f"{data['vx'][0]:.2f} to {data['vx'][-1]:.2f} m/s, wheel speed omega R from "
             f"{data['wr'][0]:.2f} to {data['wr'][-1]:.2f} m/s.")
    return _html("wheel", _described(svg, about), data, fps, 340)
