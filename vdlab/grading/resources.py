"""How many submissions to grade side by side: from the CPUs and memory this process
may actually use, not the host's.

On a JupyterHub server limited to 1 CPU and 1.5 GiB, ``os.cpu_count()`` still
says how many cores the host has; the limits are the CPU affinity and the
cgroup's quota (``cpu.max`` in cgroup v2, ``cpu.cfs_quota_us`` in v1) and its
memory limit (``memory.max``, ``memory.limit_in_bytes``), next to the memory
the kernel reports available (MemAvailable).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

MIB = 2**20
# [bytes] one worker: nbgrader's process (vdlab.grading.one_student) and its notebook's kernel.
# Measured by grading session 1's whole solution notebook as a submission while summing the
# PSS of the worker's process tree every 0.1 s (psutil): peak 244 MiB (nbgrader 0.9.6,
# Python 3.11, on the development machine). Rounded up for the other sessions (not measured).
WORKER_MEMORY = 300 * MIB
NO_LIMIT = 2**60  # cgroup v1 writes "no limit" as a number near 2**63


def _cgroup_dirs(proc_cgroup: Path, cgroup_root: Path) -> list[Path]:
    """This process's cgroup folders (v2's unified one, v1's per controller), innermost
    first, each followed by its parents (a limit may be set higher up)."""
    try:
        lines = proc_cgroup.read_text().splitlines()
    except OSError:
        return []
    out = []
    for line in lines:
        _id, controllers, path = line.split(":", 2)
        bases = [cgroup_root] if not controllers else \
            [cgroup_root / c for c in controllers.split(",")] + [cgroup_root / controllers]
        for base in bases:
            folder = base / path.lstrip("/")
            while True:
                out.append(folder)
                if folder == base:
                    break
                folder = folder.parent
    return out


def _read(folder: Path, name: str) -> str | None:
    try:
        return (folder / name).read_text().strip()
    except OSError:
        return None


def available_cpus(proc_cgroup: Path = Path("/proc/self/cgroup"),
                   cgroup_root: Path = Path("/sys/fs/cgroup")) -> int:
    """CPUs this process may use: its affinity, lowered by any cgroup quota."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cpus = os.cpu_count() or 1
    for folder in _cgroup_dirs(proc_cgroup, cgroup_root):
        quota = period = None
        v2 = _read(folder, "cpu.max")
        if v2:
            quota, period = (v2.split() + ["100000"])[:2]
        elif _read(folder, "cpu.cfs_quota_us"):
            quota, period = _read(folder, "cpu.cfs_quota_us"), _read(folder, "cpu.cfs_period_us")
        if quota not in (None, "max", "-1") and period:
            cpus = min(cpus, max(1, math.floor(int(quota) / int(period))))
    return max(1, cpus)


def available_memory(proc_cgroup: Path = Path("/proc/self/cgroup"),
                     cgroup_root: Path = Path("/sys/fs/cgroup"),
                     meminfo: Path = Path("/proc/meminfo")) -> int | None:
    """Bytes this process may still use: MemAvailable, lowered by any cgroup limit less
    what the cgroup already uses; None when nothing says."""
    found = []
    text = _read(meminfo.parent, meminfo.name) or ""
    for line in text.splitlines():
        if line.startswith("MemAvailable:"):
            found.append(int(line.split()[1]) * 1024)
    for folder in _cgroup_dirs(proc_cgroup, cgroup_root):
        for limit_name, used_name in (("memory.max", "memory.current"),
                                      ("memory.limit_in_bytes", "memory.usage_in_bytes")):
            limit = _read(folder, limit_name)
            if limit and limit != "max" and int(limit) < NO_LIMIT:
                used = _read(folder, used_name)
                found.append(max(0, int(limit) - int(used or 0)))
    return min(found) if found else None


def default_workers(cpus: int | None = None, memory: int | None = None) -> int:
    """One worker per available CPU, as many as the available memory holds (at least 1)."""
    cpus = available_cpus() if cpus is None else cpus
    memory = available_memory() if memory is None else memory
    by_memory = cpus if memory is None else memory // WORKER_MEMORY
    return max(1, min(cpus, by_memory))
