"""The stepping engine behind ``vdlab.ode45`` and ``vdlab.solve`` (private).

``run`` takes arguments already checked by ``vdlab.solver`` and integrates
piece by piece (between breakpoints). Each piece is stepped with SciPy's RK45
(Dormand-Prince 5(4), MATLAB's ode45); ``solve`` may finish it with LSODA when
RK45's step size is held down by stability (stiffness) or collapses.

Per step only what the output needs is kept (the step's end, state and
Runge-Kutta stages, or LSODA's interpolant); the output points are computed
for a whole stretch of steps at once afterwards, which keeps the stepping loop
as lean as a bare ``solve_ivp`` loop.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from scipy.integrate import LSODA, RK45
from scipy.optimize import brentq

from vdlab import _dopri
from vdlab._validate import ALIASING_MESSAGE, show

# Stiffness test (Hairer & Wanner, Solving ODEs II, section IV.2): at the end of
# a Dormand-Prince step, |f(y1) - f(y6)| / |y1 - y6| estimates |lambda|, both
# stages sitting at t + h. |h lambda| near 3.3 puts the step on the method's
# stability boundary: stability, not accuracy, chooses the step size.
STIFF_HLAMBDA = 3.25
STIFF_RUN = 15  # steps at the boundary that mean "stiff" (as in Hairer's DOPRI5) ...
STIFF_RESET = 6  # ... unless this many steps in a row between them were not
STIFF_AFTER = 100  # steps in a piece before the test runs: cheap solves stay pure ode45
WORTH_SWITCHING = 100  # switch only if ode45 would still need this many steps
# Cost, checked every STIFF_AFTER steps: also switch once ode45 has taken SLOW_STEPS
# steps in a piece, or would need more than that many further steps. Hairer's test
# can miss stiffness that grows as the solve goes on (a tyre near standstill,
# |lambda| ~ 1/Vx, where the estimate stays near |h lambda| ~ 1.5).
SLOW_STEPS = 1000
PREDICT_AFTER = 1000  # steps in a piece before the step budget is extrapolated
_F64 = np.dtype(float)


@dataclass(frozen=True)
class Event:
    """One zero-crossing condition, ``value(t, z) -> float``."""

    value: Callable[[float, np.ndarray], float]
    terminal: bool
    direction: float


@dataclass
class Outcome:
    """Everything ``run`` found; ``vdlab.solver`` turns it into an ODEResult."""

    t: np.ndarray
    Z: np.ndarray
    t_events: list[np.ndarray]
    z_events: list[np.ndarray]
    nfev: int
    nsteps: int
    status: int
    message: str
    method: str


@dataclass
class _Run:
    """What accumulates over the pieces of one solve."""

    caller: str
    events: list[Event]
    opts: dict
    t_final: float
    t_out: list = field(default_factory=list)
    z_out: list = field(default_factory=list)
    t_events: list = field(default_factory=list)
    z_events: list = field(default_factory=list)
    g_old: list = field(default_factory=list)
    nsteps: int = 0
    status: int = 0
    message: str = "The solver reached the end of tspan."
    switched_at: float | None = None
    switch_reason: str = ""


def read_only(z: np.ndarray) -> np.ndarray:
    """A view of z that raises on any write (student code gets this, never the solver's array)."""
    view = z.view()
    view.flags.writeable = False
    return view


def wrap_derivative(fun: Callable, n: int, caller: str) -> Callable[[float, list], list]:
    """fun(t, z) as the stepper calls it: a list of floats in, a list of n floats out.

    ``fun`` receives a new read-only array: a write into it raises with
    ALIASING_MESSAGE instead of silently changing the solver's state. The
    wrapper counts its calls in ``rhs.calls[0]``.
    """
    shape = (n,)
    calls = [0]

    def rhs(t: float, values: list) -> list:
        calls[0] += 1
        z = np.array(values)
        z.setflags(write=False)
        try:
            out = fun(t, z)
        except ValueError as exc:
            _raise_if_aliasing(exc, t)
            if not all(-math.inf < v < math.inf for v in values):
                raise _overflow(caller, t, z) from exc
            raise
        if type(out) is np.ndarray and out.dtype is _F64 and out.shape == shape:
            return out.tolist()  # the usual case, checked in a few hundred nanoseconds
        return _as_derivative(out, t, n).tolist()

    rhs.calls = calls  # type: ignore[attr-defined]
    return rhs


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
        f"{caller}'s trial state overflowed to z = {y} at t = {t:.6g} s: the derivatives are "
        "too large to integrate. A parameter is probably far outside its physical range, "
        "or the solution grows without bound."
    )


def _as_derivative(out: object, t: float, n: int) -> np.ndarray:
    """The slow path: lists, columns and every kind of wrong answer, explained."""
    where = f"at t = {t:.6g} s"
    if out is None:
        raise TypeError(f"fun returned None {where}: does your function end with `return zdot`?")
    try:
        arr = np.asarray(out)
    except ValueError:  # ragged lists
        arr = np.asarray(out, dtype=object)
    if arr.dtype.kind == "c":
        raise TypeError(
            f"fun returned complex values {show(out)} {where}: the derivative must be real "
            "(a square root or power of a negative number?); the imaginary part would be lost"
        )
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"fun must return {n} numbers, got {show(out)} {where}")
    if arr.shape != (n,):
        if arr.size == n and arr.ndim == 2 and 1 in arr.shape:  # a MATLAB column (n, 1)
            arr = arr.reshape(n)
        else:
            raise ValueError(
                f"fun returned shape {arr.shape} {where}, but z0 has {n} states: the "
                f"derivative must have the same length as the state (got {show(out)})"
            )
    return arr.astype(float)


def check_first_call(rhs: Callable, t0: float, z0: list) -> list:
    """Call fun once at the start, so a mistake is reported in plain words; return f(t0, z0)."""
    value = rhs(t0, z0)
    if not all(-math.inf < v < math.inf for v in value):
        raise ValueError(
            f"fun returned non-finite values {value} at t = {t0:.6g} s, z = {z0}: "
            "look for a division by zero or a parameter that is NaN"
        )
    return value


@lru_cache(maxsize=16)
def refine_weights(refine: int) -> np.ndarray:
    """Interpolation weights (stages x refine-1) for points at k/refine of a step."""
    fractions = np.arange(1, refine) / refine
    return RK45.P @ np.stack([fractions**p for p in range(1, RK45.P.shape[1] + 1)])


def _dense_values(t_old, h, y_old, K, times) -> np.ndarray:
    """Dormand-Prince's 4th-order interpolant, evaluated for many steps at once.

    Row i of the result is the state at times[i], which lies in the step that
    started at t_old[i] with length h[i], start state y_old[i] and stages K[i].
    """
    sigma = (times - t_old) / h
    powers = np.stack([sigma**p for p in range(1, RK45.P.shape[1] + 1)], axis=1)
    Q = np.einsum("ikn,kp->inp", K, RK45.P)
    return y_old + h[:, None] * np.einsum("inp,ip->in", Q, powers)


def _stretch_output(t_begin, ends, ys, fractions, requested, direction, t_limit,
                    at_times, at_fractions) -> tuple[np.ndarray, np.ndarray]:
    """Output times and states for a stretch of accepted steps.

    ``ys`` (steps, n) are the states at the step ends ``ends``. ``requested`` is
    None for a two-element tspan (step ends plus refine points), else the array
    of requested times. ``t_limit`` cuts the output at a terminal event.
    ``at_times(step, times)`` interpolates inside the given steps;
    ``at_fractions(inner_t)`` gives the refine points, shape (steps, refine-1, n).
    """
    starts = np.concatenate([[t_begin], ends[:-1]])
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
        return times, at_times(step, times)
    if fractions.size == 0:
        times, states = ends, ys
    else:
        inner_t = starts[:, None] + (ends - starts)[:, None] * fractions[None, :]
        inner_z = at_fractions(inner_t)
        times = np.concatenate([inner_t, ends[:, None]], axis=1).ravel()
        states = np.concatenate([inner_z, ys[:, None, :]], axis=1).reshape(-1, ys.shape[1])
    if t_limit is not None:
        keep = direction * (times - t_limit) < 0
        times, states = times[keep], states[keep]
    return times, states


def _rk45_output(t_begin, z_begin, ends, ys, K, fractions, requested, direction, t_limit):
    starts = np.concatenate([[t_begin], ends[:-1]])
    y_starts = np.concatenate([z_begin[None, :], ys[:-1]])
    h = ends - starts

    def at_times(step, times):
        return _dense_values(starts[step], h[step], y_starts[step], K[step], times)

    def at_fractions(inner_t):
        # The refine points sit at the same fractions of every step, so the
        # interpolation weights are one fixed (stages x points) matrix and all
        # steps are interpolated with a single batched matrix product.
        weights = refine_weights(fractions.size + 1)
        return y_starts[:, None, :] + h[:, None, None] * (
            K.transpose(0, 2, 1) @ weights).transpose(0, 2, 1)

    return _stretch_output(t_begin, ends, ys, fractions, requested, direction, t_limit,
                           at_times, at_fractions)


def _dense_output(t_begin, ends, ys, denses, fractions, requested, direction, t_limit):
    def at_times(step, times):
        return np.array([denses[s](t) for s, t in zip(step, times, strict=True)])

    def at_fractions(inner_t):
        return np.stack([denses[s](inner_t[s]).T for s in range(len(denses))])

    return _stretch_output(t_begin, ends, ys, fractions, requested, direction, t_limit,
                           at_times, at_fractions)


def _handle_events(run: _Run, t_old: float, t_new: float, y_new: list,
                   dense: Callable[[], Callable], direction: float):
    """Record zero crossings inside the step just taken.

    ``dense()`` gives the step's interpolant z(t). Returns the time and state
    of the first terminal event in the step, or (None, None) to go on.
    """
    z_new = np.array(y_new)
    z_new.flags.writeable = False
    g_new = [ev.value(t_new, z_new) for ev in run.events]
    found: list[tuple[float, int]] = []
    for k, ev in enumerate(run.events):
        a, b = run.g_old[k], g_new[k]
        up = a < 0 <= b
        down = a > 0 >= b
        if (up and ev.direction >= 0) or (down and ev.direction <= 0):
            if b == 0:
                t_root = t_new
            else:
                z = dense()
                t_root = brentq(
                    lambda t, ev=ev, z=z: ev.value(t, read_only(z(t))),
                    t_old, t_new, xtol=4 * np.finfo(float).eps * max(1.0, abs(t_new)),
                )
            found.append((t_root, k))
    found.sort(key=lambda item: direction * item[0])
    run.g_old[:] = g_new
    for t_root, k in found:
        z_root = np.array(y_new) if t_root == t_new else dense()(t_root)
        run.t_events[k].append(t_root)
        run.z_events[k].append(z_root)
        if run.events[k].terminal:
            return t_root, z_root  # later crossings in this step never happen
    return None, None


def _count_step(run: _Run, t: float, step_size: float, steps_here: int, t_begin: float) -> None:
    """The step budget: fail at once when the solve would take more than max_steps."""
    run.nsteps += 1
    budget = run.opts["max_steps"]
    if run.nsteps <= budget and (steps_here < PREDICT_AFTER or steps_here % 100):
        return
    predicted = float(run.nsteps)
    remaining = abs(run.t_final - t)
    if run.nsteps <= budget:
        # The more hopeful of two predictions: at the last step's size, or at
        # the average pace of this piece so far.
        by_size = remaining / max(step_size, 1e-300)
        by_pace = steps_here * remaining / max(abs(t - t_begin), 1e-300)
        predicted += min(by_size, by_pace)
        if predicted <= budget:
            return
    hint = (" If the equations are stiff (a very stiff spring, a tiny mass or inertia), "
            "vdlab.solve finishes them with a stiff solver.") if run.caller == "ode45" else ""
    raise RuntimeError(
        f"{run.caller} stopped at t = {t:.6g} s after {run.nsteps} steps: reaching "
        f"t = {run.t_final:g} s would take about {predicted:.3g} steps at the present step size "
        f"({step_size:.3g} s), more than max_steps = {budget}. Shorten tspan, loosen "
        f"rtol/atol (now {show(run.opts['rtol'])}/{show(run.opts['atol'])}), or raise "
        f"max_steps.{hint}"
    )


def _finite_only(rhs: Callable) -> Callable[[float, list], list]:
    """rhs that raises, naming t and z, as soon as fun returns NaN or inf."""
    def checked(t: float, y: list) -> list:
        value = rhs(t, y)
        if not all(-math.inf < v < math.inf for v in value):
            raise ValueError(
                f"fun returned non-finite values {value} at t = {t:.6g} s, z = {y}: "
                "the solution blew up or the equations divide by zero there"
            )
        return value

    return checked


def _diagnose_failure(rhs: Callable, t: float, y: list, h_try: float, direction: float,
                      tolerances: tuple, caller: str) -> str:
    """Turn a collapsed step size into a sentence that says what went wrong.

    A non-finite derivative anywhere in a trial step makes the solver reject it
    and shrink the step until it gives up, so one trial step is re-run with the
    step size that was first tried, to find and name the culprit.
    """
    checked = _finite_only(rhs)
    rtol, atol = tolerances
    _dopri.step(checked, t, y, checked(t, y), h_try, t + direction * 2 * h_try, math.inf,
                direction, rtol, atol)
    return (
        f"{caller} stopped at t = {t:.6g} s: the step size needed to meet rtol/atol fell "
        "below what floating point can resolve. The equations are probably stiff or "
        "discontinuous there, or the solution grows without bound "
        f"(largest |z| = {max(abs(v) for v in y):.3g}); add a breakpoint or an event, "
        "or loosen rtol."
    )


def _per_state(value: float | np.ndarray, n: int) -> list:
    return np.broadcast_to(value, (n,)).tolist()


def _fail(run: _Run, rhs: Callable, t: float, y: list, h_try: float, direction: float) -> None:
    n = len(y)
    tolerances = (_per_state(run.opts["rtol"], n), _per_state(run.opts["atol"], n))
    run.status = -1
    run.message = _diagnose_failure(rhs, t, y, h_try, direction, tolerances, run.caller)
    warnings.warn(run.message, RuntimeWarning, stacklevel=5)


def _save(run: _Run, t_part: np.ndarray, z_part: np.ndarray) -> None:
    run.t_out.append(t_part)
    run.z_out.append(z_part)


def _dopri_phase(run: _Run, rhs: Callable, piece: tuple, y: list, f: list | None,
                 h0: float | None, stiff_fallback: bool, requested, fractions):
    """Step one piece with Dormand-Prince (ode45).

    Returns (t, y) where it stopped and the reason to switch to LSODA, or None.
    """
    (_start, end, t_begin, t_bound), is_last = piece
    o = run.opts
    n = len(y)
    rtol, atol = _per_state(o["rtol"], n), _per_state(o["atol"], n)
    max_step = o["max_step"]
    direction = 1.0 if t_bound >= t_begin else -1.0
    if f is None:
        f = rhs(t_begin, y)
    if h0 is None:
        h0 = _dopri.initial_step(rhs, t_begin, y, f, t_bound, max_step, direction, rtol, atol)
    keep_stages = bool(fractions.size) or requested is not None
    t, h_abs = t_begin, h0
    y_begin = y
    ends, states, stages = [], [], []
    t_stop = z_stop = switch = None
    stiff_steps = calm_steps = 0
    finished = t == t_bound
    while not finished:
        result = _dopri.step(rhs, t, y, f, h_abs, t_bound, max_step, direction, rtol, atol)
        if result is None:  # the step size collapsed
            if not stiff_fallback:
                _fail(run, rhs, t, y, min(h_abs, max_step), direction)
                break
            # a NaN raises here, naming t; otherwise the stiff solver takes over
            _diagnose_failure(rhs, t, y, min(h_abs, max_step), direction, (rtol, atol),
                              run.caller)
            switch = "its step size collapsed"
            break
        t_old, y_old = t, y
        t, y, f, K, h_abs, _tried = result
        ends.append(t)
        states.append(y)
        if keep_stages:
            stages.append(K)
        _count_step(run, t, abs(t - t_old), len(ends), t_begin)
        if run.events:
            t_stop, z_stop = _handle_events(
                run, t_old, t, y,
                lambda t_old=t_old, t=t, y_old=y_old, K=K: _dopri.interpolant(t_old, t, y_old, K),
                direction)
            if t_stop is not None:
                break
        finished = direction * (t - t_bound) >= 0
        if stiff_fallback and len(ends) >= STIFF_AFTER and not finished:
            if _dopri.looks_stiff(K, STIFF_HLAMBDA):
                stiff_steps, calm_steps = stiff_steps + 1, 0
            else:
                calm_steps += 1
                if calm_steps >= STIFF_RESET:
                    stiff_steps = 0
            if stiff_steps >= STIFF_RUN and abs(t_bound - t) > WORTH_SWITCHING * abs(t - t_old):
                switch = "the problem is stiff (ode45's step size sat at its stability limit)"
                break
            # the more hopeful of two predictions: at the last step's size or at the pace so far
            remaining, h_last = abs(t_bound - t), abs(t - t_old)
            left = min(remaining / h_last,
                       len(ends) * remaining / max(abs(t - t_begin), 1e-300))
            if len(ends) % STIFF_AFTER == 0 and (
                    left > SLOW_STEPS or (len(ends) >= SLOW_STEPS and left > WORTH_SWITCHING)):
                switch = (f"it was slow ({len(ends)} steps so far, about {left:.3g} more at "
                          f"its step size of {h_last:.3g} s)")
                break
    if ends:
        t_ends = np.array(ends)
        if finished and not is_last:
            t_ends[-1] = end  # label the piece's end with the breakpoint itself
        ys = np.array(states)
        K_all = np.array(stages) if stages else None
        _save(run, *_rk45_output(t_begin, np.array(y_begin), t_ends, ys, K_all, fractions,
                                 requested, direction, t_stop))
    _end_at_event(run, t_stop, z_stop)
    return t, y, switch


def _lsoda_phase(run: _Run, rhs: Callable, piece: tuple, t_begin: float, y: list,
                 requested, fractions) -> list:
    """Step (the rest of) one piece with LSODA. Returns the state where it stopped."""
    (_start, end, _t_piece, t_bound), is_last = piece
    o = run.opts
    direction = 1.0 if t_bound >= t_begin else -1.0
    checked = _finite_only(rhs)  # LSODA has no step rejection to stop at a NaN
    solver = LSODA(lambda t, z: np.array(checked(float(t), z.tolist())), t_begin, np.array(y),
                   t_bound, max_step=o["max_step"], rtol=o["rtol"], atol=o["atol"])
    ends, states, denses = [], [], []
    t_stop = z_stop = None
    while solver.status == "running":
        t_old, y_old = solver.t, solver.y
        solver.step()
        if solver.status == "failed":
            h_try = max(solver.step_size or 0.0, 1e-3 * abs(t_bound - t_old))
            _fail(run, rhs, float(t_old), y_old.tolist(), h_try, direction)
            break
        ends.append(solver.t)
        states.append(solver.y)
        denses.append(solver.dense_output())
        _count_step(run, solver.t, solver.step_size, len(ends), t_begin)
        if run.events:
            t_stop, z_stop = _handle_events(run, solver.t_old, solver.t, solver.y.tolist(),
                                            lambda: denses[-1], direction)
            if t_stop is not None:
                break
    if ends:
        t_ends = np.array(ends)
        if solver.status == "finished" and not is_last:
            t_ends[-1] = end
        _save(run, *_dense_output(t_begin, t_ends, np.array(states), denses, fractions,
                                  requested, direction, t_stop))
    _end_at_event(run, t_stop, z_stop)
    return solver.y.tolist()


def _end_at_event(run: _Run, t_stop, z_stop) -> None:
    if t_stop is not None:
        # As in MATLAB, the output ends with the event point itself.
        run.t_out.append(np.array([t_stop]))
        run.z_out.append(z_stop[None, :])
        run.status = 1
        run.message = f"A terminal event occurred at t = {t_stop:.6g} s."


def run(caller: str, fun: Callable, ts: np.ndarray, z0: np.ndarray, opts: dict,
        events: list[Event], pieces: list, stiff_fallback: bool) -> Outcome:
    """Integrate over ``pieces`` (from split_at_breakpoints); all arguments already checked."""
    n = z0.size
    rhs = wrap_derivative(fun, n, caller)
    t0 = float(ts[0])
    f = check_first_call(rhs, t0, z0.tolist())
    r = _Run(caller, events, opts, float(ts[-1]), t_out=[ts[:1]], z_out=[z0[None, :]],
             t_events=[[] for _ in events], z_events=[[] for _ in events])
    r.g_old = [ev.value(t0, read_only(z0)) for ev in events]
    requested = ts if ts.size > 2 else None
    fractions = np.arange(1, opts["refine"]) / opts["refine"]  # refine points in a step
    y = z0.tolist()
    for k, (start, end, t_begin, t_bound) in enumerate(pieces):
        piece = ((start, end, t_begin, t_bound), k == len(pieces) - 1)
        if r.switched_at is None:
            first = opts["first_step"]
            h0 = None if (first is None or k > 0) else min(first, abs(t_bound - t_begin))
            t, y, switch = _dopri_phase(r, rhs, piece, y, f if k == 0 else None, h0,
                                        stiff_fallback, requested, fractions)
            if switch is None:
                if r.status != 0:
                    break
                continue
            r.switched_at, r.switch_reason = t, switch
            t_begin = t
        y = _lsoda_phase(r, rhs, piece, t_begin, y, requested, fractions)
        if r.status != 0:
            break

    method = "ode45"
    message = r.message
    if r.switched_at is not None:
        method = f"ode45, then LSODA from t = {r.switched_at:.6g} s"
        message += (f" ode45 handed over to LSODA (a stiff solver) at t = {r.switched_at:.6g} s: "
                    f"{r.switch_reason}.")
    return Outcome(
        t=np.concatenate(r.t_out),
        Z=np.concatenate(r.z_out, axis=0),
        t_events=[np.asarray(te, dtype=float) for te in r.t_events],
        z_events=[np.asarray(ze, dtype=float).reshape(-1, n) for ze in r.z_events],
        nfev=int(rhs.calls[0]),
        nsteps=r.nsteps,
        status=r.status,
        message=message,
        method=method,
    )
