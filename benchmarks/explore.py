"""How long does the kernel take per slider move? (run by hand)

    .venv/bin/python benchmarks/explore.py            # every slider, 21 values each way
    .venv/bin/python benchmarks/explore.py --values 11

One "update" is what the kernel does when a slider's value arrives from the
browser: solve, set the curves' data, send the frame (and, when the limits
change, draw and send the still background). ``slider.value = v`` runs exactly
that. Every slider of every explorer is swept over its whole range, up and back
down, with the others at the handout's values; then the corners of the three
main sliders (all 8 combinations of their ends) are visited. The sweep runs in
an asyncio event loop, as in a kernel: while a slider moves, axes that must
grow wait until it rests (engine.SETTLE); those redraws of the still background
are timed apart ("settle", once per pause).

Frames ahead: once a hand touches a slider, the kernel sends the frames of its
neighbouring values, a batch per turn of the event loop (ahead.FramesAhead.send).
Each slider in turn is touched at the handout's values and each batch is timed
("ahead"): a message from the page waits for at most one batch.

The naive version of the same explorer is what ``interact`` with an inline figure
does per change: solve with vdlab.ode45, build a new three-panel figure, render
it to PNG.

Backgrounds (issue 21): when the axes change (a slider rests where the curves
left them, a choice, Pin, Reset) the still part is drawn again. The "all" columns
put every update of the sweep together with every settle and with the other
controls: each option of each choice and back, Pin, Clear and Reset after every
slider's sweep. "bg" is how many backgrounds were made, and how (panels drawn
again / states served from the cache).

Students' functions (issue 29): each explorer is measured again with a student's
equation of motion, a plain numpy function as in the notebooks' solutions (the
"+ student" rows), handed over as the notebooks do, through use_or_reference (so
each call has its per-call guard); for the quarter car the road-taking functions of
notebook 02's explorer cell and, in the "+ own road" row, the two-mass function of
Task 2.2 with its step inside.

Targets (issue 11): median <= 15 ms and p95 <= 40 ms per update, over every
slider's whole range including the stiff corners; (issue 21) every update
including a new background <= 60 ms p95; (issue 29) <= 60 ms p95 with a student's
function, and the tyre's own. Numbers on a shared machine are
pessimistic: the load average is printed with them, and the kernel's CPU time
per update (which the load does not inflate) next to them.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import io
import itertools
import os
import time
from collections.abc import Callable

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vdlab  # noqa: E402
from vdlab import explore  # noqa: E402
from vdlab.exercises import use_or_reference  # noqa: E402
from vdlab.explore import engine  # noqa: E402

MAIN = {"pendulum": ("L", "b", "theta0"), "quarter_car": ("K", "c", "kt"),
        "tyre": ("T", "B", "D")}


# ---- students' functions, written as the notebooks' solutions write them
ROAD_SINE, ROAD_STEP = vdlab.sine_road(), vdlab.step_road()


def pendulum_eom(t, z, g, L, b, m):
    z1, z2 = z[0], z[1]
    return np.array([z2, -(g / L) * np.sin(z1) - (b / (m * L**2)) * z2])


def quarter_1mass_eom_road(t, z, g, m, K, c, road=ROAD_SINE):
    z1, z2 = z[0], z[1]
    y, ydot = road(t)
    return np.array([z2, -g - (K / m) * (z1 - y) - (c / m) * (z2 - ydot)])


def quarter_2mass_eom_road(t, z, g, mu, ms, K, kt, c, road=ROAD_STEP):
    z1, z2, z3, z4 = z[0], z[1], z[2], z[3]
    y, _ydot = road(t)
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z2, z2dot, z4, z4dot])


def quarter_2mass_eom(t, z, g, mu, ms, K, kt, c):
    z1, z2, z3, z4 = z[0], z[1], z[2], z[3]
    y = 0.0 if t <= 2 else 0.15  # the handout's step, inside
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z2, z2dot, z4, z4dot])


def slip_ratio(Vx, omega, R):
    if Vx == omega * R:
        return 0.0
    if (Vx > 0 and omega < 0) or (Vx < 0 and omega > 0):
        return (Vx - omega * R) / abs(Vx)
    return (Vx - omega * R) / max(abs(Vx), abs(omega * R))


def tyre_forces_eom(t, z, m, J, R, B, C, D, T):
    Vx, omega = z[1], z[2]
    fx = -D * np.sin(C * np.arctan(B * slip_ratio(Vx, omega, R)))
    return np.array([Vx, fx / m, T / J - (R / J) * fx])


def used(name: str, function: Callable) -> Callable:
    """What the notebook hands the explorer: use_or_reference's (its line kept quiet)."""
    with contextlib.redirect_stdout(io.StringIO()):
        passed = use_or_reference(name, function)
    if passed is function or getattr(passed, "__wrapped__", None) is not function:
        raise RuntimeError(f"the benchmark's {name} did not pass its check")
    return passed


# name -> the explorer to measure (model name, how to make it)
def explorers() -> dict[str, tuple[str, Callable]]:
    out = {name: (name, getattr(explore, name)) for name in explore.MODELS}
    out["pendulum + student"] = ("pendulum", lambda: explore.pendulum(
        eom=used("pendulum_eom", pendulum_eom)))
    out["quarter_car + student"] = ("quarter_car", lambda: explore.quarter_car(
        eom_1mass=used("quarter_1mass_eom", quarter_1mass_eom_road),
        eom_2mass=used("quarter_2mass_eom", quarter_2mass_eom_road)))
    out["quarter_car 1 mass + student"] = ("quarter_car", lambda: explore.quarter_car(
        eom_1mass=used("quarter_1mass_eom", quarter_1mass_eom_road), masses=1))
    out["quarter_car + own road"] = ("quarter_car", lambda: explore.quarter_car(
        eom_2mass=used("quarter_2mass_eom", quarter_2mass_eom)))
    out["tyre + student"] = ("tyre", lambda: explore.tyre(
        eom=used("tyre_forces_eom", tyre_forces_eom)))
    return out


CPU: list[float] = []  # the kernel's CPU time per update: what a shared machine cannot inflate


def timed(slider, value: float) -> float:
    start, cpu = time.perf_counter(), time.process_time()
    slider.value = float(value)  # the message from the browser: the frame is made at once
    CPU.append(time.process_time() - cpu)
    return time.perf_counter() - start


def stopwatch(method: Callable[[], None], seconds: list[float],
              cpu: list[float] | None = None) -> Callable[[], None]:
    """``method``, appending how long each call took to ``seconds`` (and its CPU time)."""
    def run() -> None:
        start, cpu_start = time.perf_counter(), time.process_time()
        method()
        seconds.append(time.perf_counter() - start)
        if cpu is not None:
            cpu.append(time.process_time() - cpu_start)
    return run


async def rest() -> None:
    await asyncio.sleep(engine.SETTLE + 0.05)  # a pause: the axes grow now


OTHER: list[float] = []  # seconds per choice, Pin, Clear and Reset
OTHER_CPU: list[float] = []  # their CPU time
SETTLE_CPU: list[float] = []  # the settles' CPU time
KIND_CPU: dict[str, list[float]] = {}  # CPU seconds by kind: "choice", "Pin", "settle", ...


def pressed(action: Callable[[], None], kind: str) -> None:
    stopwatch(action, OTHER, OTHER_CPU)()
    KIND_CPU.setdefault(kind, []).append(OTHER_CPU[-1])


def set_choice(control, value) -> Callable[[], None]:
    def run() -> None:
        control.value = value
    return run


async def other_controls(e) -> None:
    """Each option of each choice and back, then Pin, Clear and Reset, each timed."""
    for control in e.choices.values():
        if control.disabled:
            continue
        start = control.value
        for _label, value in control.options:
            if value != start:
                pressed(set_choice(control, value), "choice")
                await asyncio.sleep(0)
        pressed(set_choice(control, start), "choice")
    for action, kind in ((e.pin, "Pin"), (e.clear, "Clear"), (e.reset, "Reset")):
        pressed(action, kind)
        await asyncio.sleep(0)


async def sweep(e, name: str, n: int) -> list[tuple[str, float, float, bool]]:
    """(slider, value, seconds, failed) for every slider over its whole range."""
    out = []
    for label, slider in e.sliders.items():
        if slider.disabled:
            continue
        up = np.linspace(slider.min, slider.max, n)
        for value in np.concatenate([up, up[::-1]]):
            out.append((label, float(value), timed(slider, value), e.error is not None))
            await asyncio.sleep(0)  # the next message from the browser
        await rest()
        await other_controls(e)  # the axes as the sweep left them: Pin, choices, Reset
    return out


async def corners(e, name: str) -> list[tuple[str, float, float, bool]]:
    out = []
    names = [n for n in MAIN[name] if not e.sliders[n].disabled]
    for combo in itertools.product(*[(e.sliders[n].min, e.sliders[n].max) for n in names]):
        for label, value in zip(names, combo, strict=True):
            out.append((label, value, timed(e.sliders[label], value), e.error is not None))
            await asyncio.sleep(0)
    await rest()
    e.reset()
    return out


async def measure(name: str, make: Callable, n: int) -> tuple[list, list, object]:
    e = make().explorer
    settles = []
    # the engine schedules self._settle after a pause
    e._settle = stopwatch(e._settle, settles, SETTLE_CPU)
    rows = await sweep(e, name, n) + await corners(e, name)
    return rows, settles, e.backgrounds


async def ahead(make: Callable) -> list[float]:
    """Seconds per batch of frames sent ahead, touching each slider in turn."""
    e = make().explorer
    out = []
    frames = e.frames_ahead
    frames.send = stopwatch(frames.send, out)  # FramesAhead schedules self.send itself
    for label, slider in e.sliders.items():
        if slider.disabled:
            continue
        e._on_live(e.canvas, {"type": "touch", "name": label})
        while frames.queue or frames.next is not None:
            # the page says it has had every frame (a fast link): the window never stops them
            e._on_live(e.canvas, {"type": "ack", "seen": e.ahead})
            await asyncio.sleep(0)
    return out


def naive(name: str, model, values: dict) -> float:
    """One change of interact + %matplotlib inline: solve, new figure, PNG."""
    start = time.perf_counter()
    result = model.solve(values)
    fig, axes = plt.subplots(1, 3, figsize=(9.6, 3.0), dpi=72)
    for ax, key in zip(axes, [*model.study, model.study[0]], strict=True):
        ax.plot(result["t"], result[key])
        ax.grid(True)
    with io.BytesIO() as png:
        fig.savefig(png, format="png")
    plt.close(fig)
    return time.perf_counter() - start


def median_p95(ms: np.ndarray) -> str:
    """"median/p95" of ms, or "none" (no frames ahead: a solve slower than ahead.AHEAD_SLOW)."""
    return f"{np.median(ms):6.1f}/{np.percentile(ms, 95):5.1f}" if ms.size else "none"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--values", type=int, default=21, help="values per slider and direction")
    parser.add_argument("--only", default="", help="only the explorers whose name has this")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"{'explorer':28s} {'updates':>7s} {'median ms':>9s} {'p95 ms':>7s} {'max ms':>7s} "
          f"{'slowest slider':>22s} {'failed':>6s} {'settle ms':>9s} {'naive med':>9s} "
          f"{'CPU med/p95':>12s} {'ahead n':>7s} {'ahead med/p95':>13s} "
          f"{'all n':>6s} {'all med/p95':>12s} {'all CPU med/p95':>15s} {'bg':>4s} "
          f"{'panels/cached':>13s}")
    for name, (model_name, make) in explorers().items():
        if args.only not in name:
            continue
        model = explore.MODELS[model_name]
        CPU.clear()
        OTHER.clear()
        OTHER_CPU.clear()
        KIND_CPU.clear()
        SETTLE_CPU.clear()
        rows, settles, backgrounds = asyncio.run(measure(model_name, make, args.values))
        cpu = 1e3 * np.array(CPU)
        ms = 1e3 * np.array([r[2] for r in rows])
        slow = max(rows, key=lambda r: r[2])
        model = make().explorer.model  # (with the student's function, if any)
        values = {**model.parameters.defaults(), **{c.name: c.default for c in model.choices}}
        naive_ms = 1e3 * np.median([naive(name, model, values) for _ in range(8)])
        settle_ms = 1e3 * np.median(settles) if settles else float("nan")
        everything = np.concatenate([ms, 1e3 * np.array(settles), 1e3 * np.array(OTHER)])
        all_cpu = np.concatenate([cpu, 1e3 * np.array(OTHER_CPU + SETTLE_CPU)])
        kinds = {"slider": list(cpu / 1e3), "settle": SETTLE_CPU, **KIND_CPU}
        made = backgrounds.made
        sent = 1e3 * np.array(asyncio.run(ahead(make)))
        print(f"{name:28s} {len(rows):7d} {np.median(ms):9.1f} {np.percentile(ms, 95):7.1f} "
              f"{ms.max():7.0f} {f'{slow[0]} = {slow[1]:.3g}':>22s} "
              f"{sum(r[3] for r in rows):6d} {settle_ms:9.0f} {naive_ms:9.1f} "
              f"{np.median(cpu):5.1f}/{np.percentile(cpu, 95):5.1f} {len(sent):7d} "
              f"{median_p95(sent):>13s} "
              f"{len(everything):6d} {np.median(everything):5.1f}/"
              f"{np.percentile(everything, 95):5.1f} "
              f"{np.median(all_cpu):7.1f}/{np.percentile(all_cpu, 95):6.1f} {made:4d} "
              f"{f'{backgrounds.layers_drawn}/{backgrounds.cached}':>13s}")
        per_slider = {}
        for label, _v, seconds, _f in rows:
            per_slider.setdefault(label, []).append(1e3 * seconds)
        print("    " + ", ".join(f"{k} {np.median(v):.0f}/{np.percentile(v, 95):.0f}"
                                  for k, v in per_slider.items()) + "  (median/p95 ms)")
        print("    CPU by kind: " + ", ".join(
            f"{k} {len(v)}x {1e3 * np.median(v):.0f}/{1e3 * np.percentile(v, 95):.0f}"
            for k, v in kinds.items() if v) + "  (median/p95 ms)")


if __name__ == "__main__":
    main()
