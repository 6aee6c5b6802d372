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

About a steady state (precone) the model has hinge coordinates too (`NonlinearBlade.
root_basis`: the rigid hinge motions of the deflected blade, the material tangent on the
relative coordinates only) and converges the same way, with the closed form of the coned blade
(hinges on the axis, or at a hub arm e with ``precone_origin`` apex, in-plane radius e cos b_p,
or root, e). What double precision cannot resolve there is the steady hinge angle of a blade
far stiffer still (EA = 1e16): refused (`ModelError`, exit 1), never a wrong number.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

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
from bladecli.solvers.steady import SteadyState, modal_model, solve_steady
from bladecli.units import rad_s_to_rpm
from bladecli.verification.problems import coned_hinge_closed_form, coriolis_hinge_roots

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


def _flexible_coned(n: int = 20) -> tuple[NonlinearBlade, SteadyState]:
    """A soft, twisted, coned articulated blade (deflected well beyond the rigid blade: hinge
    angles and bending rotations of 1e-2) at its steady state, Omega = 30 rad/s."""
    s = uniform_spec(length=5.0, root_radius=0.3, m=10.0, EIy=1e4, EIz=1e5, GJ=1e4, EA=1e9,
                     GA=1e9, Jx=0.05, Jy=0.0, Jz=0.05, root="articulated", elements=n,
                     twist_deg=-10.0)
    s = dataclasses.replace(s, root_springs=(0.0, 0.0, 0.0, 0.0, 1e4, 5e3), precone_deg=8.0)
    blade = NonlinearBlade.of(s)
    return blade, solve_steady(blade, 30.0)


@pytest.mark.parametrize("case", ["stiff", "flexible"])
def test_steady_material_tangent_annihilates_the_rigid_hinge_motions(case: str) -> None:
    """What `linearize` rests on about a steady state, in the local-frame DOFs of the model:
    the material part of the tangent (`jacobian(split=True)`) annihilates the rigid hinge
    motions of the deflected blade (`root_basis`).

    From the left exactly (the fluxes of eq. N3 balance for any section loads): to round-off,
    eps |K_m| |r| (measured 2e-16 and 4e-16 of |K_m| max|r|; 50 eps allowed). From the right
    up to the interpolation of rotation vectors, which is not objective (Crisfield and Jelenic
    1999): theta_k = sum N_i theta_i does not carry the rigid turn T(theta_i)^-1 w of the nodes
    into T(theta_k)^-1 w. On the near-rigid blade the rotation vectors are uniform to 5e-8 and
    K_m r is round-off (6e-14 of |K_m| max|r|: the sum of 18 products of EA / h and L per
    entry, 1e-12 allowed); on the soft blade (rotation vectors varying by 2e-2) it is 2.4e-8,
    1e-7 allowed. The split itself is exact: the parts add up to the Jacobian to round-off."""
    if case == "stiff":
        blade = NonlinearBlade.of(_spec(24, 8.0))
        q, w2 = solve_steady(blade, W).q, W**2
    else:
        (blade, state), w2 = _flexible_coned(), 900.0
        q = state.q
    J_m, J_r = blade.jacobian(q, w2, None, True)
    J = blade.jacobian(q, w2)
    assert abs(J_m + J_r - J).max() <= 4 * np.finfo(float).eps * abs(J).max()
    K_m = blade.local_tangent(q, J_m)
    basis = blade.root_basis(q)
    R = basis.physical(np.eye(basis.n)[:, basis.root])
    scale = abs(K_m).max() * np.abs(R).max()
    assert np.abs(R.T @ K_m).max() <= 50 * np.finfo(float).eps * scale
    assert np.abs(K_m @ R).max() <= (1e-12 if case == "stiff" else 1e-7) * scale


def test_steady_hinge_coordinates_keep_a_soft_blade_s_frequencies() -> None:
    """On the soft coned blade (well within double precision in nodal DOFs) the model in hinge
    coordinates has the eigenvalues of the nodal tangent, up to the non-objective part of K_m r
    that the coordinates drop (previous test): measured 3.9e-8 (1F) at 10 elements, 7e-9 at 20,
    5e-9 at 40 (the nodal model's round-off is of that order too); 1e-7 allowed."""
    import scipy.linalg as sl

    blade, state = _flexible_coned(10)
    q = state.q
    J_m, J_r = blade.jacobian(q, 900.0, None, True)
    K_m, K_r = blade.local_tangent(q, J_m), blade.local_tangent(q, J_r)
    basis = blade.root_basis(q)
    Mq = basis.congruence(blade.free_mass(q)).toarray()
    nodal = basis.congruence(K_m + K_r).toarray()
    model = modal_model(blade, state)
    assert model.basis is not None

    def lowest(K: np.ndarray) -> np.ndarray:
        w = sl.eigvals(K, Mq)
        return np.sort(np.sqrt(np.abs(w[np.isfinite(w)].real)))[:4]

    np.testing.assert_allclose(lowest(model.K0.toarray()), lowest(nodal), rtol=1e-7)


def test_coned_blade_beyond_double_precision_exits_1(tmp_path: Path) -> None:
    """EA = GA = 1e16, EI = GJ = 1e14 with 8 deg precone (decks/uniform-articulated.yaml
    otherwise): the round-off of the internal loads leaves the steady hinge angle uncertain by
    3e-3 rad (`nonlinear._check_state`; on the blade above at such stiffness the frequencies
    were off by 2e-4 to 1e-3): refused, exit 1, naming EA; never a wrong number."""
    from typer.testing import CliRunner

    from bladecli.cli import app
    from bladecli.verification.problems import deck_path

    text = deck_path("uniform-articulated.yaml").read_text()
    text = text.replace("  pitch: 0.0", "  precone: 8.0\n  pitch: 0.0", 1)
    for key, value in (("EA", "1.0e11"), ("GAy", "1.0e11"), ("GAz", "1.0e11"), ("GJ", "1.0e5"),
                       ("EIy", "1.0e5"), ("EIz", "1.0e6")):
        big = "1.0e16" if key.startswith(("EA", "GA")) else "1.0e14"
        text = text.replace(f"    {key}: {value} ", f"    {key}: {big} ", 1)
    deck = tmp_path / "stiff.yaml"
    deck.write_text(text)
    res = CliRunner().invoke(app, ["modes", str(deck), "--no-plot", "--out", str(tmp_path / "o")])
    assert res.exit_code == 1
    assert "beyond double precision" in res.output and "EA up to 1e+16" in res.output
    with pytest.raises(ModelError, match="hinge angle"):
        blade = NonlinearBlade.of(_spec(24, 8.0, EA=1e16, EI=1e14))
        modal_model(blade, solve_steady(blade, W))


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
@pytest.mark.xfail(strict=True, reason="known: the reference, Richardson over 500 and 1000 "
                   "uniform elements, is not one: their elements straddle table rows and the "
                   "error is not h^2 (1F -3.5e-5, -1.2e-5, -2.1e-5, -5.2e-6 at 125, 250, 500, "
                   "1000); test_nrel5mw_bmodes_fine_meshes checks against the row-aligned family")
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


@pytest.mark.slow
def test_nrel5mw_bmodes_fine_meshes() -> None:
    """pyBModes NREL 5MW (coned, nonlinear steady state, EA = 1e6 EI, D16/D34): the first six
    modes at 500 and 1000 uniform elements within their `error_bound` of the deck converged,
    and at 1000 within 1e-5 of it (issue 22: no drift above 1e-5 to 1000 elements).

    Truth: Richardson in h^2 and h^4 over the row-aligned family of 96, 192 and 384 elements
    (2, 4, 8 times the automatic base), known to |R(96, 192, 384) / R(192, 384) - 1| (<= 4e-7,
    measured), which is added to the bound. Before (issue 22): 1F +3.2e-5 and 2F +7.4e-6 at
    1000 elements, from the linear model about the state taken with the Newton solve's last
    tangent, an iterate's before the last step (measured after: +6.8e-6, +6.1e-7)."""
    from bladecli.cases.accuracy import solve_with_estimate
    from bladecli.cases.models import modal_model as deck_modal_model
    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck
    from bladecli.model.automesh import base_counts, family_spec
    from bladecli.verification.problems import deck_path

    deck = load_deck(deck_path("reference/nrel5mw-bmodes.yaml"))
    spec = to_spec(deck)
    labels = ("1F", "1L", "2F", "2L", "3F", "4F")
    lam = []
    for k in (2, 4, 8):
        model, _ = deck_modal_model(family_spec(spec, k * base_counts(spec)), None)
        r = modes(model, rpm=spec.rpm, count=8)
        lam.append([r.by_label(label).omega_squared for label in labels])
    l96, l192, l384 = np.array(lam)
    truth = np.sqrt((64.0 * l384 - 20.0 * l192 + l96) / 45.0)
    u = np.abs(truth / np.sqrt(l384 + (l384 - l192) / 3.0) - 1.0)
    for n in (500, 1000):
        result, _ = solve_with_estimate(to_spec(deck, elements=n), None, 6)
        assert result.accuracy is not None and result.accuracy.error_bound is not None
        for j, label in enumerate(labels):
            mode = result.by_label(label)
            e = abs(mode.omega_rad_s / truth[j] - 1.0)
            bound = result.accuracy.error_bound[result.modes.index(mode)]
            assert e <= bound + u[j], (n, label, e, bound)
            if n == 1000:
                assert e <= 1e-5 + u[j], (label, e)


def _damped_exact(c: float) -> tuple[complex, complex]:
    """(1F, 1L) eigenvalues s of the rigid blade with 8 deg precone, Coriolis coupling and a lag
    damper c (`coriolis_hinge_roots`)."""
    b0, wb, wz = coned_hinge_closed_form(0.0, L, M, np.deg2rad(8.0), W, KB, KZ)
    lag, flap = coriolis_hinge_roots(I, wb, wz, b0, W, c)
    return flap, lag


@pytest.mark.parametrize("n", (12, 24, 48))
def test_complex_modes_error_bound_holds(n: int) -> None:
    """Issue 22: complex modes (Coriolis forces and a lag damper of about 5% of critical) carry
    an error bound of their damped frequency |Im s| from the mesh, its half and its quarter;
    against the closed form of the rigid blade it holds and is not loose:
    |t| <= bound + 3e-6 (the blade's flexibility, see `_tolerance`) and bound <= 10 |t| + 1e-5."""
    from bladecli.cases.accuracy import solve_with_estimate

    c = 0.1 * I * np.sqrt(KZ / I)
    spec = dataclasses.replace(_spec(n, 8.0, True), root_dampers=(0.0, 0.0, 0.0, 0.0, 0.0, c))
    result, _ = solve_with_estimate(spec, rad_s_to_rpm(W), 3)
    acc = result.accuracy
    assert acc is not None and acc.error_bound is not None and acc.third_elements == n // 4
    sf, sl = _damped_exact(c)
    for label, s in (("1F", sf), ("1L", sl)):
        j = next(i for i, m in enumerate(result.modes) if m.label == label)
        t = abs(result.modes[j].omega_rad_s / abs(s.imag) - 1.0)
        assert t <= acc.error_bound[j] + 3e-6, (label, t, acc.error_bound[j])
        assert acc.error_bound[j] <= 10 * t + 1e-5, (label, t, acc.error_bound[j])
    lag = result.by_label("1L")
    assert lag.damping_ratio == pytest.approx(-sl.real / abs(sl), rel=10 * _tolerance(n))
