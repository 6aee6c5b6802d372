"""Tailoring by continuation (paper eq. 45-53, Table 2, Figure 5).

Glossary: K the coupling D45 = D54 (N m^2); q_i = Delta p_i / p_ref,i the scaled changes of the
free parameters m, EIy, Jx, GJ; A~ the scaled sensitivity matrix d omega / d q; b = d omega / dK.

References: the paper's Table 2 (initial, Delta p = 0 and minimum-norm frequencies in /rev at
K = 0.4 GJ) and its statement that the minimum-norm design keeps the initial frequencies. The
tolerance on the paper's numbers is 0.1/rev: our initial design already differs from the
paper's by up to 0.09/rev (3F), explained in docs/verification.md; the *changes* caused by the
coupling are compared to 0.025/rev.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.solvers.continuation import Tailor, integrate_eq53, parse_kmax, tailor_path

DECK = Path(__file__).resolve().parents[2] / "decks" / "paper-table1.yaml"
PAPER = {  # Table 2: initial, Delta p = 0, minimum norm (/rev)
    "1L": (0.20, 0.20, 0.20),
    "1F": (1.02, 1.02, 1.02),
    "2F": (2.58, 2.55, 2.58),
    "3F": (4.44, 4.25, 4.44),
    "1T": (4.77, 4.64, 4.77),
}


@pytest.fixture(scope="module")
def problem() -> Tailor:
    return Tailor(to_spec(load_deck(DECK)))


@pytest.fixture(scope="module")
def path(problem: Tailor):
    return tailor_path(problem, parse_kmax("0.4GJ", problem.spec, problem.vary), steps=10)


def test_table2(path) -> None:
    assert path.complete, path.reason
    rows = {r.label: r for r in path.table}
    assert list(rows) == list(PAPER)
    for label, (ini, unch, _) in PAPER.items():
        r = rows[label]
        assert r.initial == pytest.approx(ini, abs=0.1)
        assert r.unchanged == pytest.approx(unch, abs=0.1)
        # the change the coupling causes when nothing is re-tuned
        assert r.unchanged - r.initial == pytest.approx(unch - ini, abs=0.025)
        if label in path.keep:
            assert r.min_norm == pytest.approx(r.initial, rel=1e-8)
        else:  # the rigid modes hardly move (the paper's argument for leaving them out)
            assert r.min_norm == pytest.approx(r.initial, abs=0.002)


def test_kept_frequencies_at_every_accepted_point(path) -> None:
    assert len(path.path) >= 5
    for pt in path.path:
        assert pt.drift <= 1e-8
        assert pt.mac > 0.9
    assert pytest.approx(0.4 * path.gj_ref) == path.path[-1].K


def test_exact_path_is_ill_conditioned_and_says_so(path) -> None:
    """The paper's problem, held exactly: m down and EIy up by similar amounts, as in Figure 5,
    but Jx and GJ down (docs/tailoring.md, "Figure 5"). The reason is measured and reported:
    uniform m and EIy move the flap frequencies through EIy/m only, so A~ is nearly singular
    (smallest / largest singular value about 2e-4) and its weak direction mixes 2F and 3F."""
    q = dict(zip(path.free, path.path[-1].delta_rel, strict=True))
    assert q["m"] < -0.1 and q["EIy"] > 0.1
    assert abs(q["m"]) == pytest.approx(abs(q["EIy"]), rel=0.3)
    worst = min(pt.conditioning for pt in path.path)
    assert 1e-5 < worst < 1e-3
    assert all(pt.rank == 3 for pt in path.path)
    assert len(path.warnings) == 1
    assert "2F and 3F" in path.warnings[0] and "--rcond" in path.warnings[0]


def _figure5_signs(q: dict[str, float]) -> None:
    """Figure 5: the mass goes down, EIy, Jx and GJ go up, m and EIy moving more than Jx, GJ."""
    mass = [v for k, v in q.items() if k.startswith("m")]
    assert all(v < -0.05 for v in mass), q
    assert q["EIy"] > 0.05 and q["Jx"] > 0.0 and q["GJ"] > 0.0, q
    assert min(abs(v) for v in (*mass, q["EIy"])) > 2.0 * max(q["Jx"], q["GJ"]), q


@pytest.fixture(scope="module")
def truncated() -> tuple[Tailor, object]:
    t = Tailor(to_spec(load_deck(DECK)), rcond=1e-3)
    return t, tailor_path(t, parse_kmax("0.4GJ", t.spec, t.vary), steps=10)


def test_figure5_with_truncated_pseudo_inverse(truncated) -> None:
    """--rcond 1e-3 drops the weak direction of A~ (one of three): Figure 5's signs, and the
    kept frequencies stay at Table 2's minimum-norm values to its two decimals."""
    t, res = truncated
    assert res.complete, res.reason
    assert res.rcond == 1e-3 and not res.warnings
    assert all(pt.rank == 2 for pt in res.path[1:])
    _figure5_signs(dict(zip(res.free, res.path[-1].delta_rel, strict=True)))
    for row in res.table:
        if row.label in res.keep:
            assert row.min_norm == pytest.approx(row.initial, abs=0.003), row
    # the retained part of the residual is held to the corrector tolerance at every point
    for pt in res.path[1:]:
        state = t.evaluate(pt.K, np.asarray(pt.delta_rel), t.start, warm=False)
        r = t.kept_omega(state) - t.target
        _, Uk = t.min_norm(t.scaled_sensitivities(state), r)
        assert np.max(np.abs(Uk @ (Uk.T @ r)) / t.target) <= 1e-8
        assert 1e-6 < pt.drift < 2e-3  # the dropped part: measured, not hidden


def test_truncation_does_not_depend_on_the_cutoff(truncated) -> None:
    """The singular values of A~ are about 133, 18 and 0.04 rad/s: any cutoff between their
    ratios drops the same direction, so 1e-2 and 1e-3 give the same path."""
    _, res = truncated
    t = Tailor(to_spec(load_deck(DECK)), rcond=1e-2)
    other = tailor_path(t, parse_kmax("0.4GJ", t.spec, t.vary), steps=10)
    assert np.allclose(other.path[-1].delta_rel, res.path[-1].delta_rel, atol=1e-6)


def test_figure5_with_mass_in_two_span_halves() -> None:
    """A well-posed formulation of the same problem: the mass free in two span halves separates
    2F from 3F (singular-value ratio 4e-2 instead of 2e-4). Held exactly, every sign and the
    ordering of Figure 5 follow."""
    t = Tailor(to_spec(load_deck(DECK)), free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    res = tailor_path(t, parse_kmax("0.4GJ", t.spec, t.vary), steps=10)
    assert res.complete, res.reason
    assert not res.warnings
    assert min(pt.conditioning for pt in res.path) > 1e-2
    assert max(pt.drift for pt in res.path) <= 1e-8
    _figure5_signs(dict(zip(res.free, res.path[-1].delta_rel, strict=True)))
    assert all(row.min_norm == pytest.approx(row.initial, rel=1e-8)
               for row in res.table if row.label in res.keep)


@pytest.mark.parametrize("rcond", [-1e-3, 1.0, float("nan")])
def test_rcond_out_of_range(rcond: float) -> None:
    from bladecli.errors import SelectionError

    with pytest.raises(SelectionError, match="rcond"):
        Tailor(to_spec(load_deck(DECK)), rcond=rcond)


def test_frequencies_even_in_K_at_zero(problem: Tailor) -> None:
    """d omega / dK = 0 at K = 0 (the model is symmetric under rx -> -rx, K -> -K)."""
    S = problem.sensitivities(problem.start, (problem.vary, *problem.free))
    scale = np.abs(S[:, 1:] * problem.p_ref).max()
    assert np.abs(S[:, 0]).max() * 0.4 * 3e4 < 1e-9 * scale


def test_predictor_against_finite_difference(problem: Tailor, path) -> None:
    """Eq. 53 at an interior point (K ~ 0.2 GJ) against central differences of min-norm
    corrections at K +- h from the same point."""
    ks = np.array([pt.K for pt in path.path])
    i = int(np.argmin(np.abs(ks - 0.2 * path.gj_ref)))
    pt = path.path[i]
    state = problem.evaluate(pt.K, np.asarray(pt.delta_rel), problem.start, warm=False)
    dq, At = problem.tangent(state)
    errs = []
    for h in (2e-3 * path.gj_ref, 1e-3 * path.gj_ref):
        plus, _ = problem.correct(pt.K + h, state.q, state, At, 1e-11, 12)
        minus, _ = problem.correct(pt.K - h, state.q, state, At, 1e-11, 12)
        errs.append(np.abs((plus.q - minus.q) / (2 * h) / dq - 1.0).max())
    # central differences converge to eq. 53 at second order (measured 2.2e-4 -> 5.5e-5)
    assert errs[1] < 1e-4
    assert 3.0 < errs[0] / errs[1] < 5.0


def test_affine_design_equals_reassembled(problem: Tailor) -> None:
    q = np.array([-0.2, 0.3, 0.1, -0.05])
    K = 0.25 * 3e4
    a = problem.model_at(K, q)
    b = assemble(problem.design(K, q), mesh=problem.mesh)
    for name in ("M", "K0", "K2"):
        A, B = getattr(a, name), getattr(b, name)
        assert abs(A - B).max() <= 1e-12 * abs(B).max(), name


def test_affine_sections_equal_the_design_table() -> None:
    """The guard rails read m, Jx and D of a design from an affine form; it must be the table
    `design` builds, also for span ranges (steps) and a coupling on part of the span."""
    from bladecli.model.sections import interpolate_rows, interpolation_weights

    spec = to_spec(load_deck(DECK))
    t = Tailor(spec, vary="D45@0.1:0.9", free="m@0:0.5,m@0.5:1,EIy@0.2:0.6,Jx,GJ")
    q = np.array([-0.2, 0.1, 0.3, -0.1, 0.05])
    K = 0.3 * 3e4
    aff = t._sections
    d = np.concatenate([[K], q * t.p_ref])
    mj = aff.base_mj + np.tensordot(d, aff.slope_mj, axes=1)
    D = aff.base_D + np.tensordot(d, aff.slope_D, axes=1)
    table = t.design(K, q).sections
    wts = interpolation_weights(table, aff.span, aff.side)
    assert np.allclose(mj[0], interpolate_rows(table.m, wts), rtol=1e-12, atol=0)
    assert np.allclose(mj[1], interpolate_rows(table.Jx, wts), rtol=1e-12, atol=0)
    assert np.allclose(D, interpolate_rows(table.D, wts), rtol=1e-12, atol=1e-6)
    # every row of the design's own table is among the sampled stations
    assert set(np.round(table.span, 12)) <= set(np.round(aff.span, 12))
    # the steps are sampled on both sides: m differs across 0.5 by the two changes
    i = np.flatnonzero(aff.span == 0.5)
    assert i.size == 2 and mj[0][i[1]] - mj[0][i[0]] == pytest.approx((0.1 + 0.2) * 11.0)


def test_non_physical_designs_stop_the_path() -> None:
    """Guard rails: the path stops, incomplete, with the accepted points so far."""
    spec = to_spec(load_deck(DECK))
    # only m free to keep 2F: the mass is driven to zero
    res = tailor_path(Tailor(spec, free="m", keep="2F"), 0.7 * 3e4, steps=6)
    assert not res.complete and "mass per length" in (res.reason or "")
    # only Jx free to keep 1T: D stays, K passes sqrt(GJ EIy) = 0.577 GJ: D indefinite
    res = tailor_path(Tailor(spec, free="Jx", keep="1T"), 0.7 * 3e4, steps=6)
    assert not res.complete and "positive definite" in (res.reason or ""), res.reason
    for r in (res,):
        assert len(r.path) >= 2
        assert all(pt.drift <= 1e-8 for pt in r.path)


def test_too_few_free_parameters_is_singular() -> None:
    t = Tailor(to_spec(load_deck(DECK)), free="GJ", keep="2F,3F")
    res = tailor_path(t, 0.2 * 3e4, steps=4)
    assert not res.complete
    assert "singular" in (res.reason or "")


def test_path_accuracy_against_an_independent_integration_of_eq53() -> None:
    """The corrector keeps the frequencies; where the path is along the designs that keep them
    is decided by the integration of eq. 53. Its error at the end is about ``path_tol`` (in
    Delta p / p_ref): measured 4.9e-4 at the default 1e-3 and 6.4e-5 at 1e-4."""
    spec = to_spec(load_deck(DECK))
    t = Tailor(spec, free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    kmax = parse_kmax("0.4GJ", spec, t.vary)
    ref, _ = integrate_eq53(t, kmax)  # scipy's DOP853, rtol 1e-10, no corrector
    errs = {}
    for path_tol in (1e-3, 1e-4):
        res = tailor_path(t, kmax, path_tol=path_tol)
        assert res.complete and res.path_tol == path_tol
        errs[path_tol] = float(np.max(np.abs(np.asarray(res.path[-1].delta_rel) - ref)))
    assert errs[1e-3] < 1e-3
    assert errs[1e-4] < 1.5e-4
    assert errs[1e-4] < 0.3 * errs[1e-3]


def test_path_tol_out_of_range() -> None:
    from bladecli.errors import SelectionError

    t = Tailor(to_spec(load_deck(DECK)))
    for bad in (0.0, -1e-3, 1.0, float("nan")):
        with pytest.raises(SelectionError, match="path-tol"):
            tailor_path(t, 3000.0, path_tol=bad)
