"""After a function matches the reference: is it the student's own work, on every input?

Matching the reference at the samples is not yet enough for a ✓:

* a thin wrapper, ``def pendulum_eom(...): return vdlab.pendulum_eom(...)``, matches
  everywhere. It is found by running the function at the samples again while
  watching which code runs (_provenance.calls_reference): entering the reference's
  code, in any branch, is vdlab's work.
* Exercise 2.3's models take the road as an input. The samples call them with their
  default road only, so a function that ignores ``road`` (the sine lines of 2.1
  still inside) would match. They are also run on the exercise's other ``roads``
  (the step, a road whose ydot is not zero), and the road's y and ydot are moved
  one at a time to see that each is used where the reference uses it.
* a result MATLAB-shaped as a column passes (vdlab's ode45 flattens it), with a
  note that SciPy's solve_ivp would refuse it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np

from vdlab.exercises._provenance import calls_reference
from vdlab.exercises._run import Budget, quietly, run_student, run_trusted
from vdlab.exercises._spec import Exercise
from vdlab.exercises._table import agree, table
from vdlab.exercises._words import describe
from vdlab.sandbox import student_code

WRAPPER = "Your function calls vdlab's own"


def _road_parameter(func: Callable) -> bool:
    try:
        return "road" in inspect.signature(func).parameters
    except (TypeError, ValueError):
        return False


def road_signature_problem(ex: Exercise, func: Callable) -> str | None:
    """Exercise 2.3's function (named ..._road) without a road input."""
    name = getattr(func, "__name__", "")
    if not ex.roads or name != f"{ex.name}_road" or _road_parameter(func):
        return None
    return (f"Your {name} has no road input, so it cannot run on any road but the one "
            f"written inside it. Exercise 2.3 makes the road an input: add `road=...` as "
            f"its last input (the default road of {ex.name}) and take y and ydot from "
            "`y, ydot = road(t)` inside it.")


def road_words(ex: Exercise, func: Callable) -> str:
    if ex.roads and _road_parameter(func):
        return f" and on {len(ex.roads) + 1} roads"
    return ""


def problem(ex: Exercise, func: Callable, seconds: float) -> str | None:
    """None if the function (which matches the reference) is the student's own work."""
    budget = Budget(seconds, f"Your {ex.name}")
    samples = table(ex).samples  # all of them: a wrapper may call vdlab in one branch only
    with quietly():
        if calls_reference(ex.reference, lambda: [run_student(ex, func, args, budget)
                                                  for args in samples]):
            where = ex.reference.__module__.rpartition(".")[2]  # vdlab.<module>, as students see it
            return (f"{WRAPPER} {ex.name} (vdlab.{where}.{ex.name}) instead of "
                    "working the result out itself: what it returns is vdlab's work, not "
                    f"yours, so there is nothing of yours to check. Write the handout's "
                    f"equations in your {ex.name}.")
        if ex.roads and _road_parameter(func):
            return _road_problem(ex, func, budget)
    return None


def _shifted(road: Callable, dy: float, dydot: float) -> Callable:
    def moved(t):
        y, ydot = road(t)
        return y + dy, ydot + dydot
    return moved


def _road_problem(ex: Exercise, func: Callable, budget: Budget) -> str | None:
    """The function on other roads: does it use road(t), its y and its ydot?"""
    samples = table(ex).samples
    for words, road in ex.roads:
        variants = {"road": road, "y": _shifted(road, 0.05, 0.0), "ydot": _shifted(road, 0.0, 0.7)}
        results = {}
        for key, r in variants.items():
            rows_student, rows_ref = [], []
            for args in samples:
                values, trouble = run_student(ex, lambda *a, r=r: func(*a, road=r), args, budget)
                if trouble:
                    return (f"On {words}, your function fails: {trouble[1]} (called "
                            f"{describe(ex, args, None)}, with road={words}).")
                rows_student.append(values)
                rows_ref.append(run_trusted(ex, lambda *a, r=r: ex.reference(*a, road=r), args))
            results[key] = np.array(rows_student), np.array(rows_ref)
        student, ref = results["road"]
        scale = 1 + np.max(np.abs(ref), axis=1, keepdims=True)
        right = agree(student, ref, scale).all()
        default = inspect.signature(ex.reference).parameters["road"].default
        own = np.array([run_trusted(ex, lambda *a, r=default: ex.reference(*a, road=r), args)
                        for args in samples])
        if not right and agree(student, own, scale).all():
            return (f"Your function ignores its road input: on {words} it gives what "
                    f"{ex.name} gives on its default road. Are the road lines of the earlier "
                    "exercise still inside it? Take y and ydot from `y, ydot = road(t)` "
                    "instead.")
        for key, what in (("y", "the road height y"), ("ydot", "the road's velocity ydot")):
            theirs, moved = results[key]
            change_ref, change_theirs = moved - ref, theirs - student
            if agree(change_theirs, change_ref, scale).all():
                continue
            if agree(change_theirs, 0 * change_ref, scale).all():
                return (f"Your function ignores {what} that road(t) gives it: on {words}, "
                        f"with another {key} from the road it returns the same. Take y and "
                        f"ydot from `y, ydot = road(t)` and use them where the handout's "
                        "equation has them.")
            return (f"Your function uses {what} from road(t) wrongly: on {words} it reacts "
                    f"to a change of {key} differently from the handout's equation.")
        if not right:
            k = int(np.flatnonzero(~agree(student, ref, scale).all(axis=1))[0])
            return (f"Your function is right on its default road but not on {words} "
                    f"({describe(ex, samples[k], None)}): does it take both y and ydot from "
                    "`y, ydot = road(t)`?")
    return None


def shape_note(ex: Exercise, func: Callable, seconds: float) -> str:
    """A note for a MATLAB column (n, 1) from an equation of motion: ode45 takes it."""
    if "z" not in ex.params:
        return ""
    with quietly():
        try:  # run_student: an exit() or a swallowed time limit must not escape check()
            out = student_code.run_student(func, *table(ex).samples[0], limit=seconds,
                                           what=f"Your {ex.name}")
        except Exception:  # it passed the check: only the shape of its result matters here
            return ""
    shape = np.shape(out) if isinstance(out, np.ndarray | list | tuple) else ()
    if len(shape) == 2:
        return (f" (Your function returns a {shape[0]} × {shape[1]} table of numbers, "
                "MATLAB's column [a; b]. vdlab's ode45 takes it, but SciPy's solve_ivp "
                "needs a flat list: `return [z1dot, z2dot]`.)")
    return ""
