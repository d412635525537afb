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

Modules: ``spec`` (the declaration), ``engine`` (sliders, pins, frames),
``solve`` (the solve paths), ``study`` (parameter studies), one module per
model (``pendulum_model``, ``quarter_car_model``, ``tyre_model``), and
``_canvas``, the only one that knows how the browser draws.
"""

from vdlab.explore.engine import ExplorerBox, explorer
from vdlab.explore.pendulum_model import pendulum
from vdlab.explore.quarter_car_model import quarter_car
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.explore.study import MODELS, parameter_study
from vdlab.explore.tyre_model import tyre

__all__ = ["MODELS", "Choice", "ExplorerBox", "Line", "Model", "Panel", "explorer",
           "parameter_study", "pendulum", "quarter_car", "tyre"]
