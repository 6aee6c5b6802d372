"""Refinement converges on stiff articulated blades (issue 22 item 3).

Glossary: m mass per length (kg/m), L blade length (m), W rotor speed (rad/s), I = m L^3 / 3
the blade's flap/lag inertia about the hinges at the rotation axis (root_radius 0), k_b, k_z
the flap and lag hinge springs (N m/rad), b_p the precone, b0 the steady coning.

Source (closed forms of a rigid blade on hinge springs, `bladecli.verification.problems.
coned_hinge_closed_form` with e = 0): w_b^2 = (k_b + W^2 I cos 2 b0) / I, w_z^2 = (k_z - W^2 I
sin^2 b0) / I; straight (b_p = 0): w_b^2 = (k_b + W^2 I) / I, w_z^2 = k_z / I. With Coriolis
forces (flap hinge inboard of lag): the roots of (I s^2 + I w_b^2)(I s^2 + I w_z^2) + G^2 s^2,
G = 2 W I sin b0.

Tolerance: the lumped inertia's O(h^2) error, 3e-4 (20 / n)^2 (the finite-volume lumping of
a uniform blade misses I by about 1.5e-4 at 20 elements, the hinge frequencies by half that,
doubled for margin), plus 3e-6 for the blade's own flexibility (W^2 m L^4 / EI = 1e-5 at
EI = 1e12 on the flap mode, a third of it on the frequency) and the solver (1e-9). Before the
hinge coordinates of `bladecli.model.hinges` the 1L error was -1.1e-3 at 24 elements and
-2.5e-2 at 192 (the round-off eps n^3 EA of the material stiffness on the hinge motion).

About a steady state (precone) the tangent is in nodal DOFs; where its round-off bound on a
hinge frequency exceeds 1e-5 the model is refused (`ModelError`, exit 1), never a wrong number.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from bladecli.errors import ModelError
from bladecli.model.assembly import assemble
from bladecli.model.hinges import RootBasis, roundoff_bound, straight_positions
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.quadratic import steady_quadratic, straight_quadratic
from bladecli.model.spec import uniform_spec
from bladecli.solvers.complex_modes import complex_modes
from bladecli.solvers.eigen import modes
from bladecli.solvers.steady import modal_model, solve_steady
from bladecli.units import rad_s_to_rpm
from bladecli.verification.problems import coned_hinge_closed_form

M, L, W = 10.0, 10.0, 10.0
I = M * L**3 / 3.0
KB, KZ = I * W**2 / 2.0, I * W**2 / 5.0
MESHES = (12, 24, 48, 96, 192)


def _spec(n: int, precone_deg: float = 0.0, coriolis: bool = False, EA: float = 1e14,
          EI: float = 1e12, root_radius: float = 0.0, origin: str = "apex"):
    s = uniform_spec(length=L, m=M, EIy=EI, EIz=EI, GJ=EI, EA=EA, GA=EA, Jx=1e-3, Jy=0.0,
                     Jz=0.0, root="articulated", elements=n, root_radius=root_radius)
    return dataclasses.replace(s, root_springs=(0.0, 0.0, 0.0, 0.0, KB, KZ),
                               precone_deg=precone_deg, coriolis=coriolis,
                               precone_origin=origin)


def _tolerance(n: int) -> float:
    return 3e-4 * (20.0 / n) ** 2 + 3e-6


def _exact(precone_deg: float, coriolis: bool, e: float = 0.0) -> tuple[float, float]:
    """(1F, 1L) in rad/s of the rigid blade, hinges at in-plane radius e."""
    b0, wb, wz = coned_hinge_closed_form(e, L, M, np.deg2rad(precone_deg), W, KB, KZ)
    if not coriolis:
        return wb, wz
    G = 2.0 * W * I * np.sin(b0)
    coef = np.polymul([I, 0.0, I * wb**2], [I, 0.0, I * wz**2]) + np.array(
        [0.0, 0.0, G**2, 0.0, 0.0])
    roots = np.roots(coef)
    lo, hi = np.sort(np.abs(roots[roots.imag > 0].imag))
    return float(hi), float(lo)


@pytest.mark.parametrize("coriolis", [False, True], ids=["normal", "coriolis"])
@pytest.mark.parametrize("n", MESHES)
def test_straight_hinged_blade_converges(n: int, coriolis: bool) -> None:
    spec = _spec(n, coriolis=coriolis)
    model = assemble(spec)
    rpm = rad_s_to_rpm(W)
    r = (complex_modes(straight_quadratic(model, True), rpm=rpm, count=3) if coriolis
         else modes(model, rpm=rpm, count=3))
    wf, wl = _exact(0.0, coriolis)
    tol = _tolerance(n)
    assert abs(r.by_label("1F").omega_rad_s / wf - 1.0) <= tol
    assert abs(r.by_label("1L").omega_rad_s / wl - 1.0) <= tol


E_HUB = 0.5
"""Hub arm, m: root_radius of the offset-hinge cases (in-plane hinge radius E_HUB under
``precone_origin: root``, E_HUB cos b_p under ``apex``)."""
CONED = {"axis": (0.0, "apex", 0.0), "apex": (E_HUB, "apex", E_HUB * np.cos(np.deg2rad(8.0))),
         "root": (E_HUB, "root", E_HUB)}
"""(root_radius, precone_origin, in-plane hinge radius e of the closed form) of each case."""


def _coned(n: int, case: str, coriolis: bool) -> tuple[float, float]:
    """Relative errors of 1F and 1L of the stiff blade with 8 deg precone."""
    root_radius, origin, e = CONED[case]
    blade = NonlinearBlade.of(_spec(n, 8.0, coriolis, root_radius=root_radius, origin=origin))
    state = solve_steady(blade, W)
    model = modal_model(blade, state)
    assert model.basis is not None  # hinge coordinates about the steady state
    rpm = rad_s_to_rpm(W)
    r = (complex_modes(steady_quadratic(blade, state.q, model), rpm=rpm, count=3) if coriolis
         else modes(model, rpm=rpm, count=3))
    wf, wl = _exact(8.0, coriolis, e)
    return r.by_label("1F").omega_rad_s / wf - 1.0, r.by_label("1L").omega_rad_s / wl - 1.0


@pytest.mark.parametrize("case", sorted(CONED))
@pytest.mark.parametrize("coriolis", [False, True], ids=["normal", "coriolis"])
@pytest.mark.parametrize("n", MESHES)
def test_coned_stiff_hinged_blade_converges(n: int, coriolis: bool, case: str) -> None:
    """EA = GA = 1e14 about the coned steady state (8 deg precone; hinges on the axis, or at a
    hub arm of 0.5 m with the precone from the apex or from the root): the hinge coordinates of
    the steady state (`NonlinearBlade.root_basis`, the material tangent on the relative
    coordinates only) leave the lumping error alone, as on the straight blade. Before them the
    round-off bound was 2.5e-4 at 12 elements (growing as n^2) and the model was refused; with
    the check bypassed the 1L error was -9.5e-4 at 24 elements and +5.1e-3 at 192."""
    ef, el = _coned(n, case, coriolis)
    tol = _tolerance(n)
    assert abs(ef) <= tol
    assert abs(el) <= tol


def test_material_stiffness_annihilates_the_rigid_hinge_motions() -> None:
    """The identity T^T K_e T = Z K_e Z that `RootBasis.material` rests on: K_e r = 0 and
    r^T K_e = 0 for every rigid motion r of a twisted, free-free blade, to eps |K_e| (the
    ratio measured 8e-16 and 4e-16)."""
    from bladecli.model.assembly import block_matrix, build_mesh, evaluation_stiffnesses
    from bladecli.model.beam import elastic_stiffnesses

    spec = dataclasses.replace(
        uniform_spec(length=10.0, m=10.0, EIy=3e5, EIz=1e6, GJ=2e5, EA=1e7, GA=5e6, Jx=1e-3,
                     elements=5, twist_deg=20.0), root_fixed=(False,) * 6)
    mesh = build_mesh(spec)
    free = np.arange(6 * mesh.n_nodes)
    conn = mesh.connectivity
    le = mesh.x[conn[:, 2]] - mesh.x[conn[:, 0]]
    Ke = block_matrix(mesh, free, elastic_stiffnesses(le, evaluation_stiffnesses(spec, mesh)))
    basis = RootBasis.of(straight_positions(mesh.x), free)
    R = basis.physical(np.eye(free.size)[:, basis.root])
    scale = abs(Ke).max()
    assert np.abs(Ke @ R).max() <= 50 * np.finfo(float).eps * scale
    assert np.abs(R.T @ Ke).max() <= 50 * np.finfo(float).eps * scale
    # and the material operator in the hinge coordinates is that identity
    Kq = basis.congruence(Ke).toarray()
    np.testing.assert_allclose(Kq, basis.material(Ke).toarray(), rtol=0,
                               atol=1e3 * np.finfo(float).eps * scale)


def test_well_conditioned_articulated_deck_unchanged() -> None:
    """The hinge coordinates change a well-conditioned articulated blade by round-off only:
    eigenvalues against the nodal-DOF model (the same matrices mapped back, as they were
    assembled before), within the nodal model's own round-off bound on the hinge modes
    (`roundoff_bound`, 1e-7 here: the rigid lag at 1.4 Hz moves by 2e-8)."""
    spec = dataclasses.replace(
        uniform_spec(length=4.75, root_radius=0.25, m=10.0, EIy=1e5, EIz=1e6, GJ=1e5,
                     EA=1e11, GA=1e11, Jx=0.05, Jy=0.0, Jz=0.05, root="articulated",
                     elements=20), rpm=300.0)
    model = assemble(spec)
    basis = model.basis
    assert basis is not None
    # back to nodal DOFs: T^-T A_q T^-1
    import scipy.sparse as sp

    Ti = sp.identity(basis.n, format="csr") - basis.N
    nodal = dataclasses.replace(model, M=(Ti.T @ model.M @ Ti).tocsr(),
                                K0=(Ti.T @ model.K0 @ Ti).tocsr(),
                                K2=(Ti.T @ model.K2 @ Ti).tocsr(), basis=None)
    a = modes(model, rpm=300.0, count=6)
    b = modes(nodal, rpm=300.0, count=6)
    # the nodal model's own round-off on the hinge modes bounds the difference
    omega2 = (300.0 * np.pi / 30.0) ** 2
    rho = roundoff_bound(nodal.stiffness(300.0 * np.pi / 30.0), nodal.M, basis,
                         np.zeros(basis.n), omega2)
    assert 1e-12 < rho.max() < 1e-6
    np.testing.assert_allclose([m.omega_rad_s for m in a.modes],
                               [m.omega_rad_s for m in b.modes], rtol=rho.max() + 1e-10)
    for x, y in zip(a.modes, b.modes, strict=True):
        assert abs(float(np.vdot(x.shape.ravel(), y.shape.ravel()))) == pytest.approx(
            float(np.linalg.norm(x.shape) * np.linalg.norm(y.shape)), rel=1e-6)


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="known: the hingeless NREL 5MW deck's 1F/1L drift by "
                   "2e-5..3e-5 between 125 and 1000 elements (docs/theory.md, Hinge coordinates); "
                   "the EA/GA rigid constraints are not implemented yet")
def test_nrel5mw_bmodes_drift() -> None:
    """pyBModes NREL 5MW to 1000 elements: 250, 500 and 1000 elements within 1e-5 of the
    Richardson value of 500 and 1000 (issue 22), plus the h^2 error estimate itself."""
    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck
    from bladecli.verification.problems import deck_path

    spec = to_spec(load_deck(deck_path("reference/nrel5mw-bmodes.yaml")))
    W = spec.rpm * np.pi / 30.0
    res = {}
    for n in (125, 250, 500, 1000):
        blade = NonlinearBlade.of(spec, n)
        r = modes(modal_model(blade, solve_steady(blade, W)), rpm=spec.rpm, count=6)
        res[n] = np.array([m.omega_rad_s for m in r.modes])
    ref = res[1000] + (res[1000] - res[500]) / 3.0
    for n in (250, 500, 1000):
        # the h^2 error of n elements, scaled from 125, plus 1e-5 of drift allowed
        allowed = np.abs(res[125] / ref - 1.0) * (125 / n) ** 2 + 1e-5
        assert np.all(np.abs(res[n] / ref - 1.0) <= allowed), n
