"""vdlab.server: the kernel websocket without Nagle's delay, and the commands that use it."""

from __future__ import annotations

import re
from pathlib import Path

from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection

from vdlab.server import NoDelayConnection

ROOT = Path(__file__).resolve().parents[1]
OPTION = "kernel_websocket_connection_class=vdlab.server.NoDelayConnection"


def test_the_connection_sets_nodelay_on_its_websocket_then_connects(monkeypatch):
    calls = []

    class Handler:
        def set_nodelay(self, value):
            calls.append(("nodelay", value))

    def connect(self):
        calls.append(("connect", None))
        return "connected"

    monkeypatch.setattr(ZMQChannelsWebsocketConnection, "connect", connect)
    monkeypatch.setattr(NoDelayConnection, "websocket_handler", Handler())  # no server needed
    connection = NoDelayConnection.__new__(NoDelayConnection)
    assert connection.connect() == "connected"
    assert calls == [("nodelay", True), ("connect", None)]


def test_make_lab_and_make_present_use_it():
    """The Makefile's servers, and the browser tests' copies of them, name the class."""
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    for target in ("lab", "lab-solutions", "present"):
        recipe = re.search(rf"^{target}:.*\n((?:\t.*\n)+)", makefile, re.M)
        assert recipe, target
        assert "$(NODELAY)" in recipe.group(1), f"make {target} should use vdlab.server"
    assert "NODELAY := vdlab.server.NoDelayConnection" in makefile
    support = (ROOT / "tests" / "browser_support.py").read_text(encoding="utf-8")
    assert 'NO_DELAY = "vdlab.server.NoDelayConnection"' in support
    assert support.count("kernel_websocket_connection_class={NO_DELAY}") == 2
    assert OPTION in (ROOT / "environment.md").read_text(encoding="utf-8")
