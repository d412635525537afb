"""The quarter-car animation's picture, frame by frame (issue 29): the body above the wheel,
the springs between what they join, their lengths to scale.

Two readings of the same frames: the data and sizes Python hands the player (what
animation.js places), and animation.js itself run in Node with a stand-in for the SVG,
which records where each part is put and between which heights each zig-zag is drawn.
Heights are SVG pixels, growing downwards: "above" is a smaller number.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vdlab
from vdlab.animate import quarter_car_animation
from vdlab.sessions.quarter_car import quarter_car as physics

PX_PER_M = 300.0  # the animation's stated scale, at exaggerate=1
DRAW_JS = Path(vdlab.sessions.quarter_car.__file__).parent / "animation.js"
TWO = physics.PARAMETERS_2MASS.defaults()
ONE = physics.PARAMETERS_1MASS.defaults()


def _config(html: str) -> dict:
    found = re.search(r'<script type="application/json" class="vdlab-anim-data">(.*?)</script>',
                      html)
    return json.loads(found.group(1).replace("<\\/", "</"))


def _svg_height(html: str) -> float:
    return float(re.search(r'<svg [^>]*height="([0-9.]+)"', html).group(1))


def _two_mass_run(road, t_end=10.0):
    """The handout's Task 2.2 from z0 = 0, solved by SciPy (not vdlab's solver)."""
    g, mu, ms, K, kt, c = (TWO[p] for p in ("g", "mu", "ms", "K", "kt", "c"))

    def rhs(t, z):
        y, _ = road(t)
        s = K * (z[0] - z[2]) + c * (z[1] - z[3])
        return [z[1], -g - s / ms, z[3], -g - kt / mu * (z[2] - y) + s / mu]

    tight = {"method": "DOP853", "rtol": 1e-9, "atol": 1e-11, "max_step": 0.005}
    before = solve_ivp(rhs, [0.0, 2.0], [0, 0, 0, 0], **tight)  # the step comes at 2 s
    after = solve_ivp(rhs, [2.0, t_end], before.y[:, -1], **tight)
    return np.concatenate([before.t, after.t[1:]]), np.concatenate([before.y.T, after.y.T[1:]])


def _one_mass_run(road, t_end=10.0):
    g, m, K, c = (ONE[p] for p in ("g", "m", "K", "c"))

    def rhs(t, z):
        y, ydot = road(t)
        return [z[1], -g - K / m * (z[0] - y) - c / m * (z[1] - ydot)]

    sol = solve_ivp(rhs, [0, t_end], [0, 0], method="DOP853", rtol=1e-9, atol=1e-11,
                    max_step=0.005)
    return sol.t, sol.y.T


RUNS = {
    "two masses, handout's step (Task 2.2)": lambda: (*_two_mass_run(vdlab.step_road()),
                                                      vdlab.step_road()),
    "two masses, sine road": lambda: (*_two_mass_run(vdlab.sine_road()), vdlab.sine_road()),
    "one mass, sine road (Task 2.1)": lambda: (*_one_mass_run(vdlab.sine_road()),
                                               vdlab.sine_road()),
    "one mass, 10 ms step (the damper's kick)": lambda: (
        *_one_mass_run(vdlab.step_road(rise_time=0.01)), vdlab.step_road(rise_time=0.01)),
}


@pytest.fixture(scope="module", params=sorted(RUNS))
def drawn(request):
    t, Z, road = RUNS[request.param]()
    html = quarter_car_animation(t, Z, road).data
    config = _config(html)
    frames = np.array(config["data"]["t"])
    states = np.column_stack([np.interp(frames, t, Z[:, j]) for j in range(Z.shape[1])])
    return request.param, html, config, frames, states, road


@pytest.mark.timeout(120)
def test_the_body_is_above_the_wheel_and_the_springs_are_between_at_every_frame(drawn):
    name, html, config, _frames, _states, _road = drawn
    d, g = {k: np.array(v) for k, v in config["data"].items()}, config["geometry"]
    body_bottom = d["body"]
    body_top = body_bottom - g["body_height"]
    if "wheel" in d:
        wheel_top, wheel_bottom = d["wheel"] - g["wheel_half"], d["wheel"] + g["wheel_half"]
        suspension = wheel_top - body_bottom
        tyre = d["ground"] - wheel_bottom
        assert tyre.min() > 0, f"{name}: the wheel sinks into the road ({tyre.min():.1f} px)"
    else:
        suspension = d["ground"] - body_bottom
    worst = int(suspension.argmin())
    shortest = g.get("pot_height", 1)  # the damper's cylinder must fit between them
    assert suspension.min() >= shortest, (
        f"{name}: at t = {d['t'][worst]:.2f} s the suspension is {suspension[worst]:.1f} px "
        f"long (body bottom {body_bottom[worst]:.1f} px, below it {shortest} px at least)")
    assert body_top.min() >= 0 and d["ground"].max() <= _svg_height(html), (
        f"{name}: the picture leaves the drawing")


@pytest.mark.timeout(120)
def test_the_spring_lengths_are_to_scale(drawn):
    """Each spring's drawn length changes by 300 px per metre of its compression."""
    name, _html, config, _frames, states, road = drawn
    d, g = {k: np.array(v) for k, v in config["data"].items()}, config["geometry"]
    y = road(d["t"])[0]
    if "wheel" in d:
        suspension = d["wheel"] - g["wheel_half"] - d["body"]
        tyre = d["ground"] - d["wheel"] - g["wheel_half"]
        stretch, tyre_stretch = states[:, 0] - states[:, 2], states[:, 2] - y
        np.testing.assert_allclose(tyre - tyre[0], PX_PER_M * (tyre_stretch - tyre_stretch[0]),
                                   atol=0.01, err_msg=name)
    else:
        suspension, stretch = d["ground"] - d["body"], states[:, 0] - y
    np.testing.assert_allclose(suspension - suspension[0], PX_PER_M * (stretch - stretch[0]),
                               atol=0.01, err_msg=name)


# animation.js run for every frame: part(name).setAttribute records, lib.zigzag records the
# heights between which each spring is drawn.
_HARNESS = """
const fs = require("fs");
const config = JSON.parse(fs.readFileSync(0, "utf8"));
const VDLAB_DRAW = {};
eval(fs.readFileSync(process.argv[1], "utf8"));
const frames = [];
for (let k = 0; k < config.data.t.length; k++) {
  const set = {}, springs = [];
  const part = (name) => ({ setAttribute: (a, v) => { set[name + "." + a] = +v; } });
  const lib = { zigzag: (x, a, b, w) => { springs.push([x, a, b]); return ""; },
                format: (v, n) => v.toFixed(n) };
  VDLAB_DRAW[config.kind](part, config.data, k, config.geometry, false, lib);
  frames.push({ set: set, springs: springs });
}
process.stdout.write(JSON.stringify(frames));
"""


@pytest.mark.timeout(120)
def test_animation_js_draws_the_springs_downwards_between_body_wheel_and_road(drawn):
    node = shutil.which("node")
    if node is None:
        pytest.skip("Node is not installed: animation.js is read from its data above only")
    name, _html, config, _frames, _states, _road = drawn
    out = subprocess.run([node, "-e", _HARNESS, str(DRAW_JS)], input=json.dumps(config),
                         capture_output=True, text=True, timeout=60, check=True)
    g, two = config["geometry"], "wheel" in config["data"]
    for k, frame in enumerate(json.loads(out.stdout)):
        s, t = frame["set"], config["data"]["t"][k]
        body_bottom = s["body.y"] + g["body_height"]
        suspension = frame["springs"][0]
        low = s["wheel.y"] if two else config["data"]["ground"][k]
        assert suspension[1] == pytest.approx(body_bottom), f"{name}, t = {t} s"
        assert suspension[2] == pytest.approx(low), f"{name}, t = {t} s"
        assert suspension[2] - suspension[1] >= g.get("pot_height", 1), (
            f"{name}, t = {t} s: the suspension is drawn from {suspension[1]} down to "
            f"{suspension[2]} px")
        # the damper: its cylinder on the wheel (or road), its rod from the body into it
        assert s["pot.y"] >= body_bottom and s["pot.y"] + g["pot_height"] == pytest.approx(low)
        assert s["rod.y1"] == pytest.approx(body_bottom) and s["rod.y2"] > s["pot.y"]
        if two:
            tyre = frame["springs"][1]
            assert tyre[1] == pytest.approx(s["wheel.y"] + 2 * g["wheel_half"])
            assert tyre[2] > tyre[1], f"{name}, t = {t} s: the tyre is drawn upwards"
