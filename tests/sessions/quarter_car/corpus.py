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


def _half_cosine_step(t, rise):
    """The 0.15 m step at 2 s rising along a half-cosine over ``rise`` s: y, ydot."""
    h, t0 = roads.PARAMETERS["height"].default, roads.PARAMETERS["t_step"].default
    if t <= t0:
        return 0.0, 0.0
    if t >= t0 + rise:
        return h, 0.0
    w = math.pi / rise
    return h / 2 * (1 - math.cos(w * (t - t0))), h / 2 * w * math.sin(w * (t - t0))


def _swap():
    """Task 2.3: the one-mass body's peak acceleration on the 10 ms step, the two-mass body on
    the sine at 10 s, both from z0 = 0. SciPy in stretches (before, across, after the ramp),
    the ramp sampled every 10 us, and the acceleration from the equation written out again."""
    g1, m, K, c = (quarter_car.PARAMETERS_1MASS[p].default for p in ("g", "m", "K", "c"))
    g2, mu, ms, kt = (quarter_car.PARAMETERS_2MASS[p].default for p in ("g", "mu", "ms", "kt"))
    tight = {"method": "DOP853", "rtol": 1e-11, "atol": 1e-12}

    def one(t, z):
        y, ydot = _half_cosine_step(t, 0.01)
        return [z[1], -g1 - K / m * (z[0] - y) - c / m * (z[1] - ydot)]

    z, peak = [0.0, 0.0], -math.inf
    for span, n in (([0, 2], 2), ([2, 2.01], 1001), ([2.01, 10], 80001)):
        times = np.linspace(*span, n)
        part = solve_ivp(one, span, z, t_eval=times, max_step=1e-4 if n == 1001 else 0.01,
                         **tight)
        if span[0] >= 2:
            peak = max(peak, max(one(tk, zk)[1] for tk, zk in zip(part.t, part.y.T, strict=True)))
        z = part.y[:, -1]

    def two(t, z):
        y = 0.1 * math.sin(math.pi * t)
        s = K * (z[0] - z[2]) + c * (z[1] - z[3])
        return [z[1], -g2 - s / ms, z[3], -g2 - kt / mu * (z[2] - y) + s / mu]

    sine = solve_ivp(two, [0, 10], [0, 0, 0, 0], **tight)
    return peak, sine.y[0, -1]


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


# --------------------------------------------------------------------------------------
# Task 2.3's check (issue 29): the one-mass body's peak acceleration on the 10 ms step and
# the two-mass body at 10 s on the sine road, as the notebook's cells compute them: ode45
# with its defaults, the acceleration from the right-hand side at each sample. Each program
# gets the student's one-mass function, the road, and c as the notebook passes them.
# --------------------------------------------------------------------------------------

G1, M1, K1, C1 = (quarter_car.PARAMETERS_1MASS[p].default for p in ("g", "m", "K", "c"))
G2, MU, MS, KT = (quarter_car.PARAMETERS_2MASS[p].default for p in ("g", "mu", "ms", "kt"))


def _xs_end_2():
    from vdlab import ode45, quarter_2mass_eom

    _t, Z = ode45(lambda t, z: quarter_2mass_eom(t, z, G2, MU, MS, K1, KT, C1, road=road_sine),
                  [0, 10], [0, 0, 0, 0])
    return Z[-1, 0]


def _kick_vdlab_ode45(eom, road, c=C1, breakpoints=True):
    """The notebook's solution: ode45 from z0 = 0 with the road's breakpoints, the peak of
    the acceleration after the step."""
    from vdlab import ode45

    rhs = lambda t, z: eom(t, z, G1, M1, K1, c, road)  # noqa: E731
    options = {"breakpoints": getattr(road, "breakpoints", None) or [2.0]} if breakpoints else {}
    t, Z = ode45(rhs, [0, 10], [0, 0], **options)
    a = np.array([rhs(tk, zk)[1] for tk, zk in zip(t, Z, strict=True)])
    return a[t > 2].max(), _xs_end_2()


def _kick_solve_ivp(eom, road):
    """In SciPy's words: solve_ivp with a step limit so the 10 ms ramp is seen, the
    acceleration from the right-hand side at each sample."""
    rhs = lambda t, z: eom(t, z, G1, M1, K1, C1, road)  # noqa: E731
    sol = solve_ivp(rhs, [0, 10], [0, 0], max_step=0.001)
    a = np.array([rhs(tk, zk)[1] for tk, zk in zip(sol.t, sol.y.T, strict=True)])
    return a[sol.t > 2].max(), _xs_end_2()


def _smooth():
    return roads.step_road(rise_time=0.01)


def quarter1_no_damper(t, z, g, m, K, c, road=road_sine):  # c never used
    y, _ydot = road(t)
    return [z[1], -g - (K / m) * (z[0] - y)]


def quarter1_damper_without_ydot(t, z, g, m, K, c, road=road_sine):  # the road's ydot dropped
    y, _ydot = road(t)
    return [z[1], -g - (K / m) * (z[0] - y) - (c / m) * z[1]]


def kick_ok():
    return _kick_vdlab_ode45(quarter1_ok_road, _smooth())


def kick_ok_no_breakpoints():  # ode45 finds the 10 ms ramp by itself
    return _kick_vdlab_ode45(quarter1_ok_road, _smooth(), breakpoints=False)


def kick_ok_solve_ivp():
    return _kick_solve_ivp(quarter1_ok_road, _smooth())


def kick_on_road_step():  # the swap's road_step: ydot = 0, the kick dropped
    return _kick_vdlab_ode45(quarter1_ok_road, road_step)


def kick_on_ideal_step():  # vdlab's ideal step_road(): ydot reported as 0 (it warns)
    return _kick_vdlab_ode45(quarter1_ok_road, roads.step_road())


def kick_damper_without_ydot():
    return _kick_vdlab_ode45(quarter1_damper_without_ydot, _smooth())


def kick_c_blind():  # the damper left out of the function
    return _kick_vdlab_ode45(quarter1_no_damper, _smooth())


def kick_road_blind():  # 2.1's sine lines pasted into the function: the road input ignored
    return _kick_vdlab_ode45(quarter1_road_ignored, _smooth())


def kick_rise_100_ms():  # rise_time=0.1: 10 ms read as 0.1 s
    return _kick_vdlab_ode45(quarter1_ok_road, roads.step_road(rise_time=0.1))


def kick_rise_1_ms():
    return _kick_vdlab_ode45(quarter1_ok_road, roads.step_road(rise_time=0.001))


def kick_in_g():
    a, xs = kick_ok()
    return a / G1, xs


def kick_at_end():  # the old question's answer: the body's position at 10 s
    from vdlab import ode45

    _t, Z = ode45(lambda t, z: quarter1_ok_road(t, z, G1, M1, K1, C1, _smooth()), [0, 10],
                  [0, 0], breakpoints=_smooth().breakpoints)
    return Z[-1, 0], _xs_end_2()


SWAP_RIGHT = [kick_ok, kick_ok_no_breakpoints, kick_ok_solve_ivp]
SWAP_WRONG = [
    (kick_on_road_step, "is the peak on a step whose ydot is 0"),
    (kick_on_ideal_step, "is the peak on a step whose ydot is 0"),
    (kick_damper_without_ydot, "with the road's velocity ydot left out of the damper"),
    (kick_c_blind, "is the peak without the damper (c = 0"),
    (kick_road_blind, "is the peak on the sine road"),
    (kick_rise_100_ms, "rises over 0.1 s = 100 ms"),
    (kick_rise_1_ms, "rises over 1 ms"),
    (kick_in_g, "is it in g?"),
    (kick_at_end, "is where the one-mass body rests after the step"),
]
