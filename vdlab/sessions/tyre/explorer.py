"""The tyre explorer (Session 3): speeds and distance, slip and fx, the Magic Formula.

Braking (T < 0) offers the three brakes of notebook 03: the handout's constant
torque, a friction brake (a pad that locks the wheel) and ABS, the last two
solved by vdlab's brake_to_stop.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable

import numpy as np

from vdlab.explore.engine import ExplorerBox, check_function, explorer, nice_limit, who_runs, whose
from vdlab.explore.solve import integrate
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.ode.solver import event
from vdlab.sessions.tyre import tyre as physics
from vdlab.sessions.tyre import wheel
from vdlab.sessions.tyre.braking import ABS, brake_to_stop

__all__ = ["tyre", "tyre_model"]

P = physics.BRAKING
SLIP_SHOWN = 3.0  # near a stop the slip grows like 1/Vx: the time plot clips it here
_STOPPED = event(lambda t, z: z[1], terminal=True, direction=-1)
_E = P["E"].default  # the explorer has no E slider: the handout's fx, as tyre_forces_eom's default


SLIP = Choice("slip", "slip", (("ratio", "ratio"), ("percent", "percent")), "ratio")
BRAKE = Choice("brake", "brake", (("torque", "torque"), ("friction", "friction"), ("ABS", "abs")),
               "torque")
# what each brake is called in the summary line
BRAKE_NAMES = {"torque": "Constant torque (the handout's brake)", "friction": "Friction brake",
               "abs": "ABS"}


def _pad_or_abs(v: dict, brake: str, slip: str, times: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, bool, float | None]:
    """t, Z, stopped, t_lock of vdlab's brake_to_stop, on the explorer's times up to the stop."""
    run = brake_to_stop(**{k: v[k] for k in ("T", "V0", "m", "J", "R", "B", "C", "D")},
                        brake=brake, slip=slip)
    t = np.append(times[times < run.t_stop], run.t_stop) if run.t_stop <= times[-1] else times
    # the run's own points are dense where it changes fast (its solver's steps, refined)
    Z = np.column_stack([np.interp(t, run.t, run.Z[:, k]) for k in range(3)])
    # a wheel that "locks" in the last instant of a stop just stops with the car
    locked = run.t_lock is not None and run.t_lock < min(run.t_stop - 1e-3, times[-1])
    return t, Z, run.t_stop <= times[-1], run.t_lock if locked else None


def _first_crossing(t: np.ndarray, y: np.ndarray, noise: float) -> float | None:
    """When y first goes below -noise, interpolated to its zero; None if never."""
    below = np.flatnonzero(y < -noise)
    if not below.size:
        return None
    k = below[0]
    return float(t[0]) if k == 0 else float(np.interp(0.0, [-y[k - 1], -y[k]], [t[k - 1], t[k]]))


def run_length(values: dict) -> float:
    """[s] The default run: long enough for the slowest stop of the brakes near ``values``.

    Whatever the tyre does, m R Vxdot + J omegadot is the brake torque, so a stop lowers
    P = V0 (m R + J / R) to 0 at the rate |T| while the wheel turns and at R |fx(sx = 1)|
    while it is locked: the pad stops within P / min(|T|, R |fx(1)|) in either reading of
    the slip (and the handout's torque, car and wheel stopping together, at P / |T|).
    A quarter more shows a pad pressed a little below its lock limit too, where it rolls
    to the stop. Driving, or a tyre without grip: the table's t_end.
    """
    table = P["t_end"]
    m, J, R, B, C, D, T, V0 = (values[k] for k in ("m", "J", "R", "B", "C", "D", "T", "V0"))
    locked = min(abs(wheel.tyre_force(1.0, B, C, D, _E, wheel.slip_scale(slip)))
                 for slip in SLIP.values)
    slowest_rate = min(abs(T), R * locked)
    if not (T < 0 and V0 > 0 and slowest_rate > 0):
        return table.default
    slowest = V0 * (m * R + J / R) / slowest_rate
    step = table.slider[2]
    return float(min(max(math.ceil(1.25 * slowest / step) * step, table.default),
                     table.slider[1]))


def _takes_slip(eom: Callable) -> bool:
    try:
        return "slip" in inspect.signature(eom).parameters
    except ValueError:
        return False


def _magic_formula_panel(ax) -> Callable[[dict, bool], None]:
    """fx(sx) over a slip range that follows B and C, so the peak is always in view."""
    (curve,) = ax.plot([], [], color="C0", animated=True)
    (run,) = ax.plot([], [], color="C0", lw=4, alpha=0.35, animated=True)
    (now,) = ax.plot([], [], "o", color="C3", animated=True)
    (peaks,) = ax.plot([], [], "o", color="C0", ms=4, animated=True)
    ax.set_xlabel("slip ratio sx (-)")
    ax.set_ylabel("fx (kN)")
    ax.grid(True)

    def update(r: dict, _autoscale: bool) -> None:
        B, C, D, slip = r["B"], r["C"], r["D"], r["slip"]
        peak = physics.peak_slip(B, C, slip=slip)
        if math.isinf(peak):  # C <= 1: no peak, the force keeps rising; show where it bends
            peak = 3.0 / (B * wheel.slip_scale(slip))
        # the range moves in steps (1, 2, 2.5, 5 x 10^k), so a drag redraws the axes rarely
        s_max, f_max = nice_limit(1.6 * peak), nice_limit(1.15 * max(D, 1.0) / 1000)
        if ax.get_xlim() != (-s_max, s_max) or ax.get_ylim() != (-f_max, f_max):
            ax.set_xlim(-s_max, s_max)
            ax.set_ylim(-f_max, f_max)
        s = np.linspace(-s_max, s_max, 301)
        curve.set_data(s, physics.magic_formula(s, B, C, D, slip=slip) / 1000)
        seen = np.clip(r["sx"], -s_max, s_max)
        lo, hi = float(seen.min()), float(seen.max())
        band = np.linspace(lo, hi, 60)
        run.set_data(band, physics.magic_formula(band, B, C, D, slip=slip) / 1000)
        now.set_data([seen[-1]], [r["fx"][-1]])
        if C > 1 and peak < s_max:
            peaks.set_data([-peak, peak], [D / 1000, -D / 1000])
        else:
            peaks.set_data([], [])
    return update


def tyre_model(eom: Callable | None = None) -> Model:
    """The wheel as a Model: braking (T < 0) until the car stops, else driving."""
    if eom is not None:
        eom = check_function(eom, "eom", "tyre_forces_eom(t, z, m, J, R, B, C, D, T)", 9)

    takes_slip = eom is None or _takes_slip(eom)
    runs = "vdlab's model" if eom is None else whose(eom, "tyre_forces_eom")

    def solve(v: dict) -> dict:
        m, J, R, B, C, D, T = (v[k] for k in ("m", "J", "R", "B", "C", "D", "T"))
        slip = v["slip"] if takes_slip else "ratio"
        scale = wheel.slip_scale_for_solve(slip, B)  # refuses a tyre too stiff to resolve
        braking = T < 0 and v["V0"] > 0
        times = np.linspace(0.0, v["t_end"], 401)
        z0, stop = [0.0, v["V0"], v["V0"] / R], _STOPPED if braking else None
        brake = v.get("brake", BRAKE.default) if braking else "torque"
        t_lock = None
        if brake != "torque":  # the pad or ABS: vdlab's model, whoever's eom is given
            t, Z, stopped, t_lock = _pad_or_abs(v, brake, slip, times)
        else:
            if eom is None:  # vdlab's own equations, parameters checked by the sliders
                fast = wheel.wheel_rhs(m, J, R, B, C, D, _E, scale, lambda _Vx, _omega, _fx: T)
                # Rolling, the slip relaxes with time constant J Vx / (R^2 dfx/dsx), which
                # is tiny at large B and small J and vanishes as Vx -> 0 at a stop: stiff,
                # so LSODA from the start. From rest the slip is 0/0 and chatters for the
                # first microseconds: ode45 steps across that within atol, where LSODA,
                # starting in its non-stiff mode, can take thousands of steps; vdlab.solve
                # hands over to LSODA itself if what follows is stiff.
                sol = integrate(fast, times, z0, events=stop, stiff=v["V0"] > 0)
            else:
                extra = {"slip": slip} if takes_slip else {}
                # the same stiff treatment as vdlab's: ode45 would draw its chatter as fx
                sol = integrate(lambda t, z: eom(t, z, m, J, R, B, C, D, T, **extra), times,
                                z0, events=stop, stiff=v["V0"] > 0)
            t, Z, stopped = sol.t, sol.Z, braking and sol.status == 1
        sx = physics.slip_ratio(Z[:, 1], Z[:, 2], R)
        fx = physics.magic_formula(sx, B, C, D, slip=slip) / 1000
        return {"t": t, "x": Z[:, 0], "Vx": Z[:, 1], "wR": Z[:, 2] * R, "sx": sx, "fx": fx,
                "sx_shown": np.clip(sx, -SLIP_SHOWN, SLIP_SHOWN), "B": B, "C": C, "D": D,
                "stopped": stopped, "braking": braking, "slip": slip, "brake": brake,
                "t_lock": t_lock}

    def summary(v: dict, r: dict) -> str:
        t, x, Vx = r["t"][-1], r["x"][-1], r["Vx"][-1]
        if not r["braking"]:
            return (f"<b>Driving:</b> after {t:.1f} s, x = <b>{x:.1f} m</b>, "
                    f"Vx = <b>{Vx:.2f} m/s</b>, ω = {r['wR'][-1] / v['R']:.0f} rad/s")
        name = BRAKE_NAMES[r["brake"]]
        if r["stopped"]:
            text = f"<b>{name}:</b> stops after <b>{t:.2f} s</b> and <b>{x:.1f} m</b>"
        else:
            longer = max(run_length(v), 2 * v["t_end"])
            text = (f"<b>{name}:</b> still moving at {t:g} s (Vx = {Vx:.2f} m/s, x = {x:.1f} "
                    f"m): a longer run shows the stop, e.g. vdlab.explore.tyre(t_end={longer:g})")
        rim_noise = 1e-3  # [m/s] a rim speed this close to 0 at the stop is not turning back
        t_back = (_first_crossing(r["t"], r["wR"], rim_noise) if r["brake"] == "torque"
                  else None)
        if t_back is not None:
            text += f"; the wheel turns backwards from {t_back:.2f} s: a motor, not a brake"
        if r["brake"] == "abs" and r["slip"] == "ratio":
            text += "; with the slip as a ratio ABS aims at sx = 1: it brakes like the pad"
        elif r["brake"] == "abs" and r["t_lock"] is not None:
            text += (f"; below {ABS['abs_speed'].to_display(ABS['abs_speed'].default):g} km/h "
                     "ABS hands over to the pad")
        if r["t_lock"] is not None:
            text += f"; the wheel locks at {r['t_lock']:.2f} s and skids"
        if r["brake"] != "torque" and eom is not None:
            text += (f" (the pad and ABS are vdlab's brake_to_stop; {runs}, which applies a "
                     "constant torque, runs for the torque brake)")
        return text

    def disabled(v: dict) -> dict[str, str]:
        off = {} if takes_slip else {"slip": f"{runs} has no slip= argument"}
        if not (v["T"] < 0 and v["V0"] > 0):
            off["brake"] = "T ≥ 0 drives the wheel: the brakes apply when T < 0"
        return off

    return Model(
        "tyre", "Tyre explorer — Session 3", P, ("T", "V0", "B", "C", "D"), solve,
        panels=(
            Panel("speed (m/s)", (Line("Vx", label="Vx", style={"color": "C0"}),
                                  Line("wR", label="ωR", style={"color": "C1", "ls": "--"})),
                  ylim=(-10, 60), legend="upper right",
                  twin=Panel("x (m), dotted", (Line("x", style={"color": "0.4", "ls": ":"}),),
                             ylim=(0, 200))),
            Panel("slip (-), fx (kN)",
                  (Line("fx", label="fx (kN)", style={"color": "C3"}),
                   Line("sx_shown", label=f"slip sx (clipped at ±{SLIP_SHOWN:g})",
                        style={"color": "C2"})),
                  ylim=(-4, 4), symmetric=True, legend="upper right"),
            Panel("fx (kN)", custom=_magic_formula_panel),
        ),
        choices=(SLIP, BRAKE), disabled=disabled, study=("Vx", "wR"), summary=summary,
        what=who_runs(eom))


def tyre(eom: Callable | None = None, *, scale: float = 1.0, t_end: float | None = None,
         **values: float) -> ExplorerBox:
    """Explore the wheel (Session 3): speeds and distance, slip and fx, the Magic Formula.

    T < 0 brakes from V0 until the car stops (t_stop and x_stop shown live) with
    the brake chosen: the handout's constant torque, a friction brake (a pad: it
    locks the wheel instead of turning it backwards) or ABS (vdlab's
    brake_to_stop); T >= 0 drives for t_end seconds. The slip toggle feeds the
    Magic Formula the slip ratio (the handout) or the slip in percent. ``eom``: your
    ``tyre_forces_eom(t, z, m, J, R, B, C, D, T)``. ``values`` start the sliders
    or set m, J, R, in SI units as in ``vdlab.sessions.tyre.tyre.BRAKING`` (V0 in m/s).
    ``t_end`` by default is long enough for every brake's stop at the starting values
    (run_length), the pad's near its lock limit too.
    """
    if eom is not None and values.get("slip") == "percent" and not _takes_slip(eom):
        # (its toggle would show "percent" while the function computes with the ratio)
        raise ValueError(
            "slip='percent' needs a tyre_forces_eom with a slip= input: yours has none, so it "
            "computes with the slip ratio. Start with slip='ratio' (the handout's), or add "
            "`slip='ratio'` to your function's inputs and feed the Magic Formula 100*sx when "
            "slip == 'percent'.")
    if t_end is None:
        start = {**P.defaults(), **{k: v for k, v in values.items() if k in P}}
        t_end = run_length({k: P[k].check(start[k]) for k in P})
    return explorer(tyre_model(eom), scale=scale, t_end=t_end, **values)
