"""A small mutation pass: break the physics or the explorers on purpose, check the tests notice.

Each mutant is one textual edit of one file under vdlab/ (flip a sign, drop a term,
break a solve, break a slider callback). For each, the package is copied to a
temporary folder, the edit applied, and the listed tests run against the copy
(PYTHONPATH puts it first). A mutant is "caught" when those tests fail.

    python tools/mutate.py            # all mutants
    python tools/mutate.py tyre roads # only those whose names contain "tyre" or "roads"

Run by hand (it takes minutes); the closing notes quote its table.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Mutant:
    name: str
    file: str  # relative to vdlab/
    old: str  # must occur exactly once in the file
    new: str
    tests: tuple[str, ...]  # pytest arguments, relative to the repository


PHYSICS = ("tests/sessions/pendulum/test_pendulum.py",
           "tests/sessions/quarter_car/test_quarter_car.py", "tests/sessions/tyre/test_tyre.py")
EXPLORE = ("tests/test_explore.py", "tests/test_explore_study.py", "tests/test_explore_canvas.py")

MUTANTS = [
    Mutant("pendulum: gravity sign flipped", "sessions/pendulum/pendulum.py",
           "z2dot = -(g / L) * math.sin(z1)", "z2dot = (g / L) * math.sin(z1)", PHYSICS),
    Mutant("pendulum: damping term dropped", "sessions/pendulum/pendulum.py",
           "math.sin(z1) - (b / (m * L**2)) * z2", "math.sin(z1)", PHYSICS),
    Mutant("pendulum: damping scaled 1/(m L) instead of 1/(m L^2)", "sessions/pendulum/pendulum.py",
           "math.sin(z1) - (b / (m * L**2)) * z2", "math.sin(z1) - (b / (m * L)) * z2", PHYSICS),
    Mutant("1 mass: damper uses xdot only", "sessions/quarter_car/quarter_car.py",
           "- (c / m) * (z2 - ydot)", "- (c / m) * z2", PHYSICS),
    Mutant("1 mass: gravity dropped", "sessions/quarter_car/quarter_car.py",
           "z2dot = -g - (K / m) * (z1 - y)", "z2dot = -(K / m) * (z1 - y)", PHYSICS),
    Mutant("2 mass: wheel's suspension force sign", "sessions/quarter_car/quarter_car.py",
           "+ (K / mu) * (z1 - z3)", "- (K / mu) * (z1 - z3)", PHYSICS),
    Mutant("2 mass: tyre stiffness divided by ms", "sessions/quarter_car/quarter_car.py",
           "-g - (kt / mu) * (z3 - y)", "-g - (kt / ms) * (z3 - y)", PHYSICS),
    Mutant("tyre: Magic Formula sign", "sessions/tyre/wheel.py",
           "    return -D * math.sin(C * math.atan(Bs))",
           "    return D * math.sin(C * math.atan(Bs))", PHYSICS),
    Mutant("tyre: wheel torque R fx sign", "sessions/tyre/tyre.py",
           "T / J - (R / J) * fx", "T / J + (R / J) * fx", PHYSICS),
    Mutant("tyre: slip divides by the smaller speed", "sessions/tyre/wheel.py",
           "return (Vx - wR) / max(abs(Vx), abs(wR))", "return (Vx - wR) / min(abs(Vx), abs(wR))",
           PHYSICS),
    Mutant("roads: sine road's ydot drops omega", "sessions/quarter_car/roads.py",
           "checked quickly\n            return a * math.sin(w * t), a * w * math.cos(w * t)",
           "checked quickly\n            return a * math.sin(w * t), a * math.cos(w * t)", PHYSICS),
    Mutant("solver: refine points shifted by one", "ode/_integrate.py",
           'fractions = np.arange(1, opts["refine"]) / opts["refine"]',
           'fractions = np.arange(0, opts["refine"]) / opts["refine"]',
           ("tests/test_solver.py",)),
    Mutant("braking: locked skid decelerates at a/2", "sessions/tyre/braking.py",
           "    x = x_lock + V * s - 0.5 * a * s**2\n    x[-1] = x_lock + V**2 / (2 * a)",
           "    x = x_lock + V * s - 0.25 * a * s**2\n    x[-1] = x_lock + V**2 / (4 * a)",
           ("tests/sessions/tyre/test_braking.py",)),
    Mutant("modes: damping ratio off by a factor 2", "sessions/quarter_car/ride.py",
           "-(a + b).real / (2 * omega_n)", "-(a + b).real / omega_n",
           ("tests/sessions/quarter_car/test_suspension.py",)),
    Mutant("roads: ISO 8608 class step 2x instead of 4x", "sessions/quarter_car/roads.py",
           "return 16 * 4.0**k * 1e-6", "return 16 * 2.0**k * 1e-6",
           ("tests/sessions/quarter_car/test_roads.py",)),
    Mutant("explore: slider callback does nothing", "explore/controls.py",
           "checked when it rests\n        self.update(moving=True)",
           "checked when it rests\n        pass", EXPLORE),
    Mutant("explore: the solve always raises", "explore/solving.py",
           "result = run_student(self.model.solve, dict(values),",
           "result = 0 * run_student(self.model.solve, dict(values),", EXPLORE),
    Mutant("explore: in-figure message never shown", "explore/drawing.py",
           'self.message.set_text("" if error is None else',
           'self.message.set_text("" if True else', EXPLORE),
    Mutant("explore: display units ignored (km/h read as m/s)", "explore/controls.py",
           "v[name] = self.model.parameters[name].from_display(value)",
           "v[name] = value", EXPLORE),
    Mutant("explore: exact quarter car, a power of expm(A h) off by one", "explore/solve.py",
           "powers[m:2 * m] = powers[:m] @ (powers[m - 1] @ powers[1])",
           "powers[m:2 * m] = powers[:m] @ powers[m - 1]",
           (*EXPLORE, "tests/sessions/quarter_car/test_explore_resolution.py")),
    Mutant("explore: frames never sent", "explore/drawing.py",
           "_canvas.send_frame(self.canvas, self.fig, background, answered, summary,\n"
           "                           self._solved_key, self.frames_ahead.gen)", "pass", EXPLORE),
    Mutant("solver: slow hand-over's remaining time |t_bound + t|", "ode/_integrate.py",
           "remaining, h_last = abs(t_bound - t), abs(t - stepper.t_old)",
           "remaining, h_last = abs(t_bound + t), abs(t - stepper.t_old)",
           ("tests/test_solver.py",)),
    Mutant("checker: 'wrong only in this case' sentence dropped", "exercises/_table.py",
           """    return f" It is wrong only in {these}: {'; '.join(bad)}.{ex.case_hint}\"""",
           '    return ""', ("tests/test_exercises.py",)),
]


def run(mutant: Mutant | None, tests: tuple[str, ...] = ()) -> tuple[str, float]:
    """Run the tests against a copy of vdlab with the mutant's edit (None: no edit)."""
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copytree(ROOT / "vdlab", Path(tmp) / "vdlab")
        if mutant is not None:
            tests = mutant.tests
            path = Path(tmp) / "vdlab" / mutant.file
            text = path.read_text()
            if text.count(mutant.old) != 1:
                return "STALE (edit not found once: update tools/mutate.py)", 0.0
            path.write_text(text.replace(mutant.old, mutant.new))
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-P", "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
             "-p", "no:nbval", *tests],
            cwd=ROOT, env={"PYTHONPATH": tmp, "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"},
            capture_output=True, text=True,
        )
        elapsed = time.perf_counter() - start
    return ("caught" if done.returncode != 0 else "MISSED"), elapsed


def main(*selections: str) -> int:
    chosen = [m for m in MUTANTS if not selections or any(s in m.name for s in selections)]
    # The control: without an edit the same tests must pass, or "caught" means nothing.
    everything = tuple(sorted({t for m in chosen for t in m.tests}))
    result, elapsed = run(None, everything)
    if result != "MISSED":
        print(f"the unmutated copy fails its tests ({result}): fix that first")
        return 2
    print(f"control (no edit): tests pass in {elapsed:.1f} s")
    missed = 0
    print(f"{'mutant':62s} {'result':10s} {'s':>6s}")
    for mutant in chosen:
        result, elapsed = run(mutant)
        missed += result != "caught"
        print(f"{mutant.name:62s} {result:10s} {elapsed:6.1f}", flush=True)
    print(f"{len(chosen) - missed} of {len(chosen)} caught")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
