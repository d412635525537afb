"""Make the student notebooks from the solution notebooks (one source, two versions).

The solution notebooks in ``notebooks/solutions/`` are the source. Solutions
are marked the way nbgrader marks them, so instructors who use nbgrader can
take the notebooks as they are:

* in code cells, the lines between ``### BEGIN SOLUTION`` and
  ``### END SOLUTION`` are the answer;
* a markdown cell whose metadata has ``nbgrader.solution = true`` is a written
  answer.

The student version replaces each code answer by a placeholder that still
runs: every ``name = <expression>`` line becomes ``name = ...  # YOUR CODE HERE``
(``...`` is Python's Ellipsis, a valid value, so the notebook keeps running and
the checker can say "not done yet"); written answers become "YOUR ANSWER HERE".

Outputs: committed notebooks keep only the outputs of cells marked
``# NBVAL_CHECK_OUTPUT`` (nbval compares those); everything else is cleared,
and no widget state is stored (``metadata.widgets`` would be stale sliders
and figures, hundreds of kB, holding the answers). A check cell whose output
gives an answer away (Task 3.2's stopping distance, say) carries the cell tag
``answer``: its student copy stores no output. nbval still runs that cell in
the student notebook, and compares its output in the solution notebook.

The solution notebooks also get nbgrader's grade cells, written from the
exercise specs (vdlab/grading/cells.py): one locked autograded test per exercise
and numeric answer, with hidden tests, and the written answers as manually
graded cells. In the student copies each test cell is a one-line comment saying
what is graded there.

Usage::

    python -m vdlab.student            # the grade cells, and notebooks/student/ from solutions/
    python -m vdlab.student --check    # exit 1 if either is out of date
    python -m vdlab.student --execute  # first run the solutions and store check outputs
    python -m vdlab.student --execute --only 02_quarter_car.ipynb   # run that one only

It also writes the README's sessions table from vdlab.sessions (``--readme``).
"""

from __future__ import annotations

import argparse
import copy
import json
import re
import sys
from pathlib import Path

import nbformat

from vdlab import sessions
from vdlab.grading import cells

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
CHECK = "# NBVAL_CHECK_OUTPUT"
ANSWER_TAG = "answer"
CODE_PLACEHOLDER = "...  # YOUR CODE HERE"
ANSWER_PLACEHOLDER = "*YOUR ANSWER HERE* — write your answer in this cell."

_ASSIGNMENT = re.compile(r"^(\s*)([A-Za-z_][A-Za-z_0-9]*)\s*=(?!=)")
_MARKER_WORDS = re.compile(r"(BEGIN|END) SOLUTION")  # what nbgrader's release looks for


class NotebookError(ValueError):
    """A solution notebook vdlab.student cannot use; the message names the file and why."""


def read_notebook(path: Path):
    """A solution notebook, or a NotebookError naming the file and what is wrong with it."""
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as error:
        raise NotebookError(f"{path}: not UTF-8 text (byte {error.object[error.start]:#04x} at "
                            f"position {error.start}); a notebook is JSON in UTF-8: was it "
                            "saved in another encoding (latin-1?)") from None
    except OSError as error:
        raise NotebookError(f"{path}: cannot be read ({error.strerror})") from None
    if not text.strip():
        raise NotebookError(f"{path}: the file is empty, not a notebook")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise NotebookError(f"{path}: not JSON ({error.msg} at line {error.lineno}, column "
                            f"{error.colno}), so not a notebook") from None
    if not (isinstance(data, dict) and "cells" in data and "nbformat" in data):
        raise NotebookError(f"{path}: JSON, but not a notebook (a notebook is an object with "
                            "'cells' and 'nbformat')")
    try:
        nb = nbformat.reads(text, as_version=4, capture_validation_error={})
        nbformat.validate(nb)
    except Exception as error:  # nbformat's conversion and schema errors, whatever their class
        reason = getattr(error, "message", None) or str(error)
        raise NotebookError(f"{path}: not a valid notebook ({reason.splitlines()[0]})") from None
    return nb


def describe_cell(index: int, cell) -> str:
    """A cell as a person finds it: its number from 1 and its first line."""
    first = next((line.strip() for line in cell.source.splitlines() if line.strip()), "")
    return f"cell {index + 1} ({cell.cell_type}, starting {first[:60]!r})"


def check_markers(nb, path: Path) -> None:
    """Refuse a notebook whose solution markers would leak or break: unbalanced, nested,
    stray (an END with no BEGIN), or in a Markdown cell. The error names notebook and cell."""
    for index, cell in enumerate(nb.cells):
        where = f"{path}: {describe_cell(index, cell)}"
        if cell.cell_type == "code":
            try:
                _split(cell.source)
            except ValueError as error:
                raise NotebookError(f"{where}: {error}") from None
        elif _MARKER_WORDS.search(cell.source):
            raise NotebookError(f"{where}: solution markers in a {cell.cell_type} cell, which "
                                "vdlab.student leaves as they are (the solution would go to the "
                                "students): make the cell a written answer (nbgrader.solution) "
                                "instead")


def _split(source: str) -> list[tuple[str | None, list[str]]]:
    """A code cell as pieces: (None, [line]) outside a solution, (indent, lines) for one.

    Raises ValueError for unbalanced or nested BEGIN/END SOLUTION markers, and for a
    line that mentions one without being it (nbgrader would take it for a marker).
    """
    pieces: list[tuple[str | None, list[str]]] = []
    region: list[str] | None = None
    for number, line in enumerate(source.splitlines(), start=1):
        stripped = line.strip()
        if stripped == BEGIN:
            if region is not None:
                raise ValueError(f"line {number}: a nested {BEGIN!r} (the region above it "
                                 f"has no {END!r} yet)")
            region = []
            pieces.append((line[: len(line) - len(line.lstrip())], region))
        elif stripped == END:
            if region is None:
                raise ValueError(f"line {number}: {END!r} without {BEGIN!r} before it")
            region = None
        elif _MARKER_WORDS.search(line):
            raise ValueError(f"line {number}: {stripped!r} is not a marker vdlab.student knows, "
                             f"but nbgrader would take it for one: write {BEGIN!r} or {END!r} "
                             "alone on its line")
        elif region is None:
            pieces.append((None, [line]))
        else:
            region.append(line)
    if region is not None:
        raise ValueError(f"{BEGIN!r} without {END!r} after it")
    return pieces


def strip_code(source: str) -> str:
    """Replace every BEGIN/END SOLUTION region of a code cell with runnable placeholders."""
    out: list[str] = []
    for indent, lines in _split(source):
        out.extend(lines if indent is None else _placeholders(lines, indent))
    return "\n".join(out)


def _placeholders(region: list[str], indent: str) -> list[str]:
    """One ``name = ...`` line per variable the solution assigns, in order of appearance.

    Names assigned only inside an if/else of the solution also get a
    placeholder, at the region's own indentation, so the code after the blank
    (``return sx``) still finds them.
    """
    names: list[str] = []
    for line in region:
        match = _ASSIGNMENT.match(line)
        if match and match.group(1).startswith(indent) and match.group(2) not in names:
            names.append(match.group(2))
    if not names:
        return [f"{indent}{CODE_PLACEHOLDER}"]
    return [f"{indent}{name} = {CODE_PLACEHOLDER}" for name in names]


def is_written_answer(cell) -> bool:
    return cell.cell_type == "markdown" and cell.metadata.get("nbgrader", {}).get("solution")


def is_check(cell) -> bool:
    return cell.cell_type == "code" and CHECK in cell.source


def is_answer(cell) -> bool:
    """A check cell whose output is an answer the student should find (tag ``answer``)."""
    return ANSWER_TAG in cell.metadata.get("tags", [])


def keeps_output(cell, for_student: bool = False) -> bool:
    return is_check(cell) and not (for_student and is_answer(cell))


def clean_outputs(nb, for_student: bool = False):
    """Clear every output except those of NBVAL_CHECK_OUTPUT cells, and the widget state.

    Check cells keep a stable execution count (1, 2, 3, ...): nbval refuses a
    cell that has outputs but no count ("unrun reference cell"), and does not
    compare a cell without one. ``for_student`` also clears the answer cells.
    """
    nb = copy.deepcopy(nb)
    nb.metadata.pop("widgets", None)
    count = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        cell.metadata.pop("execution", None)
        if keeps_output(cell, for_student) and cell.outputs:
            count += 1
            cell.execution_count = count
            for output in cell.outputs:
                if "execution_count" in output:
                    output["execution_count"] = count
        else:
            cell.outputs = []
            cell.execution_count = None
    return nb


def student_notebook(nb):
    """The student version of a solution notebook."""
    nb = clean_outputs(nb, for_student=True)
    nb.cells = [cells.student_stand_in(c) if cells.is_generated(c) else c for c in nb.cells]
    for cell in nb.cells:
        if cell.cell_type == "code" and BEGIN in cell.source:
            cell.source = strip_code(cell.source)
        elif is_written_answer(cell):
            cell.source = ANSWER_PLACEHOLDER
    return nb


def solution_lines(nb) -> list[str]:
    """Every non-blank line of every solution region and written answer (for tests)."""
    found: list[str] = []
    for cell in nb.cells:
        if is_written_answer(cell):
            found.extend(line.strip() for line in cell.source.splitlines() if line.strip())
        elif cell.cell_type == "code" and BEGIN in cell.source:
            for indent, lines in _split(cell.source):
                if indent is not None:
                    found.extend(line.strip() for line in lines if line.strip())
    return found


def execute(path: Path, timeout: int = 600) -> None:
    """Run a solution notebook and store it with only its check outputs."""
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=timeout, kernel_name="python3", store_widget_state=False,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    nbformat.write(clean_outputs(nb), path)


TABLE_START = "<!-- the sessions, from vdlab.sessions: `make student` writes this table -->"
TABLE_END = "<!-- end of the sessions -->"


def with_sessions_table(readme: str) -> str:
    """The README with its sessions table (between TABLE_START and TABLE_END) rewritten
    from the registry, so that a new session's folder is its line too."""
    start, end = readme.find(TABLE_START), readme.find(TABLE_END)
    if start < 0 or end < start:
        raise ValueError(f"the README has no sessions table: put the lines {TABLE_START!r} "
                         f"and {TABLE_END!r} where it goes")
    return readme[:start + len(TABLE_START)] + "\n" + sessions.table() + readme[end:]


def _render(nb) -> str:
    return nbformat.writes(nb) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vdlab.student", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--solutions", type=Path, default=Path("notebooks/solutions"))
    parser.add_argument("--student", type=Path, default=Path("notebooks/student"))
    parser.add_argument("--readme", type=Path, default=Path("README.md"),
                        help="whose sessions table to write from vdlab.sessions")
    parser.add_argument("--check", action="store_true", help="only report stale files")
    parser.add_argument("--execute", action="store_true",
                        help="run the solution notebooks first and store their check outputs")
    parser.add_argument("--only", action="append", default=[], metavar="NOTEBOOK",
                        help="with --execute, run only this solution notebook (its file name, "
                             "e.g. 02_quarter_car.ipynb; may be given more than once)")
    args = parser.parse_args(argv)

    sources = sorted(args.solutions.glob("*.ipynb"))
    if not sources:
        print(f"no notebooks in {args.solutions}", file=sys.stderr)
        return 2
    names = [src.name for src in sources]
    unknown = [name for name in args.only if Path(name).name not in names]
    if unknown:
        print(f"no solution notebook {unknown[0]!r} in {args.solutions}; the notebooks are: "
              f"{', '.join(names)}", file=sys.stderr)
        return 2
    run = {Path(name).name for name in args.only} or set(names)
    stale = []
    targets = []
    readme = args.readme.read_text(encoding="utf-8") if args.readme.exists() else ""
    if TABLE_START in readme:
        targets.append((args.readme, with_sessions_table(readme)))
    elif readme:
        print(f"note: {args.readme} has no sessions table ({TABLE_START}), left alone",
              file=sys.stderr)
    try:  # every source read and checked before anything is written
        notebooks = {src: read_notebook(src) for src in sources}
        for src, nb in notebooks.items():
            check_markers(nb, src)
    except NotebookError as error:
        print(f"vdlab.student: {error}", file=sys.stderr)
        return 2
    for src in sources:
        solution = cells.with_grade_cells(notebooks[src])
        if args.execute and src.name in run:
            print(f"executing {src}")
            nbformat.write(solution, src)
            execute(src)
            solution = nbformat.read(src, as_version=4)
        # the solution's nbgrader cells, the student copy
        targets += [(src, _render(solution)),
                    (args.student / src.name, _render(student_notebook(solution)))]
    for target, wanted in targets:
        current = target.read_text(encoding="utf-8") if target.exists() else None
        if current == wanted:
            continue
        stale.append(target)
        if not args.check:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(wanted, encoding="utf-8")
            print(f"wrote {target}")
    if args.check and stale:
        for target in stale:
            print(f"out of date: {target} (run `make student`)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
