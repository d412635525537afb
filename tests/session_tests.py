"""Each session's own tests, in tests/sessions/<name>/, found through vdlab's registry.

A session's folder holds its physics tests (``test_*.py``, which pytest collects) and
``corpus.py``: the answers students write, right and wrong (``CORPUS``), the
notebook's key answers (``KEY_ANSWERS``, ``check_key_answers``) and, for every numeric
answer its exercise module registers, the right values from an independent source
(``INDEPENDENT``). The registry-driven tests read them here, by session name
(vdlab.sessions.SESSIONS), never from a list of their own.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from vdlab.sessions import SESSIONS

FOLDER = Path(__file__).parent / "sessions"


def corpus(name: str) -> ModuleType:
    """tests/sessions/<name>/corpus.py, imported once (as the module ``corpus_<name>``)."""
    module_name = f"corpus_{name}"
    if module_name not in sys.modules:
        path = FOLDER / name / "corpus.py"
        spec = importlib.util.spec_from_file_location(module_name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[module_name]
            raise
    return sys.modules[module_name]


def corpora() -> dict[str, ModuleType]:
    """Every session's corpus, by session name, in the sessions' order."""
    return {name: corpus(name) for name in SESSIONS}


def session_of_notebook(notebook: str) -> str | None:
    """The name of the session whose solution notebook is ``notebook`` (a file name)."""
    return next((name for name, s in SESSIONS.items() if s.notebook == notebook), None)
