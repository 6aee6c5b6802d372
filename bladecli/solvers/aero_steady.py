"""Aeroelastic derivatives about the loaded steady state (issue 25 item 4; docs/theory.md A10-A12).

With aerodynamics the steady state q balances the steady aerodynamic loads f_a(q, p), whose air
(hover momentum inflow, blade-element-momentum induction) is re-solved at every state
(`bladecli.model.aero.AeroLoads`). The complex modes about it solve

    (s^2 M(q) + s (Omega G1(q) + C(q) + Ca(q, p)) + K(q, p) + Ka(q, p)) x = 0

with K the tangent of the blade whose aerodynamic loads are frozen (dead) at the state
(`bladecli.solvers.steady.modal_model`) and Ca, Ka the strips linearised about the state, their
air re-solved there (`bladecli.model.aero.AeroOperator.at`). A parameter p (a section property,
a damper, structural damping, or the aero section data chord, lift_slope, ac) moves every
matrix directly and through the state:

    dq/dp = -(dR/dq)^-1 dR/dp                                                          (A10)

R(q, p) = r(q, p, air(q, p)) is the residual with the air re-solved, so dR/dq = J + J_air: J the
steady solver's tangent with the air held (`AeroLoads.tangent`), J_air v = (df_a/dair)(dair/dq) v
the change of the air with the state (rank one in hover, the inflow ratio; node by node with
BEM; zero with a given inflow or without induction). dR/dp = r_p (the structural part,
`bladecli.solvers.steady.parameter_blade`) + df_a/dp at fixed q with the air re-solved (an aero
parameter). (A10) is solved by GMRES on (I + J^-1 J_air) v = -J^-1 dR/dp, J's LU the
preconditioner; J_air v is the Richardson central difference of the aerodynamic part of the
residual along v minus its held tangent (`richardson`, step `DIRECTION_STEP`). Then for every
matrix A(q, p) of the model

    dA/dp = dA/dp|_q + (dA/dq)[dq/dp] = d/dt A(q + t v, p + t)|_(t=0)                  (A11)

the central differences along that path (`AeroPath.along`), Richardson-extrapolated twice:
for K the exact tangents of the blade with its aerodynamic loads frozen at each state of the
path (its load terms change with the loads there; in hinge coordinates the material part by
A12, `AeroPath.tangent_change`), for Ca and Ka the strips at each state of the path with the
air re-solved (and the section data changed, an aero parameter). The step (`PATH_STEP`) puts
the largest rotation (rad) or displacement per blade length, and the largest relative change of
the section data, at 2e-2, then 1e-2 and 5e-3: with one extrapolation at 3e-4 the round-off of
the EA-sized tangent divided by the step was the limit (4e-5 of ds/dp of 1T on the hover
deck), at 1e-2 the truncation for the mass (4e-4); twice extrapolated at 2e-2 both are below
1e-6 (measured against finite differences of the whole pipeline,
tests/verification/test_aero_sensitivity.py; docs/theory.md lists the numbers).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from bladecli.errors import SolverError
from bladecli.model.aero import AeroLoads, AeroOperator, node_weights, steady_aero
from bladecli.model.assembly import BladeModel
from bladecli.model.derivatives import Parameter
from bladecli.model.hinges import RootBasis
from bladecli.model.inertia import BodyArrays
from bladecli.model.nonlinear import NonlinearBlade
from bladecli.solvers.steady import (
    DIRECTION_STEP,
    SteadyState,
    parameter_blade,
    richardson,
    state_size,
)

PATH_STEP = 2.0e-2
"""Step of the path derivatives (A11): the largest rotation (rad) or displacement per blade
length of the state, and the largest relative change of the section data (module doc)."""

PATH_LEVELS = 3
"""Central differences of the path derivatives (A11): at PATH_STEP, 1/2 and 1/4 of it."""

GMRES_RTOL = 1.0e-11
"""Relative residual the GMRES solve of (A10) aims at."""

GMRES_ACCEPT = 1.0e-8
"""Relative residual of (A10) accepted. Its operator is a central difference, linear only to
its own error: measured on the NREL 5MW blade with BEM, a Krylov residual of 5e-16 after 3
steps is a true residual of 9e-11 to 4e-9 (steps halved and quartered), which its own check
refuses; 1e-8 of dq/dp is below every other error of the derivatives."""

GMRES_MAXITER = 60
"""Krylov vectors of (A10) before giving up (measured: 2 in hover, where J_air has rank one;
3 with BEM on the NREL 5MW blade)."""


def aero_loads(blade: NonlinearBlade) -> AeroLoads | None:
    """The steady aerodynamic loads among the blade's external loads, or None."""
    return next((ext for ext in blade.external if isinstance(ext, AeroLoads)), None)


def air_moves(loads: AeroLoads) -> bool:
    """Whether the air is re-solved with the state: hover momentum inflow, wind BEM."""
    air = loads.aero
    return air.inflow_ratio is None if air.kind == "hover" else air.induction == "bem"


@dataclass(frozen=True)
class AeroPath:
    """The path t -> (q + t v, p + t) of a parameter's change (A11).

    Attributes:
        blade: the blade (with its `AeroLoads`). state: its steady state.
        param: the parameter.
        loads: the blade's steady aerodynamic loads.
        weights: (n_nodes,) change of the parameter's section column per unit p (`node_weights`),
            None for a parameter the strips do not depend on.
        v: (n_dof,) dq/dp (A10).
    """

    blade: NonlinearBlade
    state: SteadyState
    param: Parameter
    loads: AeroLoads
    weights: np.ndarray | None
    v: np.ndarray

    def data_size(self) -> float:
        """Largest relative change of the section data per unit p (0 for a structural one)."""
        return _data_size(self.loads, self.param, self.weights)

    def step(self) -> float | None:
        """The path's step (module doc), None when nothing moves."""
        size = max(state_size(self.blade, self.v), self.data_size())
        return None if size == 0.0 else PATH_STEP / size

    def along(self, f: Callable[[np.ndarray, AeroLoads], Any]) -> Any:
        """d/dt f(q + t v, loads with the data at p + t) at t = 0 (A11), None when nothing
        moves."""
        eps = self.step()
        if eps is None:
            return None
        q = self.state.q
        return richardson(lambda t: f(q + t * self.v, changed_loads(self.loads, self.param,
                                                                   self.weights, t)), eps,
                          PATH_LEVELS)

    def tangent_change(self) -> sp.csr_matrix | None:
        """dK/dp of the modal model's K beyond the structural dK/dp|_q (`steady_derivatives`
        adds that), free DOFs, model coordinates: the tangent of the blade with its
        aerodynamic loads frozen at each state of the path (`modal_model`), T held fixed.

        With hinge coordinates (T = I + N) the material part K_m annihilates the rigid motions
        T_h of every state, K_m(x) T_h(x) = 0 = T_h(x)^T K_m(x), so T^T dK_m T is
        differenced on the relative coordinates only and its hinge rows and columns follow
        from dK_m T_h = -K_m dT_h (A12): differencing them whole leaves the round-off of the
        annihilation, EA-sized, divided by the step, on the hinge modes (measured on the hover
        deck: 8e-4 of d s/d chord of 1L).
        """
        w2 = self.state.omega_rad_s ** 2
        blade, q = self.blade, self.state.q
        basis = blade.root_basis(q)

        def tangents(x: np.ndarray, loads: AeroLoads) -> np.ndarray:
            frozen = frozen_blade(blade, x, loads, w2)
            if basis.identity:
                return np.array([frozen.local_tangent(x, frozen.jacobian(x, w2))], dtype=object)
            J_m, J_r = frozen.jacobian(x, w2, None, True)
            return np.array([frozen.local_tangent(x, J_m), frozen.local_tangent(x, J_r),
                             blade.root_basis(x).N], dtype=object)

        out = self.along(tangents)
        if out is None:
            return None
        if basis.identity:
            return sp.csr_matrix(out[0])
        K_m = blade.local_tangent(q, blade.jacobian(q, w2, None, True)[0])
        return (_material_change(basis, K_m, out[0], out[2])
                + basis.congruence(out[1])).tocsr()

    def aero_change(self, model: BladeModel) -> tuple[sp.csr_matrix, sp.csr_matrix] | None:
        """(dCa/dp, dKa/dp) in the coordinates of ``model`` (A11): the strips at each state of
        the path, their air re-solved there."""
        w = self.state.omega_rad_s

        def matrices(x: np.ndarray, loads: AeroLoads) -> np.ndarray:
            op = _operator(self.blade, x, model, w, loads)
            Ca, Ka = op.at(w)[:2]
            return np.array([Ca, Ka], dtype=object)

        out = self.along(matrices)
        return None if out is None else (sp.csr_matrix(out[0]), sp.csr_matrix(out[1]))


def _material_change(basis: RootBasis, K_m: sp.csr_matrix, dK_m: sp.csr_matrix,
                     dN: sp.csr_matrix) -> sp.csr_matrix:
    """T^T dK_m T (A12): dK_m on the relative coordinates; rows and columns of the hinge
    coordinates h from dK_m T_h = -K_m dT_h and T_h^T dK_m = -dT_h^T K_m (T = I + N)."""
    n = basis.n
    hinge = np.zeros(n, dtype=bool)
    hinge[basis.root] = True
    rel = sp.diags((~hinge).astype(float))
    out = rel @ sp.csr_matrix(dK_m) @ rel
    T = sp.identity(n, format="csr") + basis.N
    cols = -(T.T @ K_m @ dN)  # T^T dK_m T_h, every row
    rows = -(dN.T @ K_m)  # T_h^T dK_m, every column
    on_h = sp.diags(hinge.astype(float))
    return (out + cols @ on_h + on_h @ rows @ rel).tocsr()


def _data_size(loads: AeroLoads, param: Parameter, weights: np.ndarray | None) -> float:
    if weights is None:
        return 0.0
    base = getattr(loads.template, param.name)
    scale = float(np.max(np.abs(base))) or float(np.max(loads.template.chord))
    return float(np.max(np.abs(weights), initial=0.0)) / scale


def changed_loads(loads: AeroLoads, param: Parameter, weights: np.ndarray | None, t: float
                  ) -> AeroLoads:
    """The loads with the parameter's section column changed by t w (as is for t = 0 or a
    structural parameter)."""
    if weights is None or t == 0.0:
        return loads
    base = getattr(loads.template, param.name)
    template = dataclasses.replace(loads.template, **{param.name: base + t * weights})
    return dataclasses.replace(loads, template=template)


def _operator(blade: NonlinearBlade, x: np.ndarray, model: BladeModel, omega: float,
              loads: AeroLoads) -> AeroOperator:
    """The aerodynamic operator about state x with the section data of ``loads``."""
    op = steady_aero(blade, x, model, omega)
    t = loads.template
    strips = dataclasses.replace(op.strips, chord=t.chord, ac=t.ac, lift_slope=t.lift_slope)
    return AeroOperator(op.spec, model, strips, op.mesh, op.dofs, op.root_map, op.steady_speed)


def frozen_blade(blade: NonlinearBlade, q: np.ndarray, loads: AeroLoads, omega2: float
                 ) -> NonlinearBlade:
    """The blade with ``loads`` (its aerodynamic loads) frozen as dead loads at state q and
    speed Omega^2, as `bladecli.solvers.steady.modal_model` builds the modal model."""
    x, _, R = blade.configuration(q[None])
    external = tuple(loads.frozen(x[0].real, R[0].real, omega2) if isinstance(ext, AeroLoads)
                     else ext for ext in blade.external)
    return dataclasses.replace(blade, external=external)


def air_blade(blade: NonlinearBlade, loads: AeroLoads) -> NonlinearBlade:
    """The blade with no stiffness, no bodies, no root springs and the aerodynamic loads as its
    only external loads: its residual is the aerodynamic part of the blade's, its tangent the
    held-air part of the blade's tangent."""
    nn = blade.mesh.n_nodes
    zero = BodyArrays(np.zeros(nn), np.zeros((nn, 3)), np.zeros((nn, 3, 3)))
    spec = dataclasses.replace(blade.spec, root_springs=(0.0,) * len(blade.spec.root_springs))
    return dataclasses.replace(blade, spec=spec, D=np.zeros_like(blade.D), bodies=zero,
                               external=(loads,))


def aero_path(blade: NonlinearBlade, state: SteadyState, param: Parameter) -> AeroPath:
    """The parameter's path about the state with its dq/dp (A10).

    Raises:
        SolverError: the GMRES solve of (A10) did not converge.
    """
    loads = aero_loads(blade)
    if loads is None:
        raise SolverError("the aeroelastic derivatives need the blade's steady aerodynamic "
                          "loads (an internal error)")
    weights = None
    if param.kind == "aero":
        weights = node_weights(blade.mesh.span, getattr(loads.template, param.name),
                               param.span_start, param.span_end, param.proportional)
    w2 = state.omega_rad_s ** 2
    q, free = state.q, blade.free
    r_p = parameter_blade(blade, param).residual(q, w2)
    size = _data_size(loads, param, weights)
    if size > 0.0:  # df_a/dp at fixed q, the air re-solved

        def air(t: float) -> np.ndarray:
            return air_blade(blade, changed_loads(loads, param, weights, t)).residual(q, w2)

        r_p = r_p + richardson(air, DIRECTION_STEP / size)
    J = state.jacobian if state.jacobian is not None else blade.jacobian(q, w2)
    lu = spla.splu(J[free][:, free].tocsc())  # type: ignore[index]
    rhs = lu.solve(-r_p[free])
    v = np.zeros_like(q)
    if not air_moves(loads) or not np.any(rhs):
        v[free] = rhs
        return AeroPath(blade, state, param, loads, weights, v)
    moving = air_blade(blade, loads)
    held = moving.jacobian(q, w2)

    def corrected(u_free: np.ndarray) -> np.ndarray:
        """(I + J^-1 J_air) u."""
        u = np.zeros_like(q)
        u[free] = u_free
        size_u = state_size(blade, u)
        if size_u == 0.0:
            return u_free.copy()
        d = richardson(lambda t: moving.residual(q + t * u, w2), DIRECTION_STEP / size_u)
        return u_free + lu.solve((d - held @ u)[free])

    n = free.size
    op = spla.LinearOperator((n, n), matvec=corrected, dtype=float)
    sol, _ = spla.gmres(op, rhs, rtol=GMRES_RTOL, atol=0.0, restart=GMRES_MAXITER, maxiter=1)
    # GMRES's own closing check of the true residual fails on the operator's noise (module
    # doc): the residual is checked here, against `GMRES_ACCEPT`
    residual = float(np.linalg.norm(corrected(sol) - rhs)) / float(np.linalg.norm(rhs))
    if not residual <= GMRES_ACCEPT:
        raise SolverError(
            f"the change of the steady state with {param.label!r} (A10, with the air "
            f"re-solved) did not converge: relative residual {residual:.1e} after "
            f"{GMRES_MAXITER} GMRES iterations")
    v[free] = sol
    return AeroPath(blade, state, param, loads, weights, v)
