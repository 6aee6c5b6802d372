"""Reduced solves of an affine family of blades, batched across members, every member checked.

A sweep or Monte Carlo study of section properties varies a few factors p of whole table
columns (EIy, m, GJ, ...). Every matrix is linear in the section values (paper eq. 38-44,
`bladecli.model.derivatives`), so on one mesh and at one rotor speed the family is affine:

    K(p) = K_0 + sum_i p_i K_i,     M(p) = M_0 + sum_i p_i M_i      (p = 0: the nominal member)

with K = K0 + Omega^2 K2 of paper eq. 34. Given an orthonormal Ritz basis Q (n, k) (the modes
of a few members solved fully, `ritz_basis`), every member is the small dense pencil

    Kr(p) s = lambda Mr(p) s,    Kr(p) = sum_j c_j Q^T K_j Q,  c = (1, p_1, ..., p_P)

solved for all members at once (``numpy.linalg.eig`` on stacked (B, k, k) arrays).

**The check.** For a simple eigenvalue with right and left eigenvectors x, y of the full
pencil, the first-order change of lambda under the residual r = (K(p) - lambda M(p)) x is
y^T r / (y^T M(p) x). The stiff axial and shear rows make the plain residual meaningless (a
round-off of the massless DOFs times their stiffness, ~1e6 too large, docs/performance.md), so
it is taken through the nominal shifted matrix P = K_0 - sigma M_0 (sigma below the modes):
y^T r = (P^T y)^T (P^{-1} r), whence

    |lambda_true - lambda| <= ||P^T y|| ||P^{-1} r|| / |y^T M(p) x|       (first order)

with the left Ritz vector Q y_r of the small pencil for y (scaled so y_r^T Mr(p) s = 1). Both
norms are evaluated offline-decomposed, with no product of size n per member:

    P^{-1} r = Q s + sum_i p_i D_i s - (lambda - sigma) sum_j c_j E_j s,
    D_i = P^{-1} (K_i - sigma M_i) Q,   E_j = P^{-1} M_j Q,

(since P^{-1}(K(p) - sigma M(p)) = I + sum_i p_i P^{-1}(K_i - sigma M_i)): with the thin QR
[Q, D_1.., E_0..] = U R, ||P^{-1} r|| = ||R w|| for the stacked coefficient vector w; and
||P^T Q y_r|| = ||R_T y_r|| from the QR of P^T Q. Neither loses precision to cancellation (a
Gram matrix would square it). The bound maps to the frequency through f ~ sqrt(lambda):
|df| / f <= |dlambda| / (2 lambda) to first order. As for the reduced fan plot
(`bladecli.solvers.reduced`), the bound is first order, not rigorous: the left Ritz vector
stands in for the left eigenvector. A member leaves the basis (a large property change, a mode
crossing in) with large residuals and fails the check; what no residual can see is a mode
with no component in the basis at all, and the guard modes carried above the requested ones
make that a mode that moved past all of them.

No I/O: the case layer (`bladecli.cases.sweep_reduced`) builds the family from decks.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from bladecli.solvers.reduced import frequency_bound

IMAG_RTOL = 1.0e-8
"""A reduced eigenvalue with |Im lambda| above this fraction of |lambda| makes the member fail
(the full solve's modes are real)."""

BASIS_RTOL = 1.0e-10
"""Directions of the stacked member modes with a singular value below this fraction of the
largest are dropped from the Ritz basis (they repeat others to round-off)."""

AFFINE_RTOL = 1.0e-11
"""A member assembled from its deck may differ from the affine model by at most this fraction
of the matrix's largest entry (round-off of the assembly's sums), or the family is not
affine."""


def combine(c: np.ndarray, parts: np.ndarray) -> np.ndarray:
    """sum_j c[b, j] parts[j] for every member b: (B, J) and (J, k, k) -> (B, k, k)."""
    J, k, _ = parts.shape
    return (c @ parts.reshape(J, k * k)).reshape(c.shape[0], k, k)


def left_apply(A: np.ndarray, X: np.ndarray) -> np.ndarray:
    """A @ X[b] for every b, (m, k) and (B, k, r) -> (B, m, r), as one matrix product."""
    B, k, r = X.shape
    Y = A @ np.transpose(X, (1, 0, 2)).reshape(k, B * r)
    return np.transpose(Y.reshape(A.shape[0], B, r), (1, 0, 2))


@dataclass(frozen=True)
class AffineFamily:
    """K(p) = sum_j c_j K[j], M(p) = sum_j c_j M[j] with c = (1, p), on the free DOFs.

    Attributes:
        K: (P + 1) CSR matrices: K_0 (the nominal member's K at the rotor speed), K_1.. (per
            unit of p_i).
        M: (P + 1) CSR matrices, likewise.
        sigma: the shift of P = K_0 - sigma M_0, (rad/s)^2, below the nominal member's modes.
        solve: x -> P^{-1} x for (n,) or (n, m) arrays (the factorised nominal matrix).
    """

    K: tuple[sp.csr_matrix, ...]
    M: tuple[sp.csr_matrix, ...]
    sigma: float
    solve: object

    @property
    def parameters(self) -> int:
        return len(self.K) - 1

    def affine_error(self, p: Sequence[float], K: sp.spmatrix, M: sp.spmatrix) -> float:
        """Largest entry of K - K(p) and M - M(p), each row relative to the largest entry of
        that row of K_0 or M_0 (so the bending rows are not measured against the stiff axial
        ones): how far an assembled member is from the affine model."""
        c = np.concatenate([[1.0], np.asarray(p, dtype=float)])
        worst = 0.0
        for given, parts in ((K, self.K), (M, self.M)):
            model = parts[0] * c[0]
            for cj, Pj in zip(c[1:], parts[1:], strict=True):
                model = model + cj * Pj
            row = np.asarray(abs(parts[0]).max(axis=1).todense()).ravel()
            diff = sp.diags(1.0 / np.where(row > 0.0, row, 1.0)) @ abs(sp.csr_matrix(given) - model)
            worst = max(worst, float(diff.max()) if diff.nnz else 0.0)
        return worst


def ritz_basis(vectors: Sequence[np.ndarray]) -> np.ndarray:
    """Orthonormal basis (n, k) of the span of the given columns (each column scaled to unit
    norm first), directions below `BASIS_RTOL` dropped."""
    X = np.hstack([np.asarray(v, dtype=float) for v in vectors])
    X = X / np.maximum(np.linalg.norm(X, axis=0), 1e-300)
    U, s, _ = np.linalg.svd(X, full_matrices=False)
    return U[:, s > BASIS_RTOL * s[0]]


@dataclass(frozen=True)
class Batch:
    """The reduced answers of a batch of members.

    Attributes:
        omega2: (B, b) eigenvalues, ascending, (rad/s)^2 (real parts).
        s: (B, k, b) their right eigenvectors in the basis, unit 2-norm (so ||Q s|| = 1).
        bound: (B, b) first-order bound on the relative frequency error (inf where the
            eigenvalue is not real and positive).
        real: (B,) every one of the b eigenvalues real to `IMAG_RTOL` and positive.
        t: (B, k, b) the left eigenvectors of the small pencil (C, B), t^T C = nu t^T B,
            unit 2-norm (meaningful where ``real``).
    """

    omega2: np.ndarray
    s: np.ndarray
    bound: np.ndarray
    real: np.ndarray
    t: np.ndarray


class ReducedFamily:
    """The family projected on a Ritz basis, with the offline parts of the residual check.

    Args:
        family: the affine family.
        Q: (n, k) orthonormal Ritz basis (`ritz_basis`).
    """

    def __init__(self, family: AffineFamily, Q: np.ndarray) -> None:
        self.family = family
        self.Q = Q
        KQ = [Kj @ Q for Kj in family.K]
        MQ = [Mj @ Q for Mj in family.M]
        self.Kr = np.stack([Q.T @ x for x in KQ])  # (J, k, k)
        self.Mr = np.stack([Q.T @ x for x in MQ])
        sigma, solve = family.sigma, family.solve
        # the columns of P^{-1} r: Q, D_i (i >= 1), E_j (only the j with M_j != 0)
        self.mass_terms = [j for j, Mj in enumerate(family.M) if Mj.nnz and abs(Mj).max() > 0]
        D = [solve(KQ[i] - sigma * MQ[i]) for i in range(1, len(KQ))]
        E = [solve(MQ[j]) for j in self.mass_terms]
        self.R = np.linalg.qr(np.hstack([Q, *D, *E]), mode="r")
        # the preconditioned pencil in the basis: C(p) s = nu B(p) s, B = I + sum p_i Q^T D_i
        self.Br = np.stack([np.eye(Q.shape[1]), *(Q.T @ x for x in D)])  # (J, k, k)
        Cr = np.zeros((len(family.M), Q.shape[1], Q.shape[1]))
        for j, x in zip(self.mass_terms, E, strict=True):
            Cr[j] = Q.T @ x
        self.Cr = Cr

    def weight(self, W: np.ndarray) -> np.ndarray:
        """Q^T W for (n, m) W: vectors of the full model in the basis's coordinates."""
        return self.Q.T @ W

    def matrices(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """c (B, J), Kr(p) and Mr(p), (B, k, k), for parameters p (B, P)."""
        c = np.hstack([np.ones((p.shape[0], 1)), p])
        return c, combine(c, self.Kr), combine(c, self.Mr)

    def solve(self, p: np.ndarray, size: int) -> Batch:
        """The ``size`` lowest reduced eigen-pairs of every member and their bounds.

        Args:
            p: (B, P) parameters of the members.
            size: eigen-pairs per member (<= k).
        """
        p = np.asarray(p, dtype=float).reshape(-1, self.family.parameters)
        sigma = self.family.sigma
        c = np.hstack([np.ones((p.shape[0], 1)), p])
        Bp, Cp = combine(c, self.Br), combine(c, self.Cr)
        nu_all, Sall = np.linalg.eig(np.linalg.solve(Bp, Cp))
        order = np.argsort(-nu_all.real, axis=1, kind="stable")[:, :size]
        nu = np.take_along_axis(nu_all, order, axis=1)
        S = np.take_along_axis(Sall, order[:, None, :], axis=2)
        # left vectors of the pencil (C, B): t^T C = nu t^T B with t = Bp^-T z, z the rows of
        # Sall^-1 (z^T Bp^-1 Cp = nu z^T), so t = (Bp Sall)^-T e_m: one solve for the chosen
        # columns, no inverse of Sall. In real arithmetic: a complex pair's columns v, conj(v)
        # replaced by Re v, Im v is Sall times a matrix that is the identity on the real
        # columns, which leaves their rows of the inverse as they are
        Sr = np.where(nu_all.imag[:, None, :] < 0.0, Sall.imag, Sall.real)
        pick = np.zeros((p.shape[0], Sall.shape[1], size))
        np.put_along_axis(pick, order[:, None, :], 1.0, axis=1)
        T = np.linalg.solve(np.transpose(Bp @ Sr, (0, 2, 1)), pick)
        real = np.all((np.abs(nu.imag) <= IMAG_RTOL * np.abs(nu)) & (nu.real > 0.0), axis=1)
        nu, S = nu.real, S.real
        S = S / np.linalg.norm(S, axis=1)[:, None, :]
        T = T / np.linalg.norm(T, axis=1)[:, None, :]
        kappa = 1.0 / np.maximum(np.abs(np.sum(T * (Bp @ S), axis=1)), 1e-300)
        with np.errstate(divide="ignore"):
            lam = sigma + 1.0 / np.where(nu > 0.0, nu, np.inf)
        # g = P^{-1} r = [Q, D_i, E_j] w with the stacked coefficients w = [s, p_i s,
        # -(lam - sigma) c_j s], so R w = sum over blocks of R's block column times its
        # coefficient times s; R is upper triangular, block column b has no entries below row
        # (b + 1) k. In the layout (k, B size) every block is one matrix product.
        B, k, m = S.shape
        St = np.transpose(S, (1, 0, 2)).reshape(k, B * m)
        shifted = (lam - sigma).reshape(B * m)
        coefs = [None, *(np.repeat(p[:, i], m) for i in range(p.shape[1])),
                 *(-shifted * np.repeat(c[:, j], m) for j in self.mass_terms)]
        Rw = np.zeros((self.R.shape[0], B * m))
        for b, coef in enumerate(coefs):
            rows = min((b + 1) * k, self.R.shape[0])
            part = self.R[:rows, b * k:(b + 1) * k] @ St
            Rw[:rows] += part if coef is None else part * coef
        g = np.linalg.norm(Rw, axis=0).reshape(B, m)
        # C s - nu B s = -nu g: |dnu| <= kappa nu ||g|| (first order)
        bound = frequency_bound(np.where(nu > 0.0, nu, 1.0), kappa * np.abs(nu) * g, sigma)
        bound = np.where(real[:, None] & (nu > 0.0), bound, np.inf)
        return Batch(omega2=lam, s=S, bound=bound, real=real, t=T)

    def energy(self, masks: Sequence[np.ndarray]) -> np.ndarray:
        """(kinds, J, k, k) the matrices Q^T diag(mask) M_j Q of the kinetic-energy fractions
        (`bladecli.solvers.eigen.energy_fractions`) in the basis."""
        Q = self.Q
        return np.stack([np.stack([(mask[:, None] * Q).T @ (Mj @ Q) for Mj in self.family.M])
                         for mask in masks])
