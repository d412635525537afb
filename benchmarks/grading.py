"""How long does grading a class take with `python -m vdlab.grading`?

Run it by hand:   .venv/bin/python benchmarks/grading.py --session 1 --students 4 --workers 2
(needs the grading extra: pip install -e '.[grading]')

It releases a session's solution notebook with nbgrader's generate_assignment,
submits it for --students students (the solutions themselves: every cell runs,
every test passes, so this is the full cost of a notebook), grades them with
vdlab.grading's grade_class and reports

    wall     the time the whole class took, and per notebook (wall / students)
    CPU      the CPU time of every process the grading started (nbgrader, kernels),
             per notebook: on a shared machine this is the steadier number
    class    the projection for 200 students x 3 sessions on --workers cores:
             CPU per notebook x 600 / workers (grading is CPU-bound; each session
             costs about what the measured one does, so measure each with --session),
             and wall per notebook x 600 (what this run's machine, with its load, gives)

With --nbgrader it then grades the same class with nbgrader's own sequential
``nbgrader autograde`` (one process, unsealed, python3 kernel) and prints its CPU per
notebook too, the number issue 28 asks sealed grading to stay below.

The machine's load average is printed with the numbers: other programs sharing
the cores make the wall times longer, not the CPU times.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from vdlab.grading.autograde import grade_class

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = {1: "01_pendulum.ipynb", 2: "02_quarter_car.ipynb", 3: "03_tyre_braking.ipynb"}


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _nbgrader_autograde(course: Path) -> tuple[float, float]:
    """(wall, CPU) of ``nbgrader autograde`` grading every submission of the course."""
    cpu0, wall0 = _children_cpu(), time.perf_counter()
    subprocess.run([sys.executable, "-m", "nbgrader", "autograde", "bench", "--force"],
                   cwd=course, check=True, capture_output=True)
    return time.perf_counter() - wall0, _children_cpu() - cpu0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--session", type=int, choices=sorted(NOTEBOOKS), default=1)
    parser.add_argument("--students", type=int, default=4)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--cell-timeout", type=int, default=120)
    parser.add_argument("--nbgrader", action="store_true",
                        help="also time nbgrader's own sequential autograde of the class")
    args = parser.parse_args()

    os.environ["PATH"] = str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"]
    os.environ.setdefault("MPLBACKEND", "Agg")
    name = NOTEBOOKS[args.session]
    course = Path(tempfile.mkdtemp(prefix="vdlab-bench-grading-"))
    try:
        (course / "source/bench").mkdir(parents=True)
        shutil.copy(ROOT / "notebooks/solutions" / name, course / "source/bench")
        subprocess.run([sys.executable, "-m", "nbgrader", "generate_assignment", "bench",
                        "--create"], cwd=course, check=True, capture_output=True)
        for k in range(args.students):
            folder = course / "submitted" / f"student{k:03d}" / "bench"
            folder.mkdir(parents=True)
            shutil.copy(ROOT / "notebooks/solutions" / name, folder)
        cpu0, wall0 = _children_cpu(), time.perf_counter()
        _path, rows = grade_class(course, "bench", workers=args.workers,
                                  cell_timeout=args.cell_timeout, submission_timeout=1800)
        wall, cpu = time.perf_counter() - wall0, _children_cpu() - cpu0
        own = _nbgrader_autograde(course) if args.nbgrader else None
    finally:
        shutil.rmtree(course, ignore_errors=True)
    failed = [r for r in rows if r.status != "graded"]
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    per_cpu = cpu / args.students
    print(f"session {args.session} ({name}), {args.students} students, {args.workers} workers, "
          f"load average {load}")
    print(f"  wall  {wall:7.1f} s for the class, {wall / args.students:6.1f} s per notebook "
          f"(each submission {min(r.seconds for r in rows):.1f} … "
          f"{max(r.seconds for r in rows):.1f} s in its worker)")
    print(f"  CPU   {cpu:7.1f} s for the class, {per_cpu:6.1f} s per notebook")
    print(f"  class 200 students x 3 sessions on {args.workers} cores: about "
          f"{per_cpu * 600 / args.workers / 60:.0f} min ({per_cpu * 600 / 3600:.1f} CPU hours); "
          f"at this run's wall per notebook {wall / args.students * 600 / 60:.0f} min")
    if own is not None:
        print(f"  nbgrader's own sequential autograde: {own[1] / args.students:6.1f} s CPU and "
              f"{own[0] / args.students:6.1f} s wall per notebook")
    if failed:
        print(f"  {len(failed)} submissions failed: {failed[0].status}")


if __name__ == "__main__":
    main()
