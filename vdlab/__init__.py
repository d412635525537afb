"""vdlab: the vehicle dynamics lab sessions, in Python.

Where things live
    sessions     one folder per session, each declaring itself once (vdlab.sessions
                 says how): its physics, exercise specs, explorer model, diagram and
                 animation
                 pendulum/     Session 1: pendulum_eom, pendulum_xy, pendulum_energy;
                               beyond the handout: pendulum_period, pendulum_linear_eom
                 quarter_car/  Session 2: quarter_1mass_eom, quarter_2mass_eom, equilibria,
                               state_space_*, modes_*, frequency_response_*, rms_*; the
                               roads: sine_road, step_road, iso8608_road
                 tyre/         Session 3: slip_ratio, magic_formula, tyre_forces_eom,
                               accelerate (Task 3.1), brake_to_stop (Task 3.2)
    parameters   Parameter and ParameterTable: each model's parameters, written once;
                 your_numbers(), the values this student works with
    variants     numbers of their own: which value of a varied parameter a student has
    ode          ode45, MATLAB's solver (Dormand-Prince 5(4), same defaults), and
                 solve, the same with a stiff solver to finish when ode45 is slow
    sandbox      running student code: run_student and its time limit
    exercises    check(name, function), check_answer(name, *values): the checker engine
    explore      live slider explorers: explore.pendulum(), .quarter_car(), .tyre()
    plots        the diagrams' shared parts; vdlab.plots.draw_<model> from the sessions
    figures      alt text for every figure, the colour-blind-safe palette
    animate      the player of animations that play anywhere; vdlab.animate.<model>_animation
                 from the sessions
    student      python -m vdlab.student: student notebooks from the solutions

Every session's public functions are vdlab's too (``vdlab.pendulum_eom``, ``from
vdlab import step_road``), and its physics modules by their short names
(``vdlab.pendulum.PARAMETERS``, ``vdlab.roads.iso8608_psd``): both found through
the registry, vdlab.sessions.SESSIONS, so a new session needs no line here.

``import vdlab`` loads no session's physics and nothing heavy. Each is imported
the first time it is used: ``vdlab.pendulum_eom`` imports the pendulum's
equations (numpy), the solvers and the tyre's runs bring in SciPy
(``vdlab.ode45``, ``from vdlab import ode45``), and ``plots``, ``explore``,
``animate`` and ``exercises`` bring in matplotlib, ipywidgets and IPython
(``vdlab.explore.pendulum()``). A script that only solves an ODE does not pay
for the widget stack.
"""

import importlib
import sys
from pathlib import Path
from types import ModuleType

__version__ = "0.1.0"

# Imported on first attribute access (PEP 562), see the docstring.
_LAZY_MODULES = ("animate", "exercises", "explore", "figures", "ode", "plots", "sandbox",
                 "sessions")
_LAZY_NAMES = {name: "ode" for name in ("ODEResult", "event", "ode45", "odeset", "solve")}
_LAZY_NAMES["your_numbers"] = "parameters"


# In IPython (a notebook, Voila) every figure shown gets its text alternative and the
# figures vdlab's colour-blind-safe palette (vdlab.figures); a plain script is left alone.
if "IPython" in sys.modules:
    from vdlab import figures

    figures.register()


def _exported(module: ModuleType) -> list[str]:
    """A physics module's functions and classes for vdlab's namespace: the names in its
    ``__all__`` that are not tables or constants (those stay ``vdlab.pendulum.PARAMETERS``)."""
    return [n for n in module.__all__ if not n.isupper() and callable(getattr(module, n))]


def _from_sessions(name: str) -> object:
    """A session's physics module by its short name, or a public function of one; the
    sessions' modules are imported in the registry's order until one has it."""
    from vdlab import sessions

    for short, module in sessions.physics_modules():
        if name == short:
            return module
        if name in _exported(module):
            return getattr(module, name)
    raise AttributeError(f"module 'vdlab' has no attribute {name!r}")


def __getattr__(name: str):
    if name in _LAZY_MODULES:
        return importlib.import_module(f"vdlab.{name}")  # also binds vdlab.<name>
    if name in _LAZY_NAMES:
        value = getattr(importlib.import_module(f"vdlab.{_LAZY_NAMES[name]}"), name)
    elif name == "__all__":
        value = sorted({*_LAZY_MODULES, *_LAZY_NAMES, *_session_names()})
    elif name.startswith("_") or _is_submodule(name):
        # a private name, or a module of vdlab's own not imported yet: `from vdlab import
        # _validate` asks here first and imports the module only after this refusal
        raise AttributeError(f"module 'vdlab' has no attribute {name!r}")
    else:
        value = _from_sessions(name)
    globals()[name] = value  # later look-ups are plain attribute reads
    return value


def _is_submodule(name: str) -> bool:
    here = Path(__file__).parent
    return (here / f"{name}.py").is_file() or (here / name / "__init__.py").is_file()


def _session_names() -> set[str]:
    from vdlab import sessions

    names = set()
    for short, module in sessions.physics_modules():
        names |= {short, *_exported(module)}
    return names


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__getattr__("__all__")))
