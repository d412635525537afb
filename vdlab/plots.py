"""Diagrams of the three models, drawn with matplotlib.

Each function draws a labelled sketch of one model on a new figure and
returns ``(fig, ax)``. They are for the notebooks' "the physical model"
sections; the result plots are made in the notebooks with plain matplotlib so
students see the MATLAB-like commands (plot, xlabel, legend, grid).
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

from vdlab import figures

figures.apply_style()  # the diagrams' "C0", "C3" are the colour-blind-safe palette's

__all__ = ["draw_pendulum", "draw_quarter_car", "draw_wheel"]


def _new_axes(size: tuple[float, float]) -> tuple[Figure, Axes]:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=size)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def _spring(ax: Axes, x: float, y0: float, y1: float, label: str, width: float = 0.12) -> None:
    """A zig-zag spring from (x, y0) up to (x, y1)."""
    n = 8
    ys = np.linspace(y0, y1, 2 * n + 3)
    xs = np.full_like(ys, x)
    xs[2:-2:2] = x - width / 2
    xs[3:-2:2] = x + width / 2
    ax.plot(xs, ys, color="k", lw=1.2)
    ax.text(x - width, (y0 + y1) / 2, label, ha="right", va="center")


def _damper(ax: Axes, x: float, y0: float, y1: float, label: str, width: float = 0.12) -> None:
    """A dashpot: a cylinder on the lower part, a piston rod from the upper part."""
    mid = (y0 + y1) / 2
    ax.plot([x, x], [y0, mid - 0.08], color="k", lw=1.2)
    ax.plot([x - width / 2, x - width / 2, x + width / 2, x + width / 2],
            [mid + 0.1, mid - 0.08, mid - 0.08, mid + 0.1], color="k", lw=1.2)
    ax.plot([x - width / 3, x + width / 3], [mid + 0.02, mid + 0.02], color="k", lw=2)
    ax.plot([x, x], [mid + 0.02, y1], color="k", lw=1.2)
    ax.text(x + width, mid, label, ha="left", va="center")


def _arrow(ax: Axes, start, end, label: str, **text) -> None:
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=12, color="C3"))
    ax.text(end[0], end[1], label, color="C3", **text)


def draw_pendulum(theta: float = np.deg2rad(30)) -> tuple[Figure, Axes]:
    """The damped pendulum: rod L, mass m, angle theta, weight m g, friction -b thetadot."""
    fig, ax = _new_axes((3.2, 3.4))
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
    _arrow(ax, bob, (bob[0], bob[1] - 0.45), "$mg$", ha="left", va="top")
    ax.text(-0.45, -0.15, r"$M=-b\,\dot\theta$", ha="right")
    ax.set_xlim(-1.0, 1.0)
    ax.set_ylim(-1.6, 0.2)
    ax.set_title("Session 1: damped pendulum")
    return fig, ax


def draw_quarter_car(masses: int = 2) -> tuple[Figure, Axes]:
    """The quarter car: one mass (m on K, c over the road) or two (ms, mu, kt)."""
    if masses not in (1, 2):
        raise ValueError(f"masses must be 1 or 2, got {masses!r}")
    fig, ax = _new_axes((3.0, 3.8))
    xs = np.linspace(-0.8, 0.8, 50)
    ax.plot(xs, 0.04 * np.sin(6 * xs), color="0.3", lw=2)
    ax.text(0.6, -0.12, "road $y(t)$", ha="center", va="top")
    if masses == 1:
        _spring(ax, -0.2, 0.04, 0.9, "$K$")
        _damper(ax, 0.2, 0.04, 0.9, "$c$")
        ax.add_patch(Rectangle((-0.4, 0.9), 0.8, 0.4, fc="C0", ec="k"))
        ax.text(0, 1.1, "$m$", ha="center", va="center", color="w", fontsize=13)
        _arrow(ax, (0.5, 1.1), (0.5, 1.45), "$x$", ha="left")
        top = 1.6
    else:
        _spring(ax, 0.0, 0.04, 0.55, "$k_t$")
        ax.add_patch(Rectangle((-0.25, 0.55), 0.5, 0.3, fc="C1", ec="k"))
        ax.text(0, 0.7, r"$m_u$", ha="center", va="center", fontsize=12)
        _arrow(ax, (0.35, 0.7), (0.35, 1.0), r"$x_u$", ha="left")
        _spring(ax, -0.2, 0.85, 1.5, "$K$")
        _damper(ax, 0.2, 0.85, 1.5, "$c$")
        ax.add_patch(Rectangle((-0.45, 1.5), 0.9, 0.4, fc="C0", ec="k"))
        ax.text(0, 1.7, r"$m_s$", ha="center", va="center", color="w", fontsize=12)
        _arrow(ax, (0.55, 1.7), (0.55, 2.05), r"$x_s$", ha="left")
        top = 2.2
    ax.set_xlim(-0.9, 0.9)
    ax.set_ylim(-0.25, top)
    ax.set_title(f"Session 2: quarter car, {masses} mass{'es' if masses == 2 else ''}")
    return fig, ax


def draw_wheel() -> tuple[Figure, Axes]:
    """The braking wheel: speed Vx, wheel speed omega, torque T, tyre force fx.

    Every arrow points in its quantity's positive direction: Vx and fx forwards,
    omega and T in the wheel's forward rolling sense.
    """
    fig, ax = _new_axes((3.6, 3.0))
    ax.plot([-1.4, 1.4], [-1, -1], color="0.3", lw=2)
    ax.add_patch(Circle((0, 0), 1.0, fc="0.85", ec="k", lw=1.5))
    ax.add_patch(Circle((0, 0), 0.08, color="k"))
    ax.plot([0, 0], [0, -1], color="k", lw=1)
    ax.text(0.05, -0.55, "$R$")
    _arrow(ax, (0.2, 1.2), (1.0, 1.2), "$V_x$", ha="left", va="center")
    arc = np.linspace(np.pi * 0.9, np.pi * 0.35, 30)
    ax.plot(0.55 * np.cos(arc), 0.55 * np.sin(arc), color="C0")
    ax.add_patch(FancyArrowPatch((0.55 * np.cos(arc[-2]), 0.55 * np.sin(arc[-2])),
                                 (0.55 * np.cos(arc[-1]), 0.55 * np.sin(arc[-1])),
                                 arrowstyle="-|>", mutation_scale=12, color="C0"))
    ax.text(-0.45, 0.55, r"$\omega,\ T$", color="C0", ha="right")
    # fx is positive forwards (the direction of Vx): drawn in its positive direction, like
    # Vx, at the contact patch. Braking makes fx negative, i.e. it then acts backwards.
    _arrow(ax, (0, -1.1), (0.8, -1.1), "$f_x$", ha="left", va="center")
    ax.text(0.4, -1.2, "(+ forwards)", color="C3", ha="center", va="top", fontsize=8)
    ax.text(0.0, 0.25, "$m,\\ J$", ha="center")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.45, 1.45)
    ax.set_title("Session 3: wheel and quarter vehicle")
    return fig, ax
