"""Issue 22: the error statement of every gallery deck as shipped (its automatic mesh).

Truth: the deck converged by refinement and extrapolation (`gallery_truth.converged`: its
automatic base mesh refined 2, 4 and 8 times, sixth-order Richardson), with its own uncertainty
u (the difference to the fourth-order value plus the round-off bound of the finest mesh). For
every mode of the first six, with t the true relative error of the shipped deck's frequency:

* the bound holds: |t| - u <= error_bound (the truth is only known to u);
* it is not uselessly loose: error_bound <= 10 (|t| + u) + 1e-5;
* a signed estimate, where given and where |t| > 3 u (so that the true error is known to a third
  of itself), has the sign of t and lies within 1/3..3 of it.

The lowest modes of the BModes-convention decks (EA = 1e6 EI, GA = 1e8 EI / L^2) carry
round-off of 1e-5 at 400 elements: there u is larger than t and only the first two checks bite.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bladecli.cases.accuracy import solve_with_estimate
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from tests.verification.gallery_truth import converged

GALLERY = Path(__file__).resolve().parents[2] / "decks" / "reference"
FAST = ("iea34",)
SLOW = ("nrel5mw", "nrel5mw-bmodes", "iea10", "iea15", "iea22")


def _check(name: str) -> None:
    deck = load_deck(GALLERY / f"{name}.yaml")
    assert deck.mesh.auto, "the gallery ships with the automatic mesh"
    spec = to_spec(deck)
    result, _ = solve_with_estimate(spec, None, 6)
    acc = result.accuracy
    truth = converged(spec, result)
    estimated = 0
    for j, mode in enumerate(result.modes):
        t = mode.frequency_hz / truth.hz[j] - 1.0
        u = truth.uncertainty[j]
        bound, est = acc.error_bound[j], acc.error_estimate[j]
        assert abs(t) - u <= bound, (name, mode.label, t, u, bound)
        assert bound <= 10 * (abs(t) + u) + 1e-5, (name, mode.label, t, u, bound)
        if np.isfinite(est) and abs(t) > 3 * u:
            estimated += 1
            assert 1 / 3 <= est / t <= 3, (name, mode.label, t, est)
    # every mode of the first six has its signed estimate on the shipped mesh
    assert np.all(np.isfinite(acc.error_estimate)), (name, acc.notes)
    # (the BModes-convention decks know only 2L, 3F, 4F, ... that well: see the module)
    assert estimated >= 2, (name, "too few modes whose true error is known well enough")


@pytest.mark.parametrize("name", FAST)
def test_gallery_bound_and_estimate_against_the_converged_deck(name: str) -> None:
    _check(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", SLOW)
def test_gallery_bound_and_estimate_against_the_converged_deck_slow(name: str) -> None:
    _check(name)


@pytest.mark.parametrize(("name", "elements"), [("iea34", 16), ("iea34", 20), ("iea10", 20)])
def test_explicit_uniform_mesh_is_bounded_against_the_automatic_one(name: str,
                                                                    elements: int) -> None:
    # issue 22: `--elements 16` on NREL 5MW printed 1L -3.9e-3 against +6e-4 true; an explicit
    # mesh with rows inside elements has no signed estimate, and its bound holds. (IEA-10 at 20
    # elements caught the reference solved to a loose steady-state tolerance: its 1F bound
    # 9.8e-4 against a true error of 1.0e-3.)
    deck = load_deck(GALLERY / f"{name}.yaml")
    spec = to_spec(deck, elements=elements)
    result, _ = solve_with_estimate(spec, None, 6)
    acc = result.accuracy
    auto = to_spec(deck)
    fine, _ = solve_with_estimate(auto, None, 6)
    truth = converged(auto, fine)
    assert np.all(np.isnan(acc.error_estimate))
    assert acc.reference_elements == fine.elements
    for j, mode in enumerate(result.modes):
        k = next(i for i, m in enumerate(fine.modes) if m.label == mode.label)
        t = abs(mode.frequency_hz / truth.hz[k] - 1.0)
        assert t - truth.uncertainty[k] <= acc.error_bound[j] <= 10 * t + 1e-5, (mode.label, t)
