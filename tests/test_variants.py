"""Numbers of their own (issue 28, item 2): each student's values of the varied parameters.

The values are fixed when a table is built, once per process, so the cases that need a
student of their own run in a fresh Python (``_numbers``) or build their own tables after
setting the environment (``monkeypatch``).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys

import matplotlib
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab import parameters, variants
from vdlab.exercises._answers import Answer, Value, check_values
from vdlab.parameters import Parameter, ParameterTable

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

_LIST = """
import json, vdlab
from vdlab import parameters
import vdlab.exercises  # every session's tables
print(json.dumps({f"{k}: {n}": [p.default, p.handout] for k, t in parameters.TABLES.items()
                  for n, p in t.items() if p.vary is not None}))
"""


def _numbers(**env: str) -> dict[str, list[float]]:
    """{table: name -> [value, handout value]} of every varied parameter, in a fresh Python
    with only ``env`` of vdlab's variables set."""
    clean = {k: v for k, v in os.environ.items()
             if k not in (variants.KEY, variants.STUDENT, variants.HUB_USER)}
    done = subprocess.run([sys.executable, "-c", _LIST], capture_output=True, text=True,
                          env={**clean, "MPLBACKEND": "Agg", **env}, timeout=120, check=True)
    return json.loads(done.stdout)


GRID = (2.0, 4.0, 0.05)  # the test table's L


@pytest.fixture
def course(monkeypatch):
    """A course with a key of its own and a student logged in whose L (on GRID) is not the
    handout's 3 m: ann, or the first of ann1, ann2, ... that has one."""
    for name in (variants.KEY, variants.STUDENT, variants.HUB_USER):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv(variants.KEY, "test-course")
    who = next(w for w in ("ann", *(f"ann{i}" for i in range(1, 100)))
               if variants.pick("L", GRID, w) != 3.0)
    monkeypatch.setenv(variants.HUB_USER, who)
    return who


def _table(title="T"):
    return ParameterTable(title, Parameter("L", 3.0, "m", "length", minimum=0.0, strict=True,
                                           vary=GRID),
                          Parameter("b", 1.0, "N*m*s/rad", "friction", minimum=0.0))


@pytest.mark.timeout(300)
def test_sessions_vary_some_parameters_and_each_student_keeps_theirs():
    handout = _numbers()
    assert handout, "no session varies a parameter"
    assert all(v == h for v, h in handout.values()), "without a course key: the handout's"
    assert _numbers(**{variants.HUB_USER: "ann"}) == handout  # a hub without a course key
    ann = _numbers(**{variants.KEY: "k", variants.HUB_USER: "ann"})
    assert ann == _numbers(**{variants.KEY: "k", variants.HUB_USER: "ann"})
    # the grader's student id comes first: the instructor's hub login is not the student
    assert ann == _numbers(**{variants.KEY: "k", variants.STUDENT: "ann",
                              variants.HUB_USER: "instructor"})
    assert ann != _numbers(**{variants.KEY: "k", variants.HUB_USER: "ben"})
    assert ann != _numbers(**{variants.KEY: "another course", variants.HUB_USER: "ann"})
    assert ann != handout


def test_the_picks_spread_over_the_grid_and_stay_on_it(course):
    grid = variants.grid(2.0, 4.0, 0.05)
    assert len(grid) == 41 and grid[0] == 2.0 and grid[-1] == 4.0 and 2.35 in grid
    picks = [variants.pick("L", (2.0, 4.0, 0.05), f"student{i}") for i in range(400)]
    assert set(picks) <= set(grid)
    counts = [picks.count(v) for v in grid]
    assert min(counts) >= 2 and max(counts) <= 25  # about 10 each: no value favoured


def test_a_table_gives_this_student_their_value_and_keeps_the_handout_s(course):
    table = _table()
    L = table["L"]
    assert L.handout == 3.0 and L.default == variants.pick("L", GRID, course) != 3.0
    assert table["b"].default == table["b"].handout == 1.0  # not varied
    assert table.rows()[0][1] == "3"  # the handout's value, as the text quotes it
    shown = table._repr_markdown_()
    assert "your value" in shown and f"{L.default:g} |" in shown


def test_a_case_s_own_grid_gives_its_own_value(course):
    table = _table()
    case = table.with_defaults("T, case 4", L=0.5, b=0.0, vary={"L": (0.4, 0.8, 0.01)})
    assert case["L"].handout == 0.5 and 0.4 <= case["L"].default <= 0.8
    assert case["L"].default == variants.pick("L", (0.4, 0.8, 0.01), course)
    assert case["b"].default == 0.0 and case["b"].vary is None
    same = table.with_defaults("T, other", b=2.0)  # L not given anew: the student's value kept
    assert same["L"].default == table["L"].default and same["L"].handout == 3.0
    with pytest.raises(ValueError, match="new default"):
        table.with_defaults("T, bad", b=2.0, vary={"L": (2.0, 4.0, 0.1)})


def test_a_grid_must_hold_the_handout_s_value_inside_the_physical_range():
    with pytest.raises(ValueError, match="vary"):
        Parameter("L", 3.0, "m", "length", minimum=0.0, vary=(3.5, 4.0, 0.1))
    with pytest.raises(ValueError, match="vary"):
        Parameter("L", 3.0, "m", "length", minimum=0.0, vary=(-1.0, 4.0, 0.1))


def test_your_numbers_says_whose_and_next_to_the_handout_s(course):
    text = str(parameters.your_numbers(_table()))
    assert course in text and "(3 m)" in text
    os.environ.pop(variants.KEY)  # (restored by monkeypatch)
    assert "handout's numbers" in str(parameters.your_numbers(_table()))
    with pytest.raises(TypeError, match="parameter tables"):
        parameters.your_numbers({"L": 3.0})


def _answer(table) -> Answer:
    L = table["L"].default
    return Answer(name="t_small_test", question="The small-angle period",
                  values=(Value("T", "the period", "s", 0.002),),
                  solve=lambda: (2 * math.pi * math.sqrt(L / 9.81),))


def test_the_handout_s_answer_is_wrong_for_a_student_of_their_own_and_says_why(course):
    table = _table()
    L = table["L"].default
    answer = _answer(table)
    ok, message = check_values(answer, (2 * math.pi * math.sqrt(L / 9.81),))
    assert ok, message
    ok, message = check_values(answer, (2 * math.pi * math.sqrt(3.0 / 9.81),))
    assert not ok and "numbers of your own" in message and "handout's" in message


def test_without_a_course_a_wrong_answer_gets_no_word_on_numbers(monkeypatch):
    monkeypatch.delenv(variants.KEY, raising=False)
    ok, message = check_values(_answer(_table()), (1.0,))
    assert not ok and "numbers of your own" not in message


def _pendulum_run(L: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    """The pendulum from rest at 30°, solved by SciPy at a tight tolerance (not vdlab)."""
    g, m = 9.81, 1.0

    def rhs(t, z):
        return [z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]]

    t = np.linspace(0.0, 10.0, 401)
    sol = solve_ivp(rhs, (0.0, 10.0), [math.radians(30), 0.0], t_eval=t, rtol=1e-10, atol=1e-12)
    return sol.t, sol.y.T


def _figure(t, z):
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True)
    a1.plot(t, z[:, 0])
    a1.set_ylabel("θ (rad)")
    a2.plot(t, z[:, 1])
    a2.set_ylabel("θ̇ (rad/s)")
    a2.set_xlabel("t (s)")
    return fig


@pytest.mark.timeout(120)
def test_a_program_run_with_the_handout_s_numbers_is_told_so():
    from vdlab.exercises import program
    from vdlab.sessions.pendulum.programs import TASK2_PROGRAM

    mine = dataclasses.replace(TASK2_PROGRAM, parameters={**TASK2_PROGRAM.parameters, "L": 2.5},
                               handout={**TASK2_PROGRAM.parameters})
    t, z = _pendulum_run(2.5, TASK2_PROGRAM.parameters["b"])
    ok, message = program.judge(mine, program.describe(t, z, _figure(t, z)))
    assert ok, message
    t, z = _pendulum_run(3.0, TASK2_PROGRAM.parameters["b"])
    ok, message = program.judge(mine, program.describe(t, z, _figure(t, z)))
    assert not ok and "the handout's numbers (L = 3 m), not yours (L = 2.5 m)" in message
    plt.close("all")


def test_a_parameter_two_cases_share_is_listed_once_under_both(course):
    table = _table()
    other = table.with_defaults("T, other", b=2.0)  # shares the student's L
    shown = parameters.your_numbers(table, other)
    assert [(title, p.name) for title, p in shown.rows] == [("T and T, other", "L")]
