"""Animations of the solutions.

Each animation is split in two, so it is easy to read and to change:
``build`` draws the artists once (rod, mass, trail) and ``update`` only moves
them to frame k. The result is an HTML player (play/pause, a time slider) that
works in JupyterLab and in a static HTML export with no kernel.
"""

from __future__ import annotations

import numpy as np
from IPython.display import HTML
from matplotlib.animation import FuncAnimation

__all__ = ["pendulum_animation"]


def _resample(t: np.ndarray, fps: float, *series: np.ndarray) -> tuple[np.ndarray, ...]:
    """Evenly spaced frames in time, so the playback runs at real speed."""
    frames = np.arange(t[0], t[-1] + 1e-12, 1.0 / fps)
    return (frames, *(np.interp(frames, t, s) for s in series))


def pendulum_animation(
    theta, dot_theta, t, x, y, *, fps: float = 20, dpi: int = 60
) -> HTML:
    """Animate the pendulum, with the handout's arguments.

    Call it as in the handout: ``pendulum_animation(theta, dot_theta, t, x, y)``.

    theta [rad], dot_theta [rad/s], t [s], x and y [m] (the mass's position, as
    computed in Task 2). Plays in real time at ``fps`` frames per second.
    """
    import matplotlib.pyplot as plt

    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    theta = np.asarray(theta, dtype=float)
    dot_theta = np.asarray(dot_theta, dtype=float)
    if not (t.ndim == 1 and t.shape == x.shape == y.shape == theta.shape == dot_theta.shape):
        raise ValueError(
            "theta, dot_theta, t, x and y must be 1-D arrays of the same length, got shapes "
            f"{theta.shape}, {dot_theta.shape}, {t.shape}, {x.shape}, {y.shape}"
        )
    if not (0 < fps <= 60):
        raise ValueError(f"fps must be between 0 and 60 frames per second, got {fps!r}")
    frames, xf, yf, thf = _resample(t, fps, x, y, theta)
    L = float(np.max(np.hypot(x, y)))

    # Build the artists once.
    fig, ax = plt.subplots(figsize=(3.2, 3.2), dpi=dpi)
    ax.set_xlim(-1.1 * L, 1.1 * L)
    ax.set_ylim(-1.1 * L, 0.3 * L)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.plot([-0.2 * L, 0.2 * L], [0, 0], color="k", lw=3)
    (trail,) = ax.plot([], [], color="C0", lw=0.8, alpha=0.5)
    (rod,) = ax.plot([], [], color="k", lw=2)
    (mass,) = ax.plot([], [], "o", color="C3", ms=12)
    label = ax.text(0.02, 0.95, "", transform=ax.transAxes, va="top")

    # Update only the data of those artists for frame k.
    def update(k: int):
        rod.set_data([0, xf[k]], [0, yf[k]])
        mass.set_data([xf[k]], [yf[k]])
        trail.set_data(xf[max(0, k - 2 * int(fps)): k + 1], yf[max(0, k - 2 * int(fps)): k + 1])
        label.set_text(f"t = {frames[k]:4.1f} s   θ = {np.degrees(thf[k]):6.1f}°")
        return rod, mass, trail, label

    anim = FuncAnimation(fig, update, frames=len(frames), interval=1000 / fps, blit=True)
    html = HTML(anim.to_jshtml(default_mode="once"))
    plt.close(fig)
    return html
