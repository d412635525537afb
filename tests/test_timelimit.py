"""vdlab.timelimit: a runaway function is stopped near its limit, and the message is true."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from vdlab.timelimit import StudentCodeTimeout, time_limit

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


def test_outside_the_main_thread_limits_nest():
    def nested():
        with time_limit(5.0, "the inner code"):
            spin()

    error, took = in_thread(lambda: stopped(nested, what="the outer code"))
    assert error.what == "the outer code"
    assert took < LIMIT + 1.0


def test_outside_the_main_thread_nested_limits_leave_nothing_behind():
    """The outer limit's exception leaves the inner block; the inner limit still cleans
    up: its watchdog never fires later, and the trace function from before is back."""
    def run():
        def tracer(frame, event, arg):
            return None

        sys.settrace(tracer)
        try:
            with pytest.raises(StudentCodeTimeout) as caught, time_limit(LIMIT, "the outer"):
                with time_limit(1.0, "the inner"):  # its watchdog would fire at 1.3 s
                    spin()
            put_back = sys.gettrace() is tracer
        finally:
            sys.settrace(None)
        end = time.perf_counter() + 1.5
        while time.perf_counter() < end:  # where a late exception would arrive
            sum(range(10))
        return caught.value.what, put_back

    assert in_thread(run) == ("the outer", True)


ROOT = Path(__file__).resolve().parents[1]

_AFTER_NESTED_LIMITS_IN_THREADS = """
import sys, threading, time
import vdlab.timelimit
from vdlab.timelimit import StudentCodeTimeout, time_limit

def spin():
    x = 0
    while True:
        x += 1

def nested():
    try:
        with time_limit(LIMIT, "the outer code"):
            with time_limit(5.0, "the inner code"):
                spin()
    except StudentCodeTimeout as error:
        print("stopped:", error.what, flush=True)

for _ in range(ROUNDS):
    worker = threading.Thread(target=nested)
    worker.start()
    worker.join()
print("then in the main thread:", flush=True)
start = time.perf_counter()
if AFTERWARDS == "settrace":
    sys.settrace(lambda frame, event, arg: None)
    result = sum([i * i for i in range(10)])  # (a list comprehension is a call: traced)
    sys.settrace(None)
else:  # a limit as on Windows, where the main thread has the fallback of the threads
    vdlab.timelimit._uses_signals = lambda: False
    try:
        with time_limit(2.0, "the fast code"):
            result = sum([i * i for i in range(10)])
    except StudentCodeTimeout as error:
        result = error
print(f"{result} | {time.perf_counter() - start:.2f}", flush=True)
"""


@pytest.mark.parametrize(("rounds", "afterwards"), [(1, "settrace"), (3, "limit")])
def test_after_nested_limits_in_threads_python_still_runs(rounds, afterwards):
    """A regression test for a hang: the fallback once cancelled its watchdog's exception
    with PyThreadState_SetAsyncExc(id, NULL), which on CPython 3.11 leaves a flag set that
    makes each later traced call loop until some thread receives such an exception; with
    none to come the whole interpreter hung. So this runs in a new interpreter: then a
    regression fails the test instead of hanging the test session."""
    code = f"LIMIT, ROUNDS, AFTERWARDS = {LIMIT}, {rounds}, {afterwards!r}\n"
    try:
        done = subprocess.run([sys.executable, "-c", code + _AFTER_NESTED_LIMITS_IN_THREADS],
                              capture_output=True, text=True, cwd=ROOT, timeout=60,
                              env={**os.environ, "PYTHONPATH": str(ROOT)})
    except subprocess.TimeoutExpired as hung:
        output = hung.stdout.decode() if isinstance(hung.stdout, bytes) else hung.stdout
        pytest.fail(f"Python hung (killed after 60 s) after {rounds} nested time limit(s) "
                    f"had stopped code in other threads. It printed:\n{output}", pytrace=False)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[:-1] == ["stopped: the outer code"] * rounds + ["then in the main thread:"]
    result, took = lines[-1].split(" | ")
    what_ran = "a trace function and a list comprehension" if afterwards == "settrace" else \
        "fast code under a time limit (the fallback, as on Windows)"
    assert result == "285", f"{what_ran} in the main thread gave: {result}"
    assert float(took) < 1.0, f"{what_ran} in the main thread took {took} s"
