"""How fast are vdlab's solves, next to a naive port and to the handout's code under Octave?

Run it by hand:   make bench        (or .venv/bin/python benchmarks/solve.py)
Options:          --repeat N        timed solves per case and solver (default 21)
                  --quick           5 timed solves, for a fast look
                  --no-octave       skip GNU Octave even if it is installed

For each of the handout's five cases the same equations are solved by

    vdlab     vdlab.ode45 with vdlab's equations of motion (every argument checked
              on every call), MATLAB's defaults: rtol 1e-3, atol 1e-6, a largest
              step of a tenth of the span, 4 output points per step
    naive     the equations written with the math module and handed to
              solve_ivp(f, tspan, z0, method="RK45", rtol=1e-3, atol=1e-6,
              max_step=1.0): the same method, tolerances and steps, no checks
    inf       the same solve_ivp call at its own default max_step=inf (for information)
    on RK45   vdlab's checked equations, given a read-only copy of z as ode45 gives
              them, on solve_ivp's RK45 with naive's settings: what vdlab would cost
              without its own Dormand-Prince stepper (vdlab.ode._dopri, Python floats).
              The stepper stays only while RK45/naive is above 1.11 (0.9x the speed)
    Octave    the handout's MATLAB code (benchmarks/octave/*.m) under GNU Octave's
              ode45, if `octave-cli` is on the PATH (Debian package `octave`)

Targets (issue 9): vdlab within 10 % of naive, and at least 10x faster than Octave.
One warm-up solve comes first; then the Python solvers take turns, so a slow
moment of the machine hits all of them alike. Times are the median (and the
minimum) in milliseconds of CPU time (time.process_time, Octave's cputime), so
other programs sharing the machine do not count. Octave is timed the same way
inside one Octave run.
Last come the answers of Tasks 3.1 and 3.2, checked against an exact invariant.
"""

from __future__ import annotations

import argparse
import math
import shutil
import statistics
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import vdlab
from vdlab import ode45, pendulum_eom, quarter_1mass_eom, quarter_2mass_eom, tyre_forces_eom
from vdlab.sessions.pendulum.pendulum import PARAMETERS as PEND
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_1MASS as ONE
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_2MASS as TWO
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING

TSPAN = (0.0, 10.0)  # every handout case runs for 10 s
RTOL, ATOL = 1e-3, 1e-6  # MATLAB's RelTol and AbsTol, ode45's defaults
MAX_STEP = 0.1 * (TSPAN[1] - TSPAN[0])  # ode45's default largest step, as in MATLAB
OCTAVE_DIR = Path(__file__).parent / "octave"

p, q1, q2 = PEND.defaults(), ONE.defaults(), TWO.defaults()
drive, brake = DRIVING.defaults(), BRAKING.defaults()
TYRE = ("m", "J", "R", "B", "C", "D")
SINE, STEP = vdlab.sine_road(), vdlab.step_road()


# ---------------------------------------------------------------- naive ports (math only)


def naive_pendulum(t, z, g, L, b, m):
    return [z[1], -(g / L) * math.sin(z[0]) - (b / (m * L**2)) * z[1]]


def naive_one_mass(t, z, g, m, K, c):
    y, ydot = 0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def naive_two_masses(t, z, g, mu, ms, K, kt, c):
    y = 0.0 if t <= 2 else 0.15
    return [z[1], -g - (K / ms) * (z[0] - z[2]) - (c / ms) * (z[1] - z[3]), z[3],
            -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])]


def naive_tyre(t, z, m, J, R, B, C, D, T):
    Vx, omega = z[1], z[2]
    wR = omega * R
    if Vx == wR:
        sx = 0.0
    elif Vx * omega < 0:  # the wheel turns the wrong way
        sx = (Vx - wR) / abs(Vx)
    else:
        sx = (Vx - wR) / max(abs(Vx), abs(wR))
    fx = -D * math.sin(C * math.atan(B * sx))
    return [Vx, fx / m, T / J - (fx * R) / J]


@dataclass
class Case:
    """One handout problem, as vdlab writes it and as a naive port writes it."""

    name: str
    octave: str  # the case's name in benchmarks/octave/bench_handout.m
    vdlab: Callable  # fun(t, z) built on vdlab's equations of motion
    naive: Callable  # fun(t, z) written with math
    z0: list[float]


def handout_cases() -> list[Case]:
    V0 = brake["V0"]
    pa = (p["g"], p["L"], p["b"], p["m"])
    oa = (q1["g"], q1["m"], q1["K"], q1["c"])
    ta = tuple(q2[k] for k in ("g", "mu", "ms", "K", "kt", "c"))
    da = (*(drive[k] for k in TYRE), drive["T"])
    ba = (*(brake[k] for k in TYRE), brake["T"])
    return [
        Case("T2   pendulum", "pendulum", lambda t, z: pendulum_eom(t, z, *pa),
             lambda t, z: naive_pendulum(t, z, *pa), [p["theta0"], 0.0]),
        Case("2.1  one mass, sine road", "one_mass",
             lambda t, z: quarter_1mass_eom(t, z, *oa, SINE),
             lambda t, z: naive_one_mass(t, z, *oa), [0.0, 0.0]),
        Case("2.2  two masses, step road", "two_masses",
             lambda t, z: quarter_2mass_eom(t, z, *ta, STEP),
             lambda t, z: naive_two_masses(t, z, *ta), [0.0] * 4),
        Case("3.1  accelerate T=500", "accelerate", lambda t, z: tyre_forces_eom(t, z, *da),
             lambda t, z: naive_tyre(t, z, *da), [0.0, 0.0, 0.0]),
        Case("3.2  brake T=-300", "brake", lambda t, z: tyre_forces_eom(t, z, *ba),
             lambda t, z: naive_tyre(t, z, *ba), [0.0, V0, V0 / brake["R"]]),
    ]


def on_scipy_rk45(fun: Callable) -> Callable:
    """fun(t, z) as ode45 calls it (a read-only copy of z), for SciPy's own RK45."""
    def rhs(t, y):
        z = y.copy()
        z.setflags(write=False)
        return np.asarray(fun(t, z), dtype=float)
    return rhs


# ---------------------------------------------------------------- timing


@dataclass
class Timing:
    median_ms: float
    min_ms: float
    points: int  # number of output times


def time_solvers(solvers: list[Callable], repeat: int) -> list[Timing]:
    """Warm up each solver once, then time `repeat` solves of each, taking turns."""
    results = [solve() for solve in solvers]  # warm-up; also gives the point counts
    seconds: list[list[float]] = [[] for _ in solvers]
    for _ in range(repeat):
        for k, solve in enumerate(solvers):
            start = time.process_time()
            solve()
            seconds[k].append(time.process_time() - start)
    return [Timing(1e3 * statistics.median(s), 1e3 * min(s), len(r.t))
            for r, s in zip(results, seconds, strict=True)]


def run_octave(repeat: int) -> dict[str, Timing]:
    """{case: Timing} from Octave's ode45 on the handout's code; empty without Octave."""
    if shutil.which("octave-cli") is None:
        return {}
    out = subprocess.run(
        ["octave-cli", "--no-gui", "--quiet", "--eval", f"repeat = {repeat}; bench_handout"],
        cwd=OCTAVE_DIR, capture_output=True, text=True, timeout=1800, check=True,
    ).stdout
    rows = (line.split() for line in out.splitlines() if line.strip())
    return {name: Timing(float(med), float(low), int(points)) for name, med, low, points in rows}


# ---------------------------------------------------------------- printing


def ms(timing: Timing) -> str:
    return f"{timing.median_ms:7.2f} ({timing.min_ms:6.2f})"


def print_table(cases: list[Case], repeat: int, octave: dict[str, Timing]) -> None:
    print(f"Solve times [ms], median (min) of {repeat} solves after one warm-up; "
          f"rtol={RTOL:g}, atol={ATOL:g}, max_step={MAX_STEP:g} s.\n")
    header = (f"{'case':<28} {'vdlab ode45':>17} {'naive':>17} {'vdlab/naive':>11} "
              f"{'Octave ode45':>17} {'Octave/vdlab':>12} | {'points v/n/O':>14} {'inf ms':>7} "
              f"{'on RK45':>8} {'RK45/naive':>10}")
    print(header)
    print("-" * len(header))
    for case in cases:
        solvers = [
            partial(ode45, case.vdlab, TSPAN, case.z0),
            partial(solve_ivp, case.naive, TSPAN, case.z0, rtol=RTOL, atol=ATOL,
                    max_step=MAX_STEP),
            partial(solve_ivp, case.naive, TSPAN, case.z0, rtol=RTOL, atol=ATOL),
            partial(solve_ivp, on_scipy_rk45(case.vdlab), TSPAN, case.z0, rtol=RTOL, atol=ATOL,
                    max_step=MAX_STEP),
        ]
        v, n, i, k = time_solvers(solvers, repeat)
        o = octave.get(case.octave)
        octave_cols = (f"{ms(o):>17} {o.median_ms / v.median_ms:11.1f}x" if o else
                       f"{'-':>17} {'-':>12}")
        points = f"{v.points}/{n.points}/{o.points if o else '-'}"
        print(f"{case.name:<28} {ms(v):>17} {ms(n):>17} {v.median_ms / n.median_ms:11.3f} "
              f"{octave_cols} | {points:>14} {i.median_ms:7.2f} {k.median_ms:8.2f} "
              f"{k.median_ms / n.median_ms:10.3f}")
    print("\nvdlab/naive: median over median (target <= 1.10); Octave/vdlab (target >= 10);")
    print("RK45/naive: vdlab's equations on SciPy's RK45 (vdlab keeps its own stepper while "
          "this is > 1.11).")
    print("naive returns one point per step, vdlab four (MATLAB's Refine = 4), Octave its own.")
    if not octave:
        print("Octave: not installed (apt-get install octave), or --no-octave given.")


def print_packaged(repeat: int) -> None:
    """The packaged Task 3 calls and solve(), which the explorers use."""
    print("\nPackaged calls [ms], median (min):")
    rows = [("vdlab.accelerate()", vdlab.accelerate),
            ("vdlab.brake_to_stop()", vdlab.brake_to_stop)]
    for name, call in rows:
        (t,) = time_solvers([lambda call=call: call().solution], repeat)
        print(f"  {name:<26} {ms(t)}")


def print_answers() -> None:
    """The numbers Tasks 3.1 and 3.2 ask for, at MATLAB's and at tight tolerances."""
    print("\nTask 3.1: T = 500 N*m from standstill, after 10 s")
    for accurate in (False, True):
        a = vdlab.accelerate(accurate=accurate)
        label = "accurate=True " if accurate else "default tols  "
        print(f"  {label} x = {a.x_end:.6f} m    Vx = {a.Vx_end:.6f} m/s")
    m, J, R, T, V0 = (brake[k] for k in ("m", "J", "R", "T", "V0"))
    t_exact = V0 * (m * R + J / R) / abs(T)  # from d/dt (m R Vx + J omega) = T
    print(f"\nTask 3.2: T = {T:g} N*m from {V0 * 3.6:g} km/h")
    print(f"  exact stop time V0 (m R + J/R) / |T| = {t_exact:.10f} s")
    for accurate in (False, True):
        s = vdlab.brake_to_stop(accurate=accurate)
        label = "accurate=True " if accurate else "default tols  "
        error = abs(s.t_stop - t_exact) / t_exact
        print(f"  {label} t_stop = {s.t_stop:.10f} s    x_stop = {s.x_stop:.6f} m"
              f"    relative error of t_stop = {error:.1e}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=21, help="timed solves per case (21)")
    parser.add_argument("--quick", action="store_true", help="only 5 timed solves per case")
    parser.add_argument("--no-octave", action="store_true", help="skip GNU Octave")
    args = parser.parse_args()
    repeat = 5 if args.quick else args.repeat
    if repeat < 1:
        parser.error("--repeat must be at least 1")
    octave = {} if args.no_octave else run_octave(repeat)
    print_table(handout_cases(), repeat, octave)
    print_packaged(repeat)
    print_answers()


if __name__ == "__main__":
    main()
