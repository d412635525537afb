"""Programs the student writes: the solver call and the figure, checked.

The handout's Task 2 is "write a program to solve the ODE and plot the results". A
``Program`` spec says what the run must be (the equation of motion of an exercise,
its parameters, the tspan, the initial state) and what the figure must show (which
entries of the state against time, labelled with their units). In a notebook::

    t, Z = ode45(lambda t, z: eom(t, z, g, L, b, m), tspan, z0)
    fig, ax = plt.subplots()
    ...
    check_program("pendulum_task2", t, Z, fig)

The check reads the student's own arrays and figure and names what is wrong: the
tspan, an initial state in degrees, the parameters (another task's, two swapped), a
column one to the right, degrees labelled as radians, plot(Z), a curve against its
index, the wrong variable, a missing label, unit or legend, no figure.

It runs in two steps, so that a grader can judge outside the student's process:
``describe(t, z, fig)`` turns the student's objects into plain data (lists of
floats and strings; no reference is used), and ``judge(program, description)``
compares that with a reference solved independently (SciPy's DOP853 at tight
tolerances, evaluated at the student's own times) and writes the message.
check_program(name, t, z, fig) is judge(PROGRAMS[name], describe(t, z, fig)).

Adding a program: a ``Program`` with ``register_program``, in the session's own
module (vdlab/sessions/pendulum/programs.py is one).
"""

from __future__ import annotations

import difflib
import functools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING

import numpy as np

from vdlab.exercises import _provenance, _spec
from vdlab.exercises._figure import describe_figures, figure_problems
from vdlab.exercises._run import NOT_DONE, short
from vdlab.exercises._words import and_
from vdlab.parameters import unit_text

if TYPE_CHECKING:
    from vdlab.exercises import CheckResult

__all__ = ["PROGRAMS", "TOLERANCE", "Derived", "Program", "Quantity", "check_program",
           "describe", "judge", "register_program"]

# A run matches the reference when each entry is within this fraction of its range at
# every time: ode45's and solve_ivp's default tolerances drift ~1.3 % in 10 s of the
# 0.5 m pendulum, LSODA's ~2.2 %; a length 1 % off is 10 % off there.
TOLERANCE = 0.05

# A reference solve gives up after this many calls of the equation of motion: a wrong
# candidate (two parameters swapped) can make a model stiff (the tyre's with m and J
# swapped took >200 000), and a candidate that costs that much is not the student's run.
BUDGET = 100_000


@dataclass(frozen=True)
class Quantity:
    """An entry of the state (or the time) as a program plots it.

    symbol       how the notebook writes it ("θ")
    words        what it is ("the angle")
    unit         the solver's unit ("rad")
    other_units  ((unit, factor from ``unit``), ...): other units a figure may show it in
    names        how a label may name it ("theta", "angle", "z1"), besides the symbol
    """

    symbol: str
    words: str
    unit: str
    other_units: tuple[tuple[str, float], ...] = ()
    names: tuple[str, ...] = ()

    @property
    def units(self) -> tuple[tuple[str, float], ...]:
        return ((self.unit, 1.0), *self.other_units)


TIME = Quantity("t", "the time", "s", names=("t", "time"))


@dataclass(frozen=True)
class Derived:
    """A quantity the figure shows that is not an entry of the state: the road height y.

    quantity  how it is named and its units
    value     value(t, z) -> one value per time (t an array, z one row per time)
    how       how the student computes it, for messages ("0.1 * np.sin(np.pi * t)")
    """

    quantity: Quantity
    value: Callable[[np.ndarray, np.ndarray], np.ndarray]
    how: str


@dataclass(frozen=True, eq=False)
class Program:
    """A program the student writes: one solver run and one figure of it.

    name        the name check_program takes ("pendulum_task2")
    question    the task in words, which starts every message ("Task 2's program")
    eom         the exercise whose equation of motion is solved ("pendulum_eom")
    parameters  the run's parameters, by the EOM's input names (after t and z)
    tspan       (t0, tf) [s]: the run's first and last times
    start       the initial state, in the solver's units (the states' ``unit``)
    states      a Quantity for each entry of the state, in order
    plotted     which quantities the figure shows against time: indices into states, then
                into derived (len(states) is derived[0])
    derived     quantities that are not in the state but are plotted (the road), Derived
    keywords    keyword inputs of the EOM for the run ({"road": a road}), besides the
                parameters; ``keywords_words`` says them in words ("on the step road")
    breakpoints times where the run's input jumps: the reference is solved in pieces
    slips       ((parameters, a sentence), ...): other mistakes to try, a few parameters'
                values and what to say ("T": +300, "a brake torque is negative ...")
    outputs     how the notebook names the times, the states and the figure ("t", "Z",
                "fig"), for messages
    notes       {parameter: a sentence}, said when that parameter is the one off
    label       how other programs' messages name it ("Task 2"); the name if empty
    points      what it is worth when graded
    handout     the handout's values of the parameters where this student's are their own
                (a course's numbers of their own, vdlab.variants), {} elsewhere
    """

    name: str
    question: str
    eom: str
    parameters: Mapping[str, float]
    tspan: tuple[float, float]
    start: tuple[float, ...]
    states: tuple[Quantity, ...]
    plotted: tuple[int, ...]
    outputs: tuple[str, str, str] = ("t", "Z", "fig")
    notes: Mapping[str, str] = field(default_factory=dict)
    time: Quantity = TIME
    label: str = ""
    points: float = 1.0
    derived: tuple[Derived, ...] = ()
    keywords: Mapping[str, object] = field(default_factory=dict)
    keywords_words: str = ""
    breakpoints: tuple[float, ...] = ()
    slips: tuple[tuple[Mapping[str, float], str], ...] = ()
    handout: Mapping[str, float] = field(default_factory=dict)

    @property
    def quantities(self) -> tuple[Quantity, ...]:
        """What ``plotted`` indexes: the state's entries, then the derived quantities."""
        return (*self.states, *(d.quantity for d in self.derived))

    def column(self, j: int, t: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Quantity j's values along a run (t, z): a column of z or a derived quantity."""
        if j < len(self.states):
            return z[:, j]
        return np.asarray(self.derived[j - len(self.states)].value(t, z), dtype=float) * \
            np.ones(len(t))


_REGISTRY: dict[str, Program] = {}
PROGRAMS = MappingProxyType(_REGISTRY)  # name -> Program, read-only


def register_program(program: Program, *, replace: bool = False) -> Program:
    """Add ``program`` to those check_program knows; returns it."""
    if not isinstance(program, Program):
        raise TypeError(f"program must be a Program spec, got {program!r}")
    if program.name in _REGISTRY and not replace:
        raise ValueError(f"a program named {program.name!r} is already registered; "
                         "pass replace=True to replace it")
    if len(program.start) != len(program.states):
        raise ValueError(f"program {program.name!r}: start has {len(program.start)} entries, "
                         f"states {len(program.states)}")
    if not set(program.plotted) <= set(range(len(program.quantities))):
        raise ValueError(f"program {program.name!r}: plotted={program.plotted!r} names an "
                         f"entry beyond its {len(program.states)} states and "
                         f"{len(program.derived)} derived quantities")
    for changes, _sentence in program.slips:
        if not set(changes) <= set(program.parameters):
            raise ValueError(f"program {program.name!r}: a slip changes {sorted(changes)!r}, "
                             f"not all among its parameters {sorted(program.parameters)!r}")
    _REGISTRY[program.name] = program
    return program


# --------------------------------------------------------------------------------------
# Step 1: the student's objects as plain data
# --------------------------------------------------------------------------------------


def _array(value: object) -> dict:
    if value is Ellipsis:
        return {"kind": "ellipsis"}
    if value is None:
        return {"kind": "none"}
    kind = {"type": type(value).__name__}
    if isinstance(value, str | bytes | Mapping) or callable(value):
        return {"kind": "other", **kind}
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return {"kind": "other", **kind}
    return {"kind": "array", **kind, "shape": list(array.shape), "values": array.tolist()}


def describe(t: object, z: object, fig: object = None) -> dict:
    """The student's run and figure as plain data (lists of floats, strings), without
    any reference: what judge() needs, which a grader can send to another process."""
    return {"t": _array(t), "z": _array(z), "figure": describe_figures(fig)}


# --------------------------------------------------------------------------------------
# Step 2: the judgement, against a reference solved here
# --------------------------------------------------------------------------------------


def _exercise(program: Program):
    return _spec.REGISTRY[program.eom]


class _Pieces:
    """A run solved in pieces between breakpoints, evaluated like one dense solution."""

    def __init__(self, pieces: list):
        self.pieces = pieces  # [(t_start, t_end, dense solution), ...]

    def __call__(self, t: np.ndarray) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        ends = np.array([end for _, end, _ in self.pieces[:-1]])
        which = np.searchsorted(ends, t, side="left")  # a breakpoint's time: the piece before
        out = np.empty((len(self.pieces[0][2](self.pieces[0][0])), len(t)))
        for k, (_, _, solution) in enumerate(self.pieces):
            here = which == k
            if here.any():
                out[:, here] = solution(t[here])
        return out


@functools.lru_cache(maxsize=512)  # a program's candidates (swaps, other tasks) each one
def _reference(eom: str, parameters: tuple[float, ...], start: tuple[float, ...],
               t0: float, t1: float, keywords: tuple = (), breakpoints: tuple = ()):
    """The reference run's dense solution over [t0, t1] (SciPy's DOP853, tight), solved in
    pieces between the breakpoints (a step in the road); None if the solve fails, raises
    or needs more than BUDGET calls of the equation of motion (not this run, then)."""
    from scipy.integrate import solve_ivp

    reference = _spec.REGISTRY[eom].reference
    inputs = dict(keywords)
    calls = 0

    def rhs(t, z):
        nonlocal calls
        calls += 1
        if calls > BUDGET:
            raise _OverBudget
        return reference(t, z, *parameters, **inputs)

    cuts = [t0, *sorted(b for b in breakpoints if t0 < b < t1), t1]
    pieces, state = [], list(start)
    for a, b in zip(cuts[:-1], cuts[1:], strict=True):
        try:
            with np.errstate(all="ignore"):
                sol = solve_ivp(rhs, (a, b), state, method="DOP853", rtol=1e-9, atol=1e-11,
                                dense_output=True)
        except KeyboardInterrupt:
            raise
        except Exception:  # _OverBudget, or the model failing on these values
            return None
        if not sol.success:
            return None
        pieces.append((a, b, sol.sol))
        state = list(sol.y[:, -1])
    return _Pieces(pieces)


class _OverBudget(Exception):
    """A reference solve has used its BUDGET of calls."""


def _values(program: Program, parameters: Mapping[str, float]) -> tuple[float, ...]:
    return tuple(float(parameters[p]) for p in _exercise(program).params[2:])


def _keys(keywords: Mapping[str, object]) -> tuple:
    return tuple(sorted(keywords.items()))


def _off(program: Program, t: np.ndarray, z: np.ndarray, parameters: Mapping[str, float],
         start: tuple[float, ...], keywords: Mapping[str, object] | None = None,
         ) -> tuple[float, float] | None:
    """(the largest error as a fraction of each entry's range, the first time it is over
    TOLERANCE), or None if the run is that of these parameters, start (and keyword
    inputs: the program's own if None)."""
    keywords = program.keywords if keywords is None else keywords
    t0, tf = float(program.tspan[0]), float(program.tspan[1])
    key = (program.eom, _values(program, parameters), tuple(start))
    extra = (_keys(keywords), tuple(program.breakpoints))
    keep = t >= t0
    # First the run's first tenth: a run that matches has the student's ranges, so one
    # twice as far off there as the tolerance allows is not this run (a stiff candidate,
    # two swapped parameters, costs a tenth of its solve).
    early = keep & (t <= t0 + 0.1 * (tf - t0))
    if early.sum() >= 2 and t[-1] > t0 + 0.1 * (tf - t0):
        window = _reference(*key, t0, t0 + 0.1 * (tf - t0), *extra)
        if window is None:
            return 1.0, float(t[0])
        scale = np.maximum(np.ptp(z[keep], axis=0), 1e-9)
        with np.errstate(invalid="ignore"):
            error = np.abs(z[early] - window(t[early]).T) / scale
        if not np.all(error <= 2 * TOLERANCE):
            first = int(np.argmax(np.any(~(error <= TOLERANCE), axis=1)))
            return float(np.nanmax(error)) if np.all(np.isfinite(error)) else math.inf, \
                float(t[early][first])
    solution = _reference(*key, t0, float(max(t[-1], tf)), *extra)
    if solution is None:
        return 1.0, float(t[0])
    right = solution(t[keep]).T
    scale = np.maximum(np.ptp(right, axis=0), 1e-9)
    error = np.abs(z[keep] - right) / scale
    worst = float(np.nanmax(error)) if np.all(np.isfinite(z[keep])) else math.inf
    if worst <= TOLERANCE:
        return None
    first = int(np.argmax(np.any(~(error <= TOLERANCE), axis=1)))
    return worst, float(t[keep][first])


def _number(value: float) -> str:
    return f"{value:.4g}"


def _parameters_words(program: Program, parameters: Mapping[str, float],
                      names: list[str]) -> str:
    table = _exercise(program).parameters
    return and_([f"{p} = {_number(parameters[p])} {unit_text(table[p].unit)}"
                 if table is not None else f"{p} = {_number(parameters[p])}" for p in names])


def _candidates(program: Program):
    """(words, parameters, keyword inputs) of the runs a student may have made by mistake:
    another program's value of one parameter (Task 2's b in Task 4), another program's
    whole set, another program's keyword inputs (its road), the program's own slips, two
    parameters swapped."""
    mine = dict(program.parameters)
    own = dict(program.keywords)
    theirs = {p: v for p, v in program.handout.items() if mine.get(p, v) != v}
    if theirs:
        yield (f"the handout's numbers ({_parameters_words(program, theirs, list(theirs))}), "
               f"not yours ({_parameters_words(program, mine, list(theirs))}): this course "
               "gives you numbers of your own, shown by vdlab.your_numbers() at the top of the "
               "notebook.", {**mine, **theirs}, own)
    for changes, sentence in program.slips:
        yield (f"{_parameters_words(program, changes, list(changes))}: {sentence}",
               {**mine, **changes}, own)
    for other in PROGRAMS.values():
        if other is program or other.eom != program.eom:
            continue
        name = other.label or other.name
        if _keys(other.keywords) != _keys(own):
            yield (f"{other.keywords_words or 'other inputs'}, as in {name}: this one asks for "
                   f"{program.keywords_words or 'its own'}.", mine, dict(other.keywords))
        changed = [p for p in mine if other.parameters.get(p, mine[p]) != mine[p]]
        for p in changed:
            words = (f"{_parameters_words(program, other.parameters, [p])}, as in "
                     f"{name}, where this one asks for "
                     f"{_parameters_words(program, mine, [p])}.{program.notes.get(p, '')}")
            yield words, {**mine, p: other.parameters[p]}, own
        if len(changed) > 1:
            theirs = _parameters_words(program, other.parameters, changed)
            yield (f"{name}'s parameters ({theirs}); this one asks for "
                   f"{_parameters_words(program, mine, changed)}.",
                   {**mine, **{p: other.parameters[p] for p in changed}}, own)
    order = _exercise(program).params
    names = list(mine)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if mine[a] != mine[b]:
                swapped = {**mine, a: mine[b], b: mine[a]}
                yield (f"{a} and {b} swapped ({_parameters_words(program, swapped, [a, b])}): "
                       f"pass them in {program.eom}'s order, ({', '.join(order)}).", swapped,
                       own)


def _arrays(program: Program, description: dict) -> tuple[np.ndarray, np.ndarray] | str:
    """The student's (t, z) as arrays, or what is wrong with them."""
    t_name, z_name, _ = program.outputs
    t_d, z_d = description["t"], description["z"]
    for name, d in ((t_name, t_d), (z_name, z_d)):
        if d["kind"] == "ellipsis":
            return f"{NOT_DONE}: write the program, so that it sets {t_name} and {z_name}."
        if d["kind"] == "none":
            return (f"{name} is None: did the cell with your program run, and does it set "
                    f"{name}?")
    if z_d["kind"] == "other" and z_d["type"] in ("ODEResult", "OdeResult"):
        fix = "sol.y.T (solve_ivp)" if z_d["type"] == "OdeResult" else "sol.Z"
        return (f"{z_name} is the solver's whole result (an {z_d['type']}): pass its states, "
                f"{fix}, or write {t_name}, {z_name} = ode45(...).")
    for name, d in ((t_name, t_d), (z_name, z_d)):
        if d["kind"] == "other":
            return (f"{name} is a {d['type']}, not an array of numbers: pass the arrays your "
                    f"solver returned ({t_name}, {z_name} = ode45(...)).")
    t, z = np.asarray(t_d["values"], dtype=float), np.asarray(z_d["values"], dtype=float)
    k = len(program.states)
    if t.ndim == 2 and z.ndim == 1 and len(z) in t.shape:
        return (f"The two arrays are the wrong way round: write check_program("
                f'"{program.name}", {t_name}, {z_name}, ...), times first.')
    if t.ndim == 2 and 1 in t.shape:
        t = t.ravel()
    if t.ndim != 1 or len(t) < 2:
        return f"{t_name} should be a 1-D array of the run's times; it has shape {t.shape}."
    n = len(t)
    if z.ndim == 1:
        return (f"{z_name} has one column only ({n} numbers): pass the whole state array, one "
                f"row [{', '.join(q.symbol for q in program.states)}] per time, not one entry "
                "of it.")
    if z.shape == (k, n) and n != k:
        return (f"{z_name} has {k} rows and {n} columns: it is solve_ivp's sol.y, one row per "
                f"entry. Transpose it, {z_name} = sol.y.T, so that each row is the state at "
                "one time, as ode45 gives it.")
    if z.ndim != 2 or z.shape[0] != n:
        return (f"{z_name} has shape {z.shape} but {t_name} has {n} times: {z_name} needs one "
                "row per time.")
    if z.shape[1] != k:
        return (f"{z_name} has {z.shape[1]} columns; the state has {k} entries "
                f"({', '.join(q.symbol for q in program.states)}): check z0.")
    if not (np.all(np.isfinite(t)) and np.all(np.diff(t) >= 0) and t[-1] > t[0]):
        return f"{t_name} should be the run's times, increasing; yours are not."
    return t, z


def _tspan_problem(program: Program, t: np.ndarray) -> str | None:
    t0, tf = program.tspan
    t_name = program.outputs[0]
    close = 1e-6 * (tf - t0)
    asked = f"[{t0:g}, {tf:g}] s"
    if abs(t[0] - t0) > close:
        return f"Your run starts at {t_name} = {t[0]:.4g} s; the tspan asked for is {asked}."
    if abs(t[-1] - tf) <= close:
        return None
    step = t[-1] - t[-2]
    if abs(t[-1] + step - tf) <= max(close, 1e-6 * step):
        return (f"Your run ends at {t_name} = {t[-1]:.6g} s, one step short of {tf:g} s: "
                f"np.arange stops before its end value. Use np.arange({t0:g}, {tf:g} + "
                f"{step:.3g} / 2, {step:.3g}) or np.linspace({t0:g}, {tf:g}, {len(t) + 1}).")
    return f"Your run ends at {t_name} = {t[-1]:.4g} s; the tspan asked for is {asked}."


def _start_problem(program: Program, t: np.ndarray, z: np.ndarray) -> str | None:
    """What is wrong with the run's first state, or None."""
    first = z[0]
    start = np.asarray(program.start, dtype=float)
    if np.allclose(first, start, rtol=1e-6, atol=1e-9):
        return None
    words = []
    for j, q in enumerate(program.states):
        if math.isclose(first[j], start[j], rel_tol=1e-6, abs_tol=1e-9):
            continue
        for unit, factor in q.other_units:
            if math.isclose(first[j], factor * start[j], rel_tol=1e-3):
                if _converted(program, t, z, factor):
                    return _converted_words(program, unit)
                words.append(f"{q.symbol} starts at {first[j]:.4g}, {q.words} in {unit}, but "
                             f"the solver works in {q.unit} and reads it as {first[j]:.4g} "
                             f"{q.unit}. Give z0's {q.symbol} in {q.unit}"
                             + (" (np.radians converts degrees)." if unit == "deg" else "."))
                break
        else:
            words.append(f"{q.symbol} starts at {first[j]:.4g} {q.unit}, where the task's "
                         f"start is {start[j]:.4g} {q.unit}.")
    if len(start) > 1 and np.allclose(first, start[::-1], rtol=1e-6, atol=1e-9):
        return (f"Your run starts from z0 in the wrong order: z0 lists "
                f"{', '.join(q.symbol for q in program.states)}, in that order.")
    return "Your run's initial state is wrong: " + " ".join(words)


def _converted_words(program: Program, unit: str) -> str:
    units = " and ".join(dict.fromkeys(q.unit for q in program.states))
    return (f"{program.outputs[1]} is in {unit}: you converted the solver's output. Pass "
            f"check_program the arrays the solver returned, in {units}, and convert only "
            "what you plot.")


def _converted(program: Program, t: np.ndarray, z: np.ndarray, factor: float) -> bool:
    """Is z the right run's, every entry multiplied by factor (np.degrees(Z))?"""
    return _off(program, t, z / factor, program.parameters, program.start) is None


def _conversion(program: Program, t: np.ndarray, z: np.ndarray) -> float | None:
    """The factor the student multiplied the right run by (180/π), if they did."""
    factors = {f for q in program.states for _, f in q.other_units}
    start = np.asarray(program.start, dtype=float)
    for factor in sorted(factors):
        if not np.allclose(z[0], factor * start, rtol=1e-3, atol=1e-9):
            continue
        if not np.allclose(z[0], start, rtol=1e-6, atol=1e-9):
            if _converted(program, t, z, factor):
                return factor
        # a start of 0 is 0 in any unit: the run itself tells (it must be off as it is)
        elif _converted(program, t, z, factor) and _off(program, t, z, program.parameters,
                                                        program.start) is not None:
            return factor
    return None


def _run_problems(program: Program, t: np.ndarray, z: np.ndarray) -> list[str]:
    problems = []
    tspan = _tspan_problem(program, t)
    if tspan:
        problems.append(tspan)
        if abs(t[0] - program.tspan[0]) > 1e-6 * (program.tspan[1] - program.tspan[0]):
            return problems  # another start time: its state is not comparable
    start = _start_problem(program, t, z)
    if start:
        if _off(program, t, z, program.parameters, tuple(z[0])) is None:
            start += " The rest is right: from your start, the run follows the model."
        problems.append(start)
        return problems
    off = _off(program, t, z, program.parameters, program.start)
    if off is None:
        return problems
    factor = _conversion(program, t, z)
    if factor is not None:
        unit = next(u for q in program.states for u, f in q.other_units if f == factor)
        problems.append(_converted_words(program, unit))
        return problems
    for words, parameters, keywords in _candidates(program):
        if _off(program, t, z, parameters, program.start, keywords) is None:
            problems.append(f"Your run is the model with {words}")
            return problems
    asked = _parameters_words(program, program.parameters, list(program.parameters))
    problems.append(
        f"Your run does not follow {program.eom} with the task's parameters ({asked}) from its "
        f"start: it is off by {off[0] * 100:.0f} % of an entry's range from {program.outputs[0]} ≈ "
        f"{off[1]:.3g} s on. Check the values your lambda passes to the function, in "
        f"{program.eom}'s order ({', '.join(_exercise(program).params)}), and that it calls "
        "the equation of motion that passed check().")
    return problems


def judge(program: Program, description: dict) -> tuple[bool, str]:
    """(passed, the message) for a description made by describe()."""
    arrays = _arrays(program, description)
    if isinstance(arrays, str):
        return False, f"{program.question}: {arrays}"
    t, z = arrays
    if description["figure"]["kind"] == "ellipsis":
        fig = program.outputs[2]
        return False, (f"{program.question}: {NOT_DONE}: {fig} is still `...`. Keep the figure "
                       f"your program draws in {fig}: {fig} = plt.figure() before you plot "
                       f"(MATLAB's figure), or {fig}, ax = plt.subplots().")
    problems = _run_problems(program, t, z)
    factor = _conversion(program, t, z)
    # a run converted to degrees is judged so; its figure is read as the run it was
    drawn, shows = figure_problems(program, t, z / factor if factor else z,
                                   description["figure"], TOLERANCE)
    problems += drawn
    if problems:
        if len(problems) == 1:
            return False, f"{program.question}: {problems[0]}"
        return False, f"{program.question}:\n" + "\n".join(f"• {p}" for p in problems)
    note = ""
    if program.eom in _provenance.FALLBACKS:
        note = (f" (Your run used vdlab's {program.eom}, because yours is "
                f"{_provenance.FALLBACKS[program.eom]}: the program is yours, the model not "
                "yet.)")
    return True, (f"{program.question}: your run matches the model at its {len(t)} times "
                  f"(within {TOLERANCE * 100:g} % of each entry's range) and your figure shows "
                  f"{shows}, labelled. Well done!{note}")


def check_program(name: str, t: object, z: object, fig: object = None) -> CheckResult:
    """Check a program the student wrote: its run (t, z) and its figure.

    ``fig`` is the figure (or an axes of it, or a list of figures); None takes pyplot's
    current figure. In a notebook, pass the figure itself (``fig = plt.figure()`` or
    ``fig, ax = plt.subplots()`` in the program's cell): Jupyter closes pyplot's figures
    at the end of each cell, so in the next cell there is no current figure. Returns a
    CheckResult, as check() does; never raises for what the student passes.
    """
    from vdlab.exercises import CheckResult  # noqa: F811 (the package imports this module first)

    if name not in _REGISTRY:
        close = difflib.get_close_matches(str(name), tuple(_REGISTRY), n=1)
        hint = f" Did you mean {close[0]!r}?" if close else ""
        raise ValueError(f"unknown program {name!r}.{hint} The programs are: "
                         f"{', '.join(_REGISTRY)}.")
    program = _REGISTRY[name]
    try:
        passed, message = judge(program, describe(t, z, fig))
    except KeyboardInterrupt:
        raise
    except Exception as error:  # a bug in the checker must not stop the notebook
        passed, message = False, (
            f"{program.question}: the checker itself failed ({type(error).__name__}: "
            f"{short(str(error), 200)}). This is not your fault: please tell your instructor.")
    return CheckResult(name, passed, message)
