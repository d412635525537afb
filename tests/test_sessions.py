"""The sessions' registry (vdlab.sessions): each folder declares itself once, and a
folder that declares itself wrongly is refused, naming it, when vdlab starts.

The refusals are tried on real folders: small session packages written to a temporary
directory and read by the registry's own ``found``.
"""

from __future__ import annotations

import importlib
import sys
import uuid

import pytest

from vdlab import sessions

pytestmark = pytest.mark.timeout(60)


def _package(tmp_path, monkeypatch, folders: dict[str, str]) -> tuple[list[str], str]:
    """A package of session folders, each with the given __init__.py source."""
    name = f"fake_sessions_{uuid.uuid4().hex[:8]}"
    root = tmp_path / name
    root.mkdir()
    (root / "__init__.py").write_text("")
    for folder, source in folders.items():
        (root / folder).mkdir()
        (root / folder / "__init__.py").write_text(source)
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    return list(importlib.import_module(name).__path__), name


def _record(number: int, name: str) -> str:
    return (f"from vdlab.sessions import Session\nSESSION = Session(number={number}, "
            f"name={name!r}, title='t', physics=(), notebook='{number:02d}_{name}.ipynb')\n")


def test_the_course_s_sessions_are_numbered_in_order_with_their_folders():
    assert list(sessions.SESSIONS)[:3] == ["pendulum", "quarter_car", "tyre"]  # the handout's
    numbers = [s.number for s in sessions.SESSIONS.values()]
    assert numbers == sorted(numbers) == list(range(1, len(numbers) + 1))
    for name, session in sessions.SESSIONS.items():
        assert session.name == name
        assert sys.modules[f"vdlab.sessions.{name}"].SESSION is session


def test_the_folders_are_found_in_the_order_of_their_numbers(tmp_path, monkeypatch):
    path, name = _package(tmp_path, monkeypatch, {"b": _record(1, "b"), "a": _record(2, "a")})
    assert [(s.number, s.name) for s in sessions.found(path, name).values()] == [(1, "b"),
                                                                              (2, "a")]


def test_a_number_taken_twice_is_refused_naming_both_folders(tmp_path, monkeypatch):
    path, name = _package(tmp_path, monkeypatch, {"a": _record(4, "a"), "b": _record(4, "b")})
    with pytest.raises(ValueError, match=rf"{name}/b/__init__.py: Session 4 is already a's"):
        sessions.found(path, name)


def test_a_record_named_other_than_its_folder_is_refused(tmp_path, monkeypatch):
    path, name = _package(tmp_path, monkeypatch, {"bicycle": _record(4, "bike")})
    with pytest.raises(ValueError, match="its session is named 'bike', not 'bicycle'"):
        sessions.found(path, name)


def test_a_folder_without_a_record_is_refused(tmp_path, monkeypatch):
    path, name = _package(tmp_path, monkeypatch, {"draft": "SESSION = None\n"})
    with pytest.raises(TypeError, match=r"draft/__init__.py must define SESSION = Session"):
        sessions.found(path, name)


def test_a_module_of_no_session_is_no_attribute(monkeypatch):
    """vdlab.plots and vdlab.animate look a name up in the sessions' modules; an unknown or
    private name is an AttributeError that names it (and private names import nothing)."""
    import vdlab.animate
    import vdlab.plots

    with pytest.raises(AttributeError, match="'vdlab.plots' has no attribute 'draw_bike'"):
        vdlab.plots.draw_bike  # noqa: B018
    with pytest.raises(AttributeError, match="'vdlab.animate' has no attribute '_x'"):
        vdlab.animate._x  # noqa: B018
    assert callable(vdlab.plots.draw_pendulum) and callable(vdlab.animate.wheel_animation)
