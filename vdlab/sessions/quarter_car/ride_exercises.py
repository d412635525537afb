"""Session 2's going-further exercises (bonus points): the two-mass car as linear algebra.

The student writes the state-space matrices of Eq. 2.12 as a function of the parameters,
``A, B = state_matrices_2mass(mu, ms, K, kt, c)`` (zdot = A z + B u + d, u = [y, ydot]),
and builds two functions on it, each checked like an equation of motion (their specs,
with the hand-written mistakes, are in exercises.py: a mistake is the spec module's):

    natural_frequencies_2mass(mu, ms, K, kt, c) -> [f_body, f_wheel, zeta_body, zeta_wheel]
        G1: the modes from np.linalg.eig(A): f_n = |λ| / 2π [Hz], ζ = -Re λ / |λ| [-],
        one pair of eigenvalues per mode, the body bounce (the slower mode) first
    frequency_response(f, mu, ms, K, kt, c) -> [|xs/y|, |xu/y|]
        G2: the steady response to a road y = sin(2π f t), from
        (jω I - A) Z = B [1, jω] with np.linalg.solve, ω = 2π f [rad/s]

The references are vdlab's own (ride.py's modes_2mass and frequency_response_2mass);
here are the samples and the pieces the mistakes are made of, the linear algebra's
traps: Hz against rad/s, the damped frequency for f_n, a matrix without its damping,
eigenvalues taken as they come instead of one per pair, A transposed, jω added to every
entry of A, MATLAB's 1-based columns.
"""

from __future__ import annotations

import math

import numpy as np

from vdlab.exercises._spec import Exercise
from vdlab.parameters import Parameter, ParameterTable
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_2MASS
from vdlab.sessions.quarter_car.ride import frequency_response_2mass, modes_2mass

_NAMES = ("mu", "ms", "K", "kt", "c")
_HANDOUT = tuple(PARAMETERS_2MASS[p].default for p in _NAMES)
FREQUENCY = ParameterTable(
    "The two-mass quarter car on a sine road (Session 2, G2)",
    Parameter("f", 0.5, "Hz", "the road's frequency", minimum=0.0, strict=True,
              slider=(0.1, 30.0, 0.1)),
    *(PARAMETERS_2MASS[p] for p in _NAMES),
)


def _matrices(mu, ms, K, kt, c) -> tuple[np.ndarray, np.ndarray]:
    """A and B of Eq. 2.12, written out again (the mistakes change them)."""
    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-K / ms, -c / ms, K / ms, c / ms],
                  [0.0, 0.0, 0.0, 1.0],
                  [K / mu, c / mu, -(K + kt) / mu, -c / mu]])
    B = np.zeros((4, 2))
    B[3, 0] = kt / mu
    return A, B


# --- the samples: parameter sets where both modes oscillate and the body's is slower --


def _underdamped(args: tuple) -> bool:
    modes = modes_2mass(*args)
    return bool(np.all(modes.zeta < 0.95) and modes.f_n[0] < 0.8 * modes.f_n[1])


def _parameter_sets(rng: np.random.Generator, count: int) -> list[tuple]:
    """The handout's values first, then random ones from the sliders (both modes
    oscillating, the body bounce clearly the slower: so "the body first" and "the slower
    first" are one order, and each mode has a pair of complex eigenvalues)."""
    sets = [_HANDOUT]
    while len(sets) < count:
        args = tuple(float(rng.uniform(*PARAMETERS_2MASS[p].slider[:2])) for p in _NAMES)
        if args[-1] > 50.0 and _underdamped(args):  # (c > 0: every mode is damped)
            sets.append(args)
    return sets


def modes_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    return _parameter_sets(rng, ex.count)


def response_samples(rng: np.random.Generator, ex: Exercise) -> list[tuple]:
    """Frequencies spread on a log scale over 0.1-30 Hz (both resonances), the handout's
    0.5 Hz first."""
    sets = _parameter_sets(rng, ex.count)
    frequencies = [0.5, *10 ** rng.uniform(-1.0, math.log10(30.0), ex.count - 1)]
    return [(float(f), *args) for f, args in zip(frequencies, sets, strict=True)]


# --- G1: the modes ---------------------------------------------------------------------


def natural_frequencies_2mass(mu: float, ms: float, K: float, kt: float,
                              c: float) -> np.ndarray:
    """[f_body, f_wheel] [Hz] and [zeta_body, zeta_wheel] [-] of the two-mass model (vdlab's
    modes_2mass, the body mode first)."""
    modes = modes_2mass(mu, ms, K, kt, c)
    return np.array([*modes.f_n, *modes.zeta])


def modes_of(lam: np.ndarray, *, hz: bool = True, damped: bool = False,
                      zeta_sign: float = -1.0) -> np.ndarray:
    """The two modes from the eigenvalues λ, the upper one of each pair, slower first."""
    upper = sorted((v for v in lam if v.imag > 0), key=abs)
    scale = 2 * math.pi if hz else 1.0
    f = [(abs(v.imag) if damped else abs(v)) / scale for v in upper]
    return np.array([*f, *(zeta_sign * v.real / abs(v) for v in upper)])


def eig_A(mu, ms, K, kt, c, *, transpose: bool = False) -> np.ndarray:
    A = _matrices(mu, ms, K, kt, c)[0]
    return np.linalg.eigvals(A.T if transpose else A)


def periods(lam: np.ndarray) -> np.ndarray:
    """2π / |λ| (the periods, s) where the frequencies belong."""
    modes = modes_of(lam)
    return np.array([1 / modes[0], 1 / modes[1], modes[2], modes[3]])


def as_they_come(mu, ms, K, kt, c) -> np.ndarray:
    """f and ζ of the first two eigenvalues numpy returns: often one pair, one mode twice."""
    lam = eig_A(mu, ms, K, kt, c)[:2]
    return np.array([*(np.abs(lam) / (2 * math.pi)), *(-lam.real / np.abs(lam))])


# --- G2: the frequency response --------------------------------------------------------


def frequency_response(f: float, mu: float, ms: float, K: float, kt: float,
                       c: float) -> np.ndarray:
    """[|xs/y|, |xu/y|] [-] of the two-mass model on a sine road of frequency f [Hz] (vdlab's
    frequency_response_2mass: xu = xs - travel)."""
    fr = frequency_response_2mass(f, mu, ms, K, kt, c)
    return np.array([abs(fr.body), abs(fr.body - fr.travel)])


def solve(f, mu, ms, K, kt, c, *, omega=None, transpose=False, every_entry=False,
           damping=True, take=(0, 2), part=np.abs, tyre_row=3) -> np.ndarray:
    """The response as a student's function computes it, with one thing changed."""
    A, B = _matrices(mu, ms, K, kt, c if damping else 0.0)
    B = B[[0, 3, 2, 1]] if tyre_row == 1 else B
    w = 2 * math.pi * f if omega is None else omega
    A = A.T if transpose else A
    M = 1j * w - A if every_entry else 1j * w * np.eye(4) - A
    Z = np.linalg.solve(M, B @ np.array([1.0, 1j * w]))
    return part(Z[list(take)])
