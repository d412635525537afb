"""Term by term: which term of an entry is wrong, and how (sign, scaling, missing).

A term is found in the student's entry through its key parameter: a term
proportional to b is b·∂f/∂b (exact for a term linear in b, as every term with
a key is). Its ratio to the reference's term, over all samples, is fitted as

    yours / right = sign · factor · Π p^d_p        (least squares on the logarithms)

so that one fit tells a wrong sign (sign = -1), a unit slip (factor = 100, 180/π,
3.6), a wrong divisor (d = {"ms": -1, "mu": +1}: divided by ms where mu belongs)
and an exponent slip (d = {"L": +1}: divided by L instead of L²). When the ratio
is no such product, the term is wrong in another way, and the entry's reactions
to the state and to the parameters are described instead.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vdlab.exercises._spec import Exercise, Term
from vdlab.exercises._table import only_in_cases, same_slope, trusted_partials
from vdlab.exercises._words import and_, entry, factor_words, power_product


@dataclass(frozen=True)
class Verdict:
    """What is wrong with one term: kind is right, mistake, missing, sign, factor, scale,
    foreign (a term that does not belong in this entry) or wrong."""

    term: Term
    kind: str
    message: str = ""  # for a hand-written mistake
    sign: float = 1.0
    factor: float = 1.0
    d: dict = field(default_factory=dict)  # yours / right = sign · factor · Π p^d_p
    cases: str = ""  # ' It is wrong only in ...'


@dataclass(frozen=True)
class Line:
    """One line of the message, about entry number ``entry``."""

    message: str
    entry: int
    specific: bool = False  # names the mistake (not just "is wrong")
    verdict: Verdict | None = None


def _term_values(ex: Exercise, tab, probe, student, i: int, term: Term):
    """(yours, right) for the term at every sample; None when the time is up."""
    if term.key is None:
        return student[:, i], tab.reference[:, i]
    at = (ex.params.index(term.key),)
    theirs = probe.student(at)
    if theirs is None:
        return None
    key = np.array([float(args[at[0]]) for args in tab.samples])
    return key * theirs[:, i], key * trusted_partials(ex, -1, at)[:, i]


def verdicts(ex: Exercise, tab, probe, student, i: int) -> list[Verdict] | None:
    """A verdict for each term of entry i (and for terms that do not belong in it)."""
    name = ex.outputs[i].name
    terms = [t for t in ex.terms if t.entry == name]
    values = []
    for term in terms:
        pair = _term_values(ex, tab, probe, student, i, term)
        if pair is None:
            return None
        values.append(pair)
    found = [_verdict(ex, tab, probe, i, t, *v) for t, v in zip(terms, values, strict=True)]
    # A term that scales wrongly with another term's key, say K/c for K/m, also shows in
    # c·∂f/∂c: take its share, d_c · (that term), out of the other term and look again.
    for n, (term, (theirs, ref)) in enumerate(zip(terms, values, strict=True)):
        share = sum(v.d.get(term.key, 0.0) * values[m][0] for m, v in enumerate(found)
                    if m != n and v.kind in ("scale", "sign", "factor"))
        if found[n].kind != "right" and np.any(share != 0):
            found[n] = _verdict(ex, tab, probe, i, term, theirs - share, ref)
    out = [v for v in found if v.kind != "right"]
    mine = {t.key for t in terms}
    for term in ex.terms:  # a parameter's term where it does not belong
        if term.key is None or term.key in mine:
            continue
        mine.add(term.key)
        at = (ex.params.index(term.key),)
        theirs = probe.student(at)
        if theirs is None:
            return None
        ref = trusted_partials(ex, -1, at)[:, i]
        scale = 1 + np.max(np.abs(ref))
        if np.all(np.abs(ref) <= 1e-12 * scale) and not same_slope(theirs[:, i], ref,
                                                                   scale).all():
            out.append(Verdict(term, "foreign"))
    return out


def _verdict(ex: Exercise, tab, probe, i: int, term: Term, theirs, ref) -> Verdict:
    scale = 1 + np.max(np.abs(ref))
    same = same_slope(theirs, ref, scale)
    if same.all():
        return Verdict(term, "right")
    mistake = _matching_mistake(ex, tab, probe, i, term)
    if mistake:
        return Verdict(term, "mistake", message=mistake)
    if same_slope(theirs, 0 * ref, scale).all():
        return Verdict(term, "missing")
    fit = _fit(ex, tab, theirs, ref)
    if fit is None:
        return Verdict(term, "wrong", cases=only_in_cases(ex, tab, ~same))
    sign, factor, d = fit
    if term.key in d:  # key·∂f/∂key is (1 + d_key) times a term that goes like key^(1 + d_key)
        sign *= float(np.sign(1 + d[term.key]))
        factor /= abs(1 + d[term.key])
    kind = "scale" if d else ("factor" if abs(factor - 1) > 1e-6 else "sign")
    return Verdict(term, kind, sign=sign, factor=factor, d=d)


def _matching_mistake(ex: Exercise, tab, probe, i: int, term: Term) -> str | None:
    """A hand-written mistake in entry i alone that this term's slope matches."""
    if term.key is None:
        return None
    at = (ex.params.index(term.key),)
    theirs = probe.student(at)[:, i]
    for j, changes in enumerate(tab.changes):
        if changes == {i}:
            ref = trusted_partials(ex, -1, at)[:, i]
            mistake = trusted_partials(ex, j, at)[:, i]
            scale = 1 + np.max(np.abs(ref))
            if not same_slope(mistake, ref, scale).all() and same_slope(theirs, mistake,
                                                                         scale).all():
                return ex.mistakes[j].message
    return None


def _fit(ex: Exercise, tab, theirs: np.ndarray, ref: np.ndarray):
    """yours / right = sign · factor · Π p^d_p over the samples: (sign, factor, d) or None."""
    valid = (np.abs(ref) > 1e-6 * (1 + np.max(np.abs(ref)))) & np.isfinite(theirs)
    valid &= np.abs(theirs) > 0
    if valid.sum() < 8:
        return None
    ratio = theirs[valid] / ref[valid]
    if not (np.all(ratio > 0) or np.all(ratio < 0)):
        return None
    y = np.log(np.abs(ratio))
    names, columns = [], []
    for p in ex.constants:
        values = np.abs(np.array([float(args[ex.params.index(p)]) for args in tab.samples]))
        values = values[valid]
        if np.all(values > 0) and np.ptp(np.log(values)) > 1e-9:
            names.append(p)
            columns.append(np.log(values))
    X = np.column_stack([np.ones(valid.sum()), *columns])
    coef = np.linalg.lstsq(X, y, rcond=None)[0]
    powers = np.round(coef[1:] * 2) / 2  # whole or half powers only
    rest = y - X[:, 1:] @ powers
    if np.max(np.abs(rest - rest.mean())) > 1e-5:
        return None
    d = {p: float(e) for p, e in zip(names, powers, strict=True) if e != 0}
    return float(np.sign(ratio[0])), float(np.exp(rest.mean())), d


# --------------------------------------------------------------------------------------
# Verdicts into words
# --------------------------------------------------------------------------------------


def _expected(ex: Exercise, term: Term, d: dict) -> dict[str, float]:
    """The term's powers, in the order the spec gives them. Its key is left out (the term
    is named after it) unless the student's power of the key is wrong too."""
    key = [term.key] if term.key and term.key in d else []
    order = key + list(term.scales) + list(ex.constants)
    return {p: term.power(p) for p in dict.fromkeys(order)
            if p not in term.other and term.power(p) != 0 and (p != term.key or key)}


def _theirs(ex: Exercise, term: Term, d: dict) -> dict[str, float]:
    out = dict(_expected(ex, term, d))
    for p, dp in d.items():
        if p not in term.other:
            out[p] = out.get(p, 0.0) + dp
    return {p: e for p, e in out.items() if e != 0}


def _scalings(expected: dict, theirs: dict, d: dict) -> str:
    """'should scale like 1/m, but yours scales like 1/c', also when one of them is 1."""
    moved = and_([p for p in d if p in expected or p in theirs])
    if not expected:
        return f"should not change with {moved}, but yours scales like {power_product(theirs)}"
    if not theirs:
        return f"should scale like {power_product(expected)}, but yours does not change with " \
               f"{moved}"
    return f"should scale like {power_product(expected)}, but yours scales like " \
           f"{power_product(theirs)}"


def _change(term: Term, d: dict, factor: float = 1.0) -> str:
    """How the scaling differs, e.g. 'it is divided by ms where mu belongs'."""
    dropped = [p for p, dp in d.items() if dp == -term.power(p) and p not in term.other]
    if len(dropped) == len(d) == 1 and abs(factor - 1) > 1e-6:  # a number where p belongs
        p = dropped[0]
        value = factor ** (1 / term.power(p))
        return f"it uses a fixed number, {value:.4g}, where the input {p} belongs"
    swap = [p for p, dp in d.items() if term.power(p) == 0 and dp < 0]
    lost = [q for q, dq in d.items() if term.power(q) < 0 and term.power(q) + dq == 0]
    if len(d) == 2 and len(swap) == 1 and len(lost) == 1 and d[swap[0]] == term.power(lost[0]):
        return f"it is divided by {swap[0]} where {lost[0]} belongs"
    nonzero = [p for p in d if term.power(p) != 0 and p not in term.other]
    if len(nonzero) >= 2 and all(d[p] == -2 * term.power(p) for p in nonzero) and \
            len(nonzero) == len(d):
        return (f"{and_(nonzero)} are the wrong way round" if len(nonzero) == 2
                else "it is upside down")
    parts = []
    for q, dq in d.items():
        e = term.power(q)
        s = e + dq
        if q in term.other:
            parts.append(f"it has an extra factor {power_product({q: dq})}" if dq > 0
                         else f"it is missing a factor {power_product({q: -dq})}")
        elif e < 0 and s < 0:
            parts.append(f"it is divided by {power_product({q: -s})} instead of "
                         f"{power_product({q: -e})}")
        elif e < 0 and s == 0:
            parts.append(f"it is not divided by {power_product({q: -e})}")
        elif e == 0 and s > 0:
            parts.append(f"it has an extra factor {power_product({q: s})}")
        elif e == 0 and s < 0:
            parts.append(f"it is divided by {power_product({q: -s})}, which does not belong "
                         "in it")
        elif e > 0 and s == 0:
            parts.append(f"{q} is missing from it")
        elif e > 0 and s > 0:
            parts.append(f"it has {power_product({q: s})} instead of {power_product({q: e})}")
        else:
            parts.append(f"it has {q} on the wrong side of the fraction")
    return "; ".join(parts)


def _notes(term: Term, d: dict) -> str:
    notes = list(dict.fromkeys(term.notes[p] for p in d if p in term.notes))
    return "".join(f" {n}" for n in notes)


def _line(ex: Exercise, v: Verdict, i: int) -> Line:
    t, where = v.term, entry(ex, i)
    if v.kind == "mistake":
        return Line(v.message, i, True, v)
    if v.kind == "missing":
        key = f" (or {t.key} is missing from it)" if t.key and t.scales else ""
        return Line(f"{where}: {t.words} is missing{key}.", i, True, v)
    if v.kind == "foreign":
        return Line(f"{where}: {t.words} does not belong in this equation.", i, True, v)
    if v.kind == "sign":
        return Line(f"{where}: {t.words} has the wrong sign: {t.sign}".rstrip(": "), i, True, v)
    wrong_sign = " It also has the wrong sign." if v.sign < 0 else ""
    unit = ex.outputs[i].unit
    if v.kind == "factor":
        return Line(f"{where}: {t.words} is {factor_words(v.factor, unit)}{wrong_sign}", i,
                    True, v)
    if v.kind == "scale":
        expected, theirs = _expected(ex, t, v.d), _theirs(ex, t, v.d)
        change = _change(t, v.d, v.factor)
        if expected != theirs:
            text = f"{where}: {t.words} {_scalings(expected, theirs, v.d)}: {change}."
        else:
            text = f"{where}: {t.words}: {change}."
        if abs(v.factor - 1) > 1e-6 and "fixed number" not in change:
            text += f" Besides, it is {factor_words(v.factor, unit)}"
        return Line(text + wrong_sign + _notes(t, v.d), i, True, v)
    return Line(f"{where}: {t.words} is wrong.{v.cases}", i, False, v)


def lines(ex: Exercise, verdicts_: list[Verdict], i: int, tab) -> list[Line]:
    """The verdicts of entry i in words; terms wrong in the same way share one line."""
    out, done = [], set()
    for n, v in enumerate(verdicts_):
        if n in done:
            continue
        same = [m for m, w in enumerate(verdicts_) if m not in done and _alike(v, w)]
        if len(same) > 1 and v.kind in ("sign", "scale"):
            done.update(same)
            words = and_([verdicts_[m].term.words for m in same])
            if v.kind == "sign":
                signs = dict.fromkeys(verdicts_[m].term.sign.rstrip(".") for m in same)
                text = f"{entry(ex, i)}: {words} have the wrong sign: {'; '.join(signs)}."
            else:
                text = (f"{entry(ex, i)}: each of {words} is wrong in the same way: "
                        f"{_change(v.term, v.d, v.factor)}.{_notes(v.term, v.d)}")
            out.append(Line(text.rstrip(": "), i, True, v))
        else:
            done.add(n)
            out.append(_line(ex, v, i))
    return out


def _alike(a: Verdict, b: Verdict) -> bool:
    return (a.kind == b.kind and a.sign == b.sign and a.d == b.d
            and abs(a.factor - b.factor) < 1e-6)


def merged(ex: Exercise, lines_: list[Line]) -> list[Line]:
    """One line for a key whose terms have the wrong sign in every entry they are in."""
    out = list(lines_)
    keys = {t.key for t in ex.terms if t.key}
    for key in sorted(keys):
        entries = {t.entry for t in ex.terms if t.key == key}
        signs = [line for line in out if line.verdict and line.verdict.kind == "sign"
                 and line.verdict.term.key == key]
        if len(entries) > 1 and {ex.outputs[line.entry].name for line in signs} == entries:
            first = signs[0].verdict.term
            names = and_([ex.outputs[line.entry].name for line in signs])
            text = f"{first.words} has the wrong sign in {names}: {first.sign}".rstrip(": ")
            at = out.index(signs[0])
            out = [line for line in out if line not in signs]
            out.insert(at, Line(text[0].upper() + text[1:], signs[0].entry, True))
    return out
