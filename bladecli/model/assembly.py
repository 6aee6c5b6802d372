"""Assembly of the rotating blade: M, K0 and K2 with K(Omega) = K0 + Omega^2 K2.

Every rotation effect of the linearised model is proportional to Omega^2: the pre-stress of the
centrifugal tension (eq. 14-17, the tension itself is Omega^2 times a mass moment), the
destabilising force (eq. 31-32) and the propeller moment of the section inertia. So the model is
assembled once, for any speed:

    M x'' + (K0 + Omega^2 K2) x = 0          (eq. 34 with s = j omega)

K0 holds the elastic finite-volume stiffness (eq. 9, 11-16) and the root springs; K2 the
pre-stress per Omega^2 and the centrifugal stiffness of the lumped bodies per Omega^2. Coriolis
terms (eq. 33, 2 Omega x dx/dt) are velocity-dependent and do not enter normal modes; their
gyroscopic matrix would be assembled beside M from the same node bodies (``bodies``).

The matrices are stored on the free DOFs only (root constraints removed), as scipy.sparse CSR.
K0 and K2 are not symmetric (finite-volume equilibrium is not a Galerkin projection), so the
eigen-solver must be a general one.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp

from bladecli.errors import ModelError
from bladecli.model.beam import (
    FV_FRACTIONS,
    XI_EVAL,
    elastic_stiffness,
    elastic_stiffnesses,
    prestress_stiffness,
    prestress_stiffnesses,
)
from bladecli.model.constraints import StrainConstraints, strain_constraints
from bladecli.model.geometry import Axis
from bladecli.model.hinges import RootBasis, straight_positions
from bladecli.model.inertia import (
    SIMPSON_WEIGHTS,
    BodyArrays,
    NodeBody,
    Stations,
    centrifugal_block,
    centrifugal_blocks,
    inertial_values,
    mass_block,
    mass_blocks,
    point_body,
    section_body,
    simpson_stations,
    station_bodies,
    volume_stations,
)
from bladecli.model.prestress import tension_per_omega2
from bladecli.model.sections import (
    interpolate,
    rotate_stiffness,
    rotate_stiffnesses,
    twist_rotation,
)
from bladecli.model.spec import LUMPINGS, BladeSpec

NDOF = 6


@dataclass(frozen=True)
class Mesh:
    """Nodes and elements along the blade.

    Attributes:
        span: (n_nodes,) span fraction of every node, 0 at the root, 1 at the tip.
        x: (n_nodes,) distance from the root along the blade, m.
        radius: (n_nodes,) distance from the rotation axis, m.
        connectivity: (n_elements, 3) node indices of every element.
    """

    span: np.ndarray
    x: np.ndarray
    radius: np.ndarray
    connectivity: np.ndarray

    @property
    def n_nodes(self) -> int:
        """Number of nodes (2 n_elements + 1)."""
        return int(self.span.size)

    @property
    def n_elements(self) -> int:
        """Number of 3-node elements."""
        return int(self.connectivity.shape[0])


def breakpoints(spec: BladeSpec) -> np.ndarray:
    """Span fractions that must be element boundaries: root, tip, table steps, kinks of the
    reference axis (`bladecli.model.geometry.KINK_RAD`), point masses, the ends of user loads
    (`BladeSpec.loads`: a point load then acts on a node); every table row when
    `BladeSpec.align_rows`."""
    s = spec.sections.span
    steps = list(s) if spec.align_rows else [s[i] for i in range(s.size - 1) if s[i + 1] == s[i]]
    kinks = Axis.of(spec).kinks() if spec.sections.curved else ()
    pts = {0.0, 1.0, *(float(v) for v in steps), *(float(v) for v in kinks),
           *(float(p.span) for p in spec.masses),
           *(float(v) for load in spec.loads for v in load.span)}
    return np.array(sorted(pts))


def _shares(lengths: np.ndarray, total: int) -> np.ndarray:
    """Element counts of intervals in proportion to their lengths (largest remainder, >= 1)."""
    share = lengths / lengths.sum() * total
    counts = np.maximum(np.floor(share).astype(int), 1)
    while counts.sum() < total:
        counts[np.argmax(share - counts)] += 1
    while counts.sum() > total:
        j = np.argmax(np.where(counts > 1, counts - share, -np.inf))
        counts[j] -= 1
    return counts


def build_mesh(spec: BladeSpec, elements: int | None = None) -> Mesh:
    """Mesh of the blade with element boundaries on every break point.

    The requested number of elements is shared among the intervals between break points in
    proportion to their length (largest remainder), at least one per interval; elements are
    uniform inside an interval. With `BladeSpec.align_rows` every interval (every table row is
    then a break point) gets the same number, ceil(elements / intervals). With
    `BladeSpec.mesh_counts` (summing to the requested number) every interval gets its count.

    Args:
        spec: the blade.
        elements: number of elements; defaults to ``spec.elements``.

    Returns:
        The mesh.
    """
    n_req = spec.elements if elements is None else elements
    if n_req < 1:
        raise ModelError(f"the number of elements must be at least 1, got {n_req}")
    bp = breakpoints(spec)
    lengths = np.diff(bp)
    n_int = lengths.size
    if (spec.mesh_counts is not None and len(spec.mesh_counts) == n_int
            and sum(spec.mesh_counts) == n_req):
        # the automatic mesh's graded counts (bladecli.model.automesh)
        counts = np.asarray(spec.mesh_counts, dtype=int)
    elif spec.align_rows:
        # the same number in every interval: meshes of any count are similar, and the half of
        # an even count is nested in it (`bladecli.solvers.extrapolate.coarsen_mesh`)
        counts = np.full(n_int, -(-n_req // n_int))
    else:
        counts = _shares(lengths, max(n_req, n_int))
    ends = [bp[0]]
    for i in range(n_int):
        ends.extend(np.linspace(bp[i], bp[i + 1], counts[i] + 1)[1:])
    ends_arr = np.array(ends)
    span = np.empty(2 * (ends_arr.size - 1) + 1)
    span[0::2] = ends_arr
    span[1::2] = 0.5 * (ends_arr[:-1] + ends_arr[1:])
    ne = ends_arr.size - 1
    conn = np.stack([2 * np.arange(ne), 2 * np.arange(ne) + 1, 2 * np.arange(ne) + 2], axis=1)
    x = span * spec.length
    return Mesh(span=span, x=x, radius=spec.root_radius + x, connectivity=conn)


def node_volumes(mesh: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """Span-fraction bounds [lo, hi] of the finite volume of every node (eq. 7-8, 18-24).

    A mid node owns [p_I, p_II] of its element; an element-end node owns [p_II of the element
    inboard, p_I of the one outboard]; the root and tip nodes end at 0 and 1.

    Returns:
        (lo, hi), each (n_nodes,); lo[n + 1] == hi[n] exactly.
    """
    conn = mesh.connectivity
    s1, s3 = mesh.span[conn[:, 0]], mesh.span[conn[:, 2]]
    pI = s1 + FV_FRACTIONS[0] * (s3 - s1)
    pII = s3 - FV_FRACTIONS[2] * (s3 - s1)
    lo = np.empty(mesh.n_nodes)
    hi = np.empty(mesh.n_nodes)
    lo[0] = mesh.span[0]
    hi[-1] = mesh.span[-1]
    hi[conn[:, 0]] = pI
    lo[conn[:, 1]], hi[conn[:, 1]] = pI, pII
    lo[conn[:, 2]] = pII
    return lo, hi


def _check_lumping(spec: BladeSpec) -> None:
    if spec.lumping not in LUMPINGS:
        raise ModelError(
            f"unknown mass lumping {spec.lumping!r}; use one of {', '.join(LUMPINGS)}"
        )


def lumping_stations(spec: BladeSpec, mesh: Mesh) -> Stations:
    """Where the section table is integrated for the node bodies, for the blade's lumping.

    Finite volume: Gauss points of every node's volume (`node_volumes`); Simpson: the three
    nodes of every element, weighted 1/6, 2/3, 1/6 (`bladecli.model.inertia`).
    """
    _check_lumping(spec)
    if spec.lumping == "simpson":
        return simpson_stations(mesh.span, mesh.connectivity)
    lo, hi = node_volumes(mesh)
    return volume_stations(spec.sections, lo, hi)


def point_mass_nodes(spec: BladeSpec, mesh: Mesh) -> list[int]:
    """The node of every point mass: the nearest one (an element boundary after `build_mesh`)."""
    return [int(np.argmin(np.abs(mesh.span - pm.span))) for pm in spec.masses]


def lumped_bodies(spec: BladeSpec, mesh: Mesh, stations: Stations | None = None) -> BodyArrays:
    """Lumped bodies of every node (eq. 18-24) as arrays, all nodes at once.

    The same bodies as `node_bodies` (the node-by-node reference), from the blade's lumping
    plus the deck's point masses.

    Args:
        spec: the blade.
        mesh: its mesh.
        stations: the quadrature stations of the distributed properties; default
            `lumping_stations` (a curved blade passes them with arc-length weights).
    """
    pitch = np.deg2rad(spec.pitch_deg)
    stations = lumping_stations(spec, mesh) if stations is None else stations
    values = inertial_values(spec.sections, stations)
    bodies = station_bodies(values, stations, spec.length, pitch, mesh.n_nodes)
    if not spec.masses:
        return bodies
    m, s, J = bodies.m.copy(), bodies.s.copy(), bodies.J.copy()
    for pm, n in zip(spec.masses, point_mass_nodes(spec, mesh), strict=True):
        tw = float(interpolate(spec.sections, np.array([pm.span]), side=-1).twist_rad[0])
        b = point_body(pm, tw + pitch)
        m[n] += b.m
        s[n] += b.s
        J[n] += b.J
    return BodyArrays(m, s, J)


def node_bodies(spec: BladeSpec, mesh: Mesh) -> list[NodeBody]:
    """Lumped bodies of every node (eq. 18-24), node by node: the readable reference.

    Finite volume: each node carries the integral of its volume (`section_body`). Simpson: each
    element gives 1/6, 2/3, 1/6 of its length times the section values at its nodes (taken
    inside the element). Plus the deck's point masses at their nodes.
    """
    _check_lumping(spec)
    pitch = np.deg2rad(spec.pitch_deg)
    if spec.lumping == "simpson":
        zero = NodeBody(0.0, np.zeros(3), np.zeros((3, 3)))
        bodies = [zero] * mesh.n_nodes
        for e in range(mesh.n_elements):
            nodes = mesh.connectivity[e]
            le = (mesh.span[nodes[2]] - mesh.span[nodes[0]]) * spec.length
            for i, side in enumerate((1, 1, -1)):
                v = interpolate(spec.sections, mesh.span[nodes[i : i + 1]], side=side)
                w = SIMPSON_WEIGHTS[i] * le
                R = twist_rotation(v.twist_rad[0] + pitch)
                f = R @ np.array([0.0, v.cg[0, 0], v.cg[0, 1]])
                J = w * (R @ np.diag([v.Jx[0], v.Jy[0], v.Jz[0]]) @ R.T)
                m = w * float(v.m[0])
                bodies[nodes[i]] = bodies[nodes[i]] + NodeBody(m, m * f, J)
    else:
        lo, hi = node_volumes(mesh)
        bodies = [
            section_body(spec.sections, lo[n], hi[n], spec.length, pitch)
            for n in range(mesh.n_nodes)
        ]
    for pm, n in zip(spec.masses, point_mass_nodes(spec, mesh), strict=True):
        tw = float(interpolate(spec.sections, np.array([pm.span]), side=-1).twist_rad[0])
        bodies[n] = bodies[n] + point_body(pm, tw + pitch)
    return bodies


def bandwidths(rows: np.ndarray, cols: np.ndarray) -> tuple[int, int]:
    """Lower and upper bandwidth (kl, ku) of a sparsity pattern given by its entries' rows and
    columns: the largest row - col and col - row (0 for none)."""
    d = rows - cols
    return int(max(d.max(initial=0), 0)), int(max((-d).max(initial=0), 0))


@dataclass(frozen=True)
class Pattern:
    """The union sparsity pattern of K0, K2 and M, with each matrix's values on it.

    Built once per model (`BladeModel.pattern`) and shared by every solve of it: K(Omega) -
    sigma M at any speed and shift is one vector operation on ``k0, k2, m``, and its LAPACK band
    layout (the DOFs are numbered node by node along the blade, so the pattern is banded: an
    element couples three consecutive nodes) is computed once. This is the symbolic part of
    the factorisation that a fan-plot sweep reuses at every speed.

    Attributes:
        n: number of DOFs.
        indptr: (n + 1,) CSR row pointers of the pattern.
        indices: (nnz,) CSR column indices (sorted within each row).
        rows: (nnz,) row of every entry.
        k0, k2, m: (nnz,) values of K0, K2 and M on the pattern (0 where a matrix has none).
        kl, ku: lower and upper bandwidth (entries with row - col <= kl and col - row <= ku).
    """

    n: int
    indptr: np.ndarray
    indices: np.ndarray
    rows: np.ndarray
    k0: np.ndarray
    k2: np.ndarray
    m: np.ndarray
    kl: int
    ku: int

    @classmethod
    def of(cls, K0: sp.spmatrix, K2: sp.spmatrix, M: sp.spmatrix) -> Pattern:
        """The pattern of three square sparse matrices of one size.

        Args:
            K0, K2, M: (n, n) sparse matrices.

        Returns:
            Their union pattern with the values of each.
        """
        shared = cls._shared(K0, K2, M)
        if shared is not None:
            return shared
        pattern, _ = cls.union(K0, K2, M)
        return pattern

    @classmethod
    def union(cls, K0: sp.spmatrix, K2: sp.spmatrix, M: sp.spmatrix, *more: sp.spmatrix
              ) -> tuple[Pattern, list[np.ndarray]]:
        """The union pattern of K0, K2, M and more matrices, and the values of the others.

        Args:
            K0, K2, M: (n, n) sparse matrices (their values become ``k0``, ``k2``, ``m``).
            more: further (n, n) matrices on the same pattern (e.g. the gyroscopic and damping
                matrices of `bladecli.model.quadratic`).

        Returns:
            The pattern and the values of every matrix of ``more`` on it, (nnz,) each.
        """
        mats = [sp.coo_matrix(A) for A in (K0, K2, M, *more)]
        n = mats[0].shape[0]
        keys = [A.row.astype(np.int64) * n + A.col for A in mats]
        union = np.unique(np.concatenate(keys))
        rows = (union // n).astype(np.int64)
        cols = (union % n).astype(np.int32)
        values = []
        for A, key in zip(mats, keys, strict=True):
            v = np.zeros(union.size)
            np.add.at(v, np.searchsorted(union, key), A.data)
            values.append(v)
        indptr = np.zeros(n + 1, dtype=np.int32)
        np.add.at(indptr, rows + 1, 1)
        indptr = np.cumsum(indptr).astype(np.int32)
        kl, ku = bandwidths(rows, cols)
        pattern = cls(n, indptr, cols, rows, values[0], values[1], values[2], kl, ku)
        return pattern, values[3:]

    @classmethod
    def _shared(cls, K0: sp.spmatrix, K2: sp.spmatrix, M: sp.spmatrix) -> Pattern | None:
        """The pattern of `assemble`'s matrices without a union: K0 and K2 share one sorted CSR
        structure that contains M's entries. None when they do not."""
        if not (sp.isspmatrix_csr(K0) and sp.isspmatrix_csr(K2) and sp.isspmatrix_csr(M)):
            return None
        if not (K0.has_sorted_indices and np.array_equal(K0.indptr, K2.indptr)
                and np.array_equal(K0.indices, K2.indices)):
            return None
        n = K0.shape[0]
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(K0.indptr))
        kl, ku = bandwidths(rows, K0.indices)
        if np.array_equal(M.indptr, K0.indptr) and np.array_equal(M.indices, K0.indices):
            # M already on the pattern (the model about a steady state)
            return cls(n, K0.indptr, K0.indices, rows, K0.data, K2.data, M.data, kl, ku)
        keys = rows * n + K0.indices
        Mc = M.tocoo()
        mkeys = Mc.row.astype(np.int64) * n + Mc.col
        pos = np.searchsorted(keys, mkeys)
        pos = np.minimum(pos, keys.size - 1)
        if mkeys.size and not np.array_equal(keys[pos], mkeys):
            return None
        m = np.zeros(keys.size)
        np.add.at(m, pos, Mc.data)
        return cls(n, K0.indptr, K0.indices, rows, K0.data, K2.data, m, kl, ku)

    def values(self, omega2: float, shift: float = 0.0) -> np.ndarray:
        """Values of K0 + omega2 K2 - shift M on the pattern, (nnz,)."""
        return self.k0 + omega2 * self.k2 - shift * self.m

    def diagonal(self, values: np.ndarray) -> np.ndarray:
        """(n,) diagonal of a matrix on the pattern (0 where the pattern has no entry)."""
        d = np.zeros(self.n)
        d[self.rows[self.diagonal_entries]] = values[self.diagonal_entries]
        return d

    @cached_property
    def diagonal_entries(self) -> np.ndarray:
        """Indices of the pattern's diagonal entries, (<= n,)."""
        return np.flatnonzero(self.rows == self.indices)

    def csr(self, values: np.ndarray) -> sp.csr_matrix:
        """A CSR matrix with (a copy of) these values on (a copy of) the pattern: scipy may
        change a matrix's arrays in place (``eliminate_zeros`` compacts them)."""
        return sp.csr_matrix((values.copy(), self.indices.copy(), self.indptr.copy()),
                             shape=(self.n, self.n))

    def band(self, values: np.ndarray) -> np.ndarray:
        """LAPACK band storage of a matrix on the pattern, as ``dgbtrf`` takes it.

        Returns:
            (2 kl + ku + 1, n) array in Fortran order (LAPACK factorises it in place): entry
            (i, j) in row kl + ku + i - j, column j.
        """
        ab = np.zeros((2 * self.kl + self.ku + 1, self.n), order="F")
        ab.ravel(order="K")[self.band_index] = values
        return ab

    @cached_property
    def band_index(self) -> np.ndarray:
        """(nnz,) flat index of every entry in the (Fortran-ordered) storage of `band`."""
        ldab = 2 * self.kl + self.ku + 1
        return self.indices.astype(np.int64) * ldab + (self.kl + self.ku + self.rows
                                                       - self.indices)


@dataclass(frozen=True)
class BladeModel:
    """Assembled linear model of the rotating blade on its free DOFs.

    Attributes:
        spec: the blade it was built from.
        mesh: nodes and elements.
        M: (n, n) mass matrix (eq. 24), CSR, symmetric, block-diagonal per node.
        K0: (n, n) elastic stiffness plus root springs, CSR.
        K2: (n, n) stiffness per Omega^2: pre-stress (eq. 17) and centrifugal bodies, CSR.
        free: (n,) global DOF index (6 * node + dof) of every free DOF.
        tension: (n_elements, 2) centrifugal tension per Omega^2 at the evaluation points, kg m.
        body_arrays: lumped node bodies as arrays (mass, first moment, inertia of every node).
        basis: the hinge coordinates (`bladecli.model.hinges`): M, K0, K2 and every vector on
            the free DOFs are in the coordinates q with nodal DOFs x = T q; None (the default)
            when they are the nodal DOFs themselves (a hingeless root, the model about a
            steady state).
            With rigid strains (`bladecli.model.constraints`) a `StrainConstraints`: the
            coordinates are the independent ones, ``free`` their DOFs, and the operators of
            `congruence` and `material` are assembled on the unconstrained free DOFs
            (`carrier`).
        K0_low, K2_low: what the rounding of K0 and K2 to double left out of their sums, on
            the same pattern: the node sums of the element blocks on nodal DOFs
            (`_Scatter.matrix_split`), the nonlinear tangent's sums and frame transforms about
            a steady state (`bladecli.model.nonlinear.linearize`), and with rigid strains the
            congruences T^T K T (`StrainConstraints.reduce_split`). The eigen-solver's polish
            takes its residuals from K0 + K0_low + Omega^2 (K2 + K2_low) in extended
            precision. None in hinge coordinates and on hubs (K as stored). A copy of the
            model with other K0, K2 (``dataclasses.replace``) keeps them: they are below
            eps |K|, so a stale low part costs at most the accuracy of storing K in double.
    """

    spec: BladeSpec
    mesh: Mesh
    M: sp.csr_matrix
    K0: sp.csr_matrix
    K2: sp.csr_matrix
    free: np.ndarray
    tension: np.ndarray
    body_arrays: BodyArrays
    basis: RootBasis | StrainConstraints | None = None
    K0_low: sp.csr_matrix | None = None
    K2_low: sp.csr_matrix | None = None

    @cached_property
    def pattern(self) -> Pattern:
        """Union pattern of K0, K2 and M with their values and band layout (built on first use)."""
        return Pattern.of(self.K0, self.K2, self.M)

    @cached_property
    def n_inertial(self) -> int:
        """Number of free DOFs with inertia (a non-zero row of M): the most modes there are."""
        return int(np.count_nonzero(np.abs(self.M).sum(axis=1).A1 > 0.0))

    @cached_property
    def bodies(self) -> tuple[NodeBody, ...]:
        """Lumped node bodies, one `NodeBody` per node (built on first use)."""
        return tuple(self.body_arrays.body(n) for n in range(self.mesh.n_nodes))

    @property
    def n_dof(self) -> int:
        """Number of free DOFs."""
        return int(self.free.size)

    @property
    def carrier(self) -> np.ndarray:
        """Global DOF indices on which the operators of `congruence` are assembled
        (`block_matrix(mesh, model.carrier, ...)`): the free DOFs, and on a hub whose hinges
        sit inboard of the root also the root translations those hinges move
        (`bladecli.model.hinges.RootBasis.carrier`)."""
        if self.basis is None or self.basis.carrier is None:
            return self.free
        return self.basis.carrier  # a hub's, or the unconstrained DOFs of rigid strains

    def link_stiffness(self, node_mass: np.ndarray) -> sp.csr_matrix:
        """The geometric stiffness per Omega^2 of the rigid hub links under the centrifugal
        force of node masses ``node_mass`` (kg, per node; the model's, or a derivative of
        them), in the model's coordinates; zero without hub links."""
        if self.basis is None or not self.basis.hub:
            return sp.csr_matrix((self.n_dof, self.n_dof))
        return self.basis.link_stiffness(root_force_per_omega2(node_mass, self.mesh.radius))

    def stiffness(self, omega_rad_s: float) -> sp.csr_matrix:
        """K(Omega) = K0 + Omega^2 K2.

        Args:
            omega_rad_s: rotor speed, rad/s.
        """
        return (self.K0 + (omega_rad_s**2) * self.K2).tocsr()

    def physical(self, vec: np.ndarray) -> np.ndarray:
        """Coordinates -> nodal DOFs on the free DOFs, x = T q (`bladecli.model.hinges`).

        Args:
            vec: (n,) or (n, k) in the model's coordinates.
        """
        return vec if self.basis is None else self.basis.physical(vec)

    def coordinates(self, vec: np.ndarray) -> np.ndarray:
        """Nodal DOFs on the free DOFs -> the model's coordinates, q = T^-1 x.

        Args:
            vec: (n,) or (n, k) nodal DOFs on the free DOFs (e.g. ``shape.ravel()[free]``).
        """
        return vec if self.basis is None else self.basis.coordinates(vec)

    def congruence(self, A: sp.spmatrix) -> sp.csr_matrix:
        """An inertia- or stress-sized operator on the nodal free DOFs in the model's
        coordinates, T^T A T (`bladecli.model.hinges.RootBasis.congruence`)."""
        return sp.csr_matrix(A) if self.basis is None else self.basis.congruence(A)

    def material(self, A: sp.spmatrix) -> sp.csr_matrix:
        """A material operator (elastic stiffness, stiffness-proportional damping) on the
        nodal free DOFs in the model's coordinates (`bladecli.model.hinges.RootBasis.material`)."""
        return sp.csr_matrix(A) if self.basis is None else self.basis.material(A)

    def expand(self, vec: np.ndarray) -> np.ndarray:
        """Free-DOF vector(s) in the model's coordinates -> nodal array with zeros on the
        fixed DOFs (the hinge coordinates mapped back to nodal DOFs, `physical`).

        Args:
            vec: (n,) or (n, k) on free DOFs.

        Returns:
            (n_nodes, 6) or (n_nodes, 6, k).
        """
        nn = self.mesh.n_nodes
        x = self.physical(vec)
        full = np.zeros((nn * NDOF, *x.shape[1:]), dtype=x.dtype)
        full[self.carrier if isinstance(self.basis, StrainConstraints) else self.free] = x
        if self.basis is not None and self.basis.hub:
            # the root translations the hub's hinges move
            full[self.basis.carrier[self.basis.slaved]] = self.basis.slaved_values(vec)
        return full.reshape((nn, NDOF, *x.shape[1:]))


def _eval_stiffness(spec: BladeSpec, mesh: Mesh, e: int) -> np.ndarray:
    """Section stiffness at the two evaluation points of element e, in blade axes (eq. 11)."""
    n1, _, n3 = mesh.connectivity[e]
    s1, s3 = mesh.span[n1], mesh.span[n3]
    s_eval = 0.5 * (s1 + s3) + 0.5 * (s3 - s1) * XI_EVAL
    v = interpolate(spec.sections, s_eval)
    pitch = np.deg2rad(spec.pitch_deg)
    return np.stack([rotate_stiffness(v.D[k], v.twist_rad[k] + pitch) for k in range(2)])


def evaluation_stiffnesses(spec: BladeSpec, mesh: Mesh) -> np.ndarray:
    """Section stiffness at the two evaluation points of every element, blade axes (eq. 11).

    Returns:
        (n_elements, 2, 6, 6).
    """
    conn = mesh.connectivity
    s1, s3 = mesh.span[conn[:, 0]], mesh.span[conn[:, 2]]
    s_eval = 0.5 * (s1 + s3)[:, None] + 0.5 * (s3 - s1)[:, None] * XI_EVAL
    v = interpolate(spec.sections, s_eval.ravel())
    pitch = np.deg2rad(spec.pitch_deg)
    return rotate_stiffnesses(v.D, v.twist_rad + pitch).reshape(-1, 2, 6, 6)


def _free_dofs(spec: BladeSpec, ndof: int) -> np.ndarray:
    keep = np.ones(ndof, dtype=bool)
    keep[: len(spec.root_fixed)] = ~np.array(spec.root_fixed, dtype=bool)
    free = np.flatnonzero(keep)
    if free.size == 0:
        raise ModelError("every DOF is fixed: the blade has nothing to vibrate")
    return free


def block_matrix(
    mesh: Mesh,
    free: np.ndarray,
    element_blocks: np.ndarray | None = None,
    elements: np.ndarray | None = None,
    node_blocks: np.ndarray | None = None,
    nodes: np.ndarray | None = None,
) -> sp.csr_matrix:
    """Sum of element (18 x 18) and node (6 x 6) blocks as a CSR matrix on the free DOFs.

    Args:
        mesh: the mesh (its connectivity places the element blocks).
        free: (n,) global index of every free DOF.
        element_blocks: (k, 18, 18) blocks of the elements ``elements`` (default all).
        elements: (k,) element indices.
        node_blocks: (j, 6, 6) blocks of the nodes ``nodes`` (default all).
        nodes: (j,) node indices.

    Returns:
        (n, n) matrix; entries on fixed DOFs are dropped.
    """
    to_free = np.full(mesh.n_nodes * NDOF, -1)
    to_free[free] = np.arange(free.size)
    rows, cols, vals = [], [], []
    if element_blocks is not None and len(element_blocks):
        conn = mesh.connectivity if elements is None else mesh.connectivity[elements]
        idx = to_free[(NDOF * conn[:, :, None] + np.arange(NDOF)).reshape(-1, 3 * NDOF)]
        rows.append(np.broadcast_to(idx[:, :, None], element_blocks.shape).ravel())
        cols.append(np.broadcast_to(idx[:, None, :], element_blocks.shape).ravel())
        vals.append(element_blocks.ravel())
    if node_blocks is not None and len(node_blocks):
        at = np.arange(mesh.n_nodes) if nodes is None else np.asarray(nodes)
        idx = to_free[NDOF * at[:, None] + np.arange(NDOF)]
        rows.append(np.broadcast_to(idx[:, :, None], node_blocks.shape).ravel())
        cols.append(np.broadcast_to(idx[:, None, :], node_blocks.shape).ravel())
        vals.append(node_blocks.ravel())
    n = free.size
    if not vals:
        return sp.csr_matrix((n, n))
    r, c, v = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
    keep = (r >= 0) & (c >= 0)
    return sp.csr_matrix((v[keep], (r[keep], c[keep])), shape=(n, n))


@dataclass(frozen=True)
class _Scatter:
    """How a COO list of fixed rows and columns sums into one CSR matrix: the per-mesh part of
    the assembly, computed once (`_layout`) and reused by every model of that mesh.

    Attributes:
        n: matrix size.
        keep: (k,) the COO entries on free DOFs (the others are dropped).
        slot: (kept,) index in the CSR data of every kept entry (duplicates share a slot).
        indptr, indices: the CSR structure, column indices sorted within each row.
    """

    n: int
    keep: np.ndarray
    slot: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray

    @classmethod
    def of(cls, rows: np.ndarray, cols: np.ndarray, n: int) -> _Scatter:
        """The scatter of COO entries at ``rows, cols`` (-1 on a fixed DOF) into (n, n)."""
        keep = (rows >= 0) & (cols >= 0)
        keys = rows[keep].astype(np.int64) * n + cols[keep]
        unique, slot = np.unique(keys, return_inverse=True)
        counts = np.bincount(unique // n, minlength=n)
        indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
        return cls(n, keep, slot.ravel(), indptr, (unique % n).astype(np.int32))

    def matrix(self, values: np.ndarray) -> sp.csr_matrix:
        """The CSR matrix of COO ``values`` (one per entry of the list), duplicates summed in
        the order of the list."""
        data = np.bincount(self.slot, weights=values[self.keep], minlength=self.indices.size)
        return sp.csr_matrix((data, self.indices.copy(), self.indptr.copy()),
                             shape=(self.n, self.n))

    def matrix_split(self, values: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """`matrix` (the same double sums) and what their rounding left out: the low part,
        (the sums in np.longdouble) - (the double sums), on the same pattern
        (`BladeModel.K0_low`)."""
        hi = self.matrix(values)
        order = np.argsort(self.slot, kind="stable")
        starts = np.flatnonzero(np.r_[True, np.diff(self.slot[order]) != 0])
        with np.errstate(over="ignore", invalid="ignore"):
            sums = np.add.reduceat(values[self.keep][order].astype(np.longdouble), starts)
            low = (sums - hi.data.astype(np.longdouble)).astype(float)
        low[~np.isfinite(low)] = 0.0  # an overflowing entry: reported by _check_finite
        return hi, sp.csr_matrix((low, self.indices.copy(), self.indptr.copy()),
                                 shape=(self.n, self.n))


@dataclass(frozen=True)
class _Layout:
    """The scatters of `assemble`: K0 and K2 (element blocks, node blocks, root springs, one
    pattern) and M (node blocks), and what `Pattern` needs beyond the values.

    Attributes:
        k, m: the scatters.
        rows: (nnz,) row of every entry of K's pattern.
        m_slot: (nnz of M,) position of every entry of M in K's pattern (M's node blocks are
            part of it).
        kl, ku: lower and upper bandwidth of K's pattern.
    """

    k: _Scatter
    m: _Scatter
    rows: np.ndarray
    m_slot: np.ndarray
    kl: int
    ku: int

    @classmethod
    def of(cls, k: _Scatter, m: _Scatter) -> _Layout:
        """The layout of the two scatters (M's pattern inside K's)."""
        n = k.n
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(k.indptr))
        keys = rows * n + k.indices
        m_rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(m.indptr))
        m_slot = np.searchsorted(keys, m_rows * n + m.indices)
        return cls(k, m, rows, m_slot, *bandwidths(rows, k.indices))

    def pattern(self, K0: sp.csr_matrix, K2: sp.csr_matrix, M: sp.csr_matrix) -> Pattern:
        """The `Pattern` of matrices built by `k` and `m` (as `Pattern.of` finds it)."""
        m = np.zeros(K0.data.size)
        m[self.m_slot] += M.data
        return Pattern(self.k.n, K0.indptr, K0.indices, self.rows, K0.data, K2.data, m,
                       self.kl, self.ku)


_LAYOUTS: dict[tuple[bytes, bytes, int], _Layout] = {}
_LAYOUT_CACHE_ENTRIES = 2_000_000
"""Most COO entries the cached layouts hold together (10 to 15 bytes each, 30 MB at most; a
200-element layout has 100 000, a 1000-element one 570 000); the oldest are dropped first."""


def _layout(mesh: Mesh, free: np.ndarray) -> _Layout:
    """The assembly layout of a mesh and its free DOFs, from a small cache (tailoring steps,
    finite-difference twins, the variants of a batch and a refinement that comes back to a mesh
    assemble the same meshes again)."""
    conn = np.ascontiguousarray(mesh.connectivity)
    key = (conn.tobytes(), np.ascontiguousarray(free).tobytes(), mesh.n_nodes)
    layout = _LAYOUTS.get(key)
    if layout is not None:
        return layout
    nn = mesh.n_nodes
    nf = free.size
    # global DOF -> free DOF index (-1 on a fixed DOF)
    to_free = np.full(nn * NDOF, -1)
    to_free[free] = np.arange(nf)
    e_idx = to_free[(NDOF * conn[:, :, None] + np.arange(NDOF)).reshape(-1, 3 * NDOF)]
    n_idx = to_free[(NDOF * np.arange(nn)[:, None] + np.arange(NDOF))]
    e_shape = (e_idx.shape[0], 3 * NDOF, 3 * NDOF)
    n_shape = (nn, NDOF, NDOF)
    er = np.broadcast_to(e_idx[:, :, None], e_shape).ravel()
    ec = np.broadcast_to(e_idx[:, None, :], e_shape).ravel()
    nr = np.broadcast_to(n_idx[:, :, None], n_shape).ravel()
    nc = np.broadcast_to(n_idx[:, None, :], n_shape).ravel()
    root = n_idx[0]
    layout = _Layout.of(
        _Scatter.of(np.concatenate([er, nr, root]), np.concatenate([ec, nc, root]), nf),
        _Scatter.of(nr, nc, nf),
    )
    _LAYOUTS[key] = layout
    while sum(v.k.keep.size + v.m.keep.size for v in _LAYOUTS.values()) > _LAYOUT_CACHE_ENTRIES:
        if len(_LAYOUTS) == 1:  # one mesh larger than the budget is not kept
            _LAYOUTS.clear()
            break
        _LAYOUTS.pop(next(iter(_LAYOUTS)))
    return layout


def assemble(
    spec: BladeSpec, elements: int | None = None, *, mesh: Mesh | None = None
) -> BladeModel:
    """Build the model of a blade (assemble once; solve at any speed): `assemble_unconstrained`,
    reduced to the admissible motions of its rigid strains (`constrain`) when it has any."""
    model = assemble_unconstrained(spec, elements, mesh=mesh)
    return constrain(model) if spec.sections.constrained else model


def constrain(model: BladeModel) -> BladeModel:
    """The model reduced to the motions its rigid strains admit (``EA: rigid``, ``GAy/GAz:
    rigid``): M, K0, K2 by the congruence T^T A T of `bladecli.model.constraints`, the
    coordinates those of `StrainConstraints` (a subset of the free DOFs, ``BladeModel.free``).

    Raises:
        ModelError: a hub whose hinges sit inboard of the root (not supported with rigid
            strains).
    """
    if model.basis is not None and model.basis.hub:
        raise ModelError(
            f"blade {model.spec.name!r}: a rigid EA, GAy or GAz (sections) is not supported "
            "with hub hinges inboard of the blade root (rotor.hub); give the stiffness a "
            "number, or put the hinges at the root (rotor.root: articulated)")
    mesh = model.mesh
    c = strain_constraints(model.spec, mesh.x, mesh.span, mesh.connectivity, model.free,
                           model.basis)
    K0, K0_low = c.reduce_split(model.K0, model.K0_low)
    K2, K2_low = c.reduce_split(model.K2, model.K2_low)
    return BladeModel(spec=model.spec, mesh=mesh, M=c.reduce(model.M), K0=K0, K2=K2,
                      free=model.free[c.keep], tension=model.tension,
                      body_arrays=model.body_arrays, basis=c, K0_low=K0_low, K2_low=K2_low)


# products of values near the ends of the floating-point range overflow: _check_finite reports
# that as one ModelError instead of numpy's warnings
@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def assemble_unconstrained(
    spec: BladeSpec, elements: int | None = None, *, mesh: Mesh | None = None
) -> BladeModel:
    """Build the model of a blade on its free DOFs, rigid strains (if any) not yet constrained.

    Every element and node operator is evaluated for all elements (nodes) at once, and each
    global matrix is built from one COO triplet list restricted to the free DOFs; the result
    equals the element-by-element `assemble_reference` to round-off.

    Args:
        spec: the blade.
        elements: override of the number of elements.
        mesh: assemble on this mesh instead of building one (``elements`` is then ignored).
            Used to compare two blades node by node, e.g. a finite-difference twin of an
            analytic derivative whose perturbed table has steps that `build_mesh` would make
            element boundaries. Point masses go to the nearest node.

    Returns:
        The assembled model.

    Raises:
        ModelError: fewer than one element, an unknown lumping, every DOF fixed, or matrices
            that overflow the floating-point range.
    """
    _check_lumping(spec)
    mesh = build_mesh(spec, elements) if mesh is None else mesh
    nn = mesh.n_nodes
    ndof = nn * NDOF
    free = _free_dofs(spec, ndof)
    bodies = lumped_bodies(spec, mesh)
    T2 = tension_per_omega2(bodies.m, mesh.radius, mesh.connectivity)
    conn = mesh.connectivity
    le = mesh.x[conn[:, 2]] - mesh.x[conn[:, 0]]
    Ke = elastic_stiffnesses(le, evaluation_stiffnesses(spec, mesh))
    Kp = prestress_stiffnesses(le, T2)
    Mb = mass_blocks(bodies)
    Kc = centrifugal_blocks(bodies, mesh.radius)

    springs = np.asarray(spec.root_springs, dtype=float)
    basis = RootBasis.of(straight_positions(mesh.x), free, spec.hinge_offsets)
    if basis.hub:
        return _assemble_hub(spec, mesh, free, basis, bodies, T2, Ke, Kp, Mb, Kc, springs)
    layout = _layout(mesh, free)
    # K0 and K2 on one pattern (element blocks, node blocks, root springs), so that
    # K(Omega) = K0 + Omega^2 K2 keeps it
    k0 = np.concatenate([Ke.ravel(), np.zeros(Mb.size), springs])
    k2 = np.concatenate([Kp.ravel(), Kc.ravel(), np.zeros(NDOF)])
    M = layout.m.matrix(Mb.ravel())
    if basis.identity:
        # the node sums of the element blocks, and what their rounding left out (the
        # eigen-solver's polish takes its residuals from both: BladeModel.K0_low)
        K0, K0_low = layout.k.matrix_split(k0)
        K2, K2_low = layout.k.matrix_split(k2)
        _check_finite(spec, K0, K2, M)
        model = BladeModel(spec=spec, mesh=mesh, M=M, K0=K0, K2=K2, free=free, tension=T2,
                           body_arrays=bodies, K0_low=K0_low, K2_low=K2_low)
        # the cached `BladeModel.pattern`, from the mesh's layout instead of a search of the
        # matrices (a copy by dataclasses.replace computes its own)
        model.__dict__["pattern"] = layout.pattern(K0, K2, M)
        return model
    # a free root DOF: hinge coordinates (`bladecli.model.hinges`), the material stiffness on
    # the relative coordinates only, everything else transformed
    n_inertial = _n_inertial(M)
    k_springs = np.zeros(k0.size)
    k_springs[-NDOF:] = springs
    k0[-NDOF:] = 0.0
    K0 = basis.material(layout.k.matrix(k0)) + layout.k.matrix(k_springs)
    K2 = basis.congruence(layout.k.matrix(k2))
    M = basis.congruence(M)
    _check_finite(spec, K0, K2, M)
    model = BladeModel(spec=spec, mesh=mesh, M=M, K0=K0.tocsr(), K2=K2, free=free, tension=T2,
                       body_arrays=bodies, basis=basis)
    model.__dict__["n_inertial"] = n_inertial
    return model


def _assemble_hub(spec: BladeSpec, mesh: Mesh, free: np.ndarray, basis: RootBasis,
                  bodies: BodyArrays, T2: np.ndarray, Ke: np.ndarray, Kp: np.ndarray,
                  Mb: np.ndarray, Kc: np.ndarray, springs: np.ndarray) -> BladeModel:
    """`assemble` of a blade on a hub whose hinges sit inboard of its root
    (`BladeSpec.hinge_offsets`): the operators on the carrier DOFs (the free DOFs and the root
    translations the hinges move), transformed by T; the material stiffness on the relative
    coordinates; the hinge springs on the hinge angles; and the geometric stiffness of the
    rigid links under the blade's centrifugal force (`RootBasis.link_stiffness`)."""
    carrier = basis.carrier
    layout = _layout(mesh, carrier)
    zeros = np.zeros(NDOF)
    k0 = np.concatenate([Ke.ravel(), np.zeros(Mb.size), zeros])
    k2 = np.concatenate([Kp.ravel(), Kc.ravel(), zeros])
    Mc = layout.m.matrix(Mb.ravel())
    on_free = np.isin(carrier, free)
    n_inertial = _n_inertial(Mc[on_free][:, on_free])
    hinge_springs = np.zeros(free.size)
    hinge_springs[basis.root] = springs[free[basis.root]]
    K0 = basis.material(layout.k.matrix(k0)) + sp.diags(hinge_springs, format="csr")
    K2 = basis.congruence(layout.k.matrix(k2)) + basis.link_stiffness(
        root_force_per_omega2(bodies.m, mesh.radius))
    M = basis.congruence(Mc)
    _check_finite(spec, K0, K2, M)
    model = BladeModel(spec=spec, mesh=mesh, M=M, K0=K0.tocsr(), K2=K2.tocsr(), free=free,
                       tension=T2, body_arrays=bodies, basis=basis)
    model.__dict__["n_inertial"] = n_inertial
    return model


def root_force_per_omega2(node_mass: np.ndarray, node_radius: np.ndarray) -> float:
    """The blade's centrifugal force per Omega^2, kg m: sum m_n r_n over every node, the root
    node's included (the tension the rigid hub links carry to the hub, `bladecli.model.
    prestress`)."""
    return float(np.sum(node_mass * node_radius))


def _n_inertial(M: sp.spmatrix) -> int:
    """Free nodal DOFs with inertia (a non-zero row of the nodal M), `BladeModel.n_inertial`:
    the hinge coordinates give a massless root rotation the blade's inertia, but not more
    modes."""
    return int(np.count_nonzero(np.abs(M).sum(axis=1).A1 > 0.0))


def _check_finite(spec: BladeSpec, K0: sp.spmatrix, K2: sp.spmatrix, M: sp.spmatrix) -> None:
    """Raise a ModelError when an assembled matrix holds an infinity or a NaN."""
    for name, matrix in (("stiffness", K0), ("centrifugal stiffness", K2), ("mass", M)):
        if not np.all(np.isfinite(matrix.data)):
            raise ModelError(
                f"the {name} matrix of blade {spec.name!r} overflows the floating-point range "
                "(about 1.8e308): a section property, point mass, radius or span is so large, "
                "or so small, that products of it do; check the magnitudes of the deck's values"
            )


def assemble_reference(
    spec: BladeSpec, elements: int | None = None, *, mesh: Mesh | None = None
) -> BladeModel:
    """`assemble`, element by element and node by node: the readable reference.

    Loops over the elements (`elastic_stiffness`, `prestress_stiffness`) and the nodes
    (`node_bodies`, `mass_block`, `centrifugal_block`) in the paper's form. About 1 ms per
    element; the tests check that `assemble` gives the same matrices.

    Args:
        spec: the blade.
        elements: override of the number of elements.
        mesh: assemble on this mesh instead of building one.

    Returns:
        The assembled model.
    """
    mesh = build_mesh(spec, elements) if mesh is None else mesh
    nn, ne = mesh.n_nodes, mesh.n_elements
    ndof = nn * NDOF
    bodies = node_bodies(spec, mesh)
    node_mass = np.array([b.m for b in bodies])
    T2 = tension_per_omega2(node_mass, mesh.radius, mesh.connectivity)

    rows, cols, k0, k2 = [], [], [], []
    for e in range(ne):
        n1, _, n3 = mesh.connectivity[e]
        le = mesh.x[n3] - mesh.x[n1]
        Ke = elastic_stiffness(le, _eval_stiffness(spec, mesh, e))
        Kp = prestress_stiffness(le, T2[e])
        idx = (NDOF * mesh.connectivity[e][:, None] + np.arange(NDOF)).ravel()
        r, c = np.meshgrid(idx, idx, indexing="ij")
        rows.append(r.ravel())
        cols.append(c.ravel())
        k0.append(Ke.ravel())
        k2.append(Kp.ravel())
    m_rows, m_cols, m_vals = [], [], []
    for n, body in enumerate(bodies):
        idx = NDOF * n + np.arange(NDOF)
        r, c = np.meshgrid(idx, idx, indexing="ij")
        m_rows.append(r.ravel())
        m_cols.append(c.ravel())
        m_vals.append(mass_block(body).ravel())
        rows.append(r.ravel())
        cols.append(c.ravel())
        k0.append(np.zeros(NDOF * NDOF))
        k2.append(centrifugal_block(body, float(mesh.radius[n])).ravel())
    springs = np.zeros(NDOF * NDOF)
    springs[:: NDOF + 1] = spec.root_springs
    S = sp.coo_matrix((springs, (np.repeat(np.arange(NDOF), NDOF), np.tile(np.arange(NDOF),
                                                                           NDOF))),
                      shape=(ndof, ndof)).tocsr()

    R = np.concatenate(rows)
    Cc = np.concatenate(cols)
    K0 = sp.coo_matrix((np.concatenate(k0), (R, Cc)), shape=(ndof, ndof)).tocsr()
    K2 = sp.coo_matrix((np.concatenate(k2), (R, Cc)), shape=(ndof, ndof)).tocsr()
    M = sp.coo_matrix(
        (np.concatenate(m_vals), (np.concatenate(m_rows), np.concatenate(m_cols))),
        shape=(ndof, ndof),
    ).tocsr()
    free = _free_dofs(spec, ndof)
    arrays = BodyArrays(node_mass, np.array([b.s for b in bodies]),
                        np.array([b.J for b in bodies]))
    # the hinge coordinates of a free root (`bladecli.model.hinges`), about the hub's hinges
    basis = RootBasis.of(straight_positions(mesh.x), free, spec.hinge_offsets)
    carrier = basis.carrier if basis.hub else free
    sub = np.ix_(carrier, carrier)
    K2t = basis.congruence(K2[sub])
    if basis.hub:
        K2t = K2t + basis.link_stiffness(root_force_per_omega2(node_mass, mesh.radius))
    model = BladeModel(
        spec=spec,
        mesh=mesh,
        M=basis.congruence(M[sub]),
        K0=(basis.material(K0[sub]) + S[np.ix_(free, free)]).tocsr(),
        K2=K2t.tocsr(),
        free=free,
        tension=T2,
        body_arrays=arrays,
        basis=None if basis.identity else basis,
    )
    return constrain(model) if spec.sections.constrained else model
