"""The toy session's wrong-answer corpus (tests/test_new_session.py): spring_mass_eom.

Each wrong function has one mistake and the words its message must contain, written as
a student would. KEY_ANSWERS is what the notebook's kernel prints after Run All, and
check_key_answers compares it with the analytic solution. INDEPENDENT is empty: the
toy's exercises module registers no numeric Answer.
"""

import math

import numpy as np
import pytest

from vdlab.sessions.spring.spring import PARAMETERS

HANDOUT = PARAMETERS.defaults()

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
KEY_ANSWERS = "{'k': k, 'm': m, 'x0': x0, 't_end': float(t[-1]), 'x_end': float(x[-1])}"


def check_key_answers(answers: dict) -> None:
    assert (answers["k"], answers["m"], answers["x0"]) == (HANDOUT["k"], HANDOUT["m"],
                                                           HANDOUT["x0"])
    exact = answers["x0"] * math.cos(math.sqrt(answers["k"] / answers["m"]) * answers["t_end"])
    assert answers["x_end"] == pytest.approx(exact, abs=2e-3)  # ode45's default tolerance


# --------------------------------------------------------------------------------------
# The toy session: spring_mass_eom(t, z, k, m)
# --------------------------------------------------------------------------------------


def spring_ok(t, z, k, m):
    x = z[0]
    v = z[1]
    return np.array([v, -(k / m) * x])


def spring_ok_force(t, z, k, m):  # the force first, then Newton
    x, v = z
    force = -k * x
    return [v, force / m]


def spring_sign(t, z, k, m):
    return [z[1], (k / m) * z[0]]


def spring_no_spring(t, z, k, m):
    return [z[1], 0.0]


def spring_times_m(t, z, k, m):
    return [z[1], -(k * m) * z[0]]


def spring_not_over_m(t, z, k, m):
    return [z[1], -k * z[0]]


def spring_over_m2(t, z, k, m):
    return [z[1], -(k / m**2) * z[0]]


def spring_m_over_k(t, z, k, m):
    return [z[1], -(m / k) * z[0]]


def spring_swapped_output(t, z, k, m):
    return [-(k / m) * z[0], z[1]]


def spring_z1dot_is_x(t, z, k, m):
    return [z[0], -(k / m) * z[0]]


def spring_uses_v(t, z, k, m):
    return [z[1], -(k / m) * z[1]]


def spring_handout_numbers(t, z, k, m):  # the handout's k and m typed in
    return [z[1], -(HANDOUT["k"] / HANDOUT["m"]) * z[0]]


def spring_one_number(t, z, k, m):
    return -(k / m) * z[0]


def spring_states_swapped(t, z, k, m):
    v, x = z
    return [v, -(k / m) * x]


def spring_sqrt(t, z, k, m):
    return [z[1], -np.sqrt(k / m) * z[0]]


SPRING_WRONG = [
    (spring_sign, "spring term (the one with k) has the wrong sign"),
    (spring_no_spring, "the spring term (the one with k) is missing"),
    (spring_times_m, "m on the wrong side of the fraction"),
    (spring_not_over_m, "it is not divided by m"),
    (spring_over_m2, "divided by m² instead of m"),
    (spring_m_over_k, "k and m are the wrong way round"),
    (spring_swapped_output, "wrong order"),
    (spring_z1dot_is_x, "z1dot is the velocity"),
    (spring_uses_v, "should not depend on the velocity v (z2)"),
    (spring_handout_numbers, "use the function's inputs k and m instead of fixed numbers"),
    (spring_one_number, "returns 1 number"),
    (spring_states_swapped, "You take the state entries in the wrong order"),
    (spring_sqrt, "it has √k instead of k"),
]

CORPUS = {"spring_mass_eom": ([spring_ok, spring_ok_force], SPRING_WRONG)}

# --------------------------------------------------------------------------------------
# Independent values of the numeric answers (tests/session_tests.py): one zero-argument
# function per Answer the exercises module registers. The toy registers none.
# --------------------------------------------------------------------------------------
INDEPENDENT = {}
