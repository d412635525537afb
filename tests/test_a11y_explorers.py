"""The explorers' results in words (issue 33 item 1): the line above the figure, which the
page reads aloud once the values rest, says the quantities each lesson is about, computed
from the run the explorer drew. Each is checked against a reference of its own:

* the pendulum's period and decay per swing: the linear damped pendulum's closed form
  at a small angle, the elliptic integral's period without friction, and SciPy's
  find_peaks on a tight DOP853 solve at the handout's 30°;
* the quarter car's peak body acceleration, peak suspension travel and 2 % settling
  time: the handout's equations (DIGEST.md) solved by DOP853 on each side of the step,
  the settling band around the static equilibrium (not the run's last value); on the
  sine road, the steady amplitude of the one-mass model in closed form;
* an error in a student's function: in words in the line (which the page reads
  assertively), escaped, and in the frames sent ahead too.

The browser's side (what a screen reader meets) is tests/test_a11y_explorers_browser.py.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from scipy.integrate import solve_ivp
from scipy.signal import find_peaks

import vdlab
from vdlab import explore
from vdlab.explore.engine import three_figures

TIGHT = {"method": "DOP853", "rtol": 1e-10, "atol": 1e-12}
PENDULUM = vdlab.sessions.pendulum.pendulum.PARAMETERS.defaults()
TWO = vdlab.sessions.quarter_car.quarter_car.PARAMETERS_2MASS.defaults()
ONE = vdlab.sessions.quarter_car.quarter_car.PARAMETERS_1MASS.defaults()
ROAD = vdlab.sessions.quarter_car.roads.PARAMETERS.defaults()


def numbers(line: str, before: str) -> float:
    """The number that follows ``before`` in a summary line (HTML tags dropped)."""
    text = re.sub(r"<[^>]+>", "", line)
    match = re.search(re.escape(before) + r"\s*±?(-?[0-9.]+)", text)
    assert match, f"no number after {before!r} in {text!r}"
    return float(match.group(1))


# ----------------------------------------------------------------------------- numbers
@pytest.mark.timeout(30)
@pytest.mark.parametrize("value", [3.4912, 0.012345, 12, 1234.5, 9.996, 0.0009996, 190000,
                                   -300.2, 99.95, 0.1, 2.0e-7, 123456789, -0.5])
def test_a_result_is_said_to_three_significant_figures_without_an_exponent(value):
    said = three_figures(value)
    assert "e" not in said.lower(), said
    assert float(said) == pytest.approx(float(f"{value:.3g}"), rel=1e-12), said
    digits = said.lstrip("-").replace(".", "").lstrip("0")
    # "1230" and "190000" hold their zeros as places, not as figures
    assert len(digits.rstrip("0") if "." not in said else digits) <= 3, said


# ----------------------------------------------------------------------------- pendulum
def _pendulum_line(**values: float) -> str:
    return explore.pendulum(**values).explorer.summary


@pytest.mark.timeout(60)
def test_the_pendulum_says_the_period_and_decay_of_the_linear_pendulum_at_a_small_angle():
    L, g, b, m, theta0 = PENDULUM["L"], PENDULUM["g"], PENDULUM["b"], PENDULUM["m"], 0.02
    line = _pendulum_line(theta0=theta0)
    gamma = b / (2 * m * L**2)  # theta'' + 2 gamma theta' + (g/L) theta = 0
    omega_d = math.sqrt(g / L - gamma**2)
    period = 2 * math.pi / omega_d
    shrink = 1 - math.exp(-gamma * period / 2)  # from one turning point to the next
    # sin(theta) ~ theta at 1.1°: the period moves by theta0^2/16 = 2.5e-5
    assert numbers(line, "period") == pytest.approx(period, rel=2e-3), line
    assert numbers(line, "each swing") == pytest.approx(100 * shrink, rel=1e-2), line
    assert "smaller" in line and "small-angle period" in line


@pytest.mark.timeout(60)
def test_the_pendulum_says_the_period_of_scipy_s_peaks_at_the_handout_s_30_degrees():
    v = PENDULUM
    k, c = v["g"] / v["L"], v["b"] / (v["m"] * v["L"] ** 2)
    t = np.linspace(0, v["t_end"], 200_001)
    sol = solve_ivp(lambda _t, z: [z[1], -k * np.sin(z[0]) - c * z[1]], (0, v["t_end"]),
                    [v["theta0"], 0.0], t_eval=t, **TIGHT)
    theta = sol.y[0]
    tops = np.sort(np.concatenate([[0], find_peaks(theta)[0], find_peaks(-theta)[0]]))
    period = 2 * (t[tops[-1]] - t[tops[0]]) / (len(tops) - 1)
    shrink = 1 - (abs(theta[tops[-1]]) / abs(theta[tops[0]])) ** (1 / (len(tops) - 1))
    line = _pendulum_line()
    assert numbers(line, "period") == pytest.approx(period, rel=2e-3), line
    assert numbers(line, "each swing") == pytest.approx(100 * shrink, rel=1e-2), line


@pytest.mark.timeout(60)
def test_without_friction_the_period_is_the_elliptic_integral_s_and_no_swing_shrinks():
    v = PENDULUM
    line = _pendulum_line(b=0.0, theta0=math.radians(90))
    exact = vdlab.sessions.pendulum.pendulum.pendulum_period(math.radians(90), v["g"], v["L"])
    assert numbers(line, "period") == pytest.approx(exact, rel=2e-3), line
    assert "each swing the same size" in line, line


@pytest.mark.timeout(60)
def test_the_pendulum_says_when_there_is_no_period_to_measure():
    assert "at rest" in _pendulum_line(theta0=0.0)
    # overdamped, b / (2 m L^2) = 5 against sqrt(g/L) = 3.13: it creeps back with the
    # slow root's time constant, 1 / (5 - sqrt(25 - 9.81)) = 0.9 s
    assert "without swinging back" in _pendulum_line(b=5.0, L=1.0, m=0.5)
    # b / (2 m L^2) = 5000: the slow root's time constant is 100 s, it has hardly moved
    assert "does not swing back within the 10.0 s run" in _pendulum_line(b=20.0, L=0.1, m=0.2)
    # a period of about 11.5 s: it has not swung back within a 5 s run
    assert "does not swing back within the 5.00 s run" in \
        _pendulum_line(g=1.0, L=3.0, b=0.0, t_end=5.0)


# ----------------------------------------------------------------------------- quarter car
def _two_mass_reference() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """t, [xs, xsdot, xu, xudot] and the body acceleration of the handout's two-mass
    model on the ideal 0.15 m step at 2 s (DIGEST.md's Eq. 2.12, ydot = 0), on a 0.1 ms grid."""
    g, ms, mu, K, kt, c = (TWO[k] for k in ("g", "ms", "mu", "K", "kt", "c"))
    h, t0, t_end = ROAD["height"], ROAD["t_step"], TWO["t_end"]

    def rhs(y):
        def f(_t, z):
            suspension = K * (z[0] - z[2]) + c * (z[1] - z[3])
            return [z[1], -g - suspension / ms, z[3], -g - kt / mu * (z[2] - y) + suspension / mu]
        return f

    t1, t2 = np.linspace(0, t0, 20_001), np.linspace(t0, t_end, 80_001)
    before = solve_ivp(rhs(0.0), (0, t0), [0, 0, 0, 0], t_eval=t1, **TIGHT)
    after = solve_ivp(rhs(h), (t0, t_end), before.y[:, -1], t_eval=t2, **TIGHT)
    t = np.concatenate([t1, t2[1:]])
    Z = np.concatenate([before.y, after.y[:, 1:]], axis=1).T
    acc = np.array([rhs(0.0 if ti <= t0 else h)(ti, z)[1] for ti, z in zip(t, Z, strict=True)])
    return t, Z, acc


@pytest.mark.timeout(120)
def test_the_quarter_car_says_peak_acceleration_travel_and_settling_of_the_handout_s_step():
    t, Z, acc = _two_mass_reference()
    line = explore.quarter_car().explorer.summary
    assert numbers(line, "peak body acceleration") == pytest.approx(np.abs(acc).max(), rel=5e-3)
    travel = 1000 * np.abs(Z[:, 0] - Z[:, 2]).max()
    assert numbers(line, "peak suspension travel") == pytest.approx(travel, rel=5e-3), line
    # the band: 2 % of the body's largest distance from where it rests on the step
    rest, _wheel = vdlab.static_equilibrium_2mass(TWO["g"], TWO["mu"], TWO["ms"], TWO["K"],
                                                 TWO["kt"], y=ROAD["height"])
    away = np.abs(Z[:, 0] - rest)
    settled = t[np.flatnonzero(away > 0.02 * away.max())[-1]]
    said = numbers(line, "the body settles (2 %)")
    assert said == pytest.approx(settled - ROAD["t_step"], abs=0.01), line
    assert "after the step" in line and "m/s²" in line and "mm" in line


@pytest.mark.timeout(60)
def test_an_undamped_body_has_not_settled():
    line = explore.quarter_car(c=0.0).explorer.summary
    assert "the body has not settled by 10.0 s" in line, line


@pytest.mark.timeout(60)
def test_on_the_sine_road_the_quarter_car_says_the_steady_swing_of_the_closed_form():
    m, K, c = ONE["m"], ONE["K"], ONE["c"]
    a, w = ROAD["amplitude"], ROAD["omega"]
    ratio = math.sqrt((K**2 + (c * w) ** 2) / ((K - m * w**2) ** 2 + (c * w) ** 2))
    line = explore.quarter_car(masses=1).explorer.summary
    assert numbers(line, "the body swings") == pytest.approx(1000 * a * ratio, rel=5e-3), line
    assert numbers(line, "the road") == pytest.approx(1000 * a), line


@pytest.mark.timeout(60)
def test_a_result_free_summary_keeps_its_words():
    """Called without a run (as the naming tests call it), the line says whose model."""
    model = explore.MODELS["quarter_car"]
    values = {**model.parameters.defaults(), "masses": 2, "road": "step"}
    assert model.summary(values, {}) == "vdlab's model, solved exactly"


# ----------------------------------------------------------------------------- errors
def _raises_beyond(limit: float):
    def careless_eom(t, z, g, L, b, m):
        if L > limit:
            raise ValueError("L too long for <my> code")
        return np.array([z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]])
    return careless_eom


@pytest.mark.timeout(60)
def test_an_error_in_the_student_s_function_is_in_words_in_the_line():
    e = explore.pendulum(_raises_beyond(3.2)).explorer
    assert e.error is None and "period" in e.summary
    e.sliders["L"].value = 3.5
    assert "L too long" in e.error
    assert e.summary.startswith('<span class="vdlab-live-error">Cannot show these values: ')
    assert "L too long for &lt;my&gt; code" in e.summary  # HTML-escaped
    e.sliders["L"].value = 3.0
    assert e.error is None and "vdlab-live-error" not in e.summary


@pytest.mark.timeout(60)
def test_a_frame_sent_ahead_carries_its_error_in_words():
    e = explore.pendulum(_raises_beyond(3.2)).explorer
    display = {**e._display(), "L": 3.5}
    frame, _points = e._frame_ahead(display, e._key(display))
    assert "Cannot show these values: " in frame["summary"] and "L too long" in frame["summary"]


def _contrast(a, b) -> float:
    def luminance(colour):
        lin = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in to_rgb(colour)]
        return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]
    hi, lo = sorted((luminance(a), luminance(b)), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


@pytest.mark.timeout(60)
def test_the_error_drawn_on_the_figure_is_at_least_4_5_to_1_on_its_box():
    e = explore.pendulum(_raises_beyond(3.2), L=3.5).explorer
    (text,) = [t for t in e.canvas.texts if t["s"].startswith("Cannot show these values")]
    assert _contrast(text["color"], text["box"]["fc"][:7]) >= 4.5, text


# ----------------------------------------------------------------------------- controls
@pytest.mark.timeout(60)
def test_a_choice_s_title_is_its_label_or_why_it_is_off():
    """ipywidgets writes a choice's tooltip as its label's title ("null" without one); the
    page reads it as the radio group's description when the choice is off."""
    e = explore.tyre().explorer
    assert e.choices["slip"].tooltip == "slip"
    e.sliders["T"].value = 100.0  # driving: no brake applies
    assert e.choices["brake"].disabled
    assert e.choices["brake"].tooltip.startswith("T ≥ 0 drives the wheel")
    e.sliders["T"].value = -300.0
    assert not e.choices["brake"].disabled and e.choices["brake"].tooltip == "brake"
