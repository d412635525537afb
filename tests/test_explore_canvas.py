"""What vdlab.explore._canvas relies on, in anywidget and in matplotlib.

If an upgrade changes one of these, this file fails first and says which; the
version bound in pyproject.toml is the one these tests passed with.
"""

from __future__ import annotations

import io
import re
from importlib.metadata import version
from pathlib import Path

import anywidget
import numpy as np
import pytest
from ipywidgets.widgets.widget import _remove_buffers  # how ipywidgets sends state
from matplotlib.figure import Figure
from PIL import Image

from vdlab.explore import _canvas

ROOT = Path(__file__).resolve().parents[1]
SYNCED = ("width", "height", "background", "lines", "points", "texts", "controls", "slider_class",
          "answered", "summary", "key", "gen", "key_steps", "table")


def _bound(package: str) -> tuple[str, str]:
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    found = re.search(rf'"{package}>=([\d.]+),<([\d.]+)"', text)
    assert found, f"pyproject.toml must pin {package} as >=low,<high"
    return found.group(1), found.group(2)


def _tuple(v: str) -> tuple[int, ...]:
    return tuple(int(p) for p in re.findall(r"\d+", v)[:3])


def test_installed_anywidget_is_inside_the_tested_bounds():
    low, high = _bound("anywidget")
    assert _tuple(low) <= _tuple(version("anywidget")) < _tuple(high)


def test_the_widget_is_an_anywidget_with_its_script_and_synced_traits():
    fig = Figure(figsize=(2, 1), dpi=50)
    canvas = _canvas.attach(fig)
    assert isinstance(canvas, anywidget.AnyWidget)
    state = canvas.get_state()
    assert "export default" in state["_esm"] and "function render" in state["_esm"]
    for name in SYNCED:
        assert canvas.trait_metadata(name, "sync"), name
        assert f'"{name}"' in _canvas.PAGE_SCRIPT, f"the script never reads {name}"
    assert (canvas.width, canvas.height) == (100, 50)
    bundle, _metadata = canvas._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle


def test_bytes_traits_travel_as_binary_buffers():
    """ipywidgets sends bytes traits as binary buffers, not as base64 JSON."""
    canvas = _canvas.attach(Figure(figsize=(1, 1)))
    canvas.points = np.arange(6, dtype=np.float32).tobytes()
    _state, buffer_paths, buffers = _remove_buffers(canvas.get_state())
    assert ["points"] in buffer_paths
    assert bytes(buffers[buffer_paths.index(["points"])]) == canvas.points


def _colours(png: bytes) -> set:
    img = Image.open(io.BytesIO(png)).convert("RGB")
    return {c for _n, c in img.getcolors(maxcolors=1 << 20)}


def test_the_background_leaves_out_animated_artists_and_savefig_draws_them():
    """Figure.draw skips animated artists (matplotlib's blitting rule); savefig does not."""
    fig = Figure(figsize=(2, 2), dpi=50)
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], color="#ff0000", lw=5, animated=True)
    _canvas.attach(fig)
    assert (255, 0, 0) not in _colours(_canvas.draw_background(fig))
    with io.BytesIO() as png:
        fig.savefig(png, format="png")
        assert (255, 0, 0) in _colours(png.getvalue())


def test_a_frame_holds_pixels_styles_and_texts():
    fig = Figure(figsize=(4, 2), dpi=50)
    ax = fig.add_subplot()
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.plot([0, 1], [0, 1], "--", color="C1", animated=True)
    fig.text(0.5, 0.5, "hello", animated=True, ha="center", va="center",
             bbox={"fc": "white", "ec": "red"})
    canvas = _canvas.attach(fig)
    _canvas.send_frame(canvas, fig, _canvas.draw_background(fig))
    (line,) = canvas.lines
    # "C1" is vdlab's palette's second colour (Okabe-Ito orange, vdlab.figures)
    assert line["n"] == 2 and line["dash"] and line["color"] == "#e69f00"
    xy = np.frombuffer(canvas.points, np.float32).reshape(-1, 2)
    x0, y0, w, h = ax.bbox.bounds
    np.testing.assert_allclose(xy, [[x0, 100 - y0], [x0 + w, 100 - y0 - h]], atol=0.01)
    (text,) = canvas.texts
    assert text["s"] == "hello" and text["box"]["ec"] == "#ff0000"
    assert (text["x"], text["y"]) == pytest.approx((100, 50))


def test_an_unsupported_live_artist_fails_loudly():
    fig = Figure()
    ax = fig.add_subplot()
    ax.fill_between([0, 1], [0, 1], animated=True)
    with pytest.raises(TypeError, match="Line2D or a Text"):
        _canvas.live_artists(fig)
