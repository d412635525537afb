"""The explorers' solve paths: one per kind of problem.

* Nonlinear models (the pendulum, the wheel from rest) and every student
  function: ``integrate``, the course's ODE solver (vdlab.solver).
* vdlab's own right-hand sides known to be (or become) stiff, the rolling
  wheel's: ``integrate(..., stiff=True)``, LSODA from the first step (no
  ode45 steps spent finding out), with the same output rules.
* The quarter car, linear between the road's breakpoints: ``linear_response``,
  exact on the output grid (no step-size control, no tolerance): each piece of
  the road is a constant plus a sinusoid, for which zdot = A z + B u(t) + d has
  a closed-form solution.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from scipy.integrate import LSODA
from scipy.optimize import brentq

from vdlab import solver
from vdlab.roads import SineRoad, StepRoad

__all__ = ["RoadPiece", "integrate", "linear_response", "road_pieces"]

# The stiff path's tolerances: rtol ten times tighter than ode45's default 1e-3, which
# costs LSODA few steps and keeps the curves' error far below a pixel (tests measure it);
# atol ode45's 1e-6 (1e-7 took 8 % more steps, for errors no plot can show).
STIFF_RTOL, STIFF_ATOL = 1e-4, 1e-6


def integrate(fun: Callable, times: np.ndarray, z0: Sequence[float], *,
              breakpoints: Sequence[float] = (), events=None,
              stiff: bool = False) -> solver.ODEResult:
    """Solve dz/dt = fun(t, z) at ``times``: the course's ode45 with its stiffness fallback.

    ``fun`` gets a read-only z, so a student's write into z is an error that
    explains Python's aliasing, never a silently wrong curve.

    ``stiff=True`` is for vdlab's own right-hand sides that are, or become,
    stiff: LSODA (implicit BDF once it sees stiffness, Adams before) from the
    start, instead of ode45 spending up to a thousand steps at its stability
    limit before vdlab.solve hands over (LSODA's Jacobian by differences costs
    3 calls of ``fun``). ``fun`` gets the solver's own array there, so it must
    not write into z: never give it student code.
    """
    if stiff:
        if len(breakpoints):
            raise ValueError("integrate(stiff=True) takes no breakpoints")
        return _lsoda(fun, np.asarray(times, dtype=float), z0, events)
    return solver.solve(fun, times, z0, breakpoints=breakpoints, events=events)


def _crossed(a: float, b: float, direction: float) -> bool:
    """The event's value went from a to b through zero, the way it counts (vdlab.solver's rule)."""
    return (a < 0 <= b and direction >= 0) or (a > 0 >= b and direction <= 0)


def _lsoda(fun: Callable, times: np.ndarray, z0: Sequence[float],
           events) -> solver.ODEResult:
    """LSODA stepped by hand: output at ``times``, events as in vdlab.solver.

    A terminal event ends the output with the event point itself, as ode45's
    does (status 1). Each step's interpolant is evaluated once for all the
    output times inside it.
    """
    if times.ndim != 1 or times.size < 3 or not (np.diff(times) > 0).all():
        raise ValueError("integrate(stiff=True) needs at least 3 increasing output times")
    z_start = np.array(z0, dtype=float)
    t0, t_final = float(times[0]), float(times[-1])
    evs = [] if events is None else [events] if callable(events) else list(events)
    directions = [float(getattr(ev, "direction", 0.0)) for ev in evs]
    terminal = [bool(getattr(ev, "terminal", False)) for ev in evs]
    g_old = [float(ev(t0, z_start)) for ev in evs]
    t_events: list[list[float]] = [[] for _ in evs]
    z_events: list[list[np.ndarray]] = [[] for _ in evs]
    stepper = LSODA(fun, t0, z_start, t_final, rtol=STIFF_RTOL, atol=STIFF_ATOL,
                    max_step=0.1 * (t_final - t0))
    t_out, z_out = [times[:1]], [z_start[None, :]]
    nxt, nsteps, status, t_stop, z_stop = 1, 0, 0, None, None
    message = "The solver reached the end of tspan."
    while stepper.status == "running":
        stepper.step()
        if stepper.status == "failed":
            raise RuntimeError(f"LSODA failed at t = {stepper.t:.6g} s: the equations are too "
                               "stiff or discontinuous there for the solver's tolerance")
        nsteps += 1
        if nsteps > solver.MAX_STEPS:
            raise RuntimeError(f"LSODA stopped at t = {stepper.t:.6g} s after {nsteps} steps, "
                               f"more than max_steps = {solver.MAX_STEPS}")
        t_old, t = stepper.t_old, stepper.t
        dense = None  # the step's interpolant, made only when something needs it
        found = []
        for k, ev in enumerate(evs):
            g = float(ev(t, stepper.y))
            if _crossed(g_old[k], g, directions[k]):
                dense = dense or stepper.dense_output()
                root = t if g == 0 else brentq(lambda s, ev=ev, d=dense: ev(s, d(s)), t_old, t,
                                               xtol=4 * np.finfo(float).eps * max(1.0, abs(t)))
                found.append((root, k))
            g_old[k] = g
        for root, k in sorted(found):
            t_events[k].append(root)
            z_events[k].append(np.array(stepper.y) if root == t else dense(root))
            if terminal[k]:
                t_stop, z_stop = root, z_events[k][-1]
                break
        end = t if t_stop is None else t_stop
        last = int(np.searchsorted(times, end, side="left" if t_stop is not None else "right"))
        if last > nxt:
            dense = dense or stepper.dense_output()
            t_out.append(times[nxt:last])
            z_out.append(dense(times[nxt:last]).T)
            nxt = last
        if t_stop is not None:  # the output ends with the event point itself
            t_out.append(np.array([t_stop]))
            z_out.append(z_stop[None, :])
            status, message = 1, f"A terminal event occurred at t = {t_stop:.6g} s."
            break
    return solver.ODEResult(
        t=np.concatenate(t_out), Z=np.concatenate(z_out), nfev=int(stepper.nfev),
        t_events=[np.asarray(te, dtype=float) for te in t_events],
        z_events=[np.asarray(ze, dtype=float).reshape(-1, z_start.size) for ze in z_events],
        nsteps=nsteps, status=status, message=message, method="LSODA")


# A piece of road input on (start, end]:
#   u(t) = u0 + us sin(w (t - t_ref)) + uc cos(w (t - t_ref)),   u = [y, ydot]
RoadPiece = tuple[float, float, float, float, np.ndarray, np.ndarray, np.ndarray]


def road_pieces(road: SineRoad | StepRoad, t_end: float) -> list[RoadPiece]:
    """The road as pieces that are each a constant plus one sinusoid."""
    zero = np.zeros(2)
    if isinstance(road, SineRoad):
        a, w = road.amplitude, road.omega
        return [(0.0, t_end, 0.0, w, zero, np.array([a, 0.0]), np.array([0.0, a * w]))]
    if not isinstance(road, StepRoad):
        raise TypeError(f"the exact quarter-car solve needs a vdlab sine or step road, "
                        f"got {road!r}")
    h, t0, tau = road.height, road.t_step, road.rise_time
    pieces = [(0.0, t0, 0.0, 0.0, zero, zero, zero)]
    if tau > 0:  # half-cosine rise: y = h/2 (1 - cos(pi (t - t0) / tau))
        w = np.pi / tau
        pieces.append((t0, t0 + tau, t0, w, np.array([h / 2, 0.0]),
                       np.array([0.0, h / 2 * w]), np.array([-h / 2, 0.0])))
    # An ideal step's ydot is an impulse no function can carry: dropped, as the EOMs do.
    pieces.append((t0 + tau, max(t_end, t0 + tau), 0.0, 0.0, np.array([h, 0.0]), zero, zero))
    return [p for p in pieces if p[1] > p[0]]


def expm(M: np.ndarray) -> np.ndarray:
    """The matrix exponential of a small matrix: Taylor series with scaling and squaring.

    Why not scipy.linalg.expm: for a 4x4 matrix it goes through SciPy's own BLAS,
    whose threads cost 1-10 ms a call on a busy 2-core machine (0.05 ms alone),
    and a quarter-car frame needs several. Halving M until its norm is below
    1/2, 18 Taylor terms are exact to rounding; squaring undoes the halving.
    """
    norm = float(np.abs(M).sum(axis=1).max())
    halvings = max(0, int(np.ceil(np.log2(norm / 0.5)))) if norm > 0.5 else 0
    X = M / 2.0**halvings
    term = result = np.eye(M.shape[0])
    for k in range(1, 19):
        term = term @ X / k
        result = result + term
    for _ in range(halvings):
        result = result @ result
    return result


_BLOCK = 32  # output times per matrix product in linear_response


def linear_response(A: np.ndarray, B: np.ndarray, d: np.ndarray, z0: Sequence[float],
                    times: np.ndarray, pieces: list[RoadPiece]) -> np.ndarray:
    """Exact z(times) of zdot = A z + B u(t) + d, u given as road pieces.

    On each piece z = zp + e, where zp(t) is the steady response to the
    piece's constant and sinusoid (A must be invertible, and i w not one of its
    eigenvalues: true for any damped suspension with springs), and the rest
    decays as e(t) = expm(A (t - s)) e(s). On an evenly spaced grid one matrix
    Phi = expm(A h) carries e from one output time to the next.
    """
    times = np.asarray(times, dtype=float)
    n = A.shape[0]
    Z = np.empty((times.size, n))
    z = np.asarray(z0, dtype=float)
    h = times[1] - times[0] if times.size > 1 else 0.0
    if not np.allclose(np.diff(times), h, rtol=1e-9, atol=1e-12):
        raise ValueError("linear_response needs evenly spaced times (np.linspace)")
    phi = expm(A * h)
    powers = np.empty((_BLOCK, n, n))
    powers[0] = np.eye(n)
    for k in range(1, _BLOCK):
        powers[k] = phi @ powers[k - 1]
    phi_block = phi @ powers[-1]
    identity = np.eye(n)
    for start, end, t_ref, w, u0, us, uc in pieces:
        steady = -np.linalg.solve(A, B @ u0 + d)
        wave = np.linalg.solve(1j * w * identity - A, B @ (uc - 1j * us)) if w else np.zeros(n)

        def particular(t, steady=steady, wave=wave, w=w, t_ref=t_ref):
            return steady + np.real(np.multiply.outer(np.exp(1j * w * (np.atleast_1d(t) - t_ref)),
                                                      wave))
        first = start == 0.0
        inside = np.flatnonzero(((times >= start) if first else (times > start)) & (times <= end))
        e = z - particular(start)[0]
        if inside.size:
            e = expm(A * (times[inside[0]] - start)) @ e
            transient = np.empty((inside.size, n))
            for k in range(0, inside.size, _BLOCK):  # e, Phi e, Phi^2 e, ... a block at once
                block = powers[:min(_BLOCK, inside.size - k)] @ e
                transient[k:k + len(block)] = block
                e = phi_block @ e
            e = transient[-1]
            Z[inside] = particular(times[inside]) + transient
            last = times[inside[-1]]
        else:
            last = start
        z = particular(end)[0] + expm(A * (end - last)) @ e
    return Z
