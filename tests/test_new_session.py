"""CONTRIBUTING.md's "add a session", done as written: one session folder, one notebook,
one tests folder, and nothing else edited by hand.

tests/toy_session/ holds a toy session, a mass on a spring, as the files a contributor
writes, at the paths they go to: the session folder vdlab/sessions/spring/ (its record
``__init__.py``, the physics ``spring.py``, the exercise spec ``exercises.py``, the
explorer's model ``explorer.py``), the solution notebook
notebooks/solutions/04_spring.ipynb, and the tests folder tests/sessions/spring/ (the
physics test ``test_spring.py`` and ``corpus.py``). The toy is written as Session 4; it
is installed numbered after the last real session, N = the largest number in
vdlab.sessions.SESSIONS + 1, so that it never takes a real session's number: its
record's ``number=4`` and ``"04_spring.ipynb"`` become N's, and its notebook goes to
notebooks/solutions/NN_spring.ipynb. None of the paths it is installed at may exist in
the repository (a test says so), so it shadows and overwrites nothing.

These tests copy the package, its tests and notebooks, pyproject.toml and README.md to a
temporary folder, install the toy there, run `python -m vdlab.student` there (`make
student`, which also writes the README's sessions table from the registry) and then, in
a new Python that imports the copy, vdlab's own discovery and the registry-driven tests:
the new explorer, exercise, parameter table and notebook must be found and tested with
nothing else edited, the lecture notebook's explorers included. (pytest does not collect
tests/toy_session/ itself: tests/conftest.py leaves it out.)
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
from vdlab.sessions import SESSIONS

ROOT = Path(__file__).resolve().parents[1]
TOY = ROOT / "tests" / "toy_session"
COPIED = ("vdlab", "tests", "notebooks")
# The toy's files, at their places in the repository, as written (Session 4).
TOY_FILES = sorted(str(p.relative_to(TOY)) for p in TOY.rglob("*") if p.is_file()
                   and "__pycache__" not in p.parts)
RECORD = "vdlab/sessions/spring/__init__.py"
TITLE = "A mass on a spring"  # the record's title
# Installed, the toy is the session after the last real one.
NUMBER = max(s.number for s in SESSIONS.values()) + 1
NOTEBOOK = f"{NUMBER:02d}_spring.ipynb"
WRITTEN_AS = {"number=4": f"number={NUMBER}", '"04_spring.ipynb"': f'"{NOTEBOOK}"'}


def _installed(relative: str) -> str:
    """Where a toy file goes in the repository (the notebook under its session's number)."""
    return ("notebooks/solutions/" + NOTEBOOK
            if relative == "notebooks/solutions/04_spring.ipynb" else relative)


INSTALLED = sorted(_installed(r) for r in TOY_FILES)
STUDENT = f"notebooks/student/{NOTEBOOK}"  # what `make student` adds
SKIP = shutil.ignore_patterns("__pycache__", ".ipynb_checkpoints", ".pytest_cache",
                              "toy_session", "test-artifacts")
pytestmark = pytest.mark.timeout(600)


def _env(copy: Path) -> dict:
    """A Python (and its notebook kernels) that imports vdlab from the copy."""
    return {**os.environ, "PYTHONPATH": str(copy), "MPLBACKEND": "Agg"}


def _run(copy: Path, *args: str, timeout: float = 500) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], cwd=copy, env=_env(copy), text=True,
                          capture_output=True, timeout=timeout)


def _install(relative: str, copy: Path) -> None:
    """One toy file into the copy; its record renumbered to NUMBER."""
    target = copy / _installed(relative)
    target.parent.mkdir(parents=True, exist_ok=True)
    if relative != RECORD:
        shutil.copy(TOY / relative, target)
        return
    text = (TOY / relative).read_text(encoding="utf-8")
    for written, installed in WRITTEN_AS.items():
        assert text.count(written) == 1, f"{RECORD} must say {written} once"
        text = text.replace(written, installed)
    target.write_text(text, encoding="utf-8")


@pytest.fixture(scope="module")
def copy(tmp_path_factory) -> Path:
    """A copy of the repository's package, tests and notebooks with the toy session added
    as CONTRIBUTING.md says: its files, then `make student`."""
    copy = tmp_path_factory.mktemp("with_a_new_session")
    for part in COPIED:
        shutil.copytree(ROOT / part, copy / part, ignore=SKIP)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, copy / name)
    for relative in TOY_FILES:
        _install(relative, copy)
    made = _run(copy, "-m", "vdlab.student")
    assert made.returncode == 0, made.stderr
    return copy


def test_the_toy_is_one_session_folder_one_notebook_one_tests_folder():
    assert TOY_FILES == sorted([
        "vdlab/sessions/spring/__init__.py", "vdlab/sessions/spring/spring.py",
        "vdlab/sessions/spring/exercises.py", "vdlab/sessions/spring/explorer.py",
        "notebooks/solutions/04_spring.ipynb",
        "tests/sessions/spring/corpus.py", "tests/sessions/spring/test_spring.py"])


def test_the_toy_shadows_and_overwrites_nothing_in_the_repository():
    """Installed, the toy adds files only: none of its paths, nor its folders, exist in the
    repository, its name and physics module are no real session's, and its test's
    basename is unique in the tests tree (pytest imports test files by basename)."""
    assert [p for p in [*INSTALLED, STUDENT] if (ROOT / p).exists()] == []
    for folder in ("vdlab/sessions/spring", "tests/sessions/spring"):
        assert not (ROOT / folder).exists(), folder
    assert "spring" not in SESSIONS
    assert all("spring" not in s.physics for s in SESSIONS.values())  # vdlab.spring
    assert not (ROOT / "vdlab" / "spring.py").exists()
    assert not (ROOT / "vdlab" / "spring").exists()
    toy_tests = {Path(p).name for p in TOY_FILES if Path(p).name.startswith("test_")}
    clashes = [str(p.relative_to(ROOT)) for p in (ROOT / "tests").rglob("test_*.py")
               if p.name in toy_tests and TOY not in p.parents]
    assert clashes == []


def test_the_toy_is_installed_after_the_last_real_session(copy):
    record = (copy / RECORD).read_text(encoding="utf-8")
    assert f"number={NUMBER}," in record and f'notebook="{NOTEBOOK}"' in record
    solutions = copy / "notebooks" / "solutions"
    assert [p.name for p in solutions.glob("*_spring.ipynb")] == [NOTEBOOK]


def test_nothing_else_was_edited(copy):
    """Against the repository: the toy's files and the generated student notebook are new,
    the README (its sessions table, which `make student` writes from the registry) has the
    toy's row, and every other file is the same."""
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
    assert new == sorted([*INSTALLED, STUDENT])
    assert changed == ["README.md"]
    assert TITLE not in (ROOT / "README.md").read_text(encoding="utf-8")
    assert TITLE in (copy / "README.md").read_text(encoding="utf-8")


def test_discovery_finds_the_explorer_the_exercise_and_the_table(copy):
    code = """
import json
import vdlab, vdlab.exercises, vdlab.sessions.spring.spring
from vdlab import explore, parameters
from vdlab.sessions import SESSIONS
print(json.dumps({
    "models": sorted(explore.MODELS), "explorer": explore.spring.__module__,
    "exercise": "spring_mass_eom" in vdlab.exercises.EXERCISES,
    "tables": [key for key in parameters.TABLES if key.startswith("vdlab.sessions.spring")],
    "physics": vdlab.spring.__name__, "function": vdlab.spring_mass_eom.__module__,
    "session": [SESSIONS["spring"].number, SESSIONS["spring"].notebook],
    "module": vdlab.__file__}))
"""
    found = _run(copy, "-c", code, timeout=120)
    assert found.returncode == 0, found.stderr
    report = json.loads(found.stdout.splitlines()[-1])
    assert report["module"] == str(copy / "vdlab" / "__init__.py")  # the copy, not the repo
    assert report["models"] == sorted([*explore.MODELS, "spring"])
    assert report["explorer"] == "vdlab.sessions.spring.explorer"
    assert report["exercise"]
    # the physics' table, and the exercise's subset of it (k and m), made by its spec module
    assert sorted(report["tables"]) == ["vdlab.sessions.spring.exercises: Mass on a spring",
                                        "vdlab.sessions.spring.spring: Mass on a spring"]
    assert report["physics"] == report["function"] == "vdlab.sessions.spring.spring"
    assert report["session"] == [NUMBER, NOTEBOOK]


# The registry-driven test files, each of which must test the new session, and the toy's own.
REGISTRY_TESTS = ["tests/test_parameters.py", "tests/test_explore_study.py",
                  "tests/test_exercises.py", "tests/test_notebooks.py", "tests/test_explore.py",
                  "tests/test_explore_ahead.py", "tests/sessions/spring/test_spring.py"]
NOTEBOOKS = [f"notebooks/solutions/{NOTEBOOK}", STUDENT]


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
    explorer too (tests/test_voila.py's check, there, counts one explorer more)."""
    ran = _run(copy, "-m", "pytest", "-p", "no:xdist", "-p", "no:cacheprovider", "-q",
               "tests/test_voila.py", "-k", "every_registered_explorer", timeout=300)
    assert ran.returncode == 0, ran.stdout[-3000:] + ran.stderr[-2000:]
    assert "1 passed" in ran.stdout, ran.stdout[-3000:]
