"""The explorers' solve paths: one per kind of problem.

* Nonlinear models (the pendulum, the wheel) and every student function:
  ``integrate``, the course's ODE solver (vdlab.solver).
* The quarter car, linear between the road's breakpoints: ``linear_response``,
  exact on the output grid (no step-size control, no tolerance): each piece of
  the road is a constant plus a sinusoid, for which zdot = A z + B u(t) + d has
  a closed-form solution.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from vdlab import solver
from vdlab.roads import SineRoad, StepRoad

__all__ = ["RoadPiece", "integrate", "linear_response", "road_pieces"]


def integrate(fun: Callable, times: np.ndarray, z0: Sequence[float], *,
              breakpoints: Sequence[float] = (), events=None) -> solver.ODEResult:
    """Solve dz/dt = fun(t, z) at ``times``: the course's ode45 with its stiffness fallback.

    ``fun`` gets a read-only z, so a student's write into z is an error that
    explains Python's aliasing, never a silently wrong curve.
    """
    return solver.solve(fun, times, z0, breakpoints=breakpoints, events=events)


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
