"""Cells of notebook 03 run on their own (issue 29): Task 3.1's figure and Task 3.2 with the
handout's T = +300, which the notebook invites the student to try.

Each cell is found by what it does, not by its number, and run with vdlab's functions in
place of the student's (the cells above it define those in the notebook).
"""

from __future__ import annotations

import contextlib
import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import vdlab  # noqa: E402

NOTEBOOK = Path(__file__).parents[3] / "notebooks" / "solutions" / "03_tyre_braking.ipynb"
TASK31 = 'T = task31["T"]'  # Task 3.1's drive torque, read from its table
TASK32 = 'T = task32["T"]'  # Task 3.2's brake torque, which the student may set to +300


def cell(marker: str) -> str:
    """The source of the one code cell that contains ``marker``."""
    found = [c.source for c in nbformat.read(NOTEBOOK, 4).cells
             if c.cell_type == "code" and marker in c.source]
    assert len(found) == 1, (marker, len(found))
    return found[0]


def namespace() -> dict:
    return {"np": np, "plt": plt, "vdlab": vdlab, "ode45": vdlab.ode45,
            "tyre_forces_eom": vdlab.tyre_forces_eom, "handout_stop": vdlab.handout_stop,
            "use_or_reference": lambda name, function: function}


def _within(box, points: np.ndarray) -> np.ndarray:
    (x0, y0), (x1, y1) = box.get_points()
    return ((points[:, 0] >= x0) & (points[:, 0] <= x1) & (points[:, 1] >= y0)
            & (points[:, 1] <= y1))


@pytest.mark.timeout(120)
def test_task_3_1s_legend_hides_no_curve():
    plt.close("all")
    ns = namespace()
    exec(cell('tyre = use_or_reference("tyre_forces_eom", tyre_forces_eom)'), ns)
    exec(cell(TASK31), ns)
    ax = ns["axs"][1]
    fig = ax.figure
    fig.canvas.draw()
    box = ax.get_legend().get_window_extent()
    inside = ax.get_window_extent()
    assert box.width > 0 and box.height > 0
    for line in ax.get_lines():
        points = ax.transData.transform(np.column_stack(line.get_data()))
        seen = points[_within(inside, points)]  # (the curve leaves the axes at 60)
        assert len(seen) > 10
        covered = _within(box, seen)
        assert not covered.any(), f"the legend covers {line.get_label()}"
    plt.close(fig)


@pytest.mark.timeout(120)
def test_task_3_2_with_a_positive_torque_says_the_car_never_stops():
    """The handout's text says T = 300; the notebook says "try it". The stop cell must say
    what happens (a positive torque drives) instead of an IndexError from handout_stop."""
    plt.close("all")
    ns = namespace()
    exec(cell('tyre = use_or_reference("tyre_forces_eom", tyre_forces_eom)'), ns)
    exec(cell(TASK31), ns)
    run = cell(TASK32)
    exec(run.replace(TASK32, "T = +300.0"), ns)
    assert ns["T"] == 300.0 and np.all(ns["Z2"][:, 1] > 0)  # the premise: it never stops
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(cell('stop = use_or_reference("handout_stop", handout_stop)'), ns)
    assert "never stops" in out.getvalue() and "a positive torque drives" in out.getvalue()
    assert np.isnan(ns["t_mid"]) and np.isnan(ns["x_mid"])  # defined: later cells run
    plt.close("all")


@pytest.mark.timeout(120)
def test_the_stop_cell_prints_nothing_before_its_check():
    """With the handout's T = -300 the stop cell computes t_mid, x_mid and prints nothing:
    check_answer, below it, is the first to speak about them."""
    plt.close("all")
    ns = namespace()
    exec(cell('tyre = use_or_reference("tyre_forces_eom", tyre_forces_eom)'), ns)
    exec(cell(TASK31), ns)
    exec(cell(TASK32), ns)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(cell('stop = use_or_reference("handout_stop", handout_stop)'), ns)
    assert out.getvalue() == ""
    assert ns["t_mid"] == pytest.approx(700 / 81, rel=1e-3)  # V0 (m R + J / R) / |T|
    plt.close("all")


@pytest.mark.timeout(120)
def test_the_stop_cell_waits_for_task_3_2s_program():
    """In the blank student copy Z2 is still `...`: the stop cell says so and defines
    t_mid, x_mid (NaN), so the cells below it run."""
    ns = {**namespace(), "T": -300.0, "t2": ..., "Z2": ..., "fig2": ...}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(cell('stop = use_or_reference("handout_stop", handout_stop)'), ns)
    assert "Write Task 3.2's program first" in out.getvalue()
    assert np.isnan(ns["t_mid"]) and np.isnan(ns["x_mid"])
