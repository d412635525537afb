"""What a student sees before answering: no answer is in sight before its question (issue 21).

A student reads a notebook from the top, and its stored outputs are visible before any
cell runs. So, for every question a student notebook asks (a ``check_answer("name", ...)``
cell, or a ``check("name", ...)`` of an exercise whose answer is one number at the
handout's values, such as a rest position):

* no stored output anywhere in the student notebook states the right value, and
* no markdown or code text up to and including the cell that checks the answer states it.

The right values come from the specs, not from the notebooks: each Answer's ``solve()``,
and each such exercise's reference function called with its parameter table's handout
values. A value counts as stated when a number in the text has at least two significant
digits and equals the value (or its size in a common other unit: mm, km/h, degrees, percent)
rounded to the decimals the text shows.
"""

from __future__ import annotations

import inspect
import math
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

from vdlab.exercises import ANSWERS, EXERCISES

ROOT = Path(__file__).resolve().parents[1]
STUDENT_DIR = ROOT / "notebooks" / "student"
NAMES = sorted(p.name for p in (ROOT / "notebooks" / "solutions").glob("*.ipynb"))

_CALL = re.compile(r"""\b(check_answer|check)\(\s*["']([^"']+)["']""")
_NUMBER = re.compile(r"\d+(?:\.\d+)?")
# numbers that name a part of the course, not a value: "Task 2.3", "Eq. 1.5", "\tag{2.12}",
# "case 11" (of the slip ratio's chain)
_REFERENCE = re.compile(r"(?:Tasks?|Exercises?|Questions?|Sessions?|[Cc]ases?|Eqs?\.|tag\{)\s*"
                        r"\d+(?:\.\d+)*")
# other units a value is often written in: SI unit -> factors (display = factor * SI)
_SCALES = {"m": (1.0, 1000.0), "m/s": (1.0, 3.6), "rad": (1.0, 180 / math.pi),
           "s": (1.0,), "-": (1.0, 100.0)}


def _questions(nb) -> dict[tuple[str, str], int]:
    """(kind, name) -> index of the first cell that checks it, for every checked question."""
    found: dict[tuple[str, str], int] = {}
    for index, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            for kind, name in _CALL.findall(cell.source):
                found.setdefault((kind, name), index)
    return found


def _handout_value(name: str) -> list[tuple[float, str]]:
    """An exercise's reference at the handout's values, when every input it needs is a
    parameter with a handout value and it returns numbers; [] otherwise (an eom needs t, z)."""
    ex = EXERCISES[name]
    if ex.parameters is None:
        return []
    needed = [p for p in inspect.signature(ex.reference).parameters.values()
              if p.default is inspect.Parameter.empty]
    if not all(p.name in ex.parameters for p in needed):
        return []
    out = np.atleast_1d(ex.reference(**{p.name: ex.parameters[p.name].default for p in needed}))
    return [(float(v), o.unit) for v, o in zip(out, ex.outputs, strict=True)]


def _right_values(kind: str, name: str) -> list[tuple[float, str]]:
    if kind == "check_answer":
        answer = ANSWERS[name]
        values = answer.solve()
        return [(float(v), spec.unit) for v, spec in zip(values, answer.values, strict=True)]
    return _handout_value(name)


def _significant(token: str) -> int:
    digits = token.replace(".", "").lstrip("0")
    return len(digits if "." in token else digits.rstrip("0"))


def _states(text: str, value: float, unit: str) -> list[str]:
    """The numbers in ``text`` that state ``value`` at the precision they are written in."""
    hits = []
    for token in _NUMBER.findall(_REFERENCE.sub(" ", text)):
        if _significant(token) < 2:
            continue
        decimals = len(token.partition(".")[2])
        scales = _SCALES.get(unit, (1.0,))
        if any(f"{abs(value) * factor:.{decimals}f}" == token for factor in scales):
            hits.append(token)
    return hits


def _output_text(cell) -> str:
    parts = []
    for output in cell.get("outputs", []):
        parts.append(output.get("text", ""))
        for kind, data in output.get("data", {}).items():
            if kind.startswith("text/"):
                parts.append(data if isinstance(data, str) else "".join(data))
    return "\n".join(parts)


def answers_in_sight(nb) -> list[str]:
    """Every place a student notebook shows a right value before its question is checked."""
    problems = []
    for (kind, name), asked in _questions(nb).items():
        for value, unit in _right_values(kind, name):
            for index, cell in enumerate(nb.cells):
                places = [("stored output", _output_text(cell))]
                if index <= asked:
                    places.append((f"{cell.cell_type} text", cell.source))
                for where, text in places:
                    for token in _states(text, value, unit):
                        problems.append(f"cell {index} ({where}) states {token}, the answer to "
                                        f"{kind}({name!r}) in cell {asked} ({value:.6g} {unit})")
    return problems


@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", NAMES)
def test_no_answer_in_sight_before_its_question(name):
    nb = nbformat.read(STUDENT_DIR / name, as_version=4)
    assert _questions(nb), f"{name} checks no question: did the check cells change?"
    problems = answers_in_sight(nb)
    assert not problems, "\n".join(problems)


@pytest.mark.timeout(120)
def test_every_numeric_question_has_a_right_value():
    """Each check_answer in the notebooks names a registered Answer, so none is skipped."""
    for name in NAMES:
        nb = nbformat.read(STUDENT_DIR / name, as_version=4)
        for kind, question in _questions(nb):
            if kind == "check_answer":
                assert question in ANSWERS, f"{name}: check_answer({question!r}) is not registered"


@pytest.mark.timeout(120)
@pytest.mark.parametrize("where", ["note before", "stored output after"])
def test_a_stated_answer_is_found(where):
    """The search itself: a value written above its check (at the rounding it is printed
    with), or stored in an output below it, is reported."""
    nb = nbformat.read(STUDENT_DIR / "02_quarter_car.ipynb", as_version=4)
    before = answers_in_sight(nb)
    asked = _questions(nb)[("check_answer", "rest_2mass")]
    xs, xu = ANSWERS["rest_2mass"].solve()
    if where == "note before":
        nb.cells.insert(asked - 1, nbformat.v4.new_markdown_cell(f"The body rests at {xs:.3f} m."))
    else:
        out = nbformat.v4.new_output("stream", name="stdout", text=f"xu = {xu * 1000:.0f} mm\n")
        nb.cells.append(nbformat.v4.new_code_cell("print(xu)", outputs=[out]))
    found = [p for p in answers_in_sight(nb) if "rest_2mass" in p]
    assert len(found) == 1 + sum("rest_2mass" in p for p in before), found


_EXPLORER_CALL = re.compile(r"vdlab\.explore\.(?!parameter_study)\w+\(([^)]*)\)")
_CHECKED = re.compile(r"^(\w+)\s*=\s*use_or_reference\(", re.M)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", NAMES)
def test_explorers_get_checked_functions(name):
    """An explorer is handed the student's function only through use_or_reference, so a
    blank exercise shows vdlab's curves with a note, never three empty axes or a raw
    error about Ellipsis."""
    nb = nbformat.read(ROOT / "notebooks" / "solutions" / name, as_version=4)
    checked: set[str] = set()
    calls = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for arguments in _EXPLORER_CALL.findall(cell.source):
            for given in re.findall(r"\w+\s*=\s*(\w+)", arguments):
                calls += 1
                assert given in checked, f"{name}: {given} goes to an explorer unchecked"
        checked.update(_CHECKED.findall(cell.source))
    assert calls, f"{name} hands no function to an explorer: did the call change?"
