"""Exercise checkers: is my function right, and if not, which term is wrong?

In a notebook::

    from vdlab.exercises import check, use_or_reference

    check("pendulum_eom", pendulum_eom)                  # a green ✓, or a red ✗ with a hint
    eom = use_or_reference("pendulum_eom", pendulum_eom)  # yours if it passes, else vdlab's

The exercises are the handout's functions (see EXERCISES): pendulum_eom,
quarter_1mass_eom, quarter_2mass_eom, slip_ratio, tyre_forces_eom and handout_stop,
and static_equilibrium_1mass (where the one-mass body comes to rest).

How a check works
    1. Your function is called at about 40 inputs: the handout's own values and
       random states, times and parameters (always the same ones: the random
       generator has a fixed seed, so a message does not change from run to run).
       Whatever your function does, the check returns a result: an error, a
       missing ``return``, a ``...`` still in the code, a loop that never ends
       (stopped after TIME_LIMIT seconds). Anything it prints is hidden.
    2. Its results are compared with vdlab's reference function.
    3. If they differ, the check looks for the mistake without telling you the
       answer. It knows the typical wrong answers of each exercise (a sign
       flipped, a term missing, the wrong mass, ...) and compares yours with
       each of them, entry by entry. If none fits, it varies one parameter at a
       time (g, K, c, ...) and one state entry at a time, to find the term that
       reacts wrongly.

The reference functions themselves are in vdlab (``reference(name)`` returns one).
"""

from __future__ import annotations

import contextlib
import ctypes
import difflib
import html
import inspect
import io
import os
import re
import sys
import threading
import time
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from vdlab.pendulum import pendulum_eom
from vdlab.quarter_car import quarter_1mass_eom, quarter_2mass_eom, static_equilibrium_1mass
from vdlab.tyre import handout_stop, slip_ratio, tyre_forces_eom

__all__ = ["EXERCISES", "TIME_LIMIT", "CheckResult", "check", "reference", "use_or_reference"]

TIME_LIMIT = 2.0  # [s] for all the calls of the student's function in one check
RTOL = 1e-9  # results agree if |yours - reference| <= RTOL |reference| + ATOL (1 + size)
ATOL = 1e-10
NOT_DONE = "Not done yet"  # how every message about a `...` placeholder starts


# --------------------------------------------------------------------------------------
# The result of a check
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, repr=False)
class CheckResult:
    """What check() found: ``passed``, a ``message`` for the student, the exercise ``name``.

    ``if check(...):`` is True when the function passed. As the last line of a
    notebook cell it shows as a green or red box; print() gives one plain line.
    """

    name: str
    passed: bool
    message: str

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        return f"{'✓' if self.passed else '✗'} {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        if self.passed:
            border, background, colour = "#2e7d32", "#e8f5e9", "#1b5e20"
        else:
            border, background, colour = "#c62828", "#ffebee", "#b71c1c"
        text = html.escape(str(self)).replace("\n", "<br>")
        return (
            f'<div style="border: 1px solid {border}; border-left: 6px solid {border}; '
            f"background: {background}; color: {colour}; padding: 6px 10px; "
            f'border-radius: 4px; font-family: sans-serif; line-height: 1.4">{text}</div>'
        )


# --------------------------------------------------------------------------------------
# The public functions
# --------------------------------------------------------------------------------------


def check(name: str, student_function: object) -> CheckResult:
    """Check ``student_function`` against the reference of the exercise ``name``.

    ``name`` is the handout's function name, e.g. "quarter_1mass_eom" (see
    EXERCISES; another name raises ValueError). Whatever ``student_function``
    is or does, check() returns a CheckResult and never raises.
    """
    if callable(name) and student_function in _EXERCISES:  # check(pendulum_eom, "pendulum_eom")
        return CheckResult(
            str(student_function), False,
            f'The two inputs of check are the wrong way round: write '
            f'check("{student_function}", {student_function}).',
        )
    exercise = _exercise(name)
    try:
        with _quietly():
            message = _find_problem(exercise, student_function)
    except KeyboardInterrupt:
        raise
    except BaseException as error:  # a bug in the checker must not stop the notebook
        message = (
            f"The checker itself failed ({type(error).__name__}: {error}). "
            "This is not your fault: please tell your instructor."
        )
    if message is None:
        count = len(_table(name).samples)
        return CheckResult(
            name, True, f"{name} matches the reference at {count} {exercise.tested}. Well done!"
        )
    return CheckResult(name, False, message)


def use_or_reference(name: str, student_function: object) -> Callable:
    """Your function if it passes check(), otherwise vdlab's reference; says which.

    Prints one line, so the plots that follow are never silently made with the
    reference. Never raises for a bad student function.
    """
    result = check(name, student_function)
    if result.passed:
        if _needs_flattening(_exercise(name), student_function):
            print(f"Using your {name} (its column-vector result is flattened for ode45).")
            return _flattened(student_function)
        print(f"Using your {name}.")
        return student_function
    if result.message.startswith(NOT_DONE):
        why = "is not finished yet"
    else:
        why = "does not pass the check"
    problems = result.message.split("\n• ")[1:] or [result.message]  # its bullet points
    reason = " ".join(problems[0].split())  # on one line
    if len(problems) > 1:
        more = len(problems) - 1
        reason += f" (And {more} more problem{'s' if more > 1 else ''}: check() shows all.)"
    print(
        f"⚠ Using vdlab's reference {name}, because yours {why}: {reason} "
        "Your plots below are NOT from your own code."
    )
    return reference(name)


def reference(name: str) -> Callable:
    """vdlab's reference function for the exercise ``name``."""
    return _exercise(name).reference


# --------------------------------------------------------------------------------------
# Calling the student's function safely
# --------------------------------------------------------------------------------------


class _OutOfTime(BaseException):
    """Raised inside the student's function when the time is up.

    A BaseException, so that an ``except Exception:`` in the student's code
    cannot swallow it.
    """


@contextlib.contextmanager
def _quietly():
    """Hide prints and warnings (the function is called hundreds of times)."""
    with contextlib.ExitStack() as stack:
        stack.enter_context(warnings.catch_warnings())
        warnings.simplefilter("ignore")
        stack.enter_context(np.errstate(all="ignore"))
        stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
        stack.enter_context(contextlib.redirect_stderr(io.StringIO()))
        yield


def _raise_in_thread(thread_id: int, exception: type[BaseException]) -> bool:
    """Make ``exception`` happen in another thread, at its next bytecode check."""
    try:
        set_async_exc = ctypes.pythonapi.PyThreadState_SetAsyncExc
    except AttributeError:  # not CPython: the trace function has to do alone
        return False
    return set_async_exc(ctypes.c_ulong(thread_id), ctypes.py_object(exception)) == 1


class _WatchdogStop(_OutOfTime):
    """_OutOfTime raised by the watchdog thread rather than by the trace function."""


class _TimeLimit:
    """Stops the student's function once the check's time is up.

    Mainly a trace function (sys.settrace): it runs before every line of the
    student's code and raises _OutOfTime once time.perf_counter() has passed
    the deadline. It works on every operating system and in any thread, and
    the previous trace function (a debugger, coverage) is put back after every
    call. A loop the tracer cannot see (``while True: pass`` on one line makes
    no line events in CPython 3.11) is stopped a moment later by a watchdog
    thread, which raises _WatchdogStop in the checking thread (once at most).
    """

    GRACE = 0.3  # [s] after the deadline, before the watchdog steps in

    def __init__(self, seconds: float) -> None:
        self.deadline = time.perf_counter() + seconds
        self._lock = threading.Lock()
        self._thread_id = threading.get_ident()
        self._inside = False  # True while the student's function runs
        self._fired = False  # the watchdog has raised its exception...
        self._delivered = False  # ... and it has arrived
        self._watchdog = threading.Timer(seconds + self.GRACE, self._fire)
        self._watchdog.daemon = True
        try:
            self._watchdog.start()
        except RuntimeError:  # no threads here (e.g. Pyodide): the tracer does alone
            pass

    def _fire(self) -> None:
        with self._lock:
            if self._inside and not self._fired:
                self._fired = _raise_in_thread(self._thread_id, _WatchdogStop)

    def _leave(self) -> None:
        with self._lock:
            self._inside = False
            pending = self._fired and not self._delivered
        if pending:  # the student's function returned just as the watchdog fired:
            try:  # let its exception arrive here (at a loop's jump back), not later
                end = time.perf_counter() + 1.0
                while time.perf_counter() < end:
                    pass
            except _WatchdogStop:
                self._delivered = True

    def call(self, func: Callable, args: tuple):
        deadline = self.deadline

        def tracer(frame, event, arg):
            # (not on "exception" events: that would replace the watchdog's exception)
            if event in ("call", "line") and time.perf_counter() > deadline:
                raise _OutOfTime
            return tracer

        previous = sys.gettrace()
        with self._lock:
            self._inside = True
        sys.settrace(tracer)
        try:
            return func(*args)
        except _WatchdogStop:
            self._delivered = True
            raise
        finally:
            while True:  # the watchdog's exception may land in here: then clean up again
                try:
                    sys.settrace(previous)
                    self._leave()
                    break
                except _WatchdogStop:
                    self._delivered = True

    def close(self) -> None:
        self._watchdog.cancel()


def _fresh(args: tuple) -> tuple:
    """A copy of the inputs, so a function that changes its z cannot spoil the next call."""
    return tuple(np.array(a) if isinstance(a, np.ndarray) else a for a in args)


def _run_student(ex: _Exercise, func: Callable, args: tuple, limit: _TimeLimit):
    """Call the student's function: (values, None), or (None, (kind, message)) on a problem."""
    try:
        out = limit.call(func, _fresh(args))
    except KeyboardInterrupt:
        raise
    except _OutOfTime:
        return None, ("timeout", "")
    except BaseException as error:  # anything at all, even SystemExit from exit()
        return None, _explain_error(ex, error, func)
    return _as_values(ex, out)


def _run_trusted(ex: _Exercise, func: Callable, args: tuple) -> np.ndarray:
    """Call a reference or a typical wrong answer: its values, NaN where it fails."""
    try:
        values, problem = _as_values(ex, func(*_fresh(args)))
    except Exception:
        values, problem = None, ("error", "")
    if problem:
        return np.full(len(ex.outputs), np.nan)
    return _bad_as_nan(values)


def _bad_as_nan(values: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(values), values, np.nan)


def _flatten(out) -> list:
    """The entries of a (possibly nested) list, tuple or object array, as one flat list."""
    if isinstance(out, list | tuple):
        return [leaf for item in out for leaf in _flatten(item)]
    if isinstance(out, np.ndarray) and out.dtype == object:
        return [leaf for item in out.ravel() for leaf in _flatten(item)]
    return [out]


def _as_values(ex: _Exercise, out):
    """Turn what the function returned into a flat float array, or say what is wrong with it.

    Accepted: a list, a tuple or a numpy array of the right number of numbers,
    also MATLAB-style as a column [[a], [b]] (shape (n, 1)) or a row (1, n).
    Returns (values, None) or (None, (kind, message)).
    """
    n = len(ex.outputs)
    if out is None:
        return None, ("none", f"Your function returns nothing (None): add `{ex.returns}` "
                              "as its last line.")
    if out is Ellipsis:
        what = f" for {ex.outputs[0]}" if n == 1 else ""
        return None, ("not_done", f"{NOT_DONE}: replace the `...` with your expression{what}.")
    if isinstance(out, str | bytes) or (isinstance(out, np.ndarray) and out.dtype.kind in "US"):
        return None, ("text", f"Your function returns text ({_short(repr(out))}), not numbers: "
                              "remove the quotes.")
    if isinstance(out, np.ndarray) and out.dtype.kind == "c":
        return None, ("complex", _COMPLEX)
    if isinstance(out, np.ndarray) and out.dtype.kind in "biuf":
        values = np.asarray(out, dtype=float)  # (a np.matrix becomes a plain array too)
        shape = values.shape
    elif isinstance(out, list | tuple | np.ndarray | int | float | np.number):
        entries = _flatten(out)  # lists of lists, object arrays with `...` in them, ...
        if len(entries) == n:
            labels = ex.outputs
        else:
            labels = [f"entry {j + 1}" for j in range(len(entries))]
        for label, entry in zip(labels, entries, strict=True):
            problem = _entry_problem(ex, label, entry)
            if problem:
                return None, problem
        values = np.array([float(np.asarray(entry).ravel()[0]) for entry in entries])
        shape = values.shape
    else:
        return None, ("type", f"Your function returns {_kind_of(out)}; it should return "
                              f"{ex.result}.")
    if values.size != n or (len(shape) > 1 and max(shape) != n):  # (n, 1) and (1, n) are fine
        if len(shape) > 1:
            what = f"a {' × '.join(map(str, shape))} table of numbers"
        else:
            what = f"{values.size} number{'s' if values.size != 1 else ''}"
        return None, ("shape", f"Your function returns {what}, but it should return {ex.result}.")
    return values.ravel(), None


_COMPLEX = (
    "Your function returns complex numbers (from the square root or power of a negative "
    "number?). The results must be real numbers."
)


def _entry_problem(ex: _Exercise, label: str, entry):
    """What is wrong with one entry of the result, or None if it is a number."""
    if entry is Ellipsis:
        return ("not_done", f"{NOT_DONE}: replace the `...` with your expression for {label}.")
    if isinstance(entry, str | bytes):
        return ("text", f"{label} is text ({_short(repr(entry))}), not a number: "
                        "remove the quotes.")
    if entry is None:
        return ("type", f"{label} is None, not a number: is it the result of a function that "
                        "returns nothing, such as print()?")
    if isinstance(entry, complex | np.complexfloating):
        return ("complex", _COMPLEX)
    if isinstance(entry, np.ndarray) and entry.dtype.kind == "c":
        return ("complex", _COMPLEX)
    if isinstance(entry, bool | int | float | np.number):
        return None
    if isinstance(entry, np.ndarray) and entry.dtype.kind in "biuf":
        if entry.size == 1:
            return None
        a = "z" if "z" in ex.params else ex.params[0]
        return ("shape", f"{label} is not a single number but {entry.size} numbers: did you use "
                         f"a whole array (like {a}) where one entry (like {a}[0]) was meant?")
    return ("type", f"{label} is {_kind_of(entry)}, not a number.")


def _kind_of(thing: object) -> str:
    """'a list', 'a NumPy array', 'a number', ... for messages."""
    if isinstance(thing, np.ndarray):
        return "a NumPy array"
    if isinstance(thing, bool | int | float | np.number):
        return "a number"
    name = type(thing).__name__
    return f"an {name}" if name[0] in "aeiou" else f"a {name}"


def _short(text: str, length: int = 60) -> str:
    return text if len(text) <= length else text[: length - 1] + "…"


# numpy and vdlab itself (this file's folder): frames there are not the student's code
_LIBRARIES = (str(Path(np.__file__).parent) + os.sep, str(Path(__file__).parent) + os.sep)


def _student_line(error: BaseException) -> str | None:
    """The line of the student's code where the error happened (also in a notebook cell)."""
    for frame in reversed(traceback.extract_tb(error.__traceback__)):
        if frame.filename == __file__ or frame.filename.startswith(_LIBRARIES):
            continue
        line = (frame.line or "").strip()
        return _short(line, 100) if line else None
    return None


def _has_placeholder(func: Callable) -> bool:
    """True if the function's code still has a `... # YOUR CODE HERE` line in it."""
    try:
        source = inspect.getsource(func)
    except (OSError, TypeError):
        return False
    return "YOUR CODE HERE" in source or bool(re.search(r"=\s*\.\.\.\s*(#|$)", source, re.M))


def _explain_error(ex: _Exercise, error: BaseException, func: Callable) -> tuple[str, str]:
    """(kind, message) for an exception raised by the student's function."""
    kind, text = type(error).__name__, str(error)
    line = _student_line(error)
    where = f" in the line `{line}`" if line else ""
    if isinstance(error, TypeError) and "ellipsis" in text:
        return ("not_done", f"{NOT_DONE}: there is still a `...` in your code{where}. "
                            "Replace it with your expression.")
    if isinstance(error, NameError) and _has_placeholder(func):
        return ("not_done", f"{NOT_DONE}: your function still has `...` placeholders "
                            f"({text}{where}). Replace them with your code.")
    if isinstance(error, NameError):
        missing = getattr(error, "name", None) or (text.split("'") + ["", ""])[1]
        return ("name", f"NameError{where}: {text}. {_name_hint(ex, missing)}")
    if isinstance(error, SystemExit):
        return ("error", f"Your function calls exit(){where}: a function should return its "
                         "result instead.")
    return ("error", f"{kind}{where}: {text}.{_error_hint(ex, error)}")


_NUMPY_NAMES = {
    "sin": "np.sin", "cos": "np.cos", "tan": "np.tan", "atan": "np.arctan",
    "arctan": "np.arctan", "pi": "np.pi", "sqrt": "np.sqrt", "exp": "np.exp",
    "sign": "np.sign", "deg2rad": "np.deg2rad", "zeros": "np.zeros", "array": "np.array",
}


def _name_hint(ex: _Exercise, missing: str) -> str:
    """A hint for `name '...' is not defined`."""
    params = ex.params
    if missing == "k" and "K" in params:
        return ("The handout writes lowercase k here, but the parameter is K: Python tells "
                "capital and small letters apart.")
    same_letters = [p for p in params if p.lower() == missing.lower()]
    if same_letters:
        return f"Python tells capital and small letters apart: the parameter is {same_letters[0]}."
    if missing in _NUMPY_NAMES:
        return (f"Write {_NUMPY_NAMES[missing]} (with `import numpy as np` at the top): in Python "
                "the maths functions live in numpy.")
    if missing in ("np", "numpy"):
        return "Run `import numpy as np` first (at the top of the notebook)."
    if missing == "math":
        return "Run `import math` first, or use numpy (np.sin, ...)."
    if missing in ("end", "elseif"):
        return ("Python has no `end`: a block ends where its indentation ends, so delete the "
                "`end` lines. (MATLAB's elseif is elif in Python.)")
    if missing in ("true", "false"):
        return "In Python these are written True and False."
    if missing in ("y", "ydot"):
        return ("Work out the road (y and ydot) inside your function before you use it, as "
                "the handout does.")
    if missing in ("z1", "z2", "z3", "z4"):
        return ("Take the entries out of z first, e.g. z1 = z[0] and z2 = z[1] (Python counts "
                "from 0).")
    if missing in ("x", "Vx", "omega") and "z" in params:
        return "Take the entries out of z first: x = z[0], Vx = z[1], omega = z[2]."
    if missing in ("sx", "fx", "wR"):
        return f"Compute {missing} inside your function before you use it."
    inputs = ", ".join(params)
    return (f"A typo? Inside your function you can use its inputs ({inputs}) and what you "
            "define in it before you use it.")


def _error_hint(ex: _Exercise, error: BaseException) -> str:
    """A hint for other exceptions, mostly MATLAB habits."""
    text = str(error)
    if isinstance(error, TypeError) and "object is not callable" in text and (
        "ndarray" in text or "list" in text or "tuple" in text
    ):
        return (" In Python, take an entry with square brackets and count from 0: z[0] is "
                "MATLAB's z(1).")
    if isinstance(error, TypeError) and "for ^" in text:
        return " In Python ^ is not a power: write L**2 for L squared."
    if isinstance(error, IndexError) and "size 0" in text:
        return (" That array is empty: the search found nothing. (np.where(...) returns a "
                "tuple, and a tuple is never empty: test len(np.flatnonzero(...)) instead.)")
    if isinstance(error, IndexError):
        first = "z" if "z" in ex.params else ex.params[0]
        return (f" Python counts from 0: the first entry is {first}[0] (MATLAB's {first}(1)), "
                f"the last {first}[-1].")
    if isinstance(error, ZeroDivisionError):
        return " Your function divides by zero for these inputs."
    if isinstance(error, RecursionError):
        return " Your function calls itself again and again."
    if isinstance(error, ValueError) and "truth value of an array" in text:
        return (" An `if` compares a whole array: compare single numbers, such as one entry "
                "z[0].")
    return ""


def _describe(ex: _Exercise, args: tuple, case: str | None) -> str:
    """The inputs in words, e.g. 'at t = 1.2, z = [0.5, -1], g = 9.81, ...'."""
    parts = []
    for param, value in zip(ex.params, args, strict=True):
        array = np.asarray(value, dtype=float)
        if array.size > 4:
            parts = [f"for a run of {array.size} samples"]
            break
        if array.ndim == 0:
            parts.append(f"{param} = {_number(value)}")
        else:
            parts.append(f"{param} = [{', '.join(_number(v) for v in array)}]")
    text = parts[0] if parts[0].startswith("for a run") else "at " + ", ".join(parts)
    return f"{text} ({case})" if case else text


def _number(value) -> str:
    return f"{float(value):.4g}"


# --------------------------------------------------------------------------------------
# Checking: compare with the reference, then look for the mistake
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Table:
    """The inputs of an exercise and what the reference and the typical mistakes give there."""

    samples: list  # argument tuples, in the order of the handout's signature
    cases: list  # a few words for each sample (e.g. "after the road step"), or None
    reference: np.ndarray  # shape (samples, outputs)
    scale: np.ndarray  # shape (samples, 1): 1 + the size of the reference's result
    mutants: list  # for each typical mistake, its values (NaN where it fails)
    changes: list  # for each typical mistake, the entries where it differs from the reference


@cache
def _table(name: str) -> _Table:
    ex = _EXERCISES[name]
    pairs = ex.samples()
    samples = [args for args, _ in pairs]
    cases = [case for _, case in pairs]
    with _quietly():
        ref = np.array([_run_trusted(ex, ex.reference, args) for args in samples])
        mutants = [
            np.array([_run_trusted(ex, mutant, args) for args in samples])
            for mutant, _ in ex.mutants
        ]
    scale = 1 + np.max(np.abs(ref), axis=1, keepdims=True)
    changes = [set(np.flatnonzero(~_agree(m, ref, scale).all(axis=0))) for m in mutants]
    return _Table(samples, cases, ref, scale, mutants, changes)


def _agree(a: np.ndarray, b: np.ndarray, scale, rtol: float = RTOL, atol: float = ATOL):
    """Where a and b agree: both close, or both failed (NaN)."""
    bad_a, bad_b = np.isnan(a), np.isnan(b)
    with np.errstate(invalid="ignore"):
        close = np.abs(a - b) <= rtol * np.abs(b) + atol * scale
    return np.where(bad_a | bad_b, bad_a & bad_b, close)


_STRUCTURAL = ("not_done", "name", "none", "text", "type", "complex", "shape")


def _find_problem(ex: _Exercise, func: object) -> str | None:
    """None if func is right, else a message that says what is wrong."""
    if not callable(func):
        return _not_callable(ex, func)
    problem = _signature_problem(ex, func)
    if problem:
        return problem
    table = _table(ex.name)
    limit = _TimeLimit(TIME_LIMIT)
    try:
        return _compare(ex, func, table, limit)
    finally:
        limit.close()


def _compare(ex: _Exercise, func: Callable, table: _Table, limit: _TimeLimit) -> str | None:
    count, n = len(table.samples), len(ex.outputs)
    values = np.full((count, n), np.nan)
    problems = []
    for k, args in enumerate(table.samples):
        result, problem = _run_student(ex, func, args, limit)
        if problem and problem[0] == "timeout":
            return _timeout_message(k, count)
        problems.append(problem)
        if result is not None:
            values[k] = result

    # 1. Problems with what the function returns, in order of importance.
    for kind in _STRUCTURAL:
        where = [k for k, p in enumerate(problems) if p and p[0] == kind]
        if where:
            message = problems[where[0]][1]
            if len(where) < count and kind == "none":
                return (f"Your function returns nothing (None) {_where(ex, table, where[0])}: "
                        "one of its if/elif branches has no return, or no branch fits this "
                        "case.")
            if len(where) < count:  # only for some inputs: say which
                message += f" This happens {_where(ex, table, where[0])}."
            return message

    # 2. The right answer?
    raised = np.array([p is not None for p in problems])
    finite = np.isfinite(values).all(axis=1)
    student = _bad_as_nan(values)
    right = _agree(student, table.reference, table.scale)
    if right.all():
        return None

    # 3. A typical mistake, for the whole result (e.g. entries in the wrong order).
    for (_, message), mutant in zip(ex.mutants, table.mutants, strict=True):
        if _agree(student, mutant, table.scale).all():
            return message

    # 4. Errors and NaN that are not a typical mistake.
    if raised.any():
        k = int(np.flatnonzero(raised)[0])
        return f"{problems[k][1]} This happened {_where(ex, table, k)}."
    if not finite.all():
        k = int(np.flatnonzero(~finite)[0])
        i = int(np.flatnonzero(~np.isfinite(values[k]))[0])
        what = "NaN (not a number)" if np.isnan(values[k, i]) else "inf (infinity)"
        return (f"Your function returns {what} for {ex.outputs[i]} {_where(ex, table, k)}: "
                "look for a division by zero.")

    # 5. Which entries are wrong, and why.
    messages = _explain_mismatch(ex, func, table, student, right, limit)
    if len(messages) == 1:
        return messages[0]
    return f"{ex.name} is not right yet:\n" + "\n".join(f"• {m}" for m in messages)


def _where(ex: _Exercise, table: _Table, k: int) -> str:
    return _describe(ex, table.samples[k], table.cases[k])


def _timeout_message(done: int, count: int) -> str:
    if done == 0:
        return (f"Your function did not finish within {TIME_LIMIT:g} s, so the check stopped "
                "it. Is there a loop that never ends (a `while` whose condition stays true)?")
    return (f"Your function is too slow: in {TIME_LIMIT:g} s it finished only {done} of the "
            f"{count} calls the check needs (one call should take well under a millisecond). "
            "Is there a long loop in it?")


def _not_callable(ex: _Exercise, thing: object) -> str:
    call = f'check("{ex.name}", {ex.name})'
    if isinstance(thing, str):
        return (f"You passed the text {_short(repr(thing))}. Pass the function itself, "
                f"without quotes: {call}.")
    if thing is None:
        return ("You passed None instead of a function. Did the cell that defines your "
                f"function run? Then pass it by its name: {call}.")
    if isinstance(thing, list | tuple | np.ndarray | int | float | np.number):
        return (f"You passed {_kind_of(thing)}, not a function: probably the result "
                f"of calling your function. Pass the function itself, without brackets "
                f"after its name: {call}.")
    return f"You passed {_kind_of(thing)}, not a function. Write {call}."


def _signature_problem(ex: _Exercise, func: Callable) -> str | None:
    """A message if the function cannot take the handout's inputs in the handout's order."""
    try:
        signature = inspect.signature(func)
    except (TypeError, ValueError):  # some built-in callables have none: just call it
        return None
    expected = ", ".join(ex.params)
    try:
        signature.bind(*ex.params)
    except TypeError:
        theirs = ", ".join(signature.parameters)
        count = len(signature.parameters)
        return (f"{ex.name} must take {len(ex.params)} inputs, in the handout's order: "
                f"({expected}). Yours takes {count}: ({theirs}).")
    names = [
        p.name for p in signature.parameters.values()
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
    ][: len(ex.params)]
    if sorted(names) == sorted(ex.params) and names != list(ex.params):
        return (f"Your inputs are in a different order from the handout's: yours are "
                f"({', '.join(names)}), the handout's are ({expected}). The solver passes "
                f"the values in the handout's order, so use that order.{ex.order_note}")
    return None


def _explain_mismatch(ex, func, table, student, right, limit) -> list[str]:
    """Messages about each wrong entry: a typical mistake, a wrong term, or just which entry."""
    probe = _Probe(ex, func, table, limit)
    messages = []
    for i in range(len(ex.outputs)):
        if right[:, i].all():
            continue
        found = [  # a typical mistake in this entry alone
            message for (_, message), mutant, changes in zip(
                ex.mutants, table.mutants, table.changes, strict=True)
            if changes == {i} and _agree(student[:, i], mutant[:, i], table.scale[:, 0]).all()
        ]
        if found:
            messages.append(found[0])
            continue
        terms = _term_messages(ex, table, probe, i)
        if terms:
            messages += terms
            if ex.linear and any(m.endswith(" is wrong.") for m in terms):  # say more
                states = _state_messages(ex, table, probe, i)
                if states:
                    messages.append(f"{_entry(ex, i)} {states}.")
            continue
        message = ex.wrong_entry[i]
        states = _state_messages(ex, table, probe, i)
        if states:
            message += f" It {states}."
        message += _only_in_cases(ex, table, ~right[:, i])
        messages.append(message)
    return list(dict.fromkeys(messages))  # each message once, in order


def _entry(ex: _Exercise, i: int) -> str:
    return f"{ex.outputs[i]} ({ex.meanings[i]})"


def _only_in_cases(ex: _Exercise, table: _Table, wrong: np.ndarray) -> str:
    """' It is wrong only when ...' if the mistake shows up in some cases only."""
    cases = [c for c in dict.fromkeys(table.cases) if c]  # each case once, in order
    bad = [c for c in cases if any(wrong[k] for k, tc in enumerate(table.cases) if tc == c)]
    if not cases or len(bad) == len(cases) or len(bad) > 2:  # more would not help
        return ""
    these = "this case" if len(bad) == 1 else "these cases"
    return f" It is wrong only in {these}: {'; '.join(bad)}.{ex.case_hint}"


class _Probe:
    """Partial derivatives of the student's function, worked out only when needed.

    A partial derivative is estimated by a central difference,
    (f(p + h) - f(p - h)) / 2h, with the same h for the student's function, the
    reference and the typical mistakes, so the same function gives the same
    estimate. (The quarter-car models are linear, so there it is exact.)
    """

    def __init__(self, ex, func, table, limit) -> None:
        self.ex, self.func, self.table, self.limit = ex, func, table, limit
        self.cache: dict = {}

    def student(self, where: tuple) -> np.ndarray | None:
        if where not in self.cache:
            self.cache[where] = _partials(
                self.ex, self.table.samples, where, self._call_student
            )
        return self.cache[where]

    def _call_student(self, args):
        if time.perf_counter() > self.limit.deadline:
            return None
        values, problem = _run_student(self.ex, self.func, args, self.limit)
        if problem and problem[0] == "timeout":
            return None
        return np.full(len(self.ex.outputs), np.nan) if problem else _bad_as_nan(values)


def _shifted(args: tuple, where: tuple, step: float) -> tuple:
    """args with one parameter (where = (index,)) or one state entry (index, j) moved."""
    args = list(args)
    if len(where) == 1:
        args[where[0]] = args[where[0]] + step
    else:
        z = np.array(args[where[0]], dtype=float)
        z[where[1]] += step
        args[where[0]] = z
    return tuple(args)


def _partials(ex, samples, where, call) -> np.ndarray | None:
    """d(result)/d(one input) at every sample; None if the function ran out of time."""
    rows = []
    for args in samples:
        value = args[where[0]] if len(where) == 1 else args[where[0]][where[1]]
        h = 1e-3 * max(abs(float(value)), 1.0)
        up, down = call(_shifted(args, where, h)), call(_shifted(args, where, -h))
        if up is None or down is None:
            return None
        rows.append((up - down) / (2 * h))
    return np.array(rows)


@cache
def _trusted_partials(name: str, which: int, where: tuple) -> np.ndarray:
    """Partials of the reference (which = -1) or of typical mistake number `which`."""
    ex = _EXERCISES[name]
    func = ex.reference if which < 0 else ex.mutants[which][0]
    with _quietly():
        return _partials(ex, _table(name).samples, where, lambda a: _run_trusted(ex, func, a))


def _same_slope(a: np.ndarray, b: np.ndarray, scale) -> np.ndarray:
    """Where two partial derivatives agree (looser than results: they are estimates)."""
    return _agree(a, b, scale, rtol=1e-6, atol=1e-8)


def _term_messages(ex: _Exercise, table: _Table, probe: _Probe, i: int) -> list[str]:
    """Find the wrong terms of entry i: vary the parameter of each term (g, K, c, ...)."""
    messages = []
    for param, term in ex.terms:
        where = (ex.params.index(param),)
        ref = _trusted_partials(ex.name, -1, where)[:, i]
        theirs = probe.student(where)
        if theirs is None:
            return messages
        theirs = theirs[:, i]
        scale = 1 + np.max(np.abs(ref))
        if _same_slope(theirs, ref, scale).all():
            continue
        found = None
        for j, changes in enumerate(table.changes):  # a typical mistake in this entry alone
            mutant = _trusted_partials(ex.name, j, where)[:, i] if changes == {i} else None
            if mutant is not None and _same_slope(theirs, mutant, scale).all():
                found = ex.mutants[j][1]
                break
        if found is None:
            found = _term_phrase(ex, i, term, param, theirs, ref, scale)
            found += _only_in_cases(ex, table, ~_same_slope(theirs, ref, scale))
        messages.append(found)
    return messages


def _term_phrase(ex, i, term, param, theirs, ref, scale) -> str:
    entry = _entry(ex, i)
    if np.all(np.abs(ref) <= 1e-12 * scale):
        return f"{entry}: {term} does not belong in this equation."
    if _same_slope(theirs, 0 * ref, scale).all():
        return f"{entry}: {term} is missing (or {param} is missing from it)."
    if _same_slope(theirs, -ref, scale).all():
        return f"{entry}: {term} has the wrong sign."
    return f"{entry}: {term} is wrong."


def _state_messages(ex: _Exercise, table: _Table, probe: _Probe, i: int) -> str:
    """How entry i reacts wrongly to the state entries, e.g. 'should depend on ...'."""
    if "z" not in ex.params:
        return ""
    index = ex.params.index("z")
    groups: dict[str, list[str]] = {  # what is wrong -> the state entries it is wrong for
        "should not depend on": [], "should depend on": [],
        "reacts with the wrong sign to": [], "reacts wrongly to": [],
    }
    for j, state in enumerate(ex.states):
        ref = _trusted_partials(ex.name, -1, (index, j))[:, i]
        theirs = probe.student((index, j))
        if theirs is None:
            return ""
        theirs = theirs[:, i]
        scale = 1 + np.max(np.abs(ref))
        if _same_slope(theirs, ref, scale).all():
            continue
        if np.all(np.abs(ref) <= 1e-12 * scale):
            groups["should not depend on"].append(state)
        elif _same_slope(theirs, 0 * ref, scale).all():
            groups["should depend on"].append(state)
        elif _same_slope(theirs, -ref, scale).all():
            groups["reacts with the wrong sign to"].append(state)
        else:
            groups["reacts wrongly to"].append(state)
    return "; it ".join(f"{what} {_and(states)}" for what, states in groups.items() if states)


def _and(items: list[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def _needs_flattening(ex: _Exercise, func: Callable) -> bool:
    """True if an equation of motion returns a column (n, 1): the solver wants shape (n,)."""
    if "z" not in ex.params:
        return False
    with _quietly():
        args = _fresh(_table(ex.name).samples[0])
        limit = _TimeLimit(TIME_LIMIT)
        try:
            shape = np.shape(limit.call(func, args))
        except BaseException:
            return False
        finally:
            limit.close()
    return len(shape) != 1


def _flattened(func: Callable) -> Callable:
    def flat(*args):
        return np.asarray(func(*args), dtype=float).ravel()

    flat.__name__ = getattr(func, "__name__", "flat")
    flat.__doc__ = getattr(func, "__doc__", None)
    return flat


# --------------------------------------------------------------------------------------
# The exercises
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Exercise:
    """Everything the checker knows about one exercise."""

    name: str
    params: tuple[str, ...]  # the handout's inputs, in order
    outputs: tuple[str, ...]  # the names of the returned entries
    meanings: tuple[str, ...]  # what each returned entry is, in words
    returns: str  # the handout's return line, e.g. "return zdot"
    result: str  # what the function returns, in words
    reference: Callable
    samples: Callable[[], list]  # () -> [(args, case or None), ...]
    mutants: tuple = ()  # typical wrong answers: ((function, message), ...)
    terms: tuple = ()  # ((parameter, "the term with it"), ...)
    states: tuple = ()  # each state entry z[j], in words
    wrong_entry: tuple = ()  # the message when entry i is wrong and nothing more is known
    case_hint: str = ""  # added when an entry is wrong in some cases only
    order_note: str = ""  # added to the message about inputs in the wrong order
    tested: str = "random states, times and parameter sets"
    linear: bool = False  # a linear model: say how an entry reacts wrongly to the state


def _floats(values) -> list[float]:
    return [float(v) for v in values]


# --- Session 1: the pendulum ----------------------------------------------------------


def _pendulum_samples() -> list:
    rng = np.random.default_rng(101)
    samples = [
        ((10.0, np.array([1.0, 2.0]), 9.8, 1.0, 2.0, 3.0), None),  # the handout's check call
        ((0.0, np.array([np.pi / 6, 0.0]), 9.81, 3.0, 1.0, 1.0), None),  # Task 2's start
    ]
    for L, b in [(3.0, 1.0), (0.5, 1.0), (2.0, 1.0), (1.0, 5.0), (1.0, 10.0)]:  # Tasks 2, 4
        z = rng.uniform([-1.0, -3.0], [1.0, 3.0])
        samples.append(((float(rng.uniform(0, 10)), z, 9.81, L, b, 1.0), None))
    while len(samples) < 40:
        t, g, L, b, m = _floats(rng.uniform([0, 1, 0.2, 0.1, 0.2], [10, 25, 5, 10, 5]))
        z = rng.uniform([-3.0, -6.0], [3.0, 6.0])
        samples.append(((t, z, g, L, b, m), None))
    return samples


def _swing(z, g, L):  # the gravity term of the angular acceleration
    return -(g / L) * np.sin(z[0])


def _friction(z, L, b, m):  # the damping term of the angular acceleration
    return -(b / (m * L**2)) * z[1]


_DEGREES = ("The angle z1 is already in radians, and np.sin expects radians: do not convert "
            "it to degrees (or radians) before taking the sine.")

_PENDULUM_MUTANTS = (
    (lambda t, z, g, L, b, m: [z[1], -(g / L) * z[0] + _friction(z, L, b, m)],
     "The gravity term uses the angle θ itself: the small-angle approximation. The handout's "
     "model holds for large swings too, where gravity's moment grows with the sine of θ."),
    (lambda t, z, g, L, b, m: [z[1], -(g / L) * np.cos(z[0]) + _friction(z, L, b, m)],
     "The gravity term uses cos θ. Gravity's moment about the pivot is zero when the "
     "pendulum hangs straight down (θ = 0), so it must use the sine of the angle."),
    (lambda t, z, g, L, b, m: [z[1], -(g / L) * np.sin(z[0] * np.pi / 180)
                               + _friction(z, L, b, m)], _DEGREES),
    (lambda t, z, g, L, b, m: [z[1], -(g / L) * np.sin(z[0] * 180 / np.pi)
                               + _friction(z, L, b, m)], _DEGREES),
    (lambda t, z, g, L, b, m: [z[1], -_swing(z, g, L) + _friction(z, L, b, m)],
     "The gravity term has the wrong sign: gravity pulls the mass back towards the bottom, "
     "against the angle."),
    (lambda t, z, g, L, b, m: [z[1], -(L / g) * np.sin(z[0]) + _friction(z, L, b, m)],
     "In the gravity term g and L are the wrong way round: stronger gravity makes a pendulum "
     "swing faster, a longer rod makes it swing slower."),
    (lambda t, z, g, L, b, m: [z[1], -(g * L) * np.sin(z[0]) + _friction(z, L, b, m)],
     "The gravity term grows with the length L, but a longer pendulum swings more slowly: "
     "check where L goes."),
    (lambda t, z, g, L, b, m: [z[1], -(g / (m * L)) * np.sin(z[0]) + _friction(z, L, b, m)],
     "The gravity term depends on the mass m, but the mass cancels out of it: a heavy and a "
     "light pendulum of the same length swing alike."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - _friction(z, L, b, m)],
     "The damping (friction) term has the wrong sign: friction must slow the swing down, so "
     "it acts against the angular velocity."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - b / (m * L) * z[1]],
     "The damping term is divided by m·L. A moment is divided by the moment of inertia about "
     "the pivot, which for a point mass is its mass times the square of its distance."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - b / m * z[1]],
     "The damping term is divided by the mass m only. A moment is divided by the moment of "
     "inertia about the pivot, which also depends on the rod length L."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - b / L**2 * z[1]],
     "The damping term is not divided by the mass: the moment of inertia about the pivot "
     "depends on both m and L."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - b * z[1]],
     "The damping term is not divided by anything. b·θ̇ is the friction moment (in N·m); the "
     "angular acceleration is a moment divided by the moment of inertia."),
    (lambda t, z, g, L, b, m: [z[1], _swing(z, g, L) - b / m * L**2 * z[1]],
     "Operator precedence in the damping term: b/m*L**2 means (b/m)·L², so L² ends up on top "
     "of the fraction. Put the whole denominator in brackets."),
    (lambda t, z, g, L, b, m: [_swing(z, g, L) + _friction(z, L, b, m), z[1]],
     "The two entries are in the wrong order: zdot must list the derivatives in the order of "
     "the state z = [θ, θ̇]."),
    (lambda t, z, g, L, b, m: [z[0], -(g / L) * np.sin(z[1]) - b / (m * L**2) * z[0]],
     "You take the state entries the wrong way round: z[0] is the angle θ and z[1] the "
     "angular velocity θ̇."),
)

_PENDULUM = _Exercise(
    name="pendulum_eom",
    params=("t", "z", "g", "L", "b", "m"),
    outputs=("z1dot", "z2dot"),
    meanings=("the angular velocity", "the angular acceleration"),
    returns="return zdot",
    result="zdot with 2 numbers, [z1dot, z2dot]",
    reference=pendulum_eom,
    samples=_pendulum_samples,
    mutants=_PENDULUM_MUTANTS,
    terms=(("g", "the gravity term (the one with g)"), ("b", "the damping term (the one with b)")),
    states=("the angle θ (z1)", "the angular velocity θ̇ (z2)"),
    wrong_entry=(
        "z1dot is wrong: it is the rate of change of the angle θ, the angular velocity, "
        "which is already in the state z.",
        "z2dot (the angular acceleration) is wrong.",
    ),
)


# --- Session 2.1: the quarter car with one mass ---------------------------------------


def _quarter_1mass_samples() -> list:
    rng = np.random.default_rng(201)
    samples = [((10.0, np.array([1.0, 2.0]), 9.8, 1.0, 2.0, 3.0), None)]  # the check call
    for t in (0.0, 0.3, 1.7, 4.2, 7.5):  # the handout's parameters
        z = rng.uniform([-0.3, -1.5], [0.1, 1.5])
        samples.append(((t, z, 9.8, 440.0, 22000.0, 2800.0), None))
    while len(samples) < 40:
        t, g, m, K, c = _floats(rng.uniform([0, 1, 50, 5e3, 300], [10, 20, 1000, 8e4, 8e3]))
        z = rng.uniform([-0.5, -3.0], [0.5, 3.0])
        samples.append(((t, z, g, m, K, c), None))
    return samples


def _sine(t):  # the handout's road of Task 2.1: (y, ydot)
    return 0.1 * np.sin(np.pi * t), 0.1 * np.pi * np.cos(np.pi * t)


def _q1(t, z, g, m, K, c, spring=None, damper=None, gravity=None):
    """The one-mass model with some of its parts replaced (each None = the right one)."""
    y, ydot = _sine(t)
    spring = -(K / m) * (z[0] - y) if spring is None else spring
    damper = -(c / m) * (z[1] - ydot) if damper is None else damper
    gravity = -g if gravity is None else gravity
    return [z[1], gravity + spring + damper]


_QUARTER_1MASS_MUTANTS = (
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=(c / m) * (z[1] - _sine(t)[1])),
     "The damping term has the wrong sign: the damper resists the relative motion of body "
     "and road, so its force acts against the relative velocity."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=(K / m) * (z[0] - _sine(t)[0])),
     "The spring term has the wrong sign: when the body is above its place relative to the "
     "road, the spring pulls it back down (and pushes it up when compressed)."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, gravity=0.0),
     "Gravity is missing from the body's acceleration."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, gravity=g),
     "Gravity has the wrong sign: x is measured upwards, and gravity pulls the body down."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, gravity=-m * g),
     "Gravity appears as m·g in your acceleration. The weight m·g is a force: divided by the "
     "mass, it leaves just g."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=-(c / m) * (z[1] - _sine(t)[0])),
     "The damper uses the road height y. A damper reacts to velocities, so it needs the "
     "road's velocity ydot."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * (z[0] - _sine(t)[1])),
     "The spring uses the road's velocity ydot. A spring reacts to positions, so it needs "
     "the road height y."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * (z[0] - _sine(t)[1]),
                                  damper=-(c / m) * (z[1] - _sine(t)[0])),
     "y and ydot are swapped: the spring needs the road height y, the damper the road's "
     "velocity ydot."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * z[0]),
     "The spring term ignores the road height y: the spring is stretched by the difference "
     "between the body's position and the road's."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=-(c / m) * z[1]),
     "The damping term ignores the road's velocity ydot: the damper reacts to the difference "
     "between the body's velocity and the road's."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * z[0],
                                  damper=-(c / m) * z[1]),
     "The road is missing: spring and damper stand on the road, so they act on the "
     "difference between the body's and the road's position and velocity."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-K * (z[0] - _sine(t)[0])),
     "The spring term is not divided by the mass m: Newton's law gives the acceleration as "
     "force divided by mass."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / c) * (z[0] - _sine(t)[0])),
     "The spring term is divided by c; like every force here, it must be divided by the "
     "mass m."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=-c * (z[1] - _sine(t)[1])),
     "The damping term is not divided by the mass m: Newton's law gives the acceleration as "
     "force divided by mass."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=-(c / K) * (z[1] - _sine(t)[1])),
     "The damping term is divided by K; like every force here, it must be divided by the "
     "mass m."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(c / m) * (z[0] - _sine(t)[0]),
                                  damper=-(K / m) * (z[1] - _sine(t)[1])),
     "K and c are swapped: the stiffness K goes with the spring's stretch (positions), the "
     "damping coefficient c with the velocities."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * z[0] - _sine(t)[0],
                                  damper=-(c / m) * z[1] - _sine(t)[1]),
     "Brackets are missing: K/m*z1 - y subtracts y on its own. The spring acts on the "
     "difference between body and road as a whole, so put that difference in brackets (the "
     "same for the damper)."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, damper=-(c / m) * (
        z[1] - 0.1 * np.cos(np.pi * t))),
     "The road's velocity ydot is not the time derivative of the road height "
     "y = 0.1 sin(πt): differentiate again, with the chain rule."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c, spring=-(K / m) * (z[0] - 0.1 * np.sin(t)),
                                  damper=-(c / m) * (z[1] - 0.1 * np.cos(t))),
     "The road is not the handout's: y = 0.1 sin(πt), with ydot its time derivative."),
    (lambda t, z, g, m, K, c: _q1(t, z, g, m, K, c)[::-1],
     "The two entries are in the wrong order: zdot must follow the state z = [x, ẋ]."),
)

_QUARTER_1MASS = _Exercise(
    name="quarter_1mass_eom",
    params=("t", "z", "g", "m", "K", "c"),
    outputs=("z1dot", "z2dot"),
    meanings=("the body's velocity", "the body's acceleration"),
    returns="return zdot",
    result="zdot with 2 numbers, [z1dot, z2dot]",
    reference=quarter_1mass_eom,
    samples=_quarter_1mass_samples,
    mutants=_QUARTER_1MASS_MUTANTS,
    terms=(("g", "gravity"), ("K", "the spring term (the one with K)"),
           ("c", "the damping term (the one with c)")),
    states=("the body's position (z1)", "the body's velocity (z2)"),
    wrong_entry=(
        "z1dot is wrong: it is the rate of change of the body's position x, the body's "
        "velocity, which is already in the state z.",
        "z2dot (the body's acceleration) is wrong.",
    ),
    linear=True,
)


# --- Session 2.1: where the one-mass body comes to rest -------------------------------


def _equilibrium_samples() -> list:
    rng = np.random.default_rng(251)
    samples = [((9.8, 440.0, 22000.0), None), ((9.81, 440.0, 22000.0), None)]  # the handout
    while len(samples) < 40:
        samples.append((tuple(_floats(rng.uniform([1, 50, 5e3], [20, 1000, 8e4]))), None))
    return samples


_FIXED_G = ("You use a fixed number for g: use the input g (the handout uses 9.8 in Task 2.1 "
            "and 9.81 elsewhere).")

_EQUILIBRIUM_MUTANTS = (
    (lambda g, m, K: m * g / K,
     "The rest position has the wrong sign: x is measured upwards, and the body's weight "
     "compresses the spring, so the body rests below zero."),
    (lambda g, m, K: -K / (m * g),
     "Upside down: a heavier body should sink further, and a stiffer spring less."),
    (lambda g, m, K: -g / K, "The mass m is missing: a heavier body sinks further."),
    (lambda g, m, K: -m / K,
     "Gravity g is missing: the body sinks under its weight, which depends on g."),
    (lambda g, m, K: -m * g, "The stiffness K is missing: a stiffer spring sinks less."),
    (lambda g, m, K: -m * g * K,
     "A stiffer spring should make the body sink less, not more: check where K goes."),
    (lambda g, m, K: -m * 9.81 / K, _FIXED_G),
    (lambda g, m, K: -m * 9.8 / K, _FIXED_G),
    (lambda g, m, K: -100 * m * g / K,
     "Your rest position is in centimetres (×100); the handout works in metres."),
    (lambda g, m, K: 0.0,
     "x = 0 is where the spring has its free length; gravity makes the body sink below it."),
)

_EQUILIBRIUM_1MASS = _Exercise(
    name="static_equilibrium_1mass",
    params=("g", "m", "K"),
    outputs=("x_rest",),
    meanings=("the body's rest position",),
    returns="return x_rest",
    result="the rest position, one number",
    reference=static_equilibrium_1mass,
    samples=_equilibrium_samples,
    mutants=_EQUILIBRIUM_MUTANTS,
    wrong_entry=("x_rest (the body's rest position) is wrong: at rest, the spring's force "
                 "balances the body's weight.",),
    tested="masses, stiffnesses and values of g",
)


# --- Session 2.2: the quarter car with two masses -------------------------------------

_BEFORE_STEP, _AFTER_STEP = "before the road step, t ≤ 2 s", "after the road step, t > 2 s"


def _quarter_2mass_samples() -> list:
    rng = np.random.default_rng(301)
    handout = (9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0)  # g, mu, ms, K, kt, c
    samples = [((10.0, np.array([1.0, 2.0, 3.0, 4.0]), 9.8, 1.0, 2.0, 3.0, 4.0, 5.0),
                _AFTER_STEP)]  # the handout's check call
    for t in (0.0, 1.0, 1.9, 2.1, 3.0, 8.0):
        z = rng.uniform([-0.3, -1.0, -0.1, -2.0], [0.2, 1.0, 0.2, 2.0])
        samples.append(((t, z, *handout), _BEFORE_STEP if t <= 2 else _AFTER_STEP))
    while len(samples) < 40:
        after = len(samples) % 2 == 0
        t = float(rng.uniform(2.05, 10.0) if after else rng.uniform(0.05, 1.95))
        z = rng.uniform([-0.4, -3.0, -0.4, -3.0], [0.4, 3.0, 0.4, 3.0])
        g, mu, ms, K, kt, c = _floats(
            rng.uniform([1, 20, 200, 1e4, 1e5, 500], [20, 100, 800, 5e4, 3e5, 5e3])
        )
        samples.append(((t, z, g, mu, ms, K, kt, c), _AFTER_STEP if after else _BEFORE_STEP))
    return samples


def _step(t):  # the handout's road of Task 2.2
    return 0.0 if t <= 2 else 0.15


def _body(z, g, ms, K, c):  # the body's acceleration, Eq. 2.9
    return -g - (K / ms) * (z[0] - z[2]) - (c / ms) * (z[1] - z[3])


def _q2(t, z, g, mu, ms, K, kt, c, *, body=None, z3dot=None, wheel_mass=None, spring=None,
        damper=None, tyre=None, gravity=None, y=None):
    """The two-mass model with some of its parts replaced (each None = the right one).

    spring, damper and tyre are the forces on the wheel; the wheel's
    acceleration is their sum divided by wheel_mass, plus gravity.
    """
    y = _step(t) if y is None else y
    spring = K * (z[0] - z[2]) if spring is None else spring
    damper = c * (z[1] - z[3]) if damper is None else damper
    tyre = -kt * (z[2] - y) if tyre is None else tyre
    wheel_mass = mu if wheel_mass is None else wheel_mass
    gravity = -g if gravity is None else gravity
    body = _body(z, g, ms, K, c) if body is None else body
    z3dot = z[3] if z3dot is None else z3dot
    return [z[1], body, z3dot, gravity + (tyre + spring + damper) / wheel_mass]


def _body_with(z, g, ms, K, c, *, spring=None, damper=None, gravity=None, mass=None):
    """The body's acceleration with some of its parts replaced."""
    spring = -K * (z[0] - z[2]) if spring is None else spring
    damper = -c * (z[1] - z[3]) if damper is None else damper
    gravity = -g if gravity is None else gravity
    mass = ms if mass is None else mass
    return gravity + (spring + damper) / mass


_WHEEL_SPRING_SIGN = (
    "The suspension spring term in the wheel's equation has the wrong sign: the spring "
    "pushes the wheel with the opposite of the force it puts on the body (Newton's third law)."
)

_QUARTER_2MASS_MUTANTS = (
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, wheel_mass=ms),
     "The wheel's equation is divided by ms, the body's mass: the wheel's acceleration is "
     "the force on the wheel divided by the wheel's mass mu."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, wheel_mass=1.0),
     "The forces in the wheel's equation are not divided by the wheel's mass mu."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body(
        z, g, mu, K, c), wheel_mass=ms),
     "The two masses are swapped: the body (xs) has mass ms and the wheel (xu) mass mu. "
     "Careful: the handout's inputs list mu before ms."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, tyre=0.0),
     "The tyre term is missing from the wheel's equation: the tyre is a stiff spring between "
     "the road and the wheel."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                           tyre=-kt * (z[0] - _step(t))),
     "The tyre term uses the body's position xs (z1). The tyre is squeezed between the road "
     "and the wheel, so it needs the wheel's position xu (z3)."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                           tyre=kt * (z[2] - _step(t))),
     "The tyre term has the wrong sign: a compressed tyre pushes the wheel up."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                           spring=-K * (z[0] - z[2])), _WHEEL_SPRING_SIGN),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                           damper=-c * (z[1] - z[3])),
     "The damping term in the wheel's equation has the wrong sign: the damper pushes the "
     "wheel with the opposite of the force it puts on the body (Newton's third law)."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, spring=-K * (
        z[0] - z[2]), damper=-c * (z[1] - z[3])),
     "The suspension forces on the wheel have the wrong sign: the suspension pushes the "
     "wheel with the opposite of the force it puts on the body (Newton's third law)."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, gravity=0.0),
     "Gravity is missing from the wheel's acceleration."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, gravity=g),
     "Gravity has the wrong sign in the wheel's acceleration: positions are measured upwards, "
     "and gravity pulls down."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c,
                                           gravity=-g - (c / ms) * (z[1] - z[3])),
     "z4dot has an extra damping term divided by ms. That term is a misprint in the first "
     "line of the handout's Eq. 2.11 (an erratum): the vector form, Eq. 2.12, is right."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, z3dot=z[1]),
     "z3dot uses the body's velocity. z3 is the wheel's position, so z3dot is the wheel's "
     "velocity, which is already in the state z."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, damper=c * (z[1] - z[3]))),
     "In the body's equation the damping term has the wrong sign: the damper resists the "
     "relative motion of body and wheel."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, spring=K * (z[0] - z[2]))),
     "In the body's equation the spring term has the wrong sign: a stretched suspension "
     "spring pulls the body back down towards the wheel."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, gravity=0.0)),
     "Gravity is missing from the body's acceleration."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, gravity=g)),
     "Gravity has the wrong sign in the body's acceleration: positions are measured upwards, "
     "and gravity pulls down."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, mass=1.0)),
     "The forces in the body's equation are not divided by the body's mass ms."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, mass=mu)),
     "The body's equation is divided by mu, the wheel's mass: the body's acceleration needs "
     "the body's mass ms."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, spring=-K * z[0])),
     "The body's spring term uses only the body's position: the suspension spring is "
     "stretched by the difference between the body's and the wheel's positions."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, body=_body_with(
        z, g, ms, K, c, damper=-c * z[1])),
     "The body's damping term uses only the body's velocity: the damper reacts to the "
     "difference between the body's and the wheel's velocities."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=0.15),
     "The road step is at the wrong time: the road is flat (y = 0) up to t = 2 s and steps "
     "up after that."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=0.1 * (t > 2)),
     "The road step has the wrong height: the handout's step is 0.15 m."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=0.0),
     "The road never steps up, or the tyre term ignores it: y must become 0.15 m after "
     "t = 2 s, and the tyre is squeezed between the road and the wheel."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=0.15 * (t <= 2)),
     "The road step is the wrong way round: y = 0 up to t = 2 s and 0.15 m after."),
    (lambda t, z, g, mu, ms, K, kt, c: _q2(t, z, g, mu, ms, K, kt, c, y=_sine(t)[0]),
     "This is the sine road of Task 2.1: the two-mass model of Task 2.2 runs on the step "
     "road (0.15 m after t = 2 s)."),
    (lambda t, z, g, mu, ms, K, kt, c: [
        z[1], z[3], _body(z, g, ms, K, c), _q2(t, z, g, mu, ms, K, kt, c)[3]],
     "The entries are in the wrong order: zdot must follow the state z = [xs, ẋs, xu, ẋu]."),
)

_QUARTER_2MASS = _Exercise(
    name="quarter_2mass_eom",
    params=("t", "z", "g", "mu", "ms", "K", "kt", "c"),
    outputs=("z1dot", "z2dot", "z3dot", "z4dot"),
    meanings=("the body's velocity", "the body's acceleration", "the wheel's velocity",
              "the wheel's acceleration"),
    returns="return zdot",
    result="zdot with 4 numbers, [z1dot, z2dot, z3dot, z4dot]",
    reference=quarter_2mass_eom,
    samples=_quarter_2mass_samples,
    mutants=_QUARTER_2MASS_MUTANTS,
    terms=(("g", "gravity"), ("K", "the suspension spring term (the one with K)"),
           ("c", "the damping term (the one with c)"), ("kt", "the tyre term (the one with kt)")),
    states=("the body's position xs (z1)", "the body's velocity (z2)",
            "the wheel's position xu (z3)", "the wheel's velocity (z4)"),
    wrong_entry=(
        "z1dot is wrong: it is the rate of change of the body's position xs, the body's "
        "velocity, which is already in the state z.",
        "z2dot (the body's acceleration) is wrong.",
        "z3dot is wrong: it is the rate of change of the wheel's position xu, the wheel's "
        "velocity, which is already in the state z.",
        "z4dot (the wheel's acceleration) is wrong.",
    ),
    case_hint=" Check the road height y.",
    order_note=" (Note that the handout lists the wheel's mass mu before the body's ms.)",
    linear=True,
)


# --- Session 3: the slip ratio --------------------------------------------------------

_STILL = "standing still, Vx = 0 and omega = 0"
_ROLLING = "rolling freely, Vx = omega·R"
_OPPOSITE = "the wheel turns the opposite way to the car"
_SPINNING_AT_REST = "the car stands still while the wheel turns, Vx = 0"
_LOCKED = "a locked wheel on a moving car, omega = 0"
_BRAKING = "braking: the car is faster than the wheel's rim, |Vx| > |omega·R|"
_SPINNING = "wheel spin: the wheel's rim is faster than the car, |omega·R| > |Vx|"


def _slip_case(Vx: float, omega: float, R: float) -> str:
    wR = omega * R
    if Vx == 0 and omega == 0:
        return _STILL
    if Vx == wR:
        return _ROLLING
    if Vx * omega < 0:
        return _OPPOSITE
    if Vx == 0:
        return _SPINNING_AT_REST
    if omega == 0:
        return _LOCKED
    return _BRAKING if abs(Vx) > abs(wR) else _SPINNING


def _slip_inputs() -> list[tuple[float, float, float]]:
    rng = np.random.default_rng(401)
    inputs = [
        (0.0, 0.0, 0.3), (5.0, 20.0, 0.25), (-5.0, -20.0, 0.25),  # standstill, rolling
        (5.0, -20.0, 0.25), (-5.0, 20.0, 0.25),  # equal magnitudes, opposite signs
        (12.0, -3.0, 0.3), (-8.0, 15.0, 0.3), (20.0, -100.0, 0.3), (-2.0, 50.0, 0.3),
        (0.0, 10.0, 0.3), (0.0, -10.0, 0.3), (10.0, 0.0, 0.3), (-10.0, 0.0, 0.3),
        (20.0, 50.0, 0.3), (-20.0, -50.0, 0.3), (10.0, 50.0, 0.3), (-10.0, -50.0, 0.3),
        (100 / 3.6, 100 / 3.6 / 0.3, 0.3),  # the start of Task 3.2
    ]
    while len(inputs) < 40:
        Vx, omega, R = _floats(rng.uniform([-40, -150, 0.2], [40, 150, 0.5]))
        inputs.append((Vx, omega, R))
    return inputs


def _slip_samples() -> list:
    return [(args, _slip_case(*args)) for args in _slip_inputs()]


def _slip_opposite_over_rim(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(wR)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_opposite_over_larger(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_no_zero_case(Vx, omega, R):
    wR = omega * R
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / max(abs(Vx), abs(wR))


def _slip_always_over_speed(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / abs(Vx)


def _slip_always_over_rim(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    return (Vx - wR) / abs(wR)


def _slip_over_smaller(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / abs(Vx)
    return (Vx - wR) / min(abs(Vx), abs(wR))


def _slip_without_abs(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0:
        return (Vx - wR) / Vx
    return (Vx - wR) / (Vx if abs(Vx) >= abs(wR) else wR)


def _slip_printed_formula(Vx, omega, R):
    wR = omega * R
    if Vx == wR:
        return 0.0
    if Vx * omega < 0 or abs(Vx) >= abs(wR):
        return (Vx - wR) / abs(Vx)
    return wR / Vx - 1  # the handout's printed second line, garbled


def _slip_first_line_only(Vx, omega, R):
    return 1 - omega * R / Vx


def _slip(Vx, omega, R):
    return slip_ratio(float(Vx), float(omega), R)


_SLIP_MUTANTS = (
    (_slip_opposite_over_rim,
     "When the wheel turns the opposite way to the car (Vx and omega of opposite signs), the "
     "handout divides by the car's speed |Vx|, not by the wheel's rim speed |omega·R|."),
    (_slip_opposite_over_larger,
     "When the wheel turns the opposite way to the car (Vx and omega of opposite signs), the "
     "handout always divides by the car's speed |Vx|, even when the rim speed is larger."),
    (_slip_no_zero_case,
     "At standstill (Vx = 0 and omega = 0) your function divides 0 by 0. The handout sets the "
     "slip to 0 whenever the wheel rolls with the car (Vx equal to omega·R), and that "
     "includes standing still."),
    (_slip_always_over_speed,
     "You always divide by the car's speed |Vx|. When the wheel's rim is faster than the car "
     "(|omega·R| > |Vx|: wheel spin, or a car at rest with a turning wheel) the handout "
     "divides by |omega·R|."),
    (_slip_always_over_rim,
     "You always divide by the wheel's rim speed |omega·R|. When the car is faster than the "
     "rim (|Vx| > |omega·R|: braking, a locked wheel) or the wheel turns the other way, the "
     "handout divides by |Vx|."),
    (lambda Vx, omega, R: -_slip(Vx, omega, R),
     "The slip ratio has the wrong sign: it is positive when the wheel's rim is slower than "
     "the car (braking) and negative when it is faster (driving)."),
    (lambda Vx, omega, R: _slip(Vx, omega, 1.0),
     "Compare the car's speed Vx with the wheel's rim speed omega·R (in m/s), not with omega "
     "(in rad/s)."),
    (lambda Vx, omega, R: 100 * _slip(Vx, omega, R),
     "Your slip ratio is a percentage (×100); the handout's is a plain ratio."),
    (_slip_over_smaller,
     "You divide by the smaller of |Vx| and |omega·R|; the handout divides by the larger "
     "one, so that the slip stays between −1 and 1 while the wheel turns the right way."),
    (_slip_without_abs,
     "Divide by the size of the speed (use abs): driving backwards (negative speeds) must "
     "not flip the sign of the slip."),
    (_slip_printed_formula,
     "When the wheel's rim is faster than the car (|omega·R| > |Vx|) you follow the "
     "handout's printed formula, which is garbled there: the handout's code divides by "
     "|omega·R| in that case."),
    (_slip_first_line_only,
     "You use the first line of the printed formula in every case. The handout's code has "
     "several cases: which speed it divides by depends on which is larger and on the "
     "directions, and the slip is 0 when the wheel rolls with the car."),
)

_SLIP_RATIO = _Exercise(
    name="slip_ratio",
    params=("Vx", "omega", "R"),
    outputs=("sx",),
    meanings=("the slip ratio",),
    returns="return sx",
    result="the slip ratio sx, one number",
    reference=slip_ratio,
    samples=_slip_samples,
    mutants=_SLIP_MUTANTS,
    wrong_entry=("The slip ratio sx is wrong.",),
    case_hint=" Check that case of your if/elif chain.",
    tested="speeds covering every case of the slip ratio",
)


# --- Session 3: the wheel and the car -------------------------------------------------


def _tyre_samples() -> list:
    rng = np.random.default_rng(501)
    V0 = 100 / 3.6
    handout = (300.0, 1.0, 0.3, 0.18, 1.5, 3000.0)  # m, J, R, B, C, D
    states = [(0.0, 0.0, 0.0), (50.0, V0, V0 / 0.3), (5.0, 10.0, 20.0), (5.0, 5.0, 60.0),
              (70.0, 2.0, -8.0), (3.0, 0.0, 30.0), (90.0, 12.0, 0.0), (80.0, -3.0, -30.0)]
    samples = [((10.0, np.array([1.0, 2.0, 3.0]), 100.0, 1.0, 2.0, 3.0, 4.0, 5.0, 400.0), None)]
    for k, state in enumerate(states):
        samples.append(((float(k), np.array(state), *handout, 500.0 if k % 2 else -300.0), None))
    while len(samples) < 40:
        t, x, Vx, omega = _floats(rng.uniform([0, 0, -30, -120], [10, 200, 30, 120]))
        m, J, R, B, C, D = _floats(rng.uniform([50, 0.3, 0.2, 0.1, 1, 500],
                                               [500, 3, 0.5, 12, 2, 6000]))
        T = float(rng.choice([-1, 1]) * rng.uniform(50, 1000))
        if len(samples) % 4 == 0:  # some states exactly on the slip formula's special cases
            omega = [Vx / R, 0.0, -omega][len(samples) % 3]
        samples.append(((t, np.array([x, Vx, omega]), m, J, R, B, C, D, T), None))
    return [(args, _slip_case(args[1][1], args[1][2], args[4])) for args, _ in samples]


def _fx(z, R, B, C, D, slip=None):  # the tyre force from the Magic Formula
    sx = (slip or _slip)(z[1], z[2], R)
    return -D * np.sin(C * np.arctan(B * sx))


def _wheel(z, m, J, R, T, fx):  # the handout's Eq. 3.9 for a given tyre force
    return [z[1], fx / m, T / J - (R / J) * fx]


_ARCTAN = ("tan⁻¹ in the handout's Magic Formula is the inverse tangent, arctan "
           "(np.arctan), not tan or 1/tan.")
_ORDER = "The entries are in the wrong order: zdot must follow the state z = [x, Vx, omega]."

_TYRE_MUTANTS = (
    (lambda t, z, m, J, R, B, C, D, T: _wheel(z, m, J, R, T, -_fx(z, R, B, C, D)),
     "The tyre force (or the slip ratio) has the wrong sign: with positive slip (braking: "
     "the wheel's rim slower than the car) the tyre force must slow the car down."),
    (lambda t, z, m, J, R, B, C, D, T: _wheel(z, m, J, R, T, -D * np.cos(
        C * np.arctan(B * _slip(z[1], z[2], R)))),
     "The tyre force is not zero at zero slip, but a tyre that rolls freely carries no "
     "longitudinal force: check the outer function of the Magic Formula (cos where sin "
     "belongs?)."),
    (lambda t, z, m, J, R, B, C, D, T: _wheel(z, m, J, R, T, -D * np.sin(
        C * np.tan(B * _slip(z[1], z[2], R)))), _ARCTAN),
    (lambda t, z, m, J, R, B, C, D, T: _wheel(z, m, J, R, T, -D * np.sin(
        C / np.tan(B * _slip(z[1], z[2], R)))), _ARCTAN),
    (lambda t, z, m, J, R, B, C, D, T: _wheel(z, m, J, R, T, -D * np.sin(
        C * np.arctan(_slip(z[1], z[2], R)))),
     "The stiffness factor B is missing from the Magic Formula."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / m,
                                        T / J - _fx(z, R, B, C, D) / J],
     "The tyre force's moment on the wheel is missing the radius R: a force at the rim "
     "turns the wheel with force × radius."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / m,
                                        T / J + R * _fx(z, R, B, C, D) / J],
     "The tyre force's moment on the wheel has the wrong sign: the force that pushes the car "
     "forward holds the wheel back (Newton's third law)."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D),
                                        T / J - R * _fx(z, R, B, C, D) / J],
     "Vxdot is not divided by the mass m: the car's acceleration is the tyre force divided "
     "by the mass."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / J,
                                        T / J - R * _fx(z, R, B, C, D) / J],
     "Vxdot is divided by J; the car's acceleration is the tyre force divided by the mass m."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / m,
                                        T / m - R * _fx(z, R, B, C, D) / m],
     "The wheel's equation is divided by m; the wheel's angular acceleration is the moment "
     "divided by the wheel's moment of inertia J."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / m,
                                        T - R * _fx(z, R, B, C, D) / J],
     "The torque T is not divided by the wheel's moment of inertia J."),
    (lambda t, z, m, J, R, B, C, D, T: [z[1], _fx(z, R, B, C, D) / m,
                                        -R * _fx(z, R, B, C, D) / J],
     "The drive/brake torque T is missing from the wheel's equation."),
    (lambda t, z, m, J, R, B, C, D, T: [z[0], *_wheel(z, m, J, R, T, _fx(z, R, B, C, D))[1:]],
     "xdot is wrong: the rate of change of the distance x is the car's speed Vx, which is "
     "already in the state z."),
    (lambda t, z, m, J, R, B, C, D, T: [
        _wheel(z, m, J, R, T, _fx(z, R, B, C, D))[i] for i in (0, 2, 1)], _ORDER),
    (lambda t, z, m, J, R, B, C, D, T: [
        _wheel(z, m, J, R, T, _fx(z, R, B, C, D))[i] for i in (1, 0, 2)], _ORDER),
    *(
        (lambda t, z, m, J, R, B, C, D, T, slip=slip: _wheel(
            z, m, J, R, T, _fx(z, R, B, C, D, slip=slip)),
         "The slip ratio in your function is not right. " + message)
        for slip, message in _SLIP_MUTANTS
        if "wrong sign" not in message  # that one is the tyre force's wrong sign above
    ),
)

_TYRE_FORCES = _Exercise(
    name="tyre_forces_eom",
    params=("t", "z", "m", "J", "R", "B", "C", "D", "T"),
    outputs=("xdot", "Vxdot", "omegadot"),
    meanings=("the car's speed", "the car's acceleration", "the wheel's angular acceleration"),
    returns="return zdot",
    result="zdot with 3 numbers, [xdot, Vxdot, omegadot]",
    reference=tyre_forces_eom,
    samples=_tyre_samples,
    mutants=_TYRE_MUTANTS,
    terms=(("D", "the tyre force fx (the one with D)"), ("T", "the torque term (the one with T)")),
    states=("the distance x (z1)", "the speed Vx (z2)", "the wheel speed omega (z3)"),
    wrong_entry=(
        "xdot is wrong: the rate of change of the distance x is the car's speed Vx, which is "
        "already in the state z.",
        "Vxdot (the car's acceleration) is wrong.",
        "omegadot (the wheel's angular acceleration) is wrong.",
    ),
    case_hint=" Check that case of your slip ratio.",
)


# --- Session 3: where the car stops ---------------------------------------------------

_CROSSES = "Vx crosses zero between two samples"
_EXACT_ZERO = "one sample has Vx exactly 0"
_TWO_DIPS = "Vx dips below zero twice"
_STAYS_ZERO = "Vx reaches exactly 0 and stays 0"
_AT_THE_END = "Vx turns negative only at the last sample"


def _stop_samples() -> list:
    rng = np.random.default_rng(601)
    samples = []
    for k in range(40):
        kind = [_CROSSES, _EXACT_ZERO, _TWO_DIPS, _STAYS_ZERO, _AT_THE_END][k % 5]
        n = int(rng.integers(20, 40))
        t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.8, n - 1))])
        t += float(rng.uniform(0, 3)) if k % 3 else 0.0
        slope = float(rng.uniform(0.5, 3.0))

        def between(j, t=t):  # a time strictly between samples j - 1 and j
            return t[j - 1] + float(rng.uniform(0.2, 0.8)) * (t[j] - t[j - 1])

        if kind == _CROSSES:
            Vx = slope * (between(int(rng.integers(2, n - 1))) - t)
        elif kind == _EXACT_ZERO:
            Vx = slope * (t[int(rng.integers(2, n - 1))] - t)
        elif kind == _TWO_DIPS:
            j = np.sort(rng.choice(np.arange(2, n - 1, 3), 4, replace=False))
            Vx = np.prod([t - between(i) for i in j], axis=0)
            Vx *= 10 / np.max(np.abs(Vx))
        elif kind == _STAYS_ZERO:
            Vx = np.maximum(slope * (t[int(rng.integers(2, n - 1))] - t), 0.0)
        else:
            Vx = slope * (between(n - 1) - t)
        steps = 0.5 * (Vx[1:] + Vx[:-1]) * np.diff(t)  # the distance: trapezoidal rule
        x = float(rng.uniform(0, 5)) + np.concatenate([[0.0], np.cumsum(steps)])
        samples.append(((t, x, Vx), kind))
    return samples


def _first(mask) -> int:
    return int(np.flatnonzero(mask)[0])


def _stop_bracket(t, x, Vx, k):  # the midpoint of samples k - 1 and k
    return (t[k - 1] + t[k]) / 2, (x[k - 1] + x[k]) / 2


def _stop_with(t, x, Vx, *, at_zero=None, bracket=None):
    """The handout's logic, with the exact-zero or the bracket part replaced."""
    if np.any(Vx == 0):
        k = _first(Vx == 0)
        return (t[k], x[k]) if at_zero is None else at_zero(t, x, Vx, k)
    k = _first(Vx < 0)
    return _stop_bracket(t, x, Vx, k) if bracket is None else bracket(t, x, Vx, k)


def _stop_last_zero_or_negative(t, x, Vx):
    if np.any(Vx == 0):
        k = int(np.flatnonzero(Vx == 0)[-1])
        return t[k], x[k]
    return _stop_bracket(t, x, Vx, int(np.flatnonzero(Vx < 0)[-1]))


def _stop_last_crossing(t, x, Vx):
    if np.any(Vx == 0):
        return _stop_with(t, x, Vx)
    crossings = np.flatnonzero((Vx[1:] < 0) & (Vx[:-1] >= 0)) + 1
    return _stop_bracket(t, x, Vx, int(crossings[-1]))


def _stop_interpolated(t, x, Vx):
    if np.any(Vx == 0):
        return _stop_with(t, x, Vx)
    k = _first(Vx < 0)
    share = Vx[k - 1] / (Vx[k - 1] - Vx[k])
    return t[k - 1] + share * (t[k] - t[k - 1]), x[k - 1] + share * (x[k] - x[k - 1])


_LAST = ("You use the last crossing (or the last sample with Vx ≤ 0); the handout uses the "
         "first one, when the car first comes to a stop.")
_NO_MIDPOINT_AT_ZERO = ("When a sample has Vx exactly 0, the handout takes that sample itself, "
                        "without a midpoint.")

_STOP_MUTANTS = (
    (lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: (t[k], x[k])),
     "You return the first sample with Vx < 0. The handout takes the midpoint between that "
     "sample and the one before it: the car stopped somewhere in between."),
    (lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: (t[k - 1], x[k - 1])),
     "You return the last sample before Vx turns negative. The handout takes the midpoint "
     "between that sample and the first negative one: the car stopped somewhere in between."),
    (lambda t, x, Vx: (
        _stop_with(np.arange(len(t)), x, Vx)[0], _stop_with(np.arange(len(t)), x, Vx)[0]),
     "Your results are sample numbers (indices), not a time and a distance: look them up in "
     "t and x."),
    (lambda t, x, Vx: (_stop_with(np.arange(len(t)), x, Vx)[0], _stop_with(t, x, Vx)[1]),
     "t_stop is a sample number (an index), not a time: look the time up in t."),
    (_stop_last_zero_or_negative, _LAST),
    (_stop_last_crossing, _LAST),
    (lambda t, x, Vx: _stop_bracket(t, x, Vx, _first(Vx < 0)), _NO_MIDPOINT_AT_ZERO),
    (lambda t, x, Vx: _stop_bracket(t, x, Vx, _first(Vx <= 0)), _NO_MIDPOINT_AT_ZERO),
    (lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: _stop_bracket(
        t, x, Vx, k + 1)),
     "Your bracket is one sample too late: the car stops between the last sample with "
     "Vx > 0 and the first with Vx < 0."),
    (lambda t, x, Vx: _stop_with(t, x, Vx, bracket=lambda t, x, Vx, k: _stop_bracket(
        t, x, Vx, k - 1)),
     "Your bracket is one sample too early (a MATLAB-to-Python index shift?): the car stops "
     "between the last sample with Vx > 0 and the first with Vx < 0."),
    (lambda t, x, Vx: _stop_with(t, x, Vx)[::-1],
     "The two results are swapped: return t_stop first, then x_stop."),
    (lambda t, x, Vx: (t[np.argmin(np.abs(Vx))], x[np.argmin(np.abs(Vx))]),
     "You take the sample where |Vx| is smallest; the handout looks for the first sample "
     "with Vx exactly 0, or else the first with Vx < 0."),
    (_stop_interpolated,
     "You interpolate the zero crossing linearly. That is more accurate, but this exercise "
     "is the handout's logic: the midpoint of the two samples around the crossing."),
)

_HANDOUT_STOP = _Exercise(
    name="handout_stop",
    params=("t", "x", "Vx"),
    outputs=("t_stop", "x_stop"),
    meanings=("the stopping time", "the stopping distance"),
    returns="return t_stop, x_stop",
    result="two numbers, t_stop and x_stop",
    reference=handout_stop,
    samples=_stop_samples,
    mutants=_STOP_MUTANTS,
    wrong_entry=(
        "t_stop is wrong.",
        "x_stop is wrong: it should be the position at the same sample (or pair of samples) "
        "as t_stop.",
    ),
    tested="braking runs (crossings between samples, exact zeros, two dips)",
)


_EXERCISES = {ex.name: ex for ex in (_PENDULUM, _QUARTER_1MASS, _EQUILIBRIUM_1MASS,
                                     _QUARTER_2MASS, _SLIP_RATIO, _TYRE_FORCES, _HANDOUT_STOP)}
EXERCISES = tuple(_EXERCISES)


def _exercise(name: str) -> _Exercise:
    if name not in _EXERCISES:
        close = difflib.get_close_matches(str(name), EXERCISES, n=1)
        hint = f" Did you mean {close[0]!r}?" if close else ""
        raise ValueError(
            f"unknown exercise {name!r}.{hint} The exercises are: {', '.join(EXERCISES)}."
        )
    return _EXERCISES[name]

