"""One more number at the end, a MATLAB habit, never lands silently in an option (issue 20).

A MATLAB user passes every parameter in order: ``static_equilibrium_1mass(g, m, K, c)``
used to take the damping c as the road height y and return a wrong rest position. An
option that is a number is now given by name only (``y=0.15``, ``t_start=2``); a
positional option is a function (a road), which is checked. Rows in the probe's style
(tests/test_bad_inputs_probe.py); the references are the handout's formulas, written here.
"""

from __future__ import annotations

import inspect
import numbers

import numpy as np
import pytest
from test_bad_inputs_probe import bad, bad_test, habit, habit_test

from vdlab import (
    pendulum,
    quarter_1mass_eom,
    quarter_2mass_eom,
    quarter_car,
    ride,
    rms_1mass,
    rms_2mass,
    sine_road,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
    step_road,
    suspension_travel_1mass,
)

ONE = (9.8, 440.0, 22000.0)  # g, m, K
TWO = (9.81, 40.0, 400.0, 22000.0, 190000.0)  # g, mu, ms, K, kt
C = 2800.0
T = np.linspace(0.0, 1.0, 5)

BAD = [
    bad("static_equilibrium_1mass-c-after-K", lambda: static_equilibrium_1mass(*ONE, C),
        TypeError, "y", "2800.0"),
    bad("static_equilibrium_2mass-c-after-kt", lambda: static_equilibrium_2mass(*TWO, C),
        TypeError, "y", "2800.0"),
    bad("static_equilibrium_1mass-height-positional",
        lambda: static_equilibrium_1mass(*ONE, 0.15), TypeError, "y", "0.15"),
    bad("static_equilibrium_2mass-height-and-c",
        lambda: static_equilibrium_2mass(*TWO, C, 0.15), TypeError, "y", "2800.0, 0.15"),
    bad("static_equilibrium_1mass-numpy-c", lambda: static_equilibrium_1mass(*ONE, np.float64(C)),
        TypeError, "y", "2800.0"),
    bad("static_equilibrium_1mass-K-missing", lambda: static_equilibrium_1mass(9.8, 440.0),
        TypeError, "K", "(9.8, 440.0)"),
    bad("rms_1mass-t_start-positional",
        lambda: rms_1mass(T, np.zeros((5, 2)), *ONE, C, sine_road(), 0.5),
        TypeError, "t_start", "0.5"),
    bad("rms_2mass-t_start-positional",
        lambda: rms_2mass(T, np.zeros((5, 4)), *TWO, C, step_road(), 0.5),
        TypeError, "t_start", "0.5"),
    # a road is a function: a number where it goes is refused by name
    bad("quarter_1mass_eom-height-as-road",
        lambda: quarter_1mass_eom(0.0, [0.0, 0.0], *ONE, C, 0.15), TypeError, "road", "0.15"),
    bad("quarter_2mass_eom-height-as-road",
        lambda: quarter_2mass_eom(0.0, [0.0] * 4, *TWO, C, 0.15), TypeError, "road", "0.15"),
    bad("suspension_travel_1mass-height-as-road",
        lambda: suspension_travel_1mass(T, np.zeros((5, 2)), 0.15), TypeError, "road", "0.15"),
]


def _rest_1mass(g, m, K, y=0.0):
    return y - m * g / K


def _rest_2mass(g, mu, ms, K, kt, y=0.0):
    xu = y - (ms + mu) * g / kt
    return xu - ms * g / K, xu


HABITS = [
    habit("static_equilibrium_1mass-y-by-name", lambda: static_equilibrium_1mass(*ONE, y=0.15),
          lambda: _rest_1mass(*ONE, y=0.15)),
    habit("static_equilibrium_1mass-numpy-y", lambda: static_equilibrium_1mass(
        *ONE, y=np.float64(0.15)), lambda: _rest_1mass(*ONE, y=0.15)),
    habit("static_equilibrium_1mass-ints", lambda: static_equilibrium_1mass(10, 440, 22000),
          lambda: _rest_1mass(10.0, 440.0, 22000.0)),
    habit("static_equilibrium_1mass-all-by-name",
          lambda: static_equilibrium_1mass(K=22000.0, m=440.0, g=9.8, y=0.1),
          lambda: _rest_1mass(*ONE, y=0.1)),
    habit("static_equilibrium_2mass-y-by-name", lambda: static_equilibrium_2mass(*TWO, y=0.15),
          lambda: _rest_2mass(*TWO, y=0.15)),
    habit("static_equilibrium_2mass-flat", lambda: static_equilibrium_2mass(*TWO),
          lambda: _rest_2mass(*TWO)),
]

test_one_more_number_is_refused_by_name = bad_test(BAD)
test_the_options_by_name_still_work = habit_test(HABITS)


def _public_functions():
    for module in (quarter_car, ride, pendulum):
        for name in module.__all__:
            function = getattr(module, name)
            if inspect.isfunction(function) and function.__module__ == module.__name__:
                yield pytest.param(function, id=f"{module.__name__}.{name}")


@pytest.mark.timeout(30)
@pytest.mark.parametrize("function", list(_public_functions()))
def test_no_number_option_can_be_given_by_position(function):
    """The root of the habit: in vdlab.quarter_car, vdlab.ride and vdlab.pendulum an option
    whose default is a number is keyword-only; positional options are functions (roads)."""
    for p in inspect.signature(function).parameters.values():
        if p.kind is p.POSITIONAL_OR_KEYWORD and p.default is not p.empty:
            assert callable(p.default), f"{function.__name__}: {p.name}={p.default!r}"
            assert not isinstance(p.default, numbers.Number)
