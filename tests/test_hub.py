"""A class on a real JupyterHub (deploy/jupyterhub/): two students, the course, an assignment.

The hub is JupyterHub from this environment with configurable-http-proxy from npm
(deploy/jupyterhub/node_modules), started and stopped by their process ids with
deploy/jupyterhub/testing_config.py (dummy authentication: NOT FOR PRODUCTION). Each student
reaches their own server only through the hub's proxy, with a token of their own, as
JupyterLab does (REST and the kernel's websocket: deploy/jupyterhub/student_client.py).

* the course reaches each home through an nbgitpuller link, each student runs Session 1
  and drags its explorer, and neither touches the other's home or server;
* nbgitpuller merges an updated course into a home with the student's edits (no hub);
* nbgrader's round trip across users: release, fetch, submit, collect, autograde,
  feedback, with the grade of each exercise as vdlab's checks give it;
* the files for Kubernetes and Binder (not built here: no Docker) and the production config.
"""

from __future__ import annotations

import concurrent.futures
import csv
import hashlib
import json
import os
import shutil
import stat
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy" / "jupyterhub"
sys.path.insert(0, str(DEPLOY))
import local_hub  # noqa: E402
from student_client import StudentClient  # noqa: E402

if local_hub.missing():  # on CI the install step must have put everything there
    if os.environ.get("CI"):
        raise RuntimeError(f"tests/test_hub.py cannot run: {local_hub.missing()}")
    pytest.skip(local_hub.missing(), allow_module_level=True)

# Autograding: the grading issue's command (issue 19, GRADING.md), which runs nbgrader's
# autograde for each student in parallel and writes the gradebook, a CSV and the feedback.
# This is the one place to change it (`["nbgrader", "autograde"]` before vdlab.grading).
AUTOGRADE = [sys.executable, "-m", "vdlab.grading", ".", "--workers", "2"]

STUDENTS = ("alice", "bob")
SESSION = "01_pendulum.ipynb"
GIT = ["git", "-c", "user.name=Instructor", "-c", "user.email=instructor@example.org",
       "-c", "init.defaultBranch=main"]


def git(repo: Path, *args: str) -> str:
    return subprocess.run([*GIT, *args], cwd=repo, check=True, capture_output=True,
                          text=True).stdout


def make_course(repo: Path) -> Path:
    """The course as an instructor publishes it: the student notebooks in a git repository."""
    repo.mkdir(parents=True)
    for notebook in (ROOT / "notebooks" / "student").glob("*.ipynb"):
        shutil.copy(notebook, repo / notebook.name)
    git(repo, "init", "-q")
    git(repo, "add", ".")
    git(repo, "commit", "-q", "-m", "course, first release")
    return repo


def snapshot(folder: Path) -> dict:
    """Every file under ``folder``: its content's hash and modification time."""
    return {str(p.relative_to(folder)): (hashlib.sha256(p.read_bytes()).hexdigest(),
                                         p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def hub(tmp_path_factory):
    with local_hub.LocalHub(workdir=tmp_path_factory.mktemp("hub")) as running:
        running.tokens = {name: running.add_student(name) for name in STUDENTS}
        yield running


@pytest.fixture(scope="module")
def students(hub):
    """Both students' servers, started at once as at the start of a lab session."""
    for name in STUDENTS:
        hub.spawn(name)
    for name in STUDENTS:
        hub.wait_ready(name)
    return {name: StudentClient(hub.url, name, hub.tokens[name]) for name in STUDENTS}


def run_session(client: StudentClient) -> dict:
    """One student: open Session 1, Run All, then move its explorer's L slider."""
    kernel = client.start_kernel()
    try:
        kernel.run_notebook(client.notebook(f"course/{SESSION}"))
        env = json.loads(kernel.execute(
            "import json, os; print(json.dumps({k: os.environ.get(k, '') for k in "
            "('JUPYTER_CONFIG_PATH', 'HOME', 'JUPYTERHUB_USER')}) + '|' + os.getcwd())"
        ).text.split("|")[0])
        explorer = kernel.explorer()  # the notebook's last cell with an explorer
        before = dict(explorer.state())
        slider = explorer.slider("L")
        target = slider["min"] + round((slider["max"] - slider["min"]) / slider["step"] / 3) \
            * slider["step"]
        after = explorer.move("L", target)
        return {"env": env, "before": before, "after": after,
                "expected_key": explorer.key({"L": target})}
    finally:
        kernel.close()


@pytest.mark.timeout(240)
def test_two_students_get_the_course_run_it_and_drag_an_explorer(hub, students, tmp_path):
    course = make_course(tmp_path / "course")
    for name, client in students.items():  # each clicks the course's nbgitpuller link
        client.pull(f"file://{course}", "main", "course")
        assert (hub.home(name) / "course" / SESSION).exists(), name

    with concurrent.futures.ThreadPoolExecutor(len(students)) as pool:
        runs = dict(zip(students, pool.map(run_session, students.values()),
                        strict=True))

    for name, run in runs.items():
        # the course's Jupyter settings are active in the student's server (jupyter-config/)
        paths = run["env"]["JUPYTER_CONFIG_PATH"].split(os.pathsep)
        assert str(ROOT / "jupyter-config") in paths, run["env"]
        assert run["env"]["HOME"] == str(hub.home(name)) and run["env"]["JUPYTERHUB_USER"] == name
        # the explorer answered the slider move with a new frame for that value
        assert run["after"]["answered"] > run["before"].get("answered", 0)
        assert run["after"]["key"] == run["expected_key"] != run["before"]["key"]
        assert len(run["after"]["points"]) > 0 and run["after"]["points"] != run["before"]["points"]
    page = students["alice"].get("/lab")
    assert page.ok and '"comm_msg"' in page.text  # jupyter-config/labconfig in the page

    # one student's work does not touch the other's: bob saves and runs again, alice's home
    # stays as it was; and bob's token does not open alice's server (the hub refuses it).
    alice_before = snapshot(hub.home("alice"))
    bob = students["bob"]
    notebook = bob.notebook(f"course/{SESSION}")
    notebook["cells"][0]["source"] = "# Bob's notes\n" + "".join(notebook["cells"][0]["source"])
    bob.save(f"course/{SESSION}", notebook)
    kernel = bob.start_kernel()
    try:
        kernel.execute("open('scratch.txt', 'w').write('bob was here')")
    finally:
        kernel.close()
    assert (hub.home("bob") / "scratch.txt").read_text() == "bob was here"
    assert snapshot(hub.home("alice")) == alice_before
    intruder = StudentClient(hub.url, "alice", hub.tokens["bob"])
    refused = intruder.get(f"/api/contents/course/{SESSION}", allow_redirects=False)
    assert refused.status_code in (302, 403), refused.status_code
    assert "Bob's notes" not in refused.text

    # the idle culler runs as a hub service
    services = hub.api("GET", "/services").json()
    assert services["idle-culler"]["pid"] > 0


def course_notebook(repo: Path) -> nbformat.NotebookNode:
    return nbformat.read(repo / SESSION, as_version=4)


def edit_cell(path: Path, cell_id: str, old: str, new: str) -> None:
    nb = nbformat.read(path, as_version=4)
    cell = next(c for c in nb.cells if c.get("id") == cell_id)
    assert old in cell.source, (cell_id, cell.source)
    cell.source = cell.source.replace(old, new)
    nbformat.write(nb, path)


def cell_source(path: Path, cell_id: str) -> str:
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)  # the merged file is still a notebook
    return next(c for c in nb.cells if c.get("id") == cell_id).source


@pytest.mark.timeout(60)
def test_nbgitpuller_keeps_the_students_edits(tmp_path):
    """An updated course merged into a home where the student has filled in an answer."""
    from nbgitpuller.pull import GitPuller

    course = make_course(tmp_path / "course")
    home = tmp_path / "home"
    home.mkdir()
    target = home / "course"

    def pull() -> None:
        for _line in GitPuller(f"file://{course}", str(target), branch="main").pull():
            pass

    pull()
    mine = target / SESSION
    # the student answers Question 2a (the period read off the plot) and adds a file
    edit_cell(mine, "cell-20", "T_read = ...", "T_read = 3.5")
    (target / "my_notes.txt").write_text("mine")

    # 1. the instructor fixes the title (another cell) and ships a new notebook
    edit_cell(course / SESSION, "cell-00", "The damped pendulum", "The damped pendulum (v2)")
    (course / "extra.ipynb").write_text((course / SESSION).read_text())
    git(course, "add", ".")
    git(course, "commit", "-q", "-m", "title, extra notebook")
    pull()
    assert cell_source(mine, "cell-20").startswith("T_read = 3.5")  # the student's answer
    assert "(v2)" in cell_source(mine, "cell-00")                   # and the update
    assert (target / "extra.ipynb").exists() and (target / "my_notes.txt").read_text() == "mine"

    # 2. the instructor changes the very line the student changed: a conflict, and
    # nbgitpuller keeps the student's version (git merge -Xours); the rest still merges
    edit_cell(course / SESSION, "cell-20", "T_read = ...", "T_read = ...  # from the plot, in s")
    edit_cell(course / SESSION, "cell-00", "(v2)", "(v3)")
    git(course, "commit", "-q", "-am", "hint in Question 2a")
    pull()
    assert cell_source(mine, "cell-20").startswith("T_read = 3.5")
    assert "from the plot" not in cell_source(mine, "cell-20")
    assert "(v3)" in cell_source(mine, "cell-00")

    # 3. a file the student deleted comes back; a file of the student's own with the name
    # of a new course file is kept under a new name, not overwritten
    (target / "extra.ipynb").unlink()
    (target / "week2.ipynb").write_text("the student's own")
    (course / "week2.ipynb").write_text((course / SESSION).read_text())
    git(course, "add", ".")
    git(course, "commit", "-q", "-m", "week 2")
    pull()
    assert (target / "extra.ipynb").exists()
    nbformat.validate(nbformat.read(target / "week2.ipynb", as_version=4))
    kept = [p for p in target.glob("week2__*.ipynb")]
    assert len(kept) == 1 and kept[0].read_text() == "the student's own"


# What each student writes in place of nbgrader's stubs: alice right, bob with the damping
# term's sign wrong (the handout's equation has -b/(m L^2) * theta_dot) and the period right.
EOM = ("    theta, omega = z\n"
       "    return np.array([omega, -g / L * np.sin(theta) {} b / (m * L**2) * omega])")
ANSWERS = {
    "alice": {"pendulum_eom": EOM.format("-"),
              "period": "T_small = 2 * np.pi * np.sqrt(3.0 / 9.81)"},
    "bob": {"pendulum_eom": EOM.format("+"),
            "period": "T_small = 2 * np.pi * (3.0 / 9.81) ** 0.5"},
}
# The points each should get, from the exercises' points in the source notebook's metadata
EXPECTED = {"alice": {"test_pendulum_eom": 2.0, "test_period": 1.0},
            "bob": {"test_pendulum_eom": 0.0, "test_period": 1.0}}


def nbgrader_in_kernel(kernel, *args: str) -> str:
    """A student's nbgrader command, run in their own kernel on the hub (as a terminal or
    the Assignments tab would run it): their server's environment and nbgrader config."""
    reply = kernel.execute(
        "import subprocess\n"
        f"r = subprocess.run(['nbgrader', *{list(args)!r}], capture_output=True, text=True)\n"
        "print(r.stdout + r.stderr)\n"
        "assert r.returncode == 0, r.stdout + r.stderr")
    return reply.text


def answer(notebook: dict, answers: dict) -> dict:
    for cell in notebook["cells"]:
        grade_id = cell["metadata"].get("nbgrader", {}).get("grade_id")
        if grade_id in answers:
            source = "".join(cell["source"])
            stub = next(line for line in source.splitlines() if "YOUR CODE HERE" in line)
            indent = stub[:len(stub) - len(stub.lstrip())]
            cell["source"] = source.replace(f"{indent}# YOUR CODE HERE\n{indent}raise "
                                            "NotImplementedError()", answers[grade_id])
            assert cell["source"] != source, grade_id
    return notebook


# 15 nbgrader commands, each a fresh Python: the longest test (tests/conftest.py starts it
# early). Alone: .venv/bin/python -m pytest tests/test_hub.py -p no:xdist -k round_trip
@pytest.mark.timeout(600)
def test_nbgrader_round_trip_across_students(hub, students, tmp_path):
    """release -> each student fetches, answers, submits -> collect -> autograde ->
    feedback back to each student, with nbgrader's exchange on the hub's machine."""
    course = tmp_path / "instructor" / "vdlab"
    shutil.copytree(DEPLOY / "example-course", course)
    env = {**os.environ, "PATH": os.pathsep.join([str(Path(sys.executable).parent),
                                                  os.environ.get("PATH", "")]),
           "JUPYTER_CONFIG_PATH": str(DEPLOY / "nbgrader"), "VDLAB_COURSE_ROOT": str(course),
           "VDLAB_NBGRADER_EXCHANGE": str(hub.exchange), "MPLBACKEND": "Agg"}

    def instructor(*args: str) -> str:
        print(f"{time.monotonic() - start:6.1f} s  instructor: {' '.join(args)}")
        done = subprocess.run(list(args), cwd=course, env=env, capture_output=True,
                              text=True, timeout=240)
        assert done.returncode == 0, done.stdout + done.stderr
        return done.stdout + done.stderr

    start = time.monotonic()
    instructor("nbgrader", "generate_assignment", "hub-demo")
    release = (course / "release" / "hub-demo" / "pendulum_eom.ipynb").read_text()
    assert "BEGIN SOLUTION" not in release and "np.sin(theta) - b" not in release
    instructor("nbgrader", "release_assignment", "hub-demo")

    def student(name: str) -> None:
        client, kernel = students[name], students[name].start_kernel()
        try:
            nbgrader_in_kernel(kernel, "fetch_assignment", "hub-demo")
            path = "hub-demo/pendulum_eom.ipynb"
            client.save(path, answer(client.notebook(path), ANSWERS[name]))
            nbgrader_in_kernel(kernel, "submit", "hub-demo")
        finally:
            kernel.close()

    with concurrent.futures.ThreadPoolExecutor(len(students)) as pool:
        list(pool.map(student, students))

    # On a shared machine nobody but the instructor may list the submissions: nbgrader
    # makes inbound/ write-only for others (and names each submission with a random part).
    inbound = hub.exchange / "vdlab" / "inbound"
    assert stat.S_IMODE(inbound.stat().st_mode) & 0o777 == 0o733
    assert len(list(inbound.iterdir())) == len(students)
    if os.getuid() == 0 and shutil.which("setpriv"):  # try it as another Unix user
        other = subprocess.run(["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups",
                                "ls", str(inbound)], capture_output=True, text=True)
        assert other.returncode != 0 and "Permission denied" in other.stderr, other

    instructor("nbgrader", "collect", "hub-demo")
    instructor(*AUTOGRADE, "hub-demo")  # also writes the feedback (nbgrader generate_feedback)
    instructor("nbgrader", "release_feedback", "hub-demo")
    rows = {row["student"]: row for row in csv.DictReader(
        (course / "grades-hub-demo.csv").open(encoding="utf-8"))}
    assert set(rows) == set(EXPECTED), rows.keys()
    for name, expected in EXPECTED.items():  # the instructor's CSV: points, and why lost
        for grade_id, points in expected.items():
            assert float(rows[name][grade_id]) == points, (name, grade_id, rows[name])
    assert "wrong sign" in rows["bob"]["test_pendulum_eom: why"], rows["bob"]
    assert not rows["alice"]["test_pendulum_eom: why"], rows["alice"]

    from nbgrader.api import Gradebook
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gradebook:
        for name, expected in EXPECTED.items():
            for grade_id, points in expected.items():
                grade = gradebook.find_grade(grade_id, "pendulum_eom", "hub-demo", name)
                assert grade.score == points, (name, grade_id, grade.score)

    for name in students:
        kernel = students[name].start_kernel()
        try:
            nbgrader_in_kernel(kernel, "fetch_feedback", "hub-demo")
        finally:
            kernel.close()
        feedback = list((hub.home(name) / "hub-demo" / "feedback").rglob("pendulum_eom.html"))
        assert len(feedback) == 1, feedback
        html = feedback[0].read_text()
        if name == "bob":  # vdlab's checker names the mistake in bob's feedback
            assert "damping" in html and "wrong sign" in html
        else:
            assert "wrong sign" not in html


# -- the files for more than one machine and for production (checked, not run here) -------
def quantity(text: str) -> float:
    """A Kubernetes quantity in bytes ("512M", "1.5Gi")."""
    units = {"K": 1e3, "M": 1e6, "G": 1e9, "Ki": 2**10, "Mi": 2**20, "Gi": 2**30}
    for unit in sorted(units, key=len, reverse=True):
        if str(text).endswith(unit):
            return float(str(text)[:-len(unit)]) * units[unit]
    return float(text)


@pytest.mark.timeout(30)
def test_kubernetes_values_and_the_image_definition():
    """Zero to JupyterHub's values and the repo2docker (Binder) image. Not built here: there
    is no Docker or Kubernetes on this machine; this checks what can be checked."""
    import yaml

    values = yaml.safe_load((DEPLOY / "kubernetes" / "values.yaml").read_text())
    # top-level sections the chart's values schema knows
    assert set(values) <= {"hub", "proxy", "singleuser", "cull", "scheduling", "prePuller",
                           "ingress", "debug", "global", "rbac", "imagePullSecret"}
    single = values["singleuser"]
    assert quantity(single["memory"]["guarantee"]) <= quantity(single["memory"]["limit"])
    assert 0 < float(single["cpu"]["guarantee"]) <= float(single["cpu"]["limit"])
    assert single["defaultUrl"] == "/lab"
    assert {"name", "tag"} <= set(single["image"])
    mounts = {m["mountPath"] for m in single["storage"]["extraVolumeMounts"]}
    assert single["extraEnv"]["VDLAB_NBGRADER_EXCHANGE"] in mounts
    assert values["cull"]["enabled"] is True and values["cull"]["timeout"] > 0
    authenticator = values["hub"]["config"]["JupyterHub"]["authenticator_class"]
    assert "Dummy" not in authenticator and authenticator.split(".")[-1] in values["hub"]["config"]

    # repo2docker: vdlab with the hub's extra, and start puts jupyter-config/ on the path
    binder = ROOT / "binder"
    assert ".[hub]" in (binder / "requirements.txt").read_text().split()
    # repo2docker's default Python (3.10) is older than nbgrader 0.9.6 allows (3.11)
    version = (binder / "runtime.txt").read_text().strip().removeprefix("python-")
    assert tuple(int(x) for x in version.split(".")) >= (3, 11)
    for script in ("start", "postBuild"):
        assert os.access(binder / script, os.X_OK), script
    done = subprocess.run(["bash", str(binder / "start"), "bash", "-c",
                           "echo $JUPYTER_CONFIG_PATH"], capture_output=True, text=True,
                          env={"REPO_DIR": str(ROOT), "PATH": os.environ["PATH"],
                               "JUPYTER_CONFIG_PATH": "/elsewhere"}, check=True)
    paths = done.stdout.strip().split(":")
    assert paths == [str(ROOT / "jupyter-config"), str(DEPLOY / "nbgrader"), "/elsewhere"]
    assert all(Path(p).is_dir() for p in paths[:2])


@pytest.mark.timeout(60)
def test_production_config_names_real_traits():
    """jupyterhub_config.py (one machine, for a class) loads, names a real authenticator and
    SystemdSpawner, and every setting it makes is a configurable trait of the class it names
    (a typo would be silently ignored by JupyterHub). Not started: there is no systemd here."""
    import importlib

    from traitlets.config.loader import PyFileConfigLoader

    config = PyFileConfigLoader("jupyterhub_config.py", path=str(DEPLOY)).load_config()
    classes = []
    for path in (config.JupyterHub.authenticator_class, config.JupyterHub.spawner_class):
        module, name = path.rsplit(".", 1)
        classes.append(getattr(importlib.import_module(module), name))
    assert [cls.__name__ for cls in classes] == ["LTI13Authenticator", "SystemdSpawner"]
    for cls in classes:  # its own section and those of its base classes (Spawner ...)
        for base in cls.__mro__:
            if base.__name__ in config:
                unknown = set(config[base.__name__]) - set(cls.class_trait_names(config=True))
                assert not unknown, (base.__name__, unknown)
    assert config.SystemdSpawner.dynamic_users is True  # a Unix user per student
    assert config.SystemdSpawner.mem_limit and config.SystemdSpawner.cpu_limit > 0
    assert config.JupyterHub.services[0]["name"] == "idle-culler"
    env = config.Spawner.environment
    assert str(ROOT / "jupyter-config") in env["JUPYTER_CONFIG_PATH"].split(os.pathsep)
