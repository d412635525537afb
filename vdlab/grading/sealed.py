"""Sealed grading, the grader's side: a judge, a sealed kernel, and points from verdicts.

``grading_kernel`` is wrapped around nbgrader's autograde of one student (in that
student's own course copy, vdlab/grading/one_student.py). It starts the judge
(vdlab/grading/judge.py) in this process, writes the kernel spec of the sealed kernel
(vdlab/grading/sealed_kernel.py) and points nbgrader at it, and tells the kernel which
folders are the instructor's. Afterwards ``score`` writes each grade cell's points into
that course copy's gradebook from the judge's verdicts, never from what the kernel's
cells asserted, and ``hide_hidden_tests`` takes the hidden tests out of the graded
notebooks before nbgrader renders the feedback.
"""

# vdlab extra: grading
from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

import nbformat

from vdlab.grading import sealed_kernel
from vdlab.grading.cells import BEGIN_HIDDEN, END_HIDDEN, MARK
from vdlab.grading.judge import Judge

KERNEL = "vdlab-sealed"  # the kernel spec's name
NOT_REACHED = ("vdlab's checker was never reached in this grade cell (an earlier line "
               "failed, or the check was replaced), so it earns no points. (A test cell written "
               "by hand must name itself in its hidden test: check(..., hidden=True, "
               "graded=\"<its grade id>\"), as vdlab.student writes it.)")


@contextlib.contextmanager
def grading_kernel(config, root: Path, deny: list[Path]) -> Iterator[Judge]:
    """While inside: nbgrader (``config``) runs notebooks in the sealed kernel, whose
    checks the yielded judge answers; ``root`` and ``deny`` are unreadable to it."""
    place = Path(tempfile.mkdtemp(prefix="vdlab-seal-"))
    spec = place / "share" / "jupyter" / "kernels" / KERNEL
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "vdlab.grading.sealed_kernel", "-f",
                 "{connection_file}"],
        "display_name": "Python 3 (vdlab, sealed for grading)", "language": "python"}))
    scratch = place / "tmp"
    scratch.mkdir()
    saved = dict(os.environ)
    judge = Judge(place)
    os.environ.update({
        "JUPYTER_PATH": os.pathsep.join(filter(None, [str(place / "share" / "jupyter"),
                                                     saved.get("JUPYTER_PATH")])),
        sealed_kernel.JUDGE: judge.address,
        sealed_kernel.DENY: os.pathsep.join(str(Path(p).resolve()) for p in [root, *deny]),
        sealed_kernel.TMP: str(scratch), "TMPDIR": str(scratch)})
    config.Execute.kernel_name = KERNEL
    try:
        with judge:
            yield judge
        failure = scratch / sealed_kernel.FAILURE
        if failure.exists():  # (the kernel's own words, for the instructor's log)
            judge.failure = failure.read_text(encoding="utf-8")
    finally:
        os.environ.clear()
        os.environ.update(saved)
        shutil.rmtree(place, ignore_errors=True)


def score(gradebook: Path, assignment: str, student: str, verdicts: dict) -> dict[str, str]:
    """Each autograded cell's points from the judge: full if its verdict passed, else 0.
    Returns grade id -> why, for every cell that lost its points."""
    from nbgrader.api import Gradebook

    why = {}
    with Gradebook(f"sqlite:///{gradebook}") as gb:
        for notebook in gb.find_submission(assignment, student).notebooks:
            for grade in notebook.grades:
                written = grade.needs_manual_grade and grade.auto_score is None
                if grade.cell.cell_type != "code" or written:
                    continue  # a written answer: the instructor grades it
                verdict = verdicts.get(grade.name)
                passed = bool(verdict and verdict.get("passed"))
                grade.auto_score = grade.max_score if passed else 0.0
                grade.needs_manual_grade = False
                if not passed:
                    why[grade.name] = verdict["message"] if verdict else NOT_REACHED
        gb.db.commit()
    return why


def hide_hidden_tests(folder: Path) -> None:
    """The graded notebooks in ``folder`` without their hidden tests' code (students read
    these as feedback): each hidden block becomes one line saying it was there, and a test
    cell's error keeps its words but not the traceback (which quotes the code)."""
    block = re.compile(rf"^{re.escape(BEGIN_HIDDEN)}$.*?^{re.escape(END_HIDDEN)}$", re.S | re.M)
    for path in folder.glob("*.ipynb"):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type == "code" and cell.metadata.get(MARK, {}).get("generated"):
                cell.source = block.sub("# (hidden tests, at samples you have not seen)",
                                        cell.source)
                for output in cell.get("outputs", []):  # a traceback quotes the code
                    if output.get("output_type") == "error":
                        output["traceback"] = [f"{output.get('ename')}: {output.get('evalue')}"]
        nbformat.write(nb, path)
