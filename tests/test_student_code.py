"""Student code cannot take the notebook down or outlast its limit (vdlab.sandbox.student_code).

Each misbehaviour a student's function can show (sys.exit(), exit(), raise SystemExit,
raise KeyboardInterrupt, swallowing the time limit's exception, recursing forever, looping
at the deepest point) is
run through each place vdlab runs student code for the student: run_student itself, a
real explorer whose slider reaches the bad value, check(), parameter_study. Each must
answer (no exception escapes but an ordinary one) with a message naming what the code
did, within its limit plus a generous grace for a loaded machine, in the main thread
and in another thread.
"""

from __future__ import annotations

import os
import signal
import sys
import time

import numpy as np
import pytest
from test_timelimit import in_thread

import vdlab
from vdlab import exercises, explore
from vdlab.explore import engine, study
from vdlab.sandbox.student_code import StudentCodeError, run_student
from vdlab.sandbox.timelimit import StudentCodeTimeout, time_limit
from vdlab.sessions.pendulum.explorer import pendulum_model

LIMIT = 0.5  # [s] run_student's, the explorers' and parameter_study's here (check's is its own)
GRACE = 10.0  # [s] "stopped and answered": generous, for a loaded machine

# the explorers and parameter_study stop a solve after LIMIT, not 2 s (tests/conftest.py)
pytestmark = pytest.mark.usefixtures("short_explorer_limits")


def _recurse(depth=0):
    return _recurse(depth + 1)


def _recurse_then_loop():
    """Recurses as deep as Python allows, then loops there calling nothing. At that depth
    the time limit's own code cannot start either (RecursionError), and each level that
    RecursionError falls back to loops again: the limit must come back until it can act."""
    try:
        _recurse_then_loop()
    except RecursionError:
        while True:
            pass


def _swallow_sleep():
    while True:
        try:
            time.sleep(0.05)
        except:  # noqa: E722 -- what a careless student writes
            pass


def _swallow_twice():
    while True:
        try:
            try:
                time.sleep(0.05)
                x = 1  # noqa: F841
            except:  # noqa: E722
                pass
        except:  # noqa: E722
            pass


def _loop_in_except():
    try:
        while True:
            pass
    except StudentCodeTimeout:
        while True:
            pass


def _exit():
    exit()  # noqa: PLR1722 -- the builtin a student types (site's Quitter here)


def _keyboard_interrupt():
    raise KeyboardInterrupt


def _raise_system_exit():
    raise SystemExit


# what the student's code does -> words the message must contain
MISBEHAVIOURS = {
    "sys.exit(3)": (lambda: sys.exit(3), "sys.exit()"),
    "exit()": (_exit, "exit()"),
    "raise SystemExit": (_raise_system_exit, "SystemExit"),
    "raise KeyboardInterrupt": (_keyboard_interrupt, "KeyboardInterrupt"),
    "swallows the timeout around a sleep": (_swallow_sleep, "was stopped after"),
    "swallows it in two nested trys": (_swallow_twice, "was stopped after"),
    "loops in except StudentCodeTimeout": (_loop_in_except, "was stopped after"),
    "recurses forever": (_recurse, "RecursionError"),
    "recurses as deep as it can, then loops": (_recurse_then_loop, "was stopped after"),
}


WHERE = pytest.mark.parametrize("where", ["main thread", "thread"])
WHAT = pytest.mark.parametrize("name", list(MISBEHAVIOURS))


def answered(where: str, func):
    """(func's result, seconds) run in the main thread or another one."""
    start = time.perf_counter()
    result = func() if where == "main thread" else in_thread(func, LIMIT + GRACE + 20)
    return result, time.perf_counter() - start


def pendulum_eom_that(name: str):
    """A right pendulum_eom, except at L = 2.5 m, where it misbehaves."""
    misbehave, _words = MISBEHAVIOURS[name]

    def eom(t, z, g, L, b, m):
        if L == 2.5:
            misbehave()
        return vdlab.pendulum_eom(t, z, g, L, b, m)
    return eom


def _frames(frame):
    while frame is not None:
        yield frame
        frame = frame.f_back


# --------------------------------------------------------------------- run_student itself
@pytest.mark.timeout(60)
@WHERE
@WHAT
def test_run_student_reports_what_the_code_did(where, name):
    misbehave, words = MISBEHAVIOURS[name]

    def run():
        with pytest.raises(StudentCodeError) as caught:
            run_student(misbehave, limit=LIMIT, what="Your eom")
        return caught.value

    error, took = answered(where, run)
    assert words in str(error)
    assert str(error).startswith("Your eom")
    assert took < LIMIT + GRACE
    assert sys.gettrace() is None and sys.getprofile() is None  # the hooks are put back


# --------------------------------------------------------------------- a real explorer
@pytest.mark.timeout(60)
@WHERE
@WHAT
def test_the_explorer_shows_what_the_code_did_and_goes_on(where, name):
    def run():
        e = explore.pendulum(pendulum_eom_that(name)).explorer
        assert e.error is None  # the handout's L: fine
        e.sliders["L"].value = 2.5  # the slider reaches the bad branch
        bad = e.error
        e.sliders["L"].value = 2.0  # and the explorer still works afterwards
        return bad, e.error, e.result

    (bad, after, result), took = answered(where, run)
    _misbehave, words = MISBEHAVIOURS[name]
    assert bad is not None and words in bad
    assert "pendulum_eom" in bad or "eom" in bad  # names whose code it was
    assert after is None and result is not None and len(result["t"]) > 10
    assert took < 3 * engine.TIME_LIMIT + GRACE  # (three solves)


# --------------------------------------------------------------------- check()
@pytest.mark.timeout(60)
@WHERE
@WHAT
def test_check_answers_with_what_the_code_did(where, name, monkeypatch):
    """With check's own limit (40 calls that recurse 1000 deep need more than 0.5 s), but
    for the code that always runs into it, which is stopped after 1 s here."""
    misbehave, words = MISBEHAVIOURS[name]
    if words == "was stopped after":
        monkeypatch.setattr(exercises, "TIME_LIMIT", 1.0)

    def student(t, z, g, L, b, m):
        misbehave()

    result, took = answered(where, lambda: exercises.check("pendulum_eom", student))
    assert not result.passed
    assert words in result.message or (words == "was stopped after"
                                       and "stopped after" in result.message)
    assert took < exercises.TIME_LIMIT + GRACE


# --------------------------------------------------------------------- parameter_study
@pytest.mark.timeout(60)
@WHERE
@WHAT
def test_a_parameter_study_stops_and_names_the_value(where, name):
    model = pendulum_model(pendulum_eom_that(name))

    def run():
        with pytest.raises(StudentCodeError) as caught:
            study.parameter_study(model, L=[1.0, 2.5])
        return caught.value

    error, took = answered(where, run)
    _misbehave, words = MISBEHAVIOURS[name]
    assert words in str(error)
    assert str(error).startswith("L = 2.5 m: Your function eom")
    assert took < 2 * study.TIME_LIMIT + GRACE


# --------------------------------------------------------------------- the details
@pytest.mark.timeout(30)
def test_ordinary_exceptions_pass_through_unchanged():
    with pytest.raises(ZeroDivisionError):
        run_student(lambda: 1 / 0, limit=LIMIT)
    assert run_student(lambda a, b=0: a + b, 2, b=3, limit=LIMIT) == 5


@pytest.mark.timeout(30)
def test_a_real_interrupt_still_interrupts():
    """The Interrupt button sends SIGINT: that KeyboardInterrupt is the user's, not the code's."""
    def pressed():
        signal.raise_signal(signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        run_student(pressed, limit=LIMIT)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


@pytest.mark.timeout(30)
def test_an_outer_limit_passes_through_to_its_owner():
    def spin():
        while True:
            pass

    with pytest.raises(StudentCodeTimeout) as caught, time_limit(LIMIT, "The explorer"):
        run_student(spin, limit=60.0, what="Your eom")
    assert caught.value.what == "The explorer"


@pytest.mark.timeout(30)
@WHERE
def test_a_library_s_clean_up_runs_when_the_code_is_stopped(where):
    """numpy's errstate is put back although the time ran out inside it (library code is
    interrupted once at most, so its `with` blocks end properly)."""
    before = np.geterr()

    def student():
        with np.errstate(all="ignore"):
            while True:
                try:
                    np.float64(1.0) / 0.0
                except:  # noqa: E722
                    pass

    def run():
        with pytest.raises(StudentCodeError):
            run_student(student, limit=LIMIT)
        return np.geterr()

    after, _took = answered(where, run)
    assert after == before


@pytest.mark.timeout(30)
def test_a_timer_someone_else_set_rings_on_time():
    """pytest-timeout (and others) use SIGALRM too: their timer keeps its time and handler."""
    rang = []  # for each ring: was the student's code running?
    running = [False]

    def theirs(signum, frame):
        rang.append(running[0])

    def student():
        running[0] = True
        try:
            _swallow_sleep()
        finally:
            running[0] = False

    previous = signal.signal(signal.SIGALRM, theirs)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.4)
        with pytest.raises(StudentCodeError):
            run_student(student, limit=0.8)
        assert rang == [True]  # it rang once, during the student's code
        before_set = time.perf_counter()
        signal.setitimer(signal.ITIMER_REAL, 3.0)
        after_set = time.perf_counter()
        run_student(lambda: None, limit=LIMIT)
        before_read = time.perf_counter()
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        after_read = time.perf_counter()
        # given back with the time it had left (the kernel's timer went on meanwhile; it
        # counts in its own ticks, hence 0.01 s either way)
        assert 3.0 - (after_read - before_set) - 0.01 <= left \
            <= 3.0 - (before_read - after_set) + 0.01
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.mark.timeout(30)
def test_swallowing_is_named_in_the_message():
    with pytest.raises(StudentCodeError, match="caught the time limit's exception"):
        run_student(_swallow_sleep, limit=LIMIT)


# --------------------------------------------------------------------- in a real kernel
KERNEL_CELL = """
import numpy as np
import vdlab
from vdlab import explore

def eom(t, z, g, L, b, m):
    if L == 2.5:
        exit()  # IPython's exit(): it would shut the kernel down after this cell
    return vdlab.pendulum_eom(t, z, g, L, b, m)

box = explore.pendulum(eom)
box.explorer.sliders["L"].value = 2.5
print("ERROR:", box.explorer.error)
"""


@pytest.mark.timeout(180)
def test_exit_in_an_explorer_leaves_a_real_kernel_running():
    jupyter_client = pytest.importorskip("jupyter_client")
    km, kc = jupyter_client.manager.start_new_kernel(
        kernel_name="python3", env={**os.environ, "MPLBACKEND": "Agg"})
    try:
        printed = []

        def collect(msg):
            if msg["msg_type"] == "stream":
                printed.append(msg["content"]["text"])

        kc.execute_interactive(KERNEL_CELL, timeout=120, output_hook=collect)
        time.sleep(1.0)  # exit() would stop the kernel's loop 0.1 s after the cell
        kc.execute_interactive("print('alive', 6 * 7)", timeout=60, output_hook=collect)
        text = "".join(printed)
        assert "ERROR: Your function eom called exit()" in text
        assert "alive 42" in text
        assert km.is_alive()
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


@pytest.mark.timeout(30)
def test_garbage_is_not_finalized_inside_the_students_code():
    """The cycle collector would run any garbage's finalizer in whatever frame is running:
    inside the student's code, at the deepest point of a recursion, it cannot start."""
    import gc

    inside = []  # for each finalizer run: was the student's code on the stack?

    class Garbage:
        def __del__(self):
            inside.append(any(f.f_code is allocate.__code__ for f in _frames(sys._getframe())))

    def allocate():
        return len([[i] for i in range(20_000)])  # far past the collector's threshold

    loop = Garbage()
    loop.me = loop  # a reference cycle: only the collector frees it
    del loop
    assert gc.isenabled()
    assert run_student(allocate, limit=LIMIT) == 20_000
    assert gc.isenabled()  # switched on again
    gc.collect()
    assert inside == [False]  # finalized once, after the student's code
