"""A time limit for student code that the code cannot swallow.

    with time_limit(2.0, "Your pendulum_eom"):
        result = solve_with(student_eom)

Past the limit the functions called in the block are stopped with
StudentCodeTimeout, whose message says what was stopped and after how long.
(Code written directly in the ``with`` block, rather than in a function it
calls, is stopped only in the main thread.)

Three small modules:

* ``limits``: the limits and the hooks that stop the code. Why more than one
  exception: a student's ``try: ... except: pass`` catches any exception, and a
  loop around it goes on; so once the time is up the exception comes again and
  again, at every step of the student's code, until it has left it.
* ``alarm``: how the deadline is noticed in the main thread on Linux and macOS
  (the Jupyter kernel's case): a timer signal, which costs nothing while the
  code is in time.
* ``watchdog``: the fallback in other threads and on Windows, where Python
  allows no signal handler: a watchdog thread.

Limits nest: the outer limit's exception passes through an inner one, whose
owner must let it pass (``error.limiter.running`` tells).
"""

from __future__ import annotations

import math

from vdlab.sandbox.timelimit import alarm, watchdog
from vdlab.sandbox.timelimit.limits import Limit, StudentCodeTimeout, is_library_code
from vdlab.sandbox.timelimit.watchdog import raise_in_thread

__all__ = ["StudentCodeTimeout", "is_library_code", "raise_in_thread", "time_limit"]


def time_limit(seconds: float, what: str = "Your function") -> Limit:
    """A context manager: the functions called in the ``with`` block may run for at most
    ``seconds`` [s]; then they are stopped with StudentCodeTimeout. ``what`` names the
    code in its message, e.g. "Your pendulum_eom". (Enter it in the thread that made it.)"""
    if isinstance(seconds, bool) or not (isinstance(seconds, int | float)
                                         and 0 < seconds < math.inf):
        raise ValueError(f"seconds must be a positive finite number, got {seconds!r}")
    deadline_watch = alarm.ALARM if alarm.usable() else watchdog.WATCHDOG
    return Limit(float(seconds), what, deadline_watch)
