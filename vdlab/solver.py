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
from typing import TYPE_CHECKING

import numpy as np

from vdlab import _validate

# SciPy is imported inside the functions that use it: `import scipy.integrate` takes
# longer than the rest of `import vdlab` together, and a script that never solves
# should not wait for it (the first ode45 call pays once; later imports are free).
if TYPE_CHECKING:
    from scipy.integrate import RK45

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


_WEIGHTS: dict[int, np.ndarray] = {}


def _refine_weights(refine: int) -> np.ndarray:
    """Interpolation weights (stages x refine-1) for points at k/refine of a step."""
    from scipy.integrate import RK45

    if refine not in _WEIGHTS:
        fractions = np.arange(1, refine) / refine
        _WEIGHTS[refine] = RK45.P @ np.stack(
            [fractions**p for p in range(1, RK45.P.shape[1] + 1)]
        )
    return _WEIGHTS[refine]


def _dense_values(t_old, h, y_old, K, times) -> np.ndarray:
    """Dormand-Prince's 4th-order interpolant, evaluated for many steps at once.

    Row i of the result is the state at times[i], which lies in the step that
    started at t_old[i] with length h[i], start state y_old[i] and stages K[i].
    """
    from scipy.integrate import RK45

    sigma = (times - t_old) / h
    powers = np.stack([sigma**p for p in range(1, RK45.P.shape[1] + 1)], axis=1)
    Q = np.einsum("ikn,kp->inp", K, RK45.P)
    return y_old + h[:, None] * np.einsum("inp,ip->in", Q, powers)


def _segment_output(t_begin, z_begin, ends, ys, step_K, fractions, requested, direction,
                    t_limit=None) -> tuple[np.ndarray, np.ndarray]:
    """Output times and states for one segment of accepted steps.

    ``ys`` (steps, n) are the states at the step ends ``ends``; ``step_K``
    (steps, stages, n) the Runge-Kutta stages of each step. ``requested`` is None
    for a two-element tspan (step ends plus refine points), else the array of
    requested times. ``t_limit`` cuts the output at a terminal event.
    """
    starts = np.concatenate([[t_begin], ends[:-1]])
    y_starts = np.concatenate([z_begin[None, :], ys[:-1]])
    h = ends - starts
    limit = ends[-1] if t_limit is None else t_limit
    if requested is not None:
        inside = (direction * (requested - starts[0]) > 0) & (direction * (requested - limit) <= 0)
        times = requested[inside]
        if t_limit is not None:
            times = times[times != t_limit]  # the event point is appended by the caller
        if times.size == 0:
            return times, np.empty((0, ys.shape[1]))
        step = np.searchsorted(direction * ends, direction * times, side="left")
        step = np.minimum(step, ends.size - 1)
        return times, _dense_values(starts[step], h[step], y_starts[step], step_K[step], times)
    if fractions.size == 0:
        times, states = ends, ys
    else:
        # The refine points sit at the same fractions of every step, so the
        # interpolation weights are one fixed (stages x points) matrix and all
        # steps are interpolated with a single batched matrix product.
        weights = _refine_weights(fractions.size + 1)
        K = step_K.transpose(0, 2, 1)  # (steps, n, stages)
        inner_z = y_starts[:, None, :] + h[:, None, None] * (K @ weights).transpose(0, 2, 1)
        inner_t = starts[:, None] + h[:, None] * fractions[None, :]
        times = np.concatenate([inner_t, ends[:, None]], axis=1).ravel()
        states = np.concatenate([inner_z, ys[:, None, :]], axis=1).reshape(-1, ys.shape[1])
    if t_limit is not None:
        keep = direction * (times - t_limit) < 0
        times, states = times[keep], states[keep]
    return times, states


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
    if type(value) is float and 0 <= value < np.inf:  # the usual case, checked quickly
        return value
    arr = np.asarray(value, dtype=float) if not isinstance(value, str) else None
    if arr is None or arr.ndim > 1 or (arr.ndim == 1 and arr.size != n):
        raise ValueError(f"{name} must be a number or a list of {n} numbers, got {value!r}")
    if not (np.isfinite(arr).all() and (arr >= 0).all()):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    return arr if arr.ndim else float(arr)


def _check_events(events: object) -> list[Callable]:
    if events is None:
        return []
    if callable(events):
        return [events]
    if isinstance(events, str) or not hasattr(events, "__iter__"):
        raise TypeError(f"events must be a function ev(t, z) or a list of them, got {events!r}")
    funs = list(events)
    for k, ev in enumerate(funs):
        if not callable(ev):
            raise TypeError(f"events[{k}] must be a function ev(t, z), got {ev!r}")
    return funs


def _segments(ts: np.ndarray, breakpoints: object) -> list[tuple[float, float, float, float]]:
    """The pieces between breakpoints: (start, end, integrate_from, integrate_to) each.

    Around a breakpoint b, integration stops one floating-point number short of
    b and restarts one number past it: the right-hand side is then never
    evaluated at b itself, so it sees the correct side of the jump whether the
    jump is written `t <= b` or `t < b`. (The state moves by ~1e-16 * |dz/dt|
    across the gap: nothing measurable.) Output times keep the labels start/end.
    """
    t0, tf = float(ts[0]), float(ts[-1])
    if breakpoints is None or (isinstance(breakpoints, tuple | list) and not breakpoints):
        return [(t0, tf, t0, tf)]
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
    forward = np.inf if tf > t0 else -np.inf
    pieces = []
    for k, (start, end) in enumerate(zip(edges[:-1], edges[1:], strict=True)):
        begin = start if k == 0 else float(np.nextafter(start, forward))
        stop = end if k == len(edges) - 2 else float(np.nextafter(end, -forward))
        pieces.append((start, end, begin, stop))
    return pieces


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
    from scipy.integrate import RK45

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

    direction = 1.0 if ts[-1] > ts[0] else -1.0
    requested = ts if ts.size > 2 else None
    fractions = np.arange(1, refine) / refine  # where the refine points sit in a step

    t_out: list[np.ndarray] = [ts[:1]]
    z_out: list[np.ndarray] = [z_start[None, :]]
    t_events: list[list[float]] = [[] for _ in event_funs]
    z_events: list[list[np.ndarray]] = [[] for _ in event_funs]
    g_old = [float(ev(float(ts[0]), z_start)) for ev in event_funs]
    nfev, nsteps, status, message = 1, 0, 0, "The solver reached the end of tspan."

    keep_stages = refine > 1 or requested is not None or bool(event_funs)
    z = z_start
    last = len(segments) - 1
    for k, (_seg_start, seg_end, t_begin, t_bound) in enumerate(segments):
        h0 = None if (first_step is None or k > 0) else min(first_step, abs(t_bound - t_begin))
        solver = RK45(fun, t_begin, z, t_bound, max_step=max_step, rtol=rtol_v, atol=atol_v,
                      first_step=h0, vectorized=False)
        # Per step, keep only what interpolation needs; the output is built for
        # the whole segment at once afterwards, which keeps the loop as lean as
        # a bare solve_ivp loop.
        step_t, step_y, step_K = [], [], []
        t_stop = z_stop = None
        while solver.status == "running":
            reason = solver.step()
            if solver.status == "failed":
                status = -1
                message = _diagnose_failure(fun, solver, reason)
                warnings.warn(message, RuntimeWarning, stacklevel=2)
                break
            step_t.append(solver.t)
            step_y.append(solver.y)  # a new array each step, safe to keep
            if keep_stages:
                step_K.append(solver.K.copy())  # K is overwritten in place
            if event_funs:
                t_stop, z_stop = _handle_events(event_funs, g_old, solver, t_events, z_events)
                if t_stop is not None:
                    status = 1
                    message = f"A terminal event occurred at t = {t_stop:.6g} s."
                    break
        nfev += solver.nfev
        nsteps += len(step_t)
        if step_t:
            ends = np.array(step_t)
            if k < last and status == 0:
                ends[-1] = seg_end  # label the segment's end with the breakpoint itself
            # np.concatenate + reshape stacks the per-step arrays several times faster
            # than np.array(list_of_arrays), which inspects every element.
            ys = np.concatenate(step_y).reshape(len(step_y), n)
            stages = np.concatenate(step_K).reshape(len(step_K), -1, n) if step_K else None
            seg_t, seg_z = _segment_output(
                t_begin, z, ends, ys, stages, fractions, requested, direction, t_limit=t_stop,
            )
            t_out.append(seg_t)
            z_out.append(seg_z)
        if t_stop is not None:
            # As in MATLAB, the output ends with the event point itself.
            t_out.append(np.array([t_stop]))
            z_out.append(z_stop[None, :])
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
    from scipy.optimize import brentq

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
        "stiff or discontinuous there, or the solution grows without bound "
        f"(largest |z| = {np.max(np.abs(z)):.3g}); add a breakpoint or an event, or loosen rtol."
    )
