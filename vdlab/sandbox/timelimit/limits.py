"""The limits, and the hooks that stop the code once one is over.

How the code is stopped
    A trace function (sys.settrace) can raise at every step, but CPython
    switches a trace function off when it raises; so two of them take turns:
    the trace function (every line and bytecode) and the profile function
    (every call), each putting the other back before it raises. Library code
    (numpy, the standard library, vdlab) is not interrupted a second time, so
    that its clean-up (``with`` blocks, ``finally``) runs and leaves no broken
    state behind.

Who notices the deadline (alarm or watchdog) is the limit's ``deadline_watch``:
it is told when a limit begins and ends, and turns the hooks on with ``arm``.
"""

from __future__ import annotations

import functools
import linecache
import os
import re
import sys
import sysconfig
import threading
import time
from pathlib import Path

__all__ = ["Limit", "StudentCodeTimeout", "arm", "due", "in_bookkeeping",
           "interruptible", "is_library_code", "open_limits", "watch", "watch_frames"]

LATE = 0.5  # [s] past the limit: the code was in a call that Python cannot interrupt


class StudentCodeTimeout(BaseException):
    """Raised when code inside ``time_limit`` runs past its limit.

    A BaseException, so that the student's ``except Exception:`` does not catch
    it. Attributes: ``what`` (the words for the code), ``limit`` and ``elapsed``
    [s], and ``limiter``, the time limit that raised it (``limiter.running`` is
    True while its ``with`` block still runs, e.g. an outer limit's, and
    ``limiter.raised`` counts how often it had to raise; ``limiter.switched_off`` says
    how the code had switched the limit's signal off, if it did).
    """

    def __init__(self, what: str, limit: float, elapsed: float, *, limiter=None) -> None:
        self.what, self.limit, self.elapsed, self.limiter = what, limit, elapsed, limiter
        message = (f"{what} was stopped after {elapsed:.2f} s: it did not finish within "
                   f"its time limit of {limit:g} s.")
        switched_off = getattr(limiter, "switched_off", "")
        if switched_off:
            message += (f" Your code had switched vdlab's time limit off ({switched_off}); "
                        "it was stopped all the same. Leave the signals to vdlab.")
        elif elapsed > limit + LATE and not getattr(limiter, "raised", 0):  # (not swallowed)
            message += (" (It could only be stopped that late because it was inside a long "
                        "call that Python cannot interrupt, such as a large numpy "
                        "operation or a sleep.)")
        super().__init__(message)


class _Open(threading.local):
    def __init__(self) -> None:
        self.limits: list[Limit] = []  # whose blocks run in this thread, outermost first


_open = _Open()


def open_limits() -> list[Limit]:
    """The limits whose blocks run in this thread, outermost first."""
    return _open.limits


class Limit:
    """One ``with time_limit(...)`` block; ``deadline_watch`` notices its deadline."""

    def __init__(self, seconds: float, what: str, deadline_watch) -> None:
        self.seconds, self.what, self.deadline_watch = seconds, what, deadline_watch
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
        self.start = time.perf_counter()
        self.deadline = self.start + self.seconds
        open_limits().append(self)
        self.inside = True
        self.deadline_watch.begin(self)

    def __exit__(self, *exc) -> None:
        self.inside = False
        self.deadline_watch.end(self)
        open_limits().remove(self)
        if due() is None:  # (else an outer limit's time is up: its hooks stay on)
            sys.settrace(self.hooks[0])
            sys.setprofile(self.hooks[1])


def due() -> Limit | None:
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
                   | {str(Path(__file__).parents[2]) + os.sep})  # vdlab/


def _ours(frame) -> bool:
    """Whether the frame runs the time limit's own code (never interrupted)."""
    return frame.f_globals.get("__name__", "").startswith(__package__)


def interruptible(frame, limit: Limit) -> bool:
    """The student's code always; other code only for the first exception, and never
    the time limit's bookkeeping or what it calls."""
    if _ours(frame):
        return False
    if not is_library_code(frame.f_code.co_filename):
        return True
    return not limit.raised and not in_bookkeeping(frame, limit)


def in_bookkeeping(frame, limit: Limit) -> bool:
    """Whether ``frame`` is the time limit's own, or called by it (say, a lock's code)."""
    while frame is not None and frame is not limit.entry:
        if _ours(frame):
            return True
        frame = frame.f_back
    return False


def _hook_may_raise(frame, limit: Limit) -> bool:
    """Not in the frame of an open limit's `with` (raised there before the limit's __exit__
    is called, the exception would leave the limit open), and not on the line of a `with`
    in the student's code nor in an __exit__: a `with np.errstate(...)` or `with open(...)`
    of theirs must end properly, or it would change numpy or leave the file open."""
    return (interruptible(frame, limit)
            and all(frame is not other.entry for other in _open.limits)
            and frame.f_code.co_name not in EXITS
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


EXITS = ("__exit__", "__aexit__", "__del__")  # clean-up, and what the garbage collector runs
_WITH = re.compile(r"\s*(async\s+)?with\b")


def arm(limit: Limit, frame) -> None:
    """Turn on both hooks in this thread, and the checks at every step of the frames
    from ``frame`` up to the ``with`` (not included)."""
    watch_frames(limit, frame)
    sys.settrace(watch)
    sys.setprofile(_watch_calls)


def watch_frames(limit: Limit, frame) -> None:
    """The checks at every step of the frames from ``frame`` up to the ``with``."""
    while frame is not None and frame is not limit.entry:
        if not _ours(frame):
            frame.f_trace = watch
            frame.f_trace_opcodes = True  # a one-line loop makes no "line" events
        frame = frame.f_back


_UNWINDING = ("exception", "return")  # (an exception raised then would replace the first)


def watch(frame, event, arg):
    """The trace function: before the deadline, nothing (a clock check per call)."""
    limit = due()
    if limit is None or event in _UNWINDING or not _hook_may_raise(frame, limit):
        return None
    if sys.getprofile() is not _watch_calls:  # it takes over once this one has raised
        sys.setprofile(_watch_calls)
    raise limit.timeout()


def _watch_calls(frame, event, arg):
    """The profile function (on from the deadline): on each call and return."""
    limit = due()
    if limit is None or event not in ("call", "c_call") or not _hook_may_raise(frame, limit):
        return
    if sys.gettrace() is not watch:  # CPython turned it off when it raised: put it back
        arm(limit, frame)
    raise limit.timeout()
