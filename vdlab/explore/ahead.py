"""Frames ahead: the kernel's idle time fills the page's store of frames.

Why this exists. Without it every frame of a drag is a round trip to the kernel,
and JupyterLab's first ("cold") drag over values that have no frame yet drew
only 16-44 frames/s on the course's 2-core machine (benchmarks/browser.py; the
closing notes of issues 11 and 16, ``issues stops``). With it the page usually
already has the frame when the slider reaches a value and draws it with no
message at all.

What it does. The page keeps every frame it has had, by the sliders' step
numbers ("L:12,b:3"). Once a pointer, a hand or a key has reached a slider, the
kernel uses its idle time (never while a hand drags: on two cores that took the
CPU the browser needed) to send the frames for the values next to that slider's,
and one or two steps of every other slider, nearest first. At most a window of
them is on its way at a time, so over a slow link the frames the page asks for
never queue behind megabytes of frames ahead; the page says how many it has had.

The explorer (vdlab.explore.engine) owns one FramesAhead and tells it what
happens: a touch, a move, a frame shown, a new background. It hands over, as
functions, what only it knows: the sliders' values, a frame's key, how long
until the hand rests and how to draw a frame for other values.
"""

from __future__ import annotations

import asyncio
import collections
import contextlib
import math
import time
from collections.abc import Callable

import ipywidgets as widgets

from vdlab.explore import _canvas

__all__ = ["AHEAD_BATCH", "AHEAD_OTHERS", "AHEAD_SLOW", "AHEAD_STEPS", "AHEAD_WINDOW",
           "FramesAhead", "forward_first", "step_number"]

# Frames sent ahead while the sliders rest: this many steps each side of the slider a
# pointer, a hand or a key last reached, and of each other slider (a key press); none if
# a solve takes longer than AHEAD_SLOW (a slow function of a student's). None while a
# hand drags: on a 2-core machine they took the CPU the browser needed (measured: fewer
# frames per second, not more); the page then asks for what it does not have.
AHEAD_STEPS = 20
AHEAD_OTHERS = 2
AHEAD_SLOW = 0.05  # [s]
# At most this many frames ahead on their way: over a slow link (a JupyterHub from home)
# the frames the page asks for must not queue behind megabytes of frames ahead. The page
# says how many it has had every AHEAD_WINDOW // 2 frames and in each request.
AHEAD_WINDOW = 64
# Frames ahead made within this time travel in one message (each message costs the
# Jupyter server and the page about as much as drawing a frame).
AHEAD_BATCH = 0.01  # [s]


class FramesAhead:
    """The frames ahead of one explorer: which to send, when, and how many are on their way.

    ``key(display)`` names a frame as the page does; ``display()`` gives the sliders'
    values now (display units); ``disabled()`` the sliders not in use for the current
    result; ``rests_in()`` the seconds until the hand counts as resting (<= 0: it
    rests); ``make_frame(display, key)`` draws the frame for other values.
    """

    def __init__(self, canvas: _canvas.LiveCanvas, sliders: dict[str, widgets.FloatSlider], *,
                 key: Callable[[dict], str], display: Callable[[], dict],
                 disabled: Callable[[], dict], rests_in: Callable[[], float],
                 make_frame: Callable[[dict, str], tuple[dict, bytes]]):
        self.canvas, self.sliders = canvas, sliders
        self._key, self._display, self._disabled = key, display, disabled
        self._rests_in, self._make_frame = rests_in, make_frame
        # The slider last reached, the direction it last moved, the values still to send
        # (display units), the keys the page has for this background (gen).
        self.touched: str | None = None
        self.direction = 1
        self.queue: collections.deque[dict] = collections.deque()
        self.sent: set[str] = set()
        self.next: asyncio.Handle | None = None
        self.gen = 0
        self.solve_time = 0.0  # [s] the last solve's (the explorer sets it)
        self.count = 0  # frames sent ahead
        self.seen = 0  # of those, how many the page said it has had

    # -- what the explorer tells it ------------------------------------------
    def new_gen(self) -> None:
        """The page's frames are stale (a new background or choice): start again."""
        self.gen += 1
        self.sent = set()

    def shown(self, key: str) -> None:
        """The page has been sent the frame ``key`` (a live frame)."""
        self.sent.add(key)

    def page_has(self, seen: int) -> None:
        """The page says it has had ``seen`` frames ahead: the window may open again."""
        self.seen = max(self.seen, min(seen, self.count))
        self.resume()

    def touch(self, name: str, fresh: bool, current: str) -> None:
        """A pointer, a hand or a key reached slider ``name``; ``fresh``: a page that has
        none of the frames ahead (reloaded, or a second view) besides ``current``."""
        self.touched = name
        self.seen = self.count  # a page is there now: a fresh window
        if fresh:
            self.sent = {current}
        self.plan()

    def moved(self, name: str, up: bool) -> None:
        """The hand moved slider ``name``: the frames ahead follow it, its way first."""
        self.touched = name
        self.direction = 1 if up else -1

    def stop(self) -> None:
        self.queue.clear()
        if self.next is not None:
            self.next.cancel()

    # -- the protocol ------------------------------------------------------
    def plan(self) -> None:
        """Queue the values next to the current ones, nearest first: the slider in hand
        two steps the way it last moved for each step back, every other slider one and
        two steps each way (a key press); then send them a batch per loop turn."""
        self.queue.clear()
        if self.touched is None or self.solve_time > AHEAD_SLOW:
            return
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:  # a script or a test: nothing is waiting for frames
            return
        if self.next is not None:
            self.next.cancel()
            self.next = None
        wait = self._rests_in()
        if wait > 0:  # a hand drags: plan when it rests
            self.next = loop.call_later(wait, self.plan)
            return
        base = self._display()
        off = self._disabled()

        def queue(name: str, offset: int) -> None:
            s = self.sliders[name]
            k = step_number(s, base[name]) + offset
            if name not in off and 0 <= k <= step_number(s, s.max):
                self.queue.append({**base, name: _step_value(s, k)})

        others = [name for name in self.sliders if name != self.touched]
        for i, offset in enumerate(forward_first(AHEAD_STEPS)):
            queue(self.touched, self.direction * offset)
            if i in (2, 5):  # after the hand's nearest three and six
                for name in others:
                    for step in (1, -1) if i == 2 else (2, -2):
                        if abs(step) <= AHEAD_OTHERS:
                            queue(name, step)
        if self.queue and self.next is None:
            self.next = loop.call_soon(self.send)

    def resume(self) -> None:
        """The page has had more frames: go on if the window had stopped the frames ahead."""
        if self.queue and self.next is None:
            with contextlib.suppress(RuntimeError):  # no event loop: nothing to resume
                self.next = asyncio.get_running_loop().call_soon(self.send)

    def send(self) -> None:
        """Send the next frames ahead that the page does not have, those made within
        AHEAD_BATCH in one message; then let the event loop turn, so a message from the
        page waits for at most that long. Stops while AHEAD_WINDOW frames are on their
        way (resume goes on)."""
        self.next = None
        if self._rests_in() > 0:
            self.plan()  # a hand drags: plan again when it rests
            return
        start, batch = time.perf_counter(), []
        while self.queue and self.count - self.seen < AHEAD_WINDOW and \
                (not batch or time.perf_counter() - start < AHEAD_BATCH):
            display = self.queue.popleft()
            key = self._key(display)
            if key in self.sent:
                continue
            batch.append(self._make_frame(display, key))
            self.sent.add(key)
            self.count += 1
        if batch:
            _canvas.send_ahead(self.canvas, batch, self.gen, number=self.count,
                               ack_every=AHEAD_WINDOW // 2)
        if self.count - self.seen < AHEAD_WINDOW:
            self.resume()


def forward_first(reach: int) -> list[int]:
    """Step offsets 1..reach each way, two forward for each one back: 1, 2, -1, 3, 4, -2..."""
    forward, back = list(range(1, reach + 1)), list(range(-1, -reach - 1, -1))
    out = []
    while forward or back:
        out += forward[:2] + back[:1]
        forward, back = forward[2:], back[1:]
    return out


def step_number(slider: widgets.FloatSlider, value: float) -> int:
    """A slider value's step number from the slider's minimum (rounding half up, as the
    page's script does): the page keeps its frames by these."""
    return math.floor((value - slider.min) / slider.step + 0.5)


def _step_value(slider: widgets.FloatSlider, k: int) -> float:
    """The value of step ``k``, written as the slider shows it (30.000000000000004 -> 30)."""
    return float(f"{slider.min + k * slider.step:.12g}")
