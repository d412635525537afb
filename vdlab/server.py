"""The Jupyter server side of the live explorers: kernel messages sent at once.

The Jupyter server relays every kernel message to the browser over a
websocket. Its TCP socket uses Nagle's algorithm (tornado's default), so a
small message that follows another one waits until the browser acknowledges
the first, and browsers delay such acknowledgements by up to 40 ms. A slider
move makes several small messages (the frame, the kernel's busy and idle
states), so every frame waited that long: 50 ms from kernel to page instead of
a few. ``NoDelayConnection`` switches Nagle's algorithm off for the kernel's
websocket, with tornado's public ``set_nodelay``.

`make lab` and `make present` use it. Elsewhere (a JupyterHub, your own
`jupyter lab`), pass it on the command line::

    jupyter lab --ServerApp.kernel_websocket_connection_class=vdlab.server.NoDelayConnection
    voila explorers.ipynb --Voila.kernel_websocket_connection_class=vdlab.server.NoDelayConnection

or put ``c.ServerApp.kernel_websocket_connection_class =
"vdlab.server.NoDelayConnection"`` in ``jupyter_server_config.py``. Without it
everything works, the explorers just follow the hand less closely.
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
