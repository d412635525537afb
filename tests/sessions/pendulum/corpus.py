"""Session 1's wrong-answer corpus: pendulum_eom as students write it, right and wrong.

Each wrong function has one mistake (a few have two) and the words its message must
contain. The functions are written as a student would: plain numpy, one line each.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.sessions.pendulum import pendulum

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
KEY_ANSWERS = "{'L': L, 'theta0': float(theta[0]), 'n': len(t)}"


def check_key_answers(answers: dict) -> None:
    handout = pendulum.PARAMETERS.defaults()
    assert answers["L"] == handout["L"] and answers["n"] > 20
    assert answers["theta0"] == pytest.approx(handout["theta0"])


# --------------------------------------------------------------------------------------
# The right values of the session's numeric answers, from outside vdlab's answers
# (tests/test_check_answer.py checks every registered answer against them)
# --------------------------------------------------------------------------------------
def period_measured(L: float, b: float = 0.0) -> float:
    """Task 4: the time between the first two upward zero crossings, by events (DOP853)."""
    g, m, theta0 = (pendulum.PARAMETERS[p].default for p in ("g", "m", "theta0"))

    def up(t, z):
        return z[0]

    up.direction = 1
    sol = solve_ivp(lambda t, z: [z[1], -(g / L) * math.sin(z[0]) - b / (m * L**2) * z[1]],
                    [0, 10], [theta0, 0.0], method="DOP853", events=up, rtol=1e-11, atol=1e-12)
    return float(np.diff(sol.t_events[0][:2])[0])


INDEPENDENT = {  # answer name -> the right values
    "pendulum_period": lambda: (2 * math.pi * math.sqrt(pendulum.PARAMETERS["L"].default
                                                        / pendulum.PARAMETERS["g"].default),),
    "task4_period": lambda: (period_measured(0.5),),
}

# --------------------------------------------------------------------------------------
# Session 1: pendulum_eom(t, z, g, L, b, m)
# --------------------------------------------------------------------------------------


def pendulum_ok(t, z, g, L, b, m):
    z1 = z[0]
    z2 = z[1]
    z1dot = z2
    z2dot = -(g / L) * np.sin(z1) - (b / (m * L**2)) * z2
    return np.array([z1dot, z2dot])


def pendulum_ok_math(t, z, g, L, b, m):  # math.sin, a list, another order of the terms
    theta, theta_dot = z
    return [theta_dot, -b * theta_dot / (m * L * L) - g * math.sin(theta) / L]


def pendulum_small_angle(t, z, g, L, b, m):
    return [z[1], -(g / L) * z[0] - (b / (m * L**2)) * z[1]]


def pendulum_cos(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.cos(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_damping_sign(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) + (b / (m * L**2)) * z[1]]


def pendulum_over_mL(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / (m * L)) * z[1]]


def pendulum_over_m(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / m) * z[1]]


def pendulum_L_over_g(t, z, g, L, b, m):
    return [z[1], -(L / g) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_gravity_sign(t, z, g, L, b, m):
    return [z[1], (g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_swapped_output(t, z, g, L, b, m):
    z2dot = -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]
    return [z2dot, z[1]]


def pendulum_degrees(t, z, g, L, b, m):
    theta_deg = z[0] * 180 / np.pi
    return [z[1], -(g / L) * np.sin(theta_deg) - (b / (m * L**2)) * z[1]]


def pendulum_deg2rad(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(np.deg2rad(z[0])) - (b / (m * L**2)) * z[1]]


def pendulum_z1dot_is_z1(t, z, g, L, b, m):
    return [z[0], -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_precedence(t, z, g, L, b, m):
    return [z[1], -g / L * np.sin(z[0]) - b / m * L**2 * z[1]]


def pendulum_no_damping(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0])]


def pendulum_damping_cubed(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / (m * L**3)) * z[1]]


def pendulum_cos_and_damping_sign(t, z, g, L, b, m):  # two mistakes
    return [z[1], -(g / L) * np.cos(z[0]) + (b / (m * L**2)) * z[1]]


def pendulum_g_and_L_swapped(t, z, g, L, b, m):
    return [z[1], -(L / g) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_gravity_over_mL(t, z, g, L, b, m):
    return [z[1], -(g / (m * L)) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_fixed_g(t, z, g, L, b, m):  # the handout's 9.81 typed in
    return [z[1], -(9.81 / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_states_swapped(t, z, g, L, b, m):
    theta_dot, theta = z
    return [theta_dot, -(g / L) * np.sin(theta) - (b / (m * L**2)) * theta_dot]


PENDULUM_WRONG = [
    (pendulum_small_angle, "small-angle approximation"),
    (pendulum_cos, "uses cos θ"),
    (pendulum_damping_sign, "damping (friction) term (the one with b) has the wrong sign"),
    (pendulum_over_mL, "yours scales like 1/(m·L): it is divided by L instead of L²"),
    (pendulum_over_m, "yours scales like 1/m: it is not divided by L²"),
    (pendulum_L_over_g, "g and L are the wrong way round"),
    (pendulum_gravity_sign, "gravity term (the one with g) has the wrong sign"),
    (pendulum_swapped_output, "wrong order"),
    (pendulum_degrees, "already in radians"),
    (pendulum_deg2rad, "already in radians"),
    (pendulum_z1dot_is_z1, "z1dot is wrong"),
    (pendulum_precedence, "Operator precedence"),
    (pendulum_no_damping, "the damping (friction) term (the one with b) is missing"),
    (pendulum_damping_cubed, "it is divided by L³ instead of L²"),
    (pendulum_cos_and_damping_sign, "uses cos θ"),
    (pendulum_cos_and_damping_sign,
     "damping (friction) term (the one with b) has the wrong sign"),
    (pendulum_g_and_L_swapped, "g and L are the wrong way round"),
    (pendulum_gravity_over_mL, "The mass cancels out of it"),
    (pendulum_fixed_g, "use the function's input g instead of fixed numbers (such as g = 9.81)"),
    (pendulum_states_swapped, "You take the state entries in the wrong order: z[0] is θ and "
                              "z[1] is θ̇"),
]



CORPUS = {"pendulum_eom": ([pendulum_ok, pendulum_ok_math], PENDULUM_WRONG)}


# --------------------------------------------------------------------------------------
# Verdicts the student did not earn (issue 19): vdlab's work, nbgrader's blank
# --------------------------------------------------------------------------------------


def pendulum_wraps_vdlab(t, z, g, L, b, m):  # vdlab's reference under the student's name
    import vdlab
    return vdlab.pendulum_eom(t, z, g, L, b, m)


def pendulum_wraps_reference(t, z, g, L, b, m):  # the same, through reference()
    from vdlab.exercises import reference
    eom = reference("pendulum_eom")
    return list(eom(t, z, g, L, b, m))


def pendulum_nbgrader_blank(t, z, g, L, b, m):
    # YOUR CODE HERE
    raise NotImplementedError()


PENDULUM_WRONG += [
    (pendulum_wraps_vdlab, "Your function calls vdlab's own pendulum_eom"),
    (pendulum_wraps_reference, "is vdlab's work, not yours"),
    (pendulum_nbgrader_blank, "Not done yet: replace `raise NotImplementedError()`"),
]


def pendulum_typed_result(t, z, g, L, b, m):  # the handout's check call, worked out by hand
    return [2.0, -9.58]


PENDULUM_WRONG += [(pendulum_typed_result, "returns the same numbers whatever its inputs are")]
