"""`import vdlab` loads the physics only; the widget stack comes with the first explorer.

Each test starts a fresh Python, since this test session has long imported
everything. How long the import takes is measured by benchmarks/import_time.py,
not here.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import vdlab

ROOT = Path(__file__).resolve().parents[1]
LAZY = ["animate", "exercises", "explore", "plots", "solver", "tyre"]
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
        "report({m: m in sys.modules for m in HEAVY + ['vdlab.' + n for n in LAZY]})"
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
        "        'bound': [getattr(vdlab, n).__name__ for n in LAZY]})"
    )
    assert state == {"before": False, "after": True, "modules": ["vdlab.animate", "vdlab.plots"],
                     "functions": [True] * 4, "bound": [f"vdlab.{n}" for n in LAZY]}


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
