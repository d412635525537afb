"""Braking beyond the handout: friction brakes that lock, ABS, slip in percent, the curvature E.

References: physics that holds whatever the code does (the momentum invariant
d/dt (m R Vx + J omega) = T while the wheel rolls; |fx| <= D, so no stop beats
V0^2 / (2 D / m); a locked wheel has sx = 1 and a constant force), the Magic
Formula and the handout's slip chain written out here, and independent
solve_ivp(DOP853, rtol = 1e-12) integrations of equations written here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from handout_code import handout_slip
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from vdlab.sessions.tyre import tyre
from vdlab.sessions.tyre.tyre import (
    ABS,
    BRAKING,
    accelerate,
    brake_to_stop,
    magic_formula,
    peak_slip,
    tyre_forces_eom,
)

P = BRAKING.defaults()
m, J, R, B, C, D = P["m"], P["J"], P["R"], P["B"], P["C"], P["D"]
V0 = P["V0"]
SCALE = {"ratio": 1.0, "percent": 100.0}
BRAKES = ["torque", "friction", "abs"]


def pacejka(sx, B=B, C=C, D=D, E=0.0, scale=1.0):
    """Pacejka's Magic Formula with the handout's sign, written out here."""
    x = B * scale * sx
    return -D * math.sin(C * math.atan(x - E * (x - math.atan(x))))


def ideal_distance(V0=V0, m=m, D=D):
    """No tyre gives more than D: the car decelerates at most at D/m."""
    return V0**2 / (2 * D / m)


def rolling_until_lock(T, V0, slip="ratio", rtol=1e-12):
    """DOP853 of the handout's equations with torque T until omega = 0: (t_lock, z_lock)."""
    scale = SCALE[slip]

    def rhs(t, z):
        fx = pacejka(handout_slip(z[1], z[2], R), scale=scale)
        return [z[1], fx / m, T / J - R * fx / J]

    locks = lambda t, z: z[2]  # noqa: E731
    locks.terminal, locks.direction = True, -1
    sol = solve_ivp(rhs, [0.0, 100.0], [0.0, V0, V0 / R], method="DOP853", rtol=rtol,
                    atol=1e-12, events=locks)
    assert sol.status == 1
    return sol.t[-1], sol.y[:, -1]


# ----------------------------------------------------------------------------- Magic Formula
@pytest.mark.parametrize("E", [-2.0, -0.5, 0.0, 0.3, 1.0])
@pytest.mark.parametrize("slip", ["ratio", "percent"])
def test_magic_formula_with_curvature_and_percent_equals_pacejka(E, slip):
    sx = np.linspace(-1.0, 1.0, 41)
    expected = [pacejka(s, E=E, scale=SCALE[slip]) for s in sx]
    np.testing.assert_allclose(magic_formula(sx, B, C, D, E, slip=slip), expected, rtol=1e-13,
                               atol=1e-9)
    assert magic_formula(0.3, B, C, D, E, slip=slip) == pytest.approx(
        pacejka(0.3, E=E, scale=SCALE[slip]), rel=1e-14)


def test_magic_formula_default_is_the_handout():
    assert magic_formula(0.5, B, C, D) == -D * math.sin(C * math.atan(B * 0.5))


@pytest.mark.parametrize(("B_", "C_", "E_", "slip"), [
    (B, C, 0.0, "ratio"), (B, C, 0.0, "percent"), (10.0, 1.65, 0.0, "ratio"),
    (0.1, 1.9, -1.5, "percent"), (0.3, 1.3, 0.8, "percent"), (12.0, 1.2, 0.9, "ratio")])
def test_peak_slip_gives_the_peak_force(B_, C_, E_, slip):
    """At the peak slip the force is -D, and a little either side it is smaller."""
    s = peak_slip(B_, C_, E_, slip=slip)
    f = lambda sx: pacejka(sx, B_, C_, D, E_, SCALE[slip])  # noqa: E731
    assert f(s) == pytest.approx(-D, rel=1e-12)
    assert abs(f(0.99 * s)) < D and abs(f(1.01 * s)) < D


def test_peak_slip_of_the_handout_tyre():
    """tan(pi / 3) / 0.18 = 9.62 as a ratio, 9.62 % in percent (issue 10's numbers)."""
    assert peak_slip(B, C) == pytest.approx(math.sqrt(3) / 0.18, rel=1e-14)
    assert peak_slip(B, C, slip="percent") == pytest.approx(math.sqrt(3) / 18, rel=1e-14)
    assert peak_slip(B, 0.9) == math.inf  # C <= 1: the force rises for ever
    # E = 1 caps the inner argument at atan(B s) < pi/2, short of tan(pi/2.4) = 3.7
    assert peak_slip(12.0, 1.2, 1.0) == math.inf


def test_tyre_forces_eom_in_percent():
    z = [0.0, 20.0, 60.0]  # Vx = 20, omega R = 18: sx = 0.1
    fx = pacejka(0.1, scale=100.0)
    got = tyre_forces_eom(0.0, z, m, J, R, B, C, D, -300.0, slip="percent")
    np.testing.assert_allclose(got, [20.0, fx / m, -300.0 / J - R * fx / J], rtol=1e-13)


def test_the_handout_check_call_still_works_with_C_4():
    """The equations take any C > 0 (the check call has C = 4); only the solves keep C <= 1.95."""
    assert tyre_forces_eom(10, [1, 2, 3], 100, 1, 2, 3, 4, 5, 400).shape == (3,)


@pytest.mark.parametrize("call", [
    lambda: brake_to_stop(C=2.5), lambda: accelerate(B=20, C=2.5),
    lambda: brake_to_stop(C=2.0, brake="friction")])
def test_shape_factor_at_2_or_more_is_refused_with_the_reason(call):
    """C >= 2: the force at large slip vanishes or changes sign (issue 9: it never stopped)."""
    with pytest.raises(ValueError, match=r"^C must be .*got C = .*changes sign"):
        call()


def test_curvature_above_1_is_refused_with_the_reason():
    with pytest.raises(ValueError, match=r"^E must be .*got E = 1.5.*change sign"):
        magic_formula(0.1, B, C, D, 1.5)


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"slip": "%"}, "slip"), ({"brake": "disc"}, "brake"), ({"abs_slip": 0.1}, "abs_slip"),
    ({"brake": "abs", "abs_slip": 1.5}, "abs_slip"), ({"brake": "abs", "abs_tau": 0.0}, "abs_tau"),
    ({"slip": "percent", "B": 5.0}, "B")])
def test_bad_brake_options_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        brake_to_stop(**kwargs)


# ----------------------------------------------------------------------------- friction brake
@pytest.mark.parametrize(("T", "slip"), [(-300.0, "ratio"), (-1500.0, "ratio"),
                                          (-1500.0, "percent")])
def test_friction_brake_locks_where_an_independent_solve_says(T, slip):
    """Rolling phase by DOP853 (to omega = 0), then the exact skid at |fx(sx=1)|/m."""
    t_lock, (x_l, V_l, _) = rolling_until_lock(T, V0, slip)
    a = abs(pacejka(1.0, scale=SCALE[slip])) / m
    result = brake_to_stop(T=T, brake="friction", slip=slip, accurate=True)
    assert result.t_lock == pytest.approx(t_lock, rel=1e-8)
    assert result.t_stop == pytest.approx(t_lock + V_l / a, rel=1e-8)
    assert result.x_stop == pytest.approx(x_l + V_l**2 / (2 * a), rel=1e-8)
    assert result.Z[-1, 1] == 0.0 and result.omega_stop == 0.0


def test_locked_wheel_decelerates_at_exactly_the_locked_tyre_force():
    """Issue 10: ratio slip, T = -300 N*m: after t_lock, Vx falls at D sin(C atan B) / m."""
    result = brake_to_stop(brake="friction")
    locked = result.t >= result.t_lock
    assert locked.sum() > 10
    slope = np.diff(result.Z[locked, 1]) / np.diff(result.t[locked])
    np.testing.assert_allclose(slope, -D * math.sin(C * math.atan(B)) / m, rtol=1e-9)
    assert np.all(result.Z[locked, 2] == 0.0)
    # the brake holds exactly the tyre's torque, which is less than it could give
    np.testing.assert_allclose(result.torque[locked], -R * D * math.sin(C * math.atan(B)))
    assert np.all(np.abs(result.torque[locked]) <= 300.0)
    assert np.all(result.torque[~locked] == -300.0)


def test_friction_brake_takes_longer_than_the_handout_brake():
    """Issue 10: the handout's torque stops at 700/81 s and ~125 m; a locked wheel ~10.5-11 s."""
    handout = brake_to_stop()
    locked = brake_to_stop(brake="friction")
    assert handout.t_stop == pytest.approx(700 / 81, rel=1e-6)
    assert 10.5 <= locked.t_stop <= 11.0 and 140.0 <= locked.x_stop <= 160.0
    assert handout.t_lock is None and handout.brake == "torque"


def test_friction_brake_the_tyre_can_hold_stops_wheel_and_car_together():
    """Percent slip, T = -300 N*m: the wheel never locks, and the invariant gives 700/81 s."""
    result = brake_to_stop(brake="friction", slip="percent")
    assert result.t_lock is None
    assert result.t_stop == pytest.approx(700 / 81, rel=1e-6)
    assert abs(result.omega_stop) <= 1e-4 and abs(result.Z[-1, 1]) <= 1e-9  # to atol
    P0 = m * R * V0 + J * V0 / R
    assert J * result.omega_stop == pytest.approx(P0 - 300.0 * result.t_stop, abs=1e-9 * P0)


# ----------------------------------------------------------------------------- ABS
def test_abs_in_percent_stops_close_to_the_ideal_and_well_before_a_locked_wheel():
    """Issue 10: T = -1500 N*m, percent: ABS within 15 % of V0^2/(2 D/m), clearly < locked."""
    ideal = ideal_distance()
    abs_stop = brake_to_stop(T=-1500.0, brake="abs", slip="percent")
    locked = brake_to_stop(T=-1500.0, brake="friction", slip="percent")
    assert ideal <= abs_stop.x_stop <= 1.15 * ideal
    assert abs_stop.x_stop < 0.85 * locked.x_stop
    # the locked wheel itself is beaten by the slip law: a skid from V0 at |fx(1)|/m
    assert locked.x_stop > 0.95 * V0**2 / (2 * abs(pacejka(1.0, scale=100.0)) / m)


def test_abs_holds_the_peak_slip_and_decelerates_at_D_over_m():
    """While ABS holds sx at the peak (tan(pi/3)/18), the car decelerates at D/m."""
    result = brake_to_stop(T=-1500.0, brake="abs", slip="percent", accurate=True)
    sx = tyre.slip_ratio(result.Z[:, 1], result.Z[:, 2], R)
    target = math.sqrt(3) / 18
    held = (result.t > 0.5) & (result.Z[:, 1] > ABS["abs_speed"].default + 1.0)
    assert held.sum() > 10
    np.testing.assert_allclose(sx[held], target, rtol=1e-4)
    slope = np.diff(result.Z[held, 1]) / np.diff(result.t[held])
    np.testing.assert_allclose(slope, -D / m, rtol=1e-6)
    assert np.all((result.torque <= 0) & (result.torque >= -1500.0))


def test_abs_target_and_hand_over_speed_are_the_callers():
    result = brake_to_stop(T=-1500.0, brake="abs", slip="percent", abs_slip=0.2, abs_speed=5.0)
    sx = tyre.slip_ratio(result.Z[:, 1], result.Z[:, 2], R)
    held = (result.t > 0.5) & (result.Z[:, 1] > 6.0)
    np.testing.assert_allclose(sx[held], 0.2, rtol=1e-2)
    # below 5 m/s the plain brake locks the wheel (|T| = 1500 > R |fx(1)| = 687 N*m)
    lock_speed = result.Z[result.t == result.t_lock, 1][0]
    assert 4.0 < lock_speed < 5.0


def test_abs_with_slip_as_a_ratio_locks_the_wheel():
    """Ratio units put the peak at sx = 9.6 > 1: the best a brake can do is lock (sx = 1)."""
    locked = brake_to_stop(T=-1500.0, brake="friction")
    abs_stop = brake_to_stop(T=-1500.0, brake="abs")
    assert abs_stop.x_stop == locked.x_stop


# ----------------------------------------------------------------------------- all brakes
@settings(max_examples=12, deadline=None)
@given(T=st.floats(-1500.0, -50.0), V0_=st.floats(2.0, 55.0),
       brake=st.sampled_from(BRAKES), slip=st.sampled_from(["ratio", "percent"]))
def test_no_brake_beats_the_tyre_and_only_torque_turns_the_wheel_backwards(T, V0_, brake, slip):
    result = brake_to_stop(T=T, V0=V0_, brake=brake, slip=slip)
    assert result.x_stop >= ideal_distance(V0_) * (1 - 1e-3)
    assert result.t_stop >= V0_ / (D / m) * (1 - 1e-3)
    if brake != "torque":
        assert np.all(result.Z[:, 2] >= 0.0)
        assert np.all(np.abs(result.torque) <= abs(T))
    assert abs(result.Z[-1, 1]) <= 1e-9
    assert np.all(np.diff(result.t) > 0)


def test_the_handout_torque_does_turn_the_wheel_backwards():
    for slip in ["ratio", "percent"]:
        assert brake_to_stop(T=-1500.0, slip=slip).Z[:, 2].min() < -100.0


def test_default_is_the_handout_answer():
    """The defaults are the handout's Task 3.2: 700/81 s by the momentum invariant."""
    assert brake_to_stop().t_stop == pytest.approx(700 / 81, rel=1e-6)
    assert brake_to_stop(brake="torque", slip="ratio").x_stop == brake_to_stop().x_stop


@pytest.mark.parametrize("slip", ["ratio", "percent"])
def test_accelerate_in_percent_matches_dop853(slip):
    """T = 500 N*m from rest: in percent the tyre holds it (T/R = 1667 N < D), no wheelspin."""
    scale = SCALE[slip]

    def rhs(t, z):
        fx = pacejka(handout_slip(z[1], z[2], R), scale=scale)
        return [z[1], fx / m, 500.0 / J - R * fx / J]

    ref = solve_ivp(rhs, [0.0, 10.0], [0.0, 0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-12)
    result = accelerate(slip=slip, accurate=True)
    np.testing.assert_allclose(result.Z[-1], ref.y[:, -1], rtol=1e-6)
    if slip == "percent":
        assert abs(tyre.slip_ratio(result.Vx_end, result.omega_end, R)) < 0.05


# ----------------------------------------------------------------------------- issue 9
def test_a_tiny_start_speed_gets_a_clear_error():
    with pytest.raises(ValueError, match=r"V0 must be at least .*got V0 = 1e-300"):
        brake_to_stop(V0=1e-300)


def test_a_slow_start_stays_consistent():
    """V0 = 1 mm/s: the car never goes faster than V0, so x_stop <= V0 t_stop."""
    for brake in BRAKES:
        result = brake_to_stop(V0=1e-3, brake=brake)
        assert 0 < result.x_stop <= 1e-3 * result.t_stop


@pytest.mark.parametrize(("call", "name"), [
    (lambda: brake_to_stop(T=-1e-300), "T"), (lambda: brake_to_stop(V0=1e300), "V0"),
    (lambda: accelerate(t_end=1e300), "t_end"), (lambda: brake_to_stop(D=0.0), "D"),
    (lambda: brake_to_stop(m=1e5), "m"), (lambda: brake_to_stop(J=1e-300), "J")])
def test_parameters_that_would_overflow_are_named_not_z(call, name):
    with pytest.raises(ValueError, match=rf"\b{name} = ") as info:
        call()
    assert "z =" not in str(info.value)


def test_a_brake_that_cannot_stop_within_the_longest_stop_says_so():
    """A feeble tyre (C = 0.1, B = 0.001) and a friction brake: still moving after an hour."""
    with pytest.raises(ValueError, match=r"too weak"):
        brake_to_stop(B=1e-3, C=0.1, brake="friction", V0=50.0, m=1e4)


def test_abs_table_is_consistent():
    for p in ABS.values():
        assert p.check(p.default) == p.default
        low, high, _ = p.slider
        assert p.check(low) == low and p.check(high) == high
    assert ABS["abs_slip"].default == pytest.approx(math.sqrt(3) / 18, rel=1e-14)
