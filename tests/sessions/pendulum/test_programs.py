"""Session 1's programs and Task 4's period, as the student measures it on their own run.

References: the zero crossings of tight SciPy solves located by events (corpus.py's
period_measured), the damped small-angle period 2 pi / omega_d, and the solution
notebook's own written answer.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from session_tests import corpus  # noqa: E402

from vdlab import measured_period, ode45, pendulum_eom  # noqa: E402
from vdlab.exercises import check_answer, check_program  # noqa: E402
from vdlab.sessions.pendulum.pendulum import PARAMETERS, TASK4  # noqa: E402

C = corpus("pendulum")
g, m, theta0 = (PARAMETERS[p].default for p in ("g", "m", "theta0"))
GRID = np.arange(0, 10 + 0.0125, 0.025)  # the handout's tspan = 0:0.025:10
NOTEBOOK = Path(__file__).parents[3] / "notebooks" / "solutions" / "01_pendulum.ipynb"


@pytest.fixture(autouse=True)
def _no_figures_left():
    yield
    plt.close("all")


def _student_run(L: float, b: float, tspan=GRID):
    """The student's Task 4 run: ode45 at MATLAB's default tolerances (AbsTol 1e-6)."""
    return ode45(lambda t, z: pendulum_eom(t, z, g, L, b, m), tspan, [theta0, 0.0])


def _damped_period(L: float, b: float) -> float:
    wn = math.sqrt(g / L)
    zeta = b / (2 * m * L**2 * wn)
    return 2 * math.pi / (wn * math.sqrt(1 - zeta**2))


@pytest.mark.timeout(60)
@pytest.mark.parametrize("tspan", [GRID, [0, 10]], ids=["0:0.025:10", "[0, 10]"])
def test_task4_with_the_friction_left_on_is_told_so(tspan):
    """Issue 29: with b = 1 the run measured 1.300 s (the solver's noise crossed zero at
    7.288 and 8.070 s) and heard only "a little too small"."""
    t_4, Z_4 = _student_run(TASK4["L"].default, PARAMETERS["b"].default, tspan)
    T_4 = measured_period(t_4, Z_4[:, 0])
    assert T_4 == pytest.approx(C.period_measured(TASK4["L"].default, b=1.0), rel=0.005)
    message = check_answer("task4_period", T_4).message
    assert "is about the period with friction (b = 1 N·m·s/rad)" in message, message


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("L", "b"), [(0.5, 0.0), (0.5, 1.0), (2.0, 1.0), (1.0, 1.0), (3.0, 1.0)])
def test_the_measured_period_is_the_swing_s_on_a_default_tolerance_run(L, b):
    t, Z = _student_run(L, b)
    assert measured_period(t, Z[:, 0]) == pytest.approx(C.period_measured(L, b), rel=0.005)


@pytest.mark.timeout(60)
def test_the_damped_period_is_measured_after_the_swing_has_died_to_the_noise():
    """By 5 s the 0.5 m swing with b = 1 is ~1e-5 rad, under ode45's error: only the
    swings above a thousandth of the release count, and they give 2 pi / omega_d."""
    t, Z = _student_run(0.5, 1.0)
    late = np.abs(Z[t > 5, 0]).max()
    assert late < 1e-3 * theta0  # the part left out is the noise's
    assert measured_period(t, Z[:, 0]) == pytest.approx(_damped_period(0.5, 1.0), rel=0.005)


@pytest.mark.timeout(60)
def test_no_period_where_the_swing_does_not_cross_zero_twice():
    t, Z = _student_run(1.0, 10.0)  # overdamped (zeta = 1.6)
    assert math.isnan(measured_period(t, Z[:, 0]))
    assert math.isnan(measured_period([0.0, 1.0], [0.0, 0.0]))


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("args", "options", "name"), [
    (([0, 1, 2], [1, 0]), {}, "t and theta"), (([0, 1], ["a", "b"]), {}, "theta"),
    (([0, 1], [0, 1]), {"floor": 1.5}, "floor")])
def test_measured_period_names_a_bad_input(args, options, name):
    with pytest.raises((ValueError, TypeError), match=name):
        measured_period(*args, **options)


@pytest.mark.timeout(60)
def test_the_model_answer_says_what_the_student_measures():
    """01's written Task 4 answer gives the 0.5 m pendulum's period with friction; the
    student's run (default tolerances, the notebook's grid) measures that value."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    answer = next(c.source for c in nb.cells if c.metadata.get("nbgrader", {}).get(
        "grade_id") == "task4-answer")
    t, Z = _student_run(0.5, 1.0)
    assert f"stretches to {measured_period(t, Z[:, 0]):.2f} s" in answer


@pytest.mark.timeout(60)
def test_a_run_converted_to_degrees_is_one_mistake_not_three():
    t, Z, fig = C.wrong_output_in_degrees()
    message = check_program("pendulum_task2", t, Z, fig).message
    assert "you converted the solver's output" in message and "•" not in message


@pytest.mark.timeout(60)
def test_task4_s_friction_is_named_by_the_program_check_too():
    t_4, Z_4, fig_4 = C.task4_friction_left_on()
    result = check_program("pendulum_task4", t_4, Z_4, fig_4)
    assert not result.passed
    assert "b = 1 N m s/rad, as in Task 2" in result.message
    assert "b = 0 takes it away" in result.message
