"""Bad inputs for the solvers, the equations of motion and the roads (issue 9).

Each row calls one public function with one bad argument. It must raise the
given exception type with a message that names the argument and shows its
value (``shown``), never a traceback from inside numpy or scipy, a silent
wrong answer or a hang. The rows of test_validation.py cover every other
public function the same way.

Run as a script, the file sorts every row of both files by how it ends:
clear error, raw traceback (another exception, or a message that does not
name the argument), silent (no error) or hang (still running after 5 s):

    PYTHONPATH=. .venv/bin/python tests/test_bad_inputs.py
"""

from __future__ import annotations

import math
import re
import signal
import sys
from pathlib import Path

import numpy as np
import pytest

from vdlab import (
    event,
    ode45,
    pendulum_energy,
    pendulum_eom,
    pendulum_xy,
    quarter_1mass_eom,
    quarter_2mass_eom,
    sine_road,
    step_road,
)
from vdlab._validate import ALIASING_MESSAGE
from vdlab.ode.solver import odeset, solve
from vdlab.parameters import Parameter, ParameterTable

NAN, INF = math.nan, math.inf
PEND = (9.81, 3.0, 1.0, 1.0)  # g, L, b, m
ONE = (9.8, 440.0, 22000.0, 2800.0)  # g, m, K, c
TWO = (9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0)  # g, mu, ms, K, kt, c


def decay(t, z):
    return -z


def oscillator(t, z):
    return np.array([z[1], -z[0]])


def crossing(t, z):
    return z[0]


def bad(ident, call, exc, name, shown):
    """A row: call() must raise exc with a message naming `name` and showing `shown`."""
    return pytest.param(call, exc, name, shown, id=ident)


def solver_rows(solver):
    """The same bad arguments for ode45 and solve: they share every check."""
    s = solver.__name__

    def run(*args, **kwargs):
        return lambda: solver(*args, **kwargs)

    def opt(**kwargs):
        return run(oscillator, [0.0, 1.0], [1.0, 0.0], **kwargs)

    rows = [
        # fun
        bad(f"{s}-fun-number", run(3.0, [0, 1], [1.0]), TypeError, "fun", "3.0"),
        bad(f"{s}-fun-string", run("decay", [0, 1], [1.0]), TypeError, "fun", "'decay'"),
        bad(f"{s}-fun-None", run(None, [0, 1], [1.0]), TypeError, "fun", "None"),
        bad(f"{s}-fun-one-argument", run(lambda z: -z, [0, 1], [1.0]), TypeError, "fun", "(z)"),
        bad(f"{s}-fun-no-argument", run(lambda: 0, [0, 1], [1.0]), TypeError, "fun", "()"),
        bad(f"{s}-fun-three-arguments", run(lambda t, z, p: -z, [0, 1], [1.0]), TypeError,
            "fun", "(t, z, p)"),
        bad(f"{s}-fun-returns-None", run(lambda t, z: None, [0, 1], [1.0]), TypeError, "fun",
            "None"),
        bad(f"{s}-fun-returns-wrong-length", run(lambda t, z: [1.0, 2.0], [0, 1], [1.0]),
            ValueError, "fun", "[1.0, 2.0]"),
        bad(f"{s}-fun-returns-string", run(lambda t, z: "zdot", [0, 1], [1.0]), TypeError,
            "fun", "'zdot'"),
        bad(f"{s}-fun-returns-ragged", run(lambda t, z: [1.0, [2.0]], [0, 1], [1.0, 0.0]),
            TypeError, "fun", "[1.0, [2.0]]"),
        bad(f"{s}-fun-returns-complex", run(lambda t, z: np.array([1j * z[0]]), [0, 1], [1.0]),
            TypeError, "fun", "0.+1.j"),
        bad(f"{s}-fun-returns-nan-at-t0", run(lambda t, z: [NAN], [0, 1], [1.0]), ValueError,
            "fun", "nan"),
        bad(f"{s}-fun-returns-inf-at-t0", run(lambda t, z: [INF, 0.0], [0, 1], [1.0, 0.0]),
            ValueError, "fun", "inf"),
        bad(f"{s}-fun-returns-nan-after-half-a-second",
            run(lambda t, z: [NAN if t > 0.5 else -z[0]], [0, 1], [1.0]), ValueError,
            "fun", "nan] at t = 0.5"),
        bad(f"{s}-fun-returns-a-matrix", run(lambda t, z: np.eye(2), [0, 1], [1.0, 0.0]),
            ValueError, "fun", "(2, 2)"),
        # tspan
        bad(f"{s}-tspan-string", run(decay, "0 10", [1.0]), TypeError, "tspan", "'0 10'"),
        bad(f"{s}-tspan-strings", run(decay, ["0", "10"], [1.0]), TypeError, "tspan",
            "['0', '10']"),
        bad(f"{s}-tspan-bools", run(decay, [False, True], [1.0]), TypeError, "tspan",
            "[False, True]"),
        bad(f"{s}-tspan-bool-in-list", run(decay, [0.0, True], [1.0]), TypeError, "tspan",
            "[0.0, True]"),
        bad(f"{s}-tspan-complex", run(decay, [0, 10j], [1.0]), TypeError, "tspan", "10j"),
        bad(f"{s}-tspan-None", run(decay, None, [1.0]), TypeError, "tspan", "None"),
        bad(f"{s}-tspan-number", run(decay, 10.0, [1.0]), ValueError, "tspan", "10.0"),
        bad(f"{s}-tspan-one-time", run(decay, [0.0], [1.0]), ValueError, "tspan", "[0.0]"),
        bad(f"{s}-tspan-nan", run(decay, [0.0, NAN], [1.0]), ValueError, "tspan", "nan"),
        bad(f"{s}-tspan-inf", run(decay, [0.0, INF], [1.0]), ValueError, "tspan", "inf"),
        bad(f"{s}-tspan-zero-length", run(decay, [1.0, 1.0], [1.0]), ValueError, "tspan",
            "[1.0, 1.0]"),
        bad(f"{s}-tspan-not-monotonic", run(decay, [0, 2, 1], [1.0]), ValueError, "tspan",
            "[0, 2, 1]"),
        bad(f"{s}-tspan-matrix", run(decay, [[0, 1], [2, 3]], [1.0]), ValueError, "tspan",
            "[[0, 1], [2, 3]]"),
        bad(f"{s}-tspan-dict", run(decay, {"t0": 0, "tf": 1}, [1.0]), TypeError, "tspan",
            "{'t0': 0, 'tf': 1}"),
        # z0
        bad(f"{s}-z0-string", run(decay, [0, 10], "1.5"), TypeError, "z0", "'1.5'"),
        bad(f"{s}-z0-strings", run(decay, [0, 10], ["1", "2"]), TypeError, "z0", "['1', '2']"),
        bad(f"{s}-z0-bool", run(decay, [0, 10], [True]), TypeError, "z0", "[True]"),
        bad(f"{s}-z0-bool-scalar", run(decay, [0, 10], False), TypeError, "z0", "False"),
        bad(f"{s}-z0-numpy-bools", run(decay, [0, 10], np.array([True, False])), TypeError,
            "z0", "array([ True, False])"),
        bad(f"{s}-z0-complex", run(decay, [0, 10], np.array([1 + 1j])), TypeError, "z0",
            "1.+1.j"),
        bad(f"{s}-z0-complex-list", run(decay, [0, 10], [1.0, 2j]), TypeError, "z0", "2j"),
        bad(f"{s}-z0-empty", run(decay, [0, 10], []), ValueError, "z0", "[]"),
        bad(f"{s}-z0-nan", run(decay, [0, 10], [NAN]), ValueError, "z0", "[nan]"),
        bad(f"{s}-z0-inf", run(decay, [0, 10], [0.0, -INF]), ValueError, "z0", "-inf"),
        bad(f"{s}-z0-matrix", run(decay, [0, 10], [[1.0, 2.0], [3.0, 4.0]]), ValueError, "z0",
            "[[1.0, 2.0], [3.0, 4.0]]"),
        bad(f"{s}-z0-None", run(decay, [0, 10], None), TypeError, "z0", "None"),
        bad(f"{s}-z0-dict", run(decay, [0, 10], {"x": 1.0}), TypeError, "z0", "{'x': 1.0}"),
        bad(f"{s}-z0-ragged", run(decay, [0, 10], [1.0, [2.0, 3.0]]), TypeError, "z0",
            "[1.0, [2.0, 3.0]]"),
        # tolerances and step sizes
        *[bad(f"{s}-rtol={v!r}", opt(rtol=v), exc, "rtol", shown) for v, exc, shown in [
            (0.0, ValueError, "0.0"), (-1e-3, ValueError, "-0.001"), (NAN, ValueError, "nan"),
            (INF, ValueError, "inf"), ("1e-3", TypeError, "'1e-3'"), (True, TypeError, "True"),
            (1e-20, ValueError, "1e-20"), (1e-3 + 1j, TypeError, "1j"),
            ([1e-3] * 3, ValueError, "[0.001, 0.001, 0.001]"), (None, TypeError, "None")]],
        *[bad(f"{s}-atol={v!r}", opt(atol=v), exc, "atol", shown) for v, exc, shown in [
            (-1e-6, ValueError, "-1e-06"), (0.0, ValueError, "0.0"), (NAN, ValueError, "nan"),
            ("tight", TypeError, "'tight'"), (False, TypeError, "False"),
            ([1e-6, 1e-6, 1e-6], ValueError, "[1e-06, 1e-06, 1e-06]"),
            ([[1e-6, 1e-6]], ValueError, "[[1e-06, 1e-06]]"), ([1e-6, 1j], TypeError, "1j")]],
        *[bad(f"{s}-max_step={v!r}", opt(max_step=v), exc, "max_step", shown)
          for v, exc, shown in [
              (0.0, ValueError, "0.0"), (-1.0, ValueError, "-1.0"), (NAN, ValueError, "nan"),
              ("0.1", TypeError, "'0.1'"), (True, TypeError, "True"), (1j, TypeError, "1j"),
              (1e-300, ValueError, "1e-300"), ([0.1], TypeError, "[0.1]")]],
        *[bad(f"{s}-first_step={v!r}", opt(first_step=v), exc, "first_step", shown)
          for v, exc, shown in [
              (0.0, ValueError, "0.0"), (-0.1, ValueError, "-0.1"), (NAN, ValueError, "nan"),
              (INF, ValueError, "inf"), ("0.1", TypeError, "'0.1'"), (True, TypeError, "True")]],
        *[bad(f"{s}-refine={v!r}", opt(refine=v), ValueError, "refine", shown)
          for v, shown in [(0, "0"), (-4, "-4"), (2.5, "2.5"), ("4", "'4'"), (True, "True"),
                           (10**6, "1000000"), (1001, "1001"), (None, "None")]],
        *[bad(f"{s}-max_steps={v!r}", opt(max_steps=v), ValueError, "max_steps", shown)
          for v, shown in [(0, "0"), (-5, "-5"), (2.5, "2.5"), (True, "True"), ("x", "'x'")]],
        # breakpoints
        *[bad(f"{s}-breakpoints={v!r}", opt(breakpoints=v), exc, "breakpoints", shown)
          for v, exc, shown in [
              ("0.5", TypeError, "'0.5'"), ([NAN], ValueError, "nan"), ([INF], ValueError, "inf"),
              (["1"], TypeError, "['1']"), ([True], TypeError, "[True]"),
              ([0.5j], TypeError, "0.5j"), ({0.5}, TypeError, "{0.5}")]],
        # events
        bad(f"{s}-events-number", opt(events=5), TypeError, "events", "5"),
        bad(f"{s}-events-string", opt(events="stop"), TypeError, "events", "'stop'"),
        bad(f"{s}-events-list-with-number", opt(events=[crossing, 3]), TypeError, "events[1]",
            "3"),
        bad(f"{s}-event-one-argument", opt(events=lambda z: z[0]), TypeError, "events", "(z)"),
        bad(f"{s}-event-returns-array", opt(events=lambda t, z: z), TypeError, "events",
            "array([1., 0.])"),
        bad(f"{s}-event-returns-None", opt(events=lambda t, z: None), TypeError, "events",
            "None"),
        bad(f"{s}-event-returns-string", opt(events=lambda t, z: "zero"), TypeError, "events",
            "'zero'"),
        bad(f"{s}-event-returns-complex", opt(events=lambda t, z: 1j), TypeError, "events",
            "1j"),
        bad(f"{s}-event-returns-bool", opt(events=lambda t, z: z[0] > 0), TypeError, "events",
            "True"),
        bad(f"{s}-matlab-event-sizes-differ",
            opt(events=lambda t, z: ([z[0], z[1]], [1, 1, 1], 0)), ValueError, "events",
            "2, 3, 1"),
        bad(f"{s}-matlab-event-direction-2", opt(events=lambda t, z: (z[0], 1, 2)), ValueError,
            "direction", "2"),
        # options given the MATLAB way, but wrongly
        bad(f"{s}-options-not-a-dict", run(decay, [0, 1], [1.0], 1e-6), TypeError,
            "fourth argument", "1e-06"),
        bad(f"{s}-options-unknown-name", run(decay, [0, 1], [1.0], {"RelTool": 1e-6}),
            TypeError, "option", "'RelTool'"),
        bad(f"{s}-unknown-keyword", run(decay, [0, 1], [1.0], reltoll=1e-6), TypeError,
            "option", "'reltoll'"),
        bad(f"{s}-option-given-twice", run(decay, [0, 1], [1.0], rtol=1e-6, RelTol=1e-6),
            TypeError, "rtol", "twice"),
        bad(f"{s}-option-in-dict-and-keyword",
            run(decay, [0, 1], [1.0], {"RelTol": 1e-6}, rtol=1e-8), TypeError, "rtol",
            "both"),
        bad(f"{s}-matlab-option-bad-value", run(decay, [0, 1], [1.0], RelTol=-1.0), ValueError,
            "rtol", "-1.0"),
        # student code that writes into its input state
        bad(f"{s}-fun-writes-into-z", run(lambda t, z: matlab_copy_habit(z), [0, 1],
                                          [1.0, 0.0]), ValueError, "z", "zdot = z"),
        bad(f"{s}-fun-adds-in-place", run(lambda t, z: in_place_add(z), [0, 1], [1.0]),
            ValueError, "z", "np.zeros_like(z)"),
        bad(f"{s}-event-writes-into-z", opt(events=writing_event), ValueError, "z",
            "zdot = z"),
        # would run for hours: fail fast, saying what to change
        bad(f"{s}-tspan-1e300", run(oscillator, [0.0, 1e300], [1.0, 0.0]), RuntimeError,
            "max_steps", "t = 1e+300"),
    ]
    if solver is ode45:  # solve() finishes these with LSODA instead
        rows.append(bad("ode45-stiff-van-der-pol", run(van_der_pol, [0.0, 3000.0], [2.0, 0.0]),
                        RuntimeError, "max_steps", "vdlab.solve"))
    return rows


def van_der_pol(t, z, mu=1000.0):
    return np.array([z[1], mu * (1 - z[0] ** 2) * z[1] - z[0]])


def matlab_copy_habit(z):
    """MATLAB's `zdot = z; zdot(1) = z(2); zdot(2) = -z(1)`: harmless there, aliasing here."""
    zdot = z
    zdot[0] = z[1]
    zdot[1] = -z[0]
    return zdot


def in_place_add(z):
    z += 1.0
    return z


def writing_event(t, z):
    z[0] = 0.0
    return z[0]


def eom_rows():
    road_nan_late = lambda t: (NAN if t > 0.5 else 0.0, 0.0)  # noqa: E731
    return [
        # overflow or division by zero from extreme (but positive, finite) parameters
        bad("pendulum_eom-L=1e300", lambda: pendulum_eom(0, [1.0, 0.0], 9.81, 1e300, 1.0, 1.0),
            ValueError, "L", "1e+300"),
        bad("pendulum_eom-L=1e-300", lambda: pendulum_eom(0, [1.0, 0.0], 9.81, 1e-300, 1.0,
                                                          1.0), ValueError, "L", "1e-300"),
        bad("pendulum_eom-m=1e-320", lambda: pendulum_eom(0, [1.0, 1.0], 9.81, 1.0, 1.0, 1e-320),
            ValueError, "m", "1e-320"),
        bad("pendulum_eom-g=1e308-tiny-L", lambda: pendulum_eom(0, [1.0, 0.0], 1e308, 1e-10,
                                                                0.0, 1.0), ValueError, "g",
            "1e+308"),
        bad("quarter_1mass_eom-m=1e-10-K=1e300",
            lambda: quarter_1mass_eom(0, [0, 0], 9.81, 1e-10, 1e300, 0), ValueError, "K",
            "1e+300"),
        bad("quarter_1mass_eom-c=1e300-m=1e-300",
            lambda: quarter_1mass_eom(0.3, [0, 1.0], 9.8, 1e-300, 1.0, 1e300), ValueError, "c",
            "1e+300"),
        bad("quarter_2mass_eom-kt=1e300-mu=1e-300",
            lambda: quarter_2mass_eom(3.0, [0, 0, 1.0, 0], 9.81, 1e-300, 400.0, 22000.0, 1e300,
                                      2800.0), ValueError, "kt", "1e+300"),
        bad("quarter_2mass_eom-ms=1e-320",
            lambda: quarter_2mass_eom(0, [1.0, 0, 0, 0], 9.81, 40.0, 1e-320, 22000.0, 1.0, 0.0),
            ValueError, "ms", "1e-320"),
        # states the way numpy would silently accept them
        bad("pendulum_eom-z-complex", lambda: pendulum_eom(0, np.array([1 + 2j, 0]), *PEND),
            TypeError, "z", "1.+2.j"),
        bad("pendulum_eom-z-bools", lambda: pendulum_eom(0, [True, False], *PEND), TypeError,
            "z", "[True, False]"),
        bad("pendulum_eom-z-bool-mixed", lambda: pendulum_eom(0, [0.5, True], *PEND), TypeError,
            "z", "[0.5, True]"),
        bad("pendulum_eom-z-numeric-strings", lambda: pendulum_eom(0, ["0.5", "0"], *PEND),
            TypeError, "z", "['0.5', '0']"),
        bad("pendulum_eom-t-complex", lambda: pendulum_eom(1j, [0.5, 0.0], *PEND), TypeError,
            "t", "1j"),
        bad("pendulum_eom-t-bool", lambda: pendulum_eom(True, [0.5, 0.0], *PEND), TypeError,
            "t", "True"),
        bad("pendulum_eom-g-complex", lambda: pendulum_eom(0, [0.5, 0.0], 9.81 + 0j, 3.0, 1.0,
                                                           1.0), TypeError, "g", "(9.81+0j)"),
        bad("pendulum_eom-L-numpy-bool", lambda: pendulum_eom(0, [0.5, 0.0], 9.81, np.True_,
                                                              1.0, 1.0), TypeError, "L", "True"),
        bad("pendulum_eom-m-array", lambda: pendulum_eom(0, [0.5, 0.0], 9.81, 3.0, 1.0,
                                                         np.array([1.0])), TypeError, "m",
            "array([1.])"),
        bad("quarter_1mass_eom-z-complex",
            lambda: quarter_1mass_eom(0, np.array([0j, 0]), *ONE), TypeError, "z", "0.+0.j"),
        bad("quarter_1mass_eom-z-bools", lambda: quarter_1mass_eom(0, [False, False], *ONE),
            TypeError, "z", "[False, False]"),
        bad("quarter_2mass_eom-z-strings", lambda: quarter_2mass_eom(0, ["0"] * 4, *TWO),
            TypeError, "z", "['0', '0', '0', '0']"),
        bad("quarter_2mass_eom-t-string", lambda: quarter_2mass_eom("2", [0.0] * 4, *TWO),
            TypeError, "t", "'2'"),
        bad("quarter_2mass_eom-kt-bool", lambda: quarter_2mass_eom(0, [0.0] * 4, 9.81, 40.0,
                                                                   400.0, 22000.0, True, 0.0),
            TypeError, "kt", "True"),
        # roads that return the wrong thing
        *[bad(f"quarter_1mass_eom-road-returns-{label}",
              lambda out=out: quarter_1mass_eom(1.0, [0.0, 0.0], *ONE, road=lambda t: out),
              exc, "road", shown) for label, out, exc, shown in [
            ("nan", (NAN, 0.0), ValueError, "y = nan"),
            ("inf-ydot", (0.0, INF), ValueError, "ydot = inf"),
            ("scalar", 0.1, TypeError, "0.1"),
            ("three", (0.0, 0.0, 0.0), TypeError, "(0.0, 0.0, 0.0)"),
            ("strings", ("0", "0"), TypeError, "'0'"),
            ("None", None, TypeError, "None"),
            ("complex", (1j, 0.0), TypeError, "1j"),
            ("bool", (True, 0.0), TypeError, "True")]],
        *[bad(f"quarter_2mass_eom-road-returns-{label}",
              lambda out=out: quarter_2mass_eom(3.0, [0.0] * 4, *TWO, road=lambda t: out),
              exc, "road", shown) for label, out, exc, shown in [
            ("nan", (NAN, 0.0), ValueError, "y = nan"),
            ("scalar", 0.15, TypeError, "0.15"),
            ("list-of-three", [0.0, 0.0, 0.0], TypeError, "[0.0, 0.0, 0.0]"),
            ("string", "flat", TypeError, "'flat'")]],
        bad("quarter_1mass_eom-road-nan-during-ode45",
            lambda: ode45(lambda t, z: quarter_1mass_eom(t, z, *ONE, road=road_nan_late),
                          [0, 1], [0.0, 0.0]), ValueError, "road", "y = nan at t = 0.5"),
        bad("pendulum_eom-L=1e300-inside-ode45",
            lambda: ode45(lambda t, z: pendulum_eom(t, z, 9.81, 1e300, 1.0, 1.0), [0, 1],
                          [0.1, 0.0]), ValueError, "L", "1e+300"),
        # the roads themselves
        *[bad(f"{name}-t={t!r}", lambda road=road, t=t: road(t), exc, "t", shown)
          for name, road in (("sine_road", sine_road()), ("step_road", step_road()))
          for t, exc, shown in [(NAN, ValueError, "nan"), (INF, ValueError, "inf"),
                                (1j, TypeError, "1j"), ("1", TypeError, "'1'"),
                                (True, TypeError, "True")]],
        # arrays that numpy would read as numbers without a word
        bad("pendulum_xy-theta-numeric-strings", lambda: pendulum_xy(["0.1", "0.2"], 1.0),
            TypeError, "theta", "['0.1', '0.2']"),
        bad("pendulum_xy-theta-bool-in-list", lambda: pendulum_xy([0.1, True], 1.0), TypeError,
            "theta", "[0.1, True]"),
        bad("pendulum_energy-theta-complex", lambda: pendulum_energy([0.1j], [0.0], 9.81, 1.0,
                                                                     1.0), TypeError, "theta",
            "0.1j"),
        bad("sine_road-t-complex-array", lambda: sine_road()(np.array([0.0, 1j])), TypeError,
            "t", "1.j"),
        bad("step_road-t-string-in-list", lambda: step_road()([0.0, "1"]), TypeError, "t",
            "[0.0, '1']"),
        # event(), odeset() and ParameterTable.checker
        bad("event-fun-number", lambda: event(3.0), TypeError, "fun", "3.0"),
        bad("event-terminal-string", lambda: event(crossing, terminal="yes"), TypeError,
            "terminal", "'yes'"),
        bad("event-direction-2", lambda: event(crossing, direction=2), ValueError, "direction",
            "2"),
        bad("event-direction-string", lambda: event(crossing, direction="up"), TypeError,
            "direction", "'up'"),
        bad("odeset-odd-arguments", lambda: odeset("RelTol"), TypeError, "odeset",
            "('RelTol',)"),
        bad("odeset-name-not-string", lambda: odeset(1e-6, "RelTol"), TypeError, "name",
            "1e-06"),
        bad("odeset-unknown-name", lambda: odeset("RelTols", 1e-6), TypeError, "option",
            "'RelTols'"),
        bad("checker-wrong-count", lambda: CHECK(1.0), TypeError, "('a', 'b')", "(1.0,)"),
        bad("checker-string", lambda: CHECK(1.0, "2"), TypeError, "b", "'2'"),
        bad("checker-out-of-range", lambda: CHECK(-1.0, 2.0), ValueError, "a", "-1.0"),
    ]


CHECK = ParameterTable("toy", Parameter("a", 1.0, "m", "", minimum=0.0),
                       Parameter("b", 1.0, "m", "", minimum=0.0, strict=True)).checker("a", "b")

ROWS = [*solver_rows(ode45), *solver_rows(solve), *eom_rows()]


@pytest.mark.parametrize(("call", "exc", "name", "shown"), ROWS)
def test_bad_input_raises_naming_the_argument_and_its_value(call, exc, name, shown):
    """One bad argument: the error type is right and its message names the argument and value."""
    with pytest.raises(exc) as info:
        call()
    message = str(info.value)
    assert re.search(rf"(?<!\w){re.escape(name)}(?!\w)", message), message
    assert shown in message, message


def test_aliasing_message_is_the_shared_one():
    """The MATLAB `zdot = z` habit gets vdlab's one explanation, and z0 is left as it was."""
    z0 = np.array([1.0, 0.0])
    with pytest.raises(ValueError, match=re.escape(ALIASING_MESSAGE)):
        ode45(lambda t, z: matlab_copy_habit(z), [0.0, 1.0], z0)
    assert np.array_equal(z0, [1.0, 0.0])


# ------------------------------------------------------------ sorting the outcomes


def outcome(call, exc, name, shown, limit=5.0) -> tuple[str, str]:
    """(kind, message): kind is clear, raw, silent or hang."""
    def stop(signum, frame):
        raise TimeoutError

    old = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        call()
    except TimeoutError:
        return "hang", ""
    except Exception as error:  # noqa: BLE001 - sorting every kind of failure is the point
        message = f"{type(error).__name__}: {error}"
        named = re.search(rf"(?<!\w){re.escape(name)}(?!\w)", str(error)) and shown in str(error)
        return ("clear" if isinstance(error, exc) and named else "raw"), message
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    return "silent", ""


def _validation_rows():
    """test_validation.py's rows, as (call, exc, name, shown)."""
    sys.path.insert(0, str(Path(__file__).parent))
    import test_validation as tv

    rows = []
    for row in tv.ROWS:
        func, param, value, exc, name, shown = row.values
        kwargs = {**tv.VALID[func], param: value}
        rows.append(pytest.param(lambda func=func, kwargs=kwargs: func(**kwargs), exc, name,
                                 shown, id=row.id))
    return rows


def main() -> None:
    import warnings

    warnings.simplefilter("ignore")
    counts = {"clear": 0, "raw": 0, "silent": 0, "hang": 0}
    for row in [*ROWS, *_validation_rows()]:
        kind, message = outcome(*row.values)
        counts[kind] += 1
        if kind != "clear":
            print(f"{kind:>6}  {row.id}: {message[:160]}")
    total = sum(counts.values())
    print(f"{total} bad inputs: " + ", ".join(f"{n} {kind}" for kind, n in counts.items()))


if __name__ == "__main__":
    main()
