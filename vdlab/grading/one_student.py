"""Autograde one student's submission in a course folder of its own (one process each).

Run by ``python -m vdlab.grading`` as ``python -m vdlab.grading.one_student ROOT
ASSIGNMENT STUDENT --cell-timeout S``: nbgrader's autograde and then its feedback,
through nbgrader's own Python API, in a copy of the course that holds only this
student (so several of these run side by side without sharing a gradebook).
Prints one line of JSON: whether each step worked, and nbgrader's log.
"""

# vdlab extra: grading
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m vdlab.grading.one_student")
    parser.add_argument("root", type=Path)
    parser.add_argument("assignment")
    parser.add_argument("student")
    parser.add_argument("--cell-timeout", type=int, required=True)
    args = parser.parse_args(argv)

    # nbgrader runs the alembic command of this environment (its gradebook's migrations)
    os.environ["PATH"] = str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"]
    from nbgrader.apps import NbGraderAPI
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config import Config

    config = Config()
    config.CourseDirectory.root = str(args.root)
    config.Execute.timeout = args.cell_timeout  # any cell: stopped (interrupted) after this
    config.Execute.interrupt_on_timeout = True
    api = NbGraderAPI(coursedir=CourseDirectory(config=config), config=config)
    graded = api.autograde(args.assignment, args.student, force=True, create=True)
    feedback = {"success": False, "log": ""}
    if graded["success"]:
        feedback = api.generate_feedback(args.assignment, args.student, force=True)
    print(json.dumps({"autograde": bool(graded["success"]),
                      "feedback": bool(feedback["success"]),
                      "log": graded.get("log", "") + graded.get("error", "") +
                      feedback.get("log", "") + feedback.get("error", "")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
