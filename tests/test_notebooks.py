"""The notebooks as code: one source, two versions, light clean outputs, safe to re-run.

nbval (in `make test`) executes every notebook cell by cell and compares the
outputs of `# NBVAL_CHECK_OUTPUT` cells. These tests check what nbval cannot:
that the student versions are generated from the solutions and hold no
solution text, that the committed notebooks carry no widget state, no stale
outputs and no answers for the student to read before working them out, that
the check cells cannot silently become vacuous, and (with tests/conftest.py)
that "Run All" works twice in a row in one kernel with the key answers right.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import nbformat
import pytest
from session_tests import corpus, session_of_notebook

from vdlab import student
from vdlab.sessions import SESSIONS

ROOT = Path(__file__).resolve().parents[1]
SOLUTIONS = sorted((ROOT / "notebooks" / "solutions").glob("*.ipynb"))
STUDENT_DIR = ROOT / "notebooks" / "student"
NAMES = [p.name for p in SOLUTIONS]
LECTURE = sorted((ROOT / "notebooks" / "lecture").glob("*.ipynb"))


def _read(path: Path):
    return nbformat.read(path, as_version=4)


def _pairs():
    return [(_read(p), _read(STUDENT_DIR / p.name)) for p in SOLUTIONS]


def test_one_notebook_per_session_in_order():
    """The registry's sessions are numbered 1, 2, 3, ... in handout order with no gap; each
    has its solution notebook NN_<...>.ipynb with its number, and a tests folder with a
    corpus (tests/sessions/<name>/corpus.py); there is no notebook of no session."""
    assert {"01_pendulum.ipynb", "02_quarter_car.ipynb", "03_tyre_braking.ipynb"} <= set(NAMES)
    numbers = [s.number for s in SESSIONS.values()]
    assert numbers == list(range(1, len(numbers) + 1)), numbers
    assert sorted(s.notebook for s in SESSIONS.values()) == NAMES
    for name, session in SESSIONS.items():
        assert int(session.notebook.partition("_")[0]) == session.number, session
        assert (ROOT / "tests" / "sessions" / name / "corpus.py").exists()


@pytest.mark.parametrize("name", NAMES)
def test_student_version_is_up_to_date(name):
    """The committed student notebook is exactly what `make student` generates."""
    wanted = student._render(student.student_notebook(_read(ROOT / "notebooks/solutions" / name)))
    committed = (STUDENT_DIR / name).read_text(encoding="utf-8")
    assert committed == wanted, f"notebooks/student/{name} is stale: run `make student`"


def test_the_readme_s_sessions_table_is_the_registry_s():
    """README.md lists every session of vdlab.sessions, as `make student` writes it."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert student.with_sessions_table(readme) == readme, "README.md is stale: run `make student`"
    for session in SESSIONS.values():
        assert f"| {session.number} | {session.title} |" in readme


@pytest.mark.parametrize("name", NAMES)
def test_student_version_has_no_solution_text(name):
    """No line of a solution region or written answer survives in the student cell."""
    sol, stu = _read(ROOT / "notebooks/solutions" / name), _read(STUDENT_DIR / name)
    assert len(sol.cells) == len(stu.cells)
    n_regions = 0
    for sol_cell, stu_cell in zip(sol.cells, stu.cells, strict=True):
        if student.is_written_answer(sol_cell):
            n_regions += 1
            assert stu_cell.source == student.ANSWER_PLACEHOLDER
        elif sol_cell.cell_type == "code" and student.BEGIN in sol_cell.source:
            n_regions += 1
            one = nbformat.v4.new_notebook(cells=[sol_cell])
            outside = set(student.strip_code(sol_cell.source).splitlines())
            for line in student.solution_lines(one):
                if line not in {s.strip() for s in outside}:
                    assert line not in stu_cell.source, f"solution line leaked: {line!r}"
            assert student.BEGIN not in stu_cell.source and student.END not in stu_cell.source
            assert "YOUR CODE HERE" in stu_cell.source
    assert n_regions >= 2, "each session has exercises and a written answer"


def test_every_handout_blank_is_an_exercise():
    """The handout's ???? (z2dot in 2.1, z3dot and z4dot in 2.2) are blanks for the student."""
    stu = _read(STUDENT_DIR / "02_quarter_car.ipynb")
    text = "\n".join(c.source for c in stu.cells if c.cell_type == "code")
    for blank in ["z2dot = ...", "z3dot = ...", "z4dot = ..."]:
        assert blank in text


@pytest.mark.parametrize("path", LECTURE, ids=str)
def test_lecture_notebook_has_no_outputs(path):
    """The Voila lecture notebook is committed clean: Voila runs it fresh for every visitor."""
    for cell in _read(path).cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None


@pytest.mark.parametrize("path", SOLUTIONS + [STUDENT_DIR / n for n in NAMES] + LECTURE, ids=str)
def test_committed_notebook_is_light(path):
    """No widget state (stale sliders and figures, and answers in them), and under 90 KB
    (Session 2 with its three programs and two extensions: 85 KB)."""
    assert "widgets" not in _read(path).metadata, f"{path.name} stores widget state: run " \
        "`make notebooks` (or turn off Settings > Save Widget State Automatically)"
    assert path.stat().st_size <= 90_000  # (nbgrader's generated test cells: ~0.9 KB each)


@pytest.mark.parametrize("path", SOLUTIONS + [STUDENT_DIR / n for n in NAMES], ids=str)
def test_outputs_only_where_nbval_checks_them(path):
    """Check cells carry their expected output; every other cell carries none.

    In a student copy, check cells tagged `answer` carry none either: nbval runs them
    there without comparing, and compares them in the solution notebook.
    """
    nb = _read(path)
    for_student = path.parent == STUDENT_DIR
    checks = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        if student.keeps_output(cell, for_student):
            checks += 1
            assert cell.execution_count == checks  # nbval needs a count on stored outputs
            text = "".join(o.get("text", "") for o in cell.outputs)
            assert text.strip(), f"check cell has no stored output (vacuous check):\n{cell.source}"
        else:
            assert cell.outputs == [], f"unexpected stored output in:\n{cell.source[:200]}"
            assert cell.execution_count is None
    assert checks >= (1 if for_student else 2)  # at least the handout's test call


@pytest.mark.parametrize("path", SOLUTIONS, ids=str)
def test_answer_tag_marks_check_cells_only(path):
    for cell in _read(path).cells:
        if student.is_answer(cell):
            assert student.is_check(cell), f"`answer` tag on a cell nbval does not check:\n" \
                                           f"{cell.source[:200]}"


_NUMBER = re.compile(r"\d+(?:\.\d+)?")


def _rounds_to(shown: str, secret: str) -> bool:
    """Does the number `shown` give `secret` away, at the precision `secret` is written in?"""
    return round(float(shown), len(secret.partition(".")[2])) == float(secret)


@pytest.mark.parametrize("name", NAMES)
def test_student_outputs_give_no_answers(name):
    """No stored output of a student copy shows a number from the solutions' answers.

    The numbers of the solution regions and written answers (125.3 m, zeta = 1.6, ...)
    are secrets, except those the student copy already shows in its own text (the handout's
    values, a derivation in the notes). Tag a check cell `answer` to keep its output out of
    the student copy.
    """
    sol, stu = _read(ROOT / "notebooks/solutions" / name), _read(STUDENT_DIR / name)
    visible = _NUMBER.findall("\n".join(c.source for c in stu.cells))
    secrets = {n for line in student.solution_lines(sol) for n in _NUMBER.findall(line)
               if not any(_rounds_to(v, n) for v in visible)}
    for cell in stu.cells:
        if cell.cell_type == "code":
            shown = _NUMBER.findall("".join(o.get("text", "") + o.get("data", {}).get(
                "text/plain", "") for o in cell.outputs))
            given_away = sorted({n for n in secrets if any(_rounds_to(v, n) for v in shown)})
            assert not given_away, f"the stored output of this cell gives away {given_away}:\n" \
                                   f"{cell.source[:300]}"


@pytest.mark.parametrize("path", SOLUTIONS + [STUDENT_DIR / n for n in NAMES] + LECTURE, ids=str)
def test_starts_with_an_explicit_matplotlib_line(path):
    first_code = next(c for c in _read(path).cells if c.cell_type == "code")
    assert first_code.source.startswith("%matplotlib ")


def test_clean_outputs_keeps_check_outputs_only():
    """Widget state and plain outputs go; a check cell keeps its output, except an answer
    cell in the student copy."""
    out = nbformat.v4.new_output("stream", name="stdout", text="42\n")
    plain = nbformat.v4.new_code_cell("print(42)", outputs=[out], execution_count=1)
    check = nbformat.v4.new_code_cell(f"{student.CHECK}\nprint(42)", outputs=[out],
                                      execution_count=2)
    answer = nbformat.v4.new_code_cell(f"{student.CHECK}\nprint(42)", outputs=[out],
                                       execution_count=3,
                                       metadata={"tags": [student.ANSWER_TAG]})
    nb = nbformat.v4.new_notebook(cells=[plain, check, answer],
                                  metadata={"widgets": {"state": "stale"}})
    for for_student, kept in [(False, [False, True, True]), (True, [False, True, False])]:
        cleaned = student.clean_outputs(nb, for_student=for_student)
        assert "widgets" not in cleaned.metadata
        assert [bool(c.outputs) for c in cleaned.cells] == kept
        counts = [c.execution_count for c in cleaned.cells]
        assert counts == [None, 1, 2 if kept[2] else None]
    assert nb.metadata.widgets and plain.outputs  # the input notebook is left as it was


def test_strip_code_keeps_a_runnable_placeholder():
    """Each assignment in a solution region becomes `name = ...`; the result compiles."""
    src = "def f(a):\n    b = 1\n    ### BEGIN SOLUTION\n    c = a * 2\n    d = c + 1\n" \
          "    ### END SOLUTION\n    return d\n"
    out = student.strip_code(src)
    assert "c = ...  # YOUR CODE HERE" in out and "d = ...  # YOUR CODE HERE" in out
    assert "a * 2" not in out
    namespace: dict = {}
    exec(compile(out, "<cell>", "exec"), namespace)
    assert namespace["f"](3) is Ellipsis


def test_make_notebooks_nb_runs_that_notebook_only(tmp_path, monkeypatch):
    """`make notebooks NB=...` (vdlab.student --execute --only ...) runs the notebook named and
    no other, and still writes every student copy. (The kernel run itself is recorded, not
    made: nbval runs every notebook anyway.)"""
    solutions, copies = tmp_path / "solutions", tmp_path / "student"
    shutil.copytree(ROOT / "notebooks" / "solutions", solutions)
    ran = []
    monkeypatch.setattr(student, "execute", lambda path, timeout=600: ran.append(path.name))
    only = NAMES[1]
    assert student.main(["--solutions", str(solutions), "--student", str(copies), "--readme",
                         str(tmp_path / "README.md"), "--execute", "--only", only]) == 0
    assert ran == [only]
    assert sorted(p.name for p in copies.glob("*.ipynb")) == NAMES


def test_make_notebooks_names_an_unknown_notebook(tmp_path, capsys):
    code = student.main(["--solutions", str(ROOT / "notebooks" / "solutions"), "--student",
                         str(tmp_path), "--execute", "--only", "2_quarter_car.ipynb"])
    assert code == 2
    error = capsys.readouterr().err
    assert "'2_quarter_car.ipynb'" in error and "02_quarter_car.ipynb" in error


def test_strip_code_rejects_unbalanced_markers():
    with pytest.raises(ValueError, match="without"):
        student.strip_code("### BEGIN SOLUTION\nx = 1\n")


# ----------------------------------------------------------------- Run All twice, key answers
# tests/conftest.py runs each solution notebook's cells a second time in nbval's kernel (items
# named "Cell n (Run All again)"), and after the last run of every solution and student
# notebook prints these expressions from the kernel for check_key_answers.
RERUN_SUFFIX = " (Run All again)"


def _session_corpus(name: str):
    """The corpus of a notebook's session (the registry's record names its notebook):
    tests/sessions/<session>/corpus.py holds the key answers (KEY_ANSWERS, the expression
    the kernel prints, and check_key_answers) besides the right and wrong functions."""
    return corpus(session_of_notebook(name))


KEY_ANSWERS = {name: getattr(_session_corpus(name), "KEY_ANSWERS", "{}") for name in NAMES}


def check_key_answers(name: str, answers: dict) -> None:
    """The notebooks' answers agree with independent facts, not with stored numbers."""
    assert answers.pop("open_figures") <= 20, "figures pile up when the notebook is re-run"
    check = getattr(_session_corpus(name), "check_key_answers", None)
    assert check is not None, f"add KEY_ANSWERS and check_key_answers for {name} to its corpus"
    check(answers)


@pytest.mark.parametrize("name", NAMES)
def test_every_notebook_has_key_answers(name):
    corpus = _session_corpus(name)
    assert hasattr(corpus, "KEY_ANSWERS") and hasattr(corpus, "check_key_answers"), \
        f"{corpus.__file__} needs KEY_ANSWERS and check_key_answers for {name}"


def test_notebooks_run_twice_and_report_key_answers(request):
    """conftest.py's second run and probes are there whenever nbval collects the notebooks."""
    collected = {item.nodeid for item in request.session.items}
    notebooks = {nodeid.split("::")[0] for nodeid in collected if ".ipynb::" in nodeid}
    if not notebooks:
        pytest.skip("the notebooks are not collected: run `make test` (pytest --nbval-lax "
                    "tests notebooks/...) to run them twice and check their key answers")
    for name in NAMES:
        for version in ("solutions", "student"):
            path = f"notebooks/{version}/{name}"
            if path in notebooks:
                assert f"{path}::key answers" in collected
                again = {n for n in collected if n.startswith(path) and n.endswith(RERUN_SUFFIX)}
                n_code = sum(c.cell_type == "code" for c in _read(ROOT / path).cells)
                assert len(again) == (n_code if version == "solutions" else 0)
