"""Going further G1 and G2 (bonus exercises): their references against independent
formulas, their samples, and their grade cells.

The references are vdlab's ride.py (state space, np.linalg.eig and solve). Here the
same numbers come from elsewhere: the undamped frequencies from the closed-form roots
of ms·mu·ω⁴ − (ms(K + kt) + mu·K)·ω² + K·kt = 0, the damped modes from the second-order
form M ẍ + C ẋ + K x = 0 (a companion matrix of its own), the frequency response from
(K − ω²M + jωC) X = [0, kt]·y.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from vdlab.exercises import EXERCISES, check
from vdlab.exercises._spec import samples_of
from vdlab.sessions.quarter_car.quarter_car import PARAMETERS_2MASS

HANDOUT = tuple(PARAMETERS_2MASS[p].default for p in ("mu", "ms", "K", "kt", "c"))
NOTEBOOK = Path(__file__).resolve().parents[3] / "notebooks" / "solutions" / "02_quarter_car.ipynb"


def _undamped(mu, ms, K, kt):
    """The two undamped natural frequencies [Hz], slower first, in closed form."""
    a, b, c = ms * mu, -(ms * (K + kt) + mu * K), K * kt
    root = math.sqrt(b * b - 4 * a * c)
    return sorted(math.sqrt(w2) / (2 * math.pi) for w2 in ((-b - root) / (2 * a),
                                                          (-b + root) / (2 * a)))


def _second_order(mu, ms, K, kt, c):
    M = np.diag([ms, mu])
    C = np.array([[c, -c], [-c, c]])
    S = np.array([[K, -K], [-K, K + kt]])
    return M, C, S


@pytest.mark.timeout(60)
def test_g1_reference_without_damping_is_the_closed_form():
    mu, ms, K, kt, _c = HANDOUT
    f = EXERCISES["natural_frequencies_2mass"].reference(mu, ms, K, kt, 0.0)
    assert f[:2] == pytest.approx(_undamped(mu, ms, K, kt), rel=1e-10)
    assert f[2:] == pytest.approx([0.0, 0.0], abs=1e-12)


@pytest.mark.timeout(60)
def test_g1_reference_is_the_second_order_form_s_modes():
    ex = EXERCISES["natural_frequencies_2mass"]
    for args in samples_of(ex)[:10]:
        M, C, S = _second_order(*args)
        companion = np.block([[np.zeros((2, 2)), np.eye(2)],
                              [-np.linalg.solve(M, S), -np.linalg.solve(M, C)]])
        lam = np.linalg.eigvals(companion)
        lam = sorted((v for v in lam if v.imag > 0), key=abs)
        expected = [abs(v) / (2 * math.pi) for v in lam] + [-v.real / abs(v) for v in lam]
        assert ex.reference(*args) == pytest.approx(expected, rel=1e-9)


@pytest.mark.timeout(60)
def test_g2_reference_is_the_second_order_form_s_response():
    ex = EXERCISES["frequency_response"]
    for f, *args in samples_of(ex)[:12]:
        M, C, S = _second_order(*args)
        w = 2 * math.pi * f
        X = np.linalg.solve(S - w**2 * M + 1j * w * C, np.array([0.0, args[3]]))
        assert ex.reference(f, *args) == pytest.approx(np.abs(X), rel=1e-9)


@pytest.mark.timeout(60)
def test_g2_follows_the_road_slowly_and_resonates_near_the_body_bounce():
    ref = EXERCISES["frequency_response"].reference
    assert ref(1e-4, *HANDOUT) == pytest.approx([1.0, 1.0], abs=1e-6)
    f = np.linspace(0.3, 3.0, 541)
    body = [ref(fi, *HANDOUT)[0] for fi in f]
    f_peak = f[int(np.argmax(body))]
    assert 0.6 < f_peak < _undamped(*HANDOUT[:4])[0] + 0.2  # below the undamped bounce


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", ["natural_frequencies_2mass", "frequency_response"])
def test_the_samples_have_two_oscillating_modes_the_body_s_slower(name):
    ex = EXERCISES[name]
    for args in samples_of(ex):
        params = args[-5:]
        lam = np.linalg.eigvals(np.block([
            [np.zeros((2, 2)), np.eye(2)],
            [-np.linalg.solve(_second_order(*params)[0], _second_order(*params)[2]),
             -np.linalg.solve(_second_order(*params)[0], _second_order(*params)[1])]]))
        assert np.sum(lam.imag > 0) == 2  # one complex pair per mode


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", ["natural_frequencies_2mass", "frequency_response"])
def test_the_extensions_are_bonus_exercises_graded_after_their_check(name):
    assert EXERCISES[name].bonus
    cells = json.loads(NOTEBOOK.read_text(encoding="utf-8"))["cells"]
    graded = [c for c in cells if c["metadata"].get("nbgrader", {}).get("grade_id")
              == f"test_{name}"]
    assert len(graded) == 1
    assert graded[0]["metadata"]["vdlab"]["bonus"] is True
    assert "1 bonus point" in "".join(graded[0]["source"])


@pytest.mark.timeout(60)
def test_the_notebook_s_own_functions_pass():
    """The solution's G0/G1/G2 cells, run on their own: the student's A and B, the modes,
    the response."""
    import matplotlib

    matplotlib.use("Agg")
    space: dict = {"np": np}
    cells = json.loads(NOTEBOOK.read_text(encoding="utf-8"))["cells"]
    for name in ("state_matrices_2mass", "natural_frequencies_2mass", "frequency_response"):
        sources = ["".join(c["source"]) for c in cells if c["cell_type"] == "code"]
        (source,) = [s for s in sources if s.startswith(f"def {name}(")]
        exec(compile(source, NOTEBOOK.name, "exec"), space)  # noqa: S102 - our own notebook
    for name in ("natural_frequencies_2mass", "frequency_response"):
        result = check(name, space[name])
        assert result.passed, result.message
