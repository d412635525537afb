"""The probe of issue 20: how each bad, MATLAB-habit or misbehaving input ends.

The tables live in the other tests/test_bad_inputs_*.py files, one row per
call, built with the two helpers here:

``bad(ident, call, exc, name, shown)``
    a wrong input: call() must raise ``exc`` with a message that names the
    argument (``name``) and shows its value (``shown``);
``habit(ident, call, reference)``
    an input a MATLAB user passes (a row, a column, an np.matrix, a list, a
    number) or a habit the package must accept: call() must give what
    reference() gives, the same call with a clean 1-D array or the formula
    written independently in the test (shapes compared too).

Run as a script, this file sorts every row of those files by how it ends:
clear error, verified answer, raw traceback (another exception type), vague
message (the right type, but the argument or its value is not named), silent
wrong answer (no error, or an answer that differs), valid input refused, or
hang (still running after 5 s):

    PYTHONPATH=. .venv/bin/python tests/test_bad_inputs_probe.py
"""

from __future__ import annotations

import dataclasses
import importlib
import re
import signal
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

# The ids of the player's elements are random: two animations of the same motion
# differ only there.
_PLAYER_ID = re.compile(r"vd[0-9a-f]{10}")


def bad(ident: str, call, exc, name: str, shown: str, *, absent: str = "", marks=()):
    """A row: call() must raise exc with a message naming `name` and showing `shown`.

    ``absent``: words the message must not contain (the reason for the other end of a range).
    """
    return pytest.param(call, exc, name, shown, absent, id=ident, marks=marks)


def habit(ident: str, call, reference, *, marks=()):
    """A row: call() must return what reference() returns (values and shapes)."""
    return pytest.param(call, reference, id=ident, marks=marks)


def matrix(values) -> np.matrix:
    """np.matrix(values), MATLAB's habit, without numpy's warning that it is deprecated."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        return np.matrix(values)


def names_it(message: str, name: str, shown: str, absent: str = "") -> bool:
    """True if the message names the argument as a word and shows its value (and not `absent`)."""
    return (bool(re.search(rf"(?<!\w){re.escape(name)}(?!\w)", message)) and shown in message
            and not (absent and absent in message))


def agree(got, want, path: str = "result") -> None:
    """Raise AssertionError saying where `got` differs from `want` (values and shapes)."""
    if dataclasses.is_dataclass(want) and not isinstance(want, type):
        assert type(got) is type(want), f"{path}: {type(got).__name__} != {type(want).__name__}"
        for f in dataclasses.fields(want):
            agree(getattr(got, f.name), getattr(want, f.name), f"{path}.{f.name}")
        return
    if hasattr(want, "data") and isinstance(getattr(want, "data", None), str):  # HTML
        assert _PLAYER_ID.sub("ID", got.data) == _PLAYER_ID.sub("ID", want.data), \
            f"{path}: the HTML differs"
        return
    if want is None or isinstance(want, str):
        assert got == want, f"{path}: {got!r} != {want!r}"
        return
    if isinstance(want, tuple | list):
        assert isinstance(got, tuple | list) and len(got) == len(want), f"{path}: {got!r}"
        for k, (g, w) in enumerate(zip(got, want, strict=True)):
            agree(g, w, f"{path}[{k}]")
        return
    assert not isinstance(got, np.matrix), f"{path} is an np.matrix, not an array"
    if isinstance(want, float | int | complex):  # a number in, a number out
        assert np.ndim(got) == 0, f"{path}: a number was expected, got shape {np.shape(got)}"
    g, w = np.asarray(got), np.asarray(want)
    assert g.shape == w.shape, f"{path}: shape {g.shape}, expected {w.shape}"
    assert np.allclose(g, w, rtol=1e-9, atol=1e-12, equal_nan=True), \
        f"{path}: {g!r} != {w!r}"


def check_bad(call, exc, name: str, shown: str, absent: str = "") -> None:
    """The test of a `bad` row."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(exc) as info:
            call()
    assert names_it(str(info.value), name, shown, absent), str(info.value)


def check_habit(call, reference) -> None:
    """The test of a `habit` row."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. ImpulseDroppedWarning: not what is tested
        want = reference()
        got = call()
    agree(got, want)


def habit_test(rows: list, timeout: float = 60):
    """The pytest test of a table of `habit` rows (assign it to a name starting with test_)."""
    @pytest.mark.timeout(timeout)
    @pytest.mark.parametrize(("call", "reference"), rows)
    def test(call, reference):
        check_habit(call, reference)

    return test


def bad_test(rows: list, timeout: float = 60):
    """The pytest test of a table of `bad` rows."""
    @pytest.mark.timeout(timeout)
    @pytest.mark.parametrize(("call", "exc", "name", "shown", "absent"), rows)
    def test(call, exc, name, shown, absent):
        check_bad(call, exc, name, shown, absent)

    return test


# ------------------------------------------------------------ sorting the outcomes

KINDS = ("clear error", "verified answer", "raw traceback", "vague message",
         "silent wrong answer", "valid input refused", "hang")


def _timed(call, limit: float):
    def stop(signum, frame):
        raise TimeoutError

    old = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        return call()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def outcome(row, limit: float = 5.0) -> tuple[str, str]:
    """(kind, detail) for one row of either helper."""
    values = row.values
    if len(values) == 5:  # bad
        call, exc, name, shown, absent = values
        try:
            _timed(call, limit)
        except TimeoutError:
            return "hang", ""
        except Exception as error:  # noqa: BLE001 - sorting every kind of failure is the point
            message = f"{type(error).__name__}: {error}"
            if not isinstance(error, exc):
                return "raw traceback", message
            return ("clear error" if names_it(str(error), name, shown, absent)
                    else "vague message",
                    message)
        return "silent wrong answer", "no error"
    call, reference = values
    want = reference()
    try:
        got = _timed(call, limit)
    except TimeoutError:
        return "hang", ""
    except Exception as error:  # noqa: BLE001
        return "valid input refused", f"{type(error).__name__}: {error}"
    try:
        agree(got, want)
    except AssertionError as error:
        return "silent wrong answer", str(error)
    return "verified answer", ""


# every tests/test_bad_inputs_*.py file holds tables (BAD, HABITS, PROBE_ONLY)
TABLES = sorted(path.stem for path in Path(__file__).parent.glob("test_bad_inputs_*.py")
                if path.stem != Path(__file__).stem)


def all_rows() -> list:
    sys.path.insert(0, str(Path(__file__).parent))
    rows = []
    for name in TABLES:
        module = importlib.import_module(name)
        rows += [*getattr(module, "BAD", []), *getattr(module, "HABITS", []),
                 *getattr(module, "PROBE_ONLY", [])]
    return rows


def main() -> None:
    warnings.simplefilter("ignore")
    counts = dict.fromkeys(KINDS, 0)
    for row in all_rows():
        kind, detail = outcome(row)
        counts[kind] += 1
        if kind not in ("clear error", "verified answer"):
            print(f"{kind:>20}  {row.id}: {detail[:200]}")
    print(f"{sum(counts.values())} cases: " + ", ".join(f"{n} {k}" for k, n in counts.items()))


if __name__ == "__main__":
    main()
