"""A student's figure as plain data, and what its labels say.

describe_figures(fig) turns the figure(s) a program drew into lists and strings: for
each axes its labels and title, and for each line its x and y data and the legend
entry that names it. Nothing here knows a reference or a session: program.py judges
the description, so a grader in another process can judge it too.

units_in(text, known) and names_in(text, aliases) read a label the way a person
does: "$\\dot\\theta$ (deg/s)", "theta [rad]", "t (sec)", "Time in seconds" and
"θ / rad" all name a quantity and a unit.
"""

from __future__ import annotations

import re

import numpy as np

__all__ = ["describe_figures", "names_in", "plain", "units_in"]


# --------------------------------------------------------------------------------------
# The figure as data
# --------------------------------------------------------------------------------------


def describe_figures(fig: object) -> dict:
    """{"kind": "figures", "figures": [...]} or {"kind": "none" | "ellipsis" | "other"}.

    ``fig`` may be a Figure, an Axes, a list of them (plt.subplots' axes), or None for
    pyplot's current figure (no figure at all if none is open).
    """
    if fig is Ellipsis:
        return {"kind": "ellipsis"}
    figures = _figures(fig)
    if figures is None:
        return {"kind": "other", "type": type(fig).__name__}
    if not figures:
        return {"kind": "none"}
    return {"kind": "figures", "figures": [_figure(f) for f in figures]}


def _figures(fig: object) -> list | None:
    """The matplotlib figures ``fig`` stands for, in order; None if it is none of them."""
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure, SubFigure

    if fig is None:
        import matplotlib.pyplot as plt

        return [plt.gcf()] if plt.get_fignums() else []
    if isinstance(fig, Figure):
        return [fig]
    if isinstance(fig, SubFigure | Axes):
        return [fig.get_figure(root=True)]
    if isinstance(fig, list | tuple | np.ndarray):
        found: list = []
        for item in np.ravel(np.asarray(fig, dtype=object)):
            inner = _figures(item) if item is not None else None
            if inner is None:
                return None
            found += [f for f in inner if f not in found]
        return found
    return None


def _floats(values: object) -> list[float] | None:
    try:
        return np.asarray(values, dtype=float).ravel().tolist()
    except (TypeError, ValueError):  # dates, text: not a curve the check can read
        return None


def _figure(figure) -> dict:
    axes = list(figure.axes)
    entries = _legend_entries(figure)
    described = []
    for ax in axes:
        siblings = ax.get_shared_x_axes().get_siblings(ax)
        described.append({
            "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(), "title": ax.get_title(),
            "legend": ax.get_legend() is not None,
            "shares_x": sorted(axes.index(a) for a in siblings if a in axes),
            "lines": [{"x": _floats(line.get_xdata()), "y": _floats(line.get_ydata()),
                       "label": line.get_label(), "legend": entries.get(id(line))}
                      for line in ax.get_lines()],
        })
    return {"suptitle": figure.get_suptitle(), "axes": described,
            "legends": [t.get_text() for legend in figure.legends for t in legend.get_texts()]}


def _style(line) -> tuple:
    return (str(line.get_color()), line.get_linestyle(), str(line.get_marker()))


def _legend_entries(figure) -> dict[int, str]:
    """id(line) -> the text of the legend entry that names it.

    A legend keeps copies of its lines, not the lines, so an entry is matched to the
    line that looks like it (colour, line style, marker), as a reader matches them; a
    line whose own label is the entry's text comes first (legend(["θ", "θ̇"]) labels no
    line, so the order of the lines decides there).
    """
    scopes = [(legend, ax.get_lines()) for ax in figure.axes
              if (legend := ax.get_legend()) is not None]
    scopes += [(legend, [line for ax in figure.axes for line in ax.get_lines()])
               for legend in figure.legends]
    entries: dict[int, str] = {}
    for legend, lines in scopes:
        for handle, text in zip(legend.legend_handles, legend.get_texts(), strict=False):
            if handle is None or not hasattr(handle, "get_linestyle"):
                continue
            free = [line for line in lines if id(line) not in entries
                    and _style(line) == _style(handle)]
            named = [line for line in free if line.get_label() == text.get_text()]
            if named or free:
                entries[id((named or free)[0])] = text.get_text()
    return entries


# --------------------------------------------------------------------------------------
# Reading a label
# --------------------------------------------------------------------------------------

_SYMBOLS = (("θ̇", "thetadot"), ("θ", "theta"), ("ω", "omega"), ("°", "deg"), ("⁻¹", "^-1"),
            ("·", " "), ("−", "-"), ("\\circ", "deg"), ("\\cdot", " "))
_UNIT_WORDS = (("degrees", "deg"), ("degree", "deg"), ("radians", "rad"), ("radian", "rad"),
               ("seconds", "s"), ("second", "s"), ("sec", "s"), ("per", "/"))


def plain(text: str) -> str:
    """A label without its LaTeX and Unicode dressing, lower case, spaces kept:
    "$\\dot{\\theta}$ ($^\\circ$/s)" -> "thetadot (deg/s)"."""
    text = str(text).lower()
    for symbol, word in _SYMBOLS:
        text = text.replace(symbol, word)
    text = re.sub(r"\\(d?dot)\s*\{?\s*\\?([a-z]+)\s*\}?", r"\2\1", text)  # \dot{x} -> xdot
    text = re.sub(r"\\(mathrm|mathit|text|rm|mbox)\b", "", text)
    text = re.sub(r"\\[,;! ]|\\quad\b", " ", text)
    text = re.sub(r"[\\${}]", "", text).replace("^deg", "deg")
    return " ".join(text.split())


def _unit(candidate: str) -> str:
    """One written unit in a standard form: "rad s^-1" -> "rad/s", "deg / sec" -> "deg/s"."""
    unit = candidate.strip().strip(".")
    for word, short in _UNIT_WORDS:
        unit = re.sub(rf"\b{word}\b", short, unit)
    unit = re.sub(r"\s*/\s*", "/", unit)
    unit = re.sub(r"\s*\bs\^-1$", "/s", unit)
    return unit.replace(" ", "")


def _candidates(text: str) -> list[str]:
    """The parts of a plain label that may be its unit: what is in brackets, else each
    part between commas (or "and") and what follows its " in " or " / " (ISO's "t / s")."""
    groups = re.findall(r"\(([^()]*)\)|\[([^\[\]]*)\]", text)
    inside = [part for pair in groups for group in pair if group for part in group.split(",")]
    if inside:
        return inside
    parts = re.split(r",\s*|\s+and\s+", text)
    return parts + [re.split(r"\s+in\s+|\s+/\s+", part)[-1] for part in parts]


def units_in(text: str, known: set[str]) -> list[str]:
    """The units of ``known`` (standard forms, "rad/s") that the label names, in order."""
    found = [_unit(c) for c in _candidates(plain(text))]
    return list(dict.fromkeys(u for u in found if u in known))


def _squeezed(text: str) -> str:
    return re.sub(r"[\s_]", "", plain(text))


def names_in(text: str, aliases: list[tuple[str, ...]]) -> list[int]:
    """Which quantities the label names: the indices into ``aliases`` (one tuple of
    names per quantity), in the order they appear. The longest name wins where one
    contains another ("thetadot" is not "theta"); the units in brackets are skipped. A
    name of one letter ("x", "y") counts only as a word of its own: the y of "body" is
    not the road's."""
    words = re.split(r"[\s_]+", re.sub(r"\([^()]*\)|\[[^\[\]]*\]", " ", plain(text)))
    squeezed = "".join(words)
    starts, ends, at = set(), set(), 0
    for word in words:
        starts.add(at)
        at += len(word)
        ends.add(at)
    names = sorted(((_squeezed(a), k) for k, group in enumerate(aliases) for a in group),
                   key=lambda item: -len(item[0]))
    found: list[tuple[int, int]] = []
    for name, k in names:
        if not name:
            continue
        for match in re.finditer(re.escape(name), squeezed):
            a, b = match.span()
            if len(name) == 1 and name.isalpha() and not (
                    (a in starts or not squeezed[a - 1].isalpha())
                    and (b in ends or b == len(squeezed) or not squeezed[b].isalpha())):
                continue
            found.append((a, k))
            squeezed = squeezed[:a] + "\0" * len(name) + squeezed[b:]
    return list(dict.fromkeys(k for _, k in sorted(found)))


# --------------------------------------------------------------------------------------
# Judging the figure against the student's own run
# --------------------------------------------------------------------------------------


class _Curve:
    """One line of the figure, as the judge sees it."""

    def __init__(self, line: dict, ax: dict, axes: list[dict]):
        self.x, self.y = np.asarray(line["x"]), np.asarray(line["y"])
        self.entry = line["legend"] or ""  # its legend entry, if a legend shows it
        self.ylabel = ax["ylabel"]
        # an axes without an x label may share the x axis of one that has it (subplots)
        self.xlabel = ax["xlabel"] or next((axes[k]["xlabel"] for k in ax["shares_x"]
                                            if axes[k]["xlabel"]), "")
        self.ax = ax
        self.against: tuple = ("other",)  # ("time",), ("index",) or ("state", j, unit)
        self.identity: tuple[int, str] | None = None  # (entry j of z, the unit it is in)

    def text(self) -> str:
        """What names the curve: its legend entry, else its axis label."""
        return self.entry or self.ylabel


def _close(y: np.ndarray, candidate: np.ndarray, tolerance: float) -> float | None:
    """How far y is from candidate, as a fraction of candidate's range; None if too far."""
    if y.shape != candidate.shape or not np.all(np.isfinite(y)):
        return None
    scale = max(float(np.ptp(candidate)), float(np.max(np.abs(candidate))), 1e-12)
    error = float(np.max(np.abs(y - candidate))) / scale
    return error if error <= tolerance else None


def _columns(program, x: np.ndarray, t: np.ndarray, z: np.ndarray) -> list:
    """Each quantity's values at the times x (the states interpolated from the run). A
    derived quantity (the road) is given with its values just before and after each
    time too, so that a curve drawn on either side of a jump (t <= 2 or t < 2) is it."""
    zx = np.column_stack([np.interp(x, t, z[:, j]) for j in range(z.shape[1])])
    span = float(t[-1] - t[0]) if len(t) > 1 else 1.0
    columns: list = [zx[:, j] for j in range(z.shape[1])]
    for j in range(len(program.states), len(program.quantities)):
        columns.append(tuple(program.column(j, x + shift, zx)
                             for shift in (0.0, -1e-9 * span, 1e-9 * span)))
    return columns


def _nearest(series: np.ndarray, candidate) -> np.ndarray:
    """The candidate itself, or for a derived quantity's alternatives the one nearest to
    the series at each time."""
    if not isinstance(candidate, tuple):
        return candidate
    stacked = np.vstack(candidate)
    if stacked.shape[1] != len(series):
        return candidate[0]
    pick = np.argmin(np.abs(stacked - series), axis=0)
    return stacked[pick, np.arange(len(series))]


def _identify(series: np.ndarray, columns: list, program, tolerance: float):
    """(j, unit) of the quantity (in one of its units) that series is, or None."""
    best = None
    for j, quantity in enumerate(program.quantities):
        for unit, factor in quantity.units:
            candidate = factor * np.asarray(_nearest(series / factor, columns[j]))
            error = _close(series, candidate, tolerance)
            if error is not None and (best is None or error < best[0]):
                best = (error, (j, unit))
    return best and best[1]


def _read_curves(described: dict, t: np.ndarray, z: np.ndarray, program,
                 tolerance: float) -> list[_Curve]:
    curves = []
    n = len(t)
    span = float(t[-1] - t[0]) if n > 1 else 1.0
    for figure in described["figures"]:
        for ax in figure["axes"]:
            for line in ax["lines"]:
                if line["x"] is None or line["y"] is None or len(line["y"]) < 2 or \
                        len(line["x"]) != len(line["y"]):
                    continue
                curve = _Curve(line, ax, figure["axes"])
                x = curve.x
                on_t = (len(x) == n and np.allclose(x, t, rtol=0, atol=1e-9 * span)) or (
                    np.all(np.diff(x) >= 0) and x[0] >= t[0] - 1e-9 * span
                    and x[-1] <= t[-1] + 1e-9 * span and not np.array_equal(x, np.arange(len(x))))
                if on_t:
                    curve.against = ("time",)
                    curve.identity = _identify(curve.y, _columns(program, x, t, z), program,
                                               tolerance)
                elif len(x) == n:
                    columns = _columns(program, t, t, z)
                    if np.array_equal(x, np.arange(n)):
                        curve.against = ("index",)
                    elif (state := _identify(x, columns, program, tolerance)) is not None:
                        curve.against = ("state", *state)
                    curve.identity = _identify(curve.y, columns, program, tolerance)
                curves.append(curve)
    return curves


def _quoted(text: str) -> str:
    return f"'{text}'"


class _FigureJudge:
    """The problems of one figure for one program, in the order a student fixes them."""

    def __init__(self, program, t: np.ndarray, z: np.ndarray, curves: list[_Curve]):
        self.program, self.t, self.z, self.curves = program, t, z, curves
        self.t_name, self.z_name, _ = program.outputs
        self.quantities = program.quantities
        self.aliases = [q.names + (q.symbol,) for q in self.quantities]
        self.known = {u for q in (*self.quantities, program.time) for u, _ in q.units}
        self.problems: list[str] = []
        self.named: set[int] = set()  # quantities a message has already spoken of
        self.found: dict[int, _Curve] = {}  # quantity -> the curve that shows it

    def derived(self, j: int) -> bool:
        return j >= len(self.program.states)

    def column(self, j: int) -> str:
        if self.derived(j):
            return self.program.derived[j - len(self.program.states)].how
        return f"{self.z_name}[:, {j}]"

    def what(self, j: int) -> str:
        q = self.quantities[j]
        return f"{q.symbol} ({q.words}, {self.column(j)})"

    def where(self, j: int) -> str:
        """Where quantity j comes from, as a clause: "xu is Z[:, 2]"."""
        q = self.quantities[j]
        if self.derived(j):
            return (f"{q.symbol} is not a column of {self.z_name}: compute it from "
                    f"{self.t_name}, {self.column(j)}")
        return f"{q.symbol} is {self.column(j)}"

    def claims(self, curve: _Curve) -> list[int]:
        """The quantities the curve's legend entry (else its axis label) names."""
        return names_in(curve.entry, self.aliases) or names_in(curve.ylabel, self.aliases)

    def run(self) -> list[str]:
        found = {}
        for j in self.program.plotted:
            mine = [c for c in self.curves if c.against == ("time",) and c.identity
                    and c.identity[0] == j]
            # prefer the curve whose label says what it is
            mine.sort(key=lambda c: j not in self.claims(c))
            if mine:
                found[j] = mine[0]
        self.found = found
        for j, curve in found.items():
            self.labels(j, curve)
        self.time_axes(found)
        for j in self.program.plotted:
            if j not in found and j not in self.named:
                self.missing(j)
        self.legends(found)
        return self.problems

    def labels(self, j: int, curve: _Curve) -> None:
        q = self.quantities[j]
        unit = curve.identity[1]
        claims = self.claims(curve)
        if claims and j not in claims:
            said = claims[0]
            self.named |= {said}
            symbol = self.quantities[said].symbol
            if self.derived(said) or self.derived(j):
                self.problems.append(f"The curve labelled {_quoted(curve.text())} is "
                                     f"{self.what(j)}, not {symbol}: {self.where(said)}.")
            else:
                self.problems.append(
                    f"The curve labelled {_quoted(curve.text())} is {self.what(j)}, not "
                    f"{symbol}: Python counts from 0, so {symbol} is {self.column(said)} "
                    f"(MATLAB's {self.z_name}(:,{said + 1})).")
            return
        in_entry = units_in(curve.entry, self.known)
        written = in_entry or units_in(curve.ylabel, self.known)
        source = curve.entry if in_entry else (curve.ylabel or curve.entry)  # says the unit
        own = [u for u, _ in q.units]
        if unit in written:
            return
        example = f'"{q.symbol} ({unit})"'
        if not curve.entry and not curve.ylabel:
            self.problems.append(
                f"The curve of {q.symbol} has no label: nothing on the figure says what it is "
                f"or its unit. Label its axis, e.g. ax.set_ylabel({example}) (plt.ylabel in "
                "the plt style).")
        elif other := [u for u in written if u in own]:
            self.problems.append(
                f"The curve of {q.symbol} is in {unit} (it goes from {curve.y.min():.3g} to "
                f"{curve.y.max():.3g}), but its label {_quoted(source)} says "
                f"{other[0]}: plot it in {other[0]}, or write {unit} in the label.")
        elif written:
            self.problems.append(
                f"The label {_quoted(source)} gives the unit {written[0]}, which is not "
                f"a unit of {q.symbol}: the curve is {q.symbol} in {unit}, so write {example}.")
        else:
            self.problems.append(
                f"The label {_quoted(curve.text())} of the curve of {q.symbol} gives no unit: "
                f"the curve is in {unit}, so write it as {example}.")

    def time_axes(self, found: dict[int, _Curve]) -> None:
        time = self.program.time
        example = f'ax.set_xlabel("{time.symbol} ({time.unit})")'
        unlabelled, seen = [], set()
        for curve in found.values():
            if id(curve.ax) in seen:
                continue
            seen.add(id(curve.ax))
            if not curve.xlabel:
                unlabelled.append(self.symbols(found, curve.ax))
            elif time.unit not in units_in(curve.xlabel, self.known):
                self.problems.append(f"The x label {_quoted(curve.xlabel)} gives no unit of "
                                     f"time: write {example}.")
        if unlabelled:
            self.problems.append(f"The time axis of {' and '.join(unlabelled)} has no label: "
                                 f"write {example} (plt.xlabel in the plt style).")

    def symbols(self, found: dict[int, _Curve], ax: dict) -> str:
        names = [self.quantities[j].symbol for j, c in found.items() if c.ax is ax]
        return " and ".join(names)

    def missing(self, j: int) -> None:
        q = self.quantities[j]
        t_name, z_name = self.t_name, self.z_name
        by_index = [c for c in self.curves if c.against == ("index",)]
        whole = {c.identity[0] for c in by_index if c.identity}
        in_z = {k for k in self.program.plotted if not self.derived(k)}
        every_column = set(range(len(self.program.states)))  # plot(Z) draws them all
        if len(whole) >= 2 and whole >= every_column and j in whole:
            if not self.named.intersection(whole):
                self.problems.append(
                    f"plot({z_name}) draws each column of {z_name} against its row number "
                    f"(0 to {len(self.t) - 1}), not against time. Plot each entry against "
                    f"{t_name}: " + ", ".join(f"plot({t_name}, {self.column(k)})"
                                              for k in sorted(in_z)) + ".")
            self.named |= whole
            return
        if any(c.identity and c.identity[0] == j for c in by_index):
            self.problems.append(
                f"{q.symbol} is plotted against the sample number (0, 1, 2, ...), not against "
                f"the time: plot(y) with one array puts the index on the x axis. Write "
                f"plot({t_name}, ...) with the times first.")
            return
        again = next((c for c in self.curves if c.against == ("time",) and c.identity
                      and c.identity[0] != j and j in self.claims(c)), None)
        if again is not None:
            counts = "" if self.derived(j) or self.derived(again.identity[0]) else (
                f": Python counts from 0 (MATLAB's {self.z_name}(:,{j + 1}))")
            self.problems.append(
                f"The curve labelled {_quoted(again.text())} is {self.what(again.identity[0])}, "
                f"not {q.symbol}: {self.where(j)}{counts}.")
            return
        phase = next((c for c in self.curves if c.against[0] == "state" and c.identity
                      and c.identity[0] == j), None)
        if phase is not None:
            self.problems.append(
                f"{q.symbol} is plotted against {self.quantities[phase.against[1]].symbol} "
                f"(a phase portrait); the task asks for {q.symbol} against the time "
                f"{t_name}.")
            return
        # a curve of other data drawn against this run's times or on the axes of its
        # curves (in a figure shared with another program's run, the curves against that
        # run's times are that program's, not strays of this one)
        axes = {id(c.ax) for c in self.found.values()}
        near = [c for c in self.curves if not axes or id(c.ax) in axes or (
            len(c.x) == len(self.t) and np.allclose(c.x, self.t))]
        stray = next((c for c in near if c.against == ("time",) and not c.identity
                      and j in self.claims(c)), None) or next(
            (c for c in near if c.against == ("time",) and not c.identity
             and not self.claims(c)), None)
        if stray is not None:
            entries = " or ".join(f"{s.symbol} (in {' or '.join(u for u, _ in s.units)})"
                                  for s in self.quantities)
            self.problems.append(
                f"The curve labelled {_quoted(stray.text())} is none of your run's entries "
                f"({entries} of your {z_name}): plot this run's arrays; {self.where(j)}.")
            return
        self.problems.append(f"Your figure has no curve of {q.words} {q.symbol} "
                             f"({self.column(j)}) against {t_name}. (One figure is checked: "
                             "if it is in another one, draw both in one, as two panels, "
                             "plt.subplots(2, 1, sharex=True), or pass a list of figures.)")

    def legends(self, found: dict[int, _Curve]) -> None:
        done = set()
        for curve in found.values():
            ax = curve.ax
            if id(ax) in done:
                continue
            done.add(id(ax))
            drawn = [c for c in self.curves if c.ax is ax]
            if len(drawn) < 2:
                continue
            if not any(c.entry for c in drawn):
                self.problems.append(
                    f"The axes with {self.symbols(found, ax)} has {len(drawn)} curves but no "
                    f"legend, so nothing tells them apart: give each plot a label "
                    f'(plot({self.t_name}, ..., label="...")) and call legend().')
            else:
                for j, c in found.items():
                    if c.ax is ax and not c.entry:
                        self.problems.append(
                            f"The curve of {self.quantities[j].symbol} is not in the "
                            "legend: give its plot a label=\"...\" too.")


def figure_problems(program, t: np.ndarray, z: np.ndarray, described: dict,
                    tolerance: float) -> tuple[list[str], str]:
    """(the figure's problems, what it shows in words) for a program whose run is (t, z).

    The curves are compared with the student's own arrays: a figure of other data is
    not a figure of this run.
    """
    kind = described["kind"]
    t_name, z_name, fig = program.outputs
    asked = " and ".join(program.quantities[j].symbol for j in program.plotted)
    keep = (f"keep the figure your program draws in {fig} ({fig} = plt.figure() before you "
            f"plot, or {fig}, ax = plt.subplots())")
    if kind == "other":
        return [f"The figure you passed is {_article(described['type'])}, not a figure: "
                f"{keep} and pass {fig}."], ""
    if kind == "none":
        return [f"There is no figure to check: your program should plot {asked} against "
                f"{t_name}. Pass its figure as the fourth input, check_program(name, "
                f"{t_name}, {z_name}, {fig}): {keep}."], ""
    curves = _read_curves(described, t, z, program, tolerance)
    if not curves:
        return [f"Your figure has no curves: plot {asked} against {t_name} in it (a second "
                "plt.figure() starts a new, other figure)."], ""
    problems = _FigureJudge(program, t, z, curves).run()
    shown = []
    for j in program.plotted:
        curve = next((c for c in curves if c.identity and c.identity[0] == j), None)
        if curve is not None:
            shown.append(f"{program.quantities[j].symbol} ({curve.identity[1]})")
    time = program.time
    return problems, f"{' and '.join(shown)} against {time.symbol} ({time.unit})"


def _article(name: str) -> str:
    return f"an {name}" if name[:1].lower() in "aeiou" else f"a {name}"
