"""The quarter car beyond the handout: state-space form, modes, frequency response."""

import numpy as np
import pytest

from vdlab.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    quarter_1mass_eom,
    quarter_2mass_eom,
    state_space_1mass,
    state_space_2mass,
)

P1 = PARAMETERS_1MASS.defaults()
P2 = PARAMETERS_2MASS.defaults()


def _args1(p):
    return p["g"], p["m"], p["K"], p["c"]


def _args2(p):
    return p["g"], p["mu"], p["ms"], p["K"], p["kt"], p["c"]


def _const_road(y, ydot):
    return lambda t: (y, ydot)


@pytest.mark.parametrize("seed", range(5))
def test_state_space_1mass_reproduces_the_eom(seed):
    rng = np.random.default_rng(seed)
    g, m, K, c = _args1(P1) if seed == 0 else (
        rng.uniform(0, 20), rng.uniform(100, 1000), rng.uniform(2e3, 8e4), rng.uniform(0, 1e4))
    ss = state_space_1mass(g, m, K, c)
    assert ss.A.shape == (2, 2) and ss.B.shape == (2, 2) and ss.d.shape == (2,)
    for _ in range(20):
        z = rng.normal(size=2)
        u = rng.normal(size=2)
        expected = quarter_1mass_eom(0.0, z, g, m, K, c, road=_const_road(*u))
        np.testing.assert_allclose(ss.A @ z + ss.B @ u + ss.d, expected, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_state_space_2mass_reproduces_the_eom(seed):
    rng = np.random.default_rng(seed)
    params = _args2(P2) if seed == 0 else (
        rng.uniform(0, 20), rng.uniform(10, 150), rng.uniform(100, 1000), rng.uniform(2e3, 8e4),
        rng.uniform(5e4, 5e5), rng.uniform(0, 1e4))
    ss = state_space_2mass(*params)
    A, B, d = ss  # unpacks
    assert A.shape == (4, 4) and B.shape == (4, 2) and d.shape == (4,)
    for _ in range(20):
        z = rng.normal(size=4)
        u = rng.normal(size=2)
        expected = quarter_2mass_eom(0.0, z, *params, road=_const_road(*u))
        np.testing.assert_allclose(A @ z + B @ u + d, expected, rtol=1e-12, atol=1e-9)


def test_state_space_is_read_only():
    ss = state_space_1mass(*_args1(P1))
    with pytest.raises(ValueError):
        ss.A[0, 0] = 1.0


@pytest.mark.parametrize("bad", [{"m": 0.0}, {"K": -1.0}, {"c": float("nan")}])
def test_state_space_names_a_bad_parameter(bad):
    p = {**P1, **bad}
    name, value = next(iter(bad.items()))
    with pytest.raises(ValueError, match=name):
        state_space_1mass(p["g"], p["m"], p["K"], p["c"])
