"""A student's own explorer model cannot take the kernel down through any of its functions.

A Model (vdlab.explore.spec) brings functions besides ``solve``: ``disabled(values)``,
``summary(values, result)`` and a custom panel's ``update(result, autoscale)``. Each is
given here a misbehaviour from tests/test_student_code.py (sys.exit(), exit(), raising
KeyboardInterrupt, swallowing the time limit, recursing forever, ...) at one slider value,
k = 400 N/m. A real explorer must then show a message naming that function and what it
did, and draw the next value as usual, in the main thread and in another thread, within
the explorer's limit plus a generous grace (never a speed bar).
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
from test_student_code import GRACE, MISBEHAVIOURS, WHERE, answered

from vdlab.explore import Line, Model, Panel, engine, explorer
from vdlab.parameters import Parameter, ParameterTable
from vdlab.sandbox.student_code import StudentCodeError

# the explorer stops a frame after LIMIT, not 2 s (tests/conftest.py)
pytestmark = pytest.mark.usefixtures("short_explorer_limits")

BAD_K = 400.0  # [N/m] the slider value where the student's function misbehaves

TABLE = ParameterTable(
    "Mass on a spring",
    Parameter("k", 100.0, "N/m", "stiffness", minimum=0, strict=True,
              slider=(100.0, 1000.0, 100.0)),
    Parameter("m", 1.0, "kg", "mass", minimum=0, strict=True, slider=(0.5, 5.0, 0.5)),
    Parameter("t_end", 5.0, "s", "length of the run", minimum=0, strict=True),
)


def solve(v: dict) -> dict:
    t = np.linspace(0.0, v["t_end"], 200)
    return {"t": t, "x": 0.1 * np.cos(np.sqrt(v["k"] / v["m"]) * t), "k": v["k"]}


def spring_model(callback: str, misbehave=lambda: None) -> tuple[Model, str]:
    """A student's spring model whose ``callback`` calls ``misbehave`` at k = BAD_K, and
    the name the explorer's message must give that function."""
    def students_off(v: dict) -> dict:
        if v["k"] == BAD_K:
            misbehave()
        return {"m": "the mass is fixed for this exercise"} if v["k"] > 800 else {}

    def students_summary(v: dict, r: dict) -> str:
        if v["k"] == BAD_K:
            misbehave()
        return f"ω = {np.sqrt(v['k'] / v['m']):.2f} rad/s"

    def students_panel(ax):
        (dot,) = ax.plot([], [], "o", animated=True)
        ax.set_xlim(-0.2, 0.2)

        def students_update(r: dict, autoscale: bool) -> None:
            if r["k"] == BAD_K:
                misbehave()
            dot.set_data([r["x"][-1]], [0.0])
        return students_update

    panels = (Panel("x (m)", (Line("x"),), ylim=(-0.1, 0.1)),)
    if callback == "panel update":
        panels += (Panel("end", custom=students_panel),)
    model = Model("spring", "Mass on a spring", TABLE, ("k", "m"), solve, panels=panels,
                  summary=students_summary if callback == "summary" else None,
                  disabled=students_off if callback == "disabled" else None)
    return model, {"disabled": "students_off", "summary": "students_summary",
                   "panel update": "students_update"}[callback]


CALLBACK = pytest.mark.parametrize("callback", ["disabled", "summary", "panel update"])
# Every way of misbehaving that ends at once, and one of those that run until the time
# limit (the strongest: a loop in `except StudentCodeTimeout`). All of them, each time
# limit included, go through run_student, which tests/test_student_code.py tries with
# every one, in an explorer too: here each callback has to show that it is run by it.
SAMPLE = pytest.mark.parametrize("name", [name for name, (_, words) in MISBEHAVIOURS.items()
                                          if words != "was stopped after"]
                                 + ["loops in except StudentCodeTimeout"])


def _at_bad_value_then_next(model: Model) -> tuple:
    e = explorer(model).explorer
    assert e.error is None and e.result is not None  # k = 100: fine
    e.sliders["k"].value = BAD_K
    bad = e.error, e.result
    e.sliders["k"].value = BAD_K + 100
    return bad, e


@pytest.mark.timeout(60)
@WHERE
@SAMPLE
@CALLBACK
def test_a_misbehaving_model_function_is_named_and_the_explorer_goes_on(callback, where, name):
    misbehave, words = MISBEHAVIOURS[name]
    model, function = spring_model(callback, misbehave)
    ((bad, bad_result), e), took = answered(where, lambda: _at_bad_value_then_next(model))
    assert bad is not None and words in bad, bad
    assert function in bad  # the message names whose code it was
    assert bad_result is None  # no curves of a half-drawn frame under the message
    assert e.error is None and e.result["k"] == BAD_K + 100
    np.testing.assert_allclose(e.result["x"], 0.1 * np.cos(np.sqrt(BAD_K + 100) * e.result["t"]))
    assert e.message.get_text() == ""
    assert took < 3 * engine.TIME_LIMIT + GRACE  # (three frames)
    assert sys.gettrace() is None and sys.getprofile() is None


@pytest.mark.timeout(60)
@CALLBACK
def test_an_ordinary_error_names_the_function_and_the_line(callback):
    def misbehave():
        return {}["omega"]

    model, function = spring_model(callback, misbehave)
    (bad, _result), e = _at_bad_value_then_next(model)
    assert f"{function}" in bad and "raised KeyError: 'omega'" in bad
    assert 'return {}["omega"]' in bad  # the student's own line
    assert e.error is None and e.result["k"] == BAD_K + 100


@pytest.mark.timeout(60)
def test_the_controls_follow_the_students_disabled_and_survive_its_failure():
    model, _function = spring_model("disabled", lambda: sys.exit(1))
    e = explorer(model).explorer
    e.sliders["k"].value = 900.0
    assert e.sliders["m"].disabled and e.sliders["m"].tooltip.startswith("the mass is fixed")
    e.sliders["k"].value = BAD_K
    assert "students_off" in e.error and not e.sliders["m"].disabled  # nothing off by mistake
    e.sliders["k"].value = 900.0
    assert e.error is None and e.sliders["m"].disabled


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("callback", "returned", "words"), [
    ("disabled", None, "must return a dict {control name: reason} of strs"),
    ("disabled", ["m"], "must return a dict {control name: reason} of strs"),
    ("summary", 3.5, "must return a str (one line of HTML), got 3.5"),
])
def test_a_wrong_kind_of_answer_is_explained(callback, returned, words):
    model, function = spring_model(callback)
    wrong = {"disabled": lambda v: returned, "summary": lambda v, r: returned}[callback]
    model = Model(model.name, model.title, model.parameters, model.sliders, model.solve,
                  model.panels, **{callback: wrong})
    e = explorer(model).explorer
    assert e.error is not None and words in e.error and f"{callback} function" in e.error
    assert e.result is None


@pytest.mark.timeout(60)
def test_a_custom_panel_that_exits_while_set_up_raises_an_ordinary_error():
    def students_panel(ax):
        sys.exit()

    def no_update(ax):
        return None

    for custom, words in ((students_panel, "called sys.exit()"),
                          (no_update, "must return its update(result, autoscale)")):
        model = Model("spring", "Mass on a spring", TABLE, ("k",), solve,
                      panels=(Panel("end", custom=custom),))
        with pytest.raises((StudentCodeError, TypeError)) as caught:
            explorer(model)
        assert words in str(caught.value) and custom.__name__ in str(caught.value)


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", ["sys.exit(3)", "swallows the timeout around a sleep"])
@CALLBACK
def test_a_frame_sent_ahead_for_the_bad_value_carries_the_message(callback, name):
    """Frames ahead (made in the kernel's idle time) run the same functions: the frame for
    k = BAD_K shows the message, and the figure goes back to the current values' curves."""
    misbehave, words = MISBEHAVIOURS[name]
    model, function = spring_model(callback, misbehave)
    e = explorer(model).explorer
    shown = e.artists["x"].get_ydata().copy()
    display = {**e._display(), "k": BAD_K}
    frame, _points = e._frame_ahead(display, e._key(display))
    message = " ".join(text["s"] for text in frame["texts"])
    assert words in message and function in message
    assert e.error is None and e.message.get_text() == ""
    np.testing.assert_array_equal(e.artists["x"].get_ydata(), shown)
