"""The quarter-car explorer names whose function it runs (issue 29).

After use_or_reference fell back, notebook 02 hands vdlab's reference to
vdlab.explore.quarter_car(eom_1mass=eom1r, eom_2mass=eom2r): the explorer said "your
quarter_2mass_eom, driven by the road chosen here" while it ran vdlab's.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

import vdlab
from vdlab import explore  # noqa: F401 - first, as a notebook does: its registry imports the explorer
from vdlab.exercises import reference
from vdlab.sessions.quarter_car.explorer import PARAMETERS, quarter_car_model

VALUES = {**PARAMETERS.defaults(), "road": "step"}
STEP, SINE = vdlab.step_road(), vdlab.sine_road()


def student_2mass(t, z, g, mu, ms, K, kt, c, road=STEP):
    y, _ = road(t)
    s = K * (z[0] - z[2]) + c * (z[1] - z[3])
    return np.array([z[1], -g - s / ms, z[3], -g - kt / mu * (z[2] - y) + s / mu])


def student_1mass(t, z, g, m, K, c, road=SINE):
    y, ydot = road(t)
    return np.array([z[1], -g - K / m * (z[0] - y) - c / m * (z[1] - ydot)])


VDLABS = {  # what a notebook can hand the explorer that is vdlab's, not the student's
    "the exercise's reference": lambda n: reference(f"quarter_{n}mass_eom"),
    "vdlab's top-level function": lambda n: getattr(vdlab, f"quarter_{n}mass_eom"),
    "a partial of the reference": lambda n: functools.partial(reference(f"quarter_{n}mass_eom")),
}


@pytest.mark.timeout(60)
@pytest.mark.parametrize("how", sorted(VDLABS))
@pytest.mark.parametrize("masses", [1, 2])
def test_vdlab_s_reference_is_called_vdlab_s_reference_never_yours(masses, how):
    eom = VDLABS[how](masses)
    model = quarter_car_model(**{f"eom_{masses}mass": eom})
    line = model.summary({**VALUES, "masses": masses}, {})
    assert f"vdlab's reference <code>quarter_{masses}mass_eom</code>" in line, line
    assert "your" not in line.lower(), line
    assert model.what == f"vdlab's reference quarter_{masses}mass_eom", model.what


@pytest.mark.timeout(60)
@pytest.mark.parametrize("masses, eom", [(1, student_1mass), (2, student_2mass)])
def test_a_student_s_function_is_theirs(masses, eom):
    from vdlab.exercises import use_or_reference

    passed = use_or_reference(f"quarter_{masses}mass_eom", eom)  # wrapped, as in the notebook
    model = quarter_car_model(**{f"eom_{masses}mass": passed})
    line = model.summary({**VALUES, "masses": masses}, {})
    assert line.startswith(f"your <code>{eom.__name__}</code>"), line
    assert "vdlab" not in line, line
    assert model.what == f"Your function {eom.__name__}", model.what


@pytest.mark.timeout(60)
def test_one_of_each_is_named_each_in_the_time_limit_s_words():
    model = quarter_car_model(eom_1mass=student_1mass, eom_2mass=reference("quarter_2mass_eom"))
    assert model.what == "Your function student_1mass or vdlab's reference quarter_2mass_eom"
    line = model.summary({**VALUES, "masses": 2}, {})
    assert "vdlab's reference <code>quarter_2mass_eom</code>" in line
