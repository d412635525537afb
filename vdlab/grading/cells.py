"""nbgrader's cells, written into the solution notebooks from the exercise specs.

For every exercise (and each of its ``variants``) whose function a notebook
defines, for every numeric answer it checks with ``check_answer`` and for every
program it checks with ``check_program`` (the student's own solve and figure), one
locked, autograded test cell goes right after the notebook's own check of it:

    verdict = check("pendulum_eom", pendulum_eom)
    assert verdict.passed, verdict.message        # the checker's words, in the feedback
    ### BEGIN HIDDEN TESTS
    verdict = check("pendulum_eom", pendulum_eom, hidden=True, graded="test_pendulum_eom")
    assert verdict.passed, verdict.message
    ### END HIDDEN TESTS

worth the spec's ``points``. The hidden test checks at other samples, and names the
grade cell: in sealed grading (vdlab/grading/sealed.py) the judge scores the cell by
that verdict alone. An answer's or a program's hidden test checks the same values
again, to name the cell. A bonus answer's or exercise's cell carries ``vdlab.bonus`` (the
grading command counts it apart from the maximum). Written answers (Markdown
cells with ``nbgrader.solution``) become manually graded cells, with the points
already in their metadata (1 if none). The cells are found again by their
``grade_id``, so running this twice changes nothing.

The project's own student copies (notebooks/student/) get, in place of each test
cell, a comment saying what is graded there: a test that raises would stop
"Run all" at the first blank.
"""

from __future__ import annotations

import copy
import re

import nbformat

from vdlab.exercises import ANSWERS, EXERCISES
from vdlab.exercises.program import PROGRAMS

MARK = "vdlab"  # cell metadata: {"vdlab": {"generated": true, "bonus": ...}}
BEGIN_HIDDEN, END_HIDDEN = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"

__all__ = ["grade_id", "is_generated", "student_stand_in", "with_grade_cells"]


def grade_id(name: str) -> str:
    """nbgrader's id of the test cell for an exercise or answer (letters, digits, _ only)."""
    return "test_" + re.sub(r"[^A-Za-z0-9_]", "_", name)


def is_generated(cell) -> bool:
    return bool(cell.metadata.get(MARK, {}).get("generated"))


def _header(points: float, bonus: bool) -> str:
    worth = f"{points:g}{' bonus' if bonus else ''} point{'s' if points != 1 else ''}"
    return f"# Autograded, {worth}; written from vdlab's spec by `python -m vdlab.student`.\n"


def _test_cell(name: str, source: str, points: float, bonus: bool = False):
    gid = grade_id(name)
    cell = nbformat.v4.new_code_cell(source)
    cell.id = ("vdlab-" + gid.replace("_", "-"))[:64]  # fixed, so regenerating is a no-op
    cell.metadata = nbformat.from_dict({
        "nbgrader": {"grade": True, "grade_id": gid, "locked": True, "points": points,
                     "schema_version": 3, "solution": False, "task": False},
        MARK: {"generated": True, **({"bonus": True} if bonus else {})},
    })
    return cell


def _checked(header: str, call: str, hidden_call: str) -> str:
    """A test cell's source: the check the student sees, then the hidden one, which names
    the grade cell (``graded=``): in sealed grading the judge scores the cell with it."""
    return (f"{header}\nverdict = {call}\nassert verdict.passed, verdict.message\n"
            f"{BEGIN_HIDDEN}\nverdict = {hidden_call}\n"
            f"assert verdict.passed, verdict.message\n{END_HIDDEN}")


def _exercise_cell(ex, function: str):
    header = _header(ex.points, ex.bonus) + "from vdlab.exercises import check\n"
    call = f'check("{ex.name}", {function}'
    return _test_cell(function, _checked(
        header, call + ")", f'{call}, hidden=True, graded="{grade_id(function)}")'),
        ex.points, ex.bonus)


def _answer_cell(answer, arguments: str):
    header = _header(answer.points, answer.bonus) + "from vdlab.exercises import check_answer\n"
    call = f'check_answer("{answer.name}", {arguments}'
    return _test_cell(answer.name, _checked(
        header, call + ")", f'{call}, graded="{grade_id(answer.name)}")'),
        answer.points, answer.bonus)


def _program_cell(program, arguments: str):
    header = _header(program.points, False) + "from vdlab.exercises import check_program\n"
    call = f'check_program("{program.name}", {arguments}'
    return _test_cell(program.name, _checked(
        header, call + ")", f'{call}, graded="{grade_id(program.name)}")'), program.points)


def _checked_with(cells, function: str, spec_name: str, make) -> tuple[int, object] | None:
    """(index, test cell) for the first code cell calling ``function("spec_name", ...)``."""
    pattern = re.compile(rf'\b{function}\("{re.escape(spec_name)}",\s*([^)]*)\)')
    for k, cell in enumerate(cells):
        match = pattern.search(cell.source) if cell.cell_type == "code" else None
        if match:
            return k, make(match.group(1).strip())
    return None


def _defines(cell, function: str) -> bool:
    return cell.cell_type == "code" and re.search(rf"^def {function}\(", cell.source, re.M)


def _after(cells, start: int, needle: str) -> int:
    """The index of the first code cell from ``start`` on that contains needle, or start."""
    for k in range(start, len(cells)):
        if cells[k].cell_type == "code" and needle in cells[k].source:
            return k
    return start


def _planned(cells) -> list[tuple[int, object]]:
    """(index of the cell to follow, new test cell), in notebook order."""
    plan = []
    for ex in EXERCISES.values():
        for function in (ex.name, *ex.variants):
            where = next((k for k, c in enumerate(cells) if _defines(c, function)), None)
            if where is not None:
                k = _after(cells, where, f'check("{ex.name}", {function})')
                plan.append((k, _exercise_cell(ex, function)))
    for answer in ANSWERS.values():
        found = _checked_with(cells, "check_answer", answer.name,
                              lambda arguments, a=answer: _answer_cell(a, arguments))
        plan += [found] if found else []
    for program in PROGRAMS.values():
        found = _checked_with(cells, "check_program", program.name,
                              lambda arguments, p=program: _program_cell(p, arguments))
        plan += [found] if found else []
    return sorted(plan, key=lambda item: item[0])  # (stable: a cell's tests keep their order)


def with_grade_cells(nb):
    """A copy of a solution notebook with its nbgrader cells written (again)."""
    nb = copy.deepcopy(nb)
    cells = [c for c in nb.cells if not is_generated(c)]
    for cell in cells:
        meta = cell.metadata.get("nbgrader")
        if cell.cell_type == "markdown" and meta and meta.get("solution"):
            meta["grade"] = True  # nbgrader: a Markdown answer is a manually graded cell
            meta.setdefault("points", 1)
    out = []
    plan = _planned(cells)
    for k, cell in enumerate(cells):
        out.append(cell)
        out.extend(test for where, test in plan if where == k)
    nb.cells = out
    return nb


def student_stand_in(cell):
    """What the project's student copy shows in place of a test cell: what is graded there."""
    points = cell.metadata["nbgrader"]["points"]
    bonus = " bonus" if cell.metadata[MARK].get("bonus") else ""
    checked = re.search(r"^verdict = (check.*)$", cell.source, re.M).group(1)
    stand_in = copy.deepcopy(cell)
    stand_in.source = (f"# When your instructor grades with nbgrader, {points:g}{bonus} "
                       f"point{'s' if points != 1 else ''} here: {checked}")
    stand_in.metadata.pop("nbgrader")
    return stand_in
