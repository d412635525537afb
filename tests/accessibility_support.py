"""Shared by the accessibility tests: the solution notebooks executed once in a real
kernel (nbclient), with every matplotlib Figure they create recorded, and axe-core.

``executed(tmp)`` runs each solution notebook with one extra cell after its first
(which holds the ``%matplotlib`` line): it records every Figure created from then on,
and a last extra cell reports, for each figure, the style of its lines. The executed
notebooks (without the extra cells) are written to ``tmp`` for the HTML export.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
SOLUTIONS = sorted((ROOT / "notebooks" / "solutions").glob("*.ipynb"))
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
# WCAG 2.0 and 2.1, levels A and AA: the rule set issue 22 asks to pass
WCAG_AA = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
PLACEHOLDER = "No description has been provided for this image"

RECORD = """\
import matplotlib.figure as _mf
_vdlab_figures = []
_vdlab_init = _mf.Figure.__init__
def _vdlab_record(self, *args, **kwargs):
    _vdlab_init(self, *args, **kwargs)
    _vdlab_figures.append(self)
_mf.Figure.__init__ = _vdlab_record
"""

REPORT = """\
import json as _json
from matplotlib.colors import to_hex as _hex
def _vdlab_line(line):
    return {"label": line.get_label(), "color": _hex(line.get_color()),
            "ls": str(line.get_linestyle()), "marker": str(line.get_marker()),
            "n": len(line.get_xdata()), "visible": line.get_visible()}
print(_json.dumps([{"title": f.get_suptitle(),
                    "axes": [{"title": ax.get_title(), "ylabel": ax.get_ylabel(),
                              "axison": ax.axison,
                              "lines": [_vdlab_line(l) for l in ax.get_lines()]}
                             for ax in f.axes]}
                   for f in _vdlab_figures]))
"""


def execute(path: Path, out_dir: Path) -> tuple[Path, list]:
    """Run one notebook; return the executed copy's path and its figures' line styles."""
    nb = nbformat.read(path, as_version=4)
    record = nbformat.v4.new_code_cell(RECORD)
    report = nbformat.v4.new_code_cell(REPORT)
    nb.cells.insert(2, record)  # after the title and the %matplotlib cell
    nb.cells.append(report)
    # the notebook picks its backend itself (%matplotlib inline), as for a student
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    client = NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute(env=env)
    figures = json.loads("".join(o.get("text", "") for o in report.outputs
                                 if o.get("name") == "stdout"))
    nb.cells.remove(record)
    nb.cells.remove(report)
    out = out_dir / path.name
    nbformat.write(nb, out)
    return out, figures


def executed_notebooks(out_dir: Path) -> dict:
    """Every solution notebook executed (execute()) into ``out_dir``:
    {name: (executed path, figures)}."""
    return {p.name: execute(p, out_dir) for p in SOLUTIONS}


def images(nb_path: Path) -> list[tuple[str, str]]:
    """Every figure output of an executed notebook: (cell id, the alt text it carries in
    its text/html <img>, or '' if none)."""
    import re

    nb = nbformat.read(nb_path, as_version=4)
    found = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "image/png" not in data:
                continue
            alt = out.get("metadata", {}).get("image/png", {}).get("alt", "")
            if not alt and "text/html" in data:
                match = re.search(r'<img [^>]*alt="([^"]*)"', data["text/html"])
                alt = match.group(1) if match else ""
            found.append((cell.get("id", "?"), alt))
    return found


def real_alt(alt: str) -> bool:
    """An alt text that says something: 20 characters or more, and not Jupyter's placeholder."""
    return len(alt.strip()) >= 20 and PLACEHOLDER not in alt


def have_axe() -> str | None:
    """Why axe-core cannot run here, or None."""
    if not AXE.exists():
        npm = shutil.which("npm")
        return (f"{AXE.relative_to(ROOT)} is missing: run `npm ci` in {ROOT}"
                + ("" if npm else " (npm is not installed)"))
    return None


def axe_scan(page, include: list[str] | None = None) -> list[dict]:
    """axe-core's WCAG 2.1 A/AA violations on the page (or inside the ``include``
    selectors): [{id, impact, nodes: [html...]}]."""
    if not page.evaluate("() => !!window.axe"):
        page.add_script_tag(path=str(AXE))
    context = {"include": [[s] for s in include]} if include else None
    found = page.evaluate(
        """async ([context, tags]) => {
          const r = await axe.run(context || document,
                                  { runOnly: { type: 'tag', values: tags } });
          return r.violations.map(v => ({ id: v.id, impact: v.impact, help: v.help,
                                          nodes: v.nodes.map(n => n.html.slice(0, 200)) }));
        }""", [context, WCAG_AA])
    return found


def summary(violations: list[dict]) -> str:
    return "; ".join(f"{v['id']} ({v['impact']}, {len(v['nodes'])}): {v['nodes'][:2]}"
                     for v in violations) or "none"


def assert_clean(page, what: str, include: list[str] | None = None) -> None:
    """No axe-core violation on the page (or inside the ``include`` selectors)."""
    found = axe_scan(page, include)
    assert not found, f"{what}: axe-core finds {summary(found)}"
