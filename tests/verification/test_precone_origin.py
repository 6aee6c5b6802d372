"""Where the precone starts: ``rotor.precone_origin: apex | root`` (issue 22, item 4).

Glossary (SI). Hub frame: x radial in the rotor plane, z along the angular velocity Omega = W.
b_p precone (the flap spring's neutral: the springs act on the hinge angles, zero in the coned
root frame); e hinge radius in the rotor plane; L blade length from the hinges; s distance from
the hinges along the blade; I = sum m s^2, S1 = sum m s about the hinges (the model's lumped
bodies); b0 equilibrium coning (angle of the blade above the rotor plane); k_b, k_z flap and lag
hinge springs; K_b, K_z the flap and lag stiffness about b0; w_b, w_z flap and lag frequencies;
G = 2 W I sin b0 the Coriolis coupling of flap and lag; c lag damper (root_dampers.rz);
delta(EI) = value / exact - 1 the flexibility of the 'rigid' blade; ro the round-off of a
frequency (`_roundoff`).

Geometry (eq. G1, docs/theory.md): ``apex`` puts the root root_radius along the coned pitch axis
from the rotor apex (ElastoDyn, BModes): hinges at in-plane radius root_radius cos b_p. ``root``
puts a hub arm of root_radius in the rotor plane and starts the precone at the hinges: in-plane
radius root_radius (hingeless and articulated helicopter hubs, MBDyn hub arms).

Source: the closed form of a rigid blade on flap and lag hinge springs at in-plane radius e,
flap hinge inboard of lag (issue 22), from the potential
``V = k_b (b - b_p)^2 / 2 - W^2/2 sum m |P r|^2`` with P r = (e + s cos b, 0):
equilibrium ``k_b (b0 - b_p) + W^2 sin b0 (e S1 + I cos b0) = 0``,
``K_b = k_b + W^2 (e S1 cos b0 + I cos 2 b0)``, ``K_z = k_z + W^2 (e S1 cos b0 - I sin^2 b0)``
(lag axis normal to the coned blade), ``w^2 = K / I`` in vacuo, tip height L sin b0 above the
hinges; with Coriolis forces ``(I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2 = 0``.

Tolerances. With the model's own I and S1 the closed form is exact for the discrete rigid blade;
what is left is its elasticity, delta(EI) ~ 3e-6 at EI = GJ = EA = GA = 1e10 (EA = 25 EI/L^2:
not so stiff that the round-off of K, eps ||K|| / K_z ~ 1e-8 here, grows past the tolerance),
which scales as 1/EI. The Richardson value v10 + (v10 - v9)/9 from EI = 1e10 and 1e9 leaves its
second order, about 10 delta10^2 < delta9^2 (~1e-9), plus the round-off: of the steady state
(1e-12 allowed) and of the frequencies (ro, x 4 for two random draws, with the weights 10/9 and
1/9), and the sections' rotary inertia the closed form leaves out (Jz L / I = 1.2e-8).
Measured numbers are printed (pytest -s).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from bladecli.cases.fanplot import run_fanplot
from bladecli.cases.runner import run_modes, run_sensitivity
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.quadratic import steady_quadratic
from bladecli.model.spec import BladeSpec, uniform_spec
from bladecli.solvers.complex_modes import complex_modes
from bladecli.solvers.eigen import modes
from bladecli.solvers.steady import modal_model, solve_steady
from bladecli.units import rad_s_to_rpm
from tests.verification.test_steady_state import _roundoff

EPS = float(np.finfo(float).eps)
DECKS = Path(__file__).resolve().parents[2] / "decks"

E, L, MASS, W, BP_DEG = 0.3, 5.0, 10.0, 10.0, 8.0
BP = np.deg2rad(BP_DEG)
I_CONT = MASS * L**3 / 3.0
KB, KZ = I_CONT * W**2 / 2.0, I_CONT * W**2 / 4.0
RPM = rad_s_to_rpm(W)
JX = 1e-6
"""Section rotary inertia, kg m: Jz L / I = 1.2e-8, left out of the closed form."""
ROTARY = JX * L / I_CONT


def _spec(EI: float, origin: str, root_radius: float, *, c: float = 0.0, coriolis: bool = False,
          precone_deg: float = BP_DEG, elements: int = 10) -> BladeSpec:
    """The 'rigid' blade (EI = GJ = EA = GA) on flap and lag hinge springs."""
    spec = uniform_spec(length=L, m=MASS, EIy=EI, EIz=EI, GJ=EI, EA=EI, GA=EI, Jx=JX, rpm=RPM,
                        root_radius=root_radius, root="articulated", elements=elements)
    return dataclasses.replace(
        spec, precone_deg=precone_deg, precone_origin=origin, steady_state="nonlinear",
        root_springs=(0.0, 0.0, 0.0, 0.0, KB, KZ), root_dampers=(0.0, 0.0, 0.0, 0.0, 0.0, c),
        coriolis=coriolis)


def closed_form(I: float, S1: float, e: float) -> tuple[np.ndarray, float, float]:
    """([b0, w_z, w_b, tip height L sin b0], K_b, K_z) of the rigid blade, hinges at in-plane
    radius e."""
    w2 = W**2
    b0 = brentq(lambda b: KB * (b - BP) + w2 * np.sin(b) * (e * S1 + I * np.cos(b)), -BP, BP,
                xtol=1e-16, rtol=4 * EPS)
    Kb = KB + w2 * (e * S1 * np.cos(b0) + I * np.cos(2 * b0))
    Kz = KZ + w2 * (e * S1 * np.cos(b0) - I * np.sin(b0) ** 2)
    return np.array([b0, np.sqrt(Kz / I), np.sqrt(Kb / I), L * np.sin(b0)]), Kb, Kz


def _quartic(I: float, Kb: float, Kz: float, c: float, G: float) -> np.ndarray:
    """Roots with Im s > 0 of (I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2, ascending |s|."""
    coef = np.polymul([I, 0.0, Kb], [I, c, Kz]) + np.array([0.0, 0.0, G**2, 0.0, 0.0])
    roots = np.roots(coef)
    roots = roots[roots.imag > 0]
    return roots[np.argsort(np.abs(roots))]


def _run(spec: BladeSpec) -> dict:
    """Steady state, the two hinge modes (normal, or complex with Coriolis/damper), the
    model's I and S1 about the hinges; values in `closed_form`'s order, tip height above the
    rotor plane (the hub frame's z)."""
    blade = NonlinearBlade.of(spec)
    state = solve_steady(blade, W)
    model = modal_model(blade, state)
    x, _, _ = blade.configuration(state.q[None])
    d = np.linalg.norm(blade.X - blade.X[0], axis=1)
    out = {"blade": blade, "model": model, "root": blade.X[0].copy(),
           "residual": state.residual,
           "I": float(np.sum(blade.bodies.m * d**2)), "S1": float(np.sum(blade.bodies.m * d))}
    normal = modes(model, rpm=RPM, count=2)
    out["labels"] = [m.label for m in normal.modes]
    # positive ry turns the blade down: the hinge angle b0 - b_p is -ry
    out["values"] = np.array([BP - state.q[4], *(m.omega_rad_s for m in normal.modes),
                              x[0, -1, 2]])
    if spec.complex_modes:
        r = complex_modes(steady_quadratic(blade, state.q, model), rpm=RPM, count=3)
        out["s"] = np.array([r.by_label("1L").eigenvalue, r.by_label("1F").eigenvalue])
    return out


def _richardson(v10: np.ndarray, v9: np.ndarray) -> np.ndarray:
    """Extrapolation of the flexibility delta ~ 1/EI from EI = 1e10 and 1e9 to EI = inf."""
    return v10 + (v10 - v9) / 9.0


@pytest.fixture(scope="module")
def root() -> dict:
    """``precone_origin: root``, hub arm e: EI = 1e9 and 1e10, 10 elements."""
    return {EI: _run(_spec(EI, "root", E)) for EI in (1e9, 1e10)}


def _tolerance(r9: dict, r10: dict, exact: np.ndarray) -> np.ndarray:
    """delta9^2 (the Richardson value's remainder), the steady state's round-off, and for the
    frequencies their round-off and the rotary inertia (see the module docstring)."""
    delta9 = r9["values"] / exact - 1.0
    tol = delta9**2 + 1e-12
    ro10, ro9 = _roundoff(r10["model"], RPM, 2), _roundoff(r9["model"], RPM, 2)
    tol[1:3] += 4.0 * (10.0 / 9.0 * ro10 + ro9 / 9.0) + ROTARY
    return tol


def test_root_origin_against_the_closed_form(root: dict) -> None:
    """Coning b0, w_z, w_b and the tip height of the hub-arm blade, with the model's I, S1."""
    r9, r10 = root[1e9], root[1e10]
    assert r10["labels"] == ["1L", "1F"]
    # the hinges are in the rotor plane, at the end of the hub arm
    assert np.array_equal(r10["root"], np.array([E, 0.0, 0.0]))
    exact, _, _ = closed_form(r10["I"], r10["S1"], E)
    err = _richardson(r10["values"], r9["values"]) / exact - 1.0
    tol = _tolerance(r9, r10, exact)
    delta10 = r10["values"] / exact - 1.0
    print(f"\nroot origin, e = {E} m, b_p = {BP_DEG} deg: exact [b0, w_z, w_b, tip z] = {exact}")
    print(f"  delta at EI = 1e10: {delta10}\n  Richardson error {err}, tolerance {tol}")
    assert np.all(np.abs(err) <= tol)
    # the check resolves the blade's elasticity (without the extrapolation it would fail),
    # and EI = 1e10 is rigid to ~3e-6, as chosen
    assert np.all(np.abs(delta10) > 2.0 * tol)
    assert np.all(np.abs(delta10) < 1e-5)


def test_apex_origin_is_the_closed_form_with_e_along_the_coned_axis(root: dict) -> None:
    """``apex`` with the same root_radius puts the hinges at in-plane radius e cos b_p.

    It matches the closed form with e cos b_p to the same tolerance, and differs from the
    ``root`` blade (closed form with e) by what the closed form says: the hinge offset's share
    of the centrifugal stiffness, W^2 e S1 (1 - cos b_p) cos b0 / K, ~1e-3 here, far above the
    tolerance.
    """
    a9, a10 = (_run(_spec(EI, "apex", E)) for EI in (1e9, 1e10))
    assert np.allclose(a10["root"], E * np.array([np.cos(BP), 0.0, np.sin(BP)]), rtol=0,
                       atol=4 * EPS)
    exact, _, _ = closed_form(a10["I"], a10["S1"], E * np.cos(BP))
    # the tip height of the apex blade is measured from the hinges, which sit e sin b_p high
    a9["values"][3] -= a9["root"][2]
    a10["values"][3] -= a10["root"][2]
    err = _richardson(a10["values"], a9["values"]) / exact - 1.0
    tol = _tolerance(a9, a10, exact)
    r9, r10 = root[1e9], root[1e10]
    root_exact, _, _ = closed_form(r10["I"], r10["S1"], E)
    predicted = exact / root_exact - 1.0
    measured = _richardson(a10["values"], a9["values"]) / _richardson(r10["values"],
                                                                      r9["values"]) - 1.0
    print(f"\napex origin, root_radius {E} m: exact {exact}\n  Richardson error {err}, "
          f"tolerance {tol}\n  apex / root - 1: predicted {predicted}, measured {measured}")
    assert np.all(np.abs(err) <= tol)
    assert np.all(np.abs(measured - predicted) <= 2.0 * tol)
    assert np.all(np.abs(predicted) > 100.0 * tol)


def test_apex_at_e_over_cos_bp_is_the_root_blade_shifted_along_the_shaft(root: dict) -> None:
    """``apex`` with root_radius e / cos b_p has its hinges at in-plane radius e, e tan b_p
    above the rotor plane: the same blade as ``root`` with e, shifted along the rotation axis,
    which neither the centrifugal nor the Coriolis forces see. The modes agree to round-off
    (ro of both, x 4 for two draws) plus what the two steady states' own errors give (their
    relative residuals, 2e-9, bound the relative error of the loads and so of the stiffness
    about the hinges, half of it on a frequency; measured 7e-12, the change of the frequencies
    when Newton is run on to 1e-15), the coning to the steady state's (1e-12): the basis of the
    exports' conversion (`blade export elastodyn` of a ``root`` deck). (Before the hinge
    coordinates of the steady state, ro of the nodal tangent, 1e-11, hid the state's part.)"""
    r10 = root[1e10]
    a10 = _run(_spec(1e10, "apex", E / np.cos(BP)))
    diff = a10["values"] / r10["values"] - 1.0
    ro = _roundoff(r10["model"], RPM, 2) + _roundoff(a10["model"], RPM, 2)
    tip = (a10["values"][3] - a10["root"][2]) / r10["values"][3] - 1.0
    print(f"\napex at e / cos b_p against root at e: b0 {diff[0]:.2e}, w {diff[1:3]}, tip {tip:.2e}"
          f"; round-off {ro}")
    assert a10["root"][0] == pytest.approx(E, rel=4 * EPS)
    assert abs(diff[0]) <= 1e-12 and abs(tip) <= 1e-12
    state = 0.5 * (r10["residual"] + a10["residual"])
    assert np.all(np.abs(diff[1:3]) <= 4.0 * ro + state)


@pytest.mark.parametrize("zeta", [0.0, 0.1])
def test_root_origin_with_coriolis_and_lag_damper(zeta: float) -> None:
    """``--coriolis``: (I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2 = 0, G = 2 W I sin b0, with
    the model's I, S1 and the closed form's b0, K_b, K_z; lag damper 0 and 10% of critical.

    The coupling to the elastic modes is a flexibility like the others (delta ~ 1/EI): the same
    Richardson extrapolation, tolerance delta9^2 of |s| plus 4 ro (the normal modes' round-off,
    the complex eigenvalue's first-order twin) and the rotary inertia. Without the damper the
    system is gyroscopic and conservative: Re s / |s| at round-off (1e-12).
    """
    c = 2.0 * zeta * np.sqrt(I_CONT * KZ)
    r9, r10 = (_run(_spec(EI, "root", E, c=c, coriolis=True)) for EI in (1e9, 1e10))
    (b0, _, _, _), Kb, Kz = closed_form(r10["I"], r10["S1"], E)
    exact = _quartic(r10["I"], Kb, Kz, c, 2.0 * W * r10["I"] * np.sin(b0))
    err = np.abs(_richardson(r10["s"], r9["s"]) / exact - 1.0)
    delta9 = np.abs(r9["s"] / exact - 1.0)
    ro = _roundoff(r10["model"], RPM, 2)
    tol = delta9**2 + 4.0 * (10.0 / 9.0 + 1.0 / 9.0) * ro + ROTARY
    # the Coriolis coupling moves both roots by ~3e-3 from the normal modes: resolved
    uncoupled = np.array([np.sqrt(Kz / r10["I"]), np.sqrt(Kb / r10["I"])])
    shift = np.abs(exact) / uncoupled - 1.0
    print(f"\nroot origin, Coriolis, lag damper {100 * zeta:g}%: exact s {exact}\n  "
          f"|s| shift by G {shift}; Richardson error {err}, tolerance {tol}")
    assert np.all(err <= tol)
    assert np.all(np.abs(shift) > 100.0 * tol)
    if c == 0.0:
        assert np.all(np.abs(r10["s"].real) <= 1e-12 * np.abs(r10["s"]))
    else:
        assert np.all(r10["s"].real < 0.0)


# ----------------------------------------------------------------------------------------------
# at zero precone the two origins are the same blade, bit for bit


def _coned_deck(tmp_path: Path, origin: str, precone: float) -> Path:
    """decks/coned-hingeless.yaml (prebend, sweep, twist) with the given precone and origin."""
    text = (DECKS / "coned-hingeless.yaml").read_text(encoding="utf-8")
    old = "  precone: 2.5 "
    assert old in text
    text = text.replace(old, f"  precone_origin: {origin}\n  precone: {precone} ", 1)
    path = tmp_path / f"{origin}-{precone}.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_zero_precone_root_equals_apex_exactly(tmp_path: Path) -> None:
    """A curved blade (solved about its steady state) and the straight linear model: the same
    geometry, steady state, frequencies and shapes, to the last bit."""
    apex, root = (load_deck(_coned_deck(tmp_path, o, 0.0)) for o in ("apex", "root"))
    sa, sr = to_spec(apex), to_spec(root)
    assert sa.needs_steady_solve and sr.needs_steady_solve  # prebend and sweep
    assert np.array_equal(NonlinearBlade.of(sa).X, NonlinearBlade.of(sr).X)
    ra, rr = run_modes(apex, count=6), run_modes(root, count=6)
    assert [m.frequency_hz for m in ra.modes] == [m.frequency_hz for m in rr.modes]
    assert all(np.array_equal(a.shape, b.shape) for a, b in zip(ra.modes, rr.modes, strict=True))
    assert ra.steady is not None and rr.steady is not None
    assert np.array_equal(ra.steady.position, rr.steady.position)
    # the radial blade's linear model does not depend on the origin at all
    straight = [dataclasses.replace(_spec(1e10, o, E, precone_deg=0.0), steady_state="auto")
                for o in ("apex", "root")]
    ma, mr = (assemble(s) for s in straight)
    for name in ("M", "K0", "K2"):
        assert (getattr(ma, name) != getattr(mr, name)).nnz == 0


def test_a_coned_deck_depends_on_its_origin(tmp_path: Path) -> None:
    """The shipped deck's numbers are those of ``apex`` (the default), and ``root`` moves them
    (by the hinge offset's share of the centrifugal stiffness, ~1e-5 relative here)."""
    shipped = run_modes(load_deck(DECKS / "coned-hingeless.yaml"), count=4)
    apex = run_modes(load_deck(_coned_deck(tmp_path, "apex", 2.5)), count=4)
    root = run_modes(load_deck(_coned_deck(tmp_path, "root", 2.5)), count=4)
    f = np.array([[m.frequency_hz for m in r.modes] for r in (shipped, apex, root)])
    assert np.array_equal(f[0], f[1])
    assert np.all(np.abs(f[2] / f[1] - 1.0) > 1e-7)


# ----------------------------------------------------------------------------------------------
# every analysis follows the origin: fan plot, complex modes, sensitivities


ROOT_DECK = """\
name: rigid blade on a hub arm
rotor:
  radius: {radius}
  root_radius: {e}
  precone: {bp}
  precone_origin: root
  rpm: {rpm}
  root: articulated
root_springs: {{ry: {kb}, rz: {kz}}}
root_dampers: {{rz: {c}}}
mesh: {{elements: 10}}
physics: {{steady_state: nonlinear}}
sections:
  - {{span: 0.0, m: {m}, Jx: {jx}, Jy: 0.0, EA: {k}, GAy: {k}, GAz: {k}, GJ: {k}, EIy: {k},
      EIz: {k}}}
"""


def _root_deck_text(c: float, stiffness: float = 1e10) -> str:
    """The closed form's blade as a deck, EI = GJ = EA = GA = stiffness, lag damper c."""
    return ROOT_DECK.format(radius=E + L, e=E, bp=BP_DEG, rpm=repr(float(RPM)), kb=repr(KB),
                            kz=repr(KZ), c=repr(c), m=MASS, jx=JX, k=repr(stiffness))


@pytest.fixture(scope="module")
def root_deck(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The closed form's blade as a deck (EI = 1e10, lag damper 10% of critical)."""
    path = tmp_path_factory.mktemp("root") / "root.yaml"
    path.write_text(_root_deck_text(0.2 * float(np.sqrt(I_CONT * KZ))), encoding="utf-8")
    return path


def test_deck_modes_fanplot_and_complex_modes_follow_the_origin(root_deck: Path) -> None:
    """Through the deck: ``blade modes`` against the closed form (to the flexibility at
    EI = 1e10, |delta| < 1e-5, previous tests), the fan plot's end speed equal to the modes
    there (both about the steady state at W, the fan plot's to `FANPLOT_TOL` = 1e-8 and with
unpolished eigenpairs, ~1e-7: measured 3e-8; tolerance 1e-7), and the
    complex modes with the damper against the quartic (the same 1e-5)."""
    deck = load_deck(root_deck)
    spec = to_spec(deck)
    assert spec.precone_origin == "root" and spec.length == L
    blade = NonlinearBlade.of(spec)
    d = np.linalg.norm(blade.X - blade.X[0], axis=1)
    I, S1 = float(np.sum(blade.bodies.m * d**2)), float(np.sum(blade.bodies.m * d))
    exact, Kb, Kz = closed_form(I, S1, E)
    dropped = deck.model_copy(update={"root_dampers": None})
    normal = run_modes(dropped, count=2, coriolis=False)
    w = np.array([normal.by_label("1L").omega_rad_s, normal.by_label("1F").omega_rad_s])
    assert np.all(np.abs(w / exact[1:3] - 1.0) < 1e-5)
    fan = run_fanplot(dropped, np.array([0.0, 0.5 * RPM, RPM]), count=2)
    for label, value in zip(("1L", "1F"), w, strict=True):
        assert 2 * np.pi * fan.by_label(label).frequency_hz[-1] == pytest.approx(value, rel=1e-7)
    cplx = run_modes(deck, count=3, coriolis=True)
    s = np.array([cplx.by_label("1L").eigenvalue, cplx.by_label("1F").eigenvalue])
    c = deck.root_dampers.rz if deck.root_dampers is not None else 0.0
    quartic = _quartic(I, Kb, Kz, c, 2.0 * W * I * np.sin(exact[0]))
    print(f"\ndeck: w {w} vs {exact[1:3]}; s {s} vs {quartic}")
    assert np.all(np.abs(s / quartic - 1.0) < 1e-5)


SENSITIVITY_RTOL = 3e-5
"""Tolerance of the steady-state sensitivity of the rigid blade at EI = 1e10: its flexibility
(~3e-6, as the frequencies') plus the analytic steady derivative's own round-off on a stiff
blade, measured for both origins alike (apex at e and e / cos b_p, root at e): 1e-6 .. 8e-6 at
EI = 1e10, 1e-5 .. 3e-5 at 1e11, growing with the stiffness (the difference of tangents of
(dK/dq)[dq/dp], `bladecli.solvers.steady.steady_derivatives`), so not removable by Richardson
in 1/EI."""


def test_deck_sensitivities_follow_the_origin(tmp_path: Path) -> None:
    """d omega / d m of the hub-arm blade about its steady state (`blade sensitivity`,
    analytic: the state's change dq/dm through the static tangent, eq. 37 about it) against
    the closed form's derivative.

    The mass m scales I and S1 (the model's) and leaves the springs: d w / d m is the central
    difference of the closed form at m (1 +- 1e-4) (truncation 1e-8 relative, round-off
    1e-16 / 1e-4), the coning's change included. (A finite difference of re-solved models
    would not resolve it: the frequencies' round-off, ro ~ 5e-8 on this stiff blade, over the
    step gives ro omega / h, 6e-6 relative at h = 1e-3 m.) Tolerance `SENSITIVITY_RTOL`; the
    origin moves the derivative 9 (1F) and 40 (1L) times as much.
    """
    path = tmp_path / "root.yaml"
    path.write_text(_root_deck_text(0.0), encoding="utf-8")
    deck = load_deck(path)
    r = run_sensitivity(deck, params="m", modes="1L,1F", count=4)
    ours = np.array([next(e.d_omega_dp for e in r.entries if e.label == label)
                     for label in ("1L", "1F")])
    blade = NonlinearBlade.of(to_spec(deck))
    d = np.linalg.norm(blade.X - blade.X[0], axis=1)
    I, S1 = float(np.sum(blade.bodies.m * d**2)), float(np.sum(blade.bodies.m * d))

    def derivative(e: float) -> np.ndarray:
        step = 1e-4
        up = closed_form(I * (1 + step), S1 * (1 + step), e)[0][1:3]
        down = closed_form(I * (1 - step), S1 * (1 - step), e)[0][1:3]
        return (up - down) / (2 * step * MASS)

    exact, apex = derivative(E), derivative(E * np.cos(BP))
    err = ours / exact - 1.0
    print(f"\nsensitivity d w / d m [1L, 1F]: analytic {ours}, closed form {exact}, error "
          f"{err}; apex's closed form {apex / exact - 1.0} away")
    assert np.all(np.abs(err) <= SENSITIVITY_RTOL)
    assert np.all(np.abs(apex / exact - 1.0) > 5.0 * SENSITIVITY_RTOL)
