"""The tyre explorer (Session 3): speeds and distance, slip and fx, the Magic Formula."""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable

import numpy as np

from vdlab import tyre as physics
from vdlab import wheel
from vdlab.explore.engine import ExplorerBox, check_function, explorer, nice_limit, who_runs
from vdlab.explore.solve import integrate
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.solver import event

__all__ = ["tyre", "tyre_model"]

P = physics.BRAKING
SLIP_SHOWN = 3.0  # near a stop the slip grows like 1/Vx: the time plot clips it here
_STOPPED = event(lambda t, z: z[1], terminal=True, direction=-1)
_E = P["E"].default  # the explorer has no E slider: the handout's fx, as tyre_forces_eom's default


SLIP = Choice("slip", "slip", (("ratio", "ratio"), ("percent", "percent")), "ratio")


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

    def solve(v: dict) -> dict:
        m, J, R, B, C, D, T = (v[k] for k in ("m", "J", "R", "B", "C", "D", "T"))
        slip = v["slip"] if takes_slip else "ratio"
        scale = wheel.slip_scale_for_solve(slip, B)  # refuses a tyre too stiff to resolve
        braking = T < 0 and v["V0"] > 0
        times = np.linspace(0.0, v["t_end"], 401)
        z0, stop = [0.0, v["V0"], v["V0"] / R], _STOPPED if braking else None
        if eom is None:  # vdlab's own equations, parameters checked by the sliders
            fast = wheel.wheel_rhs(m, J, R, B, C, D, _E, scale, lambda _Vx, _omega, _fx: T)
            # Rolling, the slip relaxes with time constant J Vx / (R^2 dfx/dsx), which is
            # tiny at large B and small J and vanishes as Vx -> 0 at a stop: stiff, so
            # LSODA from the start. From rest the slip is 0/0 and chatters for the first
            # microseconds: ode45 steps across that within atol, where LSODA, starting
            # in its non-stiff mode, can take thousands of steps; vdlab.solve hands
            # over to LSODA itself if what follows is stiff.
            sol = integrate(fast, times, z0, events=stop, stiff=v["V0"] > 0)
        else:
            extra = {"slip": slip} if takes_slip else {}
            # the same stiff treatment as vdlab's: ode45 would draw its chatter as fx
            sol = integrate(lambda t, z: eom(t, z, m, J, R, B, C, D, T, **extra), times, z0,
                            events=stop, stiff=v["V0"] > 0)
        t, Z = sol.t, sol.Z
        sx = physics.slip_ratio(Z[:, 1], Z[:, 2], R)
        fx = physics.magic_formula(sx, B, C, D, slip=slip) / 1000
        return {"t": t, "x": Z[:, 0], "Vx": Z[:, 1], "wR": Z[:, 2] * R, "sx": sx, "fx": fx,
                "sx_shown": np.clip(sx, -SLIP_SHOWN, SLIP_SHOWN), "B": B, "C": C, "D": D,
                "stopped": braking and sol.status == 1, "braking": braking, "slip": slip}

    def summary(v: dict, r: dict) -> str:
        t, x, Vx = r["t"][-1], r["x"][-1], r["Vx"][-1]
        if r["stopped"]:
            return f"<b>Braking:</b> stops after <b>{t:.2f} s</b> and <b>{x:.1f} m</b>"
        if r["braking"]:
            return (f"<b>Braking:</b> still moving at {t:g} s (Vx = {Vx:.2f} m/s, "
                    f"x = {x:.1f} m)")
        return (f"<b>Driving:</b> after {t:.1f} s, x = <b>{x:.1f} m</b>, Vx = <b>{Vx:.2f} m/s</b>, "
                f"ω = {r['wR'][-1] / v['R']:.0f} rad/s")

    def disabled(_v: dict) -> dict[str, str]:
        return {} if takes_slip else {"slip": "your function has no slip= argument"}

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
        choices=(SLIP,), disabled=disabled, study=("Vx", "wR"), summary=summary,
        what=who_runs(eom))


def tyre(eom: Callable | None = None, *, scale: float = 1.0, t_end: float | None = None,
         **values: float) -> ExplorerBox:
    """Explore the wheel (Session 3): speeds and distance, slip and fx, the Magic Formula.

    T < 0 brakes from V0 until the car stops (t_stop and x_stop shown live);
    T >= 0 drives for t_end seconds. The slip toggle feeds the Magic Formula the
    slip ratio (the handout) or the slip in percent. ``eom``: your
    ``tyre_forces_eom(t, z, m, J, R, B, C, D, T)``. ``values`` start the sliders
    or set m, J, R, in SI units as in ``vdlab.tyre.BRAKING`` (V0 in m/s).
    """
    return explorer(tyre_model(eom), scale=scale, t_end=t_end, **values)
