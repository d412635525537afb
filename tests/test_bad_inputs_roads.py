"""Roads written one time at a time, and roads that are wrong, in every function that takes one.

A road a student writes for ode45 and the equations of motion is called with
one time: ``return (0.15, 0.) if t > 2 else (0., 0.)``, ``math.sin(t)``. The
functions that need the road at many times at once (suspension travel, RMS
measures, the animation) must give the same answer as with vdlab's vectorised
road of the same shape (vdlab._validate.road_on_times: try the road on the
array, fall back to one call per time). A road that cannot give two numbers
is refused with a message that names the road and shows what it returned.
"""

from __future__ import annotations

import math

import numpy as np
from test_bad_inputs_probe import bad, bad_test, habit, habit_test

from vdlab import rms_1mass, rms_2mass, sine_road, step_road, suspension_travel_1mass
from vdlab.animate import quarter_car_animation

T = np.linspace(0.0, 5.0, 51)
Z1 = np.column_stack([0.01 * np.sin(3 * T) - 0.2, 0.03 * np.cos(3 * T)])
Z2 = np.column_stack([Z1, 0.5 * Z1])
ONE = (9.8, 440.0, 22000.0, 2800.0)
TWO = (9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0)


# Roads a student writes for one time at a time, each with vdlab's road of the same shape.
def step_if(t):
    return (0.15, 0.0) if t > 2 else (0.0, 0.0)


def step_list(t):
    if t > 2:
        return [0.15, 0]
    return [0, 0]


def sine_math(t):
    return 0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t)


def sine_float(t):
    t = float(t)  # only works for one time
    return np.float64(0.1 * np.sin(np.pi * t)), np.float64(0.1 * np.pi * np.cos(np.pi * t))


def step_max(t):
    return 0.15 * min(1.0, max(0.0, (t - 2) / 0.5)), (0.3 if 2 < t < 2.5 else 0.0)


def ramp(t):
    return (0.15 * min(1.0, max(0.0, (t - 2) / 0.5)),
            np.where((t > 2) & (t < 2.5), 0.3, 0.0))  # a mix: only the ydot part is vectorised


def step_all(t):
    """Looks vectorised but is not: np.all of an array of times is one answer for all."""
    return (0.15 if np.all(np.asarray(t) > 2) else 0.0), 0.0


def flat(t):
    return 0.0, 0.0


def sine_array(t):
    return np.array([0.1 * np.sin(np.pi * t), 0.1 * np.pi * np.cos(np.pi * t)])


class LinearRamp:
    """A road written as a class, vectorised with np.where: the reference for step_max."""

    breakpoints = (2.0, 2.5)

    def __call__(self, t):
        t = np.asarray(t, dtype=float)
        y = 0.15 * np.clip((t - 2) / 0.5, 0.0, 1.0)
        return y, np.where((t > 2) & (t < 2.5), 0.3, 0.0)


def bump_from_zero(t):
    """A road only defined from t = 0 (math.sqrt): the animation draws it from before t = 0."""
    return 0.05 * math.sqrt(t), (0.025 / math.sqrt(t) if t > 0 else 0.0)


class BumpFromZero:
    """bump_from_zero vectorised, and flat (its value at t = 0) before the start."""

    def __call__(self, t):
        t = np.maximum(np.asarray(t, dtype=float), 0.0)
        rate = np.divide(0.025, np.sqrt(t), out=np.zeros_like(t), where=t > 0)
        return 0.05 * np.sqrt(t), rate


STUDENT_ROADS = {  # name: (the student's road, vdlab's or a vectorised one of the same shape)
    "step-if-else": (step_if, step_road()),
    "step-returns-list": (step_list, step_road()),
    "sine-math": (sine_math, sine_road()),
    "sine-float-of-t": (sine_float, sine_road()),
    "ramp-min-max": (step_max, LinearRamp()),
    "ramp-half-vectorised": (ramp, LinearRamp()),
    "step-np-all": (step_all, step_road()),
    "flat-constant-tuple": (flat, sine_road(amplitude=0.0)),
    "sine-as-one-array": (sine_array, sine_road()),
    "np-vectorize": (np.vectorize(step_if), step_road()),
}

USERS = {  # every function that needs a road at many times
    "rms_1mass": lambda road: rms_1mass(T, Z1, *ONE, road),
    "rms_1mass-t_start": lambda road: rms_1mass(T, Z1, *ONE, road, t_start=2.5),
    "rms_2mass": lambda road: rms_2mass(T, Z2, *TWO, road),
    "suspension_travel_1mass": lambda road: suspension_travel_1mass(T, Z1, road),
    "quarter_car_animation-1": lambda road: quarter_car_animation(T, Z1, road),
    "quarter_car_animation-2": lambda road: quarter_car_animation(T, Z2, road),
}

HABITS = [
    habit(f"{user}-{name}", lambda use=use, road=road: use(road),
          lambda use=use, ref=ref: use(ref))
    for user, use in USERS.items()
    for name, (road, ref) in STUDENT_ROADS.items()
] + [
    habit(f"quarter_car_animation-{n}-road-from-t-0-only",
          lambda Z=Z: quarter_car_animation(T, Z, bump_from_zero),
          lambda Z=Z: quarter_car_animation(T, Z, BumpFromZero()))
    for n, Z in ((1, Z1), (2, Z2))
]


# Roads that are wrong: each user must refuse them, naming the road and what it gave.
def one_number(t):
    return 0.1


def three_numbers(t):
    return 0.1, 0.0, 0.0


def strings(t):
    return "0.1", "0"


def nothing(t):
    return None


def nan_height(t):
    return math.nan, 0.0


def inf_rate(t):
    return 0.0, math.inf


def as_dict(t):
    return {"y": 0.0, "ydot": 0.0}


def wrong_length(t):
    return np.zeros(3), np.zeros(3)


def complex_height(t):
    return 0.1j, 0.0


def bool_height(t):
    return True, 0.0


BAD_ROADS = [  # (name, road, exception, what the message shows)
    ("one-number", one_number, TypeError, "0.1"),
    ("three-numbers", three_numbers, TypeError, "(0.1, 0.0, 0.0)"),
    ("strings", strings, TypeError, "'0.1'"),
    ("returns-None", nothing, TypeError, "None"),
    ("nan-height", nan_height, ValueError, "nan"),
    ("inf-rate", inf_rate, ValueError, "inf"),
    ("dict", as_dict, TypeError, "{'y': 0.0, 'ydot': 0.0}"),
    ("wrong-length-arrays", wrong_length, TypeError, "array([0., 0., 0.])"),
    ("complex-height", complex_height, TypeError, "0.1j"),
    ("bool-height", bool_height, TypeError, "True"),
    ("not-a-function-number", 0.15, TypeError, "0.15"),
    ("not-a-function-string", "step", TypeError, "'step'"),
    ("not-a-function-None", None, TypeError, "None"),
    ("takes-no-time", lambda: (0.0, 0.0), TypeError, "road"),
]

BAD = [
    bad(f"{user}-road-{name}", lambda use=use, road=road: use(road), exc, "road", shown)
    for user, use in USERS.items()
    for name, road, exc, shown in BAD_ROADS
]



# Each row is one test case (see test_bad_inputs_probe.py for the helpers).
test_a_road_for_one_time_works_everywhere = habit_test(HABITS, timeout=60)
test_a_wrong_road_is_refused_by_name = bad_test(BAD)
