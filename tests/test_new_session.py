"""CONTRIBUTING.md's "add a session", end to end, for a toy model (a mass on a spring).

The toy is declared in tests/toy_session.py only through public steps (a
ParameterTable, an equation of motion, an Exercise spec, an explorer Model). From
those it must get a checker that explains mistakes, a live explorer whose sliders
come from its table, and a parameter study with units. The reference curves are
the analytic solution x = x0 cos(sqrt(k/m) t), not vdlab's output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import toy_session

from vdlab.exercises import check, register, unregister
from vdlab.explore import explorer, parameter_study


@pytest.fixture()
def spring_exercise():
    register(toy_session.EXERCISE)
    yield toy_session.EXERCISE.name
    unregister(toy_session.EXERCISE.name)


def _analytic(t, x0: float, k: float, m: float) -> np.ndarray:
    return x0 * np.cos(math.sqrt(k / m) * t)


def test_the_checker_passes_a_right_answer_and_explains_a_sign_error(spring_exercise):
    def right(t, z, k, m):
        x, v = z
        return [v, -k * x / m]

    def wrong_sign(t, z, k, m):
        return [z[1], (k / m) * z[0]]

    assert check(spring_exercise, right).passed
    result = check(spring_exercise, wrong_sign)
    assert not result.passed
    assert "spring term (the one with k) has the wrong sign" in result.message


def test_the_explorer_has_the_tables_sliders_and_follows_them():
    e = explorer(toy_session.MODEL).explorer
    assert list(e.sliders) == ["k", "m", "x0"]
    table = toy_session.PARAMETERS
    assert e.sliders["k"].min == table["k"].slider[0] and e.sliders["k"].max == table["k"].slider[1]
    assert e.sliders["x0"].description.startswith("x0 (mm)")
    e.sliders["k"].value = 400.0
    assert e.error is None
    t, x = e.result["t"], e.result["x"]
    np.testing.assert_allclose(x, _analytic(t, 0.1, 400.0, 2.0), atol=1e-7)


def test_the_parameter_study_overlays_values_with_units():
    fig = parameter_study(toy_session.MODEL, k=[100, 400])
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.lines] == ["k = 100 N/m", "k = 400 N/m"]
    t, x = ax.lines[1].get_data()
    np.testing.assert_allclose(x, _analytic(t, 0.1, 400.0, 2.0), atol=1e-7)
