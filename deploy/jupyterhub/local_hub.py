"""A JupyterHub for vdlab on this machine, with testing_config.py (NOT FOR PRODUCTION).

    .venv/bin/python deploy/jupyterhub/local_hub.py            # then open the printed address

starts configurable-http-proxy (from this folder's npm install) and JupyterHub (from the
environment this runs in) on free ports, with throw-away state (database, cookie secret,
the students' homes and the nbgrader exchange in a temporary folder), and stops both, by
their process ids, on Ctrl+C. Any user name logs in with the printed password.

``LocalHub`` does the same for tests/test_hub.py and benchmarks/hub_load.py, plus the
hub's REST API through the service token testing_config.py defines: create students,
start their servers, give each a token of their own.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import requests

HERE = Path(__file__).resolve().parent
# from `npm ci` here (package.json), or in the repository's root if its package.json lists it
PROXY = next((p for p in (HERE / "node_modules" / ".bin" / "configurable-http-proxy",
                          HERE.parents[1] / "node_modules" / ".bin" / "configurable-http-proxy")
              if p.exists()), HERE / "node_modules" / ".bin" / "configurable-http-proxy")
CONFIG = HERE / "testing_config.py"


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def missing() -> str | None:
    """Why a hub cannot start here, or None if it can."""
    if not PROXY.exists():
        return f"{PROXY} is missing: run `npm ci` in {HERE}"
    if shutil.which("jupyterhub", path=str(Path(sys.executable).parent)) is None:
        return "jupyterhub is not installed: pip install -e '.[hub]'"
    for module in ("jupyterhub_idle_culler", "nbgitpuller", "nbgrader", "websocket"):
        if importlib.util.find_spec(module) is None:
            return f"{module} is not installed: pip install -e '.[hub]'"
    return None


def _stop(process: subprocess.Popen | None, grace: float = 15) -> None:
    """Stop a process this module started, by its id: SIGTERM, then SIGKILL."""
    if process is None or process.poll() is not None:
        return
    process.send_signal(signal.SIGTERM)
    try:
        process.wait(grace)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(5)


class LocalHub:
    """configurable-http-proxy and JupyterHub with testing_config.py; a context manager."""

    def __init__(self, workdir: Path | None = None, password: str | None = None,
                 cull_timeout: int = 3600, extra_env: dict | None = None):
        self._own_workdir = workdir is None
        self.workdir = Path(workdir or tempfile.mkdtemp(prefix="vdlab-hub-"))
        self.password = password or secrets.token_urlsafe(12)
        self.token = secrets.token_hex(32)
        self.port, self.api_port, self.proxy_api_port = free_port(), free_port(), free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.homes = self.workdir / "homes"
        self.exchange = self.workdir / "exchange"
        self.cull_timeout = cull_timeout
        self.extra_env = extra_env or {}
        self.proxy: subprocess.Popen | None = None
        self.hub: subprocess.Popen | None = None
        self.session = requests.Session()
        self.session.headers["Authorization"] = f"token {self.token}"

    # -- start and stop ----------------------------------------------------------------
    def start(self, timeout: float = 60) -> LocalHub:
        for folder in (self.homes, self.exchange, self.workdir / "state"):
            folder.mkdir(parents=True, exist_ok=True)
        # nbgrader's exchange on a shared machine: everybody may write (README.md, Security);
        # the folders above it must let other Unix users through.
        for folder in (self.workdir, self.homes):
            folder.chmod(0o755)
        self.exchange.chmod(0o777)
        proxy_token = secrets.token_hex(32)
        env = {**os.environ, "CONFIGPROXY_AUTH_TOKEN": proxy_token,
               "VDLAB_HUB_STATE": str(self.workdir / "state"), "VDLAB_HUB_HOMES": str(self.homes),
               "VDLAB_HUB_PORT": str(self.port), "VDLAB_HUB_API_PORT": str(self.api_port),
               "VDLAB_PROXY_API_PORT": str(self.proxy_api_port),
               "VDLAB_HUB_PASSWORD": self.password, "VDLAB_HUB_SERVICE_TOKEN": self.token,
               "VDLAB_NBGRADER_EXCHANGE": str(self.exchange),
               "VDLAB_CULL_TIMEOUT": str(self.cull_timeout), **self.extra_env}
        env.pop("JUPYTER_CONFIG_PATH", None)  # the spawner sets the course's own
        logs = self.workdir / "logs"
        logs.mkdir(exist_ok=True)
        self.proxy = subprocess.Popen(
            [str(PROXY), "--ip", "127.0.0.1", "--port", str(self.port),
             "--api-ip", "127.0.0.1", "--api-port", str(self.proxy_api_port),
             "--default-target", f"http://127.0.0.1:{self.api_port}",
             "--error-target", f"http://127.0.0.1:{self.api_port}/hub/error"],
            env=env, stdout=open(logs / "proxy.log", "wb"), stderr=subprocess.STDOUT)
        self.hub = subprocess.Popen(
            [str(Path(sys.executable).parent / "jupyterhub"), "-f", str(CONFIG)],
            cwd=self.workdir / "state", env=env,
            stdout=open(logs / "hub.log", "wb"), stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout
        while True:
            for name, process in (("proxy", self.proxy), ("hub", self.hub)):
                if process.poll() is not None:
                    raise RuntimeError(f"{name} exited with {process.returncode}:\n"
                                       + self.log(name)[-3000:])
            try:
                if self.session.get(f"{self.url}/hub/api/", timeout=2).ok:
                    return self
            except requests.ConnectionError:
                pass
            if time.monotonic() > deadline:
                raise RuntimeError("the hub did not answer in time:\n" + self.log("hub")[-3000:])
            time.sleep(0.3)

    def log(self, name: str = "hub") -> str:
        path = self.workdir / "logs" / f"{name}.log"
        return path.read_text(errors="replace") if path.exists() else ""

    def stop(self) -> None:
        """Stop every student's server through the hub (which stops each by its process
        id), then the hub and the proxy by theirs."""
        try:
            if self.hub is not None and self.hub.poll() is None:
                for user in self.api("GET", "/users").json():
                    if user.get("servers"):
                        self.api("DELETE", f"/users/{user['name']}/server")
                for user in self.api("GET", "/users").json():
                    self.wait_stopped(user["name"])
        except (requests.RequestException, RuntimeError):
            pass  # the hub stops what it started on SIGTERM anyway (cleanup_servers)
        finally:
            _stop(self.hub, grace=30)
            _stop(self.proxy)
            if self._own_workdir:
                shutil.rmtree(self.workdir, ignore_errors=True)

    def __enter__(self) -> LocalHub:
        try:
            return self.start()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- the hub's REST API ------------------------------------------------------------
    def api(self, method: str, path: str, **kwargs) -> requests.Response:
        r = self.session.request(method, f"{self.url}/hub/api{path}", timeout=30, **kwargs)
        if r.status_code >= 400:
            raise RuntimeError(f"{method} {path}: {r.status_code} {r.text[:500]}")
        return r

    def add_student(self, name: str) -> str:
        """Create the user and a token of their own (scopes: their own server only)."""
        self.api("POST", f"/users/{name}")
        r = self.api("POST", f"/users/{name}/tokens",
                     json={"note": "simulated student", "expires_in": 24 * 3600,
                           "scopes": [f"access:servers!user={name}",
                                      f"read:users!user={name}"]})
        return r.json()["token"]

    def spawn(self, name: str) -> None:
        self.api("POST", f"/users/{name}/server")

    def wait_ready(self, name: str, timeout: float = 120) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            server = self.api("GET", f"/users/{name}").json()["servers"].get("", {})
            if server.get("ready"):
                return
            if not server.get("pending") and not server:
                raise RuntimeError(f"{name}'s server failed to start:\n" + self.log()[-3000:])
            time.sleep(0.25)
        raise RuntimeError(f"{name}'s server did not start in {timeout} s:\n"
                           + self.log()[-3000:])

    def wait_stopped(self, name: str, timeout: float = 30) -> None:
        deadline = time.monotonic() + timeout
        while self.api("GET", f"/users/{name}").json()["servers"]:
            if time.monotonic() > deadline:
                raise RuntimeError(f"{name}'s server did not stop")
            time.sleep(0.25)

    def server_pid(self, name: str) -> int:
        """The process id of a student's server (the spawner's state: this machine only)."""
        return self.api("GET", f"/users/{name}").json()["servers"][""]["state"]["pid"]

    def home(self, name: str) -> Path:
        return self.homes / name


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--password", help="the shared test password (default: random)")
    args = parser.parse_args()
    problem = missing()
    if problem:
        print(problem, file=sys.stderr)
        return 1
    with LocalHub(password=args.password) as hub:
        print(f"JupyterHub (NOT FOR PRODUCTION): {hub.url}  any user name, password "
              f"{hub.password}\nstate, homes and exchange in {hub.workdir}; Ctrl+C stops it")
        try:
            while hub.hub.poll() is None:
                time.sleep(1)
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
