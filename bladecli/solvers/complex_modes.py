"""Complex modes of the damped gyroscopic blade: ``(s^2 M + s B + K) x = 0``, B = G + C.

With Coriolis forces (G = Omega G1, skew-symmetric, `bladecli.model.gyroscopic`) or damping
(C, `bladecli.model.damping`) the blade's free motions are x e^{s t} with complex eigenvalues s
and shapes x: ``Im s`` is the damped circular frequency, ``-Re s / |s|`` the damping ratio.

First-order pencil and shift-invert. With z = (x, s x), the quadratic problem is the linear
pencil ``A z = s E z``, A = [[0, I], [-K, -B]], E = [[I, 0], [0, M]] (a DOF without inertia
gives an infinite eigenvalue). About a real shift sigma just below zero the operator

    T = (A - sigma E)^-1 E,   T z = nu z,   s = sigma + 1/nu

is applied without forming anything of size 2n: for z = (a, b),

    y1 = -Q(sigma)^-1 (M b + (B + sigma M) a),   y2 = a + sigma y1,
    Q(s) = s^2 M + s B + K,

one solve with the real, banded Q(sigma) (the DOFs are numbered along the blade; its band
layout is that of K). The eigenvalues nearest sigma are the largest |nu|: for a lightly damped
blade the lowest modes, each as a conjugate pair; infinite eigenvalues map to nu = 0. ARPACK
(`scipy.sparse.linalg.eigs`, real operator of size 2n) finds them above `DENSE_MAX_DOF` free
DOFs; below, the same operator is formed densely (2n <= 240) for LAPACK. The shift is the square
root of the normal-mode solver's (`bladecli.solvers.eigen`), so that Q(sigma) = K - |sigma| B +
|sigma|^2 M is as well conditioned as its K - sigma_n M.

Refinement (``refine=True``): every eigenpair is polished by Newton's method on
``Q(s) x = 0, x0^H x = 1``, with one complex banded LU of Q(s0) per pair (a chord iteration:
Q'(s) = 2 s M + B), the residual accumulated in extended precision as the normal modes are
(`bladecli.solvers.eigen.refine_pairs`: the stiff EA and GA entries cancel in a bending mode's
residual). The left eigenvector, ``y^H Q(s) = 0``, comes from inverse iteration with the
transposed factorisation of the same LU; it is scaled to ``y^H Q'(s) x = 1`` for the eigenvalue
sensitivities (`bladecli.solvers.complex_sensitivity`).

Modal damping (``structural_damping.modal``): the normal modes X (right) and Y (left, Y^T M X
= S) at the speed give ``C_m = M X S^-1 D S^-1 Y^T M`` with D = diag(2 zeta_j omega_j), the
ratio zeta_j of mode j's kind, so that ``Y^T C_m X = D``: the modal equation of every normal
mode gets 2 zeta omega exactly, and the other modes none. C_m has rank k (the normal modes
damped: the lowest ``count + 6``); it enters Q(sigma) by the Woodbury identity, so the banded
factorisation is kept.

Post-processing: one eigenvalue of each conjugate pair (Im s > 0) plus every real one;
eigenvalues at zero (a free hinge at rest: a double root) are one rigid mode per independent
shape; relaxation eigenvalues of DOFs without inertia (a damped massless DOF) carry no kinetic
energy and are dropped. Modes are sorted by |s| (the undamped natural frequency of a lightly
damped mode). Shapes are scaled to x^H M x = 1 and turned in phase so that the dominant motion
is real and positive at the tip; kinds and labels come from the kinetic energy of the complex
shape, Re(conj(x) * (M x)) summed over the DOFs of each kind.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.linalg import lapack

from bladecli.errors import SelectionError, SolverError
from bladecli.model.assembly import Pattern
from bladecli.model.quadratic import QuadraticModel
from bladecli.results import KINDS, AeroResult, Mode, ModesResult
from bladecli.solvers import eigen, roundoff
from bladecli.solvers.eigen import (
    DENSE_MAX_DOF,
    MAX_BANDWIDTH,
    NU_RTOL,
    ExtendedMatrix,
)
from bladecli.solvers.roundoff import complex_roundoff_bounds, damping_ratio_bounds
from bladecli.units import per_rev, rad_s_to_hz

ARPACK_TOL = 1.0e-12
"""Relative accuracy asked of ARPACK when the pairs are not polished (fan-plot sweeps)."""

ARPACK_TOL_REFINED = 1.0e-9
"""Relative accuracy asked of ARPACK when every pair is then polished by Newton iteration."""

REAL_RTOL = 1.0e-9
"""An eigenvalue with |Im s| below this fraction of |s| is real (a non-oscillating mode): ARPACK
on a real operator gives real eigenvalues exactly real, and the refined ones stay within
round-off (~1e-15 |s|) of the axis."""

ZERO_RTOL = 1.0e-5
"""|s|^2 below this fraction of the normal-mode shift |sigma_n| is an exact 0 (a rigid mode),
as `bladecli.solvers.eigen.ZERO_RTOL` for omega^2."""

MASSLESS_RTOL = 1.0e-12
"""A (real) eigenvalue whose shape has a kinetic energy x^H M x below this fraction of
max(diag M) |x|^2 is the relaxation of DOFs without inertia, not a mode."""

TARGET_RTOL = 1.0e-11
"""Accuracy of a polished eigenvalue of a large model, relative to |s| (that of the refined
normal modes, `bladecli.solvers.eigen`; the extended residual's own round-off is 1e-13 to
1e-11 of |s| on the stiffest decks)."""

CONTRACTION_BOUND = 1.0e-2
"""Bound on the factor by which a Newton step reduces the eigenvalue's error. The steps are
solved with the double-precision LU of the nearly singular Q(s0): a mixed-precision iterative
refinement, each step removing a factor of about eps kappa (measured on the ElastoDyn-derived
NREL 5MW and IEA 22 MW decks at 40 elements and the Wright blade at 200: 2e-4 to 2e-3, e.g.
1e-7 -> 2e-10 -> 1e-13 of |s|). A step of size |ds| leaves at most |ds| times this: the polish
stops once that is below `TARGET_RTOL` |s|."""

SHIFT_RTOL = 1.0e-6
"""An eigenvalue within this fraction of |sigma| of the shift is not resolved: the shift, set by
the deck's stiffest terms (`_shift`), lies so far above the modes that every 1/(s - sigma) is
the same number (EA = 1e300 on the paper's blade: ten "modes" at -3.3e145 1/s, reported as
0 Hz)."""

DAMPING_SAFETY = 10.0
"""Margin on the first-order estimate mu_max |ds| of the error the damping products in double
leave after a Newton step (`_refine`): it was 3.3 times low on NREL 5MW at mu = 1e-3."""

UNFILTERED_RESTARTS = 30
"""ARPACK restarts allowed without the relaxation filter on a model that has relaxation points
(`solve_complex`): the unfiltered solve converges in 1 to 10 restarts when the points lie
beyond the modes asked (the filter would cost 1.6 times as much there: 127 applications of T
instead of 72 on the Wright blade with mu = 1e-4, whose -1/mu = -1e4 1/s is far above its modes),
and mostly never when they lie among them; then, or when the eigenvalues it found include
relaxation roots, the filtered solve follows."""

POLE_MERGE = 1.3
"""Relaxation accumulation points -1/mu within this factor of each other are filtered as one
(`relaxation_poles`): p of the other is then below 0.3, far below the modes' |p| > 1."""

RELAXATION_RTOL = 1.0e-2
"""A real eigenvalue s with |p(s)| below this (within about 1% of a relaxation point -1/mu of
the structural damping, `relaxation_poles`) is a relaxation root of an overdamped stiff mode,
not a mode: dropped, as the relaxation of massless DOFs is."""

MODAL_PAD = 6
"""Normal modes damped by ``structural_damping.modal`` beyond the modes asked for."""

PAD = 6
"""Modes solved beyond those asked (``blade modes``): the margin catches modes that cross the
last one and repeated pairs, as the normal modes' `bladecli.solvers.eigen` margin does."""


@dataclass(frozen=True)
class ComplexEigenSolution:
    """Raw complex eigenpairs on the free DOFs, ascending |s|.

    Attributes:
        s: (k,) eigenvalues, 1/s; Im s >= 0 (one of each conjugate pair).
        vectors: (n, k) right eigenvectors, x^H M x = 1.
        left: (n, k) left eigenvectors y (y^H Q(s) = 0, y^H Q'(s) x = 1) or None.
        solver: "dense" or "sparse".
        filtered: whether ARPACK iterated with the relaxation filter (`_transformed`).
    """

    s: np.ndarray
    vectors: np.ndarray
    left: np.ndarray | None
    solver: str
    filtered: bool = False


# ----------------------------------------------------------------------------------------------
# factorisations of Q(s)


class _Factor:
    """LU of Q(s) on the union pattern: banded LAPACK (real or complex), SuperLU for wide bands,
    or dense LAPACK; ``solve`` takes real or complex right-hand sides."""

    def __init__(self, pattern: Pattern | None, values: np.ndarray | None,
                 dense: np.ndarray | None = None) -> None:
        self.complex = np.iscomplexobj(values if dense is None else dense)
        self.kind = "dense" if dense is not None else (
            "band" if pattern.kl + pattern.ku <= MAX_BANDWIDTH else "splu")  # type: ignore[union-attr]
        try:
            if self.kind == "dense":
                self.lu = la.lu_factor(dense, check_finite=False)
            elif self.kind == "band":
                assert pattern is not None
                self.kl, self.ku = pattern.kl, pattern.ku
                dtype = complex if self.complex else float
                ab = np.zeros((2 * self.kl + self.ku + 1, pattern.n), dtype=dtype, order="F")
                ab.ravel(order="K")[pattern.band_index] = values
                trf = lapack.zgbtrf if self.complex else lapack.dgbtrf
                self.lub, self.piv, info = trf(ab, self.kl, self.ku, overwrite_ab=True)
                if info != 0:
                    raise SolverError(f"Q(s) is singular (LAPACK gbtrf info {info})")
            else:
                assert pattern is not None
                self.splu = spla.splu(pattern.csr(values).tocsc())
        except (RuntimeError, la.LinAlgError, ValueError) as exc:
            raise SolverError(f"factorisation of s^2 M + s B + K failed: {exc}") from exc

    def solve(self, b: np.ndarray, trans: bool = False) -> np.ndarray:
        """x with Q x = b (Q^T x = b with ``trans``; never the conjugate transpose)."""
        if not self.complex and np.iscomplexobj(b):
            return self.solve(b.real, trans) + 1j * self.solve(b.imag, trans)
        if self.kind == "dense":
            return la.lu_solve(self.lu, b, trans=int(trans), check_finite=False)
        if self.kind == "band":
            trs = lapack.zgbtrs if self.complex else lapack.dgbtrs
            x, _ = trs(self.lub, self.kl, self.ku, b.astype(complex if self.complex else float),
                       self.piv, trans=int(trans))
            return x
        return self.splu.solve(b, trans="T" if trans else "N")


class _LowRank:
    """Q(s) = Q0(s) + s U V^T (the modal damping) by the Woodbury identity."""

    def __init__(self, base: _Factor, s: complex, U: np.ndarray, V: np.ndarray) -> None:
        self.base, self.Us, self.V = base, s * U, V
        self._fwd = self._setup(self.Us, V, trans=False)
        self._bwd = self._setup(V, self.Us, trans=True)

    def _setup(self, P: np.ndarray, R: np.ndarray, trans: bool
               ) -> tuple[np.ndarray, np.ndarray]:
        Z = self.base.solve(P, trans)
        small = np.eye(P.shape[1]) + R.T @ Z
        return Z, la.lu_factor(small, check_finite=False)

    def solve(self, b: np.ndarray, trans: bool = False) -> np.ndarray:
        y = self.base.solve(b, trans)
        Z, small = self._bwd if trans else self._fwd
        R = self.Us if trans else self.V
        return y - Z @ la.lu_solve(small, R.T @ y, check_finite=False)


# ----------------------------------------------------------------------------------------------
# the problem at one speed


class _Problem:
    """K, B (sparse part), M and the low-rank modal damping U V^T at one rotor speed."""

    def __init__(self, pattern: Pattern, U: np.ndarray | None, V: np.ndarray | None,
                 dense: bool, rigid: bool = True, mu_max: float = 0.0,
                 K_ext: eigen.ExtendedSum | None = None) -> None:
        """Args: pattern: K (``k0``), B (``k2``) and M (``m``) on one pattern; rigid: whether
        the blade can have rigid (s = 0) modes (`bladecli.solvers.eigen.may_have_rigid_modes`:
        a cantilever cannot, and its lowest modes are never snapped to 0); mu_max: the
        largest stiffness-proportional damping coefficient in B, s (`residual`); K_ext: K for
        the residual in extended precision with the low parts of rigid strains'
        congruences (`eigen._extended_stiffness`), or None (K itself)."""
        self.pattern = pattern
        self.rigid = rigid
        self.mu_max = mu_max
        self.K, self.B, self.M = (pattern.csr(v) for v in (pattern.k0, pattern.k2, pattern.m))
        self.U, self.V = U, V
        self.n = pattern.n
        self.dense = dense
        self._ext: tuple[ExtendedMatrix | eigen.ExtendedSum, ExtendedMatrix | None,
                         ExtendedMatrix | None] | None = None
        self._K_ext = K_ext

    def values(self, s: complex) -> np.ndarray:
        """Q(s) (sparse part) on the pattern."""
        p = self.pattern
        if isinstance(s, complex) or np.iscomplexobj(s):
            out = p.m * complex(s * s)  # in place after the first product: one temporary
            out += complex(s) * p.k2
            out += p.k0
            return out
        return p.values(float(s), -float(s) ** 2)

    def factor(self, s: complex) -> _Factor | _LowRank:
        """The LU of Q(s), with the modal damping.

        Raises:
            SolverError: Q(s) overflows (a deck at the floating-point limit, e.g. a root damper
                of 1.8e308 N m s/rad: sigma c is infinite).
        """
        with np.errstate(over="ignore", invalid="ignore"):
            values = self.values(s)
        if not np.all(np.isfinite(values)):
            at = f"at s = {complex(s):.4g} 1/s" if np.isfinite(s) else "at the solver's shift"
            raise SolverError(
                f"s^2 M + s (G + C) + K overflows the floating-point range (about 1.8e308) {at}: "
                "the deck's values are too large for the complex modes (check the section "
                "stiffness, mass and inertia, root_dampers and physics.structural_damping for "
                "values near 1e308)")
        if self.dense:
            Q = self.pattern.csr(values).toarray()
            if self.U is not None:
                Q = Q + s * (self.U @ self.V.T)  # type: ignore[union-attr]
            return _Factor(None, None, Q)
        base = _Factor(self.pattern, values)
        if self.U is None:
            return base
        return _LowRank(base, s, self.U, self.V)  # type: ignore[arg-type]

    def damping_apply(self, x: np.ndarray) -> np.ndarray:
        """B x with the modal damping."""
        out = _real_product(self.B, x)
        if self.U is not None:
            out = out + self.U @ (self.V.T @ x)  # type: ignore[union-attr]
        return out

    def products(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B x with the modal damping, M x) in double, for `derivative` and `residual`."""
        return self.damping_apply(x), _real_product(self.M, x)

    def derivative(self, s: complex, x: np.ndarray,
                   products: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
        """Q'(s) x = (2 s M + B) x (``products``: B x, M x of `products`, if at hand)."""
        Bx, Mx = self.products(x) if products is None else products
        return (2.0 * s) * Mx + Bx

    def residual(self, s: complex, x: np.ndarray,
                 products: tuple[np.ndarray, np.ndarray] | None = None,
                 extended_damping: bool = False) -> np.ndarray:
        """Q(s) x, the stiff products accumulated in extended precision.

        K x in extended precision, the real and imaginary parts one after the other (two
        single-column products are 1.7 times faster than one of two columns). On large
        models M x is taken in double, as `bladecli.solvers.eigen` takes it, and so is B x
        unless ``extended_damping``: the Coriolis matrix and root dampers have no
        cancellation, but the structural damping C = diag(mu) D... has the stiff EA and GA
        terms times mu, and its double rounding is |s| mu times that of K x in double (the
        error of the unpolished eigenvalue, 1e-7 of |s| on the lowest modes of stiff blades;
        |s| mu is 5e-3 on NREL 5MW at mu = 1e-3: Newton's updates wandered at 1e-10 of |s|
        instead of contracting; `_refine` decides per mode). The products in
        double, s B x + s^2 M x, are added to K x in extended precision (they cancel K x's
        bending part), real and imaginary parts apart (complex extended arithmetic took half
        the residual's time). Small models take all three products in extended precision.
        ``products``: B x (with the modal damping) and M x of `products`, if at hand.
        """
        if self._ext is None:
            small = self.n <= DENSE_MAX_DOF
            self._ext = (ExtendedMatrix(self.K) if self._K_ext is None else self._K_ext,
                         ExtendedMatrix(self.B) if small else None,
                         ExtendedMatrix(self.M) if small else None)
        Ke, Be, Me = self._ext
        if Me is None:
            s = complex(s)
            Bx, Mx = self.products(x) if products is None else products
            re = Ke @ x.real
            im = Ke @ x.imag
            if extended_damping and Be is None:
                Be = ExtendedMatrix(self.B)
                self._ext = (Ke, Be, Me)
            if not extended_damping:
                d = s * Bx + (s * s) * Mx
            else:
                d = (s * s) * Mx
                if self.U is not None:
                    d = d + s * (self.U @ (self.V.T @ x))  # type: ignore[union-attr]
                b_re, b_im = Be @ x.real, Be @ x.imag
                sr, si = np.longdouble(s.real), np.longdouble(s.imag)
                re += sr * b_re - si * b_im
                im += sr * b_im + si * b_re
            re += d.real.astype(np.longdouble)
            im += d.imag.astype(np.longdouble)
            out = np.empty(x.shape, dtype=complex)
            out.real, out.imag = re, im
            return out

        def ext(E: ExtendedMatrix, x: np.ndarray) -> np.ndarray:
            return (E @ x.real).astype(np.clongdouble) + 1j * (E @ x.imag).astype(np.clongdouble)

        sl = np.clongdouble(s)
        r = ext(Ke, x) + sl * ext(Be, x) + sl * sl * ext(Me, x)
        if self.U is not None:
            r = r + sl * (self.U @ (self.V.T @ x))  # type: ignore[union-attr]
        return np.asarray(r, dtype=complex)


def real_view_apply(apply: Callable[[np.ndarray], np.ndarray], x: np.ndarray) -> np.ndarray:
    """A real linear map (a sparse product, a real banded solve) applied to complex x (n,) or
    (n, k) through its real view: the real and imaginary parts side by side as real columns,
    one call for both and no complex copy of the real matrix (scipy copies a real sparse
    matrix's values to complex on every product with a complex vector: 0.9 of 1.2 ms at 200
    elements)."""
    xs = np.ascontiguousarray(x, dtype=complex)
    view = xs.view(np.float64)
    out = np.ascontiguousarray(apply(view.reshape(-1, 2) if xs.ndim == 1 else view))
    return out.view(complex).ravel() if xs.ndim == 1 else out.view(complex)


def _real_product(A: sp.spmatrix, x: np.ndarray) -> np.ndarray:
    """A x for a real sparse A (`real_view_apply` for a complex x)."""
    if not np.iscomplexobj(x):
        return A @ x
    return real_view_apply(A.__matmul__, x)


def _shift(qm: QuadraticModel, K: sp.csr_matrix, omega: float) -> float:
    """The real shift sigma < 0, 1/s: the square root of the normal modes' (see module doc)."""
    return -float(np.sqrt(-eigen._shift(K, qm.model.M, omega)))


def _modal_factors(qm: QuadraticModel, omega: float, k: int
                   ) -> tuple[np.ndarray | None, np.ndarray | None]:
    """U, V with C_m = U V^T: the modal damping of the lowest k normal modes (module doc)."""
    ratios = qm.modal_damping
    if ratios is None or not any(r != 0.0 for r in ratios):
        return None, None
    model = qm.model
    k = min(k, _n_inertial(model.M))
    sol = eigen.solve(model, omega, k, left=True)
    X, Y = sol.vectors, sol.left
    assert Y is not None
    fractions = eigen.energy_fractions(X, model.M, eigen._kind_masks(model))
    zeta = np.array(ratios)[np.argmax(fractions, axis=0)]
    w = np.sqrt(np.maximum(sol.omega2, 0.0))
    M = model.M
    S = Y.T @ (M @ X)
    Sinv = np.linalg.inv(S)
    A = Sinv @ np.diag(2.0 * zeta * w) @ Sinv
    return (M @ X) @ A, M @ Y


def _n_inertial(M: sp.spmatrix) -> int:
    return int(np.count_nonzero(np.abs(M).sum(axis=1).A1 > 0.0))


def problem_at(qm: QuadraticModel, omega_rad_s: float, modal_count: int,
               method: str = "auto") -> _Problem:
    """The quadratic problem at a speed: K(Omega) (+ Ka), B = Omega G1 + C (+ Ca, + modal
    damping), M."""
    model = qm.model
    base, g1, c = qm.pattern
    w = float(omega_rad_s)
    # values beyond the floating-point range (a deck at its limits: Jx = 1.8e308 makes Omega G1
    # infinite) are reported by `_Problem.factor` as a SolverError, without numpy warnings
    with np.errstate(over="ignore", invalid="ignore"):
        at_speed = dataclasses.replace(base, k0=base.k0 + w * w * base.k2, k2=w * g1 + c)
        if qm.aero is not None:  # (in vacuum: exactly the arithmetic of the blade without air)
            ca, ka = qm.aero_values(w)
            at_speed = dataclasses.replace(at_speed, k0=at_speed.k0 + ka, k2=at_speed.k2 + ca)
    U, V = _modal_factors(qm, omega_rad_s, modal_count)
    dense = method == "dense" or (method == "auto" and model.n_dof <= DENSE_MAX_DOF)
    mu_max = max((abs(m) for m in model.spec.damping_mu or ()), default=0.0)
    # a rigid-strain model's residuals from its extended congruences (not with the air's Ka)
    K_ext = eigen._extended_stiffness(model, w) if qm.aero is None else None
    return _Problem(at_speed, U, V, dense, eigen.may_have_rigid_modes(model.spec), mu_max,
                    K_ext)


# ----------------------------------------------------------------------------------------------
# eigen-solution


def _operator(prob: _Problem, lu: _Factor | _LowRank, sigma: float
              ) -> Callable[[np.ndarray], np.ndarray]:
    """z -> T z of the shift-inverted first-order pencil (module doc).

    The right-hand side B a + M (b + sigma a) is one product of the n x 2n matrix [B, M]
    (formed once per solve) with (a, b + sigma a), and a real banded factor is applied by LAPACK
    directly: 0.40 ms per application at 200 elements where two products, the slices and the
    dtype conversions took 0.61 ms (ARPACK makes about a hundred per speed). (Forming
    [B + sigma M, M] instead rounds differently; at rest, where the torsion and axial modes of
    the Wright blade coincide, ARPACK then took 243 applications instead of 128.)
    """
    n = prob.n
    F = sp.hstack([prob.B, prob.M], format="csr")
    low_rank = prob.U is not None
    fast = isinstance(lu, _Factor) and lu.kind == "band" and not lu.complex

    def apply(z: np.ndarray) -> np.ndarray:
        w = z.copy()
        w[n:] += sigma * z[:n]
        rhs = F @ w
        if low_rank:
            rhs = rhs + prob.U @ (prob.V.T @ z[:n])  # type: ignore[union-attr]
        if fast:
            y1, _ = lapack.dgbtrs(lu.lub, lu.kl, lu.ku, rhs, lu.piv,  # type: ignore[union-attr]
                                  overwrite_b=True)
        else:
            y1 = lu.solve(rhs)
        out = np.empty((2 * n, *z.shape[1:]))
        np.negative(y1, out=out[:n])
        out[n:] = z[:n]
        out[n:] += sigma * out[:n]
        return out

    return apply


def relaxation_poles(qm: QuadraticModel) -> tuple[float, ...]:
    """The accumulation points -1/mu of the structural damping's relaxation roots, 1/s.

    With stiffness-proportional damping (``physics.structural_damping.mu``) every stiff mode
    (axial, shear: omega in the thousands of rad/s on a blade) is overdamped, and its slow root
    of s^2 + mu omega^2 s + omega^2 = 0 is s = -1/mu (1 + O(1 / (mu omega)^2)): hundreds of real
    eigenvalues within a fraction 1e-4 of -1/mu for each component's mu (-1000 1/s at
    mu = 1e-3 s, among the lowest modes of a helicopter blade). They are not vibration modes,
    and ARPACK cannot separate them (it did not converge in 300 restarts whenever the modes
    asked reached -1/mu). Components whose -1/mu lie within a factor `POLE_MERGE` of each
    other share one point (their geometric mean). Empty without ``mu`` damping.
    """
    mu = qm.model.spec.damping_mu
    if mu is None:
        return ()
    rates = sorted({1.0 / m for m in mu if m > 0.0 and np.isfinite(1.0 / m)})
    groups: list[list[float]] = []
    for r in rates:
        if groups and r <= POLE_MERGE * groups[-1][0]:
            groups[-1].append(r)
        else:
            groups.append([r])
    return tuple(-float(np.exp(np.mean(np.log(g)))) for g in groups)


def _filter_value(nu: np.ndarray, sigma: float, poles: tuple[float, ...]) -> np.ndarray:
    """p(nu) = prod (1 + (sigma - a) nu) over the poles a (`_transformed` filters with
    nu p(nu)); p = prod (s - a) / (s - sigma) vanishes at s = a and is 1 at s = infinity."""
    p = np.ones_like(nu)
    for a in poles:
        p = p * (1.0 + (sigma - a) * nu)
    return p


def _relaxation_roots(nu: np.ndarray, sigma: float, poles: tuple[float, ...]) -> np.ndarray:
    """True where nu's eigenvalue s = sigma + 1/nu is a relaxation root of the structural
    damping: real (`REAL_RTOL`) and within `RELAXATION_RTOL` of a pole (|p(nu)| below it)."""
    s = sigma + 1.0 / nu
    real = np.abs(s.imag) <= REAL_RTOL * np.abs(s)
    return real & (np.abs(_filter_value(nu, sigma, poles)) < RELAXATION_RTOL)


def _transformed(prob: _Problem, sigma: float, k: int, tol: float,
                 poles: tuple[float, ...] = (), maxiter: int = eigen.ARPACK_MAXITER
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The k largest |nu| of T and the x-parts of their vectors.

    With ``poles`` (`relaxation_poles`) ARPACK iterates with q(T) = T prod (I + (sigma - a) T)
    instead, which has T's eigenvectors and maps T's nu = 1/(s - sigma) to
    q = nu p(nu) = prod (s - a) / (s - sigma)^(1 + poles): the relaxation roots at s = a and
    the infinite eigenvalues to ~0 (the least dominant part of the spectrum), the modes to |q|
    falling with |s| (for s = i omega, one pole: sqrt(omega^2 + a^2) / (omega^2 + sigma^2),
    monotone; a heavily damped mode ranks a little lower than by |s|: the ``count`` asked come
    from the k = 2 (count + pad) found). (p(T) alone maps s = infinity to 1, where the modes
    above |a| gather too: ARPACK did not converge either.) One more application of T per pole.
    The nu of each Ritz vector z is its Rayleigh quotient z^H T z / z^H z (one block
    application).
    """
    n = prob.n
    lu = prob.factor(sigma)
    apply = _operator(prob, lu, sigma)
    if prob.dense:
        T = np.column_stack([apply(e) for e in np.eye(2 * n)])
        nu, Z = la.eig(T, check_finite=False)
        order = np.argsort(-np.abs(nu * _filter_value(nu, sigma, poles)), kind="stable")[:k]
        return nu[order], Z[:n, order]
    if poles:
        coefficients = [sigma - a for a in poles]

        def filtered(z: np.ndarray) -> np.ndarray:
            for c in coefficients:
                z = z + c * apply(z)
            return apply(z)

        op = spla.LinearOperator((2 * n, 2 * n), matvec=filtered, dtype=float)
    else:
        op = spla.LinearOperator((2 * n, 2 * n), matvec=apply, dtype=float)
    k = min(k, 2 * n - 2)
    # a fixed start: the same deck gives the same numbers on every run
    v0 = np.random.default_rng(20240915).standard_normal(2 * n)
    try:
        try:
            nu, Z = spla.eigs(op, k=k, which="LM", tol=tol, ncv=min(2 * n - 1, _ncv(k)),
                              v0=v0, maxiter=maxiter)
        except spla.ArpackNoConvergence as first:
            # once more on a Krylov basis twice as large, when the first basis had converged
            # some of the pairs (the nodal model of NREL 5MW with Coriolis forces at 1000
            # elements: its transformed spectrum clusters beyond the default basis of a few
            # modes asked); none converged: a deck beyond double precision, fail at once
            if len(first.eigenvalues) == 0 or n < RETRY_MIN_DOF:
                raise
            nu, Z = spla.eigs(op, k=k, which="LM", tol=tol,
                              ncv=min(2 * n - 1, 2 * _ncv(k) + 20), v0=v0,
                              maxiter=max(1, maxiter // RETRY_DIVISOR))
    except spla.ArpackNoConvergence:
        raise SolverError(
            f"ARPACK did not converge on the complex modes in {maxiter} restarts: "
            "the lowest modes are not separated to working precision (check the magnitudes of "
            "the deck's values)"
        ) from None
    except spla.ArpackError as exc:
        raise SolverError(f"ARPACK did not converge on the complex modes: {exc}") from exc
    if poles:
        TZ = apply(np.hstack([Z.real, Z.imag]))
        TZ = TZ[:, :k] + 1j * TZ[:, k:]
        nu = np.sum(np.conj(Z) * TZ, axis=0) / np.sum(np.abs(Z) ** 2, axis=0)
    return nu, Z[:n]


RETRY_MIN_DOF = 2000
"""Models below this many free DOFs (about 170 elements) fail at once, as before: the retry is
for fine meshes, whose transformed spectrum clusters beyond the default basis; on a small
model a failure is a deck beyond double precision (the fuzz tests' Jx = 9.2e18 on 40
elements, which the retry made iterate for 25 s)."""

RETRY_DIVISOR = 6
"""The retry on the larger Krylov basis gets 1/6 of the restarts: NREL 5MW with Coriolis forces
at 1000 elements converged within them; a deck beyond double precision (Jx = 9.2e18) fails in
seconds instead of iterating for half a minute."""


def _ncv(k: int) -> int:
    """Krylov basis of ARPACK for k eigenvalues: k + max(20, k/2). Measured on a 200-element
    blade (k = 32 and 52, six speeds): 72 to 116 operator applications every time, where the
    default 2k + 1 took 100 to 445 (restarts on the near-repeated pairs of the conjugate
    spectrum) and 4 times the time in the median."""
    return k + max(20, k // 2)


def _select(prob: _Problem, sigma: float, nu: np.ndarray, X: np.ndarray, count: int,
            poles: tuple[float, ...] = ()) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues s of the transformed ones: one per conjugate pair, rigid modes once each,
    no relaxation of massless DOFs or of the structural damping's stiff modes (real s within
    `RELAXATION_RTOL` of a pole of `relaxation_poles`); ascending |s|, at most ``count``."""
    finite = np.abs(nu) > NU_RTOL * np.max(np.abs(nu))
    s = sigma + 1.0 / nu[finite]
    X = X[:, finite]
    floor = np.sqrt(ZERO_RTOL) * abs(sigma)
    zero = (np.abs(s) <= floor) & prob.rigid
    real = ~zero & (np.abs(s.imag) <= REAL_RTOL * np.abs(s))
    s = np.where(real, s.real, s)
    keep = ~zero & (s.imag >= 0.0)
    if poles:
        keep &= ~_relaxation_roots(nu[finite], sigma, poles)
    M = prob.M
    md = float(M.diagonal().max()) or 1.0
    kinetic = np.real(np.sum(np.conj(X) * (M @ X), axis=0))
    keep &= kinetic > MASSLESS_RTOL * md * np.sum(np.abs(X) ** 2, axis=0)
    s_out, X_out = s[keep], X[:, keep]
    if np.any(zero):
        # a zero eigenvalue comes as a double (Jordan) root of the pencil: one mode per
        # independent real shape
        Z = np.hstack([X[:, zero].real, X[:, zero].imag])
        Z = Z[:, np.linalg.norm(Z, axis=0) > 0.0]
        U, sv, _ = np.linalg.svd(Z / np.linalg.norm(Z, axis=0), full_matrices=False)
        rank = int(np.sum(sv > 1e-6 * sv[0])) if sv.size else 0
        s_out = np.concatenate([np.zeros(rank), s_out])
        X_out = np.hstack([U[:, :rank].astype(complex), X_out])
    order = np.argsort(np.abs(s_out), kind="stable")[:count]
    return s_out[order], X_out[:, order]


def _separate_clusters(qm: QuadraticModel, s: np.ndarray, X: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Repeated eigenvalues (within `eigen.CLUSTER_RTOL`, e.g. a torsion and an axial mode of
    equal GJ/Jx and EA/m at rest, or the rigid flap and lag modes of an articulated blade at
    rest) come out as arbitrary combinations of their eigenspace: split it into shapes of one
    kind each, as `bladecli.solvers.eigen` does for normal modes, by the Hermitian
    eigenproblem of the kinetic energy weighted by kind. (Rigid modes left mixed made the
    complex fan plot of decks/paper-table1.yaml from 0 RPM pair them at MAC 0.5 and halve its
    first steps to no end: 25 s and an ambiguity note, 5 s without.)

    Returns:
        s (a cluster's eigenvalues replaced by their mean), X, and (k,) True on clustered
        columns (not polished: Newton needs a simple eigenvalue).
    """
    clustered = np.zeros(s.size, dtype=bool)
    M = qm.model.M
    masks = eigen._kind_masks(qm.model)
    w = sum((i + 1.0) * masks[k] for i, k in enumerate(KINDS))
    i = 0
    while i < s.size:
        j = i + 1
        while j < s.size and abs(s[j] - s[i]) <= eigen.CLUSTER_RTOL * max(abs(s[i]), 1e-300):
            j += 1
        if j - i > 1:
            Xc = X[:, i:j]
            MX = M @ Xc
            A = np.conj(Xc).T @ (w[:, None] * MX)
            B = np.conj(Xc).T @ MX
            try:
                _, C = la.eigh(0.5 * (A + np.conj(A).T), 0.5 * (B + np.conj(B).T))
            except la.LinAlgError as exc:
                # a "cluster" of eigenvalues at the shift itself (EA = 1e300 on a blade with
                # EI = 1e6: nothing is resolved in double precision), as the normal modes say
                raise SolverError(
                    f"LAPACK failed ({exc}): the complex eigenproblem cannot be solved to "
                    "working precision; check the magnitudes of the deck's values (lengths, "
                    "stiffnesses and masses many orders of magnitude apart?)") from None
            X[:, i:j] = Xc @ C
            s[i:j] = np.mean(s[i:j])
            clustered[i:j] = True
        i = j
    return s, X, clustered


def _kept(x0: np.ndarray, x: np.ndarray) -> bool:
    """Whether a polished vector is still the start's mode: MAC |x0^H x|^2 / (|x0|^2 |x|^2) at
    least `eigen.POLISH_MAC` (a pair polished beyond `eigen.POLISH_WINDOW`, as a stiff blade's
    unpolished modes are: `eigen._same_pair`)."""
    with np.errstate(over="ignore", invalid="ignore"):
        mac = abs(np.vdot(x0, x)) ** 2 / (np.vdot(x0, x0).real * np.vdot(x, x).real)
    return bool(np.isfinite(mac) and mac >= eigen.POLISH_MAC)


def _refine(prob: _Problem, s0: complex, x0: np.ndarray, left: bool, iterations: int = 4
            ) -> tuple[complex, np.ndarray, np.ndarray | None]:
    """Newton (chord) polish of one pair on Q(s) x = 0, x0^H x = 1, and its left vector.

    The first step is a full Newton step (the Jacobian is exact at s0), the later ones chord
    steps on the same LU; each removes a factor of about eps kappa(Q(s0)) of the error (the
    steps are solved in double precision: a mixed-precision iterative refinement). Large
    models stop once what a step leaves, |ds| `CONTRACTION_BOUND`, is below `TARGET_RTOL` |s|,
    or when the updates stop contracting (the round-off of the extended residual). With
    structural damping (mu) the residual's damping products are in double for the first step
    and in extended precision after it when their rounding matters (`_Problem.residual`): the
    double rounding of C x is |s| mu times that of K x, whose effect on the eigenvalue is the
    unpolished error, about the first step |ds|, so it leaves a relative error of about
    mu_max |ds| (measured on NREL 5MW at mu = 1e-3: 4.3e-10 where this said 1.3e-10); when
    `DAMPING_SAFETY` times that is above `TARGET_RTOL` the products become extended and one
    more step at least is taken. Small models iterate to the round-off of the extended
    residual (it costs microseconds).
    """
    lu = prob.factor(s0)
    v = x0 / np.vdot(x0, x0)
    x, s = x0.copy(), complex(s0)
    previous = np.inf
    thorough = prob.n <= DENSE_MAX_DOF
    extended_damping = False
    for it in range(iterations):
        # the residual's and the derivative's solves in one call
        products = prob.products(x)
        u, w = lu.solve(np.column_stack([prob.residual(s, x, products, extended_damping),
                                         prob.derivative(s, x, products)])).T
        vw = np.vdot(v, w)
        if vw == 0.0:
            break
        ds = (np.vdot(v, x) - np.vdot(v, u) - 1.0) / vw
        if not np.isfinite(ds) or abs(ds) > previous:
            break
        x = x - u - w * ds
        s += ds
        rate = abs(ds) / previous if np.isfinite(previous) else 1.0
        previous = abs(ds)
        # converged, or at the round-off of the extended residual (updates stagnate at 1e-13
        # to 1e-11 of |s| on stiff blades, as the normal modes' do)
        scale = max(abs(s), 1e-300)
        if abs(ds) <= 1e-13 * scale:
            break
        if thorough:
            continue
        if not extended_damping and DAMPING_SAFETY * prob.mu_max * abs(ds) > TARGET_RTOL:
            extended_damping = True  # the damping's rounding matters: extended from here on
            continue
        if abs(ds) * CONTRACTION_BOUND <= TARGET_RTOL * scale or (it > 0 and rate >= 0.5):
            break
    if abs(s - s0) > eigen.POLISH_WINDOW * max(abs(s0), 1e-300) and not _kept(x0, x):
        s, x = complex(s0), x0  # ran off to another eigenvalue
    y = None
    if left:
        # inverse iteration with the transposed LU: Q(s0) is within the ARPACK tolerance of
        # singular, so each step multiplies the error by |s - s0| / |s' - s0|
        # (a deck at the floating-point limit, a damper of 1e300, leaves no finite left vector:
        # None, and the mode has no round-off bound)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            w_ = np.conj(x)
            for _ in range(3):
                w_ = lu.solve(w_, trans=True)
                w_ = w_ / np.linalg.norm(w_)
            y = np.conj(w_)
            d = np.vdot(y, prob.derivative(s, x))
            y = y / np.conj(d) if d != 0.0 else y
        if not np.all(np.isfinite(y)):
            y = None
    return s, x, y


def solve_complex(
    qm: QuadraticModel,
    omega_rad_s: float,
    count: int = 10,
    *,
    method: str = "auto",
    refine: bool = True,
    left: bool = False,
    pad: int = PAD,
    relaxation_filter: bool | None = None,
) -> ComplexEigenSolution:
    """The ``count`` complex eigenpairs of lowest |s| at a rotor speed.

    Args:
        qm: the blade with its gyroscopic and damping matrices.
        omega_rad_s: rotor speed, rad/s (the speed of the steady state, for a model about one).
        count: number of modes.
        method: "auto", "dense" or "sparse".
        refine: polish every pair by Newton iteration with extended-precision residuals.
        left: also return the left eigenvectors (scaled y^H Q'(s) x = 1); needs ``refine``
            (they come from its factorisation; with ``refine=False`` one LU per pair is made).
        pad: modes solved beyond ``count`` (see `PAD`).
        relaxation_filter: with structural damping (`relaxation_poles`), whether ARPACK
            iterates with the relaxation filter: None tries without it first
            (`UNFILTERED_RESTARTS`), then with it; a sweep passes what the previous speed
            needed (``filtered`` of its solution).

    Returns:
        The eigenpairs, ascending |s|, x^H M x = 1.

    Raises:
        SolverError: a bad count or method, or a solver failure.
    """
    if count < 1:
        raise SolverError(f"the number of modes must be at least 1, got {count}")
    if method not in ("auto", "dense", "sparse"):
        raise SolverError(f"unknown eigen-solver method {method!r}; use auto, dense or sparse")
    model = qm.model
    n_mass = _n_inertial(model.M)
    if count > n_mass:
        # more modes than the model has: a usage error (exit 2), not a solver failure
        raise SelectionError(
            f"{count} modes asked but the model has only {n_mass} DOFs with inertia; "
            "use fewer modes (--count) or more elements"
        )
    pad = min(count + max(int(pad), 0), n_mass)
    dense = method == "dense" or (method == "auto" and model.n_dof <= DENSE_MAX_DOF)
    eigen.check_size(count, 2 * model.n_dof, 2 * pad, dense,
                     "unknowns of the first-order form (twice the free DOFs)")
    prob = problem_at(qm, omega_rad_s, count + MODAL_PAD, method)
    sigma = _shift(qm, prob.K, omega_rad_s)
    tol = ARPACK_TOL_REFINED if refine else ARPACK_TOL
    poles = relaxation_poles(qm)
    filtered = False
    if prob.dense or not poles:  # LAPACK orders the eigenvalues by the filter (no cost)
        nu, X = _transformed(prob, sigma, 2 * pad, tol, poles)
    elif relaxation_filter is False:
        nu, X = _transformed(prob, sigma, 2 * pad, tol)
    else:
        filtered = True
        if relaxation_filter is None:
            try:
                nu, X = _transformed(prob, sigma, 2 * pad, tol, (), UNFILTERED_RESTARTS)
                # relaxation roots among the eigenvalues found: the pole lies within the
                # modes' reach, and the modes asked may not all be among them (a fan plot of
                # the paper's blade at mu = 1e-3 found 8 of its 10 at 380 rpm): filter
                filtered = bool(np.any(_relaxation_roots(nu, sigma, poles)))
            except SolverError:
                pass
        if filtered:
            nu, X = _transformed(prob, sigma, 2 * pad, tol, poles)
    s, X = _select(prob, sigma, nu, X, count, poles)
    if s.size < count:
        # every eigenvalue found was discarded (infinite, massless or at the shift): a deck
        # with EA = 1e300 on 40 elements returned no mode at all, with exit 0
        raise SolverError(
            f"the complex modes are not resolved in double precision: {s.size} of the "
            f"{count} modes asked were found about the solver's shift {sigma:.4g} 1/s; check "
            "the magnitudes of the deck's values (lengths, stiffnesses and masses many orders "
            "of magnitude apart?)")
    if np.any(np.abs(s - sigma) <= SHIFT_RTOL * abs(sigma)):
        raise SolverError(
            f"the complex modes are not resolved in double precision: eigenvalues at the "
            f"solver's shift {sigma:.4g} 1/s, which the deck's stiffest terms put far above the "
            "modes; check the magnitudes of the deck's values (lengths, stiffnesses and masses "
            "many orders of magnitude apart?)")
    s, X, clustered = _separate_clusters(qm, s, X)
    # NaN until a left vector is found: a clustered pair has none (no round-off bound, never
    # a zero vector that reads as a bound of 0)
    Y = np.full_like(X, np.nan) if left else None
    if refine or left:
        for j in range(s.size):
            if s[j] == 0.0:
                if Y is not None:  # a rigid mode: its left vector solves K^T y = 0
                    Y[:, j] = _rigid_left(prob, X[:, j])
                continue
            if clustered[j]:  # a (numerically) repeated eigenvalue: kept as separated by kind
                continue  # (its left vectors: `_cluster_left`, below)
            sj, xj, yj = _refine(prob, complex(s[j]), X[:, j], left, 4 if refine else 0)
            s[j], X[:, j] = sj, xj
            if Y is not None:
                # no finite left vector: NaN (no round-off bound), never a zero that reads as one
                Y[:, j] = yj if yj is not None else np.nan
    if Y is not None:
        _cluster_left(prob, s, X, Y, clustered)
    M = model.M
    # (a shape at the floating-point limit, a damper of 1e300 on a coarse mesh of the error
    # estimate, normalises to 0 or NaN without warnings; it then has no partner)
    with np.errstate(over="ignore", invalid="ignore"):
        norms = np.sqrt(np.abs(np.real(np.sum(np.conj(X) * (M @ X), axis=0))))
        X = X / np.where(norms > 0, norms, 1.0)
    if Y is not None:
        with np.errstate(over="ignore", invalid="ignore"):
            Y = Y * np.where(norms > 0, norms, 1.0)  # keeps y^H Q'(s) x = 1
    return ComplexEigenSolution(s=s, vectors=X, left=Y, solver="dense" if prob.dense else "sparse",
                                filtered=filtered)


def polished_with_left(qm: QuadraticModel, omega_rad_s: float, sol: ComplexEigenSolution,
                       method: str = "auto", count: int | None = None) -> ComplexEigenSolution:
    """The pairs of an unpolished solution (a fan-plot sweep's) polished by Newton (`_refine`,
    on the LU the left vector needs anyway) with their left vectors (scaled
    y^H Q'(s) x = 1), as `solve_complex` with ``refine`` and ``left``: the eigenvalues are then
    those of the stored matrices to their round-off, which `roundoff.complex_roundoff_bounds`
    bounds (unpolished, the sweep's lightly damped modes had damping ratios of -1.6e-8 from
    the continuation's tolerance, where the polished ones are 1e-30 on decks/paper-table1.yaml
    with Coriolis forces). A repeated eigenvalue (a cluster within `eigen.CLUSTER_RTOL`) is
    not polished and has no left vector (NaN), as in `solve_complex`; so are the pairs beyond
    the lowest ``count`` (None: all), which cost an LU each."""
    prob = problem_at(qm, omega_rad_s, sol.s.size + MODAL_PAD, method)
    s, X = sol.s.copy(), sol.vectors.copy()
    Y = np.full_like(X, np.nan)
    near = np.abs(np.diff(s)) <= eigen.CLUSTER_RTOL * np.maximum(np.abs(s[1:]), 1e-300)
    clustered = np.zeros(s.size, dtype=bool)
    clustered[1:] |= near
    clustered[:-1] |= near
    wanted = s.size if count is None else min(count, s.size)
    for j in range(wanted):
        if s[j] == 0.0:
            Y[:, j] = _rigid_left(prob, X[:, j])
            continue
        if clustered[j]:
            continue
        sj, xj, yj = _refine(prob, complex(s[j]), X[:, j], True)
        s[j] = sj
        with np.errstate(over="ignore", invalid="ignore"):
            norm = np.sqrt(abs(np.real(np.vdot(xj, prob.M @ xj))))
        if norm > 0.0 and np.isfinite(norm):
            xj, yj = xj / norm, None if yj is None else yj * norm  # keeps y^H Q'(s) x = 1
        X[:, j] = xj
        if yj is not None:
            Y[:, j] = yj
    clustered[wanted:] = False
    _cluster_left(prob, s, X, Y, clustered)
    return dataclasses.replace(sol, s=s, vectors=X, left=Y)


def cluster_ids(s: np.ndarray) -> np.ndarray:
    """(modes,) one id per run of (numerically) repeated eigenvalues: neighbours in ``s``
    within `eigen.CLUSTER_RTOL` of each other share it (`_separate_clusters`' rule)."""
    return roundoff.cluster_ids(np.asarray(s, dtype=complex), eigen.CLUSTER_RTOL)


def _cluster_left(prob: _Problem, s: np.ndarray, X: np.ndarray, Y: np.ndarray,
                  clustered: np.ndarray) -> None:
    """Left vectors of every cluster of repeated eigenvalues, in place in ``Y``.

    A semisimple eigenvalue of multiplicity k has a k-dimensional left eigenspace, with no
    vector of its own per mode. Block inverse iteration on Q(sigma)^H, sigma 1e-4 |s| off the
    cluster (the cluster's eigenvalues lie within `eigen.CLUSTER_RTOL` = 1e-6 of each other:
    each step removes the other modes by their distance over 1e-4 |s|), gives a basis W; the
    dual basis Y = W A^-H, A = W^H Q'(s) X, has Y^H Q'(s) X = I, the scaling the first-order
    perturbation of the cluster, ds in eig(-Y^H dQ X), needs
    (`roundoff.complex_roundoff_bounds` bounds it with the cross terms). Left as NaN (no
    round-off bound) where the iteration or A is singular.
    """
    ids = cluster_ids(s)
    for c in np.unique(ids[clustered]):
        cols = np.flatnonzero((ids == c) & clustered)
        if cols.size < 2 or s[cols[0]] == 0.0:
            continue  # a zero cluster keeps its rigid left vectors (`_rigid_left`)
        sc = complex(np.mean(s[cols]))
        Xc = X[:, cols]
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            try:
                lu = prob.factor(sc + 1e-4 * abs(sc) * np.exp(0.25j * np.pi))
                W = np.conj(Xc).copy()
                for _ in range(3):
                    W, _r = la.qr(lu.solve(W, trans=True), mode="economic")
                Wl = np.conj(W)  # Q(sigma)^H Wl = conj(Q(sigma)^T W): the left iterates
                A = np.conj(Wl).T @ np.stack(
                    [prob.derivative(sc, Xc[:, i]) for i in range(cols.size)], axis=1)
                Yc = Wl @ np.conj(la.inv(A)).T
            except (SolverError, la.LinAlgError, ValueError):
                continue
        if np.all(np.isfinite(Yc)):
            Y[:, cols] = Yc


def _rigid_left(prob: _Problem, x: np.ndarray) -> np.ndarray:
    """Left vector of a zero eigenvalue: K^T y = 0 by inverse iteration (scaled y^H B x = 1
    when that product is not zero)."""
    lu = prob.factor(_tiny_shift(prob))
    # (shapes at the floating-point limit, a mass of 1e-300 mass-normalised, overflow here:
    # NaN, and the mode has no round-off bound, without numpy warnings)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        w = x.copy()
        for _ in range(3):
            w = lu.solve(w, trans=True)
            w = w / np.linalg.norm(w)
        y = np.conj(w)
        d = np.vdot(y, prob.derivative(0.0, x))
        out = y / np.conj(d) if abs(d) > 1e-300 else y
    return out if np.all(np.isfinite(out)) else np.full_like(out, np.nan)


def _tiny_shift(prob: _Problem) -> float:
    """A real shift at 1e-8 of the stiffest DOF's frequency: Q of it is K made regular."""
    kd = np.abs(prob.K.diagonal())
    return -1e-8 * float(np.sqrt(kd.max() / max(prob.M.diagonal().max(), 1e-300)))


# ----------------------------------------------------------------------------------------------
# modes


def complex_energy_fractions(x: np.ndarray, M: sp.spmatrix, masks: dict[str, np.ndarray]
                             ) -> np.ndarray:
    """Kinetic-energy fractions (flap, lag, torsion, axial) of complex vectors.

    The time-averaged kinetic energy of the motion Re(x e^{s t}) per DOF is proportional to
    Re(conj(x) * (M x)); the fractions are its sums over the DOFs of each kind.

    Args:
        x: (n, k) complex vectors. M: (n, n) mass. masks: 0/1 masks of the kinds.

    Returns:
        (4, k) fractions, summing to 1.
    """
    e = np.real(np.conj(x) * (M @ x))
    total = e.sum(axis=0)
    parts = np.array([masks[k] @ e for k in KINDS])
    return parts / np.where(total == 0.0, 1.0, total)


def _orient_complex(shape: np.ndarray, kind: str) -> np.ndarray:
    """Phase (and sign) of a complex shape: the dominant motion real and positive at the tip
    (or at its largest value), as `bladecli.solvers.eigen._orient` for real shapes."""
    dof = eigen._TIP_DOF[kind]
    comp = shape[:, list(eigen._KIND_DOFS[kind])]
    ref = shape[-1, dof]
    if abs(ref) <= 1e-8 * max(float(np.max(np.abs(comp))), 1e-300):
        flat = comp.ravel()
        ref = flat[int(np.argmax(np.abs(flat)))]
    if abs(ref) == 0.0:
        return shape
    return shape * (abs(ref) / ref)


def modes_of(qm: QuadraticModel, sol: ComplexEigenSolution, omega: float) -> ModesResult:
    """The complex modes of a solution as a `ModesResult` (labels, kinds, shapes)."""
    model = qm.model
    masks = eigen._kind_masks(model)
    fractions = complex_energy_fractions(sol.vectors, model.M, masks)
    zeta_bound = None
    if sol.left is not None:
        # the round-off bound of every damping ratio (`roundoff.damping_ratio_bounds`)
        rho = complex_roundoff_bounds(qm.stiffness(omega), model.M, qm.damping(omega),
                                      sol.vectors, sol.left, sol.s, cluster_ids(sol.s))
        # a pair without a finite left vector (not polished) has no bound, not an infinite one
        rho[~np.all(np.isfinite(sol.left), axis=0)] = np.nan
        zeta_bound = damping_ratio_bounds(sol.s, rho)
    out: list[Mode] = []
    for j, (energy, label) in enumerate(eigen.labelled_energies(fractions)):
        kind = energy.dominant
        s = complex(sol.s[j])
        wd = abs(s.imag)
        full = _orient_complex(model.expand(sol.vectors[:, j]), kind)
        shape, shape_imag = full.real.copy(), full.imag.copy()
        shape.setflags(write=False)
        shape_imag.setflags(write=False)
        out.append(Mode(
            index=j + 1,
            label=label,
            kind=kind,
            omega_rad_s=wd,
            frequency_hz=rad_s_to_hz(wd),
            frequency_per_rev=per_rev(wd, omega),
            omega_squared=wd * wd,
            energy=energy,
            shape=shape,
            eigenvalue=s,
            damping_ratio=-s.real / abs(s) if s != 0.0 else 0.0,
            shape_imag=shape_imag,
            damping_bound=None if zeta_bound is None else float(zeta_bound[j]),
        ))
    result = eigen.modes_result(model, omega, sol.solver, out)
    state = qm.aero_state(omega)
    if state is None:
        return result
    spec_aero = qm.aero.spec.aero  # type: ignore[union-attr]
    inflow = ("momentum" if state.kind == "hover" and spec_aero.inflow_ratio is None
              else "given" if state.kind == "hover" else spec_aero.induction)
    return dataclasses.replace(result, aero=AeroResult(
        state.kind, inflow, state.inflow_ratio, state.thrust_n, state.ct, state.lock_number,
        state.iterations, state.power_w))


def complex_modes(
    qm: QuadraticModel,
    rpm: float | None = None,
    count: int = 10,
    *,
    method: str = "auto",
    refine: bool = True,
) -> ModesResult:
    """Complex modes of the rotating blade with Coriolis forces and damping, labelled.

    Args:
        qm: the blade with its gyroscopic and damping matrices.
        rpm: rotor speed, rev/min; default the deck's nominal speed.
        count: number of modes.
        method: "auto", "dense" or "sparse".
        refine: Newton-polish every pair (see `solve_complex`); polished modes carry the
            round-off bound of their damping ratios (``damping_bound``).

    Returns:
        The modes in ascending |s|: ``eigenvalue`` s, ``damping_ratio`` -Re s/|s|, the damped
        frequency |Im s| in ``omega_rad_s``, ``frequency_hz`` and ``frequency_per_rev``, the
        real and imaginary parts of the shape.
    """
    rpm = qm.model.spec.rpm if rpm is None else float(rpm)
    if rpm < 0:
        raise SolverError(f"the rotor speed must be >= 0 rpm, got {rpm}")
    omega = rpm * 2.0 * np.pi / 60.0
    # polished pairs come with their left vectors (three more solves on the polish's LU):
    # the round-off bound of every damping ratio (`modes_of`)
    sol = solve_complex(qm, omega, count, method=method, refine=refine, left=refine)
    return modes_of(qm, sol, omega)
