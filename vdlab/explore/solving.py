"""Solving: the model's functions (perhaps a student's) run through
vdlab.sandbox.student_code.run_student, so that whatever one does (an error, exit(), an
endless loop) the figure says which and what, and the kernel runs on. (The numerical
solve paths a model's solve may use are vdlab.explore.solve's.)
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from vdlab import _validate
from vdlab.explore.spec import Panel
from vdlab.sandbox.student_code import StudentCodeError, raised, run_student

__all__ = ["Solving"]


def _name(function: Callable) -> str:
    return getattr(function, "__name__", type(function).__name__)


def _call_model(function: Callable, *args, what: str, limit: float) -> tuple[object, str | None]:
    """(the value, None), or (None, what went wrong) for one of a model's own functions
    (``summary``, ``disabled``, a custom panel's update): each may be a student's, so
    whatever it does the explorer shows the message, naming ``what``, and goes on."""
    try:
        return run_student(function, *args, limit=limit, what=what), None
    except StudentCodeError as problem:
        return None, str(problem)
    except Exception as problem:  # (run_student turns everything else into one)
        return None, raised(what, problem)


def _explain(problem: Exception) -> str:
    text = str(problem) or type(problem).__name__
    if isinstance(problem, ValueError) and "read-only" in text:
        return _validate.ALIASING_MESSAGE  # numpy's words for a write into z
    plain = ValueError | TypeError | RuntimeError | StudentCodeError
    return text if isinstance(problem, plain) else \
        f"{type(problem).__name__}: {text}"


class Solving:
    """The solve of an Explorer (vdlab.explore.engine) and its model's other functions:
    ``disabled``, ``summary`` and custom panels. Each call gets ``self._time_limit``
    (vdlab.explore.engine.TIME_LIMIT, read at the call)."""

    def _setup_custom(self, ax, panel: Panel) -> Callable[[dict | None, bool], str | None]:
        """A custom panel (perhaps a student's): set up now, where an error reaches the
        cell; its update runs under run_student and gives back what went wrong, if anything."""
        name = _name(panel.custom)
        what = f"The custom panel function {name}(ax) of Panel({panel.ylabel!r})"
        update = run_student(panel.custom, ax, limit=self._time_limit, what=what)
        if not callable(update):
            raise TypeError(f"{what} must return its update(result, autoscale) function, "
                            f"got {update!r}")
        what = f"The update(result, autoscale) function {_name(update)} that {name}(ax) returned"

        def checked(result: dict | None, autoscale: bool) -> str | None:
            if result is None:
                return None
            return _call_model(update, result, autoscale, what=what,
                               limit=self._time_limit)[1]
        return checked

    def _solve(self, values: dict) -> tuple[dict | None, str | None, str, dict[str, str]]:
        """The model's result for ``values`` (or the error that stopped it), its summary
        and the controls that do not apply (name -> reason).

        Each of the model's functions may be a student's code: whatever one does (an
        error, exit(), an endless loop), the figure says which and what, and the kernel
        runs on."""
        off, error = self._disabled(values)
        if error is not None:
            return None, error, "", {}
        try:
            result = run_student(self.model.solve, values, limit=self._time_limit,
                                 what=self.model.what)
        except Exception as problem:  # (run_student turns everything else into one)
            return None, _explain(problem), "", off
        summary, error = self._summary(values, result)
        if error is not None:
            return None, error, "", off
        return result, None, summary, off

    def _disabled(self, values: dict) -> tuple[dict[str, str], str | None]:
        disabled = self.model.disabled
        if disabled is None:
            return {}, None
        what = f"The model's disabled function {_name(disabled)}(values)"
        off, error = _call_model(disabled, values, what=what, limit=self._time_limit)
        if error is None and not (isinstance(off, Mapping) and all(
                isinstance(n, str) and isinstance(r, str) for n, r in off.items())):
            off, error = None, (f"{what} must return a dict {{control name: reason}} of "
                                f"strs (empty if every control applies), got {off!r}")
        return dict(off or {}), error

    def _summary(self, values: dict, result: dict) -> tuple[str, str | None]:
        summary = self.model.summary
        if summary is None:
            return "", None
        what = f"The model's summary function {_name(summary)}(values, result)"
        line, error = _call_model(summary, values, result, what=what,
                                  limit=self._time_limit)
        if error is None and not isinstance(line, str):
            line, error = None, f"{what} must return a str (one line of HTML), got {line!r}"
        return line or "", error

    @property
    def summary(self) -> str:
        """The HTML line above the figure: the model's summary of the current result."""
        return self.canvas.summary
