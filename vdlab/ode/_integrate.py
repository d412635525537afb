"""The stepping loop behind ``vdlab.ode45`` and ``vdlab.solve`` (private).

``run`` takes arguments already checked by ``vdlab.ode.solver`` and integrates
piece by piece (between breakpoints). One loop (``_piece``) takes the steps,
counts them against the budget, finds the events and decides when to switch
solver; the steps themselves come from one of two steppers with the same small
interface:

* ``_Ode45``: Dormand-Prince 5(4), MATLAB's ode45 (``vdlab.ode._dopri``, the
  method on Python floats);
* ``_Lsoda``: SciPy's LSODA, an implicit method once it sees stiffness.

``solve`` hands a piece over to LSODA when ode45's step size is held down by
stability (stiffness), when ode45 would take too many steps, or when its step
size collapses. Except after a collapse, the hand-over is a trial: if LSODA
turns out to need more evaluations of ``fun`` per second of simulated time than
ode45 did, the piece goes back to ode45 for good, so switching never costs
more than staying. ``solve(..., stiff=True)`` uses LSODA from the start.

Per step only what the output needs is kept (the step's end, state and
Runge-Kutta stages, or LSODA's interpolant); the output points are computed
for a whole stretch of steps at once afterwards, which keeps the loop lean.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from scipy.integrate import LSODA

from vdlab._validate import ALIASING_MESSAGE, odeint_order, show
from vdlab.ode import _dopri
from vdlab.ode._events import EventSet, crossings
from vdlab.ode._rhs import (
    check_first_call,
    finite,
    non_finite,
    wrap_derivative,
    written_for_odeint,
)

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
# A switch to LSODA is judged once it has spent as many calls of fun as
# ode45 spent in the same piece (at least TRIAL_CALLS): LSODA's first steps are
# small while it learns the problem, so an earlier verdict would be unfair.
TRIAL_CALLS = 600


@dataclass
class Outcome:
    """Everything ``run`` found; ``vdlab.ode.solver`` turns it into an ODEResult."""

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
    events: EventSet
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
    method: str = "ode45"  # which solvers did the work, and from when
    notes: list = field(default_factory=list)  # why the solver changed, for the message
    mode: str = ""  # the solver a piece ended with


@lru_cache(maxsize=16)
def refine_weights(refine: int) -> np.ndarray:
    """Interpolation weights (stages x refine-1) for points at k/refine of a step."""
    fractions = np.arange(1, refine) / refine
    return _dopri.P @ np.stack([fractions**p for p in range(1, _dopri.P.shape[1] + 1)])


def _dense_values(t_old, h, y_old, K, times) -> np.ndarray:
    """Dormand-Prince's 4th-order interpolant, evaluated for many steps at once.

    Row i of the result is the state at times[i], which lies in the step that
    started at t_old[i] with length h[i], start state y_old[i] and stages K[i].
    """
    sigma = (times - t_old) / h
    powers = np.stack([sigma**p for p in range(1, _dopri.P.shape[1] + 1)], axis=1)
    Q = np.einsum("ikn,kp->inp", K, _dopri.P)
    return y_old + h[:, None] * np.einsum("inp,ip->in", Q, powers)


def _handle_events(run: _Run, t_old: float, t_new: float, y_new: list,
                   dense: Callable[[], Callable], direction: float):
    """Record zero crossings inside the step just taken.

    ``dense()`` gives the step's interpolant z(t). Returns the time and state
    of the first terminal event in the step, or (None, None) to go on.
    """
    events = run.events
    g_new = events.values(t_new, np.array(y_new))
    found = crossings(events, t_old, run.g_old, t_new, g_new, dense, direction)
    run.g_old[:] = g_new
    for t_root, k in found:
        z_root = np.array(y_new) if t_root == t_new else dense()(t_root)
        run.t_events[k].append(t_root)
        run.z_events[k].append(z_root)
        if events.terminal[k]:
            return t_root, z_root  # later crossings in this step never happen
    return None, None


def _over_budget(run: _Run, t: float, step_size: float, steps_here: int,
                 t_begin: float) -> str | None:
    """Count a step; say why the solve would take more than max_steps, or None if it fits."""
    run.nsteps += 1
    budget = run.opts["max_steps"]
    if run.nsteps <= budget and (steps_here < PREDICT_AFTER or steps_here % 100):
        return None
    predicted = float(run.nsteps)
    remaining = abs(run.t_final - t)
    if run.nsteps <= budget:
        # The more hopeful of two predictions: at the last step's size, or at
        # the average pace of this stretch so far.
        by_size = remaining / max(step_size, 1e-300)
        by_pace = steps_here * remaining / max(abs(t - t_begin), 1e-300)
        predicted += min(by_size, by_pace)
        if predicted <= budget:
            return None
    rtol, atol = run.opts["rtol"], run.opts["atol"]
    if np.any(np.asarray(rtol) < 1e-3) or np.any(np.asarray(atol) < 1e-6):
        tolerances = f"loosen rtol/atol (now {show(rtol)}/{show(atol)}), "
    else:  # MATLAB's defaults are not what holds the step down: do not send anyone there
        tolerances = ""
    hint = (" If the equations are stiff (a very stiff spring, a tiny mass or inertia), "
            "vdlab.solve finishes them with a stiff solver.") if run.caller == "ode45" else ""
    return (
        f"{run.caller} stopped at t = {t:.6g} s after {run.nsteps} steps: reaching "
        f"t = {run.t_final:g} s would take about {predicted:.3g} steps at the present step size "
        f"({step_size:.3g} s), more than max_steps = {budget}. The step size is held down by "
        "the equations themselves (an input with many kinks, such as a rough road, or a fast "
        f"mode). Shorten tspan, {tolerances}or raise max_steps (max_steps="
        f"{int(1.5 * predicted):d} would do).{hint}"
    )


def _lsoda_loses(run: _Run, pace45: tuple, spent: int, covered: float, t: float,
                 over: str | None, steps: int) -> str | None:
    """Why the piece should go back from LSODA to ode45, or None to stay.

    ``pace45`` = (calls, seconds, steps) of ode45 before the hand-over; LSODA
    has made ``spent`` calls of fun and ``steps`` steps over ``covered`` seconds since.
    """
    calls45, seconds45, steps45 = pace45
    if over is not None:  # LSODA would exceed max_steps: would ode45 need fewer steps?
        remaining = abs(run.t_final - t)
        needed = steps45 * remaining / max(seconds45, 1e-300)
        needed_lsoda = steps * remaining / max(covered, 1e-300)
        # ode45's pace was measured over its first steps, the slowest (the first step is
        # small): it may well fit where it seems not to. If its pace beats LSODA's, it
        # finishes the piece and its own step count decides (kt = 3e8 on a 25 s run).
        if run.nsteps + needed <= run.opts["max_steps"] or needed < needed_lsoda:
            return (f"LSODA would need more than max_steps = {run.opts['max_steps']} steps, "
                    f"ode45 about {needed:.3g} more")
        return None
    if spent < max(calls45, TRIAL_CALLS) or spent * seconds45 <= calls45 * covered:
        return None
    return (f"LSODA needed {spent / max(covered, 1e-300):.3g} calls of fun per simulated "
            f"second, ode45 {calls45 / max(seconds45, 1e-300):.3g}")


def _diagnose_failure(rhs: Callable, t: float, y: list, h_try: float, direction: float,
                      tolerances: tuple, caller: str) -> str:
    """Turn a collapsed step size into a sentence that says what went wrong.

    A non-finite derivative anywhere in a trial step makes the solver reject it
    and shrink the step until it gives up, so one trial step is re-run with the
    step size that was first tried, to find and name the culprit.
    """
    def checked(t: float, y: list) -> list:  # rhs, raising at the first NaN or inf
        value = rhs(t, y)
        if not finite(value):
            raise non_finite(value, t, y)
        return value

    rtol, atol = tolerances
    _dopri.step(checked, t, y, checked(t, y), h_try, t + direction * 2 * h_try, math.inf,
                direction, rtol, atol)
    return (
        f"{caller} stopped at t = {t:.6g} s: the step size needed to meet rtol/atol fell "
        "below what floating point can resolve. The equations are probably stiff or "
        "discontinuous there, or the solution grows without bound "
        f"(largest |z| = {max(abs(v) for v in y):.3g}); add a breakpoint or an event"
        + (", or loosen rtol." if min(rtol) < 1e-3 or min(atol) < 1e-6 else
           " (rtol/atol are MATLAB's defaults, not the cause).")
    )


def _per_state(value: float | np.ndarray, n: int) -> list:
    return np.broadcast_to(value, (n,)).tolist()


def _fail(run: _Run, rhs: Callable, t: float, y: list, h_try: float, direction: float) -> None:
    n = len(y)
    tolerances = (_per_state(run.opts["rtol"], n), _per_state(run.opts["atol"], n))
    run.status = -1
    run.message = _diagnose_failure(rhs, t, y, h_try, direction, tolerances, run.caller)
    warnings.warn(run.message, RuntimeWarning, stacklevel=5)


class _Stepper:
    """What both steppers keep of their steps, and the output made from it.

    A stepper's ``interpolants(starts, ends, ys, fractions)`` gives ``at_times(step,
    times)``, the states at times inside the given steps, and ``at_fractions(inner_t)``,
    the refine points of every step, shape (steps, refine-1, n).
    """

    name = ""

    def __init__(self, t: float, y: list, t_bound: float):
        self.direction = 1.0 if t_bound >= t else -1.0
        self.t = self.t_old = self.t_begin = self.after = t
        self.y = y
        self.ends: list[float] = []
        self.states: list = []

    def output(self, ends: np.ndarray, requested, fractions, t_limit):
        """Output times and states for the stretch of accepted steps ending at ``ends``.

        ``requested`` is None for a two-element tspan (step ends plus refine points),
        else the requested times, of which those after ``self.after`` are this
        stretch's (a piece starting one number past a breakpoint b owns the times
        after b). ``t_limit`` cuts the output at a terminal event.
        """
        direction, ys = self.direction, np.array(self.states)
        starts = np.concatenate([[self.t_begin], ends[:-1]])
        at_times, at_fractions = self.interpolants(starts, ends, ys, fractions)
        limit = ends[-1] if t_limit is None else t_limit
        if requested is not None:
            ahead = direction * requested
            inside = (ahead > direction * self.after) & (ahead <= direction * limit)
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


class _Ode45(_Stepper):
    """Dormand-Prince steps from (t, y): what the loop needs of ode45."""

    name = "ode45"

    def __init__(self, run: _Run, rhs: Callable, t: float, y: list, f: list | None,
                 h0: float | None, t_bound: float, keep_stages: bool):
        super().__init__(t, y, t_bound)
        o, n = run.opts, len(y)
        self.rhs, self.t_bound, self.max_step = rhs, t_bound, o["max_step"]
        self.rtol, self.atol = _per_state(o["rtol"], n), _per_state(o["atol"], n)
        self.y_begin = y
        self.f = rhs(t, y) if f is None else f
        if h0 is None:
            h0 = _dopri.initial_step(rhs, t, y, self.f, t_bound, self.max_step, self.direction,
                                     self.rtol, self.atol)
        self.h_abs = h0
        self.K: list = []
        self.keep_stages = keep_stages
        self.stages: list[list] = []

    def step(self) -> bool:
        """One accepted step; False if the step size collapsed."""
        result = _dopri.step(self.rhs, self.t, self.y, self.f, self.h_abs, self.t_bound,
                             self.max_step, self.direction, self.rtol, self.atol)
        if result is None:
            return False
        self.t_old, self.y_old = self.t, self.y
        self.t, self.y, self.f, self.K, self.h_abs = result
        self.ends.append(self.t)
        self.states.append(self.y)
        if self.keep_stages:
            self.stages.append(self.K)
        return True

    def dense(self) -> Callable[[float], np.ndarray]:
        """z(t) inside the last step."""
        return _dopri.interpolant(self.t_old, self.t, self.y_old, self.K)

    def looks_stiff(self) -> bool:
        return _dopri.looks_stiff(self.K, STIFF_HLAMBDA)

    def h_try(self) -> float:
        return min(self.h_abs, self.max_step)

    def interpolants(self, starts, ends, ys, fractions) -> tuple[Callable, Callable]:
        y_starts = np.concatenate([np.array(self.y_begin)[None, :], ys[:-1]])
        h = ends - starts
        K = np.array(self.stages) if self.stages else None

        def at_times(step, times):
            return _dense_values(starts[step], h[step], y_starts[step], K[step], times)

        def at_fractions(inner_t):
            # The refine points sit at the same fractions of every step, so the
            # interpolation weights are one fixed (stages x points) matrix and all
            # steps are interpolated with a single batched matrix product.
            weights = refine_weights(fractions.size + 1)
            return y_starts[:, None, :] + h[:, None, None] * (
                K.transpose(0, 2, 1) @ weights).transpose(0, 2, 1)

        return at_times, at_fractions


class _Lsoda(_Stepper):
    """SciPy's LSODA from (t, y), behind the same interface as _Ode45."""

    name = "LSODA"

    def __init__(self, run: _Run, rhs: Callable, t: float, y: list, t_bound: float,
                 requested: np.ndarray | None):
        super().__init__(t, y, t_bound)
        o = run.opts
        self.solver = LSODA(rhs.array, t, np.array(y), t_bound, max_step=o["max_step"],
                            rtol=o["rtol"], atol=o["atol"])
        # the output times along the direction of integration, to know which steps need
        # their interpolant (making one costs more than a step of a small system)
        self.ahead = None if requested is None else self.direction * requested
        self.denses: list[Callable] = []
        self.failure = ""  # LSODA's reason, when a step failed

    def step(self) -> bool:
        """One step; False if LSODA failed."""
        s = self.solver
        with warnings.catch_warnings(record=True) as caught:  # its failure is ours to tell
            warnings.simplefilter("always")
            message = s.step()
        if s.status == "failed":
            told = [str(w.message) for w in caught]
            self.failure = message or (told[-1] if told else "no reason given")
            return False
        for w in caught:  # a warning on a step that worked: pass it on
            warnings.warn(w.message, w.category, stacklevel=2)
        self.t_old, self.t, self.y = float(s.t_old), float(s.t), s.y.tolist()
        self.ends.append(self.t)
        self.states.append(s.y)
        # (the last step always: its end is labelled with the breakpoint, b not b - 1 ulp)
        wanted = self.ahead is None or s.status == "finished"
        if not wanted:
            since = self.after if len(self.ends) == 1 else self.t_old  # the piece's first step
            k = np.searchsorted(self.ahead, self.direction * since, side="right")
            wanted = k < self.ahead.size and self.ahead[k] <= self.direction * self.t
        self.denses.append(s.dense_output() if wanted else None)
        return True

    def dense(self) -> Callable[[float], np.ndarray]:
        if self.denses[-1] is None:  # an event needs it after all
            self.denses[-1] = self.solver.dense_output()
        return self.denses[-1]

    def h_try(self) -> float:
        return max(self.solver.step_size or 0.0, 1e-3 * abs(self.solver.t_bound - self.t))

    def interpolants(self, starts, ends, ys, fractions) -> tuple[Callable, Callable]:
        denses = self.denses

        def at_times(step, times):
            out = np.empty((times.size, len(self.y)))
            for s in np.unique(step):  # each step's interpolant once, for all its times
                inside = step == s
                out[inside] = denses[s](times[inside]).T
            return out

        def at_fractions(inner_t):
            return np.stack([denses[s](inner_t[s]).T for s in range(len(denses))])

        return at_times, at_fractions


def _stiff_or_slow(counts: list, stepper: _Ode45, steps: int, t_bound: float) -> str | None:
    """Why solve() should hand the rest of the piece to LSODA after this step, or None."""
    if stepper.looks_stiff():
        counts[:] = [counts[0] + 1, 0]
    else:
        counts[1] += 1
        if counts[1] >= STIFF_RESET:
            counts[0] = 0
    t = stepper.t
    remaining, h_last = abs(t_bound - t), abs(t - stepper.t_old)
    if counts[0] >= STIFF_RUN and remaining > WORTH_SWITCHING * h_last:
        return "the problem is stiff (ode45's step size sat at its stability limit)"
    if steps % STIFF_AFTER:
        return None
    # the more hopeful of two predictions: at the last step's size or at the pace so far
    left = min(remaining / h_last, steps * remaining / max(abs(t - stepper.t_begin), 1e-300))
    if left > SLOW_STEPS or (steps >= SLOW_STEPS and left > WORTH_SWITCHING):
        return (f"it was slow ({steps} steps so far, about {left:.3g} more at "
                f"its step size of {h_last:.3g} s)")
    return None


def _flush(run: _Run, stepper, finished: bool, is_last: bool, end: float, requested,
           fractions, t_stop) -> None:
    """Save the output of a stepper's stretch of steps."""
    if not stepper.ends:
        return
    t_ends = np.array(stepper.ends)
    if finished and not is_last:
        t_ends[-1] = end  # label the piece's end with the breakpoint itself
    t_part, z_part = stepper.output(t_ends, requested, fractions, t_stop)
    run.t_out.append(t_part)
    run.z_out.append(z_part)


def _switch(run: _Run, to: str, t: float, why: str) -> None:
    if to == "LSODA":
        run.method += f", then LSODA from t = {t:.6g} s"
        run.notes.append(f"ode45 handed over to LSODA (a stiff solver) at t = {t:.6g} s: {why}")
    else:
        run.method += f", then ode45 again from t = {t:.6g} s"
        run.notes.append(f"LSODA handed back to ode45 at t = {t:.6g} s: {why}, so ode45 "
                         "finishes the piece")


def _piece(run: _Run, rhs: Callable, piece: tuple, is_last: bool, y: list, f: list | None,
           h0: float | None, mode: str, requested, fractions) -> list:
    """Integrate one piece between breakpoints: the one stepping loop. Returns the end state.

    ``mode``: "ode45" (never switch), "auto" (ode45, LSODA when it pays) or
    "LSODA" (from the start).
    """
    start, end, t_begin, t_bound = piece
    direction = 1.0 if t_bound >= t_begin else -1.0
    keep_stages = bool(fractions.size) or requested is not None
    if mode == "LSODA":
        stepper = _Lsoda(run, rhs, t_begin, y, t_bound, requested)
    else:
        stepper = _Ode45(run, rhs, t_begin, y, f, h0, t_bound, keep_stages)
    stepper.after = start  # requested times just past a breakpoint are this piece's
    may_switch = mode == "auto"
    pace45 = None  # (calls, seconds, steps) of ode45 in the piece before it handed over
    stiffness = [0, 0]  # steps at the stability limit, calm steps in a row since the last
    calls = rhs.calls
    phase_calls = calls[0]
    t_stop = z_stop = None
    finished = t_begin == t_bound
    while not finished:
        if not stepper.step():  # the step size collapsed, or LSODA failed
            if stepper.name == "LSODA" and pace45 is not None:
                # a trial hand-over that failed (accelerate(T=50) from standstill): ode45,
                # which was on its way, takes the piece back and finishes it
                why, may_switch = f"LSODA failed ({stepper.failure})", False
            elif not (may_switch and stepper.name == "ode45"):
                _fail(run, rhs, stepper.t, stepper.y, stepper.h_try(), direction)
                break
            else:
                # a NaN raises here, naming t; otherwise the stiff solver takes over for good
                _diagnose_failure(rhs, stepper.t, stepper.y, stepper.h_try(), direction,
                                  (stepper.rtol, stepper.atol), run.caller)
                why, pace45 = "its step size collapsed", None
        else:
            steps = len(stepper.ends)
            over = _over_budget(run, stepper.t, abs(stepper.t - stepper.t_old), steps,
                                stepper.t_begin)
            if run.events:
                t_stop, z_stop = _handle_events(run, stepper.t_old, stepper.t, stepper.y,
                                                stepper.dense, direction)
                if t_stop is not None:
                    break
            finished = direction * (stepper.t - t_bound) >= 0
            why = None
            if stepper.name == "LSODA" and pace45 is not None and (over or not finished):
                why = _lsoda_loses(run, pace45, calls[0] - phase_calls,
                                   abs(stepper.t - stepper.t_begin), stepper.t, over,
                                   len(stepper.ends))
                may_switch = why is None  # after going back, ode45 finishes the piece
            elif stepper.name == "ode45" and may_switch and steps >= STIFF_AFTER and \
                    not finished and over is None:
                why = _stiff_or_slow(stiffness, stepper, steps, t_bound)
                if why is not None:
                    pace45 = (calls[0] - phase_calls, abs(stepper.t - stepper.t_begin), steps)
            if why is None:
                if over is not None:
                    raise RuntimeError(over)
                continue
        _flush(run, stepper, False, is_last, end, requested, fractions, None)
        to = "ode45" if stepper.name == "LSODA" else "LSODA"
        _switch(run, to, stepper.t, why)
        phase_calls = calls[0]
        if to == "LSODA":
            stepper = _Lsoda(run, rhs, stepper.t, stepper.y, t_bound, requested)
        else:
            stepper = _Ode45(run, rhs, stepper.t, stepper.y, None, None, t_bound, keep_stages)
            stiffness, pace45 = [0, 0], None
        finished = stepper.t == t_bound
    _flush(run, stepper, finished, is_last, end, requested, fractions, t_stop)
    if t_stop is not None:
        # As in MATLAB, the output ends with the event point itself.
        run.t_out.append(np.array([t_stop]))
        run.z_out.append(z_stop[None, :])
        run.status = 1
        run.message = f"A terminal event occurred at t = {t_stop:.6g} s."
    run.mode = stepper.name
    return stepper.y


def run(caller: str, fun: Callable, ts: np.ndarray, z0: np.ndarray, opts: dict,
        events: EventSet, pieces: list, mode: str) -> Outcome:
    """Integrate over ``pieces`` (from split_at_breakpoints); all arguments already checked.

    ``mode``: "ode45", "auto" (ode45 with the stiff fallback) or "LSODA".
    """
    n = z0.size
    rhs = wrap_derivative(fun, n, caller)
    t0 = float(ts[0])
    odeint = (f"{caller} calls fun(t, z), t first, like MATLAB; scipy's odeint calls f(z, t). "
              "Your function looks written for odeint: swap its arguments, def f(t, z).")
    if n == 1 and odeint_order(fun) is not None:
        # one state's f(y, t) called as f(t, y) runs without an error (a number is a
        # derivative of one state), on the wrong numbers: its names are all there is to see
        raise TypeError(f"{odeint} (Its inputs are named {odeint_order(fun)}.)")
    try:
        f = check_first_call(rhs, t0, z0.tolist())
    except (TypeError, ValueError, IndexError) as exc:
        if ALIASING_MESSAGE not in str(exc) and written_for_odeint(fun, t0, z0):
            raise TypeError(f"{odeint} (The call fun({t0:g}, z0) failed with: {exc})") from exc
        raise
    r = _Run(caller, events, opts, float(ts[-1]), t_out=[ts[:1]], z_out=[z0[None, :]],
             t_events=[[] for _ in events.names], z_events=[[] for _ in events.names],
             g_old=list(events.first), method="LSODA" if mode == "LSODA" else "ode45")
    requested = ts if ts.size > 2 else None
    fractions = np.arange(1, opts["refine"]) / opts["refine"]  # refine points in a step
    y = z0.tolist()
    for k, piece in enumerate(pieces):
        t_begin, t_bound = piece[2], piece[3]
        first = opts["first_step"]
        h0 = None if (first is None or k > 0) else min(first, abs(t_bound - t_begin))
        # once solve() has gone over to LSODA (and kept it), the later pieces start there
        piece_mode = "LSODA" if (mode == "auto" and r.mode == "LSODA") else mode
        y = _piece(r, rhs, piece, k == len(pieces) - 1, y, f if k == 0 else None, h0,
                   piece_mode, requested, fractions)
        if r.status != 0:
            break
    message = " ".join([r.message, *(note + "." for note in r.notes)])
    return Outcome(
        t=np.concatenate(r.t_out),
        Z=np.concatenate(r.z_out, axis=0),
        t_events=[np.asarray(te, dtype=float) for te in r.t_events],
        z_events=[np.asarray(ze, dtype=float).reshape(-1, n) for ze in r.z_events],
        nfev=int(rhs.calls[0]),
        nsteps=r.nsteps,
        status=r.status,
        message=message,
        method=r.method,
    )
