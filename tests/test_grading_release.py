"""The three sessions as nbgrader assignments: nbgrader validates them and releases them clean."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from vdlab import student
from vdlab.grading import cells

pytest.importorskip("nbgrader")

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = sorted((ROOT / "notebooks/solutions").glob("*.ipynb"))


def _nbgrader(cwd: Path, *args: str) -> str:
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]  # alembic
    env["MPLBACKEND"] = "Agg"
    done = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=800, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout + done.stderr


@pytest.fixture(scope="module")
def release(tmp_path_factory):
    course = tmp_path_factory.mktemp("course")
    (course / "source" / "smoke").mkdir(parents=True)
    for path in SOLUTIONS:
        shutil.copy(path, course / "source" / "smoke")
    _nbgrader(course, "generate_assignment", "smoke", "--create")
    return {p.name: nbformat.read(course / "release" / "smoke" / p.name, as_version=4)
            for p in SOLUTIONS}


@pytest.mark.timeout(300)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_the_release_has_no_solution_hidden_test_or_output(release, path):
    released = release[path.name]
    solution = nbformat.read(path, as_version=4)
    assert len(released.cells) == len(solution.cells)
    for sol, rel in zip(solution.cells, released.cells, strict=True):
        assert "### BEGIN SOLUTION" not in rel.source and cells.BEGIN_HIDDEN not in rel.source
        assert "hidden=True" not in rel.source
        if rel.cell_type == "code":
            assert rel.outputs == []
        if student.is_written_answer(sol):
            assert rel.source.strip() != sol.source.strip()
        elif sol.cell_type == "code" and student.BEGIN in sol.source:
            outside = {line.strip() for line in student.strip_code(sol.source).splitlines()}
            one = nbformat.v4.new_notebook(cells=[sol])
            for line in student.solution_lines(one):
                if line not in outside:
                    assert line not in rel.source, f"solution line released: {line!r}"
            assert "raise NotImplementedError()" in rel.source


@pytest.mark.timeout(300)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_the_release_keeps_every_grade_cell_and_its_points(release, path):
    released = {c.metadata["nbgrader"]["grade_id"]: c for c in release[path.name].cells
                if c.metadata.get("nbgrader", {}).get("grade")}
    for cell in nbformat.read(path, as_version=4).cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("grade"):
            assert released[meta["grade_id"]].metadata["nbgrader"]["points"] == meta["points"]
            assert released[meta["grade_id"]].metadata["nbgrader"]["locked"] == meta["locked"]


@pytest.mark.timeout(900)
def test_nbgrader_validates_the_solution_notebooks(tmp_path):
    """nbgrader runs each solution notebook and finds every test passing."""
    out = _nbgrader(tmp_path, "validate", *map(str, SOLUTIONS))
    assert out.count("Success! Your notebook passes all the tests.") == len(SOLUTIONS), out
