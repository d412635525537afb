"""Session 2's wrong-answer corpus: the quarter car, one and two masses, the rest position."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.sessions.quarter_car import quarter_car, roads

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
KEY_ANSWERS = ("{'student': Z2 is Ellipsis, 'xs_end': None if Z2 is Ellipsis else "
               "float(Z2[-1, 0]), 'xu_end': None if Z2 is Ellipsis else float(Z2[-1, 2])}")


def check_key_answers(answers: dict) -> None:
    if answers["student"]:  # the student copy: Task 2.2's program is not written, the rest ran
        assert answers["xs_end"] is None and answers["xu_end"] is None
        return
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



# --------------------------------------------------------------------------------------
# Going further G1 and G2 (bonus): the modes and the frequency response from A and B
# --------------------------------------------------------------------------------------


def state_matrices_ok(mu, ms, K, kt, c):  # the notebook's Exercise G0
    A = np.array([[0, 1, 0, 0], [-K / ms, -c / ms, K / ms, c / ms], [0, 0, 0, 1],
                  [K / mu, c / mu, -(K + kt) / mu, -c / mu]], dtype=float)
    B = np.array([[0, 0], [0, 0], [0, 0], [kt / mu, 0]], dtype=float)
    return A, B


def _second_order(mu, ms, K, kt, c):
    """M, C, Kmat of M x'' + C x' + Kmat x = [0, kt y] for x = [xs, xu]: another route."""
    M = np.diag([ms, mu])
    Cmat = np.array([[c, -c], [-c, c]])
    Kmat = np.array([[K, -K], [-K, K + kt]])
    return M, Cmat, Kmat


def _modes(lam):
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    return [*(np.abs(lam) / (2 * np.pi)), *(-lam.real / np.abs(lam))]


def modes_ok(mu, ms, K, kt, c):
    A, _B = state_matrices_ok(mu, ms, K, kt, c)
    return _modes(np.linalg.eigvals(A))


def modes_ok_eig_loop(mu, ms, K, kt, c):  # MATLAB-like: [V, D] = eig(A), a loop over D
    A, _B = state_matrices_ok(mu, ms, K, kt, c)
    values, _vectors = np.linalg.eig(A)
    f, zeta = [], []
    for lam in sorted(values, key=abs):
        if lam.imag > 0:
            f.append(abs(lam) / (2 * math.pi))
            zeta.append(-lam.real / abs(lam))
    return [f[0], f[1], zeta[0], zeta[1]]


def modes_ok_second_order(mu, ms, K, kt, c):  # A from M, C, K (a block matrix)
    M, Cmat, Kmat = _second_order(mu, ms, K, kt, c)
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(M, Kmat), -np.linalg.solve(M, Cmat)]])
    return _modes(np.linalg.eigvals(A))


def modes_rad_per_s(mu, ms, K, kt, c):
    f_body, f_wheel, z_body, z_wheel = modes_ok(mu, ms, K, kt, c)
    return [2 * np.pi * f_body, 2 * np.pi * f_wheel, z_body, z_wheel]


def modes_damped_frequency(mu, ms, K, kt, c):
    lam = np.linalg.eigvals(state_matrices_ok(mu, ms, K, kt, c)[0])
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    return [*(lam.imag / (2 * np.pi)), *(-lam.real / np.abs(lam))]


def modes_no_damping(mu, ms, K, kt, c):  # c left out of A
    return modes_ok(mu, ms, K, kt, 0.0)


def modes_not_paired(mu, ms, K, kt, c):  # the first two eigenvalues, as numpy gives them
    lam = np.linalg.eigvals(state_matrices_ok(mu, ms, K, kt, c)[0])[:2]
    return [*(np.abs(lam) / (2 * np.pi)), *(-lam.real / np.abs(lam))]


def modes_zeta_sign(mu, ms, K, kt, c):
    f_body, f_wheel, z_body, z_wheel = modes_ok(mu, ms, K, kt, c)
    return [f_body, f_wheel, -z_body, -z_wheel]


def modes_wheel_first(mu, ms, K, kt, c):
    f_body, f_wheel, z_body, z_wheel = modes_ok(mu, ms, K, kt, c)
    return [f_wheel, f_body, z_wheel, z_body]


def modes_handout_numbers(mu, ms, K, kt, c):  # the notebook's globals, not the inputs
    return modes_ok(40.0, 400.0, 22000.0, 190000.0, 2800.0)


def modes_over_pi(mu, ms, K, kt, c):  # f = |λ| / π
    f_body, f_wheel, z_body, z_wheel = modes_ok(mu, ms, K, kt, c)
    return [2 * f_body, 2 * f_wheel, z_body, z_wheel]


def modes_two_arrays(mu, ms, K, kt, c):  # (f_n, zeta) as two arrays
    f_body, f_wheel, z_body, z_wheel = modes_ok(mu, ms, K, kt, c)
    return np.array([f_body, f_wheel]), np.array([z_body, z_wheel])


def modes_period(mu, ms, K, kt, c):  # 2π/|λ|: the period, not the frequency
    lam = np.linalg.eigvals(state_matrices_ok(mu, ms, K, kt, c)[0])
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    return [*(2 * np.pi / np.abs(lam)), *(-lam.real / np.abs(lam))]


def _amplitudes(f, mu, ms, K, kt, c, *, omega=None, transpose=False, solve=np.linalg.solve,
                every_entry=False, take=(0, 2), part=np.abs, matrices=state_matrices_ok):
    A, B = matrices(mu, ms, K, kt, c)
    w = 2 * np.pi * f if omega is None else omega
    A = A.T if transpose else A
    M = 1j * w - A if every_entry else 1j * w * np.eye(4) - A
    Z = solve(M, B @ np.array([1.0, 1j * w]))
    return [part(Z[k]) for k in take]


def response_ok(f, mu, ms, K, kt, c):
    return _amplitudes(f, mu, ms, K, kt, c)


def response_ok_inverse(f, mu, ms, K, kt, c):  # inv works too (solve is better)
    return _amplitudes(f, mu, ms, K, kt, c, solve=lambda M, b: np.linalg.inv(M) @ b)


def response_ok_second_order(f, mu, ms, K, kt, c):  # (Kmat - ω² M + jω C) X = [0, kt]
    M, Cmat, Kmat = _second_order(mu, ms, K, kt, c)
    w = 2 * math.pi * f
    X = np.linalg.solve(Kmat - w**2 * M + 1j * w * Cmat, np.array([0.0, kt]))
    return [abs(X[0]), abs(X[1])]


def response_hz(f, mu, ms, K, kt, c):
    return _amplitudes(f, mu, ms, K, kt, c, omega=f)


def response_transposed(f, mu, ms, K, kt, c):
    return _amplitudes(f, mu, ms, K, kt, c, transpose=True)


def response_every_entry(f, mu, ms, K, kt, c):  # 1j*w - A: jω added to every entry
    return _amplitudes(f, mu, ms, K, kt, c, every_entry=True)


def response_no_damping(f, mu, ms, K, kt, c):
    return _amplitudes(f, mu, ms, K, kt, 0.0)


def response_velocities(f, mu, ms, K, kt, c):  # MATLAB's Z(1), Z(3) read as Z[1], Z[3]
    return _amplitudes(f, mu, ms, K, kt, c, take=(1, 3))


def response_real_part(f, mu, ms, K, kt, c):
    return _amplitudes(f, mu, ms, K, kt, c, part=np.real)


def response_handout_numbers(f, mu, ms, K, kt, c):
    return _amplitudes(f, 40.0, 400.0, 22000.0, 190000.0, 2800.0)


def response_tyre_on_body(f, mu, ms, K, kt, c):  # B's kt/mu in the body's row
    def matrices(mu, ms, K, kt, c):
        A, B = state_matrices_ok(mu, ms, K, kt, c)
        return A, B[[0, 3, 2, 1]]
    return _amplitudes(f, mu, ms, K, kt, c, matrices=matrices)


def response_complex(f, mu, ms, K, kt, c):  # the complex amplitudes, abs() forgotten
    return _amplitudes(f, mu, ms, K, kt, c, part=lambda z: z)


def response_relative(f, mu, ms, K, kt, c):  # |xs - y| for the body: the travel to the road
    body, wheel = _amplitudes(f, mu, ms, K, kt, c, part=lambda z: z)
    return [abs(body - 1), abs(wheel)]


MODES_WRONG = [
    (modes_rad_per_s, "The frequencies are in rad/s"),
    (modes_damped_frequency, "The frequencies are the damped ones"),
    (modes_no_damping, "The damping is missing from A"),
    (modes_not_paired, "one pair per mode"),
    (modes_zeta_sign, "The damping ratios have the wrong sign"),
    (modes_wheel_first, "wrong order"),
    (modes_handout_numbers, "numbers typed in"),
    (modes_over_pi, "The frequencies are twice too large"),
    (modes_period, "These are the periods 2π / |λ|"),
    (modes_two_arrays, "not a single number but 2 numbers"),
]
RESPONSE_WRONG = [
    (response_hz, "ω is the frequency in Hz"),
    (response_transposed, "A is transposed"),
    (response_every_entry, "jω is added to every entry of A"),
    (response_no_damping, "The damping is missing from A"),
    (response_velocities, "These are the velocities"),
    (response_real_part, "real part of the complex amplitude"),
    (response_handout_numbers, "instead of fixed numbers"),
    (response_tyre_on_body, "The tyre's input is in the body's row of B"),
    (response_relative, "body (the body's amplitude per metre of road, |xs/y|) is wrong"),
    (response_complex, "complex numbers"),
]


CORPUS = {
    "quarter_1mass_eom": ([quarter1_ok, quarter1_ok_forces], QUARTER1_WRONG),
    "static_equilibrium_1mass": ([rest_ok, rest_ok_balance], REST_WRONG),
    "quarter_2mass_eom": ([quarter2_ok, quarter2_ok_strict_step], QUARTER2_WRONG),
    "natural_frequencies_2mass": ([modes_ok, modes_ok_eig_loop, modes_ok_second_order],
                                  MODES_WRONG),
    "frequency_response": ([response_ok, response_ok_inverse, response_ok_second_order],
                           RESPONSE_WRONG),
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


KICK_TIMES = np.linspace(0, 10, 20001)  # the notebook's tspan_kick, every 0.5 ms


def _kick_vdlab_ode45(eom, road, c=C1, breakpoints=True):
    """The notebook's solution: ode45 from z0 = 0 on tspan_kick with the road's breakpoints,
    the peak of the acceleration after the step."""
    from vdlab import ode45

    rhs = lambda t, z: eom(t, z, G1, M1, K1, c, road)  # noqa: E731
    options = {"breakpoints": getattr(road, "breakpoints", None) or [2.0]} if breakpoints else {}
    t, Z = ode45(rhs, KICK_TIMES, [0, 0], **options)
    a = np.array([rhs(tk, zk)[1] for tk, zk in zip(t, Z, strict=True)])
    return a[t > 2].max(), _xs_end_2()


def _kick_solve_ivp(eom, road):
    """In SciPy's words: solve_ivp with a step limit so the 10 ms ramp is seen, the
    acceleration from the right-hand side at each sample of tspan_kick (t_eval)."""
    rhs = lambda t, z: eom(t, z, G1, M1, K1, C1, road)  # noqa: E731
    sol = solve_ivp(rhs, [0, 10], [0, 0], max_step=0.001, t_eval=KICK_TIMES)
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
    (kick_in_g, "is in g: the answer is in m/s²"),
    (kick_at_end, "is where the one-mass body rests after the step"),
]


# --------------------------------------------------------------------------------------
# Programs the student writes (tests/test_program_check.py): Task 2.1's and 2.2's solve
# and plot, Task 2.3's swapped roads. The runs use the corpus's own right functions.
# --------------------------------------------------------------------------------------

# (G1, M1, K1, C1 and G2, MU, MS, KT as above: the tables' values, as the notebook reads
# them; a student with numbers of their own runs these programs with theirs.)


def _ode45(f, tspan=(0.0, 10.0), start=None, states=2, **options):
    from vdlab import ode45

    return ode45(f, list(tspan), [0.0] * states if start is None else start, **options)


def _one(eom=quarter1_ok, g=G1, m=M1, K=K1, c=C1, **run):
    return _ode45(lambda t, z: eom(t, z, g, m, K, c), **run)


def _two(eom=quarter2_ok, g=G2, mu=MU, ms=MS, K=K1, kt=KT, c=C1, **run):
    run.setdefault("breakpoints", [2.0])
    return _ode45(lambda t, z: eom(t, z, g, mu, ms, K, kt, c), states=4, **run)


def _sine_y(t):
    return 0.1 * np.sin(np.pi * np.asarray(t))


def _step_y(t):
    return np.where(np.asarray(t) <= 2, 0.0, 0.15)


def _figure(t, curves, ylabel="displacement (m)", xlabel="time (s)", legend=True):
    """One axes: curves [(values, legend entry)], labels, a legend."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    for values, entry in curves:
        ax.plot(t, values, label=entry)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend()
    return fig


def _fig21(t, Z, **options):
    return _figure(t, [(Z[:, 0], "x (body)"), (_sine_y(t), "y (road)")], **options)


def _fig22(t, Z, **options):
    return _figure(t, [(Z[:, 0], "xs (body)"), (Z[:, 2], "xu (wheel)"),
                       (_step_y(t), "y (road)")], **options)


def program21_matlab_like():  # figure; plot(t, x, t, y); legend('x', 'y')
    import matplotlib.pyplot as plt

    t1, Z1 = _one()
    fig1 = plt.figure()
    plt.plot(t1, Z1[:, 0], t1, 0.1 * np.sin(np.pi * t1))
    plt.legend(["x", "y"])
    plt.xlabel("Time [sec]")
    plt.ylabel("Displacement [m]")
    return t1, Z1, fig1


def program21_solve_ivp():  # solve_ivp with t_eval, sol.y.T
    sol = solve_ivp(lambda t, z: quarter1_ok(t, z, G1, M1, K1, C1), (0, 10), [0, 0],
                    t_eval=np.linspace(0, 10, 501))
    return sol.t, sol.y.T, _fig21(sol.t, sol.y.T)


def program21_millimetres_in_two_panels():
    import matplotlib.pyplot as plt

    t1, Z1 = _one()
    fig1, (ax1, ax2) = plt.subplots(2, 1, sharex=True)
    ax1.plot(t1, Z1[:, 0] * 1000)
    ax1.set_ylabel("body x (mm)")
    ax2.plot(t1, [road_sine(ti)[0] * 1000 for ti in t1])
    ax2.set_ylabel("road y (mm)")
    ax2.set_xlabel("t (s)")
    return t1, Z1, fig1


def program21_wrong_column():  # Z1[:, 1] for x: MATLAB's Z(:,1) read one to the right
    t1, Z1 = _one()
    return t1, Z1, _figure(t1, [(Z1[:, 1], "x (body)"), (_sine_y(t1), "y (road)")],
                           ylabel="x (m), y (m)")


def program21_z0_at_rest():  # the erratum's start, where the task asks for z0 = 0
    t1, Z1 = _one(start=[-M1 * G1 / K1, 0.0])
    return t1, Z1, _fig21(t1, Z1)


def program21_plot_Z():
    import matplotlib.pyplot as plt

    t1, Z1 = _one()
    fig1 = plt.figure()
    plt.plot(Z1)
    plt.plot(t1, _sine_y(t1))
    plt.legend(["x", "xdot", "y"])
    plt.xlabel("t (s)")
    plt.ylabel("m")
    return t1, Z1, fig1


def program21_no_legend():
    t1, Z1 = _one()
    return t1, Z1, _fig21(t1, Z1, legend=False)


def program21_no_unit():
    t1, Z1 = _one()
    return t1, Z1, _fig21(t1, Z1, ylabel="displacement")


def program21_no_time_label():
    t1, Z1 = _one()
    return t1, Z1, _fig21(t1, Z1, xlabel="")


def program21_tspan():
    t1, Z1 = _one(tspan=(0, 5))
    return t1, Z1, _fig21(t1, Z1)


def program21_against_index():
    import matplotlib.pyplot as plt

    t1, Z1 = _one()
    fig1 = plt.figure()
    plt.plot(Z1[:, 0], label="x")
    plt.plot(t1, _sine_y(t1), label="y")
    plt.legend()
    plt.xlabel("t (s)")
    plt.ylabel("height (m)")
    return t1, Z1, fig1


def program21_m_and_K_swapped():  # eom(t, z, g, K, m, c)
    t1, Z1 = _one(m=K1, K=M1)
    return t1, Z1, _fig21(t1, Z1)


def program21_reference_arrays():  # a run with K = 2200, a figure of the right run
    t1, Z1 = _one(K=2200.0)
    t_r, Z_r = _one()
    return t1, Z1, _fig21(t_r, Z_r)


def program21_no_road():
    t1, Z1 = _one()
    return t1, Z1, _figure(t1, [(Z1[:, 0], "x (body)")])


def program21_road_sin_t():  # sin(t) for sin(pi t)
    t1, Z1 = _one()
    return t1, Z1, _figure(t1, [(Z1[:, 0], "x (body)"), (0.1 * np.sin(t1), "y (road)")])


def program21_mm_labelled_m():
    t1, Z1 = _one()
    return t1, Z1, _figure(t1, [(Z1[:, 0] * 1000, "x (body)"), (_sine_y(t1), "y (road)")])


def program21_output_in_mm():  # Z1 converted before the check
    t1, Z1 = _one()
    Z1 = Z1 * 1000
    return t1, Z1, _figure(t1, [(Z1[:, 0], "x (body)"), (_sine_y(t1) * 1000, "y (road)")],
                           ylabel="displacement (mm)")


def program21_on_the_step():  # Task 2.3's one-mass run handed in for Task 2.1
    t1, Z1 = _one(eom=lambda t, z, g, m, K, c: quarter1_ok_road(t, z, g, m, K, c, road_step),
                  breakpoints=[2.0])
    return t1, Z1, _figure(t1, [(Z1[:, 0], "x (body)"), (_step_y(t1), "y (road)")])


def program22_vdlab_ode45():
    t2, Z2 = _two()
    return t2, Z2, _fig22(t2, Z2)


def program22_solve_ivp():
    sol = solve_ivp(lambda t, z: quarter2_ok(t, z, G2, MU, MS, K1, KT, C1), (0, 10),
                    [0, 0, 0, 0], max_step=0.01)
    return sol.t, sol.y.T, _fig22(sol.t, sol.y.T)


def program22_matlab_for_loop():  # the handout's for-loop for y, plot(t, xs, t, xu, t, y)
    import matplotlib.pyplot as plt

    t2, Z2 = _two()
    y = np.zeros(len(t2))
    for i in range(len(t2)):
        if t2[i] <= 2:
            y[i] = 0
        else:
            y[i] = 0.15
    fig2 = plt.figure()
    plt.plot(t2, Z2[:, 0], t2, Z2[:, 2], t2, y)
    plt.legend(["$x_s$", "$x_u$", "road"])
    plt.xlabel("t (s)")
    plt.ylabel("displacement (m)")
    return t2, Z2, fig2


def program22_matlab_columns():  # xu = Z2[:, 3], MATLAB's Z(:,3) kept as it was
    t2, Z2 = _two()
    return t2, Z2, _figure(t2, [(Z2[:, 0], "xs (body)"), (Z2[:, 3], "xu (wheel)"),
                                (_step_y(t2), "y (road)")], ylabel="m")


def program22_masses_swapped():  # eom(t, z, g, ms, mu, ...): the handout lists mu first
    t2, Z2 = _two(mu=MS, ms=MU)
    return t2, Z2, _fig22(t2, Z2)


def program22_plot_Z():
    import matplotlib.pyplot as plt

    t2, Z2 = _two()
    fig2 = plt.figure()
    plt.plot(Z2)
    plt.legend(["xs", "xsdot", "xu", "xudot"])
    plt.xlabel("t (s)")
    return t2, Z2, fig2


def program22_no_road():
    t2, Z2 = _two()
    return t2, Z2, _figure(t2, [(Z2[:, 0], "xs (body)"), (Z2[:, 2], "xu (wheel)")])


def program22_on_the_sine():  # Task 2.3's two-mass run handed in for Task 2.2
    t2, Z2 = _two(eom=lambda t, z, *p: quarter2_ok_road(t, z, *p, road=road_sine),
                  breakpoints=[])
    return t2, Z2, _figure(t2, [(Z2[:, 0], "xs (body)"), (Z2[:, 2], "xu (wheel)"),
                                (_sine_y(t2), "y (road)")])


def program22_tspan():
    t2, Z2 = _two(tspan=(0, 20))
    return t2, Z2, _fig22(t2, Z2)


def program22_z0_at_rest():
    xu = -(MS + MU) * G2 / KT
    t2, Z2 = _two(start=[xu - MS * G2 / K1, 0.0, xu, 0.0])
    return t2, Z2, _fig22(t2, Z2)


def program22_no_legend():
    t2, Z2 = _two()
    return t2, Z2, _fig22(t2, Z2, legend=False)


def program22_no_unit():
    t2, Z2 = _two()
    return t2, Z2, _figure(t2, [(Z2[:, 0], "xs"), (Z2[:, 2], "xu"), (_step_y(t2), "y")],
                           ylabel="")


def program22_against_index():
    import matplotlib.pyplot as plt

    t2, Z2 = _two()
    fig2, ax = plt.subplots()
    ax.plot(Z2[:, 0], label="xs")
    ax.plot(Z2[:, 2], label="xu")
    ax.plot(_step_y(t2), label="y")
    ax.legend()
    ax.set_ylabel("m")
    return t2, Z2, fig2


def program22_reference_arrays():  # c = 280 in the run, the right run in the figure
    t2, Z2 = _two(c=280.0)
    t_r, Z_r = _two()
    return t2, Z2, _fig22(t_r, Z_r)


def program22_velocity_for_body():  # Z2[:, 1] labelled xs
    t2, Z2 = _two()
    return t2, Z2, _figure(t2, [(Z2[:, 1], "xs (body)"), (Z2[:, 2], "xu (wheel)"),
                                (_step_y(t2), "y (road)")])


def _swap_runs(one_road=road_step, two_road=road_sine):
    t_s1, Z_s1 = _one(eom=lambda t, z, g, m, K, c: quarter1_ok_road(t, z, g, m, K, c, one_road),
                      breakpoints=[2.0])
    t_s2, Z_s2 = _two(eom=lambda t, z, *p: quarter2_ok_road(t, z, *p, road=two_road))
    return t_s1, Z_s1, t_s2, Z_s2


def _swap_figure(t_s1, Z_s1, t_s2, Z_s2, one_road=road_step, two_road=road_sine, wheel=True):
    """The notebook's two panels: one mass on top, two masses below."""
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True)
    ax1.plot(t_s1, Z_s1[:, 0], label="x (body)")
    ax1.plot(t_s1, [one_road(ti)[0] for ti in t_s1], "k:", label="y (road)")
    ax1.set_ylabel("displacement (m)")
    ax2.plot(t_s2, Z_s2[:, 0], label="xs (body)")
    if wheel:
        ax2.plot(t_s2, Z_s2[:, 2], label="xu (wheel)")
    ax2.plot(t_s2, [two_road(ti)[0] for ti in t_s2], "k:", label="y (road)")
    ax2.set_ylabel("displacement (m)")
    ax2.set_xlabel("time (s)")
    for ax in (ax1, ax2):
        ax.legend()
    return fig


def swap_one_mass_right():
    runs = _swap_runs()
    return runs[0], runs[1], _swap_figure(*runs)


def swap_one_mass_not_modified():  # still Task 2.1's sine road
    runs = _swap_runs(one_road=road_sine)
    return runs[0], runs[1], _swap_figure(*runs, one_road=road_sine)


def swap_one_mass_tspan():
    t_s1, Z_s1 = _one(eom=lambda t, z, g, m, K, c: quarter1_ok_road(t, z, g, m, K, c, road_step),
                      tspan=(0, 5), breakpoints=[2.0])
    return t_s1, Z_s1, _figure(t_s1, [(Z_s1[:, 0], "x (body)"), (_step_y(t_s1), "y (road)")])


def swap_two_masses_right():
    runs = _swap_runs()
    return runs[2], runs[3], _swap_figure(*runs)


def swap_two_masses_not_modified():  # still Task 2.2's step road
    runs = _swap_runs(two_road=road_step)
    return runs[2], runs[3], _swap_figure(*runs, two_road=road_step)


def swap_two_masses_no_wheel():
    runs = _swap_runs()
    return runs[2], runs[3], _swap_figure(*runs, wheel=False)


PROGRAM_CORPUS = {  # program -> (right programs, [(wrong program, words its message has)])
    "quarter_task21": (
        [program21_matlab_like, program21_solve_ivp, program21_millimetres_in_two_panels],
        [(program21_wrong_column, ("is ẋ (the body's velocity, Z1[:, 1]), not x",
                                   "Python counts from 0")),
         (program21_z0_at_rest, ("x starts at -0.196 m", "the task's start is 0 m",
                                 "The rest is right")),
         (program21_plot_Z, ("plot(Z1) draws each column of Z1 against its row number",)),
         (program21_no_legend, ("has 2 curves but no legend",)),
         (program21_no_unit, ("of the curve of x gives no unit",
                              "of the curve of y gives no unit")),
         (program21_no_time_label, ("The time axis of x and y has no label",)),
         (program21_tspan, ("Your run ends at t1 = 5 s", "[0, 10] s")),
         (program21_against_index, ("x is plotted against the sample number",)),
         (program21_m_and_K_swapped, ("m and K swapped", "(t, z, g, m, K, c)")),
         (program21_reference_arrays, ("does not follow quarter_1mass_eom",
                                       "is none of your run's entries")),
         (program21_no_road, ("Your figure has no curve of the road height y",
                              "y = 0.1 * np.sin(np.pi * t1)")),
         (program21_road_sin_t, ("The curve labelled 'y (road)' is none of your run's entries",
                                 "y is not a column of Z1: compute it from t1")),
         (program21_mm_labelled_m, ("The curve of x is in mm", "says m")),
         (program21_output_in_mm, ("Z1 is in mm: you converted the solver's output",)),
         (program21_on_the_step, ("the step road, y = 0.15 m after t = 2 s (road_step), as in "
                                  "Task 2.3 (one mass)", "the sine road"),),
         ]),
    "quarter_task22": (
        [program22_vdlab_ode45, program22_solve_ivp, program22_matlab_for_loop],
        [(program22_matlab_columns, ("is ẋu (the wheel's velocity, Z2[:, 3]), not xu",
                                     "Python counts from 0", "Z2[:, 2]")),
         (program22_masses_swapped, ("mu and ms swapped", "(t, z, g, mu, ms, K, kt, c)")),
         (program22_plot_Z, ("plot(Z2) draws each column of Z2 against its row number",
                             "plot(t2, Z2[:, 0]), plot(t2, Z2[:, 2])")),
         (program22_no_road, ("Your figure has no curve of the road height y",)),
         (program22_on_the_sine, ("the sine road, y = 0.1 sin(πt) m (road_sine), as in Task 2.3 "
                                  "(two masses)",)),
         (program22_tspan, ("Your run ends at t2 = 20 s",)),
         (program22_z0_at_rest, ("xs starts at", "xu starts at", "The rest is right")),
         (program22_no_legend, ("has 3 curves but no legend",)),
         (program22_no_unit, ("The label 'xs' of the curve of xs gives no unit",)),
         (program22_against_index, ("xs is plotted against the sample number", "plot(t2, ...)")),
         (program22_reference_arrays, ("does not follow quarter_2mass_eom",
                                       "is none of your run's entries")),
         (program22_velocity_for_body, ("is ẋs (the body's velocity, Z2[:, 1]), not xs",)),
         ]),
    "quarter_task23_step": (
        [swap_one_mass_right],
        [(swap_one_mass_not_modified, ("the sine road, y = 0.1 sin(πt) m, as in Task 2.1",)),
         (swap_one_mass_tspan, ("Your run ends at t_s1 = 5 s",)),
         ]),
    "quarter_task23_sine": (
        [swap_two_masses_right],
        [(swap_two_masses_not_modified, ("the step road, y = 0.15 m after t = 2 s, as in "
                                         "Task 2.2",)),
         (swap_two_masses_no_wheel, ("Your figure has no curve of the wheel's position xu",)),
         ]),
}
