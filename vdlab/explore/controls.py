"""The explorer's controls: its sliders and choices, the values they stand for, and what
Reset, Pin, Clear pins and autoscale do (vdlab.explore.engine lays the buttons out).

A slider shows display units (km/h, degrees, as its Parameter says); the model's solve
receives SI values (``values``). While a hand drags a slider, the page's latest value of it
(vdlab.explore.live) counts rather than the slider's own, which syncs only when let go.
"""

from __future__ import annotations

import math

import ipywidgets as widgets

from vdlab.explore import _canvas
from vdlab.explore.ahead import step_number
from vdlab.explore.drawing import GHOST
from vdlab.explore.spec import Choice, Model
from vdlab.parameters import Parameter

__all__ = ["Controls"]


def _decimals(step: float) -> int:
    return max(0, -math.floor(math.log10(step) + 1e-9))


def _round(value: float) -> float:
    return float(f"{value:.12g}")  # 30.000000000000004 degrees reads 30


def _label(p: Parameter) -> str:
    """'L (m)'; a pure number says so, 'B (-)', so every slider shows a unit."""
    return f"{p.name} (-)" if p.unit == "-" else p.label()


def _slider(p: Parameter, value: float) -> widgets.FloatSlider:
    low, high, step = (_round(p.to_display(v)) for v in p.slider)
    return widgets.FloatSlider(
        value=_round(p.to_display(value)), min=low, max=high, step=step,
        # the value syncs when the slider is let go; the drag itself reaches the kernel
        # through the live canvas (vdlab.explore._canvas), which is much cheaper
        description=_label(p), readout_format=f".{_decimals(step)}f", continuous_update=False,
        tooltip=p.meaning, style={"description_width": "110px"},
        layout=widgets.Layout(width="330px"))


def _choice(c: Choice, value: object) -> widgets.ToggleButtons:
    if value not in c.values:
        raise ValueError(f"{c.name} must be one of {list(c.values)}, got {c.name} = {value!r}")
    # the tooltip is the label's title (ipywidgets' "null" without one), and the reason
    # when the choice does not apply (_set_disabled): the page's radio group describes it
    return widgets.ToggleButtons(options=list(c.options), value=value, description=c.label,
                                 tooltip=c.label,
                                 style={"button_width": "90px", "description_width": "50px"})


class Controls:
    """The sliders and choices of an Explorer (vdlab.explore.engine), which keeps the state
    these methods use, and the actions of its buttons."""

    def _setup_controls(self, model: Model, values: dict) -> None:
        """The sliders and choices at their starting values (SI ``values``), and what Reset
        puts back."""
        self.sliders = {n: _slider(model.parameters[n], values[n]) for n in model.sliders}
        self.choices = {c.name: _choice(c, values[c.name]) for c in model.choices}
        self.defaults = {n: w.value for n, w in self.controls.items()}

    @property
    def controls(self) -> dict:
        return {**self.sliders, **self.choices}

    # -- events -----------------------------------------------------------
    def values(self) -> dict:
        """Every value the model's solve receives: SI, by name (a slider being dragged: the
        value the page sent last)."""
        return self._si(self._display())

    def _display(self) -> dict:
        """The sliders' values as shown (display units); a dragged one's as the page sent it."""
        return {name: self._page.get(name, s.value) for name, s in self.sliders.items()}

    def _si(self, display: dict) -> dict:
        v = dict(self.fixed)
        for name, value in display.items():  # (Parameter's own method, vdlab's code)
            v[name] = self.model.parameters[name].from_display(value)
        v.update({name: w.value for name, w in self.choices.items()})
        return v

    def _key(self, display: dict) -> str:
        """The page's name for a frame: each slider's step number, "L:12,b:3" (as the
        page's script writes it, rounding half up)."""
        return ",".join(f"{name}:{step_number(s, display[name])}"
                        for name, s in self.sliders.items())

    def _on_change(self, change=None) -> None:
        owner = None if change is None else change.get("owner")
        slider = next((n for n, s in self.sliders.items() if s is owner), None)
        if slider is not None:  # let go, a key, or Python: the slider's value is the newest
            self._page.pop(slider, None)
        elif owner is not None:  # a choice: frames sent ahead show the old one
            self.frames_ahead.new_gen()
        if self._holding:
            return
        if slider is not None and self._page_moving() and self._settle_later():
            return  # the page sent this move already (_on_live); checked when it rests
        self.update(moving=True)

    def _set_disabled(self, off: dict[str, str]) -> None:
        self._off = off
        for name, control in self.controls.items():
            control.disabled = name in off
            if name in self.sliders:
                control.tooltip = off.get(name, self.model.parameters[name].meaning)
            else:
                control.tooltip = off.get(name, control.description)

    # -- buttons ----------------------------------------------------------
    def reset(self) -> None:
        self._page = {}
        self._holding = True  # one solve for all the controls put back
        try:
            for name, value in self.defaults.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        for ax, xlim, ylim in self.initial_limits:
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
        self.update()

    def pin(self) -> None:
        # Ghosts are live artists the page draws under the curves: pinning draws no axes
        for artist in _canvas.live_artists(self.fig):
            if (hasattr(artist, "get_xydata") and len(artist.get_xdata()) > 1
                    and artist not in self.ghosts):
                (ghost,) = artist.axes.plot(*artist.get_data(), animated=True,
                                            zorder=artist.get_zorder() - 0.5, **GHOST)
                self.ghosts.append(ghost)
        self.frames_ahead.new_gen()  # frames sent ahead have no ghosts
        self.redraw()

    def clear(self) -> None:
        for ghost in self.ghosts:
            ghost.remove()
        self.ghosts = []
        self.frames_ahead.new_gen()
        self.redraw()

    def set_autoscale(self, on: bool) -> None:
        self.autoscale = bool(on)
        self.redraw()
