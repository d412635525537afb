"""Session 3's diagram: the braking wheel (also ``vdlab.plots.draw_wheel``)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch

from vdlab.plots import arrow, new_axes

__all__ = ["draw_wheel"]


def draw_wheel() -> tuple[Figure, Axes]:
    """The braking wheel: speed Vx, wheel speed omega, torque T, tyre force fx.

    Every arrow points in its quantity's positive direction: Vx and fx forwards,
    omega and T in the wheel's forward rolling sense.
    """
    fig, ax = new_axes((3.6, 3.0))
    ax.plot([-1.4, 1.4], [-1, -1], color="0.3", lw=2)
    ax.add_patch(Circle((0, 0), 1.0, fc="0.85", ec="k", lw=1.5))
    ax.add_patch(Circle((0, 0), 0.08, color="k"))
    ax.plot([0, 0], [0, -1], color="k", lw=1)
    ax.text(0.05, -0.55, "$R$")
    arrow(ax, (0.2, 1.2), (1.0, 1.2), "$V_x$", ha="left", va="center")
    arc = np.linspace(np.pi * 0.9, np.pi * 0.35, 30)
    ax.plot(0.55 * np.cos(arc), 0.55 * np.sin(arc), color="C0")
    ax.add_patch(FancyArrowPatch((0.55 * np.cos(arc[-2]), 0.55 * np.sin(arc[-2])),
                                 (0.55 * np.cos(arc[-1]), 0.55 * np.sin(arc[-1])),
                                 arrowstyle="-|>", mutation_scale=12, color="C0"))
    ax.text(-0.45, 0.55, r"$\omega,\ T$", color="C0", ha="right")
    # fx is positive forwards (the direction of Vx): drawn in its positive direction, like
    # Vx, at the contact patch. Braking makes fx negative, i.e. it then acts backwards.
    arrow(ax, (0, -1.1), (0.8, -1.1), "$f_x$", ha="left", va="center")
    ax.text(0.4, -1.2, "(+ forwards)", color="C3", ha="center", va="top", fontsize=8)
    ax.text(0.0, 0.25, "$m,\\ J$", ha="center")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.45, 1.45)
    ax.set_title("Session 3: wheel and quarter vehicle")
    return fig, ax
