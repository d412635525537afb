"""vdlab: the vehicle dynamics lab sessions, in Python.

Where things live
    parameters   Parameter and ParameterTable: each model's parameters, written once
    solver       ode45, MATLAB's solver (Dormand-Prince 5(4), same defaults), and
                 solve, the same with a stiff solver to finish when ode45 is slow
    pendulum     Session 1: pendulum_eom, pendulum_xy, pendulum_energy; beyond the
                 handout: pendulum_period, pendulum_linear_eom
    quarter_car  Session 2: quarter_1mass_eom, quarter_2mass_eom, equilibria; beyond
                 the handout: state_space_*, modes_*, frequency_response_*, rms_*
    roads        Session 2: sine_road, step_road; iso8608_road (random roads)
    tyre         Session 3: slip_ratio, magic_formula, tyre_forces_eom,
                 accelerate (Task 3.1)
    braking      Session 3: brake_to_stop (Task 3.2), with a torque, friction or ABS brake
    plots        diagrams of the three models
    figures      alt text for every figure, the colour-blind-safe palette
    explore      live slider explorers: explore.pendulum(), .quarter_car(), .tyre()
    animate      animations that play anywhere: pendulum, quarter car, wheel
    exercises    check(name, function), check_answer(name, *values): the checkers
    student      python -m vdlab.student: student notebooks from the solutions

``import vdlab`` loads only the equations (numpy). Everything heavier is
imported the first time it is used: the solvers and the tyre's runs bring in
SciPy (``vdlab.ode45``, ``from vdlab import ode45``), and ``plots``,
``explore``, ``animate`` and ``exercises`` bring in matplotlib, ipywidgets
and IPython (``vdlab.explore.pendulum()``). A script that only solves an
ODE does not pay for the widget stack.
"""

import importlib
import sys

from vdlab.pendulum import (
    pendulum_energy,
    pendulum_eom,
    pendulum_linear_eom,
    pendulum_period,
    pendulum_xy,
)
from vdlab.quarter_car import (
    ImpulseDroppedWarning,
    body_acceleration,
    frequency_response_1mass,
    frequency_response_2mass,
    modes_1mass,
    modes_2mass,
    quarter_1mass_eom,
    quarter_2mass_eom,
    rms_1mass,
    rms_2mass,
    state_space_1mass,
    state_space_2mass,
    static_equilibrium_1mass,
    static_equilibrium_2mass,
    suspension_travel_1mass,
    suspension_travel_2mass,
)
from vdlab.roads import iso8608_road, sine_road, step_road

__version__ = "0.1.0"

# Imported on first attribute access (PEP 562), see the docstring.
_LAZY_MODULES = ("animate", "braking", "exercises", "explore", "figures", "plots", "solver",
                 "tyre")
_LAZY_NAMES = {
    "ODEResult": "solver", "event": "solver", "ode45": "solver", "odeset": "solver",
    "solve": "solver",
    "accelerate": "tyre", "brake_to_stop": "braking", "handout_stop": "tyre", "peak_slip": "tyre",
    "magic_formula": "tyre", "slip_ratio": "tyre", "tyre_forces_eom": "tyre",
}


# In IPython (a notebook, Voila) every figure shown gets its text alternative and the
# figures vdlab's colour-blind-safe palette (vdlab.figures); a plain script is left alone.
if "IPython" in sys.modules:
    from vdlab import figures

    figures.register()


def __getattr__(name: str):
    if name in _LAZY_MODULES:
        return importlib.import_module(f"vdlab.{name}")  # also binds vdlab.<name>
    if name in _LAZY_NAMES:
        value = getattr(importlib.import_module(f"vdlab.{_LAZY_NAMES[name]}"), name)
        globals()[name] = value  # later look-ups are plain attribute reads
        return value
    raise AttributeError(f"module 'vdlab' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY_MODULES) | set(_LAZY_NAMES))


__all__ = [
    "ImpulseDroppedWarning",
    "ODEResult",
    "animate",
    "odeset",
    "solve",
    "exercises",
    "explore",
    "figures",
    "accelerate",
    "body_acceleration",
    "frequency_response_1mass",
    "frequency_response_2mass",
    "iso8608_road",
    "modes_1mass",
    "modes_2mass",
    "pendulum_linear_eom",
    "pendulum_period",
    "rms_1mass",
    "rms_2mass",
    "state_space_1mass",
    "state_space_2mass",
    "brake_to_stop",
    "event",
    "handout_stop",
    "magic_formula",
    "peak_slip",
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
