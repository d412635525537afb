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

Numbers of their own: a parameter with a ``vary`` grid takes, in a course that
turns this on, a value of that grid for each student (vdlab.variants says how);
``default`` is then this student's value and ``handout`` the handout's. Outside such
a course the two are the same.

Units: every value in the API is SI (radians, m/s). A parameter may name a
display unit (degrees, km/h) for sliders and printed tables; the conversion
lives here, in ``DISPLAY_UNITS``, and nowhere else.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, replace

from vdlab import _validate, variants

__all__ = ["DISPLAY_UNITS", "TABLES", "Parameter", "ParameterTable", "unit_text", "your_numbers"]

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
    default   the value the course works with: the handout's, or this student's (vary)
    unit      SI unit, e.g. "m", "N*s/m" ("-" for a pure number)
    meaning   one line, for tables and tooltips
    minimum   physical range: ``minimum < value`` (``strict``) or ``<=``
    maximum   ... and ``value <= maximum``
    slider    (low, high, step) a slider offers, inside the physical range
    symbol    LaTeX for the notebooks' tables (defaults to the name)
    display   a key of DISPLAY_UNITS when people read it in another unit
    vary      (low, high, step): the values a student may get in a course that gives
              each student numbers of their own, all of them values at which the
              session's lessons still hold (None: everyone has the handout's)
    handout   the handout's value (set by the table that holds the parameter)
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
    vary: tuple[float, float, float] | None = None
    handout: float | None = None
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
        if self.vary is not None:
            low, high, step = self.vary
            if not (self.minimum <= low < high <= self.maximum and step > 0
                    and low <= (self.default if self.handout is None else self.handout) <= high):
                raise ValueError(f"{self.name}: vary {self.vary} must hold the handout's value "
                                 "and lie inside the physical range")

    @property
    def yours(self) -> bool:
        """Whether this student's value is not the handout's."""
        return self.handout is not None and self.default != self.handout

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

    def shown(self, value: float) -> str:
        """A value as people read it, with its unit: '2.1 m', '30 °', '1.5' (no unit)."""
        unit = self.display_unit
        return f"{self.to_display(value):g}" + ("" if unit == "-" else f" {unit}")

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
        self._items = {p.name: _for_this_student(p) for p in parameters}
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

    def with_defaults(self, title: str | None = None, *,
                      vary: Mapping[str, tuple[float, float, float]] | None = None,
                      **defaults: float) -> ParameterTable:
        """The same parameters with other defaults (e.g. braking vs driving torque).

        A parameter given a new default varies by student only with a grid of its own
        in ``vary`` (Task 4's L around 0.5 m); the others keep the values they have."""
        vary = dict(vary or {})
        unknown = (set(defaults) | set(vary)) - set(self._items)
        if unknown:
            raise KeyError(f"{self.title} has no parameter(s) {sorted(unknown)}")
        if set(vary) - set(defaults):
            raise ValueError(f"vary is for the parameters given a new default, not "
                             f"{sorted(set(vary) - set(defaults))}")
        return ParameterTable(
            title or self.title,
            *(replace(p, default=defaults[name], handout=None, vary=vary.get(name))
              if name in defaults else p for name, p in self._items.items()),
        )

    def subset(self, *names: str, title: str | None = None) -> ParameterTable:
        """Only the named parameters, in the order given."""
        return ParameterTable(title or self.title, *(self[n] for n in names))

    # -- for the notebooks --------------------------------------------------
    def rows(self) -> list[tuple[str, str, str, str, str]]:
        """(symbol, handout value, unit, physical range, meaning) per parameter."""
        out = []
        for p in self._items.values():
            value = f"{p.to_display(p.handout if p.handout is not None else p.default):g}"
            out.append((p.symbol or p.name, value, p.display_unit, p.allowed, p.meaning))
        return out

    def _repr_markdown_(self) -> str:
        mine = any(p.yours for p in self._items.values())
        lines = [f"**{self.title}**", "", "| symbol | handout value | unit | allowed | meaning |"
                 + (" your value |" if mine else ""), "|---|---|---|---|---|" + "---|" * mine]
        for p, (symbol, value, unit, allowed, meaning) in zip(self._items.values(), self.rows(),
                                                              strict=True):
            yours = f" {p.to_display(p.default):g} |" if mine else ""
            lines.append(f"| ${symbol}$ | {value} | {unit} | {allowed} | {meaning} |{yours}")
        return "\n".join(lines)


def _for_this_student(p: Parameter) -> Parameter:
    """The parameter as this student works with it: ``handout`` set, and ``default``
    picked from ``vary`` when the course gives each student numbers of their own. A
    parameter that already has its handout value (taken from another table) is kept."""
    if p.handout is not None:
        return p
    who = variants.student() if p.vary is not None else None
    if who is None:
        return replace(p, handout=p.default)
    return replace(p, handout=p.default, default=variants.pick(p.name, p.vary, who))


class YourNumbers:
    """What :func:`your_numbers` shows: the varied parameters, this student's values
    next to the handout's, as a Markdown table in a notebook and as text elsewhere."""

    def __init__(self, tables: tuple[ParameterTable, ...]):
        self.student = variants.student()
        # a parameter two tables share (the same grid, the same value) is listed once,
        # under both their titles
        rows: dict[tuple, tuple[list[str], Parameter]] = {}
        for table in tables:
            for p in table.values():
                if p.vary is not None:
                    rows.setdefault((p.name, p.vary, p.default), ([], p))[0].append(table.title)
        self.rows = [(" and ".join(titles), p) for titles, p in rows.values()]

    def __str__(self) -> str:
        if self.student is None:
            return ("Everyone works with the handout's numbers here (this course gives no "
                    "student numbers of their own).")
        lines = [f"Your numbers, {self.student} (the handout's in brackets): the checks and "
                 "the grader check your answers against these."]
        lines += [f"  {title}: {p.name} = {p.shown(p.default)}  "
                  f"({p.shown(p.handout)})" for title, p in self.rows]
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_markdown_(self) -> str:
        if self.student is None:
            return str(self)
        lines = [f"**Your numbers, {self.student}.** The checks and the grader check your "
                 "answers against these, not the handout's (which the text quotes).", "",
                 "| case | parameter | your value | handout value |", "|---|---|---|---|"]
        lines += [f"| {title} | ${p.symbol or p.name}$ | **{p.shown(p.default)}** | "
                  f"{p.shown(p.handout)} |" for title, p in self.rows]
        return "\n".join(lines)


def your_numbers(*tables: ParameterTable) -> YourNumbers:
    """The numbers this student works with in ``tables``: in a course that gives each
    student numbers of their own (vdlab.variants), their values of every varied
    parameter next to the handout's; elsewhere a line saying everyone has the handout's."""
    for table in tables:
        if not isinstance(table, ParameterTable):
            raise TypeError(f"your_numbers takes parameter tables (vdlab.pendulum.PARAMETERS), "
                            f"got {table!r}")
    return YourNumbers(tables)


def varied(*tables: ParameterTable) -> list[Parameter]:
    """The parameters of ``tables`` whose value for this student is not the handout's."""
    return [p for table in tables for p in table.values() if p.yours]


def _caller_module() -> str:
    """The name of the first module on the call stack outside this one."""
    frame = sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame = frame.f_back
    return "" if frame is None else frame.f_globals.get("__name__", "")
