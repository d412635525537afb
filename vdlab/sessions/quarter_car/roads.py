"""Road profiles for the quarter-car models.

A road is a callable ``road(t) -> (y, ydot)``: the height of the road under the
tyre [m] and its rate of change [m/s] at time t [s]. Both accept a number or an
array of times. A road also lists its ``breakpoints``, the times where it is not
smooth, to pass to ``ode45(..., breakpoints=road.breakpoints)``.

The handout's two roads
    * ``sine_road()``: y = 0.1 sin(pi t), the one-mass model's road (Task 2.1);
    * ``step_road()``: y jumps from 0 to 0.15 m just after t = 2 s, the two-mass
      model's road (Task 2.2).
and beyond the handout
    * ``iso8608_road("C", speed, duration)``: a random road with the displacement
      spectrum of ISO 8608's road classes A (best) to H (worst).

Why the step needs care in the one-mass model (Task 2.3)
    The one-mass model's damper pushes on the body with c (xdot - ydot). For an
    ideal step, ydot is zero everywhere except at t = 2 s, where it is an impulse
    of area 0.15 m (a Dirac delta). No function value can carry an impulse, so an
    ideal step reports ydot = 0, exactly what the handout's swapped code does when
    ydot is set to 0. That silently drops a kick: the damper's impulse c * 0.15 N*s
    makes the body's velocity jump by c * 0.15 / m (0.955 m/s with the handout's
    numbers). The two-mass model has no damper to the road, so it is unaffected.

    ``step_road(rise_time=0.01)`` is the physical fix: the road rises over 10 ms
    along a half-cosine, ydot is finite and integrates to 0.15 m, and the damper
    delivers its kick. As the rise time shrinks, the response approaches the ideal
    step's exact (impulse) response.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable

__all__ = ["ISO8608_CLASSES", "PARAMETERS", "RandomRoad", "SineRoad", "StepRoad",
           "iso8608_psd", "iso8608_road", "sine_road", "step_road"]

PARAMETERS = ParameterTable(
    "Roads (Session 2)",
    Parameter("amplitude", 0.1, "m", "sine road: amplitude of y = a sin(omega t)",
              slider=(-0.3, 0.3, 0.01), symbol="a"),
    Parameter("omega", math.pi, "rad/s", "sine road: angular frequency (pi rad/s = 0.5 Hz)",
              minimum=0.0, strict=True, slider=(0.1, 40.0, 0.1), symbol=r"\omega"),
    Parameter("height", 0.15, "m", "step road: height of the step", slider=(-0.3, 0.3, 0.01),
              symbol="h"),
    Parameter("t_step", 2.0, "s", "step road: when the step comes", slider=(0.0, 10.0, 0.1),
              symbol=r"t_\mathrm{step}"),
    Parameter("rise_time", 0.0, "s", "step road: 0 = ideal step, > 0 = half-cosine rise",
              minimum=0.0, slider=(0.0, 0.2, 0.005), symbol=r"\tau"),
    Parameter("speed", 20.0, "m/s", "random road: the car's speed along it", minimum=0.0,
              strict=True, maximum=70.0, slider=(1.0, 40.0, 0.5), symbol="v", display="km/h"),
    Parameter("duration", 60.0, "s", "random road: time to drive it (then it repeats)",
              minimum=0.0, strict=True, maximum=600.0, slider=(5.0, 120.0, 5.0),
              symbol=r"t_\mathrm{road}"),
)
_ROAD = PARAMETERS.defaults()


def _is_scalar(t: object) -> bool:
    return isinstance(t, float | int) or np.ndim(t) == 0


@dataclass(frozen=True)
class SineRoad:
    """y = amplitude sin(omega t) [m], ydot = amplitude omega cos(omega t) [m/s]."""

    amplitude: float = _ROAD["amplitude"]
    omega: float = _ROAD["omega"]

    def __post_init__(self) -> None:
        _validate.finite("amplitude", self.amplitude)
        _validate.positive("omega", self.omega, "rad/s")

    @property
    def breakpoints(self) -> tuple[float, ...]:
        return ()  # smooth everywhere

    @property
    def has_impulse(self) -> bool:
        return False  # ydot is an ordinary function: nothing is dropped

    def __call__(self, t: float | np.ndarray) -> tuple:
        a, w = self.amplitude, self.omega
        if type(t) is float and -math.inf < t < math.inf:  # a solver's call, checked quickly
            return a * math.sin(w * t), a * w * math.cos(w * t)
        if _is_scalar(t):
            t = _validate.finite("t", t)
            return a * math.sin(w * t), a * w * math.cos(w * t)
        t = _validate.array("t", t, "times in seconds")
        return a * np.sin(w * t), a * w * np.cos(w * t)


@dataclass(frozen=True)
class StepRoad:
    """A step of ``height`` [m] at ``t_step`` [s]; y = 0 for t <= t_step.

    ``rise_time`` = 0: an ideal step, ydot reported as 0 (the impulse is
    dropped, see the module notes; ``has_impulse`` is True to say so).
    ``rise_time`` > 0: a smoothed step that rises along a half-cosine between
    t_step and t_step + rise_time, with the matching finite ydot.
    """

    height: float = _ROAD["height"]
    t_step: float = _ROAD["t_step"]
    rise_time: float = _ROAD["rise_time"]

    def __post_init__(self) -> None:
        _validate.finite("height", self.height)
        _validate.finite("t_step", self.t_step)
        _validate.nonnegative("rise_time", self.rise_time, "s")

    @property
    def breakpoints(self) -> tuple[float, ...]:
        if self.rise_time == 0:
            return (self.t_step,)
        return (self.t_step, self.t_step + self.rise_time)

    @property
    def has_impulse(self) -> bool:
        """True if ydot contains an impulse this function cannot report."""
        return self.rise_time == 0 and self.height != 0

    def __call__(self, t: float | np.ndarray) -> tuple:
        h, t0, tau = self.height, self.t_step, self.rise_time
        if type(t) is float or _is_scalar(t):
            t = _validate.finite("t", t)
            if t <= t0:
                return 0.0, 0.0
            if tau == 0 or t >= t0 + tau:
                return h, 0.0
            phase = math.pi * (t - t0) / tau
            return 0.5 * h * (1 - math.cos(phase)), 0.5 * h * math.pi / tau * math.sin(phase)
        t = _validate.array("t", t, "times in seconds")
        if tau == 0:
            return np.where(t <= t0, 0.0, h), np.zeros_like(t)
        phase = np.clip(math.pi * (t - t0) / tau, 0.0, math.pi)
        y = 0.5 * h * (1 - np.cos(phase))
        ydot = np.where((t > t0) & (t < t0 + tau), 0.5 * h * math.pi / tau * np.sin(phase), 0.0)
        return y, ydot


def sine_road(amplitude: float = _ROAD["amplitude"], omega: float = _ROAD["omega"]) -> SineRoad:
    """The handout's Task 2.1 road, y = 0.1 sin(pi t) [m] by default."""
    return SineRoad(amplitude=amplitude, omega=omega)


def step_road(
    height: float = _ROAD["height"], t_step: float = _ROAD["t_step"],
    rise_time: float = _ROAD["rise_time"],
) -> StepRoad:
    """The handout's Task 2.2 road: 0 m up to t = 2 s, then 0.15 m.

    Give ``rise_time`` > 0 [s] for a smoothed step whose ydot is finite; use it
    with the one-mass model (Task 2.3), whose damper needs the true ydot.
    """
    return StepRoad(height=height, t_step=t_step, rise_time=rise_time)


# ---------------------------------------------------------------------------
# ISO 8608 random roads
# ---------------------------------------------------------------------------
ISO8608_CLASSES = "ABCDEFGH"
ISO8608_N0 = 0.1  # reference spatial frequency [cycles/m]
ISO8608_WAVINESS = 2.0  # the spectrum falls like n^-2
ISO8608_BAND = (0.011, 2.83)  # spatial frequencies the standard covers [cycles/m]
_POINTS_PER_WAVE = 8  # grid points per shortest wavelength (Hermite error ~ 1e-3 there)


def _road_class(road_class: object) -> int:
    if not (isinstance(road_class, str) and road_class.upper() in ISO8608_CLASSES
            and len(road_class) == 1):
        raise ValueError(f"road_class must be one of the ISO 8608 classes "
                         f"{', '.join(ISO8608_CLASSES)}, got road_class = {road_class!r}")
    return ISO8608_CLASSES.index(road_class.upper())


def iso8608_psd(road_class: str, n):
    """ISO 8608's displacement PSD Gd(n) [m^3] of a road class at spatial frequencies n [cycles/m].

        Gd(n) = Gd(n0) (n / n0)^-2,   Gd(n0) = 16 * 4^k * 1e-6 m^3,   n0 = 0.1 cycles/m

    with k = 0 for class A, 1 for B, ..., 7 for H (each class has 4 times the
    spectrum, twice the roughness, of the one before).
    """
    k = _road_class(road_class)
    given = n
    n = _validate.array("n", n, "spatial frequencies in cycles/m")
    if np.any(n <= 0):
        raise ValueError(f"n must hold spatial frequencies > 0 cycles/m, got n = "
                         f"{_validate.show(given)}")
    return 16 * 4.0**k * 1e-6 * (n / ISO8608_N0) ** -ISO8608_WAVINESS


@dataclass(frozen=True)
class RandomRoad:
    """A random road: a sum of sinusoids in the distance s = speed t along it,

        h(s) = sum_k A_k cos(2 pi n_k s + phi_k),   A_k = sqrt(2 Gd(n_k) dn)

    with n_k the multiples of dn = 1 / (speed * duration) inside ISO8608_BAND and
    random phases phi_k. The profile is periodic: it repeats after ``duration``.
    ``road(t)`` returns y = h(speed t) [m] and ydot = speed h'(speed t) [m/s],
    read from an exact sampling of the sum by cubic Hermite interpolation.
    ``n``, ``amplitudes``, ``phases``: the sinusoids, e.g. for an RMS from a
    frequency response: sum_k |H(speed n_k)|^2 A_k^2 / 2.
    """

    road_class: str
    speed: float
    duration: float
    seed: int
    n: np.ndarray = field(repr=False)
    amplitudes: np.ndarray = field(repr=False)
    phases: np.ndarray = field(repr=False)
    _h: np.ndarray = field(repr=False)  # h and dh/ds on the grid s_j = j ds, j = 0 .. N
    _dh: np.ndarray = field(repr=False)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        return ()  # smooth enough: y and ydot are continuous

    @property
    def has_impulse(self) -> bool:
        return False

    @property
    def length(self) -> float:
        """Length of the road before it repeats [m]."""
        return self.speed * self.duration

    def __call__(self, t: float | np.ndarray) -> tuple:
        ds = self.length / (self._h.size - 1)
        if _is_scalar(t):  # the solver's case: plain floats, read with .item()
            x = (self.speed * _validate.finite("t", t)) % self.length / ds
            i = min(int(x), self._h.size - 2)
            h0, h1 = self._h.item(i), self._h.item(i + 1)
            d0, d1 = self._dh.item(i) * ds, self._dh.item(i + 1) * ds
        else:
            x = (self.speed * _validate.array("t", t, "times in seconds")) % self.length / ds
            i = np.minimum(x.astype(int), self._h.size - 2)
            h0, h1, d0, d1 = self._h[i], self._h[i + 1], self._dh[i] * ds, self._dh[i + 1] * ds
        u = x - i
        # cubic Hermite: matches h and dh/ds at both ends of the grid interval
        y = ((2 * u - 3) * u * u + 1) * h0 + ((u - 2) * u + 1) * u * d0 \
            + (3 - 2 * u) * u * u * h1 + (u - 1) * u * u * d1
        slope = 6 * (u - 1) * u * (h0 - h1) + ((3 * u - 4) * u + 1) * d0 + (3 * u - 2) * u * d1
        return y, self.speed * slope / ds


def iso8608_road(road_class: str = "C", speed: float = _ROAD["speed"],
                 duration: float = _ROAD["duration"], seed: int = 0) -> RandomRoad:
    """A random road of ISO 8608 class A to H, driven at ``speed`` [m/s] for ``duration`` [s].

    The profile has the class's displacement spectrum (see :func:`iso8608_psd`)
    over ISO8608_BAND, by the sum of sinusoids in :class:`RandomRoad`; the same
    ``seed`` gives the same road. y(0) is not 0: start the car at rest on the
    road, e.g. ``static_equilibrium_2mass(..., y=road(0)[0])``.
    """
    k = _road_class(road_class)
    PARAMETERS.check(speed=speed, duration=duration)
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed must be a whole number >= 0, got seed = {seed!r}")
    length = speed * duration
    n_low, n_high = ISO8608_BAND
    dn = 1 / length
    k_n = np.arange(math.ceil(n_low / dn), math.floor(n_high / dn) + 1)
    if k_n.size == 0:
        raise ValueError(f"speed * duration = {length:g} m is too short a road: it must be at "
                         f"least 1 / {n_high:g} m long to hold one of ISO 8608's wavelengths")
    n = k_n * dn
    amplitudes = np.sqrt(2 * iso8608_psd(ISO8608_CLASSES[k], n) * dn)
    phases = np.random.default_rng(seed).uniform(0.0, 2 * math.pi, n.size)
    # Sample the sum exactly on a grid with inverse FFTs: X_k = (N/2) A_k e^(i phi_k).
    N = 2 * math.ceil(_POINTS_PER_WAVE * n_high * length / 2)
    X = np.zeros(N // 2 + 1, dtype=complex)
    X[k_n] = N / 2 * amplitudes * np.exp(1j * phases)
    h = np.fft.irfft(X, N)
    dh = np.fft.irfft(X * 2j * math.pi * np.arange(N // 2 + 1) * dn, N)
    return RandomRoad(road_class=ISO8608_CLASSES[k], speed=float(speed),
                      duration=float(duration), seed=int(seed), n=n, amplitudes=amplitudes,
                      phases=phases, _h=np.append(h, h[0]), _dh=np.append(dh, dh[0]))
