"""A time limit for student code: ``with time_limit(2.0, "your pendulum_eom"): ...``.

When the block runs longer than ``seconds`` it is stopped with StudentCodeTimeout,
whose message says what was stopped and after how long (the real elapsed time).

How it stops the code
    * In the main thread on Linux and macOS (the Jupyter kernel's case): a timer
      signal. ``signal.setitimer(ITIMER_REAL, ...)`` makes the operating system
      send SIGALRM at the deadline, and its handler raises StudentCodeTimeout in
      the running Python code. This also interrupts ``time.sleep`` and ``input``.
    * Elsewhere (Windows, or a thread other than the main one, where Python
      allows no signal handlers): a trace function that checks the clock before
      every line of Python code, plus a watchdog thread that raises the
      exception in this thread a moment later for loops the trace function
      cannot see (``while True: pass`` on one line).

What it cannot stop
    Python can only raise an exception between two steps of Python code. A
    single long call into C that does not come back to Python (a huge numpy
    operation, and in the fallback also ``time.sleep``) is stopped only when it
    returns. The message then gives the real elapsed time and says so.

StudentCodeTimeout is a BaseException, not an Exception, so that an
``except Exception:`` in the student's code cannot swallow it; catch it by name.
Limits nest: an inner limit never extends an outer one, and on leaving a block
the previous signal handler, timer and trace function are put back.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import signal
import sys
import threading
import time

# signal.signal converts the old handler to an enum, which costs 20 us a call: 8 times what
# the C function itself costs. A solver may call a time-limited function thousands of times.
try:
    from _signal import signal as set_handler
except ImportError:  # pragma: no cover (not CPython)
    from signal import signal as set_handler

__all__ = ["StudentCodeTimeout", "time_limit"]

_LATE = 0.5  # [s] past the limit: the code was stuck in a call that Python cannot interrupt
_REPEAT = 0.25  # [s] the signal repeats, in case the code swallowed the first exception
_EARLY = 0.01  # [s] the timer may ring this much before time.perf_counter() says it is time
_GRACE = 0.3  # [s] after the deadline, before the fallback's watchdog steps in


class StudentCodeTimeout(BaseException):
    """Raised when code inside ``time_limit`` runs past its limit.

    Attributes: ``what`` (the words for the code that was stopped), ``limit``
    and ``elapsed`` (both in s), and ``limiter``, the time limit that raised it:
    ``error.limiter.running`` is True while that limit's ``with`` block still
    runs (an outer limit's), False once it has ended (an inner one's).
    ``str()`` is the message for the student.
    """

    def __init__(self, what: str, limit: float, elapsed: float, *, limiter=None) -> None:
        self.what, self.limit, self.elapsed, self.limiter = what, limit, elapsed, limiter
        message = (f"{what} was stopped after {elapsed:.2f} s: it did not finish within "
                   f"its time limit of {limit:g} s.")
        if elapsed > limit + _LATE:
            message += (" (It could only be stopped that late because it was inside a long "
                        "call that Python cannot interrupt, such as a large numpy "
                        "operation or a sleep.)")
        super().__init__(message)


def _uses_signals() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


def time_limit(seconds: float, what: str = "Your function") -> _SignalLimit | _TracedLimit:
    """A context manager: run the ``with`` block for at most ``seconds`` [s].

    Past the limit the block is stopped with StudentCodeTimeout. ``what`` names
    the code in its message, e.g. "Your pendulum_eom".
    """
    if isinstance(seconds, bool) or not (isinstance(seconds, int | float)
                                         and 0 < seconds < math.inf):
        raise ValueError(f"seconds must be a positive finite number, got {seconds!r}")
    limit = _SignalLimit if _uses_signals() else _TracedLimit
    return limit(float(seconds), what)


class _SignalLimit:
    """The limit as a timer signal (SIGALRM), for the main thread on Linux and macOS."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds, self.what = seconds, what
        self.active = False

    def __enter__(self) -> None:
        self.start = time.perf_counter()
        self.deadline = self.start + self.seconds
        self.active = True
        self.outer_deadline = math.inf  # until the outer timer is read, just below
        self.previous = set_handler(signal.SIGALRM, self._on_alarm)
        # arm the timer, and read the one it replaces (an outer limit's, usually none)
        delay, self.outer_interval = signal.setitimer(signal.ITIMER_REAL, self.seconds, _REPEAT)
        self.outer_deadline = self.start + delay if delay > 0 else math.inf
        if self.outer_deadline < self.deadline:  # the outer limit comes first
            signal.setitimer(signal.ITIMER_REAL, delay, _REPEAT)

    @property
    def running(self) -> bool:
        return self.active

    def _on_alarm(self, signum, frame) -> None:
        if not self.active:  # the block has ended; the clean-up is about to run
            return
        now = time.perf_counter() + _EARLY
        if now >= self.outer_deadline and callable(self.previous):
            self.previous(signum, frame)  # an outer limit ran out first: its exception
        elif now >= self.deadline:
            raise StudentCodeTimeout(self.what, self.seconds, time.perf_counter() - self.start,
                                     limiter=self)

    def __exit__(self, *exc) -> None:
        while True:  # our alarm may arrive just before `active = False`: then again
            try:
                self.active = False
                break
            except StudentCodeTimeout:
                pass
        signal.setitimer(signal.ITIMER_REAL, 0)
        # (None: a handler set from C, which Python cannot put back; the default is closest)
        set_handler(signal.SIGALRM, signal.SIG_DFL if self.previous is None else self.previous)
        if self.outer_deadline < math.inf:  # resume the outer timer with the time it has left
            left = self.outer_deadline - time.perf_counter()
            signal.setitimer(signal.ITIMER_REAL, max(left, 1e-6), self.outer_interval)


class _Stop(BaseException):
    """Raised in the checked thread by the watchdog (CPython raises it uninstantiated)."""


def _raise_in_thread(thread_id: int, exception: type[BaseException] | None) -> bool:
    """Make ``exception`` happen in thread ``thread_id`` at its next bytecode (None: cancel)."""
    try:
        set_async_exc = ctypes.pythonapi.PyThreadState_SetAsyncExc
    except AttributeError:  # not CPython: the trace function does alone
        return False
    target = ctypes.py_object(exception) if exception is not None else None
    return set_async_exc(ctypes.c_ulong(thread_id), target) == 1


class _TracedLimit:
    """The limit as a trace function plus a watchdog thread, where signals are unavailable."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds, self.what = seconds, what
        self.stop = type("_Stop", (_Stop,), {})  # its own class: nested limits tell theirs apart
        self.lock = threading.Lock()
        self.inside = False

    def __enter__(self) -> None:
        self.start = time.perf_counter()
        self.deadline = self.start + self.seconds
        self.thread_id = threading.get_ident()
        self.inside, self.fired = True, False
        self.watchdog = threading.Timer(self.seconds + _GRACE, self._fire)
        self.watchdog.daemon = True
        with contextlib.suppress(RuntimeError):  # no threads (e.g. Pyodide): the tracer alone
            self.watchdog.start()
        self.previous = sys.gettrace()
        sys.settrace(self._tracer)

    @property
    def running(self) -> bool:
        return self.inside

    def _tracer(self, frame, event, arg):
        # (not on "exception" events: that would replace the watchdog's exception)
        if event in ("call", "line") and time.perf_counter() > self.deadline:
            raise StudentCodeTimeout(self.what, self.seconds, time.perf_counter() - self.start,
                                     limiter=self)
        return self._tracer

    def _fire(self) -> None:
        with self.lock:
            if self.inside:
                self.fired = _raise_in_thread(self.thread_id, self.stop)

    def __exit__(self, kind, error, traceback) -> None:
        while True:  # the watchdog's exception may land in here: then clean up again
            try:
                sys.settrace(self.previous)
                self.watchdog.cancel()
                with self.lock:
                    self.inside = False
                    if self.fired:  # fired, but perhaps not arrived yet: cancel it
                        _raise_in_thread(self.thread_id, None)
                break
            except self.stop:
                pass
        if kind is not None and issubclass(kind, self.stop):
            elapsed = time.perf_counter() - self.start
            raise StudentCodeTimeout(self.what, self.seconds, elapsed, limiter=self) from None
