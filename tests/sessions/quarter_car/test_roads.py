"""ISO 8608 random roads: the spectrum of the class, and the ride it gives.

References: the class formula Gd(n) = 16 * 4^k * 1e-6 (n / 0.1)^-2 m^3 written
here, Welch's PSD estimate (scipy.signal.welch) of the sampled profile, the
integral of that spectrum, and long ode45 solves of the two-mass model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import welch

from vdlab.ode.solver import ode45
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_2MASS,
    quarter_2mass_eom,
    static_equilibrium_2mass,
)
from vdlab.sessions.quarter_car.ride import frequency_response_2mass, rms_2mass
from vdlab.sessions.quarter_car.roads import ISO8608_BAND, iso8608_psd, iso8608_road

N0 = 0.1  # cycles/m


def class_psd(k, n):
    """ISO 8608: class A (k = 0) has Gd(n0) = 16e-6 m^3, each class 4 times the one before."""
    return 16e-6 * 4.0**k * (n / N0) ** -2


def test_psd_function_is_the_class_formula():
    n = np.array([0.011, 0.1, 1.0, 2.83])
    for k, name in enumerate("ABCDEFGH"):
        np.testing.assert_allclose(iso8608_psd(name, n), class_psd(k, n), rtol=1e-14)


@pytest.mark.parametrize(("road_class", "k"), [("A", 0), ("C", 2), ("F", 5)])
def test_welch_psd_of_the_profile_is_the_class_value(road_class, k):
    """Sample the road through its callable, estimate the PSD in time, convert to space."""
    speed, duration = 20.0, 200.0
    road = iso8608_road(road_class, speed, duration, seed=3)
    fs = 400.0  # Hz: 5 cm apart at 20 m/s
    y, _ = road(np.arange(0.0, duration, 1 / fs))
    f, G_time = welch(y, fs=fs, nperseg=2**14)
    n, Gd = f / speed, G_time * speed  # Gd(n) dn = G(f) df with n = f / speed
    edges = np.geomspace(0.05, 2.0, 9)
    for low, high in zip(edges[:-1], edges[1:], strict=True):
        band = (n >= low) & (n < high)
        assert band.sum() >= 5
        ratio = np.mean(Gd[band] / class_psd(k, n[band]))
        assert 0.75 < ratio < 1.25, (low, high, ratio)
    inside = (n > 0.05) & (n < 2.0)
    slope, intercept = np.polyfit(np.log(n[inside]), np.log(Gd[inside]), 1)
    assert slope == pytest.approx(-2.0, abs=0.1)  # waviness 2
    assert math.exp(intercept + slope * math.log(N0)) == pytest.approx(class_psd(k, N0),
                                                                      rel=0.1)


def test_profile_rms_is_the_integral_of_the_spectrum():
    """Var h = integral of Gd over the band = Gd(n0) n0^2 (1/n_low - 1/n_high)."""
    road = iso8608_road("D", 25.0, 400.0, seed=0)
    y, _ = road(np.arange(0.0, 400.0, 0.002))
    n_low, n_high = ISO8608_BAND
    expected = class_psd(3, N0) * N0**2 * (1 / n_low - 1 / n_high)
    assert y.var() == pytest.approx(expected, rel=0.02)


def test_classes_scale_by_two_in_roughness():
    """Same seed, next class: 4 times the spectrum, so exactly twice the profile."""
    t = np.linspace(0.0, 30.0, 1001)
    yc, ydc = iso8608_road("C", 20.0, 30.0, seed=7)(t)
    yd, ydd = iso8608_road("D", 20.0, 30.0, seed=7)(t)
    np.testing.assert_allclose(yd, 2 * yc, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(ydd, 2 * ydc, rtol=1e-12, atol=1e-15)


def test_seed_reproduces_and_changes_the_road():
    t = np.linspace(0.0, 10.0, 101)
    a = iso8608_road("C", 20.0, 10.0, seed=1)(t)[0]
    assert np.array_equal(a, iso8608_road("C", 20.0, 10.0, seed=1)(t)[0])
    assert not np.allclose(a, iso8608_road("C", 20.0, 10.0, seed=2)(t)[0])


def test_ydot_is_the_derivative_of_y_and_scalar_calls_match_arrays():
    road = iso8608_road("E", 15.0, 20.0, seed=5)
    t = np.linspace(0.1, 19.9, 37)
    h = 1e-6
    y_plus, _ = road(t + h)
    y_minus, _ = road(t - h)
    _, ydot = road(t)
    np.testing.assert_allclose(ydot, (y_plus - y_minus) / (2 * h), rtol=1e-5,
                               atol=1e-7 * np.abs(ydot).max())
    for ti, yi, di in zip(t, road(t)[0], ydot, strict=True):
        assert road(float(ti)) == pytest.approx((yi, di), rel=1e-12, abs=1e-15)
    assert road.breakpoints == () and road.has_impulse is False
    # the sum of sinusoids, evaluated directly, at a few times
    for ti in t[:5]:
        s = road.speed * ti
        direct = np.sum(road.amplitudes * np.cos(2 * np.pi * road.n * s + road.phases))
        assert road(float(ti))[0] == pytest.approx(direct, abs=2e-4 * y_plus.std())


def test_the_road_repeats_after_its_duration():
    road = iso8608_road("B", 10.0, 12.0, seed=0)
    assert road(1.25) == pytest.approx(road(13.25), abs=1e-12)


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"road_class": "Z"}, "road_class"), ({"road_class": 3}, "road_class"),
    ({"speed": -1.0}, "speed"), ({"speed": 1e300}, "speed"), ({"duration": 0.0}, "duration"),
    ({"seed": -1}, "seed"), ({"seed": "a"}, "seed"), ({"speed": 1.0, "duration": 0.1},
                                                      "speed \\* duration")])
def test_bad_road_arguments_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        iso8608_road(**kwargs)


def test_rms_of_a_ride_matches_the_frequency_response():
    """Two masses on a class-C road at 10 m/s: the RMS of an ode45 solve, averaged over one
    period of the road after the transient, against sum |H(f_k)|^2 A_k^2 / 2 over the road's
    sinusoids (exact for a linear model) and against the integral of |H|^2 times the class PSD.
    """
    p = PARAMETERS_2MASS.defaults()
    g, mu, ms, K, kt, c = (p[k] for k in ("g", "mu", "ms", "K", "kt", "c"))
    speed, duration, settle = 10.0, 30.0, 5.0
    road = iso8608_road("C", speed, duration, seed=11)
    xs, xu = static_equilibrium_2mass(g, mu, ms, K, kt, y=road(0.0)[0])
    sol = ode45(lambda t, z: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road=road),
                [0.0, settle + duration], [xs, 0.0, xu, 0.0], rtol=1e-4, atol=1e-9)
    got = rms_2mass(sol.t, sol.Z, g, mu, ms, K, kt, c, road, t_start=settle)

    f_k = speed * road.n
    H = frequency_response_2mass(f_k, mu, ms, K, kt, c)
    lines = {name: math.sqrt(np.sum(np.abs(h) ** 2 * road.amplitudes**2 / 2))
             for name, h in [("body_acc", H.body_acc), ("travel", H.travel),
                             ("tyre_load", kt * H.tyre)]}
    assert got.body_acc == pytest.approx(lines["body_acc"], rel=2e-3)
    assert got.travel == pytest.approx(lines["travel"], rel=2e-3)
    assert got.tyre_load == pytest.approx(lines["tyre_load"], rel=2e-3)

    # the continuous version: G(f) = Gd(f / v) / v over the band
    f = np.geomspace(speed * ISO8608_BAND[0], speed * ISO8608_BAND[1], 4001)
    G = class_psd(2, f / speed) / speed
    Hc = frequency_response_2mass(f, mu, ms, K, kt, c)
    for name, h in [("body_acc", Hc.body_acc), ("travel", Hc.travel),
                    ("tyre_load", kt * Hc.tyre)]:
        integral = math.sqrt(np.trapezoid(np.abs(h) ** 2 * G, f))
        assert getattr(got, name) == pytest.approx(integral, rel=0.05), name
