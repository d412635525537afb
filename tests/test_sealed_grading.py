"""Sealed grading without nbgrader: the judge in this process, the student's side in a
process sealed as the grading kernel is (tests/sealed_side.py).

* The same verdict and message as a local check for every function of every session's
  corpus, except vdlab's own work: there the sealed kernel has no reference to call.
* Every path to vdlab's work the issue found (threads, caches, profile hooks, helpers,
  the state space, copied source, a code object, the module read again) fails.
* The audit hook refuses what would reach the instructor's files or another process.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from session_tests import corpora

from vdlab import exercises
from vdlab.exercises._own_work import WRAPPER
from vdlab.grading.judge import Judge

SIDE = Path(__file__).with_name("sealed_side.py")
NOT_AVAILABLE = "not available while grading"


def _side(mode: str, tmp_path: Path, *folders: str) -> list[list]:
    work = tmp_path / "student"
    work.mkdir()
    with Judge(tmp_path) as judge:
        done = subprocess.run([sys.executable, str(SIDE), mode, judge.address, *folders],
                              capture_output=True, text=True, cwd=work, timeout=800,
                              check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    return [json.loads(line) for line in done.stdout.splitlines() if line.startswith("[")]


@pytest.mark.timeout(900)
def test_the_judge_says_what_a_local_check_says(tmp_path):
    remote = {(name, k): (passed, message)
              for name, k, passed, message in _side("corpus", tmp_path)}
    compared = refused = 0
    for c in corpora().values():
        for name, (rights, wrongs) in c.CORPUS.items():
            for k, f in enumerate([*rights, *(w for w, _ in wrongs)]):
                local = exercises.check(name, f)
                passed, message = remote[name, k]
                if local.message.startswith(WRAPPER):  # vdlab's work: nothing to call there
                    assert not passed and "Well done" not in message, (name, k, message)
                    refused += NOT_AVAILABLE in message
                else:
                    assert (passed, message) == (local.passed, local.message), (name, k)
                    compared += 1
    assert compared > 100 and refused >= 5


@pytest.mark.timeout(900)
def test_no_path_to_vdlabs_work_passes_in_the_sealed_kernel(tmp_path):
    results = _side("cheats", tmp_path, str(tmp_path / "course"))
    assert len(results) >= 11
    for what, _name, passed, message in results:
        assert not passed, (what, message)
        assert "Well done" not in message, (what, message)


@pytest.mark.timeout(600)
def test_the_sealed_kernel_reaches_no_instructor_file_and_no_other_process(tmp_path):
    course = tmp_path / "course"
    course.mkdir()
    (course / "source.ipynb").write_text("{}")
    results = {what: rest for what, *rest in _side("guard", tmp_path, str(course))}
    allowed = [w for w in results if w.endswith("(allowed)")]
    assert len(allowed) == 2 and len(results) > 10
    for what, outcome in results.items():
        if what in allowed:
            assert outcome == ["done"], (what, outcome)
        else:
            assert outcome[0] == "PermissionError", (what, outcome)
