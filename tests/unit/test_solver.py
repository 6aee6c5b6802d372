"""Eigen-solver behaviour: dense and sparse agree, divergence is flagged, twist rotates axes."""

from __future__ import annotations

import numpy as np
import pytest

from bladecli.model.assembly import assemble
from bladecli.model.spec import uniform_spec
from bladecli.solvers.eigen import modes


def test_dense_and_sparse_agree() -> None:
    spec = uniform_spec(length=5.0, root_radius=0.2, m=11.0, EIy=1e4, EIz=13e6, GJ=3e4,
                        EA=1e10, GA=1e10, Jx=0.08, root="articulated", elements=30, rpm=387.0)
    model = assemble(spec)
    d = modes(model, count=8, method="dense")
    s = modes(model, count=8, method="sparse")
    assert d.solver == "dense" and s.solver == "sparse"
    np.testing.assert_allclose(d.frequencies_hz, s.frequencies_hz, rtol=1e-9)
    assert [m.label for m in d.modes] == [m.label for m in s.modes]
    for a, b in zip(d.modes, s.modes, strict=True):
        mac = abs(np.vdot(a.shape.ravel(), b.shape.ravel())) ** 2 / (
            np.vdot(a.shape.ravel(), a.shape.ravel()) * np.vdot(b.shape.ravel(), b.shape.ravel())
        )
        assert mac > 0.999999


def test_divergent_torsion_is_flagged() -> None:
    """Jy > Jz: the propeller moment destabilises torsion.

    omega^2 = omega0^2 - Omega^2 (Jy - Jz) / Jx < 0 is reported as a divergent mode.
    """
    L, GJ, Jx, Jy, Jz = 5.0, 10.0, 0.1, 0.09, 0.01
    spec = uniform_spec(length=L, m=10.0, EIy=1e7, EIz=1e8, GJ=GJ, Jx=Jx, Jy=Jy, Jz=Jz,
                        elements=20)
    omega = 300 * np.pi / 30
    r = modes(assemble(spec), rpm=300.0, count=2)
    first = r.modes[0]
    expected = (np.pi / (2 * L)) ** 2 * GJ / Jx - omega**2 * (Jy - Jz) / Jx
    assert not first.stable and first.frequency_hz == 0.0
    assert first.omega_squared == pytest.approx(expected, rel=1e-3)


def test_constant_twist_of_90_degrees_swaps_flap_and_lag() -> None:
    """At rest, turning every section's principal axes by 90 deg exchanges EIy and EIz."""
    base = {"length": 4.0, "m": 3.0, "GJ": 1e9, "Jx": 1e-8, "elements": 16}
    a = modes(assemble(uniform_spec(EIy=2e4, EIz=7e4, **base)), rpm=0.0, count=6)
    b = modes(assemble(uniform_spec(EIy=7e4, EIz=2e4, twist_deg=90.0, **base)), rpm=0.0,
              count=6)
    # Jx = 1e-8 makes this the worst-conditioned case of the suite: agreement to ~1e-8
    np.testing.assert_allclose(a.frequencies_hz, b.frequencies_hz, rtol=1e-7)
    assert [m.kind for m in a.modes] == [m.kind for m in b.modes]


def test_a_cantilever_never_reports_a_rigid_mode_on_fine_meshes() -> None:
    """The 0 Hz floor scales with the shift, which grows with the mesh as EA / (m h^2): on
    pyBModes' NREL 5MW deck (EA = 1e6 EI) it passed 1F's and 1L's omega^2 near 1000 elements,
    and both were reported as 0 Hz. A cantilever has no rigid mode: at 1000 elements 1F and 1L
    must stay within 1e-3 of their 200-element values (the mesh changes them by ~1e-5 and the
    round-off of this stiff deck, measured, by up to 4e-5; the bug's error was 100%)."""
    from pathlib import Path

    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck

    deck = load_deck(Path(__file__).resolve().parents[2] / "decks" / "reference"
                     / "nrel5mw-bmodes.yaml")
    coarse, fine = (modes(assemble(to_spec(deck, elements=n)), count=2) for n in (200, 1000))
    assert [m.label for m in fine.modes] == ["1F", "1L"]
    np.testing.assert_allclose(fine.frequencies_hz, coarse.frequencies_hz, rtol=1e-3)


@pytest.mark.slow
def test_a_cantilever_never_reports_a_rigid_complex_mode_on_fine_meshes() -> None:
    """The complex modes had the same floor, on |s|: with Coriolis forces the NREL 5MW deck at
    1000 elements reported 1F, 1L and 2F as 0 Hz. Tolerance as for the normal modes (Coriolis
    moves these by ~1e-4). Slow: the complex solve of 24000 unknowns takes ~30 s."""
    from pathlib import Path

    from bladecli.cases.runner import run_modes
    from bladecli.deck.load import load_deck

    deck = load_deck(Path(__file__).resolve().parents[2] / "decks" / "reference"
                     / "nrel5mw-bmodes.yaml")
    coarse, fine = (run_modes(deck, count=3, elements=n, coriolis=True) for n in (200, 1000))
    assert [m.label for m in fine.modes] == ["1F", "1L", "2F"]
    np.testing.assert_allclose([m.frequency_hz for m in fine.modes],
                               [m.frequency_hz for m in coarse.modes], rtol=1e-3)


def test_a_nearly_torsion_free_blade_has_finite_normalised_shapes(tmp_path) -> None:
    """GJ = 1e-300 on the paper's Table 1 deck (the fuzz test's special number): the torsion
    modes sit at 1/rev (the propeller moment alone), a cluster whose Newton polish on a nearly
    singular K - lam M gave shapes near the floating-point limit, and x^T M x overflowed (a
    numpy warning). The shapes must come out finite and mass-normalised, silently."""
    import warnings
    from pathlib import Path

    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck

    text = (Path(__file__).resolve().parents[2] / "decks" / "paper-table1.yaml").read_text()
    assert "GJ: 3.0e4 " in text
    deck_file = tmp_path / "gj.yaml"
    deck_file.write_text(text.replace("GJ: 3.0e4 ", "GJ: 1e-300 "))
    spec = to_spec(load_deck(deck_file))
    model = assemble(spec)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        r = modes(model, rpm=spec.rpm, count=10)
    torsion = [m for m in r.modes if m.kind == "torsion"]
    assert torsion
    for m in torsion:
        x = model.coordinates(m.complex_shape.reshape(-1)[model.free].real)
        assert np.all(np.isfinite(x))
        assert float(x @ (model.M @ x)) == pytest.approx(1.0, rel=1e-12)
