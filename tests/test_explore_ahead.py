"""Frames sent ahead (vdlab.explore.ahead): the kernel's idle time fills the page's store.

Once a hand touches a slider, the kernel sends the frames for the values next
to it, and the page draws one of them, with no message, when the slider reaches
its value. So a frame sent ahead must be exactly the frame the page would get by
asking (a live request, as in test_explore.py): the same curves, texts and
summary for the same slider values, on the same background ("gen"). These tests
touch a slider as the page does, let the event loop run, and compare.

No assertion here depends on how fast the machine is: a solve counts as quick
(AHEAD_SLOW) however long it takes under load, unless a test says otherwise, and a
test that needs a hand to be dragging gives the explorer a clock it moves itself.
Each test has a time limit instead (pytest-timeout).
"""

from __future__ import annotations

import asyncio
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vdlab
from vdlab import explore
from vdlab.explore import ahead, controls, engine

NAMES = list(explore.MODELS)
pytestmark = pytest.mark.timeout(120)


@pytest.fixture(autouse=True)
def _every_solve_is_quick(monkeypatch):
    """The pendulum's solve takes a few ms on a quiet machine and more than AHEAD_SLOW on
    a busy one, which would send nothing ahead: whether a solve is slow is a threshold, so
    the tests set it (test_a_slow_solve_sends_nothing_ahead sets it to 0)."""
    monkeypatch.setattr(ahead, "AHEAD_SLOW", math.inf)


class Clock:
    """A clock for Explorer.clock that only moves when the test says so."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


class Sent(list):
    """Stands in for the canvas's custom messages: records each frame ahead as
    (its content with the message's gen, number n and ack, [its points])."""

    told = 0  # the last frame ahead the page has said it has had
    messages = 0

    def __call__(self, content, buffers=None):
        assert content["type"] == "frames" and len(buffers) == len(content["frames"])
        self.messages += 1
        first = content["n"] - len(content["frames"]) + 1
        for i, (frame, points) in enumerate(zip(content["frames"], buffers, strict=True)):
            self.append(({**frame, "gen": content["gen"], "n": first + i,
                          "ack": content["ack"]}, [bytes(points)]))


def _build(make, **kwargs):
    e = make(**kwargs).explorer
    e.canvas.send = sent = Sent()
    return e, sent


async def _drain(e, acks: bool = True) -> None:
    """Let the event loop run until the explorer has nothing left to send ahead (also
    waiting for a plan put off while a hand drags); the page says what it has had as
    the page's script does (every "ack" frames), unless not acks. The test's time
    limit stops a drain that never ends."""
    sent = e.canvas.send
    while True:
        last = sent[-1][0] if sent else None
        if acks and last is not None and last["n"] - sent.told >= last["ack"]:
            sent.told = last["n"]
            e._on_live(e.canvas, {"type": "ack", "seen": last["n"]})
        if not e.frames_ahead.queue and e.frames_ahead.next is None:
            return
        await asyncio.sleep(0 if isinstance(e.frames_ahead.next, asyncio.Handle) and
                            not isinstance(e.frames_ahead.next, asyncio.TimerHandle) else 0.01)


def _touch(e, name: str) -> None:
    """What the page sends when a pointer, a hand or a key first reaches a slider."""
    e._on_live(e.canvas, {"type": "touch", "name": name})


def _sent_ahead(make, slider: str, **kwargs):
    """Build an explorer, touch ``slider`` as the page does, run until all is sent."""
    async def run():
        e, sent = _build(make, **kwargs)
        _touch(e, slider)
        await _drain(e)
        return e, sent

    return asyncio.run(run())


def _request(e, seq: int, **shown) -> None:
    values = {name: s.value for name, s in e.sliders.items()}
    values.update(shown)
    e._on_live(e.canvas, {"type": "values", "seq": seq, "values": values})


def _display(e, key: str) -> dict:
    """The slider values a key names: "L:12,b:3" -> {L: min + 12 step, ...}."""
    out = {}
    for part in key.split(","):
        name, k = part.split(":")
        s = e.sliders[name]
        out[name] = controls._round(s.min + int(k) * s.step)
    return out


def _steps(e, key: str) -> dict:
    return {name: int(k) for name, k in (p.split(":") for p in key.split(","))}


# ----------------------------------------------------------------------------- what is sent
@pytest.mark.parametrize("name", NAMES)
def test_a_frame_sent_ahead_is_the_frame_the_page_would_get_by_asking(name):
    """First, middle and last frame ahead, each asked for again by a live request: the
    same pixels, styles, texts, summary, key and background."""
    async def run():
        e, sent = _build(getattr(explore, name))
        first = e.model.sliders[0]
        _touch(e, first)
        await _drain(e)
        assert len(sent) > 10, f"{name}: only {len(sent)} frames ahead"
        checked = []
        for i, (content, buffers) in enumerate([sent[0], sent[len(sent) // 2], sent[-1]]):
            _request(e, 100 + i, **_display(e, content["key"]))
            c = e.canvas
            checked.append((content, buffers, c.key, c.gen, c.points, c.lines, c.texts,
                            c.summary))
        return checked

    for content, buffers, key, gen, points, lines, texts, summary in asyncio.run(run()):
        assert (key, gen) == (content["key"], content["gen"])
        assert buffers == [points], f"{name} at {key}: the curves differ from the asked frame"
        assert (lines, texts, summary) == (content["lines"], content["texts"],
                                           content["summary"])


def test_a_pendulum_frame_sent_ahead_shows_the_pendulum_at_its_own_length():
    """Decode theta(t) from the frame's pixels: the solution at the frame's L (solve_ivp)."""
    e, sent = _sent_ahead(explore.pendulum, "L")
    content, buffers = next((c, b) for c, b in sent
                            if _steps(e, c["key"])["L"] == _steps(e, e._solved_key)["L"] + 5)
    L = _display(e, content["key"])["L"]
    n = content["lines"][0]["n"]  # the first live line is theta(t), in degrees
    pixels = np.frombuffer(buffers[0], np.float32).reshape(-1, 2)[:n].astype(float)
    line = e.artists["theta"]
    pixels[:, 1] = e.fig.bbox.height - pixels[:, 1]  # the page's pixels start top left
    t, theta = line.get_transform().inverted().transform(pixels).T
    v = e.values()
    grid = np.linspace(0, v["t_end"], n)
    assert t == pytest.approx(grid, abs=1e-3)
    exact = solve_ivp(lambda _t, z: vdlab.pendulum_eom(_t, z, v["g"], L, v["b"], v["m"]),
                      (0, v["t_end"]), [v["theta0"], 0.0], t_eval=grid, method="DOP853",
                      rtol=1e-10, atol=1e-12)
    here = solve_ivp(lambda _t, z: vdlab.pendulum_eom(_t, z, v["g"], v["L"], v["b"], v["m"]),
                     (0, v["t_end"]), [v["theta0"], 0.0], t_eval=grid, rtol=1e-10, atol=1e-12)
    # ode45's default tolerance (rtol 1e-3) and float32 pixels: well under a pixel (~0.6 deg)
    assert theta == pytest.approx(np.degrees(exact.y[0]), abs=0.3)
    assert np.abs(theta - np.degrees(here.y[0])).max() > 5, "the hand's own L, not L + 5 steps"


def test_frames_ahead_go_nearest_first_two_the_way_the_hand_moves_for_one_back():
    """L dragged up one step: L + 1, L + 2, then L - 1 (the hand came from there: the page
    has it), ...; every other slider's +-1 after the hand's nearest three and +-2 after
    six; only L goes further than that."""
    async def run():
        e, sent = _build(explore.pendulum)
        s = e.sliders["L"]
        _request(e, 1, L=controls._round(s.value + s.step))
        await _drain(e)
        return e, sent

    e, sent = asyncio.run(run())
    here = _steps(e, e._solved_key)
    moves = []
    for content, _b in sent:
        (changed,) = [n for n, k in _steps(e, content["key"]).items() if k != here[n]]
        moves.append((changed, _steps(e, content["key"])[changed] - here[changed]))
    top = round((e.sliders["L"].max - e.sliders["L"].min) / e.sliders["L"].step)
    expected = [d for d in ahead.forward_first(ahead.AHEAD_STEPS)
                if d != -1 and 0 <= here["L"] + d <= top]
    assert [d for n, d in moves if n == "L"] == expected
    assert moves[:2] == [("L", 1), ("L", 2)]
    others = [n for n in e.sliders if n != "L"]
    first = {(n, d) for n in others for d in (1, -1)}
    second = {(n, d) for n in others for d in (2, -2)}
    assert set(moves[2:2 + len(first)]) == first
    assert set(moves[2 + len(first) + 3:2 + len(first) + 3 + len(second)]) == second
    assert all(n == "L" for n, d in moves if abs(d) > ahead.AHEAD_OTHERS)
    assert len(moves) == len(set(moves))


def test_forward_first_takes_every_step_each_way_once_two_forward_per_one_back():
    for reach in (0, 1, 2, 5, 150):
        out = ahead.forward_first(reach)
        assert sorted(out) == [*range(-reach, 0), *range(1, reach + 1)]
        for k in range(1, reach // 2 + 1):  # while both ways last
            assert sum(d > 0 for d in out[:3 * k]) == 2 * k


def test_nothing_is_sent_ahead_before_a_hand_touches_a_slider():
    """A notebook run (nbval, Run All) never touches a slider: no work in the background."""
    async def run():
        e, sent = _build(explore.quarter_car)
        e.sliders["K"].value = 30000.0
        for _ in range(200):
            await asyncio.sleep(0)
        return sent

    assert asyncio.run(run()) == []


def test_no_frame_ahead_for_a_disabled_slider():
    """The two-mass quarter car has no m slider in use: no frame varies it."""
    e, sent = _sent_ahead(explore.quarter_car, "K")
    assert "m" in e.model.disabled(e.values())
    here = _steps(e, e._solved_key)
    assert sent and all(_steps(e, c["key"])["m"] == here["m"] for c, _b in sent)


def test_a_slow_solve_sends_nothing_ahead(monkeypatch):
    """A student's slow function: the kernel stays free for the frames asked for."""
    monkeypatch.setattr(ahead, "AHEAD_SLOW", 0.0)

    _e, sent = _sent_ahead(explore.pendulum, "L")
    assert sent == []


def test_a_student_error_ahead_is_a_message_frame_and_the_shown_frame_is_untouched():
    """A function that fails for long pendulums: those frames carry the message, and the
    explorer's current result, curves and message are as before."""
    def eom(t, z, g, L, b, m):
        if L > 3.2:  # the handout's L is 3 m
            raise ValueError("L too long for this function")
        return vdlab.pendulum_eom(t, z, g, L, b, m)

    async def run():
        e, sent = _build(explore.pendulum, eom=eom)
        before = (e.result, e.message.get_text(), e.artists["theta"].get_data(),
                  [(ax.get_xlim(), ax.get_ylim()) for ax in e.fig.axes])
        _touch(e, "L")
        await _drain(e)
        return e, sent, before

    e, sent, (result, message, theta, limits) = asyncio.run(run())
    failed = [c for c, _b in sent if _display(e, c["key"])["L"] > 3.2]
    fine = [c for c, _b in sent if _display(e, c["key"])["L"] <= 3.2]
    assert failed and fine
    for c in failed:
        assert any("L too long" in t["s"] for t in c["texts"]) and c["lines"][0]["n"] == 0
    assert all(not any(t["s"] for t in c["texts"]) for c in fine)
    assert e.result is result and e.message.get_text() == message == ""
    x, y = e.artists["theta"].get_data()
    assert np.array_equal(x, theta[0]) and np.array_equal(y, theta[1])
    assert [(ax.get_xlim(), ax.get_ylim()) for ax in e.fig.axes] == limits


def test_a_new_background_or_choice_makes_frames_ahead_stale_and_they_come_again():
    """The page drops frames of an older gen; the kernel sends those values again."""
    async def run():
        e, sent = _build(explore.quarter_car)
        _touch(e, "K")
        await _drain(e)
        first = list(sent)
        e.choices["road"].value = "sine"
        await _drain(e)
        # read here: the axes' settle timer may still run while asyncio.run shuts down
        return e.canvas.gen, first, sent[len(first):]

    gen, first, again = asyncio.run(run())
    assert {c["gen"] for c, _b in first} == {first[0][0]["gen"]}
    assert again and all(c["gen"] > first[0][0]["gen"] for c, _b in again)
    assert gen == again[-1][0]["gen"]  # the synced frame's background
    assert {c["key"] for c, _b in first} & {c["key"] for c, _b in again}


def test_pins_after_frames_ahead_are_the_current_curves():
    e, _sent = _sent_ahead(explore.pendulum, "b")
    x, y = e.artists["theta"].get_data()
    e.pin()
    ghost = e.ghosts[0]
    assert np.array_equal(ghost.get_xdata(), x) and np.array_equal(ghost.get_ydata(), y)


def test_closing_the_explorer_stops_the_frames_ahead(monkeypatch):
    monkeypatch.setattr(ahead, "AHEAD_BATCH", 0.0)  # a frame per loop turn, however fast

    async def run():
        e, sent = _build(explore.tyre)
        _touch(e, "T")
        await asyncio.sleep(0)
        await asyncio.sleep(0)
        e.close()
        count = len(sent)
        for _ in range(50):
            await asyncio.sleep(0)
        return count, sent

    count, sent = asyncio.run(run())
    assert len(sent) == count < ahead.AHEAD_WINDOW


def test_the_key_names_each_slider_step_as_the_page_does():
    """The page rounds (value - min) / step half up; so does the kernel, for every slider."""
    e = explore.pendulum().explorer
    for name, s in e.sliders.items():
        for k in (0, 1, round((s.max - s.min) / s.step)):
            value = s.min + k * s.step
            assert f"{name}:{k}" in e._key({**e._display(), name: value}).split(",")
            nudged = value + 0.49 * s.step
            assert f"{name}:{k}" in e._key({**e._display(), name: nudged}).split(","), \
                (name, value, math.floor((nudged - s.min) / s.step + 0.5))


def test_at_most_a_window_of_frames_ahead_is_on_its_way(monkeypatch):
    """Over a slow link the asked-for frames must not queue behind the frames ahead: with no
    word from the page the kernel stops after AHEAD_WINDOW; what the page says has come (an
    ack, or "seen" in a request) lets as many more go; a new touch opens a fresh window."""
    monkeypatch.setattr(ahead, "AHEAD_STEPS", 150)  # more than two windows
    monkeypatch.setattr(engine, "SETTLE", 0.0)  # the request below is no drag

    async def run():
        e, sent = _build(explore.quarter_car)
        _touch(e, "K")
        counts = []
        says = ({"type": "ack", "seen": 10},
                {"type": "values", "seq": 1, "seen": 20, "values": {}},
                {"type": "touch", "name": "c"})
        for say in says:
            for _ in range(300):
                await asyncio.sleep(0)
            counts.append(len(sent))
            e._on_live(e.canvas, say)
        for _ in range(300):
            await asyncio.sleep(0)
        counts.append(len(sent))
        return e, sent, counts

    e, sent, counts = asyncio.run(run())
    w = ahead.AHEAD_WINDOW
    assert counts == [w, w + 10, w + 20, 2 * w + 20], counts
    assert [c["n"] for c, _b in sent] == list(range(1, len(sent) + 1))
    assert all(c["ack"] == w // 2 for c, _b in sent)


@pytest.mark.parametrize("batch", [0.0, math.inf])
def test_frames_ahead_made_within_the_batch_time_travel_in_one_message(monkeypatch, batch):
    """AHEAD_BATCH 0: a message per frame; no end: a window of frames per message."""
    monkeypatch.setattr(ahead, "AHEAD_BATCH", batch)
    monkeypatch.setattr(ahead, "AHEAD_STEPS", 150)  # more than a window
    _e, sent = _sent_ahead(explore.pendulum, "m")
    per_message = 1 if batch == 0 else ahead.AHEAD_WINDOW
    assert len(sent) > ahead.AHEAD_WINDOW
    assert sent.messages == math.ceil(len(sent) / per_message)


def test_no_frames_ahead_while_a_hand_drags_and_they_come_when_it_rests(monkeypatch):
    """A drag's requests leave the CPU to the browser; SETTLE after the last one the
    frames around where the hand stopped come."""
    monkeypatch.setattr(engine, "SETTLE", 0.2)

    async def run():
        e, sent = _build(explore.pendulum)
        e.clock = clock = Clock()  # the hand's 20 ms between moves, however slow the solves
        s = e.sliders["L"]
        for i in range(1, 6):  # five moves, 20 ms apart
            _request(e, i, L=controls._round(s.value + i * s.step))
            clock.now += 0.02
            await asyncio.sleep(0.25)  # a put-off plan comes back, sees the hand drag
        during = len(sent)
        clock.now += engine.SETTLE  # the hand rests
        await _drain(e)
        return e, during, sent

    e, during, sent = asyncio.run(run())
    assert during == 0
    here = _steps(e, e._solved_key)
    assert sent and _steps(e, sent[0][0]["key"])["L"] == here["L"] + 1


def test_a_page_with_no_frames_ahead_gets_them_again():
    """A reloaded page (or a second view) touches with an empty store ("fresh"): the
    kernel sends the frames ahead again; a page that has them does not get them twice."""
    async def run():
        e, sent = _build(explore.pendulum)
        _touch(e, "L")
        await _drain(e)
        first = len(sent)
        _touch(e, "b")
        _touch(e, "L")  # the same page again: nothing new to send for L
        await _drain(e)
        again = len(sent)
        e._on_live(e.canvas, {"type": "touch", "name": "L", "fresh": True})
        await _drain(e)
        return first, again, sent

    first, again, sent = asyncio.run(run())
    keys = [c["key"] for c, _b in sent]
    assert set(keys[:first]) <= set(keys[again:])  # all of L's frames came once more
    assert len(set(keys[:again])) == again  # but never twice to a page that had them
