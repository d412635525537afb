"""Session 2, Task 2.3's answer: the roads swapped, and the damper's kick.

    check_answer("task2.3_swap", a_peak_1, xs_end_2)

The student writes the two right-hand sides with the roads swapped (the one-mass body on
the step, the two-mass body on the sine, from z0 = 0 as in the handout), then rides the
one-mass model over a step that rises over 10 ms. Registered when exercises.py, the module
the session's record names, is imported.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    quarter_1mass_eom,
    quarter_2mass_eom,
)
from vdlab.sessions.quarter_car.roads import PARAMETERS as ROADS
from vdlab.sessions.quarter_car.roads import sine_road, step_road

_sine = sine_road()
_h, _t_step = (ROADS[p].default for p in ("height", "t_step"))
_one = PARAMETERS_1MASS.defaults()
_two = PARAMETERS_2MASS.defaults()
_g2, _mu, _ms, _K, _kt = (_two[p] for p in ("g", "mu", "ms", "K", "kt"))


# --- Task 2.3's check (issues 21, 29): the student writes the two right-hand sides with the
# roads swapped (the one-mass body on the step, the two-mass body on the sine, from z0 = 0 as
# in the handout), then rides the one-mass model over the step that rises over 10 ms. The
# one-mass number is the body's peak acceleration after the step: the damper's kick c·ydot/m,
# so it depends on c, on the road's ydot and on how fast the road rises (the body's position
# at 10 s, checked before, was the rest position 0.15 - mg/K whatever c and ydot were).
# With numbers of their own (K and c vary) the slips' values move, and some pairs meet
# somewhere in the grids (the 100 ms ramp's peak and the answer in g are both about a tenth
# of the right value; the peak without the damper swings with K): a value there is told
# both slips (named_apart), never only the one that happens to come first.

_KICK_RISE = 0.01  # [s] the notebook's step_road(rise_time=0.01)
# The kick's run is sampled every 0.5 ms (the notebook's tspan_kick): the peak is read off
# the samples, and ode45's own steps put only about 7 inside the 10 ms ramp, whose largest
# missed the peak by up to 4.6 % over the grids of K and c (by 0.05 % with the handout's
# numbers, by chance); every 0.5 ms it is within 0.04 % everywhere.
KICK_SAMPLES = 20001


def _step_ydot_zero(t: float) -> tuple[float, float]:
    """The step road as the handout's swap pastes it: y steps, ydot = 0 (the kick dropped)."""
    return (0.0 if t <= _t_step else _h), 0.0


def _one_mass_rhs(road, *, c: float | None = None, drop_ydot: bool = False):
    g, m, K = (_one[p] for p in ("g", "m", "K"))
    c = _one["c"] if c is None else c

    def rhs(t, z):
        y, ydot = road(t)
        return quarter_1mass_eom(t, z, g, m, K, c, road=lambda _t: (y, 0.0 if drop_ydot else ydot))
    return rhs


def _run(rhs, states: int, breakpoints, tight: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """The handout's run from z0 = 0 over [0, t_end]. ``tight``: at tight tolerance, sampled
    every 10 ms and every 10 us across the step (the ramp's peak is 10 ms wide); else as a
    student runs it, ``ode45(rhs, tspan, z0, breakpoints=...)`` with ode45's defaults (a slip
    is recognised at the value the student's own run gives for it): the one-mass kick on the
    notebook's tspan_kick (KICK_SAMPLES times), the two-mass run on [0, t_end]."""
    from vdlab.ode.solver import ode45  # the solver only for this answer: spec modules stay light

    t_end = (_one if states == 2 else _two)["t_end"]
    times = np.unique(np.concatenate([np.linspace(0.0, t_end, 1001),
                                      np.linspace(_t_step, _t_step + 0.05, 5001)]))
    if not tight:
        tspan = np.linspace(0.0, t_end, KICK_SAMPLES) if states == 2 else [0.0, t_end]
        return ode45(rhs, tspan, np.zeros(states), breakpoints=breakpoints)
    return ode45(rhs, times, np.zeros(states), breakpoints=breakpoints, rtol=1e-10, atol=1e-12)


@cache  # each slip is a solve of its own: once per session
def _peak_acceleration(road, tight: bool = False, **change) -> float:
    """The one-mass body's largest acceleration [m/s^2] after the step, on ``road``."""
    rhs = _one_mass_rhs(road, **change)
    t, Z = _run(rhs, 2, getattr(road, "breakpoints", (_t_step,)) or (_t_step,), tight)
    after = t > _t_step
    return float(max(rhs(tk, zk)[1] for tk, zk in zip(t[after], Z[after], strict=True)))


@cache
def _two_mass_at_end(road) -> float:
    """The two-mass body's position [m] at the end of the handout's run on ``road``."""
    c = _two["c"]
    t, Z = _run(lambda t, z: quarter_2mass_eom(t, z, _g2, _mu, _ms, _K, _kt, c, road=road), 4,
                (_t_step,))
    return float(Z[-1, 0])


_SMOOTH = f"`smooth = step_road(rise_time={_KICK_RISE:g})`"
_KICK_SLIPS = (
    (lambda a: _peak_acceleration(_step_ydot_zero),
     f"is the peak on a step whose ydot is 0 (road_step, or the ideal step_road()): the "
     f"damper's kick is dropped there. Ride {_SMOOTH}: it rises over 10 ms with a finite "
     "ydot, so the damper pushes c·ydot on the body."),
    (lambda a: _peak_acceleration(step_road(rise_time=_KICK_RISE), drop_ydot=True),
     "is the peak with the road's velocity ydot left out of the damper: the kick is the "
     "damper's force c·(ẋ − ẏ) while the road rises. Keep ydot from road(t)."),
    (lambda a: _peak_acceleration(step_road(rise_time=_KICK_RISE), c=0.0),
     "is the peak without the damper (c = 0, or the damping term left out): the spring alone "
     "cannot kick the body, the damper's c·ydot/m does. Check that c reaches the model."),
    (lambda a: _peak_acceleration(_sine),
     f"is the peak on the sine road: the step never reaches the model. Pass {_SMOOTH} as "
     "the road (the last argument of your one-mass function)."),
    (lambda a: _peak_acceleration(step_road(rise_time=0.1)),
     "is the peak on a road that rises over 0.1 s = 100 ms: rise_time is in seconds, and "
     f"the question's road rises over 10 ms, rise_time={_KICK_RISE:g}."),
    (lambda a: _peak_acceleration(step_road(rise_time=0.001)),
     "is the peak on a road that rises over 1 ms: rise_time is in seconds, and the "
     f"question's road rises over 10 ms, rise_time={_KICK_RISE:g}."),
    (lambda a: _h - _one["m"] * _one["g"] / _one["K"],
     f"is where the one-mass body rests after the step, in m ({_h:g} m − mg/K, whatever c "
     "and the road's rise): the question asks for its peak acceleration after the step, in "
     "m/s²."),
    (lambda a: a / _one["g"],
     "is in g: the answer is in m/s² (the acceleration itself, not divided by g)."),
)
_KICK_RTOL = 0.01
_STEPS_ONLY = ("read off ode45's own steps? Only about 7 of them fall inside the 10 ms ramp, "
               "and their largest misses the peak: solve on tspan_kick (every 0.5 ms) and take "
               "the largest of those samples.")


def _near(a: float, b: float, rtol: float) -> bool:
    """Whether one value can be within ``rtol`` of both a and b."""
    return abs(a - b) <= rtol * (abs(a) + abs(b))


def named_apart(slips: tuple, rtol: float) -> tuple:
    """The slips, after one for each pair of them: a pair whose values meet for this
    student's numbers (within the check's tolerance of each other) is told as both, since
    the check cannot say which of the two the student made; elsewhere the pair's value is
    NaN, which no answer is close to, and each slip is told on its own."""
    pairs = tuple(
        (lambda a, f=f, g=g: f(a) if _near(f(a), g(a), rtol) else math.nan,
         "may be either of two slips, which give nearly the same value with your numbers. "
         f"Either it {m} Or it {n}")
        for i, (f, m) in enumerate(slips) for g, n in slips[i + 1:])
    return (*pairs, *slips)


register_answer(Answer(
    name="task2.3_swap",
    question="Task 2.3 (the roads swapped): the one-mass body's kick on the 10 ms step and "
             "the two-mass body on the sine road",
    values=(
        Value("a_peak_1", "the one-mass body's peak acceleration after the step, on "
                          f"step_road(rise_time={_KICK_RISE:g}) from z0 = 0", "m/s^2",
              _KICK_RTOL, slips=named_apart(_KICK_SLIPS, _KICK_RTOL),
              near=(0.06, _STEPS_ONLY)),
        Value("xs_end_2", "the two-mass body's position at t = 10 s on the sine road", "m",
              0.005, slips=(
                  (lambda xs: _two_mass_at_end(_step_ydot_zero),
                   "is where the two-mass body is on the step road: the swap puts it on "
                   "road_sine."),
              )),
    ),
    solve=lambda: (_peak_acceleration(step_road(rise_time=_KICK_RISE), tight=True),
                   _two_mass_at_end(_sine)),
    uses=("quarter_1mass_eom", "quarter_2mass_eom"),  # the swapped runs use eom1 and eom2
))
