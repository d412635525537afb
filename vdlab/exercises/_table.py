"""The samples of an exercise, the reference's values there, and partial derivatives.

Everything about vdlab's own functions is worked out once per exercise and cached;
the student's partial derivatives are worked out only when a message needs them.
"""

from __future__ import annotations

import dataclasses
import functools
import inspect
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from vdlab.exercises._run import Budget, bad_as_nan, quietly, run_student, run_trusted
from vdlab.exercises._spec import REGISTRY, Exercise, samples_of
from vdlab.exercises._words import describe
from vdlab.sandbox.student_code import TIME_LIMIT

# the registered exercises and their hidden twins stay; the exercises composed with a
# student's upstream functions (resting_on), one per check, make room in turn
_CACHED = 256

RTOL = 1e-9  # results agree if |yours - reference| <= RTOL |reference| + ATOL (1 + size)
ATOL = 1e-10


@dataclass(frozen=True)
class Table:
    """The samples of an exercise and what the reference and the hand-written mistakes give."""

    samples: list  # argument tuples, in the order of the handout's signature
    cases: list  # a few words for each sample (e.g. "after the road step"), or None
    reference: np.ndarray  # shape (samples, outputs)
    scale: np.ndarray  # shape (samples, 1): 1 + the size of the reference's result
    mistakes: list  # for each hand-written mistake, its values (NaN where it fails)
    changes: list  # for each hand-written mistake, the entries where it differs


@lru_cache(maxsize=_CACHED)
def table(ex: Exercise) -> Table:
    samples = samples_of(ex)
    cases = [ex.case(*args) if ex.case else None for args in samples]
    with quietly():
        ref = np.array([run_trusted(ex, ex.reference, args) for args in samples])
        mistakes = [np.array([run_trusted(ex, m.function, args) for args in samples])
                    for m in ex.mistakes]
    scale = 1 + np.max(np.abs(ref), axis=1, keepdims=True)
    changes = [set(np.flatnonzero(~agree(m, ref, scale).all(axis=0))) for m in mistakes]
    return Table(samples, cases, ref, scale, mistakes, changes)


def agree(a: np.ndarray, b: np.ndarray, scale, rtol: float = RTOL, atol: float = ATOL):
    """Where a and b agree: both close, or both failed (NaN).

    a is judged at its own precision (see ``own_precision``): a student's results
    rounded to 4 decimals, or computed in float32, are right if they are the right
    answer at that precision, not wrong in every term.
    """
    bad_a, bad_b = np.isnan(a), np.isnan(b)
    with np.errstate(invalid="ignore"):
        allowed = rtol * np.abs(b) + atol * scale
        if rtol == RTOL and atol == ATOL and np.ndim(a) == 2 and np.shape(a) == np.shape(b):
            absolute, relative = _precision_tolerances(a, b)
            allowed = allowed + absolute + relative * (np.abs(b) + scale)
        close = np.abs(a - b) <= allowed
    return np.where(bad_a | bad_b, bad_a & bad_b, close)


# --------------------------------------------------------------------------------------
# A result's own precision: rounded to a few decimals, or float32
# --------------------------------------------------------------------------------------

DECIMALS = range(2, 9)  # rounding judged at its precision; 0 or 1 decimals is too coarse
FLOAT32 = 2.0**-17  # float32 carries 2**-24; 128 of those leaves room for its arithmetic


def _at_decimals(x: np.ndarray, d: int) -> bool:
    """Every value is a number of d decimals (as round(x, d) or np.round(x, d) leave it)."""
    return bool(np.all(np.abs(np.round(x, d) - x) <= 1e-12 * np.maximum(1.0, np.abs(x))))


def own_precision(a: np.ndarray, b: np.ndarray) -> tuple[str, int] | None:
    """The precision the values a come at, if coarser than b's: ("decimals", d) when every
    one is rounded to d decimals (2 <= d <= 8, and some need all d), ("float32", 24) when
    every one is a float32 and some are not whole numbers; None otherwise, or if the
    values b (the reference) come at that precision too (then they are compared as
    they are)."""
    x, y = a[np.isfinite(a)], b[np.isfinite(b)]
    if x.size == 0:
        return None
    exact = next((d for d in range(DECIMALS.stop) if _at_decimals(x, d)), None)
    if exact is not None:
        return ("decimals", exact) if exact in DECIMALS and not _at_decimals(y, exact) else None
    if np.all(x.astype(np.float32).astype(float) == x) and not np.all(
            y.astype(np.float32).astype(float) == y):
        return "float32", 24
    return None


def _precision_tolerances(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per output (column): the absolute and relative tolerance its own precision adds."""
    absolute, relative = np.zeros(a.shape[1]), np.zeros(a.shape[1])
    for j in range(a.shape[1]):
        found = own_precision(a[:, j], b[:, j])
        if found == ("float32", 24):
            relative[j] = FLOAT32
        elif found is not None:  # rounding to d decimals moves a value by up to 0.5e-d
            absolute[j] = 0.5 * 10.0 ** -found[1] * (1 + 1e-6)
    return absolute, relative


def precision_words(ex: Exercise, func, seconds: float = TIME_LIMIT) -> str:
    """A pass's note when the results came rounded or in float32: they were judged at that
    precision, and what it costs (ode45 computes with 16 digits)."""
    tab = table(ex)
    budget = Budget(seconds, f"Your {ex.name}")
    rows = []
    with quietly():
        for args in tab.samples:
            values, problem = run_student(ex, func, args, budget)
            if problem:  # it passed: nothing to say about a call that fails now
                return ""
            rows.append(bad_as_nan(values))
    student = np.array(rows)
    notes = []
    for j, output in enumerate(ex.outputs):
        found = own_precision(student[:, j], tab.reference[:, j])
        if found is None:
            continue
        if found[0] == "float32":
            notes.append(f"{output.name} comes in float32 (about 7 digits), so it was checked "
                         f"to a relative {FLOAT32:.1e} only")
        else:
            notes.append(f"{output.name} is rounded to {found[1]} decimals, so it was checked "
                         f"to ±{0.5 * 10.0 ** -found[1]:g} only")
    if not notes:
        return ""
    return (f" (Note: your {'; your '.join(notes)}. Return the values as computed, in "
            "Python's floats (about 16 digits): the code that uses them, ode45 for one, "
            "counts on those digits.)")


def where(ex: Exercise, tab: Table, k: int) -> str:
    return describe(ex, tab.samples[k], tab.cases[k])


# --------------------------------------------------------------------------------------
# Partial derivatives, worked out only when needed
# --------------------------------------------------------------------------------------


class Probe:
    """Partial derivatives of the student's function at every sample, cached.

    A partial derivative is a central difference, (f(p + h) - f(p - h)) / 2h, with
    the same h for the student's function and the reference, so the same function
    gives the same estimate (and for terms linear in p, as most are, it is exact).
    """

    def __init__(self, ex: Exercise, func, tab: Table, budget: Budget) -> None:
        self.ex, self.func, self.tab, self.budget = ex, func, tab, budget
        self.cache: dict = {}

    def call(self, args: tuple) -> np.ndarray | None:
        """The student's values at args (NaN if it fails), None when the time is up."""
        values, problem = run_student(self.ex, self.func, args, self.budget)
        if problem and problem[0] == "timeout":
            return None
        return np.full(len(self.ex.outputs), np.nan) if problem else bad_as_nan(values)

    def student(self, at: tuple) -> np.ndarray | None:
        if at not in self.cache:
            self.cache[at] = partials(self.ex, self.tab.samples, at, self.call)
        return self.cache[at]


def shifted(args: tuple, at: tuple, step: float) -> tuple:
    """args with one input (at = (index,)) or one entry of the state (index, j) moved."""
    args = list(args)
    if len(at) == 1:
        args[at[0]] = args[at[0]] + step
    else:
        z = np.array(args[at[0]], dtype=float)
        z[at[1]] += step
        args[at[0]] = z
    return tuple(args)


def partials(ex: Exercise, samples, at: tuple, call) -> np.ndarray | None:
    """d(result)/d(one input) at every sample; None if the function ran out of time."""
    rows = []
    for args in samples:
        value = args[at[0]] if len(at) == 1 else args[at[0]][at[1]]
        h = 1e-5 * max(abs(float(value)), 1.0)
        up, down = call(shifted(args, at, h)), call(shifted(args, at, -h))
        if up is None or down is None:
            return None
        rows.append((up - down) / (2 * h))
    return np.array(rows)


@lru_cache(maxsize=8 * _CACHED)
def trusted_partials(ex: Exercise, which: int, at: tuple) -> np.ndarray:
    """Partials of the reference (which = -1) or of hand-written mistake number `which`."""
    func = ex.reference if which < 0 else ex.mistakes[which].function
    with quietly():
        return partials(ex, table(ex).samples, at, lambda a: run_trusted(ex, func, a))


def same_slope(a: np.ndarray, b: np.ndarray, scale) -> np.ndarray:
    """Where two partial derivatives agree (looser than results: they are estimates)."""
    return agree(a, b, scale, rtol=1e-6, atol=1e-8)


def only_in_cases(ex: Exercise, tab: Table, wrong: np.ndarray) -> str:
    """' It is wrong only in ...' if the mistake shows up in some cases only."""
    cases = [c for c in dict.fromkeys(tab.cases) if c]  # each case once, in order
    bad = [c for c in cases if any(wrong[k] for k, tc in enumerate(tab.cases) if tc == c)]
    if not cases or len(bad) == len(cases) or len(bad) > 2:  # more would not help
        return ""
    these = "this case" if len(bad) == 1 else "these cases"
    return f" It is wrong only in {these}: {'; '.join(bad)}.{ex.case_hint}"


# --------------------------------------------------------------------------------------
# Independent points: a function graded on its own work, given the student's upstream
# --------------------------------------------------------------------------------------


def called_names(func, names) -> tuple[str, ...]:
    """Which of ``names`` the student's ``func`` calls by name: its code uses the name and
    its module's globals define a function of that name (read there, nothing changed).
    Data a grading kernel can send with the function (sealed grading)."""
    inner = inspect.unwrap(getattr(func, "func", func))  # (partial, functools.wraps)
    code = getattr(inner, "__code__", None)
    used = set(code.co_names) if code is not None else set()
    scope = getattr(inner, "__globals__", {})
    return tuple(n for n in names if n in used and callable(scope.get(n)))


def upstream_functions(ex: Exercise, func) -> dict[str, Callable]:
    """The student's functions of ex.rests_on that ``func`` calls, by name. A function
    called from another process (sealed grading) brings them as ``vdlab_upstream``,
    {name: the student's function of that name, called there}; a local one has them in
    its globals."""
    if not ex.rests_on:
        return {}
    remote = getattr(func, "vdlab_upstream", None)
    if isinstance(remote, dict):
        return {n: remote[n] for n in ex.rests_on if callable(remote.get(n))}
    scope = getattr(inspect.unwrap(getattr(func, "func", func)), "__globals__", {})
    return {n: scope[n] for n in called_names(func, ex.rests_on)}


def _students(up: Exercise, func: Callable, seconds: float) -> Callable:
    """The student's upstream function as the composed reference calls it: in the
    sandbox, all its calls within ``seconds``; a failure raises (its values are NaN)."""
    budget = Budget(seconds, f"Your {up.name}")

    def call(*args):
        values, problem = run_student(up, func, args, budget)
        if problem:
            raise ValueError(f"{up.name}: {problem[1]}")
        return values[0] if len(values) == 1 else values

    return call


def resting_on(ex: Exercise, func, seconds: float = TIME_LIMIT) -> tuple[Exercise, tuple]:
    """The exercise to compare ``func`` with, and the upstream exercises it rests on that
    are not right: ``ex`` and () if func calls no student's upstream function that differs
    from vdlab's at the samples; otherwise ``ex`` with the reference ``ex.given`` of the
    student's own upstream functions, so one mistake upstream costs only its own points."""
    theirs = upstream_functions(ex, func)
    if not theirs:
        return ex, ()
    tab = table(ex)
    wrong = {}
    for name, upstream in theirs.items():
        composed = _composed(ex, {name: _students(REGISTRY[name], upstream, seconds)})
        if not agree(table(composed).reference, tab.reference, tab.scale).all():
            wrong[name] = upstream
    if not wrong:
        return ex, ()
    students = {n: _students(REGISTRY[n], f, seconds) for n, f in wrong.items()}
    return _composed(ex, students), tuple(wrong)


def _composed(ex: Exercise, upstream: dict[str, Callable]) -> Exercise:
    """ex with its reference, and each hand-written mistake that takes the rests_on
    keywords too (a mistake in the formula, not in the upstream), given ``upstream``."""
    references = {n: REGISTRY[n].reference for n in ex.rests_on}
    reference = functools.partial(ex.given, **{**references, **upstream})
    functools.update_wrapper(reference, ex.reference)  # (its name and signature's inputs)
    mistakes = tuple(
        dataclasses.replace(m, function=functools.partial(m.function, **upstream))
        if _takes(m.function, upstream) else m for m in ex.mistakes)
    return dataclasses.replace(ex, reference=reference, mistakes=mistakes, rests_on=())


def _takes(function: Callable, keywords: dict) -> bool:
    try:
        parameters = inspect.signature(function).parameters
    except (TypeError, ValueError):
        return False
    return all(k in parameters and parameters[k].kind is parameters[k].KEYWORD_ONLY
               for k in keywords)


def upstream_words(ex: Exercise, func) -> str:
    """What a pass adds when func rests on an upstream exercise that is not right."""
    _ex, wrong = resting_on(ex, func)
    if not wrong:
        return ""
    titles = " and ".join(f"your {REGISTRY[n].title}" for n in wrong)
    them = "it" if len(wrong) == 1 else "them"
    return (f", given {titles}, which {'is' if len(wrong) == 1 else 'are'} not right yet: "
            f"your own equations are right, and {ex.name} is graded on them alone. Fix "
            f"{them} with {'its' if len(wrong) == 1 else 'their'} own check, and the runs "
            f"that use {ex.name} will be right too")
