"""Solving: the model's functions (perhaps a student's) run through
vdlab.sandbox.student_code.run_student, so that whatever one does (an error, exit(), an
endless loop) the figure says which and what, and the kernel runs on. What they return is
checked here too (checked_result, and the checks of disabled, summary and custom panels):
a wrong kind of value is named with its function and key, never left to matplotlib.
(The numerical solve paths a model's solve may use are vdlab.explore.solve's.)
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Iterable, Iterator, Mapping

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.text import Text

from vdlab import _validate
from vdlab._validate import show
from vdlab.explore.spec import Line, Model, Panel
from vdlab.sandbox.student_code import StudentCodeError, raised, run_student, student_line

__all__ = ["Solving", "checked_result", "drawn_lines", "explain", "solve_what"]

# Model.what when the model does not say who runs in its solve
_NOBODY = Model.__dataclass_fields__["what"].default


def _name(function: Callable) -> str:
    return getattr(function, "__name__", type(function).__name__)


def solve_what(model: Model) -> str:
    """Who the messages about a solve name: the model's ``what`` ("Your function my_eom"),
    or, for a model that does not say, its solve function by name."""
    if model.what != _NOBODY:
        return model.what
    return f"The model's solve function {_name(model.solve)}(values)"


def explain(problem: Exception, what: str, values: Mapping) -> str:
    """The words for an error a solve raised. One the model's own code raised is named with
    its function and line (a KeyError of a name the values do not have lists theirs); vdlab's
    own messages (they name the student's function already) are kept as they are."""
    text = str(problem) or type(problem).__name__
    if isinstance(problem, ValueError) and "read-only" in text:
        return _validate.ALIASING_MESSAGE  # numpy's words for a write into z
    if not isinstance(problem, StudentCodeError) and student_line(problem) is not None:
        message = raised(what, problem)
        key = problem.args[0] if isinstance(problem, KeyError) and problem.args else None
        if isinstance(key, str) and key not in values:
            message += f" The values it is given are named {list(values)}."
        return message
    plain = ValueError | TypeError | RuntimeError | StudentCodeError
    return text if isinstance(problem, plain) else f"{type(problem).__name__}: {text}"


def drawn_lines(model: Model, keys: Iterable[str] | None = None) -> list[tuple[Panel, Line]]:
    """(panel, line) for each curve of the model's standard panels (a custom panel draws
    itself), or for the result ``keys`` only (parameter_study's)."""
    if keys is not None:
        return [model.panel_of(key) for key in keys]
    return [(p, line) for panel in model.panels if panel.custom is None
            for p in (panel, panel.twin) if p is not None for line in p.lines]


def _returned(value: object) -> str:
    """A solve's wrong kind of result, in words."""
    if value is None:
        return "None: is its `return` missing?"
    if isinstance(value, list | tuple):
        return (f"a {type(value).__name__} of {len(value)} (a dict names each array: "
                "return {'t': t, 'x': x})")
    if isinstance(value, np.ndarray):
        return f"a numpy array of shape {value.shape} (a dict names each of its rows)"
    return f"a {type(value).__name__}, {show(value)}"


def _series(result: Mapping, key: str, line: Line, panel: Panel, what: str) -> np.ndarray | None:
    """``result[key]`` as a new read-only 1-D float array (None: not drawn now)."""
    if key not in result:
        role = "draws" if key == line.y else "draws its curve against"
        raise ValueError(f"{what} returned no {key!r}, which {line} of {panel} {role}; it "
                         f"returned the keys {list(result)}")
    value = result[key]
    if value is None:
        return None

    def said() -> str:  # (only when it raises: show() of a long array costs milliseconds)
        return f"{what} returned {key!r} = {show(value)}"

    if isinstance(value, str | bytes):
        raise TypeError(f"{said()}, text: a curve needs an array of numbers")
    if isinstance(value, Iterator):
        raise TypeError(f"{what} returned {key!r} as a generator or iterator: a curve needs "
                        f"an array of numbers (np.array(list(...)))")
    try:
        arr = np.array(value)
    except (ValueError, TypeError):  # ragged, [1, [2, 3]]
        raise TypeError(f"{said()}, which is not one array of numbers") from None
    kind = arr.dtype.kind
    if arr.ndim and kind in "cbUSO":
        wrong = {"c": "complex numbers", "b": "True/False", "U": "text", "S": "text",
                 "O": ""}[kind]
        fix = {"c": ": give its .real part, or abs() for its size",
               "b": " (1.0 * x turns them into numbers)"}.get(kind, "")
        at = [i for i, v in enumerate(arr.flat) if kind != "O" or not isinstance(
            v, int | float | np.number) or isinstance(v, bool)]
        if at:
            i, v = at[0], arr.flat[at[0]]
            v = v.item() if isinstance(v, np.generic) else v
            if kind == "O":
                wrong = "None" if v is None else f"a {type(v).__name__}"
            raise TypeError(f"{what} returned {wrong} in {key!r} (at index {i}: {show(v)}): "
                            f"a curve draws real numbers{fix}")
    if kind not in "fiuO" or (kind == "O" and arr.ndim == 0):
        raise TypeError(f"{said()}: a curve needs an array of numbers")
    if arr.ndim == 0:
        raise ValueError(f"{said()}, one number, not an array with a value at each time "
                         f"(np.full_like(t, {value!r}) repeats it)")
    if arr.ndim == 2 and 1 in arr.shape:  # a MATLAB row or column
        arr = arr.reshape(-1)
    if arr.ndim != 1:
        raise ValueError(f"{what} returned an array of shape {arr.shape} as {key!r}: a curve is "
                         "one line of numbers, a value at each time (one column, e.g. z[:, 0])")
    if arr.size == 0:
        raise ValueError(f"{what} returned no values in {key!r} (an empty array)")
    arr = arr.astype(float)
    arr.flags.writeable = False  # what the figure draws: no later function changes it
    return arr


def _finite(y: np.ndarray, key: str, x: np.ndarray, x_key: str, what: str) -> None:
    """Partly NaN is a curve with gaps (matplotlib's way); NaN everywhere or any inf is no
    curve at all."""
    infinite = np.isinf(y)
    if infinite.any():
        i = int(np.flatnonzero(infinite)[0])
        raise ValueError(f"{what} returned inf in {key!r} from {x_key} = {x[i]:.4g} "
                         f"(index {i}): a curve cannot draw an infinite value (an overflow, "
                         "or a division by zero?)")
    if np.isnan(y).all():
        raise ValueError(f"{what} returned NaN in {key!r} at every point: there is nothing "
                         "to draw (a 0/0, or a solver that failed?)")


def checked_result(result: object, lines: Iterable[tuple[Panel, Line]], what: str) -> dict:
    """The solve's result, with every curve it draws as a read-only 1-D float array: a dict
    the figure can draw. Anything else raises a TypeError or ValueError naming ``what``, the
    key and what was expected."""
    if not isinstance(result, Mapping):
        raise TypeError(f"{what} must return a dict of arrays by name, e.g. "
                        f"{{'t': t, 'x': x}}; it returned {_returned(result)}")
    checked = dict(result)
    for panel, line in lines:
        y = _series(result, line.y, line, panel, what)
        if y is None:  # a curve not drawn for these values (a one-mass model's wheel)
            continue
        x = _series(result, line.x, line, panel, what)
        if x is None:
            raise ValueError(f"{what} returned {line.x!r} = None, which {line} of {panel} "
                             "draws its curve against")
        if x.size != y.size:
            raise ValueError(f"{what} returned {y.size} values in {line.y!r} but {x.size} in "
                             f"{line.x!r}, which {line} of {panel} draws it against: one "
                             f"value of {line.y!r} for each of {line.x!r}")
        _finite(y, line.y, x, line.x, what)
        _finite(x, line.x, np.arange(x.size), "index", what)
        checked[line.y], checked[line.x] = y, x
    return checked


def _call_model(function: Callable, *args, what: str, limit: float) -> tuple[object, str | None]:
    """(the value, None), or (None, what went wrong) for one of a model's own functions
    (``summary``, ``disabled``, a custom panel's update): each may be a student's, so
    whatever it does the explorer shows the message, naming ``what``, and goes on."""
    try:
        return run_student(function, *args, limit=limit, what=what), None
    except StudentCodeError as problem:
        return None, str(problem)
    except Exception as problem:  # (run_student turns everything else into one)
        return None, raised(what, problem)


def _lazy(value: object) -> str | None:
    """'a generator (it has yield)', 'a coroutine (async def)': a value that does nothing
    until someone runs it; None for anything else."""
    if inspect.isgenerator(value):
        value.close()
        return "a generator (its def has yield), which runs none of its code"
    if inspect.iscoroutine(value):
        value.close()  # (no "never awaited" warning)
        return "a coroutine (its def is async), which runs none of its code"
    return None


def _still(ax) -> dict:
    """What each artist of ax that is not animated shows now: the page draws those once,
    into the background, so a change to one would not be seen."""
    shown = {}
    for artist in ax.get_children():
        if isinstance(artist, Line2D | Text) and not artist.get_animated():
            shown[artist] = (artist.get_data(orig=True) if isinstance(artist, Line2D)
                             else (artist.get_text(), artist.get_position()))
    return shown


def _frame_changes(ax, before: list, still: dict, what: str, setup: str) -> str | None:
    """What an update did to its axes that the page cannot show, in words (None: fine)."""
    now = ax.get_children()
    was, kept = set(before), set(now)
    added = [a for a in now if a not in was]
    gone = [a for a in before if a not in kept and a.get_animated()]
    if gone:
        return (f"{what} removed artists from its axes (ax.clear() or .remove()), which the "
                f"page then cannot draw: make them once in {setup} with animated=True and "
                "change them in the update with set_data or set_text")
    if added:
        for artist in added:  # none of them pile up, frame after frame
            try:
                artist.remove()
            except NotImplementedError:  # (one matplotlib cannot take out)
                pass
        kinds = sorted({type(a).__name__ for a in added})
        return (f"{what} added {len(added)} new artist(s) ({', '.join(kinds)}) to its axes "
                f"on this frame, and would add more on every frame (the page shows none of "
                f"them): make them once in {setup} with animated=True and change them in "
                f"the update with set_data or set_text")
    for artist, state in still.items():
        new = (artist.get_data(orig=True) if isinstance(artist, Line2D)
               else (artist.get_text(), artist.get_position()))
        if any(a is not b and not np.array_equal(a, b) for a, b in zip(new, state, strict=True)):
            return (f"{what} changed a {type(artist).__name__} made without animated=True: "
                    "the page draws those once, under the curves, so the change would not "
                    f"show. Make it with animated=True in {setup} (e.g. ax.plot([], [], 'o', "
                    "animated=True))")
    return None


def _live_kinds(ax, what: str) -> None:
    """The page draws live lines and texts: any other animated artist is named now."""
    for artist in ax.get_children():
        if artist.get_animated() and not isinstance(artist, Line2D | Text):
            raise TypeError(f"{what} made an animated {type(artist).__name__} (ax.scatter, "
                            "ax.fill_between, ...): the explorer's page draws live lines and "
                            "texts only; make the moving points with ax.plot(x, y, 'o', "
                            "animated=True)")


class Solving:
    """The solve of an Explorer (vdlab.explore.engine) and its model's other functions:
    ``disabled``, ``summary`` and custom panels. Each call gets ``self._time_limit``
    (vdlab.explore.engine.TIME_LIMIT, read at the call) and copies of the values and the
    result, so none can change what the others are given."""

    def _setup_custom(self, ax, panel: Panel) -> Callable[[dict | None, bool], str | None]:
        """A custom panel (perhaps a student's): set up now, where an error reaches the
        cell; its update runs under run_student and gives back what went wrong, if anything."""
        name = _name(panel.custom)
        what = f"The custom panel function {name}(ax) of Panel({panel.ylabel!r})"
        update = run_student(panel.custom, ax, limit=self._time_limit, what=what)
        lazy = _lazy(update)
        if lazy is not None:
            raise TypeError(f"{what} returned {lazy}: it must draw what stands still, make "
                            "the moving artists and return its update(result, autoscale) "
                            "function")
        if not callable(update):
            raise TypeError(f"{what} must return its update(result, autoscale) function, "
                            f"got {update!r}")
        _live_kinds(ax, what)
        try:
            inspect.signature(update).bind(None, False)
        except TypeError:
            raise TypeError(f"{what} returned {_name(update)}{inspect.signature(update)}, which "
                            "must take (result, autoscale): update(result, autoscale)") from None
        except ValueError:  # no signature to read: its first call tells
            pass
        what = f"The update(result, autoscale) function {_name(update)} that {name}(ax) returned"
        setup = f"{name}(ax)"

        def checked(result: dict | None, autoscale: bool) -> str | None:
            if result is None:
                return None
            before, still = ax.get_children(), _still(ax)
            value, error = _call_model(update, dict(result), autoscale, what=what,
                                       limit=self._time_limit)
            lazy = _lazy(value)
            if error is None and lazy is not None:
                error = (f"{what} is {lazy}: it must draw with set_data and return nothing; "
                         "take the yield (or async) out")
            return error or _frame_changes(ax, before, still, what, setup)
        return checked

    def _solve(self, values: dict) -> tuple[dict | None, str | None, str, dict[str, str]]:
        """The model's result for ``values`` (or the error that stopped it), its summary
        and the controls that do not apply (name -> reason).

        Each of the model's functions may be a student's code: whatever one does (an
        error, exit(), an endless loop), the figure says which and what, and the kernel
        runs on. Each gets its own copy of the values."""
        off, error = self._disabled(dict(values))
        if error is not None:
            return None, error, "", {}
        what = solve_what(self.model)
        try:
            result = run_student(self.model.solve, dict(values), limit=self._time_limit,
                                 what=what)
            result = checked_result(result, drawn_lines(self.model), what)
        except Exception as problem:  # (run_student turns everything else into one)
            return None, explain(problem, what, values), "", off
        summary, error = self._summary(dict(values), dict(result))
        if error is not None:
            return None, error, "", off
        return result, None, summary, off

    def _disabled(self, values: dict) -> tuple[dict[str, str], str | None]:
        disabled = self.model.disabled
        if disabled is None:
            return {}, None
        what = f"The model's disabled function {_name(disabled)}(values)"
        off, error = _call_model(disabled, values, what=what, limit=self._time_limit)
        if error is None and not (isinstance(off, Mapping) and all(
                isinstance(n, str) and isinstance(r, str) for n, r in off.items())):
            off, error = None, (f"{what} must return a dict {{control name: reason}} of "
                                f"strs (empty if every control applies), got {off!r}")
        controls = [*self.model.sliders, *(c.name for c in self.model.choices)]
        unknown = [name for name in (off or {}) if name not in controls]
        if error is None and unknown:
            off, error = None, (f"{what} named {unknown}, which this explorer has no control "
                                f"of; its controls are {controls}")
        return dict(off or {}), error

    def _summary(self, values: dict, result: dict) -> tuple[str, str | None]:
        summary = self.model.summary
        if summary is None:
            return "", None
        what = f"The model's summary function {_name(summary)}(values, result)"
        line, error = _call_model(summary, values, result, what=what,
                                  limit=self._time_limit)
        if error is None and not isinstance(line, str):
            missing = " (is its `return` missing?)" if line is None else ""
            line, error = None, (f"{what} must return a str (one line of HTML), got "
                                 f"{line!r}{missing}")
        return line or "", error

    @property
    def summary(self) -> str:
        """The HTML line above the figure: the model's summary of the current result."""
        return self.canvas.summary
