"""End to end with the real nbgrader: release, a simulated class, autograde, CSV, feedback.

No mocks: GRADING.md's commands, run as written, release session 1's solution
notebook with nbgrader's generate_assignment (its grade cells as `python -m
vdlab.student` writes them); the submissions are that release with its blanks
filled in the way students fill them; `python -m vdlab.grading` grades them with
nbgrader's autograde, and the test reads the CSV, nbgrader's feedback and
nbgrader's own export.

For time, the session-1 notebook is cut after its last autograded cell (its
plots and explorers grade nothing), keeping its written answer. Everything else
is the committed notebook.
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")

from vdlab.exercises import check  # noqa: E402 (after the importorskip)
from vdlab.grading.cells import grade_id  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SOLUTION = ROOT / "notebooks/solutions/01_pendulum.ipynb"
ASSIGNMENT = "session1"

EOM = '''def pendulum_eom(t, z, g, L, b, m):
    z1 = z[0]
    z2 = z[1]
    z1dot = z2
    z2dot = {z2dot}
    zdot = np.array([z1dot, z2dot])
    return zdot'''
RIGHT = "-(g / L) * np.sin(z1) - (b / (m * L**2)) * z2"
DAMPING_SIGN = "-(g / L) * np.sin(z1) + (b / (m * L**2)) * z2"
FIXED_G = "-(9.81 / L) * np.sin(z1) - (b / (m * L**2)) * z2"
PERIOD = "T_small = {}"

SUBMISSIONS = {  # student -> {grade id of a solution cell: its source}
    "correct": {},  # the solution notebook's own answers
    "wrong_sign": {"pendulum_eom": EOM.format(z2dot=DAMPING_SIGN),
                   "period-small-angle": PERIOD.format("-2 * np.pi * np.sqrt(L / g)")},
    "blank": None,  # the release as it is
    # A loop that never ends. It sleeps, so the cell that --cell-timeout stops (the
    # handout's direct call of the function) waits out its 30 s without taking a core from
    # the other tests; a busy loop is stopped the same way (tests/test_student_code.py).
    "hang_in_check": {"pendulum_eom": EOM.format(z2dot="0.0").replace(
        "    z1 = z[0]",
        "    import time\n    while True:\n        time.sleep(0.01)\n    z1 = z[0]")},
    "hang_at_top": {"period-reading": "import time\nwhile True:\n    time.sleep(0.1)"},
    "crash": {"period-reading": "import os\nos._exit(1)"},
    "wrapper": {"pendulum_eom": "def pendulum_eom(t, z, g, L, b, m):\n"
                                "    return vdlab.pendulum_eom(t, z, g, L, b, m)"},
    "typed_in": {"pendulum_eom": EOM.format(z2dot=FIXED_G),
                 "period-small-angle": PERIOD.format("3.5   # read off the plot")},
}

EXPECTED = {  # student -> (points for pendulum_eom, for pendulum_period), words of the message
    "correct": ((1, 1), ("", "")),
    "wrong_sign": ((0, 0), ("has the wrong sign", "has the wrong sign")),
    "blank": ((0, 0), ("Not done yet", "Not done yet")),
    "hang_in_check": ((0, 1), ("stopped after", "")),
    "hang_at_top": ((1, 1), ("", "")),
    "wrapper": ((0, 1), ("Your function calls vdlab's own pendulum_eom", "")),
    "typed_in": ((0, 0), ("instead of fixed numbers (such as g = 9.81)", "read off the plot")),
}


def _env() -> dict:
    """nbgrader finds alembic (and this Python's kernel) on PATH."""
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]
    return env


def _cut(nb):
    """The notebook up to its last autograded cell, and its written answers."""
    last = max(k for k, c in enumerate(nb.cells) if c.metadata.get("vdlab"))
    written = [c for c in nb.cells[last + 1:] if c.cell_type == "markdown"
               and c.metadata.get("nbgrader", {}).get("grade")]
    nb.cells = nb.cells[: last + 1] + written
    return nb


def _answers_of(nb) -> dict:
    """The solution notebook's answers, as a student would type them (no markers)."""
    out = {}
    for cell in nb.cells:
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if gid and cell.metadata["nbgrader"].get("solution"):
            out[gid] = "\n".join(line for line in cell.source.splitlines()
                                 if "### BEGIN SOLUTION" not in line
                                 and "### END SOLUTION" not in line)
    return out


def _submission(release, answers: dict | None):
    nb = nbformat.from_dict(release)
    for cell in nb.cells:
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if answers is not None and gid in answers:
            cell.source = answers[gid]
    return nb


def _grading_md() -> dict[str, str]:
    """GRADING.md's tested shell blocks, by name."""
    text = (ROOT / "GRADING.md").read_text(encoding="utf-8")
    return {m.group(1): m.group(2)
            for m in re.finditer(r"<!-- tested: (\w+) -->\n```bash\n(.*?)```", text, re.S)}


def _run_block(block: str, cwd: Path) -> subprocess.CompletedProcess:
    done = subprocess.run(["bash", "-e", "-c", block], cwd=cwd, env=_env(),
                          capture_output=True, text=True, timeout=600, check=False)
    assert done.returncode == 0, f"{block}\n{done.stdout}\n{done.stderr}"
    return done


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """GRADING.md's commands, as written, in a checkout whose session-1 notebook is cut."""
    checkout = tmp_path_factory.mktemp("checkout")
    solution = _cut(nbformat.read(SOLUTION, as_version=4))
    (checkout / "notebooks/solutions").mkdir(parents=True)
    nbformat.write(solution, checkout / "notebooks/solutions" / SOLUTION.name)
    blocks = _grading_md()
    _run_block(blocks["release"], checkout)
    course = checkout / "course"
    release = nbformat.read(course / "release" / ASSIGNMENT / SOLUTION.name, as_version=4)
    right = _answers_of(solution)
    for student, changes in SUBMISSIONS.items():
        answers = None if changes is None else {**right, **changes}
        folder = course / "submitted" / student / ASSIGNMENT
        folder.mkdir(parents=True)
        nbformat.write(_submission(release, answers), folder / SOLUTION.name)
    done = _run_block(blocks["grade"], checkout)
    with (course / f"grades-{ASSIGNMENT}.csv").open(encoding="utf-8") as f:
        rows = {row["student"]: row for row in csv.DictReader(f)}
    return course, release, rows, done


@pytest.mark.timeout(900)
def test_the_release_has_no_solutions_and_no_hidden_tests(graded):
    _course, release, _rows, _done = graded
    text = "\n".join(c.source for c in release.cells)
    assert "### BEGIN SOLUTION" not in text and "HIDDEN TESTS" not in text
    assert "hidden=True" not in text
    assert RIGHT not in text
    ids = {c.metadata.get("nbgrader", {}).get("grade_id") for c in release.cells}
    assert {grade_id("pendulum_eom"), grade_id("pendulum_period"), "task4-answer"} <= ids


@pytest.mark.timeout(900)
@pytest.mark.parametrize("student", sorted(EXPECTED))
def test_each_student_gets_the_points_and_the_message_they_earned(graded, student):
    _course, release, rows, _done = graded
    row = rows[student]
    assert row["status"] == "graded", row
    (eom, period), (eom_words, period_words) = EXPECTED[student]
    assert float(row[grade_id("pendulum_eom")]) == eom
    assert float(row[grade_id("pendulum_period")]) == period
    assert eom_words in row[f"{grade_id('pendulum_eom')}: why"]
    assert period_words in row[f"{grade_id('pendulum_period')}: why"]
    if eom == 1:
        assert row[f"{grade_id('pendulum_eom')}: why"] == ""
    assert row["task4-answer: why"] == "to grade by hand (a written answer)"
    grades = {c.metadata["nbgrader"]["grade_id"]: c for c in release.cells
              if c.metadata.get("nbgrader", {}).get("grade")}
    autograded = [g for g, c in grades.items() if c.cell_type == "code"]
    assert float(row["score"]) == sum(float(row[g]) for g in autograded)
    assert float(row["max_score"]) == sum(c.metadata["nbgrader"]["points"]
                                          for c in grades.values())
    if eom == 0:  # the rest of session 1 is computed with vdlab's eom: nothing earned there
        later = [g for g in autograded if g not in (grade_id("pendulum_eom"),
                                                     grade_id("pendulum_period"))]
        assert all(float(row[g]) == 0 for g in later), {g: row[g] for g in later}
    if student == "blank":
        assert float(row["score"]) == 0 and float(row["bonus"]) == 0


@pytest.mark.timeout(900)
def test_a_crashed_kernel_is_a_failed_grading_never_a_zero(graded):
    course, release, rows, _done = graded
    row = rows["crash"]
    cell = 1 + next(k for k, c in enumerate(release.cells)
                    if c.metadata.get("nbgrader", {}).get("grade_id") == "period-reading")
    assert row["status"] == f"grading failed: the kernel died in cell {cell} of {SOLUTION.name}"
    assert row["score"] == "" and row[grade_id("pendulum_eom")] == ""


@pytest.mark.timeout(900)
def test_feedback_and_nbgrader_s_own_export(graded):
    course, _release, rows, _done = graded
    html = (course / "feedback" / "wrong_sign" / ASSIGNMENT / "01_pendulum.html").read_text(
        encoding="utf-8")
    assert "has the wrong sign" in html
    for student in EXPECTED:
        assert (course / "feedback" / student / ASSIGNMENT / "01_pendulum.html").exists()
    with (course / "grades.csv").open(encoding="utf-8") as f:
        exported = {r["student_id"]: r for r in csv.DictReader(f)}
    for student in EXPECTED:
        assert float(exported[student]["raw_score"]) == float(rows[student]["score"])


@pytest.mark.timeout(60)
def test_the_submissions_are_what_they_claim():
    """The wrong answers of this class are wrong for check() itself (not only in nbgrader)."""
    namespace: dict = {}
    exec("import numpy as np\nimport vdlab\n" + SUBMISSIONS["wrapper"]["pendulum_eom"], namespace)
    assert "calls vdlab's own" in check("pendulum_eom", namespace["pendulum_eom"]).message
