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

import warnings
from collections.abc import Callable

import numpy as np

from vdlab import _validate
from vdlab.roads import SineRoad, StepRoad, sine_road, step_road

__all__ = [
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

_SINE = sine_road()
_STEP = step_road()


class ImpulseDroppedWarning(UserWarning):
    """The one-mass model met an ideal step road whose ydot impulse it cannot feel."""


def _check_road(road: object) -> None:
    if not callable(road):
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
    _validate.nonnegative("g", g, "m/s^2")
    _validate.positive("m", m, "kg")
    _validate.positive("K", K, "N/m")
    _validate.nonnegative("c", c, "N*s/m")
    t = _validate.finite("t", t)
    if road is not _SINE:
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
    y, ydot = road(t)
    z1dot = z2
    z2dot = -g - (K / m) * (z1 - y) - (c / m) * (z2 - ydot)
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
    _validate.nonnegative("g", g, "m/s^2")
    _validate.positive("mu", mu, "kg")
    _validate.positive("ms", ms, "kg")
    _validate.positive("K", K, "N/m")
    _validate.positive("kt", kt, "N/m")
    _validate.nonnegative("c", c, "N*s/m")
    t = _validate.finite("t", t)
    if road is not _STEP:
        _check_road(road)
    y, _ydot = road(t)
    z1dot = z2
    z2dot = -g - (K / ms) * (z1 - z3) - (c / ms) * (z2 - z4)
    z3dot = z4
    z4dot = -g - (kt / mu) * (z3 - y) + (K / mu) * (z1 - z3) + (c / mu) * (z2 - z4)
    return np.array([z1dot, z2dot, z3dot, z4dot])


def static_equilibrium_1mass(g: float, m: float, K: float, y: float = 0.0) -> float:
    """Rest position of the one-mass body [m] on a road at height y: x = y - m g / K."""
    _validate.nonnegative("g", g, "m/s^2")
    _validate.positive("m", m, "kg")
    _validate.positive("K", K, "N/m")
    return _validate.finite("y", y) - m * g / K


def static_equilibrium_2mass(
    g: float, mu: float, ms: float, K: float, kt: float, y: float = 0.0
) -> tuple[float, float]:
    """Rest positions (xs, xu) [m] of the two-mass model on a road at height y.

    The tyre carries both masses, the suspension only the body:
        xu = y - (ms + mu) g / kt,     xs = xu - ms g / K
    """
    _validate.nonnegative("g", g, "m/s^2")
    _validate.positive("mu", mu, "kg")
    _validate.positive("ms", ms, "kg")
    _validate.positive("K", K, "N/m")
    _validate.positive("kt", kt, "N/m")
    xu = _validate.finite("y", y) - (ms + mu) * g / kt
    return xu - ms * g / K, xu


def _trajectory(t, Z, n: int) -> tuple[np.ndarray, np.ndarray]:
    t = _validate.array("t", t, "times in seconds")
    Z = _validate.array("Z", Z)
    if t.ndim != 1 or Z.shape != (t.size, n):
        raise ValueError(
            f"Z must have one row per time and {n} columns, shape ({t.size}, {n}); "
            f"got t of shape {t.shape} and Z of shape {Z.shape}"
        )
    return t, Z


def body_acceleration(t, Z, eom: Callable) -> np.ndarray:
    """Body acceleration [m/s^2] along a solution: the second entry of eom(t, z).

    ``eom`` is the same function that was given to ode45, e.g.
    ``lambda t, z: quarter_2mass_eom(t, z, g, mu, ms, K, kt, c)``. It includes
    gravity, so the body at rest reads 0 and a free fall reads -g.
    """
    if not callable(eom):
        raise TypeError(f"eom must be a function eom(t, z), got {eom!r}")
    t = _validate.array("t", t, "times in seconds")
    Z = _validate.array("Z", Z)
    if t.ndim != 1 or Z.ndim != 2 or Z.shape[0] != t.size:
        raise ValueError(
            f"Z must have one row per time; got t of shape {t.shape} and Z of shape {Z.shape}"
        )
    return np.array([eom(ti, zi)[1] for ti, zi in zip(t, Z, strict=True)])


def suspension_travel_1mass(t, Z, road: Road = _SINE) -> np.ndarray:
    """Spring deflection x - y [m] of the one-mass model (negative = compressed)."""
    t, Z = _trajectory(t, Z, 2)
    _check_road(road)
    return Z[:, 0] - road(t)[0]


def suspension_travel_2mass(Z) -> np.ndarray:
    """Suspension deflection xs - xu [m] of the two-mass model (negative = compressed)."""
    Z = _validate.array("Z", Z)
    if Z.ndim != 2 or Z.shape[1] != 4:
        raise ValueError(f"Z must have 4 columns [xs, xsdot, xu, xudot], got shape {Z.shape}")
    return Z[:, 0] - Z[:, 2]


# Re-exported so `from vdlab.quarter_car import step_road` works next to the EOMs.
__all__ += ["SineRoad", "StepRoad", "sine_road", "step_road"]
