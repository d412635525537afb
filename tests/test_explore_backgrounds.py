"""Explorer backgrounds drawn as little as possible, and still right (issue 21).

The reference is matplotlib's own drawing of the whole figure (``draw_background``):
a background made from redrawn panel layers, or served from the cache, must show the
same pixels (within one level of 255 from the compositing's rounding).
"""

from __future__ import annotations

import io

import numpy as np
import pytest
from matplotlib.colors import to_hex
from PIL import Image

from vdlab import explore
from vdlab.explore import _canvas
from vdlab.explore.engine import GHOST

NAMES = list(explore.MODELS)


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)


def _same_as_a_full_draw(e, png: bytes) -> None:
    full = _pixels(_canvas.draw_background(e.fig))
    assert np.abs(_pixels(png) - full).max() <= 1


def _state(e) -> tuple:
    return (tuple((ax.get_xlim(), ax.get_ylim()) for ax in e.fig.axes), tuple(e.fig.bbox.size))


@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", NAMES)
def test_new_limits_redraw_only_their_panel_and_look_the_same(name):
    e = getattr(explore, name)().explorer
    panels = len({tuple(ax.get_position().bounds) for ax in e.fig.axes})
    for ax in e.fig.axes:
        backgrounds = _canvas.Backgrounds(e.fig)
        first = backgrounds.png(_state(e))
        assert backgrounds.layers_drawn == panels
        _same_as_a_full_draw(e, first)
        low, high = ax.get_ylim()
        ax.set_ylim(3 * low - 1, 3 * high + 1)  # wider tick labels, too
        png = backgrounds.png(_state(e))
        assert backgrounds.layers_drawn == panels + 1  # its panel (with its twin), no other
        _same_as_a_full_draw(e, png)
        ax.set_ylim(low, high)


@pytest.mark.timeout(120)
def test_a_state_drawn_before_comes_from_the_cache():
    e = explore.tyre().explorer
    backgrounds = _canvas.Backgrounds(e.fig)
    start = backgrounds.png(_state(e))
    ax = e.fig.axes[-1]
    low, high = ax.get_ylim()
    ax.set_ylim(2 * low, 2 * high)
    backgrounds.png(_state(e))
    ax.set_ylim(low, high)
    drawn = backgrounds.layers_drawn
    assert backgrounds.png(_state(e)) == start and backgrounds.layers_drawn == drawn
    assert backgrounds.cached == 1


@pytest.mark.timeout(120)
def test_pin_and_clear_draw_no_axes_and_the_page_gets_the_ghosts():
    """Ghosts are lines of the frame, under the curves: Pin and Clear send no background."""
    e = explore.pendulum().explorer
    curves = len(e.canvas.lines)
    e.sliders["L"].value = 2.0
    background, made = e.canvas.background, e.backgrounds.made
    e.pin()
    assert e.backgrounds.made == made and e.canvas.background == background
    assert len(e.ghosts) > 0 and len(e.canvas.lines) == curves + len(e.ghosts)
    ghost_colour = to_hex(GHOST["color"])
    order = [line["color"] == ghost_colour for line in e.canvas.lines]
    assert order == sorted(order, reverse=True)  # ghosts first: the page draws them under
    e.clear()
    assert e.ghosts == [] and len(e.canvas.lines) == curves
    assert e.backgrounds.made == made and e.canvas.background == background
