"""The TM-4760 blade (Wilkie, Mirick & Langston 1997) against MBDyn's beam3 fan plot.

Reference: P. Masarati's MBDyn model of the NASTRAN deck of NASA TM-4760
(zanoni-mbdyn/MBDyn, tests/rbk/tm4760/README, beam3 table), transcribed in
../shared/guide/reference-data.md section 2.3; Table 1(a) of the TM in section 2.1; the rigid
hinge moments of section 2.4. The measured table and its discussion: docs/fanplot.md.

Glossary:
    w      weight per length, lb/in (the table's "section mass"); NSI its polar moment, lb in^2/in
    e      centre-of-mass offset forward of the elastic axis, in
    I_z    mass moment of the blade about the lag hinge, kg m^2
    c      MBDyn's lag damper (the CELAS2 GE field 980 read as lbm in^2/s per rad/s)

The MBDyn table has two decimals, so every comparison allows 0.006 Hz on top of a relative
tolerance stated per mode.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.results import FanPlotResult
from bladecli.solvers import eigen
from bladecli.solvers.sweep import LINE_RTOL, fan_plot
from bladecli.verification import data

DECK = Path(__file__).resolve().parents[2] / "decks" / "tm4760.yaml"

# Table 1(a) as in the NASTRAN deck: r_in, A in^2, I chordwise in^4, I flapwise in^4, J in^4,
# w lb/in, NSI lb in^2/in, e in (forward of the elastic axis)
TABLE_1A = [
    (3.00, 5.50, 0.5000, 0.5000, 0.2632, 0.4251, 0.2200, 0.0),
    (6.87, 0.371, 0.1500, 0.0500, 0.1316, 0.1938, 0.04826, 0.0),
    (8.87, 0.371, 0.0250, 0.0040, 0.0105, 0.04086, 0.02505, 0.0),
    (10.625, 0.371, 0.0250, 0.0040, 0.0105, 0.15113, 0.05671, 0.0),
    (12.50, 0.377, 0.0355, 0.00394, 0.0394, 0.14048, 0.05559, 0.0),
    (13.00, 0.386, 0.0252, 0.00249, 0.00976, 0.03134, 0.02779, 0.0),
    (15.375, 0.339, 0.0252, 0.00249, 0.00976, 0.04376, 0.02961, 0.0),
    (17.85, 0.278, 0.03040, 0.00231, 0.00674, 0.04123, 0.02888, 0.0),
    (23.75, 0.249, 0.02636, 0.00181, 0.00565, 0.0400, 0.02810, 0.0),
    (28.25, 0.224, 0.02447, 0.00151, 0.00485, 0.03903, 0.02756, 0.0),
    (51.00, 0.247, 0.02447, 0.00151, 0.00485, 0.03903, 0.02756, 0.0),
    (52.75, 0.279, 0.02448, 0.00160, 0.00502, 0.04125, 0.02826, 0.0),
    (53.00, 0.305, 0.0500, 0.00500, 0.01435, 0.07867, 0.03984, -0.106),
    (54.00, 0.099, 0.0400, 0.00400, 0.01148, 0.0607, 0.03563, -0.170),
    (54.25, 0.05, 0.0050, 0.00050, 0.01435, 0.01101, 0.004401, -0.940),
]
R_HINGE_IN, R_TIP_IN = 3.0, 55.0

# MBDyn beam3 (Hz) and our labels of its columns: one copy, in the package
MBDYN = data.MBDYN
LABELS = data.MBDYN_LABELS
ROUNDING_HZ = data.MBDYN_ROUNDING_HZ

# Relative tolerance per mode for the shipped deck, and why:
TOL_DECK = {
    "1L": 5e-3,  # rigid lag; reference-data 2.4's hinge moments give MBDyn's column to 0.01 Hz
    "1F": 3e-3,  # rigid flap, same
    "2F": 2e-3,  # elastic flap: lumping differs (MBDyn: half-segment bodies, massless beam3
    "3F": 2e-3,  # midpoints); measured <= 0.12%
    "4F": 3.5e-3,  # measured <= 0.26%, the shortest wave, most sensitive to lumping
    "2L": 6e-3,  # measured -0.47%: the deck keeps the section's lag rotary inertia Jz = Jx,
    #              MBDyn's bodies have none (0.03% when Jy = Jz = 0, below)
    "1T": 6e-3,  # measured +0.50% at 660 RPM: the propeller moment MBDyn omits (checked below)
}
TOL_MBDYN_INERTIA = 2.5e-3  # deck with Jy = Jz = 0 like MBDyn's bodies: lumping only


def _no_section_inertia(deck_spec):
    """The deck with Jy = Jz = 0 in every row."""
    t = deck_spec.sections
    return dataclasses.replace(deck_spec,
                               sections=dataclasses.replace(t, Jy=0.0 * t.Jy, Jz=0.0 * t.Jz))


def _sweep(deck_spec) -> FanPlotResult:
    rpm = np.arange(0.0, 661.0, 10.0)
    return fan_plot(assemble(deck_spec), rpm, count=7)


@pytest.fixture(scope="module")
def spec():
    return to_spec(load_deck(DECK))


@pytest.fixture(scope="module")
def shipped(spec) -> FanPlotResult:
    return _sweep(spec)


@pytest.fixture(scope="module")
def mbdyn_inertia(spec) -> FanPlotResult:
    """The deck with Jy = Jz = 0 in every row: no section rotary inertia, no propeller moment."""
    return _sweep(_no_section_inertia(spec))


def test_deck_is_table_1a_in_si(spec) -> None:
    """Every row of the deck against Table 1(a) converted here by an independent route: mass
    through lbm (1 lb of weight is 1 lbm, 0.45359237 kg) instead of dividing by g = 386.09 in/s^2
    as the deck does; the two differ by 386.09/386.0886 - 1 = 4e-6, and the deck rounds to six
    digits, hence rtol 1e-5. E = 1e7 psi, G = E/2.6, Jx = NSI + w e^2 (inertia about the centre
    of mass moved to the elastic axis)."""
    inch, lbm = 0.0254, 0.45359237
    E = 1.0e7 * 4.4482216152605 / inch**2
    G = E / 2.6
    t = spec.sections
    assert t.rows == 2 * len(TABLE_1A)
    for i, (r, A, Ic, If, J, w, nsi, e) in enumerate(TABLE_1A):
        r_end = TABLE_1A[i + 1][0] if i + 1 < len(TABLE_1A) else R_TIP_IN
        spans = ((r - R_HINGE_IN) / 52.0, (r_end - R_HINGE_IN) / 52.0)
        m = w * lbm / inch
        jx = nsi * lbm * inch + m * (e * inch) ** 2
        for k, span in zip((2 * i, 2 * i + 1), spans, strict=True):
            assert t.span[k] == pytest.approx(span, abs=1e-9)
            D = t.D[k]
            got = (t.m[k], t.Jx[k], t.Jz[k], D[0, 0], D[1, 1], D[2, 2], D[3, 3], D[4, 4],
                   D[5, 5], t.cg[k, 0])
            want = (m, jx, jx, E * A * inch**2, G * A * inch**2, G * A * inch**2,
                    G * J * inch**4, E * If * inch**4, E * Ic * inch**4, e * inch)
            np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-12, err_msg=f"row {k}")
            assert t.Jy[k] == 0.0 and t.cg[k, 1] == 0.0
    assert spec.root_radius == pytest.approx(R_HINGE_IN * inch)
    assert spec.radius == pytest.approx(R_TIP_IN * inch)
    assert spec.rpm == 660.0
    assert spec.root_springs[5] == pytest.approx(464.0 * lbm * inch**2, rel=1e-6)
    # total weight 4.13 lb (reference-data 2.1, summed from the NASTRAN deck)
    total = sum(b.m for b in assemble(spec).bodies)
    assert total == pytest.approx(4.13 * lbm, abs=0.006 * lbm)


@pytest.mark.parametrize("rpm", sorted(MBDYN))
def test_fan_plot_against_mbdyn_beam3(shipped: FanPlotResult, rpm: int) -> None:
    """The shipped deck, one sweep 0-660 RPM, against MBDyn mode by mode (TOL_DECK)."""
    i = int(np.flatnonzero(shipped.rpm == rpm)[0])
    for label, ref in zip(LABELS, MBDYN[rpm], strict=True):
        if rpm == 0 and label == "1L":
            continue  # damped in MBDyn, see test_rigid_lag_at_rest
        ours = shipped.by_label(label).frequency_hz[i]
        assert abs(ours - ref) <= TOL_DECK[label] * ref + ROUNDING_HZ, (label, rpm, ours, ref)


@pytest.mark.parametrize("rpm", sorted(MBDYN))
def test_with_mbdyn_inertia_every_mode_within_lumping(mbdyn_inertia: FanPlotResult,
                                                      rpm: int) -> None:
    """With Jy = Jz = 0 (MBDyn's bodies carry only Jp about x) the lag and torsion differences
    vanish too: every mode within 0.25%, what remains is the different mass lumping."""
    i = int(np.flatnonzero(mbdyn_inertia.rpm == rpm)[0])
    for label, ref in zip(LABELS, MBDYN[rpm], strict=True):
        if rpm == 0 and label == "1L":
            continue
        ours = mbdyn_inertia.by_label(label).frequency_hz[i]
        assert abs(ours - ref) <= TOL_MBDYN_INERTIA * ref + ROUNDING_HZ, (label, rpm, ours)


def _polished_torsion(spec, fan: FanPlotResult) -> tuple[np.ndarray, np.ndarray]:
    """omega^2 of 1T at every sweep speed, polished, and an estimate of its error, (rad/s)^2.

    The fan plot's eigenvalues are not polished: ~5e-9 relative for 1T here, 2e-3 (rad/s)^2,
    as large as the propeller moment's Omega^2 = 1.1 (rad/s)^2 at 10 RPM times the 1e-3 margin
    of the ratio below. So 1T is followed by Newton continuation from the fan plot's mode at
    the labelling speed (`eigen.newton_pairs`: residuals in extended precision), speed by
    speed. Its error is estimated by one more Newton pass from the converged pair: Newton
    converges quadratically, so what a further pass changes is the error of the first (down to
    the rounding of the extended-precision residual, which the further pass sees as a
    correction of its size), and at least one rounding unit of omega^2.

    Returns:
        (n_rpm,) omega^2 and (n_rpm,) its estimated error.
    """
    model = assemble(spec)
    mode = fan.reference.by_label("1T")
    start = int(np.flatnonzero(fan.rpm == fan.label_rpm)[0])
    lam = np.zeros(fan.rpm.size)
    err = np.zeros(fan.rpm.size)
    for path in (range(start, -1, -1), range(start + 1, fan.rpm.size)):
        lj, x = mode.omega_squared, model.coordinates(mode.shape.ravel()[model.free])
        for i in path:
            K = model.stiffness(fan.rpm[i] * np.pi / 30.0)
            l1, X1, ok1 = eigen.newton_pairs(K, model.M, np.array([lj]), x[:, None])
            l2, _, ok2 = eigen.newton_pairs(K, model.M, l1, X1)
            assert ok1[0] and ok2[0], fan.rpm[i]
            lj, x = float(l1[0]), X1[:, 0]
            lam[i] = lj
            err[i] = abs(float(l2[0]) - lj) + np.finfo(float).eps * abs(lj)
    # the continuation followed the fan plot's 1T: the two agree to the sweep's accuracy
    f = np.sqrt(lam) / (2.0 * np.pi)
    assert np.all(np.abs(fan.by_label("1T").frequency_hz - f) <= LINE_RTOL * f)
    return lam, err


def test_propeller_moment_explains_the_torsion_difference(spec, shipped: FanPlotResult,
                                                          mbdyn_inertia: FanPlotResult) -> None:
    """Rigid-section closed form (reference-data 4): the propeller moment adds
    Omega^2 (Jz - Jy)/Jx = Omega^2 to omega_T^2, i.e. 1 to nu_T^2. The deck's 1T minus the
    Jy = Jz = 0 run's must be that, up to the few percent of flap in this mode (cg offsets at
    the tip couple them): (omega_T^2 - omega_T0^2) / Omega^2 in [0.9, 1.0], widened at each
    speed by the error of the difference (the two eigenvalues' errors over Omega^2; 3e-10 at
    10 RPM with polished eigenvalues, see `_polished_torsion`)."""
    lam, err = _polished_torsion(spec, shipped)
    lam0, err0 = _polished_torsion(_no_section_inertia(spec), mbdyn_inertia)
    omega2 = (shipped.rpm[1:] * np.pi / 30.0) ** 2
    ratio = (lam - lam0)[1:] / omega2
    e = (err + err0)[1:] / omega2
    assert np.all((ratio > 0.9 - e) & (ratio < 1.0 + e)), (ratio, e)


def test_rigid_lag_at_rest(spec, shipped: FanPlotResult) -> None:
    """At 0 RPM the rigid lag mode is the lag spring on the blade's inertia about the hinge,
    omega^2 = K/I_z. I_z from reference-data 2.4 (1931.6 lb in^2, from the deck's mass table)
    must match our lumped model (0.3%: section Jz adds 0.08%), and K = 464 lbm in^2/s^2 gives
    0.078 Hz. MBDyn's 0.07 Hz is the damped frequency: its hinge also has the 980 lbm in^2/s
    damper, zeta = c / (2 I_z omega) = 0.52 at rest, f_d = f sqrt(1 - zeta^2) = 0.067 Hz."""
    inch, lbm = 0.0254, 0.45359237
    model = assemble(spec)
    I_z = sum(b.m * x**2 + b.J[2, 2] for b, x in zip(model.bodies, model.mesh.x, strict=True))
    assert I_z == pytest.approx(1931.6 * lbm * inch**2, rel=3e-3)
    f = shipped.by_label("1L").frequency_hz[0]
    K = spec.root_springs[5]
    assert 2 * np.pi * f == pytest.approx(np.sqrt(K / I_z), rel=1e-3)
    c = 980.0 * lbm * inch**2
    zeta = c / (2 * I_z * 2 * np.pi * f)
    assert f * np.sqrt(1 - zeta**2) == pytest.approx(MBDYN[0][0], abs=ROUNDING_HZ)
