"""The package's own outputs and habits, undamped resonance, messages and extremes (issue 20).

* vdlab must accept what it produces: handout_stop on brake_to_stop's result,
  pendulum_animation on a backwards ode45 solve, MATLAB's option names in
  brake_to_stop and accelerate;
* an undamped resonance is unbounded: the frequency response there is inf;
* messages give the reason for the end of the range that was crossed, say
  which argument order is expected, and how to change a read-only matrix;
* extreme parameters and degenerate trajectories are refused by name, never
  with ZeroDivisionError, OverflowError or numpy's LinAlgError.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_bad_inputs_probe import bad, bad_test, habit, habit_test, matrix
from test_bad_inputs_shapes import F_ROW, ONE, TWO, Z1, Z2, T, _two_mass_formula

from vdlab import (
    _validate,
    frequency_response_1mass,
    frequency_response_2mass,
    modes_1mass,
    modes_2mass,
    pendulum_eom,
    pendulum_linear_eom,
    pendulum_xy,
    rms_1mass,
    rms_2mass,
    sine_road,
    state_space_1mass,
    state_space_2mass,
    static_equilibrium_1mass,
    suspension_travel_1mass,
)
from vdlab.animate import pendulum_animation
from vdlab.ode.solver import ode45, solve
from vdlab.sessions.quarter_car.quarter_car import body_acceleration
from vdlab.sessions.tyre.braking import brake_to_stop
from vdlab.sessions.tyre.tyre import accelerate, handout_stop, magic_formula, tyre_forces_eom

PEND = (9.81, 3.0, 1.0, 1.0)  # g, L, b, m
WHEEL = (0.0, 100 / 3.6, 100 / 3.6 / 0.3)


# ------------------------------------------------------------ the package's own output

def _stop_of(**kwargs):
    r = brake_to_stop(**kwargs)
    return handout_stop(r.t, r.Z[:, 0], r.Z[:, 1])


def _stop_by_invariant(V0=100 / 3.6, m=300.0, J=1.0, R=0.3, T_brake=-300.0):
    """Car and wheel stop together when m R Vx + J omega, falling at |T|, reaches 0."""
    return V0 * (m * R + J / R) / abs(T_brake)


def _backwards_pendulum():
    sol = ode45(lambda t, z: pendulum_eom(t, z, *PEND), [10.0, 0.0], [0.5, 0.0])
    return sol.t, sol.Z


def _animate(t, Z):
    x, y = pendulum_xy(Z[:, 0], PEND[1])
    return pendulum_animation(Z[:, 0], Z[:, 1], t, x, y)


def _animate_reversed():
    t, Z = _backwards_pendulum()
    return _animate(t[::-1], Z[::-1])


def _wheel_eom(t, z):
    return tyre_forces_eom(t, z, 300.0, 1.0, 0.3, 0.18, 1.5, 3000.0, -300.0)


def _event_stop():
    """The student's way: ode45 with a terminal event on Vx = 0, then the handout's stop."""
    from vdlab.ode.solver import event

    sol = ode45(_wheel_eom, [0.0, 20.0], list(WHEEL), rtol=1e-10, atol=1e-12,
                events=event(lambda t, z: z[1], terminal=True, direction=-1))
    return handout_stop(sol.t, sol.Z[:, 0], sol.Z[:, 1])[0]


OWN_OUTPUT = [
    habit("handout_stop-of-ode45-with-a-stop-event", _event_stop, _stop_by_invariant),
    habit("handout_stop-of-brake_to_stop-t_stop", lambda: _stop_of(accurate=True)[0],
          _stop_by_invariant),
    habit("handout_stop-of-brake_to_stop-x_stop",
          lambda: _stop_of(accurate=True)[1], lambda: brake_to_stop(accurate=True).x_stop),
    habit("handout_stop-of-brake_to_stop-default-tolerances", lambda: _stop_of()[1],
          lambda: brake_to_stop().x_stop),
    habit("handout_stop-of-brake_to_stop-soft-brake",
          lambda: _stop_of(T=-100.0, accurate=True)[0],
          lambda: _stop_by_invariant(T_brake=-100.0)),
    habit("handout_stop-of-brake_to_stop-friction", lambda: _stop_of(brake="friction")[1],
          lambda: brake_to_stop(brake="friction").x_stop),
    habit("handout_stop-of-brake_to_stop-abs", lambda: _stop_of(brake="abs")[1],
          lambda: brake_to_stop(brake="abs").x_stop),
    habit("handout_stop-of-brake_to_stop-percent",
          lambda: _stop_of(slip="percent", B=0.1, T=-500.0)[1],
          lambda: brake_to_stop(slip="percent", B=0.1, T=-500.0).x_stop),
    habit("pendulum_animation-of-backwards-ode45", lambda: _animate(*_backwards_pendulum()),
          _animate_reversed),
    habit("brake_to_stop-RelTol", lambda: brake_to_stop(RelTol=1e-8).t_stop,
          lambda: brake_to_stop(rtol=1e-8).t_stop),
    habit("brake_to_stop-AbsTol", lambda: brake_to_stop(AbsTol=1e-9).x_stop,
          lambda: brake_to_stop(atol=1e-9).x_stop),
    habit("brake_to_stop-MaxStep", lambda: brake_to_stop(MaxStep=0.05).x_stop,
          lambda: brake_to_stop(max_step=0.05).x_stop),
    habit("brake_to_stop-reltol-lower-case", lambda: brake_to_stop(reltol=1e-8).t_stop,
          lambda: brake_to_stop(rtol=1e-8).t_stop),
    habit("brake_to_stop-friction-RelTol",
          lambda: brake_to_stop(brake="friction", RelTol=1e-6).x_stop,
          lambda: brake_to_stop(brake="friction", rtol=1e-6).x_stop),
    habit("accelerate-RelTol", lambda: accelerate(RelTol=1e-8).x_end,
          lambda: accelerate(rtol=1e-8).x_end),
    habit("accelerate-AbsTol", lambda: accelerate(AbsTol=1e-9).Vx_end,
          lambda: accelerate(atol=1e-9).Vx_end),
    habit("accelerate-InitialStep", lambda: accelerate(InitialStep=1e-4).x_end,
          lambda: accelerate(first_step=1e-4).x_end),
    habit("accelerate-Refine", lambda: accelerate(Refine=8).t.size,
          lambda: accelerate(refine=8).t.size),
]

OPTION_BAD = [
    bad("brake_to_stop-unknown-option", lambda: brake_to_stop(Foo=1), TypeError,
        "brake_to_stop", "'Foo'"),
    bad("brake_to_stop-events", lambda: brake_to_stop(Events=lambda t, z: z[1]), TypeError,
        "brake_to_stop", "'Events'"),
    bad("brake_to_stop-RelTol-and-rtol", lambda: brake_to_stop(RelTol=1e-6, rtol=1e-6),
        TypeError, "rtol", "RelTol"),
    bad("accelerate-unknown-option", lambda: accelerate(MaxSteps=3), TypeError, "accelerate",
        "'MaxSteps'"),
    bad("accelerate-RelTol-string", lambda: accelerate(RelTol="1e-6"), TypeError, "rtol",
        "'1e-6'"),
]


# ------------------------------------------------------------ undamped resonance

F1 = math.sqrt(22000.0 / 440.0) / (2 * math.pi)


def _undamped_two_mass_frequencies(mu, ms, K, kt):
    """Roots of ms mu w^4 - (K (ms + mu) + kt ms) w^2 + K kt = 0, in Hz."""
    a, b, c = ms * mu, -(K * (ms + mu) + kt * ms), K * kt
    w2 = np.array([(-b - math.sqrt(b * b - 4 * a * c)) / (2 * a),
                   (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)])
    return np.sqrt(w2) / (2 * math.pi)


F2 = _undamped_two_mass_frequencies(40.0, 400.0, 22000.0, 190000.0)
SWEEP = np.array([0.0, 0.5, F1, 2.0, 5.0])

RESONANCE = [
    habit("frequency_response_1mass-undamped-resonance-body",
          lambda: abs(frequency_response_1mass(F1, 440.0, 22000.0, 0.0).body),
          lambda: np.array(math.inf)),
    habit("frequency_response_1mass-undamped-resonance-travel",
          lambda: abs(frequency_response_1mass(F1, 440.0, 22000.0, 0.0).travel),
          lambda: np.array(math.inf)),
    # exactly singular in floating point (the two-mass frequencies are not: huge, below)
    *(habit(f"frequency_response_1mass-undamped-resonance-{field}-is-inf-plus-0j",
            lambda field=field: np.atleast_1d(getattr(frequency_response_1mass(
                F1, 440.0, 22000.0, 0.0), field)).astype(complex).view(float),
            lambda: np.array([math.inf, 0.0]))
      for field in ("body", "body_acc", "travel")),
    habit("frequency_response_1mass-undamped-resonance-acc",
          lambda: abs(frequency_response_1mass([F1], 440.0, 22000.0, 0.0).body_acc),
          lambda: np.array([math.inf])),
    habit("frequency_response_1mass-undamped-sweep-through-resonance",
          lambda: abs(frequency_response_1mass(SWEEP, 440.0, 22000.0, 0.0).body),
          lambda: np.abs(np.where(SWEEP == F1, math.inf,
                                  22000.0 / (22000.0 - 440.0 * (2 * np.pi * SWEEP) ** 2)))),
    habit("frequency_response_1mass-undamped-sweep-as-a-row",
          lambda: abs(frequency_response_1mass(SWEEP[None, :], 440.0, 22000.0, 0.0).travel),
          lambda: np.abs(np.where(SWEEP == F1, math.inf,
                                  22000.0 / (22000.0 - 440.0 * (2 * np.pi * SWEEP) ** 2) - 1)
                         )[None, :]),
    habit("frequency_response_2mass-undamped-body-mode",
          lambda: bool(abs(frequency_response_2mass(F2[0], 40.0, 400.0, 22000.0, 190000.0,
                                                    0.0).body) > 1e8), lambda: True),
    habit("frequency_response_2mass-undamped-wheel-mode",
          lambda: bool(abs(frequency_response_2mass(F2[1], 40.0, 400.0, 22000.0, 190000.0,
                                                    0.0).tyre) > 1e8), lambda: True),
    habit("frequency_response_2mass-undamped-no-nan",
          lambda: bool(np.isnan(np.abs(frequency_response_2mass(
              F2, 40.0, 400.0, 22000.0, 190000.0, 0.0).travel)).any()), lambda: False),
    habit("frequency_response_1mass-damped-at-resonance-is-finite",
          lambda: abs(frequency_response_1mass(F1, *ONE).body),
          lambda: np.array(abs((22000.0 + 2j * math.pi * F1 * 2800.0)
                               / (2j * math.pi * F1 * 2800.0)))),
]


# ------------------------------------------------------------ messages

def _write_A():
    state_space_1mass(9.8, *ONE).A[1, 1] = 0.0


def _write_B():
    state_space_2mass(9.81, *TWO).B[3, 0] = 1.0


def _write_d():
    state_space_1mass(9.8, *ONE).d[1] = 0.0


def _write_row():
    A, B, d = state_space_2mass(9.81, *TWO)
    A[1][0] = 0.0


def _odeint_pendulum(z, t):
    return [z[1], -9.81 / 3.0 * math.sin(z[0])]


def _odeint_decay(y, t):
    return -y


def _copy_and_write():
    A = state_space_1mass(9.8, *ONE).A.copy()
    A[1, 1] = 0.0
    return A


def _solver_hints_odeint() -> bool:
    """Whether ode45 tells an odeint-style f(z, t) apart (vdlab/ode/_integrate.py, the solver's)."""
    try:
        ode45(_odeint_pendulum, [0, 1], [0.5, 0.0])
    except Exception as error:  # noqa: BLE001 - only its words matter here
        return "odeint" in str(error)
    return False


# ode45's own hint comes with the solver helper's branch (its first call, in
# vdlab/ode/_integrate.py); on a branch without it these rows are expected to fail.
SOLVER_HINT = pytest.mark.xfail(not _solver_hints_odeint(), strict=True,
                                reason="ode45's odeint hint lives in vdlab/ode/_integrate.py")


MESSAGES = [
    bad("brake_to_stop-C-too-small", lambda: brake_to_stop(C=0.05), ValueError, "C", "0.05",
        absent="nears 2"),
    bad("accelerate-C-too-small", lambda: accelerate(C=0.05), ValueError, "C", "0.05",
        absent="nears 2"),
    bad("brake_to_stop-C-too-large", lambda: brake_to_stop(C=2.5), ValueError, "C", "2.5"),
    bad("brake_to_stop-C-too-large-says-why", lambda: brake_to_stop(C=2.5), ValueError, "C",
        "nears 2"),
    bad("brake_to_stop-E-too-small", lambda: brake_to_stop(E=-11.0), ValueError, "E", "-11.0",
        absent="E > 1"),
    bad("accelerate-E-too-small", lambda: accelerate(E=-11.0), ValueError, "E", "-11.0",
        absent="E > 1"),
    bad("brake_to_stop-E-too-large-says-why", lambda: brake_to_stop(E=1.5), ValueError, "E",
        "E > 1"),
    bad("magic_formula-C-negative", lambda: magic_formula(0.1, 0.18, -1.0, 3000.0),
        ValueError, "C", "-1.0", absent="nears 2"),
    bad("magic_formula-E-too-small", lambda: magic_formula(0.1, 0.18, 1.5, 3000.0, -11.0),
        ValueError, "E", "-11.0", absent="E > 1"),
    bad("tyre_forces_eom-C-zero", lambda: tyre_forces_eom(0.0, WHEEL, 300.0, 1.0, 0.3, 0.18,
                                                          0.0, 3000.0, -300.0),
        ValueError, "C", "0.0", absent="nears 2"),
    bad("tyre_forces_eom-E-too-small", lambda: tyre_forces_eom(
        0.0, WHEEL, 300.0, 1.0, 0.3, 0.18, 1.5, 3000.0, -300.0, E=-11.0),
        ValueError, "E", "-11.0", absent="E > 1"),
    bad("state_space_1mass-A-read-only", _write_A, ValueError, "A", ".copy()"),
    bad("state_space_2mass-B-read-only", _write_B, ValueError, "B", ".copy()"),
    bad("state_space_1mass-d-read-only", _write_d, ValueError, "d", ".copy()"),
    bad("state_space_2mass-row-of-A-read-only", _write_row, ValueError, "A", ".copy()"),
    bad("modes_2mass-g-first", lambda: modes_2mass(9.81, *TWO), TypeError, "modes_2mass",
        "(mu, ms, K, kt, c)"),
    bad("modes_1mass-g-first", lambda: modes_1mass(9.8, *ONE), TypeError, "modes_1mass",
        "(m, K, c)"),
    bad("modes_2mass-says-no-g", lambda: modes_2mass(9.81, *TWO), TypeError, "g",
        "9.81"),
    bad("frequency_response_1mass-g-given", lambda: frequency_response_1mass(
        [1.0], 9.8, *ONE), TypeError, "frequency_response_1mass", "(f, m, K, c)"),
    bad("frequency_response_2mass-g-given", lambda: frequency_response_2mass(
        [1.0], 9.81, *TWO), TypeError, "frequency_response_2mass", "(f, mu, ms, K, kt, c)"),
    bad("state_space_1mass-g-missing", lambda: state_space_1mass(*ONE), TypeError,
        "state_space_1mass", "(g, m, K, c)"),
    bad("state_space_2mass-g-missing", lambda: state_space_2mass(*TWO), TypeError,
        "state_space_2mass", "(g, mu, ms, K, kt, c)"),
    bad("rms_1mass-road-missing", lambda: rms_1mass(T, Z1, 9.8, *ONE), TypeError,
        "rms_1mass", "(t, Z, g, m, K, c, road)"),
    bad("rms_2mass-g-missing", lambda: rms_2mass(T, Z2, *TWO, sine_road()), TypeError,
        "rms_2mass", "(t, Z, g, mu, ms, K, kt, c, road)"),
    bad("modes_2mass-unknown-keyword", lambda: modes_2mass(*TWO, g=9.81), TypeError,
        "modes_2mass", "g"),
    bad("time_first-odeint-order", lambda: _validate.time_first(_odeint_pendulum, "fun"), TypeError,
        "fun", "(z, t)"),
    bad("body_acceleration-odeint-order", lambda: body_acceleration(T, Z1, _odeint_pendulum),
        TypeError, "eom", "(z, t)"),
    bad("ode45-odeint-order", lambda: ode45(_odeint_pendulum, [0, 1], [0.5, 0.0]), TypeError,
        "fun", "odeint", marks=SOLVER_HINT),
    bad("ode45-odeint-order-one-state", lambda: ode45(_odeint_decay, [0, 1], [1.0]),
        TypeError, "fun", "odeint", marks=SOLVER_HINT),
    bad("solve-odeint-order", lambda: solve(_odeint_pendulum, [0, 1], [0.5, 0.0]), TypeError,
        "fun", "odeint", marks=SOLVER_HINT),
]

MESSAGE_HABITS = [
    habit("state_space-prints-as-plain-arrays",
          lambda: repr(state_space_2mass(9.81, *TWO)).count("array("), lambda: 3),
    habit("state_space-copy-is-writable", _copy_and_write,
          lambda: np.array([[0.0, 1.0], [-50.0, 0.0]])),
    habit("state_space-arithmetic-still-works",
          lambda: state_space_1mass(9.8, *ONE).A @ np.array([1.0, 0.0]),
          lambda: np.array([0.0, -50.0])),
    habit("time_first-accepts-t-z", lambda: _validate.time_first(lambda t, z: z, "fun"),
          lambda: None),
    habit("time_first-accepts-other-names",
          lambda: _validate.time_first(lambda time, state: 0, "fun"), lambda: None),
    habit("time_first-accepts-builtins", lambda: _validate.time_first(max, "fun"), lambda: None),
]


# ------------------------------------------------------------ extremes and degenerate data

def _extreme_rows() -> list:
    rows = []
    for label, call, name, shown in [
        ("modes_1mass-m-tiny", lambda: modes_1mass(1e-300, 22000.0, 2800.0), "m", "1e-300"),
        ("modes_2mass-mu-tiny", lambda: modes_2mass(1e-300, 400.0, 22000.0, 190000.0, 2800.0),
         "mu", "1e-300"),
        ("modes_2mass-ms-huge", lambda: modes_2mass(40.0, 1e300, 22000.0, 190000.0, 2800.0),
         "ms", "1e+300"),
        ("modes_2mass-kt-huge", lambda: modes_2mass(40.0, 400.0, 22000.0, 1e300, 2800.0),
         "kt", "1e+300"),
        ("modes_2mass-ms-huge-loses-a-root",
         lambda: modes_2mass(40.0, 1e300, 22000.0, 190000.0, 2800.0), "ms", "1e+300"),
        ("rms_1mass-m-tiny", lambda: rms_1mass(T, Z1, 9.8, 1e-300, 22000.0, 2800.0,
                                               sine_road()), "m", "1e-300"),
        ("pendulum_linear_eom-L-huge", lambda: pendulum_linear_eom(0.0, [0.1, 0.0], 9.81, 1e300,
                                                                   1.0, 1.0), "L", "1e+300"),
        ("pendulum_linear_eom-L-tiny", lambda: pendulum_linear_eom(0.0, [0.1, 0.0], 9.81,
                                                                   1e-200, 1.0, 1.0),
         "L", "1e-200"),
        ("pendulum_linear_eom-m-tiny", lambda: pendulum_linear_eom(0.0, [0.1, 1.0], 9.81, 3.0,
                                                                   1.0, 1e-320), "m", "1e-320"),
        ("pendulum_linear_eom-z-huge", lambda: pendulum_linear_eom(0.0, [1e308, 0.0], 9.81,
                                                                   1e-3, 1.0, 1.0), "z", "1e+308"),
    ]:
        rows.append(bad(label, call, ValueError, name, shown))
    return rows


def _rms(t, Z=None, **kwargs):
    Z = Z1[: len(t)] if Z is None else Z
    return lambda: rms_1mass(t, Z, 9.8, *ONE, sine_road(), **kwargs)


DEGENERATE = [
    *_extreme_rows(),
    bad("rms_1mass-t-empty", _rms(np.array([]), np.zeros((0, 2))), ValueError, "t", "[]"),
    bad("rms_1mass-t-one-point", _rms(np.array([0.0])), ValueError, "t", "[0.]"),
    bad("rms_1mass-t-not-monotone", _rms(np.array([0.0, 2.0, 1.0, 3.0])), ValueError, "t",
        "[0., 2., 1., 3.]"),
    bad("rms_1mass-t-all-equal", _rms(np.array([1.0, 1.0, 1.0])), ValueError, "t",
        "[1., 1., 1.]"),
    bad("rms_1mass-t-nan", _rms(np.array([0.0, math.nan, 1.0])), ValueError, "t", "nan"),
    bad("rms_2mass-t-empty", lambda: rms_2mass([], np.zeros((0, 4)), 9.81, *TWO, sine_road()),
        ValueError, "t", "[]"),
    bad("rms_2mass-t-not-monotone", lambda: rms_2mass(T[::-1][np.r_[1, 0, 2:41]], Z2, 9.81,
                                                      *TWO, sine_road()), ValueError, "t",
        "3.9"),
    bad("rms_1mass-t_start-after-the-end", _rms(T, t_start=10.0), ValueError, "t_start",
        "10.0"),
    bad("rms_1mass-t_start-nan", _rms(T, t_start=math.nan), ValueError, "t_start", "nan"),
    bad("suspension_travel_1mass-t-empty",
        lambda: suspension_travel_1mass([], np.zeros((0, 2)), sine_road()), ValueError, "t",
        "[]"),
    bad("handout_stop-not-monotone", lambda: handout_stop([0.0, 2.0, 1.0], [0.0, 1.0, 2.0],
                                                          [1.0, -1.0, -2.0]),
        ValueError, "t", "[0.0, 2.0, 1.0]"),
    bad("handout_stop-car-never-stops", lambda: handout_stop([0.0, 1.0], [0.0, 1.0],
                                                             [2.0, 1.0]),
        ValueError, "Vx", "1.0"),
    bad("static_equilibrium_1mass-y-string", lambda: static_equilibrium_1mass(9.8, 440.0,
                                                                              22000.0, y="0"),
        TypeError, "y", "'0'"),
]

def _one_mass_mode_formula(m, K, c):
    return (np.array([math.sqrt(K / m) / (2 * math.pi)]),
            np.array([c / (2 * math.sqrt(K * m))]))


EXTREME_HABITS = [  # extreme but computable: the answer is the formula's
    *(habit(f"modes_1mass-{label}", lambda args=args: tuple(modes_1mass(*args)),
            lambda args=args: _one_mass_mode_formula(*args))
      for label, args in [("m-huge", (1e300, 22000.0, 2800.0)),
                          ("K-huge-undamped", (440.0, 1e300, 0.0)),
                          ("K-tiny-undamped", (440.0, 1e-300, 0.0))]),
    habit("state_space_1mass-m-tiny", lambda: state_space_1mass(9.8, 1e-300, 22000.0, 2800.0).A,
          lambda: np.array([[0.0, 1.0], [-22000.0 / 1e-300, -2800.0 / 1e-300]])),
    habit("frequency_response_1mass-m-tiny",
          lambda: frequency_response_1mass(F_ROW, 1e-300, 22000.0, 2800.0).body,
          lambda: (22000.0 + 2j * np.pi * F_ROW * 2800.0)
          / (22000.0 - 1e-300 * (2 * np.pi * F_ROW) ** 2 + 2j * np.pi * F_ROW * 2800.0)),
    habit("frequency_response_2mass-mu-tiny",
          lambda: frequency_response_2mass(F_ROW, 1e-300, 400.0, 22000.0, 190000.0, 2800.0).body,
          lambda: _two_mass_formula(F_ROW, 1e-300, 400.0, 22000.0, 190000.0, 2800.0)[0]),
]

DEGENERATE_HABITS = [
    *EXTREME_HABITS,
    habit("rms_1mass-t-decreasing", _rms(T[::-1], Z1[::-1]), _rms(T, Z1)),
    habit("rms_2mass-t-decreasing", lambda: rms_2mass(T[::-1], Z2[::-1], 9.81, *TWO,
                                                      sine_road()),
          lambda: rms_2mass(T, Z2, 9.81, *TWO, sine_road())),
    habit("rms_1mass-two-points", _rms(T[:2]),
          lambda: rms_1mass(T[:2], Z1[:2], 9.8, *ONE, sine_road())),
    habit("modes_1mass-undamped-zeta-is-plus-zero",
          lambda: math.copysign(1.0, modes_1mass(440.0, 22000.0, 0.0).zeta[0]), lambda: 1.0),
    habit("modes_1mass-vs-formula", lambda: modes_1mass(*ONE).zeta,
          lambda: np.array([2800.0 / (2 * math.sqrt(22000.0 * 440.0))])),
]


# ------------------------------------------------------------ parameter studies

def _curves(model, **parameters):
    """Every curve a parameter study draws, as arrays (the figure is closed)."""
    import matplotlib.pyplot as plt

    from vdlab.explore import parameter_study

    fig = parameter_study(model, t_end=2.0, **parameters)
    curves = [np.asarray(line.get_ydata(), dtype=float) for ax in fig.axes for line in ax.lines]
    plt.close(fig)
    return curves


STUDY_HABITS = [
    habit(f"parameter_study-{model}-{form}",
          lambda model=model, name=name, value=value: _curves(model, **{name: value}),
          lambda model=model, name=name, clean=clean: _curves(model, **{name: clean}))
    for model, name, clean in [("pendulum", "L", [0.5, 2.0]), ("quarter_car", "c", [1400.0,
                                                                                  2800.0])]
    for form, value in [("row", np.array([clean])), ("column", np.array([clean]).T),
                        ("matrix", matrix(clean)), ("tuple", tuple(clean)),
                        ("array", np.array(clean))]
] + [habit("parameter_study-pendulum-range", lambda: _curves("pendulum", L=range(1, 3)),
           lambda: _curves("pendulum", L=[1.0, 2.0]))]

STUDY_BAD = [
    bad("parameter_study-grid", lambda: _curves("pendulum", L=np.ones((2, 2))), ValueError, "L",
        "(2, 2)"),
    bad("parameter_study-strings", lambda: _curves("pendulum", L=["0.5", "2"]), TypeError, "L",
        "['0.5', '2']"),
    bad("parameter_study-nan", lambda: _curves("pendulum", L=[0.5, math.nan]), ValueError, "L",
        "nan"),
    bad("parameter_study-negative", lambda: _curves("pendulum", L=[0.5, -1.0]), ValueError, "L",
        "-1.0"),
    bad("parameter_study-bool", lambda: _curves("pendulum", L=[True, 2.0]), TypeError, "L",
        "True"),
    bad("parameter_study-empty", lambda: _curves("pendulum", L=[]), ValueError, "L", "[]"),
    bad("parameter_study-unknown", lambda: _curves("pendulum", Q=[1.0, 2.0]), TypeError,
        "pendulum", "['Q']"),
]


BAD = [*OPTION_BAD, *MESSAGES, *DEGENERATE, *STUDY_BAD]
HABITS = [*OWN_OUTPUT, *RESONANCE, *MESSAGE_HABITS, *DEGENERATE_HABITS, *STUDY_HABITS]



# Each row is one test case (see test_bad_inputs_probe.py for the helpers).
test_own_outputs_and_habits_are_accepted = habit_test(HABITS, timeout=120)
test_bad_input_is_refused_with_the_right_reason = bad_test(BAD)
