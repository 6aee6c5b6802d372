"""The error estimate of every mode (issue 16): deck mesh against its nested half, Richardson.

Glossary:
    n       number of elements; the estimate compares n with the nested n / 2
    e_est   estimated relative error (f_n - f) / f, signed; e_true the same against the truth

Sources of truth: Wright, Smith, Thresher & Wang 1982 at lambda = 12 (uniform cantilever; the
flap and lag continuum by the independent cubic-Hermite model of
`bladecli.verification.hermite`, lag = the flap problem with EI_lag minus Omega^2, converged to
~1e-8, see tests/verification/test_extrapolate.py); other blades converged by refinement (a
nested pair of fine meshes extrapolated, its own error ~(h_fine)^4, far below the coarse error).
Tolerances: the issue's acceptance band 1/3 <= e_est / e_true <= 3 (measured 0.9 to 1.5 on
Wright at 8 to 40 elements, docs/performance.md).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from bladecli.cases.accuracy import refine_to_tol, solve_with_estimate
from bladecli.model.assembly import assemble
from bladecli.model.spec import SectionTable, uniform_spec
from bladecli.solvers.eigen import modes
from bladecli.solvers.extrapolate import coarsen_mesh, extrapolated_modes, match_modes
from bladecli.units import rad_s_to_rpm
from bladecli.verification.hermite import hermite_flap_frequencies

L, MASS, EI, OMEGA = 31.623, 100.0, 1.0e8, 12.0
RPM = rad_s_to_rpm(OMEGA)


def _wright(elements: int):
    return uniform_spec(length=L, m=MASS, EIy=EI, EIz=10 * EI, GJ=1e5, EA=1e13, GA=1e13,
                        Jx=0.01, elements=elements)


@pytest.fixture(scope="module")
def wright_truth() -> dict[str, float]:
    """Frequencies, Hz, of the first six modes (1L 1F 2F 2L 3F 4F) of the continuum."""
    flap = hermite_flap_frequencies(120, length=L, mass=MASS, ei=EI, omega_rad_s=OMEGA, count=4)
    lag = np.sqrt(hermite_flap_frequencies(120, length=L, mass=MASS, ei=10 * EI,
                                           omega_rad_s=OMEGA, count=2) ** 2 - OMEGA**2)
    hz = np.concatenate([flap, lag]) / (2 * np.pi)
    return dict(zip(("1F", "2F", "3F", "4F", "1L", "2L"), hz, strict=True))


def _ratios(result, truth: dict[str, float]) -> dict[str, float]:
    """estimate / true error of every mode of the first six that has a signed estimate."""
    acc = result.accuracy
    out = {}
    for j, m in enumerate(result.modes[:6]):
        true = m.frequency_hz / truth[m.label] - 1.0
        if np.isfinite(acc.error_estimate[j]):
            out[m.label] = acc.error_estimate[j] / true
    return out


def _check_bounds(result, truth: dict[str, float]) -> None:
    """Issue 22: |true| <= error_bound <= 10 |true| + 1e-5 on every mode of the first six."""
    acc = result.accuracy
    for j, m in enumerate(result.modes[:6]):
        true = abs(m.frequency_hz / truth[m.label] - 1.0)
        assert true <= acc.error_bound[j] <= 10 * true + 1e-5, (m.label, true, acc.error_bound[j])


@pytest.mark.parametrize(("elements", "estimated"), [(8, 4), (12, 5), (20, 6)])
def test_wright_estimate_within_a_factor_three_of_the_true_error(wright_truth, elements,
                                                                 estimated) -> None:
    # the family of 8 elements has a quarter of 2: 3F and 4F are not in the asymptotic range
    # there (their observed order is not ~2) and get no signed estimate, only their bound
    result, _ = solve_with_estimate(_wright(elements), RPM, 8)
    ratios = _ratios(result, wright_truth)
    assert [m.label for m in result.modes[:6]] == ["1L", "1F", "2F", "2L", "3F", "4F"]
    assert len(ratios) >= estimated
    for label, r in ratios.items():
        assert 1 / 3 <= r <= 3, (label, r)  # measured 0.9 .. 1.5
    _check_bounds(result, wright_truth)  # measured 1.0 .. 2.2 times the true error


def test_wright_tol_1e4_gives_a_true_error_below_1e4(wright_truth) -> None:
    result = refine_to_tol(_wright(8), RPM, 6, 1e-4)
    assert result.accuracy.met
    assert result.accuracy.worst() <= 1e-4
    for m in result.modes:
        assert abs(m.frequency_hz / wright_truth[m.label] - 1.0) < 1e-4, m.label
    # the refinement solved at least two meshes: the observed order is near 2
    order = result.accuracy.observed_order
    assert order is not None and np.nanmedian(order) == pytest.approx(2.0, abs=0.5)


def _stepped(elements: int):
    """A cantilever whose outer 40% is half as stiff and light (a step in the table)."""
    base = _wright(elements)
    t = base.sections
    rows = np.array([0.0, 0.6, 0.6, 1.0])
    scale = np.array([1.0, 1.0, 0.5, 0.5])
    table = SectionTable(span=rows, m=t.m[0] * scale, Jx=np.full(4, t.Jx[0]),
                         Jy=np.full(4, t.Jy[0]), Jz=np.full(4, t.Jz[0]),
                         D=t.D[0] * scale[:, None, None], twist_deg=np.zeros(4),
                         cg=np.zeros((4, 2)))
    return dataclasses.replace(base, sections=table)


def test_stepped_blade_estimate_is_not_fooled_by_the_step() -> None:
    # counts divisible by 4 in both intervals (12 + 8, 24 + 16): the half and quarter meshes
    # are nested and similar; truth: 40, 80 and 160 elements extrapolated (sixth order). An
    # explicit 10 = 6 + 4 is not a family mesh: no signed estimate, the bound still holds
    # (against the automatic mesh). (An odd interval, 9 = 5 + 4, was measured off by up to
    # 4000x with the earlier half-mesh estimate.)
    # (the stepped blade's EA = GA = 1e12 N puts round-off of 1e-5 into 1L at 320 elements:
    # finer meshes are no better truth)
    fine = extrapolated_modes(_stepped(160), RPM, 8, elements=(40, 80, 160)).result
    truth = {m.label: m.frequency_hz for m in fine.modes}
    for n in (20, 40):
        result, _ = solve_with_estimate(_stepped(n), RPM, 8)
        ratios = _ratios(result, truth)
        assert len(ratios) >= 5, (n, ratios)
        for label, r in ratios.items():
            assert 1 / 3 <= r <= 3, (n, label, r)
        _check_bounds(result, truth)
    result, _ = solve_with_estimate(_stepped(10), RPM, 8)
    assert np.all(np.isnan(result.accuracy.error_estimate))
    _check_bounds(result, truth)


def test_repeated_pair_gets_equal_estimates() -> None:
    """EI_flap = EI_lag at rest: 1F and 1L are one repeated eigenvalue on every mesh."""
    spec = uniform_spec(length=10.0, m=10.0, EIy=1e6, EIz=1e6, GJ=1e5, Jx=0.01, Jy=0.005,
                        Jz=0.005, elements=12)
    result, _ = solve_with_estimate(spec, 0.0, 4)
    acc = result.accuracy
    j1f, j1l = (next(j for j, m in enumerate(result.modes) if m.label == lab)
                for lab in ("1F", "1L"))
    assert np.isfinite(acc.error_estimate[[j1f, j1l]]).all()
    # same eigenvalue on both meshes: same estimate to round-off of the pair (~1e-12)
    assert acc.error_estimate[j1f] == pytest.approx(acc.error_estimate[j1l], rel=1e-6)


def test_partners_follow_the_shapes_not_the_order() -> None:
    """A mode crossing between meshes: the coarse modes in another order keep their partners."""
    spec = _wright(12)
    model = assemble(spec)
    fine = modes(model, rpm=RPM, count=6)
    mesh, _ = coarsen_mesh(spec, model.mesh)
    coarse = modes(assemble(spec, mesh=mesh), rpm=RPM, count=8, refine=False)
    shuffled = dataclasses.replace(coarse, modes=coarse.modes[::-1])
    partner, mac = match_modes(fine, shuffled, spec.length)
    assert [shuffled.modes[p].label for p in partner] == [m.label for m in fine.modes]
    assert mac.min() > 0.99
    # relabel the coarse modes (a veering that swaps labels): MAC still decides
    swapped = dataclasses.replace(coarse, modes=tuple(
        dataclasses.replace(m, label={"2F": "3F", "3F": "2F"}.get(m.label, m.label))
        for m in coarse.modes))
    partner, _ = match_modes(fine, swapped, spec.length)
    assert [coarse.modes[p].label for p in partner] == [m.label for m in fine.modes]


def test_nested_half_mesh() -> None:
    spec = _stepped(9)
    model = assemble(spec)
    mesh, ratio = coarsen_mesh(spec, model.mesh)
    assert set(np.round(mesh.span, 12)) <= set(np.round(model.mesh.span, 12))
    assert 0.6 in np.round(mesh.span[0::2], 12)
    assert mesh.n_elements == 5 and sorted(ratio) == [1.0] + [2.0] * 8


@pytest.mark.slow
def test_gallery_blade_on_its_rows() -> None:
    """NREL 5MW (coned, its steady state on each mesh), 96 elements on the rows (2 per row
    interval) against 384: measured ratios 0.98 to 1.5 on the first six modes."""
    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck

    spec = dataclasses.replace(to_spec(load_deck("decks/reference/nrel5mw.yaml")),
                               align_rows=True)
    ref, _ = solve_with_estimate(dataclasses.replace(spec, elements=384), None, 8)
    truth = {m.label: fx for m, fx in zip(ref.modes, ref.accuracy.extrapolated_hz,
                                          strict=True)}
    result, _ = solve_with_estimate(dataclasses.replace(spec, elements=96), None, 8)
    for label, r in _ratios(result, truth).items():
        assert 1 / 3 <= r <= 3, (label, r)
