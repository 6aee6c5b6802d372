"""Sensitivities of complex eigenvalues (issue 15) against central finite differences.

Glossary:
    s        complex eigenvalue of (s^2 M + s (Omega G1 + C) + K) x = 0, 1/s
    ds/dp    -y^H (s^2 dM + s (Omega dG1 + dC) + dK) x / y^H (2 s M + B) x (eq. S1 of
             `bladecli.solvers.complex_sensitivity`)
    zeta     damping ratio -Re s / |s|
    h        finite-difference step, 1e-2 of the parameter's reference value

Blades: the paper's Table 1 blade with its lag damper (decks/paper-table1-lag-damper.yaml),
Coriolis forces and structural damping mu on every strain component, straight linear model,
8 elements; and the coned hingeless blade (decks/coned-hingeless.yaml) about its steady state,
with Coriolis and mu (the derivatives include the change of the state and of the node frames).
The twin re-assembles (re-solves the steady state of) the changed blade on the same mesh at
p +- h and p +- h/2 and Richardson-extrapolates the central differences.

Tolerance: the largest of 1e-5 relative (the issue's), four times the finite difference's own
error estimate 4/3 |D(h) - D(h/2)| (truncation, and the round-off of the re-solved eigenvalues
divided by h: the lag mode of the articulated blade carries ~1e-8 of relative round-off from
the matrices' entries, EA/EI ~ 1e6), and the resolution floor 1e-9 |s| / h of a difference
quotient of eigenvalues converged to ~1e-9 (for derivatives that vanish by symmetry).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.model.derivatives import Parameter, perturbed_spec, reference_value
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.quadratic import steady_quadratic, straight_quadratic
from bladecli.solvers.complex_modes import solve_complex
from bladecli.solvers.complex_sensitivity import (
    complex_sensitivities,
    steady_quadratic_derivatives,
)
from bladecli.solvers.steady import modal_model, solve_steady
from bladecli.units import rpm_to_rad_s

DECKS = Path(__file__).resolve().parents[2] / "decks"
RTOL = 1e-5
MU = (1e-4, 1e-4, 1e-4, 2e-4, 3e-4, 5e-4)


def _spec(name: str, elements: int):
    return dataclasses.replace(to_spec(load_deck(DECKS / name)), coriolis=True,
                               damping_mu=MU, elements=elements)


def _straight_s(spec, mesh, omega, count):
    return solve_complex(straight_quadratic(assemble(spec, mesh=mesh)), omega, count).s


def _steady_s(spec, mesh, omega, count):
    blade = NonlinearBlade.of(spec, mesh=mesh)
    state = solve_steady(blade, omega)
    return solve_complex(steady_quadratic(blade, state.q, modal_model(blade, state)), omega,
                         count).s


def _central(spec, p, step, mesh, solve, targets):
    """Central differences of the eigenvalues nearest ``targets`` and of their damping ratios."""
    omega = rpm_to_rad_s(spec.rpm)

    def at(delta: float) -> np.ndarray:
        s = solve(perturbed_spec(spec, p, delta), mesh, omega, 10)
        return np.array([s[np.argmin(np.abs(s - t))] for t in targets])

    up, down = at(step), at(-step)
    zeta_up, zeta_down = -up.real / np.abs(up), -down.real / np.abs(down)
    return (up - down) / (2 * step), (zeta_up - zeta_down) / (2 * step)


def _check(spec, result, mesh, solve, params) -> None:
    omega = rpm_to_rad_s(spec.rpm)
    s0 = solve(spec, mesh, omega, 8)
    for name in params:
        p = Parameter.parse(name)
        ref, _ = reference_value(spec, p)
        entries = [e for e in result.entries if e.parameter == p.label]
        j = np.array([e.mode_index - 1 for e in entries])

        h = 1e-2 * ref
        (d1, z1), (d2, z2) = (_central(spec, p, step, mesh, solve, s0[j]) for step in (h, h / 2))
        fd, fz = (4 * d2 - d1) / 3, (4 * z2 - z1) / 3
        ours = np.array([e.ds_dp for e in entries])
        ours_z = np.array([e.d_damping_ratio_dp for e in entries])
        resolution = 1e-9 * np.abs(s0[j]) / h
        tol = np.maximum(np.maximum(RTOL * np.abs(fd), 4 / 3 * 4 * np.abs(d2 - d1)), resolution)
        assert np.all(np.abs(ours - fd) <= tol), (name, ours, fd, np.abs(ours - fd) / tol)
        tol_z = np.maximum(np.maximum(RTOL * np.abs(fz), 4 / 3 * 4 * np.abs(z2 - z1)),
                           resolution / np.abs(s0[j]))
        assert np.all(np.abs(ours_z - fz) <= tol_z), (name, ours_z, fz)


STRAIGHT_PARAMS = ("m", "EIy", "EIz", "Jx", "Jz", "GJ", "D45", "m@0.5:1", "c_rz", "mu_EIz",
                   "mu_GJ")


def test_straight_model_complex_sensitivities_match_finite_differences() -> None:
    spec = _spec("paper-table1-lag-damper.yaml", 8)
    model = assemble(spec)
    result = complex_sensitivities(straight_quadratic(model), STRAIGHT_PARAMS, count=5)
    assert result.method == "complex"
    assert [m.label for m in result.modes] == ["1L", "1F", "2F", "3F", "1T"]
    _check(spec, result, model.mesh, _straight_s, STRAIGHT_PARAMS)


STEADY_PARAMS = ("m", "EIy", "Jx", "GJ", "EIz@0.5:1", "mu_EIz", "mu_GJ")


def test_steady_model_complex_sensitivities_match_finite_differences() -> None:
    spec = _spec("coned-hingeless.yaml", 8)
    blade = NonlinearBlade.of(spec)
    state = solve_steady(blade, rpm_to_rad_s(spec.rpm))
    qm = steady_quadratic(blade, state.q, modal_model(blade, state))
    result = complex_sensitivities(
        qm, STEADY_PARAMS, count=4,
        derivatives=lambda p: steady_quadratic_derivatives(blade, state, qm, p))
    _check(spec, result, blade.mesh, _steady_s, STEADY_PARAMS)


def test_damper_sensitivity_of_the_lag_mode_is_the_rigid_hinge_one() -> None:
    # rigid lag hinge, I s^2 + c s + K_z = 0: ds/dc = -s / (2 I s + c); with the model's own
    # s and I = c / (2 zeta w_n) the closed form must match the analytic derivative. I is that
    # of the rigid rotation (x_r^T M x_r); the elastic lag modes change it by (w / w_2L)^2
    spec = dataclasses.replace(to_spec(load_deck(DECKS / "paper-table1-lag-damper.yaml")),
                               coriolis=False)
    model = assemble(spec)
    res = complex_sensitivities(straight_quadratic(model), "c_rz", "1L", count=3)
    (e,) = res.entries
    x = np.zeros((model.mesh.n_nodes, 6))
    x[:, 1], x[:, 5] = model.mesh.x, 1.0
    xr = model.coordinates(x.reshape(-1)[model.free])  # the hinge coordinate
    I = float(xr @ (model.M @ xr))
    s = solve_complex(straight_quadratic(model), rpm_to_rad_s(spec.rpm), 1).s[0]
    c = spec.root_dampers[5]
    w2l = abs(solve_complex(straight_quadratic(model), rpm_to_rad_s(spec.rpm), 8).s[-1])
    assert e.ds_dp == pytest.approx(-s / (2 * I * s + c), rel=10 * (abs(s) / w2l) ** 2 + 1e-6)
