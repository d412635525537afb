"""What an exercise is: the spec an instructor writes, and the registry of all of them.

A spec describes the exercise, not its wrong answers: its inputs (read from the
reference function's signature), what it returns, the terms of each returned
entry and how each term must scale with the parameters, physical laws the right
answer obeys, and hand-written mistakes only for genuine misconceptions
(degrees, the small-angle approximation, the handout's errata, ...). The engine
(_diagnose.py, _terms.py) turns that into messages.

Adding an exercise, step by step (tests/test_exercise_specs.py does it for a mass
on a spring, ``spring_mass_eom(t, z, k, m)``):

1. Write the reference function, with the handout's name and argument order,
   and a ParameterTable with each parameter's handout value and slider range
   (the samples are drawn from those ranges).
2. Describe it: ``Exercise(name, reference, outputs=(Output(...), ...),
   result="zdot with 2 numbers, ...", parameters=TABLE, states=(State(...), ...))``.
3. Name each term of each entry: ``Term("z2dot", "k", "the spring term (the one
   with k)", {"m": -1}, sign="the spring pulls the mass back.")``. The checker
   then tells a wrong sign, a missing term, a wrong divisor ("should scale like
   1/m, but yours scales like 1/m²") and numbers typed in for the inputs.
4. Add a ``Property`` for a law the answer must obey (a momentum balance), and a
   ``Mistake`` only for a misconception the terms cannot name.
5. ``register(spec)``; ``check("spring_mass_eom", f)`` works. Put the handout's
   exercises in the session's spec module (vdlab/sessions/<name>/exercises.py), and
   add right and wrong student answers to tests/sessions/<name>/corpus.py.
"""

from __future__ import annotations

import inspect
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from vdlab.parameters import ParameterTable

__all__ = ["Exercise", "InputCheck", "Mistake", "Output", "Property", "Scope", "State", "Term"]


@dataclass(frozen=True)
class Output:
    """One returned entry: its ``name`` (as in the handout), its ``meaning`` in words, the
    ``hint`` shown when it is wrong and nothing more specific is known, and its SI
    ``unit`` ("m", "-" for a ratio), which decides the unit slips named for it."""

    name: str
    meaning: str
    hint: str = ""
    unit: str = ""


@dataclass(frozen=True)
class State:
    """One entry of the state z: its symbol ("θ"), its words ("the angle θ (z1)") and the
    range it is sampled from (SI units)."""

    symbol: str
    words: str
    low: float
    high: float


@dataclass(frozen=True)
class Term:
    """One term of one returned entry, e.g. the damping term -b/(m L^2) z2 of z2dot.

    entry   the returned entry it belongs to ("z2dot")
    key     the parameter it is proportional to, and only it in this entry ("b");
            None for an answer that is one product (a rest position -m g / K)
    words   how to name it ("the damping term (the one with b)")
    scales  its power of each parameter it is a power law in, besides key:
            {"m": -1, "L": -2} means it scales like b/(m L^2); an omitted parameter
            has power 0, unless it is listed in ``other``
    other   parameters it depends on in another way (R inside the slip ratio)
    sign    why its sign is what it is, for a term of the wrong sign
    notes   a sentence of physics per parameter, for a term that scales wrongly with it
    """

    entry: str
    key: str | None
    words: str
    scales: Mapping[str, float] = field(default_factory=dict)
    other: tuple[str, ...] = ()
    sign: str = ""
    notes: Mapping[str, str] = field(default_factory=dict)

    def power(self, name: str) -> float:
        """The term's power of parameter ``name`` (1 for its key)."""
        return 1.0 if name == self.key else float(self.scales.get(name, 0.0))


@dataclass(frozen=True)
class Property:
    """A law the right answer obeys, e.g. a momentum balance.

    residual(args, out) is zero for the right answer (args: the inputs, in the
    handout's order; out: the returned entries as a float array). ``message``
    explains the law; it is shown when a wrong answer breaks it and nothing more
    specific was found in ``entries``.
    """

    residual: Callable[[tuple, np.ndarray], float]
    message: str
    entries: tuple[str, ...] = ()


@dataclass(frozen=True)
class Scope:
    """A part of the inputs, ``inside(*args) -> bool``, with the ``message`` for an answer
    that is right everywhere inside it and wrong (or fails) somewhere outside: an
    if/elif chain written for forward motion only, say."""

    inside: Callable[..., bool]
    message: str


@dataclass(frozen=True)
class Mistake:
    """A hand-written wrong answer for a genuine misconception, and what to tell about it."""

    function: Callable
    message: str


class InputCheck:
    """More checks for an exercise whose function takes a function as an input (the
    quarter car's road): the samples call it with its default only. The engine asks an
    InputCheck three things; a session's spec module defines what they mean.
    """

    def signature_problem(self, ex: Exercise, func: Callable) -> str | None:
        """A message if ``func`` cannot take the input at all; else None."""
        return None

    def words(self, ex: Exercise, func: Callable) -> str:
        """What check() adds to "matches the reference at 40 samples" ("and on 3 roads")."""
        return ""

    def problem(self, ex: Exercise, func: Callable, budget) -> str | None:
        """A message if ``func``, which matches the reference at the samples, mishandles
        its input; else None. ``budget`` (exercises._run.Budget) is the time it has."""
        return None


@dataclass(frozen=True, eq=False)  # compared and hashed by identity: a cache key
class Exercise:
    """Everything the checker knows about one exercise.

    name        the handout's function name, e.g. "pendulum_eom"
    reference   vdlab's function; its inputs (those without a default) are the exercise's
    outputs     the returned entries, in order
    result      what it returns, in words ("zdot with 2 numbers, [z1dot, z2dot]")
    returns     the handout's return line ("return zdot")
    parameters  the ParameterTable the parameters are sampled from: the handout's
                values and the slider ranges
    states      the entries of the state z (for an equation of motion)
    check_call  the handout's own check call, always among the samples
    terms, properties, mistakes   see Term, Property, Mistake
    samples     samples(rng, exercise) -> [args, ...], instead of the standard ones
    case        case(*args) -> words for the case an input is in, or None
    label, what the notebook's name for it ("Exercise C") and what it computes in a
                word or two ("stop"), for messages about values computed with it
    points      what it is worth when graded (nbgrader's autograded test cell)
    bonus       a going-further exercise: its points are bonus points, counted apart from
                the maximum (its test cell carries ``vdlab.bonus``, as a bonus answer's)
    variants    names of the notebook's other functions graded against this spec, each
                for ``points`` (Exercise 2.3's quarter_1mass_eom_road)
    input_check an InputCheck: what more to check when the function takes a function
                as an input (Exercise 2.3's road), which the samples do not vary; the
                base class (the default) checks nothing more
    name_hints  {name: hint}: what to tell a student whose function uses ``name``
                without defining it ("Work out the road (y and ydot) inside ...")
    scopes      [Scope(...)]: parts of the inputs where a partly right answer is right
    rests_on    names of the upstream exercises whose functions this one calls, each by
                its own name (Exercise B's tyre_forces_eom calls slip_ratio): one mistake
                upstream costs only the upstream exercise's points
    given       the reference written with those upstream functions as keyword inputs,
                ``given(*inputs, slip_ratio=f)``; with the upstream references it is the
                reference. A function that calls a student's upstream function which is
                not right is compared with ``given`` of that function: it is graded on
                its own work (_table.resting_on); so are the hand-written mistakes that
                take the same keyword-only inputs (a mistake in its own formula), while
                those that do not stay as written. Names and functions of vdlab, no
                student code: a grader in another process can pass the student's
                upstream functions, called by name, the same way.
    """

    name: str
    reference: Callable
    outputs: tuple[Output, ...]
    result: str
    returns: str = "return zdot"
    parameters: ParameterTable | None = None
    states: tuple[State, ...] = ()
    check_call: tuple | None = None
    terms: tuple[Term, ...] = ()
    properties: tuple[Property, ...] = ()
    mistakes: tuple[Mistake, ...] = ()
    samples: Callable[[np.random.Generator, Exercise], list] | None = None
    case: Callable[..., str | None] | None = None
    case_hint: str = ""  # added when an entry is wrong in some cases only
    order_note: str = ""  # added to the message about inputs in the wrong order
    tested: str = "random states, times and parameter sets"
    linear: bool = False  # a linear model: say how an entry reacts wrongly to the state
    seed: int = 0
    count: int = 40
    label: str = ""
    what: str = ""
    points: float = 1.0
    bonus: bool = False
    variants: tuple[str, ...] = ()
    input_check: InputCheck = InputCheck()  # the base: no function input, nothing more
    name_hints: Mapping[str, str] = field(default_factory=dict)
    scopes: tuple[Scope, ...] = ()
    rests_on: tuple[str, ...] = ()
    given: Callable | None = None

    @property
    def title(self) -> str:
        """'Exercise C (handout_stop)', or the name alone."""
        return f"{self.label} ({self.name})" if self.label else self.name

    @property
    def params(self) -> tuple[str, ...]:
        """The inputs in the handout's order, from the reference's signature."""
        signature = inspect.signature(self.reference)
        return tuple(p.name for p in signature.parameters.values() if p.default is p.empty)

    @property
    def output_names(self) -> tuple[str, ...]:
        return tuple(o.name for o in self.outputs)

    @property
    def constants(self) -> tuple[str, ...]:
        """The inputs that are parameters (not the time t or the state z)."""
        return tuple(p for p in self.params if p not in ("t", "z"))


# --------------------------------------------------------------------------------------
# Standard samples: the handout's check call, the handout's values, random parameter sets
# --------------------------------------------------------------------------------------

HANDOUT_SAMPLES = 5  # samples at the handout's parameter values


def time_range(ex: Exercise) -> tuple[float, float]:
    """Times are sampled over the handout's run, [0, t_end]."""
    table = ex.parameters
    return 0.0, (table["t_end"].default if table is not None and "t_end" in table else 10.0)


def random_args(ex: Exercise, rng: np.random.Generator, *, handout: bool = False,
                t: float | None = None) -> tuple:
    """One sample of the inputs: the parameters at the handout's values (handout=True) or
    uniform over their slider ranges; a random state and time."""
    values = []
    for name in ex.params:
        if name == "t":
            values.append(float(rng.uniform(*time_range(ex))) if t is None else t)
        elif name == "z":
            values.append(rng.uniform([s.low for s in ex.states], [s.high for s in ex.states]))
        elif handout:
            values.append(ex.parameters[name].default)
        else:
            low, high, _step = ex.parameters[name].slider
            values.append(float(rng.uniform(low, high)))
    return tuple(values)


def check_call(ex: Exercise) -> list[tuple]:
    """The handout's check call as a sample (its lists as arrays), if it has one."""
    if ex.check_call is None:
        return []
    return [tuple(np.array(a, dtype=float) if isinstance(a, list) else a
                  for a in ex.check_call)]


def standard_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    samples = check_call(ex)
    samples += [random_args(ex, rng, handout=True) for _ in range(HANDOUT_SAMPLES)]
    while len(samples) < ex.count:
        samples.append(random_args(ex, rng))
    return samples


def fresh(args: tuple) -> tuple:
    """A copy of the inputs, so no function can change the samples."""
    return tuple(np.array(a) if isinstance(a, np.ndarray) else a for a in args)


def samples_of(ex: Exercise) -> list[tuple]:
    rng = np.random.default_rng(ex.seed)  # fixed: a message does not change from run to run
    return (ex.samples or standard_samples)(rng, ex)


# --------------------------------------------------------------------------------------
# The registry
# --------------------------------------------------------------------------------------

REGISTRY: dict[str, Exercise] = {}


def register(exercise: Exercise, *, replace: bool = False) -> Exercise:
    """Add ``exercise`` to the exercises check() knows; returns it.

    Raises ValueError if the name is taken (pass replace=True to replace it) or if
    the spec does not fit its reference function.
    """
    if not isinstance(exercise, Exercise):
        raise TypeError(f"exercise must be an Exercise spec, got {exercise!r}")
    if exercise.name in REGISTRY and not replace:
        raise ValueError(f"an exercise named {exercise.name!r} is already registered; "
                         "pass replace=True to replace it")
    _check_spec(exercise)
    REGISTRY[exercise.name] = exercise
    return exercise


def unregister(name: str) -> None:
    """Remove the exercise ``name`` (e.g. one a test registered)."""
    REGISTRY.pop(name, None)


def _check_spec(ex: Exercise) -> None:
    """Mistakes in a spec are the instructor's: say which, when it is registered."""
    problems = []
    names = ex.output_names
    for term in ex.terms:
        if term.entry not in names:
            problems.append(f"term {term.words!r}: no output named {term.entry!r}")
        for p in [term.key or "", *term.scales, *term.other, *term.notes]:
            if p and p not in ex.constants:
                problems.append(f"term {term.words!r}: {p!r} is not a parameter of {ex.name}")
    for p in ex.constants:
        if ex.samples is None and (ex.parameters is None or p not in ex.parameters):
            problems.append(f"parameter {p!r} is not in the exercise's ParameterTable, so "
                            "it cannot be sampled: give the table or a samples function")
    if "z" in ex.params and ex.samples is None and not ex.states:
        problems.append("the function takes a state z: describe its entries in states")
    problems += _upstream_problems(ex)
    if problems:
        raise ValueError(f"exercise {ex.name!r}: " + "; ".join(problems))
    problems = _mistakes_that_always_raise(ex)
    if problems:
        raise ValueError(f"exercise {ex.name!r}: " + "; ".join(problems))


def _upstream_problems(ex: Exercise) -> list[str]:
    """rests_on names registered exercises, and given with their references is the reference."""
    if not ex.rests_on:
        return ["given is set but rests_on is empty"] if ex.given is not None else []
    missing = [n for n in ex.rests_on if n not in REGISTRY]
    if missing or ex.given is None:
        return [f"rests_on {missing!r}: register those exercises first" if missing else
                "rests_on is set: give the reference with its upstream functions, given"]
    references = {n: REGISTRY[n].reference for n in ex.rests_on}
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for args in samples_of(ex)[:10]:
            ours = np.asarray(ex.reference(*fresh(args)), dtype=float)
            try:
                theirs = np.asarray(ex.given(*fresh(args), **references), dtype=float)
            except Exception as error:
                return [f"given raises {type(error).__name__}: {error}"]
            if not np.allclose(ours, theirs, rtol=1e-12, atol=1e-12, equal_nan=True):
                return [f"given with the references of {', '.join(ex.rests_on)} is not the "
                        f"reference: {theirs} against {ours}"]
    return []


def _mistakes_that_always_raise(ex: Exercise) -> list[str]:
    """A Mistake that raises at every sample where the reference does not can never match
    a student's function (the checker counts its values as NaN there): say so, with the
    first error, instead of the checker never naming it. (Raising at some samples is
    fine: a student's function divides by zero where its mistake does.)"""
    samples = samples_of(ex)
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # (a mistake may divide by zero: its student's would)
        fine = [args for args in samples if _raises(ex.reference, args) is None]
        problems = []
        for k, mistake in enumerate(ex.mistakes):
            errors = [_raises(mistake.function, args) for args in fine]
            if fine and all(errors):
                problems.append(f"mistake {k + 1} ({mistake.message[:40]!r}...) raises at "
                                f"every sample, so it never matches: {errors[0]}")
    return problems


def _raises(function: Callable, args: tuple) -> str | None:
    """The error ``function(*args)`` raises, in words, or None (on copies of the arrays)."""
    try:
        function(*fresh(args))
    except Exception as error:
        return f"{type(error).__name__}: {error}"
    return None
