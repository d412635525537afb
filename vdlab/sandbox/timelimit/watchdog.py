"""The fallback in other threads and on Windows, where Python allows no signal handler;
and the backstop behind the timer signal in the main thread.

A trace function is on from the start: it only looks at the clock on each call
of a Python function (that doubles the cost of a solve that calls many small
Python functions). One watchdog thread serves every such limit: at the
deadline it makes the exception happen in that thread at its next check
(PyThreadState_SetAsyncExc, as a signal would), and again while the hooks alone
do not stop the code. A long call into C (``time.sleep``, a large numpy
operation) ends before the code can be stopped.

The backstop (BACKSTOP) watches the main thread's limits, which the timer signal
stops: if the code has switched that off (its own SIGALRM handler, the timer
cancelled or set anew, the signal blocked), nothing has stopped it GRACE s after
its deadline, and the backstop kicks it as the watchdog does, saying what it did.
It costs nothing while the code is in time: no trace function, a sleeping thread.
"""

from __future__ import annotations

import contextlib
import ctypes
import sys
import threading
import time

from vdlab.sandbox.timelimit import limits

__all__ = ["BACKSTOP", "WATCHDOG", "raise_in_thread"]

REPEAT = 0.1  # [s] after the deadline, the watchdog looks again this often
GRACE = 0.25  # [s] after a deadline the timer signal did not act on: the backstop kicks
STUBBORN = 0.5  # [s] past the limit, the watchdog's kicks come whatever the hooks do


class _Kick(limits.StudentCodeTimeout):
    """The exception the watchdog makes happen in a thread (each limit has its own
    subclass: CPython creates it without arguments, in that thread). Arriving there, it
    also turns the hooks on again, since CPython turned them off when they last raised."""

    limiter: limits.Limit

    def __init__(self) -> None:
        limit = type(self).limiter
        limit.pending = False
        with contextlib.suppress(ValueError):  # (no caller frame: nothing to watch)
            limits.arm(limit, sys._getframe(1))
        super().__init__(limit.what, limit.seconds, time.perf_counter() - limit.start,
                         limiter=limit)
        limit.raised += 1


def _send(limit: limits.Limit) -> bool:
    """Make limit's _Kick happen in its thread where that thread next checks for one
    (CPython checks at calls and loops). Sent only while that thread runs the student's
    own code; a kick still on its way when the block ends is taken in ``end``
    (CPython cannot take one back safely)."""
    if limit.pending and time.perf_counter() < limit.sent_at + STUBBORN:
        return False  # one is on its way (a new one would replace it), unless it was lost
    frame = sys._current_frames().get(limit.thread)
    watched = [*WATCHDOG.limits, *BACKSTOP.limits]
    if frame is None or any(frame is other.entry for other in watched
                            if other.thread == limit.thread) \
            or not limits.interruptible(frame, limit) \
            or limits.is_library_code(frame.f_code.co_filename):
        return False
    limit.pending, limit.sent_at = True, time.perf_counter()  # (before it can arrive)
    # (no Python call from the check to here: the thread cannot run in between)
    if _set_async_exc(ctypes.c_ulong(limit.thread), ctypes.py_object(limit.kick)) != 1:
        limit.pending = False
        return False
    return True


try:
    _set_async_exc = ctypes.pythonapi.PyThreadState_SetAsyncExc
except AttributeError:  # pragma: no cover (not CPython: the hooks alone)
    def _set_async_exc(thread_id, exception) -> int:
        return 0


def raise_in_thread(ident: int, exception: type[BaseException]) -> bool:
    """Make ``exception`` happen in the thread ``ident`` at its next check (as a kick);
    False if there is no such thread."""
    return _set_async_exc(ctypes.c_ulong(ident), ctypes.py_object(exception)) == 1


class _Watchdog:
    """At a limit's deadline it sends a _Kick, or, if that thread is not in the student's
    code, turns on the checks at every step of its frames (sys._current_frames). Then it
    kicks again each REPEAT s in which the hooks have not raised (CPython turned the trace
    function off and a loop calls nothing) or once STUBBORN s have passed: arriving at
    the next check, a kick may interrupt a library's clean-up, so it comes only when the
    hooks are not enough. (Checks turned on from outside are the last resort: an
    exception they raise on CPython 3.11 can miss the `with` around it, so its __exit__
    does not run.)"""

    def __init__(self) -> None:
        self.changed = threading.Condition()
        self.limits: set[limits.Limit] = set()
        self.thread: threading.Thread | None = None

    def begin(self, limit: limits.Limit) -> None:
        sys.settrace(limits.watch)
        limit.kick = type("StudentCodeTimeout", (_Kick,), {"limiter": limit})
        limit.pending, limit.sent_at, limit.raised_before = False, 0.0, 0
        with self.changed:
            self.limits.add(limit)
            if self.thread is None:
                self.thread = threading.Thread(target=self._run, name="vdlab time limits",
                                               daemon=True)
                self.thread.start()
            self.changed.notify()

    def end(self, limit: limits.Limit) -> None:
        """After this the watchdog sends nothing more; a kick on its way arrives here."""
        with self.changed:
            self.limits.discard(limit)
        give_up = time.perf_counter() + 1.0  # (it arrives at once; a hang would be worse)
        while limit.pending and time.perf_counter() < give_up:
            with contextlib.suppress(limit.kick):
                while limit.pending and time.perf_counter() < give_up:
                    pass

    def _run(self) -> None:
        with self.changed:
            while True:
                now = time.perf_counter()
                for limit in self.limits:
                    if now >= limit.deadline:
                        if not limit.expired:  # a kick, as a signal would; else the hooks
                            limit.expired = True
                            if not _send(limit):
                                frame = sys._current_frames().get(limit.thread)
                                limits.watch_frames(limit, frame)
                        elif limit.raised == limit.raised_before or \
                                now > limit.deadline + STUBBORN:  # the hooks are not enough
                            _send(limit)
                        limit.raised_before = limit.raised
                wait = min((limit.deadline if not limit.expired else now + REPEAT
                            for limit in self.limits), default=now + 60) - now
                self.changed.wait(max(wait, 0.001))


WATCHDOG = _Watchdog()


class _Backstop:
    """The second line behind the main thread's timer signal (see the module's docstring).

    ``watch(open_limits, diagnose)`` once, from the main thread: its list of open limits
    (which the thread reads every REPEAT s: nothing is registered per limit, so a limit
    costs nothing more) and ``diagnose()``, which says from the backstop's thread how the
    code switched the signal off ("it replaced the SIGALRM handler ..."), or ''."""

    def __init__(self) -> None:
        self.open: list[limits.Limit] = []
        self.diagnose = None
        self.thread: threading.Thread | None = None

    def watch(self, open_limits: list[limits.Limit], diagnose) -> None:
        if self.thread is None:
            self.open, self.diagnose = open_limits, diagnose
            self.thread = threading.Thread(target=self._run, name="vdlab time limit backstop",
                                           daemon=True)
            self.thread.start()

    @property
    def limits(self) -> list[limits.Limit]:
        return list(self.open)

    def end(self, limit: limits.Limit) -> None:
        """A kick on its way when the block ends arrives here (as the watchdog's)."""
        give_up = time.perf_counter() + 1.0
        while getattr(limit, "pending", False) and time.perf_counter() < give_up:
            with contextlib.suppress(limit.kick):
                while limit.pending and time.perf_counter() < give_up:
                    pass

    def _run(self) -> None:
        seen: dict[limits.Limit, int] = {}  # raised, at the last look past GRACE
        while True:
            time.sleep(REPEAT)
            now = time.perf_counter()
            late = [limit for limit in list(self.open)
                    if limit.inside and now >= limit.deadline + GRACE]
            for limit in late:
                # stopped by the signal since the last look (each stop counts in
                # ``raised``): the signal works; else the code switched it off
                if limit in seen and limit.raised == seen[limit]:
                    if not hasattr(limit, "kick"):
                        limit.kick = type("StudentCodeTimeout", (_Kick,), {"limiter": limit})
                        limit.pending, limit.sent_at = False, 0.0
                    if not getattr(limit, "switched_off", ""):
                        limit.switched_off = self.diagnose()
                    _send(limit)
                seen[limit] = limit.raised
            seen = {limit: seen[limit] for limit in late}


BACKSTOP = _Backstop()
