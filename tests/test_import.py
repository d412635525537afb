"""`import vdlab` loads the physics only; the widget stack comes with the first explorer.

Each test starts a fresh Python, since this test session has long imported
everything. How long the import takes is measured by benchmarks/import_time.py,
not here.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import vdlab

ROOT = Path(__file__).resolve().parents[1]
LAZY = ["animate", "exercises", "explore", "plots", "ode", "sandbox", "sessions"]
# each session's physics, by its short name (vdlab.tyre is vdlab.sessions.tyre.tyre)
PHYSICS = {"pendulum": "vdlab.sessions.pendulum.pendulum",
           "tyre": "vdlab.sessions.tyre.tyre"}
# The widget stack and plotting (over half a second to import, and a script that only
# evaluates an equation needs none of it); SciPy comes with the solvers.
HEAVY = ["ipywidgets", "anywidget", "ipympl", "IPython", "PIL", "matplotlib", "matplotlib.pyplot",
         "scipy"]


def _fresh_python(code: str) -> dict:
    """Run code in a new interpreter that finds this tree's vdlab; return its JSON line.

    The code sees LAZY and HEAVY, and `report(dict)` prints its answer.
    """
    prelude = (f"import json, sys\nLAZY, HEAVY = {LAZY!r}, {HEAVY!r}\n"
               "report = lambda d: print(json.dumps(d))\n")
    result = subprocess.run([sys.executable, "-c", prelude + code], capture_output=True,
                            text=True, cwd=ROOT, timeout=120,
                            env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.splitlines()[-1])


def test_import_vdlab_loads_no_widget_stack():
    loaded = _fresh_python(
        "import vdlab\n"
        f"report({{m: m in sys.modules for m in HEAVY + ['vdlab.' + n for n in LAZY]"
        f" + {list(PHYSICS.values())!r}}})"
    )
    assert [m for m, is_loaded in loaded.items() if is_loaded] == []


def test_lazy_submodules_load_on_first_use():
    """The notebooks' spellings work: attribute access, `from vdlab import x`, dotted import."""
    state = _fresh_python(
        "import vdlab\n"
        "before = 'vdlab.explore' in sys.modules\n"
        "study = vdlab.explore.parameter_study\n"
        "from vdlab import animate, ode45, plots\n"
        "from vdlab.exercises import check\n"
        "report({'before': before, 'after': 'vdlab.explore' in sys.modules,\n"
        "        'modules': [animate.__name__, plots.__name__],\n"
        "        'functions': [callable(f) for f in (study, check, ode45, vdlab.brake_to_stop)],\n"
        "        'bound': [getattr(vdlab, n).__name__ for n in LAZY],\n"
        f"        'physics': [getattr(vdlab, n).__name__ for n in {list(PHYSICS)!r}]}})"
    )
    assert state == {"before": False, "after": True, "modules": ["vdlab.animate", "vdlab.plots"],
                     "functions": [True] * 4, "bound": [f"vdlab.{n}" for n in LAZY],
                     "physics": list(PHYSICS.values())}


def test_lazy_submodules_are_listed():
    for name in ["animate", "exercises", "explore", "plots", "ode45", "brake_to_stop"]:
        assert name in vdlab.__all__
        assert name in dir(vdlab)
    assert set(vdlab.__all__) <= set(dir(vdlab))
    for name in vdlab.__all__:
        assert getattr(vdlab, name) is not None


def test_unknown_attribute_is_an_attribute_error():
    try:
        vdlab.explorer  # noqa: B018  (a typo for explore)
    except AttributeError as error:
        assert "explorer" in str(error)
    else:
        raise AssertionError("vdlab.explorer should not exist")


# ----------------------------------------------------------------------------- module graph
def _modules() -> dict[str, Path]:
    """Every vdlab module by its dotted name (a package by its __init__.py)."""
    out = {}
    for path in sorted((ROOT / "vdlab").rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _imports(name: str, path: Path, modules: dict) -> list[tuple[str, str | None, int]]:
    """(vdlab module imported, the name taken from it or None, line) for every import
    statement in the module, at the top or inside a function."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(a.name, None, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # a relative import
                up = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([base] if base else []))
            for alias in node.names:
                child = f"{base}.{alias.name}"
                found.append((child, None, node.lineno) if child in modules
                             else (base, alias.name, node.lineno))
    return [(m, n, line) for m, n, line in found if m in modules]


def test_no_import_circle_between_vdlab_modules():
    """A module that imports another (at its top or inside a function) is never imported
    back by it, directly or around a longer circle. A package importing its own modules
    is not a circle: Python runs the package first whatever a module imports."""
    modules = _modules()
    edges = {name: {m for m, _n, _l in _imports(name, path, modules)
                    if m != name and not name.startswith(m + ".")}
             for name, path in modules.items()}

    def reaches(start: str) -> set[str]:
        seen, todo = set(), list(edges[start])
        while todo:
            m = todo.pop()
            if m not in seen:
                seen.add(m)
                todo += edges[m]
        return seen

    circles = sorted({" -> ".join(sorted((a, b))) for a in edges for b in edges[a]
                      if a in reaches(b)})
    assert circles == [], f"import circles between: {circles}"


def test_no_private_name_is_imported_from_another_vdlab_module():
    """`from vdlab.x import _name` takes what x keeps for itself (a private module, such
    as vdlab._validate, is fine: it is there to be imported)."""
    modules = _modules()
    taken = [f"{path.relative_to(ROOT)}:{line}: {name} from {module}"
             for here, path in modules.items()
             for module, name, line in _imports(here, path, modules)
             if name is not None and name.startswith("_") and module != here]
    assert taken == []
