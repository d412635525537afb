"""``ode45``: MATLAB's ode45, in Python.

MATLAB                                      vdlab
------------------------------------------  ----------------------------------------
``[t, Z] = ode45(@(t,z) f(t,z,p), tspan, z0)``  ``t, Z = ode45(lambda t, z: f(t, z, p), tspan, z0)``
``Z(:, 1)``                                 ``Z[:, 0]``  (Python counts from 0)
``odeset('RelTol', 1e-6)``                  ``ode45(..., rtol=1e-6)``

What is the same as MATLAB
    * the method: Dormand-Prince 5(4), the pair MATLAB's ode45 uses (SciPy's ``RK45``);
    * the default tolerances, ``rtol=1e-3`` and ``atol=1e-6``, and the default
      largest step, a tenth of the time span;
    * the output: for a two-element ``tspan`` every solver step is shown with
      three extra points interpolated inside it (MATLAB's ``Refine = 4``); for a
      longer ``tspan`` the solution is given exactly at those times;
    * ``Z`` has one row per time and one column per state;
    * a terminal event ends the output with the event point itself.

What differs
    * the first step size is chosen by SciPy's rule, so the number of points
      will not match MATLAB's exactly (the values agree within the tolerances);
    * ``breakpoints=[...]`` restarts the integration at known discontinuities
      (MATLAB users split ``tspan`` by hand for this).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import RK45
from scipy.optimize import brentq

from vdlab import _validate

__all__ = ["ODEResult", "event", "ode45"]

Derivative = Callable[[float, np.ndarray], Sequence[float] | np.ndarray]


@dataclass(frozen=True)
class ODEResult:
    """What ``ode45`` returns. Unpacks like MATLAB's output: ``t, Z = ode45(...)``.

    Attributes
    ----------
    t : (N,) array of output times [s].
    Z : (N, n) array; row i is the state at ``t[i]``.
    t_events, z_events : one array per event function: the times at which it
        fired and the states there (``z_events[k]`` has shape (count, n)).
    nfev : number of evaluations of ``fun``.
    nsteps : number of accepted solver steps.
    status : 0 reached the end of ``tspan``, 1 stopped by a terminal event,
        -1 the step size collapsed (see ``message``).
    message : a sentence describing how the solve ended.
    """

    t: np.ndarray
    Z: np.ndarray
    t_events: list[np.ndarray] = field(default_factory=list)
    z_events: list[np.ndarray] = field(default_factory=list)
    nfev: int = 0
    nsteps: int = 0
    status: int = 0
    message: str = ""

    @property
    def success(self) -> bool:
        return self.status >= 0

    def __iter__(self) -> Iterator[np.ndarray]:
        # Lets ``t, Z = ode45(...)`` work like MATLAB's [t, Z] = ode45(...).
        yield self.t
        yield self.Z


def event(
    fun: Callable[[float, np.ndarray], float], *, terminal: bool = False, direction: float = 0
) -> Callable[[float, np.ndarray], float]:
    """Mark ``fun(t, z)`` as an event function: it fires where its value crosses zero.

    ``terminal=True`` stops the integration there. ``direction`` restricts the
    crossing: +1 only from negative to positive, -1 only from positive to
    negative, 0 either way. (MATLAB's events function returns these three as
    ``value, isterminal, direction``.)

    >>> stop = event(lambda t, z: z[1], terminal=True, direction=-1)  # Vx reaches 0
    """
    if not callable(fun):
        raise TypeError(f"fun must be callable, got {fun!r}")

    def wrapped(t: float, z: np.ndarray) -> float:
        return fun(t, z)

    wrapped.terminal = bool(terminal)  # type: ignore[attr-defined]
    wrapped.direction = float(direction)  # type: ignore[attr-defined]
    return wrapped


# Powers of the interior refine fractions, contracted with Dormand-Prince's
# dense-output matrix once: each step then needs a single small matrix product
# to produce its refine points, instead of building an interpolant object.
_REFINE_CACHE: dict[int, np.ndarray] = {}


def _refine_matrix(refine: int) -> np.ndarray:
    if refine not in _REFINE_CACHE:
        sigma = np.arange(1, refine) / refine
        powers = np.vstack([sigma**k for k in range(1, RK45.P.shape[1] + 1)])
        _REFINE_CACHE[refine] = RK45.P @ powers
    return _REFINE_CACHE[refine]


def _interpolate(solver: RK45, times: np.ndarray) -> np.ndarray:
    """States at ``times`` inside the step just taken, shape (len(times), n)."""
    h = solver.t - solver.t_old
    sigma = (times - solver.t_old) / h
    powers = np.vstack([sigma**k for k in range(1, RK45.P.shape[1] + 1)])
    return (solver.y_old[:, None] + h * (solver.K.T @ (RK45.P @ powers))).T


def _check_tspan(tspan: object) -> np.ndarray:
    try:
        ts = np.asarray(tspan, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"tspan must be a list of times in seconds, got {tspan!r}") from None
    if ts.ndim != 1 or ts.size < 2:
        raise ValueError(
            f"tspan must hold at least two times, [t0, tf] or [t0, t1, ..., tf]; got {tspan!r}"
        )
    if not np.isfinite(ts).all():
        raise ValueError(f"tspan must contain only finite times, got {tspan!r}")
    steps = np.diff(ts)
    if not ((steps > 0).all() or (steps < 0).all()):
        raise ValueError(
            "tspan must be strictly increasing (or strictly decreasing) with no repeated "
            f"times, got {tspan!r}"
        )
    return ts


def _check_z0(z0: object) -> np.ndarray:
    try:
        z = np.atleast_1d(np.asarray(z0, dtype=float))
    except (TypeError, ValueError):
        raise TypeError(f"z0 must be a list or array of numbers, got {z0!r}") from None
    if z.ndim == 2 and 1 in z.shape:  # a MATLAB-style column [1; 2] written as [[1], [2]]
        z = z.ravel()
    if z.ndim != 1 or z.size == 0:
        raise ValueError(f"z0 must be a flat list of initial states like [0.5, 0], got {z0!r}")
    if not np.isfinite(z).all():
        raise ValueError(f"z0 must contain only finite numbers, got {z0!r}")
    return z


def _check_derivative(fun: Derivative, t0: float, z0: np.ndarray) -> None:
    """Call ``fun`` once at the start so a mistake is reported in plain words."""
    value = fun(t0, z0.copy())
    if value is None:
        raise TypeError(
            "fun returned None at the initial time: does your function end with "
            "`return zdot`?"
        )
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"fun must return a list or array of {z0.size} numbers, got {value!r}"
        ) from None
    if arr.shape != z0.shape:
        raise ValueError(
            f"fun returned shape {arr.shape} at t = {t0:g}, but z0 has {z0.size} states: "
            f"the derivative must have the same length as the state (got {value!r})"
        )
    if not np.isfinite(arr).all():
        raise ValueError(
            f"fun returned non-finite values {arr} at t = {t0:g}, z = {z0}: "
            "look for a division by zero or a parameter that is NaN"
        )


def _check_tolerance(name: str, value: object, n: int) -> float | np.ndarray:
    arr = np.asarray(value, dtype=float) if not isinstance(value, str) else None
    if arr is None or arr.ndim > 1 or (arr.ndim == 1 and arr.size != n):
        raise ValueError(f"{name} must be a number or a list of {n} numbers, got {value!r}")
    if not (np.isfinite(arr).all() and (arr >= 0).all()):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    return arr if arr.ndim else float(arr)


def _check_events(events: object) -> list[Callable]:
    if events is None:
        return []
    funs = [events] if callable(events) else list(events)  # type: ignore[call-overload]
    for k, ev in enumerate(funs):
        if not callable(ev):
            raise TypeError(f"events[{k}] must be a function ev(t, z), got {ev!r}")
    return funs


def _segments(ts: np.ndarray, breakpoints: object) -> list[tuple[float, float]]:
    t0, tf = float(ts[0]), float(ts[-1])
    try:
        bps = np.atleast_1d(np.asarray(breakpoints, dtype=float)).ravel()
    except (TypeError, ValueError):
        raise TypeError(f"breakpoints must be a list of times, got {breakpoints!r}") from None
    if not np.isfinite(bps).all():
        raise ValueError(f"breakpoints must be finite times, got {breakpoints!r}")
    lo, hi = min(t0, tf), max(t0, tf)
    inside = np.unique(bps[(bps > lo) & (bps < hi)])
    if tf < t0:
        inside = inside[::-1]
    edges = [t0, *inside.tolist(), tf]
    return list(zip(edges[:-1], edges[1:], strict=True))


def ode45(
    fun: Derivative,
    tspan: Sequence[float] | np.ndarray,
    z0: Sequence[float] | np.ndarray | float,
    *,
    rtol: float = 1e-3,
    atol: float | Sequence[float] = 1e-6,
    max_step: float | None = None,
    first_step: float | None = None,
    refine: int = 4,
    breakpoints: Sequence[float] = (),
    events: Callable | Sequence[Callable] | None = None,
) -> ODEResult:
    """Solve ``dz/dt = fun(t, z)`` from ``z(tspan[0]) = z0``, like MATLAB's ode45.

    Parameters
    ----------
    fun : the right-hand side, ``fun(t, z) -> dz/dt`` (a list or 1-D array).
    tspan : ``[t0, tf]`` — output at every solver step, refined — or
        ``[t0, t1, ..., tf]`` — output exactly at those times. [s]
    z0 : initial state, one number per state.
    rtol, atol : relative and absolute error tolerances (MATLAB's RelTol, AbsTol).
    max_step : largest step allowed [s]; default a tenth of the span, as in MATLAB.
    first_step : first step to try [s]; default chosen automatically.
    refine : points per step for a two-element ``tspan`` (MATLAB's Refine), >= 1.
    breakpoints : times where ``fun`` jumps (a step road at t = 2 s). The
        integration stops exactly there and starts again just after, so the step
        size control never has to stumble across the jump.
    events : a function ``ev(t, z)`` or a list of them, made with
        :func:`event` (or carrying SciPy-style ``terminal``/``direction``
        attributes). The solver records where each one crosses zero.

    Returns
    -------
    ODEResult, which unpacks as ``t, Z``; ``Z[:, 0]`` is the first state.
    """
    if not callable(fun):
        raise TypeError(f"fun must be a function fun(t, z), got {fun!r}")
    ts = _check_tspan(tspan)
    z_start = _check_z0(z0)
    n = z_start.size
    rtol_v = _check_tolerance("rtol", rtol, n)
    atol_v = _check_tolerance("atol", atol, n)
    if np.any(np.asarray(rtol_v) <= 0):
        raise ValueError(f"rtol must be > 0, got {rtol!r}")
    span = abs(float(ts[-1] - ts[0]))
    if max_step is None:
        max_step = 0.1 * span
    elif not (_validate.number("max_step", max_step) > 0):  # inf allowed, NaN not
        raise ValueError(f"max_step must be a step size > 0 in seconds, got {max_step!r}")
    if first_step is not None:
        _validate.positive("first_step", first_step, "s")
    if isinstance(refine, bool) or not isinstance(refine, int | np.integer) or refine < 1:
        raise ValueError(f"refine must be a whole number >= 1, got {refine!r}")
    event_funs = _check_events(events)
    segments = _segments(ts, breakpoints)

    _check_derivative(fun, float(ts[0]), z_start)

    dense_request = ts.size > 2
    refine_matrix = _refine_matrix(refine) if refine > 1 and not dense_request else None
    direction = 1.0 if ts[-1] > ts[0] else -1.0

    t_out: list = [np.array([ts[0]])]
    z_out: list = [z_start[None, :]]
    next_request = 1  # index into ts of the next requested output time
    t_events: list[list[float]] = [[] for _ in event_funs]
    z_events: list[list[np.ndarray]] = [[] for _ in event_funs]
    g_old = [float(ev(float(ts[0]), z_start)) for ev in event_funs]
    nfev, nsteps, status, message = 1, 0, 0, "The solver reached the end of tspan."

    z = z_start
    for k, (seg_start, seg_end) in enumerate(segments):
        # After a breakpoint, start one floating-point number past it so that
        # fun sees the new side of the jump (e.g. y = 0.15 m, not 0, just after
        # a step defined with `t <= 2`).
        t_begin = seg_start if k == 0 else float(np.nextafter(seg_start, direction * np.inf))
        solver = RK45(
            fun, t_begin, z, seg_end, max_step=max_step, rtol=rtol_v, atol=atol_v,
            first_step=first_step, vectorized=False,
        )
        while solver.status == "running":
            reason = solver.step()
            if solver.status == "failed":
                status = -1
                message = _diagnose_failure(fun, solver, reason)
                warnings.warn(message, RuntimeWarning, stacklevel=2)
                break
            nsteps += 1
            t_old, t_new = solver.t_old, solver.t
            t_stop, z_stop = None, None
            if event_funs:
                t_stop, z_stop = _handle_events(event_funs, g_old, solver, t_events, z_events)
            t_end = t_new if t_stop is None else t_stop

            # This step's output: the requested times that fall inside it, or
            # (two-element tspan) its refine points and its end.
            if dense_request:
                stop = next_request
                while stop < ts.size and direction * (ts[stop] - t_end) <= 0:
                    stop += 1
                if stop > next_request:
                    wanted = ts[next_request:stop]
                    t_out.append(wanted)
                    z_out.append(_interpolate(solver, wanted))
                    next_request = stop
            else:
                if refine_matrix is not None:
                    h = t_new - t_old
                    inner_t = t_old + h * (np.arange(1, refine) / refine)
                    inner_z = (solver.y_old[:, None] + h * (solver.K.T @ refine_matrix)).T
                    keep = direction * (inner_t - t_end) < 0
                    t_out.append(inner_t[keep])
                    z_out.append(inner_z[keep])
                if t_stop is None:
                    t_out.append(np.array([t_new]))
                    z_out.append(solver.y[None, :])
            if t_stop is not None:
                # As in MATLAB, the output ends with the event point itself.
                if t_out[-1][-1] != t_stop:
                    t_out.append(np.array([t_stop]))
                    z_out.append(z_stop[None, :])
                status = 1
                message = f"A terminal event occurred at t = {t_stop:.6g} s."
                break
        nfev += solver.nfev
        if status != 0:
            break
        z = solver.y

    return ODEResult(
        t=np.concatenate(t_out),
        Z=np.concatenate(z_out, axis=0),
        t_events=[np.asarray(te, dtype=float) for te in t_events],
        z_events=[np.asarray(ze, dtype=float).reshape(-1, n) for ze in z_events],
        nfev=int(nfev),
        nsteps=nsteps,
        status=status,
        message=message,
    )


def _handle_events(
    event_funs: list, g_old: list[float], solver: RK45, t_events: list, z_events: list
) -> tuple[float | None, np.ndarray | None]:
    """Record zero crossings inside the step just taken.

    Returns the time and state of the first terminal event in the step, or
    (None, None) if the integration should go on.
    """
    t_old, t_new = solver.t_old, solver.t
    found: list[tuple[float, int]] = []
    g_new = [float(ev(t_new, solver.y)) for ev in event_funs]
    for k, ev in enumerate(event_funs):
        a, b = g_old[k], g_new[k]
        want = getattr(ev, "direction", 0)
        up = a < 0 <= b
        down = a > 0 >= b
        if (up and want >= 0) or (down and want <= 0):
            if b == 0:
                t_root = t_new
            else:
                dense = solver.dense_output()
                t_root = brentq(
                    lambda t, ev=ev, dense=dense: float(ev(t, dense(t))),
                    t_old, t_new, xtol=4 * np.finfo(float).eps * max(1.0, abs(t_new)),
                )
            found.append((t_root, k))
    found.sort(key=lambda item: solver.direction * item[0])
    g_old[:] = g_new
    for t_root, k in found:
        z_root = np.array(solver.y if t_root == t_new else solver.dense_output()(t_root))
        t_events[k].append(t_root)
        z_events[k].append(z_root)
        if getattr(event_funs[k], "terminal", False):
            return t_root, z_root  # later crossings in this step never happen
    return None, None


def _diagnose_failure(fun: Derivative, solver: RK45, reason: str | None) -> str:
    """Turn SciPy's terse failure into a sentence that says what went wrong."""
    t, z = solver.t, solver.y
    try:
        value = np.asarray(fun(t, z), dtype=float)
    except Exception:  # the student's function itself broke: let its error show
        raise
    if not np.isfinite(value).all():
        raise ValueError(
            f"fun returned non-finite values {value} at t = {t:.6g} s, z = {z}: "
            "the solution blew up or the equations divide by zero there"
        )
    return (
        f"ode45 stopped at t = {t:.6g} s: the step size needed to meet rtol/atol fell "
        f"below what floating point can resolve ({reason}). The equations are probably "
        "stiff or discontinuous there; add a breakpoint or an event, or loosen rtol."
    )
