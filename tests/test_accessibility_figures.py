"""Every figure says what it shows in words, and no two compared curves differ by colour
alone (issue 22, items 1 and 4), checked in real kernels. The course notebooks' own
figures are checked in test_accessibility_pages.py, on the executed notebooks it exports
(one execution of each, not two)."""

from __future__ import annotations

import html
import re

import nbformat
import numpy as np
import pytest
from browser_support import write_notebook
from matplotlib.figure import Figure
from nbclient import NotebookClient

from vdlab import figures


def _run(tmp_path, sources: list[str]) -> nbformat.NotebookNode:
    path = write_notebook(tmp_path / "figs.ipynb", sources)
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    return nb


def _alts(nb) -> list[str]:
    return [html.unescape(m) for cell in nb.cells for out in cell.get("outputs", [])
            for m in re.findall(r'<img [^>]*alt="([^"]*)"', out.get("data", {})
                                .get("text/html", ""))]


@pytest.mark.timeout(180)
def test_a_figure_shown_is_drawn_once_for_its_png_and_its_img(tmp_path):
    """The <img> and IPython's image/png are one drawing, not two (a drawing can take
    most of a second): matplotlib's draw events counted against one savefig."""
    nb = _run(tmp_path, [
        "%matplotlib inline\nimport io\nimport vdlab\nimport matplotlib.pyplot as plt\n"
        "from IPython.display import display",
        "fig, ax = plt.subplots(); ax.plot([0, 1], [0, 1], label='x')\ndraws = []\n"
        "fig.canvas.mpl_connect('draw_event', lambda event: draws.append(1))\n"
        "fig.savefig(io.BytesIO(), format='png', bbox_inches='tight')\n"
        "one = len(draws); draws.clear()\ndisplay(fig)\nprint(one, len(draws))\nplt.close(fig)",
    ])
    (printed,) = [o["text"] for o in nb.cells[1].outputs if o.get("name") == "stdout"]
    one, shown = (int(v) for v in printed.split())
    assert one >= 1 and shown == one, f"one savefig draws {one} times, a display {shown}"
    assert len(_alts(nb)) == 1


def test_alt_text_names_the_axes_the_curves_and_their_values():
    fig = Figure()
    ax = fig.add_subplot()
    t = np.linspace(0, 10, 101)
    ax.plot(t, 30 * np.exp(-t / 4) * np.cos(2 * t), label="θ(t)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel(r"$\theta$ (°)")
    ax.set_title("Pendulum")
    text = figures.alt_text(figures.describe(fig, "A decaying swing."))
    assert text.startswith("A decaying swing.")
    assert "Pendulum" in text and "t (s)" in text and "theta (°)" in text and "θ(t)" in text
    assert "starts at 30" in text and f"ends at {30 * np.exp(-2.5) * np.cos(20):.3g}" in text
    with pytest.raises(ValueError, match="text must be a sentence"):
        figures.describe(fig, "  ")


@pytest.mark.timeout(180)
def test_inline_figures_carry_alt_text_in_a_real_kernel(tmp_path):
    """%matplotlib inline's own display at the end of a cell goes through vdlab's
    formatter, also when %matplotlib inline comes after import vdlab; describe() wins."""
    nb = _run(tmp_path, [
        "import vdlab\n%matplotlib inline\nimport matplotlib.pyplot as plt",
        "plt.plot([0, 1, 2], [3, 1, 2], label='speed'); plt.xlabel('t (s)'); plt.legend()",
        "fig, ax = plt.subplots(); ax.plot([0, 1], [5, 6], label='x')\n"
        "vdlab.figures.describe(fig, 'The lesson: x grows.');",
        "%matplotlib inline\nplt.plot([0, 4], [0, 1], label='again')",
    ])
    alts = _alts(nb)
    assert len(alts) == 3, alts
    assert "speed: starts at 3, ends at 2, min 1, max 3" in alts[0] and "t (s)" in alts[0]
    assert alts[1].startswith("The lesson: x grows.")
    assert "again" in alts[2]
    for cell in nb.cells[1:]:  # the PNG is still there for every other front end,
        (shown,) = [o["data"] for o in cell.outputs if "image/png" in o.get("data", {})]
        # the very picture of the <img> (one drawing per figure, not two)
        assert f'src="data:image/png;base64,{shown["image/png"].strip()}"' in shown["text/html"]
