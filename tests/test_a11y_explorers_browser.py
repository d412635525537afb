"""The explorers as a screen reader and a keyboard meet them (issue 33 items 1, 3 and 7), in
Voila's lecture page (as `make present`) in Debian's Chromium: Chromium's accessibility
tree (CDP Accessibility.getFullAXTree) and what the live regions are given to say.

* a key press on each slider of each explorer: one new sentence in its status region,
  different from before and naming the lesson's quantity; quick key presses say one
  sentence, and so does a mouse drag once let go;
* each choice is a radio group with a name, each option says whether it is checked (the
  checked one shown at 3:1 and more, bold and with a check mark), the arrow keys move it
  and the result is said;
* every slider's aria-valuetext is its value rounded to the step, with the unit;
  disabled sliders are aria-disabled, out of the Tab order, with the reason as their
  description;
* every Tab stop of the explorers has a 3 px focus ring at 3:1 or more on white;
* a student's function that raises: the error in words in the alert region (assertive),
  the line above the figure and the canvas' label (a page of its own).

CDP's "valuetext" property is empty in this Chromium even for static markup
(<div role=slider aria-valuetext=...>), so the values are read from the DOM.
The result sentences themselves are checked against references in test_a11y_explorers.py.
"""

from __future__ import annotations

import math
import re
import time

import accessibility_support as acc
import browser_support as bs
import pytest

from vdlab import explore

NAMES = list(explore.EXPLORERS)  # the lecture page shows them in the registry's order
# What each lesson's sentence names (the tyre's: as it said before issue 33)
LESSON = {"pendulum": r"period [0-9.]+ s",
          "quarter_car": r"peak body acceleration [0-9.]+ m/s².*peak suspension travel [0-9.]+ mm",
          "tyre": r"stops after [0-9.]+ s|still moving at|Driving: after"}
# The sliders as the kernel makes them, by explorer: step, unit (from the label) and
# whether they start off, with the reason
SLIDERS = {}
for _name in NAMES:
    _e = explore.EXPLORERS[_name]().explorer
    _off = _e._off
    SLIDERS[_name] = {n: (s.step, s.description[s.description.rfind("(") + 1:-1],
                          _off.get(n)) for n, s in _e.sliders.items()}
    _e.close()

# Every text the status regions are given from now on: explorer (page order), role, text.
_JS_RECORD = """() => {
  window.__said = [];
  const canvases = [...document.querySelectorAll('canvas.vdlab-live-canvas')];
  for (const region of document.querySelectorAll('.vdlab-live-status')) {
    const i = canvases.indexOf(region.parentElement.querySelector('canvas.vdlab-live-canvas'));
    new MutationObserver(() => {
      if (region.textContent) window.__said.push(
        { i, role: region.getAttribute('role'), text: region.textContent });
    }).observe(region, { childList: true, characterData: true, subtree: true });
  }
}"""

# Explorer i's output (the rows of controls and the figure), and its parts.
_JS_BOX = """(i) => [...document.querySelectorAll('.jp-OutputArea-output')]
    .filter(o => o.querySelector('canvas.vdlab-live-canvas'))[i]"""


def _said(page) -> list[dict]:
    return page.evaluate("() => window.__said")


def _summary(page, i: int) -> str:
    return page.evaluate(f"(i) => ({_JS_BOX})(i).querySelector('.vdlab-live-summary')"
                         ".textContent.trim()", i)


def _handle(page, i: int, name: str):
    return page.locator(f"{_box_selector(page, i)} .noUi-handle").nth(
        list(SLIDERS[NAMES[i]]).index(name))


def _box_selector(page, i: int) -> str:
    """A CSS selector of explorer i's output (it is marked for the locators)."""
    page.evaluate(f"(i) => ({_JS_BOX})(i).dataset.a11yBox = String(i)", i)
    return f'[data-a11y-box="{i}"]'


def _next_said(page, count: int, i: int, timeout: float = 15.0, role: str | None = None
               ) -> dict:
    """The first text given to explorer i's regions after the first ``count`` of all."""
    deadline = time.monotonic() + timeout
    while True:
        new = [s for s in _said(page)[count:] if s["i"] == i and role in (None, s["role"])]
        if new:
            return new[0]
        if time.monotonic() > deadline:
            raise AssertionError(f"explorer {NAMES[i]}: nothing said within {timeout:.0f} s; "
                                 f"the line shows {_summary(page, i)!r}")
        time.sleep(0.1)


def _ax_nodes(page) -> list[dict]:
    """Chromium's accessibility tree, each node as {role, name, description, props, id,
    children}."""
    cdp = page.context.new_cdp_session(page)
    try:
        nodes = cdp.send("Accessibility.getFullAXTree")["nodes"]
    finally:
        cdp.detach()

    def value(n, key):
        v = n.get(key)
        return v.get("value") if v else None
    return [{"role": value(n, "role"), "name": value(n, "name"),
             "description": value(n, "description"), "id": n["nodeId"],
             "children": n.get("childIds", []),
             "props": {p["name"]: p["value"].get("value") for p in n.get("properties", [])}}
            for n in nodes if not n.get("ignored")]


def _luminance(rgb: tuple[float, ...]) -> float:
    lin = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def _css_rgb(text: str) -> tuple[float, ...]:
    r, g, b = (float(x) / 255 for x in re.findall(r"[0-9.]+", text)[:3])
    return r, g, b


def _contrast(a: str, b: str) -> float:
    hi, lo = sorted((_luminance(_css_rgb(a)), _luminance(_css_rgb(b))), reverse=True)
    return (hi + 0.05) / (lo + 0.05)


# ----------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def browser():
    with bs.chromium_or_skip(bs.browser_unavailable()) as chromium:
        yield chromium


@pytest.fixture(scope="module")
def lecture(browser):
    server = bs.Voila(bs.LECTURE)
    server.start()
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    try:
        bs.open_lecture(page, server.url)
        page.evaluate(_JS_RECORD)
        yield page
    finally:
        page.close()
        server.stop()


# ----------------------------------------------------------------------------- values
@pytest.mark.timeout(300)
def test_every_valuetext_is_rounded_to_the_step_with_its_unit(lecture):
    page = lecture
    for i, name in enumerate(NAMES):
        for slider, (step, unit, _off) in SLIDERS[name].items():
            handle = _handle(page, i, slider)
            text = handle.get_attribute("aria-valuetext")
            now = float(handle.get_attribute("aria-valuenow"))
            low = float(handle.get_attribute("aria-valuemin"))
            decimals = max(0, -math.floor(math.log10(step) + 1e-9))
            number = r"-?\d+" + (rf"\.\d{{{decimals}}}" if decimals else "")
            spoken = "" if unit == "-" else unit if unit == "°" else " " + unit
            assert re.fullmatch(number + re.escape(spoken), text), \
                f"{name} {slider}: aria-valuetext {text!r} (step {step}, unit {unit!r})"
            assert float(text.removesuffix(spoken)) == pytest.approx(now, abs=1e-12), text
            steps = (now - low) / step  # aria-valuenow not rounded to one decimal
            assert abs(steps - round(steps)) < 1e-6, f"{name} {slider}: aria-valuenow {now}"


@pytest.mark.timeout(300)
def test_disabled_sliders_are_aria_disabled_out_of_the_tab_order_with_the_reason(lecture):
    page = lecture
    off = {(name, s): why for name in NAMES for s, (_st, _u, why) in SLIDERS[name].items()
           if why}
    assert ("quarter_car", "m") in off and ("quarter_car", "amplitude") in off, off
    nodes = {(n["name"] or "").split(" (")[0]: n for n in _ax_nodes(page)
             if n["role"] == "slider" and n["name"]}
    for (name, slider), why in off.items():
        handle = _handle(page, NAMES.index(name), slider)
        assert handle.get_attribute("aria-disabled") == "true"
        assert handle.get_attribute("tabindex") == "-1"
        node = nodes[slider]
        assert node["props"].get("disabled") is True and node["description"] == why, node
    # Tab from the quarter car's first slider through its controls: never onto one off
    box = _box_selector(page, NAMES.index("quarter_car"))
    _handle(page, NAMES.index("quarter_car"), "K").focus()
    reached = []
    for _ in range(25):
        page.keyboard.press("Tab")
        reached.append(page.evaluate(f"""() => {{ const a = document.activeElement;
            return a.closest('{box}') ? a.getAttribute('aria-label') || a.textContent : ''; }}"""))
    labels = [r.split(" (")[0] for r in reached if r]
    assert "ms" in labels and "kt" in labels, reached  # the ones that apply are reached
    assert "m" not in labels and "amplitude" not in labels, reached


# ----------------------------------------------------------------------------- speaking
@pytest.mark.timeout(600)
def test_a_key_press_on_each_slider_says_the_lesson_s_new_result(lecture):
    page = lecture
    for i, name in enumerate(NAMES):
        for slider, (_step, _unit, off) in SLIDERS[name].items():
            if off:
                continue
            handle = _handle(page, i, slider)
            at_top = handle.get_attribute("aria-valuenow") == handle.get_attribute("aria-valuemax")
            there, back = ("PageDown", "PageUp") if at_top else ("PageUp", "PageDown")
            before, count = _summary(page, i), len(_said(page))
            handle.focus()
            page.keyboard.press(there)
            said = _next_said(page, count, i)
            assert said["role"] == "status", said
            assert said["text"] != before, f"{name} {slider}: {there} said the same {before!r}"
            assert re.search(LESSON[name], said["text"]), f"{name} {slider}: {said['text']!r}"
            assert said["text"] == _summary(page, i)  # the line the figure shows now
            count = len(_said(page))
            page.keyboard.press(back)
            assert _next_said(page, count, i)["text"] == before


@pytest.mark.timeout(300)
def test_quick_key_presses_say_one_sentence_and_a_drag_says_its_result_when_let_go(lecture):
    page = lecture
    i = NAMES.index("pendulum")
    handle = _handle(page, i, "L")
    handle.focus()
    count = len(_said(page))
    for _ in range(8):
        page.keyboard.press("ArrowLeft")
        page.wait_for_timeout(60)
    _next_said(page, count, i)
    page.wait_for_timeout(2000)  # anything else would have come by now
    new = [s for s in _said(page)[count:] if s["i"] == i]
    assert len(new) == 1, f"8 quick key presses said {len(new)} sentences: {new}"
    assert new[0]["text"] == _summary(page, i)
    # a drag with the mouse: said once it is let go, the frame the hand left
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    count = len(_said(page))
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(x + 4 * k, y)
        page.wait_for_timeout(40)
    page.wait_for_timeout(1000)  # held still, not yet let go: nothing is said
    assert not [s for s in _said(page)[count:] if s["i"] == i], "said while the hand holds"
    page.mouse.up()
    said = _next_said(page, count, i)
    page.wait_for_timeout(1500)
    assert said["text"] == _summary(page, i) and re.search(LESSON["pendulum"], said["text"])
    assert len([s for s in _said(page)[count:] if s["i"] == i]) == 1


# ----------------------------------------------------------------------------- choices
@pytest.mark.timeout(300)
def test_each_choice_is_a_named_radio_group_whose_options_say_their_state(lecture):
    page = lecture
    nodes = _ax_nodes(page)
    by_id = {n["id"]: n for n in nodes}
    groups = [n for n in nodes if n["role"] == "radiogroup"]
    labels = [c.label for name in NAMES for c in explore.MODELS[name].choices]
    assert [g["name"] for g in groups] == labels, groups

    def radios(group):
        found, todo = [], list(group["children"])
        while todo:
            n = by_id.get(todo.pop(0))
            if n is None:
                continue
            if n["role"] == "radio":
                found.append(n)
            else:
                todo[:0] = n["children"]
        return found
    for group in groups:
        options = radios(group)
        assert len(options) >= 2, group
        assert [o["props"].get("checked") for o in options].count("true") == 1, options
        assert all(o["props"].get("checked") in ("true", "false") for o in options), options
    # the chosen one, seen: dark against the others at 3:1 or more, bold, a check mark
    style = page.evaluate("""() => [...document.querySelectorAll('.vdlab-choice button')]
        .map(b => { const s = getComputedStyle(b);
                    return { on: b.getAttribute('aria-checked') === 'true', bg: s.backgroundColor,
                             weight: s.fontWeight, mark: getComputedStyle(b, '::before').content,
                             tabindex: b.getAttribute('tabindex') }; })""")
    on = [s for s in style if s["on"]]
    off = [s for s in style if not s["on"]]
    for a in on:
        assert int(a["weight"]) >= 700 and "✓" in a["mark"] and a["tabindex"] == "0", a
        for b in off:
            assert _contrast(a["bg"], b["bg"]) >= 3, (a, b)
            assert b["tabindex"] == "-1" and "✓" not in b["mark"], b
    # the arrow key moves the choice: checked, said, and back
    i = NAMES.index("quarter_car")
    box = _box_selector(page, i)
    count = len(_said(page))
    page.locator(f'{box} [role=radio][aria-checked="true"]').first.focus()
    before = page.evaluate("() => document.activeElement.textContent.trim()")
    page.keyboard.press("ArrowLeft")
    page.wait_for_function("(b) => document.activeElement.getAttribute('aria-checked') === 'true'"
                           " && document.activeElement.textContent.trim() !== b", arg=before,
                           timeout=10_000)
    said = _next_said(page, count, i)
    assert re.search(LESSON["quarter_car"], said["text"]), said
    assert said["text"] == _summary(page, i)
    checked = [n["name"] for n in _ax_nodes(page) if n["role"] == "radio"
               and n["props"].get("checked") == "true"]
    assert "1 mass" in checked, checked
    count = len(_said(page))
    page.keyboard.press("ArrowRight")
    _next_said(page, count, i)
    if not acc.have_axe():
        acc.assert_clean(page, "the lecture page after the choices and keys")


# ----------------------------------------------------------------------------- focus
@pytest.mark.timeout(300)
def test_every_tab_stop_of_the_explorers_has_a_3px_ring_at_3_to_1(lecture):
    page = lecture
    page.evaluate("() => document.activeElement && document.activeElement.blur()")
    page.mouse.click(5, 5)
    seen, bad = 0, []
    for _ in range(150):
        page.keyboard.press("Tab")
        ring = page.evaluate("""() => {
          const a = document.activeElement;
          if (!a || !a.closest('.jp-OutputArea-output canvas.vdlab-live-canvas, '
                               + '.jp-OutputArea-output')) return null;
          if (!a.closest('.jp-OutputArea-output').querySelector('canvas.vdlab-live-canvas'))
            return null;
          const s = getComputedStyle(a);
          return { what: a.getAttribute('aria-label') || a.textContent.trim().slice(0, 30)
                         || a.tagName, width: parseFloat(s.outlineWidth), style: s.outlineStyle,
                   color: s.outlineColor };
        }""")
        if ring is None:
            continue
        seen += 1
        if not (ring["width"] >= 3 and ring["style"] != "none"
                and _contrast(ring["color"], "rgb(255, 255, 255)") >= 3):
            bad.append(ring)
    expected = sum(len(explore.MODELS[n].sliders) for n in NAMES)  # at least the sliders
    assert seen >= expected, f"only {seen} Tab stops in the explorers"
    assert not bad, f"focus rings under 3 px or 3:1: {bad}"


# ----------------------------------------------------------------------------- errors
CARELESS = '''\
def careless_eom(t, z, g, L, b, m):
    if L > 3.2:
        raise ValueError("L too long for my code")
    return np.array([z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]])

vdlab.explore.pendulum(careless_eom)
'''


@pytest.mark.timeout(300)
def test_a_student_s_error_is_said_assertively_and_written_out(browser, tmp_path):
    notebook = bs.write_notebook(tmp_path / "careless.ipynb", [
        "%matplotlib inline\nimport numpy as np\nimport vdlab", CARELESS])
    with bs.Voila(notebook) as server, bs.page_recording_errors(browser) as page:
        page.goto(server.url, timeout=120_000)
        page.wait_for_function("() => { const c = document.querySelector("
                               "'canvas.vdlab-live-canvas'); return c && +c.dataset.frames > 0; }",
                               timeout=120_000)
        page.evaluate(_JS_RECORD)
        count = len(_said(page))
        handle = _handle(page, 0, "L")
        handle.focus()
        page.keyboard.press("PageUp")  # 3.00 -> 3.25 m
        said = _next_said(page, count, 0)
        assert said["role"] == "alert", said
        assert said["text"].startswith("Cannot show these values:") and \
            "L too long for my code" in said["text"], said
        assert said["text"] == _summary(page, 0)
        label = page.get_attribute("canvas.vdlab-live-canvas", "aria-label")
        assert "L too long for my code" in label, label
        assert page.text_content(".vdlab-live-status[role=status]") == ""
        if not acc.have_axe():
            acc.assert_clean(page, "a page whose explorer shows a student's error")
        count = len(_said(page))
        page.keyboard.press("PageDown")
        said = _next_said(page, count, 0)
        assert said["role"] == "status" and re.search(LESSON["pendulum"], said["text"]), said
        assert page.text_content(".vdlab-live-status[role=alert]") == ""
    assert not page.errors, page.errors
