# JupyterHub for a class on ONE machine (Linux with systemd), serving vdlab.
# deploy/jupyterhub/README.md says how to install and start it ("A real hub on one machine").
#
#   * students log in through the course's LMS (LTI 1.3) or, alternatively, OAuth;
#   * each student's server runs as a Unix user of its own (systemd's DynamicUser=), with a
#     private home, and memory and CPU limits (SystemdSpawner);
#   * course_config.py: vdlab's environment with jupyter-config/ active, the nbgrader
#     exchange, idle culling.
#
# For tests and demos on this machine, testing_config.py instead (NOT FOR PRODUCTION).
import os
from pathlib import Path

import yaml

c = get_config()  # noqa: F821  (JupyterHub's config loader provides get_config)
HERE = Path(__file__).resolve().parent
load_subconfig(str(HERE / "course_config.py"))  # noqa: F821

# -- where students reach the hub --------------------------------------------------------
# Behind a TLS-terminating web server (nginx, Caddy) on this machine, as JupyterHub's
# documentation recommends; the proxy itself listens on localhost.
c.JupyterHub.bind_url = os.environ.get("VDLAB_HUB_BIND_URL", "http://127.0.0.1:8000")
STATE = Path(os.environ.get("VDLAB_HUB_STATE", "/srv/jupyterhub"))
c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")

# -- who may log in: the LMS (LTI 1.3) ---------------------------------------------------
# Register the hub as an LTI 1.3 tool in the LMS (Moodle, Canvas, Blackboard ...); it gives
# the four values below. The hub's login URL for the LMS is https://HUB/hub/lti13/oauth_login
# and its configuration for Canvas https://HUB/hub/lti13/config.
c.JupyterHub.authenticator_class = "ltiauthenticator.lti13.auth.LTI13Authenticator"
c.LTI13Authenticator.issuer = os.environ.get("LTI13_ISSUER", "https://lms.example.edu")
c.LTI13Authenticator.authorize_url = os.environ.get(
    "LTI13_AUTHORIZE_URL", "https://lms.example.edu/mod/lti/auth.php")
c.LTI13Authenticator.jwks_endpoint = os.environ.get(
    "LTI13_JWKS_ENDPOINT", "https://lms.example.edu/mod/lti/certs.php")
c.LTI13Authenticator.client_id = set(os.environ.get("LTI13_CLIENT_ID", "change-me").split(","))
# the LMS's stable id for a person; "email" or "name" would give readable names but can change
c.LTI13Authenticator.username_key = "sub"
# Everybody the course's LMS sends in is in the class; instructors are named here.
c.Authenticator.allow_all = True
c.Authenticator.admin_users = set(filter(None, os.environ.get("VDLAB_INSTRUCTORS", "").split(",")))
# OAuth instead (a university's single sign-on, GitHub ...): pip install oauthenticator, then
#   c.JupyterHub.authenticator_class = "generic-oauth"   # or "github"
#   c.GenericOAuthenticator.client_id / client_secret / oauth_callback_url /
#       authorize_url / token_url / userdata_url / username_claim
#   c.GenericOAuthenticator.allowed_groups = {"vehicle-dynamics-2027"}

# -- each student's server ---------------------------------------------------------------
# SystemdSpawner: every server is a systemd unit with DynamicUser=yes, i.e. a Unix user of
# its own made for it, its home /var/lib/private/<name> readable by nobody else; memory and
# CPU limits from the Kubernetes values (one home for the measured numbers).
c.JupyterHub.spawner_class = "systemdspawner.SystemdSpawner"
c.SystemdSpawner.dynamic_users = True
c.SystemdSpawner.isolate_tmp = True
c.SystemdSpawner.disable_user_sudo = True
VALUES = yaml.safe_load((HERE / "kubernetes" / "values.yaml").read_text())
c.SystemdSpawner.mem_limit = VALUES["singleuser"]["memory"]["limit"]
c.SystemdSpawner.cpu_limit = float(VALUES["singleuser"]["cpu"]["limit"])
# DynamicUser= makes the rest of the file system read-only for the student; the nbgrader
# exchange stays writable (README.md, "Security").
c.SystemdSpawner.readwrite_paths = [
    os.environ.get("VDLAB_NBGRADER_EXCHANGE", "/srv/nbgrader/exchange")]

# -- instructors ---------------------------------------------------------------------------
# nbgrader's exchange keeps submissions readable only by the account that released the
# assignment (README.md, "Security"), and a dynamic user is a new account each time: so an
# instructor's server runs as the course's own Unix account instead (create it once:
# `useradd --create-home vdlab-course`), which owns the course directory in its home.
COURSE_ACCOUNT = os.environ.get("VDLAB_COURSE_ACCOUNT", "vdlab-course")


def instructors_as_the_course_account(spawner) -> None:
    if spawner.user.admin:
        spawner.dynamic_users = False
        spawner.username_template = COURSE_ACCOUNT
        spawner.environment = {**spawner.environment,
                               "VDLAB_COURSE_ROOT": f"/home/{COURSE_ACCOUNT}/vdlab"}


c.Spawner.pre_spawn_hook = instructors_as_the_course_account
