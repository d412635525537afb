"""The silent, raw and refused cases of issue 31 (item 5), and more of their kind.

Each case is what a student writes, and each gets a right answer, a clear error that
names the argument, its value and what is allowed, or an honest tolerance (a result
rounded to 4 decimals or computed in float32 is judged at that precision, and the
pass says so). References are independent of the code under test: closed forms, the
handout's equations solved by SciPy at tight tolerances, static equilibria.

The first tests are the cases the issue lists, one each; ``CASES`` are more of the
same kind, classified by outcome (right, error, passes, fails).
"""

from __future__ import annotations

import array
import collections
import math
from collections.abc import Callable
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.exercises import check, check_answer
from vdlab.ode import ode45, odeset, solve
from vdlab.sessions.pendulum.pendulum import PARAMETERS as PENDULUM
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_2MASS,
    body_acceleration,
    quarter_2mass_eom,
)
from vdlab.sessions.quarter_car.ride import (
    frequency_response_1mass,
    frequency_response_2mass,
    modes_1mass,
    modes_2mass,
    state_space_1mass,
    state_space_2mass,
)
from vdlab.sessions.quarter_car.roads import sine_road, step_road
from vdlab.sessions.tyre.braking import brake_to_stop
from vdlab.sessions.tyre.tyre import DRIVING, accelerate

# ------------------------------------------------------------------ independent references

DRIVE = DRIVING.defaults()
SINE = sine_road()  # the handout's road, vdlab's: it takes a time or an array of times
ONE = (250.0, 20000.0, 2000.0)  # m, K, c of a one-mass car
TWO = (40.0, 400.0, 22000.0, 190000.0, 2800.0)  # mu, ms, K, kt, c


def handout_slip(Vx: float, omega: float, R: float) -> float:
    """The handout's if/elseif chain for the slip ratio, written out again."""
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def drive_distance(T: float, t_end: float = DRIVE["t_end"]) -> float:
    """x at t_end from standstill under torque T: Eq. 3.9 by SciPy's DOP853 at rtol 1e-11."""
    m, J, R, B, C, D = (DRIVE[k] for k in "mJRBCD")

    def rhs(t, z):
        fx = -D * math.sin(C * math.atan(B * handout_slip(z[1], z[2], R)))
        return [z[1], fx / m, T / J - R * fx / J]

    sol = solve_ivp(rhs, [0.0, t_end], [0.0, 0.0, 0.0], method="DOP853", rtol=1e-11,
                    atol=1e-13)
    assert sol.success
    return float(sol.y[0, -1])


def pendulum_ok(t, z, g, L, b, m):
    """The handout's Eq. 1.4, as a student writes it."""
    return [z[1], -g / L * math.sin(z[0]) - b / (m * L**2) * z[1]]


def quarter1_road(t, z, g, m, K, c, road):
    y, ydot = road(t)
    return [z[1], -g - K / m * (z[0] - y) - c / m * (z[1] - ydot)]


def own_slip_ratio(Vx, omega, R):
    """The handout's slip ratio for numbers or arrays, as a student vectorises it."""
    Vx, omega = np.broadcast_arrays(np.asarray(Vx, float), np.asarray(omega, float))
    out = np.array([handout_slip(v, w, R) for v, w in zip(Vx.ravel(), omega.ravel(),
                                                         strict=True)]).reshape(Vx.shape)
    return out if out.ndim else float(out)


PERIOD = 2 * math.pi * math.sqrt(PENDULUM["L"].default / PENDULUM["g"].default)
OSCILLATOR_END = (math.cos(1.0), -math.sin(1.0))  # z'' = -z from z = 1 at rest, at t = 1 s


def oscillator_end(result) -> np.ndarray:
    return np.asarray(result.Z[-1])


# ------------------------------------------------------------------ the cases


@pytest.mark.timeout(120)
def test_accelerate_at_50_N_m_accurate_solves():
    """Was RuntimeError (LSODA's hand-over failed at t = 2.28e-11 s); ode45 finishes it."""
    result = accelerate(T=50.0, accurate=True)
    assert result.x_end == pytest.approx(drive_distance(50.0), rel=1e-8)
    assert result.x_end == pytest.approx(26.553257789, rel=1e-9)  # the DOP853 value


@pytest.mark.timeout(60)
def test_body_acceleration_of_an_eom_returning_one_number_is_named():
    """Was TypeError: 'float' object is not subscriptable."""
    t, Z = np.array([0.0, 1.0]), np.zeros((2, 2))
    with pytest.raises(ValueError) as info:
        body_acceleration(t, Z, lambda t, z: -9.8)
    message = str(info.value)
    assert "eom(t, z) must return the 2 derivatives" in message and "-9.8" in message


@pytest.mark.timeout(60)
def test_check_answer_with_the_name_in_a_list_is_named():
    """Was TypeError: unhashable type: 'list'."""
    with pytest.raises(TypeError) as info:
        check_answer(["pendulum_period"], PERIOD)
    message = str(info.value)
    assert "first input" in message and "check_answer('pendulum_period', ...)" in message
    assert check_answer("pendulum_period", PERIOD).passed  # and written right, it passes


@pytest.mark.timeout(60)
def test_frequency_response_at_1e300_Hz_is_the_finite_asymptote():
    """Was nan+inf·j: -omega**2 overflowed where the acceleration tends to i omega c / m."""
    m, K, c = ONE
    f = 1e300
    response = frequency_response_1mass([f], m, K, c)
    omega = 2 * math.pi * f
    assert np.isfinite(response.body_acc).all()
    assert complex(response.body_acc[0]) == pytest.approx(1j * omega * c / m, rel=1e-12)
    assert complex(response.travel[0]) == pytest.approx(-1.0, abs=1e-12)


@pytest.mark.timeout(60)
def test_brake_to_stop_accurate_with_a_loose_rtol_is_refused():
    """Was silently rtol = 1e-3 under accurate=True."""
    with pytest.raises(TypeError) as info:
        brake_to_stop(accurate=True, rtol=1e-3)
    message = str(info.value)
    assert "accurate=True" in message and "rtol=0.001" in message and "1e-10" in message


@pytest.mark.timeout(60)
def test_undamped_modes_have_zero_damping():
    """Was zeta = -2.4e-17 (printed as negative damping)."""
    mu, ms, K, kt = 40.0, 250.0, 20000.0, 180000.0
    modes = modes_2mass(mu, ms, K, kt, 0.0)
    assert list(modes.zeta) == [0.0, 0.0]
    # the undamped frequencies: mu ms w^4 - (K mu + (K + kt) ms) w^2 + K kt = 0
    b = K * mu + (K + kt) * ms
    roots = np.sort([(b - s * math.sqrt(b * b - 4 * mu * ms * K * kt)) / (2 * mu * ms)
                     for s in (1, -1)])
    assert np.sort(modes.f_n) == pytest.approx(np.sqrt(roots) / (2 * math.pi), rel=1e-9)
    assert (np.asarray(modes.eigenvalues).real == 0).all()


@pytest.mark.timeout(60)
def test_state_space_unpacked_into_four_names_is_named():
    """Was "not enough values to unpack (expected 4, got 3)"."""
    with pytest.raises(ValueError) as info:
        A, B, C, D = state_space_1mass(9.81, *ONE)  # noqa: F841 - MATLAB's [A, B, C, D]
    message = str(info.value)
    assert "A, B and d" in message and "4 names" in message and "MATLAB" in message
    A, B, d = state_space_1mass(9.81, *ONE)  # three still unpack
    m, K, c = ONE
    assert A[1, 0] == -K / m and B[1, 1] == c / m and d[1] == -9.81


@pytest.mark.timeout(120)
def test_road_variant_calling_the_road_on_an_array_passes():
    """Was "fails ... IndexError" on the step road: vdlab's roads take arrays, the check's
    did not."""
    def quarter_1mass_eom_road(t, z, g, m, K, c, road=SINE):
        y, ydot = road(np.array([t]))
        return np.array([z[1], (-g - K / m * (z[0] - y) - c / m * (z[1] - ydot))[0]])

    result = check("quarter_1mass_eom", quarter_1mass_eom_road)
    assert result.passed, result.message


@pytest.mark.timeout(120)
def test_road_variant_taking_the_road_through_kwargs_passes():
    """Was "has no road input"."""
    def quarter_1mass_eom_road(t, z, g, m, K, c, **kw):
        return quarter1_road(t, z, g, m, K, c, kw.get("road", sine_road()))

    result = check("quarter_1mass_eom", quarter_1mass_eom_road)
    assert result.passed and "roads" in result.message, result.message


@pytest.mark.timeout(60)
def test_keyword_only_inputs_are_named_as_such():
    """Was "must take 6 inputs ... Yours takes 6"."""
    def quarter_1mass_eom(t, z, *, g, m, K, c):
        return quarter1_road(t, z, g, m, K, c, sine_road())

    message = check("quarter_1mass_eom", quarter_1mass_eom).message
    assert "come after a `*`" in message and "Remove the `*`" in message
    assert "Yours takes 6" not in message


@pytest.mark.timeout(120)
def test_float32_results_are_judged_at_their_precision():
    """Were "z1dot is wrong ... the gravity term is wrong"."""
    def pendulum_eom(t, z, g, L, b, m):
        return np.array(pendulum_ok(t, z, g, L, b, m), dtype=np.float32)

    result = check("pendulum_eom", pendulum_eom)
    assert result.passed and "float32" in result.message, result.message


@pytest.mark.timeout(120)
def test_results_rounded_to_4_decimals_are_judged_at_their_precision():
    def pendulum_eom(t, z, g, L, b, m):
        return [round(v, 4) for v in pendulum_ok(t, z, g, L, b, m)]

    result = check("pendulum_eom", pendulum_eom)
    assert result.passed and "rounded to 4 decimals" in result.message, result.message


@pytest.mark.timeout(120)
def test_a_float32_slip_ratio_is_judged_at_its_precision():
    """Was "The slip ratio sx is wrong"."""
    def slip_ratio(Vx, omega, R):
        return np.float32(own_slip_ratio(Vx, omega, R))

    result = check("slip_ratio", slip_ratio)
    assert result.passed and "float32" in result.message, result.message


class Columns:
    """Something NumPy reads through __array__, as it reads a pandas Series."""

    def __init__(self, values) -> None:
        self.values = list(values)

    def __array__(self, dtype=None, copy=None):
        return np.array(self.values, dtype=dtype)

    def __len__(self) -> int:
        return len(self.values)

    def __getitem__(self, k):
        return self.values[k]


ARRAY_LIKES = {
    "series-like": Columns,
    "array.array": lambda v: array.array("d", v),
    "deque": collections.deque,
    "memoryview": lambda v: memoryview(array.array("d", v)),
    "Fraction": lambda v: [Fraction(x) for x in v],
    "Decimal": lambda v: [Decimal(x) for x in v],
}


@pytest.mark.timeout(300)
@pytest.mark.parametrize("kind", ARRAY_LIKES)
def test_check_takes_what_ode45_takes(kind):
    """Were refused ("returns a deque; it should return ...")."""
    wrap = ARRAY_LIKES[kind]

    def pendulum_eom(t, z, g, L, b, m):
        return wrap(pendulum_ok(t, z, g, L, b, m))

    g, L, b, m = (PENDULUM[k].default for k in "gLbm")
    t, Z = ode45(lambda t, z: pendulum_eom(t, z, g, L, b, m), [0, 1], [0.5, 0.0])
    assert Z.shape[1] == 2  # ode45 takes it ...
    result = check("pendulum_eom", pendulum_eom)
    assert result.passed, result.message  # ... and so does check()


@pytest.mark.timeout(300)
def test_solve_finishes_a_stiff_tyre_where_ode45_does():
    """Was "solve stopped at t = 0.218 s ... more than max_steps" on a 25 s run with
    kt = 3e8, which ode45 finishes. At the end both masses rest on the stepped road."""
    g, mu, ms, K, c = (PARAMETERS_2MASS[k].default for k in ("g", "mu", "ms", "K", "c"))
    kt = 3e8
    road = step_road()
    result = solve(lambda t, z: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road), [0, 25],
                   [0, 0, 0, 0], breakpoints=[road.t_step])
    xu = road.height - (ms + mu) * g / kt
    xs = xu - ms * g / K
    assert result.Z[-1, [0, 2]] == pytest.approx([xs, xu], abs=1e-5)


@pytest.mark.timeout(60)
def test_abstol_as_a_column():
    result = ode45(lambda t, z: [z[1], -z[0]], [0, 1], [1, 0], RelTol=1e-10,
                   AbsTol=[[1e-12], [1e-12]])
    assert oscillator_end(result) == pytest.approx(OSCILLATOR_END, abs=1e-9)


@pytest.mark.timeout(60)
def test_one_state_derivative_as_a_number():
    """Was "fun returned shape ()"."""
    result = ode45(lambda t, z: -z[0], [0, 1], [1], rtol=1e-10, atol=1e-12)
    assert result.Z[-1, 0] == pytest.approx(math.exp(-1.0), rel=1e-9)


@pytest.mark.timeout(60)
def test_a_number_and_a_one_element_array_in_one_list():
    """Was "fun must return 2 numbers, got [np.float64(0.0), array([-1.])]"."""
    result = ode45(lambda t, z: [z[1], np.array([-z[0]])], [0, 1], [1, 0], rtol=1e-10,
                   atol=1e-12)
    assert oscillator_end(result) == pytest.approx(OSCILLATOR_END, abs=1e-9)


# ------------------------------------------------------------------ more of the same kind


@dataclass(frozen=True)
class Case:
    """One student input: ``run()`` and what it must give.

    kind "right": ``run()`` returns ``expect`` (a number or an array) within ``tol``
    (absolute); "error": it raises ``expect`` = (exception type, words in its message);
    "passes" / "fails": ``run()`` is a CheckResult that passed / failed, its message
    holding the words ``expect`` (a tuple of strings).
    """

    label: str
    run: Callable[[], object]
    kind: str
    expect: object
    tol: float = 1e-9


def _osc(**options):
    return lambda: oscillator_end(ode45(lambda t, z: [z[1], -z[0]], [0, 1], [1, 0],
                                        **options))


def _solve_with(fun, tspan=(0, 1), z0=(1.0, 0.0), **options):
    return lambda: np.asarray(ode45(fun, list(tspan), list(z0), **options).Z[-1])


TIGHT = {"rtol": 1e-10, "atol": 1e-12}
G, M, K1, C1 = 9.8, 440.0, 22000.0, 2800.0  # one-mass car of Task 2.1 (handout values)
Z_TWO = np.array([[0.01, 0.2], [0.02, -0.1]])


def _quarter1_accel(t, z):
    """The second entry of Eq. 2.5 on the sine road, worked out by hand."""
    y, ydot = 0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t)
    return -G - K1 / M * (z[0] - y) - C1 / M * (z[1] - ydot)


def _eom_column(t, z):
    return [[z[1]], [_quarter1_accel(t, z)]]


def _eom_writes(t, z):
    z[0] = 0.0  # MATLAB's zdot = z; zdot(1) = ...
    return [z[1], _quarter1_accel(t, z)]


def _with(wrap, fn=pendulum_ok, name: str = "pendulum_eom"):
    """check() of the student's fn, its result passed through wrap."""
    def student(*args):
        return wrap(fn(*args))
    student.__name__ = name
    return lambda: check(name, student)


def _missing_damping(t, z, g, L, b, m):
    return [round(z[1], 4), round(-g / L * math.sin(z[0]), 4)]


def _pendulum_kw_only(t, z, g, L, b, *, m):
    return pendulum_ok(t, z, g, L, b, m)


def _quarter1_ignores_road(t, z, g, m, K, c, **kw):  # Exercise 2.1: the road inside
    return quarter1_road(t, z, g, m, K, c, sine_road())


def _check_as(name, func):
    return lambda: check(name, func)


def _unpack_two():
    A, B = state_space_2mass(9.81, *TWO)  # noqa: F841 - forgot d


CASES = [
    # ode45: what a MATLAB user returns for one state, and list layouts NumPy takes
    Case("ode45-one-state-number", _solve_with(lambda t, z: -2 * z[0], z0=[1.0], **TIGHT),
         "right", [math.exp(-2.0)]),
    Case("ode45-one-state-int-zero", _solve_with(lambda t, z: 0, z0=[3.0]), "right", [3.0]),
    Case("ode45-one-state-0d-array", _solve_with(lambda t, z: np.array(-z[0]), z0=[1.0],
                                                 **TIGHT), "right", [math.exp(-1.0)]),
    Case("ode45-scalar-z0-constant-rate", lambda: ode45(lambda t, z: 1.0, [0, 1], 0.0).Z[-1],
         "right", [1.0]),
    Case("ode45-two-one-element-slices", _solve_with(lambda t, z: [z[1:2], -z[0:1]], **TIGHT),
         "right", OSCILLATOR_END),
    Case("ode45-array-entries", _solve_with(lambda t, z: [np.array([z[1]]), np.array([-z[0]])],
                                            **TIGHT), "right", OSCILLATOR_END),
    Case("ode45-tuple", _solve_with(lambda t, z: (z[1], -z[0]), **TIGHT), "right",
         OSCILLATOR_END),
    Case("ode45-column-result", _solve_with(lambda t, z: [[z[1]], [-z[0]]], **TIGHT), "right",
         OSCILLATOR_END),
    Case("ode45-row-result", _solve_with(lambda t, z: np.array([[z[1], -z[0]]]), **TIGHT),
         "right", OSCILLATOR_END),
    Case("ode45-float32-result", _solve_with(
        lambda t, z: np.array([z[1], -z[0]], dtype=np.float32)), "right", OSCILLATOR_END, 1e-5),
    Case("ode45-deque-result", _solve_with(lambda t, z: collections.deque([z[1], -z[0]]),
                                           **TIGHT), "right", OSCILLATOR_END),
    Case("ode45-fraction-rate", _solve_with(lambda t, z: Fraction(1, 2), z0=[1.0]), "right",
         [1.5]),
    Case("ode45-decimal-rate", _solve_with(lambda t, z: [Decimal("0.5")], z0=[1.0]), "right",
         [1.5]),
    Case("ode45-mixed-float32-entry", _solve_with(lambda t, z: [z[1], np.float32(-z[0])]),
         "right", OSCILLATOR_END, 1e-5),
    # ode45's tolerances in MATLAB's layouts
    Case("ode45-abstol-column", _osc(RelTol=1e-10, AbsTol=[[1e-12], [1e-12]]), "right",
         OSCILLATOR_END),
    Case("ode45-abstol-one-in-a-list", _osc(RelTol=1e-10, AbsTol=[1e-12]), "right",
         OSCILLATOR_END),
    Case("ode45-reltol-1x1", _osc(RelTol=[[1e-10]], AbsTol=1e-12), "right", OSCILLATOR_END),
    Case("ode45-odeset-column", lambda: oscillator_end(ode45(
        lambda t, z: [z[1], -z[0]], [0, 1], [1, 0],
        odeset("RelTol", 1e-10, "AbsTol", np.array([[1e-12], [1e-12]])))), "right",
         OSCILLATOR_END),
    Case("ode45-z0-column", _solve_with(lambda t, z: [z[1], -z[0]], z0=[[1.0], [0.0]], **TIGHT),
         "right", OSCILLATOR_END),
    Case("ode45-tspan-column", lambda: oscillator_end(ode45(
        lambda t, z: [z[1], -z[0]], [[0.0], [1.0]], [1, 0], **TIGHT)), "right", OSCILLATOR_END),
    # ode45: still clear errors
    Case("ode45-two-element-entry", _solve_with(lambda t, z: [z[1], np.array([-z[0], 0.0])]),
         "error", (TypeError, ("fun must return 2 numbers",))),
    Case("ode45-number-for-two-states", _solve_with(lambda t, z: z[1]), "error",
         (ValueError, ("fun returned shape ()", "2 states"))),
    Case("ode45-abstol-column-too-long", _osc(AbsTol=[[1e-8], [1e-8], [1e-8]]), "error",
         (ValueError, ("atol must be a number or a list of 2 numbers",))),
    Case("ode45-abstol-grid", _osc(AbsTol=[[1e-8, 1e-8], [1e-8, 1e-8]]), "error",
         (ValueError, ("atol must be", "[[1e-08, 1e-08], [1e-08, 1e-08]]"))),
    Case("ode45-reltol-text", _osc(RelTol="1e-6"), "error", (TypeError, ("rtol", "'1e-6'"))),
    Case("ode45-complex-entry", _solve_with(lambda t, z: [z[1], np.array([1j])]), "error",
         (TypeError, ("complex",))),
    Case("ode45-text-entry", _solve_with(lambda t, z: [z[1], "0"]), "error",
         (TypeError, ("fun must return 2 numbers", "'0'"))),
    Case("ode45-odeint-one-state", _solve_with(lambda y, t: -y, z0=[1.0]), "error",
         (TypeError, ("odeint", "def f(t, z)"))),
    # the wheel: every torque the slider offers, and the options with accurate=True
    Case("accelerate-minus-50-accurate", lambda: accelerate(T=-50.0, accurate=True).x_end,
         "right", drive_distance(-50.0), 1e-6),
    Case("accelerate-accurate-with-max_step", lambda: accelerate(
        accurate=True, max_step=0.5).x_end, "right", drive_distance(DRIVE["T"]), 1e-6),
    Case("accelerate-accurate-and-RelTol", lambda: accelerate(accurate=True, RelTol=1e-6),
         "error", (TypeError, ("accurate=True", "RelTol=1e-06"))),
    Case("brake_to_stop-accurate-and-AbsTol", lambda: brake_to_stop(accurate=True,
                                                                    AbsTol=1e-9),
         "error", (TypeError, ("accurate=True", "AbsTol=1e-09", "atol = 1e-12"))),
    # Session 2's ride functions at the ends of floating point
    Case("frequency_response_1mass-1e300-number", lambda: complex(
        frequency_response_1mass(1e300, *ONE).body_acc), "right",
         1j * 2 * math.pi * 1e300 * ONE[2] / ONE[0], 1e289),
    Case("frequency_response_1mass-1e6", lambda: complex(
        frequency_response_1mass(1e6, *ONE).body_acc), "right", (lambda w: -w * w * (
            ONE[1] + 1j * w * ONE[2]) / (ONE[1] - ONE[0] * w * w + 1j * w * ONE[2]))(
                2 * math.pi * 1e6), 1e-4),
    Case("frequency_response_2mass-1e300", lambda: np.array([
        complex(frequency_response_2mass([1e300], *TWO).tyre[0]),
        complex(frequency_response_2mass([1e300], *TWO).body_acc[0])]), "right",
         [-1.0, 0.0], 1e-12),
    Case("frequency_response_1mass-1e308", lambda: frequency_response_1mass([1e308], *ONE),
         "error", (ValueError, ("f = 1e+308", "too extreme"))),
    Case("frequency_response_2mass-1.7e308", lambda: frequency_response_2mass([1.7e308], *TWO),
         "error", (ValueError, ("f = 1.7e+308",))),
    Case("modes_1mass-undamped", lambda: np.array([
        *modes_1mass(ONE[0], ONE[1], 0.0).zeta, *modes_1mass(ONE[0], ONE[1], 0.0).f_n]),
         "right", [0.0, math.sqrt(ONE[1] / ONE[0]) / (2 * math.pi)], 1e-12),
    Case("modes_2mass-undamped-zeta-not-negative", lambda: bool(
        not np.signbit(modes_2mass(*TWO[:4], 0.0).zeta).any()), "right", True),
    Case("state_space_2mass-into-two", _unpack_two, "error",
         (ValueError, ("A, B and d", "2 names"))),
    Case("state_space-list", lambda: len(list(state_space_2mass(9.81, *TWO))), "right", 3),
    Case("body_acceleration-eom-returns-None", lambda: body_acceleration(
        [0.0, 1.0], Z_TWO, lambda t, z: None), "error",
         (TypeError, ("eom(t, z) must return the 2 derivatives", "None"))),
    Case("body_acceleration-eom-one-in-a-list", lambda: body_acceleration(
        [0.0, 1.0], Z_TWO, lambda t, z: [z[1]]), "error",
         (ValueError, ("must return the 2 derivatives", "[np.float64(0.2)]"))),
    Case("body_acceleration-eom-column", lambda: body_acceleration([0.0, 1.0], Z_TWO,
                                                                   _eom_column),
         "right", [_quarter1_accel(0.0, Z_TWO[0]), _quarter1_accel(1.0, Z_TWO[1])]),
    Case("body_acceleration-eom-writes-into-z", lambda: body_acceleration(
        [0.0, 1.0], Z_TWO.copy(), _eom_writes), "error", (ValueError, ("wrote into",))),
    Case("body_acceleration-four-states-for-two", lambda: body_acceleration(
        [0.0, 1.0], Z_TWO, lambda t, z: [z[1], 0.0, 0.0, 0.0]), "error",
         (ValueError, ("must return the 2 derivatives", "4 numbers"))),
    # check_answer: the name, and numbers NumPy takes
    Case("check_answer-name-in-a-tuple", lambda: check_answer(("pendulum_period",), PERIOD),
         "error", (TypeError, ("first input", "without the brackets"))),
    Case("check_answer-name-None", lambda: check_answer(None, PERIOD), "error",
         (TypeError, ("first input", "got None"))),
    Case("check_answer-fraction", lambda: check_answer("pendulum_period", Fraction(PERIOD)),
         "passes", ("right",)),
    Case("check_answer-decimal", lambda: check_answer("pendulum_period", Decimal(PERIOD)),
         "passes", ("right",)),
    Case("check_answer-deque-of-one", lambda: check_answer(
        "pendulum_period", collections.deque([PERIOD])), "passes", ("right",)),
    Case("check_answer-float32", lambda: check_answer("pendulum_period", np.float32(PERIOD)),
         "passes", ("right",)),
    Case("check_answer-deque-of-two", lambda: check_answer(
        "pendulum_period", collections.deque([PERIOD, PERIOD])), "fails", ("2 entries",)),
    # check: its name and its inputs
    Case("check-name-in-a-list", lambda: check(["pendulum_eom"], pendulum_ok), "error",
         (TypeError, ("first input", "without the brackets"))),
    Case("check-function-then-list", lambda: check(pendulum_ok, [1, 2]), "error",
         (TypeError, ("first input", "got a function"))),
    Case("check-hidden-text", lambda: check("pendulum_eom", pendulum_ok, hidden="yes"),
         "error", (TypeError, ("hidden must be True or False", "'yes'"))),
    Case("check-keyword-only-last-input", _check_as("pendulum_eom", _pendulum_kw_only),
         "fails", ("input m comes after a `*`", "so it can only be given by name")),
    Case("check-exercise-2.1-with-kwargs", _check_as("quarter_1mass_eom",
                                                     _quarter1_ignores_road), "passes", ()),
    # check: results at their own precision, and what NumPy reads as numbers
    Case("check-rounded-to-4-but-no-damping", _check_as("pendulum_eom", _missing_damping),
         "fails", ("damping",)),
    Case("check-rounded-to-1-decimal", _with(lambda v: [round(x, 1) for x in v]),
         "fails", ("wrong",)),
    Case("check-rounded-to-6-decimals", _with(lambda v: np.round(v, 6)), "passes",
         ("rounded to 6 decimals",)),
    Case("check-float32-entries", _with(lambda v: [np.float32(x) for x in v]), "passes",
         ("float32",)),
    Case("check-0d-arrays", _with(lambda v: [np.array(x) for x in v]), "passes", ()),
    Case("check-array-entries-of-one", _with(lambda v: [np.array([x]) for x in v]),
         "passes", ()),
    Case("check-range-like-memoryview", _with(
        lambda v: memoryview(np.array(v, dtype=float))), "passes", ()),
    Case("check-float32-slip-ratio-array-input", _check_as("slip_ratio", lambda Vx, omega, R:
                                                           np.float32(own_slip_ratio(
                                                               Vx, omega, R))),
         "passes", ("float32",)),
    Case("check-decimal-slip-ratio", _check_as("slip_ratio", lambda Vx, omega, R: Decimal(
        own_slip_ratio(Vx, omega, R)) if np.ndim(Vx) == 0 else own_slip_ratio(Vx, omega, R)),
         "passes", ()),
    Case("check-dict-result", _with(lambda v: dict(enumerate(v))), "fails",
         ("returns a dict",)),
    Case("check-generator-result", _with(lambda v: (x for x in v)), "fails",
         ("returns a generator",)),
]


def _judge(case: Case) -> None:
    if case.kind == "error":
        exc, words = case.expect
        with pytest.raises(exc) as info:
            case.run()
        for word in words:
            assert word in str(info.value), str(info.value)
        return
    out = case.run()
    if case.kind == "right":
        if isinstance(case.expect, bool | int) and not isinstance(case.expect, float):
            assert out == case.expect
        else:
            assert np.asarray(out) == pytest.approx(np.asarray(case.expect), abs=case.tol)
        return
    assert out.passed == (case.kind == "passes"), out.message
    for word in case.expect:
        assert word in out.message, out.message


@pytest.mark.timeout(180)
@pytest.mark.parametrize("case", CASES, ids=[c.label for c in CASES])
def test_case(case):
    _judge(case)


@pytest.mark.timeout(30)
def test_cases_are_many_and_named_once():
    labels = [c.label for c in CASES]
    assert len(labels) >= 50 and len(set(labels)) == len(labels)
    assert {c.kind for c in CASES} == {"right", "error", "passes", "fails"}
