"""Live explorers: sliders that re-solve a model and redraw its curves in place.

One line in a notebook cell::

    vdlab.explore.pendulum()          # L, b, m, theta0, g
    vdlab.explore.quarter_car()       # 1 or 2 masses, K, c, ms, mu, kt, road
    vdlab.explore.tyre()              # T, V0, B, C, D: acceleration or braking

Each returns its top-level widget; the sliders are in ``.children``. Each also
takes a student's equation-of-motion function (``eom=...``) to explore instead
of vdlab's reference, and ``scale=1.5`` makes figure and text larger for a
projector.

Why it stays fast (>= 20 updates per second while dragging)
    * The figure is built once (an ipympl canvas) and only the curves' data
      change (``set_data``); axes, ticks and labels are drawn once and kept as a
      background image, so a frame redraws just the moving curves ("blitting").
    * A slider change only marks the curves as stale and asks the browser for a
      frame. The model is solved when the browser asks for that frame, with the
      slider values of that moment: dragging fast never queues stale solves,
      the latest value wins.
    * Axis limits stay fixed while you drag. They grow (never shrink) when a
      curve leaves the plot; tick "autoscale" to fit every frame instead.
"""

from __future__ import annotations

import base64
import contextlib
import io
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets as widgets
import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image
from scipy.integrate import solve_ivp

from vdlab import pendulum as _pendulum
from vdlab import quarter_car as _quarter_car
from vdlab import roads as _roads
from vdlab import tyre as _tyre
from vdlab.solver import _segments, event

# Importing ipympl makes it pyplot's backend (its __init__ calls matplotlib.use), which
# would silently override a notebook's `%matplotlib inline`. The explorers use ipympl's
# Canvas directly and need no pyplot backend, so the backend in force is put back.
# (The raw rcParams entry is read with dict access so an unresolved "auto" backend is
# not resolved, and so not changed, by looking at it.)
_backend_before = dict.__getitem__(matplotlib.rcParams, "backend")
from ipympl.backend_nbagg import Canvas, FigureManager  # noqa: E402

if dict.__getitem__(matplotlib.rcParams, "backend") != _backend_before:
    if isinstance(_backend_before, str):
        matplotlib.use(_backend_before)
    else:  # "auto": let matplotlib choose later, as it would have
        dict.__setitem__(matplotlib.rcParams, "backend", _backend_before)

__all__ = ["parameter_study", "pendulum", "quarter_car", "tyre"]

GHOST = {"color": "0.6", "alpha": 0.5, "lw": 1.0}


def _solve(f, times: np.ndarray, z0, breakpoints=(), events=None) -> tuple:
    """Solve for the explorers: (t, Z, stopped).

    The explorers use LSODA rather than ode45: it switches to a stiff method by
    itself, so a stiff corner of the slider box (a very stiff tyre, a huge
    damper) costs milliseconds instead of seconds. The tolerances are ode45's.
    """
    t_parts, z_parts = [], []
    z = np.asarray(z0, dtype=float)
    # The same pieces as ode45 (vdlab.solver): f is never evaluated at a breakpoint.
    for k, (a, b, start, stop) in enumerate(_segments(times, breakpoints)):
        wanted = times[((times >= a) if k == 0 else (times > a)) & (times <= b)]
        # The end of the piece is always evaluated, to carry the state into the next one;
        # a requested time on a breakpoint is taken one floating-point number short of it.
        t_eval = np.clip(wanted, start, stop)
        if not (t_eval.size and t_eval[-1] == stop):
            t_eval = np.append(t_eval, stop)
        sol = solve_ivp(f, [start, stop], z, method="LSODA", t_eval=t_eval, events=events,
                        rtol=1e-3, atol=1e-6)
        if sol.status < 0:
            raise RuntimeError(sol.message)
        count = min(sol.t.size, wanted.size)  # all requested times, or those before an event
        t_parts.append(wanted[:count])
        z_parts.append(sol.y.T[:count])
        if sol.status == 1:  # a terminal event: end the output at the event point
            t_parts.append(sol.t_events[0][:1])
            z_parts.append(sol.y_events[0][:1])
            return np.concatenate(t_parts), np.concatenate(z_parts), True
        z = sol.y[:, -1]
    return np.concatenate(t_parts), np.concatenate(z_parts), False


class _BlitCanvas(Canvas):
    """An ipympl canvas that brings the curves up to date just before each frame.

    ``prepare()`` is called when a frame is drawn (the browser asks for one after
    ``draw_idle``); it solves the model if a slider moved and returns True when
    the static background must be redrawn too (limits, pins or size changed).
    Otherwise only ``moving()`` artists are drawn over the saved background.
    """

    def __init__(self, figure: Figure, prepare: Callable[[], bool], moving: Callable[[], list]):
        super().__init__(figure)
        self._vd_prepare = prepare
        self._vd_moving = moving
        self._vd_background = None
        self._vd_size: tuple = ()

    def draw(self) -> None:
        full = self._vd_prepare()
        size = tuple(self.figure.bbox.size)
        if full or self._vd_background is None or size != self._vd_size:
            FigureCanvasAgg.draw(self)  # everything except the animated artists
            self._vd_background = self.copy_from_bbox(self.figure.bbox)
            self._vd_size = size
        else:
            self.restore_region(self._vd_background)
        renderer = self.get_renderer()
        for artist in self._vd_moving():
            artist.draw(renderer)
        self._png_is_old = True
        if self.syncing_data_url:
            # No browser has set this canvas up yet (the first frame, drawn while the
            # cell runs, or no browser at all). ipympl would then send the raw RGBA
            # buffer as if it were a PNG and keep a data URL without its "data:" prefix,
            # and the browser's image would break. Keep the frame as a proper data URL
            # instead; the browser asks for a full frame once it is ready.
            with io.BytesIO() as png:
                Image.fromarray(np.asarray(renderer.buffer_rgba())).save(png, format="png")
                self._data_url = "data:image/png;base64," + base64.b64encode(
                    png.getvalue()).decode("ascii")
        else:
            self.manager.refresh_all()


def _live_canvas(fig: Figure, prepare, moving) -> _BlitCanvas:
    canvas = _BlitCanvas(fig, prepare, moving)
    FigureManager(canvas, 0)  # gives the canvas the message plumbing it needs
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.toolbar_visible = False
    canvas.resizable = False
    canvas.layout.width = f"{fig.get_figwidth() * fig.dpi:.0f}px"
    return canvas


def _figure(height: float, scale: float) -> Figure:
    """A 9.6-inch-wide figure; ``scale`` > 1 enlarges everything for a projector."""
    scale = _validate_scale(scale)
    return Figure(figsize=(9.6, height), dpi=72 * scale)


def _validate_scale(scale: float) -> float:
    if not (isinstance(scale, int | float) and 0.5 <= scale <= 3):
        raise ValueError(f"scale must be a number from 0.5 to 3 (1 = normal size), got {scale!r}")
    return float(scale)


def _slider(label: str, value: float, lo: float, hi: float, step: float, fmt: str = ".2f"):
    return widgets.FloatSlider(
        value=value, min=lo, max=hi, step=step, description=label, readout_format=fmt,
        continuous_update=True, style={"description_width": "110px"},
        layout=widgets.Layout(width="330px"),
    )


def _nice_limit(value: float) -> float:
    """The next 'nice' number (1, 2, 2.5, 5 x 10^k) at or above value."""
    if value <= 0 or not math.isfinite(value):
        return 1.0
    power = 10 ** math.floor(math.log10(value))
    for factor in (1, 2, 2.5, 5, 10):
        if value <= factor * power:
            return factor * power
    return 10 * power  # pragma: no cover


def _fit(ax, x: np.ndarray, y: np.ndarray, autoscale: bool, symmetric: bool = False) -> bool:
    """Make the y (and, if asked, x) limits hold the data; True if they changed.

    Without autoscale limits only grow, so they stay still while a slider moves.
    """
    if y.size == 0 or not np.isfinite(y).all():
        return False
    lo, hi = float(np.min(y)), float(np.max(y))
    if symmetric:
        top = _nice_limit(1.1 * max(abs(lo), abs(hi), 1e-9))
        want = (-top, top)
    else:
        # Round outwards to a nice grid, so growing limits move in rare jumps.
        step = _nice_limit(max(hi - lo, 1e-9) / 4)
        want = (step * math.floor(lo / step - 0.1), step * math.ceil(hi / step + 0.1))
    old = ax.get_ylim()
    new = want if autoscale else (min(old[0], want[0]), max(old[1], want[1]))
    if np.allclose(new, old, rtol=1e-9, atol=0):
        return False
    ax.set_ylim(*new)
    return True


@dataclass
class _State:
    """What changed since the last frame."""

    solve: bool = True
    full: bool = True


class ExplorerBox(widgets.VBox):
    """The explorer's top-level widget: a VBox that also offers a PNG of its figure.

    JupyterLab and Voila show the live widget; a static HTML export (no widget
    manager) falls back to the PNG, so a posted page shows the default state.
    """

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        explorer = getattr(self, "explorer", None)
        if bundle is not None and explorer is not None:
            import base64
            import io

            with io.BytesIO() as png:
                # savefig borrows an Agg canvas for the print and gives the figure back
                # to its live canvas; while saving, the animated curves are drawn too
                explorer.fig.savefig(png, format="png")
                bundle["image/png"] = base64.b64encode(png.getvalue()).decode("ascii")
        return bundle


def _assemble(title: str, controls: list, canvas, answers=None) -> widgets.VBox:
    rows = [widgets.HTML(f"<b>{title}</b>"), widgets.HBox(controls[:3])]
    rows += [widgets.HBox(controls[i:i + 3]) for i in range(3, len(controls), 3)]
    if answers is not None:
        rows.append(answers)
    rows.append(canvas)
    return ExplorerBox(rows)


def _buttons(on_reset, on_pin, on_clear, on_autoscale):
    reset = widgets.Button(description="Reset", icon="undo", layout=widgets.Layout(width="90px"))
    pin = widgets.Button(description="Pin", icon="thumb-tack", layout=widgets.Layout(width="90px"),
                         tooltip="keep the current curves as faded ghosts to compare")
    clear = widgets.Button(description="Clear pins", layout=widgets.Layout(width="100px"))
    auto = widgets.Checkbox(value=False, description="autoscale", indent=False,
                            layout=widgets.Layout(width="100px"))
    reset.on_click(lambda _b: on_reset())
    pin.on_click(lambda _b: on_pin())
    clear.on_click(lambda _b: on_clear())
    auto.observe(lambda change: on_autoscale(change["new"]), names="value")
    return widgets.HBox([reset, pin, clear, auto]), auto


class _Explorer:
    """The shared machinery: sliders -> stale flag -> solve at draw time -> blit.

    A model supplies ``solve(values) -> dict of arrays`` (or raises
    ValueError/RuntimeError with a message shown in the figure) and
    ``show(result) -> bool`` which sets the curves' data and returns True if
    limits changed.
    """

    def __init__(self, fig, sliders: dict, solve, show, lines: list, texts: list):
        self.fig = fig
        self.sliders = sliders
        self.defaults = {name: s.value for name, s in sliders.items()}
        self._solve, self._show = solve, show
        self.lines, self.texts = lines, texts
        self.ghosts: list = []
        self.autoscale = False
        self.state = _State()
        self.result: dict | None = None
        self.error: str | None = None
        self.solves = 0
        self.initial_limits = [(ax, ax.get_xlim(), ax.get_ylim()) for ax in fig.axes]
        self.message = fig.text(0.5, 0.5, "", ha="center", va="center", fontsize=11,
                                color="C3", wrap=True, animated=True,
                                bbox={"fc": "white", "ec": "C3", "alpha": 0.9})
        for artist in [*lines, *texts]:
            artist.set_animated(True)
        self.canvas = _live_canvas(fig, self.prepare, self.moving)
        for slider in sliders.values():
            slider.observe(self._on_slider, names="value")

    # -- events -----------------------------------------------------------
    def _on_slider(self, _change) -> None:
        self.state.solve = True
        self.canvas.draw_idle()

    def reset(self) -> None:
        for name, value in self.defaults.items():
            self.sliders[name].value = value
        for ax, xlim, ylim in self.initial_limits:
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
        self.state.solve = self.state.full = True
        self.canvas.draw_idle()

    def pin(self) -> None:
        for line in self.lines:
            x, y = line.get_data()
            if len(x):
                (ghost,) = line.axes.plot(x, y, **GHOST)
                self.ghosts.append(ghost)
        self.state.full = True
        self.canvas.draw_idle()

    def clear(self) -> None:
        for ghost in self.ghosts:
            ghost.remove()
        self.ghosts = []
        self.state.full = True
        self.canvas.draw_idle()

    def set_autoscale(self, on: bool) -> None:
        # Display only: re-fit the axes to the curves already computed.
        self.autoscale = bool(on)
        self.state.full = True
        self.canvas.draw_idle()

    # -- drawing ----------------------------------------------------------
    def values(self) -> dict:
        return {name: s.value for name, s in self.sliders.items()}

    def prepare(self) -> bool:
        full = self.state.full
        if self.state.solve:
            self.solves += 1
            try:
                self.result, self.error = self._solve(self.values()), None
            except Exception as problem:  # a slider corner or a student's eom: show, don't raise
                self.result, self.error = None, f"Cannot solve for these values:\n{problem}"
            self.state.solve = False
        if self.result is None:
            for line in self.lines:
                line.set_data([], [])
            self.message.set_text(self.error or "")
        else:
            self.message.set_text("")
            full = self._show(self.result, self.autoscale) or full
        self.state.full = False
        return full

    def moving(self) -> list:
        return [*self.lines, *self.texts, self.message]

    def refresh(self) -> None:
        """Draw a frame now, as the browser would ask for one (used by tests)."""
        self.canvas.draw()


def _widget(explorer: _Explorer, title: str, extra: list | None = None, answers=None):
    buttons, auto = _buttons(explorer.reset, explorer.pin, explorer.clear,
                             explorer.set_autoscale)
    controls = [*explorer.sliders.values(), *(extra or [])]
    box = _assemble(title, controls + [buttons], explorer.canvas, answers)
    scale = explorer.fig.dpi / 72
    if scale != 1:  # projector mode: larger text for the controls too
        box.add_class("vdlab-large")
        box.children = (widgets.HTML(
            f"<style>.vdlab-large .widget-label, .vdlab-large .widget-readout, "
            f".vdlab-large button, .vdlab-large .widget-html-content "
            f"{{font-size: {100 * scale:.0f}% !important}}</style>"), *box.children)
    box.explorer = explorer  # for tests and for the curious: box.explorer.result
    explorer.canvas.draw()  # the first frame, also kept for static HTML export
    return box


# ----------------------------------------------------------------------------- pendulum
def pendulum(eom: Callable | None = None, *, L: float = 3.0, b: float = 1.0, m: float = 1.0,
             theta0: float = 30.0, g: float = 9.81, t_end: float = 10.0,
             scale: float = 1.0) -> widgets.VBox:
    """Explore the damped pendulum (Session 1): theta(t), thetadot(t) and the path.

    ``eom``: a function with the handout's signature ``eom(t, z, g, L, b, m)``;
    default vdlab's ``pendulum_eom``. ``theta0`` is in degrees.
    """
    rhs = eom if eom is not None else _pendulum.pendulum_eom
    sliders = {
        "L": _slider("L (m)", L, 0.1, 5.0, 0.05),
        "b": _slider("b (N·m·s/rad)", b, 0.0, 20.0, 0.1, ".1f"),
        "m": _slider("m (kg)", m, 0.1, 5.0, 0.1, ".1f"),
        "theta0": _slider("θ₀ (deg)", theta0, -175.0, 175.0, 1.0, ".0f"),
        "g": _slider("g (m/s²)", g, 1.0, 25.0, 0.01),
    }
    times = np.linspace(0.0, t_end, 501)

    fig = _figure(2.9, scale)
    ax_th, ax_om, ax_xy = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1.25, 1.25, 1]})
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.17, top=0.9, wspace=0.35)
    (l_th,) = ax_th.plot([], [], color="C0")
    (l_om,) = ax_om.plot([], [], color="C1")
    (l_xy,) = ax_xy.plot([], [], color="C2")
    (l_bob,) = ax_xy.plot([], [], "o", color="C3")
    (l_rod,) = ax_xy.plot([], [], color="k", lw=1)
    for ax, ylabel in [(ax_th, "θ (deg)"), (ax_om, "dθ/dt (deg/s)")]:
        ax.set_xlim(0, t_end)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(True)
    ax_th.set_ylim(-45, 45)
    ax_om.set_ylim(-100, 100)
    ax_xy.set_aspect("equal", adjustable="box")
    ax_xy.set_xlim(-3.3, 3.3)
    ax_xy.set_ylim(-3.3, 0.5)
    ax_xy.set_xlabel("x (m)")
    ax_xy.set_ylabel("y (m)")
    ax_xy.grid(True)
    period = ax_th.text(0.98, 0.95, "", transform=ax_th.transAxes, ha="right", va="top",
                        fontsize=9)

    def solve(v: dict) -> dict:
        z0 = [math.radians(v["theta0"]), 0.0]
        t, Z, _ = _solve(lambda t, z: rhs(t, z, v["g"], v["L"], v["b"], v["m"]), times, z0)
        x, y = _pendulum.pendulum_xy(Z[:, 0], v["L"])
        return {"t": t, "theta": np.degrees(Z[:, 0]), "omega": np.degrees(Z[:, 1]),
                "x": x, "y": y, "L": v["L"], "g": v["g"]}

    def show(r: dict, autoscale: bool) -> bool:
        l_th.set_data(r["t"], r["theta"])
        l_om.set_data(r["t"], r["omega"])
        l_xy.set_data(r["x"], r["y"])
        l_bob.set_data([r["x"][0]], [r["y"][0]])
        l_rod.set_data([0, r["x"][0]], [0, r["y"][0]])
        small_angle_period = 2 * math.pi * math.sqrt(r["L"] / r["g"])
        period.set_text(f"small-angle period 2π√(L/g) = {small_angle_period:.2f} s")
        changed = _fit(ax_th, r["t"], r["theta"], autoscale, symmetric=True)
        changed |= _fit(ax_om, r["t"], r["omega"], autoscale, symmetric=True)
        reach = _nice_limit(1.1 * r["L"])
        old = ax_xy.get_xlim()[1]
        new = reach if autoscale else max(old, reach)
        if not math.isclose(new, old):
            ax_xy.set_xlim(-new, new)
            ax_xy.set_ylim(-new, 0.15 * new)
            changed = True
        return changed

    explorer = _Explorer(fig, sliders, solve, show, [l_th, l_om, l_xy, l_bob, l_rod], [period])
    return _widget(explorer, "Pendulum explorer — Session 1")


# ----------------------------------------------------------------------------- quarter car
ROADS = ("sine", "step", "smooth step")


def _road(kind: str, amplitude: float):
    if kind == "sine":
        return _roads.sine_road(amplitude=amplitude)
    if kind == "step":
        return _roads.step_road(height=amplitude)
    if kind == "smooth step":
        return _roads.step_road(height=amplitude, rise_time=0.01)
    raise ValueError(f"road must be one of {ROADS}, got {kind!r}")


def _quarter_car_rhs(masses: int, g: float, v: dict, road, eom: Callable | None = None):
    """(rhs(t, z), z0) of the one- or two-mass model for the parameters in ``v``.

    With a student's ``eom`` (the handout's signature, its own road inside) the
    road argument is not passed on.
    """
    if masses == 2:
        if eom is None:
            def rhs(t, z):
                return _quarter_car.quarter_2mass_eom(t, z, g, v["mu"], v["ms"], v["K"], v["kt"],
                                                      v["c"], road=road)
        else:
            def rhs(t, z):
                return eom(t, z, g, v["mu"], v["ms"], v["K"], v["kt"], v["c"])
        return rhs, [0.0, 0.0, 0.0, 0.0]
    if eom is None:
        def rhs(t, z):
            return _quarter_car.quarter_1mass_eom(t, z, g, v["ms"], v["K"], v["c"], road=road)
    else:
        def rhs(t, z):
            return eom(t, z, g, v["ms"], v["K"], v["c"])
    return rhs, [0.0, 0.0]


@contextlib.contextmanager
def _impulse_warning_silenced():
    # The ideal step's dropped impulse is explained in the notebook; here it would
    # print a warning at every drag or every curve.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", _quarter_car.ImpulseDroppedWarning)
        yield


def quarter_car(eom: Callable | None = None, *, masses: int = 2, road: str = "step",
                K: float = 22000.0, c: float = 2800.0, ms: float = 400.0, mu: float = 40.0,
                kt: float = 190000.0, amplitude: float = 0.15, g: float = 9.81,
                t_end: float = 10.0, scale: float = 1.0) -> widgets.VBox:
    """Explore the quarter car (Session 2): displacements, body acceleration, travel.

    ``masses``: 1 (body on the road, mass ms) or 2 (body ms and wheel mu).
    ``road``: "sine" (0.1 sin(pi t) by default amplitude), "step" (ideal, at 2 s)
    or "smooth step" (10 ms rise: the damper's impulse is kept, see vdlab.roads).
    ``eom``: a student's ``quarter_2mass_eom(t, z, g, mu, ms, K, kt, c)``-style
    function (or the one-mass signature when ``masses=1``); it is called with
    the handout's arguments and its own road.
    """
    if masses not in (1, 2):
        raise ValueError(f"masses must be 1 or 2, got {masses!r}")
    _road(road, amplitude)  # validates the name
    sliders = {
        "K": _slider("K (N/m)", K, 2000.0, 80000.0, 500.0, ".0f"),
        "c": _slider("c (N·s/m)", c, 0.0, 10000.0, 50.0, ".0f"),
        "ms": _slider("ms (kg)", ms, 100.0, 1000.0, 10.0, ".0f"),
        "mu": _slider("mu (kg)", mu, 10.0, 150.0, 1.0, ".0f"),
        "kt": _slider("kt (N/m)", kt, 50000.0, 500000.0, 5000.0, ".0f"),
        "amplitude": _slider("road height (m)", amplitude, -0.3, 0.3, 0.01),
    }
    model = widgets.ToggleButtons(options=[("1 mass", 1), ("2 masses", 2)], value=masses,
                                  style={"button_width": "80px"})
    road_choice = widgets.Dropdown(options=list(ROADS), value=road, description="road",
                                   layout=widgets.Layout(width="220px"))
    times = np.linspace(0.0, t_end, 801)

    fig = _figure(3.0, scale)
    ax_x, ax_a, ax_s = fig.subplots(1, 3)
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.17, top=0.9, wspace=0.38)
    (l_xs,) = ax_x.plot([], [], color="C0", label="body")
    (l_xu,) = ax_x.plot([], [], color="C1", label="wheel")
    (l_y,) = ax_x.plot([], [], color="k", lw=1, ls=":", label="road")
    (l_acc,) = ax_a.plot([], [], color="C2")
    (l_trv,) = ax_s.plot([], [], color="C4")
    ax_x.legend(loc="lower right", fontsize=8)
    for ax, ylabel, lim in [(ax_x, "displacement (m)", (-0.3, 0.3)),
                            (ax_a, "body accel. (m/s²)", (-10, 10)),
                            (ax_s, "suspension travel (mm)", (-250, 50))]:
        ax.set_xlim(0, t_end)
        ax.set_ylim(*lim)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(True)

    def solve(v: dict) -> dict:
        n = model.value
        the_road = _road(road_choice.value, v["amplitude"])
        rhs, z0 = _quarter_car_rhs(n, g, v, the_road, eom)
        with _impulse_warning_silenced():
            t, Z, _ = _solve(rhs, times, z0, breakpoints=the_road.breakpoints)
            acc = _quarter_car.body_acceleration(t, Z, rhs)
        y = the_road(t)[0]
        travel = Z[:, 0] - (Z[:, 2] if n == 2 else y)
        return {"t": t, "xs": Z[:, 0], "xu": Z[:, 2] if n == 2 else None, "y": y,
                "acc": acc, "travel": 1000 * travel}

    def show(r: dict, autoscale: bool) -> bool:
        l_xs.set_data(r["t"], r["xs"])
        l_xu.set_data(*((r["t"], r["xu"]) if r["xu"] is not None else ([], [])))
        l_y.set_data(r["t"], r["y"])
        l_acc.set_data(r["t"], r["acc"])
        l_trv.set_data(r["t"], r["travel"])
        stacked = np.concatenate([r["xs"], r["y"]] + ([r["xu"]] if r["xu"] is not None else []))
        changed = _fit(ax_x, r["t"], stacked, autoscale)
        changed |= _fit(ax_a, r["t"], r["acc"], autoscale, symmetric=True)
        changed |= _fit(ax_s, r["t"], r["travel"], autoscale)
        return changed

    explorer = _Explorer(fig, sliders, solve, show, [l_xs, l_xu, l_y, l_acc, l_trv], [])
    for control in (model, road_choice):
        control.observe(explorer._on_slider, names="value")
    explorer.sliders_extra = {"model": model, "road": road_choice}
    return _widget(explorer, "Quarter-car explorer — Session 2", [model, road_choice])


# ----------------------------------------------------------------------------- tyre
def tyre(eom: Callable | None = None, *, T: float = -300.0, V0: float = 100 / 3.6,
         B: float = 0.18, C: float = 1.5, D: float = 3000.0, m: float = 300.0, J: float = 1.0,
         R: float = 0.3, t_end: float = 10.0, scale: float = 1.0) -> widgets.VBox:
    """Explore the wheel (Session 3): x, Vx and omega R, slip and fx, the Magic Formula.

    T < 0 brakes (from V0, until the car stops: t_stop and x_stop shown live);
    T >= 0 drives for t_end seconds (x and Vx at t_end shown). ``eom``: a
    student's ``tyre_forces_eom(t, z, m, J, R, B, C, D, T)``.
    """
    rhs = eom if eom is not None else _tyre.tyre_forces_eom
    sliders = {
        "T": _slider("T (N·m)", T, -1500.0, 1500.0, 10.0, ".0f"),
        "V0": _slider("V0 (km/h)", V0 * 3.6, 0.0, 200.0, 1.0, ".0f"),
        "B": _slider("B (-)", B, 0.01, 20.0, 0.01),
        "C": _slider("C (-)", C, 0.5, 2.5, 0.01),
        "D": _slider("D (N)", D, 0.0, 6000.0, 50.0, ".0f"),
    }
    answers = widgets.HTML()

    fig = _figure(3.0, scale)
    ax_v, ax_s, ax_mf = fig.subplots(1, 3)
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.17, top=0.9, wspace=0.55)
    (l_vx,) = ax_v.plot([], [], color="C0", label="Vx")
    (l_wr,) = ax_v.plot([], [], color="C1", ls="--", label="ωR")
    (l_fx,) = ax_s.plot([], [], color="C3", label="fx (kN)")
    (l_sx,) = ax_s.plot([], [], color="C2", label="slip sx (clipped at ±3)")
    (l_curve,) = ax_mf.plot([], [], color="C0")
    (l_range,) = ax_mf.plot([], [], color="C0", lw=3, alpha=0.4)
    (l_point,) = ax_mf.plot([], [], "o", color="C3")
    ax_v.legend(loc="upper right", fontsize=8)
    ax_s.legend(loc="upper right", fontsize=8)
    for ax, ylabel, lim in [(ax_v, "speed (m/s)", (-10, 60)), (ax_s, "slip (-), fx (kN)", (-4, 4))]:
        ax.set_xlim(0, t_end)
        ax.set_ylim(*lim)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(True)
    ax_x = ax_v.twinx()  # distance on the right-hand axis of the speed panel
    (l_x,) = ax_x.plot([], [], color="0.4", ls=":", label="x")
    ax_x.set_ylim(0, 200)
    ax_x.set_ylabel("x (m), dotted", fontsize=9, labelpad=2)
    ax_mf.set_xlim(-3, 3)
    ax_mf.set_ylim(-6.5, 6.5)
    ax_mf.set_xlabel("slip ratio sx (-)")
    ax_mf.set_ylabel("fx (kN)")
    ax_mf.grid(True)

    def solve(v: dict) -> dict:
        T_, V0_ = v["T"], v["V0"] / 3.6

        def f(t, z):
            return rhs(t, z, m, J, R, v["B"], v["C"], v["D"], T_)

        times = np.linspace(0.0, t_end, 401)
        z0 = [0.0, V0_, V0_ / R]
        if T_ < 0 and V0_ > 0:
            stopped = event(lambda t, z: z[1], terminal=True, direction=-1)
            t, Z, stop = _solve(f, times, z0, events=stopped)
            if stop:
                text = (f"<b>Braking:</b> stops after <b>{t[-1]:.2f} s</b> and "
                        f"<b>{Z[-1, 0]:.1f} m</b>")
            else:
                text = (f"<b>Braking:</b> still moving at {t_end:g} s "
                        f"(Vx = {Z[-1, 1]:.2f} m/s, x = {Z[-1, 0]:.1f} m)")
        else:
            t, Z, _ = _solve(f, times, z0)
            text = (f"<b>Driving:</b> after {t[-1]:.1f} s, x = <b>{Z[-1, 0]:.1f} m</b>, "
                    f"Vx = <b>{Z[-1, 1]:.2f} m/s</b>, ω = {Z[-1, 2]:.0f} rad/s")
        sx = _tyre.slip_ratio(Z[:, 1], Z[:, 2], R)
        fx = _tyre.magic_formula(sx, v["B"], v["C"], v["D"])
        answers.value = text
        return {"t": t, "x": Z[:, 0], "Vx": Z[:, 1], "wR": Z[:, 2] * R, "sx": sx, "fx": fx / 1000,
                "B": v["B"], "C": v["C"], "D": v["D"]}

    def show(r: dict, autoscale: bool) -> bool:
        l_vx.set_data(r["t"], r["Vx"])
        l_wr.set_data(r["t"], r["wR"])
        l_x.set_data(r["t"], r["x"])
        # Near a stop the slip grows like 1/Vx: show it clipped to +-3 so fx stays readable.
        l_sx.set_data(r["t"], np.clip(r["sx"], -3, 3))
        l_fx.set_data(r["t"], r["fx"])
        s_axis = np.linspace(*ax_mf.get_xlim(), 241)
        l_curve.set_data(s_axis, _tyre.magic_formula(s_axis, r["B"], r["C"], r["D"]) / 1000)
        band = np.linspace(-1, 1, 41)
        l_range.set_data(band, _tyre.magic_formula(band, r["B"], r["C"], r["D"]) / 1000)
        l_point.set_data([np.clip(r["sx"][-1], *ax_mf.get_xlim())], [r["fx"][-1]])
        changed = _fit(ax_v, r["t"], np.concatenate([r["Vx"], np.clip(r["wR"], -200, 200)]),
                       autoscale)
        both = np.concatenate([np.clip(r["sx"], -3, 3), r["fx"]])
        changed |= _fit(ax_s, r["t"], both, autoscale, symmetric=True)
        changed |= _fit(ax_x, r["t"], r["x"], autoscale)
        if r["x"].min() >= 0 > ax_x.get_ylim()[0]:  # distance from the start: axis from 0
            ax_x.set_ylim(0, ax_x.get_ylim()[1])
        return changed

    explorer = _Explorer(fig, sliders, solve, show,
                         [l_vx, l_wr, l_fx, l_sx, l_curve, l_range, l_point, l_x], [])
    return _widget(explorer, "Tyre explorer — Session 3", answers=answers)


# ----------------------------------------------------------------------------- parameter studies
_STUDY_DEFAULTS = {
    "pendulum": {"L": 3.0, "b": 1.0, "m": 1.0, "theta0": 30.0, "g": 9.81},
    "quarter_car": {"masses": 2, "road": "step", "K": 22000.0, "c": 2800.0, "ms": 400.0,
                    "mu": 40.0, "kt": 190000.0, "amplitude": 0.15, "g": 9.81},
    "tyre": {"T": -300.0, "V0": 100.0, "B": 0.18, "C": 1.5, "D": 3000.0, "m": 300.0,
             "J": 1.0, "R": 0.3},
}
_UNITS = {"L": "m", "b": "N·m·s/rad", "m": "kg", "theta0": "°", "g": "m/s²", "K": "N/m",
          "c": "N·s/m", "ms": "kg", "mu": "kg", "kt": "N/m", "amplitude": "m", "T": "N·m",
          "V0": "km/h", "B": "", "C": "", "D": "N", "J": "kg·m²", "R": "m", "masses": "",
          "road": ""}


def _study_curves(model: str, p: dict, t_end: float) -> list[tuple[np.ndarray, np.ndarray, str]]:
    """(t, value, panel label) curves of one parameter set, solved with ode45."""
    from vdlab.solver import ode45

    times = np.linspace(0.0, t_end, 501)
    if model == "pendulum":
        t, Z = ode45(lambda t, z: _pendulum.pendulum_eom(t, z, p["g"], p["L"], p["b"], p["m"]),
                     times, [math.radians(p["theta0"]), 0.0])
        return [(t, np.degrees(Z[:, 0]), "θ (deg)"), (t, np.degrees(Z[:, 1]), "dθ/dt (deg/s)")]
    if model == "quarter_car":
        road = _road(p["road"], p["amplitude"])
        rhs, z0 = _quarter_car_rhs(p["masses"], p["g"], p, road)
        with _impulse_warning_silenced():
            t, Z = ode45(rhs, times, z0, breakpoints=road.breakpoints)
            acc = _quarter_car.body_acceleration(t, Z, rhs)
        return [(t, Z[:, 0], "body x (m)"), (t, acc, "body accel. (m/s²)")]
    if model == "tyre":
        V0 = p["V0"] / 3.6
        if p["T"] < 0:
            run = _tyre.brake_to_stop(T=p["T"], V0=V0, m=p["m"], J=p["J"], R=p["R"], B=p["B"],
                                      C=p["C"], D=p["D"])
        else:
            run = _tyre.accelerate(T=p["T"], t_end=t_end, V0=V0, m=p["m"], J=p["J"], R=p["R"],
                                   B=p["B"], C=p["C"], D=p["D"])
        return [(run.t, run.Z[:, 1], "Vx (m/s)"), (run.t, run.Z[:, 2] * p["R"], "ωR (m/s)")]
    raise ValueError(f"model must be one of {sorted(_STUDY_DEFAULTS)}, got {model!r}")


def parameter_study(model: str, t_end: float = 10.0, **parameters):
    """Overlay the responses for a list of values of one parameter, with a legend.

    >>> parameter_study("pendulum", L=[0.5, 2, 3])           # Session 1, Task 4
    >>> parameter_study("pendulum", L=1, b=[1, 5, 10])
    >>> parameter_study("quarter_car", c=[1400, 2800, 5600])
    >>> parameter_study("tyre", T=[-200, -300, -600])

    Exactly one parameter is given as a list; the others default to the handout's
    values. Returns the matplotlib figure (two panels).
    """
    import matplotlib.pyplot as plt

    if model not in _STUDY_DEFAULTS:
        raise ValueError(f"model must be one of {sorted(_STUDY_DEFAULTS)}, got {model!r}")
    defaults = _STUDY_DEFAULTS[model]
    unknown = set(parameters) - set(defaults)
    if unknown:
        raise TypeError(f"{model} has no parameter(s) {sorted(unknown)}; it has {sorted(defaults)}")
    varied = [k for k, v in parameters.items() if isinstance(v, list | tuple | np.ndarray)]
    if len(varied) != 1:
        raise ValueError("give exactly one parameter as a list of values, e.g. L=[0.5, 2]; "
                         f"got {varied or 'none'}")
    name = varied[0]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.2))
    for k, value in enumerate(parameters[name]):
        p = {**defaults, **parameters, name: value}
        for ax, (t, y, label) in zip(axes, _study_curves(model, p, t_end), strict=True):
            ax.plot(t, y, color=f"C{k}", label=f"{name} = {value:g} {_UNITS[name]}".rstrip())
            ax.set_ylabel(label)
    fixed = ", ".join(f"{k} = {v:g}" for k, v in parameters.items() if k != name
                      and not isinstance(v, str))
    for ax in axes:
        ax.set_xlabel("t (s)")
        ax.grid(True)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{model.replace('_', ' ')}: effect of {name}" + (f" ({fixed})" if fixed else ""))
    fig.tight_layout()
    return fig
