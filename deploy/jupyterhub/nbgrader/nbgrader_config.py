# nbgrader's settings for the course, for students and instructors alike: every server the
# hub starts has this folder on JUPYTER_CONFIG_PATH (course_config.py). The exchange is one
# directory on the machine that every student can write to and nbgrader's own permissions
# keep private (deploy/jupyterhub/README.md, "Security").
import os

c = get_config()  # noqa: F821  (nbgrader's config loader provides get_config)

c.CourseDirectory.course_id = os.environ.get("VDLAB_COURSE_ID", "vdlab")
c.Exchange.root = os.environ.get("VDLAB_NBGRADER_EXCHANGE", "/srv/nbgrader/exchange")
if os.environ.get("VDLAB_COURSE_ROOT"):  # the instructor's course directory
    c.CourseDirectory.root = os.environ["VDLAB_COURSE_ROOT"]
elif os.environ.get("JUPYTERHUB_USER"):
    # A student's server: submit and fetch_feedback name the student by the hub's user
    # name. nbgrader's default is the Unix account's name, which is the hub's own on a
    # one-machine test hub (every student would be "root") and a generated name with
    # SystemdSpawner's dynamic users; only containers named "jovyan" fall back to this.
    c.CourseDirectory.student_id = os.environ["JUPYTERHUB_USER"]
