"""Argument checks shared by every public function.

Each check raises a ValueError (or TypeError) that names the parameter, repeats
the value it was given and says what is allowed, so a student sees *their*
mistake rather than a traceback from deep inside numpy or scipy.

One place per kind of input (issue 20):

* numbers and arrays: ``number``, ``finite``, ``positive``, ``real_array``, ``array``;
* the shape normaliser: ``vector``, ``times`` and ``rows_per_time`` for what a
  MATLAB user passes as a vector (a row, a column, an np.matrix);
* the road adapter: ``check_road``, ``road_values`` (one time) and
  ``road_on_times`` (many times, also for roads written for one time);
* argument order: ``arguments`` (which arguments, in which order) and
  ``time_first`` (odeint's f(z, t) given where f(t, z) is called);
* extremes: ``not_finite`` and ``too_extreme``, naming every parameter.

The checks are written with plain comparisons: ``not (0 < value < inf)`` is
false for NaN, inf and non-positive numbers alike, and costs well under a
microsecond, which matters inside an equation of motion called thousands of
times per solve.
"""

from __future__ import annotations

import functools
import inspect
import math
import warnings
from collections.abc import Callable
from numbers import Real

import numpy as np

_INF = math.inf


def number(name: str, value: object) -> float:
    """Return a real number (Python's or numpy's) as a float; bools, strings, complex refused."""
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
    return too_extreme(f"{function} could not compute {what} at t = {t!r} s, z = {show(z)}",
                       **parameters)


def too_extreme(what_failed: str, why: str = "the result is not a finite number (an overflow "
                "or a division by zero)", **parameters: object) -> ValueError:
    """The error for a result that floating point cannot hold, naming every parameter."""
    values = ", ".join(f"{key} = {value!r}" for key, value in parameters.items())
    return ValueError(
        f"{what_failed}: with {values} {why}. One of these parameters is too extreme for "
        "floating point: use values of physical size (see the parameter table for the ranges)."
    )


def road_values(road: object, t: float) -> tuple[float, float]:
    """Call ``road(t)`` and check it gave two finite numbers (y [m], ydot [m/s])."""
    out = road(t)
    if type(out) is tuple and len(out) == 2:
        y, ydot = out
        if type(y) is float and type(ydot) is float and -_INF < y < _INF and -_INF < ydot < _INF:
            return out  # the usual case: a vdlab road
    if not (isinstance(out, tuple | list | np.ndarray) and len(out) == 2
            and np.ndim(out[0]) == 0 and np.ndim(out[1]) == 0):
        raise TypeError(
            f"road(t) must return two numbers (y, ydot) in m and m/s, got {show(out)} "
            f"from road = {show(road)} at t = {t!r} s"
        )
    y, ydot = out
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
    """Return ``value`` as a float array; reject strings, bools, complex, NaN and inf by name."""
    arr = real_array(name, value, what)
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must contain only finite {what}, got {name} = {show(value)}")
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


# ---------------------------------------------------------------------------
# The shape normaliser. vdlab's functions of a vector take two kinds of it:
#
# * elementwise functions (of f, n, sx, Vx, omega, theta or t: frequency responses,
#   spectra, the Magic Formula, slip ratios, pendulum positions, roads) take a number,
#   a list, an array of any shape, a MATLAB row (1, n) or column (n, 1), or an
#   np.matrix, and answer in the shape they were given (real_array gives them a
#   plain float array: an np.matrix becomes an ndarray of the same shape);
# * functions of a trajectory (t with Z) take t, or any series with one value per
#   time, as one line of numbers: (n,), (1, n), (n, 1) or an np.matrix; ``vector``
#   makes it 1-D, and their answers have one value per time.
# ---------------------------------------------------------------------------

def vector(name: str, value: object, what: str = "numbers") -> np.ndarray:
    """``value`` as a finite 1-D float array: a list, row (1, n), column (n, 1) or np.matrix.

    A grid (2-D with both sides longer than 1) or a 3-D array is refused with its
    shape: there is no telling which way the times run.
    """
    arr = array(name, value, what)
    if arr.ndim == 1:
        return arr
    if arr.ndim == 0 or (arr.ndim == 2 and 1 in arr.shape):
        return arr.reshape(-1)
    raise ValueError(
        f"{name} must be one line of {what}: a list, a 1-D array, a row (1, n) or a column "
        f"(n, 1); got an array of shape {arr.shape}: {name} = {show(value)}"
    )


def times(name: str, value: object, *, at_least: int = 2) -> np.ndarray:
    """Output times as a 1-D array (any vector shape), at least ``at_least`` of them, monotone.

    Times may run backwards (ode45(f, [10, 0], z0) gives them so); they must not
    turn back, and they must span more than an instant.
    """
    t = vector(name, value, "times in seconds")
    if t.size < at_least:
        raise ValueError(f"{name} must hold at least {at_least} times, got {t.size}: "
                         f"{name} = {show(value)}")
    if t.size > 1:
        steps = np.diff(t)
        if not ((steps >= 0).all() or (steps <= 0).all()):
            k = int(np.flatnonzero(np.sign(steps) != np.sign(t[-1] - t[0]))[0])
            raise ValueError(
                f"{name} must run one way (like a solver's output times), but it turns back "
                f"at {name}[{k}] = {t[k]:g}, {name}[{k + 1}] = {t[k + 1]:g}: {name} = {show(value)}"
            )
        if t[0] == t[-1]:
            raise ValueError(f"{name} must span some time, but all its times are "
                             f"{t[0]:g} s: {name} = {show(value)}")
    return t


def rows_per_time(name: str, value: object, n_times: int, columns: int | tuple[int, ...],
                  labels: str) -> np.ndarray:
    """A trajectory Z with one row per time and the given number of columns (or one of them)."""
    Z = array(name, value)
    allowed = (columns,) if isinstance(columns, int) else columns
    if Z.ndim == 2 and Z.shape[0] == n_times and Z.shape[1] in allowed:
        return Z
    hint = ""
    if Z.ndim == 2 and Z.shape[1] == n_times and Z.shape[0] in allowed:
        hint = f" It looks transposed: give {name}.T."
    wanted = " or ".join(f"({n_times}, {c})" for c in allowed)
    raise ValueError(
        f"{name} must have one row per time in t (t has shape ({n_times},)) and {labels}: "
        f"shape {wanted}; got {name} of shape {Z.shape}.{hint}"
    )


# ---------------------------------------------------------------------------
# The road adapter: a road at many times at once
# ---------------------------------------------------------------------------

def _spot_checks(n: int) -> list[int]:
    return sorted({0, n // 3, (2 * n) // 3, n - 1})


def road_on_times(road: object, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(y, ydot) of ``road`` at every time of the 1-D array t, as two float arrays.

    vdlab's roads take an array of times. A road written for one time at a time
    (``(0.15, 0.) if t > 2 else (0., 0.)``, ``math.sin(t)``) works in ode45 but
    not on an array: it raises, or answers once for all times. So the road is
    tried on the array, its answer checked against single calls at a few times,
    and when either fails it is called once per time instead (a road given to
    ode45 is called like that thousands of times per solve anyway).
    """
    check_road(road)
    t = np.asarray(t, dtype=float)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # e.g. numpy dropping an imaginary part
            y, ydot = (np.broadcast_to(np.asarray(part, dtype=float), t.shape)
                       for part in road(t))
    except Exception:  # noqa: BLE001 - any failure on an array means: call per time
        return _road_per_time(road, t)
    if not (np.isfinite(y).all() and np.isfinite(ydot).all()):
        return _road_per_time(road, t)  # which names the first time that is not finite
    for k in _spot_checks(t.size):
        single = road_values(road, float(t[k]))
        if not (np.isclose(y[k], single[0], rtol=1e-12, atol=1e-15)
                and np.isclose(ydot[k], single[1], rtol=1e-12, atol=1e-15)):
            return _road_per_time(road, t)
    return np.array(y), np.array(ydot)


def check_road(road: object) -> None:
    """A road must be a function of one argument, the time: road(t) -> (y, ydot)."""
    if not callable(road):
        raise TypeError(f"road must be a function road(t) -> (y, ydot), got road = {show(road)}")
    try:
        inspect.signature(road).bind(0.0)
    except TypeError:
        raise TypeError(
            f"road must take one argument, the time t: road(t) -> (y, ydot); "
            f"road{inspect.signature(road)} cannot be called as road(t) (road = {show(road)})"
        ) from None
    except ValueError:  # no signature to read (some built-ins): just call it
        pass


def _road_per_time(road: object, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    if t.size == 0:
        return np.zeros(0), np.zeros(0)
    values = np.array([road_values(road, ti) for ti in t.tolist()])
    return values[:, 0], values[:, 1]


# ---------------------------------------------------------------------------
# Argument order: say which one is expected
# ---------------------------------------------------------------------------

# What a state is usually called, to recognise SciPy's odeint order f(z, t) by the
# argument names (the solver's hint and time_first both ask odeint_order).
ODEINT_STATE_NAMES = frozenset(
    {"z", "y", "x", "q", "u", "s", "w", "state", "states", "z0", "y0", "x0"})
TIME_NAMES = frozenset({"t", "time"})


def odeint_order(fun: object) -> tuple[str, str] | None:
    """(the state's name, the time's name) if ``fun``'s first two arguments read like
    odeint's f(z, t) (any case), else None (also for a function without a signature)."""
    try:
        names = list(inspect.signature(fun).parameters)[:2]
    except (TypeError, ValueError):  # built-ins may have no signature to read
        return None
    if len(names) == 2 and names[0].lower() in ODEINT_STATE_NAMES \
            and names[1].lower() in TIME_NAMES:
        return names[0], names[1]
    return None


def time_first(fun: object, name: str) -> None:
    """Refuse a function written for SciPy's odeint, ``f(z, t)``, where vdlab calls f(t, z).

    Recognised by its argument names, as check() does: a state name first and t
    second. Called with (t, z) such a function would take the time as its state:
    an error at best, a silently wrong solve of a one-state problem at worst.
    """
    order = odeint_order(fun)
    if order is not None:
        first, second = order
        called = getattr(fun, "__name__", "")
        fix = (f"def {called}(t, {first}, ...), or wrap it: lambda t, {first}: "
               f"{called}({first}, t)" if called.isidentifier() else f"lambda t, {first}: ...")
        raise TypeError(
            f"{name} takes ({first}, {second}): the order of SciPy's odeint. vdlab's solvers, "
            f"like MATLAB's ode45, call {name}(t, {first}) with the time first: write {fix}."
        )


def arguments(note: str = "") -> Callable[[Callable], Callable]:
    """Decorate a public function so a wrong number of arguments says which are expected.

    Python's own "takes 5 positional arguments but 6 were given" names neither
    the arguments nor their order. The wrapper only looks at the signature after
    a TypeError, so a correct call costs one extra function call. ``note`` says
    what is often given by mistake (e.g. that the modes take no g).
    """
    def decorate(func: Callable) -> Callable:
        signature = inspect.signature(func)
        expected = ", ".join(
            p.name for p in signature.parameters.values()
            if p.default is p.empty and p.kind is not p.KEYWORD_ONLY)
        # Options given by name only, so that a MATLAB habit (one more number at the end,
        # c after K, say) cannot silently land in one of them: the message says so.
        options = [p for p in signature.parameters.values()
                   if p.kind is p.KEYWORD_ONLY and p.default is not p.empty]
        by_name = ", and by name only " + ", ".join(
            f"{p.name}={p.default!r}" for p in options) if options else ""
        places = sum(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
                     for p in signature.parameters.values())

        @functools.wraps(func)
        def checked(*args, **kwargs):
            try:
                signature.bind(*args, **kwargs)
            except TypeError as error:
                given = ", ".join([*map(show, args),
                                   *(f"{k}={show(v)}" for k, v in kwargs.items())])
                extra = ""
                if options and len(args) > places:
                    extra = (f" The value(s) after the {places} it takes, "
                             f"{', '.join(map(show, args[places:]))}, have no place: "
                             f"{' and '.join(p.name for p in options)} can only be given "
                             f"by name ({options[0].name}=...).")
                raise TypeError(
                    f"{func.__name__} takes ({expected}), in this order{by_name}; it was "
                    f"called with "
                    f"({given}): {error}.{extra}{' ' + note if note else ''}"
                ) from None
            return func(*args, **kwargs)

        return checked

    return decorate
