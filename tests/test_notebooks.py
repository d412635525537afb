"""The notebooks as code: one source, two versions, clean outputs, safe to re-run.

nbval (in `make test`) executes every notebook cell by cell and compares the
outputs of `# NBVAL_CHECK_OUTPUT` cells. These tests check what nbval cannot:
that the student versions are generated from the solutions and hold no
solution text, that the check cells cannot silently become vacuous, and that
"Run All" works twice in a row in one kernel with the key answers right.
"""

from __future__ import annotations

import json
from pathlib import Path

import nbformat
import pytest

from vdlab import student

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
    """Sessions 1-3 each have a solution notebook, numbered in handout order."""
    assert NAMES == ["01_pendulum.ipynb", "02_quarter_car.ipynb", "03_tyre_braking.ipynb"]


@pytest.mark.parametrize("name", NAMES)
def test_student_version_is_up_to_date(name):
    """The committed student notebook is exactly what `make student` generates."""
    wanted = student._render(student.student_notebook(_read(ROOT / "notebooks/solutions" / name)))
    committed = (STUDENT_DIR / name).read_text(encoding="utf-8")
    assert committed == wanted, f"notebooks/student/{name} is stale: run `make student`"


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


@pytest.mark.parametrize("path", SOLUTIONS + [STUDENT_DIR / n for n in NAMES], ids=str)
def test_outputs_only_where_nbval_checks_them(path):
    """Check cells carry their expected output; every other cell carries none."""
    nb = _read(path)
    checks = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        if student.CHECK in cell.source:
            checks += 1
            assert cell.execution_count == checks  # nbval needs a count on stored outputs
            text = "".join(o.get("text", "") for o in cell.outputs)
            assert text.strip(), f"check cell has no stored output (vacuous check):\n{cell.source}"
        else:
            assert cell.outputs == [], f"unexpected stored output in:\n{cell.source[:200]}"
            assert cell.execution_count is None
    assert checks >= 2


@pytest.mark.parametrize("path", SOLUTIONS + [STUDENT_DIR / n for n in NAMES] + LECTURE, ids=str)
def test_starts_with_an_explicit_matplotlib_line(path):
    first_code = next(c for c in _read(path).cells if c.cell_type == "code")
    assert first_code.source.startswith("%matplotlib ")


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


def test_strip_code_rejects_unbalanced_markers():
    with pytest.raises(ValueError, match="without"):
        student.strip_code("### BEGIN SOLUTION\nx = 1\n")


# Key answers, read from the kernel after running the whole notebook twice.
KEY_ANSWERS = {
    "01_pendulum.ipynb": "json.dumps({'L': L, 'theta0': float(theta[0]), 'n': len(t)})",
    "02_quarter_car.ipynb": "json.dumps({'xs_end': float(xs[-1]), 'xu_end': float(xu[-1])})",
    "03_tyre_braking.ipynb": "json.dumps({'t_stop': result.t_stop, 'x_stop': result.x_stop,"
                             " 'x10': run.x_end, 'V10': run.Vx_end})",
}


@pytest.fixture(scope="module")
def run_twice():
    """Execute each student notebook twice in one kernel; return the final answers."""
    from nbclient import NotebookClient

    results = {}
    for name in NAMES:
        nb = _read(STUDENT_DIR / name)
        probe = nbformat.v4.new_code_cell("import json\nprint(" + KEY_ANSWERS[name] + ")")
        nb.cells = nb.cells + nb.cells + [probe]
        client = NotebookClient(nb, timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": str(STUDENT_DIR)}})
        client.execute()
        texts = [o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.outputs]
        results[name] = (json.loads(nb.cells[-1].outputs[0]["text"]), "\n".join(texts))
    return results


@pytest.mark.parametrize("name", NAMES)
def test_run_all_twice_in_one_kernel(run_twice, name):
    """Run All, then Run All again in the same kernel: no error, no figure-count warning."""
    _answers, text = run_twice[name]
    assert "More than 20 figures" not in text
    assert "Traceback" not in text


def test_key_answers_read_from_the_kernel(run_twice):
    """The notebooks' answers agree with independent facts, not with stored numbers."""
    pend = run_twice["01_pendulum.ipynb"][0]
    assert pend["L"] == 3.0 and pend["n"] > 20
    assert pend["theta0"] == pytest.approx(3.141592653589793 / 6)

    car = run_twice["02_quarter_car.ipynb"][0]
    # At rest 0.15 m up: xu = 0.15 - (ms + mu) g / kt, xs = xu - ms g / K (by hand).
    xu_rest = 0.15 - 440 * 9.81 / 190000
    assert car["xu_end"] == pytest.approx(xu_rest, abs=2e-3)
    assert car["xs_end"] == pytest.approx(xu_rest - 400 * 9.81 / 22000, abs=5e-3)

    tyre = run_twice["03_tyre_braking.ipynb"][0]
    t_exact = (100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 300  # momentum invariant
    assert tyre["t_stop"] == pytest.approx(t_exact, rel=1e-6)
    # The braking force starts at zero (no slip) and grows, so the speed falls along a concave
    # curve: the distance lies between the constant-deceleration triangle and V0 * t_stop.
    assert 0.5 * (100 / 3.6) * t_exact < tyre["x_stop"] < (100 / 3.6) * t_exact
