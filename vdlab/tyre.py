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
  (vdlab.braking) locks it instead, and ``brake="abs"`` holds the slip near the peak.

Ranges: the equations (slip_ratio, magic_formula, tyre_forces_eom) take any
positive parameters (the handout's check call has C = 4). The solves
(accelerate, brake_to_stop) keep to the physical ranges of the BRAKING table
and refuse what leaves them, with the reason: C above 1.95 (the force of a
wheel spun to a large slip vanishes at C = 2 and changes sign above), a tyre
stiffer than B = 100 per unit slip, a stop longer than an hour.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable
from vdlab.solver import MATLAB_NAMES, ODEResult, odeset, solve

__all__ = [
    "BRAKING",
    "DRIVING",
    "AccelerationResult",
    "accelerate",
    "handout_stop",
    "magic_formula",
    "peak_slip",
    "slip_ratio",
    "tyre_forces_eom",
]

# Task 3.2 (braking), in the order of tyre_forces_eom's arguments, then the run's.
BRAKING = ParameterTable(
    "Wheel and quarter car, braking (Session 3, Task 3.2)",
    Parameter("m", 300.0, "kg", "a quarter of the car's mass", minimum=1.0, maximum=1e4,
              slider=(50.0, 1000.0, 10.0)),
    Parameter("J", 1.0, "kg*m^2", "wheel's moment of inertia", minimum=1e-4, maximum=100.0,
              slider=(0.1, 5.0, 0.1)),
    Parameter("R", 0.3, "m", "rolling radius", minimum=0.05, maximum=2.0,
              slider=(0.15, 0.5, 0.01)),
    Parameter("B", 0.18, "-", "Magic Formula stiffness factor", minimum=1e-3, maximum=100.0,
              slider=(0.01, 20.0, 0.01)),
    Parameter("C", 1.5, "-", "Magic Formula shape factor", minimum=0.1, maximum=1.95,
              slider=(0.5, 1.95, 0.01)),
    Parameter("D", 3000.0, "N", "Magic Formula peak force", minimum=0.0, maximum=1e5,
              slider=(0.0, 6000.0, 50.0)),
    Parameter("T", -300.0, "N*m", "torque on the wheel: + drives, - brakes", minimum=-1e5,
              maximum=1e5, slider=(-1500.0, 1500.0, 10.0)),
    Parameter("E", 0.0, "-", "Magic Formula curvature factor (0 in the handout)", minimum=-10.0,
              maximum=1.0, slider=(-2.0, 1.0, 0.05)),
    Parameter("V0", 100 / 3.6, "m/s", "speed at the start", minimum=0.0, maximum=150.0,
              slider=(0.0, 200 / 3.6, 1 / 3.6), symbol="V_0", display="km/h"),
    Parameter("t_end", 10.0, "s", "length of the simulation (and longest stop)", minimum=0.0,
              strict=True, maximum=3600.0, slider=(1.0, 30.0, 0.5), symbol=r"t_\mathrm{end}"),
)
# Task 3.1 (driving from rest): the same wheel and tyre.
DRIVING = BRAKING.with_defaults(
    "Wheel and quarter car, driving (Session 3, Task 3.1)", T=500.0, V0=0.0)
_BRAKE = BRAKING.defaults()
_DRIVE = DRIVING.defaults()

# Why a range ends where it does, added to the error message.
_WHY = {
    "C": "as C nears 2 the force of a wheel spun to a large slip falls to zero, and above 2 "
         "it changes sign (C atan(B s) passes pi), so a braking tyre would push the car "
         "forwards. Measured longitudinal tyres have C of about 1.6",
    "E": "with E > 1 the curvature term makes the force fall back through zero and change "
         "sign as the slip grows",
}


# The equations themselves are defined far beyond the physical ranges (the handout's
# check call has C = 4): slip_ratio, magic_formula and tyre_forces_eom only ask for
# the signs below. The solves, sliders and explorers keep to BRAKING's ranges.
_FORMULA = ParameterTable(
    "Wheel and tyre equations: where they are defined",
    *(replace(BRAKING[name], minimum=0.0, strict=True, maximum=math.inf) for name in "mJRBC"),
    replace(BRAKING["D"], maximum=math.inf),
    replace(BRAKING["T"], minimum=-math.inf, maximum=math.inf),
)


# The equation of motion's check, positional and fast: it runs at every step of a solve.
_check_eom_fast = ParameterTable("", *_FORMULA.values(), BRAKING["E"]).checker(
    "m", "J", "R", "B", "C", "D", "T", "E")


def _check(formula: bool = False, **values: object) -> None:
    """Check tyre parameters against BRAKING; say why where the range is physics.

    The reasons in _WHY are for the upper ends (C near 2, E above 1): a value
    below the lower end is told only the range.
    """
    for name, value in values.items():
        p = (_FORMULA if formula and name in _FORMULA else BRAKING)[name]
        try:
            p.check(value)
        except ValueError as error:
            if name in _WHY and value > p.maximum:
                raise ValueError(f"{error}: {_WHY[name]}") from None
            raise


# Tight tolerances for accurate=True: far below anything a plot can show.
ACCURATE = {"rtol": 1e-10, "atol": 1e-12}

# The Magic Formula is fitted to slip as a ratio (the handout) or in percent.
_SLIP_SCALE = {"ratio": 1.0, "percent": 100.0}


def _slip_scale(slip: object) -> float:
    scale = _SLIP_SCALE.get(slip) if isinstance(slip, str) else None
    if scale is None:
        raise ValueError(
            f"slip must be 'ratio' (the Magic Formula takes sx, as in the handout) or "
            f"'percent' (it takes 100 sx), got slip = {slip!r}"
        )
    return scale


def _slip_scale_for_solve(slip: object, B: float) -> float:
    """The slip scale, after checking that B per unit slip ratio stays in BRAKING's range."""
    scale = _slip_scale(slip)
    largest = BRAKING["B"].maximum
    if B * scale > largest:
        raise ValueError(
            f"B = {B!r} is too stiff with slip = {slip!r}: the formula takes {scale:g} sx, so "
            f"that is B = {B * scale:g} per unit slip ratio, above the {largest:g} the solves "
            "resolve (the force would peak at a slip finer than the solver's rtol). Tyres "
            "fitted to slip in percent have B of about 0.05 to 0.3."
        )
    return scale


def _slip_scalar(Vx: float, omega: float, R: float) -> float:
    wR = omega * R
    if Vx == wR:  # rolling freely, including standing still
        return 0.0
    if (Vx > 0 and omega < 0) or (Vx < 0 and omega > 0):  # wheel turns the wrong way
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _fx(sx: float, B: float, C: float, D: float, E: float, scale: float) -> float:
    """The Magic Formula for one slip ratio, unchecked: the solves' inner loop."""
    Bs = B * (scale * sx)
    if E:
        Bs -= E * (Bs - math.atan(Bs))
    return -D * math.sin(C * math.atan(Bs))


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
    _check(formula=True, R=R)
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
    _check(formula=True, B=B, C=C, D=D, E=E)
    scale = _slip_scale(slip)
    if _is_number(sx):
        return _fx(_validate.finite("sx", sx), B, C, D, E, scale)
    Bs = B * (scale * _validate.array("sx", sx, "slip ratios"))
    if E:
        Bs = Bs - E * (Bs - np.arctan(Bs))
    return -D * np.sin(C * np.arctan(Bs))


def peak_slip(B: float, C: float, E: float = _BRAKE["E"], *, slip: str = "ratio") -> float:
    """The slip ratio sx > 0 [-] where the Magic Formula's force is largest, |fx| = D.

    There C atan(phi) = pi/2, with phi = B s - E (B s - atan(B s)), so
    phi = tan(pi / (2 C)); for E = 0 that is s = tan(pi / (2 C)) / B. With
    C <= 1 the force rises towards D sin(C pi/2) forever: the answer is inf.
    The handout's tyre (B = 0.18, C = 1.5) peaks at sx = 9.6 as a ratio and at
    sx = 0.096 (9.6 %) in percent.
    """
    _check(formula=True, B=B, C=C, E=E)
    scale = _slip_scale(slip)
    if C <= 1:
        return math.inf
    target = math.tan(math.pi / (2 * C))
    if E == 0:
        return target / (B * scale)

    def phi(x: float) -> float:  # increases with x for every E <= 1
        return x - E * (x - math.atan(x)) - target

    if E == 1 and target >= math.pi / 2:  # phi = atan(x) never gets there
        return math.inf
    high = 1.0
    while phi(high) < 0:
        high *= 2
    return brentq(phi, 0.0, high, xtol=1e-15, rtol=1e-14) / (B * scale)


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
        _check(formula=True, m=m, J=J, R=R, B=B, C=C, D=D, T=T, E=E)
        raise
    fx = _fx(_slip_scalar(float(Vx), float(omega), R), B, C, D, E, _slip_scale(slip))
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


def odeset_name(name: str) -> str:
    """An option's vdlab name: rtol for RelTol or reltol (as ode45 reads MATLAB's names)."""
    return MATLAB_NAMES.get(name.lower(), name) if isinstance(name, str) else name


# The ode45 options the solves pass through, with MATLAB's names (odeset's spelling too).
SOLVER_OPTIONS = {"rtol": "RelTol", "atol": "AbsTol", "max_step": "MaxStep",
                  "first_step": "InitialStep", "refine": "Refine"}


def _solver_options(accurate: bool, options: dict, caller: str) -> dict:
    """``options`` with MATLAB's names read as ode45 reads them (odeset), checked for the solves."""
    if not isinstance(accurate, bool):
        raise TypeError(f"accurate must be True or False, got {accurate!r}")
    allowed = ", ".join(f"{k} ({m})" for k, m in SOLVER_OPTIONS.items())
    unknown = [name for name in options if odeset_name(name) not in SOLVER_OPTIONS]
    if unknown:
        raise TypeError(
            f"{caller} got the unknown solver option {unknown[0]!r}; the options it passes to "
            f"ode45 are {allowed}, in either spelling"
        )
    spellings: dict = {}
    for name in options:
        spellings.setdefault(odeset_name(name), []).append(name)
    twice = [names for names in spellings.values() if len(names) > 1]
    if twice:
        raise TypeError(f"{caller} got the option {odeset_name(twice[0][0])} twice, as "
                        f"{' and '.join(twice[0])}: give it once")
    named = odeset(**options)  # MATLAB's names read as ode45 reads them
    return {**(ACCURATE if accurate else {}), **named}


def _wheel_rhs(m, J, R, B, C, D, E, scale, torque: Callable) -> Callable:
    """The EOM with the parameters checked once, and a brake torque(Vx, omega, fx)."""

    def rhs(t, z):
        _x, Vx, omega = z.tolist()  # Python floats: their arithmetic is twice numpy's speed
        fx = _fx(_slip_scalar(Vx, omega, R), B, C, D, E, scale)
        return np.array([Vx, fx / m, torque(Vx, omega, fx) / J - (R / J) * fx])

    return rhs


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
    (RelTol=1e-8); ``accurate=True`` sets rtol = 1e-10, atol = 1e-12. Returns x, Vx and omega at
    t_end and the whole trajectory.
    """
    T = _validate.finite("T", T)
    t_end = _validate.positive("t_end", t_end, "s")
    V0 = _validate.nonnegative("V0", V0, "m/s")
    _check(T=T, t_end=t_end, V0=V0, m=m, J=J, R=R, B=B, C=C, D=D, E=E)
    scale = _slip_scale_for_solve(slip, B)
    options = _solver_options(accurate, solver_options, "accelerate")
    rhs = _wheel_rhs(m, J, R, B, C, D, E, scale, lambda Vx, omega, fx: T)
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


# brake_to_stop (Task 3.2, with its three brakes and ABS) lives in vdlab.braking, which
# builds on this module; it is also reachable from here, loaded on first use.
_BRAKING_NAMES = ("ABS", "BrakingResult", "brake_to_stop")


def __getattr__(name: str):
    if name in _BRAKING_NAMES:
        from vdlab import braking

        return getattr(braking, name)
    raise AttributeError(f"module 'vdlab.tyre' has no attribute {name!r}")
