"""Session 3, Task 3.2 and beyond: braking to a stop with three kinds of brake.

The wheel and the tyre are those of :mod:`vdlab.sessions.tyre.tyre` (state z = [x, Vx, omega],
m Vxdot = fx, J omegadot = T_brake - R fx, fx from the Magic Formula). What
differs is what the brake torque T_brake does:

``"torque"`` (the handout)
    a constant torque T, whichever way the wheel turns. With the handout's tyre
    T = -300 N*m is more than the tyre can hold (about 240 N*m at full lock),
    so the wheel turns backwards during the stop; car and wheel still stop
    together, at 700/81 s, because m R Vx + J omega falls at exactly |T|.
``"friction"``
    a brake pad: -|T| while the wheel turns forwards, and a locked wheel when
    omega reaches 0 (the brake then holds whatever torque the tyre puts on
    it, up to |T|). A locked wheel skids at sx = 1 with a constant force.
``"abs"``
    a slip controller that lowers the brake torque to hold the slip at a
    target, by default the Magic Formula's peak, where the tyre gives D.

No brake can stop the car faster than the tyre allows: |fx| <= D, so the
distance is at least V0^2 / (2 D / m).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vdlab import _validate
from vdlab.ode.solver import ODEResult, event, solve
from vdlab.parameters import Parameter, ParameterTable
from vdlab.sessions.tyre import wheel

# The wheel's equations and table live in wheel.py, shared by tyre.py and braking.py.
from vdlab.sessions.tyre.wheel import BRAKING, peak_slip

_BRAKE = BRAKING.defaults()

__all__ = ["ABS", "BrakingResult", "abs_torque", "brake_to_stop", "wheel_locks"]

# ABS (brake="abs"): the slip controller's settings. The default target slip is the
# tyre's own peak slip, in percent: this student's tyre's (vdlab.variants), its handout
# value the handout's tyre's.
ABS = ParameterTable(
    "ABS slip controller (beyond the handout)",
    Parameter("abs_slip", peak_slip(_BRAKE["B"], _BRAKE["C"], slip="percent"), "-",
              "target slip ratio sx* (default: the tyre's peak slip, at most 1)",
              minimum=0.01, maximum=1.0, slider=(0.01, 1.0, 0.01), symbol=r"s_x^*",
              handout=peak_slip(BRAKING["B"].handout, BRAKING["C"].handout, slip="percent")),
    Parameter("abs_tau", 0.02, "s", "time in which the controller shrinks a slip error by 1/e",
              minimum=0.001, maximum=1.0, slider=(0.005, 0.2, 0.005), symbol=r"\tau"),
    Parameter("abs_speed", 5 / 3.6, "m/s", "speed below which ABS hands over to the plain brake",
              minimum=0.0, maximum=10.0, slider=(0.0, 20 / 3.6, 1 / 3.6),
              symbol=r"V_\mathrm{ABS}", display="km/h"),
)
_ABS = ABS.defaults()
_BRAKES = ("torque", "friction", "abs")
_LOCKED_POINTS = 41  # output points along a locked wheel's (exact) skid


@dataclass(frozen=True)
class BrakingResult:
    """The answer of Task 3.2 and the trajectory up to the stop.

    t_stop [s], x_stop [m]: when and where the car stops (Vx = 0).
    omega_stop [rad/s]: the wheel speed at that moment.
    t, Z: the solution up to and including the stop; Z[:, 1] is Vx.
    t_lock [s]: when the wheel locked (brake="friction" or "abs"), None if never.
    torque [N*m]: the brake torque on the wheel at each time in t.
    solution: the last ode45 result. method: how the stop was reached.
    """

    t_stop: float
    x_stop: float
    omega_stop: float
    t: np.ndarray
    Z: np.ndarray
    solution: ODEResult
    method: str
    t_lock: float | None = None
    brake: str = "torque"
    slip: str = "ratio"
    torque: np.ndarray | None = None

    def __iter__(self):
        yield self.t
        yield self.Z


def _fired(t_events, t_final: float) -> int | None:
    """Which terminal event ended a solve at t_final (None: none did)."""
    for k, te in enumerate(t_events):
        if len(te) and te[-1] == t_final:
            return k
    return None


def _run(rhs, t0: float, z0, window: float, events: list, options: dict,
         wheel_rate: Callable):
    """Integrate from (t0, z0) until a terminal event fires, in windows that double.

    Returns t, Z (from t0, with the last point last), the last solution and the
    index of the event that fired: None if the car still moves at the longest
    stop t_end allows, -1 if the solver's step size collapsed. ``solve`` runs LSODA from
    the start: a braking wheel is stiff (its slip relaxes in J Vx / (R^2 dfx/dsx)), and
    ode45 at its default tolerance rings there; at |T| = 600 N m, V0 = 34 m/s it stopped
    the car 0.7 % early, where LSODA is within 1e-7 (and faster).
    A restart (t0 > 0) begins with a step of 1 / wheel_rate(z0), inside ode45's
    stability limit: the automatic first step can be far too long for a wheel
    that is already stiff, and a step that long rings (omega dips below 0).
    """
    longest = BRAKING["t_end"].maximum
    t_start, z_start = float(t0), np.asarray(z0, dtype=float)
    t_parts, Z_parts = [np.array([t_start])], [z_start[None, :]]
    fired = None
    while fired is None and t_start < longest:
        t_bound = min(t_start + window, longest)
        first = {} if t_start == 0 or "first_step" in options else {
            "first_step": min(1 / wheel_rate(z_start), t_bound - t_start)}
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            sol = solve(rhs, [t_start, t_bound], z_start, events=events, stiff=True, **options,
                        **first)
        t_parts.append(sol.t[1:])
        Z_parts.append(sol.Z[1:])
        t_start, z_start = float(sol.t[-1]), sol.Z[-1]
        if sol.status == -1:  # the caller decides: finish near rest, or explain
            fired = -1
            break
        for warning in caught:
            warnings.warn_explicit(warning.message, warning.category, warning.filename,
                                   warning.lineno)
        fired = _fired(sol.t_events, sol.t[-1]) if sol.status == 1 else None
        window *= 2
    return np.concatenate(t_parts), np.concatenate(Z_parts), sol, fired


def _rest_together(t, Z, m: float, J: float, R: float, T: float):
    """The last point of a stop in which car and wheel come to rest together.

    The brake lowers m R Vx + J omega at exactly the rate |T| until both are 0,
    so from a state close to rest the stop comes P / |T| later, the car
    covering about Vx P / (2 |T|) meanwhile.
    """
    dt = (m * R * Z[-1, 1] + J * Z[-1, 2]) / abs(T)
    return np.array([t[-1] + dt]), np.array([[Z[-1, 0] + 0.5 * Z[-1, 1] * dt, 0.0, 0.0]])


def _check_stop(T, V0, m, J, R, B, C, D, E, scale: float, brake: str, atol) -> None:
    """Refuse, before solving, a stop that cannot be computed or would take too long.

    Two lower bounds on the stop time hold for every brake: the brake lowers
    m R Vx + J omega at most at the rate |T|, and the tyre decelerates the car
    at most at F / m, F its largest force: D, or |fx(sx = 1)| if a brake that
    cannot turn the wheel backwards (sx <= 1) never reaches the peak.
    """
    smallest = 1000 * float(np.max(atol))
    if V0 < smallest:
        raise ValueError(
            f"V0 must be at least {smallest:g} m/s (1000 times the solver's atol) to be "
            f"resolved, got V0 = {V0!r}: smaller speeds drown in the tolerance. Give a smaller "
            "atol for slower starts."
        )
    longest = BRAKING["t_end"].maximum
    by_brake = V0 * (m * R + J / R) / abs(T)
    if by_brake > longest:
        raise ValueError(
            f"T = {T!r} N*m is too weak to stop the car from V0 = {V0:g} m/s within {longest:g} s: "
            f"a brake lowers m R Vx + J omega by at most |T| per second, so the stop takes at "
            f"least {by_brake:.3g} s"
        )
    reach = 1.0 if brake != "torque" else math.inf
    locked = abs(wheel.tyre_force(1.0, B, C, D, E, scale))  # the force at sx = 1
    grip = D if peak_slip(B, C, E) / scale <= reach else locked
    by_grip = math.inf if grip == 0 else m * V0 / grip
    if by_grip > longest:
        raise ValueError(
            f"the tyre (B = {B!r}, C = {C!r}, D = {D!r} N) is too weak to stop the car "
            f"(m = {m!r} kg) from V0 = {V0:g} m/s within {longest:g} s: its force is at most "
            f"{grip:.3g} N, a deceleration of {grip / m:.3g} m/s^2, so the stop takes at least "
            f"{by_grip:.3g} s"
        )


def _abs_law(T, m, J, R, target: float, tau: float) -> Callable:
    """The ABS control law: the brake torque that makes the slip error die out like e^(-t/tau).

    With e = Vx - omega R - sx* Vx (the slip velocity's error) the equations give
        de/dt = (R/J) Tb + fx ((1 - sx*)/m + R^2/J)
    for a brake torque -Tb (Tb >= 0), so Tb = (J/R)(-e/tau - k fx) gives de/dt = -e/tau,
    limited to 0 <= Tb <= |T|. The controller needs fx: a real ABS infers it from the
    wheel's deceleration, and cycles its valves at 5 to 15 Hz around the same target.
    """
    k = (1 - target) / m + R**2 / J
    Tmax = -T

    def torque(Vx, omega, fx):
        e = (Vx - omega * R) - target * Vx
        return -min(max((J / R) * (-e / tau - k * fx), 0.0), Tmax)

    return torque


def brake_to_stop(
    T: float = _BRAKE["T"],
    V0: float = _BRAKE["V0"],
    m: float = _BRAKE["m"],
    J: float = _BRAKE["J"],
    R: float = _BRAKE["R"],
    B: float = _BRAKE["B"],
    C: float = _BRAKE["C"],
    D: float = _BRAKE["D"],
    *,
    brake: str = "torque",
    slip: str = "ratio",
    E: float = _BRAKE["E"],
    abs_slip: float | None = None,
    abs_tau: float = _ABS["abs_tau"],
    abs_speed: float = _ABS["abs_speed"],
    accurate: bool = False,
    **solver_options,
) -> BrakingResult:
    """Task 3.2: brake from V0 [m/s] with a brake of torque T < 0 [N*m] until Vx = 0.

    The wheel starts rolling (omega0 = V0 / R). ``brake`` says what T means:

    ``"torque"`` (the handout)
        a constant torque T on the wheel, whichever way it turns; a hard brake
        turns it backwards.
    ``"friction"``
        a brake pad: torque T while the wheel turns forwards. When omega reaches
        0 the wheel locks and stays locked while the tyre's torque |fx R| <= |T|
        (it does: a locked wheel has sx = 1, so fx is constant), and the car
        skids to rest at the constant deceleration |fx(sx = 1)| / m. ``t_lock``
        says when it locked.
    ``"abs"``
        a slip controller sets the brake torque, at most |T|, so that the slip
        error dies out like exp(-t / abs_tau), holding the slip at ``abs_slip``
        (default: the tyre's peak slip, at most 1; see :func:`peak_slip` and
        :func:`_abs_law`). Below ``abs_speed`` it hands over to the plain brake,
        as real ABS does at walking pace. A target of 1 is a locked wheel: the
        brake then works as "friction". Settings and ranges: the ``ABS`` table.

    ``slip`` and ``E``: as in :func:`magic_formula`. The stop is located by a
    terminal event on Vx = 0 (and a lock by one on omega = 0), so ``t_stop`` is
    accurate to the solver's tolerance. ``accurate=True`` uses rtol = 1e-10,
    atol = 1e-12; ode45's options rtol, atol, max_step, first_step and refine can also be
    given, in MATLAB's spelling too (RelTol=1e-8), rtol and atol not with accurate=True.
    The result's ``torque`` is the brake torque at each output time.

    Near the stop the slip ratio becomes singular and the equations stiff;
    ``vdlab.solve`` then finishes with LSODA, an implicit solver.
    """
    T = _validate.finite("T", T)
    if not T < 0:
        raise ValueError(
            f"T must be a brake torque < 0 N*m, got T = {T!r}. (The handout's text says "
            "T = 300 N*m for braking, but its code uses -300: with +300 the car never stops.)"
        )
    _validate.positive("V0", V0, "m/s")
    wheel.check_parameters(T=T, V0=V0, m=m, J=J, R=R, B=B, C=C, D=D, E=E)
    scale = wheel.slip_scale_for_solve(slip, B)
    if brake not in _BRAKES:
        raise ValueError(f"brake must be one of {_BRAKES}, got brake = {brake!r}")
    ABS.check(abs_tau=abs_tau, abs_speed=abs_speed)
    if brake != "abs" and (abs_slip is not None or abs_tau != _ABS["abs_tau"]
                           or abs_speed != _ABS["abs_speed"]):
        raise ValueError(f"abs_slip, abs_tau and abs_speed set the ABS controller: give "
                         f"brake='abs' with them (got brake = {brake!r})")
    options = wheel.solver_options(accurate, solver_options, "brake_to_stop")
    _check_stop(T, V0, m, J, R, B, C, D, E, scale, brake, options.get("atol", 1e-6))

    def constant(Vx, omega, fx):
        return T

    law = constant
    how = []
    if brake == "abs":
        target = (min(peak_slip(B, C, E, slip=slip), 1.0) if abs_slip is None
                  else ABS.check(abs_slip=abs_slip)["abs_slip"])
        if target < 1 and V0 > abs_speed:
            law = _abs_law(T, m, J, R, target, abs_tau)
            how.append(f"ABS held sx = {target:.4g} down to {abs_speed:g} m/s")
    stop = event(lambda t, z: z[1], terminal=True, direction=-1)
    lock = event(lambda t, z: z[2], terminal=True, direction=-1)
    slow = event(lambda t, z: z[1] - abs_speed, terminal=True, direction=-1)
    events = [stop] if brake == "torque" else [stop, lock] if law is constant else [
        stop, lock, slow]
    fx_locked = wheel.tyre_force(1.0, B, C, D, E, scale)  # omega = 0 < Vx: sx = 1
    # The wheel's fastest rate [1/s]: the Magic Formula's steepest slope, D B C (1 + |E|)
    # per unit of s, over the speed that divides the slip, times 1/m + R^2/J.
    slope = D * B * scale * C * (1 + abs(E))

    def rate(z):
        return slope * (1 / m + R**2 / J) / max(abs(z[1]), abs(z[2]) * R, 1e-300)

    # While the tyre can balance the brake, m R Vx + J omega reaches zero exactly
    # when the car stops, at P0 / |T|. Harder brakes spin the wheel backwards
    # and the car stops later, so the window is extended until the stop is found.
    window = V0 * (m * R + J / R) / abs(T) + 1.0
    t, Z = np.array([0.0]), np.array([[0.0, V0, V0 / R]])
    torque = [np.array([law(V0, V0 / R, 0.0)])]
    solvers, t_lock = [], None
    while True:
        rhs = wheel.wheel_rhs(m, J, R, B, C, D, E, scale, law)
        t_new, Z_new, sol, fired = _run(rhs, t[-1], Z[-1], window, events, options, rate)
        t, Z = np.concatenate([t, t_new[1:]]), np.concatenate([Z, Z_new[1:]])
        torque.append([law(Vx, w, wheel.tyre_force(wheel.slip_scalar(Vx, w, R), B, C, D, E, scale))
                       for Vx, w in Z_new[1:, 1:]])
        solvers.append(sol.method)
        if fired == 2:  # below abs_speed the ABS hands over to the plain brake
            law, events = constant, [stop, lock]
            continue
        break
    if fired is None:
        raise ValueError(
            f"the car is still moving at Vx = {Z[-1, 1]:.3g} m/s after {t[-1]:g} s, the longest "
            f"stop t_end's range allows: with T = {T!r} N*m, B = {B!r}, C = {C!r}, D = {D!r} N "
            f"and E = {E!r} the brake or the tyre is too weak to stop m = {m!r} kg"
        )
    near_rest = max(Z[-1, 1], abs(Z[-1, 2]) * R) <= 1e-3 * V0 and Z[-1, 2] >= 0
    if fired == -1 and not near_rest:
        raise RuntimeError(sol.message)
    if fired != 0:  # the wheel reached omega = 0, or the step size collapsed near rest
        t_lock, t_end, Z_end, torque_end, note = _end_of_stop(t, Z, fired, m, J, R, T,
                                                              fx_locked)
        torque[-1][-1] = torque_end[0]
        t, Z = np.concatenate([t, t_end]), np.concatenate([Z, Z_end])
        torque.append(torque_end[1:])
        how.append(note)
    else:  # the event on Vx = 0 put Vx there to the root finder's precision (about 1e-15)
        Z[-1, 1] = 0.0  # the stop itself, so that the data say so (handout_stop looks for it)
    events_on = "Vx = 0" if brake == "torque" else "Vx = 0 and omega = 0"
    method = "; ".join([f"{' then '.join(dict.fromkeys(solvers))}, events on {events_on}",
                        *how])
    return BrakingResult(
        t_stop=float(t[-1]), x_stop=float(Z[-1, 0]), omega_stop=float(Z[-1, 2]),
        t=t, Z=Z, solution=sol, method=method, t_lock=t_lock, brake=brake, slip=slip,
        torque=np.concatenate(torque),
    )


def _end_of_stop(t, Z, fired: int, m, J, R, T, fx_locked: float):
    """How a stop ends once omega reached 0 (fired = 1) or the solver gave up near rest (-1).

    Returns t_lock, the times and states that finish the stop, the brake torque
    at the last solved point and at each of those, and a note for the method.
    """
    if fired == 1:
        Z[-1, 2] = 0.0  # the event put omega at 0 to the root finder's precision
    if fired == 1 and R * abs(fx_locked) <= abs(T):
        t_lock = float(t[-1])
        t_end, Z_end = _skid(t_lock, Z[-1], -fx_locked / m)
        # a locked wheel's brake holds exactly the tyre's torque, |R fx(1)| <= |T|
        held = np.full(t_end.size + 1, R * fx_locked)
        return t_lock, t_end, Z_end, held, (
            "the wheel locked and the car skidded to rest at |fx(sx=1)|/m")
    # Either the tyre would turn a locked wheel forwards again, so omega can reach 0
    # only as car and wheel come to rest together, or the step size collapsed within
    # 0.1 % of V0 of that rest: what is left is finished by the momentum invariant.
    t_end, Z_end = _rest_together(t, Z, m, J, R, T)
    note = " (the last 0.1 % of V0 by the momentum invariant)" if fired == -1 else ""
    return None, t_end, Z_end, np.full(2, T), "car and wheel came to rest together" + note


def _skid(t_lock: float, z_lock, a: float) -> tuple[np.ndarray, np.ndarray]:
    """A locked wheel's skid at the constant deceleration a > 0 [m/s^2], exactly.

        Vx = V - a s,   x = x_lock + V s - a s^2 / 2,   omega = 0,   s = t - t_lock
    """
    x_lock, V = z_lock[0], z_lock[1]
    s = np.linspace(0.0, V / a, _LOCKED_POINTS)[1:]
    Vx = V - a * s
    Vx[-1] = 0.0  # the stop itself, free of rounding
    x = x_lock + V * s - 0.5 * a * s**2
    x[-1] = x_lock + V**2 / (2 * a)
    return t_lock + s, np.column_stack([x, Vx, np.zeros_like(s)])



def abs_torque(sx: float, T: float, s_on: float, s_off: float) -> float:
    """The brake torque [N*m] of a slip-threshold ABS (the notebook's Extension B): all of
    T (< 0) while the slip sx is at most s_on, none from s_off on, and in between a share
    falling in proportion, so that the torque never jumps (a jump makes ode45 chatter)."""
    if sx <= s_on:
        return T
    if sx >= s_off:
        return 0.0
    return T * (s_off - sx) / (s_off - s_on)


def wheel_locks(t: float, z) -> tuple[float, int, int]:
    """The friction pad's lock as an ode45 event (the notebook's Extension A): the wheel
    speed omega = z[2] falling through 0, in MATLAB's (value, isterminal, direction); the
    solve stops there, for the pad then holds the wheel."""
    return float(z[2]), 1, -1
