"""Session 1's exercise and answer: the pendulum's equation of motion, its period.

    z1dot = z2,     z2dot = -(g/L) sin z1 - b/(m L²) z2        (the handout's Eq. 1.5)

Sign slips, missing terms and wrong divisors are found from the terms below; the
hand-written mistakes are the misconceptions the terms cannot name.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ellipk

from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.exercises._spec import Exercise, Mistake, Output, State, Term, register
from vdlab.sessions.pendulum.pendulum import PARAMETERS, TASK4, pendulum_eom, pendulum_period


def _damping(z, L, b, m):
    return -(b / (m * L**2)) * z[1]


_DEGREES = ("The angle z1 is already in radians, and np.sin expects radians: do not convert "
            "it to degrees (or radians) before taking the sine.")

PENDULUM_EOM = register(Exercise(
    name="pendulum_eom",
    reference=pendulum_eom,
    parameters=PARAMETERS,
    outputs=(
        Output("z1dot", "the angular velocity",
               "z1dot is wrong: it is the rate of change of the angle θ, the angular "
               "velocity, which is already in the state z."),
        Output("z2dot", "the angular acceleration"),
    ),
    result="zdot with 2 numbers, [z1dot, z2dot]",
    states=(State("θ", "the angle θ (z1)", -3.0, 3.0),
            State("θ̇", "the angular velocity θ̇ (z2)", -6.0, 6.0)),
    check_call=(10, [1, 2], 9.8, 1, 2, 3),
    terms=(
        Term("z2dot", "g", "the gravity term (the one with g)", {"L": -1},
             sign="gravity pulls the mass back towards the bottom, against the angle.",
             notes={"L": "A longer pendulum swings more slowly.",
                    "m": "The mass cancels out of it: a heavy and a light pendulum of the "
                         "same length swing alike."}),
        Term("z2dot", "b", "the damping (friction) term (the one with b)", {"m": -1, "L": -2},
             sign="friction must slow the swing down, so it acts against the angular "
                  "velocity.",
             notes={p: "The friction moment b·θ̇ (in N·m) is divided by the moment of "
                       "inertia about the pivot, which for a point mass is its mass times "
                       "the square of its distance." for p in ("m", "L")}),
    ),
    mistakes=(
        Mistake(lambda t, z, g, L, b, m: [z[1], -(g / L) * z[0] + _damping(z, L, b, m)],
                "The gravity term uses the angle θ itself: the small-angle approximation. "
                "The handout's model holds for large swings too, where gravity's moment "
                "grows with the sine of θ."),
        Mistake(lambda t, z, g, L, b, m: [z[1], -(g / L) * np.cos(z[0]) + _damping(z, L, b, m)],
                "The gravity term uses cos θ. Gravity's moment about the pivot is zero when "
                "the pendulum hangs straight down (θ = 0), so it must use the sine of the "
                "angle."),
        Mistake(lambda t, z, g, L, b, m: [z[1], -(g / L) * np.sin(np.degrees(z[0]))
                                          + _damping(z, L, b, m)], _DEGREES),
        Mistake(lambda t, z, g, L, b, m: [z[1], -(g / L) * np.sin(np.radians(z[0]))
                                          + _damping(z, L, b, m)], _DEGREES),
        Mistake(lambda t, z, g, L, b, m: [z[1], -(g / L) * np.sin(z[0]) - b / m * L**2 * z[1]],
                "Operator precedence in the damping term: b/m*L**2 means (b/m)·L², so L² "
                "ends up on top of the fraction. Put the whole denominator in brackets."),
    ),
    seed=101,
    label="Exercise 1.1",
))


# The answer: the period of small swings of Task 2's pendulum.
_L, _g, _theta0 = (PARAMETERS[p].default for p in ("L", "g", "theta0"))

register_answer(Answer(
    name="pendulum_period",
    question="The small-angle period of Task 2's pendulum",
    values=(Value("T", "the period of small swings", "s", 0.002, near=(
        0.05, "close, but not the small-angle formula's value: was it read off the "
              "plot? The damped swing's period is a "
              "little longer, and a plot can be read to a few per cent at best. The "
              "question asks you to compute T from L and g."), slips=(
        (lambda T: T / (2 * math.pi),
         "is the period divided by 2π: that is 1/ω, the inverse of the angular frequency "
         "ω = √(g/L). One full swing takes 2π/ω."),
        (lambda T: 2 * math.pi / T,
         "is the angular frequency ω in rad/s, not the period in s."),
        (lambda T: 1 / T, "is the frequency in Hz (swings per second), not the period in s."),
        (lambda T: T / 2,
         "is half a period: the time between two passes through the bottom. A period is a "
         "full swing, there and back."),
        (lambda T: (2 * math.pi) ** 2 / T,
         "has g and L the wrong way round: a longer pendulum swings more slowly."),
        (lambda T: T * 2 / math.pi * ellipk(math.sin(_theta0 / 2) ** 2),
         "is the period of the large swing from Task 2's starting angle, which is a little "
         "longer (the period grows with the amplitude). The question asks for the "
         "small-angle period, the limit of a very small swing."),
    )),),
    solve=lambda: (2 * math.pi * math.sqrt(_L / _g),),  # the linearised Eq. 1.5
))


# --- Task 4's "modify your program" (issue 21): the period the student measures on a run of
# their own with L = 0.5 m and b = 0 (pendulum.TASK4), with vdlab.measured_period. Without
# friction the measured period is the exact large-swing period (the elliptic-integral
# formula), so the right value needs no solver. With the friction left on (b = 1) the
# measurement counts only the swings above the solver's noise, and finds the damped
# period 2 pi / omega_d (issue 29: it found 1.30 s from the noise's crossings).
_L_SHORT, _L_LONG = TASK4["L"].default, 2.0


def _exact_period(L: float) -> float:
    return float(pendulum_period(_theta0, _g, L))


def _damped_small_angle_period(L: float, b: float) -> float:
    """2 pi / omega_d of the linearised pendulum with friction (mass as in Task 2)."""
    wn = math.sqrt(_g / L)
    zeta = b / (2 * PARAMETERS["m"].default * L**2 * wn)
    return 2 * math.pi / (wn * math.sqrt(1 - zeta**2))


register_answer(Answer(
    name="task4_period",
    question=f"Task 4: the period measured on your run with L = {_L_SHORT:g} m and "
             f"b = {TASK4['b'].default:g}",
    values=(Value("T", f"the period of the {_L_SHORT:g} m pendulum without friction", "s", 0.005,
                  slips=(
        (lambda T: _damped_small_angle_period(_L_SHORT, PARAMETERS["b"].default),
         f"is about the period with friction (b = {PARAMETERS['b'].default:g} N·m·s/rad): set b "
         "to 0 as well."),
        (lambda T: _exact_period(_L_LONG),
         f"is the 2 m pendulum's period: the question asks for L = {_L_SHORT:g} m."),
        (lambda T: _exact_period(_L),
         f"is the period of Task 2's {_L:g} m pendulum: did your run use the new L?"),
        (lambda T: 2 * math.pi * math.sqrt(_L_SHORT / _g),
         "is the small-angle formula 2π√(L/g); the question asks for the period measured on "
         "your run, which is a little longer at 30°."),
        (lambda T: T / 2,
         "is half a period: the time between two passes through the bottom."),
    )),),
    solve=lambda: (_exact_period(_L_SHORT),),
    uses=("pendulum_eom",),  # the run is made with eom: no praise for vdlab's fallback
))


# Task 2's and Task 4's programs (the solve and the figure the student writes) register
# themselves there: imported here, the one module the session's record names.
from vdlab.sessions.pendulum import programs  # noqa: E402, F401
