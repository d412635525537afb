"""Exercise checkers: is my function right, and if not, which term is wrong?

In a notebook::

    from vdlab.exercises import check, check_answer, use_or_reference

    check("pendulum_eom", pendulum_eom)                  # a green ✓, or a red ✗ with a hint
    eom = use_or_reference("pendulum_eom", pendulum_eom)  # yours if it passes, else vdlab's
    check_answer("task3.2_stop", t_stop, x_stop)          # a number the notebook asks for

The exercises are the handout's functions (``EXERCISES`` lists them) and the
numeric answers the notebooks ask for (``ANSWERS``).

How a check works
    1. Your function is called at about 40 inputs: the handout's own check call and
       values, and random states, times and parameters from the parameter tables
       (always the same ones: the random generator has a fixed seed). It gets
       read-only arrays: writing into its input z stops it with an explanation.
       Whatever it does, the check returns a result: an error, a missing
       ``return``, a ``...`` still in the code, a loop that never ends (stopped
       after TIME_LIMIT seconds). Anything it prints is hidden.
    2. Its results are compared with vdlab's reference function.
    3. If they differ, the check looks for the mistake without telling you the
       answer: a known misconception (degrees, the small-angle approximation, the
       handout's errata), entries in the wrong order, the handout's numbers typed
       in instead of the inputs, and then, term by term, a wrong sign, a missing
       term, or a term that scales wrongly with a parameter ("should scale like
       1/(m·L²)"), and physical laws the answer breaks.
    4. A function that matches is still checked for being your own work: one that
       calls vdlab's reference inside it is told so, and one that takes a function
       as an input (Exercise 2.3's road) is run on other inputs too, as its spec's
       InputCheck says (_own_work.py).

Values computed from vdlab's reference are never praised: use_or_reference
remembers, for the session, which exercises fell back to vdlab's function, and
check_answer does not check an answer that uses one of them (Answer.uses).

In the notebook these rules help a student who means well; they are not what the
points rest on. When an instructor grades (vdlab/grading/sealed.py), the student's
kernel is sealed: vdlab's references and ready-made answers do not exist in it
(vdlab/sandbox/seal.py), and check, check_answer, check_program and use_or_reference
ask a judge in the grader's own process, which calls the student's function from
there and keeps each grade cell's verdict out of the student's reach (_remote.py,
vdlab/grading/judge.py).

Adding an exercise: write an ``Exercise`` spec and ``register`` it; adding a
numeric answer: an ``Answer`` and ``register_answer``. vdlab/exercises/_spec.py
says how, step by step; vdlab/sessions/pendulum/exercises.py is the shortest real spec.
The engine knows no session: it imports each session's exercise module through the
registry, vdlab.sessions.SESSIONS.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import html
import importlib
import inspect
from collections.abc import Callable
from dataclasses import dataclass
from importlib.resources import files
from types import MappingProxyType

import numpy as np

from vdlab import sessions
from vdlab.exercises import (
    _answers,
    _diagnose,
    _own_work,
    _provenance,
    _remote,
    _run,
    _spec,
    _table,
    program,
)
from vdlab.exercises._answers import Answer, Value, register_answer
from vdlab.exercises._spec import (
    Exercise,
    Mistake,
    Output,
    Property,
    State,
    Term,
    register,
    unregister,
)
from vdlab.exercises._words import describe
from vdlab.sandbox import student_code
from vdlab.sandbox.timelimit import StudentCodeTimeout, time_limit

__all__ = [
    "ANSWERS", "EXERCISES", "TIME_LIMIT", "Answer", "CheckResult", "Exercise", "Mistake",
    "Output", "Property", "State", "Term", "Value", "check", "check_answer",
    "check_program", "reference",
    "note_use", "register", "register_answer", "seal_for_grading", "unregister",
    "use_hidden_seed", "use_or_reference",
]

# [s] for all the calls of the student's function in one check, and per call: the sandbox's
# usual limit, one number for the checkers and the explorers
TIME_LIMIT = student_code.TIME_LIMIT
EXERCISES = MappingProxyType(_spec.REGISTRY)  # name -> Exercise, read-only
ANSWERS = MappingProxyType(_answers.REGISTRY)  # name -> Answer, read-only
_STYLE = (files("vdlab.exercises") / "check_result.css").read_text(encoding="utf-8")


@dataclass(frozen=True, repr=False)
class CheckResult:
    """What check() found: ``passed``, a ``message`` for the student, the exercise ``name``.

    ``if check(...):`` is True when the function passed. As the last line of a
    notebook cell it shows as a green or red box; print() gives one plain line.
    """

    name: str
    passed: bool
    message: str

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        return f"{'✓' if self.passed else '✗'} {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        verdict = "passed" if self.passed else "failed"
        text = html.escape(str(self)).replace("\n", "<br>")
        return f'<div class="vdlab-check vdlab-check-{verdict}"><style>{_STYLE}</style>{text}</div>'


def check(name: str, student_function: object, *, hidden: bool = False,
          graded: str | None = None) -> CheckResult:
    """Check ``student_function`` against the reference of the exercise ``name``.

    ``name`` is the handout's function name, e.g. "quarter_1mass_eom" (see
    EXERCISES; another name raises ValueError). Whatever ``student_function``
    is or does, check() returns a CheckResult and never raises, except to pass on
    the StudentCodeTimeout of a time limit around check() itself (an explorer's),
    which its owner reports. ``hidden=True`` checks at another set of samples
    (nbgrader's hidden tests, which students do not see). ``graded``: the grade cell's
    id, for sealed grading (the judge scores that cell with this verdict).
    """
    if callable(name) and isinstance(student_function, str) and (
            student_function in _spec.REGISTRY):  # check(pendulum_eom, "pendulum_eom")
        return CheckResult(
            str(student_function), False,
            f'The two inputs of check are the wrong way round: write '
            f'check("{student_function}", {student_function}).',
        )
    _check_name("check", "exercise", name, _spec.REGISTRY, "pendulum_eom", "pendulum_eom")
    if not isinstance(hidden, bool | np.bool_):
        raise TypeError(f"check's hidden must be True or False, got hidden = {hidden!r}")
    if _JUDGE is not None:  # sealed grading: the judge checks, from outside this kernel
        return _ask_judge({"check": name, "hidden": hidden, "graded": graded},
                          student_function)
    if callable(name) and student_function in _spec.REGISTRY:  # check(pendulum_eom, "...")
        return CheckResult(
            str(student_function), False,
            f'The two inputs of check are the wrong way round: write '
            f'check("{student_function}", {student_function}).',
        )
    ex = _hidden(_exercise(name)) if hidden else _exercise(name)
    try:
        with _run.quietly():
            message = _find_problem(ex, student_function)
    except KeyboardInterrupt:
        raise
    except BaseException as error:  # a bug in the checker must not stop the notebook
        if isinstance(error, StudentCodeTimeout) and _run.is_outer(error):
            raise  # an outer time limit (an explorer's): its owner reports it
        message = (
            f"The checker itself failed ({type(error).__name__}: {error}). "
            "This is not your fault: please tell your instructor."
        )
    if message is None:
        count = len(_diagnose.table(ex).samples)
        note = (_own_work.shape_note(ex, student_function, TIME_LIMIT)
                + _table.precision_words(ex, student_function, TIME_LIMIT))
        return CheckResult(name, True, f"{name} matches the reference at {count} {ex.tested}"
                                       f"{ex.input_check.words(ex, student_function)}"
                                       f"{_table.upstream_words(ex, student_function)}. "
                                       f"Well done!{note}")
    return CheckResult(name, False, message)


def check_answer(name: str, *values: object, graded: str | None = None) -> CheckResult:
    """Check numbers the notebook asks for, e.g. ``check_answer("task3.2_stop", t, x)``.

    Each answer has a stated tolerance; the right values are computed by vdlab when
    you check and never shown. ANSWERS lists the names. Never raises for your values.
    ``graded``: the grade cell's id, for sealed grading.
    """
    _check_name("check_answer", "answer", name, _answers.REGISTRY, "pendulum_period", "T")
    if _JUDGE is not None:
        return _ask_judge({"answer": name, "values": [_remote.encode(v) for v in values],
                           "graded": graded})
    if name not in _answers.REGISTRY:
        raise ValueError(_unknown("answer", name, tuple(_answers.REGISTRY)))
    answer = _answers.REGISTRY[name]
    not_yours = _not_yours(answer)
    if not_yours:
        return CheckResult(name, False, not_yours)
    passed, message = _answers.check_values(answer, values)
    return CheckResult(name, passed, message)


def check_program(name: str, t: object, z: object, fig: object = None, *,
                  graded: str | None = None) -> CheckResult:
    """Check a program the student wrote: its run (t, z) and its figure (see
    vdlab/exercises/program.py). ``graded``: the grade cell's id, for sealed grading."""
    if _JUDGE is not None:  # the run and the figure as plain data; the judge compares
        try:
            description = program.describe(t, z, fig)
        except Exception as error:
            return CheckResult(name, False, f"Your run or figure could not be read ({error}).")
        return _ask_judge({"program": name, "description": description, "graded": graded})
    return program.check_program(name, t, z, fig)


def _not_yours(answer: Answer) -> str | None:
    """Why the answer's values are not the student's, if an exercise it uses fell back."""
    fallen = [n for n in answer.uses if n in _provenance.FALLBACKS]
    if not fallen:
        return None
    reasons = " ".join(
        f"{_exercise(n).title} is {_provenance.FALLBACKS[n]}: the notebook used vdlab's "
        f"{_exercise(n).what or n} in its place, so these values are vdlab's, not yours."
        for n in fallen)
    return (f"{answer.question}: not checked. {reasons} Make your "
            f"{' and '.join(fallen)} pass check(), run the notebook from there again, and "
            "check these values then.")


def use_or_reference(name: str, student_function: object) -> Callable:
    """Your function if it passes check(), otherwise vdlab's reference; says which.

    Prints one line, so the plots that follow are never silently made with the
    reference. Never raises for a bad student function. Your function comes back
    wrapped: it gets a read-only state, each call has a time limit of TIME_LIMIT s,
    and a column result (n, 1) is flattened for ode45.
    """
    if _JUDGE is not None:  # the judge also notes whose function the notebook goes on with
        result = _ask_judge({"check": name, "use": True}, student_function)
    else:
        result = check(name, student_function)
    why = note_use(name, result, student_function)
    if result.passed:
        print(f"Using your {name}.")
        return _guarded(_exercise(name), student_function)
    problems = result.message.split("\n• ")[1:] or [result.message]  # its bullet points
    reason = " ".join(problems[0].split())  # on one line
    if len(problems) > 1:
        more = len(problems) - 1
        reason += f" (And {more} more problem{'s' if more > 1 else ''}: check() shows all.)"
    if _JUDGE is not None:
        print(f"⚠ Your {name} {why}: {reason} While grading, vdlab's reference is not "
              f"available, so what the notebook computes with {name} from here on fails.")
    else:
        print(f"⚠ Using vdlab's reference {name}, because yours {why}: {reason} "
              "What the notebook computes with it from here on is NOT from your own code.")
    return reference(name)


def note_use(name: str, result: CheckResult, student_function: object) -> str:
    """Remember whose ``name`` the notebook goes on with (use_or_reference's choice): the
    student's if ``result`` passed, else vdlab's, and why. Returns the why, in words."""
    if result.passed:
        _provenance.own_work(name)
        return "passes"
    if _is_vdlab_function(student_function) or result.message.startswith(_own_work.WRAPPER):
        why, state = "is vdlab's own function, not yours", "not your own work"
    elif result.message.startswith(_run.NOT_DONE):
        why, state = "is not finished yet", "not done yet"
    else:
        why, state = "does not pass the check", "not right yet"
    _provenance.fell_back(name, state)
    return why


def reference(name: str) -> Callable:
    """vdlab's reference function for the exercise ``name``."""
    return _exercise(name).reference


# --------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------


def _check_name(caller: str, kind: str, name: object, registry: object, example: str,
                then: str) -> None:
    """The first input of check/check_answer must be a name as text (a list of one name,
    ['pendulum_period'], is not hashable and would end in Python's 'unhashable type')."""
    if isinstance(name, str):
        return
    inner = name[0] if isinstance(name, list | tuple) and len(name) == 1 else None
    called = getattr(name, "__name__", None)
    if isinstance(inner, str) and inner in registry:
        fix = f"write {caller}({inner!r}, ...) without the brackets"
    elif callable(name) and called in registry:
        fix = f"give the name in quotes first: {caller}({called!r}, {called})"
    else:
        fix = f"e.g. {caller}({example!r}, {then})"
    what = "None" if name is None else f"{_run.kind_of(name)}, {_run.short(repr(name))}"
    raise TypeError(f"{caller}'s first input is the {kind}'s name as text; got {what}: {fix}.")


def _unknown(kind: str, name: object, names: tuple[str, ...]) -> str:
    close = difflib.get_close_matches(str(name), names, n=1)
    hint = f" Did you mean {close[0]!r}?" if close else ""
    return f"unknown {kind} {name!r}.{hint} The {kind}s are: {', '.join(names)}."


def _exercise(name: str) -> Exercise:
    if name not in _spec.REGISTRY:
        raise ValueError(_unknown("exercise", name, tuple(_spec.REGISTRY)))
    return _spec.REGISTRY[name]


_HIDDEN_SEED = [7919]  # added to an exercise's seed for its hidden samples; the judge's is secret


def use_hidden_seed(seed: int) -> None:
    """Take the hidden tests' samples from ``seed`` (sealed grading draws a secret one, so
    the hidden samples cannot be worked out from the release)."""
    _HIDDEN_SEED[0] = int(seed)
    _hidden.cache_clear()


@functools.cache
def _hidden(ex: Exercise) -> Exercise:
    """The same exercise at other samples (another seed): the hidden tests' spec."""
    return dataclasses.replace(ex, seed=ex.seed + _HIDDEN_SEED[0])


# --------------------------------------------------------------------------------------
# Sealed grading: this kernel asks the judge (vdlab/grading/judge.py), which has the
# references; here they are stand-ins that refuse (vdlab/sandbox/seal.py)
# --------------------------------------------------------------------------------------

_JUDGE: str | None = None  # the judge's socket while this kernel is sealed for grading


def _ask_judge(request: dict, student_function: object = None) -> CheckResult:
    name = str(request.get("check") or request.get("answer") or request.get("program"))
    upstream = {}
    if "check" in request:
        if callable(student_function):
            if name in _spec.REGISTRY:  # its upstream functions: called there too
                upstream = _table.upstream_functions(_spec.REGISTRY[name], student_function)
            request["function"] = _remote.function_info(student_function, tuple(upstream))
        else:
            request["thing"] = _remote.encode(student_function)
    try:
        verdict = _remote.ask(_JUDGE, request, student_function, upstream)
    except (OSError, ValueError, KeyError) as error:
        return CheckResult(name, False, f"The grader's judge could not be reached ({error}).")
    return CheckResult(name, bool(verdict.get("passed")), str(verdict.get("message", "")))


def seal_for_grading(judge: str, stand_in: Callable[[Callable], Callable]) -> None:
    """From now on every check in this process is the judge's (at the socket ``judge``),
    and the specs keep nothing that computes an answer: each reference becomes
    ``stand_in(reference)``; terms, mistakes, properties, scopes and answers' solutions
    are dropped. Called once, by the sealed grading kernel, before any student code."""
    global _JUDGE
    for name, ex in list(_spec.REGISTRY.items()):
        _spec.REGISTRY[name] = dataclasses.replace(
            ex, reference=stand_in(ex.reference), terms=(), properties=(), mistakes=(),
            samples=None, case=None, input_check=_spec.InputCheck(), scopes=(), given=None)
    for name, answer in list(_answers.REGISTRY.items()):
        _answers.REGISTRY[name] = dataclasses.replace(
            answer, solve=stand_in(answer.solve), together=(),
            values=tuple(dataclasses.replace(v, slips=()) for v in answer.values))
    _hidden.cache_clear()
    _answers.right_values.cache_clear()
    _table.table.cache_clear()
    _JUDGE = judge


def _is_vdlab_function(func: object) -> bool:
    """vdlab's own functions (a reference, or functools.partial of one)."""
    import sys
    import types

    func = getattr(func, "func", func)
    module = getattr(func, "__module__", "") or ""
    # the modules that write specs: each session's exercises module, and the modules it
    # imports that register specs too (a spec's mistakes are checked in tests)
    specs = set()
    for s in sessions.SESSIONS.values():
        exercises = sys.modules.get(s.module(s.exercises))
        specs.add(s.module(s.exercises))
        for part in vars(exercises).values() if exercises is not None else ():
            if isinstance(part, types.ModuleType) and any(
                    isinstance(v, Exercise) and _spec.REGISTRY.get(v.name) is v
                    for v in vars(part).values()):
                specs.add(part.__name__)
    return callable(func) and (module == "vdlab" or module.startswith("vdlab.")) and (
        module not in specs)


def _find_problem(ex: Exercise, func: object) -> str | None:
    """None if func is right, else a message that says what is wrong."""
    if not callable(func):
        return _not_callable(ex, func)
    if _is_vdlab_function(func):
        return (f"This is vdlab's own {getattr(func, '__name__', 'function')}, not a function "
                f"you wrote, so there is nothing of yours to check. Define your own {ex.name} "
                "in a cell, run that cell, and check it.")
    return (_signature_problem(ex, func) or ex.input_check.signature_problem(ex, func)
            or _diagnose.compare(ex, func, TIME_LIMIT)
            or _own_work.problem(ex, func, TIME_LIMIT))


def _not_callable(ex: Exercise, thing: object) -> str:
    call = f'check("{ex.name}", {ex.name})'
    if isinstance(thing, str):
        return (f"You passed the text {_run.short(repr(thing))}. Pass the function itself, "
                f"without quotes: {call}.")
    if thing is None:
        return ("You passed None instead of a function. Did the cell that defines your "
                f"function run? Then pass it by its name: {call}.")
    if isinstance(thing, list | tuple | np.ndarray | int | float | np.number):
        return (f"You passed {_run.kind_of(thing)}, not a function: probably the result "
                f"of calling your function. Pass the function itself, without brackets "
                f"after its name: {call}.")
    return f"You passed {_run.kind_of(thing)}, not a function. Write {call}."


def _signature_problem(ex: Exercise, func: Callable) -> str | None:
    """A message if the function cannot take the handout's inputs in the handout's order."""
    try:
        signature = inspect.signature(func)
    except (TypeError, ValueError):  # some built-in callables have none: just call it
        return None
    expected = ", ".join(ex.params)
    try:
        signature.bind(*ex.params)
    except TypeError:
        parameters = signature.parameters.values()
        by_name = [p.name for p in parameters if p.kind is p.KEYWORD_ONLY]
        if by_name:
            these = (f"inputs {', '.join(by_name)} come" if len(by_name) > 1
                     else f"input {by_name[0]} comes")
            return (f"Your {these} after a `*` in "
                    f"{ex.name}{signature}, so {'they' if len(by_name) > 1 else 'it'} can "
                    f"only be given by name; the solver "
                    f"passes them by position, in the handout's order ({expected}). Remove "
                    f"the `*`: def {ex.name}({expected}).")
        stars = {inspect.Parameter.VAR_POSITIONAL: "*", inspect.Parameter.VAR_KEYWORD: "**"}
        theirs = ", ".join(stars.get(p.kind, "") + p.name for p in parameters)
        count = len(signature.parameters)
        return (f"{ex.name} must take {len(ex.params)} inputs, in the handout's order: "
                f"({expected}). Yours takes {count}: ({theirs}).")
    names = [
        p.name for p in signature.parameters.values()
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
    ][: len(ex.params)]
    if sorted(names) == sorted(ex.params) and names != list(ex.params):
        return (f"Your inputs are in a different order from the handout's: yours are "
                f"({', '.join(names)}), the handout's are ({expected}). The solver passes "
                f"the values in the handout's order, so use that order.{ex.order_note}")
    return None


def _guarded(ex: Exercise, func: Callable) -> Callable:
    """The student's function as the solver should call it: read-only inputs, a time
    limit per call, a flat result for an equation of motion."""
    what = f"Your {ex.name}"
    flat = "z" in ex.params

    @functools.wraps(func)
    def guarded(*args, **options):  # options such as road= pass straight through
        try:
            with time_limit(TIME_LIMIT, what):
                out = func(*_run.read_only(args), **options)
        except StudentCodeTimeout as error:
            if error.what != what:
                raise
            called = describe(ex, args, None) if len(args) == len(ex.params) else ""
            raise StudentCodeTimeout(f"{what} (called {called})", error.limit,
                                     error.elapsed) from None
        except ValueError as error:
            if _run.is_aliasing(error):
                raise ValueError(_run.aliasing_message(ex)) from None
            raise
        return np.asarray(out, dtype=float).ravel() if flat else out

    return guarded


def _register_sessions() -> None:
    """Import every session's exercise module (vdlab.sessions.SESSIONS): each registers its
    exercises and answers. A new session's specs are found through its record alone."""
    for session in sessions.SESSIONS.values():
        importlib.import_module(session.module(session.exercises))


_register_sessions()
