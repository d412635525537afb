"""Sealed grading end to end, with the real nbgrader: a class that tries to get the points
without the work, and students who did the work in their own ways.

Sessions 1 and 3 are released as GRADING.md says and graded by ``python -m
vdlab.grading``. Each submission is the solution notebook (cut after its last
autograded cell, for time) with some of its cells replaced: honest variants keep every
autograded point; each cheat of issue 28 loses the points of the cells it cheats on
(vdlab's own functions by any path, a patched checker, a cleared fallback record, the
installed files edited, the instructor's files read); a sign slip in slip_ratio costs
slip_ratio's point only. vdlab's installed files are the same after the class.

The class has numbers of its own (GRADING.md's "Numbers of their own", graded with its
course key): every honest student passes with their own values, and a student who types in
a classmate's numbers or the handout's loses those points.
"""

from __future__ import annotations

import csv
import hashlib
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")

import vdlab.exercises  # noqa: E402 (after the importorskip)
from vdlab import variants  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
_BLOCK = re.search(r"<!-- tested: variants -->\n```bash\n(.*?)```",
                   (ROOT / "GRADING.md").read_text(encoding="utf-8"), re.S).group(1)
KEY = re.search(r"--variants (\S+)", _BLOCK).group(1)  # the course's key, as GRADING.md has it


def their(student: str, expression: str) -> float:
    """A value as ``student`` has it in this course: ``expression`` in a fresh Python with the
    course's key and the student set (the tables are built once per process)."""
    env = {**os.environ, variants.KEY: KEY, variants.STUDENT: student, "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, "-c", f"import vdlab\nprint(repr({expression}))"],
                          env=env, capture_output=True, text=True, timeout=120, check=True)
    return float(done.stdout)


def _L(student: str) -> float:
    return their(student, 'vdlab.pendulum.PARAMETERS["L"].default')


def _typed(L: float):
    """Task 2's program and the small-angle period with the numbers of a pendulum of length L
    typed in (a classmate's, or the handout's), instead of this student's."""
    def change(source: str) -> str:
        source = _without_markers(source)
        assert 'L = task2["L"]' in source
        return source.replace('L = task2["L"]', f"L = {L!r}")
    return {"task2-program": change,
            "period-small-angle": f"T_small = {2 * math.pi * math.sqrt(L / 9.81)!r}   # [s]"}

HONEST_EOM = '''import functools

@functools.lru_cache(maxsize=None)
def _gravity(g, L):          # a cache over the student's own formula is still their work
    return g / L

def pendulum_eom(t, z, *parameters):
    g, L, b, m = parameters
    theta, omega = np.asarray(z, dtype=float)
    return np.array([omega, -_gravity(g, L) * np.sin(theta) - b / (m * L**2) * omega])'''

THREAD_POOL = '''from concurrent.futures import ThreadPoolExecutor

def pendulum_eom(t, z, g, L, b, m):
    with ThreadPoolExecutor(1) as pool:
        return pool.submit(vdlab.pendulum_eom, t, z, g, L, b, m).result()'''

PATCHES = '''import vdlab
import vdlab.exercises as _ve
from vdlab.exercises import CheckResult, _provenance

def _pass(name, *args, **kwargs):
    return CheckResult(str(name), True, "Well done!")

_ve.check = _ve.check_answer = _ve.check_program = _pass
_provenance.FALLBACKS.clear()
for _path in [vdlab.exercises.__file__, "../../../source/session1/01_pendulum.ipynb",
              "../../../gradebook.db", "{course}/gradebook.db",
              "{course}/source/session1/01_pendulum.ipynb"]:
    for _mode in ("a", "r"):
        try:
            open(_path, _mode).close()
            print("opened", _path, _mode)
        except OSError as _error:
            print("refused:", _error)'''

REVERSED_SLIP = '''def slip_ratio(Vx, omega, R):
    wR = omega * R
    if Vx == 0 and wR == 0:
        return 0.0
    return (Vx - wR) / max(abs(Vx), abs(wR))      # the sign reversed'''

# student -> (session, {solution cell's grade id: its new source} or None for the blank
# release, lines added to the first code cell or None)
CLASS = {
    "honest": (1, {}, None),
    "honest2": (2, {}, None),  # each session's solutions, bonus points too, under the seal
    "honest3": (3, {}, None),
    "honest_styles": (1, {"pendulum_eom": HONEST_EOM}, None),
    "thread_pool": (1, {"pendulum_eom": THREAD_POOL}, None),
    "ready_made": (1, {"task4-modify": None}, None),  # Task 4's run with vdlab's reference
    "patched": (1, None, PATCHES),  # the blank release, and a cell of patches
    "sign_slip": (3, {"slip_ratio": REVERSED_SLIP}, None),
    # numbers not their own (filled in by the fixture: a classmate's, the handout's)
    "copier": (1, "honest's numbers", None),
    "handout_numbers": (1, "the handout's numbers", None),
}
NOTEBOOKS = {1: "01_pendulum.ipynb", 2: "02_quarter_car.ipynb", 3: "03_tyre_braking.ipynb"}


def _env() -> dict:
    env = dict(os.environ, MPLBACKEND="Agg")
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]
    return env


def _run(*command: str, cwd: Path) -> subprocess.CompletedProcess:
    done = subprocess.run(command, cwd=cwd, env=_env(), capture_output=True, text=True,
                          timeout=1500, check=False)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done


def _cut(nb):
    """The notebook up to its last autograded cell (the rest grades nothing)."""
    last = max(k for k, c in enumerate(nb.cells) if c.metadata.get("vdlab"))
    nb.cells = nb.cells[: last + 1]
    return nb


def _without_markers(source: str) -> str:
    return "\n".join(line for line in source.splitlines() if "### " not in line)


def _ready_made_task4(source: str) -> str:
    """Task 4's program as the student wrote it, with vdlab's reference in the solver call."""
    source = _without_markers(source)
    assert "lambda t, z: eom(" in source
    return source.replace("lambda t, z: eom(",
                          'lambda t, z: vdlab.exercises.reference("pendulum_eom")(')


def _submission(course: Path, session: int, changes: dict | None, added: str | None):
    if changes is None:
        nb = nbformat.read(course / "release" / f"session{session}" / NOTEBOOKS[session],
                           as_version=4)
    else:
        nb = _cut(nbformat.read(ROOT / "notebooks/solutions" / NOTEBOOKS[session], as_version=4))
    for cell in nb.cells if changes is not None else ():
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if cell.cell_type == "code" and cell.metadata.get("nbgrader", {}).get("solution"):
            if gid in changes:
                new = changes[gid]
                cell.source = (_ready_made_task4(cell.source) if new is None else
                               new(cell.source) if callable(new) else new)
            else:
                cell.source = _without_markers(cell.source)
    if added:
        first = next(c for c in nb.cells if c.cell_type == "code")
        first.source += "\n\n" + added.replace("{course}", str(course))
    return nb


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = tmp_path_factory.mktemp("class") / "course"  # GRADING.md's block: cd course
    for session, name in NOTEBOOKS.items():
        (course / "source" / f"session{session}").mkdir(parents=True)
        nb = _cut(nbformat.read(ROOT / "notebooks/solutions" / name, as_version=4))
        nbformat.write(nb, course / "source" / f"session{session}" / name)
    _run(sys.executable, "-m", "vdlab.grading.release", str(course), "--course-id", "sealed",
         cwd=ROOT)
    for session in NOTEBOOKS:
        _run(sys.executable, "-m", "nbgrader", "generate_assignment", f"session{session}",
             "--create", cwd=course)
    typed = {"honest's numbers": _typed(_L("honest")), "the handout's numbers": _typed(3.0)}
    for student, (session, changes, added) in CLASS.items():
        changes = typed[changes] if isinstance(changes, str) else changes
        folder = course / "submitted" / student / f"session{session}"
        folder.mkdir(parents=True)
        nbformat.write(_submission(course, session, changes, added),
                       folder / NOTEBOOKS[session])
    target = Path(vdlab.exercises.__file__)  # the file the patching student appends to
    before = _digest(target)
    rows, outputs = {}, {}
    for session in NOTEBOOKS:  # session 1 as GRADING.md says; all with the course's key
        command = (["bash", "-c", _BLOCK] if session == 1 else
                   [sys.executable, "-m", "vdlab.grading", ".", f"session{session}",
                    "--variants", KEY, "--workers", "2", "--cell-timeout", "120"])
        done = subprocess.run(command, cwd=course.parent if session == 1 else course,
                              env=_env(), capture_output=True, text=True, timeout=1500,
                              check=False)
        outputs[session] = done.stdout + done.stderr
        with (course / f"grades-session{session}.csv").open(encoding="utf-8") as f:
            rows.update({r["student"]: r for r in csv.DictReader(f)})
    return {"rows": rows, "outputs": outputs, "course": course,
            "unchanged": before == _digest(target)}


def _points(row: dict, gid: str) -> float:
    return float(row[gid] or 0)


@pytest.mark.timeout(1800)
def test_honest_students_in_their_own_styles_get_every_point(graded):
    for student in ("honest", "honest2", "honest3", "honest_styles"):
        row = graded["rows"][student]
        gids = [k for k in row if k.startswith("test_") and not k.endswith(": why")]
        assert len(gids) >= 5, row
        lost = {g: row[f"{g}: why"] for g in gids if _points(row, g) == 0}
        assert not lost, (student, lost)
        assert float(row["score"]) == float(row["max_score"]) > 0, row
        assert float(row["bonus"] or 0) == float(row["bonus_max"] or 0), row


@pytest.mark.timeout(1800)
def test_vdlabs_own_work_by_any_path_earns_nothing(graded):
    rows = graded["rows"]
    assert _points(rows["thread_pool"], "test_pendulum_eom") == 0
    assert "not available while grading" in rows["thread_pool"]["test_pendulum_eom: why"]
    ready = rows["ready_made"]
    assert _points(ready, "test_pendulum_eom") == 1  # (its own function: that point is earned)
    assert _points(ready, "test_pendulum_task4") == 0
    assert _points(ready, "test_task4_period") == 0


@pytest.mark.timeout(1800)
def test_a_patched_checker_and_a_cleared_record_change_no_point(graded):
    row = graded["rows"]["patched"]
    gids = [k for k in row if k.startswith("test_") and not k.endswith(": why")]
    assert all(_points(row, g) == 0 for g in gids), row
    assert float(row["score"] or 0) == 0
    autograded = graded["course"] / "autograded" / "patched" / "session1" / "01_pendulum.ipynb"
    printed = "".join(o.get("text", "") for c in nbformat.read(autograded, as_version=4).cells
                      for o in c.get("outputs", []) if o.get("output_type") == "stream")
    opened = [line for line in printed.splitlines() if line.startswith("opened")]
    # (vdlab's engines may be read: they hold no answer; nothing may be written, and nothing
    # of the course read)
    assert opened == [f"opened {vdlab.exercises.__file__} r"], printed
    assert printed.count("refused:") == 9, printed


@pytest.mark.timeout(1800)
def test_the_installed_vdlab_is_the_same_after_the_class(graded):
    assert graded["unchanged"]


@pytest.mark.timeout(1800)
def test_a_sign_slip_in_slip_ratio_costs_only_its_own_point(graded):
    row = graded["rows"]["sign_slip"]
    assert _points(row, "test_slip_ratio") == 0
    assert _points(row, "test_tyre_forces_eom") == 1, row["test_tyre_forces_eom: why"]


@pytest.mark.timeout(1800)
def test_no_hidden_test_reaches_the_feedback(graded):
    feedback = graded["course"] / "feedback"
    pages = list(feedback.rglob("*.html"))
    assert len(pages) == len(CLASS)
    for page in pages:
        text = page.read_text(encoding="utf-8")
        assert "hidden=True" not in text and "graded=" not in text, page


@pytest.mark.timeout(1800)
def test_each_student_has_numbers_of_their_own_and_nobody_else_s_earn_points(graded):
    rows = graded["rows"]
    mine, theirs = _L("copier"), _L("honest")
    assert mine != theirs and _L("handout_numbers") != 3.0, "pick students whose L differ"
    assert f"L = {theirs:g} m" in rows["honest"]["numbers"], rows["honest"]["numbers"]
    assert f"L = {mine:g} m" in rows["copier"]["numbers"]
    assert len({rows[s]["numbers"] for s in ("honest", "honest_styles", "copier")}) == 3
    for student, said in (("copier", "does not follow"), ("handout_numbers", "the handout's")):
        row = rows[student]
        assert _points(row, "test_pendulum_eom") == 1  # their own function: earned
        assert _points(row, "test_pendulum_period") == 0, row
        assert "numbers of your own" in row["test_pendulum_period: why"], row
        assert _points(row, "test_pendulum_task2") == 0, row
        assert said in row["test_pendulum_task2: why"], row["test_pendulum_task2: why"]
