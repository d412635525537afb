"""Running student code: a time limit it cannot switch off, errors in its own words.

Modules: ``student_code`` (``run_student``, the one way vdlab calls student code,
and how its errors are worded) and ``timelimit`` (the time limit itself: its
limits, the main thread's alarm and the other threads' watchdog). No module here
knows a session.
"""
