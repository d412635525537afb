"""How fast do the live explorers answer a slider? (run by hand)

For each explorer, one "update" is what the kernel does when a student drags a slider:
the slider's new value arrives, and the browser then asks for a frame, which solves the
model and redraws (``explorer.refresh()`` is exactly that frame). The naive version of
the same explorer is ``interact`` with an inline figure: every change solves, builds a
new three-panel figure and renders it to PNG (what the inline backend does).

Targets (issue 4): median <= 50 ms per update, >= 3x faster than the naive version.
"""

from __future__ import annotations

import argparse
import io
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vdlab  # noqa: E402
from vdlab import explore  # noqa: E402


def sweep(slider, n: int) -> np.ndarray:
    """Slider values going back and forth over the middle of its range."""
    lo = slider.min + 0.2 * (slider.max - slider.min)
    hi = slider.min + 0.8 * (slider.max - slider.min)
    half = np.linspace(lo, hi, n // 2)
    return np.concatenate([half, half[::-1]])


def time_explorer(name: str, slider_label: str, n: int) -> np.ndarray:
    box = getattr(explore, name)()
    e = box.explorer
    slider = next(s for s in e.sliders.values() if s.description == slider_label)
    times = []
    for value in sweep(slider, n):
        start = time.perf_counter()
        slider.value = float(value)  # the message from the browser
        e.refresh()                  # the frame the browser then asks for
        times.append(time.perf_counter() - start)
    return np.array(times)


def naive_frame(solve, panels: int = 3) -> None:
    """What interact + %matplotlib inline does per change: solve, new figure, PNG."""
    curves = solve()
    fig, axes = plt.subplots(1, panels, figsize=(9.6, 2.9))
    for ax, (x, y) in zip(axes, curves, strict=False):
        ax.plot(x, y)
        ax.grid(True)
    with io.BytesIO() as png:
        fig.savefig(png, format="png", bbox_inches="tight")
    plt.close(fig)


def naive_solvers():
    def pendulum(L):
        def solve():
            t, Z = vdlab.ode45(lambda t, z: vdlab.pendulum_eom(t, z, 9.81, L, 1.0, 1.0),
                               [0, 10], [np.pi / 6, 0])
            x, y = vdlab.pendulum_xy(Z[:, 0], L)
            return [(t, Z[:, 0]), (t, Z[:, 1]), (x, y)]
        return solve

    def quarter_car(K):
        def solve():
            def rhs(t, z):
                return vdlab.quarter_2mass_eom(t, z, 9.81, 40, 400, K, 190000, 2800)

            t, Z = vdlab.ode45(rhs, [0, 10], [0, 0, 0, 0], breakpoints=[2])
            acc = vdlab.body_acceleration(t, Z, rhs)
            return [(t, Z[:, 0]), (t, acc), (t, Z[:, 0] - Z[:, 2])]
        return solve

    def tyre(T):
        def solve():
            r = vdlab.brake_to_stop(T=T)
            sx = vdlab.slip_ratio(r.Z[:, 1], r.Z[:, 2], 0.3)
            return [(r.t, r.Z[:, 1]), (r.t, sx), (sx, vdlab.magic_formula(sx, 0.18, 1.5, 3000))]
        return solve

    return {
        "pendulum": (pendulum, np.linspace(1.0, 4.0, 8)),
        "quarter_car": (quarter_car, np.linspace(15000, 40000, 8)),
        "tyre": (tyre, np.linspace(-250, -600, 8)),
    }


def time_naive(name: str, n: int) -> np.ndarray:
    make, values = naive_solvers()[name]
    times = []
    for k in range(n):
        start = time.perf_counter()
        naive_frame(make(float(values[k % len(values)])))
        times.append(time.perf_counter() - start)
    return np.array(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=40, help="slider moves per explorer")
    args = parser.parse_args()
    cases = [("pendulum", "L (m)"), ("quarter_car", "K (N/m)"), ("tyre", "T (N·m)")]
    print(f"Server-side update time [ms] over {args.moves} slider moves (naive: 12 changes)")
    print(f"{'explorer':12s} {'slider':10s} {'median':>8s} {'p95':>8s} {'naive med':>10s} "
          f"{'naive p95':>10s} {'speed-up':>9s}")
    for name, label in cases:
        live = 1e3 * time_explorer(name, label, args.moves)
        naive = 1e3 * time_naive(name, 12)
        print(f"{name:12s} {label:10s} {np.median(live):8.1f} {np.percentile(live, 95):8.1f} "
              f"{np.median(naive):10.1f} {np.percentile(naive, 95):10.1f} "
              f"{np.median(naive) / np.median(live):8.1f}x")


if __name__ == "__main__":
    main()
