"""The toy session's physics (tests/test_new_session.py): a mass on a spring.

    m xddot = -k x,   state z = [x, v]:   z1dot = v,   z2dot = -(k/m) x

x [m] from the spring's rest length, v [m/s]; released from rest at x0 it
oscillates as x0 cos(sqrt(k/m) t) forever (no damping).
"""

from __future__ import annotations

import numpy as np

from vdlab.parameters import Parameter, ParameterTable

__all__ = ["PARAMETERS", "spring_mass_eom"]

# In the order of spring_mass_eom's arguments, then the run's.
PARAMETERS = ParameterTable(
    "Mass on a spring",
    Parameter("k", 100.0, "N/m", "spring stiffness", minimum=0.0, strict=True,
              slider=(10.0, 1000.0, 10.0)),
    Parameter("m", 2.0, "kg", "mass", minimum=0.0, strict=True, slider=(0.5, 10.0, 0.1)),
    Parameter("x0", 0.1, "m", "starting displacement", slider=(-0.5, 0.5, 0.01),
              display="mm"),
    Parameter("t_end", 5.0, "s", "length of the run", minimum=0.0, strict=True),
)


def spring_mass_eom(t: float, z, k: float, m: float) -> np.ndarray:
    """zdot for a mass m [kg] on a spring k [N/m]: z = [x, v], zdot = [v, -(k/m) x]."""
    return np.array([z[1], -(k / m) * z[0]])
