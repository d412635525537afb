"""Road profiles for the quarter-car models.

A road is a callable ``road(t) -> (y, ydot)``: the height of the road under the
tyre [m] and its rate of change [m/s] at time t [s]. Both accept a number or an
array of times. A road also lists its ``breakpoints``, the times where it is not
smooth, to pass to ``ode45(..., breakpoints=road.breakpoints)``.

The handout's two roads
    * ``sine_road()``: y = 0.1 sin(pi t), the one-mass model's road (Task 2.1);
    * ``step_road()``: y jumps from 0 to 0.15 m just after t = 2 s, the two-mass
      model's road (Task 2.2).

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
from dataclasses import dataclass

import numpy as np

from vdlab import _validate
from vdlab.parameters import Parameter, ParameterTable

__all__ = ["PARAMETERS", "SineRoad", "StepRoad", "sine_road", "step_road"]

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
