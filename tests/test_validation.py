"""Argument checking: every public function refuses bad input with a message that names
the parameter and repeats the value, and accepts the legitimate edge cases (b = 0,
c = 0, g = 0, numpy scalars).

Each row below changes one argument of a valid call to a bad value. Rows passed
through gap(...) were validation gaps found in review and since fixed; the reason is
kept as a record of what the row guards against.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vdlab import (
    accelerate,
    body_acceleration,
    brake_to_stop,
    handout_stop,
    magic_formula,
    pendulum,
    pendulum_energy,
    pendulum_eom,
    pendulum_xy,
    quarter_1mass_eom,
    quarter_2mass_eom,
    quarter_car,
    roads,
    sine_road,
    slip_ratio,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
    step_road,
    suspension_travel_1mass,
    suspension_travel_2mass,
    tyre,
    tyre_forces_eom,
)
from vdlab.ode._integrate import refine_weights

NAN, INF = math.nan, math.inf


def _one_mass_eom(t, z):
    return quarter_1mass_eom(t, z, 9.8, 440.0, 22000.0, 2800.0)


# A valid call of every function; each test row spoils one argument.
VALID = {
    pendulum_eom: {"t": 0.0, "z": [0.1, 0.0], "g": 9.81, "L": 1.0, "b": 0.5, "m": 1.0},
    pendulum_xy: {"theta": [0.1, 0.2], "L": 1.0},
    pendulum_energy: {"theta": [0.1], "theta_dot": [0.0], "g": 9.81, "L": 1.0, "m": 1.0},
    quarter_1mass_eom: {"t": 0.0, "z": [0.0, 0.0], "g": 9.8, "m": 440.0, "K": 22000.0,
                        "c": 2800.0},
    quarter_2mass_eom: {"t": 0.0, "z": [0.0] * 4, "g": 9.81, "mu": 40.0, "ms": 400.0,
                        "K": 22000.0, "kt": 190000.0, "c": 2800.0},
    static_equilibrium_1mass: {"g": 9.8, "m": 440.0, "K": 22000.0, "y": 0.0},
    static_equilibrium_2mass: {"g": 9.81, "mu": 40.0, "ms": 400.0, "K": 22000.0,
                               "kt": 190000.0, "y": 0.0},
    suspension_travel_1mass: {"t": [0.0, 1.0], "Z": [[0.0, 0.0], [0.1, 0.0]]},
    suspension_travel_2mass: {"Z": [[0.0, 0.0, 0.0, 0.0]]},
    body_acceleration: {"t": [0.0, 1.0], "Z": [[0.0, 0.0], [0.1, 0.0]], "eom": _one_mass_eom},
    sine_road: {"amplitude": 0.1, "omega": math.pi},
    step_road: {"height": 0.15, "t_step": 2.0, "rise_time": 0.0},
    slip_ratio: {"Vx": 1.0, "omega": 3.0, "R": 0.3},
    magic_formula: {"sx": 0.1, "B": 0.18, "C": 1.5, "D": 3000.0},
    tyre_forces_eom: {"t": 0.0, "z": [0.0, 1.0, 3.0], "m": 300.0, "J": 1.0, "R": 0.3,
                      "B": 0.18, "C": 1.5, "D": 3000.0, "T": -300.0},
    brake_to_stop: {"T": -300.0, "V0": 27.0, "m": 300.0, "J": 1.0, "R": 0.3, "B": 0.18,
                    "C": 1.5, "D": 3000.0},
    accelerate: {"T": 500.0, "t_end": 1.0, "V0": 0.0, "m": 300.0, "J": 1.0, "R": 0.3,
                 "B": 0.18, "C": 1.5, "D": 3000.0},
    handout_stop: {"t": [0.0, 1.0, 2.0], "x": [0.0, 1.0, 1.5], "Vx": [1.0, 0.5, -0.5]},
}


def gap(reason):
    """Marks a row that was a validation gap when the tests were written (now fixed)."""
    return ()


def bad(func, param, value, exc=ValueError, *, name=None, shown=None, marks=()):
    """A row: func called with VALID[func] but param=value must raise exc naming it."""
    name = param if name is None else name
    shown = repr(value) if shown is None else shown
    return pytest.param(func, param, value, exc, name, shown, marks=marks,
                        id=f"{func.__name__}-{param}={value!r}"[:80])


def scalar_rows(func, param, *, positive=True):
    """NaN, inf, a string, and 0 / a negative number (or only negative if >= 0 is allowed)."""
    rows = [bad(func, param, NAN), bad(func, param, INF), bad(func, param, -INF),
            bad(func, param, "1", TypeError), bad(func, param, True, TypeError)]
    rows += [bad(func, param, -1.0)] + ([bad(func, param, 0.0)] if positive else [])
    return rows


def state_rows(func, n):
    """Wrong length (1, n+1), 2-D, a string, a NaN or inf entry."""
    good = [0.5] * n
    return [
        bad(func, "z", [1.0]),
        bad(func, "z", [1.0] * (n + 1)),
        bad(func, "z", [good]),
        bad(func, "z", [[x] for x in good]),
        bad(func, "z", "ab" * n, TypeError),
        bad(func, "z", [NAN] + good[1:]),
        bad(func, "z", good[:-1] + [INF]),
    ]


NAMED_NAN = gap("the error does not show the value ('must contain only finite ...')")
NUMPY_STRING = gap("a string reaches np.asarray: numpy's 'could not convert string to "
                   "float' names no parameter")
BOOL_ACCEPTED = gap("True is taken as 1 (the scalar fast path tests isinstance(x, float | int)); "
                    "every other parameter refuses a bool")
T_UNCHECKED = gap("t is not checked (the quarter-car EOMs do check it)")

ROWS = [
    # --- Session 1
    *state_rows(pendulum_eom, 2),
    *scalar_rows(pendulum_eom, "g", positive=False),
    *scalar_rows(pendulum_eom, "L"),
    *scalar_rows(pendulum_eom, "b", positive=False),
    *scalar_rows(pendulum_eom, "m"),
    bad(pendulum_eom, "t", NAN, marks=T_UNCHECKED),
    *scalar_rows(pendulum_xy, "L"),
    bad(pendulum_xy, "theta", [0.0, NAN], marks=NAMED_NAN),
    bad(pendulum_xy, "theta", INF, marks=NAMED_NAN),
    bad(pendulum_xy, "theta", "up", TypeError, marks=NUMPY_STRING),
    *scalar_rows(pendulum_energy, "g", positive=False),
    *scalar_rows(pendulum_energy, "L"),
    *scalar_rows(pendulum_energy, "m"),
    bad(pendulum_energy, "theta_dot", [0.0, 1.0], shown="(2,)"),
    bad(pendulum_energy, "theta", [NAN], marks=NAMED_NAN),
    bad(pendulum_energy, "theta_dot", [INF], marks=NAMED_NAN),
    bad(pendulum_energy, "theta", "up", TypeError, marks=NUMPY_STRING),
    # --- Session 2
    *state_rows(quarter_1mass_eom, 2),
    *scalar_rows(quarter_1mass_eom, "g", positive=False),
    *scalar_rows(quarter_1mass_eom, "m"),
    *scalar_rows(quarter_1mass_eom, "K"),
    *scalar_rows(quarter_1mass_eom, "c", positive=False),
    bad(quarter_1mass_eom, "t", NAN),
    bad(quarter_1mass_eom, "t", INF),
    bad(quarter_1mass_eom, "t", "2", TypeError),
    bad(quarter_1mass_eom, "road", "sine", TypeError),
    *state_rows(quarter_2mass_eom, 4),
    *scalar_rows(quarter_2mass_eom, "g", positive=False),
    *scalar_rows(quarter_2mass_eom, "mu"),
    *scalar_rows(quarter_2mass_eom, "ms"),
    *scalar_rows(quarter_2mass_eom, "K"),
    *scalar_rows(quarter_2mass_eom, "kt"),
    *scalar_rows(quarter_2mass_eom, "c", positive=False),
    bad(quarter_2mass_eom, "t", NAN),
    bad(quarter_2mass_eom, "road", 0.15, TypeError),
    *scalar_rows(static_equilibrium_1mass, "g", positive=False),
    *scalar_rows(static_equilibrium_1mass, "m"),
    *scalar_rows(static_equilibrium_1mass, "K"),
    bad(static_equilibrium_1mass, "y", NAN),
    bad(static_equilibrium_1mass, "y", INF),
    bad(static_equilibrium_1mass, "y", "0", TypeError),
    *scalar_rows(static_equilibrium_2mass, "g", positive=False),
    *scalar_rows(static_equilibrium_2mass, "mu"),
    *scalar_rows(static_equilibrium_2mass, "ms"),
    *scalar_rows(static_equilibrium_2mass, "K"),
    *scalar_rows(static_equilibrium_2mass, "kt"),
    bad(static_equilibrium_2mass, "y", NAN),
    bad(static_equilibrium_2mass, "y", -INF),
    bad(suspension_travel_1mass, "Z", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], shown="(2, 3)"),
    bad(suspension_travel_1mass, "Z", [[0.0, 0.0]], shown="(1, 2)"),
    bad(suspension_travel_1mass, "t", [[0.0, 1.0], [2.0, 3.0]], name="t", shown="(2, 2)"),
    bad(suspension_travel_1mass, "road", "sine", TypeError),
    bad(suspension_travel_1mass, "Z", [[NAN, 0.0], [0.0, 0.0]],
        marks=gap("NaN in Z passes through (result is NaN)")),
    bad(suspension_travel_1mass, "t", [0.0, NAN],
        marks=gap("NaN in t passes through (result is NaN)")),
    bad(suspension_travel_2mass, "Z", [[0.0, 0.0, 0.0]], shown="(1, 3)"),
    bad(suspension_travel_2mass, "Z", [0.0, 0.0, 0.0, 0.0], shown="(4,)"),
    bad(suspension_travel_2mass, "Z", [[NAN, 0.0, 0.0, 0.0]],
        marks=gap("NaN in Z passes through (result is NaN)")),
    bad(suspension_travel_2mass, "Z", [["a", "b", "c", "d"]], TypeError, marks=NUMPY_STRING),
    bad(body_acceleration, "Z", [[0.0, 0.0]], shown="(1, 2)"),
    bad(body_acceleration, "t", [[0.0, 1.0], [2.0, 3.0]], shown="(2, 2)"),
    bad(body_acceleration, "Z", [[0.0, 0.0], [NAN, 0.0]], shown="nan"),
    bad(body_acceleration, "eom", "quarter_1mass_eom", TypeError,
        marks=gap("eom is not checked: TypeError \"'str' object is not callable\"")),
    *[bad(sine_road, "amplitude", v) for v in (NAN, INF)],
    bad(sine_road, "amplitude", "0.1", TypeError),
    *scalar_rows(sine_road, "omega"),
    *[bad(step_road, "height", v) for v in (NAN, INF)],
    *[bad(step_road, "t_step", v) for v in (NAN, -INF)],
    bad(step_road, "t_step", "2", TypeError),
    *scalar_rows(step_road, "rise_time", positive=False),
    bad(step_road, "rise_time", -1e-3),
    # --- Session 3
    *scalar_rows(slip_ratio, "R"),
    bad(slip_ratio, "Vx", NAN),
    bad(slip_ratio, "omega", INF),
    bad(slip_ratio, "Vx", [1.0, NAN], marks=NAMED_NAN),
    bad(slip_ratio, "Vx", "fast", TypeError, marks=NUMPY_STRING),
    bad(slip_ratio, "Vx", True, TypeError, marks=BOOL_ACCEPTED),
    *scalar_rows(magic_formula, "B"),
    *scalar_rows(magic_formula, "C"),
    *scalar_rows(magic_formula, "D", positive=False),
    bad(magic_formula, "sx", NAN, marks=gap("a float NaN sx is not checked: returns nan")),
    bad(magic_formula, "sx", INF, marks=gap("a float inf sx is not checked: returns a force")),
    bad(magic_formula, "sx", [0.1, NAN], marks=NAMED_NAN),
    bad(magic_formula, "sx", "big", TypeError, marks=NUMPY_STRING),
    bad(magic_formula, "sx", True, TypeError, marks=BOOL_ACCEPTED),
    *state_rows(tyre_forces_eom, 3),
    *scalar_rows(tyre_forces_eom, "m"),
    *scalar_rows(tyre_forces_eom, "J"),
    *scalar_rows(tyre_forces_eom, "R"),
    *scalar_rows(tyre_forces_eom, "B"),
    *scalar_rows(tyre_forces_eom, "C"),
    *scalar_rows(tyre_forces_eom, "D", positive=False),
    *[bad(tyre_forces_eom, "T", v) for v in (NAN, INF, -INF)],
    bad(tyre_forces_eom, "T", "500", TypeError),
    bad(tyre_forces_eom, "t", NAN, marks=T_UNCHECKED),
    *[bad(brake_to_stop, "T", v) for v in (NAN, INF, -INF, 300.0, 0.0)],
    bad(brake_to_stop, "T", "-300", TypeError),
    *scalar_rows(brake_to_stop, "V0"),
    *scalar_rows(brake_to_stop, "m"),
    *scalar_rows(brake_to_stop, "J"),
    *scalar_rows(brake_to_stop, "R"),
    *scalar_rows(brake_to_stop, "B"),
    *scalar_rows(brake_to_stop, "C"),
    *scalar_rows(brake_to_stop, "D", positive=False),
    bad(brake_to_stop, "rtol", -1.0),
    bad(brake_to_stop, "method", "RK45", TypeError, name="option", shown="'method'"),
    *[bad(accelerate, "T", v) for v in (NAN, INF)],
    bad(accelerate, "T", "500", TypeError),
    *scalar_rows(accelerate, "t_end"),
    *scalar_rows(accelerate, "V0", positive=False),
    *scalar_rows(accelerate, "m"),
    *scalar_rows(accelerate, "J"),
    *scalar_rows(accelerate, "R"),
    *scalar_rows(accelerate, "D", positive=False),
    bad(accelerate, "atol", NAN),
    bad(handout_stop, "t", [0.0, 1.0], shown="(2,)"),
    bad(handout_stop, "Vx", [[1.0, 0.5, -0.5], [1.0, 0.5, -0.5]], shown="(2, 3)"),
    bad(handout_stop, "Vx", [1.0, NAN, -0.5],
        marks=gap("NaN in Vx is not checked: a stop is returned anyway")),
    bad(handout_stop, "t", [0.0, NAN, 2.0],
        marks=gap("NaN in t is not checked: t_stop = nan is returned")),
    bad(handout_stop, "x", ["a", "b", "c"], TypeError, marks=NUMPY_STRING),
]


@pytest.mark.parametrize(("func", "param", "value", "exc", "name", "shown"), ROWS)
def test_bad_argument_is_rejected_with_its_name_and_value(func, param, value, exc, name, shown):
    """A physically meaningless or malformed argument raises, naming itself and its value."""
    kwargs = {**VALID[func], param: value}
    pattern = rf"\b{re.escape(name)}\b.*{re.escape(shown)}"
    with pytest.raises(exc, match=pattern):
        func(**kwargs)


def test_slip_ratio_rejects_mismatched_array_shapes():
    """Vx and omega arrays that cannot be paired point by point are refused, with the shapes."""
    with pytest.raises(ValueError, match=r"Vx and omega.*\(2,\) and \(3,\)"):
        slip_ratio([1.0, 2.0], [1.0, 2.0, 3.0], 0.3)


def test_handout_stop_needs_at_least_two_samples():
    """One sample cannot bracket a stop: refused, saying how many there are."""
    with pytest.raises(ValueError, match=r"t must hold at least 2 times, got 1"):
        handout_stop([0.0], [0.0], [0.0])


@pytest.mark.parametrize("func", list(VALID), ids=lambda f: f.__name__)
def test_valid_call_is_accepted(func):
    """The baseline call of each table row succeeds (so a rejection is due to the one change)."""
    func(**VALID[func])


def test_sine_road_rejects_nan_time():
    """A road called at t = NaN refuses, naming t."""
    with pytest.raises(ValueError, match=r"\bt\b.*nan"):
        sine_road()(NAN)


def test_step_road_rejects_nan_time():
    """A step road called at t = NaN refuses rather than answering 0.15 m."""
    with pytest.raises(ValueError, match=r"\bt\b.*nan"):
        step_road()(NAN)


# ----------------------------------------------------------------------------- allowed edge cases
def test_zero_damping_pendulum_is_allowed():
    """b = 0 (no friction) is a valid pendulum: theta'' = -(g/L) sin theta."""
    got = pendulum_eom(0.0, [0.5, 2.0], 9.81, 2.0, 0.0, 1.0)
    np.testing.assert_allclose(got, [2.0, -(9.81 / 2.0) * math.sin(0.5)], rtol=1e-15)


def test_zero_damping_quarter_cars_are_allowed():
    """c = 0 (no damper) is valid in both quarter-car models."""
    got1 = quarter_1mass_eom(0.5, [0.0, 1.0], 9.8, 2.0, 4.0, 0.0)
    y = 0.1 * math.sin(math.pi * 0.5)  # = 0.1
    np.testing.assert_allclose(got1, [1.0, -9.8 - 2.0 * (0.0 - y)], rtol=1e-14)
    got2 = quarter_2mass_eom(0.0, [0.0, 1.0, 0.0, 0.0], 9.81, 1.0, 2.0, 3.0, 4.0, 0.0)
    np.testing.assert_allclose(got2, [1.0, -9.81, 0.0, -9.81], rtol=1e-15)


def test_zero_gravity_is_allowed():
    """g = 0 (a horizontal table) is a valid magnitude; only g < 0 is refused."""
    np.testing.assert_array_equal(pendulum_eom(0.0, [0.5, 0.0], 0.0, 1.0, 0.0, 1.0), [0.0, 0.0])
    assert static_equilibrium_1mass(0.0, 440.0, 22000.0) == 0.0


def test_numpy_scalars_are_accepted():
    """np.float64 and np.int64 parameters work like Python numbers."""
    got = pendulum_eom(np.float64(0.0), np.array([0.5, 0.0]), np.float64(9.81), np.int64(1),
                       np.float64(0.0), np.int64(1))
    np.testing.assert_allclose(got, [0.0, -9.81 * math.sin(0.5)], rtol=1e-15)


def test_zero_peak_force_gives_no_tyre_force():
    """D = 0 is allowed: a frictionless road gives fx = 0 at any slip."""
    assert magic_formula(0.7, 0.18, 1.5, 0.0) == 0.0


# ------------------------------------------------------------------ the fast checks
ALL_PARAMETERS = [p for table in (pendulum.PARAMETERS, quarter_car.PARAMETERS_1MASS,
                                  quarter_car.PARAMETERS_2MASS, tyre.BRAKING, roads.PARAMETERS)
                  for p in table.values()]


def allowed_by_definition(p, v: float) -> bool:
    """The physical range read straight from the Parameter's fields."""
    above = p.minimum < v if p.strict else p.minimum <= v
    return math.isfinite(v) and above and v <= p.maximum


def edge_values(p):
    """The range's ends and their floating-point neighbours, where a fast path could slip."""
    out = [0.0, -0.0, 1.0, -1.0, math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324]
    for end in (p.minimum, p.maximum):
        if math.isfinite(end):
            out += [end, math.nextafter(end, math.inf), math.nextafter(end, -math.inf)]
    return out


@pytest.mark.parametrize("p", ALL_PARAMETERS, ids=lambda p: p.name)
def test_fast_checks_agree_with_the_range_at_its_edges(p):
    """Parameter.check and ParameterTable.checker accept exactly the documented range."""
    table_check = type(pendulum.PARAMETERS)("one", p).checker(p.name)
    for v in edge_values(p):
        if allowed_by_definition(p, v):
            assert p.check(v) == v
            table_check(v)
        else:
            with pytest.raises(ValueError, match=rf"\b{re.escape(p.name)}\b"):
                p.check(v)
            with pytest.raises(ValueError, match=rf"\b{re.escape(p.name)}\b"):
                table_check(v)


@settings(max_examples=300, deadline=None)
@given(index=st.integers(0, len(ALL_PARAMETERS) - 1),
       v=st.floats(allow_nan=True, allow_infinity=True))
def test_fast_checks_agree_with_the_range_anywhere(index, v):
    """Random floats: accepted by the fast check if and only if inside the range."""
    p = ALL_PARAMETERS[index]
    if allowed_by_definition(p, v):
        assert p.check(v) == v
    else:
        with pytest.raises(ValueError):
            p.check(v)


def test_checker_takes_ints_and_numpy_numbers_but_not_bools():
    """The slow path behind the fast one: 440 and np.float64(440) pass, True does not."""
    check = quarter_car.PARAMETERS_1MASS.checker("g", "m", "K", "c")
    check(10, np.float64(440.0), np.int64(22000), 0)
    with pytest.raises(TypeError, match=r"\bm\b.*True"):
        check(9.8, True, 22000.0, 2800.0)


def test_refine_weights_cache_is_bounded():
    """Forty different refine values leave at most 16 weight tables in memory."""
    for refine in range(2, 42):
        refine_weights(refine)
    assert refine_weights.cache_info().currsize <= 16
