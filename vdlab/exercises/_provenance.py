"""Whose work is a value? What the notebook's session knows about fallbacks and wrappers.

Two things make a right-looking result not the student's own:

* ``use_or_reference`` handed back vdlab's reference because the student's
  function is blank or wrong. From then on, whatever the notebook computes with
  it is vdlab's. ``FALLBACKS`` remembers, for this kernel, which exercises fell
  back and why; an answer that depends on one of them (``Answer.uses``) is not
  checked, and never praised.
* the student's function calls vdlab's reference inside it (a thin wrapper,
  ``return vdlab.pendulum_eom(...)`` under any name or alias). ``calls_reference``
  runs the function once with a profile hook (``sys.setprofile``) and watches for
  the reference's code object being entered. Comparing code objects, not names,
  catches every alias, ``functools.partial`` and import style, and a profile hook
  does not interfere with the trace-based time limit (``sys.settrace``).
"""

from __future__ import annotations

import inspect
import sys
from collections.abc import Callable

FALLBACKS: dict[str, str] = {}  # exercise name -> why vdlab's reference is used instead


def fell_back(name: str, why: str) -> None:
    FALLBACKS[name] = why


def own_work(name: str) -> None:
    FALLBACKS.pop(name, None)


def _codes(func: Callable) -> set:
    """The code objects of func and of every function it wraps (functools.wraps)."""
    codes = set()
    while func is not None:
        code = getattr(func, "__code__", None)
        if code is not None:
            codes.add(code)
        func = getattr(func, "__wrapped__", None)
    return codes


def calls_reference(reference: Callable, call: Callable[[], object]) -> bool:
    """True if running ``call()`` enters the code of ``reference``."""
    codes = _codes(inspect.unwrap(reference)) | _codes(reference)
    seen = []

    def hook(frame, event, arg):
        if event == "call" and frame.f_code in codes:
            seen.append(True)

    previous = sys.getprofile()
    sys.setprofile(hook)
    try:
        call()  # (run_student: catches what the student's code raises)
    finally:
        sys.setprofile(previous)
    return bool(seen)
