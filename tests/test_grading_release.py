"""The three sessions as nbgrader assignments, released with GRADING.md's commands as written.

GRADING.md's `<!-- tested: NAME -->` shell blocks run in a scratch checkout (its
notebooks/solutions/ copied), for session 1 as written and for sessions 2 and 3 with the
names GRADING.md says to change. The release must be the project's student copy
(vdlab.student's placeholders), run blank from top to bottom with no error and "Not done
yet" at every check, keep nbgrader's release behaviour (no solution, hidden test or output,
locked grade cells with their points and checksums), and still fail under `nbgrader validate`.
The other blocks are the instructor's steps: validate, due date, the exchange (a temporary
folder), changed points with --force, and the formgrader.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from datetime import datetime, timezone
from pathlib import Path
from zoneinfo import ZoneInfo

import nbformat
import pytest

from vdlab import student
from vdlab.grading import cells

pytest.importorskip("nbgrader")

from nbgrader.api import Gradebook  # noqa: E402 (after the importorskip)
from nbgrader.utils import compute_checksum  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = sorted((ROOT / "notebooks/solutions").glob("*.ipynb"))
SESSIONS = {f"session{k}": path.name for k, path in enumerate(SOLUTIONS, start=1)}


def _env() -> dict:
    """The activated environment GRADING.md asks for: this Python's bin/ first on PATH."""
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]  # alembic
    env["MPLBACKEND"] = "Agg"
    return env


def _blocks() -> dict[str, str]:
    """GRADING.md's tested shell blocks, by name."""
    text = (ROOT / "GRADING.md").read_text(encoding="utf-8")
    return {m.group(1): m.group(2)
            for m in re.finditer(r"<!-- tested: (\w+) -->\n```bash\n(.*?)```", text, re.S)}


def _for_session(block: str, session: str) -> str:
    """A block written for session 1, for another session (the names GRADING.md says)."""
    if session == "session1":
        return block
    assert "session1" in block, block
    return block.replace("session1", session).replace(SOLUTIONS[0].name, SESSIONS[session])


def _run(block: str, cwd: Path, timeout: int = 900) -> str:
    done = subprocess.run(["bash", "-e", "-c", block], cwd=cwd, env=_env(), capture_output=True,
                          text=True, timeout=timeout, check=False)
    assert done.returncode == 0, f"{block}\n{done.stdout}\n{done.stderr}"
    return done.stdout + done.stderr


def _checkout(tmp: Path) -> Path:
    (tmp / "notebooks/solutions").mkdir(parents=True)
    for path in SOLUTIONS:
        shutil.copy(path, tmp / "notebooks/solutions")
    return tmp


@pytest.fixture(scope="module")
def course(tmp_path_factory) -> Path:
    """All three sessions released with GRADING.md's release block."""
    checkout = _checkout(tmp_path_factory.mktemp("checkout"))
    for session in SESSIONS:
        _run(_for_session(_blocks()["release"], session), checkout)
    return checkout / "course"


def _released(course: Path, session: str):
    return nbformat.read(course / "release" / session / SESSIONS[session], as_version=4)


def _solution(course: Path, session: str):
    """The solution notebook the release was made from (the checkout's copy)."""
    return nbformat.read(course.parent / "notebooks/solutions" / SESSIONS[session], as_version=4)


@pytest.mark.timeout(600)
@pytest.mark.parametrize("session", SESSIONS)
def test_the_release_is_the_student_copy_with_its_test_cells(course, session):
    """Every cell but the test cells is what vdlab.student makes of it; a test cell is the
    solution's, its hidden tests removed and its assert kept for nbgrader only."""
    released, solution = _released(course, session), _solution(course, session)
    copy = student.student_notebook(solution)
    assert len(released.cells) == len(solution.cells) == len(copy.cells)
    for sol, rel, mine in zip(solution.cells, released.cells, copy.cells, strict=True):
        assert student.BEGIN not in rel.source and cells.BEGIN_HIDDEN not in rel.source
        assert "hidden=True" not in rel.source and "NotImplementedError" not in rel.source
        if rel.cell_type == "code":
            assert rel.outputs == [] and rel.execution_count is None
        if cells.is_generated(sol):
            visible = sol.source.split(cells.BEGIN_HIDDEN)[0]
            for line in visible.splitlines():
                if line.startswith("verdict = "):
                    assert line in rel.source
            assert 'if os.environ.get("NBGRADER_EXECUTION")' in rel.source
            assert rel.source.rstrip().endswith("\nverdict")
        else:
            assert rel.source == mine.source


@pytest.mark.timeout(600)
@pytest.mark.parametrize("session", SESSIONS)
def test_the_release_keeps_every_grade_cell_locked_with_its_points(course, session):
    released = {c.metadata["nbgrader"]["grade_id"]: c for c in _released(course, session).cells
                if c.metadata.get("nbgrader", {}).get("grade_id")}
    graded = 0
    for cell in _solution(course, session).cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("grade"):
            graded += 1
            out = released[meta["grade_id"]]
            assert out.metadata["nbgrader"]["points"] == meta["points"]
            assert out.metadata["nbgrader"]["locked"] == meta["locked"]
            if meta["locked"]:  # nbgrader's lock, which the student's Jupyter enforces
                assert out.metadata["editable"] is False and out.metadata["deletable"] is False
            # nbgrader validate compares this checksum with the cell it finds
            assert out.metadata["nbgrader"]["checksum"] == compute_checksum(out)
    assert graded >= 3


# a check cell: one that shows a verdict (not one that only asks `if check_answer(...):`)
_SHOWS_A_VERDICT = re.compile(r"^(verdict = |display\()?check(_answer|_program)?\(", re.M)


@pytest.mark.timeout(1800)
@pytest.mark.parametrize("session", SESSIONS)
def test_the_blank_release_runs_top_to_bottom_saying_not_done_yet(course, session):
    """Run All on the release as the student gets it: no cell raises (nbclient stops at the
    first error), and every check, the notebook's and the test cells', says not done yet."""
    from nbclient import NotebookClient

    nb = _released(course, session)
    folder = course / "release" / session
    NotebookClient(nb, timeout=900, kernel_name="python3", allow_errors=False,
                   store_widget_state=False,
                   resources={"metadata": {"path": str(folder)}}).execute()
    checks = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for output in cell.outputs:  # (a cell may print a NameError it demonstrates and catches)
            assert output.output_type != "error", f"{cell.source}\n---\n{output}"
            assert not (output.get("name") == "stderr" and "Traceback" in output.text), output
        text = "\n".join(json.dumps(output) for output in cell.outputs)
        if _SHOWS_A_VERDICT.search(cell.source):
            checks += 1
            assert "not done yet" in text.lower(), f"{cell.source}\n---\n{text[:2000]}"
    assert checks >= 6


@pytest.mark.timeout(900)
def test_nbgrader_validate_still_fails_a_blank_release(course):
    """The released test cells show their verdict, but nbgrader validate asserts it: a blank
    notebook is not "Success"."""
    out = _run("nbgrader validate release/session1/01_pendulum.ipynb", course)
    assert "VALIDATION FAILED" in out and "Success!" not in out, out
    assert "AssertionError: Not done yet" in out, out


@pytest.mark.timeout(1800)
@pytest.mark.parametrize("session", SESSIONS)
def test_nbgrader_validates_each_source_as_grading_md_says(course, session):
    """GRADING.md's validate block: nbgrader runs the solution notebook, every test passes."""
    out = _run(_for_session(_blocks()["validate"], session), course.parent)
    assert "Success! Your notebook passes all the tests." in out, out


def _port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _formgrader_assignments(course: Path, block: str) -> list[dict]:
    """GRADING.md's formgrader block, with the flags a test needs (no browser, a port and a
    token, root allowed), asked for its assignments the way the formgrader's page asks."""
    port, token = _port(), "vdlab-test-token"
    command = block.strip().splitlines()
    assert command[-1] == "jupyter lab", block
    command[-1] += (f" --no-browser --allow-root --port={port} --ServerApp.port_retries=0"
                    f" --IdentityProvider.token={token}")
    server = subprocess.Popen(["bash", "-e", "-c", "\n".join(command)], cwd=course.parent,
                              env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              start_new_session=True)
    try:
        request = urllib.request.Request(f"http://127.0.0.1:{port}/formgrader/api/assignments",
                                         headers={"Authorization": f"token {token}"})
        deadline = time.monotonic() + 240
        while True:
            try:
                with urllib.request.urlopen(request, timeout=30) as answer:
                    return json.loads(answer.read())
            except OSError:
                assert server.poll() is None, server.stderr.read().decode()
                assert time.monotonic() < deadline, "the formgrader did not answer in 240 s"
                time.sleep(1)
    finally:
        os.killpg(server.pid, 15)  # the server this test started, and only it
        server.wait(timeout=60)


@pytest.mark.timeout(1200)
def test_an_instructors_round_due_date_exchange_formgrader_and_changed_points(tmp_path):
    """GRADING.md's steps in order for session 1: release, due date, the exchange (a
    temporary folder in place of the hub's), the formgrader, then a change of points."""
    checkout = _checkout(tmp_path / "checkout")
    blocks = _blocks()
    course = checkout / "course"
    _run(blocks["release"], checkout)

    _run(blocks["duedate"], checkout)
    stated = re.search(r'--duedate="(\S+ \S+) (\S+)"', blocks["duedate"])
    due = datetime.fromisoformat(stated.group(1)).replace(tzinfo=ZoneInfo(stated.group(2)))
    due_utc = due.astimezone(timezone.utc).replace(tzinfo=None)
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        assert gradebook.find_assignment("session1").duedate == due_utc

    exchange = tmp_path / "exchange"
    exchange.mkdir()
    config = course / "nbgrader_config.py"
    config.write_text(config.read_text(encoding="utf-8") + f"c.Exchange.root = {str(exchange)!r}\n",
                      encoding="utf-8")
    course_id = re.search(r"--course-id (\S+)", blocks["release"]).group(1)
    _run(blocks["exchange"], checkout)
    outbound = exchange / course_id / "outbound" / "session1" / SOLUTIONS[0].name
    release = course / "release" / "session1" / SOLUTIONS[0].name
    assert outbound.read_bytes() == release.read_bytes()

    listed = {a["name"]: a for a in _formgrader_assignments(course, blocks["formgrader"])}
    assert set(listed) == {"session1"}, listed
    assert listed["session1"]["status"] == "released"
    assert datetime.fromisoformat(listed["session1"]["duedate"]).replace(tzinfo=None) == due_utc

    # make student after a spec's change of points: the checkout's solution says 3 points
    source = checkout / "notebooks/solutions" / SOLUTIONS[0].name
    nb = nbformat.read(source, as_version=4)
    gid = cells.grade_id("pendulum_eom")
    [cell] = [c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == gid]
    assert cell.metadata["nbgrader"]["points"] != 3
    cell.metadata["nbgrader"]["points"] = 3
    nbformat.write(nb, source)
    without_force = subprocess.run(["nbgrader", "generate_assignment", "session1"], cwd=course,
                                   env=_env(), capture_output=True, text=True, timeout=600)
    assert "Skipping existing assignment" in without_force.stdout + without_force.stderr
    _run(blocks["changed"], checkout)
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        assert gradebook.find_graded_cell(gid, SOLUTIONS[0].stem, "session1").max_score == 3
        assert gradebook.find_assignment("session1").duedate == due_utc  # kept
    for path in (release, outbound):
        points = {c.metadata["nbgrader"]["grade_id"]: c.metadata["nbgrader"].get("points")
                  for c in nbformat.read(path, as_version=4).cells
                  if c.metadata.get("nbgrader", {}).get("grade_id")}
        assert points[gid] == 3, path


@pytest.mark.timeout(300)
def test_the_config_command_refuses_to_overwrite_a_different_config(tmp_path):
    course = tmp_path / "course"
    course.mkdir()
    (course / "nbgrader_config.py").write_text("c = get_config()\n", encoding="utf-8")
    command = [sys.executable, "-m", "vdlab.grading.release", str(course), "--course-id"]
    done = subprocess.run([*command, "vdlab"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "nbgrader_config.py exists" in done.stderr, done.stderr
    assert "c.CourseDirectory.course_id = 'vdlab'" in done.stderr  # the lines to add
    assert (course / "nbgrader_config.py").read_text(encoding="utf-8") == "c = get_config()\n"
    bad = subprocess.run([*command, "my course", "--force"], capture_output=True, text=True,
                         timeout=120)
    assert bad.returncode == 2 and "'my course'" in bad.stderr, bad.stderr
    again = subprocess.run([*command, "vdlab", "--force"], capture_output=True, text=True,
                           timeout=120)
    assert again.returncode == 0, again.stderr
    assert "PREPROCESSORS" in (course / "nbgrader_config.py").read_text(encoding="utf-8")


def _solution_cell(source: str, grade_id: str = "answer"):
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nbgrader"] = {"solution": True, "grade": False, "locked": False,
                                 "grade_id": grade_id, "schema_version": 3}
    return cell


@pytest.mark.timeout(120)
def test_the_release_refuses_a_stray_marker_naming_notebook_and_cell():
    """nbgrader's ClearSolutions would drop a stray END line silently; vdlab's release says
    where it is, as vdlab.student does."""
    from vdlab.grading.release import RunnableSolutions

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# Intro"),
                                         _solution_cell("x = 1\n### END SOLUTION")])
    resources = {"nbgrader": {"notebook": "01_mine"}}
    with pytest.raises(ValueError, match=r"'01_mine', cell 2 .*'x = 1'.*END SOLUTION"):
        RunnableSolutions().preprocess(nb, resources)


@pytest.mark.timeout(120)
def test_the_release_writes_vdlab_placeholders_in_functions_and_at_the_top():
    from vdlab.grading.release import RunnableSolutions

    top = _solution_cell("### BEGIN SOLUTION\nT_small = 2 * np.pi * np.sqrt(L / g)\n"
                         "### END SOLUTION\nprint(T_small)", "top")
    inside = _solution_cell("def f(a):\n    ### BEGIN SOLUTION\n    b = 2 * a\n"
                            "    ### END SOLUTION\n    return b", "inside")
    nb, _ = RunnableSolutions().preprocess(nbformat.v4.new_notebook(cells=[top, inside]),
                                           {"nbgrader": {"notebook": "x"}})
    assert nb.cells[0].source == "T_small = ...  # YOUR CODE HERE\nprint(T_small)"
    assert nb.cells[1].source == "def f(a):\n    b = ...  # YOUR CODE HERE\n    return b"
    namespace: dict = {}
    for cell in nb.cells:  # both run: print(Ellipsis), and f(3) is Ellipsis
        exec(compile(cell.source, "<cell>", "exec"), namespace)
    assert namespace["f"](3) is Ellipsis


@pytest.mark.timeout(120)
def test_a_test_cell_of_an_unknown_form_is_refused():
    """If vdlab's test cells change form, the release says so instead of releasing cells
    that stop Run All (or that never assert)."""
    from vdlab.grading.release import shown_test

    with pytest.raises(ValueError, match="assert its verdict once"):
        shown_test('verdict = check("f", f)\nassert verdict.passed')
    shown = shown_test('verdict = check("f", f)\nassert verdict.passed, verdict.message')
    assert shown.splitlines()[-1] == "verdict"
