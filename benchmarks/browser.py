"""How fast does an explorer answer a key press, seen in a real browser? (run by hand)

    .venv/bin/python benchmarks/browser.py            # 12 moves per case
    .venv/bin/python benchmarks/browser.py --moves 20

A private JupyterLab (as in tests/test_browser.py) opens a generated notebook that
shows the three explorers, vdlab.explore.pendulum(), .quarter_car() and .tyre(), and a
naive version of each: ``ipywidgets.interact`` over a function that solves the same
model with vdlab.ode45 and plots three panels with plt.subplots (%matplotlib inline).

One move: focus the first slider's handle, press ArrowRight (Playwright, a real key
event), and time in the page, with performance.now(), from the keydown to the first
animation frame whose pixels differ: for an explorer the ipympl canvas (a hash of its
getImageData, checked every requestAnimationFrame), for the naive version the output
image (a new <img>, loaded). Between moves the page waits until the kernel is idle and
the picture has been still for 300 ms, so every move is timed alone. The first two
moves of each case are a warm-up and not counted.

Prints explorer, median and p90 [ms], and the naive median; target: explorer median
<= 150 ms. Needs /usr/bin/chromium and playwright (no browser is downloaded).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import browser_support as bs  # noqa: E402

TARGET_MS = 150.0
WARMUP = 2

SETUP = """\
import vdlab
%matplotlib inline
import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
from vdlab import ode45


def slider(description, value, lo, hi, step):  # as the explorer's slider for it
    return widgets.FloatSlider(value=value, min=lo, max=hi, step=step,
                               description=description, continuous_update=True,
                               style={"description_width": "110px"})
"""
# (Importing vdlab may switch pyplot to ipympl; %matplotlib inline after it keeps the
# naive figures inline, as a student's notebook intends.)

NAIVE = {
    "pendulum": '''\
def naive_pendulum(L=3.0, b=1.0, m=1.0, theta0=30.0, g=9.81):
    t, Z = ode45(lambda t, z: vdlab.pendulum_eom(t, z, g, L, b, m), np.linspace(0, 10, 501),
                 [np.radians(theta0), 0.0])
    x, y = vdlab.pendulum_xy(Z[:, 0], L)
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(9.6, 2.9), dpi=72)
    a1.plot(t, np.degrees(Z[:, 0]), "C0"); a1.set(xlabel="t (s)", ylabel="θ (deg)")
    a2.plot(t, np.degrees(Z[:, 1]), "C1"); a2.set(xlabel="t (s)", ylabel="dθ/dt (deg/s)")
    a3.plot(x, y, "C2"); a3.plot([0, x[0]], [0, y[0]], "k"); a3.plot(x[:1], y[:1], "oC3")
    a3.set(xlabel="x (m)", ylabel="y (m)", aspect="equal")
    for a in (a1, a2, a3):
        a.grid(True)
    plt.show()

widgets.interact(naive_pendulum,
                 L=slider("L (m)", 3.0, 0.1, 5.0, 0.05),
                 b=slider("b (N·m·s/rad)", 1.0, 0.0, 20.0, 0.1),
                 m=slider("m (kg)", 1.0, 0.1, 5.0, 0.1),
                 theta0=slider("θ₀ (deg)", 30.0, -175.0, 175.0, 1.0),
                 g=slider("g (m/s²)", 9.81, 1.0, 25.0, 0.01));
''',
    "quarter_car": '''\
def naive_quarter_car(K=22000.0, c=2800.0, ms=400.0, mu=40.0, kt=190000.0, height=0.15):
    road = vdlab.step_road(height=height)
    def rhs(t, z):
        return vdlab.quarter_2mass_eom(t, z, 9.81, mu, ms, K, kt, c, road=road)
    t, Z = ode45(rhs, np.linspace(0, 10, 801), [0.0] * 4, breakpoints=road.breakpoints)
    acc = vdlab.body_acceleration(t, Z, rhs)
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(9.6, 3.0), dpi=72)
    a1.plot(t, Z[:, 0], "C0", label="body"); a1.plot(t, Z[:, 2], "C1", label="wheel")
    a1.plot(t, road(t)[0], "k:", label="road"); a1.legend(fontsize=8)
    a1.set(xlabel="t (s)", ylabel="displacement (m)")
    a2.plot(t, acc, "C2"); a2.set(xlabel="t (s)", ylabel="body accel. (m/s²)")
    a3.plot(t, 1000 * (Z[:, 0] - Z[:, 2]), "C4"); a3.set(xlabel="t (s)", ylabel="travel (mm)")
    for a in (a1, a2, a3):
        a.grid(True)
    plt.show()

widgets.interact(naive_quarter_car,
                 K=slider("K (N/m)", 22000.0, 2000.0, 80000.0, 500.0),
                 c=slider("c (N·s/m)", 2800.0, 0.0, 10000.0, 50.0),
                 ms=slider("ms (kg)", 400.0, 100.0, 1000.0, 10.0),
                 mu=slider("mu (kg)", 40.0, 10.0, 150.0, 1.0),
                 kt=slider("kt (N/m)", 190000.0, 50000.0, 500000.0, 5000.0),
                 height=slider("road height (m)", 0.15, -0.3, 0.3, 0.01));
''',
    "tyre": '''\
def naive_tyre(T=-300.0, V0=100.0, B=0.18, C=1.5, D=3000.0, m=300.0, J=1.0, R=0.3):
    v0 = V0 / 3.6
    stop = vdlab.event(lambda t, z: z[1], terminal=True, direction=-1)
    t, Z = ode45(lambda t, z: vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T),
                 np.linspace(0, 10, 401), [0.0, v0, v0 / R], events=stop if T < 0 else None)
    sx = vdlab.slip_ratio(Z[:, 1], Z[:, 2], R)
    fx = vdlab.magic_formula(sx, B, C, D) / 1000
    s = np.linspace(-3, 3, 241)
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(9.6, 3.0), dpi=72)
    a1.plot(t, Z[:, 1], "C0", label="Vx"); a1.plot(t, Z[:, 2] * R, "C1--", label="ωR")
    a1.legend(fontsize=8); a1.set(xlabel="t (s)", ylabel="speed (m/s)")
    a2.plot(t, fx, "C3", label="fx (kN)"); a2.plot(t, np.clip(sx, -50, 50), "C2", label="slip sx")
    a2.legend(fontsize=8); a2.set(xlabel="t (s)", ylabel="slip (-), fx (kN)")
    a3.plot(s, vdlab.magic_formula(s, B, C, D) / 1000, "C0")
    a3.plot([np.clip(sx[-1], -3, 3)], [fx[-1]], "oC3")
    a3.set(xlabel="slip ratio sx (-)", ylabel="fx (kN)")
    for a in (a1, a2, a3):
        a.grid(True)
    plt.show()

widgets.interact(naive_tyre,
                 T=slider("T (N·m)", -300.0, -1500.0, 1500.0, 10.0),
                 V0=slider("V0 (km/h)", 100.0, 0.0, 200.0, 1.0),
                 B=slider("B (-)", 0.18, 0.01, 20.0, 0.01),
                 C=slider("C (-)", 1.5, 0.5, 2.5, 0.01),
                 D=slider("D (N)", 3000.0, 0.0, 6000.0, 50.0),
                 m=widgets.fixed(300.0), J=widgets.fixed(1.0), R=widgets.fixed(0.3));
''',
}
NAMES = list(NAIVE)

# The output area of cell k (0-based) of the notebook.
_JS_OUTPUT = """(k) => {
  const cells = window.jupyterapp.shell.currentWidget.content.widgets;
  return cells[k].node.querySelector('.jp-OutputArea');
}"""

# Arm a watcher on cell k: t0 at the slider handle's keydown, t1 at the first animation
# frame whose picture differs. kind 'canvas': ipympl canvas pixels; 'img': output image.
_JS_ARM = """({k, kind, timeoutMs}) => {
  const area = (OUTPUT)(k);
  const handle = area.querySelector('.noUi-handle');
  const hash = HASH;
  const picture = () => {
    if (kind === 'canvas') {
      const c = area.querySelector('.jupyter-matplotlib-canvas-div canvas');
      return c && c.width > 0 ? String(hash(c)) : null;
    }
    const img = area.querySelector('.widget-output img, .jp-OutputArea-output img');
    return img && img.complete && img.naturalWidth > 0 ? img.src : null;
  };
  const before = picture();
  const w = {before, t0: null, t1: null, error: null};
  w.done = new Promise((resolve) => {
    const onKey = (e) => { if (w.t0 === null) w.t0 = performance.now(); };
    handle.addEventListener('keydown', onKey, {capture: true, once: true});
    const start = performance.now();
    const frame = () => {
      const now = performance.now();
      if (w.t0 !== null) {
        const p = picture();
        if (p !== null && p !== before) { w.t1 = now; resolve(); return; }
      }
      if (now - start > timeoutMs) { w.error = 'no new picture within ' + timeoutMs + ' ms';
                                     resolve(); return; }
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  });
  window.__vdWatch = w;
  handle.focus();
  return before !== null;
}""".replace("OUTPUT", _JS_OUTPUT).replace("HASH", bs.JS_CANVAS_HASH)

_JS_DRAWN = """({k, kind}) => {
  const area = (OUTPUT)(k);
  if (!area) return false;
  if (kind === 'canvas') {
    const c = area.querySelector('.jupyter-matplotlib-canvas-div canvas');
    return !!c && c.width > 0 && c.height > 0;
  }
  const img = area.querySelector('img');
  return !!img && img.complete && img.naturalWidth > 0;
}""".replace("OUTPUT", _JS_OUTPUT)

_JS_RESULT = """async () => { const w = window.__vdWatch; await w.done;
  return {t0: w.t0, t1: w.t1, error: w.error}; }"""

# Still: kernel idle and the picture unchanged for `ms` milliseconds.
_JS_STILL = """async ({k, kind, ms}) => {
  const area = (OUTPUT)(k);
  const hash = HASH;
  const picture = () => {
    if (kind === 'canvas') {
      const c = area.querySelector('.jupyter-matplotlib-canvas-div canvas');
      return c && c.width > 0 ? String(hash(c)) : null;
    }
    const img = area.querySelector('img');
    return img ? img.src + img.complete : null;
  };
  const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  let last = picture(), since = performance.now();
  const t_end = performance.now() + 20000;
  while (performance.now() < t_end) {
    await new Promise(r => setTimeout(r, 50));
    const p = picture();
    if (p !== last || kernel.status !== 'idle') { last = p; since = performance.now(); }
    else if (performance.now() - since >= ms) return true;
  }
  return false;
}""".replace("OUTPUT", _JS_OUTPUT).replace("HASH", bs.JS_CANVAS_HASH)


def measure(page, k: int, kind: str, moves: int) -> list[float]:
    """Latencies [ms] of `moves` ArrowRight presses on the first slider of cell k."""
    page.evaluate("(k) => window.jupyterapp.shell.currentWidget.content.widgets[k]"
                  ".node.scrollIntoView({block: 'center'})", k)
    try:
        page.wait_for_function(_JS_DRAWN, arg={"k": k, "kind": kind}, timeout=20_000,
                               polling=200)
    except Exception:
        size = page.evaluate("(k) => { const c = (OUTPUT)(k).querySelector('canvas'); "
                             "return c ? c.width + 'x' + c.height : 'none'; }"
                             .replace("OUTPUT", _JS_OUTPUT), k)
        raise RuntimeError(f"cell {k + 1}: figure never drawn (canvas {size})") from None
    out = []
    for i in range(moves + WARMUP):
        if not page.evaluate(_JS_STILL, {"k": k, "kind": kind, "ms": 300}):
            raise RuntimeError(f"cell {k + 1}: the picture never settled")
        if not page.evaluate(_JS_ARM, {"k": k, "kind": kind, "timeoutMs": 10_000}):
            raise RuntimeError(f"cell {k + 1}: no {kind} picture on the page (figure not drawn)")
        page.keyboard.press("ArrowRight")
        r = page.evaluate(_JS_RESULT)
        if r["error"]:
            raise RuntimeError(f"cell {k + 1}, move {i + 1}: {r['error']}")
        if i >= WARMUP:
            out.append(r["t1"] - r["t0"])
    return out


def p90(values: list[float]) -> float:
    return statistics.quantiles(values, n=10, method="inclusive")[-1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=12, help="timed moves per case (>= 10)")
    parser.add_argument("--no-naive", action="store_true", help="time the explorers only")
    args = parser.parse_args()
    reason = bs.browser_unavailable()
    if reason:
        print(f"cannot run: {reason}", file=sys.stderr)
        return 2
    from playwright.sync_api import sync_playwright

    cells = [SETUP] + [f"vdlab.explore.{n}()" for n in NAMES]
    if not args.no_naive:
        cells += [NAIVE[n] for n in NAMES]
    results: dict[str, dict[str, list[float] | str]] = {n: {} for n in NAMES}
    with tempfile.TemporaryDirectory(prefix="vdlab-bench-") as tmp:
        nb_dir = Path(tmp) / "nb"
        nb_dir.mkdir()
        bs.write_notebook(nb_dir / "bench.ipynb", cells)
        with bs.JupyterLab(nb_dir, Path(tmp) / "lab") as lab, sync_playwright() as p:
            browser = bs.launch_chromium(p)
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            nb = bs.Notebook(page, lab, "bench.ipynb").open()
            started = time.perf_counter()
            nb.run_all()
            errors = nb.errors()
            if errors:
                print("the benchmark notebook failed:\n" + "\n".join(errors), file=sys.stderr)
                return 1
            print(f"notebook ran in {time.perf_counter() - started:.1f} s; "
                  f"{args.moves} timed moves per case (+{WARMUP} warm-up)\n")
            for i, name in enumerate(NAMES):
                try:
                    results[name]["live"] = measure(page, 1 + i, "canvas", args.moves)
                except RuntimeError as problem:
                    results[name]["live"] = str(problem)
                if not args.no_naive:
                    try:
                        results[name]["naive"] = measure(page, 1 + len(NAMES) + i, "img",
                                                         args.moves)
                    except RuntimeError as problem:
                        results[name]["naive"] = str(problem)
            browser.close()

    print(f"{'explorer':12s} {'median ms':>10s} {'p90 ms':>8s} {'naive median ms':>16s} "
          f"{'naive p90 ms':>13s}")
    worst = 0.0
    for name in NAMES:
        live, naive = results[name].get("live"), results[name].get("naive")
        row = f"{name:12s} "
        if isinstance(live, list):
            row += f"{statistics.median(live):10.0f} {p90(live):8.0f} "
            worst = max(worst, statistics.median(live))
        else:
            row += f"{'FAILED':>10s} {'':8s} "
            worst = float("inf")
        if isinstance(naive, list):
            row += f"{statistics.median(naive):16.0f} {p90(naive):13.0f}"
        elif naive is not None:
            row += f"{'FAILED':>16s}"
        print(row)
    for name in NAMES:
        for kind in ("live", "naive"):
            if isinstance(results[name].get(kind), str):
                print(f"  {name} {kind}: {results[name][kind]}")
    verdict = "meets" if worst <= TARGET_MS else "MISSES"
    print(f"\nslowest explorer median {worst:.0f} ms: {verdict} the target of "
          f"<= {TARGET_MS:.0f} ms (key press -> new pixels on screen)")
    return 0 if worst <= TARGET_MS else 1


if __name__ == "__main__":
    sys.exit(main())
