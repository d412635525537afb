"""The main thread's deadlines, on Linux and macOS: a timer signal (SIGALRM).

Nothing runs before the deadline, so the limit costs nothing while the code is
in time. At the deadline the handler turns the hooks on and raises; the signal
also interrupts ``time.sleep`` and ``input``. The timer then repeats every
AGAIN seconds by itself: at the deepest point of a recursion the handler
cannot even start (RecursionError), so it must not be the one to set it again
(and each ring that fails there leaves the code one level higher up).

A timer someone else had set (pytest-timeout's, say) rings on time with its own
handler, and is put back with the time it has left.

The student's code can switch the signal off (signal.signal, signal.setitimer,
signal.alarm, signal.pthread_sigmask): the watchdog's backstop stops it then, and
``what_switched_it_off`` says how. At the end the handler, the timer and the
signal mask are put back as they were before the first limit.
"""

from __future__ import annotations

import math
import signal
import threading
import time

from vdlab.sandbox.timelimit import limits, watchdog

__all__ = ["AGAIN", "ALARM", "usable"]

AGAIN = 0.02  # [s] after a deadline, the timer rings again this often


def usable() -> bool:
    """Whether this thread can use the timer signal: the main thread, not on Windows."""
    return (hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGALRM) is not None)  # (None: a handler set in C)


class _Alarm:
    old_handler = None
    old_deadline = math.inf  # [time.perf_counter()] when the other timer would ring
    was_blocked = False  # whether SIGALRM was blocked in this thread before the first limit

    def begin(self, limit: limits.Limit) -> None:
        if len(limits.open_limits()) == 1:  # the first limit: take the signal over
            self.old_handler = signal.signal(signal.SIGALRM, _on_alarm)
            delay, _interval = signal.getitimer(signal.ITIMER_REAL)
            self.old_deadline = time.perf_counter() + delay if delay > 0 else math.inf
            self.was_blocked = signal.SIGALRM in signal.pthread_sigmask(signal.SIG_BLOCK, [])
        watchdog.BACKSTOP.watch(limits.open_limits(), what_switched_it_off)
        self.schedule()

    def end(self, limit: limits.Limit) -> None:
        watchdog.BACKSTOP.end(limit)
        if any(other.inside for other in limits.open_limits()):
            signal.signal(signal.SIGALRM, _on_alarm)  # (the student's code may have changed it)
            self.schedule()
            return
        signal.setitimer(signal.ITIMER_REAL, 0)  # the last one: give the signal back
        if not self.was_blocked and \
                signal.SIGALRM in signal.pthread_sigmask(signal.SIG_BLOCK, []):
            signal.signal(signal.SIGALRM, _on_alarm)  # (a ring held back comes to us)
            signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGALRM])
        signal.signal(signal.SIGALRM, self.old_handler)
        if self.old_deadline < math.inf:
            signal.setitimer(signal.ITIMER_REAL,  # (theirs: one-shot, as they set it)
                             max(self.old_deadline - time.perf_counter(), 1e-4))
        self.old_deadline = math.inf

    def schedule(self) -> None:
        """Ring at the next deadline; every AGAIN s once one has passed."""
        now = time.perf_counter()
        delay = min([AGAIN if limit.expired else limit.deadline - now
                     for limit in limits.open_limits() if limit.inside]
                    + [self.old_deadline - now])
        ring_in(delay)


def ring_in(delay: float) -> None:
    """Ring in ``delay`` s, then every AGAIN s; not at all if no deadline is left (inf: a
    ring that came as the last block was being left, before its end() stopped the timer)."""
    if delay == math.inf:
        signal.setitimer(signal.ITIMER_REAL, 0)
        return
    signal.setitimer(signal.ITIMER_REAL, max(delay, 1e-4), AGAIN)


ALARM = _Alarm()


def what_switched_it_off() -> str:
    """How the student's code stopped the timer signal from acting: its handler replaced,
    the timer cancelled or set anew, or (neither) the signal blocked."""
    handler = signal.getsignal(signal.SIGALRM)
    if handler is signal.SIG_IGN:
        return "it made Python ignore the timer's signal, with signal.signal(SIGALRM, SIG_IGN)"
    if handler is not _on_alarm:
        return "it replaced the timer's signal handler, with signal.signal(SIGALRM, ...)"
    delay, interval = signal.getitimer(signal.ITIMER_REAL)
    if delay == 0:
        return "it cancelled the timer, with signal.setitimer or signal.alarm(0)"
    if interval != AGAIN:
        return "it set the timer anew, with signal.alarm or signal.setitimer"
    if _blocked_in_main_thread():
        return "it blocked the timer's signal, with signal.pthread_sigmask"
    return ""  # the signal is on: the code was where it waits (an __exit__, a __del__)


def _blocked_in_main_thread() -> bool:
    """Whether the main thread blocks SIGALRM (Linux: its SigBlk mask in /proc)."""
    tid = threading.main_thread().native_id
    try:
        with open(f"/proc/self/task/{tid}/status", encoding="ascii") as status:
            mask = next(line for line in status if line.startswith("SigBlk:"))
    except (OSError, StopIteration):
        return False
    return bool(int(mask.split()[1], 16) >> (signal.SIGALRM - 1) & 1)


def _on_alarm(signum, frame) -> None:
    if time.perf_counter() >= ALARM.old_deadline and callable(ALARM.old_handler):
        ALARM.old_deadline = math.inf
        ALARM.old_handler(signum, frame)  # the other timer's turn (it may raise)
    limit = limits.due()
    if limit is None:  # rang a moment early
        ALARM.schedule()
        return
    if frame is None or limits.in_bookkeeping(frame, limit) \
            or frame.f_code.co_name in limits.EXITS:
        ring_in(0.001)  # in clean-up: a moment later
        return
    limits.arm(limit, frame)
    ALARM.schedule()
    if limits.interruptible(frame, limit):
        raise limit.timeout()
