"""Session 2 physics: the one- and two-mass quarter cars and their roads.

Both models are linear with gravity as a constant input, and both handout roads
are outputs of linear systems too (the sine road solves y'' = -pi^2 y, the step
road is constant on each side of t = 2 s). So each case is an autonomous linear
system s' = M s whose exact solution is expm(M t) s0. M is built below from the
DIGEST's equations, independently of vdlab.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.linalg import expm

from vdlab import (
    body_acceleration,
    ode45,
    quarter_1mass_eom,
    quarter_2mass_eom,
    sine_road,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
    step_road,
    suspension_travel_1mass,
    suspension_travel_2mass,
)
from vdlab.sessions.quarter_car.quarter_car import ImpulseDroppedWarning

TIGHT = {"rtol": 1e-10, "atol": 1e-12}

# Handout parameters
ONE = {"g": 9.8, "m": 440.0, "K": 22000.0, "c": 2800.0}  # Task 2.1
TWO = {"g": 9.81, "mu": 40.0, "ms": 400.0, "K": 22000.0, "kt": 190000.0, "c": 2800.0}  # Task 2.2
H, T_STEP = 0.15, 2.0  # the step road


# ----------------------------------------------------------------------------- references
# Road states appended to the model's: "sine" adds [y, ydot] with y'' = -pi^2 y
# (y = 0.1 sin(pi t)); "step" adds [y] with y' = 0 (ydot = 0 off the step; the
# step itself is applied as a jump of y, with or without the damper's kick).
# The last state is g, constant.


def one_mass_matrix(m, K, c, road):
    """s = [x, xdot, y, (ydot,) g] for m x'' = -m g - K (x - y) - c (x' - y')."""
    n = 5 if road == "sine" else 4
    M = np.zeros((n, n))
    M[0, 1] = 1.0
    M[1, 0], M[1, 1], M[1, 2], M[1, n - 1] = -K / m, -c / m, K / m, -1.0
    if road == "sine":
        M[1, 3] = c / m
        M[2, 3] = 1.0
        M[3, 2] = -(math.pi**2)
    return M


def two_mass_matrix(mu, ms, K, kt, c, road):
    """s = [xs, xsdot, xu, xudot, y, (ydot,) g]; only y reaches the tyre (no tyre damper)."""
    n = 7 if road == "sine" else 6
    M = np.zeros((n, n))
    M[0, 1] = 1.0
    # ms xs'' = -ms g - K (xs - xu) - c (xs' - xu')
    M[1, 0], M[1, 1], M[1, 2], M[1, 3], M[1, n - 1] = -K / ms, -c / ms, K / ms, c / ms, -1.0
    M[2, 3] = 1.0
    # mu xu'' = -mu g - kt (xu - y) + K (xs - xu) + c (xs' - xu')
    M[3, 0], M[3, 1] = K / mu, c / mu
    M[3, 2], M[3, 3] = -(kt + K) / mu, -c / mu
    M[3, 4], M[3, n - 1] = kt / mu, -1.0
    if road == "sine":
        M[4, 5] = 1.0
        M[5, 4] = -(math.pi**2)
    return M


def flow(M, s0, times):
    """Exact solution expm(M t) s0 at each time (one row per time), via M's eigenvectors."""
    times = np.asarray(times, dtype=float)
    lam, V = np.linalg.eig(M)
    assert np.linalg.cond(V) < 1e4  # diagonalisable, well enough conditioned for 1e-12
    c = np.linalg.solve(V, s0)
    out = (np.exp(np.outer(times, lam)) * c) @ V.T
    assert np.max(np.abs(out.imag)) < 1e-12
    out = out.real
    # self-check of the reference against scipy's expm at the last time
    np.testing.assert_allclose(out[-1], expm(M * times[-1]) @ s0, rtol=1e-10, atol=1e-12)
    return out


def stepped_flow(M, s0, times, t_step, jump):
    """Exact solution with the state changed by jump(s) at t_step (y steps up, maybe a kick)."""
    times = np.asarray(times, dtype=float)
    s_after = jump(expm(M * t_step) @ s0)
    before = times <= t_step
    out = np.empty((times.size, s0.size))
    out[before] = flow(M, s0, times[before])
    out[~before] = flow(M, s_after, times[~before] - t_step)
    return out


def one_mass_sine_exact(times):
    p = ONE
    M = one_mass_matrix(p["m"], p["K"], p["c"], "sine")
    # x = x' = 0; y(0) = 0.1 sin 0 = 0, y'(0) = 0.1 pi cos 0 = 0.1 pi
    return flow(M, np.array([0.0, 0.0, 0.0, 0.1 * math.pi, p["g"]]), times)


def one_mass_step_exact(times, kick):
    """Ideal step response; kick=True adds the damper impulse (velocity jump c h / m)."""
    p = ONE
    M = one_mass_matrix(p["m"], p["K"], p["c"], "step")

    def jump(s):
        s = s.copy()
        s[2] = H
        if kick:
            s[1] += p["c"] * H / p["m"]
        return s

    return stepped_flow(M, np.array([0.0, 0.0, 0.0, p["g"]]), times, T_STEP, jump)


def two_mass_step_exact(times):
    p = TWO
    M = two_mass_matrix(p["mu"], p["ms"], p["K"], p["kt"], p["c"], "step")

    def jump(s):
        s = s.copy()
        s[4] = H
        return s

    s0 = np.array([0.0, 0.0, 0.0, 0.0, 0.0, p["g"]])
    return stepped_flow(M, s0, times, T_STEP, jump)


def two_mass_sine_exact(times):
    p = TWO
    M = two_mass_matrix(p["mu"], p["ms"], p["K"], p["kt"], p["c"], "sine")
    return flow(M, np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.1 * math.pi, p["g"]]), times)


def one_mass_rhs(road=None):
    p = ONE
    if road is None:
        return lambda t, z: quarter_1mass_eom(t, z, p["g"], p["m"], p["K"], p["c"])
    return lambda t, z: quarter_1mass_eom(t, z, p["g"], p["m"], p["K"], p["c"], road)


def two_mass_rhs(road=None):
    p = TWO
    args = (p["g"], p["mu"], p["ms"], p["K"], p["kt"], p["c"])
    if road is None:
        return lambda t, z: quarter_2mass_eom(t, z, *args)
    return lambda t, z: quarter_2mass_eom(t, z, *args, road)


def flat_road(height=0.0):
    return lambda t: (height, 0.0)


# ----------------------------------------------------------------------------- check calls
def test_handout_check_call_one_mass_on_sine_road():
    """quarter_1mass_eom(10, [1, 2], 9.8, 1, 2, 3): y = 0.1 sin(10 pi) = 0, ydot = 0.1 pi."""
    g, m, K, c = 9.8, 1.0, 2.0, 3.0
    x, xdot = 1.0, 2.0
    y, ydot = 0.0, 0.1 * math.pi * math.cos(10 * math.pi)  # cos(10 pi) = 1
    expected = [xdot, -g - (K / m) * (x - y) - (c / m) * (xdot - ydot)]  # -17.8 + 0.3 pi
    got = quarter_1mass_eom(10, [1, 2], 9.8, 1, 2, 3)
    assert got.shape == (2,)
    np.testing.assert_allclose(got, expected, rtol=1e-13)
    assert got[1] == pytest.approx(-17.8 + 0.3 * math.pi, rel=1e-13)


def test_handout_check_call_two_mass_on_step_road():
    """quarter_2mass_eom(10, [1,2,3,4], 9.8, mu=1, ms=2, K=3, kt=4, c=5) with y(10) = 0.15."""
    # z2' = -9.8 - (3/2)(1 - 3) - (5/2)(2 - 4)                   = -9.8 + 3 + 5       = -1.8
    # z4' = -9.8 - (4/1)(3 - 0.15) + (3/1)(1 - 3) + (5/1)(2 - 4) = -9.8 - 11.4 - 6 - 10 = -37.2
    got = quarter_2mass_eom(10, [1, 2, 3, 4], 9.8, 1, 2, 3, 4, 5)
    assert got.shape == (4,)
    np.testing.assert_allclose(got, [2.0, -1.8, 4.0, -37.2], rtol=1e-13)


def test_two_mass_argument_order_is_mu_before_ms():
    """Swapping mu and ms changes the answer: the handout's order is (g, mu, ms, K, kt, c)."""
    z = [0.1, 0.0, 0.0, 0.0]  # only the suspension spring is stretched
    got = quarter_2mass_eom(0.0, z, 0.0, 1.0, 4.0, 8.0, 1.0, 0.0)  # mu = 1, ms = 4, K = 8
    # xs'' = -(K/ms)(0.1) = -0.2; xu'' = +(K/mu)(0.1) = 0.8
    np.testing.assert_allclose(got, [0.0, -0.2, 0.0, 0.8], rtol=1e-14)


def test_two_mass_road_enters_only_through_tyre_spring():
    """The tyre has no damper: ydot does not appear, y pulls the wheel with kt (xu - y)."""
    road = lambda t: (0.01, 123.0)  # noqa: E731  (huge ydot must be ignored)
    got = quarter_2mass_eom(0.0, [0.0, 0.0, 0.0, 0.0], 0.0, 2.0, 5.0, 1.0, 100.0, 7.0, road)
    # xu'' = -(kt/mu)(0 - 0.01) = 100 * 0.01 / 2 = 0.5
    np.testing.assert_allclose(got, [0.0, 0.0, 0.0, 0.5], rtol=1e-14)


# ----------------------------------------------------------------------------- equilibria
def test_static_equilibrium_one_mass_is_minus_mg_over_K():
    """The spring carries the body: K x = -m g, x = -440 * 9.8 / 22000 = -0.196 m."""
    assert static_equilibrium_1mass(9.8, 440, 22000) == pytest.approx(-440 * 9.8 / 22000, rel=1e-15)
    assert static_equilibrium_1mass(9.8, 440, 22000, y=0.15) == pytest.approx(
        0.15 - 440 * 9.8 / 22000, rel=1e-15
    )


def test_static_equilibrium_two_mass_by_hand():
    """Tyre carries both masses, suspension the body: xu = -(440) g / kt, xs = xu - 400 g / K."""
    xu = -(400 + 40) * 9.81 / 190000
    xs = xu - 400 * 9.81 / 22000
    got = static_equilibrium_2mass(9.81, 40, 400, 22000, 190000)
    assert got == pytest.approx((xs, xu), rel=1e-14)
    got_up = static_equilibrium_2mass(9.81, 40, 400, 22000, 190000, y=0.15)
    assert got_up == pytest.approx((xs + 0.15, xu + 0.15), rel=1e-14)
    # the DIGEST's quoted values
    assert got == pytest.approx((-0.201, -0.023), abs=1e-3)


@pytest.mark.parametrize("y", [0.0, 0.15])
def test_one_mass_eom_vanishes_at_static_equilibrium(y):
    """At x = y - m g / K and rest, the spring balances gravity: zero derivative."""
    p = ONE
    x_eq = y - p["m"] * p["g"] / p["K"]
    dz = quarter_1mass_eom(0.0, [x_eq, 0.0], p["g"], p["m"], p["K"], p["c"], flat_road(y))
    np.testing.assert_allclose(dz, [0.0, 0.0], atol=1e-12)


@pytest.mark.parametrize(("t", "y"), [(1.0, 0.0), (2.0, 0.0), (10.0, 0.15)])
def test_two_mass_eom_vanishes_at_static_equilibrium_on_step_road(t, y):
    """At the equilibrium for the road height at t (0 up to 2 s, 0.15 m after), z' = 0."""
    p = TWO
    xu = y - (p["ms"] + p["mu"]) * p["g"] / p["kt"]
    xs = xu - p["ms"] * p["g"] / p["K"]
    dz = two_mass_rhs()(t, [xs, 0.0, xu, 0.0])
    np.testing.assert_allclose(dz, [0.0, 0.0, 0.0, 0.0], atol=1e-11)


def test_zero_initial_state_is_not_equilibrium():
    """From z0 = 0 gravity drops the body: x'' = -g at the spring's free length."""
    dz = one_mass_rhs(flat_road())(0.0, [0.0, 0.0])
    np.testing.assert_allclose(dz, [0.0, -ONE["g"]], rtol=1e-15)


# ----------------------------------------------------------------------------- vs exact
def test_one_mass_sine_road_matches_exact_linear_solution():
    """Task 2.1 at rtol 1e-10 equals expm of the augmented linear system to ~1e-8 m."""
    sol = ode45(one_mass_rhs(), [0.0, 10.0], [0.0, 0.0], **TIGHT)
    ref = one_mass_sine_exact(sol.t)
    np.testing.assert_allclose(sol.Z[:, 0], ref[:, 0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.Z[:, 1], ref[:, 1], rtol=0, atol=1e-7)


def test_one_mass_sine_road_default_tolerance_within_a_millimetre():
    """At MATLAB's default tolerances the Task 2.1 body position is right to 1 mm."""
    sol = ode45(one_mass_rhs(), [0.0, 10.0], [0.0, 0.0])
    ref = one_mass_sine_exact(sol.t)
    np.testing.assert_allclose(sol.Z[:, 0], ref[:, 0], rtol=0, atol=1e-3)
    np.testing.assert_allclose(sol.Z[:, 1], ref[:, 1], rtol=0, atol=1e-2)


def test_two_mass_step_road_matches_exact_linear_solution():
    """Task 2.2 (breakpoint at the step) equals the exact piecewise expm solution."""
    sol = ode45(two_mass_rhs(), [0.0, 10.0], [0.0] * 4, breakpoints=[T_STEP], **TIGHT)
    ref = two_mass_step_exact(sol.t)
    np.testing.assert_allclose(sol.Z[:, [0, 2]], ref[:, [0, 2]], rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.Z[:, [1, 3]], ref[:, [1, 3]], rtol=0, atol=1e-6)


def test_two_mass_step_road_default_tolerance_within_a_millimetre():
    """At default tolerances the Task 2.2 positions are right to 1 mm."""
    sol = ode45(two_mass_rhs(), [0.0, 10.0], [0.0] * 4, breakpoints=[T_STEP])
    ref = two_mass_step_exact(sol.t)
    np.testing.assert_allclose(sol.Z[:, [0, 2]], ref[:, [0, 2]], rtol=0, atol=1e-3)


def test_two_mass_sine_road_matches_exact_linear_solution():
    """Task 2.3: the two-mass model on the sine road equals the exact linear response."""
    sol = ode45(two_mass_rhs(sine_road()), [0.0, 10.0], [0.0] * 4, **TIGHT)
    ref = two_mass_sine_exact(sol.t)
    np.testing.assert_allclose(sol.Z[:, [0, 2]], ref[:, [0, 2]], rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.Z[:, [1, 3]], ref[:, [1, 3]], rtol=0, atol=1e-6)


def test_two_mass_settles_at_raised_equilibrium_after_step():
    """8 s after the step every mode has decayed: z(10) is the y = 0.15 m equilibrium."""
    p = TWO
    M = two_mass_matrix(p["mu"], p["ms"], p["K"], p["kt"], p["c"], "step")[:4, :4]
    slowest = max(np.linalg.eigvals(M).real)  # < 0: every mode decays at least this fast
    assert math.exp(slowest * 8.0) < 1e-9  # so the 0.2 m transient is below 1e-9 m
    sol = ode45(two_mass_rhs(), [0.0, 10.0], [0.0] * 4, breakpoints=[T_STEP], **TIGHT)
    xu = H - (p["ms"] + p["mu"]) * p["g"] / p["kt"]
    xs = xu - p["ms"] * p["g"] / p["K"]
    np.testing.assert_allclose(sol.Z[-1], [xs, 0.0, xu, 0.0], atol=1e-6)


# ----------------------------------------------------------------------------- Task 2.3 step
def test_one_mass_ideal_step_warns_and_drops_damper_impulse():
    """Ideal step: ydot = 0 is used, a warning says so; the response is that of K y alone."""
    road = step_road()
    with pytest.warns(ImpulseDroppedWarning, match="impulse"):
        sol = ode45(one_mass_rhs(road), [0.0, 10.0], [0.0, 0.0], breakpoints=road.breakpoints,
                    **TIGHT)
    ref = one_mass_step_exact(sol.t, kick=False)
    np.testing.assert_allclose(sol.Z[:, 0], ref[:, 0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(sol.Z[:, 1], ref[:, 1], rtol=0, atol=1e-7)


def test_one_mass_ideal_step_without_damper_does_not_warn():
    """With c = 0 there is no damper impulse to lose, so no ImpulseDroppedWarning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dz = quarter_1mass_eom(3.0, [0.0, 0.0], 9.8, 440.0, 22000.0, 0.0, step_road())
    # x'' = -g + (K/m) * 0.15 = -9.8 + 50 * 0.15 = -2.3
    np.testing.assert_allclose(dz, [0.0, -2.3], rtol=1e-14)


def test_one_mass_smoothed_step_approaches_ideal_impulse_response():
    """A 1 ms ramp delivers the damper kick: x close to the exact (c s + K) step response."""
    road = step_road(rise_time=1e-3)
    t = np.concatenate([np.linspace(0.0, 2.0, 201), np.linspace(2.001, 10.0, 800)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a smoothed step must not warn
        sol = ode45(one_mass_rhs(road), t, [0.0, 0.0], breakpoints=road.breakpoints,
                    rtol=1e-8, atol=1e-10)
    ref = one_mass_step_exact(t, kick=True)
    np.testing.assert_allclose(sol.Z[:, 0], ref[:, 0], rtol=0, atol=1e-2)
    i_before, i_after = 200, 201
    assert t[i_before] == 2.0 and t[i_after] == 2.001
    jump = sol.Z[i_after, 1] - sol.Z[i_before, 1]
    assert jump == pytest.approx(2800 * 0.15 / 440, abs=2e-2)  # c h / m = 0.9545 m/s


# ----------------------------------------------------------------------------- derived outputs
def test_body_acceleration_matches_hand_formula_along_two_mass_solution():
    """body_acceleration = -g - (K/ms)(xs - xu) - (c/ms)(xs' - xu') along a solution."""
    p = TWO
    sol = ode45(two_mass_rhs(), [0.0, 4.0], [0.0] * 4, breakpoints=[T_STEP])
    acc = body_acceleration(sol.t, sol.Z, two_mass_rhs())
    xs, xsd, xu, xud = sol.Z.T
    expected = -p["g"] - p["K"] / p["ms"] * (xs - xu) - p["c"] / p["ms"] * (xsd - xud)
    np.testing.assert_allclose(acc, expected, rtol=1e-12, atol=1e-12)


def test_body_acceleration_is_derivative_of_velocity():
    """The acceleration column equals d/dt of the velocity (np.gradient on a 1 ms grid)."""
    t = np.linspace(0.0, 5.0, 5001)
    sol = ode45(one_mass_rhs(), t, [0.0, 0.0], **TIGHT)
    acc = body_acceleration(t, sol.Z, one_mass_rhs())
    fd = np.gradient(sol.Z[:, 1], t, edge_order=2)
    np.testing.assert_allclose(acc, fd, rtol=0, atol=1e-3)


def test_body_acceleration_reads_minus_g_with_no_spring_or_damper_force():
    """Spring at free length and no relative speed: only gravity acts, a = -g (free fall)."""
    road = lambda t: (0.05, 0.3)  # noqa: E731
    eom = one_mass_rhs(road)
    acc = body_acceleration([0.0, 1.0], [[0.05, 0.3], [0.05, 0.3]], eom)
    np.testing.assert_allclose(acc, [-9.8, -9.8], rtol=1e-15)


def test_body_acceleration_is_zero_at_rest_in_equilibrium():
    """At static equilibrium the body at rest reads zero acceleration."""
    x_eq = -ONE["m"] * ONE["g"] / ONE["K"]
    acc = body_acceleration([0.0, 5.0], [[x_eq, 0.0]] * 2, one_mass_rhs(flat_road()))
    np.testing.assert_allclose(acc, [0.0, 0.0], atol=1e-12)


def test_suspension_travel_two_mass_is_xs_minus_xu():
    """Suspension deflection is xs - xu, column 0 minus column 2."""
    Z = np.array([[0.3, 9.0, 0.1, 7.0], [-0.2, 1.0, 0.05, 2.0]])
    np.testing.assert_allclose(suspension_travel_2mass(Z), [0.3 - 0.1, -0.2 - 0.05], rtol=1e-15)


def test_suspension_travel_two_mass_at_rest_carries_body_weight():
    """At equilibrium K (xs - xu) = -ms g: travel = -400 * 9.81 / 22000 = -0.178 m."""
    p = TWO
    xs, xu = static_equilibrium_2mass(p["g"], p["mu"], p["ms"], p["K"], p["kt"])
    travel = suspension_travel_2mass([[xs, 0.0, xu, 0.0]])
    np.testing.assert_allclose(travel, [-400 * 9.81 / 22000], rtol=1e-12)


def test_suspension_travel_one_mass_is_x_minus_road_height():
    """Spring deflection of the one-mass model is x - y(t), y = 0.1 sin(pi t) by default."""
    t = np.array([0.0, 0.5, 1.25, 3.0])
    Z = np.array([[0.1, 0.0], [0.2, 1.0], [-0.3, 0.0], [0.4, 2.0]])
    y = 0.1 * np.array([0.0, 1.0, -math.sqrt(0.5), 0.0])  # sin 0, sin(pi/2), sin(5pi/4), sin 3pi
    np.testing.assert_allclose(suspension_travel_1mass(t, Z), Z[:, 0] - y, atol=1e-15)
    step_y = np.array([0.0, 0.0, 0.0, 0.15])
    np.testing.assert_allclose(suspension_travel_1mass(t, Z, step_road()), Z[:, 0] - step_y,
                               atol=1e-15)


# ----------------------------------------------------------------------------- roads
def test_sine_road_scalar_values():
    """y = 0.1 sin(pi t), ydot = 0.1 pi cos(pi t): at t = 1/4 both carry sqrt(2)/2."""
    y, ydot = sine_road()(0.25)
    assert y == pytest.approx(0.1 * math.sqrt(2) / 2, rel=1e-15)
    assert ydot == pytest.approx(0.1 * math.pi * math.sqrt(2) / 2, rel=1e-15)
    y, ydot = sine_road()(10)
    assert y == pytest.approx(0.0, abs=1e-14)
    assert ydot == pytest.approx(0.1 * math.pi, rel=1e-15)


def test_sine_road_array_values():
    """The road accepts an array of times and returns arrays of y and ydot."""
    t = np.linspace(0.0, 3.0, 13)
    y, ydot = sine_road()(t)
    np.testing.assert_allclose(y, 0.1 * np.sin(np.pi * t), rtol=1e-15, atol=1e-17)
    np.testing.assert_allclose(ydot, 0.1 * np.pi * np.cos(np.pi * t), rtol=1e-15, atol=1e-17)
    assert sine_road().breakpoints == ()


def test_step_road_is_zero_up_to_and_including_two_seconds():
    """y = 0 for t <= 2 (the handout's `if t <= 2`), 0.15 just after; ydot reported as 0."""
    road = step_road()
    after = float(np.nextafter(2.0, 3.0))
    for t in [0.0, 1.0, 2.0]:
        assert road(t) == (0.0, 0.0)
    for t in [after, 2.5, 10.0]:
        assert road(t) == (0.15, 0.0)
    y, ydot = road(np.array([0.0, 2.0, after, 10.0]))
    np.testing.assert_array_equal(y, [0.0, 0.0, 0.15, 0.15])
    np.testing.assert_array_equal(ydot, [0.0, 0.0, 0.0, 0.0])
    assert road.breakpoints == (2.0,)
    assert road.has_impulse


def test_smoothed_step_road_is_continuous_half_cosine():
    """rise_time = 10 ms: y runs 0 -> 0.15 along a half-cosine, 0.075 half way, no jumps."""
    h, tau = 0.15, 0.01
    road = step_road(rise_time=tau)
    assert road(2.0) == (0.0, 0.0)
    assert road(2.0 + tau)[0] == h
    assert road(2.0 + tau / 2)[0] == pytest.approx(h / 2, rel=1e-12)  # 1/2 h (1 - cos pi/2)
    t = np.linspace(1.99, 2.02, 30001)
    y, ydot = road(t)
    # continuity: no step bigger than the largest slope h pi / (2 tau) times dt
    dt = t[1] - t[0]
    assert np.max(np.abs(np.diff(y))) <= h * math.pi / (2 * tau) * dt * (1 + 1e-9)
    assert np.max(ydot) == pytest.approx(h * math.pi / (2 * tau), rel=1e-6)
    np.testing.assert_allclose(np.gradient(y, t), ydot, rtol=0, atol=1e-3 * np.max(ydot))
    assert road.breakpoints == (2.0, 2.0 + tau)
    assert not road.has_impulse


def test_smoothed_step_road_ydot_integrates_to_height():
    """The finite ydot carries the whole step: its integral over the ramp is 0.15 m."""
    road = step_road(rise_time=0.01)
    area, _ = quad(lambda t: road(t)[1], 2.0, 2.01, epsabs=1e-14, epsrel=1e-12)
    assert area == pytest.approx(0.15, rel=1e-10)


def test_smoothed_step_road_scalar_and_array_agree():
    """Calling the road with an array gives the same numbers as calling it point by point."""
    road = step_road(height=0.2, t_step=1.0, rise_time=0.5)
    t = np.array([0.0, 1.0, 1.1, 1.25, 1.4999, 1.5, 2.0])
    y, ydot = road(t)
    pointwise = np.array([road(float(ti)) for ti in t])
    np.testing.assert_allclose(y, pointwise[:, 0], rtol=1e-14, atol=1e-17)
    np.testing.assert_allclose(ydot, pointwise[:, 1], rtol=1e-14, atol=1e-17)
    assert y[-1] == 0.2 and y[0] == 0.0
