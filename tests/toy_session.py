"""A toy session, a mass on a spring, declared only through vdlab's public steps.

CONTRIBUTING.md's "add a session" in code: the physics (a parameter table and an
equation of motion), an exercise spec for the checker, and a model spec for the
explorer and parameter studies. test_new_session.py uses all three.
"""

from __future__ import annotations

import numpy as np

import vdlab
from vdlab.exercises import Exercise, Output, Property, State, Term
from vdlab.explore import Line, Model, Panel
from vdlab.parameters import Parameter, ParameterTable

# 1. The physics: the table and the equation of motion, in the "handout's" order.
PARAMETERS = ParameterTable(
    "Mass on a spring",
    Parameter("k", 100.0, "N/m", "spring stiffness", minimum=0.0, strict=True,
              slider=(10.0, 1000.0, 10.0)),
    Parameter("m", 2.0, "kg", "mass", minimum=0.0, strict=True, slider=(0.5, 10.0, 0.1)),
    Parameter("x0", 0.1, "m", "starting displacement", slider=(-0.5, 0.5, 0.01),
              display="mm"),
    Parameter("t_end", 5.0, "s", "length of the run", minimum=0.0, strict=True),
)


def spring_mass_eom(t: float, z, k: float, m: float) -> np.ndarray:
    """zdot for a mass m [kg] on a spring k [N/m]: z = [x, v], zdot = [v, -(k/m) x]."""
    return np.array([z[1], -(k / m) * z[0]])


# 2. The exercise: the terms and a law; the engine writes the messages.
def _energy_rate(args, out) -> float:
    """d/dt (m v²/2 + k x²/2) = v (m vdot + k x) = 0: the spring stores what it takes."""
    t, z, k, m = args
    return z[1] * (m * out[1] + k * z[0])


EXERCISE = Exercise(
    name="spring_mass_eom",
    reference=spring_mass_eom,
    parameters=PARAMETERS.subset("k", "m"),
    outputs=(Output("z1dot", "the velocity", "z1dot is the velocity, already in the state z."),
             Output("z2dot", "the acceleration")),
    result="zdot with 2 numbers, [z1dot, z2dot]",
    states=(State("x", "the position x (z1)", -1.0, 1.0),
            State("v", "the velocity v (z2)", -5.0, 5.0)),
    terms=(Term("z2dot", "k", "the spring term (the one with k)", {"m": -1},
                sign="the spring pulls the mass back towards x = 0.",
                notes={"m": "The acceleration is the force divided by the mass m."}),),
    properties=(Property(_energy_rate, entries=("z2dot",),
                         message="Your spring does not conserve energy."),),
)


# 3. The explorer's model: solve with the course's solve path, draw x and v.
def solve(v: dict) -> dict:
    times = np.linspace(0.0, v["t_end"], 400)
    t, Z = vdlab.solve(lambda t, z: spring_mass_eom(t, z, v["k"], v["m"]), times,
                       [v["x0"], 0.0], rtol=1e-9, atol=1e-12)
    return {"t": t, "x": Z[:, 0], "v": Z[:, 1]}


MODEL = Model("spring", "Mass on a spring", PARAMETERS, ("k", "m", "x0"), solve,
              panels=(Panel("x (m)", (Line("x", label="x"),), ylim=(-0.1, 0.1)),
                      Panel("v (m/s)", (Line("v"),), symmetric=True)),
              study=("x", "v"))
