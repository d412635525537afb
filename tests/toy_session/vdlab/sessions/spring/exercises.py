"""The toy session's exercise (tests/test_new_session.py): the spring's equation.

    z1dot = v,     z2dot = -(k/m) x

A wrong sign, a missing term or a wrong divisor is found from the term below; the
energy law catches what the term alone cannot.
"""

from __future__ import annotations

from vdlab.exercises._spec import Exercise, Output, Property, State, Term, register
from vdlab.sessions.spring.spring import PARAMETERS, spring_mass_eom


def _energy_rate(args, out) -> float:
    """d/dt (m v²/2 + k x²/2) = v (m vdot + k x) = 0: the spring stores what it takes."""
    t, z, k, m = args
    return z[1] * (m * out[1] + k * z[0])


SPRING_MASS_EOM = register(Exercise(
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
))
