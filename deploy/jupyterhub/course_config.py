# What every JupyterHub serving vdlab needs, whatever its spawner and authenticator.
# Loaded by jupyterhub_config.py (production, one machine) and testing_config.py (tests):
#     load_subconfig("course_config.py")
# Read deploy/jupyterhub/README.md first.
import os
import sys
from pathlib import Path

c = get_config()  # noqa: F821  (JupyterHub's config loader provides get_config)

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]  # the vdlab checkout the hub serves
BIN = Path(sys.executable).parent  # the environment with vdlab and JupyterHub installed

# The proxy in front of the hub, from npm: `npm ci` in this folder (package.json here), or
# in the repository's root if its package.json lists it. local_hub.py looks the same way.
PROXY = next((p for p in (HERE / "node_modules" / ".bin" / "configurable-http-proxy",
                          ROOT / "node_modules" / ".bin" / "configurable-http-proxy")
              if p.exists()), HERE / "node_modules" / ".bin" / "configurable-http-proxy")
c.ConfigurableHTTPProxy.command = [str(PROXY)]

# Each student's server: JupyterLab from the environment that has vdlab installed, with the
# repository's jupyter-config/ active (the kernel's websocket without Nagle's delay and
# JupyterLab's kernel indicator left alone by widget messages: jupyter-config/README.md), and
# this folder's nbgrader/ config (the course and its exchange directory).
c.Spawner.cmd = [str(BIN / "jupyterhub-singleuser")]
c.Spawner.default_url = "/lab"
EXCHANGE = os.environ.get("VDLAB_NBGRADER_EXCHANGE", "/srv/nbgrader/exchange")
# Numbers of their own (vdlab/variants.py): with a course key in VDLAB_VARIANTS, each student
# works with values of their own, picked from their hub login; grade with the same key
# (GRADING.md, "Numbers of their own"). Empty: everyone has the handout's numbers.
VARIANTS = os.environ.get("VDLAB_VARIANTS", "")
c.Spawner.environment = {
    "JUPYTER_CONFIG_PATH": os.pathsep.join([str(ROOT / "jupyter-config"), str(HERE / "nbgrader")]),
    "VDLAB_NBGRADER_EXCHANGE": EXCHANGE,
    "VDLAB_VARIANTS": VARIANTS,
    "PATH": os.pathsep.join([str(BIN), "/usr/local/bin", "/usr/bin", "/bin"]),
}
# A student's server that takes longer than this to start is reported as failed (a loaded
# machine starting many at 9:00 needs more than JupyterHub's 60 s default).
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 90

# Idle culling: a server with no activity for an hour is stopped (its files stay). The
# explorers' slider messages count as activity (jupyter-config/README.md), so a lecture in
# progress is never culled.
CULL_TIMEOUT = int(os.environ.get("VDLAB_CULL_TIMEOUT", "3600"))
c.JupyterHub.services = [
    {
        "name": "idle-culler",
        "command": [sys.executable, "-m", "jupyterhub_idle_culler",
                    f"--timeout={CULL_TIMEOUT}", f"--cull-every={max(CULL_TIMEOUT // 6, 60)}"],
    },
]
c.JupyterHub.load_roles = [
    {
        "name": "idle-culler",
        "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
        "services": ["idle-culler"],
    },
]
