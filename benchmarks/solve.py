"""How fast is vdlab.ode45 compared with a naive port to SciPy's solve_ivp?

Run it by hand:   make bench        (or .venv/bin/python benchmarks/solve.py)
Options:          --repeat N        timed solves per case and solver (default 21)
                  --quick           5 timed solves, for a fast look

For every handout case the same vdlab equation of motion is solved by

    ode45     vdlab.ode45(fun, tspan, z0, ...), MATLAB's defaults
    naive     solve_ivp(fun, tspan, z0, method="RK45", rtol=1e-3, atol=1e-6, max_step=0.1*span)
    inf       the same solve_ivp call at its own default max_step=inf (for information)

Both ode45 and the naive port use Dormand-Prince 5(4) with the same tolerances
and the same largest step, so the ratio ode45/naive measures only what the
wrapper adds (argument checks, refine points, breakpoints, events). One
warm-up solve comes first; then the solvers take turns, so a slow moment of
the machine hits all of them alike. Times are the median and the minimum [ms].

If ode45 is more than 5 % slower than the naive port anywhere, those cases are
timed once more with ode45(..., refine=1) to show what its extra output costs.
Last come the answers of Tasks 3.1 and 3.2, checked against an exact invariant.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np
from scipy.integrate import solve_ivp

import vdlab
from vdlab import (
    event,
    ode45,
    pendulum_eom,
    quarter_1mass_eom,
    quarter_2mass_eom,
    tyre_forces_eom,
)

RTOL, ATOL = 1e-3, 1e-6  # MATLAB's RelTol and AbsTol, ode45's defaults
TSPAN = (0.0, 10.0)  # every handout case runs for 10 s
MAX_STEP = 0.1 * (TSPAN[1] - TSPAN[0])  # ode45's default largest step, as in MATLAB

# Session 3 parameters: a quarter of the car on one wheel.
TYRE = {"m": 300.0, "J": 1.0, "R": 0.3, "B": 0.18, "C": 1.5, "D": 3000.0}
V0 = 100 / 3.6  # Task 3.2: braking from 100 km/h [m/s]
T_BRAKE = -300.0  # Task 3.2 brake torque [N*m]


@dataclass
class Case:
    """One handout problem: an equation of motion and its start."""

    name: str
    fun: Callable  # fun(t, z) -> dz/dt, shared by both solvers
    z0: list[float]
    breakpoints: tuple[float, ...] = ()  # ode45 only: the naive port has none
    events: Callable | None = None  # a vdlab.event, given to both solvers


@dataclass
class Timing:
    """What one solver did on one case."""

    median_ms: float
    min_ms: float
    points: int  # number of output times
    nfev: int  # calls of fun
    ended: str  # "tf" (end of tspan), "event" or "ABORT"


# ---------------------------------------------------------------- the cases


def pendulum(L: float, b: float) -> Callable:
    """Session 1: m = 1 kg, g = 9.81 m/s^2."""
    return lambda t, z: pendulum_eom(t, z, 9.81, L, b, 1.0)


def one_mass(road) -> Callable:
    """Task 2.1: m = 440 kg, K = 22000 N/m, c = 2800 N*s/m, g = 9.8 m/s^2."""
    return lambda t, z: quarter_1mass_eom(t, z, 9.8, 440.0, 22000.0, 2800.0, road)


def two_mass(road) -> Callable:
    """Task 2.2: mu = 40 kg, ms = 400 kg, K = 22000, kt = 190000 N/m, c = 2800 N*s/m."""
    return lambda t, z: quarter_2mass_eom(t, z, 9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0, road)


def tyre(T: float) -> Callable:
    """Session 3: the wheel with a constant drive (+) or brake (-) torque T [N*m]."""
    return lambda t, z: tyre_forces_eom(t, z, **TYRE, T=T)


def handout_cases() -> list[Case]:
    theta0 = [np.deg2rad(30.0), 0.0]  # 30 degrees, at rest
    sine, step = vdlab.sine_road(), vdlab.step_road()
    smooth_step = vdlab.step_road(rise_time=0.01)  # Task 2.3: the damper needs a finite ydot
    car_stops = event(lambda t, z: z[1], terminal=True, direction=-1)  # Vx falls to 0
    return [
        Case("T2   pendulum L=3 b=1", pendulum(3.0, 1.0), theta0),
        Case("T4   pendulum L=0.5 b=1", pendulum(0.5, 1.0), theta0),
        Case("T4   pendulum L=2 b=1", pendulum(2.0, 1.0), theta0),
        Case("T4   pendulum L=1 b=1", pendulum(1.0, 1.0), theta0),
        Case("T4   pendulum L=1 b=5", pendulum(1.0, 5.0), theta0),
        Case("T4   pendulum L=1 b=10", pendulum(1.0, 10.0), theta0),
        Case("2.1  1-mass, sine road", one_mass(sine), [0.0, 0.0]),
        Case("2.2  2-mass, step road", two_mass(step), [0.0] * 4),
        Case("2.2  2-mass, step, bp=[2]", two_mass(step), [0.0] * 4, breakpoints=(2.0,)),
        Case(
            "2.3  1-mass, 10 ms step, bp",
            one_mass(smooth_step),
            [0.0, 0.0],
            breakpoints=smooth_step.breakpoints,
        ),
        Case("2.3  2-mass, sine road", two_mass(sine), [0.0] * 4),
        Case("3.1  accelerate T=500", tyre(500.0), [0.0, 0.0, 0.0]),
        Case("3.2  brake T=-300, event", tyre(T_BRAKE), [0.0, V0, V0 / 0.3], events=car_stops),
    ]


# ---------------------------------------------------------------- the solvers


def solve_ode45(case: Case, refine: int = 4):
    """refine=4 is MATLAB's default: 3 interpolated points inside every step, plus its end."""
    return ode45(
        case.fun, TSPAN, case.z0, refine=refine, breakpoints=case.breakpoints, events=case.events
    )


def solve_naive(case: Case, max_step: float):
    return solve_ivp(
        case.fun, TSPAN, case.z0, method="RK45", rtol=RTOL, atol=ATOL,
        max_step=max_step, events=case.events,
    )


def brake_to_stop_solution():
    """Task 3.2 the packaged way; its ode45 result carries points, nfev and status."""
    return vdlab.brake_to_stop().solution


def how_it_ended(status: int) -> str:
    """ode45 and solve_ivp share the meaning of status: 0, 1 or -1."""
    return {0: "tf", 1: "event"}.get(status, "ABORT")


def time_solvers(solvers: list[Callable], repeat: int) -> list[Timing]:
    """Warm up each solver once, then time `repeat` solves of each, taking turns."""
    results = [solve() for solve in solvers]  # warm-up; also gives points and nfev
    seconds: list[list[float]] = [[] for _ in solvers]
    for _ in range(repeat):
        for k, solve in enumerate(solvers):
            start = time.perf_counter()
            solve()
            seconds[k].append(time.perf_counter() - start)
    return [
        Timing(
            median_ms=1e3 * statistics.median(s),
            min_ms=1e3 * min(s),
            points=len(r.t),
            nfev=r.nfev,
            ended=how_it_ended(r.status),
        )
        for r, s in zip(results, seconds, strict=True)
    ]


# ---------------------------------------------------------------- printing


def ms(timing: Timing) -> str:
    """ "median (min)" in milliseconds."""
    return f"{timing.median_ms:7.2f} ({timing.min_ms:6.2f})"


def pair(a: object, b: object) -> str:
    """ "ode45/naive", lined up on the slash."""
    return f"{a:>5}/{b:<5}"


def print_table(cases: list[Case], repeat: int) -> list[tuple[Case, float]]:
    """Time every case and print one row each; return (case, ratio) pairs."""
    print(f"Solve times [ms], median (min) of {repeat} solves after one warm-up.")
    print(f"rtol={RTOL:g}, atol={ATOL:g}, max_step={MAX_STEP:g} s for both ode45 and naive.\n")
    header = (
        f"{'case':<28} {'ode45':>17} {'naive':>17} {'ratio':>6} {'points':^11} {'nfev':^11}"
        f" {'ended':^11} | {'inf ms':>7} {'nfev':>5}"
    )
    print(header)
    print("-" * len(header))
    ratios = []
    for case in cases:
        solvers = [
            partial(solve_ode45, case),
            partial(solve_naive, case, MAX_STEP),
            partial(solve_naive, case, np.inf),
        ]
        o, n, i = time_solvers(solvers, repeat)
        ratio = o.median_ms / n.median_ms
        ratios.append((case, ratio))
        print(
            f"{case.name:<28} {ms(o):>17} {ms(n):>17} {ratio:6.2f} {pair(o.points, n.points)}"
            f" {pair(o.nfev, n.nfev)} {pair(o.ended, n.ended)} | {i.median_ms:7.2f} {i.nfev:5}"
        )

    # brake_to_stop() wraps the ode45 solve of the last row and adds a stiff rescue.
    (b,) = time_solvers([brake_to_stop_solution], repeat)
    print(
        f"{'3.2  vdlab.brake_to_stop()':<28} {ms(b):>17} {'-':>17} {'-':>6}"
        f" {pair(b.points, '-')} {pair(b.nfev, '-')} {pair(b.ended, '-')} |"
    )
    print()
    print("ratio  = ode45 median / naive median; points, nfev, ended: ode45/naive.")
    print("ended  = tf: reached the end of tspan, event: stopped by the terminal event,")
    print("         ABORT: the step size collapsed.")
    print("inf    = solve_ivp at its own default max_step=inf (median ms, nfev), for information.")
    return ratios


def explain_slow_cases(slow: list[Case], repeat: int) -> None:
    """Split ode45's extra time: its refine points, or the rest of the wrapper?"""
    print(f"\node45 is more than 5 % slower than the naive port on {len(slow)} case(s).")
    print("ode45 returns 4 points per step (MATLAB's Refine = 4), the naive port 1 per step.")
    print("Timing ode45 again with refine=1 shows how much of the gap that output costs:\n")
    header = (
        f"{'case':<28} {'ode45':>9} {'refine=1':>9} {'naive':>9} {'refine=1/naive':>15}"
        f" {'extra us/step':>14}"
    )
    print(header)
    print("-" * len(header))
    for case in slow:
        solvers = [
            partial(solve_ode45, case),
            partial(solve_ode45, case, 1),
            partial(solve_naive, case, MAX_STEP),
        ]
        o, r1, n = time_solvers(solvers, repeat)
        steps = solve_ode45(case).nsteps
        per_step = 1e3 * (o.median_ms - r1.median_ms) / steps  # what refine adds [us]
        print(
            f"{case.name:<28} {o.median_ms:9.2f} {r1.median_ms:9.2f} {n.median_ms:9.2f}"
            f" {r1.median_ms / n.median_ms:15.2f} {per_step:14.1f}"
        )
    print("\nextra us/step = (ode45 - refine=1) / accepted steps: the cost of the refine points.")


def print_answers() -> None:
    """The numbers Tasks 3.1 and 3.2 ask for, at MATLAB's and at tight tolerances."""
    print("\nTask 3.1: T = 500 N*m from standstill, after 10 s")
    for accurate in (False, True):
        a = vdlab.accelerate(accurate=accurate)
        label = "accurate=True " if accurate else "default tols  "
        print(f"  {label} x = {a.x_end:.6f} m    Vx = {a.Vx_end:.6f} m/s")

    m, J, R = TYRE["m"], TYRE["J"], TYRE["R"]
    t_exact = V0 * (m * R + J / R) / abs(T_BRAKE)  # from d/dt (m R Vx + J omega) = T
    print(f"\nTask 3.2: T = {T_BRAKE:g} N*m from {V0 * 3.6:g} km/h")
    print(f"  exact stop time V0 (m R + J/R) / |T| = {t_exact:.10f} s")
    for accurate in (False, True):
        s = vdlab.brake_to_stop(accurate=accurate)
        label = "accurate=True " if accurate else "default tols  "
        error = abs(s.t_stop - t_exact) / t_exact
        print(
            f"  {label} t_stop = {s.t_stop:.10f} s    x_stop = {s.x_stop:.6f} m"
            f"    relative error of t_stop = {error:.1e}"
        )
        print(f"  {'':14} ({s.method})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=21, help="timed solves per case (21)")
    parser.add_argument("--quick", action="store_true", help="only 5 timed solves per case")
    args = parser.parse_args()
    repeat = 5 if args.quick else args.repeat
    if repeat < 1:
        parser.error("--repeat must be at least 1")

    ratios = print_table(handout_cases(), repeat)
    slow = [case for case, ratio in ratios if ratio > 1.05]
    if slow:
        explain_slow_cases(slow, repeat)
    print_answers()


if __name__ == "__main__":
    main()
