"""The animations: what they draw, how big they are, and bad input."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

import vdlab
from vdlab.animate import pendulum_animation, quarter_car_animation, wheel_animation


def _data(html: str) -> dict:
    """The frame data embedded beside the player's script."""
    found = re.search(r'<script type="application/json" class="vdlab-anim-data">(.*?)</script>',
                      html)
    return json.loads(found.group(1))["data"]


@pytest.fixture(scope="module")
def pendulum_run():
    t, Z = vdlab.ode45(lambda t, z: vdlab.pendulum_eom(t, z, 9.81, 3.0, 1.0, 1.0), [0, 10],
                       [np.pi / 6, 0])
    x, y = vdlab.pendulum_xy(Z[:, 0], 3.0)
    return t, Z, x, y


def test_pendulum_animation_plays_in_real_time_from_the_handouts_arguments(pendulum_run):
    """10 s at 25 fps is 251 frames, 1/25 s apart, with play/pause and a time slider."""
    t, Z, x, y = pendulum_run
    html = pendulum_animation(Z[:, 0], Z[:, 1], t, x, y).data
    d = _data(html)
    assert len(d["t"]) == 251
    np.testing.assert_allclose(np.diff(d["t"]), 1 / 25, rtol=1e-9)
    assert "play" in html and 'type="range"' in html and "requestAnimationFrame" in html
    assert len(html.encode()) < 1_000_000


def test_pendulum_animation_draws_the_mass_where_the_solution_puts_it(pendulum_run):
    """The bob's pixels are an affine map of (x, y): the rod length is the same in every frame."""
    t, Z, x, y = pendulum_run
    d = _data(pendulum_animation(Z[:, 0], Z[:, 1], t, x, y).data)
    rod = np.hypot(np.array(d["px"]) - 170, np.array(d["py"]) - 30)
    # L = 3 m is drawn as 140 px; frames between solver outputs are interpolated along the chord
    np.testing.assert_allclose(rod, 140, atol=0.5)
    # bob to the right of the pivot exactly when x > 0
    x_frames = np.interp(d["t"], t, x)
    assert np.array_equal(np.array(d["px"]) > 170.005, x_frames > 1e-4)


def test_quarter_car_animation_follows_both_masses_and_the_road():
    t, Z = vdlab.ode45(lambda t, z: vdlab.quarter_2mass_eom(t, z, 9.81, 40, 400, 22000, 190000,
                                                             2800), [0, 10], [0, 0, 0, 0],
                       breakpoints=[2])
    html = quarter_car_animation(t, Z, vdlab.step_road()).data
    d = _data(html)
    # the road under the tyre rises by 0.15 m * 300 px/m = 45 px at the step
    ground = np.array(d["ground"])
    assert ground[0] - ground[-1] == pytest.approx(45, abs=0.01)
    # the body ends higher than it started settling: its pixel row goes up (smaller)
    assert d["body"][-1] < d["body"][0] - 10 + 300 * 0.2011
    assert "wheel" in d and len(html.encode()) < 1_000_000


def test_one_mass_quarter_car_animation_has_no_wheel():
    t, Z = vdlab.ode45(lambda t, z: vdlab.quarter_1mass_eom(t, z, 9.8, 440, 22000, 2800), [0, 5],
                       [0, 0])
    d = _data(quarter_car_animation(t, Z, vdlab.sine_road()).data)
    assert "wheel" not in d


def test_wheel_animation_turns_the_wheel_by_the_integral_of_omega():
    """Rolling without slip at 10 m/s, R = 0.5 m: 20 rad/s, the spokes turn 20 rad per second."""
    t = np.linspace(0, 2, 201)
    Z = np.column_stack([10 * t, np.full_like(t, 10.0), np.full_like(t, 20.0)])
    d = _data(wheel_animation(t, Z, 0.5).data)
    expected = np.degrees(20 * np.array(d["t"])) % 360
    diff = (np.array(d["ang"]) - expected + 180) % 360 - 180
    assert np.max(np.abs(diff)) < 0.01
    np.testing.assert_allclose(d["wr"], 10.0)


@pytest.mark.parametrize(("call", "match"), [
    (lambda: pendulum_animation([0, 1], [0, 0], [0, 1], [0], [0, 0]), "x must have one entry"),
    (lambda: pendulum_animation([0, 1, 2], [0] * 3, [0, 1, 0.5], [0] * 3, [0] * 3),
     "t must run one way"),
    (lambda: pendulum_animation([0, 1], [0, 0], [0, 1], [0, 0], [0, 0], fps=0), "fps"),
    (lambda: quarter_car_animation([0, 1], np.zeros((2, 3)), vdlab.sine_road()), "2 or 4 columns"),
    (lambda: quarter_car_animation([0, 1], np.zeros((2, 2)), "sine"), "road must be a function"),
    (lambda: wheel_animation([0, 1], np.zeros((2, 3)), -0.3), "R must be a positive"),
    (lambda: wheel_animation([0, np.nan], np.zeros((2, 3)), 0.3), "t must contain only finite"),
])
def test_bad_input_is_named(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()
