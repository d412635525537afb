"""Run All twice in one kernel, paid for once: a second pass on top of nbval's run.

`make test` runs nbval on every notebook: it starts a kernel per notebook, runs
the code cells in order, and compares the `# NBVAL_CHECK_OUTPUT` cells with
their stored outputs. A student runs a notebook more than once, so
test_notebooks.py also promises that "Run All" twice in one kernel works.
Executing each notebook again for that would cost a second full run (kernel
start, imports, every solve). Instead, right after nbval's last cell of a
solution notebook, every code cell runs once more in the same kernel, as
nbval cells (so the check cells are compared again on the second run).

For solution and student notebooks alike:
  * every cell's output, in either run, must not show a traceback (a checker
    printing one, say) or matplotlib's "More than 20 figures" warning;
  * after the last run, a probe reads the key answers from the kernel and
    `test_notebooks.check_key_answers` compares them with independent facts.

Only the solution notebooks get the second run: a student copy is, cell for
cell, its solution notebook with each solution region replaced by `name = ...`
placeholders (test_student_version_is_up_to_date), and its first run under
nbval shows that those placeholders and vdlab's reference functions behind
them give the same checked outputs and key answers.

This works only when pytest is given the notebooks, as `make test` does
(`pytest --nbval-lax tests notebooks/...`); test_notebooks.py fails if the
items below are missing from such a run. It relies on nbval's IPyNbFile and
IPyNbCell (tested with nbval 0.11).

In parallel (`make test` runs pytest-xdist, `-n 2 --dist loadfile
--no-loadscope-reorder`), each file goes whole to one worker, its items in order: a
notebook's two runs and probe share one kernel, a browser module its JupyterLab.
Each worker collects everything, so the items above exist in every worker. The
files are handed out in collection order, which under xdist is made heaviest
first (the browser tests, then the notebooks by number of items), so that no
worker is left alone with a long file at the end.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path

import nbformat
import pytest
from nbval.plugin import IPyNbCell, IPyNbFile
from test_notebooks import KEY_ANSWERS, RERUN_SUFFIX, check_key_answers

ROOT = Path(__file__).resolve().parents[1]
SCREENED = {ROOT / "notebooks" / "solutions", ROOT / "notebooks" / "student"}
RUN_TWICE = {ROOT / "notebooks" / "solutions"}
FORBIDDEN = {"Traceback": "a traceback", "More than 20 figures": "too many open figures"}
# A new session's six files, as tests/test_new_session.py installs them into a copy of the
# repository: collected there, not here (here vdlab has no spring).
collect_ignore = ["toy_session"]
# The slowest files (real browsers and servers), handed out first under pytest-xdist.
# The files that take minutes (browsers, servers, nbgrader), handed out first.
HEAVY_MODULES = {"test_browser.py", "test_voila.py", "test_accessibility_pages.py",
                 "test_accessibility_figures.py", "test_animation_play.py", "test_hub.py",
                 "test_grading_e2e.py", "test_grading_release.py", "test_variants_notebooks.py",
                 "test_a11y_explorers_browser.py"}


def _text(outputs) -> str:
    return "".join(str(o.get("text", "")) + str(o.get("data", {}).get("text/plain", ""))
                   for o in outputs)


class ScreenedCell(IPyNbCell):
    """nbval's cell, which also fails on a traceback or figure warning in its output."""

    def runtest(self):
        super().runtest()
        text = _text(self.test_outputs)
        for pattern, what in FORBIDDEN.items():
            if pattern in text:
                self.raise_cell_error(f"the output shows {what}", text)


class KeyAnswers(IPyNbCell):
    """Read the notebook's key answers from its kernel and judge them."""

    def runtest(self):
        super().runtest()
        stdout = "".join(o.get("text", "") for o in self.test_outputs
                         if o.get("name") == "stdout")
        check_key_answers(self.parent.path.name, json.loads(stdout.splitlines()[-1]))

    def repr_failure(self, excinfo):  # an assertion about the answers: show it as pytest does
        if excinfo.errisinstance(AssertionError):
            return pytest.Item.repr_failure(self, excinfo)
        return super().repr_failure(excinfo)


def _probe(name: str):
    """A cell that prints the key answers (and the number of open figures) as JSON."""
    source = ("import json\nimport matplotlib.pyplot as plt\n"
              f"print(json.dumps({{**{KEY_ANSWERS.get(name, '{}')},"
              " 'open_figures': len(plt.get_fignums())}))")
    return nbformat.v4.new_code_cell(source)


def pytest_configure(config):
    """pytest-xdist's default (--dist load) would send a notebook's cells to different
    workers, that is to different kernels, where each cell finds nothing defined."""
    dist = config.getoption("dist", default="no")
    if dist not in ("no", "loadfile", "loadscope"):
        raise pytest.UsageError(f"--dist {dist} spreads a file's tests over several workers: "
                                "use --dist loadfile (as `make test` does) or no -n at all")


@pytest.hookimpl(tryfirst=True)  # before -k and --deselect, which then see the new items
def pytest_collection_modifyitems(config, items):
    new_items, done = [], set()
    for item in items:
        parent = item.parent
        if not (isinstance(item, IPyNbCell) and isinstance(parent, IPyNbFile)
                and parent.path.parent in SCREENED):
            new_items.append(item)
            continue
        if parent in done:
            continue  # all of this notebook's items were added with its first cell
        done.add(parent)
        cells = [i for i in items if i.parent is parent]
        runs = [""] + ([RERUN_SUFFIX] if parent.path.parent in RUN_TWICE else [])
        for suffix in runs:
            new_items.extend(
                ScreenedCell.from_parent(parent, name=cell.name + suffix, cell_num=cell.cell_num,
                                         cell=cell.cell, options=cell.options)
                for cell in cells
            )
        new_items.append(KeyAnswers.from_parent(parent, name="key answers", cell_num=len(cells),
                                                cell=_probe(parent.path.name),
                                                options=defaultdict(bool)))
    items[:] = new_items
    if hasattr(config, "workerinput"):  # a pytest-xdist worker
        _heaviest_files_first(items)


def _heaviest_files_first(items) -> None:
    """Reorder whole files, each keeping its own order: heavy modules, then notebooks
    (most items first), then the rest as collected. The same in every worker."""
    first, count = {}, defaultdict(int)
    for item in items:
        first.setdefault(item.path, len(first))
        count[item.path] += 1

    def rank(path: Path):
        if path.name in HEAVY_MODULES:
            return (0, first[path])
        if path.suffix == ".ipynb":
            return (1, -count[path], first[path])
        return (2, first[path])

    items.sort(key=lambda item: rank(item.path))  # stable: a file's items keep their order


@pytest.fixture(autouse=True)
def _no_fallbacks_from_earlier_tests():
    """Each test starts as a fresh kernel does, with no exercise fallen back to vdlab's
    reference: vdlab.exercises remembers those for the kernel's lifetime, and two test
    files can share one process (a wrong quarter_2mass_eom checked in test_exercises.py
    made test_check_answer.py's Task 2.3 answers "not checked" when it ran next)."""
    provenance = sys.modules.get("vdlab.exercises._provenance")
    if provenance is not None:
        provenance.FALLBACKS.clear()


@pytest.fixture
def short_explorer_limits(monkeypatch):
    """The explorers and parameter_study give a solve student_code's TIME_LIMIT (2 s); with
    this fixture 0.5 s (test_student_code.LIMIT), so a misbehaviour that runs into the limit
    costs a quarter of the time. The tests that use it ask that the code is stopped and
    answered, not how long the limit is."""
    from test_student_code import LIMIT

    from vdlab.explore import engine, study

    monkeypatch.setattr(engine, "TIME_LIMIT", LIMIT)
    monkeypatch.setattr(study, "TIME_LIMIT", LIMIT)
