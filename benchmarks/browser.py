"""Do the explorers follow the hand? Frames/s while dragging and key -> frame, in a browser.

    .venv/bin/python benchmarks/browser.py                    # JupyterLab and Voila
    .venv/bin/python benchmarks/browser.py --where lab --seconds 4 --keys 12
    .venv/bin/python benchmarks/browser.py --vdlab /path/to/other/checkout   # e.g. before

A generated notebook shows the three explorers (vdlab.explore.pendulum(),
.quarter_car(), .tyre()) and a naive version of each: ``ipywidgets.interact``
over a function that solves the same model (the model spec's own solve) and
plots three panels with plt.subplots (%matplotlib inline). It runs in a private
JupyterLab and in Voila (as `make present` serves the lecture), in Debian's
Chromium through Playwright.

Per case, on the first slider (--every-slider: on each slider in turn, except those
the explorer's current choice leaves unused, which are disabled):
* 60 Hz: the same drag played as pointer events from inside the page, 60 a
  second on their own clock, as a real mouse reports them (it does not wait for
  the page to take each move, as Playwright's does).
* drag: the mouse holds the handle and moves it back and forth (80 px, or less
  where the track ends sooner, in 30 steps, as fast as the page takes the moves:
  about 60 moves/s on a quiet page; the moves/s are printed) for --seconds;
  frames/s = frames that reached the page during the drag / its duration. A
  frame is counted where it lands: a live canvas counts its own draws
  (data-frames), an ipympl canvas (an older vdlab) its drawImage calls, the
  naive version its output <img> loads.
* cold: a key press on another slider first (so no frame of the dragged slider's
  values at the new setting has been made yet, and the kernel's frames ahead must
  keep up with the hand), then 1 s of the 60 Hz drag.
* kept: the share of those frames the page drew from the frames the kernel sent
  ahead (or earlier), with no message to the kernel (data-kept of the live canvas).
  --no-ahead turns the frames ahead off (the page still keeps the frames it has
  asked for); --vdlab with an older checkout measures one that keeps none.
* key: focus the handle, press ArrowRight, time from the keydown to the
  animation frame after the next frame landed (performance.now() in the page).
  Between presses the page waits until the picture has been still for 400 ms.
  The first two presses are a warm-up.

Targets (issue 11): >= 30 frames/s while dragging, key -> frame <= 50 ms median.
On a shared machine the numbers are pessimistic; the load average is printed.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import browser_support as bs  # noqa: E402

NAMES = ("pendulum", "quarter_car", "tyre")
TITLES = {"pendulum": "Pendulum explorer", "quarter_car": "Quarter-car explorer",
          "tyre": "Tyre explorer"}
WARMUP = 2
STEPS = 30  # mouse moves per sweep of the drag (one way)

SETUP = """\
import vdlab
import vdlab.explore.engine
%matplotlib inline
import ipywidgets as widgets
import matplotlib.pyplot as plt
from IPython.display import display
from vdlab import explore
"""
NO_AHEAD = """\
vdlab.explore.ahead.AHEAD_STEPS = vdlab.explore.ahead.AHEAD_OTHERS = 0
"""
NAIVE = """\
from vdlab.explore import MODELS


def naive(name):
    \"\"\"interact over the model's own solve, a new inline figure per change.\"\"\"
    model = MODELS[name]
    base = {**model.parameters.defaults(), **{c.name: c.default for c in model.choices}}
    def show(**shown):
        v = {**base, **{k: model.parameters[k].from_display(x) for k, x in shown.items()}}
        r = model.solve(v)
        fig, axes = plt.subplots(1, 3, figsize=(9.6, 3.0), dpi=72)
        for ax, key in zip(axes, [*model.study, model.study[0]]):
            ax.plot(r["t"], r[key])
            ax.set_xlabel("t (s)")
            ax.grid(True)
        plt.show()
    sliders = {}
    for k in model.sliders:
        p = model.parameters[k]
        low, high, step = (p.to_display(x) for x in p.slider)
        sliders[k] = widgets.FloatSlider(value=p.to_display(p.default), min=low, max=high,
                                         step=step, description=p.label(),
                                         continuous_update=True)
    display(widgets.VBox([widgets.HTML(f"<b>naive {name}</b>"),
                          widgets.interactive(show, **sliders)]))
"""

# Counters the page keeps: ipympl's draws (drawImage per canvas) and <img> loads under a root.
INIT = """
window.__vdDraws = new WeakMap();
const drawImage = CanvasRenderingContext2D.prototype.drawImage;
CanvasRenderingContext2D.prototype.drawImage = function (...args) {
  const c = this.canvas;
  window.__vdDraws.set(c, (window.__vdDraws.get(c) || 0) + 1);
  return drawImage.apply(this, args);
};
"""
_JS_FRAMES = """(root) => {
  if (!root.__vdArmed) {
    root.__vdArmed = true; root.__vdLoads = 0;
    root.addEventListener('load', (e) => { if (e.target.tagName === 'IMG') root.__vdLoads++; },
                          true);
  }
  const live = root.querySelector('canvas.vdlab-live-canvas');
  if (live) return +live.dataset.frames;
  const mpl = root.querySelector('.jupyter-matplotlib-canvas-div canvas');
  if (mpl) return window.__vdDraws.get(mpl) || 0;
  return root.__vdLoads;
}"""
_JS_KEPT = """(root) => {
  const live = root.querySelector('canvas.vdlab-live-canvas');
  return live ? +(live.dataset.kept || 0) : 0;
}"""
_JS_STILL = """async ([root, ms]) => {
  const frames = FRAMES;
  let last = frames(root), since = performance.now();
  const end = performance.now() + 20000;
  while (performance.now() < end) {
    await new Promise(r => setTimeout(r, 50));
    const now = frames(root);
    if (now !== last) { last = now; since = performance.now(); }
    else if (performance.now() - since >= ms) return true;
  }
  return false;
}""".replace("FRAMES", _JS_FRAMES)


def find_root(page, text: str, timeout_ms: int = 120_000):
    """The output element that holds a case: found by its title, once it has a picture."""
    loc = page.locator(".jp-OutputArea-output").filter(has_text=text).filter(
        has=page.locator(".widget-slider")).first
    loc.wait_for(state="attached", timeout=timeout_ms)
    loc.scroll_into_view_if_needed()
    deadline = time.monotonic() + 30
    page.evaluate(_JS_FRAMES, loc.element_handle())  # start counting this root's <img> loads
    while not page.evaluate("(r) => !!r.querySelector('img, canvas.vdlab-live-canvas, "
                            ".jupyter-matplotlib-canvas-div canvas')", loc.element_handle()):
        if time.monotonic() > deadline:
            raise RuntimeError(f"{text}: no picture drawn")
        time.sleep(0.2)
    return loc


def sweep(root, slider: int = 0) -> float:
    """How far the drag goes, in px: up to 80 px towards the side of the track with more
    room (negative: to the left), so the handle never stops at the end of the slider."""
    grip = root.locator(".noUi-handle").nth(slider).bounding_box()
    track = root.locator(".noUi-target").nth(slider).bounding_box()
    x = grip["x"] + grip["width"] / 2
    left, right = x - track["x"], track["x"] + track["width"] - x
    return -min(80.0, 0.8 * left) if left >= right else min(80.0, 0.8 * right)


def drag_rate(page, root, seconds: float, slider: int = 0) -> tuple[float, float, float]:
    """Frames/s reaching the page while the mouse drags a slider (the first one unless
    told) back and forth, the mouse moves/s that the page was given, and the share of
    frames drawn from those kept in the page."""
    handle = root.locator(".noUi-handle").nth(slider)
    handle.scroll_into_view_if_needed()
    grip = handle.bounding_box()
    x, y = grip["x"] + grip["width"] / 2, grip["y"] + grip["height"] / 2
    element = root.element_handle()
    page.mouse.move(x, y)  # a short warm-up drag: the first one on a fresh page is not timed
    page.mouse.down()
    page.mouse.move(x - 10, y, steps=3)
    page.mouse.move(x, y, steps=3)
    page.mouse.up()
    page.evaluate(_JS_STILL, [element, 400])
    grip = handle.bounding_box()
    x, y = grip["x"] + grip["width"] / 2, grip["y"] + grip["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    reach = sweep(root, slider)
    kept = page.evaluate(_JS_KEPT, element)
    before, start = page.evaluate(_JS_FRAMES, element), time.perf_counter()
    moves = 0
    while time.perf_counter() - start < seconds:
        # Playwright's driver sends each step as soon as the page has taken the one
        # before: a move per call from here would cost a round trip each and feed the
        # page too few moves to count 30 frames/s.
        for target in (x + reach, x):
            page.mouse.move(target, y, steps=STEPS)
            moves += STEPS
    frames = page.evaluate(_JS_FRAMES, element) - before
    elapsed = time.perf_counter() - start
    kept = page.evaluate(_JS_KEPT, element) - kept
    page.mouse.up()
    page.evaluate(_JS_STILL, [element, 400])
    return frames / elapsed, moves / elapsed, kept / max(frames, 1)


# A mouse does not wait for the page: it reports its position 60 times a second or
# more, and the browser hands the page the latest one when it is free. Playwright's
# mouse waits for the page to take each move, so a busy page gets fewer moves and the
# count above is the frame rate of a slower hand. This one plays the same drag as
# pointer events at 60 Hz from inside the page, on a clock of their own.
_JS_STREAM = """async ([root, handle, seconds, steps, reach]) => {
  const frames = FRAMES;
  const box = handle.getBoundingClientRect();
  const x = box.left + box.width / 2, y = box.top + box.height / 2;
  // as a browser does for a mouse: a pointer event, then the mouse event (noUiSlider's)
  const send = (target, type, cx, buttons) => {
    const init = { bubbles: true, cancelable: true, composed: true, clientX: cx, clientY: y,
                   screenX: cx, screenY: y, pointerId: 1, pointerType: "mouse",
                   isPrimary: true, button: 0, buttons, view: window };
    target.dispatchEvent(new PointerEvent("pointer" + type, init));
    target.dispatchEvent(new MouseEvent("mouse" + type, init));
  };
  send(handle, "down", x, 1);
  const before = frames(root), start = performance.now();
  let moves = 0, cx = x;
  while (performance.now() - start < 1000 * seconds) {
    const phase = moves % (2 * steps);  // `reach` px in `steps` moves, then back
    cx = x + reach * (phase < steps ? phase + 1 : 2 * steps - phase - 1) / steps;
    send(document.documentElement, "move", cx, 1);
    moves += 1;
    await new Promise((r) => setTimeout(r, start + 1000 * moves / 60 - performance.now()));
  }
  const elapsed = (performance.now() - start) / 1000, got = frames(root) - before;
  send(document.documentElement, "up", cx, 0);
  return [got / elapsed, moves / elapsed, got];
}""".replace("FRAMES", _JS_FRAMES)


def stream_rate(page, root, seconds: float, slider: int = 0) -> tuple[float, float]:
    """Frames/s while pointer events drag a slider at 60 Hz; and the share of them drawn
    from frames kept in the page."""
    handle = root.locator(".noUi-handle").nth(slider)
    handle.scroll_into_view_if_needed()
    element = root.element_handle()
    page.evaluate(_JS_STILL, [element, 400])
    kept = page.evaluate(_JS_KEPT, element)
    rate, _moves, frames = page.evaluate(_JS_STREAM, [element, handle.element_handle(),
                                                      seconds, STEPS, sweep(root, slider)])
    kept = page.evaluate(_JS_KEPT, element) - kept
    page.evaluate(_JS_STILL, [element, 400])
    return rate, min(kept / max(frames, 1), 1.0)


def enabled(root, slider: int) -> bool:
    """Is the slider in use? (The explorer disables those its choices leave unused.)"""
    return root.locator(".noUi-target").nth(slider).get_attribute("disabled") is None


def cold_rate(page, root, slider: int = 0) -> tuple[float, float]:
    """stream_rate for 1 s, just after a key press on another slider (one in use)."""
    others = [i for i in range(root.locator(".noUi-handle").count())
              if i != slider and enabled(root, i)]
    other = root.locator(".noUi-handle").nth(others[0])
    other.scroll_into_view_if_needed()
    other.click()
    page.keyboard.press("ArrowRight")
    return stream_rate(page, root, 1.0, slider)


def run_cases(page, seconds: float, presses: int, naive: bool, every_slider: bool) -> dict:
    results = {}
    for call in NAMES:
        name = call.split("(")[0]
        for kind, title in [("live", TITLES[name])] + ([("naive", f"naive {name}")] if naive
                                                       else []):
            try:
                root = find_root(page, title)
            except Exception as problem:  # report the case, go on with the others
                results[(call, kind, "-")] = "FAILED: " + str(problem).splitlines()[0][:120]
                continue
            count = root.locator(".noUi-handle").count() if every_slider else 1
            for slider in range(count):
                label = root.locator(".widget-slider").nth(slider).locator(
                    ".widget-label").inner_text().split(" (")[0].strip()
                if not enabled(root, slider):
                    results[(call, kind, label)] = "disabled (not used by this choice)"
                    continue
                try:
                    drag = drag_rate(page, root, seconds, slider)
                    stream = stream_rate(page, root, seconds, slider)
                    cold = cold_rate(page, root, slider)
                    keys = key_presses(page, root, presses, slider)
                    results[(call, kind, label)] = (drag, stream, cold, keys)
                except Exception as problem:  # report the case, go on with the others
                    results[(call, kind, label)] = "FAILED: " + str(problem).splitlines()[0][:120]
    return results


def key_presses(page, root, presses: int, slider: int = 0) -> list[float]:
    """key -> frame [ms]: keydown in the page to the animation frame after the new frame."""
    element = root.element_handle()
    handle = root.locator(".noUi-handle").nth(slider)
    handle.click()  # keyboard focus on the handle, as a student gives it
    out = []
    for i in range(presses + WARMUP):
        if not page.evaluate(_JS_STILL, [element, 400]):
            raise RuntimeError("the picture never settled")
        page.evaluate("""([root, handle]) => {
          const frames = FRAMES;
          const w = {before: frames(root), t0: null, t1: null};
          handle.addEventListener('keydown', () => {
            if (w.t0 === null) w.t0 = performance.now();
          }, {capture: true, once: true});
          w.done = (async () => {
            const start = performance.now();
            while (performance.now() - start < 10000) {
              await new Promise(requestAnimationFrame);
              if (w.t0 !== null && frames(root) > w.before) {
                w.t1 = performance.now(); return;
              }
            }
          })();
          window.__vdWatch = w;
          handle.focus();
        }""".replace("FRAMES", _JS_FRAMES), [element, handle.element_handle()])
        page.keyboard.press("ArrowRight")
        r = page.evaluate("async () => { const w = window.__vdWatch; await w.done; "
                          "return w.t1 === null ? null : w.t1 - w.t0; }")
        if r is None:
            raise RuntimeError(f"press {i + 1}: no new frame within 10 s")
        if i >= WARMUP:
            out.append(r)
    return out


def in_lab(browser, nb_dir: Path, tmp: Path, args) -> dict:
    with bs.JupyterLab(nb_dir, tmp / "lab") as lab:
        context = browser.new_context(viewport={"width": 1400, "height": 1000})
        context.add_init_script(INIT)
        page = context.new_page()
        nb = bs.Notebook(page, lab, "bench.ipynb").open()
        nb.run_all()
        errors = nb.errors()
        if errors:
            raise RuntimeError("the benchmark notebook failed:\n" + "\n".join(errors))
        out = run_cases(page, args.seconds, args.keys, not args.no_naive, args.every_slider)
        context.close()
        return out


def in_voila(browser, nb_dir: Path, tmp: Path, args) -> dict:
    with bs.Voila(nb_dir / "bench.ipynb", tmp / "voila") as voila:
        context = browser.new_context(viewport={"width": 1400, "height": 1000})
        context.add_init_script(INIT)
        page = context.new_page()
        page.goto(voila.url, timeout=180_000)
        # Voila lays the page out as the widgets arrive: start when every output is there
        page.wait_for_function("() => document.querySelectorAll('.widget-slider').length >= "
                               f"{5 * len(NAMES) * (1 if args.no_naive else 2)}",
                               timeout=180_000)
        if not args.no_naive:  # the naive figures arrive last and push the page down
            page.wait_for_function("() => [...document.querySelectorAll('img')].filter("
                                   "i => i.complete && i.naturalWidth > 0).length >= "
                                   f"{len(NAMES)}", timeout=180_000)
        page.wait_for_timeout(3000)
        out = run_cases(page, args.seconds, args.keys, not args.no_naive, args.every_slider)
        context.close()
        return out


def show(where: str, results: dict) -> None:
    print(f"\n{where}")
    print(f"{'explorer':12s} {'kind':6s} {'slider':8s} {'drag f/s':>8s} {'moves/s':>7s} "
          f"{'kept':>5s} {'60 Hz f/s':>9s} {'kept':>5s} {'cold f/s':>8s} {'kept':>5s} "
          f"{'key median ms':>13s} {'key p90 ms':>10s}")
    for (name, kind, label), r in results.items():
        if isinstance(r, str):
            print(f"{name:12s} {kind:6s} {label:8.8s} {r}")
            continue
        (rate, moves, kept), (stream, stream_kept), (cold, cold_kept), keys = r
        p90 = statistics.quantiles(keys, n=10, method="inclusive")[-1] if len(keys) > 1 else keys[0]
        print(f"{name:12s} {kind:6s} {label:8.8s} {rate:8.1f} {moves:7.0f} {kept:5.0%} "
              f"{stream:9.1f} {stream_kept:5.0%} {cold:8.1f} {cold_kept:5.0%} "
              f"{statistics.median(keys):13.0f} {p90:10.0f}")


def main() -> int:
    global NAMES
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=4.0, help="drag time per case")
    parser.add_argument("--keys", type=int, default=10, help="timed key presses per case")
    parser.add_argument("--where", default="lab,voila", help="lab, voila or both")
    parser.add_argument("--no-naive", action="store_true", help="the explorers only")
    parser.add_argument("--no-ahead", action="store_true",
                        help="no frames sent ahead (the page still keeps those it asked for)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="set a constant of vdlab.explore.engine (AHEAD_*: of "
                             "vdlab.explore.ahead) first, e.g. AHEAD_STEPS=40")
    parser.add_argument("--only", default=",".join(NAMES),
                        help="explorers to measure, by name or as a call with its choices, "
                             "e.g. \"quarter_car(masses=1, road='sine')\"")
    parser.add_argument("--every-slider", action="store_true",
                        help="every slider of each explorer, not only the first")
    parser.add_argument("--vdlab", type=Path, help="run another vdlab checkout (PYTHONPATH)")
    parser.add_argument("--lab-tracks-comms", action="store_true",
                        help="without jupyter-config/labconfig: JupyterLab's kernel indicator "
                             "turns busy and idle for every frame the page asks for")
    args = parser.parse_args()
    NAMES = tuple(c.strip() for c in re.split(r",(?![^(]*\))", args.only))
    reason = bs.browser_unavailable()
    if reason:
        print(f"cannot run: {reason}", file=sys.stderr)
        return 2
    if args.vdlab:
        os.environ["PYTHONPATH"] = str(args.vdlab.resolve())
        bs.serve_like(args.vdlab)
    if args.lab_tracks_comms and bs.JUPYTER_CONFIG is not None:  # the websocket class alone
        bs.without_jupyter_config()
    from playwright.sync_api import sync_playwright

    setup = SETUP + (NO_AHEAD if args.no_ahead else "") + "".join(
        f"vdlab.explore.{'ahead' if item.startswith('AHEAD_') else 'engine'}."
        f"{item.split('=')[0]} = {item.split('=')[1]}\n"
        for item in args.set)
    cells = [setup + ("" if args.no_naive else NAIVE)] + [f"explore.{c if '(' in c else c + '()'}"
                                                             for c in NAMES]
    if not args.no_naive:
        cells += [f"naive({c.split('(')[0]!r})" for c in NAMES]
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          f"vdlab from {os.environ.get('PYTHONPATH') or 'the installed package'}")
    with tempfile.TemporaryDirectory(prefix="vdlab-bench-") as tmp, sync_playwright() as p:
        tmp = Path(tmp)
        nb_dir = tmp / "nb"
        nb_dir.mkdir()
        bs.write_notebook(nb_dir / "bench.ipynb", cells)
        browser = bs.launch_chromium(p)
        try:
            places = ["lab", "voila"] if args.where.strip() == "both" else args.where.split(",")
            for where in places:
                run = {"lab": in_lab, "voila": in_voila}[where.strip()]
                show({"lab": "JupyterLab", "voila": "Voila"}[where.strip()],
                     run(browser, nb_dir, tmp, args))
        finally:
            browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
