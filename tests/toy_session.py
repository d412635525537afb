"""The toy session (a mass on a spring) for tests that use it in this process.

The toy itself is tests/toy_session/: the files a new session adds, at their paths in
the repository (one session folder vdlab/sessions/spring/, its notebook, its tests
folder tests/sessions/spring/), which tests/test_new_session.py installs into a copy of
the repository. Its parameter table and physics live there only; tests read them from
here: PARAMETERS, spring_mass_eom, EXERCISE (the spring_mass_eom spec) and physics (the
physics module).

In the repository vdlab has no session ``spring`` (vdlab.sessions.SESSIONS does not
list it), so the toy's physics module, vdlab/sessions/spring/spring.py, is run from its
file, and its exercises module, vdlab/sessions/spring/exercises.py, with it standing in
for ``vdlab.sessions.spring.spring`` (what the exercises module imports); the stand-in
is removed again afterwards, and what the exercises module registered is unregistered
(test_exercise_specs.py registers EXERCISE itself, test by test). In
test_new_session.py's copy, where the toy is installed, they are vdlab's own:
``vdlab.sessions.spring.spring`` and the registered exercise.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from vdlab import exercises
from vdlab.sessions import SESSIONS

TOY = Path(__file__).parent / "toy_session"
FOLDER = "vdlab/sessions/spring"  # the toy's session folder, in TOY as in the repository
PHYSICS = "vdlab.sessions.spring.spring"


def _run(name: str, relative: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, TOY / relative)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


if "spring" in SESSIONS:  # installed (the copy)
    physics = importlib.import_module(PHYSICS)
    EXERCISE = exercises.EXERCISES["spring_mass_eom"]
else:
    physics = _run("toy_spring", f"{FOLDER}/spring.py")
    sys.modules[PHYSICS] = physics  # what the exercises module imports
    try:
        _spec = _run("toy_spring_exercises", f"{FOLDER}/exercises.py")
    finally:
        del sys.modules[PHYSICS]
    EXERCISE = _spec.SPRING_MASS_EOM
    exercises.unregister(EXERCISE.name)
PARAMETERS = physics.PARAMETERS
spring_mass_eom = physics.spring_mass_eom
