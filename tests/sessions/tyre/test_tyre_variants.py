"""Session 3's numbers of their own (issue 28, item 2): at both ends of every grid the
lessons of the notebook still hold, and each graded answer is told apart from its slips and
from the handout's answer.

The grids are read from the tables (BRAKING's m, C and T, DRIVING's T), so a grid made
wider than its lessons allow fails here. The references are independent of vdlab: the
handout's slip chain and Magic Formula written out below, integrated by SciPy's Radau at
rtol 1e-10, the momentum invariant m R Vx + J omega = m R V0 + J omega0 + T t for the
stopping times, and the peak slip in closed form. The last test runs vdlab in fresh Pythons
as students whose values lie at the grids' ends, and compares the answers vdlab would check
against with these references.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import subprocess
import sys
from functools import cache

import pytest
from scipy.integrate import solve_ivp

from vdlab import variants
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING

# the handout's wheel and tyre, and the studies the notebook keeps fixed (not varied)
J, R, B, D, V0, T_END = 1.0, 0.3, 0.18, 3000.0, 100 / 3.6, 10.0
HANDOUT = {"m": 300.0, "C": 1.5, "T_brake": -300.0, "T_drive": 500.0}
T_HARD, S_ON, S_OFF, WALKING = -1500.0, 0.05, 0.15, 5 / 3.6  # Extension B's hard stop
RTOL = 0.005  # every Session 3 answer is checked within ±0.5 %
TIGHT = {"method": "Radau", "rtol": 1e-10, "atol": 1e-12}  # (LSODA fails from rest)

GRIDS = {"m": BRAKING["m"].vary, "C": BRAKING["C"].vary, "T_brake": BRAKING["T"].vary,
         "T_drive": DRIVING["T"].vary}


def _ends(name: str) -> tuple[float, float]:
    low, high, _step = GRIDS[name]
    return low, high


# --- the independent model --------------------------------------------------------------


def slip(Vx: float, omega: float) -> float:
    """The handout's if/elseif chain, written out here."""
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def fx(s: float, C: float, b: float = B) -> float:
    """The handout's Magic Formula, fx = -D sin(C atan(B sx))."""
    return -D * math.sin(C * math.atan(b * s))


def _rhs(m, C, torque, b=B):
    def rhs(t, z):
        s = slip(z[1], z[2])
        force = fx(s, C, b)
        return [z[1], force / m, torque(s) / J - R / J * force]
    return rhs


def _event(index: int, level: float = 0.0):
    def crossing(t, z):
        return z[index] - level
    crossing.terminal, crossing.direction = True, -1
    return crossing


@cache
def drive(m, C, T, b=B) -> tuple[float, float, float]:
    """Task 3.1: (x, Vx, omega) after 10 s of the torque T from rest."""
    run = solve_ivp(_rhs(m, C, lambda s: T, b), (0.0, T_END), [0.0, 0.0, 0.0], **TIGHT)
    assert run.status == 0, run.message
    return float(run.y[0, -1]), float(run.y[1, -1]), float(run.y[2, -1])


@cache
def torque_stop(m, C, T, v0=V0, omega0=None, b=B) -> tuple[float, float, float]:
    """The constant torque's stop (t, x) and the first time the wheel turns backwards.

    Car and wheel stop together, so the invariant gives the time; the distance is
    integrated to a microsecond before it (where the slip is 0/0) plus that microsecond's
    half-speed travel."""
    omega0 = v0 / R if omega0 is None else omega0
    t_stop = (m * R * v0 + J * omega0) / abs(T)
    run = solve_ivp(_rhs(m, C, lambda s: T, b), (0.0, t_stop - 1e-6), [0.0, v0, omega0],
                    **TIGHT)
    assert run.status == 0, run.message
    backwards = [t for t, w in zip(run.t, run.y[2], strict=True) if w < 0]
    return t_stop, float(run.y[0, -1] + run.y[1, -1] * 0.5e-6), backwards[0] if backwards \
        else math.inf


@cache
def pad(m, C, T) -> tuple[float, float, float, float, float]:
    """Extension A: the pad's lock (t, x, Vx) by an event, then the skid at fx(1) by hand:
    (t_lock, x_lock, Vx_lock, t_stop, x_stop)."""
    run = solve_ivp(_rhs(m, C, lambda s: T), (0.0, T_END), [0.0, V0, V0 / R],
                    events=_event(2), **TIGHT)
    assert run.status == 1, "the pad never locks"
    t, x, v = float(run.t[-1]), float(run.y[0, -1]), float(run.y[1, -1])
    a = abs(fx(1.0, C)) / m
    return t, x, v, t + v / a, x + v**2 / (2 * a)


def _abs_law(s: float) -> float:
    if s <= S_ON:
        return T_HARD
    return 0.0 if s >= S_OFF else T_HARD * (S_OFF - s) / (S_OFF - S_ON)


@cache
def abs_to_walking(m, C, b=100 * B) -> float:
    """Extension B: the slip-threshold ABS on the hard stop, distance down to 5 km/h."""
    run = solve_ivp(_rhs(m, C, _abs_law, b), (0.0, 600.0), [0.0, V0, V0 / R],
                    events=_event(1, WALKING), **TIGHT)
    assert run.status == 1
    return float(run.y[0, -1])


@cache
def locked_to_walking(m, C) -> float:
    """The pad on the hard stop, slip in percent: to the lock (an event), then the locked
    wheel's skid at fx(1) down to 5 km/h, by hand."""
    run = solve_ivp(_rhs(m, C, lambda s: T_HARD, 100 * B), (0.0, T_END), [0.0, V0, V0 / R],
                    events=_event(2), **TIGHT)
    assert run.status == 1, "the pad never locks on the hard stop"
    x, v = float(run.y[0, -1]), float(run.y[1, -1])
    return x + (v**2 - WALKING**2) / (2 * abs(fx(1.0, C, 100 * B)) / m)


def peak(C: float, scale: float = 100.0) -> float:
    """Where C atan(B scale sx) = pi/2: the Magic Formula's peak slip ratio."""
    return math.tan(math.pi / (2 * C)) / (B * scale)


# --- the answers, their slips (vdlab's answers.py and extensions.py name them) -----------


def answers(m, C, T_brake, T_drive) -> dict[str, dict]:
    """Each graded answer: its right values, the slips per value and for all values at
    once, and the parameters it rests on (at whose ends it must differ from the handout's)."""
    x1, v1, w1 = drive(m, C, T_drive)
    xp, vp, _w = drive(m, C, T_drive, 100 * B)
    t2, x2, _back = torque_stop(m, C, T_brake)
    lock_t, lock_x, lock_v, pad_t, pad_x = pad(m, C, T_brake)
    skid_at_D = (lock_t + lock_v / (D / m), lock_x + lock_v**2 / (2 * D / m))
    return {
        "task3.1_drive": {"right": (x1, v1), "rests_on": ("m", "C", "T_drive"),
                          "slips": ((), (w1 * R,)),
                          "together": ((v1, w1), (xp, vp))},
        "task3.2_stop": {"right": (t2, x2), "rests_on": ("m", "T_brake"),
                         "slips": ((torque_stop(m, C, T_brake, 100.0)[0], pad_t),
                                   (torque_stop(m, C, T_brake, 100.0)[1], pad_x)),
                         "together": (torque_stop(m, C, T_brake, b=100 * B)[:2],
                                      torque_stop(m, C, T_brake, omega0=0.0)[:2])},
        "peak_slip_percent": {"right": (peak(C),), "rests_on": ("C",),
                              "slips": ((peak(C, 1.0),),), "together": ()},
        "friction_stop": {"right": (pad_t, pad_x), "rests_on": ("m", "C", "T_brake"),
                          "slips": ((lock_t, t2, skid_at_D[0]), (lock_x, x2, skid_at_D[1])),
                          "together": ()},
        "abs_threshold_x": {"right": (abs_to_walking(m, C),), "rests_on": ("m",),
                            "slips": ((abs_to_walking(m, C, B), locked_to_walking(m, C)),),
                            "together": ()},
    }


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= RTOL * abs(b)


def _corners(names: tuple[str, ...]):
    """Every combination of the grids' ends of ``names``, the others at the handout's."""
    for ends in itertools.product(*(_ends(n) for n in names)):
        yield {**HANDOUT, **dict(zip(names, ends, strict=True))}


@pytest.mark.timeout(60)
def test_each_grid_holds_the_handout_s_value_and_enough_values_to_tell_classmates_apart():
    for name, grid in GRIDS.items():
        values = variants.grid(*grid)
        assert HANDOUT[name] in values and len(values) >= 20, (name, grid, len(values))


# --- the lessons at every corner of the grids -------------------------------------------


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", list(_corners(("m", "C", "T_drive"))), ids=str)
def test_task_3_1_spins_the_wheel_and_g1_s_percent_drive_rolls(numbers):
    """Task 3.1's lesson: read as a ratio the tyre cannot carry the torque, the wheel spins
    up (its rim far faster than the car) and the car still gets going; G1's: read in percent
    the same torque is carried, the rim only a few % faster than the car."""
    m, C, T = numbers["m"], numbers["C"], numbers["T_drive"]
    assert T / R > abs(fx(1.0, C)), "the tyre could carry the drive: no wheel spin"
    x, Vx, omega = drive(m, C, T)
    assert omega * R > 5 * Vx > 75, (x, Vx, omega)
    _x, Vx_pct, omega_pct = drive(m, C, T, 100 * B)
    assert 0 < omega_pct * R / Vx_pct - 1 < 0.05, (Vx_pct, omega_pct * R)


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", list(_corners(("m", "C", "T_brake"))), ids=str)
def test_task_3_2_and_the_pad_keep_their_lessons(numbers):
    """Task 3.2's lesson: the constant torque turns the wheel backwards early in the stop
    (a motor, not a brake), and car and wheel stop within the handout's 10 s run, early
    enough for Vx < 0 to show before its end (the handout's stop detection needs it).
    Extension A's: the pad locks the wheel long before the car stops and can hold it
    (R |fx(1)| < |T|), and the locked wheel stops the car later than the torque."""
    m, C, T = numbers["m"], numbers["C"], numbers["T_brake"]
    t_stop, _x, t_back = torque_stop(m, C, T)
    assert t_stop <= 9.5 and t_back < 1.0, (t_stop, t_back)
    assert R * abs(fx(1.0, C)) < 0.9 * abs(T)
    t_lock, _x_lock, _v, t_pad, _x_pad = pad(m, C, T)
    assert t_lock < 0.2 * t_stop and t_pad > t_stop + 0.5


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", list(_corners(("m", "C"))), ids=str)
def test_abs_stops_shorter_than_the_locked_wheel_with_the_peak_inside_its_band(numbers):
    """G1/G3 and Extension B's lesson: read in percent the tyre's peak lies inside the ABS
    band (5 % to 15 %), and the student's ABS stops the hard stop shorter than the locked
    wheel; read as a ratio the peak is beyond sx = 1, out of reach."""
    m, C = numbers["m"], numbers["C"]
    assert S_ON < peak(C) < S_OFF and peak(C, 1.0) > 1
    assert abs_to_walking(m, C) < 0.9 * locked_to_walking(m, C)


# --- each answer against its slips and the handout's -------------------------------------


def _ends_one_at_a_time():
    for name in GRIDS:
        for end in _ends(name):
            yield name, {**HANDOUT, name: end}


@pytest.mark.timeout(300)
@pytest.mark.parametrize(("name", "numbers"), list(_ends_one_at_a_time()),
                         ids=lambda v: str(v))
def test_at_each_grid_end_every_answer_is_told_from_its_slips_and_the_handout_s(name, numbers):
    mine = answers(**numbers)
    handout = answers(**HANDOUT)
    for answer, spec in mine.items():
        right = spec["right"]
        for k, slips in enumerate(spec["slips"]):
            for wrong in slips:
                assert not _close(wrong, right[k]), (answer, k, wrong, right[k])
        for wrong in spec["together"]:
            assert not all(_close(a, b) for a, b in zip(wrong, right, strict=True)), \
                (answer, wrong, right)
        if name in spec["rests_on"] and numbers[name] != HANDOUT[name]:
            theirs = handout[answer]["right"]
            assert not all(_close(a, b) for a, b in zip(theirs, right, strict=True)), \
                f"{answer}: at {name} = {numbers[name]} the handout's {theirs} passes"


# --- vdlab, run as students at the grids' ends, checks against these ---------------------

_PROBE = """
import json
import vdlab.exercises
from vdlab.exercises._answers import REGISTRY, right_values
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING
print(json.dumps({"numbers": {"m": BRAKING["m"].default, "C": BRAKING["C"].default,
                              "T_brake": BRAKING["T"].default, "T_drive": DRIVING["T"].default},
                  "answers": {n: right_values(REGISTRY[n]) for n in %r}}))
"""
COURSE = "vdlab-tyre-variants-test"


def _students_at_the_ends(monkeypatch) -> list[str]:
    """Students of COURSE who, between them, have every end of every grid."""
    monkeypatch.setenv(variants.KEY, COURSE)
    table = {"m": ("m", GRIDS["m"]), "C": ("C", GRIDS["C"]),
             "T_brake": ("T", GRIDS["T_brake"]), "T_drive": ("T", GRIDS["T_drive"])}
    wanted = {(name, end) for name in GRIDS for end in _ends(name)}
    chosen = []
    for k in range(20000):
        who = f"student{k}"
        has = {(name, variants.pick(p, grid, who)) for name, (p, grid) in table.items()}
        if has & wanted:
            chosen.append(who)
            wanted -= has
        if not wanted:
            return chosen
    raise AssertionError(f"no student has {wanted}")


@pytest.mark.timeout(600)
def test_vdlab_checks_each_student_at_the_ends_against_their_own_numbers(monkeypatch):
    names = list(answers(**HANDOUT))
    clean = {k: v for k, v in os.environ.items()
             if k not in (variants.KEY, variants.STUDENT, variants.HUB_USER)}
    seen = {name: set() for name in GRIDS}
    for who in _students_at_the_ends(monkeypatch):
        env = {**clean, "MPLBACKEND": "Agg", variants.KEY: COURSE, variants.STUDENT: who}
        done = subprocess.run([sys.executable, "-c", _PROBE % (names,)], capture_output=True,
                              text=True, env=env, timeout=300, check=True)
        out = json.loads(done.stdout)
        numbers = out["numbers"]
        for name, value in numbers.items():
            seen[name].add(value)
        expected = answers(**numbers)
        for answer, values in out["answers"].items():
            assert values == pytest.approx(expected[answer]["right"], rel=1e-5), (who, answer)
    for name in GRIDS:
        assert set(_ends(name)) <= seen[name], (name, seen[name])


_PROGRAMS = """
import json
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from vdlab import ode45
from vdlab.exercises import check_program
from vdlab.sessions.tyre.tyre import BRAKING

def tyre_forces_eom(t, z, m, J, R, B, C, D, T):  # a student's, the handout's equations
    Vx, omega = z[1], z[2]
    wR = omega * R
    if Vx == wR:
        sx = 0.0
    elif Vx * omega < 0:
        sx = (Vx - wR) / abs(Vx)
    else:
        sx = (Vx - wR) / max(abs(Vx), abs(wR))
    fx = -D * np.sin(C * np.arctan(B * sx))
    return np.array([Vx, fx / m, T / J - (R / J) * fx])

def program(numbers):
    p = {**BRAKING.defaults(), **numbers}
    t, Z = ode45(lambda t, z: tyre_forces_eom(t, z, *(p[k] for k in "m J R B C D T".split())),
                 [0, 10], [0.0, p["V0"], p["V0"] / p["R"]])
    fig, axs = plt.subplots(3, 1, sharex=True)
    for k, label in enumerate(["x (m)", "Vx (m/s)", "omega (rad/s)"]):
        axs[k].plot(t, Z[:, k])
        axs[k].set_ylabel(label)
    axs[2].set_xlabel("t (s)")
    return check_program("tyre_task3_2", t, Z, fig)

mine = program({})
theirs = program({k: BRAKING[k].handout for k in "mCT"})
print(json.dumps([mine.passed, mine.message, theirs.passed, theirs.message]))
"""


@pytest.mark.timeout(600)
def test_task_3_2_s_program_with_the_handout_s_numbers_is_told_so(monkeypatch):
    """A student of their own who runs Task 3.2's program with the handout's m, C and T is
    told that these are the handout's numbers, not theirs; their own numbers pass."""
    monkeypatch.setenv(variants.KEY, COURSE)
    who = next(f"student{k}" for k in range(1000)
               if variants.pick("T", GRIDS["T_brake"], f"student{k}") != HANDOUT["T_brake"]
               and variants.pick("m", GRIDS["m"], f"student{k}") != HANDOUT["m"])
    clean = {k: v for k, v in os.environ.items()
             if k not in (variants.KEY, variants.STUDENT, variants.HUB_USER)}
    env = {**clean, "MPLBACKEND": "Agg", variants.KEY: COURSE, variants.STUDENT: who}
    done = subprocess.run([sys.executable, "-c", _PROGRAMS], capture_output=True, text=True,
                          env=env, timeout=500, check=True)
    mine_passed, mine, theirs_passed, theirs = json.loads(done.stdout)
    assert mine_passed, mine
    assert not theirs_passed and "the handout's numbers" in theirs and "not yours" in theirs, \
        theirs
