"""The tyre explorer's brake choice (issue 21): torque, friction brake or ABS, as notebook 03.

The explorer's pad and ABS runs are compared with vdlab's brake_to_stop run directly, and
the locked skid with its closed form: a locked wheel has sx = 1, so the car decelerates at
the constant |fx(1)| / m.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import vdlab
from vdlab import explore


def _explorer(**values):
    return explore.tyre(**values).explorer


@pytest.mark.timeout(120)
@pytest.mark.parametrize("brake", ["friction", "abs"])
@pytest.mark.parametrize("slip", ["ratio", "percent"])
@pytest.mark.parametrize("T", [-300.0, -1500.0])
def test_pad_and_abs_stop_where_brake_to_stop_does(brake, slip, T):
    e = _explorer(T=T, slip=slip, brake=brake, t_end=12.0)
    run = vdlab.brake_to_stop(T=T, brake=brake, slip=slip)
    assert e.error is None
    assert e.result["stopped"] and e.result["brake"] == brake
    assert e.result["t"][-1] == pytest.approx(run.t_stop, rel=1e-9)
    assert e.result["x"][-1] == pytest.approx(run.x_stop, rel=1e-6)
    assert f"stops after <b>{run.t_stop:.2f} s</b> and <b>{run.x_stop:.1f} m</b>" in e.summary
    # the curves are brake_to_stop's, on the explorer's times
    t, Vx = e.artists["Vx"].get_data()
    np.testing.assert_allclose(Vx, np.interp(t, run.t, run.Z[:, 1]), atol=1e-9)


@pytest.mark.timeout(60)
def test_the_pad_locks_and_the_car_skids_at_the_locked_tyre_force():
    """Slip as a ratio, T = -300 N m: after the lock, Vx falls at |fx(sx = 1)| / m exactly."""
    e = _explorer(brake="friction", t_end=12.0)
    r = e.result
    assert r["t_lock"] is not None and "the wheel locks at" in e.summary
    skid = (r["t"] > r["t_lock"] + 0.1) & (r["t"] < r["t"][-1] - 0.1)
    slope = np.polyfit(r["t"][skid], r["Vx"][skid], 1)[0]
    locked_force = 3000 * math.sin(1.5 * math.atan(0.18))  # D sin(C atan(B)), the handout's tyre
    assert slope == pytest.approx(-locked_force / 300, rel=1e-3)
    assert np.all(r["wR"][skid] == pytest.approx(0.0, abs=1e-9))  # held, never backwards
    assert r["wR"].min() >= -1e-6


@pytest.mark.timeout(60)
def test_the_constant_torque_is_called_what_it_does():
    """The handout's torque spins the wheel backwards: the summary says so, not 'Braking'."""
    e = _explorer()
    assert e.summary.startswith("<b>Constant torque")
    assert "turns backwards from" in e.summary and "a motor, not a brake" in e.summary
    e.choices["slip"].value = "percent"  # the tyre holds -300 N m: the wheel keeps rolling
    assert "backwards" not in e.summary


@pytest.mark.timeout(60)
def test_abs_with_the_slip_in_percent_beats_the_locked_wheel():
    """T = -1500 N m: ABS stops shorter than the pad, and never shorter than the tyre allows."""
    e = _explorer(T=-1500.0, slip="percent", brake="abs")
    x_abs = e.result["x"][-1]
    e.choices["brake"].value = "friction"
    x_pad = e.result["x"][-1]
    V0 = 100 / 3.6
    assert V0**2 / (2 * 3000 / 300) <= x_abs < x_pad  # |fx| <= D: x >= V0^2 / (2 D / m)


@pytest.mark.timeout(60)
def test_driving_disables_the_brake_choice():
    e = _explorer()
    assert not e.choices["brake"].disabled
    e.sliders["T"].value = 500.0
    assert e.choices["brake"].disabled and e.summary.startswith("<b>Driving")


@pytest.mark.timeout(60)
def test_a_students_function_with_the_pad_says_whose_model_runs():
    def mine(t, z, m, J, R, B, C, D, T):
        return vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T)

    e = explore.tyre(eom=mine, brake="friction").explorer
    assert e.error is None and "vdlab's brake_to_stop" in e.summary


# ----------------------------------------------------------------------------- issue 29
# The default run shows every brake's stop: the pad's G2 stop (10.75 s, past the handout's
# 10 s) and the pad pressed near its lock limit, R |fx(sx = 1)| = 0.3 * 792 = 238 N m.
_LOCK_LIMIT = 0.3 * 3000 * math.sin(1.5 * math.atan(0.18))  # R D sin(C atan(B)), by hand
_SLIDER_T = [T for T in np.arange(-1500.0, -229.0, 10.0) if T % 150 == 0 or T > -260]


@pytest.mark.timeout(300)
@pytest.mark.parametrize("brake", ["torque", "friction", "abs"])
@pytest.mark.parametrize("slip", ["ratio", "percent"])
def test_the_default_run_shows_the_stop_over_the_brake_slider(brake, slip):
    """From the slider's hardest brake, -1500 N m, to just below the lock limit (230 N m),
    each brake's stop is inside the time axis the explorer shows at its default."""
    assert 225 < _LOCK_LIMIT < 240 and -230.0 in _SLIDER_T and -250.0 in _SLIDER_T
    e = _explorer(brake=brake, slip=slip)
    shown = e.fig.axes[0].get_xlim()[1]
    for T in _SLIDER_T:
        e.sliders["T"].value = T
        run = vdlab.brake_to_stop(T=T, brake=brake, slip=slip)
        assert e.error is None, (T, e.error)
        assert e.result["stopped"], (T, e.summary)
        # (the torque brake is the explorer's own solve: the same stop, to the solver's
        # accuracy where the wheel spins backwards)
        assert run.t_stop <= shown and e.result["t"][-1] == pytest.approx(run.t_stop,
                                                                          rel=1e-3), T
        assert "still moving" not in e.summary


@pytest.mark.timeout(60)
def test_the_friction_brake_of_g2_stops_in_the_default_view():
    """Notebook 03's G2: the pad at the handout's values stops after 10.75 s and 152.5 m."""
    e = _explorer(brake="friction")
    assert e.fig.axes[0].get_xlim()[1] > 10.75
    assert "stops after <b>10.75 s</b> and <b>152.5 m</b>" in e.summary


@pytest.mark.timeout(60)
def test_a_run_too_short_for_the_stop_says_how_to_see_it():
    e = _explorer(brake="friction", t_end=10.0)
    assert "still moving at 10 s" in e.summary
    t_end = float(e.summary.split("t_end=")[1].split(")")[0])
    assert _explorer(brake="friction", t_end=t_end).result["stopped"]


@pytest.mark.timeout(60)
def test_vdlabs_reference_is_not_called_yours():
    """What use_or_reference falls back to is vdlab's reference, never "your function"."""
    from vdlab.exercises import reference
    e = explore.tyre(eom=reference("tyre_forces_eom"), brake="friction").explorer
    assert "vdlab's reference tyre_forces_eom" in e.summary and "your" not in e.summary
    e = explore.tyre(eom=vdlab.tyre_forces_eom, brake="abs").explorer
    assert "vdlab's reference tyre_forces_eom" in e.summary and "your" not in e.summary

    def mine(t, z, m, J, R, B, C, D, T):
        return vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T)

    e = explore.tyre(eom=mine, brake="friction").explorer
    assert "your mine, which applies a constant torque" in e.summary
