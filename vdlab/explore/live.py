"""The live page link: the sliders' values the page sends while a hand drags
(vdlab.explore._canvas), the frames made ahead (vdlab.explore.ahead.FramesAhead sends
them), and what happens once the hand rests (SETTLE in vdlab.explore.engine).
"""

from __future__ import annotations

import asyncio
import html
import time

from matplotlib.lines import Line2D

from vdlab.explore import _canvas

__all__ = ["LivePage", "in_words"]


def in_words(summary: str, error: str | None) -> str:
    """The line above the figure: the model's summary of the run, or what stopped it. The
    page's script reads it aloud once a slider rests, an error (marked by its class)
    assertively: the figure also draws the error, but pixels are not words."""
    if error is None:
        return summary
    return f'<span class="vdlab-live-error">Cannot show these values: {html.escape(error)}</span>'


class LivePage:
    """The page's side of an Explorer (vdlab.explore.engine), which keeps the state these
    methods use; the hand rests ``self._settle_delay`` s (engine.SETTLE, read at each
    use) after the page's last move."""

    # The clock that tells whether a hand still drags (SETTLE); tests give their own, so
    # nothing they check depends on how fast the machine is.
    clock = staticmethod(time.monotonic)

    def _page_moving(self) -> bool:
        return self._rests_in() > 0

    def _rests_in(self) -> float:
        """Seconds until the hand counts as resting, SETTLE after the page's last move."""
        return self._settle_delay - (self.clock() - self._live_at)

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

    # -- frames ahead (vdlab.explore.ahead sends them) ----------------------
    def _frame_ahead(self, display: dict, key: str) -> tuple[dict, bytes]:
        """The frame for other slider values, on the axes the page has; the figure shows
        the current result again afterwards."""
        result, error, summary, _off = self._solve(self._si(display))
        summary = in_words(summary, error)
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
        self._settling = loop.call_later(self._settle_delay, self._settle)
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
