"""Session 3: longitudinal tyre force, acceleration and braking.

A wheel carrying a quarter of the car: mass m [kg], wheel inertia J [kg*m^2],
rolling radius R [m], drive (+) or brake (-) torque T [N*m]. State
z = [x, Vx, omega] (distance [m], speed [m/s], wheel speed [rad/s]):

    xdot = Vx,    m Vxdot = fx,    J omegadot = T - R fx

with the longitudinal tyre force from Pacejka's Magic Formula

    fx = -D sin(C atan(B sx))

and sx the slip ratio (positive when the wheel turns slower than it rolls:
braking; negative when it spins faster: driving).

Two facts worth knowing (both follow from the equations):

* m R Vxdot + J omegadot = T whatever the tyre does, so the "momentum"
  m R Vx + J omega changes at exactly the rate T. Braking from Vx0 with a
  rolling wheel (omega0 = Vx0 / R), and a brake the tyre can balance (with the
  handout's tyre, |T| below roughly 700 N*m), car and wheel come to rest
  together at t_stop = Vx0 (m R + J / R) / |T|. A harder brake keeps the wheel
  spinning backwards when the car stops, which then stops later than that.
* With B = 0.18 and slip as a ratio (|sx| <= 1 while the wheel turns the right
  way), the tyre never gets near the Magic Formula's peak: |fx| stays below
  D sin(C atan(B)) ~ 792 N. Torques needing more than that (|T| / R > 792 N)
  spin the wheel up without limit (Task 3.1) or drive it backwards (Task 3.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable
from vdlab.solver import ODEResult, event, ode45

__all__ = [
    "BRAKING",
    "DRIVING",
    "AccelerationResult",
    "BrakingResult",
    "accelerate",
    "brake_to_stop",
    "handout_stop",
    "magic_formula",
    "slip_ratio",
    "tyre_forces_eom",
]

# Task 3.2 (braking), in the order of tyre_forces_eom's arguments, then the run's.
BRAKING = ParameterTable(
    "Wheel and quarter car, braking (Session 3, Task 3.2)",
    Parameter("m", 300.0, "kg", "a quarter of the car's mass", minimum=0.0, strict=True,
              slider=(50.0, 1000.0, 10.0)),
    Parameter("J", 1.0, "kg*m^2", "wheel's moment of inertia", minimum=0.0, strict=True,
              slider=(0.1, 5.0, 0.1)),
    Parameter("R", 0.3, "m", "rolling radius", minimum=0.0, strict=True,
              slider=(0.15, 0.5, 0.01)),
    Parameter("B", 0.18, "-", "Magic Formula stiffness factor", minimum=0.0, strict=True,
              slider=(0.01, 20.0, 0.01)),
    # C < 2 keeps C atan(B sx) below pi, so the force never changes sign at large slip.
    Parameter("C", 1.5, "-", "Magic Formula shape factor", minimum=0.0, strict=True,
              slider=(0.5, 1.95, 0.01)),
    Parameter("D", 3000.0, "N", "Magic Formula peak force", minimum=0.0,
              slider=(0.0, 6000.0, 50.0)),
    Parameter("T", -300.0, "N*m", "torque on the wheel: + drives, - brakes",
              slider=(-1500.0, 1500.0, 10.0)),
    Parameter("V0", 100 / 3.6, "m/s", "speed at the start", minimum=0.0,
              slider=(0.0, 200 / 3.6, 1 / 3.6), symbol="V_0", display="km/h"),
    Parameter("t_end", 10.0, "s", "length of the simulation (driving)", minimum=0.0, strict=True,
              slider=(1.0, 30.0, 0.5), symbol=r"t_\mathrm{end}"),
)
# Task 3.1 (driving from rest): the same wheel and tyre.
DRIVING = BRAKING.with_defaults(
    "Wheel and quarter car, driving (Session 3, Task 3.1)", T=500.0, V0=0.0)
_check = BRAKING.check
_BRAKE = BRAKING.defaults()
_DRIVE = DRIVING.defaults()

# Tight tolerances for accurate=True: far below anything a plot can show.
ACCURATE = {"rtol": 1e-10, "atol": 1e-12}


def _slip_scalar(Vx: float, omega: float, R: float) -> float:
    wR = omega * R
    if Vx == wR:  # rolling freely, including standing still
        return 0.0
    if (Vx > 0 and omega < 0) or (Vx < 0 and omega > 0):  # wheel turns the wrong way
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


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
    _check(R=R)
    if _is_number(Vx) and _is_number(omega):
        return _slip_scalar(_validate.finite("Vx", Vx), _validate.finite("omega", omega), R)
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


def magic_formula(sx, B: float, C: float, D: float):
    """Longitudinal tyre force fx = -D sin(C atan(B sx)) [N].

    B stiffness factor [-], C shape factor [-], D peak force [N]. The sign is
    the handout's: positive slip (braking) gives a negative, retarding force.
    """
    _check(B=B, C=C, D=D)
    if _is_number(sx):
        return -D * math.sin(C * math.atan(B * _validate.finite("sx", sx)))
    sx = _validate.array("sx", sx, "slip ratios")
    return -D * np.sin(C * np.arctan(B * sx))


def tyre_forces_eom(
    t: float, z, m: float, J: float, R: float, B: float, C: float, D: float, T: float
) -> np.ndarray:
    """Derivative of the wheel-and-car state, the handout's Eq. 3.9.

        xdot = Vx,   Vxdot = fx / m,   omegadot = T / J - (R / J) fx

    t [s], z = [x, Vx, omega] [m, m/s, rad/s], m [kg], J [kg*m^2], R [m],
    B, C [-], D [N], T [N*m] (+ drive, - brake).
    """
    _x, Vx, omega = _validate.state("z", z, 3, "x, Vx, omega")
    _validate.finite("t", t)
    _check(m=m, J=J, T=T)
    sx = slip_ratio(float(Vx), float(omega), R)  # also checks R
    fx = magic_formula(sx, B, C, D)  # also checks B, C, D
    return np.array([Vx, fx / m, T / J - (R / J) * fx])


@dataclass(frozen=True)
class BrakingResult:
    """The answer of Task 3.2 and the trajectory up to the stop.

    t_stop [s], x_stop [m]: when and where the car stops (Vx = 0).
    omega_stop [rad/s]: the wheel speed at that moment.
    t, Z: the solution up to and including the stop; Z[:, 1] is Vx.
    solution: the last ode45 result (the one that found the stop; a hard brake
    may need more than one window). method: how the stop was reached.
    """

    t_stop: float
    x_stop: float
    omega_stop: float
    t: np.ndarray
    Z: np.ndarray
    solution: ODEResult
    method: str

    def __iter__(self):
        yield self.t
        yield self.Z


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


def _tyre_params(m, J, R, B, C, D) -> None:
    _check(m=m, J=J, R=R, B=B, C=C, D=D)


def _solver_options(accurate: bool, options: dict) -> dict:
    if not isinstance(accurate, bool):
        raise TypeError(f"accurate must be True or False, got {accurate!r}")
    allowed = {"rtol", "atol", "max_step", "first_step", "refine"}
    unknown = set(options) - allowed
    if unknown:
        raise TypeError(
            f"unknown solver option(s) {sorted(unknown)}; allowed: {sorted(allowed)}"
        )
    return {**(ACCURATE if accurate else {}), **options}


def brake_to_stop(
    T: float = _BRAKE["T"],
    V0: float = _BRAKE["V0"],
    m: float = _BRAKE["m"],
    J: float = _BRAKE["J"],
    R: float = _BRAKE["R"],
    B: float = _BRAKE["B"],
    C: float = _BRAKE["C"],
    D: float = _BRAKE["D"],
    *,
    accurate: bool = False,
    **solver_options,
) -> BrakingResult:
    """Task 3.2: brake from V0 [m/s] with a constant torque T < 0 [N*m] until Vx = 0.

    The wheel starts rolling (omega0 = V0 / R). The stop is located by a
    terminal event on Vx = 0, so ``t_stop`` is accurate to the solver's
    tolerance rather than to the spacing of output points. ``accurate=True``
    uses rtol = 1e-10, atol = 1e-12; any ode45 option (rtol, atol, max_step, ...)
    can also be given directly.

    Near the stop the wheel turns backwards and the slip ratio grows like 1/Vx,
    which makes the equations stiff. If the explicit solver's step size
    collapses there, the remaining stretch is finished with LSODA, a solver that
    switches to an implicit (stiff) method by itself, so the call never aborts.
    """
    T = _validate.finite("T", T)
    if not T < 0:
        raise ValueError(
            f"T must be a brake torque < 0 N*m, got T = {T!r}. (The handout's text says "
            "T = 300 N*m for braking, but its code uses -300: with +300 the car never stops.)"
        )
    V0 = _validate.positive("V0", V0, "m/s")
    _tyre_params(m, J, R, B, C, D)
    options = _solver_options(accurate, solver_options)

    def rhs(t, z):
        return tyre_forces_eom(t, z, m, J, R, B, C, D, T)

    stopped = event(lambda t, z: z[1], terminal=True, direction=-1)
    # While the tyre can balance the brake, m R Vx + J omega reaches zero exactly
    # when the car stops, at P0 / |T|. Harder brakes spin the wheel backwards
    # and the car stops later, so the window is extended until the stop is found.
    window = V0 * (m * R + J / R) / abs(T) + 1.0
    t_parts, Z_parts = [np.array([0.0])], [np.array([[0.0, V0, V0 / R]])]
    method = "ode45 (Dormand-Prince) with a terminal event on Vx = 0"
    for _ in range(30):
        t_start, z_start = float(t_parts[-1][-1]), Z_parts[-1][-1]
        sol = ode45(rhs, [t_start, t_start + window], z_start, events=stopped, **options)
        t_parts.append(sol.t[1:])
        Z_parts.append(sol.Z[1:])
        if sol.status == -1:  # step size collapsed near the stop: finish with a stiff solver
            rest = solve_ivp(
                rhs, [sol.t[-1], sol.t[-1] + window], sol.Z[-1], method="LSODA",
                events=stopped, rtol=options.get("rtol", 1e-3), atol=options.get("atol", 1e-6),
            )
            t_parts.append(rest.t[1:])
            Z_parts.append(rest.y.T[1:])
            method += ", finished with LSODA after the step size collapsed"
            if rest.status == 1:
                break
        elif sol.status == 1:
            break
        window *= 2
    else:
        raise RuntimeError(
            f"the car did not stop within {t_parts[-1][-1]:.3g} s (T = {T} N*m, V0 = {V0} m/s)"
        )
    t = np.concatenate(t_parts)
    Z = np.concatenate(Z_parts)
    return BrakingResult(
        t_stop=float(t[-1]), x_stop=float(Z[-1, 0]), omega_stop=float(Z[-1, 2]),
        t=t, Z=Z, solution=sol, method=method,
    )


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
    accurate: bool = False,
    **solver_options,
) -> AccelerationResult:
    """Task 3.1: drive with a constant torque T [N*m] from speed V0 [m/s] for t_end [s].

    The wheel starts rolling (omega0 = V0 / R); from standstill that is 0.
    Returns x, Vx and omega at t_end and the whole trajectory.
    """
    T = _validate.finite("T", T)
    t_end = _validate.positive("t_end", t_end, "s")
    V0 = _validate.nonnegative("V0", V0, "m/s")
    _tyre_params(m, J, R, B, C, D)
    options = _solver_options(accurate, solver_options)
    sol = ode45(
        lambda t, z: tyre_forces_eom(t, z, m, J, R, B, C, D, T),
        [0.0, t_end], [0.0, V0, V0 / R], **options,
    )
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
    where an event finds the crossing to the solver's tolerance.
    """
    t = _validate.array("t", t, "times in seconds")
    x = _validate.array("x", x, "distances in m")
    Vx = _validate.array("Vx", Vx, "speeds in m/s")
    if not (t.ndim == 1 and t.shape == x.shape == Vx.shape and t.size >= 2):
        raise ValueError(
            f"t, x and Vx must be 1-D arrays of one length >= 2, got {t.shape}, "
            f"{x.shape}, {Vx.shape}"
        )
    exact = np.flatnonzero(Vx == 0)
    if exact.size:
        k = exact[0]
        return float(t[k]), float(x[k])
    negative = np.flatnonzero(Vx < 0)
    if negative.size == 0 or negative[0] == 0:
        raise ValueError("Vx never crosses from positive to negative: the car does not stop")
    k = negative[0]
    return float((t[k - 1] + t[k]) / 2), float((x[k - 1] + x[k]) / 2)
