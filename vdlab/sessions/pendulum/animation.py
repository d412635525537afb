"""Session 1's animation: the pendulum swinging (also ``vdlab.animate.pendulum_animation``).

Its SVG drawing ("build the artists") is built here; ``animation.js`` beside this file
moves it ("update the artists"), in vdlab.animate's player.
"""

from __future__ import annotations

from importlib.resources import files

import numpy as np

from vdlab import animate

__all__ = ["pendulum_animation"]

# "Update the artists" for frame k: animation.js beside this file (VDLAB_DRAW.pendulum).
_DRAW = (files(__package__) / "animation.js").read_text(encoding="utf-8")


def pendulum_animation(theta, dot_theta, t, x, y, *, fps: float = 25) -> animate.Animation:
    """Animate the pendulum, with the handout's arguments and order.

    ``pendulum_animation(theta, dot_theta, t, x, y)``: theta [rad], dot_theta
    [rad/s], t [s], and the mass's position x, y [m] (pivot at the origin).
    """
    fps = animate.check_fps(fps)
    t, s = animate.series(t, {"theta": theta, "dot_theta": dot_theta, "x": x, "y": y})
    frames = animate.frames(t, fps)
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
    # Update the artists for frame k: animation.js, VDLAB_DRAW.pendulum.
    about = (f"Pendulum animation, {frames[-1] - frames[0]:.1f} s: the bob swings from "
             f"theta = {data['th'][0]:.1f} degrees; the largest angle in the last second is "
             f"{np.max(np.abs(data['th'][frames >= frames[-1] - 1])):.1f} degrees.")
    return animate.animation_html("pendulum", animate.described(svg, about), data, fps, 340,
                                  geometry={"trail": int(round(2 * fps))},
                                  title="Pendulum animation", draw=_DRAW)
