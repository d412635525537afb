"""Re-running an explorer cell leaves nothing behind in the kernel's widget registry."""

from __future__ import annotations

import gc

import pytest
from ipywidgets.widgets import widget

from vdlab import explore
from vdlab.explore import engine


def registered() -> int:
    """Widgets the kernel keeps alive (ipywidgets 8.1 keeps every open one in this dict,
    which its deprecated Widget.widgets shows)."""
    gc.collect()
    return len(widget._instances)


@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", list(explore.MODELS))
def test_five_reruns_of_a_cell_leave_the_registry_as_one_run_did(monkeypatch, name):
    monkeypatch.setattr(engine, "_cell_id", lambda: f"cell-{name}")
    make = getattr(explore, name)
    make()
    once = registered()
    for _ in range(5):
        make()
    assert registered() == once
    box = make()
    box.close()
    assert registered() < once  # and closing it unregisters its widgets, Layouts and Styles


@pytest.mark.timeout(120)
def test_without_cell_ids_only_the_newest_explorers_stay_open(monkeypatch):
    """A front end that sends no cell id: the oldest explorer is closed once more than
    KEEP_WITHOUT_CELL are open, so re-running cells cannot pile them up without end."""
    monkeypatch.setattr(engine, "_cell_id", lambda: None)
    monkeypatch.setattr(engine, "get_ipython", lambda: object())  # as in a kernel
    monkeypatch.setattr(engine, "_WITHOUT_CELL", type(engine._WITHOUT_CELL)())
    before = registered()
    boxes = [explore.pendulum() for _ in range(engine.KEEP_WITHOUT_CELL)]
    per_explorer = (registered() - before) / len(boxes)
    boxes += [explore.pendulum() for _ in range(5)]
    assert registered() - before == pytest.approx(engine.KEEP_WITHOUT_CELL * per_explorer)
    assert all(box.explorer.canvas.comm is None for box in boxes[:5])  # closed
    assert all(box.explorer.canvas.comm is not None for box in boxes[5:])  # still live
