"""tools/mutate.py's mutants stay live: each one's edit still finds its code.

The mutation pass is run by hand, so a move or a rewrite can leave a mutant whose
``old`` text is no longer in its file (it then reports STALE and tests nothing: five of
the explorer's had gone so before this test). This checks the table, not the tests the
mutants run: each file exists under vdlab/, holds the text exactly once, and each test
path it lists exists.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_SPEC = importlib.util.spec_from_file_location("vdlab_mutate", ROOT / "tools" / "mutate.py")
mutate = importlib.util.module_from_spec(_SPEC)
sys.modules[_SPEC.name] = mutate  # (its dataclass looks its module up there)
_SPEC.loader.exec_module(mutate)


@pytest.mark.timeout(30)
@pytest.mark.parametrize("mutant", mutate.MUTANTS, ids=[m.name for m in mutate.MUTANTS])
def test_each_mutant_s_edit_finds_its_code_once(mutant):
    source = ROOT / "vdlab" / mutant.file
    assert source.is_file(), f"{mutant.name}: no vdlab/{mutant.file}"
    assert source.read_text(encoding="utf-8").count(mutant.old) == 1, \
        f"{mutant.name}: its old text is not in vdlab/{mutant.file} exactly once"
    assert mutant.new != mutant.old
    for test in mutant.tests:
        assert (ROOT / test.split("::")[0]).exists(), f"{mutant.name}: no {test}"
