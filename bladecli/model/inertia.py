"""Lumped mass and inertia at the nodes (paper eq. 18-24), and the centrifugal terms of the
lumped bodies (eq. 30-32 and the propeller moment the paper drops).

Why the finite-volume split: the elastic equilibrium of the element is written for three control
volumes bounded by the evaluation points (eq. 7-8), so each node carries the mass of exactly the
volume whose equilibrium it expresses: 0.2113, 0.5774, 0.2113 of the element (the volumes of the
end nodes of neighbouring elements add up). The inertial load of a volume then enters the same
equation as its internal loads, and the centrifugal tension computed from these masses is in exact
equilibrium with the lumped model (see `bladecli.model.prestress`).

Simpson lumping (``mesh: {lumping: simpson}``, an option; the finite-volume split stays the
default): each element's mass, first moment and section inertia are integrated by Simpson's rule
on its three nodes, 1/6 : 2/3 : 1/6 of the element, with the section values at the node taken
from inside the element (so a step of the table at an element boundary is respected). This is
the nodal-quadrature lumping of the quadratic shape functions. It integrates the blade's mass
exactly when the properties are linear over each element, but the node's mass is no longer the
mass of its finite volume; the tension is still taken from the lumped masses, so the reference
state stays exactly in equilibrium. Which lumping converges faster depends on the mode
(docs/performance.md measures it).

Each node is a rigid body: mass m, centre of mass at offset f from the node (blade axes), and
inertia tensor J_n about the node (eq. 24: J_n = J_CM + m [f x][f x]^T).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bladecli.model.sections import (
    SectionValues,
    interpolate,
    interpolate_rows,
    interpolation_weights,
    quadrature,
    skew,
    skews,
    twist_rotation,
    twist_rotations,
)
from bladecli.model.spec import PointMass, SectionTable

_EZ = np.array([0.0, 0.0, 1.0])
_P = np.diag([1.0, 1.0, 0.0])
"""Projection onto the plane of rotation (Omega along z): Omega x Omega x v = -Omega^2 P v."""


@dataclass(frozen=True)
class NodeBody:
    """Lumped rigid body of one node.

    Attributes:
        m: mass, kg.
        s: (3,) first moment m f about the node, kg m (blade axes).
        J: (3, 3) inertia tensor about the node, kg m^2 (blade axes).
    """

    m: float
    s: np.ndarray
    J: np.ndarray

    @property
    def f(self) -> np.ndarray:
        """Centre-of-mass offset from the node, m."""
        return self.s / self.m if self.m > 0.0 else np.zeros(3)

    @property
    def J_cm(self) -> np.ndarray:
        """Inertia tensor about the centre of mass, kg m^2."""
        f = self.f
        fx = skew(f)
        return self.J - self.m * fx @ fx.T

    def __add__(self, other: NodeBody) -> NodeBody:
        return NodeBody(self.m + other.m, self.s + other.s, self.J + other.J)


def section_body(
    table: SectionTable, a: float, b: float, length: float, pitch_rad: float
) -> NodeBody:
    """Mass, first moment and inertia of the blade between span fractions a and b.

    The section inertias Jx, Jy, Jz of the deck are per length, about the reference line, in the
    section principal axes; they are rotated by the local twist (plus pitch). The spanwise spread
    of the mass inside the volume is not added as rotary inertia: the lumped model carries the
    section's own inertia only, as in eq. 24.

    Args:
        table: section table.
        a, b: span fractions bounding the volume.
        length: blade length L, m (span fraction -> m).
        pitch_rad: collective pitch, rad.

    Returns:
        The lumped body.
    """
    pts, wts = quadrature(table, a, b)
    if pts.size == 0:
        return NodeBody(0.0, np.zeros(3), np.zeros((3, 3)))
    v = interpolate(table, pts)
    w = wts * length
    m = float(np.sum(w * v.m))
    s = np.zeros(3)
    J = np.zeros((3, 3))
    for q in range(pts.size):
        R = twist_rotation(v.twist_rad[q] + pitch_rad)
        f = R @ np.array([0.0, v.cg[q, 0], v.cg[q, 1]])
        s += w[q] * v.m[q] * f
        J += w[q] * (R @ np.diag([v.Jx[q], v.Jy[q], v.Jz[q]]) @ R.T)
    return NodeBody(m, s, J)


def point_body(pm: PointMass, twist_rad: float) -> NodeBody:
    """A deck point mass as a node body (eq. 24: J_n = J_CM + m [f x][f x]^T).

    Its inertia tensor (the full 3x3 ``pm.inertia`` when given, else diag(Jx, Jy, Jz)) is about
    its own centre of mass in the local section axes, and is rotated to blade axes by the
    local twist (plus pitch) together with its offset.

    Args:
        pm: the point mass (kg, kg m^2, m).
        twist_rad: local twist plus collective pitch at its span, rad.

    Returns:
        The node body: mass, first moment about the node and inertia about the node.
    """
    R = twist_rotation(twist_rad)
    f = R @ np.array([0.0, pm.cg[0], pm.cg[1]])
    fx = skew(f)
    J = R @ pm.inertia_cm @ R.T + pm.m * fx @ fx.T
    return NodeBody(pm.m, pm.m * f, J)


def mass_block(body: NodeBody) -> np.ndarray:
    """Nodal mass matrix of eq. 24: [[m I, m [f x]^T], [m [f x], J_n]].

    Returns:
        (6, 6) symmetric matrix.
    """
    Sx = skew(body.s)
    Mb = np.zeros((6, 6))
    Mb[0:3, 0:3] = body.m * np.eye(3)
    Mb[0:3, 3:6] = Sx.T
    Mb[3:6, 0:3] = Sx
    Mb[3:6, 3:6] = body.J
    return Mb


def centrifugal_block(body: NodeBody, radius: float) -> np.ndarray:
    """Stiffness of the centrifugal field on a lumped body, per Omega^2 (eq. 30-32 and more).

    The body's centrifugal potential is V = -Omega^2/2 [m c^T P c + (R^T e_z)^T J_CM (R^T e_z)],
    c the position of its centre of mass, R the node rotation. Its Hessian at the reference state
    gives, for Omega = Omega e_z:

    * the destabilising force of eq. 31, -m Omega x Omega x dx, with both its in-plane (eq. 32)
      and its radial component (eq. 32 drops the radial one; it is kept here because it is part
      of the same exact term and costs nothing);
    * the same force acting at the centre-of-mass offset (translation-rotation coupling through
      [f x]) and the second-order motion of an offset centre of mass under the radial load;
    * the propeller moment of the section inertia (dropped by the paper):
      K_phi = -Omega^2 ([e_z x]^T J [e_z x] + sym(J e_z e_z^T) - (e_z^T J e_z) I), which for
      principal axes gives Omega^2 (Jz - Jy) on torsion, so that a rigid-section blade has
      nu_T^2 = nu_T0^2 + (Jz - Jy)/Jx.

    Steady loads other than the radial one (the in-plane component of an offset centre of mass,
    the steady propeller moment of a twisted section) are not applied to the reference state.

    Args:
        body: the lumped body at the node.
        radius: distance of the node from the rotation axis, m.

    Returns:
        (6, 6) symmetric matrix K_cf; the stiffness is Omega^2 K_cf.
    """
    K = np.zeros((6, 6))
    f = body.f
    m = body.m
    if m > 0.0:
        L = np.hstack([np.eye(3), -skew(f)])
        c0 = np.array([radius, 0.0, 0.0]) + f
        Pc0 = _P @ c0
        G = 0.5 * (np.outer(Pc0, f) + np.outer(f, Pc0)) - float(c0 @ _P @ f) * np.eye(3)
        K -= m * (L.T @ _P @ L)
        K[3:6, 3:6] -= m * G
    Jc = body.J_cm
    ez = skew(_EZ)
    Jaa = Jc @ np.outer(_EZ, _EZ)
    Q = ez.T @ Jc @ ez + 0.5 * (Jaa + Jaa.T) - float(_EZ @ Jc @ _EZ) * np.eye(3)
    K[3:6, 3:6] -= Q
    return K


# ----------------------------------------------------------------------------------------------
# all nodes at once (the vectorised assembly and the Simpson lumping)

SIMPSON_WEIGHTS = np.array([1.0, 4.0, 1.0]) / 6.0
"""Simpson's rule on a 3-node element: fractions of the element carried by nodes 1, 2, 3."""

_GAUSS3_X = np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
_GAUSS3_W = np.array([5.0, 8.0, 5.0]) / 9.0


@dataclass(frozen=True)
class Stations:
    """Quadrature stations of a lumping: where the section table is sampled for which node.

    Attributes:
        span: (k,) span fraction of every station.
        weight: (k,) weight in span-fraction units (times the blade length L it is in m).
        node: (k,) index of the node that receives the station's contribution.
        side: (k,) at a step of the table, -1 takes the inboard row, +1 the outboard row.
    """

    span: np.ndarray
    weight: np.ndarray
    node: np.ndarray
    side: np.ndarray


def volume_stations(table: SectionTable, lo: np.ndarray, hi: np.ndarray) -> Stations:
    """Gauss stations integrating every node's finite volume [lo_n, hi_n] (`section_body`).

    The volumes tile the blade, so the union of their bounds and of the table rows splits the
    span into pieces that each lie in one volume and on one linear piece of the table; three
    Gauss points per piece make the integrals exact, as `section_body` does node by node.

    Args:
        table: the section table.
        lo, hi: (n_nodes,) span fractions bounding the volumes, lo[n + 1] = hi[n].

    Returns:
        The stations (3 per piece).
    """
    inner = table.span[(table.span > lo[0]) & (table.span < hi[-1])]
    knots = np.unique(np.concatenate([lo, hi[-1:], inner]))
    a, b = knots[:-1], knots[1:]
    keep = b > a
    a, b = a[keep], b[keep]
    return piece_stations(a, b, np.searchsorted(lo, a, side="right") - 1)


def piece_stations(a: np.ndarray, b: np.ndarray, owner: np.ndarray) -> Stations:
    """Three Gauss points on each piece [a_k, b_k] of span, for node ``owner[k]``.

    Args:
        a, b: (k,) span fractions bounding the pieces (each on one linear piece of the table).
        owner: (k,) node of every piece.

    Returns:
        The stations (3 per piece; exact for the products of two linear functions).
    """
    half = 0.5 * (b - a)
    pts = (0.5 * (a + b))[:, None] + half[:, None] * _GAUSS3_X
    wts = half[:, None] * _GAUSS3_W
    return Stations(pts.ravel(), wts.ravel(), np.repeat(owner, 3), np.ones(pts.size, dtype=int))


def simpson_stations(span: np.ndarray, connectivity: np.ndarray) -> Stations:
    """Simpson stations: every node of every element, weighted 1/6, 2/3, 1/6 of the element.

    An element-end node takes the table's value from inside the element (outboard of its
    inboard node, inboard of its outboard node).

    Args:
        span: (n_nodes,) span fraction of the nodes.
        connectivity: (n_elements, 3) node indices of every element.

    Returns:
        The stations (3 per element).
    """
    conn = np.asarray(connectivity)
    le = span[conn[:, 2]] - span[conn[:, 0]]
    side = np.broadcast_to(np.array([1, 1, -1]), conn.shape)
    return Stations(span[conn].ravel(), (le[:, None] * SIMPSON_WEIGHTS).ravel(), conn.ravel(),
                    side.ravel().copy())


@dataclass(frozen=True)
class InertialValues:
    """The inertial section properties at k stations (the part of `SectionValues` the node
    bodies use).

    Attributes:
        m: (k,) kg/m. Jx, Jy, Jz: (k,) kg m. twist_rad: (k,) rad. cg: (k, 2) m, section axes.
    """

    m: np.ndarray
    Jx: np.ndarray
    Jy: np.ndarray
    Jz: np.ndarray
    twist_rad: np.ndarray
    cg: np.ndarray


def inertial_values(table: SectionTable, stations: Stations) -> InertialValues:
    """Inertial section values at the stations, each on its own side of a step of the table."""
    wts = interpolation_weights(table, stations.span, stations.side)
    return InertialValues(
        m=interpolate_rows(table.m, wts),
        Jx=interpolate_rows(table.Jx, wts),
        Jy=interpolate_rows(table.Jy, wts),
        Jz=interpolate_rows(table.Jz, wts),
        twist_rad=np.deg2rad(interpolate_rows(table.twist_deg, wts)),
        cg=interpolate_rows(table.cg, wts),
    )


@dataclass(frozen=True)
class BodyArrays:
    """Lumped bodies of all nodes, as arrays (the fields of `NodeBody`, node by node).

    Attributes:
        m: (n,) mass, kg.
        s: (n, 3) first moment about the node, kg m (blade axes).
        J: (n, 3, 3) inertia tensor about the node, kg m^2 (blade axes).
    """

    m: np.ndarray
    s: np.ndarray
    J: np.ndarray

    def body(self, n: int) -> NodeBody:
        """The body of node n."""
        return NodeBody(float(self.m[n]), self.s[n].copy(), self.J[n].copy())


def station_bodies(
    values: InertialValues | SectionValues,
    stations: Stations,
    length: float,
    pitch_rad: float,
    n_nodes: int,
) -> BodyArrays:
    """Mass, first moment and section inertia of the stations, summed per node (eq. 18-24).

    Linear in the section values m, cg (through m cg), Jx, Jy, Jz: with indicator values it
    gives the bodies' derivatives (`bladecli.model.derivatives`).

    Args:
        values: section values at the stations.
        stations: the stations (weights in span fraction).
        length: blade length L, m.
        pitch_rad: collective pitch, rad.
        n_nodes: number of nodes.

    Returns:
        The node bodies.
    """
    w = stations.weight * length
    R = twist_rotations(values.twist_rad + pitch_rad)
    wm = w * values.m
    f = R[:, :, 1] * values.cg[:, 0, None] + R[:, :, 2] * values.cg[:, 1, None]
    Jd = np.stack([values.Jx, values.Jy, values.Jz], axis=1) * w[:, None]
    J = np.einsum("kij,kj,klj->kil", R, Jd, R)
    node = stations.node
    m = np.bincount(node, weights=wm, minlength=n_nodes)
    return BodyArrays(m, _sum_per_node(node, wm[:, None] * f, n_nodes),
                      _sum_per_node(node, J, n_nodes))


def _sum_per_node(node: np.ndarray, values: np.ndarray, n_nodes: int) -> np.ndarray:
    """(n_nodes, ...) sums of the stations' ``values`` (k, ...) per node, in station order (as
    ``np.add.at``, one ``bincount`` per component)."""
    flat = values.reshape(values.shape[0], -1)
    out = np.empty((n_nodes, flat.shape[1]))
    for i in range(flat.shape[1]):
        out[:, i] = np.bincount(node, weights=flat[:, i], minlength=n_nodes)
    return out.reshape((n_nodes, *values.shape[1:]))


def mass_blocks(bodies: BodyArrays) -> np.ndarray:
    """`mass_block` (eq. 24) of every node.

    Returns:
        (n, 6, 6) symmetric matrices.
    """
    n = bodies.m.size
    Mb = np.zeros((n, 6, 6))
    Sx = skews(bodies.s)
    Mb[:, 0, 0] = Mb[:, 1, 1] = Mb[:, 2, 2] = bodies.m
    Mb[:, 0:3, 3:6] = np.swapaxes(Sx, 1, 2)
    Mb[:, 3:6, 0:3] = Sx
    Mb[:, 3:6, 3:6] = bodies.J
    return Mb


def centrifugal_blocks(bodies: BodyArrays, radius: np.ndarray) -> np.ndarray:
    """`centrifugal_block` (eq. 30-32 and the propeller moment) of every node, per Omega^2.

    Args:
        bodies: the node bodies.
        radius: (n,) distance of every node from the rotation axis, m.

    Returns:
        (n, 6, 6) symmetric matrices.
    """
    m = bodies.m
    n = m.size
    has = m > 0.0
    f = np.zeros((n, 3))
    f[has] = bodies.s[has] / m[has, None]
    fx = skews(f)
    L = np.zeros((n, 3, 6))
    L[:, :, :3] = np.eye(3)
    L[:, :, 3:] = -fx
    c0 = f.copy()
    c0[:, 0] += radius
    Pc0 = c0 * np.diag(_P)
    G = 0.5 * (Pc0[:, :, None] * f[:, None, :] + f[:, :, None] * Pc0[:, None, :])
    G -= np.einsum("ki,ki->k", Pc0, f)[:, None, None] * np.eye(3)
    K = -m[:, None, None] * (np.swapaxes(L, 1, 2) @ (_P @ L))
    K[:, 3:6, 3:6] -= m[:, None, None] * G
    Jc = bodies.J - m[:, None, None] * (fx @ np.swapaxes(fx, 1, 2))
    ez = skew(_EZ)
    Jaa = Jc[:, :, 2, None] * _EZ[None, None, :]
    Q = (ez.T @ Jc @ ez) + 0.5 * (Jaa + np.swapaxes(Jaa, 1, 2))
    Q -= Jc[:, 2, 2][:, None, None] * np.eye(3)
    K[:, 3:6, 3:6] -= Q
    return K


def centrifugal_block_derivatives(
    bodies: BodyArrays, dbodies: BodyArrays, radius: np.ndarray
) -> np.ndarray:
    """`bladecli.model.derivatives.centrifugal_block_derivative` of every node at once.

    The chain rule through f = s/m and J_CM = J - m [f x][f x]^T (see there):
    df = (ds - f dm)/m, dJ_CM = dJ - dm [f x][f x]^T - m ([df x][f x]^T + [f x][df x]^T).

    Args:
        bodies: the node bodies of the model.
        dbodies: their derivatives (dm kg, ds kg m, dJ kg m^2 per parameter unit).
        radius: (n,) distance of every node from the rotation axis, m.

    Returns:
        (n, 6, 6) derivatives of the blocks, per Omega^2 per parameter unit.
    """
    m, dm = bodies.m, dbodies.m
    n = m.size
    has = m > 0.0
    safe = np.where(has, m, 1.0)
    f = np.where(has[:, None], bodies.s / safe[:, None], 0.0)
    df = np.where(has[:, None], (dbodies.s - f * dm[:, None]) / safe[:, None], 0.0)
    fx, dfx = skews(f), skews(df)
    L = np.zeros((n, 3, 6))
    L[:, :, :3] = np.eye(3)
    L[:, :, 3:] = -fx
    dL = np.zeros((n, 3, 6))
    dL[:, :, 3:] = -dfx
    p = np.diag(_P)
    c0 = f.copy()
    c0[:, 0] += radius
    Pc0, Pdf = c0 * p, df * p
    eye = np.eye(3)

    def outer(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return a[:, :, None] * b[:, None, :]

    G = 0.5 * (outer(Pc0, f) + outer(f, Pc0)) - np.einsum("ki,ki->k", Pc0, f)[:, None,
                                                                              None] * eye
    dG = 0.5 * (outer(Pdf, f) + outer(Pc0, df) + outer(df, Pc0) + outer(f, Pdf)) - (
        np.einsum("ki,ki->k", df * p, f) + np.einsum("ki,ki->k", c0, Pdf))[:, None, None] * eye
    LT, dLT = np.swapaxes(L, 1, 2), np.swapaxes(dL, 1, 2)
    mm, dmm = (m * has)[:, None, None], (dm * has)[:, None, None]
    dK = -(dmm * (LT @ (_P @ L)) + mm * (dLT @ (_P @ L) + LT @ (_P @ dL)))
    dK[:, 3:6, 3:6] -= dmm * G + mm * dG
    fxT, dfxT = np.swapaxes(fx, 1, 2), np.swapaxes(dfx, 1, 2)
    dJc = dbodies.J - dmm * (fx @ fxT) - mm * (dfx @ fxT + fx @ dfxT)
    # the propeller part -Q(J_CM) is linear in J_CM: a massless body with J = dJ_CM gives it
    dK += centrifugal_blocks(BodyArrays(np.zeros(n), np.zeros((n, 3)), dJc), radius)
    return dK
