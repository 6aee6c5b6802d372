"""Quasi-steady strip aerodynamics of the rotating blade, linearised: Ca and Ka.

Symbols (hub frame of `bladecli.model.assembly`: x radial, y in the rotor plane toward the
direction of rotation, z along the rotation axis; the rotor turns at Omega >= 0 about +z, so
the blade moves toward +y and its leading edge points to +y):

    Omega   rotor speed, rad/s            rho     air density, kg/m^3
    c, ch   chord, m                      ac      aerodynamic centre from the reference
    a       lift slope, 1/rad                     axis along the chord, m (+ toward the LE)
    theta   aerodynamic pitch of the section (twist + collective or blade pitch), rad, + nose
            up (a rotation about +x turns the leading edge toward +z)
    e1, c0, n0   span, chord (toward the LE) and normal unit vectors of the section:
            c0 = R (0, cos theta, sin theta), n0 = R (0, -sin theta, cos theta), e1 = c0 x n0
            (R the node frame: identity on the straight blade)
    u, phi  the node's displacement and small rotation (its six DOFs), du, dphi their rates
    dr      the strip's spanwise length: the node's share of the lumped mass (its finite
            volume, or its Simpson weight), so strips and node bodies are the same sections

Every node carries one strip. The section at the node (position P0 + u) sees the air at the
relative velocity (A1)

    W = V_air - Omega e_z x (P0 + u) - du - (dphi . e1) e1 x p0,     p0 = d34 c0

the last term the pitch-rate term: the torsion rate's velocity at the three-quarter-chord
point (the quasi-steady collocation point, half a chord behind the aerodynamic centre,
d34 = ac - ch/2 from the reference axis).

V_air = -lambda Omega R e_z in hover (uniform inflow through the disc, `hover_inflow`), or
V e_z in wind without induction, V (1 - a) e_z - a' Omega r e_t with blade-element momentum
(`bem_induction`, equations B1-B5 of docs/theory.md; `air_velocity` chooses). The section's
axes turn with the node: c = c0 + phi x c0,
n = n0 + phi x n0, e = e1 + phi x e1. Strip theory keeps the part of W in the section's plane
(A2):

    W_c = W . c,   W_n = W . n,   q^2 = W_c^2 + W_n^2,   alpha = atan2(W_n, -W_c)

(with W = (0, -Omega r, -v) and theta = 0: alpha = -atan(v / (Omega r)), the hover inflow
angle). With CL = a (alpha - alpha0), CD = cd0 + cd1 alpha + cd2 alpha^2, the force per unit
length (lift perpendicular to the in-plane wind, drag along it) and the moment about the node
(the force acting at the aerodynamic centre ac c, and cm0 about it) are (A3, A4)

    F = (rho ch / 2) q [CL (W_n c - W_c n) + CD (W_c c + W_n n)]
    M = ac c x F + (rho ch^2 / 2) (cm0 q^2 + (pi / 2) d34 q dtheta/dt) e,  dtheta/dt = dphi . e1

(the last term the non-circulatory pitch damping of thin-airfoil theory, Theodorsen's
-pi rho b^3 U (1/2 - a) dtheta/dt: without it quasi-steady strips leave the torsion of a blade
whose reference axis lies on the aerodynamic centre undamped, and damp it negatively behind)

and the strip's loads on its node are dr (F, M). Linearised about the state z = 0 (the
straight blade, or the node frames and positions of a steady state): f = f0 + J (z, dz) with
the analytic Jacobian `strip_jacobian` (A5, chain rule through A1-A4; a unit test checks it
against central differences of `strip_loads`), and the equation of motion
M x'' + ... + K x = f gains (A6)

    Ca = -dr df/d(du, dphi),     Ka = -dr df/d(u, phi)

node block by node block, mapped to the model's coordinates as the gyroscopic matrix is
(`bladecli.model.gyroscopic`). Ka is not symmetric (the lift of a twisted section does work
on the flap motion). The inflow is frozen in the linearisation (no dynamic inflow), and the
steady aerodynamic loads f0 are the steady state's external loads (`AeroLoads`, A9: the
strips at the deflected node positions and frames, momentum inflow solved for the thrust of
each state), so the matrices are linearised about the blade as the air deflects it: see
docs/theory.md, "Quasi-steady aerodynamics".
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Protocol

import numpy as np
import scipy.sparse as sp

from bladecli.errors import ModelError
from bladecli.model.assembly import NDOF, BladeModel, Mesh, block_matrix, node_volumes
from bladecli.model.inertia import SIMPSON_WEIGHTS, BodyArrays
from bladecli.model.loads import UserLoads
from bladecli.model.sections import interpolate
from bladecli.model.spec import AeroSpec, AeroTable, BladeSpec

_EZ = np.array([0.0, 0.0, 1.0])

PITCH_DAMPING = np.pi / 2.0
"""The non-circulatory pitch-damping moment of thin-airfoil theory per (rho ch^2 / 2) q d34
dtheta/dt: Theodorsen's -pi rho b^3 U (1/2 - a) dtheta/dt with b = ch/2 and the axis at
a = -1/2 + 2 ac / ch semichords aft of mid-chord, i.e. (pi/4) rho ch^2 U d34 dtheta/dt (A4)."""

BEM_PHI_TOL = 1.0e-12
"""Width of the bracket of every strip's inflow angle at which the BEM bisection stops, rad."""

BEM_MAX_BISECTIONS = 200
"""Bisections of the BEM inflow angle after which it gives up (the bracket of pi/2 reaches
`BEM_PHI_TOL` in 41)."""

BUHL_SWITCH = 2.0 / 3.0
"""k = sigma' Cn / (4 F sin^2 phi) above which the axial induction (a > 0.4) follows Buhl's
empirical thrust curve instead of momentum theory (B3)."""


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(..., 3) x (..., 3) -> (..., 3): the cross product, broadcast, with the operations of
    ``np.cross`` (the same numbers, to the bit) without its axis handling, which cost 35% of a
    wind fan plot's time in the BEM's strip loads (benchmarks/aero_fanplot_bench.py)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def skew(v: np.ndarray) -> np.ndarray:
    """(..., 3) -> (..., 3, 3) cross-product matrices [v x]."""
    v = np.asarray(v)
    S = np.zeros((*v.shape[:-1], 3, 3), dtype=v.dtype)
    S[..., 0, 1], S[..., 0, 2] = -v[..., 2], v[..., 1]
    S[..., 1, 0], S[..., 1, 2] = v[..., 2], -v[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -v[..., 1], v[..., 0]
    return S


@dataclass(frozen=True)
class Strips:
    """The blade's strips, one per node, about the state they are linearised at.

    Attributes:
        position: (n, 3) node positions in the hub frame, m.
        frame: (n, 3, 3) node frames (the DOFs' axes; identity on the straight blade).
        dr: (n,) spanwise length of every strip, m.
        chord, ac, lift_slope, alpha0, cd0, cd1, cd2, cm0: (n,) section data at the nodes
            (m, m, 1/rad, rad, -, 1/rad, 1/rad^2, -).
        theta: (n,) aerodynamic pitch of every section, rad (twist + pitch).
    """

    position: np.ndarray
    frame: np.ndarray
    dr: np.ndarray
    chord: np.ndarray
    ac: np.ndarray
    lift_slope: np.ndarray
    alpha0: np.ndarray
    cd0: np.ndarray
    cd1: np.ndarray
    cd2: np.ndarray
    cm0: np.ndarray
    theta: np.ndarray

    @cached_property
    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(c0, n0, e1), each (n, 3): chord (toward the LE), normal and span unit vectors
        (computed once per strips: the BEM bisection evaluates the loads of the same strips
        some 45 times)."""
        ct, st = np.cos(self.theta), np.sin(self.theta)
        zero = np.zeros_like(ct)
        c_loc = np.stack([zero, ct, st], axis=1)
        n_loc = np.stack([zero, -st, ct], axis=1)
        c0 = np.einsum("nij,nj->ni", self.frame, c_loc)
        n0 = np.einsum("nij,nj->ni", self.frame, n_loc)
        return c0, n0, cross(c0, n0)

    @property
    def d34(self) -> np.ndarray:
        """(n,) the three-quarter-chord point from the reference axis, m (+ toward the LE)."""
        return self.ac - 0.5 * self.chord


def strip_lengths(spec: BladeSpec, mesh: Mesh) -> np.ndarray:
    """(n_nodes,) spanwise length of every node's strip, m: its finite volume, or its Simpson
    weights (`BladeSpec.lumping`), the sections that carry the lumped mass (eq. 18-24)."""
    if spec.lumping == "simpson":
        dr = np.zeros(mesh.n_nodes)
        conn = mesh.connectivity
        le = mesh.x[conn[:, 2]] - mesh.x[conn[:, 0]]
        for i in range(3):
            np.add.at(dr, conn[:, i], SIMPSON_WEIGHTS[i] * le)
        return dr
    lo, hi = node_volumes(mesh)
    return (hi - lo) * spec.length


def _rows(table: AeroTable, name: str, span: np.ndarray) -> np.ndarray:
    return np.interp(span, table.span, getattr(table, name))


def section_data(spec: BladeSpec, aero: AeroSpec, span: np.ndarray) -> dict[str, np.ndarray]:
    """The aerodynamic data at span fractions (linear between the rows of ``aero.table``;
    the structural twist where the rows give no aerodynamic one), SI, angles in rad."""
    t = aero.table
    out = {name: _rows(t, name, span)
           for name in ("chord", "ac", "lift_slope", "cd0", "cd1", "cd2", "cm0")}
    out["alpha0"] = np.deg2rad(_rows(t, "alpha0_deg", span))
    given = np.isfinite(t.twist_deg)
    structural = np.rad2deg(interpolate(spec.sections, span).twist_rad)
    if given.all():
        twist = _rows(t, "twist_deg", span)
    elif not given.any():
        twist = structural
    else:  # rows without a twist take the structural twist at their span
        rows = np.where(given, t.twist_deg,
                        np.rad2deg(interpolate(spec.sections, t.span).twist_rad))
        twist = np.interp(span, t.span, rows)
    out["theta"] = np.deg2rad(twist + aero.pitch_deg)
    return out


def strips_of(spec: BladeSpec, mesh: Mesh, position: np.ndarray | None = None,
              frame: np.ndarray | None = None) -> Strips:
    """The strips of a blade: on its straight axis (default), or at the positions and node
    frames of a steady state (hub frame)."""
    aero = _aero(spec)
    n = mesh.n_nodes
    if position is None:
        position = np.zeros((n, 3))
        position[:, 0] = mesh.radius
    if frame is None:
        frame = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
    return Strips(position=np.asarray(position, dtype=float), frame=np.asarray(frame),
                  dr=strip_lengths(spec, mesh), **section_data(spec, aero, mesh.span))


def _aero(spec: BladeSpec) -> AeroSpec:
    if spec.aero is None:
        raise ModelError(f"{spec.name!r} has no aerodynamics (physics.aerodynamics: none)")
    return spec.aero


# ----------------------------------------------------------------------------------------------
# the strip loads and their Jacobian


def relative_air(strips: Strips, omega: float, v_air: np.ndarray, z: np.ndarray) -> np.ndarray:
    """(n, 3) air velocity relative to every three-quarter-chord point (A1), hub frame, m/s.

    Args:
        strips: the strips. omega: rotor speed, rad/s. v_air: (n, 3) air velocity, hub frame.
        z: (n, 12) node states (u, phi, du, dphi) about the strips' state, hub frame.
    """
    c0, _, e1 = strips.axes
    p0 = strips.d34[:, None] * c0
    u, du, dphi = z[:, :3], z[:, 6:9], z[:, 9:]
    pitch_rate = np.einsum("ni,ni->n", dphi, e1)
    return (v_air - omega * cross(_EZ, strips.position + u) - du
            - pitch_rate[:, None] * cross(e1, p0))


def strip_loads(strips: Strips, rho: float, omega: float, v_air: np.ndarray,
                z: np.ndarray | None = None) -> np.ndarray:
    """(n, 6) aerodynamic loads (force N, moment N m) of every strip on its node (A1-A4).

    Args:
        strips: the strips. rho: air density, kg/m^3. omega: rotor speed, rad/s.
        v_air: (n, 3) air velocity at the nodes, hub frame, m/s.
        z: (n, 12) node states (u, phi, du, dphi) in the hub frame; default zero.
    """
    F, c, e, q, pitch_rate, k = _strip_forces(strips, rho, omega, v_air, z)
    M = (cross(strips.ac[:, None] * c, F)
         + (k * strips.chord * (strips.cm0 * q * q + PITCH_DAMPING * strips.d34 * q * pitch_rate)
            )[:, None] * e)
    return strips.dr[:, None] * np.concatenate([F, M], axis=1)


def _strip_forces(strips: Strips, rho: float, omega: float, v_air: np.ndarray,
                  z: np.ndarray | None) -> tuple[np.ndarray, ...]:
    """The forces of `strip_loads` per strip length, (n, 3), and what its moments take: the
    turned chord and span axes c, e, the dynamic speed q, the pitch rate and rho c / 2. With
    ``z`` None (the strips in their state, at rest) the zero motion is not added: the same
    numbers (up to the sign of a zero) at less cost, as the BEM bisection evaluates them."""
    c0, n0, e1 = strips.axes
    if z is None:
        c, nn, e = c0, n0, e1
        W = v_air if omega == 0.0 else v_air - omega * cross(_EZ, strips.position)
        pitch_rate = np.zeros(strips.dr.size)
    else:
        phi = z[:, 3:6]
        c = c0 + cross(phi, c0)
        nn = n0 + cross(phi, n0)
        e = e1 + cross(phi, e1)
        W = relative_air(strips, omega, v_air, z)
        pitch_rate = np.einsum("ni,ni->n", z[:, 9:], e1)
    Wc = np.einsum("ni,ni->n", W, c)
    Wn = np.einsum("ni,ni->n", W, nn)
    q = np.hypot(Wc, Wn)
    alpha = np.arctan2(Wn, -Wc)
    CL = strips.lift_slope * (alpha - strips.alpha0)
    CD = strips.cd0 + strips.cd1 * alpha + strips.cd2 * alpha**2
    k = 0.5 * rho * strips.chord
    F = (k * q)[:, None] * (CL[:, None] * (Wn[:, None] * c - Wc[:, None] * nn)
                            + CD[:, None] * (Wc[:, None] * c + Wn[:, None] * nn))
    return F, c, e, q, pitch_rate, k


def strip_jacobian(strips: Strips, rho: float, omega: float, v_air: np.ndarray) -> np.ndarray:
    """(n, 6, 12) derivative of `strip_loads` with respect to (u, phi, du, dphi) at z = 0
    (A5), hub frame; N/m, N, N s/m, N s (force rows), N, N m, N s, N m s (moment rows).

    Chain rule: dW (A1) -> dW_c, dW_n (with the turning axes dc = -[c0 x] dphi) -> dq, dalpha
    -> dF (A3) -> dM (A4). At q = 0 (no air speed) the loads are quadratic in the velocity and
    the Jacobian is zero.
    """
    n = strips.dr.size
    c0, n0, e1 = strips.axes
    d34 = strips.d34
    W = relative_air(strips, omega, v_air, np.zeros((n, 12)))
    I3 = np.broadcast_to(np.eye(3), (n, 3, 3))
    Sz = skew(_EZ)
    e1 = strips.axes[2]
    # dW / d(u, phi, du, dphi), (n, 3, 12)
    dW = np.zeros((n, 3, 12))
    dW[:, :, 0:3] = -omega * Sz
    dW[:, :, 6:9] = -I3
    dW[:, :, 9:12] = -d34[:, None, None] * cross(e1, c0)[:, :, None] * e1[:, None, :]
    # the turning axes, (n, 3, 12): only phi moves them
    dc = np.zeros((n, 3, 12))
    dn = np.zeros((n, 3, 12))
    de = np.zeros((n, 3, 12))
    dc[:, :, 3:6] = -skew(c0)
    dn[:, :, 3:6] = -skew(n0)
    de[:, :, 3:6] = -skew(e1)
    Wc = np.einsum("ni,ni->n", W, c0)
    Wn = np.einsum("ni,ni->n", W, n0)
    dWc = np.einsum("ni,nij->nj", c0, dW) + np.einsum("ni,nij->nj", W, dc)
    dWn = np.einsum("ni,nij->nj", n0, dW) + np.einsum("ni,nij->nj", W, dn)
    q2 = Wc * Wc + Wn * Wn
    q = np.sqrt(q2)
    moving = q > 0.0
    qs = np.where(moving, q, 1.0)
    dq = (Wc[:, None] * dWc + Wn[:, None] * dWn) / qs[:, None]
    dalpha = (-Wc[:, None] * dWn + Wn[:, None] * dWc) / np.where(moving, q2, 1.0)[:, None]
    alpha = np.arctan2(Wn, -Wc)
    a = strips.lift_slope
    CL = a * (alpha - strips.alpha0)
    CD = strips.cd0 + strips.cd1 * alpha + strips.cd2 * alpha**2
    dCL = a[:, None] * dalpha
    dCD = (strips.cd1 + 2.0 * strips.cd2 * alpha)[:, None] * dalpha
    k = 0.5 * rho * strips.chord
    lift = Wn[:, None] * c0 - Wc[:, None] * n0      # (n, 3): q times the lift direction
    drag = Wc[:, None] * c0 + Wn[:, None] * n0      # q times the drag direction
    dlift = (c0[:, :, None] * dWn[:, None, :] + Wn[:, None, None] * dc
             - n0[:, :, None] * dWc[:, None, :] - Wc[:, None, None] * dn)
    ddrag = (c0[:, :, None] * dWc[:, None, :] + Wc[:, None, None] * dc
             + n0[:, :, None] * dWn[:, None, :] + Wn[:, None, None] * dn)
    bracket = CL[:, None] * lift + CD[:, None] * drag
    F0 = (k * q)[:, None] * bracket
    dF = (k[:, None, None] * (dq[:, None, :] * bracket[:, :, None]
                              + q[:, None, None] * (lift[:, :, None] * dCL[:, None, :]
                                                    + CL[:, None, None] * dlift
                                                    + drag[:, :, None] * dCD[:, None, :]
                                                    + CD[:, None, None] * ddrag)))
    ac = strips.ac
    # d(ac c x F) = ac (dc x F0 + c0 x dF) = ac (-[F0 x] dc + [c0 x] dF)
    dM = ac[:, None, None] * (-skew(F0) @ dc + skew(c0) @ dF)
    kc = k * strips.chord * strips.cm0
    dM += kc[:, None, None] * (2.0 * q[:, None, None] * e1[:, :, None] * dq[:, None, :]
                               + q2[:, None, None] * de)
    # the non-circulatory pitch damping (A4): zero at no pitch rate, so only its rate term
    dM[:, :, 9:12] += ((k * strips.chord * PITCH_DAMPING * d34 * q)[:, None, None]
                       * e1[:, :, None] * e1[:, None, :])
    J = np.concatenate([dF, dM], axis=1) * strips.dr[:, None, None]
    J[~moving] = 0.0
    return J


# ----------------------------------------------------------------------------------------------
# the air: hover inflow, wind


@dataclass(frozen=True)
class AeroState:
    """The air the blade is linearised in, at one rotor speed.

    Attributes:
        kind: ``"hover"`` or ``"wind"``.
        omega_rad_s: rotor speed, rad/s.
        inflow_ratio: hover: the uniform inflow ratio lambda (toward -z through the disc, per
            tip speed Omega R); wind: V / (Omega R) (None at rest).
        thrust_n: thrust of one blade along +z, N (the strips' steady loads summed).
        ct: thrust coefficient of the rotor: hover N_b T / (rho pi R^2 (Omega R)^2), wind
            N_b T / (rho pi R^2 V^2 / 2); None without ``rotor.blades`` or at no speed.
        lock_number: rho (a c)_eq R^4 / I_b of a blade with a free flap rotation at its root or
            hub (docs/theory.md), else None.
        iterations: iterations of the momentum inflow or bisections of the BEM inflow angle
            (0 when it is given, or in wind without induction).
        power_w: aerodynamic power the air gives the rotor, W (`rotor_power`), None without
            ``rotor.blades``.
    """

    kind: str
    omega_rad_s: float
    inflow_ratio: float | None
    thrust_n: float
    ct: float | None
    lock_number: float | None
    iterations: int = 0
    power_w: float | None = None


def _thrust(strips: Strips, rho: float, omega: float, v_air: np.ndarray) -> float:
    return float(np.sum(strip_loads(strips, rho, omega, v_air)[:, 2]))


def hover_air(strips: Strips, omega: float, tip_radius: float, lam: float) -> np.ndarray:
    """(n, 3) the hover air velocity -lambda Omega R e_z at every strip, m/s."""
    v = np.zeros((strips.dr.size, 3))
    v[:, 2] = -lam * omega * tip_radius
    return v


def hover_inflow(strips: Strips, aero: AeroSpec, omega: float, tip_radius: float
                 ) -> tuple[float, float, int]:
    """Uniform momentum inflow of hover from the thrust the strips make (A7):
    lambda = sign(CT) sqrt(|CT| / 2), CT = N_b T(lambda) / (rho pi R^2 (Omega R)^2), solved by
    Brent's method on a bracket that holds the root (T falls as lambda rises).

    Returns:
        (lambda, thrust of one blade N, iterations).
    """
    if aero.inflow_ratio is not None:
        lam = aero.inflow_ratio
        return lam, _thrust(strips, aero.density, omega,
                            hover_air(strips, omega, tip_radius, lam)), 0
    if omega == 0.0:
        return 0.0, 0.0, 0
    if aero.blades is None:
        raise ModelError("hover with momentum inflow needs the number of blades: set "
                         "rotor.blades, or give aero.operation.inflow as a number")
    scale = aero.blades / (aero.density * np.pi * tip_radius**2 * (omega * tip_radius) ** 2)

    def ct(lam: float) -> float:
        return scale * _thrust(strips, aero.density, omega,
                               hover_air(strips, omega, tip_radius, lam))

    def g(lam: float) -> float:
        c = ct(lam)
        return lam - np.sign(c) * np.sqrt(abs(c) / 2.0)

    ct0 = ct(0.0)
    if ct0 == 0.0:
        return 0.0, 0.0, 1
    end = np.sign(ct0) * max(np.sqrt(abs(ct0) / 2.0), 1e-12)
    for _ in range(60):  # widen until the sign changes (T falls as lambda rises)
        if np.sign(g(end)) != np.sign(g(0.0)):
            break
        end *= 2.0
    else:
        raise ModelError("the momentum inflow of hover was not found (the thrust does not fall "
                         "as the inflow rises); give aero.operation.inflow as a number")
    from scipy.optimize import brentq  # (not at import: the modes of a blade in vacuum)

    lo, hi = sorted((0.0, float(end)))
    lam, info = brentq(g, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, full_output=True)
    return float(lam), _thrust(strips, aero.density, omega,
                               hover_air(strips, omega, tip_radius, lam)), info.iterations


@dataclass(frozen=True)
class Induction:
    """The blade-element-momentum solution of a wind operation, per strip (B1-B5).

    Attributes:
        axial: (n,) axial induction factor a: the air crosses the annulus at V (1 - a).
        tangential: (n,) tangential induction factor a': the wake swirls at a' Omega r
            against the blade's motion, so the section meets the air at Omega r (1 + a').
        inflow_angle: (n,) phi, the angle of the relative wind to the rotor plane, rad.
        loss: (n,) Prandtl's tip and hub loss factor F (B2).
        iterations: bisections of the inflow angle (the largest over the strips).
    """

    axial: np.ndarray
    tangential: np.ndarray
    inflow_angle: np.ndarray
    loss: np.ndarray
    iterations: int


def _annuli(strips: Strips, tip_radius: float, hub_radius: float
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(in-plane radius r, radius of the loss factor, unit vector of the blade's motion e_t,
    annulus width dR), every strip: r of the node; dR = dr |e1 in the rotor plane| (the strip's
    length projected on the disc, dr cos(precone)); the loss factor at the node, moved inward
    (outward) by dR / 2 where the strip would reach past the tip (the hub): at the tip and
    hub nodes F itself is 0 and the annulus's momentum is that of the strip's centre."""
    p = strips.position
    r = np.hypot(p[:, 0], p[:, 1])
    e_r = np.zeros_like(p)
    e_r[:, :2] = p[:, :2] / np.where(r > 0.0, r, 1.0)[:, None]
    e_t = cross(_EZ, e_r)
    e1 = strips.axes[2]
    width = strips.dr * np.hypot(e1[:, 0], e1[:, 1])
    r_loss = np.minimum(np.maximum(r, hub_radius + 0.5 * width), tip_radius - 0.5 * width)
    return r, r_loss, e_t, width


def prandtl_loss(blades: int, r: np.ndarray, phi: np.ndarray, tip_radius: float,
                 hub_radius: float) -> np.ndarray:
    """Prandtl's tip and hub loss factor F = F_tip F_hub (B2), no unit:
    F_tip = (2/pi) acos(exp(-B (R - r) / (2 r |sin phi|))),
    F_hub = (2/pi) acos(exp(-B (r - R_hub) / (2 R_hub |sin phi|))) (1 without a hub)."""
    s = np.maximum(np.abs(np.sin(phi)), 1e-300)
    f = 2.0 / np.pi * np.arccos(np.exp(-0.5 * blades * (tip_radius - r) / (r * s)))
    if hub_radius > 0.0:
        f = f * 2.0 / np.pi * np.arccos(np.exp(-0.5 * blades * (r - hub_radius)
                                               / (hub_radius * s)))
    return f


def _force_coefficients(strips: Strips, phi: np.ndarray, e_t: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray]:
    """(Cn, Ct) of every strip at inflow angle phi (B1): its force per (rho/2) c W^2 dr along
    the rotor axis +z (thrust) and along the blade's motion e_t (driving), from `strip_loads`
    with a unit relative wind W = -cos(phi) e_t + sin(phi) e_z (the loads are quadratic in W),
    so the strips' own axes, twist, pitch and polars set them."""
    w = -np.cos(phi)[:, None] * e_t + np.sin(phi)[:, None] * _EZ
    f = (strips.dr[:, None] * _strip_forces(strips, 2.0, 0.0, w, None)[0]
         / (strips.chord * strips.dr)[:, None])
    return f[:, 2], np.einsum("ni,ni->n", f, e_t)


def _bem_residual(strips: Strips, phi: np.ndarray, blades: int, speed_ratio: np.ndarray,
                  r: np.ndarray, r_loss: np.ndarray, e_t: np.ndarray, width: np.ndarray,
                  tip_radius: float, hub_radius: float
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(residual, a, a', F) at inflow angles phi (B3, B4; Ning 2014's one-equation form)."""
    cn, ct = _force_coefficients(strips, phi, e_t)
    F = prandtl_loss(blades, r_loss, phi, tip_radius, hub_radius)
    sigma = blades * strips.chord * strips.dr / (2.0 * np.pi * r * width)  # local solidity
    sp, cp = np.sin(phi), np.cos(phi)
    k = sigma * cn / (4.0 * F * sp * sp)
    kp = sigma * ct / (4.0 * F * sp * cp)
    # momentum (k <= 2/3, a <= 0.4), Buhl's curve above (B3); propeller brake for phi < 0
    g1 = 2.0 * F * k - (10.0 / 9.0 - F)
    g2 = np.maximum(2.0 * F * k - F * (4.0 / 3.0 - F), 0.0)
    g3 = 2.0 * F * k - (25.0 / 9.0 - 2.0 * F)
    buhl = np.where(np.abs(g3) < 1e-6, 1.0 - 0.5 / np.sqrt(np.maximum(g2, 1e-300)),
                    (g1 - np.sqrt(g2)) / np.where(np.abs(g3) < 1e-6, 1.0, g3))
    a = np.where(phi > 0.0, np.where(k <= BUHL_SWITCH, k / (1.0 + k), buhl),
                 k / np.where(k == 1.0, np.inf, k - 1.0))
    ap = kp / (1.0 - kp)
    # sin(phi) / (1 - a) without its pole: sin(phi) (1 + k) on the momentum branch, sin(phi)
    # (1 - k) in the brake; cos(phi) (1 - k') written without k' (finite at phi = 90 deg)
    with np.errstate(divide="ignore", invalid="ignore"):
        axial = np.where(phi > 0.0, np.where(k <= BUHL_SWITCH, sp * (1.0 + k), sp / (1.0 - a)),
                         sp * (1.0 - k))
    res = axial - speed_ratio * (cp - sigma * ct / (4.0 * F * sp))
    return res, a, ap, F


BEM_REGIONS: tuple[tuple[float, float], ...] = (
    (1e-9, np.pi / 2.0), (-np.pi / 4.0, -1e-9), (np.pi / 2.0, np.pi - 1e-9))
"""The brackets of the inflow angle searched in turn (rad): the windmill state, the propeller
brake, then past 90 deg (Ning 2014)."""


def bem_induction(strips: Strips, aero: AeroSpec, omega: float, tip_radius: float,
                  hub_radius: float) -> Induction:
    """Axial and tangential induction of every annulus from blade-element momentum with
    Prandtl's tip and hub loss (B1-B5).

    Every strip's inflow angle phi solves Ning's residual
    R(phi) = sin phi / (1 - a) - (V / (Omega r)) cos phi (1 - k') = 0 (B4), bisected on the
    first bracket of `BEM_REGIONS` whose ends differ in sign until it is narrower than
    `BEM_PHI_TOL`: convergence is guaranteed once a bracket holds a sign change. At rest or in
    still air (Omega = 0 or V = 0) the induction is zero.

    Raises:
        ModelError: a strip whose residual changes sign in none of the brackets (no BEM
            solution), naming its radius.
    """
    n = strips.dr.size
    zero = np.zeros(n)
    V = aero.wind_speed
    if omega <= 0.0 or V <= 0.0:
        return Induction(zero, zero.copy(), np.full(n, np.pi / 2.0 if V > 0.0 else 0.0),
                         np.ones(n), 0)
    if aero.blades is None:
        raise ModelError("wind with induction: bem needs the number of blades (the annulus "
                         "momentum): set rotor.blades, or use aero.operation.induction: none")
    r, r_loss, e_t, width = _annuli(strips, tip_radius, hub_radius)
    ratio = V / (omega * r)
    args = (aero.blades, ratio, r, r_loss, e_t, width, tip_radius, hub_radius)

    def residual(phi: np.ndarray) -> np.ndarray:
        return _bem_residual(strips, phi, *args)[0]

    lo, hi = np.full(n, np.nan), np.full(n, np.nan)
    for a0, b0 in BEM_REGIONS:
        todo = np.isnan(lo)
        if not todo.any():
            break
        ra, rb = residual(np.full(n, a0)), residual(np.full(n, b0))
        ok = todo & (np.sign(ra) != np.sign(rb)) & np.isfinite(ra) & np.isfinite(rb)
        lo[ok], hi[ok] = a0, b0
    if np.isnan(lo).any():
        i = int(np.flatnonzero(np.isnan(lo))[0])
        raise ModelError(
            f"blade-element momentum (aero.operation.induction: bem) found no inflow angle for "
            f"the strip at r = {r[i]:.4g} m at V = {V:g} m/s, {omega * 30.0 / np.pi:.4g} rpm: "
            "its residual changes sign in none of the windmill (0, 90 deg), propeller-brake "
            "(-45, 0 deg) and (90, 180 deg) brackets; check the wind speed, the rotor speed, "
            "the pitch and the section's lift and drag data (aero.sections), or use "
            "induction: none")
    f_lo = residual(lo)
    its = 0
    while np.max(hi - lo) > BEM_PHI_TOL:
        if its >= BEM_MAX_BISECTIONS:  # pragma: no cover - 41 halvings of pi/2 suffice
            raise ModelError("blade-element momentum did not converge")
        mid = 0.5 * (lo + hi)
        f_mid = residual(mid)
        left = np.sign(f_mid) == np.sign(f_lo)
        lo, f_lo = np.where(left, mid, lo), np.where(left, f_mid, f_lo)
        hi = np.where(left, hi, mid)
        its += 1
    phi = 0.5 * (lo + hi)
    _, a, ap, F = _bem_residual(strips, phi, *args)
    return Induction(a, ap, phi, F, its)


def wind_air(strips: Strips, aero: AeroSpec, omega: float, induction: Induction | None = None
             ) -> np.ndarray:
    """(n, 3) the air at every strip in wind, hub frame, m/s (B5): V (1 - a) e_z - a' Omega r
    e_t, the free stream V e_z without induction."""
    v = np.zeros((strips.dr.size, 3))
    v[:, 2] = aero.wind_speed
    if induction is None:
        return v
    p = strips.position
    r = np.hypot(p[:, 0], p[:, 1])
    e_t = _annuli(strips, np.inf, 0.0)[2]
    v[:, 2] *= 1.0 - induction.axial
    return v - (induction.tangential * omega * r)[:, None] * e_t


def air_velocity(strips: Strips, aero: AeroSpec, omega: float, tip_radius: float,
                 hub_radius: float = 0.0
                 ) -> tuple[np.ndarray, float | None, float, int]:
    """The air at every strip: (n, 3) velocity in the hub frame, the inflow ratio, the thrust
    of one blade and the iterations. The one place where an inflow model plugs in: hover
    (given or momentum, `hover_inflow`), wind without induction (the free stream V e_z) and
    wind with blade-element momentum (``induction: bem``, `bem_induction`, the induction
    frozen in the linearisation)."""
    if aero.kind == "hover":
        lam, thrust, its = hover_inflow(strips, aero, omega, tip_radius)
        return hover_air(strips, omega, tip_radius, lam), lam, thrust, its
    induction = (bem_induction(strips, aero, omega, tip_radius, hub_radius)
                 if aero.induction == "bem" else None)
    v = wind_air(strips, aero, omega, induction)
    ratio = aero.wind_speed / (omega * tip_radius) if omega > 0.0 else None
    return (v, ratio, _thrust(strips, aero.density, omega, v),
            0 if induction is None else induction.iterations)


def rotor_power(strips: Strips, rho: float, omega: float, v_air: np.ndarray,
                blades: int | None) -> float | None:
    """Aerodynamic power the air gives the rotor, W (all blades; + a wind turbine's, - the power
    a hovering rotor absorbs): N_b Omega sum (p x F + M) . e_z over the strips."""
    if blades is None:
        return None
    f = strip_loads(strips, rho, omega, v_air)
    torque = float(np.sum(cross(strips.position, f[:, :3])[:, 2] + f[:, 5]))
    return blades * omega * torque


STENCIL: tuple[tuple[float, float], ...] = ((2.0, -1.0 / 12.0), (1.0, 8.0 / 12.0),
                                           (-1.0, -8.0 / 12.0), (-2.0, 1.0 / 12.0))
"""The five-point central difference (offset in steps, weight): f'(x) = sum w f(x + k h) / h
exactly for a polynomial of degree <= 4 (the truncation h^4 f^(5) / 30 vanishes)."""

SECTION_STEP = 0.25
"""Step of the section data in `jacobian_derivative`: this fraction of the largest |value| of
the changed column (or of the chord where that column is 0). J is a polynomial of degree <= 3
in them, so the step is free of truncation and is taken large, to keep the round-off small."""

INFLOW_STEP = 1.0e-3
"""Relative step of the inflow ratio in `jacobian_derivative` (J is not polynomial in it: the
truncation h^4 f^(5) / 30 is then about 1e-12 relative, the round-off eps / h about 1e-13)."""


def _stencil(f: Callable[[float], np.ndarray], h: float) -> np.ndarray:
    return sum(wk * f(k * h) for k, wk in STENCIL) / h  # type: ignore[return-value]


def node_weights(span: np.ndarray, values: np.ndarray, start: float, end: float,
                 proportional: bool) -> np.ndarray:
    """(n,) change of a node's section value per unit of a parameter over the span range
    [start, end) (the tip included when end = 1): 1 inside, 0 outside, times the node's own
    value for a proportional change p -> (1 + eps) p (`bladecli.model.derivatives`)."""
    inside = (span >= start) & ((span < end) | ((end >= 1.0) & (span <= end)))
    w = inside.astype(float)
    return w * values if proportional else w


def jacobian_derivative(strips: Strips, aero: AeroSpec, omega: float, tip_radius: float,
                        name: str, weights: np.ndarray) -> np.ndarray:
    """(n, 6, 12) derivative of `strip_jacobian` for the change ``name`` -> ``name`` + p w_n
    of the strips' section data (``chord``, ``lift_slope``, ``ac``), at p = 0 (A9).

    At the state z = 0 the air W, q and alpha do not depend on chord, lift slope or ac (the
    pitch-rate term of A1 is zero there), and J is a polynomial in them: linear in the lift
    slope, of degree <= 2 in ac (the moment arm ac times the pitch-rate arm d34) and <= 3 in
    the chord (k ch d34 of the pitch damping); the five-point `STENCIL` is exact for it, so
    only round-off is left. With momentum inflow the inflow ratio lambda moves with the
    thrust T, which is linear in chord and lift slope (and independent of ac): from
    g = lambda - sign(CT) sqrt(|CT| / 2) = 0, CT = s T (A7),

        dlambda/dp = -g_CT s dT/dp / (1 + g_CT s dT/dlambda),   g_CT = -1 / (2 sqrt(2 |CT|))

    and dJ/dp gains (dJ/dlambda) dlambda/dp, both lambda derivatives by the stencil with the
    step `INFLOW_STEP` lambda.
    """
    rho = aero.density
    base = getattr(strips, name)
    scale = float(np.max(np.abs(base))) or float(np.max(strips.chord))
    h = SECTION_STEP * scale

    def changed(t: float) -> Strips:
        return dataclasses.replace(strips, **{name: base + t * weights})

    v_air, lam, thrust, _ = air_velocity(strips, aero, omega, tip_radius)
    dJ = _stencil(lambda t: strip_jacobian(changed(t), rho, omega, v_air), h)
    momentum = aero.kind == "hover" and aero.inflow_ratio is None and omega > 0.0
    if not momentum or lam is None or thrust == 0.0:
        return dJ
    s = aero.blades / (rho * np.pi * tip_radius**2 * (omega * tip_radius) ** 2)  # type: ignore[operator]
    g_ct = -1.0 / (2.0 * np.sqrt(2.0 * abs(s * thrust)))
    dT_dp = float(_stencil(lambda t: np.array(
        _thrust(changed(t), rho, omega, v_air)), h))
    hl = INFLOW_STEP * abs(lam)

    def air(t: float) -> np.ndarray:
        return hover_air(strips, omega, tip_radius, lam + t)

    dT_dl = float(_stencil(lambda t: np.array(_thrust(strips, rho, omega, air(t))), hl))
    dlam = -g_ct * s * dT_dp / (1.0 + g_ct * s * dT_dl)
    dJ_dl = _stencil(lambda t: strip_jacobian(strips, rho, omega, air(t)), hl)
    return dJ + dJ_dl * dlam


def flap_hinge(spec: BladeSpec) -> float | None:
    """Radius of the blade's flap hinge (a free root or hub rotation about y), m, or None."""
    for h in spec.hub:
        if h.dof == 4:
            return h.radius
    return spec.root_radius if not spec.root_fixed[4] else None


def lock_number(spec: BladeSpec, mesh: Mesh, bodies: BodyArrays, strips: Strips
                ) -> float | None:
    """Lock number rho (a c)_eq R^4 / I_b (A8) of a blade with a flap hinge, else None.

    I_b = sum m_n d_n^2 + 2 d_n s_x,n + J_yy,n over the node bodies, d_n = r_n - e from the
    hinge at radius e; (a c)_eq = 4 sum a_n c_n d_n^3 dr_n / (R - e)^4 (a c of a uniform
    blade, whatever e).
    """
    e = flap_hinge(spec)
    if e is None or spec.aero is None:
        return None
    d = mesh.radius - e
    inertia = float(np.sum(bodies.m * d * d + 2.0 * d * bodies.s[:, 0] + bodies.J[:, 1, 1]))
    if inertia <= 0.0:
        return None
    R = spec.radius
    ac_eq = 4.0 * float(np.sum(strips.lift_slope * strips.chord * d**3 * strips.dr)) / (
        (R - e) ** 4)
    return spec.aero.density * ac_eq * R**4 / inertia


# ----------------------------------------------------------------------------------------------
# the steady aerodynamic loads on the deflected blade (the loads hook of the steady state)


@dataclass(frozen=True)
class AeroLoads:
    """The strips' steady loads on the nodes of the geometrically exact blade (A9), a
    `bladecli.model.loads.NodeLoads`.

    At a state (node positions x, node frames R) every strip sits at its node's position with
    its section axes turned by the node's frame, and sees the air of A1 with no motion: its
    loads (A3, A4) are those of `strip_loads` on `Strips` at (x, R). In hover with
    ``inflow: momentum`` the uniform inflow is solved for the thrust of that state
    (`hover_inflow`, A7), so the inflow is iterated together with the steady state: a solved
    state balances the loads of its own inflow. The tangent (`tangent`) is the strips' Jacobian
    (A5) at the state with the inflow held (the inflow's change with the state is a non-local
    rank-one term, left out: Newton then converges linearly in principle; on the shipped hover
    deck it takes the same 13 iterations from rest as with that state's lambda given as a
    number, whose tangent is exact, and reaches the same state to 5e-13).

    Attributes:
        template: the strips of the straight blade (their section data and lengths; position
            and frame replaced at every state).
        aero: the air (``spec.aero``).
        tip_radius: R, m.
    """

    template: Strips
    aero: AeroSpec
    tip_radius: float
    hub_radius: float = 0.0
    _last: dict = field(default_factory=dict, init=False, compare=False, repr=False)
    """The last state's `air` (Newton asks for the loads and the tangent at the same state:
    the inflow, a BEM solve in wind, is solved once). Not an init field, so that a copy with
    other strips or air (`dataclasses.replace`, e.g. the perturbed chord of
    `bladecli.solvers.aero_steady`) starts with a cache of its own: shared, it returned the
    unperturbed blade's air for the perturbed one."""

    @classmethod
    def of(cls, spec: BladeSpec, mesh: Mesh) -> AeroLoads:
        """The steady aerodynamic loads of a blade with aerodynamics (wind with ``induction:
        bem``: the induction re-solved at every state, as the hover momentum inflow, and held
        in the tangent)."""
        return cls(strips_of(spec, mesh), _aero(spec), spec.radius, spec.root_radius)

    def strips(self, x: np.ndarray, R: np.ndarray) -> Strips:
        """The strips at node positions x (n, 3) and node frames R (n, 3, 3), hub frame."""
        return replace(self.template, position=np.asarray(x, dtype=float),
                       frame=np.asarray(R, dtype=float))

    def air(self, x: np.ndarray, R: np.ndarray, omega2: float
            ) -> tuple[Strips, np.ndarray, float | None, float, int]:
        """The strips at a state and the air they see there (`air_velocity`): strips, (n, 3)
        air velocity, inflow ratio, thrust of one blade (N) and iterations of the inflow."""
        last = self._last
        if (last and last["omega2"] == omega2 and np.array_equal(last["x"], x)
                and np.array_equal(last["R"], R)):
            return last["air"]
        strips = self.strips(x, R)
        omega = float(np.sqrt(max(omega2, 0.0)))
        v, ratio, thrust, its = air_velocity(strips, self.aero, omega, self.tip_radius,
                                             self.hub_radius)
        result = (strips, v, ratio, thrust, its)
        last.update(x=np.array(x, dtype=float), R=np.array(R, dtype=float), omega2=omega2,
                    air=result)
        return result

    def loads(self, x: np.ndarray, R: np.ndarray, omega2: float) -> np.ndarray:
        """(B, n_nodes, 6) the strips' loads on the nodes at every state, hub frame (A9)."""
        if np.iscomplexobj(x) or np.iscomplexobj(R):
            raise ModelError("the steady aerodynamic loads take real states only")
        omega = float(np.sqrt(max(omega2, 0.0)))
        out = np.zeros((*x.shape[:2], NDOF))
        for b in range(x.shape[0]):
            strips, v, *_ = self.air(x[b], R[b], omega2)
            out[b] = strip_loads(strips, self.aero.density, omega, v)
        return out

    def tangent(self, x: np.ndarray, R: np.ndarray, T: np.ndarray, omega2: float
                ) -> np.ndarray:
        """(n_nodes, 6, 6) d(loads)/d(x, theta) at one state with the inflow held (A9):
        the strips' Jacobian A5 in u, and in phi = T dtheta."""
        strips, v, *_ = self.air(x, R, omega2)
        J = strip_jacobian(strips, self.aero.density, float(np.sqrt(max(omega2, 0.0))), v)
        out = np.empty((x.shape[0], NDOF, NDOF))
        out[:, :, :3] = J[:, :, :3]
        out[:, :, 3:] = J[:, :, 3:6] @ T
        return out

    def frozen(self, x: np.ndarray, R: np.ndarray, omega2: float) -> UserLoads:
        """The loads at one state as dead hub-frame loads (no tangent): the steady state's
        loads in the linear model, whose aerodynamic stiffness is Ka (`AeroOperator`)."""
        hub = self.loads(x[None], R[None], omega2)[0]
        return UserLoads(hub, np.zeros_like(hub))


class SteadyBlade(Protocol):
    """What `steady_aero` reads of a `bladecli.model.nonlinear.NonlinearBlade`."""

    spec: BladeSpec
    mesh: Mesh
    free: np.ndarray

    def configuration(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...

    def root_body_map(self, q: np.ndarray) -> np.ndarray: ...


# ----------------------------------------------------------------------------------------------
# the matrices


@dataclass(frozen=True)
class AeroOperator:
    """The aerodynamic matrices of a blade on the free DOFs of its model, at any speed.

    Attributes:
        spec: the blade (its ``aero``).
        model: the model whose coordinates the matrices are in.
        strips: the strips about the model's state.
        mesh, dofs: where the node blocks are assembled (`block_matrix`) before the
            congruence to the model's coordinates (`BladeModel.congruence`).
        root_map: (6, 6) map from the root's coordinates to its body's DOFs (identity on the
            straight blade; `NonlinearBlade.root_body_map` about a steady state).
        steady_speed: the speed of the steady state the model is about (rad/s), or None (the
            straight blade, valid at every speed).
    """

    spec: BladeSpec
    model: BladeModel
    strips: Strips
    mesh: Mesh
    dofs: np.ndarray
    root_map: np.ndarray
    steady_speed: float | None = None
    _cache: dict[float, tuple[sp.csr_matrix, sp.csr_matrix, AeroState]] = field(
        default_factory=dict, compare=False, repr=False)

    def at(self, omega_rad_s: float) -> tuple[sp.csr_matrix, sp.csr_matrix, AeroState]:
        """(Ca, Ka, state) at a rotor speed: (n, n) CSR on the model's free DOFs (N s/m ...,
        N/m ...) and the air they are linearised in (the inflow recomputed at the speed)."""
        w = float(omega_rad_s)
        hit = self._cache.get(w)
        if hit is not None:
            return hit
        aero = _aero(self.spec)
        R = self.spec.radius
        v_air, ratio, thrust, its = air_velocity(self.strips, aero, w, R,
                                                 self.spec.root_radius)
        Ca, Ka = self._matrices(strip_jacobian(self.strips, aero.density, w, v_air))
        blades = aero.blades
        ct = None
        if blades is not None and w > 0.0:
            area = np.pi * R * R
            ct = (blades * thrust / (aero.density * area * (w * R) ** 2) if aero.kind == "hover"
                  else (blades * thrust / (0.5 * aero.density * area * aero.wind_speed**2)
                        if aero.wind_speed > 0.0 else None))
        state = AeroState(aero.kind, w, ratio, thrust, ct,
                          lock_number(self.spec, self.mesh, self.model.body_arrays,
                                      self.strips) if self.model.body_arrays is not None
                          else None, its,
                          rotor_power(self.strips, aero.density, w, v_air, blades))
        out = (Ca.tocsr(), Ka.tocsr(), state)
        if len(self._cache) > 4:
            self._cache.clear()
        self._cache[w] = out
        return out

    def _matrices(self, J: np.ndarray) -> tuple[sp.spmatrix, sp.spmatrix]:
        """(Ca, Ka) on the model's free DOFs from the strips' (n, 6, 12) Jacobian (A6)."""
        # hub frame -> the DOFs' axes (node frames), as the gyroscopic blocks
        T = np.zeros((J.shape[0], NDOF, NDOF))
        T[:, :3, :3] = self.strips.frame
        T[:, 3:, 3:] = self.strips.frame
        T[0] = T[0] @ self.root_map
        Tt = np.swapaxes(T, 1, 2)
        ka = -(Tt @ J[:, :, :6] @ T)
        ca = -(Tt @ J[:, :, 6:] @ T)
        return (self.model.congruence(block_matrix(self.mesh, self.dofs, node_blocks=ca)),
                self.model.congruence(block_matrix(self.mesh, self.dofs, node_blocks=ka)))

    def derivative(self, omega_rad_s: float, name: str, weights: np.ndarray
                   ) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """(dCa/dp, dKa/dp) at a rotor speed for the change ``name`` -> ``name`` + p w_n of
        the section data of every strip n (``chord``, ``lift_slope`` or ``ac``), with the
        change of the momentum inflow it makes (A9, `jacobian_derivative`)."""
        aero = _aero(self.spec)
        w = float(omega_rad_s)
        dJ = jacobian_derivative(self.strips, aero, w, self.spec.radius, name, weights)
        dCa, dKa = self._matrices(dJ)
        return dCa.tocsr(), dKa.tocsr()


def straight_aero(model: BladeModel) -> AeroOperator:
    """The aerodynamic operator of the straight linear blade (hub-frame DOFs)."""
    spec = model.spec
    _aero(spec)
    return AeroOperator(spec, model, strips_of(spec, model.mesh), model.mesh, model.carrier,
                        np.eye(NDOF))


def steady_aero(blade: SteadyBlade, q: np.ndarray, model: BladeModel, omega_rad_s: float
                ) -> AeroOperator:
    """The aerodynamic operator about a steady state: the strips at the deflected node
    positions and frames (hub frame), the blocks in the node frames and the root's own
    coordinates (`NonlinearBlade.root_body_map`), then in the modal model's coordinates (as
    `bladecli.model.gyroscopic.steady_gyroscopic_matrix`)."""
    x, _, R = blade.configuration(np.asarray(q, dtype=float)[None])
    spec = blade.spec
    return AeroOperator(spec, model, strips_of(spec, blade.mesh, x[0].real, R[0].real),
                        blade.mesh, blade.free, blade.root_body_map(q), float(omega_rad_s))


def aero_of(spec: BladeSpec, model: BladeModel, blade: SteadyBlade | None = None,
            q: np.ndarray | None = None, omega_rad_s: float = 0.0) -> AeroOperator | None:
    """The blade's aerodynamic operator (None in vacuum): of the straight model, or about the
    steady state ``q`` of ``blade`` at ``omega_rad_s``."""
    if spec.aero is None:
        return None
    if blade is None or q is None:
        return straight_aero(model)
    return steady_aero(blade, q, model, omega_rad_s)
