"""Sensitivities of aeroelastic eigenvalues (issue 25 item 4) against finite differences:
about the straight blade, and about the loaded steady state (`bladecli.solvers.aero_steady`).

Glossary:
    s        complex eigenvalue of (s^2 M + s (G + C + Ca) + K + Ka) x = 0, 1/s
    p        a section parameter: chord (m), lift_slope (1/rad), ac (m) of the aero table, or
             a structural property (m, EIz), changed on every row (the whole blade)
    zeta     damping ratio -Re s / |s|
    FD(h)    central difference (s(p + h) - s(p - h)) / (2 h), the decks re-assembled and
             solved (the momentum inflow re-solved with them)

Tolerance of ds/dp against FD(h): the truncation of FD(h) is h^2 s'''/6 + O(h^4); FD(2h) has
four times it, so |FD(2h) - FD(h)| / 3 estimates it and |FD(2h) - FD(h)| bounds it with a
margin of 3. The round-off of FD(h) is about eps_s |s| / h with eps_s the relative round-off of
an eigenvalue (1e-12 taken, with the momentum inflow solved to 1e-15 and the eigenpairs
refined; measured agreement is far below the sum). The analytic side is exact to round-off
(the stencil of `bladecli.model.aero.jacobian_derivative` has no truncation in the section
data; its inflow part truncates at about 1e-12 relative).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bladecli.cases.models import quadratic_model
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.aero import node_weights
from bladecli.model.derivatives import Parameter, perturbed_spec
from bladecli.solvers.complex_modes import solve_complex
from bladecli.solvers.complex_sensitivity import complex_sensitivities
from bladecli.units import rpm_to_rad_s

DECKS = Path(__file__).resolve().parents[2] / "decks"
EPS_S = 1.0e-12
LABELS = ("1L", "1F", "2F", "1T")


@pytest.fixture(scope="module")
def hover_spec():
    # about the straight blade (physics.steady_state: linear); about the loaded steady state,
    # the deck's default, below (test_loaded_...)
    spec = to_spec(load_deck(DECKS / "hover-articulated.yaml"), elements=12)
    return dataclasses.replace(spec, steady_state="linear")


def _with_aero(spec, name: str, delta: float):
    table = spec.aero.table
    changed = dataclasses.replace(table, **{name: getattr(table, name) + delta})
    return dataclasses.replace(spec, aero=dataclasses.replace(spec.aero, table=changed))


def _changed(spec, name: str, delta: float):
    if name in ("chord", "lift_slope", "ac"):
        return _with_aero(spec, name, delta)
    return perturbed_spec(spec, Parameter(name), delta)


def _eigenvalues(spec) -> np.ndarray:
    qm, _ = quadratic_model(spec)
    return solve_complex(qm, rpm_to_rad_s(spec.rpm), 12).s


def _nearest(values: np.ndarray, s0: complex) -> complex:
    return complex(values[np.argmin(np.abs(values - s0))])


@pytest.mark.parametrize(("name", "step"), [
    ("chord", 0.53e-3), ("lift_slope", 5.73e-3), ("ac", 0.53e-3), ("m", 13.0e-3),
    ("EIz", 3.0e3)])
def test_aero_eigenvalue_derivatives_match_finite_differences(hover_spec, name, step):
    qm, _ = quadratic_model(hover_spec)
    result = complex_sensitivities(qm, name, list(LABELS), count=8)
    for entry in result.entries:
        s0 = complex(next(m.eigenvalue for m in result.modes if m.label == entry.label))
        fd, fdz = {}, {}
        for h in (step, 2 * step):
            up = _nearest(_eigenvalues(_changed(hover_spec, name, h)), s0)
            down = _nearest(_eigenvalues(_changed(hover_spec, name, -h)), s0)
            fd[h] = (up - down) / (2 * h)
            fdz[h] = (-up.real / abs(up) + down.real / abs(down)) / (2 * h)
        tol = abs(fd[2 * step] - fd[step]) + EPS_S * abs(s0) / step
        assert abs(entry.ds_dp - fd[step]) <= tol, (entry.label, name, entry.ds_dp, fd, tol)
        # d zeta/dp (the chain rule from ds/dp) against zeta's own central differences
        tol_z = abs(fdz[2 * step] - fdz[step]) + EPS_S / step
        assert abs(entry.d_damping_ratio_dp - fdz[step]) <= tol_z, (entry.label, name, fdz)


def test_aero_derivative_is_additive_over_span_ranges(hover_spec):
    """The change over [0, 1] is the sum of the changes over [0, 0.5) and [0.5, 1]."""
    qm, _ = quadratic_model(hover_spec)
    result = complex_sensitivities(qm, "chord,chord@0:0.5,chord@0.5:1", ["1F"], count=6)
    whole, inboard, outboard = (e.ds_dp for e in result.entries)
    assert abs(whole - inboard - outboard) <= 1e-10 * abs(whole)
    assert abs(outboard) > abs(inboard)  # the lift acts mostly outboard


def test_node_weights_of_a_span_range():
    span = np.linspace(0.0, 1.0, 5)
    values = np.arange(5.0)
    assert node_weights(span, values, 0.25, 0.75, False).tolist() == [0, 1, 1, 0, 0]
    assert node_weights(span, values, 0.5, 1.0, True).tolist() == [0, 0, 2, 3, 4]


# ----------------------------------------------------------------------------------------------
# about the loaded steady state (the default with aerodynamics; docs/theory.md A10-A12)
#
# FD of the whole pipeline: the changed deck's steady state re-solved (its inflow or BEM
# induction with it), its modal model, Ca, Ka and complex modes; central differences D(h),
# D(2h), D(4h), Richardson R(h) = (4 D(h) - D(2h)) / 3 (truncation h^4), R(2h) likewise (16
# times it): |R(2h) - R(h)| bounds the truncation of R(h) with a margin of 15. Round-off: the
# steady state is converged to `STEP_RTOL` (1e-10) of itself, so an eigenvalue to about
# EPS_STEADY |s|, and R(h) carries (4 + 1/2) / 3 EPS_STEADY |s| / h of it (2 taken). The
# step h = 1e-2 of the parameter's reference value balances both (measured on the hover deck:
# truncation estimates 1e-9 to 2e-5 of ds/dp, round-off 1e-8).
# The analytic side has its own error, its central differences' (A10's J_air v and the state
# derivatives at `DIRECTION_STEP`, A11's path derivatives at `PATH_STEP`): estimated by the
# change of ds/dp when both steps are halved (their truncation falls 16- and 64-fold, their
# round-off doubles), twice that taken.

EPS_STEADY = 1.0e-10
REL_STEP = 1.0e-2
HINGE_RTOL = 2.0e-6
"""The model's own consistency in hinge coordinates: `linearize` assembles the material part
as Z K_m Z, equal to T^T K_m T only as far as K_m annihilates the rigid motions of the
deflected blade (up to the interpolation of rotation vectors), and A12 uses that identity.
Measured on the hover deck: d s/d chord of 2F differs from the finite differences by 8.5e-7
of itself whatever the steps (PATH_STEP 3e-3 to 2e-2, DIRECTION_STEP halved). Taken of the
derivative or of |s| / p_ref (its unit in the normalised sensitivity), whichever is larger: a
derivative near zero (d s/d EIz of 2F, 1.5e-4 of |s| / p_ref) has an absolute error of that
size (measured 2e-8 of |s| / p_ref)."""


def _loaded_sensitivities(spec, names: str, labels, count: int):
    from bladecli.model.aero import aero_of
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.model.quadratic import steady_quadratic
    from bladecli.solvers import steady
    from bladecli.solvers.complex_sensitivity import steady_quadratic_derivatives

    blade = NonlinearBlade.of(spec)
    state = steady.solve_steady(blade, rpm_to_rad_s(spec.rpm))
    model = steady.modal_model(blade, state)
    qm = steady_quadratic(blade, state.q, model,
                          aero=aero_of(spec, model, blade, state.q, state.omega_rad_s))
    return complex_sensitivities(
        qm, names, list(labels), count=count,
        derivatives=lambda p: steady_quadratic_derivatives(blade, state, qm, p))


def _loaded_comparison(spec, name: str, labels, count: int, monkeypatch):
    """Per mode: (label, |analytic - R(h)| / |R(h)| of ds/dp, tolerance / |R(h)|, the same
    two of d zeta/dp, the tolerance of ds/dp in units of |s| / p_ref)."""
    from bladecli.model.derivatives import reference_value
    from bladecli.solvers import aero_steady, steady

    result = _loaded_sensitivities(spec, name, labels, count)
    with monkeypatch.context() as m:
        m.setattr(aero_steady, "PATH_STEP", aero_steady.PATH_STEP / 2.0)
        for module in (steady, aero_steady):
            m.setattr(module, "DIRECTION_STEP", steady.DIRECTION_STEP / 2.0)
        halved = {e.label: e for e in _loaded_sensitivities(spec, name, labels, count).entries}
    p_ref = abs(reference_value(spec, Parameter(name))[0])
    h = REL_STEP * p_ref
    solved = {k: (_eigenvalues(_changed(spec, name, k * h)),
                  _eigenvalues(_changed(spec, name, -k * h))) for k in (1, 2, 4)}
    out = []
    for entry in result.entries:
        s0 = complex(next(m.eigenvalue for m in result.modes if m.label == entry.label))
        d, dz = {}, {}
        for k, (up, down) in solved.items():
            a, b = _nearest(up, s0), _nearest(down, s0)
            d[k] = (a - b) / (2 * k * h)
            dz[k] = (-a.real / abs(a) + b.real / abs(b)) / (2 * k * h)
        r1, r2 = (4 * d[1] - d[2]) / 3, (4 * d[2] - d[4]) / 3
        z1, z2 = (4 * dz[1] - dz[2]) / 3, (4 * dz[2] - dz[4]) / 3
        other = halved[entry.label]
        tol = (abs(r2 - r1) + 2 * EPS_STEADY * abs(s0) / h
               + 2 * abs(entry.ds_dp - other.ds_dp)
               + HINGE_RTOL * max(abs(r1), abs(s0) / p_ref))
        tol_z = (abs(z2 - z1) + 2 * EPS_STEADY / h
                 + 2 * abs(entry.d_damping_ratio_dp - other.d_damping_ratio_dp)
                 + HINGE_RTOL * max(abs(z1), 1.0 / p_ref))
        out.append((entry.label, abs(entry.ds_dp - r1) / abs(r1), tol / abs(r1),
                    abs(entry.d_damping_ratio_dp - z1) / abs(z1), tol_z / abs(z1),
                    tol * p_ref / abs(s0)))
    return out


@pytest.fixture(scope="module")
def loaded_spec():
    """The hover deck in its default, loaded steady state (coned and lagged by the air)."""
    spec = to_spec(load_deck(DECKS / "hover-articulated.yaml"), elements=12)
    assert spec.needs_steady_solve
    return spec


@pytest.mark.parametrize("name", ["chord", "lift_slope", "m", "c_rz"])
def test_loaded_hover_derivatives_match_finite_differences(loaded_spec, name, monkeypatch):
    for label, err, tol, err_z, tol_z, tol_unit in _loaded_comparison(
            loaded_spec, name, LABELS, 8, monkeypatch):
        assert err <= tol, (label, name, err, tol)
        assert err_z <= tol_z, (label, name, err_z, tol_z)
        assert tol_unit < 1e-5  # a sharp comparison: 1e-5 of the normalised sensitivity


@pytest.mark.slow
@pytest.mark.parametrize("name", ["ac", "EIz", "EIy", "GJ"])
def test_loaded_hover_derivatives_more_parameters(loaded_spec, name, monkeypatch):
    for label, err, tol, err_z, tol_z, _ in _loaded_comparison(loaded_spec, name, LABELS, 8,
                                                               monkeypatch):
        assert err <= tol, (label, name, err, tol)
        assert err_z <= tol_z, (label, name, err_z, tol_z)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["chord", "lift_slope", "m"])
def test_loaded_wind_bem_derivatives_match_finite_differences(name, monkeypatch):
    """The NREL 5MW blade in wind at rated speed (BEM induction re-solved with the state), on
    a short mesh: 1F and 1L. (No stiffness: a uniform change of 1e-2 of the mean EIy is 20
    times the tip's EIy, and the differences' own truncation estimate is then 1e-2.)"""
    spec = to_spec(load_deck(DECKS / "reference" / "nrel5mw-aero.yaml"), elements=10)
    for label, err, tol, err_z, tol_z, _ in _loaded_comparison(spec, name, ("1F", "1L"), 6,
                                                               monkeypatch):
        assert err <= tol, (label, name, err, tol)
        assert err_z <= tol_z, (label, name, err_z, tol_z)


def test_air_change_with_the_state_matters(loaded_spec):
    """dq/dp with the inflow re-solved (A10) against the steady states of the changed deck:
    the held-inflow tangent alone misses the inflow's change (measured: 2% of dq/dm)."""
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.solvers import steady
    from bladecli.solvers.aero_steady import aero_path

    omega = rpm_to_rad_s(loaded_spec.rpm)

    def state(spec):
        return steady.solve_steady(NonlinearBlade.of(spec), omega).q

    blade = NonlinearBlade.of(loaded_spec)
    st = steady.solve_steady(blade, omega)
    h = 0.13  # 1% of m
    d = {k: (state(_changed(loaded_spec, "m", k * h)) - state(_changed(loaded_spec, "m", -k * h)))
         / (2 * k * h) for k in (1, 2)}
    fd = (4 * d[1] - d[2]) / 3
    est = np.linalg.norm(d[2] - d[1])  # the truncation of d[1], 3 times (that of fd: smaller)
    v = aero_path(blade, st, Parameter("m")).v
    held = steady.state_derivative(blade, st, steady.parameter_blade(blade, Parameter("m")))
    assert np.linalg.norm(v - fd) <= est + 1e-6 * np.linalg.norm(fd)
    assert np.linalg.norm(held - fd) > 100 * np.linalg.norm(v - fd)
