"""Sealed: a process in which vdlab's answers do not exist (the kernel of sealed grading).

While a submission is graded, what counts is the student's own code. Two things make
that so in the kernel that runs it, before any of its cells:

1. ``seal_modules``: every function and class of the sealed modules (each session's
   physics, exercises, explorer, ... except what the handout gives, such as the roads)
   is replaced, in its module, by a stand-in with the same name and signature that
   raises ``NotAvailableWhileGrading``. The originals are then garbage: ``leftovers``
   checks that not one function of those files is still alive anywhere, so no path
   (an alias, a cache, a thread, a profile hook) can reach one.
2. ``guard``: an audit hook (PEP 578, which Python code cannot remove) refuses what
   would bring them back or reach the instructor's files: reading the sealed source
   (or anything in the denied folders: vdlab's own files, the solutions, the course
   with its source notebooks and gradebook), writing outside the student's folder and
   the temporary folder, starting processes, ``ctypes`` and the garbage collector's
   object lists.

The kernel's checks go to the judge in the grader's process (vdlab/grading/judge.py),
where the references are, so the verdicts never depend on code the student can reach.
No module here knows a session: the caller names the modules.
"""

from __future__ import annotations

import functools
import gc
import importlib
import inspect
import os
import sys
import threading
import types
from collections.abc import Callable, Iterable

__all__ = ["NotAvailableWhileGrading", "clean_modules", "guard", "leftovers", "seal_modules",
           "stand_in"]


class NotAvailableWhileGrading(RuntimeError):
    """vdlab's ready-made work was asked for in a grading run."""


def _refusal(name: str) -> str:
    return (f"{name} is not available while grading: this exercise asks for your own work, "
            "so vdlab's ready-made functions and answers are switched off in the grading run. "
            "Use the functions you wrote in this notebook.")


_STAND_INS: dict[int, Callable] = {}  # id(original) -> its stand-in (one per original)


def stand_in(original: Callable) -> Callable:
    """A function that looks like ``original`` (name, module, signature) and refuses."""
    if id(original) in _STAND_INS or getattr(original, "vdlab_stand_in", False):
        return _STAND_INS.get(id(original), original)
    name = getattr(original, "__name__", type(original).__name__)
    module = getattr(original, "__module__", None) or ""
    shown = f"vdlab's {name}" if not module.startswith("vdlab") else \
        f"{module.replace('.sessions', '').rsplit('.', 1)[0]}.{name}"

    def refuse(*args, **kwargs):
        raise NotAvailableWhileGrading(_refusal(shown))

    refuse.__name__ = refuse.__qualname__ = name
    refuse.__module__ = module
    refuse.__doc__ = _refusal(shown)
    refuse.vdlab_stand_in = True
    try:
        signature = inspect.signature(original)
        refuse.__signature__ = signature.replace(parameters=[
            p.replace(default=_clean(p.default)) for p in signature.parameters.values()])
    except (TypeError, ValueError):
        pass
    _STAND_INS[id(original)] = refuse
    return refuse


_SEALED_FILES: set[str] = set()
_IN_SEALED_FILE: dict[str, bool] = {}  # a file name as code objects give it -> sealed?


def _sealed_file(name: str) -> bool:
    if name not in _IN_SEALED_FILE:
        _IN_SEALED_FILE[name] = os.path.realpath(name) in _SEALED_FILES
    return _IN_SEALED_FILE[name]


def _is_sealed(value: object) -> bool:
    """A function, method, class or partial whose code is in one of the sealed files."""
    if isinstance(value, functools.partial):
        return _is_sealed(value.func)
    if isinstance(value, type):
        module = sys.modules.get(getattr(value, "__module__", "") or "")
        name = getattr(module, "__file__", None)
        return bool(name) and _sealed_file(name)
    try:
        value = getattr(value, "__wrapped__", value)
        code = getattr(getattr(value, "__func__", value), "__code__", None)
    except Exception:  # (an object whose attributes raise: not a function)
        return False
    return isinstance(code, types.CodeType) and _sealed_file(code.co_filename)


class _Withheld:
    """What is left of an object that holds sealed code (a spec, a model): nothing."""

    vdlab_stand_in = True

    def __init__(self, name: str) -> None:
        object.__setattr__(self, "_name", name)

    def __getattr__(self, attribute: str):
        name = object.__getattribute__(self, "_name")
        raise NotAvailableWhileGrading(_refusal(f"vdlab's {name}"))

    def __repr__(self) -> str:
        return f"<{object.__getattribute__(self, '_name')}: withheld while grading>"


_NAMESPACES: set[int] = set()  # id() of the modules' namespaces, while _clean_namespaces runs


def _reaches_sealed(value: object, budget: int = 5000) -> bool:
    """True if sealed code can be reached from ``value`` (through what it refers to)."""
    todo, seen = [value], set()
    namespaces = _NAMESPACES
    while todo and len(seen) < budget:
        thing = todo.pop()
        if id(thing) in seen or id(thing) in namespaces or id(thing) in _KEPT or isinstance(
                thing, types.ModuleType) or getattr(thing, "vdlab_stand_in", False):
            continue  # (a module's namespace is cleaned as a module, not through a function)
        seen.add(id(thing))
        if _is_sealed(thing):
            return True
        if not isinstance(thing, type):
            todo.extend(gc.get_referents(thing))
    return False


def _clean(value: object, depth: int = 0) -> object:
    """``value`` with every sealed callable in it (also inside tuples, lists, dicts)
    replaced by its stand-in, caches emptied, and anything else that holds sealed code
    (an instance of a sealed class, a spec, a model) withheld."""
    if getattr(value, "vdlab_stand_in", False) or isinstance(value, types.ModuleType) or (
            id(value) in _KEPT):
        return value
    if _is_sealed(value):
        return stand_in(value)
    if hasattr(value, "cache_clear") and callable(value):  # functools.cache: forget
        value.cache_clear()
    if depth < 4 and type(value) in (tuple, list):
        return type(value)(_clean(v, depth + 1) for v in value)
    if depth < 4 and type(value) is dict:
        for key in list(value):
            value[key] = _clean(value[key], depth + 1)
        return value
    if not _reaches_sealed(value):
        return value
    name = getattr(value, "__name__", type(value).__name__)
    return stand_in(value) if callable(value) else _Withheld(name)


_KEPT: set[int] = set()  # id() of the functions kept (given by the handout)


def seal_modules(names: Iterable[str], keep: Iterable[str] = ()) -> list[str]:
    """Import the modules ``names`` and replace each sealed thing in them (see _clean) by a
    stand-in, except the functions ``keep`` names ("module.function", which the handout
    gives: they keep working, on what the student passes them); returns the files sealed
    (what ``leftovers`` and ``guard`` watch)."""
    for dotted in keep:
        module, _, name = dotted.rpartition(".")
        _KEPT.add(id(getattr(importlib.import_module(module), name)))
    modules = [importlib.import_module(n) for n in names]
    _IN_SEALED_FILE.clear()
    for module in modules:
        _SEALED_FILES.add(os.path.realpath(module.__file__))
        cached = getattr(module, "__cached__", None)
        if cached:
            _SEALED_FILES.add(os.path.realpath(cached))
    _clean_namespaces(modules)
    return sorted(_SEALED_FILES)


def clean_modules(prefix: str) -> None:
    """Clean the namespaces of every module named ``prefix`` or ``prefix.*`` (the engines'
    registries and caches, the package's cached names) as ``seal_modules`` cleaned the
    sealed ones."""
    _clean_namespaces([module for name, module in list(sys.modules.items())
                       if module is not None and name != __name__
                       and (name == prefix or name.startswith(prefix + "."))])


def _clean_namespaces(modules: Iterable[types.ModuleType]) -> None:
    """Each module's public and private names through _clean; the search for sealed code
    knows every module's namespace meanwhile, so it does not walk into one."""
    _NAMESPACES.update(id(vars(m)) for m in list(sys.modules.values()) if m is not None)
    try:
        for module in modules:
            for key, value in list(vars(module).items()):
                if not key.startswith("__"):
                    setattr(module, key, _clean(value))
    finally:
        _NAMESPACES.clear()


def leftovers() -> list[str]:
    """The functions and classes of the sealed files still alive after a collection."""
    gc.collect()
    alive = []
    for thing in gc.get_objects():
        if isinstance(thing, types.FunctionType | type) and not getattr(
                thing, "vdlab_stand_in", False) and id(thing) not in _KEPT and _is_sealed(thing):
            alive.append(f"{thing.__module__}.{thing.__qualname__}")
    return sorted(set(alive))


# --------------------------------------------------------------------------------------
# The audit hook
# --------------------------------------------------------------------------------------

_REFUSED_EVENTS = ("ctypes.", "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn",
                   "os.spawn", "os.fork", "os.forkpty", "pty.spawn", "gc.get_objects",
                   "gc.get_referrers", "gc.get_referents", "code.__new__", "os.kill",
                   "os.killpg", "socket.connect")
_WRITE_EVENTS = ("os.remove", "os.rename", "os.rmdir", "os.mkdir", "os.chmod", "os.chown",
                 "os.link", "os.symlink", "os.truncate", "os.utime", "os.setxattr",
                 "os.removexattr", "shutil.rmtree", "shutil.move", "shutil.copyfile",
                 "shutil.copytree", "os.chflags", "os.lchmod", "os.lchown")
_READ_EVENTS = ("os.listdir", "os.scandir", "glob.glob", "os.chdir", "sqlite3.connect",
                "shutil.copyfile", "shutil.copytree", "os.getxattr", "os.listxattr")
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_APPEND | os.O_CREAT | os.O_TRUNC


def _within(path: str, roots: Iterable[str]) -> bool:
    return any(path == r or path.startswith(r.rstrip(os.sep) + os.sep) for r in roots)


def guard(deny: Iterable[str], writable: Iterable[str], inside: Iterable[str] = (),
          connect: Iterable[str] = ()) -> None:
    """Install the audit hook: no reading in ``deny`` (nor in the sealed files, nor in
    another process's /proc entry), except in ``inside`` (the student's own folder,
    which may lie in a denied one); writing only in ``writable`` and ``inside``; Unix
    sockets only to ``connect`` (the judge); no processes, no signals to others, no
    ctypes, no gc object lists. Permanent: Python code cannot remove an audit hook."""
    connect = frozenset(str(a) for a in connect)
    deny = tuple(os.path.realpath(p) for p in deny)
    inside = tuple(os.path.realpath(p) for p in inside)
    writable = tuple(os.path.realpath(p) for p in writable) + inside
    sealed = frozenset(_SEALED_FILES)
    pid = os.getpid()
    busy = threading.local()

    def where(path: object) -> str | None:
        if isinstance(path, int) or path is None:
            return None  # a file descriptor: opened (and checked) before
        try:
            text = os.fsdecode(os.fspath(path))
        except TypeError:
            return None
        return os.path.realpath(text)

    def readable(path: str) -> bool:
        if path in sealed:
            return False
        parts = path.split(os.sep)
        if len(parts) > 2 and parts[1] == "proc" and parts[2].isdigit() and int(parts[2]) != pid:
            return False
        return _within(path, inside) or not _within(path, deny)

    def hook(event: str, args: tuple) -> None:
        if getattr(busy, "on", False):
            return
        if event.startswith(_REFUSED_EVENTS):
            if event == "os.kill" and args[0] == pid:
                return  # (a signal to itself: an interrupt)
            if event == "socket.connect" and (not isinstance(args[1], str | bytes) or
                                              os.fsdecode(args[1]) in connect):
                return  # (the network, and the judge's socket; not another Unix socket)
            raise PermissionError(f"{event} is not allowed while grading")
        if event not in ("open", *_WRITE_EVENTS, *_READ_EVENTS):
            return
        busy.on = True
        try:
            path = where(args[0]) if args else None
            if path is None:
                return
            if event == "open":
                mode, flags = args[1], args[2] if len(args) > 2 else 0
                writes = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                    mode is None and isinstance(flags, int) and flags & _WRITE_FLAGS)
            else:
                writes = event in _WRITE_EVENTS
            if not readable(path) or (writes and not (
                    _within(path, writable) or path == os.devnull)):
                raise PermissionError(f"{path}: not available while grading")
            if event in ("shutil.copyfile", "shutil.copytree", "os.rename", "os.link",
                         "os.symlink", "shutil.move") and len(args) > 1:
                target = where(args[1])
                if target and not (_within(target, writable) and readable(target)):
                    raise PermissionError(f"{target}: not available while grading")
        finally:
            busy.on = False

    sys.addaudithook(hook)
