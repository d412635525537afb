"""nbgrader's release of a vdlab session, made to run top to bottom like notebooks/student/.

Left to itself, ``nbgrader generate_assignment`` replaces each solution region with
``raise NotImplementedError()``. Inside a function that is harmless (the checker calls
it "Not done yet"), but at the top level of a cell (Task 4's ``T_small = ...``) it stops
"Run all" there, and every later cell that uses the name raises ``NameError``. And the
locked test cells ``assert`` the checker's verdict, so the first blank stops the run too.

This module gives nbgrader two preprocessors that make the release what
``python -m vdlab.student`` makes for notebooks/student/:

* ``RunnableSolutions`` (in place of nbgrader's ClearSolutions) writes vdlab.student's
  placeholders: each ``name = <expression>`` line of a solution becomes
  ``name = ...  # YOUR CODE HERE``, each written answer vdlab.student's "YOUR ANSWER HERE";
* ``ShowVerdicts`` (after nbgrader has saved the test cells in the gradebook and removed
  the hidden tests) makes each of vdlab's released test cells show its verdict instead of
  asserting it, so the student sees "Not done yet" there and "Run all" goes on. Grading
  is unchanged: nbgrader's autograde puts back the gradebook's test cells (with their
  ``assert`` and hidden tests) before it runs a submission, and ``nbgrader validate``
  sets NBGRADER_EXECUTION, under which the released cell asserts as well.

nbgrader's other release steps stay as they are, in nbgrader's order (``PREPROCESSORS``):
hidden tests removed, cells locked, outputs cleared, checksums, the gradebook.

They are switched on by the course's ``nbgrader_config.py``, which
``python -m vdlab.grading.release COURSE --course-id ID`` writes (GRADING.md).
"""

# vdlab extra: grading
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any

from nbgrader import utils
from nbgrader.converters import GenerateAssignment
from nbgrader.preprocessors import ClearHiddenTests, ClearSolutions, NbGraderPreprocessor
from traitlets import Dict, Unicode

from vdlab import student
from vdlab.grading import cells

ASSERT = "assert verdict.passed, verdict.message"
SHOWN = (
    "# Run All goes on here: the cell shows the verdict. Grading (and `nbgrader validate`)\n"
    "# asserts it.\n"
    "import os\n\n"
    'if os.environ.get("NBGRADER_EXECUTION"):  # set by nbgrader\'s validate and autograde\n'
    f"    {ASSERT}\n"
    "verdict"
)
CONFIG_NAME = "nbgrader_config.py"
_COURSE_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


def _where(resources: dict, index: int, cell) -> str:
    notebook = resources.get("nbgrader", {}).get("notebook") or resources.get("unique_key", "?")
    first = next((line for line in cell.source.splitlines() if line.strip()), "")
    return f"notebook {notebook!r}, cell {index + 1} (it starts {first.strip()[:60]!r})"


class RunnableSolutions(ClearSolutions):
    """nbgrader's ClearSolutions with vdlab.student's placeholders, which keep Run All going."""

    code_stub = Dict(dict(python=student.CODE_PLACEHOLDER),
                     help="A whole solution cell's stub (vdlab's placeholder)").tag(config=True)
    text_stub = Unicode(student.ANSWER_PLACEHOLDER,
                        help="A written answer's stub (as in notebooks/student/)").tag(config=True)

    def _replace_solution_region(self, cell, language: str) -> bool:
        if cell.cell_type != "code":
            return super()._replace_solution_region(cell, language)
        marked = any(student.BEGIN in line or student.END in line
                     for line in cell.source.splitlines())
        if marked:  # (strip_code refuses unbalanced markers, which nbgrader would let by)
            cell.source = student.strip_code(cell.source)
        return marked

    def preprocess_cell(self, cell, resources: dict, cell_index: int):
        try:
            return super().preprocess_cell(cell, resources, cell_index)
        except ValueError as error:  # vdlab.student's unbalanced or nested markers
            raise ValueError(f"{_where(resources, cell_index, cell)}: {error}") from error


def shown_test(source: str) -> str:
    """A released test cell's source: the verdict shown, asserted only under nbgrader."""
    if source.count(ASSERT) != 1:
        raise ValueError(f"a vdlab test cell should assert its verdict once ({ASSERT!r}) after "
                         f"its hidden tests are removed; this one does not:\n{source}")
    return source.replace(ASSERT, SHOWN)


class ShowVerdicts(NbGraderPreprocessor):
    """vdlab's released test cells show their verdict; grading asserts it (see the module)."""

    def preprocess_cell(self, cell, resources: dict, cell_index: int):
        if cell.cell_type == "code" and cells.is_generated(cell) and utils.is_grade(cell):
            try:
                cell.source = shown_test(cell.source)
            except ValueError as error:
                raise ValueError(f"{_where(resources, cell_index, cell)}: {error}") from error
        return cell, resources


def _preprocessors() -> list[type]:
    """nbgrader's release steps in nbgrader's order, with vdlab's two in their places."""
    steps: list[Any] = GenerateAssignment.class_traits()["preprocessors"].default()
    out: list[type] = []
    for step in steps:
        out.append(RunnableSolutions if step is ClearSolutions else step)
        if step is ClearHiddenTests:  # after SaveCells: the gradebook keeps the asserts
            out.append(ShowVerdicts)
    missing = {ClearSolutions, ClearHiddenTests} - set(steps)
    if missing:
        raise RuntimeError(f"this nbgrader's release has no {sorted(m.__name__ for m in missing)}: "
                           "vdlab.grading.release needs updating for it")
    return out


PREPROCESSORS = _preprocessors()


def config_text(course_id: str, exchange: Path | None = None) -> str:
    """The course's nbgrader_config.py: its course id and vdlab's runnable release."""
    if not _COURSE_ID.fullmatch(course_id):
        raise ValueError(f"course id {course_id!r}: use letters, digits, '_', '.' or '-' "
                         "(nbgrader's exchange makes a folder of that name), e.g. vdlab-2025")
    lines = [
        "# nbgrader's settings for a vdlab course (written by `python -m vdlab.grading.release`).",
        "c = get_config()  # noqa: F821 (nbgrader's config loader provides get_config)",
        "",
        "# nbgrader's exchange (release_assignment, collect) files the course under this id.",
        f"c.CourseDirectory.course_id = {course_id!r}",
    ]
    if exchange is not None:
        lines += ["# The exchange folder (nbgrader's default is /srv/nbgrader/exchange).",
                  f"c.Exchange.root = {str(exchange)!r}"]
    lines += [
        "",
        "# The release runs top to bottom, like vdlab's notebooks/student/: each blank is",
        "# `name = ...  # YOUR CODE HERE`, and each test shows its verdict (grading asserts it).",
        "from vdlab.grading.release import PREPROCESSORS",
        "",
        "c.GenerateAssignment.preprocessors = PREPROCESSORS",
    ]
    return "\n".join(lines) + "\n"


def write_config(course: Path, course_id: str, exchange: Path | None = None,
                 force: bool = False) -> Path:
    """Write COURSE/nbgrader_config.py; refuse to overwrite a different one unless force."""
    if not course.is_dir():
        raise ValueError(f"course folder {str(course)!r} does not exist: make it first "
                         "(its source/ holds the assignments)")
    text = config_text(course_id, exchange)
    target = course / CONFIG_NAME
    old = target.read_text(encoding="utf-8", errors="replace") if target.exists() else text
    if old != text and not force:
        raise ValueError(f"{target} exists and says something else: add these lines to it, or "
                         f"give --force to replace it:\n\n{text}")
    target.write_text(text, encoding="utf-8")
    return target


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m vdlab.grading.release",
        description="Write a course folder's nbgrader_config.py, so that `nbgrader "
                    "generate_assignment` releases vdlab's notebooks runnable top to bottom "
                    "and `nbgrader release_assignment` knows the course id.")
    parser.add_argument("course", type=Path, help="the course folder (holds source/)")
    parser.add_argument("--course-id", required=True, help="nbgrader's course id, e.g. vdlab-2025")
    parser.add_argument("--exchange", type=Path, default=None,
                        help="nbgrader's exchange folder (nbgrader's default: "
                             "/srv/nbgrader/exchange)")
    parser.add_argument("--force", action="store_true",
                        help="replace an existing, different config")
    args = parser.parse_args(argv)
    try:
        target = write_config(args.course, args.course_id, args.exchange, args.force)
    except ValueError as error:
        print(f"vdlab.grading.release: {error}", file=sys.stderr)
        return 2
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
