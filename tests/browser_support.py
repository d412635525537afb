"""Drive a real JupyterLab in a real (headless) Chromium: shared by the browser tests
(tests/test_browser.py) and the latency benchmark (benchmarks/browser.py).

* ``JupyterLab``: a private JupyterLab server on a free port with a random token and
  throw-away config/data/runtime/IPython directories, serving a directory you give it.
  It is stopped by its own PID (never by name).
* ``launch_chromium``: Debian's /usr/bin/chromium through Playwright (no downloaded
  browser, no network chatter).
* ``Notebook``: one notebook open in a page: run all cells through JupyterLab's own
  ``notebook:run-all-cells`` command, wait for the kernel, read errors, screenshot.

JupyterLab is started with ``--LabApp.expose_app_in_browser=True`` so the page has
``window.jupyterapp`` (the JupyterLab application object: commands, shell, kernels).
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# What `make present` shows (Voila) and the browser tests drive: the explorers alone.
LECTURE = ROOT / "notebooks" / "lecture" / "explorers.ipynb"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

# JupyterLab user settings for the private server: no news/update requests to the
# internet, no extension manager (it asks PyPI), every cell attached to the DOM
# (the default 'contentVisibility' windowing skips painting cells off screen).
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification": {"fetchNews": "false",
                                                     "checkForUpdates": False},
    "@jupyterlab/extensionmanager-extension/plugin": {"enabled": False},
    "@jupyterlab/notebook-extension/tracker": {"windowingMode": "none"},
}


def browser_unavailable() -> str | None:
    """Why the browser tests cannot run here, or None if they can."""
    if not CHROMIUM.exists():
        return f"{CHROMIUM} is missing (Debian: apt-get install chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError as problem:
        return f"Python playwright is missing ({problem}); pip install -e '.[test]'"
    return None


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# The Jupyter settings that `make lab` and `make present` start with (jupyter-config/README.md):
# the kernel's websocket without Nagle's delay (vdlab/server.py), and JupyterLab's kernel
# indicator left alone by widget messages. An older checkout with no jupyter-config/
# (benchmarks/browser.py --vdlab) sets JUPYTER_CONFIG = None and names its websocket class
# in NO_DELAY, given on the command line as its Makefile did.
JUPYTER_CONFIG: Path | None = ROOT / "jupyter-config"
NO_DELAY: str | None = None


def _config_env(env: dict) -> dict:
    if JUPYTER_CONFIG is not None:
        env["JUPYTER_CONFIG_PATH"] = str(JUPYTER_CONFIG)
    else:
        env.pop("JUPYTER_CONFIG_PATH", None)
    return env


def _no_delay(app: str) -> list[str]:
    return [f"--{app}.kernel_websocket_connection_class={NO_DELAY}"] if NO_DELAY else []


def without_jupyter_config() -> None:
    """Start the servers as before jupyter-config/: the no-delay websocket on the command
    line, and JupyterLab's kernel indicator following widget messages too."""
    global JUPYTER_CONFIG, NO_DELAY
    JUPYTER_CONFIG, NO_DELAY = None, "vdlab.server.NoDelayConnection"


def serve_like(checkout: Path) -> None:
    """Start the servers as another vdlab checkout's Makefile does (its jupyter-config/,
    or the command-line option of a checkout from before it, or Jupyter's own websocket
    from before vdlab.server)."""
    global JUPYTER_CONFIG, NO_DELAY
    if (checkout / "jupyter-config").is_dir():
        JUPYTER_CONFIG, NO_DELAY = (checkout / "jupyter-config").resolve(), None
    elif (checkout / "vdlab" / "server.py").exists():
        without_jupyter_config()
    else:
        JUPYTER_CONFIG, NO_DELAY = None, ("jupyter_server.services.kernels.connection."
                                          "channels.ZMQChannelsWebsocketConnection")


class JupyterLab:
    """A private JupyterLab server; use as a context manager or call start()/stop()."""

    def __init__(self, notebook_dir: Path, workdir: Path | None = None):
        self.notebook_dir = Path(notebook_dir)
        self._own_workdir = workdir is None
        self.workdir = Path(workdir or tempfile.mkdtemp(prefix="vdlab-lab-"))
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.port = free_port()
        self.token = secrets.token_hex(16)
        self.base = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None
        self.log_path = self.workdir / "jupyterlab.log"

    # -- environment -------------------------------------------------------------
    def _env(self) -> dict:
        dirs = {name: self.workdir / name for name in ("config", "data", "runtime", "ipython")}
        for d in dirs.values():
            d.mkdir(parents=True, exist_ok=True)
        settings = dirs["config"] / "lab" / "user-settings"
        for plugin, values in LAB_SETTINGS.items():
            path = settings / f"{plugin}.jupyterlab-settings"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(values), encoding="utf-8")
        env = dict(os.environ)
        env.update(
            JUPYTER_CONFIG_DIR=str(dirs["config"]),
            # Only the user data dir moves: the venv's share/jupyter (labextensions of
            # anywidget and jupyterlab_widgets, the python3 kernelspec) stays on the path.
            JUPYTER_DATA_DIR=str(dirs["data"]),
            JUPYTER_RUNTIME_DIR=str(dirs["runtime"]),
            IPYTHONDIR=str(dirs["ipython"]),
            PYDEVD_DISABLE_FILE_VALIDATION="1",
        )
        # The notebooks choose their backend themselves (%matplotlib inline):
        # `make test` exports MPLBACKEND=Agg for the unit tests, a student has none.
        env.pop("MPLBACKEND", None)
        return _config_env(env)

    # -- lifecycle ---------------------------------------------------------------
    def start(self, timeout: float = 90.0) -> JupyterLab:
        cmd = [
            sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip=127.0.0.1",
            f"--port={self.port}", "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}", f"--notebook-dir={self.notebook_dir}",
            "--LabApp.expose_app_in_browser=True",
            # no PyPI look-ups from the extension manager (the machine may be offline)
            "--LabApp.extension_manager=readonly",
            *_no_delay("ServerApp"),
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:  # containers and CI run as root
            cmd.append("--allow-root")
        log = open(self.log_path, "wb")  # noqa: SIM115 (closed in stop)
        self._log = log
        self.proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, env=self._env(),
                                     cwd=str(self.notebook_dir))
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"JupyterLab exited with {self.proc.returncode}:\n"
                                   + self.log_tail())
            try:
                self.api("GET", "/api/status", timeout=2)
                break
            except (OSError, urllib.error.URLError):
                if time.monotonic() > deadline:
                    self.stop()
                    raise RuntimeError(f"JupyterLab did not answer /api/status within "
                                       f"{timeout:.0f} s:\n" + self.log_tail()) from None
                time.sleep(0.25)
        return self

    def stop(self, timeout: float = 15.0) -> None:
        if self.proc is not None and self.proc.poll() is None:
            with contextlib.suppress(Exception):
                self.shutdown_kernels()
        _stop_process(self, timeout)  # SIGTERM first: jupyter_server shuts down cleanly
        if self._own_workdir:
            shutil.rmtree(self.workdir, ignore_errors=True)

    def __enter__(self) -> JupyterLab:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- REST --------------------------------------------------------------------
    def api(self, method: str, path: str, timeout: float = 10.0):
        request = urllib.request.Request(self.base + path, method=method,
                                         headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(request, timeout=timeout) as response:
            body = response.read()
        return json.loads(body) if body else None

    def shutdown_kernels(self) -> None:
        """Shut down every kernel (and its session) through the REST API."""
        for session in self.api("GET", "/api/sessions") or []:
            with contextlib.suppress(urllib.error.URLError):
                self.api("DELETE", f"/api/sessions/{session['id']}", timeout=20)
        for kernel in self.api("GET", "/api/kernels") or []:
            with contextlib.suppress(urllib.error.URLError):
                self.api("DELETE", f"/api/kernels/{kernel['id']}", timeout=20)

    def lab_url(self, path: str) -> str:
        # ?reset: start from an empty workspace, so earlier tabs are not restored.
        return f"{self.base}/lab/tree/{path}?reset&token={self.token}"

    def log_tail(self, n: int = 40) -> str:
        try:
            lines = self.log_path.read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            return "(no log)"
        return "\n".join(lines[-n:])


class Voila:
    """A private Voila server on one notebook (as `make present` runs it), stopped by PID."""

    def __init__(self, notebook: Path, workdir: Path | None = None):
        self.notebook = Path(notebook)
        self.workdir = Path(workdir or tempfile.mkdtemp(prefix="vdlab-voila-"))
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}/"
        self.proc: subprocess.Popen | None = None

    def start(self, timeout: float = 60.0) -> Voila:
        dirs = {n: self.workdir / n for n in ("config", "data", "runtime", "ipython")}
        for d in dirs.values():
            d.mkdir(parents=True, exist_ok=True)
        env = dict(os.environ, JUPYTER_CONFIG_DIR=str(dirs["config"]),
                   JUPYTER_DATA_DIR=str(dirs["data"]), JUPYTER_RUNTIME_DIR=str(dirs["runtime"]),
                   IPYTHONDIR=str(dirs["ipython"]))
        env.pop("MPLBACKEND", None)
        cmd = [sys.executable, "-m", "voila", str(self.notebook), "--Voila.ip=127.0.0.1",
               f"--port={self.port}", "--no-browser", *_no_delay("Voila")]
        self._log = open(self.workdir / "voila.log", "wb")  # noqa: SIM115 (closed in stop)
        self.proc = subprocess.Popen(cmd, stdout=self._log, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, env=_config_env(env),
                                     cwd=str(ROOT))
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"Voila exited with {self.proc.returncode}: "
                                   + self.log_tail())
            try:  # the port accepts connections (a GET of "/" would start a kernel)
                with socket.create_connection(("127.0.0.1", self.port), timeout=2):
                    return self
            except OSError:
                if time.monotonic() > deadline:
                    self.stop()
                    raise RuntimeError(f"Voila did not start within {timeout:.0f} s") from None
                time.sleep(0.25)

    def stop(self, timeout: float = 15.0) -> None:
        _stop_process(self, timeout)

    def log_tail(self, n: int = 2000) -> str:
        return (self.workdir / "voila.log").read_text(errors="replace")[-n:]

    def __enter__(self) -> Voila:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


def _stop_process(server, timeout: float) -> None:
    """Stop a server we started, by its PID (never by name), then close its log."""
    if server.proc is not None and server.proc.poll() is None:
        server.proc.terminate()
        try:
            server.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            server.proc.kill()
            server.proc.wait(timeout=timeout)
    if getattr(server, "_log", None):
        server._log.close()
        server._log = None


def launch_chromium(playwright):
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS,
                                      headless=True)


@contextlib.contextmanager
def chromium():
    """Playwright's headless /usr/bin/chromium, closed afterwards."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = launch_chromium(playwright)
        try:
            yield browser
        finally:
            browser.close()


@contextlib.contextmanager
def page_recording_errors(browser, **options):
    """A new page in ``browser`` that keeps its uncaught script errors in ``page.errors``
    (a list of strings), closed afterwards."""
    page = browser.new_page(**options)
    page.errors = []
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    try:
        yield page
    finally:
        page.close()


@contextlib.contextmanager
def chromium_or_skip(reason: str | None):
    """The shared browser of a test module, or a skip that names ``reason`` (why the tests
    cannot run here) when there is one."""
    import pytest

    if reason:
        pytest.skip(f"browser tests skipped: {reason}")
    with chromium() as browser:
        yield browser


# The lecture page is ready: a live canvas per registered explorer, each with a frame drawn.
_JS_LECTURE_DRAWN = """(n) => {
  const c = document.querySelectorAll('canvas.vdlab-live-canvas');
  return c.length >= n && [...c].every(x => +x.dataset.frames > 0);
}"""


def open_lecture(page, url: str, timeout_ms: int = 120_000) -> None:
    """Load the Voila lecture page and wait until every registered explorer
    (vdlab.explore.EXPLORERS) has drawn its first frame."""
    from vdlab import explore

    page.goto(url, timeout=timeout_ms)
    page.wait_for_function(_JS_LECTURE_DRAWN, arg=len(explore.EXPLORERS), timeout=timeout_ms)


def lecture_sliders() -> int:
    """How many sliders the lecture page shows: every registered explorer's."""
    from vdlab import explore

    return sum(len(model.sliders) for model in explore.MODELS.values())


def copy_notebooks(dest: Path) -> Path:
    """A throw-away copy of notebooks/ (solutions and student), without checkpoints."""
    target = Path(dest) / "notebooks"
    shutil.copytree(ROOT / "notebooks", target,
                    ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    return target


def write_notebook(path: Path, sources: list[str]) -> Path:
    """A minimal notebook with the given code cells (python3 kernel)."""
    cells = [{"cell_type": "code", "execution_count": None, "id": f"cell{i}",
              "metadata": {}, "outputs": [], "source": src} for i, src in enumerate(sources)]
    nb = {"cells": cells, "nbformat": 4, "nbformat_minor": 5,
          "metadata": {"kernelspec": {"display_name": "Python 3 (ipykernel)",
                                      "language": "python", "name": "python3"},
                       "language_info": {"name": "python"}}}
    path.write_text(json.dumps(nb, indent=1), encoding="utf-8")
    return path


# ------------------------------------------------------------------------------ in the page
# The current notebook panel and its kernel, from JupyterLab's own objects.
_JS_PANEL = "() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;" \
            " return w && w.content && w.sessionContext ? w : null; }"

_JS_READY = """() => {
  const w = (PANEL)();
  if (!w || !w.context.isReady || !w.sessionContext.isReady) return false;
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  return !!k && k.status === 'idle' && k.connectionStatus === 'connected';
}""".replace("PANEL", _JS_PANEL)

_JS_RUN_ALL = """async (ms) => {
  const w = (PANEL)();
  const timer = new Promise((_, reject) =>
      setTimeout(() => reject(new Error('Run All Cells did not finish within ' + ms + ' ms')), ms));
  return await Promise.race([
      window.jupyterapp.commands.execute('notebook:run-all-cells'), timer]);
}""".replace("PANEL", _JS_PANEL)

# Open a notebook in the JupyterLab already loaded in the page, as File > Open does.
_JS_OPEN_IN_APP = """async (path) => {
  const app = window.jupyterapp;
  const w = await app.commands.execute('docmanager:open', {path, factory: 'Notebook'});
  app.shell.activateById(w.id);
  await w.context.ready;
  await w.sessionContext.ready;
  return true;
}"""

# Close every document and dialog (nothing is saved): the page is ready for the next one.
JS_CLOSE_ALL = """() => {
  for (const w of [...window.jupyterapp.shell.widgets('main')]) {
    if (w.context) w.context.model.dirty = false;
    w.dispose();
  }
  document.querySelectorAll('.jp-Dialog').forEach(d => d.remove());
  return window.jupyterapp.shell.currentWidget === null;
}"""

# Every change of the current notebook's kernel status from now on (busy, idle, ...), as
# JupyterLab's kernel connection reports it; a new watch replaces the one before.
_JS_WATCH_STATUS = """() => {
  const old = window.__vdStatus;
  if (old) old.kernel.statusChanged.disconnect(old.slot);
  const kernel = (PANEL)().sessionContext.session.kernel, seen = [];
  const slot = (_, status) => { seen.push(status); };
  kernel.statusChanged.connect(slot);
  window.__vdStatus = { kernel, slot, seen };
}""".replace("PANEL", _JS_PANEL)

_JS_EXECUTE = """async (code) => {
  await (PANEL)().sessionContext.session.kernel.requestExecute({ code }).done;
}""".replace("PANEL", _JS_PANEL)

# Settled: the kernel is idle and no cell is queued or running ("[*]").
_JS_SETTLED = """() => {
  const w = (PANEL)();
  if (!w) return false;
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  if (!k || k.status !== 'idle') return false;
  const prompts = [...w.node.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
  return !prompts.some(p => p.textContent.includes('*'));
}""".replace("PANEL", _JS_PANEL)

# Every error, from the notebook model (output_type 'error') and from the DOM (rendered
# tracebacks: JupyterLab 4 renders an error output as application/vnd.jupyter.stderr).
_JS_ERRORS = """() => {
  const w = (PANEL)();
  const found = [];
  if (!w) return ['no notebook panel'];
  w.content.widgets.forEach((cell, i) => {
    if (cell.model.type !== 'code') return;
    const outs = cell.model.outputs;
    for (let j = 0; j < outs.length; j++) {
      const o = outs.get(j).toJSON();
      if (o.output_type === 'error')
        found.push(`cell ${i + 1}: ${o.ename}: ${o.evalue}`);
    }
  });
  const sel = '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], ' +
              '.jp-RenderedText[data-mime-type="application/vnd.jupyter.error"]';
  for (const el of w.node.querySelectorAll(sel)) {
    const text = el.innerText || '';
    if (text.includes('Traceback') || el.dataset.mimeType === 'application/vnd.jupyter.error')
      found.push('rendered: ' + text.trim().split('\\n').slice(-3).join(' | ').slice(0, 400));
  }
  return found;
}""".replace("PANEL", _JS_PANEL)

_JS_PROMPTS = """() => {
  const w = (PANEL)();
  if (!w) return [];
  return w.content.widgets.filter(c => c.model.type === 'code')
      .map(c => c.model.executionCount);
}""".replace("PANEL", _JS_PANEL)

# Hash of a canvas' pixels (FNV-1a over 32-bit words).
JS_CANVAS_HASH = """(canvas) => {
  const ctx = canvas.getContext('2d');
  const data = new Uint32Array(ctx.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
  let h = 0x811c9dc5;
  for (let i = 0; i < data.length; i++) { h ^= data[i]; h = Math.imul(h, 16777619); }
  return h >>> 0;
}"""


def png_stats(png: bytes) -> tuple[int, float]:
    """(number of distinct colours, fraction of pixels that are not near-white)."""
    import io

    from PIL import Image

    img = Image.open(io.BytesIO(png)).convert("RGB")
    colours = img.getcolors(maxcolors=1 << 16)
    n_colours = len(colours) if colours is not None else 1 << 16
    grey = img.convert("L")
    histogram = grey.histogram()
    dark = sum(histogram[:240])
    return n_colours, dark / max(1, img.width * img.height)


def same_pixels(png_a: bytes, png_b: bytes) -> bool:
    """Whether two PNG screenshots show exactly the same pixels."""
    import io

    from PIL import Image, ImageChops

    a = Image.open(io.BytesIO(png_a)).convert("RGB")
    b = Image.open(io.BytesIO(png_b)).convert("RGB")
    return a.size == b.size and ImageChops.difference(a, b).getbbox() is None


class Notebook:
    """One notebook open in JupyterLab in a Playwright page."""

    def __init__(self, page, lab: JupyterLab, path: str):
        self.page, self.lab, self.path = page, lab, path

    def open(self, timeout_ms: int = 90_000) -> Notebook:
        self.page.goto(self.lab.lab_url(self.path), wait_until="domcontentloaded",
                       timeout=timeout_ms)
        self.page.wait_for_function("() => !!window.jupyterapp", timeout=timeout_ms)
        self.page.wait_for_function(_JS_READY, timeout=timeout_ms, polling=200)
        return self

    def open_in_app(self, timeout_ms: int = 90_000) -> Notebook:
        """Open the notebook in the JupyterLab this page has already loaded (as File > Open
        does): loading the app itself costs Chromium several seconds of CPU."""
        self.page.evaluate(_JS_OPEN_IN_APP, self.path)
        self.page.wait_for_function(_JS_READY, timeout=timeout_ms, polling=200)
        return self

    def run_all(self, timeout_ms: int = 300_000) -> bool:
        """Run > Run All Cells (JupyterLab's command), wait until it has finished and the
        kernel is idle. False if JupyterLab stopped at an error."""
        ok = self.page.evaluate(_JS_RUN_ALL, timeout_ms)
        self.page.wait_for_function(_JS_SETTLED, timeout=timeout_ms, polling=200)
        return bool(ok)

    def wait_settled(self, timeout_ms: int = 60_000) -> None:
        self.page.wait_for_function(_JS_SETTLED, timeout=timeout_ms, polling=200)

    def watch_kernel_status(self) -> None:
        """Record the kernel status changes JupyterLab sees from now on (kernel_statuses)."""
        self.page.evaluate(_JS_WATCH_STATUS)

    def kernel_statuses(self) -> list[str]:
        return self.page.evaluate("() => window.__vdStatus.seen")

    def execute(self, code: str) -> None:
        """Run code in the notebook's kernel as JupyterLab sends it, without a cell."""
        self.page.evaluate(_JS_EXECUTE, code)

    def errors(self) -> list[str]:
        return self.page.evaluate(_JS_ERRORS)

    def execution_counts(self) -> list:
        return self.page.evaluate(_JS_PROMPTS)

    def visible_errors(self) -> str:
        """Error text a person would see: error outputs and error dialogs/toasts."""
        texts = list(self.errors())
        for selector in (".jp-Dialog-content", ".jp-toast-message, .Toastify__toast-body"):
            loc = self.page.locator(selector)
            for i in range(min(loc.count(), 5)):
                with contextlib.suppress(Exception):
                    texts.append(loc.nth(i).inner_text(timeout=1000).strip()[:400])
        return "\n".join(t for t in texts if t) or "(no error text visible)"

    def screenshot_full(self, path: Path) -> Path:
        """The whole notebook, not only the visible part: JupyterLab scrolls inside a
        fixed-size page, so the viewport is made as tall as the notebook for the shot."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        size = self.page.viewport_size or {"width": 1400, "height": 900}
        extra = self.page.evaluate("""() => {
          const w = (PANEL)();
          const s = w && w.node.querySelector('.jp-WindowedPanel-outer');
          return s ? Math.max(0, s.scrollHeight - s.clientHeight) : 0;
        }""".replace("PANEL", _JS_PANEL))
        height = min(size["height"] + int(extra) + 40, 16000)
        scroll_top = """() => { const w = (PANEL)();
          const s = w && w.node.querySelector('.jp-WindowedPanel-outer');
          if (s) s.scrollTop = 0; }""".replace("PANEL", _JS_PANEL)
        try:
            if height > size["height"]:
                self.page.set_viewport_size({"width": size["width"], "height": height})
                self.page.evaluate(scroll_top)
                self.page.wait_for_timeout(400)
            self.page.screenshot(path=str(path), timeout=30_000)
        finally:
            if height > size["height"]:
                self.page.set_viewport_size(size)
        return path
