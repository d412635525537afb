"""The right-hand side as the steppers call it: the user's ``fun`` (often a student's),
wrapped (private).

``wrap_derivative`` turns ``fun(t, z)`` into the function the steppers call: z comes
read-only (a write into it is an error that explains Python's aliasing, never a
silently wrong curve), the result is checked for its shape and finiteness, and an
overflow names the time and state. ``check_first_call`` tries it once at the start,
and ``written_for_odeint`` tells a ``fun(z, t)`` written for SciPy's odeint.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from decimal import Decimal
from numbers import Real

import numpy as np

from vdlab._validate import ALIASING_MESSAGE, odeint_order, show
from vdlab.ode._events import as_array

__all__ = ["call_student", "check_first_call", "finite", "non_finite", "read_only",
           "wrap_derivative", "written_for_odeint"]

_F64 = np.dtype(float)


def read_only(z: np.ndarray) -> np.ndarray:
    """A view of z that raises on any write (student code gets this, never the solver's array)."""
    view = z.view()
    view.flags.writeable = False
    return view


def wrap_derivative(fun: Callable, n: int, caller: str) -> Callable[[float, list], list]:
    """fun(t, z) as the steppers call it: a list of floats in, a list of n floats out.

    ``fun`` receives a new read-only array: a write into it raises with
    ALIASING_MESSAGE, the course's rule for all student code (in SciPy the
    same write would change the solver's state). The wrapper counts its calls
    in ``rhs.calls[0]``; ``rhs.array(t, z)`` is the same with arrays in and
    out, for SciPy's LSODA.
    """
    shape = (n,)
    calls = [0]

    def on_array(t: float, z: np.ndarray) -> np.ndarray:
        calls[0] += 1
        z.setflags(write=False)
        try:
            out = fun(t, z)
        except ValueError as exc:
            _raise_if_aliasing(exc, t)
            if not np.isfinite(z).all():
                raise _overflow(caller, t, z) from exc
            raise
        if type(out) is np.ndarray and out.dtype is _F64 and out.shape == shape:
            return out  # the usual case, checked in a few hundred nanoseconds
        return _as_derivative(out, t, n)

    def rhs(t: float, values: list) -> list:
        return on_array(t, np.array(values)).tolist()

    def on_solver_array(t: float, y: np.ndarray) -> np.ndarray:
        out = on_array(float(t), y.copy())  # a copy: the student never holds LSODA's state
        if not finite(out.tolist()):  # LSODA would not stop
            raise non_finite(out.tolist(), float(t), y.tolist())
        return out  # LSODA copies it into its own work arrays at once

    rhs.calls = calls  # type: ignore[attr-defined]
    rhs.array = on_solver_array  # type: ignore[attr-defined]
    return rhs


def finite(values: list) -> bool:
    """No NaN and no inf among the floats (a generator over Python floats: the fast test)."""
    return all(-math.inf < v < math.inf for v in values)


def _raise_if_aliasing(exc: ValueError, t: float) -> None:
    """numpy's "assignment destination is read-only", told as Python's aliasing rule."""
    if "read-only" in str(exc):
        raise ValueError(f"{ALIASING_MESSAGE} (at t = {t:.6g} s)").with_traceback(
            exc.__traceback__) from None


def call_student(fun: Callable, t: float, z: np.ndarray) -> object:
    """fun(t, z) for student code other than the derivative (events): same aliasing message."""
    try:
        return fun(t, z)
    except ValueError as exc:
        _raise_if_aliasing(exc, t)
        raise


def _overflow(caller: str, t: float, y: np.ndarray) -> ValueError:
    return ValueError(
        f"{caller}'s trial state z = {y} at t = {t:.6g} s is not finite: the derivatives are "
        "too large to integrate. A parameter is probably far outside its physical range, "
        "or the solution grows without bound."
    )


def _as_derivative(out: object, t: float, n: int) -> np.ndarray:
    """The slow path: lists, columns and every kind of wrong answer, explained."""
    where = f"at t = {t:.6g} s"
    if out is None:
        raise TypeError(f"fun returned None {where}: does your function end with `return zdot`?")
    arr = as_array(out)
    if arr.dtype == object and isinstance(out, list | tuple):
        arr = _entries(out, arr)
    if arr.dtype == object and all(isinstance(v, Real | Decimal) for v in arr.ravel()):
        arr = arr.astype(float)  # Fractions or Decimals: numbers NumPy reads as floats
    if arr.dtype.kind == "c":
        raise TypeError(
            f"fun returned complex values {show(out)} {where}: the derivative must be real "
            "(a square root or power of a negative number?); the imaginary part would be lost"
        )
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"fun must return {n} numbers, got {show(out)} {where}")
    if arr.shape != (n,):
        # a MATLAB column (n, 1), or one state's derivative as a number (MATLAB's
        # @(t, z) -z returns a 1x1, not a list of one)
        if arr.size == n and (arr.ndim == 0 or (arr.ndim == 2 and 1 in arr.shape)):
            arr = arr.reshape(n)
        else:
            raise ValueError(
                f"fun returned shape {arr.shape} {where}, but z0 has {n} states: the "
                f"derivative must have the same length as the state (got {show(out)})"
            )
    return arr.astype(float)


def _entries(out: list | tuple, ragged: np.ndarray) -> np.ndarray:
    """A list whose entries are numbers or NumPy arrays of one number each, as MATLAB's
    [z(2); -z(1)] takes them (``[z[1], np.array([-z[0]])]``, the second computed from
    an array such as ``z[0:1]``): one number per entry. Anything else, a nested list
    ``[1.0, [2.0]]`` too (a list inside is a mistake of layout, not a number), comes
    back as it was, for the caller's message."""
    parts = []
    for item in out:
        if isinstance(item, list | tuple):
            return ragged
        part = as_array(item)
        if part.size != 1 or not (part.dtype.kind in "fiuc" or isinstance(item, Real | Decimal)):
            return ragged
        parts.append(part.ravel()[0])
    return np.array(parts)


def check_first_call(rhs: Callable, t0: float, z0: list) -> list:
    """Call fun once at the start, so a mistake is reported in plain words; return f(t0, z0)."""
    value = rhs(t0, z0)
    if not finite(value):
        raise ValueError(
            f"fun returned non-finite values {value} at t = {t0:.6g} s, z = {z0}: "
            "look for a division by zero or a parameter that is NaN"
        )
    return value


def written_for_odeint(fun: Callable, t0: float, z0: np.ndarray) -> bool:
    """fun looks like odeint's f(z, t): named (z, t), or it works when called that way."""
    if odeint_order(fun) is not None:
        return True
    if z0.size < 2:  # with one state, a number and a state look alike
        return False
    try:
        out = np.asarray(fun(read_only(z0.copy()), t0), dtype=float)
    except Exception:  # noqa: BLE001 - any failure means "not odeint's order either"
        return False
    return out.shape == z0.shape and bool(np.isfinite(out).all())


def non_finite(value: list, t: float, y: list) -> ValueError:
    return ValueError(
        f"fun returned non-finite values {value} at t = {t:.6g} s, z = {y}: "
        "the solution blew up or the equations divide by zero there"
    )
