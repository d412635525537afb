"""Numeric answers: check_answer("task3.1", x, Vx) without ever showing the right values.

An Answer names the values the student gives, each with its unit and a relative
tolerance, and a function that computes the right values with vdlab when a
student checks (cached, never pasted). A wrong value gets a message that says
what is off: a unit slip (km/h for m/s, centimetres, degrees), the sign, a slip
the spec knows for this answer (the state after the road step instead of
before), or else whether it is too large or too small.
"""

from __future__ import annotations

import array
import decimal
import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np

from vdlab import variants
from vdlab.exercises._run import NOT_DONE, kind_of, short
from vdlab.exercises._words import and_

__all__ = ["Answer", "Value", "register_answer"]


@dataclass(frozen=True)
class Value:
    """One number of an answer.

    name   as the notebook calls it ("x_stop")
    words  what it is ("the stopping distance")
    unit   its SI unit ("m"): it also decides which unit slips are recognised
    rtol   relative tolerance (0.005 = ±0.5 %)
    slips  ((wrong(right) -> value, message), ...): known wrong answers for this
           value, as functions of the right value
    near   (rtol, message): a value this close but outside rtol gets this message
           (a period read off a plot, where the question asks for the formula)
    """

    name: str
    words: str
    unit: str
    rtol: float
    slips: tuple[tuple[Callable[[float], float], str], ...] = ()
    near: tuple[float, str] | None = None


@dataclass(frozen=True, eq=False)
class Answer:
    """A numeric answer: ``question`` in words, its ``values``, and ``solve() -> (v1, ...)``
    that computes the right values with vdlab.

    uses    the exercises whose functions the notebook computes the values with: if
            one of them fell back to vdlab's reference, the values are not checked
    together ((wrong() -> values, message), ...): known wrong answers for all the values
            at once (MATLAB's columns one to the right)
    points  what it is worth when graded; ``bonus`` answers (the going-further parts)
            are extra points, not counted in the maximum
    """

    name: str
    question: str
    values: tuple[Value, ...]
    solve: Callable[[], tuple[float, ...]]
    uses: tuple[str, ...] = ()
    together: tuple[tuple[Callable[[], tuple[float, ...]], str], ...] = ()
    points: float = 1.0
    bonus: bool = False


REGISTRY: dict[str, Answer] = {}


def register_answer(answer: Answer, *, replace: bool = False) -> Answer:
    """Add ``answer`` to the answers check_answer() knows; returns it."""
    if not isinstance(answer, Answer):
        raise TypeError(f"answer must be an Answer spec, got {answer!r}")
    if answer.name in REGISTRY and not replace:
        raise ValueError(f"an answer named {answer.name!r} is already registered; "
                         "pass replace=True to replace it")
    REGISTRY[answer.name] = answer
    return answer


@cache
def right_values(answer: Answer) -> tuple[float, ...]:
    return tuple(float(v) for v in answer.solve())


# Unit slips recognised for every value, by its unit: (factor, message).
_UNIT_SLIPS = {
    "m/s": ((3.6, "is it in km/h? The answer is in m/s (divide km/h by 3.6)."),
            (1 / 3.6, "did you divide by 3.6 once too often? The answer is in m/s.")),
    "m": ((100.0, "is it in centimetres? The answer is in metres."),
          (1000.0, "is it in millimetres? The answer is in metres.")),
    "rad": ((180 / math.pi, "is it in degrees? The answer is in radians."),),
    "s": ((1000.0, "is it in milliseconds? The answer is in seconds."),),
    "Hz": ((2 * math.pi, "is it the angular frequency in rad/s? The answer is in Hz "
                         "(divide by 2π)."),),
    "-": ((100.0, "is it in percent? The answer is a plain ratio (divide by 100)."),),
}


def _number(value: object) -> tuple[float | None, str]:
    """(the value as a float, '') or (None, what is wrong with it)."""
    if value is Ellipsis:
        return None, f"{NOT_DONE}: replace the `...` with your value."
    if value is None:
        return None, "is None: did the cell that computes it run, and does it return a value?"
    if isinstance(value, str | bytes):
        return None, f"is text ({short(repr(value))}), not a number: remove the quotes."
    if isinstance(value, bool):
        return None, f"is {value}, not a number."
    values = _as_array(value)
    if values is not None:
        if values.size != 1 or not (values.dtype.kind in "iuf" or _is_real(values.ravel()[0])):
            return None, (f"is {kind_of(value)} of {values.size} entries, not one number: pick "
                          "the one you mean (the last sample is [-1]).")
        value = values.ravel()[0]
    if isinstance(value, int | float | np.integer | np.floating) or _is_real(value):
        v = float(value)
        if not math.isfinite(v):
            return None, f"is {v}, not a finite number."
        return v, ""
    return None, f"is {kind_of(value)}, not a number."


def _is_real(value: object) -> bool:
    """A real number NumPy reads as a float: a Fraction or a Decimal too (not a bool)."""
    return isinstance(value, numbers.Real | decimal.Decimal) and not isinstance(value, bool)


def _as_array(value: object) -> np.ndarray | None:
    """value as NumPy reads it, if it is a sequence or an array-like (a list, a deque, a
    pandas Series, an array.array, a memoryview); None for anything else."""
    if isinstance(value, str | bytes) or not (
            isinstance(value, Sequence | np.ndarray | memoryview | array.array)
            or hasattr(value, "__array__")):
        return None
    try:
        return np.asarray(value)
    except Exception:  # noqa: BLE001 - what NumPy cannot read is told as not a number
        return None


def _close(a: float, b: float, rtol: float) -> bool:
    return abs(a - b) <= rtol * abs(b)


def _size(value: float, right: float) -> str:
    """'is too large', 'is a little too small in size (by less than 10 %)', ..."""
    ratio = abs(value) / abs(right)
    what = "too large" if ratio > 1 else "too small"
    how = ""
    if ratio > 2 or ratio < 0.5:
        what = f"far {what}"
        how = f" ({'more than twice' if ratio > 1 else 'less than half'} the right size)"
    elif abs(ratio - 1) < 0.1:
        what = f"a little {what}"
        how = " (by less than 10 %)"
    return f"is {what}{' in size' if right < 0 else ''}{how}"


def _verdict(value: float, right: float, spec: Value) -> str | None:
    """None if the value is right, else what is off about it (without the right value)."""
    if _close(value, right, spec.rtol):
        return None
    for slip, message in spec.slips:
        if _close(value, slip(right), spec.rtol):
            return message
    for factor, message in _UNIT_SLIPS.get(spec.unit, ()):
        for sign in (1.0, -1.0):
            if _close(value, sign * factor * right, spec.rtol):
                flipped = " It also has the wrong sign." if sign < 0 else ""
                return f"is {factor:.3g} times the right value: {message}{flipped}"
    if right != 0 and _close(-value, right, spec.rtol):
        return "has the wrong sign (its size is right)."
    if right != 0 and value * right < 0:
        return "has the wrong sign."
    if right == 0:
        return "should be 0."
    if spec.near and _close(value, right, spec.near[0]):
        return f"{_size(value, right)}: {spec.near[1]}"
    return _size(value, right) + "."


def check_values(answer: Answer, values: tuple) -> tuple[bool, str]:
    """(passed, message) for the values a student gave."""
    names = [v.name for v in answer.values]
    call = f'check_answer("{answer.name}", {", ".join(names)})'
    if len(values) != len(answer.values):
        return False, (f"{answer.question} needs {len(names)} value"
                       f"{'s' if len(names) > 1 else ''} ({and_(names)}), you gave "
                       f"{len(values)}: write {call}.")
    numbers, problems = [], []
    for spec, value in zip(answer.values, values, strict=True):
        v, problem = _number(value)
        if problem:
            problems.append(problem if problem.startswith(NOT_DONE) else f"{spec.name} {problem}")
        numbers.append(v)
    if problems:
        return False, _joined(answer, problems)
    right = right_values(answer)
    if len(numbers) > 1 and all(_close(a, b, s.rtol) for a, b, s in
                                zip(numbers[::-1], right, answer.values, strict=True)):
        return False, f"Your values are in the wrong order: write {call}."
    for wrong_values, message in answer.together:
        if all(_close(a, b, s.rtol) for a, b, s in zip(numbers, wrong_values(), answer.values,
                                                        strict=True)):
            return False, f"{answer.question}: {message}"
    wrong = []
    for spec, v, r in zip(answer.values, numbers, right, strict=True):
        verdict = _verdict(v, r, spec)
        if verdict:
            wrong.append(f"{spec.name} ({spec.words}, in {spec.unit}) {verdict}")
    tolerance = and_(list(dict.fromkeys(f"±{s.rtol * 100:g} %" for s in answer.values)))
    if not wrong:
        return True, (f"{answer.question}: {and_(names)} {'are' if len(names) > 1 else 'is'} "
                      f"right (within {tolerance}). Well done!")
    return False, _joined(answer, wrong, f" (The check allows {tolerance}.){_numbers_note()}")


def _numbers_note() -> str:
    """What a wrong answer adds where each student has numbers of their own."""
    if variants.student() is None:
        return ""
    return (" This course gives you numbers of your own (vdlab.your_numbers() shows them): "
            "the right values are for yours, not for the handout's or a classmate's.")


def _joined(answer: Answer, problems: list[str], tail: str = "") -> str:
    if len(problems) == 1:
        return f"{answer.question}: {problems[0]}{tail}"
    return f"{answer.question}:\n" + "\n".join(f"• {p}" for p in problems) + tail
