"""Figures everyone can read: a text alternative for every figure, and colours that
do not rely on telling red from green.

* ``alt_text(fig)``: what a figure shows, in words: its title, each panel's axes and
  their ranges, each curve's label with its first, last, smallest and largest value.
  ``describe(fig, "...")`` adds the lesson's own sentence in front of it.
* ``key_values(fig)``: the same as rows of a table (the explorers' "describe" view).
* In IPython (a notebook, Voila), ``import vdlab`` registers a display formatter for
  matplotlib figures: every figure shown, also by ``%matplotlib inline`` at the end of
  a cell, is then an ``<img>`` with that ``alt`` text (text/html), besides the PNG that
  matplotlib's inline backend sends. The HTML is what carries the words:
  JupyterLab 4's image renderer reads only width and height from an output's metadata,
  and nbconvert's lab template writes no ``alt`` from it either (nbconvert then puts
  "No description has been provided for this image" on every image).
* ``STYLE``: the Okabe-Ito colour-blind-safe palette, each colour paired with a line
  style, so two curves also differ by their dashes ("C0", "C1", ... follow it too).
"""

from __future__ import annotations

import base64
import html
import math
import sys
import weakref

__all__ = ["STYLE", "alt_text", "apply_style", "describe", "key_values", "register"]

# Okabe & Ito (2008), "Color Universal Design": distinguishable with every common
# colour-vision deficiency; black first would be too heavy, so blue leads.
OKABE_ITO = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000",
             "#F0E442"]
# The second cue: a line style per colour (the live canvas draws these four).
LINE_STYLES = ["-", "--", ":", "-."] * 2


def _cycler():
    from cycler import cycler

    return cycler(color=OKABE_ITO) + cycler(linestyle=LINE_STYLES)


STYLE = {"axes.prop_cycle": None}  # filled on first use (cycler is imported then)


def apply_style() -> None:
    """Use vdlab's palette and line styles for every figure drawn from now on."""
    import matplotlib as mpl

    STYLE["axes.prop_cycle"] = _cycler()
    mpl.rcParams.update(STYLE)


# ------------------------------------------------------------------------------ words
_LESSONS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def describe(fig, text: str):
    """Give ``fig`` the lesson's own description; alt_text puts it first. Returns fig."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"text must be a sentence describing the figure, got {text!r}")
    _LESSONS[fig] = text.strip()
    return fig


def _number(v: float) -> str:
    if not math.isfinite(v):
        return str(v)
    return f"{v:.3g}".replace("e+0", "e").replace("e-0", "e-")


def _plain(text: str) -> str:
    """A label as words: matplotlib's mathtext without its dollars and backslashes."""
    for old, new in (("$", ""), ("\\dot", "dot "), ("\\,", " "), ("\\ ", " "), ("\\", ""),
                     ("{", ""), ("}", "")):
        text = text.replace(old, new)
    return " ".join(text.split())


def _curves(ax) -> list:
    import numpy as np

    found = []
    for line in ax.get_lines():
        x = np.asarray(line.get_xdata(), dtype=float)
        y = np.asarray(line.get_ydata(), dtype=float)
        keep = np.isfinite(x) & np.isfinite(y)
        if not line.get_visible() or keep.sum() < 2:
            continue  # markers of a single point, empty live lines
        found.append((line, x[keep], y[keep]))
    return found


def key_values(fig) -> list[dict]:
    """Each curve of each panel: its panel, name, axes and first/last/min/max values."""
    rows = []
    for i, ax in enumerate(fig.axes, start=1):
        if not ax.axison:
            continue  # a drawing's lines are its shapes, not curves
        panel = _plain(ax.get_title()) or _plain(ax.get_ylabel()) or f"panel {i}"
        for j, (line, x, y) in enumerate(_curves(ax), start=1):
            label = line.get_label()
            name = _plain(label) if label and not label.startswith("_") else f"curve {j}"
            rows.append({"panel": panel, "curve": name, "x": _plain(ax.get_xlabel()) or "x",
                         "y": _plain(ax.get_ylabel()) or "y",
                         "from": _number(x[0]), "to": _number(x[-1]),
                         "start": _number(y[0]), "end": _number(y[-1]),
                         "min": _number(y.min()), "max": _number(y.max())})
    return rows


def alt_text(fig) -> str:
    """The figure in words (see the module's docstring)."""
    parts = []
    if fig in _LESSONS:
        parts.append(_LESSONS[fig])
    title = fig.get_suptitle()
    if title:
        parts.append(_plain(title) + ".")
    axes = [ax for ax in fig.axes if ax.get_visible()]
    rows = key_values(fig)
    for i, ax in enumerate(axes, start=1):
        head = _plain(ax.get_title())
        xlabel, ylabel = _plain(ax.get_xlabel()), _plain(ax.get_ylabel())
        if not ax.axison:  # a drawing without axes (vdlab.plots): its title and texts
            if head:
                parts.append(f"Drawing: {head}.")
            continue
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        words = f"Panel {i}" + (f", {head}" if head else "") + ": "
        words += f"{ylabel or 'y'} from {_number(y0)} to {_number(y1)} against " \
                 f"{xlabel or 'x'} from {_number(x0)} to {_number(x1)}."
        parts.append(words)
    panels = {}
    for row in rows:
        panels.setdefault(row["panel"], []).append(
            f"{row['curve']}: starts at {row['start']}, ends at {row['end']}, "
            f"min {row['min']}, max {row['max']}")
    for panel, curves in panels.items():
        parts.append(f"In {panel}: " + "; ".join(curves) + ".")
    texts = [_plain(t.get_text()) for ax in axes if not ax.axison for t in ax.texts
             if t.get_text().strip()]
    if texts:
        parts.append("Labels: " + ", ".join(texts) + ".")
    return " ".join(parts) or "A figure with no axes or labels."


# ------------------------------------------------------------------------------ IPython
# The PNG drawn for a figure's <img>, kept for IPython's image/png formatter, which asks
# for the same figure right after (one display, one drawing): (weakref to fig, data).
_DRAWN: list = [None, None]


def _figure_html(fig) -> str | None:
    """The figure as an <img> with its alt text: what JupyterLab, Voila and nbconvert show."""
    from IPython import get_ipython

    shell = get_ipython()
    png_formatter = shell.display_formatter.formatters["image/png"] if shell else None
    try:  # matplotlib's inline backend's printer, with its settings (dpi, bbox)
        printer = png_formatter.lookup(fig)
    except (AttributeError, KeyError):
        printer = None
    if printer is None:
        from IPython.core.pylabtools import print_figure

        data = print_figure(fig, "png", bbox_inches="tight")
    else:
        if not getattr(printer, "vdlab_reuses", False):
            png_formatter.for_type(type(fig), _reusing(printer))
        printer = getattr(printer, "vdlab_printer", printer)
        data = printer(fig)
        _DRAWN[:] = [weakref.ref(fig), data]
    if not data:  # an empty figure: nothing to show, as matplotlib's inline backend does
        return None
    if isinstance(data, bytes):
        data = base64.b64encode(data).decode("ascii")
    return (f'<img src="data:image/png;base64,{data}" alt="{html.escape(alt_text(fig))}" '
            'style="max-width:100%">')


def _reusing(printer):
    """IPython's image/png printer, given the PNG the <img> was just drawn with."""
    def png(fig):
        ref, data = _DRAWN
        _DRAWN[:] = [None, None]
        return data if ref is not None and ref() is fig else printer(fig)
    png.vdlab_reuses, png.vdlab_printer = True, printer
    return png


def _forget_drawn(*_info) -> None:
    _DRAWN[:] = [None, None]


def register(shell=None) -> bool:
    """Show every matplotlib figure in ``shell`` (IPython's, by default) with its alt text,
    and use vdlab's palette. False outside IPython."""
    if shell is None:
        from IPython import get_ipython

        shell = get_ipython()
    if shell is None:
        return False
    # Registered for FigureBase, not Figure: `%matplotlib inline` removes every
    # formatter's entry for Figure when it starts, this one stays (and Figure inherits it).
    formatter = shell.display_formatter.formatters["text/html"]
    formatter.for_type_by_name("matplotlib.figure", "FigureBase", _figure_html)
    shell.events.register("post_run_cell", _forget_drawn)  # no PNG kept past its cell
    if "matplotlib" in sys.modules:
        apply_style()
    else:  # import vdlab stays light: the palette comes with matplotlib, at the next cell
        shell.events.register("pre_run_cell", _style_when_plotting)
    return True


def _style_when_plotting(*_info) -> None:
    if "matplotlib" in sys.modules:
        apply_style()
        from IPython import get_ipython

        get_ipython().events.unregister("pre_run_cell", _style_when_plotting)
