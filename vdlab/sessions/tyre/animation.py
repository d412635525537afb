"""Session 3's animation: the wheel turning against the ground (also
``vdlab.animate.wheel_animation``).

Its SVG drawing ("build the artists") is built here; ``animation.js`` beside this file
moves it ("update the artists"), in vdlab.animate's player.
"""

from __future__ import annotations

from importlib.resources import files

import numpy as np

from vdlab import _validate, animate

__all__ = ["wheel_animation"]

# "Update the artists" for frame k: animation.js beside this file (VDLAB_DRAW.wheel).
_DRAW = (files(__package__) / "animation.js").read_text(encoding="utf-8")


def wheel_animation(t, Z, R: float, *, fps: float = 25) -> animate.Animation:
    """Animate the wheel of Session 3: rotation against translation.

    ``t`` [s], ``Z`` = [x, Vx, omega] from ode45, R [m]. The camera follows the
    wheel, so the ground marks show the car's speed and the spokes the wheel's:
    when they turn together the tyre rolls; a wheel turning slower (or
    backwards) than the ground passes by is slipping.
    """
    fps = animate.check_fps(fps)
    R = _validate.positive("R", R, "m")
    t, s = animate.series(t, {"Z": Z})
    Z = s["Z"]
    if Z.ndim != 2 or Z.shape[1] != 3:
        raise ValueError(f"Z must have 3 columns [x, Vx, omega], got shape {Z.shape}")
    frames = animate.frames(t, fps)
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
    # (animation.js, VDLAB_DRAW.wheel).
    about = (f"Wheel animation, {frames[-1] - frames[0]:.1f} s: car speed Vx from "
             f"{data['vx'][0]:.2f} to {data['vx'][-1]:.2f} m/s, wheel speed omega R from "
             f"{data['wr'][0]:.2f} to {data['wr'][-1]:.2f} m/s.")
    return animate.animation_html("wheel", animate.described(svg, about), data, fps, 340,
                                  title="Wheel animation", draw=_DRAW)
