"""The notebooks and the live explorers in a real browser: JupyterLab + headless Chromium.

What nbval and test_explore.py cannot see: that the JavaScript half works. Each test
opens a notebook in a private JupyterLab (a throw-away copy of notebooks/), runs it with
JupyterLab's own "Run All Cells", and looks at the page: no error output, the widgets
and the explorers' live canvases drawn, the animation players alive; then it drives
each explorer's slider with the keyboard and with a mouse drag and checks that new
frames reach the canvas and its pixels change. The same run of each notebook is also
scanned by axe-core (WCAG 2.1 A and AA, issue 22): its outputs, not JupyterLab's own
chrome, and every figure's alt text. The other pages vdlab renders are scanned in
test_accessibility_pages.py.

The Lab app is loaded once per module in one page (loading it costs Chromium about 7 s
of CPU), and each test opens its notebook there as File > Open does; afterwards every
document is closed and every kernel shut down.

Screenshots go to test-artifacts/browser/ (git-ignored) when a test fails, and with
VDLAB_SCREENSHOTS=1 one of each notebook and explorer after a clean run too. Needs
/usr/bin/chromium and Python playwright (no downloaded browser): without them the tests
are skipped, or fail when CI=true.
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import re
import time
from pathlib import Path

import accessibility_support as acc
import browser_support as bs
import pytest

from vdlab import explore, sessions

ROOT = bs.ROOT
ARTIFACTS = ROOT / "test-artifacts" / "browser"
# Screenshots of clean runs, for a person to look at (a whole notebook costs Chromium about
# 3 s): only when asked for. A failure always leaves one.
SCREENSHOTS = os.environ.get("VDLAB_SCREENSHOTS") == "1"
# The solution notebooks run in the real Lab. Their student copies are generated from
# them with the same explorer and animation calls, and nbval executes every student
# cell in a kernel; a second browser run of each (about 90 s) would add little.
NOTEBOOKS = [f"solutions/{p.name}"
             for p in sorted((ROOT / "notebooks" / "solutions").glob("*.ipynb"))]
# The explorers are driven in the lecture notebook, which shows each registered one.
LECTURE = str(bs.LECTURE.relative_to(ROOT / "notebooks"))
EXPLORERS = tuple(explore.EXPLORERS)  # the registry
TITLES = {name: model.title for name, model in explore.MODELS.items()}
# A call that shows an explorer or an animation player, from the registries: every
# vdlab.explore.<name>( and every public *_animation( of the sessions' animation modules
# (vdlab.animate.<name>).
EXPLORE_CALL = re.compile(rf"\bexplore\.({'|'.join(map(re.escape, EXPLORERS))})\(")
ANIMATIONS = [name for name in sessions.names("animation") if name.endswith("_animation")]
ANIMATION_CALL = re.compile(rf"\b({'|'.join(ANIMATIONS)})\(")
# Every explorer shows at least as many sliders as the registered model with fewest.
FEWEST_SLIDERS = min(len(model.sliders) for model in explore.MODELS.values())

# The output area of an explorer: sliders and its live canvas (vdlab.explore._canvas).
LIVE_CANVAS = "canvas.vdlab-live-canvas"
EXPLORER_OUTPUT = f".jp-OutputArea-output:has({LIVE_CANVAS}):has(.widget-slider)"

# A student's pendulum_eom that takes over 0.5 s per solve (it sleeps when a solve starts)
SLOW_EXPLORER = """\
%matplotlib inline
import time
import vdlab
from vdlab import explore


def slow_eom(t, z, g, L, b, m):
    if t == 0:
        time.sleep(0.5)
    return vdlab.pendulum_eom(t, z, g, L, b, m)


explore.pendulum(slow_eom)
"""

OPEN_MS = 90_000        # open a notebook and start its kernel
RUN_MS = 240_000        # Run All Cells of one notebook
RENDER_MS = 10_000      # widgets and figures drawn after the run
FRAME_S = 5.0           # a new explorer frame after a key press


# ------------------------------------------------------------------------------ fixtures
def _unavailable(reason: str):
    if os.environ.get("CI") == "true":
        pytest.fail(f"browser tests cannot run on CI: {reason}", pytrace=False)
    pytest.skip(f"browser tests skipped: {reason}")


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A private JupyterLab on a temporary copy of notebooks/, stopped by its PID."""
    reason = bs.browser_unavailable() or acc.have_axe()
    if reason:
        _unavailable(reason)
    tmp = tmp_path_factory.mktemp("browser")
    notebook_dir = bs.copy_notebooks(tmp)
    bs.write_notebook(notebook_dir / "canary.ipynb",
                      ["print('before the error')", "1 / 0", "print('never reached')"])
    bs.write_notebook(notebook_dir / "slow.ipynb", [SLOW_EXPLORER])
    server = bs.JupyterLab(notebook_dir, tmp / "lab").start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def browser(lab):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = bs.launch_chromium(playwright)
        try:
            yield chromium
        finally:
            chromium.close()


@pytest.fixture(scope="module")
def lab_page(browser, lab):
    """One page with the JupyterLab app loaded (started and restored), for the module."""
    context = browser.new_context(viewport={"width": 1400, "height": 900})
    context.set_default_timeout(30_000)
    page = context.new_page()
    page.console_errors = []
    page.on("console", lambda m: m.type == "error" and page.console_errors.append(m.text))
    page.on("pageerror", lambda e: page.console_errors.append(f"page error: {e}"))
    try:
        _load_lab(page, lab)
        yield page
    finally:
        context.close()


def _load_lab(page, lab) -> None:
    page.goto(f"{lab.base}/lab?reset&token={lab.token}", timeout=OPEN_MS)
    page.wait_for_function("() => window.jupyterapp && window.jupyterapp.started !== undefined",
                           timeout=OPEN_MS)
    page.evaluate("async () => { await window.jupyterapp.started; "
                  "await window.jupyterapp.restored; }")


@pytest.fixture
def page(lab_page, lab):
    """The Lab page with no document open; afterwards its documents are closed (unsaved)
    and the kernels shut down. If that fails, the app is loaded again for the next test."""
    lab_page.console_errors.clear()
    try:
        yield lab_page
    finally:
        closed = False
        with contextlib.suppress(Exception):
            closed = lab_page.evaluate(bs.JS_CLOSE_ALL)
        with contextlib.suppress(Exception):
            lab.shutdown_kernels()
        if not closed:
            _load_lab(lab_page, lab)


# ------------------------------------------------------------------------------ helpers
def _shot_path(label: str) -> Path:
    return ARTIFACTS / f"{label.replace('/', '-').removesuffix('.ipynb')}.png"


@contextlib.contextmanager
def _screenshot_on_failure(nb: bs.Notebook, label: str):
    """On any failure: screenshot first, then fail with the error text on the page."""
    try:
        yield
    except Exception as problem:
        shot = _shot_path(label)
        with contextlib.suppress(Exception):
            nb.screenshot_full(shot)
        visible = "(page unreadable)"
        with contextlib.suppress(Exception):
            visible = nb.visible_errors()
        console = "\n".join(getattr(nb.page, "console_errors", [])[-8:]) or "(none)"
        raise AssertionError(
            f"{label}: {type(problem).__name__}: {problem}\n"
            f"--- visible errors:\n{visible}\n--- browser console errors:\n{console}\n"
            f"--- screenshot: {shot}"
        ) from problem


def _code_sources(lab: bs.JupyterLab, path: str) -> list[str]:
    nb = json.loads((lab.notebook_dir / path).read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]


def _open_and_run(nb: bs.Notebook) -> None:
    """Open the notebook, Run All Cells; no error output, every code cell counted."""
    nb.open_in_app(timeout_ms=OPEN_MS)
    nb.run_all(timeout_ms=RUN_MS)
    errors = nb.errors()
    assert not errors, "error output after Run All Cells:\n" + "\n".join(errors)
    counts = nb.execution_counts()
    missing = [i + 1 for i, n in enumerate(counts) if n is None]
    assert not missing, f"code cells {missing} of {len(counts)} never ran (no execution count)"


# Live canvases drawn: every one has a size and at least one frame on it.
_JS_FIGURES_DRAWN = """() => {
  const figs = [...document.querySelectorAll(
      '.jp-NotebookPanel:not(.lm-mod-hidden) canvas.vdlab-live-canvas')];
  return figs.length > 0 && figs.every(c => c.width > 0 && +c.dataset.frames > 0);
}"""


def _check_explorers_rendered(page, n_explorers: int) -> None:
    """Sliders and figures of `n_explorers` explorers are on the page and drawn."""
    outputs = page.locator(EXPLORER_OUTPUT)
    outputs.first.wait_for(state="attached", timeout=RENDER_MS)
    assert outputs.count() >= n_explorers, \
        f"{n_explorers} explorer calls but {outputs.count()} explorers on the page"
    try:
        page.wait_for_function(_JS_FIGURES_DRAWN, timeout=RENDER_MS, polling=200)
    except Exception:
        sizes = page.evaluate("() => [...document.querySelectorAll("
                              "'canvas.vdlab-live-canvas')].map(c => c.width + "
                              "'x' + c.height + ' frames ' + c.dataset.frames)")
        raise AssertionError(f"live figure never drawn (canvases {sizes})") from None
    for i in range(outputs.count()):
        out = outputs.nth(i)
        sliders = out.locator(".widget-slider")
        assert sliders.count() >= FEWEST_SLIDERS, f"explorer {i + 1}: {sliders.count()} sliders"
        for j in range(sliders.count()):
            box = sliders.nth(j).bounding_box()
            assert box and box["width"] > 50 and box["height"] > 10, \
                f"explorer {i + 1}, slider {j + 1} not laid out: {box}"
            assert sliders.nth(j).locator(".noUi-handle").count() == 1
        canvas = out.locator(LIVE_CANVAS).first
        canvas.scroll_into_view_if_needed()
        colours, ink = bs.png_stats(canvas.screenshot())
        assert colours > 20 and ink > 0.02, \
            f"explorer {i + 1}: figure looks blank ({colours} colours, {ink:.1%} ink)"


_JS_PLAYERS = """() => [...document.querySelectorAll('input[type=range][id$="-scrub"]')].map(s => {
  const id = s.id.slice(0, -'-scrub'.length);
  const time = document.getElementById(id + '-time');
  const before = time.textContent;
  s.value = Math.floor(+s.max / 2);
  s.dispatchEvent(new Event('input'));
  const after = time.textContent;
  s.value = 0; s.dispatchEvent(new Event('input'));
  return {id, frames: +s.max + 1, before, after,
          svg: !!document.getElementById(id).querySelector('svg')};
})"""


def _check_players(page, n_calls: int) -> None:
    """vdlab.animate players: present, and their script answers the time slider."""
    players = page.evaluate(_JS_PLAYERS)
    assert len(players) >= n_calls, f"{n_calls} animation calls but {len(players)} players"
    for p in players:
        assert p["svg"] and p["frames"] > 10, f"player {p['id']} incomplete: {p}"
        assert p["after"] != p["before"], f"player {p['id']} script did not run: {p}"


# JupyterLab's own chrome (menus, toolbars, side bars) is not vdlab's: only the outputs
# are scanned. What axe finds in the whole page is printed for the record (pytest -s).
OUTPUTS = ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output"


def _check_outputs_pass_axe(page, path: str) -> None:
    """The notebook's outputs pass axe-core's WCAG 2.1 A and AA rules, and every figure
    in them has a real alt text (the lecture notebook's figures are live canvases)."""
    images = page.evaluate(f"() => [...document.querySelectorAll('{OUTPUTS} img')]"
                           ".map(i => i.getAttribute('alt') || '')")
    assert images or path == LECTURE, f"{path}: no figure in the outputs"
    bad = [a for a in images if not acc.real_alt(a)]
    assert not bad, f"{path}: images without a real alt text {bad}"
    print(f"\n{path}: axe in the whole JupyterLab page: {acc.summary(acc.axe_scan(page))}")
    acc.assert_clean(page, f"{path} outputs in JupyterLab", [OUTPUTS])


def _number(readout: str) -> float:
    """A slider readout as a number (d3-format writes a Unicode minus sign)."""
    return float(readout.strip().replace("\u2212", "-"))


def _wait_changed(read, before, timeout_s: float, what: str):
    deadline = time.monotonic() + timeout_s
    while True:
        now = read()
        if now != before:
            return now
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} did not change within {timeout_s:.0f} s")
        time.sleep(0.1)


def _wait_still(read, timeout_s: float, quiet_s: float = 1.0):
    """``read()`` once it has not changed for ``quiet_s`` s (or at ``timeout_s``)."""
    deadline = time.monotonic() + timeout_s
    value, since = read(), time.monotonic()
    while time.monotonic() < deadline and time.monotonic() - since < quiet_s:
        time.sleep(0.1)
        now = read()
        if now != value:
            value, since = now, time.monotonic()
    return value


# ------------------------------------------------------------------------------ tests
WIDGET_PLUGINS = ["@jupyter-widgets/jupyterlab-manager:plugin", "anywidget:plugin"]


def test_lab_loads_the_widget_extensions(page):
    """With private JUPYTER_DATA_DIR etc., the venv's ipywidgets and anywidget labextensions
    (sys.prefix/share/jupyter/labextensions) are still found and activated."""
    state = page.evaluate("(ids) => ids.map(id => [id, window.jupyterapp.hasPlugin(id), "
                          "window.jupyterapp.isPluginActivated(id)])", WIDGET_PLUGINS)
    missing = [s for s in state if not (s[1] and s[2])]
    assert not missing, f"labextensions not loaded/activated ([id, has, active]): {missing}"


def test_error_outputs_are_detected(page, lab):
    """The error check is not vacuous: a cell that raises is found, by model and DOM."""
    nb = bs.Notebook(page, lab, "canary.ipynb").open_in_app(timeout_ms=OPEN_MS)
    with _screenshot_on_failure(nb, "canary"):
        assert nb.run_all(timeout_ms=RUN_MS) is False  # JupyterLab stops at the error
        errors = nb.errors()
        assert any("ZeroDivisionError" in e for e in errors if e.startswith("cell 2")), errors
        assert any(e.startswith("rendered:") and "ZeroDivisionError" in e for e in errors), \
            errors
        assert nb.execution_counts()[2] is None


@pytest.mark.parametrize("path", NOTEBOOKS)
def test_notebook_runs_clean_in_jupyterlab(page, lab, path):
    """Run All Cells: no error, every cell counted, explorers, figures, players drawn."""
    sources = _code_sources(lab, path)
    n_explorers = sum(len(EXPLORE_CALL.findall(s)) for s in sources)
    n_players = sum(len(ANIMATION_CALL.findall(s)) for s in sources)
    nb = bs.Notebook(page, lab, path)
    with _screenshot_on_failure(nb, path):
        _open_and_run(nb)
        if n_explorers:
            _check_explorers_rendered(page, n_explorers)
        if n_players:
            _check_players(page, n_players)
        _check_outputs_pass_axe(page, path)
        if SCREENSHOTS:
            nb.screenshot_full(_shot_path(path))


def _frames(canvas) -> int:
    return int(canvas.evaluate("c => +c.dataset.frames"))


def _count(canvas, what: str) -> int:
    """A counter the live canvas keeps (vdlab.explore._canvas): "received" frames sent
    ahead, frames drawn from them ("ahead")."""
    return int(canvas.evaluate(f"c => +(c.dataset.{what} || 0)"))


def _step_key(name: str, readout: str) -> str:
    """The page's name for the first slider's value in a frame, "L:23": its step number
    (vdlab.explore.engine.Explorer._key), from the slider's readout."""
    from vdlab.explore import MODELS

    model = MODELS[name]
    first = model.sliders[0]
    p = model.parameters[first]
    low, _high, step = (p.to_display(v) for v in p.slider)
    return f"{first}:{round((_number(readout) - low) / step)}"


def _wait_shown(canvas, key: str, what: str) -> None:
    """Wait until the frame drawn is the one for ``key`` (its data-key names it)."""
    deadline = time.monotonic() + FRAME_S
    while key not in canvas.evaluate("c => c.dataset.key || ''").split(","):
        if time.monotonic() > deadline:
            shown = canvas.evaluate("c => c.dataset.key")
            raise AssertionError(f"{what}: the frame drawn is for {shown}, not {key}")
        time.sleep(0.05)


def _settled_shot(canvas) -> bytes:
    """A screenshot of the canvas once two in a row agree (no frame on its way)."""
    shot = canvas.screenshot()
    for _ in range(20):
        time.sleep(0.15)
        again = canvas.screenshot()
        if bs.same_pixels(shot, again):
            break
        shot = again
    return shot


def _wait_new_pixels(canvas, shot: bytes, what: str) -> None:
    deadline = time.monotonic() + FRAME_S
    while bs.same_pixels(shot, canvas.screenshot()):
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}, but the figure's pixels did not change within "
                                 f"{FRAME_S:.0f} s")
        time.sleep(0.1)


def test_every_explorer_follows_a_key_press_and_a_drag(page, lab):
    """In the lecture notebook, each explorer's first slider: ArrowRight x3, then a mouse
    drag; both times the readout moves, new frames reach the canvas, its pixels change."""
    nb = bs.Notebook(page, lab, LECTURE)
    with _screenshot_on_failure(nb, "explorers"):
        _open_and_run(nb)
        _check_explorers_rendered(page, len(EXPLORERS))
        _check_outputs_pass_axe(page, LECTURE)
        # The kernel sends no frames ahead after a solve slower than AHEAD_SLOW, which a
        # busy machine can make any solve (a quiet CI run lost the quarter car's this way):
        # this test is about the frames ahead, so they are sent however long a solve took.
        nb.execute("import math\nfrom vdlab.explore import ahead\nahead.AHEAD_SLOW = math.inf")
        any_asked = False
        for name in EXPLORERS:
            box = page.locator(EXPLORER_OUTPUT).filter(has_text=TITLES[name]).first
            slider = box.locator(".widget-slider").first
            readout = slider.locator(".widget-readout")
            handle = slider.locator(".noUi-handle")
            canvas = box.locator(LIVE_CANVAS).first
            box.scroll_into_view_if_needed()
            shot, value, frames = _settled_shot(canvas), readout.inner_text(), _frames(canvas)

            handle.click()
            # a hand on the slider: the kernel sends the frames of the values next to it,
            # and a key press is then drawn from one of them, with no message
            _wait_changed(functools.partial(_count, canvas, "received"), 0, FRAME_S,
                          f"{name}: frames sent ahead")
            # all of them: on a busy machine the frame of the next value may come last
            _wait_still(functools.partial(_count, canvas, "received"), FRAME_S)
            for _ in range(3):
                page.keyboard.press("ArrowRight")
            new_value = _wait_changed(readout.inner_text, value, 3.0, f"{name}'s readout")
            assert _number(new_value) > _number(value), (value, new_value)
            _wait_new_pixels(canvas, shot, f"{name}: key presses moved {value} -> {new_value}")
            assert _frames(canvas) > frames
            _wait_shown(canvas, _step_key(name, new_value), f"{name} after the keys")
            assert _count(canvas, "ahead") > 0, f"{name}: no key press drawn from a frame ahead"

            shot, value, frames = _settled_shot(canvas), readout.inner_text(), _frames(canvas)
            asked = _count(canvas, "asked")
            nb.watch_kernel_status()
            grip = handle.bounding_box()
            x, y = grip["x"] + grip["width"] / 2, grip["y"] + grip["height"] / 2
            page.mouse.move(x, y)
            page.mouse.down()
            for step in range(1, 21):  # 1 s of dragging, 3 px at a time
                page.mouse.move(x - 3 * step, y)
                time.sleep(0.05)
            # The sliders sync only when let go: frames that come while the hand still
            # holds the slider came by the canvas's own path (vdlab.explore._canvas)
            _wait_changed(functools.partial(_frames, canvas), frames, FRAME_S,
                          f"{name}: frames while the slider is held")
            # and the frame drawn is the one for the value under the hand (sent ahead
            # or asked for), not an older one
            held = readout.inner_text()
            _wait_shown(canvas, _step_key(name, held), f"{name} held at {held}")
            # frames asked for (widget messages) leave JupyterLab's kernel indicator alone
            # (jupyter-config/labconfig/page_config.json): it redraws for every change
            statuses = nb.kernel_statuses()
            if _count(canvas, "asked") > asked:
                any_asked = True
                assert statuses == [], (f"{name}: the kernel indicator changed {statuses} while "
                                        "the page asked for frames")
            page.mouse.up()
            new_value = _wait_changed(readout.inner_text, value, 3.0, f"{name}'s readout (drag)")
            _wait_new_pixels(canvas, shot, f"{name}: a drag moved {value} -> {new_value}")
            nb.wait_settled()
            assert _frames(canvas) > frames + 1, "a drag should bring several frames"
            _wait_shown(canvas, _step_key(name, new_value), f"{name} let go at {new_value}")
            if name == "quarter_car":  # a choice: the same slider values, a new picture
                shot = _settled_shot(canvas)
                box.get_by_role("radio", name="sine", exact=True).click()
                _wait_new_pixels(canvas, shot, "quarter car: the sine road was chosen")
            if SCREENSHOTS:
                box.screenshot(path=str(_shot_path(f"explorer-{name}")))
        nb.wait_settled()
        assert not nb.errors(), nb.errors()
        # the page asked for some of the drags' frames (so the check above ran), and code
        # run in the kernel still shows busy
        assert any_asked, "no drag asked the kernel for a frame"
        nb.watch_kernel_status()
        nb.execute("1 + 1")
        assert "busy" in nb.kernel_statuses(), "code ran without busy"


# Every change of the first live canvas's "lagging" class, with its time in the page.
_JS_WATCH_LAGGING = """(box) => {
  const changes = window.__vdLagging = [];
  let last = box.classList.contains('vdlab-live-lagging');
  new MutationObserver(() => {
    const now = box.classList.contains('vdlab-live-lagging');
    if (now !== last) { last = now; changes.push([now, performance.now()]); }
  }).observe(box, { attributes: true, attributeFilter: ['class'] });
}"""


def test_a_figure_waiting_for_a_slow_function_fades_until_its_frame_comes(page, lab):
    """With a slow eom of the student's own, a key press leaves the figure behind its
    slider for a while: it fades (JupyterLab's kernel indicator does not show the wait),
    and comes back with the frame for the new value."""
    nb = bs.Notebook(page, lab, "slow.ipynb")
    with _screenshot_on_failure(nb, "slow-explorer"):
        _open_and_run(nb)
        _check_explorers_rendered(page, 1)
        box = page.locator(EXPLORER_OUTPUT).first
        canvas = box.locator(LIVE_CANVAS).first
        slider = box.locator(".widget-slider").first
        readout = slider.locator(".widget-readout")
        widget = canvas.locator("xpath=..")  # the element the script marks
        nb.wait_settled()
        assert "vdlab-live-lagging" not in (widget.get_attribute("class") or "")
        widget.evaluate(_JS_WATCH_LAGGING)
        value = readout.inner_text()
        slider.locator(".noUi-handle").click()
        page.keyboard.press("ArrowRight")
        new_value = _wait_changed(readout.inner_text, value, 3.0, "the readout")
        # the frame for the new value takes a solve (0.5 s or more): the figure fades
        # meanwhile, and is back once that frame is drawn
        _wait_shown(canvas, _step_key("pendulum", new_value), "the slow pendulum")
        deadline = time.monotonic() + FRAME_S
        while page.evaluate("() => window.__vdLagging.length") < 2:
            assert time.monotonic() < deadline, (
                f"the lagging class changed {page.evaluate('() => window.__vdLagging')}: "
                "the figure should fade while it waits for the kernel, then come back")
            time.sleep(0.05)
        (faded, _), (back, _) = page.evaluate("() => window.__vdLagging")[:2]
        assert faded and not back, page.evaluate("() => window.__vdLagging")
        assert "vdlab-live-lagging" not in (widget.get_attribute("class") or "")
        assert not nb.errors(), nb.errors()
