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


# The drawing's fixed sizes [px]: the blocks are symbols, not to scale; the positions and
# the springs' lengths are (PX_PER_M). animation.js reads them as its geometry.
PX_PER_M = 300.0
WIDTH, TOP, BOTTOM = 340, 50, 12      # the drawing's width, room for the caption, under the road
BODY_HEIGHT, WHEEL_HALF, POT_HEIGHT = 40, 15, 26
# Free lengths [m] drawn at least, and how short a spring may get on the page [px]: the
# suspension must keep room for the damper's cylinder, the tyre for a visible zig-zag.
SUSPENSION_FREE, TYRE_FREE = 0.30, 0.10
SUSPENSION_SHORTEST, TYRE_SHORTEST = POT_HEIGHT + 8, 10
ROAD_SPEED = 80.0                     # [px/s] the road scrolls at a steady, chosen speed


def free_length(least: float, shortest_px: float, k_px: float, stretch: np.ndarray) -> float:
    """A spring's drawn free length [m]: ``least``, or longer so that the spring is still
    ``shortest_px`` long when most compressed (``stretch`` = its length change [m] over the
    run), rounded up to 5 cm so the page can state it."""
    needed = shortest_px / k_px - float(np.min(stretch))
    return float(np.ceil(max(least, needed) / 0.05 - 1e-9) * 0.05)


def quarter_car_animation(t, Z, road, *, fps: float = 25,
                          exaggerate: float = 1.0) -> animate.Animation:
    """Animate the quarter car riding over its road.

    ``t`` [s] and ``Z`` from ode45: 2 columns [x, xdot] (one mass) or 4
    [xs, xsdot, xu, xudot] (two masses). ``road(t) -> (y, ydot)``, as given to
    the EOM. The road scrolls past at a steady speed while the body, the wheel
    and the springs move; ``exaggerate`` magnifies the vertical motion.

    Heights are to scale (300 px per metre, times ``exaggerate``): the road, the
    wheel and the body move by their x, and each spring's drawn length is a free
    length plus its stretch. The model has no free lengths (x = 0 is where the
    springs are unloaded), so they are chosen from the run: long enough that the
    springs never close up, and stated on the picture. The body and wheel blocks
    are symbols: their sizes are not to scale, nor is the road's speed.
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
    k_px = PX_PER_M * exaggerate  # pixels per metre, vertically
    # The road as a long profile that scrolls left at ROAD_SPEED.
    fine = np.linspace(t[0] - 2.5, t[-1] + 2.5, int((t[-1] - t[0] + 5) * 40) + 1)
    try:
        road_fine = _validate.road_on_times(road, fine)[0]
    except Exception:  # noqa: BLE001 - a road made for t >= t0 only (sqrt(t)): flat before
        road_fine = _validate.road_on_times(road, np.maximum(fine, t[0]))[0]
    y_t = _validate.road_on_times(road, t)[0]
    y_frames = _validate.road_on_times(road, frames)[0]
    x_frames = [np.interp(frames, t, Z[:, j]) for j in range(0, Z.shape[1], 2)]
    # Each spring's free length, from its stretch at the solver's times and at the frames.
    if two:
        tyre_free = free_length(TYRE_FREE, TYRE_SHORTEST, k_px, np.concatenate(
            [Z[:, 2] - y_t, x_frames[1] - y_frames]))
        spring_free = free_length(SUSPENSION_FREE, SUSPENSION_SHORTEST, k_px, np.concatenate(
            [Z[:, 0] - Z[:, 2], x_frames[0] - x_frames[1]]))
        # heights above the road's zero [px]: wheel centre, body bottom
        wheel_h = k_px * (x_frames[1] + tyre_free) + WHEEL_HALF
        body_h = k_px * (x_frames[0] + tyre_free + spring_free) + 2 * WHEEL_HALF
        body_max = k_px * (Z[:, 0].max() + tyre_free + spring_free) + 2 * WHEEL_HALF
    else:
        tyre_free = None
        spring_free = free_length(SUSPENSION_FREE, SUSPENSION_SHORTEST, k_px, np.concatenate(
            [Z[:, 0] - y_t, x_frames[0] - y_frames]))
        body_h = k_px * (x_frames[0] + spring_free)
        body_max = k_px * (Z[:, 0].max() + spring_free)
    # The drawing's height: from the road's lowest point to the body's highest top.
    lowest = k_px * min(road_fine.min(), y_t.min())
    height = int(np.ceil(TOP + body_max + BODY_HEIGHT - lowest + BOTTOM))
    base = height - BOTTOM + lowest  # the SVG row of height 0: rows grow downwards

    road_path = " ".join(f"{ROAD_SPEED * (ti - t[0]):.1f},{base - k_px * yi:.1f}"
                         for ti, yi in zip(fine, road_fine, strict=True))
    data = {"t": frames, "body": base - body_h, "shift": 170 - ROAD_SPEED * (frames - t[0]),
            "ground": base - k_px * y_frames}
    if two:
        data["wheel"] = base - wheel_h

    # Build the artists.
    scale = f"1 m = {k_px:g} px" + (f" (motion x{exaggerate:g})" if exaggerate != 1 else "")
    free = f"suspension {spring_free:.2f} m" + (f", tyre {tyre_free:.2f} m" if two else "")
    caption = "\n  ".join(
        f'<text x="8" y="{14 + 13 * i}" font-size="11" font-family="sans-serif">{line}</text>'
        for i, line in enumerate([f"Heights and springs to scale: {scale}.",
                                  f"Free lengths drawn: {free}.",
                                  "The body and wheel blocks are symbols."]))
    # two masses: the wheel and its tyre; one mass: a plate where spring and damper meet the road
    below = f"""<rect data-part="wheel" x="135" y="{data['wheel'][0] - WHEEL_HALF:.1f}"
        width="70" height="{2 * WHEEL_HALF}" rx="6" fill="#ff7f0e" stroke="#333"/>
  <polyline data-part="tyre" fill="none" stroke="#333" stroke-width="2"
        points=""/>""" if two else """<line data-part="plate" x1="138" x2="202" stroke="#333"
        stroke-width="3"/>"""
    svg = f"""<svg width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}">
  <g data-part="road"><polyline fill="none" stroke="#555" stroke-width="3"
        points="{road_path}"/></g>
  <polyline data-part="spring" fill="none" stroke="#333" stroke-width="2" points=""/>
  <line data-part="rod" x1="190" x2="190" stroke="#333" stroke-width="2"/>
  <rect data-part="pot" x="182" width="16" height="{POT_HEIGHT}" fill="none" stroke="#333"
        stroke-width="2"/>
  {below}
  <rect data-part="body" x="120" y="{data['body'][0] - BODY_HEIGHT:.1f}" width="100"
        height="{BODY_HEIGHT}" rx="4" fill="#1f77b4" stroke="#333"/>
  {caption}
</svg>"""
    # Update the artists: animation.js, VDLAB_DRAW.quarter_car, with the drawing's sizes.
    geometry = {"body_height": BODY_HEIGHT, "wheel_half": WHEEL_HALF, "pot_height": POT_HEIGHT,
                "spring_x": 150, "spring_width": 16, "tyre_x": 170, "tyre_width": 10}
    travel = 1000 * (Z[:, 0].max() - Z[:, 0].min())
    about = (f"Quarter car animation with {'two masses' if two else 'one mass'}, "
             f"{frames[-1] - frames[0]:.1f} s: the body moves over {travel:.0f} mm "
             f"as the road scrolls past. Heights and spring lengths are to scale ({scale}), "
             f"with free lengths {free}; the blocks' sizes and the road's speed are not.")
    return animate.animation_html("quarter_car", animate.described(svg, about), data, fps, WIDTH,
                                  geometry, title="Quarter car animation", draw=_DRAW)
