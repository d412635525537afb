"""How late does the time limit stop student code?

Run by hand: .venv/bin/python benchmarks/timelimit.py [--rounds N]

The tests only tell "stopped" from "not stopped" (a loaded machine may add seconds);
this measures how far past its limit each kind of runaway code is stopped, in the main
thread (the alarm) and in another thread (the watchdog), and prints the median and the
worst over the rounds. Target: within 0.2 s of the limit on a quiet machine, except a
sleep in a thread, which Python cannot interrupt (it ends when the sleep does).
"""

from __future__ import annotations

import argparse
import os
import statistics
import threading
import time

from vdlab.sandbox.timelimit import StudentCodeTimeout, time_limit

LIMIT = 0.2  # [s]


def spin() -> None:
    while True:
        pass


def swallow() -> None:
    while True:
        try:
            time.sleep(0.05)
        except:  # noqa: E722 -- what a careless student writes
            pass


def recurse_then_loop() -> None:
    try:
        recurse_then_loop()
    except RecursionError:
        while True:
            pass


def sleep() -> None:
    time.sleep(1.0)


KINDS = {"endless loop": spin, "swallows the exception": swallow,
         "loops at the deepest recursion": recurse_then_loop, "sleeps 1 s": sleep}


def overshoot(func) -> float:
    """[s] how long past LIMIT func was stopped."""
    start = time.perf_counter()
    try:
        with time_limit(LIMIT):
            func()
    except StudentCodeTimeout:
        pass
    return time.perf_counter() - start - LIMIT


def in_thread(func) -> float:
    box = []
    worker = threading.Thread(target=lambda: box.append(overshoot(func)))
    worker.start()
    worker.join()
    return box[0]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=10)
    rounds = parser.parse_args().rounds
    print(f"limit {LIMIT} s, {rounds} rounds, load {os.getloadavg()[0]:.1f}")
    print(f"{'code':34} {'where':12} {'median [s]':>10} {'worst [s]':>10}")
    for name, func in KINDS.items():
        for where, run in (("main thread", overshoot), ("thread", in_thread)):
            late = [run(func) for _ in range(rounds)]
            print(f"{name:34} {where:12} {statistics.median(late):10.3f} {max(late):10.3f}")


if __name__ == "__main__":
    main()
