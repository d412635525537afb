"""Parameter studies: one model's curves for a list of values of one parameter."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from types import MappingProxyType

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from vdlab import _validate, sessions
from vdlab.explore import engine
from vdlab.explore.engine import TIME_LIMIT, ExplorerBox, check_t_end
from vdlab.explore.solving import checked_result, drawn_lines, explain, solve_what
from vdlab.explore.spec import Model
from vdlab.parameters import Parameter
from vdlab.sandbox.student_code import StudentCodeError, run_student

__all__ = ["EXPLORERS", "MODELS", "explorer", "parameter_study"]


def _course_models() -> tuple[dict[str, Model], dict[str, Callable[..., ExplorerBox]]]:
    """Each session's explorer module (vdlab.sessions.SESSIONS): its ``<name>_model()``
    (the Model) and ``<name>()`` (the explorer), both callable with no arguments.

    A new session's explorer is found through its record alone: nothing else to register.
    """
    models, explorers = {}, {}
    for name, session in sessions.SESSIONS.items():
        module = importlib.import_module(session.module(session.explorer))
        model = getattr(module, f"{name}_model")()
        if model.name != name:
            raise ValueError(f"{module.__name__}: its model is named {model.name!r}, not "
                             f"{name!r} as its session")
        models[name], explorers[name] = model, getattr(module, name)
    return models, explorers


_MODELS, _EXPLORERS = _course_models()
# The course's models, by the name parameter_study takes, and their explorer functions
# (vdlab.explore.<name>).
MODELS: Mapping[str, Model] = MappingProxyType(_MODELS)
EXPLORERS: Mapping[str, Callable[..., ExplorerBox]] = MappingProxyType(_EXPLORERS)


def explorer(model: Model | str, **options: object) -> ExplorerBox:
    """vdlab.explore.explorer: a live explorer of ``model``, a Model or the name of one of
    the course's (as parameter_study takes it); ``options`` as engine.explorer's."""
    if isinstance(model, str) and model in MODELS:
        model = MODELS[model]
    return engine.explorer(engine.check_model(model, sorted(MODELS)), **options)


def _model(model: str | Model) -> Model:
    if isinstance(model, Model):
        return model
    if model not in MODELS:
        raise ValueError(f"model must be one of {sorted(MODELS)} or a vdlab.explore.Model, "
                         f"got model = {model!r}")
    return MODELS[model]


def _is_list(value: object) -> bool:
    return isinstance(value, list | tuple | range | np.ndarray)


def _shown(p: Parameter, value: float) -> str:
    """'L = 0.5 m', 'theta0 = 30 °': a value in the unit people read."""
    unit = "" if p.display_unit == "-" else f" {p.display_unit}"
    return f"{p.name} = {p.to_display(value):.4g}{unit}"


def _values(model: Model, t_end: object, parameters: dict) -> tuple[str, list, dict]:
    """(the varied name, its checked values, every other value) from the call."""
    choices = {c.name: c for c in model.choices}
    unknown = set(parameters) - set(model.parameters) - set(choices)
    if unknown:
        raise TypeError(f"{model.name} has no parameter(s) {sorted(unknown)}; it has "
                        f"{[*model.parameters, *choices]}")
    for name, value in parameters.items():
        if name in choices and (_is_list(value) or value not in choices[name].values):
            raise ValueError(f"{name} is a choice: give one of {list(choices[name].values)}, "
                             f"got {name} = {value!r} (lists are for numeric parameters)")
    varied = [k for k, v in parameters.items() if _is_list(v)]
    if len(varied) != 1:
        raise ValueError("give exactly one parameter as a list of values, e.g. L=[0.5, 2]; "
                         f"got {varied or 'none'}")
    name = varied[0]
    listed = _validate.vector(name, parameters[name]).tolist()  # a MATLAB row or column too
    if not listed:
        raise ValueError(f"{name} must list at least one value, got {name} = {listed!r}")
    p = model.parameters[name]
    checked = [p.check(value) for value in listed]  # names the parameter and the value
    base = {**model.parameters.defaults(), **{c.name: c.default for c in model.choices}}
    for other, value in parameters.items():
        if other != name:
            base[other] = value if other in choices else model.parameters[other].check(value)
    base["t_end"] = check_t_end(model, base.get("t_end", 10.0) if t_end is None else t_end)
    return name, checked, base


def parameter_study(model: str | Model, t_end: float | None = None, **parameters) -> Figure:
    """Overlay a model's responses for a list of values of one parameter.

    >>> parameter_study("pendulum", L=[0.5, 2, 3])           # Session 1, Task 4
    >>> parameter_study("pendulum", L=1, b=[1, 5, 10])
    >>> parameter_study("quarter_car", c=[1400, 2800, 5600])
    >>> parameter_study("tyre", T=[-200, -300, -600], V0=100 / 3.6)

    ``model`` is a name ("pendulum", "quarter_car", "tyre") or a Model of your
    own. Exactly one parameter is a list; the others default to the handout's
    values. All values in SI units, as in the model's parameter table
    (``theta0`` in rad, ``V0`` in m/s); legends and titles show them in the
    units people read. Returns the matplotlib figure, one panel per curve kind.
    """
    model = _model(model)
    name, listed, base = _values(model, t_end, parameters)
    p = model.parameters[name]
    keys = model.study
    if not keys:
        raise ValueError(f"Model {model.name!r} has no study keys: parameter_study overlays "
                         "the results its study names, one panel each, e.g. "
                         "Model(..., study=('x',)) for a key its panels draw")
    lines, what = drawn_lines(model, keys), solve_what(model)
    results = []
    for value in listed:
        values = {**base, name: value}
        try:  # (as in the explorer: a student's model may exit() or never end)
            result = run_student(model.solve, dict(values), limit=TIME_LIMIT, what=what)
            results.append(checked_result(result, lines, what))
        except StudentCodeError as error:
            raise StudentCodeError(f"{_shown(p, value)}: {error}", error.what,
                                   error.original) from None
        except Exception as error:  # the model's own error, or checked_result's
            raise StudentCodeError(f"{_shown(p, value)}: {explain(error, what, values)}",
                                   what, error) from None
    fig, axes = plt.subplots(1, len(keys), figsize=(5 * len(keys), 3.2), squeeze=False)
    axes = axes[0]
    for value, result in zip(listed, results, strict=True):
        for ax, (_panel, line) in zip(axes, lines, strict=True):
            if result[line.y] is None:  # not drawn for these values (checked_result)
                continue
            # no colour of its own: the shared style's cycle, as every other vdlab figure
            ax.plot(result[line.x], result[line.y], label=_shown(p, value))
    for ax, (panel, line) in zip(axes, lines, strict=True):
        ax.set_ylabel(f"{line.label}: {panel.ylabel}" if line.label else panel.ylabel)
        ax.set_xlabel(panel.xlabel)
        ax.grid(True)
    axes[0].legend(fontsize=8)
    fixed = ", ".join(_shown(model.parameters[k], v) for k, v in parameters.items()
                      if k != name and k in model.parameters)
    choices = ", ".join(f"{k} = {v}" for k, v in parameters.items()
                        if k not in model.parameters)
    given = ", ".join(s for s in (fixed, choices) if s)
    fig.suptitle(f"{model.title.split(' — ')[0].replace(' explorer', '')}: effect of "
                 f"{p.name} ({p.display_unit})"
                 + (f"; {given}" if given else "") + "; others at the handout's values")
    fig.tight_layout()
    return fig
