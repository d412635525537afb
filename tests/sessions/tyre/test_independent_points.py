"""Independent points (issue 28, item 3): Exercise B is graded on its own equations.

The student's functions are defined as a notebook defines them: in one namespace, where
tyre_forces_eom calls the student's slip_ratio by name. A slip ratio with its sign
reversed must cost Exercise A only; a tyre_forces_eom with a mistake of its own must still
be told that mistake. The right values come from the handout's equations written here.
"""

from __future__ import annotations

import dataclasses
import math
import textwrap

import numpy as np
import pytest

from vdlab import exercises
from vdlab.exercises import check, register, unregister

SLIP_REVERSED = """
def slip_ratio(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (wR - Vx) / abs(Vx)
    return (wR - Vx) / max(abs(Vx), abs(wR))
"""

SLIP_RIGHT = """
def slip_ratio(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))
"""

EOM = """
def tyre_forces_eom(t, z, m, J, R, B, C, D, T):
    Vx = z[1]
    omega = z[2]
    sx = slip_ratio(Vx, omega, R)
    fx = {fx}
    return np.array([Vx, fx / m, {omegadot}])
"""
RIGHT_FX, RIGHT_OMEGADOT = "-D * np.sin(C * np.arctan(B * sx))", "T / J - (R / J) * fx"


@pytest.fixture(autouse=True)
def _a_check_has_time_to_finish(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 60.0)  # the messages, not the machine


def notebook(slip: str, fx: str = RIGHT_FX, omegadot: str = RIGHT_OMEGADOT) -> dict:
    """A notebook's namespace after the cells of Exercises A and B have run."""
    namespace = {"np": np}
    exec(textwrap.dedent(slip), namespace)
    exec(EOM.format(fx=fx, omegadot=omegadot), namespace)
    return namespace


def handout_eom(slip):
    """Eq. 3.9 and the Magic Formula, written here, with a given slip function."""
    def eom(t, z, m, J, R, B, C, D, T):
        fx = -D * math.sin(C * math.atan(B * slip(z[1], z[2], R)))
        return [z[1], fx / m, T / J - R * fx / J]
    return eom


@pytest.mark.timeout(120)
@pytest.mark.parametrize("hidden", [False, True])
def test_a_reversed_slip_ratio_costs_exercise_a_only(hidden):
    nb = notebook(SLIP_REVERSED)
    slip = check("slip_ratio", nb["slip_ratio"], hidden=hidden)
    assert not slip.passed and "wrong sign" in slip.message
    eom = check("tyre_forces_eom", nb["tyre_forces_eom"], hidden=hidden)
    assert eom.passed, eom.message
    # the pass says what it rests on, and that it is not right yet
    assert "given your Exercise A (slip_ratio), which is not right yet" in eom.message


@pytest.mark.timeout(120)
def test_a_right_slip_ratio_adds_nothing_to_the_pass():
    eom = check("tyre_forces_eom", notebook(SLIP_RIGHT)["tyre_forces_eom"])
    assert eom.passed and "given your" not in eom.message


@pytest.mark.timeout(120)
@pytest.mark.parametrize("slip", [SLIP_REVERSED, SLIP_RIGHT])
@pytest.mark.parametrize(("fx", "omegadot", "expected"), [
    (RIGHT_FX, "T / J - fx / J", "it is missing a factor R"),
    ("D * np.sin(C * np.arctan(B * sx))", "T / J - (R / J) * fx",
     "tyre force fx (the one with D) has the wrong sign"),
    ("-D * np.sin(C * np.tan(B * sx))", RIGHT_OMEGADOT, "arctan"),
])
def test_its_own_mistake_is_still_told(slip, fx, omegadot, expected):
    """With either slip ratio, a mistake in Exercise B's own equations fails with its
    message (worked out against the reference given the student's slip ratio)."""
    result = check("tyre_forces_eom", notebook(slip, fx, omegadot)["tyre_forces_eom"])
    assert not result.passed and expected in result.message, result.message


@pytest.mark.timeout(60)
def test_the_composed_reference_is_the_handouts_equations_with_the_students_slip():
    """What the check compares with: Eq. 3.9 with the student's own slip ratio."""
    from vdlab.exercises._table import resting_on, table
    nb = notebook(SLIP_REVERSED)
    spec = exercises.EXERCISES["tyre_forces_eom"]
    composed, wrong = resting_on(spec, nb["tyre_forces_eom"])
    assert wrong == ("slip_ratio",) and composed is not spec
    expected = handout_eom(nb["slip_ratio"])
    for args, row in zip(table(composed).samples, table(composed).reference, strict=True):
        np.testing.assert_allclose(row, expected(*args), rtol=1e-12, atol=1e-9)
    # with the right slip ratio nothing changes
    assert resting_on(spec, notebook(SLIP_RIGHT)["tyre_forces_eom"]) == (spec, ())


@pytest.mark.timeout(60)
def test_an_inlined_slip_is_graded_as_before():
    """A tyre_forces_eom that works its slip out itself rests on nothing: its wrong slip
    is its own mistake."""
    nb = {"np": np}
    exec(EOM.replace("slip_ratio(Vx, omega, R)", "(omega * R - Vx) / max(abs(Vx), "
                     "abs(omega * R)) if Vx != omega * R else 0.0"), nb)
    assert not check("tyre_forces_eom", nb["tyre_forces_eom"]).passed


@pytest.mark.timeout(60)
def test_a_spec_whose_given_is_not_its_reference_is_refused():
    spec = exercises.EXERCISES["tyre_forces_eom"]

    def wrong_given(t, z, m, J, R, B, C, D, T, *, slip_ratio):
        return spec.given(t, z, m, J, R, B, C, D, 2 * T, slip_ratio=slip_ratio)

    for bad, words in [(dict(given=wrong_given), "is not the reference"),
                       (dict(given=None), "give the reference with its upstream"),
                       (dict(rests_on=("no_such_exercise",)), "register those exercises"),
                       (dict(rests_on=()), "rests_on is empty")]:
        with pytest.raises(ValueError, match=words):
            register(dataclasses.replace(spec, name="tyre_copy", **bad))
        unregister("tyre_copy")


@pytest.mark.timeout(60)
def test_a_function_called_from_elsewhere_brings_its_upstream_by_name():
    """Sealed grading: the judge's stand-in for the student's function has no globals;
    it brings the student's upstream functions by name (vdlab_upstream)."""
    from vdlab.exercises._table import called_names
    nb = notebook(SLIP_REVERSED)
    assert called_names(nb["tyre_forces_eom"], ("slip_ratio", "magic")) == ("slip_ratio",)

    def stand_in(t, z, m, J, R, B, C, D, T):  # what a Remote does: call the student's
        return nb["tyre_forces_eom"](t, z, m, J, R, B, C, D, T)

    assert not check("tyre_forces_eom", stand_in).passed  # no globals to find slip_ratio in
    stand_in.vdlab_upstream = {"slip_ratio": nb["slip_ratio"]}
    result = check("tyre_forces_eom", stand_in)
    assert result.passed and "given your Exercise A (slip_ratio)" in result.message
