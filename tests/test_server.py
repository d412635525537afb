"""vdlab.server and jupyter-config/: the Jupyter settings the explorers run with, and the
commands that use them."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection

from vdlab.server import NoDelayConnection

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "jupyter-config"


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


@pytest.fixture
def config_path(monkeypatch, tmp_path):
    """Jupyter's config search path as `make lab` sets it: jupyter-config/ first, and an empty
    user config directory (not the developer's own ~/.jupyter)."""
    monkeypatch.setenv("JUPYTER_CONFIG_PATH", str(CONFIG))
    monkeypatch.setenv("JUPYTER_CONFIG_DIR", str(tmp_path))
    monkeypatch.delenv("JUPYTER_PREFER_ENV_PATH", raising=False)


def test_jupyter_lab_and_voila_read_the_websocket_class_from_jupyter_config(config_path):
    from jupyter_server.serverapp import ServerApp
    from voila.app import Voila

    server = ServerApp()
    server.load_config_file()
    assert server.kernel_websocket_connection_class is NoDelayConnection
    voila = Voila()
    voila.load_config_file("voila", path=voila.config_file_paths)
    assert voila.kernel_websocket_connection_class is NoDelayConnection


def test_jupyterlab_page_ignores_busy_and_idle_around_widget_messages_only(config_path):
    """The page config's list replaces the server's untracked message types: it keeps every
    request type the server leaves untracked, adds comm_msg, and still tracks code runs."""
    from jupyter_server.services.kernels.kernelmanager import MappingKernelManager
    from jupyterlab_server.config import get_static_page_config

    untracked = get_static_page_config()["untracked_message_types"]
    server_default = MappingKernelManager().untracked_message_types
    requests = [t for t in server_default if t.endswith("_request")]
    assert requests, "the server's default list has no request types any more"
    assert set(requests) <= set(untracked), set(requests) - set(untracked)
    assert "comm_msg" in untracked
    assert "execute_request" not in untracked  # a running cell still shows busy
    assert "comm_msg" not in server_default  # the server still counts widget activity


def test_make_lab_make_present_and_the_browser_tests_start_jupyter_with_it():
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert re.search(r'^JUPYTER_CONFIG := JUPYTER_CONFIG_PATH="\$\(CURDIR\)/jupyter-config',
                     makefile, re.M)
    for target in ("lab", "lab-solutions", "present"):
        recipe = re.search(rf"^{target}:.*\n((?:\t.*\n)+)", makefile, re.M)
        assert recipe, target
        assert "$(JUPYTER_CONFIG)" in recipe.group(1), f"make {target} should use jupyter-config"
    import browser_support as bs

    assert bs.JUPYTER_CONFIG == CONFIG
    assert bs._config_env({})["JUPYTER_CONFIG_PATH"] == str(CONFIG)
    assert "JUPYTER_CONFIG_PATH" in (ROOT / "environment.md").read_text(encoding="utf-8")
