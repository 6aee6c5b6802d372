"""Round-off bound of every natural frequency from the assembled matrices (issue 22).

The eigenvalues are those of the matrices as assembled in double precision, K~ = K + dK and
M~ = M + dM, not of the exact model. Every stored entry carries its own rounding error,
|dK_ij| <= u_e |K_ij| (u_e: the unit round-off of an entry, a few eps/2 for the sums of
products that build it). To first order, for a mode x with x^T M x = 1 (the polished pair is the
exact eigenpair of the stored matrices to ~1e-12),

    d lambda = x^T dK x - lambda x^T dM x = sum_ij (dK_ij - lambda dM_ij) x_i x_j.

The worst case, u_e sum_ij |K_ij x_i x_j| (+ lambda M), is reached only if every rounding
error has the sign of its term; on a blade with stiff axial and shear terms, whose bending modes
cancel them (x^T K x << |x|^T |K| |x|), it overstates the measured round-off 30 to 100 times.
Rounding errors are modelled instead as independent, zero-mean and bounded (Higham and Mary,
"A new approach to probabilistic rounding error analysis", SIAM J. Sci. Comput. 41(5), 2019);
Hoeffding's inequality then bounds the sum with probability at least 1 - `FAILURE_PROBABILITY`:

    |d lambda| <= u_e sqrt(2 ln(2 / delta))
                  sqrt(sum_ij (K_ij x_i x_j)^2 + lambda^2 (M_ij x_i x_j)^2)

and |d f| / f = |d lambda| / (2 lambda). On the near-rigid hinged blade of issue 22 (EA = 1e14 N)
this bound is 3 to 6 times the measured error at 12 to 192 elements; on the gallery decks it
sits 2 to 10 times above the scatter of the lowest modes at 400 to 900 elements.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp

FAILURE_PROBABILITY = 1.0e-6
"""delta: the bound holds with at least 1 - delta probability under the rounding model."""

ENTRY_ROUNDOFF = float(np.finfo(float).eps)
"""u_e: bound of the relative rounding error of one stored matrix entry, eps = 2 u: an entry is
a sum of a few products (element matrices, rotations, the two elements of a shared node), each
rounded to u = eps / 2, whose errors add in quadrature under the same model."""

HOEFFDING = math.sqrt(2.0 * math.log(2.0 / FAILURE_PROBABILITY))
"""sqrt(2 ln(2 / delta)) = 5.4 for delta = 1e-6."""


def roundoff_bounds(K: sp.spmatrix, M: sp.spmatrix, X: np.ndarray, lam: np.ndarray
                    ) -> np.ndarray:
    """(modes,) bound of the relative round-off error of every frequency, |d f| / f.

    Args:
        K: (n, n) stiffness at the speed of the modes.
        M: (n, n) mass.
        X: (n, modes) the modes on the free DOFs (any scaling).
        lam: (modes,) their eigenvalues omega^2, 1/s^2.

    Returns:
        (modes,) the bound; 0 for a rigid mode (omega = 0: its relative error is that of a
        zero, reported as 0).
    """
    Kc, Mc = sp.coo_matrix(K), sp.coo_matrix(M)
    X = np.asarray(X, dtype=float)
    norm = np.einsum("i...,i...->...", X, M @ X)
    Xn = X / np.sqrt(np.where(norm > 0, norm, 1.0))
    tk = Kc.data[:, None] * Xn[Kc.row] * Xn[Kc.col]
    tm = Mc.data[:, None] * Xn[Mc.row] * Xn[Mc.col]
    lam = np.asarray(lam, dtype=float)
    spread = np.sqrt(np.sum(tk * tk, axis=0) + lam**2 * np.sum(tm * tm, axis=0))
    out = np.zeros(lam.size)
    pos = lam > 0
    out[pos] = ENTRY_ROUNDOFF * HOEFFDING * spread[pos] / (2.0 * lam[pos])
    return out
