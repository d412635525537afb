"""CONTRIBUTING.md's "add a session", done as written: six new files and a README line.

tests/toy_session/ holds a fourth session, a mass on a spring, as the six files a
contributor writes, at the paths they go to: the physics (vdlab/spring.py), the
exercise spec (vdlab/exercises/session4_spring.py), the explorer's model
(vdlab/explore/spring_model.py), the solution notebook, the physics test and the
corpus. These tests copy the package, its tests and notebooks to a temporary folder,
add the six files and the README line, run `python -m vdlab.student` there (`make
student`) and then, in a new Python that imports the copy, vdlab's own discovery and
the registry-driven tests: the new explorer, exercise, parameter table and notebook
must be found and tested with nothing else edited, the lecture notebook's explorers
included. (pytest does not collect tests/toy_session/ itself: tests/conftest.py leaves
it out.)
"""

from __future__ import annotations

import filecmp
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from vdlab import explore

ROOT = Path(__file__).resolve().parents[1]
TOY = ROOT / "tests" / "toy_session"
COPIED = ("vdlab", "tests", "notebooks")
README_LINE = "| 4 | a mass on a spring (the toy of tests/test_new_session.py) |\n"
# The files the toy adds, at their places in the repository.
SIX = sorted(str(p.relative_to(TOY)) for p in TOY.rglob("*") if p.is_file()
             and "__pycache__" not in p.parts)
SKIP = shutil.ignore_patterns("__pycache__", ".ipynb_checkpoints", ".pytest_cache",
                              "toy_session", "test-artifacts")
pytestmark = pytest.mark.timeout(600)


def _env(copy: Path) -> dict:
    """A Python (and its notebook kernels) that imports vdlab from the copy."""
    return {**os.environ, "PYTHONPATH": str(copy), "MPLBACKEND": "Agg"}


def _run(copy: Path, *args: str, timeout: float = 500) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], cwd=copy, env=_env(copy), text=True,
                          capture_output=True, timeout=timeout)


@pytest.fixture(scope="module")
def copy(tmp_path_factory) -> Path:
    """A copy of the repository's package, tests and notebooks with the toy session added
    as CONTRIBUTING.md says: its six files, a README line, then `make student`."""
    copy = tmp_path_factory.mktemp("with_a_new_session")
    for part in COPIED:
        shutil.copytree(ROOT / part, copy / part, ignore=SKIP)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, copy / name)
    for relative in SIX:
        (copy / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(TOY / relative, copy / relative)
    with (copy / "README.md").open("a", encoding="utf-8") as readme:
        readme.write(README_LINE)
    made = _run(copy, "-m", "vdlab.student")
    assert made.returncode == 0, made.stderr
    return copy


def test_the_toy_is_six_files_of_the_six_kinds():
    assert SIX == ["notebooks/solutions/04_spring.ipynb", "tests/corpus_session4.py",
                   "tests/test_spring.py", "vdlab/exercises/session4_spring.py",
                   "vdlab/explore/spring_model.py", "vdlab/spring.py"]


def test_nothing_else_was_edited(copy):
    """Against the repository: the six files and the generated student notebook are new,
    the README has one line more, and every other file is the same."""
    new, changed = [], []
    files = [copy / "pyproject.toml", copy / "README.md"]
    files += [p for part in COPIED for p in (copy / part).rglob("*") if p.is_file()]
    for path in sorted(p for p in files if "__pycache__" not in p.parts):
        relative = str(path.relative_to(copy))
        original = ROOT / relative
        if not original.exists():
            new.append(relative)
        elif not filecmp.cmp(path, original, shallow=False):
            changed.append(relative)
    assert new == sorted([*SIX, "notebooks/student/04_spring.ipynb"])
    assert changed == ["README.md"]


def test_discovery_finds_the_explorer_the_exercise_and_the_table(copy):
    code = """
import json
import vdlab.exercises, vdlab.spring
from vdlab import explore, parameters
print(json.dumps({
    "models": sorted(explore.MODELS), "explorer": explore.spring.__module__,
    "exercise": "spring_mass_eom" in vdlab.exercises.EXERCISES,
    "tables": [key for key in parameters.TABLES if key.startswith("vdlab.spring")],
    "module": vdlab.__file__}))
"""
    found = _run(copy, "-c", code, timeout=120)
    assert found.returncode == 0, found.stderr
    report = json.loads(found.stdout.splitlines()[-1])
    assert report["module"] == str(copy / "vdlab" / "__init__.py")  # the copy, not the repo
    assert report["models"] == sorted([*explore.MODELS, "spring"])
    assert report["explorer"] == "vdlab.explore.spring_model"
    assert report["exercise"]
    assert report["tables"] == ["vdlab.spring: Mass on a spring (Session 4)"]


# The registry-driven test files, each of which must test the new session.
REGISTRY_TESTS = ["tests/test_parameters.py", "tests/test_explore_study.py",
                  "tests/test_exercises.py", "tests/test_notebooks.py", "tests/test_explore.py",
                  "tests/test_explore_ahead.py", "tests/test_spring.py"]
NOTEBOOKS = ["notebooks/solutions/04_spring.ipynb", "notebooks/student/04_spring.ipynb"]


def test_the_registry_driven_tests_pick_the_new_session_up_and_pass(copy):
    """Every file above has tests of the spring, and they pass, as do both notebooks
    under nbval with tests/conftest.py's second run and key answers."""
    ran = _run(copy, "-m", "pytest", "-p", "no:xdist", "-p", "no:cacheprovider", "-q", "-rA",
               "--nbval-lax", "--nbval-current-env", "--nbval-cell-timeout=300",
               *REGISTRY_TESTS, *NOTEBOOKS, "-k", "spring")
    assert ran.returncode == 0, ran.stdout[-6000:] + ran.stderr[-2000:]
    # -rA lists every test that passed, one "PASSED <node id>" line each
    passed = [line.removeprefix("PASSED ") for line in ran.stdout.splitlines()
              if line.startswith("PASSED ")]
    for path in REGISTRY_TESTS + NOTEBOOKS:
        assert any(i.startswith(path + "::") for i in passed), f"{path} does not test the spring"
    assert any(i.endswith("::key answers") for i in passed)


def test_the_lecture_notebook_shows_the_new_explorer(copy):
    """The lecture notebook loops over the registry: run in the copy, it shows the toy's
    explorer too (tests/test_voila.py's check, there, counts four)."""
    ran = _run(copy, "-m", "pytest", "-p", "no:xdist", "-p", "no:cacheprovider", "-q",
               "tests/test_voila.py", "-k", "every_registered_explorer", timeout=300)
    assert ran.returncode == 0, ran.stdout[-3000:] + ran.stderr[-2000:]
    assert "1 passed" in ran.stdout, ran.stdout[-3000:]
