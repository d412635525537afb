"""Session 1's diagram: the damped pendulum (also ``vdlab.plots.draw_pendulum``)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from vdlab.plots import arrow, new_axes

__all__ = ["draw_pendulum"]


def draw_pendulum(theta: float = np.deg2rad(30)) -> tuple[Figure, Axes]:
    """The damped pendulum: rod L, mass m, angle theta, weight m g, friction -b thetadot."""
    fig, ax = new_axes((3.2, 3.4))
    bob = (np.sin(theta), -np.cos(theta))
    ax.plot([-0.4, 0.4], [0, 0], color="k", lw=3)
    ax.plot([0, 0], [0, -1.1], color="0.6", ls="--", lw=1)
    ax.plot([0, bob[0]], [0, bob[1]], color="k", lw=1.5)
    ax.add_patch(Circle(bob, 0.08, color="C0", zorder=3))
    arc = np.linspace(-np.pi / 2, -np.pi / 2 + theta, 30)
    ax.plot(0.35 * np.cos(arc), 0.35 * np.sin(arc), color="k", lw=1)
    ax.text(0.1, -0.45, r"$\theta$")
    ax.text(bob[0] / 2 + 0.05, bob[1] / 2, "$L$")
    ax.text(bob[0] + 0.1, bob[1] + 0.05, "$m$")
    arrow(ax, bob, (bob[0], bob[1] - 0.45), "$mg$", ha="left", va="top")
    ax.text(-0.45, -0.15, r"$M=-b\,\dot\theta$", ha="right")
    ax.set_xlim(-1.0, 1.0)
    ax.set_ylim(-1.6, 0.2)
    ax.set_title("Session 1: damped pendulum")
    return fig, ax
