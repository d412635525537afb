"""The toy session (tests/test_new_session.py): a mass on a spring (``spring.py``), its
exercise and its explorer.

Written as Session 4; tests/test_new_session.py installs it numbered after the last
real session, so it never takes a real session's number.
"""

from vdlab.sessions import Session

SESSION = Session(number=4, name="spring", title="A mass on a spring",
                  physics=("spring",), notebook="04_spring.ipynb")
