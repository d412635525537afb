"""Task 2.3's check sees the dynamics (issue 29).

It checked the one-mass body's position at 10 s on the step road: the rest position
0.15 - mg/K = -0.0460 m whatever c is and whether the damper's kick is kept, so a run
on step_road(rise_time=0.01), one with the kick dropped and one with g = 9.81 all
passed. It now checks the body's peak acceleration after the 10 ms step, the damper's
kick c·ydot/m: the wrong programs of the corpus each get the message naming their
mistake, the right ones pass in several styles.
"""

from __future__ import annotations

import pytest
from session_tests import corpus

from vdlab.exercises import check_answer

C = corpus("quarter_car")


@pytest.mark.timeout(120)
@pytest.mark.parametrize("program", C.SWAP_RIGHT, ids=lambda f: f.__name__)
def test_right_programs_pass(program):
    result = check_answer("task2.3_swap", *program())
    assert result.passed, result.message


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("program", "words"), C.SWAP_WRONG,
                         ids=[f.__name__ for f, _ in C.SWAP_WRONG])
def test_wrong_programs_are_told_their_mistake(program, words):
    result = check_answer("task2.3_swap", *program())
    assert not result.passed
    assert words in result.message, result.message
    assert "a_peak_1" in result.message


@pytest.mark.timeout(120)
@pytest.mark.parametrize("c", [1400.0, 2100.0, 3500.0, 5600.0])
def test_the_checked_number_depends_on_c(c):
    """Another damping coefficient gives another kick: it fails (the old value did not)."""
    a_peak, xs_end = C._kick_vdlab_ode45(C.quarter1_ok_road, C._smooth(), c=c)
    assert not check_answer("task2.3_swap", a_peak, xs_end).passed
