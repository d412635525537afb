"""Exercise 2.3's road input (vdlab/sessions/quarter_car/road_input.py): every road a
function is checked on must be able to catch a function that ignores it."""

from __future__ import annotations

import numpy as np
import pytest

from vdlab.exercises import EXERCISES
from vdlab.exercises._spec import samples_of
from vdlab.sessions.quarter_car.road_input import RoadInput

ROADS = [(n, words, road) for n, ex in EXERCISES.items() if isinstance(ex.input_check, RoadInput)
         for words, road in ex.input_check.roads]


def test_the_two_models_of_exercise_2_3_have_roads():
    assert {n for n, _w, _r in ROADS} == {"quarter_1mass_eom", "quarter_2mass_eom"}


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name, words, road", ROADS, ids=[f"{n}-{w[:12]}" for n, w, _ in ROADS])
def test_each_extra_road_changes_the_reference_s_answer(name, words, road):
    """A road a function is checked on must tell apart a function that ignores it."""
    ex = EXERCISES[name]
    moved = [not np.allclose(ex.reference(*args, road=road), ex.reference(*args))
             for args in samples_of(ex)]
    assert any(moved), words
