"""Small helpers that put numbers and names into words for the checkers' messages."""

from __future__ import annotations

import math

import numpy as np

from vdlab.exercises._spec import Exercise

_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def and_(items: list[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def number(value) -> str:
    return f"{float(value):.4g}"


def _power(name: str, exponent: float) -> str:
    if exponent == 1:
        return name
    if exponent == 0.5:
        return f"√{name}"
    if float(exponent).is_integer():
        return name + str(int(exponent)).translate(_SUPERSCRIPTS)
    return f"{name}^{exponent:g}"


def power_product(powers: dict[str, float]) -> str:
    """{'b': 1, 'm': -1, 'L': -2} -> 'b/(m·L²)'; {} -> '1' (a number)."""
    top = [_power(p, e) for p, e in powers.items() if e > 0]
    bottom = [_power(p, -e) for p, e in powers.items() if e < 0]
    text = "·".join(top) or "1"
    if len(bottom) == 1:
        text += f"/{bottom[0]}"
    elif bottom:
        text += f"/({'·'.join(bottom)})"
    return text


_FACTORS = (  # (factor, the units it is a slip for ("" any), words)
    (100.0, "-", "100 times the right size: a percentage, where the handout uses a plain "
                 "ratio?"),
    (100.0, "m", "100 times the right size: centimetres instead of metres?"),
    (100.0, "", "100 times the right size: a percentage, or centimetres instead of metres?"),
    (0.01, "", "a hundredth of the right size: a percentage the wrong way, or metres taken "
               "for centimetres?"),
    (1000.0, "m", "1000 times the right size: millimetres instead of metres?"),
    (180 / math.pi, "", "180/π ≈ 57.3 times the right size: degrees instead of radians?"),
    (math.pi / 180, "", "π/180 ≈ 0.0175 times the right size: radians converted once too "
                        "often, as if they were degrees?"),
    (3.6, "", "3.6 times the right size: km/h instead of m/s?"),
    (1 / 3.6, "", "1/3.6 of the right size: m/s converted as if it were km/h?"),
    (2.0, "", "twice the right size."),
    (0.5, "", "half the right size."),
)


def factor_words(factor: float, unit: str = "") -> str:
    """'twice the right size.', '100 times the right size: centimetres instead of metres?'."""
    for known, units, words in _FACTORS:
        if math.isclose(factor, known, rel_tol=1e-6) and units in ("", unit):
            return words
    return f"{factor:.3g} times the right size."


def describe(ex: Exercise, args: tuple, case: str | None) -> str:
    """The inputs in words, e.g. 'at t = 1.2, z = [0.5, -1], g = 9.81, ...'."""
    parts = []
    for param, value in zip(ex.params, args, strict=True):
        array = np.asarray(value, dtype=float)
        if array.size > 4:
            parts = [f"for a run of {array.size} samples"]
            break
        if array.ndim == 0:
            parts.append(f"{param} = {number(value)}")
        else:
            parts.append(f"{param} = [{', '.join(number(v) for v in array)}]")
    text = parts[0] if parts[0].startswith("for a run") else "at " + ", ".join(parts)
    return f"{text} ({case})" if case else text


def entry(ex: Exercise, i: int) -> str:
    """'z2dot (the angular acceleration)'."""
    out = ex.outputs[i]
    return f"{out.name} ({out.meaning})"
