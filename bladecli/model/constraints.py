"""Strains constrained to zero: ``EA: rigid`` (inextensible) and ``GAy/GAz: rigid`` (shear-rigid).

Why: a stiffness far above the others (the BModes convention EA = 1e6 EI, an Euler-Bernoulli
source's GA) enters K with entries of EA / l_e that the bending modes must cancel; the
round-off eps |K| of the stored matrix then sets a floor under the discretisation error that
grows with the number of elements (issue 22, docs/theory.md "Rigid strains"). A deck that means
"rigid" can say so, and the strain is then not stiff but constrained:

    psi_c(p_k) = G x = 0     at both evaluation points p_k of every element,

G the rows of the strain operator of eq. 16 that give the constrained strains (the axial strain
e1 . eps, or the shear strains of the section axes, R(theta)^T eps with the twist theta of the
point). The admissible motions are x = T y with T a sparse basis of the null space of G
(`strain_constraints`):

* axial: the linear strain of the straight blade is eps_x = u_x' (e1 x phi has no x part), and
  u_x' of the quadratic element vanishing at its two evaluation points makes u_x constant in it;
  so every u_x beyond the root equals the root's: the relative axial coordinates (in the hinge
  coordinates of `bladecli.model.hinges`, which are relative to the root's rigid motion) are 0.
  T drops them.
* shear: the two constraints of an element involve only its three nodes, and with the values at
  its end nodes given they fix two DOFs of its mid node (u_y and phi_z for the section's y
  shear, u_z and phi_y for z; the pair with the larger factor when the twist turns one shear
  axis away from the blade axes): a 2 x 2 (4 x 4 for both) solve per element. T keeps every
  other coordinate and writes those mid-node DOFs in terms of their element's end nodes.

The model is then reduced by the congruence T^T A T of every operator assembled on the
unconstrained coordinates (`StrainConstraints.congruence`, `material`): M, K0, K2, the
gyroscopic and damping matrices and every derivative of them, through `BladeModel.congruence`
and `material`, which the assembly and every consumer already call. The rigid stiffness entry
itself is 0 in ``D`` (`bladecli.model.spec.SectionTable.rigid`): the constrained strain does no
work, and its force is the reaction that the constraint carries.

Why T on both sides of the non-symmetric K: the reduced equations are the virtual work of the
finite-volume equilibrium over admissible virtual motions (dx = T dy), in which the reaction
of the constraint has to vanish. For the axial constraint it does exactly: the axial force of
a face enters only the u_x equations of its volumes (the arms of eq. 8 are along e1, so
(p_k - x_i) x F e1 = 0), and T^T removes exactly those equations; T^T K T is then the limit of the
finite-volume model as EA goes to infinity. For shear the reaction forces of the finite-volume
fluxes (eq. 7-8) are not a multiple of the constraint rows G^T, so a Petrov-Galerkin reduction
W^T K T with W orthogonal to them would be the exact limit of the finite volumes, at the price
of a non-symmetric reduced mass W^T M T; T on both sides keeps M symmetric and positive definite
(what the eigen-solver, the energy fractions and the normalisation rest on): the reaction of an
ideal constraint does no virtual work. It differs from that limit at the discretisation order:
on the uniform cantilever the same O(h^2) convergence to the Euler-Bernoulli closed form, with
a 1.38 times larger coefficient on 1F (docs/theory.md "Rigid strains", docs/verification.md).

The pre-stress is unchanged: the tension at the evaluation points comes from the equilibrium
of the lumped bodies (`bladecli.model.prestress`), never from EA times a strain, so an
inextensible blade carries its centrifugal tension.

Scope: the linear model of a straight blade (`bladecli.model.assembly`); a blade about a
nonlinear steady state (precone, prebend, sweep) and a hub whose hinges sit inboard of the root
are refused with a `ModelError` (`bladecli.model.nonlinear`, `bladecli.model.assembly`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from bladecli.model.beam import XI_EVAL, strain_operators
from bladecli.model.hinges import RootBasis
from bladecli.model.sections import interpolate, twist_rotations
from bladecli.model.spec import BladeSpec

NDOF = 6

_SHEAR_PAIRS = {1: (1, 5), 2: (2, 4)}
"""Section shear axis (1: y, 2: z) -> the mid-node DOFs its constraints fix: (u_y, phi_z) for
eps_y = u_y' - phi_z, (u_z, phi_y) for eps_z = u_z' + phi_y."""


@dataclass(frozen=True)
class StrainConstraints:
    """The admissible motions of a blade with rigid strains: q = T y (module doc).

    q are the coordinates of the unconstrained model (the nodal free DOFs, or the hinge
    coordinates of ``hinges``), y the independent ones among them. Every coordinate of y keeps
    the free-DOF index of the coordinate of q it is (`keep`), so the kind and node of a
    coordinate are unchanged.

    Attributes:
        carrier: (n,) global DOF index of every coordinate of q (the free DOFs).
        keep: (k,) positions in q of the independent coordinates y, increasing.
        T: (n, k) CSR, the admissible motions: identity on ``keep``, 0 on the axial
            coordinates of an inextensible blade, the mid-node DOFs of a shear-rigid one in
            terms of their element's end nodes.
        hinges: the hinge coordinates of the unconstrained model, or None (nodal DOFs).
    """

    carrier: np.ndarray
    keep: np.ndarray
    T: sp.csr_matrix
    hinges: RootBasis | None = None

    @property
    def n(self) -> int:
        """Number of independent coordinates."""
        return int(self.keep.size)

    @property
    def identity(self) -> bool:
        """False: the coordinates are never the free nodal DOFs themselves."""
        return False

    @property
    def hub(self) -> bool:
        """False: a hub whose hinges move the root's translations is refused."""
        return False

    @property
    def root(self) -> np.ndarray:
        """Positions of the hinge coordinates among the independent ones (never constrained)."""
        if self.hinges is None:
            return np.zeros(0, dtype=int)
        return np.searchsorted(self.keep, self.hinges.root)

    def reduce(self, A: sp.spmatrix) -> sp.csr_matrix:
        """T^T A T of an operator already in the coordinates q, every entry summed in extended
        precision and rounded once (`extended_congruence`)."""
        return extended_congruence(self.T, A)[0]

    def reduce_split(self, A: sp.spmatrix, A_low: sp.spmatrix | None = None
                     ) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """T^T (A + A_low) T as a double part and the rest of its extended-precision sum, on
        the same pattern (`extended_congruence`; ``A_low``: the low part of A's own sums)."""
        return extended_congruence(self.T, A, A_low)

    def congruence(self, A: sp.spmatrix) -> sp.csr_matrix:
        """An inertia- or stress-sized operator on the nodal free DOFs in the coordinates y:
        T^T (T_h^T A T_h) T (`RootBasis.congruence` for the hinges)."""
        return self.reduce(A if self.hinges is None else self.hinges.congruence(A))

    def material(self, A: sp.spmatrix) -> sp.csr_matrix:
        """A material operator on the nodal free DOFs in the coordinates y:
        T^T (Z A Z) T (`RootBasis.material` for the hinges)."""
        return self.reduce(A if self.hinges is None else self.hinges.material(A))

    def physical(self, y: np.ndarray) -> np.ndarray:
        """Nodal DOFs on the free DOFs (``carrier``) of coordinates y, (k,) or (k, m) -> (n,)
        or (n, m)."""
        q = _product(self.T, y)
        return q if self.hinges is None else self.hinges.physical(q)

    def coordinates(self, x: np.ndarray) -> np.ndarray:
        """Coordinates y of nodal DOFs given on the independent free DOFs (``carrier[keep]``),
        (k,) or (k, m): the hinge coordinates' q = x - N x restricted to them (N x needs only
        the root DOFs, which are independent)."""
        if self.hinges is None or self.hinges.identity:
            return x
        N = self.hinges.N[self.keep][:, self.keep]
        return x - _product(N, x)


def extended_congruence(T: sp.spmatrix, A: sp.spmatrix, A_low: sp.spmatrix | None = None
                        ) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """T^T A T of T (n, k) and A (n, n), every product and partial sum in np.longdouble: the
    sum rounded to double, and what that rounding left out (the low part), as two (k, k) CSR
    on one pattern (hi + lo is the extended sum to about eps^2).

    Why: the shear constraints write a mid node's DOFs in terms of its element's end nodes
    with factors of order 1 / l_e, so the reduced stiffness's entries (EI / l_e^3) are sums of
    terms far larger than themselves that cancel. Summed in double, their rounding is not the
    eps |entry| that `bladecli.solvers.roundoff` bounds: measured on a shear-rigid cantilever
    (EI / m L^4 = 26 / s^2), 1F 9.5e-4 off at 2000 elements against a bound of 6.7e-4, while
    the Rayleigh quotient of the unconstrained operators at T x, in extended precision, was
    within 2e-8 of the closed form (issue 22). Summed in extended precision and rounded once,
    every entry carries the single rounding the bound assumes, and the low part lets the
    eigen-solver's polish take its residuals from the extended sum itself
    (`bladecli.model.assembly.BladeModel.K0_low`): in double the reduced entries themselves are
    too coarse at 2000 elements (their rounding alone moved 1F by 9.5e-4, measured)."""
    Tc = sp.csr_matrix(T)
    parts = [sp.coo_matrix(A)] + ([] if A_low is None else [sp.coo_matrix(A_low)])
    rows = np.concatenate([P.row for P in parts])
    cols = np.concatenate([P.col for P in parts])
    vals = np.concatenate([P.data.astype(np.longdouble) for P in parts])
    k = Tc.shape[1]
    # B = A T: every entry (r, l, a) of A (and A_low) times every entry (l, j, t) of T's row l
    B_rows, B_cols, B_vals = _expand(rows, cols, vals, Tc)
    B_rows, B_cols, B_vals = _summed(B_rows, B_cols, B_vals, k)
    # T^T B: every entry (r, j, b) of B times every entry (r, i, t) of T's row r, at (i, j)
    R_cols, R_rows, R_vals = _expand(B_cols, B_rows, B_vals, Tc)
    R_rows, R_cols, R_vals = _summed(R_rows, R_cols, R_vals, k)
    keep = R_vals != 0  # terms that cancel exactly leave no entry
    R_rows, R_cols, R_vals = R_rows[keep], R_cols[keep], R_vals[keep]
    hi = R_vals.astype(float)
    lo = (R_vals - hi.astype(np.longdouble)).astype(float)
    # one pattern for both (entries sorted by row, then column: canonical CSR)
    return (sp.csr_matrix((hi, (R_rows, R_cols)), shape=(k, k)),
            sp.csr_matrix((lo, (R_rows, R_cols)), shape=(k, k)))


def _expand(rows: np.ndarray, inner: np.ndarray, vals: np.ndarray, T: sp.csr_matrix
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The terms vals * T[inner, j] of every entry (rows, inner) and every entry j of T's row
    ``inner``: (rows, j, products), the products in extended precision."""
    counts = np.diff(T.indptr)[inner]
    start = np.repeat(T.indptr[inner], counts)
    offset = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    pos = start + offset
    return (np.repeat(rows, counts), T.indices[pos],
            np.repeat(vals, counts) * T.data[pos].astype(np.longdouble))


def _summed(rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, width: int
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Duplicate (row, col) terms summed in extended precision (sorted by row, then col)."""
    if vals.size == 0:
        return rows, cols, vals
    key = rows.astype(np.int64) * width + cols
    order = np.argsort(key, kind="stable")
    key = key[order]
    first = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    sums = np.add.reduceat(vals[order], first)
    return key[first] // width, key[first] % width, sums


def _product(A: sp.spmatrix, x: np.ndarray) -> np.ndarray:
    if np.iscomplexobj(x):
        return A @ x.real + 1j * (A @ x.imag)
    return A @ x


def constraint_rows(spec: BladeSpec, lengths: np.ndarray, span_eval: np.ndarray,
                    axes: tuple[int, ...]) -> np.ndarray:
    """The rows G of the constrained shear strains of every element (section axes, eq. 16).

    Args:
        spec: the blade (its twist and pitch).
        lengths: (ne,) element lengths, m.
        span_eval: (ne, 2) span fraction of the evaluation points.
        axes: the rigid shear axes of the section, 1 (y) and/or 2 (z).

    Returns:
        (ne, 2 len(axes), 18): row 2 a + k is the shear along ``axes[a]`` at point k.
    """
    ne = lengths.size
    B = strain_operators(lengths)[:, :, :3, :]  # (ne, 2, 3, 18) force strains, blade axes
    twist = interpolate(spec.sections, span_eval.ravel()).twist_rad + np.deg2rad(spec.pitch_deg)
    R = twist_rotations(twist).reshape(ne, 2, 3, 3)
    section = np.einsum("ekji,ekjd->ekid", R, B)  # R^T eps: the strains in section axes
    return np.concatenate([section[:, :, a, :] for a in axes], axis=1)


def strain_constraints(spec: BladeSpec, mesh_x: np.ndarray, span: np.ndarray,
                       connectivity: np.ndarray, free: np.ndarray,
                       hinges: RootBasis | None) -> StrainConstraints:
    """The null-space basis T of the constrained strains of a blade (module doc).

    Args:
        spec: the blade; ``spec.sections.rigid`` says which strains are constrained.
        mesh_x: (n_nodes,) distance of every node from the root, m.
        span: (n_nodes,) span fraction of every node.
        connectivity: (ne, 3) node indices of every element.
        free: (n,) global index of every free DOF (the coordinates q).
        hinges: the hinge coordinates of the model (the columns of G on the root's
            coordinates vanish there: the rigid motions have no strain), or None (nodal DOFs).

    Returns:
        The constraints.
    """
    rigid = spec.sections.rigid
    n = free.size
    nn = span.size
    to_free = np.full(nn * NDOF, -1)
    to_free[free] = np.arange(n)
    dependent = np.zeros(n, dtype=bool)
    if rigid[0]:
        ux = to_free[NDOF * np.arange(1, nn)]
        dependent[ux[ux >= 0]] = True
    axes = tuple(a for a in (1, 2) if rigid[a])
    rows: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    vals: list[np.ndarray] = []
    if axes:
        conn = connectivity
        ne = conn.shape[0]
        le = mesh_x[conn[:, 2]] - mesh_x[conn[:, 0]]
        s1, s3 = span[conn[:, 0]], span[conn[:, 2]]
        s_eval = 0.5 * (s1 + s3)[:, None] + 0.5 * (s3 - s1)[:, None] * XI_EVAL
        G = constraint_rows(spec, le, s_eval, axes)
        idx = to_free[(NDOF * conn[:, :, None] + np.arange(NDOF)).reshape(ne, 3 * NDOF)]
        if hinges is not None:  # the root's hinge coordinates: G vanishes on them, G r_d = 0
            idx[conn.repeat(NDOF, axis=1) == 0] = -1
        dep_local = _dependent_pairs(G, axes)
        G_dep = np.take_along_axis(G, dep_local[:, None, :], axis=2)
        G_ind = G.copy()
        np.put_along_axis(G_ind, dep_local[:, None, :], 0.0, axis=2)
        X = -np.linalg.solve(G_dep, G_ind)  # (ne, r, 18): dependent DOFs per element DOF
        dep = np.take_along_axis(idx, dep_local, axis=1)  # (ne, r), mid-node DOFs: free
        dependent[dep.ravel()] = True
        rows.append(np.broadcast_to(dep[:, :, None], X.shape).ravel())
        cols.append(np.broadcast_to(idx[:, None, :], X.shape).ravel())
        vals.append(X.ravel())
    keep = np.flatnonzero(~dependent)
    column = np.full(n, -1)
    column[keep] = np.arange(keep.size)
    r = np.concatenate([keep, *rows])
    c = np.concatenate([keep, *cols])
    v = np.concatenate([np.ones(keep.size), *vals])
    ok = (c >= 0) & (v != 0.0)
    ok[ok] = column[c[ok]] >= 0  # a column on a dependent coordinate carries 0 (axial)
    T = sp.csr_matrix((v[ok], (r[ok], column[c[ok]])), shape=(n, keep.size))
    return StrainConstraints(carrier=np.asarray(free), keep=keep, T=T, hinges=hinges)


def _dependent_pairs(G: np.ndarray, axes: tuple[int, ...]) -> np.ndarray:
    """(ne, 2 len(axes)) local DOFs (mid node, 6..11) that the constraints of every element fix.

    Both shears: u_y, u_z, phi_y, phi_z of the mid node. One: the pair of the blade axis its
    section axis is closer to (the larger row entries on u_y' or u_z'), so that the 2 x 2
    solve is well conditioned at any twist.
    """
    mid = NDOF
    if len(axes) == 2:
        return np.tile(mid + np.array([1, 2, 4, 5]), (G.shape[0], 1))
    weight_y = np.abs(G[:, :, mid + 1]).sum(axis=1)
    weight_z = np.abs(G[:, :, mid + 2]).sum(axis=1)
    pair_y = mid + np.array(_SHEAR_PAIRS[1])
    pair_z = mid + np.array(_SHEAR_PAIRS[2])
    return np.where((weight_y >= weight_z)[:, None], pair_y, pair_z)
