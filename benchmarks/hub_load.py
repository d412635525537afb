"""How many students does one machine hold? Simulated students on a real JupyterHub.

    .venv/bin/python benchmarks/hub_load.py                     # N = 1, 2, 4, 8
    .venv/bin/python benchmarks/hub_load.py --students 1,4,12 --browsers 1 --seconds 8

For each N, on the hub of deploy/jupyterhub/testing_config.py (dummy authentication, NOT
FOR PRODUCTION; deploy/jupyterhub/local_hub.py starts it and configurable-http-proxy):

1. N new students' servers are started at once through the hub's REST API: spawn time is
   from the request to the server being ready, per student.
2. Each gets the course through its nbgitpuller link and runs Session 1
   (notebooks/student/01_pendulum.ipynb), all at once. --browsers of them log in through
   the hub's login page in Chromium and run it there with JupyterLab's Run All; the
   others run it as kernel clients over the kernel's websocket
   (deploy/jupyterhub/student_client.py), as JupyterLab sends it.
3. Then all drag the notebook's pendulum explorer at once: the kernel clients send the
   page's live messages (a hand over the L slider, then L moved 30 times a second over 20
   steps and back, asking only for frames the kernel has not sent ahead, with at most two
   requests unanswered: vdlab/explore/_canvas.py); the browsers play pointer events at
   60 Hz (benchmarks/browser.py's stream_rate) and time key -> frame.

Reported per N: spawn time (median, max), memory per student (PSS of their server and its
kernels, after the drag), the kernels' CPU seconds for the session and per second of drag,
frames/s (kernel clients: frames drawn, answered or sent ahead; browsers: frames the page
drew) and key -> frame for the browsers, and the load average. The machine may be shared:
the numbers are pessimistic then, and the load average says so.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "deploy" / "jupyterhub"))
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))
import local_hub  # noqa: E402
from student_client import StudentClient  # noqa: E402

SESSION = "01_pendulum.ipynb"
GIT = ["git", "-c", "user.name=Instructor", "-c", "user.email=instructor@example.org",
       "-c", "init.defaultBranch=main"]


def make_course(repo: Path) -> str:
    repo.mkdir(parents=True)
    for notebook in (ROOT / "notebooks" / "student").glob("*.ipynb"):
        (repo / notebook.name).write_bytes(notebook.read_bytes())
    for args in (["init", "-q"], ["add", "."], ["commit", "-q", "-m", "course"]):
        subprocess.run([*GIT, *args], cwd=repo, check=True)
    return f"file://{repo}"


def tree(pid: int) -> list[psutil.Process]:
    top = psutil.Process(pid)
    return [top, *top.children(recursive=True)]


def pss_mib(pid: int) -> float:
    total = 0
    for p in tree(pid):
        try:
            total += p.memory_full_info().pss
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return total / 2**20


def kernel_cpu(pid: int) -> float:
    """CPU seconds used so far by a server's kernels (its child processes)."""
    total = 0.0
    for p in tree(pid)[1:]:
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


class Browser:
    """A student in Chromium: logs in through the hub's form, runs Session 1 with Run All."""

    def __init__(self, playwright, hub, name: str):
        import browser as bench
        import browser_support as bs
        self.bench, self.bs = bench, bs
        self.chromium = bs.launch_chromium(playwright)
        self.context = self.chromium.new_context(viewport={"width": 1400, "height": 1000})
        self.context.add_init_script(bench.INIT)
        self.page = self.context.new_page()
        self.hub, self.name = hub, name

    def login(self) -> None:
        page = self.page
        page.goto(f"{self.hub.url}/hub/login", timeout=120_000)
        page.fill("input[name=username]", self.name)
        page.fill("input[name=password]", self.hub.password)
        page.click("[type=submit]")
        page.wait_for_load_state("domcontentloaded")

    def run_session(self) -> None:
        hub_url, name = self.hub.url, self.name

        class Lab:  # what browser_support.Notebook asks of a JupyterLab
            def lab_url(self, path: str) -> str:
                return f"{hub_url}/user/{name}/lab/tree/{path}"

        self.notebook = self.bs.Notebook(self.page, Lab(), f"course/{SESSION}").open(300_000)
        self.notebook.run_all(600_000)
        errors = self.notebook.errors()
        if errors:
            raise RuntimeError(f"{name}: Session 1 failed in the browser:\n" + "\n".join(errors))

    def drag(self, seconds: float, presses: int) -> dict:
        root = self.bench.find_root(self.page, "Pendulum explorer")
        rate, kept = self.bench.stream_rate(self.page, root, seconds)
        keys = self.bench.key_presses(self.page, root, presses)
        return {"frames_per_s": rate, "kept": kept, "keys_ms": keys}

    def close(self) -> None:
        self.context.close()
        self.chromium.close()


def kernel_student(hub, name: str, token: str, course: str) -> dict:
    client = StudentClient(hub.url, name, token)
    client.pull(course, "main", "course")
    kernel = client.start_kernel()
    start = time.monotonic()
    kernel.run_notebook(client.notebook(f"course/{SESSION}"))
    return {"client": client, "kernel": kernel, "session_s": time.monotonic() - start}


def round_of(hub, n: int, n_browsers: int, course: str, seconds: float, presses: int,
             playwright, tag: str) -> dict:
    names = [f"{tag}{n:02d}s{i:02d}" for i in range(n)]
    tokens = {name: hub.add_student(name) for name in names}
    asked = {}
    for name in names:  # all at once, as at 9:00
        asked[name] = time.monotonic()
        hub.spawn(name)
    spawn = {}
    pending = set(names)
    while pending:
        for name in list(pending):
            server = hub.api("GET", f"/users/{name}").json()["servers"].get("", {})
            if server.get("ready"):
                spawn[name] = time.monotonic() - asked[name]
                pending.discard(name)
        if time.monotonic() - min(asked.values()) > 600:
            raise RuntimeError(f"servers not ready after 600 s: {sorted(pending)}")
        time.sleep(0.2)
    pids = {name: hub.server_pid(name) for name in names}
    cpu0 = {name: kernel_cpu(pids[name]) for name in names}

    browsers = [Browser(playwright, hub, name) for name in names[:n_browsers]]
    clients = names[n_browsers:]
    with concurrent.futures.ThreadPoolExecutor(max(len(clients), 1)) as pool:
        futures = {name: pool.submit(kernel_student, hub, name, tokens[name], course)
                   for name in clients}
        for b in browsers:  # Playwright's sync API: one thread (this one)
            StudentClient(hub.url, b.name, tokens[b.name]).pull(course, "main", "course")
            b.login()
            b.run_session()
        sessions = {name: f.result() for name, f in futures.items()}
    cpu1 = {name: kernel_cpu(pids[name]) for name in names}

    # the drag: every kernel client at once, the browsers meanwhile in this thread
    drag_s = seconds * 2 + presses * 0.6 if browsers else seconds
    results: dict[str, dict] = {}

    def drag(name: str) -> None:
        explorer = sessions[name]["kernel"].explorer()
        results[name] = explorer.drag("L", drag_s)

    threads = [threading.Thread(target=drag, args=(name,)) for name in clients]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    browser_results = {b.name: b.drag(seconds, presses) for b in browsers}
    for t in threads:
        t.join()
    elapsed = time.monotonic() - t0
    cpu2 = {name: kernel_cpu(pids[name]) for name in names}
    memory = {name: pss_mib(pids[name]) for name in names}
    load = os.getloadavg()[0]

    for b in browsers:
        b.close()
    for s in sessions.values():
        s["kernel"].close()
    for name in names:
        hub.api("DELETE", f"/users/{name}/server")
    for name in names:
        hub.wait_stopped(name, timeout=120)

    kernel_fps = [r["frames_per_s"] for r in results.values()]
    latencies = [x for r in results.values() for x in r["latencies"]]
    keys = [k for r in browser_results.values() for k in r["keys_ms"]]
    return {
        "n": n, "spawn": list(spawn.values()), "memory": list(memory.values()),
        "session_cpu": [cpu1[k] - cpu0[k] for k in names],
        # the kernel clients' kernels (each drags for all of `elapsed`)
        "drag_cpu": [(cpu2[k] - cpu1[k]) / elapsed for k in clients],
        "kept": [r["kept"] for r in results.values()],
        "session_s": [s["session_s"] for s in sessions.values()],
        "kernel_fps": kernel_fps, "latency_ms": [1000 * x for x in latencies],
        "browser_fps": [r["frames_per_s"] for r in browser_results.values()],
        "keys_ms": keys, "load": load,
    }


def med(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def p90(values: list[float]) -> float:
    if len(values) < 2:
        return values[0] if values else float("nan")
    return statistics.quantiles(values, n=10, method="inclusive")[-1]


HEADER = (f"{'N':>3s} {'spawn s':>9s} {'MiB/user':>9s} {'session':>8s} {'drag':>6s} "
          f"{'kernel f/s':>11s} {'req->frame':>11s} {'browser f/s':>11s} {'key->frame':>11s} "
          f"{'load':>5s}")
UNITS = (f"{'':3s} {'med/max':>9s} {'med/max':>9s} {'CPU-s':>8s} {'CPU':>6s} "
         f"{'med/min':>11s} {'med/p90 ms':>11s} {'med':>11s} {'med/p90 ms':>11s} {'':5s}")


def line(r: dict) -> str:
    return (f"{r['n']:3d} {med(r['spawn']):4.1f}/{max(r['spawn']):4.1f} "
            f"{med(r['memory']):4.0f}/{max(r['memory']):4.0f} {med(r['session_cpu']):8.1f} "
            f"{med(r['drag_cpu']):6.0%} "
            f"{med(r['kernel_fps']):5.1f}/{min(r['kernel_fps'], default=float('nan')):5.1f} "
            f"{med(r['latency_ms']):5.0f}/{p90(r['latency_ms']):5.0f} "
            f"{med(r['browser_fps']):11.1f} "
            f"{med(r['keys_ms']):5.0f}/{p90(r['keys_ms']):5.0f} {r['load']:5.1f}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", default="1,2,4,8", help="the values of N, e.g. 1,4,12")
    parser.add_argument("--browsers", type=int, default=1,
                        help="students per round in Chromium (the rest are kernel clients)")
    parser.add_argument("--seconds", type=float, default=6.0, help="drag time")
    parser.add_argument("--keys", type=int, default=6, help="timed key presses per browser")
    args = parser.parse_args()
    problem = local_hub.missing()
    if problem:
        print(problem, file=sys.stderr)
        return 2
    from playwright.sync_api import sync_playwright

    print(f"{os.cpu_count()} cores, {psutil.virtual_memory().total / 2**30:.1f} GiB; "
          f"uptime: {subprocess.run(['uptime'], capture_output=True, text=True).stdout.strip()}")
    with tempfile.TemporaryDirectory(prefix="vdlab-hub-load-") as tmp, sync_playwright() as p, \
            local_hub.LocalHub(workdir=Path(tmp) / "hub", extra_env={
                "VDLAB_HUB_SPAWNER_ARGS": "--LabApp.expose_app_in_browser=True"}) as hub:
        course = make_course(Path(tmp) / "course")
        print(HEADER)
        print(UNITS, flush=True)
        below = {"kernel clients": None, "browsers": None}
        for i, n in enumerate(int(x) for x in args.students.split(",")):
            r = round_of(hub, n, min(args.browsers, n), course, args.seconds, args.keys, p,
                         tag=f"r{i}")
            print(line(r), flush=True)
            for kind, fps in (("kernel clients", r["kernel_fps"]), ("browsers", r["browser_fps"])):
                # the hand moves 30 times a second: 29.9 is keeping up, 29.4 is not
                if below[kind] is None and fps and round(med(fps)) < 30:
                    below[kind] = n
        for kind, n in below.items():
            print(f"{kind}: median frames/s below 30 first at N = {n}" if n else
                  f"{kind}: median frames/s 30 or more for every N measured")
        print(f"uptime: {subprocess.run(['uptime'], capture_output=True, text=True).stdout}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
