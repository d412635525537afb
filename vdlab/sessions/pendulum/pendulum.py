"""Session 1: the pendulum with viscous damping.

A point mass m [kg] on a massless rod of length L [m], angle theta [rad] from
the downward vertical, friction moment -b * thetadot [N*m]:

    m L^2 thetaddot = -m g L sin(theta) - b thetadot

State z = [theta, thetadot] (rad, rad/s).
"""

from __future__ import annotations

import math

import numpy as np

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable

__all__ = ["PARAMETERS", "TASK4", "pendulum_energy", "pendulum_eom", "pendulum_xy"]

# The handout's Task 2 values, in the order of pendulum_eom's arguments, then the run's.
# In a course that gives each student numbers of their own (vdlab.variants), L and b are
# picked from their grids: from 2 to 4 m the pendulum still swings several times in the
# 10 s run (the period 2.8-4.0 s), and with b up to 1.5 N m s/rad it stays lightly damped
# (damping ratio below 0.1), so Task 2's plot and its small-angle question still hold.
PARAMETERS = ParameterTable(
    "Pendulum (Session 1)",
    Parameter("g", 9.81, "m/s^2", "gravitational acceleration", minimum=0.0,
              slider=(1.0, 25.0, 0.01)),
    Parameter("L", 3.0, "m", "length of the rod", minimum=0.0, strict=True,
              slider=(0.1, 5.0, 0.05), vary=(2.0, 4.0, 0.05)),
    Parameter("b", 1.0, "N*m*s/rad", "viscous friction coefficient at the pivot", minimum=0.0,
              slider=(0.0, 20.0, 0.1), vary=(0.5, 1.5, 0.05)),
    Parameter("m", 1.0, "kg", "mass of the bob", minimum=0.0, strict=True,
              slider=(0.1, 5.0, 0.1)),
    Parameter("theta0", math.radians(30), "rad", "initial angle from the downward vertical",
              minimum=-math.pi, maximum=math.pi, slider=(math.radians(-175), math.radians(175),
                                                         math.radians(1)),
              symbol=r"\theta_0", display="deg"),
    Parameter("t_end", 10.0, "s", "length of the simulation", minimum=0.0, strict=True,
              slider=(1.0, 30.0, 0.5), symbol=r"t_\mathrm{end}"),
)

# Task 4's case, "modify your program": the 0.5 m pendulum without friction, the rest as
# in Task 2 (the handout's study; the notebook's exercise picks this one). A student of
# their own gets a length from 0.5 to 0.9 m: a short pendulum, whose period (1.4-1.9 s)
# is far from Task 2's, measured over several swings in 10 s.
TASK4 = PARAMETERS.with_defaults("Pendulum, Task 4's case (Session 1)", L=0.5, b=0.0,
                                 vary={"L": (0.5, 0.9, 0.01)})

_check = PARAMETERS.check
_check_eom = PARAMETERS.checker("g", "L", "b", "m")


def pendulum_eom(t: float, z, g: float, L: float, b: float, m: float) -> np.ndarray:
    """Derivative of the pendulum state, the handout's Eq. 1.5.

        z1dot = z2
        z2dot = -(g/L) sin(z1) - b/(m L^2) z2

    t [s] (unused: the pendulum does not depend on time), z = [theta, thetadot]
    [rad, rad/s], g [m/s^2], L [m], b [N*m*s/rad], m [kg].
    Returns [thetadot, thetaddot] in [rad/s, rad/s^2].
    """
    z1, z2 = _validate.state("z", z, 2, "theta, thetadot")
    _validate.finite("t", t)
    _check_eom(g, L, b, m)
    try:
        z1dot = z2
        z2dot = -(g / L) * math.sin(z1) - (b / (m * L**2)) * z2
    except (OverflowError, ZeroDivisionError):  # L**2 beyond 1e308, or down to 0
        z2dot = math.nan
    if not -math.inf < z2dot < math.inf:
        raise _validate.not_finite("pendulum_eom", "thetaddot", t, z, g=g, L=L, b=b, m=m)
    return np.array([z1dot, z2dot])


def pendulum_xy(theta, L: float) -> tuple[np.ndarray, np.ndarray]:
    """Position of the mass [m]: x = L sin(theta), y = -L cos(theta) (pivot at the origin)."""
    _check(L=L)
    theta = _validate.array("theta", theta, "angles in radians")
    return L * np.sin(theta), -L * np.cos(theta)


def pendulum_energy(theta, theta_dot, g: float, L: float, m: float) -> np.ndarray:
    """Total mechanical energy [J], zero with the mass at rest at the bottom.

        E = 1/2 m L^2 thetadot^2 + m g L (1 - cos theta)

    Friction can only remove it: dE/dt = -b thetadot^2 <= 0.
    """
    _check(g=g, L=L, m=m)
    theta = _validate.array("theta", theta, "angles in radians")
    theta_dot = _validate.array("theta_dot", theta_dot, "angular velocities in rad/s")
    if theta.shape != theta_dot.shape:
        raise ValueError(
            f"theta and theta_dot must have the same shape, got {theta.shape} and "
            f"{theta_dot.shape}"
        )
    return 0.5 * m * L**2 * theta_dot**2 + m * g * L * (1 - np.cos(theta))


# ---------------------------------------------------------------------------
# Beyond the handout: the exact period and the small-angle (linear) pendulum
# ---------------------------------------------------------------------------
def pendulum_period(theta0, g: float, L: float):
    """Exact period [s] of the undamped pendulum released at rest from theta0 [rad].

        T = 4 sqrt(L / g) K(k),   k = sin(theta0 / 2)

    K is the complete elliptic integral of the first kind (scipy.special.ellipk,
    which takes m = k^2). For small angles T -> 2 pi sqrt(L / g), the period of
    the linear pendulum, and T grows without bound as |theta0| -> pi (released
    upside down, the mass never comes back: T = inf). theta0 may be an array.
    g [m/s^2] > 0, L [m].
    """
    from scipy.special import ellipk  # SciPy loads on first use, not with vdlab

    _check(g=g, L=L)
    if g == 0:
        raise ValueError("g must be > 0 for a period, got g = 0: without gravity the "
                         "pendulum does not swing")
    theta = _validate.array("theta0", theta0, "angles in radians")
    if np.any(np.abs(theta) > math.pi):
        raise ValueError(f"theta0 must be an angle from -pi to pi rad, got theta0 = {theta0!r}")
    period = 4 * math.sqrt(L / g) * ellipk(np.sin(theta / 2) ** 2)
    return float(period) if period.ndim == 0 else period


def pendulum_linear_eom(t: float, z, g: float, L: float, b: float, m: float) -> np.ndarray:
    """The small-angle pendulum: sin(theta) ~ theta in the handout's Eq. 1.5.

        z1dot = z2
        z2dot = -(g/L) z1 - b/(m L^2) z2

    Same arguments and units as pendulum_eom. A linear oscillator with
    omega_n = sqrt(g / L) and zeta = b / (2 m L^2 omega_n): its period does not
    depend on the amplitude, which pendulum_period shows is only true for small swings.
    """
    z1, z2 = _validate.state("z", z, 2, "theta, thetadot")
    _validate.finite("t", t)
    _check_eom(g, L, b, m)
    try:
        z2dot = -(g / L) * z1 - (b / (m * L**2)) * z2
    except (OverflowError, ZeroDivisionError):  # as in pendulum_eom: L**2 beyond 1e308, or 0
        z2dot = math.nan
    if not -math.inf < z2dot < math.inf:
        raise _validate.not_finite("pendulum_linear_eom", "thetaddot", t, z, g=g, L=L, b=b, m=m)
    return np.array([z2, z2dot])


def measured_period(t, theta, *, floor: float = 1e-3) -> float:
    """The period [s] of a swing, measured on a run: the mean time between upward zero
    crossings of theta, each located by linear interpolation between two samples.

    Only the part of the run where the swing is larger than ``floor`` times its largest
    is used. A damped swing dies away, and once it is down to the solver's own error
    (ode45's AbsTol is 1e-6 rad) its zero crossings are the solver's noise, not the
    pendulum's: with L = 0.5 m and b = 1 N*m*s/rad the swing is 2.5e-5 rad by 5 s, and
    counting every crossing measures 1.30 s instead of 1.59 s. A thousandth of the
    release angle keeps the crossings 500 times above that noise at 30 degrees.

    t [s] and theta (any unit) are equal-length 1-D arrays, t increasing. Returns
    NaN when theta crosses zero upwards fewer than twice in that part of the run (an
    overdamped swing, or a run shorter than a period).
    """
    t = _validate.array("t", t, "times in s")
    theta = _validate.array("theta", theta, "angles")
    if t.ndim != 1 or t.shape != theta.shape:
        raise ValueError(f"t and theta must be 1-D arrays of the same length, got shapes "
                         f"{t.shape} and {theta.shape}")
    if not 0 <= floor < 1:
        raise ValueError(f"floor must be a fraction from 0 to 1, got floor = {floor!r}")
    if t.size < 2 or not np.any(theta):
        return math.nan
    above = np.flatnonzero(np.abs(theta) > floor * np.max(np.abs(theta)))
    t, theta = t[: above[-1] + 1], theta[: above[-1] + 1]  # up to the last swing above it
    up = np.flatnonzero((theta[:-1] < 0) & (theta[1:] >= 0))
    if up.size < 2:
        return math.nan
    t_up = t[up] - theta[up] * (t[up + 1] - t[up]) / (theta[up + 1] - theta[up])
    return float(np.mean(np.diff(t_up)))


__all__ += ["measured_period", "pendulum_linear_eom", "pendulum_period"]
