"""The explorer's figure: its panels, the curves' data, the frame sent to the page.

Axes limits stay still while you drag: they grow (never shrink) when a curve leaves them,
in rare jumps to round numbers (fit_limits); "autoscale" fits every frame instead. Only
when limits or size change is the still part of the figure drawn again
(_canvas.Backgrounds).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from vdlab.explore import _canvas
from vdlab.explore.live import in_words
from vdlab.explore.spec import Line, Model, Panel

__all__ = ["GHOST", "MESSAGE_STYLE", "Drawing", "fit_limits", "nice_limit"]

GHOST = {"color": "0.6", "alpha": 0.5, "lw": 1.0}
# An error drawn on the figure: a dark vermilion at 5.5:1 on its white box (the palette's
# #D55E00 is 3.87:1, under the 4.5:1 text needs); the words also go to the status line.
MESSAGE_STYLE = {"ha": "center", "va": "center", "fontsize": 11, "color": "#B34700",
                 "wrap": True, "bbox": {"fc": "white", "ec": "#B34700"}}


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


def _line_data(result: dict | None, line: Line) -> tuple:
    if result is None or result.get(line.y) is None:
        return [], []
    return result[line.x], result[line.y]


class Drawing:
    """The figure of an Explorer (vdlab.explore.engine), which keeps the state these
    methods use."""

    def _setup_figure(self, model: Model, t_end: float, scale: float) -> None:
        """The figure, a panel per ``model.panels``, and the message text on it."""
        self.fig = Figure(figsize=(9.6, model.height), dpi=72 * scale)
        widths = [p.width for p in model.panels]
        axes = self.fig.subplots(1, len(widths), gridspec_kw={"width_ratios": widths},
                                 squeeze=False)[0]
        twins = any(p.twin is not None for p in model.panels)  # room for a right-hand axis
        self.fig.subplots_adjust(left=0.07, right=0.98, bottom=0.17, top=0.9,
                                 wspace=0.65 if twins else 0.45)
        self._panels = [self._setup_panel(ax, p, t_end)
                        for ax, p in zip(axes, model.panels, strict=True)]
        self.initial_limits = [(ax, ax.get_xlim(), ax.get_ylim()) for ax in self.fig.axes]
        self.message = self.fig.text(0.5, 0.5, "", animated=True, **MESSAGE_STYLE)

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

    def redraw(self, moving: bool = False, answered: int | None = None,
               summary: str | None = None) -> None:
        """Draw the current result again (pins, autoscale, reset): no new solve."""
        shown = self._show(self.result, self.error)
        if shown != self.error:  # a custom panel could not draw the result: said in words too
            self.result, self.error = None, shown
            summary = in_words("", shown)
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
