"""vdlab.sandbox.timelimit's fallback where no signal handler can be set (another thread, Windows):
the watchdog thread and the hooks. As in tests/test_timelimit.py, upper bounds on time only
tell "stopped" from "not stopped".
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_timelimit import GRACE, LIMIT, LONG, in_thread, recurse_then_loop, spin, stopped

from vdlab.sandbox.timelimit import StudentCodeTimeout, alarm, time_limit

pytestmark = pytest.mark.timeout(120)


def test_in_the_main_thread_without_signals_a_loop_is_stopped(monkeypatch):
    """As on Windows: the main thread has the threads' fallback."""
    monkeypatch.setattr(alarm, "usable", lambda: False)
    error, took = stopped(spin)
    assert LIMIT <= error.elapsed <= took < LIMIT + GRACE


def test_outside_the_main_thread_a_loop_at_the_deepest_point_of_a_recursion_is_stopped():
    """The kick cannot start its own code at that depth either: the watchdog kicks again."""
    error, took = in_thread(lambda: stopped(recurse_then_loop))
    assert took < LIMIT + GRACE
    assert error.what == "Your function"




def test_outside_the_main_thread_a_loop_is_stopped():
    error, took = in_thread(lambda: stopped(spin))
    assert LIMIT <= error.elapsed <= took < LIMIT + GRACE


def test_outside_the_main_thread_a_one_line_loop_is_stopped_by_the_watchdog():
    def one_line():
        while True: pass  # noqa: E701 -- makes no line events for the trace function

    _, took = in_thread(lambda: stopped(one_line))
    assert took < LIMIT + GRACE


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
        with time_limit(LONG, "the inner code"):
            spin()

    error, took = in_thread(lambda: stopped(nested, what="the outer code"))
    assert error.what == "the outer code"
    assert took < LIMIT + GRACE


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
import vdlab.sandbox.timelimit.alarm
from vdlab.sandbox.timelimit import StudentCodeTimeout, time_limit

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
    vdlab.sandbox.timelimit.alarm.usable = lambda: False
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
    assert float(took) < GRACE, f"{what_ran} in the main thread took {took} s"
