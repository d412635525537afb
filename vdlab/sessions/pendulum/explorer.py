"""The pendulum explorer (Session 1): theta(t), thetadot(t) and the mass's path."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from vdlab.explore.engine import (
    ExplorerBox,
    check_function,
    explorer,
    nice_limit,
    three_figures,
    who_runs,
    whose,
)
from vdlab.explore.solve import integrate
from vdlab.explore.spec import Line, Model, Panel
from vdlab.parameters import DISPLAY_UNITS
from vdlab.sessions.pendulum import pendulum as physics

__all__ = ["pendulum", "pendulum_model", "swings"]

P = physics.PARAMETERS
ANGLE = P["theta0"]  # its display unit (degrees) is the angle's unit on the plots
RATE_UNIT, RATE_FACTOR = DISPLAY_UNITS["deg/s"]
_UPSIDE_DOWN = ANGLE.to_display(math.pi)


def _path_panel(ax) -> Callable[[dict, bool], None]:
    """x-y path of the mass, equal axes; the limits follow L (growing only)."""
    (path,) = ax.plot([], [], color="C2", animated=True)
    (rod,) = ax.plot([], [], color="k", lw=1, animated=True)
    (bob,) = ax.plot([], [], "o", color="C3", animated=True)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True)
    ax.set_xlim(-3.3, 3.3)
    ax.set_ylim(-3.3, 0.5)

    def update(r: dict, autoscale: bool) -> None:
        path.set_data(r["x"], r["y"])
        rod.set_data([0, r["x"][0]], [0, r["y"][0]])
        bob.set_data([r["x"][0]], [r["y"][0]])
        reach = nice_limit(1.1 * r["L"])
        old = ax.get_xlim()[1]
        new = reach if autoscale else max(old, reach)
        if new != old:
            ax.set_xlim(-new, new)
            ax.set_ylim(-new, 0.15 * new)
    return update


def swings(t: np.ndarray, theta: np.ndarray, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The turning points of a run, the start included: their times and |theta| there.

    A turning point is where omega changes sign: its time interpolated linearly in omega
    (omega is straight through a turning point, where its slope is the acceleration), and
    theta there from the cubic through both samples' theta and omega (theta is flat
    there, so the samples alone miss the top by up to (omega_n dt)^2 / 8 of it).
    """
    k = np.flatnonzero(omega[:-1] * omega[1:] < 0)  # (the start, omega = 0, is added)
    w0, w1, h = omega[k], omega[k + 1], t[k + 1] - t[k]
    s = w0 / (w0 - w1)  # 0..1 along the step
    s2 = s * s
    top = (theta[k] + (theta[k + 1] - theta[k]) * (3 * s2 - 2 * s2 * s)
           + h * (w0 * (s - 2 * s2 + s2 * s) + w1 * (s2 * s - s2)))
    return np.append(t[0], t[k] + s * h), np.abs(np.append(theta[0], top))


def _swing_words(t: np.ndarray, theta: np.ndarray, omega: np.ndarray) -> str:
    """The run's period and how much each swing shrinks, read off its turning points:
    successive ones are half a period apart, and each swing's size is the turning
    point's |theta| (the geometric mean of their ratios: the run's overall decay)."""
    times, sizes = swings(t, theta, omega)
    if sizes[0] < 1e-9:
        return "at rest: released at θ0 = 0 it does not swing"
    if np.abs(theta).max() > _UPSIDE_DOWN:  # it gained energy: a wrong EOM, or the solver's
        return "θ goes over the top (past ±180°): it does not swing back and forth"
    if len(times) < 2:
        if abs(theta[-1]) < 0.05 * sizes[0]:
            return "θ returns to 0 without swinging back"
        return f"θ does not swing back within the {three_figures(t[-1])} s run"
    period = 2 * (times[-1] - times[0]) / (len(times) - 1)
    change = (sizes[-1] / sizes[0]) ** (1 / (len(times) - 1)) - 1
    words = f"period <b>{three_figures(period)} s</b>"
    if abs(change) < 1e-3:  # what the solver's tolerance leaves with b = 0: up to 0.06 %
        return words + ", each swing the same size within 0.1 %"
    return (words + f", each swing <b>{three_figures(100 * abs(change))} %</b> "
            + ("smaller" if change < 0 else "larger"))


def pendulum_model(eom: Callable | None = None) -> Model:
    """The pendulum as a Model, solved with ``eom`` (default vdlab's pendulum_eom)."""
    rhs = physics.pendulum_eom if eom is None else check_function(
        eom, "eom", "pendulum_eom(t, z, g, L, b, m)", 6)

    def solve(v: dict) -> dict:
        times = np.linspace(0.0, v["t_end"], 501)
        t, Z = integrate(lambda t, z: rhs(t, z, v["g"], v["L"], v["b"], v["m"]),
                         times, [v["theta0"], 0.0])
        x, y = physics.pendulum_xy(Z[:, 0], v["L"])
        return {"t": t, "theta": ANGLE.to_display(Z[:, 0]), "omega": RATE_FACTOR * Z[:, 1],
                "x": x, "y": y, "L": v["L"]}

    runs = "" if eom is None else f" ({whose(eom, 'pendulum_eom', html=True)})"

    def summary(v: dict, r: dict) -> str:
        """What the run shows (a screen reader says it once a slider rests), and the
        small-angle period to compare."""
        small = 2 * math.pi * math.sqrt(v["L"] / v["g"]) if v["g"] > 0 else math.inf
        return (f"{_swing_words(r['t'], r['theta'], r['omega'])}; small-angle period "
                f"2π√(L/g) = {three_figures(small)} s{runs}")

    return Model(
        "pendulum", "Pendulum explorer — Session 1", P, ("L", "b", "m", "theta0", "g"), solve,
        panels=(
            Panel(f"θ ({ANGLE.display_unit})", (Line("theta", style={"color": "C0"}),),
                  ylim=(-45, 45), symmetric=True, width=1.25),
            Panel(f"dθ/dt ({RATE_UNIT})", (Line("omega", style={"color": "C1"}),),
                  ylim=(-100, 100), symmetric=True, width=1.25),
            Panel("y (m)", custom=_path_panel),
        ),
        study=("theta", "omega"), summary=summary, height=2.9, what=who_runs(eom))


def pendulum(eom: Callable | None = None, *, scale: float = 1.0, t_end: float | None = None,
             **values: float) -> ExplorerBox:
    """Explore the damped pendulum (Session 1): theta(t), thetadot(t) and the path.

    ``eom``: your function with the handout's signature ``eom(t, z, g, L, b, m)``
    (default vdlab's ``pendulum_eom``). ``values`` start the sliders, in SI
    units as in ``vdlab.sessions.pendulum.pendulum.PARAMETERS`` (``theta0`` in radians), e.g.
    ``pendulum(L=1.0, theta0=np.radians(60))``. ``scale=1.6`` for a projector.
    """
    return explorer(pendulum_model(eom), scale=scale, t_end=t_end, **values)
