"""Live explorers: sliders that re-solve a model and redraw its curves as you drag.

One line in a notebook cell::

    vdlab.explore.pendulum()          # L, b, m, theta0, g
    vdlab.explore.quarter_car()       # 1 or 2 masses, K, c, m, ms, mu, kt, the road
    vdlab.explore.tyre()              # T, V0, B, C, D: driving or braking
    vdlab.explore.parameter_study("pendulum", L=[0.5, 2, 3])

Each explorer returns its top-level widget (``box.explorer`` is the engine:
``.sliders``, ``.result``, ``.error``). Each takes a student's
equation-of-motion function to explore instead of vdlab's reference, starting
values in SI units (``pendulum(L=1.0)``), and ``scale=1.6`` for a projector.

Your own model: declare it with :class:`Model` (vdlab.explore.spec explains it
with a mass on a spring) and call ``explorer(model)`` or
``parameter_study(model, k=[...])``.

Modules: ``spec`` (the declaration), ``engine`` (the explorer, put together from
``controls``: sliders, choices, pins; ``solving``: the model's functions under the
time limit; ``drawing``: the figure; ``live``: the page's link, frames),
``ahead`` (frames sent ahead), ``solve`` (the solve paths), ``study``
(parameter studies, and the registry of the course's models: each session's
``explorer.py``, found through vdlab.sessions.SESSIONS, gives
``vdlab.explore.<name>``), and ``_canvas``, the only one that knows how the
browser draws. The models themselves live in their sessions' folders.
"""

from vdlab.explore.engine import ExplorerBox
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.explore.study import EXPLORERS, MODELS, explorer, parameter_study

__all__ = ["EXPLORERS", "MODELS", "Choice", "ExplorerBox", "Line", "Model", "Panel",
           "explorer", "parameter_study", *EXPLORERS]


def __getattr__(name: str):
    """``vdlab.explore.pendulum`` and every other model's explorer, from the registry."""
    if name in EXPLORERS:
        return EXPLORERS[name]
    raise AttributeError(f"module 'vdlab.explore' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(EXPLORERS))
