"""Every explorer names whose function it runs (issue 29): vdlab's reference is "vdlab's
reference <name>", never "your", and a student's function is "your <its name>".

After use_or_reference fell back, a notebook hands vdlab's reference to the explorer:
the quarter car said "your quarter_2mass_eom, driven by the road chosen here", the tyre
"your function applies a constant torque" and the pendulum's time limit "Your function
pendulum_eom" while vdlab's ran. The explorers and their equations of motion come from
the registries (vdlab.sessions.SESSIONS, vdlab.exercises.EXERCISES), not a list here.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
import inspect
import io
import itertools

import pytest

import vdlab
from vdlab import explore  # noqa: F401 - first, as a notebook does: its registry imports the explorers
from vdlab.exercises import EXERCISES, reference, use_or_reference
from vdlab.explore.engine import is_vdlab_reference, who_runs, whose
from vdlab.sessions import SESSIONS


def _explorer_eoms() -> list[tuple[str, str, str]]:
    """(session, the model function's argument, exercise name): each session's exercises
    whose reference its explorer's model takes as that argument."""
    found = []
    for session in SESSIONS.values():
        make = _model_function(session.name)
        physics = {session.module(p) for p in session.physics}
        for argument in inspect.signature(make).parameters:
            for name, ex in EXERCISES.items():
                if ex.reference.__module__ not in physics:
                    continue
                try:
                    make(**{argument: ex.reference})
                except TypeError:  # not this argument's signature
                    continue
                found.append((session.name, argument, name))
    return found


def _model_function(session: str):
    s = SESSIONS[session]
    return getattr(importlib.import_module(s.module(s.explorer)), f"{session}_model")


EOMS = _explorer_eoms()
IDS = [f"{s}-{a}" for s, a, _n in EOMS]


def _texts(model) -> list[str]:
    """Every line the model shows about a run: the summary and the reasons controls are
    off, for every combination of its choices, at the table's values."""
    values = {**model.parameters.defaults(), **{c.name: c.default for c in model.choices}}
    out = []
    for options in itertools.product(*(c.values for c in model.choices)):
        v = {**values, **{c.name: o for c, o in zip(model.choices, options, strict=True)}}
        result = model.solve(v)
        out.append(model.summary(v, result))
        if model.disabled is not None:
            out += list(model.disabled(v).values())
    return out


def _student(ref):
    """A student's function under their own name, defined here (not in vdlab)."""
    def my_eom(*args, **kwargs):
        return ref(*args, **kwargs)
    return my_eom


@pytest.mark.timeout(60)
def test_every_session_s_explorer_takes_an_eom():
    assert {s for s, _a, _n in EOMS} == set(SESSIONS)


VDLABS = {  # what a notebook can hand an explorer that is vdlab's, not the student's
    "the exercise's reference": reference,
    "vdlab's top-level function": lambda name: getattr(vdlab, name),
    "a partial of the reference": lambda name: functools.partial(reference(name)),
}


@pytest.mark.timeout(120)
@pytest.mark.parametrize("how", sorted(VDLABS))
@pytest.mark.parametrize(("session", "argument", "name"), EOMS, ids=IDS)
def test_vdlab_s_function_is_vdlab_s_reference_never_yours(session, argument, name, how):
    eom = VDLABS[how](name)
    model = _model_function(session)(**{argument: eom})
    assert model.what == f"vdlab's reference {name}"  # the time limit's words
    for text in _texts(model):
        assert "your" not in text.lower(), text


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("session", "argument", "name"), EOMS, ids=IDS)
def test_a_student_s_function_is_theirs_by_its_own_name(session, argument, name):
    model = _model_function(session)(**{argument: _student(reference(name))})
    assert model.what == "Your function my_eom"
    texts = _texts(model)
    for text in texts:
        assert "vdlab's reference" not in text, text
        assert text.count("my_eom") == text.count("your my_eom") + \
            text.count("your <code>my_eom</code>"), text
    assert any("my_eom" in text for text in texts)  # the explorer says whose it runs


@pytest.mark.timeout(300)
@pytest.mark.parametrize(("session", "argument", "name"), EOMS, ids=IDS)
def test_what_use_or_reference_falls_back_to_is_vdlab_s(session, argument, name):
    """A student's function that only calls vdlab's fails its check: the notebook goes on
    with vdlab's reference, and the explorer says so."""
    with contextlib.redirect_stdout(io.StringIO()) as said:
        eom = use_or_reference(name, _student(reference(name)))
    assert "Using vdlab's reference" in said.getvalue()
    model = _model_function(session)(**{argument: eom})
    assert model.what == f"vdlab's reference {name}"


class _Callable:
    def __call__(self, t, z):
        return z


@pytest.mark.timeout(30)
def test_whose_names_a_function_without_a_name_by_the_name_given():
    assert whose(_Callable(), "pendulum_eom") == "your pendulum_eom"
    assert whose(lambda t, z: z, "pendulum_eom") == "your pendulum_eom"
    assert whose(functools.partial(functools.partial(vdlab.pendulum_eom)), "x") == \
        "vdlab's reference pendulum_eom"
    assert whose(_student(vdlab.pendulum_eom), "pendulum_eom", html=True) == \
        "your <code>my_eom</code>"
    assert not is_vdlab_reference(_Callable()) and is_vdlab_reference(vdlab.pendulum_eom)


@pytest.mark.timeout(30)
def test_the_time_limit_s_words_name_each_function():
    mine = _student(vdlab.pendulum_eom)
    assert who_runs() == who_runs(None, None) == "The solve"
    assert who_runs(mine, vdlab.quarter_2mass_eom) == \
        "Your function my_eom or vdlab's reference quarter_2mass_eom"
    assert who_runs(vdlab.quarter_2mass_eom, mine) == \
        "vdlab's reference quarter_2mass_eom or your function my_eom"
