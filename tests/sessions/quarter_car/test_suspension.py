"""The quarter car beyond the handout: state-space form, modes, frequency response, RMS.

References: the EOM functions, characteristic equations written here, and the
steady state of long ode45 solves on sine roads.
"""

import numpy as np
import pytest

from vdlab.ode.solver import ode45
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    quarter_1mass_eom,
    quarter_2mass_eom,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
)
from vdlab.sessions.quarter_car.ride import (
    frequency_response_1mass,
    frequency_response_2mass,
    modes_1mass,
    modes_2mass,
    rms_1mass,
    rms_2mass,
    state_space_1mass,
    state_space_2mass,
)
from vdlab.sessions.quarter_car.roads import sine_road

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


# ----------------------------------------------------------------------------- modes


@pytest.mark.parametrize(("m", "K", "c"), [(440.0, 22000.0, 2800.0), (100.0, 80000.0, 0.0),
                                           (1000.0, 2000.0, 500.0), (100.0, 2000.0, 10000.0)])
def test_modes_1mass_against_the_characteristic_equation(m, K, c):
    """m s^2 + c s + K = 0: omega_n = sqrt(K/m), zeta = c / (2 sqrt(K m))."""
    md = modes_1mass(m, K, c)
    wn, zeta = np.sqrt(K / m), c / (2 * np.sqrt(K * m))
    assert md.f_undamped[0] == pytest.approx(wn / (2 * np.pi), rel=1e-12)
    assert md.f_n[0] == pytest.approx(wn / (2 * np.pi), rel=1e-9)
    assert md.zeta[0] == pytest.approx(zeta, rel=1e-9, abs=1e-12)
    f_d = wn * np.sqrt(max(1 - zeta**2, 0)) / (2 * np.pi)
    assert md.f_d[0] == pytest.approx(f_d, rel=1e-9, abs=1e-9)
    for lam in md.eigenvalues[0]:
        assert abs(m * lam**2 + c * lam + K) <= 1e-9 * K


def _quadratic_eigenvalue_residual(lam, mu, ms, K, kt, c):
    """det(lambda^2 M + lambda C + Kmat), scaled: zero at every eigenvalue of the model."""
    M = np.diag([ms, mu])
    Cm = c * np.array([[1.0, -1.0], [-1.0, 1.0]])
    Km = np.array([[K, -K], [-K, K + kt]])
    return abs(np.linalg.det(lam**2 * M + lam * Cm + Km)) / (K * kt)


@pytest.mark.parametrize("params", [
    (40.0, 400.0, 22000.0, 190000.0, 2800.0), (150.0, 100.0, 80000.0, 50000.0, 500.0),
    (10.0, 1000.0, 2000.0, 500000.0, 10000.0), (40.0, 100.0, 22000.0, 190000.0, 10000.0)])
def test_modes_2mass_eigenvalues_are_the_state_matrix_and_the_equations(params):
    mu, ms, K, kt, c = params
    md = modes_2mass(*params)
    lam = md.eigenvalues.ravel()
    A = state_space_2mass(9.81, *params).A
    np.testing.assert_allclose(np.sort_complex(lam), np.sort_complex(np.linalg.eigvals(A)),
                               rtol=1e-9)
    # sum = trace(A) = -c/ms - c/mu; product = det(A) = K kt / (ms mu)
    assert lam.sum().real == pytest.approx(-c / ms - c / mu, rel=1e-9, abs=1e-9)
    assert np.prod(lam).real == pytest.approx(K * kt / (ms * mu), rel=1e-9)
    for v in lam:
        assert _quadratic_eigenvalue_residual(v, *params) < 1e-9 * max(1.0, abs(v) ** 4)
    # f_n, zeta as defined on the eigenvalues (complex pairs)
    for k, (a, b) in enumerate(md.eigenvalues):
        assert md.f_n[k] == pytest.approx(np.sqrt((a * b).real) / (2 * np.pi), rel=1e-12)


def test_modes_2mass_of_the_handout_car():
    """Issue 10: body about 1.1 Hz, wheel hop about 11 Hz; undamped: a quadratic in omega^2."""
    mu, ms, K, kt, c = 40.0, 400.0, 22000.0, 190000.0, 2800.0
    md = modes_2mass(mu, ms, K, kt, c)
    b = K / ms + (K + kt) / mu
    disc = np.sqrt(b**2 - 4 * K * kt / (ms * mu))
    expected = np.sqrt([(b - disc) / 2, (b + disc) / 2]) / (2 * np.pi)
    np.testing.assert_allclose(md.f_undamped, expected, rtol=1e-12)
    assert 1.0 < md.f_n[0] < 1.3 and 10.0 < md.f_n[1] < 12.0
    assert np.all((md.zeta > 0) & (md.zeta < 1))
    # the body mode moves the body most, the wheel-hop mode the wheel
    assert abs(md.shapes[0, 0]) == 1.0 and abs(md.shapes[1, 1]) == 1.0
    f_n, zeta = md  # unpacks
    undamped = modes_2mass(mu, ms, K, kt, 0.0)
    np.testing.assert_allclose(undamped.f_n, expected, rtol=1e-9)
    np.testing.assert_allclose(undamped.zeta, 0.0, atol=1e-12)


# ----------------------------------------------------------------------------- frequency response
def test_frequency_response_limits_at_zero_frequency():
    one = frequency_response_1mass([0.0, 1e-6], 440.0, 22000.0, 2800.0)
    two = frequency_response_2mass([0.0, 1e-6], 40.0, 400.0, 22000.0, 190000.0, 2800.0)
    for r in (one, two):
        np.testing.assert_allclose(r.body, 1.0, atol=1e-9)
        np.testing.assert_allclose(r.travel, 0.0, atol=1e-9)
        np.testing.assert_allclose(r.body_acc, 0.0, atol=1e-9)
    np.testing.assert_allclose(two.tyre, 0.0, atol=1e-9)
    assert one.tyre is None


def test_frequency_response_1mass_is_the_transmissibility():
    m_, K_, c_ = 440.0, 22000.0, 2800.0
    f = np.linspace(0.0, 20.0, 201)
    w = 2 * np.pi * f
    expected = (K_ + 1j * w * c_) / (K_ - m_ * w**2 + 1j * w * c_)
    np.testing.assert_allclose(frequency_response_1mass(f, m_, K_, c_).body, expected,
                               rtol=1e-12)


def _steady_amplitude(t, signal, omega):
    """Least squares fit signal = P sin(omega t) + Q cos(omega t) + offset: returns P + i Q."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    (P, Q, _), *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return P + 1j * Q


@pytest.mark.parametrize("f", [0.5, 1.1, 3.0, 11.0])
def test_frequency_response_2mass_matches_a_long_ode45_solve(f):
    """Sine road y = a sin(2 pi f t) (the handout's is 0.5 Hz): after the transient each
    response is Im(a H e^(i omega t)), so its sin and cos parts give H."""
    g, mu, ms, K, kt, c = 9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0
    a, w = 0.01, 2 * np.pi * f
    road = sine_road(amplitude=a, omega=w)
    xs0, xu0 = static_equilibrium_2mass(g, mu, ms, K, kt)
    # the slowest mode decays like exp(-3 t): after 8 s the transient is below 1e-10
    times = np.linspace(8.0, 8.0 + max(2.0, 2.0 / f), 801)
    tspan = np.concatenate([[0.0], times])
    sol = ode45(lambda t, z: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road=road), tspan,
                [xs0, 0.0, xu0, 0.0], rtol=1e-8, atol=1e-11)
    t, Z = sol.t[1:], sol.Z[1:]
    acc = np.array([quarter_2mass_eom(ti, zi, g, mu, ms, K, kt, c, road=road)[1]
                    for ti, zi in zip(t, Z, strict=True)])
    y = a * np.sin(w * t)
    r = frequency_response_2mass(f, mu, ms, K, kt, c)
    for got, signal in [(r.body, Z[:, 0]), (r.body_acc, acc), (r.travel, Z[:, 0] - Z[:, 2]),
                        (r.tyre, Z[:, 2] - y)]:
        measured = _steady_amplitude(t, signal, w) / a
        assert abs(got - measured) <= 1e-5 * max(abs(measured), 1e-3)


@pytest.mark.parametrize("f", [0.5, 2.0])
def test_frequency_response_1mass_matches_a_long_ode45_solve(f):
    g, m_, K_, c_ = 9.8, 440.0, 22000.0, 2800.0
    a, w = 0.1, 2 * np.pi * f
    road = sine_road(amplitude=a, omega=w)
    times = np.linspace(10.0, 14.0, 801)  # the transient decays like exp(-3.2 t)
    sol = ode45(lambda t, z: quarter_1mass_eom(t, z, g, m_, K_, c_, road=road),
                np.concatenate([[0.0], times]), [static_equilibrium_1mass(g, m_, K_), 0.0],
                rtol=1e-8, atol=1e-11)
    t, Z = sol.t[1:], sol.Z[1:]
    r = frequency_response_1mass(f, m_, K_, c_)
    assert abs(r.body - _steady_amplitude(t, Z[:, 0], w) / a) < 1e-6
    assert abs(r.travel - _steady_amplitude(t, Z[:, 0] - a * np.sin(w * t), w) / a) < 1e-6


@pytest.mark.parametrize("bad", [-1.0, [0.5, -2.0], "1", float("nan")])
def test_frequency_response_names_bad_frequencies(bad):
    with pytest.raises((ValueError, TypeError), match="f "):
        frequency_response_1mass(bad, 440.0, 22000.0, 2800.0)


# ----------------------------------------------------------------------------- RMS
def test_rms_of_a_sine_ride_is_the_amplitude_over_root_two():
    """Steady state on a sine road: each RMS is |amplitude| / sqrt(2), amplitudes written here."""
    g, m_, K_, c_ = 9.8, 440.0, 22000.0, 2800.0
    a, w = 0.05, 2 * np.pi * 1.5
    road = sine_road(amplitude=a, omega=w)
    sol = ode45(lambda t, z: quarter_1mass_eom(t, z, g, m_, K_, c_, road=road), [0.0, 12.0],
                [static_equilibrium_1mass(g, m_, K_), 0.0], rtol=1e-8, atol=1e-11, refine=8)
    H = (K_ + 1j * w * c_) / (K_ - m_ * w**2 + 1j * w * c_)
    # average over whole periods after the transient (1/(zeta omega_n) ~ 0.3 s)
    t_start = 12.0 - 15 / 1.5
    got = rms_1mass(sol.t, sol.Z, g, m_, K_, c_, road, t_start=t_start)
    assert got.body_acc == pytest.approx(a * w**2 * abs(H) / np.sqrt(2), rel=1e-3)
    assert got.travel == pytest.approx(a * abs(H - 1) / np.sqrt(2), rel=1e-3)
    assert got.tyre_load is None


def test_rms_2mass_at_rest_is_zero():
    g, mu, ms, K, kt, c = 9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0
    xs, xu = static_equilibrium_2mass(g, mu, ms, K, kt)
    t = np.linspace(0.0, 1.0, 11)
    Z = np.tile([xs, 0.0, xu, 0.0], (t.size, 1))
    flat = sine_road(amplitude=0.0)
    got = rms_2mass(t, Z, g, mu, ms, K, kt, c, flat)
    assert got.body_acc == pytest.approx(0.0, abs=1e-9)
    assert got.travel == pytest.approx(0.0, abs=1e-12)
    assert got.tyre_load == pytest.approx(0.0, abs=1e-7)


def test_rms_names_a_bad_window():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="t_start"):
        rms_1mass(t, np.zeros((11, 2)), 9.8, 440.0, 22000.0, 2800.0, sine_road(), t_start=5.0)
