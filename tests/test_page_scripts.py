"""The scripts vdlab ships for the browser (package data): they parse, they are shipped,
and the page names frames as the kernel does."""

from __future__ import annotations

import json
import shutil
import subprocess
from importlib.resources import files
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NODE = shutil.which("node")
needs_node = pytest.mark.skipif(NODE is None, reason="node is not installed: the page scripts "
                                "cannot be parsed here (Debian: apt-get install nodejs)")
SCRIPTS = sorted((ROOT / "vdlab").rglob("*.js"))


def test_there_are_page_scripts_and_no_script_is_left_in_a_python_string():
    assert {p.name for p in SCRIPTS} >= {"canvas.js", "animate.js", "animation.js"}
    for module in (ROOT / "vdlab").rglob("*.py"):
        text = module.read_text(encoding="utf-8")
        for sign in ("requestAnimationFrame", "function render(", "addEventListener(",
                     "document.getElementById"):
            assert sign not in text, f"{module.relative_to(ROOT)} carries JavaScript ({sign})"


@pytest.mark.timeout(60)
@needs_node
@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_script_parses(script):
    done = subprocess.run([NODE, "--check", str(script)], capture_output=True, text=True,
                          timeout=30)
    assert done.returncode == 0, done.stderr


@pytest.mark.timeout(60)
@needs_node
def test_node_check_finds_a_syntax_error(tmp_path):
    """The check above can fail: a broken copy of a real script does not pass."""
    broken = tmp_path / "broken.js"
    broken.write_text((ROOT / "vdlab" / "animate.js").read_text() + "\n}{\n")
    done = subprocess.run([NODE, "--check", str(broken)], capture_output=True, timeout=30)
    assert done.returncode != 0


def test_the_scripts_are_read_from_the_installed_package():
    """Package data: what the modules load is found through importlib.resources."""
    from vdlab import animate, sessions
    from vdlab.explore import _canvas

    assert _canvas.PAGE_SCRIPT == (files("vdlab.explore") / "canvas.js").read_text()
    assert "VDLAB_DRAW" in (files("vdlab") / "animate.js").read_text()
    page = animate.pendulum_animation([0, 1], [0, 0], [0, 1], [0, 0], [-1, -1]).data
    assert "vdlab-anim-data" in page
    # each session's "update the artists" script (vdlab/sessions/<name>/animation.js)
    assert (files("vdlab.sessions.pendulum") / "animation.js").read_text().strip() in page
    for session in sessions.SESSIONS.values():
        if session.animation is not None:
            draw = files(f"vdlab.sessions.{session.name}") / f"{session.animation}.js"
            assert "VDLAB_DRAW." in draw.read_text()


@pytest.mark.timeout(60)
@needs_node
def test_the_page_names_frames_as_the_kernel_does():
    """canvas.js's frameKey against the kernel's Explorer._key, on values between steps
    (halves included) of the sliders of a real explorer."""
    import numpy as np

    from vdlab import explore

    box = explore.pendulum()
    e = box.explorer
    steps = e.canvas.key_steps
    rng = np.random.default_rng(1)
    cases = []
    for _ in range(200):
        values = {}
        for name, low, step, *_label in steps:
            k = int(rng.integers(0, 40))
            values[name] = low + step * (k + float(rng.choice([0, 0.25, 0.5, 0.49, 0.51, 0.75])))
        cases.append(values)
    source = (files("vdlab.explore") / "canvas.js").read_text()
    program = (
        "const src = require('fs').readFileSync(0, 'utf8');\n"
        "const input = JSON.parse(src);\n"
        "import('data:text/javascript,' + encodeURIComponent(input.source)).then((m) => {\n"
        "  console.log(JSON.stringify(input.cases.map((v) => m.frameKey(v, input.steps))));\n"
        "});\n")
    done = subprocess.run([NODE, "-e", program], input=json.dumps(
        {"source": source, "cases": cases, "steps": steps}), capture_output=True, text=True,
        timeout=30)
    assert done.returncode == 0, done.stderr
    page = json.loads(done.stdout)
    kernel = [e._key(values) for values in cases]
    box.close()
    assert page == kernel
