"""Session 3: the longitudinal tyre force (``tyre.py``), braking (``braking.py``) and the
wheel's shared equations (``wheel.py``), its exercises, its explorer, its diagram and its
animation."""

from vdlab.sessions import Session

SESSION = Session(number=3, name="tyre", title="Tyre force, acceleration and braking",
                  physics=("tyre", "braking"), notebook="03_tyre_braking.ipynb",
                  diagram="diagram", animation="animation")
