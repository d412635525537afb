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
    if kind is float or kind is int or kind is np.float64:  # the common cases, checked first
        return float(value)
    if isinstance(value, Real) and not isinstance(value, bool):
        return float(value)
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "fiu":
        return float(value)
    raise TypeError(f"{name} must be a real number, got {value!r} ({kind.__name__})")


def finite(name: str, value: object) -> float:
    """Return ``value`` as a float; reject NaN and inf."""
    if type(value) is float and -_INF < value < _INF:  # the common case, checked first
        return value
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


_F64 = np.dtype(float)


def state(name: str, z: object, n: int, labels: str) -> list[float]:
    """Return ``z`` as a list of n finite floats; ``labels`` names its entries.

    The solvers hand over a float array of the right shape: that case costs a
    few hundred nanoseconds. Anything else (lists, columns, strings, bools,
    complex numbers) goes the slow way and gets a message naming ``name``.
    """
    if type(z) is np.ndarray and z.dtype is _F64 and z.shape == (n,):
        values = z.tolist()
    else:
        arr = real_array(name, z, f"{n} numbers [{labels}]")
        if arr.shape != (n,):
            raise ValueError(
                f"{name} must hold {n} numbers [{labels}] in a flat list or 1-D array, "
                f"got shape {arr.shape}: {name} = {show(z)}"
            )
        values = arr.tolist()
    for v in values:
        if not -_INF < v < _INF:
            raise ValueError(
                f"{name} must contain only finite numbers [{labels}], got {name} = {show(z)}"
            )
    return values


def not_finite(function: str, what: str, t: object, z: object, **parameters: object) -> ValueError:
    """The error for an equation of motion whose result overflowed or divided by zero.

    Floating point ends near 1e308, so a parameter such as L = 1e300 (L**2
    overflows) or m = 1e-300 (b / m overflows) gives inf or NaN however
    correct the equation is: the message names every parameter with its value.
    """
    values = ", ".join(f"{key} = {value!r}" for key, value in parameters.items())
    return ValueError(
        f"{function} could not compute {what} at t = {t!r} s, z = {show(z)}: with "
        f"{values} the result is not a finite number (an overflow or a division by zero). "
        "One of these parameters is too extreme for floating point: use values of "
        "physical size (see the parameter table for the ranges)."
    )


def road_values(road: object, t: float) -> tuple[float, float]:
    """Call ``road(t)`` and check it gave two finite numbers (y [m], ydot [m/s])."""
    out = road(t)
    if type(out) is tuple and len(out) == 2:
        y, ydot = out
        if type(y) is float and type(ydot) is float and -_INF < y < _INF and -_INF < ydot < _INF:
            return out  # the usual case: a vdlab road
    try:
        y, ydot = out
    except (TypeError, ValueError):
        raise TypeError(
            f"road(t) must return two numbers (y, ydot) in m and m/s, got {show(out)} "
            f"from road = {show(road)} at t = {t!r} s"
        ) from None
    for label, value in (("y", y), ("ydot", ydot)):
        try:
            v = number(f"the road's {label}", value)
        except TypeError:
            raise TypeError(
                f"road(t) must return two numbers (y, ydot), got {label} = {show(value)} "
                f"from road = {show(road)} at t = {t!r} s"
            ) from None
        if not -_INF < v < _INF:
            raise ValueError(
                f"road(t) returned {label} = {value!r} at t = {t!r} s (road = {show(road)}): "
                "a road must give finite heights and rates"
            )
    return float(y), float(ydot)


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
            f"{name} must hold {what} that are real, got complex values: {name} = {show(value)} "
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
