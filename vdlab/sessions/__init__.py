"""The course's sessions: each one folder here that declares itself once.

A session is a folder ``vdlab/sessions/<name>/`` whose ``__init__.py`` holds one
:class:`Session` record, ``SESSION``; the folder also holds the session's physics
(the equations, with their parameter tables), its exercise specs and its
explorer's model. The engines (``vdlab.exercises``, ``vdlab.explore``) know no
session: they read this registry, ``SESSIONS``, and import the modules its records
name. ``vdlab.<name>`` finds a session's physics module (``vdlab.pendulum``,
``vdlab.roads``) and ``vdlab.<function>`` its public functions
(``vdlab.pendulum_eom``), also through this registry.

Importing this registry imports each folder's ``__init__.py`` only: a record is
names, not modules, so ``import vdlab`` stays light (the physics of Session 3
needs SciPy; it is imported when first used).
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType, ModuleType

__all__ = ["SESSIONS", "Session", "find", "found", "names", "physics_modules", "table"]


@dataclass(frozen=True)
class Session:
    """One session of the course, as its folder declares it.

    number      its place in the handout (1, 2, ...); unique
    name        the folder's name, which is also the explorer's model name
                (``vdlab.explore.<name>()``, ``parameter_study("<name>", ...)``)
    title       what it is about, for people ("The damped pendulum")
    physics     the folder's modules with the equations, in the order ``vdlab.<function>``
                looks in them; each lists its public functions in ``__all__``
    exercises   the module of its exercise specs (it registers them when imported)
    explorer    the module of its explorer: ``<name>_model()`` gives its Model and
                ``<name>()`` the explorer, both callable with no arguments
    notebook    its solution notebook in notebooks/solutions/ (``NN_<...>.ipynb``)
    diagram     the module of its diagrams (``draw_...`` functions), if it has one: they
                are also ``vdlab.plots.draw_...``
    animation   the module of its animations (``..._animation`` functions), if it has
                one: they are also ``vdlab.animate.<...>_animation``
    given       what a student may use while graded, because the handout gives it:
                modules of the folder (``"roads"``) or single functions of one
                (``"pendulum.measured_period"``, a tool that measures the student's own
                run); sealed grading switches everything else off
                (vdlab/grading/sealed_kernel.py)
    """

    number: int
    name: str
    title: str
    physics: tuple[str, ...]
    notebook: str
    exercises: str = "exercises"
    explorer: str = "explorer"
    diagram: str | None = None
    animation: str | None = None
    given: tuple[str, ...] = ()

    def module(self, part: str) -> str:
        """The dotted name of one of the folder's modules: ``module("exercises")``."""
        return f"{__name__}.{self.name}.{part}"


def found(path: list[str], package_name: str) -> dict[str, Session]:
    """Every session folder of the package ``package_name`` (at ``path``) with its record,
    in the order of the session numbers; a folder with no record, a record named other
    than its folder or a number taken twice is refused, naming the folders."""
    found: dict[str, Session] = {}
    for info in pkgutil.iter_modules(path):
        if not info.ispkg:
            continue
        package = importlib.import_module(f"{package_name}.{info.name}")
        session = getattr(package, "SESSION", None)
        where = f"{package_name.replace('.', '/')}/{info.name}/__init__.py"
        if not isinstance(session, Session):
            raise TypeError(f"{where} must define SESSION = Session(...), got {session!r}")
        if session.name != info.name:
            raise ValueError(f"{where}: its session is named {session.name!r}, "
                             f"not {info.name!r} as its folder")
        twin = [s.name for s in found.values() if s.number == session.number]
        if twin:
            raise ValueError(f"{where}: Session {session.number} is already "
                             f"{twin[0]}'s: give each session its own number")
        found[session.name] = session
    return dict(sorted(found.items(), key=lambda item: item[1].number))


SESSIONS: Mapping[str, Session] = MappingProxyType(found(__path__, __name__))  # by number


def physics_modules() -> Iterator[tuple[str, ModuleType]]:
    """(short name, module) of every session's physics, imported as they are reached."""
    for session in SESSIONS.values():
        for part in session.physics:
            yield part, importlib.import_module(session.module(part))


def _modules(part: str) -> Iterator[ModuleType]:
    """The sessions' ``part`` modules ("diagram", "animation"), of those that have one."""
    for session in SESSIONS.values():
        if getattr(session, part) is not None:
            yield importlib.import_module(session.module(getattr(session, part)))


def find(part: str, name: str, where: str) -> object:
    """The function ``name`` from the sessions' ``part`` modules ("diagram", "animation"),
    for a module's ``__getattr__`` (``where``: its name, for the error)."""
    if not name.startswith("_"):  # (copy, pickle and IPython probe such names: none is ours)
        for module in _modules(part):
            if name in module.__all__:
                return getattr(module, name)
    raise AttributeError(f"module {where!r} has no attribute {name!r}")


def names(part: str) -> list[str]:
    """Every public name of the sessions' ``part`` modules (for ``__dir__``)."""
    return [name for module in _modules(part) for name in module.__all__]


def table() -> str:
    """The sessions as the README's Markdown table (``make student`` writes it there)."""
    rows = ["| session | what | its folder | its notebook |", "|---|---|---|---|"]
    rows += [f"| {s.number} | {s.title} | `vdlab/sessions/{s.name}/` | "
             f"`notebooks/solutions/{s.notebook}` |" for s in SESSIONS.values()]
    return "\n".join(rows) + "\n"
