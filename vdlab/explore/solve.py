"""The explorers' solve paths: one per kind of problem.

* Nonlinear models and every student function: ``integrate``, the course's ODE
  solver (vdlab.ode.solver.solve).
* Right-hand sides known to be (or become) stiff (a rolling wheel's), whether
  vdlab's or a student's: ``integrate(..., stiff=True)``, the same solver with
  LSODA from the first step (no ode45 steps spent finding out): the same
  output rules, events and read-only z.
* Linear models whose input is piecewise a constant plus a sinusoid (a road's
  sine or step): ``linear_response``, exact on the output grid (no step-size
  control, no tolerance), since zdot = A z + B u(t) + d has a closed-form
  solution on each piece. The model's explorer cuts its input into the pieces.

* A student's function that is such a linear model: ``exact_if_affine`` finds
  A, B and d by calling it (a column of A per unit state, B and d at a few times
  where the input differs), solves like ``linear_response`` and then calls the
  function at every output time along that solution: only if it gives
  A z + B u + d there, to round-off, is the answer used; otherwise (nonlinear, a
  road or time of its own, an error) it is None and the function is run as
  written with ``integrate``. A frame then calls the function ~830 times instead
  of ~2800 (ode45's stages and the acceleration's), and draws the exact curves.

``output_times`` is a grid for such a model: even, plus finer points after the
input's breakpoints (a step, a ramp), so that the peaks they kick appear.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import scipy.linalg
from threadpoolctl import ThreadpoolController

from vdlab.ode import solver

__all__ = ["AFFINE_RTOL", "InputPiece", "exact_if_affine", "expm", "integrate",
           "linear_response", "output_times"]

# The stiff path's tolerances: rtol ten times tighter than ode45's default 1e-3, which
# costs LSODA few steps and keeps the curves' error far below a pixel (tests measure it);
# atol ode45's 1e-6 (1e-7 took 8 % more steps, for errors no plot can show).
STIFF_RTOL, STIFF_ATOL = 1e-4, 1e-6


def integrate(fun: Callable, times: np.ndarray, z0: Sequence[float], *,
              breakpoints: Sequence[float] = (), events=None,
              stiff: bool = False) -> solver.ODEResult:
    """Solve dz/dt = fun(t, z) at ``times`` with the course's solver (vdlab.ode.solver.solve).

    ``fun`` gets a read-only z, so a student's write into z is an error that
    explains Python's aliasing, never a silently wrong curve.

    ``stiff=True`` is for right-hand sides that are, or become, stiff (a
    rolling wheel: its slip relaxes in J Vx / (R^2 dfx/dsx) seconds): LSODA
    from the start at rtol 1e-4, instead of ode45 spending up to a thousand
    steps at its stability limit, drawing its chatter as if it were physics,
    before vdlab.solve hands over.
    """
    if stiff:
        return solver.solve(fun, times, z0, breakpoints=breakpoints, events=events, stiff=True,
                            rtol=STIFF_RTOL, atol=STIFF_ATOL)
    return solver.solve(fun, times, z0, breakpoints=breakpoints, events=events)


# A piece of the input on (start, end], as (start, end, t_ref, w, u0, us, uc):
#   u(t) = u0 + us sin(w (t - t_ref)) + uc cos(w (t - t_ref))
# (a model's explorer cuts its input into such pieces: the quarter car's road, u = [y, ydot])
InputPiece = tuple[float, float, float, float, np.ndarray, np.ndarray, np.ndarray]


_BLAS: list[ThreadpoolController] = []  # made once: finding the BLAS libraries takes ms


def _one_blas_thread():
    """BLAS limited to one thread, for a block of small matrix products.

    For 4x4 matrices SciPy's BLAS threads only cost: 1-10 ms a call on a busy
    2-core machine where one thread takes 0.05 ms, and a quarter-car frame
    needs several. The limit holds only inside the ``with`` block.
    """
    if not _BLAS:
        _BLAS.append(ThreadpoolController())
    return _BLAS[0].limit(limits=1, user_api="blas")


def expm(M: np.ndarray) -> np.ndarray:
    """scipy.linalg.expm on one BLAS thread (see _one_blas_thread)."""
    with _one_blas_thread():
        return scipy.linalg.expm(M)


_BLOCK = 32  # output times per matrix product in linear_response
FINE = 32  # fine output times after each breakpoint, and across a ramp between two
FINE_STEP = 0.2  # the fine spacing: 0.2 / |lambda| of the fastest mode, or less


def output_times(t_end: float, breakpoints: Sequence[float] = (), fastest: float = 0.0,
                 n: int = 801) -> np.ndarray:
    """The times a curve is shown at: ``n`` even ones on [0, t_end], finer after breakpoints.

    At a breakpoint the road jumps or bends and the fastest mode (``fastest``,
    its |eigenvalue| in 1/s) is kicked: FINE times follow, at most
    FINE_STEP / fastest s apart and a quarter of the even spacing (a 2-mass
    body's peak after a step comes within 2 / fastest s), plus one just past
    the breakpoint for a jump itself; FINE more span a short gap between two
    breakpoints (a 10 ms ramp). On an even grid of 12.5 ms alone the ramp's
    peak of 151 m/s^2 falls between the points.
    """
    even = np.linspace(0.0, t_end, n)
    if not len(breakpoints) or t_end <= 0:
        return even
    h = t_end / (n - 1)
    fine = min(h / 4, FINE_STEP / fastest) if fastest > 0 else h / 4
    bps = np.unique(np.asarray(breakpoints, dtype=float))
    bps = bps[(bps >= 0) & (bps < t_end)]
    # Each stretch of fine times replaces the even times inside it, so the grid is
    # a few runs of equal spacing (what linear_response carries fastest).
    keep = np.ones(even.size, dtype=bool)
    extra = []
    for k, b in enumerate(bps):
        if k + 1 < len(bps) and bps[k + 1] - b < FINE * fine:  # a short ramp: span it
            stretch = np.linspace(b, bps[k + 1], FINE + 1)[1:-1]
        else:
            stretch = b + fine * np.arange(1, FINE + 1)
        if b > 0:
            stretch = np.concatenate([[np.nextafter(b, np.inf)], stretch])  # the jump itself
        keep &= (even <= b) | (even > stretch[-1])
        extra.append(stretch)
    times = np.unique(np.concatenate([even[keep], *extra]))
    return times[times <= t_end]


def _propagate(A: np.ndarray, e: np.ndarray, steps: np.ndarray,
               cache: dict) -> tuple[np.ndarray, np.ndarray]:
    """e carried by e' = A e over successive ``steps``: one row per step's end, and the last e.

    A run of equal steps h (the even grid, the fine times) is carried a block
    at a time by the powers of one matrix expm(A h), made once per h.
    """
    n = A.shape[0]
    out = np.empty((steps.size, n))
    changes = np.flatnonzero(~np.isclose(steps[1:], steps[:-1], rtol=1e-9, atol=0.0)) + 1
    for run in np.split(np.arange(steps.size), changes):
        h = float(steps[run[0]])
        key = float(f"{h:.12g}")
        if run.size < 4:
            for i in run:
                e = scipy.linalg.expm(A * steps[i]) @ e  # inside linear_response's limit
                out[i] = e
            continue
        if key not in cache:
            powers = np.empty((2 * _BLOCK, n, n))
            powers[0] = np.eye(n)
            powers[1] = scipy.linalg.expm(A * h)
            m = 2
            while m < 2 * _BLOCK:  # Phi^m .. Phi^(2m-1) from Phi^0 .. Phi^(m-1): one product
                powers[m:2 * m] = powers[:m] @ (powers[m - 1] @ powers[1])
                m *= 2
            cache[key] = powers[:_BLOCK + 1]
        powers = cache[key]
        for j in range(0, run.size, _BLOCK):  # Phi e, Phi^2 e, ... a block at once
            block = powers[1:min(_BLOCK, run.size - j) + 1] @ e
            out[run[j:j + len(block)]] = block
            e = block[-1]
    return out, e


def linear_response(A: np.ndarray, B: np.ndarray, d: np.ndarray, z0: Sequence[float],
                    times: np.ndarray, pieces: list[InputPiece]) -> np.ndarray:
    """Exact z(times) of zdot = A z + B u(t) + d, u given as pieces; times increasing.

    On each piece z = zp + e, where zp(t) is the steady response to the
    piece's constant and sinusoid (A must be invertible, and i w not one of its
    eigenvalues: true for any damped suspension with springs), and the rest
    decays as e(t) = expm(A (t - s)) e(s).
    """
    times = np.asarray(times, dtype=float)
    if times.size > 1 and not (np.diff(times) > 0).all():
        raise ValueError("linear_response needs increasing times")
    n = A.shape[0]
    Z = np.empty((times.size, n))
    z = np.asarray(z0, dtype=float)
    identity = np.eye(n)
    cache: dict = {}
    with _one_blas_thread():
        for start, end, t_ref, w, u0, us, uc in pieces:
            steady = -np.linalg.solve(A, B @ u0 + d)
            wave = (np.linalg.solve(1j * w * identity - A, B @ (uc - 1j * us)) if w
                    else np.zeros(n))

            def particular(t, steady=steady, wave=wave, w=w, t_ref=t_ref):
                return steady + np.real(np.multiply.outer(
                    np.exp(1j * w * (np.atleast_1d(t) - t_ref)), wave))
            first = start == 0.0
            inside = np.flatnonzero(((times >= start) if first else (times > start))
                                    & (times <= end))
            e = z - particular(start)[0]
            last = start
            if inside.size:
                transient, e = _propagate(A, e, np.diff(times[inside], prepend=start), cache)
                Z[inside] = particular(times[inside]) + transient
                last = times[inside[-1]]
            z = particular(end)[0] + scipy.linalg.expm(A * (end - last)) @ e
    return Z


# A function counts as affine where it gives A z + B u + d within this much of the size of
# the terms (|A| |z| + |B| |u| + |d|): round-off is ~1e-15 of it; a nonlinearity this small
# changes no curve by a pixel.
AFFINE_RTOL = 1e-8


def exact_if_affine(fun: Callable, times: np.ndarray, z0: Sequence[float], U: np.ndarray,
                    pieces: list[InputPiece]) -> tuple[np.ndarray, np.ndarray] | None:
    """(Z, F): the exact solution of dz/dt = fun(t, z) at ``times`` and fun(t, z) along it,
    if fun is A z + B u(t) + d with the input u known; else None (then solve it as written).

    ``U`` is u at ``times`` (one row per time) and ``pieces`` the same u as InputPieces
    (for linear_response). fun gets read-only states, like the solver's; any error it
    raises here means None: the solve as written then meets it and reports it.
    """
    times = np.asarray(times, dtype=float)
    U = np.asarray(U, dtype=float).reshape(times.size, -1)
    n = len(z0)
    try:
        model = _identify(fun, times, U, n)
        if model is None:
            return None
        A, B, d = model
        Z = linear_response(A, B, d, z0, times, pieces)
        Z.flags.writeable = False  # the rows go to fun, as the solver's would
        F = np.array([_value(fun, t, z, n) for t, z in zip(times, Z, strict=True)])
    except Exception:  # (a time limit's StudentCodeTimeout is no Exception: it passes)
        return None
    return (Z, F) if _is_affine(F, Z, U, A, B, d) else None


def _value(fun: Callable, t: float, z: np.ndarray, n: int) -> np.ndarray:
    out = np.asarray(fun(float(t), z))
    if out.size != n or out.dtype.kind not in "fiu":  # (complex, objects, text, ...)
        raise ValueError("not a state derivative")  # the solve as written says what it is
    return out.astype(float).ravel()


def _state(z: np.ndarray) -> np.ndarray:
    z = np.array(z, dtype=float)
    z.flags.writeable = False
    return z


def _identify(fun: Callable, times: np.ndarray, U: np.ndarray, n: int):
    """(A, B, d) if fun looks affine at a few points, else None.

    A from unit states at the first time; B and d from z = 0 at the fewest times whose
    inputs span all of U's (pivoted QR picks them); then two other states and times
    must fit, so a nonlinear function is told apart after n + a few calls.
    """
    m = U.shape[1]
    rows = np.column_stack([U, np.ones(times.size)])
    _q, r, order = scipy.linalg.qr(rows.T, mode="economic", pivoting=True)
    rank = int(np.sum(np.abs(np.diag(r)) > 1e-12 * abs(r[0, 0])))
    picked = order[:rank]
    at_rest = np.array([_value(fun, times[k], _state(np.zeros(n)), n) for k in picked])
    Bd = np.linalg.lstsq(rows[picked], at_rest, rcond=None)[0].T  # [B | d]
    B, d = Bd[:, :m], Bd[:, m]
    first = int(picked[0])
    A = np.column_stack([_value(fun, times[first], _state(np.eye(n)[j]), n) - at_rest[0]
                         for j in range(n)])
    # two more points: another time each and a state of every entry at once
    rng = np.random.default_rng(0)
    trial = rng.integers(0, times.size, 2)
    Z = rng.uniform(-1.0, 1.0, (2, n))
    F = np.array([_value(fun, times[k], _state(z), n) for k, z in zip(trial, Z, strict=True)])
    return (A, B, d) if _is_affine(F, Z, U[trial], A, B, d) else None


def _is_affine(F: np.ndarray, Z: np.ndarray, U: np.ndarray, A: np.ndarray, B: np.ndarray,
               d: np.ndarray) -> bool:
    """F = A z + B u + d row by row, within AFFINE_RTOL of the terms' size."""
    with np.errstate(all="ignore"):
        fit = Z @ A.T + U @ B.T + d
        size = np.abs(Z) @ np.abs(A).T + np.abs(U) @ np.abs(B).T + np.abs(d)
        return bool(np.all(np.abs(F - fit) <= AFFINE_RTOL * size))
