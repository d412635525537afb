"""What vdlab renders, scanned by axe-core (WCAG 2.1 A and AA rules, any impact) in a real
Chromium, and driven by the keyboard alone (issue 22).

* the exported pages (`make html`'s template, on the executed solution notebooks):
  no violation, and every image has a real alt text; the same executed notebooks: no
  figure output without a real alt text, no two curves told apart by colour alone;
* the animations as standalone pages: no violation; Space plays and pauses, the arrow
  keys step a frame, the time is announced on pause;
* the lecture page (Voila, as `make present`): no violation; Tab reaches each
  explorer's first slider, the arrow keys change its value, the frame and the figure's
  aria-label; Enter on Pin adds ghost curves, Enter on Reset puts the slider back.

The notebooks' outputs in JupyterLab are scanned in test_browser.py, during its own run
of each notebook there (one run of each in a real Lab, not two).

axe-core comes from npm (package.json at the repository root; `npm ci`).
"""

from __future__ import annotations

import re
import time

import accessibility_support as acc
import browser_support as bs
import pytest
from bs4 import BeautifulSoup
from test_animation_play import ANIMATIONS, saved

from vdlab import explore

ROOT = bs.ROOT


@pytest.fixture(scope="module")
def browser():
    with bs.chromium_or_skip(bs.browser_unavailable() or acc.have_axe()) as chromium:
        yield chromium


# ------------------------------------------------------------------------- exported pages
@pytest.fixture(scope="module")
def exported(tmp_path_factory, executed):
    """The executed solution notebooks as `make html` writes them (its template)."""
    from nbconvert import HTMLExporter

    out = tmp_path_factory.mktemp("html")
    exporter = HTMLExporter(template_name="vdlab_html",
                            extra_template_basedirs=[str(ROOT / "vdlab" / "templates")])
    pages = {}
    for name, (path, _figures) in executed.items():
        body, _resources = exporter.from_filename(str(path))
        pages[name] = out / (path.stem + ".html")
        pages[name].write_text(body, encoding="utf-8")
    return pages


@pytest.mark.timeout(900)
def test_exported_pages_pass_axe_and_every_image_has_a_real_alt(browser, exported):
    page = browser.new_page()
    try:
        for name, path in exported.items():
            soup = BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")
            images = soup.find_all("img")
            assert len(images) >= 5, f"{name}: {len(images)} images"
            for img in images:
                alt = img.get("alt") or ""
                assert acc.real_alt(alt), \
                    f"{name}: an image with alt {alt!r}"
            page.goto(path.as_uri())
            acc.assert_clean(page, f"{name} exported")
    finally:
        page.close()


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """The solution notebooks executed once (accessibility_support.execute), for
    the figure checks below and the exported pages."""
    return acc.executed_notebooks(tmp_path_factory.mktemp("executed"))


@pytest.mark.timeout(900)
def test_no_figure_in_the_notebooks_has_an_empty_or_placeholder_alt(executed):
    for name, (path, _figs) in executed.items():
        shown = acc.images(path)
        assert shown, f"{name}: no figure output at all"
        bad = [(cell, alt) for cell, alt in shown if not acc.real_alt(alt)]
        assert not bad, f"{name}: figures without a real alt text: {bad}"


def _compared(ax: dict) -> list[dict]:
    """The curves of an axes (a diagram with its axis off has none): visible lines of
    several points."""
    if not ax["axison"]:
        return []
    return [line for line in ax["lines"] if line["visible"] and line["n"] >= 3]


@pytest.mark.timeout(900)
def test_no_two_compared_curves_differ_by_colour_alone(executed):
    """Every Figure the notebooks create: in each axes, two curves of different colours
    also differ in line style or marker."""
    problems, checked = [], 0
    for name, (_path, figs) in executed.items():
        for fig in figs:
            for ax in fig["axes"]:
                lines = _compared(ax)
                for i, a in enumerate(lines):
                    for b in lines[i + 1:]:
                        checked += 1
                        if a["color"] != b["color"] and (a["ls"], a["marker"]) == \
                                (b["ls"], b["marker"]):
                            problems.append(f"{name}: {fig['title'] or ax['title'] or ax['ylabel']}"
                                            f": {a['label']} vs {b['label']} ({a['ls']})")
    assert checked > 10, f"only {checked} pairs of curves found: the walk saw no figures"
    assert not problems, "curves told apart by colour alone:\n" + "\n".join(problems)


# ------------------------------------------------------------------------- animations
@pytest.mark.timeout(120)
@pytest.mark.parametrize("name", sorted(ANIMATIONS))
def test_an_animation_page_passes_axe_and_plays_from_the_keyboard(browser, tmp_path, name):
    path = saved(name, tmp_path)
    with bs.page_recording_errors(browser) as page:
        page.goto(path.as_uri())
        assert page.title() and page.get_attribute("html", "lang") == "en"
        acc.assert_clean(page, f"{name} animation page")
        scrub = page.locator('[data-part="scrub"]')
        status = page.locator('[data-part="status"]')
        page.keyboard.press("Tab")  # the first control: play
        assert page.evaluate("() => document.activeElement.dataset.part") == "play"
        page.keyboard.press("Space")
        page.wait_for_function("() => +document.querySelector('[data-part=scrub]').value >= 3",
                               timeout=5000)
        page.keyboard.press("Space")
        page.wait_for_function("() => document.querySelector('[data-part=status]')"
                               ".textContent.startsWith('Paused at t = ')", timeout=2000)
        paused = int(scrub.input_value())
        time.sleep(0.3)
        assert int(scrub.input_value()) == paused, "Space did not pause"
        assert status.inner_text().endswith(page.locator('[data-part="time"]').inner_text())
        page.keyboard.press("ArrowRight")
        assert int(scrub.input_value()) == paused + 1
        page.keyboard.press("ArrowLeft")
        page.keyboard.press("ArrowLeft")
        assert int(scrub.input_value()) == paused - 1
        assert page.locator('[data-part="play"]').inner_text().strip().endswith("play")
    assert not page.errors, page.errors


# ------------------------------------------------------------------------- lecture page
@pytest.fixture(scope="module")
def lecture(browser):
    server = bs.Voila(bs.LECTURE)
    server.start()
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    try:
        bs.open_lecture(page, server.url)
        yield page
    finally:
        page.close()
        server.stop()


@pytest.mark.timeout(300)
def test_the_lecture_page_passes_axe(lecture):
    lecture.wait_for_timeout(500)
    acc.assert_clean(lecture, "the Voila lecture page")
    names = lecture.evaluate("() => [...document.querySelectorAll('.noUi-handle')]"
                             ".map(h => h.getAttribute('aria-label'))")
    assert len(names) >= bs.lecture_sliders() and all(names), names
    assert all(re.search(r"\(.+\)", n) for n in names), f"a slider without its unit: {names}"


@pytest.mark.timeout(300)
def test_the_projector_mode_passes_axe(browser, monkeypatch):
    """`make present LARGE=1`: larger figures and text, the same rules."""
    monkeypatch.setenv("VDLAB_SCALE", "1.6")
    with bs.Voila(bs.LECTURE) as server:
        page = browser.new_page(viewport={"width": 1600, "height": 1000})
        try:
            bs.open_lecture(page, server.url)
            # the projector's layout, in every explorer
            assert page.locator(".vdlab-large").count() >= len(explore.EXPLORERS)
            acc.assert_clean(page, "the lecture page in projector mode")
        finally:
            page.close()


# The explorers' outputs, in page order, and what the keyboard test reads from them.
_JS_EXPLORER = """([i, what]) => {
  const box = [...document.querySelectorAll('.jp-OutputArea-output')]
      .filter(o => o.querySelector('canvas.vdlab-live-canvas'))[i];
  const canvas = box.querySelector('canvas.vdlab-live-canvas');
  const handle = box.querySelector('.noUi-handle');
  const button = (word) => [...box.querySelectorAll('button')]
      .find(b => b.textContent.trim() === word);
  if (what === 'count') return document.querySelectorAll('canvas.vdlab-live-canvas').length;
  if (what === 'state') return { value: handle.getAttribute('aria-valuenow'),
      label: canvas.getAttribute('aria-label'), frames: +canvas.dataset.frames,
      rows: box.querySelectorAll('.vdlab-live-describe tbody tr').length };
  const target = what === 'slider' ? handle : button(what);
  return document.activeElement === target;
}"""


def _tab_to(page, i: int, what: str, back: bool = False, limit: int = 120) -> int:
    """Press Tab (Shift+Tab) until explorer i's ``what`` has the focus; the presses."""
    for presses in range(1, limit + 1):
        page.keyboard.press("Shift+Tab" if back else "Tab")
        if page.evaluate(_JS_EXPLORER, [i, what]):
            return presses
    raise AssertionError(f"explorer {i + 1}: {limit} Tab presses never reached {what}")


def _wait(page, i: int, done, what: str, timeout: float = 10.0) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        state = page.evaluate(_JS_EXPLORER, [i, "state"])
        if done(state):
            return state
        if time.monotonic() > deadline:
            raise AssertionError(f"explorer {i + 1}: {what}; now {state}")
        time.sleep(0.1)


@pytest.mark.timeout(300)
def test_every_explorer_works_from_the_keyboard_alone(lecture):
    page = lecture
    count = page.evaluate(_JS_EXPLORER, [0, "count"])
    assert count == len(explore.EXPLORERS)
    page.evaluate("() => document.activeElement && document.activeElement.blur()")
    for i in range(count):
        _tab_to(page, i, "slider")
        before = page.evaluate(_JS_EXPLORER, [i, "state"])
        page.keyboard.press("ArrowRight")
        page.keyboard.press("PageUp")
        moved = _wait(page, i, lambda s, b=before: s["value"] != b["value"] and
                      s["frames"] > b["frames"] and s["label"] != b["label"],
                      "the arrow keys did not change the value, the frame and its aria-label")
        assert float(moved["value"]) > float(before["value"])
        _tab_to(page, i, "Pin")
        page.keyboard.press("Enter")
        _wait(page, i, lambda s, m=moved: s["rows"] > m["rows"],
              "Enter on Pin added no ghost curve to the describe table")
        _tab_to(page, i, "Reset", back=True)
        page.keyboard.press("Enter")
        _wait(page, i, lambda s, b=before: s["value"] == b["value"],
              "Enter on Reset did not put the slider back")
        # the next explorer's controls come after this one's
        _tab_to(page, i, "Clear pins")
        page.keyboard.press("Enter")
