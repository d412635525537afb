"""Session 3's exercises: the slip ratio, the wheel and the car, the stop (and, from
answers.py, its numeric answers).

    sx = (Vx - omega R) / (|Vx| or |omega R|, by the handout's if/elseif chain)
    fx = -D sin(C atan(B sx)),   xdot = Vx,   Vxdot = fx / m,   omegadot = T / J - (R / J) fx

The slip ratio's and the stop's mistakes are hand-written: they are about the
handout's branches, its garbled printed formula and MATLAB's index shift. The
wheel's signs and divisors come from its terms and from the exact balance
m·R·Vxdot + J·omegadot = T.
"""

from __future__ import annotations

import numpy as np

from vdlab.exercises._spec import (
    Exercise,
    Mistake,
    Output,
    Property,
    Scope,
    State,
    Term,
    check_call,
    random_args,
    register,
)
from vdlab.sessions.tyre.tyre import (
    BRAKING,
    DRIVING,
    handout_stop,
    magic_formula,
    slip_ratio,
    tyre_forces_eom,
)

_R, _V0 = BRAKING["R"].default, BRAKING["V0"].default

# --- the slip ratio -------------------------------------------------------------------

_STILL = "standing still, Vx = 0 and omega = 0"
_ROLLING = "rolling freely, Vx = omega·R"
_OPPOSITE = "the wheel turns the opposite way to the car"
_SPINNING_AT_REST = "the car stands still while the wheel turns, Vx = 0"
_LOCKED = "a locked wheel on a moving car, omega = 0"
_BRAKING = "braking: the car is faster than the wheel's rim, |Vx| > |omega·R|"
_SPINNING = "wheel spin: the wheel's rim is faster than the car, |omega·R| > |Vx|"


def _slip_case(Vx: float, omega: float, R: float) -> str:
    wR = omega * R
    if Vx == 0 and omega == 0:
        return _STILL
    if Vx == wR:
        return _ROLLING
    if Vx * omega < 0:
        return _OPPOSITE
    if Vx == 0:
        return _SPINNING_AT_REST
    if omega == 0:
        return _LOCKED
    return _BRAKING if abs(Vx) > abs(wR) else _SPINNING


def _slip_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    """Every case of the handout's if/elseif chain, some on their edges, then random speeds."""
    inputs = [
        (0.0, 0.0, 0.3), (5.0, 20.0, 0.25), (-5.0, -20.0, 0.25),  # standstill, rolling
        (5.0, -20.0, 0.25), (-5.0, 20.0, 0.25),  # equal magnitudes, opposite signs
        (12.0, -3.0, 0.3), (-8.0, 15.0, 0.3), (20.0, -100.0, 0.3), (-2.0, 50.0, 0.3),
        (0.0, 10.0, 0.3), (0.0, -10.0, 0.3), (10.0, 0.0, 0.3), (-10.0, 0.0, 0.3),
        (20.0, 50.0, 0.3), (-20.0, -50.0, 0.3), (10.0, 50.0, 0.3), (-10.0, -50.0, 0.3),
        (_V0, _V0 / _R, _R),  # the start of Task 3.2
    ]
    low, high, _step = BRAKING["R"].slider
    while len(inputs) < ex.count:
        Vx, omega, R = rng.uniform([-40, -150, low], [40, 150, high])
        inputs.append((float(Vx), float(omega), float(R)))
    return inputs


def _slip_opposite_over_rim(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(wR)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_opposite_over_larger(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_no_zero_case(Vx, omega, R):
    wR = omega * R
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_always_over_speed(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / abs(Vx)


def _slip_always_over_rim(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / abs(wR)


def _slip_over_smaller(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / min(abs(Vx), abs(wR))


def _slip_without_abs(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / Vx
    return (Vx - wR) / (Vx if abs(Vx) >= abs(wR) else wR)


def _slip_printed_formula(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0 or abs(Vx) >= abs(wR):
        return (Vx - wR) / abs(Vx)
    return wR / Vx - 1  # the handout's printed second line, garbled


def _slip_first_line_only(Vx, omega, R):
    return 1 - omega * R / Vx


def _slip(Vx, omega, R):
    return slip_ratio(float(Vx), float(omega), R)


_SLIP_MISTAKES = (
    Mistake(_slip_opposite_over_rim,
            "When the wheel turns the opposite way to the car (Vx and omega of opposite signs), "
            "the handout divides by the car's speed |Vx|, not by the wheel's rim speed "
            "|omega·R|."),
    Mistake(_slip_opposite_over_larger,
            "When the wheel turns the opposite way to the car (Vx and omega of opposite signs), "
            "the handout always divides by the car's speed |Vx|, even when the rim speed is "
            "larger."),
    Mistake(_slip_no_zero_case,
            "At standstill (Vx = 0 and omega = 0) your function divides 0 by 0. The handout sets "
            "the slip to 0 whenever the wheel rolls with the car (Vx equal to omega·R), and that "
            "includes standing still."),
    Mistake(_slip_always_over_speed,
            "You always divide by the car's speed |Vx|. When the wheel's rim is faster than the "
            "car (|omega·R| > |Vx|: wheel spin, or a car at rest with a turning wheel) the "
            "handout divides by |omega·R|."),
    Mistake(_slip_always_over_rim,
            "You always divide by the wheel's rim speed |omega·R|. When the car is faster than "
            "the rim (|Vx| > |omega·R|: braking, a locked wheel) or the wheel turns the other "
            "way, the handout divides by |Vx|."),
    Mistake(lambda Vx, omega, R: _slip(Vx, omega, 1.0),
            "Compare the car's speed Vx with the wheel's rim speed omega·R (in m/s), not with "
            "omega (in rad/s)."),
    Mistake(_slip_over_smaller,
            "You divide by the smaller of |Vx| and |omega·R|; the handout divides by the larger "
            "one, so that the slip stays between −1 and 1 while the wheel turns the right way."),
    Mistake(_slip_without_abs,
            "Divide by the size of the speed (use abs): driving backwards (negative speeds) must "
            "not flip the sign of the slip."),
    Mistake(_slip_printed_formula,
            "When the wheel's rim is faster than the car (|omega·R| > |Vx|) you follow the "
            "handout's printed formula, which is garbled there: the handout's code divides by "
            "|omega·R| in that case."),
    Mistake(_slip_first_line_only,
            "You use the first line of the printed formula in every case. The handout's code has "
            "several cases: which speed it divides by depends on which is larger and on the "
            "directions, and the slip is 0 when the wheel rolls with the car."),
)


_FORWARDS = "while the car and the wheel move forwards (Vx ≥ 0 and omega ≥ 0)"
_NOT_FORWARDS = "driving backwards, or the wheel turning the other way to the car"
_SIZES = ("The handout's chain works with sizes: it compares |Vx| with |omega·R| and divides "
          "by the larger size (abs), and has a case for Vx and omega of opposite signs.")
_FORWARD_ONLY = (f"Your slip ratio is right {_FORWARDS}, but not otherwise: {_NOT_FORWARDS}. "
                 + _SIZES)


# what a student is told whose function uses one of these names without defining it
_HINTS = {name: f"Compute {name} inside your function before you use it."
          for name in ("sx", "fx", "wR")}
_EOM_HINTS = {**_HINTS, **{name: "Take the entries out of z first: x = z[0], Vx = z[1], "
                                 "omega = z[2]." for name in ("x", "Vx", "omega")}}


SLIP_RATIO = register(Exercise(
    name="slip_ratio",
    reference=slip_ratio,
    parameters=BRAKING,
    outputs=(Output("sx", "the slip ratio", "The slip ratio sx is wrong.", unit="-"),),
    result="the slip ratio sx, one number",
    returns="return sx",
    terms=(Term("sx", None, "the slip ratio", other=("Vx", "omega", "R"),
                sign="it is positive when the wheel's rim is slower than the car (braking) and "
                     "negative when it is faster (driving)."),),
    mistakes=_SLIP_MISTAKES,
    samples=_slip_samples,
    case=_slip_case,
    case_hint=" Check that case of your if/elif chain.",
    tested="speeds covering every case of the slip ratio",
    seed=401,
    label="Exercise A",
    name_hints=_HINTS,
    what="slip ratio",
    scopes=(Scope(lambda Vx, omega, R: Vx >= 0 and omega >= 0, _FORWARD_ONLY),),
))


# --- the wheel and the car ------------------------------------------------------------


def _tyre_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    """The handout's check call, its values at telling states, random states and values."""
    states = [(0.0, 0.0, 0.0), (50.0, _V0, _V0 / _R), (5.0, 10.0, 20.0), (5.0, 5.0, 60.0),
              (70.0, 2.0, -8.0), (3.0, 0.0, 30.0), (90.0, 12.0, 0.0), (80.0, -3.0, -30.0)]
    samples = check_call(ex)
    for k, state in enumerate(states):  # driving and braking, as in Tasks 3.1 and 3.2
        table = DRIVING if k % 2 else BRAKING
        args = [table[p].default for p in ex.constants]
        samples.append((float(k), np.array(state), *args))
    while len(samples) < ex.count:
        t, z, *args = random_args(ex, rng)
        if len(samples) % 4 == 0:  # some states exactly on the slip ratio's special cases
            R = args[ex.constants.index("R")]
            z[2] = [z[1] / R, 0.0, -z[2]][len(samples) % 3]
        samples.append((t, z, *args))
    return samples


def _fx(z, R, B, C, D, outer=np.sin, inner=np.arctan, slip=None):
    sx = (slip or _slip)(z[1], z[2], R)
    return -D * outer(C * inner(B * sx))


def _wheel(z, m, J, R, T, fx):  # the handout's Eq. 3.9 for a given tyre force
    return [z[1], fx / m, T / J - (R / J) * fx]


_ARCTAN = ("tan⁻¹ in the handout's Magic Formula is the inverse tangent, arctan "
           "(np.arctan), not tan or 1/tan.")
_RADIANS = ("The Magic Formula works in radians: np.arctan returns an angle in radians and "
            "np.sin takes one, so nothing in it is converted to or from degrees (no "
            "np.degrees, np.deg2rad, 180/π or π/180).")
_MOMENT = "The wheel's angular acceleration is the moment divided by its moment of inertia J."
_CAR = "The car's acceleration is the tyre force divided by the car's mass m."


def _tyre_mistake(message, **fx):
    """A mistake in the Magic Formula. Unless it is the slip's own (slip=), it takes the
    slip ratio's function as Exercise.given does: with a student's slip ratio that is
    not right it is still told apart (Mistake functions with the rests_on keywords)."""
    if "slip" in fx:
        return Mistake(lambda t, z, m, J, R, B, C, D, T: _wheel(
            z, m, J, R, T, _fx(z, R, B, C, D, **fx)), message)

    def wrong(t, z, m, J, R, B, C, D, T, *, slip_ratio=_slip):
        return _wheel(z, m, J, R, T, _fx(z, R, B, C, D, slip=slip_ratio, **fx))
    return Mistake(wrong, message)


def tyre_forces_given(t, z, m, J, R, B, C, D, T, *, slip_ratio) -> np.ndarray:
    """tyre_forces_eom with the slip ratio's function as an input (Exercise.given): with
    vdlab's slip_ratio it is the reference; with a student's, what their tyre_forces_eom
    must give when its own equations are right, so Exercise B is graded on them alone."""
    Vx, omega = float(z[1]), float(z[2])
    fx = magic_formula(float(slip_ratio(Vx, omega, R)), B, C, D)
    return np.array([Vx, fx / m, T / J - (R / J) * fx])


def _arctan_of_B_alone(t, z, m, J, R, B, C, D, T, *, slip_ratio=_slip):
    sx = slip_ratio(z[1], z[2], R)
    return _wheel(z, m, J, R, T, -D * np.sin(C * np.arctan(B) * sx))


def _balance(args, out) -> float:
    """m·R·Vxdot + J·omegadot - T: zero whatever the tyre does."""
    t, z, m, J, R, B, C, D, T = args
    return m * R * out[1] + J * out[2] - T


TYRE_FORCES_EOM = register(Exercise(
    name="tyre_forces_eom",
    reference=tyre_forces_eom,
    parameters=BRAKING,
    outputs=(
        Output("xdot", "the car's speed",
               "xdot is wrong: the rate of change of the distance x is the car's speed Vx, "
               "which is already in the state z."),
        Output("Vxdot", "the car's acceleration"),
        Output("omegadot", "the wheel's angular acceleration"),
    ),
    result="zdot with 3 numbers, [xdot, Vxdot, omegadot]",
    check_call=(10, [1, 2, 3], 100, 1, 2, 3, 4, 5, 400),
    states=(State("x", "the distance x (z1)", 0.0, 200.0),
            State("Vx", "the speed Vx (z2)", -30.0, 30.0),
            State("omega", "the wheel speed omega (z3)", -120.0, 120.0)),
    terms=(
        Term("Vxdot", "D", "the tyre force fx (the one with D)", {"m": -1}, other=("R", "B", "C"),
             sign="with positive slip (braking: the wheel's rim slower than the car) the tyre "
                  "force must slow the car down. (Or is it the slip ratio's sign?)",
             notes={"m": _CAR, "J": _CAR}),
        Term("omegadot", "T", "the torque term (the one with T)", {"J": -1},
             sign="a positive torque T drives the wheel forwards.",
             notes={"J": _MOMENT, "m": _MOMENT}),
        Term("omegadot", "D", "the tyre force's moment (the one with D)", {"J": -1},
             other=("R", "B", "C"),
             sign="the force that pushes the car forward holds the wheel back (Newton's "
                  "third law).",
             notes={"J": _MOMENT, "m": _MOMENT,
                    "R": "A force at the rim turns the wheel with force × radius."}),
    ),
    properties=(Property(
        _balance, entries=("Vxdot", "omegadot"),
        message="The car and the wheel do not balance: m·R·Vxdot + J·omegadot must equal T "
                "whatever the tyre does, because the force that pushes the car is the same "
                "force that holds the wheel back (Newton's third law)."),),
    mistakes=(
        _tyre_mistake("The tyre force is not zero at zero slip, but a tyre that rolls freely "
                      "carries no longitudinal force: check the outer function of the Magic "
                      "Formula (cos where sin belongs?).", outer=np.cos),
        _tyre_mistake(_ARCTAN, inner=np.tan),
        _tyre_mistake(_ARCTAN, inner=lambda x: 1 / np.tan(x)),
        _tyre_mistake(_RADIANS, inner=lambda x: np.degrees(np.arctan(x))),
        _tyre_mistake(_RADIANS, inner=lambda x: np.radians(np.arctan(x))),
        Mistake(_arctan_of_B_alone,
                "np.arctan(B) * sx takes the arctan of B alone: in the Magic Formula the "
                "product B·sx goes inside the arctan, fx = -D sin(C arctan(B sx)), so write "
                "np.arctan(B * sx)."),
        *(_tyre_mistake("The slip ratio in your function is not right. " + m.message,
                        slip=m.function) for m in _SLIP_MISTAKES),
    ),
    samples=_tyre_samples,
    case=lambda t, z, *args: _slip_case(z[1], z[2], args[2]),
    case_hint=" Check that case of your slip ratio.",
    seed=501,
    label="Exercise B",
    name_hints=_EOM_HINTS,
    what="wheel and car equations",
    rests_on=("slip_ratio",),
    given=tyre_forces_given,
    scopes=(Scope(lambda t, z, *args: z[1] >= 0 and z[2] >= 0,
                  "The slip ratio inside your tyre_forces_eom handles forward motion only: "
                  f"the result is right {_FORWARDS}, but not otherwise ({_NOT_FORWARDS}). "
                  + _SIZES),),
))


# --- where the car stops --------------------------------------------------------------

_CROSSES = "Vx crosses zero between two samples"
_EXACT_ZERO = "one sample has Vx exactly 0"
_TWO_DIPS = "Vx dips below zero twice"
_STAYS_ZERO = "Vx reaches exactly 0 and stays 0"
_AT_THE_END = "Vx turns negative only at the last sample"


def _stop_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    """Braking runs of every kind the handout's find() logic must handle."""
    samples = []
    for k in range(ex.count):
        kind = [_CROSSES, _EXACT_ZERO, _TWO_DIPS, _STAYS_ZERO, _AT_THE_END][k % 5]
        n = int(rng.integers(20, 40))
        t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.8, n - 1))])
        t += float(rng.uniform(0, 3)) if k % 3 else 0.0
        slope = float(rng.uniform(0.5, 3.0))

        def between(j, t=t):  # a time strictly between samples j - 1 and j
            return t[j - 1] + float(rng.uniform(0.2, 0.8)) * (t[j] - t[j - 1])

        if kind == _CROSSES:
            Vx = slope * (between(int(rng.integers(2, n - 1))) - t)
        elif kind == _EXACT_ZERO:
            Vx = slope * (t[int(rng.integers(2, n - 1))] - t)
        elif kind == _TWO_DIPS:
            j = np.sort(rng.choice(np.arange(2, n - 1, 3), 4, replace=False))
            Vx = np.prod([t - between(i) for i in j], axis=0)
            Vx *= 10 / np.max(np.abs(Vx))
        elif kind == _STAYS_ZERO:
            Vx = np.maximum(slope * (t[int(rng.integers(2, n - 1))] - t), 0.0)
        else:
            Vx = slope * (between(n - 1) - t)
        steps = 0.5 * (Vx[1:] + Vx[:-1]) * np.diff(t)  # the distance: trapezoidal rule
        x = float(rng.uniform(0, 5)) + np.concatenate([[0.0], np.cumsum(steps)])
        samples.append((t, x, Vx))
    return samples


def _stop_case(t, x, Vx) -> str:
    """Which kind of braking run this is, in words."""
    zeros = np.flatnonzero(Vx == 0)
    if zeros.size:
        return _STAYS_ZERO if np.all(Vx[zeros[0]:] == 0) else _EXACT_ZERO
    if np.flatnonzero(Vx < 0)[0] == len(Vx) - 1:
        return _AT_THE_END
    dips = np.count_nonzero((Vx[1:] < 0) & (Vx[:-1] >= 0))
    return _TWO_DIPS if dips > 1 else _CROSSES


def _first(mask) -> int:
    return int(np.flatnonzero(mask)[0])


def _stop_bracket(t, x, Vx, k):  # the midpoint of samples k - 1 and k
    return (t[k - 1] + t[k]) / 2, (x[k - 1] + x[k]) / 2


def _stop_with(t, x, Vx, *, at_zero=None, bracket=None):
    """The handout's logic, with the exact-zero or the bracket part replaced."""
    if np.any(Vx == 0):
        k = _first(Vx == 0)
        return (t[k], x[k]) if at_zero is None else at_zero(t, x, Vx, k)
    k = _first(Vx < 0)
    return _stop_bracket(t, x, Vx, k) if bracket is None else bracket(t, x, Vx, k)


def _stop_last_zero_or_negative(t, x, Vx):
    if np.any(Vx == 0):
        k = int(np.flatnonzero(Vx == 0)[-1])
        return t[k], x[k]
    return _stop_bracket(t, x, Vx, int(np.flatnonzero(Vx < 0)[-1]))


def _stop_last_crossing(t, x, Vx):
    if np.any(Vx == 0):
        return _stop_with(t, x, Vx)
    crossings = np.flatnonzero((Vx[1:] < 0) & (Vx[:-1] >= 0)) + 1
    return _stop_bracket(t, x, Vx, int(crossings[-1]))


def _stop_interpolated(t, x, Vx):
    if np.any(Vx == 0):
        return _stop_with(t, x, Vx)
    k = _first(Vx < 0)
    share = Vx[k - 1] / (Vx[k - 1] - Vx[k])
    return t[k - 1] + share * (t[k] - t[k - 1]), x[k - 1] + share * (x[k] - x[k - 1])


_LAST = ("You use the last crossing (or the last sample with Vx ≤ 0); the handout uses the "
         "first one, when the car first comes to a stop.")
_NO_MIDPOINT_AT_ZERO = ("When a sample has Vx exactly 0, the handout takes that sample itself, "
                        "without a midpoint.")

_STOP_MISTAKES = (
    Mistake(lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: (t[k], x[k])),
            "You return the first sample with Vx < 0. The handout takes the midpoint between "
            "that sample and the one before it: the car stopped somewhere in between."),
    Mistake(lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: (t[k - 1], x[k - 1])),
            "You return the last sample before Vx turns negative. The handout takes the midpoint "
            "between that sample and the first negative one: the car stopped somewhere in "
            "between."),
    Mistake(lambda t, x, Vx: (
        _stop_with(np.arange(len(t)), x, Vx)[0], _stop_with(np.arange(len(t)), x, Vx)[0]),
            "Your results are sample numbers (indices), not a time and a distance: look them up "
            "in t and x."),
    Mistake(lambda t, x, Vx: (_stop_with(np.arange(len(t)), x, Vx)[0], _stop_with(t, x, Vx)[1]),
            "t_stop is a sample number (an index), not a time: look the time up in t."),
    Mistake(_stop_last_zero_or_negative, _LAST),
    Mistake(_stop_last_crossing, _LAST),
    Mistake(lambda t, x, Vx: _stop_bracket(t, x, Vx, _first(Vx < 0)), _NO_MIDPOINT_AT_ZERO),
    Mistake(lambda t, x, Vx: _stop_bracket(t, x, Vx, _first(Vx <= 0)), _NO_MIDPOINT_AT_ZERO),
    Mistake(lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: _stop_bracket(
        t, x, Vx, k + 1)),
            "Your bracket is one sample too late: the car stops between the last sample with Vx "
            "> 0 and the first with Vx < 0."),
    Mistake(lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: _stop_bracket(
        t, x, Vx, k - 1)),
            "Your bracket is one sample too early (a MATLAB-to-Python index shift?): the car "
            "stops between the last sample with Vx > 0 and the first with Vx < 0."),
    Mistake(lambda t, x, Vx: (t[np.argmin(np.abs(Vx))], x[np.argmin(np.abs(Vx))]),
            "You take the sample where |Vx| is smallest; the handout looks for the first sample "
            "with Vx exactly 0, or else the first with Vx < 0."),
    Mistake(_stop_interpolated,
            "You interpolate the zero crossing linearly. That is more accurate, but this "
            "exercise is the handout's logic: the midpoint of the two samples around the "
            "crossing."),
)


HANDOUT_STOP = register(Exercise(
    name="handout_stop",
    reference=handout_stop,
    outputs=(Output("t_stop", "the stopping time", "t_stop is wrong."),
             Output("x_stop", "the stopping distance",
                    "x_stop is wrong: it should be the position at the same sample (or pair "
                    "of samples) as t_stop.")),
    result="two numbers, t_stop and x_stop",
    returns="return t_stop, x_stop",
    mistakes=_STOP_MISTAKES,
    samples=_stop_samples,
    case=_stop_case,
    tested="braking runs (crossings between samples, exact zeros, two dips)",
    seed=601,
    label="Exercise C",
    name_hints=_HINTS,
    what="stop",
))


# The session's numeric answers (Task 3.1, Task 3.2, the bonus ones) register themselves
# there, Task 3.1's and Task 3.2's programs (the solves and figures the student writes)
# in programs, and the extension the student builds (a slip-threshold ABS) and its bonus
# answer in extensions: imported here, the one module the session's record names.
from vdlab.sessions.tyre import answers, extensions, programs  # noqa: E402, F401
