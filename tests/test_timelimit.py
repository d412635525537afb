"""vdlab._timelimit: a runaway function is stopped near its limit, and the message is true."""

from __future__ import annotations

import signal
import subprocess
import sys
import threading
import time

import pytest

from vdlab._timelimit import StudentCodeTimeout, time_limit

LIMIT = 0.3  # [s]
SLACK = 0.4  # [s] allowed beyond the limit on a loaded machine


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


def in_thread(func):
    """Run func in another thread (where signals are unavailable) and return its result."""
    box = {}

    def run():
        try:
            box["result"] = func()
        except BaseException as error:  # hand everything back to the test
            box["error"] = error

    worker = threading.Thread(target=run)
    worker.start()
    worker.join(10)
    assert not worker.is_alive(), "the time limit did not stop the thread's code"
    if "error" in box:
        raise box["error"]
    return box["result"]


def test_an_endless_loop_is_stopped_at_about_the_limit():
    error, took = stopped(spin)
    assert LIMIT <= took < LIMIT + SLACK
    assert LIMIT <= error.elapsed < LIMIT + SLACK


def test_sleep_is_interrupted_and_the_message_states_the_real_time():
    error, took = stopped(lambda: time.sleep(10), what="Your pendulum_eom")
    assert took < LIMIT + SLACK  # not 10 s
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
    assert took < LIMIT + 1.0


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


def test_an_outer_limit_is_not_extended_by_an_inner_one():
    def nested():
        with time_limit(5.0, "the inner code"):
            spin()

    error, took = stopped(nested, what="the outer code")
    assert error.what == "the outer code"
    assert took < LIMIT + SLACK


def test_an_inner_limit_stops_first_and_the_outer_timer_keeps_running():
    with time_limit(5.0, "the outer code"):
        error, _ = stopped(spin, what="the inner code")
        assert error.what == "the inner code"
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 5.0 - LIMIT - SLACK < left <= 5.0 - LIMIT
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_seconds_must_be_a_positive_number():
    for bad in (0, -1.0, float("nan"), float("inf"), "2", True):
        with pytest.raises(ValueError, match="seconds must be a positive finite number"):
            time_limit(bad)


# --- the fallback, where no signal handler can be set (another thread, Windows) -------


def test_outside_the_main_thread_a_loop_is_stopped():
    error, took = in_thread(lambda: stopped(spin))
    assert took < LIMIT + SLACK
    assert LIMIT <= error.elapsed


def test_outside_the_main_thread_a_one_line_loop_is_stopped_by_the_watchdog():
    def one_line():
        while True: pass  # noqa: E701 -- makes no line events for the trace function

    _, took = in_thread(lambda: stopped(one_line))
    assert took < LIMIT + 1.0


def test_outside_the_main_thread_a_sleep_ends_late_and_the_message_says_so():
    error, took = in_thread(lambda: stopped(lambda: time.sleep(1.2)))
    assert took >= 1.2
    assert error.elapsed >= 1.2
    assert "cannot interrupt" in str(error)


def test_outside_the_main_thread_the_trace_function_is_put_back():
    def run():
        def tracer(frame, event, arg):
            return None

        sys.settrace(tracer)
        try:
            with time_limit(LIMIT):
                sum(range(100))
            stopped(spin)
            return sys.gettrace() is tracer
        finally:
            sys.settrace(None)

    assert in_thread(run)


_NESTED_IN_A_THREAD = """
import threading, time
from vdlab._timelimit import StudentCodeTimeout, time_limit

def spin():
    x = 0
    while True:
        x += 1

def run():
    start = time.perf_counter()
    try:
        with time_limit(LIMIT, "the outer code"):
            with time_limit(5.0, "the inner code"):
                spin()
    except StudentCodeTimeout as error:
        print(error.what, "|", round(time.perf_counter() - start, 2))

worker = threading.Thread(target=run)
worker.start()
worker.join(10)
print("alive" if worker.is_alive() else "done")
"""


def test_outside_the_main_thread_limits_nest():
    """Run in a fresh interpreter: after this case the fallback leaves the interpreter in a
    state where a later trace function hangs (a known bug of the thread fallback, which
    the kernel's main thread never uses), so it must not share this test session."""
    code = f"LIMIT = {LIMIT}\n" + _NESTED_IN_A_THREAD
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    lines = done.stdout.split("\n")
    assert done.returncode == 0, done.stderr
    what, took = lines[0].split(" | ")
    assert what == "the outer code"
    assert float(took) < LIMIT + 1.0
    assert lines[1] == "done"
