"""The kernel of sealed grading: ipykernel, started only once vdlab's answers are gone.

nbgrader starts it through the kernel spec that sealed grading writes (its argv is
``python -m vdlab.grading.sealed_kernel -f {connection_file}``). Before the kernel
serves its first cell:

1. each session's modules are imported and sealed, except the ones the handout gives
   (``Session.given``, e.g. the roads): their functions and classes become stand-ins
   that say "not available while grading" (vdlab/sandbox/seal.py); vdlab's engines
   (the solver, the plots, ...) are not: they hold no answer;
2. the exercise specs keep nothing that computes an answer, and ``check``,
   ``check_answer`` and ``use_or_reference`` ask the judge at ``$VDLAB_JUDGE``;
3. if any function of a sealed file is still alive anywhere, the kernel refuses to
   start (the submission's grading then fails; no point is given by mistake);
4. the audit hook is installed: no reading of the sessions' files, the solutions, the
   course (``$VDLAB_SEALED_DENY``: its source notebooks, gradebook, other students'
   folders) or other processes; writing only in the student's folder and
   ``$VDLAB_SEALED_TMP``.

The kernel also skips work no grade or feedback needs (``spare_work``): tracebacks are
formatted without colours, each figure is drawn once, and the process ends without
tearing its modules down.
"""

# vdlab extra: grading
from __future__ import annotations

import importlib
import linecache
import os
import pkgutil
import sys
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

import vdlab
from vdlab import exercises, sessions
from vdlab.sandbox import seal

if TYPE_CHECKING:
    from IPython.core.interactiveshell import InteractiveShell

JUDGE = "VDLAB_JUDGE"  # where the judge listens (a Unix socket)
DENY = "VDLAB_SEALED_DENY"  # folders the student's code may not read (os.pathsep-separated)
TMP = "VDLAB_SEALED_TMP"  # the one folder besides the student's own it may write in
FAILURE = "sealed-kernel-failed.txt"  # in $VDLAB_SEALED_TMP: why the kernel could not start
ENGINES = ("exercises", "explore", "animate", "plots", "figures")  # imported before sealing


def sealed_module_names() -> list[str]:
    """Every module of every session folder except its record and the modules the handout
    gives (Session.given)."""
    names = []
    for session, folder in zip(sessions.SESSIONS.values(), _session_folders(), strict=True):
        for info in pkgutil.iter_modules([str(folder)]):
            if info.name not in session.given:
                names.append(session.module(info.name))
    return names


def given_functions() -> list[str]:
    """The single functions the handout gives in sealed modules ("module.function")."""
    return [session.module(entry) for session in sessions.SESSIONS.values()
            for entry in session.given if "." in entry]


def _session_folders() -> list[Path]:
    return [Path(importlib.import_module(f"vdlab.sessions.{name}").__file__).resolve().parent
            for name in sessions.SESSIONS]


def denied_folders() -> list[str]:
    """The sessions' folders (vdlab's engines stay readable: they hold no answer); in a
    checkout, every entry of the repository but vdlab's package and this Python (the
    solutions, the tests, .git); the course's folders from $VDLAB_SEALED_DENY; Jupyter's
    runtime folder (other kernels' connection files)."""
    from jupyter_core.paths import jupyter_runtime_dir

    package = Path(vdlab.__file__).resolve().parent
    deny = [*map(str, _session_folders()), jupyter_runtime_dir()]
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file():
        keep = [package, *(Path(p).resolve() for p in (sys.prefix, sys.executable))]
        deny += [str(entry) for entry in checkout.iterdir()
                 if not any(p == entry or entry in p.parents for p in keep)]
    deny += [p for p in os.environ.get(DENY, "").split(os.pathsep) if p]
    return deny


def seal_this_process(judge: str) -> None:
    """Steps 1-3 above; raises RuntimeError if a sealed function is still reachable."""
    for part in ENGINES:  # first, in the order a notebook imports them (the engines build
        importlib.import_module(f"vdlab.{part}")  # their registries from the sessions)
    seal.seal_modules(sealed_module_names(), keep=given_functions())
    exercises.seal_for_grading(judge, seal.stand_in)
    seal.clean_modules("vdlab")
    linecache.clearcache()  # (a warning or traceback while importing may have read a source)
    alive = seal.leftovers()
    if alive:
        raise RuntimeError("vdlab could not seal the grading kernel: still reachable: "
                           + ", ".join(alive))


def _show_figures() -> None:
    """matplotlib's inline backend shows (and closes) the cell's figures now: run before
    pyplot's own post-execute hook, which would otherwise draw each one once more first."""
    inline = sys.modules.get("matplotlib_inline.backend_inline")
    if inline is not None:  # (it does nothing when no figure of the inline backend changed)
        inline.flush_figures()


def spare_work(shell: InteractiveShell) -> None:
    """Skip the kernel's work that changes no output a grade or the feedback reads.

    * Tracebacks without colours: IPython colours each traceback's source with pygments
      (about 40 ms each, and a graded notebook has a dozen "not available while grading"
      ones, each formatted twice); the words and lines are the same.
    * Each figure drawn once: after a cell, pyplot draws every changed figure and then the
      inline backend draws it again for its PNG. Registered now, before any cell's
      ``%matplotlib inline`` registers those two hooks, ``_show_figures`` runs first, so
      pyplot finds the figures already shown and closed.
    """
    shell.colors = "nocolor"
    shell.events.register("post_execute", _show_figures)


def main() -> None:
    from ipykernel.kernelapp import IPKernelApp
    from IPython.paths import get_ipython_dir

    judge = os.environ[JUDGE]
    try:
        seal_this_process(judge)
    except BaseException:  # the grader says why no notebook could run (sealed.FAILURE)
        Path(os.environ[TMP], FAILURE).write_text(traceback.format_exc(), encoding="utf-8")
        raise
    app = IPKernelApp.instance()
    app.initialize(sys.argv[1:])
    spare_work(app.shell)
    writable = [p for p in (os.environ.get(TMP), get_ipython_dir()) if p]
    seal.guard(deny=denied_folders(), writable=writable, inside=[os.getcwd()],
               connect=[judge])
    app.start()
    # shut down: every reply is sent. Tearing down the modules of a 100 MB process (numpy,
    # scipy, matplotlib) would cost almost a CPU-second and write nothing anyone reads.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


if __name__ == "__main__":
    main()
