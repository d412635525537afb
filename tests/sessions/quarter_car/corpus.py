"""Session 2's wrong-answer corpus: the quarter car, one and two masses, the rest position."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.sessions.quarter_car import quarter_car, roads

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
KEY_ANSWERS = "{'xs_end': float(xs[-1]), 'xu_end': float(xu[-1])}"


def check_key_answers(answers: dict) -> None:
    p, step = quarter_car.PARAMETERS_2MASS.defaults(), roads.PARAMETERS["height"].default
    # At rest on top of the step (by hand): xu = h - (ms + mu) g / kt, xs = xu - ms g / K.
    xu_rest = step - (p["ms"] + p["mu"]) * p["g"] / p["kt"]
    assert answers["xu_end"] == pytest.approx(xu_rest, abs=2e-3)
    assert answers["xs_end"] == pytest.approx(xu_rest - p["ms"] * p["g"] / p["K"], abs=5e-3)


# --------------------------------------------------------------------------------------
# The right values of the session's numeric answers, from outside vdlab's answers
# (tests/test_check_answer.py checks every registered answer against them)
# --------------------------------------------------------------------------------------
def _rest_2mass():
    g, mu, ms, K, kt = (quarter_car.PARAMETERS_2MASS[p].default
                        for p in ("g", "mu", "ms", "K", "kt"))
    xu = -(ms + mu) * g / kt  # the tyre carries both masses
    return xu - ms * g / K, xu  # the suspension carries the body


def _swap():
    """Task 2.3 swapped: one mass on the step (ydot = 0), two masses on the sine, at 10 s."""
    g1, m, K, c = (quarter_car.PARAMETERS_1MASS[p].default for p in ("g", "m", "K", "c"))
    g2, mu, ms, kt = (quarter_car.PARAMETERS_2MASS[p].default for p in ("g", "mu", "ms", "kt"))
    h = roads.PARAMETERS["height"].default
    tight = {"method": "DOP853", "rtol": 1e-11, "atol": 1e-12}

    def one(y):
        return lambda t, z: [z[1], -g1 - K / m * (z[0] - y) - c / m * z[1]]

    before = solve_ivp(one(0.0), [0, 2], [0, 0], **tight)
    after = solve_ivp(one(h), [2, 10], before.y[:, -1], **tight)

    def two(t, z):
        y = 0.1 * math.sin(math.pi * t)
        s = K * (z[0] - z[2]) + c * (z[1] - z[3])
        return [z[1], -g2 - s / ms, z[3], -g2 - kt / mu * (z[2] - y) + s / mu]

    sine = solve_ivp(two, [0, 10], [0, 0, 0, 0], **tight)
    return after.y[0, -1], sine.y[0, -1]


def _natural_frequencies():
    """|λ|/2π of M ẍ + C ẋ + K x = 0 for [xs, xu], written out again."""
    mu, ms, K, kt, c = (quarter_car.PARAMETERS_2MASS[p].default
                        for p in ("mu", "ms", "K", "kt", "c"))
    M = np.diag([ms, mu])
    Kmat = np.array([[K, -K], [-K, K + kt]])
    Cmat = np.array([[c, -c], [-c, c]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(M, Kmat), -np.linalg.solve(M, Cmat)]])
    f = np.sort(np.unique(np.round(np.abs(np.linalg.eigvals(A)) / (2 * np.pi), 9)))
    return tuple(f)


INDEPENDENT = {  # answer name -> the right values
    "rest_1mass": lambda: (-quarter_car.PARAMETERS_1MASS["m"].default
                           * quarter_car.PARAMETERS_1MASS["g"].default
                           / quarter_car.PARAMETERS_1MASS["K"].default,),
    "rest_2mass": _rest_2mass,
    "task2.3_swap": _swap,
    "natural_frequencies_2mass": _natural_frequencies,
}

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


HANDOUT_1MASS = quarter_car.PARAMETERS_1MASS.defaults()  # the numbers a student types in


def quarter1_handout_numbers(t, z, g, m, K, c):  # 22000/440 typed in for K/m
    y, ydot = _road1(t)
    K_over_m = HANDOUT_1MASS["K"] / HANDOUT_1MASS["m"]
    return [z[1], -g - K_over_m * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_weight_not_divided(t, z, g, m, K, c):
    y, ydot = _road1(t)
    return [z[1], -m * g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_writes_into_z(t, z, g, m, K, c):  # MATLAB's zdot = z, harmless there
    y, ydot = _road1(t)
    zdot = z
    zdot[0] = z[1]
    zdot[1] = -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)
    return zdot


QUARTER1_WRONG = [
    (quarter1_damping_sign, "damping term (the one with c) has the wrong sign"),
    (quarter1_no_gravity, "gravity is missing"),
    (quarter1_plus_g, "gravity has the wrong sign"),
    (quarter1_damper_uses_y, "The damper uses the road height y"),
    (quarter1_spring_uses_ydot, "The spring uses the road's velocity ydot"),
    (quarter1_y_ydot_swapped, "y and ydot are swapped"),
    (quarter1_no_road, "The road is missing"),
    (quarter1_K_not_over_m, "should scale like 1/m, but yours does not change with m: it is "
                            "not divided by m"),
    (quarter1_K_over_c, "spring term (the one with K) should scale like 1/m, but yours scales like "
                       "1/c: it is divided by c where m belongs"),
    (quarter1_spring_sign, "spring term (the one with K) has the wrong sign"),
    (quarter1_mg, "m·g"),
    (quarter1_no_brackets, "Brackets are missing"),
    (quarter1_ydot_without_pi, "not the time derivative of the road height"),
    (quarter1_z1dot_is_z1, "z1dot is wrong"),
    (quarter1_plus_g_and_damper_uses_y, "gravity has the wrong sign"),
    (quarter1_plus_g_and_damper_uses_y, "The damper uses the road height y"),
    (quarter1_handout_numbers, "use the function's inputs m and K instead of fixed numbers"),
    (quarter1_weight_not_divided, "gravity should not change with m, but yours scales like m: it "
                                  "has an extra factor m. The weight m·g is a force"),
    (quarter1_writes_into_z, "Your function wrote into its input z"),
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
    (rest_centimetres, "100 times the right size: centimetres instead of metres?"),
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


def quarter2_only_tyre_over_ms(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z4dot = -g - (kt / ms) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], _body2(z, g, ms, K, c), z[3], z4dot]


def quarter2_body_over_mu(t, z, g, mu, ms, K, kt, c):
    y = _road2(t)
    z2dot = -g - (K / mu) * (z[0] - z[2]) - (c / mu) * (z[1] - z[3])
    z4dot = -g - (kt / mu) * (z[2] - y) + (K / mu) * (z[0] - z[2]) + (c / mu) * (z[1] - z[3])
    return [z[1], z2dot, z[3], z4dot]


def quarter2_fixed_g(t, z, g, mu, ms, K, kt, c):  # the handout's 9.81 typed in
    return quarter2_ok(t, z, 9.81, mu, ms, K, kt, c)


def quarter2_wheel_extra_term(t, z, g, mu, ms, K, kt, c):  # a term from nowhere
    zdot = quarter2_ok(t, z, g, mu, ms, K, kt, c)
    zdot[3] += 0.5 * z[3]
    return zdot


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
    (quarter2_only_tyre_over_ms, "z4dot (the wheel's acceleration): the tyre term (the one with "
                                 "kt) should scale like 1/mu, but yours scales like 1/ms: it "
                                 "is divided by ms where mu belongs"),
    (quarter2_body_over_mu, "z2dot (the body's acceleration): each of the suspension spring "
                            "term (the one with K) and the damping term (the one with c) is "
                            "wrong in the same way: it is divided by mu where ms belongs"),
    (quarter2_fixed_g, "use the function's input g instead of fixed numbers"),
    (quarter2_wheel_extra_term, "Your body and wheel equations break a balance"),
    (quarter2_wheel_extra_term, "z4dot (the wheel's acceleration) is wrong. It reacts wrongly "
                                "to the wheel's velocity (z4)"),
]



CORPUS = {
    "quarter_1mass_eom": ([quarter1_ok, quarter1_ok_forces], QUARTER1_WRONG),
    "static_equilibrium_1mass": ([rest_ok, rest_ok_balance], REST_WRONG),
    "quarter_2mass_eom": ([quarter2_ok, quarter2_ok_strict_step], QUARTER2_WRONG),
}


# --------------------------------------------------------------------------------------
# Verdicts the student did not earn (issue 19): Exercise 2.3's road input, 180 for π
# --------------------------------------------------------------------------------------


def road_sine(t):  # the notebook's roads of Task 2.3
    return 0.1 * np.sin(np.pi * t), 0.1 * np.pi * np.cos(np.pi * t)


def road_step(t):
    return (0.15 if t > 2 else 0.0), 0.0


def quarter1_ok_road(t, z, g, m, K, c, road=road_sine):
    y, ydot = road(t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_road_ignored(t, z, g, m, K, c, road=road_sine):  # 2.1's sine lines pasted in
    y, ydot = road(t)
    y = 0.1 * np.sin(np.pi * t)
    ydot = 0.1 * np.pi * np.cos(np.pi * t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_road_ydot_ignored(t, z, g, m, K, c, road=road_sine):
    y, _ = road(t)
    ydot = 0.1 * np.pi * np.cos(np.pi * t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter_1mass_eom_road(t, z, g, m, K, c):  # Exercise 2.3 without the road input
    y, ydot = road_sine(t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_road_180(t, z, g, m, K, c):  # 180 typed for π
    y = 0.1 * np.sin(180 * t)
    ydot = 0.1 * 180 * np.cos(180 * t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * (z[1] - ydot)]


def quarter1_wraps_vdlab(t, z, g, m, K, c):
    from vdlab import quarter_1mass_eom as eom
    return eom(t, z, g, m, K, c)


def quarter2_ok_road(t, z, g, mu, ms, K, kt, c, road=road_step):
    y, _ydot = road(t)
    suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
    return [z[1], -g - suspension / ms, z[3], -g + (suspension - kt * (z[2] - y)) / mu]


def quarter2_road_ignored(t, z, g, mu, ms, K, kt, c, road=road_step):
    y = 0.15 if t > 2 else 0.0
    suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
    return [z[1], -g - suspension / ms, z[3], -g + (suspension - kt * (z[2] - y)) / mu]


def quarter_2mass_eom_road(t, z, g, mu, ms, K, kt, c):
    y = 0.15 if t > 2 else 0.0
    suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
    return [z[1], -g - suspension / ms, z[3], -g + (suspension - kt * (z[2] - y)) / mu]


CORPUS["quarter_1mass_eom"][0].append(quarter1_ok_road)
CORPUS["quarter_2mass_eom"][0].append(quarter2_ok_road)
QUARTER1_WRONG += [
    (quarter1_road_ignored, "Your function ignores its road input: on the step road"),
    (quarter1_road_ydot_ignored, "ignores the road's velocity ydot that road(t) gives it"),
    (quarter_1mass_eom_road, "Your quarter_1mass_eom_road has no road input"),
    (quarter1_road_180, "The road uses 180 where π belongs"),
    (quarter1_wraps_vdlab, "Your function calls vdlab's own quarter_1mass_eom"),
]
QUARTER2_WRONG += [
    (quarter2_road_ignored, "Your function ignores its road input: on the sine road"),
    (quarter_2mass_eom_road, "Your quarter_2mass_eom_road has no road input"),
]
