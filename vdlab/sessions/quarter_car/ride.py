"""Session 2, beyond the handout: ride analysis of the linear quarter car.

The state-space form zdot = A z + B u + d of both models (the same equations as the
EOMs in quarter_car.py), their modes (natural frequencies, damping ratios, mode
shapes), their frequency response to the road, and the RMS ride measures of a
solve (body acceleration, suspension travel, tyre load).
"""

from __future__ import annotations

import dis
import math
import sys
from dataclasses import dataclass

import numpy as np

from vdlab import _validate
from vdlab.sessions.quarter_car.quarter_car import (
    PARAMETERS_1MASS,
    PARAMETERS_2MASS,
    Road,
    trajectory,
)

__all__: list[str] = []

_check1 = PARAMETERS_1MASS.check
_check2 = PARAMETERS_2MASS.check


@dataclass(frozen=True)
class StateSpace:
    """The linear quarter car as matrices: zdot = A z + B u + d.

    A (n, n) state matrix, B (n, 2) input matrix for the road input
    u = [y, ydot] [m, m/s], d (n,) the constant gravity term. The same
    equations as the EOM functions, written so linear algebra can use them
    (eigenvalues, frequency response).
    """

    A: np.ndarray
    B: np.ndarray
    d: np.ndarray

    def __iter__(self):
        names = _unpacked_into(sys._getframe(1))
        if names is not None and names != 3:
            raise ValueError(
                f"A StateSpace has three parts, A, B and d (zdot = A z + B u + d, d the "
                f"constant gravity term), and it was unpacked into {names} names: write "
                f"`A, B, d = state_space_1mass(...)` (or ss = ..., then ss.A, ss.B, ss.d)."
                + (" MATLAB's ss(A, B, C, D) also has an output equation y = C z + D u; "
                   "this one has none: take the outputs you need from z (and zdot) yourself."
                   if names == 4 else ""))
        yield self.A
        yield self.B
        yield self.d


_UNPACK = dis.opmap["UNPACK_SEQUENCE"]


def _unpacked_into(frame) -> int | None:
    """How many names ``a, b, ... = thing`` unpacks into, read from the caller's bytecode
    (CPython runs UNPACK_SEQUENCE n there), or None for any other use (list(ss), a loop).

    Python's own error for ``A, B, C, D = ss`` is "not enough values to unpack" with no
    word of which values there are; reading the count lets the message name them."""
    try:
        code, at = frame.f_code.co_code, frame.f_lasti
        return code[at + 1] if code[at] == _UNPACK else None
    except (AttributeError, IndexError):  # another Python: let the unpacking speak
        return None


class _ReadOnly(np.ndarray):
    """A StateSpace matrix: numpy's read-only array, with a message that says what to do.

    Writing into it (MATLAB's ``A(2, 2) = 0``) would otherwise give numpy's bare
    "assignment destination is read-only". Arithmetic gives ordinary arrays.
    """

    def __setitem__(self, index, value) -> None:
        if not self.flags.writeable:
            name = getattr(self, "_name", "this matrix")
            raise ValueError(
                f"{name} of a StateSpace is read-only, so that the model cannot change by "
                f"accident. To change an entry, work on a copy: {name} = ss.{name}.copy(), "
                f"then {name}[...] = ... (or build a new StateSpace(A, B, d))."
            )
        super().__setitem__(index, value)

    def __array_wrap__(self, obj, context=None, return_scalar=False):
        return np.asarray(obj)[()] if return_scalar else np.asarray(obj)

    def __array_finalize__(self, obj) -> None:
        self._name = getattr(obj, "_name", "this matrix")

    def __repr__(self) -> str:
        return repr(np.asarray(self))  # prints as the plain array it is


def _frozen(A: np.ndarray, B: np.ndarray, d: np.ndarray, **parameters: float) -> tuple:
    if not all(np.isfinite(a).all() for a in (A, B, d)):
        raise _validate.too_extreme("the state space form could not be computed", **parameters)
    out = []
    for name, a in (("A", A), ("B", B), ("d", d)):
        view = a.view(_ReadOnly)
        view._name = name
        view.setflags(write=False)  # a StateSpace is frozen: so are its matrices
        out.append(view)
    return tuple(out)


@_validate.arguments()
def state_space_1mass(g: float, m: float, K: float, c: float) -> StateSpace:
    """The one-mass model (Eq. 2.5) as zdot = A z + B u + d, z = [x, xdot], u = [y, ydot].

        A = [[0, 1], [-K/m, -c/m]],   B = [[0, 0], [K/m, c/m]],   d = [0, -g]

    g [m/s^2], m [kg], K [N/m], c [N*s/m], in quarter_1mass_eom's order.
    """
    g, m, K, c = _check1(g=g, m=m, K=K, c=c).values()
    A = np.array([[0.0, 1.0], [-K / m, -c / m]])
    B = np.array([[0.0, 0.0], [K / m, c / m]])
    d = np.array([0.0, -g])
    return StateSpace(*_frozen(A, B, d, g=g, m=m, K=K, c=c))


@_validate.arguments()
def state_space_2mass(g: float, mu: float, ms: float, K: float, kt: float, c: float) -> StateSpace:
    """The two-mass model (Eq. 2.12) as zdot = A z + B u + d.

    z = [xs, xsdot, xu, xudot], u = [y, ydot] (ydot does not enter: the tyre
    has no damping, so B's second column is zero):

        A = [[0,      1,     0,            0    ],
             [-K/ms, -c/ms,  K/ms,         c/ms ],
             [0,      0,     0,            1    ],
             [K/mu,   c/mu, -(K + kt)/mu, -c/mu]]
        B = [[0, 0], [0, 0], [0, 0], [kt/mu, 0]],   d = [0, -g, 0, -g]

    g [m/s^2], mu, ms [kg], K, kt [N/m], c [N*s/m], in quarter_2mass_eom's order.
    """
    g, mu, ms, K, kt, c = _check2(g=g, mu=mu, ms=ms, K=K, kt=kt, c=c).values()
    A = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-K / ms, -c / ms, K / ms, c / ms],
        [0.0, 0.0, 0.0, 1.0],
        [K / mu, c / mu, -(K + kt) / mu, -c / mu],
    ])
    B = np.zeros((4, 2))
    B[3, 0] = kt / mu
    d = np.array([0.0, -g, 0.0, -g])
    return StateSpace(*_frozen(A, B, d, g=g, mu=mu, ms=ms, K=K, kt=kt, c=c))


__all__ += ["StateSpace", "state_space_1mass", "state_space_2mass"]


@dataclass(frozen=True)
class Modes:
    """Natural frequencies and damping of a quarter car, the body mode first.

    f_undamped [Hz]  natural frequencies with the damper removed (c = 0)
    f_n [Hz]         |lambda| / 2 pi for each mode's eigenvalue lambda
    zeta [-]         damping ratio -Re(lambda) / |lambda| (> 1: overdamped)
    f_d [Hz]         damped frequency |Im(lambda)| / 2 pi (0 if overdamped)
    shapes           one row per mode: the complex amplitudes of [x] or [xs, xu],
                     scaled so the largest is 1
    eigenvalues      the state matrix's eigenvalues [1/s], two per mode

    An overdamped mode has two real eigenvalues; then f_n is the geometric mean
    of their magnitudes and zeta = -(sum)/(2 sqrt(product)), as for a complex pair.
    Unpacks as ``f_n, zeta = modes_2mass(...)``.
    """

    f_undamped: np.ndarray
    f_n: np.ndarray
    zeta: np.ndarray
    f_d: np.ndarray
    shapes: np.ndarray
    eigenvalues: np.ndarray

    def __iter__(self):
        yield self.f_n
        yield self.zeta


def _pair_up(eigenvalues: np.ndarray) -> list[tuple[complex, complex]]:
    """Eigenvalues grouped into modes: complex conjugate pairs, then real roots by size."""
    lam = np.asarray(eigenvalues, dtype=complex)
    # A root is real if its imaginary part is rounding noise next to its size.
    real = np.abs(lam.imag) <= 1e-9 * np.abs(lam)
    upper = [complex(v) for v in lam[~real] if v.imag > 0]
    reals = sorted((complex(v.real) for v in lam[real]), key=abs)
    pairs = [(v, v.conjugate()) for v in upper]
    pairs += [(reals[k], reals[k + 1]) for k in range(0, len(reals), 2)]
    return pairs


def _body_share(shape: np.ndarray) -> float:
    """How much of a mode is the body's motion: |xs| / (|xs| + |xu|) (1 for one mass)."""
    return abs(shape[0]) / np.sum(np.abs(shape))


def _modes(A: np.ndarray, positions: list[int], f_undamped: np.ndarray,
           undamped_shapes: np.ndarray, **parameters: float) -> Modes:
    values, vectors = np.linalg.eig(A)
    rows = []
    for a, b in _pair_up(values):
        omega_n = math.sqrt(max((a * b).real, 0.0))
        if not 0 < omega_n < math.inf:  # rounding lost a root: the scales are too far apart
            raise _validate.too_extreme(
                "the modes could not be computed", "a root of the characteristic equation is "
                "lost in rounding next to one about 1e16 times larger, or overflows",
                **parameters)
        k = int(np.argmin(np.abs(values - a)))
        shape = vectors[positions, k]
        shape = shape / shape[np.argmax(np.abs(shape))]
        if parameters["c"] == 0:  # undamped: the roots are imaginary, their real part
            a, b = complex(0.0, a.imag), complex(0.0, b.imag)  # is round-off (1e-17)
        # a passive damper (c >= 0) cannot give negative damping: a negative zeta is
        # round-off too, and would print as an unstable mode
        zeta = max(-(a + b).real / (2 * omega_n), 0.0) + 0.0  # + 0.0: no -0.0
        rows.append((omega_n, zeta, abs(a.imag), shape, (a, b)))
    rows.sort(key=lambda row: -_body_share(row[3]))  # the body mode first
    order = np.argsort([-_body_share(s) for s in undamped_shapes], kind="stable")
    two_pi = 2 * math.pi
    return Modes(
        f_undamped=np.asarray(f_undamped)[order],
        f_n=np.array([r[0] for r in rows]) / two_pi,
        zeta=np.array([r[1] for r in rows]),
        f_d=np.array([r[2] for r in rows]) / two_pi,
        shapes=np.array([r[3] for r in rows]),
        eigenvalues=np.array([r[4] for r in rows]),
    )


_NO_G = ("Unlike state_space_1mass and state_space_2mass, the modes take no g: gravity only "
         "shifts the rest position, so drop it.")


@_validate.arguments(_NO_G)
def modes_1mass(m: float, K: float, c: float) -> Modes:
    """The one-mass model's single mode: m lambda^2 + c lambda + K = 0.

    f_undamped = sqrt(K/m) / 2 pi, zeta = c / (2 sqrt(K m)). m [kg], K [N/m], c [N*s/m].
    """
    ss = state_space_1mass(0.0, m, K, c)  # gravity only shifts the rest position
    return _modes(ss.A, [0], np.array([math.sqrt(K / m) / (2 * math.pi)]), np.ones((1, 1)),
                  m=m, K=K, c=c)


@_validate.arguments(_NO_G)
def modes_2mass(mu: float, ms: float, K: float, kt: float, c: float) -> Modes:
    """The two-mass model's body mode (about 1.1 Hz) and wheel-hop mode (about 11 Hz).

    The eigenvalues of the state matrix (state_space_2mass), grouped into modes;
    f_undamped from the undamped problem  det(Kmat - omega^2 M) = 0  with
    M = diag(ms, mu), Kmat = [[K, -K], [-K, K + kt]]. mu, ms [kg], K, kt [N/m],
    c [N*s/m], in quarter_2mass_eom's order. Shapes are [xs, xu].
    """
    ss = state_space_2mass(0.0, mu, ms, K, kt, c)
    stiffness_over_mass = np.array([[K / ms, -K / ms], [-K / mu, (K + kt) / mu]])
    omega2, shapes = np.linalg.eig(stiffness_over_mass)
    return _modes(ss.A, [0, 2], np.sqrt(omega2.real) / (2 * math.pi), shapes.T,
                  mu=mu, ms=ms, K=K, kt=kt, c=c)


@dataclass(frozen=True)
class FrequencyResponse:
    """Steady-state response to a sine road y = Re(e^(i 2 pi f t)) [per metre of road].

    Complex amplitudes at the frequencies f [Hz]: |.| is the gain, angle the phase.
    body      body displacement over road displacement (the transmissibility) [-]
    body_acc  body acceleration [m/s^2 per m]
    travel    suspension travel: x - y (one mass) or xs - xu (two masses) [-]
    tyre      tyre deflection xu - y [-] (two masses; None for one); times kt it
              is the dynamic tyre load [N per m]
    Unpacks as ``f, body = frequency_response_2mass(...)``.
    """

    f: np.ndarray
    body: np.ndarray
    body_acc: np.ndarray
    travel: np.ndarray
    tyre: np.ndarray | None = None

    def __iter__(self):
        yield self.f
        yield self.body


def _frequencies(f) -> np.ndarray:
    """f [Hz] in any shape (number, list, row, column, np.matrix, grid) as a float array."""
    arr = _validate.array("f", f, "frequencies in Hz")
    if np.any(arr < 0):
        raise ValueError(f"f must hold frequencies >= 0 Hz, got f = {_validate.show(f)}")
    return arr


_UNBOUNDED = complex(math.inf, 0.0)


def _response(ss: StateSpace, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """States per metre of road, one row per frequency of f.ravel(), and where the
    response is unbounded:

        (i omega I - A) z = B [1, i omega]

    Without damping, at a natural frequency the matrix is singular: the response is
    unbounded and that row is inf (complex(inf, 0)).
    """
    n = ss.A.shape[0]
    with np.errstate(over="ignore", invalid="ignore"):  # f near 1e308: told by the caller
        omega = 2 * math.pi * f.reshape(-1)
        lhs = 1j * omega[:, None, None] * np.eye(n) - np.asarray(ss.A)
        rhs = (np.asarray(ss.B) @ np.stack([np.ones_like(omega), 1j * omega]).astype(complex)).T
        try:
            return np.linalg.solve(lhs, rhs[..., None])[..., 0], np.zeros(omega.size, bool)
        except np.linalg.LinAlgError:  # an undamped resonance: solve frequency by frequency
            z = np.full((omega.size, n), _UNBOUNDED)
            for k in range(omega.size):
                try:
                    z[k] = np.linalg.solve(lhs[k], rhs[k])
                except np.linalg.LinAlgError:
                    pass
            return z, np.isinf(z).any(axis=1)


def _amplitudes(f: np.ndarray, resonant: np.ndarray, parts: dict, **parameters: float
                ) -> list[np.ndarray]:
    """The amplitudes (f's shape), inf at the frequencies where the response is unbounded.

    A value that is not finite anywhere else is an overflow (f = 1e308 Hz, where omega
    = 2 pi f itself overflows): an error naming the frequency, not a silent nan.
    """
    out = []
    for name, a in parts.items():
        a = np.array(a, dtype=complex)  # a copy, and an array even for one frequency
        a.reshape(-1)[resonant] = _UNBOUNDED  # inf - 1 and -omega^2 inf are no longer (inf, 0)
        lost = ~np.isfinite(a.reshape(-1)) & ~resonant
        if lost.any():
            at = float(f.reshape(-1)[lost][0])
            raise _validate.too_extreme(
                f"the frequency response's {name} could not be computed at f = {at!r} Hz",
                f=at, **parameters)
        out.append(a)
    return out


@_validate.arguments("The frequency responses take no g: gravity does not change them.")
def frequency_response_1mass(f, m: float, K: float, c: float) -> FrequencyResponse:
    """The one-mass model's response to a sine road at frequencies f [Hz].

        x / y = (K + i omega c) / (K - m omega^2 + i omega c),   omega = 2 pi f

    At f -> 0 the body follows the road (body -> 1, travel -> 0). f may be a
    number, a list, a row, a column, an np.matrix or a grid: every amplitude has
    f's shape. With c = 0, at the natural frequency sqrt(K/m) / 2 pi the response
    is unbounded: the amplitudes there are inf.
    """
    f = _frequencies(f)
    z, resonant = _response(state_space_1mass(0.0, m, K, c), f)
    body = z[:, 0].reshape(f.shape)
    # -omega (omega x), not -omega**2 x: at f = 1e300 Hz omega**2 overflows, while the
    # acceleration itself tends to i omega c / m, a finite number
    with np.errstate(invalid="ignore", over="ignore"):  # inf times 0, overflows: replaced
        omega = 2 * math.pi * f
        body, acc, travel = _amplitudes(
            f, resonant, {"body": body, "body_acc": -omega * (omega * body),
                          "travel": body - 1}, m=m, K=K, c=c)
    return FrequencyResponse(f=f, body=body, body_acc=acc, travel=travel)


@_validate.arguments("The frequency responses take no g: gravity does not change them.")
def frequency_response_2mass(f, mu: float, ms: float, K: float, kt: float,
                             c: float) -> FrequencyResponse:
    """The two-mass model's response to a sine road at frequencies f [Hz].

    From the state-space form: (i omega I - A) Z = B [1, i omega]. At f -> 0
    both masses follow the road (body -> 1, travel and tyre -> 0). f in any
    shape, as for frequency_response_1mass; with c = 0 the amplitudes are inf at
    the two natural frequencies.
    """
    f = _frequencies(f)
    z, resonant = _response(state_space_2mass(0.0, mu, ms, K, kt, c), f)
    xs, xu = z[:, 0].reshape(f.shape), z[:, 2].reshape(f.shape)
    with np.errstate(invalid="ignore", over="ignore"):
        omega = 2 * math.pi * f
        body, acc, travel, tyre = _amplitudes(
            f, resonant, {"body": xs, "body_acc": -omega * (omega * xs), "travel": xs - xu,
                          "tyre": xu - 1}, mu=mu, ms=ms, K=K, kt=kt, c=c)
    return FrequencyResponse(f=f, body=body, body_acc=acc, travel=travel, tyre=tyre)


@dataclass(frozen=True)
class RMS:
    """Root-mean-square measures of a ride, about the static rest position.

    body_acc [m/s^2] (comfort), travel [m] (space the suspension needs),
    tyre_load [N] (dynamic tyre load, road holding; None for one mass).
    """

    body_acc: float
    travel: float
    tyre_load: float | None = None


def _rms(t: np.ndarray, values: np.ndarray, **parameters: float) -> float:
    """sqrt of the time average of values^2, by the trapezoidal rule (t need not be even)."""
    with np.errstate(over="ignore"):
        mean_square = np.trapezoid(values**2, t) / (t[-1] - t[0])
    if not mean_square < math.inf:  # squares beyond 1e308
        raise _validate.too_extreme("the RMS values could not be computed", **parameters)
    return math.sqrt(mean_square)


def _window(t, Z, n: int, labels: str, t_start: float) -> tuple[np.ndarray, np.ndarray]:
    t, Z = trajectory(t, Z, n, labels, at_least=2)
    if t[0] > t[-1]:  # a backwards solve: the same ride, read forwards
        t, Z = t[::-1], Z[::-1]
    t_start = _validate.finite("t_start", t_start)
    keep = t >= t_start
    if keep.sum() < 2 or t[keep][-1] == t[keep][0]:
        raise ValueError(f"t_start = {t_start!r} s leaves fewer than 2 output times "
                         f"(the solve ends at {t[-1]:g} s)")
    return t[keep], Z[keep]


@_validate.arguments()
def rms_1mass(t, Z, g: float, m: float, K: float, c: float, road: Road, *,
              t_start: float = 0.0) -> RMS:
    """RMS body acceleration and suspension travel of a one-mass solve, from t_start [s].

    Travel is measured from its static value -m g / K; give t_start after the start
    transient. t, Z: the solve's output (t any vector shape, forwards or backwards);
    road the one it was solved on (one written for one time at a time works too).
    """
    _validate.check_road(road)  # before the rest: the commonest mistake
    t, Z = _window(t, Z, 2, "2 columns [x, xdot]", t_start)
    A, B, d = state_space_1mass(g, m, K, c)
    y, ydot = _validate.road_on_times(road, t)
    zdot = Z @ A.T + np.column_stack([y, ydot]) @ B.T + d
    travel = Z[:, 0] - y + m * g / K
    given = {"g": g, "m": m, "K": K, "c": c}
    return RMS(body_acc=_rms(t, zdot[:, 1], **given), travel=_rms(t, travel, **given))


@_validate.arguments()
def rms_2mass(t, Z, g: float, mu: float, ms: float, K: float, kt: float, c: float,
              road: Road, *, t_start: float = 0.0) -> RMS:
    """RMS body acceleration, suspension travel and dynamic tyre load of a two-mass solve.

    Each is measured from its static value (travel -ms g / K, tyre load
    (ms + mu) g), from t_start [s]. The tyre load is kt (y - xu) [N]. t, Z and
    road as for rms_1mass.
    """
    _validate.check_road(road)
    t, Z = _window(t, Z, 4, "4 columns [xs, xsdot, xu, xudot]", t_start)
    A, B, d = state_space_2mass(g, mu, ms, K, kt, c)
    y, ydot = _validate.road_on_times(road, t)
    zdot = Z @ A.T + np.column_stack([y, ydot]) @ B.T + d
    travel = Z[:, 0] - Z[:, 2] + ms * g / K
    tyre_load = kt * (y - Z[:, 2]) - (ms + mu) * g
    given = {"g": g, "mu": mu, "ms": ms, "K": K, "kt": kt, "c": c}
    return RMS(body_acc=_rms(t, zdot[:, 1], **given), travel=_rms(t, travel, **given),
               tyre_load=_rms(t, tyre_load, **given))


__all__ += ["FrequencyResponse", "Modes", "RMS", "frequency_response_1mass",
            "frequency_response_2mass", "modes_1mass", "modes_2mass", "rms_1mass", "rms_2mass"]
