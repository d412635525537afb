"""vdlab needs only what pyproject.toml declares for it to run: no extras, nothing else.

This venv has everything `make` installs, the [test] extra included, so a module that
imports an undeclared package (or one declared only for the tests) works here and fails
for a department that installs vdlab alone. Two checks:

* every third-party import of every vdlab module belongs to a distribution named in
  pyproject.toml's runtime dependencies (not merely one pulled in by another), or in
  the optional extra the module names in a line ``# vdlab extra: NAME`` (a module only
  an instructor runs, say grading with nbgrader, can need more than a student);
* a fresh venv (``python -m venv``, without the system's or this venv's packages) that
  holds exactly the runtime dependencies, and what they in turn require, imports every
  vdlab module but those that name an extra. Those distributions are linked in from
  this venv, the versions the rest of the suite tests, with no network and in seconds
  rather than the minutes that installing JupyterLab afresh takes.
"""

from __future__ import annotations

import ast
import importlib.metadata as metadata
import json
import os
import re
import subprocess
import sys
import venv
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
EXTRA = re.compile(r"^# vdlab extra: ([\w-]+)\s*$", re.MULTILINE)
tomllib = pytest.importorskip("tomllib", reason="Python 3.11 reads pyproject.toml itself")


def _project() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]


def _runtime() -> list[Requirement]:
    return [Requirement(line) for line in _project()["dependencies"]]


def _extra(path: Path) -> str | None:
    """The optional extra a vdlab module says it needs, if any."""
    found = EXTRA.search(path.read_text(encoding="utf-8"))
    return found and found.group(1)


def _wanted(req: Requirement, extras: set[str]) -> bool:
    if req.marker is None:
        return True
    return any(req.marker.evaluate({"extra": extra}) for extra in extras or {""})


def _closure(requirements: list[Requirement]) -> dict[str, metadata.Distribution]:
    """The installed distributions the requirements pull in, markers and extras applied."""
    found: dict[str, metadata.Distribution] = {}
    todo = [(req, {""}) for req in requirements]
    while todo:
        req, extras = todo.pop()
        if not _wanted(req, extras):
            continue
        name = canonicalize_name(req.name)
        if name in found and not req.extras:
            continue
        dist = metadata.distribution(req.name)  # not installed: the test says so
        found[name] = dist
        todo += [(Requirement(r), set(req.extras) | {""}) for r in dist.requires or []]
    return found


def _third_party_imports() -> dict[str, dict[str, str | None]]:
    """Top-level name of each non-standard-library import -> {vdlab file importing it:
    the extra that file names}."""
    out: dict[str, dict[str, str | None]] = {}
    for path in sorted((ROOT / "vdlab").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level:
                names = [node.module]
            else:
                continue
            for name in names:
                top = name.partition(".")[0]
                if top != "vdlab" and top not in sys.stdlib_module_names:
                    out.setdefault(top, {})[str(path.relative_to(ROOT))] = _extra(path)
    return out


def test_every_import_of_vdlab_is_a_declared_runtime_dependency():
    runtime = {canonicalize_name(r.name) for r in _runtime()}
    extras = {name: {canonicalize_name(Requirement(r).name) for r in lines}
              for name, lines in _project().get("optional-dependencies", {}).items()}
    providers = metadata.packages_distributions()
    imports = _third_party_imports()
    assert {"numpy", "scipy", "matplotlib", "ipywidgets"} <= set(imports)  # it finds them
    undeclared = {}
    for top, files in imports.items():
        provided = {canonicalize_name(d) for d in providers.get(top, [])}
        for file, extra in files.items():
            if extra is not None and extra not in extras:
                undeclared[top] = f"{file} names an extra pyproject.toml lacks: {extra}"
            elif not provided & (runtime | extras.get(extra, set())):
                undeclared[top] = file
    assert undeclared == {}, "imported by vdlab, not in pyproject.toml's dependencies"


@pytest.mark.timeout(600)  # about 20 s on a quiet machine; far more when it is starved
def test_every_vdlab_module_imports_with_only_the_runtime_dependencies(tmp_path):
    env_dir = tmp_path / "fresh"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    python = env_dir / "bin" / "python"
    site = Path(subprocess.run(
        [python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True, text=True, check=True).stdout.strip())
    dists = _closure(_runtime())
    for dist in dists.values():
        tops = {Path(str(f)).parts[0] for f in dist.files or ()} - {"..", "__pycache__"}
        for top in tops:
            if not (site / top).exists():
                (site / top).symlink_to(dist.locate_file(top))
    (site / "vdlab").symlink_to(ROOT / "vdlab")  # vdlab itself, as an install puts it
    code = """
import importlib, importlib.util, json, pkgutil, vdlab
names = [m.name for m in pkgutil.walk_packages(vdlab.__path__, "vdlab.")
         if m.name not in NEED_AN_EXTRA]
for name in names:
    importlib.import_module(name)
missing = [n for n in ("pytest", "voila", "playwright", "hypothesis")
           if importlib.util.find_spec(n) is not None]
print(json.dumps({"imported": names, "test_packages_here": missing}))
"""
    need = sorted(".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
                  for p in (ROOT / "vdlab").rglob("*.py") if _extra(p))
    result = subprocess.run([python, "-c", f"NEED_AN_EXTRA = {need!r}\n{code}"],
                            capture_output=True, text=True, cwd=tmp_path,
                            env={"PATH": os.environ.get("PATH", "/usr/bin:/bin"),
                                 "HOME": os.environ.get("HOME", str(tmp_path)),
                                 "MPLBACKEND": "Agg"}, timeout=540)
    assert result.returncode == 0, result.stderr[-3000:]
    report = json.loads(result.stdout.splitlines()[-1])
    assert report["test_packages_here"] == []  # the fresh venv really lacks the extras
    assert {"vdlab.explore.engine", "vdlab.student", "vdlab.server",
            "vdlab.sessions.tyre.wheel"} <= set(report["imported"])
