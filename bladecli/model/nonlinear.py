"""The geometrically exact finite-volume blade: its static residual, tangent and mass.

The paper linearises the finite-volume beam of Ghiringhelli et al. about an undeformed straight
radial blade under its centrifugal tension (eq. 9-17). A coned, prebent or swept blade is not in
equilibrium undeformed, so its modes are computed about the deflected, loaded state: this module
writes the nonlinear static equilibrium of the same discrete model (same nodes, evaluation
points, arms, lumped bodies) for finite displacements and rotations; `bladecli.solvers.steady`
solves it and `linearize` turns the solution into a `BladeModel` for the eigen-solver.

Unknowns q, six per node:

* nodes n >= 1: displacement u_n (hub frame, m) and rotation vector theta_n (hub frame, rad)
  of the node's frame from its reference axis frame: ``R_n = exp([theta_n x]) R0_n``;
* the root node: displacement u_0 in the coned root frame, and the hinge angles (pitch rx,
  flap ry, lag rz) of an articulated hub, flap hinge inboard of the lag hinge inboard of the
  pitch bearing: ``R_0 = C R_y(ry) R_z(rz) R_x(rx) C^T R0_0`` (C: `geometry.cone_rotation`);
  on a hub (``rotor.hub``) the hinges and the pitch bearing each at its own radius, in their
  order, turning the rigid links outboard of them, so that x_0 moves with the angles too
  (`HubChain`, eq. N5). Fixed root DOFs stay 0; root springs act on these coordinates.

Residual (the equilibrium of every node's finite volume, ``r = h + F_ext = 0``, as in
`bladecli.model.beam` where ``K = -dh/dq``):

* strains at the evaluation points (eq. 2 and 16, finite form): with
  ``p_k' = sum_i N_i'(xi_k) x_i / J_k`` (J_k = ds/dxi of the reference geometry) and
  ``theta_k = sum_i N_i(xi_k) theta_i``, ``R_k = exp([theta_k x]) R0_k``:
  ``eps = R_k^T p_k' - e_1`` and ``kappa = R0_k^T T(theta_k)^T theta_k'``                   (N1)
  (T the tangent operator of `geometry.tangent_operator`; the reference state is strain free,
  R0_k e_1 = X_k' the unit tangent of the reference axis). eps is evaluated as
  ``R0_k^T (exp([theta_k x]) - I)^T X_k' + R_k^T u_k'`` (u the displacements): the same number
  without the cancellation of two O(1) terms, whose round-off (eps |x| / h in p_k') times an
  axial stiffness of 1e17 N (the BModes convention EA = 1e6 EI) was a force error of 1e4 N,
  more than the tension outboard on fine meshes (issue 22);
* internal loads (eq. 11): ``[F_k; M_k] = R_k D_k [eps; kappa]`` with D_k the section stiffness
  in the axis frame (twist included);                                                      (N2)
* arms (eq. 7-8, §5.2 of the reference notes): node 1 receives F_I and (p_I - x_1) x F_I + M_I,
  node 2 F_II - F_I and M_II - M_I + (p_II - x_2) x F_II - (p_I - x_2) x F_I, node 3 -F_II and
  -(p_II - x_3) x F_II - M_II, with the current p_k and x_i;                                (N3)
* the lumped bodies (eq. 18-24) in the rotating frame, Omega = Omega e_z: centrifugal force
  ``m Omega^2 P c`` at the centre of mass c = x_n + R_n f~_n (P = diag(1, 1, 0)), and its
  moment about the node, ``Omega^2 (S x P x_n - e_z x (J e_z))`` with S = R_n s~_n the first
  moment and J = R_n J~_n R_n^T the inertia about the node: the moment of the offset centre of
  mass and the propeller moment of the section inertia together (`body_loads`).           (N4)
* the external loads (`bladecli.model.loads`: the deck's user loads, ``loads:``), times the
  load factor of the continuation (1 at a solved state); follower loads turn with their
  node's frame, and their load stiffness enters the tangent (eq. L1-L3).

Every term is written with analytic numpy functions (the Rodrigues coefficients in theta.theta),
so the tangent ``K = -dr/dq`` is its complex-step derivative, exact to round-off (not a finite
difference): material stiffness, geometric stiffness of the actual internal loads, and the load
stiffness of the displaced and rotated bodies (propeller moments included) all come out of the
one residual. Each element's loads depend on its three nodes and each body's on its node, so
18 + 6 complex perturbations, batched over all elements and nodes, give the whole Jacobian
(`NonlinearBlade.jacobian`; the whole-residual complex step on a five-colouring of the nodes
is kept as its reference, `_jacobian_coloured`).

At the undeformed state of a straight radial blade without centre-of-mass offsets or twist the
linearisation reduces to the paper's model (`bladecli.model.assembly`): the tests check it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Literal, overload

import numpy as np
import scipy.sparse as sp

from bladecli.errors import ModelError
from bladecli.model.aero import AeroLoads
from bladecli.model.assembly import (
    NDOF,
    BladeModel,
    Mesh,
    Pattern,
    bandwidths,
    build_mesh,
    evaluation_stiffnesses,
    lumped_bodies,
    lumping_stations,
)
from bladecli.model.beam import XI_EVAL, shape_functions
from bladecli.model.bodyloads import PLANE as _PLANE
from bladecli.model.bodyloads import body_loads
from bladecli.model.bodyloads import cross as _cross
from bladecli.model.geometry import (
    Axis,
    rotation_and_tangent,
    rotation_increment,
    rotation_matrix,
    skews,
    tangent_operator,
)
from bladecli.model.hinges import ROUNDOFF_MAX, RootBasis, roundoff_bound
from bladecli.model.inertia import BodyArrays, Stations, mass_blocks
from bladecli.model.loads import NodeLoads, UserLoads
from bladecli.model.spec import RIGID_NAMES, BladeSpec

_E1 = np.array([1.0, 0.0, 0.0])
_EZ = np.array([0.0, 0.0, 1.0])
_H = 1e-30
"""Complex step: far below round-off of any term, so the derivative is exact to round-off."""
_COLOURS = 5
"""Nodes n and n + 5 never share an element: a colouring of the Jacobian's columns."""

_NE = np.stack([shape_functions(x)[0] for x in XI_EVAL])  # (2, 3) N_i(xi_k)
_DNE = np.stack([shape_functions(x)[1] for x in XI_EVAL])  # (2, 3) dN_i/dxi(xi_k)
_DN_NODES = np.stack([shape_functions(x)[1] for x in (-1.0, 0.0, 1.0)])  # (3, 3) at the nodes


def _selections() -> tuple[np.ndarray, ...]:
    """Maps from an element's 18 DOFs (x_a, theta_a, x_b, theta_b, x_c, theta_c) to the
    interpolated position and rotation vector at the two evaluation points and to their
    derivatives in xi: (2, 3, 18) each (divide the xi-derivatives by the Jacobian)."""
    out = np.zeros((4, 2, 3, 3 * NDOF))
    for i in range(3):
        for k in range(2):
            out[0, k, :, NDOF * i:NDOF * i + 3] = _NE[k, i] * np.eye(3)
            out[1, k, :, NDOF * i + 3:NDOF * i + 6] = _NE[k, i] * np.eye(3)
            out[2, k, :, NDOF * i:NDOF * i + 3] = _DNE[k, i] * np.eye(3)
            out[3, k, :, NDOF * i + 3:NDOF * i + 6] = _DNE[k, i] * np.eye(3)
    return tuple(out)


_SELECT = _selections()
"""Position, rotation-vector and their xi-derivative maps of `NonlinearBlade.element_tangent`."""
_NODE_X = np.zeros((3, 3, 3 * NDOF))
"""(3 nodes, 3, 18): the position of each node of an element among its 18 DOFs."""
for _i in range(3):
    _NODE_X[_i, :, NDOF * _i:NDOF * _i + 3] = np.eye(3)


def _elementary(axis: int, angle: np.ndarray) -> np.ndarray:
    """Rotation matrices about a coordinate axis by angles (..., ), complex safe."""
    c, s = np.cos(angle), np.sin(angle)
    R = np.zeros((*np.shape(angle), 3, 3), dtype=np.result_type(angle, float))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def hinge_rotation(angles: np.ndarray) -> np.ndarray:
    """Rotation of the root in the coned root frame from its hinge angles.

    Flap hinge inboard of the lag hinge inboard of the pitch bearing:
    ``R_y(ry) R_z(rz) R_x(rx)``.

    Args:
        angles: (..., 3) hinge angles (rx, ry, rz), rad.

    Returns:
        (..., 3, 3) rotation matrices (coned root frame components).
    """
    return (_elementary(1, angles[..., 1]) @ _elementary(2, angles[..., 2])
            @ _elementary(0, angles[..., 0]))


def hinge_axes(angles: np.ndarray) -> np.ndarray:
    """Spatial rotation increments (coned frame) per hinge-angle increment.

    Returns:
        (..., 3, 3) matrix whose columns are the axes of the pitch, flap and lag hinges:
        ``dphi = H d(rx, ry, rz)``: rx about R_y R_z e_x, ry about e_y, rz about R_y e_z.
    """
    Ry = _elementary(1, angles[..., 1])
    Rz = _elementary(2, angles[..., 2])
    H = np.zeros((*angles.shape[:-1], 3, 3), dtype=angles.dtype)
    H[..., :, 0] = (Ry @ Rz)[..., :, 0]
    H[..., 1, 1] = 1.0
    H[..., :, 2] = Ry[..., :, 2]
    return H


@dataclass(frozen=True)
class HubChain:
    """The root's kinematics on a hub: its joints in sequence, each at its own radius (N5).

    The hub is a chain from the rotation axis out to the blade root: rigid massless links along
    the current pitch axis, the precone C (a fixed turn, at the rotor apex for
    ``precone_origin: apex``, at the blade root for ``root``) and the joints (flap hinge ry, lag
    hinge rz, pitch bearing rx), each turning everything outboard of it, sorted by radius (the
    precone first among equal radii, then the joints in the order of ``rotor.hub``, the pitch
    bearing last). Walking out from the apex with frame F = I and point p = 0, at each element
    of radius rho: ``p += (rho - rho_prev) F e_1``, then F = F C or ``F = F E_d(a_d)`` (E_d the
    elementary rotation about axis d); at the end ``p += (r0 - rho_last) F e_1``. So

        x_0 = X_0 + C u_0 + (p(a) - p(0)),   R_0 = F(a) C^T R0_0,
        w_d = F_before_d e_d,   dx_0/da_d = w_d x (x_0 - p_d)                             (N5)

    (w_d the spatial axis of joint d, p_d its point). Without ``rotor.hub`` (``root:
    articulated``) the joints are flap, lag, pitch at the root: ``R_0 = C R_y R_z R_x C^T R0_0``
    (`hinge_rotation`), x_0 = X_0 + C u_0. A root rotation without a joint of the hub (fixed)
    gets a joint of angle 0 at the root, so its row still holds the moment about that axis.

    Attributes:
        joints: ((dof, radius), ...) the joints and ``(-1, radius)`` for the precone, inboard
            to outboard, m.
        cone: (3, 3) C, coned root frame -> hub frame.
        root_radius: r0, m.
    """

    joints: tuple[tuple[int, float], ...]
    cone: np.ndarray
    root_radius: float

    @classmethod
    def of(cls, spec: BladeSpec, cone: np.ndarray) -> HubChain:
        """The chain of a blade's hub (`BladeSpec.hub`, or the hinges at the root)."""
        r0 = float(spec.root_radius)
        joints = [(h.dof, float(h.radius)) for h in spec.hub]
        have = {d for d, _ in joints}
        joints += [(d, r0) for d in (4, 5, 3) if d not in have]
        cone_at = r0 if spec.precone_origin == "root" else 0.0
        ordered = sorted([(-1, cone_at), *joints], key=lambda j: j[1])
        return cls(tuple(ordered), cone, r0)

    def walk(self, a: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The chain at hinge angles a, (B, 3) (rx, ry, rz), real or complex.

        Returns:
            p (B, 3) the root point (hub frame, from the apex), F (B, 3, 3) the frame after the
            last joint, W (B, 3, 3) the joints' spatial axes w_d in columns (rx, ry, rz), Lam
            (B, 3, 3) dx_0/da_d in columns, D (B, 3, 3) the arms x_0 - p_d in columns.
        """
        B = a.shape[0]
        p = np.zeros((B, 3), dtype=a.dtype)
        F = np.broadcast_to(np.eye(3, dtype=a.dtype), (B, 3, 3))
        W = np.zeros((B, 3, 3), dtype=a.dtype)
        points = np.zeros((B, 3, 3), dtype=a.dtype)
        prev = 0.0
        for d, radius in self.joints:
            p = p + (radius - prev) * F[:, :, 0]
            prev = radius
            if d < 0:
                F = F @ self.cone
                continue
            W[:, :, d - 3] = F[:, :, d - 3]
            points[:, :, d - 3] = p
            F = F @ _elementary(d - 3, a[:, d - 3])
        p = p + (self.root_radius - prev) * F[:, :, 0]
        D = p[:, :, None] - points
        Lam = np.swapaxes(_cross(np.swapaxes(W, 1, 2), np.swapaxes(D, 1, 2)), 1, 2)
        return p, F, W, Lam, D

    @cached_property
    def _reference(self) -> np.ndarray:
        """(3,) the root point at zero angles."""
        return self.walk(np.zeros((1, 3)))[0][0]

    def offset(self, a: np.ndarray) -> np.ndarray:
        """(B, 3) x_0 - X_0 - C u_0 of hinge angles a (B, 3): zero with the joints at the root."""
        return self.walk(a)[0] - self._reference

    @property
    def at_root(self) -> bool:
        """Whether every joint is at the blade root (``root: articulated``): x_0 does not move
        with the angles."""
        return all(r == self.root_radius for d, r in self.joints if d >= 0)


def _log_small(R: np.ndarray) -> np.ndarray:
    """Rotation vector of rotations below 90 deg, analytic (complex safe).

    theta = asin(s)/s * w / 2 with w = axial(R - R^T) = 2 sin(a) n and s = |w|/2, written in
    s^2 = w.w/4 (a power series near 0).
    """
    w = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0],
                  R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    s2 = np.einsum("...i,...i->...", w, w) / 4.0
    small = np.abs(s2) < 1e-2
    big = np.where(small, 0.25, s2)
    s = np.sqrt(big + 0j) if np.iscomplexobj(s2) else np.sqrt(big)
    f_big = np.arcsin(s) / s
    f_small = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0 + s2 * 35.0 / 1152.0)))
    f = np.where(small, f_small, f_big)
    if not np.iscomplexobj(s2):
        f = f.real
    return 0.5 * f[..., None] * w


@dataclass(frozen=True)
class TangentLayout:
    """The sparsity of `NonlinearBlade.jacobian` (all DOFs, sorted CSR) and of its free part.

    Attributes:
        scatter: (18 * 18 * n_elements + 36 * n_nodes,) position in the CSR data of every entry
            of the element blocks, then the node blocks (duplicates summed by ``bincount``).
        indices, indptr: the CSR structure.
        free: positions in the CSR data of the entries on free rows and columns, in the order
            of ``pattern`` (the free part's sorted CSR).
        pattern: the free part's `Pattern` (band layout for the banded LU of Newton's steps).
        blocks: (n_blocks, 6, 6) positions in the CSR data of each node pair's 6 x 6 block.
        pairs: (n_blocks, 2) the row and column node of each block.
        diagonal: (n_nodes,) the block of each node with itself, in node order.
    """

    scatter: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    free: np.ndarray
    pattern: Pattern
    blocks: np.ndarray
    pairs: np.ndarray
    diagonal: np.ndarray

    def holds(self, A: sp.csr_matrix) -> bool:
        """Whether a CSR matrix has this structure."""
        return (A.nnz == self.indices.size and np.array_equal(A.indptr, self.indptr)
                and np.array_equal(A.indices, self.indices))

    def free_csr(self, data: np.ndarray) -> sp.csr_matrix:
        """The free part of a matrix with these CSR values, as a sorted CSR matrix (on copies
        of the layout's index arrays: scipy may change a matrix's arrays in place)."""
        p = self.pattern
        A = sp.csr_matrix((data[self.free], p.indices.copy(), p.indptr.copy()),
                          shape=(p.n, p.n))
        A.has_sorted_indices = True
        return A


@dataclass(frozen=True)
class NonlinearBlade:
    """The discrete blade for finite motion: reference geometry, sections, bodies, root.

    Build with `NonlinearBlade.of`. All arrays in the hub frame unless stated.

    Attributes:
        spec: the blade.
        mesh: nodes and elements (span fractions along the pitch axis).
        axis: the reference axis.
        X: (n_nodes, 3) reference node positions, m.
        node_frames: (n_nodes, 3, 3) reference axis frames of the nodes.
        eval_frames: (n_elements, 2, 3, 3) reference axis frames at the evaluation points.
        jac: (n_elements, 2) ds/dxi of the reference geometry at the evaluation points, m.
        D: (n_elements, 2, 6, 6) section stiffness in the axis frame (twist included).
        bodies: lumped node bodies in their node frames (m kg, s kg m, J about the node kg m^2).
        free: (n,) free global DOF indices.
        external: the external loads on the nodes (`bladecli.model.loads.NodeLoads`), the
            deck's user loads among them; empty without any.
    """

    spec: BladeSpec
    mesh: Mesh
    axis: Axis
    X: np.ndarray
    node_frames: np.ndarray
    eval_frames: np.ndarray
    jac: np.ndarray
    D: np.ndarray
    bodies: BodyArrays
    free: np.ndarray
    external: tuple[NodeLoads, ...] = ()

    @classmethod
    @np.errstate(over="ignore", invalid="ignore")  # overflow is reported as a ModelError
    def of(cls, spec: BladeSpec, elements: int | None = None, *,
           mesh: Mesh | None = None) -> NonlinearBlade:
        """The geometrically exact blade of a spec (eq. G1 of `bladecli.model.geometry`).

        Args:
            spec: the blade.
            elements: override of the number of elements.
            mesh: use this mesh instead of building one.

        Raises:
            ModelError: a bad mesh, an element folded back on itself, or a reference axis
                beyond the floating-point range.
        """
        if spec.sections.constrained:
            rigid = ", ".join(n for n, r in zip(RIGID_NAMES, spec.sections.rigid, strict=True)
                              if r)
            raise ModelError(
                f"blade {spec.name!r}: sections with {rigid}: rigid (a strain constrained to "
                "zero) are built into the linear model of a straight radial blade only, not "
                "into the steady state that a coned, prebent, swept or loaded blade's modes "
                "are linearised about (rotor.precone, sections[i].prebend and sweep, loads, "
                "physics.steady_state: nonlinear); give the stiffness a number in N, or use a "
                "straight radial blade with no loads and physics.steady_state auto or linear"
            )
        mesh = build_mesh(spec, elements) if mesh is None else mesh
        axis = Axis.of(spec)
        X = axis.points(mesh.span)
        conn = mesh.connectivity
        Xe = X[conn]  # (ne, 3 nodes, 3)
        t_eval = np.einsum("ki,eij->ekj", _DNE, Xe)  # (ne, 2, 3) dX/dxi
        jac = np.linalg.norm(t_eval, axis=2)
        if not np.all(np.isfinite(jac)):
            raise ModelError(
                f"the reference axis of blade {spec.name!r} overflows the floating-point range "
                "(about 1.8e308): check the magnitudes of the radius, prebend and sweep"
            )
        if np.any(jac <= 0.0):
            raise ModelError("an element of the reference axis has zero length")
        eval_frames = axis.frames((t_eval / jac[:, :, None]).reshape(-1, 3)).reshape(-1, 2, 3, 3)
        t_nodes = np.einsum("ai,eij->eaj", _DN_NODES, Xe)  # (ne, 3 nodes, 3)
        t_nodes /= np.linalg.norm(t_nodes, axis=2)[:, :, None]
        tn = np.zeros((mesh.n_nodes, 3))
        np.add.at(tn, conn.ravel(), t_nodes.reshape(-1, 3))
        tn /= np.linalg.norm(tn, axis=1)[:, None]
        node_frames = axis.frames(tn)
        stations = lumping_stations(spec, mesh)
        arc = Stations(stations.span, stations.weight * axis.stretch(stations.span,
                                                                     stations.side),
                       stations.node, stations.side)
        bodies = lumped_bodies(spec, mesh, arc)
        keep = np.ones(mesh.n_nodes * NDOF, dtype=bool)
        keep[:NDOF] = ~np.array(spec.root_fixed, dtype=bool)
        D = evaluation_stiffnesses(spec, mesh)
        _check_magnitudes(spec, D, bodies, X, node_frames)
        external: tuple[NodeLoads, ...] = (UserLoads.of(spec, mesh, axis),) if spec.loads else ()
        if spec.aero is not None:  # the steady aerodynamic loads on the deflected blade (A9)
            external = (*external, AeroLoads.of(spec, mesh))
        return cls(spec=spec, mesh=mesh, axis=axis, X=X, node_frames=node_frames,
                   eval_frames=eval_frames, jac=jac, D=D, bodies=bodies,
                   free=np.flatnonzero(keep), external=external)

    @cached_property
    def _ref_tangent(self) -> np.ndarray:
        """(n_elements, 2, 3) unit tangent X_k' of the reference axis at the evaluation points
        (R0_k e_1, the reference being strain free)."""
        return (_DNE @ self.X[self.mesh.connectivity]) / self.jac[:, :, None]

    def displacements(self, q: np.ndarray) -> np.ndarray:
        """Node displacements of states q, hub frame, (B, n_nodes, 3): ``x - X`` of
        `configuration` without the round-off of forming x."""
        Q = q.reshape(q.shape[0], -1, NDOF)
        u = Q[:, :, :3].copy()
        u[:, 0] = Q[:, 0, :3] @ self.axis.cone.T
        if not self.hub.at_root:
            u[:, 0] += self.hub.offset(Q[:, 0, 3:])
        return u

    @cached_property
    def hub(self) -> HubChain:
        """The root's kinematics: the hub's joints in sequence (eq. N5)."""
        return HubChain.of(self.spec, self.axis.cone)

    def _axial_strain(self, tk: np.ndarray, Rk: np.ndarray, due: np.ndarray) -> np.ndarray:
        """eps of eq. N1 at the evaluation points without cancellation (module docstring).

        Args:
            tk: (..., ne, 2, 3) rotation vectors of the evaluation points.
            Rk: (..., ne, 2, 3, 3) their frames.
            due: (..., ne, 2, 3) derivative of the displacements, u_k'.
        """
        E = rotation_increment(tk)
        ref = (np.swapaxes(E, -1, -2) @ self._ref_tangent[..., None])
        return ((self._eval_frames_T @ ref)[..., 0]
                + (np.swapaxes(Rk, -1, -2) @ due[..., None])[..., 0])

    def _element_displacements(self, xe: np.ndarray) -> np.ndarray:
        """Element nodes' displacements from their positions (callers without the state)."""
        return xe - self.X[self.mesh.connectivity]

    @property
    def n_dof(self) -> int:
        """Number of DOFs, free and fixed (6 per node)."""
        return self.mesh.n_nodes * NDOF

    @cached_property
    def _pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """Node pairs (a, b) that share an element: the block pattern of the Jacobian."""
        conn = self.mesh.connectivity
        a = np.repeat(conn, 3, axis=1).ravel()
        b = np.tile(conn, (1, 3)).ravel()
        key = np.unique(a * self.mesh.n_nodes + b)
        return key // self.mesh.n_nodes, key % self.mesh.n_nodes

    # ------------------------------------------------------------------------------------------
    # kinematics

    def configuration(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Node positions, rotation vectors and frames of states q.

        Args:
            q: (B, n_dof) states (real or complex).

        Returns:
            x (B, n_nodes, 3) positions, theta (B, n_nodes, 3) rotation vectors from the
            reference frames, R (B, n_nodes, 3, 3) node frames, all in the hub frame.
        """
        single = q.shape[0] == 1 and not np.iscomplexobj(q)
        if single:
            # one real state is asked for many times in a row (residual, tangent, transforms)
            key = q.tobytes()
            cached = self.__dict__.get("_last_configuration")
            if cached is not None and cached[0] == key:
                return cached[1]
        Q = q.reshape(q.shape[0], -1, NDOF)
        C = self.axis.cone
        x = self.X + Q[:, :, :3]
        x[:, 0] = self.X[0] + Q[:, 0, :3] @ C.T
        _, F, _, _, _ = self.hub.walk(Q[:, 0, 3:])
        if not self.hub.at_root:
            x[:, 0] += self.hub.offset(Q[:, 0, 3:])
        theta = Q[:, :, 3:].copy()
        theta[:, 0] = _log_small(F @ C.T)
        R = rotation_matrix(theta) @ self.node_frames
        if single:
            for a in (x, theta, R):
                a.setflags(write=False)
            self.__dict__["_last_configuration"] = (key, (x, theta, R))
        return x, theta, R

    # ------------------------------------------------------------------------------------------
    # the residual

    def internal_loads(self, x: np.ndarray, theta: np.ndarray,
                       preload: np.ndarray | None = None, u: np.ndarray | None = None
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Internal forces and moments at the evaluation points (eq. N1-N2).

        Args:
            x: (B, n_nodes, 3) node positions. theta: (B, n_nodes, 3) rotation vectors.
            preload: (n_elements, 2, 6) section loads (axis frame, N and N m) added to
                D [eps; kappa]; for the predictor tangent of `bladecli.solvers.steady`.
            u: (B, n_nodes, 3) the displacements (`displacements`); default x - X.

        Returns:
            F, M: (B, n_elements, 2, 3) internal force and moment (hub frame), and
            p: (B, n_elements, 2, 3) positions of the evaluation points.
        """
        conn = self.mesh.connectivity
        return self._element_internal(x[:, conn], theta[:, conn], preload,
                                      ue=None if u is None else u[:, conn])

    def _element_internal(self, xe: np.ndarray, te: np.ndarray,
                          preload: np.ndarray | None = None,
                          rotations: tuple[np.ndarray, np.ndarray] | None = None,
                          ue: np.ndarray | None = None
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`internal_loads` from the element nodes' positions and rotation vectors.

        Args:
            xe, te: (B, n_elements, 3, 3) positions and rotation vectors of the three nodes.
            preload: see `internal_loads`.
            rotations: the evaluation points' frames R_k and curvatures kappa of ``te``
                (`_rotations`) when already known (they do not depend on the positions).
            ue: (B, n_elements, 3, 3) the nodes' displacements; default xe - X.
        """
        p = _NE @ xe  # (B, ne, 2, 3): sum_i N_i(xi_k) x_i
        ue = self._element_displacements(xe) if ue is None else ue
        due = (_DNE @ ue) / self.jac[None, :, :, None]
        Rk, kap = self._rotations(te) if rotations is None else rotations
        eps = self._axial_strain(_NE @ te, Rk, due)
        strain = np.concatenate(np.broadcast_arrays(eps, kap), axis=-1)
        loads = (self.D @ strain[..., None])[..., 0]
        if preload is not None:
            loads = loads + preload
        F = (Rk @ loads[..., :3, None])[..., 0]
        M = (Rk @ loads[..., 3:, None])[..., 0]
        return F, M, p

    def _rotations(self, te: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Frames R_k = exp([theta_k x]) R0_k and curvatures kappa (eq. N1) of the evaluation
        points, (B, ne, 2, 3, 3) and (B, ne, 2, 3), from the nodes' rotation vectors."""
        tk = _NE @ te
        dtk = (_DNE @ te) / self.jac[None, :, :, None]
        Rk, Tk = rotation_and_tangent(tk)
        Rk = Rk @ self.eval_frames
        kap = (self._eval_frames_T @ (np.swapaxes(Tk, -1, -2) @ dtk[..., None]))[..., 0]
        return Rk, kap

    def element_loads(self, xe: np.ndarray, te: np.ndarray,
                      preload: np.ndarray | None = None,
                      rotations: tuple[np.ndarray, np.ndarray] | None = None,
                      ue: np.ndarray | None = None) -> np.ndarray:
        """Loads of the internal forces on the three finite volumes of every element (eq. N3).

        Args:
            xe, te: (B, n_elements, 3, 3) positions and rotation vectors of the three nodes
                (either may have B = 1 and broadcast).
            preload: see `internal_loads`.
            rotations: see `_element_internal`.
            ue: the nodes' displacements (see `_element_internal`).

        Returns:
            (B, n_elements, 3, 6) force and moment on the volumes of nodes 1, 2, 3.
        """
        F, M, p = self._element_internal(xe, te, preload, rotations, ue)
        FI, FII, MI, MII = F[:, :, 0], F[:, :, 1], M[:, :, 0], M[:, :, 1]
        pI, pII = p[:, :, 0], p[:, :, 1]
        h = np.empty((*F.shape[:2], 3, NDOF), dtype=np.result_type(F, p))
        h[:, :, 0, :3] = FI
        h[:, :, 0, 3:] = _cross(pI - xe[:, :, 0], FI) + MI
        h[:, :, 1, :3] = FII - FI
        h[:, :, 1, 3:] = (MII - MI + _cross(pII - xe[:, :, 1], FII)
                          - _cross(pI - xe[:, :, 1], FI))
        h[:, :, 2, :3] = -FII
        h[:, :, 2, 3:] = -_cross(pII - xe[:, :, 2], FII) - MII
        return h

    def element_tangent(self, xe: np.ndarray, te: np.ndarray,
                        preload: np.ndarray | None = None, ue: np.ndarray | None = None,
                        split: bool = False) -> tuple[np.ndarray | tuple[np.ndarray, np.ndarray],
                                                      np.ndarray]:
        """Analytic derivative of every element's loads (eq. N3) with respect to its nodes.

        The variation of eq. N1-N3 at each evaluation point k, with the spatial rotation
        increment ``dphi_k = T(theta_k) dtheta_k`` (`tangent_operator`):

        * strain ``eps = R_k^T p' - e1``: ``d eps = R_k^T (dp' + [p' x] dphi_k)``;
        * curvature ``kappa = R0_k^T T(theta_k)^T theta_k'``: ``d kappa = R0_k^T (A_k dtheta_k
          + T(theta_k)^T dtheta_k')`` with ``A_k = d(T(theta)^T v)/d theta`` at v = theta_k'
          (the one term without a short closed form: three complex steps of T on the
          evaluation points alone, exact to round-off);
        * section loads ``L = D [eps; kappa]`` (+ preload), ``F = R_k L_F``, ``M = R_k L_M``:
          ``dF = R_k dL_F - [F x] dphi_k`` (the turn of the loads with the section: the
          geometric stiffness of the actual internal loads, preload included);
        * the volumes' loads of eq. N3, whose arms ``p_k - x_i`` vary by ``dp_k - dx_i``.

        Equal to the complex-step derivative of `element_loads` to round-off (tests), at a
        third to a fifth of its cost (measured at 200 elements: 4 to 5.5 ms against 17 to 26).

        Args:
            xe, te: (n_elements, 3, 3) real positions and rotation vectors of the three nodes.
            preload: see `internal_loads`.
            ue: (n_elements, 3, 3) the nodes' displacements; default xe - X.
            split: return the material part (R_k dL and its moments about the nodes: zero on
                a rigid motion of the element) and the rest ([F x] dphi_k, [M x] dphi_k and
                d(arm) x F) apart, their sum being Ke.

        Returns:
            Ke: (n_elements, 18, 18) d h / d (x_a, theta_a, x_b, theta_b, x_c, theta_c), rows
            as `element_loads` (node by node, force then moment), or the pair (material,
            rest) with ``split``; h: (n_elements, 3, 6) the loads themselves.
        """
        jac = self.jac[:, :, None, None]
        tk = _NE @ te  # (ne, 2, 3)
        dtk = (_DNE @ te) / self.jac[:, :, None]
        Rk, Tk = rotation_and_tangent(tk)
        Rk = Rk @ self.eval_frames
        E0T = self._eval_frames_T
        p = _NE @ xe
        dp = (_DNE @ xe) / self.jac[:, :, None]
        kap = (E0T @ (np.swapaxes(Tk, -1, -2) @ dtk[..., None]))[..., 0]
        ue = self._element_displacements(xe) if ue is None else ue
        eps = self._axial_strain(tk, Rk, (_DNE @ ue) / self.jac[:, :, None])
        loads = (self.D @ np.concatenate([eps, kap], axis=-1)[..., None])[..., 0]
        if preload is not None:
            loads = loads + preload
        F = (Rk @ loads[..., :3, None])[..., 0]
        M = (Rk @ loads[..., 3:, None])[..., 0]
        # A_k = d (T(theta)^T v) / d theta at theta_k, v = theta_k'
        step = tk[None] + (1j * _H) * np.eye(3)[:, None, None, :]
        TvT = (np.swapaxes(tangent_operator(step), -1, -2) @ dtk[None, ..., None])[..., 0]
        A = np.moveaxis(TvT.imag / _H, 0, -1)  # (ne, 2, 3 components, 3 directions)
        S_x, S_t, D_x, D_t = _SELECT
        dphi = Tk @ S_t  # (ne, 2, 3, 18)
        deps = np.swapaxes(Rk, -1, -2) @ (D_x / jac + skews(dp) @ dphi)
        dkap = E0T @ (A @ S_t + np.swapaxes(Tk, -1, -2) @ (D_t / jac))
        dL = self.D @ np.concatenate([deps, dkap], axis=-2)  # (ne, 2, 6, 18)
        # arms p_k - x_i of the volumes and the moments of F about the nodes (eq. N3)
        arm = p[:, :, None, :] - xe[:, None, :, :]  # (ne, 2 points, 3 nodes, 3)
        darm = S_x[:, None] - _NODE_X[None]  # (2, 3, 3, 18)
        ne = xe.shape[0]
        dF_m = Rk @ dL[..., :3, :]
        dM_m = Rk @ dL[..., 3:, :]
        dF_g = -skews(F) @ dphi
        dM_g = -skews(M) @ dphi
        Fd = skews(F)[:, :, None] @ darm  # d(arm) x F
        if split:
            # the material part: the change of the section loads, R_k dL, and its moments
            # about the nodes; the rest: the turn of the actual loads with the section,
            # [F x] dphi, and the change of the arms, d(arm) x F (`bladecli.model.hinges`)
            Ke: np.ndarray | tuple[np.ndarray, np.ndarray] = (
                _volume_rows(dF_m, dM_m, skews(arm) @ dF_m[:, :, None]),
                _volume_rows(dF_g, dM_g, skews(arm) @ dF_g[:, :, None] - Fd))
        else:
            dF = dF_m + dF_g
            Ke = _volume_rows(dF, dM_m + dM_g, skews(arm) @ dF[:, :, None] - Fd)
        h = np.empty((ne, 3, NDOF))
        FI, FII, MI, MII = F[:, 0], F[:, 1], M[:, 0], M[:, 1]
        h[:, 0, :3] = FI
        h[:, 0, 3:] = _cross(arm[:, 0, 0], FI) + MI
        h[:, 1, :3] = FII - FI
        h[:, 1, 3:] = MII - MI + _cross(arm[:, 1, 1], FII) - _cross(arm[:, 0, 1], FI)
        h[:, 2, :3] = -FII
        h[:, 2, 3:] = -_cross(arm[:, 1, 2], FII) - MII
        return Ke, h

    @cached_property
    def _eval_frames_T(self) -> np.ndarray:
        return np.swapaxes(self.eval_frames, -1, -2)

    def residual(self, q: np.ndarray, omega2: float, preload: np.ndarray | None = None,
                 load_factor: float = 1.0) -> np.ndarray:
        """Out-of-balance loads of every node's finite volume, ``r = h + F_ext`` (eq. N1-N4).

        Rows: nodes n >= 1 force and moment in the hub frame (N, N m); the root node force in
        the coned root frame and the generalised moments on its hinge angles (the virtual work
        w_d . M_0 + (dx_0/da_d) . F_0 of eq. N5), root springs included. Rows of fixed root
        DOFs hold the load the blade puts on the hub there.

        Args:
            q: (B, n_dof) or (n_dof,) states.
            omega2: Omega^2, (rad/s)^2.
            preload: section loads added to the elastic ones (`internal_loads`).
            load_factor: factor on the external loads (`external`), the continuation's.

        Returns:
            Same shape as q.
        """
        single = q.ndim == 1
        q = q[None] if single else q
        x, theta, R = self.configuration(q)
        r = self.node_loads(x, theta, R, omega2, preload, u=self.displacements(q),
                            load_factor=load_factor)
        # root: forces in the coned frame, moments on the hinge angles, springs
        C = self.axis.cone
        a = q[:, 3:6]
        k = np.asarray(self.spec.root_springs, dtype=float)
        r0 = np.empty((q.shape[0], NDOF), dtype=r.dtype)
        _, _, W, Lam, _ = self.hub.walk(a)
        r0[:, :3] = r[:, 0, :3] @ C
        r0[:, 3:] = (np.einsum("bji,bj->bi", W, r[:, 0, 3:])
                     + np.einsum("bji,bj->bi", Lam, r[:, 0, :3]))
        r0 -= k * q[:, :6]
        r[:, 0] = r0
        out = r.reshape(q.shape[0], -1)
        return out[0] if single else out

    def node_loads(self, x: np.ndarray, theta: np.ndarray, R: np.ndarray,
                   omega2: float, preload: np.ndarray | None = None,
                   u: np.ndarray | None = None, load_factor: float = 1.0) -> np.ndarray:
        """Internal (eq. N3), centrifugal (eq. N4) and external (eq. L2) loads on every node,
        hub frame.

        Args:
            u: (B, n_nodes, 3) the displacements (`displacements`); default x - X.
            load_factor: factor on the external loads.

        Returns:
            (B, n_nodes, 6) force and moment about the node.
        """
        B = x.shape[0]
        conn = self.mesh.connectivity
        h = self.element_loads(x[:, conn], theta[:, conn], preload,
                               ue=None if u is None else u[:, conn])
        r = np.zeros((B, self.mesh.n_nodes, NDOF), dtype=h.dtype)
        np.add.at(r, (slice(None), conn.ravel()), h.reshape(B, -1, NDOF))
        if omega2 != 0.0:
            r += omega2 * self.centrifugal_loads(x, R)
        if load_factor != 0.0:
            for ext in self.external:
                r += load_factor * ext.loads(x, R, omega2)
        return r

    def centrifugal_loads(self, x: np.ndarray, R: np.ndarray) -> np.ndarray:
        """Centrifugal loads on the node bodies per Omega^2 (eq. N4), hub frame.

        Args:
            x: (B, n_nodes, 3) positions. R: (B, n_nodes, 3, 3) node frames.

        Returns:
            (B, n_nodes, 6), see `body_loads`.
        """
        b = self.bodies
        return body_loads(b.m, b.s, b.J, x, R)

    def section_loads(self, q: np.ndarray) -> np.ndarray:
        """Elastic section loads D [eps; kappa] at the evaluation points of a state.

        Returns:
            (n_elements, 2, 6) force and moment in the current axis frames, N and N m.
        """
        x, theta, _ = self.configuration(q[None])
        F, M, _ = self.internal_loads(x, theta, u=self.displacements(q[None]))
        Rk = self._eval_rotations(theta[0])
        return np.concatenate([np.einsum("ekji,ekj->eki", Rk, F[0]),
                               np.einsum("ekji,ekj->eki", Rk, M[0])], axis=-1)

    def _eval_rotations(self, theta: np.ndarray) -> np.ndarray:
        """(n_elements, 2, 3, 3) current frames of the evaluation points."""
        tk = np.einsum("ki,eij->ekj", _NE, theta[self.mesh.connectivity])
        return rotation_matrix(tk) @ self.eval_frames

    def equilibrium_loads(self, q: np.ndarray, omega2: float, load_factor: float = 1.0
                          ) -> np.ndarray:
        """Section loads that balance the centrifugal (and external, times ``load_factor``)
        loads in the configuration q.

        The finite-volume equations of eq. N3 are statically determinate from the free tip:
        the tip volume gives F_II and M_II of the last element, its mid volume F_I and M_I,
        and its end volume hands the load on to the next element inboard; unrolled, the load
        at an evaluation point is the resultant, about that point, of the loads on every node
        outboard of it.

        Returns:
            (n_elements, 2, 6) force and moment in the current axis frames, N and N m.
        """
        x, theta, R = self.configuration(q[None])
        ext = omega2 * self.centrifugal_loads(x, R)[0]
        if load_factor != 0.0:
            for load in self.external:
                ext = ext + load_factor * load.loads(x, R, omega2)[0]
        x = x[0]
        conn = self.mesh.connectivity
        p = _NE @ x[conn]  # (ne, 2, 3)
        # everything outboard of node n: force sum F_n and moment about the origin
        # M_n + x_n x F_n, as reverse cumulative sums; an evaluation point carries the nodes
        # from the next node outboard of it: M(p) = sum (M_n + x_n x F_n) - p x sum F_n
        own = np.concatenate([ext[:, :3], ext[:, 3:] + _cross(x, ext[:, :3])], axis=1)
        out = np.cumsum(own[::-1], axis=0)[::-1]
        first = conn[:, 1:]  # (ne, 2): node b carries p_I's load, node c p_II's
        F = out[first, :3]
        M = out[first, 3:] - _cross(p, F)
        loads = np.concatenate([F, M], axis=-1)
        Rk = self._eval_rotations(theta[0])
        return np.concatenate([np.einsum("ekji,ekj->eki", Rk, loads[..., :3]),
                               np.einsum("ekji,ekj->eki", Rk, loads[..., 3:])], axis=-1)

    # ------------------------------------------------------------------------------------------
    # tangent and mass

    # a state or load near the floating-point limit gives entries that overflow: they are
    # reported by the callers' finiteness checks (Newton's, the eigen-solver's), not as warnings
    @np.errstate(over="ignore", invalid="ignore")
    @overload
    def jacobian(self, q: np.ndarray, omega2: float, preload: np.ndarray | None = None,
                 split: Literal[False] = False, *, load_factor: float = 1.0
                 ) -> sp.csr_matrix: ...

    @overload
    def jacobian(self, q: np.ndarray, omega2: float, preload: np.ndarray | None,
                 split: Literal[True], *, load_factor: float = 1.0
                 ) -> tuple[sp.csr_matrix, sp.csr_matrix]: ...

    def jacobian(self, q: np.ndarray, omega2: float, preload: np.ndarray | None = None,
                 split: bool = False, *, load_factor: float = 1.0
                 ) -> sp.csr_matrix | tuple[sp.csr_matrix, sp.csr_matrix]:
        """dr/dq at q (all DOFs), exact to round-off.

        Each element's loads (eq. N3) depend on its three nodes only, and each body's (eq. N4)
        on its node: their 18 x 18 Jacobians are analytic (`element_tangent`), the bodies'
        6 x 6 come from 6 complex perturbations, all elements (nodes) at once. The
        root's coordinates (coned-frame displacement, hinge angles), the projection of its rows
        and its springs are applied to the assembled blocks by the chain rule.

        Args:
            q: (n_dof,) real state.
            omega2: Omega^2, (rad/s)^2.
            preload: section loads added to the elastic ones (`internal_loads`): their
                geometric stiffness enters the Jacobian.
            split: return the material part (`element_tangent`'s, on the root's coordinates)
                and the rest (geometric and load stiffness, the turn of the hinge axes, the
                root springs) apart, on the same layout; their sum is the Jacobian.
            load_factor: factor on the external loads (`residual`); their node blocks
                (eq. L3) are in the rest.

        Returns:
            (n_dof, n_dof) CSR matrix (or the pair with ``split``); the tangent stiffness is
            its negative.
        """
        parts, Kn = self._jacobian_blocks(q, omega2, preload, split, load_factor)
        lay = self.tangent_layout
        shape = (self.n_dof, self.n_dof)
        if not split:
            data = np.bincount(lay.scatter, weights=np.concatenate([parts[0].ravel(),
                                                                    Kn.ravel()]),
                               minlength=lay.indices.size)
            return sp.csr_matrix((data, lay.indices, lay.indptr), shape=shape)
        none = np.zeros_like(Kn)
        out = []
        for Ke, nodes in ((parts[0], none), (parts[1], Kn)):
            data = np.bincount(lay.scatter, weights=np.concatenate([Ke.ravel(), nodes.ravel()]),
                               minlength=lay.indices.size)
            out.append(sp.csr_matrix((data, lay.indices.copy(), lay.indptr.copy()),
                                     shape=shape))
        return out[0], out[1]

    @np.errstate(over="ignore", invalid="ignore")
    def jacobian_extended(self, q: np.ndarray, omega2: float
                          ) -> tuple[sp.csr_matrix, np.ndarray]:
        """`jacobian` (the same double sums) and its values summed in np.longdouble, (nnz,) on
        its pattern: the node sums of the element blocks without their rounding to double, for
        `local_tangent_low`."""
        parts, Kn = self._jacobian_blocks(q, omega2, None, False, 1.0)
        lay = self.tangent_layout
        weights = np.concatenate([parts[0].ravel(), Kn.ravel()])
        data = np.bincount(lay.scatter, weights=weights, minlength=lay.indices.size)
        order = np.argsort(lay.scatter, kind="stable")
        starts = np.flatnonzero(np.r_[True, np.diff(lay.scatter[order]) != 0])
        extended = np.add.reduceat(weights[order].astype(np.longdouble), starts)
        J = sp.csr_matrix((data, lay.indices, lay.indptr), shape=(self.n_dof, self.n_dof))
        return J, extended

    def _jacobian_blocks(self, q: np.ndarray, omega2: float, preload: np.ndarray | None,
                         split: bool, load_factor: float) -> tuple[list[np.ndarray], np.ndarray]:
        """The element blocks (one array, or the material part and the rest with ``split``)
        and the node blocks of `jacobian`, before they are summed into the matrix."""
        x, theta, _ = self.configuration(q[None])
        x, theta = x[0], theta[0]
        conn = self.mesh.connectivity
        nn = self.mesh.n_nodes
        u = self.displacements(q[None])[0]
        Ke_all, h = self.element_tangent(x[conn], theta[conn], preload, ue=u[conn],
                                         split=split)
        parts = list(Ke_all) if isinstance(Ke_all, tuple) else [Ke_all]
        F0, M0 = h[0, 0, :3].copy(), h[0, 0, 3:].copy()  # the root node's force and moment
        Kn = np.zeros((nn, NDOF, NDOF))
        if omega2 != 0.0:
            R, T = rotation_and_tangent(theta)
            R = R @ self.node_frames
            b = self.bodies
            Kn = omega2 * body_tangent(b.m, b.s, b.J, x, R, T)
            body0 = omega2 * body_loads(b.m[:1], b.s[:1], b.J[:1], x[None, :1],
                                        R[None, :1])[0, 0]
            F0 += body0[:3]
            M0 += body0[3:]
        if self.external and load_factor != 0.0:
            # the external loads' node blocks (eq. L3) and their load on the root node
            R, T = rotation_and_tangent(theta)
            R = R @ self.node_frames
            for ext in self.external:
                Kn = Kn + load_factor * ext.tangent(x, R, T, omega2)
                root = load_factor * ext.loads(x[None], R[None], omega2)[0, 0]
                F0 += root[:3]
                M0 += root[3:]
        # the root: its columns through x_0 = X_0 + C u + p(a) - p(0) and theta_0 =
        # log(F(a) C^T) (eq. N5), its rows projected on the coned frame and on the joints'
        # virtual motions (whose change with a adds dW^T M_0 + dLam^T F_0: the turn of the axes
        # and the links under the root's load), its springs; node 0 is in element 0 and its own
        # body only
        C = self.axis.cone
        a = np.asarray(q[3:6], dtype=float)
        da = a[None, :] + (1j * _H) * np.eye(3)
        _, _, W, Lam, _ = self.hub.walk(a[None])
        _, Fd, Wd, Lamd, _ = self.hub.walk(da)
        cols = np.zeros((NDOF, NDOF))
        cols[:3, :3] = C
        cols[:3, 3:] = Lam[0]
        cols[3:, 3:] = (_log_small(Fd @ C.T).imag / _H).T
        rows = np.zeros((NDOF, NDOF))
        rows[:3, :3] = C.T
        rows[3:, 3:] = W[0].T
        rows[3:, :3] = Lam[0].T
        for Ke in parts:  # element_tangent's arrays are its own: changed in place
            Ke[0][:, :NDOF] = Ke[0][:, :NDOF] @ cols
            Ke[0][:NDOF, :] = rows @ Ke[0][:NDOF, :]
        Kn[0] = rows @ Kn[0] @ cols
        dW, dLam = Wd.imag / _H, Lamd.imag / _H  # (3 perturbations, 3, 3)
        Kn[0][3:, 3:] += np.stack([dW[k].T @ M0 + dLam[k].T @ F0 for k in range(3)], axis=1)
        Kn[0] -= np.diag(np.asarray(self.spec.root_springs, dtype=float))
        return parts, Kn

    @cached_property
    def tangent_layout(self) -> TangentLayout:
        """The sparsity of `jacobian` and of its free part, built once per blade."""
        conn = self.mesh.connectivity
        n = self.n_dof
        idx = (NDOF * conn[:, :, None] + np.arange(NDOF)).reshape(-1, 3 * NDOF)
        nodes = NDOF * np.arange(self.mesh.n_nodes)[:, None] + np.arange(NDOF)
        rows = np.concatenate([np.repeat(idx, 3 * NDOF, axis=1).ravel(),
                               np.repeat(nodes, NDOF, axis=1).ravel()]).astype(np.int64)
        cols = np.concatenate([np.tile(idx, (1, 3 * NDOF)).ravel(),
                               np.tile(nodes, (1, NDOF)).ravel()])
        keys, scatter = np.unique(rows * n + cols, return_inverse=True)
        r, c = keys // n, keys % n
        indptr = np.concatenate([[0], np.cumsum(np.bincount(r, minlength=n))]).astype(np.int32)
        to_free = np.full(n, -1)
        to_free[self.free] = np.arange(self.free.size)
        keep = np.flatnonzero((to_free[r] >= 0) & (to_free[c] >= 0))
        fr, fc = to_free[r[keep]], to_free[c[keep]].astype(np.int32)
        nf = self.free.size
        fptr = np.concatenate([[0], np.cumsum(np.bincount(fr, minlength=nf))]).astype(np.int32)
        zero = np.zeros(keep.size)
        pattern = Pattern(nf, fptr, fc, fr, zero, zero, zero, *bandwidths(fr, fc))
        # the 6 x 6 node-pair blocks (every one dense: an element couples its nodes fully)
        pairs = np.unique(np.concatenate([
            np.stack([np.repeat(conn, 3, axis=1).ravel(), np.tile(conn, (1, 3)).ravel()], 1),
            np.stack([np.arange(self.mesh.n_nodes)] * 2, 1)]), axis=0)
        rr = NDOF * pairs[:, 0, None, None] + np.arange(NDOF)[None, :, None]
        cc = NDOF * pairs[:, 1, None, None] + np.arange(NDOF)[None, None, :]
        blocks = np.searchsorted(keys, rr.astype(np.int64) * n + cc)
        diagonal = np.flatnonzero(pairs[:, 0] == pairs[:, 1])
        return TangentLayout(scatter.ravel(), c.astype(np.int32), indptr, keep, pattern, blocks,
                             pairs, diagonal)

    def _jacobian_coloured(self, q: np.ndarray, omega2: float,
                           preload: np.ndarray | None = None) -> sp.csr_matrix:
        """dr/dq by complex perturbations of the whole residual, every fifth node together
        (the reference of `jacobian` in the tests)."""
        nn = self.mesh.n_nodes
        n_col = _COLOURS * NDOF
        dq = np.zeros((n_col, nn, NDOF))
        for c in range(_COLOURS):
            for d in range(NDOF):
                dq[c * NDOF + d, c::_COLOURS, d] = 1.0
        qc = q[None, :] + 1j * _H * dq.reshape(n_col, -1)
        rim = self.residual(qc, omega2, preload).imag.reshape(n_col, nn, NDOF) / _H
        a, b = self._pairs
        colour = (b % _COLOURS)[:, None] * NDOF + np.arange(NDOF)
        blocks = np.swapaxes(rim[colour, a[:, None], :], 1, 2)
        rows = (NDOF * a[:, None, None] + np.arange(NDOF)[None, :, None]) * np.ones(
            (1, 1, NDOF), dtype=int)
        cols = (NDOF * b[:, None, None] + np.arange(NDOF)[None, None, :]) * np.ones(
            (1, NDOF, 1), dtype=int)
        n = self.n_dof
        return sp.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(n, n))

    def local_transform(self, q: np.ndarray) -> sp.csr_matrix:
        """Map from the DOFs of the linearised model to increments of q.

        The linearised model's DOFs at node n >= 1 are the displacement and the (spatial)
        rotation increment in the node's current frame R_n; q's are hub-frame displacements and
        rotation-vector increments: ``dq_n = [R_n du; T(theta_n)^-1 R_n dphi]``. The root keeps
        its own coordinates (coned-frame displacements, hinge angles).

        Returns:
            (n_dof, n_dof) block-diagonal CSR matrix.
        """
        return _block_diagonal(self._local_blocks(q))

    def _local_blocks(self, q: np.ndarray) -> np.ndarray:
        """(n_nodes, 6, 6) diagonal blocks of `local_transform`."""
        _, theta, R = self.configuration(q[None])
        theta, R = theta[0], R[0]
        T = tangent_operator(theta)
        nn = self.mesh.n_nodes
        blocks = np.zeros((nn, NDOF, NDOF))
        blocks[:, :3, :3] = R
        blocks[:, 3:, 3:] = np.linalg.solve(T, R)
        blocks[0] = np.eye(NDOF)
        return blocks

    def row_transform(self, q: np.ndarray) -> sp.csr_matrix:
        """Projection of the residual rows on the local frames (forces and moments R_n^T)."""
        return _block_diagonal(self._row_blocks(q))

    def _row_blocks(self, q: np.ndarray) -> np.ndarray:
        """(n_nodes, 6, 6) diagonal blocks of `row_transform`."""
        _, _, R = self.configuration(q[None])
        nn = self.mesh.n_nodes
        blocks = np.zeros((nn, NDOF, NDOF))
        RT = np.swapaxes(R[0], 1, 2)
        blocks[:, :3, :3] = RT
        blocks[:, 3:, 3:] = RT
        blocks[0] = np.eye(NDOF)
        return blocks

    # a state or load near the floating-point limit gives entries that overflow: they are
    # reported by the callers' finiteness checks (Newton's, the eigen-solver's), not as warnings
    @np.errstate(over="ignore", invalid="ignore")
    def local_tangent(self, q: np.ndarray, J: sp.csr_matrix) -> sp.csr_matrix:
        """``-(row_transform J local_transform)`` on the free DOFs, sorted CSR.

        On the blade's own layout (`jacobian`'s) the node-pair blocks are transformed in one
        batch and the result shares the free pattern of the layout; any other matrix goes
        through sparse products.
        """
        lay = self.tangent_layout
        free = self.free
        if not lay.holds(J):
            K = -(self.row_transform(q) @ J @ self.local_transform(q))
            K = K[free][:, free].tocsr()
            K.sort_indices()
            return K
        rows, cols = self._row_blocks(q), self._local_blocks(q)
        a, b = lay.pairs[:, 0], lay.pairs[:, 1]
        data = np.empty(lay.indices.size)
        data[lay.blocks] = -(rows[a] @ J.data[lay.blocks] @ cols[b])
        return lay.free_csr(data)

    @np.errstate(over="ignore", invalid="ignore")
    def local_tangent_low(self, q: np.ndarray, J: sp.csr_matrix, extended: np.ndarray
                          ) -> sp.csr_matrix:
        """What `local_tangent` of ``J`` leaves out by its rounding to double: the transform
        of the Jacobian's extended sums (``extended``, `jacobian_extended`) in np.longdouble,
        minus `local_tangent`'s double values, on the same free pattern
        (`bladecli.model.assembly.BladeModel.K0_low`)."""
        lay = self.tangent_layout
        rows, cols = self._row_blocks(q), self._local_blocks(q)
        a, b = lay.pairs[:, 0], lay.pairs[:, 1]
        ld = np.longdouble
        hi = np.empty(lay.indices.size)
        hi[lay.blocks] = -(rows[a] @ J.data[lay.blocks] @ cols[b])
        full = np.empty(lay.indices.size, dtype=ld)
        full[lay.blocks] = -(rows[a].astype(ld) @ extended[lay.blocks] @ cols[b].astype(ld))
        low = (full - hi.astype(ld)).astype(float)
        low[~np.isfinite(low)] = 0.0
        return lay.free_csr(low)

    def root_basis(self, q: np.ndarray) -> RootBasis:
        """The hinge coordinates of the linearised model about the state q.

        Every free root DOF drives a rigid motion of the *deflected* blade: a hinge angle a_d
        the rotation about its current axis w_d through its current point p_d (`HubChain`:
        w = C H(a) e_d and p_d = x_0 with the hinges at the root, `hinge_axes`),
        dx_n = w x (x_n - p_d), dphi_n = w; a root displacement the translation C e_d.
        In the DOFs of `local_transform` (node frames R_n) node n >= 1 moves by
        [R_n^T dx_n; R_n^T dphi_n]; the root's own coordinates by e_d. The material part of the
        tangent annihilates these motions (`linearize`), from the right (eq. N1 is invariant
        under a superposed rigid motion, up to the interpolation of rotation vectors: see
        docs/theory.md "Hinge coordinates") and from the left (the fluxes of eq. N3 balance
        on every element, for any section loads).

        Args:
            q: (n_dof,) state.

        Returns:
            The basis (`bladecli.model.hinges.RootBasis.of_motions`); T = I without a free
            root DOF.
        """
        q = np.asarray(q, dtype=float)
        _, _, R = self.configuration(q[None])
        u = self.displacements(q[None])[0]
        arm = (self.X[1:] - self.X[0]) + (u[1:] - u[0])  # x_n - x_0 without forming x
        RT = np.swapaxes(R[0, 1:], 1, 2)
        C = self.axis.cone
        _, _, axes, _, arms = self.hub.walk(q[None, 3:6])
        root = self.free[self.free < NDOF]
        motions = np.zeros((root.size, self.mesh.n_nodes - 1, NDOF))
        for i, d in enumerate(root):
            if d < 3:
                motions[i, :, :3] = RT @ C[:, d]
            else:
                w = axes[0, :, d - 3]
                motions[i, :, :3] = (RT @ np.cross(w, arm + arms[0, :, d - 3])[:, :, None])[..., 0]
                motions[i, :, 3:] = RT @ w
        return RootBasis.of_motions(motions, self.free)

    def mass_matrix(self, q: np.ndarray) -> sp.csr_matrix:
        """Mass matrix of the linearised model (eq. 24 in the node frames; root in its own
        coordinates), all DOFs.

        In its own frame every body has the mass block of the straight model; the root body's
        is mapped to the coned-frame displacements and the hinge angles.
        """
        return _block_diagonal(self._mass_blocks(q))

    def _mass_blocks(self, q: np.ndarray) -> np.ndarray:
        blocks = mass_blocks(self.bodies)
        G = self.root_body_map(q)
        blocks[0] = G.T @ blocks[0] @ G
        return blocks

    def free_mass(self, q: np.ndarray) -> sp.csr_matrix:
        """`mass_matrix` on the free DOFs, on the free pattern of `tangent_layout`."""
        lay = self.tangent_layout
        data = np.zeros(lay.indices.size)
        data[lay.blocks[lay.diagonal]] = self._mass_blocks(q)
        return lay.free_csr(data)

    def root_body_map(self, q: np.ndarray) -> np.ndarray:
        """Map from the root's coordinates (coned-frame displacement, hinge angles) to the
        displacement and rotation increment of the root body in its own frame.

        Returns:
            (6, 6) matrix ``[[R_0^T C, R_0^T Lam], [0, R_0^T W]]`` (`HubChain.walk`: W the
            joints' axes, ``C H(a)`` of `hinge_axes` with the hinges at the root, Lam = dx_0/da,
            zero there).
        """
        _, _, R = self.configuration(q[None])
        R0 = R[0, 0].real
        G = np.zeros((NDOF, NDOF))
        G[:3, :3] = R0.T @ self.axis.cone
        _, _, W, Lam, _ = self.hub.walk(np.asarray(q[None, 3:6], dtype=float))
        G[:3, 3:] = R0.T @ Lam[0]
        G[3:, 3:] = R0.T @ W[0]
        return G

    def body_frames(self, q: np.ndarray) -> np.ndarray:
        """(n_nodes, 3, 3) frames of the node bodies at the state q (hub frame, real)."""
        _, _, R = self.configuration(np.asarray(q, dtype=float)[None])
        return R[0]


@np.errstate(over="ignore", invalid="ignore")
def _check_magnitudes(spec: BladeSpec, D: np.ndarray, bodies: BodyArrays, X: np.ndarray,
                      frames: np.ndarray) -> None:
    """Raise a ModelError when the section stiffnesses, the lumped bodies, their total or the
    centrifugal tension they carry overflow (the linear model's `assemble` reports the same
    through its matrices; here Newton would only see a residual that is not finite)."""
    loads = body_loads(bodies.m, bodies.s, bodies.J, X[None], frames[None])[0]
    tension = np.cumsum(loads[::-1, :3], axis=0)
    finite = (np.all(np.isfinite(D)) and np.all(np.isfinite(bodies.m))
              and np.all(np.isfinite(bodies.s)) and np.all(np.isfinite(bodies.J))
              and np.isfinite(np.sum(bodies.m)) and np.all(np.isfinite(loads))
              and np.all(np.isfinite(tension)))
    if not finite:
        raise ModelError(
            f"the stiffness, mass or centrifugal load of blade {spec.name!r} overflows the "
            "floating-point range (about 1.8e308): a section property, point mass, radius or "
            "span is so large, or so small, that products of it do; check the magnitudes of "
            "the deck's values")


def body_tangent(m: np.ndarray, s_loc: np.ndarray, J_loc: np.ndarray, x: np.ndarray,
                 R: np.ndarray, T: np.ndarray) -> np.ndarray:
    """Derivative of `body_loads` (eq. N4) with respect to each node's position and rotation
    vector, per Omega^2.

    With ``dphi = T dtheta`` the spatial turn of the body, S = R s, J_w = R J R^T, P the
    projection on the rotor plane: ``dF = m P dx - P [S x] dphi`` and
    ``dM = [S x] P dx + ([P x x][S x] + [e_z x][J_w e_z x] - [e_z x] J_w [e_z x]) dphi``.

    Args:
        m, s_loc, J_loc: the bodies (`body_loads`), n of them.
        x: (n, 3) positions. R: (n, 3, 3) body frames. T: (n, 3, 3) tangent operators of the
            nodes' rotation vectors (`tangent_operator`).

    Returns:
        (n, 6, 6) d(force, moment) / d(x, theta), hub frame.
    """
    P = np.diag(_PLANE)
    S = np.einsum("nij,nj->ni", R, s_loc)
    Jw = R @ J_loc @ np.swapaxes(R, 1, 2)
    Ez = skews(_EZ)
    Sx = skews(S)
    out = np.empty((x.shape[0], NDOF, NDOF))
    out[:, :3, :3] = m[:, None, None] * P
    out[:, :3, 3:] = -P @ Sx @ T
    out[:, 3:, :3] = Sx @ P
    out[:, 3:, 3:] = (skews(x * _PLANE) @ Sx + Ez @ skews(Jw[:, :, 2]) - Ez @ Jw @ Ez) @ T
    return out


def _volume_rows(dF: np.ndarray, dM: np.ndarray, moment: np.ndarray) -> np.ndarray:
    """The 18 x 18 element blocks of eq. N3 from the variations at the evaluation points.

    Args:
        dF, dM: (ne, 2 points, 3, 18) variations of the internal force and moment.
        moment: (ne, 2 points, 3 nodes, 3, 18) variations of the moments arm x F about the
            element's nodes.

    Returns:
        (ne, 18, 18), rows as `NonlinearBlade.element_loads`.
    """
    ne = dF.shape[0]
    Ke = np.empty((ne, 3, NDOF, 3 * NDOF))
    Ke[:, 0, :3] = dF[:, 0]
    Ke[:, 0, 3:] = moment[:, 0, 0] + dM[:, 0]
    Ke[:, 1, :3] = dF[:, 1] - dF[:, 0]
    Ke[:, 1, 3:] = dM[:, 1] - dM[:, 0] + moment[:, 1, 1] - moment[:, 0, 1]
    Ke[:, 2, :3] = -dF[:, 1]
    Ke[:, 2, 3:] = -moment[:, 1, 2] - dM[:, 1]
    return Ke.reshape(ne, 3 * NDOF, 3 * NDOF)


def _block_diagonal(blocks: np.ndarray) -> sp.csr_matrix:
    """CSR matrix of (n, 6, 6) diagonal blocks."""
    n = blocks.shape[0]
    idx = NDOF * np.arange(n)[:, None] + np.arange(NDOF)
    rows = np.broadcast_to(idx[:, :, None], blocks.shape).ravel()
    cols = np.broadcast_to(idx[:, None, :], blocks.shape).ravel()
    return sp.csr_matrix((blocks.ravel(), (rows, cols)), shape=(n * NDOF, n * NDOF))


def linearize(blade: NonlinearBlade, q: np.ndarray, omega2: float) -> BladeModel:
    """The linear model about a state: ``M x'' + K x = 0`` on the free DOFs.

    K is the tangent ``-dr/dq`` mapped to the local-frame DOFs of `local_transform` with its
    rows projected on the same frames; M the bodies in the current frames. K does not depend
    on Omega in the ``K0 + Omega^2 K2`` form (K2 is empty): the model is valid at this speed.

    With a free root DOF the model is in hinge coordinates (`bladecli.model.hinges`, basis
    `NonlinearBlade.root_basis`): the material part of the tangent (`jacobian` with
    ``split``), which annihilates the rigid motions of the deflected blade, is assembled on
    the relative coordinates only, ``Z K_m Z``; the rest of the tangent (geometric and load
    stiffness, root springs) and M are transformed, ``T^T A T``. On a hingeless root T = I
    and the tangent is used whole, as before.

    Args:
        blade: the blade.
        q: (n_dof,) state (an equilibrium at omega2, or the undeformed state).
        omega2: Omega^2 of the state, (rad/s)^2.

    Returns:
        A `BladeModel` for `bladecli.solvers.eigen` at this speed (its ``tension``, the
        linear model's tension per Omega^2, is zero: the internal loads are in the state).

    Raises:
        ModelError: the round-off of the transformed part bounds a hinge frequency's error
            above `hinges.ROUNDOFF_MAX` (`_check_roundoff`), or the state's hinge equilibrium
            is resolved worse than that (`_check_state`).
    """
    M = blade.free_mass(q)
    free = blade.free
    basis = blade.root_basis(q)
    K_low = None
    if basis.identity:
        # the tangent at q itself (a Newton solve's last tangent may be an iterate's before
        # the last step: with EA = 1e6 EI its internal loads, and so its geometric stiffness,
        # are not the state's), its sums and transforms also in extended precision (K0_low:
        # the polish's residuals take both)
        J, extended = blade.jacobian_extended(q, omega2)
        K = blade.local_tangent(q, J)
        K_low = blade.local_tangent_low(q, J, extended)
        model_basis = None
    else:
        J_m, J_r = blade.jacobian(q, omega2, None, True)
        K_r = blade.local_tangent(q, J_r)
        _check_roundoff(blade, K_r, M, omega2, basis)
        _check_state(blade, q, omega2, basis, M)
        K = (basis.material(blade.local_tangent(q, J_m)) + basis.congruence(K_r)).tocsr()
        K.sort_indices()
        M = basis.congruence(M)
        model_basis = basis
    K2 = sp.csr_matrix((np.zeros_like(K.data), K.indices, K.indptr), shape=K.shape)
    tension = np.zeros((blade.mesh.n_elements, 2))  # not a K0 + Omega^2 K2 model: unused
    return BladeModel(spec=blade.spec, mesh=blade.mesh, M=M, K0=K, K2=K2, free=free,
                      tension=tension, body_arrays=blade.bodies, basis=model_basis,
                      K0_low=K_low, K2_low=None if K_low is None else K2.copy())


def _check_roundoff(blade: NonlinearBlade, K_rest: sp.csr_matrix, M: sp.csr_matrix,
                    omega2: float, basis: RootBasis) -> None:
    """Refuse a model whose round-off on the hinge modes exceeds `hinges.ROUNDOFF_MAX`.

    In hinge coordinates the material part of the tangent is zero on the hinge coordinates by
    construction; the rest (geometric and load stiffness: internal loads times O(1) factors,
    Omega^2 times the bodies) is transformed, ``T^T K_rest T``, and its round-off bounds the
    hinge frequencies' error (`hinges.roundoff_bound` of ``K_rest`` in the local nodal DOFs).
    It is far below `hinges.ROUNDOFF_MAX` unless the internal loads are out of all proportion
    to the hinge's stiffness; where it is not, a ModelError says so instead of a wrong number.

    Args:
        blade: the blade.
        K_rest: the non-material part of the tangent, local nodal free DOFs.
        M: mass, local nodal free DOFs.
        omega2: Omega^2, (rad/s)^2.
        basis: the hinge coordinates (`NonlinearBlade.root_basis`).
    """
    free = blade.free
    springs = np.zeros(free.size)
    root = free < NDOF
    springs[root] = np.asarray(blade.spec.root_springs, dtype=float)[free[root]]
    rho = roundoff_bound(K_rest, M, basis, springs, omega2)
    worst = int(np.argmax(rho))
    if rho[worst] <= ROUNDOFF_MAX:
        return
    factor = rho[worst] / ROUNDOFF_MAX
    dof = ("ux", "uy", "uz", "rx", "ry", "rz")[int(free[basis.root[worst]])]
    raise ModelError(
        f"blade {blade.spec.name!r} is beyond double precision about its steady state: on "
        f"{blade.mesh.n_elements} elements the round-off of the geometric and centrifugal "
        f"stiffness on the rigid hinge motion ({dof}) bounds the error of its frequency at "
        f"{rho[worst]:.1e}, {factor:.3g} times the {ROUNDOFF_MAX:.0e} allowed: the internal "
        "loads of the steady state are out of proportion to the hinge's stiffness (its spring "
        "plus Omega^2 times the blade's inertia about it). Check the magnitudes of the "
        "masses, the radius and the speed against the root springs, or use fewer elements "
        "(docs/theory.md, 'Hinge coordinates')")


def _check_state(blade: NonlinearBlade, q: np.ndarray, omega2: float, basis: RootBasis,
                 M: sp.csr_matrix) -> None:
    """Refuse a steady state whose hinge angles double precision does not resolve.

    The hinge equation of the state is the moment of every node's equation about the hinge,
    ``(T^T R^T r)_d`` (`root_basis`): internal loads cancel in it, so what is left at a solved
    state is the round-off of the internal loads (eps times EA times the strains' terms, and
    eps EI over the element length), summed over the nodes. Divided by the hinge's own
    stiffness (its spring plus Omega^2 r_d^T M r_d, as in `hinges.roundoff_bound`) it is the
    Newton correction the hinge angle still lacks, rad; the frequencies about the state move
    by about as much, relative (measured on the near-rigid blade of issue 22 with 8 deg
    precone: 1e-15 at EA = 1e14, 1e-3 at 1e16 with errors of 2e-4 to 1e-3, 3e-2 at 1e18 with
    8e-3). Above `hinges.ROUNDOFF_MAX` a ModelError says so (hinge angles only).

    Args:
        blade: the blade. q: (n_dof,) the state. omega2: Omega^2, (rad/s)^2.
        basis: its hinge coordinates. M: mass, local nodal free DOFs.
    """
    free = blade.free
    rows = (blade.row_transform(q) @ blade.residual(q, omega2))[free]
    hinge = rows + basis.N.T @ rows  # T^T r
    k = np.asarray(blade.spec.root_springs, dtype=float)
    worst, where = 0.0, -1
    for j in basis.root:
        d = int(free[j])
        if d < 3:
            continue
        e = np.zeros(basis.n)
        e[j] = 1.0
        r = basis.physical(e)
        stiffness = omega2 * float(r @ (M @ r)) + abs(float(k[d]))
        if stiffness > 0.0 and abs(hinge[j]) / stiffness > worst:
            worst, where = abs(float(hinge[j])) / stiffness, d
    if worst <= ROUNDOFF_MAX:
        return
    table = blade.spec.sections.D
    names = ("EA", "GAy", "GAz", "GJ", "EIy", "EIz")
    diag = np.abs(np.diagonal(table, axis1=1, axis2=2)).max(axis=0)
    big = int(np.argmax(diag))
    dof = ("ux", "uy", "uz", "rx", "ry", "rz")[where]
    raise ModelError(
        f"blade {blade.spec.name!r} is beyond double precision about its steady state: with "
        f"{names[big]} up to {diag[big]:.3g} on {blade.mesh.n_elements} elements, the "
        f"round-off of the internal loads leaves the hinge angle ({dof}) of the steady state "
        f"uncertain by {worst:.1e} rad (the frequencies by about as much, relative), more "
        f"than the {ROUNDOFF_MAX:.0e} allowed. Lower {names[big]} and the other very large "
        "section stiffnesses (a blade that stiff in them behaves the same; the round-off "
        "grows faster than the stiffness, so a factor of 10 may already do: on the rigid "
        "blade of issue 22 EA = 1e15 passes, 1e16 does not) (docs/theory.md, "
        "'Hinge coordinates')")
