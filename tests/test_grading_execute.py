"""The cells of a graded submission: a loop that catches the interrupt is stopped and the
rest graded; a huge output is cut, not fatal (vdlab.grading.execute.GuardedExecute, the
nbgrader Execute preprocessor autograde runs, with a real kernel)."""

from __future__ import annotations

import os

import pytest
from nbformat.v4 import new_code_cell, new_notebook, new_output

pytest.importorskip("nbgrader")

from nbgrader.preprocessors import Execute  # noqa: E402
from traitlets.config import Config  # noqa: E402

from vdlab.grading import one_student, resources, sealed  # noqa: E402
from vdlab.grading.execute import GuardedExecute  # noqa: E402

CATCHES_INTERRUPT = """import time
while True:
    try:
        time.sleep(0.05)
    except KeyboardInterrupt:
        pass"""
CATCHES_EVERYTHING = """import time
while True:
    try:
        time.sleep(0.05)
    except BaseException:
        pass"""
IGNORES_SIGINT = """import signal, time
signal.signal(signal.SIGINT, signal.SIG_IGN)
while True:
    time.sleep(0.05)"""


def _run(*sources: str, executor=GuardedExecute, path: str = ".", **settings):
    nb = new_notebook(cells=[new_code_cell(s) for s in sources],
                      metadata={"kernelspec": {"name": "python3", "language": "python",
                                               "display_name": "Python 3"}})
    nb, _ = executor(**settings).preprocess(nb, {"metadata": {"path": path}})
    return nb.cells


def _text(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


def _pid(cell) -> int:
    return int(_text(cell).split()[-1])


def _descendants() -> set[int]:
    """The PIDs of this process's children, grandchildren, ... (zombies included)."""
    parent = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = open(f"/proc/{entry}/stat").read()  # noqa: SIM115
            except OSError:
                continue  # ended meanwhile
            parent[int(entry)] = int(stat.rsplit(")", 1)[1].split()[1])
    found, todo = set(), [os.getpid()]
    while todo:
        pid = todo.pop()
        children = {p for p, pp in parent.items() if pp == pid}
        found |= children
        todo.extend(children)
    return found


def _error_of(cell):
    errors = [o for o in cell.outputs if o.output_type == "error"]
    assert len(errors) == 1, cell.outputs
    return errors[0]


@pytest.mark.timeout(300)
@pytest.mark.parametrize("holds", [CATCHES_INTERRUPT, CATCHES_EVERYTHING, IGNORES_SIGINT],
                         ids=["except KeyboardInterrupt", "except BaseException",
                              "SIGINT ignored"])
def test_a_loop_that_catches_the_interrupt_is_stopped_and_the_rest_runs_with_its_names(holds):
    # nbgrader's own Execute interrupts the loop, which goes on: nbclient then gives up on
    # the whole notebook (CellTimeoutError: Timeout waiting for IOPub output)
    cells = _run("x = 41", holds, "print(x + 1)", timeout=2)
    assert _text(cells[2]) == "42\n"
    assert _error_of(cells[1]).ename == "CellTimeoutError"


@pytest.mark.timeout(300)
def test_the_stopped_cell_keeps_what_it_printed_and_says_why():
    cells = _run("print('started', flush=True)\n" + CATCHES_INTERRUPT, "print('next')",
                 timeout=2)
    assert cells[0].outputs[0].text == "started\n"
    error = _error_of(cells[0])
    assert error.evalue.startswith("the cell was stopped at the per-cell time limit (it kept "
                                   "running after the interrupt")
    assert "fresh kernel ran the cells above again" in error.evalue
    # what the student reads in the CSV and the feedback (one_student's words)
    assert one_student.error_text(error) == error.evalue
    assert _text(cells[1]) == "next\n"


@pytest.mark.timeout(400)
def test_two_such_cells_each_get_a_fresh_kernel_that_runs_every_cell_above_once():
    # the second fresh kernel runs again what the first one defined (b, and items' 2nd
    # append) as well as what the first kernel did; the held cells are not run again
    cells = _run("import os\nitems = [1]\nprint(os.getpid())", CATCHES_INTERRUPT,
                 "def b():\n    return len(items) + 1\nitems.append(2)\nprint(os.getpid())",
                 CATCHES_EVERYTHING, "print(items, b(), os.getpid())", timeout=2)
    assert _text(cells[4]).split()[:3] == ["[1,", "2]", "3"]
    pids = [_pid(cells[0]), _pid(cells[2]), _pid(cells[4])]
    assert len(set(pids)) == 3, pids  # three kernels: the first and two fresh ones
    for held in (cells[1], cells[3]):
        assert _error_of(held).evalue.startswith("the cell was stopped")


@pytest.mark.timeout(400)
def test_a_cell_above_that_holds_the_fresh_kernel_is_left_out_of_the_next_one(tmp_path):
    # the first cell ends on its first run; run again (its mark is there) it holds the kernel
    mark = tmp_path / "ran-once"
    first = (f"import os\nif os.path.exists({str(mark)!r}):\n"
             + "\n".join("    " + line for line in CATCHES_INTERRUPT.splitlines())
             + f"\nopen({str(mark)!r}, 'w').close()\nprint('first run')")
    before = _descendants()
    cells = _run(first, CATCHES_INTERRUPT, "y = 2", "print(y, 'after')", timeout=2)
    assert cells[0].outputs == [new_output("stream", name="stdout", text="first run\n")]
    assert "fresh kernel ran the cells above again" in _error_of(cells[1]).evalue
    assert _text(cells[3]) == "2 after\n"
    assert _descendants() <= before


@pytest.mark.timeout(400)
def test_no_kernel_process_is_left_behind():
    before = _descendants()
    cells = _run("import os\nprint(os.getpid())", CATCHES_INTERRUPT,
                 "import os\nprint(os.getpid())", timeout=2)
    kernels = {_pid(cells[0]), _pid(cells[2])}
    assert len(kernels) == 2
    assert not kernels & _descendants()
    assert _descendants() <= before
    for pid in kernels:  # killed and waited for, not even a zombie
        assert not os.path.exists(f"/proc/{pid}")


@pytest.mark.timeout(400)
def test_after_the_last_fresh_kernel_the_cells_left_are_marked_not_run():
    before = _descendants()
    cells = _run("x = 1", CATCHES_INTERRUPT, "x += 1", CATCHES_EVERYTHING, "print(x)",
                 timeout=2, max_fresh_kernels=1)
    assert "fresh kernel ran the cells above again" in _error_of(cells[1]).evalue
    assert "the cells below were not run" in _error_of(cells[3]).evalue
    error = _error_of(cells[4])
    assert error.evalue.startswith("not run: 2 cells above kept running")
    assert "cells 2, 4" in error.evalue and _text(cells[4]) == ""
    assert _descendants() <= before


@pytest.mark.timeout(400)
def test_a_normal_notebook_runs_as_with_nbgrader_s_own_execute_in_one_kernel():
    # nbgrader's Execute is the reference; a cell that lets the interrupt through (also one
    # that finishes its except block within the grace) keeps its kernel and its names
    sources = ["import os\nx = 41\nprint(os.getpid())",
               "from IPython.display import display\n"
               "display({'image/png': 'iVBORw0KGgo=', 'text/plain': 'fig'}, raw=True)\nx",
               "undefined_name",
               "import time\ntime.sleep(60)",
               "try:\n    time.sleep(60)\nexcept KeyboardInterrupt:\n    print('caught')",
               "print(x + 1, os.getpid())"]
    guarded = _run(*sources, timeout=2)
    reference = _run(*sources, timeout=2, executor=Execute)
    assert _pid(guarded[0]) == _pid(guarded[5])  # one kernel, never replaced
    assert _text(guarded[5]).split()[0] == "42"
    assert [o.ename for o in guarded[3].outputs] == ["KeyboardInterrupt", "CellTimeoutError"]
    for mine, theirs in zip(guarded, reference, strict=True):
        assert _without_digits(mine.outputs) == _without_digits(theirs.outputs)
        assert mine.execution_count == theirs.execution_count


@pytest.mark.timeout(400)
def test_in_sealed_grading_the_fresh_kernel_is_sealed_too(tmp_path):
    config = Config()  # as one_student's: sealed.grading_kernel names the kernel spec
    (tmp_path / "student").mkdir()
    with sealed.grading_kernel(config, tmp_path / "course", []):
        cells = _run("import os, vdlab\nx = 41\nprint(os.getpid())", CATCHES_INTERRUPT,
                     "print(x + 1, os.getpid())\n"
                     "vdlab.pendulum_eom(0, [0.1, 0], 9.81, 1.0, 0.0, 1.0)",
                     config=config, timeout=5, path=str(tmp_path / "student"))
    assert _text(cells[2]).split()[0] == "42"
    assert _pid(cells[0]) != int(_text(cells[2]).split()[1])
    assert "not available while grading" in _error_of(cells[2]).evalue


def _without_digits(outputs) -> list:
    return [{k: v for k, v in o.items() if k != "text"} | (
        {"text": "".join(c for c in o.text if not c.isdigit())} if "text" in o else {})
        for o in outputs]


@pytest.mark.timeout(300)
def test_a_huge_output_is_cut_as_it_arrives():
    cells = _run("print('a' * 3_000_000)", "for i in range(100_000): print(i)",
                 "from IPython.display import display\n"
                 "display({'image/png': 'A' * 3_000_000, 'text/plain': 'fig'}, raw=True)",
                 "print('still here')", timeout=60, max_text=10_000, max_data=100_000)
    for cell in cells[:2]:
        assert 10_000 <= len(_text(cell)) < 10_200
        assert _text(cell).endswith("output truncated after 10,000 characters] ...\n")
    data = cells[2].outputs[0].data
    assert "image/png" not in data and "an output of image/png, 3,000,000 characters" in \
        data["text/plain"]
    assert _text(cells[3]) == "still here\n"


@pytest.mark.timeout(60)
def test_workers_follow_the_cgroup_s_cpus_and_memory(tmp_path):
    """A hub server limited to 1 CPU and 1.5 GiB (cgroup v2) grades with 1 worker."""
    proc = tmp_path / "cgroup"
    proc.write_text("0::/user/hub\n")
    folder = tmp_path / "sys" / "user" / "hub"
    folder.mkdir(parents=True)
    (folder / "cpu.max").write_text("100000 100000\n")
    (folder / "memory.max").write_text(f"{3 * 2**29}\n")
    (folder / "memory.current").write_text(f"{2**30}\n")  # 0.5 GiB left
    meminfo = tmp_path / "meminfo"
    meminfo.write_text("MemTotal: 64000000 kB\nMemAvailable: 32000000 kB\n")
    assert resources.available_cpus(proc, tmp_path / "sys") == 1
    assert resources.available_memory(proc, tmp_path / "sys", meminfo) == 2**29
    (folder / "cpu.max").write_text("max 100000\n")  # no quota: the affinity decides
    assert resources.available_cpus(proc, tmp_path / "sys") == len(
        os.sched_getaffinity(0))
    assert resources.default_workers(cpus=8, memory=2**29) == 1  # 512 MiB: one worker
    assert resources.default_workers(cpus=8, memory=7 * resources.WORKER_MEMORY) == 7
    assert resources.default_workers(cpus=2, memory=None) == 2


@pytest.mark.timeout(60)
def test_cgroup_v1_limits_are_read_too(tmp_path):
    proc = tmp_path / "cgroup"
    proc.write_text("4:memory:/job\n2:cpu,cpuacct:/job\n")
    for controller, files in (("memory", {"memory.limit_in_bytes": 2**31,
                                          "memory.usage_in_bytes": 0}),
                              ("cpu,cpuacct", {"cpu.cfs_quota_us": 300000,
                                               "cpu.cfs_period_us": 100000})):
        folder = tmp_path / "sys" / controller / "job"
        folder.mkdir(parents=True)
        for name, value in files.items():
            (folder / name).write_text(f"{value}\n")
    assert resources.available_memory(proc, tmp_path / "sys", tmp_path / "none") == 2**31
    assert resources.available_cpus(proc, tmp_path / "sys") == min(
        3, len(os.sched_getaffinity(0)))
