"""Solving dz/dt = f(t, z): ``ode45`` (MATLAB's solver) and ``solve`` (ode45 for stiff ones too).

MATLAB                                          vdlab
----------------------------------------------  ---------------------------------------------
``[t, Z] = ode45(@(t,z) f(t,z,p), tspan, z0)``  ``t, Z = ode45(lambda t, z: f(t, z, p), tspan, z0)``
``Z(:, 1)``                                     ``Z[:, 0]``  (Python counts from 0)
``opts = odeset('RelTol', 1e-6)``               ``opts = odeset('RelTol', 1e-6)``, or ``rtol=1e-6``
``ode45(f, tspan, z0, opts)``                   ``ode45(f, tspan, z0, opts)``
``[t, Z, te, ze, ie] = ode45(...)``             ``r = ode45(...)``; ``r.te``, ``r.ze``, ``r.ie``

What is the same as MATLAB
    * the method: Dormand-Prince 5(4), the pair MATLAB's ode45 uses, stepped
      exactly as SciPy's ``RK45`` steps it (``vdlab.ode._dopri``);
    * the default tolerances, ``rtol=1e-3`` and ``atol=1e-6``, and the default
      largest step, a tenth of the time span;
    * the output: for a two-element ``tspan`` every solver step is shown with
      three extra points interpolated inside it (MATLAB's ``Refine = 4``); for a
      longer ``tspan`` the solution is given exactly at those times;
    * ``Z`` has one row per time and one column per state;
    * a terminal event ends the output with the event point itself; an event
      function may return MATLAB's ``(value, isterminal, direction)``
      (numbers, lists or columns; see ``vdlab.ode._events``).

What differs
    * the first step size is chosen by SciPy's rule, so the number of points
      will not match MATLAB's exactly (the values agree within the tolerances);
    * ``breakpoints=[...]`` restarts the integration at known discontinuities
      (MATLAB users split ``tspan`` by hand for this);
    * your function receives a read-only ``z``: ``zdot = z; zdot[0] = ...`` is
      an error here (in MATLAB it makes a copy; in Python ``zdot`` is the same
      array as ``z``, so the write would change the state), and the message
      says how to write it;
    * a solve that would take more than ``max_steps`` steps stops at once with
      an error saying what to change, instead of running for hours;
    * an event whose value turns NaN, or changes its number of values, stops
      the solve with an error naming it and the time (a crossing would be
      missed); a ``tspan`` too short for floating point to resolve at its
      size (t0 = 1e15 s) is refused;
    * ``fun(z, t)``, scipy's odeint order, is named as such if it fails.

``solve`` is ode45 plus a way out for stiff problems: when the cost says
ode45's step size is held down by stability rather than accuracy, it finishes
the rest of the interval with LSODA, an implicit solver (see :func:`solve`).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from vdlab import _validate
from vdlab.ode import _integrate, _rhs
from vdlab.ode._events import EventSet

__all__ = ["ODEResult", "event", "ode45", "ode_options", "odeset", "solve",
           "split_at_breakpoints"]

Derivative = Callable[[float, np.ndarray], Sequence[float] | np.ndarray]

MAX_STEPS = 50_000  # default step budget: about 3 s of ode45 on this course's equations
MAX_REFINE = 1000  # output points per step; more only costs memory
# A span must hold this many floating-point times: with fewer, each step's time is
# rounded by more than 1e-6 of the span and the answer is wrong (t0 = 1e15 s, say).
TIME_RESOLUTION = 1e6

# MATLAB's odeset names (any case) -> vdlab's keyword names.
MATLAB_NAMES = {
    "reltol": "rtol",
    "abstol": "atol",
    "maxstep": "max_step",
    "initialstep": "first_step",
    "refine": "refine",
    "events": "events",
}
MATLAB_SPELLINGS = ("RelTol", "AbsTol", "MaxStep", "InitialStep", "Refine", "Events")
DEFAULTS = {
    "rtol": 1e-3,
    "atol": 1e-6,
    "max_step": None,
    "first_step": None,
    "refine": 4,
    "breakpoints": (),
    "events": None,
    "max_steps": MAX_STEPS,
}


@dataclass(frozen=True)
class ODEResult:
    """What ``ode45`` and ``solve`` return. Unpacks like MATLAB's output: ``t, Z = ode45(...)``.

    Attributes
    ----------
    t : (N,) array of output times [s].
    Z : (N, n) array; row i is the state at ``t[i]``.
    t_events, z_events : one array per event: the times at which it fired and
        the states there (``z_events[k]`` has shape (count, n)).
    nfev : number of evaluations of ``fun``.
    nsteps : number of accepted solver steps.
    status : 0 reached the end of ``tspan``, 1 stopped by a terminal event,
        -1 the step size collapsed (see ``message``).
    message : a sentence describing how the solve ended.
    method : which solver(s) did the work, e.g. "ode45" or
        "ode45, then LSODA from t = 0.2 s (stiff)".

    MATLAB's ``te, ze, ie`` are the properties of the same names: every event
    in time order, its state, and which event it was (counted from 0).
    """

    t: np.ndarray
    Z: np.ndarray
    t_events: list[np.ndarray] = field(default_factory=list)
    z_events: list[np.ndarray] = field(default_factory=list)
    nfev: int = 0
    nsteps: int = 0
    status: int = 0
    message: str = ""
    method: str = "ode45"

    @property
    def success(self) -> bool:
        return self.status >= 0

    def _all_events(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        n = self.Z.shape[1]
        if not self.t_events:
            return np.empty(0), np.empty((0, n)), np.empty(0, dtype=int)
        te = np.concatenate(self.t_events)
        ze = np.concatenate(self.z_events).reshape(-1, n)
        ie = np.concatenate([np.full(len(t), k) for k, t in enumerate(self.t_events)]).astype(int)
        order = np.argsort(te if self.t[-1] >= self.t[0] else -te, kind="stable")
        return te[order], ze[order], ie[order]

    @property
    def te(self) -> np.ndarray:
        """Times of all events, in the order they happened (MATLAB's te)."""
        return self._all_events()[0]

    @property
    def ze(self) -> np.ndarray:
        """States at those events, one row each (MATLAB's ze)."""
        return self._all_events()[1]

    @property
    def ie(self) -> np.ndarray:
        """Which event fired, counted from 0 (MATLAB's ie counts from 1)."""
        return self._all_events()[2]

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
    negative, 0 either way. (A MATLAB-style function returning
    ``value, isterminal, direction`` works too, without this wrapper.)

    >>> stop = event(lambda t, z: z[1], terminal=True, direction=-1)  # Vx reaches 0
    """
    if not callable(fun):
        raise TypeError(f"fun must be callable, got {fun!r}")
    if not isinstance(terminal, bool | np.bool_):
        raise TypeError(f"terminal must be True or False, got terminal = {terminal!r}")
    if _validate.number("direction", direction) not in (-1.0, 0.0, 1.0):
        raise ValueError(f"direction must be -1, 0 or +1, got direction = {direction!r}")

    def wrapped(t: float, z: np.ndarray) -> float:
        return fun(t, z)

    wrapped.terminal = bool(terminal)  # type: ignore[attr-defined]
    wrapped.direction = float(direction)  # type: ignore[attr-defined]
    return wrapped


def odeset(*pairs: object, **options: object) -> dict:
    """Solver options as a dict, like MATLAB's ``odeset``.

    Accepts MATLAB's name/value pairs, ``odeset('RelTol', 1e-6, 'AbsTol', 1e-8)``,
    or keywords in either spelling, ``odeset(RelTol=1e-6)`` or ``odeset(rtol=1e-6)``.
    Pass the result as the fourth argument: ``ode45(f, tspan, z0, opts)``.
    """
    if len(pairs) % 2:
        raise TypeError(
            f"odeset takes name/value pairs, like odeset('RelTol', 1e-6); got {len(pairs)} "
            f"arguments: {pairs!r}"
        )
    given = dict(options)
    for name, value in zip(pairs[::2], pairs[1::2], strict=True):
        if not isinstance(name, str):
            raise TypeError(f"odeset: an option name must be a string like 'RelTol', got {name!r}")
        given[name] = value
    return ode_options(given, "odeset")


def _option_name(name: object, caller: str, allowed: Collection[str]) -> str:
    key = name if name in DEFAULTS else MATLAB_NAMES.get(name.lower()) \
        if isinstance(name, str) else None
    if key is not None and key in allowed:
        return key
    known = ", ".join(allowed)
    matlab = ", ".join(m for m in MATLAB_SPELLINGS if MATLAB_NAMES[m.lower()] in allowed)
    raise TypeError(
        f"{caller} got an unknown option {name!r}. The options are {known} "
        f"(MATLAB's {matlab} are understood too)."
    )


def ode_options(options: Mapping[str, object], caller: str = "ode45",
                allowed: Collection[str] | None = None) -> dict:
    """Solver options in vdlab's spelling: MATLAB's names (any case) mapped to Python's.

    ``ode_options({"RelTol": 1e-8}, "brake_to_stop")`` gives ``{"rtol": 1e-8}``.
    ``allowed`` lists the vdlab names the caller passes on to ode45 (default: all
    of them); any other name, or one option given twice (``RelTol`` and
    ``rtol``), raises a TypeError naming the caller. A whole number written as
    a float (MATLAB's ``'Refine', 4.0``) becomes an int. The values themselves
    are checked by ode45, which names them.
    """
    allowed = tuple(DEFAULTS) if allowed is None else tuple(allowed)
    out: dict = {}
    for name, value in options.items():
        key = _option_name(name, caller, allowed)
        if key in out:
            raise TypeError(f"{caller}: the option {key} is given twice (as {name!r} too)")
        if key in ("refine", "max_steps") and isinstance(value, float) and value.is_integer():
            value = int(value)
        out[key] = value
    return out


def _merge_options(caller: str, options: object, keywords: dict, matlab: dict) -> dict:
    """One dict of options: the defaults, then an odeset-style dict, then the keywords.

    A keyword counts as given when it is not the default object itself; giving
    one option twice (as a keyword and in the dict, or in two spellings) is an error.
    """
    merged = dict(DEFAULTS)
    from_dict: dict = {}
    if options is not None:
        if not isinstance(options, Mapping):
            raise TypeError(
                f"{caller}'s fourth argument must be an options dict such as "
                f"odeset('RelTol', 1e-6), got {_validate.show(options)}"
            )
        from_dict = ode_options(options, caller)
    explicit = {key: value for key, value in keywords.items() if value is not DEFAULTS[key]}
    for key, value in ode_options(matlab, caller).items():
        if key in explicit:
            raise TypeError(f"{caller}: the option {key} is given twice")
        explicit[key] = value
    twice = sorted(explicit.keys() & from_dict.keys())
    if twice:
        raise TypeError(f"{caller}: the option {twice[0]} is given both in the options dict "
                        "and as a keyword")
    merged.update(from_dict)
    merged.update(explicit)
    return merged


# ---------------------------------------------------------------- argument checks


def _check_signature(fun: object, name: str, example: str) -> None:
    """``fun`` must be callable as fun(t, z): say so before anything runs."""
    if not callable(fun):
        raise TypeError(f"{name} must be a function {example}, got {_validate.show(fun)}")
    try:
        inspect.signature(fun).bind(0.0, None)
    except TypeError:
        raise TypeError(
            f"{name} must take two arguments (t, z), like MATLAB's @(t, z) ...: it is called "
            f"as {example}, but {name}{inspect.signature(fun)} cannot be called that way"
        ) from None
    except ValueError:  # some built-in functions have no signature to inspect
        pass


def _check_tspan(tspan: object) -> np.ndarray:
    ts = _validate.real_array("tspan", tspan, "times in seconds")
    if ts.ndim == 2 and 1 in ts.shape:  # a MATLAB column [0; 10] written as [[0], [10]]
        ts = ts.ravel()
    if ts.ndim != 1 or ts.size < 2:
        raise ValueError(
            f"tspan must hold at least two times, [t0, tf] or [t0, t1, ..., tf]; "
            f"got tspan = {_validate.show(tspan)}"
        )
    if not np.isfinite(ts).all():
        raise ValueError(
            f"tspan must contain only finite times, got tspan = {_validate.show(tspan)}"
        )
    steps = np.diff(ts)
    if not ((steps > 0).all() or (steps < 0).all()):
        raise ValueError(
            "tspan must be strictly increasing (or strictly decreasing) with no repeated "
            f"times, got tspan = {_validate.show(tspan)}"
        )
    latest = float(np.abs(ts).max())
    resolution = float(np.spacing(latest))
    span = abs(float(ts[-1] - ts[0]))
    if span < TIME_RESOLUTION * resolution:
        raise ValueError(
            f"tspan = {_validate.show(tspan)} is too short for its size: near t = {latest:.3g} s "
            f"floating point can only tell times {resolution:.3g} s apart, so the solver's "
            f"steps over the {span:.3g} s span would be rounded to a wrong answer. Count time "
            f"from the start instead: tspan = [0, {span:.6g}], and if fun uses t, give it "
            f"t0 + t (t0 = {float(ts[0]):.6g})"
        )
    return ts


def _check_z0(z0: object) -> np.ndarray:
    z = np.atleast_1d(_validate.real_array("z0", z0, "initial states"))
    if z.ndim == 2 and 1 in z.shape:  # a MATLAB-style column [1; 2] written as [[1], [2]]
        z = z.ravel()
    if z.ndim != 1 or z.size == 0:
        raise ValueError(
            f"z0 must be a flat list of initial states like [0.5, 0], got z0 = {_validate.show(z0)}"
        )
    if not np.isfinite(z).all():
        raise ValueError(f"z0 must contain only finite numbers, got z0 = {_validate.show(z0)}")
    return np.array(z, dtype=float)  # a copy: the caller's z0 is never touched


def _check_tolerance(name: str, value: object, n: int) -> float | np.ndarray:
    if type(value) is float and 0 < value < np.inf:  # the usual case, checked quickly
        return value
    arr = _validate.real_array(name, value, "tolerances")
    if arr.ndim == 2 and arr.shape[1] == 1:  # a MATLAB column [1e-8; 1e-8]: [[1e-8], [1e-8]]
        arr = arr.ravel()
    if arr.ndim == 1 and arr.size == 1:  # [1e-8], MATLAB's 1x1: one tolerance for all states
        arr = arr.reshape(())
    if arr.ndim > 1 or (arr.ndim == 1 and arr.size != n):
        raise ValueError(
            f"{name} must be a number or a list of {n} numbers (one per state), "
            f"got {name} = {_validate.show(value)}"
        )
    if not (np.isfinite(arr).all() and (arr > 0).all()):
        raise ValueError(f"{name} must be finite and > 0, got {name} = {_validate.show(value)}")
    return arr if arr.ndim else float(arr)


def _check_options(o: dict, span: float, n: int) -> dict:
    """Every option checked and converted; raises naming the option and its value."""
    rtol = _check_tolerance("rtol", o["rtol"], n)
    if np.any(np.asarray(rtol) < 100 * np.finfo(float).eps):
        raise ValueError(f"rtol must be at least 2.2e-14 (100 eps), got rtol = {o['rtol']!r}")
    atol = _check_tolerance("atol", o["atol"], n)
    max_step = o["max_step"]
    if max_step is None:
        max_step = 0.1 * span
    else:
        # inf is allowed (no limit), NaN, 0 and negative numbers are not
        if not (_validate.number("max_step", max_step) > 0):
            raise ValueError(
                f"max_step must be a step size > 0 in seconds, got max_step = {max_step!r}"
            )
        max_step = float(max_step)
    first_step = o["first_step"]
    if first_step is not None:
        first_step = _validate.positive("first_step", first_step, "s")
    refine = o["refine"]
    if isinstance(refine, bool) or not isinstance(refine, int | np.integer) or refine < 1:
        raise ValueError(f"refine must be a whole number >= 1, got refine = {refine!r}")
    if refine > MAX_REFINE:
        raise ValueError(
            f"refine must be at most {MAX_REFINE} points per step, got refine = {refine!r}; "
            "for a smooth curve give tspan as many times, e.g. np.linspace(0, 10, 2001)"
        )
    max_steps = o["max_steps"]
    if isinstance(max_steps, bool) or not isinstance(max_steps, int | np.integer) or max_steps < 1:
        raise ValueError(f"max_steps must be a whole number >= 1, got max_steps = {max_steps!r}")
    if span / max_step > max_steps:
        raise ValueError(
            f"max_step = {max_step:g} s would need at least {span / max_step:.3g} steps to cover "
            f"tspan ({span:g} s), more than max_steps = {max_steps}: use a larger max_step "
            "(or leave it out: the default is a tenth of the span)"
        )
    return {"rtol": rtol, "atol": atol, "max_step": max_step, "first_step": first_step,
            "refine": int(refine), "max_steps": int(max_steps)}


def _check_events(events: object, t0: float, z0: np.ndarray) -> EventSet:
    """The events, each called once at t0 to learn (and check) what it returns."""
    if events is not None:
        if callable(events):
            _check_signature(events, "events", "events(t, z)")
        elif not isinstance(events, str) and hasattr(events, "__iter__"):
            events = list(events)
            for k, ev in enumerate(events):
                _check_signature(ev, f"events[{k}]", f"events[{k}](t, z)")
    return EventSet(events, t0, z0, _rhs.call_student, _rhs.read_only)


Piece = tuple[float, float, float, float]


def split_at_breakpoints(ts: np.ndarray, breakpoints: object) -> list[Piece]:
    """The pieces of ``ts[0]..ts[-1]`` between breakpoints.

    Each piece is (start, end, integrate_from, integrate_to).

    Around a breakpoint b, integration stops one floating-point number short of
    b and restarts one number past it: the right-hand side is then never
    evaluated at b itself, so it sees the correct side of the jump whether the
    jump is written `t <= b` or `t < b`. (The state moves by ~1e-16 * |dz/dt|
    across the gap: nothing measurable.) Output times keep the labels start/end.
    """
    t0, tf = float(ts[0]), float(ts[-1])
    if breakpoints is None or (isinstance(breakpoints, tuple | list) and not breakpoints):
        return [(t0, tf, t0, tf)]
    bps = _validate.real_array("breakpoints", breakpoints, "times in seconds").ravel()
    if not np.isfinite(bps).all():
        raise ValueError(f"breakpoints must be finite times, got {_validate.show(breakpoints)}")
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


# ---------------------------------------------------------------- the public solvers


def ode45(
    fun: Derivative,
    tspan: Sequence[float] | np.ndarray,
    z0: Sequence[float] | np.ndarray | float,
    options: Mapping[str, object] | None = None,
    *,
    rtol: float | Sequence[float] = DEFAULTS["rtol"],
    atol: float | Sequence[float] = DEFAULTS["atol"],
    max_step: float | None = None,
    first_step: float | None = None,
    refine: int = DEFAULTS["refine"],
    breakpoints: Sequence[float] = DEFAULTS["breakpoints"],
    events: Callable | Sequence[Callable] | None = None,
    max_steps: int = DEFAULTS["max_steps"],
    **matlab_options: object,
) -> ODEResult:
    """Solve ``dz/dt = fun(t, z)`` from ``z(tspan[0]) = z0``, like MATLAB's ode45.

    Parameters
    ----------
    fun : the right-hand side, ``fun(t, z) -> dz/dt`` (a list or array of
        numbers; a column (n, 1) is fine, and so is a number for one state).
        ``z`` is read-only: build a new array.
    tspan : ``[t0, tf]`` — output at every solver step, refined — or
        ``[t0, t1, ..., tf]`` — output exactly at those times; decreasing
        times integrate backwards. [s]
    z0 : initial state, one number per state (never modified).
    options : a dict of options, e.g. from :func:`odeset` (MATLAB's 4th argument).
    rtol, atol : relative and absolute error tolerances (MATLAB's RelTol, AbsTol):
        a number, or one per state (a list or a column).
    max_step : largest step allowed [s]; default a tenth of the span, as in MATLAB.
    first_step : first step to try [s] (InitialStep); default chosen automatically.
    refine : points per step for a two-element ``tspan`` (Refine), 1 to 1000.
    breakpoints : times where ``fun`` jumps (a step road at t = 2 s). The
        integration stops exactly there and starts again just after, so the step
        size control never has to stumble across the jump.
    events : a function ``ev(t, z)`` or a list of them (Events): made with
        :func:`event`, carrying SciPy-style ``terminal``/``direction``
        attributes, or returning MATLAB's ``(value, isterminal, direction)``
        (each a number or a list or column of them, isterminal True/False or 1/0).
    max_steps : the step budget. A solve that needs more raises an error at
        once rather than running for hours.

    MATLAB's spellings ``RelTol``, ``AbsTol``, ``MaxStep``, ``InitialStep``,
    ``Refine`` and ``Events`` are accepted as keywords too.

    Returns
    -------
    ODEResult, which unpacks as ``t, Z``; ``Z[:, 0]`` is the first state.
    """
    opts = _merge_options("ode45", options, {
        "rtol": rtol, "atol": atol, "max_step": max_step, "first_step": first_step,
        "refine": refine, "breakpoints": breakpoints, "events": events, "max_steps": max_steps,
    }, matlab_options)
    return _checked_solve("ode45", fun, tspan, z0, opts, "ode45")


def solve(
    fun: Derivative,
    tspan: Sequence[float] | np.ndarray,
    z0: Sequence[float] | np.ndarray | float,
    options: Mapping[str, object] | None = None,
    *,
    rtol: float | Sequence[float] = DEFAULTS["rtol"],
    atol: float | Sequence[float] = DEFAULTS["atol"],
    max_step: float | None = None,
    first_step: float | None = None,
    refine: int = DEFAULTS["refine"],
    breakpoints: Sequence[float] = DEFAULTS["breakpoints"],
    events: Callable | Sequence[Callable] | None = None,
    max_steps: int = DEFAULTS["max_steps"],
    stiff: bool = False,
    **matlab_options: object,
) -> ODEResult:
    """ode45, finished with a stiff solver when ode45 would be slow. Same arguments and output.

    It starts exactly as :func:`ode45`, and on a cheap non-stiff problem the
    result is identical. The rest of a piece between breakpoints is finished
    with LSODA (an implicit BDF method once it sees stiffness) when, after
    ode45's first 100 steps in the piece,

    * the step is held at ode45's stability limit: Hairer's estimate of
      |h lambda| reaches 3.25 on 15 steps (reset by 6 calm steps in a row),
      and at least 100 more steps would be needed; or
    * the cost says so (checked every 100 steps): more than 1000 further steps
      predicted, or 1000 taken with at least 100 to go; or
    * ode45's step size collapses (unless a NaN caused it: that is an error).

    A hand-over (except after a collapse) is tried, not trusted: once LSODA has spent
    as many calls of ``fun`` as ode45 had (at least 600), it must have covered
    more time per call than ode45 did, or ode45 takes the piece back and
    finishes it; so it does if LSODA fails, or would exceed ``max_steps`` at a
    slower pace than ode45's. (An input with many kinks, such as a rough road, holds both
    solvers' steps down, and LSODA restarts worse at each kink.)

    ``stiff=True`` says the problem is known to be stiff: LSODA from the first
    step, with no ode45 steps spent finding out (the explorers' wheel).

    The output follows ode45's rules: the same output times (refine points or
    the requested ``tspan``), breakpoints are never evaluated, a terminal event
    ends the output at the event point.
    ``result.method`` and ``result.message`` say whether and where it switched.
    """
    opts = _merge_options("solve", options, {
        "rtol": rtol, "atol": atol, "max_step": max_step, "first_step": first_step,
        "refine": refine, "breakpoints": breakpoints, "events": events, "max_steps": max_steps,
    }, matlab_options)
    if not isinstance(stiff, bool | np.bool_):
        raise TypeError(f"stiff must be True or False, got stiff = {_validate.show(stiff)}")
    return _checked_solve("solve", fun, tspan, z0, opts, "LSODA" if stiff else "auto")


def _checked_solve(caller: str, fun: object, tspan: object, z0: object, opts: dict,
                   mode: str) -> ODEResult:
    """Check every argument, then hand the solve to the engine (vdlab.ode._integrate)."""
    _check_signature(fun, "fun", "fun(t, z)")
    ts = _check_tspan(tspan)
    z_start = _check_z0(z0)
    checked = _check_options(opts, abs(float(ts[-1] - ts[0])), z_start.size)
    pieces = split_at_breakpoints(ts, opts["breakpoints"])
    events = _check_events(opts["events"], float(ts[0]), z_start)
    out = _integrate.run(caller, fun, ts, z_start, checked, events, pieces, mode)
    return ODEResult(t=out.t, Z=out.Z, t_events=out.t_events, z_events=out.z_events,
                     nfev=out.nfev, nsteps=out.nsteps, status=out.status, message=out.message,
                     method=out.method)
