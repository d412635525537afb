"""Session 2's programs, written by the student: Task 2.1's and Task 2.2's solve and plot,
and Task 2.3's "modify your program" (the roads swapped).

    check_program("quarter_task21", t1, Z1, fig1)            # one mass on the sine road
    check_program("quarter_task22", t2, Z2, fig2)            # two masses on the step road
    check_program("quarter_task23_step", t_s1, Z_s1, fig_swap)  # one mass on road_step
    check_program("quarter_task23_sine", t_s2, Z_s2, fig_swap)  # two masses on road_sine

Each is the run of the student's own ode45 (or solve_ivp) call from the handout's
z0 = 0 over tspan [0, 10] s with the task's parameters (the session's tables), and a
figure of the body (and the wheel) against t with the road y, in m (or mm, cm), a legend
where several curves share an axes. The road is not in Z: the student computes y from
t, as the handout's for-loop does, and the check compares it with the road of the run.
"""

from __future__ import annotations

import numpy as np

from vdlab.exercises.program import Derived, Program, Quantity, register_program
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_1MASS, PARAMETERS_2MASS
from vdlab.sessions.quarter_car.roads import PARAMETERS as ROADS
from vdlab.sessions.quarter_car.roads import sine_road

_LENGTHS = (("mm", 1000.0), ("cm", 100.0))
_SPEEDS = (("mm/s", 1000.0),)


def _columns(k: int) -> tuple[str, ...]:
    """How code and MATLAB name entry k of the state (0-based): z1, z[0], Z(:,1), ..."""
    return (f"z{k + 1}", f"z[{k}]", f"z({k + 1})", f"z[:,{k}]", f"z(:,{k + 1})")


# How a label may name them, besides the symbol: the words, the code's names, MATLAB's.
BODY = Quantity("x", "the body's position", "m", _LENGTHS,
                names=("x", "body", "body position", "body height", "body displacement",
                       *_columns(0)))
BODY_VELOCITY = Quantity("ẋ", "the body's velocity", "m/s", _SPEEDS,
                         names=("xdot", "x dot", "dx/dt", "x'", "velocity", "body velocity",
                                "body speed", "speed", "v", *_columns(1)))
SPRUNG = Quantity("xs", "the body's position", "m", _LENGTHS,
                  names=("xs", "body", "body position", "body height", "body displacement",
                         "sprung", "sprung mass", *_columns(0)))
SPRUNG_VELOCITY = Quantity("ẋs", "the body's velocity", "m/s", _SPEEDS,
                           names=("xsdot", "xs dot", "dxs/dt", "xs'", "body velocity",
                                  "body speed", *_columns(1)))
UNSPRUNG = Quantity("xu", "the wheel's position", "m", _LENGTHS,
                    names=("xu", "wheel", "wheel position", "wheel height",
                           "wheel displacement", "unsprung", "unsprung mass", *_columns(2)))
UNSPRUNG_VELOCITY = Quantity("ẋu", "the wheel's velocity", "m/s", _SPEEDS,
                             names=("xudot", "xu dot", "dxu/dt", "xu'", "wheel velocity",
                                    "wheel speed", *_columns(3)))
ROAD = Quantity("y", "the road height", "m", _LENGTHS,
                names=("y", "road", "road height", "road profile", "road input", "ground"))

_a, _h, _t_step = (ROADS[p].default for p in ("amplitude", "height", "t_step"))
_SINE = sine_road()


def road_step(t):
    """The notebook's road_step (y steps to the handout's 0.15 m after t = 2 s, ydot = 0),
    for any t.

    The handout's swap: ydot = 0, so the reference run is the student's, without the
    warning vdlab's ideal step_road() gives.
    """
    y = np.where(np.asarray(t, dtype=float) <= _t_step, 0.0, _h)
    return (float(y), 0.0) if y.ndim == 0 else (y, np.zeros_like(y))


def _sine_height(t, z):
    return _SINE(np.asarray(t, dtype=float))[0]


def _step_height(t, z):
    return road_step(t)[0]


SINE_WORDS = f"the sine road, y = {_a:g} sin(πt) m"
STEP_WORDS = f"the step road, y = {_h:g} m after t = {_t_step:g} s"


def _one_mass(road, how: str) -> dict:
    """The keyword arguments of a one-mass Program on ``road``, with Task 2.1's parameters
    (this student's, and the handout's where theirs are their own)."""
    values = PARAMETERS_1MASS.defaults()
    height = _sine_height if road is _SINE else _step_height
    inputs = ("g", "m", "K", "c")
    return {"eom": "quarter_1mass_eom",
            "parameters": {p: values[p] for p in inputs},
            "handout": {p: PARAMETERS_1MASS[p].handout for p in inputs},
            "tspan": (0.0, values["t_end"]), "start": (0.0, 0.0),
            "states": (BODY, BODY_VELOCITY), "derived": (Derived(ROAD, height, how),),
            "plotted": (0, 2), "keywords": {"road": road},
            "breakpoints": () if road is _SINE else (_t_step,)}


def _two_masses(road, how: str) -> dict:
    """The same for a two-mass Program, with Task 2.2's parameters."""
    values = PARAMETERS_2MASS.defaults()
    height = _sine_height if road is _SINE else _step_height
    inputs = ("g", "mu", "ms", "K", "kt", "c")
    return {"eom": "quarter_2mass_eom",
            "parameters": {p: values[p] for p in inputs},
            "handout": {p: PARAMETERS_2MASS[p].handout for p in inputs},
            "tspan": (0.0, values["t_end"]), "start": (0.0, 0.0, 0.0, 0.0),
            "states": (SPRUNG, SPRUNG_VELOCITY, UNSPRUNG, UNSPRUNG_VELOCITY),
            "derived": (Derived(ROAD, height, how),), "plotted": (0, 2, 4),
            "keywords": {"road": road}, "breakpoints": () if road is _SINE else (_t_step,)}


_ONE, _TWO = PARAMETERS_1MASS.defaults(), PARAMETERS_2MASS.defaults()
_G = {"g": f" The handout uses g = {_ONE['g']:g} m/s² in Task 2.1 and {_TWO['g']:g} m/s² in "
           "Task 2.2."}
_MASS = {"m": f" m is the quarter car's whole mass on the one spring, {_ONE['m']:g} kg.",
         "ms": f" ms is the body ({_TWO['ms']:g} kg), mu the wheel ({_TWO['mu']:g} kg): mind "
               "the order, mu first."}

TASK21_PROGRAM = register_program(Program(
    name="quarter_task21",
    question="Task 2.1's program (the one-mass quarter car on the sine road, solved and "
             "plotted)",
    outputs=("t1", "Z1", "fig1"),
    label="Task 2.1",
    points=2.0,
    keywords_words=SINE_WORDS,
    notes={**_G, **_MASS},
    **_one_mass(_SINE, f"y = {_a:g} * np.sin(np.pi * t1)"),
))

TASK22_PROGRAM = register_program(Program(
    name="quarter_task22",
    question="Task 2.2's program (the two-mass quarter car on the step road, solved and "
             "plotted)",
    outputs=("t2", "Z2", "fig2"),
    label="Task 2.2",
    points=2.0,
    keywords_words=STEP_WORDS,
    notes={**_G, **_MASS},
    **_two_masses(road_step, f"y = np.where(t2 <= {_t_step:g}, 0.0, {_h:g})"),
))

TASK23_STEP_PROGRAM = register_program(Program(
    name="quarter_task23_step",
    question="Task 2.3's program, one mass (the one-mass model on road_step, from z0 = 0)",
    outputs=("t_s1", "Z_s1", "fig_swap"),
    label="Task 2.3 (one mass)",
    keywords_words=STEP_WORDS + " (road_step)",
    notes={**_G, **_MASS},
    **_one_mass(road_step, "y = np.array([road_step(ti)[0] for ti in t_s1])"),
))

TASK23_SINE_PROGRAM = register_program(Program(
    name="quarter_task23_sine",
    question="Task 2.3's program, two masses (the two-mass model on road_sine, from z0 = 0)",
    outputs=("t_s2", "Z_s2", "fig_swap"),
    label="Task 2.3 (two masses)",
    keywords_words=SINE_WORDS + " (road_sine)",
    notes={**_G, **_MASS},
    **_two_masses(_SINE, "y = road_sine(t_s2)[0]"),
))
