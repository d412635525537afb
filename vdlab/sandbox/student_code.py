"""Running a student's function for them: the one place vdlab calls student code.

    value = run_student(solve, values, limit=2.0, what="Your pendulum_eom")

Whatever the function does, the caller gets back its value or an ordinary
Exception to explain: its own Exceptions pass through unchanged; everything
that would otherwise stop the notebook becomes a StudentCodeError whose
message says what the student's code did:

* ``sys.exit()``, ``exit()``, ``quit()``, ``raise SystemExit``: SystemExit would
  end a script, and in a Jupyter kernel ``exit()`` shuts the kernel down (every
  variable lost) once the cell or the slider's callback returns;
* ``raise KeyboardInterrupt`` and other BaseExceptions (a real Interrupt
  pressed while the code runs still interrupts, as the user wants);
* running past ``limit`` seconds (vdlab.sandbox.timelimit: it cannot be swallowed);
* RecursionError: the function calls itself without end.

A time limit of code around this call (an explorer's around a check, say)
still passes through as StudentCodeTimeout: its owner reports it.

What the code may change for the whole process is put back afterwards: sys.stdout
and sys.stderr (``sys.stdout = None`` would lose every later print) and the recursion
limit; a child process it made with os.fork() ends there, instead of returning into
the caller's code as a second copy of the notebook; a thread it started and left
running is stopped, and that is its error. What it prints reaches the page
up to MAX_PRINT characters per call, then a note of how much more was not shown (an
explorer's equation of motion that prints is called thousands of times per frame).
"""

from __future__ import annotations

import contextlib
import gc
import inspect
import linecache
import os
import re
import signal
import sys
import threading
from collections.abc import Callable, Iterator

from vdlab.sandbox.timelimit import StudentCodeTimeout, is_library_code, raise_in_thread, time_limit

__all__ = ["TIME_LIMIT", "StudentCodeError", "StudentCodeTimeout", "raised", "run_student",
           "student_line"]

TIME_LIMIT = 2.0  # [s] the usual limit for one call
MAX_PRINT = 10_000  # [characters] of what one call prints (each of stdout, stderr) shown


class StudentCodeError(Exception):
    """Student code did something that must not reach the notebook; ``str()`` says what.

    ``what`` names the code ("Your pendulum_eom"), ``original`` is what it raised
    (SystemExit, KeyboardInterrupt, StudentCodeTimeout, RecursionError, ...).
    """

    def __init__(self, message: str, what: str, original: BaseException) -> None:
        super().__init__(message)
        self.what, self.original = what, original


def run_student(fn: Callable, *args, limit: float = TIME_LIMIT, what: str = "Your function",
                **kwargs):
    """``fn(*args, **kwargs)`` under a time limit of ``limit`` [s]: its value, or a
    StudentCodeError (an Exception) for anything that is not an ordinary Exception."""
    interrupted = _Interrupt()
    before = {thread.ident for thread in threading.enumerate()}
    try:
        with _left_as_found(), _capped_prints(), _no_kernel_exit(), interrupted.noted(), \
                _collector_waits(), time_limit(limit, what):
            value = fn(*args, **kwargs)
            _checkpoint()  # a late time limit's exception arrives here, in the block
        _no_threads_left(before, what)
        return value
    except StudentCodeTimeout as error:
        if error.limiter is not None and error.limiter.running:
            raise  # an outer limit's: its owner reports it
        raise StudentCodeError(_timeout_message(error, what), what, error) from None
    except RecursionError as error:
        raise StudentCodeError(_message(what, error), what, error) from None
    except Exception:
        raise
    except BaseException as error:  # SystemExit, KeyboardInterrupt, ...
        if isinstance(error, KeyboardInterrupt) and interrupted.pressed:
            raise  # the Interrupt button (or Ctrl-C): the user wants to stop
        raise StudentCodeError(_message(what, error), what, error) from None


class _LeftRunning(BaseException):
    """Raised in a thread the student's code started and left running: it ends it."""


def _no_threads_left(before: set[int | None], what: str) -> None:
    """Stop the threads of the student's own code that it started and left running, and
    say so (a library's thread, a pool's worker, is left alone)."""
    left = [thread for thread in threading.enumerate()
            if thread.ident not in before and thread.is_alive() and _students(thread)]
    if not left:
        return
    hook = threading.excepthook
    threading.excepthook = _quiet_stop(hook)  # (no traceback for the stop on the page)
    try:
        for thread in left:
            raise_in_thread(thread.ident, _LeftRunning)
        for thread in left:
            thread.join(1.0)
    finally:
        threading.excepthook = hook
    running = [thread.name for thread in left if thread.is_alive()]
    names = ", ".join(thread.name for thread in left)
    still = (f" (it could not stop {', '.join(running)}: inside a long call such as a sleep, "
             "it ends when that call returns)" if running else "")
    raise StudentCodeError(
        f"{what} started a thread ({names}) and returned while it was still running: vdlab "
        f"stopped it{still}. A function should do its work and return its result; a thread "
        "it leaves behind goes on running in the kernel, unseen.", what,
        RuntimeError("a thread left running"))


def _quiet_stop(hook: Callable) -> Callable:
    def excepthook(args) -> None:
        if args.exc_type is not _LeftRunning:
            hook(args)
    return excepthook


def _students(thread: threading.Thread) -> bool:
    """Whether the thread runs the student's code (its target, or its class's run)."""
    run = getattr(thread, "_target", None) or type(thread).run
    code = getattr(run, "__code__", None)
    return code is not None and not is_library_code(code.co_filename)


def _checkpoint() -> None:
    """Nothing: calling it lets CPython deliver an exception the watchdog sent (at the
    start of a function) while still inside the time limit, not in its clean-up."""


def _timeout_message(error: StudentCodeTimeout, what: str) -> str:
    if error.what != what:  # a limit the student's code set itself, already over
        return str(error)
    swallowed = error.limiter is not None and error.limiter.raised > 1
    return str(error) + (" It caught the time limit's exception (with `except:` or "
                         "`except BaseException:`?) and went on, so it was stopped again."
                         if swallowed else "")


def _message(what: str, error: BaseException) -> str:
    line = student_line(error)
    where = f" in the line `{line}`" if line else ""
    if isinstance(error, _ExitCalled):
        return (f"{what} called exit(){where}. In Jupyter that would shut the kernel down "
                "(every variable lost), so it was stopped here. A function should "
                "return its result instead.")
    if isinstance(error, SystemExit):
        return (f"{what} called sys.exit() or exit() (SystemExit{_args(error)}){where}. "
                "That would stop the notebook, so it was stopped here. A function "
                "should return its result instead (or raise ValueError for bad inputs).")
    if isinstance(error, KeyboardInterrupt):
        return (f"{what} raised KeyboardInterrupt{where}, which only the Interrupt button "
                "should raise; it was stopped there. Raise ValueError for bad inputs.")
    if isinstance(error, RecursionError):
        return (f"{what} calls itself again and again without end{where} (RecursionError: "
                "maximum recursion depth exceeded). Does it call itself where it should "
                "call another function?")
    return raised(what, error)


def raised(what: str, error: BaseException) -> str:
    """"Your eom raised KeyError: 'omega' in the line `...`.": what the student's code
    raised, and in which of its lines."""
    line = student_line(error)
    where = f" in the line `{line}`" if line else ""
    return f"{what} raised {type(error).__name__}{_args(error)}{where}."


def _args(error: BaseException) -> str:
    return f": {error}" if str(error) else ""


def has_placeholder(func: Callable) -> bool:
    """True if the function's code still has a `... # YOUR CODE HERE` line in it. (A
    function that lives in another process says so itself, as ``vdlab_placeholder``.)"""
    if hasattr(func, "vdlab_placeholder"):
        return bool(func.vdlab_placeholder)
    try:
        source = inspect.getsource(func)
    except (OSError, TypeError):
        return False
    return "YOUR CODE HERE" in source or bool(re.search(r"=\s*\.\.\.\s*(#|$)", source, re.M))


def student_line(error: BaseException) -> str | None:
    """The innermost line of the student's code in the error's traceback (also in a
    notebook cell); library frames are skipped. Only that one line is read. (An error
    rebuilt from another process carries its line as ``vdlab_line``.)"""
    if hasattr(error, "vdlab_line"):
        return error.vdlab_line or None
    entries = []
    tb = error.__traceback__
    while tb is not None:
        entries.append(tb)
        tb = tb.tb_next
    for tb in reversed(entries):
        filename = tb.tb_frame.f_code.co_filename
        if is_library_code(filename) or tb.tb_frame.f_globals.get("__name__") == __name__:
            continue
        linecache.lazycache(filename, tb.tb_frame.f_globals)  # as traceback does
        line = linecache.getline(filename, tb.tb_lineno or 0).strip()
        return (line if len(line) <= 100 else line[:99] + "…") or None
    return None


@contextlib.contextmanager
def _left_as_found() -> Iterator[None]:
    """The process as the student's code found it (see the module's docstring)."""
    pid = os.getpid()
    out, err, depth = sys.stdout, sys.stderr, sys.getrecursionlimit()
    try:
        yield
    finally:
        if os.getpid() != pid:  # a child of os.fork(): it must not run the caller's code
            os._exit(0)
        sys.stdout, sys.stderr = out, err
        if sys.getrecursionlimit() != depth:
            sys.setrecursionlimit(depth)


class _Capped:
    """A stream that passes on the first MAX_PRINT characters written to it and counts
    the rest (everything else, as the stream it wraps)."""

    def __init__(self, stream) -> None:
        self.stream, self.room, self.hidden = stream, MAX_PRINT, 0

    def write(self, text: str) -> int:
        shown = text[:max(self.room, 0)]
        self.room -= len(shown)
        self.hidden += len(text) - len(shown)
        if shown:
            self.stream.write(shown)
        return len(text)

    def __getattr__(self, name: str):
        return getattr(self.stream, name)


@contextlib.contextmanager
def _capped_prints() -> Iterator[None]:
    """What the code prints, cut after MAX_PRINT characters with a note of the rest."""
    streams = {name: getattr(sys, name) for name in ("stdout", "stderr")}
    capped = {name: _Capped(s) for name, s in streams.items() if s is not None}
    for name, stream in capped.items():
        setattr(sys, name, stream)
    try:
        yield
    finally:
        for name, stream in capped.items():
            setattr(sys, name, streams[name])
            if stream.hidden:
                streams[name].write(f"\n… {stream.hidden:,} more characters printed by the "
                                    f"student's code not shown (vdlab shows {MAX_PRINT:,} "
                                    "per call).\n")


@contextlib.contextmanager
def _collector_waits() -> Iterator[None]:
    """Python's cycle collector runs the finalizers of any garbage in whatever frame is
    running. In the student's code that can be the deepest point of a recursion, where a
    finalizer cannot even start ("Exception ignored", its clean-up skipped), or under the
    time limit: so the collector waits until the student's code has returned."""
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_on:
            gc.enable()


class _ExitCalled(SystemExit):
    """What IPython's exit() and quit() raise while student code runs."""


def _raise_exit(*_args, **_kwargs) -> None:
    raise _ExitCalled("exit()")


@contextlib.contextmanager
def _no_kernel_exit() -> Iterator[None]:
    """In IPython, exit() raises nothing: it asks the kernel to shut down when the cell
    ends. While student code runs, make it raise SystemExit instead, which is caught."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    if shell is None or not hasattr(shell, "ask_exit"):
        yield
        return
    shell.ask_exit = _raise_exit  # (an attribute of the instance hides the method)
    try:
        yield
    finally:
        del shell.ask_exit


class _Interrupt:
    """Tells the Interrupt button (a real SIGINT) from a KeyboardInterrupt the code raises."""

    def __init__(self) -> None:
        self.pressed = False

    def _on_sigint(self, signum, frame) -> None:
        self.pressed = True
        signal.default_int_handler(signum, frame)  # raises KeyboardInterrupt

    @contextlib.contextmanager
    def noted(self) -> Iterator[None]:
        watch = (threading.current_thread() is threading.main_thread()
                 and signal.getsignal(signal.SIGINT) is signal.default_int_handler)
        if watch:
            signal.signal(signal.SIGINT, self._on_sigint)
        try:
            yield
        finally:
            if watch:
                signal.signal(signal.SIGINT, signal.default_int_handler)
