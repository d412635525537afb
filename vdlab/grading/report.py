"""The class's grades as files: vdlab.grading's CSV, and the grade files Canvas and
Moodle import.

The CSV (COURSE/grades-ASSIGNMENT.csv) has one row per student:

    student      nbgrader's student id
    status       "graded", "graded (...)" with a note, "refused: <file and reason>" or
                 "grading failed: <reason> (nbgrader's log: logs/...)"
    numbers      the student's own numbers the answers were checked against, where the
                 course gives each student numbers of their own ("L = 2.65 m; ..."),
                 blank where everyone has the handout's
    score        points of the autograded cells, bonus cells not included
    max_score    what those autograded cells are worth: score / max_score is the
                 autograded part, and a perfect submission reads max_score / max_score
    bonus        points of the bonus (Going further) cells, outside max_score
    bonus_max    what they are worth
    written      points given by hand to the written answers (blank until all are)
    written_max  what the written answers are worth
    then for each grade cell in notebook order its points and "<grade id>: why"

Writing the CSV again (``--student``) replaces only the rows of the students
graded; the others stay as they were.
"""

# vdlab extra: grading
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

TOTALS = ["score", "max_score", "bonus", "bonus_max", "written", "written_max"]
BY_HAND = "to grade by hand (a written answer)"
LMS = ("canvas", "moodle")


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
    numbers: str = ""  # the student's own numbers (vdlab.variants), "" for the handout's

    @property
    def graded(self) -> bool:
        return self.status.startswith("graded")


def _number(x: float) -> str:
    return f"{x:g}"


def line(cells: list[GradeCell], row: Row) -> dict[str, str]:
    """One student's CSV row, by column."""
    auto = [c for c in cells if not c.manual]
    written = [c for c in cells if c.manual]
    out = {"student": row.student, "status": row.status, "numbers": row.numbers,
           "max_score": _number(sum(c.points for c in auto if not c.bonus)),
           "bonus_max": _number(sum(c.points for c in auto if c.bonus)),
           "written_max": _number(sum(c.points for c in written))}
    if not row.graded:
        return out
    out["score"] = _number(sum(row.scores.get(c.grade_id) or 0 for c in auto if not c.bonus))
    out["bonus"] = _number(sum(row.scores.get(c.grade_id) or 0 for c in auto if c.bonus))
    by_hand = [row.scores.get(c.grade_id) for c in written]
    if all(p is not None for p in by_hand):
        out["written"] = _number(sum(by_hand))
    for c in cells:
        points = row.scores.get(c.grade_id)
        out[c.grade_id] = "" if points is None else _number(points)
        if c.manual and points is None:
            out[f"{c.grade_id}: why"] = BY_HAND
        elif points is not None and points < c.points:
            out[f"{c.grade_id}: why"] = row.why.get(c.grade_id, "")
    return out


def header(cells: list[GradeCell]) -> list[str]:
    out = ["student", "status", "numbers", *TOTALS]
    for c in cells:
        out += [c.grade_id, f"{c.grade_id}: why"]
    return out


def write_csv(path: Path, cells: list[GradeCell], rows: list[Row], *,
              keep_others: bool = False) -> None:
    """The class CSV; with ``keep_others``, the rows of students not in ``rows`` are kept
    from the file already there."""
    lines = {}
    if keep_others and path.exists():
        with path.open(newline="", encoding="utf-8") as f:
            lines = {r["student"]: r for r in csv.DictReader(f) if r.get("student")}
    lines.update({row.student: line(cells, row) for row in rows})
    columns = header(cells)
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, columns, restval="", extrasaction="ignore")
        writer.writeheader()
        for student in sorted(lines):
            writer.writerow(lines[student])


def read_csv(path: Path) -> dict[str, dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as f:
        return {r["student"]: r for r in csv.DictReader(f)}


def _total(r: dict[str, str]) -> str:
    """What goes to the LMS: the autograded points, the bonus and the written answers'
    points once given (blank for a student not graded)."""
    if not r.get("score"):
        return ""
    return _number(sum(float(r.get(k) or 0) for k in ("score", "bonus", "written")))


def write_lms(lms: str, csv_path: Path, assignment: str, out: Path) -> Path:
    """The grade file an LMS imports, from the class CSV (all of its rows).

    canvas  Canvas's gradebook import: Student, ID, SIS User ID, SIS Login ID, Section,
            then one column named after the assignment, and a "Points Possible" row;
            students are matched by SIS Login ID (the nbgrader student id).
    moodle  Moodle's "Import grades, CSV file": Username, the assignment's points and a
            feedback column (the status); map Username to username and the two
            columns to the grade item and its feedback on import.
    """
    if lms not in LMS:
        raise ValueError(f"--lms must be one of {', '.join(LMS)}, got {lms!r}")
    rows = read_csv(csv_path)
    some = next(iter(rows.values()), {})
    possible = _number(sum(float(some.get(k) or 0) for k in ("max_score", "written_max")))
    with out.open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        if lms == "canvas":
            writer.writerow(["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                             assignment])
            writer.writerow(["Points Possible", "", "", "", "", possible])
            for student, r in sorted(rows.items()):
                writer.writerow([student, "", "", student, "", _total(r)])
        else:
            writer.writerow(["Username", assignment, f"{assignment} feedback"])
            for student, r in sorted(rows.items()):
                writer.writerow([student, _total(r), r.get("status", "")])
    return out
