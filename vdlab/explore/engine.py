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

Explorer is put together here from the parts in their own modules: its controls
(vdlab.explore.controls: sliders, choices, their values, the buttons' actions), its
solve (vdlab.explore.solving: the model's functions under run_student), its figure
(vdlab.explore.drawing) and its live link with the page (vdlab.explore.live: the
values sent during a drag, frames ahead, the rest after it). This module keeps the
checks of explorer()'s arguments, the box and its layout, and the constants the
parts read through Explorer (TIME_LIMIT, SETTLE).
"""

from __future__ import annotations

import asyncio
import base64
import collections
import functools
import inspect
import io
import math
import sys
import time
import uuid
import weakref
from collections.abc import Callable

import ipywidgets as widgets
from IPython import get_ipython

from vdlab import _validate, figures
from vdlab.explore import _canvas
from vdlab.explore.ahead import FramesAhead
from vdlab.explore.controls import Controls
from vdlab.explore.drawing import GHOST, Drawing, fit_limits, nice_limit
from vdlab.explore.live import LivePage, in_words
from vdlab.explore.solving import Solving
from vdlab.explore.spec import Model
from vdlab.parameters import Parameter
from vdlab.sandbox.student_code import TIME_LIMIT

__all__ = ["GHOST", "ExplorerBox", "check_function", "explorer", "fit_limits",
           "is_vdlab_reference", "nice_limit", "three_figures", "who_runs", "whose"]

# A frame may take TIME_LIMIT (student_code's); then the figure says what was stopped (a
# student's endless loop).
# While a slider moves, the axes keep their limits (and no frames are sent ahead); they
# grow this long after the last move.
SETTLE = 0.5  # [s]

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


def is_vdlab_reference(function: object) -> bool:
    """True for vdlab's own function: one of a vdlab module (vdlab.pendulum_eom, what
    use_or_reference hands back when the student's fails its check), a partial of one, or
    an exercise's reference. A student's function that passed use_or_reference comes back
    wrapped with functools.wraps, so it keeps the student's module: theirs."""
    func = _unwrapped(function)
    module = getattr(func, "__module__", None) or ""
    if module == "vdlab" or module.startswith("vdlab."):
        return True
    # an exercise's reference can only have come from vdlab.exercises once it is imported
    exercises = sys.modules.get("vdlab.exercises")
    return exercises is not None and any(
        func is ex.reference for ex in exercises.EXERCISES.values())


def whose(function: Callable, name: str = "function", html: bool = False) -> str:
    """"vdlab's reference quarter_2mass_eom" or "your my_eom": whose function runs, by
    its own name (``name`` if it has none, e.g. a callable object); ``html`` puts the
    name in <code>."""
    own = getattr(_unwrapped(function), "__name__", None)
    shown = own if isinstance(own, str) and own.isidentifier() else name
    if html:
        shown = f"<code>{shown}</code>"
    return f"vdlab's reference {shown}" if is_vdlab_reference(function) else f"your {shown}"


def who_runs(*functions: Callable | None) -> str:
    """The words for the time limit's message: whose functions the solve calls, e.g.
    "Your function my_eom or vdlab's reference quarter_2mass_eom"; "The solve" if none."""
    given = [f for f in functions if f is not None]
    if not given:
        return "The solve"
    text = " or ".join(whose(f).replace("your ", "your function ", 1) for f in given)
    return text[0].upper() + text[1:] if text.startswith("your") else text


def three_figures(value: float) -> str:
    """A result as the explorers say it (the line above the figure, read aloud): three
    significant figures and no exponent, "3.49", "0.0123", "12.0", "1230"."""
    if not math.isfinite(value) or value == 0:
        return f"{value:g}"
    digits = 2 - math.floor(math.log10(abs(value)))
    rounded = round(value, digits)
    if abs(rounded) >= 10 ** (3 - digits):  # 9.996 rounds up to 10.0: one decimal fewer
        digits -= 1
        rounded = round(value, digits)
    return f"{rounded:.{max(digits, 0)}f}"


def _unwrapped(function: object) -> object:
    while isinstance(function, functools.partial):
        function = function.func
    return function


def check_model(model: object, names: list[str] | None = None) -> Model:
    """explorer()'s model: a Model (vdlab.explore.explorer also takes the ``names`` of the
    course's models, as parameter_study does: vdlab.explore.study resolves them)."""
    if not isinstance(model, Model):
        also = f" (or the name of one of the course's, {names})" if names else ""
        raise TypeError(f"explorer takes a vdlab.explore.Model{also}, got model = "
                        f"{_validate.show(model)}")
    return model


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


# ----------------------------------------------------------------------------- engine
class Explorer(Controls, Solving, Drawing, LivePage):
    """Sliders and choices -> model.solve -> the curves' data -> a live frame."""

    def __init__(self, model: Model, values: dict, scale: float):
        self.model = model
        self.fixed = values  # every SI value; the sliders' and choices' are read live
        self._setup_controls(model, values)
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

        self._setup_figure(model, values["t_end"], scale)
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
        for choice in self.choices.values():  # the page makes each a radio group
            choice.add_class("vdlab-choice")
            choice.add_class(f"{self.canvas.slider_class}-choice")
        self.canvas.on_msg(self._on_live)
        for control in self.controls.values():
            control.observe(self._on_change, names="value")

    # This module's TIME_LIMIT and SETTLE, read at each use by the parts (the tests and
    # benchmarks/browser.py --set change them here)
    @property
    def _time_limit(self) -> float:
        return TIME_LIMIT

    @property
    def _settle_delay(self) -> float:
        return SETTLE

    @property
    def ahead(self) -> int:
        """How many frames have been sent ahead (vdlab.explore.ahead)."""
        return self.frames_ahead.count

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
        self.redraw(moving, answered, in_words(summary, self.error))

    def close(self) -> None:
        """Close every widget of this explorer (the kernel then frees its figure)."""
        self.frames_ahead.stop()
        if self._settling is not None:
            self._settling.cancel()
        for w in [*self.controls.values(), self.canvas]:
            close_tree(w)


# ----------------------------------------------------------------------------- box
def _button(description: str, on_click: Callable[[], None], **kwargs) -> widgets.Button:
    button = widgets.Button(description=description, layout=widgets.Layout(width="100px"),
                            **kwargs)
    button.on_click(lambda _b: on_click())
    return button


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
    model = check_model(model)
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
