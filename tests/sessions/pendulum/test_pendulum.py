"""Session 1 physics: the damped pendulum m L^2 theta'' = -m g L sin(theta) - b theta'.

Reference values are derived by hand or from the analytic solution of the
linearised equation; nothing here is copied from a run of vdlab.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vdlab import ode45, pendulum_energy, pendulum_eom, pendulum_xy

TIGHT = {"rtol": 1e-10, "atol": 1e-12}


def test_handout_check_call_gives_hand_derived_vector():
    """pendulum_eom(10, [1, 2], 9.8, 1, 2, 3) = [2, -9.8 sin 1 - (2/(3*1^2))*2]."""
    g, L, b, m = 9.8, 1.0, 2.0, 3.0
    theta, theta_dot = 1.0, 2.0
    expected = [theta_dot, -(g / L) * math.sin(theta) - (b / (m * L**2)) * theta_dot]
    got = pendulum_eom(10, [1, 2], 9.8, 1, 2, 3)
    assert got.shape == (2,)
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)
    # the DIGEST quotes -9.57974898... for the second entry
    assert got[1] == pytest.approx(-9.57974898, abs=1e-8)


def test_damping_term_scales_with_one_over_m_L_squared():
    """With g = 0, theta'' = -(b / (m L^2)) theta': L = 2, m = 0.5, b = 3 gives -1.5 theta'."""
    got = pendulum_eom(0.0, [0.3, 1.0], 0.0, 2.0, 3.0, 0.5)
    # b / (m L^2) = 3 / (0.5 * 4) = 1.5
    np.testing.assert_allclose(got, [1.0, -1.5], rtol=1e-15)


def test_hanging_at_rest_is_an_equilibrium():
    """theta = 0, theta' = 0 is the rest state: the derivative is exactly zero."""
    np.testing.assert_array_equal(pendulum_eom(0.0, [0.0, 0.0], 9.81, 3.0, 1.0, 1.0), [0.0, 0.0])


def test_energy_rate_equals_minus_b_thetadot_squared():
    """Along the EOM, dE/dt = m L^2 theta' theta'' + m g L sin(theta) theta' = -b theta'^2."""
    g, L, b, m = 9.81, 1.7, 0.8, 2.5
    for theta, omega in [(0.3, -1.2), (2.5, 0.7), (-1.0, 3.0)]:
        _, theta_ddot = pendulum_eom(0.0, [theta, omega], g, L, b, m)
        dE_dt = m * L**2 * omega * theta_ddot + m * g * L * math.sin(theta) * omega
        assert dE_dt == pytest.approx(-b * omega**2, rel=1e-12)


def _damped_linear_oscillator(t, theta0, g, L, b, m):
    """theta'' + 2 gamma theta' + w0^2 theta = 0, theta(0) = theta0, theta'(0) = 0 (underdamped)."""
    gamma = b / (2 * m * L**2)
    w0_sq = g / L
    wd = math.sqrt(w0_sq - gamma**2)
    # theta = theta0 e^{-gamma t} (cos wd t + (gamma / wd) sin wd t):
    # theta(0) = theta0 and theta'(0) = theta0 (-gamma + gamma) = 0.
    return theta0 * np.exp(-gamma * t) * (np.cos(wd * t) + (gamma / wd) * np.sin(wd * t))


def test_small_angle_solution_matches_damped_linear_oscillator():
    """For theta0 = 0.01 rad the pendulum follows the linear damped oscillator to O(theta0^3)."""
    g, L, b, m = 9.81, 2.0, 0.3, 0.5  # gamma = 0.075 1/s, w0 = 2.21 rad/s: underdamped
    theta0, t_end = 0.01, 10.0
    t = np.linspace(0.0, t_end, 401)
    sol = ode45(lambda t, z: pendulum_eom(t, z, g, L, b, m), t, [theta0, 0.0],
                rtol=1e-9, atol=1e-12)
    reference = _damped_linear_oscillator(t, theta0, g, L, b, m)
    # The error e = theta - theta_lin obeys the linear oscillator forced by
    # w0^2 (theta - sin theta), |.| <= w0^2 theta0^3 / 6 (|theta| <= theta0 as energy falls).
    # Its impulse response e^{-gamma s} sin(wd s) / wd is bounded by 1 / wd, so
    # |e(t)| <= w0^2 theta0^3 t / (6 wd). Add 1e-9 for the solver.
    gamma, w0_sq = b / (2 * m * L**2), g / L
    wd = math.sqrt(w0_sq - gamma**2)
    bound = w0_sq * theta0**3 * t / (6 * wd) + 1e-9
    assert np.all(np.abs(sol.Z[:, 0] - reference) <= bound)
    # the bound is far tighter than the effect of damping itself (which is ~ theta0)
    assert bound.max() < 1e-2 * theta0


@settings(max_examples=15, deadline=None)
@given(
    L=st.floats(0.2, 5.0),
    m=st.floats(0.1, 10.0),
    theta0=st.floats(0.05, 3.0),
    sign=st.sampled_from([-1.0, 1.0]),
)
def test_undamped_pendulum_conserves_energy(L, m, theta0, sign):
    """With b = 0 the energy 1/2 m L^2 theta'^2 + m g L (1 - cos theta) is constant."""
    g = 9.81
    sol = ode45(lambda t, z: pendulum_eom(t, z, g, L, 0.0, m), [0.0, 5.0], [sign * theta0, 0.0],
                **TIGHT)
    E = pendulum_energy(sol.Z[:, 0], sol.Z[:, 1], g, L, m)
    E0 = m * g * L * (1 - math.cos(theta0))  # released from rest at theta0
    assert np.max(np.abs(E - E0)) <= 1e-6 * E0


@settings(max_examples=15, deadline=None)
@given(
    L=st.floats(0.2, 5.0),
    m=st.floats(0.1, 10.0),
    b=st.floats(0.01, 5.0),
    theta0=st.floats(0.05, 3.0),
    omega0=st.floats(-3.0, 3.0),
)
def test_damped_pendulum_never_gains_energy(L, m, b, theta0, omega0):
    """dE/dt = -b theta'^2 <= 0: the energy at successive output times never increases."""
    g = 9.81
    t = np.linspace(0.0, 5.0, 201)
    sol = ode45(lambda t, z: pendulum_eom(t, z, g, L, b, m), t, [theta0, omega0], **TIGHT)
    E = pendulum_energy(sol.Z[:, 0], sol.Z[:, 1], g, L, m)
    E0 = 0.5 * m * L**2 * omega0**2 + m * g * L * (1 - math.cos(theta0))
    assert E[0] == pytest.approx(E0, rel=1e-12)
    assert np.all(np.diff(E) <= 1e-8 * E0)
    assert E[-1] < E0  # friction really removes energy


def test_pendulum_xy_lies_on_circle_of_radius_L():
    """The mass stays on the circle x^2 + y^2 = L^2."""
    theta = np.linspace(-7.0, 7.0, 57)
    L = 2.5
    x, y = pendulum_xy(theta, L)
    np.testing.assert_allclose(x**2 + y**2, L**2, rtol=1e-14)


def test_pendulum_xy_hangs_below_pivot_at_zero_angle():
    """theta = 0 puts the mass straight below the pivot at (0, -L)."""
    x, y = pendulum_xy(0.0, 3.0)
    assert float(x) == 0.0
    assert float(y) == -3.0


def test_pendulum_xy_quarter_turn_is_horizontal():
    """theta = +pi/2 swings the mass out to (L, 0): x = L sin, y = -L cos."""
    x, y = pendulum_xy(math.pi / 2, 2.0)
    assert float(x) == pytest.approx(2.0, rel=1e-15)
    assert float(y) == pytest.approx(0.0, abs=1e-15)


def test_energy_zero_at_rest_at_bottom_and_2mgL_at_top():
    """E = 0 hanging at rest; E = 2 m g L balanced at rest at the top (theta = pi)."""
    g, L, m = 9.81, 3.0, 1.5
    assert float(pendulum_energy(0.0, 0.0, g, L, m)) == 0.0
    assert float(pendulum_energy(math.pi, 0.0, g, L, m)) == pytest.approx(2 * m * g * L, rel=1e-15)


def test_energy_at_bottom_is_kinetic_only():
    """At theta = 0 with speed theta', E = 1/2 m L^2 theta'^2."""
    g, L, m, w = 9.81, 2.0, 3.0, 1.5
    # 1/2 * 3 * 4 * 2.25 = 13.5
    assert float(pendulum_energy(0.0, w, g, L, m)) == pytest.approx(13.5, rel=1e-15)
