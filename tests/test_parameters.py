"""The parameter tables: one home per model, read by the physics functions."""

from __future__ import annotations

import importlib
import inspect
import math
import pkgutil

import pytest

import vdlab
from vdlab import exercises, parameters
from vdlab.sessions.pendulum import pendulum
from vdlab.sessions.quarter_car import quarter_car, roads
from vdlab.sessions.tyre import tyre


def _course_tables() -> list:
    """Every table a vdlab module makes (the registry vdlab.parameters.TABLES), once each
    module has been imported: a new session's table is checked with no list to edit."""
    for info in pkgutil.walk_packages(vdlab.__path__, "vdlab."):
        if not info.name.endswith(".__main__"):  # a command, not a module to import
            importlib.import_module(info.name)
    return [t for t in parameters.TABLES.values() if t.module.partition(".")[0] == "vdlab"]


TABLES = _course_tables()


def test_the_registry_holds_the_handout_tables():
    for table in (pendulum.PARAMETERS, quarter_car.PARAMETERS_1MASS,
                  quarter_car.PARAMETERS_2MASS, tyre.BRAKING, tyre.DRIVING, roads.PARAMETERS):
        assert any(t is table for t in TABLES), table.title


def _all_parameters():
    return [(table.title, p) for table in TABLES for p in table.values()]


@pytest.mark.parametrize(("title", "p"), _all_parameters(), ids=lambda x: getattr(x, "name", x))
def test_slider_inside_the_physical_range_and_default_accepted(title, p):
    assert p.check(p.default) == p.default
    if p.slider is not None:
        low, high, _step = p.slider
        assert p.check(low) == low and p.check(high) == high


@pytest.mark.parametrize(("title", "p"), _all_parameters(), ids=lambda x: getattr(x, "name", x))
def test_values_outside_the_range_are_named(title, p):
    bad = [math.nan, math.inf]
    if p.minimum > -math.inf:
        bad.append(p.minimum - 1.0)
        if p.strict:
            bad.append(p.minimum)
    for value in bad:
        with pytest.raises(ValueError, match=rf"^{p.name} must be .*got {p.name} = "):
            p.check(value)
    with pytest.raises(TypeError, match=p.name):
        p.check("1.0")


@pytest.mark.parametrize(
    ("function", "table"),
    [(tyre.brake_to_stop, tyre.BRAKING), (tyre.accelerate, tyre.DRIVING),
     (roads.sine_road, roads.PARAMETERS), (roads.step_road, roads.PARAMETERS)],
)
def test_function_defaults_are_the_table(function, table):
    """The physics functions take their defaults from the table, so one edit changes both."""
    for name, arg in inspect.signature(function).parameters.items():
        if arg.default is not inspect.Parameter.empty and name in table:
            assert arg.default == table[name].default, name


# Every registered exercise on an equation of motion, with the table its checker samples
# (the exercise registry: a new session's EOM is checked with no list to edit).
EOM_EXERCISES = [e for e in exercises.EXERCISES.values() if e.reference.__name__.endswith("_eom")]


@pytest.mark.parametrize("exercise", EOM_EXERCISES, ids=lambda e: e.name)
def test_tables_follow_the_handout_argument_order(exercise):
    """Each EOM's table lists its parameters in the handout's argument order."""
    eom, table = exercise.reference, exercise.parameters
    args = [name for name, a in inspect.signature(eom).parameters.items()
            if name not in ("t", "z", "road") and a.kind is not a.KEYWORD_ONLY
            and a.default is inspect.Parameter.empty]
    assert args and list(table)[: len(args)] == args, (eom.__name__, list(table))


def test_display_units_convert_both_ways():
    p = tyre.BRAKING["V0"]
    assert p.to_display(p.default) == pytest.approx(100.0)
    assert p.from_display(100.0) == pytest.approx(p.default)
    assert pendulum.PARAMETERS["theta0"].to_display(math.pi) == pytest.approx(180.0)
    assert p.label() == "V0 (km/h)"


def test_markdown_table_lists_every_parameter():
    text = quarter_car.PARAMETERS_2MASS._repr_markdown_()
    for name in quarter_car.PARAMETERS_2MASS:
        assert quarter_car.PARAMETERS_2MASS[name].meaning in text


def test_bad_tables_are_refused():
    with pytest.raises(ValueError, match="outside its range"):
        parameters.Parameter("m", -1.0, "kg", "mass", minimum=0.0)
    with pytest.raises(ValueError, match="slider"):
        parameters.Parameter("m", 1.0, "kg", "mass", minimum=0.0, slider=(-1.0, 2.0, 0.1))
    with pytest.raises(KeyError, match="no parameter"):
        pendulum.PARAMETERS["x"]
