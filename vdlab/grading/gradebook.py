"""One student's grading, written into the course's nbgrader gradebook.

In place, never by removing the submission: the instructor's manual grades and
comments (the written answers, any score they overrode) stay; the submission's
time (from its timestamp.txt, as ``nbgrader collect`` writes it) and each
notebook's late penalty are nbgrader's own, so ``nbgrader export`` and the
formgrader show what vdlab.grading's CSV shows.

A student whose grading failed or was refused is recorded too (nbgrader's export
would otherwise leave them out): a submission whose autograded cells score 0
where nothing was graded before, flagged for manual grading, and with the reason
as the automatic comment of each of its cells, which the formgrader shows.
nbgrader's grades.csv has no column for a reason: the CSV of vdlab.grading has it.
"""

# vdlab extra: grading
from __future__ import annotations

import warnings
from pathlib import Path

from nbgrader.api import Gradebook, MissingEntry
from nbgrader.utils import parse_utc


def _open(course: Path) -> Gradebook:
    with warnings.catch_warnings():  # nbgrader's own SQLAlchemy 2 warnings, harmless
        warnings.simplefilter("ignore")
        return Gradebook(f"sqlite:///{course / 'gradebook.db'}")


def submission_time(folder: Path):
    """The time in a submission's timestamp.txt (nbgrader collect writes it), or None."""
    path = folder / "timestamp.txt"
    if not path.is_file() or not path.read_text(encoding="utf-8").strip():
        return None
    return parse_utc(path.read_text(encoding="utf-8").strip())


def _submission(gb: Gradebook, assignment: str, student: str, timestamp):
    gb.update_or_create_student(student)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if timestamp is not None:
            return gb.update_or_create_submission(assignment, student, timestamp=timestamp)
        return gb.update_or_create_submission(assignment, student)


def merge(course: Path, assignment: str, student: str, result: dict) -> dict[str, float | None]:
    """Write one_student's result into the course gradebook; grade id -> the points nbgrader
    now counts for it (a manual grade where the instructor gave one, else the automatic
    one; None while a written answer waits for its grade)."""
    stamp = result.get("submission", {}).get("timestamp")
    counted = {}
    with _open(course) as gb:
        submission = _submission(gb, assignment, student,
                                 parse_utc(stamp) if stamp else None)
        for notebook in submission.notebooks:
            theirs = result["notebooks"].get(notebook.name)
            if theirs is None:
                continue
            notebook.late_submission_penalty = theirs.get("late_penalty")
            for grade in notebook.grades:
                new = theirs["grades"].get(grade.name)
                if new is None:
                    continue
                grade.auto_score = new["score"]
                # nbgrader's own rule (SaveAutoGrades): a grade given by hand is shown
                # again for review, one that could not be scored automatically waits
                grade.needs_manual_grade = grade.manual_score is not None or \
                    new["score"] is None
                counted[grade.name] = new["score"] if grade.manual_score is None \
                    else float(grade.manual_score)
            for comment in notebook.comments:
                if comment.name in theirs["comments"]:
                    comment.auto_comment = theirs["comments"][comment.name]
        gb.db.commit()
    return counted


def record_failure(course: Path, assignment: str, student: str, reason: str) -> None:
    """A student nbgrader could not grade, in the gradebook with the reason."""
    stamp = None
    try:
        stamp = submission_time(course / "submitted" / student / assignment)
    except ValueError:  # an unreadable timestamp.txt: the reason says enough
        pass
    with _open(course) as gb:
        try:
            gb.find_assignment(assignment)
        except MissingEntry:
            return
        submission = _submission(gb, assignment, student, stamp)
        for notebook in submission.notebooks:
            for grade in notebook.grades:
                if grade.auto_score is None and grade.manual_score is None \
                        and grade.cell.cell_type == "code":
                    grade.auto_score = 0
                grade.needs_manual_grade = True
            for comment in notebook.comments:
                comment.auto_comment = f"vdlab.grading: {reason}"
        gb.db.commit()


def manual_points(course: Path, assignment: str, student: str) -> dict[str, float | None]:
    """grade id -> the points given by hand (None where none were given yet)."""
    with _open(course) as gb:
        try:
            submission = gb.find_submission(assignment, student)
        except MissingEntry:
            return {}
        return {g.name: None if g.manual_score is None else float(g.manual_score)
                for nb in submission.notebooks for g in nb.grades}
