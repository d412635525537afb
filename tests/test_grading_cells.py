"""nbgrader's cells in the solution notebooks come from the exercise specs, once each."""

from __future__ import annotations

import csv
from pathlib import Path

import nbformat
import pytest

from vdlab import student
from vdlab.exercises import ANSWERS, EXERCISES
from vdlab.exercises.program import PROGRAMS
from vdlab.grading import cells
from vdlab.grading.autograde import GradeCell, Row, write_csv

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = sorted((ROOT / "notebooks/solutions").glob("*.ipynb"))


def _read(path):
    return nbformat.read(path, as_version=4)


def _tests(nb) -> dict:
    return {c.metadata["nbgrader"]["grade_id"]: c for c in nb.cells if cells.is_generated(c)}


@pytest.mark.timeout(60)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_the_committed_solutions_carry_their_grade_cells(path):
    """`python -m vdlab.student` has run: writing the cells again changes nothing."""
    nb = _read(path)
    assert student._render(cells.with_grade_cells(nb)) == path.read_text(encoding="utf-8")


@pytest.mark.timeout(60)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_regenerating_is_idempotent_and_never_doubles_a_cell(path):
    once = cells.with_grade_cells(_read(path))
    twice = cells.with_grade_cells(once)
    assert student._render(once) == student._render(twice)
    ids = [c.metadata.get("nbgrader", {}).get("grade_id") for c in twice.cells]
    ids = [i for i in ids if i]
    assert len(ids) == len(set(ids)), "a grade id twice"


@pytest.mark.timeout(60)
def test_every_exercise_answer_and_program_is_graded_once_with_its_spec_s_points():
    tests = {}
    for path in SOLUTIONS:
        for gid, cell in _tests(_read(path)).items():
            assert gid not in tests, f"{gid} in two notebooks"
            tests[gid] = cell
    expected = {}
    for ex in EXERCISES.values():
        for function in (ex.name, *ex.variants):
            expected[cells.grade_id(function)] = (ex.points, ex.bonus, f'check("{ex.name}", '
                                                                   f"{function})")
    text = "\n".join(c.source for path in SOLUTIONS for c in _read(path).cells
                     if not cells.is_generated(c))
    for answer in ANSWERS.values():  # each answer a notebook asks for
        if f'check_answer("{answer.name}", ' in text:
            expected[cells.grade_id(answer.name)] = (answer.points, answer.bonus,
                                                     f'check_answer("{answer.name}", ')
    for program in PROGRAMS.values():  # each program a notebook checks
        if f'check_program("{program.name}", ' in text:
            expected[cells.grade_id(program.name)] = (program.points, False,
                                                      f'check_program("{program.name}", ')
    assert set(tests) == set(expected)
    for gid, (points, bonus, call) in expected.items():
        cell = tests[gid]
        meta = cell.metadata["nbgrader"]
        assert meta["grade"] and meta["locked"] and not meta["solution"]
        assert meta["points"] == points
        assert bool(cell.metadata["vdlab"].get("bonus")) == bonus
        assert call in cell.source
        assert "assert verdict.passed, verdict.message" in cell.source


@pytest.mark.timeout(60)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_each_test_follows_the_notebook_s_own_check_and_hides_other_samples(path):
    nb = _read(path)
    for k, cell in enumerate(nb.cells):
        if not cells.is_generated(cell):
            continue
        call = next(line for line in cell.source.splitlines() if line.startswith("verdict = "))
        checked = call.split("(", 1)[1].split(",")[0]  # '"pendulum_eom"'
        before = "\n".join(c.source for c in nb.cells[:k] if c.cell_type == "code")
        assert checked in before, f"{checked}: nothing before the test checks it"
        if call.startswith("verdict = check("):
            hidden = cell.source.split(cells.BEGIN_HIDDEN)[1].split(cells.END_HIDDEN)[0]
            assert "hidden=True" in hidden


@pytest.mark.timeout(60)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_written_answers_are_manually_graded_cells(path):
    answers = [c for c in _read(path).cells if student.is_written_answer(c)]
    assert answers
    for cell in answers:
        meta = cell.metadata["nbgrader"]
        assert meta["grade"] is True and meta["solution"] is True and meta["points"] > 0


@pytest.mark.timeout(60)
@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_the_student_copies_say_what_is_graded_without_a_test_that_stops_run_all(path):
    copy = _read(ROOT / "notebooks/student" / path.name)
    stand_ins = [c for c in copy.cells if cells.is_generated(c)]
    assert len(stand_ins) == len(_tests(_read(path)))
    for cell in stand_ins:
        assert all(line.startswith("#") for line in cell.source.splitlines())
        assert "point" in cell.source and "hidden" not in cell.source
        assert "nbgrader" not in cell.metadata


@pytest.mark.timeout(60)
def test_every_program_is_checked_and_graded_in_a_notebook():
    """Each registered program (the student's own solve and figure) is asked for somewhere,
    and graded there."""
    text = "\n".join(c.source for path in SOLUTIONS for c in _read(path).cells
                     if not cells.is_generated(c))
    graded = {gid for path in SOLUTIONS for gid in _tests(_read(path))}
    for program in PROGRAMS.values():
        assert f'check_program("{program.name}", ' in text, program.name
        assert cells.grade_id(program.name) in graded, program.name


@pytest.mark.timeout(60)
def test_a_check_program_call_gets_a_locked_cell_after_it_with_the_same_inputs():
    name = next(iter(PROGRAMS))
    program = PROGRAMS[name]
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("t, Z = 1, 2"),
        nbformat.v4.new_code_cell(f'check_program("{name}", t_x, Z_x, fig_x)'),
        nbformat.v4.new_markdown_cell("text"),
    ])
    out = cells.with_grade_cells(nb)
    assert [c.cell_type for c in out.cells] == ["code", "code", "code", "markdown"]
    test = out.cells[2]
    meta = test.metadata["nbgrader"]
    assert meta["grade"] and meta["locked"] and not meta["solution"]
    assert meta["grade_id"] == cells.grade_id(name) and meta["points"] == program.points
    assert f'verdict = check_program("{name}", t_x, Z_x, fig_x)' in test.source
    assert "from vdlab.exercises import check_program" in test.source
    assert cells.with_grade_cells(out).cells == out.cells  # written once
    stand_in = cells.student_stand_in(test)
    assert stand_in.source.startswith("# When your instructor grades with nbgrader")
    assert f'check_program("{name}", t_x, Z_x, fig_x)' in stand_in.source


@pytest.mark.timeout(60)
def test_the_csv_counts_bonus_points_apart_and_names_each_lost_point(tmp_path):
    grade_cells = [GradeCell("nb", "test_a", 1.0, False, False),
                   GradeCell("nb", "test_b", 2.0, False, False),
                   GradeCell("nb", "test_bonus", 1.0, True, False),
                   GradeCell("nb", "essay", 1.0, False, True)]
    rows = [Row("ann", scores={"test_a": 1.0, "test_b": 0.0, "test_bonus": 1.0, "essay": None},
                why={"test_b": "z2dot is wrong."}),
            Row("ben", status="grading failed: the kernel died in cell 7 of nb.ipynb")]
    path = tmp_path / "grades.csv"
    write_csv(path, grade_cells, rows)
    with path.open(encoding="utf-8") as f:
        got = {r["student"]: r for r in csv.DictReader(f)}
    # score and max_score count the same cells, the autograded ones; the written answer apart
    assert got["ann"]["score"] == "1" and got["ann"]["max_score"] == "3"
    assert got["ann"]["written_max"] == "1"
    assert got["ann"]["bonus"] == "1"
    assert got["ann"]["test_b: why"] == "z2dot is wrong." and got["ann"]["test_a: why"] == ""
    assert got["ann"]["essay: why"] == "to grade by hand (a written answer)"
    assert got["ben"]["status"].startswith("grading failed: the kernel died in cell 7")
    assert got["ben"]["score"] == "" and got["ben"]["test_a"] == ""
