"""`python -m vdlab.grading` refuses what it cannot grade, before grading, naming it.

A tiny nbgrader course (one notebook: a solution cell, its locked autograded test,
a written answer), released once with the real nbgrader; each test works on a
copy of it. Nothing here grades a submission: every input below is refused
before the first kernel starts, which the tests check (no autograded folder).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

pytest.importorskip("nbgrader")

from vdlab.grading import autograde  # noqa: E402 (after the importorskip)

ASSIGNMENT = "tiny"


def _cell(make, source: str, grade_id: str, **flags):
    meta = {"grade": False, "solution": False, "locked": False, "grade_id": grade_id,
            "schema_version": 3, **flags}
    return make(source, metadata={"nbgrader": meta})


def _source():
    return new_notebook(cells=[
        _cell(new_code_cell, "### BEGIN SOLUTION\nanswer = 42\n### END SOLUTION", "answer",
              solution=True),
        _cell(new_code_cell, "assert answer == 42", "test_answer", grade=True, locked=True,
              points=1),
        _cell(new_markdown_cell, "YOUR ANSWER HERE", "why", grade=True, solution=True,
              points=1),
    ], metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                "language": "python"}})


@pytest.fixture(scope="module")
def released(tmp_path_factory) -> Path:
    course = tmp_path_factory.mktemp("tiny-course")
    (course / "source" / ASSIGNMENT).mkdir(parents=True)
    nbformat.write(_source(), course / "source" / ASSIGNMENT / "tiny.ipynb")
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]  # alembic
    subprocess.run([sys.executable, "-m", "nbgrader", "generate_assignment", ASSIGNMENT,
                    "--create"], cwd=course, env=env, check=True, capture_output=True,
                   timeout=300)
    release = nbformat.read(course / "release" / ASSIGNMENT / "tiny.ipynb", as_version=4)
    folder = course / "submitted" / "ann" / ASSIGNMENT
    folder.mkdir(parents=True)
    nbformat.write(release, folder / "tiny.ipynb")
    return course


@pytest.fixture
def course(released, tmp_path) -> Path:
    copy = tmp_path / "course"
    shutil.copytree(released, copy)
    return copy


def _main(capsys, *args) -> tuple[int, str]:
    try:
        code = autograde.main([str(a) for a in args])
    except SystemExit as exit_:  # argparse's refusals
        code = exit_.code
    out = capsys.readouterr()
    return code, out.out + out.err


def _nothing_graded(course: Path) -> None:
    assert not (course / "autograded").exists() and not (course / "feedback").exists()


@pytest.mark.timeout(300)
def test_a_missing_course_folder_is_named(capsys, tmp_path):
    code, text = _main(capsys, tmp_path / "no-such-course", ASSIGNMENT)
    assert code == 2 and "no course folder" in text and "no-such-course" in text


@pytest.mark.timeout(300)
def test_an_unknown_assignment_names_the_ones_there_are(course):
    done = subprocess.run([sys.executable, "-m", "vdlab.grading", str(course), "sesion1"],
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2, done.stdout + done.stderr
    assert "assignment 'sesion1' is not in the gradebook" in done.stderr
    assert "(its assignments: tiny)" in done.stderr
    assert not (course / "grades-sesion1.csv").exists()


@pytest.mark.timeout(300)
@pytest.mark.parametrize("damage", ["missing", "corrupt"])
def test_a_missing_or_corrupt_gradebook_is_named(capsys, course, damage):
    db = course / "gradebook.db"
    if damage == "missing":
        db.unlink()
    else:
        db.write_bytes(b"this is not an SQLite database" * 100)
    code, text = _main(capsys, course, ASSIGNMENT)
    assert code == 2 and str(db) in text
    assert ("no gradebook" if damage == "missing" else "cannot be read") in text
    _nothing_graded(course)


@pytest.mark.timeout(300)
def test_missing_source_notebooks_are_named(capsys, course):
    (course / "source" / ASSIGNMENT / "tiny.ipynb").unlink()
    code, text = _main(capsys, course, ASSIGNMENT)
    assert code == 2 and "source notebooks of tiny are missing" in text and "tiny.ipynb" in text
    _nothing_graded(course)


@pytest.mark.timeout(300)
@pytest.mark.parametrize("where", ["no-such-folder/grades.csv", "."])
def test_a_csv_that_cannot_be_written_is_refused_before_grading(capsys, course, where):
    path = course / where
    code, text = _main(capsys, course, ASSIGNMENT, "--csv", path)
    assert code == 2 and f"cannot write {path}" in text
    _nothing_graded(course)


@pytest.mark.timeout(300)
@pytest.mark.parametrize("option", ["--cell-timeout", "--submission-timeout", "--workers"])
@pytest.mark.parametrize("value", ["0", "-5"])
def test_a_limit_or_worker_count_that_is_not_positive_is_refused(capsys, course, option,
                                                                  value):
    code, text = _main(capsys, course, ASSIGNMENT, option, value)
    assert code == 2 and f"argument {option}: must be > 0, got {value}" in text
    _nothing_graded(course)


@pytest.mark.timeout(300)
def test_the_python_api_refuses_them_too(course):
    with pytest.raises(ValueError, match="--submission-timeout must be > 0, got 0"):
        autograde.grade_class(course, ASSIGNMENT, workers=1, cell_timeout=5,
                              submission_timeout=0)


@pytest.mark.timeout(300)
def test_no_submissions_is_an_error(capsys, course):
    shutil.rmtree(course / "submitted")
    code, text = _main(capsys, course, ASSIGNMENT)
    assert code == 1 and "graded 0 of 0 submissions" in text
    assert "no submissions of tiny" in text


@pytest.mark.timeout(300)
def test_a_refused_submission_is_in_the_csv_the_terminal_and_nbgrader_s_gradebook(capsys,
                                                                                  course):
    from nbgrader.api import Gradebook

    (course / "submitted" / "ann" / ASSIGNMENT / "tiny.ipynb").write_text("{", encoding="utf-8")
    code, text = _main(capsys, course, ASSIGNMENT)
    assert code == 1
    status = "refused: tiny.ipynb is not a notebook: not JSON (line 1, column 2"
    assert f"ann: {status}" in text
    rows = (course / f"grades-{ASSIGNMENT}.csv").read_text(encoding="utf-8")
    assert status in rows
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        notebook = gb.find_submission_notebook("tiny", ASSIGNMENT, "ann")
        assert notebook.score == 0
        assert all(c.auto_comment.startswith(f"vdlab.grading: {status}")
                   for c in notebook.comments)
    _nothing_graded(course)
