"""The toy session's physics (tests/test_new_session.py) against the analytic solution."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.sessions.spring.spring import PARAMETERS, spring_mass_eom


def test_released_from_rest_it_oscillates_as_a_cosine():
    k, m, x0 = (PARAMETERS[p].default for p in ("k", "m", "x0"))
    t = np.linspace(0.0, 5.0, 101)
    sol = solve_ivp(spring_mass_eom, (0.0, 5.0), [x0, 0.0], t_eval=t, args=(k, m),
                    method="DOP853", rtol=1e-11, atol=1e-13)
    np.testing.assert_allclose(sol.y[0], x0 * np.cos(math.sqrt(k / m) * t), atol=1e-9)


def test_the_energy_never_changes():
    k, m = 250.0, 3.0
    for x, v in [(0.1, 0.0), (-0.3, 2.0), (0.0, -1.0)]:
        _xdot, vdot = spring_mass_eom(0.0, [x, v], k, m)
        assert v * (m * vdot + k * x) == pytest.approx(0.0, abs=1e-12)  # d/dt (m v²/2 + k x²/2)
