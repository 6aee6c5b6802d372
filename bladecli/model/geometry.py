"""The reference axis of a coned, prebent or swept blade, its frames, and finite rotations.

Frames (all right-handed, SI):

* hub frame: x radial in the rotor plane, z along the angular velocity, y = z x x (toward the
  direction of rotation). The paper's global frame.
* coned root frame: the hub frame turned about -y by the precone b_p, so that its x axis, the
  pitch axis, rises out of the rotor plane toward +z: ``C = R_y(-b_p)``, C e_x = (cos b_p, 0,
  sin b_p).
* axis frame at a point of the reference axis: x the local tangent, y and z the coned root
  frame's y and z turned by the smallest rotation that takes the pitch axis onto the tangent.
  Section properties are given in it (twist is about its x), and it is the "blade axes" of the
  straight model: for a straight radial blade every axis frame is the hub frame.

The reference axis (the line of the node positions) is, in the coned root frame,

    X_c(s) = (r_c + s L, sweep(s), prebend(s)),   X = X_o + C X_c                         (G1)

with s the span fraction (measured along the straight pitch axis, not along the curve), L the
blade length ``radius - root_radius`` and the offsets linear between the rows of the table.
Where the precone starts (``precone_origin``, `PRECONE_ORIGINS`) sets the origin X_o of the
coned root frame and the distance r_c of the root along its pitch axis:

* ``apex`` (ElastoDyn, BModes): X_o = 0, r_c = root_radius. Both radii are measured along the
  coned pitch axis from the rotor apex, as BModes' ``radius`` and ``hub_rad`` and ElastoDyn's
  ``TipRad`` and ``HubRad``; the root lies at in-plane radius root_radius cos b_p.
* ``root`` (hingeless and articulated helicopter hubs, MBDyn hub arms): X_o = (root_radius, 0,
  0), r_c = 0. A hub arm of root_radius in the rotor plane, the precone starting at the blade
  root (the hinges), which lies at in-plane radius root_radius.

At zero precone (C = I) both give the same points, bit for bit. Section properties are per unit arc
length: the arc length per span length is ``|dX_c/ds| / L = sqrt(1 + sweep'^2 + prebend'^2)``
with the offsets' slopes per metre of pitch axis, constant between rows.

Finite rotations use the rotation vector (exponential map): ``R = exp([theta x])`` with the
Rodrigues coefficients written in theta . theta (never its norm), as power series near zero, so
that every function here is analytic and accepts complex arguments: the tangent stiffness is the
complex-step derivative of the residual (`bladecli.model.nonlinear`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from bladecli.errors import ModelError
from bladecli.model.spec import BladeSpec

KINK_RAD = 0.02
"""A change of slope of the reference axis larger than this (rad, about 1.1 deg) at a row of the
table is a kink, made an element boundary (a swept tip); smaller ones (a smooth prebend sampled
at many rows) are left inside elements, whose quadratic geometry follows them to second order."""

PRECONE_ORIGINS = ("apex", "root")
"""Where the precone starts (``BladeSpec.precone_origin``): at the rotor apex, the root
``root_radius`` along the coned pitch axis, or at the blade root, ``root_radius`` out along a hub
arm in the rotor plane (eq. G1)."""

_SERIES_A2 = 1e-2
"""Below this |theta . theta| the Rodrigues coefficients are evaluated by their power series."""


def cone_rotation(precone_deg: float) -> np.ndarray:
    """Rotation C from the coned root frame to the hub frame (eq. G1).

    Args:
        precone_deg: precone b_p, degrees (+ lifts the pitch axis toward +z).

    Returns:
        (3, 3) rotation matrix.
    """
    b = np.deg2rad(precone_deg)
    c, s = np.cos(b), np.sin(b)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


def skews(v: np.ndarray) -> np.ndarray:
    """``[v x]`` of many vectors, real or complex.

    Args:
        v: (..., 3).

    Returns:
        (..., 3, 3) skew-symmetric matrices.
    """
    out = np.zeros((*v.shape, 3), dtype=v.dtype)
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def _coefficients(a2: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """sin(a)/a, (1 - cos a)/a^2 and (a - sin a)/a^3 as functions of a2 = a^2 (complex safe).

    Power series (to a2^4, truncation below 1e-17 for |a2| < `_SERIES_A2`) near zero, where the
    closed forms lose digits (just above the switch they still lose some: up to 1e-14 relative
    on (1 - cos a)/a^2 and 1.3e-13 on (a - sin a)/a^3, on terms that multiply a^2, so R and T
    stay accurate to a few eps); each form is evaluated only where it is used.
    """
    shape = np.shape(a2)
    x = np.asarray(a2).reshape(-1)
    s0 = 1.0 - x / 6.0 * (1.0 - x / 20.0 * (1.0 - x / 42.0 * (1.0 - x / 72.0)))
    c1 = 0.5 * (1.0 - x / 12.0 * (1.0 - x / 30.0 * (1.0 - x / 56.0 * (1.0 - x / 90.0))))
    c2 = (1.0 - x / 20.0 * (1.0 - x / 42.0 * (1.0 - x / 72.0 * (1.0 - x / 110.0)))) / 6.0
    big = np.abs(x) >= _SERIES_A2
    if np.any(big):
        xb = x[big]
        a = np.sqrt(xb + 0j) if np.iscomplexobj(xb) else np.sqrt(xb)
        sa = np.sin(a)
        s0[big] = sa / a
        c1[big] = (1.0 - np.cos(a)) / xb
        c2[big] = (a - sa) / (xb * a)
    return s0.reshape(shape), c1.reshape(shape), c2.reshape(shape)


def rotation_matrix(theta: np.ndarray) -> np.ndarray:
    """``exp([theta x])`` (Rodrigues): the rotation by |theta| about theta.

    Args:
        theta: (..., 3) rotation vectors, rad (real or complex).

    Returns:
        (..., 3, 3) rotation matrices.
    """
    a2 = np.einsum("...i,...i->...", theta, theta)
    s0, c1, _ = _coefficients(a2)
    W = skews(theta)
    eye = np.eye(3)
    return eye + s0[..., None, None] * W + c1[..., None, None] * (W @ W)


def rotation_increment(theta: np.ndarray) -> np.ndarray:
    """``exp([theta x]) - I`` without its cancellation: sin(a)/a [theta x] + (1 - cos a)/a^2
    [theta x]^2, accurate to a few eps of itself (not of 1) for small rotations.

    Args:
        theta: (..., 3) rotation vectors, rad (real or complex).

    Returns:
        (..., 3, 3).
    """
    a2 = np.einsum("...i,...i->...", theta, theta)
    s0, c1, _ = _coefficients(a2)
    W = skews(theta)
    return s0[..., None, None] * W + c1[..., None, None] * (W @ W)


def tangent_operator(theta: np.ndarray) -> np.ndarray:
    """Left (spatial) tangent operator T(theta) of the exponential map.

    ``d exp([theta x]) = [(T(theta) d theta) x] exp([theta x])``: the spatial rotation increment
    of a change d theta of the rotation vector. The right (material) operator is T^T:
    ``exp(-[theta x]) d exp([theta x]) = [(T^T d theta) x]``.

    Args:
        theta: (..., 3) rotation vectors, rad.

    Returns:
        (..., 3, 3) T = I + (1 - cos a)/a^2 [theta x] + (a - sin a)/a^3 [theta x]^2.
    """
    a2 = np.einsum("...i,...i->...", theta, theta)
    _, c1, c2 = _coefficients(a2)
    W = skews(theta)
    return np.eye(3) + c1[..., None, None] * W + c2[..., None, None] * (W @ W)


def rotation_and_tangent(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`rotation_matrix` and `tangent_operator` of the same rotation vectors, sharing their
    coefficients and ``[theta x]^2`` (the two are needed together at every evaluation point).

    Returns:
        (..., 3, 3) R and (..., 3, 3) T.
    """
    a2 = np.einsum("...i,...i->...", theta, theta)
    s0, c1, c2 = _coefficients(a2)
    W = skews(theta)
    W2 = W @ W
    eye = np.eye(3)
    c1 = c1[..., None, None]
    return (eye + s0[..., None, None] * W + c1 * W2,
            eye + c1 * W + c2[..., None, None] * W2)


def rotation_vector(R: np.ndarray) -> np.ndarray:
    """The rotation vector of a rotation matrix (inverse of `rotation_matrix`, angles < pi).

    Args:
        R: (..., 3, 3) real rotation matrices.

    Returns:
        (..., 3) rotation vectors, rad.
    """
    c = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    a = np.arccos(c)
    w = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0],
                  R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    s = np.sin(a)
    scale = np.where(a < 1e-6, 0.5 + a * a / 12.0, a / (2.0 * np.where(s == 0.0, 1.0, s)))
    return scale[..., None] * w


def minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a onto unit vector b.

    Args:
        a, b: (..., 3) unit vectors (not opposite).

    Returns:
        (..., 3, 3) rotation matrices R with R a = b.
    """
    v = np.cross(a, b)
    c = np.einsum("...i,...i->...", a, b)
    V = skews(v)
    return np.eye(3) + V + (V @ V) / (1.0 + c)[..., None, None]


@dataclass(frozen=True)
class Axis:
    """The reference axis of a blade, in the coned root frame (eq. G1).

    Attributes:
        span: (k,) span fractions of the table rows.
        offsets: (k, 2) sweep (y) and prebend (z) at the rows, m.
        root_radius: r_c, distance of the root from the coned root frame's origin along the
            pitch axis, m: the spec's root_radius (``apex``) or 0 (``root``).
        length: blade length along the pitch axis, m.
        cone: (3, 3) coned root frame -> hub frame.
        origin: (3,) X_o, the coned root frame's origin in the hub frame, m: 0 (``apex``) or
            the hub arm (root_radius, 0, 0) (``root``).
    """

    span: np.ndarray
    offsets: np.ndarray
    root_radius: float
    length: float
    cone: np.ndarray
    origin: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))

    @classmethod
    def of(cls, spec: BladeSpec) -> Axis:
        """The reference axis of a blade spec (straight when it has no offsets).

        Raises:
            ModelError: an unknown ``precone_origin``.
        """
        t = spec.sections
        sweep = np.asarray(t.sweep, dtype=float)
        prebend = np.asarray(t.prebend, dtype=float)
        if spec.precone_origin not in PRECONE_ORIGINS:
            raise ModelError(
                f"blade {spec.name!r}: precone_origin must be one of "
                f"{', '.join(PRECONE_ORIGINS)}, got {spec.precone_origin!r}"
            )
        arm = spec.precone_origin == "root"
        r_c = 0.0 if arm else float(spec.root_radius)
        origin = np.array([float(spec.root_radius) if arm else 0.0, 0.0, 0.0])
        return cls(np.asarray(t.span, dtype=float), np.stack([sweep, prebend], axis=1),
                   r_c, float(spec.length), cone_rotation(spec.precone_deg), origin)

    def coned(self, s: np.ndarray) -> np.ndarray:
        """Points of the axis in the coned root frame (from its origin X_o), (k, 3) m, at span
        fractions s (k,)."""
        s = np.asarray(s, dtype=float)
        out = np.empty((s.size, 3))
        out[:, 0] = self.root_radius + s * self.length
        if self.span.size == 1:
            out[:, 1:] = self.offsets[0]
        else:
            out[:, 1] = np.interp(s, self.span, self.offsets[:, 0])
            out[:, 2] = np.interp(s, self.span, self.offsets[:, 1])
        return out

    def points(self, s: np.ndarray) -> np.ndarray:
        """Points of the axis in the hub frame, (k, 3) m (eq. G1)."""
        return self.coned(s) @ self.cone.T + self.origin

    def slopes(self) -> np.ndarray:
        """(k - 1, 2) slopes d(sweep, prebend)/d(pitch-axis length) of each piece between rows.

        A zero-length piece (a step of the table) has slope 0.
        """
        ds = np.diff(self.span) * self.length
        d = np.diff(self.offsets, axis=0)
        return np.where(ds[:, None] > 0, d / np.where(ds > 0, ds, 1.0)[:, None], 0.0)

    def stretch(self, s: np.ndarray, side: np.ndarray | None = None) -> np.ndarray:
        """Arc length per pitch-axis length, sqrt(1 + sweep'^2 + prebend'^2), at span s.

        Args:
            s: (k,) span fractions.
            side: (k,) at a row, -1 takes the piece inboard, +1 the piece outboard (default).

        Returns:
            (k,) factors >= 1.
        """
        s = np.asarray(s, dtype=float)
        if self.span.size == 1:
            return np.ones(s.size)
        sl = self.slopes()
        side = np.ones(s.size, dtype=int) if side is None else np.asarray(side)
        piece = np.where(side < 0, np.searchsorted(self.span, s, side="left") - 1,
                         np.searchsorted(self.span, s, side="right") - 1)
        piece = np.clip(piece, 0, sl.shape[0] - 1)
        return np.sqrt(1.0 + np.sum(sl[piece] ** 2, axis=1))

    def kinks(self) -> np.ndarray:
        """Span fractions of the rows where the axis's direction turns by more than `KINK_RAD`."""
        if self.span.size < 3:
            return np.zeros(0)
        sl = self.slopes()
        keep = np.diff(self.span) > 0
        spans = self.span[1:][keep]
        sl = sl[keep]
        t = np.column_stack([np.ones(sl.shape[0]), sl])
        t /= np.linalg.norm(t, axis=1)[:, None]
        turn = np.arccos(np.clip(np.sum(t[1:] * t[:-1], axis=1), -1.0, 1.0))
        return spans[:-1][turn > KINK_RAD]

    def frames(self, tangents: np.ndarray) -> np.ndarray:
        """Axis frames (hub components) of the given unit tangents (hub frame).

        The frame turns the coned root frame by the smallest rotation that takes the pitch axis
        onto the tangent.

        Args:
            tangents: (k, 3) unit tangents, hub frame.

        Returns:
            (k, 3, 3) rotation matrices: columns are the frame's x, y, z in the hub frame.
        """
        tc = tangents @ self.cone  # coned components (C^T t)
        e1 = np.broadcast_to(np.array([1.0, 0.0, 0.0]), tc.shape)
        return self.cone @ minimal_rotation(e1, tc)

    @property
    def straight_radial(self) -> bool:
        """True for an unconed blade on a straight radial axis (the paper's blade)."""
        return bool(np.all(self.offsets == 0.0)) and bool(np.allclose(self.cone, np.eye(3),
                                                                       rtol=0, atol=0))
