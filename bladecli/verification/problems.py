"""The built-in verification problems: runner functions and frozen result records.

Each problem computes our values with the library API (``assemble``, ``eigen.modes``,
``sweep.fan_plot``, ``continuation.tailor_path``, ``sensitivity.frequency_sensitivities``) and
compares them with the reference data of `bladecli.verification.data`. No plotting, no
terminal output here: `bladecli.verification.report` turns the results into files.
"""

from __future__ import annotations

import dataclasses
import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import bladecli.verification.data as data  # noqa: PLR0402 (the module itself: importing it from the package would loop)
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import BladeModel, assemble
from bladecli.model.derivatives import Parameter, perturbed_spec, reference_value
from bladecli.model.spec import BladeSpec, uniform_spec
from bladecli.results import FanPlotResult, ModesResult, TailorResult
from bladecli.solvers.continuation import Tailor, parse_kmax, tailor_path
from bladecli.solvers.eigen import modes
from bladecli.solvers.sensitivity import frequency_sensitivities
from bladecli.solvers.sweep import fan_plot
from bladecli.units import rad_s_to_rpm

# ----------------------------------------------------------------------------------------------
# records


@dataclass(frozen=True)
class CaseResult:
    """One compared number.

    Attributes:
        problem: key of the problem (e.g. ``"wright"``).
        case: what is compared (e.g. ``"2F at lambda = 6"``).
        reference: the reference value, in ``unit``.
        ours: our value, in ``unit``.
        error: ``ours / reference - 1`` when ``measure`` is ``"relative"``, else
            ``ours - reference`` in ``unit``.
        tolerance: largest accepted ``abs(error)``, same measure.
        passed: ``abs(error) <= tolerance``.
        measure: ``"relative"`` or ``"absolute"``.
        unit: unit of reference and ours (``"rad/s"``, ``"Hz"``, ``"/rev"``, ``"-"``).
    """

    problem: str
    case: str
    reference: float
    ours: float
    error: float
    tolerance: float
    passed: bool
    measure: str
    unit: str


@dataclass(frozen=True)
class Series:
    """A curve (``style="line"``) or reference points (``style="points"``) of a figure."""

    label: str
    x: tuple[float, ...]
    y: tuple[float, ...]
    style: str = "line"
    group: int = 0
    """Curves and points of the same group share a colour."""


@dataclass(frozen=True)
class Figure:
    """A comparison plot: our curves over the reference points."""

    name: str
    """File stem, e.g. ``"wright"`` for ``wright.png``."""
    title: str
    xlabel: str
    ylabel: str
    series: tuple[Series, ...]
    loglog: bool = False


@dataclass(frozen=True)
class InfoTable:
    """An informative table (not pass/fail), e.g. a mesh study."""

    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Outcome:
    """What a runner returns: the compared numbers, plots and informative tables."""

    cases: tuple[CaseResult, ...]
    figures: tuple[Figure, ...] = ()
    tables: tuple[InfoTable, ...] = ()


@dataclass(frozen=True)
class Problem:
    """A verification problem as data: what, against which source, tolerance and why.

    Attributes:
        key: short identifier. title: heading. source: the citation of the reference.
        why: the tolerance and the reason for it. quick: part of ``blade verify --quick``.
        run: computes the outcome. note: a paragraph explaining the differences, if any.
    """

    key: str
    title: str
    source: str
    why: str
    quick: bool
    run: Callable[[], Outcome] = field(repr=False)
    note: str = ""


@dataclass(frozen=True)
class ProblemResult:
    """A problem with its outcome and how long it took."""

    problem: Problem
    outcome: Outcome
    seconds: float

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.outcome.cases)


@dataclass(frozen=True)
class VerificationResult:
    """Every problem run by ``blade verify``."""

    quick: bool
    problems: tuple[ProblemResult, ...]
    seconds: float

    @property
    def cases(self) -> tuple[CaseResult, ...]:
        return tuple(c for p in self.problems for c in p.outcome.cases)

    @property
    def passed(self) -> bool:
        return all(p.passed for p in self.problems)

    @property
    def failed(self) -> tuple[CaseResult, ...]:
        return tuple(c for c in self.cases if not c.passed)


def _rel(problem: str, case: str, ref: float, ours: float, tol: float,
         unit: str) -> CaseResult:
    err = float(ours) / float(ref) - 1.0
    return CaseResult(problem, case, float(ref), float(ours), err, tol, bool(abs(err) <= tol),
                      "relative", unit)


def _abs(problem: str, case: str, ref: float, ours: float, tol: float,
         unit: str) -> CaseResult:
    err = float(ours) - float(ref)
    return CaseResult(problem, case, float(ref), float(ours), err, tol, bool(abs(err) <= tol),
                      "absolute", unit)


def _tup(a: Sequence[float] | np.ndarray) -> tuple[float, ...]:
    return tuple(float(v) for v in a)


# ----------------------------------------------------------------------------------------------
# decks


def deck_path(name: str) -> Path:
    """A deck the problems use: inside the installed package, else the repository's decks/.

    The wheel carries copies under ``bladecli/verification/decks/`` (pyproject force-include);
    an editable install or a clone reads ``decks/`` beside the package.
    """
    here = Path(__file__).resolve().parent
    repo = here.parents[1] / "decks"
    for folder in (here / "decks", repo, repo / "reference"):
        if (folder / name).is_file():
            return folder / name
    raise FileNotFoundError(f"verification deck {name} not found in the package or in decks/")


def _omegas(result: ModesResult, kind: str, n: int = 3) -> np.ndarray:
    vals = [m.omega_rad_s for m in result.modes if m.kind == kind]
    if len(vals) < n:
        raise RuntimeError(f"only {len(vals)} {kind} modes among "
                           f"{[m.label for m in result.modes]}")
    return np.array(vals[:n])


# ----------------------------------------------------------------------------------------------
# closed forms (reference-data sections 1.4, 3.7 and 4)


def run_cantilever() -> Outcome:
    """Non-rotating uniform cantilever, 20 elements: beta_n L of flap and lag."""
    L, m, EIy, EIz = 4.0, 3.0, 2.0e4, 7.0e4
    r = modes(assemble(uniform_spec(length=L, m=m, EIy=EIy, EIz=EIz, GJ=1e9, Jx=1e-8,
                                    elements=20)), rpm=0.0, count=10)
    cases = []
    for kind, EI, tag in (("flap", EIy, "F"), ("lag", EIz, "L")):
        beta_l = (_omegas(r, kind) ** 2 * m * L**4 / EI) ** 0.25
        cases += [_rel("cantilever", f"beta L of {n + 1}{tag}", data.BETA_L[n], beta_l[n],
                       data.CLOSED_FORM_RTOL, "-") for n in range(3)]
    return Outcome(tuple(cases))


def run_rod() -> Outcome:
    """Uniform rod: omega_n = (2n-1) pi/(2L) sqrt(GJ/Jx) (torsion) and sqrt(EA/m) (axial)."""
    L, m, Jx, GJ, EA = 5.0, 10.0, 0.1, 1.0e3, 1.0e5
    r = modes(assemble(uniform_spec(length=L, m=m, EIy=1e10, EIz=1e10, GJ=GJ, EA=EA, Jx=Jx,
                                    elements=20)), rpm=0.0, count=6)
    k = (2 * np.arange(1, 4) - 1) * np.pi / (2 * L)
    t, a = _omegas(r, "torsion"), _omegas(r, "axial")
    cases = [_rel("rod", f"torsion {n + 1}T", k[n] * np.sqrt(GJ / Jx), t[n],
                  data.CLOSED_FORM_RTOL, "rad/s") for n in range(3)]
    cases += [_rel("rod", f"axial {n + 1}A", k[n] * np.sqrt(EA / m), a[n],
                   data.CLOSED_FORM_RTOL, "rad/s") for n in range(3)]
    return Outcome(tuple(cases))


def run_equal_ei() -> Outcome:
    """EIy = EIz, no rotary inertia, Omega = 20 rad/s: omega_L^2 = omega_F^2 - Omega^2."""
    Om = 20.0
    r = modes(assemble(uniform_spec(length=5.0, m=10.0, EIy=1e5, EIz=1e5, GJ=1e6, Jx=1e-9,
                                    Jy=0.0, Jz=1e-9, elements=20)), rpm=rad_s_to_rpm(Om),
              count=8)
    wf, wl = _omegas(r, "flap"), _omegas(r, "lag")
    return Outcome(tuple(
        _rel("equal-ei", f"{n + 1}L^2 = {n + 1}F^2 - Omega^2", wf[n] ** 2 - Om**2, wl[n] ** 2,
             data.CLOSED_FORM_RTOL, "rad^2/s^2") for n in range(3)))


def run_articulated() -> Outcome:
    """Stiff articulated blade, 300 RPM: nu_F^2 = 1 + 3e/(2(1-e)), nu_L^2 = 3e/(2(1-e))."""
    cases = []
    R = 6.0
    for e in (0.02, 0.05, 0.1):
        r = modes(assemble(uniform_spec(length=R * (1 - e), root_radius=R * e, m=10.0,
                                        EIy=1e10, EIz=1e11, GJ=1e9, Jx=1e-6,
                                        root="articulated", elements=20, rpm=300.0)), count=4)
        kk = 1.5 * e / (1 - e)
        by = {m.label: m.frequency_per_rev for m in r.modes[:2]}
        cases.append(_rel("articulated", f"rigid flap 1F, e = {e}", np.sqrt(1 + kk),
                          by.get("1F", np.nan), data.CLOSED_FORM_RTOL, "/rev"))
        cases.append(_rel("articulated", f"rigid lag 1L, e = {e}", np.sqrt(kk),
                          by.get("1L", np.nan), data.CLOSED_FORM_RTOL, "/rev"))
    return Outcome(tuple(cases))


def run_propeller() -> Outcome:
    """Torsion with the propeller moment: omega^2 = omega_0^2 + Omega^2 (Jz - Jy)/Jx."""
    L, Jx, Jy, Jz, GJ, Om = 5.0, 0.1, 0.02, 0.08, 1.0e3, 30.0
    r = modes(assemble(uniform_spec(length=L, m=10.0, EIy=1e7, EIz=1e8, GJ=GJ, Jx=Jx, Jy=Jy,
                                    Jz=Jz, elements=20)), rpm=rad_s_to_rpm(Om), count=12)
    t = _omegas(r, "torsion")
    cases = []
    for n in range(3):
        w0 = (2 * n + 1) * np.pi / (2 * L) * np.sqrt(GJ / Jx)
        cases.append(_rel("propeller", f"{n + 1}T at Omega = 30 rad/s",
                          np.sqrt(w0**2 + Om**2 * (Jz - Jy) / Jx), t[n], data.CLOSED_FORM_RTOL,
                          "rad/s"))
    return Outcome(tuple(cases))


def coned_hinge_closed_form(e: float, L: float, m: float, bp: float, omega: float,
                            kb: float, kz: float) -> tuple[float, float, float]:
    """Rigid uniform blade on flap and lag hinge springs with built-in precone bp (rad).

    Flap hinge inboard of the lag hinge, both at in-plane radius e; springs neutral in the coned
    root frame; I = m L^3/3, S1 = m L^2/2 about the hinge. Equilibrium
    ``kb (b0 - bp) + W^2 sin b0 (e S1 + I cos b0) = 0``;
    ``w_b^2 = (kb + W^2 (e S1 cos b0 + I cos 2 b0)) / I``,
    ``w_z^2 = (kz + W^2 (e S1 cos b0 - I sin^2 b0)) / I`` (issue 13).

    Returns:
        (b0 rad, w_b rad/s, w_z rad/s).
    """
    from scipy.optimize import brentq

    I, S1, w2 = m * L**3 / 3.0, m * L**2 / 2.0, omega**2
    b0 = brentq(lambda b: kb * (b - bp) + w2 * np.sin(b) * (e * S1 + I * np.cos(b)),
                -np.pi / 2, np.pi / 2)
    wb = np.sqrt((kb + w2 * (e * S1 * np.cos(b0) + I * np.cos(2 * b0))) / I)
    wz = np.sqrt((kz + w2 * (e * S1 * np.cos(b0) - I * np.sin(b0) ** 2)) / I)
    return float(b0), float(wb), float(wz)


def coriolis_hinge_roots(I: float, wb: float, wz: float, b0: float, omega: float, c: float
                         ) -> tuple[complex, complex]:
    """(1L, 1F) eigenvalues s of the coned rigid blade with Coriolis coupling and a lag damper c
    (flap hinge inboard of lag): the upper-half-plane roots, by |s|, of
    ``(I s^2 + I wb^2)(I s^2 + c s + I wz^2) + G^2 s^2 = 0``, G = 2 W I sin b0."""
    coef = np.polymul([I, 0.0, I * wb**2], [I, c, I * wz**2]) + np.array(
        [0.0, 0.0, (2 * omega * I * np.sin(b0)) ** 2, 0.0, 0.0])
    roots = np.roots(coef)
    roots = roots[roots.imag > 0]
    roots = roots[np.argsort(np.abs(roots))]
    return complex(roots[0]), complex(roots[1])


def run_coned_hinges() -> Outcome:
    """Rigid blade on hinge springs with 8 deg of precone: coning and both frequencies."""
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.solvers.steady import modal_model, solve_steady

    e, L, m, W = 0.3, 5.0, 10.0, 30.0
    I = m * L**3 / 3.0
    kb, kz = I * W**2 / 2.0, I * W**2 / 4.0
    cases, rows = [], []
    for bp_deg in (4.0, 8.0):
        bp = np.deg2rad(bp_deg)
        spec = dataclasses.replace(
            uniform_spec(length=L, root_radius=e / np.cos(bp), m=m, EIy=1e11, EIz=1e11,
                         GJ=1e11, EA=1e12, GA=1e12, Jx=1e-3, Jy=0.0, Jz=0.0,
                         root="articulated", elements=20),
            precone_deg=bp_deg, root_springs=(0.0, 0.0, 0.0, 0.0, kb, kz))
        blade = NonlinearBlade.of(spec)
        state = solve_steady(blade, W)
        r = modes(modal_model(blade, state), rpm=rad_s_to_rpm(W), count=4)
        b0, wb, wz = coned_hinge_closed_form(e, L, m, bp, W, kb, kz)
        tip = blade.X[-1] + state.q[-6:-3] - blade.X[0]
        coning = float(np.arcsin(tip[2] / np.linalg.norm(tip)))
        tag = f"precone {bp_deg:g} deg"
        cases.append(_rel("coned-hinges", f"coning b0, {tag}", b0, coning,
                          data.CLOSED_FORM_RTOL, "rad"))
        cases.append(_rel("coned-hinges", f"flap 1F, {tag}", wb, r.by_label("1F").omega_rad_s,
                          data.CLOSED_FORM_RTOL, "rad/s"))
        cases.append(_rel("coned-hinges", f"lag 1L, {tag}", wz, r.by_label("1L").omega_rad_s,
                          data.CLOSED_FORM_RTOL, "rad/s"))
        lin = np.sqrt((kb + W**2 * (e * m * L**2 / 2 * np.cos(bp) + I * np.cos(2 * bp))) / I)
        rows.append((tag, f"{np.rad2deg(b0):.4f}", f"{wb:.4f}", f"{lin:.4f}",
                     f"{100 * (lin / wb - 1):+.2f}%"))
    table = InfoTable("What the undeformed (linear) treatment misses: w_b with cos 2 b_p in "
                      "place of cos 2 b0, k_b = I W^2 / 2",
                      ("case", "b0, deg", "w_b exact, rad/s", "w_b at b0 = b_p", "error"),
                      tuple(rows))
    return Outcome(tuple(cases), tables=(table,))


def run_coriolis_hinges() -> Outcome:
    """Coned rigid blade with Coriolis forces and a lag damper (issue 15): the roots of
    (I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2 = 0, G = 2 W I sin b0."""
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.model.quadratic import steady_quadratic
    from bladecli.solvers.complex_modes import complex_modes
    from bladecli.solvers.steady import modal_model, solve_steady

    e, L, m, W, bp_deg = 0.3, 5.0, 10.0, 30.0, 8.0
    I = m * L**3 / 3.0
    kb, kz = I * W**2 / 2.0, I * W**2 / 4.0
    bp = np.deg2rad(bp_deg)
    cases = []
    for zeta in (0.0, 0.1):
        c = 2.0 * zeta * np.sqrt(I * kz)
        spec = dataclasses.replace(
            uniform_spec(length=L, root_radius=e / np.cos(bp), m=m, EIy=1e11, EIz=1e11,
                         GJ=1e11, EA=1e12, GA=1e12, Jx=1e-3, Jy=0.0, Jz=0.0,
                         root="articulated", elements=20),
            precone_deg=bp_deg, root_springs=(0.0, 0.0, 0.0, 0.0, kb, kz),
            root_dampers=(0.0, 0.0, 0.0, 0.0, 0.0, c), coriolis=True)
        blade = NonlinearBlade.of(spec)
        state = solve_steady(blade, W)
        r = complex_modes(steady_quadratic(blade, state.q, modal_model(blade, state)),
                          rpm=rad_s_to_rpm(W), count=3)
        b0, wb, wz = coned_hinge_closed_form(e, L, m, bp, W, kb, kz)
        roots = coriolis_hinge_roots(I, wb, wz, b0, W, c)
        tag = f"lag damper {100 * zeta:g}% of critical"
        for label, root in (("1L", roots[0]), ("1F", roots[1])):
            s = r.by_label(label).eigenvalue
            cases.append(_rel("coriolis-hinges", f"{label} |Im s|, {tag}", root.imag, s.imag,
                              data.CLOSED_FORM_RTOL, "rad/s"))
            if zeta > 0.0:
                cases.append(_rel("coriolis-hinges", f"{label} Re s, {tag}", root.real, s.real,
                                  data.CLOSED_FORM_RTOL, "1/s"))
            else:
                cases.append(_abs("coriolis-hinges", f"{label} Re s / |s|, {tag}", 0.0,
                                  s.real / abs(s), 1e-12, "-"))
    return Outcome(tuple(cases))


def run_hub_arm_hinges() -> Outcome:
    """``rotor.precone_origin: root`` (issue 22): a hub arm e in the rotor plane, the precone
    starting at the hinges; coning, both frequencies, tip height and, with Coriolis forces and
    a lag damper, the roots of the quartic. The apex convention with the same root_radius puts
    the hinges at in-plane radius e cos b_p: an informative table shows the difference."""
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.model.quadratic import steady_quadratic
    from bladecli.solvers.complex_modes import complex_modes
    from bladecli.solvers.steady import SteadyState, modal_model, solve_steady

    e, L, m, W, bp_deg = 0.3, 5.0, 10.0, 30.0, 8.0
    I = m * L**3 / 3.0
    kb, kz = I * W**2 / 2.0, I * W**2 / 4.0
    bp = np.deg2rad(bp_deg)
    c = 2.0 * 0.1 * np.sqrt(I * kz)

    def solved(origin: str, damper: float, coriolis: bool) -> tuple[NonlinearBlade, SteadyState,
                                                                   BladeModel]:
        spec = dataclasses.replace(
            uniform_spec(length=L, root_radius=e, m=m, EIy=1e11, EIz=1e11, GJ=1e11, EA=1e12,
                         GA=1e12, Jx=1e-3, Jy=0.0, Jz=0.0, root="articulated", elements=20),
            precone_deg=bp_deg, precone_origin=origin,
            root_springs=(0.0, 0.0, 0.0, 0.0, kb, kz),
            root_dampers=(0.0, 0.0, 0.0, 0.0, 0.0, damper), coriolis=coriolis)
        blade = NonlinearBlade.of(spec)
        state = solve_steady(blade, W)
        return blade, state, modal_model(blade, state)

    cases, rows = [], []
    tag = f"hub arm {e:g} m, precone {bp_deg:g} deg"
    for origin, radius in (("root", e), ("apex", e * np.cos(bp))):
        blade, state, model = solved(origin, 0.0, False)
        r = modes(model, rpm=rad_s_to_rpm(W), count=2)
        x, _, _ = blade.configuration(state.q[None])
        b0 = bp - float(state.q[4])  # positive ry turns the blade down
        ours = (b0, r.by_label("1F").omega_rad_s, r.by_label("1L").omega_rad_s,
                float(x[0, -1, 2] - x[0, 0, 2]))
        ref_b0, wb, wz = coned_hinge_closed_form(radius, L, m, bp, W, kb, kz)
        if origin == "root":
            refs = (ref_b0, wb, wz, L * np.sin(ref_b0))
            for (name, unit), ref, value in zip(
                    (("coning b0", "rad"), ("flap 1F", "rad/s"), ("lag 1L", "rad/s"),
                     ("tip height L sin b0", "m")), refs, ours, strict=True):
                cases.append(_rel("hub-arm-hinges", f"{name}, {tag}", ref, value,
                                  data.CLOSED_FORM_RTOL, unit))
        _, _, wz_o = coned_hinge_closed_form(
            e * np.cos(bp) if origin == "root" else e, L, m, bp, W, kb, kz)
        rows.append((origin, f"{radius:.4f}", f"{np.rad2deg(ours[0]):.4f}", f"{ours[1]:.4f}",
                     f"{ours[2]:.4f}", f"{100 * (ours[2] / wz - 1):+.3f}%",
                     f"{100 * (ours[2] / wz_o - 1):+.3f}%"))
    table = InfoTable(
        "The two origins with root_radius 0.3 m (model, 20 elements): hinges at in-plane "
        "radius e (root) or e cos b_p (apex); 1L against the closed form with its own hinge "
        "radius and with the other origin's",
        ("precone_origin", "in-plane hinge radius, m", "b0, deg", "1F, rad/s", "1L, rad/s",
         "1L vs own", "1L vs other"), tuple(rows))
    b0, wb, wz = coned_hinge_closed_form(e, L, m, bp, W, kb, kz)
    for damper in (0.0, c):
        blade, state, model = solved("root", damper, True)
        res = complex_modes(steady_quadratic(blade, state.q, model), rpm=rad_s_to_rpm(W),
                            count=3)
        roots = coriolis_hinge_roots(I, wb, wz, b0, W, damper)
        ctag = f"Coriolis, lag damper {'10%' if damper else '0'}"
        for label, root in (("1L", roots[0]), ("1F", roots[1])):
            s_ = res.by_label(label).eigenvalue
            cases.append(_rel("hub-arm-hinges", f"{label} |Im s|, {ctag}", root.imag, s_.imag,
                              data.CLOSED_FORM_RTOL, "rad/s"))
            if damper:
                cases.append(_rel("hub-arm-hinges", f"{label} Re s, {ctag}", root.real,
                                  s_.real, data.CLOSED_FORM_RTOL, "1/s"))
    return Outcome(tuple(cases), tables=(table,))


# ----------------------------------------------------------------------------------------------
# hubs (issue 26): hinges each at its own radius, a pitch bearing


@dataclass(frozen=True)
class HubRigid:
    """Closed form of a rigid straight blade on a hub: flap hinge at e_b, lag hinge at e_z,
    pitch bearing (either order; massless rigid links; docs/theory.md "Hubs").

    With the blade's mass distribution (lumped bodies m_n at radii r_n with section inertias
    J_n, or the continuous integrals) about each hinge: I_b = sum m (r - e_b)^2 + sum J_yy,
    S1_b = sum m (r - e_b), I_z = sum m (r - e_z)^2 + sum J_zz, S1_z = sum m (r - e_z),
    K_b = k_b + W^2 (e_b S1_b + sum m (r - e_b)^2 + sum (J_zz - J_xx)),
    K_z = k_z + W^2 e_z S1_z, K_p = k_p + W^2 sum (J_zz - J_yy), I_p = sum J_xx;
    w^2 = K / I, uncoupled at zero precone and pitch (no cross term in the potential, the
    kinetic energy or the Coriolis forces of a straight blade), whatever the hinge order.

    Attributes:
        Ib, Kb, Iz, Kz, Ip, Kp: inertias (kg m^2) and stiffnesses (N m/rad) at W.
    """

    Ib: float
    Kb: float
    Iz: float
    Kz: float
    Ip: float
    Kp: float

    @classmethod
    def of(cls, m: np.ndarray, r: np.ndarray, J: np.ndarray, e_b: float, e_z: float,
           omega: float, springs: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> HubRigid:
        """From masses m (kg) at radii r (m) with inertias J (n, 3, 3), kg m^2 (section axes,
        about the mass); springs (k_p, k_b, k_z), N m/rad."""
        w2 = omega**2
        kp, kb, kz = springs
        Jxx, Jyy, Jzz = (float(np.sum(J[:, i, i])) for i in range(3))
        mb, mz = float(np.sum(m * (r - e_b) ** 2)), float(np.sum(m * (r - e_z) ** 2))
        return cls(Ib=mb + Jyy, Kb=kb + w2 * (e_b * float(np.sum(m * (r - e_b))) + mb
                                             + Jzz - Jxx),
                   Iz=mz + Jzz, Kz=kz + w2 * e_z * float(np.sum(m * (r - e_z))),
                   Ip=Jxx, Kp=kp + w2 * (Jzz - Jyy))

    @classmethod
    def of_model(cls, model: BladeModel, e_b: float, e_z: float, omega: float,
                 springs: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> HubRigid:
        """With the model's own lumped bodies (straight blade, centres of mass on the axis)."""
        b = model.body_arrays
        return cls.of(b.m, model.mesh.radius, b.J, e_b, e_z, omega, springs)

    @classmethod
    def uniform(cls, m: float, J: tuple[float, float, float], r0: float, R: float, e_b: float,
                e_z: float, omega: float, springs: tuple[float, float, float] = (0.0, 0.0, 0.0)
                ) -> HubRigid:
        """With the continuous integrals of a uniform blade from r0 to R (mass m kg/m, section
        inertias J = (Jx, Jy, Jz) kg m): int (r - e)^k dr = ((R - e)^(k+1) - (r0 - e)^(k+1))
        / (k + 1)."""
        def moment(e: float, k: int) -> float:
            return m * ((R - e) ** (k + 1) - (r0 - e) ** (k + 1)) / (k + 1)

        L = R - r0
        w2 = omega**2
        kp, kb, kz = springs
        Jx, Jy, Jz = (v * L for v in J)
        return cls(Ib=moment(e_b, 2) + Jy,
                   Kb=kb + w2 * (e_b * moment(e_b, 1) + moment(e_b, 2) + Jz - Jx),
                   Iz=moment(e_z, 2) + Jz, Kz=kz + w2 * e_z * moment(e_z, 1),
                   Ip=Jx, Kp=kp + w2 * (Jz - Jy))

    def omegas(self) -> tuple[float, float, float]:
        """(w_b, w_z, w_p), rad/s (nan where K / I is not positive)."""
        return tuple(float(np.sqrt(k / i)) if i > 0 and k / i > 0 else float("nan")
                     for k, i in ((self.Kb, self.Ib), (self.Kz, self.Iz), (self.Kp, self.Ip)))

    def lag_root(self, c: float) -> complex:
        """The lag root s of I_z s^2 + c s + K_z = 0 in the upper half plane (lag damper c,
        N m s/rad)."""
        roots = np.roots([self.Iz, c, self.Kz])
        return complex(roots[np.argmax(roots.imag)])


HUB_BLADE = {"length": 5.0, "root_radius": 0.5, "m": 10.0}
"""The rigid blade of `hub-hinges` and `pitch-bearing`: L = 5 m from root_radius 0.5 m."""
HUB_OMEGA = 30.0
"""Rotor speed of the hub problems, rad/s."""


def hub_spec(e_b: float, e_z: float, *, EI: float = 1e10, elements: int = 20,
             pitch_bearing: float | None = None, springs: tuple[float, float, float] = (
                 0.0, 0.0, 0.0), lag_damper: float = 0.0, coriolis: bool = False,
             J: tuple[float, float, float] = (1e-3, 0.0, 0.0)) -> BladeSpec:
    """The 'rigid' blade (EI = GJ = EA = GA) of the hub problems on a hub with a flap hinge at
    e_b and a lag hinge at e_z (m), and a pitch bearing at ``pitch_bearing`` (m) if given;
    springs (k_p, k_b, k_z) N m/rad; a lag damper, N m s/rad."""
    from bladecli.model.spec import HubHinge

    spec = uniform_spec(**HUB_BLADE, EIy=EI, EIz=EI, GJ=EI, EA=EI, GA=EI, Jx=J[0], Jy=J[1],
                        Jz=J[2], root="articulated", elements=elements,
                        rpm=rad_s_to_rpm(HUB_OMEGA))
    hinges = tuple(sorted((HubHinge(4, e_b), HubHinge(5, e_z)), key=lambda h: h.radius))
    fixed = list(spec.root_fixed)
    if pitch_bearing is not None:
        hinges += (HubHinge(3, pitch_bearing),)
        fixed[3] = False
    kp, kb, kz = springs
    return dataclasses.replace(spec, hub=hinges, root_fixed=tuple(fixed),  # type: ignore[arg-type]
                               root_springs=(0.0, 0.0, 0.0, kp if pitch_bearing is not None
                                             else 0.0, kb, kz),
                               root_dampers=(0.0,) * 5 + (lag_damper,), coriolis=coriolis)


def run_hub_hinges() -> Outcome:
    """Rigid blade on separate flap and lag hinges, both orders: 1F, 1L and the damped lag
    root, against the closed form with the model's own lumped bodies and with the continuous
    integrals."""
    from bladecli.model.quadratic import straight_quadratic
    from bladecli.solvers.complex_modes import complex_modes

    R = HUB_BLADE["root_radius"] + HUB_BLADE["length"]
    cases = []
    for e_b, e_z, tag in ((0.35, 0.2, "lag inboard (e_z 0.2, e_b 0.35 m)"),
                          (0.2, 0.35, "flap inboard (e_b 0.2, e_z 0.35 m)")):
        model = assemble(hub_spec(e_b, e_z))
        r = modes(model, rpm=rad_s_to_rpm(HUB_OMEGA), count=2)
        ours = (r.by_label("1F").omega_rad_s, r.by_label("1L").omega_rad_s)
        lumped = HubRigid.of_model(model, e_b, e_z, HUB_OMEGA)
        cont = HubRigid.uniform(HUB_BLADE["m"], (1e-3, 0.0, 0.0), HUB_BLADE["root_radius"], R,
                                e_b, e_z, HUB_OMEGA)
        for name, ref, tol in (("lumped I, S1", lumped, data.HUB_LUMPED_RTOL),
                               ("continuous I, S1", cont, data.HUB_CONTINUOUS_RTOL)):
            wb, wz, _ = ref.omegas()
            cases.append(_rel("hub-hinges", f"1F, {tag}, {name}", wb, ours[0], tol, "rad/s"))
            cases.append(_rel("hub-hinges", f"1L, {tag}, {name}", wz, ours[1], tol, "rad/s"))
        # a lag damper of 20% of critical: the root of I_z s^2 + c s + K_z
        c = 2.0 * 0.2 * np.sqrt(lumped.Iz * lumped.Kz)
        qm = straight_quadratic(assemble(hub_spec(e_b, e_z, lag_damper=c)))
        s = complex_modes(qm, rpm=rad_s_to_rpm(HUB_OMEGA), count=2).by_label("1L").eigenvalue
        root = lumped.lag_root(c)
        cases.append(_rel("hub-hinges", f"1L Im s, lag damper 20%, {tag}", root.imag, s.imag,
                          data.HUB_LUMPED_RTOL, "rad/s"))
        cases.append(_rel("hub-hinges", f"1L Re s, lag damper 20%, {tag}", root.real, s.real,
                          data.HUB_LUMPED_RTOL, "1/s"))
    return Outcome(tuple(cases))


def run_pitch_bearing() -> Outcome:
    """Rigid blade on a pitch bearing with pitch-link stiffness, outboard of offset flap and
    lag hinges: w_p^2 = (k_p + W^2 sum (J_zz - J_yy)) / sum J_xx."""
    J = (0.1, 0.02, 0.08)
    cases = []
    for kp in (0.0, 2.0e3):
        model = assemble(hub_spec(0.3, 0.2, pitch_bearing=0.4, springs=(kp, 0.0, 0.0), J=J))
        r = modes(model, rpm=rad_s_to_rpm(HUB_OMEGA), count=3)
        lumped = HubRigid.of_model(model, 0.3, 0.2, HUB_OMEGA, springs=(kp, 0.0, 0.0))
        tag = f"k_p = {kp:g} N m/rad"
        cases.append(_rel("pitch-bearing", f"1T (rigid pitch), {tag}", lumped.omegas()[2],
                          r.by_label("1T").omega_rad_s, data.HUB_LUMPED_RTOL, "rad/s"))
        cases.append(_rel("pitch-bearing", f"1F with rotary inertia, {tag}", lumped.omegas()[0],
                          r.by_label("1F").omega_rad_s, data.HUB_LUMPED_RTOL, "rad/s"))
        cases.append(_rel("pitch-bearing", f"1L with rotary inertia, {tag}", lumped.omegas()[1],
                          r.by_label("1L").omega_rad_s, data.HUB_LUMPED_RTOL, "rad/s"))
    return Outcome(tuple(cases))


def run_straight_limit() -> Outcome:
    """The steady model of a straight radial blade equals the linear one (Wright, lambda = 12)."""
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.solvers.steady import modal_model, solve_steady

    W = 12.0
    cases = []
    # (stiffer still, the round-off of K, eps GA L^2 / EI ~ 1e-7 relative at 1e13 N, takes over)
    for stiff in (1e12, 1e13):
        spec = wright_spec(20, stiff)
        lin = modes(assemble(spec), rpm=rad_s_to_rpm(W), count=6)
        blade = NonlinearBlade.of(spec)
        non = modes(modal_model(blade, solve_steady(blade, W)), rpm=rad_s_to_rpm(W), count=6)
        # the steady model stretches the blade by T/EA (root tension m W^2 L^2 / 2): the
        # frequencies differ by that order; allow 3 times the root strain
        strain = 100.0 * W**2 * 31.623**2 / 2.0 / stiff
        for a, b in zip(lin.modes, non.modes, strict=True):
            cases.append(_rel("straight-limit", f"{a.label}, EA = GA = {stiff:.0e} N",
                              a.omega_rad_s, b.omega_rad_s, 3.0 * strain, "rad/s"))
    return Outcome(tuple(cases))


# ----------------------------------------------------------------------------------------------
# Wright et al. (one fan-plot sweep) and mesh convergence


def wright_spec(elements: int = 20, stiff: float = 1e13) -> BladeSpec:
    """Bir 2009's blade: L = 31.623 m, m = 100 kg/m, EIy = 1e8 N m^2, so lambda = Omega."""
    return uniform_spec(length=31.623, m=100.0, EIy=1.0e8, EIz=1.0e9, GJ=1.0e5, EA=stiff,
                        GA=stiff, Jx=0.01, elements=elements)


def run_wright() -> Outcome:
    """One sweep over lambda = 0..12 (step 0.5), 20 elements, against the table."""
    lam = np.arange(0.0, 12.01, 0.5)
    fp = fan_plot(assemble(wright_spec()), lam * rad_s_to_rpm(1.0), count=6)
    cases, series = [], []
    for j, label in enumerate(("1F", "2F", "3F")):
        omega = 2 * np.pi * fp.by_label(label).frequency_hz  # rad/s == nondimensional here
        for k, ref in data.WRIGHT.items():
            i = int(np.flatnonzero(lam == k)[0])
            cases.append(_rel("wright", f"{label} at lambda = {k}", ref[j], omega[i],
                              data.WRIGHT_RTOL, "-"))
        series.append(Series(f"bladecli {label}", _tup(lam), _tup(omega), "line", j))
        series.append(Series(f"Wright et al. {label}", _tup(list(data.WRIGHT)),
                             _tup([v[j] for v in data.WRIGHT.values()]), "points", j))
    fig = Figure("wright", "Rotating uniform cantilever (Wright et al. 1982)",
                 "lambda = Omega sqrt(m L^4 / EI)", "omega sqrt(m L^4 / EI)", tuple(series))
    return Outcome(tuple(cases), (fig,))


def run_convergence() -> Outcome:
    """Observed order of the flap frequencies (Wright lambda = 6) from 20/40/80 elements.

    EA = GA = 1e11 N rather than 1e13: with 1e13, GA h^2/EI reaches 1e4 on fine meshes and
    double precision resolves 1F only to ~1e-5 (the shear terms cancel in a bending mode).
    """
    meshes = (10, 20, 40, 80)
    f = np.array([_omegas(modes(assemble(wright_spec(ne, 1e11)), rpm=rad_s_to_rpm(6.0),
                                count=10), "flap") for ne in meshes])
    order = np.log2((f[1] - f[2]) / (f[2] - f[3]))
    cases = tuple(
        _abs("convergence", f"order of {j + 1}F, 20/40/80 el.", data.CONVERGENCE_ORDER,
             order[j], data.CONVERGENCE_ORDER_ABS, "-") for j in range(3))
    n = np.array(meshes[:-1], dtype=float)
    series = []
    for j in range(3):
        diff = np.abs(f[:-1, j] - f[1:, j]) / f[-1, j]
        series.append(Series(f"{j + 1}F |f(n) - f(2n)| / f", _tup(n), _tup(diff), "points", j))
        series.append(Series("", _tup(n), _tup(diff[-1] * (n[-1] / n) ** 2), "line", j))
    fig = Figure("convergence", "Mesh convergence, Wright blade at lambda = 6 (lines: slope -2)",
                 "elements n", "relative change from n to 2n elements", tuple(series), True)
    rows = tuple((str(ne), *(f"{v:.6f}" for v in f[i])) for i, ne in enumerate(meshes))
    table = InfoTable("Flap frequencies (nondimensional) by mesh", ("elements", "1F", "2F", "3F"),
                      rows)
    return Outcome(cases, (fig,), (table,))


# ----------------------------------------------------------------------------------------------
# rigid strains (`EA: rigid`, `GAy/GAz: rigid`, bladecli.model.constraints)

RIGID_MESHES: tuple[int, ...] = (10, 20, 40, 100, 250, 500, 1000)
"""Meshes of the rigid cantilever's convergence table."""


def _rigid_cantilever_errors(EA: float | str, GA: float | str, meshes: Sequence[int]
                             ) -> tuple[np.ndarray, np.ndarray]:
    """Relative errors of 1F against 1.8751^2 sqrt(EI / m L^4) (L = 4 m, m = 3 kg/m,
    EI = 2e4 N m^2) and their round-off bounds (`bladecli.solvers.roundoff`), by mesh."""
    from bladecli.solvers.roundoff import roundoff_bounds

    beta = data.BETA1_L_EXACT
    errors, bounds = [], []
    for n in meshes:
        spec = uniform_spec(length=4.0, m=3.0, EIy=2.0e4, EIz=8.0e4, GJ=1e5, EA=EA, GA=GA,
                            Jx=1e-8, Jy=0.0, Jz=0.0, elements=n)
        model = assemble(spec)
        mode = modes(model, rpm=0.0, count=3).by_label("1F")
        errors.append(mode.omega_rad_s / (beta**2 * np.sqrt(2.0e4 / (3.0 * 4.0**4))) - 1.0)
        x = model.coordinates(mode.shape.ravel()[model.free])[:, None]
        bounds.append(float(roundoff_bounds(model.K0, model.M, x,
                                            np.array([mode.omega_rad_s**2]))[0]))
    return np.array(errors), np.array(bounds)


def run_rigid_strains() -> Outcome:
    """The uniform cantilever with EA, GAy, GAz rigid against the closed form (order 2 to 500
    elements), and the near-rigid hinged blade of issue 22 with EA: rigid (12..192 elements)."""
    e, b = _rigid_cantilever_errors("rigid", "rigid", RIGID_MESHES)
    e_num, b_num = _rigid_cantilever_errors(1e12, 1e12, RIGID_MESHES)
    upto = RIGID_MESHES.index(500) + 1
    order = np.log(e[:upto - 1] / e[1:upto]) / np.log(
        np.array(RIGID_MESHES[1:upto]) / np.array(RIGID_MESHES[:upto - 1]))
    cases = [_abs("rigid-strains", f"order of 1F, {RIGID_MESHES[i]}/{RIGID_MESHES[i + 1]} el.",
                  2.0, order[i], 0.05, "-") for i in range(upto - 1)]
    M, L, W = 10.0, 10.0, 10.0
    inertia = M * L**3 / 3.0
    kb, kz = inertia * W**2 / 2.0, inertia * W**2 / 5.0
    wb, wz = np.sqrt((kb + W**2 * inertia) / inertia), np.sqrt(kz / inertia)
    hinged_rows = []
    for n in (12, 24, 48, 96, 192):
        spec = dataclasses.replace(
            uniform_spec(length=L, m=M, EIy=1e12, EIz=1e12, GJ=1e12, EA="rigid", GA=1e14,
                         Jx=1e-3, Jy=0.0, Jz=0.0, root="articulated", elements=n),
            root_springs=(0.0, 0.0, 0.0, 0.0, kb, kz))
        r = modes(assemble(spec), rpm=rad_s_to_rpm(W), count=3)
        tol = 3e-4 * (20.0 / n) ** 2 + 3e-6
        f, lag = r.by_label("1F").omega_rad_s, r.by_label("1L").omega_rad_s
        cases.append(_rel("rigid-strains", f"hinged EA rigid 1F, {n} el.", wb, f, tol, "rad/s"))
        cases.append(_rel("rigid-strains", f"hinged EA rigid 1L, {n} el.", wz, lag, tol,
                          "rad/s"))
        hinged_rows.append((str(n), f"{f / wb - 1:+.1e}", f"{lag / wz - 1:+.1e}", f"{tol:.1e}"))
    rows = tuple((str(n), f"{e[i]:+.2e}", f"{b[i]:.1e}", f"{e_num[i]:+.2e}", f"{b_num[i]:.1e}")
                 for i, n in enumerate(RIGID_MESHES))
    tables = (
        InfoTable("Uniform cantilever, 1F relative error and round-off bound by mesh",
                  ("elements", "rigid: error", "rigid: bound", "EA = GA = 1e12 N: error",
                   "1e12 N: bound"), rows),
        InfoTable("Near-rigid hinged blade (issue 22), EA: rigid, GA = 1e14 N",
                  ("elements", "1F error", "1L error", "allowed"), tuple(hinged_rows)),
    )
    return Outcome(tuple(cases), (), tables)


# ----------------------------------------------------------------------------------------------
# a reference-turbine blade of the gallery (decks/reference/)


def _radial_at_rest(spec: BladeSpec) -> BladeSpec:
    return dataclasses.replace(spec, precone_deg=0.0, rpm=0.0)


def run_nrel5mw() -> Outcome:
    """NREL 5MW gallery blade: mesh convergence of the deck, and its BModes twin."""
    deck = load_deck(deck_path("nrel5mw.yaml"))
    twin = load_deck(deck_path("nrel5mw-bmodes.yaml"))
    labels = ("1F", "1L", "2F")
    meshes = (deck.mesh.elements, *data.NREL5MW_MESHES)
    from bladecli.cases.runner import run_modes

    runs = [run_modes(deck, count=8, elements=n) for n in meshes]
    f = np.array([[r.by_label(lab).frequency_hz for lab in labels] for r in runs])
    cases = [
        _rel("nrel5mw", f"{lab} at the deck's {runs[0].elements} elements vs {meshes[-1]}",
             f[-1, j], f[0, j], data.NREL5MW_MESH_RTOL, "Hz")
        for j, lab in enumerate(labels)
    ]
    # the same blade through its BModes deck: AdjBlMs and the tables' rounding
    a = data.NREL5MW_ADJBLMS
    rows, rows_twin = deck.sections, twin.sections
    rel_m = max(abs(r.m / a / t.m - 1.0) for r, t in zip(rows, rows_twin, strict=True))
    rel_ei = max(
        max(abs(r.EIy / t.EIy - 1.0), abs(r.EIz / t.EIz - 1.0))
        for r, t in zip(rows, rows_twin, strict=True)
    )
    bound = 0.5 * (rel_m + rel_ei) + data.NREL5MW_OTHER
    rest = [modes(assemble(_radial_at_rest(to_spec(d))), rpm=0.0, count=6) for d in (deck, twin)]
    for lab in labels:
        ratio = rest[0].by_label(lab).frequency_hz / rest[1].by_label(lab).frequency_hz
        cases.append(_rel("nrel5mw", f"{lab} ElastoDyn / BModes deck at rest, radial",
                          a**-0.5, ratio, bound, "-"))
    rows_table = tuple(
        (str(n), *(f"{v:.6f}" for v in f[i])) for i, n in enumerate(meshes)
    )
    table = InfoTable("NREL 5MW gallery blade at 12.1 rpm, coned -2.5 deg (Hz) by mesh",
                      ("elements", *labels), rows_table)
    return Outcome(tuple(cases), tables=(table,))


# ----------------------------------------------------------------------------------------------
# TM-4760 against MBDyn


def _tm4760_sweep(mbdyn_inertia: bool) -> FanPlotResult:
    spec = to_spec(load_deck(deck_path("tm4760.yaml")))
    if mbdyn_inertia:
        t = spec.sections
        spec = dataclasses.replace(spec, sections=dataclasses.replace(t, Jy=0.0 * t.Jy,
                                                                      Jz=0.0 * t.Jz))
    return fan_plot(assemble(spec), np.arange(0.0, 661.0, 10.0), count=7)


def _tm4760(key: str, fp: FanPlotResult, tol: Callable[[str], float]) -> list[CaseResult]:
    cases = []
    for rpm, row in data.MBDYN.items():
        i = int(np.flatnonzero(fp.rpm == rpm)[0])
        for label, ref in zip(data.MBDYN_LABELS, row, strict=True):
            if rpm == 0 and label == "1L":
                continue  # MBDyn's 0.07 Hz is damped by the hinge's damper (see the note)
            cases.append(_abs(key, f"{label} at {rpm} RPM", ref,
                              fp.by_label(label).frequency_hz[i],
                              tol(label) * ref + data.MBDYN_ROUNDING_HZ, "Hz"))
    return cases


def run_tm4760() -> Outcome:
    """The shipped decks/tm4760.yaml, one sweep 0-660 RPM, against MBDyn's beam3 table."""
    fp = _tm4760_sweep(False)
    cases = _tm4760("tm4760", fp, data.TM4760_TOL.__getitem__)
    series = []
    rpms = list(data.MBDYN)
    for j, label in enumerate(data.MBDYN_LABELS):
        series.append(Series(f"bladecli {label}", _tup(fp.rpm),
                             _tup(fp.by_label(label).frequency_hz), "line", j))
        series.append(Series(f"MBDyn {label}", _tup(rpms),
                             _tup([data.MBDYN[r][j] for r in rpms]), "points", j))
    fig = Figure("tm4760", "TM-4760 blade: fan plot against MBDyn beam3", "rotor speed (RPM)",
                 "frequency (Hz)", tuple(series))
    return Outcome(tuple(cases), (fig,))


def run_tm4760_mbdyn_inertia() -> Outcome:
    """The deck with Jy = Jz = 0 (MBDyn's bodies carry only the polar inertia)."""
    fp = _tm4760_sweep(True)
    return Outcome(tuple(_tm4760("tm4760-mbdyn-inertia", fp,
                                 lambda _label: data.TM4760_TOL_MBDYN_INERTIA)))


# ----------------------------------------------------------------------------------------------
# the paper's Table 1 blade and Table 2


def paper_spec(elements: int | None = None) -> BladeSpec:
    return to_spec(load_deck(deck_path("paper-table1.yaml")), elements=elements)


@functools.cache
def _paper_path(free: str = "m,EIy,Jx,GJ", rcond: float = 0.0) -> TailorResult:
    """The tailoring path K = 0 -> 0.4 GJ on the paper's blade (10 initial steps), computed once
    per process: table2 and figure5 both read the default one."""
    problem = Tailor(paper_spec(), free=free, rcond=rcond)
    return tailor_path(problem, parse_kmax("0.4GJ", problem.spec, problem.vary), steps=10)


def run_table2() -> Outcome:
    """Tailoring path K = 0 -> 0.4 GJ with the paper's defaults (10 initial steps)."""
    path = _paper_path()
    key = "table2"
    cases = [_abs(key, "path complete to K = 0.4 GJ", 1.0, float(path.complete), 0.0, "-")]
    rows = {r.label: r for r in path.table}
    for label, (ini, unch, _) in data.PAPER_TABLE2.items():
        r = rows.get(label)
        if r is None:
            cases.append(_abs(key, f"{label} in the table", 1.0, 0.0, 0.0, "-"))
            continue
        cases.append(_abs(key, f"{label} initial", ini, r.initial, data.TABLE2_INITIAL_ABS,
                          "/rev"))
        cases.append(_abs(key, f"{label} change, Delta p = 0", unch - ini,
                          r.unchanged - r.initial, data.TABLE2_CHANGE_ABS, "/rev"))
        if label in path.keep:
            cases.append(_rel(key, f"{label} minimum norm = initial", r.initial, r.min_norm,
                              data.TABLE2_KEEP_RTOL, "/rev"))
        else:
            cases.append(_abs(key, f"{label} minimum norm = initial", r.initial, r.min_norm,
                              data.TABLE2_RIGID_ABS, "/rev"))
    drift = max((pt.drift for pt in path.path), default=np.inf)
    cases.append(_abs(key, f"kept drift, {len(path.path)} steps", 0.0, drift,
                      data.TABLE2_KEEP_RTOL, "-"))
    table = InfoTable(
        "Table 2 beside the paper's (/rev)",
        ("mode", "paper initial", "ours", "paper Delta p = 0", "ours", "paper min. norm",
         "ours"),
        tuple((lab, f"{p[0]:.2f}", f"{rows[lab].initial:.4f}", f"{p[1]:.2f}",
               f"{rows[lab].unchanged:.4f}", f"{p[2]:.2f}", f"{rows[lab].min_norm:.4f}")
              for lab, p in data.PAPER_TABLE2.items() if lab in rows))
    return Outcome(tuple(cases), tables=(table,))


def _figure5_cases(key: str, what: str, path) -> list[CaseResult]:
    """Figure 5's statement as numbers: the sign of every change at 0.4 GJ (reference -1 for
    the mass, +1 for the rest) and the ratio of the smallest flap-parameter change to the
    largest torsion-parameter change (the paper: m and EIy move more, so > 1)."""
    q = dict(zip(path.free, path.path[-1].delta_rel, strict=True))
    cases = [_abs(key, f"{what}: complete to 0.4 GJ", 1.0, float(path.complete), 0.0,
                  "-")]
    for label, v in q.items():
        want = -1.0 if label.startswith("m") else 1.0
        cases.append(_abs(key, f"{what}: sign of {label} ({100 * v:+.1f}%)", want,
                          float(np.sign(v)), 0.0, "-"))
    flap = min(abs(v) for k, v in q.items() if k.startswith(("m", "EIy")))
    torsion = max(abs(q["Jx"]), abs(q["GJ"]))
    ratio = flap / torsion if torsion > 0 else np.inf
    cases.append(_abs(key, f"{what}: flap/torsion > 1 ({ratio:.1f})", 1.0,
                      float(ratio > 1.0), 0.0, "-"))
    return cases


def run_figure5() -> Outcome:
    """Figure 5's qualitative result, by the two formulations that reproduce it."""
    key = "figure5"
    paths = {
        "rcond 1e-3": _paper_path(rcond=1e-3),
        "m in halves": _paper_path(free="m@0:0.5,m@0.5:1,EIy,Jx,GJ"),
        "exact (default)": _paper_path(),
    }
    cases = _figure5_cases(key, "rcond", paths["rcond 1e-3"])
    res = paths["rcond 1e-3"]
    for row in res.table:
        if row.label in res.keep:
            cases.append(_abs(key, f"rcond: {row.label} = initial",
                              row.initial, row.min_norm, data.FIGURE5_TRUNCATED_ABS, "/rev"))
    cases += _figure5_cases(key, "m halves", paths["m in halves"])
    drift = max(pt.drift for pt in paths["m in halves"].path)
    cases.append(_abs(key, "m halves: kept drift", 0.0, drift,
                      data.TABLE2_KEEP_RTOL, "-"))
    rows = []
    for name, path in paths.items():
        q = dict(zip(path.free, path.path[-1].delta_rel, strict=True))
        mass = " / ".join(f"{100 * v:+.1f}%" for k, v in q.items() if k.startswith("m"))
        rows.append((name, mass, f"{100 * q['EIy']:+.1f}%", f"{100 * q['Jx']:+.1f}%",
                     f"{100 * q['GJ']:+.1f}%", f"{max(pt.drift for pt in path.path):.1e}",
                     f"{min(pt.conditioning for pt in path.path):.1e}"))
    table = InfoTable("Changes at K = 0.4 GJ, Delta p / p_ref",
                      ("formulation", "m", "EIy", "Jx", "GJ", "largest drift",
                       "smallest singular-value ratio"), tuple(rows))
    return Outcome(tuple(cases), tables=(table,))


def run_table1() -> Outcome:
    """The paper's Table 1 blade: mesh study and the propeller moment's share."""
    meshes = (10, 20, 40, 80)
    res = {ne: modes(assemble(paper_spec(ne)), count=6) for ne in meshes}
    spec80 = paper_spec(80)
    sec = dataclasses.replace(spec80.sections, Jz=np.zeros_like(spec80.sections.Jz),
                              Jy=np.zeros_like(spec80.sections.Jy))
    noprop = modes(assemble(dataclasses.replace(spec80, sections=sec)), count=6)
    cases, rows = [], []
    for label, (ini, _, _) in data.PAPER_TABLE2.items():
        cases.append(_abs("table1", f"{label} at 80 elements", ini,
                          res[80].by_label(label).frequency_per_rev, data.TABLE2_INITIAL_ABS,
                          "/rev"))
        rows.append((label, f"{ini:.2f}",
                     *(f"{res[ne].by_label(label).frequency_per_rev:.4f}" for ne in meshes),
                     f"{noprop.by_label(label).frequency_per_rev:.4f}"))
    table = InfoTable("Mesh study (/rev)", ("mode", "paper", "10 el", "20 el (deck)", "40 el",
                                            "80 el", "80 el, no propeller moment"), tuple(rows))
    return Outcome(tuple(cases), tables=(table,))


# ----------------------------------------------------------------------------------------------
# sensitivities against finite differences


def _sensitivity(params: Sequence[str], labels: Sequence[str]) -> Outcome:
    model = assemble(paper_spec())
    res = frequency_sensitivities(model, list(params), list(labels), count=6)
    rows = [m.index - 1 for m in res.modes]
    lam = np.array([m.omega_squared for m in res.modes])
    cases = []
    for j, text in enumerate(params):
        p = Parameter(text)
        h = 1e-3 * reference_value(model.spec, p)[0]
        f = {k: np.array([m.omega_squared for m in
                          modes(assemble(perturbed_spec(model.spec, p, k * h), mesh=model.mesh),
                                count=6).modes]) for k in (2, 1, -1, -2)}
        fd = ((-f[2] + 8.0 * f[1] - 8.0 * f[-1] + f[-2]) / (12.0 * h))[rows]
        an = res.matrix("d_omega2_dp")[:, j]
        ref = res.entries[j].reference_value
        # normalised sensitivity (p_ref / omega) d omega / dp = (p_ref / 2 omega^2) d omega^2/dp
        for i, mode in enumerate(res.modes):
            n_fd, n_an = fd[i] * ref / (2 * lam[i]), an[i] * ref / (2 * lam[i])
            tol = data.SENSITIVITY_RTOL * max(abs(n_an), data.SENSITIVITY_FLOOR)
            cases.append(_abs("sensitivity", f"d {mode.label}/d {text}, normalised", n_fd,
                              n_an, tol, "-"))
    return Outcome(tuple(cases))


def run_sensitivity() -> Outcome:
    """Eq. 48 matrix on the Table 1 blade: 2F, 3F, 1T against m, EIy, Jx, GJ, D45."""
    return _sensitivity(("m", "EIy", "Jx", "GJ", "D45"), ("2F", "3F", "1T"))


# ----------------------------------------------------------------------------------------------
# the catalogue

_ROD = "reference-data 1.4 (rod closed forms)"

PROBLEMS: tuple[Problem, ...] = (
    Problem("cantilever", "Non-rotating uniform cantilever, 20 elements",
            "Thomson, Theory of Vibration with Applications, App. D.3: beta L = 1.8751, "
            "4.6941, 7.8548 (reference-data 1.4).",
            "0.1% on beta L: second-order lumping gives 0.01-0.02% at 20 elements.", True,
            run_cantilever),
    Problem("rod", "Uniform rod in torsion and extension, 20 elements",
            "Closed form omega_n = (2n-1) pi/(2L) sqrt(GJ/Jx) and sqrt(EA/m) (fixed-free rod).",
            "0.1%: the third mode's discretisation error is 0.09% at 20 elements.", True,
            run_rod),
    Problem("equal-ei", "Equal flap and lag stiffness, rotating",
            "omega_L^2 = omega_F^2 - Omega^2 for EIy = EIz without rotary inertia "
            "(reference-data 3.7).",
            "0.1% on omega^2: the two families share their shapes exactly, so the relation "
            "holds for the discrete model to round-off.", True, run_equal_ei),
    Problem("articulated", "Rigid articulated blade, 300 RPM",
            "nu_F^2 = 1 + 3e/(2(1-e)), nu_L^2 = 3e/(2(1-e)) for a uniform blade hinged at "
            "e R (reference-data 4).",
            "0.1%: the lumped inertia about the hinge of 20 elements is within ~2e-4 of "
            "m L^3/3.", True, run_articulated),
    Problem("propeller", "Torsion with the propeller moment",
            "omega^2 = omega_0^2 + Omega^2 (Jz - Jy)/Jx (reference-data 4; Johnson, Helicopter "
            "Theory, not checked); Jx = 0.1, Jy = 0.02, Jz = 0.08 kg m, Omega = 30 rad/s.",
            "0.1%: the propeller moment is uniform along the span, so the closed form holds "
            "mode by mode; what remains is the rod's discretisation error.", True,
            run_propeller),
    Problem("coned-hinges", "Coned rigid blade on flap and lag hinge springs (steady state)",
            "Closed form of issue 13 for a rigid uniform blade, flap hinge inboard of the lag "
            "hinge at e = 0.3 m, L = 5 m, W = 30 rad/s, k_b = I W^2/2, k_z = I W^2/4, precone "
            "4 and 8 deg: equilibrium coning b0, w_b^2 = K_b/I, w_z^2 = K_z/I.",
            "0.1%: the lumped inertia about the hinge of 20 elements is within ~2e-4 of "
            "m L^3/3, the blade's elasticity (EI = 1e11 N m^2) adds ~1e-5.", True,
            run_coned_hinges),
    Problem("coriolis-hinges", "Coned rigid blade with Coriolis forces and a lag damper",
            "Closed form of issue 15: (I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2 = 0 with "
            "G = 2 W I sin b0, on the blade of `coned-hinges` (precone 8 deg), lag damper 0 "
            "and 10% of critical; K_b, K_z and b0 of issue 13's closed form.",
            "0.1%: the lumped inertia about the hinge of 20 elements is within ~2e-4 of "
            "m L^3/3 (the model's own I, K_b, K_z reproduce the roots to 2e-6, "
            "tests/verification/test_complex_modes.py); without the damper Re s / |s| at "
            "round-off, 1e-12 (the system is gyroscopic and conservative).", True,
            run_coriolis_hinges),
    Problem("hub-arm-hinges", "Rigid blade on a hub arm: precone from the hinges "
            "(precone_origin: root)",
            "Closed form of issue 22 for a rigid uniform blade on flap and lag hinge springs "
            "(flap inboard of lag) at the end of a hub arm e = 0.3 m in the rotor plane, the "
            "precone 8 deg (the springs' neutral) starting there; L = 5 m, W = 30 rad/s, "
            "k_b = I W^2/2, k_z = I W^2/4: equilibrium kb (b0 - bp) + W^2 sin b0 (e S1 + "
            "I cos b0) = 0, w_b^2 = K_b/I, w_z^2 = K_z/I, tip height L sin b0; with Coriolis "
            "forces (I s^2 + K_b)(I s^2 + c s + K_z) + G^2 s^2 = 0, G = 2 W I sin b0, lag "
            "damper 0 and 10% of critical.",
            "0.1%: the lumped inertia about the hinge of 20 elements is within ~2e-4 of "
            "m L^3/3, the blade's elasticity (EI = 1e11 N m^2) adds ~1e-5 (with the model's "
            "own I and S1 the agreement is 1e-8, tests/verification/test_precone_origin.py). "
            "The table shows the apex convention with the same root_radius: it follows its "
            "own closed form (hinges at e cos b_p) to 1e-4 and is 0.13% off the hub arm's on "
            "1L.", True, run_hub_arm_hinges),
    Problem("hub-hinges", "Rigid blade on separate flap and lag hinges (rotor.hub), both orders",
            "Closed form of a rigid straight blade on massless rigid hub links (issue 26, "
            "docs/theory.md \"Hubs\"): w_b^2 = W^2 (e_b S1_b + I_b) / I_b about the flap hinge "
            "at e_b, w_z^2 = W^2 e_z S1_z / I_z about the lag hinge at e_z, uncoupled in "
            "either order; with a lag damper c the root of I_z s^2 + c s + K_z. L = 5 m from "
            "root_radius 0.5 m, m = 10 kg/m, W = 30 rad/s, hinges at 0.2 and 0.35 m.",
            "1e-6 with the model's own lumped I and S1 (what is left is the blade's elasticity "
            "at EI = 1e10 N m^2, 1e-8 on the frequencies, 2e-7 on the damped root); 3e-4 "
            "against the continuous integrals: the O(h^2) error of the lumped inertia at 20 "
            "elements.", True, run_hub_hinges),
    Problem("pitch-bearing", "Rigid blade on a pitch bearing with pitch-link stiffness",
            "Closed form of a rigid blade turning about its pitch axis on the pitch link k_p "
            "(issue 26): w_p^2 = (k_p + W^2 sum (J_zz - J_yy)) / sum J_xx (the propeller "
            "moment), Jx, Jy, Jz = 0.1, 0.02, 0.08 kg m, bearing at 0.4 m outboard of the flap "
            "(0.3 m) and lag (0.2 m) hinges; and 1F, 1L with the section's rotary inertia "
            "(K_b gains W^2 sum (J_zz - J_xx), I_b sum J_yy, I_z sum J_zz).",
            "1e-6: the uniform section inertias lump exactly (sum J = J L), the lumped mass "
            "moments are the model's own; what is left is the blade's elasticity (EI = GJ = "
            "1e10 N m^2) and the solver.", True, run_pitch_bearing),
    Problem("straight-limit", "Steady-state model of a straight blade = linear model",
            "The nonlinear steady-state model of the Wright blade (lambda = 12) against the "
            "paper's linear model: they differ only by the stretch of the blade.",
            "3 T/EA: the steady state stretches the blade by the strain T/EA (7e-6 at "
            "EA = 1e12 N, 7e-7 at 1e13 N), which the linear model neglects.",
            True, run_straight_limit),
    Problem("wright", "Rotating uniform cantilever: Wright et al. 1982, one fan-plot sweep",
            "Wright, Smith, Thresher & Wang 1982, as tabulated by Bir 2009 (BModes "
            "verification, Table 3a); reference-data 3.1. L = 31.623 m, m = 100 kg/m, "
            "EI_flap = 1e8 N m^2, so rad/s are the nondimensional omega and lambda.",
            "0.2%, the tolerance of BModes' own comparison (the table has 3 decimals); 20 "
            "elements, one sweep lambda = 0..12 in steps of 0.5.", True, run_wright),
    Problem("convergence", "Mesh convergence (Wright blade, lambda = 6)",
            "Observed order p = log2((f_h - f_h/2) / (f_h/2 - f_h/4)) from 20, 40 and 80 "
            "elements, no reference value needed.",
            "p = 2 +- 0.15: the 3-node element is quadratic but the mass is lumped at the "
            "nodes, so the model's error is O(h^2). EA = GA = 1e11 N (still the "
            "Euler-Bernoulli limit to ~1e-6; 1e13 would leave round-off at 1e-5).", True,
            run_convergence),
    Problem("rigid-strains", "Rigid strains",
            "Thomson, App. D (clamped-free Euler-Bernoulli beam, beta_1 L = 1.875104069, the "
            "root of cos x cosh x = -1); the rigid blade on hinge springs of issue 22 (w_b^2 = "
            "(k_b + W^2 I) / I, w_z^2 = k_z / I). Uniform cantilever L = 4 m, m = 3 kg/m, "
            "EIy = 2e4, EIz = 8e4 N m^2; the hinged blade m = 10 kg/m, L = 10 m, EI = GJ = "
            "1e12 N m^2, W = 10 rad/s, k_b = I W^2 / 2, k_z = I W^2 / 5.",
            "EA, GAy, GAz given as `rigid` (constraints, not stiffnesses). Observed order "
            "2 +- 0.05 between successive meshes to 500 elements (the lumped "
            "inertia's O(h^2); the next term is O(h^4)); the hinged blade within 3e-4 (20 / n)^2 "
            "+ 3e-6 (the lumping's O(h^2) and its flexibility, tests/verification/"
            "test_stiff_hinges.py).", True, run_rigid_strains,
            "With the stiffnesses given as numbers (EA = GA = 1e12 N) the round-off of their "
            "entries, eps GA / l_e, swamps the O(h^2) error from 80 elements on. Rigid, the "
            "strains are constrained (`bladecli.model.constraints`, docs/theory.md) and the "
            "order holds to 500 elements; at 1000 the error is still the O(h^2) one (the "
            "eigen-solver's polish takes its residuals from the congruence summed in extended "
            "precision, docs/theory.md \"Rigid strains\"), and the bound column, that of the "
            "double entries of the Euler-Bernoulli stiffness (EI / l_e^3, growing as n^3.5), "
            "is on the safe side. EA: rigid alone removes the axial part; the cantilever's "
            "floor above is the shear's."),
    Problem("nrel5mw", "NREL 5MW reference blade: its deck's mesh, and its BModes twin",
            "decks/reference/nrel5mw.yaml (the NREL 5MW ElastoDyn deck shipped with pyBModes "
            "1.19.1, `blade import elastodyn`; 12.1 rpm, precone -2.5 deg, about the steady "
            "state) against itself at 320 elements, and decks/reference/nrel5mw-bmodes.yaml "
            "(its BModes deck, `blade import bmodes`), which pyBModes writes from the same "
            "tables to 5 significant digits without AdjBlMs = 1.04536.",
            "Deck mesh: 0.1% of the 320-element answer for 1F, 1L, 2F (the 3-node lumped "
            "element's O(h^2) error, 0.01-0.05% on a uniform beam's first three modes at 20 "
            "elements, doubled for the table's 49 stations falling inside elements; measured "
            "0.03-0.07%). Twin: at rest and radial the mass factor scales every frequency by "
            "AdjBlMs^-1/2 exactly; the bound is half the largest relative difference of the "
            "two decks' EI plus that of their masses (the rounding, ~4e-5), plus 1e-6 for the "
            "fills and the eigen-solve.", True, run_nrel5mw),
    Problem("sensitivity", "Sensitivities against finite differences (paper eq. 48)",
            "Fourth-order central differences of full re-assemblies and re-solves of "
            "decks/paper-table1.yaml, step 1e-3 p_ref; the normalised sensitivities "
            "(p_ref/omega) d omega/dp of 2F, 3F, 1T to m, EIy, Jx, GJ, D45.",
            "Relative 1e-5 where the normalised value exceeds 5e-3, else 5e-8 absolute (1e-2 "
            "and 1e-7 on omega^2, as in tests/verification/test_sensitivity.py): the re-solved "
            "eigenvalues carry ~1e-11 relative error, which the step turns into ~1e-8. "
            "d omega/dD45 vanishes at D45 = 0 by symmetry, so its entries test that floor.",
            True, run_sensitivity),
    Problem("table2", "The paper's Table 2: tailoring by continuation",
            "The paper's Table 2 (initial, Delta p = 0 and minimum-norm frequencies at "
            "K = D45 = 0.4 GJ, /rev) on decks/paper-table1.yaml with the defaults of "
            "`blade tailor` (vary D45, free m, EIy, Jx, GJ, keep 2F, 3F, 1T).",
            "The kept frequencies return to a relative 1e-8 at every accepted step (the "
            "corrector); the changes the coupling causes with Delta p = 0 within 0.025/rev of "
            "the paper's; initial values within 0.1/rev (see the Table 1 note); the rigid "
            "modes, not kept, move less than 0.002/rev.", True, run_table2,
            note=data.TABLE2_NOTE),
    Problem("figure5", "The paper's Figure 5: parameter changes along the path",
            "The paper's statement on its Figure 5: 'the mass of the blade should be reduced "
            "while other parameters should be increased', m and EI_y 'more sensitive' than "
            "J_p and GJ; decks/paper-table1.yaml, K = 0.4 GJ.",
            "Signs exact; the smallest flap-parameter change larger than the largest "
            "torsion-parameter change. With --rcond 1e-3 the kept frequencies within "
            "0.005/rev of their initial values (Table 2's two decimals); with the mass free in "
            "two span halves, to a relative 1e-8.", False, run_figure5,
            note=data.FIGURE5_NOTE),
    Problem("table1", "The paper's Table 1 blade against its Table 2 'Initial' column",
            "decks/paper-table1.yaml: articulated, R = 5.25 m, root_radius 0.136 m (chosen so "
            "that the rigid lag is 0.20/rev; the paper gives no hinge offset), 387 RPM.",
            "0.1/rev at 80 elements: the elastic modes sit 0.5-1.9% below the paper's, for the "
            "reasons below; we did not tune the model to match.", False, run_table1,
            note=data.TABLE1_NOTE),
    Problem("tm4760", "TM-4760 blade against MBDyn's beam3 fan plot",
            "Wilkie, Mirick & Langston 1997 (NASA TM-4760), as modelled in MBDyn by P. "
            "Masarati (zanoni-mbdyn/MBDyn, tests/rbk/tm4760/README, beam3 table; "
            "reference-data 2.3); the shipped decks/tm4760.yaml, one sweep 0-660 RPM.",
            "Per mode, relative, plus 0.006 Hz for the table's two decimals: 1L 0.5%, 1F 0.3% "
            "(rigid modes); 2F, 3F 0.2% and 4F 0.35% (different mass lumping); 2L 0.6% (the "
            "deck keeps the section's lag rotary inertia Jz = Jx, MBDyn's bodies have none); "
            "1T 0.6% (the propeller moment, which MBDyn's model omits). 1L at 0 RPM is left "
            "out: MBDyn's 0.07 Hz is the frequency damped by the hinge's lag damper "
            "(zeta = 0.52 at rest; our undamped 0.078 Hz gives 0.067 Hz damped, "
            "tests/verification/test_tm4760.py).", True, run_tm4760),
    Problem("tm4760-mbdyn-inertia", "TM-4760 with MBDyn's inertia (Jy = Jz = 0)",
            "As above, with the section rotary inertias Jy, Jz set to 0 like MBDyn's bodies "
            "(no lag rotary inertia, no propeller moment).",
            "0.25% on every mode, plus 0.006 Hz: the 2L and 1T exceptions vanish; what remains "
            "is the different mass lumping.", False, run_tm4760_mbdyn_inertia),
)
"""Every built-in problem, in report order."""


def select(quick: bool) -> tuple[Problem, ...]:
    """The quick subset, or every problem."""
    return tuple(p for p in PROBLEMS if p.quick or not quick)


def run_problem(problem: Problem) -> ProblemResult:
    """Run one problem and time it."""
    start = time.perf_counter()
    outcome = problem.run()
    return ProblemResult(problem, outcome, time.perf_counter() - start)


def run(quick: bool = False,
        on_problem: Callable[[Problem], None] | None = None) -> VerificationResult:
    """Run the quick subset or every problem.

    Args:
        quick: only the problems marked quick (under 30 s together).
        on_problem: called with each problem before it runs (progress display).
    """
    start = time.perf_counter()
    results = []
    for p in select(quick):
        if on_problem is not None:
            on_problem(p)
        results.append(run_problem(p))
    return VerificationResult(quick, tuple(results), time.perf_counter() - start)
