"""A simulated student on a JupyterHub: a kernel of their own, reached through the hub's proxy.

With nothing but the student's token (one that reaches their own server only), as a
department can use it to try its hub before the first lecture:

    client = StudentClient("https://hub.example.org", "alice", token)
    kernel = client.start_kernel()
    kernel.run_notebook(client.notebook("course/01_pendulum.ipynb"))
    explorer = kernel.explorer("import vdlab.explore\\nvdlab.explore.pendulum()")
    frame = explorer.move("L", 1.5)              # what the page sends when a slider moves

It speaks the Jupyter server's REST API (contents, kernels) and the kernel's websocket
(Jupyter's JSON messages; binary frames for messages with buffers) as JupyterLab does, and
an explorer's widget messages as its page does (vdlab/explore/_canvas.py, the script's
``model.send``; vdlab/explore/engine.py ``Explorer._on_live`` answers them). Used by
tests/test_hub.py and benchmarks/hub_load.py.
"""

from __future__ import annotations

import json
import re
import struct
import time
import uuid
from dataclasses import dataclass, field

import requests
import websocket


class KernelError(RuntimeError):
    """A cell raised: the kernel's traceback, without colour codes."""


def decode(message: str | bytes) -> dict:
    """One websocket message from the Jupyter server: JSON text, or (when it has buffers)
    Jupyter's binary layout: the number of parts, their offsets, the JSON, the buffers."""
    if isinstance(message, str):
        msg = json.loads(message)
        msg["buffers"] = []
        return msg
    count = struct.unpack_from("!I", message, 0)[0]
    offsets = list(struct.unpack_from(f"!{count}I", message, 4)) + [len(message)]
    parts = [message[offsets[i]:offsets[i + 1]] for i in range(count)]
    msg = json.loads(parts[0].decode("utf-8"))
    msg["buffers"] = parts[1:]
    return msg


@dataclass
class Reply:
    """What one cell did: its reply's status, printed text, displays, errors, widgets."""

    status: str = ""
    text: str = ""
    displays: list = field(default_factory=list)
    error: str = ""
    comms: list = field(default_factory=list)  # comm_open contents, in order


class StudentClient:
    """A student's view of the hub: their server's REST API through the proxy."""

    def __init__(self, hub_url: str, user: str, token: str):
        self.hub_url, self.user = hub_url.rstrip("/"), user
        self.base = f"{self.hub_url}/user/{user}"
        self.token = token
        self.session = requests.Session()
        self.session.headers["Authorization"] = f"token {token}"

    def get(self, path: str, **kwargs) -> requests.Response:
        return self.session.get(self.base + path, timeout=60, **kwargs)

    def notebook(self, path: str) -> dict:
        """A notebook in the student's home, as JupyterLab opens it (the contents API)."""
        r = self.get(f"/api/contents/{path}", params={"content": "1", "type": "notebook"})
        r.raise_for_status()
        return r.json()["content"]

    def save(self, path: str, notebook: dict) -> None:
        r = self.session.put(f"{self.base}/api/contents/{path}", timeout=60,
                             json={"type": "notebook", "format": "json", "content": notebook})
        r.raise_for_status()

    def pull(self, repo: str, branch: str, targetpath: str, timeout: float = 120) -> list[str]:
        """What an nbgitpuller link does (/git-pull?repo=...): the student's server clones
        or updates the course in their home. Its progress lines; RuntimeError on failure."""
        r = self.session.get(f"{self.base}/git-pull/api", stream=True, timeout=timeout,
                             params={"repo": repo, "branch": branch, "targetpath": targetpath})
        r.raise_for_status()
        lines = []
        for line in r.iter_lines(decode_unicode=True):
            if not line or not line.startswith("data:"):
                continue
            event = json.loads(line[len("data:"):])
            if event.get("phase") == "error":
                raise RuntimeError(f"nbgitpuller: {event.get('message')}\n{event.get('output')}")
            if event.get("phase") == "finished":
                return lines
            lines.append(str(event.get("output", "")))
        raise RuntimeError("nbgitpuller: the progress stream ended before 'finished'")

    def start_kernel(self, name: str = "python3", cwd: str = "") -> Kernel:
        r = self.session.post(f"{self.base}/api/kernels", timeout=60,
                              json={"name": name, "path": cwd})
        r.raise_for_status()
        return Kernel(self, r.json()["id"])


class Kernel:
    """One kernel's websocket: run code, follow its widgets."""

    def __init__(self, client: StudentClient, kernel_id: str):
        self.client, self.id = client, kernel_id
        url = client.base.replace("http", "ws", 1) + f"/api/kernels/{kernel_id}/channels"
        self.ws = websocket.create_connection(
            url, header=[f"Authorization: token {client.token}"], timeout=60)
        self.session = uuid.uuid4().hex
        self.comms: dict[str, dict] = {}  # comm id -> widget state, kept up to date
        self.waiting: list[dict] = []  # comm messages not consumed yet
        self.canvases: list[str] = []  # the explorers' live canvases, in order shown

    def close(self) -> None:
        self.ws.close()
        self.client.session.delete(f"{self.client.base}/api/kernels/{self.id}", timeout=30)

    # -- messages ----------------------------------------------------------------------
    def send(self, channel: str, msg_type: str, content: dict) -> str:
        msg_id = uuid.uuid4().hex
        self.ws.send(json.dumps({
            "header": {"msg_id": msg_id, "msg_type": msg_type, "session": self.session,
                       "username": self.client.user, "version": "5.3",
                       "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())},
            "parent_header": {}, "metadata": {}, "content": content,
            "channel": channel, "buffers": []}))
        return msg_id

    def receive(self, timeout: float) -> dict | None:
        """The next message, or None after ``timeout`` seconds."""
        self.ws.settimeout(max(timeout, 0.001))
        try:
            msg = decode(self.ws.recv())
        except websocket.WebSocketTimeoutException:
            return None
        msg_type = msg["header"]["msg_type"]
        if msg_type == "comm_open":
            content = msg["content"]
            self.comms[content["comm_id"]] = dict(content.get("data", {}).get("state", {}))
            if "slider_class" in self.comms[content["comm_id"]]:  # vdlab's LiveCanvas
                self.canvases.append(content["comm_id"])
        elif msg_type == "comm_msg":
            content = msg["content"]
            data = content.get("data", {})
            state = self.comms.setdefault(content["comm_id"], {})
            if data.get("method") == "update":
                state.update(data.get("state", {}))
                for i, path in enumerate(data.get("buffer_paths", [])):
                    state[path[0]] = msg["buffers"][i]
        return msg

    def execute(self, code: str, timeout: float = 300) -> Reply:
        """Run one cell; raise KernelError with the traceback if it raised."""
        msg_id = self.send("shell", "execute_request", {
            "code": code, "silent": False, "store_history": True, "user_expressions": {},
            "allow_stdin": False, "stop_on_error": True})
        reply, idle, deadline = Reply(), False, time.monotonic() + timeout
        while not (idle and reply.status):
            msg = self.receive(deadline - time.monotonic())
            if msg is None:
                raise TimeoutError(f"no answer to the cell in {timeout} s:\n{code[:300]}")
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                if msg["header"]["msg_type"] == "comm_msg":
                    self.waiting.append(msg)
                continue
            kind, content = msg["header"]["msg_type"], msg["content"]
            if kind == "stream":
                reply.text += content["text"]
            elif kind in ("display_data", "execute_result"):
                reply.displays.append(content["data"])
            elif kind == "error":
                reply.error = "\n".join(content["traceback"])
            elif kind == "comm_open":
                reply.comms.append(content)
            elif kind == "status" and content["execution_state"] == "idle":
                idle = True
            elif kind == "execute_reply":
                reply.status = content["status"]
        if reply.status != "ok":
            raise KernelError(_plain(reply.error) or f"the cell ended with {reply.status}")
        return reply

    def run_notebook(self, notebook: dict, timeout: float = 300) -> list[Reply]:
        """Every code cell in order, as "Run All" does; stops at the first error."""
        return [self.execute("".join(cell["source"]), timeout)
                for cell in notebook["cells"] if cell["cell_type"] == "code"]

    def explorer(self, code: str | None = None) -> Explorer:
        """The explorer the last cell run showed, or the one ``code`` shows."""
        before = len(self.canvases)
        if code is not None:
            self.execute(code)
            if len(self.canvases) == before:
                raise RuntimeError(f"no explorer in the output of:\n{code}")
        if not self.canvases:
            raise RuntimeError("no explorer was shown")
        return Explorer(self, self.canvases[-1])


def _plain(text: str) -> str:
    return re.sub(r"\x1b\[[0-9;]*m", "", text)  # no colour codes


class Explorer:
    """An explorer's canvas, driven as its page drives it (vdlab/explore/_canvas.py)."""

    IN_FLIGHT = 2  # as the page: at most two requests unanswered

    def __init__(self, kernel: Kernel, canvas: str):
        self.kernel, self.canvas = kernel, canvas
        controls = kernel.comms[canvas]["controls"]
        self.sliders = {name: ref.replace("IPY_MODEL_", "") for name, ref in controls.items()}
        self.sent = self.kernel.comms[canvas].get("answered", 0)
        self.ahead: set[str] = set()  # keys of the frames the kernel sent ahead
        self.seen = self.acked = 0
        self.frames = 0  # frames that came as answers
        self.answer_times: dict[int, float] = {}  # request number -> when its frame came

    def slider(self, name: str) -> dict:
        return self.kernel.comms[self.sliders[name]]

    def state(self) -> dict:
        return self.kernel.comms[self.canvas]

    def key(self, values: dict) -> str:
        """The page's name for a frame: each slider's step number, in the sliders' order."""
        parts = []
        for name in self.sliders:
            s = self.slider(name)
            value = values.get(name, s["value"])
            parts.append(f"{name}:{round((value - s['min']) / s['step'])}")
        return ",".join(parts)

    def _custom(self, content: dict) -> None:
        self.kernel.send("shell", "comm_msg", {
            "comm_id": self.canvas, "data": {"method": "custom", "content": content}})

    def touch(self, name: str) -> None:
        """A pointer reached a slider: the kernel starts sending the frames next to it."""
        self._custom({"type": "touch", "name": name, "fresh": True})

    def request(self, values: dict) -> int:
        self.sent += 1
        self._custom({"type": "values", "seq": self.sent, "values": values, "seen": self.seen})
        self.acked = self.seen
        return self.sent

    def pump(self, timeout: float) -> None:
        """Take the kernel's messages for up to ``timeout`` s (frames, frames ahead)."""
        deadline = time.monotonic() + timeout
        while True:
            msg = self.kernel.waiting.pop(0) if self.kernel.waiting else \
                self.kernel.receive(deadline - time.monotonic())
            if msg is None:
                return
            self._take(msg)
            if time.monotonic() >= deadline:
                return

    def _take(self, msg: dict) -> None:
        if msg["header"]["msg_type"] != "comm_msg":
            return
        content = msg["content"]
        if content.get("comm_id") != self.canvas:
            return
        data = content.get("data", {})
        if data.get("method") == "update" and "answered" in data.get("state", {}):
            self.frames += 1
            self.answer_times[data["state"]["answered"]] = time.monotonic()
        if data.get("method") == "custom" and data["content"].get("type") == "frames":
            frames = data["content"]
            self.seen = max(self.seen, frames["n"])
            self.ahead.update(f["key"] for f in frames["frames"])
            if self.seen - self.acked >= frames["ack"]:  # as the page: say what came
                self.acked = self.seen
                self._custom({"type": "ack", "seen": self.seen})

    def answered(self) -> int:
        return self.state().get("answered", 0)

    def move(self, name: str, value: float, timeout: float = 30) -> dict:
        """Move one slider during a drag, as the page does; the frame that answers it."""
        seq = self.request({name: value})
        deadline = time.monotonic() + timeout
        while self.answered() < seq:
            if time.monotonic() > deadline:
                raise TimeoutError(f"no frame for {name} = {value} in {timeout} s")
            self.pump(0.05)
        return dict(self.state())

    def drag(self, name: str, seconds: float, rate: float = 30.0, sweep: int = 40,
             hover: float = 1.0) -> dict:
        """A hand over a slider for ``hover`` s (the kernel sends the frames next to it),
        then dragging it back and forth over ``sweep`` steps at ``rate`` moves/s for
        ``seconds``, as the page does: a move onto a frame the page has (sent ahead, or
        asked for before) needs no request; otherwise ask, with at most IN_FLIGHT
        unanswered (the newest values wait). After each sweep there and back another slider
        moves one step (a student trying another setting), so the next sweep asks for
        values the kernel has not made yet: the kernel's heaviest use. Returns frames/s
        (answers plus frames drawn from the store), the share drawn from the store, and the
        request -> frame times [s]."""
        s = self.slider(name)
        other = next(n for n in self.sliders if n != name)
        o = self.slider(other)
        values = {name: s["value"], other: o["value"]}
        start_value = s["value"]
        self.touch(name)
        self.pump(hover)
        have = set(self.ahead)  # what the page's store holds
        kept = 0
        asked: dict[int, float] = {}
        keys: dict[int, str] = {}
        wanted = None
        first = self.sent + 1
        start = time.monotonic()
        moves = 0
        while time.monotonic() - start < seconds:
            phase = moves % (2 * sweep)
            if phase == 0 and moves:  # there and back: another setting of the other slider
                step = o["step"] if values[other] + o["step"] <= o["max"] else -o["step"]
                values[other] = round(values[other] + step, 10)
            offset = phase if phase < sweep else 2 * sweep - phase
            values[name] = min(max(start_value + (offset - sweep / 2) * s["step"], s["min"]),
                               s["max"])
            moves += 1
            key = self.key(values)
            have.update(self.ahead)
            if key in have:
                kept += 1
                wanted = None
            else:
                wanted = dict(values)
            until = start + moves / rate
            while True:
                if wanted is not None and self.sent - self.answered() < self.IN_FLIGHT:
                    seq = self.request(wanted)
                    asked[seq], keys[seq] = time.monotonic(), self.key(wanted)
                    wanted = None
                if time.monotonic() >= until:
                    break
                self.pump(min(until - time.monotonic(), 0.005))
                have.update(keys[n] for n in keys if n <= self.answered())
        elapsed = time.monotonic() - start
        answered = self.answered()
        self.pump(0.3)
        latencies = [self.answer_times[n] - t for n, t in asked.items()
                     if n <= answered and n in self.answer_times]
        frames = kept + max(answered - first + 1, 0)
        return {"frames_per_s": frames / elapsed, "kept": kept / max(frames, 1),
                "latencies": latencies, "moves_per_s": moves / elapsed}
