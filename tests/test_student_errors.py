"""`python -m vdlab.student` on a source it cannot use: a clear error naming the file (and the
cell) and the reason, a non-zero exit, and nothing written (issue 28, item 5).

Each case is a folder of solution notebooks with one bad file beside a good one; the command
runs as a subprocess, as an instructor runs it, so a raw traceback would show in stderr.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from vdlab import student

GOOD_CODE = "def f(a):\n    ### BEGIN SOLUTION\n    b = 2 * a\n    ### END SOLUTION\n    return b"


def _notebook(*sources: str, markdown: str = "# A session") -> str:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell(markdown)]
    nb.cells += [nbformat.v4.new_code_cell(source) for source in sources]
    for k, cell in enumerate(nb.cells):
        cell.id = f"cell-{k}"
    return nbformat.writes(nb)


def _run(tmp_path: Path, bad: bytes, name: str = "02_bad.ipynb") -> subprocess.CompletedProcess:
    solutions = tmp_path / "solutions"
    solutions.mkdir()
    (solutions / "01_good.ipynb").write_text(_notebook(GOOD_CODE), encoding="utf-8")
    (solutions / name).write_bytes(bad)
    return subprocess.run(
        [sys.executable, "-m", "vdlab.student", "--solutions", str(solutions),
         "--student", str(tmp_path / "student"), "--readme", str(tmp_path / "README.md")],
        capture_output=True, text=True, timeout=120, check=False)


def _refused(done: subprocess.CompletedProcess, tmp_path: Path, *words: str) -> str:
    assert done.returncode != 0, done.stdout + done.stderr
    assert "Traceback" not in done.stderr, done.stderr
    assert "02_bad.ipynb" in done.stderr, done.stderr
    for word in words:
        assert word in done.stderr, done.stderr
    assert not (tmp_path / "student").exists(), "a student copy was written anyway"
    return done.stderr


LATIN1 = ('{"cells": [{"cell_type": "markdown", "id": "a", "metadata": {}, "source": "Caf\xe9"}],'
          ' "metadata": {}, "nbformat": 4, "nbformat_minor": 5}').encode("latin-1")

FILES = {  # case -> (the bad file's bytes, words the error must say)
    "not JSON": (b"this is not a notebook {", ("not JSON", "line 1")),
    "empty": (b"", ("empty",)),
    "only spaces": (b"  \n", ("empty",)),
    "latin-1": (LATIN1, ("not UTF-8", "0xe9")),
    "JSON, not a notebook": (b'{"a": 1}', ("not a notebook", "'cells'")),
    "a JSON list": (b"[1, 2]", ("not a notebook",)),
    "a broken cell": (json.dumps({"cells": [{"cell_type": "code"}], "metadata": {},
                                  "nbformat": 4, "nbformat_minor": 5}).encode(),
                      ("not a valid notebook",)),
}


@pytest.mark.timeout(180)
@pytest.mark.parametrize("case", FILES, ids=list(FILES))
def test_an_unusable_file_is_named_with_its_reason(tmp_path, case):
    bad, words = FILES[case]
    _refused(_run(tmp_path, bad), tmp_path, *words)


MARKERS = {  # case -> (the bad notebook's code cells, words the error must say)
    "BEGIN without END": ([GOOD_CODE, "x = 1\n### BEGIN SOLUTION\ny = 2"],
                          ("cell 3", "'x = 1'", "without '### END SOLUTION'")),
    "a stray END": ([GOOD_CODE, "x = 1\n### END SOLUTION\ny = 2"],
                    ("cell 3", "line 2", "without '### BEGIN SOLUTION'")),
    "nested BEGIN": (["### BEGIN SOLUTION\n### BEGIN SOLUTION\nx = 1\n### END SOLUTION"],
                     ("cell 2", "line 2", "nested")),
    "a look-alike marker": (["x = 1\n## BEGIN SOLUTION\ny = 2\n### END SOLUTION"],
                            ("cell 2", "'## BEGIN SOLUTION'", "alone on its line")),
}


@pytest.mark.timeout(180)
@pytest.mark.parametrize("case", MARKERS, ids=list(MARKERS))
def test_a_bad_solution_marker_names_notebook_and_cell(tmp_path, case):
    code, words = MARKERS[case]
    _refused(_run(tmp_path, _notebook(*code).encode()), tmp_path, *words)


@pytest.mark.timeout(180)
def test_a_marker_in_a_markdown_cell_is_refused(tmp_path):
    """vdlab.student changes only code cells and written answers: a solution region in any
    other Markdown cell would go to the students as it is."""
    bad = _notebook(markdown="Intro\n### BEGIN SOLUTION\nThe answer is 42.\n### END SOLUTION")
    _refused(_run(tmp_path, bad.encode()), tmp_path, "cell 1", "markdown", "written answer")


@pytest.mark.timeout(180)
def test_a_stray_end_never_reaches_the_student_copy_through_the_api():
    """The check behind the command, called on a notebook directly."""
    nb = nbformat.reads(_notebook("x = 1\n### END SOLUTION"), as_version=4)
    with pytest.raises(student.NotebookError, match=r"my\.ipynb: cell 2 .*END SOLUTION"):
        student.check_markers(nb, Path("my.ipynb"))


@pytest.mark.timeout(180)
def test_good_sources_still_make_their_copies(tmp_path):
    """The checks refuse nothing that is right: two good notebooks, exit 0, both copies."""
    done = _run(tmp_path, _notebook(GOOD_CODE, "y = 3").encode())
    assert done.returncode == 0, done.stderr
    copy = nbformat.read(tmp_path / "student" / "02_bad.ipynb", as_version=4)
    assert copy.cells[1].source == "def f(a):\n    b = ...  # YOUR CODE HERE\n    return b"
    assert (tmp_path / "student" / "01_good.ipynb").exists()
