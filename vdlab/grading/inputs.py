"""What ``python -m vdlab.grading`` checks before it grades anything.

The course (its folder, its gradebook, the assignment's source notebooks), the
options (time limits, workers, the CSV's path), and then each submission: every
file is read as a notebook and its names compared with the source's, so that a
submission nbgrader cannot grade is refused with its file and the reason
instead of failing later with "see the above traceback".
"""

# vdlab extra: grading
from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

import nbformat


class GradingInputError(ValueError):
    """An input of ``python -m vdlab.grading`` that cannot be graded, and why."""


@dataclass
class Course:
    """A checked course folder and assignment."""

    root: Path
    assignment: str
    notebooks: list[str]  # the assignment's notebooks (file stems), as the gradebook has them

    @property
    def gradebook(self) -> Path:
        return self.root / "gradebook.db"

    @property
    def source(self) -> Path:
        return self.root / "source" / self.assignment

    def submitted(self, student: str = "") -> Path:
        folder = self.root / "submitted"
        return folder / student / self.assignment if student else folder


def positive(value: float, name: str) -> None:
    """Refuse a time limit or count that is not > 0 (nbclient reads 0 as no limit)."""
    if not value > 0:
        raise GradingInputError(f"{name} must be > 0, got {value!r}")


def check_course(course: Path, assignment: str) -> Course:
    """The course folder, its gradebook and the assignment in it, and its source notebooks."""
    root = course.resolve()
    if not root.is_dir():
        raise GradingInputError(f"no course folder {course} ({root} does not exist or is not "
                                "a folder)")
    db = root / "gradebook.db"
    if not db.is_file():
        raise GradingInputError(f"no gradebook {db}: run `nbgrader generate_assignment "
                                f"{assignment}` in {root} first")
    known = gradebook_notebooks(db)
    if assignment not in known:
        names = ", ".join(sorted(known)) or "none"
        raise GradingInputError(f"assignment {assignment!r} is not in the gradebook {db} "
                                f"(its assignments: {names})")
    source = root / "source" / assignment
    found = sorted(p.stem for p in source.glob("*.ipynb"))
    missing = sorted(set(known[assignment]) - set(found))
    if missing:
        raise GradingInputError(f"the source notebooks of {assignment} are missing from "
                                f"{source}: {', '.join(n + '.ipynb' for n in missing)} "
                                "(nbgrader grades against them)")
    return Course(root, assignment, sorted(known[assignment]))


def gradebook_notebooks(db: Path) -> dict[str, list[str]]:
    """assignment -> its notebooks, read from nbgrader's gradebook (read only)."""
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as connection:
            rows = connection.execute(
                "SELECT assignment.name, notebook.name FROM assignment "
                "LEFT JOIN notebook ON notebook.assignment_id = assignment.id").fetchall()
    except sqlite3.Error as error:
        raise GradingInputError(f"the gradebook {db} cannot be read ({error}): is it an "
                                "nbgrader gradebook? `nbgrader generate_assignment` writes "
                                "it") from None
    out: dict[str, list[str]] = {}
    for assignment, notebook in rows:
        out.setdefault(assignment, [])
        if notebook:
            out[assignment].append(notebook)
    return out


def check_writable(path: Path) -> None:
    """Refuse a file that cannot be written, before any grading (not after it)."""
    if path.is_dir():
        raise GradingInputError(f"cannot write {path}: it is a folder")
    existed = path.exists()
    try:
        with path.open("a", encoding="utf-8"):
            pass
    except OSError as error:
        raise GradingInputError(f"cannot write {path}: {error.strerror}") from None
    if not existed:
        path.unlink()


@dataclass
class Submission:
    """One student's submission as read before grading."""

    student: str
    refused: str = ""  # why it cannot be graded ("" when it can)
    missing_cells: dict[str, str] = field(default_factory=dict)  # grade id -> notebook


def grade_ids(nb) -> list[str]:
    return [c.metadata["nbgrader"]["grade_id"] for c in nb.cells
            if c.metadata.get("nbgrader", {}).get("grade_id")]


def read_notebook(path: Path):
    """A notebook, or GradingInputError naming the file and what is wrong with it."""
    data = path.read_bytes()
    if not data.strip():
        raise GradingInputError(f"{path.name} is empty ({len(data)} bytes)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise GradingInputError(f"{path.name} is not UTF-8 text (byte 0x{data[error.start]:02x} "
                                f"at position {error.start}; saved in another encoding, such "
                                "as latin-1?)") from None
    try:
        json.loads(text)
    except json.JSONDecodeError as error:
        raise GradingInputError(f"{path.name} is not a notebook: not JSON (line {error.lineno}, "
                                f"column {error.colno}: {error.msg})") from None
    try:
        return nbformat.reads(text, as_version=4)
    except Exception as error:  # nbformat's validation errors have no common base
        first = str(error).splitlines()[0][:200]
        raise GradingInputError(f"{path.name} is not a Jupyter notebook ({first})") from None


def check_submission(course: Course, student: str,
                     source_ids: dict[str, list[str]]) -> Submission:
    """Read each file of a student's submission and compare its names with the source's."""
    out = Submission(student)
    folder = course.submitted(student)
    files = sorted(folder.glob("*.ipynb"))
    names = {p.stem for p in files}
    missing = [n for n in course.notebooks if n not in names]
    extra = sorted(names - set(course.notebooks))
    if missing:
        wanted = ", ".join(n + ".ipynb" for n in missing)
        if extra:
            out.refused = (f"{wanted} not submitted; {folder} has "
                           f"{', '.join(n + '.ipynb' for n in extra)} instead (renamed? "
                           "nbgrader grades only notebooks named as the source's)")
        else:
            out.refused = f"{wanted} not submitted ({folder} has no such notebook)"
        return out
    for name in course.notebooks:
        try:
            nb = read_notebook(folder / f"{name}.ipynb")
        except GradingInputError as error:
            out.refused = str(error)
            return out
        theirs, ours = grade_ids(nb), source_ids[name]
        unknown = [g for g in theirs if g not in ours]
        if unknown:
            out.refused = (f"{name}.ipynb has grade cells that {course.assignment} does not "
                           f"have: {', '.join(unknown)} (a changed grade_id in the cell's "
                           f"metadata?); nbgrader cannot grade it")
            return out
        for gid in ours:
            if gid not in theirs:
                out.missing_cells[gid] = name
    return out


def source_grade_ids(course: Course) -> dict[str, list[str]]:
    """notebook -> the grade ids (and other nbgrader cell ids) of its source."""
    return {name: grade_ids(read_notebook(course.source / f"{name}.ipynb"))
            for name in course.notebooks}
