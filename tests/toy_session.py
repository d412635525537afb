"""The toy session (a mass on a spring) for tests that use it in this process.

The toy itself is tests/toy_session/: the six files a new session adds, which
tests/test_new_session.py installs into a copy of the repository. Its parameter table
and physics live there only; tests read them from here.

In the repository vdlab has no ``vdlab.spring``, so the toy's physics module is run
from its file and the spec module with it standing in for ``vdlab.spring``; what the
spec registered is unregistered again (test_exercise_specs.py registers EXERCISE
itself, test by test). In test_new_session.py's copy, where the toy is installed, they
are vdlab's own: ``vdlab.spring`` and the registered exercise.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from vdlab import exercises

TOY = Path(__file__).parent / "toy_session"


def _run(name: str, relative: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, TOY / relative)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


if importlib.util.find_spec("vdlab.spring") is not None:  # installed (the copy)
    physics = importlib.import_module("vdlab.spring")
    EXERCISE = exercises.EXERCISES["spring_mass_eom"]
else:
    physics = _run("toy_spring", "vdlab/spring.py")
    sys.modules["vdlab.spring"] = physics  # what the spec module imports
    try:
        _spec = _run("toy_session4_spring", "vdlab/exercises/session4_spring.py")
    finally:
        del sys.modules["vdlab.spring"]
    EXERCISE = _spec.SPRING_MASS_EOM
    exercises.unregister(EXERCISE.name)
PARAMETERS = physics.PARAMETERS
spring_mass_eom = physics.spring_mass_eom
