"""Grade a class: ``python -m vdlab.grading COURSE ASSIGNMENT`` (see GRADING.md).

COURSE is an nbgrader course folder in which ``nbgrader generate_assignment
ASSIGNMENT`` has run (its gradebook.db knows the grade cells) and the
submissions are in COURSE/submitted/STUDENT/ASSIGNMENT/*.ipynb, as ``nbgrader
collect`` or ``nbgrader zip_collect`` leaves them.

Before grading anything, the course, the gradebook, the assignment, its source
notebooks, the options and the CSV's path are checked (inputs.py), and each
submission is read: one that is not a notebook, is named other than the
source's or has a grade cell the source does not have is refused, with the
file and the reason.

nbgrader autogrades one submission at a time. Here each student is graded by
nbgrader's own autograde in a course folder of its own (a copy of the gradebook
and of that one submission, removed afterwards), ``--workers`` of them side by
side (one_student.py); the results are then written into COURSE's gradebook in
place (gradebook.py: manual grades, comments and submission times kept), the
autograded notebooks into COURSE/autograded/ and nbgrader's feedback into
COURSE/feedback/STUDENT/ASSIGNMENT/*.html, and the CSV COURSE/grades-ASSIGNMENT.csv
gets one row per student (report.py describes its columns). ``--lms canvas`` or
``--lms moodle`` also writes the grade file that LMS imports.

Time limits: a function a check calls stops after vdlab's TIME_LIMIT; any cell
after ``--cell-timeout`` s (nbgrader interrupts it and grades the rest; a cell
that ignores the interrupt is stopped: its kernel killed, a fresh one runs the cells above
again and grades the rest, vdlab.grading.execute); a whole
submission after ``--submission-timeout`` s. A kernel that dies gives the status
"grading failed: the kernel died in cell N", never a silent 0. For each failed
student nbgrader's log is kept in COURSE/logs/STUDENT-ASSIGNMENT.log.

The exit status is 0 when every submission was graded, 1 when one was refused or
failed or there was none to grade, 2 for an input that cannot be graded.
"""

# vdlab extra: grading
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from vdlab import variants
from vdlab.grading import gradebook, inputs, report
from vdlab.grading.cells import MARK
from vdlab.grading.inputs import Course, GradingInputError
from vdlab.grading.report import GradeCell, Row, write_csv
from vdlab.grading.resources import default_workers

__all__ = ["GradeCell", "Row", "grade_class", "grade_cells", "main", "write_csv"]

CELL_TIMEOUT = 60  # [s] any one cell (nbgrader's Execute.timeout)
SUBMISSION_TIMEOUT = 900  # [s] all of one student's grading


def grade_cells(course: Course) -> list[GradeCell]:
    """The grade cells of the assignment's source notebooks, in notebook order."""
    found = []
    for name in course.notebooks:
        for cell in inputs.read_notebook(course.source / f"{name}.ipynb").cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade"):
                found.append(GradeCell(name, meta["grade_id"], float(meta["points"]),
                                       bool(cell.metadata.get(MARK, {}).get("bonus")),
                                       cell.cell_type == "markdown" or meta.get("solution",
                                                                                False)))
    return found


def _copy_course(course: Course, student: str, into: Path) -> None:
    """A course folder with the gradebook, the assignment's source and one submission."""
    shutil.copy2(course.gradebook, into / "gradebook.db")
    shutil.copytree(course.source, into / "source" / course.assignment)
    shutil.copytree(course.submitted(student), into / "submitted" / student / course.assignment)


def dying_cell(path: Path, cell_timeout: int) -> int | None:
    """Run a notebook again to find the cell (1-based) in which its kernel dies."""
    import nbformat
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
    except Exception:  # another failure: the caller gives nbgrader's own reason
        return None
    return None


# nbgrader ends its log of a failure with this line; the cause is above it
SEE_ABOVE = "see the the above traceback"


def cause(log: str) -> str:
    """The real cause in nbgrader's log of a failure: the last exception line of its
    traceback (``SomeError: message``), else its last error line."""
    lines = [s.strip() for s in log.splitlines() if s.strip()]
    errors = [s for s in lines if re.match(r"^[A-Za-z_][\w.]*(Error|Exception|Exit)\b", s)]
    if errors:
        return errors[-1][:300]
    logged = [s for s in lines if "ERROR" in s and SEE_ABOVE not in s.lower()]
    return (logged or lines or ["nbgrader wrote no log"])[-1][:300]


def _failure(log: str, submitted: Path, cell_timeout: int) -> str:
    if "DeadKernelError" in log or "Kernel died" in log or "kernel died" in log:
        for path in sorted(submitted.glob("*.ipynb")):
            cell = dying_cell(path, cell_timeout)
            if cell is not None:
                return f"grading failed: the kernel died in cell {cell} of {path.name}"
        return "grading failed: the kernel died"
    return f"grading failed: nbgrader could not grade it ({cause(log)})"


def _run(root: Path, course: Course, student: str, cell_timeout: int,
         submission_timeout: int, key: str) -> dict:
    command = [sys.executable, "-m", "vdlab.grading.one_student", str(root), course.assignment,
               student, "--cell-timeout", str(cell_timeout),
               # the student's sealed kernel may read neither the course nor the folders
               # where the other students are being graded
               "--deny", str(course.root), "--deny", str(root.parent)]
    # whose numbers: the student's (vdlab.variants), in the judge and in the kernel alike
    env = {**os.environ, variants.STUDENT: student, variants.KEY: key}
    try:
        done = subprocess.run(command, capture_output=True, text=True, env=env,
                              timeout=submission_timeout, cwd=root, check=False)
    except subprocess.TimeoutExpired as expired:
        return {"autograde": False, "timeout": True, "log": _text(expired.stderr)}
    try:
        return json.loads(done.stdout.strip().splitlines()[-1])
    except (json.JSONDecodeError, IndexError):
        return {"autograde": False, "log": done.stdout + done.stderr}


def _text(data) -> str:
    return data.decode("utf-8", "replace") if isinstance(data, bytes) else data or ""


def grade_one(course: Course, student: str, cell_timeout: int, submission_timeout: int,
              missing: dict[str, str] | None = None, *,
              workspace: Path | None = None, key: str | None = None) -> tuple[Row, dict]:
    """Autograde one student in a course folder of its own (in ``workspace``, the folder
    of this grading run), removed afterwards; the row and one_student's result (with
    "log" the path of the kept log if it failed). ``key`` is the course's key of numbers of
    their own (vdlab.variants; default $VDLAB_VARIANTS, '' for the handout's numbers)."""
    row = Row(student)
    start = time.perf_counter()
    root = Path(tempfile.mkdtemp(prefix=f"vdlab-grade-{student}-", dir=workspace))
    try:
        _copy_course(course, student, root)
        result = _run(root, course, student, cell_timeout, submission_timeout,
                      variants.course_key() if key is None else key)
        row.numbers = result.get("numbers", "")
        autograded = root / "autograded" / student / course.assignment
        if result.get("timeout"):
            row.status = (f"grading failed: the submission took longer than "
                          f"{submission_timeout} s (the --submission-timeout)")
        elif not result["autograde"] or not autograded.exists():
            row.status = _failure(result.get("log", ""), root / "submitted" / student /
                                  course.assignment, cell_timeout)
        else:
            _reasons(row, result, missing or {})
            if not result.get("feedback"):
                row.status = "graded (nbgrader's feedback could not be written)"
            for folder in ("autograded", "feedback"):
                _replace(root / folder / student / course.assignment,
                         course.root / folder / student / course.assignment)
        if not row.graded:
            result["log"] = str(_keep_log(course, student, result.get("log", "")))
            row.status += f" (nbgrader's log: {Path(result['log']).relative_to(course.root)})"
    finally:
        shutil.rmtree(root, ignore_errors=True)
    row.seconds = time.perf_counter() - start
    return row, result


def _reasons(row: Row, result: dict, missing: dict[str, str]) -> None:
    """The message of each lost point; test cells the student deleted score 0, saying so
    (nbgrader leaves them unscored)."""
    row.why = dict(result.get("messages", {}))
    for notebook in result.get("notebooks", {}).values():  # nbgrader's "No response."
        for name, comment in notebook.get("comments", {}).items():
            if comment and name not in row.why:
                row.why[name] = comment
    named = []
    for gid, notebook in missing.items():
        grade = result.get("notebooks", {}).get(notebook, {}).get("grades", {}).get(gid)
        if grade is None:
            continue
        named.append(gid)
        row.why[gid] = f"the cell {gid} was deleted from {notebook}.ipynb"
        if grade["score"] is None and grade["max"] > 0:
            grade["score"], grade["needs_manual_grade"] = 0.0, False
    if named:
        row.status = f"graded (cells deleted from the submission: {', '.join(named)})"


def _replace(source: Path, target: Path) -> None:
    if source.exists():
        shutil.rmtree(target, ignore_errors=True)
        shutil.copytree(source, target)


def _keep_log(course: Course, student: str, log: str) -> Path:
    path = course.root / "logs" / f"{student}-{course.assignment}.log"
    path.parent.mkdir(exist_ok=True)
    path.write_text(log or "(nbgrader wrote no log)\n", encoding="utf-8")
    return path


def grade_class(course: Path, assignment: str, *, workers: int, cell_timeout: int,
                submission_timeout: int, students: list[str] | None = None,
                csv_path: Path | None = None, lms: str | None = None,
                progress=None, key: str | None = None) -> tuple[Path, list[Row]]:
    """Grade every submission of ``assignment`` in ``course``; (the CSV, its rows).

    Every input is checked first (GradingInputError names the one that is wrong);
    ``progress`` is called with each row as it is finished. ``key``: the course's key of
    numbers of their own (default $VDLAB_VARIANTS), so each student is graded against
    their own numbers."""
    for value, name in ((workers, "--workers"), (cell_timeout, "--cell-timeout"),
                        (submission_timeout, "--submission-timeout")):
        inputs.positive(value, name)
    checked = inputs.check_course(course, assignment)
    path = csv_path or checked.root / f"grades-{assignment}.csv"
    inputs.check_writable(path)
    lms_path = checked.root / f"grades-{assignment}-{lms}.csv" if lms else None
    if lms_path is not None:
        inputs.check_writable(lms_path)
    submitted = sorted(p.parent.name for p in checked.submitted().glob(f"*/{assignment}")
                       if p.is_dir())
    missing = sorted(set(students or []) - set(submitted))
    if missing:
        raise GradingInputError(f"no submission of {assignment} for {', '.join(missing)} in "
                                f"{checked.submitted()}")
    cells = grade_cells(checked)
    source_ids = inputs.source_grade_ids(checked)
    rows = []
    todo = []
    for student in students or submitted:
        seen = inputs.check_submission(checked, student, source_ids)
        if seen.refused:
            rows.append(Row(student, status=f"refused: {seen.refused}"))
            gradebook.record_failure(checked.root, assignment, student, rows[-1].status)
            if progress:
                progress(rows[-1])
        else:
            todo.append(seen)
    grade_ids = {c.grade_id for c in cells}

    workspace = Path(tempfile.mkdtemp(prefix="vdlab-grading-"))  # every student's copy

    def one(seen: inputs.Submission) -> tuple[Row, dict]:
        graded = {g: n for g, n in seen.missing_cells.items() if g in grade_ids}
        return grade_one(checked, seen.student, cell_timeout, submission_timeout, graded,
                         workspace=workspace, key=key)

    try:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            for row, result in pool.map(one, todo):  # one at a time: one gradebook writer
                if row.graded:
                    row.scores = gradebook.merge(checked.root, assignment, row.student, result)
                else:
                    gradebook.record_failure(checked.root, assignment, row.student, row.status)
                rows.append(row)
                if progress:
                    progress(row)
    finally:
        shutil.rmtree(workspace, ignore_errors=True)
    write_csv(path, cells, rows, keep_others=students is not None)
    if lms_path is not None:
        report.write_lms(lms, path, assignment, lms_path)
    return path, rows


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {value} (0 would mean no limit "
                                         "or no worker)")
    return value


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vdlab.grading", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("course", type=Path, help="the nbgrader course folder")
    parser.add_argument("assignment", help="the assignment's name, e.g. session1")
    parser.add_argument("--workers", type=_positive_int, default=None,
                        help="submissions graded side by side (default: as many as the CPUs "
                             "and the memory available hold, see vdlab/grading/resources.py)")
    parser.add_argument("--cell-timeout", type=_positive_int, default=CELL_TIMEOUT,
                        help=f"seconds any one cell may run (default {CELL_TIMEOUT})")
    parser.add_argument("--submission-timeout", type=_positive_int, default=SUBMISSION_TIMEOUT,
                        help=f"seconds one submission may take (default {SUBMISSION_TIMEOUT})")
    parser.add_argument("--student", action="append", help="grade only this student "
                        "(repeatable); the CSV's other rows are kept")
    parser.add_argument("--csv", type=Path, help="where to write the CSV (default "
                        "COURSE/grades-ASSIGNMENT.csv)")
    parser.add_argument("--lms", choices=report.LMS, help="also write the grade file this LMS "
                        "imports: COURSE/grades-ASSIGNMENT-LMS.csv")
    parser.add_argument("--variants", metavar="KEY", default=None,
                        help="the course's key of numbers of their own, as the students' "
                             "servers have it in $VDLAB_VARIANTS (default: this shell's "
                             "$VDLAB_VARIANTS; '' grades everyone against the handout's)")
    args = parser.parse_args(argv)
    workers = args.workers or default_workers()

    def say(row: Row) -> None:
        stream = sys.stdout if row.graded else sys.stderr
        print(f"  {row.student}: {row.status}", file=stream, flush=True)

    try:
        path, rows = grade_class(args.course, args.assignment, workers=workers,
                                 cell_timeout=args.cell_timeout,
                                 submission_timeout=args.submission_timeout,
                                 students=args.student, csv_path=args.csv, lms=args.lms,
                                 progress=say, key=args.variants)
    except GradingInputError as error:
        print(f"vdlab.grading: {error}", file=sys.stderr)
        return 2
    bad = [r for r in rows if not r.graded]
    print(f"graded {len(rows) - len(bad)} of {len(rows)} submissions of {args.assignment} "
          f"({workers} workers); wrote {path}")
    if not rows:
        print(f"vdlab.grading: no submissions of {args.assignment} in "
              f"{args.course / 'submitted'} (expected STUDENT/{args.assignment}/*.ipynb)",
              file=sys.stderr)
    if bad:
        print(f"vdlab.grading: {len(bad)} not graded: "
              f"{', '.join(r.student for r in bad)} (see the status column)", file=sys.stderr)
    return 1 if bad or not rows else 0


if __name__ == "__main__":
    raise SystemExit(main())
