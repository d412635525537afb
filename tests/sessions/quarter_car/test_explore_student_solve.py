"""A student's quarter-car function in the explorer: solved exactly if it is linear, as
written if not (issue 29: a frame with a student's two-mass function took ~0.4 s
against 24 ms for vdlab's own, exact, model).

vdlab.explore.solve.exact_if_affine finds A, B, d by calling the student's function
and keeps the answer only if the function gives A z + B u + d at every output time
along it. Whichever way the explorer takes, its curves must be the student's function's:
the reference is SciPy's DOP853 at rtol 1e-11 on the student's own function (the roads
written out again here as formulas), restarted at each of the road's breakpoints.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab import explore  # noqa: F401 - first, as a notebook does: its registry imports the explorer
from vdlab.sessions.quarter_car.explorer import PARAMETERS, quarter_car_model

ROADS = {  # the explorer's road choice and its values -> the road as a formula
    "sine": ({"road": "sine", "amplitude": 0.1},
             lambda t: (0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t))),
    "ideal step": ({"road": "step", "height": 0.15, "rise_time": 0.0},
                   lambda t: (0.0 if t <= 2 else 0.15, 0.0)),
    "10 ms step": ({"road": "step", "height": 0.15, "rise_time": 0.01},
                   lambda t: (0.0, 0.0) if t <= 2 else (0.15, 0.0) if t >= 2.01 else (
                       0.075 * (1 - math.cos(math.pi * (t - 2) / 0.01)),
                       0.075 * math.pi / 0.01 * math.sin(math.pi * (t - 2) / 0.01))),
}
BREAKS = {"sine": (), "ideal step": (2.0,), "10 ms step": (2.0, 2.01)}


# ---- students' functions, plain numpy as in notebook 02
def quarter_1mass_eom(t, z, g, m, K, c, road=None):
    y, ydot = road(t)
    return np.array([z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)])


def quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road=None):
    z1, z2, z3, z4 = z[0], z[1], z[2], z[3]
    y, _ydot = road(t)
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z2, z2dot, z4, z4dot])


def gravity_upwards(t, z, g, mu, ms, K, kt, c, road=None):  # linear, and wrong: as written
    return quarter_2mass_eom(t, z, -g, mu, ms, K, kt, c, road)


def progressive_spring(t, z, g, mu, ms, K, kt, c, road=None):  # nonlinear: K (1 + 40 x^2)
    stretch = z[0] - z[2]
    stiff = K * (1 + 40 * stretch**2)
    return quarter_2mass_eom(t, z, g, mu, ms, stiff, kt, c, road)


def bump_stop(t, z, g, mu, ms, K, kt, c, road=None):  # linear on each side of 12 cm compression
    extra = 5 * K * (z[0] - z[2] + 0.12) if z[0] - z[2] < -0.12 else 0.0
    out = quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road)
    return out - np.array([0.0, extra / ms, 0.0, -extra / mu])


def second_step_of_its_own(t, z, g, mu, ms, K, kt, c, road=None):  # linear in z, not in the road
    y, ydot = road(t)
    y = y + (0.05 if t > 6 else 0.0)
    return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, lambda _t: (y, ydot))


def a_bump_of_its_own(t, z, g, mu, ms, K, kt, c, road=None):  # 2 cm, from 4 s to 4.5 s
    y, ydot = road(t)
    y = y + (0.02 if 4.0 < t < 4.5 else 0.0)
    return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, lambda _t: (y, ydot))


def _explored(masses: int, eom, road: str) -> dict:
    model = quarter_car_model(**{f"eom_{masses}mass": eom})
    v = {**PARAMETERS.defaults(), "masses": masses, **ROADS[road][0]}
    return v, model.solve(v)


def _reference(masses: int, eom, road: str, v: dict, times: np.ndarray) -> np.ndarray:
    """The student's function solved tightly, restarted at the road's breakpoints."""
    formula = ROADS[road][1]
    args = (9.8, v["m"], v["K"], v["c"]) if masses == 1 else \
        (9.81, v["mu"], v["ms"], v["K"], v["kt"], v["c"])
    edges = [0.0, *BREAKS[road], times[-1]]
    z = np.zeros(2 * masses)
    out = np.empty((times.size, z.size))
    for start, end in zip(edges[:-1], edges[1:], strict=True):
        inside = (times >= start) & (times <= end)
        sol = solve_ivp(lambda t, z: eom(t, z, *args, road=formula), (start, end), z,
                        method="DOP853", rtol=1e-11, atol=1e-12, dense_output=True,
                        max_step=(end - start) / 50)
        out[inside] = sol.sol(times[inside]).T
        z = sol.y[:, -1]
    return out


CASES = [(1, quarter_1mass_eom, road) for road in ROADS] + \
        [(2, quarter_2mass_eom, road) for road in ROADS]


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("masses", "eom", "road"), CASES,
                         ids=[f"{m}mass-{r}" for m, _e, r in CASES])
def test_a_students_linear_function_is_drawn_exactly(masses, eom, road):
    v, r = _explored(masses, eom, road)
    Z = _reference(masses, eom, road, v, r["t"])
    assert np.abs(r["xs"] - Z[:, 0]).max() < 1e-7  # [m]: a pixel is ~3 mm
    if masses == 2:
        assert np.abs(r["xu"] - Z[:, 2]).max() < 1e-7
    args = (9.8, v["m"], v["K"], v["c"]) if masses == 1 else \
        (9.81, v["mu"], v["ms"], v["K"], v["kt"], v["c"])
    acc = np.array([eom(t, z, *args, road=ROADS[road][1])[1]
                    for t, z in zip(r["t"], Z, strict=True)])
    assert np.abs(r["acc"] - acc).max() < 1e-5 * np.abs(acc).max()


NOT_THE_HANDOUTS = {  # each run as written: the reference is the function's own solve
    "gravity upwards": gravity_upwards,
    "a progressive spring": progressive_spring,
    "a bump stop": bump_stop,
    "a second step of its own at 6 s": second_step_of_its_own,
    "a short bump of its own": a_bump_of_its_own,
}


@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", sorted(NOT_THE_HANDOUTS))
def test_a_function_that_is_not_the_handouts_is_drawn_as_written(name):
    eom = NOT_THE_HANDOUTS[name]
    v, r = _explored(2, eom, "ideal step")
    Z = _reference(2, eom, "ideal step", v, r["t"])
    _v, handouts = _explored(2, quarter_2mass_eom, "ideal step")
    # ode45's accuracy (rtol 1e-3) where it is solved step by step: far below a pixel
    assert np.abs(r["xs"] - Z[:, 0]).max() < 5e-4
    assert np.abs(handouts["xs"] - Z[:, 0]).max() > 5e-3  # and the difference shows


@pytest.mark.timeout(60)
def test_a_linear_function_is_called_about_once_per_point_shown():
    """The exact solve calls the function once per output time and a few times more; the
    step-by-step solve called it ~2800 times (ode45's stages and the acceleration)."""
    calls = []

    def counted(t, z, g, mu, ms, K, kt, c, road=None):
        calls.append(t)
        return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road)

    def counted_nonlinear(t, z, g, mu, ms, K, kt, c, road=None):
        calls.append(t)
        return progressive_spring(t, z, g, mu, ms, K, kt, c, road)

    _v, r = _explored(2, counted, "ideal step")
    assert r["t"].size <= len(calls) <= r["t"].size + 20
    calls.clear()
    _explored(2, counted_nonlinear, "ideal step")
    assert len(calls) > 2 * r["t"].size  # a nonlinear one is solved step by step


@pytest.mark.timeout(60)
def test_a_write_into_z_is_still_explained():
    def writes(t, z, g, mu, ms, K, kt, c, road=None):
        z[0] = z[0] + 0.0
        return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road)

    e = explore.quarter_car(eom_2mass=writes).explorer
    assert e.error is not None and "wrote into its input z" in e.error


@pytest.mark.timeout(60)
def test_complex_values_are_still_refused():
    def complex_values(t, z, g, mu, ms, K, kt, c, road=None):
        return quarter_2mass_eom(t, z, g, mu, ms, K, kt, c, road) + 0j

    e = explore.quarter_car(eom_2mass=complex_values).explorer
    assert e.error is not None and "complex values" in e.error
