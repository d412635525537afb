"""vdlab: the vehicle dynamics lab sessions, in Python.

Where things live
    solver       ode45, MATLAB's solver (Dormand-Prince 5(4), same defaults)
    pendulum     Session 1: pendulum_eom, pendulum_xy, pendulum_energy
    quarter_car  Session 2: quarter_1mass_eom, quarter_2mass_eom, equilibria
    roads        Session 2: sine_road, step_road
    tyre         Session 3: slip_ratio, magic_formula, tyre_forces_eom,
                 accelerate (Task 3.1), brake_to_stop (Task 3.2)
    plots        diagrams of the three models
    explore      live slider explorers: explore.pendulum(), .quarter_car(), .tyre()
    animate      animations that play anywhere: pendulum, quarter car, wheel
    exercises    check(name, function): the notebooks' exercise checkers
    student      python -m vdlab.student: student notebooks from the solutions

``import vdlab`` loads only the physics (numpy, and SciPy when a solve first
needs it). ``plots``, ``explore``, ``animate`` and ``exercises`` bring in
matplotlib, ipywidgets, ipympl and IPython, so each is imported the first time
it is used (``vdlab.explore.pendulum()`` or ``from vdlab import explore``): a
script that only solves an ODE does not pay for the widget stack.
"""

import importlib

from vdlab.pendulum import pendulum_energy, pendulum_eom, pendulum_xy
from vdlab.quarter_car import (
    ImpulseDroppedWarning,
    body_acceleration,
    quarter_1mass_eom,
    quarter_2mass_eom,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
    suspension_travel_1mass,
    suspension_travel_2mass,
)
from vdlab.roads import sine_road, step_road
from vdlab.solver import ODEResult, event, ode45
from vdlab.tyre import (
    accelerate,
    brake_to_stop,
    handout_stop,
    magic_formula,
    slip_ratio,
    tyre_forces_eom,
)

__version__ = "0.1.0"

# Submodules imported on first attribute access (PEP 562), see the docstring.
_LAZY = ("animate", "exercises", "explore", "plots")


def __getattr__(name: str):
    if name in _LAZY:
        return importlib.import_module(f"vdlab.{name}")  # also binds vdlab.<name>
    raise AttributeError(f"module 'vdlab' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "ImpulseDroppedWarning",
    "ODEResult",
    "animate",
    "exercises",
    "explore",
    "accelerate",
    "body_acceleration",
    "brake_to_stop",
    "event",
    "handout_stop",
    "magic_formula",
    "ode45",
    "pendulum_energy",
    "pendulum_eom",
    "pendulum_xy",
    "plots",
    "quarter_1mass_eom",
    "quarter_2mass_eom",
    "sine_road",
    "slip_ratio",
    "static_equilibrium_1mass",
    "static_equilibrium_2mass",
    "step_road",
    "suspension_travel_1mass",
    "suspension_travel_2mass",
    "tyre_forces_eom",
]
