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

import inspect
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from matplotlib.axes import Axes
from matplotlib.legend import Legend
from matplotlib.lines import Line2D

from vdlab._validate import show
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

    def __post_init__(self) -> None:
        for role in ("y", "x"):
            key = getattr(self, role)
            if not isinstance(key, str):
                raise TypeError(f"Line's {role} must be a result key (a str, the name the solve "
                                f"returns it by), e.g. Line('x'), got {role} = {show(key)}")
        if not isinstance(self.label, str):
            raise TypeError(f"{self}: label must be a str, got label = {show(self.label)}")
        if not isinstance(self.style, Mapping):
            raise TypeError(f"{self}: style must be a dict of matplotlib's keywords, e.g. "
                            f"style={{'color': 'r', 'ls': '--'}}, got style = {show(self.style)}")
        try:  # a misspelt keyword or a bad value is found now, not in the first frame
            Line2D([], [], **self.style)
        except (AttributeError, TypeError, ValueError) as problem:
            raise ValueError(f"{self}: style = {show(dict(self.style))} is not what matplotlib "
                             f"takes: {problem}") from None

    def __str__(self) -> str:
        return f"Line({self.y!r})" if self.x == "t" else f"Line({self.y!r}, x={self.x!r})"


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

    def __post_init__(self) -> None:
        if not isinstance(self.ylabel, str):
            raise TypeError(f"Panel's ylabel must be a str, e.g. Panel('x (m)', (Line('x'),)), "
                            f"got ylabel = {show(self.ylabel)}")
        lines = _tuple(self, "lines", self.lines, Line)
        for line in lines:
            if not isinstance(line, Line):
                example = f"Line({line!r})" if isinstance(line, str) else "Line('x')"
                raise TypeError(f"{self}: lines must be Lines, e.g. lines=({example},), got "
                                f"{show(line)}")
        object.__setattr__(self, "lines", lines)
        if not _is_limits(self.ylim):
            raise ValueError(f"{self}: ylim must be (low, high), two finite numbers with low < "
                             f"high, got ylim = {show(self.ylim)}")
        if self.legend != "" and (not isinstance(self.legend, str)
                                  or self.legend not in Legend.codes):
            raise ValueError(f"{self}: legend must be a matplotlib legend location such as "
                             f"'upper right', 'lower left' or 'best' ('' for none), got "
                             f"legend = {show(self.legend)}")
        if not (_is_number(self.width) and 0 < self.width < math.inf):
            raise ValueError(f"{self}: width must be a number > 0 (relative to the other "
                             f"panels'), got width = {show(self.width)}")
        if self.twin is not None and not isinstance(self.twin, Panel):
            raise TypeError(f"{self}: twin must be a Panel, got twin = {show(self.twin)}")
        if self.custom is not None:
            _check_function(f"{self}: custom", self.custom,
                            "custom(ax) -> update(result, autoscale)", 1)
            if lines:
                raise ValueError(f"{self}: a custom panel draws itself, so its lines would "
                                 "not be drawn: give it no lines")

    def __str__(self) -> str:
        return f"Panel({self.ylabel!r})"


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
                (every table parameter, every choice, ``t_end``). Each key a Line
                draws holds one line of real numbers, a value per value of its x
                (a list, a 1-D array, a row or a column); NaN leaves a gap, None
                draws nothing for these values (a one-mass model's wheel). Anything
                else (a missing key, inf, complex, text, a 2-D array) is named in
                a message with the function and the key (solving.checked_result)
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
    Each gets its own copy of the values (and of the result), so none changes what
    another is given. A custom panel's update changes the artists its setup made with
    animated=True (set_data, set_text): one that adds or removes artists, or changes one
    made without animated=True, is named, as the page would not show it.

    The fields are checked here, when the model is declared: a tuple field takes a
    list, or one item on its own (``panels=Panel(...)``, ``study="x"``).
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
        me = f"Model {self.name!r}"
        if not isinstance(self.parameters, ParameterTable):
            raise TypeError(f"{me}: parameters must be a vdlab.parameters.ParameterTable (the "
                            f"names, units, ranges and sliders), got parameters = "
                            f"{show(self.parameters)}")
        object.__setattr__(self, "sliders", _tuple(me, "sliders", self.sliders, str))
        for name in self.sliders:
            if not isinstance(name, str) or name not in self.parameters:
                raise ValueError(f"{me}: sliders names {name!r}, which is not in its parameter "
                                 f"table {self.parameters.title}; it has {list(self.parameters)}")
            if self.parameters[name].slider is None:
                raise ValueError(f"{self.name}: parameter {name} has no slider range")
        _check_function(f"{me}: solve", self.solve, "solve(values) -> dict of arrays", 1,
                        "one argument, the dict of values")
        panels = _tuple(me, "panels", self.panels, Panel)
        if not panels:
            raise ValueError(f"{me}: panels must list at least one Panel to draw, e.g. "
                             "panels=(Panel('x (m)', (Line('x'),)),)")
        for panel in panels:
            if not isinstance(panel, Panel):
                raise TypeError(f"{me}: panels must be Panels, e.g. "
                                f"panels=(Panel('x (m)', (Line('x'),)),), got {show(panel)}")
        object.__setattr__(self, "panels", panels)
        choices = _tuple(me, "choices", self.choices, Choice)
        for choice in choices:
            if not isinstance(choice, Choice):
                raise TypeError(f"{me}: choices must be Choice(name, label, options, default)s, "
                                f"got {show(choice)}")
        object.__setattr__(self, "choices", choices)
        object.__setattr__(self, "study", _tuple(me, "study", self.study, str))
        keys = {line.y for panel in self.panels for line in _all_lines(panel)}
        missing = [key for key in self.study if key not in keys]
        if missing:
            raise ValueError(f"{self.name}: study keys {missing} are not drawn in any panel")
        if self.summary is not None:
            _check_function(f"{me}: summary", self.summary, "summary(values, result) -> str", 2)
        if self.disabled is not None:
            _check_function(f"{me}: disabled", self.disabled,
                            "disabled(values) -> {control name: reason}", 1)
        if not (_is_number(self.height) and 0 < self.height < math.inf):
            raise ValueError(f"{me}: height must be a number of inches > 0, got height = "
                             f"{show(self.height)}")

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


def _tuple(owner: object, name: str, value: object, kind: type) -> tuple:
    """A field that holds several: a tuple as declared; a list too, and one on its own
    (``panels=Panel(...)``, ``study="x"``: the comma of a 1-tuple is easily forgotten)."""
    if isinstance(value, kind):
        return (value,)
    if isinstance(value, list | tuple):
        return tuple(value)
    raise TypeError(f"{owner}: {name} must be a tuple of {kind.__name__}s, got {name} = "
                    f"{show(value)}")


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _is_limits(value: object) -> bool:
    return (isinstance(value, list | tuple) and len(value) == 2
            and all(_is_number(v) and math.isfinite(v) for v in value) and value[0] < value[1])


def _check_function(role: str, function: object, call: str, n_args: int,
                    takes: str = "") -> None:
    """One of a model's functions (perhaps a student's): callable with its n_args."""
    if not callable(function):
        raise TypeError(f"{role} must be a function {call}, got {show(function)}")
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):  # a builtin without a signature: the first call tells
        return
    try:
        signature.bind(*range(n_args))
    except TypeError:
        name = getattr(function, "__name__", type(function).__name__)
        takes = takes or f"{n_args} argument{'s' if n_args > 1 else ''}"
        raise TypeError(f"{role} function {name}{signature} must take {takes}: "
                        f"{call}") from None
