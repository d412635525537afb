"""Session 2: the quarter car with one and two masses (``quarter_car.py``) on its roads
(``roads.py``), its ride analysis beyond the handout (``ride.py``), its exercises, its
explorer, its diagram and its animation."""

from vdlab.sessions import Session

SESSION = Session(number=2, name="quarter_car", title="Quarter-car suspension",
                  physics=("quarter_car", "ride", "roads"), notebook="02_quarter_car.ipynb",
                  diagram="diagram", animation="animation", given=("roads",))
