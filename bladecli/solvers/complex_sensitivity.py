"""Sensitivities of complex eigenvalues: Coriolis forces and damping (issue 15).

For a simple eigenvalue s of ``Q(s) x = (s^2 M + s B + K) x = 0``, B = Omega G1 + C, with its
left eigenvector y (``y^H Q(s) = 0``), differentiating ``y^H Q(s) x = 0`` gives

    ds/dp = -y^H (s^2 dM + s (Omega dG1 + dC) + dK) x / y^H (2 s M + B) x                  (S1)

(the eigenvector's own derivative drops out: y^H Q(s) = 0). The solver scales y so that the
denominator is 1 (`bladecli.solvers.complex_modes.solve_complex` with ``left=True``). From ds/dp
follow the derivatives of the damped frequency w_d = Im s and of the damping ratio
zeta = -Re s / |s|:  d w_d = Im ds,  d zeta = -(Re ds + zeta d|s|) / |s|,  d|s| = Re(conj(s) ds)
/ |s|.

The matrix derivatives, per parameter:

* dM, dK: `bladecli.model.derivatives.matrix_derivatives` (straight model) or
  `bladecli.solvers.steady.steady_derivatives` (about a steady state, with the change of the
  state dq/dp);
* dG1: G1 is linear in the node bodies (`bladecli.model.gyroscopic`), so dG1 is G1 of the body
  derivatives; about a steady state, plus the change of the node frames with the state,
  (dG1/dq)[dq/dp], by the Richardson-extrapolated central difference of
  `bladecli.solvers.steady.along_state`;
* dC: a root damper ``c_rz`` gives the unit matrix on its DOF; a structural-damping parameter
  ``mu_EIy`` gives the damping matrix of unit mu on that component; a stiffness parameter
  (EIy, D45, ...) with structural damping gives the elastic operator of diag(mu) dD; about a
  steady state plus (dC/dq)[dq/dp].

With aerodynamics about a steady state (the default: the blade coned and bent by its own
loads) the state's change dq/dp carries the air re-solved with the state, and K, Ca and Ka
change along the parameter's path (`bladecli.solvers.aero_steady`, docs/theory.md A10-A12);
about the straight blade dCa and dKa are `bladecli.model.aero.AeroOperator.derivative`.

Modal damping (``structural_damping.modal``) is defined through the normal modes, whose own
derivatives it would need: its sensitivities are refused with a message.
Every analytic derivative has a central-difference twin in
tests/verification/test_complex_sensitivity.py.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from bladecli.errors import SelectionError, SolverError
from bladecli.model.assembly import NDOF, block_matrix
from bladecli.model.beam import elastic_stiffnesses
from bladecli.model.damping import (
    steady_structural_damping_matrix,
    steady_viscous_matrix,
    structural_damping_matrix,
)
from bladecli.model.derivatives import (
    Parameter,
    body_derivative_arrays,
    check_normalize,
    evaluation_stiffness_derivatives,
    log_scale,
    log_twin,
    matrix_derivatives,
    parse_parameters,
    reference_value,
)
from bladecli.model.gyroscopic import gyroscopic_blocks, steady_gyroscopic_matrix
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.model.quadratic import QuadraticModel
from bladecli.results import Sensitivity, SensitivityResult
from bladecli.solvers.aero_steady import aero_path
from bladecli.solvers.complex_modes import ComplexEigenSolution, modes_of, solve_complex
from bladecli.solvers.sensitivity import select_modes
from bladecli.solvers.steady import (
    SteadyState,
    along_state,
    parameter_blade,
    state_derivative,
    steady_derivatives,
)
from bladecli.units import rad_s_to_hz, rpm_to_rad_s

REPEATED_RTOL = 1.0e-5
"""Eigenvalues closer than this (relative to |s|) count as repeated: (S1) needs a simple one."""

_EZ = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class QuadraticDerivatives:
    """Derivatives of M, K, G1 and C (and of the aerodynamic Ca and Ka) with respect to one
    parameter, free DOFs, CSR.

    Attributes:
        parameter: the parameter.
        dM: dM/dp. dK: dK/dp at the speed. dG1: dG1/dp (per unit Omega). dC: dC/dp.
        dCa, dKa: dCa/dp and dKa/dp at the speed (None: zero, in vacuum or a parameter the
            strips do not depend on).
    """

    parameter: Parameter
    dM: sp.csr_matrix  # noqa: N815 (paper notation)
    dK: sp.csr_matrix  # noqa: N815
    dG1: sp.csr_matrix  # noqa: N815
    dC: sp.csr_matrix  # noqa: N815
    dCa: sp.csr_matrix | None = None  # noqa: N815
    dKa: sp.csr_matrix | None = None  # noqa: N815

    def dQ(self, s: complex, omega_rad_s: float) -> sp.csr_matrix:
        """s^2 dM + s (Omega dG1 + dC + dCa) + dK + dKa."""
        B = omega_rad_s * self.dG1 + self.dC
        K = self.dK
        if self.dCa is not None and self.dKa is not None:
            B, K = B + self.dCa, K + self.dKa
        return (s * s * self.dM + s * B + K).tocsr()


def _refuse_modal(qm: QuadraticModel) -> None:
    if qm.modal_damping is not None and any(r != 0.0 for r in qm.modal_damping):
        raise SelectionError(
            "sensitivities of complex modes with physics.structural_damping.modal are not "
            "available: the modal damping matrix is built from the normal modes, whose own "
            "derivatives it would need. Use structural_damping.mu (stiffness proportional) or "
            "root_dampers, or compute the sensitivities without damping."
        )


def _damper_matrix(free: np.ndarray, param: Parameter) -> sp.csr_matrix:
    """dC of a root damper: 1 on its DOF (when it is free)."""
    c = (free == param.damping_index).astype(float)
    return sp.diags(c, format="csr")


def _unit_mu(param: Parameter) -> np.ndarray:
    mu = np.zeros(NDOF)
    mu[param.damping_index] = 1.0
    return mu


def quadratic_derivatives(qm: QuadraticModel, param: Parameter, omega_rad_s: float
                          ) -> QuadraticDerivatives:
    """The matrix derivatives of the straight model (module doc).

    Args:
        qm: the quadratic model of the straight blade.
        param: the parameter.
        omega_rad_s: rotor speed, rad/s (for dK = dK0 + Omega^2 dK2).
    """
    model = qm.model
    spec, mesh, free = model.spec, model.mesh, model.free
    n = free.size
    md = matrix_derivatives(model, param)
    dG1 = sp.csr_matrix((n, n))
    if qm.coriolis and param.kind == "inertia":
        dG1 = model.congruence(block_matrix(mesh, model.carrier, node_blocks=gyroscopic_blocks(
            body_derivative_arrays(model, param), _EZ)))
    dC = sp.csr_matrix((n, n))
    if param.kind == "damper":
        dC = _damper_matrix(free, param)
    elif param.kind == "damping":
        dC = structural_damping_matrix(model, _unit_mu(param))
    elif param.kind == "stiffness" and spec.damping_mu is not None:
        conn = mesh.connectivity
        le = mesh.x[conn[:, 2]] - mesh.x[conn[:, 0]]
        dD = evaluation_stiffness_derivatives(spec, mesh, param, np.asarray(spec.damping_mu))
        dC = model.material(block_matrix(mesh, model.carrier, elastic_stiffnesses(le, dD)))
    dCa = dKa = None
    if param.kind == "aero":
        if qm.aero is None:
            raise SelectionError(
                f"parameter {param.name!r} is aerodynamic section data, and these complex "
                "modes have no aerodynamics; give the deck physics.aerodynamics: quasi-steady "
                "with an aero block (or --aero)")
        from bladecli.model.aero import node_weights  # (not at import: modes in vacuum)

        strips = qm.aero.strips
        weights = node_weights(mesh.span, getattr(strips, param.name), param.span_start,
                               param.span_end, param.proportional)
        dCa, dKa = qm.aero.derivative(omega_rad_s, param.name, weights)
    return QuadraticDerivatives(param, md.dM, md.dK(omega_rad_s), dG1, dC, dCa, dKa)


def steady_quadratic_derivatives(blade: NonlinearBlade, state: SteadyState, qm: QuadraticModel,
                                 param: Parameter) -> QuadraticDerivatives:
    """The matrix derivatives about a steady state, with the change of the state (module doc);
    with aerodynamics (``qm.aero``) also dCa and dKa, the air re-solved along the parameter's
    path (`bladecli.solvers.aero_steady.aero_path`).

    Args:
        blade: the geometrically exact blade.
        state: its steady state.
        qm: the quadratic model about it (`bladecli.model.quadratic.steady_quadratic`).
        param: the parameter.
    """
    q, free = state.q, blade.free
    n = free.size
    blade_p = parameter_blade(blade, param)
    path = None
    if qm.aero is not None:  # the air re-solved with the state (`aero_steady`, A10-A12)
        path = aero_path(blade, state, param)
        v = path.v
        md = steady_derivatives(blade, state, param, direction=v,
                                moved_tangent=path.tangent_change())
    else:
        v = state_derivative(blade, state, blade_p)
        md = steady_derivatives(blade, state, param, direction=v)
    spec = blade.spec
    dG1 = sp.csr_matrix((n, n))
    if qm.coriolis:
        if param.kind == "inertia":
            dG1 = steady_gyroscopic_matrix(blade_p, q)
        moved = along_state(lambda x: steady_gyroscopic_matrix(blade, x), blade, q, v)
        if moved is not None:
            dG1 = dG1 + moved
    dC = sp.csr_matrix((n, n))
    mu = None if spec.damping_mu is None else np.asarray(spec.damping_mu)
    if param.kind == "damper":
        dC = _damper_matrix(free, param)
    elif param.kind == "damping":
        dC = steady_structural_damping_matrix(blade, q, _unit_mu(param))
    elif param.kind == "stiffness" and mu is not None:
        dD = evaluation_stiffness_derivatives(spec, blade.mesh, param, mu)
        dC = steady_viscous_matrix(blade, q, dD)
    if mu is not None:
        moved = along_state(lambda x: steady_structural_damping_matrix(blade, x, mu), blade,
                            q, v)
        if moved is not None:
            dC = dC + moved
    # in the model's coordinates with the T of the state held fixed, as `steady_derivatives`
    basis = blade.root_basis(q)
    dCa = dKa = None
    if path is not None:
        moved_air = path.aero_change(qm.model)
        if moved_air is not None:
            dCa, dKa = moved_air
    return QuadraticDerivatives(param, md.dM, md.dK0, basis.congruence(dG1),
                                basis.congruence(dC), dCa, dKa)


def eigenvalue_derivatives(sol: ComplexEigenSolution, j: int,
                           derivs: Sequence[QuadraticDerivatives], omega_rad_s: float
                           ) -> np.ndarray:
    """ds/dp of eigenpair j for every parameter, (S1), (p,) complex."""
    if sol.left is None:
        raise SolverError("the eigenvalue derivatives need the left eigenvectors")
    s = complex(sol.s[j])
    x, y = sol.vectors[:, j], sol.left[:, j]
    return np.array([-np.vdot(y, d.dQ(s, omega_rad_s) @ x) for d in derivs])


def _check_simple(s: np.ndarray, chosen: Sequence[int], labels: Sequence[str]) -> None:
    pairs = []
    for j in chosen:
        for k in range(s.size):
            if k != j and abs(s[k] - s[j]) <= REPEATED_RTOL * max(abs(s[j]), 1e-300):
                pairs.append(f"{labels[j]} and {labels[k]}")
    if pairs:
        raise SolverError(
            "repeated or nearly repeated eigenvalues: " + "; ".join(pairs) + ": the derivative "
            f"(S1) needs a simple eigenvalue (relative gap above {REPEATED_RTOL:.0e})."
        )


def complex_sensitivities(
    qm: QuadraticModel,
    params: str | Sequence[Parameter | str],
    modes: str | Sequence[str | int] | None = None,
    *,
    rpm: float | None = None,
    count: int = 10,
    derivatives: Callable[[Parameter], QuadraticDerivatives] | None = None,
    normalize: str = "mean",
) -> SensitivityResult:
    """Sensitivities of the complex eigenvalues of selected modes to selected parameters.

    Args:
        qm: the blade with its gyroscopic and damping matrices.
        params: parameters or their text, or one comma-separated text; besides the section
            properties also ``c_ux`` ... ``c_rz`` (root dampers) and ``mu_EA`` ... ``mu_EIz``.
        modes: labels or 1-based indices among the ``count`` modes; None: every oscillating one.
        rpm: rotor speed, rev/min; default the deck's.
        count: number of modes computed (selection range).
        derivatives: the matrix derivatives of a parameter; default `quadratic_derivatives` of
            the straight model (a model about a steady state passes
            `steady_quadratic_derivatives`).
        normalize: ``"mean"``, or ``"log"`` to add the elasticity d ln Im s / d ln p of
            p -> (1 + eps) p (`bladecli.solvers.sensitivity.frequency_sensitivities`).

    Returns:
        One `Sensitivity` per (mode, parameter) with ``ds_dp`` and ``d_damping_ratio_dp``; its
        frequency fields are those of the damped frequency Im s. ``method`` is ``"complex"``.

    Raises:
        SelectionError: an unknown parameter or mode, a non-oscillating mode, modal damping.
        SolverError: a repeated eigenvalue among the selected modes, or a solver failure.
    """
    _refuse_modal(qm)
    check_normalize(normalize)
    seen = parse_parameters(params)
    model = qm.model
    rpm = model.spec.rpm if rpm is None else float(rpm)
    omega = rpm_to_rad_s(rpm)
    n_mass = model.n_inertial
    sol = solve_complex(qm, omega, min(count + 1, n_mass), left=True)
    result = modes_of(qm, sol, omega)
    listed = dataclasses.replace(result, modes=result.modes[:count])
    chosen = select_modes(listed, modes)
    if not chosen:
        raise SelectionError("no oscillating mode among the computed ones")
    idx = [m.index - 1 for m in chosen]
    _check_simple(sol.s, idx, [m.label for m in result.modes])
    wanted = list(seen) + ([log_twin(p) for p in seen] if normalize == "log" else [])
    if derivatives is None:
        derivs = [quadratic_derivatives(qm, p, omega) for p in wanted]
    else:
        derivs = [derivatives(p) for p in wanted]
    refs = [reference_value(model.spec, p) for p in seen]
    scales = [log_scale(model.spec, p) for p in seen]
    entries = []
    for mode, j in zip(chosen, idx, strict=True):
        s = complex(sol.s[j])
        ds_every = eigenvalue_derivatives(sol, j, derivs, omega)
        ds_all = ds_every[:len(seen)]
        logs = ds_every[len(seen):] if normalize == "log" else [None] * len(seen)
        wd, mag = s.imag, abs(s)
        zeta = -s.real / mag
        for p, (ref, ref_text), ds, dlog, scale in zip(seen, refs, ds_all, logs, scales,
                                                        strict=True):
            dwd = float(ds.imag)
            dmag = float((np.conj(s) * ds).real) / mag
            dzeta = -(float(ds.real) + zeta * dmag) / mag
            entries.append(Sensitivity(
                mode_index=mode.index, label=mode.label, parameter=p.label, name=p.name,
                span_start=p.span_start, span_end=p.span_end, unit=p.unit, omega_rad_s=wd,
                d_omega2_dp=2.0 * wd * dwd, d_omega_dp=dwd, d_freq_hz_dp=rad_s_to_hz(dwd),
                reference_value=ref, reference=ref_text, normalized=ref / wd * dwd,
                ds_dp=complex(ds), d_damping_ratio_dp=dzeta,
                elasticity=None if dlog is None else scale * float(dlog.imag) / wd + 0.0,
            ))
    return SensitivityResult(
        name=result.name, rpm=result.rpm, omega_rad_s=result.omega_rad_s,
        elements=result.elements, n_dof=result.n_dof, method="complex", modes=chosen,
        parameters=tuple(p.label for p in seen), entries=tuple(entries), normalize=normalize,
    )
