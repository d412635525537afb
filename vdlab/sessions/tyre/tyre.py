"""Session 3: longitudinal tyre force, acceleration and braking.

A wheel carrying a quarter of the car: mass m [kg], wheel inertia J [kg*m^2],
rolling radius R [m], drive (+) or brake (-) torque T [N*m]. State
z = [x, Vx, omega] (distance [m], speed [m/s], wheel speed [rad/s]):

    xdot = Vx,    m Vxdot = fx,    J omegadot = T - R fx

with the longitudinal tyre force from Pacejka's Magic Formula

    fx = -D sin(C atan(B s - E (B s - atan(B s))))

where s is the slip: the slip ratio sx itself (the handout, ``slip="ratio"``)
or 100 sx (``slip="percent"``, how tyre data are usually fitted). sx is
positive when the wheel turns slower than it rolls (braking) and negative when
it spins faster (driving). E is Pacejka's curvature factor; E = 0 is the
handout's formula.

Facts worth knowing (all follow from the equations):

* m R Vxdot + J omegadot = T whatever the tyre does, so the "momentum"
  m R Vx + J omega changes at exactly the rate T. Braking from Vx0 with a
  rolling wheel (omega0 = Vx0 / R), and a brake the tyre can balance, car and
  wheel come to rest together at t_stop = Vx0 (m R + J / R) / |T|.
* With B = 0.18 and slip as a ratio (|sx| <= 1 while the wheel turns the right
  way), the tyre never gets near the Magic Formula's peak (at sx = 9.6): |fx|
  stays below D sin(C atan(B)) ~ 792 N. Torques needing more spin the wheel up
  without limit (Task 3.1) or, with the handout's constant torque, drive it
  backwards (Task 3.2). With slip in percent the peak sits at sx = 9.6 %.
* A real brake cannot turn a wheel backwards: ``brake_to_stop(brake="friction")``
  (vdlab.sessions.tyre.braking) locks it instead, and ``brake="abs"`` holds the slip near the peak.

Ranges: the equations (slip_ratio, magic_formula, tyre_forces_eom) take any
positive parameters (the handout's check call has C = 4). The solves
(accelerate, brake_to_stop) keep to the physical ranges of the BRAKING table
and refuse what leaves them, with the reason: C above 1.95 (the force of a
wheel spun to a large slip vanishes at C = 2 and changes sign above), a tyre
stiffer than B = 100 per unit slip, a stop longer than an hour.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdlab import _validate
from vdlab.ode.solver import ODEResult, solve
from vdlab.parameters import ParameterTable
from vdlab.sessions.tyre import wheel
from vdlab.sessions.tyre.braking import ABS, BrakingResult, brake_to_stop

# The wheel's equations and table live in wheel.py, shared by tyre.py and braking.py.
from vdlab.sessions.tyre.wheel import BRAKING, peak_slip

__all__ = [
    "ABS",
    "BRAKING",
    "BrakingResult",
    "DRIVING",
    "AccelerationResult",
    "accelerate",
    "brake_to_stop",
    "handout_stop",
    "magic_formula",
    "peak_slip",
    "slip_ratio",
    "tyre_forces_eom",
]

# Task 3.1 (driving from rest): the same wheel and tyre (a student's m and C too). A student
# of their own drives with 350 to 650 N m: read as a ratio, more than the tyre's 740 to
# 869 N can carry (T/R >= 1167 N), so the wheel still spins up; read in percent (G1), less
# than its peak D, so there the wheel still rolls at a few % of slip.
DRIVING = BRAKING.with_defaults(
    "Wheel and quarter car, driving (Session 3, Task 3.1)", T=500.0, V0=0.0,
    vary={"T": (350.0, 650.0, 10.0)})
_BRAKE = BRAKING.defaults()
_DRIVE = DRIVING.defaults()

# The equation of motion's check, positional and fast: it runs at every step of a solve.
_check_eom_fast = ParameterTable("", *wheel.FORMULA.values(), BRAKING["E"]).checker(
    "m", "J", "R", "B", "C", "D", "T", "E")


def _is_number(value: object) -> bool:
    return isinstance(value, float | int) and not isinstance(value, bool)


def slip_ratio(Vx, omega, R: float):
    """Longitudinal slip ratio sx [-], exactly as the handout's if/elseif chain.

        sx = 0                              if Vx == omega R (also both zero)
        sx = (Vx - omega R) / |Vx|          if Vx and omega have opposite signs
        sx = (Vx - omega R) / max(|Vx|, |omega R|)   otherwise

    The last line is the handout's two same-sign branches in one: divide by
    whichever of the car speed and the wheel's rim speed is larger, so
    -1 <= sx <= 1 there. With opposite signs sx is unbounded and blows up as
    Vx -> 0.

    Vx [m/s] and omega [rad/s] may be numbers or arrays (broadcast together).
    """
    wheel.check_parameters(formula=True, R=R)
    if _is_number(Vx) and _is_number(omega):
        return wheel.slip_scalar(_validate.finite("Vx", Vx), _validate.finite("omega", omega), R)
    Vx_a = _validate.array("Vx", Vx, "speeds in m/s")
    omega_a = _validate.array("omega", omega, "wheel speeds in rad/s")
    try:
        Vx_a, omega_a = np.broadcast_arrays(Vx_a, omega_a)
    except ValueError:
        raise ValueError(
            f"Vx and omega must have matching shapes, got {Vx_a.shape} and {omega_a.shape}"
        ) from None
    wR = omega_a * R
    num = Vx_a - wR
    opposite = np.sign(Vx_a) * np.sign(omega_a) < 0
    denom = np.where(opposite, np.abs(Vx_a), np.maximum(np.abs(Vx_a), np.abs(wR)))
    sx = np.divide(num, denom, out=np.zeros_like(num), where=num != 0)
    return sx if sx.ndim else float(sx)


def magic_formula(sx, B: float, C: float, D: float, E: float = _BRAKE["E"], *,
                  slip: str = "ratio"):
    """Longitudinal tyre force [N], Pacejka's Magic Formula:

        fx = -D sin(C atan(B s - E (B s - atan(B s))))

    with s = sx (``slip="ratio"``, the handout) or s = 100 sx (``"percent"``).
    sx slip ratio [-] (a number or an array), B stiffness factor [-],
    C shape factor [-] (0 < C <= 2), D peak force [N], E curvature factor [-]
    (E <= 1; 0 gives the handout's fx = -D sin(C atan(B sx))). The sign is the
    handout's: positive slip (braking) gives a negative, retarding force.
    """
    wheel.check_parameters(formula=True, B=B, C=C, D=D, E=E)
    scale = wheel.slip_scale(slip)
    if _is_number(sx):
        return wheel.tyre_force(_validate.finite("sx", sx), B, C, D, E, scale)
    Bs = B * (scale * _validate.array("sx", sx, "slip ratios"))
    if E:
        Bs = Bs - E * (Bs - np.arctan(Bs))
    return -D * np.sin(C * np.arctan(Bs))


def tyre_forces_eom(
    t: float, z, m: float, J: float, R: float, B: float, C: float, D: float, T: float,
    *, slip: str = "ratio", E: float = _BRAKE["E"],
) -> np.ndarray:
    """Derivative of the wheel-and-car state, the handout's Eq. 3.9.

        xdot = Vx,   Vxdot = fx / m,   omegadot = T / J - (R / J) fx

    t [s], z = [x, Vx, omega] [m, m/s, rad/s], m [kg], J [kg*m^2], R [m],
    B, C [-], D [N], T [N*m] (+ drive, - brake). Beyond the handout:
    ``slip="percent"`` feeds the Magic Formula 100 sx, and E [-] is its
    curvature factor (see :func:`magic_formula`).
    """
    _x, Vx, omega = _validate.state("z", z, 3, "x, Vx, omega")
    _validate.finite("t", t)
    try:
        _check_eom_fast(m, J, R, B, C, D, T, E)
    except ValueError:  # say it again with the reason the range ends where it does
        wheel.check_parameters(formula=True, m=m, J=J, R=R, B=B, C=C, D=D, T=T, E=E)
        raise
    sx = wheel.slip_scalar(float(Vx), float(omega), R)
    fx = wheel.tyre_force(sx, B, C, D, E, wheel.slip_scale(slip))
    return np.array([Vx, fx / m, T / J - (R / J) * fx])


@dataclass(frozen=True)
class AccelerationResult:
    """The answer of Task 3.1: where the car is and how fast, at t_end.

    x_end [m], Vx_end [m/s], omega_end [rad/s] at t_end [s]; t, Z the trajectory.
    """

    t_end: float
    x_end: float
    Vx_end: float
    omega_end: float
    t: np.ndarray
    Z: np.ndarray
    solution: ODEResult

    def __iter__(self):
        yield self.t
        yield self.Z


def accelerate(
    T: float = _DRIVE["T"],
    t_end: float = _DRIVE["t_end"],
    V0: float = _DRIVE["V0"],
    m: float = _DRIVE["m"],
    J: float = _DRIVE["J"],
    R: float = _DRIVE["R"],
    B: float = _DRIVE["B"],
    C: float = _DRIVE["C"],
    D: float = _DRIVE["D"],
    *,
    slip: str = "ratio",
    E: float = _DRIVE["E"],
    accurate: bool = False,
    **solver_options,
) -> AccelerationResult:
    """Task 3.1: drive with a constant torque T [N*m] from speed V0 [m/s] for t_end [s].

    The wheel starts rolling (omega0 = V0 / R); from standstill that is 0.
    ``slip`` and ``E`` as in :func:`magic_formula`. ode45's options rtol, atol,
    max_step, first_step and refine may be given, in MATLAB's spelling too
    (RelTol=1e-8); ``accurate=True`` sets rtol = 1e-10, atol = 1e-12 (so not with rtol or
    atol). Returns x, Vx and omega at t_end and the whole trajectory.
    """
    T = _validate.finite("T", T)
    t_end = _validate.positive("t_end", t_end, "s")
    V0 = _validate.nonnegative("V0", V0, "m/s")
    wheel.check_parameters(T=T, t_end=t_end, V0=V0, m=m, J=J, R=R, B=B, C=C, D=D, E=E)
    scale = wheel.slip_scale_for_solve(slip, B)
    options = wheel.solver_options(accurate, solver_options, "accelerate")
    rhs = wheel.wheel_rhs(m, J, R, B, C, D, E, scale, lambda Vx, omega, fx: T)
    sol = solve(rhs, [0.0, t_end], [0.0, V0, V0 / R], **options)
    if sol.status != 0:
        raise RuntimeError(f"the solve did not reach t_end = {t_end} s: {sol.message}")
    x_end, Vx_end, omega_end = sol.Z[-1]
    return AccelerationResult(
        t_end=float(sol.t[-1]), x_end=float(x_end), Vx_end=float(Vx_end),
        omega_end=float(omega_end), t=sol.t, Z=sol.Z, solution=sol,
    )


def handout_stop(t, x, Vx) -> tuple[float, float]:
    """The handout's stop detection, for comparison: (t_stop, x_stop).

    The first sample with Vx == 0 if there is one; otherwise the midpoint of the
    two samples around the first Vx < 0. Its error is up to half an output step,
    where an event finds the crossing to the solver's tolerance. A solve ended by
    an event on Vx = 0 ends at Vx of about 1e-15 (the root finder's rounding):
    |Vx| below 1e-12 of the largest speed counts as 0. t, x and Vx may be lists,
    rows or columns.
    """
    t = _validate.times("t", t)
    x = _validate.vector("x", x, "distances in m")
    Vx = _validate.vector("Vx", Vx, "speeds in m/s")
    if not t.shape == x.shape == Vx.shape:
        raise ValueError(
            f"t, x and Vx must have one value per time (each a list, a row or a column), got "
            f"t of shape {t.shape}, x of shape {x.shape} and Vx of shape {Vx.shape}"
        )
    exact = np.flatnonzero(np.abs(Vx) <= 1e-12 * np.max(np.abs(Vx)))
    if exact.size:
        k = exact[0]
        return float(t[k]), float(x[k])
    negative = np.flatnonzero(Vx < 0)
    if negative.size == 0 or negative[0] == 0:
        raise ValueError(
            f"Vx never crosses from positive to negative, nor reaches 0: the car does not stop "
            f"in these samples (Vx goes from {float(Vx[0])!r} to {float(Vx[-1])!r} m/s)")
    k = negative[0]
    return float((t[k - 1] + t[k]) / 2), float((x[k - 1] + x[k]) / 2)
