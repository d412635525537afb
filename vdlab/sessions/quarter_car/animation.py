"""Session 2's animation: the quarter car riding over its road (also
``vdlab.animate.quarter_car_animation``).

Its SVG drawing ("build the artists") is built here; ``animation.js`` beside this file
moves it ("update the artists"), in vdlab.animate's player.
"""

from __future__ import annotations

from importlib.resources import files

import numpy as np

from vdlab import _validate, animate

__all__ = ["quarter_car_animation"]

# "Update the artists" for frame k: animation.js beside this file (VDLAB_DRAW.quarter_car).
_DRAW = (files(__package__) / "animation.js").read_text(encoding="utf-8")


def quarter_car_animation(t, Z, road, *, fps: float = 25,
                          exaggerate: float = 1.0) -> animate.Animation:
    """Animate the quarter car riding over its road.

    ``t`` [s] and ``Z`` from ode45: 2 columns [x, xdot] (one mass) or 4
    [xs, xsdot, xu, xudot] (two masses). ``road(t) -> (y, ydot)``, as given to
    the EOM. The road scrolls past at a steady speed while the body, the wheel
    and the springs move; ``exaggerate`` magnifies the vertical motion.
    """
    fps = animate.check_fps(fps)
    exaggerate = _validate.positive("exaggerate", exaggerate)
    _validate.check_road(road)
    t, s = animate.series(t, {"Z": Z})
    Z = s["Z"]
    if Z.ndim != 2 or Z.shape[1] not in (2, 4):
        raise ValueError(f"Z must have 2 or 4 columns (one or two masses), got shape {Z.shape}")
    two = Z.shape[1] == 4
    frames = animate.frames(t, fps)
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
    # Update the artists: animation.js, VDLAB_DRAW.quarter_car, with the drawing's sizes.
    geometry = {"body_height": 40, "wheel_half": 15, "spring_x": 145, "spring_width": 16,
                "tyre_x": 170, "tyre_width": 10}
    travel = 1000 * (Z[:, 0].max() - Z[:, 0].min())
    about = (f"Quarter car animation with {'two masses' if two else 'one mass'}, "
             f"{frames[-1] - frames[0]:.1f} s: the body moves over {travel:.0f} mm "
             f"(drawn x{exaggerate:g}) as the road scrolls past.")
    return animate.animation_html("quarter_car", animate.described(svg, about), data, fps, 340,
                                  geometry, title="Quarter car animation", draw=_DRAW)
