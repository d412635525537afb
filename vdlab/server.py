"""The Jupyter server side of the live explorers: kernel messages sent at once.

The Jupyter server relays every kernel message to the browser over a
websocket. Its TCP socket uses Nagle's algorithm (tornado's default), so a
small message that follows another one waits until the browser acknowledges
the first, and browsers delay such acknowledgements by up to 40 ms. A slider
move makes several small messages (the frame, the kernel's busy and idle
states), so every frame waited that long: 50 ms from kernel to page instead of
a few. ``NoDelayConnection`` switches Nagle's algorithm off for the kernel's
websocket, with tornado's public ``set_nodelay``.

`make lab` and `make present` use it: they put the repository's `jupyter-config/`
folder on ``JUPYTER_CONFIG_PATH``, whose ``jupyter_server_config.json`` and
``voila.json`` name this class (see jupyter-config/README.md and, for a JupyterHub or a
server started by hand, environment.md). It can also be given on the command line::

    jupyter lab --ServerApp.kernel_websocket_connection_class=vdlab.server.NoDelayConnection

Without it everything works, the explorers just follow the hand less closely.
"""

from __future__ import annotations

from jupyter_server.services.kernels.connection.channels import (
    ZMQChannelsWebsocketConnection,
)

__all__ = ["NoDelayConnection"]


class NoDelayConnection(ZMQChannelsWebsocketConnection):
    """Jupyter's kernel websocket connection, with TCP_NODELAY on its socket."""

    def connect(self):
        self.websocket_handler.set_nodelay(True)
        return super().connect()
