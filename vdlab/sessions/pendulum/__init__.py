"""Session 1: the damped pendulum (``pendulum.py``), its exercises, its explorer, its
diagram and its animation."""

from vdlab.sessions import Session

SESSION = Session(number=1, name="pendulum", title="The damped pendulum",
                  physics=("pendulum",), notebook="01_pendulum.ipynb",
                  diagram="diagram", animation="animation",
                  given=("pendulum.measured_period",))
