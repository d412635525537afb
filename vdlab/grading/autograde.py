"""Grade a class: ``python -m vdlab.grading COURSE ASSIGNMENT`` (see GRADING.md).

COURSE is an nbgrader course folder in which ``nbgrader generate_assignment
ASSIGNMENT`` has run (its gradebook.db knows the grade cells) and the
submissions are in COURSE/submitted/STUDENT/ASSIGNMENT/*.ipynb, as ``nbgrader
collect`` or ``nbgrader zip_collect`` leaves them.

nbgrader autogrades one submission at a time. Here each student is graded by
nbgrader's own autograde in a course folder of its own (a copy of the gradebook
and of that one submission), ``--workers`` of them side by side; the results are
then written into COURSE's gradebook (so ``nbgrader export`` and the formgrader
see them), the autograded notebooks into COURSE/autograded/ and nbgrader's
feedback into COURSE/feedback/STUDENT/ASSIGNMENT/*.html, and the CSV
COURSE/grades-ASSIGNMENT.csv gets one row per student:

    student, status, score, max_score, bonus, then for each grade cell in notebook
    order its points and "<grade id>: why" with the checker's message for each
    lost point ("to grade by hand" for a written answer).

Time limits: a function a check calls stops after vdlab's TIME_LIMIT; any cell
after ``--cell-timeout`` s (nbgrader interrupts it and grades the rest); a whole
submission after ``--submission-timeout`` s. A kernel that dies gives the status
"grading failed: the kernel died in cell N", never a silent 0.
"""

# vdlab extra: grading
from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from vdlab.grading.cells import MARK

CELL_TIMEOUT = 60  # [s] any one cell (nbgrader's Execute.timeout)
SUBMISSION_TIMEOUT = 900  # [s] all of one student's grading


@dataclass
class GradeCell:
    notebook: str
    grade_id: str
    points: float
    bonus: bool
    manual: bool


@dataclass
class Row:
    student: str
    status: str = "graded"
    scores: dict = field(default_factory=dict)  # grade id -> points (None: by hand)
    why: dict = field(default_factory=dict)  # grade id -> the message for lost points
    seconds: float = 0.0


def grade_cells(source: Path) -> list[GradeCell]:
    """The grade cells of the assignment's source notebooks, in notebook order."""
    found = []
    for path in sorted(source.glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade"):
                found.append(GradeCell(path.stem, meta["grade_id"], float(meta["points"]),
                                       bool(cell.metadata.get(MARK, {}).get("bonus")),
                                       cell.cell_type == "markdown" or meta.get("solution",
                                                                                False)))
    return found


def _copy_course(course: Path, assignment: str, student: str, into: Path) -> None:
    """A course folder with the gradebook, the assignment's source and one submission."""
    shutil.copy2(course / "gradebook.db", into / "gradebook.db")
    shutil.copytree(course / "source" / assignment, into / "source" / assignment)
    shutil.copytree(course / "submitted" / student / assignment,
                    into / "submitted" / student / assignment)


def _error_text(output) -> str:
    """The checker's words from a test cell's error output."""
    if output.ename == "AssertionError" and output.evalue:
        return output.evalue
    if output.ename in ("KeyboardInterrupt", "CellTimeoutError"):
        return "the cell was stopped at the per-cell time limit"
    if output.ename == "NameError":  # the cell that defines it is blank, or failed
        return (f"Not done yet: {output.evalue} (the cell that computes it is still blank, "
                "or it failed)")
    return f"{output.ename}: {output.evalue}"


def _messages(autograded: Path) -> dict[str, str]:
    """grade id -> the error message of each test cell that failed."""
    out = {}
    for path in sorted(autograded.glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            gid = cell.metadata.get("nbgrader", {}).get("grade_id")
            errors = [o for o in cell.get("outputs", []) if o.output_type == "error"]
            if gid and errors:
                out[gid] = " ".join(_error_text(errors[0]).split())
    return out


def dying_cell(path: Path, cell_timeout: int) -> int | None:
    """Run a notebook again to find the cell (1-based) in which its kernel dies."""
    from nbclient import NotebookClient
    from nbclient.exceptions import DeadKernelError

    nb = nbformat.read(path, as_version=4)
    started = []
    client = NotebookClient(nb, timeout=cell_timeout, allow_errors=True,
                            interrupt_on_timeout=True, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}},
                            on_cell_start=lambda cell, cell_index: started.append(cell_index))
    try:
        client.execute()
    except DeadKernelError:
        return started[-1] + 1 if started else None
    except Exception:  # another failure: the caller says grading failed without a cell
        return None
    return None


def _failure(log: str, submitted: Path, cell_timeout: int) -> str:
    if "DeadKernelError" in log or "Kernel died" in log or "kernel died" in log:
        for path in sorted(submitted.glob("*.ipynb")):
            cell = dying_cell(path, cell_timeout)
            if cell is not None:
                return f"grading failed: the kernel died in cell {cell} of {path.name}"
        return "grading failed: the kernel died"
    last = [line for line in log.splitlines() if line.strip()][-1:] or ["(no log)"]
    return f"grading failed: nbgrader could not grade it ({last[0].strip()[:200]})"


def grade_one(course: Path, assignment: str, student: str, cell_timeout: int,
              submission_timeout: int) -> tuple[Row, Path | None]:
    """Autograde one student in a course folder of its own; (row, that folder)."""
    row = Row(student)
    start = time.perf_counter()
    root = Path(tempfile.mkdtemp(prefix=f"vdlab-grade-{student}-"))
    _copy_course(course, assignment, student, root)
    command = [sys.executable, "-m", "vdlab.grading.one_student", str(root), assignment,
               student, "--cell-timeout", str(cell_timeout)]
    try:
        done = subprocess.run(command, capture_output=True, text=True,
                              timeout=submission_timeout, cwd=root, check=False)
        result = json.loads(done.stdout.strip().splitlines()[-1]) if done.stdout.strip() \
            else {"autograde": False, "log": done.stderr}
    except subprocess.TimeoutExpired:
        result = {"autograde": False, "log": "", "timeout": True}
    except (json.JSONDecodeError, IndexError):
        result = {"autograde": False, "log": done.stdout + done.stderr}
    autograded = root / "autograded" / student / assignment
    if result.get("timeout"):
        row.status = (f"grading failed: the submission took longer than {submission_timeout} s "
                      "(the --submission-timeout)")
    elif not result["autograde"] or not autograded.exists():
        row.status = _failure(result.get("log", ""), root / "submitted" / student / assignment,
                              cell_timeout)
    else:
        row.why = _messages(autograded)
        _read_scores(root, assignment, student, row)
        if not result.get("feedback"):
            row.status = "graded (nbgrader's feedback could not be written)"
    row.seconds = time.perf_counter() - start
    return row, root if autograded.exists() else None


def _read_scores(root: Path, assignment: str, student: str, row: Row) -> None:
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        for notebook in gb.find_submission(assignment, student).notebooks:
            for grade in notebook.grades:
                row.scores[grade.name] = None if grade.needs_manual_grade else float(grade.score)


def _merge(course: Path, assignment: str, row: Row, root: Path) -> None:
    """Put one student's grades, autograded notebooks and feedback into the course."""
    from nbgrader.api import Gradebook, MissingEntry

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb, \
            Gradebook(f"sqlite:///{root / 'gradebook.db'}") as theirs:
        gb.update_or_create_student(row.student)
        try:
            gb.remove_submission(assignment, row.student)
        except MissingEntry:
            pass
        with warnings.catch_warnings():  # nbgrader's own SQLAlchemy 2 warnings, harmless
            warnings.simplefilter("ignore")
            gb.add_submission(assignment, row.student)
        for notebook in theirs.find_submission(assignment, row.student).notebooks:
            for grade in notebook.grades:
                mine = gb.find_grade(grade.name, notebook.name, assignment, row.student)
                mine.auto_score, mine.needs_manual_grade = grade.auto_score, \
                    grade.needs_manual_grade
            for comment in notebook.comments:
                mine = gb.find_comment(comment.name, notebook.name, assignment, row.student)
                mine.auto_comment = comment.auto_comment
        gb.db.commit()
    for folder in ("autograded", "feedback"):
        source = root / folder / row.student / assignment
        if source.exists():
            target = course / folder / row.student / assignment
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(source, target)


def write_csv(path: Path, cells: list[GradeCell], rows: list[Row]) -> None:
    auto = [c for c in cells if not c.manual]
    header = ["student", "status", "score", "max_score", "bonus"]
    for c in cells:
        header += [c.grade_id, f"{c.grade_id}: why"]
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for row in sorted(rows, key=lambda r: r.student):
            failed = row.status.startswith("grading failed")
            score = sum(row.scores.get(c.grade_id) or 0 for c in auto if not c.bonus)
            bonus = sum(row.scores.get(c.grade_id) or 0 for c in auto if c.bonus)
            line = [row.student, row.status, "" if failed else f"{score:g}",
                    f"{sum(c.points for c in cells if not c.bonus):g}",
                    "" if failed else f"{bonus:g}"]
            for c in cells:
                points = row.scores.get(c.grade_id)
                if failed:
                    line += ["", ""]
                elif c.manual:
                    line += ["", "to grade by hand (a written answer)"]
                else:
                    lost = points is not None and points < c.points
                    line += [f"{points:g}" if points is not None else "",
                             row.why.get(c.grade_id, "") if lost else ""]
            writer.writerow(line)


def grade_class(course: Path, assignment: str, *, workers: int, cell_timeout: int,
                submission_timeout: int, students: list[str] | None = None,
                csv_path: Path | None = None) -> tuple[Path, list[Row]]:
    """Grade every submission of ``assignment`` in ``course``; (the CSV, its rows)."""
    course = course.resolve()
    if not (course / "gradebook.db").exists():
        raise FileNotFoundError(f"no gradebook.db in {course}: run `nbgrader generate_assignment "
                                f"{assignment}` there first")
    submitted = sorted(p.parent.name for p in (course / "submitted").glob(f"*/{assignment}"))
    students = students or submitted
    missing = sorted(set(students) - set(submitted))
    if missing:
        raise ValueError(f"no submission of {assignment} for {', '.join(missing)} in "
                         f"{course / 'submitted'}")
    cells = grade_cells(course / "source" / assignment)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(lambda s: grade_one(course, assignment, s, cell_timeout,
                                                    submission_timeout), students))
    rows = []
    for row, root in results:  # one at a time: the course's gradebook has one writer
        if root is not None:
            _merge(course, assignment, row, root)
            shutil.rmtree(root, ignore_errors=True)
        rows.append(row)
    path = csv_path or course / f"grades-{assignment}.csv"
    write_csv(path, cells, rows)
    return path, rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vdlab.grading", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("course", type=Path, help="the nbgrader course folder")
    parser.add_argument("assignment", help="the assignment's name, e.g. session1")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="submissions graded side by side (default: one per CPU)")
    parser.add_argument("--cell-timeout", type=int, default=CELL_TIMEOUT,
                        help=f"seconds any one cell may run (default {CELL_TIMEOUT})")
    parser.add_argument("--submission-timeout", type=int, default=SUBMISSION_TIMEOUT,
                        help=f"seconds one submission may take (default {SUBMISSION_TIMEOUT})")
    parser.add_argument("--student", action="append", help="grade only this student "
                        "(repeatable)")
    parser.add_argument("--csv", type=Path, help="where to write the CSV (default "
                        "COURSE/grades-ASSIGNMENT.csv)")
    args = parser.parse_args(argv)
    try:
        path, rows = grade_class(args.course, args.assignment, workers=max(1, args.workers),
                                 cell_timeout=args.cell_timeout,
                                 submission_timeout=args.submission_timeout,
                                 students=args.student, csv_path=args.csv)
    except (FileNotFoundError, ValueError) as error:
        print(f"vdlab.grading: {error}", file=sys.stderr)
        return 2
    failed = [r for r in rows if r.status.startswith("grading failed")]
    print(f"graded {len(rows) - len(failed)} of {len(rows)} submissions; wrote {path}")
    for row in failed:
        print(f"  {row.student}: {row.status}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
