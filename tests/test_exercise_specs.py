"""The exercise specs themselves: their terms, laws and samples are true of the reference,
and a new exercise registered from a spec gets a working checker."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import toy_session

from vdlab.exercises import (
    EXERCISES,
    Exercise,
    Mistake,
    Term,
    check,
    register,
    unregister,
)
from vdlab.exercises._spec import samples_of

HANDOUT_EXERCISES = tuple(EXERCISES)
TERMS = [(name, term) for name in HANDOUT_EXERCISES for term in EXERCISES[name].terms]


def _term(ex: Exercise, term: Term, args: tuple) -> float:
    """The reference's term at args: key·∂f/∂key by a central difference (it is linear)."""
    i = ex.output_names.index(term.entry)
    if term.key is None:
        return float(np.ravel(ex.reference(*args))[i])
    k = ex.params.index(term.key)
    key = float(args[k])
    h = 1e-6 * max(abs(key), 1.0)
    up, down = list(args), list(args)
    up[k], down[k] = key + h, key - h
    return key * float((np.ravel(ex.reference(*up))[i] - np.ravel(ex.reference(*down))[i])
                       / (2 * h))


SCALED = [(n, t) for n, t in TERMS if set(EXERCISES[n].constants) - set(t.other)]


@pytest.mark.parametrize("name, term", SCALED, ids=[f"{n}-{t.entry}-{t.key}" for n, t in SCALED])
def test_each_term_scales_as_its_spec_says(name, term):
    """Scaling one parameter by 1.5 scales the reference's term by 1.5**power."""
    ex = EXERCISES[name]
    checked = 0
    for args in samples_of(ex)[:10]:
        base = _term(ex, term, args)
        if abs(base) < 1e-6:
            continue
        for p in ex.constants:
            if p in term.other:
                continue
            moved = list(args)
            moved[ex.params.index(p)] = args[ex.params.index(p)] * 1.5
            ratio = _term(ex, term, tuple(moved)) / base
            assert ratio == pytest.approx(1.5 ** term.power(p), rel=1e-6), (p, args)
            checked += 1
    assert checked > 0


@pytest.mark.parametrize("name", [n for n in HANDOUT_EXERCISES if EXERCISES[n].properties])
def test_the_reference_obeys_each_law_of_its_spec(name):
    ex = EXERCISES[name]
    for prop in ex.properties:
        for args in samples_of(ex):
            out = np.ravel(np.asarray(ex.reference(*args), dtype=float))
            size = 1 + abs(prop.residual(args, np.zeros_like(out)))
            assert abs(prop.residual(args, out)) <= 1e-9 * size


@pytest.mark.parametrize("name", [n for n in HANDOUT_EXERCISES if EXERCISES[n].parameters])
def test_samples_come_from_the_parameter_tables(name):
    """Every sampled parameter is the handout's value, a value of the handout's check call,
    or inside the table's slider range."""
    ex = EXERCISES[name]
    table = ex.parameters
    call = ex.check_call or ()
    for args in samples_of(ex):
        for p in ex.constants:
            if p not in table:
                continue
            value = args[ex.params.index(p)]
            low, high, _ = table[p].slider
            assert (low <= value <= high or value == table[p].default
                    or value in call), (p, value)


@pytest.mark.parametrize("name", HANDOUT_EXERCISES)
def test_a_spec_has_terms_or_says_why_not(name):
    """Terms are the default; only the branchy exercises (the handout's stop, Session 3's
    ABS law), and those whose entries are no sum of power laws (eigenvalues, a linear
    solve: Session 2's G1 and G2; an event's flags: Session 3's wheel_locks), live on
    hand-written mistakes."""
    ex = EXERCISES[name]
    assert ex.terms or name in ("handout_stop", "abs_torque", "wheel_locks",
                                "natural_frequencies_2mass", "frequency_response")
    for term in ex.terms:
        assert term.sign, f"{name}: {term.words} needs a sign explanation"


# --------------------------------------------------------------------------------------
# A new exercise from a spec: a mass on a spring
# --------------------------------------------------------------------------------------

# The toy session's exercise (tests/toy_session.py): the same spec CONTRIBUTING.md shows.
SPRING = toy_session.EXERCISE.parameters
SPRING_MASS = toy_session.EXERCISE
spring_mass_eom = toy_session.spring_mass_eom


@pytest.fixture()
def spring_exercise():
    register(SPRING_MASS)
    yield "spring_mass_eom"
    unregister("spring_mass_eom")


def test_a_mistake_that_always_raises_is_refused_when_registered():
    """A Mistake calling the reference with a value outside its table's range raises at every
    sample and would never match: register() names it instead."""
    def k_negative(t, z, k, m):  # as a vdlab function would, the table refuses k < 0
        return spring_mass_eom(t, z, SPRING["k"].check(-k), m)

    spec = dataclasses.replace(SPRING_MASS, mistakes=(Mistake(k_negative, "a pushing spring"),))
    with pytest.raises(ValueError, match=r"mistake 1 \('a pushing spring'...\) raises at every "
                                         r"sample, so it never matches: ValueError: k must be"):
        register(spec)
    assert "spring_mass_eom" not in EXERCISES


def test_a_registered_exercise_checks_a_right_answer(spring_exercise):
    def mine(t, z, k, m):
        x, v = z
        return [v, -k * x / m]

    result = check(spring_exercise, mine)
    assert result.passed, result.message
    assert "spring_mass_eom matches the reference at 40" in result.message


@pytest.mark.parametrize("function, expected", [
    (lambda t, z, k, m: [z[1], (k / m) * z[0]],
     "z2dot (the acceleration): the spring term (the one with k) has the wrong sign: the "
     "spring pulls the mass back towards x = 0."),
    (lambda t, z, k, m: [z[1], 0.0 * z[0]],
     "z2dot (the acceleration): the spring term (the one with k) is missing (or k is missing "
     "from it)."),
    (lambda t, z, k, m: [z[1], -(k / m**2) * z[0]],
     "should scale like 1/m, but yours scales like 1/m²: it is divided by m² instead of m. "
     "The acceleration is the force divided by the mass m."),
    (lambda t, z, k, m: [-(k / m) * z[0], z[1]],
     "The entries are in the wrong order: zdot must follow the state z = [x, v]."),
    (lambda t, z, k, m: [z[1], -(100 / 2) * z[0]],
     "use the function's inputs k and m instead of fixed numbers (such as k = 100 and m = 2)"),
    (lambda t, z, k, m: [z[0], -(k / m) * z[0]], "z1dot is the velocity, already in the state z."),
], ids=["sign", "missing", "m squared", "order", "handout numbers", "z1dot"])
def test_a_registered_exercise_explains_wrong_answers(spring_exercise, function, expected):
    result = check(spring_exercise, function)
    assert not result.passed
    assert expected in result.message, result.message


def test_a_broken_law_is_explained_when_nothing_more_specific_is_found(spring_exercise):
    def damped(t, z, k, m):  # an extra damping term the spec knows nothing about
        return [z[1], -(k / m) * z[0] - 0.3 * z[1]]

    message = check(spring_exercise, damped).message
    assert "Your spring does not conserve energy." in message
    assert "should not depend on the velocity v (z2)" in message


def test_registering_checks_the_spec():
    with pytest.raises(ValueError, match="already registered"):
        register(EXERCISES["pendulum_eom"])
    bad = Exercise(name="spring_bad", reference=spring_mass_eom, parameters=SPRING,
                   outputs=SPRING_MASS.outputs, result="", states=SPRING_MASS.states,
                   terms=(Term("z3dot", "q", "a term"),))
    with pytest.raises(ValueError, match=r"no output named 'z3dot'.*'q' is not a parameter"):
        register(bad)
    with pytest.raises(TypeError, match="Exercise spec"):
        register("spring_mass_eom")


def test_unregistered_exercises_are_unknown(spring_exercise):
    unregister(spring_exercise)
    with pytest.raises(ValueError, match="unknown exercise 'spring_mass_eom'"):
        check(spring_exercise, spring_mass_eom)
    assert math.isfinite(len(EXERCISES))  # the registry itself is intact
    assert "pendulum_eom" in EXERCISES


# --------------------------------------------------------------------------------------
# The parts of a spec that keep verdicts honest: scopes, roads, the references' truth
# --------------------------------------------------------------------------------------


SCOPED = [(n, s) for n in HANDOUT_EXERCISES for s in EXERCISES[n].scopes]


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name, scope", SCOPED, ids=[n for n, _ in SCOPED])
def test_each_scope_has_samples_on_both_sides(name, scope):
    """A scope's message needs samples inside it (all right) and outside it (some wrong)."""
    inside = [bool(scope.inside(*args)) for args in samples_of(EXERCISES[name])]
    assert any(inside) and not all(inside)


def _key(args: tuple) -> tuple:
    return tuple(np.round(np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in args]),
                          12))


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", HANDOUT_EXERCISES)
def test_the_hidden_tests_catch_answers_learnt_by_heart(name):
    """A function that knows the visible samples' answers, and nothing else, passes check()
    and fails check(..., hidden=True): the hidden tests use other samples."""
    ex = EXERCISES[name]
    known = {_key(args): np.ravel(np.asarray(ex.reference(*args), dtype=float)).tolist()
             for args in samples_of(ex)}

    def by_heart(*args):
        answer = known.get(_key(args), [0.0] * len(ex.outputs))
        return answer[0] if len(ex.outputs) == 1 else answer

    assert check(name, by_heart).passed
    hidden = check(name, by_heart, hidden=True)
    assert not hidden.passed and "Well done" not in hidden.message
