"""How long does a cold `import vdlab` take, and what does it drag in?

Run it by hand:   .venv/bin/python benchmarks/import_time.py
Options:          --repeat N     fresh interpreters to time (default 9)
                  --module NAME  import something else instead (e.g. scipy.integrate)

Each run starts a new Python, so nothing is cached in memory except what the
operating system keeps of the files; one untimed warm-up run comes first so
that every timed run sees the same warm file cache. The time is measured
inside the child around the import statement alone (interpreter start-up is
not vdlab's), and the median and the minimum are printed. The target for
vdlab is 0.5 s on the course machine. `import numpy` is timed the same way,
as the floor: on a busy machine both grow together.

Then one more child reports how many modules the import loaded and whether
the widget stack (ipywidgets, ipympl, IPython, PIL, matplotlib.pyplot) or
scipy is among them, and `python -X importtime` names the slowest imports.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys

HEAVY = ["ipywidgets", "anywidget", "ipympl", "IPython", "PIL", "matplotlib", "matplotlib.pyplot",
         "scipy", "scipy.integrate", "scipy.optimize"]

TIMED = """
import time
t0 = time.perf_counter()
import {module}
print(time.perf_counter() - t0)
"""

CENSUS = """
import json, sys
before = set(sys.modules)
import {module}
loaded = set(sys.modules) - before
print(json.dumps({{"count": len(loaded), "heavy": {{m: m in sys.modules for m in {heavy!r}}}}}))
"""


def run(code: str, *flags: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *flags, "-c", code], capture_output=True, text=True,
                          check=True)


def slowest_imports(module: str, n: int = 8) -> list[tuple[int, str]]:
    """The n imports with the largest cumulative time [us], from `python -X importtime`."""
    rows = []
    for line in run(f"import {module}", "-X", "importtime").stderr.splitlines():
        parts = line.split("|")
        if len(parts) == 3 and parts[1].strip().isdigit():
            rows.append((int(parts[1]), parts[2].rstrip()))
    return sorted(rows, reverse=True)[:n]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--module", default="vdlab")
    args = parser.parse_args()

    for module in dict.fromkeys([args.module, "numpy"]):  # numpy: the floor, for comparison
        timed = TIMED.format(module=module)
        run(timed)  # warm-up: fills the file cache, not counted
        times = [float(run(timed).stdout) for _ in range(args.repeat)]
        print(f"import {module}: median {statistics.median(times):.3f} s, "
              f"min {min(times):.3f} s over {args.repeat} fresh interpreters")

    census = json.loads(run(CENSUS.format(module=args.module, heavy=HEAVY)).stdout)
    print(f"modules loaded by the import: {census['count']}")
    for name, loaded in census["heavy"].items():
        print(f"  {name:20s} {'loaded' if loaded else 'not loaded'}")

    print("slowest imports (cumulative, from python -X importtime):")
    for micros, name in slowest_imports(args.module):
        print(f"  {micros / 1e6:6.3f} s  {name.strip()}")


if __name__ == "__main__":
    main()
