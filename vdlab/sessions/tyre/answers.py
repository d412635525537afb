"""Session 3's numeric answers: Task 3.1's drive, Task 3.2's stop, and the bonus one of
the Magic Formula's peak (the ABS extension's is in extensions.py). Each is an Answer
whose solve() computes the right values with vdlab when a student checks; exercises.py
imports this module, so that the session's record names one module for its exercises
and answers.
"""

from __future__ import annotations

from functools import cache

from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.ode.solver import event, solve
from vdlab.sessions.tyre.braking import brake_to_stop
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING, accelerate, peak_slip, tyre_forces_eom

# --- the answers: Task 3.1's drive and Task 3.2's stop ---------------------------------

_T_DRIVE, _T_END = DRIVING["T"].default, DRIVING["t_end"].default
_T_BRAKE = BRAKING["T"].default
_R, _V0 = BRAKING["R"].default, BRAKING["V0"].default


def _drive() -> tuple[float, float]:
    run = accelerate(accurate=True)
    return run.x_end, run.Vx_end


def _stop() -> tuple[float, float]:
    run = brake_to_stop(accurate=True)
    return run.t_stop, run.x_stop


def _stop_from_100_m_per_s() -> tuple[float, float]:
    run = brake_to_stop(V0=_V0 * 3.6)  # the handout's 100, taken as m/s
    return run.t_stop, run.x_stop


@cache  # worked out once, when a student first checks
def _stop_with_the_wheel_locked() -> tuple[float, float]:
    """Task 3.2 with omega0 = 0: the handout's torque on a wheel that starts locked."""
    p = BRAKING.defaults()
    args = [p[k] for k in ("m", "J", "R", "B", "C", "D", "T")]
    stopped = event(lambda t, z: z[1], terminal=True, direction=-1)
    run = solve(lambda t, z: tyre_forces_eom(t, z, *args), [0.0, p["t_end"]],
                [0.0, _V0, 0.0], events=stopped, stiff=True, rtol=1e-10, atol=1e-12)
    return float(run.t[-1]), float(run.Z[-1, 0])


_LOCKED_START = ("are what you get when the wheel starts locked, omega0 = 0: the car "
                 f"rolls at {_V0 * 3.6:g} km/h, so its wheel rolls too, omega0 = Vx0 / R (in "
                 "rad/s).")

_KMH_AS_MS = ("is what you get when the car starts at 100 m/s: the handout's 100 is in km/h, "
              "and the solver needs m/s (divide by 3.6).")

def _drive_in_percent() -> tuple[float, float]:
    run = accelerate(slip="percent", accurate=True)
    return run.x_end, run.Vx_end


def _braking_stop(**model) -> tuple[float, float]:
    run = brake_to_stop(accurate=True, **model)
    return run.t_stop, run.x_stop


_PERCENT = ("your values are what the car does with the slip read in percent "
            "(slip=\"percent\"): {0} reads it as a ratio, as the handout does. Use your own "
            "tyre_forces_eom, or vdlab's with slip=\"ratio\" (the default).")
_FRICTION = ("is the stop with a friction brake (brake=\"friction\": the wheel locks). Task "
             "3.2 is the handout's constant torque (brake=\"torque\", the default), which "
             "turns the wheel backwards.")


def _drive_one_based() -> tuple[float, float]:
    run = accelerate(accurate=True)
    return run.Vx_end, run.omega_end


register_answer(Answer(
    name="task3.1_drive",
    question=f"Task 3.1 (driving from rest with T = {_T_DRIVE:g} N·m for {_T_END:g} s)",
    values=(
        Value("x", "the distance travelled", "m", 0.005),
        Value("Vx", "the car's speed at the end", "m/s", 0.005, slips=(
            (lambda Vx: accelerate(accurate=True).omega_end * _R,
             "is the wheel's rim speed ω·R. With this much torque the wheel spins (its rim "
             "runs faster than the car moves), so the car's speed is Vx, not ω·R."),
        )),
    ),
    solve=_drive,
    uses=("tyre_forces_eom",),
    together=((_drive_one_based,
               "your x is the speed Vx and your Vx is the wheel speed omega: the columns of "
               "Z1 one to the right. Python counts from 0, so MATLAB's Z(end, 1) and "
               "Z(end, 2) are Python's Z1[-1, 0] (x) and Z1[-1, 1] (Vx)."),
              (_drive_in_percent, _PERCENT.format("Task 3.1"))),
))

register_answer(Answer(
    name="task3.2_stop",
    question=f"Task 3.2 (braking from {_V0 * 3.6:g} km/h with T = {_T_BRAKE:g} N·m)",
    values=(
        Value("t_stop", "the stopping time", "s", 0.005,
              slips=((lambda t: _stop_from_100_m_per_s()[0], _KMH_AS_MS),
                     (lambda t: _braking_stop(brake="friction")[0], _FRICTION))),
        Value("x_stop", "the stopping distance", "m", 0.005,
              slips=((lambda x: _stop_from_100_m_per_s()[1], _KMH_AS_MS),
                     (lambda x: _braking_stop(brake="friction")[1], _FRICTION))),
    ),
    solve=_stop,
    uses=("tyre_forces_eom", "handout_stop"),
    together=((lambda: _braking_stop(slip="percent"), _PERCENT.format("Task 3.2")),
              (_stop_with_the_wheel_locked, "your values " + _LOCKED_START)),
))


# --- going further (bonus points): the Magic Formula's peak (ABS's is in extensions) --

_B, _C = BRAKING["B"].default, BRAKING["C"].default

register_answer(Answer(
    name="peak_slip_percent",
    question="G1 (the slip, as a ratio, where the Magic Formula read in percent gives its "
             "largest force)",
    values=(Value("s_peak", "the slip ratio at the peak force", "-", 0.005, slips=(
        (lambda s: peak_slip(_B, _C, slip="ratio"),
         "is the peak of the slip read as a ratio (B·sx in the formula); the question reads it "
         "in percent (B·100·sx)."),
    )),),
    solve=lambda: (peak_slip(_B, _C, slip="percent"),),
    bonus=True,
))
