"""A time limit nothing in the student's code can switch off (issue 31, item 1).

In the main thread the limit is a timer signal; code that replaces its handler, cancels
or sets anew its timer, or blocks it is stopped all the same by the watchdog's backstop,
and told what it did; afterwards the signal is as it was. Loops in an __exit__ or a
__del__ are stopped too.
"""

from __future__ import annotations

import signal
import textwrap

import pytest

from vdlab.sandbox.student_code import StudentCodeError, run_student

SWITCHES = {
    "ignored": (lambda: signal.signal(signal.SIGALRM, signal.SIG_IGN), "ignore the timer's signal"),
    "own handler": (lambda: signal.signal(signal.SIGALRM, lambda *a: None),
                    "replaced the timer's signal handler"),
    "cancelled": (lambda: signal.setitimer(signal.ITIMER_REAL, 0), "cancelled the timer"),
    "set anew": (lambda: signal.alarm(100), "set the timer anew"),
    "blocked": (lambda: signal.pthread_sigmask(signal.SIG_BLOCK, [signal.SIGALRM]), ""),
}


def _state():
    return (signal.getsignal(signal.SIGALRM), signal.getitimer(signal.ITIMER_REAL),
            signal.pthread_sigmask(signal.SIG_BLOCK, []))


@pytest.mark.timeout(60)
@pytest.mark.parametrize("how", list(SWITCHES))
def test_a_loop_that_switched_the_limit_off_is_stopped_and_told(how):
    switch, words = SWITCHES[how]
    before = _state()

    def student():
        switch()
        while True:
            pass

    with pytest.raises(StudentCodeError, match="did not finish within its time limit") as error:
        run_student(student, limit=0.3, what="Your eom")
    # (a blocked signal still reaches Python through another thread: stopped as usual)
    assert words in str(error.value), str(error.value)
    if words:
        assert "switched vdlab's time limit off" in str(error.value)
    assert _state() == before


@pytest.mark.timeout(60)
def test_a_loop_that_catches_the_stop_and_turns_every_hook_off_is_stopped():
    import sys

    def student():
        signal.signal(signal.SIGALRM, signal.SIG_IGN)
        while True:
            try:
                while True:
                    pass
            except BaseException:
                sys.settrace(None)
                sys.setprofile(None)

    with pytest.raises(StudentCodeError, match="time limit"):
        run_student(student, limit=0.3, what="Your eom")


class _SlowExit:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        while True:
            pass


class _SlowDel:
    def __del__(self):
        while True:
            pass


@pytest.mark.timeout(60)
@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
@pytest.mark.parametrize("where", ["__exit__", "__del__"])
def test_a_loop_in_clean_up_code_is_stopped(where):
    def student():
        if where == "__exit__":
            with _SlowExit():
                pass
        else:
            obj = _SlowDel()
            del obj
        while True:  # (a __del__'s exception is only printed by Python: the hooks go on)
            pass

    with pytest.raises(StudentCodeError, match="time limit"):
        run_student(student, limit=0.3, what="Your eom")


@pytest.mark.timeout(180)
def test_in_a_real_kernel_a_check_of_a_function_that_ignores_the_signal_ends():
    from jupyter_client.manager import start_new_kernel

    km, kc = start_new_kernel(kernel_name="python3")
    try:
        code = textwrap.dedent('''
            import signal
            from vdlab.exercises import check
            def pendulum_eom(t, z, g, L, b, m):
                signal.signal(signal.SIGALRM, signal.SIG_IGN)
                while True:
                    pass
            result = check("pendulum_eom", pendulum_eom)
            print(result.passed, "|", result.message)
            print(signal.getitimer(signal.ITIMER_REAL))
        ''')
        reply = kc.execute_interactive(code, timeout=150, output_hook=_collect)
        assert reply["content"]["status"] == "ok", reply["content"]
        printed = "".join(_printed)
        assert printed.startswith("False |"), printed
        assert "switched vdlab's time limit off" in printed, printed
        assert "(0.0, 0.0)" in printed  # no timer of vdlab's left running
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


_printed: list[str] = []


def _collect(message):
    if message["msg_type"] == "stream":
        _printed.append(message["content"]["text"])
