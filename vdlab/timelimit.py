"""A time limit for student code that the code cannot swallow.

    with time_limit(2.0, "Your pendulum_eom"):
        result = solve_with(student_eom)

Past the limit the functions called in the block are stopped with
StudentCodeTimeout, whose message says what was stopped and after how long.
(Code written directly in the ``with`` block, rather than in a function it
calls, is stopped only in the main thread: see "How" below.)

Why it is more than one exception
    A student's ``try: ... except: pass`` catches any exception, and a loop
    around it goes on. So once the time is up the exception comes again and
    again: at every step of the student's code, until it has left it. A trace
    function (sys.settrace) can do that, but CPython switches a trace function
    off when it raises; so two of them take turns: the trace function (every
    line and bytecode) and the profile function (every call), each putting the
    other back before it raises. Library code (numpy, the standard library,
    vdlab) is not interrupted a second time, so that its clean-up (``with``
    blocks, ``finally``) runs and leaves no broken state behind.

How the deadline is noticed
    * In the main thread on Linux and macOS (the Jupyter kernel's case): a
      timer signal (SIGALRM). Nothing runs before the deadline, so the limit
      costs nothing while the code is in time; the signal also interrupts
      ``time.sleep`` and ``input``, and comes again every REPEAT seconds.
    * In other threads and on Windows, where Python allows no signal
      handler: a trace function from the start, which only looks at the clock
      on each call of a Python function (it doubles the cost of a solve that
      calls many small Python functions), and one watchdog thread that, at the
      deadline, makes the exception happen in that thread at its next check
      (PyThreadState_SetAsyncExc, as a signal would), and again while the hooks
      alone do not stop the code. A long call into C (``time.sleep``, a large
      numpy operation) ends before the code can be stopped.

Limits nest: the outer limit's exception passes through an inner one, whose
owner must let it pass (``error.limiter.running`` tells).
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import linecache
import math
import os
import re
import signal
import sys
import sysconfig
import threading
import time
from pathlib import Path

__all__ = ["REPEAT", "StudentCodeTimeout", "is_library_code", "time_limit"]

REPEAT = 0.1  # [s] after the deadline, the signal comes again this often
_LATE = 0.5  # [s] past the limit: the code was in a call that Python cannot interrupt
_STUBBORN = 0.5  # [s] past the limit, the watchdog's kicks come whatever the hooks do


class StudentCodeTimeout(BaseException):
    """Raised when code inside ``time_limit`` runs past its limit.

    A BaseException, so that the student's ``except Exception:`` does not catch
    it. Attributes: ``what`` (the words for the code), ``limit`` and ``elapsed``
    [s], and ``limiter``, the time limit that raised it (``limiter.running`` is
    True while its ``with`` block still runs, e.g. an outer limit's, and
    ``limiter.raised`` counts how often it had to raise).
    """

    def __init__(self, what: str, limit: float, elapsed: float, *, limiter=None) -> None:
        self.what, self.limit, self.elapsed, self.limiter = what, limit, elapsed, limiter
        message = (f"{what} was stopped after {elapsed:.2f} s: it did not finish within "
                   f"its time limit of {limit:g} s.")
        if elapsed > limit + _LATE and not getattr(limiter, "raised", 0):  # (not swallowed)
            message += (" (It could only be stopped that late because it was inside a long "
                        "call that Python cannot interrupt, such as a large numpy "
                        "operation or a sleep.)")
        super().__init__(message)


def time_limit(seconds: float, what: str = "Your function") -> _Limit:
    """A context manager: the functions called in the ``with`` block may run for at most
    ``seconds`` [s]; then they are stopped with StudentCodeTimeout. ``what`` names the
    code in its message, e.g. "Your pendulum_eom"."""
    if isinstance(seconds, bool) or not (isinstance(seconds, int | float)
                                         and 0 < seconds < math.inf):
        raise ValueError(f"seconds must be a positive finite number, got {seconds!r}")
    return _Limit(float(seconds), what)


class _Open(threading.local):
    def __init__(self) -> None:
        self.limits: list[_Limit] = []  # whose blocks run in this thread, outermost first


_open = _Open()
_HERE = globals()  # this module's own functions are never interrupted


def _uses_signals() -> bool:
    return (hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGALRM) is not None)  # (None: a handler set in C)


class _Limit:
    def __init__(self, seconds: float, what: str) -> None:
        self.seconds, self.what = seconds, what
        self.inside = self.expired = False
        self.raised = 0

    @property
    def running(self) -> bool:
        return self.inside

    def timeout(self) -> StudentCodeTimeout:
        error = StudentCodeTimeout(self.what, self.seconds, time.perf_counter() - self.start,
                                   limiter=self)
        self.raised += 1
        return error

    def __enter__(self) -> None:
        self.entry = sys._getframe(1)  # the frame of the `with`: never interrupted
        self.thread = threading.get_ident()
        self.hooks = sys.gettrace(), sys.getprofile()
        self.signals = _uses_signals()
        self.start = time.perf_counter()
        self.deadline = self.start + self.seconds
        limits = _open.limits
        if self.signals and not limits:
            _Alarm.take_over()
        limits.append(self)
        self.inside = True
        if self.signals:
            _Alarm.schedule()
        else:
            sys.settrace(_watch)
            _WATCHDOG.add(self)

    def __exit__(self, *exc) -> None:
        self.inside = False
        if not self.signals:
            _WATCHDOG.remove(self)
        limits = _open.limits
        limits.remove(self)
        if _due() is None:  # (else an outer limit's time is up: its hooks stay on)
            sys.settrace(self.hooks[0])
            sys.setprofile(self.hooks[1])
        if self.signals:
            if limits:
                _Alarm.schedule()
            else:
                _Alarm.give_back()


def _due() -> _Limit | None:
    """The outermost limit of this thread whose time is up, if any."""
    limits = _open.limits
    if limits:
        now = time.perf_counter()
        for limit in limits:
            if limit.inside and (limit.expired or now >= limit.deadline):
                limit.expired = True
                return limit
    return None


@functools.lru_cache(maxsize=4096)
def is_library_code(filename: str) -> bool:
    """Whether code from ``filename`` is the standard library's, a package's or vdlab's."""
    if filename.startswith("<"):  # made by exec(): <frozen ...>, dataclasses' <string>, ...
        return not filename.startswith(("<ipython-input", "<stdin>"))  # (but typed code)
    return filename.startswith(_LIBRARIES)


# the standard library, installed packages, vdlab itself
_LIBRARIES = tuple({str(Path(sysconfig.get_path(name))) + os.sep
                    for name in ("stdlib", "platstdlib", "purelib", "platlib")}
                   | {str(Path(__file__).parent) + os.sep})


def _interruptible(frame, limit: _Limit) -> bool:
    """The student's code always; other code only for the first exception, and never
    this module's bookkeeping or what it calls."""
    if frame.f_globals is _HERE:
        return False
    if not is_library_code(frame.f_code.co_filename):
        return True
    return not limit.raised and not _in_bookkeeping(frame, limit)


def _hook_may_raise(frame, limit: _Limit) -> bool:
    """Not in the frame of an open limit's `with` (raised there before the limit's __exit__
    is called, the exception would leave the limit open), and not on the line of a `with`
    in the student's code nor in an __exit__: a `with np.errstate(...)` or `with open(...)`
    of theirs must end properly, or it would change numpy or leave the file open."""
    return (_interruptible(frame, limit)
            and all(frame is not other.entry for other in _open.limits)
            and frame.f_code.co_name not in _EXITS
            and not _is_with_line(frame.f_code.co_filename, _line_now(frame)))


def _line_now(frame) -> int | None:
    """The line of the instruction the frame runs now (f_lineno can lag behind it while
    tracing bytecodes, e.g. in an exception's clean-up code)."""
    for start, end, line in frame.f_code.co_lines():
        if start <= frame.f_lasti < end:
            return line
    return None


@functools.lru_cache(maxsize=4096)
def _is_with_line(filename: str, line: int) -> bool:
    """Whether that line starts a `with` statement (Python runs the with's exit there)."""
    return _WITH.match(linecache.getline(filename, line or 0)) is not None


_EXITS = ("__exit__", "__aexit__", "__del__")  # clean-up, and what the garbage collector runs
_WITH = re.compile(r"\s*(async\s+)?with\b")


def _arm(limit: _Limit, frame) -> None:
    """Turn on both hooks in this thread, and the checks at every step of the frames
    from ``frame`` up to the ``with`` (not included)."""
    _watch_frames(limit, frame)
    sys.settrace(_watch)
    sys.setprofile(_watch_calls)


def _watch_frames(limit: _Limit, frame) -> None:
    while frame is not None and frame is not limit.entry:
        if frame.f_globals is not _HERE:
            frame.f_trace = _watch
            frame.f_trace_opcodes = True  # a one-line loop makes no "line" events
        frame = frame.f_back


_UNWINDING = ("exception", "return")  # (an exception raised then would replace the first)


def _watch(frame, event, arg):
    """The trace function: before the deadline, nothing (a clock check per call)."""
    limit = _due()
    if limit is None or event in _UNWINDING or not _hook_may_raise(frame, limit):
        return None
    if sys.getprofile() is not _watch_calls:  # it takes over once this one has raised
        sys.setprofile(_watch_calls)
    raise limit.timeout()


def _watch_calls(frame, event, arg):
    """The profile function (on from the deadline): on each call and return."""
    limit = _due()
    if limit is None or event not in ("call", "c_call") or not _hook_may_raise(frame, limit):
        return
    if sys.gettrace() is not _watch:  # CPython turned it off when it raised: put it back
        _arm(limit, frame)
    raise limit.timeout()


# --- the main thread: a timer signal ------------------------------------------------------
class _Alarm:
    """SIGALRM for the main thread's limits; a timer someone else had set (pytest-timeout's,
    say) rings on time with its own handler, and is put back with the time it has left."""

    old_handler = None
    old_deadline = math.inf  # [time.perf_counter()] when the other timer would ring

    @classmethod
    def take_over(cls) -> None:
        cls.old_handler = signal.signal(signal.SIGALRM, _on_alarm)
        delay, _interval = signal.getitimer(signal.ITIMER_REAL)
        cls.old_deadline = time.perf_counter() + delay if delay > 0 else math.inf

    @classmethod
    def schedule(cls) -> None:
        """Ring at the next deadline; every REPEAT s once one has passed."""
        now = time.perf_counter()
        delay = min([REPEAT if limit.expired else limit.deadline - now
                     for limit in _open.limits] + [cls.old_deadline - now])
        cls.ring_in(delay)

    @staticmethod
    def ring_in(delay: float) -> None:
        # The timer repeats by itself: the handler is not trusted to set it again, since
        # at the deepest point of a recursion it cannot even start (RecursionError).
        signal.setitimer(signal.ITIMER_REAL, max(delay, 1e-4), REPEAT)

    @classmethod
    def give_back(cls) -> None:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, cls.old_handler)
        if cls.old_deadline < math.inf:
            signal.setitimer(signal.ITIMER_REAL,  # (theirs: one-shot, as they set it)
                             max(cls.old_deadline - time.perf_counter(), 1e-4))
        cls.old_deadline = math.inf


def _on_alarm(signum, frame) -> None:
    if time.perf_counter() >= _Alarm.old_deadline and callable(_Alarm.old_handler):
        _Alarm.old_deadline = math.inf
        _Alarm.old_handler(signum, frame)  # the other timer's turn (it may raise)
    limit = _due()
    if limit is None:  # rang a moment early
        _Alarm.schedule()
        return
    if frame is None or _in_bookkeeping(frame, limit) or frame.f_code.co_name in _EXITS:
        _Alarm.ring_in(0.001)  # in clean-up: a moment later
        return
    _arm(limit, frame)
    _Alarm.schedule()
    if _interruptible(frame, limit):
        raise limit.timeout()


def _in_bookkeeping(frame, limit: _Limit) -> bool:
    """Whether ``frame`` is this module's, or called by it (say, a lock's code)."""
    while frame is not None and frame is not limit.entry:
        if frame.f_globals is _HERE:
            return True
        frame = frame.f_back
    return False


# --- other threads: one watchdog for them all ---------------------------------------------
class _Kick(StudentCodeTimeout):
    """The exception the watchdog makes happen in a thread (each limit has its own
    subclass: CPython creates it without arguments, in that thread). Arriving there, it
    also turns the hooks on again, since CPython turned them off when they last raised."""

    limiter: _Limit

    def __init__(self) -> None:
        limit = type(self).limiter
        limit.arrived += 1
        with contextlib.suppress(ValueError):  # (no caller frame: nothing to watch)
            _arm(limit, sys._getframe(1))
        super().__init__(limit.what, limit.seconds, time.perf_counter() - limit.start,
                         limiter=limit)
        limit.raised += 1


def _send(limit: _Limit) -> bool:
    """Make limit's _Kick happen in its thread where that thread next checks for one
    (CPython checks at calls and loops): PyThreadState_SetAsyncExc. Sent only while that
    thread runs the student's own code; a kick still on its way when the block ends is
    taken in _Limit.__exit__ (CPython cannot take one back safely)."""
    frame = sys._current_frames().get(limit.thread)
    if frame is None or any(frame is other.entry for other in _WATCHDOG.limits
                            if other.thread == limit.thread) \
            or not _interruptible(frame, limit) or is_library_code(frame.f_code.co_filename):
        return False
    # (no Python call from the check to here: the thread cannot run in between)
    if _set_async_exc(ctypes.c_ulong(limit.thread), ctypes.py_object(limit.kick)) != 1:
        return False
    limit.sent += 1
    return True


try:
    _set_async_exc = ctypes.pythonapi.PyThreadState_SetAsyncExc
except AttributeError:  # pragma: no cover (not CPython: the hooks alone)
    def _set_async_exc(thread_id, exception) -> int:
        return 0


class _Watchdog:
    """One thread for the limits in threads other than the main one: at a limit's
    deadline it turns on the checks at every step of the frames running there
    At a limit's deadline it sends a _Kick (as the signal does in the main thread), or,
    if that thread is not in the student's code, turns on the checks at every step of
    its frames (sys._current_frames). Then it kicks again each REPEAT s in which the
    hooks have not raised (CPython turned the trace function off and a loop calls
    nothing) or once _STUBBORN s have passed: arriving at the next check, a kick may
    interrupt a library's clean-up, so it comes only when the hooks are not enough.
    (Checks turned on from outside are the last resort: an exception they raise on
    CPython 3.11 can miss the `with` around it, so its __exit__ does not run.)"""

    def __init__(self) -> None:
        self.changed = threading.Condition()
        self.limits: set[_Limit] = set()
        self.thread: threading.Thread | None = None

    def add(self, limit: _Limit) -> None:
        limit.kick = type("StudentCodeTimeout", (_Kick,), {"limiter": limit})
        limit.sent = limit.arrived = limit.raised_before = 0
        with self.changed:
            self.limits.add(limit)
            if self.thread is None:
                self.thread = threading.Thread(target=self._run, name="vdlab time limits",
                                               daemon=True)
                self.thread.start()
            self.changed.notify()

    def remove(self, limit: _Limit) -> None:
        """After this the watchdog sends nothing more; a kick on its way arrives here."""
        with self.changed:
            self.limits.discard(limit)
        give_up = time.perf_counter() + 1.0  # (it arrives at once; a hang would be worse)
        while limit.arrived < limit.sent and time.perf_counter() < give_up:
            with contextlib.suppress(limit.kick):
                while limit.arrived < limit.sent and time.perf_counter() < give_up:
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
                                _watch_frames(limit, sys._current_frames().get(limit.thread))
                        elif limit.raised == limit.raised_before or \
                                now > limit.deadline + _STUBBORN:  # the hooks are not enough
                            _send(limit)
                        limit.raised_before = limit.raised
                wait = min((limit.deadline if not limit.expired else now + REPEAT
                            for limit in self.limits), default=now + 60) - now
                self.changed.wait(max(wait, 0.001))


_WATCHDOG = _Watchdog()
