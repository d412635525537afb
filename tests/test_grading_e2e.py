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

import copy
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
    "huge_output": {},  # right, and a cell that prints HUGE characters (_submission)
    "deleted_test": {},  # right, but the test cell of pendulum_eom deleted (_submission)
}

# Submissions that are not what nbgrader can grade, each refused before grading with its file
# and the reason: student -> (the file, its bytes or a change of the release), words of the status
REFUSED = {
    "not_json": ("01_pendulum.ipynb", b"my answers: T = 3.5 s", "not JSON (line 1, column 1"),
    "latin1": ("01_pendulum.ipynb", "latin-1", "is not UTF-8 text"),
    "empty": ("01_pendulum.ipynb", b"", "01_pendulum.ipynb is empty"),
    "renamed": ("pendulum_final.ipynb", None,
                "01_pendulum.ipynb not submitted; {folder} has pendulum_final.ipynb instead"),
    "changed_id": ("01_pendulum.ipynb", "changed_id", "grade cells that session1 does not have: "
                                                      "my-own-id"),
}
HUGE = 30_000_000  # characters printed by one cell of the huge_output student
DUE = "2030-01-01 12:00:00"  # UTC: correct submits before it, wrong_sign a day after
TIMESTAMPS = {"correct": "2030-01-01 11:00:00.000000 UTC",
              "wrong_sign": "2030-01-02 12:00:00.000000 UTC"}

EXPECTED = {  # student -> (points for pendulum_eom, for pendulum_period), words of the message
    "correct": ((1, 1), ("", "")),
    "wrong_sign": ((0, 0), ("has the wrong sign", "has the wrong sign")),
    "blank": ((0, 0), ("Not done yet", "Not done yet")),
    "hang_in_check": ((0, 1), ("stopped after", "")),
    "hang_at_top": ((1, 1), ("", "")),
    # graded sealed: vdlab's pendulum_eom does not exist in the grading kernel
    "wrapper": ((0, 1), ("pendulum_eom is not available while grading", "")),
    "typed_in": ((0, 0), ("instead of fixed numbers (such as g = 9.81)", "read off the plot")),
    "huge_output": ((1, 1), ("", "")),
    "deleted_test": ((0, 1), ("the cell test_pendulum_eom was deleted from 01_pendulum.ipynb",
                              "")),
}


def _env(tmp: Path | None = None) -> dict:
    """nbgrader finds alembic (and this Python's kernel) on PATH; temporary files go to
    ``tmp``, where the test can see that none are left."""
    env = dict(os.environ)
    if tmp is not None:
        env["TMPDIR"] = str(tmp)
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


def _submission(release, answers: dict | None, student: str = ""):
    nb = nbformat.from_dict(copy.deepcopy(release))
    for cell in nb.cells:
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if answers is not None and gid in answers:
            cell.source = answers[gid]
    if student == "huge_output":  # a cell of their own, at the end
        nb.cells.append(nbformat.v4.new_code_cell(f"print('x' * {HUGE})"))
    if student == "deleted_test":
        nb.cells = [c for c in nb.cells
                    if c.metadata.get("nbgrader", {}).get("grade_id") != grade_id("pendulum_eom")]
    if student == "changed_id":
        test = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id")
                    == grade_id("pendulum_period"))
        test.metadata["nbgrader"]["grade_id"] = "my-own-id"
    return nb


def _refused(release, folder: Path, student: str) -> None:
    name, content, _words = REFUSED[student]
    if content is None or content == "changed_id":
        nbformat.write(_submission(release, None, student), folder / name)
    elif content == "latin-1":
        nb = _submission(release, None)
        nb.cells[0].source += "\n\nRésumé: my own words."
        (folder / name).write_bytes(nbformat.writes(nb).encode("latin-1", "replace"))
    else:
        (folder / name).write_bytes(content)


def _grading_md() -> dict[str, str]:
    """GRADING.md's tested shell blocks, by name."""
    text = (ROOT / "GRADING.md").read_text(encoding="utf-8")
    return {m.group(1): m.group(2)
            for m in re.finditer(r"<!-- tested: (\w+) -->\n```bash\n(.*?)```", text, re.S)}


def _run_block(block: str, cwd: Path, stop_on_error: bool = True) -> subprocess.CompletedProcess:
    """A block of shell commands; without ``stop_on_error`` only the last must succeed (the
    grading exits 1 when some submission was not graded, and the export still runs)."""
    (cwd / "tmp").mkdir(exist_ok=True)
    done = subprocess.run(["bash", "-e" if stop_on_error else "+e", "-c", block], cwd=cwd,
                          env=_env(cwd / "tmp"), capture_output=True, text=True, timeout=600,
                          check=False)
    assert done.returncode == 0, f"{block}\n{done.stdout}\n{done.stderr}"
    return done


def _due_date(course: Path) -> None:
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        gb.update_or_create_assignment(ASSIGNMENT, duedate=DUE)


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
    _due_date(course)
    for student, changes in SUBMISSIONS.items():
        answers = None if changes is None else {**right, **changes}
        folder = course / "submitted" / student / ASSIGNMENT
        folder.mkdir(parents=True)
        nbformat.write(_submission(release, answers, student), folder / SOLUTION.name)
        if student in TIMESTAMPS:
            (folder / "timestamp.txt").write_text(TIMESTAMPS[student], encoding="utf-8")
    for student in REFUSED:
        folder = course / "submitted" / student / ASSIGNMENT
        folder.mkdir(parents=True)
        _refused(release, folder, student)
    done = _run_block(blocks["grade"], checkout, stop_on_error=False)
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
    if student == "deleted_test":
        assert row["status"] == f"graded (cells deleted from the submission: " \
                                f"{grade_id('pendulum_eom')})", row
    else:
        assert row["status"] == "graded", row
    (eom, period), (eom_words, period_words) = EXPECTED[student]
    assert float(row[grade_id("pendulum_eom")]) == eom
    assert float(row[grade_id("pendulum_period")]) == period
    assert eom_words in row[f"{grade_id('pendulum_eom')}: why"]
    assert period_words in row[f"{grade_id('pendulum_period')}: why"]
    if eom == 1:
        assert row[f"{grade_id('pendulum_eom')}: why"] == ""
    if student == "blank":  # nbgrader scores a written answer left as released 0
        assert row["task4-answer"] == "0" and row["task4-answer: why"] == "No response."
    else:
        assert row["task4-answer: why"] == "to grade by hand (a written answer)"
    grades = {c.metadata["nbgrader"]["grade_id"]: c for c in release.cells
              if c.metadata.get("nbgrader", {}).get("grade")}
    autograded = [g for g, c in grades.items() if c.cell_type == "code"]
    assert float(row["score"]) == sum(float(row[g]) for g in autograded)
    assert float(row["max_score"]) == sum(grades[g].metadata["nbgrader"]["points"]
                                          for g in autograded)
    assert float(row["written_max"]) == sum(c.metadata["nbgrader"]["points"]
                                            for c in grades.values() if c.cell_type != "code")
    if student == "blank":
        assert float(row["score"]) == 0 and float(row["bonus"]) == 0


@pytest.mark.timeout(900)
def test_a_crashed_kernel_is_a_failed_grading_never_a_zero(graded):
    course, release, rows, _done = graded
    row = rows["crash"]
    cell = 1 + next(k for k, c in enumerate(release.cells)
                    if c.metadata.get("nbgrader", {}).get("grade_id") == "period-reading")
    assert row["status"].startswith(
        f"grading failed: the kernel died in cell {cell} of {SOLUTION.name} (nbgrader's log: ")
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
    for student in [*REFUSED, "crash"]:  # in nbgrader's export too, with 0 points
        assert float(exported[student]["raw_score"]) == 0, exported[student]


@pytest.mark.timeout(900)
@pytest.mark.parametrize("student", sorted(REFUSED))
def test_a_submission_nbgrader_cannot_grade_is_refused_naming_the_file_and_why(graded, student):
    course, _release, rows, done = graded
    name, _content, words = REFUSED[student]
    folder = course / "submitted" / student / ASSIGNMENT
    status = rows[student]["status"]
    assert status.startswith("refused: ") and words.format(folder=folder) in status, status
    assert name in status
    assert rows[student]["score"] == ""
    assert f"{student}: {status}" in done.stderr  # on the terminal too
    assert "not graded: " in done.stderr


@pytest.mark.timeout(900)
def test_a_failed_student_keeps_nbgrader_s_log_and_no_temporary_folder(graded):
    course, _release, rows, _done = graded
    log = course / "logs" / f"crash-{ASSIGNMENT}.log"
    assert f"(nbgrader's log: logs/{log.name})" in rows["crash"]["status"]
    assert "Kernel died" in log.read_text(encoding="utf-8")
    assert not list((course.parent / "tmp").glob("vdlab-grade-*"))  # nobody's copy is left


@pytest.mark.timeout(900)
def test_submission_times_and_lateness_are_nbgrader_s(graded):
    from nbgrader.api import Gradebook

    course, _release, _rows, _done = graded
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        on_time = gb.find_submission(ASSIGNMENT, "correct")
        late = gb.find_submission(ASSIGNMENT, "wrong_sign")
        assert str(on_time.timestamp) == "2030-01-01 11:00:00"
        assert on_time.total_seconds_late == 0
        assert late.total_seconds_late == 24 * 3600
    with (course / "grades.csv").open(encoding="utf-8") as f:
        exported = {r["student_id"]: r for r in csv.DictReader(f)}
    assert exported["wrong_sign"]["timestamp"] == "2030-01-02 12:00:00"


@pytest.mark.timeout(900)
def test_a_huge_output_is_truncated_and_the_submission_graded(graded):
    course, _release, rows, _done = graded
    nb = nbformat.read(course / "autograded" / "huge_output" / ASSIGNMENT / SOLUTION.name,
                       as_version=4)
    text = "".join(o.get("text", "") for o in nb.cells[-1].outputs)
    assert "output truncated after" in text and len(text) < HUGE / 100
    assert rows["huge_output"]["score"] == rows["correct"]["score"]


@pytest.mark.timeout(60)
def test_the_submissions_are_what_they_claim():
    """The wrong answers of this class are wrong for check() itself (not only in nbgrader):
    in the lab the wrapper is told so, and while graded it cannot even run."""
    namespace: dict = {}
    exec("import numpy as np\nimport vdlab\n" + SUBMISSIONS["wrapper"]["pendulum_eom"], namespace)
    assert "calls vdlab's own" in check("pendulum_eom", namespace["pendulum_eom"]).message


@pytest.fixture(scope="module")
def regraded(graded):
    """The instructor grades a written answer by hand, then regrades one student."""
    from nbgrader.api import Gradebook

    course, _release, rows, _done = graded
    db = f"sqlite:///{course / 'gradebook.db'}"
    with Gradebook(db) as gb:
        grade = gb.find_grade("task4-answer", SOLUTION.stem, ASSIGNMENT, "correct")
        grade.manual_score = 1
        comment = gb.find_comment("task4-answer", SOLUTION.stem, ASSIGNMENT, "correct")
        comment.manual_comment = "Well argued."
        gb.db.commit()
    done = subprocess.run([sys.executable, "-m", "vdlab.grading", ".", ASSIGNMENT, "--student",
                           "correct", "--workers", "1", "--cell-timeout", "30", "--lms",
                           "canvas"], cwd=course, env=_env(course.parent / "tmp"),
                          capture_output=True, text=True, timeout=600, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    with Gradebook(db) as gb:
        grade = gb.find_grade("task4-answer", SOLUTION.stem, ASSIGNMENT, "correct")
        comment = gb.find_comment("task4-answer", SOLUTION.stem, ASSIGNMENT, "correct")
        submission = gb.find_submission(ASSIGNMENT, "correct")
        kept = (grade.manual_score, comment.manual_comment, str(submission.timestamp))
    with (course / f"grades-{ASSIGNMENT}.csv").open(encoding="utf-8") as f:
        after = {row["student"]: row for row in csv.DictReader(f)}
    return course, rows, after, kept


@pytest.mark.timeout(900)
def test_regrading_one_student_keeps_the_manual_grades_and_the_rest_of_the_class(regraded):
    course, before, after, kept = regraded
    assert kept == (1, "Well argued.", "2030-01-01 11:00:00")
    assert set(after) == set(before)  # every row is still there
    for student in set(before) - {"correct"}:
        assert after[student] == before[student]
    assert after["correct"]["written"] == "1" and after["correct"]["task4-answer"] == "1"
    assert after["correct"]["score"] == before["correct"]["score"]


@pytest.mark.timeout(900)
def test_the_canvas_file_has_the_points_of_each_student(regraded):
    course, _before, after, _kept = regraded
    with (course / f"grades-{ASSIGNMENT}-canvas.csv").open(encoding="utf-8") as f:
        lines = list(csv.reader(f))
    assert lines[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", ASSIGNMENT]
    possible = float(after["correct"]["max_score"]) + float(after["correct"]["written_max"])
    assert lines[1][0] == "Points Possible" and float(lines[1][-1]) == possible
    points = {line[3]: line[-1] for line in lines[2:]}
    assert set(points) == set(after)
    assert float(points["correct"]) == float(after["correct"]["score"]) + 1  # + written
    assert points["crash"] == "" and points["empty"] == ""  # not graded: left blank
