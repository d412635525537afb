"""check_answer: the numbers the notebooks ask for, checked without giving them away.

The right values here come from independent sources: closed forms, the exact
invariant m R Vx + J omega (Task 3.2 stops at 700/81 s), or scipy's LSODA at
tight tolerances, never from vdlab's own answer.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from session_tests import corpora, corpus

from vdlab.exercises import ANSWERS, Answer, Value, check_answer, register_answer
from vdlab.exercises._answers import REGISTRY
from vdlab.sessions.pendulum.pendulum import PARAMETERS as PENDULUM
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_2MASS
from vdlab.sessions.quarter_car.roads import PARAMETERS as ROADS
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING

# Every session's INDEPENDENT (tests/sessions/<name>/corpus.py): name -> the right values,
# from outside vdlab's answers. A new session's answers need no line here.
INDEPENDENT = {name: right for c in corpora().values() for name, right in c.INDEPENDENT.items()}
_PENDULUM, _TYRE = corpus("pendulum"), corpus("tyre")
_period_measured, _wheel = _PENDULUM.period_measured, _TYRE.wheel_rhs
_drive, _stop = INDEPENDENT["task3.1_drive"], INDEPENDENT["task3.2_stop"]
HANDOUT_ANSWERS = tuple(ANSWERS)


def test_every_answer_has_an_independent_reference():
    assert set(HANDOUT_ANSWERS) <= set(INDEPENDENT)
    given = [name for c in corpora().values() for name in c.INDEPENDENT]
    assert len(given) == len(set(given)), "an answer has references in two sessions' corpora"


def test_task_3_2_stops_when_the_invariant_says():
    """m R Vx + J omega falls at the rate |T|: car and wheel stop together at 700/81 s."""
    assert _stop()[0] == pytest.approx(700 / 81, rel=1e-8)


def _shown(values) -> list[str]:
    texts = []
    for v in values:
        texts += [f"{v:.4g}", f"{v:.3g}", f"{v:.2f}", f"{v:.1f}", f"{abs(v):.3g}"]
    return texts


@pytest.mark.parametrize("name", HANDOUT_ANSWERS)
def test_right_values_pass_and_the_tolerance_is_stated(name):
    right = INDEPENDENT[name]()
    answer = ANSWERS[name]
    inside = [v * (1 + 0.5 * s.rtol) for v, s in zip(right, answer.values, strict=True)]
    result = check_answer(name, *inside)
    assert result.passed, result.message
    assert "Well done" in result.message
    assert f"±{answer.values[0].rtol * 100:g} %" in result.message


@pytest.mark.parametrize("name", HANDOUT_ANSWERS)
@pytest.mark.parametrize("factor, words", [
    (1.03, ("a little too large", "(by less than 10 %)")), (0.95, ("a little too small",)),
    (1.3, ("is too large",)), (0.7, ("is too small",)),
    (2.5, ("far too large", "(more than twice the right size)")),
    (0.2, ("far too small", "(less than half the right size)")),
])
def test_wrong_values_say_how_they_are_off_without_the_answer(name, factor, words):
    right = INDEPENDENT[name]()
    wrong = [right[0] * factor, *right[1:]]
    result = check_answer(name, *wrong)
    assert not result.passed
    if name == "abs_threshold_x" and factor == 1.3:  # the locked wheel skids 1.30 times as far
        assert "is the locked wheel's distance" in result.message
        return
    assert all(w in result.message for w in words), result.message
    if right[0] < 0:  # a position below zero: "too large" means too far down
        assert " in size" in result.message
    assert ANSWERS[name].values[0].name in result.message
    for text in _shown(right):
        assert text not in result.message
    assert "allows ±" in result.message


@pytest.mark.parametrize("name, change, words", [
    ("task3.1_drive", lambda x, Vx: (x, 3.6 * Vx), "is it in km/h?"),
    ("task3.1_drive", lambda x, Vx: (100 * x, Vx), "is it in centimetres?"),
    ("rest_1mass", lambda x: (-x,), "has the wrong sign (its size is right)"),
    ("rest_1mass", lambda x: (1000 * x,), "is it in millimetres?"),
    ("rest_2mass", lambda xs, xu: (xs + ROADS["height"].default, xu),
     "is where the body rests after the road step"),
    ("rest_2mass", lambda xs, xu: (xs, -PARAMETERS_2MASS["mu"].default
                                   * PARAMETERS_2MASS["g"].default
                                   / PARAMETERS_2MASS["kt"].default),
     "counts only the wheel's weight"),
    ("rest_2mass", lambda xs, xu: (xu, xs), "Your values are in the wrong order"),
    ("pendulum_period", lambda T: (2 * math.pi / T,), "is the angular frequency"),
    ("pendulum_period", lambda T: (T / (2 * math.pi),), "divided by 2π"),
    ("pendulum_period", lambda T: (T / 2,), "is half a period"),
    ("task4_period", lambda T: (_period_measured(2.0),), "is the 2 m pendulum's period"),
    ("task4_period", lambda T: (2 * math.pi * math.sqrt(0.5 / 9.81),), "small-angle formula"),
    ("task4_period", lambda T: (_period_measured(0.5, b=1.0),), "period with friction"),
    ("task2.3_swap", lambda x1, xs2: (x1, xs2 * 1000), "is it in millimetres?"),
])
def test_known_slips_are_named(name, change, words):
    result = check_answer(name, *change(*INDEPENDENT[name]()))
    assert not result.passed
    assert words in result.message, result.message


def test_the_rim_speed_for_the_car_s_speed_is_named():
    x, _ = INDEPENDENT["task3.1_drive"]()
    rhs, R = _wheel(DRIVING, DRIVING["T"].default)
    sol = solve_ivp(rhs, [0, DRIVING["t_end"].default], [0, 0, 0], method="LSODA",
                    rtol=1e-10, atol=1e-10)
    message = check_answer("task3.1_drive", x, sol.y[2, -1] * R).message
    assert "is the wheel's rim speed ω·R" in message


def test_km_per_h_taken_as_m_per_s_is_named():
    """Braking from 100 "m/s": the stop, solved independently, is named as that slip."""
    rhs, R = _wheel(BRAKING, BRAKING["T"].default)

    def stopped(t, z):
        return z[1]

    stopped.terminal, stopped.direction = True, -1
    sol = solve_ivp(rhs, [0, 100], [0, 100, 100 / R], method="LSODA", events=stopped,
                    rtol=1e-10, atol=1e-10)
    message = check_answer("task3.2_stop", sol.t_events[0][0], sol.y_events[0][0][0]).message
    assert message.count("the car starts at 100 m/s") == 2


@pytest.mark.parametrize("values, words", [
    ((None,), "x_rest is None"),
    (("-0.196",), "x_rest is text"),
    ((...,), "Not done yet"),
    ((np.array([-0.1, -0.2]),), "not one number"),
    ((float("nan"),), "not a finite number"),
    ((True,), "not a number"),
    ((), "needs 1 value (x_rest), you gave 0"),
    ((1.0, 2.0), "you gave 2"),
])
def test_bad_values_get_a_message_and_never_raise(values, words):
    result = check_answer("rest_1mass", *values)
    assert not result.passed
    assert words in result.message


def test_a_one_element_array_is_a_number():
    (right,) = INDEPENDENT["rest_1mass"]()
    assert check_answer("rest_1mass", np.array([right])).passed


def test_an_unknown_answer_is_named():
    with pytest.raises(ValueError, match="unknown answer 'task3.2'.*Did you mean"):
        check_answer("task3.2", 1.0, 2.0)


def test_a_new_answer_takes_a_few_lines():
    """An instructor's answer: the period of a mass on a spring, computed when checked."""
    k, m = 100.0, 2.0
    register_answer(Answer(
        name="spring_period", question="The spring's period",
        values=(Value("T", "the period", "s", 0.01),),
        solve=lambda: (2 * math.pi * math.sqrt(m / k),)))
    try:
        assert check_answer("spring_period", 0.8886).passed
        assert "a little too small" in check_answer("spring_period", 0.86).message
    finally:
        REGISTRY.pop("spring_period")


# --------------------------------------------------------------------------------------
# Verdicts the student did not earn (issue 19)
# --------------------------------------------------------------------------------------


@pytest.fixture
def fallbacks():
    """The session's record of fallbacks, emptied before and after the test."""
    from vdlab.exercises import _provenance
    _provenance.FALLBACKS.clear()
    yield _provenance.FALLBACKS
    _provenance.FALLBACKS.clear()


@pytest.mark.timeout(60)
def test_values_computed_with_vdlab_s_stop_are_not_checked(fallbacks, capsys):
    from vdlab.exercises import use_or_reference

    def handout_stop(t, x, Vx):  # Exercise C left blank
        t_stop = ...
        x_stop = ...
        return t_stop, x_stop

    use_or_reference("handout_stop", handout_stop)
    assert "⚠ Using vdlab's reference handout_stop" in capsys.readouterr().out
    result = check_answer("task3.2_stop", *_stop())  # the right values, but vdlab's
    assert not result.passed
    assert "Well done" not in result.message
    assert "not checked" in result.message
    assert "Exercise C (handout_stop) is not done yet" in result.message
    assert "vdlab's stop" in result.message


@pytest.mark.timeout(60)
def test_values_are_checked_again_once_the_student_s_own_function_passes(fallbacks):
    stop_ok = _TYRE.stop_ok

    from vdlab.exercises import use_or_reference

    use_or_reference("handout_stop", None)
    assert not check_answer("task3.2_stop", *_stop()).passed
    use_or_reference("handout_stop", stop_ok)
    assert check_answer("task3.2_stop", *_stop()).passed


@pytest.mark.timeout(60)
def test_task_3_1_with_vdlab_s_wheel_is_not_checked(fallbacks):
    tyre_wraps_vdlab = _TYRE.tyre_wraps_vdlab

    from vdlab.exercises import use_or_reference

    use_or_reference("tyre_forces_eom", tyre_wraps_vdlab)
    message = check_answer("task3.1_drive", *_drive()).message
    assert "Exercise B (tyre_forces_eom) is not your own work" in message
    assert "Well done" not in message


@pytest.mark.timeout(30)
def test_a_period_read_off_the_damped_plot_does_not_pass():
    message = check_answer("pendulum_period", 3.5).message  # the reading
    assert "Well done" not in message
    assert "read off the plot" in message and "compute T from L and g" in message


@pytest.mark.timeout(30)
def test_the_formula_with_g_rounded_passes():
    L = PENDULUM["L"].default
    assert check_answer("pendulum_period", 2 * math.pi * math.sqrt(L / 9.8)).passed


@pytest.mark.timeout(60)
def test_task_3_1_from_matlab_s_one_based_columns():
    rhs, R = _wheel(DRIVING, DRIVING["T"].default)
    sol = solve_ivp(rhs, [0, DRIVING["t_end"].default], [0, 0, 0], method="LSODA",
                    rtol=1e-10, atol=1e-10)
    message = check_answer("task3.1_drive", sol.y[1, -1], sol.y[2, -1]).message  # Z1[-1, 1:3]
    assert "Python counts from 0" in message
    assert "Z1[-1, 0]" in message
