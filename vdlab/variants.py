"""Numbers of their own: which value of a parameter this student works with.

A course that gives each student numbers of their own sets ``VDLAB_VARIANTS`` to a
key of its own (any text, e.g. ``vd-2027``) in the students' servers and in the
grader's. A parameter with a ``vary`` grid (``(low, high, step)``, written in its
table next to the handout's value) then takes, for each student, one value of that
grid, picked by a stable hash of the course key, the student and the parameter:
the same student always gets the same value, in the notebook, in the explorers and
when graded; a classmate most likely another.

The student is ``VDLAB_STUDENT`` (the grader sets it to nbgrader's student id) or
else ``JUPYTERHUB_USER`` (the hub login, which nbgrader uses as the student id).
Without a course key or a student, everyone works with the handout's values: in
CI, on a laptop, in the solutions.

The values are read when a parameter table is built (vdlab.parameters), once per
process: one process is one student (the grader grades each in a process of its own).
"""

from __future__ import annotations

import hashlib
import os

__all__ = ["HUB_USER", "KEY", "STUDENT", "course_key", "pick", "student"]

KEY = "VDLAB_VARIANTS"  # the course's key: set, each student has numbers of their own
STUDENT = "VDLAB_STUDENT"  # who is graded (set by python -m vdlab.grading)
HUB_USER = "JUPYTERHUB_USER"  # who is logged in (set by JupyterHub)


def course_key() -> str:
    """The course's key, or '' when the course gives everyone the handout's values."""
    return os.environ.get(KEY, "").strip()


def student() -> str | None:
    """Whose numbers these are: None when everyone has the handout's values."""
    if not course_key():
        return None
    who = os.environ.get(STUDENT, "").strip() or os.environ.get(HUB_USER, "").strip()
    return who or None


def grid(low: float, high: float, step: float) -> list[float]:
    """The values of ``vary=(low, high, step)``, both ends included, rounded so that
    0.1 steps read as 0.1 steps (2.3, not 2.3000000000000003)."""
    count = int(round((high - low) / step)) + 1
    return [round(low + i * step, 9) for i in range(count)]


def pick(name: str, vary: tuple[float, float, float], who: str) -> float:
    """The value of the grid ``vary`` that parameter ``name`` has for student ``who``.

    The hash is of the course key, the student, the name and the grid, not of the
    table: a parameter shared by two tables of a session (the quarter car's K) has
    the same value in both; a case with a grid of its own (Task 4's L) another.
    """
    values = grid(*vary)
    text = "\0".join((course_key(), who, name, repr(tuple(vary))))
    digest = hashlib.sha256(text.encode()).digest()
    return values[int.from_bytes(digest[:8], "big") % len(values)]
