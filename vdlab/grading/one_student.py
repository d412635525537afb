"""Autograde one student's submission in a course folder of its own (one process each).

Run by ``python -m vdlab.grading`` as ``python -m vdlab.grading.one_student ROOT
ASSIGNMENT STUDENT --cell-timeout S``: nbgrader's autograde and then its feedback,
through nbgrader's own Python API, in a copy of the course that holds only this
student (so several of these run side by side without sharing a gradebook).
Cells run through vdlab.grading.execute's GuardedExecute (a cell that ignores its
interrupt is stopped, a huge output truncated).

Prints one line of JSON, a dict that later keys can be added to without breaking
the reader (vdlab.grading.autograde reads the keys it knows):

    version     1
    autograde   whether nbgrader's autograde worked
    feedback    whether nbgrader's feedback was written
    log         nbgrader's log of both steps
    submission  {"timestamp": ISO time or None} (from the submission's timestamp.txt)
    notebooks   {notebook: {"late_penalty": points,
                            "grades": {grade id: {"score", "max", "needs_manual_grade"}},
                            "comments": {cell name: nbgrader's automatic comment}}}
    messages    {grade id: the error message of its test cell, when it failed}
    numbers     the student's own numbers the checks used ("L = 2.65 m; ..."), "" where
                everyone has the handout's (vdlab.variants)

``scores`` is the one place that reads the points; a verdict computed otherwise
replaces its result there, before the feedback is written from the gradebook.
"""

# vdlab extra: grading
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import nbformat

from vdlab.grading import sealed

VERSION = 1


def scores(root: Path, assignment: str, student: str) -> dict:
    """The submission as nbgrader's autograde left it in ROOT's gradebook: its timestamp
    and, for each notebook, each grade cell's points and each automatic comment."""
    from nbgrader.api import Gradebook

    out: dict = {"submission": {}, "notebooks": {}}
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        submission = gb.find_submission(assignment, student)
        stamp = submission.timestamp
        out["submission"]["timestamp"] = stamp.isoformat() if stamp else None
        for notebook in submission.notebooks:
            out["notebooks"][notebook.name] = {
                "late_penalty": notebook.late_submission_penalty,
                "grades": {g.name: {"score": None if g.auto_score is None else float(g.auto_score),
                                    "max": float(g.max_score),
                                    "needs_manual_grade": bool(g.needs_manual_grade)}
                           for g in notebook.grades},
                "comments": {c.name: c.auto_comment for c in notebook.comments}}
    return out


def error_text(output) -> str:
    """The checker's words from a test cell's error output."""
    if output.ename == "AssertionError" and output.evalue:
        return output.evalue
    if output.ename == "CellTimeoutError" and output.evalue:  # its kernel replaced by a fresh one
        return output.evalue
    if output.ename in ("KeyboardInterrupt", "CellTimeoutError"):
        return "the cell was stopped at the per-cell time limit"
    if output.ename == "NameError":  # the cell that defines it is blank, or failed
        return (f"Not done yet: {output.evalue} (the cell that computes it is still blank, "
                "or it failed)")
    return f"{output.ename}: {output.evalue}"


def messages(autograded: Path) -> dict[str, str]:
    """grade id -> the error message of each test cell that failed."""
    out = {}
    for path in sorted(autograded.glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            gid = cell.metadata.get("nbgrader", {}).get("grade_id")
            errors = [o for o in cell.get("outputs", []) if o.output_type == "error"]
            if gid and errors:
                out[gid] = " ".join(error_text(errors[0]).split())
    return out


def numbers(notebooks: list[str]) -> str:
    """This student's own values of the varied parameters of the sessions whose notebooks
    were graded (all sessions when none is named so), or '' for the handout's numbers."""
    from vdlab import parameters, sessions, variants

    if variants.student() is None:
        return ""
    list(sessions.physics_modules())  # every session's tables built
    graded = [s for s in sessions.SESSIONS.values() if s.notebook in notebooks]
    modules = tuple(f"vdlab.sessions.{s.name}." for s in graded or sessions.SESSIONS.values())
    seen = {}
    for key, table in parameters.TABLES.items():
        if key.startswith(modules):
            for p in table.values():
                if p.vary is not None:
                    seen.setdefault(f"{p.name} = {p.shown(p.default)}", table.title)
    return "; ".join(f"{text} ({title})" for text, title in seen.items())


def _config(root: Path, cell_timeout: int):
    from nbconvert.preprocessors import ClearMetadataPreprocessor
    from nbgrader.preprocessors import (
        AssignLatePenalties,
        CheckCellMetadata,
        IgnorePattern,
        LimitOutput,
        SaveAutoGrades,
    )
    from traitlets.config import Config

    from vdlab.grading.execute import GuardedExecute

    config = Config()
    config.CourseDirectory.root = str(root)
    config.Execute.timeout = cell_timeout  # any cell: stopped (interrupted) after this
    config.Execute.interrupt_on_timeout = True
    # nbgrader's own list (nbgrader/converters/autograde.py), with GuardedExecute for Execute
    config.Autograde.autograde_preprocessors = [
        GuardedExecute, IgnorePattern, ClearMetadataPreprocessor, LimitOutput, SaveAutoGrades,
        AssignLatePenalties, CheckCellMetadata]
    return config


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vdlab.grading.one_student")
    parser.add_argument("root", type=Path)
    parser.add_argument("assignment")
    parser.add_argument("student")
    parser.add_argument("--cell-timeout", type=int, required=True)
    parser.add_argument("--deny", type=Path, action="append", default=[],
                        help="a folder the student's sealed kernel may not read (repeatable)")
    args = parser.parse_args(argv)
    from vdlab import variants

    # the judge and the kernel check against this student's numbers, whoever runs this
    os.environ[variants.STUDENT] = args.student

    # nbgrader runs the alembic command of this environment (its gradebook's migrations)
    os.environ["PATH"] = str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"]
    from nbgrader.apps import NbGraderAPI
    from nbgrader.coursedir import CourseDirectory

    config = _config(args.root, args.cell_timeout)
    # sealed: the notebook runs in a kernel without vdlab's answers; its checks are judged
    # here, and the points are the judge's verdicts (vdlab/grading/sealed.py)
    with sealed.grading_kernel(config, args.root, args.deny) as judge:
        api = NbGraderAPI(coursedir=CourseDirectory(config=config), config=config)
        graded = api.autograde(args.assignment, args.student, force=True, create=True)
    result: dict = {"version": VERSION, "autograde": bool(graded["success"]),
                    "feedback": False, "messages": {}, "sealed": True,
                    "judged": judge.requests}
    log = graded.get("log", "") + graded.get("error", "")
    if judge.failure:
        log += f"\n[ERROR] vdlab's sealed grading kernel could not start:\n{judge.failure}"
    autograded = args.root / "autograded" / args.student / args.assignment
    if graded["success"]:
        why = sealed.score(args.root / "gradebook.db", args.assignment, args.student,
                           judge.verdicts)
        result.update(scores(args.root, args.assignment, args.student))
        result["numbers"] = numbers([f"{name}.ipynb" for name in result["notebooks"]])
        # the judge's words; where no check reached it, what the cell raised (words only:
        # the points are the judge's either way)
        raised = messages(autograded)
        result["messages"] = {gid: raised[gid] if text == sealed.NOT_REACHED and gid in raised
                              else text for gid, text in why.items()}
        sealed.hide_hidden_tests(autograded)
        feedback = api.generate_feedback(args.assignment, args.student, force=True)
        result["feedback"] = bool(feedback["success"])
        log += feedback.get("log", "") + feedback.get("error", "")
    result["log"] = log
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
