"""How a model is declared for the explorers and parameter studies.

A model is a :class:`Model`: its parameter table (the sliders' names, units,
ranges and handout values come from there), a ``solve`` function and the
panels to draw. The engine (``vdlab.explore.explorer``) turns it into a live
figure with sliders, Pin, Reset and autoscale; ``vdlab.explore.parameter_study``
overlays its curves for a list of values of one parameter. A mass on a spring::

    from vdlab.explore import Line, Model, Panel, explorer, parameter_study
    from vdlab.parameters import Parameter, ParameterTable

    TABLE = ParameterTable(
        "Mass on a spring",
        Parameter("k", 100.0, "N/m", "stiffness", minimum=0, strict=True,
                  slider=(10.0, 1000.0, 10.0)),
        Parameter("m", 1.0, "kg", "mass", minimum=0, strict=True, slider=(0.1, 5.0, 0.1)),
        Parameter("t_end", 5.0, "s", "length of the run", minimum=0, strict=True),
    )

    def solve(v):                       # SI values in, arrays out
        t = np.linspace(0, v["t_end"], 500)
        return {"t": t, "x": 0.1 * np.cos(np.sqrt(v["k"] / v["m"]) * t)}

    SPRING = Model("spring", "Mass on a spring", TABLE, ("k", "m"), solve,
                   panels=(Panel("x (m)", (Line("x"),)),), study=("x",))
    explorer(SPRING)                    # a live explorer
    parameter_study(SPRING, k=[100, 400])

Everything is in SI units: ``solve`` receives the table's SI values (radians,
m/s) whatever the sliders display (degrees, km/h).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from matplotlib.axes import Axes

from vdlab.parameters import ParameterTable

__all__ = ["Choice", "Line", "Model", "Panel"]

# A custom panel: given its Axes, draw what stands still, create the moving artists
# with animated=True, and return update(result, autoscale), called every frame.
PanelUpdate = Callable[[dict, bool], None]
CustomPanel = Callable[[Axes], PanelUpdate]


@dataclass(frozen=True)
class Line:
    """One curve: ``result[y]`` against ``result[x]``; matplotlib keywords in ``style``."""

    y: str
    x: str = "t"
    label: str = ""
    style: Mapping[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class Panel:
    """One set of axes of curves against time, its labels with units.

    Limits start at ``ylim`` and only grow while sliders move (autoscale fits
    every frame); ``symmetric`` keeps them centred on zero. ``twin`` puts a
    second panel's lines on a right-hand axis. ``custom`` replaces all of it
    with a function of your own (see ``CustomPanel``), e.g. a pendulum's path.
    """

    ylabel: str
    lines: tuple[Line, ...] = ()
    xlabel: str = "t (s)"
    ylim: tuple[float, float] = (-1.0, 1.0)
    symmetric: bool = False
    legend: str = ""  # a matplotlib legend location, "" for no legend
    twin: Panel | None = None
    custom: CustomPanel | None = None
    width: float = 1.0  # relative to the other panels


@dataclass(frozen=True)
class Choice:
    """A non-numeric option (a toggle or a menu): ``options`` are (label, value) pairs."""

    name: str
    label: str
    options: tuple[tuple[str, object], ...]
    default: object

    def __post_init__(self) -> None:
        if self.default not in self.values:
            raise ValueError(f"{self.name}: default {self.default!r} is not an option")

    @property
    def values(self) -> tuple:
        return tuple(value for _label, value in self.options)


@dataclass(frozen=True)
class Model:
    """A model the explorers and parameter studies can show.

    name        short name, as in ``parameter_study("pendulum", ...)``
    title       the explorer's heading
    parameters  the parameter table: values, units, ranges; ``t_end`` if it has one
    sliders     the table's parameters offered as sliders, in order
    solve       ``solve(values) -> dict of arrays``: values are SI, keyed by name
                (every table parameter, every choice, ``t_end``)
    panels      what to draw
    choices     toggles and menus (e.g. one or two masses, the road)
    study       result keys ``parameter_study`` overlays, one panel each
    summary     ``summary(values, result) -> str``: one HTML line above the figure
    disabled    ``disabled(values) -> {name: reason}``: controls that do not apply now
    height      the figure's height in inches (its width is 9.6)
    what        who runs in ``solve``, for the time limit's message (engine.who_runs:
                "Your function my_eom", "vdlab's reference pendulum_eom")

    Any of these functions may be a student's: the explorer runs each (and a custom
    panel's) through vdlab.sandbox.student_code.run_student, so an error, exit() or an endless
    loop in one shows a message naming it, and the next slider value is drawn as usual.
    """

    name: str
    title: str
    parameters: ParameterTable
    sliders: tuple[str, ...]
    solve: Callable[[dict], dict]
    panels: tuple[Panel, ...]
    choices: tuple[Choice, ...] = ()
    study: tuple[str, ...] = ()
    summary: Callable[[dict, dict], str] | None = None
    disabled: Callable[[dict], Mapping[str, str]] | None = None
    height: float = 3.0
    what: str = "The solve"

    def __post_init__(self) -> None:
        for name in self.sliders:
            if self.parameters[name].slider is None:  # KeyError names a missing one
                raise ValueError(f"{self.name}: parameter {name} has no slider range")
        keys = {line.y for panel in self.panels for line in _all_lines(panel)}
        missing = [key for key in self.study if key not in keys]
        if missing:
            raise ValueError(f"{self.name}: study keys {missing} are not drawn in any panel")

    def panel_of(self, key: str) -> tuple[Panel, Line]:
        """The panel and line that draw ``result[key]``."""
        for panel in self.panels:
            for p in (panel, panel.twin):
                for line in (p.lines if p else ()):
                    if line.y == key:
                        return p, line
        raise KeyError(key)


def _all_lines(panel: Panel) -> tuple[Line, ...]:
    return panel.lines + (panel.twin.lines if panel.twin else ())
