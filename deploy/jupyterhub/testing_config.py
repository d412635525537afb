# ======================================================================================
#   NOT FOR PRODUCTION.  A hub for tests, demos and the load test on one machine:
#   * DummyAuthenticator: ANY user name logs in with the shared test password;
#   * SimpleLocalProcessSpawner: every student's server runs as the SAME Unix user as
#     the hub, so students can read (and change) each other's homes and submissions.
#   For a real class use jupyterhub_config.py (README.md, "A real hub on one machine").
# ======================================================================================
#
# Started by deploy/jupyterhub/local_hub.py (and so by tests/test_hub.py and
# benchmarks/hub_load.py), which sets the environment variables read below:
#     .venv/bin/python deploy/jupyterhub/local_hub.py
import os
import secrets
from pathlib import Path

c = get_config()  # noqa: F821  (JupyterHub's config loader provides get_config)
load_subconfig(str(Path(__file__).resolve().parent / "course_config.py"))  # noqa: F821

env = os.environ.get
STATE = Path(env("VDLAB_HUB_STATE", Path(__file__).resolve().parent / "state"))
STATE.mkdir(parents=True, exist_ok=True)

# The address students use (the proxy's) and the hub's own, on this machine only.
c.JupyterHub.bind_url = f"http://127.0.0.1:{env('VDLAB_HUB_PORT', '8000')}"
c.JupyterHub.hub_bind_url = f"http://127.0.0.1:{env('VDLAB_HUB_API_PORT', '8081')}"
c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")
c.JupyterHub.pid_file = str(STATE / "jupyterhub.pid")

# configurable-http-proxy: started by local_hub.py (by PID) when it sets the API port,
# otherwise by the hub (course_config.py names it).
if env("VDLAB_PROXY_API_PORT"):
    c.ConfigurableHTTPProxy.should_start = False
    c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{env('VDLAB_PROXY_API_PORT')}"

# NOT FOR PRODUCTION: anybody who knows the password is whoever they say.
c.JupyterHub.authenticator_class = "dummy"
c.DummyAuthenticator.password = env("VDLAB_HUB_PASSWORD", "vdlab-test")
c.Authenticator.allow_all = True
c.Authenticator.admin_users = {"instructor"}

# NOT FOR PRODUCTION: no separation between students (all run as the hub's Unix user).
c.JupyterHub.spawner_class = "simple"
HOMES = Path(env("VDLAB_HUB_HOMES", "/tmp/vdlab-hub-homes"))
c.SimpleLocalProcessSpawner.home_dir_template = str(HOMES / "{username}")
# Jupyter refuses root unless told (containers, CI); the load test's browsers need
# JupyterLab's app object (VDLAB_HUB_SPAWNER_ARGS="--LabApp.expose_app_in_browser=True").
c.Spawner.args = (["--allow-root"] if os.getuid() == 0 else []) + \
    env("VDLAB_HUB_SPAWNER_ARGS", "").split()
# No memory or CPU limits: this spawner starts plain processes and cannot enforce them
# (SystemdSpawner, DockerSpawner and KubeSpawner can: jupyterhub_config.py, kubernetes/).

# A service for the tests and the load test: it creates users, starts their servers and
# makes each student a token of their own (which reaches that student's server only).
c.JupyterHub.services.append(
    {"name": "vdlab-test", "api_token": env("VDLAB_HUB_SERVICE_TOKEN") or secrets.token_hex(32)})
c.JupyterHub.load_roles.append(
    {"name": "vdlab-test", "services": ["vdlab-test"],
     "scopes": ["admin:users", "admin:servers", "tokens", "list:users", "read:users",
                "list:services", "read:services", "admin:server_state"]})
