"""Grading a class with nbgrader: the grade cells written from the exercise specs
(cells.py) and one command that autogrades a folder of submissions in parallel and
writes a CSV an instructor can act on (autograde.py, ``python -m vdlab.grading``).

GRADING.md describes the instructor's workflow. This package needs the
``grading`` extra (``pip install -e '.[grading]'``) only to grade; writing the
cells needs nothing beyond vdlab.
"""
