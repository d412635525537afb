"""Session 3's wrong-answer corpus: the slip ratio, the wheel and the car, the stop."""

import math

import numpy as np
import pytest
from handout_code import handout_slip
from scipy.integrate import solve_ivp

from vdlab.sessions.tyre import tyre

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
KEY_ANSWERS = "{'t_stop': result.t_stop, 'x_stop': result.x_stop}"


def check_key_answers(answers: dict) -> None:
    p = tyre.BRAKING.defaults()
    # d/dt (m R Vx + J omega) = T whatever the tyre does, and car and wheel stop together.
    t_exact = p["V0"] * (p["m"] * p["R"] + p["J"] / p["R"]) / abs(p["T"])
    assert answers["t_stop"] == pytest.approx(t_exact, rel=1e-6)
    # The braking force starts at zero (no slip) and grows, so the speed falls along a
    # concave curve: the distance lies between the constant-deceleration triangle and
    # V0 * t_stop.
    assert 0.5 * p["V0"] * t_exact < answers["x_stop"] < p["V0"] * t_exact


# --------------------------------------------------------------------------------------
# The right values of the session's numeric answers, from outside vdlab's answers
# (tests/test_check_answer.py checks every registered answer against them)
# --------------------------------------------------------------------------------------
def wheel_rhs(table, T):
    m, J, R, B, C, D = (table[p].default for p in ("m", "J", "R", "B", "C", "D"))

    def rhs(t, z):  # the handout's Eq. 3.9 with its slip ratio, written out again
        x, Vx, omega = z
        wR = omega * R
        if Vx == wR:
            sx = 0.0
        elif Vx * omega < 0:
            sx = (Vx - wR) / abs(Vx)
        else:
            sx = (Vx - wR) / max(abs(Vx), abs(wR))
        fx = -D * math.sin(C * math.atan(B * sx))
        return [Vx, fx / m, T / J - R * fx / J]

    return rhs, R


def _drive():
    rhs, _ = wheel_rhs(tyre.DRIVING, tyre.DRIVING["T"].default)
    sol = solve_ivp(rhs, [0, tyre.DRIVING["t_end"].default], [0, 0, 0], method="LSODA",
                    rtol=1e-10, atol=1e-10)
    return sol.y[0, -1], sol.y[1, -1]


def _stop():
    rhs, R = wheel_rhs(tyre.BRAKING, tyre.BRAKING["T"].default)
    V0 = tyre.BRAKING["V0"].default

    def stopped(t, z):
        return z[1]

    stopped.terminal, stopped.direction = True, -1
    sol = solve_ivp(rhs, [0, 20], [0, V0, V0 / R], method="LSODA", events=stopped,
                    rtol=1e-10, atol=1e-10)
    return sol.t_events[0][0], sol.y_events[0][0][0]


def _peak_slip_percent():  # C atan(B 100 s) = π/2
    B, C = tyre.BRAKING["B"].default, tyre.BRAKING["C"].default
    return (math.tan(math.pi / (2 * C)) / (100 * B),)


def _friction_stop():
    """Extension A: the pad on -300 N m. Solved until omega falls to 0 (the lock), then the
    locked wheel skids at the constant force fx(sx = 1) = -D sin(C atan(B)), by hand."""
    rhs, R = wheel_rhs(tyre.BRAKING, tyre.BRAKING["T"].default)
    p = tyre.BRAKING.defaults()

    def locks(t, z):
        return z[2]

    locks.terminal, locks.direction = True, -1
    sol = solve_ivp(rhs, [0, 20], [0, p["V0"], p["V0"] / R], method="LSODA", events=locks,
                    rtol=1e-10, atol=1e-10)
    t_lock, (x_lock, Vx_lock, _) = sol.t_events[0][0], sol.y_events[0][0]
    a = p["D"] * math.sin(p["C"] * math.atan(p["B"])) / p["m"]
    return t_lock + Vx_lock / a, x_lock + Vx_lock**2 / (2 * a)


def _abs_threshold_x():
    """Extension B: full brake (-1500 N m) below 5 % slip, none above 15 %, linear in
    between; the slip read in percent (B 100 = 18); the distance when Vx is 5 km/h."""
    p = tyre.BRAKING.defaults()
    m, J, R, C, D, B = (p[k] for k in ("m", "J", "R", "C", "D", "B"))

    def rhs(t, z):
        _, Vx, omega = z
        wR = omega * R
        sx = 0.0 if Vx == wR else (Vx - wR) / max(abs(Vx), abs(wR))  # Vx, omega > 0 here
        T = -1500.0 * min(max((0.15 - sx) / 0.10, 0.0), 1.0)
        fx = -D * math.sin(C * math.atan(100 * B * sx))
        return [Vx, fx / m, T / J - R * fx / J]

    def walking(t, z):
        return z[1] - 5 / 3.6

    walking.terminal, walking.direction = True, -1
    sol = solve_ivp(rhs, [0, 20], [0, p["V0"], p["V0"] / R], method="LSODA",
                    events=walking, rtol=1e-10, atol=1e-10)
    return (sol.y_events[0][0][0],)


INDEPENDENT = {  # answer name -> the right values
    "task3.1_drive": _drive,
    "task3.2_stop": _stop,
    "peak_slip_percent": _peak_slip_percent,
    "friction_stop": _friction_stop,
    "abs_threshold_x": _abs_threshold_x,
}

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
    (slip_percent, "100 times the right size: a percentage, where the handout uses a plain ratio?"),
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


def tyre_arctan_in_degrees(t, z, m, J, R, B, C, D, T):  # as if atan gave degrees
    fx = -D * np.sin(C * np.arctan(B * slip_ok_short(z[1], z[2], R)) * np.pi / 180)
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_degrees_into_sin(t, z, m, J, R, B, C, D, T):  # as if sin took degrees
    fx = -D * np.sin(np.degrees(C * np.arctan(B * slip_ok_short(z[1], z[2], R))))
    return [z[1], fx / m, T / J - fx * R / J]


def tyre_wheel_over_m(t, z, m, J, R, B, C, D, T):
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / m, T / m - fx * R / m]


def tyre_wheel_extra_term(t, z, m, J, R, B, C, D, T):  # a term from nowhere
    fx = _tyre_with(z, m, J, R, B, C, D, T)
    return [z[1], fx / m, T / J - fx * R / J - 0.1 * z[2]]


TYRE_WRONG = [
    (tyre_fx_sign, "tyre force fx (the one with D) has the wrong sign in Vxdot and omegadot"),
    (tyre_cos, "not zero at zero slip"),
    (tyre_no_R, "it is missing a factor R. A force at the rim turns the wheel"),
    (tyre_moment_sign, "tyre force's moment (the one with D) has the wrong sign"),
    (tyre_Vxdot_is_fx, "fx (the one with D) should scale like 1/m, but yours does not change "
                      "with m: it is not divided by m"),
    (tyre_wrong_order, "wrong order"),
    (tyre_tan, "arctan"),
    (tyre_T_not_over_J, "torque term (the one with T) should scale like 1/J, but yours does not "
                       "change with J"),
    (tyre_xdot_is_x, "xdot is wrong"),
    (tyre_slip_uses_omega, "not with omega"),
    (tyre_slip_without_zero_case, "divides 0 by 0"),
    (tyre_Vxdot_over_J, "Vxdot (the car's acceleration): the tyre force fx (the one with D) "
                       "should scale like 1/m, but yours scales like 1/J: it is divided by J "
                       "where m belongs"),
    (tyre_no_R_and_fx_sign, "omegadot"),
    (tyre_arctan_in_degrees, "The Magic Formula works in radians"),
    (tyre_degrees_into_sin, "The Magic Formula works in radians"),
    (tyre_wheel_over_m, "each of the torque term (the one with T) and the tyre force's moment "
                        "(the one with D) is wrong in the same way: it is divided by m where J "
                        "belongs"),
    (tyre_wheel_extra_term, "The car and the wheel do not balance"),
    (tyre_wheel_extra_term, "It reacts wrongly to the wheel speed omega (z3)"),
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
# Extension A: the lock as an ode45 event, wheel_locks(t, z)
# --------------------------------------------------------------------------------------


def lock_ok(t, z):  # MATLAB's [value, isterminal, direction]
    value = z[2]        # the wheel speed omega
    isterminal = 1      # stop the solve
    direction = -1      # omega falling through 0
    return value, isterminal, direction


def lock_ok_bools(t, z):
    return float(z[2]), True, -1.0


def lock_speed(t, z):  # the stop's event, not the lock's
    return z[1], 1, -1


def lock_distance(t, z):
    return z[0], 1, -1


def lock_rim_speed(t, z):
    return z[2] * 0.3, 1, -1


def lock_minus_omega_rising(t, z):
    return -z[2], 1, 1


def lock_slip_speed(t, z):
    return z[1] - 0.3 * z[2], 1, -1


def lock_not_terminal(t, z):
    return z[2], 0, -1


def lock_rising(t, z):
    return z[2], 1, 1


def lock_either_way(t, z):
    return z[2], 1, 0


def lock_swapped(t, z):
    return z[2], -1, 1


def lock_value_only(t, z):  # SciPy's way, without the terminal and direction marks
    return z[2]


def lock_matlab_index(t, z):  # MATLAB's z(3)
    return z[3], 1, -1


LOCK_WRONG = [
    (lock_speed, "that event is the stop"),
    (lock_distance, "the distance x"),
    (lock_rim_speed, "the rim speed ωR"),
    (lock_minus_omega_rising, "−ω, rising through 0"),
    (lock_slip_speed, "the slip speed"),
    (lock_not_terminal, "isterminal is 0"),
    (lock_rising, "direction is +1"),
    (lock_either_way, "direction is 0"),
    (lock_swapped, "isterminal and direction are swapped"),
    (lock_value_only, "three numbers, value, isterminal, direction"),
    (lock_matlab_index, "IndexError"),
]

# --------------------------------------------------------------------------------------
# Extension B: a slip-threshold ABS, abs_torque(sx, T, s_on, s_off)
# --------------------------------------------------------------------------------------


def abs_ok(sx, T, s_on, s_off):
    if sx <= s_on:
        T_brake = T                                  # the wheel rolls: brake fully
    elif sx >= s_off:
        T_brake = 0.0                                # about to lock: release
    else:
        T_brake = T * (s_off - sx) / (s_off - s_on)  # in between, in proportion
    return T_brake


def abs_ok_clip(sx, T, s_on, s_off):
    share = min(max((s_off - sx) / (s_off - s_on), 0.0), 1.0)
    return share * T


def abs_jump_at_s_on(sx, T, s_on, s_off):
    return T if sx < s_on else 0.0


def abs_jump_at_s_off(sx, T, s_on, s_off):
    return T if sx < s_off else 0.0


def abs_ramp_reversed(sx, T, s_on, s_off):
    if sx <= s_on:
        return T
    if sx >= s_off:
        return 0.0
    return T * (sx - s_on) / (s_off - s_on)


def abs_inverted(sx, T, s_on, s_off):
    if sx <= s_on:
        return 0.0
    if sx >= s_off:
        return T
    return T * (sx - s_on) / (s_off - s_on)


def abs_positive_torque(sx, T, s_on, s_off):
    return -abs_ok(sx, T, s_on, s_off)


def abs_no_clip(sx, T, s_on, s_off):
    return T * (s_off - sx) / (s_off - s_on)


def abs_percent(sx, T, s_on, s_off):
    return abs_ok(100 * sx, T, s_on, s_off)


def abs_of_abs(sx, T, s_on, s_off):
    return abs_ok(abs(sx), T, s_on, s_off)


def abs_thresholds_swapped(sx, T, s_on, s_off):
    return abs_ok(sx, T, s_off, s_on)


def abs_ramp_over_s_off(sx, T, s_on, s_off):
    if sx <= s_on:
        return T
    if sx >= s_off:
        return 0.0
    return T * (s_off - sx) / s_off


ABS_WRONG = [
    (abs_jump_at_s_on, "lets go all at once at s_on"),
    (abs_jump_at_s_off, "holds the full torque up to s_off"),
    (abs_ramp_reversed, "ramp runs the wrong way"),
    (abs_inverted, "the wrong way round"),
    (abs_positive_torque, "wrong sign"),
    (abs_no_clip, "not held between 0 and T"),
    (abs_percent, "the slip in percent"),
    (abs_of_abs, "not abs(sx)"),
    (abs_thresholds_swapped, "swapped"),
    (abs_ramp_over_s_off, "divides by s_off"),
]


CORPUS = {
    "slip_ratio": ([slip_handout_chain, slip_ok_short], SLIP_WRONG),
    "tyre_forces_eom": ([tyre_ok, tyre_ok_math], TYRE_WRONG),
    "handout_stop": ([stop_ok, stop_ok_loop], STOP_WRONG),
    "wheel_locks": ([lock_ok, lock_ok_bools], LOCK_WRONG),
    "abs_torque": ([abs_ok, abs_ok_clip], ABS_WRONG),
}


# --------------------------------------------------------------------------------------
# Verdicts the student did not earn (issue 19): vdlab's work, hard-coded numbers, shapes
# --------------------------------------------------------------------------------------


def slip_forward_only(Vx, omega, R):  # the chain written for a car driving forwards
    wR = omega * R
    if Vx == wR:
        return 0.0
    elif Vx > wR:
        return (Vx - wR) / Vx
    else:
        return (Vx - wR) / wR


def slip_as_list(Vx, omega, R):  # MATLAB's [sx]
    wR = omega * R
    if Vx == wR:
        return [0.0]
    if Vx * omega < 0:
        return [(Vx - wR) / abs(Vx)]
    return [(Vx - wR) / max(abs(Vx), abs(wR))]


def slip_wraps_vdlab(Vx, omega, R):
    import vdlab
    return float(vdlab.slip_ratio(Vx, omega, R))


def tyre_fixed_D(t, z, m, J, R, B, C, D, T):  # the handout's D = 3000 typed in
    x, Vx, omega = z
    fx = -3000 * np.sin(C * np.arctan(B * slip_ok_short(Vx, omega, R)))
    return [Vx, fx / m, T / J - R * fx / J]


def tyre_fixed_B(t, z, m, J, R, B, C, D, T):  # the handout's B = 0.18 typed in
    x, Vx, omega = z
    fx = -D * np.sin(C * np.arctan(0.18 * slip_ok_short(Vx, omega, R)))
    return [Vx, fx / m, T / J - R * fx / J]


def tyre_fixed_C(t, z, m, J, R, B, C, D, T):
    x, Vx, omega = z
    fx = -D * np.sin(1.5 * np.arctan(B * slip_ok_short(Vx, omega, R)))
    return [Vx, fx / m, T / J - R * fx / J]


def tyre_wraps_vdlab(t, z, m, J, R, B, C, D, T):
    from vdlab import tyre_forces_eom as eom
    return eom(t, z, m, J, R, B, C, D, T)


def stop_wraps_vdlab(t, x, Vx):
    import vdlab
    return vdlab.handout_stop(t, x, Vx)


SLIP_WRONG += [
    (slip_forward_only, "right while the car and the wheel move forwards"),
    (slip_as_list, "not the number itself: write `return sx` without brackets"),
    (slip_wraps_vdlab, "Your function calls vdlab's own slip_ratio"),
]
TYRE_WRONG += [
    (tyre_fixed_D, "use the function's input D instead of fixed numbers (such as D = 3000)"),
    (tyre_fixed_B, "use the function's input B instead of fixed numbers (such as B = 0.18)"),
    (tyre_fixed_C, "use the function's input C instead of fixed numbers (such as C = 1.5)"),
    (tyre_wraps_vdlab, "Your function calls vdlab's own tyre_forces_eom"),
]
STOP_WRONG += [
    (stop_wraps_vdlab, "Your function calls vdlab's own handout_stop"),
]


def stop_typed_result(t, x, Vx):  # Task 3.2's stop, typed in
    return 8.64, 125.3


STOP_WRONG += [(stop_typed_result, "returns the same numbers whatever its inputs are")]


def slip_wraps_vdlab_backwards(Vx, omega, R):  # its own code forwards, vdlab's backwards
    from vdlab import slip_ratio as vdlab_slip
    if Vx < 0 or omega < 0:
        return vdlab_slip(Vx, omega, R)
    return slip_ok_short(Vx, omega, R)


SLIP_WRONG += [(slip_wraps_vdlab_backwards, "Your function calls vdlab's own slip_ratio")]


# --------------------------------------------------------------------------------------
# Issue 29's messages
# --------------------------------------------------------------------------------------


def slip_forward_branches_else_0(Vx, omega, R):  # the handout's first two branches only
    wR = omega * R
    if Vx > 0 and omega > 0 and abs(Vx) > abs(wR):
        return (Vx - wR) / abs(Vx)
    elif Vx > 0 and omega > 0 and abs(Vx) < abs(wR):
        return (Vx - wR) / abs(wR)
    else:
        return 0


def tyre_arctan_of_B_alone(t, z, m, J, R, B, C, D, T):  # np.arctan(B) * sx
    Vx, omega = z[1], z[2]
    fx = -D * np.sin(C * np.arctan(B) * slip_ok_short(Vx, omega, R))
    return [Vx, fx / m, T / J - R * fx / J]


def tyre_slip_forward_only(t, z, m, J, R, B, C, D, T):  # its slip chain: forwards only
    Vx, omega = z[1], z[2]
    fx = -D * np.sin(C * np.arctan(B * slip_forward_only(Vx, omega, R)))
    return [Vx, fx / m, T / J - R * fx / J]


SLIP_WRONG += [
    (slip_forward_branches_else_0, "Your function gives sx = 0 where it should not, in each of "
                                   "these cases: at Vx = 5, omega = -20, R = 0.25 (the wheel "
                                   "turns the opposite way to the car)"),
    (slip_forward_branches_else_0, "(a locked wheel on a moving car, omega = 0)"),
    (slip_forward_branches_else_0, "at Vx = -20, omega = -50, R = 0.3 (braking"),
    (slip_forward_branches_else_0, "Your if/elif chain has no branch for them"),
]
TYRE_WRONG += [
    (tyre_arctan_of_B_alone, "np.arctan(B) * sx takes the arctan of B alone: in the Magic "
                             "Formula the product B·sx goes inside the arctan"),
    (tyre_slip_forward_only, "the result is right while the car and the wheel move forwards "
                             "(Vx ≥ 0 and omega ≥ 0), but not otherwise (driving backwards, "
                             "or the wheel turning the other way to the car). The handout's"),
]


# --------------------------------------------------------------------------------------
# Task 3.1's and Task 3.2's programs: the student's solve and figure (check_program)
# --------------------------------------------------------------------------------------
_M, _J, _R, _B, _C, _D = (tyre.BRAKING[p].default for p in ("m", "J", "R", "B", "C", "D"))
_V0 = tyre.BRAKING["V0"].default


def _wheel_run(T, V0, tspan=(0, 10), start=None, params=None, solver="ode45"):
    """The student's run of their own tyre_ok: vdlab's ode45, or solve_ivp's sol.y.T."""
    m, J, R, B, C, D = params or (_M, _J, _R, _B, _C, _D)
    z0 = start if start is not None else [0.0, V0, V0 / _R]
    if solver == "ode45":
        from vdlab import ode45
        return ode45(lambda t, z: tyre_ok(t, z, m, J, R, B, C, D, T), list(tspan), z0)
    sol = solve_ivp(lambda t, z: tyre_ok(t, z, m, J, R, B, C, D, T), tspan, z0,
                    rtol=1e-6, atol=1e-8)
    return sol.t, sol.y.T


def _three_panels(t, Z, labels=("distance x (m)", "speed $V_x$ (m/s)", r"$\omega$ (rad/s)"),
                  columns=(0, 1, 2), xlabel="t (s)", index=False):
    """The notebook's figure: x, Vx and omega in three panels sharing the time axis."""
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(3, 1, sharex=True)
    for ax, j, label in zip(axs, columns, labels, strict=True):
        ax.plot(Z[:, j]) if index else ax.plot(t, Z[:, j])
        ax.set_ylabel(label)
    axs[2].set_xlabel(xlabel)
    return fig


def _drive(**run):
    return _wheel_run(500.0, 0.0, **run)


def _brake(**run):
    return _wheel_run(-300.0, _V0, **run)


def program31_notebook():
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1)


def program31_solve_ivp_one_axes_rim_speed():  # Vx and omega R (m/s) on one axes, a legend
    import matplotlib.pyplot as plt
    t1, Z1 = _drive(solver="solve_ivp")
    fig1, (a, b) = plt.subplots(2, 1)
    a.plot(t1, Z1[:, 0])
    a.set_ylabel("x (m)")
    a.set_xlabel("time (s)")
    b.plot(t1, Z1[:, 1], label="Vx (car)")
    b.plot(t1, Z1[:, 2] * _R, "--", label="omega R (rim speed)")
    b.set_ylabel("speed (m/s)")
    b.set_xlabel("time (s)")
    b.legend()
    return t1, Z1, fig1


def program31_matlab_subplots():  # plt.subplot(3, 1, k), the speed in km/h
    import matplotlib.pyplot as plt
    t1, Z1 = _drive()
    fig1 = plt.figure()
    plt.subplot(3, 1, 1)
    plt.plot(t1, Z1[:, 0])
    plt.ylabel("x [m]")
    plt.xlabel("t [s]")
    plt.subplot(3, 1, 2)
    plt.plot(t1, Z1[:, 1] * 3.6)
    plt.ylabel("Vx [km/h]")
    plt.xlabel("t [s]")
    plt.subplot(3, 1, 3)
    plt.plot(t1, Z1[:, 2])
    plt.ylabel("omega [rad/s]")
    plt.xlabel("t [s]")
    return t1, Z1, fig1


def program31_braking_torque():  # T = -500: the sign of a brake
    t1, Z1 = _wheel_run(-500.0, 0.0)
    return t1, Z1, _three_panels(t1, Z1)


def program31_tspan():
    t1, Z1 = _drive(tspan=(0, 5))
    return t1, Z1, _three_panels(t1, Z1)


def program31_B_and_C_swapped():
    t1, Z1 = _drive(params=(_M, _J, _R, _C, _B, _D))
    return t1, Z1, _three_panels(t1, Z1)


def program31_plot_Z():
    import matplotlib.pyplot as plt
    t1, Z1 = _drive()
    fig1 = plt.figure()
    plt.plot(Z1)
    plt.xlabel("t (s)")
    plt.ylabel("x (m), Vx (m/s), omega (rad/s)")
    return t1, Z1, fig1


def program31_no_units():
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1, labels=("x", "Vx", "omega"))


def program31_no_time_label():
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1, xlabel="")


def program31_against_index():
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1, index=True)


def program31_omega_labelled_m_per_s():  # omega in rad/s labelled as the rim speed's unit
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1, labels=("x (m)", "Vx (m/s)", r"$\omega$ (m/s)"))


def program31_no_omega():
    import matplotlib.pyplot as plt
    t1, Z1 = _drive()
    fig1, (a, b) = plt.subplots(2, 1, sharex=True)
    a.plot(t1, Z1[:, 0])
    a.set_ylabel("x (m)")
    b.plot(t1, Z1[:, 1])
    b.set_ylabel("Vx (m/s)")
    b.set_xlabel("t (s)")
    return t1, Z1, fig1


def program31_wrong_column():  # the wheel speed labelled as the car's
    t1, Z1 = _drive()
    return t1, Z1, _three_panels(t1, Z1, columns=(0, 2, 1))


def program31_braking_run():  # Task 3.2's run handed in for Task 3.1
    t1, Z1 = _brake()
    return t1, Z1, _three_panels(t1, Z1)


def program32_notebook():
    t2, Z2 = _brake()
    return t2, Z2, _three_panels(t2, Z2)


def program32_solve_ivp():
    t2, Z2 = _brake(solver="solve_ivp")
    return t2, Z2, _three_panels(t2, Z2, labels=("x [m]", "Vx [m/s]", "wheel speed [rad/s]"))


def program32_matlab_subplots_rim_speed():  # omega R in m/s, km/h for the car
    import matplotlib.pyplot as plt
    t2, Z2 = _brake()
    fig2 = plt.figure()
    plt.subplot(3, 1, 1)
    plt.plot(t2, Z2[:, 0])
    plt.ylabel("distance (m)")
    plt.xlabel("t (s)")
    plt.subplot(3, 1, 2)
    plt.plot(t2, Z2[:, 1] * 3.6)
    plt.ylabel("Vx (km/h)")
    plt.xlabel("t (s)")
    plt.subplot(3, 1, 3)
    plt.plot(t2, Z2[:, 2] * _R)
    plt.ylabel("rim speed (m/s)")
    plt.xlabel("t (s)")
    return t2, Z2, fig2


def program32_text_s_plus_300():  # the handout's text: T = 300
    t2, Z2 = _wheel_run(300.0, _V0)
    return t2, Z2, _three_panels(t2, Z2)


def program32_drive_torque():  # Task 3.1's +500 from 100 km/h
    t2, Z2 = _wheel_run(500.0, _V0)
    return t2, Z2, _three_panels(t2, Z2)


def program32_km_per_h_start():  # z0 = [0, 100, 100 / R]
    t2, Z2 = _brake(start=[0.0, 100.0, 100.0 / _R])
    return t2, Z2, _three_panels(t2, Z2)


def program32_locked_start():  # omega0 = 0: the wheel starts locked
    t2, Z2 = _brake(start=[0.0, _V0, 0.0])
    return t2, Z2, _three_panels(t2, Z2)


def program32_tspan():
    t2, Z2 = _brake(tspan=(0, 8))
    return t2, Z2, _three_panels(t2, Z2)


def program32_B_and_C_swapped():
    t2, Z2 = _brake(params=(_M, _J, _R, _C, _B, _D))
    return t2, Z2, _three_panels(t2, Z2)


def program32_plot_Z():
    import matplotlib.pyplot as plt
    t2, Z2 = _brake()
    fig2 = plt.figure()
    plt.plot(t2, Z2)
    plt.xlabel("t (s)")
    plt.ylabel("m, m/s, rad/s")
    return t2, Z2, fig2


def program32_no_units():
    t2, Z2 = _brake()
    return t2, Z2, _three_panels(t2, Z2, labels=("x", "Vx", "omega"))


def program32_wrong_column():
    t2, Z2 = _brake()
    return t2, Z2, _three_panels(t2, Z2, columns=(1, 0, 2))


def program32_no_figure_kept():
    t2, Z2 = _brake()
    return t2, Z2, ...


PROGRAM_CORPUS = {  # program -> (right programs, [(wrong program, words its message has)])
    "tyre_task3_1": (
        [program31_notebook, program31_solve_ivp_one_axes_rim_speed, program31_matlab_subplots],
        [(program31_braking_torque, ("T = -500 N m", "a drive torque is positive")),
         (program31_tspan, ("Your run ends at t1 = 5 s", "[0, 10] s")),
         (program31_B_and_C_swapped, ("B and C swapped", "(t, z, m, J, R, B, C, D, T)")),
         (program31_plot_Z, ("plot(Z1) draws each column of Z1 against its row number",)),
         (program31_no_units, ("The label 'omega' of the curve of ω gives no unit",
                               "\"Vx (m/s)\"")),
         (program31_no_time_label, ("The time axis of x and Vx and ω has no label",)),
         (program31_against_index, ("against its row number", "plot(t1, Z1[:, 2])")),
         (program31_omega_labelled_m_per_s, ("The curve of ω is in rad/s", "says m/s")),
         (program31_no_omega, ("Your figure has no curve of the wheel speed ω (Z1[:, 2])",)),
         (program31_wrong_column, ("is Vx (the car's speed, Z1[:, 1]), not ω",
                                   "Python counts from 0")),
         (program31_braking_run, ("Vx starts at 27.78 m/s", "the task's start is 0 m/s")),
         ]),
    "tyre_task3_2": (
        [program32_notebook, program32_solve_ivp, program32_matlab_subplots_rim_speed],
        [(program32_text_s_plus_300, ("T = 300 N m", "a brake torque is negative",
                                      "its code, rightly, -300")),
         (program32_drive_torque, ("T = 500 N m, as in Task 3.1",)),
         (program32_km_per_h_start, ("Vx starts at 100, the car's speed in km/h",
                                     "Give z0's Vx in m/s")),
         (program32_locked_start, ("ω starts at 0 rad/s", "The rest is right")),
         (program32_tspan, ("Your run ends at t2 = 8 s",)),
         (program32_B_and_C_swapped, ("B and C swapped",)),
         (program32_plot_Z, ("has 3 curves but no legend",)),
         (program32_no_units, ("The label 'x' of the curve of x gives no unit",)),
         (program32_wrong_column, ("is x (the distance travelled, Z2[:, 0]), not Vx",)),
         (program32_no_figure_kept, ("fig2 is still `...`",)),
         ]),
}
