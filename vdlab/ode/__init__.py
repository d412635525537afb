"""The solver stack: ``ode45`` as MATLAB has it, and ``solve``, which finishes stiff runs.

Modules: ``solver`` (the public functions: argument checks, MATLAB's option names,
the ``ODEResult``), ``_integrate`` (the stepping loop and the stiff hand-over),
``_dopri`` (Dormand-Prince 5(4), SciPy's RK45 step by step) and ``_events``
(MATLAB-style events). No module here knows a session.
"""

from vdlab.ode.solver import MATLAB_NAMES, ODEResult, event, ode45, odeset, solve

__all__ = ["MATLAB_NAMES", "ODEResult", "event", "ode45", "odeset", "solve"]
