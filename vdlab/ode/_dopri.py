"""Dormand-Prince 5(4), the method of MATLAB's ode45, stepped on Python floats (private).

This is the algorithm of SciPy's ``RK45`` step for step: the same tableau, RMS
error norm, step-size controller and first-step rule, so the tests can
compare the two. The difference is the arithmetic: for the course's small
systems (2 to 4 states) sums over Python floats cost far less than numpy
operations on tiny arrays. ``benchmarks/solve.py`` measures it: vdlab's
checked equations on SciPy's own RK45 run at 0.65-0.75x the speed of a naive
port with unchecked equations, on this stepper at 1.0-1.1x.

The state ``y`` and every derivative are plain lists of floats here; the
caller's ``rhs(t, y_list) -> list`` turns them into arrays for student code.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from operator import mul

import numpy as np

# The tableau (Dormand & Prince 1980; Hairer, Norsett & Wanner, Solving ODEs I,
# table II.5.2), entry by entry. Stage s sits at t + Cs h and adds up Asj h k_j.
C2, C3, C4, C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9  # C1 = 0; stages 6 and 7 sit at t + h
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
# the 5th-order solution (B2 = 0), which is also stage 7's state ("first same as last")
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
# the error estimate: 4th- minus 5th-order weights over the 7 stages (E2 = 0)
E1, E3, E4, E5, E6, E7 = (-71 / 57600, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525,
                          1 / 40)
# The 4th-order interpolant inside a step (Shampine's, as in DOPRI5 and SciPy):
# z(t + x h) = z + h * sum over stages k_s of sum_p P[s][p] x^(p+1).
P = np.array([
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408,
     701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
])
# (y1 - y6) / h as weights of the stages k1..k6, for the stiffness test
Y1_MINUS_Y6 = (B1 - A61, -A62, B3 - A63, B4 - A64, B5 - A65, B6)
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0  # SciPy's (and Hairer's) step-size controller
EXPONENT = -1 / 5  # the error of a 4th-order estimate grows like h^5

Rhs = Callable[[float, list], list]


def rms(values: list[float]) -> float:
    """Root-mean-square norm, as SciPy's: sqrt(sum(v^2) / n)."""
    return math.sqrt(sum(map(mul, values, values)) / len(values))


def initial_step(rhs: Rhs, t0: float, y0: list, f0: list, t_bound: float, max_step: float,
                 direction: float, rtol: list, atol: list) -> float:
    """The first step size to try (Hairer, Norsett & Wanner, Solving ODEs I, II.4)."""
    interval = abs(t_bound - t0)
    if interval == 0.0:
        return 0.0
    scale = [a + abs(y) * r for y, a, r in zip(y0, atol, rtol, strict=True)]
    d0 = rms([y / s for y, s in zip(y0, scale, strict=True)])
    d1 = rms([f / s for f, s in zip(f0, scale, strict=True)])
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    h0 = min(h0, interval)
    y1 = [y + h0 * direction * f for y, f in zip(y0, f0, strict=True)]
    f1 = rhs(t0 + h0 * direction, y1)
    d2 = rms([(a - b) / s for a, b, s in zip(f1, f0, scale, strict=True)]) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1 / 5)
    return min(100 * h0, h1, interval, max_step)


def step(rhs: Rhs, t: float, y: list, f: list, h_abs: float, t_bound: float, max_step: float,
         direction: float, rtol: list, atol: list) -> tuple | None:
    """One accepted step from (t, y), where f = rhs(t, y).

    Tries h_abs (within max_step), shrinking it after each rejected try.
    Returns (t_new, y_new, f_new, K, h_abs for the next step), K being the 7
    stages; or None when the step size fell below what floating point can
    resolve at t (the step size "collapsed").

    The stages are written out one by one: for 2 to 4 states this is several
    times faster than a loop over the tableau, and it reads like the method.
    """
    min_step = 10 * abs(math.nextafter(t, direction * math.inf) - t)
    if h_abs > max_step:
        h_abs = max_step
    elif h_abs < min_step:
        h_abs = min_step
    rejected = False
    k1 = f
    while True:
        if h_abs < min_step:
            return None
        t_new = t + h_abs * direction
        if direction * (t_new - t_bound) > 0:
            t_new = t_bound
        h = t_new - t
        h_abs = abs(h)
        k2 = rhs(t + C2 * h, [y0 + A21 * p * h for y0, p in zip(y, k1, strict=True)])
        k3 = rhs(t + C3 * h, [y0 + (A31 * p + A32 * q) * h
                              for y0, p, q in zip(y, k1, k2, strict=True)])
        k4 = rhs(t + C4 * h, [y0 + (A41 * p + A42 * q + A43 * r) * h
                              for y0, p, q, r in zip(y, k1, k2, k3, strict=True)])
        k5 = rhs(t + C5 * h, [y0 + (A51 * p + A52 * q + A53 * r + A54 * u) * h
                              for y0, p, q, r, u in zip(y, k1, k2, k3, k4, strict=True)])
        k6 = rhs(t + h, [y0 + (A61 * p + A62 * q + A63 * r + A64 * u + A65 * v) * h
                         for y0, p, q, r, u, v in zip(y, k1, k2, k3, k4, k5, strict=True)])
        y_new = [y0 + (B1 * p + B3 * r + B4 * u + B5 * v + B6 * w) * h
                 for y0, p, r, u, v, w in zip(y, k1, k3, k4, k5, k6, strict=True)]
        k7 = rhs(t + h, y_new)
        # the error estimate, scaled by the tolerances (SciPy's RMS norm)
        error = rms([(E1 * p + E3 * r + E4 * u + E5 * v + E6 * w + E7 * x) * h
                     / (at + max(abs(y0), abs(y1)) * rt)
                     for p, r, u, v, w, x, y0, y1, at, rt
                     in zip(k1, k3, k4, k5, k6, k7, y, y_new, atol, rtol, strict=True)])
        if error < 1:  # accepted (a NaN error is a rejection, as in SciPy)
            factor = MAX_FACTOR if error == 0 else min(MAX_FACTOR, SAFETY * error**EXPONENT)
            if rejected:
                factor = min(1.0, factor)
            return t_new, y_new, k7, [k1, k2, k3, k4, k5, k6, k7], h_abs * factor
        h_abs *= max(MIN_FACTOR, SAFETY * error**EXPONENT)
        rejected = True


def looks_stiff(K: list, limit: float) -> bool:
    """|h lambda| >= limit for the step whose stages are K (h cancels out of the ratio).

    Hairer's test: K[5] and K[6] are f at t + h at two nearby states, so
    |K[6] - K[5]| / |y1 - y6| estimates the largest |lambda| of the Jacobian.
    """
    num = [a - b for a, b in zip(K[6], K[5], strict=True)]
    den = [sum(map(mul, Y1_MINUS_Y6, ks)) for ks in zip(*K[:6], strict=True)]
    return sum(map(mul, num, num)) >= limit * limit * sum(map(mul, den, den)) > 0


def interpolant(t_old: float, t_new: float, y_old: list, K: list) -> Callable[[float], np.ndarray]:
    """z(t) inside one step, from the 4th-order dense output (as SciPy's RkDenseOutput)."""
    h = t_new - t_old
    Q = np.array(K).T @ P  # (n, 4)
    y0 = np.array(y_old)

    def z(t: float) -> np.ndarray:
        x = (t - t_old) / h
        return y0 + h * (Q @ np.array([x, x * x, x**3, x**4]))

    return z
