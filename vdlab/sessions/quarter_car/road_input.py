"""Exercise 2.3's road input: the quarter car's functions take the road as an input.

The checker's samples call ``quarter_1mass_eom(..., road=...)`` with its default road
only, so a function that ignores ``road`` (the sine lines of Exercise 2.1 still
inside) would match. ``RoadInput``, the exercise's InputCheck, also runs it on other
roads (the step, a road whose ydot is not zero), and moves the road's y and ydot one
at a time to see that each is used where the reference uses it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vdlab.exercises._run import Budget, run_student, run_trusted
from vdlab.exercises._spec import Exercise, InputCheck
from vdlab.exercises._table import agree, table
from vdlab.exercises._words import describe

__all__ = ["RoadInput", "takes_road"]


def _inputs(func: Callable) -> list[inspect.Parameter]:
    try:
        return list(inspect.signature(func).parameters.values())
    except (TypeError, ValueError):
        return []


def takes_road(func: Callable) -> bool:
    """func has an input named road."""
    return any(p.name == "road" and p.kind is not p.VAR_POSITIONAL for p in _inputs(func))


def _road_input(ex: Exercise, func: Callable) -> bool:
    """func takes road=...: an input named road, or, for Exercise 2.3's function (named
    ..._road), **kwargs that reads it (``road = kw.get("road", ...)``). An Exercise 2.1
    function with **kwargs has its road inside and is not run on other roads."""
    return takes_road(func) or (getattr(func, "__name__", "") == f"{ex.name}_road" and any(
        p.kind is p.VAR_KEYWORD for p in _inputs(func)))


def _like_vdlab_road(road: Callable) -> Callable:
    """The road as vdlab's roads are: a number for a time, arrays of its shape for an
    array of times. A function right on vdlab's roads (``road(np.array([t]))``, then
    ``y[0]``) is right on the check's roads too."""
    def on_times(t):
        if np.ndim(t) == 0:
            return road(t)
        times = np.asarray(t, dtype=float)
        values = [road(float(ti)) for ti in times.ravel()]
        y, ydot = (np.array([v[k] for v in values], dtype=float).reshape(times.shape)
                   for k in (0, 1))
        return y, ydot
    return on_times


def _shifted(road: Callable, dy: float, dydot: float) -> Callable:
    def moved(t):
        y, ydot = road(t)
        return y + dy, ydot + dydot
    return _like_vdlab_road(moved)


@dataclass(frozen=True)
class RoadInput(InputCheck):
    """The other roads a function with a road input is checked on, besides its default:
    ``((words, road), ...)``, each road(t) -> (y, ydot)."""

    roads: tuple[tuple[str, Callable], ...]

    def signature_problem(self, ex: Exercise, func: Callable) -> str | None:
        """Exercise 2.3's function (named ..._road) without a road input."""
        name = getattr(func, "__name__", "")
        if name != f"{ex.name}_road" or _road_input(ex, func):
            return None
        return (f"Your {name} has no road input, so it cannot run on any road but the one "
                f"written inside it. Exercise 2.3 makes the road an input: add `road=...` as "
                f"its last input (the default road of {ex.name}) and take y and ydot from "
                "`y, ydot = road(t)` inside it.")

    def words(self, ex: Exercise, func: Callable) -> str:
        if _road_input(ex, func):
            return f" and on {len(self.roads) + 1} roads"
        return ""

    def problem(self, ex: Exercise, func: Callable, budget: Budget) -> str | None:
        """The function on other roads: does it use road(t), its y and its ydot?"""
        if not _road_input(ex, func):
            return None
        samples = table(ex).samples
        for words, road in self.roads:
            variants = {"road": _like_vdlab_road(road), "y": _shifted(road, 0.05, 0.0),
                        "ydot": _shifted(road, 0.0, 0.7)}
            results = {}
            for key, r in variants.items():
                rows_student, rows_ref = [], []
                for args in samples:
                    values, trouble = run_student(ex, lambda *a, r=r: func(*a, road=r), args,
                                                  budget)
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
