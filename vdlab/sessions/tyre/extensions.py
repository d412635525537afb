"""Session 3's extensions the student builds (Going further, bonus points).

Extension A, the friction pad's lock as an ode45 event::

    wheel_locks(t, z) -> (value, isterminal, direction)   # ω = z[2] falling through 0

run with the student's own tyre model on Task 3.2's T (the handout's -300 N·m) until the wheel
locks, then the locked wheel's skid to rest worked out by hand (a constant force, the
Magic Formula at sx = 1): "friction_stop" (t_stop, x_stop), vdlab's
brake_to_stop(brake="friction").

Extension B, a slip-threshold ABS, checked as a function and then run with the
student's own tyre model::

    abs_torque(sx, T, s_on, s_off) -> the brake torque [N·m]

All of T (< 0) below the slip s_on, none above s_off, in proportion in between. The
student's right-hand side brakes with it, from 100 km/h with T = -1500 N·m and the slip
read in percent (B·100 = 18 in tyre_forces_eom), until Vx falls to walking pace, 5 km/h
(an ode45 event): "abs_threshold_x", the distance covered.

Why a band and not one threshold: a law that jumps from T to 0 at one slip makes ode45
chatter across it (measured: 30 000 steps, and a distance 35 % too long at ode45's
default tolerance, 51.9 m against 38.5 m); with the band 5 % to 15 % ode45's default run
is within 0.05 % of a tight LSODA one.

The specs and their mistakes are here (exercises.py imports this module); the
references, wheel_locks and abs_torque, are vdlab's physics, in braking.py.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.exercises._spec import Exercise, Mistake, Output, State, register
from vdlab.ode.solver import solve
from vdlab.sessions.tyre.braking import abs_torque, brake_to_stop, wheel_locks
from vdlab.sessions.tyre.tyre import BRAKING, magic_formula, tyre_forces_eom
from vdlab.sessions.tyre.wheel import slip_scalar

_P = BRAKING.defaults()
_V0, _R = _P["V0"], _P["R"]

# --- Extension A: the lock as an event ------------------------------------------------


def _lock_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    samples = [(0.0, np.array([0.0, _V0, _V0 / _R])), (0.6, np.array([15.0, 25.0, 0.0])),
               (3.0, np.array([80.0, 12.0, -5.0]))]
    while len(samples) < ex.count:
        z = rng.uniform([s.low for s in ex.states], [s.high for s in ex.states])
        samples.append((float(rng.uniform(0, 10)), z))
    return samples


_LOCK_VALUE = ("The value must be the wheel speed ω, z[2]: the event fires where the value "
               "crosses 0, and the wheel locks when ω reaches 0.")

WHEEL_LOCKS = register(Exercise(
    name="wheel_locks",
    reference=wheel_locks,
    outputs=(Output("value", "the value that crosses 0 at the lock", _LOCK_VALUE),
             Output("isterminal", "whether the solve stops there",
                    "isterminal must be 1 (True): the pad holds the wheel from the lock on, "
                    "so the solve stops there and the skid is worked out by hand."),
             Output("direction", "the way the value crosses 0",
                    "direction must be -1: the lock is ω falling through 0 (+1 waits for it "
                    "to rise, 0 fires either way).")),
    result="three numbers, value, isterminal, direction",
    returns="return value, isterminal, direction",
    states=(State("x", "the distance x (z1)", 0.0, 200.0),
            State("Vx", "the speed Vx (z2)", -30.0, 30.0),
            State("omega", "the wheel speed omega (z3)", -120.0, 120.0)),
    mistakes=(
        Mistake(lambda t, z: (z[1], 1, -1),
                "Your value is z[1], the car's speed Vx: that event is the stop. The wheel "
                "locks when its own speed ω, z[2], reaches 0, long before the car stops."),
        Mistake(lambda t, z: (z[0], 1, -1),
                "Your value is z[0], the distance x. " + _LOCK_VALUE),
        Mistake(lambda t, z: (z[2] * _R, 1, -1),
                "Your value is the rim speed ωR: it reaches 0 with ω, so your run is right, "
                "but the event asked for is ω itself, z[2]."),
        Mistake(lambda t, z: (-z[2], 1, 1),
                "Your value is −ω, rising through 0: the same moment, but the event asked "
                "for is ω itself, falling, (z[2], 1, -1)."),
        Mistake(lambda t, z: (z[1] - z[2] * _R, 1, -1),
                "Your value is the slip speed Vx − ωR: it never reaches 0 while the wheel "
                "brakes. " + _LOCK_VALUE),
        Mistake(lambda t, z: (z[2], 0, -1),
                "isterminal is 0: the solve records the lock and goes on, and the handout's "
                "torque then turns the wheel backwards. Stop it there: isterminal = 1."),
        Mistake(lambda t, z: (z[2], 1, 1),
                "direction is +1: that waits for ω to rise through 0, but a braked wheel's ω "
                "falls to 0. Use -1."),
        Mistake(lambda t, z: (z[2], 1, 0),
                "direction is 0, which fires whichever way ω crosses 0 (here the first "
                "crossing is the lock, so the run is right), but the lock is ω falling: "
                "say so, -1."),
        Mistake(lambda t, z: (z[2], -1, 1),
                "isterminal and direction are swapped: MATLAB's order is value, isterminal "
                "(1: stop), direction (-1: falling)."),
    ),
    samples=_lock_samples,
    tested="states and times",
    seed=701,
    label="Extension A",
    what="lock event",
    points=1.0,
    bonus=True,
))


@cache
def friction_stop() -> tuple[float, float]:
    """Extension A's pad on Task 3.2's T (the handout's -300 N·m): (t_stop [s], x_stop [m])."""
    run = brake_to_stop(brake="friction", accurate=True)
    return run.t_stop, run.x_stop


@cache
def _torque_stop() -> tuple[float, float]:
    run = brake_to_stop(accurate=True)
    return run.t_stop, run.x_stop


@cache
def _friction_lock() -> tuple[float, float]:
    run = brake_to_stop(brake="friction", accurate=True)
    k = int(np.searchsorted(run.t, run.t_lock))
    return run.t_lock, float(run.Z[k, 0])


@cache
def _skid_at_D() -> tuple[float, float]:
    """The lock, then a skid at the Magic Formula's peak D instead of fx(sx = 1)."""
    run = brake_to_stop(brake="friction", accurate=True)
    k = int(np.searchsorted(run.t, run.t_lock))
    Vx, a = float(run.Z[k, 1]), _P["D"] / _P["m"]
    return run.t_lock + Vx / a, float(run.Z[k, 0]) + Vx**2 / (2 * a)


_FX_LOCKED = abs(magic_formula(1.0, _P["B"], _P["C"], _P["D"]))  # [N] a locked wheel's skid
_LOCK_ONLY = ("is when and where the wheel locks (your event): the pad then holds it, and "
              "the car skids on at a constant deceleration until it stops.")
_TORQUE = ("is the handout's constant torque's stop, which turns the wheel backwards: the "
           "pad locks it instead.")
_AT_D = ("is the skid at the tyre's peak force D: a locked wheel skids at sx = 1, where the "
         f"Magic Formula gives fx(1) ≈ {_FX_LOCKED:.0f} N, not D.")

register_answer(Answer(
    name="friction_stop",
    question=(f"Extension A (the pad's stop: T = {_P['T']:g} N·m, the wheel locked from your "
              "event on)"),
    values=(
        Value("t_stop", "the stopping time", "s", 0.005,
              slips=((lambda t: _friction_lock()[0], _LOCK_ONLY),
                     (lambda t: _torque_stop()[0], _TORQUE),
                     (lambda t: _skid_at_D()[0], _AT_D))),
        Value("x_stop", "the stopping distance", "m", 0.005,
              slips=((lambda x: _friction_lock()[1], _LOCK_ONLY),
                     (lambda x: _torque_stop()[1], _TORQUE),
                     (lambda x: _skid_at_D()[1], _AT_D))),
    ),
    solve=friction_stop,
    uses=("tyre_forces_eom", "wheel_locks"),
    bonus=True,
))

# --- Extension B: a slip-threshold ABS ------------------------------------------------

S_ON, S_OFF = 0.05, 0.15  # [-] the band: full brake below 5 % slip, none above 15 %
T_HARD = -1500.0  # [N*m] G3's hard stop
B_PERCENT = 100 * _P["B"]  # the handout's B read in percent, as tyre_forces_eom's B
WALKING = 5 / 3.6  # [m/s] where ABS hands over to the plain brake


def _abs_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    samples = [(0.0, T_HARD, S_ON, S_OFF), (S_ON, T_HARD, S_ON, S_OFF),
               (0.1, T_HARD, S_ON, S_OFF), (S_OFF, T_HARD, S_ON, S_OFF),
               (0.3, T_HARD, S_ON, S_OFF), (1.0, -300.0, 0.05, 0.15),
               (-0.2, -300.0, 0.05, 0.15), (0.12, -800.0, 0.08, 0.2),
               # below s_on, and below s_on / 100 (the slip read in percent ramps there)
               (0.03, T_HARD, S_ON, S_OFF), (0.001, -600.0, S_ON, S_OFF)]
    while len(samples) < ex.count:
        s_on = float(rng.uniform(0.02, 0.12))
        s_off = s_on + float(rng.uniform(0.03, 0.2))
        sx = float(rng.uniform(-0.2, 1.2)) if len(samples) % 2 else float(
            rng.uniform(s_on, s_off))  # half inside the band
        samples.append((sx, float(rng.uniform(-1500, -100)), s_on, s_off))
    return samples


def _abs_with(sx, T, s_on, s_off, *, below=None, above=0.0, ramp=None):
    if sx <= s_on:
        return T if below is None else below
    if sx >= s_off:
        return above
    return T * (s_off - sx) / (s_off - s_on) if ramp is None else ramp


ABS_TORQUE = register(Exercise(
    name="abs_torque",
    reference=abs_torque,
    outputs=(Output("T_brake", "the brake torque", "The brake torque is wrong.", unit="N*m"),),
    result="the brake torque, one number",
    returns="return T_brake",
    mistakes=(
        Mistake(lambda sx, T, s_on, s_off: T if sx < s_on else 0.0,
                "Your brake lets go all at once at s_on: between s_on and s_off it should "
                "release in proportion, T·(s_off − sx)/(s_off − s_on), so that the torque "
                "has no jump (a jump makes ode45 chatter and the run comes out wrong)."),
        Mistake(lambda sx, T, s_on, s_off: T if sx < s_off else 0.0,
                "Your brake holds the full torque up to s_off and then lets go at once: "
                "between s_on and s_off it should release in proportion, "
                "T·(s_off − sx)/(s_off − s_on)."),
        Mistake(lambda sx, T, s_on, s_off: _abs_with(
            sx, T, s_on, s_off, ramp=T * (sx - s_on) / (s_off - s_on)),
                "Your ramp runs the wrong way: at s_on the brake must still give all of T, "
                "and at s_off nothing, so T·(s_off − sx)/(s_off − s_on)."),
        Mistake(lambda sx, T, s_on, s_off: _abs_with(sx, T, s_on, s_off, below=0.0, above=T,
                                                     ramp=T * (sx - s_on) / (s_off - s_on)),
                "Your law is the wrong way round: it releases the brake at small slip and "
                "brakes fully at large slip. ABS brakes while the slip is small (the wheel "
                "rolls) and releases when it grows (the wheel is about to lock)."),
        Mistake(lambda sx, T, s_on, s_off: -abs_torque(sx, T, s_on, s_off),
                "Your torque has the wrong sign: T is a brake torque, negative, and the law "
                "passes it on (T, or a part of it), never −T, which would drive the wheel."),
        Mistake(lambda sx, T, s_on, s_off: T * (s_off - sx) / (s_off - s_on),
                "Your ramp is not held between 0 and T: below s_on the brake gives more than "
                "|T|, and above s_off it drives the wheel. Use T below s_on and 0 above "
                "s_off."),
        Mistake(lambda sx, T, s_on, s_off: abs_torque(100 * sx, T, s_on, s_off),
                "You compare 100·sx, the slip in percent, with s_on and s_off, which are "
                "ratios (0.05 is 5 %): compare sx itself."),
        Mistake(lambda sx, T, s_on, s_off: abs_torque(abs(sx), T, s_on, s_off),
                "A negative slip (the rim faster than the car) is below the threshold: the "
                "brake applies there. Compare sx itself, not abs(sx)."),
        Mistake(lambda sx, T, s_on, s_off: abs_torque(sx, T, s_off, s_on),
                "s_on and s_off are swapped: full brake below s_on (the smaller, 5 %), none "
                "above s_off (15 %)."),
        Mistake(lambda sx, T, s_on, s_off: _abs_with(
            sx, T, s_on, s_off, ramp=T * (s_off - sx) / s_off),
                "Your ramp divides by s_off; the band is s_off − s_on wide, so "
                "T·(s_off − sx)/(s_off − s_on) goes from T at s_on to 0 at s_off."),
    ),
    samples=_abs_samples,
    tested="slips below, inside and above the band",
    seed=801,
    label="Extension B",
    what="ABS torque law",
    points=1.0,
    bonus=True,
))

# --- the bonus answer: the student's ABS, run with their own tyre model -------------

_m, _J, _C, _D, _B = (_P[p] for p in ("m", "J", "C", "D", "B"))
_TIGHT = {"rtol": 1e-10, "atol": 1e-12}


@cache
def abs_threshold_x(B: float = B_PERCENT) -> float:
    """Extension B's run: the distance [m] at which Vx falls to 5 km/h."""
    def rhs(t, z):
        sx = slip_scalar(float(z[1]), float(z[2]), _R)
        return tyre_forces_eom(t, z, _m, _J, _R, B, _C, _D, abs_torque(sx, T_HARD, S_ON, S_OFF))

    def walking(t, z):
        return z[1] - WALKING, 1, -1

    run = solve(rhs, [0.0, 600.0], [0.0, _V0, _V0 / _R], events=walking, stiff=True, **_TIGHT)
    return float(run.Z[-1, 0])


@cache
def _locked_to_walking() -> float:
    """The pad on the hard stop (the wheel locks at once): the distance to 5 km/h."""
    run = brake_to_stop(T=T_HARD, brake="friction", slip="percent", accurate=True)
    a = -float(np.diff(run.Z[-2:, 1])[0] / np.diff(run.t[-2:])[0])  # the skid's deceleration
    return run.x_stop - WALKING**2 / (2 * a)


register_answer(Answer(
    name="abs_threshold_x",
    question=(f"Extension B (your ABS, {S_ON:g} to {S_OFF:g} slip, T = {T_HARD:g} N·m, slip "
              "in percent: the distance down to 5 km/h)"),
    values=(Value("x_abs5", "the distance down to 5 km/h", "m", 0.005, slips=(
        (lambda x: abs_threshold_x(_B),
         f"is your ABS with the slip read as a ratio (B = {_B:g}): the question reads it in "
         f"percent, B·100 = {B_PERCENT:g} in tyre_forces_eom."),
        (lambda x: _locked_to_walking(),
         "is the locked wheel's distance (the pad): your ABS should release the brake when "
         "the slip grows past s_on."),
    )),),
    solve=lambda: (abs_threshold_x(),),
    uses=("tyre_forces_eom", "slip_ratio", "abs_torque"),
    bonus=True,
))
