"""The wheel and tyre equations that vdlab.sessions.tyre.tyre and vdlab.sessions.tyre.braking share.

A wheel carrying a quarter of the car (vdlab.sessions.tyre.tyre explains the model, state
z = [x, Vx, omega]): its parameter table, the checks of its parameters, the
slip ratio and the Magic Formula for one number (the solves' inner loop, no
checks), the right-hand side the solves integrate, and the Magic Formula's peak.
One home for each, so the accelerating wheel (vdlab.sessions.tyre.tyre), the braking one
(vdlab.sessions.tyre.braking) and the explorer (vdlab.sessions.tyre.explorer) use the same rule
for slip in percent and the same equations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from vdlab.ode.solver import MATLAB_NAMES, odeset
from vdlab.parameters import Parameter, ParameterTable

__all__ = ["ACCURATE", "BRAKING", "FORMULA", "SLIP_SCALE", "check_parameters", "peak_slip",
           "slip_scalar", "slip_scale", "slip_scale_for_solve", "solver_options", "tyre_force",
           "wheel_rhs"]

# Task 3.2 (braking), in the order of tyre_forces_eom's arguments, then the run's.
# In a course that gives each student numbers of their own (vdlab.variants), m, C and T
# are picked from their grids (Task 3.1's drive torque from DRIVING's, in tyre.py); every
# lesson of the session holds at each value and each combination:
# - m from 250 to 320 kg (a car of 1000 to 1280 kg): the constant brake still stops car and
#   wheel together within the handout's 10 s run, at V0 (m R + J/R) / |T| <= 9.2 s, so the
#   handout's stop detection finds Vx < 0 in the run; the answers scale with m.
# - C from 1.40 to 1.65 (measured tyres have about 1.6): read as a ratio the tyre still caps
#   at D sin(C atan B) = 740 to 869 N, so Task 3.1's drive (T/R >= 1167 N) spins the wheel,
#   Task 3.2's torque (|T|/R >= 1000 N) turns it backwards, and the pad (R |fx(1)| <= 261
#   N m < |T|) locks it and then holds it. Read in percent the peak moves from 11.5 % to
#   7.8 % slip, inside Extension B's 5 % to 15 % band: ABS still stops shorter than the
#   locked wheel (32-42 m against 37-68 m to 5 km/h), and G1's drive still rolls at a few %
#   of slip.
# - T from -400 to -300 N m: harder than the handout's only, so the stop stays within 10 s.
# tests/sessions/tyre/test_tyre_variants.py checks each lesson at every corner of the grids.
BRAKING = ParameterTable(
    "Wheel and quarter car, braking (Session 3, Task 3.2)",
    Parameter("m", 300.0, "kg", "a quarter of the car's mass", minimum=1.0, maximum=1e4,
              slider=(50.0, 1000.0, 10.0), vary=(250.0, 320.0, 2.0)),
    Parameter("J", 1.0, "kg*m^2", "wheel's moment of inertia", minimum=1e-4, maximum=100.0,
              slider=(0.1, 5.0, 0.1)),
    Parameter("R", 0.3, "m", "rolling radius", minimum=0.05, maximum=2.0,
              slider=(0.15, 0.5, 0.01)),
    Parameter("B", 0.18, "-", "Magic Formula stiffness factor", minimum=1e-3, maximum=100.0,
              slider=(0.01, 20.0, 0.01)),
    Parameter("C", 1.5, "-", "Magic Formula shape factor", minimum=0.1, maximum=1.95,
              slider=(0.5, 1.95, 0.01), vary=(1.4, 1.65, 0.01)),
    Parameter("D", 3000.0, "N", "Magic Formula peak force", minimum=0.0, maximum=1e5,
              slider=(0.0, 6000.0, 50.0)),
    Parameter("T", -300.0, "N*m", "torque on the wheel: + drives, - brakes", minimum=-1e5,
              maximum=1e5, slider=(-1500.0, 1500.0, 10.0), vary=(-400.0, -300.0, 5.0)),
    Parameter("E", 0.0, "-", "Magic Formula curvature factor (0 in the handout)", minimum=-10.0,
              maximum=1.0, slider=(-2.0, 1.0, 0.05)),
    Parameter("V0", 100 / 3.6, "m/s", "speed at the start", minimum=0.0, maximum=150.0,
              slider=(0.0, 200 / 3.6, 1 / 3.6), symbol="V_0", display="km/h"),
    Parameter("t_end", 10.0, "s", "length of the simulation (and longest stop)", minimum=0.0,
              strict=True, maximum=3600.0, slider=(1.0, 30.0, 0.5), symbol=r"t_\mathrm{end}"),
)
# Why a range ends where it does, added to the error message.
WHY = {
    "C": "as C nears 2 the force of a wheel spun to a large slip falls to zero, and above 2 "
         "it changes sign (C atan(B s) passes pi), so a braking tyre would push the car "
         "forwards. Measured longitudinal tyres have C of about 1.6",
    "E": "with E > 1 the curvature term makes the force fall back through zero and change "
         "sign as the slip grows",
}


# The equations themselves are defined far beyond the physical ranges (the handout's
# check call has C = 4): slip_ratio, magic_formula and tyre_forces_eom only ask for
# the signs below. The solves, sliders and explorers keep to BRAKING's ranges.
FORMULA = ParameterTable(
    "Wheel and tyre equations: where they are defined",
    *(replace(BRAKING[name], minimum=0.0, strict=True, maximum=math.inf) for name in "mJRBC"),
    replace(BRAKING["D"], maximum=math.inf),
    replace(BRAKING["T"], minimum=-math.inf, maximum=math.inf),
)


def check_parameters(formula: bool = False, **values: object) -> None:
    """Check tyre parameters against BRAKING; say why where the range is physics.

    The reasons in WHY are for the upper ends (C near 2, E above 1): a value
    below the lower end is told only the range.
    """
    for name, value in values.items():
        p = (FORMULA if formula and name in FORMULA else BRAKING)[name]
        try:
            p.check(value)
        except ValueError as error:
            if name in WHY and value > p.maximum:
                raise ValueError(f"{error}: {WHY[name]}") from None
            raise


# Tight tolerances for accurate=True: far below anything a plot can show.
ACCURATE = {"rtol": 1e-10, "atol": 1e-12}

# The Magic Formula is fitted to slip as a ratio (the handout) or in percent.
SLIP_SCALE = {"ratio": 1.0, "percent": 100.0}


def slip_scale(slip: object) -> float:
    scale = SLIP_SCALE.get(slip) if isinstance(slip, str) else None
    if scale is None:
        raise ValueError(
            f"slip must be 'ratio' (the Magic Formula takes sx, as in the handout) or "
            f"'percent' (it takes 100 sx), got slip = {slip!r}"
        )
    return scale


def slip_scale_for_solve(slip: object, B: float) -> float:
    """The slip scale, after checking that B per unit slip ratio stays in BRAKING's range."""
    scale = slip_scale(slip)
    largest = BRAKING["B"].maximum
    if B * scale > largest:
        raise ValueError(
            f"B = {B!r} is too stiff with slip = {slip!r}: the formula takes {scale:g} sx, so "
            f"that is B = {B * scale:g} per unit slip ratio, above the {largest:g} the solves "
            "resolve (the force would peak at a slip finer than the solver's rtol). Tyres "
            "fitted to slip in percent have B of about 0.05 to 0.3."
        )
    return scale


def slip_scalar(Vx: float, omega: float, R: float) -> float:
    wR = omega * R
    if Vx == wR:  # rolling freely, including standing still
        return 0.0
    if (Vx > 0 and omega < 0) or (Vx < 0 and omega > 0):  # wheel turns the wrong way
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def tyre_force(sx: float, B: float, C: float, D: float, E: float, scale: float) -> float:
    """The Magic Formula for one slip ratio, unchecked: the solves' inner loop."""
    Bs = B * (scale * sx)
    if E:
        Bs -= E * (Bs - math.atan(Bs))
    return -D * math.sin(C * math.atan(Bs))


def peak_slip(B: float, C: float, E: float = BRAKING["E"].default, *,
              slip: str = "ratio") -> float:
    """The slip ratio sx > 0 [-] where the Magic Formula's force is largest, |fx| = D.

    There C atan(phi) = pi/2, with phi = B s - E (B s - atan(B s)), so
    phi = tan(pi / (2 C)); for E = 0 that is s = tan(pi / (2 C)) / B. With
    C <= 1 the force rises towards D sin(C pi/2) forever: the answer is inf.
    The handout's tyre (B = 0.18, C = 1.5) peaks at sx = 9.6 as a ratio and at
    sx = 0.096 (9.6 %) in percent.
    """
    check_parameters(formula=True, B=B, C=C, E=E)
    scale = slip_scale(slip)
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


def odeset_name(name: str) -> str:
    """An option's vdlab name: rtol for RelTol or reltol (as ode45 reads MATLAB's names)."""
    return MATLAB_NAMES.get(name.lower(), name) if isinstance(name, str) else name


# The ode45 options the solves pass through, with MATLAB's names (odeset's spelling too).
SOLVER_OPTIONS = {"rtol": "RelTol", "atol": "AbsTol", "max_step": "MaxStep",
                  "first_step": "InitialStep", "refine": "Refine"}


def solver_options(accurate: bool, options: dict, caller: str) -> dict:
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
    both = [name for name in options if odeset_name(name) in ACCURATE]
    if accurate and both:  # which one would win is a guess: say so instead
        given = ", ".join(f"{name}={options[name]!r}" for name in both)
        sets = " and ".join(f"{k} = {v:g}" for k, v in ACCURATE.items())
        raise TypeError(
            f"{caller} got accurate=True and {given}: accurate=True sets {sets}, so the two "
            f"contradict each other. Give one: accurate=True for the tight tolerances, or "
            f"your own {' and '.join(both)} without accurate=True."
        )
    return {**(ACCURATE if accurate else {}), **named}


def wheel_rhs(m, J, R, B, C, D, E, scale, torque: Callable) -> Callable:
    """The EOM with the parameters checked once, and a brake torque(Vx, omega, fx)."""

    def rhs(t, z):
        _x, Vx, omega = z.tolist()  # Python floats: their arithmetic is twice numpy's speed
        fx = tyre_force(slip_scalar(Vx, omega, R), B, C, D, E, scale)
        return np.array([Vx, fx / m, torque(Vx, omega, fx) / J - (R / J) * fx])

    return rhs
