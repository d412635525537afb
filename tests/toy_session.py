"""The toy session's exercise spec, for tests that register it in this process.

The toy itself is tests/toy_session/: the six files a new session adds, which
tests/test_new_session.py installs into a copy of the repository. Here vdlab has no
``vdlab.spring``, so the spec module is run with the toy's physics module standing in
for it, and what it registered is unregistered again: test_exercise_specs.py registers
EXERCISE itself, test by test.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from vdlab.exercises import unregister

TOY = Path(__file__).parent / "toy_session"


def _run(name: str, relative: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, TOY / relative)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


physics = _run("toy_spring", "vdlab/spring.py")
sys.modules["vdlab.spring"] = physics  # what the spec module imports
try:
    _spec = _run("toy_session4_spring", "vdlab/exercises/session4_spring.py")
finally:
    del sys.modules["vdlab.spring"]
EXERCISE = _spec.SPRING_MASS_EOM
unregister(EXERCISE.name)
PARAMETERS = physics.PARAMETERS
spring_mass_eom = physics.spring_mass_eom
