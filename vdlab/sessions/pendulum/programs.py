"""Session 1's programs, written by the student: Task 2's solve and plot, and Task 4's
"modify your program".

    check_program("pendulum_task2", t, Z, fig)       # Task 2: the handout's run, θ and θ̇
    check_program("pendulum_task4", t_4, Z_4, fig_4)  # Task 4: the 0.5 m pendulum, b = 0

Each is the run of the student's own ode45 (or solve_ivp) call, the equation of motion
of Exercise 1.1, from rest at the handout's 30° over its tspan [0, 10] s, and one figure
of θ and θ̇ against t with their units (rad or deg, rad/s or deg/s). The parameters come
from the session's tables: PARAMETERS (Task 2) and TASK4.
"""

from __future__ import annotations

import math

from vdlab.exercises.program import Program, Quantity, register_program
from vdlab.sessions.pendulum.pendulum import PARAMETERS, TASK4

# How a label may name them, besides the symbol: the words, the code's names, MATLAB's.
ANGLE = Quantity("θ", "the angle", "rad", other_units=(("deg", 180 / math.pi),),
                 names=("theta", "angle", "z1", "z[0]", "z(1)", "z[:,0]", "z(:,1)", "phi"))
ANGULAR_VELOCITY = Quantity(
    "θ̇", "the angular velocity", "rad/s", other_units=(("deg/s", 180 / math.pi),),
    names=("thetadot", "theta dot", "dot theta", "dtheta", "theta'", "θ'", "omega",
           "angular velocity", "angular speed", "angular rate", "velocity", "speed", "rate",
           "z2", "z[1]", "z(2)", "z[:,1]", "z(:,2)", "phidot"))

_EOM_INPUTS = ("g", "L", "b", "m")


def _run(table) -> dict:
    """The keyword arguments of a pendulum Program for a parameter table's values."""
    values = table.defaults()
    return {"eom": "pendulum_eom", "parameters": {p: values[p] for p in _EOM_INPUTS},
            "handout": {p: table[p].handout for p in _EOM_INPUTS},
            "tspan": (0.0, values["t_end"]), "start": (values["theta0"], 0.0),
            "states": (ANGLE, ANGULAR_VELOCITY), "plotted": (0, 1)}


TASK2_PROGRAM = register_program(Program(
    name="pendulum_task2",
    question="Task 2's program (the pendulum released at 30°, solved and plotted)",
    outputs=("t", "Z", "fig"),
    label="Task 2",
    points=2.0,
    **_run(PARAMETERS),
))

TASK4_PROGRAM = register_program(Program(
    name="pendulum_task4",
    question=f"Task 4's program (the {TASK4['L'].default:g} m pendulum without friction)",
    outputs=("t_4", "Z_4", "fig_4"),
    label="Task 4",
    notes={"b": " b is the friction at the pivot: b = 0 takes it away, and the swing keeps "
                "its size.",
           "L": " L is the length of the rod: change it in the call to eom."},
    **_run(TASK4),
))
