"""vdlab.sandbox.timelimit: a runaway function is stopped, and the message is true (the main thread,
where the alarm notices the deadline; tests/test_timelimit_watchdog.py has the fallback).

Upper bounds on time only tell "stopped" from "not stopped": GRACE is far above any delay a
loaded machine adds, and the code that should not finish would run far longer (60 s). How
close to its limit the code is stopped is measured by benchmarks/timelimit.py.
"""

from __future__ import annotations

import signal
import sys
import threading
import time

import pytest

from vdlab.sandbox.timelimit import StudentCodeTimeout, alarm, time_limit

pytestmark = pytest.mark.timeout(120)

LIMIT = 0.3  # [s]
GRACE = 10.0  # [s] beyond the limit: still "stopped" on a loaded machine
LONG = 60.0  # [s] what the code would take if it were not stopped


def spin() -> None:
    x = 0
    while True:
        x += 1


def stopped(func, seconds=LIMIT, what="Your function") -> tuple[StudentCodeTimeout, float]:
    """Run func under a limit; the exception it raised and the wall time it took."""
    start = time.perf_counter()
    with pytest.raises(StudentCodeTimeout) as caught, time_limit(seconds, what):
        func()
    return caught.value, time.perf_counter() - start


def in_thread(func, seconds: float = 30.0):
    """Run func in another thread (where signals are unavailable): its result, or what
    it raised; the test fails if it is not done after ``seconds``."""
    box = {}

    def run():
        try:
            box["result"] = func()
        except BaseException as error:  # hand everything back to the test
            box["error"] = error

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(seconds)
    assert not worker.is_alive(), "the time limit did not stop the thread's code"
    if "error" in box:
        raise box["error"]
    return box["result"]


def _recurse():
    return _recurse()


def recurse_then_loop():
    """Recurses as deep as Python allows and loops there: the alarm's handler cannot start
    at that depth (RecursionError), so the alarm must come again, a level up, by itself."""
    try:
        recurse_then_loop()
    except RecursionError:
        while True:
            pass


def test_an_endless_loop_is_stopped_after_the_limit():
    error, took = stopped(spin)
    assert LIMIT <= took < LIMIT + GRACE
    assert LIMIT <= error.elapsed <= took


def test_a_loop_at_the_deepest_point_of_a_recursion_is_stopped():
    error, took = stopped(recurse_then_loop)
    assert took < LIMIT + GRACE
    assert error.what == "Your function"


def test_sleep_is_interrupted_and_the_message_states_the_real_time():
    error, took = stopped(lambda: time.sleep(LONG), what="Your pendulum_eom")
    assert took < LIMIT + GRACE  # not LONG
    message = str(error)
    assert message.startswith("Your pendulum_eom was stopped after ")
    assert f"{error.elapsed:.2f} s" in message
    assert f"time limit of {LIMIT:g} s" in message
    assert "cannot interrupt" not in message  # it was stopped on time


def test_an_exception_swallowed_once_does_not_keep_the_code_running():
    def swallow_then_spin():
        try:
            spin()
        except BaseException:  # what a careless `except:` does
            pass
        spin()

    _, took = stopped(swallow_then_spin)
    assert took < LIMIT + GRACE


def test_a_student_except_exception_cannot_swallow_it():
    def careful():
        try:
            spin()
        except Exception:
            return "swallowed"

    stopped(careful)


def test_fast_code_runs_and_everything_is_put_back():
    previous = signal.getsignal(signal.SIGALRM)
    with time_limit(LIMIT):
        value = sum(range(1000))
    assert value == 499500
    assert signal.getsignal(signal.SIGALRM) is previous
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    time.sleep(LIMIT + 0.1)  # no late alarm arrives


def test_a_ring_as_the_block_is_left_does_nothing():
    """The timer repeats once a deadline has passed, and a ring can come while the last
    block is being left: after its __exit__ has marked it no longer inside, before end()
    stops the timer. With no deadline left, that ring stops the timer and raises nothing
    (it used to ask for a timer in infinity: OverflowError out of the student's block)."""
    limit = time_limit(LONG)
    with limit:
        limit.inside = False  # the state the first line of __exit__ leaves
        alarm._on_alarm(signal.SIGALRM, sys._getframe())
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
        limit.inside = True
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_an_outer_limit_is_not_extended_by_an_inner_one():
    def nested():
        with time_limit(LONG, "the inner code"):
            spin()

    error, took = stopped(nested, what="the outer code")
    assert error.what == "the outer code"
    assert took < LIMIT + GRACE


def test_an_inner_limit_stops_first_and_the_outer_timer_keeps_running():
    with time_limit(LONG, "the outer code"):
        error, _ = stopped(spin, what="the inner code")
        assert error.what == "the inner code"
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert LONG - LIMIT - GRACE < left <= LONG - LIMIT
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_seconds_must_be_a_positive_number():
    for bad in (0, -1.0, float("nan"), float("inf"), "2", True):
        with pytest.raises(ValueError, match="seconds must be a positive finite number"):
            time_limit(bad)
