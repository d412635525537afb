"""Models of one's own (issue 31, item 4): whatever a Model's functions return, the student
reads a message that names the function, the key and what was expected, or sees the right
picture; never a raw traceback, never a silent empty panel.

A Model (vdlab.explore.spec) as CONTRIBUTING invites an instructor or a student to write:
a mass on a spring, x = 0.1 cos(wt) with w = sqrt(k/m), written here the way people get it
wrong. The issue's cases each have a test (ISSUE_CASES and the tests below them); OWN_CASES
are more of the same kind, each either a clear message (``words`` it must hold) or the right
picture (``picture`` checks the curves against the closed form above).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
import pytest
from matplotlib.figure import Figure

from vdlab.explore import Choice, Line, Model, Panel, explorer, parameter_study
from vdlab.explore.engine import ExplorerBox
from vdlab.parameters import Parameter, ParameterTable

TABLE = ParameterTable(
    "Mass on a spring",
    Parameter("k", 100.0, "N/m", "stiffness", minimum=0, strict=True,
              slider=(100.0, 1000.0, 100.0)),
    Parameter("m", 1.0, "kg", "mass", minimum=0, strict=True, slider=(0.5, 5.0, 0.5)),
    Parameter("t_end", 5.0, "s", "length of the run", minimum=0, strict=True),
)
N = 200  # points a solve returns


def times(v: dict) -> np.ndarray:
    return np.linspace(0.0, v["t_end"], N)


def closed_form(t: np.ndarray, k: float = 100.0, m: float = 1.0) -> np.ndarray:
    """The spring's x(t) from x(0) = 0.1 m at rest: the reference of every picture."""
    return 0.1 * np.cos(math.sqrt(k / m) * np.asarray(t, dtype=float))


def spring(v: dict) -> dict:
    t = times(v)
    return {"t": t, "x": closed_form(t, v["k"], v["m"])}


def x_panel(**changes) -> Panel:
    return Panel("x (m)", changes.pop("lines", (Line("x"),)), **{"ylim": (-0.1, 0.1), **changes})


@dataclass(frozen=True)
class Later:
    """A field made when the case runs (a Panel that is itself the mistake)."""

    make: Callable[[], object]


def model(solve: Callable = spring, **changes) -> Model:
    fields = {"name": "spring", "title": "Mass on a spring", "parameters": TABLE,
              "sliders": ("k", "m"), "solve": solve, "panels": (x_panel(),), "study": ("x",)}
    changes = {k: v.make() if isinstance(v, Later) else v for k, v in changes.items()}
    return Model(**{**fields, **changes})


def returning(make: Callable[[np.ndarray, np.ndarray], object]) -> Callable[[dict], object]:
    """A solve that returns ``make(t, x)``, named after what it returns (for the words)."""
    def spring_solve(v: dict) -> object:
        t = times(v)
        return make(t, closed_form(t, v["k"], v["m"]))
    return spring_solve


def shown(made: object) -> tuple[str | None, object]:
    """(the message the student reads, if any; what was made): an explorer's figure message
    or the error the call raised."""
    if isinstance(made, ExplorerBox):
        return made.explorer.error, made
    return None, made


def outcome(act: Callable[[], object]) -> tuple[str | None, object]:
    try:
        made = act()
    except Exception as error:  # what the student would read under the cell
        return f"{type(error).__name__}: {error}", error
    return shown(made)


def curve(box: ExplorerBox, key: str = "x") -> tuple[np.ndarray, np.ndarray]:
    x, y = box.explorer.artists[key].get_data()
    return np.asarray(x, dtype=float), np.asarray(y, dtype=float)


def draws_the_spring(made: object, k: float = 100.0, atol: float = 1e-7) -> None:
    assert isinstance(made, ExplorerBox) and made.explorer.error is None, shown(made)[0]
    t, x = curve(made)
    assert t.shape == (N,) and x.shape == (N,)
    np.testing.assert_allclose(x, closed_form(t, k), rtol=1e-6, atol=atol)
    np.testing.assert_allclose(t, np.linspace(0, 5, N), rtol=1e-6)


def studies_the_spring(made: object, ks: tuple = (100.0, 400.0)) -> None:
    assert isinstance(made, Figure)
    lines = made.axes[0].lines
    assert len(lines) == len(ks)
    for line, k in zip(lines, ks, strict=True):
        t, x = (np.asarray(a, dtype=float) for a in line.get_data())
        np.testing.assert_allclose(x, closed_form(t, k), rtol=1e-6, atol=1e-7)
        assert f"k = {k:g}" in line.get_label()


@dataclass(frozen=True)
class Case:
    id: str
    act: Callable[[], object]          # builds an explorer or a study, as a cell would
    words: tuple[str, ...] = ()        # a clear message holds each of these
    picture: Callable[[object], None] | None = None  # or: the right picture


def explore(*args, **kwargs) -> Callable[[], ExplorerBox]:
    return lambda: explorer(model(*args, **kwargs))


def study(*args, k=(100.0, 400.0), **kwargs) -> Callable[[], Figure]:
    return lambda: parameter_study(model(*args, **kwargs), k=list(k))


def at_k(k: float, *args, **kwargs) -> Callable[[], ExplorerBox]:
    """An explorer moved to the slider value k."""
    def act() -> ExplorerBox:
        box = explorer(model(*args, **kwargs))
        box.explorer.sliders["k"].value = k
        return box
    return act


# ------------------------------------------------------------------ the students' functions
def solve_list(v):
    t = times(v)
    return [t, closed_form(t)]


def solve_forgets_return(v):
    t = times(v)
    {"t": t, "x": closed_form(t)}  # noqa: B018  (the missing return is the point)


def solve_with_a_message(v):
    if v["k"] > 300:
        raise ValueError("too stiff for this model")
    return spring(v)


def solve_typo(v):
    t = times(v)
    return {"t": t, "x": 0.1 * np.cos(np.sqrt(v["k"] / v["mass"]) * t)}


def solve_zero(v):
    t = times(v)
    w = 1.0 / (v["k"] - 200.0)
    return {"t": t, "x": 0.1 * np.cos(w * t)}


def solve_km(k, m):
    return spring({"k": k, "m": m, "t_end": 5.0})


def solve_nothing():
    return spring({"k": 100.0, "m": 1.0, "t_end": 5.0})


def summary_v(v):
    return f"k = {v['k']}"


def summary_forgets_return(v, r):
    f"ω = {np.sqrt(v['k'] / v['m']):.2f} rad/s"  # noqa: B021


def disabled_vr(v, r):
    return {}


def students_off(v):
    return {"mass": "fixed for this exercise"}


def off_t_end(v):
    return {"t_end": "fixed"}


def off_list(v):
    return ["m"]


def off_true(v):
    return {"m": True}


def dot_panel(make_update):
    """A custom panel whose update ``make_update(ax, dot)`` gives (the student's part)."""
    def students_panel(ax):
        (dot,) = ax.plot([], [], "o", animated=True)
        ax.set_xlim(-0.2, 0.2)
        ax.set_ylim(-1, 1)
        return make_update(ax, dot)
    return students_panel


def update_generator(ax, dot):
    def students_update(r, autoscale):
        dot.set_data([r["x"][-1]], [0.0])
        yield dot
    return students_update


def update_async(ax, dot):
    async def students_update(r, autoscale):
        dot.set_data([r["x"][-1]], [0.0])
    return students_update


def update_plots(ax, dot):
    def students_update(r, autoscale):
        ax.plot([r["x"][-1]], [0.0], "o")
    return students_update


def update_texts(ax, dot):
    def students_update(r, autoscale):
        ax.text(0, 0.5, f"x_end = {r['x'][-1]:.3f} m")
    return students_update


def update_clears(ax, dot):
    def students_update(r, autoscale):
        ax.clear()
        ax.plot([r["x"][-1]], [0.0], "o", animated=True)
    return students_update


def update_returns_artists(ax, dot):
    def students_update(r, autoscale):
        dot.set_data([r["x"][-1]], [0.0])
        return (dot,)  # matplotlib's FuncAnimation habit: harmless here
    return students_update


def update_one_argument(ax, dot):
    def students_update(r):
        dot.set_data([r["x"][-1]], [0.0])
    return students_update


def still_line_panel(ax):
    (dot,) = ax.plot([], [], "o")  # no animated=True: the page never redraws it

    def students_update(r, autoscale):
        dot.set_data([r["x"][-1]], [0.0])
    return students_update


def scatter_panel(ax):
    dots = ax.scatter([0.0], [0.0], animated=True)

    def students_update(r, autoscale):
        dots.set_offsets([[r["x"][-1], 0.0]])
    return students_update


def panel_without_update(ax):
    ax.plot([], [], "o", animated=True)


def panel_generator(ax):
    (dot,) = ax.plot([], [], "o", animated=True)
    yield dot


def panel_no_ax():
    return lambda r, a: None


def dot_at_end(made: object) -> None:
    """The right picture of a custom panel: its dot at the spring's last x."""
    assert isinstance(made, ExplorerBox) and made.explorer.error is None, shown(made)[0]
    ax = made.explorer.fig.axes[1]
    (dot,) = [line for line in ax.lines if line.get_marker() == "o"]
    np.testing.assert_allclose(dot.get_xdata(), [closed_form(5.0)])


def custom(make_update) -> tuple[Panel, ...]:
    return (x_panel(), Panel("end", custom=dot_panel(make_update)))


# ------------------------------------------------------------------ the issue's cases
def _t(t, x):
    return t


ISSUE_CASES = [
    Case("solve returns a list", explore(solve_list), ("solve_list", "dict", "a list")),
    Case("no 't'", explore(returning(lambda t, x: {"time": t, "x": x})),
         ("spring_solve", "'t'", "'time'")),
    Case("x shorter than t", explore(returning(lambda t, x: {"t": t, "x": x[:-1]})),
         ("spring_solve", "'x'", "199", "200")),
    Case("2-D x", explore(returning(lambda t, x: {"t": t, "x": np.column_stack([x, -x])})),
         ("spring_solve", "'x'", "(200, 2)")),
    Case("numbers instead of arrays", explore(returning(lambda t, x: {"t": 5.0, "x": 0.1})),
         ("spring_solve", "'x'", "one number", "0.1")),
    Case("a Model with no panels", explore(panels=()), ("spring", "panels", "Panel(")),
    Case("a Line whose x key is missing", explore(panels=(x_panel(lines=(Line("x", "time"),)),)),
         ("spring", "'time'", "Line('x'", "['t', 'x']")),
    Case("solve=None", explore(None), ("spring", "solve", "None", "function")),
    Case("a solve that returns nothing", explore(solve_forgets_return),
         ("solve_forgets_return", "None", "return")),
    Case("a key no panel draws", explore(returning(lambda t, x: {"t": t, "pos": x})),
         ("spring_solve", "'x'", "'pos'")),
    Case("all NaN", explore(returning(lambda t, x: {"t": t, "x": np.full_like(t, np.nan)})),
         ("spring_solve", "'x'", "NaN")),
    Case("inf", explore(returning(lambda t, x: {"t": t, "x": np.full_like(t, np.inf)})),
         ("spring_solve", "'x'", "inf")),
    Case("complex", explore(returning(lambda t, x: {"t": t, "x": x * (1 + 1j)})),
         ("spring_solve", "'x'", "complex", ".real")),
    Case("text", explore(returning(lambda t, x: {"t": t, "x": x.astype(str)})),
         ("spring_solve", "'x'", "numbers")),
    Case("study: KeyError 'x'", study(returning(lambda t, x: {"t": t, "pos": x})),
         ("k = 100", "spring_solve", "'x'", "'pos'")),
    Case("study: x and y lengths", study(returning(lambda t, x: {"t": t[1:], "x": x})),
         ("k = 100", "spring_solve", "'x'", "199", "200")),
    Case("study: a solve returning None", study(solve_forgets_return),
         ("k = 100", "solve_forgets_return", "None")),
    Case("study: study=()", study(study=()), ("spring", "study", "parameter_study")),
    Case("study: the solve's ValueError", study(solve_with_a_message),
         ("k = 400", "solve_with_a_message", "ValueError", "too stiff for this model",
          'raise ValueError("too stiff')),
    Case("disabled names no control", explore(disabled=students_off),
         ("students_off", "'mass'", "['k', 'm']")),
    Case("custom update is a generator", explore(panels=custom(update_generator)),
         ("students_update", "generator", "yield")),
    Case("custom update adds a line each frame", explore(panels=custom(update_plots)),
         ("students_update", "added", "animated=True", "set_data")),
]


# ------------------------------------------------------------------ cases of our own
def _t_col(t, x):
    return {"t": t[:, None], "x": x[None, :]}


OWN_CASES = [
    # declaring the model
    Case("panels a lone Panel", explore(panels=x_panel()), picture=draws_the_spring),
    Case("panels a list", explore(panels=[x_panel()]), picture=draws_the_spring),
    Case("lines a lone Line", explore(panels=(x_panel(lines=Line("x")),)),
         picture=draws_the_spring),
    Case("lines a list", explore(panels=(x_panel(lines=[Line("x")]),)), picture=draws_the_spring),
    Case("lines as key strings", explore(panels=Later(lambda: (x_panel(lines=("x",)),))),
         ("Panel('x (m)')", "Line('x')", "'x'")),
    Case("Line of an array", lambda: Line(np.zeros(3)), ("Line", "result key", "str")),
    Case("Line style misspelt", lambda: Line("x", style={"colour": "C3"}),
         ("Line('x')", "style", "colour")),
    Case("Line style a format string", lambda: Line("x", style="r--"),
         ("Line('x')", "style", "'r--'", "dict")),
    Case("study a str", study(study="x"), picture=studies_the_spring),
    Case("study key not drawn", explore(study=("v",)), ("spring", "study", "'v'")),
    Case("sliders a str", explore(sliders="k"), picture=draws_the_spring),
    Case("slider not in the table", explore(sliders=("k", "c")),
         ("spring", "sliders", "'c'", "['k', 'm', 't_end']")),
    Case("slider without a range", explore(sliders=("t_end",)), ("t_end", "slider range")),
    Case("parameters a dict", explore(parameters={"k": 100.0}),
         ("spring", "parameters", "ParameterTable", "{'k': 100.0}")),
    Case("summary a str", explore(summary="ω = 10 rad/s"),
         ("spring", "summary", "function", "'ω = 10 rad/s'")),
    Case("disabled a dict", explore(disabled={"m": "fixed"}),
         ("spring", "disabled", "function", "{'m': 'fixed'}")),
    Case("custom not a function",
         explore(panels=Later(lambda: (x_panel(), Panel("path", custom="path")))),
         ("Panel('path')", "custom", "function", "'path'")),
    Case("ylim reversed", explore(panels=Later(lambda: (x_panel(ylim=(1, -1)),))),
         ("Panel('x (m)')", "ylim", "(1, -1)")),
    Case("ylim a number", explore(panels=Later(lambda: (x_panel(ylim=0.1),))),
         ("Panel('x (m)')", "ylim", "0.1")),
    Case("legend not a place", explore(panels=Later(lambda: (x_panel(legend="top"),))),
         ("Panel('x (m)')", "legend", "'top'", "upper right")),
    Case("width zero", explore(panels=Later(lambda: (x_panel(width=0),))),
         ("Panel('x (m)')", "width", "0")),
    Case("height negative", explore(height=-3), ("spring", "height", "-3")),
    Case("choices as pairs", explore(choices=(("one", 1), ("two", 2))),
         ("spring", "choices", "Choice(")),
    Case("solve of k and m", explore(solve_km), ("solve_km", "values", "one argument")),
    Case("solve of nothing", explore(solve_nothing), ("solve_nothing", "values", "one argument")),
    Case("summary of values only", explore(summary=summary_v), ("summary_v", "(values, result)")),
    Case("disabled of two arguments", explore(disabled=disabled_vr), ("disabled_vr", "(values)")),
    Case("custom panel of no ax",
         explore(panels=Later(lambda: (x_panel(), Panel("end", custom=panel_no_ax)))),
         ("panel_no_ax", "(ax)")),
    Case("custom update of one argument", explore(panels=custom(update_one_argument)),
         ("students_update", "(result, autoscale)")),
    # what the solve returns
    Case("a tuple (t, x)", explore(returning(lambda t, x: (t, x))),
         ("spring_solve", "a tuple", "dict")),
    Case("an array", explore(returning(lambda t, x: np.vstack([t, x]))),
         ("spring_solve", "array", "dict")),
    Case("a str", explore(returning(lambda t, x: "x = 0.1 cos(10 t)")), ("spring_solve", "str")),
    Case("lists", explore(returning(lambda t, x: {"t": list(t), "x": list(x)})),
         picture=draws_the_spring),
    Case("x a column", explore(returning(lambda t, x: {"t": t, "x": x[:, None]})),
         picture=draws_the_spring),
    Case("x a row", explore(returning(lambda t, x: {"t": t, "x": x[None, :]})),
         picture=draws_the_spring),
    Case("t a column, x a row", explore(returning(_t_col)), picture=draws_the_spring),
    Case("t 2-D", explore(returning(lambda t, x: {"t": np.column_stack([t, t]), "x": x})),
         ("spring_solve", "'t'", "(200, 2)")),
    Case("x longer than t", explore(returning(lambda t, x: {"t": t, "x": np.append(x, 0.0)})),
         ("spring_solve", "'x'", "201", "200")),
    Case("empty arrays", explore(returning(lambda t, x: {"t": t[:0], "x": x[:0]})),
         ("spring_solve", "'x'", "no values")),
    Case("True/False", explore(returning(lambda t, x: {"t": t, "x": x > 0})),
         ("spring_solve", "'x'", "True/False")),
    Case("ints", explore(returning(lambda t, x: {"t": t, "x": np.arange(N)})),
         picture=lambda made: np.testing.assert_array_equal(curve(made)[1], np.arange(N))),
    Case("a None among the numbers", explore(returning(lambda t, x: {"t": t, "x": [None, *x[1:]]})),
         ("spring_solve", "'x'", "numbers", "None")),
    Case("a generator", explore(returning(lambda t, x: {"t": t, "x": (v for v in x)})),
         ("spring_solve", "'x'", "numbers", "generator")),
    Case("NaN in part", explore(returning(lambda t, x: {"t": t, "x": np.where(t < 1, np.nan, x)})),
         picture=lambda made: np.testing.assert_array_equal(
             np.isnan(curve(made)[1]), curve(made)[0] < 1)),
    Case("inf in part", explore(returning(lambda t, x: {"t": t, "x": np.where(t > 4, np.inf, x)})),
         ("spring_solve", "'x'", "inf", "t = 4.0")),
    Case("float32", explore(returning(lambda t, x: {"t": t.astype(np.float32),
                                                    "x": x.astype(np.float32)})),
         picture=lambda made: draws_the_spring(made, atol=1e-6)),  # float32's own rounding
    Case("keys that are not names", explore(returning(lambda t, x: {0: t, 1: x})),
         ("spring_solve", "'x'", "[0, 1]")),
    Case("None for a curve not drawn now", explore(returning(lambda t, x: {"t": t, "x": None})),
         picture=lambda made: (shown(made)[0] is None or pytest.fail(shown(made)[0]))
         and curve(made)[1].size == 0),
    Case("extra keys", explore(returning(lambda t, x: {"t": t, "x": x, "v": -x, "note": "ok"})),
         picture=draws_the_spring),
    Case("t a range", explore(returning(lambda t, x: {"t": range(N), "x": x})),
         picture=lambda made: np.testing.assert_array_equal(curve(made)[0], np.arange(N))),
    Case("a mapping proxy", explore(returning(lambda t, x: MappingProxyType({"t": t, "x": x}))),
         picture=draws_the_spring),
    Case("t None", explore(returning(lambda t, x: {"t": None, "x": x})),
         ("spring_solve", "'t'", "None")),
    Case("the second line all NaN",
         explore(returning(lambda t, x: {"t": t, "x": x, "v": np.full_like(t, np.nan)}),
                 panels=(x_panel(lines=(Line("x"), Line("v"))),)),
         ("spring_solve", "'v'", "NaN")),
    Case("a twin's key missing", explore(panels=(x_panel(twin=Panel("v (m/s)", (Line("v"),))),)),
         ("spring", "'v'", "Panel('v (m/s)')")),
    Case("another x key", explore(returning(lambda t, x: {"s": t, "x": x}),
                                  panels=(x_panel(lines=(Line("x", x="s"),)),)),
         picture=draws_the_spring),
    Case("no sliders", explore(sliders=()), picture=draws_the_spring),
    # errors of the solve
    Case("a KeyError in the solve", explore(solve_typo),
         ("solve_typo", "KeyError", "'mass'", "['k', 'm', 't_end']")),
    Case("a ZeroDivisionError at k = 200", at_k(200.0, solve_zero),
         ("solve_zero", "ZeroDivisionError", "in the line", "w = 1.0 / (v[\"k\"] - 200.0)")),
    # summary, disabled
    Case("summary returns nothing", explore(summary=summary_forgets_return),
         ("summary_forgets_return", "None", "return")),
    Case("disabled returns a list", explore(disabled=off_list),
         ("off_list", "must return a dict", "['m']")),
    Case("disabled's reason True", explore(disabled=off_true), ("off_true", "True", "str")),
    Case("disabled names a parameter without slider", explore(disabled=off_t_end),
         ("off_t_end", "'t_end'", "['k', 'm']")),
    # custom panels
    Case("custom panel returns no update",
         explore(panels=(x_panel(), Panel("end", custom=panel_without_update))),
         ("panel_without_update", "must return its update", "None")),
    Case("custom panel is a generator",
         explore(panels=(x_panel(), Panel("end", custom=panel_generator))),
         ("panel_generator", "generator", "yield")),
    Case("custom update returns its artists", explore(panels=custom(update_returns_artists)),
         picture=dot_at_end),
    Case("custom update clears the axes", explore(panels=custom(update_clears)),
         ("students_update", "ax.clear()")),
    Case("custom update adds a text", explore(panels=custom(update_texts)),
         ("students_update", "added", "set_text")),
    Case("custom line without animated=True",
         explore(panels=(x_panel(), Panel("end", custom=still_line_panel))),
         ("students_update", "animated=True")),
    Case("custom animated scatter", explore(panels=(x_panel(), Panel("end", custom=scatter_panel))),
         ("scatter_panel", "animated", "ax.plot")),
    Case("custom update async", explore(panels=custom(update_async)),
         ("students_update", "async")),
    # parameter_study with one's own model
    Case("study of lists", study(returning(lambda t, x: {"t": list(t), "x": list(x)})),
         picture=studies_the_spring),
    Case("study of complex", study(returning(lambda t, x: {"t": t, "x": x + 0j})),
         ("k = 100", "spring_solve", "'x'", "complex")),
    Case("study of a KeyError", study(solve_typo), ("k = 100", "solve_typo", "KeyError", "'mass'")),
    Case("study of a 2-D x", study(returning(lambda t, x: {"t": t, "x": np.column_stack([x, x])})),
         ("k = 100", "spring_solve", "'x'", "(200, 2)")),
    Case("study of NaN in part",
         study(returning(lambda t, x: {"t": t, "x": np.where(t < 1, np.nan, x)})),
         picture=lambda fig: np.testing.assert_array_equal(
             np.isnan(fig.axes[0].lines[0].get_ydata()), fig.axes[0].lines[0].get_xdata() < 1)),
    Case("study of the solve function", lambda: parameter_study(spring, k=[100, 400]),
         ("model must be one of", "vdlab.explore.Model", "spring")),
    Case("explorer started outside the slider", lambda: explorer(model(), k=5000.0),
         ("k = 5000", "slider range")),
    Case("explorer of an unknown parameter", lambda: explorer(model(), mass=2.0),
         ("spring", "'mass'")),
    Case("a Choice with its default not an option",
         lambda: Choice("road", "road", (("sine", "sine"), ("step", "step")), "bumpy"),
         ("road", "'bumpy'")),
]

CASES = ISSUE_CASES + OWN_CASES


@pytest.mark.timeout(120)
@pytest.mark.parametrize("case", CASES, ids=[case.id for case in CASES])
def test_each_case_gets_a_clear_message_or_the_right_picture(case):
    message, made = outcome(case.act)
    try:
        if case.picture is not None:
            assert message is None, message
            case.picture(made)
        else:
            assert message is not None, "no message"
            missing = [word for word in case.words if word not in message]
            assert not missing, f"{missing} not in: {message}"
            if isinstance(made, ExplorerBox):  # no curves of a half-drawn result under it
                assert made.explorer.result is None
                assert all(line.get_xydata().size == 0 for line in made.explorer.artists.values())
    finally:
        if isinstance(made, ExplorerBox):
            made.close()


# ------------------------------------------------------------------ behaviours in detail
@pytest.mark.timeout(60)
def test_a_disabled_that_writes_into_its_values_changes_nothing_the_solve_gets():
    """The issue's case: disabled() set k = 10 in its values, and the curve was for k = 10
    while the slider showed 100."""
    seen = []

    def students_off(v):
        v["k"] = 10.0
        return {}

    def students_solve(v):
        seen.append(v["k"])
        return spring(v)

    box = explorer(model(students_solve, disabled=students_off))
    try:
        box.explorer.sliders["k"].value = 300.0
        assert seen == [100.0, 300.0]
        draws_the_spring(box, k=300.0)
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_a_solve_that_writes_into_its_values_leaves_the_summary_the_sliders_values():
    def students_solve(v):
        result = spring(v)
        v["k"] = 1.0
        return result

    box = explorer(model(students_solve, summary=lambda v, r: f"k = {v['k']:g} N/m"))
    try:
        assert box.explorer.summary == "k = 100 N/m"
        box.explorer.sliders["k"].value = 200.0
        assert box.explorer.summary == "k = 200 N/m"
        draws_the_spring(box, k=200.0)
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_a_summary_that_writes_into_the_result_does_not_change_the_curve():
    def students_summary(v, r):
        r["x"] = r["x"] * 0
        return "ok"

    box = explorer(model(summary=students_summary))
    try:
        draws_the_spring(box)
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_a_custom_panel_adding_a_line_every_frame_keeps_none_and_says_so():
    """The issue's case: 22 lines after 21 frames, and none shown."""
    box = explorer(model(panels=custom(update_plots)))
    try:
        ax = box.explorer.fig.axes[1]
        lines = len(ax.lines)
        for k in range(200, 1001, 40):  # 21 frames
            box.explorer.sliders["k"].value = float(k)
            assert "students_update" in box.explorer.error and "added" in box.explorer.error
        assert len(ax.lines) == lines
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_a_right_custom_panel_draws_every_frame_with_no_message():
    def moving_dot(ax, dot):
        def students_update(r, autoscale):
            dot.set_data([r["x"][-1]], [0.0])
        return students_update

    box = explorer(model(panels=custom(moving_dot)))
    try:
        for k in (100.0, 400.0, 900.0):
            box.explorer.sliders["k"].value = k
            assert box.explorer.error is None
            (dot,) = [a for a in box.explorer.fig.axes[1].lines if a.get_marker() == "o"]
            np.testing.assert_allclose(dot.get_xdata(), [closed_form(5.0, k)])
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_after_a_bad_value_the_next_good_one_is_drawn():
    box = explorer(model(solve_zero))
    try:
        box.explorer.sliders["k"].value = 200.0
        assert "ZeroDivisionError" in box.explorer.error
        box.explorer.sliders["k"].value = 300.0
        assert box.explorer.error is None
        t, x = curve(box)
        np.testing.assert_allclose(x, 0.1 * np.cos(t / 100.0), rtol=1e-12, atol=1e-12)
    finally:
        box.close()


@pytest.mark.timeout(60)
def test_the_course_models_still_study_and_explore():
    """The checks hold every course model's own results (vdlab.explore.MODELS)."""
    from vdlab import explore

    for name, m in explore.MODELS.items():
        first = m.sliders[0]
        p = m.parameters[first]
        fig = parameter_study(name, t_end=1.0, **{first: [p.slider[0], p.slider[1]]})
        assert len(fig.axes[0].lines) == 2
        box = explorer(m)
        try:
            assert box.explorer.error is None, (name, box.explorer.error)
        finally:
            box.close()


# explorer()'s own argument checks are vdlab/explore/engine.py's, another helper's file: the
# change these ask for is in the closing note of issue 31.4's work; strict, so they fail
# (XPASS) once it is made, and the marks come off.


@pytest.mark.timeout(60)
def test_explorer_of_a_course_model_s_name_is_its_explorer():
    """parameter_study takes "pendulum"; explorer("pendulum") gave an AttributeError."""
    from vdlab import explore

    message, made = outcome(lambda: explorer("pendulum"))
    try:
        assert message is None, message
        assert made.explorer.model is explore.MODELS["pendulum"]
    finally:
        if isinstance(made, ExplorerBox):
            made.close()


@pytest.mark.timeout(60)
@pytest.mark.parametrize("given", [spring, None, "no_such_model"],
                         ids=["a function", "None", "an unknown name"])
def test_explorer_of_no_model_names_what_it_takes(given):
    message, _made = outcome(lambda: explorer(given))
    assert message is not None and "Model" in message and repr(given)[:20] in message


@pytest.mark.timeout(60)
def test_the_tyre_explorer_started_in_percent_with_an_eom_that_cannot_says_so():
    """Issue 31: a student EOM without slip=, started with slip="percent", computed with the
    ratio while the toggle showed "percent"."""
    from vdlab.explore import tyre

    def tyre_forces_eom(t, z, m, J, R, B, C, D, T):
        return np.zeros(3)

    with pytest.raises(ValueError, match=r"slip='percent' needs a tyre_forces_eom with a slip="):
        tyre(tyre_forces_eom, slip="percent")
    tyre(tyre_forces_eom, slip="ratio")  # the handout's: fine
