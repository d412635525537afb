"""The live explorers, driven programmatically as a student drives them with the mouse.

A test sets ``slider.value`` (what the browser's message does: the frame is made
at once) and checks what the page is sent to draw, against an independent solve
of the same model. ``drawn(e, key)`` reads a curve back from the explorer's
artists (``e.artists``); ``canvas_texts(e)`` is every string the browser is told to paint.
"""

from __future__ import annotations

import asyncio
import gc
import math
import signal
import weakref

import ipywidgets as widgets
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vdlab
from vdlab import explore
from vdlab._validate import ALIASING_MESSAGE
from vdlab.explore import engine

TIGHT = {"method": "DOP853", "rtol": 1e-10, "atol": 1e-12}
NAMES = list(explore.MODELS)  # the registry: every built-in model has an explorer
# The handout's values, from the tables (a changed value changes the expected answers too);
# the explorer's step road and the two tables in their EOMs' argument order.
ONE = vdlab.sessions.quarter_car.quarter_car.PARAMETERS_1MASS.defaults()
TWO = vdlab.sessions.quarter_car.quarter_car.PARAMETERS_2MASS.defaults()
STEP = vdlab.sessions.quarter_car.roads.PARAMETERS["height"].default


def _rest_2mass(**changed: float) -> tuple[float, float]:
    """Where the two masses rest on top of the step, with the handout's values but
    ``changed``."""
    v = {**TWO, **changed}
    return vdlab.static_equilibrium_2mass(v["g"], v["mu"], v["ms"], v["K"], v["kt"], y=STEP)


def build(name: str, **kwargs):
    return getattr(explore, name)(**kwargs)


def canvas_texts(e) -> str:
    """Every string the page paints over the figure (the in-figure messages)."""
    return "\n".join(t["s"] for t in e.canvas.texts)


def drawn(e, key: str) -> tuple[np.ndarray, np.ndarray]:
    x, y = e.artists[key].get_data()
    return np.asarray(x, float), np.asarray(y, float)


@pytest.fixture(params=NAMES)
def box(request):
    return build(request.param)


# ----------------------------------------------------------------------------- structure
def test_explorer_is_a_widget_whose_sliders_come_from_the_parameter_table(box):
    """Sliders: the table's label (unit included), range and handout value, in display units."""
    e = box.explorer
    assert isinstance(box, widgets.VBox) and list(e.sliders) == list(e.model.sliders) != []
    for name, slider in e.sliders.items():
        p = e.model.parameters[name]
        assert slider.description.startswith(p.label()) and slider.description.endswith(")")
        low, high, _step = p.slider
        assert slider.min == pytest.approx(p.to_display(low))
        assert slider.max == pytest.approx(p.to_display(high))
        assert slider.value == pytest.approx(p.to_display(p.default))


def test_first_frame_is_sent_with_data_and_no_message(box):
    """The default state draws curves at once, with nothing in the message box."""
    e = box.explorer
    assert e.solves == 1 and e.error is None and canvas_texts(e) == ""
    assert e.canvas.background[:8] == b"\x89PNG\r\n\x1a\n"
    assert all(spec["n"] > 0 for spec in e.canvas.lines[:2])
    assert len(e.canvas.points) == 8 * sum(spec["n"] for spec in e.canvas.lines)


def test_the_page_is_sent_each_lines_pixels(box):
    """What the browser draws is the line's data through the axes' transform (top-left origin)."""
    e = box.explorer
    points = np.frombuffer(e.canvas.points, dtype=np.float32).reshape(-1, 2)
    first = engine._canvas.live_artists(e.fig)[0]
    expected = first.get_transform().transform(np.column_stack(first.get_data()))
    n = e.canvas.lines[0]["n"]
    np.testing.assert_allclose(points[:n, 0], expected[:, 0], rtol=1e-5, atol=0.01)
    np.testing.assert_allclose(points[:n, 1], e.fig.bbox.height - expected[:, 1], rtol=1e-5,
                               atol=0.01)


# ----------------------------------------------------------------------------- physics
def test_pendulum_slider_redraws_the_expected_solution():
    """Moving L to 1 m plots theta(t) of the L = 1 m pendulum (checked with DOP853)."""
    e = explore.pendulum().explorer
    e.sliders["L"].value = 1.0
    t, theta = drawn(e, "theta")
    ref = solve_ivp(lambda t, z: [z[1], -9.81 / 1.0 * math.sin(z[0]) - 1.0 / (1.0 * 1.0) * z[1]],
                    [0, 10], [math.radians(30), 0], t_eval=t, **TIGHT)
    assert np.max(np.abs(theta - np.degrees(ref.y[0]))) < 0.5  # degrees, at rtol 1e-3
    x, y = e.result["x"], e.result["y"]
    np.testing.assert_allclose(np.hypot(x, y), 1.0, rtol=1e-12)  # the path lies on |r| = L


def test_theta0_slider_is_in_degrees_and_the_solve_in_radians():
    e = explore.pendulum(theta0=math.radians(60)).explorer
    assert e.sliders["theta0"].value == pytest.approx(60.0)
    assert drawn(e, "theta")[1][0] == pytest.approx(60.0)


def test_quarter_car_slider_redraws_the_expected_solution():
    """Two masses on the step road with K = 30 kN/m: the body settles where statics says."""
    e = explore.quarter_car().explorer
    e.sliders["K"].value = 30000.0
    t, xs = drawn(e, "xs")
    xs_rest, _xu = _rest_2mass(K=30000.0)
    assert xs[-1] == pytest.approx(xs_rest, abs=2e-3)
    assert t[-1] == pytest.approx(10.0)


def test_one_mass_mode_uses_the_handout_440_kg_and_9_8():
    """Task 2.1's body (the handout's m = 440 kg, g = 9.8) on a smoothed step settles at
    h - m g / K."""
    e = explore.quarter_car(masses=1, road="step", rise_time=0.01).explorer
    _t, xs = drawn(e, "xs")
    assert len(drawn(e, "xu")[0]) == 0  # no wheel in the one-mass model
    assert xs[-1] == pytest.approx(STEP - ONE["m"] * ONE["g"] / ONE["K"], abs=1e-3)
    assert e.sliders["ms"].disabled and not e.sliders["m"].disabled


@pytest.mark.timeout(60)
def test_tyre_explorer_reports_the_stop_matching_the_invariant():
    """Braking at T from 100 km/h stops at V0 (m R + J/R) / |T| (exact invariant).

    A 10 s run, given: the default run is long enough for the pad's stop (run_length)."""
    e = explore.tyre(t_end=10.0).explorer
    e.sliders["T"].value = -200.0
    t, Vx = drawn(e, "Vx")
    assert (100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 200 > 10  # 12.96 s: past the window
    assert t[-1] == pytest.approx(10.0) and Vx[-1] > 0
    e.sliders["T"].value = -600.0
    t, _Vx = drawn(e, "Vx")
    assert t[-1] == pytest.approx((100 / 3.6) * (300 * 0.3 + 1 / 0.3) / 600, rel=1e-3)
    assert f"{t[-1]:.2f} s" in e.summary


@pytest.mark.parametrize(("B", "C"), [(0.18, 1.5), (1.0, 1.2), (2.0, 1.9), (0.05, 1.5)])
def test_magic_formula_panel_shows_the_peak(B, C):
    """The slip range follows B and C: the curve reaches +-D inside the panel."""
    e = explore.tyre(B=B, C=C).explorer
    ax = e.fig.axes[2]
    peak = math.tan(math.pi / (2 * C)) / B  # independent: d/ds sin(C atan(B s)) = 0
    assert ax.get_xlim()[1] > peak
    curve = ax.lines[0].get_ydata()
    assert np.max(np.abs(curve)) == pytest.approx(3.0, rel=1e-3)  # D = 3000 N in kN


def test_slip_in_percent_moves_the_peak_into_reach():
    """slip="percent": the formula takes 100 sx, so the peak sits at sx = tan(pi/3)/18."""
    e = explore.tyre(slip="percent").explorer
    ax = e.fig.axes[2]
    peak = math.tan(math.pi / 3) / (0.18 * 100)
    assert peak < ax.get_xlim()[1] < 10 * peak
    assert e.error is None and e.result["slip"] == "percent"
    # the tyre now balances |T| / R = 1 kN at a small slip: the wheel keeps rolling forwards
    # (as a ratio it cannot, and the torque spins the wheel backwards), and car and wheel stop
    # together at the invariant's t = V0 (m R + J / R) / |T| = 700/81 s
    assert e.result["wR"].min() > -0.5 and e.result["t"][-1] == pytest.approx(700 / 81, rel=1e-3)
    e.choices["slip"].value = "ratio"
    assert e.result["wR"].min() < -1.0


def test_a_students_tyre_function_without_slip_disables_the_toggle():
    def mine(t, z, m, J, R, B, C, D, T):
        return vdlab.tyre_forces_eom(t, z, m, J, R, B, C, D, T)

    e = explore.tyre(eom=mine).explorer
    assert e.choices["slip"].disabled and e.error is None


# ----------------------------------------------------------------------------- controls
def test_display_only_changes_do_not_solve_again(box):
    """Ticking autoscale, pinning and clearing redraw without solving again."""
    e = box.explorer
    before = e.solves
    e.set_autoscale(True)
    e.pin()
    assert len(e.ghosts) > 0
    e.clear()
    assert e.ghosts == [] and e.solves == before and e.frames >= 4


def test_pin_keeps_the_old_curve_as_a_ghost():
    e = explore.pendulum().explorer
    old = drawn(e, "theta")[1].copy()
    e.pin()
    e.sliders["b"].value = 10.0
    assert np.array_equal(e.ghosts[0].get_ydata(), old)
    assert not np.allclose(drawn(e, "theta")[1], old)


def test_reset_restores_the_handout_values_with_one_solve(box):
    e = box.explorer
    for slider in e.sliders.values():
        slider.value = slider.max
    before = e.solves
    e.reset()
    assert {n: w.value for n, w in e.controls.items()} == e.defaults
    assert e.solves == before + 1


def test_axes_do_not_jump_while_dragging_back_and_forth():
    """Limits only grow: sweeping a slider back leaves them where they were."""
    e = explore.quarter_car().explorer
    slider = e.sliders["c"]
    for value in (500.0, 6000.0, 500.0):
        slider.value = value
    limits = [ax.get_ylim() for ax in e.fig.axes]
    backgrounds = e.canvas.background
    for value in (6000.0, 500.0, 3000.0):
        slider.value = value
    assert [ax.get_ylim() for ax in e.fig.axes] == limits
    assert e.canvas.background is backgrounds  # the still part was not sent again


SLIDER_ENDS = [(name, slider) for name in NAMES for slider in explore.MODELS[name].sliders]


def test_while_a_slider_moves_the_axes_wait_until_it_rests(monkeypatch):
    """In a running kernel a growing limit waits for a pause: frames stay cheap while dragging."""
    monkeypatch.setattr(engine, "SETTLE", 0.05)

    async def drag():
        e = explore.pendulum().explorer
        background, limits = e.canvas.background, e.fig.axes[0].get_ylim()
        # theta0 in degrees: past the +-45 deg axis; no loop turn between the moves, so
        # no settle timer can run during the drag however slow a solve is
        for value in (60.0, 120.0, 170.0):
            e.sliders["theta0"].value = value
        moving = (e.canvas.background is background, e.fig.axes[0].get_ylim() == limits)
        await asyncio.sleep(0.3)
        return e, moving, background, limits

    e, moving, background, limits = asyncio.run(drag())
    assert moving == (True, True)  # still axes while the hand moved
    assert e.canvas.background is not background  # then one new background
    assert e.fig.axes[0].get_ylim()[1] >= 170 > limits[1]


@pytest.mark.parametrize(("name", "slider"), SLIDER_ENDS)
def test_every_slider_at_its_ends_gives_curves(name, slider):
    """Each slider at its ends, with the others at the handout's values, draws curves."""
    e = build(name).explorer
    control = e.sliders[slider]
    if control.disabled:  # e.g. the one-mass body mass in two-mass mode
        e.choices["masses"].value = 1 if slider == "m" else 2
        e.choices["road"].value = "sine" if slider == "amplitude" else "step"
    assert not control.disabled
    for value in (control.min, control.max):
        control.value = value
        assert e.error is None, (slider, value, e.error)
        assert e.canvas.lines[0]["n"] > 0


# ----------------------------------------------------------------------------- students
def test_a_students_eom_is_explored():
    def my_pendulum(t, z, g, L, b, m):
        return [z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]]

    good = explore.pendulum(eom=my_pendulum).explorer
    ref = explore.pendulum().explorer
    np.testing.assert_allclose(drawn(good, "theta")[1], drawn(ref, "theta")[1], atol=1e-9)


def test_a_broken_eom_shows_its_error_in_the_figure():
    def broken(t, z, g, L, b, m):
        return [z[1], -(g / k) * np.sin(z[0])]  # noqa: F821  (the handout's k/K typo)

    e = explore.pendulum(eom=broken).explorer
    assert "name 'k' is not defined" in canvas_texts(e)
    assert all(spec["n"] == 0 for spec in e.canvas.lines)  # no stale curves, path included


def test_an_eom_that_writes_into_z_gets_the_aliasing_message():
    def aliased(t, z, g, L, b, m):
        zdot = z
        zdot[0] = z[1]
        zdot[1] = -(g / L) * np.sin(z[0])
        return zdot

    e = explore.pendulum(eom=aliased).explorer
    assert ALIASING_MESSAGE in canvas_texts(e)


@pytest.mark.parametrize("bad", ["x", 3, {}])
def test_an_eom_that_is_not_a_function_fails_at_build(bad):
    with pytest.raises(TypeError, match=r"eom must .*pendulum_eom\(t, z, g, L, b, m\)"):
        explore.pendulum(eom=bad)


def test_an_eom_with_the_wrong_arguments_fails_at_build():
    with pytest.raises(TypeError, match=r"eom_2mass must take the arguments"):
        explore.quarter_car(eom_2mass=lambda t, z, g, m, K, c: z)


def _two_mass(t, z, g, mu, ms, K, kt, c, road=None):
    y = 0.15 if t > 2 else 0.0  # the handout's road, written into the function
    if road is not None:
        y = road(t)[0]
    xs, vs, xu, vu = z
    return [vs, -g - K / ms * (xs - xu) - c / ms * (vs - vu),
            vu, -g - kt / mu * (xu - y) + K / mu * (xs - xu) + c / mu * (vs - vu)]


def test_a_students_two_mass_function_without_road_disables_the_road_controls():
    def own_road(t, z, g, mu, ms, K, kt, c):
        return _two_mass(t, z, g, mu, ms, K, kt, c)

    e = explore.quarter_car(eom_2mass=own_road).explorer
    assert e.choices["road"].disabled and e.sliders["height"].disabled
    assert "no <code>road=</code> argument" in e.summary
    xs_rest, _ = _rest_2mass()
    assert drawn(e, "xs")[1][-1] == pytest.approx(xs_rest, abs=2e-3)


def test_a_students_function_with_road_is_driven_by_the_chosen_road():
    """On the sine road a student's road= function gives vdlab's exact solution."""
    e = explore.quarter_car(eom_2mass=_two_mass, road="sine").explorer
    ref = explore.quarter_car(road="sine").explorer
    assert not e.choices["road"].disabled
    np.testing.assert_allclose(drawn(e, "xs")[1], drawn(ref, "xs")[1], atol=2e-3)


def test_one_and_two_mass_functions_are_passed_separately():
    def one_mass(t, z, g, m, K, c):
        y, ydot = 0.1 * np.sin(np.pi * t), 0.1 * np.pi * np.cos(np.pi * t)
        return [z[1], -g - K / m * (z[0] - y) - c / m * (z[1] - ydot)]

    e = explore.quarter_car(eom_1mass=one_mass, masses=1).explorer
    ref = explore.quarter_car(masses=1, road="sine").explorer
    np.testing.assert_allclose(drawn(e, "xs")[1], drawn(ref, "xs")[1], atol=2e-3)
    e.choices["masses"].value = 2  # no two-mass function given: vdlab's own
    assert "vdlab's model" in e.summary and e.error is None


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(("call", "kwargs", "words"), [
    ("pendulum", {"L": -1}, ["L must be", "L = -1"]),
    ("pendulum", {"L": 7.0}, ["L = 7.0", "slider range", "0.1 to 5"]),
    ("tyre", {"T": 1e6}, ["T must be", "T = 1000000.0"]),
    ("tyre", {"T": 2000}, ["T = 2000", "slider range", "-1500 to 1500"]),
    ("tyre", {"m": 0}, ["m must be", "m = 0"]),
    ("pendulum", {"t_end": -1}, ["t_end must be", "t_end = -1"]),
    ("quarter_car", {"road": "smooth"}, ["road must be one of", "'smooth'"]),
    ("quarter_car", {"masses": 3}, ["masses must be 1 or 2", "masses = 3"]),
    ("pendulum", {"scale": 10}, ["scale must be", "10"]),
])
def test_bad_values_fail_at_build_naming_the_parameter(call, kwargs, words):
    with pytest.raises(ValueError) as info:
        build(call, **kwargs)
    for word in words:
        assert word in str(info.value)


def test_an_unknown_parameter_is_named():
    with pytest.raises(TypeError, match=r"pendulum has no parameter\(s\) \['k'\]"):
        explore.pendulum(k=1.0)


# ----------------------------------------------------------------------------- lifetime
def test_rerunning_a_cell_releases_the_explorer_it_replaces(monkeypatch):
    """10 runs of one cell leave one explorer alive: each run closes and frees the one before."""
    monkeypatch.setattr(engine, "_cell_id", lambda: "cell-1")
    explorers, figures, canvases = [], [], []
    for _ in range(10):
        e = explore.pendulum().explorer
        explorers.append(weakref.ref(e))
        figures.append(weakref.ref(e.fig))
        canvases.append(weakref.ref(e.canvas))
        del e
    gc.collect()
    assert [ref() is None for ref in explorers] == [True] * 9 + [False]
    assert [ref() is None for ref in figures] == [True] * 9 + [False]
    assert sum(ref() is not None for ref in canvases) == 1
    monkeypatch.setattr(engine, "_cell_id", lambda: "cell-2")  # another cell keeps its own
    explore.pendulum()
    gc.collect()
    assert explorers[-1]() is not None


def test_one_run_of_a_cell_keeps_every_explorer_it_makes(monkeypatch):
    """A loop in one cell (the lecture notebook's) keeps all its explorers; the cell's next
    run closes them all."""
    monkeypatch.setattr(engine, "_cell_id", lambda: "the loop's cell")
    monkeypatch.setattr(engine, "_run_id", lambda: "run 1")
    first = [getattr(explore, name)() for name in explore.EXPLORERS]
    assert [box.comm is not None for box in first] == [True] * len(first)  # all open
    monkeypatch.setattr(engine, "_run_id", lambda: "run 2")
    again = explore.pendulum()
    assert [box.comm is None for box in first] == [True] * len(first)  # (closed: no comm)
    assert again.comm is not None


def test_static_export_falls_back_to_a_picture_of_the_default_state():
    """Without a widget manager (nbconvert HTML) the explorer shows a PNG of its figure."""
    import base64

    box = explore.tyre()
    bundle, metadata = box._repr_mimebundle_()
    png = base64.b64decode(bundle["image/png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert "Vx" in metadata["image/png"]["alt"]  # its words (vdlab.figures.alt_text)
    assert "application/vnd.jupyter.widget-view+json" in bundle  # the live widget first


def test_an_endless_loop_is_stopped_and_the_figure_says_so(monkeypatch):
    monkeypatch.setattr(engine, "TIME_LIMIT", 0.3)

    def forever(t, z, g, L, b, m):
        while True:
            pass

    e = explore.pendulum(eom=forever).explorer
    text = canvas_texts(e)
    assert "Your function forever was stopped after" in text and "time limit" in text
    assert all(spec["n"] == 0 for spec in e.canvas.lines[:2])


# ----------------------------------------------------------------------------- the exact solve
def _oscillator_expm(wn: float, zeta: float, t: float) -> np.ndarray:
    """exp(A t) for A = [[0, 1], [-wn^2, -2 zeta wn]] (x'' + 2 zeta wn x' + wn^2 x = 0), in
    closed form: with s = zeta wn and b^2 = s^2 - wn^2, exp(A t) = exp(-s t) (c(t) I +
    d(t) (A + s I)), where c = cosh(b t), d = sinh(b t)/b (over-damped), c = cos(wd t),
    d = sin(wd t)/wd with wd = sqrt(wn^2 - s^2) (under-damped), c = 1, d = t (critical)."""
    s = zeta * wn
    A = np.array([[0.0, 1.0], [-wn**2, -2 * s]])
    if zeta > 1:
        b = wn * math.sqrt(zeta**2 - 1)
        c, d = math.cosh(b * t), math.sinh(b * t) / b
    elif zeta < 1:
        wd = wn * math.sqrt(1 - zeta**2)
        c, d = math.cos(wd * t), math.sin(wd * t) / wd
    else:
        c, d = 1.0, t
    return math.exp(-s * t) * (c * np.eye(2) + d * (A + s * np.eye(2)))


@pytest.mark.timeout(30)
@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.7, 1.0, 1.5, 20.0])
@pytest.mark.parametrize("t", [1e-4, 0.0125, 0.5, 3.0])
def test_the_exact_solve_matrix_exponential_is_the_damped_oscillators(zeta, t):
    """vdlab.explore.solve.expm against the analytic exp(A t) of a damped oscillator,
    undamped, under-, critically and over-damped, at the quarter car's body frequency."""
    from vdlab.explore.solve import expm

    wn = math.sqrt(ONE["K"] / ONE["m"])
    A = np.array([[0.0, 1.0], [-wn**2, -2 * zeta * wn]])
    exact = _oscillator_expm(wn, zeta, t)
    np.testing.assert_allclose(expm(A * t), exact, rtol=1e-9, atol=1e-12 * np.abs(exact).max())


@pytest.mark.filterwarnings("ignore::vdlab.ImpulseDroppedWarning")  # the reference's ideal step
@pytest.mark.parametrize("masses", [1, 2])
@pytest.mark.parametrize(("road", "extra"), [("sine", {}), ("step", {}),
                                             ("step", {"rise_time": 0.01})])
def test_exact_quarter_car_matches_a_tight_solve(masses, road, extra):
    """The matrix-exponential solve against DOP853 at rtol 1e-11 on vdlab's own EOMs."""
    e = explore.quarter_car(masses=masses, road=road, **extra).explorer
    t = e.result["t"]
    r = vdlab.sine_road() if road == "sine" else vdlab.step_road(**extra)
    if masses == 1:
        def f(t, z):
            return vdlab.quarter_1mass_eom(t, z, *list(ONE.values())[:4], road=r)
    else:
        def f(t, z):
            return vdlab.quarter_2mass_eom(t, z, *list(TWO.values())[:6], road=r)
    edges = [0.0, *r.breakpoints, 10.0]
    z, ref = np.zeros(2 * masses), np.empty((t.size, 2 * masses))
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        inside = (t >= a) & (t <= b)
        sol = solve_ivp(f, (np.nextafter(a, b), np.nextafter(b, a)), z, method="DOP853",
                        rtol=1e-11, atol=1e-13, dense_output=True)
        ref[inside] = sol.sol(np.clip(t[inside], sol.t[0], sol.t[-1])).T
        z = sol.y[:, -1]
    np.testing.assert_allclose(e.result["xs"], ref[:, 0], atol=1e-7)
    if masses == 2:
        np.testing.assert_allclose(e.result["xu"], ref[:, 2], atol=1e-7)


# ----------------------------------------------------------------------------- the page drives
def _request(e, seq: int, **shown) -> None:
    """What the page sends while a slider is dragged: every slider's displayed value."""
    values = {name: s.value for name, s in e.sliders.items()}
    values.update(shown)
    e._on_live(e.canvas, {"type": "values", "seq": seq, "values": values})


def test_a_live_request_is_solved_for_the_page_values_and_answered():
    """The frame is the pendulum at the hand's L (independent solve); the slider is left alone,
    so nothing is echoed back under the hand, and the frame names the request it answers."""
    e = explore.pendulum().explorer
    L_before = e.sliders["L"].value
    _request(e, 7, L=2.5)
    assert e.canvas.answered == 7
    assert e.sliders["L"].value == L_before != 2.5  # the page's value is not echoed back
    t, theta = drawn(e, "theta")
    g, b, m = (e.model.parameters[k].default for k in ("g", "b", "m"))
    theta0 = e.model.parameters["theta0"].default
    ref = solve_ivp(lambda _t, z: [z[1], -g / 2.5 * np.sin(z[0]) - b / (m * 2.5**2) * z[1]],
                    (0, t[-1]), [theta0, 0.0], t_eval=t, **TIGHT)
    assert np.max(np.abs(theta - np.degrees(ref.y[0]))) < 0.5  # degrees, at rtol 1e-3
    _request(e, 3, L=1.5)  # a late answer never moves the count back
    assert e.canvas.answered == 7


def test_a_request_whose_solve_is_interrupted_is_still_answered():
    """Interrupt (Ctrl+C, the kernel's stop button) during a slow solve: the request still
    counts as answered, so the page stops waiting (its figure would stay faded)."""
    def interrupted(t, z, g, L, b, m):
        if L == 2.5:  # the student presses stop while the explorer solves for L = 2.5 m
            signal.raise_signal(signal.SIGINT)  # (as the kernel's stop button does)
        return vdlab.pendulum_eom(t, z, g, L, b, m)

    e = explore.pendulum(interrupted).explorer
    with pytest.raises(KeyboardInterrupt):
        _request(e, 4, L=2.5)
    assert e.canvas.answered == 4


@pytest.mark.parametrize("content", [
    None, "L=2", {"type": "other"}, {"type": "values", "seq": 1, "values": {"L": "2"}},
    {"type": "values", "seq": 1, "values": {"L": 1e9}},  # beyond the slider's range
    {"type": "values", "seq": 1, "values": {"nope": 2.0}},
    {"type": "values", "seq": 1, "values": [2.0]},
])
def test_a_malformed_request_never_gives_a_wrong_frame(content):
    """Anything but slider values inside their ranges is ignored: the frame stays the handout's."""
    e = explore.pendulum().explorer
    before = drawn(e, "theta")[1].copy()
    e._on_live(e.canvas, content)
    assert e.error is None
    assert drawn(e, "theta")[1] == pytest.approx(before)


def test_while_the_page_drives_the_late_slider_sync_is_only_checked_when_it_rests(monkeypatch):
    """ipywidgets' copy of the value arrives after the page's request: it starts no solve
    while the hand moves; once the slider rests, a value the page never sent is solved."""
    monkeypatch.setattr(engine, "SETTLE", 0.05)

    async def drag():
        e = explore.quarter_car().explorer
        now = [0.0]  # the clock that says a hand drags: the sync comes at once, however
        e.clock = lambda: now[0]  # long the solve took
        _request(e, 1, K=30000.0)
        solves = e.solves
        e.sliders["K"].value = 30000.0  # the sync of what was already drawn
        skipped = e.solves == solves
        now[0] += 1.0  # the hand rests
        await asyncio.sleep(0.2)
        settled_same = e.solves == solves  # nothing new to solve
        _request(e, 2, K=40000.0)
        e.sliders["K"].value = 50000.0  # let go at a value the page never sent
        now[0] += 1.0
        await asyncio.sleep(0.2)
        return e, skipped, settled_same

    e, skipped, settled_same = asyncio.run(drag())
    assert skipped and settled_same
    xs_rest, _xu = _rest_2mass(K=50000.0)
    assert drawn(e, "xs")[1][-1] == pytest.approx(xs_rest, abs=2e-3)


def test_the_sliders_sync_when_let_go_and_the_canvas_knows_them(box):
    """The drag reaches the kernel through the canvas: it names each slider and its class."""
    e = box.explorer
    assert e.canvas.controls == e.sliders
    for name, slider in e.sliders.items():
        assert not slider.continuous_update
        mine = e.canvas.slider_class
        assert {mine, f"{mine}--{name}"} <= set(slider._dom_classes)


def test_a_slider_held_still_keeps_the_page_value_when_the_axes_settle(monkeypatch):
    """The hand stops but does not let go: the settled frame is still the hand's value,
    never the slider's older synced one."""
    monkeypatch.setattr(engine, "SETTLE", 0.05)

    async def hold():
        e = explore.quarter_car().explorer
        _request(e, 1, K=60000.0)
        await asyncio.sleep(0.3)  # the settle timer has run
        return e

    e = asyncio.run(hold())
    assert e.sliders["K"].value != 60000.0  # not synced: the slider is still held
    xs_rest, _xu = _rest_2mass(K=60000.0)
    assert drawn(e, "xs")[1][-1] == pytest.approx(xs_rest, abs=2e-3)
