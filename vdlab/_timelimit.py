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
      cannot see (``while True: pass`` on one line). Neither may stop the limits'
      own bookkeeping halfway: see _TracedLimit.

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


class _Stop(StudentCodeTimeout):
    """The StudentCodeTimeout of one _TracedLimit, which sets ``limiter`` on its own subclass.

    Its own class, because the watchdog can only raise a class (CPython calls it without
    arguments) and because nested limits must tell their exceptions apart.
    """

    limiter: _TracedLimit

    def __init__(self) -> None:
        limiter = type(self).limiter
        super().__init__(limiter.what, limiter.seconds, time.perf_counter() - limiter.start,
                         limiter=limiter)


def _raise_in_thread(thread_id: int, exception: type[BaseException]) -> bool:
    """Make ``exception`` happen in thread ``thread_id`` when it next checks for one
    (CPython checks at calls and loops), by PyThreadState_SetAsyncExc.

    Never cancel one with PyThreadState_SetAsyncExc(id, NULL): CPython 3.11 then sets its
    interpreter-wide "an exception is waiting" flag all the same, and only a thread that
    receives one clears it. Until then every traced call, in any thread, loops on it: with
    no exception to come, the whole interpreter hangs.
    """
    try:
        set_async_exc = ctypes.pythonapi.PyThreadState_SetAsyncExc
    except AttributeError:  # not CPython: the trace function does alone
        return False
    return set_async_exc(ctypes.c_ulong(thread_id), ctypes.py_object(exception)) == 1


class _Open(threading.local):
    def __init__(self) -> None:
        self.limits: list[_TracedLimit] = []  # whose block runs in this thread, innermost last


_open = _Open()
_HERE = globals()  # this module's functions are the limits' own bookkeeping


def _in_bookkeeping(thread_id: int) -> bool:
    """Whether that thread is in a limit's bookkeeping now, where an exception raised now
    would arrive. (It stays there while the caller runs on: a waiting thread may ask for
    its turn only after sys.getswitchinterval(), 5 ms, much longer than a check and raise.)
    """
    frame = sys._current_frames().get(thread_id)
    while frame is not None and frame.f_globals is not _HERE:
        frame = frame.f_back
    return frame is not None


class _TracedLimit:
    """The limit as a trace function plus a watchdog thread, where signals are unavailable.

    Their exceptions must arrive in the ``with`` block only, never in the limits' own
    bookkeeping (this limit's, or a nested one's), which must always run to the end:
      * The trace function ignores this module's functions, and __enter__ and __exit__
        turn tracing off while they work.
      * The watchdog raises only while ``inside`` is True, under ``lock``, and not while
        the thread is in such bookkeeping. __exit__ sets ``inside`` False under the lock,
        then waits for an exception raised just before (_disarm): none comes after it.
      * Whatever still arrives in them (an outer limit's exception, KeyboardInterrupt) is
        caught, the work is done again, and it is raised at the end (_end).
    """

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds, self.what = seconds, what
        self.stop = type("StudentCodeTimeout", (_Stop,), {"limiter": self})
        self.lock = threading.Lock()
        self.inside = False

    def __enter__(self) -> None:
        self.previous, self.stack = sys.gettrace(), _open.limits
        try:
            sys.settrace(None)
            self.start = time.perf_counter()
            self.deadline = self.start + self.seconds
            self.thread_id = threading.get_ident()
            self.fired = False
            self.watchdog = threading.Timer(self.seconds + _GRACE, self._fire)
            self.watchdog.daemon = True
            self.stack.append(self)
            self.inside = True
            with contextlib.suppress(RuntimeError):  # no threads (e.g. Pyodide): the tracer alone
                self.watchdog.start()
            sys.settrace(self._tracer)
        except BaseException:  # (an outer limit's exception, say): the block will not run
            self._end()
            raise

    @property
    def running(self) -> bool:
        return self.inside

    def _tracer(self, frame, event, arg):
        if not self.inside or frame.f_globals is _HERE:
            return None  # over (a frame that outlived the block), or a limit's bookkeeping
        # (not on "exception" events: that would replace the watchdog's exception)
        if event in ("call", "line") and time.perf_counter() > self.deadline:
            raise self.stop()
        return self._tracer

    def _fire(self) -> None:
        while True:
            with self.lock:
                if not self.inside:
                    return
                if not _in_bookkeeping(self.thread_id):
                    self.fired = _raise_in_thread(self.thread_id, self.stop)
                    return
            time.sleep(0.001)  # (the exception would arrive in there: a moment later)

    def __exit__(self, *exc) -> None:
        self._end()

    def _end(self) -> None:
        """End this limit, and any still open inside it, then put the trace function back.

        (An inner limit is still open if an outer one's exception arrived just as the
        inner __exit__ was called: that stops a function before its first line, where
        nothing can catch it. Its watchdog would fire later, outside any block.)
        """
        late = None
        while True:
            try:
                sys.settrace(None)
                while self in self.stack:
                    self.stack[-1]._disarm()
                    self.stack.pop()
                sys.settrace(self.previous)
                break
            except (_Stop, KeyboardInterrupt) as error:  # then do it all again
                # (drop this limit's exception, or an ended one's: its block is over)
                if not (isinstance(error, _Stop) and (error.limiter is self
                                                      or not error.limiter.inside)):
                    late = late or error
        if late is not None:
            raise late

    def _disarm(self) -> None:
        """Stop the watchdog; if it has raised its exception, that has arrived on return."""
        with self.lock:
            self.inside = False  # the watchdog raises nothing from now on
            fired = self.fired
        self.watchdog.cancel()
        if fired:  # its exception may not have arrived yet: raise it again, and wait for it
            try:  # (it replaces the first, if that still waits: one arrives, right here)
                _raise_in_thread(self.thread_id, self.stop)
                give_up = time.perf_counter() + 1.0  # (it comes at once; a hang would be worse)
                while time.perf_counter() < give_up:
                    pass
            except self.stop:
                pass
