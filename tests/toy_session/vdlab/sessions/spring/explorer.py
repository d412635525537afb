"""The spring explorer (the toy session of tests/test_new_session.py): x(t) and v(t)."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from vdlab.explore.engine import ExplorerBox, check_function, explorer, who_runs
from vdlab.explore.spec import Line, Model, Panel
from vdlab.ode import solve as ode_solve
from vdlab.sessions.spring import SESSION
from vdlab.sessions.spring import spring as physics

__all__ = ["spring", "spring_model"]


def spring_model(eom: Callable | None = None) -> Model:
    """The mass on a spring as a Model, solved with ``eom`` (default vdlab's)."""
    rhs = physics.spring_mass_eom if eom is None else check_function(
        eom, "eom", "spring_mass_eom(t, z, k, m)", 4)

    def solve(v: dict) -> dict:
        times = np.linspace(0.0, v["t_end"], 400)
        t, Z = ode_solve(lambda t, z: rhs(t, z, v["k"], v["m"]), times, [v["x0"], 0.0],
                         rtol=1e-9, atol=1e-12)
        return {"t": t, "x": Z[:, 0], "v": Z[:, 1]}

    def summary(v: dict, _r: dict) -> str:
        return f"period 2π√(m/k) = <b>{2 * math.pi * math.sqrt(v['m'] / v['k']):.2f} s</b>"

    # the title's number is the record's: the toy is numbered after the last real session
    return Model("spring", f"Spring explorer — Session {SESSION.number}", physics.PARAMETERS,
                 ("k", "m", "x0"), solve,
                 panels=(Panel("x (m)", (Line("x", label="x"),), ylim=(-0.1, 0.1)),
                         Panel("v (m/s)", (Line("v"),), symmetric=True)),
                 study=("x", "v"), summary=summary, what=who_runs(eom))


def spring(eom: Callable | None = None, *, scale: float = 1.0, t_end: float | None = None,
           **values: float) -> ExplorerBox:
    """Explore the mass on a spring: x(t) and v(t). ``eom``: your spring_mass_eom."""
    return explorer(spring_model(eom), scale=scale, t_end=t_end, **values)
