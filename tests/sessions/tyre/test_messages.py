"""Session 3's messages from issue 29 that are not a function's (corpus.py has those):
Task 3.2 with the wheel started locked, and sentences that read as sentences."""

from __future__ import annotations

import re

import numpy as np
import pytest
from session_tests import corpus

import vdlab
from vdlab import exercises, ode45
from vdlab.exercises import check, check_answer

m, J, R, B, C, D, T = 300.0, 1.0, 0.3, 0.18, 1.5, 3000.0, -300.0
V0 = 100 / 3.6


@pytest.mark.timeout(120)
def test_task_3_2_with_the_wheel_started_locked_is_told_so():
    """omega0 = 0: the student's ode45 run and handout_stop, as notebook 03 does them."""
    t, Z = ode45(lambda t, z: vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T), [0, 10],
                 [0.0, V0, 0.0])
    t_stop, x_stop = vdlab.handout_stop(t, Z[:, 0], Z[:, 1])
    # the premise, from the invariant m R Vx + J omega = m R V0 + 0 + T t (wheel and car
    # stop together): 1/0.96 of the rolling start's stop, outside the check's 0.5 %
    assert t_stop == pytest.approx(m * R * V0 / abs(T), rel=1e-4)
    result = check_answer("task3.2_stop", t_stop, x_stop)
    assert not result.passed
    assert "the wheel starts locked, omega0 = 0" in result.message, result.message
    assert "too small" not in result.message


@pytest.mark.timeout(120)
def test_the_forward_only_message_of_exercise_b_is_made_of_sentences(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 60.0)
    message = check("tyre_forces_eom", corpus("tyre").tyre_slip_forward_only).message
    assert "forward motion only" in message
    assert not re.search(r"\. [a-z]", message), message  # a sentence starts with a capital


@pytest.mark.timeout(60)
def test_the_scopes_messages_are_made_of_sentences():
    for ex in exercises.EXERCISES.values():
        for scope in ex.scopes:
            assert not re.search(r"\. [a-z]", scope.message), (ex.name, scope.message)
            assert np.char.isupper(scope.message[0])


@pytest.mark.timeout(60)
def test_the_abs_extension_s_mistakes_are_told_and_vdlab_s_law_is_vdlab_s_own():
    """The ABS spec's mistakes are written in extensions.py, which exercises.py imports:
    each is told its own message, not "This is vdlab's own ..."; the reference, in the
    physics module braking.py, still is vdlab's own."""
    from vdlab.sessions.tyre import braking, extensions

    for mistake in extensions.ABS_TORQUE.mistakes:
        message = check("abs_torque", mistake.function).message
        assert message == mistake.message
    own = check("abs_torque", braking.abs_torque)
    assert not own.passed and "This is vdlab's own abs_torque" in own.message
