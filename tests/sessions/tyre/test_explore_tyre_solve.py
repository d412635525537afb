"""The tyre explorer's solve against an independent one: the handout's values, the stiff corners.

vdlab's own wheel equations are solved with LSODA from the first step
(``integrate(..., stiff=True)``); a student's function with the course's
solver. The reference is the handout's equations written out again here and
solved by SciPy's BDF at rtol 1e-10
(the slip ratio from tests/handout_code.py). Where car and wheel come to rest
together the slip is 0/0 and the reference's steps shrink without end short
of Vx = 0, so it stops at Vx = 1 um/s: a millionth of a second before the
stop at these decelerations, far inside the tolerances below.

Tolerances (the explorer's rtol is 1e-4): the stop time within 1 ms, the
stopping distance within 1e-3 of itself, Vx and omega R within 1e-3 of the
curve's largest magnitude (+1 mm/s): under a pixel of the speed panel.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from handout_code import handout_slip
from scipy.integrate import solve_ivp

import vdlab
from vdlab import explore
from vdlab.explore.solve import integrate
from vdlab.ode.solver import event
from vdlab.sessions.tyre.explorer import tyre_model
from vdlab.sessions.tyre.tyre import BRAKING

REFERENCE_STOP = 1e-6  # [m/s] the reference ends here (see the module's docstring)

# The handout's values, each slider's stiff end, and the corners of T, B and D.
CASES = {
    "handout": {},
    "B at its largest": {"B": 20.0},
    "B = 4 (was the slowest)": {"B": 4.0},
    "hard brake, stiff tyre": {"T": -1500.0, "B": 20.0, "D": 6000.0},
    "hard drive, stiff tyre": {"T": 1500.0, "B": 20.0, "D": 6000.0},
    "the wheel locks": {"T": -1500.0, "B": 0.01, "D": 6000.0},
    "C at its largest": {"C": 1.95, "D": 6000.0},
    "small J": {"J": 0.1, "B": 20.0},
    "slip in percent, stiffest": {"slip": "percent", "B": 1.0},
    "1 km/h": {"V0": 1 / 3.6},
    "from rest": {"V0": 0.0},
    "driving": {"T": 300.0},
}


def handout_eom(t, z, m, J, R, B, C, D, T, scale):
    """Eq. 3.9 with the handout's slip ratio (its if/elseif chain), independent of vdlab."""
    _x, Vx, omega = z
    fx = -D * math.sin(C * math.atan(B * scale * handout_slip(Vx, omega, R)))
    return [Vx, fx / m, (T - R * fx) / J]


def values(**changes) -> dict:
    return {**BRAKING.defaults(), "slip": "ratio", **changes}


def reference(v: dict):
    m, J, R, B, C, D, T = (v[k] for k in "mJRBCDT")
    scale = 100.0 if v["slip"] == "percent" else 1.0

    def stopped(_t, z, *_args):
        return z[1] - REFERENCE_STOP

    stopped.terminal, stopped.direction = True, -1
    braking = T < 0 and v["V0"] > 0
    sol = solve_ivp(handout_eom, (0.0, v["t_end"]), [0.0, v["V0"], v["V0"] / R],
                    method="BDF", rtol=1e-10, atol=1e-12, args=(m, J, R, B, C, D, T, scale),
                    events=stopped if braking else None, dense_output=True)
    assert sol.success, sol.message
    return sol


@pytest.mark.parametrize("case", list(CASES))
def test_the_tyre_solve_matches_a_tight_independent_solve(case):
    v = values(**CASES[case])
    r = tyre_model().solve(v)
    ref = reference(v)
    assert r["stopped"] == (ref.status == 1)
    times = np.linspace(0.0, v["t_end"], 401)
    if r["stopped"]:
        assert r["t"][-1] == pytest.approx(ref.t[-1], abs=1e-3)
        assert r["x"][-1] == pytest.approx(ref.y[0, -1], rel=1e-3, abs=1e-3)
        assert abs(r["Vx"][-1]) < 1e-9  # the output ends at the event point itself
        grid = r["t"][:-1]
        assert np.array_equal(grid, times[times < r["t"][-1]])
    else:
        grid = r["t"]
        assert np.array_equal(grid, times)
    inside = grid[grid <= ref.t[-1]]
    z = ref.sol(inside)
    n = inside.size
    for key, exact in (("Vx", z[1]), ("wR", z[2] * v["R"]), ("x", z[0])):
        error = np.abs(r[key][:n] - exact).max()
        assert error <= 1e-3 * np.abs(exact).max() + 1e-3, (key, error)


@pytest.mark.parametrize("case", ["handout", "hard brake, stiff tyre", "the wheel locks",
                                  "hard drive, stiff tyre", "from rest"])
def test_the_momentum_changes_at_exactly_the_rate_T(case):
    """m R Vx + J omega = m R V0 + J omega0 + T t, whatever the tyre does (vdlab.tyre)."""
    v = values(**CASES[case])
    r = tyre_model().solve(v)
    m, J, R, T, V0 = (v[k] for k in ("m", "J", "R", "T", "V0"))
    momentum = m * R * r["Vx"] + J * r["wR"] / R
    start = m * R * V0 + J * V0 / R
    assert np.abs(momentum - (start + T * r["t"])).max() <= 1e-6 * max(start, abs(T))


def test_a_stiff_tyre_that_holds_the_brake_stops_when_the_invariant_says():
    """B = 20 and D = 6 kN hold T = -1500: car and wheel stop at V0 (m R + J/R) / |T|."""
    v = values(T=-1500.0, B=20.0, D=6000.0)
    r = tyre_model().solve(v)
    assert r["stopped"]
    t_stop = v["V0"] * (v["m"] * v["R"] + v["J"] / v["R"]) / 1500.0
    assert r["t"][-1] == pytest.approx(t_stop, rel=1e-4)
    assert abs(r["wR"][-1]) < 1e-3 * v["V0"]  # the wheel was rolling: it stops too


def test_a_students_function_gives_the_same_curves_at_a_stiff_corner():
    """A student's tyre_forces_eom goes through the course's solver: the same curves."""
    def mine(t, z, m, J, R, B, C, D, T, slip="ratio"):
        return vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T, slip=slip)

    v = values(B=20.0, D=6000.0)
    ours, theirs = tyre_model().solve(v), tyre_model(mine).solve(v)
    assert ours["stopped"] and theirs["stopped"]
    assert theirs["t"][-1] == pytest.approx(ours["t"][-1], abs=1e-3)
    n = min(ours["t"].size, theirs["t"].size) - 1  # the grid, without the event points
    assert np.array_equal(ours["t"][:n], theirs["t"][:n])
    for key in ("Vx", "wR"):
        scale = np.abs(ours[key]).max()
        assert np.abs(ours[key][:n] - theirs[key][:n]).max() <= 1e-2 * scale, key


def _handout_tyre(t, z, m, J, R, B, C, D, T):
    """A student's tyre_forces_eom as notebook 03 has them write it: no slip= argument."""
    return handout_eom(t, z, m, J, R, B, C, D, T, 1.0)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("changes", [{"B": 10.0, "T": 500.0}, {"B": 17.0, "T": 500.0},
                                     {"B": 17.0, "T": -300.0}],
                         ids=["B=10 drive", "B=17 drive", "B=17 brake"])
def test_a_students_tyre_draws_the_physics_not_solver_chatter(changes):
    """Notebook 03 cell 44 with "a realistic tyre": the student's fx is the tight solve's.

    At B = 10, T = +500 N m the rolling wheel's slip relaxes within milliseconds,
    so fx settles where the tyre's force accelerates car and wheel together:
    T / (R + J / (m R)) = 1607 N. ode45 at its stability limit drew 1268-1666 N.
    """
    v = values(**changes)
    r = tyre_model(_handout_tyre).solve(v)
    ref = reference(v)
    grid = r["t"][:-1] if r["stopped"] else r["t"]
    inside = grid[(grid > 0.5) & (grid <= ref.t[-1] - 0.1)]  # after the first slip transient
    z = ref.sol(inside)
    m, J, R, B, C, D, T = (v[k] for k in "mJRBCDT")
    fx_ref = -D * np.sin(C * np.arctan(B * np.array(
        [handout_slip(Vx, w, R) for Vx, w in zip(z[1], z[2], strict=True)]))) / 1000
    fx = r["fx"][np.searchsorted(r["t"], inside)]
    assert np.abs(fx - fx_ref).max() <= 0.01 * D / 1000
    if T > 0:  # driving: the steady force, from momentum alone
        steady = T / (R + J / (m * R)) / 1000
        late = r["t"] > 2.0
        assert np.abs(r["fx"][late] - steady).max() <= 0.005 * steady


def test_the_explorer_shows_the_stiff_corner_solve():
    e = explore.tyre(B=20.0, D=6000.0, T=-1500.0).explorer
    assert e.error is None and e.result["stopped"]
    x, y = e.artists["Vx"].get_data()
    assert np.array_equal(x, e.result["t"]) and np.array_equal(y, e.result["Vx"])
    assert f"{e.result['t'][-1]:.2f} s" in e.summary


# ------------------------------------------------------------------------ integrate(stiff=True)
def _stiff_pair(t, z):
    """z0' = -1e4 (z0 - cos t) (stiff, follows cos t), z1' = 1."""
    return np.array([-1e4 * (z[0] - math.cos(t)), 1.0])


def _stiff_pair_exact(t):
    k = 1e4  # z0(0) = 0: the particular solution plus the decaying start
    particular = k * (k * np.cos(t) + np.sin(t)) / (k * k + 1)
    return np.stack([particular - k * k / (k * k + 1) * np.exp(-k * t), t], axis=1)


def test_stiff_integrate_gives_the_requested_times():
    times = np.linspace(0.0, 5.0, 201)
    sol = integrate(_stiff_pair, times, [0.0, 0.0], stiff=True)
    assert sol.status == 0 and sol.method == "LSODA"
    assert np.array_equal(sol.t, times)
    exact = _stiff_pair_exact(times)
    assert np.abs(sol.Z[1:] - exact[1:]).max() < 1e-3  # t = 0 is z0 itself
    assert sol.nsteps < 500  # ode45 would need some 1e4 steps at its stability limit


@pytest.mark.parametrize("t_event", [2.01, 2.0])  # between output times, and on one
def test_stiff_integrate_ends_at_a_terminal_event_as_ode45_does(t_event):
    times = np.linspace(0.0, 5.0, 201)
    stop = event(lambda t, z: z[1] - t_event, terminal=True, direction=1)
    passes_1 = event(lambda t, z: z[1] - 1.0)  # not terminal: recorded, the solve goes on
    sol = integrate(_stiff_pair, times, [0.0, 0.0], stiff=True, events=[passes_1, stop])
    assert sol.status == 1
    assert sol.t[-1] == pytest.approx(t_event, abs=1e-9)
    assert np.array_equal(sol.t[:-1], times[times < sol.t[-1]])  # each time once
    assert sol.Z[-1, 1] == pytest.approx(t_event, abs=1e-9)
    assert sol.t_events[0] == pytest.approx([1.0], abs=1e-9)
    assert sol.t_events[1] == pytest.approx([t_event], abs=1e-9)
    np.testing.assert_array_equal(sol.ie, [0, 1])


def test_stiff_integrate_respects_an_events_direction():
    times = np.linspace(0.0, 5.0, 201)
    falling = event(lambda t, z: z[1] - 1.0, terminal=True, direction=-1)  # z1 only rises
    sol = integrate(_stiff_pair, times, [0.0, 0.0], stiff=True, events=falling)
    assert sol.status == 0 and sol.t[-1] == 5.0 and sol.t_events[0].size == 0


@pytest.mark.timeout(60)
def test_stiff_integrate_restarts_at_breakpoints_and_never_evaluates_them():
    """LSODA from the start, with a breakpoint: f is never called at it, and the answer holds."""
    seen = []

    def recorded(t, z):
        seen.append(t)
        return _stiff_pair(t, z)

    times = np.linspace(0.0, 1.0, 11)
    sol = integrate(recorded, times, [0.0, 0.0], stiff=True, breakpoints=[0.55])
    assert sol.method == "LSODA" and 0.55 not in seen
    assert np.abs(sol.Z[1:] - _stiff_pair_exact(times)[1:]).max() < 1e-3
