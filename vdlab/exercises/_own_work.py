"""After a function matches the reference: is it the student's own work, on every input?

Matching the reference at the samples is not yet enough for a ✓:

* a thin wrapper, ``def pendulum_eom(...): return vdlab.pendulum_eom(...)``, matches
  everywhere. It is found by running the function at the samples again while
  watching which code runs (_provenance.calls_reference): entering the reference's
  code, in any branch, is vdlab's work.
* a function that takes a function as an input (Exercise 2.3's road) is called by
  the samples with its default only, so one that ignores the input would match: the
  spec's InputCheck (its session says what it checks) runs it on other inputs.
* a result MATLAB-shaped as a column passes (vdlab's ode45 flattens it), with a
  note that SciPy's solve_ivp would refuse it.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from vdlab.exercises._provenance import calls_reference
from vdlab.exercises._remote import Remote
from vdlab.exercises._run import Budget, quietly, read_only, run_student
from vdlab.exercises._spec import Exercise
from vdlab.exercises._table import table
from vdlab.sandbox import student_code

WRAPPER = "Your function calls vdlab's own"


def problem(ex: Exercise, func: Callable, seconds: float) -> str | None:
    """None if the function (which matches the reference) is the student's own work."""
    budget = Budget(seconds, f"Your {ex.name}")
    samples = table(ex).samples  # all of them: a wrapper may call vdlab in one branch only
    with quietly():
        # (In sealed grading the function runs in a kernel where vdlab's reference does
        # not exist, so there is no call to see, and nothing to run twice.)
        if not isinstance(func, Remote) and calls_reference(
                ex.reference, lambda: [run_student(ex, func, args, budget) for args in samples]):
            where = ex.reference.__module__.rpartition(".")[2]  # vdlab.<module>, as students see it
            return (f"{WRAPPER} {ex.name} (vdlab.{where}.{ex.name}) instead of "
                    "working the result out itself: what it returns is vdlab's work, not "
                    f"yours, so there is nothing of yours to check. Write the handout's "
                    f"equations in your {ex.name}.")
        return ex.input_check.problem(ex, func, budget)


def shape_note(ex: Exercise, func: Callable, seconds: float) -> str:
    """A note for a MATLAB column (n, 1) from an equation of motion: ode45 takes it."""
    if "z" not in ex.params:
        return ""
    with quietly():
        try:  # run_student: an exit() or a swallowed time limit must not escape check()
            # a copy: a function that writes into z must not change the check's samples
            out = student_code.run_student(func, *read_only(table(ex).samples[0]),
                                           limit=seconds, what=f"Your {ex.name}")
        except Exception:  # it passed the check: only the shape of its result matters here
            return ""
    shape = np.shape(out) if isinstance(out, np.ndarray | list | tuple) else ()
    if len(shape) == 2:
        return (f" (Your function returns a {shape[0]} × {shape[1]} table of numbers, "
                "MATLAB's column [a; b]. vdlab's ode45 takes it, but SciPy's solve_ivp "
                "needs a flat list: `return [z1dot, z2dot]`.)")
    return ""
