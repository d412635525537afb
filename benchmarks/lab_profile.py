"""Where does JupyterLab's page spend a drag? A Chrome CPU profile of one explorer (run by hand).

    .venv/bin/python benchmarks/lab_profile.py tyre          # or pendulum, quarter_car
    .venv/bin/python benchmarks/lab_profile.py tyre --trace  # what the page restyles, and why
    .venv/bin/python benchmarks/lab_profile.py tyre --trace --lab-tracks-comms

Opens a private JupyterLab with one explorer, runs benchmarks/browser.py's drag
(3 s back and forth) under Chrome's sampling profiler (CDP Profiler, 200 us),
and prints the busiest functions, by self time and including what they call.
"(program)" is the browser's native work (style, layout, paint); "(idle)" is
time the page had to spare.

--trace records Chrome's timeline instead, over three "cold" drags (browser.py's:
values no frame exists for yet, so the page asks the kernel for each one), and
prints the page's main-thread work by kind (script, style, layout, paint) and the
elements whose style or layout was invalidated, with the script that did it. That
is how JupyterLab's status bar and toolbar were found redrawing for every frame the
page asked for (jupyter-config/labconfig/page_config.json now stops that;
--lab-tracks-comms starts JupyterLab without it).
"""

from __future__ import annotations

import collections
import json
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests"))
import browser as bench  # noqa: E402
import browser_support as bs  # noqa: E402


def top(profile: dict, n: int = 25) -> None:
    nodes = {node["id"]: node for node in profile["nodes"]}
    parent = {child: node["id"] for node in profile["nodes"] for child in node.get("children", ())}

    def name(node_id: int) -> str:
        frame = nodes[node_id]["callFrame"]
        return f"{frame['functionName'] or '(anonymous)'} {frame['url'].split('/')[-1][:30]}"

    own, total = collections.Counter(), collections.Counter()
    for sample, dt in zip(profile["samples"], profile["timeDeltas"], strict=True):
        own[name(sample)] += dt
        seen, node = set(), sample
        while node is not None:  # every function on the stack, once
            if name(node) not in seen:
                seen.add(name(node))
                total[name(node)] += dt
            node = parent.get(node)
    for title, counts in (("self time", own), ("including callees", total)):
        print(f"--- {title} (ms)")
        for what, us in counts.most_common(n):
            print(f"{us / 1000:9.1f}  {what}")


TRACE_CATEGORIES = ["devtools.timeline", "disabled-by-default-devtools.timeline",
                    "disabled-by-default-devtools.timeline.invalidationTracking"]


def timeline(trace: dict, n: int = 20) -> None:
    """The renderer's main thread: time per kind of work, and what invalidated style/layout."""
    events = trace["traceEvents"]
    main = {(e["pid"], e["tid"]) for e in events
            if e.get("name") == "thread_name" and e["args"].get("name") == "CrRendererMain"}
    spent, count, why = collections.Counter(), collections.Counter(), collections.Counter()
    for e in events:
        if (e["pid"], e["tid"]) not in main:
            continue
        if e.get("ph") == "X":
            spent[e["name"]] += e.get("dur", 0)
            count[e["name"]] += 1
        if e["name"].endswith("InvalidationTracking"):
            data = e.get("args", {}).get("data", {})
            stack = data.get("stackTrace") or [{}]
            script = (f"{stack[0].get('functionName', '')} "
                      f"{stack[0].get('url', '').split('/')[-1][:30]}").strip()
            why[(data.get("reason", ""), data.get("nodeName", ""), script)] += 1
    print("--- main thread (ms, events)")
    for what, us in spent.most_common(n):
        print(f"{us / 1000:9.1f} {count[what]:6d}  {what}")
    print("--- style and layout invalidated (count: reason, element, script)")
    for (reason, node, script), times in why.most_common(n):
        print(f"{times:6d}  {reason}: {node[:60]}  {script}")


def main() -> int:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    name = args[0] if args else "tyre"
    trace = "--trace" in sys.argv
    if "--lab-tracks-comms" in sys.argv:
        bs.without_jupyter_config()
    reason = bs.browser_unavailable()
    if reason:
        print(f"cannot run: {reason}", file=sys.stderr)
        return 2
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="vdlab-profile-") as tmp, sync_playwright() as p:
        tmp = Path(tmp)
        (tmp / "nb").mkdir()
        bs.write_notebook(tmp / "nb" / "bench.ipynb", [bench.SETUP, f"explore.{name}()"])
        browser = bs.launch_chromium(p)
        try:
            with bs.JupyterLab(tmp / "nb", tmp / "lab") as lab:
                context = browser.new_context(viewport={"width": 1400, "height": 1000})
                context.add_init_script(bench.INIT)
                page = context.new_page()
                nb = bs.Notebook(page, lab, "bench.ipynb").open()
                nb.run_all()
                root = bench.find_root(page, bench.TITLES[name])
                if trace:
                    bench.stream_rate(page, root, 1.0)  # the first drag, not traced
                    browser.start_tracing(page=page, categories=TRACE_CATEGORIES)
                    rates = [bench.cold_rate(page, root)[0] for _ in range(3)]
                    data = json.loads(browser.stop_tracing())
                    print(f"{name}: cold drags at {', '.join(f'{r:.1f}' for r in rates)} "
                          "frames/s (slower than untraced)")
                    timeline(data)
                    context.close()
                    return 0
                cdp = context.new_cdp_session(page)
                cdp.send("Profiler.enable")
                cdp.send("Profiler.setSamplingInterval", {"interval": 200})
                cdp.send("Profiler.start")
                rate, moves, kept = bench.drag_rate(page, root, 3.0)
                profile = cdp.send("Profiler.stop")["profile"]
                print(f"{name}: {rate:.1f} frames/s, {moves:.0f} mouse moves/s, {kept:.0%} kept")
                top(profile)
                context.close()
        finally:
            browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
