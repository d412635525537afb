"""Session 2's exercises and answers: the quarter car with one and two masses.

    one mass:   z2dot = -g - (K/m)(z1 - y) - (c/m)(z2 - ydot)          (Eq. 2.5)
    two masses: z2dot = -g - (K/ms)(z1 - z3) - (c/ms)(z2 - z4)          (Eq. 2.12)
                z4dot = -g - (kt/mu)(z3 - y) + (K/mu)(z1 - z3) + (c/mu)(z2 - z4)

The hand-written mistakes are about the road (height or velocity, relative
motion, the step) and the handout's traps (argument order, the erratum in 2.11).
"""

from __future__ import annotations

import numpy as np

from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.exercises._spec import (
    Exercise,
    Mistake,
    Output,
    Property,
    State,
    Term,
    check_call,
    random_args,
    register,
)
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    quarter_1mass_eom,
    quarter_2mass_eom,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
)
from vdlab.sessions.quarter_car.ride_exercises import (
    FREQUENCY,
    as_they_come,
    eig_A,
    frequency_response,
    modes_of,
    modes_samples,
    natural_frequencies_2mass,
    periods,
    response_samples,
    solve,
)
from vdlab.sessions.quarter_car.road_input import RoadInput
from vdlab.sessions.quarter_car.roads import PARAMETERS as ROADS
from vdlab.sessions.quarter_car.roads import sine_road, step_road

_sine, _step = sine_road(), step_road()
_a, _w, _h, _t_step = (ROADS[p].default for p in ("amplitude", "omega", "height", "t_step"))
_NEWTON = "Newton's law gives the acceleration as the force divided by the mass m."
_GRAVITY = "x is measured upwards, and gravity pulls the body down."
_VELOCITY = ("{0} is wrong: it is the rate of change of {1}, {2}, which is already in the "
             "state z.")
# what a student is told whose function uses one of these names without defining it
_HINTS = {
    "k": ("The handout writes lowercase k here, but the parameter is K: Python tells capital "
          "and small letters apart."),
    "y": "Work out the road (y and ydot) inside your function before you use it, as the "
         "handout does.",
}
_HINTS["ydot"] = _HINTS["y"]


def _q1(t, z, g, m, K, c, y=None, ydot=None):
    """The one-mass model on a road (y, ydot) other than the handout's."""
    road_y, road_ydot = _sine(t)
    y, ydot = road_y if y is None else y, road_ydot if ydot is None else ydot
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def _y(t):
    return _sine(t)[0]


def _road_step(t):  # Exercise 2.3's step road, a plain function as in the notebook
    return (_h if t > _t_step else 0.0), 0.0


def _road_sine(t):
    return _sine(t)


def _road_ramp(t):  # a road whose ydot is never zero
    return 0.02 * t, 0.02


_PI_180 = ("The road uses 180 where π belongs: np.sin works in radians, so the handout's "
           f"y = {_a:g} sin(πt) is `{_a:g} * np.sin(np.pi * t)` (180 would be degrees, and "
           "np.sin does not take degrees).")


def _ydot(t):
    return _sine(t)[1]


QUARTER_1MASS_EOM = register(Exercise(
    name="quarter_1mass_eom",
    reference=quarter_1mass_eom,
    parameters=PARAMETERS_1MASS,
    outputs=(Output("z1dot", "the body's velocity", _VELOCITY.format(
                 "z1dot", "the body's position x", "the body's velocity")),
             Output("z2dot", "the body's acceleration")),
    result="zdot with 2 numbers, [z1dot, z2dot]",
    states=(State("x", "the body's position (z1)", -0.5, 0.5),
            State("ẋ", "the body's velocity (z2)", -3.0, 3.0)),
    check_call=(10, [1, 2], 9.8, 1, 2, 3),
    terms=(
        Term("z2dot", "g", "gravity", sign=_GRAVITY,
             notes={"m": "The weight m·g is a force: divided by the mass, it leaves just g."}),
        Term("z2dot", "K", "the spring term (the one with K)", {"m": -1}, notes={
                 "m": _NEWTON, "c": _NEWTON},
             sign="when the body is above its place relative to the road, the spring pulls "
                  "it back down (and pushes it up when compressed)."),
        Term("z2dot", "c", "the damping term (the one with c)", {"m": -1}, notes={
                 "m": _NEWTON, "K": _NEWTON},
             sign="the damper resists the relative motion of body and road, so its force "
                  "acts against the relative velocity."),
    ),
    mistakes=(
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, ydot=_y(t)),
                "The damper uses the road height y. A damper reacts to velocities, so it "
                "needs the road's velocity ydot."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_ydot(t)),
                "The spring uses the road's velocity ydot. A spring reacts to positions, so "
                "it needs the road height y."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_ydot(t), ydot=_y(t)),
                "y and ydot are swapped: the spring needs the road height y, the damper the "
                "road's velocity ydot."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=0.0),
                "The spring term ignores the road height y: the spring is stretched by the "
                "difference between the body's position and the road's."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, ydot=0.0),
                "The damping term ignores the road's velocity ydot: the damper reacts to the "
                "difference between the body's velocity and the road's."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=0.0, ydot=0.0),
                "The road is missing: spring and damper stand on the road, so they act on "
                "the difference between the body's and the road's position and velocity."),
        Mistake(lambda t, z, g, m, K, c: [z[1], -g - (c / m) * (z[0] - _y(t))
                                          - (K / m) * (z[1] - _ydot(t))],
                "K and c are swapped: the stiffness K goes with the spring's stretch "
                "(positions), the damping coefficient c with the velocities."),
        Mistake(lambda t, z, g, m, K, c: [z[1], -g - (K / m) * z[0] - _y(t)
                                          - (c / m) * z[1] - _ydot(t)],
                "Brackets are missing: K/m*z1 - y subtracts y on its own. The spring acts on "
                "the difference between body and road as a whole, so put that difference in "
                "brackets (the same for the damper)."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, ydot=_a * np.cos(_w * t)),
                "The road's velocity ydot is not the time derivative of the road height "
                f"y = {_a:g} sin(πt): differentiate again, with the chain rule."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_a * np.sin(t),
                                             ydot=_a * np.cos(t)),
                f"The road is not the handout's: y = {_a:g} sin(πt), with ydot its time "
                "derivative."),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_a * np.sin(180 * t),
                                             ydot=_a * 180 * np.cos(180 * t)), _PI_180),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_a * np.sin(180 * t)),
                _PI_180),
        Mistake(lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, y=_a * np.sin(180 * t),
                                             ydot=_a * np.pi * np.cos(180 * t)), _PI_180),
    ),
    linear=True,
    seed=201,
    label="Exercise 2.1",
    variants=("quarter_1mass_eom_road",),
    input_check=RoadInput(((f"the step road ({_h:g} m at t = {_t_step:g} s)", _road_step),
                           ("a ramp road (y = 0.02·t m, ydot = 0.02 m/s)", _road_ramp))),
    name_hints=_HINTS,
))


# --- where the one-mass body comes to rest -------------------------------------------

STATIC_EQUILIBRIUM_1MASS = register(Exercise(
    name="static_equilibrium_1mass",
    reference=static_equilibrium_1mass,
    parameters=PARAMETERS_1MASS,
    outputs=(Output("x_rest", "the body's rest position",
                    "x_rest (the body's rest position) is wrong: at rest, the spring's force "
                    "balances the body's weight.", unit="m"),),
    result="the rest position, one number",
    returns="return x_rest",
    terms=(Term("x_rest", None, "the rest position", {"g": 1, "m": 1, "K": -1},
                sign="x is measured upwards, and the body's weight compresses the spring, so "
                     "the body rests below zero.",
                notes={"g": "The body sinks under its weight, which depends on g.",
                       "m": "A heavier body sinks further.",
                       "K": "A stiffer spring sinks less."}),),
    mistakes=(Mistake(lambda g, m, K: 0.0,
                      "x = 0 is where the spring has its free length; gravity makes the body "
                      "sink below it."),),
    tested="masses, stiffnesses and values of g",
    seed=251,
    label="Exercise 2.1b",
    name_hints=_HINTS,
))


# --- the quarter car with two masses --------------------------------------------------

_BEFORE, _AFTER = (f"before the road step, t ≤ {_t_step:g} s",
                   f"after the road step, t > {_t_step:g} s")
_ON_WHEEL = "A force on the wheel is divided by the wheel's mass mu."
_ON_BODY = "A force on the body is divided by the body's mass ms."
_THIRD_LAW = ("pushes the wheel with the opposite of the force it puts on the body (Newton's "
              "third law).")


def _two_mass_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    """Half the times before the road step, half after it."""
    t_end = PARAMETERS_2MASS["t_end"].default
    samples = check_call(ex)
    while len(samples) < ex.count:
        before = len(samples) % 2 == 1
        t = float(rng.uniform(0.05, _t_step - 0.05) if before else
                  rng.uniform(_t_step + 0.05, t_end))
        samples.append(random_args(ex, rng, handout=len(samples) <= 6, t=t))
    return samples


def _q2(t, z, g, mu, ms, K, kt, c, *, y=None, body=None, tyre=None, z4dot_extra=0.0):
    """The two-mass model with its road, body equation or tyre force replaced."""
    y = _step(t)[0] if y is None else y
    suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
    body = -g - suspension / ms if body is None else body
    tyre = -kt * (z[2] - y) if tyre is None else tyre
    return [z[1], body, z[3], -g + (tyre + suspension) / mu + z4dot_extra]


def _momentum(args, out) -> float:
    """ms·ẍs + mu·ẍu + (ms + mu)·g + kt·(xu - y): zero, the suspension's forces cancel."""
    t, z, g, mu, ms, K, kt, c = args
    return ms * out[1] + mu * out[3] + (ms + mu) * g + kt * (z[2] - _step(t)[0])


QUARTER_2MASS_EOM = register(Exercise(
    name="quarter_2mass_eom",
    reference=quarter_2mass_eom,
    parameters=PARAMETERS_2MASS,
    outputs=(
        Output("z1dot", "the body's velocity", _VELOCITY.format(
            "z1dot", "the body's position xs", "the body's velocity")),
        Output("z2dot", "the body's acceleration"),
        Output("z3dot", "the wheel's velocity", _VELOCITY.format(
            "z3dot", "the wheel's position xu", "the wheel's velocity")),
        Output("z4dot", "the wheel's acceleration"),
    ),
    result="zdot with 4 numbers, [z1dot, z2dot, z3dot, z4dot]",
    check_call=(10, [1, 2, 3, 4], 9.8, 1, 2, 3, 4, 5),
    states=(State("xs", "the body's position xs (z1)", -0.4, 0.4),
            State("ẋs", "the body's velocity (z2)", -3.0, 3.0),
            State("xu", "the wheel's position xu (z3)", -0.4, 0.4),
            State("ẋu", "the wheel's velocity (z4)", -3.0, 3.0)),
    terms=(
        Term("z2dot", "g", "gravity", sign=_GRAVITY),
        Term("z2dot", "K", "the suspension spring term (the one with K)", {"ms": -1},
             notes={"ms": _ON_BODY, "mu": _ON_BODY},
             sign="a stretched suspension spring pulls the body back down towards the wheel."),
        Term("z2dot", "c", "the damping term (the one with c)", {"ms": -1},
             notes={"ms": _ON_BODY, "mu": _ON_BODY},
             sign="the damper resists the relative motion of body and wheel."),
        Term("z4dot", "g", "gravity", sign=_GRAVITY),
        Term("z4dot", "kt", "the tyre term (the one with kt)", {"mu": -1},
             notes={"ms": _ON_WHEEL, "mu": _ON_WHEEL},
             sign="a compressed tyre pushes the wheel up."),
        Term("z4dot", "K", "the suspension spring term (the one with K)", {"mu": -1},
             notes={"ms": _ON_WHEEL, "mu": _ON_WHEEL}, sign="the spring " + _THIRD_LAW),
        Term("z4dot", "c", "the damping term (the one with c)", {"mu": -1},
             notes={"ms": _ON_WHEEL, "mu": _ON_WHEEL}, sign="the damper " + _THIRD_LAW),
    ),
    properties=(Property(
        _momentum, entries=("z2dot", "z4dot"),
        message="Your body and wheel equations break a balance: ms·z2dot + mu·z4dot must "
                "equal −(ms + mu)·g − kt·(xu − y). The suspension's spring and damper push "
                "body and wheel with equal and opposite forces (Newton's third law), so only "
                "the two weights and the tyre's force remain."),),
    mistakes=(
        Mistake(lambda t, z, g, mu, ms, K, kt, c: [
                    z[1], -g - (K * (z[0] - z[2]) + c * (z[1] - z[3])) / mu, z[3],
                    -g + (-kt * (z[2] - _step(t)[0]) + K * (z[0] - z[2])
                          + c * (z[1] - z[3])) / ms],
                "The two masses are swapped: the body (xs) has mass ms and the wheel (xu) "
                "mass mu. Careful: the handout's inputs list mu before ms."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                                      z4dot_extra=-(c / ms) * (z[1] - z[3])),
                "z4dot has an extra damping term divided by ms. That term is a misprint in "
                "the first line of the handout's Eq. 2.11 (an erratum): the vector form, "
                "Eq. 2.12, is right."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                                      tyre=-kt * (z[0] - _step(t)[0])),
                "The tyre term uses the body's position xs (z1). The tyre is squeezed "
                "between the road and the wheel, so it needs the wheel's position xu (z3)."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(
                    t, z, g, mu, ms, K, kt, c, body=-g - (K * z[0] + c * (z[1] - z[3])) / ms),
                "The body's spring term uses only the body's position: the suspension spring "
                "is stretched by the difference between the body's and the wheel's "
                "positions."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(
                    t, z, g, mu, ms, K, kt, c, body=-g - (K * (z[0] - z[2]) + c * z[1]) / ms),
                "The body's damping term uses only the body's velocity: the damper reacts to "
                "the difference between the body's and the wheel's velocities."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=_h),
                f"The road step is at the wrong time: the road is flat (y = 0) up to "
                f"t = {_t_step:g} s and steps up after that."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                                      y=_a * (t > _t_step)),
                f"The road step has the wrong height: the handout's step is {_h:g} m ({_a:g} m "
                "is the sine road's amplitude)."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                                      y=_h * (t <= _t_step)),
                f"The road step is the wrong way round: y = 0 up to t = {_t_step:g} s and "
                f"{_h:g} m after."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=0.0),
                f"The road never steps up, or the tyre term ignores it: y must become "
                f"{_h:g} m after t = {_t_step:g} s, and the tyre is squeezed between the "
                "road and the wheel."),
        Mistake(lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=_y(t)),
                f"This is the sine road of Task 2.1: the two-mass model of Task 2.2 runs on "
                f"the step road ({_h:g} m after t = {_t_step:g} s)."),
    ),
    samples=_two_mass_samples,
    case=lambda t, *rest: _BEFORE if t <= _t_step else _AFTER,
    case_hint=" Check the road height y.",
    order_note=" (Note that the handout lists the wheel's mass mu before the body's ms.)",
    linear=True,
    seed=301,
    label="Exercise 2.2",
    variants=("quarter_2mass_eom_road",),
    input_check=RoadInput(((f"the sine road ({_a:g} sin(πt) m)", _road_sine),
                           ("a ramp road (y = 0.02·t m, ydot = 0.02 m/s)", _road_ramp))),
    name_hints=_HINTS,
))


# --- the answers: where the bodies rest ----------------------------------------------

_one = PARAMETERS_1MASS.defaults()
_two = PARAMETERS_2MASS.defaults()
_g2, _mu, _ms, _K, _kt = (_two[p] for p in ("g", "mu", "ms", "K", "kt"))

register_answer(Answer(
    name="rest_1mass",
    question="The one-mass body's rest position (Task 2.1's values)",
    values=(Value("x_rest", "the rest position", "m", 0.01),),
    solve=lambda: (static_equilibrium_1mass(_one["g"], _one["m"], _one["K"]),),
))

def _after_step(what: str) -> tuple:
    """The slip of giving a rest position after the road step instead of before it."""
    return (lambda x: x + _h,
            f"is where {what} rests after the road step; the question asks for before it "
            "(y = 0).")


register_answer(Answer(
    name="rest_2mass",
    question="The two-mass model's rest positions before the road step (Task 2.2's values)",
    values=(
        Value("xs", "the body's rest position", "m", 0.01, slips=(
            _after_step("the body"),
            (lambda xs: -_ms * _g2 / _K,
             "is how far the suspension alone is compressed. The body sits on the "
             "suspension, which sits on the wheel: the wheel sinks too, and xs includes that."),
        )),
        Value("xu", "the wheel's rest position", "m", 0.01, slips=(
            _after_step("the wheel"),
            (lambda xu: -_mu * _g2 / _kt,
             "counts only the wheel's weight. The tyre carries the body as well: it is "
             "compressed by the weight of both masses."),
        )),
    ),
    solve=lambda: static_equilibrium_2mass(_g2, _mu, _ms, _K, _kt),
))


# --- going further (bonus points): the modes (G1) and the frequency response (G2), the
# student's own functions on their own A and B (ride_exercises.py: references, samples and
# the pieces of these mistakes)

_PAIRS = ("The eigenvalues come in pairs λ = -ζω_n ± jω_n√(1-ζ²), one pair per mode: take one "
          "of each pair (the one with Im λ > 0, say), not the first two np.linalg.eig returns, "
          "which can be the two halves of one pair.")

NATURAL_FREQUENCIES_2MASS = register(Exercise(
    name="natural_frequencies_2mass",
    reference=natural_frequencies_2mass,
    parameters=PARAMETERS_2MASS,
    outputs=(Output("f_body", "the body bounce's natural frequency", unit="Hz"),
             Output("f_wheel", "the wheel hop's natural frequency", unit="Hz"),
             Output("zeta_body", "the body bounce's damping ratio", unit="-"),
             Output("zeta_wheel", "the wheel hop's damping ratio", unit="-")),
    result="4 numbers, [f_body, f_wheel, zeta_body, zeta_wheel]",
    returns="return [f_body, f_wheel, zeta_body, zeta_wheel]",
    mistakes=(
        Mistake(lambda mu, ms, K, kt, c: modes_of(eig_A(mu, ms, K, kt, c), hz=False),
                "The frequencies are in rad/s: |λ| is the natural frequency ω_n in rad/s. "
                "In Hz it is f_n = |λ| / 2π."),
        Mistake(lambda mu, ms, K, kt, c: modes_of(eig_A(mu, ms, K, kt, c), damped=True),
                "The frequencies are the damped ones, f_d = |Im λ| / 2π. The natural "
                "frequency is f_n = |λ| / 2π: the size of λ, real and imaginary parts "
                "together."),
        Mistake(lambda mu, ms, K, kt, c: modes_of(eig_A(mu, ms, K, kt, 0.0)),
                "The damping is missing from A: your modes are those with c = 0 (ζ = 0). The "
                "damper c acts in the rows of both accelerations, the body's and the "
                "wheel's (Eq. 2.12)."),
        Mistake(lambda mu, ms, K, kt, c: as_they_come(mu, ms, K, kt, c), _PAIRS),
        Mistake(lambda mu, ms, K, kt, c: modes_of(eig_A(mu, ms, K, kt, c),
                                                           zeta_sign=1.0),
                "The damping ratios have the wrong sign: a damped mode has Re λ < 0, so "
                "ζ = -Re λ / |λ| is positive."),
        Mistake(lambda mu, ms, K, kt, c: modes_of(eig_A(mu, ms, K, kt, c)) * [2, 2, 1, 1],
                "The frequencies are twice too large: f_n = |λ| / (2π), with the 2 (|λ| / π "
                "has lost it)."),
        Mistake(lambda mu, ms, K, kt, c: periods(eig_A(mu, ms, K, kt, c)),
                "These are the periods 2π / |λ| (in s): the frequency is one over the period, "
                "f_n = |λ| / 2π in Hz."),
    ),
    samples=modes_samples,
    tested="parameter sets of the sliders (both modes oscillating)",
    seed=401,
    label="Exercise G1",
    what="modes",
    bonus=True,
))


FREQUENCY_RESPONSE = register(Exercise(
    name="frequency_response",
    reference=frequency_response,
    parameters=FREQUENCY,
    outputs=(Output("body", "the body's amplitude per metre of road, |xs/y|", unit="-"),
             Output("wheel", "the wheel's amplitude per metre of road, |xu/y|", unit="-")),
    result="2 numbers, [|xs/y|, |xu/y|]",
    returns="return [abs(Z[0]), abs(Z[2])]",
    mistakes=(
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, omega=f),
                "ω is the frequency in Hz: the road's y = sin(2π f t) has ω = 2π f rad/s, and "
                "jω goes into the matrix (f is in Hz)."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, transpose=True),
                "A is transposed: row i of A holds what multiplies each state in the derivative "
                "of z_i, so the body's acceleration (z2dot) is row 2, A[1, :], not column 2."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, every_entry=True),
                "jω is added to every entry of A: 1j*omega - A subtracts A from a number. "
                "The matrix is jω I - A, with I = np.eye(4): jω on the diagonal only."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, damping=False),
                "The damping is missing from A: your response is that of c = 0, unbounded at "
                "the two natural frequencies. The damper c appears in the rows of both "
                "accelerations."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, take=(1, 3)),
                "These are the velocities ẋs and ẋu (Z[1] and Z[3]): Python counts from 0, "
                "so xs is Z[0] and xu is Z[2] (MATLAB's Z(1) and Z(3))."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, part=np.real),
                "This is the real part of the complex amplitude (the motion at one instant); "
                "the amplitude is its size, abs(Z[0])."),
        Mistake(lambda f, mu, ms, K, kt, c: solve(f, mu, ms, K, kt, c, tyre_row=1),
                "The tyre's input is in the body's row of B: the tyre pushes the wheel, so it "
                "belongs in the row of the wheel's acceleration, B[3, 0] (Eq. 2.12's last "
                "line)."),
    ),
    samples=response_samples,
    tested="frequencies from 0.1 to 30 Hz and parameter sets of the sliders",
    seed=402,
    label="Exercise G2",
    what="frequency response",
    bonus=True,
))


# Task 2.1's, Task 2.2's and Task 2.3's programs (the solves and figures the student
# writes) and Task 2.3's answer (swapped_roads.py) register themselves there: imported
# here, the one module the session names.
from vdlab.sessions.quarter_car import programs, swapped_roads  # noqa: E402, F401
