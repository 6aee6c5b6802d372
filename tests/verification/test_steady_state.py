"""The steady deflected state of coned, prebent and swept blades, and the modes about it (issue 13).

Glossary (SI). Hub frame: x radial in the rotor plane, z along the angular velocity Omega = W,
y = z x x. b_p precone; coned root frame C = R_y(-b_p), its x the pitch axis. e hinge radius
in the rotor plane; L blade length; s distance from the hinge along the blade; I = sum m s^2
and S1 = sum m s about the hinge (of the model's lumped bodies, or m L^3/3 and m L^2/2 of the
continuum); b0 equilibrium coning (angle of the blade above the rotor plane); k_b, k_z flap and
lag hinge springs (neutral in the coned root frame); w_b, w_z flap and lag frequencies; T root
tension, eps = T/EA root strain; n elements, h = L/n; ro the round-off of a frequency
(`_roundoff`).

Sources, one per section:

1. Rigid coned blade on hinge springs: the closed form of issue 13, from the potential
   ``V = k_b (b - b_p)^2 / 2 - W^2/2 sum m |P r|^2`` of a rigid blade at flap angle b (and lag
   angle z about the flap-turned lag hinge): dV/db = 0 is the equilibrium, d2V/db2 = K_b and
   d2V/dz2 = K_z; flap and lag decouple by the symmetry z -> -z.
2. Straight limit: the paper's linear model (`bladecli.model.assembly`); the elongation of a
   rotating rod, u(L) = m W^2 L^3 / (3 EA) (1 + 0.8 eps) (first two terms, derived below).
3. Invariance: at rest, a blade on a straight axis at an angle is a rigid rotation of the radial
   blade of the same arc length: the same structure.
4. Observed order of convergence: 2 (the element's quadratic geometry, the paper's h^2).
5. The complex-step Jacobian against central finite differences of the residual.
6. Signs derived from the statics of the undeformed blade.

Tolerances come from error estimates stated at each test: the elastic flexibility of a "rigid"
blade (measured by Richardson in 1/EI), the strain T/EA, discretisation orders, and the
round-off of a frequency measured as its change under a perturbation of the stiffness of one
round-off unit per node block (`_roundoff`). Measured numbers are printed (pytest -s).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.optimize import brentq

from bladecli.model.assembly import BladeModel, assemble
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.spec import BladeSpec, SectionTable, uniform_spec
from bladecli.solvers.eigen import ModesResult, modes
from bladecli.solvers.steady import (
    STEP_ATOL,
    STEP_RTOL,
    SteadyState,
    modal_model,
    solve_steady,
)
from bladecli.units import rad_s_to_rpm
from bladecli.verification.problems import wright_spec

EPS = float(np.finfo(float).eps)


def _omegas(result: ModesResult) -> np.ndarray:
    return np.array([m.omega_rad_s for m in result.modes])


def _roundoff(model: BladeModel, rpm: float, count: int, draws: int = 2) -> np.ndarray:
    """Round-off of the first `count` frequencies: conditioning x eps, measured.

    K0 is perturbed by eps times the largest entry of each 6 x 6 node block (the round-off of a
    block assembled or rotated in floating point), `draws` random draws; returns the largest
    relative change of each frequency, (count,).
    """
    rng = np.random.default_rng(2024)
    w0 = _omegas(modes(model, rpm=rpm, count=count))
    K = model.K0.tocoo()
    node_r, node_c = model.free[K.row] // 6, model.free[K.col] // 6
    block = node_r * (node_c.max() + 1) + node_c
    _, inverse = np.unique(block, return_inverse=True)
    largest = np.zeros(inverse.max() + 1)
    np.maximum.at(largest, inverse, np.abs(K.data))
    out = np.zeros(count)
    for _ in range(draws):
        data = K.data + EPS * largest[inverse] * rng.standard_normal(K.data.size)
        Kp = sp.csr_matrix((data, (K.row, K.col)), shape=K.shape)
        w = _omegas(modes(dataclasses.replace(model, K0=Kp), rpm=rpm, count=count))
        out = np.maximum(out, np.abs(w / w0 - 1.0))
    return out


def _table(spec: BladeSpec, span, prebend=None, sweep=None) -> BladeSpec:
    """The uniform blade `spec` on a table of rows at `span` with the given axis offsets (m)."""
    t, k = spec.sections, len(span)

    def rows(a: np.ndarray) -> np.ndarray:
        return np.repeat(a[:1], k, axis=0)

    zero = np.zeros(k)
    table = SectionTable(
        span=np.asarray(span, dtype=float),
        m=rows(t.m),
        Jx=rows(t.Jx),
        Jy=rows(t.Jy),
        Jz=rows(t.Jz),
        D=rows(t.D),
        twist_deg=rows(t.twist_deg),
        cg=rows(t.cg),
        prebend=zero if prebend is None else np.asarray(prebend, dtype=float),
        sweep=zero if sweep is None else np.asarray(sweep, dtype=float),
    )
    return dataclasses.replace(spec, sections=table)


def _steady(spec: BladeSpec, omega: float) -> tuple[NonlinearBlade, SteadyState, BladeModel]:
    blade = NonlinearBlade.of(spec)
    state = solve_steady(blade, omega)
    return blade, state, modal_model(blade, state)


def _order(values: np.ndarray) -> np.ndarray:
    """Observed orders log2(|f_n - f_2n| / |f_2n - f_4n|) from three meshes n, 2n, 4n (rows)."""
    d = np.abs(np.diff(values, axis=0))
    return np.log2(d[0] / d[1])


# ----------------------------------------------------------------------------------------------
# 1. Rigid coned blade on flap and lag hinge springs (closed form of issue 13)

E_HINGE, L_R, M_R, W_R, BP_DEG = 0.3, 5.0, 10.0, 10.0, 8.0
BP = np.deg2rad(BP_DEG)
I_CONT, S1_CONT = M_R * L_R**3 / 3.0, M_R * L_R**2 / 2.0
KB, KZ = I_CONT * W_R**2 / 2.0, I_CONT * W_R**2 / 4.0
RPM_R = rad_s_to_rpm(W_R)
JX_R = 1e-6
"""Section rotary inertia of the rigid blade, kg m: its lag inertia Jz L = 5e-6 kg m^2 is
1.2e-8 of I, a term the closed form leaves out (in the tolerances)."""


def _rigid_spec(EI: float, elements: int, precone_deg: float = BP_DEG) -> BladeSpec:
    """The 'rigid' blade: EI = GJ = EA = GA, flap and lag hinges at in-plane radius e.

    The root radius is measured along the coned pitch axis, so e / cos b_p puts the hinges at
    in-plane radius e.
    """
    spec = uniform_spec(
        length=L_R,
        m=M_R,
        EIy=EI,
        EIz=EI,
        GJ=EI,
        EA=EI,
        GA=EI,
        Jx=JX_R,
        rpm=RPM_R,
        root_radius=E_HINGE / np.cos(np.deg2rad(precone_deg)),
        root="articulated",
        elements=elements,
    )
    return dataclasses.replace(
        spec,
        precone_deg=precone_deg,
        steady_state="nonlinear",
        root_springs=(0.0, 0.0, 0.0, 0.0, KB, KZ),
    )


def _hinge_closed_form(
    I: float, S1: float, e: float = E_HINGE, b0: float | None = None
) -> np.ndarray:
    """[b0, w_z, w_b, tip height L sin b0] of the rigid blade (issue 13); b0 solved if None."""
    w2 = W_R**2
    if b0 is None:
        b0 = brentq(
            lambda b: KB * (b - BP) + w2 * np.sin(b) * (e * S1 + I * np.cos(b)),
            -BP,
            BP,
            xtol=1e-16,
            rtol=4 * EPS,
        )
    Kb = KB + w2 * (e * S1 * np.cos(b0) + I * np.cos(2 * b0))
    Kz = KZ + w2 * (e * S1 * np.cos(b0) - I * np.sin(b0) ** 2)
    return np.array([b0, np.sqrt(Kz / I), np.sqrt(Kb / I), L_R * np.sin(b0)])


def _rigid_run(EI: float, elements: int) -> dict:
    """Steady state and the two hinge modes; the values in `_hinge_closed_form`'s order."""
    blade, state, model = _steady(_rigid_spec(EI, elements), W_R)
    result = modes(model, rpm=RPM_R, count=2)
    x, _, _ = blade.configuration(state.q[None])
    d = np.linalg.norm(blade.X - blade.X[0], axis=1)
    return {
        "labels": [m.label for m in result.modes],
        # positive ry turns the blade down: the hinge angle b0 - b_p is -ry
        "values": np.array([BP - state.q[4], *_omegas(result), x[0, -1, 2] - x[0, 0, 2]]),
        "I": float(np.sum(blade.bodies.m * d**2)),
        "S1": float(np.sum(blade.bodies.m * d)),
        "model": model,
        "iterations": state.iterations,
    }


@pytest.fixture(scope="module")
def rigid() -> dict:
    """The rigid blade at EI = 1e10 (elastic flexibility ~1e-6) and 1e9, 10 elements."""
    return {EI: _rigid_run(EI, 10) for EI in (1e9, 1e10)}


def test_rigid_coned_blade_against_the_closed_form(rigid: dict) -> None:
    """Coning, tip height and both frequencies, with the model's own I and S1.

    With the lumped bodies' I and S1 the closed form is exact for the discrete rigid blade; what
    is left is its elasticity, measured: delta(EI) = value / exact - 1 at EI = 1e10 and 1e9
    scales as 1/EI, and the Richardson value v10 + (v10 - v9)/9 leaves its second order,
    about 10 delta10^2 < delta9^2 (tolerance delta9^2), the round-off of the steady state
    (|q - q_polished| ~ 1e-15: 1e-12 allowed) and, for the frequencies, their round-off ro
    (`_roundoff`, x 4 for two random draws) with weights 10/9 and 1/9, and the sections' rotary
    inertia left out of the closed form (Jz L / I = 1.2e-8).
    """
    r9, r10 = rigid[1e9], rigid[1e10]
    assert r10["labels"] == ["1L", "1F"]
    exact = _hinge_closed_form(r10["I"], r10["S1"])
    delta9 = r9["values"] / exact - 1.0
    delta10 = r10["values"] / exact - 1.0
    richardson = r10["values"] + (r10["values"] - r9["values"]) / 9.0
    err = richardson / exact - 1.0
    ro10 = _roundoff(r10["model"], RPM_R, 2)
    ro9 = _roundoff(r9["model"], RPM_R, 2)
    rotary = JX_R * L_R / r10["I"]
    tol = delta9**2 + 1e-12
    tol[1:3] += 4.0 * (10.0 / 9.0 * ro10 + ro9 / 9.0) + rotary
    print(f"\nrigid coned blade, b_p = {BP_DEG} deg: exact [b0, w_z, w_b, tip z] = {exact}")
    print(f"  flexibility delta at EI = 1e10: {delta10}, at 1e9: {delta9}")
    print(f"  frequency round-off ro at EI = 1e10: {ro10}; Newton iterations {r10['iterations']}")
    print(f"  Richardson error {err}, tolerance {tol}")
    assert np.all(np.abs(err) <= tol)
    # the check resolves the blade's elasticity: without the extrapolation it would fail
    assert np.all(np.abs(delta10) > 2.0 * tol)
    # and EI = 1e10 is 'rigid' to ~1e-6, as chosen
    assert np.all(np.abs(delta10) < 1e-5)


def test_rigid_coned_blade_converges_to_the_continuum_at_order_two() -> None:
    """Against the continuum's I = m L^3/3, S1 = m L^2/2: the lumping's error is O(h^2).

    Meshes of 5, 10, 20 elements at EI = 1e10. The differences between meshes (1e-3 to 1e-5)
    are far above the elastic flexibility (~1e-6, the same on every mesh to O(h^2), so it
    cancels in them) and the round-off (~1e-8); the next term of the error is O(h^4), about
    (h/L)^2 = 0.04 of the leading one on 5 elements, which moves the observed order by
    ~1.35 x 0.04 = 0.05: band 2 +- 0.1.
    """
    runs = [_rigid_run(1e10, n) for n in (5, 10, 20)]
    exact = _hinge_closed_form(I_CONT, S1_CONT)
    values = np.array([r["values"] for r in runs])
    order = _order(values)
    print(
        "\nrigid coned blade vs continuum, 5/10/20 elements: errors",
        values / exact - 1.0,
        "I / (m L^3/3) - 1:",
        [r["I"] / I_CONT - 1 for r in runs],
    )
    print("  observed orders [b0, w_z, w_b, tip z]:", order)
    assert all(r["labels"] == ["1L", "1F"] for r in runs)
    assert np.all(np.abs(order - 2.0) <= 0.1)


def test_linear_treatment_of_the_coned_blade_misses_the_coning(rigid: dict) -> None:
    """The undeformed-state (linear) treatment evaluates K_b at b0 = b_p: 1.1% low on w_b.

    Issue 13: "misses cos 2 b0 vs cos 2 b_p: 1.2% on w_b at b_p = 8 deg, k_b = I W^2/2". The
    closed form at b_p against the one at the true b0 gives the gap g; the model's w_b must sit
    at that gap above the linear value, to its flexibility delta10 (< 1e-5, previous test). For
    small angles ``(w_b^2 (b0) - w_b^2 (b_p)) / w_b^2 = W^2 (2 + e S1 / (2 I)) (b_p^2 - b0^2) /
    w_b^2 (1 + O(b_p^2))``: the gap agrees with it to b_p^2 = 2%. With e = 0 (b0 ~ b_p/3) the
    gap is the issue's 1.2% (1.16%).
    """
    r10 = rigid[1e10]
    I, S1 = r10["I"], r10["S1"]
    true = _hinge_closed_form(I, S1)
    linear = _hinge_closed_form(I, S1, b0=BP)
    gap = true[2] / linear[2] - 1.0
    model = r10["values"][2] / linear[2] - 1.0
    b0, wb2 = true[0], true[2] ** 2
    small = 0.5 * W_R**2 * (2.0 + E_HINGE * S1 / (2.0 * I)) * (BP**2 - b0**2) / wb2
    no_offset = _hinge_closed_form(I, S1, e=0.0)
    gap_e0 = no_offset[2] / _hinge_closed_form(I, S1, e=0.0, b0=BP)[2] - 1.0
    print(
        f"\nlinear treatment: w_b {linear[2]:.6f} vs exact {true[2]:.6f} rad/s (gap "
        f"{100 * gap:.3f}%, small-angle {100 * small:.3f}%), model {100 * model:.4f}% above; "
        f"e = 0: {100 * gap_e0:.3f}%; b0 = {np.rad2deg(b0):.4f} deg"
    )
    assert abs(model - gap) <= 1e-5
    assert abs(gap / small - 1.0) <= BP**2
    assert round(100 * gap_e0, 1) == 1.2


# ----------------------------------------------------------------------------------------------
# 2. Straight limit: Wright et al. lambda = 12 (L = 31.623 m, m = 100 kg/m, EIy = 1e8 N m^2)

W_WRIGHT = 12.0
RPM_WRIGHT = rad_s_to_rpm(W_WRIGHT)
L_WRIGHT, M_WRIGHT = 31.623, 100.0


def _root_strain(EA: float) -> float:
    """T / EA with the root tension T = m W^2 L^2 / 2 of the blade rooted on the axis."""
    return M_WRIGHT * W_WRIGHT**2 * L_WRIGHT**2 / 2.0 / EA


def _wright_blade(length: float = L_WRIGHT, **kw: float) -> BladeSpec:
    """The Wright blade (m = 100 kg/m, EIy = 1e8, EIz = 1e9 N m^2, as `wright_spec`) with other
    GJ, EA, GA, Jx, Jy, root radius or mesh (keywords of `uniform_spec`)."""
    props = {"GJ": 1.0e5, "EA": 1.0e10, "GA": 1.0e10, "Jx": 0.01, "elements": 20} | kw
    return uniform_spec(length=length, m=M_WRIGHT, EIy=1.0e8, EIz=1.0e9, **props)


def _straight_difference(spec: BladeSpec) -> np.ndarray:
    """Relative difference of the first six frequencies, steady-state model vs linear model."""
    spec = dataclasses.replace(spec, steady_state="nonlinear")
    linear = modes(assemble(spec), rpm=RPM_WRIGHT, count=6)
    _, _, model = _steady(spec, W_WRIGHT)
    steady = modes(model, rpm=RPM_WRIGHT, count=6)
    assert [m.label for m in steady.modes] == [m.label for m in linear.modes]
    return _omegas(steady) / _omegas(linear) - 1.0


def test_straight_limit_equals_the_linear_model_to_the_stretch() -> None:
    """EA = GA = 1e13 N: the steady-state model differs from the paper's by the stretch only.

    The issue asks for 1e-7; the steady state stretches the blade by the strain T/EA = 7.2e-7
    at the root, which the linear model neglects. A uniform stretch eps lengthens the blade and
    thins its mass per length by eps; omega ~ sqrt(EI / (m L^4)) moves by -1.5 eps, the
    centrifugal part by O(eps): tolerance 2 T/EA (the lead measured 3e-7).
    """
    eps = _root_strain(1e13)
    diff = _straight_difference(wright_spec(20, 1e13))
    print(f"\nstraight limit EA = 1e13: T/EA = {eps:.2e}, relative differences {diff}")
    assert np.all(np.abs(diff) <= 2.0 * eps)


def test_straight_limit_difference_scales_as_one_over_EA() -> None:
    """The difference is the stretch: it scales as 1/EA (EA = 1e10 and 1e11 N, GA = 1e11 N).

    GA stays fixed: the shear flexibility is in both models alike, but the products of stretch
    and shear, eps EIz (k L)^2 / (GA L^2), are second order in 1/EA when GA follows EA (4e-3
    on 2L with GA = EA = 1e10). Then d(EA) = c1 eps + c2 eps^2 and d(1e10) / (10 d(1e11)) - 1
    = 0.9 (c2/c1) eps(1e10); the stretch's expansion in eps has coefficients of order one (0.8
    for the elongation, below): tolerance 2 eps(1e10) = 1.4e-3. Round-off (~1e-10 of the
    frequencies at these stiffnesses) is 2e-5 of the smallest d(1e11) (5e-6).
    """

    d10 = _straight_difference(_wright_blade(EA=1e10, GA=1e11))
    d11 = _straight_difference(_wright_blade(EA=1e11, GA=1e11))
    ratio = d10 / (10.0 * d11) - 1.0
    print(
        f"\nstraight limit: d/eps at EA = 1e10: {d10 / _root_strain(1e10)}, at 1e11: "
        f"{d11 / _root_strain(1e11)}; (d(1e10)/(10 d(1e11)) - 1)/eps = "
        f"{ratio / _root_strain(1e10)}"
    )
    assert np.all(np.abs(ratio) <= 2.0 * _root_strain(1e10))


def test_steady_elongation_of_a_uniform_blade() -> None:
    """Tip elongation u(L) = m W^2 L^3 / (3 EA) (1 + 0.8 eps), EA = 1e10 N (eps = 7.2e-4).

    The model's strain is the stretch minus one, F = EA eps: u' = T/EA with
    T(s) = m W^2 int_s^L (s' + u) ds'. First order u1(L) = m W^2 L^3 / (3 EA); the second,
    from the centrifugal force of the displacement, u2(L) = (m W^2 / EA) int_0^L s u1 ds =
    0.4 (m W^2 L^2 / EA) u1(L) = 0.8 eps u1(L). The discrete model adds O(h^2) (its lumping):
    meshes 10, 20, 40 give the order (band 2 +- 0.1 as above) and the Richardson value
    (4 err40 - err20)/3, whose error is the O(eps^2) term (tolerance 2 eps^2 = 1e-6) plus the
    O(h^4) remainder (< |err20| / 100: (h/L)^2 = 1/400 of the leading term, x 4).
    """
    EA = 1e10
    eps = _root_strain(EA)
    u1 = M_WRIGHT * W_WRIGHT**2 * L_WRIGHT**3 / (3.0 * EA)
    errors = []
    for n in (10, 20, 40):
        blade, state, _ = _steady(
            dataclasses.replace(wright_spec(n, EA), steady_state="nonlinear"), W_WRIGHT
        )
        x, _, _ = blade.configuration(state.q[None])
        tip = x[0, -1] - blade.X[-1]
        assert np.all(tip[1:] == 0.0)  # a straight blade stays straight
        errors.append(tip[0] / (u1 * (1.0 + 0.8 * eps)) - 1.0)
    errors = np.array(errors)
    order = _order(errors[:, None])[0]
    richardson = (4.0 * errors[2] - errors[1]) / 3.0
    tol = 2.0 * eps**2 + abs(errors[1]) / 100.0
    print(
        f"\nelongation: u1 = {u1:.6e} m, eps = {eps:.2e}; errors vs u1 (1 + 0.8 eps) on "
        f"10/20/40 elements {errors}, order {order:.4f}, Richardson {richardson:.2e} "
        f"(tolerance {tol:.2e}; the 0.8 eps term is {0.8 * eps:.2e})"
    )
    assert abs(order - 2.0) <= 0.1
    assert abs(richardson) <= tol


# ----------------------------------------------------------------------------------------------
# 3. Invariance at rest: a straight axis at an angle is a rotated radial blade


def _inclined_blade(length: float) -> BladeSpec:
    return _wright_blade(length, Jy=0.004, root_radius=1.0)


@pytest.mark.parametrize(
    ("prebend_slope", "sweep_slope", "precone_deg"),
    [(0.3, 0.0, 0.0), (0.0, -0.2, 0.0), (0.3, -0.2, 0.0), (0.0, 0.0, 5.0), (0.3, -0.2, 5.0)],
)
def test_inclined_axis_at_rest_has_the_radial_blades_frequencies(
    prebend_slope: float, sweep_slope: float, precone_deg: float
) -> None:
    """Prebend and sweep linear from 0 at the root (a straight axis at an angle), and precone.

    `span` is along the pitch axis and properties are per arc length, so the blade is the radial
    blade of arc length L sqrt(1 + slopes^2) with the same properties, turned rigidly (the axis
    frames turn the section axes by the same minimal rotation): the same structure, the same
    frequencies to round-off. Tolerance 4 (ro_inclined + ro_radial) per mode (`_roundoff`).
    """
    L = L_WRIGHT
    straight = _inclined_blade(L * np.hypot(1.0, np.hypot(prebend_slope, sweep_slope)))
    spec = dataclasses.replace(
        _table(
            _inclined_blade(L),
            (0.0, 1.0),
            prebend=(0.0, prebend_slope * L),
            sweep=(0.0, sweep_slope * L),
        ),
        precone_deg=precone_deg,
        steady_state="nonlinear",
    )
    _, state, model = _steady(spec, 0.0)
    assert np.abs(state.q).max() <= 1e-12  # at rest the undeformed blade is the equilibrium
    inclined = modes(model, rpm=0.0, count=8)
    radial = modes(assemble(straight), rpm=0.0, count=8)
    diff = _omegas(inclined) / _omegas(radial) - 1.0
    tol = 4.0 * (_roundoff(model, 0.0, 8) + _roundoff(assemble(straight), 0.0, 8))
    print(f"\ninclined axis {prebend_slope, sweep_slope, precone_deg}: {diff} (tol {tol})")
    assert [m.label for m in inclined.modes] == [m.label for m in radial.modes]
    assert np.all(np.abs(diff) <= tol)


# ----------------------------------------------------------------------------------------------
# 4. Mesh convergence on coned, prebent and swept blades at speed


W_CONV = 6.0
RPM_CONV = rad_s_to_rpm(W_CONV)
CONVERGENCE_CASES = {
    "coned 3 deg": ({"precone_deg": 3.0}, None),
    "prebent tip": ({}, {"span": (0.0, 0.75, 1.0), "prebend": (0.0, 0.0, -0.04 * L_WRIGHT)}),
    "swept-back tip": ({}, {"span": (0.0, 0.75, 1.0), "sweep": (0.0, 0.0, -0.04 * L_WRIGHT)}),
}
"""Kinks at 0.75 span: an element boundary on 12, 24, 48 elements (9 + 3, 18 + 6, 36 + 12)."""


def _convergence_spec(elements: int, replace: dict, table: dict | None) -> BladeSpec:
    """The Wright blade with a realistic torsion (GJ = 5e7 N m^2, Jx = 1 kg m), EA = GA = 1e11.

    (With Wright's GJ = 1e5 the steady flap moment of a coned blade is near the lateral-torsional
    buckling moment ~ sqrt(EIz GJ) / L and the lag modes are not in the asymptotic range on
    these meshes.)
    """
    spec = _wright_blade(GJ=5e7, EA=1e11, GA=1e11, Jx=1.0, root_radius=1.0, elements=elements)
    if table is not None:
        spec = _table(spec, **table)
    return dataclasses.replace(spec, steady_state="nonlinear", **replace)


def _convergence(
    replace: dict, table: dict | None, meshes: tuple[int, ...]
) -> tuple[np.ndarray, list[list[str]]]:
    """First five frequencies and the steady tip displacement (its nonzero components), by mesh
    (rows)."""
    values, labels = [], []
    for n in meshes:
        blade, state, model = _steady(_convergence_spec(n, replace, table), W_CONV)
        result = modes(model, rpm=RPM_CONV, count=5)
        x, _, _ = blade.configuration(state.q[None])
        values.append([*_omegas(result), *(x[0, -1] - blade.X[-1])])
        labels.append([m.label for m in result.modes])
    values = np.array(values)
    return values[:, np.abs(values[-1]) > 1e-9 * np.abs(values[-1]).max()], labels


@pytest.mark.parametrize("case", list(CONVERGENCE_CASES))
def test_mesh_convergence_order_two_on_curved_blades(case: str) -> None:
    """Observed order 2 on 12/24/48 elements, modes up to 3F/2L and the steady tip deflection.

    With the error a h^2 (1 + c h^2) the observed order is 2 + 1.35 c h^2; c h^2, the next
    term's relative size, is about (k h)^2 / 5 for a mode of wavenumber k (the straight blade's
    3F, k L = 7.9, gives 1.88 on these meshes, its linear model's order being 2): |p - 2| <=
    0.12 for these modes, band 2 +- 0.25. Mode labels are the same on every mesh.
    """
    values, labels = _convergence(*CONVERGENCE_CASES[case], (12, 24, 48))
    order = _order(values)
    print(f"\n{case}: labels {labels[-1]}, 48-element values {values[-1]}\n  orders {order}")
    assert all(lab == labels[0] for lab in labels)
    assert np.all(np.abs(order - 2.0) <= 0.25)


@pytest.mark.slow
def test_mesh_convergence_smooth_prebend_sampled_at_rows() -> None:
    """A parabolic prebend sampled at 11 rows: kinks of 0.01 rad < KINK_RAD fall inside
    elements, whose quadratic geometry interpolates the piecewise-straight axis; the order is
    still about 2 but less clean (measured 1.84 to 2.2 on 12/24/48/96 elements): band 1.7-2.5.
    """
    rows = np.linspace(0.0, 1.0, 11)
    table = {"span": tuple(rows), "prebend": tuple(-0.03 * L_WRIGHT * rows**2)}
    values, labels = _convergence({}, table, (12, 24, 48, 96))
    orders = np.array([_order(values[:3]), _order(values[1:])])
    print(f"\nsmooth prebend: orders {orders}")
    assert all(lab == labels[0] for lab in labels)
    assert np.all((orders >= 1.7) & (orders <= 2.5))


# ----------------------------------------------------------------------------------------------
# 5. The complex-step Jacobian against central finite differences


def _random_blade() -> NonlinearBlade:
    """Curved (prebend and swept tip), coned, twisted, cg offsets, coupled D, hinged root."""
    rng = np.random.default_rng(13)
    span = np.array([0.0, 0.3, 0.6, 1.0])
    k = span.size
    D = np.empty((k, 6, 6))
    for i in range(k):
        a = rng.normal(size=(6, 6)) * 0.1
        root = np.sqrt(np.diag([5e6, 2e6, 2e6, 3e4, 8e4, 4e5]) * (1.0 + 0.2 * i))
        D[i] = root @ (np.eye(6) + 0.1 * (a + a.T)) @ root  # symmetric positive definite
    table = SectionTable(
        span=span,
        m=10.0 + 5.0 * rng.random(k),
        Jx=0.2 + 0.1 * rng.random(k),
        Jy=0.05 + 0.02 * rng.random(k),
        Jz=0.15 + 0.05 * rng.random(k),
        D=D,
        twist_deg=np.array([12.0, 8.0, 3.0, -2.0]),
        cg=0.05 * rng.normal(size=(k, 2)),
        prebend=np.array([0.0, 0.05, 0.15, 0.4]),
        sweep=np.array([0.0, -0.02, 0.0, -0.3]),
    )
    spec = dataclasses.replace(
        uniform_spec(length=8.0, m=1.0, EIy=1.0, EIz=1.0, root_radius=0.5, elements=6),
        sections=table,
        precone_deg=4.0,
        pitch_deg=5.0,
        root_fixed=(True, True, True, False, False, False),
        root_springs=(0.0, 0.0, 0.0, 2e4, 3e4, 5e4),
    )
    return NonlinearBlade.of(spec)


def _random_state(blade: NonlinearBlade) -> np.ndarray:
    rng = np.random.default_rng(5)
    q = np.zeros((blade.mesh.n_nodes, 6))
    q[1:, :3] = 0.02 * rng.normal(size=(blade.mesh.n_nodes - 1, 3))
    q[1:, 3:] = 0.1 * rng.normal(size=(blade.mesh.n_nodes - 1, 3))
    q[0, 3:] = (0.05, 0.08, -0.06)  # pitch, flap and lag hinge angles
    return q.ravel()


def _residual_roundoff(blade: NonlinearBlade) -> float:
    """Round-off of the residual (N or N m): the internal force is D eps with eps a difference
    quotient of node positions, so its round-off is eps_mach |x| / J times the stiffness (the
    moment's likewise from the rotations, |theta| <= pi); root-sum-square over the points."""
    xmax = float(np.max(np.linalg.norm(blade.X, axis=1)))
    force = float(np.max(np.abs(blade.D[:, :, :3, :])))
    moment = float(np.max(np.abs(blade.D[:, :, 3:, :])))
    per_point = EPS * (xmax * force + np.pi * moment) / float(np.min(blade.jac))
    return per_point * np.sqrt(blade.jac.size)


@pytest.mark.parametrize("predictor", [False, True])
def test_jacobian_against_central_differences(predictor: bool) -> None:
    """dr/dq (complex step, all DOFs) against (r(q + h e_j) - r(q - h e_j)) / 2h, h = 1e-4.

    Also with the predictor's section preload (`equilibrium_loads`), held fixed. Central
    differences err by c h^2 (truncation) + ro / h (round-off of r). Per entry
    |D(h) - D(2h)| = 3 |c| h^2 bounds the truncation three times over, and the residual's
    round-off (`_residual_roundoff`) over h bounds the second. The tolerance (their sum) is
    ~1e-9 of the largest entry, far below any term of the tangent (a missing geometric or
    load-stiffness term, or a wrong chain rule at the root, is ~1e-3 of it).
    """
    blade = _random_blade()
    q = _random_state(blade)
    omega2 = 30.0**2
    assert blade.mesh.n_elements == 6 and blade.axis.kinks().size == 2
    preload = None
    if predictor:
        preload = blade.equilibrium_loads(q, omega2) - blade.section_loads(q)
    J = blade.jacobian(q, omega2, preload).toarray()
    eye = np.eye(blade.n_dof)

    def central(h: float) -> np.ndarray:
        plus = blade.residual(q + h * eye, omega2, preload)
        minus = blade.residual(q - h * eye, omega2, preload)
        return ((plus - minus) / (2.0 * h)).T

    h = 1e-4
    fd, fd2 = central(h), central(2.0 * h)
    tol = np.abs(fd - fd2) + _residual_roundoff(blade) / h
    worst = float(np.max(np.abs(J - fd) / tol))
    print(
        f"\nJacobian vs central differences (predictor {predictor}): max |J - FD| = "
        f"{np.abs(J - fd).max():.3e}, largest entry {np.abs(J).max():.3e}, max error / "
        f"tolerance {worst:.3f}"
    )
    assert worst <= 1.0


@pytest.mark.parametrize("predictor", [False, True])
def test_analytic_tangents_equal_the_complex_step(predictor: bool) -> None:
    """`element_tangent` and `body_tangent` (the variations of eq. N1-N4 written out) against
    complex-step derivatives of `element_loads` and `body_loads`, which are exact to round-off
    with no truncation (h = 1e-30). Two independent derivatives of the same loads: they agree
    to a few eps times the largest entry (tolerance 1e3 eps: the entries are sums of ~10
    products of numbers up to the largest entry); a wrong sign or a missing term of the
    variation (a geometric-stiffness, arm or curvature term) is at least 1e-3 of it.
    """
    from bladecli.model.geometry import rotation_matrix, tangent_operator
    from bladecli.model.nonlinear import body_loads, body_tangent

    blade = _random_blade()
    q = _random_state(blade)
    omega2 = 30.0**2
    preload = None
    if predictor:
        preload = blade.equilibrium_loads(q, omega2) - blade.section_loads(q)
    x, theta, R = blade.configuration(q[None])
    conn = blade.mesh.connectivity
    xe, te = x[0][conn], theta[0][conn]
    h = 1e-30
    steps = np.eye(18).reshape(18, 1, 3, 6) * (1j * h)
    loads = blade.element_loads(xe[None] + steps[..., :3], te[None] + steps[..., 3:], preload)
    reference = np.moveaxis(loads.imag / h, 0, -1).reshape(-1, 18, 18)
    Ke, he = blade.element_tangent(xe, te, preload)
    assert np.abs(Ke - reference).max() <= 1e3 * EPS * np.abs(reference).max()
    assert np.abs(he - blade.element_loads(xe[None], te[None], preload)[0]).max() <= (
        1e3 * EPS * np.abs(he).max())

    b = blade.bodies
    node_steps = np.eye(6)[:, None, :] * (1j * h)
    Rc = rotation_matrix(theta[0][None] + node_steps[..., 3:]) @ blade.node_frames
    bl = body_loads(b.m, b.s, b.J, x[0][None] + node_steps[..., :3], Rc)
    reference = np.moveaxis(bl.imag / h, 0, -1)
    Kn = body_tangent(b.m, b.s, b.J, x[0], R[0], tangent_operator(theta[0]))
    assert np.abs(b.s).max() > 0.0  # the random blade has cg offsets: the S terms count
    assert np.abs(Kn - reference).max() <= 1e3 * EPS * np.abs(reference).max()


def test_predictor_loads_balance_the_centrifugal_load() -> None:
    """`equilibrium_loads` are statically determinate: with them in place of the elastic
    section loads every node but the root is in equilibrium, at any configuration.

    Tolerance: round-off of the nodal sums, 64 eps times the largest centrifugal load.
    """
    blade = _random_blade()
    q = _random_state(blade)
    omega2 = 30.0**2
    preload = blade.equilibrium_loads(q, omega2) - blade.section_loads(q)
    r = blade.residual(q, omega2, preload).reshape(-1, 6)
    x, _, R = blade.configuration(q[None])
    load = omega2 * np.abs(blade.centrifugal_loads(x, R)).max()
    assert np.abs(r[1:]).max() <= 64 * EPS * load * blade.mesh.n_nodes


# ----------------------------------------------------------------------------------------------
# 6. Signs: the coned blade bends back, a swept tip twists a coned blade


L_S, E_S, W_S, BP_S = 10.0, 0.5, 20.0, 4.0


def _sign_spec(EI: float, sweep: float = 0.0, precone_deg: float = BP_S) -> BladeSpec:
    """Hingeless uniform blade (EIz = 10 EI, GJ = EI, EA = GA = 100 EI), tip swept from 0.8."""
    spec = uniform_spec(
        length=L_S,
        m=20.0,
        EIy=EI,
        EIz=10 * EI,
        GJ=EI,
        EA=100 * EI,
        GA=100 * EI,
        Jx=1e-6,
        root_radius=E_S,
        elements=20,
    )
    spec = _table(spec, (0.0, 0.8, 1.0), sweep=(0.0, 0.0, sweep))
    return dataclasses.replace(spec, precone_deg=precone_deg, steady_state="nonlinear")


def _rigid_root_moment(blade: NonlinearBlade) -> np.ndarray:
    """Moment about the root node of the centrifugal forces on the undeformed bodies, in the
    coned root frame (x the pitch axis); the rotary inertia (Jx = 1e-6) is left out."""
    F = blade.bodies.m[:, None] * W_S**2 * blade.X * np.array([1.0, 1.0, 0.0])
    return np.sum(np.cross(blade.X - blade.X[0], F), axis=0) @ blade.axis.cone


def test_coned_hingeless_blade_bends_back_toward_the_rotor_plane() -> None:
    """Precone 4 deg: the tip comes down (z below the undeformed tip's), and the flap moment on
    the hub tends to turn the blade down (+ry), of the rigid blade's size.

    Rigid blade: M_y = W^2 sin b_p (e S1 + I cos b_p) (the hinge equilibrium of section 1 with
    k_b -> oo), positive. The elastic blade carries it on its deflected geometry: the
    relative difference is of the order of the bending-back angle over the cone, beta_tip / b_p
    (measured 1e-3 at EI = 1e10): tolerance 2 beta_tip / b_p.
    """
    blade, state, _ = _steady(_sign_spec(1e10), W_S)
    x, theta, _ = blade.configuration(state.q[None])
    dz = x[0, -1, 2] - blade.X[-1, 2]
    moment = blade.residual(state.q, W_S**2)[3:6]  # load of the blade on the hub, fixed DOFs
    rigid = _rigid_root_moment(blade)
    beta = theta[0, -1, 1]
    print(
        f"\nconed hingeless: tip dz = {dz:.3e} m, hub moment {moment}, rigid {rigid}, "
        f"beta_tip / b_p = {beta / np.deg2rad(BP_S):.2e}"
    )
    assert dz < 0.0 and beta > 0.0
    assert rigid[1] > 0.0
    assert abs(moment[1] / rigid[1] - 1.0) <= 2.0 * beta / np.deg2rad(BP_S)
    assert np.abs(moment[[0, 2]]).max() <= 1e-9 * rigid[1]  # no torsion or lag moment


@pytest.mark.parametrize("sweep", [-0.5, 0.5])
def test_swept_tip_twists_a_coned_blade(sweep: float) -> None:
    """Tip swept back (sweep < 0) on a coned blade: nose-up torque, nose-down tip sections.

    Derivation: the centrifugal force m W^2 (x, y, 0) of a tip body at sweep offset y has, about
    the root, the moment along the pitch axis a = (cos b_p, 0, sin b_p)
    ``a . (y e_y x F) = y F . (a x e_y) = -y m W^2 x sin b_p``: positive (about +x, nose up:
    the leading edge, toward +y, rises) for y < 0. The straight inboard part carries it as a
    torque T constant along it, so its twist at the kink is T s_k / GJ > 0; T acts on the
    bent-back geometry, where the cone angle is b_p - beta: between (1 - 2 beta_tip / b_p) and
    1 times the rigid value. The tip sections also turn with the inboard flap rotation beta
    (+ry, the blade bending back down), which seen about the swept tangent (cos L, -sin L, 0) is
    -beta sin L: nose down; with beta >> T s_k / GJ it dominates, the tip twist is negative.
    Swept forward: all signs flip. Unconed (next test): no twist at all.
    """
    EI = 1e9
    blade, state, _ = _steady(_sign_spec(EI, sweep), W_S)
    _, theta, R = blade.configuration(state.q[None])
    kink = int(np.flatnonzero(np.isclose(blade.mesh.span, 0.8))[0])
    before = kink - 1  # the last node of the straight part (its frame's x is its tangent)
    twist_in = float(theta[0, before] @ R[0, before][:, 0])
    twist_tip = float(theta[0, -1] @ R[0, -1][:, 0])
    rigid = _rigid_root_moment(blade)
    moment = blade.residual(state.q, W_S**2)[3:6]
    predicted = rigid[0] * blade.mesh.span[before] * L_S / EI
    beta = theta[0, -1, 1]
    bend = 2.0 * beta / np.deg2rad(BP_S)
    sign = -np.sign(sweep)
    print(
        f"\nswept tip {sweep:+}: hub torque {moment[0]:.4e} (rigid {rigid[0]:.4e}), twist "
        f"before kink {twist_in:.4e} (T s/GJ {predicted:.4e}), tip twist {twist_tip:.4e}, "
        f"2 beta/b_p {bend:.2e}"
    )
    assert np.sign(rigid[0]) == sign
    assert np.sign(twist_in) == sign and np.sign(twist_tip) == -sign
    assert 1.0 - bend <= twist_in / predicted <= 1.0 + 1e-6
    assert 1.0 - bend <= moment[0] / rigid[0] <= 1.0 + 1e-6


def test_swept_tip_does_not_twist_an_unconed_blade() -> None:
    """Unconed and unprebent, the blade and its centrifugal load are symmetric about the rotor
    plane: it swings forward in the plane (+y at the tip, the moment -e m W^2 y about z) and
    does not twist or flap, to round-off (exact zeros: no out-of-plane term is ever formed)."""
    blade, state, _ = _steady(_sign_spec(1e9, -0.5, precone_deg=0.0), W_S)
    x, theta, _ = blade.configuration(state.q[None])
    assert x[0, -1, 1] - blade.X[-1, 1] > 0.0
    assert np.all(theta[0, :, :2] == 0.0) and np.all(x[0, :, 2] == 0.0)


def test_at_rest_the_state_is_the_undeformed_blade_from_any_start() -> None:
    """At Omega = 0 the undeformed blade is the solution (the residual there is round-off):
    from a state at speed (and a guess from it, as a fan plot passes) the solve starts again
    from the undeformed blade, one Newton step that settles, instead of continuing down from
    the deflected state (7 to 8 iterations on decks/coned-hingeless.yaml, and on a shear-rigid
    mutation of it a crawl of failing speed steps).

    The state: one step from zero of a round-off residual, which settles when the step is at
    most `STEP_RTOL` of the reference size `STEP_ATOL` times the blade length (or rad).
    """
    blade = NonlinearBlade.of(_sign_spec(1e4))
    moving = solve_steady(blade, W_S)
    assert moving.iterations > 1 and np.abs(moving.q).max() > 1e-3
    for guess in (None, 0.5 * moving.q):
        rest = solve_steady(blade, 0.0, start=moving, guess=guess)
        assert rest.omega_rad_s == 0.0 and rest.steps == 1 and rest.iterations <= 1
        bound = STEP_RTOL * STEP_ATOL * max(blade.spec.length, 1.0)
        assert np.abs(rest.q).max() <= bound, np.abs(rest.q).max()


# 7. The tangent the modes are linearised with is the converged state's ----------------------

IEA10 = Path(__file__).resolve().parents[2] / "decks" / "reference" / "iea10.yaml"


def _iea10_spec(elements: int, axial_factor: float = 1.0) -> BladeSpec:
    """The shipped IEA-10 MW deck (coned -4 deg, EA = 1.2e17 N at the root: 1e6 EI, the BModes
    convention for a rigid axis) at a mesh, EA, GAy and GAz times ``axial_factor``."""
    from bladecli.deck import load_deck
    from bladecli.deck.convert import to_spec

    deck = load_deck(IEA10)
    if axial_factor != 1.0:
        data = deck.model_dump(exclude_unset=True)
        for row in data["sections"]:
            for key in ("EA", "GAy", "GAz"):
                row[key] *= axial_factor
        deck = type(deck).model_validate(data)
    return to_spec(deck, elements=elements)


def _coned_modes(spec: BladeSpec, returned: bool | None = None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """1F..3F about the steady state and their round-off bounds (`_roundoff` of
    `bladecli.cases.accuracy`): the modal model (its tangent assembled at the state). With
    ``returned`` not None the model in double only (no extended-precision remainder for the
    polish), its K from the tangent the steady solve returned (``state.jacobian``, which the
    steady-state derivatives and the fan plot's tracker use; a hingeless blade) if True, the
    modal model's own if False."""
    from bladecli.cases.accuracy import _roundoff
    from bladecli.units import rpm_to_rad_s

    blade = NonlinearBlade.of(spec)
    w = rpm_to_rad_s(spec.rpm)
    state = solve_steady(blade, w)
    model = modal_model(blade, state)
    if returned is not None:
        K = blade.local_tangent(state.q, state.jacobian).tocsr() if returned else model.K0
        model = dataclasses.replace(model, K0=K, K2=sp.csr_matrix(K.shape), K0_low=None,
                                    K2_low=None)
    result = modes(model, count=3, rpm=spec.rpm)
    return result.frequencies_hz, _roundoff(model, result)


@pytest.mark.parametrize("elements", [116, 160])
def test_stiff_blade_is_linearised_with_the_tangent_of_the_converged_state(elements: int
                                                                           ) -> None:
    """Issue 22: on a blade stiff in extension the last Newton step (7e-13 m, 1e-14 of the
    state) changes the tension by EA times its strain, 1e5 of the root's 1.2e6 N; the tangent
    of the iterate before it put 1F of the shipped IEA-10 deck 0.43% high (0.44528 Hz against
    0.44340 at 116 and 160 elements, exit 0, bound 2.3e-4) at the meshes where Newton
    returned it. Two references:

    * the model with the tangent the solve returned against the one assembled at the state
      (`modal_model`), both polished in double: the same up to the reuse tolerance 1e-9 of
      the section loads, so the frequencies agree to ~1e-9 (1e-8 asserted; 4.3e-3 with the
      stale tangent);
    * the limit EA -> infinity of the same deck with EA, GAy, GAz scaled by 1e-2 and 1e-3,
      f(EA) = f_inf - c/EA + O(1/EA^2) (the axial and shear flexibility enter the bending
      frequencies at first order): f_inf = f_3 + (f_2 - f_3) 10/9, its error the second-order
      term, about the product of the two shares (7e-5 x 7e-4 of 1L). The full deck (factor
      1) lies 1e-3 of (f_3 - f_inf) from it; asserted within 2% of |f_3 - f_inf| (2.4e-5 to
      8e-5 of the frequency) plus the round-off bound of the stiff model's frequencies (the
      stale tangent's error was 4.3e-3).
    """
    spec = _iea10_spec(elements)
    f, roundoff = _coned_modes(spec)
    np.testing.assert_allclose(_coned_modes(spec, returned=True)[0],
                               _coned_modes(spec, returned=False)[0], rtol=1e-8, atol=0.0)
    f2 = _coned_modes(_iea10_spec(elements, 1e-2))[0]
    f3 = _coned_modes(_iea10_spec(elements, 1e-3))[0]
    f_inf = f3 + (f2 - f3) * 10.0 / 9.0
    share = np.abs(f3 - f_inf) / f_inf
    print(f"\n{elements} el.: 1F..3F {f} Hz; EA -> inf {f_inf}; 1/EA share of x1e-3 {share}; "
          f"full / limit - 1 {f / f_inf - 1}; round-off {roundoff}")
    assert np.all(np.abs(f / f_inf - 1) <= 0.02 * share + roundoff)
