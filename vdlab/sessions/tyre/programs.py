"""Session 3's programs, written by the student: the handout's one program, run twice.

    check_program("tyre_task3_1", t1, Z1, fig1)   # Task 3.1: from rest, T = +500 N·m
    check_program("tyre_task3_2", t2, Z2, fig2)   # Task 3.2: from 100 km/h, T = -300 N·m

(the handout's numbers; a student of a course that gives numbers of their own has theirs).

Each is the student's own ode45 (or solve_ivp) call of Exercise B's tyre_forces_eom over
the handout's tspan [0, 10] s, and one figure of the handout's three curves against t:
the distance x, the speed Vx and the wheel speed ω, each labelled with its unit. ω may
be shown as the rim speed ωR in m/s (the notebook compares it with Vx there). The
parameters come from the session's tables: DRIVING (Task 3.1) and BRAKING (Task 3.2).
"""

from __future__ import annotations

from vdlab.exercises.program import Program, Quantity, register_program
from vdlab.sessions.tyre.tyre import BRAKING, DRIVING

_EOM_INPUTS = ("m", "J", "R", "B", "C", "D", "T")
_R = BRAKING["R"].default

# How a label may name them, besides the symbol: the words, the code's names, MATLAB's.
DISTANCE = Quantity("x", "the distance travelled", "m", other_units=(("km", 1e-3),),
                    names=("x", "distance", "position", "z1", "z[0]", "z(1)", "z[:,0]",
                           "z(:,1)"))
SPEED = Quantity("Vx", "the car's speed", "m/s", other_units=(("km/h", 3.6),),
                 names=("vx", "v_x", "v", "car speed", "vehicle speed", "velocity", "speed",
                        "z2", "z[1]", "z(2)", "z[:,1]", "z(:,2)"))
# the rim speed ωR is the wheel speed in m/s: the handout's R turns one into the other
WHEEL_SPEED = Quantity("ω", "the wheel speed", "rad/s", other_units=(("m/s", _R),),
                       names=("omega", "wheel speed", "wheel angular speed", "angular speed",
                              "angular velocity", "rim speed", "omega r", "omega*r", "wr",
                              "z3", "z[2]", "z(3)", "z[:,2]", "z(:,3)"))


def _stop_time(values: dict) -> float:
    """When car and wheel stop together: m R Vx + J ω falls at exactly |T| per second."""
    V0, m, J, R, T = (values[p] for p in ("V0", "m", "J", "R", "T"))
    return V0 * (m * R + J / R) / abs(T)


def _run(table, **more) -> dict:
    """The keyword arguments of a tyre Program for a parameter table's values."""
    values = table.defaults()
    return {"eom": "tyre_forces_eom", "parameters": {p: values[p] for p in _EOM_INPUTS},
            "handout": {p: table[p].handout for p in _EOM_INPUTS},
            "tspan": (0.0, values["t_end"]), "start": (0.0, values["V0"], values["V0"] / _R),
            "states": (DISTANCE, SPEED, WHEEL_SPEED), "plotted": (0, 1, 2), **more}


_T_SIGN = (" T is the torque on the wheel: + drives (Task 3.1), - brakes (Task 3.2). The "
           "handout's text says 300 N·m for braking; its code, rightly, -300.")


def _sign_slip(table, sentence: str) -> tuple:
    """T with the other sign: the handout's text says 300 N·m where its code says -300."""
    return (({"T": -table["T"].default}, sentence),)

TASK31_PROGRAM = register_program(Program(
    name="tyre_task3_1",
    question=f"Task 3.1's program (driving from rest with T = {DRIVING['T'].default:+g} N·m)",
    outputs=("t1", "Z1", "fig1"),
    label="Task 3.1",
    points=2.0,
    notes={"T": _T_SIGN},
    slips=_sign_slip(DRIVING, "a drive torque is positive (it turns the wheel forwards); "
                              "yours brakes the car from rest, so it rolls backwards."),
    **_run(DRIVING),
))

# The reference (SciPy's DOP853, tight) cannot step onto the stop itself, where car and
# wheel reach rest together and the slip is 0/0: it is solved in two pieces, split a
# microsecond before the stop (measured: 1e-9 s to 1e-6 s either side both work).
TASK32_PROGRAM = register_program(Program(
    name="tyre_task3_2",
    question=(f"Task 3.2's program (braking from {BRAKING['V0'].default * 3.6:g} km/h with "
              f"T = {BRAKING['T'].default:+g} N·m)"),
    outputs=("t2", "Z2", "fig2"),
    label="Task 3.2",
    points=2.0,
    notes={"T": _T_SIGN},
    slips=_sign_slip(BRAKING, "a brake torque is negative (it opposes the wheel's turning); "
                              f"with {-BRAKING['T'].default:+g} N·m the torque drives the car "
                              "and it never stops. The handout's text says 300 N·m; its code, "
                              "rightly, -300."),
    **_run(BRAKING, breakpoints=(_stop_time(BRAKING.defaults()) - 1e-6,)),
))
