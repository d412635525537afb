"""The cells of a graded submission: a loop that catches the interrupt is stopped and the
rest graded; a huge output is cut, not fatal (vdlab.grading.execute.GuardedExecute, the
nbgrader Execute preprocessor autograde runs, with a real kernel)."""

from __future__ import annotations

import os

import pytest
from nbformat.v4 import new_code_cell, new_notebook

pytest.importorskip("nbgrader")

from vdlab.grading import resources  # noqa: E402
from vdlab.grading.execute import GuardedExecute  # noqa: E402

CATCHES_INTERRUPT = """import time
while True:
    try:
        time.sleep(0.05)
    except KeyboardInterrupt:
        pass"""


def _run(*sources: str, **settings):
    nb = new_notebook(cells=[new_code_cell(s) for s in sources],
                      metadata={"kernelspec": {"name": "python3", "language": "python",
                                               "display_name": "Python 3"}})
    nb, _ = GuardedExecute(**settings).preprocess(nb, {"metadata": {"path": "."}})
    return nb.cells


def _text(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


@pytest.mark.timeout(300)
@pytest.mark.xfail(strict=True, reason="not fixed: see vdlab/grading/execute.py's docstring")
def test_a_loop_that_catches_the_interrupt_is_stopped_and_the_rest_runs_with_its_names():
    # nbgrader's own Execute interrupts the loop, which goes on: every later cell then
    # waits behind it and times out too
    cells = _run("x = 41", CATCHES_INTERRUPT, "print(x + 1)", timeout=2)
    assert _text(cells[2]) == "42\n"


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
