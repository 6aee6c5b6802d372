"""Natural modes at one rotor speed (paper eq. 34): (K0 + Omega^2 K2) x = omega^2 M x.

K is not symmetric (finite-volume equilibrium), M is symmetric positive semi-definite (a DOF
without inertia, e.g. flap rotation with Jy = 0, has a zero row). Both cases are handled by one
spectral transformation, shift-invert about a shift sigma just below zero:

    A = (K - sigma M)^-1 M,   A x = nu x,   omega^2 = sigma + 1/nu.

DOFs without inertia map to nu = 0 (never selected), a zero-stiffness hinge at 0 RPM maps to a
finite nu = -1/sigma (a 0 Hz mode, returned as such), and the lowest modes are the best
separated eigenvalues of A, so a general (non-symmetric) eigen-solver finds them accurately even
when EA and GA are 1e6 times stiffer than the bending terms. Small models (up to
`DENSE_MAX_DOF` free DOFs) use dense LAPACK (``scipy.linalg.eig`` on the DOFs with inertia);
larger ones ARPACK (``scipy.sparse.linalg.eigs``) for the lowest modes only, on the same operator
with a banded LU of K - sigma M (the DOFs are numbered along the blade, so the matrix is banded;
its band layout is computed once per model and reused at every speed). Left eigenvectors, for
the eigenvalue sensitivities, come from the transposed operator on the same factorisation.

Post-processing: eigenvalues are sorted; clusters of (nearly) repeated eigenvalues are separated
inside their eigenspace so that each mode is one clean kind (flap/lag pairs of a beam with
EIy = EIz); each mode gets kinetic-energy fractions, a kind, a label, a mass normalisation and a
sign convention.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.linalg import lapack

from bladecli.errors import SelectionError, SolverError, UsageError
from bladecli.limits import (
    BYTES_PER_MODE_VALUE,
    DENSE_BYTES_PER_DOF2,
    MAX_DENSE_DOF,
    MAX_MODE_VALUES,
    memory,
    speed_problem,
)
from bladecli.model.assembly import NDOF, BladeModel, Pattern, bandwidths
from bladecli.model.spec import BladeSpec
from bladecli.results import KIND_LETTER, KINDS, EnergyFractions, Mode, ModesResult
from bladecli.units import per_rev, rad_s_to_hz, rad_s_to_rpm

DENSE_MAX_DOF = 120
"""Models with more free DOFs than this use the sparse solver under ``method="auto"``.

Measured (docs/performance.md): for the lowest 10 modes the dense solve, O(n^3), becomes slower
than ARPACK on the banded LU at about 90 free DOFs (7 to 8 elements); at 240 DOFs it is 5x
slower, at 600 DOFs 30x. Up to 120 DOFs the difference is under 1.5 ms, and the dense results
vary smoothly with the blade's properties, which the finite-difference checks of eigenvector
derivatives on 8-element blades (98 DOFs) resolve to 1e-16; so the switch is at 120."""

MAX_BANDWIDTH = 64
"""Patterns with kl + ku above this are factorised by SuperLU instead of banded LAPACK."""

ARPACK_TOL = 1.0e-12
"""Relative accuracy asked of ARPACK when the eigenpairs are not polished (fan-plot sweeps)."""

ARPACK_TOL_REFINED = 1.0e-9
"""Relative accuracy asked of ARPACK when every pair is then polished by Newton iteration."""

ARPACK_MAXITER = 300
"""Most ARPACK restarts of one solve. The shipped decks converge in one or two (34 operator
applications at 1000 elements); a blade whose lowest modes are not separated to working
precision (a 1e8 m blade, EA of 3 N next to EI of 1e4 N m^2) would take ARPACK's default of
10 n restarts, seconds per solve, and then fail or return noise: it fails here in well under a
second with a SolverError."""

CLUSTER_RTOL = 1.0e-6
"""Eigenvalues closer than this (relative) are treated as one repeated eigenvalue."""

NU_RTOL = 1.0e-10
"""Transformed eigenvalues below NU_RTOL * max|nu| are round-off of DOFs without inertia."""

ZERO_RTOL = 1.0e-5
"""|omega^2| below ZERO_RTOL * |sigma| is reported as an exact 0 (a rigid-body mode)."""

_KIND_DOFS: dict[str, tuple[int, ...]] = {
    "flap": (2, 4),
    "lag": (1, 5),
    "torsion": (3,),
    "axial": (0,),
}
_TIP_DOF: dict[str, int] = {"flap": 2, "lag": 1, "torsion": 3, "axial": 0}


@dataclass(frozen=True)
class EigenSolution:
    """Raw eigen-pairs on the free DOFs, ascending omega^2.

    Attributes:
        omega2: (k,) eigenvalues omega^2, (rad/s)^2.
        vectors: (n, k) right eigenvectors, real, x^T M x = 1.
        solver: "dense" or "sparse".
        max_imag: largest |Im omega^2| / |omega^2| discarded (a measure of non-conservativeness).
        left: (n, k) left eigenvectors y, y^T K = omega^2 y^T M, scaled so that y^T M x = 1
            (``solve(..., left=True)``), else None. A column of a repeated eigenvalue, or of a
            0 Hz mode, is left as the solver gives it.
    """

    omega2: np.ndarray
    vectors: np.ndarray
    solver: str
    max_imag: float
    left: np.ndarray | None = None


def _shift(K: sp.spmatrix, M: sp.spmatrix, omega_rad_s: float) -> float:
    """Shift sigma below zero, (rad/s)^2.

    Far enough from zero that K - sigma M is well conditioned when K is singular (free hinge at
    0 RPM) and when EA, GA are many orders stiffer than the bending terms (1e-10 of the largest
    diagonal ratio), close enough that the lowest modes stay the dominant eigenvalues of the
    transformed problem. The lowest eigenvalues then carry an absolute error of about
    eps * |sigma|.
    """
    return _shift_of(K.diagonal(), M.diagonal(), omega_rad_s)


def _shift_of(k_diagonal: np.ndarray, m_diagonal: np.ndarray, omega_rad_s: float) -> float:
    """`_shift` from the (n,) diagonals of K and M."""
    kd = np.abs(k_diagonal)
    md = m_diagonal
    ratio = float(kd.max() / md.max()) if md.max() > 0 else 1.0
    return -(1.0e-3 * omega_rad_s**2 + 1.0e-10 * ratio + 1.0e-12)


MAX_BORDER = 8
"""Most DOFs taken out of the band into a border (`_bordered`): a hinged root's released
rotations, which the centrifugal stiffening couples to every node of the blade."""


@dataclass(frozen=True)
class _Border:
    """A pattern that is banded but for a few border DOFs, split for `_LU`.

    Attributes:
        inner: the pattern of the DOFs of the band (their entries, renumbered in order).
        inner_dofs, border_dofs: (n - b,) and (b,) DOFs of the band and of the border.
        leading: whether the border DOFs are the first b (then the band's are the rest).
        inner_entries: (nnz_inner,) entries of the pattern that lie in the band's block.
        C, R, D: (entries, flat indices) of the blocks [band rows, border columns] (n - b, b),
            [border rows, band columns] (b, n - b) and [border, border] (b, b).
    """

    inner: Pattern
    inner_dofs: np.ndarray
    border_dofs: np.ndarray
    inner_entries: np.ndarray
    C: tuple[np.ndarray, np.ndarray]
    R: tuple[np.ndarray, np.ndarray]
    D: tuple[np.ndarray, np.ndarray]
    leading: bool

    def block(self, which: tuple[np.ndarray, np.ndarray], values: np.ndarray,
              shape: tuple[int, int]) -> np.ndarray:
        """A dense block of a matrix on the pattern."""
        out = np.zeros(shape[0] * shape[1])
        np.add.at(out, which[1], values[which[0]])
        return out.reshape(shape)


def _bordered(pattern: Pattern) -> _Border | None:
    """The pattern split into a band of kl + ku <= `MAX_BANDWIDTH` and at most `MAX_BORDER`
    border DOFs (greedily, the DOF with the most entries outside the band first), or None.

    An articulated root's flap and lag rotations are coupled to every node by the centrifugal
    stiffening (an arrow pattern, kl = ku = n - 2): without them the blade is banded as a
    cantilever (kl = ku = 17), and the banded LU of the rest with a b x b Schur complement
    replaces a general sparse LU (`_LU`)."""
    # kept on the pattern, as its cached properties are (it lives as long as the model)
    if _BORDER_KEY in pattern.__dict__:
        return pattern.__dict__[_BORDER_KEY]
    rows, cols = pattern.rows, pattern.indices.astype(np.int64)
    half = MAX_BANDWIDTH // 2
    border: list[int] = []
    keep = np.ones(pattern.n, dtype=bool)
    result = None
    while len(border) <= MAX_BORDER:
        inside = keep[rows] & keep[cols]
        # renumbered band of the DOFs kept
        new = np.cumsum(keep) - 1
        r, c = new[rows[inside]], new[cols[inside]]
        kl, ku = bandwidths(r, c)
        if kl + ku <= MAX_BANDWIDTH:
            if border:
                result = _split(pattern, keep, np.array(border), inside, kl, ku)
            break
        far = inside & (np.abs(rows - cols) > half)
        counts = (np.bincount(rows[far], minlength=pattern.n)
                  + np.bincount(cols[far], minlength=pattern.n))
        dof = int(np.argmax(counts))
        if counts[dof] == 0:
            break
        border.append(dof)
        keep[dof] = False
    pattern.__dict__[_BORDER_KEY] = result
    return result


MAX_SCHUR_COND = 1.0e8
"""Largest condition number of the border's Schur complement that `_LU` eliminates; beyond it
SuperLU factorises the whole matrix. The shipped articulated decks give 1 to 5e2 (shifts from
sigma to 1e4, 0 and 40 rad/s); a nearly rigid hinged blade (EI 1e6 times the deck's) 1e16."""

_BORDER_KEY = "_eigen_border"
"""Where `_bordered` keeps its result on a pattern (its instance dictionary, as
``functools.cached_property`` does)."""


def _split(pattern: Pattern, keep: np.ndarray, border: np.ndarray, inside: np.ndarray,
           kl: int, ku: int) -> _Border:
    """The `_Border` of a pattern without the DOFs ``border`` (``keep`` the others)."""
    border = np.sort(border)
    rows, cols = pattern.rows, pattern.indices.astype(np.int64)
    new = np.cumsum(keep) - 1
    where = np.full(pattern.n, -1, dtype=np.int64)
    where[border] = np.arange(border.size)
    entries = np.flatnonzero(inside)
    r, c = new[rows[entries]], new[cols[entries]]
    n_in = int(keep.sum())
    indptr = np.zeros(n_in + 1, dtype=np.int32)
    np.add.at(indptr, r + 1, 1)
    inner = Pattern(n_in, np.cumsum(indptr).astype(np.int32), c.astype(np.int32), r,
                    np.zeros(r.size), np.zeros(r.size), np.zeros(r.size), kl, ku)
    b = border.size

    def block(mask: np.ndarray, row_index: np.ndarray, col_index: np.ndarray, width: int
              ) -> tuple[np.ndarray, np.ndarray]:
        e = np.flatnonzero(mask)
        return e, row_index[rows[e]] * width + col_index[cols[e]]

    C = block(keep[rows] & ~keep[cols], new, where, b)
    R = block(~keep[rows] & keep[cols], where, new, n_in)
    D = block(~keep[rows] & ~keep[cols], where, where, b)
    return _Border(inner, np.flatnonzero(keep), border, entries, C, R, D,
                   bool(np.array_equal(border, np.arange(b))))


class _LU:
    """LU factorisation of a matrix on a `Pattern`: banded LAPACK, banded LAPACK with a border
    of a few DOFs (`_bordered`: a hinged root), or SuperLU for other wide bands.

    The blade's DOFs are numbered node by node, so K - sigma M is banded (kl = ku = 17 for a
    hingeless root) and ``dgbtrf`` needs no ordering, no symbolic phase and no fill-in beyond
    the band: the band layout, computed once per model, is the whole symbolic factorisation.
    With a border E (the band's DOFs I), A = [[A_II, A_IE], [A_EI, A_EE]] is solved by block
    elimination: the banded LU of A_II, Z = A_II^-1 A_IE and the b x b Schur complement
    S = A_EE - A_EI Z (applied as its inverse); A_II is the blade with the hinge locked, a
    cantilever, so it is as well conditioned as a hingeless blade's matrix.
    """

    def __init__(self, pattern: Pattern, values: np.ndarray, bordered: bool = True) -> None:
        """``bordered``: eliminate a hinged root's border (False: SuperLU for a pattern that
        is not banded, as `bladecli.solvers.reduced` needs: with the bordered operator its
        Ritz residuals stalled at 1e-7 on decks/paper-table1.yaml, with SuperLU's 3e-9; the
        block elimination's residual is 3e-8 of b where SuperLU's is 1.4e-9, both backward
        stable to 1e-17 of ||A|| ||x||, and the hinge modes' operator is ill-conditioned)."""
        self.banded = pattern.kl + pattern.ku <= MAX_BANDWIDTH
        self.kl, self.ku = pattern.kl, pattern.ku
        self.border = None if self.banded or not bordered else _bordered(pattern)
        if self.banded:
            self.lub, self.piv = self._band_lu(pattern.band(values), pattern.kl, pattern.ku)
            return
        if self.border is not None and self._factor_bordered(self.border, values):
            return
        # no border, or one whose Schur complement is ill-conditioned (a nearly rigid blade's
        # hinge: its elimination would lose the digits a general pivoting LU keeps)
        self.border = None
        self.kl, self.ku = pattern.kl, pattern.ku
        try:
            self.splu = spla.splu(pattern.csr(values).tocsc())
        except RuntimeError as exc:
            raise SolverError(f"sparse factorisation of K - sigma M failed: {exc}") from exc

    def _factor_bordered(self, bd: _Border, values: np.ndarray) -> bool:
        """The banded LU of the band and the inverse of the b x b Schur complement; False
        when that complement's condition number exceeds `MAX_SCHUR_COND`."""
        n_in, b = bd.inner_dofs.size, bd.border_dofs.size
        kl, ku = bd.inner.kl, bd.inner.ku
        try:
            lub, piv = self._band_lu(bd.inner.band(values[bd.inner_entries]), kl, ku)
        except SolverError:  # the band alone is singular: the general LU decides
            return False
        self.kl, self.ku, self.lub, self.piv = kl, ku, lub, piv
        self.C = bd.block(bd.C, values, (n_in, b))
        self.R = bd.block(bd.R, values, (b, n_in))
        self.Z = self._band_solve(self.C, False)
        self.Zt: np.ndarray | None = None
        S = bd.block(bd.D, values, (b, b)) - self.R @ self.Z
        with np.errstate(all="ignore"):
            if not np.all(np.isfinite(S)) or not np.linalg.cond(S) < MAX_SCHUR_COND:
                return False
            # applied as its inverse: one small product per solve instead of a LAPACK call
            self.S_inv = np.linalg.inv(S)
        return bool(np.all(np.isfinite(self.S_inv)))

    @staticmethod
    def _band_lu(ab: np.ndarray, kl: int, ku: int) -> tuple[np.ndarray, np.ndarray]:
        lub, piv, info = lapack.dgbtrf(ab, kl, ku, overwrite_ab=True)
        if info != 0:
            raise SolverError(f"factorisation of K - sigma M failed (LAPACK dgbtrf info "
                              f"{info}): the matrix is singular")
        return lub, piv

    def _band_solve(self, b: np.ndarray, trans: bool) -> np.ndarray:
        x, _ = lapack.dgbtrs(self.lub, self.kl, self.ku, b, self.piv, trans=int(trans))
        return x

    def solve(self, b: np.ndarray, trans: bool = False) -> np.ndarray:
        """x with A x = b (or A^T x = b), b (n,) or (n, k) real."""
        if self.banded:
            return self._band_solve(b, trans)
        if self.border is None:
            return self.splu.solve(b, trans="T" if trans else "N")
        bd = self.border
        if bd.leading:  # the border is the first DOFs (a root hinge): slices, no gathers
            nb = bd.border_dofs.size
            b_e, b_in = b[:nb], b[nb:]
        else:
            b_e, b_in = b[bd.border_dofs], b[bd.inner_dofs]
        y = self._band_solve(b_in, trans)
        if trans:
            # A^T = [[A_II^T, A_EI^T], [A_IE^T, A_EE^T]]: the Schur complement is S^T
            if self.Zt is None:
                self.Zt = self._band_solve(np.ascontiguousarray(self.R.T), True)
            x_e = self.S_inv.T @ (b_e - self.C.T @ y)
            x_in = y - self.Zt @ x_e
        else:
            x_e = self.S_inv @ (b_e - self.R @ y)
            x_in = y - self.Z @ x_e
        if bd.leading:
            return np.concatenate((x_e, x_in))
        x = np.empty(b.shape, dtype=np.result_type(x_in, x_e))
        x[bd.inner_dofs] = x_in
        x[bd.border_dofs] = x_e
        return x


def _dense(
    K: sp.spmatrix, M: sp.spmatrix, sigma: float, left: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """All eigenpairs of the shift-inverted problem, dense LAPACK.

    Only the DOFs with inertia carry eigenvalues of A = (K - sigma M)^-1 M (the columns of the
    others are zero): the eigenproblem is solved on them, A_mm = [(K - sigma M)^-1]_mm M_mm,
    which is exact (static condensation of the massless DOFs) and smaller.

    Returns:
        nu (k,), right vectors (n, k) (any scaling), left vectors (n, k) of the pencil or None.
    """
    Kd = K.toarray()
    Md = M.toarray()
    try:
        lu = la.lu_factor(Kd - sigma * Md, check_finite=False)
    except (la.LinAlgError, ValueError) as exc:  # pragma: no cover - LAPACK failure
        raise SolverError(f"factorisation of K - sigma M failed: {exc}") from exc
    mass = np.flatnonzero(np.abs(Md).sum(axis=0) > 0.0)
    B = la.lu_solve(lu, Md[:, mass], check_finite=False)
    A = B[mass]
    if left:
        nu, W, V = la.eig(A, left=True, right=True, check_finite=False)
        Wf = np.zeros((Kd.shape[0], nu.size), dtype=W.dtype)
        Wf[mass] = W
        Y = la.lu_solve(lu, Wf.real, trans=1, check_finite=False) + 1j * la.lu_solve(
            lu, Wf.imag, trans=1, check_finite=False)
        return nu, B @ V, Y
    nu, V = la.eig(A, check_finite=False)
    return nu, B @ V, None


class _Operator(spla.LinearOperator):
    """A real (n, n) operator for ARPACK that calls ``apply`` on each vector as it is: ARPACK
    passes (n,) vectors, so LinearOperator's shape checks and reshapes (a few microseconds per
    call, tens of calls per solve) are not needed."""

    def __init__(self, n: int, apply: Callable[[np.ndarray], np.ndarray]) -> None:
        super().__init__(dtype=np.dtype(float), shape=(n, n))
        self._apply = apply

    def _matvec(self, x: np.ndarray) -> np.ndarray:
        return self._apply(np.ravel(x))

    def matvec(self, x: np.ndarray) -> np.ndarray:
        """``apply(x)`` for an (n,) vector."""
        return self._apply(x)


def _eigs(
    matvec, n: int, k: int, v0: np.ndarray | None, tol: float = 1e-12
) -> tuple[np.ndarray, np.ndarray]:
    """ARPACK (implicitly restarted Arnoldi) for the k largest |nu| of the operator.

    Without a start vector the Krylov basis has 2k + 1 vectors (one pass usually converges).
    A start vector from a neighbouring speed (the sum of its modes) lies nearly in the wanted
    invariant subspace, and a smaller basis of k + max(10, k/2) vectors then converges in fewer
    operator applications (measured: 42 instead of 54 for 26 modes of a 200-element blade).
    """
    op = _Operator(n, matvec)
    k = min(k, n - 2)
    if v0 is None:
        # a fixed pseudo-random start: ARPACK's own would differ from call to call, and the
        # same deck must give the same numbers on every run
        v0 = np.random.default_rng(20240909).standard_normal(n)
        ncv = max(2 * k + 1, 20)
    else:
        ncv = k + max(10, k // 2)
    try:
        return spla.eigs(op, k=k, which="LM", tol=tol, ncv=min(n - 1, ncv), v0=v0,
                         maxiter=ARPACK_MAXITER)
    except spla.ArpackNoConvergence:
        raise SolverError(
            f"ARPACK did not converge in {ARPACK_MAXITER} restarts: the lowest modes are not "
            "separated to working precision (check the magnitudes of the deck's values: "
            "lengths, stiffnesses and masses many orders of magnitude apart?)"
        ) from None
    except spla.ArpackError as exc:
        raise SolverError(f"ARPACK did not converge: {exc}") from exc


def _complex_solve(lu: _LU, b: np.ndarray, trans: bool) -> np.ndarray:
    if np.iscomplexobj(b):
        return lu.solve(b.real, trans) + 1j * lu.solve(b.imag, trans)
    return lu.solve(b, trans)


def _sparse(
    pattern: Pattern,
    omega2: float,
    sigma: float,
    k: int,
    left: bool,
    v0: np.ndarray | None,
    tol: float = 1e-12,
    bordered: bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """The k largest eigenpairs of the shift-inverted problem by ARPACK on a banded LU
    (``bordered``: with a hinged root's border, `_LU`; False: SuperLU for such a pattern).

    Left eigenvectors come from the transposed operator M (K - sigma M)^-T on the same
    factorisation: y^T K = lambda y^T M with y = (K - sigma M)^-T w for the left eigenvectors
    w of A.

    Returns:
        nu (k,), right vectors (n, k), left vectors (n, k) matched to nu, or None.
    """
    n = pattern.n
    lu = _LU(pattern, pattern.values(omega2, sigma), bordered=bordered)
    Mc = pattern.csr(pattern.m)
    nu, X = _eigs(lambda v: lu.solve(Mc @ v), n, k, v0, tol)
    if not left:
        return nu, X, None
    nu_t, W = _eigs(lambda v: Mc @ lu.solve(v, trans=True), n, k, None, tol)
    order = [int(np.argmin(np.abs(nu_t - v))) for v in nu]
    Y = _complex_solve(lu, W[:, order], trans=True)
    return nu, X, Y


class ExtendedMatrix:
    """A sparse matrix whose products with a vector are accumulated in np.longdouble."""

    def __init__(self, A: sp.spmatrix) -> None:
        A = sp.csr_matrix(A)
        self.shape = A.shape
        self.data = A.data.astype(np.longdouble)
        self.indices = A.indices
        self.starts = A.indptr[:-1]
        self.empty = np.diff(A.indptr) == 0
        # the segments of the non-empty rows only: with empty rows at the end, their starts
        # (= nnz) would cut the last entry of the last non-empty row
        self.full = ~self.empty
        self.full_starts = self.starts[self.full]
        self.no_empty = not self.empty.any()

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        """A x accumulated in np.longdouble, x (n,) or (n, p)."""
        xl = x.astype(np.longdouble)
        if self.data.size == 0:
            return np.zeros((self.shape[0], *x.shape[1:]), dtype=np.longdouble)
        data = self.data if x.ndim == 1 else self.data[:, None]
        sums = np.add.reduceat(data * xl[self.indices], self.full_starts, axis=0)
        if self.no_empty:
            return sums
        out = np.zeros((self.shape[0], *x.shape[1:]), dtype=np.longdouble)
        out[self.full] = sums
        return out


class ExtendedSum:
    """sum_p c_p A_p as an operator whose products with a vector are accumulated in
    np.longdouble (`ExtendedMatrix` per term): a stiffness whose extended-precision parts are
    kept apart, K0 + K0_low + Omega^2 (K2 + K2_low) (`BladeModel.K0_low`)."""

    def __init__(self, terms: Sequence[tuple[float, sp.spmatrix]]) -> None:
        self.terms = [(np.longdouble(c), ExtendedMatrix(A)) for c, A in terms]
        self.shape = self.terms[0][1].shape

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        """sum_p c_p (A_p x), accumulated in np.longdouble."""
        out = np.zeros((self.shape[0], *x.shape[1:]), dtype=np.longdouble)
        for c, A in self.terms:
            out += c * (A @ x)
        return out


def _extended_stiffness(model: BladeModel, omega_rad_s: float, transpose: bool = False
                        ) -> ExtendedSum | None:
    """K(Omega) with the low parts of the model's sums (`BladeModel.K0_low`: the assembly's
    node sums, the nonlinear tangent's sums and frame transforms, rigid strains' congruences)
    for the polish's residuals; None for a model without them (the polish then takes K as
    stored in double)."""
    if model.K0_low is None or model.K2_low is None:
        return None
    w2 = omega_rad_s**2
    parts = (model.K0, model.K0_low, model.K2, model.K2_low)
    return ExtendedSum([(c, A.T.tocsr() if transpose else A)
                        for c, A in zip((1.0, 1.0, w2, w2), parts, strict=True)])


def _pattern_of(K: sp.spmatrix, M: sp.spmatrix) -> tuple[Pattern, np.ndarray]:
    """A pattern of K and M with K's values on it (for callers that pass matrices)."""
    pattern = Pattern.of(K, sp.csr_matrix(K.shape), M)
    return pattern, pattern.k0


# a residual beyond the floating-point range (a deck at its limits) ends the polish of that pair
# (its update is not finite): no warning on the way
@np.errstate(over="ignore", invalid="ignore")
def _refine(
    pattern: Pattern,
    kvals: np.ndarray,
    K: sp.csr_matrix,
    M: sp.csr_matrix,
    lam: np.ndarray,
    X: np.ndarray,
    iterations: int,
    groups: list[np.ndarray] | None = None,
    thorough: bool | None = None,
    Ke: ExtendedMatrix | ExtendedSum | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """`refine_pairs` on a pattern (K's values ``kvals`` on it, M's in ``pattern.m``).

    ``Ke``: the stiffness of the residuals, default K in extended precision; a model's K with
    the low parts of its sums (`_extended_stiffness`), so that the polished pair is that of the
    stiffness before its rounding to double (the LU stays that of ``kvals``).

    ``thorough`` (default: up to `DENSE_MAX_DOF` DOFs) takes every chord step until the update
    vanishes; otherwise the iteration stops once the eigenvalue has converged.

    ``groups`` lists the columns that belong to one (numerically) repeated eigenvalue; default:
    every pair alone. A group of c vectors Q is polished together with a c-column border
    [[K - lam0 M, -M Q], [(M Q)^T, 0]] (one LU per group): the border removes the eigenspace's
    own directions, which make the one-column bordered matrix of a repeated eigenvalue singular.
    """
    if thorough is None:
        thorough = pattern.n <= DENSE_MAX_DOF
    # K x needs extended precision: its stiff entries cancel in a bending mode's residual. M x
    # has no such cancellation: lam M x in double is as accurate as the eigenvalue needs, and
    # large models take it so; small ones in extended precision too (smooth eigenvectors)
    if Ke is None:
        Ke = ExtendedMatrix(K)
    Me = ExtendedMatrix(M) if thorough else M
    lam_out = lam.astype(float).copy()
    X_out = X.astype(float).copy()
    if groups is None:
        groups = [np.array([j]) for j in range(lam.size)]
    for g in groups:
        Q = X_out[:, g].copy()
        scale = np.sum(Q * (M @ Q), axis=0)
        if np.any(scale <= 0.0):
            continue
        Q /= np.sqrt(scale)
        MQ = M @ Q
        lam0 = float(np.mean(lam_out[g]))
        try:
            lu = _LU(pattern, kvals - lam0 * pattern.m)
        except SolverError:
            continue
        c = len(g)
        # the first residual of a single pair is solved together with the border (one call)
        r_first = None
        if c == 1:
            x0 = Q[:, 0]
            r_first = np.asarray(Ke @ x0 - np.longdouble(lam_out[g[0]]) * (Me @ x0), dtype=float)
            VU = lu.solve(np.column_stack([MQ, r_first]))
            V, u_first = VU[:, :1], VU[:, 1]
        else:
            V = lu.solve(MQ)
        MQt = np.ascontiguousarray(MQ.T)
        S = MQt @ V
        with np.errstate(over="ignore"):  # an overflowing determinant is not zero: S is usable
            singular = not np.all(np.isfinite(S)) or abs(np.linalg.det(S)) == 0.0
        if singular:
            continue
        # the border's Schur complement: a 1 x 1 one (a simple eigenvalue) is a division
        border = (lambda b, s=float(S[0, 0]): b / s) if c == 1 else functools.partial(
            np.linalg.solve, S)
        for col, j in enumerate(g):
            x = Q[:, col].copy()
            lj = float(lam_out[j])
            target = np.zeros(c)
            target[col] = 1.0
            previous = np.inf
            ok = False
            for it in range(iterations):
                if it == 0 and r_first is not None:
                    u = u_first
                else:
                    r = np.asarray(Ke @ x - np.longdouble(lj) * (Me @ x), dtype=float)
                    u = lu.solve(r)
                # [[K - lam0 M, -M Q], [(M Q)^T, 0]] [dx; dmu] = [-r; e - (M Q)^T x] by block
                # elimination on the LU of K - lam0 M; dmu[col] is the eigenvalue update
                dmu = border(target - MQt @ x + MQt @ u)
                dl = float(dmu[col])
                if not np.isfinite(dl) or abs(dl) > previous:
                    break
                rate = abs(dl) / previous if np.isfinite(previous) else 1.0
                previous = abs(dl)
                x = x - u + V @ dmu
                lj += dl
                ok = True
                scale = max(abs(lj), 1e-300)
                if abs(dl) <= 1e-15 * scale:
                    break
                # large models stop once the eigenvalue has converged: the remaining error of
                # the (linearly converging) chord steps, |dl| rate / (1 - rate), is below 1e-13,
                # or the update is at the round-off of the extended residual (measured: updates
                # stagnate at 1e-13 to 1e-11). Small models take every step: it costs
                # microseconds and polishes the eigenvectors to round-off, so that they vary
                # smoothly with the blade's properties (finite differences of eigenvectors on
                # 8-element blades resolve 1e-16)
                if not thorough and (abs(dl) <= 1e-12 * scale or (
                        rate < 0.5 and abs(dl) * rate / (1.0 - rate) <= 1e-13 * scale)):
                    break
            if ok and _same_pair(lam, j, lj, Q[:, col], x, M):
                lam_out[j] = lj
                X_out[:, j] = x
    return lam_out, X_out


POLISH_WINDOW = 1.0e-4
"""A polished eigenvalue within this (relative) of its start is taken as the same pair."""

POLISH_MAC = 0.99
"""Beyond `POLISH_WINDOW`, a polished pair is the same pair if its vector keeps this MAC with
the start and its eigenvalue moved by less than half the distance to the neighbouring ones.
Why: the unpolished eigenvalues of a finely meshed stiff blade are further off than the window
(issue 22: shear-rigid cantilever, 1000 elements, 1F 1.2e-4 off in omega^2 with the shift of
`_shift_of`, 2.8e-5 with a shift 1000 times smaller), and the polish was then discarded."""


def _same_pair(lam: np.ndarray, j: int, polished: float, start: np.ndarray, x: np.ndarray,
               M: sp.spmatrix) -> bool:
    """Whether the polish of pair j (start ``lam[j]``, vector ``start``) to (``polished``,
    ``x``) stayed on its own eigenpair rather than running off to another one."""
    move = abs(polished - lam[j])
    if move <= POLISH_WINDOW * max(abs(lam[j]), 1e-300):
        return True
    others = np.abs(np.delete(lam, j) - lam[j])
    if others.size and move >= 0.5 * float(others.min()):
        return False
    Ms = M @ start
    with np.errstate(over="ignore", invalid="ignore"):
        mac = float(Ms @ x) ** 2 / (float(Ms @ start) * float(x @ (M @ x)))
    return bool(np.isfinite(mac) and mac >= POLISH_MAC)


def refine_pairs(
    K: sp.spmatrix, M: sp.spmatrix, lam: np.ndarray, X: np.ndarray, iterations: int = 4
) -> tuple[np.ndarray, np.ndarray]:
    """Newton refinement of simple eigenpairs of K x = lam M x (mixed precision).

    Why: with EA and GA 1e6 times stiffer than the bending terms, a normwise-stable dense solver
    leaves a relative error of ~1e-7 on the lowest eigenvalues (the stiff entries cancel in the
    residual of a bending mode). The eigenvalues are nevertheless well determined by the matrix
    entries, so a Newton (chord) iteration on (K - lam M) x = 0, (M x0)^T x = 1 with residuals
    accumulated in extended precision recovers them to ~1e-11. The bordered Jacobian
    [[K - lam0 M, -M x0], [(M x0)^T, 0]] is solved by block elimination on one banded LU of
    K - lam0 M per pair.

    Args:
        K: (n, n) stiffness at the rotor speed.
        M: (n, n) mass.
        lam: (k,) approximate simple eigenvalues.
        X: (n, k) approximate eigenvectors.
        iterations: maximum chord steps per pair.

    Returns:
        Refined (lam, X); a pair whose iteration does not contract is returned unchanged.
    """
    Kc, Mc = sp.csr_matrix(K), sp.csr_matrix(M)
    pattern, kvals = _pattern_of(Kc, Mc)
    return _refine(pattern, kvals, Kc, Mc, np.asarray(lam), np.asarray(X), iterations)


def newton_pairs(
    K: sp.spmatrix,
    M: sp.spmatrix,
    lam0: np.ndarray,
    X0: np.ndarray,
    *,
    tol: float = 1.0e-13,
    iterations: int = 12,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenpairs of K x = lam M x continued from nearby ones by Newton's method.

    For a path of designs (continuation) the eigenpairs of the previous point are excellent
    starting values: each pair is found by Newton iterations on (K - lam M) x = 0,
    (M x0)^T x = 1 (one banded LU of K - lam M per iteration, the bordered Jacobian by block
    elimination, residuals in extended precision), which is far cheaper than a full eigen-solve
    and as accurate as `refine_pairs`. The caller must check that each pair is still the mode it
    follows (e.g. by MAC): Newton converges to the eigenpair nearest to its start, which after a
    large change may be another.

    Args:
        K: (n, n) stiffness. M: (n, n) mass.
        lam0: (k,) starting eigenvalues. X0: (n, k) starting vectors.
        tol: relative size of the last eigenvalue update for convergence.
        iterations: maximum Newton iterations per pair.

    Returns:
        (lam (k,), X (n, k) with x^T M x = 1, converged (k,) booleans).
    """
    Kc = sp.csr_matrix(K)
    Mc = sp.csr_matrix(M)
    pattern, kvals = _pattern_of(Kc, Mc)
    Ke = ExtendedMatrix(Kc)
    lam = np.asarray(lam0, dtype=float).copy()
    X = np.asarray(X0, dtype=float).copy()
    ok = np.zeros(lam.size, dtype=bool)
    for j in range(lam.size):
        x = X[:, j] / np.sqrt(abs(float((Mc @ X[:, j]) @ X[:, j])) or 1.0)
        x0 = Mc @ x
        lj = float(lam[j])
        last = np.inf
        for _ in range(iterations):
            Mx = Mc @ x
            r = np.asarray(Ke @ x - np.longdouble(lj) * Mx, dtype=float)
            # [[K - lam M, -M x], [x0^T, 0]] [dx; dl] = [-r; 1 - x0^T x] by block elimination
            try:
                lu = _LU(pattern, kvals - lj * pattern.m)
            except SolverError:
                break
            u = lu.solve(r)
            v = lu.solve(Mx)
            vb = float(x0 @ v)
            dl = (1.0 - float(x0 @ x) + float(x0 @ u)) / vb if vb != 0.0 else np.nan
            step = v * dl - u
            if not (np.isfinite(dl) and np.all(np.isfinite(step))):
                break
            x = x + step
            lj += dl
            size = abs(dl)
            # converged, or stagnating at round-off level (a small eigenvalue such as a rigid
            # lag mode cannot reach tol relative to itself)
            if size <= tol * max(abs(lj), 1e-300) or (
                size <= 1e-9 * abs(lj) and size >= 0.5 * last
            ):
                ok[j] = True
                break
            last = size
        norm = np.sqrt(abs(float((Mc @ x) @ x)))
        lam[j] = lj
        X[:, j] = x / (norm if norm > 0 else 1.0)
    return lam, X, ok


def _realify(X: np.ndarray) -> np.ndarray:
    """Rotate each complex eigenvector so that its largest entry is real, then drop Im.

    Column by column: a complex array times a scalar and times a broadcast row take different
    numpy loops, which round differently in the last bit (measured), and the same deck must
    give the same numbers as before."""
    out = np.empty(X.shape)
    for j in range(X.shape[1]):
        x = X[:, j]
        i = int(np.argmax(np.abs(x)))
        phase = np.conj(x[i]) / abs(x[i]) if abs(x[i]) > 0 else 1.0
        out[:, j] = np.real(x * phase)
    return out


_KIND_TABLE = np.array([[float(d in dofs) for d in range(NDOF)] for dofs in _KIND_DOFS.values()])
"""(kinds, 6): 1 where a node DOF belongs to a kind."""


def _kind_masks(model: BladeModel) -> dict[str, np.ndarray]:
    rows = _KIND_TABLE[:, model.free % NDOF]
    return dict(zip(_KIND_DOFS, rows, strict=True))


def energy_fractions(x: np.ndarray, M: sp.spmatrix, masks: dict[str, np.ndarray]) -> np.ndarray:
    """Kinetic-energy fractions (flap, lag, torsion, axial) of vector(s) x.

    Args:
        x: (n,) or (n, k) vectors on the free DOFs.
        M: (n, n) mass matrix.
        masks: 0/1 masks of the free DOFs of each kind.

    Returns:
        (4,) or (4, k) fractions, summing to 1.
    """
    Mx = M @ x
    total = np.sum(x * Mx, axis=0)
    parts = np.array([np.sum(masks[k][:, None] * (x * Mx).reshape(x.shape[0], -1), axis=0)
                      for k in KINDS])
    parts = parts / np.where(total == 0, 1.0, total)
    return parts[:, 0] if x.ndim == 1 else parts


def _separate_cluster(X: np.ndarray, M: sp.spmatrix, masks: dict[str, np.ndarray]) -> np.ndarray:
    """Rotate a basis of one eigenspace so that each vector is as pure a kind as possible.

    Solves the small symmetric eigenproblem (X^T W X) c = mu (X^T M X) c with W the mass matrix
    weighted 1, 2, 3, 4 on flap, lag, torsion and axial DOFs: its eigenvectors extremise the
    weighted kinetic energy, so a space spanned by pure flap and pure lag shapes is split into them.
    """
    w = sum((i + 1.0) * masks[k] for i, k in enumerate(KINDS))
    with np.errstate(over="ignore", invalid="ignore"):
        Md = M @ X
        WX = w[:, None] * Md
        A = X.T @ WX
        A = 0.5 * (A + A.T)
        B = X.T @ Md
        B = 0.5 * (B + B.T)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        return X  # a mass at the floating-point limit: the basis stays as solved
    _, C = la.eigh(A, B)
    return X @ C


def _cluster_basis(X: np.ndarray, size: int) -> np.ndarray:
    """Real orthonormal basis of the eigenspace spanned by the (possibly complex) vectors X.

    A repeated real eigenvalue can come out of the solver as a complex-conjugate pair
    lambda +- i eps with vectors x, conj(x): each realified alone gives the same vector, but
    Re x and Im x span the real eigenspace. The basis is the leading ``size`` left singular
    vectors of [Re X, Im X].
    """
    parts = np.hstack([X.real, X.imag]) if np.iscomplexobj(X) else X
    big = np.max(np.abs(parts), axis=0, initial=0.0)
    parts = parts / np.where(big > 0.0, big, 1.0)  # no overflow in the norms below
    U, _, _ = np.linalg.svd(parts / np.maximum(np.linalg.norm(parts, axis=0), 1e-300),
                            full_matrices=False)
    return U[:, :size]


def _scale_left(Y: np.ndarray, X: np.ndarray, M: sp.spmatrix) -> np.ndarray:
    """Scale each left vector so that y^T M x = 1 (left as is where that product vanishes)."""
    d = np.sum(Y * (M @ X), axis=0)
    ok = np.abs(d) > 1e-12 * np.linalg.norm(Y, axis=0) * np.linalg.norm(M @ X, axis=0)
    return Y / np.where(ok, d, 1.0)


def _groups(lam: np.ndarray, clustered: np.ndarray) -> list[np.ndarray]:
    """Column groups of one eigenvalue each: runs of clustered neighbours, the rest alone."""
    groups: list[np.ndarray] = []
    i = 0
    while i < lam.size:
        j = i + 1
        if clustered[i]:
            while j < lam.size and clustered[j] and abs(lam[j] - lam[i]) <= CLUSTER_RTOL * max(
                    abs(lam[i]), 1e-300):
                j += 1
        groups.append(np.arange(i, j))
        i = j
    return groups


def check_size(count: int, n: int, pad: int, dense: bool, unknowns: str = "free DOFs"
               ) -> None:
    """Refuse a solve that would exhaust memory (`bladecli.limits`), before it starts.

    Args:
        count: modes asked for.
        n: size of the eigenproblem.
        pad: eigenpairs the solver computes.
        dense: whether the dense solver would run.
        unknowns: what ``n`` counts, for the message.

    Raises:
        UsageError: the limit, the memory the solve would need and how many modes fit.
    """
    if dense and n > MAX_DENSE_DOF:
        need = DENSE_BYTES_PER_DOF2 * float(n) ** 2
        raise UsageError(
            f"{count} modes of a model with {n} {unknowns} need the dense eigen-solver (all "
            f"modes), about {memory(need)} of memory; the limit of the dense solver is "
            f"{MAX_DENSE_DOF} DOFs: ask for at most {max(n - 8, 1)} modes, which the sparse "
            "solver computes, or use fewer elements."
        )
    if not dense and n * pad > MAX_MODE_VALUES:
        need = BYTES_PER_MODE_VALUE * float(n) * pad
        fit = max(MAX_MODE_VALUES // n - 6, 1)
        raise UsageError(
            f"{count} modes of a model with {n} {unknowns} would need about {memory(need)} of "
            f"memory for the eigenvectors; the limit is (modes + 6) x DOFs <= "
            f"{MAX_MODE_VALUES}: ask for at most {fit} modes at this mesh, or use fewer "
            "elements."
        )


def _lapack_failures_as_solver_errors(func: Callable[..., EigenSolution]
                                      ) -> Callable[..., EigenSolution]:
    """Decorator: a LAPACK failure inside a solve becomes a SolverError (with a hint)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> EigenSolution:
        try:
            return func(*args, **kwargs)
        except la.LinAlgError as exc:
            raise SolverError(
                f"LAPACK failed ({exc}): the eigenproblem cannot be solved to working "
                "precision; check the magnitudes of the deck's values (lengths, stiffnesses "
                "and masses many orders of magnitude apart?)"
            ) from None

    return wrapper


@_lapack_failures_as_solver_errors
def solve(
    model: BladeModel,
    omega_rad_s: float,
    count: int = 10,
    *,
    method: str = "auto",
    refine: bool = True,
    left: bool = False,
    start: np.ndarray | None = None,
    bordered: bool | None = None,
) -> EigenSolution:
    """Lowest ``count`` eigen-pairs of the model at rotor speed omega.

    Only the modes asked for (plus a margin of 6) are computed: by ARPACK on the banded LU of
    K - sigma M above `DENSE_MAX_DOF` free DOFs (``method="auto"``), by dense LAPACK below.

    Args:
        model: assembled blade.
        omega_rad_s: rotor speed, rad/s.
        count: number of modes wanted.
        method: "auto", "dense" or "sparse".
        refine: polish every eigenpair by Newton iteration with extended-precision residuals
            (`refine_pairs`; a repeated eigenvalue as a group); costs one banded LU per mode.
        left: also return the left eigenvectors (y^T K = omega^2 y^T M, scaled y^T M x = 1),
            from the same factorisation, polished like the right ones when ``refine``.
        start: (n,) starting vector of the sparse (ARPACK) iteration, e.g. the sum of the modes
            of a neighbouring speed; ignored by the dense solver.
        bordered: factorise a hinged root's pattern with its border eliminated (`_LU`);
            False: SuperLU. Default: with ``refine`` only. Unpolished eigenvalues carry the
            error of the factorised operator, up to 6e-7 (bordered) and 1.7e-6 (SuperLU) of
            omega^2 on decks/paper-table1.yaml at 40 elements against the polished ones, and
            the two differ by 1.2e-6; the polish removes both. The reduced fan plot
            (`bladecli.solvers.reduced`) needs SuperLU (with the bordered operator its Ritz
            residuals stalled at 1e-7 and 98 of 101 speeds fell back), so the unpolished
            full solves use SuperLU too: `--exact` and the reduced sweep then solve one
            operator and agree to its 1e-8 check.

    Returns:
        The eigen-pairs, ascending omega^2, mass-normalised, clusters separated by kind.

    Raises:
        SolverError: the eigen-solver failed or fewer modes than asked exist.
    """
    n = model.n_dof
    if count < 1:
        raise SolverError(f"the number of modes must be at least 1, got {count}")
    if method not in ("auto", "dense", "sparse"):
        raise SolverError(f"unknown eigen-solver method {method!r}; use auto, dense or sparse")
    if (problem := speed_problem(omega_rad_s)) is not None:
        raise SolverError(problem)
    # K(Omega) as values on the model's pattern (built once per model): the sparse path never
    # forms the matrix, the dense path and the polish make it from these values
    pattern = model.pattern
    with np.errstate(over="ignore", invalid="ignore"):
        kvals = pattern.values(omega_rad_s**2)
    if not np.all(np.isfinite(kvals)):
        raise SolverError(
            f"the stiffness K0 + Omega^2 K2 at {omega_rad_s:g} rad/s overflows the "
            "floating-point range (about 1.8e308): the rotor speed is too large for this blade"
        )
    M = model.M
    n_mass = model.n_inertial
    if count > n_mass:
        # more modes than the model has: a usage error (exit 2), not a solver failure
        raise SelectionError(
            f"{count} modes asked but the model has only {n_mass} DOFs with inertia; "
            "use fewer modes (--count) or more elements"
        )
    sigma = _shift_of(pattern.diagonal(kvals), pattern.diagonal(pattern.m), omega_rad_s)
    pad = min(count + 6, n_mass)
    use_dense = method == "dense" or (method == "auto" and n <= DENSE_MAX_DOF) or pad > n - 2
    check_size(count, n, pad, use_dense)
    # K as a matrix for the dense solver and the polish (not for ARPACK), without the entries
    # that are zero at this speed: the polish's extended-precision sums (``np.add.reduceat``,
    # pairwise) then add the same terms in the same order as before the pattern was shared
    K = pattern.csr(kvals) if use_dense or refine else None
    if K is not None:
        K.eliminate_zeros()
    if use_dense:
        assert K is not None
        nu, X, Y = _dense(K, M, sigma, left)
        solver = "dense"
    else:
        v0 = None if start is None or start.shape != (n,) or not np.any(start) else start
        # with the Newton polish ARPACK need not converge fully: 1e-9 saves a restart
        # (measured: 34 instead of 43 operator applications, 1000 elements), Newton does the rest
        tol = ARPACK_TOL_REFINED if refine else ARPACK_TOL
        nu, X, Y = _sparse(pattern, omega_rad_s**2, sigma, pad, left, v0, tol,
                           refine if bordered is None else bordered)
        solver = "sparse"
    # DOFs without inertia give nu ~ 0 (round-off, |nu| ~ 1e-14 max|nu|): drop them, then take
    # the lowest omega^2. A divergent mode (omega^2 < sigma, nu < 0) is kept and sorted first.
    finite = np.flatnonzero(np.abs(nu) > NU_RTOL * np.max(np.abs(nu)))
    lam_all = sigma + 1.0 / nu[finite]
    sub = np.argsort(lam_all.real, kind="stable")[:pad]
    order = finite[sub]
    lam_c = lam_all[sub]
    X = X[:, order]
    # eigenvalues below this are round-off of a zero eigenvalue (rigid mode): the shift-invert
    # error of the lowest eigenvalues is a small fraction of |sigma| (measured: ~3e-7 |sigma|)
    floor = ZERO_RTOL * abs(sigma)
    max_imag = float(np.max(np.abs(lam_c.imag) / np.maximum(np.abs(lam_c.real), floor)))
    lam = lam_c.real.copy()
    Xr = _realify(X)
    Yr = None if Y is None else _realify(Y[:, order])
    masks = _kind_masks(model)

    # clusters of repeated eigenvalues: separate inside the eigenspace
    i = 0
    while i < lam.size:
        j = i + 1
        while j < lam.size and abs(lam[j] - lam[i]) <= CLUSTER_RTOL * max(abs(lam[i]), floor):
            j += 1
        if j - i > 1:
            Xr[:, i:j] = _separate_cluster(_cluster_basis(X[:, i:j], j - i), M, masks)
            lam[i:j] = np.mean(lam[i:j])
        i = j

    lam = lam[:count]
    Xr = Xr[:, :count]
    Yr = None if Yr is None else Yr[:, :count]
    clustered = np.zeros(lam.size, dtype=bool)
    clustered[:-1] |= np.abs(np.diff(lam)) <= CLUSTER_RTOL * np.maximum(np.abs(lam[:-1]), floor)
    clustered[1:] |= clustered[:-1] & (np.abs(np.diff(lam)) <= CLUSTER_RTOL * np.maximum(
        np.abs(lam[1:]), floor))
    # only a root with a released DOF and no spring on it has rigid modes: a cantilever's
    # lowest modes are never snapped to 0 (|sigma| grows with the mesh as EA / (m h^2): on
    # stiff-EA decks, e.g. pyBModes' NREL 5MW, at 1000 elements the floor exceeded 1F's omega^2)
    zero = (np.abs(lam) <= floor) & may_have_rigid_modes(model.spec)
    if refine:
        todo = np.flatnonzero(~zero)
        groups = _groups(lam[todo], clustered[todo])
        if todo.size:
            assert K is not None
            lam_r, Xr[:, todo] = _refine(pattern, kvals, K, M, lam[todo], Xr[:, todo], 4,
                                         groups, Ke=_extended_stiffness(model, omega_rad_s))
            if Yr is not None:
                Kt = K.T.tocsr()
                pt, kt = _pattern_of(Kt, M)
                simple = [g for g in groups if g.size == 1]
                _, Yr[:, todo] = _refine(pt, kt, Kt, M, lam[todo], Yr[:, todo], 4, simple,
                                         Ke=_extended_stiffness(model, omega_rad_s, True))
            lam[todo] = lam_r
    # a mode at the edge of a mechanism (a cantilever with GJ = 1e-300: torsion at ~0 Hz,
    # refined by Newton on a nearly singular K - lam M) can come out with entries near the
    # floating-point limit: scale such columns first, so that x^T M x does not overflow
    big = np.max(np.abs(Xr), axis=0, initial=0.0)
    big = np.where(big > 1e100, big, 1.0)
    Xr = Xr / big
    norms = np.sqrt(np.abs(np.sum(Xr * (M @ Xr), axis=0)))
    Xr = Xr / np.where(norms > 0, norms, 1.0)
    if Yr is not None:
        Yr = _scale_left(Yr, Xr, M)
    lam[zero] = 0.0
    if np.count_nonzero(zero) > 1:
        # rigid modes share the eigenvalue 0: their order came from the round-off of their
        # unsnapped values (flap first on the Haswell and Zen kernels, lag first on
        # Sandybridge); order them by kind (flap, lag, torsion, axial) on every machine
        idx = np.flatnonzero(zero)
        kind = np.argmax(energy_fractions(Xr[:, idx], M, masks), axis=0)
        order = idx[np.argsort(kind, kind="stable")]
        Xr[:, idx] = Xr[:, order]
        if Yr is not None:
            Yr[:, idx] = Yr[:, order]
    return EigenSolution(omega2=lam, vectors=Xr, solver=solver, max_imag=max_imag, left=Yr)


def may_have_rigid_modes(spec: BladeSpec) -> bool:
    """Whether some root DOF is free with no spring on it (a hinge: K may be singular)."""
    return any(not fixed and k == 0.0
               for fixed, k in zip(spec.root_fixed, spec.root_springs, strict=True))


def _orient(shape: np.ndarray, kind: str) -> np.ndarray:
    """Sign convention: the dominant motion is positive at the tip (or at its largest value)."""
    dof = _TIP_DOF[kind]
    tip = shape[-1, dof]
    comp = shape[:, list(_KIND_DOFS[kind])]
    if abs(tip) > 1e-8 * max(float(np.max(np.abs(comp))), 1e-300):
        return shape if tip > 0 else -shape
    flat = comp.ravel()
    return shape if flat[int(np.argmax(np.abs(flat)))] >= 0 else -shape


def modes(
    model: BladeModel,
    rpm: float | None = None,
    count: int = 10,
    *,
    method: str = "auto",
    refine: bool = True,
    start: np.ndarray | None = None,
) -> ModesResult:
    """Natural modes of the rotating blade, classified and labelled.

    Args:
        model: assembled blade.
        rpm: rotor speed, rev/min; defaults to the deck's nominal speed.
        count: number of modes.
        method: "auto", "dense" or "sparse".
        refine: Newton-polish every simple eigenpair (see `solve`).
        start: (n_dof,) starting vector of the sparse iteration (see `solve`).

    Returns:
        The modes in ascending frequency; labels are numbered per kind (1L, 1F, 2F, 1T, ...).
    """
    rpm = model.spec.rpm if rpm is None else float(rpm)
    if rpm < 0:
        raise SolverError(f"the rotor speed must be >= 0 rpm, got {rpm}")
    omega = rpm * 2.0 * np.pi / 60.0
    sol = solve(model, omega, count, method=method, refine=refine, start=start)
    return classified(model, omega, sol)


def classified(model: BladeModel, omega_rad_s: float, sol: EigenSolution) -> ModesResult:
    """The modes of an `EigenSolution` (ascending, mass-normalised), classified, labelled and
    oriented as `modes` returns them.

    Args:
        model: assembled blade.
        omega_rad_s: rotor speed of the solution, rad/s.
        sol: eigen-pairs of the model at that speed.
    """
    omega = omega_rad_s
    masks = _kind_masks(model)
    fractions = energy_fractions(sol.vectors, model.M, masks)
    out: list[Mode] = []
    for j, (energy, label) in enumerate(labelled_energies(fractions)):
        kind = energy.dominant
        w2 = float(sol.omega2[j])
        w = float(np.sqrt(max(w2, 0.0)))
        shape = _orient(model.expand(sol.vectors[:, j]), kind)
        shape.setflags(write=False)
        out.append(
            Mode(
                index=j + 1,
                label=label,
                kind=kind,
                omega_rad_s=w,
                frequency_hz=rad_s_to_hz(w),
                frequency_per_rev=per_rev(w, omega),
                omega_squared=w2,
                energy=energy,
                shape=shape,
            )
        )
    return modes_result(model, omega, sol.solver, out)


def labelled_energies(fractions: np.ndarray) -> list[tuple[EnergyFractions, str]]:
    """Each mode's kinetic-energy fractions (clipped at 0, normalised) and its label, numbered
    per dominant kind in the order given (1L, 1F, 2F, 1T, ...).

    Args:
        fractions: (4, k) energy fractions per kind (`energy_fractions`), one column per mode.
    """
    counters = dict.fromkeys(KINDS, 0)
    out = []
    for j in range(fractions.shape[1]):
        fr = np.clip(fractions[:, j], 0.0, None)
        fr = fr / fr.sum() if fr.sum() > 0 else fr
        energy = EnergyFractions(*(float(v) for v in fr))
        counters[energy.dominant] += 1
        out.append((energy, f"{counters[energy.dominant]}{KIND_LETTER[energy.dominant]}"))
    return out


def modes_result(model: BladeModel, omega_rad_s: float, solver: str,
                 modes: Sequence[Mode]) -> ModesResult:
    """The `ModesResult` of a model's modes at a rotor speed (rad/s)."""
    return ModesResult(
        name=model.spec.name,
        rpm=rad_s_to_rpm(omega_rad_s),
        omega_rad_s=omega_rad_s,
        span=model.mesh.span,
        radius_m=model.mesh.radius,
        elements=model.mesh.n_elements,
        n_dof=model.n_dof,
        solver=solver,
        modes=tuple(modes),
    )
