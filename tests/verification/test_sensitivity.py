"""Eigenvalue and eigenvector derivatives (paper eq. 35-37) and their physical checks.

Glossary: lambda = omega^2 eigenvalue, x right and y left eigenvector (K is not symmetric),
p a section property changed over a span range, normalised sensitivity (p_ref/omega) d omega/dp,
U_b the bending strain energy of a mass-normalised mode.

Truths, tolerances and why:

* central finite differences of full re-assemblies and re-solves (fourth-order stencil, step
  1e-3 p_ref, 1e-2 for the very stiff EA, GA): relative 1e-5 for every entry whose normalised
  value is above 1e-2; below that, absolute 1e-7 in normalised units (the finite difference
  cannot resolve less: the re-solved eigenvalues carry a relative error of ~1e-11, which the
  step turns into ~1e-8 of normalised sensitivity);
* eq. 37 against the left-eigenvector formula: two independent computations (a bordered solve
  against a transposed eigenproblem), relative 1e-8;
* closed forms: a non-rotating uniform cantilever has omega^2 proportional to EI/m, so the
  normalised sensitivities are +1/2 to EI and -1/2 to m (the shear share EI/(GA L^2) ~ 1e-7 is
  the only departure, and EIy + GAz give 1/2 together); scaling every stiffness and every mass
  by one factor leaves omega unchanged (dimensional analysis), so their normalised sensitivities
  sum to zero; both sums to within the rounding of their terms, eps |y|^T |p dK/dp| |x| /
  |y^T M x| summed over p (`_sum_rounding`);
* eigenvector derivatives against finite differences: within the difference's own truncation
  and round-off, both estimated from the re-solved samples (`_difference_and_error`);
* strain energy: d(omega^2)/dEIy = U_b / EIy with U_b the Gauss-point bending energy of the
  mode; the finite-volume stiffness is not a Galerkin projection, so the two differ by the
  discretisation error, which must fall at second order with the mesh.
"""

from __future__ import annotations

import numpy as np
import pytest

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.errors import SelectionError, SolverError
from bladecli.model.assembly import assemble
from bladecli.model.beam import strain_operator
from bladecli.model.derivatives import Parameter, matrix_derivatives, reference_value
from bladecli.model.spec import uniform_spec
from bladecli.solvers.eigen import modes, solve
from bladecli.solvers.sensitivity import (
    eigen_derivatives,
    frequency_sensitivities,
    select_modes,
)
from tests.unit.sensitivity_helpers import (
    PARTIAL,
    omega2_fd,
    perturbed_model,
    polish_limit,
    rich_blade,
    step,
)

PARAMS = ("m", "Jx", "Jy", "Jz", "EA", "GAy", "GAz", "GJ", "EIy", "EIz", "D45", "D16",
          f"m@{PARTIAL[0]}:{PARTIAL[1]}", "Jx@0.05:0.3", f"EIy@{PARTIAL[0]}:{PARTIAL[1]}",
          "GJ@0.6:1", "D45@0.1:0.5")
COUNT = 6
POLISH_STOP = 1e-12
"""Above `eigen.DENSE_MAX_DOF` DOFs the Newton polish stops once its eigenvalue update is below
this fraction of omega^2 (`eigen._refine`), which bounds the error it leaves (the chord steps
contract)."""


@pytest.fixture(scope="module")
def rich():
    model = assemble(rich_blade(elements=10))
    return model, frequency_sensitivities(model, PARAMS, count=COUNT)


@pytest.mark.parametrize("text", PARAMS)
def test_eigenvalue_derivatives_match_finite_differences_of_resolves(rich, text: str) -> None:
    model, res = rich
    p = Parameter.parse(text)
    h = step(model.spec, p, 1e-2 if p.name in ("EA", "GAy", "GAz") else 1e-3)
    fd = omega2_fd(model, p, h, COUNT)
    j = res.parameters.index(p.label)
    an = res.matrix("d_omega2_dp")[:, j]
    lam = np.array([m.omega_squared for m in res.modes])
    ref = res.entries[j].reference_value
    normalised = an * ref / lam
    error = np.abs(fd[[m.index - 1 for m in res.modes]] - an) * ref / lam
    tol = 1e-5 * np.maximum(np.abs(normalised), 1e-2)
    assert np.all(error <= tol), (error, normalised)


def test_bordered_system_agrees_with_left_eigenvector_formula(rich) -> None:
    model, res = rich
    left = frequency_sensitivities(model, PARAMS, count=COUNT, method="left")
    a, b = res.matrix("d_omega2_dp"), left.matrix("d_omega2_dp")
    scale = np.abs(a).max(axis=1, keepdims=True)
    assert np.all(np.abs(a - b) <= 1e-8 * scale)
    big = np.abs(a) > 1e-3 * scale
    assert np.all(np.abs(a - b)[big] <= 1e-8 * np.abs(a)[big])


def test_left_and_right_eigenvectors_differ() -> None:
    """K is not symmetric: using x for y would be wrong (the test blade makes it matter)."""
    model = assemble(rich_blade(elements=10))
    K = model.stiffness(2 * np.pi * 6.0).toarray()
    assert np.abs(K - K.T).max() > 1e-6 * np.abs(K).max()


SAMPLES = 5
"""Re-solves at p + k h for k = -SAMPLES..SAMPLES in the eigenvector check."""

COVERAGE = 10.0
"""Multiple of the round-off estimate allowed (see `_difference_and_error`)."""


def _difference_and_error(v: dict[int, np.ndarray], h: float) -> tuple[np.ndarray, float]:
    """Fourth-order central difference of samples v[k] = v(p + k h), |k| <= SAMPLES, and an
    estimate of its error in norm, both from the samples themselves.

    Truncation: the stencil's error is C h^4, so the same stencil at 2h (from k = +-2, +-4)
    differs from it by 15 C h^4 (Richardson): T = |D(2h) - D(h)| / 15.
    Round-off: every re-solved vector carries an error that is not smooth in p (rounding in the
    assembly and in the solver, the latter depending on the BLAS kernel and threads); with
    sigma^2 its mean square norm, the stencil (-1, 8, -8, 1) / 12 h carries sqrt(130) sigma /
    (12 h) of it. A fourth difference of the samples is h^4 times the fourth derivative plus
    noise of mean square 70 sigma^2 (the squared weights 1, 4, 6, 4, 1), so the mean square of
    the 2 SAMPLES - 3 fourth differences estimates 70 sigma^2 (from above: their smooth part is
    included), and R = sqrt(130) sigma / (12 h).
    Allowed: T + COVERAGE R. The noise of these eigenvectors lies along one direction (93 to
    99% of its square in one singular vector, measured on 61 samples), the worst case for
    such an estimate (the ratio of the stencil's noise to R is then Student-like, with few
    degrees of freedom): for Gaussian noise along one direction and 11 samples it exceeds
    10 R with probability 5e-6 (Monte Carlo, 5e6 draws), 1.6e-4 for the 30 checks. A single
    outlying sample at k = +-1 gives 1.9 R.
    """

    def stencil(s: int) -> np.ndarray:
        return (-v[2 * s] + 8 * v[s] - 8 * v[-s] + v[-2 * s]) / (12 * s * h)

    fd = stencil(1)
    truncation = float(np.linalg.norm(stencil(2) - fd)) / 15.0
    fourth = [v[c - 2] - 4 * v[c - 1] + 6 * v[c] - 4 * v[c + 1] + v[c + 2]
              for c in range(2 - SAMPLES, SAMPLES - 1)]
    sigma = np.sqrt(np.mean([float(d @ d) for d in fourth]) / 70.0)
    roundoff = np.sqrt(130.0) / 12.0 * sigma / h
    return fd, truncation + COVERAGE * roundoff


def test_eigenvector_derivatives_match_finite_differences() -> None:
    """Eq. 37 with x^T x = 1 (eq. 36): the finite difference of the unit eigenvector, with the
    sign of each perturbed vector aligned to the unperturbed one, within the difference's own
    error estimate (truncation and round-off, `_difference_and_error`). The analytic side is
    one bordered solve, ~1e-12 relative, below that estimate. The estimate must itself be
    below 1e-3 of |dx/dp|, or the comparison would prove nothing."""
    model = assemble(rich_blade(elements=8))
    params = [Parameter(n) for n in ("m", "EIy", "GJ", "D45")] + [Parameter("Jx", *PARTIAL)]
    r = modes(model, count=COUNT + 1)
    chosen = r.modes[:COUNT]
    derivs = [matrix_derivatives(model, p) for p in params]
    eds = eigen_derivatives(model, r, chosen, derivs)
    for j, p in enumerate(params):
        h = step(model.spec, p, 1e-3)
        vecs = {}
        for k in range(-SAMPLES, SAMPLES + 1):
            mk = modes(perturbed_model(model, p, k * h), count=COUNT)
            X = model.coordinates(np.array([m.shape.ravel()[model.free] for m in mk.modes]).T)
            vecs[k] = X / np.linalg.norm(X, axis=0)
        for i, ed in enumerate(eds):
            v = {k: X[:, i] * np.sign(X[:, i] @ ed.x) for k, X in vecs.items()}
            fd, allowed = _difference_and_error(v, h)
            dx = ed.dx_dp[j]
            assert allowed <= 1e-3 * np.linalg.norm(dx), (p.label, ed.label, allowed)
            assert np.linalg.norm(fd - dx) <= allowed, (p.label, ed.label)
            assert abs(ed.x @ dx) <= 1e-10 * np.linalg.norm(dx)
            assert np.linalg.norm(ed.x) == pytest.approx(1.0)


def _cantilever(rpm: float = 0.0, elements: int = 20, GA: float = 1e10):
    # Jy = Jz = 0: no rotary inertia, so m is the only inertia of flap and lag
    spec = uniform_spec(length=5.0, m=10.0, EIy=1e5, EIz=1e6, GJ=1e5, EA=GA, GA=GA, Jx=1e-6,
                        Jy=0.0, Jz=0.0, rpm=rpm, elements=elements)
    return assemble(spec)


def _sum_rounding(model, values: dict[str, float], count: int) -> np.ndarray:
    """(count,) bound on the rounding of sum_p p d(omega^2)/dp over ``values`` (p by name),
    (rad/s)^2, for the ``count`` lowest modes at the deck's speed.

    A sensitivity is fixed by the products (dK/dp) x and (dM/dp) x, whose double-precision
    rounding, eps |dK/dp| |x| (and |omega^2| eps |dM/dp| |x|), moves
    y^T (dK/dp - omega^2 dM/dp) x / (y^T M x) by at most eps |y|^T (|dK/dp| + |omega^2|
    |dM/dp|) |x| / |y^T M x| (condition x eps of the eigenvalue derivative). Summed over the
    parameters, each weighted by |p|. The errors of the computed x and y cancel in these sums
    to first order: the sum is y^T (K - omega^2 M) x / (y^T M x), which vanishes for the
    polished pair. Large for the slowest bending modes: there the stiff EA and
    GA terms cancel in the products.
    """
    omega = model.spec.rpm * np.pi / 30.0
    sol = solve(model, omega, count, left=True)
    assert sol.left is not None
    X, Y = np.abs(sol.vectors), np.abs(sol.left)
    total = np.zeros(count)
    for name, value in values.items():
        d = matrix_derivatives(model, Parameter.parse(name))
        total += abs(value) * (np.sum(Y * (abs(d.dK(omega)) @ X), axis=0)
                               + np.abs(sol.omega2) * np.sum(Y * (abs(d.dM) @ X), axis=0))
    scale = np.abs(np.sum(sol.left * (model.M @ sol.vectors), axis=0))
    return np.finfo(float).eps * total / scale


def test_non_rotating_uniform_cantilever_gives_plus_and_minus_one_half() -> None:
    """Closed form: omega^2 = (beta_n L)^4 EI / (m L^4), so (EI/omega) d omega/dEI = 1/2 and
    (m/omega) d omega/dm = -1/2 (Euler-Bernoulli, no rotary inertia)."""
    stiffness = ["EA", "GAy", "GAz", "GJ", "EIy", "EIz"]
    model = _cantilever()
    res = frequency_sensitivities(model, [*stiffness, "m"], count=6)
    ref = {p: reference_value(model.spec, Parameter(p))[0] for p in stiffness}
    rounding = _sum_rounding(model, ref, 6)
    for mode in res.modes:
        if mode.kind not in ("flap", "lag"):
            continue
        ei = "EIy" if mode.kind == "flap" else "EIz"
        # the departure is the Timoshenko shear share, ~ (beta L)^2 EI / (GA L^2) < 1e-4 here
        assert res.entry(mode.label, ei).normalized == pytest.approx(0.5, abs=1e-4)
        # every stiffness term together: exactly 1/2 (K is homogeneous of degree 1 in them),
        # up to the rounding of the terms (`_sum_rounding`, over 2 omega^2 in normalised
        # units: 1.7e-7 for 1F, where GA's terms cancel most)
        total = sum(res.entry(mode.label, p).normalized for p in stiffness)
        allowed = rounding[mode.index - 1] / (2.0 * mode.omega_rad_s**2)
        assert abs(total - 0.5) <= allowed, (mode.label, total - 0.5, allowed)
        assert res.entry(mode.label, "m").normalized == pytest.approx(-0.5, abs=1e-10)


def test_scaling_every_stiffness_and_mass_leaves_the_frequencies() -> None:
    """Dimensional analysis: K(c D, c m, c J) = c K and M = c M, so the sum over every
    stiffness term and every inertia of p d omega/dp is 0 (uniform rotating twisted blade with
    cg offsets and couplings; no point mass or root spring, which are not parameters)."""
    spec = rich_blade(elements=8, point_mass=False, springs=False, uniform=True)
    model = assemble(spec)
    diag = ["EA", "GAy", "GAz", "GJ", "EIy", "EIz"]
    couplings = ["D45", "D16", "D24"]
    inertia = ["m", "Jx", "Jy", "Jz"]
    res = frequency_sensitivities(model, diag + couplings + inertia, count=6)
    D = spec.sections.D[0]
    value = {n: float(D[i, i]) for i, n in enumerate(diag)}
    value.update({"D45": D[3, 4], "D16": D[0, 5], "D24": D[1, 3]})
    value.update({n: float(getattr(spec.sections, n)[0]) for n in inertia})
    # within the rounding of the terms (`_sum_rounding`; d omega = d(omega^2) / (2 omega)):
    # from 1.5e-9 omega for 1L, where the stiff terms cancel most, to 5e-13 omega for 1T
    rounding = _sum_rounding(model, value, 6)
    for mode in res.modes:
        total = sum(value[p] * res.entry(mode.label, p).d_omega_dp for p in value)
        allowed = rounding[mode.index - 1] / (2.0 * mode.omega_rad_s)
        assert abs(total) <= allowed, (mode.label, total, allowed)


def test_span_ranges_add_up_to_the_whole_blade() -> None:
    """The derivatives are linear in the indicator: [0, a] + [a, b] + [b, 1] = [0, 1]."""
    model = assemble(rich_blade(elements=8))
    a, b = PARTIAL
    for name in ("m", "EIy", "Jz", "D45"):
        parts = [name, f"{name}@0:{a}", f"{name}@{a}:{b}", f"{name}@{b}:1"]
        res = frequency_sensitivities(model, parts, count=5)
        d = res.matrix("d_omega2_dp")
        np.testing.assert_allclose(d[:, 1:].sum(axis=1), d[:, 0], rtol=1e-9,
                                   atol=1e-12 * np.abs(d).max())


def _bending_energy(model, mode) -> float:
    """U_b = sum_e sum_k (le/2) EIy kappa_y(xi_k)^2 of a mass-normalised mode (uniform EIy)."""
    EIy = float(model.spec.sections.D[0, 4, 4])
    energy = 0.0
    for c in model.mesh.connectivity:
        le = model.mesh.x[c[2]] - model.mesh.x[c[0]]
        q = mode.shape[c].ravel()
        for k in range(2):
            energy += 0.5 * le * EIy * float(strain_operator(le, k)[4] @ q) ** 2
    return energy


@pytest.mark.parametrize("rpm", [0.0, 300.0])
def test_flap_eigenvalue_derivative_is_the_bending_energy_share(rpm: float) -> None:
    """d(omega^2)/dEIy = U_b / EIy: positive, and the share U_b/omega^2 of the mode's stiffness
    (less than 1 when rotating: the centrifugal stiffness holds the rest)."""
    errors = {}
    for ne in (10, 20):
        model = _cantilever(rpm=rpm, elements=ne)
        res = frequency_sensitivities(model, ["EIy"], count=6)
        errors[ne] = []
        for mode in [m for m in res.modes if m.kind == "flap"][:3]:
            d = res.entry(mode.label, "EIy").d_omega2_dp
            u_b = _bending_energy(model, mode)
            assert d > 0.0
            assert d * 1e5 <= mode.omega_squared * (1.0 + 1e-9)
            errors[ne].append(abs(d * 1e5 / u_b - 1.0))
        assert max(errors[ne]) < (6e-3 if ne == 10 else 2e-3)
    # discretisation error: second order in the element size
    assert all(e20 < e10 / 3.0 for e10, e20 in zip(errors[10], errors[20], strict=True)
               if e10 > 1e-6)


def test_physical_signs_on_the_paper_blade() -> None:
    model = assemble(to_spec(load_deck("decks/paper-table1.yaml")))
    res = frequency_sensitivities(model, ["m", "EIy", "Jx", "GJ", "D45"], ["2F", "3F", "1T"])
    for label in ("2F", "3F"):
        assert res.entry(label, "EIy").d_omega_dp > 0 > res.entry(label, "m").d_omega_dp
    assert res.entry("1T", "GJ").d_omega_dp > 0 > res.entry("1T", "Jx").d_omega_dp
    # torsion of a rigid-section blade: omega^2 = (GJ-term + Omega^2 (Jz - Jy)) / Jx
    assert res.entry("1T", "Jx").normalized == pytest.approx(-0.5, abs=1e-9)


def test_coupling_sensitivity_vanishes_at_zero_coupling_by_symmetry() -> None:
    """Paper blade, D45 = 0, no twist, cg on the reference line: the model is symmetric under
    rx -> -rx with D45 -> -D45, so omega is even in D45 and d omega/dD45 = 0 (eq. 53 then
    predicts no change at K = 0). Zero to round-off: the analytic value is a product of size
    S = p_ref ||dK/dp|| ||x|| ||y|| / (2 omega^2 |y^T M x|) (what it would be without the
    symmetry), so within eps S; the finite difference of an even function is only the
    re-solves' errors, (1 + 8 + 8 + 1) / 12 of one eigenvalue's: the attainable accuracy
    (`polish_limit`) plus the polish's stop, an update below POLISH_STOP of omega^2."""
    model = assemble(to_spec(load_deck("decks/paper-table1.yaml")))
    res = frequency_sensitivities(model, ["D45"], ["2F", "3F", "1T"])
    p = Parameter("D45")
    h = step(model.spec, p, 1e-3)
    fd = omega2_fd(model, p, h, 5)
    omega = model.spec.rpm * np.pi / 30.0
    sol = solve(model, omega, 5, left=True)
    assert sol.left is not None
    dK = matrix_derivatives(model, p).dK(omega).toarray()
    limit = polish_limit(model, omega, 5)
    for e in res.entries:
        j = e.mode_index - 1
        x, y = sol.vectors[:, j], sol.left[:, j]
        lam = e.omega_rad_s**2
        size = (e.reference_value * np.linalg.norm(dK, 2) * np.linalg.norm(x) * np.linalg.norm(y)
                / (2.0 * lam * abs(y @ (model.M @ x))))
        assert abs(e.normalized) <= np.finfo(float).eps * size, (e.label, e.normalized, size)
        assert abs(fd[j]) * h <= 1.5 * (limit[j] + POLISH_STOP * lam), e.label


def test_repeated_eigenvalues_are_reported_by_name() -> None:
    """EIy = EIz at rest: each flap mode has a lag twin at the same frequency; eq. 37 needs a
    simple eigenvalue."""
    spec = uniform_spec(length=4.0, m=5.0, EIy=2e5, EIz=2e5, GJ=1e9, Jx=1e-6, elements=12)
    model = assemble(spec)
    with pytest.raises(SolverError, match="repeated") as info:
        frequency_sensitivities(model, ["EIy"], ["1F"])
    text = str(info.value)
    assert "1F" in text and "1L" in text
    # a rotating blade separates the pair (omega_L^2 = omega_F^2 - Omega^2): then it works
    rotating = assemble(uniform_spec(length=4.0, m=5.0, EIy=2e5, EIz=2e5, GJ=1e9, Jx=1e-6,
                                     elements=12, rpm=200.0))
    res = frequency_sensitivities(rotating, ["EIy"], ["1F", "1L"])
    assert res.entry("1F", "EIy").normalized > 0.0


def test_nearly_repeated_eigenvalues_are_caught() -> None:
    spec = uniform_spec(length=4.0, m=5.0, EIy=2e5, EIz=2e5 * (1 + 2e-6), GJ=1e9, Jx=1e-6,
                        elements=12)
    with pytest.raises(SolverError, match="nearly repeated"):
        frequency_sensitivities(assemble(spec), ["EIz"], ["1L"], method="left")


def test_mode_selection_by_label_and_index() -> None:
    model = assemble(to_spec(load_deck("decks/paper-table1.yaml")))
    a = frequency_sensitivities(model, ["GJ"], ["1T", "2F"], count=6)
    b = frequency_sensitivities(model, ["GJ"], [5, "3"], count=6)
    c = frequency_sensitivities(model, "GJ", "1T, 3", count=6)
    assert [m.label for m in a.modes] == ["1T", "2F"] == [m.label for m in b.modes]
    assert [m.label for m in c.modes] == ["1T", "2F"]
    np.testing.assert_array_equal(a.matrix(), b.matrix())
    r = modes(model, rpm=0.0, count=4)
    with pytest.raises(SelectionError, match="rigid mode"):
        select_modes(r, ["1F"])
    assert all(m.omega_squared > 0 for m in select_modes(r, None))
    with pytest.raises(SelectionError, match="raise --count"):
        select_modes(r, ["9"])
    with pytest.raises(SelectionError, match="unknown mode 'XF'"):
        select_modes(r, ["XF"])


def test_result_is_frozen_and_typed() -> None:
    model = assemble(rich_blade(elements=4))
    res = frequency_sensitivities(model, "m,EIy@0.2:0.6", [3])
    e = res.entries[1]
    assert (e.parameter, e.name, e.span_start, e.span_end, e.unit) == (
        "EIy@0.2:0.6", "EIy", 0.2, 0.6, "N m^2")
    assert e.d_omega_dp == pytest.approx(e.d_omega2_dp / (2 * e.omega_rad_s))
    assert e.d_freq_hz_dp == pytest.approx(e.d_omega_dp / (2 * np.pi))
    assert e.normalized == pytest.approx(e.reference_value / e.omega_rad_s * e.d_omega_dp)
    with pytest.raises(AttributeError):
        e.normalized = 0.0  # type: ignore[misc]
    assert res.matrix().shape == (1, 2)


@pytest.mark.slow
def test_paper_eq48_matrix_against_finite_differences() -> None:
    """The matrix of eq. 48 (2F, 3F, 1T against m, EIy, Jx, GJ, D45) on the paper's Table 1
    blade: every entry against a fourth-order central difference of full re-solves, relative
    1e-5 where the normalised value exceeds 1e-2, absolute 1e-7 (normalised) elsewhere."""
    model = assemble(to_spec(load_deck("decks/paper-table1.yaml")))
    params = ["m", "EIy", "Jx", "GJ", "D45"]
    res = frequency_sensitivities(model, params, ["2F", "3F", "1T"], count=6)
    lam = np.array([m.omega_squared for m in res.modes])
    rows = [m.index - 1 for m in res.modes]
    for j, text in enumerate(params):
        p = Parameter(text)
        fd = omega2_fd(model, p, step(model.spec, p, 1e-3), 6)[rows]
        an = res.matrix("d_omega2_dp")[:, j]
        ref = res.entries[j].reference_value
        error = np.abs(fd - an) * ref / lam
        assert np.all(error <= 1e-5 * np.maximum(np.abs(an * ref / lam), 1e-2)), text


@pytest.mark.slow
def test_sparse_solver_path_gives_the_same_sensitivities() -> None:
    """Above 600 free DOFs the eigen-solver is ARPACK and eq. 37 a sparse LU: eq. 37 and the
    left-eigenvector formula still agree (1e-8), and the normalised matrix has converged
    towards the 20-element one (discretisation, 1e-3 absolute)."""
    deck = load_deck("decks/paper-table1.yaml")
    fine = assemble(to_spec(deck, elements=110))
    assert fine.n_dof > 600
    params = ["m", "EIy", "Jx", "GJ"]
    a = frequency_sensitivities(fine, params, ["2F", "3F", "1T"], count=6)
    b = frequency_sensitivities(fine, params, ["2F", "3F", "1T"], count=6, method="left")
    scale = np.abs(a.matrix()).max(axis=1, keepdims=True)
    assert np.all(np.abs(a.matrix() - b.matrix()) <= 1e-8 * scale)
    coarse = frequency_sensitivities(assemble(to_spec(deck)), params, ["2F", "3F", "1T"])
    np.testing.assert_allclose(a.matrix("normalized"), coarse.matrix("normalized"), atol=1e-3)
