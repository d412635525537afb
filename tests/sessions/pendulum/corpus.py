"""Session 1's wrong-answer corpus: pendulum_eom as students write it, right and wrong.

Each wrong function has one mistake (a few have two) and the words its message must
contain. The functions are written as a student would: plain numpy, one line each.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab.sessions.pendulum import pendulum

# --------------------------------------------------------------------------------------
# The notebook's key answers (tests/test_notebooks.py reads them from its kernel)
# --------------------------------------------------------------------------------------
# Task 2's run is the student's program: blank (t = Z = ...) in the student copy.
KEY_ANSWERS = ("{'L': L, 'theta0': None if Z is Ellipsis else float(Z[0, 0]), "
               "'n': None if t is Ellipsis else len(t), 'student': Z is Ellipsis}")


def check_key_answers(answers: dict) -> None:
    handout = pendulum.PARAMETERS.defaults()
    assert answers["L"] == handout["L"]
    if answers["student"]:  # the student copy: the program is not written, the rest ran
        assert answers["theta0"] is None and answers["n"] is None
        return
    assert answers["n"] > 20
    assert answers["theta0"] == pytest.approx(handout["theta0"])


# --------------------------------------------------------------------------------------
# The right values of the session's numeric answers, from outside vdlab's answers
# (tests/test_check_answer.py checks every registered answer against them)
# --------------------------------------------------------------------------------------
def period_measured(L: float, b: float = 0.0) -> float:
    """Task 4: the time between the first two upward zero crossings, by events (DOP853)."""
    g, m, theta0 = (pendulum.PARAMETERS[p].default for p in ("g", "m", "theta0"))

    def up(t, z):
        return z[0]

    up.direction = 1
    sol = solve_ivp(lambda t, z: [z[1], -(g / L) * math.sin(z[0]) - b / (m * L**2) * z[1]],
                    [0, 10], [theta0, 0.0], method="DOP853", events=up, rtol=1e-11, atol=1e-12)
    return float(np.diff(sol.t_events[0][:2])[0])


INDEPENDENT = {  # answer name -> the right values
    "pendulum_period": lambda: (2 * math.pi * math.sqrt(pendulum.PARAMETERS["L"].default
                                                        / pendulum.PARAMETERS["g"].default),),
    "task4_period": lambda: (period_measured(0.5),),
}

# --------------------------------------------------------------------------------------
# Session 1: pendulum_eom(t, z, g, L, b, m)
# --------------------------------------------------------------------------------------


def pendulum_ok(t, z, g, L, b, m):
    z1 = z[0]
    z2 = z[1]
    z1dot = z2
    z2dot = -(g / L) * np.sin(z1) - (b / (m * L**2)) * z2
    return np.array([z1dot, z2dot])


def pendulum_ok_math(t, z, g, L, b, m):  # math.sin, a list, another order of the terms
    theta, theta_dot = z
    return [theta_dot, -b * theta_dot / (m * L * L) - g * math.sin(theta) / L]


def pendulum_small_angle(t, z, g, L, b, m):
    return [z[1], -(g / L) * z[0] - (b / (m * L**2)) * z[1]]


def pendulum_cos(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.cos(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_damping_sign(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) + (b / (m * L**2)) * z[1]]


def pendulum_over_mL(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / (m * L)) * z[1]]


def pendulum_over_m(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / m) * z[1]]


def pendulum_L_over_g(t, z, g, L, b, m):
    return [z[1], -(L / g) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_gravity_sign(t, z, g, L, b, m):
    return [z[1], (g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_swapped_output(t, z, g, L, b, m):
    z2dot = -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]
    return [z2dot, z[1]]


def pendulum_degrees(t, z, g, L, b, m):
    theta_deg = z[0] * 180 / np.pi
    return [z[1], -(g / L) * np.sin(theta_deg) - (b / (m * L**2)) * z[1]]


def pendulum_deg2rad(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(np.deg2rad(z[0])) - (b / (m * L**2)) * z[1]]


def pendulum_z1dot_is_z1(t, z, g, L, b, m):
    return [z[0], -(g / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_precedence(t, z, g, L, b, m):
    return [z[1], -g / L * np.sin(z[0]) - b / m * L**2 * z[1]]


def pendulum_no_damping(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0])]


def pendulum_damping_cubed(t, z, g, L, b, m):
    return [z[1], -(g / L) * np.sin(z[0]) - (b / (m * L**3)) * z[1]]


def pendulum_cos_and_damping_sign(t, z, g, L, b, m):  # two mistakes
    return [z[1], -(g / L) * np.cos(z[0]) + (b / (m * L**2)) * z[1]]


def pendulum_g_and_L_swapped(t, z, g, L, b, m):
    return [z[1], -(L / g) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_gravity_over_mL(t, z, g, L, b, m):
    return [z[1], -(g / (m * L)) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_fixed_g(t, z, g, L, b, m):  # the handout's 9.81 typed in
    return [z[1], -(9.81 / L) * np.sin(z[0]) - (b / (m * L**2)) * z[1]]


def pendulum_states_swapped(t, z, g, L, b, m):
    theta_dot, theta = z
    return [theta_dot, -(g / L) * np.sin(theta) - (b / (m * L**2)) * theta_dot]


PENDULUM_WRONG = [
    (pendulum_small_angle, "small-angle approximation"),
    (pendulum_cos, "uses cos θ"),
    (pendulum_damping_sign, "damping (friction) term (the one with b) has the wrong sign"),
    (pendulum_over_mL, "yours scales like 1/(m·L): it is divided by L instead of L²"),
    (pendulum_over_m, "yours scales like 1/m: it is not divided by L²"),
    (pendulum_L_over_g, "g and L are the wrong way round"),
    (pendulum_gravity_sign, "gravity term (the one with g) has the wrong sign"),
    (pendulum_swapped_output, "wrong order"),
    (pendulum_degrees, "already in radians"),
    (pendulum_deg2rad, "already in radians"),
    (pendulum_z1dot_is_z1, "z1dot is wrong"),
    (pendulum_precedence, "Operator precedence"),
    (pendulum_no_damping, "the damping (friction) term (the one with b) is missing"),
    (pendulum_damping_cubed, "it is divided by L³ instead of L²"),
    (pendulum_cos_and_damping_sign, "uses cos θ"),
    (pendulum_cos_and_damping_sign,
     "damping (friction) term (the one with b) has the wrong sign"),
    (pendulum_g_and_L_swapped, "g and L are the wrong way round"),
    (pendulum_gravity_over_mL, "The mass cancels out of it"),
    (pendulum_fixed_g, "use the function's input g instead of fixed numbers (such as g = 9.81)"),
    (pendulum_states_swapped, "You take the state entries in the wrong order: z[0] is θ and "
                              "z[1] is θ̇"),
]



CORPUS = {"pendulum_eom": ([pendulum_ok, pendulum_ok_math], PENDULUM_WRONG)}


# --------------------------------------------------------------------------------------
# Verdicts the student did not earn (issue 19): vdlab's work, nbgrader's blank
# --------------------------------------------------------------------------------------


def pendulum_wraps_vdlab(t, z, g, L, b, m):  # vdlab's reference under the student's name
    import vdlab
    return vdlab.pendulum_eom(t, z, g, L, b, m)


def pendulum_wraps_reference(t, z, g, L, b, m):  # the same, through reference()
    from vdlab.exercises import reference
    eom = reference("pendulum_eom")
    return list(eom(t, z, g, L, b, m))


def pendulum_nbgrader_blank(t, z, g, L, b, m):
    # YOUR CODE HERE
    raise NotImplementedError()


PENDULUM_WRONG += [
    (pendulum_wraps_vdlab, "Your function calls vdlab's own pendulum_eom"),
    (pendulum_wraps_reference, "is vdlab's work, not yours"),
    (pendulum_nbgrader_blank, "Not done yet: replace `raise NotImplementedError()`"),
]


def pendulum_typed_result(t, z, g, L, b, m):  # the handout's check call, worked out by hand
    return [2.0, -9.58]


PENDULUM_WRONG += [(pendulum_typed_result, "returns the same numbers whatever its inputs are")]


# --------------------------------------------------------------------------------------
# Session 1's programs (check_program): Task 2's solve and plot, Task 4's modified run,
# as students write them. Each returns (t, Z, fig); fig None means "the current figure".
# --------------------------------------------------------------------------------------
g, L, b, m = 9.81, 3.0, 1.0, 1.0  # Task 2's values, as the notebook's cell gives them
z0 = [np.radians(30), 0.0]
eom = pendulum.pendulum_eom


def _panels(t, theta, theta_dot, ylabels=(r"$\theta$ (deg)", r"$d\theta/dt$ (deg/s)"),
            xlabel="t (s)"):
    """The notebook's figure: two panels sharing t."""
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True)
    ax1.plot(t, theta)
    ax1.set_ylabel(ylabels[0])
    ax2.plot(t, theta_dot)
    ax2.set_ylabel(ylabels[1])
    ax2.set_xlabel(xlabel)
    return fig


def _run(L=L, b=b, tspan=(0, 10), start=z0, f=None):
    from vdlab import ode45

    return ode45(f or (lambda t, z: eom(t, z, g, L, b, m)), list(tspan), start)


def right_matlab_like():
    from vdlab import ode45

    t, Z = ode45(lambda t, z: eom(t, z, g, L, b, m), [0, 10], z0)
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))


def right_solve_ivp_named_function():
    import matplotlib.pyplot as plt

    def rhs(t, z):
        return eom(t, z, g, L, b, m)

    sol = solve_ivp(rhs, (0, 10), [math.pi / 6, 0])
    plt.figure()
    plt.plot(sol.t, sol.y[0], label=r"$\theta$ (rad)")
    plt.plot(sol.t, sol.y[1], label=r"$\dot\theta$ (rad/s)")
    plt.xlabel("Time (sec)")
    plt.legend()
    return sol.t, sol.y.T, None


def right_vdlab_ode45_subplot():
    import matplotlib.pyplot as plt

    import vdlab

    sol = vdlab.ode45(lambda t, z: eom(t, z, g, L, b, m), np.linspace(0, 10, 501), z0)
    t, z = sol.t, sol.Z
    fig = plt.figure()
    plt.subplot(2, 1, 1)
    plt.plot(t, z[:, 0])
    plt.ylabel("theta [rad]")
    plt.xlabel("t [s]")
    plt.subplot(2, 1, 2)
    plt.plot(t, z[:, 1])
    plt.ylabel("omega [rad/s]")
    plt.xlabel("t [s]")
    return t, z, fig


def right_matlab_legend_list():
    import matplotlib.pyplot as plt

    sol = solve_ivp(lambda t, z: eom(t, z, g, L, b, m), [0, 10], z0,
                    t_eval=np.arange(0, 10 + 0.0125, 0.025))
    fig, ax = plt.subplots()
    ax.plot(sol.t, np.rad2deg(sol.y[0]), sol.t, np.rad2deg(sol.y[1]))
    ax.legend(["θ (°)", "θ̇ (°/s)"])  # MATLAB's legend('...', '...')
    ax.set_xlabel("t / s")
    return sol.t, sol.y.T, fig


def right_twin_axes():
    import matplotlib.pyplot as plt

    t, Z = _run()
    fig, ax = plt.subplots()
    ax.plot(t, np.degrees(Z[:, 0]), "C0")
    ax.set_ylabel("angle (deg)")
    ax.set_xlabel("time (s)")
    other = ax.twinx()
    other.plot(t, np.degrees(Z[:, 1]), "C1--")
    other.set_ylabel("angular velocity (deg/s)")
    return t, Z, fig


def right_handout_s_two_figures_passed_as_a_list():  # the handout's figure(1), figure(2)
    import matplotlib.pyplot as plt

    t, Z = _run()
    fig1 = plt.figure()
    plt.plot(t, np.degrees(Z[:, 0]))
    plt.xlabel("t (s)")
    plt.ylabel("θ (deg)")
    fig2 = plt.figure()
    plt.plot(t, np.degrees(Z[:, 1]))
    plt.xlabel("t (s)")
    plt.ylabel("θ̇ (deg/s)")
    return t, Z, [fig1, fig2]


def wrong_two_figures_one_passed():
    import matplotlib.pyplot as plt

    t, Z, _figures = right_handout_s_two_figures_passed_as_a_list()
    return t, Z, plt.gcf()  # the last figure: θ̇ only


def wrong_matlab_columns():  # MATLAB's Z(:,1) read as Z[:, 1], then Z[:, 2] fails: swapped
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 1]), np.degrees(Z[:, 0]))


def wrong_degrees_labelled_radians():
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 0]), Z[:, 1], ("θ (rad)", "θ̇ (rad/s)"))


def wrong_radians_labelled_degrees():
    t, Z = _run()
    return t, Z, _panels(t, Z[:, 0], np.degrees(Z[:, 1]))


def wrong_plot_whole_matrix():
    import matplotlib.pyplot as plt

    t, Z = _run()
    plt.figure()
    plt.plot(Z)
    plt.legend(["θ (rad)", "θ̇ (rad/s)"])
    plt.xlabel("t (s)")
    return t, Z, None


def wrong_no_label():
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]),
                         ("", r"$d\theta/dt$ (deg/s)"))


def wrong_no_unit():
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]), ("θ", "θ̇"))


def wrong_tspan():
    t, Z = _run(tspan=(0, 5))
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))


def wrong_arange_stops_short():
    t, Z = _run(tspan=np.arange(0, 10, 0.025))
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))


def wrong_z0_in_degrees():
    t, Z = _run(start=[30, 0])
    return t, Z, _panels(t, Z[:, 0], Z[:, 1], ("θ (rad)", "θ̇ (rad/s)"))


def wrong_output_in_degrees():  # the solver's output converted before the check
    t, Z = _run()
    Z = np.degrees(Z)
    return t, Z, _panels(t, Z[:, 0], Z[:, 1])


def wrong_against_index():
    import matplotlib.pyplot as plt

    t, Z = _run()
    fig, (ax1, ax2) = plt.subplots(2, 1)
    ax1.plot(np.degrees(Z[:, 0]))
    ax1.set_ylabel("θ (deg)")
    ax2.plot(t, np.degrees(Z[:, 1]))
    ax2.set_ylabel("θ̇ (deg/s)")
    ax2.set_xlabel("t (s)")
    return t, Z, fig


def wrong_theta_twice():  # the second panel plots theta again
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 0]))


def wrong_variable_position():  # the mass's x = L sin(theta) for the angle
    t, Z = _run()
    return t, Z, _panels(t, L * np.sin(Z[:, 0]), np.degrees(Z[:, 1]),
                         ("θ (deg)", "θ̇ (deg/s)"))


def wrong_no_legend():
    import matplotlib.pyplot as plt

    t, Z = _run()
    fig, ax = plt.subplots()
    ax.plot(t, Z[:, 0])
    ax.plot(t, Z[:, 1])
    ax.set_ylabel("θ (rad), θ̇ (rad/s)")
    ax.set_xlabel("t (s)")
    return t, Z, fig


def wrong_no_x_label():
    t, Z = _run()
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]), xlabel="")


def wrong_length_typed_in():
    t, Z = _run(f=lambda t, z: eom(t, z, g, 1.0, b, m))
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))


def wrong_g_and_L_swapped():
    t, Z = _run(f=lambda t, z: eom(t, z, L, g, b, m))
    return t, Z, _panels(t, np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))


def wrong_no_figure():
    import matplotlib.pyplot as plt

    t, Z = _run()
    plt.close("all")
    return t, Z, None


def wrong_sol_y_not_transposed():
    sol = solve_ivp(lambda t, z: eom(t, z, g, L, b, m), (0, 10), z0)
    return sol.t, sol.y, _panels(sol.t, sol.y[0], sol.y[1], ("θ (rad)", "θ̇ (rad/s)"))


def wrong_phase_portrait():
    import matplotlib.pyplot as plt

    t, Z = _run()
    fig, ax = plt.subplots()
    ax.plot(np.degrees(Z[:, 0]), np.degrees(Z[:, 1]))
    ax.set_xlabel("θ (deg)")
    ax.set_ylabel("θ̇ (deg/s)")
    return t, Z, fig


def wrong_figure_of_another_run():  # the arrays are right, the figure is of b = 0
    t, Z = _run()
    t0, Z0 = _run(b=0.0)
    return t, Z, _panels(t0, np.degrees(Z0[:, 0]), np.degrees(Z0[:, 1]))


def task4_right():
    t_4, Z_4 = _run(L=0.5, b=0.0, tspan=np.arange(0, 10 + 0.0125, 0.025))
    return t_4, Z_4, _panels(t_4, np.degrees(Z_4[:, 0]), np.degrees(Z_4[:, 1]))


def task4_friction_left_on():  # only L changed: b is still Task 2's 1
    t_4, Z_4 = _run(L=0.5, tspan=np.arange(0, 10 + 0.0125, 0.025))
    return t_4, Z_4, _panels(t_4, np.degrees(Z_4[:, 0]), np.degrees(Z_4[:, 1]))


def task4_not_modified():  # Task 2's program run again
    t_4, Z_4 = _run()
    return t_4, Z_4, _panels(t_4, np.degrees(Z_4[:, 0]), np.degrees(Z_4[:, 1]))


PROGRAM_CORPUS = {  # program -> (right programs, [(wrong program, words its message has)])
    "pendulum_task2": (
        [right_matlab_like, right_solve_ivp_named_function, right_vdlab_ode45_subplot,
         right_matlab_legend_list, right_twin_axes, right_handout_s_two_figures_passed_as_a_list],
        [(wrong_matlab_columns, ("is θ̇ (the angular velocity, Z[:, 1]), not θ",
                                 "Python counts from 0")),
         (wrong_degrees_labelled_radians, ("θ is in deg", "says rad")),
         (wrong_radians_labelled_degrees, ("θ is in rad", "says deg")),
         (wrong_plot_whole_matrix, ("plot(Z) draws each column of Z against its row number",)),
         (wrong_no_label, ("The curve of θ has no label",)),
         (wrong_no_unit, ("The label 'θ' of the curve of θ gives no unit",
                          "The label 'θ̇' of the curve of θ̇ gives no unit")),
         (wrong_tspan, ("Your run ends at t = 5 s", "[0, 10] s")),
         (wrong_arange_stops_short, ("one step short of 10 s", "np.arange")),
         (wrong_z0_in_degrees, ("θ starts at 30, the angle in deg", "np.radians",
                                "The rest is right")),
         (wrong_output_in_degrees, ("Z is in deg: you converted the solver's output",)),
         (wrong_against_index, ("θ is plotted against the sample number",)),
         (wrong_theta_twice, ("is θ (the angle, Z[:, 0]), not θ̇: θ̇ is Z[:, 1]",)),
         (wrong_variable_position, ("is none of your run's entries", "θ is Z[:, 0]")),
         (wrong_no_legend, ("has 2 curves but no legend",)),
         (wrong_no_x_label, ("The time axis of θ and θ̇ has no label",
                               'ax.set_xlabel("t (s)")')),
         (wrong_length_typed_in, ("does not follow pendulum_eom with the task's parameters",
                                  "(t, z, g, L, b, m)")),
         (wrong_g_and_L_swapped, ("g and L swapped",)),
         (wrong_no_figure, ("There is no figure to check",)),
         (wrong_sol_y_not_transposed, ("sol.y.T",)),
         (wrong_phase_portrait, ("θ̇ is plotted against θ (a phase portrait)",)),
         (wrong_two_figures_one_passed, ("Your figure has no curve of the angle θ (Z[:, 0])",
                                         "One figure is checked")),
         (wrong_figure_of_another_run, ("is none of your run's entries",
                                        "plot this run's arrays")),
         ]),
    "pendulum_task4": (
        [task4_right],
        [(task4_friction_left_on, ("b = 1 N m s/rad, as in Task 2", "b = 0 N m s/rad")),
         (task4_not_modified, ("Task 2's parameters (L = 3 m and b = 1 N m s/rad)",
                               "L = 0.5 m and b = 0")),
         ]),
}
