"""Vectors of frequencies, times, slips and angles in every shape a MATLAB user passes.

Two rules (vdlab._validate's shape normaliser, documented there):

* elementwise functions of f, n, sx, Vx, omega, theta or t (frequency responses,
  ISO 8608 spectra, the Magic Formula, slip ratios, pendulum positions, energy,
  period, roads) take a number, a list, a 1-D array, a row (1, n), a column
  (n, 1), an np.matrix or a grid, and answer in the same shape (an np.matrix
  gives a plain array; a number gives a number or 0-d array);
* functions of a trajectory (t with Z: suspension travel, body acceleration,
  RMS measures, the handout's stop, animations) take t as any vector, row,
  column or np.matrix and answer one value per time, 1-D.

Each `habit` row is checked against the same call with a clean 1-D array
(reshaped to the input's shape), or against the formula written here; each
`bad` row must name the argument and show its value or shape.
"""

from __future__ import annotations

import math

import numpy as np
from test_bad_inputs_probe import bad, bad_test, habit, habit_test, matrix

from vdlab import (
    body_acceleration,
    frequency_response_1mass,
    frequency_response_2mass,
    iso8608_road,
    pendulum_energy,
    pendulum_period,
    pendulum_xy,
    quarter_1mass_eom,
    rms_1mass,
    rms_2mass,
    sine_road,
    step_road,
    suspension_travel_1mass,
    suspension_travel_2mass,
)
from vdlab.animate import pendulum_animation, quarter_car_animation, wheel_animation
from vdlab.sessions.quarter_car.roads import iso8608_psd
from vdlab.sessions.tyre.tyre import handout_stop, magic_formula, slip_ratio

ONE = (440.0, 22000.0, 2800.0)  # m, K, c
TWO = (40.0, 400.0, 22000.0, 190000.0, 2800.0)  # mu, ms, K, kt, c
RANDOM = iso8608_road("C", 20.0, 10.0, seed=3)
SMOOTH_STEP = step_road(rise_time=0.5)


# ------------------------------------------------------------ elementwise functions


def _forms(values: list[float]) -> dict:
    """Every way a MATLAB user writes the same numbers: name -> value."""
    v = np.array(values)
    return {
        "list": list(values),
        "tuple": tuple(values),
        "row": v[None, :],
        "column": v[:, None],
        "matrix-row": matrix(v),
        "matrix-column": matrix(v).T,
        "grid": v.reshape(2, -1),
        "float32": v.astype(np.float32),
        "number": float(values[1]),
        "numpy-number": np.float64(values[1]),
        "0-d-array": np.array(values[1]),
        "one-element-list": [values[1]],
    }


def _reshaped(result, shape):
    """A result of the clean 1-D call, in the shape the input had."""
    if isinstance(result, tuple):
        return tuple(_reshaped(r, shape) for r in result)
    if hasattr(result, "__dataclass_fields__"):
        fields = {k: _reshaped(getattr(result, k), shape) for k in result.__dataclass_fields__}
        return type(result)(**fields)
    if result is None:
        return None
    return np.asarray(result).reshape(shape)


def _flat(value) -> np.ndarray:
    return np.asarray(value, dtype=float).ravel()


def elementwise_rows(label: str, func, values: list[float]) -> list:
    rows = []
    for form, value in _forms(values).items():
        shape = np.shape(value)
        if form == "one-element-list":
            shape = (1,)

        def reference(func=func, value=value, shape=shape):
            return _reshaped(func(_flat(value)), shape)

        rows.append(habit(f"{label}-{form}", lambda func=func, value=value: func(value),
                          reference))
    return rows


ELEMENTWISE = {
    "frequency_response_1mass": (lambda f: frequency_response_1mass(f, *ONE),
                                 [0.0, 0.5, 1.1, 3.0, 11.0, 20.0]),
    "frequency_response_1mass-undamped": (lambda f: frequency_response_1mass(f, 440.0, 22000.0,
                                                                             0.0),
                                          [0.0, 0.5, 1.1, 3.0, 11.0, 20.0]),
    "frequency_response_2mass": (lambda f: frequency_response_2mass(f, *TWO),
                                 [0.0, 0.5, 1.1, 3.0, 11.0, 20.0]),
    "iso8608_psd": (lambda n: iso8608_psd("C", n), [0.05, 0.1, 0.5, 1.0, 2.0, 2.5]),
    "magic_formula": (lambda s: magic_formula(s, 0.18, 1.5, 3000.0),
                      [-0.5, -0.1, 0.0, 0.05, 0.3, 1.0]),
    "magic_formula-percent": (lambda s: magic_formula(s, 0.18, 1.5, 3000.0, 0.5,
                                                      slip="percent"),
                              [-0.5, -0.1, 0.0, 0.05, 0.3, 1.0]),
    "slip_ratio-Vx": (lambda v: slip_ratio(v, 50.0, 0.3), [0.0, 5.0, 14.0, 15.0, 20.0, -3.0]),
    "slip_ratio-omega": (lambda w: slip_ratio(20.0, w, 0.3),
                         [0.0, 20.0, 50.0, 66.7, -10.0, 100.0]),
    "pendulum_xy": (lambda th: pendulum_xy(th, 3.0), [-1.0, -0.3, 0.0, 0.2, 1.0, 3.0]),
    "pendulum_period": (lambda th: pendulum_period(th, 9.81, 3.0),
                        [-1.0, -0.3, 0.0, 0.2, 1.0, 3.0]),
    "pendulum_energy": (lambda th: pendulum_energy(th, th, 9.81, 3.0, 1.0),
                        [-1.0, -0.3, 0.0, 0.2, 1.0, 3.0]),
    "sine_road": (sine_road(), [0.0, 0.5, 1.9, 2.2, 2.4, 7.0]),
    "step_road": (SMOOTH_STEP, [0.0, 0.5, 1.9, 2.2, 2.4, 7.0]),
    "iso8608_road": (RANDOM, [0.0, 0.5, 1.9, 2.2, 2.4, 7.0]),
}

# Formulas written here, independently of vdlab, for MATLAB-shaped inputs.
F_ROW = np.array([[0.0, 0.5, 1.1, 3.0, 11.0]])


def _one_mass_formula(f, m, K, c):
    w = 2 * np.pi * np.asarray(f, dtype=float)
    return (K + 1j * w * c) / (K - m * w**2 + 1j * w * c)


def _two_mass_formula(f, mu, ms, K, kt, c):
    """xs, xu per metre of road from the two force balances, solved by Cramer's rule."""
    w = 2 * np.pi * np.asarray(f, dtype=float)
    k = K + 1j * w * c
    a11, a12, a22 = k - ms * w**2, -k, k + kt - mu * w**2
    det = a11 * a22 - a12 * a12
    return -a12 * kt / det, a11 * kt / det


FORMULAS = [
    habit("frequency_response_1mass-row-vs-formula",
          lambda: frequency_response_1mass(F_ROW, *ONE).body,
          lambda: _one_mass_formula(F_ROW, *ONE)),
    habit("frequency_response_1mass-column-travel-vs-formula",
          lambda: frequency_response_1mass(F_ROW.T, *ONE).travel,
          lambda: _one_mass_formula(F_ROW.T, *ONE) - 1),
    habit("frequency_response_1mass-matrix-acc-vs-formula",
          lambda: frequency_response_1mass(matrix(F_ROW), *ONE).body_acc,
          lambda: -(2 * np.pi * F_ROW) ** 2 * _one_mass_formula(F_ROW, *ONE)),
    habit("frequency_response_2mass-row-vs-formula",
          lambda: frequency_response_2mass(F_ROW, *TWO).body,
          lambda: _two_mass_formula(F_ROW, *TWO)[0]),
    habit("frequency_response_2mass-column-tyre-vs-formula",
          lambda: frequency_response_2mass(F_ROW.T, *TWO).tyre,
          lambda: _two_mass_formula(F_ROW.T, *TWO)[1] - 1),
    habit("frequency_response_2mass-matrix-travel-vs-formula",
          lambda: frequency_response_2mass(matrix(F_ROW), *TWO).travel,
          lambda: np.subtract(*_two_mass_formula(F_ROW, *TWO))),
    habit("magic_formula-row-vs-formula",
          lambda: magic_formula(np.array([[0.1, 0.5, 1.0]]), 0.18, 1.5, 3000.0),
          lambda: -3000.0 * np.sin(1.5 * np.arctan(0.18 * np.array([[0.1, 0.5, 1.0]])))),
    habit("iso8608_psd-column-vs-formula",
          lambda: iso8608_psd("D", np.array([[0.05], [0.5]])),
          lambda: 16 * 4.0**3 * 1e-6 * (np.array([[0.05], [0.5]]) / 0.1) ** -2),
    habit("pendulum_xy-matrix-vs-formula", lambda: pendulum_xy(matrix([[0.2, 1.0]]), 2.0),
          lambda: (2.0 * np.sin(np.array([[0.2, 1.0]])), -2.0 * np.cos(np.array([[0.2, 1.0]])))),
]


# ------------------------------------------------------------ trajectories

T = np.linspace(0.0, 4.0, 41)
Z1 = np.column_stack([0.01 * np.sin(3 * T) - 0.2, 0.03 * np.cos(3 * T)])
Z2 = np.column_stack([Z1, 0.5 * Z1])
Z3 = np.column_stack([10 * T - 1.5 * T**2, 10 - 3 * T, (10 - 3.1 * T) / 0.3])
THETA = 0.5 * np.cos(2 * T)


def _eom(t, z):
    return quarter_1mass_eom(t, z, 9.8, *ONE)


TRAJECTORY = {  # name: (function of t, the clean t)
    "suspension_travel_1mass": lambda t: suspension_travel_1mass(t, Z1, sine_road()),
    "body_acceleration": lambda t: body_acceleration(t, Z1, _eom),
    "rms_1mass": lambda t: rms_1mass(t, Z1, 9.8, *ONE, sine_road()),
    "rms_2mass": lambda t: rms_2mass(t, Z2, 9.81, *TWO, SMOOTH_STEP),
    "rms_2mass-t_start": lambda t: rms_2mass(t, Z2, 9.81, *TWO, SMOOTH_STEP, t_start=1.0),
    "handout_stop-t": lambda t: handout_stop(t, Z3[:, 0], Z3[:, 1]),
    "quarter_car_animation": lambda t: quarter_car_animation(t, Z1, sine_road()),
    "wheel_animation": lambda t: wheel_animation(t, Z3, 0.3),
    "pendulum_animation-t": lambda t: pendulum_animation(THETA, THETA, t, *pendulum_xy(THETA, 3)),
}
T_FORMS = {
    "list": list(T), "tuple": tuple(T), "row": T[None, :], "column": T[:, None],
    "matrix-row": matrix(T), "matrix-column": matrix(T).T,
}


def trajectory_rows() -> list:
    rows = []
    for label, func in TRAJECTORY.items():
        for form, value in T_FORMS.items():
            rows.append(habit(f"{label}-t-{form}", lambda func=func, value=value: func(value),
                              lambda func=func: func(T)))
    return rows


def _columns(a: np.ndarray) -> dict:
    """A state or series as MATLAB users hold it: lists, np.matrix, an (N, 1) column."""
    forms = {"list": a.tolist(), "matrix": matrix(a)}
    if a.ndim == 1:
        forms |= {"column": a[:, None], "row": a[None, :], "matrix-column": matrix(a).T}
    return forms


STATE_FUNCS = {  # functions of one array argument besides t, and its clean value
    "suspension_travel_1mass-Z": (lambda Z: suspension_travel_1mass(T, Z, sine_road()), Z1),
    "suspension_travel_2mass-Z": (suspension_travel_2mass, Z2),
    "body_acceleration-Z": (lambda Z: body_acceleration(T, Z, _eom), Z1),
    "rms_1mass-Z": (lambda Z: rms_1mass(T, Z, 9.8, *ONE, sine_road()), Z1),
    "rms_2mass-Z": (lambda Z: rms_2mass(T, Z, 9.81, *TWO, SMOOTH_STEP), Z2),
    "quarter_car_animation-Z": (lambda Z: quarter_car_animation(T, Z, sine_road()), Z2),
    "wheel_animation-Z": (lambda Z: wheel_animation(T, Z, 0.3), Z3),
    "handout_stop-x": (lambda x: handout_stop(T, x, Z3[:, 1]), Z3[:, 0]),
    "handout_stop-Vx": (lambda v: handout_stop(T, Z3[:, 0], v), Z3[:, 1]),
    "pendulum_animation-theta": (
        lambda th: pendulum_animation(th, THETA, T, *pendulum_xy(THETA, 3)), THETA),
    "pendulum_animation-x": (
        lambda x: pendulum_animation(THETA, THETA, T, x, -3 * np.cos(THETA)), 3 * np.sin(THETA)),
}


def state_rows() -> list:
    rows = []
    for label, (func, clean) in STATE_FUNCS.items():
        for form, value in _columns(clean).items():
            rows.append(habit(f"{label}-{form}", lambda func=func, value=value: func(value),
                              lambda func=func, clean=clean: func(clean)))
    return rows


def _handout_pendulum_columns():
    """The handout's call with MATLAB's columns Z(:, 1), Z(:, 2): every series (N, 1)."""
    x, y = pendulum_xy(THETA, 3.0)
    return pendulum_animation(THETA[:, None], THETA[:, None], T[:, None], x[:, None], y[:, None])


HABITS = [
    *(row for label, (func, values) in ELEMENTWISE.items()
      for row in elementwise_rows(label, func, values)),
    *FORMULAS,
    *trajectory_rows(),
    *state_rows(),
    habit("pendulum_animation-all-columns", _handout_pendulum_columns,
          lambda: pendulum_animation(THETA, THETA, T, *pendulum_xy(THETA, 3.0))),
]


# ------------------------------------------------------------ shapes that are wrong

def _fr1(f):
    return lambda: frequency_response_1mass(f, *ONE)


def _fr2(f):
    return lambda: frequency_response_2mass(f, *TWO)


def frequency_rows(label: str, make) -> list:
    return [
        bad(f"{label}-f-string", make("1.5"), TypeError, "f", "'1.5'"),
        bad(f"{label}-f-strings", make(["1", "2"]), TypeError, "f", "['1', '2']"),
        bad(f"{label}-f-bool", make(True), TypeError, "f", "True"),
        bad(f"{label}-f-bool-in-list", make([True, 2.0]), TypeError, "f", "[True, 2.0]"),
        bad(f"{label}-f-complex", make(1j), TypeError, "f", "1j"),
        bad(f"{label}-f-nan", make([1.0, math.nan]), ValueError, "f", "nan"),
        bad(f"{label}-f-inf", make(math.inf), ValueError, "f", "inf"),
        bad(f"{label}-f-negative", make(-1.0), ValueError, "f", "-1.0"),
        bad(f"{label}-f-negative-row", make(np.array([[-1.0, 2.0]])), ValueError, "f", "-1."),
        bad(f"{label}-f-None", make(None), TypeError, "f", "None"),
        bad(f"{label}-f-dict", make({"f": 1.0}), TypeError, "f", "{'f': 1.0}"),
        bad(f"{label}-f-ragged", make([1.0, [2.0, 3.0]]), TypeError, "f", "[1.0, [2.0, 3.0]]"),
    ]


def trajectory_bad_rows() -> list:
    grid = T[:40].reshape(2, 20)
    cube = T[:40].reshape(2, 4, 5)
    short = T[:-1]
    rows = []
    for label, func in TRAJECTORY.items():
        rows += [
            bad(f"{label}-t-grid", lambda func=func: func(grid), ValueError, "t", "(2, 20)"),
            bad(f"{label}-t-3-d", lambda func=func: func(cube), ValueError, "t", "(2, 4, 5)"),
            bad(f"{label}-t-one-short", lambda func=func: func(short), ValueError, "t", "(40,)"),
            bad(f"{label}-t-strings", lambda func=func: func(["0", "1"]), TypeError, "t",
                "['0', '1']"),
        ]
    return rows


def state_bad_rows() -> list:
    rows = []
    for label, (func, clean) in STATE_FUNCS.items():
        name = label.rsplit("-", 1)[1]
        if clean.ndim == 2:  # Z with one row per time: given transposed, or one column short
            rows += [
                bad(f"{label}-transposed", lambda func=func, c=clean: func(c.T), ValueError,
                    name, str(clean.T.shape)),
                bad(f"{label}-a-column-short", lambda func=func, c=clean: func(c[:, :-1]),
                    ValueError, name, str(clean[:, :-1].shape)),
            ]
        else:
            rows.append(bad(f"{label}-grid", lambda func=func, c=clean: func(c[:40].reshape(2, 20)),
                            ValueError, name, "(2, 20)"))
    return rows


BAD = [
    *frequency_rows("frequency_response_1mass", _fr1),
    *frequency_rows("frequency_response_2mass", _fr2),
    bad("iso8608_psd-n-zero", lambda: iso8608_psd("C", 0.0), ValueError, "n", "0.0"),
    bad("iso8608_psd-n-negative-column", lambda: iso8608_psd("C", np.array([[0.1], [-1.0]])),
        ValueError, "n", "-1."),
    bad("iso8608_psd-n-string", lambda: iso8608_psd("C", "0.1"), TypeError, "n", "'0.1'"),
    bad("magic_formula-sx-string", lambda: magic_formula("0.1", 0.18, 1.5, 3000.0), TypeError,
        "sx", "'0.1'"),
    bad("magic_formula-sx-None", lambda: magic_formula(None, 0.18, 1.5, 3000.0), TypeError,
        "sx", "None"),
    bad("magic_formula-sx-nan-row", lambda: magic_formula(np.array([[0.1, math.nan]]), 0.18,
                                                         1.5, 3000.0), ValueError, "sx", "nan"),
    bad("slip_ratio-row-and-column-of-other-lengths",
        lambda: slip_ratio(np.zeros((1, 3)), np.zeros((2, 1)) + np.zeros((2, 2)), 0.3),
        ValueError, "omega", "(2, 2)"),
    bad("pendulum_energy-row-and-column", lambda: pendulum_energy(THETA, THETA[:, None], 9.81,
                                                                  3.0, 1.0),
        ValueError, "theta_dot", "(41, 1)"),
    bad("pendulum_energy-different-lengths", lambda: pendulum_energy(THETA, THETA[:-1], 9.81,
                                                                     3.0, 1.0),
        ValueError, "theta_dot", "(40,)"),
    *trajectory_bad_rows(),
    *state_bad_rows(),
]



# Each row is one test case (see test_bad_inputs_probe.py for the helpers).
test_matlab_shapes_give_the_clean_answer = habit_test(HABITS, timeout=60)
test_wrong_shapes_are_refused_by_name = bad_test(BAD)
