"""Diagrams of the sessions' models, drawn with matplotlib: the shared drawing helpers.

Each session's diagrams live in its folder, ``vdlab/sessions/<name>/diagram.py`` (the
module its Session record names as ``diagram``), and are found here by name:
``vdlab.plots.draw_pendulum()`` and ``from vdlab.plots import draw_wheel`` work as
before. Each draws a labelled sketch of one model on a new figure and returns
``(fig, ax)``. They are for the notebooks' "the physical model" sections; the result
plots are made in the notebooks with plain matplotlib so students see the MATLAB-like
commands (plot, xlabel, legend, grid).

This module keeps what the diagrams share: a new blank figure (:func:`new_axes`), a
spring, a damper and a labelled arrow.
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch

from vdlab import figures, sessions

figures.apply_style()  # the diagrams' "C0", "C3" are the colour-blind-safe palette's

__all__ = ["arrow", "damper", "new_axes", "spring"]


def __getattr__(name: str) -> object:
    """A session's diagram (``draw_pendulum``), from its folder's diagram module."""
    return sessions.find("diagram", name, __name__)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(sessions.names("diagram")))


def new_axes(size: tuple[float, float]) -> tuple[Figure, Axes]:
    """A new figure of ``size`` (inches) with one equal-aspect axes and no axis lines."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=size)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def spring(ax: Axes, x: float, y0: float, y1: float, label: str, width: float = 0.12) -> None:
    """A zig-zag spring from (x, y0) up to (x, y1)."""
    n = 8
    ys = np.linspace(y0, y1, 2 * n + 3)
    xs = np.full_like(ys, x)
    xs[2:-2:2] = x - width / 2
    xs[3:-2:2] = x + width / 2
    ax.plot(xs, ys, color="k", lw=1.2)
    ax.text(x - width, (y0 + y1) / 2, label, ha="right", va="center")


def damper(ax: Axes, x: float, y0: float, y1: float, label: str, width: float = 0.12) -> None:
    """A dashpot: a cylinder on the lower part, a piston rod from the upper part."""
    mid = (y0 + y1) / 2
    ax.plot([x, x], [y0, mid - 0.08], color="k", lw=1.2)
    ax.plot([x - width / 2, x - width / 2, x + width / 2, x + width / 2],
            [mid + 0.1, mid - 0.08, mid - 0.08, mid + 0.1], color="k", lw=1.2)
    ax.plot([x - width / 3, x + width / 3], [mid + 0.02, mid + 0.02], color="k", lw=2)
    ax.plot([x, x], [mid + 0.02, y1], color="k", lw=1.2)
    ax.text(x + width, mid, label, ha="left", va="center")


def arrow(ax: Axes, start, end, label: str, **text) -> None:
    """A red arrow from ``start`` to ``end`` with ``label`` at its tip (``text``: ax.text's
    keywords)."""
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=12, color="C3"))
    ax.text(end[0], end[1], label, color="C3", **text)
