"""Rigid strains (`EA: rigid`, `GAy/GAz: rigid`): the null-space basis T of
`bladecli.model.constraints` and the model reduced by it.

Glossary: G the rows of the constrained strains (the strain operator B_k of eq. 16 at both
evaluation points of every element, rotated to section axes), T (n, k) the admissible motions
x = T y, K_e the elastic stiffness, C_s the nodal loads of a unit shear force at an evaluation
point (arms matrix of eq. 7-8).

Truths: G T = 0 and rank(T) = n - rank(G), with G rebuilt here element by element from
`strain_operator` and `twist_rotation` (not from the module's batched rows); the dimension of
the null space from an SVD; the axial constraint as the limit EA -> infinity of the finite
volumes (a blade with EA = 1e6 EI / L^2 on a coarse mesh, where round-off is far below the
1e-6 difference that EI / (EA L^2) makes); the analytic matrix derivatives of a rigid blade
against their central differences (as tests/unit/test_derivatives.py, 1e-6 of the max norm).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg as la

from bladecli.errors import ModelError, SelectionError
from bladecli.model.assembly import assemble, assemble_reference, assemble_unconstrained
from bladecli.model.beam import XI_EVAL, strain_operator
from bladecli.model.constraints import StrainConstraints, strain_constraints
from bladecli.model.derivatives import Parameter, matrix_derivatives
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.sections import interpolate, twist_rotation
from bladecli.model.spec import RIGID, HubHinge, uniform_spec
from bladecli.solvers.eigen import modes
from tests.unit.sensitivity_helpers import matrix_fd_errors, rich_blade

CASES = {"EA": (True, False, False), "GAy": (False, True, False), "GAz": (False, False, True),
         "all": (True, True, True), "shear": (False, True, True)}


def _rigid_rich(rigid: tuple[bool, bool, bool], elements: int = 6):
    """The twisted, non-uniform, articulated rich blade (tests/unit/sensitivity_helpers) with
    the given strains rigid: their diagonal entries and couplings set to 0."""
    spec = rich_blade(elements)
    D = spec.sections.D.copy()
    for i, r in enumerate(rigid):
        if r:
            D[:, i, :] = 0.0
            D[:, :, i] = 0.0
    table = dataclasses.replace(spec.sections, D=D, rigid=rigid)
    return dataclasses.replace(spec, sections=table)


def _rows(spec, mesh, free) -> np.ndarray:
    """G on the free DOFs, element by element (the reference of the batched rows)."""
    to_free = np.full(mesh.n_nodes * 6, -1)
    to_free[free] = np.arange(free.size)
    rows = []
    comps = [i for i, r in enumerate(spec.sections.rigid) if r]
    for e, nodes in enumerate(mesh.connectivity):
        le = mesh.x[nodes[2]] - mesh.x[nodes[0]]
        s1, s3 = mesh.span[nodes[0]], mesh.span[nodes[2]]
        idx = to_free[(6 * nodes[:, None] + np.arange(6)).ravel()]
        for k in range(2):
            s = 0.5 * (s1 + s3) + 0.5 * (s3 - s1) * XI_EVAL[k]
            tw = float(interpolate(spec.sections, np.array([s])).twist_rad[0])
            R = twist_rotation(tw + np.deg2rad(spec.pitch_deg))
            eps = R.T @ strain_operator(le, k)[:3]
            for c in comps:
                row = np.zeros(free.size)
                row[idx[idx >= 0]] = eps[c][idx >= 0]
                rows.append(row)
        del e
    return np.array(rows)


@pytest.mark.parametrize("case", sorted(CASES))
def test_basis_spans_the_null_space_of_the_constrained_strains(case: str) -> None:
    """G T = 0 to round-off, T of full column rank, and k = n - rank(G): T is a basis of the
    admissible motions (the rich blade: twisted, articulated, non-uniform, point mass)."""
    spec = _rigid_rich(CASES[case])
    free_model = assemble_unconstrained(spec)
    mesh, free = free_model.mesh, free_model.free
    c = strain_constraints(spec, mesh.x, mesh.span, mesh.connectivity, free, None)
    G = _rows(spec, mesh, free)
    T = c.T.toarray()
    assert np.abs(G @ T).max() <= 1e-12 * np.abs(G).max() * max(np.abs(T).max(), 1.0)
    assert np.linalg.matrix_rank(T) == T.shape[1]
    assert T.shape[1] == free.size - np.linalg.matrix_rank(G)
    # the independent coordinates are themselves: T is the identity on them
    np.testing.assert_array_equal(T[c.keep], np.eye(c.keep.size))


@pytest.mark.parametrize("case", sorted(CASES))
def test_hinge_coordinates_keep_the_strains_zero(case: str) -> None:
    """The articulated rich blade in hinge coordinates: every mode, mapped back to nodal DOFs
    (`BladeModel.expand`), has zero constrained strains at every evaluation point (relative to
    the mode's size), so the hinge angles are admissible motions too."""
    spec = _rigid_rich(CASES[case])
    model = assemble(spec)
    assert isinstance(model.basis, StrainConstraints) and model.basis.hinges is not None
    r = modes(model, rpm=spec.rpm, count=6)
    G = _rows(spec, model.mesh, model.carrier)
    for mode in r.modes:
        x = mode.shape.ravel()[model.carrier]
        assert np.abs(G @ x).max() <= 1e-10 * np.abs(G).max() * np.abs(x).max()


def test_reference_assembly_reduces_the_same_way() -> None:
    """`assemble_reference` (element by element) gives the same reduced matrices."""
    spec = _rigid_rich(CASES["all"])
    a, b = assemble(spec), assemble_reference(spec)
    np.testing.assert_array_equal(a.free, b.free)
    for x, y in ((a.M, b.M), (a.K0, b.K0), (a.K2, b.K2)):
        assert abs(x - y).max() <= 1e-12 * abs(y).max()


def test_inextensible_blade_is_the_limit_of_a_stiff_one() -> None:
    """Axial: the reaction of the constraint acts on the axial equations only, which T^T drops,
    so T^T K T is the finite volumes' EA -> infinity limit: 1F, 1L, 2F, 1T of EA: rigid agree
    with EA = 1e6 EI / L^2 to ~EI / (EA L^2) = 1e-6 (8 elements, round-off ~1e-10 there)."""
    L, EI = 5.0, 1.0e5
    common = {"length": L, "m": 10.0, "EIy": EI, "EIz": 4 * EI, "GJ": 2e4, "Jx": 0.05,
              "Jy": 0.01, "Jz": 0.04, "GA": 1e9, "rpm": 200.0, "elements": 8}
    stiff = modes(assemble(uniform_spec(EA=1e6 * EI / L**2, **common)), count=5)
    rigid = modes(assemble(uniform_spec(EA=RIGID, **common)), count=5)
    for label in ("1F", "1L", "2F", "1T"):
        assert rigid.by_label(label).omega_rad_s == pytest.approx(
            stiff.by_label(label).omega_rad_s, rel=3e-6)


def test_inextensible_mode_shapes_have_no_axial_motion() -> None:
    spec = uniform_spec(length=5.0, m=10.0, EIy=1e5, EIz=4e5, EA=RIGID, rpm=300.0)
    r = modes(assemble(spec), count=6)
    for mode in r.modes:
        assert np.all(mode.shape[:, 0] == 0.0)
        assert mode.kind != "axial"


FD_NAMES = ("m", "Jx", "Jz", "GJ", "EIy", "EIz", "D45")


@pytest.mark.parametrize("name", FD_NAMES)
def test_derivatives_of_a_rigid_blade_match_central_differences(name: str) -> None:
    """dM, dK0, dK2 through the congruence T^T A T (`BladeModel.congruence`, `material` on the
    unconstrained DOFs, `BladeModel.carrier`) against central differences of the reduced
    matrices (the same T: it depends on the mesh and twist only)."""
    model = assemble(_rigid_rich(CASES["all"], elements=8))
    p = Parameter(name, 0.2317, 0.6843)
    assert max(matrix_fd_errors(model, p, matrix_derivatives(model, p))) <= 1e-6


@pytest.mark.parametrize(("rigid", "name"), [("EA", "EA"), ("GAy", "GAy"), ("GAz", "D35"),
                                             ("all", "D12")])
def test_sensitivity_to_a_rigid_stiffness_is_refused(rigid: str, name: str) -> None:
    model = assemble(_rigid_rich(CASES[rigid]))
    with pytest.raises(SelectionError, match=r"is rigid in this deck"):
        matrix_derivatives(model, Parameter(name, 0.0, 1.0))


def test_nonlinear_state_and_inboard_hub_hinges_are_refused() -> None:
    spec = _rigid_rich(CASES["EA"])
    with pytest.raises(ModelError, match=r"EA: rigid .* linear model of a straight"):
        NonlinearBlade.of(dataclasses.replace(spec, precone_deg=3.0))
    hub = dataclasses.replace(spec, hub=(HubHinge(4, 0.1), HubHinge(5, 0.2)))
    with pytest.raises(ModelError, match=r"hub hinges inboard"):
        assemble(hub)


def test_shear_rigid_blade_with_one_axis_at_any_twist() -> None:
    """One shear axis rigid on a blade twisted through 90 deg: the pair of mid-node DOFs
    follows the section axis (`_dependent_pairs`), the solve stays well conditioned, and the
    basis still annihilates G (checked at twist 0, 45 and 90 deg)."""
    for twist in (0.0, 45.0, 90.0):
        spec = uniform_spec(length=3.0, m=5.0, EIy=1e4, EIz=3e4, GA=RIGID, twist_deg=twist,
                            elements=5)
        table = dataclasses.replace(spec.sections, rigid=(False, True, False),
                                    D=spec.sections.D.copy())
        table.D[:, 1, 1] = 0.0
        table.D[:, 2, 2] = 1e8
        spec = dataclasses.replace(spec, sections=table)
        m = assemble_unconstrained(spec)
        c = strain_constraints(spec, m.mesh.x, m.mesh.span, m.mesh.connectivity, m.free, None)
        G = _rows(spec, m.mesh, m.free)
        assert np.abs(G @ c.T.toarray()).max() <= 1e-12 * np.abs(G).max()
        assert la.svdvals(c.T.toarray()).min() > 1e-6


def test_extended_congruence_is_the_exactly_rounded_product() -> None:
    """`extended_congruence` of a rigid cantilever's K0 (with its low part): hi + lo equals T^T A T
    with A = K0 + K0_low formed densely in np.longdouble, and hi is that value rounded to double
    (to one unit of double rounding of the entry, relative to the largest term |T|^T |A| |T|
    times the long double's eps: the dense sum's own rounding)."""
    from bladecli.model.constraints import extended_congruence

    # a hingeless cantilever (the assembly's low part is kept on nodal DOFs only)
    spec = uniform_spec(length=4.0, m=3.0, EIy=2e4, EIz=8e4, GJ=1e5, EA=RIGID, GA=RIGID,
                        Jx=1e-8, Jy=0.0, Jz=0.0, elements=6)
    full = assemble_unconstrained(spec)
    assert full.K0_low is not None
    T = assemble(spec).basis.T.toarray().astype(np.longdouble)
    A = full.K0.toarray().astype(np.longdouble) + full.K0_low.toarray().astype(np.longdouble)
    exact = T.T @ A @ T
    hi, lo = extended_congruence(assemble(spec).basis.T, full.K0, full.K0_low)
    assert np.array_equal(hi.indices, lo.indices) and np.array_equal(hi.indptr, lo.indptr)
    scale = np.abs(T).T @ np.abs(A) @ np.abs(T)
    got = hi.toarray().astype(np.longdouble) + lo.toarray().astype(np.longdouble)
    tol = 64 * np.finfo(np.longdouble).eps * scale
    assert np.all(np.abs(got - exact) <= tol)
    assert np.all(np.abs(hi.toarray() - exact.astype(float)) <= np.abs(exact.astype(float))
                  * np.finfo(float).eps + tol.astype(float))


def test_assembly_low_part_is_what_the_double_sums_leave_out() -> None:
    """`_Scatter.matrix_split`: its double part is `matrix` itself (the model's K0 unchanged
    bit for bit), and double + low equals the node sums in np.longdouble of the same COO
    values to the long double's rounding."""
    from bladecli.model.assembly import _Scatter

    rng = np.random.default_rng(3)
    rows = rng.integers(-1, 8, 400)
    cols = rng.integers(0, 8, 400)
    values = rng.standard_normal(400) * 10.0 ** rng.integers(-8, 9, 400)
    sc = _Scatter.of(rows, cols, 8)
    hi, lo = sc.matrix_split(values)
    assert np.array_equal(hi.data, sc.matrix(values).data)
    exact = np.zeros((8, 8), dtype=np.longdouble)
    keep = rows >= 0
    np.add.at(exact, (rows[keep], cols[keep]), values[keep].astype(np.longdouble))
    got = hi.toarray().astype(np.longdouble) + lo.toarray().astype(np.longdouble)
    bound = np.zeros((8, 8), dtype=np.longdouble)
    np.add.at(bound, (rows[keep], cols[keep]), np.abs(values[keep]).astype(np.longdouble))
    assert np.all(np.abs(got - exact) <= 16 * np.finfo(np.longdouble).eps * bound)
