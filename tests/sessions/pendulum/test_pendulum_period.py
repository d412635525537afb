"""The pendulum beyond the handout: the exact period and the small-angle equations.

References: the small-angle limit 2 pi sqrt(L/g) and its series in theta0, the
zero crossings of long, tight-tolerance solves of the handout's (nonlinear)
equations, and the analytic solution of the damped linear oscillator.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vdlab.ode.solver import event, ode45
from vdlab.sessions.pendulum.pendulum import (
    PARAMETERS,
    pendulum_eom,
    pendulum_linear_eom,
    pendulum_period,
)

P = PARAMETERS.defaults()
g, L = P["g"], P["L"]
T0 = 2 * math.pi * math.sqrt(L / g)


def test_small_swings_have_the_linear_period():
    assert pendulum_period(1e-6, g, L) == pytest.approx(T0, rel=1e-12)
    assert pendulum_period(0.0, g, L) == pytest.approx(T0, rel=1e-15)


@pytest.mark.parametrize("theta0", [0.1, 0.3, -0.3])
def test_period_follows_the_series_in_theta0(theta0):
    """T = T0 (1 + theta0^2/16 + 11 theta0^4/3072 + 173 theta0^6/737280 + ...)."""
    series = T0 * (1 + theta0**2 / 16 + 11 * theta0**4 / 3072 + 173 * theta0**6 / 737280)
    assert pendulum_period(theta0, g, L) == pytest.approx(series, rel=2e-8)


@pytest.mark.parametrize("degrees", [30.0, 90.0, 170.0])
def test_period_equals_the_zero_crossings_of_a_long_tight_solve(degrees):
    """Released at rest, the undamped pendulum passes theta = 0 downwards once per period."""
    theta0 = math.radians(degrees)
    expected = pendulum_period(theta0, g, L)
    down = event(lambda t, z: z[0], direction=-1)
    sol = ode45(lambda t, z: pendulum_eom(t, z, g, L, 0.0, 1.0), [0.0, 6.2 * expected],
                [theta0, 0.0], rtol=1e-11, atol=1e-12, events=down)
    crossings = sol.t_events[0]
    assert crossings.size == 6
    spacing = np.diff(crossings)
    np.testing.assert_allclose(spacing, expected, rtol=1e-8)
    assert crossings[0] == pytest.approx(expected / 4, rel=1e-8)  # a quarter swing to the bottom


def test_period_grows_without_bound_towards_upside_down():
    periods = pendulum_period(np.array([3.0, 3.1, 3.14, 3.1415]), g, L)
    assert np.all(np.diff(periods) > 0)
    assert pendulum_period(math.pi, g, L) == math.inf
    assert pendulum_period(-1.0, g, L) == pendulum_period(1.0, g, L)


@pytest.mark.parametrize(("args", "name"), [(("a", g, L), "theta0"), ((4.0, g, L), "theta0"),
                                           ((0.5, 0.0, L), "g"), ((0.5, g, 0.0), "L"),
                                           ((0.5, g, -1.0), "L")])
def test_period_names_bad_arguments(args, name):
    with pytest.raises((ValueError, TypeError), match=name):
        pendulum_period(*args)


def test_linear_eom_is_the_small_angle_equation():
    z = [0.4, -1.2]
    b, m = 2.0, 3.0
    expected = [-1.2, -(g / L) * 0.4 - b / (m * L**2) * (-1.2)]
    np.testing.assert_allclose(pendulum_linear_eom(0.0, z, g, L, b, m), expected, rtol=1e-15)
    # for a tiny angle it agrees with the handout's equation (sin theta ~ theta)
    tiny = [1e-5, 2e-5]
    np.testing.assert_allclose(pendulum_linear_eom(0.0, tiny, g, L, b, m),
                               pendulum_eom(0.0, tiny, g, L, b, m), rtol=1e-9)


def test_linear_solve_is_the_damped_oscillator():
    """theta = e^(-zeta wn t) (theta0 cos wd t + zeta wn theta0 / wd sin wd t)."""
    b, m, theta0 = P["b"], P["m"], P["theta0"]
    wn = math.sqrt(g / L)
    zeta = b / (2 * m * L**2 * wn)
    wd = wn * math.sqrt(1 - zeta**2)
    times = np.linspace(0.0, 10.0, 201)
    _, Z = ode45(lambda t, z: pendulum_linear_eom(t, z, g, L, b, m), times, [theta0, 0.0],
                 rtol=1e-11, atol=1e-13)
    exact = np.exp(-zeta * wn * times) * (theta0 * np.cos(wd * times)
                                          + zeta * wn * theta0 / wd * np.sin(wd * times))
    np.testing.assert_allclose(Z[:, 0], exact, atol=1e-9)


def test_linear_eom_checks_like_the_handout_eom():
    with pytest.raises(ValueError, match="L"):
        pendulum_linear_eom(0.0, [0.1, 0.0], g, -1.0, 1.0, 1.0)
    with pytest.raises((ValueError, TypeError), match="z"):
        pendulum_linear_eom(0.0, [0.1], g, L, 1.0, 1.0)
