"""User loads (``loads:``, issue 25): the deflection under known loads against closed forms.

References, all independent of the model:

* small tip force on a cantilever: w = P L^3 / (3 EI) + P L / GA (Timoshenko);
* uniform distributed load: w = q L^4 / (8 EI) + q L^2 / (2 GA);
* follower tip moment M: the exact solution is a circle of curvature M / EI, tip at
  (L sin(phi) / phi, L (1 - cos(phi)) / phi), phi = M L / EI;
* dead tip force at P L^2 / EI = 1..10: the elastica in elliptic integrals (Bisshopp and
  Drucker 1945; the values Mattiasson 1981 tabulates), `_elastica`;
* the first bending frequency of a cantilever under an axial tip load, dead (Euler) or
  follower (Beck), from the characteristic determinant of EI w'''' + P w'' = m omega^2 w with
  its end conditions (`_axial_determinant`): checks the load stiffness in the modal K.

Tolerances follow the discretisation order measured on the same meshes: the tip-loaded
cantilever's quadratic shape functions and piecewise-linear moment are exact for a point
load (round-off and the O((P L^2/EI)^2) geometric nonlinearity remain); a distributed load
lumped on the finite volumes converges as h^2, the large-deflection states as h^4 (the
finite-volume strains), the lumped-mass frequencies as h^2.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import ellipe, ellipeinc, ellipk, ellipkinc

from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.spec import BladeSpec, UserLoad, uniform_spec
from bladecli.solvers.eigen import modes
from bladecli.solvers.steady import modal_model, solve_steady, steady_result

L, EI, MASS = 10.0, 1.0e6, 10.0
STIFF = 1.0e14
"""EA and GA: the shear and axial compliance P L / GA is 1e-10 of the bending deflection."""
EPS = float(np.finfo(float).eps)


def _cantilever(elements: int, *loads: UserLoad, stiff: float = STIFF) -> BladeSpec:
    spec = uniform_spec(length=L, m=MASS, EIy=EI, EIz=10.0 * EI, elements=elements, EA=stiff,
                        GA=stiff)
    return dataclasses.replace(spec, loads=loads)


def _tip(spec: BladeSpec, rpm: float = 0.0) -> np.ndarray:
    """The tip displacement of the steady state, hub frame, m."""
    blade = NonlinearBlade.of(spec)
    state = solve_steady(blade, rpm * np.pi / 30.0)
    return state.q.reshape(-1, 6)[-1, :3].copy()


def _elastica(alpha: float) -> tuple[float, float, float]:
    """Cantilever under a dead tip force P normal to it, alpha = P L^2 / EI: the tip rotation
    phi0 (rad), the tip's shortening u / L and deflection v / L (Bisshopp and Drucker 1945):
    sqrt(alpha) = K(k) - F(psi1, k), k^2 = (1 + sin phi0) / 2, sin psi1 = 1 / (sqrt(2) k);
    v / L = 1 - 2 (E(k) - E(psi1, k)) / sqrt(alpha), x_tip / L = sqrt(2 sin(phi0) / alpha)."""

    def parts(phi0: float) -> tuple[float, float]:
        m = (1.0 + np.sin(phi0)) / 2.0
        return m, float(np.arcsin(1.0 / np.sqrt(2.0 * m)))

    def f(phi0: float) -> float:
        m, psi1 = parts(phi0)
        return float(ellipk(m) - ellipkinc(psi1, m)) - np.sqrt(alpha)

    phi0 = brentq(f, 1e-9, np.pi / 2 - 1e-12, xtol=1e-15)
    m, psi1 = parts(phi0)
    v = 1.0 - 2.0 * float(ellipe(m) - ellipeinc(psi1, m)) / np.sqrt(alpha)
    return phi0, 1.0 - np.sqrt(2.0 * np.sin(phi0) / alpha), v


def test_the_elastica_reference_reproduces_mattiasson() -> None:
    """The closed form against the values of Mattiasson (1981), Table 1, as usually quoted
    (5 digits): alpha = 1: u/L 0.05643, v/L 0.30172, phi 0.46135; alpha = 10: 0.55500,
    0.81061, 1.43029."""
    for alpha, published in ((1.0, (0.46135, 0.05643, 0.30172)),
                             (10.0, (1.43029, 0.55500, 0.81061))):
        assert np.allclose(_elastica(alpha), published, atol=6e-6)


@pytest.mark.parametrize("frame", ["hub", "section"])
def test_small_tip_force_deflects_as_the_cantilever_formula(frame: str) -> None:
    """P L^3 / (3 EI) + P L / GA at P L^2 / EI = 1e-6 (the geometric nonlinearity is then
    1e-12 of it), flap and lag, on 2 and 10 elements: exact up to round-off (tolerance 1e-9:
    the axial round-off of an EA of 1e12 N, eps EA / P, is below it)."""
    P = 1e-6 * EI / L**2
    for elements in (2, 10):
        u = _tip(_cantilever(elements, UserLoad("point", (1.0, 1.0), (0.0, P, P), frame=frame),
                             stiff=1e12))
        flap = P * L**3 / (3.0 * EI) + P * L / 1e12
        lag = P * L**3 / (30.0 * EI) + P * L / 1e12
        assert u[2] == pytest.approx(flap, rel=1e-9)
        assert u[1] == pytest.approx(lag, rel=1e-9)


def test_distributed_load_converges_to_q_L4_over_8EI_at_order_two() -> None:
    """Uniform q over the whole blade, lumped on the finite volumes: the error falls by 4 per
    halving of h (observed order 2 +- 0.05), and the Richardson extrapolation of the two finest
    meshes is within 1e-6 of q L^4 / (8 EI) (its error is the h^4 term, ~ the square of the
    fine mesh's 3.5e-4)."""
    q = 1e-4 * EI / L**3  # q L^3 / EI = 1e-4: linear to 1e-8
    exact = q * L**4 / (8.0 * EI) + q * L**2 / (2.0 * STIFF)
    errors = []
    for elements in (8, 16, 32):
        w = _tip(_cantilever(elements, UserLoad("distributed", (0.0, 1.0), (0.0, 0.0, q))))[2]
        errors.append(w / exact - 1.0)
    order = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    print(f"\nuniform load: relative errors {errors}, observed orders {order}")
    assert np.all(np.abs(order - 2.0) < 0.05)
    assert abs((4.0 * errors[2] - errors[1]) / 3.0) < 1e-6


def test_partial_distributed_load_matches_the_beam_formula() -> None:
    """q on [a L, L] only, a = 0.4: by superposition (the whole span's q L^4 / (8 EI) less
    the load on [0, b], b = a L, whose tip deflection is q b^4 / (8 EI) + q b^3 (L - b) /
    (6 EI)), w = q L^4 (3 - 4 a^3 + a^4) / (24 EI); the load's inner end on an element
    boundary (`breakpoints`); order 2 in h with the same Richardson bound as the uniform
    load."""
    a = 0.4
    q = 1e-4 * EI / L**3
    exact = q * L**4 * (3.0 - 4.0 * a**3 + a**4) / (24.0 * EI)
    errors = []
    for elements in (10, 20, 40):
        w = _tip(_cantilever(elements, UserLoad("distributed", (a, 1.0), (0.0, 0.0, q))))[2]
        errors.append(w / exact - 1.0)
    print(f"\npartial load: relative errors {errors}")
    assert abs((4.0 * errors[2] - errors[1]) / 3.0) < 1e-6
    assert abs(errors[2]) < abs(errors[1]) / 3.5


@pytest.mark.parametrize("phi", [1.0, np.pi])
def test_follower_tip_moment_bends_the_cantilever_into_a_circle(phi: float) -> None:
    """M = phi EI / L about -y (turning the tip toward +z; a pure moment strains no axial or
    shear stiffness, here 1e10 N): the tip at
    (L sin(phi)/phi, L (1 - cos(phi))/phi). Observed order 4 (+- 0.2) over 4, 8, 16 elements,
    and at 16 elements within 4e-7 L (measured 2.2e-7 at pi, 3.4e-9 at 1)."""
    M = phi * EI / L
    exact = np.array([L * np.sin(phi) / phi, 0.0, L * (1.0 - np.cos(phi)) / phi])
    errors = []
    for elements in (4, 8, 16):
        u = _tip(_cantilever(elements, UserLoad("point", (1.0, 1.0), moment=(0.0, -M, 0.0),
                                                frame="section"), stiff=1e10))
        errors.append(float(np.linalg.norm(np.array([L, 0.0, 0.0]) + u - exact)) / L)
    order = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    print(f"\nfollower moment phi = {phi:.4f}: errors / L {errors}, orders {order}")
    assert np.all(np.abs(order - 4.0) < 0.3)
    assert errors[-1] < 4e-7


def test_follower_tip_moment_of_a_full_turn_closes_the_circle() -> None:
    """phi = 2 pi: the tip comes back to the root (the continuation in the load factor at
    rest takes the blade through a full turn in steps of at most 0.5 rad per Newton step)."""
    M = 2.0 * np.pi * EI / L
    u = _tip(_cantilever(8, UserLoad("point", (1.0, 1.0), moment=(0.0, -M, 0.0),
                                     frame="section"), stiff=1e10))
    assert np.linalg.norm(np.array([L, 0.0, 0.0]) + u) < 1e-9 * L


def test_a_dead_tip_moment_about_the_bending_axis_equals_the_follower() -> None:
    """In plane bending about y the section turns about y, so a follower moment about y keeps
    its hub-frame direction: the dead and follower tip moments of phi = 1 give the same state
    (a follower moment applied as R^T m, or in the hub frame's place, would not)."""
    M = EI / L
    tips = [_tip(_cantilever(16, UserLoad("point", (1.0, 1.0), moment=(0.0, -M, 0.0),
                                          frame=frame), stiff=1e10))
            for frame in ("hub", "section")]
    assert np.allclose(tips[0], tips[1], atol=1e-9 * L)


@pytest.mark.parametrize("alpha", [1.0, 2.0, 5.0, 10.0])
def test_dead_tip_force_against_the_elastica(alpha: float) -> None:
    """Dead tip force along z, P L^2 / EI = alpha: tip shortening and deflection against
    `_elastica` at 32 elements within 2e-7 L, the error falling as h^4 from 16 elements
    (observed order 4 +- 0.2; measured 1.7e-6 and 1.0e-7 L at alpha 10, 1.6e-8 and 9.6e-10 at
    alpha 1)."""
    _, u_ref, v_ref = _elastica(alpha)
    P = alpha * EI / L**2
    errors = []
    for elements in (16, 32):
        u = _tip(_cantilever(elements, UserLoad("point", (1.0, 1.0), (0.0, 0.0, P))))
        errors.append(float(np.hypot(-u[0] / L - u_ref, u[2] / L - v_ref)))
    print(f"\nelastica alpha = {alpha:g}: errors / L {errors}")
    assert errors[1] < 2e-7
    assert abs(np.log2(errors[0] / errors[1]) - 4.0) < 0.2


def _axial_determinant(omega: float, P: float, follower: bool) -> float:
    """Characteristic determinant of a clamped-free Euler-Bernoulli beam under a compressive
    axial tip load P (negative: tension): EI w'''' + P w'' - m omega^2 w = 0, w = A (cosh l1 x -
    cos l2 x) + B (sinh l1 x - l1 / l2 sin l2 x) (clamped root), with w''(L) = 0 and
    EI w'''(L) + P w'(L) = 0 (dead load, it keeps its direction) or w'''(L) = 0 (follower
    load along the tangent: Beck's column)."""
    a, b = P / EI, MASS * omega**2 / EI
    r = np.sqrt(a * a + 4.0 * b)
    l1, l2 = np.sqrt((r - a) / 2.0), np.sqrt((r + a) / 2.0)
    c1, s1, c2, s2 = np.cosh(l1 * L), np.sinh(l1 * L), np.cos(l2 * L), np.sin(l2 * L)
    d2 = (l1**2 * c1 + l2**2 * c2, l1**2 * s1 + l1 * l2 * s2)
    d3 = [l1**3 * s1 - l2**3 * s2, l1**3 * c1 + l1 * l2**2 * c2]
    if not follower:
        d1 = (l1 * s1 + l2 * s2, l1 * c1 - l1 * c2)
        d3 = [d3[0] + a * d1[0], d3[1] + a * d1[1]]
    return float(d2[0] * d3[1] - d2[1] * d3[0])


def _first_root(P: float, follower: bool) -> float:
    grid = np.linspace(0.05, 40.0, 800)
    values = [_axial_determinant(w, P, follower) for w in grid]
    for i in range(grid.size - 1):
        if np.sign(values[i]) != np.sign(values[i + 1]):
            return brentq(_axial_determinant, grid[i], grid[i + 1], args=(P, follower),
                          xtol=1e-14)
    raise AssertionError("no root")


def test_axial_reference_reduces_to_the_unloaded_cantilever() -> None:
    """At P = 0 the determinant's first root is (1.8751)^2 sqrt(EI / (m L^4)) (Thomson)."""
    assert _first_root(0.0, False) == pytest.approx(3.5160153 * np.sqrt(EI / (MASS * L**4)),
                                                    rel=1e-7)


@pytest.mark.parametrize("follower", [False, True])
@pytest.mark.parametrize("ratio", [-1.0, 0.5, 0.9])
def test_modes_about_an_axially_loaded_state(follower: bool, ratio: float) -> None:
    """First flap frequency of the cantilever under an axial tip load P = ratio P_euler
    (P_euler = pi^2 EI / (4 L^2), compression > 0), dead or follower, about the loaded state.
    The load stiffness of the follower load (eq. L3) changes it by up to 70 % (Beck: a
    compressive follower load raises it); without that term the follower case would equal
    the dead one. Order 2 (+- 0.1) over 16 and 32 elements (the lumped mass), and the
    Richardson extrapolation within 3e-6 of the determinant's root (measured 4e-7; divided by
    1 - P / P_euler in compression, whose omega^2 is about proportional to it). EA = 1e12
    N: the state is an axial strain P / EA, which the steady state's step criterion resolves
    to 1e-12 m (`STEP_ATOL`), i.e. the tension to EA 1e-12 / L; at EA = 1e14 N that is 4e-4 of
    it and spoils the order (measured)."""
    P = ratio * np.pi**2 * EI / (4.0 * L**2)
    exact = _first_root(P, follower)
    frame = "section" if follower else "hub"
    errors = []
    for elements in (8, 16, 32):
        spec = _cantilever(elements, UserLoad("point", (1.0, 1.0), (-P, 0.0, 0.0), frame=frame),
                           stiff=1e12)
        blade = NonlinearBlade.of(spec)
        result = modes(modal_model(blade, solve_steady(blade, 0.0)), rpm=0.0, count=3)
        flap = next(m for m in result.modes if m.kind == "flap")
        errors.append(flap.omega_rad_s / exact - 1.0)
    order = np.log2(errors[1] / errors[2])
    print(f"\naxial load {ratio:+.1f} P_euler, {frame}: reference {exact:.6f} rad/s, "
          f"errors {errors}, order {order:.3f}")
    assert abs(order - 2.0) < 0.1
    # near buckling omega^2 ~ (1 - P / P_euler): a relative stiffness error is amplified
    assert abs((4.0 * errors[2] - errors[1]) / 3.0) < 3e-6 / (1.0 - max(ratio, 0.0))


def test_jacobian_with_loads_equals_the_complex_step_of_the_residual() -> None:
    """`jacobian` (the load blocks of eq. L3 added to the node blocks, the root's moment in
    the turn of its hinge axes) against the complex step of the whole residual
    (`_jacobian_coloured`), on a curved, coned, twisted blade with a hinged root at a random
    state, with dead and follower point and distributed loads, one at the root node: exact
    to round-off both (tolerance 1e3 eps of the largest entry; the load terms are 1e-4 of
    it, 1e8 times the tolerance), and with the load factor of the continuation."""
    from tests.verification.test_steady_state import _random_blade, _random_state

    base = _random_blade().spec
    loads = (UserLoad("point", (1.0, 1.0), (3e3, -2e3, 4e3), (500.0, -800.0, 300.0), "section"),
             UserLoad("point", (0.0, 0.0), (1e3, 1e3, 1e3), (2e3, -3e3, 1e3), "section"),
             UserLoad("point", (0.6, 0.6), (1e3, 2e3, -5e3), (100.0, 200.0, 300.0), "hub"),
             UserLoad("distributed", (0.1, 0.9), (200.0, 300.0, -400.0), (50.0, 20.0, 10.0),
                      "section"),
             UserLoad("distributed", (0.2, 0.5), (-100.0, 50.0, 80.0), (5.0, 2.0, 1.0), "hub"))
    blade = NonlinearBlade.of(dataclasses.replace(base, loads=loads))
    q = _random_state(blade)
    w2 = 30.0**2
    J = blade.jacobian(q, w2).toarray()
    reference = blade._jacobian_coloured(q, w2).toarray()
    tol = 1e3 * EPS * np.abs(reference).max()
    assert np.abs(J - reference).max() <= tol
    unloaded = blade.jacobian(q, w2, load_factor=0.0).toarray()
    assert np.abs(J - unloaded).max() > 1e6 * tol  # the load terms count, far above it
    # the load factor scales the external loads and their tangent, and only them
    partial = blade.jacobian(q, w2, load_factor=0.37).toarray()
    assert np.allclose(partial, unloaded + 0.37 * (J - unloaded), rtol=0.0,
                       atol=1e3 * EPS * np.abs(J).max())
    r1 = blade.residual(q, 900.0)
    r0 = blade.residual(q, 900.0, load_factor=0.0)
    rh = blade.residual(q, 900.0, load_factor=0.5)
    assert np.allclose(rh, 0.5 * (r0 + r1), rtol=0.0, atol=1e3 * EPS * np.abs(r1).max())


def test_lumped_loads_sum_to_the_applied_resultant() -> None:
    """The node loads of a distributed load add up to q times the arc length of its interval,
    on a curved (prebent, swept) axis as well (arc length, not span): the lumping's lengths."""
    from tests.verification.test_steady_state import _random_blade

    base = _random_blade()
    spec = dataclasses.replace(base.spec, loads=(
        UserLoad("distributed", (0.15, 0.8), (1.0, 2.0, 3.0), (4.0, 5.0, 6.0), "hub"),))
    blade = NonlinearBlade.of(spec)
    ext = blade.external[0]
    axis = blade.axis
    # the axis is straight between its rows: the polyline through them is exact
    s = np.unique(np.concatenate([[0.15, 0.8], axis.span[(axis.span > 0.15) & (axis.span < 0.8)]]))
    assert s.size > 2
    arc = float(np.sum(np.linalg.norm(np.diff(axis.points(s), axis=0), axis=1)))
    assert np.allclose(ext.hub.sum(axis=0), arc * np.arange(1.0, 7.0), rtol=1e-9)


def test_static_report_balances_the_loads_on_the_hub() -> None:
    """The root loads of the report equal the resultant of the applied loads at the deflected
    state (every node in equilibrium), at 30 rpm with the centrifugal load: force and moment
    about the root, to the state's residual."""
    P = 0.5 * EI / L**2
    spec = dataclasses.replace(_cantilever(
        12, UserLoad("point", (1.0, 1.0), (0.0, 0.3 * P, P), frame="hub"),
        UserLoad("distributed", (0.5, 1.0), (0.0, 0.2 * P / L, 0.0), frame="section"),
        stiff=1e10), rpm=30.0)
    blade = NonlinearBlade.of(spec)
    state = solve_steady(blade, np.pi)
    report = steady_result(blade, state)
    x, _, R = blade.configuration(state.q[None])
    applied = np.pi**2 * blade.centrifugal_loads(x, R)[0] + blade.external[0].loads(x, R, 0.0)[0]
    arm = x[0] - x[0, 0]
    force = applied[:, :3].sum(axis=0)
    moment = (np.cross(arm, applied[:, :3]) + applied[:, 3:]).sum(axis=0)
    scale = np.abs(force).max()
    assert np.allclose(report.root_force, force, rtol=0.0, atol=1e-8 * scale)
    assert np.allclose(report.root_moment, moment, rtol=0.0, atol=1e-8 * scale * L)
    assert report.largest_load_n > P


@pytest.mark.parametrize("name", ["EIy", "m", "EIz@0.5:1"])
def test_sensitivities_about_a_loaded_state_match_finite_differences(name: str) -> None:
    """d omega / dp about the state under a follower tip force (tension 0.5 P_euler) and a
    dead flap force (P L^2 / EI = 0.5), at 30 rpm: the analytic route (the change of the state
    from the static tangent, the external loads off the parameter blade) against central
    differences of re-solved states on the same mesh, Richardson-extrapolated; tolerance as in
    test_steady_sensitivity.py (1e-5 relative, or 4 times the difference's own error
    estimate)."""
    from bladecli.model.derivatives import Parameter, perturbed_spec, reference_value
    from bladecli.solvers.sensitivity import frequency_sensitivities
    from bladecli.solvers.steady import steady_derivatives

    P = np.pi**2 * EI / (4.0 * L**2)
    spec = dataclasses.replace(_cantilever(
        10, UserLoad("point", (1.0, 1.0), (0.5 * P, 0.0, 0.0), frame="section"),
        UserLoad("distributed", (0.3, 1.0), (0.0, 0.0, 0.5 * EI / L**3), frame="hub"),
        stiff=1e10), rpm=30.0)
    labels = ("1F", "1L", "2F")
    blade = NonlinearBlade.of(spec)
    mesh = blade.mesh
    state = solve_steady(blade, np.pi)
    result = frequency_sensitivities(
        modal_model(blade, state), name, ",".join(labels), rpm=30.0,
        derivatives=lambda p: steady_derivatives(blade, state, p))
    p = Parameter.parse(name)

    def omegas(s: BladeSpec) -> np.ndarray:
        b = NonlinearBlade.of(s, mesh=mesh)
        res = modes(modal_model(b, solve_steady(b, np.pi)), rpm=30.0, count=6)
        return np.array([res.by_label(label).omega_rad_s for label in labels])

    def central(h: float) -> np.ndarray:
        return (omegas(perturbed_spec(spec, p, h)) - omegas(perturbed_spec(spec, p, -h))) / (
            2.0 * h)

    h = 1e-3 * reference_value(spec, p)[0]
    d1, d2 = central(h), central(0.5 * h)
    fd = (4.0 * d2 - d1) / 3.0
    ours = np.array([next(e.d_omega_dp for e in result.entries if e.label == label)
                     for label in labels])
    tol = np.maximum(1e-5 * np.abs(fd), 4.0 * np.abs(d2 - d1) * 4.0 / 3.0)
    # a derivative that is 0 (1F, 2F against EIz) leaves the differences' round-off: the
    # polished omegas repeat to about 1e-15 relative (the polish's last update), so a central
    # difference carries up to ~1e-15 omega / h; 10 times that is allowed (d1 and d2 can
    # carry the same noise, and then their difference does not show it)
    tol = np.maximum(tol, 1e-14 * np.abs(omegas(spec)) / h)
    assert np.all(np.abs(ours - fd) <= tol), (ours, fd, (ours - fd) / fd)


def test_structural_damping_about_a_loaded_state_ignores_the_loads() -> None:
    """The viscous matrix of stiffness-proportional damping (diag(mu) D times the strain
    rates) depends on the state and the sections only: with follower loads on the blade it is
    the unloaded blade's at the same state (a load stiffness in it would damp or excite a
    mode by the load, which a viscous section does not)."""
    from bladecli.model.damping import steady_structural_damping_matrix

    P = np.pi**2 * EI / (4.0 * L**2)
    loaded = NonlinearBlade.of(_cantilever(
        6, UserLoad("point", (1.0, 1.0), (0.5 * P, 0.3 * P, -0.2 * P), (100.0, 200.0, 50.0),
                    frame="section"), stiff=1e10))
    unloaded = dataclasses.replace(loaded, external=())
    q = solve_steady(loaded, 0.0).q
    assert np.abs(q).max() > 1e-3
    mu = np.full(6, 1e-3)
    C = steady_structural_damping_matrix(loaded, q, mu).toarray()
    C0 = steady_structural_damping_matrix(unloaded, q, mu).toarray()
    assert np.abs(C).max() > 0.0
    assert np.array_equal(C, C0)
