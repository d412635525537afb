"""Notebook 02's cells that show answers and figures, run here on their own (issue 28, 29).

Each cell is read from the solution notebook and run with the names it uses from the
cells above (the handout's parameters, vdlab's reference where the notebook would fall
back to it). The answers a cell prints must wait for the student's passed check; the
figures must be readable: one colour and one line style per damping coefficient across
panels, and a legend that hides no data.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
from pathlib import Path

import matplotlib
import numpy as np
import pytest

import vdlab
from vdlab import ode45, step_road
from vdlab.exercises import check, check_answer

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 - after choosing the backend

NOTEBOOK = Path(__file__).resolve().parents[3] / "notebooks" / "solutions" / "02_quarter_car.ipynb"
TWO = {"g2": 9.81, "mu": 40.0, "ms": 400.0, "K": 22000.0, "kt": 190000.0, "c": 2800.0}
ONE = {"g1": 9.8, "m": 440.0}


def cell(marker: str) -> str:
    """The source of the one code cell of notebook 02 that contains ``marker``."""
    cells = json.loads(NOTEBOOK.read_text(encoding="utf-8"))["cells"]
    found = [c for c in cells if c["cell_type"] == "code" and marker in "".join(c["source"])]
    assert len(found) == 1, f"{len(found)} cells of {NOTEBOOK.name} contain {marker!r}"
    return "".join(found[0]["source"])


def run(source: str, **names) -> tuple[str, dict]:
    """(what the cell prints, its namespace), run after the notebook's imports."""
    space = {"np": np, "plt": plt, "vdlab": vdlab, "ode45": ode45, "step_road": step_road,
             "check": check, "check_answer": check_answer, **names}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(source, NOTEBOOK.name, "exec"), space)  # noqa: S102 - our own notebook
    return out.getvalue(), space


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# --- answers wait for the student's check ----------------------------------------------

def _rest_2mass():
    p = TWO
    xu = -(p["ms"] + p["mu"]) * p["g2"] / p["kt"]
    return xu - p["ms"] * p["g2"] / p["K"], xu


def _frequencies():
    """G1's function: the student's natural_frequencies_2mass, written out (eigenvalues of A)."""
    def natural_frequencies_2mass(mu, ms, K, kt, c):
        A = np.array([[0, 1, 0, 0], [-K / ms, -c / ms, K / ms, c / ms], [0, 0, 0, 1],
                      [K / mu, c / mu, -(K + kt) / mu, -c / mu]])
        lam = np.linalg.eigvals(A)
        lam = lam[lam.imag > 0]
        lam = lam[np.argsort(np.abs(lam))]
        return [*(np.abs(lam) / (2 * np.pi)), *(-lam.real / np.abs(lam))]
    return (natural_frequencies_2mass,)


def _shown_frequencies(values):
    f = values[0](*(TWO[k] for k in ("mu", "ms", "K", "kt", "c")))
    return [f"{x:5.2f}".strip() for x in f[:2]]


# (the cell's marker, the names it is given blank and right, the numbers it must not show)
ANSWER_CELLS = {
    "Question 2.2b's rest positions": (
        "if check_answer(\"rest_2mass\", xs_flat, xu_flat).passed:",
        ("xs_flat", "xu_flat"), _rest_2mass, lambda v: [f"{x:.4f}" for x in v]),
    "G1's natural frequencies": (
        "vdlab.modes_2mass(mu, ms, K, kt, c)",
        ("natural_frequencies_2mass",), _frequencies, _shown_frequencies),
}


@pytest.mark.timeout(120)
@pytest.mark.parametrize("what", sorted(ANSWER_CELLS))
def test_an_answer_is_shown_only_after_the_student_s_values_pass(what):
    marker, names, right, shown = ANSWER_CELLS[what]
    source, values = cell(marker), right()
    blank, _ = run(source, **TWO, **dict.fromkeys(names, ...))
    for text in shown(values):
        assert text not in blank, f"{what}: a blank notebook shows {text}:\n{blank}"
    assert re.search("once your (values pass|function passes) the check above", blank)
    done, _ = run(source, **TWO, **dict(zip(names, values, strict=True)))
    assert all(text in done for text in shown(values)), done


# --- G4: one colour and one line style per c across the panels -------------------------

@pytest.mark.timeout(300)
def test_g4_gives_each_damping_one_colour_and_one_line_style_in_both_panels():
    run(cell('vdlab.iso8608_road("C", speed=20.0, duration=10.0, seed=0)'),
        eom2r=vdlab.quarter_2mass_eom, **TWO)
    fig = plt.gcf()
    ax1, ax2 = fig.axes[:2]
    looks = {}
    for ax in (ax1, ax2):
        for line in ax.get_lines():
            found = re.search(r"c = (\d+) N s/m", line.get_label())
            if found:
                look = (matplotlib.colors.to_hex(line.get_color()), line.get_linestyle())
                looks.setdefault(found.group(1), set()).add(look)
    assert sorted(looks) == ["1400", "2800", "5600"], looks
    for c_value, seen in looks.items():
        assert len(seen) == 1, f"c = {c_value} N s/m is drawn as {seen} in the two panels"
    colours = [next(iter(s))[0] for s in looks.values()]
    styles = [next(iter(s))[1] for s in looks.values()]
    assert len(set(colours)) == 3 and len(set(styles)) == 3, looks


# --- G3: the legend hides no data --------------------------------------------------------

@pytest.mark.timeout(300)
def test_g3_legend_hides_no_data():
    run(cell("def ride_measures(K_i, c_i):"), **TWO)
    fig = plt.gcf()
    fig.canvas.draw()
    ax = fig.axes[0]
    legend = ax.get_legend() or (fig.legends[0] if fig.legends else None)
    assert legend is not None
    box = legend.get_window_extent()
    covered = []
    for line in ax.get_lines():
        xy = ax.transData.transform(np.column_stack(line.get_data()))
        inside = ((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1)
                  & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1))
        if inside.any():
            covered.append((line.get_label(), int(inside.sum())))
    for text in ax.texts:
        if text.get_window_extent().overlaps(box):
            covered.append((text.get_text(), 1))
    assert not covered, f"the legend covers {covered}"
