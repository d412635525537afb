"""Calling the student's function safely, and saying what went wrong in the call.

Every call of student code here gets read-only copies of its input arrays (a write
raises, and is explained with vdlab._validate.ALIASING_MESSAGE) and runs under
vdlab.sandbox.student_code.run_student. Whatever the function does, the result is either its
values as a flat float array or a (kind, message) pair for the student.
"""

from __future__ import annotations

import array
import contextlib
import decimal
import io
import numbers
import re
import time
import warnings
from collections.abc import Callable, Sequence

import numpy as np

from vdlab._validate import ALIASING_MESSAGE
from vdlab.exercises._remote import Remote
from vdlab.exercises._spec import Exercise, fresh
from vdlab.sandbox import student_code
from vdlab.sandbox.student_code import has_placeholder, student_line
from vdlab.sandbox.timelimit import StudentCodeTimeout

NOT_DONE = "Not done yet"  # how every message about a `...` placeholder starts


@contextlib.contextmanager
def quietly():
    """Hide prints and warnings (the function is called hundreds of times)."""
    with contextlib.ExitStack() as stack:
        stack.enter_context(warnings.catch_warnings())
        warnings.simplefilter("ignore")
        stack.enter_context(np.errstate(all="ignore"))
        stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
        stack.enter_context(contextlib.redirect_stderr(io.StringIO()))
        yield


def read_only(args: tuple) -> tuple:
    """Copies of the input arrays that raise on a write: student code gets these."""
    copies = fresh(args)
    for a in copies:
        if isinstance(a, np.ndarray):
            a.setflags(write=False)
    return copies


def is_aliasing(error: BaseException) -> bool:
    """True for numpy's error on writing into a read-only input array."""
    return isinstance(error, ValueError) and "read-only" in str(error)


def aliasing_message(ex: Exercise) -> str:
    if "z" in ex.params:
        return ALIASING_MESSAGE
    arrays = ", ".join(ex.params)
    return (f"Your function wrote into one of its input arrays ({arrays}). Those arrays "
            "belong to the caller, and in Python a change made inside the function changes "
            "them outside too (MATLAB would have copied them). Work on a copy, e.g. "
            "`Vx = Vx.copy()`, or build new arrays instead.")


class Budget:
    """The time all the calls of the student's function in one check may take together."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds, self.what = seconds, what
        self.deadline = time.perf_counter() + seconds

    def left(self) -> float:
        return self.deadline - time.perf_counter()


def run_student(ex: Exercise, func: Callable, args: tuple, budget: Budget):
    """Call the student's function: (values, None), or (None, (kind, message))."""
    if budget.left() <= 0:
        return None, ("timeout", "")
    copies = read_only(args)
    try:
        if isinstance(func, Remote):  # sealed grading: the call runs in the student's kernel
            out = func.run(copies, {}, budget.left(), budget.what)
        else:
            out = student_code.run_student(func, *copies, limit=budget.left(),
                                           what=budget.what)
    except student_code.StudentCodeError as error:  # exit(), an endless loop, ...
        problem = error.original
        if isinstance(problem, StudentCodeTimeout) and problem.what == budget.what:
            return None, ("timeout", str(error))
        if isinstance(problem, Exception):  # RecursionError: the checker's own hint
            return None, explain_error(ex, problem, func)
        return None, ("error", str(error))
    except Exception as error:
        if is_aliasing(error):
            line = student_line(error)
            where = f"In the line `{line}`: " if line else ""
            return None, ("aliasing", where + aliasing_message(ex))
        return None, explain_error(ex, error, func)
    if wrote_into(copies, args):  # (after z.setflags(write=True): the copy was writable again)
        return None, ("aliasing", aliasing_message(ex) + " (The check gives it read-only "
                      "arrays; making one writable again, with setflags, does not make the "
                      "write harmless: the caller's array would change all the same.)")
    return as_values(ex, out)


def wrote_into(copies: tuple, args: tuple) -> bool:
    """True if the function changed one of the input arrays it was given."""
    return any(isinstance(c, np.ndarray) and not np.array_equal(c, a, equal_nan=True)
               for c, a in zip(copies, args, strict=True))


def is_outer(error: StudentCodeTimeout) -> bool:
    """True for the time limit of code around ours, whose owner reports it."""
    return error.limiter is None or error.limiter.running


def run_trusted(ex: Exercise, func: Callable, args: tuple) -> np.ndarray:
    """Call a reference or a hand-written mistake: its values, NaN where it fails."""
    try:
        values, problem = as_values(ex, func(*fresh(args)))
    except Exception:
        values, problem = None, ("error", "")
    if problem:
        return np.full(len(ex.outputs), np.nan)
    return bad_as_nan(values)


def bad_as_nan(values: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(values), values, np.nan)


# --------------------------------------------------------------------------------------
# What the function returned
# --------------------------------------------------------------------------------------

COMPLEX = ("Your function returns complex numbers (from the square root or power of a "
           "negative number?). The results must be real numbers.")


def _flatten(out) -> list:
    """The entries of a (possibly nested) list, tuple or object array, as one flat list."""
    if isinstance(out, list | tuple):
        return [leaf for item in out for leaf in _flatten(item)]
    if isinstance(out, np.ndarray) and out.dtype == object:
        return [leaf for item in out.ravel() for leaf in _flatten(item)]
    return [out]


def as_values(ex: Exercise, out):
    """Turn what the function returned into a flat float array, or say what is wrong with it.

    Accepted: a list, a tuple or a numpy array of the right number of numbers,
    also MATLAB-style as a column [[a], [b]] (shape (n, 1)) or a row (1, n).
    Returns (values, None) or (None, (kind, message)).
    """
    names = ex.output_names
    n = len(names)
    if out is None:
        return None, ("none", f"Your function returns nothing (None): add `{ex.returns}` "
                              "as its last line.")
    if out is Ellipsis:
        what = f" for {names[0]}" if n == 1 else ""
        return None, ("not_done", f"{NOT_DONE}: replace the `...` with your expression{what}.")
    if isinstance(out, str | bytes) or (isinstance(out, np.ndarray) and out.dtype.kind in "US"):
        return None, ("text", f"Your function returns text ({short(repr(out))}), not numbers: "
                              "remove the quotes.")
    if isinstance(out, np.ndarray) and out.dtype.kind == "c":
        return None, ("complex", COMPLEX)
    if n == 1 and isinstance(out, list | tuple | np.ndarray) and np.ndim(out) > 0 and len(
            _flatten(out)) == 1 and _entry_problem(ex, names[0], _flatten(out)[0]) is None:
        return None, ("shape", f"Your function returns {kind_of(out)} holding one number "
                               f"({short(repr(out))}), not the number itself: write "
                               f"`{ex.returns}` without brackets. The code that uses "
                               f"{names[0]} computes with a number, and a list in its place "
                               "breaks it (numpy's 'inhomogeneous shape' error).")
    if _numpy_takes(out):  # what ode45 takes too: a pandas Series, a deque, a Fraction, ...
        out = _as_array(out)
    if isinstance(out, np.ndarray) and out.dtype.kind in "biuf":
        values = np.asarray(out, dtype=float)  # (a np.matrix becomes a plain array too)
    elif isinstance(out, list | tuple | np.ndarray | int | float | np.number) or _is_real(out):
        entries = _flatten(out)  # lists of lists, object arrays with `...` in them, ...
        labels = names if len(entries) == n else [f"entry {j + 1}" for j in range(len(entries))]
        for label, entry in zip(labels, entries, strict=True):
            problem = _entry_problem(ex, label, entry)
            if problem:
                return None, problem
        values = np.array([float(np.asarray(entry).ravel()[0]) for entry in entries])
    else:
        return None, ("type", f"Your function returns {kind_of(out)}; it should return "
                              f"{ex.result}.")
    shape = values.shape
    if values.size != n or (len(shape) > 1 and max(shape) != n):  # (n, 1) and (1, n) are fine
        if len(shape) > 1:
            what = f"a {' × '.join(map(str, shape))} table of numbers"
        else:
            what = f"{values.size} number{'s' if values.size != 1 else ''}"
        return None, ("shape", f"Your function returns {what}, but it should return {ex.result}.")
    return values.ravel(), None


def _numpy_takes(out: object) -> bool:
    """Numbers and sequences that NumPy reads as numbers, as ode45 does, beyond lists, tuples
    and arrays: a pandas Series (an ``__array__``), an array.array, a deque, a memoryview,
    a Fraction or a Decimal."""
    if isinstance(out, list | tuple | np.ndarray | str | bytes):
        return False
    return (hasattr(out, "__array__") or isinstance(out, Sequence | memoryview | array.array)
            or _is_real(out))


def _as_array(out: object) -> object:
    """out as NumPy reads it (entries it cannot read stay as they are, for the message)."""
    try:
        converted = np.asarray(out)
    except Exception:  # noqa: BLE001 - whatever NumPy cannot read is told as a wrong type
        return out
    return converted if converted.dtype.kind in "biufc" or converted.ndim else out


def _is_real(entry: object) -> bool:
    """A real number of any kind: Python's, NumPy's, a Fraction or a Decimal."""
    return isinstance(entry, numbers.Real | decimal.Decimal) and not isinstance(
        entry, np.ndarray)


def _entry_problem(ex: Exercise, label: str, entry):
    """What is wrong with one entry of the result, or None if it is a number."""
    if entry is Ellipsis:
        return ("not_done", f"{NOT_DONE}: replace the `...` with your expression for {label}.")
    if isinstance(entry, str | bytes):
        return ("text", f"{label} is text ({short(repr(entry))}), not a number: "
                        "remove the quotes.")
    if entry is None:
        return ("type", f"{label} is None, not a number: is it the result of a function that "
                        "returns nothing, such as print()?")
    if isinstance(entry, complex | np.complexfloating) or (
            isinstance(entry, np.ndarray) and entry.dtype.kind == "c"):
        return ("complex", COMPLEX)
    if isinstance(entry, bool | int | float | np.number) or _is_real(entry):
        return None
    if isinstance(entry, np.ndarray) and entry.dtype.kind in "biuf":
        if entry.size == 1:
            return None
        a = "z" if "z" in ex.params else ex.params[0]
        return ("shape", f"{label} is not a single number but {entry.size} numbers: did you use "
                         f"a whole array (like {a}) where one entry (like {a}[0]) was meant?")
    return ("type", f"{label} is {kind_of(entry)}, not a number.")


def kind_of(thing: object) -> str:
    """'a list', 'a NumPy array', 'a number', ... for messages."""
    if isinstance(thing, np.ndarray):
        return "a NumPy array"
    if isinstance(thing, bool | int | float | np.number):
        return "a number"
    name = type(thing).__name__
    return f"an {name}" if name[0] in "aeiou" else f"a {name}"


def short(text: str, length: int = 60) -> str:
    return text if len(text) <= length else text[: length - 1] + "…"


# --------------------------------------------------------------------------------------
# Errors raised by the function
# --------------------------------------------------------------------------------------

def explain_error(ex: Exercise, error: BaseException, func: Callable) -> tuple[str, str]:
    """(kind, message) for an exception raised by the student's function."""
    kind, text = type(error).__name__, str(error)
    line = student_line(error)
    where = f" in the line `{line}`" if line else ""
    if isinstance(error, TypeError) and "ellipsis" in text:
        return ("not_done", f"{NOT_DONE}: there is still a `...` in your code{where}. "
                            "Replace it with your expression.")
    if isinstance(error, NotImplementedError):  # nbgrader's blank: raise NotImplementedError()
        return ("not_done", f"{NOT_DONE}: replace `raise NotImplementedError()` with your "
                            "code.")
    if isinstance(error, NameError) and has_placeholder(func):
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


def _name_hint(ex: Exercise, missing: str) -> str:
    """A hint for `name '...' is not defined`."""
    params = ex.params
    if missing in ex.name_hints:  # the exercise's own (its spec's)
        return ex.name_hints[missing]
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
    if re.fullmatch(r"z\d", missing):
        return ("Take the entries out of z first, e.g. z1 = z[0] and z2 = z[1] (Python counts "
                "from 0).")
    inputs = ", ".join(params)
    return (f"A typo? Inside your function you can use its inputs ({inputs}) and what you "
            "define in it before you use it.")


def _error_hint(ex: Exercise, error: BaseException) -> str:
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
