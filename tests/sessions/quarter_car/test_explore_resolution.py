"""The quarter-car explorer shows the peaks notebook 02 teaches (issue 21).

Notebook 02 (cells 48-53) states that the one-mass body on a 10 ms ramp feels a
peak of about 151 m/s^2 and the two-mass body after the ideal step about
39 m/s^2, and sends students to the explorer's ``rise_time`` to see them. On
an even grid of 12.5 ms the explorer showed at most 3.9 m/s^2 for the ramp.

The reference here is independent of vdlab: the handout's equations written
out again, the half-cosine ramp as its formula, solved by SciPy's DOP853 at
rtol 1e-10 in three stretches (before, across and after the ramp, max_step a
hundredth of the ramp inside it) and sampled every 20 us up to 0.2 s after the step.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab import explore
from vdlab.sessions.quarter_car.explorer import quarter_car_model

G1, G2 = 9.8, 9.81  # the handout's g for the one- and two-mass models (quarter_car_model)


def ramp(t: float, h: float, t0: float, tau: float) -> tuple[float, float]:
    """y, ydot of a step of height h at t0 rising along a half-cosine over tau (tau = 0: ideal)."""
    if t <= t0:
        return 0.0, 0.0
    if tau == 0 or t >= t0 + tau:
        return h, 0.0
    w = math.pi / tau
    return h / 2 * (1 - math.cos(w * (t - t0))), h / 2 * w * math.sin(w * (t - t0))


def one_mass(t, z, m, K, c, road):
    y, ydot = road(t)
    return [z[1], -G1 - K / m * (z[0] - y) - c / m * (z[1] - ydot)]


def two_mass(t, z, mu, ms, K, kt, c, road):
    y, _ = road(t)
    spring, damper = K * (z[0] - z[2]), c * (z[1] - z[3])
    return [z[1], -G2 - (spring + damper) / ms, z[3],
            -G2 + (spring + damper) / mu - kt / mu * (z[2] - y)]


@functools.cache
def _reference_peak(items: tuple) -> float:
    return reference_peak(dict(items))


def reference_peak(v: dict) -> float:
    """The largest |body acceleration| of the tight independent solve."""
    h, t0, tau, t_end = v["height"], v["t_step"], v["rise_time"], v["t_end"]

    def road(t):
        return ramp(t, h, t0, tau)

    if v["masses"] == 1:
        args, fun, n = (v["m"], v["K"], v["c"], road), one_mass, 2
    else:
        args, fun, n = (v["mu"], v["ms"], v["K"], v["kt"], v["c"], road), two_mass, 4
    edges = [0.0, t0, t0 + tau, t_end] if tau else [0.0, t0, t_end]
    z, peak = np.zeros(n), 0.0
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if b <= a:
            continue
        max_step = tau / 100 if (tau and a == t0) else np.inf
        sol = solve_ivp(fun, (a, b), z, method="DOP853", rtol=1e-10, atol=1e-12, args=args,
                        max_step=max_step, dense_output=True)
        assert sol.success
        near = min(b, a + 0.2) if a >= t0 else b  # the peak comes within 0.2 s of the step
        t = np.linspace(a, near, max(2, int((near - a) / 2e-5)))[1:]
        acc = np.array([fun(tk, zk, *args)[1] for tk, zk in zip(t, sol.sol(t).T, strict=True)])
        peak = max(peak, float(np.abs(acc).max()))
        z = sol.y[:, -1]
    return peak


def students_one_mass(t, z, g, m, K, c, road=None):
    """A student's quarter_1mass_eom taking a road (notebook 02's Exercise 2.3)."""
    y, ydot = road(t)
    return np.array([z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)])


def students_two_mass(t, z, g, mu, ms, K, kt, c, road=None):
    y, _ = road(t)
    zs, vs, zu, vu = z
    return np.array([vs, -g - (K * (zs - zu) + c * (vs - vu)) / ms, vu,
                     -g + (K * (zs - zu) + c * (vs - vu)) / mu - (kt / mu) * (zu - y)])


CASES = {
    "notebook: one mass, 10 ms ramp (151 m/s^2)": {"masses": 1, "rise_time": 0.01},
    "one mass, the slider's shortest ramp": {"masses": 1, "rise_time": 0.005},
    "notebook: two masses, ideal step (39 m/s^2)": {"masses": 2, "rise_time": 0.0},
    "two masses, 10 ms ramp": {"masses": 2, "rise_time": 0.01},
    "two masses, stiff light wheel": {"masses": 2, "kt": 500000.0, "mu": 10.0, "c": 10000.0},
    "two masses, late step": {"masses": 2, "t_step": 7.3, "rise_time": 0.05},
}


def values(model, **changes) -> dict:
    return {**model.parameters.defaults(), **{c.name: c.default for c in model.choices},
            "road": "step", **changes}


@pytest.mark.timeout(120)
@pytest.mark.parametrize("whose", ["vdlab", "student"])
@pytest.mark.parametrize("case", list(CASES))
def test_the_explorers_peak_acceleration_is_the_tight_solves(case, whose):
    model = quarter_car_model() if whose == "vdlab" else \
        quarter_car_model(students_one_mass, students_two_mass)
    v = values(model, **CASES[case])
    shown = float(np.abs(model.solve(v)["acc"]).max())
    assert shown == pytest.approx(_reference_peak(tuple(sorted(v.items()))), rel=0.02)


@pytest.mark.timeout(60)
def test_the_notebooks_numbers_are_what_the_explorer_shows():
    """The values notebook 02 prints (151 and 39 m/s^2) are the explorer's, to 2 %."""
    model = quarter_car_model()
    ramp_peak = np.abs(model.solve(values(model, masses=1, rise_time=0.01))["acc"]).max()
    step_peak = np.abs(model.solve(values(model, masses=2, rise_time=0.0))["acc"]).max()
    assert ramp_peak == pytest.approx(151, rel=0.02)
    assert step_peak == pytest.approx(39, rel=0.02)


@pytest.mark.timeout(60)
def test_the_grid_is_even_away_from_the_road_and_the_plot_gets_the_peak():
    """Off the step the grid is the even 12.5 ms one; the drawn curve holds the peak."""
    e = explore.quarter_car(masses=1, road="step", rise_time=0.01).explorer
    t = e.result["t"]
    assert t[0] == 0.0 and t[-1] == e.result["t"][-1] and np.all(np.diff(t) > 0)
    far = t[(t < 1.9) | (t > 2.2)]
    assert np.allclose(np.diff(far[far < 1.9]), 10 / 800)
    assert t.size < 1000  # a few dozen fine points, not a fine grid everywhere
    _x, y = e.artists["acc"].get_data()
    assert np.abs(y).max() == pytest.approx(np.abs(e.result["acc"]).max())
