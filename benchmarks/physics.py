"""The physics beyond the handout: key numbers and how long each solve takes.

Run it by hand:   .venv/bin/python benchmarks/physics.py
Options:          --repeat N     timed calls per case (default 5; the median is shown)
                  --corners N    random calls at the ends of the documented ranges
                                 (default 200), to find the slowest one
                  --seed S       seed of that search (default 0)

Prints
    1. the quarter car's modes: natural frequencies, damping ratios (handout values);
    2. the stops of the three brakes in both slip units, with the ideal V0^2 / (2 D/m);
    3. Task 3.1 in both slip units;
    4. rides over ISO 8608 roads: RMS of a solve against the frequency response;
    5. the pendulum's exact period;
    6. the slowest brake_to_stop / accelerate calls inside the BRAKING table's
       physical ranges and slider ranges (any call over ~2 s is a bug).
Times are wall-clock medians [ms] on this machine; nothing here is asserted.
"""

from __future__ import annotations

import argparse
import math
import random
import statistics
import time
import warnings

import numpy as np

from vdlab.ode.solver import ode45
from vdlab.sessions.pendulum.pendulum import PARAMETERS as PENDULUM
from vdlab.sessions.pendulum.pendulum import pendulum_period
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    quarter_2mass_eom,
    static_equilibrium_2mass,
)
from vdlab.sessions.quarter_car.ride import (
    frequency_response_2mass,
    modes_1mass,
    modes_2mass,
    rms_2mass,
)
from vdlab.sessions.quarter_car.roads import iso8608_road
from vdlab.sessions.tyre.braking import brake_to_stop
from vdlab.sessions.tyre.tyre import BRAKING, accelerate

Q1 = PARAMETERS_1MASS.defaults()
Q2 = PARAMETERS_2MASS.defaults()
TYRE = BRAKING.defaults()


def timed(repeat: int, function, *args, **kwargs):
    """(result, median ms, slowest ms) of `repeat` calls of function(*args, **kwargs)."""
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function(*args, **kwargs)
        times.append(1e3 * (time.perf_counter() - start))
    return result, statistics.median(times), max(times)


def suspension(repeat: int) -> None:
    print("1. Quarter car modes (handout parameters)")
    one, ms1, _ = timed(repeat, modes_1mass, Q1["m"], Q1["K"], Q1["c"])
    two, ms2, _ = timed(repeat, modes_2mass, Q2["mu"], Q2["ms"], Q2["K"], Q2["kt"], Q2["c"])
    print(f"  {'':22} {'f_undamped':>11} {'f_n':>8} {'zeta':>7} {'f_d':>8}")
    rows = [("one mass", one, 0), ("two masses: body", two, 0), ("two masses: wheel hop", two, 1)]
    for name, md, k in rows:
        print(f"  {name:22} {md.f_undamped[k]:9.3f}Hz {md.f_n[k]:6.3f}Hz "
              f"{md.zeta[k]:7.3f} {md.f_d[k]:6.3f}Hz")
    print(f"  modes_1mass {ms1:.2f} ms, modes_2mass {ms2:.2f} ms")
    f = np.linspace(0.0, 30.0, 3001)
    _, ms_fr, _ = timed(repeat, frequency_response_2mass, f, Q2["mu"], Q2["ms"], Q2["K"],
                        Q2["kt"], Q2["c"])
    print(f"  frequency_response_2mass at 3001 frequencies: {ms_fr:.2f} ms\n")


def braking(repeat: int) -> None:
    V0, m, D = TYRE["V0"], TYRE["m"], TYRE["D"]
    ideal = V0**2 / (2 * D / m)
    print(f"2. Braking from {3.6 * V0:.0f} km/h (no brake can beat V0^2/(2 D/m) = {ideal:.2f} m "
          f"in {V0 / (D / m):.3f} s)")
    print(f"  {'slip':8} {'brake':9} {'T (N*m)':>8} {'t_stop (s)':>11} {'x_stop (m)':>11} "
          f"{'x/ideal':>8} {'t_lock (s)':>11} {'points':>7} {'time (ms)':>10}")
    for slip in ["ratio", "percent"]:
        for T in [TYRE["T"], -1500.0]:
            for brake in ["torque", "friction", "abs"]:
                r, ms, _ = timed(repeat, brake_to_stop, T=T, brake=brake, slip=slip)
                lock = "-" if r.t_lock is None else f"{r.t_lock:.3f}"
                print(f"  {slip:8} {brake:9} {T:8.0f} {r.t_stop:11.3f} {r.x_stop:11.2f} "
                      f"{r.x_stop / ideal:8.3f} {lock:>11} {r.t.size:7d} {ms:10.1f}")
    print()


def driving(repeat: int) -> None:
    print("3. Task 3.1, T = 500 N*m for 10 s from rest")
    for slip in ["ratio", "percent"]:
        r, ms, _ = timed(repeat, accelerate, slip=slip)
        print(f"  {slip:8} x = {r.x_end:7.2f} m, Vx = {r.Vx_end:6.3f} m/s, "
              f"omega R = {r.omega_end * TYRE['R']:8.2f} m/s   {r.t.size:5d} points "
              f"{ms:7.1f} ms")
    print()


def rides(repeat: int) -> None:
    g, mu, ms, K, kt, c = (Q2[k] for k in ("g", "mu", "ms", "K", "kt", "c"))
    speed, duration, settle = 20.0, 30.0, 5.0
    print(f"4. Two masses on ISO 8608 roads at {speed:g} m/s (RMS over {duration:g} s, one "
          f"period of the road, after a {settle:g} s settle; 'FR' is sum |H|^2 A^2/2)")
    print(f"  {'class':6} {'build (ms)':>10} {'ode45 (ms)':>10} {'body acc (m/s^2)':>17} "
          f"{'FR':>7} {'travel (mm)':>12} {'FR':>7} {'tyre load (N)':>14} {'FR':>7}")
    for road_class in "ABCDE":
        road, ms_build, _ = timed(repeat, iso8608_road, road_class, speed, duration)
        xs, xu = static_equilibrium_2mass(g, mu, ms, K, kt, y=road(0.0)[0])

        def rhs(t, z, road=road):
            return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road=road)

        sol, ms_solve, _ = timed(1, ode45, rhs, [0.0, settle + duration], [xs, 0.0, xu, 0.0])
        got = rms_2mass(sol.t, sol.Z, g, mu, ms, K, kt, c, road, t_start=settle)
        H = frequency_response_2mass(speed * road.n, mu, ms, K, kt, c)
        fr = [math.sqrt(np.sum(np.abs(h) ** 2 * road.amplitudes**2 / 2))
              for h in (H.body_acc, H.travel, kt * H.tyre)]
        print(f"  {road_class:6} {ms_build:10.1f} {ms_solve:10.0f} {got.body_acc:17.3f} "
              f"{fr[0]:7.3f} {1e3 * got.travel:12.2f} {1e3 * fr[1]:7.2f} "
              f"{got.tyre_load:14.1f} {fr[2]:7.1f}")
    print()


def pendulum(repeat: int) -> None:
    g, L = PENDULUM["g"].default, PENDULUM["L"].default
    print(f"5. Pendulum period, g = {g:g}, L = {L:g} m (small angles: "
          f"{2 * math.pi * math.sqrt(L / g):.4f} s)")
    for degrees in [5, 30, 90, 150, 175]:
        T, ms, _ = timed(repeat, pendulum_period, math.radians(degrees), g, L)
        print(f"  theta0 = {degrees:3d} deg: T = {T:.4f} s   ({ms:.3f} ms)")
    print()


def _corner(rng: random.Random, slider: bool) -> dict:
    """A random call at or near the ends of the physical (or the slider) ranges."""
    values = {}
    for name in ["m", "J", "R", "B", "C", "D", "E", "V0"]:
        p = BRAKING[name]
        low, high = (p.slider[0], p.slider[1]) if slider else (p.minimum, p.maximum)
        pick = rng.random()
        if pick < 0.3:
            values[name] = low
        elif pick < 0.6:
            values[name] = high
        elif low > 0:
            values[name] = math.exp(rng.uniform(math.log(low), math.log(high)))
        else:
            values[name] = rng.uniform(low, high)
    p = BRAKING["T"]
    low, high = (p.slider[0], p.slider[1]) if slider else (p.minimum, p.maximum)
    values["T"] = -max(abs(rng.choice([low, high, rng.uniform(low, high)])), 1.0)
    values["V0"] = max(values["V0"], 1.0)
    return values


def slowest(count: int, seed: int) -> None:
    rng = random.Random(seed)
    print(f"6. The slowest of {count} calls at the ends of BRAKING's documented ranges "
          f"(seed {seed})")
    results, refused = [], {}
    for _ in range(count):
        values = _corner(rng, slider=rng.random() < 0.5)
        slip = rng.choice(["ratio", "percent"])
        if rng.random() < 0.2:
            values["T"] = -values["T"]
            values["t_end"] = rng.choice([BRAKING["t_end"].slider[1], BRAKING["t_end"].maximum])
            what = f"accelerate(slip={slip!r})"

            def call(values=values, slip=slip):
                return accelerate(**values, slip=slip)
        else:
            brake = rng.choice(["torque", "friction", "abs"])
            what = f"brake_to_stop(brake={brake!r}, slip={slip!r})"

            def call(values=values, slip=slip, brake=brake):
                return brake_to_stop(**values, brake=brake, slip=slip)
        start = time.perf_counter()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                out = f"{call().t.size} points"
        except ValueError as error:  # a clear refusal: the parameter set leaves the model
            words = [w for w in str(error).split()[:8] if not any(c.isdigit() for c in w)]
            reason = " ".join(words[:5])
            refused[reason] = refused.get(reason, 0) + 1
            out = f"refused: {str(error)[:70]}"
        except Exception as error:  # anything else is a bug worth reporting
            out = f"ERROR {type(error).__name__}: {str(error)[:70]}"
        results.append((time.perf_counter() - start, what, values, out))
    results.sort(key=lambda r: -r[0])
    errors = [r for r in results if r[3].startswith("ERROR")]
    print(f"  {sum(refused.values())} refused with a clear ValueError, {len(errors)} other "
          "errors; refusals by their first words:")
    for reason, times in sorted(refused.items(), key=lambda item: -item[1]):
        print(f"  {times:5d}  {reason} ...")
    for seconds, what, values, out in results[:5] + errors[:5]:
        shown = ", ".join(f"{k}={v:.4g}" for k, v in values.items())
        print(f"  {seconds * 1e3:8.0f} ms  {what}  {shown}\n  {'':11} {out}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--corners", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    suspension(args.repeat)
    braking(args.repeat)
    driving(args.repeat)
    rides(args.repeat)
    pendulum(args.repeat)
    slowest(args.corners, args.seed)


if __name__ == "__main__":
    main()
