"""The engine: compare a student's function with the reference, then find the mistake.

1. Call it at the exercise's samples (_spec.samples_of) and catch what a call can go
   wrong with: an error, None, text, a write into z, a loop that never ends.
   A function resting on a student's upstream function that is not right is compared
   with the reference given that function (_table.resting_on).
2. Right everywhere: done. Otherwise look for the mistake, most specific first:
   a hand-written misconception; entries or state entries in the wrong order;
   errors and NaN; the handout's numbers typed in instead of the inputs; then, for
   each wrong entry, each term of the spec (see _terms.py), how the entry reacts
   to the state and the parameters, and the physical properties it breaks.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

import numpy as np

from vdlab.exercises import _terms
from vdlab.exercises._run import Budget, bad_as_nan, quietly, run_student, run_trusted
from vdlab.exercises._spec import Exercise
from vdlab.exercises._table import (
    Probe,
    Table,
    agree,
    only_in_cases,
    resting_on,
    same_slope,
    table,
    trusted_partials,
    where,
)
from vdlab.exercises._words import and_, entry

_STRUCTURAL = ("not_done", "aliasing", "name", "none", "text", "type", "complex", "shape")


# --------------------------------------------------------------------------------------
# The comparison
# --------------------------------------------------------------------------------------


def compare(ex: Exercise, func, seconds: float) -> str | None:
    """None if func is right, else a message that says what is wrong.

    A function that calls the student's own upstream function (Exercise.rests_on), one
    that is not right, is compared with the reference given that function: its own
    equations are what is graded here."""
    ex, _wrong_upstream = resting_on(ex, func, seconds)
    tab = table(ex)
    budget = Budget(seconds, f"Your {ex.name}")
    count, n = len(tab.samples), len(ex.outputs)
    values = np.full((count, n), np.nan)
    problems = []
    for k, args in enumerate(tab.samples):
        result, problem = run_student(ex, func, args, budget)
        if problem and problem[0] == "timeout":
            return _timeout_message(k, count, seconds, budget) + _switched_off(problem[1])
        problems.append(problem)
        if result is not None:
            values[k] = result

    # 0. Right in part of the inputs only (an if/elif chain for forward motion alone).
    message = _scope_message(ex, tab, values, problems)
    if message:
        return message

    # 1. Problems with what the function returns, in order of importance.
    for kind in _STRUCTURAL:
        found = [k for k, p in enumerate(problems) if p and p[0] == kind]
        if found:
            message = problems[found[0]][1]
            if len(found) < count and kind == "none":
                return (f"Your function returns nothing (None) {where(ex, tab, found[0])}: "
                        "one of its if/elif branches has no return, or no branch fits this "
                        "case.")
            if len(found) < count:  # only for some inputs: say which
                message += f" This happens {where(ex, tab, found[0])}."
            return message

    # 2. The right answer?
    student = bad_as_nan(values)
    right = agree(student, tab.reference, tab.scale)
    if right.all():
        return None

    # 3. A whole-result mistake: a misconception, the same numbers whatever the inputs
    # (typed in), or entries in the wrong order.
    for mistake, theirs in zip(ex.mistakes, tab.mistakes, strict=True):
        if agree(student, theirs, tab.scale).all():
            return mistake.message
    message = _typed_in(ex, tab, student)
    if message:
        return message
    message = _order_message(ex, tab, student)
    if message:
        return message
    message = _uncovered_cases(ex, tab, student, right)
    if message:
        return message

    # 4. Errors and NaN that are no known mistake.
    raised = np.array([p is not None for p in problems])
    if raised.any():
        k = int(np.flatnonzero(raised)[0])
        return f"{problems[k][1]} This happened {where(ex, tab, k)}."
    finite = np.isfinite(values).all(axis=1)
    if not finite.all():
        k = int(np.flatnonzero(~finite)[0])
        i = int(np.flatnonzero(~np.isfinite(values[k]))[0])
        what = "NaN (not a number)" if np.isnan(values[k, i]) else "inf (infinity)"
        return (f"Your function returns {what} for {ex.outputs[i].name} {where(ex, tab, k)}: "
                "look for a division by zero.")

    # 5. The handout's numbers typed in where the inputs belong.
    probe = Probe(ex, func, tab, budget)
    message = _fixed_numbers(ex, tab, probe, right)
    if message:
        return message

    # 6. Which entries are wrong, and why.
    messages = _explain_entries(ex, tab, probe, student, right)
    if len(messages) == 1:
        return messages[0]
    return f"{ex.name} is not right yet:\n" + "\n".join(f"• {m}" for m in messages)


def _typed_in(ex: Exercise, tab: Table, student: np.ndarray) -> str | None:
    """The same finite result at every sample, where the reference's changes."""
    if not np.isfinite(student).all() or not (student == student[0]).all():
        return None
    if agree(tab.reference, np.broadcast_to(tab.reference[0], tab.reference.shape),
             tab.scale).all():
        return None
    what = "number" if len(ex.outputs) == 1 else "numbers"
    return (f"Your function returns the same {what} whatever its inputs are: {what} typed in "
            f"(worked out once, by hand or from the handout) instead of computed from the "
            f"inputs ({', '.join(ex.params)}). Write the calculation in the function.")


def _uncovered_cases(ex: Exercise, tab: Table, student, right) -> str | None:
    """Right in some cases and exactly 0 wherever it is wrong: an if/elif chain whose
    last `else` gives 0 for the cases it has no branch for. Names those cases."""
    wrong = ~right.all(axis=1)
    if ex.case is None or wrong.all() or not np.all(student[wrong] == 0):
        return None
    first = {}  # the first wrong sample of each case
    for k in np.flatnonzero(wrong):
        first.setdefault(tab.cases[k], k)
    if None in first:
        return None
    names = and_([o.name for o in ex.outputs])
    cases = "this case" if len(first) == 1 else "each of these cases"
    return (f"Your function gives {names} = 0 where it should not, in {cases}: "
            f"{'; '.join(where(ex, tab, k) for k in first.values())}. Your if/elif chain "
            f"has no branch for {'it' if len(first) == 1 else 'them'} (does an `else` give 0 "
            "for every case not written out?)")


def _scope_message(ex: Exercise, tab: Table, values, problems) -> str | None:
    student = bad_as_nan(values)
    if any(agree(student, theirs, tab.scale).all() for theirs in tab.mistakes):
        return None  # a hand-written mistake says it better
    ok = agree(student, tab.reference, tab.scale).all(axis=1)
    ok &= np.array([p is None for p in problems])
    for scope in ex.scopes:
        inside = np.array([bool(scope.inside(*args)) for args in tab.samples])
        if inside.any() and ok[inside].all() and not ok[~inside].all():
            k = int(np.flatnonzero(~inside & ~ok)[0])
            return f"{scope.message} It goes wrong {where(ex, tab, k)}."
    return None


def _timeout_message(done: int, count: int, seconds: float, budget: Budget) -> str:
    elapsed = seconds - budget.left()
    if done == 0:
        return (f"Your function was stopped after {elapsed:.1f} s: it did not finish within "
                f"the check's time limit of {seconds:g} s. Is there a loop that never ends "
                "(a `while` whose condition stays true)?")
    return (f"Your function is too slow: in {seconds:g} s it finished only {done} of the "
            f"{count} calls the check needs (one call should take well under a millisecond). "
            "Is there a long loop in it?")


def _switched_off(stopped: str) -> str:
    """The time limit's words on how the code switched it off, if it did."""
    start = stopped.find(" Your code had switched vdlab's time limit off")
    return stopped[start:] if start >= 0 else ""


def _order_message(ex: Exercise, tab: Table, student: np.ndarray) -> str | None:
    """Entries returned in the wrong order, or the state's entries taken in the wrong order."""
    n = len(ex.outputs)
    for order in itertools.islice(itertools.permutations(range(n)), 1, 120):
        if agree(student, tab.reference[:, order], tab.scale).all():
            if ex.states:
                symbols = ", ".join(s.symbol for s in ex.states)
                return (f"The entries are in the wrong order: {ex.returns.split()[-1]} must "
                        f"follow the state z = [{symbols}].")
            return f"The results are in the wrong order: return {and_(list(ex.output_names))}, " \
                   "in this order."
    if "z" not in ex.params:
        return None
    index = ex.params.index("z")
    for order in itertools.islice(itertools.permutations(range(len(ex.states))), 1, 24):
        swapped = _reference_with_state_order(ex, index, order)
        if agree(student, swapped, tab.scale).all():
            names = [f"z[{j}] is {s.symbol}" for j, s in enumerate(ex.states)]
            return (f"You take the state entries in the wrong order: {and_(names)} (Python "
                    "counts from 0).")
    return None


@lru_cache(maxsize=256)
def _reference_with_state_order(ex: Exercise, index: int, order: tuple) -> np.ndarray:
    rows = []
    with quietly():
        for args in table(ex).samples:
            args = list(args)
            args[index] = np.asarray(args[index])[list(order)]
            rows.append(run_trusted(ex, ex.reference, tuple(args)))
    return np.array(rows)


# --------------------------------------------------------------------------------------
# The handout's numbers instead of the inputs
# --------------------------------------------------------------------------------------


def _fixed_numbers(ex: Exercise, tab: Table, probe: Probe, right: np.ndarray) -> str | None:
    """Right at the handout's values, wrong when a parameter moves: a number typed in.

    A sample where the handout's values apply, but which moving a parameter takes into
    another case (the slip ratio's rolling wheel), is no evidence: all such samples
    must turn wrong."""
    table_ = ex.parameters
    if table_ is None:
        return None
    handout = [k for k, args in enumerate(tab.samples) if right[k].all() and all(
        args[ex.params.index(p)] == table_[p].default for p in ex.constants if p in table_)]
    if not handout:
        return None
    fixed = []
    for p in ex.constants:
        default = table_[p].default if p in table_ else 0.0
        if default in (0.0, 1.0):  # a 1 typed in is a factor left out: the terms say which
            continue
        wrong = []  # moving p makes the answer wrong at every such sample, not just one
        for k in handout[:5]:
            moved = list(tab.samples[k])
            moved[ex.params.index(p)] = default * 1.25
            ref = run_trusted(ex, ex.reference, tuple(moved))
            size = 1 + np.max(np.abs(ref))
            if agree(ref, tab.reference[k], size).all() or (
                    ex.case and ex.case(*moved) != tab.cases[k]):
                continue  # p does not matter here (no slip), or another case: no evidence
            theirs = probe.call(tuple(moved))
            if theirs is None:
                return None
            wrong.append(not agree(theirs, ref, size).all())
        if wrong and all(wrong):
            fixed.append(p)
    if not fixed:
        return None
    inputs = and_(fixed)
    examples = and_([f"{p} = {table_[p].default:g}" for p in fixed])
    return (f"Your function is right for the handout's values, but not when "
            f"{'this input changes' if len(fixed) == 1 else 'these inputs change'}: use the "
            f"function's input{'s' if len(fixed) > 1 else ''} {inputs} instead of fixed "
            f"numbers (such as {examples}).")


# --------------------------------------------------------------------------------------
# Which entries are wrong, and why
# --------------------------------------------------------------------------------------


def _explain_entries(ex: Exercise, tab: Table, probe: Probe, student, right) -> list[str]:
    lines: list[_terms.Line] = []
    for i, out in enumerate(ex.outputs):
        if right[:, i].all():
            continue
        found = [  # a hand-written mistake in this entry alone
            m.message for m, theirs, changes in zip(ex.mistakes, tab.mistakes, tab.changes,
                                                    strict=True)
            if changes == {i} and agree(student[:, i], theirs[:, i], tab.scale[:, 0]).all()
        ]
        if found:
            lines.append(_terms.Line(found[0], i, specific=True))
            continue
        verdicts = _terms.verdicts(ex, tab, probe, student, i)
        if verdicts is None:  # out of time
            break
        entry_lines = _terms.lines(ex, verdicts, i, tab)
        lines += entry_lines
        if not any(line.specific for line in entry_lines):
            message = out.hint or f"{entry(ex, i)} is wrong."
            reacts = _reactions(ex, tab, probe, i)
            if reacts:
                message += f" It {reacts}."
            message += only_in_cases(ex, tab, ~right[:, i])
            if not entry_lines or reacts:
                lines.append(_terms.Line(message, i))
        elif ex.linear and any(not line.specific for line in entry_lines):
            reacts = _state_reactions(ex, tab, probe, i)
            if reacts:
                lines.append(_terms.Line(f"{entry(ex, i)} {reacts}.", i))
    lines = _terms.merged(ex, lines)
    lines += _property_lines(ex, tab, student, lines)
    return list(dict.fromkeys(line.message for line in lines))  # each message once, in order


def _reactions(ex: Exercise, tab: Table, probe: Probe, i: int) -> str:
    """How entry i reacts wrongly to the state and to the parameters, in words."""
    parts = [_state_reactions(ex, tab, probe, i), _parameter_reactions(ex, tab, probe, i)]
    return "; it ".join(p for p in parts if p)


def _reaction(theirs: np.ndarray, ref: np.ndarray) -> str | None:
    scale = 1 + np.abs(ref)  # per sample: at a kink (the slip ratio's) a slope is huge
    if same_slope(theirs, ref, scale).all():
        return None
    if np.all(np.abs(ref) <= 1e-12 * scale):
        return "should not depend on"
    if same_slope(theirs, 0 * ref, scale).all():
        return "should depend on"
    if same_slope(theirs, -ref, scale).all():
        return "reacts with the wrong sign to"
    return "reacts wrongly to"


def _grouped(groups: dict[str, list[str]]) -> str:
    return "; it ".join(f"{what} {and_(names)}" for what, names in groups.items() if names)


def _state_reactions(ex: Exercise, tab: Table, probe: Probe, i: int) -> str:
    """'should depend on the angle θ (z1); it reacts wrongly to ...', or ''."""
    if "z" not in ex.params:
        return ""
    index = ex.params.index("z")
    groups: dict[str, list[str]] = {"should not depend on": [], "should depend on": [],
                                    "reacts with the wrong sign to": [], "reacts wrongly to": []}
    for j, state in enumerate(ex.states):
        theirs = probe.student((index, j))
        if theirs is None:
            return ""
        what = _reaction(theirs[:, i], trusted_partials(ex, -1, (index, j))[:, i])
        if what:
            groups[what].append(state.words)
    return _grouped(groups)


def _parameter_reactions(ex: Exercise, tab: Table, probe: Probe, i: int) -> str:
    """Parameters entry i ignores, or depends on although it should not."""
    groups: dict[str, list[str]] = {"should not depend on": [], "should depend on": []}
    for p in ex.constants:
        at = (ex.params.index(p),)
        if np.ndim(tab.samples[0][at[0]]) != 0:  # an array input (a run of samples)
            continue
        theirs = probe.student(at)
        if theirs is None:
            return ""
        what = _reaction(theirs[:, i], trusted_partials(ex, -1, at)[:, i])
        if what in groups:
            meaning = ex.parameters[p].meaning if ex.parameters and p in ex.parameters else ""
            groups[what].append(f"{p} ({meaning})" if meaning else p)
    return _grouped(groups)


def _property_lines(ex: Exercise, tab: Table, student, lines) -> list[_terms.Line]:
    """The laws the answer breaks, where nothing more specific was said about those entries."""
    out = []
    for prop in ex.properties:
        entries = {ex.output_names.index(e) for e in prop.entries} or set(range(len(ex.outputs)))
        if any(line.specific and line.entry in entries for line in lines):
            continue
        for args, values in zip(tab.samples, student, strict=True):
            residual = prop.residual(args, values)
            size = 1 + abs(prop.residual(args, np.zeros_like(values)))
            if not abs(residual) <= 1e-7 * size:
                out.append(_terms.Line(prop.message, min(entries)))
                break
    return out
