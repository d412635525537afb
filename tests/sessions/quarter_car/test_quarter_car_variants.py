"""Session 2 with numbers of their own (issue 28, item 2): K, c and kt vary by student.

At the ends of every grid (and at every corner of the three), the lessons the notebook
draws still hold, every graded answer moves off the handout's, and the checks still tell
the right answer from each of its slips. References are SciPy's (DOP853 at tight
tolerances), numpy's eigenvalues and solves, and the closed-form rest positions, never
vdlab's models. The grids are read from the tables, so a grid made wider is tested at its
new ends. Students with given numbers are found by searching vdlab.variants.pick; their
checks run in a fresh Python with the course key and the student set (the tables pick the
values once per process).
"""

from __future__ import annotations

import itertools
import json
import math
import os
import subprocess
import sys
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab import variants
from vdlab.exercises._answers import REGISTRY
from vdlab.exercises.program import PROGRAMS
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_1MASS, PARAMETERS_2MASS

TESTS = Path(__file__).resolve().parents[2]
KEY = "vdlab-test-course"
ONE = {p: PARAMETERS_1MASS[p].handout for p in PARAMETERS_1MASS}  # g 9.8, m 440
TWO = {p: PARAMETERS_2MASS[p].handout for p in PARAMETERS_2MASS}  # g 9.81, mu 40, ms 400
VARIED = {"K": PARAMETERS_2MASS["K"].vary, "c": PARAMETERS_2MASS["c"].vary,
          "kt": PARAMETERS_2MASS["kt"].vary}
HANDOUT = {p: TWO[p] for p in VARIED}
H, T_STEP, RISE = 0.15, 2.0, 0.01  # the step road: height [m], time [s], Task 2.3's rise [s]


def _ends(p: str) -> tuple[float, float]:
    low, high, _step = VARIED[p]
    return low, high


CORNERS = [dict(zip(VARIED, values, strict=True))
           for values in itertools.product(*(_ends(p) for p in VARIED))]
ENDS = [{**HANDOUT, p: end} for p in VARIED for end in _ends(p) if end != HANDOUT[p]]


def _name(numbers: dict) -> str:
    return ",".join(f"{p}={v:g}" for p, v in numbers.items())


def test_the_session_varies_k_c_and_kt_on_grids_that_hold_the_handout_s_values():
    assert PARAMETERS_1MASS["K"].vary == VARIED["K"] and PARAMETERS_1MASS["c"].vary == VARIED["c"]
    for p, grid in VARIED.items():
        values = variants.grid(*grid)
        assert HANDOUT[p] in values and len(values) >= 11, (p, grid)
    assert all(PARAMETERS_2MASS[p].vary is None for p in ("g", "mu", "ms"))
    assert all(PARAMETERS_1MASS[p].vary is None for p in ("g", "m"))  # m = ms + mu kept


# --- the references -------------------------------------------------------------------

def _ramp(t: float, tau: float) -> tuple[float, float]:
    """The step road rising along a half-cosine over tau (tau = 0: the step with ydot = 0)."""
    if t <= T_STEP:
        return 0.0, 0.0
    if tau == 0 or t >= T_STEP + tau:
        return H, 0.0
    phase = math.pi * (t - T_STEP) / tau
    return 0.5 * H * (1 - math.cos(phase)), 0.5 * H * math.pi / tau * math.sin(phase)


def _sine(t: float) -> tuple[float, float]:
    return 0.1 * math.sin(math.pi * t), 0.1 * math.pi * math.cos(math.pi * t)


def _one_mass(K: float, c: float, road, cuts=(T_STEP,), drop_ydot: bool = False):
    """(rhs, [(t0, t1, dense solution)]) of the one-mass body from z0 = 0 to 10 s."""
    g, m = ONE["g"], ONE["m"]

    def rhs(t, z):
        y, ydot = road(t)
        return [z[1], -g - K / m * (z[0] - y) - c / m * (z[1] - (0.0 if drop_ydot else ydot))]

    pieces, z = [], [0.0, 0.0]
    for a, b in itertools.pairwise([0.0, *cuts, 10.0]):
        sol = solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-10, atol=1e-12,
                        dense_output=True)
        pieces.append((a, b, sol.sol))
        z = list(sol.y[:, -1])
    return rhs, pieces


@cache
def one_mass_peak(K: float, c: float, tau: float = RISE, *, drop_ydot: bool = False,
                  sine: bool = False, c_model: float | None = None) -> float:
    """The one-mass body's largest acceleration after the step [m/s^2] (Task 2.3's a_peak_1
    and its slips), sampled every 5 us inside a ramp and every 1 ms after it."""
    road = _sine if sine else (lambda t: _ramp(t, tau))
    cuts = (T_STEP,) if sine or tau == 0 else (T_STEP, T_STEP + tau)
    rhs, pieces = _one_mass(K, c if c_model is None else c_model, road, cuts, drop_ydot)
    best = -math.inf
    for a, b, sol in pieces:
        if a >= T_STEP:
            t = np.linspace(a, b, max(2001, int((b - a) / 1e-3)))[1:]
            best = max(best, max(rhs(tk, zk)[1] for tk, zk in zip(t, sol(t).T, strict=True)))
    return best


def _two_rhs(K: float, c: float, kt: float, road):
    g, mu, ms = TWO["g"], TWO["mu"], TWO["ms"]

    def rhs(t, z):
        y = road(t)[0]
        suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
        return [z[1], -g - suspension / ms, z[3], -g + (suspension - kt * (z[2] - y)) / mu]
    return rhs


@cache
def two_mass_step(K: float, c: float, kt: float, n: int = 8001):
    """(t, Z) of the two-mass car from z0 = 0 on the step road, after the step."""
    rhs = _two_rhs(K, c, kt, lambda t: _ramp(t, 0.0))
    first = solve_ivp(rhs, (0.0, T_STEP), [0.0] * 4, method="DOP853", rtol=1e-10, atol=1e-12)
    t = np.linspace(T_STEP, 10.0, n)
    after = solve_ivp(rhs, (T_STEP, 10.0), first.y[:, -1], method="DOP853", rtol=1e-10,
                      atol=1e-12, t_eval=t)
    return after.t, after.y.T, rhs


@cache
def two_mass_sine_end(K: float, c: float, kt: float) -> float:
    """Task 2.3's xs_end_2: the two-mass body at 10 s on the sine road, from z0 = 0."""
    sol = solve_ivp(_two_rhs(K, c, kt, _sine), (0.0, 10.0), [0.0] * 4, method="DOP853",
                    rtol=1e-10, atol=1e-12)
    return float(sol.y[0, -1])


def rest_2mass(K: float, kt: float) -> tuple[float, float]:
    """Question 2.2b: the tyre carries both masses, the suspension the body."""
    xu = -(TWO["ms"] + TWO["mu"]) * TWO["g"] / kt
    return xu - TWO["ms"] * TWO["g"] / K, xu


def answers(K: float, c: float, kt: float) -> dict[str, tuple[float, ...]]:
    """The right values of the session's graded numeric answers for these numbers."""
    return {"rest_2mass": rest_2mass(K, kt),
            "task2.3_swap": (one_mass_peak(K, c), two_mass_sine_end(K, c, kt))}


def _matrix(K: float, c: float, kt: float) -> np.ndarray:
    mu, ms = TWO["mu"], TWO["ms"]
    return np.array([[0, 1, 0, 0], [-K / ms, -c / ms, K / ms, c / ms], [0, 0, 0, 1],
                     [K / mu, c / mu, -(K + kt) / mu, -c / mu]], dtype=float)


def modes(K: float, c: float, kt: float) -> tuple[np.ndarray, np.ndarray]:
    """(f_n [Hz], zeta) of the body bounce and the wheel hop, from numpy's eigenvalues."""
    lam = np.linalg.eigvals(_matrix(K, c, kt))
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(np.abs(lam))]
    return np.abs(lam) / (2 * np.pi), -lam.real / np.abs(lam)


def response(f: np.ndarray, K: float, c: float, kt: float) -> tuple[np.ndarray, np.ndarray]:
    """(xs/y, xu/y) of the two-mass car on a sine road of f Hz, from numpy's solve."""
    A, b = _matrix(K, c, kt), np.array([0, 0, 0, kt / TWO["mu"]])
    z = np.array([np.linalg.solve(2j * np.pi * fk * np.eye(4) - A, b) for fk in np.atleast_1d(f)])
    return z[:, 0], z[:, 2]


# --- the lessons, at every corner of the grids -------------------------------------------

@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", CORNERS, ids=_name)
def test_the_lessons_hold_at_every_corner_of_the_grids(numbers):
    K, c, kt = numbers["K"], numbers["c"], numbers["kt"]
    m, g = ONE["m"], ONE["g"]
    # Task 2.1/2.2: underdamped, so the body overshoots its new rest after the step
    assert c / (2 * math.sqrt(K * m)) < 0.7
    f_n, zeta = modes(K, c, kt)
    assert zeta[0] < 0.7, zeta
    t, Z, rhs = two_mass_step(K, c, kt)
    overshoot = Z[:, 0].max() - Z[-1, 0]
    assert overshoot > 0.03, f"the body overshoots by only {overshoot * 1000:.0f} mm"
    # ... and settles higher: at 10 s within 5 mm of the rest on the stepped road
    xs_up, xu_up = (x + H for x in rest_2mass(K, kt))
    assert abs(Z[-1, 0] - xs_up) < 0.005 and abs(Z[-1, 2] - xu_up) < 0.005
    # the one-mass body rests below the stepped road (x_rest = 0.15 - mg/K < 0)
    assert H - m * g / K < 0
    # Task 2.3: on the 0.5 Hz sine road the two models behave alike (the wheel follows the
    # road): after the settling the bodies are within 15 % of the body's amplitude
    late = np.linspace(5.0, 10.0, 501)
    _rhs, pieces = _one_mass(K, c, _sine, cuts=())
    one = np.concatenate([sol(late[(late >= a) & (late <= b)])[0] for a, b, sol in pieces])
    two = solve_ivp(_two_rhs(K, c, kt, _sine), (0.0, 10.0), [0.0] * 4, method="DOP853",
                    rtol=1e-10, atol=1e-12, t_eval=late).y[0]
    assert np.abs(one - two).max() < 0.15 * np.ptp(one) / 2
    # the damper's kick on the 10 ms ramp: above 10 g, far above the two-mass body's peak
    # and the spring's alone (ydot = 0): "a real step kicks that body much harder"
    kick = one_mass_peak(K, c)
    two_peak = max(rhs(tk, zk)[1] for tk, zk in zip(t, Z, strict=True))
    assert kick > 10 * g and kick > 2 * two_peak
    assert kick > 10 * one_mass_peak(K, c, 0.0, drop_ydot=True)
    # G1: the body bounce is the slower mode, the wheel hop the better damped
    assert f_n[0] < 0.2 * f_n[1] and zeta[1] > zeta[0], (f_n, zeta)
    # G2: at the handout's 0.5 Hz the body moves more than the road
    assert abs(response(0.5, K, c, kt)[0][0]) > 1.0


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", [n for n in CORNERS], ids=_name)
def test_g4_c_2800_still_holds_the_road_best_of_the_three(numbers):
    """G4's answer: of 1400, 2800 and 5600 N s/m, 2800 gives the least RMS tyre-load change
    on vdlab's class C road (its sinusoids, the road's data) and 1400 the smoothest ride."""
    from vdlab.sessions.quarter_car.roads import iso8608_road

    road = iso8608_road("C", speed=20.0, duration=10.0, seed=0)
    f, power = road.speed * road.n, road.amplitudes**2 / 2
    kt = numbers["kt"]
    load, acceleration = [], []
    for c in (1400.0, 2800.0, 5600.0):
        xs, xu = response(f, numbers["K"], c, kt)
        load.append(math.sqrt(np.sum(np.abs(kt * (xu - 1)) ** 2 * power)))
        acceleration.append(math.sqrt(np.sum(np.abs((2 * np.pi * f) ** 2 * xs) ** 2 * power)))
    assert int(np.argmin(load)) == 1 and int(np.argmin(acceleration)) == 0, (load, acceleration)


# --- every graded answer is the student's own -------------------------------------------

def _apart(value: float, other: float, rtol: float) -> bool:
    return abs(value - other) > rtol * abs(other)


# which varied numbers each graded answer rests on (the rest positions do not feel c)
DEPENDS = {"rest_2mass": {"K", "kt"}, "task2.3_swap": {"K", "c", "kt"}}


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", ENDS, ids=_name)
def test_every_graded_answer_moves_off_the_handout_s_at_each_end_of_its_grids(numbers):
    assert set(DEPENDS) == {n for n, a in REGISTRY.items()
                            if a.solve.__module__.startswith("vdlab.sessions.quarter_car")
                            and n != "rest_1mass"}  # (rest_1mass: no notebook cell asks it)
    varied = next(p for p in VARIED if numbers[p] != HANDOUT[p])
    handout, mine = answers(**HANDOUT), answers(**numbers)
    for name, right in mine.items():
        rtols = [v.rtol for v in REGISTRY[name].values]
        moved = any(_apart(a, b, r) for a, b, r in zip(right, handout[name], rtols, strict=True))
        assert moved == (varied in DEPENDS[name]), \
            f"{name} at {_name(numbers)}: {right}, the handout's {handout[name]}"


def _program_runs(numbers: dict) -> dict[str, np.ndarray]:
    """Each program's run (the state at 2001 times) for these numbers, SciPy's."""
    K, c, kt = numbers["K"], numbers["c"], numbers["kt"]
    t = np.linspace(0.0, 10.0, 2001)
    before, after = t <= T_STEP, t >= T_STEP

    def in_two(rhs, start):
        a = solve_ivp(rhs, (0, T_STEP), start, t_eval=t[before], method="DOP853", rtol=1e-10,
                      atol=1e-12)
        b = solve_ivp(rhs, (T_STEP, 10), a.y[:, -1], t_eval=t[after], method="DOP853",
                      rtol=1e-10, atol=1e-12)
        return np.vstack([a.y.T, b.y.T[1:]])

    step = lambda t_: _ramp(t_, 0.0)  # noqa: E731
    _rhs, pieces = _one_mass(K, c, step)
    one_step = np.vstack([sol(t[(t >= a) & (t <= b) & ((t > a) | (a == 0))]).T
                          for a, b, sol in pieces])
    _rhs, pieces = _one_mass(K, c, _sine, cuts=())
    return {"quarter_task21": pieces[0][2](t).T,
            "quarter_task22": in_two(_two_rhs(K, c, kt, step), [0.0] * 4),
            "quarter_task23_step": one_step,
            "quarter_task23_sine": in_two(_two_rhs(K, c, kt, _sine), [0.0] * 4)}


@pytest.mark.timeout(300)
@pytest.mark.parametrize("numbers", ENDS, ids=_name)
def test_a_program_run_with_the_handout_s_numbers_is_not_this_student_s(numbers):
    """The runs differ by more than the program check allows (5 % of an entry's range)."""
    from vdlab.exercises.program import TOLERANCE

    handout, mine = _program_runs(HANDOUT), _program_runs(numbers)
    for name, z in mine.items():
        if set(numbers.items()) - set(HANDOUT.items()) <= {("kt", numbers["kt"])} \
                and PROGRAMS[name].eom == "quarter_1mass_eom":
            continue  # kt is not in the one-mass model
        off = (np.abs(z - handout[name]) / np.ptp(z, axis=0)).max()
        assert off > 2 * TOLERANCE, f"{name} at {_name(numbers)}: only {off:.1%} off"


# --- the checks, run by students whose numbers are the corners ------------------------

@cache
def student_with(numbers: tuple) -> str:
    """A student of the course KEY whose picks are these numbers ((name, value), ...)."""
    os.environ[variants.KEY] = KEY  # variants.pick reads the course key from here
    try:
        for i in range(2_000_000):
            who = f"student{i}"
            if all(variants.pick(p, VARIED[p], who) == v for p, v in numbers):
                return who
    finally:
        os.environ.pop(variants.KEY)
    raise AssertionError(f"no student has {numbers}")


_STUDENT_RUN = r"""
import json, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import vdlab.exercises
from vdlab.exercises import check_answer, check_program
from vdlab.exercises._answers import REGISTRY, right_values
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_2MASS
from session_tests import corpus

given = json.load(sys.stdin)
out = {"numbers": {p: PARAMETERS_2MASS[p].default for p in ("K", "c", "kt")},
       "answers": {}, "swap": {}, "programs": {}}
for name, (right, handout) in given["answers"].items():
    spec = REGISTRY[name]
    slips = [[slip(r) for slip, _m in v.slips] for v, r in zip(spec.values, right_values(spec))]
    out["answers"][name] = {"vdlab": right_values(spec), "slips": slips,
                            "right": check_answer(name, *right).message,
                            "handout": check_answer(name, *handout).message}
C = corpus("quarter_car")
for program in C.SWAP_RIGHT:
    out["swap"][program.__name__] = [None, check_answer("task2.3_swap", *program()).message]
for program, words in C.SWAP_WRONG:
    out["swap"][program.__name__] = [words, check_answer("task2.3_swap", *program()).message]
for name, (right, handout) in given["runs"].items():
    t = np.linspace(0.0, 10.0, 2001)
    messages = []
    for z in (np.array(right), np.array(handout)):
        fig, ax = plt.subplots()
        labels = (["x (body)"] if z.shape[1] == 2 else ["xs (body)", "xu (wheel)"])
        for k, label in enumerate(labels):
            ax.plot(t, z[:, 2 * k], label=label)
        sine = name in ("quarter_task21", "quarter_task23_sine")
        ax.plot(t, 0.1 * np.sin(np.pi * t) if sine else np.where(t <= 2, 0.0, 0.15),
                label="y (road)")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("displacement (m)")
        ax.legend()
        messages.append(check_program(name, t, z, fig).message)
        plt.close(fig)
    out["programs"][name] = messages
print(json.dumps(out))
"""


def _run_as(who: str, given: dict) -> dict:
    clean = {k: v for k, v in os.environ.items()
             if k not in (variants.KEY, variants.STUDENT, variants.HUB_USER)}
    env = {**clean, "MPLBACKEND": "Agg", variants.KEY: KEY, variants.STUDENT: who,
           "PYTHONPATH": os.pathsep.join([str(TESTS), clean.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-c", _STUDENT_RUN], input=json.dumps(given),
                          capture_output=True, text=True, env=env, timeout=400)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout)


@pytest.mark.timeout(900)
@pytest.mark.parametrize("numbers", CORNERS, ids=_name)
def test_a_student_at_a_corner_is_checked_against_their_own_numbers(numbers):
    who = student_with(tuple(numbers.items()))
    right, handout = answers(**numbers), answers(**HANDOUT)
    runs, handout_runs = _program_runs(numbers), _program_runs(HANDOUT)
    seen = _run_as(who, {
        "answers": {name: [right[name], handout[name]] for name in right},
        "runs": {name: [runs[name].tolist(), handout_runs[name].tolist()] for name in runs}})
    assert seen["numbers"] == numbers, (who, seen["numbers"])
    for name, result in seen["answers"].items():
        specs = REGISTRY[name].values
        # vdlab's right values are the references', the reference passes ...
        for got, ref, spec in zip(result["vdlab"], right[name], specs, strict=True):
            assert not _apart(got, ref, spec.rtol / 5), (name, got, ref)
        assert "Well done" in result["right"], result["right"]
        # ... the handout's values fail, and say why
        assert "numbers of your own" in result["handout"], result["handout"]
        # and no slip of a value is within its tolerance of the right value
        for slips, ref, spec in zip(result["slips"], right[name], specs, strict=True):
            for k, slip in enumerate(slips):
                assert slip is None or math.isnan(slip) or _apart(ref, slip, spec.rtol), \
                    f"{name}: slip {k} gives {slip}, the right value is {ref}"
    # Task 2.3's corpus, run with this student's numbers: the right programs pass, each
    # wrong one is told its own mistake (two slips that meet here are both named)
    for program, (words, message) in seen["swap"].items():
        if program == "kick_ok_no_breakpoints":
            continue  # without the ramp's breakpoints ode45 may step over it (K 18 kN/m, c 3600)
        if words is None:
            assert "Well done" in message, (program, message)
        else:
            assert words in message and "Well done" not in message, (program, message)
    # each program: the student's own run passes, the handout's numbers are named
    for name, (mine, theirs) in seen["programs"].items():
        assert "Well done" in mine, (name, mine)
        assert "the handout's numbers" in theirs, (name, theirs)


def test_the_kick_s_slips_are_told_apart_where_they_meet():
    """Where two of Task 2.3's slips give nearly the same value (they cross somewhere in the
    grids), the message names both: here with made-up slips at 15.0 and 15.1 m/s^2."""
    from vdlab.sessions.quarter_car import swapped_roads

    slips = ((lambda a: 15.0, "is slip one."), (lambda a: 15.1, "is slip two."),
             (lambda a: 30.0, "is slip three."))
    told = swapped_roads.named_apart(slips, 0.01)
    values = [f(150.0) for f, _m in told]
    meeting = [m for (f, m), v in zip(told, values, strict=True) if not math.isnan(v)]
    assert meeting[0].startswith("may be either of two slips") and "slip one" in meeting[0] \
        and "slip two" in meeting[0]
    assert len(meeting) == 4  # the pair that meets, then the three slips on their own
