"""Tests of the exercise checkers (vdlab.exercises).

The student functions below are written the way a student would write them in
a notebook: plain numpy, the road hard-coded inside, one mistake each (a few
have two). The right ones must pass; each wrong one must fail with a message
that names its mistake, without giving the answer away.
"""

import math
import sys
import time

import numpy as np
import pytest
from handout_code import handout_slip

import vdlab
from vdlab import exercises
from vdlab.exercises import EXERCISES, CheckResult, check, reference, use_or_reference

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


PENDULUM_WRONG = [
    (pendulum_small_angle, "small-angle approximation"),
    (pendulum_cos, "uses cos θ"),
    (pendulum_damping_sign, "damping (friction) term (the one with b) has the wrong sign"),
    (pendulum_over_mL, "yours scales like b/(m·L): it is divided by L instead of L²"),
    (pendulum_over_m, "yours scales like b/m: it is not divided by L²"),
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
]


# --------------------------------------------------------------------------------------
# Session 2.1: quarter_1mass_eom(t, z, g, m, K, c), road y = 0.1 sin(pi t)
# --------------------------------------------------------------------------------------


def quarter1_ok(t, z, g, m, K, c):
    z1 = z[0]
    z2 = z[1]
    y = 0.1 * np.sin(np.pi * t)
    ydot = 0.1 * np.pi * np.cos(np.pi * t)
    z1dot = z2
    z2dot = -g - (K / m) * (z1 - y) - (c / m) * (z2 - ydot)
    return np.array([z1dot, z2dot])


def quarter1_ok_forces(t, z, g, m, K, c):  # forces first, then Newton
    x, v = z
    y, ydot = 0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t)
    force = -m * g - K * (x - y) - c * (v - ydot)
    return (v, force / m)


def _road1(t):
    return 0.1 * np.sin(np.pi * t), 0.1 * np.pi * np.cos(np.pi * t)


def quarter1_damping_sign(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - (K / m) * (z[0] - y) + (c / m) * (z[1] - ydot)]


def quarter1_no_gravity(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -(K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_plus_g(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_damper_uses_y(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - y)]


def quarter1_spring_uses_ydot(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - (K / m) * (z[0] - ydot) - (c / m) * (z[1] - ydot)]


def quarter1_y_ydot_swapped(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - (K / m) * (z[0] - ydot) - (c / m) * (z[1] - y)]


def quarter1_no_road(t, z, g, m, K, c):
    return [z[1], -g - (K / m) * z[0] - (c / m) * z[1]]


def quarter1_K_not_over_m(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - K * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_K_over_c(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - (K / c) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_spring_sign(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g + (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_mg(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -m * g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_no_brackets(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -g - K / m * z[0] - y - c / m * z[1] - ydot]


def quarter1_ydot_without_pi(t, z, g, m, K, c):
    y = 0.1 * np.sin(np.pi * t)
    ydot = 0.1 * np.cos(np.pi * t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_z1dot_is_z1(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[0], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_plus_g_and_damper_uses_y(t, z, g, m, K, c):  # two mistakes
    y, ydot = _road1(t)
    return [z[1], g - (K / m) * (z[0] - y) - (c / m) * (z[1] - y)]


QUARTER1_WRONG = [
    (quarter1_damping_sign, "damping term (the one with c) has the wrong sign"),
    (quarter1_no_gravity, "gravity is missing"),
    (quarter1_plus_g, "gravity has the wrong sign"),
    (quarter1_damper_uses_y, "The damper uses the road height y"),
    (quarter1_spring_uses_ydot, "The spring uses the road's velocity ydot"),
    (quarter1_y_ydot_swapped, "y and ydot are swapped"),
    (quarter1_no_road, "The road is missing"),
    (quarter1_K_not_over_m, "should scale like K/m, but yours scales like K: it is not divided "
                            "by m"),
    (quarter1_K_over_c, "spring term (the one with K) should scale like K/m, but yours scales like "
                       "K/c: it is divided by c where m belongs"),
    (quarter1_spring_sign, "spring term (the one with K) has the wrong sign"),
    (quarter1_mg, "m·g"),
    (quarter1_no_brackets, "Brackets are missing"),
    (quarter1_ydot_without_pi, "not the time derivative of the road height"),
    (quarter1_z1dot_is_z1, "z1dot is wrong"),
    (quarter1_plus_g_and_damper_uses_y, "gravity has the wrong sign"),
    (quarter1_plus_g_and_damper_uses_y, "The damper uses the road height y"),
]


# --------------------------------------------------------------------------------------
# Session 2.1: static_equilibrium_1mass(g, m, K), the body's rest position
# --------------------------------------------------------------------------------------


def rest_ok(g, m, K):
    x_rest = -m * g / K
    return x_rest


def rest_ok_balance(g, m, K):  # spring force K * (-x) balances the weight m * g
    weight = m * g
    return -weight / K


def rest_sign(g, m, K):
    return m * g / K


def rest_upside_down(g, m, K):
    return -K / (m * g)


def rest_no_mass(g, m, K):
    return -g / K


def rest_no_gravity(g, m, K):
    return -m / K


def rest_no_stiffness(g, m, K):
    return -m * g


def rest_times_K(g, m, K):
    return -m * g * K


def rest_fixed_g(g, m, K):
    return -m * 9.81 / K


def rest_centimetres(g, m, K):
    return -m * g / K * 100


def rest_zero(g, m, K):
    return 0


def rest_half(g, m, K):
    return -m * g / (2 * K)


def rest_as_list(g, m, K):
    return [-m * g / K, 0.0]


REST_WRONG = [
    (rest_sign, "wrong sign"),
    (rest_upside_down, "it is upside down"),
    (rest_no_mass, "m is missing from it. A heavier body sinks further"),
    (rest_no_gravity, "g is missing from it. The body sinks under its weight"),
    (rest_no_stiffness, "it is not divided by K. A stiffer spring sinks less"),
    (rest_times_K, "it has K on the wrong side of the fraction"),
    (rest_fixed_g, "it uses a fixed number, 9.81, where the input g belongs"),
    (rest_centimetres, "centimetres"),
    (rest_zero, "free length"),
    (rest_half, "half the right size"),
    (rest_as_list, "returns 2 numbers"),
]


# --------------------------------------------------------------------------------------
# Session 2.2: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c), 0.15 m step after t = 2 s
# --------------------------------------------------------------------------------------


def quarter2_ok(t, z, g, mu, ms, K, kt, c):
    z1 = z[0]
    z2 = z[1]
    z3 = z[2]
    z4 = z[3]
    if t <= 2:
        y = 0
    else:
        y = 0.15
    z1dot = z2
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z3dot = z4
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z1dot, z2dot, z3dot, z4dot])


def quarter2_ok_strict_step(t, z, g, mu, ms, K, kt, c):  # t < 2 instead of t <= 2 is fine
    xs, vs, xu, vu = z
    y = 0.0 if t < 2 else 0.15
    suspension = K * (xs - xu) + c * (vs - vu)
    return [vs, -g - suspension / ms, vu, -g + (suspension - kt * (xu - y)) / mu]


def _body2(z, g, ms, K, c):
    return -g - (K / ms) * (z[0] - z[2]) - (c / ms) * (z[1] - z[3])


def _road2(t):
    if t <= 2:
        return 0
    return 0.15


def quarter2_wheel_over_ms(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / ms) * (z[2] - y) + (K / ms) * (z[0] - z[2]) + (c / ms) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_no_tyre(t, z, g, mu, ms, K, kt, c):
    z4dot = -g + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_tyre_uses_xs(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / mu) * (z[0] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_suspension_sign_on_wheel(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / mu) * (z[2] - y) - (K / mu) * (z[0] - z[2]) - (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_damping_sign_on_wheel(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) - (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_no_gravity_on_wheel(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -(kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_z3dot_is_z3(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[2], z4dot]


def quarter2_erratum(t, z, g, mu, ms, K, kt, c):  # the first line of the handout's Eq. 2.11
    y = _road2(t)
    z4dot = (-g - (kt / mu) * (z[2] - y) - (c / ms) * (z[1] - z[3])
             + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3]))
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_body_damping_sign(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z2dot = -g - (K / ms) * (z[0] - z[2]) + (c / ms) * (z[1] - z[3])
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], z2dot, z[3], z4dot]


def quarter2_step_at_zero(t, z, g, mu, ms, K, kt, c):
    y = 0.15
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_step_height(t, z, g, mu, ms, K, kt, c):
    y = 0 if t <= 2 else 0.1
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_masses_swapped(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z2dot = -g - (K / mu) * (z[0] - z[2]) - (c / mu) * (z[1] - z[3])
    z4dot = -g - (kt / ms) * (z[2] - y) + (K / ms) * (z[0] - z[2]) + (c / ms) * (z[1] - z[3])
    return [z[1], z2dot, z[3], z4dot]


def quarter2_tyre_and_damping_sign(t, z, g, mu, ms, K, kt, c):  # two mistakes in z4dot
    y = _road2(t)
    z4dot = -g + (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) - (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_body_and_wheel(t, z, g, mu, ms, K, kt, c):  # one mistake in each equation
    z2dot = -(K / ms) * (z[0] - z[2]) - (c / ms) * (z[1] - z[3])
    z4dot = -g + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], z2dot, z[3], z4dot]


QUARTER2_WRONG = [
    (quarter2_wheel_over_ms, "is wrong in the same way: it is divided by ms where mu belongs"),
    (quarter2_no_tyre, "the tyre term (the one with kt) is missing"),
    (quarter2_tyre_uses_xs, "The tyre term uses the body's position xs"),
    (quarter2_suspension_sign_on_wheel, "the suspension spring term (the one with K) and the "
                                        "damping term (the one with c) have the wrong sign"),
    (quarter2_damping_sign_on_wheel,
     "z4dot (the wheel's acceleration): the damping term (the one with c) has the wrong sign"),
    (quarter2_no_gravity_on_wheel, "z4dot (the wheel's acceleration): gravity is missing"),
    (quarter2_z3dot_is_z3, "z3dot is wrong"),
    (quarter2_erratum, "erratum"),
    (quarter2_body_damping_sign,
     "z2dot (the body's acceleration): the damping term (the one with c) has the wrong sign"),
    (quarter2_step_at_zero, "road step is at the wrong time"),
    (quarter2_step_height, "road step has the wrong height"),
    (quarter2_masses_swapped, "The two masses are swapped"),
    (quarter2_tyre_and_damping_sign, "the tyre term (the one with kt) and the damping term "
                                     "(the one with c) have the wrong sign"),
    (quarter2_tyre_and_damping_sign, "a compressed tyre pushes the wheel up"),
    (quarter2_body_and_wheel, "z2dot (the body's acceleration): gravity is missing"),
    (quarter2_body_and_wheel, "the tyre term (the one with kt) is missing"),
]


# --------------------------------------------------------------------------------------
# Session 3: slip_ratio(Vx, omega, R)
# --------------------------------------------------------------------------------------


# A student who types in the handout's if/elseif chain exactly (tests/handout_code.py).
slip_handout_chain = handout_slip


def slip_ok_short(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def slip_opposite_over_rim(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(wR)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def slip_numpy_no_zero_case(Vx, omega, R):  # NaN at standstill
    wR = omega * R
    if Vx * omega < 0:
        return (Vx - wR) / np.abs(Vx)
    return (Vx - wR) / np.maximum(np.abs(Vx), np.abs(wR))


def slip_always_over_speed(Vx, omega, R):
    if Vx == omega * R:
        return 0
    return (Vx - omega * R) / abs(Vx)


def slip_sign_flipped(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (wR - Vx) / abs(Vx)
    return (wR - Vx) / max(abs(Vx), abs(wR))


def slip_uses_omega(Vx, omega, R):
    if Vx == omega:
        return 0.0
    if Vx * omega < 0:
        return (Vx - omega) / abs(Vx)
    return (Vx - omega) / max(abs(Vx), abs(omega))


def slip_percent(Vx, omega, R):
    return 100 * slip_ok_short(Vx, omega, R)


def slip_over_smaller(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / min(abs(Vx), abs(wR))


def slip_without_abs(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / Vx
    if abs(Vx) >= abs(wR):
        return (Vx - wR) / Vx
    return (Vx - wR) / wR


def slip_printed_formula(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0 or abs(Vx) >= abs(wR):
        return 1 - wR / abs(Vx) if Vx > 0 else (Vx - wR) / abs(Vx)
    return wR / Vx - 1


def slip_always_over_rim(Vx, omega, R):
    if Vx == omega * R:
        return 0.0
    return (Vx - omega * R) / abs(omega * R)


def slip_missing_branches(Vx, omega, R):  # no case for a locked wheel: returns None there
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    if Vx * omega > 0:
        return (Vx - wR) / max(abs(Vx), abs(wR))
    if Vx == 0:
        return (Vx - wR) / abs(wR)


def slip_typo_in_one_branch(Vx, omega, R):  # divides by |Vx| when Vx = 0
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx == 0:
        return (Vx - wR) / abs(Vx)
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


SLIP_WRONG = [
    (slip_opposite_over_rim, "not by the wheel's rim speed"),
    (slip_numpy_no_zero_case, "divides 0 by 0"),
    (slip_always_over_speed, "You always divide by the car's speed"),
    (slip_sign_flipped, "wrong sign"),
    (slip_uses_omega, "not with omega"),
    (slip_percent, "percentage"),
    (slip_over_smaller, "smaller of |Vx| and |omega·R|"),
    (slip_without_abs, "use abs"),
    (slip_printed_formula, "printed formula"),
    (slip_always_over_rim, "You always divide by the wheel's rim speed"),
    (slip_missing_branches, "returns nothing (None) at Vx = 10, omega = 0"),
    (slip_missing_branches, "a locked wheel"),
    (slip_typo_in_one_branch, "ZeroDivisionError"),
    (slip_typo_in_one_branch, "the car stands still while the wheel turns"),
]


# --------------------------------------------------------------------------------------
# Session 3: tyre_forces_eom(t, z, m, J, R, B, C, D, T)
# --------------------------------------------------------------------------------------


def tyre_ok(t, z, m, J, R, B, C, D, T):
    x = z[0]  # noqa: F841 (as in the handout)
    Vx = z[1]
    omega = z[2]
    sx = slip_handout_chain(Vx, omega, R)
    fx = -D * np.sin(C * np.arctan(B * sx))
    xdot = Vx
    Vxdot = fx / m
    omegadot = T / J - (fx * R) / J
    return np.array([xdot, Vxdot, omegadot])


def tyre_ok_math(t, z, m, J, R, B, C, D, T):  # math functions, a list, (T - R fx) / J
    x, Vx, omega = z
    fx = -D * math.sin(C * math.atan(B * slip_ok_short(Vx, omega, R)))
    return [Vx, fx / m, (T - R * fx) / J]


def _tyre_with(z, m, J, R, B, C, D, T, fx_sign=-1, outer=np.sin, inner=np.arctan, slip=None):
    Vx, omega = z[1], z[2]
    sx = (slip or slip_ok_short)(Vx, omega, R)
    return fx_sign * D * outer(C * inner(B * sx))


def tyre_fx_sign(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T, fx_sign=+1)
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_cos(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T, outer=np.cos)
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_no_R(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / m, T / J - fx / J]


def tyre_moment_sign(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / m, T / J + fx * R / J]


def tyre_Vxdot_is_fx(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx, T / J - fx * R / J]


def tyre_wrong_order(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], T / J - fx * R / J, fx / m]


def tyre_tan(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T, inner=np.tan)
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_T_not_over_J(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / m, T - fx * R / J]


def tyre_xdot_is_x(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[0], fx / m, T / J - fx * R / J]


def tyre_slip_uses_omega(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T, slip=lambda Vx, omega, R: slip_uses_omega(
        Vx, omega, 1.0))
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_slip_without_zero_case(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T, slip=slip_numpy_no_zero_case)
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_Vxdot_over_J(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / J, T / J - fx * R / J]


def tyre_no_R_and_fx_sign(t, z, m, J, R, B, C, D, T):  # two mistakes
    fx = _tyre_with(z, m, J, R, B, C, D, T, fx_sign=+1)
    return [z[1], fx / m, T / J - fx / J]


TYRE_WRONG = [
    (tyre_fx_sign, "tyre force fx (the one with D) has the wrong sign in Vxdot and omegadot"),
    (tyre_cos, "not zero at zero slip"),
    (tyre_no_R, "it is missing a factor R. A force at the rim turns the wheel"),
    (tyre_moment_sign, "tyre force's moment (the one with D) has the wrong sign"),
    (tyre_Vxdot_is_fx, "fx (the one with D) should scale like D/m, but yours scales like D: "
                      "it is not divided by m"),
    (tyre_wrong_order, "wrong order"),
    (tyre_tan, "arctan"),
    (tyre_T_not_over_J, "torque term (the one with T) should scale like T/J, but yours scales "
                       "like T"),
    (tyre_xdot_is_x, "xdot is wrong"),
    (tyre_slip_uses_omega, "not with omega"),
    (tyre_slip_without_zero_case, "divides 0 by 0"),
    (tyre_Vxdot_over_J, "Vxdot (the car's acceleration): the tyre force fx (the one with D) "
                       "should scale like D/m, but yours scales like D/J: it is divided by J "
                       "where m belongs"),
    (tyre_no_R_and_fx_sign, "omegadot"),
]


# --------------------------------------------------------------------------------------
# Session 3: handout_stop(t, x, Vx) -> (t_stop, x_stop)
# --------------------------------------------------------------------------------------


def stop_ok(t, x, Vx):  # the handout's find() logic
    kstop1 = np.flatnonzero(Vx == 0)
    if len(kstop1) > 0:
        t_stop = t[kstop1[0]]
        x_stop = x[kstop1[0]]
    else:
        kstop2 = np.flatnonzero(Vx < 0)
        t_stop = (t[kstop2[0] - 1] + t[kstop2[0]]) / 2
        x_stop = (x[kstop2[0] - 1] + x[kstop2[0]]) / 2
    return t_stop, x_stop


def stop_ok_loop(t, x, Vx):  # a for loop instead of find()
    for k in range(len(Vx)):
        if Vx[k] == 0:
            return [t[k], x[k]]
    for k in range(len(Vx)):
        if Vx[k] < 0:
            return [(t[k - 1] + t[k]) / 2, (x[k - 1] + x[k]) / 2]


def stop_first_negative(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[0]], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    return t[k], x[k]


def stop_indices(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return zeros[0], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    return (k - 1 + k) / 2, (x[k - 1] + x[k]) / 2


def stop_last_negative(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[-1]], x[zeros[-1]]
    k = np.flatnonzero(Vx < 0)[-1]
    return (t[k - 1] + t[k]) / 2, (x[k - 1] + x[k]) / 2


def stop_ignores_exact_zero(t, x, Vx):
    k = np.flatnonzero(Vx < 0)[0]
    return (t[k - 1] + t[k]) / 2, (x[k - 1] + x[k]) / 2


def stop_one_late(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[0]], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    return (t[k] + t[k + 1]) / 2, (x[k] + x[k + 1]) / 2


def stop_swapped(t, x, Vx):
    t_stop, x_stop = stop_ok(t, x, Vx)
    return x_stop, t_stop


def stop_argmin(t, x, Vx):
    k = np.argmin(np.abs(Vx))
    return t[k], x[k]


def stop_interpolated(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[0]], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    t_stop = np.interp(0, [Vx[k], Vx[k - 1]], [t[k], t[k - 1]])
    x_stop = np.interp(0, [Vx[k], Vx[k - 1]], [x[k], x[k - 1]])
    return t_stop, x_stop


def stop_only_time(t, x, Vx):
    return stop_ok(t, x, Vx)[0]


def stop_where_tuple_bug(t, x, Vx):  # np.where returns a tuple, which is never empty
    kstop1 = np.where(Vx == 0)
    if len(kstop1) > 0:
        return t[kstop1[0][0]], x[kstop1[0][0]]
    kstop2 = np.where(Vx < 0)[0]
    return (t[kstop2[0] - 1] + t[kstop2[0]]) / 2, (x[kstop2[0] - 1] + x[kstop2[0]]) / 2


def stop_before(t, x, Vx):
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[0]], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    return t[k - 1], x[k - 1]


def stop_matlab_shift(t, x, Vx):  # t(k-1) and t(k) became t[k-2] and t[k-1]
    zeros = np.flatnonzero(Vx == 0)
    if len(zeros) > 0:
        return t[zeros[0]], x[zeros[0]]
    k = np.flatnonzero(Vx < 0)[0]
    return (t[k - 2] + t[k - 1]) / 2, (x[k - 2] + x[k - 1]) / 2


STOP_WRONG = [
    (stop_first_negative, "You return the first sample with Vx < 0"),
    (stop_indices, "t_stop is a sample number (an index)"),
    (stop_last_negative, "the handout uses the first one"),
    (stop_ignores_exact_zero, "Vx exactly 0, the handout takes that sample itself"),
    (stop_one_late, "one sample too late"),
    (stop_swapped, "The results are in the wrong order"),
    (stop_argmin, "|Vx| is smallest"),
    (stop_interpolated, "interpolate"),
    (stop_only_time, "it should return two numbers, t_stop and x_stop"),
    (stop_where_tuple_bug, "a tuple is never empty"),
    (stop_where_tuple_bug, "Vx crosses zero between two samples"),
    (stop_before, "last sample before Vx turns negative"),
    (stop_matlab_shift, "one sample too early"),
]


# --------------------------------------------------------------------------------------
# Right answers pass, wrong ones fail with their own message
# --------------------------------------------------------------------------------------

RIGHT = [
    ("pendulum_eom", pendulum_ok),
    ("pendulum_eom", pendulum_ok_math),
    ("quarter_1mass_eom", quarter1_ok),
    ("quarter_1mass_eom", quarter1_ok_forces),
    ("static_equilibrium_1mass", rest_ok),
    ("static_equilibrium_1mass", rest_ok_balance),
    ("quarter_2mass_eom", quarter2_ok),
    ("quarter_2mass_eom", quarter2_ok_strict_step),
    ("slip_ratio", slip_handout_chain),
    ("slip_ratio", slip_ok_short),
    ("tyre_forces_eom", tyre_ok),
    ("tyre_forces_eom", tyre_ok_math),
    ("handout_stop", stop_ok),
    ("handout_stop", stop_ok_loop),
]

WRONG = (
    [("pendulum_eom", *case) for case in PENDULUM_WRONG]
    + [("quarter_1mass_eom", *case) for case in QUARTER1_WRONG]
    + [("static_equilibrium_1mass", *case) for case in REST_WRONG]
    + [("quarter_2mass_eom", *case) for case in QUARTER2_WRONG]
    + [("slip_ratio", *case) for case in SLIP_WRONG]
    + [("tyre_forces_eom", *case) for case in TYRE_WRONG]
    + [("handout_stop", *case) for case in STOP_WRONG]
)


@pytest.mark.parametrize("name, function", RIGHT, ids=[f.__name__ for _, f in RIGHT])
def test_right_answer_passes(name, function):
    result = check(name, function)
    assert result.passed, result.message
    assert result
    assert result.name == name
    assert "matches the reference at 40" in result.message
    assert str(result).startswith("✓")


@pytest.mark.parametrize(
    "name, function, expected", WRONG, ids=[f"{f.__name__}-{i}" for i, (_, f, _) in
                                            enumerate(WRONG)]
)
def test_wrong_answer_fails_with_its_message(name, function, expected):
    result = check(name, function)
    assert result.passed is False
    assert not result
    assert expected in result.message, result.message
    assert str(result).startswith("✗")


@pytest.mark.parametrize(
    "name", EXERCISES
)
def test_at_least_ten_wrong_answers_per_exercise(name):
    assert len({f for n, f, _ in WRONG if n == name}) >= 10


def test_the_messages_are_reproducible():
    assert check("quarter_2mass_eom", quarter2_body_and_wheel).message == check(
        "quarter_2mass_eom", quarter2_body_and_wheel).message


@pytest.mark.parametrize("name", EXERCISES)
def test_every_typical_mistake_is_told_apart(name):
    """Each mistake in the catalogue differs from the reference and gets its own message."""
    exercise = exercises._EXERCISES[name]
    assert len(exercise.mutants) >= 10
    for mutant, message in exercise.mutants:
        result = check(name, mutant)
        assert not result.passed
        assert result.message == message


# --------------------------------------------------------------------------------------
# The answer is never given away
# --------------------------------------------------------------------------------------


def _numbers(values) -> list[str]:
    """How the expected numbers could appear in a message."""
    texts = []
    for v in np.ravel(values):
        if abs(v) > 1e-9 and v not in (1.0, 2.0, 3.0, 4.0):  # not the inputs' small integers
            texts += [f"{v:.4g}", f"{v:.3f}", f"{v:.6f}", repr(float(v))]
    return texts


@pytest.mark.parametrize("name, function, _expected", WRONG,
                         ids=[f"{f.__name__}-{i}" for i, (_, f, _) in enumerate(WRONG)])
def test_messages_do_not_give_the_answer_away(name, function, _expected):
    message = check(name, function).message
    for formula in ["(c/m)", "c/m", "(K/m)", "K/m*(", "(g/L)", "b/(m*L", "kt/mu", "(c/mu)",
                    "(K/ms)", "fx/m", "T/J", "R/J"]:
        assert formula not in message.replace(" ", "")
    calls = {
        "pendulum_eom": (10, [1, 2], 9.8, 1, 2, 3),
        "quarter_1mass_eom": (10, [1, 2], 9.8, 1, 2, 3),
        "quarter_2mass_eom": (10, [1, 2, 3, 4], 9.8, 1, 2, 3, 4, 5),
        "tyre_forces_eom": (10, [1, 2, 3], 100, 1, 2, 3, 4, 5, 400),
    }
    if name in calls:  # the handout's check call: its expected vector is not in the message
        for text in _numbers(reference(name)(*calls[name])):
            assert text not in message


# --------------------------------------------------------------------------------------
# Robustness: whatever the student's function does, check() returns a result
# --------------------------------------------------------------------------------------


def quarter2_handout_typo(t, z, g, mu, ms, K, kt, c):  # the handout's code, lowercase k
    z1, z2, z3, z4 = z[0], z[1], z[2], z[3]
    if t <= 2:
        y = 0
    else:
        y = 0.15
    z1dot = z2
    z2dot = -g - (k / ms) * (z1 - z3) - (c / ms) * (z2 - z4)  # noqa: F821
    z3dot = z4
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z1dot, z2dot, z3dot, z4dot])


def test_name_error_for_lowercase_k_explains_the_handout_typo():
    result = check("quarter_2mass_eom", quarter2_handout_typo)
    assert not result.passed
    assert "NameError" in result.message
    assert "name 'k' is not defined" in result.message
    assert "the handout writes lowercase k" in result.message.lower()
    assert "the parameter is K" in result.message
    assert "(k / ms)" in result.message  # the student's own line, to find it


def test_other_name_errors_get_a_hint():
    def uses_sin(t, z, g, L, b, m):
        return [z[1], -(g / L) * sin(z[0])]  # noqa: F821

    def matlab_end(t, z, g, L, b, m):
        zdot = [z[1], 0.0]
        end  # noqa: B018, F821
        return zdot

    assert "np.sin" in check("pendulum_eom", uses_sin).message
    assert "Python has no `end`" in check("pendulum_eom", matlab_end).message


def test_zero_division_error():
    def divides_by_zero(t, z, g, L, b, m):
        return [z[1], -(g / (L - L)) * np.sin(z[0])]

    result = check("pendulum_eom", divides_by_zero)
    assert not result.passed
    assert "ZeroDivisionError" in result.message
    assert "at t = " in result.message  # says where


def test_type_error_from_matlab_habits():
    def round_brackets(t, z, g, L, b, m):
        return [z(2), 0]

    def caret_power(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) - b / (m * L ^ 2) * z[1]]

    assert "square brackets" in check("pendulum_eom", round_brackets).message
    assert "** " in check("pendulum_eom", caret_power).message.replace("**2", "** ")


def test_returns_none():
    def forgot_return(t, z, g, L, b, m):
        zdot = [z[1], -(g / L) * np.sin(z[0])]  # noqa: F841

    result = check("pendulum_eom", forgot_return)
    assert not result.passed
    assert "returns nothing" in result.message
    assert "return zdot" in result.message


def test_wrong_length():
    def three_entries(t, z, g, L, b, m):
        return [z[1], 0.0, 0.0]

    def one_number(t, z, g, L, b, m):
        return z[1]

    assert "returns 3 numbers" in check("pendulum_eom", three_entries).message
    assert "returns 1 number," in check("pendulum_eom", one_number).message
    assert "[z1dot, z2dot]" in check("pendulum_eom", one_number).message


def test_whole_vector_in_an_entry():
    def whole_z(t, z, g, L, b, m):
        return [z, 0.0]

    assert "not a single number" in check("pendulum_eom", whole_z).message


def test_strings():
    def text_result(t, z, g, L, b, m):
        return ["z2", "-(g/L)*sin(z1)"]

    def text_everywhere(t, z, g, L, b, m):
        return "zdot"

    assert "text" in check("pendulum_eom", text_result).message
    assert "remove the quotes" in check("pendulum_eom", text_everywhere).message


def test_nan_and_inf():
    def nan_result(t, z, g, L, b, m):
        return [z[1], np.nan]

    def inf_result(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) / (z[0] - z[0])]

    assert "NaN" in check("pendulum_eom", nan_result).message
    assert "z2dot" in check("pendulum_eom", nan_result).message
    assert "inf" in check("pendulum_eom", inf_result).message


def test_lists_tuples_and_columns_are_accepted():
    def as_tuple(t, z, g, L, b, m):
        return tuple(pendulum_ok(t, z, g, L, b, m))

    def as_column(t, z, g, L, b, m):  # MATLAB's [z1dot; z2dot]
        return np.array([[z[1]], [-(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]])

    def as_nested_list(t, z, g, L, b, m):
        return [[z[1]], [-(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]]

    for function in (pendulum_ok_math, as_tuple, as_column, as_nested_list):
        assert check("pendulum_eom", function).passed, function.__name__


def test_ellipsis_placeholder_says_not_done_yet():
    def unfinished(t, z, g, L, b, m):
        z1dot = z[1]
        z2dot = ...
        return np.array([z1dot, z2dot])

    def unfinished_expression(t, z, g, L, b, m):
        z2dot = -(g / L) * np.sin(z[0]) - ...
        return [z[1], z2dot]

    def unfinished_2mass(t, z, g, mu, ms, K, kt, c):
        z3dot = ...
        z4dot = ...
        return np.array([z[1], 0.0, z3dot, z4dot])

    message = check("pendulum_eom", unfinished).message
    assert message.startswith("Not done yet")
    assert "replace the `...` with your expression for z2dot" in message
    assert check("pendulum_eom", unfinished_expression).message.startswith("Not done yet")
    assert "z3dot" in check("quarter_2mass_eom", unfinished_2mass).message


def test_a_placeholder_that_leaves_a_name_undefined_is_not_done_yet():
    def slip_ratio(Vx, omega, R):  # what the student notebook hands out
        wR = ...  # YOUR CODE HERE  # noqa: F841
        return sx  # noqa: F821

    def static_equilibrium_1mass(g, m, K):
        x_rest = ...  # YOUR CODE HERE
        return x_rest

    message = check("slip_ratio", slip_ratio).message
    assert message.startswith("Not done yet")
    assert "name 'sx' is not defined" in message
    assert check("static_equilibrium_1mass", static_equilibrium_1mass).message == (
        "Not done yet: replace the `...` with your expression for x_rest.")


def endless(t, z, g, L, b, m):
    while True:
        z = z + 1


def endless_one_line(t, z, g, L, b, m):
    while True: pass  # noqa: E701  (no line events in CPython 3.11: the watchdog stops it)


def test_endless_loop_is_stopped():
    start = time.perf_counter()
    result = check("pendulum_eom", endless)
    elapsed = time.perf_counter() - start
    assert not result.passed
    assert "did not finish within 2 s" in result.message
    assert elapsed < 10  # a safety check, not a benchmark (the limit is 2 s)


def test_endless_loop_that_the_tracer_cannot_see(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    start = time.perf_counter()
    result = check("pendulum_eom", endless_one_line)
    assert "did not finish" in result.message
    assert time.perf_counter() - start < 10
    assert check("pendulum_eom", pendulum_ok).passed  # and the next check works normally


def test_endless_loop_catching_exceptions(monkeypatch):
    def stubborn(t, z, g, L, b, m):
        while True:
            try:
                z = z + 1
            except Exception:
                pass

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    assert "did not finish" in check("pendulum_eom", stubborn).message


def test_slow_function(monkeypatch):
    def slow(t, z, g, L, b, m):
        time.sleep(0.02)
        return pendulum_ok(t, z, g, L, b, m)

    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    assert "too slow" in check("pendulum_eom", slow).message


def test_trace_function_is_restored(monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)

    def my_tracer(frame, event, arg):
        return None

    before = sys.gettrace()
    sys.settrace(my_tracer)
    try:
        for function in (pendulum_ok, endless, endless_one_line, pendulum_cos, None,
                         quarter2_handout_typo):
            check("pendulum_eom", function)
            assert sys.gettrace() is my_tracer
    finally:
        sys.settrace(before)


def test_wrong_signature():
    def too_few(t, z, g, L, b):
        return [z[1], 0.0]

    def solver_style(t, z):
        return [z[1], 0.0]

    message = check("pendulum_eom", too_few).message
    assert "must take 6 inputs" in message
    assert "(t, z, g, L, b, m)" in message
    assert "Yours takes 5: (t, z, g, L, b)" in message
    assert "Yours takes 2" in check("pendulum_eom", solver_style).message


def test_inputs_in_the_wrong_order():
    def ms_before_mu(t, z, g, ms, mu, K, kt, c):
        return quarter2_ok(t, z, g, mu, ms, K, kt, c)

    message = check("quarter_2mass_eom", ms_before_mu).message
    assert "different order" in message
    assert "mu before" in message


def test_not_callable():
    assert "without quotes" in check("pendulum_eom", "pendulum_eom").message
    assert "without brackets" in check("pendulum_eom", np.array([2.0, -9.6])).message
    assert "None" in check("pendulum_eom", None).message
    assert not check("slip_ratio", 0.5).passed


def test_exceptions_of_every_kind_are_caught():
    def exits(t, z, g, L, b, m):
        sys.exit(1)

    def raises_value_error(t, z, g, L, b, m):
        raise ValueError("oops")

    def recursive(t, z, g, L, b, m):
        return recursive(t, z, g, L, b, m)

    assert "exit()" in check("pendulum_eom", exits).message
    assert "ValueError" in check("pendulum_eom", raises_value_error).message
    assert "RecursionError" in check("pendulum_eom", recursive).message


def test_prints_are_hidden(capsys):
    def chatty(t, z, g, L, b, m):
        print("debug", z)
        return pendulum_ok(t, z, g, L, b, m)

    assert check("pendulum_eom", chatty).passed
    assert capsys.readouterr().out == ""


def test_a_function_that_changes_its_input_does_not_spoil_the_check():
    def changes_z(t, z, g, L, b, m):
        result = pendulum_ok(t, z, g, L, b, m)
        z[0] = 1e6
        return result

    assert check("pendulum_eom", changes_z).passed
    assert check("pendulum_eom", pendulum_ok).passed


def test_check_with_its_inputs_the_wrong_way_round():
    result = check(pendulum_ok, "pendulum_eom")
    assert not result.passed
    assert 'check("pendulum_eom", pendulum_eom)' in result.message


def test_unknown_exercise():
    with pytest.raises(ValueError, match="pendulum_eom, quarter_1mass_eom, "):
        check("pendulum", pendulum_ok)
    with pytest.raises(ValueError, match="Did you mean 'slip_ratio'"):
        reference("slipratio")


# --------------------------------------------------------------------------------------
# CheckResult, reference, use_or_reference
# --------------------------------------------------------------------------------------


def test_check_result_displays():
    good = check("pendulum_eom", pendulum_ok)
    bad = check("pendulum_eom", pendulum_cos)
    assert isinstance(good, CheckResult)
    assert "✓" in good._repr_html_() and "#e8f5e9" in good._repr_html_()
    assert "✗" in bad._repr_html_() and "#ffebee" in bad._repr_html_()
    assert repr(bad) == str(bad) == f"✗ {bad.message}"
    with pytest.raises(AttributeError):
        good.passed = False  # frozen


def test_check_result_html_is_escaped():
    def tag(t, z, g, L, b, m):
        return "<b>zdot</b>"

    shown = check("pendulum_eom", tag)._repr_html_()
    assert "&lt;b&gt;" in shown
    assert "<b>" not in shown


def test_reference_functions():
    assert reference("pendulum_eom") is vdlab.pendulum_eom
    assert reference("quarter_2mass_eom") is vdlab.quarter_2mass_eom
    assert reference("handout_stop") is vdlab.handout_stop
    for name in EXERCISES:
        assert check(name, reference(name)).passed


def test_use_or_reference_falls_back_and_says_so(capsys):
    function = use_or_reference("quarter_1mass_eom", quarter1_damping_sign)
    line = capsys.readouterr().out
    assert function is vdlab.quarter_1mass_eom
    assert line.startswith("⚠ Using vdlab's reference quarter_1mass_eom")
    assert "does not pass the check" in line
    assert "damping term has the wrong sign" in line
    assert "NOT from your own code" in line
    assert line.count("\n") == 1


def test_use_or_reference_shortens_several_problems_to_one_line(capsys):
    use_or_reference("quarter_2mass_eom", quarter2_body_and_wheel)
    line = capsys.readouterr().out
    assert line.count("\n") == 1
    assert "Gravity is missing from the body's acceleration" in line
    assert "(And 1 more problem: check() shows all.)" in line


def test_use_or_reference_for_an_unfinished_function(capsys):
    def unfinished(t, z, g, m, K, c):
        return [z[1], ...]

    assert use_or_reference("quarter_1mass_eom", unfinished) is vdlab.quarter_1mass_eom
    assert "is not finished yet" in capsys.readouterr().out


def test_use_or_reference_never_raises(capsys, monkeypatch):
    monkeypatch.setattr(exercises, "TIME_LIMIT", 0.3)
    for bad in (None, "quarter_1mass_eom", endless, quarter2_handout_typo):
        assert use_or_reference("quarter_1mass_eom", bad) is vdlab.quarter_1mass_eom
    assert capsys.readouterr().out.count("⚠") == 4


def test_use_or_reference_returns_your_own_function(capsys):
    assert use_or_reference("quarter_1mass_eom", quarter1_ok) is quarter1_ok
    assert capsys.readouterr().out == "Using your quarter_1mass_eom.\n"


def test_use_or_reference_flattens_a_column_result_for_the_solver(capsys):
    def as_column(t, z, g, m, K, c):
        return np.array([quarter1_ok(t, z, g, m, K, c)]).T

    function = use_or_reference("quarter_1mass_eom", as_column)
    assert "Using your quarter_1mass_eom" in capsys.readouterr().out
    sol = vdlab.ode45(lambda t, z: function(t, z, 9.8, 440, 22000, 2800), [0, 1], [0, 0])
    assert sol.Z.shape[1] == 2
