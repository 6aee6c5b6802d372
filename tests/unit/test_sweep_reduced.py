"""The reduced path of `blade sweep` (bladecli.cases.sweep_reduced, bladecli.solvers.family)
against the full solve of every variant (--exact), and its residual check on a family that
leaves the basis."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from bladecli.cases import sweep_reduced
from bladecli.cases.sweep import build_reference, run_sweep
from bladecli.cases.variants import (
    build_variants,
    nominal_deck,
    parse_scatter,
    parse_vary,
    samples,
)
from bladecli.deck import deck_sha256, load_deck
from bladecli.deck.convert import to_spec
from bladecli.errors import UsageError
from bladecli.model.assembly import assemble
from bladecli.solvers import eigen
from bladecli.solvers.reduced import REDUCED_RTOL

DECKS = Path(__file__).resolve().parents[2] / "decks"
TABLE1 = DECKS / "paper-table1.yaml"
ELEMENTS = 40
MATCH_RTOL = 1.0e-7
"""Issue 24: every reduced frequency within 1e-7 of the full solve (the reduced bound is 1e-8;
the full solves of one member by different double-precision methods differ by up to ~1e-8 on
this deck, measured, so the comparison cannot be tighter than about that)."""


def _sweep(tmp_path: Path, exact: bool, **kw):
    deck = load_deck(TABLE1)
    return run_sweep(deck, str(TABLE1), deck_sha256(TABLE1), tmp_path / ("x" if exact else "r"),
                     count=10, elements=ELEMENTS, estimate=False, exact=exact, **kw)


@pytest.mark.parametrize("kind", ["monte-carlo", "grid"])
def test_reduced_sweep_matches_full_at_every_member(tmp_path: Path, kind: str) -> None:
    kw = ({"scatter": parse_scatter("EIy=5%,m=2%,GJ=5%"), "sample_count": 40, "seed": 3}
          if kind == "monte-carlo" else
          {"vary": [parse_vary("EIy=0.8:1.2/5"), parse_vary("m=0.9:1.1/4")]})
    reduced, full = _sweep(tmp_path, False, **kw), _sweep(tmp_path, True, **kw)
    n = len(full.variants)
    assert reduced.reduced and not full.reduced
    assert reduced.reduced_solves + reduced.fallback_solves == n
    assert reduced.reduced_solves >= n // 2  # the path is used, not fallen back everywhere
    assert reduced.labels == full.labels
    for r, f in zip(reduced.variants, full.variants, strict=True):
        assert r.status == f.status == "ok"
        assert r.kinds == f.kinds
        assert r.variant_labels == f.variant_labels
        assert r.mode_index == f.mode_index
        fr, ff = np.array(r.frequency_hz, float), np.array(f.frequency_hz, float)
        np.testing.assert_allclose(fr, ff, rtol=MATCH_RTOL, atol=0.0)
        np.testing.assert_allclose(r.frequency_per_rev, f.frequency_per_rev, rtol=MATCH_RTOL)
        np.testing.assert_allclose(r.mac, f.mac, atol=1e-6)
    for a, b in zip(reduced.statistics, full.statistics, strict=True):
        assert a.variants == b.variants
        assert math.isclose(a.mean_hz, b.mean_hz, rel_tol=MATCH_RTOL)


def _plan(values: list[tuple[float, ...]], spec: str = "EIy=0.98:1.02/3"):
    deck = load_deck(TABLE1)
    settings = (parse_vary(spec),)
    plan = sweep_reduced.plan(deck, settings, values, 10, ELEMENTS, str(TABLE1))
    assert plan is not None
    ref = build_reference(nominal_deck(deck, settings), 10, ELEMENTS)
    return deck, settings, plan, ref


def _full(deck, settings, value: float) -> np.ndarray:
    variant = build_variants(deck, settings, [(value,)], str(TABLE1))[0].deck
    model = assemble(to_spec(variant, elements=ELEMENTS))
    return eigen.solve(model, deck.rotor.rpm * math.pi / 30.0, 14).omega2


def test_a_family_that_leaves_the_basis_is_caught_by_the_residual_check() -> None:
    """A basis built on EIy x 0.98..1.02, asked for EIy x 3 and x 0.3 (a large property
    change): the reduced eigenvalues are wrong there, and the check says so for every such
    member, while the members inside the range pass."""
    deck, settings, plan, ref = _plan([(0.98,), (1.0,), (1.02,)])
    inside, far = [(0.99,), (1.01,)], [(3.0,), (0.3,)]
    members = plan.solve(inside + far, ref.shapes, ref.M, 10)
    assert all(m is not None for m in members[:2])
    assert members[2] is None and members[3] is None
    batch = plan.family.solve(np.array(far) - 1.0, 14)
    for row, (value,) in enumerate(far):
        exact = _full(deck, settings, value)[:10]
        error = np.abs(np.sqrt(batch.omega2[row, :10] / exact) - 1.0)
        # not luck: the unchecked answer is off by far more than the accepted bound
        assert error.max() > 100 * REDUCED_RTOL
        assert np.any(batch.bound[row, :10] > REDUCED_RTOL)
    for member, (value,) in zip(members[:2], inside, strict=True):
        exact = _full(deck, settings, value)
        f = np.sqrt(exact) / (2.0 * math.pi)
        np.testing.assert_allclose(member.frequency_hz, f[list(member.index)], rtol=MATCH_RTOL)


def test_left_vectors_and_residual_norm_of_the_batched_solve() -> None:
    """The left vectors come from one real solve per member (no inverse of the eigenvector
    matrix; a complex pair among the other eigenvalues replaced by its real and imaginary
    parts) and the residual norm ||R w|| is taken block column by block column of the
    triangular R. Checked against independent recomputations on members with complex pairs
    in their small problems: t^T C = nu t^T B to round-off, and the bound equal to the one
    recomputed from the dense product R w and kappa = 1/|t^T B s|."""
    from bladecli.solvers.family import combine
    from bladecli.solvers.reduced import frequency_bound

    deck = load_deck(TABLE1)
    settings, values = samples(deck, parse_scatter("EIy=5%,m=2%,GJ=5%"), 40, 3)
    plan = sweep_reduced.plan(deck, settings, values, 10, ELEMENTS, str(TABLE1))
    assert plan is not None
    fam = plan.family
    p = np.asarray(values) - 1.0
    batch = fam.solve(p, 14)
    c = np.hstack([np.ones((p.shape[0], 1)), p])
    Bp, Cp = combine(c, fam.Br), combine(c, fam.Cr)
    every = np.linalg.eigvals(np.linalg.solve(Bp, Cp))
    assert np.any(np.abs(every.imag) > 1e-6 * np.abs(every))  # the real-arithmetic case occurs
    assert np.all(batch.real)
    nu = 1.0 / (batch.omega2 - fam.family.sigma)
    S, T = batch.s, batch.t
    for b in np.flatnonzero(batch.real):
        left = Cp[b].T @ T[b] - nu[b] * (Bp[b].T @ T[b])
        # round-off of the products: k eps times the size of the terms
        scale = np.linalg.norm(Cp[b]) + nu[b] * np.linalg.norm(Bp[b])
        assert np.all(np.linalg.norm(left, axis=0) <= 100 * S.shape[1] * 2.2e-16 * scale)
    lam = batch.omega2
    W = np.concatenate([S, *(p[:, i, None, None] * S for i in range(p.shape[1])),
                        *(-(lam - fam.family.sigma)[:, None, :] * c[:, j, None, None] * S
                          for j in fam.mass_terms)], axis=1)
    g = np.linalg.norm(np.einsum("ij,bjm->bim", fam.R, W), axis=1)
    kappa = 1.0 / np.abs(np.sum(T * (Bp @ S), axis=1))
    expected = frequency_bound(nu, kappa * nu * g, fam.family.sigma)
    ok = batch.real[:, None] & np.isfinite(batch.bound)
    # the two sums of the same products differ by their round-off, L eps || |R| |w| ||,
    # mapped to the bound by its derivative in g, kappa nu / (nu^2 lambda) / 2
    size = np.linalg.norm(np.einsum("ij,bjm->bim", np.abs(fam.R), np.abs(W)), axis=1)
    slack = W.shape[1] * 2.2e-16 * size * kappa / (nu * lam)
    assert np.all(np.abs(batch.bound - expected)[ok] <= 2 * slack[ok] + 1e-12 * expected[ok])


@pytest.mark.parametrize("step", [0.5, 2.0])
def test_bound_covers_the_error_of_the_affine_model(step: float) -> None:
    """Outside the basis's range, where the reduced error is well above the round-off of any
    reference, the error against a dense solve of the same affine pencil is within the margin
    the acceptance keeps: the bound is first order (the left Ritz vector stands in for the
    left eigenvector) and was measured 2.5x and 4.1x below the error here, so members are
    accepted at a bound of 1e-8 for a target of 1e-7."""
    import scipy.linalg as la

    _, _, plan, _ = _plan([(0.98,), (1.0,), (1.02,)])
    fam = plan.family.family
    p = np.array([[step]])
    batch = plan.family.solve(p, 14)
    K = (fam.K[0] + step * fam.K[1]).toarray()
    M = (fam.M[0] + step * fam.M[1]).toarray()
    nu = la.eigvals(np.linalg.solve(K - fam.sigma * M, M))
    lam = fam.sigma + 1.0 / np.sort(nu.real)[::-1][:10]
    error = np.abs(np.sqrt(batch.omega2[0, :10] / lam) - 1.0)
    roundoff = 2.0e-8  # dense solves of one member differ by up to ~1e-8 (measured)
    seen = error > 10 * roundoff
    assert np.any(seen)
    assert np.all(error[seen] <= MATCH_RTOL / REDUCED_RTOL * batch.bound[0, :10][seen])


def test_invalid_variant_is_reported_as_before(tmp_path: Path) -> None:
    """A corner of the family that is not a valid deck: every variant is validated as on the
    full path, and the error names the same variant and field."""
    kw = {"vary": [parse_vary("EIy=-1:1/3")]}
    messages = []
    for exact in (False, True):
        with pytest.raises(UsageError) as info:
            _sweep(tmp_path, exact, **kw)
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("variant 0 (EIy x -1)")


def test_not_applicable_keeps_the_full_path(tmp_path: Path) -> None:
    """A twist (not a section-property factor) and the error bound (its half and quarter
    meshes) keep every variant's full solve."""
    twist = _sweep(tmp_path, False, vary=[parse_vary("twist=0:10/2")])
    assert not twist.reduced and twist.reduced_solves == 0
    deck = load_deck(TABLE1)
    est = run_sweep(deck, str(TABLE1), deck_sha256(TABLE1), tmp_path / "e", count=4,
                    elements=ELEMENTS, vary=[parse_vary("EIy=0.9,1.1")], estimate=True)
    assert not est.reduced and all(v.error_bound for v in est.variants)
