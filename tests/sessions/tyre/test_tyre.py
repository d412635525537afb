"""Session 3 physics: slip ratio, Magic Formula, acceleration and braking.

References: a literal transcription of the handout's MATLAB slip chain, hand
derivations, the exact invariant d/dt (m R Vx + J omega) = T, and independent
solve_ivp(DOP853, rtol=atol=1e-12) integrations of an EOM written here.
"""

from __future__ import annotations

import inspect
import math
import sys

import numpy as np
import pytest
from handout_code import handout_slip
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from vdlab import (
    accelerate,
    brake_to_stop,
    handout_stop,
    magic_formula,
    slip_ratio,
    tyre_forces_eom,
)

# The handout's Session 3 parameters
m, J, R, B, C, D = 300.0, 1.0, 0.3, 0.18, 1.5, 3000.0
V0_HANDOUT = 100 / 3.6


# ----------------------------------------------------------------------------- references


def reference_rhs(T):
    """The handout's EOM, written here: x' = Vx, m Vx' = fx, J omega' = T - R fx."""

    def rhs(t, z):
        _x, Vx, omega = z
        fx = -D * math.sin(C * math.atan(B * handout_slip(Vx, omega, R)))
        return [Vx, fx / m, T / J - R * fx / J]

    return rhs


def reference_stop(T, V0, eps=1e-6):
    """(t_stop, x_stop, omega_stop) from DOP853 run to Vx = eps, then extrapolated to Vx = 0.

    A plain event at Vx = 0 makes DOP853 abort (the ODE is stiff there), so stop at
    Vx = eps and finish at the constant deceleration a found there: dt = eps / |a|,
    dx = eps^2 / (2 |a|), errors O(eps^2) ~ 1e-12.
    """
    ev = lambda t, z: z[1] - eps  # noqa: E731
    ev.terminal, ev.direction = True, -1
    rhs = reference_rhs(T)
    sol = solve_ivp(rhs, [0.0, 100.0], [0.0, V0, V0 / R], method="DOP853",
                    rtol=1e-12, atol=1e-12, events=ev)
    assert sol.status == 1
    t_eps, (x_eps, Vx_eps, omega_eps) = sol.t[-1], sol.y[:, -1]
    _, a, omega_dot = rhs(t_eps, sol.y[:, -1])
    assert a < 0
    dt = Vx_eps / -a
    return t_eps + dt, x_eps + Vx_eps**2 / (2 * -a), omega_eps + omega_dot * dt


def stop_together_time(T, V0):
    """Car and wheel at rest together: m R Vx + J omega falls from V0 (m R + J/R) at |T|."""
    return V0 * (m * R + J / R) / abs(T)


# ----------------------------------------------------------------------------- check call
def test_handout_check_call_gives_exact_vector():
    """tyre_forces_eom(10, [1,2,3], m=100, J=1, R=2, B=3, C=4, D=5, T=400) = [2, -0.048, 409.6]."""
    # omega R = 6 > Vx = 2 (same sign): sx = (2 - 6) / 6 = -2/3, B sx = -2.
    # tan(a) = 2: sin 2a = 2*2/(1+4) = 4/5, cos 2a = (1-4)/(1+4) = -3/5,
    # sin 4a = 2 (4/5)(-3/5) = -24/25 = -0.96; fx = -5 sin(4 atan(-2)) = 5 * (-0.96) = -4.8.
    fx = -4.8
    assert math.sin(4 * math.atan(2)) == pytest.approx(-24 / 25, rel=1e-14)  # the identity
    expected = [2.0, fx / 100, 400 / 1 - 2 * fx / 1]
    got = tyre_forces_eom(10, [1, 2, 3], 100, 1, 2, 3, 4, 5, 400)
    assert got.shape == (3,)
    np.testing.assert_allclose(got, expected, rtol=1e-13)


def test_rolling_wheel_feels_no_tyre_force():
    """Vx = omega R: zero slip, zero force, so Vx' = 0 and J omega' = T."""
    got = tyre_forces_eom(0.0, [5.0, 10.0, 10.0 / R], m, J, R, B, C, D, -300.0)
    np.testing.assert_allclose(got, [10.0, 0.0, -300.0], rtol=1e-12, atol=1e-12)


# ----------------------------------------------------------------------------- slip ratio
SPEEDS = [-3.0, -1.0, -0.5, -1e-300, 0.0, 1e-300, 0.5, 1.0, 3.0, 10.0]
RADII = [0.3, 1.0, 2.0]


def slip_grid(R):
    """Every (Vx, omega) pair from SPEEDS, plus Vx = +-omega R exactly (equal magnitudes)."""
    pairs = [(v, w) for v in SPEEDS for w in SPEEDS]
    pairs += [(w * R, w) for w in SPEEDS] + [(-(w * R), w) for w in SPEEDS]
    return pairs


def test_grid_hits_every_branch_of_the_handout_chain():
    """The grid runs all 12 assignments of the handout's chain: the comparison is complete."""
    code = handout_slip.__code__
    lines, first = inspect.getsourcelines(handout_slip)
    assignments = {first + k for k, line in enumerate(lines) if line.strip().startswith("sx =")}
    assert len(assignments) == 12
    executed = set()

    def tracer(frame, event, arg):
        if frame.f_code is code and event == "line":
            executed.add(frame.f_lineno)
        return tracer

    previous = sys.gettrace()
    sys.settrace(tracer)
    try:
        for Rv in RADII:
            for v, w in slip_grid(Rv):
                handout_slip(v, w, Rv)
    finally:
        sys.settrace(previous)
    assert assignments <= executed


@pytest.mark.parametrize("R_", RADII)
def test_slip_ratio_scalar_equals_handout_chain_on_grid(R_):
    """slip_ratio(Vx, omega, R) equals the handout's chain for every grid point."""
    for v, w in slip_grid(R_):
        assert slip_ratio(v, w, R_) == pytest.approx(handout_slip(v, w, R_), rel=1e-15, abs=0), (
            v, w)


@pytest.mark.parametrize("R_", RADII)
def test_slip_ratio_vectorised_equals_handout_chain_on_grid(R_):
    """One array call over the whole grid equals the chain point by point."""
    pairs = slip_grid(R_)
    Vx = np.array([p[0] for p in pairs])
    omega = np.array([p[1] for p in pairs])
    expected = np.array([handout_slip(v, w, R_) for v, w in pairs], dtype=float)
    got = slip_ratio(Vx, omega, R_)
    assert got.shape == Vx.shape
    np.testing.assert_allclose(got, expected, rtol=1e-15, atol=0)


def test_slip_ratio_special_values_by_hand():
    """Locked wheel sx = 1, wheel spinning at standstill sx = -1, rolling sx = 0."""
    assert slip_ratio(10.0, 0.0, 0.3) == 1.0  # (10 - 0) / 10
    assert slip_ratio(0.0, 5.0, 0.3) == -1.0  # (0 - 1.5) / 1.5
    assert slip_ratio(0.0, 0.0, 0.3) == 0.0
    assert slip_ratio(3.0, 10.0, 0.3) == 0.0  # 10 * 0.3 == 3.0 exactly in floating point
    assert slip_ratio(2.0, 10.0, 0.5) == pytest.approx((2 - 5) / 5)  # spinning: / |omega R|
    assert slip_ratio(2.0, -10.0, 0.5) == pytest.approx((2 + 5) / 2)  # backwards: / |Vx|


speed = st.one_of(
    st.floats(-1e6, 1e6, allow_nan=False),
    st.floats(-1e-290, 1e-290, allow_nan=False),
    st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 5e-324]),
)
radius = st.floats(1e-3, 10.0)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")  # sx = inf is valid
@settings(max_examples=300, deadline=None)
@given(Vx=speed, omega=speed, R_=radius)
def test_slip_ratio_matches_handout_chain_for_random_floats(Vx, omega, R_):
    """For any finite speeds (tiny ones too) slip_ratio, scalar and array, equals the chain."""
    expected = handout_slip(Vx, omega, R_)
    assert slip_ratio(Vx, omega, R_) == pytest.approx(expected, rel=1e-15, abs=0)
    got = slip_ratio(np.array([Vx]), np.array([omega]), R_)
    np.testing.assert_allclose(got, [expected], rtol=1e-15, atol=0)


@settings(max_examples=300, deadline=None)
@given(Vx=speed, omega=speed, R_=radius)
def test_slip_ratio_bounded_by_one_when_wheel_turns_the_right_way(Vx, omega, R_):
    """Same signs (or a zero): |Vx - omega R| <= max(|Vx|, |omega R|), so |sx| <= 1."""
    if (Vx >= 0 and omega >= 0) or (Vx <= 0 and omega <= 0):
        assert abs(slip_ratio(Vx, omega, R_)) <= 1.0
    else:  # opposite signs: sx = 1 + |omega R| / |Vx| in magnitude, at least 1
        assert abs(slip_ratio(Vx, omega, R_)) >= 1.0


@settings(max_examples=300, deadline=None)
@given(Vx=speed, omega=speed, R_=radius)
def test_slip_ratio_is_odd(Vx, omega, R_):
    """Reversing car and wheel together reverses the slip: sx(-Vx, -omega) = -sx(Vx, omega)."""
    assert slip_ratio(-Vx, -omega, R_) == -slip_ratio(Vx, omega, R_)


@settings(max_examples=300, deadline=None)
@given(Vx=speed, omega=speed, R_=radius)
def test_slip_ratio_zero_exactly_when_rolling(Vx, omega, R_):
    """sx = 0 if and only if Vx == omega R (the wheel rolls without slipping)."""
    assert (slip_ratio(Vx, omega, R_) == 0) == (Vx == omega * R_)


# ----------------------------------------------------------------------------- magic formula
def test_magic_formula_equals_pacejka_expression():
    """fx = -D sin(C atan(B sx)) for a range of slips, scalar and array."""
    sx = np.linspace(-20.0, 20.0, 81)
    expected = [-D * math.sin(C * math.atan(B * s)) for s in sx]
    np.testing.assert_allclose(magic_formula(sx, B, C, D), expected, rtol=1e-14, atol=1e-12)
    assert magic_formula(0.5, B, C, D) == pytest.approx(-D * math.sin(C * math.atan(B * 0.5)))


def test_magic_formula_is_odd_and_zero_at_zero_slip():
    """Braking and driving slip of equal size give opposite forces; no slip, no force."""
    sx = np.linspace(0.0, 50.0, 101)
    np.testing.assert_allclose(magic_formula(-sx, B, C, D), -magic_formula(sx, B, C, D),
                               rtol=1e-15, atol=0)
    assert magic_formula(0.0, B, C, D) == 0.0


def test_magic_formula_is_bounded_by_D():
    """|sin| <= 1, so |fx| <= D for every slip, however large."""
    sx = np.concatenate([np.linspace(-1e3, 1e3, 2001), [-1e300, 1e300]])
    assert np.all(np.abs(magic_formula(sx, B, C, D)) <= D)


def test_magic_formula_peak_is_minus_D():
    """At B sx = tan(pi / (2 C)) the argument of sin is pi/2 and fx = -D (C = 1.5: sx = sqrt3/B)."""
    sx_peak = math.tan(math.pi / (2 * C)) / B  # tan(pi/3) = sqrt(3)
    assert sx_peak == pytest.approx(math.sqrt(3) / 0.18, rel=1e-14)
    assert magic_formula(sx_peak, B, C, D) == pytest.approx(-D, rel=1e-14)
    assert magic_formula(-sx_peak, B, C, D) == pytest.approx(D, rel=1e-14)


def test_handout_tyre_stays_far_below_peak_for_slip_ratios():
    """|sx| <= 1: |fx| <= D sin(C B) <= D C B = 810 N (atan x <= x, sin u <= u), 27 % of D."""
    sx = np.linspace(-1.0, 1.0, 201)
    assert np.max(np.abs(magic_formula(sx, B, C, D))) <= D * C * B


# ----------------------------------------------------------------------------- braking
def test_brake_to_stop_time_matches_momentum_invariant():
    """t_stop = Vx0 (m R + J/R) / |T| = (100/3.6)(300*0.3 + 1/0.3)/300 = 700/81 s."""
    expected = (100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 300
    assert expected == pytest.approx(700 / 81, rel=1e-15)
    result = brake_to_stop()
    assert result.t_stop == pytest.approx(700 / 81, rel=1e-6)


def test_brake_to_stop_accurate_time_matches_invariant_to_1e9():
    """With accurate=True the stop time matches 700/81 s to 1e-9."""
    assert brake_to_stop(accurate=True).t_stop == pytest.approx(700 / 81, rel=1e-9)


@pytest.mark.parametrize("accurate", [False, True])
def test_brake_to_stop_ends_at_standstill(accurate):
    """The trajectory ends where Vx reaches 0 and the car moves forward until then."""
    result = brake_to_stop(accurate=accurate)
    Vx = result.Z[:, 1]
    assert abs(Vx[-1]) <= 1e-9
    assert np.all(Vx[:-1] > 0)
    assert result.t[-1] == result.t_stop
    assert result.Z[-1, 0] == result.x_stop
    assert np.all(np.diff(result.Z[:, 0]) >= 0)  # distance never decreases


@pytest.mark.parametrize(("accurate", "tol"), [(False, 1e-3), (True, 1e-8)])
def test_brake_to_stop_wheel_stops_with_car(accurate, tol):
    """Car and wheel come to rest together: omega_stop ~ 0 (J omega_stop = P0 + T t_stop)."""
    result = brake_to_stop(accurate=accurate)
    assert abs(result.omega_stop) <= tol
    assert result.omega_stop == result.Z[-1, 2]


def test_brake_to_stop_wheel_runs_backwards_before_stop():
    """|T|/R = 1000 N > 810 N the tyre can give rolling forwards, so omega goes negative early."""
    result = brake_to_stop()
    omega = result.Z[:, 2]
    # While omega >= 0 and Vx > 0, |sx| <= 1 and |fx| <= 810 N, so
    # J omega' = T - R fx <= -300 + 0.3 * 810 = -57: omega (from V0/R = 92.6) hits 0 by 1.63 s.
    t_reverse_latest = (V0_HANDOUT / R) / (300 - R * D * C * B)
    assert np.min(omega) < 0
    first_negative = result.t[np.argmax(omega < 0)]
    assert first_negative <= t_reverse_latest


@pytest.mark.parametrize("accurate", [False, True])
def test_brake_to_stop_obeys_momentum_invariant_along_trajectory(accurate):
    """m R Vx + J omega = P0 + T t at every output point, whatever the tyre does."""
    result = brake_to_stop(accurate=accurate)
    T = -300.0
    P0 = m * R * V0_HANDOUT + J * V0_HANDOUT / R
    P = m * R * result.Z[:, 1] + J * result.Z[:, 2]
    np.testing.assert_allclose(P, P0 + T * result.t, rtol=0, atol=1e-9 * P0)


@pytest.mark.parametrize(("accurate", "rtol"), [(False, 1e-4), (True, 1e-6)])
def test_brake_to_stop_distance_matches_dop853_reference(accurate, rtol):
    """x_stop equals an independent DOP853 integration of the handout's EOM."""
    t_ref, x_ref, _ = reference_stop(-300.0, V0_HANDOUT)
    assert t_ref == pytest.approx(700 / 81, rel=1e-10)  # the reference obeys the invariant
    result = brake_to_stop(accurate=accurate)
    assert result.x_stop == pytest.approx(x_ref, rel=rtol)
    assert result.t_stop == pytest.approx(t_ref, rel=rtol)


@pytest.mark.parametrize(("T", "V0"), [(-300.0, 5.0), (-200.0, 20.0), (-243.0, 40.0),
                                       (-550.0, 10.0), (-650.0, 50.0)])
def test_brake_to_stop_time_matches_invariant_for_moderate_torques(T, V0):
    """|T| below ~690 N*m (the tyre can balance it): car and wheel stop together at P0/|T|."""
    result = brake_to_stop(T=T, V0=V0)
    assert result.t_stop == pytest.approx(stop_together_time(T, V0), rel=1e-6)


def test_brake_to_stop_light_brake_stops():
    """A light brake (T = -50 N*m from 1 m/s) stops car and wheel together at 1.8667 s."""
    result = brake_to_stop(T=-50.0, V0=1.0)
    assert result.t_stop == pytest.approx(stop_together_time(-50.0, 1.0), rel=1e-6)
    # |T|/R = 167 N < 810 N: the tyre holds and the wheel never reverses (up to solver noise
    # of a few atol = 1e-6 in the stiff last moments)
    assert np.all(result.Z[:, 2] > -1e-4)


def test_brake_to_stop_hard_brake_stops_at_reference_time():
    """T = -2000 N*m spins the wheel backwards; the car still stops (DOP853 reference)."""
    t_ref, x_ref, _ = reference_stop(-2000.0, 40.0)
    result = brake_to_stop(T=-2000.0, V0=40.0)
    assert result.t_stop == pytest.approx(t_ref, rel=1e-3)
    assert result.x_stop == pytest.approx(x_ref, rel=1e-3)


@pytest.mark.parametrize(("accurate", "rtol"), [(False, 1e-3), (True, 1e-6)])
def test_hard_brake_stops_later_than_stop_together_time(accurate, rtol):
    """T = -2000 N*m > R*D: the wheel still spins backwards when the car stops."""
    T, V0 = -2000.0, 1.0
    t_ref, x_ref, omega_ref = reference_stop(T, V0)
    result = brake_to_stop(T=T, V0=V0, accurate=accurate)
    assert result.t_stop == pytest.approx(t_ref, rel=rtol)
    assert result.x_stop == pytest.approx(x_ref, rel=rtol)
    assert result.omega_stop == pytest.approx(omega_ref, rel=rtol)
    assert result.omega_stop < -10.0  # nowhere near rest
    # the exact invariant still holds: J omega_stop = P0 + T t_stop
    P0 = m * R * V0 + J * V0 / R
    assert J * result.omega_stop == pytest.approx(P0 + T * result.t_stop, rel=1e-9)
    assert result.t_stop > 2 * stop_together_time(T, V0)


@settings(max_examples=15, deadline=None)
@example(T=-50.0, V0=1.0)
@example(T=-600.0, V0=50.0)
# where the default tolerance is least accurate (found by Hypothesis: 5e-5 and 3.8e-6)
@example(T=-600.0, V0=49.0)
@example(T=-587.3185923244032, V0=1.1802455190367356)
@example(T=-600.0, V0=34.07)  # ode45 rang here at default tolerance: 0.7 % early
@given(T=st.floats(-600.0, -50.0), V0=st.floats(1.0, 50.0))
def test_brake_to_stop_time_matches_invariant_for_random_torques(T, V0):
    """For |T| <= 600 N*m (within tyre capacity) t_stop = V0 (m R + J/R) / |T|: to 1e-9
    with accurate=True, and to the solver's tolerance (as documented) by default; at
    default tolerance the worst seen is 5e-5."""
    exact = stop_together_time(T, V0)
    assert brake_to_stop(T=T, V0=V0, accurate=True).t_stop == pytest.approx(exact, rel=1e-9)
    assert brake_to_stop(T=T, V0=V0).t_stop == pytest.approx(exact, rel=1e-4)


@settings(max_examples=15, deadline=None)
@example(T=-2000.0, V0=50.0)
@given(T=st.floats(-2000.0, -50.0), V0=st.floats(1.0, 50.0))
def test_brake_to_stop_never_raises_and_obeys_exact_invariant(T, V0):
    """Any brake torque stops the car, and J omega_stop = P0 + T t_stop exactly."""
    result = brake_to_stop(T=T, V0=V0)
    P0 = m * R * V0 + J * V0 / R
    assert abs(result.Z[-1, 1]) <= 1e-9
    assert J * result.omega_stop == pytest.approx(P0 + T * result.t_stop, rel=1e-9, abs=1e-9 * P0)


def test_brake_to_stop_rejects_positive_torque():
    """T = +300 N*m drives the car: it never stops, so the sign is refused."""
    with pytest.raises(ValueError, match=r"T must be a brake torque < 0"):
        brake_to_stop(T=300)


# ----------------------------------------------------------------------------- accelerating
def reference_accelerate(T=500.0, t_end=10.0):
    sol = solve_ivp(reference_rhs(T), [0.0, t_end], [0.0, 0.0, 0.0], method="DOP853",
                    rtol=1e-12, atol=1e-12)
    assert sol.status == 0
    return sol.y[:, -1]


@pytest.mark.parametrize(("accurate", "rtol"), [(False, 1e-3), (True, 1e-8)])
def test_accelerate_matches_dop853_reference(accurate, rtol):
    """Task 3.1 (T = 500 N*m, 10 s from rest): distance and speed match DOP853."""
    x_ref, Vx_ref, omega_ref = reference_accelerate()
    result = accelerate(accurate=accurate)
    assert result.t_end == 10.0
    assert result.x_end == pytest.approx(x_ref, rel=rtol)
    assert result.Vx_end == pytest.approx(Vx_ref, rel=rtol)
    assert result.omega_end == pytest.approx(omega_ref, rel=rtol)


def test_accelerate_wheel_spins_up():
    """T/R = 1667 N > 810 N: the wheel spins faster than it rolls (negative slip) without bound."""
    result = accelerate()
    assert result.omega_end * R > result.Vx_end
    assert slip_ratio(result.Vx_end, result.omega_end, R) < 0
    # |fx| <= 810 N (|sx| <= 1), so J omega' >= 500 - 0.3 * 810 = 257 and m Vx' <= 810:
    assert result.omega_end >= (500 - R * D * C * B) * 10.0 / J
    assert result.Vx_end <= D * C * B * 10.0 / m


def test_accelerate_obeys_momentum_invariant():
    """From rest m R Vx + J omega = T t along the whole trajectory."""
    result = accelerate()
    P = m * R * result.Z[:, 1] + J * result.Z[:, 2]
    np.testing.assert_allclose(P, 500.0 * result.t, rtol=1e-12, atol=1e-9)


# ----------------------------------------------------------------------------- handout_stop
def test_handout_stop_returns_exact_zero_sample():
    """A sample with Vx == 0 exactly is the stop itself."""
    t = [0.0, 1.0, 2.0, 3.0]
    x = [0.0, 5.0, 7.0, 6.5]
    Vx = [6.0, 3.0, 0.0, -1.0]
    assert handout_stop(t, x, Vx) == (2.0, 7.0)


def test_handout_stop_takes_midpoint_of_bracket_around_first_negative():
    """No exact zero: the midpoint of the samples either side of the first Vx < 0."""
    t = [0.0, 1.0, 2.0, 3.0, 4.0]
    x = [0.0, 5.0, 8.0, 9.0, 8.0]
    Vx = [6.0, 4.0, 1.0, -0.5, -2.0]
    assert handout_stop(t, x, Vx) == ((2.0 + 3.0) / 2, (8.0 + 9.0) / 2)


def test_handout_stop_prefers_exact_zero_over_later_negative():
    """The handout checks find(Vx == 0) first, even if a negative sample comes later."""
    t = [0.0, 1.0, 2.0, 3.0]
    Vx = [2.0, -1.0, 0.0, 1.0]
    assert handout_stop(t, [0.0, 1.0, 2.0, 3.0], Vx) == (2.0, 2.0)


def test_handout_stop_refuses_a_car_that_never_stops():
    """Vx > 0 throughout: there is no stop to find."""
    with pytest.raises(ValueError, match="does not stop"):
        handout_stop([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], [3.0, 2.0, 1.0])


@pytest.mark.parametrize(("name", "value"), [("J", 1e-4), ("B", 100.0), ("D", 1e5), ("m", 1e4),
                                           ("T", -1.0)])
def test_brake_to_stop_stiff_wheels_finish_with_lsoda_and_obey_the_invariant(name, value):
    """Issue 9's stalls (each once took seconds and up to 148k points): the stiff stretch is
    finished by LSODA, and J omega_stop = P0 + T t_stop still holds exactly."""
    p = {"T": -300.0, "V0": V0_HANDOUT, "m": m, "J": J, "R": R, "B": B, "C": C, "D": D,
         name: value}
    result = brake_to_stop(**p)
    assert "LSODA" in result.method
    assert abs(result.Z[-1, 1]) <= 1e-9
    P0 = p["m"] * p["R"] * p["V0"] + p["J"] * p["V0"] / p["R"]
    assert p["J"] * result.omega_stop == pytest.approx(P0 + p["T"] * result.t_stop, rel=1e-9,
                                                       abs=1e-9 * P0)
    assert result.t_stop >= P0 / abs(p["T"]) * (1 - 1e-9)  # the brake's bound
    assert result.t.size < 5000  # a few hundred points, not 148k
