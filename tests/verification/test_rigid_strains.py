"""Rigid strains converge without a round-off floor (issue 22 item 3: `EA: rigid`, `GAy/GAz:
rigid`).

Glossary: L blade length (m), m mass per length (kg/m), EI bending stiffness (N m^2),
n number of elements, e(n) the relative error of a frequency against its closed form,
p = log(e(n1) / e(n2)) / log(n2 / n1) the observed order between two meshes.

Sources: Thomson, Theory of Vibration with Applications, App. D (clamped-free Euler-Bernoulli
beam, beta_1 L = 1.87510407, the root of cos(x) cosh(x) = -1, solved here to 1e-15); Wright,
Smith, Thresher & Wang 1982 as tabulated by Bir 2009 (Table 3a, `bladecli.verification.data.
WRIGHT`, 4 significant digits); the rigid blade on hinge springs of issue 22
(tests/verification/test_stiff_hinges.py, same closed forms and tolerance).

Tolerances: the lumped inertia's error is O(h^2) with a constant coefficient, so p between any
two meshes is 2 within the O(h^4) of the next term (|p - 2| <= 0.05 from 10 elements on), as
long as round-off stays below it: with EA = GA = 1e12 N on this blade the round-off of the
stiff entries is -8.2e-5 at 80 elements and -8.1e-3 at 1000 (measured), with them rigid the
order holds to 500 elements (e = -3.7e-7; round-off bound of `bladecli.solvers.roundoff`
5e-6). What is left beyond is the Euler-Bernoulli stiffness itself: entries EI / l^3 that a
smooth mode cancels, a bound growing as n^3.5 (6e-5 at 1000 elements, 6.7e-4 at 2000); with
the polish kept and its residuals from the extended congruence the measured error is the
O(h^2) one to 2000 elements (docs/theory.md "Rigid strains").
The Wright table has 4 significant digits, good to one unit of the last (1e-3 absolute) plus
the O(h^2) error at the mesh (2e-5 at 200 elements).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.optimize import brentq

from bladecli.cases.accuracy import solve_with_estimate
from bladecli.model.assembly import assemble
from bladecli.model.quadratic import straight_quadratic
from bladecli.model.spec import RIGID, uniform_spec
from bladecli.solvers.complex_modes import complex_modes
from bladecli.solvers.eigen import modes
from bladecli.units import rad_s_to_rpm
from bladecli.verification import data

BETA1_L = brentq(lambda x: np.cos(x) * np.cosh(x) + 1.0, 1.5, 2.5, xtol=1e-15)
MESHES = (10, 20, 40, 100, 250, 500)


def _cantilever_errors(EA, GA) -> dict[str, np.ndarray]:
    L, m, EIy, EIz = 4.0, 3.0, 2.0e4, 8.0e4
    out: dict[str, list[float]] = {"1F": [], "1L": []}
    for n in MESHES:
        spec = uniform_spec(length=L, m=m, EIy=EIy, EIz=EIz, GJ=1e5, EA=EA, GA=GA, Jx=1e-8,
                            Jy=0.0, Jz=0.0, elements=n)
        r = modes(assemble(spec), rpm=0.0, count=3)
        for label, EI in (("1F", EIy), ("1L", EIz)):
            exact = BETA1_L**2 * np.sqrt(EI / (m * L**4))
            out[label].append(r.by_label(label).omega_rad_s / exact - 1.0)
    return {k: np.array(v) for k, v in out.items()}


@pytest.fixture(scope="module")
def rigid_cantilever() -> dict[str, np.ndarray]:
    return _cantilever_errors(RIGID, RIGID)


@pytest.mark.parametrize("label", ["1F", "1L"])
def test_rigid_cantilever_converges_as_h2_to_500_elements(rigid_cantilever, label) -> None:
    """EA, GAy, GAz rigid: e(n) against 1.8751^2 sqrt(EI / m L^4) keeps its sign and falls as
    n^-2 from 10 to 500 elements (measured: -9.1e-4 at 10, -3.7e-7 at 500)."""
    e = rigid_cantilever[label]
    assert np.all(e < 0.0)
    p = np.log(e[:-1] / e[1:]) / np.log(np.array(MESHES[1:]) / np.array(MESHES[:-1]))
    assert np.all(np.abs(p - 2.0) <= 0.05), p
    assert abs(e[-1]) <= 5e-7


def test_inextensible_cantilever_alone_keeps_the_shear_floor() -> None:
    """EA rigid with GA = 1e12 N: what is left of the floor is the shear stiffness's (the
    error at 1000 elements is far above the O(h^2) 1e-7), which `GAy/GAz: rigid` removes:
    the constraint of each strain does its part, and the axial one is no worse than the
    number it replaces at coarse meshes (10 elements: the same error to 1e-3 of it)."""
    e = _cantilever_errors(RIGID, 1e12)["1F"]
    stiff = _cantilever_errors(1e12, 1e12)["1F"]
    assert abs(e[0] / stiff[0] - 1.0) <= 1e-3
    assert abs(e[-1]) > 1e-5


@pytest.mark.parametrize("lam", [0, 3, 6, 12])
def test_rigid_rotating_cantilever_matches_wright(lam: int) -> None:
    """Wright et al. 1982 (Bir 2009 Table 3a): 1F and 2F at 200 elements within the table's
    rounding plus the O(h^2) error there (measured at lambda = 0: 1F -2.2e-6, 2F -1.1e-5), and
    self-convergence of order 2 over 50, 100, 200 elements. (At 400 the round-off of the
    Euler-Bernoulli stiffness shows on 1F: -1.2e-6 where O(h^2) gives -5.6e-7.)"""
    f = []
    for n in (50, 100, 200):
        spec = uniform_spec(length=31.623, m=100.0, EIy=1.0e8, EIz=1.0e9, GJ=1.0e5, EA=RIGID,
                            GA=RIGID, Jx=0.01, elements=n)
        r = modes(assemble(spec), rpm=rad_s_to_rpm(float(lam)), count=8)
        f.append([m.omega_rad_s for m in r.modes if m.kind == "flap"][:2])
    # the table is non-dimensional: omega sqrt(m L^4 / EI), which is 1.0000141 here
    f = np.array(f) * np.sqrt(100.0 * 31.623**4 / 1.0e8)
    table = np.array(data.WRIGHT[lam][:2])
    # one unit of the table's last digit: its lambda = 0 entry 22.035 is 5.1e-4 above the exact
    # Euler-Bernoulli 22.0345, so the table is good to a unit, not half of one
    assert np.all(np.abs(f[-1] - table) <= 1e-3 + 2e-5 * table), f[-1] - table
    p = np.log2((f[0] - f[1]) / (f[1] - f[2]))
    assert np.all(np.abs(p - 2.0) <= 0.1), p


M, L, W = 10.0, 10.0, 10.0
I = M * L**3 / 3.0
KB, KZ = I * W**2 / 2.0, I * W**2 / 5.0


@pytest.mark.parametrize("GA", [1e14, RIGID], ids=["GA1e14", "GArigid"])
@pytest.mark.parametrize("coriolis", [False, True], ids=["normal", "coriolis"])
@pytest.mark.parametrize("n", (12, 24, 48, 96, 192))
def test_inextensible_stiff_hinged_blade_converges(n: int, coriolis: bool, GA) -> None:
    """The near-rigid blade on flap and lag hinge springs of issue 22 (EI = GJ = 1e12) with
    EA: rigid: 1F and 1L within the lumping's 3e-4 (20 / n)^2 + 3e-6 of w_b^2 = (k_b + W^2 I)
    / I and w_z^2 = k_z / I at every mesh (measured 1L: -2.3e-4 at 12, -9.9e-7 at 192)."""
    s = uniform_spec(length=L, m=M, EIy=1e12, EIz=1e12, GJ=1e12, EA=RIGID, GA=GA, Jx=1e-3,
                     Jy=0.0, Jz=0.0, root="articulated", elements=n)
    spec = dataclasses.replace(s, root_springs=(0.0, 0.0, 0.0, 0.0, KB, KZ), coriolis=coriolis)
    model = assemble(spec)
    rpm = rad_s_to_rpm(W)
    r = (complex_modes(straight_quadratic(model, True), rpm=rpm, count=3) if coriolis
         else modes(model, rpm=rpm, count=3))
    tol = 3e-4 * (20.0 / n) ** 2 + 3e-6
    wb, wz = np.sqrt((KB + W**2 * I) / I), np.sqrt(KZ / I)
    assert abs(r.by_label("1F").omega_rad_s / wb - 1.0) <= tol
    assert abs(r.by_label("1L").omega_rad_s / wz - 1.0) <= tol


@pytest.mark.parametrize("n", [1000, 2000])
@pytest.mark.parametrize("EI", [2.0e4, 2.0e7], ids=["EI2e4", "EI2e7"])
def test_rigid_cantilever_bound_holds_and_no_floor_at_fine_meshes(EI: float, n: int) -> None:
    """EA, GAy, GAz rigid, uniform cantilever (and one 1000 times stiffer in bending and
    torsion) at 1000 and 2000 elements: 1F's error against the Euler-Bernoulli closed form is
    at most its `error_bound`, and it is the O(h^2) error of the coarse meshes, -9.1e-4 (10 /
    n)^2 (`test_rigid_cantilever_converges_as_h2_to_500_elements`), within 1e-6.

    Before (issue 22): 1F was -6.2e-5 off at 1000 elements (above its 6.0e-5 bound: the polish
    of the shift-invert value, 1.2e-4 off in omega^2, was discarded by its 1e-4 window) and
    +9.5e-4 at 2000 (above 6.7e-4: the rounding of the reduced stiffness T^T K T to double,
    whose entries cancel in a bending mode). The polish now keeps a pair whose vector stays
    (MAC >= 0.99) and takes its residuals from the extended-precision congruence (measured
    after: -9.2e-8 at 1000, +4.5e-7 / -1.3e-8 at 2000)."""
    L, m = 4.0, 3.0
    spec = uniform_spec(length=L, m=m, EIy=EI, EIz=4.0 * EI, GJ=5.0 * EI, EA=RIGID, GA=RIGID,
                        Jx=1e-8, Jy=0.0, Jz=0.0, elements=n)
    result, _ = solve_with_estimate(spec, 0.0, 3)
    j = next(i for i, mode in enumerate(result.modes) if mode.label == "1F")
    exact = BETA1_L**2 * np.sqrt(EI / (m * L**4))
    e = result.modes[j].omega_rad_s / exact - 1.0
    assert abs(e) <= result.accuracy.error_bound[j], (e, result.accuracy.error_bound[j])
    assert abs(e - (-9.1e-4 * (10.0 / n) ** 2)) <= 1e-6, e
