"""Argument checks shared by every public function.

Each check raises a ValueError (or TypeError) that names the parameter, repeats
the value it was given and says what is allowed, so a student sees *their*
mistake rather than a traceback from deep inside numpy or scipy.

The checks are written with plain comparisons: ``not (0 < value < inf)`` is
false for NaN, inf and non-positive numbers alike, and costs well under a
microsecond, which matters inside an equation of motion called thousands of
times per solve.
"""

from __future__ import annotations

import math
from numbers import Real

import numpy as np

_INF = math.inf


def number(name: str, value: object) -> float:
    kind = type(value)
    if kind is float or kind is int:  # the common case, checked first for speed
        return float(value)
    if isinstance(value, Real) and not isinstance(value, bool):
        return float(value)
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "fiu":
        return float(value)
    raise TypeError(f"{name} must be a real number, got {value!r} ({kind.__name__})")


def finite(name: str, value: object) -> float:
    """Return ``value`` as a float; reject NaN and inf."""
    v = number(name, value)
    if not (-_INF < v < _INF):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return v


def positive(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float; it must be finite and > 0."""
    v = number(name, value)
    if not (0.0 < v < _INF):
        where = f" in {unit}" if unit else ""
        raise ValueError(f"{name} must be a positive finite number{where}, got {value!r}")
    return v


def nonnegative(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float; it must be finite and >= 0."""
    v = number(name, value)
    if not (0.0 <= v < _INF):
        where = f" in {unit}" if unit else ""
        raise ValueError(f"{name} must be a finite number >= 0{where}, got {value!r}")
    return v


def state(name: str, z: object, n: int, labels: str) -> np.ndarray:
    """Return ``z`` as a float array of shape (n,); ``labels`` names its entries."""
    try:
        arr = np.asarray(z, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be a list or array of {n} numbers [{labels}], got {z!r}"
        ) from None
    if arr.shape != (n,):
        raise ValueError(
            f"{name} must hold {n} numbers [{labels}] in a flat list or 1-D array, "
            f"got shape {arr.shape}: {z!r}"
        )
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must contain only finite numbers [{labels}], got {z!r}")
    return arr


def show(value: object) -> str:
    """repr(value), cut to 200 characters for error messages."""
    text = repr(value)
    return text if len(text) <= 200 else text[:200] + " ..."


def _has_bool(value: object) -> bool:
    """True if a (nested) list or tuple holds a bool, which numpy would turn into 0 or 1."""
    if isinstance(value, bool | np.bool_):
        return True
    if isinstance(value, list | tuple):
        return any(_has_bool(item) for item in value)
    return False


def real_array(name: str, value: object, what: str = "numbers") -> np.ndarray:
    """``value`` as a float array; strings, bools, complex numbers and objects are refused.

    Unlike ``np.asarray(value, dtype=float)``, which reads "1.5" as 1.5, True as 1
    and drops an imaginary part with only a warning, each of these raises a
    TypeError naming the argument and showing its value. NaN and inf pass:
    the caller decides whether they are allowed.
    """
    try:
        arr = np.asarray(value)
    except ValueError:  # a ragged list such as [1, [2, 3]]
        raise TypeError(f"{name} must be a list or array of {what}, got {name} = {show(value)}"
                        ) from None
    kind = arr.dtype.kind
    if kind == "c":
        raise TypeError(
            f"{name} must hold real {what}, got complex values: {name} = {show(value)} "
            "(the imaginary part would be lost)"
        )
    if kind == "b" or (kind in "fiu" and not isinstance(value, np.ndarray) and _has_bool(value)):
        raise TypeError(f"{name} must hold {what}, not True/False: got {name} = {show(value)}")
    if kind not in "fiu":
        raise TypeError(f"{name} must be a list or array of {what}, got {name} = {show(value)}")
    return arr.astype(float, copy=False)


def array(name: str, value: object, what: str = "numbers") -> np.ndarray:
    """Return ``value`` as a float array; reject strings, bools, NaN and inf by name."""
    if isinstance(value, str | bool) or (
        isinstance(value, np.ndarray) and value.dtype.kind not in "fiu"
    ):
        raise TypeError(f"{name} must be a number or an array of {what}, got {show(value)}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be a number or an array of {what}, got {show(value)}"
        ) from None
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must contain only finite {what}, got {show(value)}")
    return arr


# One explanation of Python's aliasing, shown wherever student code writes into its input
# state: by ode45, by the exercise checkers and by the explorers.
ALIASING_MESSAGE = (
    "Your function wrote into its input z. In MATLAB `zdot = z` makes a copy, but in "
    "Python it is a second name for the same array, so `zdot[0] = ...` would change z "
    "itself (and the solver's state with it). Start from a new array instead: "
    "`zdot = np.zeros_like(z)`, or `zdot = z.copy()`, or build the result at the end "
    "with `return np.array([z1dot, z2dot])`."
)
