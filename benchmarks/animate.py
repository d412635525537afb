"""How long do the animations take to build, and how much do they add to a notebook?

Run by hand: .venv/bin/python benchmarks/animate.py

vdlab's animations (SVG + a few lines of JavaScript, positions precomputed) against the
baseline, matplotlib's FuncAnimation.to_jshtml (every frame rendered to a PNG), for the
pendulum of Session 1 Task 2 (10 s at 25 frames per second). Targets (issue 4): built in
<= 1 s, adding <= 1 MB.
"""

from __future__ import annotations

import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation  # noqa: E402

import vdlab  # noqa: E402
from vdlab.animate import pendulum_animation, quarter_car_animation, wheel_animation  # noqa: E402


def baseline_pendulum(t, x, y, fps: int = 25) -> str:
    """The to_jshtml way: build the artists, update them, render every frame as a PNG."""
    frames = np.arange(t[0], t[-1] + 0.5 / fps, 1 / fps)
    xf, yf = np.interp(frames, t, x), np.interp(frames, t, y)
    fig, ax = plt.subplots(figsize=(4, 3), dpi=72)
    ax.set_xlim(-3.3, 3.3)
    ax.set_ylim(-3.3, 0.5)
    ax.set_aspect("equal")
    (rod,) = ax.plot([], [], "k-")
    (bob,) = ax.plot([], [], "ro", ms=10)

    def update(k):
        rod.set_data([0, xf[k]], [0, yf[k]])
        bob.set_data([xf[k]], [yf[k]])
        return rod, bob

    html = FuncAnimation(fig, update, frames=len(frames), interval=1000 / fps).to_jshtml()
    plt.close(fig)
    return html


def timed(build):
    start = time.perf_counter()
    html = build()
    return time.perf_counter() - start, len(html.encode() if isinstance(html, str) else
                                            html.data.encode())


def main() -> None:
    t, Z = vdlab.ode45(lambda t, z: vdlab.pendulum_eom(t, z, 9.81, 3, 1, 1), [0, 10],
                       [np.pi / 6, 0])
    x, y = vdlab.pendulum_xy(Z[:, 0], 3)
    tq, Zq = vdlab.ode45(lambda t, z: vdlab.quarter_2mass_eom(t, z, 9.81, 40, 400, 22000,
                                                               190000, 2800),
                         [0, 10], [0, 0, 0, 0], breakpoints=[2])
    brake = vdlab.brake_to_stop()
    rows = [
        ("pendulum (vdlab)", lambda: pendulum_animation(Z[:, 0], Z[:, 1], t, x, y)),
        ("quarter car (vdlab)", lambda: quarter_car_animation(tq, Zq, vdlab.step_road())),
        ("braking wheel (vdlab)", lambda: wheel_animation(brake.t, brake.Z, 0.3)),
        ("pendulum (to_jshtml)", lambda: baseline_pendulum(t, x, y)),
    ]
    print(f"{'animation':24s} {'build (s)':>10s} {'size (kB)':>10s}")
    for name, build in rows:
        seconds, size = timed(build)
        print(f"{name:24s} {seconds:10.3f} {size / 1024:10.1f}")


if __name__ == "__main__":
    main()
