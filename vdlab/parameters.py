"""Parameter tables: each model's parameters, written once.

A :class:`Parameter` holds everything the course needs to know about one
quantity: its name as in the handout's code, its symbol in the equations, the
handout's value, its SI unit, the physically meaningful range, the range a
slider should offer and a one-line meaning. A :class:`ParameterTable` lists a
model's parameters in the handout's argument order.

Everything else reads these tables: the physics functions' defaults and
argument checks, the explorers' sliders, ``parameter_study``, the exercise
checkers' sampling ranges, the tables the notebooks print and the tests.
Changing a default or a range is one edit, in the physics module that owns the
table (``pendulum.PARAMETERS``, ``quarter_car.PARAMETERS_1MASS`` and
``PARAMETERS_2MASS``, ``tyre.PARAMETERS``).

Every table with a title is also in ``TABLES``, by the module that made it and
its title ("vdlab.sessions.pendulum.pendulum: Pendulum"), so the tests check a new session's table
without a list to keep.

Units: every value in the API is SI (radians, m/s). A parameter may name a
display unit (degrees, km/h) for sliders and printed tables; the conversion
lives here, in ``DISPLAY_UNITS``, and nowhere else.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, replace

from vdlab import _validate

__all__ = ["DISPLAY_UNITS", "TABLES", "Parameter", "ParameterTable", "unit_text"]

# Every ParameterTable with a title, by "<module that made it>: <title>".
TABLES: dict[str, ParameterTable] = {}

# display unit -> (how it is written, factor: display value = factor * SI value)
DISPLAY_UNITS: dict[str, tuple[str, float]] = {
    "deg": ("°", 180 / math.pi),
    "deg/s": ("°/s", 180 / math.pi),
    "km/h": ("km/h", 3.6),
    "mm": ("mm", 1000.0),
    "kN": ("kN", 1e-3),
}


def unit_text(unit: str) -> str:
    """A unit as every figure, slider and table writes it: "N*m*s/rad" -> "N m s/rad",
    "m/s^2" -> "m/s²". The tables keep the code's form ("N*m"), which is also what a
    student would type; people read the spaced one."""
    return unit.replace("*", " ").replace("^2", "²").replace("^3", "³")


@dataclass(frozen=True)
class Parameter:
    """One model parameter. All numbers are in the SI ``unit``.

    name      as in the handout's code (``L``, ``ms``, ``kt``, ``Vx``)
    default   the handout's value
    unit      SI unit, e.g. "m", "N*s/m" ("-" for a pure number)
    meaning   one line, for tables and tooltips
    minimum   physical range: ``minimum < value`` (``strict``) or ``<=``
    maximum   ... and ``value <= maximum``
    slider    (low, high, step) a slider offers, inside the physical range
    symbol    LaTeX for the notebooks' tables (defaults to the name)
    display   a key of DISPLAY_UNITS when people read it in another unit
    """

    name: str
    default: float
    unit: str
    meaning: str
    minimum: float = -math.inf
    maximum: float = math.inf
    strict: bool = False
    slider: tuple[float, float, float] | None = None
    symbol: str = ""
    display: str = ""
    # The allowed floats as one closed interval [low, high] of finite numbers, so
    # the common case is checked with a single chained comparison (NaN fails it).
    _floats: tuple[float, float] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        biggest = sys.float_info.max
        low = max(self.minimum, -biggest)
        if self.strict:
            low = math.nextafter(low, math.inf)
        object.__setattr__(self, "_floats", (low, min(self.maximum, biggest)))
        if not self.minimum <= self.default <= self.maximum:
            raise ValueError(f"{self.name}: the default {self.default} is outside its range")
        if self.slider is not None:
            low, high, step = self.slider
            if not (self.minimum <= low < high <= self.maximum and step > 0):
                raise ValueError(f"{self.name}: slider {self.slider} is outside its range")
        if self.display and self.display not in DISPLAY_UNITS:
            raise ValueError(f"{self.name}: unknown display unit {self.display!r}")

    # -- checking ---------------------------------------------------------
    @property
    def allowed(self) -> str:
        """The physical range in words, e.g. 'a number > 0 kg'."""
        unit = "" if self.unit == "-" else f" {self.unit}"
        low, high = self.minimum, self.maximum
        if low == -math.inf and high == math.inf:
            return f"a finite number{unit}"
        if high == math.inf:
            return f"a finite number {'>' if self.strict else '>='} {low:g}{unit}"
        if low == -math.inf:
            return f"a number <= {high:g}{unit}"
        return f"a number from {low:g}{'' if not self.strict else ' (excluded)'} to {high:g}{unit}"

    def check(self, value: object) -> float:
        """Return ``value`` as a float, or raise naming this parameter and its range."""
        low, high = self._floats
        if type(value) is float and low <= value <= high:  # the usual case, checked first
            return value
        v = _validate.number(self.name, value)
        low = self.minimum
        inside = (low < v if self.strict else low <= v) and v <= self.maximum
        if not (inside and -math.inf < v < math.inf):
            raise ValueError(f"{self.name} must be {self.allowed}, got {self.name} = {value!r}")
        return v

    # -- showing ----------------------------------------------------------
    @property
    def display_unit(self) -> str:
        """The unit people read: the display unit if there is one, else the SI unit."""
        return DISPLAY_UNITS[self.display][0] if self.display else unit_text(self.unit)

    def to_display(self, value: float) -> float:
        return value * DISPLAY_UNITS[self.display][1] if self.display else value

    def from_display(self, value: float) -> float:
        return value / DISPLAY_UNITS[self.display][1] if self.display else value

    def label(self) -> str:
        """'L (m)', 'θ0 (°)': a slider's or an axis's label."""
        unit = self.display_unit
        return self.name if unit == "-" else f"{self.name} ({unit})"


class ParameterTable(Mapping[str, Parameter]):
    """A model's parameters, in the handout's argument order.

    It behaves as a read-only dict ``name -> Parameter`` and adds the defaults,
    the argument checks and a table for the notebooks. ``module`` is the module
    that made it (found as collections.namedtuple finds its caller's).
    """

    def __init__(self, title: str, *parameters: Parameter):
        self.title = title
        self._items = {p.name: p for p in parameters}
        if len(self._items) != len(parameters):
            raise ValueError(f"{title}: two parameters share a name")
        self.module = _caller_module()
        if title:
            TABLES[f"{self.module}: {title}"] = self

    def __getitem__(self, name: str) -> Parameter:
        try:
            return self._items[name]
        except KeyError:
            raise KeyError(f"{self.title} has no parameter {name!r}; it has {list(self)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __repr__(self) -> str:
        return f"ParameterTable({self.title!r}, {', '.join(self)})"

    def defaults(self) -> dict[str, float]:
        """The handout's values, ``{name: default}``."""
        return {name: p.default for name, p in self._items.items()}

    def check(self, **values: object) -> dict[str, float]:
        """Check each given value against its parameter; return them as floats."""
        return {name: self[name].check(value) for name, value in values.items()}

    def checker(self, *names: str) -> Callable[..., None]:
        """A fast check of the named parameters, called positionally: ``check(g, L, b, m)``.

        For code called thousands of times per solve (the equations of motion):
        a plain float inside its range costs one type test and one chained
        comparison; anything else goes through :meth:`Parameter.check`, which
        accepts ints and numpy numbers and raises naming the parameter.
        """
        ranges = tuple((*self[name]._floats, self[name]) for name in names)

        def check(*values: object) -> None:
            if len(values) != len(ranges):
                raise TypeError(f"expected the {len(ranges)} values of {names}, got {values!r}")
            for value, (low, high, p) in zip(values, ranges):  # noqa: B905 (lengths checked)
                if not (type(value) is float and low <= value <= high):
                    p.check(value)

        return check

    def with_defaults(self, title: str | None = None, **defaults: float) -> ParameterTable:
        """The same parameters with other defaults (e.g. braking vs driving torque)."""
        unknown = set(defaults) - set(self._items)
        if unknown:
            raise KeyError(f"{self.title} has no parameter(s) {sorted(unknown)}")
        return ParameterTable(
            title or self.title,
            *(replace(p, default=defaults.get(name, p.default)) for name, p in self._items.items()),
        )

    def subset(self, *names: str, title: str | None = None) -> ParameterTable:
        """Only the named parameters, in the order given."""
        return ParameterTable(title or self.title, *(self[n] for n in names))

    # -- for the notebooks --------------------------------------------------
    def rows(self) -> list[tuple[str, str, str, str, str]]:
        """(symbol, handout value, unit, physical range, meaning) per parameter."""
        out = []
        for p in self._items.values():
            value = f"{p.to_display(p.default):g}"
            out.append((p.symbol or p.name, value, p.display_unit, p.allowed, p.meaning))
        return out

    def _repr_markdown_(self) -> str:
        lines = [f"**{self.title}**", "", "| symbol | handout value | unit | allowed | meaning |",
                 "|---|---|---|---|---|"]
        for symbol, value, unit, allowed, meaning in self.rows():
            lines.append(f"| ${symbol}$ | {value} | {unit} | {allowed} | {meaning} |")
        return "\n".join(lines)


def _caller_module() -> str:
    """The name of the first module on the call stack outside this one."""
    frame = sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame = frame.f_back
    return "" if frame is None else frame.f_globals.get("__name__", "")
