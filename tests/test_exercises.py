"""Tests of the exercise checkers (vdlab.exercises), over every registered exercise.

The student functions (tests/sessions/<name>/corpus.py) are written the way a student
would write them in a notebook: plain numpy, the road hard-coded inside, one
mistake each (a few have two). The right ones must pass; each wrong one must fail
with a message that names its mistake, without giving the answer away.
"""

import re
import sys
import threading
import time
from importlib.resources import files

import numpy as np
import pytest
from session_tests import corpora, corpus

import vdlab
from vdlab import exercises
from vdlab._validate import ALIASING_MESSAGE
from vdlab.exercises import EXERCISES, CheckResult, check, reference, use_or_reference
from vdlab.sandbox.timelimit import StudentCodeTimeout

# Every session's CORPUS, found through the registry: a new session's corpus needs no
# import here.
CORPUS = {name: entry for c in corpora().values() for name, entry in c.CORPUS.items()}
_PENDULUM, _QUARTER_CAR = corpus("pendulum"), corpus("quarter_car")
pendulum_cos, pendulum_ok, pendulum_ok_math = (
    _PENDULUM.pendulum_cos, _PENDULUM.pendulum_ok, _PENDULUM.pendulum_ok_math)
quarter1_damping_sign, quarter1_ok = _QUARTER_CAR.quarter1_damping_sign, _QUARTER_CAR.quarter1_ok
quarter2_body_and_wheel, quarter2_ok = (_QUARTER_CAR.quarter2_body_and_wheel,
                                        _QUARTER_CAR.quarter2_ok)


@pytest.fixture(autouse=True)
def _a_check_has_time_to_finish(monkeypatch):
    """check() gives the student's calls TIME_LIMIT (2 s) in all; on a machine busy with
    other work the finer diagnosis can run out of it and a message comes out less precise.
    The messages are what these tests check, so they get a minute; the tests of the limit
    set their own."""
    monkeypatch.setattr(exercises, "TIME_LIMIT", 60.0)

# The handout's exercises are the registry's (a test may register more while it runs).
HANDOUT_EXERCISES = tuple(EXERCISES)
NO_CORPUS = ([], [])  # test_every_exercise_has_a_corpus names an exercise without one
RIGHT = [(name, f) for name in HANDOUT_EXERCISES for f in CORPUS.get(name, NO_CORPUS)[0]]
WRONG = [(name, f, expected) for name in HANDOUT_EXERCISES
         for f, expected in CORPUS.get(name, NO_CORPUS)[1]]


# --------------------------------------------------------------------------------------
# Right answers pass, wrong ones fail with their own message
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", HANDOUT_EXERCISES)
def test_every_exercise_has_a_corpus(name):
    assert name in CORPUS, f"{name} has no right and wrong answers in its session's corpus.py"
    right, wrong = CORPUS[name]
    assert len(right) >= 2
    assert len({f for f, _ in wrong}) >= 10


@pytest.mark.parametrize("name, function", RIGHT, ids=[f.__name__ for _, f in RIGHT])
def test_right_answer_passes(name, function):
    result = check(name, function)
    assert result.passed, result.message
    assert result
    assert result.name == name
    assert "matches the reference at 40" in result.message
    assert str(result).startswith("✓")


@pytest.mark.parametrize(
    "name, function, expected", WRONG, ids=[f"{f.__name__}-{i}" for i, (_, f, _) in
                                            enumerate(WRONG)]
)
def test_wrong_answer_fails_with_its_message(name, function, expected):
    result = check(name, function)
    assert result.passed is False
    assert not result
    assert expected in result.message, result.message
    assert str(result).startswith("✗")


def test_the_messages_are_reproducible():
    assert check("quarter_2mass_eom", quarter2_body_and_wheel).message == check(
        "quarter_2mass_eom", quarter2_body_and_wheel).message


@pytest.mark.parametrize("name", HANDOUT_EXERCISES)
def test_every_hand_written_mistake_is_told_apart(name):
    """Each misconception in a spec differs from the reference and gets its own message."""
    for mistake in EXERCISES[name].mistakes:
        result = check(name, mistake.function)
        assert not result.passed
        assert result.message == mistake.message


# --------------------------------------------------------------------------------------
# The answer is never given away
# --------------------------------------------------------------------------------------


def _numbers(values) -> list[str]:
    """How the expected numbers could appear in a message."""
    texts = []
    for v in np.ravel(values):
        if abs(v) > 1e-9 and v not in (1.0, 2.0, 3.0, 4.0):  # not the inputs' small integers
            texts += [f"{v:.4g}", f"{v:.3f}", f"{v:.6f}", repr(float(v))]
    return texts


@pytest.mark.parametrize("name, function, _expected", WRONG,
                         ids=[f"{f.__name__}-{i}" for i, (_, f, _) in enumerate(WRONG)])
def test_messages_do_not_give_the_answer_away(name, function, _expected):
    message = check(name, function).message
    for formula in ["(c/m)", "c/m", "(K/m)", "K/m*(", "(g/L)", "b/(m*L", "kt/mu", "(c/mu)",
                    "(K/ms)", "fx/m", "T/J", "R/J"]:
        assert formula not in message.replace(" ", "")
    call = EXERCISES[name].check_call
    if call is not None:  # the handout's check call: its expected vector is not in the message
        for text in _numbers(reference(name)(*call)):
            assert text not in message


# --------------------------------------------------------------------------------------
# Robustness: whatever the student's function does, check() returns a result
# --------------------------------------------------------------------------------------


def quarter2_handout_typo(t, z, g, mu, ms, K, kt, c):  # the handout's code, lowercase k
    z1, z2, z3, z4 = z[0], z[1], z[2], z[3]
    if t <= 2:
        y = 0
    else:
        y = 0.15
    z1dot = z2
    z2dot = -g - (k / ms) * (z1 - z3) - (c / ms) * (z2 - z4)  # noqa: F821
    z3dot = z4
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z1dot, z2dot, z3dot, z4dot])


def test_name_error_for_lowercase_k_explains_the_handout_typo():
    result = check("quarter_2mass_eom", quarter2_handout_typo)
    assert not result.passed
    assert "NameError" in result.message
    assert "name 'k' is not defined" in result.message
    assert "the handout writes lowercase k" in result.message.lower()
    assert "the parameter is K" in result.message
    assert "(k / ms)" in result.message  # the student's own line, to find it


def test_other_name_errors_get_a_hint():
    def uses_sin(t, z, g, L, b, m):
        return [z[1], -(g / L) * sin(z[0])]  # noqa: F821

    def matlab_end(t, z, g, L, b, m):
        zdot = [z[1], 0.0]
        end  # noqa: B018, F821
        return zdot

    assert "np.sin" in check("pendulum_eom", uses_sin).message
    assert "Python has no `end`" in check("pendulum_eom", matlab_end).message


def test_zero_division_error():
    def divides_by_zero(t, z, g, L, b, m):
        return [z[1], -(g / (L - L)) * np.sin(z[0])]

    result = check("pendulum_eom", divides_by_zero)
    assert not result.passed
    assert "ZeroDivisionError" in result.message
    assert "at t = " in result.message  # says where


def test_type_error_from_matlab_habits():
    def round_brackets(t, z, g, L, b, m):
        return [z(2), 0]

    def caret_power(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) - b / (m * L ^ 2) * z[1]]

    assert "square brackets" in check("pendulum_eom", round_brackets).message
    assert "** " in check("pendulum_eom", caret_power).message.replace("**2", "** ")


def test_returns_none():
    def forgot_return(t, z, g, L, b, m):
        zdot = [z[1], -(g / L) * np.sin(z[0])]  # noqa: F841

    result = check("pendulum_eom", forgot_return)
    assert not result.passed
    assert "returns nothing" in result.message
    assert "return zdot" in result.message


def test_wrong_length():
    def three_entries(t, z, g, L, b, m):
        return [z[1], 0.0, 0.0]

    def one_number(t, z, g, L, b, m):
        return z[1]

    assert "returns 3 numbers" in check("pendulum_eom", three_entries).message
    assert "returns 1 number," in check("pendulum_eom", one_number).message
    assert "[z1dot, z2dot]" in check("pendulum_eom", one_number).message


def test_whole_vector_in_an_entry():
    def whole_z(t, z, g, L, b, m):
        return [z, 0.0]

    assert "not a single number" in check("pendulum_eom", whole_z).message


def test_strings():
    def text_result(t, z, g, L, b, m):
        return ["z2", "-(g/L)*sin(z1)"]

    def text_everywhere(t, z, g, L, b, m):
        return "zdot"

    assert "text" in check("pendulum_eom", text_result).message
    assert "remove the quotes" in check("pendulum_eom", text_everywhere).message


def test_nan_and_inf():
    def nan_result(t, z, g, L, b, m):
        return [z[1], np.nan]

    def inf_result(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) / (z[0] - z[0])]

    assert "NaN" in check("pendulum_eom", nan_result).message
    assert "z2dot" in check("pendulum_eom", nan_result).message
    assert "inf" in check("pendulum_eom", inf_result).message


def test_lists_tuples_and_columns_are_accepted():
    def as_tuple(t, z, g, L, b, m):
        return tuple(pendulum_ok(t, z, g, L, b, m))

    def as_column(t, z, g, L, b, m):  # MATLAB's [z1dot; z2dot]
        return np.array([[z[1]], [-(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]])

    def as_nested_list(t, z, g, L, b, m):
        return [[z[1]], [-(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]]

    for function in (pendulum_ok_math, as_tuple, as_column, as_nested_list):
        assert check("pendulum_eom", function).passed, function.__name__


def test_ellipsis_placeholder_says_not_done_yet():
    def unfinished(t, z, g, L, b, m):
        z1dot = z[1]
        z2dot = ...
        return np.array([z1dot, z2dot])

    def unfinished_expression(t, z, g, L, b, m):
        z2dot = -(g / L) * np.sin(z[0]) - ...
        return [z[1], z2dot]

    def unfinished_2mass(t, z, g, mu, ms, K, kt, c):
        z3dot = ...
        z4dot = ...
        return np.array([z[1], 0.0, z3dot, z4dot])

    message = check("pendulum_eom", unfinished).message
    assert message.startswith("Not done yet")
    assert "replace the `...` with your expression for z2dot" in message
    assert check("pendulum_eom", unfinished_expression).message.startswith("Not done yet")
    assert "z3dot" in check("quarter_2mass_eom", unfinished_2mass).message


def test_a_placeholder_that_leaves_a_name_undefined_is_not_done_yet():
    def slip_ratio(Vx, omega, R):  # what the student notebook hands out
        wR = ...  # YOUR CODE HERE  # noqa: F841
        return sx  # noqa: F821

    def static_equilibrium_1mass(g, m, K):
        x_rest = ...  # YOUR CODE HERE
        return x_rest

    message = check("slip_ratio", slip_ratio).message
    assert message.startswith("Not done yet")
    assert "name 'sx' is not defined" in message
    assert check("static_equilibrium_1mass", static_equilibrium_1mass).message == (
        "Not done yet: replace the `...` with your expression for x_rest.")


def endless(t, z, g, L, b, m):
    while True:
        z = z + 1


def endless_one_line(t, z, g, L, b, m):
    while True: pass  # noqa: E701  (no line events in CPython 3.11: the watchdog stops it)


@pytest.mark.timeout(60)  # a check that never returns fails here, however busy the machine
def test_endless_loop_is_stopped(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 2.0)  # the course's limit
    result = check("pendulum_eom", endless)
    assert not result.passed
    assert "did not finish within the check's time limit of 2 s" in result.message
    assert "loop that never ends" in result.message


def test_a_sleep_is_stopped_at_the_limit_and_the_message_says_when(monkeypatch):
    slept = []

    def sleeps(t, z, g, L, b, m):
        time.sleep(10)
        slept.append(t)  # only if the limit did not interrupt the sleep

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    result = check("pendulum_eom", sleeps)
    assert slept == []  # stopped inside the sleep, not after 10 s
    assert "Your function was stopped after 0.3 s" in result.message


@pytest.mark.timeout(60)
def test_endless_loop_on_one_line(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    result = check("pendulum_eom", endless_one_line)
    assert "did not finish" in result.message
    assert check("pendulum_eom", pendulum_ok).passed  # and the next check works normally


def test_endless_loop_outside_the_main_thread(monkeypatch):
    """Where no signal can be used, the trace function and the watchdog stop it."""
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    results = []
    for function in (endless, endless_one_line):
        worker = threading.Thread(target=lambda f=function: results.append(
            check("pendulum_eom", f)))
        worker.start()
        worker.join(20)
        assert not worker.is_alive()
    assert all("did not finish" in r.message for r in results) and len(results) == 2


def test_endless_loop_catching_exceptions(monkeypatch):
    def stubborn(t, z, g, L, b, m):
        while True:
            try:
                z = z + 1
            except Exception:
                pass

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    assert "did not finish" in check("pendulum_eom", stubborn).message


def test_slow_function(monkeypatch):
    def slow(t, z, g, L, b, m):
        time.sleep(0.02)
        return pendulum_ok(t, z, g, L, b, m)

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    assert "too slow" in check("pendulum_eom", slow).message


def test_trace_function_is_restored(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)

    def my_tracer(frame, event, arg):
        return None

    before = sys.gettrace()
    sys.settrace(my_tracer)
    try:
        for function in (pendulum_ok, endless, endless_one_line, pendulum_cos, None,
                         quarter2_handout_typo):
            check("pendulum_eom", function)
            assert sys.gettrace() is my_tracer
    finally:
        sys.settrace(before)


def test_wrong_signature():
    def too_few(t, z, g, L, b):
        return [z[1], 0.0]

    def solver_style(t, z):
        return [z[1], 0.0]

    message = check("pendulum_eom", too_few).message
    assert "must take 6 inputs" in message
    assert "(t, z, g, L, b, m)" in message
    assert "Yours takes 5: (t, z, g, L, b)" in message
    assert "Yours takes 2" in check("pendulum_eom", solver_style).message


def test_inputs_in_the_wrong_order():
    def ms_before_mu(t, z, g, ms, mu, K, kt, c):
        return quarter2_ok(t, z, g, mu, ms, K, kt, c)

    message = check("quarter_2mass_eom", ms_before_mu).message
    assert "different order" in message
    assert "mu before" in message


def test_not_callable():
    assert "without quotes" in check("pendulum_eom", "pendulum_eom").message
    assert "without brackets" in check("pendulum_eom", np.array([2.0, -9.6])).message
    assert "None" in check("pendulum_eom", None).message
    assert not check("slip_ratio", 0.5).passed


def test_exceptions_of_every_kind_are_caught():
    def exits(t, z, g, L, b, m):
        sys.exit(1)

    def raises_value_error(t, z, g, L, b, m):
        raise ValueError("oops")

    def recursive(t, z, g, L, b, m):
        return recursive(t, z, g, L, b, m)

    assert "exit()" in check("pendulum_eom", exits).message
    assert "ValueError" in check("pendulum_eom", raises_value_error).message
    assert "RecursionError" in check("pendulum_eom", recursive).message


def test_prints_are_hidden(capsys):
    def chatty(t, z, g, L, b, m):
        print("debug", z)
        return pendulum_ok(t, z, g, L, b, m)

    assert check("pendulum_eom", chatty).passed
    assert capsys.readouterr().out == ""


def test_a_function_that_writes_into_z_is_told_why():
    def matlab_habit(t, z, g, L, b, m):  # harmless in MATLAB, which copies
        zdot = z
        zdot[0] = z[1]
        zdot[1] = -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]
        return zdot

    def changes_z_afterwards(t, z, g, L, b, m):
        result = pendulum_ok(t, z, g, L, b, m)
        z[0] = 1e6
        return result

    def in_place(t, z, g, L, b, m):
        z += 0
        return pendulum_ok(t, z, g, L, b, m)

    for function in (matlab_habit, changes_z_afterwards, in_place):
        result = check("pendulum_eom", function)
        assert not result.passed
        assert ALIASING_MESSAGE in result.message, function.__name__
    assert check("pendulum_eom", changes_z_afterwards).message == (
        f"In the line `z[0] = 1e6`: {ALIASING_MESSAGE}")
    assert check("pendulum_eom", pendulum_ok).passed


def test_a_copy_of_z_may_be_changed():
    def copies(t, z, g, L, b, m):
        zdot = z.copy()
        zdot[0] = z[1]
        zdot[1] = -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]
        return zdot

    assert check("pendulum_eom", copies).passed


def test_a_stop_function_that_writes_into_its_arrays_is_told_why():
    def clips_Vx(t, x, Vx):
        Vx[Vx < 0] = 0
        return vdlab.handout_stop(t, x, Vx)

    message = check("handout_stop", clips_Vx).message
    assert "wrote into one of its input arrays (t, x, Vx)" in message


def test_check_with_its_inputs_the_wrong_way_round():
    result = check(pendulum_ok, "pendulum_eom")
    assert not result.passed
    assert 'check("pendulum_eom", pendulum_eom)' in result.message


def test_unknown_exercise():
    with pytest.raises(ValueError, match="pendulum_eom, quarter_1mass_eom, "):
        check("pendulum", pendulum_ok)
    with pytest.raises(ValueError, match="Did you mean 'slip_ratio'"):
        reference("slipratio")


# --------------------------------------------------------------------------------------
# CheckResult, reference, use_or_reference
# --------------------------------------------------------------------------------------


def test_check_result_displays():
    good = check("pendulum_eom", pendulum_ok)
    bad = check("pendulum_eom", pendulum_cos)
    assert isinstance(good, CheckResult)
    assert "✓" in good._repr_html_() and 'class="vdlab-check vdlab-check-passed"' in (
        good._repr_html_())
    assert "✗" in bad._repr_html_() and 'class="vdlab-check vdlab-check-failed"' in (
        bad._repr_html_())
    # the shipped stylesheet, carried in the output, colours each class: green and red
    css = (files("vdlab.exercises") / "check_result.css").read_text(encoding="utf-8")
    assert f"<style>{css}</style>" in good._repr_html_()
    rules = dict(re.findall(r"\.(vdlab-check-\w+) \{([^}]*)\}", css))
    assert "#e8f5e9" in rules["vdlab-check-passed"] and "#ffebee" in rules["vdlab-check-failed"]
    assert repr(bad) == str(bad) == f"✗ {bad.message}"
    with pytest.raises(AttributeError):
        good.passed = False  # frozen


def test_check_result_html_is_escaped():
    def tag(t, z, g, L, b, m):
        return "<b>zdot</b>"

    shown = check("pendulum_eom", tag)._repr_html_()
    assert "&lt;b&gt;" in shown
    assert "<b>" not in shown


def test_reference_functions():
    assert reference("pendulum_eom") is vdlab.pendulum_eom
    assert reference("quarter_2mass_eom") is vdlab.quarter_2mass_eom
    assert reference("handout_stop") is vdlab.handout_stop


@pytest.mark.parametrize("name", HANDOUT_EXERCISES)
def test_vdlab_s_own_function_is_not_praised(name):
    result = check(name, reference(name))
    assert not result.passed
    assert "Well done" not in result.message
    assert "This is vdlab's own" in result.message


def test_check_tyre_forces_eom_with_vdlab_s_function_says_so():
    message = check("tyre_forces_eom", vdlab.tyre_forces_eom).message
    assert message.startswith("This is vdlab's own tyre_forces_eom, not a function you wrote")


def test_use_or_reference_falls_back_and_says_so(capsys):
    function = use_or_reference("quarter_1mass_eom", quarter1_damping_sign)
    line = capsys.readouterr().out
    assert function is vdlab.quarter_1mass_eom
    assert line.startswith("⚠ Using vdlab's reference quarter_1mass_eom")
    assert "does not pass the check" in line
    assert "damping term (the one with c) has the wrong sign" in line
    assert "NOT from your own code" in line
    assert line.count("\n") == 1


def test_use_or_reference_shortens_several_problems_to_one_line(capsys):
    use_or_reference("quarter_2mass_eom", quarter2_body_and_wheel)
    line = capsys.readouterr().out
    assert line.count("\n") == 1
    assert "z2dot (the body's acceleration): gravity is missing" in line
    assert "(And 1 more problem: check() shows all.)" in line


def test_use_or_reference_for_an_unfinished_function(capsys):
    def unfinished(t, z, g, m, K, c):
        return [z[1], ...]

    assert use_or_reference("quarter_1mass_eom", unfinished) is vdlab.quarter_1mass_eom
    assert "is not finished yet" in capsys.readouterr().out


def test_use_or_reference_never_raises(capsys, monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    for bad in (None, "quarter_1mass_eom", endless, quarter2_handout_typo):
        assert use_or_reference("quarter_1mass_eom", bad) is vdlab.quarter_1mass_eom
    assert capsys.readouterr().out.count("⚠") == 4


def test_use_or_reference_returns_your_own_function(capsys):
    function = use_or_reference("quarter_1mass_eom", quarter1_ok)
    assert capsys.readouterr().out == "Using your quarter_1mass_eom.\n"
    assert function.__wrapped__ is quarter1_ok  # wrapped, with its name and inputs
    assert function.__name__ == "quarter1_ok"
    z = np.array([0.1, -0.2])
    assert np.array_equal(function(1.0, z, 9.8, 440, 22000, 2800),
                          quarter1_ok(1.0, z, 9.8, 440, 22000, 2800))


def test_use_or_reference_never_hands_on_a_function_that_writes_into_z(capsys):
    def matlab_habit(t, z, g, m, K, c):
        zdot = z
        zdot[1] = quarter1_ok(t, z, g, m, K, c)[1]
        zdot[0] = z[1]
        return zdot

    assert use_or_reference("quarter_1mass_eom", matlab_habit) is vdlab.quarter_1mass_eom
    assert "Your function wrote into its input z" in capsys.readouterr().out


def test_your_function_from_use_or_reference_gets_a_read_only_z_and_a_time_limit(
        monkeypatch, capsys):
    def odd_one(t, z, g, L, b, m):  # right where check() looks, not far beyond
        if t > 100:
            z[0] = 0.0
        if t < -100:
            while True:
                pass
        return pendulum_ok(t, z, g, L, b, m)

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    function = use_or_reference("pendulum_eom", odd_one)
    assert "Using your pendulum_eom" in capsys.readouterr().out
    z = np.array([0.5, 0.0])
    with pytest.raises(ValueError, match="Your function wrote into its input z"):
        function(200.0, z, 9.81, 3.0, 1.0, 1.0)
    assert z[0] == 0.5  # the caller's state is untouched
    with pytest.raises(StudentCodeTimeout, match=r"Your pendulum_eom \(called at t = -200"):
        function(-200.0, z, 9.81, 3.0, 1.0, 1.0)  # the endless loop is stopped


def test_use_or_reference_flattens_a_column_result_for_the_solver(capsys):
    def as_column(t, z, g, m, K, c):
        return np.array([quarter1_ok(t, z, g, m, K, c)]).T

    function = use_or_reference("quarter_1mass_eom", as_column)
    assert "Using your quarter_1mass_eom" in capsys.readouterr().out
    sol = vdlab.ode45(lambda t, z: function(t, z, 9.8, 440, 22000, 2800), [0, 1], [0, 0])
    assert sol.Z.shape[1] == 2


def test_a_limit_around_check_belongs_to_its_owner(monkeypatch):
    """An explorer's time limit around check() is reported by the explorer, not swallowed."""
    monkeypatch.setattr(exercises, "TIME_LIMIT", 5.0)
    from vdlab.sandbox.timelimit import time_limit

    with pytest.raises(StudentCodeTimeout, match="The explorer"), \
            time_limit(0.3, "The explorer"):
        check("pendulum_eom", endless)


def test_a_time_limit_inside_the_student_function_is_theirs():
    """A limit the student's own code sets (say, around a helper) is their function's error."""
    from vdlab.sandbox.timelimit import time_limit

    def guarded_helper(t, z, g, L, b, m):
        with time_limit(0.01, "My helper"):
            while True:
                pass

    message = check("pendulum_eom", guarded_helper).message
    assert message.startswith("My helper was stopped after 0.")


# --------------------------------------------------------------------------------------
# A function wrong in one case of the inputs only is told that case
# --------------------------------------------------------------------------------------


def slip_locked_in_percent(Vx, omega, R):
    """The handout's chain, but a locked wheel "slides at 100 %": the slip in percent there."""
    wR = omega * R
    if Vx == wR:
        return 0.0
    if omega == 0:
        return 100.0 if Vx > 0 else -100.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def slip_spin_over_speed(Vx, omega, R):
    """The handout's chain, but wheel spin on a moving car divides by |Vx|, not |omega R|."""
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    if Vx == 0:
        return -wR / abs(wR)
    return (Vx - wR) / abs(Vx)


@pytest.mark.timeout(120)
@pytest.mark.parametrize(("function", "wrong_at"), [
    (slip_locked_in_percent, (10.0, 0.0, 0.3)),  # a locked wheel, braking forwards
    (slip_spin_over_speed, (10.0, 50.0, 0.3)),  # wheel spin, |omega R| = 15 > |Vx| = 10
])
def test_a_slip_ratio_wrong_in_one_case_only_is_told_that_case(function, wrong_at):
    """The slip ratio's spec names a case for each input (its `case` function); a function
    right in every case but one must hear "It is wrong only in this case: <that case>.",
    which points the student at one branch of their if/elif chain.

    The premise is checked against the handout's own if/elseif chain
    (tests/handout_code.py), not vdlab's reference: at the checker's samples the function
    is wrong in that one case only. That case includes forward motion (Vx, omega >= 0),
    so the "right only while moving forwards" scope does not speak instead, and neither
    function is one of the hand-written mistakes (the check would name that instead)."""
    from handout_code import handout_slip

    from vdlab.exercises._spec import samples_of

    ex = EXERCISES["slip_ratio"]
    case = ex.case(*wrong_at)
    assert not np.isclose(function(*wrong_at), handout_slip(*wrong_at))
    wrong_cases = {ex.case(*args) for args in samples_of(ex)
                   if not np.isclose(function(*args), handout_slip(*args), rtol=1e-9,
                                     atol=1e-10)}
    assert wrong_cases == {case}
    result = check("slip_ratio", function)
    assert not result.passed
    assert f"It is wrong only in this case: {case}." in result.message, result.message
    assert ex.case_hint.strip() in result.message
