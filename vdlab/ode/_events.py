"""Event functions as the solvers see them: one place that reads what a student's event returns.

An event function ``ev(t, z)`` may be written three ways, and each is read here:

* SciPy's way: it returns one number; ``ev.terminal`` and ``ev.direction``
  (set by :func:`vdlab.event`) say what a crossing does;
* MATLAB's way: it returns ``(value, isterminal, direction)``, each a number or
  a list (a column (m, 1) or ``np.matrix`` too) for m events in one function;
* a one-element array or list counts as its number.

The form and the number of values are fixed by the first call (at t0). A later
call that changes them, or a value that is NaN or infinite, raises an error
naming the event and the time: a crossing could otherwise be missed without a
word.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.optimize import brentq

from vdlab._validate import show

__all__ = ["EventSet", "as_array", "crossings"]

ReadOnly = Callable[[np.ndarray], np.ndarray]


def as_array(x: object) -> np.ndarray:
    """What student code returned as an array; a ragged list becomes an object array."""
    try:
        return np.asarray(x)
    except ValueError:  # numpy refuses ragged lists
        return np.asarray(x, dtype=object)


def _flat(name: str, part: str, x: object) -> np.ndarray:
    """One part of MATLAB's (value, isterminal, direction) as a flat float array."""
    arr = as_array(x)
    if arr.dtype.kind == "b":
        arr = arr.astype(float)
    if arr.dtype.kind not in "fiu" or arr.size == 0:
        raise TypeError(f"{name}'s {part} must be a number or a list of numbers, got "
                        f"{show(x)}")
    return np.asarray(arr, dtype=float).ravel()


def _is_matlab_form(out: object) -> bool:
    return isinstance(out, tuple)


class EventSet:
    """All events of one solve: ``values(t, z)`` gives one float per event component.

    ``names[k]``, ``terminal[k]`` and ``direction[k]`` describe component k.
    """

    def __init__(self, events: object, t0: float, z0: np.ndarray,
                 call: Callable[[Callable, float, np.ndarray], object], read_only: ReadOnly):
        self._call, self._read_only = call, read_only
        if events is None:
            funs = []
        elif callable(events):
            funs = [("events", events)]
        elif isinstance(events, str) or not hasattr(events, "__iter__"):
            raise TypeError(f"events must be a function ev(t, z) or a list of them, "
                            f"got {show(events)}")
        else:
            funs = [(f"events[{k}]", ev) for k, ev in enumerate(events)]
        self._funs: list[tuple[str, Callable, int | None]] = []  # None: one number
        self.names: list[str] = []
        self.terminal: list[bool] = []
        self.direction: list[float] = []
        for name, ev in funs:
            if not callable(ev):
                raise TypeError(f"{name} must be a function ev(t, z), got {show(ev)}")
            first = call(ev, t0, read_only(z0))
            if _is_matlab_form(first):
                self._add_matlab(name, ev, first)
            else:
                self._number(name, first, t0)
                self._funs.append((name, ev, None))
                self.names.append(name)
                self.terminal.append(bool(getattr(ev, "terminal", False)))
                direction = float(getattr(ev, "direction", 0.0))
                if direction not in (-1.0, 0.0, 1.0):
                    raise ValueError(f"{name}.direction must be -1, 0 or +1, "
                                     f"got {show(ev.direction)}")
                self.direction.append(direction)
        self.first = self.values(t0, z0) if self._funs else []

    def __len__(self) -> int:
        return len(self.names)

    def _add_matlab(self, name: str, ev: Callable, first: tuple) -> None:
        if len(first) != 3:
            raise TypeError(
                f"{name} returned a tuple of {len(first)} items, {show(first)}: return one "
                "number (the value that crosses zero), or MATLAB's three, "
                "`return value, isterminal, direction`")
        values, isterminal, direction = (_flat(name, part, x) for part, x in
                                         zip(("value", "isterminal", "direction"), first,
                                             strict=True))
        m = values.size
        if isterminal.size not in (1, m) or direction.size not in (1, m):
            raise ValueError(
                f"{name} returned (value, isterminal, direction) of sizes {values.size}, "
                f"{isterminal.size}, {direction.size}: they must have the same length")
        if not np.isin(isterminal, (0, 1)).all():
            raise ValueError(f"{name}: isterminal must be 0 or 1 (False or True), "
                             f"got {isterminal.tolist()}")
        if not np.isin(direction, (-1, 0, 1)).all():
            raise ValueError(f"{name}: direction must be -1, 0 or +1, got {direction.tolist()}")
        self._funs.append((name, ev, m))
        self.names += [name] if m == 1 else [f"{name} (value {k})" for k in range(m)]
        self.terminal += np.broadcast_to(isterminal, m).astype(bool).tolist()
        self.direction += np.broadcast_to(direction, m).tolist()

    @staticmethod
    def _number(name: str, out: object, t: float) -> float:
        if out is None:
            raise TypeError(f"{name} returned None at t = {t:.6g} s: an event function must "
                            "`return` a number")
        if isinstance(out, bool | np.bool_ | str | bytes):
            raise TypeError(f"{name} must return a number (the value that crosses zero), got "
                            f"{show(out)} at t = {t:.6g} s")
        arr = as_array(out)
        if arr.dtype.kind not in "fiu" or arr.size != 1:
            what = "a list" if isinstance(out, list) else show(out)
            raise TypeError(
                f"{name} must return one real number (the value that crosses zero), or MATLAB's "
                f"`value, isterminal, direction` as a tuple; got {what} at t = {t:.6g} s"
                + (f": {show(out)}" if isinstance(out, list) else ""))
        return float(arr.reshape(()))

    def values(self, t: float, z: np.ndarray) -> list[float]:
        """Every event component's value at (t, z); raises if one is NaN or changed form."""
        out: list[float] = []
        view = self._read_only(z)
        for name, ev, m in self._funs:
            got = self._call(ev, t, view)
            if m is None and isinstance(got, float):  # the usual case (np.float64 too), quickly
                out.append(float(got))
                continue
            if m is None:
                if _is_matlab_form(got):
                    raise TypeError(
                        f"{name} returned one number at the start but a tuple {show(got)} at "
                        f"t = {t:.6g} s: return the same form every time")
                out.append(self._number(name, got, t))
                continue
            if not _is_matlab_form(got) or len(got) != 3:
                raise TypeError(
                    f"{name} returned (value, isterminal, direction) at the start but "
                    f"{show(got)} at t = {t:.6g} s: return the same form every time")
            vals = _flat(name, "value", got[0])
            if vals.size != m:
                raise ValueError(
                    f"{name} returned {m} value(s) at the start but {vals.size} at t = {t:.6g} s: "
                    "the number of events must stay the same during a solve")
            out += vals.tolist()
        for k, v in enumerate(out):
            if not -math.inf < v < math.inf:
                raise ValueError(
                    f"the event {self.names[k]} returned {v} at t = {t:.6g} s "
                    f"(z = {show(np.asarray(z).tolist())}): a crossing cannot be found through "
                    "NaN or inf, so events after this would be missed. Look for a 0/0 or a "
                    "square root of a negative number in the event function")
        return out


def crossings(events: EventSet, t_old: float, g_old: list, t_new: float, g_new: list,
              dense: Callable[[], Callable], direction: float) -> list[tuple[float, int]]:
    """The zero crossings inside a step from t_old to t_new, in the order they happen:
    (time, event number), each in its event's direction. ``g_old`` and ``g_new`` are the
    events' values at the step's ends, ``dense()`` the step's interpolant z(t)."""
    found: list[tuple[float, int]] = []
    for k, (a, b) in enumerate(zip(g_old, g_new, strict=True)):
        up = a < 0 <= b
        down = a > 0 >= b
        if (up and events.direction[k] >= 0) or (down and events.direction[k] <= 0):
            if b == 0:
                t_root = t_new
            else:
                t_root = brentq(_bracketed(events, k, dense(), t_old, a, t_new, b), t_old, t_new,
                                xtol=4 * np.finfo(float).eps * max(1.0, abs(t_new)))
            found.append((t_root, k))
    found.sort(key=lambda item: direction * item[0])
    return found


def _bracketed(events, k: int, z: Callable, t_old: float, a: float, t_new: float,
               b: float) -> Callable[[float], float]:
    """Event k along the step's interpolant, with its ends pinned to the values seen there.

    An interpolant (LSODA's in particular) need not reproduce the step's end states to
    the last bit, so the event's value on it at an end can have the other sign; pinned
    ends keep the sign change that found the crossing, and brentq always has a bracket.
    """
    def g(t: float) -> float:
        if t == t_old:
            return a
        if t == t_new:
            return b
        return events.values(t, z(t))[k]

    return g
