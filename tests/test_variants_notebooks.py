"""Each session's solution notebook, run by a student with numbers of their own, passes every
check and every grade cell (issue 28, item 2): the notebook reads the student's values from
the tables, and at every varied value the session's lessons and checks still hold.

Run in a real kernel (nbclient) with a course key and a student set, as a hub's server has
them; the grade cells assert their verdicts, so an error output is a failed check.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

from vdlab import sessions, variants

ROOT = Path(__file__).resolve().parents[1]
STUDENT = "ann"
KEY = "vdlab-test-course"


def _varied(session: sessions.Session) -> dict[str, list[float]]:
    """'table: name' -> [ann's value, the handout's] of the session's varied parameters, read
    in a fresh Python (the tables are built once per process)."""
    code = (f"import json, vdlab.exercises\nfrom vdlab import parameters\n"
            f"print(json.dumps({{f'{{k}}: {{n}}': [p.default, p.handout] for k, t in "
            f"parameters.TABLES.items() if k.startswith('vdlab.sessions.{session.name}.') "
            f"for n, p in t.items() if p.vary is not None}}))")
    env = {**os.environ, "MPLBACKEND": "Agg", variants.KEY: KEY, variants.STUDENT: STUDENT}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=120, check=True)
    return json.loads(done.stdout)


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("session", list(sessions.SESSIONS.values()), ids=lambda s: s.name)
def test_the_solutions_pass_every_check_with_a_student_s_own_numbers(session, monkeypatch):
    varied = _varied(session)
    assert varied, f"session {session.number} varies no parameter"
    assert any(value != handout for value, handout in varied.values()), \
        f"{STUDENT}'s numbers are all the handout's: the run would show nothing"
    monkeypatch.setenv(variants.KEY, KEY)  # the kernel inherits them, as on a hub
    monkeypatch.setenv(variants.STUDENT, STUDENT)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    path = ROOT / "notebooks" / "solutions" / session.notebook
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", allow_errors=True,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    errors = [(i, o.ename, o.evalue[:300]) for i, cell in enumerate(nb.cells)
              for o in cell.get("outputs", []) if o.output_type == "error"]
    assert not errors, f"{session.notebook} with {STUDENT}'s numbers: {errors}"
    shown = "\n".join(str(o.get("data", {}).get("text/markdown", "")) + "\n"
                      + str(o.get("data", {}).get("text/plain", "")) + str(o.get("text", ""))
                      for cell in nb.cells for o in cell.get("outputs", []))
    assert f"Your numbers, {STUDENT}" in shown, "the notebook does not show the student's numbers"
    failed = [line for line in shown.splitlines() if line.startswith("✗")]
    assert not failed, failed
    passed = [line for line in shown.splitlines() if line.startswith("✓")]
    assert len(passed) >= 3, f"only {len(passed)} checks were shown passing"
    print(f"{session.notebook}: {len(passed)} checks passed with {varied}")
