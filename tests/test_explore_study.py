"""Parameter studies from the model specs, and a toy model declared through the public API."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import toy_session

from vdlab import explore, sessions
from vdlab.explore import Line, Model, Panel, explorer, parameter_study

# ----------------------------------------------------------------------------- a toy model
# The toy session's table (tests/toy_session/vdlab/spring.py, through tests/toy_session.py),
# declared here as a Model through the public API with its exact solution as the solve.
SPRING_TABLE = toy_session.PARAMETERS
M, X0 = SPRING_TABLE["m"].default, SPRING_TABLE["x0"].default


def spring_solve(v: dict) -> dict:
    t = np.linspace(0.0, v["t_end"], 400)
    w = math.sqrt(v["k"] / v["m"])
    return {"t": t, "x": v["x0"] * np.cos(w * t), "v": -v["x0"] * w * np.sin(w * t)}


SPRING = Model("spring", "Mass on a spring", SPRING_TABLE, ("k", "m", "x0"), spring_solve,
               panels=(Panel("x (m)", (Line("x", label="x"),), ylim=(-0.1, 0.1)),
                       Panel("v (m/s)", (Line("v"),), symmetric=True)),
               study=("x", "v"))


def test_a_toy_model_gets_a_working_explorer():
    """Declared in a few lines: sliders from its table, a slider move re-solves and redraws."""
    e = explorer(SPRING).explorer
    assert list(e.sliders) == ["k", "m", "x0"]
    assert e.sliders["x0"].description == "x0 (mm)"
    assert e.sliders["x0"].value == pytest.approx(1000 * X0)
    e.sliders["k"].value = 400.0
    t, x = e.artists["x"].get_data()
    np.testing.assert_allclose(x, X0 * np.cos(math.sqrt(400.0 / M) * t), atol=1e-12)
    e.sliders["x0"].value = 250  # mm on the slider, metres in the solve
    assert e.result["x"][0] == pytest.approx(0.25)
    assert e.fig.axes[0].get_ylim()[1] >= 0.25  # the axis grew to hold it


def test_a_toy_model_gets_a_parameter_study_with_units():
    fig = parameter_study(SPRING, k=[100, 400])
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.lines] == ["k = 100 N/m", "k = 400 N/m"]
    assert ax.get_ylabel() == "x: x (m)" and ax.get_xlabel() == "t (s)"
    assert "effect of k (N/m)" in fig.get_suptitle()
    t, x = ax.lines[1].get_data()
    np.testing.assert_allclose(x, X0 * np.cos(math.sqrt(400.0 / M) * t), atol=1e-12)


def test_a_model_spec_is_checked_when_declared():
    with pytest.raises(ValueError, match="no slider range"):
        Model("bad", "bad", SPRING_TABLE, ("t_end",), spring_solve, panels=())
    with pytest.raises(ValueError, match="study keys"):
        Model("bad", "bad", SPRING_TABLE, ("k",), spring_solve,
              panels=(Panel("x (m)", (Line("x"),)),), study=("y",))


# ----------------------------------------------------------------------------- the course's
def test_pendulum_study_overlays_one_curve_per_value_with_a_legend():
    """L = 0.5, 2, 3: three curves per panel; first zero crossings as the linear theory says."""
    fig = parameter_study("pendulum", L=[0.5, 2, 3])
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.lines] == ["L = 0.5 m", "L = 2 m", "L = 3 m"]
    assert ax.get_legend() is not None and ax.get_ylabel() == "θ (°)"
    first_zero, expected = [], []
    for line, L in zip(ax.lines, (0.5, 2, 3), strict=True):
        t, theta = line.get_data()
        first_zero.append(t[np.flatnonzero(theta < 0)[0]])
        # the linearised damped oscillator released from rest crosses zero at
        # wd t = pi - atan(wd / (zeta wn))
        wn, zeta = np.sqrt(9.81 / L), 1.0 / (2 * 1.0 * L**2 * np.sqrt(9.81 / L))
        wd = wn * np.sqrt(1 - zeta**2)
        expected.append((np.pi - np.arctan2(wd, zeta * wn)) / wd)
    np.testing.assert_allclose(first_zero, expected, rtol=0.05)  # 30 deg is not quite small


def test_study_title_names_the_fixed_values_with_units():
    fig = parameter_study("pendulum", L=1.0, b=[1, 5, 10])
    title = fig.get_suptitle()
    assert "effect of b (N m s/rad)" in title and "L = 1 m" in title


def test_tyre_study_takes_V0_in_metres_per_second():
    """SI in the API: V0 = 20 m/s brakes to a stop at V0 (m R + J/R) / |T| (exact)."""
    fig = parameter_study("tyre", V0=[20.0, 25.0], T=-300.0)
    for line, V0 in zip(fig.axes[0].lines, (20.0, 25.0), strict=True):
        t, Vx = line.get_data()
        assert t[-1] == pytest.approx(V0 * (300 * 0.3 + 1 / 0.3) / 300, rel=1e-3)
    assert fig.axes[0].lines[0].get_label() == "V0 = 72 km/h"  # shown as people read it


def test_quarter_car_study_takes_the_choices():
    fig = parameter_study("quarter_car", masses=1, road="sine", c=[1400, 2800])
    assert len(fig.axes[0].lines) == 2 and "masses = 1" in fig.get_suptitle()


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    ({"L": 1.0}, ValueError, ["exactly one parameter"]),
    ({"L": []}, ValueError, ["L must list at least one value", "L = []"]),
    ({"L": [1, "x"]}, TypeError, ["L", "'x'"]),
    ({"L": [1, -2]}, ValueError, ["L must be", "L = -2"]),
    ({"L": [1, 2], "t_end": 0}, ValueError, ["t_end must be", "t_end = 0"]),
    ({"L": [1, 2], "t_end": -5}, ValueError, ["t_end must be", "t_end = -5"]),
    ({"k": [1, 2]}, TypeError, ["no parameter(s) ['k']"]),
])
def test_pendulum_study_bad_input_names_the_parameter(kwargs, error, words):
    with pytest.raises(error) as info:
        parameter_study("pendulum", **kwargs)
    for word in words:
        assert word in str(info.value)


@pytest.mark.parametrize("road", [["sine", "step"], "bumpy"])
def test_a_choice_is_not_a_list(road):
    with pytest.raises(ValueError, match=r"road is a choice: give one of \['sine', 'step'\]"):
        parameter_study("quarter_car", road=road, c=[1400, 2800])


def test_an_unknown_model_is_named():
    unknown = "no_such_model"
    assert unknown not in explore.MODELS
    with pytest.raises(ValueError, match=rf"model must be one of .*got model = '{unknown}'"):
        parameter_study(unknown, L=[1, 2])


def test_every_session_s_explorer_is_in_the_registry_with_its_explorer_function():
    """Each session folder (vdlab/sessions/<name>/) gives MODELS[name] and
    vdlab.explore.<name> from its explorer module; the engine holds no model of its own."""
    folders = {p.parent.name for p in Path(sessions.__file__).parent.glob("*/__init__.py")}
    assert folders and folders == set(sessions.SESSIONS) == set(explore.MODELS), folders
    engine = Path(explore.__file__).parent
    assert not list(engine.glob("*_model.py")), "a model lives in its session's folder"
    for name in explore.MODELS:
        assert explore.MODELS[name].name == name
        assert getattr(explore, name) is explore.EXPLORERS[name] and name in dir(explore)


@pytest.mark.parametrize("name", list(explore.MODELS))
def test_every_registered_model_studies_its_first_slider_at_both_ends(name):
    """One panel per study key, one curve per value, each the model's own solve."""
    model = explore.MODELS[name]
    first = model.sliders[0]
    low, high, _step = model.parameters[first].slider
    fig = parameter_study(name, **{first: [low, high]})
    assert len(fig.axes) == len(model.study)
    for ax, key in zip(fig.axes, model.study, strict=True):
        assert len(ax.lines) == 2
        for line, value in zip(ax.lines, (low, high), strict=True):
            defaults = model.parameters.defaults()
            defaults.update({c.name: c.default for c in model.choices})
            expected = model.solve({**defaults, first: value})[key]
            np.testing.assert_allclose(line.get_ydata(), expected)
