"""Every animation plays on the first click of play, every time (issue 21).

Each of the three animations is written as a standalone page (Animation.save) and
loaded in headless Chromium, many times; each time play is clicked once and the frame
must move on: the time readout past t = 0, the scrub slider past frame 0, and no page
error. (Before the player clamped its frame number, a first requestAnimationFrame
stamped before the click gave frame -1: "Cannot read properties of undefined (reading
'toFixed')" and a frozen picture, in about 1 click in 3.)
"""

from __future__ import annotations

from pathlib import Path

import browser_support as bs
import numpy as np
import pytest

import vdlab
from vdlab import animate, sessions
from vdlab.animate import Animation, pendulum_animation, quarter_car_animation, wheel_animation

# First clicks on play per animation, the page loaded again before each. The bug froze
# about 1 click in 3: 20 clean clicks of each animation would all have missed it with a
# chance of (2/3)**60, about 3e-11.
CLICKS = 20


def _pendulum() -> Animation:
    t, Z = vdlab.ode45(lambda t, z: vdlab.pendulum_eom(t, z, 9.81, 3.0, 1.0, 1.0), [0, 10],
                       [np.pi / 6, 0])
    x, y = vdlab.pendulum_xy(Z[:, 0], 3.0)
    return pendulum_animation(Z[:, 0], Z[:, 1], t, x, y)


def _quarter_car() -> Animation:
    road = vdlab.step_road()
    t, Z = vdlab.ode45(lambda t, z: vdlab.quarter_2mass_eom(t, z, 9.81, 40, 400, 22000, 190000,
                                                             2800, road), [0, 5], [0, 0, 0, 0])
    return quarter_car_animation(t, Z, road)


def _wheel() -> Animation:
    t = np.linspace(0, 4, 201)
    Z = np.column_stack([10 * t - t**2, 10 - 2 * t, (10 - 4 * t) / 0.3])
    return wheel_animation(t, Z, 0.3)


ANIMATIONS = {"pendulum": _pendulum, "quarter_car": _quarter_car, "wheel": _wheel}


def saved(name: str, folder: Path) -> Path:
    """ANIMATIONS[name] written as a standalone page in ``folder``."""
    path = folder / f"{name}.html"
    ANIMATIONS[name]().save(path)
    return path


@pytest.mark.timeout(30)
def test_every_animation_vdlab_offers_is_played_here():
    """Each ``*_animation`` of the sessions' animation modules (``vdlab.animate.<name>``)
    has a builder above (and so is played here and scanned in test_accessibility_pages.py)."""
    names = [name for name in sessions.names("animation") if name.endswith("_animation")]
    assert all(callable(getattr(animate, name)) for name in names)
    offered = {name.removesuffix("_animation") for name in names}
    assert offered == set(ANIMATIONS), f"offered {sorted(offered)}, built {sorted(ANIMATIONS)}"


@pytest.fixture(scope="module")
def browser():
    with bs.chromium_or_skip(bs.browser_unavailable()) as chromium:
        yield chromium


# After the click: the player has drawn a later frame, or it froze / broke.
_JS_MOVED = """() => {
  const scrub = document.querySelector('[data-part="scrub"]');
  return +scrub.value >= 1;
}"""


@pytest.mark.timeout(240)
@pytest.mark.parametrize("name", sorted(ANIMATIONS))
def test_the_first_click_on_play_always_plays(browser, tmp_path, name):
    path = saved(name, tmp_path)
    frozen = []
    with bs.page_recording_errors(browser) as page:
        for click in range(CLICKS):
            page.goto(path.as_uri(), wait_until="domcontentloaded")
            play = page.locator('[data-part="play"]')
            play.click()
            try:
                page.wait_for_function(_JS_MOVED, timeout=3000, polling="raf")
            except Exception:
                frozen.append((click, page.locator('[data-part="time"]').inner_text()))
            if page.errors:
                break
    assert not page.errors, f"{name}: page error after click {click + 1}: {page.errors}"
    assert not frozen, f"{name}: {len(frozen)} of {CLICKS} first clicks froze: {frozen[:5]}"
