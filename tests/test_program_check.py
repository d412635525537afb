"""check_program: the programs students write (their solver call and their figure).

Every registered program is run against its session's corpus (tests/sessions/<name>/
corpus.py, PROGRAM_CORPUS): right programs in several styles pass, each wrong one gets
the message that names its mistake. The engine's own parts are tested on plain
matplotlib figures: the two steps (describe without any reference, judge on the plain
data, also after a round trip through JSON as a sealed grader would make it), the
labels it reads and the legend entries it matches to lines.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from session_tests import corpora  # noqa: E402

from vdlab.exercises import CheckResult, check_program  # noqa: E402
from vdlab.exercises import program as engine  # noqa: E402
from vdlab.exercises._figure import describe_figures, names_in, units_in  # noqa: E402

CORPUS = {name: entry for c in corpora().values()
          for name, entry in getattr(c, "PROGRAM_CORPUS", {}).items()}
RIGHT = [(name, f) for name, (right, _wrong) in CORPUS.items() for f in right]
WRONG = [(name, f, words) for name, (_right, wrong) in CORPUS.items() for f, words in wrong]


@pytest.fixture(autouse=True)
def _no_figures_left():
    plt.close("all")
    yield
    plt.close("all")


def _run(name, program):
    t, z, fig = program()
    return check_program(name, t, z, fig)


@pytest.mark.timeout(60)
def test_every_program_has_a_corpus_of_right_and_wrong_programs():
    assert set(engine.PROGRAMS) == set(CORPUS)
    for name, (right, wrong) in CORPUS.items():
        assert right, f"{name}: no right program"
        assert len(wrong) >= (10 if engine.PROGRAMS[name].points > 1 else 2), name


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("name", "program"), RIGHT, ids=lambda x: getattr(x, "__name__", x))
def test_a_right_program_passes(name, program):
    result = _run(name, program)
    assert isinstance(result, CheckResult)
    assert result.passed, result.message
    assert "Well done" in result.message


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("name", "program", "words"), WRONG,
                         ids=lambda x: getattr(x, "__name__", None) if callable(x) else None)
def test_a_wrong_program_is_told_its_mistake(name, program, words):
    result = _run(name, program)
    assert not result.passed, result.message
    for word in words:
        assert word in result.message, result.message
    assert "Well done" not in result.message
    assert "checker itself failed" not in result.message


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("name", "program"), RIGHT[:1] + [(w[0], w[1]) for w in WRONG[:4]],
                         ids=lambda x: getattr(x, "__name__", x))
def test_the_description_is_plain_data_and_judged_the_same_after_json(name, program):
    """A sealed grader gets describe()'s output over a pipe: lists, floats, strings."""
    t, z, fig = program()
    description = engine.describe(t, z, fig)
    sent = json.loads(json.dumps(description))
    assert engine.judge(engine.PROGRAMS[name], sent) == engine.judge(engine.PROGRAMS[name],
                                                                     description)
    assert engine.judge(engine.PROGRAMS[name], sent)[1] == check_program(name, t, z, fig).message


@pytest.mark.timeout(60)
def test_describe_uses_no_reference(monkeypatch):
    def no_reference(*args):
        raise AssertionError("describe() must not solve the reference")

    monkeypatch.setattr(engine, "_reference", no_reference)
    t = np.linspace(0, 1, 5)
    fig, ax = plt.subplots()
    ax.plot(t, t**2, label="y (m)")
    ax.legend()
    d = engine.describe(t, np.c_[t, t], fig)
    assert d["t"]["values"] == t.tolist() and d["z"]["shape"] == [5, 2]
    (line,) = d["figure"]["figures"][0]["axes"][0]["lines"]
    assert line["y"] == (t**2).tolist() and line["legend"] == "y (m)"


@pytest.mark.timeout(60)
def test_legend_entries_are_matched_to_the_lines_they_show():
    x = [0.0, 1.0]
    fig, (a, b) = plt.subplots(1, 2)
    a.plot(x, x)
    a.plot(x, [1, 0])
    a.legend(["first", "second"])  # MATLAB's way: no line has a label of its own
    b.plot(x, x, "k--", label="dashed")
    b.plot(x, x, "r", label="red, not in a legend")
    fig.legend(handles=[b.get_lines()[0]], labels=["dashed"])
    axes = describe_figures(fig)["figures"][0]["axes"]
    assert [line["legend"] for line in axes[0]["lines"]] == ["first", "second"]
    assert [line["legend"] for line in axes[1]["lines"]] == ["dashed", None]


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("label", "unit"), [
    ("t (s)", "s"), ("Time [sec]", "s"), ("Time in seconds", "s"), ("t / s", "s"),
    ("t (sec)", "s"), (r"$\theta$ ($^\circ$)", "deg"), ("θ (°)", "deg"),
    ("dθ/dt (deg/s)", "deg/s"), (r"$\dot\theta$ (rad s$^{-1}$)", "rad/s"),
    ("angle [degrees]", "deg"), ("theta (rad), thetadot (rad/s)", "rad"),
    (r"$\omega$ (°/s)", "deg/s"), ("angular velocity, rad/s", "rad/s"), ("angle, deg", "deg"),
    ("rad and rad/s", "rad"), ("rad and rad/s", "rad/s"),
])
def test_a_label_s_unit_is_read_as_people_write_it(label, unit):
    assert unit in units_in(label, {"s", "rad", "deg", "rad/s", "deg/s"})


@pytest.mark.timeout(30)
@pytest.mark.parametrize("label", ["θ", "angle (theta)", "t", "", "z (m)"])
def test_a_label_without_a_known_unit_names_none(label):
    assert units_in(label, {"s", "rad", "deg", "rad/s", "deg/s"}) == []


ALIASES = [("θ", "theta", "angle"), ("θ̇", "thetadot", "dtheta", "angular velocity", "omega")]


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("label", "named"), [
    ("θ̇ (rad/s)", [1]), (r"$\dot{\theta}$ (deg/s)", [1]), (r"$d\theta/dt$", [1]),
    ("theta (rad)", [0]), ("Angular velocity", [1]), ("θ (rad), θ̇ (rad/s)", [0, 1]),
    (r"$\omega$", [1]), ("x (m)", []),
])
def test_a_label_names_its_quantity_the_longest_name_first(label, named):
    assert names_in(label, ALIASES) == named


def _state(rows: int, extra: int = 0):
    """A state array of ``rows`` times for each program: as many columns as its states
    (plus ``extra``), so that every case is about what it names, whatever the program."""
    return lambda k: np.zeros((rows, k + extra))


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("t", "z", "fig", "words"), [
    (..., ..., None, "Not done yet"),
    (None, None, None, "is None"),
    ("t", "Z", None, "not an array of numbers"),
    ({"t": 1}, [1, 2], None, "not an array of numbers"),
    (np.linspace(0, 10, 3), _state(3), plt, "is a module, not a figure"),
    (np.linspace(0, 10, 5), _state(5), ..., "Not done yet"),
    (np.zeros((5, 2)), np.linspace(0, 10, 5), None, "wrong way round"),
    (np.linspace(0, 10, 5), np.zeros(5), None, "one column only"),
    (np.linspace(0, 10, 5), _state(4), None, "needs one row per time"),
    (np.linspace(0, 10, 5), _state(5, extra=1), None, "has {columns} columns"),
    (np.linspace(10, 0, 5), _state(5), None, "increasing"),
])
def test_bad_inputs_get_a_message_and_never_raise(t, z, fig, words):
    for name, spec in engine.PROGRAMS.items():
        k = len(spec.states)
        z_k = z(k) if callable(z) else z
        expected = words.format(columns=k + 1)
        result = check_program(name, t, z_k, fig)
        assert not result.passed and expected in result.message, (name, result.message)


@pytest.mark.timeout(30)
def test_an_unknown_program_is_named_with_the_nearest():
    name = next(iter(engine.PROGRAMS))
    with pytest.raises(ValueError, match=f"Did you mean '{name}'"):
        check_program(name + "x", [0, 1], [[0, 0], [0, 0]])


@pytest.mark.timeout(30)
def test_a_program_spec_is_checked_when_registered():
    spec = next(iter(engine.PROGRAMS.values()))
    with pytest.raises(ValueError, match="already registered"):
        engine.register_program(spec)
    with pytest.raises(TypeError, match="Program spec"):
        engine.register_program("pendulum")
    import dataclasses

    with pytest.raises(ValueError, match="start has 1 entries"):
        engine.register_program(dataclasses.replace(spec, name="x", start=(0.0,)))
    with pytest.raises(ValueError, match="plotted"):
        engine.register_program(dataclasses.replace(spec, name="x", plotted=(5,)))
    assert "x" not in engine.PROGRAMS


@pytest.mark.timeout(60)
def test_a_checker_bug_is_reported_not_raised(monkeypatch):
    def broken(program, description):
        raise RuntimeError("boom")

    monkeypatch.setattr(engine, "judge", broken)
    name = next(iter(engine.PROGRAMS))
    result = check_program(name, [0, 1], [[0, 0], [0, 0]])
    assert not result.passed and "checker itself failed (RuntimeError: boom)" in result.message


@pytest.mark.timeout(120)
def test_a_candidate_that_costs_too_much_or_raises_is_not_the_run(monkeypatch):
    """A wrong candidate (m and R swapped makes the tyre stiff: >400 000 calls; T's -300 as
    the mass makes vdlab's model raise) is "not this run": None, after at most BUDGET
    calls, never an error."""
    import dataclasses

    spec = engine.PROGRAMS["tyre_task3_2"]
    p = dict(spec.parameters)
    swapped = engine._values(spec, {**p, "m": p["R"], "R": p["m"]})
    negative = engine._values(spec, {**p, "m": p["T"], "T": p["m"]})
    right = engine._values(spec, p)
    calls = []
    reference = engine._spec.REGISTRY[spec.eom].reference

    def counted(*args, **kwargs):
        calls.append(1)
        return reference(*args, **kwargs)

    monkeypatch.setitem(engine._spec.REGISTRY, spec.eom,
                        dataclasses.replace(engine._spec.REGISTRY[spec.eom], reference=counted))
    engine._reference.cache_clear()
    try:
        assert engine._reference(spec.eom, swapped, spec.start, 0.0, 10.0) is None
        assert len(calls) <= engine.BUDGET + 1
        assert engine._reference(spec.eom, negative, spec.start, 0.0, 10.0) is None
        calls.clear()
        assert engine._reference(spec.eom, right, spec.start, 0.0, 10.0, (),
                                 spec.breakpoints) is not None
        assert 0 < len(calls) < engine.BUDGET
    finally:
        engine._reference.cache_clear()


@pytest.mark.timeout(60)
def test_a_slip_must_change_the_program_s_own_parameters():
    import dataclasses

    spec = engine.PROGRAMS["tyre_task3_2"]
    with pytest.raises(ValueError, match="a slip changes"):
        engine.register_program(dataclasses.replace(spec, name="x", slips=(({"V": 1.0}, "."),)))
    assert "x" not in engine.PROGRAMS
