"""Session 2's diagram: the quarter car with one or two masses (also
``vdlab.plots.draw_quarter_car``)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from vdlab.plots import arrow, damper, new_axes, spring

__all__ = ["draw_quarter_car"]


def draw_quarter_car(masses: int = 2) -> tuple[Figure, Axes]:
    """The quarter car: one mass (m on K, c over the road) or two (ms, mu, kt)."""
    if masses not in (1, 2):
        raise ValueError(f"masses must be 1 or 2, got {masses!r}")
    fig, ax = new_axes((3.0, 3.8))
    xs = np.linspace(-0.8, 0.8, 50)
    ax.plot(xs, 0.04 * np.sin(6 * xs), color="0.3", lw=2)
    ax.text(0.6, -0.12, "road $y(t)$", ha="center", va="top")
    if masses == 1:
        spring(ax, -0.2, 0.04, 0.9, "$K$")
        damper(ax, 0.2, 0.04, 0.9, "$c$")
        ax.add_patch(Rectangle((-0.4, 0.9), 0.8, 0.4, fc="C0", ec="k"))
        ax.text(0, 1.1, "$m$", ha="center", va="center", color="w", fontsize=13)
        arrow(ax, (0.5, 1.1), (0.5, 1.45), "$x$", ha="left")
        top = 1.6
    else:
        spring(ax, 0.0, 0.04, 0.55, "$k_t$")
        ax.add_patch(Rectangle((-0.25, 0.55), 0.5, 0.3, fc="C1", ec="k"))
        ax.text(0, 0.7, r"$m_u$", ha="center", va="center", fontsize=12)
        arrow(ax, (0.35, 0.7), (0.35, 1.0), r"$x_u$", ha="left")
        spring(ax, -0.2, 0.85, 1.5, "$K$")
        damper(ax, 0.2, 0.85, 1.5, "$c$")
        ax.add_patch(Rectangle((-0.45, 1.5), 0.9, 0.4, fc="C0", ec="k"))
        ax.text(0, 1.7, r"$m_s$", ha="center", va="center", color="w", fontsize=12)
        arrow(ax, (0.55, 1.7), (0.55, 2.05), r"$x_s$", ha="left")
        top = 2.2
    ax.set_xlim(-0.9, 0.9)
    ax.set_ylim(-0.25, top)
    ax.set_title(f"Session 2: quarter car, {masses} mass{'es' if masses == 2 else ''}")
    return fig, ax
