"""run_student leaves the process as it found it (issue 31, item 2)."""

from __future__ import annotations

import os
import sys

import pytest

from vdlab.sandbox.student_code import run_student


@pytest.mark.timeout(60)
def test_streams_and_the_recursion_limit_are_put_back(capsys):
    depth = sys.getrecursionlimit()

    def careless():
        sys.stdout = None
        sys.stderr = open(os.devnull, "w")  # noqa: SIM115 (the student's own stream)
        sys.setrecursionlimit(50_000)
        return 1

    assert run_student(careless) == 1
    print("still printed")
    assert "still printed" in capsys.readouterr().out
    assert sys.getrecursionlimit() == depth


@pytest.mark.timeout(60)
def test_streams_are_put_back_when_the_code_fails_too(capsys):
    def fails():
        sys.stdout = None
        raise ValueError("no")

    with pytest.raises(ValueError, match="no"):
        run_student(fails)
    print("still printed")
    assert "still printed" in capsys.readouterr().out


@pytest.mark.timeout(60)
@pytest.mark.skipif(not hasattr(os, "fork"), reason="no os.fork here")
def test_a_forked_child_ends_instead_of_running_the_caller_s_code(tmp_path):
    marker = tmp_path / "after"

    def forks():
        return os.fork()

    child = run_student(forks)  # in the child this call never returns
    with marker.open("a") as f:  # so only the parent writes a line here
        f.write(f"{os.getpid()}\n")
    assert child > 0
    _, status = os.waitpid(child, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    assert marker.read_text().split() == [str(os.getpid())]


@pytest.mark.timeout(60)
def test_what_the_code_prints_is_cut_with_a_note_of_the_rest(capsys):
    from vdlab.sandbox.student_code import MAX_PRINT

    def chatty():
        for _ in range(1000):
            print("x" * 999)  # 1 MB, with the newlines
        print("late", file=sys.stderr)
        return 2

    assert run_student(chatty) == 2
    out, err = capsys.readouterr()
    assert out.startswith("x" * 999 + "\n")
    shown = out.split("\n… ")[0]
    assert len(shown) == MAX_PRINT
    assert f"{1_000_000 - MAX_PRINT:,} more characters printed by the student's code" in out
    assert err == "late\n"  # (under the limit: all of it, and no note)


@pytest.mark.timeout(60)
def test_a_thread_left_running_is_stopped_and_said():
    import threading
    import time

    from vdlab.sandbox.student_code import StudentCodeError

    ticks = []

    def background():
        while True:
            ticks.append(1)
            time.sleep(0.001)

    def starts_a_thread():
        threading.Thread(target=background, name="ticker", daemon=True).start()
        return 3

    with pytest.raises(StudentCodeError, match=r"started a thread \(ticker\).*vdlab stopped it"):
        run_student(starts_a_thread)
    assert not any(t.name == "ticker" and t.is_alive() for t in threading.enumerate())
    count = len(ticks)
    time.sleep(0.05)
    assert len(ticks) == count


@pytest.mark.timeout(60)
def test_a_thread_that_ended_or_a_pool_the_code_shut_down_is_no_error():
    import threading
    from concurrent.futures import ThreadPoolExecutor

    def joins():
        worker = threading.Thread(target=lambda: None)
        worker.start()
        worker.join()
        with ThreadPoolExecutor(2) as pool:
            return sum(pool.map(abs, [-1, -2]))

    assert run_student(joins) == 3
