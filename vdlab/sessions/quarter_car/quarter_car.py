"""Session 2: quarter-car suspension models.

One mass (Task 2.1): the body m [kg] on a spring K [N/m] and a damper c [N*s/m]
that stand on the road y(t):

    m xddot = -m g - K (x - y) - c (xdot - ydot),        z = [x, xdot]

Two masses (Task 2.2): the body ms on the suspension (K, c), the wheel mu on
the tyre (stiffness kt) that stands on the road:

    ms xsddot = -ms g - K (xs - xu) - c (xsdot - xudot)
    mu xuddot = -mu g - kt (xu - y) + K (xs - xu) + c (xsdot - xudot)
    z = [xs, xsdot, xu, xudot]

Positions are measured upwards from where each mass sits with the springs at
their free length, so with gravity the masses sink below zero at rest (see
the static_equilibrium functions): starting from z0 = 0, as the handout does,
the body first drops and then settles.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable
from vdlab.sessions.quarter_car.roads import SineRoad, StepRoad, sine_road, step_road

__all__ = [
    "PARAMETERS_1MASS",
    "PARAMETERS_2MASS",
    "ImpulseDroppedWarning",
    "body_acceleration",
    "quarter_1mass_eom",
    "quarter_2mass_eom",
    "static_equilibrium_1mass",
    "static_equilibrium_2mass",
    "suspension_travel_1mass",
    "suspension_travel_2mass",
]

Road = Callable[[float], tuple]

# Numbers of their own (vdlab.variants): in a course that gives each student theirs, K, c and
# kt are picked from the grids below (K and c are one parameter in both tables, so Task 2.3
# and the explorer run both models with the same suspension). Why the lessons hold over them:
# * K 18-26 kN/m, c 2000-3600 N s/m: the one-mass damping ratio c/(2 sqrt(K m)) stays within
#   0.30-0.64 and the two-mass body mode's within 0.25-0.63, so the body sinks to its rest
#   (-mg/K, 0.17-0.24 m down) and overshoots after the step (40-80 mm) for everyone; K stays
#   below m g / 0.15 m = 28.7 kN/m, so the one-mass body still rests below the stepped road.
# * Task 2.3's kick: the peak on the 10 ms ramp (108-192 m/s^2, above 10 g) stays 10 times
#   every slip's (the kick dropped, c = 0, the sine road, a 100 ms ramp, the answer in g) and
#   a tenth of the 1 ms ramp's; where two slips meet for some K and c, the check names both.
# * kt 150-190 kN/m (the handout's at the top): the tyre stays 6-10 times stiffer than the
#   suspension, so on the 0.5 Hz sine road the wheel follows the road and the two models agree
#   (the same total mass, m = ms + mu: why the masses are not varied); the wheel hop
#   (9.3-11.5 Hz) stays better damped than the body bounce (1.0-1.3 Hz), as G1 says (kt above
#   190 kN/m with K at 18 kN/m would turn that round), and on G4's road c = 2800 N s/m still
#   gives the least tyre-load change of 1400, 2800 and 5600.
# tests/sessions/quarter_car/test_quarter_car_variants.py checks them at every corner.
_K = Parameter("K", 22000.0, "N/m", "suspension spring stiffness", minimum=0.0, strict=True,
               slider=(2000.0, 80000.0, 500.0), vary=(18000.0, 26000.0, 250.0))
_c = Parameter("c", 2800.0, "N*s/m", "suspension damping coefficient", minimum=0.0,
               slider=(0.0, 10000.0, 50.0), vary=(2000.0, 3600.0, 50.0))
_t_end = Parameter("t_end", 10.0, "s", "length of the simulation", minimum=0.0, strict=True,
                   slider=(1.0, 30.0, 0.5), symbol=r"t_\mathrm{end}")

# Task 2.1 (one mass), in the order of quarter_1mass_eom's arguments. Note g = 9.8 here.
PARAMETERS_1MASS = ParameterTable(
    "Quarter car, one mass (Session 2, Task 2.1)",
    Parameter("g", 9.8, "m/s^2", "gravitational acceleration", minimum=0.0,
              slider=(0.0, 25.0, 0.01)),
    Parameter("m", 440.0, "kg", "body mass on the suspension", minimum=0.0, strict=True,
              slider=(100.0, 1000.0, 10.0)),
    _K,
    _c,
    _t_end,
)

# Task 2.2 (two masses), in the order of quarter_2mass_eom's arguments: mu before ms.
PARAMETERS_2MASS = ParameterTable(
    "Quarter car, two masses (Session 2, Task 2.2)",
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration", minimum=0.0,
              slider=(0.0, 25.0, 0.01)),
    Parameter("mu", 40.0, "kg", "unsprung mass: wheel, hub and brake", minimum=0.0, strict=True,
              slider=(10.0, 150.0, 1.0), symbol="m_u"),
    Parameter("ms", 400.0, "kg", "sprung mass: the body's share on this wheel", minimum=0.0,
              strict=True, slider=(100.0, 1000.0, 10.0), symbol="m_s"),
    _K,
    Parameter("kt", 190000.0, "N/m", "tyre vertical stiffness", minimum=0.0, strict=True,
              slider=(50000.0, 500000.0, 5000.0), symbol="k_t",
              vary=(150000.0, 190000.0, 2500.0)),
    _c,
    _t_end,
)
_check1 = PARAMETERS_1MASS.check
_check2 = PARAMETERS_2MASS.check
_check1_eom = PARAMETERS_1MASS.checker("g", "m", "K", "c")
_check2_eom = PARAMETERS_2MASS.checker("g", "mu", "ms", "K", "kt", "c")

_SINE = sine_road()
_STEP = step_road()


class ImpulseDroppedWarning(UserWarning):
    """The one-mass model met an ideal step road whose ydot impulse it cannot feel."""


def _check_road(road: object) -> None:
    if not callable(road):  # a function (or a SineRoad/StepRoad) of t
        raise TypeError(f"road must be a function road(t) -> (y, ydot), got {road!r}")


def quarter_1mass_eom(
    t: float, z, g: float, m: float, K: float, c: float, road: Road = _SINE
) -> np.ndarray:
    """Derivative of the one-mass quarter-car state, the handout's Eq. 2.5.

        z1dot = z2
        z2dot = -g - (K/m)(z1 - y) - (c/m)(z2 - ydot)

    t [s], z = [x, xdot] [m, m/s], g [m/s^2], m [kg], K [N/m], c [N*s/m];
    road(t) -> (y, ydot) [m, m/s], by default the handout's y = 0.1 sin(pi t).
    Returns [xdot, xddot] in [m/s, m/s^2].
    """
    z1, z2 = _validate.state("z", z, 2, "x, xdot")
    _check1_eom(g, m, K, c)
    t = _validate.finite("t", t)
    _check_road(road)
    if getattr(road, "has_impulse", False) and c != 0:
        warnings.warn(
            "This road is an ideal step: its ydot is an impulse that cannot be "
            "returned as a number, so ydot = 0 is used and the damper's kick "
            f"(a jump of c*height/m = {c * road.height / m:.3g} m/s in xdot) is lost. "
            "This is what the handout's swapped code does. For the physical "
            "answer use step_road(rise_time=0.01).",
            ImpulseDroppedWarning,
            stacklevel=2,
        )
    y, ydot = _validate.road_values(road, t)
    z1dot = z2
    z2dot = -g - (K / m) * (z1 - y) - (c / m) * (z2 - ydot)
    if not -math.inf < z2dot < math.inf:  # float division never raises, it gives inf
        raise _validate.not_finite("quarter_1mass_eom", "xddot", t, z, g=g, m=m, K=K, c=c)
    return np.array([z1dot, z2dot])


def quarter_2mass_eom(
    t: float,
    z,
    g: float,
    mu: float,
    ms: float,
    K: float,
    kt: float,
    c: float,
    road: Road = _STEP,
) -> np.ndarray:
    """Derivative of the two-mass quarter-car state, the handout's Eq. 2.12.

    Note the handout's argument order: wheel mass mu comes before body mass ms.

        z1dot = z2
        z2dot = -g - (K/ms)(z1 - z3) - (c/ms)(z2 - z4)
        z3dot = z4
        z4dot = -g - (kt/mu)(z3 - y) + (K/mu)(z1 - z3) + (c/mu)(z2 - z4)

    t [s], z = [xs, xsdot, xu, xudot] [m, m/s, m, m/s], g [m/s^2], mu and ms
    [kg], K and kt [N/m], c [N*s/m]; road(t) -> (y, ydot) [m, m/s], by default the
    handout's 0.15 m step at t = 2 s. Only y enters: the tyre has no damping.
    Returns [xsdot, xsddot, xudot, xuddot].
    """
    z1, z2, z3, z4 = _validate.state("z", z, 4, "xs, xsdot, xu, xudot")
    _check2_eom(g, mu, ms, K, kt, c)
    t = _validate.finite("t", t)
    _check_road(road)
    y, _ydot = _validate.road_values(road, t)
    z1dot = z2
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z3dot = z4
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    if not (-math.inf < z2dot < math.inf and -math.inf < z4dot < math.inf):
        raise _validate.not_finite("quarter_2mass_eom", "xsddot and xuddot", t, z, g=g, mu=mu,
                                   ms=ms, K=K, kt=kt, c=c)
    return np.array([z1dot, z2dot, z3dot, z4dot])


@_validate.arguments("(The damping c does not change the rest position.)")
def static_equilibrium_1mass(g: float, m: float, K: float, *, y: float = 0.0) -> float:
    """Rest position of the one-mass body [m] on a road at height y: x = y - m g / K.

    y only by name (``y=0.15``): a fourth number would otherwise be taken as y
    (c, say, as in the eom's arguments) and give a wrong rest position.
    """
    _check1(g=g, m=m, K=K)
    return _validate.finite("y", y) - m * g / K


@_validate.arguments("(The damping c does not change the rest positions.)")
def static_equilibrium_2mass(
    g: float, mu: float, ms: float, K: float, kt: float, *, y: float = 0.0
) -> tuple[float, float]:
    """Rest positions (xs, xu) [m] of the two-mass model on a road at height y (by name
    only, as for static_equilibrium_1mass).

    The tyre carries both masses, the suspension only the body:
        xu = y - (ms + mu) g / kt,     xs = xu - ms g / K
    """
    _check2(g=g, mu=mu, ms=ms, K=K, kt=kt)
    xu = _validate.finite("y", y) - (ms + mu) * g / kt
    return xu - ms * g / K, xu


def trajectory(t, Z, n: int, labels: str, at_least: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """t as 1-D output times (any vector shape) and Z with one row of n states per time."""
    t = _validate.times("t", t, at_least=at_least)
    return t, _validate.rows_per_time("Z", Z, t.size, n, labels)


def body_acceleration(t, Z, eom: Callable) -> np.ndarray:
    """Body acceleration [m/s^2] along a solution: the second entry of eom(t, z).

    ``eom`` is the same function that was given to ode45, e.g.
    ``lambda t, z: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c)``. It includes
    gravity, so the body at rest reads 0 and a free fall reads -g. t may be any
    vector (row, column, list); the answer has one value per time. As in ode45,
    eom gets each row of Z as a read-only copy and must return one derivative per
    state (a list, an array or a column); anything else is an error naming it.
    """
    if not callable(eom):
        raise TypeError(f"eom must be a function eom(t, z), got {eom!r}")
    _validate.time_first(eom, "eom")
    t, Z = trajectory(t, Z, (2, 4), "2 columns [x, xdot] or 4 [xs, xsdot, xu, xudot]")
    n = Z.shape[1]
    labels = "x, xdot" if n == 2 else "xs, xsdot, xu, xudot"
    out = []
    for ti, zi in zip(t.tolist(), Z, strict=True):
        z = zi.copy()
        z.setflags(write=False)  # the eom gets its own read-only copy, as in ode45
        try:
            zdot = eom(ti, z)
        except ValueError as error:
            if "read-only" in str(error):
                raise ValueError(_validate.ALIASING_MESSAGE) from None
            raise
        out.append(_body_entry(zdot, n, ti, labels))
    return np.array(out)


def _body_entry(zdot: object, n: int, t: float, labels: str) -> float:
    """The second entry of eom's result, which must be one derivative per state (as ode45
    takes it: a list, an array or a column); a number alone is not."""
    wanted = (f"eom(t, z) must return the {n} derivatives of the state [{labels}], as for "
              f"ode45 (body_acceleration reads the second, the body's acceleration)")
    try:
        arr = _validate.real_array("eom(t, z)", zdot, "numbers")
    except TypeError:
        raise TypeError(f"{wanted}; at t = {t!r} s it returned {_validate.show(zdot)}") from None
    if arr.size == n and (arr.ndim == 1 or (arr.ndim == 2 and 1 in arr.shape)):
        return float(arr.reshape(n)[1])
    raise ValueError(f"{wanted}; at t = {t!r} s it returned {_validate.show(zdot)}, "
                     f"{arr.size} number{'s' if arr.size != 1 else ''} of shape {arr.shape}")


def suspension_travel_1mass(t, Z, road: Road = _SINE) -> np.ndarray:
    """Spring deflection x - y [m] of the one-mass model (negative = compressed).

    ``road`` as given to the EOM; one written for one time at a time works too.
    """
    t, Z = trajectory(t, Z, 2, "2 columns [x, xdot]")
    y, _ydot = _validate.road_on_times(road, t)
    return Z[:, 0] - y


def suspension_travel_2mass(Z) -> np.ndarray:
    """Suspension deflection xs - xu [m] of the two-mass model (negative = compressed)."""
    Z = _validate.array("Z", Z)
    if Z.ndim != 2 or Z.shape[1] != 4:
        raise ValueError(f"Z must have 4 columns [xs, xsdot, xu, xudot], got shape {Z.shape}")
    return Z[:, 0] - Z[:, 2]


# Re-exported so `from vdlab.quarter_car import step_road` works next to the EOMs.
__all__ += ["SineRoad", "StepRoad", "sine_road", "step_road"]
