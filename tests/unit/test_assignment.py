"""The assignment of bladecli/solvers/assignment.py against scipy's linear_sum_assignment.

Truth: ``scipy.optimize.linear_sum_assignment(score, maximize=True)``, an exact solver. The
totals are compared to 1e-12: the scores are in [0, 1] and a total sums at most 20 of them, so
round-off is below 20 eps ~ 4e-15; a suboptimal pairing differs by at least the smallest gap
between two scores (1/3 for the tied matrices, ~1e-3 or more for the random ones at these sizes).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from bladecli.solvers.assignment import max_score_assignment


@pytest.mark.parametrize("tied", [False, True])
def test_the_total_is_scipys(tied: bool) -> None:
    rng = np.random.default_rng(16)
    for _ in range(500):
        n = int(rng.integers(1, 16))
        score = rng.random((n, n + int(rng.integers(0, 6))))
        if tied:
            score = np.round(score * 3) / 3  # many equal scores: several optimal pairings
        rows, cols = linear_sum_assignment(score, maximize=True)
        got = max_score_assignment(score)
        assert np.unique(got).size == n
        assert score[np.arange(n), got].sum() == pytest.approx(score[rows, cols].sum(), abs=1e-12)
        if not tied:  # the optimum is unique
            assert np.array_equal(got, cols[np.argsort(rows)])


def test_a_row_gives_up_its_best_column() -> None:
    # both rows prefer column 0; the total is larger with row 1 on column 1
    score = np.array([[0.9, 0.8], [0.95, 0.1]])
    assert max_score_assignment(score).tolist() == [1, 0]


@pytest.mark.parametrize(
    ("score", "needle"),
    [(np.ones((3, 2)), "3 rows with only 2 columns"), (np.array([[np.nan, 1.0]]), "finite")],
)
def test_refused_matrices(score: np.ndarray, needle: str) -> None:
    with pytest.raises(ValueError, match=needle):
        max_score_assignment(score)


def test_mode_matching_does_not_import_scipy_optimize() -> None:
    """scipy.optimize takes ~0.25 s to import: `blade modes` (error estimate) and the fan plot's
    tracking must not need it."""
    code = (
        "import sys; import bladecli.solvers.extrapolate, bladecli.solvers.tracking,"
        " bladecli.cases.accuracy; print('scipy.optimize' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
