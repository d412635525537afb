"""Tests for ``vdlab.ode45``, the MATLAB-style Dormand-Prince 5(4) solver.

Reference values come only from analytic solutions or from SciPy's DOP853
(a different, 8th-order method) run at rtol = atol = 1e-12.
"""

import inspect

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vdlab import _validate, event, ode45, pendulum_eom, tyre_forces_eom
from vdlab.ode.solver import odeset, solve

# Session 1's damped pendulum: g = 9.81 m/s^2, L = 3 m, b = 1 N*m*s, m = 1 kg, 30 degrees.
PEND_ARGS = (9.81, 3.0, 1.0, 1.0)
PEND_Z0 = [np.pi / 6, 0.0]
PEND_TSPAN = [0.0, 10.0]
TIGHT = {"rtol": 1e-8, "atol": 1e-10}


def pendulum(t, z):
    return pendulum_eom(t, z, *PEND_ARGS)


def decay(t, z):
    """dz/dt = -z: z(t) = z(0) exp(-t)."""
    return -z


def oscillator(t, z):
    """Harmonic oscillator z1' = z2, z2' = -z1: from [1, 0], z = [cos t, -sin t]."""
    return np.array([z[1], -z[0]])


def ramp_after_two(t, z):
    """Derivative that jumps from 0 to 1 after t = 2: z(t) = max(0, t - 2)."""
    return [0.0 if t <= 2 else 1.0]


def oscillator_exact(t):
    return np.column_stack([np.cos(t), -np.sin(t)])


@pytest.fixture(scope="module")
def pendulum_ref():
    """Dense DOP853 solution of the pendulum at rtol = atol = 1e-12; call it as ref(t) -> (N, 2)."""
    sol = solve_ivp(
        pendulum, PEND_TSPAN, PEND_Z0, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=True
    )
    assert sol.success
    return lambda t: sol.sol(np.asarray(t)).T


def max_error(result, ref):
    return np.abs(result.Z - ref(result.t)).max()


# ---------------------------------------------------------------- 1. the result


def test_result_unpacks_to_t_and_Z_with_one_row_per_time():
    """`t, Z = ode45(...)` gives an increasing time vector from t0 to tf and Z[0] = z0."""
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    t, Z = result
    assert t is result.t and Z is result.Z
    assert Z.shape == (len(t), 2)
    assert t[0] == PEND_TSPAN[0] and t[-1] == PEND_TSPAN[1]
    assert np.all(np.diff(t) > 0)
    assert np.array_equal(Z[0], PEND_Z0)


def test_result_reports_counts_status_and_empty_event_lists():
    """A plain solve ends with status 0 (success), positive counts and no events."""
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    assert isinstance(result.nfev, int) and result.nfev > 0
    assert isinstance(result.nsteps, int) and result.nsteps > 0
    # Dormand-Prince needs 6 new evaluations per accepted step (7 stages, first-same-as-last).
    assert result.nfev >= 6 * result.nsteps
    assert result.status == 0
    assert result.success is True
    assert isinstance(result.message, str) and result.message
    assert result.t_events == [] and result.z_events == []


def test_nfev_counts_every_call_to_fun():
    """nfev is the number of times the right-hand side was actually evaluated."""
    calls = []

    def counted(t, z):
        calls.append(t)
        return pendulum(t, z)

    result = ode45(counted, PEND_TSPAN, PEND_Z0)
    assert result.nfev == len(calls)


# ------------------------------------------------ 2. two-element tspan: Refine = 4


def test_two_element_tspan_outputs_four_points_per_step():
    """Each step contributes 3 interior points plus its end (MATLAB's Refine = 4)."""
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    assert len(result.t) - 1 == 4 * result.nsteps


def test_refine_points_are_equally_spaced_inside_each_step():
    """The 4 intervals of every step have the same length (quarters of the step)."""
    t = ode45(pendulum, PEND_TSPAN, PEND_Z0).t
    gaps = np.diff(t).reshape(-1, 4)
    assert np.allclose(gaps, gaps[:, :1], rtol=1e-9, atol=0)
    # The steps really vary in size, so the check above is not trivially true.
    assert gaps[:, 0].max() > 1.5 * gaps[:, 0].min()


def test_refine_one_outputs_only_the_step_ends():
    """refine=1 returns one point per step, and the same steps as refine=4."""
    coarse = ode45(pendulum, PEND_TSPAN, PEND_Z0, refine=1)
    fine = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    assert len(coarse.t) - 1 == coarse.nsteps
    assert np.array_equal(coarse.t, fine.t[::4])
    assert np.allclose(coarse.Z, fine.Z[::4], rtol=0, atol=1e-14)


def test_refine_points_match_reference_at_default_tolerance(pendulum_ref):
    """Interpolated and step-end points are all within 1e-2 rad of the exact pendulum."""
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    assert max_error(result, pendulum_ref) < 1e-2


def test_refine_points_are_as_accurate_as_step_ends(pendulum_ref):
    """The interpolant adds no error of its own: tighter tolerances shrink it everywhere."""
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0, **TIGHT)
    err = np.abs(result.Z - pendulum_ref(result.t)).max(axis=1)
    at_ends, inside = err[::4], np.delete(err, np.s_[::4])
    assert inside.max() < 1e-6
    assert inside.max() < 2 * at_ends.max()


# ---------------------------------------------------------- 3. requested times


def test_long_tspan_gives_output_exactly_at_requested_times(pendulum_ref):
    """tspan = linspace(0, 10, 401) returns exactly those times, with accurate values."""
    tspan = np.linspace(0, 10, 401)
    result = ode45(pendulum, tspan, PEND_Z0)
    assert np.array_equal(result.t, tspan)
    assert result.Z.shape == (401, 2)
    assert max_error(result, pendulum_ref) < 1e-2
    tight = ode45(pendulum, tspan, PEND_Z0, **TIGHT)
    assert np.array_equal(tight.t, tspan)
    assert max_error(tight, pendulum_ref) < 1e-6


# --------------------------------------------------- 4. MATLAB's default options


def test_default_tolerances_are_matlab_rtol_1e3_atol_1e6():
    """Leaving rtol/atol/max_step out is the same as rtol=1e-3, atol=1e-6, max_step=span/10."""
    default = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    explicit = ode45(pendulum, PEND_TSPAN, PEND_Z0, rtol=1e-3, atol=1e-6, max_step=1.0)
    assert np.array_equal(default.t, explicit.t)
    assert np.array_equal(default.Z, explicit.Z)


def test_pendulum_default_within_1e2_and_tight_within_1e6(pendulum_ref):
    """Default tolerances give ~1e-2 rad accuracy; rtol=1e-8, atol=1e-10 gives 1e-6."""
    default = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    tight = ode45(pendulum, PEND_TSPAN, PEND_Z0, **TIGHT)
    assert max_error(default, pendulum_ref) < 1e-2
    assert max_error(tight, pendulum_ref) < 1e-6
    assert max_error(tight, pendulum_ref) < 1e-3 * max_error(default, pendulum_ref)


def test_default_max_step_is_a_tenth_of_the_span():
    """For dz/dt = 1 the error estimate is zero, so only max_step (span/10) limits the steps."""
    result = ode45(lambda t, z: [1.0], [0.0, 10.0], [0.0], refine=1)
    steps = np.diff(result.t)
    assert steps.max() <= 1.0 * (1 + 1e-12)
    assert np.allclose(result.Z[:, 0], result.t, rtol=0, atol=1e-12)  # z = t exactly


def test_max_step_inf_allows_longer_steps():
    """With max_step=inf the error-free problem takes steps longer than span/10."""
    result = ode45(lambda t, z: [1.0], [0.0, 10.0], [0.0], refine=1, max_step=np.inf)
    assert np.diff(result.t).max() > 1.0
    assert np.allclose(result.Z[:, 0], result.t, rtol=0, atol=1e-12)


def test_explicit_max_step_is_respected():
    """max_step=0.25 caps every step at 0.25 s."""
    result = ode45(lambda t, z: [1.0], [0.0, 10.0], [0.0], refine=1, max_step=0.25)
    assert np.diff(result.t).max() <= 0.25 * (1 + 1e-12)


# ------------------------------------------------- 5. problems with exact answers


def test_exponential_decay_matches_exp():
    """dz/dt = -z from z(0) = 1 gives exp(-t), to within the requested tolerance."""
    default = ode45(decay, [0.0, 5.0], [1.0])
    assert np.allclose(default.Z[:, 0], np.exp(-default.t), rtol=1e-3, atol=1e-6)
    tight = ode45(decay, [0.0, 5.0], [1.0], rtol=1e-6, atol=1e-9)
    assert np.abs(tight.Z[:, 0] - np.exp(-tight.t)).max() < 5e-6


def test_harmonic_oscillator_matches_cos_and_sin():
    """z1' = z2, z2' = -z1 from [1, 0] traces [cos t, -sin t]."""
    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], rtol=1e-6, atol=1e-9)
    assert np.abs(result.Z - oscillator_exact(result.t)).max() < 1e-5
    default = ode45(oscillator, [0.0, 10.0], [1.0, 0.0])
    assert np.abs(default.Z - oscillator_exact(default.t)).max() < 1e-2


def test_backward_integration_two_element_tspan():
    """Integrating dz/dt = -z from t = 1 back to 0 recovers z(0) = 1 (z = exp(-t))."""
    result = ode45(decay, [1.0, 0.0], [np.exp(-1.0)])
    assert result.t[0] == 1.0 and result.t[-1] == 0.0
    assert np.all(np.diff(result.t) < 0)
    assert len(result.t) - 1 == 4 * result.nsteps
    # a global error of a few 1e-4 is what rtol=1e-3 gives on [0, 10] s (as without breakpoints)
    assert np.max(np.abs(result.Z[:, 0] - np.exp(-result.t))) < 1e-3


def test_backward_integration_requested_times():
    """A decreasing tspan vector is returned as given, with the oscillator's exact values."""
    tspan = np.linspace(2 * np.pi, 0.0, 41)
    result = ode45(oscillator, tspan, [1.0, 0.0], rtol=1e-8, atol=1e-10)
    assert np.array_equal(result.t, tspan)
    assert np.abs(result.Z - oscillator_exact(tspan)).max() < 1e-6


# ------------------------------------------------------------- 6. breakpoints


def test_breakpoint_makes_jump_in_derivative_exact():
    """With breakpoints=[2] the ramp max(0, t - 2) is reproduced to rounding, t = 2 included."""
    result = ode45(ramp_after_two, [0.0, 5.0], [0.0], breakpoints=[2.0])
    assert 2.0 in result.t
    assert np.all(np.diff(result.t) > 0)
    assert result.t[-1] == 5.0
    assert np.abs(result.Z[:, 0] - np.maximum(0.0, result.t - 2.0)).max() < 1e-10


def test_breakpoints_outside_span_are_ignored():
    """Breakpoints before t0, after tf or on the ends change nothing."""
    plain = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    ignored = ode45(pendulum, PEND_TSPAN, PEND_Z0, breakpoints=[-1.0, 0.0, 10.0, 12.0])
    assert np.array_equal(plain.t, ignored.t)
    assert np.array_equal(plain.Z, ignored.Z)


def test_requested_time_at_breakpoint_gets_left_side_value():
    """A tspan vector containing t = 2 gets one row there, z(2) = 0 (the value before the jump)."""
    tspan = np.linspace(0.0, 5.0, 11)  # contains 2.0 exactly
    result = ode45(ramp_after_two, tspan, [0.0], breakpoints=[2.0])
    assert np.array_equal(result.t, tspan)
    assert abs(result.Z[tspan == 2.0, 0][0]) < 1e-12
    assert np.abs(result.Z[:, 0] - np.maximum(0.0, tspan - 2.0)).max() < 1e-10


def ramp_after_two_strict(t, z):
    """Same ramp, but the jump written with `t < 2`, so fun(2) already gives the new side."""
    return [0.0 if t < 2 else 1.0]


@pytest.mark.parametrize(
    ("fun", "tspan", "z0"),
    [(ramp_after_two_strict, [0.0, 5.0], 0.0), (ramp_after_two, [5.0, 0.0], 3.0)],
    ids=["forward-t<2", "backward-t<=2"],
)
def test_breakpoint_exact_whichever_side_owns_the_jump(fun, tspan, z0):
    """The ramp max(0, t - 2) is exact with breakpoints=[2] whatever fun returns at t = 2."""
    result = ode45(fun, tspan, [z0], breakpoints=[2.0])
    assert 2.0 in result.t
    assert np.abs(result.Z[:, 0] - np.maximum(0.0, result.t - 2.0)).max() < 1e-10


def test_breakpoint_backward_with_matching_convention():
    """Backward from t = 5 (z = 3), with fun(2) on the approaching side (`t < 2`), is exact."""
    result = ode45(ramp_after_two_strict, [5.0, 0.0], [3.0], breakpoints=[2.0])
    assert 2.0 in result.t
    assert np.all(np.diff(result.t) < 0)
    assert np.abs(result.Z[:, 0] - np.maximum(0.0, result.t - 2.0)).max() < 1e-10


# ------------------------------------------------------------------ 7. events


def cos_zero(direction=0, terminal=False):
    """Event z1 = cos t = 0, at t = pi/2 + k pi."""
    return event(lambda t, z: z[0], terminal=terminal, direction=direction)


def test_terminal_event_stops_at_first_zero_of_cos():
    """A terminal event on z1 = cos t going down stops at t = pi/2, state [0, -1]."""
    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], events=cos_zero(-1, True), **TIGHT)
    assert result.status == 1 and result.success
    assert len(result.t_events) == 1 and result.t_events[0].shape == (1,)
    assert abs(result.t_events[0][0] - np.pi / 2) < 1e-6
    assert np.allclose(result.z_events[0], [[0.0, -1.0]], rtol=0, atol=1e-6)
    assert result.t[-1] == result.t_events[0][0]
    assert np.array_equal(result.Z[-1], result.z_events[0][0])
    assert np.all(np.diff(result.t) > 0)
    assert result.Z.shape == (len(result.t), 2)


@pytest.mark.parametrize(
    ("direction", "k_values"),
    [(0, [0, 1, 2]), (-1, [0, 2]), (1, [1])],
    ids=["either-way", "downward", "upward"],
)
def test_nonterminal_event_records_zeros_filtered_by_direction(direction, k_values):
    """cos t crosses zero at pi/2 + k pi in [0, 10]; down for even k, up for odd k."""
    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], events=cos_zero(direction), **TIGHT)
    expected = np.pi / 2 + np.pi * np.array(k_values)
    assert result.status == 0 and result.t[-1] == 10.0
    assert result.t_events[0].shape == expected.shape
    assert np.abs(result.t_events[0] - expected).max() < 1e-6
    assert result.z_events[0].shape == (len(expected), 2)
    assert np.abs(result.z_events[0] - oscillator_exact(expected)).max() < 1e-6


def test_terminal_event_with_requested_times():
    """With a tspan vector, output is the requested times before pi/2, then the event point."""
    tspan = np.linspace(0.0, 10.0, 101)
    result = ode45(oscillator, tspan, [1.0, 0.0], events=cos_zero(-1, True), **TIGHT)
    before = tspan[tspan < np.pi / 2]
    assert result.status == 1
    assert np.array_equal(result.t[:-1], before)
    assert result.t[-1] == result.t_events[0][0]
    assert abs(result.t[-1] - np.pi / 2) < 1e-6
    assert np.array_equal(result.Z[-1], result.z_events[0][0])
    assert np.abs(result.Z - oscillator_exact(result.t)).max() < 1e-6


def test_several_events_in_a_list():
    """cos t = 0 is logged at pi/2; -sin t rising through 0 (at t = pi) ends the solve."""
    events = [cos_zero(0), event(lambda t, z: z[1], terminal=True, direction=1)]
    # refine=1 keeps clear of the refine/terminal-event IndexError tested below.
    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], events=events, refine=1, **TIGHT)
    assert result.status == 1
    assert len(result.t_events) == 2 and len(result.z_events) == 2
    assert np.abs(result.t_events[0] - [np.pi / 2]).max() < 1e-6
    assert np.abs(result.t_events[1] - [np.pi]).max() < 1e-6
    assert abs(result.t[-1] - np.pi) < 1e-6
    assert np.allclose(result.Z[-1], [-1.0, 0.0], rtol=0, atol=1e-6)


def test_terminal_event_early_in_a_step():
    """dz/dt = 1 (z = t) stopped by the event z = c ends at t = c, wherever c falls in a step."""

    def one(t, z):
        return [1.0]

    ends = ode45(one, [0.0, 10.0], [0.0], refine=1).t  # the steps do not depend on events
    c = ends[5] + 0.1 * (ends[6] - ends[5])  # inside the first quarter of a step
    result = ode45(one, [0.0, 10.0], [0.0], events=event(lambda t, z: z[0] - c, terminal=True))
    assert result.status == 1
    assert abs(result.t[-1] - c) < 1e-12 and abs(result.Z[-1, 0] - c) < 1e-12


def test_terminal_event_late_in_a_step():
    """Same ramp with c in the last part of a step: ends at t = c, z = c, increasing times."""

    def one(t, z):
        return [1.0]

    ends = ode45(one, [0.0, 10.0], [0.0], refine=1).t
    c = ends[5] + 0.6 * (ends[6] - ends[5])
    result = ode45(one, [0.0, 10.0], [0.0], events=event(lambda t, z: z[0] - c, terminal=True))
    assert result.status == 1
    assert abs(result.t[-1] - c) < 1e-12 and abs(result.Z[-1, 0] - c) < 1e-12
    assert np.all(np.diff(result.t) > 0)


def test_scipy_style_event_function_is_accepted():
    """A plain function with .terminal and .direction attributes works like vdlab.event."""

    def hits_zero(t, z):
        return z[0]

    hits_zero.terminal = True
    hits_zero.direction = -1
    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], events=hits_zero, **TIGHT)
    assert result.status == 1
    assert abs(result.t[-1] - np.pi / 2) < 1e-6


def test_event_on_pendulum_matches_reference(pendulum_ref):
    """The pendulum's first return through theta = 0 (downward) matches DOP853's event time."""
    down = event(lambda t, z: z[0], terminal=True, direction=-1)
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0, events=down, **TIGHT)

    def theta(t, z):
        return z[0]

    theta.terminal, theta.direction = True, -1
    ref = solve_ivp(
        pendulum, PEND_TSPAN, PEND_Z0, method="DOP853", rtol=1e-12, atol=1e-12, events=theta
    )
    assert result.status == 1
    assert abs(result.t_events[0][0] - ref.t_events[0][0]) < 1e-6


def test_event_rejects_non_callable():
    """vdlab.event needs a function."""
    with pytest.raises(TypeError, match="fun"):
        event(3.0)


# ------------------------------------------------------------- 8. bad input


@pytest.mark.parametrize(
    "tspan",
    [[0.0], [0.0, np.nan], [0.0, 2.0, 1.0], [0.0, 1.0, 1.0, 2.0], [1.0, 1.0], "abc"],
    ids=["one-element", "nan", "non-monotonic", "repeated", "zero-length", "string"],
)
def test_bad_tspan_is_rejected_naming_tspan(tspan):
    """tspan needs two or more finite, strictly monotonic times."""
    with pytest.raises((ValueError, TypeError), match="tspan"):
        ode45(decay, tspan, [1.0])


@pytest.mark.parametrize(
    "z0",
    [[], [np.nan, 0.0], [np.inf, 0.0], [[1.0, 2.0], [3.0, 4.0]], ["a", "b"]],
    ids=["empty", "nan", "inf", "matrix", "strings"],
)
def test_bad_z0_is_rejected_naming_z0(z0):
    """z0 must be a non-empty flat list of finite numbers."""
    with pytest.raises((ValueError, TypeError), match="z0"):
        ode45(oscillator, [0.0, 1.0], z0)


def test_non_callable_fun_is_rejected():
    """fun must be a function."""
    with pytest.raises(TypeError, match="fun"):
        ode45([1.0, 2.0], [0.0, 1.0], [1.0, 0.0])


@pytest.mark.parametrize(
    ("returned", "pattern"),
    [
        ([1.0, 2.0, 3.0], "length|shape"),
        (None, "return"),
        ([np.nan, 0.0], "non-finite"),
        ([np.inf, 0.0], "non-finite"),
    ],
    ids=["wrong-length", "none", "nan", "inf"],
)
def test_bad_derivative_is_reported_in_plain_words(returned, pattern):
    """A derivative of the wrong length, None, NaN or inf is caught at t0 with a clear message."""
    with pytest.raises((ValueError, TypeError), match=pattern):
        ode45(lambda t, z: returned, [0.0, 1.0], [1.0, 0.0])


@pytest.mark.parametrize(
    ("options", "name"),
    [
        ({"rtol": 0.0}, "rtol"),
        ({"rtol": -1e-3}, "rtol"),
        ({"atol": -1e-6}, "atol"),
        ({"atol": [1e-6, 1e-6, 1e-6]}, "atol"),
        ({"max_step": 0.0}, "max_step"),
        ({"max_step": -1.0}, "max_step"),
        ({"max_step": np.nan}, "max_step"),
        ({"first_step": 0.0}, "first_step"),
        ({"refine": 0}, "refine"),
        ({"refine": 2.5}, "refine"),
        ({"events": [event(lambda t, z: z[0]), 3]}, "events"),
        ({"breakpoints": [np.nan]}, "breakpoints"),
    ],
    ids=[
        "rtol-zero",
        "rtol-negative",
        "atol-negative",
        "atol-wrong-length",
        "max_step-zero",
        "max_step-negative",
        "max_step-nan",
        "first_step-zero",
        "refine-zero",
        "refine-fraction",
        "events-non-callable",
        "breakpoints-nan",
    ],
)
def test_bad_option_is_rejected_naming_it(options, name):
    """Each option is checked before solving and the error names the option."""
    with pytest.raises((ValueError, TypeError), match=name):
        ode45(oscillator, [0.0, 1.0], [1.0, 0.0], **options)


def test_non_callable_single_event_is_rejected_naming_events():
    """events must be a function or a list of functions; a number is reported as such."""
    with pytest.raises(TypeError, match="events"):
        ode45(oscillator, [0.0, 1.0], [1.0, 0.0], events=5)


def test_solution_blowing_up_stops_with_status_minus_one_and_warning():
    """dz/dt = z**2 from z(0) = 1 is 1/(1 - t), infinite at t = 1: the solve stops just before.

    The accepted state is always finite (SciPy rejects steps with non-finite
    derivatives), so _diagnose_failure takes its step-size-collapse branch:
    status -1, success False and a RuntimeWarning, not a ValueError.
    """
    with pytest.warns(RuntimeWarning, match="stopped at t ="):
        result = ode45(lambda t, z: z**2, [0.0, 2.0], [1.0])
    assert result.status == -1 and not result.success
    assert "stopped" in result.message
    assert 0.99 < result.t[-1] < 1.0
    assert np.isfinite(result.Z).all()
    early = result.t < 0.9
    assert np.allclose(result.Z[early, 0], 1.0 / (1.0 - result.t[early]), rtol=1e-2)


def test_matlab_column_z0_is_flattened():
    """A MATLAB-style column [[1], [0]] is taken as the flat state [1, 0]."""
    result = ode45(oscillator, [0.0, 2.0], [[1.0], [0.0]], rtol=1e-8, atol=1e-10)
    assert result.Z.shape == (len(result.t), 2)
    assert np.array_equal(result.Z[0], [1.0, 0.0])
    assert np.abs(result.Z - oscillator_exact(result.t)).max() < 1e-6


# --------------------------------------------------------- 9. list derivatives


def test_fun_returning_a_list_is_accepted():
    """A right-hand side written as `return [z[1], -z[0]]` gives the same oscillator."""
    as_list = ode45(lambda t, z: [z[1], -z[0]], [0.0, 10.0], [1.0, 0.0], **TIGHT)
    assert np.abs(as_list.Z - oscillator_exact(as_list.t)).max() < 1e-6
    as_array = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], **TIGHT)
    assert np.array_equal(as_list.t, as_array.t)


# ------------------------------------------------------------- found in review


def test_first_step_longer_than_a_breakpoint_segment():
    """first_step=1 s on [0, 10] s with a breakpoint at 0.5 s still solves dz/dt = -z."""
    result = ode45(decay, [0.0, 10.0], [1.0], first_step=1.0, breakpoints=[0.5])
    # rtol=1e-3 allows a global error of a few 1e-4 on [0, 10] s, breakpoint or not
    assert np.max(np.abs(result.Z[:, 0] - np.exp(-result.t))) < 1e-3


# ------------------------------------------- 10. solve: ode45 with a stiff fallback

# Session 3's wheel with a tiny inertia J = 1e-4 kg*m^2: the wheel's slip dynamics
# are ~1e5 times faster than the car's, so ode45's step is held at its stability limit.
STIFF_TYRE = {"m": 300.0, "J": 1e-4, "R": 0.3, "B": 0.18, "C": 1.5, "D": 3000.0, "T": -300.0}
STIFF_Z0 = [0.0, 100 / 3.6, 100 / 3.6 / 0.3]


def stiff_tyre(t, z):
    return tyre_forces_eom(t, z, **STIFF_TYRE)


def van_der_pol(t, z, mu=1000.0):
    return np.array([z[1], mu * (1 - z[0] ** 2) * z[1] - z[0]])


def test_solve_is_ode45_on_a_non_stiff_problem():
    """On the handout's pendulum solve() returns exactly what ode45 returns, and says so."""
    a = solve(pendulum, PEND_TSPAN, PEND_Z0)
    b = ode45(pendulum, PEND_TSPAN, PEND_Z0)
    assert a.method == "ode45" == b.method
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)
    assert a.nfev == b.nfev and a.nsteps == b.nsteps


def test_solve_switches_to_lsoda_on_a_stiff_tyre_and_matches_radau():
    """J = 1e-4: solve() hands over to LSODA early; states agree with Radau at rtol = 1e-11."""
    times = np.linspace(0.0, 8.0, 81)
    ref = solve_ivp(stiff_tyre, [0.0, 8.0], STIFF_Z0, method="Radau", rtol=1e-11, atol=1e-10,
                    t_eval=times)
    assert ref.success
    result = solve(stiff_tyre, times, STIFF_Z0, rtol=1e-8, atol=1e-8)
    assert result.method.startswith("ode45, then LSODA")
    assert "stiff" in result.message
    assert np.array_equal(result.t, times)
    scale = np.abs(ref.y.T).max(axis=0)
    assert (np.abs(result.Z - ref.y.T).max(axis=0) / scale < 1e-8).all()
    # ode45 alone would need ~1e5 steps here; the switch keeps it to a few hundred.
    assert result.nsteps < 2000


def test_solve_stiff_output_keeps_refine_four_points_per_step():
    """After the switch a two-element tspan still gives 4 points per step, whichever solver."""
    result = solve(stiff_tyre, [0.0, 8.0], STIFF_Z0)
    assert "LSODA" in result.method
    assert len(result.t) - 1 == 4 * result.nsteps
    assert np.all(np.diff(result.t) > 0)


def test_solve_van_der_pol_matches_radau():
    """Van der Pol with mu = 1000 (the classic stiff test) against Radau at rtol = 1e-11."""
    times = np.linspace(0.0, 1000.0, 101)
    ref = solve_ivp(van_der_pol, [0.0, 1000.0], [2.0, 0.0], method="Radau", rtol=1e-11,
                    atol=1e-11, t_eval=times)
    result = solve(van_der_pol, times, [2.0, 0.0], rtol=1e-8, atol=1e-8)
    assert "LSODA" in result.method
    assert np.abs(result.Z[:, 0] - ref.y[0]).max() < 1e-4  # |z1| ~ 2


@pytest.mark.timeout(60)
def test_solve_hands_over_when_ode45_sits_at_its_stability_limit():
    """y' = -lam (y - cos t), lam = 1e3: too few steps to be "slow", so the switch is Hairer's
    stiffness test (|h lam| at the boundary); the result matches the exact solution."""
    lam = 1e3
    times = np.linspace(0.0, 1.0, 51)
    # MATLAB's default tolerances: tighter ones make accuracy, not stability, hold the step
    result = solve(lambda t, y: [-lam * (y[0] - np.cos(t))], times, [0.0])
    assert result.method.startswith("ode45, then LSODA")
    assert "stability limit" in result.message
    exact = (lam**2 * np.cos(times) + lam * np.sin(times) - lam**2 * np.exp(-lam * times)) / (
        lam**2 + 1)
    assert np.abs(result.Z[:, 0] - exact).max() < 2e-3  # rtol = 1e-3 of |y| <= 1


def test_ode45_on_a_stiff_problem_fails_fast_and_names_solve():
    """ode45 itself stays Dormand-Prince; on van der Pol it stops at once with advice."""
    with pytest.raises(RuntimeError, match=r"max_steps = 50000.*vdlab\.solve"):
        ode45(van_der_pol, [0.0, 3000.0], [2.0, 0.0])


def test_solve_terminal_event_after_the_switch_ends_at_the_event():
    """Braking with J = 1e-4: the stop Vx = 0 is found by LSODA; exact by the momentum invariant.

    d/dt (m R Vx + J omega) = T, and car and wheel stop together, so
    t_stop = (m R Vx0 + J omega0) / |T|.
    """
    p = STIFF_TYRE
    stop = event(lambda t, z: z[1], terminal=True, direction=-1)
    result = solve(stiff_tyre, [0.0, 12.0], STIFF_Z0, events=stop, rtol=1e-8, atol=1e-10)
    t_exact = (p["m"] * p["R"] * STIFF_Z0[1] + p["J"] * STIFF_Z0[2]) / abs(p["T"])
    assert result.status == 1 and "LSODA" in result.method
    assert abs(result.t[-1] - t_exact) < 1e-6 * t_exact
    assert result.t[-1] == result.t_events[0][0] == result.te[0]
    assert np.array_equal(result.Z[-1], result.z_events[0][0])


def test_solve_never_evaluates_a_breakpoint_after_the_switch():
    """A breakpoint inside the stiff stretch is never passed to fun; output is labelled with it."""
    seen = []

    def recorded(t, z):
        seen.append(t)
        return stiff_tyre(t, z)

    result = solve(recorded, [0.0, 4.0], STIFF_Z0, breakpoints=[2.0])
    assert "LSODA" in result.method
    assert 2.0 not in seen
    assert 2.0 in result.t


# ------------------------------------------------------- 11. MATLAB habits that work

@pytest.mark.parametrize(
    ("matlab", "python"),
    [
        ({"RelTol": 1e-6}, {"rtol": 1e-6}),
        ({"AbsTol": 1e-9}, {"atol": 1e-9}),
        ({"MaxStep": 0.25}, {"max_step": 0.25}),
        ({"InitialStep": 1e-3}, {"first_step": 1e-3}),
        ({"Refine": 1}, {"refine": 1}),
        ({"Events": "cos_zero"}, {"events": "cos_zero"}),
        ({"reltol": 1e-6, "ABSTOL": 1e-9}, {"rtol": 1e-6, "atol": 1e-9}),
    ],
    ids=["RelTol", "AbsTol", "MaxStep", "InitialStep", "Refine", "Events", "any-case"],
)
def test_matlab_option_spellings_mean_the_python_options(matlab, python):
    """ode45(..., RelTol=1e-6) is ode45(..., rtol=1e-6), and so on for each odeset name."""
    def resolve(options):
        return {k: cos_zero(-1, True) if v == "cos_zero" else v for k, v in options.items()}

    a = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], **resolve(matlab))
    b = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], **resolve(python))
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)
    assert not np.array_equal(a.t, ode45(oscillator, [0.0, 10.0], [1.0, 0.0]).t)


def test_odeset_options_as_the_fourth_argument():
    """opts = odeset('RelTol', 1e-6, 'AbsTol', 1e-9); ode45(f, tspan, z0, opts), as in MATLAB."""
    opts = odeset("RelTol", 1e-6, "AbsTol", 1e-9)
    assert opts == {"rtol": 1e-6, "atol": 1e-9}
    a = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], opts)
    b = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], rtol=1e-6, atol=1e-9)
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)
    assert odeset(RelTol=1e-6, atol=1e-9) == opts
    assert np.array_equal(solve(oscillator, [0.0, 10.0], [1.0, 0.0], opts).Z, a.Z)


def test_plain_options_dict_as_the_fourth_argument():
    """A dict written by hand, in either spelling, works like odeset's."""
    a = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], {"RelTol": 1e-6, "max_step": 0.5})
    b = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], rtol=1e-6, max_step=0.5)
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)


def test_matlab_style_event_function():
    """An event returning (value, isterminal, direction) stops at cos t = 0 going down: pi/2."""
    def events(t, z):
        return z[0], 1, -1

    result = ode45(oscillator, [0.0, 10.0], [1.0, 0.0], events=events, **TIGHT)
    assert result.status == 1
    assert abs(result.t[-1] - np.pi / 2) < 1e-6
    assert abs(result.te[0] - np.pi / 2) < 1e-6 and result.ie.tolist() == [0]


def test_matlab_style_vector_events_and_te_ze_ie():
    """Two events in one function: te, ze, ie list every crossing in time order, as in MATLAB.

    z1 = cos t crosses 0 at pi/2 + k pi, z2 = -sin t at k pi; neither is terminal here.
    """
    def events(t, z):
        return [z[0], z[1]], [0, 0], [0, 0]

    result = ode45(oscillator, [0.0, 7.0], [1.0, 0.0], events=events, **TIGHT)
    expected_t = np.array([np.pi / 2, np.pi, 3 * np.pi / 2, 2 * np.pi])
    assert np.abs(result.te - expected_t).max() < 1e-6
    assert result.ie.tolist() == [0, 1, 0, 1]
    assert result.ze.shape == (4, 2)
    assert np.abs(result.ze - oscillator_exact(expected_t)).max() < 1e-6
    assert np.abs(result.t_events[0] - expected_t[::2]).max() < 1e-6


def test_column_tspan_is_a_tspan():
    """tspan = [0; 10] (a column, [[0], [10]] in Python) gives the same solve as [0, 10]."""
    a = ode45(oscillator, [[0.0], [10.0]], [1.0, 0.0])
    b = ode45(oscillator, [0.0, 10.0], [1.0, 0.0])
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)


def test_column_return_vector_from_fun():
    """fun returning zdot = [z2; -z1] as an (n, 1) column is read as the flat derivative."""
    a = ode45(lambda t, z: np.array([[z[1]], [-z[0]]]), [0.0, 10.0], [1.0, 0.0])
    b = ode45(oscillator, [0.0, 10.0], [1.0, 0.0])
    assert np.array_equal(a.t, b.t) and np.array_equal(a.Z, b.Z)


def test_matlab_copy_habit_is_refused_and_the_fix_works():
    """`zdot = z; zdot[0] = ...` raises the aliasing message; `zdot = z.copy()` solves it."""
    def habit(t, z):
        zdot = z
        zdot[0] = z[1]
        zdot[1] = -z[0]
        return zdot

    def fixed(t, z):
        zdot = z.copy()
        zdot[0] = z[1]
        zdot[1] = -z[0]
        return zdot

    z0 = np.array([1.0, 0.0])
    with pytest.raises(ValueError, match="np.zeros_like"):
        ode45(habit, [0.0, 10.0], z0)
    assert np.array_equal(z0, [1.0, 0.0])
    result = ode45(fixed, [0.0, 10.0], z0, **TIGHT)
    assert np.abs(result.Z - oscillator_exact(result.t)).max() < 1e-6


def test_results_never_share_memory_with_inputs_or_each_other():
    """z0 is not modified, and Z, the event states and z0 are separate arrays."""
    z0 = np.array([1.0, 0.0])
    result = ode45(oscillator, [0.0, 10.0], z0, events=cos_zero(0))
    assert np.array_equal(z0, [1.0, 0.0])
    assert not np.shares_memory(result.Z, z0)
    assert not np.shares_memory(result.Z, result.z_events[0])
    result.Z[:] = 0.0  # scribbling on one result changes nothing else
    assert np.array_equal(z0, [1.0, 0.0])
    assert np.abs(result.z_events[0] - oscillator_exact(result.t_events[0])).max() < 1e-2


def test_own_dormand_prince_steps_like_scipys_rk45():
    """ode45's stepper is SciPy's RK45 algorithm: the same steps and states, to rounding.

    (Sums taken in another order change the error norm in its last bits, and
    the step-size rule error**(-1/5) carries that into the 1e-11 place.)
    """
    from scipy.integrate import RK45

    stepper = RK45(pendulum, 0.0, np.array(PEND_Z0), 10.0, max_step=1.0, rtol=1e-3, atol=1e-6)
    ends, states = [], []
    while stepper.status == "running":
        stepper.step()
        ends.append(stepper.t)
        states.append(stepper.y.copy())
    result = ode45(pendulum, PEND_TSPAN, PEND_Z0, refine=1)
    assert len(result.t) - 1 == len(ends)
    assert np.allclose(result.t[1:], ends, rtol=1e-9, atol=0)
    assert np.abs(result.Z[1:] - np.array(states)).max() < 1e-10  # |z| ~ 0.5


@pytest.mark.timeout(30)
def test_own_tableau_is_dormand_prince_as_scipy_has_it():
    """vdlab.ode._dopri's named constants are the Dormand-Prince tableau SciPy's RK45 uses."""
    from scipy.integrate import RK45

    from vdlab.ode import _dopri as d

    A = np.zeros((6, 5))
    for i, row in enumerate([(), (d.A21,), (d.A31, d.A32), (d.A41, d.A42, d.A43),
                             (d.A51, d.A52, d.A53, d.A54),
                             (d.A61, d.A62, d.A63, d.A64, d.A65)]):
        A[i, :len(row)] = row
    np.testing.assert_array_equal(A, RK45.A)
    np.testing.assert_array_equal([0, d.C2, d.C3, d.C4, d.C5, 1], RK45.C)
    np.testing.assert_array_equal([d.B1, 0, d.B3, d.B4, d.B5, d.B6], RK45.B)
    np.testing.assert_array_equal([d.E1, 0, d.E3, d.E4, d.E5, d.E6, d.E7], RK45.E)
    np.testing.assert_allclose(d.P, RK45.P, rtol=1e-15, atol=1e-15)
    # the order conditions themselves, independent of SciPy: weights sum to 1, rows to C
    assert sum((d.B1, d.B3, d.B4, d.B5, d.B6)) == pytest.approx(1, abs=1e-15)
    np.testing.assert_allclose(A.sum(axis=1), [0, d.C2, d.C3, d.C4, d.C5, 1], atol=1e-14)


# ------------------------------------------------- 12. events that misbehave later (issue 20)


def _oscillate(t, z):
    return np.array([z[1], -z[0]])


@pytest.mark.timeout(30)
@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_an_event_going_nan_later_is_an_error_naming_the_event_and_the_time(bad):
    """sqrt of a negative number after t = 2: the crossing at 3 pi/2 would be missed silently."""
    def ev(t, z):
        return z[0] if t < 2 else bad

    with pytest.raises(ValueError, match=r"the event events returned (nan|inf) at t = 2\.\d+ s"):
        ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=ev)


@pytest.mark.timeout(30)
def test_a_matlab_event_changing_length_later_is_an_error():
    def ev(t, z):
        values = [z[0], z[1]] if t < 3 else [z[0]]
        return values, [0] * len(values), [0] * len(values)

    with pytest.raises(ValueError, match=r"events returned 2 value\(s\) at the start but 1 at "
                                         r"t = 3\.\d+ s"):
        solve(_oscillate, [0.0, 10.0], [1.0, 0.0], events=ev)


@pytest.mark.timeout(30)
@pytest.mark.parametrize("first_tuple", [True, False])
def test_an_event_changing_form_later_is_an_error_not_an_indexerror(first_tuple):
    def ev(t, z):
        as_tuple = (t < 1) == first_tuple
        return (z[0], 1, -1) if as_tuple else z[0]

    with pytest.raises(TypeError, match=r"events returned .* at t = 1\.\d+ s: return the same "
                                        "form every time"):
        ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=ev)


@pytest.mark.timeout(30)
@pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")  # np.matrix, on purpose
@pytest.mark.parametrize("habit", [
    lambda t, z: (z[0], True, -1),                                # isterminal as True
    lambda t, z: (np.array([[z[0]]]), np.array([[1]]), np.array([[-1]])),  # (1, 1) columns
    lambda t, z: ([z[0]], [1.0], [-1.0]),                         # one-element lists
    lambda t, z: (np.matrix([[z[0]]]), 1, -1),                    # np.matrix
], ids=["True", "columns", "lists", "matrix"])
def test_matlab_event_habits_stop_at_the_first_downward_zero_of_cos(habit):
    result = ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=habit, **TIGHT)
    assert result.status == 1 and abs(result.t[-1] - np.pi / 2) < 1e-6


@pytest.mark.timeout(30)
def test_matlab_event_column_of_two_values():
    """value, isterminal and direction as (2, 1) columns, as MATLAB's [a; b] would be."""
    def ev(t, z):
        return (np.array([[z[0]], [z[1]]]), np.array([[0], [1]]), np.array([[0], [1]]))

    # z1 = -sin t rises through 0 at t = pi: terminal; z0 = cos t crosses at pi/2 first
    result = ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=ev, **TIGHT)
    assert result.status == 1 and abs(result.t[-1] - np.pi) < 1e-6
    assert result.ie.tolist() == [0, 1]


@pytest.mark.timeout(30)
@pytest.mark.parametrize("wrap", [lambda v: np.array([v]), lambda v: [v],
                                  lambda v: np.array([[v]])], ids=["array", "list", "column"])
def test_a_one_element_event_value_counts_as_its_number(wrap):
    stop = event(lambda t, z: wrap(z[0]), terminal=True, direction=-1)
    result = ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=stop, **TIGHT)
    assert result.status == 1 and abs(result.t[-1] - np.pi / 2) < 1e-6


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("returned", "pattern"), [
    ((0.5, 1), "a tuple of 2 items"),
    ([0.5, 1.0], "got a list"),
    ("0.5", "must return a number"),
    (None, "returned None"),
    ((0.5, 2, -1), "isterminal must be 0 or 1"),
])
def test_event_forms_that_cannot_be_read_are_refused_clearly(returned, pattern):
    with pytest.raises(TypeError if "isterminal" not in pattern else ValueError, match=pattern):
        ode45(_oscillate, [0.0, 10.0], [1.0, 0.0], events=lambda t, z: returned)


# ------------------------------------------------- 13. solve never refuses what ode45 finishes


@pytest.fixture(scope="module")
def iso_ride():
    """Notebook 02's rough ride: 120 s of an ISO 8608 class C road at 20 m/s, two masses."""
    import vdlab

    road = vdlab.iso8608_road("C", speed=20, duration=120, seed=0)
    args = (9.81, 40.0, 400.0, 22000.0, 190000.0, 2800.0)
    return lambda t, z: vdlab.quarter_2mass_eom(t, z, *args, road=road)


@pytest.mark.timeout(240)
def test_solve_finishes_the_120_s_iso_ride_that_ode45_finishes(iso_ride):
    """solve switched to LSODA, which restarts at each of the road's kinks, and gave up."""
    times = np.linspace(0.0, 120.0, 2401)
    a = ode45(iso_ride, times, [0.0] * 4)
    b = solve(iso_ride, times, [0.0] * 4)
    assert a.status == 0 and b.status == 0
    # never much more costly than staying with ode45
    assert b.nfev <= 1.1 * a.nfev
    scale = np.abs(a.Z).max(axis=0)
    assert (np.abs(a.Z - b.Z).max(axis=0) <= 1e-2 * scale).all()


@pytest.mark.timeout(120)
def test_a_step_budget_message_does_not_blame_default_tolerances():
    with pytest.raises(RuntimeError) as info:
        ode45(van_der_pol, [0.0, 3000.0], [2.0, 0.0])
    assert "loosen" not in str(info.value) and "max_steps=" in str(info.value)
    with pytest.raises(RuntimeError, match=r"loosen rtol/atol \(now 1e-08/1e-10\)"):
        ode45(van_der_pol, [0.0, 3000.0], [2.0, 0.0], rtol=1e-8, atol=1e-10)


# ------------------------------------------------- 14. time that floating point cannot resolve


@pytest.mark.timeout(30)
@pytest.mark.parametrize("t0", [1e15, -1e15, 1e12])
def test_a_tspan_too_short_for_its_size_is_refused(t0):
    """At t = 1e15 s doubles are 0.125 s apart: ode45 returned a wrong answer and a warning."""
    with pytest.raises(ValueError, match=r"tspan .* floating point can only tell times .* apart"):
        ode45(decay, [t0, t0 + 10.0], [1.0])


@pytest.mark.timeout(30)
def test_a_large_but_resolvable_t0_gives_the_shifted_answer():
    t0 = 1.7e9  # a Unix time: doubles 2.4e-7 s apart, fine for a 10 s span
    result = ode45(decay, [t0, t0 + 10.0], [1.0], **TIGHT)
    assert abs(result.Z[-1, 0] - np.exp(-10.0)) < 1e-6


# ------------------------------------------------- 15. options and habits from elsewhere


@pytest.mark.timeout(30)
def test_ode_options_maps_matlab_names_and_names_the_caller():
    from vdlab.ode.solver import ode_options

    assert ode_options({"RelTol": 1e-8, "ABSTOL": 1e-10, "Refine": 4.0}, "brake_to_stop") == \
        {"rtol": 1e-8, "atol": 1e-10, "refine": 4}
    allowed = ("rtol", "atol", "max_step", "first_step", "refine")
    assert ode_options({"MaxStep": 0.1}, "accelerate", allowed) == {"max_step": 0.1}
    with pytest.raises(TypeError, match=r"accelerate got an unknown option 'Events'.*rtol"):
        ode_options({"Events": None}, "accelerate", allowed)
    with pytest.raises(TypeError, match=r"brake_to_stop: the option rtol is given twice"):
        ode_options({"rtol": 1e-6, "RelTol": 1e-8}, "brake_to_stop")
    with pytest.raises(TypeError, match=r"unknown option 3"):
        ode_options({3: 1.0})


@pytest.mark.timeout(30)
@pytest.mark.parametrize("written", [
    lambda z, t: [z[1], -z[0]],              # unpacks nothing, indexes the float t
    lambda y, t: np.array([y[1], -y[0]]),
], ids=["z,t", "y,t"])
def test_odeint_argument_order_gets_a_hint(written):
    with pytest.raises(TypeError, match=r"ode45 calls fun\(t, z\), t first.*odeint.*f\(z, t\)"):
        ode45(written, [0.0, 1.0], [1.0, 0.0])


def _written_as(state: str, time: str):
    """An odeint-style right-hand side f(state, time): it indexes its first argument, so
    called with the time first it fails, as a student's would."""
    def fun(*args):
        return [args[0][1], -args[0][0]]
    fun.__signature__ = inspect.Signature(
        [inspect.Parameter(n, inspect.Parameter.POSITIONAL_OR_KEYWORD) for n in (state, time)])
    return fun


@pytest.mark.timeout(60)
@pytest.mark.parametrize("state", sorted(_validate.ODEINT_STATE_NAMES))
def test_the_solver_and_time_first_know_the_same_odeint_names(state):
    """One list of state names (vdlab._validate): ode45's hint and time_first's refusal
    recognise each name, as written and in capitals, with either name for the time."""
    for name, time in ((state, "t"), (state.upper(), "time")):
        fun = _written_as(name, time)
        with pytest.raises(TypeError, match=r"ode45 calls fun\(t, z\).*odeint"):
            ode45(fun, [0.0, 1.0], [1.0, 0.0])
        with pytest.raises(TypeError, match=rf"fun takes \({name}, {time}\).*odeint"):
            _validate.time_first(fun, "fun")
    _validate.time_first(_written_as("t", state), "fun")  # time first: nothing to say


@pytest.mark.timeout(30)
def test_a_plain_mistake_is_not_called_odeint_order():
    def wrong(t, z):
        return [z[2], -z[0]]  # IndexError of its own: no odeint hint

    with pytest.raises(IndexError):
        ode45(wrong, [0.0, 1.0], [1.0, 0.0])


@pytest.mark.timeout(30)
def test_solve_stiff_true_uses_lsoda_from_the_start_and_matches_radau():
    times = np.linspace(0.0, 8.0, 81)
    ref = solve_ivp(stiff_tyre, [0.0, 8.0], STIFF_Z0, method="Radau", rtol=1e-11, atol=1e-10,
                    t_eval=times)
    result = solve(stiff_tyre, times, STIFF_Z0, rtol=1e-8, atol=1e-8, stiff=True)
    assert result.method == "LSODA"
    scale = np.abs(ref.y.T).max(axis=0)
    assert (np.abs(result.Z - ref.y.T).max(axis=0) / scale < 1e-7).all()
    with pytest.raises(TypeError, match="stiff must be True or False"):
        solve(stiff_tyre, times, STIFF_Z0, stiff="yes")


@pytest.mark.timeout(30)
def test_a_requested_time_one_float_past_a_breakpoint_is_in_the_output():
    """The explorers ask for b and the next float after it, to draw a jump: both come back."""
    just_after = float(np.nextafter(2.0, 3.0))
    times = np.array([0.0, 1.0, 2.0, just_after, 2.5, 3.0])
    for stiff in (None, False, True):
        options = {"breakpoints": [2.0], "rtol": 1e-8, "atol": 1e-12}
        result = ode45(ramp_after_two, times, [0.0], **options) if stiff is None else \
            solve(ramp_after_two, times, [0.0], stiff=stiff, **options)
        assert np.array_equal(result.t, times)
        assert np.abs(result.Z[:, 0] - np.maximum(0.0, times - 2.0)).max() < 1e-12


# ------------------------------------- 13. solve() leaves a quick non-stiff run to ode45


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("t0", "T", "rtol", "atol"), [
    (0.0, 101.0, 1e-8, 1e-8),  # tight tolerances, ~16 periods
    (0.0, 902.0, 1e-3, 1e-6),  # MATLAB's defaults, ~144 periods
    (1000.0, 101.0, 1e-8, 1e-8),  # the first case started late: remaining is not t_bound
])
def test_solve_leaves_an_oscillator_to_ode45_when_its_whole_run_is_under_slow_steps(
        t0, T, rtol, atol):
    """The harmonic oscillator is not stiff, and at these spans ode45 needs fewer than
    SLOW_STEPS steps in all, so it can never have more than SLOW_STEPS still to go: the
    "slow" hand-over must not fire and solve() must step exactly as SciPy's RK45 does.

    The runs sit just under the threshold (~935 steps), so a wrong remaining-time term
    in the hand-over's prediction (say |t_bound + t| for |t_bound - t|) predicts >1000
    steps still to go at the step-100 check and hands over to LSODA (with t0 = 1000, so
    does |t_bound| alone). The reference is
    SciPy, not vdlab: RK45 at the same rtol/atol and max_step (vdlab's default max_step
    is a tenth of the span), and the analytic cos(t - t0), -sin(t - t0).
    """
    from vdlab.ode._integrate import SLOW_STEPS

    span = [t0, t0 + T]
    ref = solve_ivp(oscillator, span, [1.0, 0.0], method="RK45", rtol=rtol, atol=atol,
                    max_step=T / 10)
    assert ref.success
    # the premise: the whole run, by SciPy's count, is under the "slow" threshold
    assert len(ref.t) - 1 < SLOW_STEPS
    result = solve(oscillator, span, [1.0, 0.0], rtol=rtol, atol=atol, refine=1)
    assert result.method == "ode45", result.message
    # vdlab's Dormand-Prince is SciPy's RK45 step for step (see the test above): the same
    # step count, and step ends and states that agree closely. Not to rounding: SciPy's
    # error norm goes through the BLAS build (its nrm2 kernel depends on the CPU), and at
    # rtol = 1e-8 the first step's error estimate is mostly rounding, so the second step
    # differs by ~3e-9 s with some kernels (OPENBLAS_CORETYPE=SkylakeX), ~5e-11 s with
    # others; the step count is the same with all of them.
    assert result.nsteps == len(ref.t) - 1
    assert np.abs(result.t - ref.t).max() < 1e-7
    assert np.abs(result.Z - ref.y.T).max() < 1e-7  # |z| <= 1
    # and the answer is the oscillator's: the global error of a method whose local error
    # per unit time is held to ~rtol grows about linearly, to ~rtol * T at the end
    assert np.abs(result.Z - oscillator_exact(result.t - t0)).max() < rtol * T
    # ode45 itself, which never hands over, takes the same steps
    assert ode45(oscillator, span, [1.0, 0.0], rtol=rtol, atol=atol).nsteps == result.nsteps
