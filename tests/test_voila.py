"""Lecture mode: `make present` (Voila) shows every registered explorer, no code.

First, without a browser: run in a kernel, the lecture notebook shows every explorer of
the registry (vdlab.explore.EXPLORERS), each under its heading. Then Voila is started
on notebooks/lecture/explorers.ipynb on 127.0.0.1 (as `make present` does) and the page
opened in headless Chromium; a slider is moved with the keyboard and the mouse: the
readout and the figure's pixels must change. Voila is stopped by its PID."""

from __future__ import annotations

import os
import time

import browser_support as bs
import pytest

from vdlab import explore

ROOT = bs.ROOT
ARTIFACTS = ROOT / "test-artifacts" / "browser"


@pytest.fixture(scope="module")
def voila_url():
    reason = bs.browser_unavailable()
    if reason:
        if os.environ.get("CI") == "true":
            pytest.fail(f"browser tests cannot run on CI: {reason}", pytrace=False)
        pytest.skip(f"browser tests skipped: {reason}")
    server = bs.Voila(bs.LECTURE)
    try:
        server.start()
    except RuntimeError as problem:
        pytest.fail(str(problem))
    try:
        yield server.url
    finally:
        server.stop()


@pytest.mark.timeout(300)
def test_the_lecture_notebook_shows_every_registered_explorer():
    """Run in a kernel, the lecture notebook heads and shows each of vdlab.explore.EXPLORERS
    (one loop over the registry: a new session's explorer appears with no edit)."""
    import nbformat
    from nbclient import NotebookClient

    notebook = nbformat.read(bs.LECTURE, as_version=4)
    NotebookClient(notebook, timeout=240, kernel_name="python3",
                   resources={"metadata": {"path": str(bs.LECTURE.parent)}}).execute()
    headings = [output["data"]["text/markdown"] for cell in notebook.cells
                for output in cell.get("outputs", []) if "text/markdown" in output.get("data", {})]
    views = [output for cell in notebook.cells for output in cell.get("outputs", [])
             if "application/vnd.jupyter.widget-view+json" in output.get("data", {})]
    titles = [model.title for model in explore.MODELS.values()]
    assert headings == [f"## {title}" for title in titles], headings
    assert len(views) == len(titles)  # an explorer under each heading


def _frames(canvas) -> int:
    return int(canvas.evaluate("c => +c.dataset.frames"))


def test_lecture_mode_shows_explorers_and_a_slider_redraws(voila_url):
    """Every registered explorer, no code; a key press and a mouse drag each bring new
    frames."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = bs.launch_chromium(playwright)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            bs.open_lecture(page, voila_url)
            assert page.locator(".widget-slider").count() >= bs.lecture_sliders()
            # no code in lecture mode, only outputs and widgets
            body = page.inner_text("body")
            assert not [name for name in explore.EXPLORERS if f"explore.{name}(" in body]
            canvas = page.locator("canvas.vdlab-live-canvas").first
            canvas.scroll_into_view_if_needed()
            assert bs.png_stats(canvas.screenshot())[1] > 0.01  # the first frame has ink
            slider = page.locator(".widget-slider").first
            readout = slider.locator(".widget-readout")
            handle = slider.locator(".noUi-handle")
            for move in ("keys", "drag"):
                before, value, frames = canvas.screenshot(), readout.inner_text(), _frames(canvas)
                if move == "keys":
                    handle.click()
                    for _ in range(3):
                        page.keyboard.press("ArrowRight")
                else:
                    grip = handle.bounding_box()
                    x, y = grip["x"] + grip["width"] / 2, grip["y"] + grip["height"] / 2
                    page.mouse.move(x, y)
                    page.mouse.down()
                    for step in range(1, 11):
                        page.mouse.move(x - 6 * step, y)
                        time.sleep(0.03)
                    page.mouse.up()
                deadline = time.monotonic() + 10
                while (readout.inner_text() == value or _frames(canvas) <= frames
                       or bs.same_pixels(before, canvas.screenshot())):
                    if time.monotonic() > deadline:
                        ARTIFACTS.mkdir(parents=True, exist_ok=True)
                        page.screenshot(path=str(ARTIFACTS / "voila-failed.png"), full_page=True)
                        raise AssertionError(
                            f"{move}: readout {value!r} -> {readout.inner_text()!r}, frames "
                            f"{frames} -> {_frames(canvas)}; the figure did not change in 10 s")
                    time.sleep(0.1)
            ARTIFACTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(ARTIFACTS / "voila-lecture.png"))
        finally:
            browser.close()
