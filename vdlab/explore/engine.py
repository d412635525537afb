"""The shared machinery: a Model (vdlab.explore.spec) -> sliders, figure, live frames.

A frame is made as soon as a slider's value arrives: solve, set the curves'
data, send the curves to the page (vdlab.explore._canvas). While a slider
moves, the page itself sends the sliders' values to the kernel and the next
request goes as soon as a frame comes back (at most two wait), so dragging fast
never queues stale solves and each frame shows the hand's latest position.
ipywidgets' own copy of the slider values arrives too, but later (it waits for
the kernel to go idle): it is only checked once the slider rests.

The page keeps every frame it has had, by the sliders' step numbers. Once a
pointer, a hand or a key has reached a slider, the kernel also uses its idle
time to send frames ahead (vdlab.explore.ahead, which says why). The page draws
a frame it has the moment the sliders reach its values, with no message at all;
a value it does not have goes to the kernel as above.

Axes limits stay still while you drag: they grow (never shrink) when a curve
leaves them, in rare jumps to round numbers. Tick "autoscale" to fit every
frame instead. Only when limits or size change is the still part of the figure
(axes, ticks, labels) drawn again, and then only the panels whose limits changed
(_canvas.Backgrounds). Pinned ghosts are drawn by the page, like the curves.
"""

from __future__ import annotations

import asyncio
import base64
import collections
import inspect
import io
import math
import time
import uuid
import weakref
from collections.abc import Callable, Mapping

import ipywidgets as widgets
import numpy as np
from IPython import get_ipython
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from vdlab import _validate, figures
from vdlab.explore import _canvas
from vdlab.explore.ahead import FramesAhead, step_number
from vdlab.explore.spec import Choice, Line, Model, Panel
from vdlab.parameters import Parameter
from vdlab.sandbox.student_code import TIME_LIMIT, StudentCodeError, raised, run_student

__all__ = ["GHOST", "ExplorerBox", "check_function", "explorer", "fit_limits", "nice_limit",
           "who_runs"]

# A frame may take TIME_LIMIT (student_code's); then the figure says what was stopped (a
# student's endless loop).
# While a slider moves, the axes keep their limits (and no frames are sent ahead); they
# grow this long after the last move.
SETTLE = 0.5  # [s]
GHOST = {"color": "0.6", "alpha": 0.5, "lw": 1.0}
MESSAGE_STYLE = {"ha": "center", "va": "center", "fontsize": 11, "color": "C3", "wrap": True,
                 "bbox": {"fc": "white", "ec": "C3"}}

# The live explorers by the notebook cell that made them, with the run of the cell (the
# request's message id): running a cell again closes the explorers its last run made, so
# re-running never piles up figures in the kernel, while one run may make several (a loop).
_BY_CELL: dict[str, tuple[str | None, list[weakref.ref]]] = {}
# Where the front end sends no cell id, the explorer made longest ago is closed once there
# are more than this many (each keeps about 2 MiB while its widgets are registered).
KEEP_WITHOUT_CELL = 10
_WITHOUT_CELL: collections.deque[weakref.ref] = collections.deque()


# ----------------------------------------------------------------------------- checks
def check_scale(scale: object) -> float:
    if isinstance(scale, bool) or not (isinstance(scale, int | float) and 0.5 <= scale <= 3):
        raise ValueError(f"scale must be a number from 0.5 to 3 (1 = normal size), got {scale!r}")
    return float(scale)


def check_function(eom: object, name: str, call: str, n_args: int) -> Callable:
    """A student's function, checked before the explorer is built.

    ``call`` is how the handout writes it, e.g. "pendulum_eom(t, z, g, L, b, m)".
    """
    if not callable(eom):
        raise TypeError(f"{name} must be a function like {call}, got {name} = {eom!r}")
    try:
        inspect.signature(eom).bind(*range(n_args))
    except TypeError as problem:
        raise TypeError(f"{name} must take the arguments {call}: {problem}") from None
    except ValueError:  # a builtin without a signature: let the first solve tell
        pass
    return eom


def who_runs(*functions: Callable | None) -> str:
    """The words for the time limit's message: the student's function if one is given."""
    given = [f for f in functions if f is not None]
    if not given:
        return "The solve"
    return "Your function " + " or ".join(getattr(f, "__name__", "eom") for f in given)


def check_t_end(model: Model, t_end: object) -> float:
    if "t_end" in model.parameters:
        return model.parameters["t_end"].check(t_end)
    return _validate.positive("t_end", t_end, "s")


def _check_initial(p: Parameter, value: object) -> float:
    """A slider's starting value: inside the physical range and the slider's range."""
    v = p.check(value)
    low, high, _step = p.slider
    if not low <= v <= high:
        unit = "" if p.unit == "-" else f" {p.unit}"
        raise ValueError(f"{p.name} = {value!r}{unit} is outside the explorer's slider range, "
                         f"{low:.4g} to {high:.4g}{unit}")
    return v


# ----------------------------------------------------------------------------- limits
def nice_limit(value: float) -> float:
    """The next 'nice' number (1, 2, 2.5, 5 x 10^k) at or above value."""
    if value <= 0 or not math.isfinite(value):
        return 1.0
    power = 10 ** math.floor(math.log10(value))
    for factor in (1, 2, 2.5, 5):
        if value <= factor * power:
            return factor * power
    return 10 * power


def fit_limits(ax, y: np.ndarray, autoscale: bool, symmetric: bool = False) -> None:
    """Make ax's y limits hold ``y``: they only grow, unless autoscale is on."""
    y = np.asarray(y, dtype=float)
    y = y[np.isfinite(y)]
    if y.size == 0:
        return
    lo, hi = float(y.min()), float(y.max())
    if symmetric:
        top = nice_limit(1.1 * max(abs(lo), abs(hi), 1e-9))
        want = (-top, top)
    else:
        # Round outwards to a grid, so growing limits move in rare jumps; a curve that
        # touches zero (a distance from the start) keeps zero as its limit.
        step = nice_limit(max(hi - lo, 1e-9) / 4)
        want = (0.0 if lo == 0 else step * math.floor(lo / step - 0.1),
                0.0 if hi == 0 else step * math.ceil(hi / step + 0.1))
    old = ax.get_ylim()
    new = want if autoscale else (min(old[0], want[0]), max(old[1], want[1]))
    if new != old:
        ax.set_ylim(*new)


# ----------------------------------------------------------------------------- widgets
def _decimals(step: float) -> int:
    return max(0, -math.floor(math.log10(step) + 1e-9))


def _round(value: float) -> float:
    return float(f"{value:.12g}")  # 30.000000000000004 degrees reads 30


def _label(p: Parameter) -> str:
    """'L (m)'; a pure number says so, 'B (-)', so every slider shows a unit."""
    return f"{p.name} (-)" if p.unit == "-" else p.label()


def _slider(p: Parameter, value: float) -> widgets.FloatSlider:
    low, high, step = (_round(p.to_display(v)) for v in p.slider)
    return widgets.FloatSlider(
        value=_round(p.to_display(value)), min=low, max=high, step=step,
        # the value syncs when the slider is let go; the drag itself reaches the kernel
        # through the live canvas (vdlab.explore._canvas), which is much cheaper
        description=_label(p), readout_format=f".{_decimals(step)}f", continuous_update=False,
        tooltip=p.meaning, style={"description_width": "110px"},
        layout=widgets.Layout(width="330px"))


def _choice(c: Choice, value: object) -> widgets.ToggleButtons:
    if value not in c.values:
        raise ValueError(f"{c.name} must be one of {list(c.values)}, got {c.name} = {value!r}")
    return widgets.ToggleButtons(options=list(c.options), value=value, description=c.label,
                                 style={"button_width": "90px", "description_width": "50px"})


def _button(description: str, on_click: Callable[[], None], **kwargs) -> widgets.Button:
    button = widgets.Button(description=description, layout=widgets.Layout(width="100px"),
                            **kwargs)
    button.on_click(lambda _b: on_click())
    return button


# ----------------------------------------------------------------------------- engine
class Explorer:
    """Sliders and choices -> model.solve -> the curves' data -> a live frame."""

    # The clock that tells whether a hand still drags (SETTLE); tests give their own, so
    # nothing they check depends on how fast the machine is.
    clock = staticmethod(time.monotonic)

    def __init__(self, model: Model, values: dict, scale: float):
        self.model = model
        self.fixed = values  # every SI value; the sliders' and choices' are read live
        self.sliders = {n: _slider(model.parameters[n], values[n]) for n in model.sliders}
        self.choices = {c.name: _choice(c, values[c.name]) for c in model.choices}
        self.defaults = {n: w.value for n, w in self.controls.items()}
        self.autoscale = False
        self.ghosts: list = []
        self.artists: dict = {}  # result key -> the Line2D of a standard panel
        self.result: dict | None = None
        self.error: str | None = None
        self.solves = self.frames = 0
        self._holding = False
        self._drawn_state: tuple = ()
        self._settling: asyncio.TimerHandle | None = None
        self._solved: dict = {}  # the values of the current result
        self._off: dict[str, str] = {}  # the controls disabled for them: name -> reason
        self._solved_key = ""     # and the page's name for them (_key)
        # Slider values the page sent that are newer than the sliders' own (which sync
        # only when let go), in display units; and when it last sent some [self.clock].
        self._page: dict[str, float] = {}
        self._live_at = -math.inf

        self.fig = Figure(figsize=(9.6, model.height), dpi=72 * scale)
        widths = [p.width for p in model.panels]
        axes = self.fig.subplots(1, len(widths), gridspec_kw={"width_ratios": widths},
                                 squeeze=False)[0]
        twins = any(p.twin is not None for p in model.panels)  # room for a right-hand axis
        self.fig.subplots_adjust(left=0.07, right=0.98, bottom=0.17, top=0.9,
                                 wspace=0.65 if twins else 0.45)
        self._panels = [self._setup_panel(ax, p, values["t_end"])
                        for ax, p in zip(axes, model.panels, strict=True)]
        self.initial_limits = [(ax, ax.get_xlim(), ax.get_ylim()) for ax in self.fig.axes]
        self.message = self.fig.text(0.5, 0.5, "", animated=True, **MESSAGE_STYLE)
        self.canvas = _canvas.attach(self.fig)
        self.frames_ahead = FramesAhead(
            self.canvas, self.sliders, key=self._key, display=self._display,
            # the controls off for the current values, as the model's disabled() said
            # (it is not called again here: _solve runs it, under run_student)
            disabled=lambda: self._off, rests_in=self._rests_in, make_frame=self._frame_ahead)
        self.backgrounds = _canvas.Backgrounds(self.fig)
        self.canvas.controls = dict(self.sliders)
        self.canvas.slider_class = f"vdlab-slider-{uuid.uuid4().hex[:12]}"
        for name, slider in self.sliders.items():
            slider.add_class(self.canvas.slider_class)
            slider.add_class(f"{self.canvas.slider_class}--{name}")
        self.canvas.on_msg(self._on_live)
        for control in self.controls.values():
            control.observe(self._on_change, names="value")

    @property
    def controls(self) -> dict:
        return {**self.sliders, **self.choices}

    @property
    def ahead(self) -> int:
        """How many frames have been sent ahead (vdlab.explore.ahead)."""
        return self.frames_ahead.count

    # -- panels -----------------------------------------------------------
    def _setup_panel(self, ax, panel: Panel, t_end: float) -> Callable[[dict | None, bool], None]:
        if panel.custom is not None:
            return self._setup_custom(ax, panel)
        parts = [(ax, panel)]
        if panel.twin is not None:
            parts.append((ax.twinx(), panel.twin))
        drawn = []
        for axis, p in parts:
            artists = [axis.plot([], [], label=line.label or None, animated=True,
                                 **line.style)[0] for line in p.lines]
            drawn.append((axis, p, artists))
            self.artists.update({line.y: a for line, a in zip(p.lines, artists, strict=True)})
            axis.set_ylim(*p.ylim)
            axis.set_ylabel(p.ylabel)
            if p.legend:
                axis.legend(loc=p.legend, fontsize=8)
        ax.set_xlim(0, t_end)
        ax.set_xlabel(panel.xlabel)
        ax.grid(True)

        def update(result: dict | None, autoscale: bool) -> None:
            for axis, p, artists in drawn:
                ys = []
                for line, artist in zip(p.lines, artists, strict=True):
                    x, y = _line_data(result, line)
                    artist.set_data(x, y)
                    ys.append(y)
                if result is not None:
                    fit_limits(axis, np.concatenate(ys), autoscale, p.symmetric)
        return update

    @staticmethod
    def _setup_custom(ax, panel: Panel) -> Callable[[dict | None, bool], str | None]:
        """A custom panel (perhaps a student's): set up now, where an error reaches the
        cell; its update runs under run_student and gives back what went wrong, if anything."""
        name = _name(panel.custom)
        what = f"The custom panel function {name}(ax) of Panel({panel.ylabel!r})"
        update = run_student(panel.custom, ax, limit=TIME_LIMIT, what=what)
        if not callable(update):
            raise TypeError(f"{what} must return its update(result, autoscale) function, "
                            f"got {update!r}")
        what = f"The update(result, autoscale) function {_name(update)} that {name}(ax) returned"

        def checked(result: dict | None, autoscale: bool) -> str | None:
            if result is None:
                return None
            return _call_model(update, result, autoscale, what=what)[1]
        return checked

    # -- events -----------------------------------------------------------
    def values(self) -> dict:
        """Every value the model's solve receives: SI, by name (a slider being dragged: the
        value the page sent last)."""
        return self._si(self._display())

    def _display(self) -> dict:
        """The sliders' values as shown (display units); a dragged one's as the page sent it."""
        return {name: self._page.get(name, s.value) for name, s in self.sliders.items()}

    def _si(self, display: dict) -> dict:
        v = dict(self.fixed)
        for name, value in display.items():  # (Parameter's own method, vdlab's code)
            v[name] = self.model.parameters[name].from_display(value)
        v.update({name: w.value for name, w in self.choices.items()})
        return v

    def _key(self, display: dict) -> str:
        """The page's name for a frame: each slider's step number, "L:12,b:3" (as the
        page's script writes it, rounding half up)."""
        return ",".join(f"{name}:{step_number(s, display[name])}"
                        for name, s in self.sliders.items())

    def _on_change(self, change=None) -> None:
        owner = None if change is None else change.get("owner")
        slider = next((n for n, s in self.sliders.items() if s is owner), None)
        if slider is not None:  # let go, a key, or Python: the slider's value is the newest
            self._page.pop(slider, None)
        elif owner is not None:  # a choice: frames sent ahead show the old one
            self.frames_ahead.new_gen()
        if self._holding:
            return
        if slider is not None and self._page_moving() and self._settle_later():
            return  # the page sent this move already (_on_live); checked when it rests
        self.update(moving=True)

    def _page_moving(self) -> bool:
        return self._rests_in() > 0

    def _rests_in(self) -> float:
        """Seconds until the hand counts as resting, SETTLE after the page's last move."""
        return SETTLE - (self.clock() - self._live_at)

    def _on_live(self, _widget, content: object, _buffers=None) -> None:
        """The page's request: the sliders' values during a move; a frame answers it."""
        if not isinstance(content, dict):
            return
        seen = content.get("seen")
        if isinstance(seen, int) and not isinstance(seen, bool):  # frames ahead it has had
            self.frames_ahead.page_has(seen)
        if content.get("type") == "touch":  # a pointer, a hand or a key reached a slider
            if content.get("name") in self.sliders:
                self.frames_ahead.touch(content["name"], fresh=content.get("fresh") is True,
                                        current=self._solved_key)
            return
        if content.get("type") != "values":
            return
        self._live_at = self.clock()
        sent = content.get("values")
        before, page = self._display(), {}
        for name, value in (sent.items() if isinstance(sent, dict) else ()):
            slider = self.sliders.get(name)
            if slider is not None and isinstance(value, int | float) and \
                    not isinstance(value, bool) and slider.min <= value <= slider.max:
                if value != slider.value:
                    page[name] = float(value)
        self._page = page
        now = self._display()
        moved = [n for n in self.sliders if now[n] != before[n]]
        if moved:  # frames ahead follow the hand, in the direction it moves
            self.frames_ahead.moved(moved[0], up=now[moved[0]] > before[moved[0]])
        seq = content.get("seq")
        seq = seq if isinstance(seq, int) and not isinstance(seq, bool) else None
        try:
            self.update(moving=True, answered=seq)
        finally:  # answered even if the solve was interrupted: the page stops waiting
            if seq is not None and seq > self.canvas.answered:
                self.canvas.answered = seq

    def update(self, moving: bool = False, answered: int | None = None) -> None:
        """Solve for the current values and send the frame.

        ``moving``: a slider is being dragged, so new limits wait until it rests.
        ``answered``: the number of the page's request (_on_live) this frame answers.
        """
        display = self._display()
        values = self._si(display)
        self._solved, self._solved_key = values, self._key(display)
        self.solves += 1
        start = time.perf_counter()
        self.result, self.error, summary, off = self._solve(values)
        self.frames_ahead.solve_time = time.perf_counter() - start
        self._set_disabled(off)
        self.redraw(moving, answered, summary)

    def _solve(self, values: dict) -> tuple[dict | None, str | None, str, dict[str, str]]:
        """The model's result for ``values`` (or the error that stopped it), its summary
        and the controls that do not apply (name -> reason).

        Each of the model's functions may be a student's code: whatever one does (an
        error, exit(), an endless loop), the figure says which and what, and the kernel
        runs on."""
        off, error = self._disabled(values)
        if error is not None:
            return None, error, "", {}
        try:
            result = run_student(self.model.solve, values, limit=TIME_LIMIT,
                                 what=self.model.what)
        except Exception as problem:  # (run_student turns everything else into one)
            return None, _explain(problem), "", off
        summary, error = self._summary(values, result)
        if error is not None:
            return None, error, "", off
        return result, None, summary, off

    def _disabled(self, values: dict) -> tuple[dict[str, str], str | None]:
        disabled = self.model.disabled
        if disabled is None:
            return {}, None
        what = f"The model's disabled function {_name(disabled)}(values)"
        off, error = _call_model(disabled, values, what=what)
        if error is None and not (isinstance(off, Mapping) and all(
                isinstance(n, str) and isinstance(r, str) for n, r in off.items())):
            off, error = None, (f"{what} must return a dict {{control name: reason}} of "
                                f"strs (empty if every control applies), got {off!r}")
        return dict(off or {}), error

    def _summary(self, values: dict, result: dict) -> tuple[str, str | None]:
        summary = self.model.summary
        if summary is None:
            return "", None
        what = f"The model's summary function {_name(summary)}(values, result)"
        line, error = _call_model(summary, values, result, what=what)
        if error is None and not isinstance(line, str):
            line, error = None, f"{what} must return a str (one line of HTML), got {line!r}"
        return line or "", error

    @property
    def summary(self) -> str:
        """The HTML line above the figure: the model's summary of the current result."""
        return self.canvas.summary

    def redraw(self, moving: bool = False, answered: int | None = None,
               summary: str | None = None) -> None:
        """Draw the current result again (pins, autoscale, reset): no new solve."""
        shown = self._show(self.result, self.error)
        if shown != self.error:  # a custom panel could not draw the result
            self.result, self.error = None, shown
        limits = tuple((ax.get_xlim(), ax.get_ylim()) for ax in self.fig.axes)
        state = (limits, tuple(self.fig.bbox.size))
        background = None
        if state != self._drawn_state:
            if moving and state[1:] == self._drawn_state[1:] and self._settle_later():
                # Drawing the axes again costs far more than a frame: while the hand
                # moves the axes stay still (curves may leave them for a moment)
                for ax, (xlim, ylim) in zip(self.fig.axes, self._drawn_state[0], strict=True):
                    ax.set_xlim(*xlim)
                    ax.set_ylim(*ylim)
            else:
                background = self.backgrounds.png(state)
                self._drawn_state = state
                self.frames_ahead.new_gen()
        _canvas.send_frame(self.canvas, self.fig, background, answered, summary,
                           self._solved_key, self.frames_ahead.gen)
        self.frames_ahead.shown(self._solved_key)
        self.frames += 1
        self.frames_ahead.plan()

    def _show(self, result: dict | None, error: str | None) -> str | None:
        """Put a result (or the error that stopped it) into the live artists; the error
        now on the figure (a custom panel's own if it could not draw the result)."""
        for update in self._panels:
            problem = update(result, self.autoscale)
            if problem is not None:
                result, error = None, problem
                break
        if result is None:  # no stale curves next to the message, custom panels' too
            for artist in _canvas.live_artists(self.fig):
                if isinstance(artist, Line2D) and artist not in self.ghosts:
                    artist.set_data([], [])
        self.message.set_text("" if error is None else f"Cannot show these values:\n{error}")
        return error

    # -- frames ahead (vdlab.explore.ahead sends them) ----------------------
    def _frame_ahead(self, display: dict, key: str) -> tuple[dict, bytes]:
        """The frame for other slider values, on the axes the page has; the figure shows
        the current result again afterwards."""
        result, error, summary, _off = self._solve(self._si(display))
        shown = [(a, a.get_data() if isinstance(a, Line2D) else
                  (a.get_text(), a.get_position())) for a in _canvas.live_artists(self.fig)]
        limits = [(ax, ax.get_xlim(), ax.get_ylim()) for ax in self.fig.axes]
        try:
            self._show(result, error)
            for ax, xlim, ylim in limits:
                if ax.get_xlim() != xlim:
                    ax.set_xlim(*xlim)
                if ax.get_ylim() != ylim:
                    ax.set_ylim(*ylim)
            return _canvas.frame_ahead(self.fig, key, summary)
        finally:
            for artist, state in shown:
                if isinstance(artist, Line2D):
                    artist.set_data(*state)
                else:
                    artist.set_text(state[0])
                    artist.set_position(state[1])

    def _settle_later(self) -> bool:
        """Grow the axes SETTLE s after the last move; False outside a running kernel."""
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # no event loop (a script, the tests): grow at once
            return False
        if self._settling is not None:
            self._settling.cancel()
        self._settling = loop.call_later(SETTLE, self._settle)
        return True

    def _settle(self) -> None:
        """The slider rests: solve once more if its last value never came live, grow the axes."""
        self._settling = None
        if self._page_moving() and self._settle_later():
            return  # the hand still moves the slider: the axes wait
        if self.values() != self._solved:
            self.update()
        else:
            self.redraw()

    def _set_disabled(self, off: dict[str, str]) -> None:
        self._off = off
        for name, control in self.controls.items():
            control.disabled = name in off
            if name in self.sliders:
                control.tooltip = off.get(name, self.model.parameters[name].meaning)

    # -- buttons ----------------------------------------------------------
    def reset(self) -> None:
        self._page = {}
        self._holding = True  # one solve for all the controls put back
        try:
            for name, value in self.defaults.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        for ax, xlim, ylim in self.initial_limits:
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
        self.update()

    def pin(self) -> None:
        # Ghosts are live artists the page draws under the curves: pinning draws no axes
        for artist in _canvas.live_artists(self.fig):
            if (hasattr(artist, "get_xydata") and len(artist.get_xdata()) > 1
                    and artist not in self.ghosts):
                (ghost,) = artist.axes.plot(*artist.get_data(), animated=True,
                                            zorder=artist.get_zorder() - 0.5, **GHOST)
                self.ghosts.append(ghost)
        self.frames_ahead.new_gen()  # frames sent ahead have no ghosts
        self.redraw()

    def clear(self) -> None:
        for ghost in self.ghosts:
            ghost.remove()
        self.ghosts = []
        self.frames_ahead.new_gen()
        self.redraw()

    def set_autoscale(self, on: bool) -> None:
        self.autoscale = bool(on)
        self.redraw()

    def close(self) -> None:
        """Close every widget of this explorer (the kernel then frees its figure)."""
        self.frames_ahead.stop()
        if self._settling is not None:
            self._settling.cancel()
        for w in [*self.controls.values(), self.canvas]:
            close_tree(w)


def _line_data(result: dict | None, line: Line) -> tuple:
    if result is None or result.get(line.y) is None:
        return [], []
    return result[line.x], result[line.y]


def _name(function: Callable) -> str:
    return getattr(function, "__name__", type(function).__name__)


def _call_model(function: Callable, *args, what: str) -> tuple[object, str | None]:
    """(the value, None), or (None, what went wrong) for one of a model's own functions
    (``summary``, ``disabled``, a custom panel's update): each may be a student's, so
    whatever it does the explorer shows the message, naming ``what``, and goes on."""
    try:
        return run_student(function, *args, limit=TIME_LIMIT, what=what), None
    except StudentCodeError as problem:
        return None, str(problem)
    except Exception as problem:  # (run_student turns everything else into one)
        return None, raised(what, problem)


def _explain(problem: Exception) -> str:
    text = str(problem) or type(problem).__name__
    if isinstance(problem, ValueError) and "read-only" in text:
        return _validate.ALIASING_MESSAGE  # numpy's words for a write into z
    plain = ValueError | TypeError | RuntimeError | StudentCodeError
    return text if isinstance(problem, plain) else \
        f"{type(problem).__name__}: {text}"


class ExplorerBox(widgets.VBox):
    """The explorer's top-level widget: a VBox that also offers a PNG of its figure.

    JupyterLab and Voila show the live widget; a static HTML export (no widget
    manager) falls back to the PNG, so a posted page shows the default state.
    """

    def __init__(self, explorer: Explorer, children: list):
        super().__init__(children)
        self.explorer = explorer  # for tests and for the curious: box.explorer.result

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        if bundle is not None:
            with io.BytesIO() as png:
                self.explorer.fig.savefig(png, format="png")  # saving draws the live artists
                bundle["image/png"] = base64.b64encode(png.getvalue()).decode("ascii")
            # the picture's words, where nbconvert's templates look (vdlab/templates)
            return bundle, {"image/png": {"alt": figures.alt_text(self.explorer.fig)}}
        return bundle

    def close(self) -> None:
        self.explorer.close()
        for row in self.children:
            close_tree(row)
        _close_parts(self)
        super().close()


def close_tree(widget: widgets.Widget) -> None:
    """Close a widget, its children and the Layout and Style widgets each one has (ipywidgets
    registers those too: left open, 25 to 39 of them stayed behind per explorer)."""
    for child in getattr(widget, "children", ()):
        close_tree(child)
    _close_parts(widget)
    widget.close()


def _close_parts(widget: widgets.Widget) -> None:
    for part in (getattr(widget, "layout", None), getattr(widget, "style", None)):
        if isinstance(part, widgets.Widget):
            part.close()


def _layout(e: Explorer, title: str, scale: float) -> ExplorerBox:
    auto = widgets.Checkbox(value=False, description="autoscale", indent=False,
                            layout=widgets.Layout(width="100px"))
    auto.observe(lambda change: e.set_autoscale(change["new"]), names="value")
    buttons = widgets.HBox([
        _button("Reset", e.reset, icon="undo"),
        _button("Pin", e.pin, icon="thumb-tack",
                tooltip="keep the current curves as faded ghosts to compare"),
        _button("Clear pins", e.clear), auto])
    controls = list(e.sliders.values())
    rows = [widgets.HTML(f"<b>{title}</b>")]
    rows += [widgets.HBox(controls[i:i + 3]) for i in range(0, len(controls), 3)]
    if e.choices:
        rows.append(widgets.HBox(list(e.choices.values())))
    rows += [buttons, e.canvas]
    if scale != 1:  # projector mode: larger text for the controls too
        rows.insert(0, widgets.HTML(
            f"<style>.vdlab-large .widget-label, .vdlab-large .widget-readout, "
            f".vdlab-large button, .vdlab-large .widget-html-content "
            f"{{font-size: {100 * scale:.0f}% !important}}</style>"))
    box = ExplorerBox(e, rows)
    if scale != 1:
        box.add_class("vdlab-large")
    return box


def _cell_id() -> str | None:
    """The notebook cell being run (JupyterLab and nbclient send its id), if any."""
    shell = get_ipython()
    header = getattr(shell, "parent_header", None) or {}
    return (header.get("metadata") or {}).get("cellId")


def _run_id() -> str | None:
    """Which run of the cell this is: the id of the request that runs it, if any."""
    parent = getattr(get_ipython(), "parent_header", None) or {}
    return (parent.get("header") or {}).get("msg_id")


def explorer(model: Model, *, scale: float = 1.0, t_end: float | None = None,
             **values: object) -> ExplorerBox:
    """A live explorer of ``model``: its sliders, choices, Reset, Pin and the figure.

    ``values`` start the sliders (SI units, checked against the parameter table
    and the slider's range) or set parameters that have no slider. ``scale``
    > 1 makes the figure and the controls larger for a projector.
    """
    scale = check_scale(scale)
    choices = {c.name: c for c in model.choices}
    unknown = set(values) - set(model.parameters) - set(choices)
    if unknown:
        raise TypeError(f"{model.name} has no parameter(s) {sorted(unknown)}; it has "
                        f"{[*model.parameters, *choices]}")
    start = {**model.parameters.defaults(), **{c.name: c.default for c in model.choices}}
    for name, value in values.items():
        if name in choices:
            start[name] = value  # checked when its control is made
        elif name in model.sliders:
            start[name] = _check_initial(model.parameters[name], value)
        else:
            start[name] = model.parameters[name].check(value)
    default_t_end = start.get("t_end", 10.0)
    start["t_end"] = check_t_end(model, default_t_end if t_end is None else t_end)
    e = Explorer(model, start, scale)
    box = _layout(e, model.title, scale)
    cell = _cell_id()
    if cell is not None:
        run = _run_id()
        last_run, made = _BY_CELL.get(cell, (None, []))
        if run is None or run != last_run:  # a new run of the cell: close what the last made
            for ref in made:
                if ref() is not None:
                    ref().close()
            made = []
        _BY_CELL[cell] = (run, [*made, weakref.ref(box)])
    elif get_ipython() is not None:  # (a script or a test keeps what it makes)
        _WITHOUT_CELL.append(weakref.ref(box))
        while len(_WITHOUT_CELL) > KEEP_WITHOUT_CELL:
            old = _WITHOUT_CELL.popleft()()
            if old is not None:
                old.close()
    e.update()  # the first frame, also what a static export shows
    return box
