"""The live explorers, driven programmatically as a student drives them with the mouse.

A test sets ``slider.value`` and then draws a frame the way the browser asks for
one (``explorer.refresh()``), and checks the plotted data against an
independent solve of the same model.
"""

from __future__ import annotations

import itertools
import math

import ipywidgets as widgets
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vdlab
from vdlab import explore

TIGHT = {"method": "DOP853", "rtol": 1e-10, "atol": 1e-12}


def sliders_of(box) -> dict:
    """Every FloatSlider inside the widget tree, by its description."""
    found, todo = {}, [box]
    while todo:
        w = todo.pop()
        if isinstance(w, widgets.FloatSlider):
            found[w.description] = w
        todo.extend(getattr(w, "children", ()))
    return found


@pytest.fixture(params=["pendulum", "quarter_car", "tyre"])
def box(request):
    return getattr(explore, request.param)()


def test_explorer_is_a_widget_with_sliders_that_have_units(box):
    """One call gives a VBox; its sliders are reachable through .children and carry units."""
    assert isinstance(box, widgets.VBox)
    found = sliders_of(box)
    assert len(found) >= 5
    for description, slider in found.items():
        assert "(" in description and ")" in description, f"no unit in {description!r}"
        assert slider.continuous_update
        assert slider.min <= slider.value <= slider.max


def test_first_frame_is_drawn_with_data(box):
    """The explorer shows its default state at once (also what a static export shows)."""
    e = box.explorer
    assert e.solves == 1 and e.error is None
    assert all(len(line.get_xdata()) > 0 for line in e.lines[:2])


def test_pendulum_slider_redraws_the_expected_solution():
    """Moving L to 1 m plots theta(t) of the L = 1 m pendulum (checked with DOP853)."""
    box = explore.pendulum()
    sliders_of(box)["L (m)"].value = 1.0
    box.explorer.refresh()
    t, theta = box.explorer.lines[0].get_data()
    ref = solve_ivp(lambda t, z: [z[1], -9.81 / 1.0 * math.sin(z[0]) - 1.0 / (1.0 * 1.0) * z[1]],
                    [0, 10], [math.radians(30), 0], t_eval=t, **TIGHT)
    assert np.max(np.abs(theta - np.degrees(ref.y[0]))) < 0.5  # degrees, at rtol 1e-3
    x, y = box.explorer.lines[2].get_data()
    np.testing.assert_allclose(np.hypot(x, y), 1.0, rtol=1e-12)  # the path lies on |r| = L


def test_quarter_car_slider_redraws_the_expected_solution():
    """Two masses on the step road with K = 30 kN/m: the body settles where statics says."""
    box = explore.quarter_car()
    sliders_of(box)["K (N/m)"].value = 30000.0
    box.explorer.refresh()
    t, xs = box.explorer.lines[0].get_data()
    xs_rest, _xu = vdlab.static_equilibrium_2mass(9.81, 40, 400, 30000, 190000, y=0.15)
    assert xs[-1] == pytest.approx(xs_rest, abs=2e-3)
    assert t[-1] == pytest.approx(10.0)


def test_tyre_explorer_reports_the_stop_matching_the_invariant():
    """Braking at T = -200 N m from 100 km/h stops at V0 (m R + J/R) / |T| (exact)."""
    box = explore.tyre()
    sliders_of(box)["T (N·m)"].value = -200.0
    box.explorer.refresh()
    t, Vx = box.explorer.lines[0].get_data()
    t_exact = (100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 200
    # 8.64 s at -300 N m becomes 12.96 s at -200: past the 10 s window, still moving
    assert t_exact > 10 and t[-1] == pytest.approx(10.0) and Vx[-1] > 0
    sliders_of(box)["T (N·m)"].value = -600.0
    box.explorer.refresh()
    t, Vx = box.explorer.lines[0].get_data()
    assert t[-1] == pytest.approx((100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 600, rel=1e-3)
    answers = next(w for w in box.children if isinstance(w, widgets.HTML) and "stops" in w.value)
    assert f"{t[-1]:.2f} s" in answers.value


def test_latest_value_wins_and_stale_values_are_never_solved():
    """Ten slider moves before a frame cost one solve, with the last value."""
    box = explore.pendulum()
    e = box.explorer
    before = e.solves
    slider = sliders_of(box)["L (m)"]
    for value in np.linspace(0.5, 2.0, 10):
        slider.value = float(value)
    e.refresh()
    assert e.solves == before + 1
    x, y = e.lines[2].get_data()
    np.testing.assert_allclose(np.hypot(x, y), 2.0, rtol=1e-12)


def test_display_only_change_does_not_resolve(box):
    """Ticking autoscale, pinning and clearing redraw without solving again."""
    e = box.explorer
    before = e.solves
    e.set_autoscale(True)
    e.refresh()
    e.pin()
    e.refresh()
    assert len(e.ghosts) > 0
    e.clear()
    e.refresh()
    assert e.ghosts == [] and e.solves == before


def test_pin_keeps_the_old_curve_as_a_ghost():
    """After pinning and moving b, the ghost shows the old curve and the live line the new."""
    box = explore.pendulum()
    e = box.explorer
    old = e.lines[0].get_ydata().copy()
    e.pin()
    sliders_of(box)["b (N·m·s/rad)"].value = 10.0
    e.refresh()
    assert np.array_equal(e.ghosts[0].get_ydata(), old)
    assert not np.allclose(e.lines[0].get_ydata(), old)


def test_reset_restores_the_handout_values(box):
    e = box.explorer
    for slider in sliders_of(box).values():
        slider.value = slider.max
    e.refresh()
    e.reset()
    e.refresh()
    assert e.values() == e.defaults


def test_axes_do_not_jump_while_dragging_back_and_forth():
    """Limits only grow: sweeping a slider back leaves them where they were."""
    box = explore.quarter_car()
    e = box.explorer
    slider = sliders_of(box)["c (N·s/m)"]
    for value in (500.0, 6000.0, 500.0):
        slider.value = value
        e.refresh()
    limits = [ax.get_ylim() for ax in e.fig.axes]
    for value in (6000.0, 500.0, 3000.0):
        slider.value = value
        e.refresh()
    assert [ax.get_ylim() for ax in e.fig.axes] == limits


def _corners(box, names):
    s = sliders_of(box)
    return [dict(zip(names, combo, strict=True))
            for combo in itertools.product(*[(s[n].min, s[n].max) for n in names])]


@pytest.mark.parametrize("name", ["pendulum", "quarter_car", "tyre"])
def test_every_slider_at_its_ends_gives_a_plot_or_a_message(name):
    """No slider position raises: each frame shows curves or a readable message."""
    box = getattr(explore, name)()
    e = box.explorer
    for slider in sliders_of(box).values():
        for value in (slider.min, slider.max):
            slider.value = value
            e.refresh()
            assert e.error is None or e.message.get_text(), (slider.description, value)
            assert e.error is not None or len(e.lines[0].get_xdata()) > 0
        e.reset()


@pytest.mark.parametrize(("name", "main"), [
    ("pendulum", ["L (m)", "b (N·m·s/rad)", "θ₀ (deg)"]),
    ("quarter_car", ["K (N/m)", "c (N·s/m)", "kt (N/m)"]),
    ("tyre", ["T (N·m)", "B (-)", "D (N)"]),
])
def test_corners_of_the_main_sliders_never_raise(name, main):
    box = getattr(explore, name)()
    e = box.explorer
    for corner in _corners(box, main):
        for label, value in corner.items():
            sliders_of(box)[label].value = value
        e.refresh()
        assert e.error is None or e.message.get_text()


def test_one_mass_model_and_road_choice_are_controls():
    """Switching to one mass on the smoothed step keeps the damper's kick (vdlab.roads)."""
    box = explore.quarter_car()
    e = box.explorer
    e.sliders_extra["model"].value = 1
    e.sliders_extra["road"].value = "smooth step"
    e.refresh()
    t, xs = e.lines[0].get_data()
    assert len(e.lines[1].get_xdata()) == 0  # no wheel in the one-mass model
    # body (ms = 400 kg on K = 22 kN/m) settles 0.15 m up: x = 0.15 - m g / K
    assert xs[-1] == pytest.approx(0.15 - 400 * 9.81 / 22000, abs=3e-3)


def test_a_students_eom_is_explored_and_a_broken_one_shows_a_message():
    def my_pendulum(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]]

    good = explore.pendulum(eom=my_pendulum)
    ref = explore.pendulum()
    np.testing.assert_allclose(good.explorer.lines[0].get_ydata(),
                               ref.explorer.lines[0].get_ydata(),
                               rtol=1e-9, atol=1e-9)

    def broken(t, z, g, L, b, m):
        return [z[1], -(g / k) * np.sin(z[0])]  # noqa: F821  (the handout's k/K typo)

    bad = explore.pendulum(eom=broken)
    assert bad.explorer.error is not None and "k" in bad.explorer.message.get_text()


def test_parameter_study_overlays_one_curve_per_value_with_a_legend():
    """L = 0.5, 2, 3: three curves per panel; each ends where its own solve ends."""
    fig = explore.parameter_study("pendulum", L=[0.5, 2, 3])
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.lines] == ["L = 0.5 m", "L = 2 m", "L = 3 m"]
    assert ax.get_legend() is not None
    # First zero crossing of the linearised damped oscillator released from rest:
    # theta ~ e^(-zeta wn t) (cos wd t + zeta wn / wd sin wd t), zero at
    # wd t = pi - atan(wd / (zeta wn))
    first_zero, expected = [], []
    for line, L in zip(ax.lines, (0.5, 2, 3), strict=True):
        t, theta = line.get_data()
        first_zero.append(t[np.flatnonzero(theta < 0)[0]])
        wn, zeta = np.sqrt(9.81 / L), 1.0 / (2 * 1.0 * L**2 * np.sqrt(9.81 / L))
        wd = wn * np.sqrt(1 - zeta**2)
        expected.append((np.pi - np.arctan2(wd, zeta * wn)) / wd)
    # 30 deg is not quite small (period +1.7 %) and the output grid is 0.02 s
    np.testing.assert_allclose(first_zero, expected, rtol=0.05)


@pytest.mark.parametrize(("model", "kwargs"), [
    ("quarter_car", {"c": [1400, 2800]}),
    ("tyre", {"T": [-200, 300]}),
])
def test_parameter_study_other_models(model, kwargs):
    fig = explore.parameter_study(model, **kwargs)
    assert len(fig.axes[0].lines) == 2


def test_parameter_study_needs_exactly_one_list():
    with pytest.raises(ValueError, match="exactly one parameter"):
        explore.parameter_study("pendulum", L=1.0)
    with pytest.raises(TypeError, match="no parameter"):
        explore.parameter_study("pendulum", k=[1, 2])


def test_static_export_falls_back_to_a_picture_of_the_default_state():
    """Without a widget manager (nbconvert HTML) the explorer shows a PNG of its figure."""
    import base64

    box = explore.tyre()
    canvas = box.explorer.fig.canvas
    bundle = box._repr_mimebundle_()
    png = base64.b64decode(bundle["image/png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert "application/vnd.jupyter.widget-view+json" in bundle  # the live widget first
    assert box.explorer.fig.canvas is canvas  # printing did not steal the live canvas
