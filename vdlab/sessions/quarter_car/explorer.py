"""The quarter-car explorer (Session 2): displacements, body acceleration, travel.

vdlab's own model is solved exactly (vdlab.explore.solve.linear_response): it
is linear, and each road is a constant plus a sinusoid between breakpoints. So
is a student's function that is linear in z and the road (found by calling it,
and checked along the answer: vdlab.explore.solve.exact_if_affine); any other is
solved as written with the course's ODE solver. All are
shown at the same times (vdlab.explore.solve.output_times): an even grid, finer
after each of the road's breakpoints, so a step's or a ramp's peak is drawn.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np

from vdlab.explore.engine import (
    ExplorerBox,
    check_function,
    explorer,
    three_figures,
    who_runs,
    whose,
)
from vdlab.explore.solve import (
    InputPiece,
    exact_if_affine,
    integrate,
    linear_response,
    output_times,
)
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.parameters import DISPLAY_UNITS, ParameterTable
from vdlab.sessions.quarter_car import quarter_car as physics
from vdlab.sessions.quarter_car import ride, roads

__all__ = ["quarter_car", "quarter_car_model", "settling_time"]

ONE, TWO = physics.PARAMETERS_1MASS, physics.PARAMETERS_2MASS
PARAMETERS = ParameterTable(
    "Quarter car and road (Session 2)",
    *(TWO[n] for n in ("K", "c", "ms", "mu", "kt")), ONE["m"],
    *(roads.PARAMETERS[n] for n in ("amplitude", "height", "rise_time", "omega", "t_step")),
    TWO["t_end"])
SLIDERS = ("K", "c", "m", "ms", "mu", "kt", "amplitude", "height", "rise_time")
MASSES = Choice("masses", "model", (("1 mass", 1), ("2 masses", 2)), 2)
ROAD = Choice("road", "road", (("sine", "sine"), ("step", "step")), "step")
ROAD_CONTROLS = ("road", "amplitude", "height", "rise_time")
TRAVEL_UNIT, TRAVEL_FACTOR = DISPLAY_UNITS["mm"]
# the handout's road for each model: Task 2.1's sine, Task 2.2's step
HANDOUT_ROAD = {1: "sine", 2: "step"}
CALLS = {1: "quarter_1mass_eom(t, z, g, m, K, c)",
         2: "quarter_2mass_eom(t, z, g, mu, ms, K, kt, c)"}
NAMES = {1: "quarter_1mass_eom", 2: "quarter_2mass_eom"}
SETTLED = 0.02  # the body has settled once it stays this close to where it ends, as a
                # fraction of its largest distance from there (the 2 % settling time)


def road_pieces(road: roads.SineRoad | roads.StepRoad, t_end: float) -> list[InputPiece]:
    """The road as pieces that are each a constant plus one sinusoid (for the exact solve,
    vdlab.explore.solve.linear_response), u = [y, ydot]."""
    zero = np.zeros(2)
    if isinstance(road, roads.SineRoad):
        a, w = road.amplitude, road.omega
        return [(0.0, t_end, 0.0, w, zero, np.array([a, 0.0]), np.array([0.0, a * w]))]
    if not isinstance(road, roads.StepRoad):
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


def _road(v: dict, kind: str):
    if kind == "sine":
        return roads.sine_road(amplitude=v["amplitude"], omega=v["omega"])
    return roads.step_road(height=v["height"], t_step=v["t_step"], rise_time=v["rise_time"])


def _takes_road(eom: Callable) -> bool:
    try:
        return "road" in inspect.signature(eom).parameters
    except ValueError:
        return False


def _arguments(n: int, v: dict) -> tuple:
    """The handout's arguments after (t, z), with the handout's g for the model."""
    if n == 1:
        return ONE["g"].default, v["m"], v["K"], v["c"]
    return TWO["g"].default, v["mu"], v["ms"], v["K"], v["kt"], v["c"]


def _state_space(n: int, v: dict):
    return (ride.state_space_1mass if n == 1 else ride.state_space_2mass)(*_arguments(n, v))


def _times(n: int, v: dict, road) -> np.ndarray:
    """The output grid, refined after the road's breakpoints at the model's fastest mode.

    A student's model is meant to be the same physics, so vdlab's state space
    gives its fastest mode too.
    """
    fastest = float(np.abs(np.linalg.eigvals(_state_space(n, v).A)).max())
    return output_times(v["t_end"], road.breakpoints, fastest)


def _exact(n: int, v: dict, road, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Z, body acceleration) of vdlab's model, exact on the grid."""
    A, B, d = _state_space(n, v)
    Z = linear_response(A, B, d, np.zeros(2 * n), times, road_pieces(road, times[-1]))
    u = np.column_stack(road(times))
    return Z, Z @ A[1] + u @ B[1] + d[1]


def settling_time(t: np.ndarray, x: np.ndarray, band: float = SETTLED) -> float | None:
    """When x last leaves the band around its last value (``band`` times its largest
    distance from that value), interpolated; None if that is in the run's last tenth, where
    an x still swinging would end anywhere in its swing."""
    away = np.abs(x - x[-1])
    limit = band * away.max()
    outside = np.flatnonzero(away > limit)
    if not outside.size:
        return float(t[0])
    k = outside[-1]  # away[k] > limit >= away[k + 1] (the last sample is 0 away)
    when = t[k] + (t[k + 1] - t[k]) * (away[k] - limit) / (away[k] - away[k + 1])
    return float(when) if when <= t[0] + 0.9 * (t[-1] - t[0]) else None


def _ride_words(v: dict, r: dict) -> str:
    """The run's lesson in numbers: the peak body acceleration and suspension travel, and
    on the step road when the body settles, on the sine road how far it swings at the end."""
    t, acc = r["t"], r["acc"]
    k = int(np.argmax(np.abs(acc)))
    words = (f"peak body acceleration <b>{three_figures(abs(acc[k]))} m/s²</b> at "
             f"{three_figures(t[k])} s, peak suspension travel "
             f"<b>{three_figures(np.abs(r['travel']).max())} {TRAVEL_UNIT}</b>")
    if r["road"] == "sine":
        last = t >= t[-1] - 2 * np.pi / v["omega"]  # the last cycle of the road
        swing = TRAVEL_FACTOR * (r["xs"][last].max() - r["xs"][last].min()) / 2
        road = three_figures(TRAVEL_FACTOR * abs(v["amplitude"]))
        return (words + f", the body swings ±<b>{three_figures(swing)} {TRAVEL_UNIT}</b> "
                f"in the last road cycle (the road ±{road} {TRAVEL_UNIT})")
    settled = settling_time(t, r["xs"])
    if settled is None:
        return words + f", the body has not settled by {three_figures(t[-1])} s"
    if settled > v["t_step"]:
        return words + (f", the body settles (2 %) <b>{three_figures(settled - v['t_step'])} s"
                        "</b> after the step")
    return words + f", the body settles (2 %) by <b>{three_figures(settled)} s</b>"


def quarter_car_model(eom_1mass: Callable | None = None,
                      eom_2mass: Callable | None = None) -> Model:
    """The quarter car as a Model; the students' functions replace vdlab's, per model."""
    student = {1: eom_1mass, 2: eom_2mass}
    for n, eom in student.items():
        if eom is not None:
            check_function(eom, f"eom_{n}mass", CALLS[n], 6 if n == 1 else 8)

    def solve(v: dict) -> dict:
        n = v["masses"]
        eom = student[n]
        kind = v["road"] if eom is None or _takes_road(eom) else HANDOUT_ROAD[n]
        road = _road(v, kind)
        times = _times(n, v, road)
        if eom is None:
            Z, acc = _exact(n, v, road, times)
        else:
            args = _arguments(n, v)
            extra = {"road": road} if _takes_road(eom) else {}

            def rhs(t, z):
                return eom(t, z, *args, **extra)
            # the same physics is linear too: solved exactly if the function is (it is
            # called along the answer to make sure), else step by step as written
            exact = exact_if_affine(rhs, times, np.zeros(2 * n), np.column_stack(road(times)),
                                    road_pieces(road, times[-1]))
            if exact is not None:
                Z, F = exact
                acc = F[:, 1]  # the student's function's own, as body_acceleration gives it
            else:
                times, Z = integrate(rhs, times, np.zeros(2 * n), breakpoints=road.breakpoints)
                Z.flags.writeable = False  # the rows go to the student's function again
                acc = physics.body_acceleration(times, Z, rhs)
        y = road(times)[0]
        below = Z[:, 2] if n == 2 else y
        return {"t": times, "xs": Z[:, 0], "xu": Z[:, 2] if n == 2 else None, "y": y,
                "acc": acc, "travel": TRAVEL_FACTOR * (Z[:, 0] - below), "road": kind}

    def disabled(v: dict) -> dict[str, str]:
        n = v["masses"]
        off = dict.fromkeys(("ms", "mu", "kt"), "two-mass model only") if n == 1 else \
            {"m": "one-mass model only (the two-mass model has ms and mu)"}
        if v["road"] == "sine":
            off.update(dict.fromkeys(("height", "rise_time"), "step road only"))
        else:
            off["amplitude"] = "sine road only"
        eom = student[n]
        if eom is not None and not _takes_road(eom):
            reason = f"{whose(eom, NAMES[n])} has no road= argument"
            off.update(dict.fromkeys(ROAD_CONTROLS, reason))
        return off

    def summary(v: dict, r: dict) -> str:
        """What the run shows (a screen reader says it once a slider rests), then whose
        model it is."""
        said = _ride_words(v, r) + "; " if r else ""  # (no result: the words alone)
        return said + _whose_model(v)

    def _whose_model(v: dict) -> str:
        n = v["masses"]
        eom = student[n]
        if eom is None:
            text = "vdlab's model, solved exactly"
            if n == 1 and v["road"] == "step" and v["rise_time"] == 0 and v["height"] != 0:
                text += ("; on an ideal step the damper's impulse is lost (no function "
                         "value can carry it): give the step a rise time")
            return text
        who = whose(eom, NAMES[n], html=True)
        if _takes_road(eom):
            return f"{who}, driven by the road chosen here"
        return (f"{who} on its own road: road controls are off because it has no "
                f"<code>road=</code> argument (the {HANDOUT_ROAD[n]} road is drawn)")

    return Model(
        "quarter_car", "Quarter-car explorer — Session 2", PARAMETERS, SLIDERS, solve,
        panels=(
            Panel("displacement (m)", (Line("xs", label="body", style={"color": "C0"}),
                                       Line("xu", label="wheel", style={"color": "C1"}),
                                       Line("y", label="road",
                                            style={"color": "k", "lw": 1, "ls": ":"})),
                  ylim=(-0.3, 0.3), legend="lower right"),
            Panel("body accel. (m/s²)", (Line("acc", style={"color": "C2"}),), ylim=(-10, 10),
                  symmetric=True),
            Panel(f"suspension travel ({TRAVEL_UNIT})", (Line("travel", style={"color": "C4"}),),
                  ylim=(-250, 50)),
        ),
        choices=(MASSES, ROAD), study=("xs", "acc"), summary=summary, disabled=disabled,
        what=who_runs(eom_1mass, eom_2mass))


def quarter_car(eom_1mass: Callable | None = None, eom_2mass: Callable | None = None, *,
                eom: Callable | None = None, masses: int = 2, road: str | None = None,
                scale: float = 1.0, t_end: float | None = None,
                **values: float) -> ExplorerBox:
    """Explore the quarter car (Session 2): displacements, body acceleration, travel.

    ``masses``: 1 (Task 2.1: the body m on the road) or 2 (Task 2.2: body ms and
    wheel mu). ``road``: "sine" or "step" (default: the handout's road for the
    model); a step with ``rise_time`` > 0 rises along a half-cosine, so the
    one-mass damper feels its kick (see vdlab.sessions.quarter_car.roads).

    ``eom_1mass``, ``eom_2mass``: your functions with the handout's signatures
    (``eom=`` is the two-mass one). If a function takes ``road=``, the road
    chosen here drives it; if not, it keeps its own road and the road controls
    are off. ``values`` start the sliders, in SI units (vdlab.sessions.quarter_car.quarter_car's and
    vdlab.sessions.quarter_car.roads' PARAMETERS).
    """
    if eom is not None:
        if eom_2mass is not None:
            raise TypeError("give the two-mass function once: eom= or eom_2mass=, not both")
        eom_2mass = eom
    if masses not in (1, 2) or isinstance(masses, bool):
        raise ValueError(f"masses must be 1 or 2, got masses = {masses!r}")
    road = HANDOUT_ROAD[masses] if road is None else road
    return explorer(quarter_car_model(eom_1mass, eom_2mass), masses=masses, road=road,
                    scale=scale, t_end=t_end, **values)
