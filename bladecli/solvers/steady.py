"""The steady deflected state of a rotating blade: Newton on the geometrically exact model.

Solves ``r(q, Omega^2) = 0`` (`bladecli.model.nonlinear`) on the free DOFs by Newton's method
with the exact (complex-step) tangent. The undeformed blade is the exact solution at rest, so
the load parameter is Omega^2 itself: a full Newton solve from the nearest known state is tried
first; when it fails (too many iterations, a growing residual, or a rotation increment beyond
`MAX_ROTATION_STEP`) the speed step is halved (continuation in Omega^2), at most
`MAX_HALVINGS` times in a row, and with at most `MAX_TOTAL_ITERATIONS` Newton iterations over
all the speed steps of one state. A failure ends in a `SolverError` that states the residual
and the speed reached. At rest the state is the undeformed blade, whatever the start.

Convergence: the residual ``|r_free|`` (2-norm) below `RTOL` times the centrifugal load on the
blade ``|F_cf|``, or a step that changes the state by less than `STEP_RTOL` of itself. The
second criterion is the one that ends the iteration on a very stiff blade, whose internal forces
are EA times the round-off of the strain: measured 2e-7 |F_cf| with EA = 1e13 N on the Wright
blade at lambda = 12, and 2e-3 to 1.6e-2 on pyBModes' reference-turbine decks, whose axial
stiffness is 1e6 EI (~1e17 N); no residual test can tell convergence there, the state's
change can. At least one step is taken whenever the load is not already balanced to `RTOL`.
The state's relative residual is ``|r_free| / |F_cf|``; its report (`steady_result`) gives the
balance in physical units: the force and moment residuals (N, N m), the largest load the
centrifugal forces put through the blade (`largest_load`) and the last step (m, rad).

Predictor: the tangent of the unloaded (or less loaded) state does not know the tension the new
load will put in the blade, and a plain Newton step overshoots (a factor ~4 on the flap angle
of a soft hinged blade, and beyond any rotation on a soft coned hingeless blade). The first
step of every speed step therefore uses the tangent with the section loads that balance the new
centrifugal load in the current geometry (statically determinate from the free tip,
`NonlinearBlade.equilibrium_loads`), i.e. the pre-stressed linear model; later steps are plain
Newton with the exact tangent, except that the factorised tangent is kept (chord iterations)
for as long as each step is at most `CHORD_RATE` of the one before and the residual does not
grow (a chord iteration costs one residual and one banded back-substitution, a tangent about
four residuals and a factorisation). The step, not the residual, measures the contraction: on
a blade whose EA is orders above its bending stiffness the residual is dominated by its axial
part, which the chord steps cut while the state barely converges (measured on
decks/coned-hingeless.yaml at 200 elements: the residual fell from 31 to 2.4 N over two chord
steps whose length fell only from 7.6e-4 to 2.6e-4 of the state, and the Newton step after
them was 1.9e-3). A step that would turn any node by more than `MAX_ROTATION_STEP` halves the
speed step.

A fan plot (`SteadyTracker`) starts each speed from the states already solved, extrapolated in
Omega^2, and chord iterations on their tangents extrapolated with the same weights: the
tangent's error is then of the order of the cube of the speed step, and one or two chord steps
reach 1e-8 where the neighbour's own tangent took three to six.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from bladecli.errors import SolverError
from bladecli.limits import speed_problem
from bladecli.model.assembly import NDOF, BladeModel
from bladecli.model.derivatives import (
    MatrixDerivatives,
    Parameter,
    body_derivative_arrays,
    evaluation_stiffness_derivatives,
)
from bladecli.model.nonlinear import NonlinearBlade, linearize
from bladecli.results import SteadyResult
from bladecli.solvers.eigen import _LU
from bladecli.solvers.linear_steady import largest_load, linear_steady_result  # noqa: F401
from bladecli.units import rad_s_to_rpm

RTOL = 1e-11
"""Relative residual accepted at once."""
STEP_RTOL = 1e-10
"""A Newton (or chord) step below this fraction of the state ends the iteration."""
FANPLOT_TOL: float | None = None
"""Steady-state tolerance of a fan plot: the default ones (`RTOL`, `STEP_RTOL`, `REUSE_RTOL`).
It was 1e-8 on the assumption that the state to 1e-8 moves the frequencies by ~1e-8; on a blade
stiff in extension (IEA-10 MW, EA = 1.2e17 N) a state change of 1e-8 of itself is an axial
strain error EA times larger than the tension's share, and 1F moved by 2.2e-5 (the fan plot
0.4094391 Hz at 5 rpm against `blade modes` 0.4094479; issue 22)."""
REUSE_RTOL = 1e-9
"""An exact tangent taken at a state within this fraction of the solution, and whose section
loads are within this fraction of the solution's, is the tangent of the solution (for the
modes): its error is of the order of the difference, 1e-9 relative (`_loads_change`)."""
STEP_ATOL = 1e-3
"""Reference size of a nearly zero state for `STEP_RTOL`: this times the blade length, or rad."""
MAX_ITERATIONS = 30
"""Newton iterations per speed step."""
MAX_HALVINGS = 12
"""Halvings of the Omega^2 step before giving up."""
MAX_TRIALS = 60
"""Newton solves (speed steps tried, converged or not) of one steady state before giving up.
The shipped decks and the pyBModes reference blades need one; without this bound a blade
whose steps keep failing and succeeding (a mass of 1e8 kg/m) crawls up in Omega^2 for hours."""
MAX_TOTAL_ITERATIONS = 200
"""Newton iterations of one steady state, over all its speed steps (converged or not), before
giving up. The shipped decks and the pyBModes reference blades take 5 to 9 in one speed step
(measured, 24 and 20 elements, every steady state of the unit and verification tests); a
blade whose Newton steps keep failing crawls within `MAX_TRIALS` and `MAX_HALVINGS`, and a fan
plot solves several such states (measured on decks/coned-hingeless.yaml, `--rpm 0:100:50`: with
GAz = 5e14 N at the root, shear-rigid, a speed step of a few per cent leaves Newton's basin and
each state took ~45 speed steps and ~400 iterations, 7 to 13 s in all; with EA = 9.2e18 N at
the tip, 66 Newton solves of 30 iterations, 13 s; minutes at 200 elements). 200 iterations is
20 times the largest need measured."""
CHORD_RATE = 0.3
"""The factorised tangent is kept (chord iterations, one residual each) while every step is
this fraction or less of the one before; a longer step is replaced by a Newton step from a
fresh exact tangent. A tangent and its banded factorisation cost about four residuals
(measured, 200 elements), so a chord step that shortens threefold is cheaper than a Newton
step."""
CHORD_SPEED = 0.1
"""A neighbouring state's tangent (or the extrapolation of several) starts chord iterations only
if Omega^2 changes by less than this fraction (measured on decks/coned-hingeless.yaml: at
larger steps, near rest in a fan plot, the chord iterations took up to 11 steps, and on the
extrapolated tangents a first chord step was 0.4 of the state, at 40 RPM, where the
extrapolated state itself was within 4e-3)."""
MAX_ROTATION_STEP = 0.5
"""Largest rotation increment of one Newton step, rad; a larger one is taken as divergence."""


@dataclass(frozen=True)
class SteadyState:
    """A converged static equilibrium of the rotating blade.

    Attributes:
        omega_rad_s: rotor speed, rad/s.
        q: (n_dof,) state (`bladecli.model.nonlinear` for the meaning of its entries).
        iterations: Newton iterations spent, all continuation steps together.
        residual: relative residual |r_free| / |F_cf| at convergence.
        steps: number of speed steps of the continuation (1 when the first solve converged).
        jacobian: dr/dq at the solution (reused by the linearisation).
        last_step: (n_dof,) the last Newton (or chord) step taken, None when the start was
            already balanced.
        by_step: True when the iteration ended on the step criterion (`STEP_RTOL`) with a
            residual above `RTOL`, False when the residual itself met `RTOL`.
    """

    omega_rad_s: float
    q: np.ndarray
    iterations: int
    residual: float
    steps: int
    jacobian: object
    last_step: np.ndarray | None = None
    by_step: bool = False


class _NoConvergenceError(Exception):
    def __init__(self, residual: float, iterations: int, why: str) -> None:
        super().__init__(residual)
        self.residual = residual
        self.iterations = iterations
        self.why = why


def _load_scale(blade: NonlinearBlade, q: np.ndarray, omega2: float,
                load_factor: float = 1.0) -> float:
    if blade.external:
        # the applied loads: centrifugal and external (`_applied`)
        return float(np.linalg.norm(_applied(blade, q, omega2, load_factor).reshape(-1)[
            blade.free])) or 1.0
    x, _, R = blade.configuration(q[None])
    cf = blade.centrifugal_loads(x, R)[0].reshape(-1)
    return float(np.linalg.norm(omega2 * cf[blade.free])) or 1.0


def _applied(blade: NonlinearBlade, q: np.ndarray, omega2: float, load_factor: float = 1.0
             ) -> np.ndarray:
    """(n_nodes, 6) the centrifugal and external loads on the nodes at a state, hub frame."""
    x, _, R = blade.configuration(q[None])
    out = omega2 * blade.centrifugal_loads(x, R)[0]
    for ext in blade.external:
        out = out + load_factor * ext.loads(x, R, omega2)[0]
    return out


def _change(step: np.ndarray, q: np.ndarray, rot: np.ndarray, length: float) -> float:
    """Size of a change of the state relative to the state: the largest of the displacements'
    over the largest displacement (at least `STEP_ATOL` times the blade length) and the
    rotations' over the largest rotation (at least `STEP_ATOL` rad)."""
    u, du = np.abs(q[~rot]), np.abs(step[~rot])
    t, dt = np.abs(q[rot]), np.abs(step[rot])
    return max(du.max(initial=0.0) / max(u.max(initial=0.0), STEP_ATOL * length),
               dt.max(initial=0.0) / max(t.max(initial=0.0), STEP_ATOL))


def _loads_change(blade: NonlinearBlade, q: np.ndarray, other: np.ndarray) -> float:
    """Change of the section loads D [eps; kappa] between two states, relative to the
    solution's: the largest of the forces' change over the largest force and the moments'
    over the largest moment.

    The tangent depends on the state through the geometry and through these loads (its
    geometric stiffness). A state change that is small for the geometry is not small for the
    loads on a blade stiff in extension or shear: on the IEA-10 MW blade (EA = 1.2e17 N) the
    last Newton step of 7e-13 m, 1e-14 of the state, changes the tension by EA times its
    strain, 1e5 N of the 1.2e6 N at the root, and the tangent of the iterate before it put 1F
    0.43% too high (issue 22)."""
    a, b = blade.section_loads(q), blade.section_loads(other)
    d = np.abs(a - b)
    a = np.abs(a)
    return max(d[..., :3].max(initial=0.0) / max(a[..., :3].max(initial=0.0), np.finfo(float).tiny),
               d[..., 3:].max(initial=0.0) / max(a[..., 3:].max(initial=0.0), np.finfo(float).tiny))


def _factorise(blade: NonlinearBlade, J: sp.csr_matrix) -> _LU | spla.SuperLU | None:
    """LU of the free part of a tangent (`NonlinearBlade.jacobian`), None when singular.

    A tangent on the blade's own layout is factorised banded (`bladecli.solvers.eigen._LU`:
    the DOFs run node by node, kl = ku = 17, no ordering and no fill beyond the band, 4x
    faster than SuperLU at 200 elements); any other sparse matrix by SuperLU.
    """
    lay = blade.tangent_layout
    if lay.holds(J):
        if not np.all(np.isfinite(J.data)):
            return None
        try:
            return _LU(lay.pattern, J.data[lay.free])
        except SolverError:
            return None
    free = blade.free
    try:
        return spla.splu(J[free][:, free].tocsc())
    except RuntimeError:
        return None


def _newton(blade: NonlinearBlade, q: np.ndarray, omega2: float,
            tangent: sp.csr_matrix | None = None, tol: float | None = None,
            load_factor: float = 1.0
            ) -> tuple[np.ndarray, int, float, object, np.ndarray | None, bool]:
    """Newton (and chord) iterations at one speed (and factor on the external loads): the
    state, the iterations, the relative residual, the tangent, the last step taken (None if
    none) and whether the step criterion ended the iteration with the residual above the
    tolerance."""
    rtol, step_rtol, reuse_rtol = (RTOL, STEP_RTOL, REUSE_RTOL) if tol is None else (tol,) * 3
    free = blade.free
    q = q.copy()
    lf = load_factor
    scale = _load_scale(blade, q, omega2, lf)
    rot = np.zeros(q.size, dtype=bool)
    rot.reshape(-1, NDOF)[:, 3:] = True
    length = blade.spec.length
    lu = None
    previous = previous_size = np.inf
    settled = False
    fresh, fresh_q = None, q
    last_step = None

    def factorised(J: sp.csr_matrix,
                   why: str = "the tangent is singular (the blade buckles or has a mechanism)"
                   ) -> object:
        lu = _factorise(blade, J)
        if lu is None:
            raise _NoConvergenceError(res / scale, it, why)
        return lu

    def exact_tangent() -> object:
        nonlocal fresh, fresh_q
        fresh, fresh_q = blade.jacobian(q, omega2, load_factor=lf), q.copy()
        return factorised(fresh)

    for it in range(MAX_ITERATIONS + 1):
        r = blade.residual(q, omega2, load_factor=lf)
        res = float(np.linalg.norm(r[free]))
        if not np.isfinite(res):
            raise _NoConvergenceError(res / scale, it, "the residual is not finite")
        if res <= rtol * scale or settled:
            # an exact tangent taken within `REUSE_RTOL` of the solution, in the state and in
            # the section loads, is its tangent to that accuracy
            near = (fresh is not None and _change(q - fresh_q, q, rot, length) <= reuse_rtol
                    and _loads_change(blade, q, fresh_q) <= reuse_rtol)
            J = fresh if near else blade.jacobian(q, omega2, load_factor=lf)
            return q, it, res / scale, J, last_step, res > rtol * scale
        if it == MAX_ITERATIONS:
            break
        newton = False
        if it == 0 and tangent is not None:
            # a neighbouring state's tangent: chord iterations from an extrapolated guess
            lu = factorised(tangent, "the tangent is singular")
        elif it == 0:
            # predictor: the tangent with the section loads that balance the new load in the
            # current geometry (their geometric stiffness: the tension stiffening the unloaded
            # blade does not have yet)
            preload = blade.equilibrium_loads(q, omega2, lf) - blade.section_loads(q)
            lu = factorised(blade.jacobian(q, omega2, preload, load_factor=lf))
        elif res > previous:
            # the residual grew: a fresh tangent before any chord step
            lu, newton = exact_tangent(), True
        step = np.zeros_like(q)
        step[free] = lu.solve(-r[free])
        size = _change(step, q + step, rot, length)
        if it > 0 and not newton and not size <= CHORD_RATE * previous_size:
            # the chord iterations converge too slowly (or not): a Newton step instead
            lu = exact_tangent()
            step[free] = lu.solve(-r[free])
            size = _change(step, q + step, rot, length)
        if not np.all(np.isfinite(step)):
            raise _NoConvergenceError(res / scale, it, "the Newton step is not finite")
        if np.max(np.abs(step[rot]), initial=0.0) > MAX_ROTATION_STEP:
            raise _NoConvergenceError(res / scale, it, f"a Newton step would turn a section by "
                                      f"more than {MAX_ROTATION_STEP:g} rad")
        previous, previous_size = res, size
        q += step
        last_step = step
        settled = size <= step_rtol
    raise _NoConvergenceError(res / scale, MAX_ITERATIONS,
                              f"{MAX_ITERATIONS} Newton iterations did not converge")


# Newton treats a residual or step that overflows as no convergence (and halves the speed
# step): numpy's overflow warnings on the way would only clutter that one-paragraph error
@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def solve_steady(blade: NonlinearBlade, omega_rad_s: float,
                 start: SteadyState | None = None, guess: np.ndarray | None = None,
                 tol: float | None = None, tangent: sp.csr_matrix | None = None
                 ) -> SteadyState:
    """The steady deflected state at a rotor speed.

    Args:
        blade: the geometrically exact blade.
        omega_rad_s: rotor speed, rad/s (>= 0).
        start: a converged state at another speed to continue from (default: the undeformed
            blade at rest).
        guess: (n_dof,) a first guess: extrapolated from neighbouring states (with ``start``,
            whose tangent then starts chord iterations), or the state of a nearby design on the
            same mesh (a tailoring path); Newton falls back to the plain continuation from
            ``start`` (or rest) if it fails from the guess.
        tol: relative residual, state change and tangent reuse accepted, in place of `RTOL`,
            `STEP_RTOL` and `REUSE_RTOL` (a fan plot, whose eigenpairs are not polished, uses
            `FANPLOT_TOL`).
        tangent: with ``guess``, a prediction of the tangent at this speed (extrapolated from
            neighbouring states' tangents, `SteadyTracker`) for the chord iterations, in place
            of the start's; like the start's, used only within `CHORD_SPEED` of the start.

    Returns:
        The converged state.

    Raises:
        SolverError: Newton did not converge even with `MAX_HALVINGS` halvings of the speed
            step, or the speed was not reached within `MAX_TRIALS` speed steps or
            `MAX_TOTAL_ITERATIONS` Newton iterations; the message gives the speed reached (and
            the residual).
    """
    if (problem := speed_problem(float(omega_rad_s))) is not None:
        raise SolverError(problem)
    target = float(omega_rad_s) ** 2
    if target == 0.0:
        # the undeformed blade is the exact solution at rest: no continuation down to it
        start = guess = tangent = None
    q = np.zeros(blade.n_dof) if start is None else start.q.copy()
    w2 = 0.0 if start is None else float(start.omega_rad_s) ** 2
    if target == w2 and start is not None and guess is None:
        return start
    iterations = 0
    if guess is not None:
        # the neighbour's tangent lacks the change of the tension's stiffening: with a large
        # relative change of Omega^2 the chord iterations on it crawl, so take a new tangent
        stale = (start is not None and start.jacobian is not None
                 and abs(target - w2) <= CHORD_SPEED * max(target, w2))
        if not stale:
            tangent = None
        elif tangent is None:
            tangent = start.jacobian  # type: ignore[union-attr,assignment]
        try:
            q_new, it, res, J, last, by_step = _newton(blade, guess, target, tangent, tol)
            return SteadyState(float(omega_rad_s), q_new, it, res, 1, J, last, by_step)
        except _NoConvergenceError as exc:
            iterations = exc.iterations
    at, target = _path(blade, start is None, target)
    steps = 0
    step = target - w2
    halvings = 0
    trials = 0
    while True:
        trial = target if abs(target - w2) <= abs(step) else w2 + step
        trials += 1
        if trials > MAX_TRIALS or iterations >= MAX_TOTAL_ITERATIONS:
            spent = (f"in {MAX_TRIALS} speed steps (the limit)" if trials > MAX_TRIALS else
                     f"within {iterations} Newton iterations over {trials - 1} speed steps "
                     f"(the limit is {MAX_TOTAL_ITERATIONS} iterations)")
            raise SolverError(
                f"the steady state of {blade.spec.name!r} did not reach {_level(at, target)} "
                f"{spent}; the last converged state is at {_level(at, w2)}. Newton's steps "
                "keep failing (too many iterations, or too large a rotation), typically because "
                "the deck's values are many orders of magnitude apart (a shear or axial "
                "stiffness far above the bending ones, a huge mass): check them, or use "
                "physics.steady_state: linear"
            )
        try:
            trial_w2, factor = at(trial)
            q_new, it, res, J, last, by_step = _newton(blade, q, trial_w2, tol=tol,
                                                       load_factor=factor)
        except _NoConvergenceError as exc:
            iterations += exc.iterations
            halvings += 1
            if halvings > MAX_HALVINGS:
                raise SolverError(
                    f"the steady state of {blade.spec.name!r} did not converge at "
                    f"{_level(at, trial)}, even with the speed step "
                    f"halved {MAX_HALVINGS} times: {exc.why} (relative residual "
                    f"{exc.residual:.3g} at Newton iteration {exc.iterations}); the last "
                    f"converged state is at {_level(at, w2)} of the "
                    f"{_level(at, target)} asked for. The blade may buckle "
                    "or deflect more than the model follows: check the precone, prebend, sweep "
                    f"{'and the loads (loads:), ' if blade.external else ''}"
                    "and the section stiffnesses (flap EIy, torsion GJ)"
                ) from None
            step *= 0.5
            continue
        iterations += it
        steps += 1
        q, w2 = q_new, trial
        halvings = 0
        if w2 == target:
            return SteadyState(float(omega_rad_s), q, iterations, res, steps, J, last, by_step)
        step *= 2.0


def _path(blade: NonlinearBlade, unloaded: bool, target: float
          ) -> tuple[Callable[[float], tuple[float, float]], float]:
    """The continuation's parameter (its level) and the level to reach: a map from a level to
    (Omega^2, factor on the external loads), and the target level.

    From a solved state (whose external loads are whole) or without external loads the level
    is Omega^2, the loads whole. From the unloaded blade at rest (no start) the external loads
    grow in proportion to Omega^2 up to the target speed; at rest the level is the load factor
    itself, 0 to 1.
    """
    if not (blade.external and unloaded):
        return (lambda level: (level, 1.0)), target
    if target == 0.0:
        return (lambda level: (0.0, level)), 1.0
    return (lambda level: (level, level / target)), target


def _level(at: Callable[[float], tuple[float, float]], level: float) -> str:
    """A level of the continuation (`_path`) in words: the speed, and the load factor when the
    external loads are not whole."""
    w2, factor = at(level)
    text = f"{_rpm(w2):.6g} rpm"
    return text if factor == 1.0 else f"{text} with {factor:.3g} of the loads"


def _rpm(omega2: float) -> float:
    """The speed of Omega^2 (rad^2/s^2), rev/min."""
    return rad_s_to_rpm(float(np.sqrt(omega2)))


def undeformed(blade: NonlinearBlade, omega_rad_s: float) -> SteadyState:
    """The undeformed blade as a 'state' (for reporting a linear analysis; not solved)."""
    q = np.zeros(blade.n_dof)
    w2 = float(omega_rad_s) ** 2
    r = blade.residual(q, w2)
    axial = _axial_part(blade, r)
    res = float(np.linalg.norm((r - axial)[blade.free])) / _load_scale(blade, q, w2)
    return SteadyState(float(omega_rad_s), q, 0, res, 0, None)


def _axial_part(blade: NonlinearBlade, r: np.ndarray) -> np.ndarray:
    """The part of the out-of-balance loads along the node tangents (the tension's job)."""
    t = blade.node_frames[:, :, 0]
    R = r.reshape(-1, NDOF).copy()
    out = np.zeros_like(R)
    out[:, :3] = np.sum(R[:, :3] * t, axis=1)[:, None] * t
    out[0, :3] = 0.0
    return out.reshape(-1)


def modal_model(blade: NonlinearBlade, state: SteadyState) -> BladeModel:
    """The linear model about a steady state (`bladecli.model.nonlinear.linearize`).

    External loads with a ``frozen`` method (the steady aerodynamic loads,
    `bladecli.model.aero.AeroLoads`) enter it as the dead loads of the state: their stiffness
    is the aerodynamic Ka of the complex modes, not part of the (symmetric) structural K.
    """
    w2 = state.omega_rad_s**2
    if not any(hasattr(ext, "frozen") for ext in blade.external):
        return linearize(blade, state.q, w2, state.jacobian)  # type: ignore[arg-type]
    x, _, R = blade.configuration(state.q[None])
    external = tuple(ext.frozen(x[0].real, R[0].real, w2) if hasattr(ext, "frozen") else ext
                     for ext in blade.external)
    return linearize(dataclasses.replace(blade, external=external), state.q, w2)


def tip_rotation(blade: NonlinearBlade, state: SteadyState) -> np.ndarray:
    """Rotation vector of the tip node's frame from its reference frame, hub frame, rad."""
    _, theta, _ = blade.configuration(state.q[None])
    return theta[0, -1].real.copy()


def _balance(blade: NonlinearBlade, q: np.ndarray, omega2: float) -> tuple[float, float, float]:
    """The force (N) and moment (N m) residuals of a state on its free DOFs (2-norms) and the
    largest load the centrifugal and external forces put through the blade (`largest_load`),
    N."""
    r = blade.residual(q, omega2).reshape(-1, NDOF)
    rows = np.zeros(r.shape, dtype=bool)
    rows.reshape(-1)[blade.free] = True
    forces, moments = r[:, :3][rows[:, :3]], r[:, 3:][rows[:, 3:]]
    x, _, R = blade.configuration(q[None])
    if blade.external:
        load = largest_load(_applied(blade, q, omega2)[:, :3])
    else:
        load = largest_load(omega2 * blade.centrifugal_loads(x, R)[0, :, :3]) if omega2 else 0.0
    return float(np.linalg.norm(forces)), float(np.linalg.norm(moments)), load


def steady_result(blade: NonlinearBlade, state: SteadyState) -> SteadyResult:
    """The report of a solved steady state (`bladecli.results.SteadyResult`, hub frame)."""
    w2 = state.omega_rad_s**2
    x, theta, R = blade.configuration(state.q[None])
    u = blade.displacements(state.q[None])
    loads = blade.node_loads(x, theta, R, w2, u=u)[0, 0]
    force_n, moment_nm, load_n = _balance(blade, state.q, w2)
    step = None if state.last_step is None else state.last_step.reshape(-1, NDOF)
    return SteadyResult(
        kind="nonlinear", rpm=rad_s_to_rpm(state.omega_rad_s), omega_rad_s=state.omega_rad_s,
        span=blade.mesh.span, position=x[0], displacement=u[0], rotation=theta[0],
        root_force=loads[:3], root_moment=loads[3:], iterations=state.iterations,
        residual=state.residual if load_n > 0.0 else None, residual_n=force_n,
        residual_nm=moment_nm, largest_load_n=load_n,
        increment_m=None if step is None else float(np.max(np.abs(step[:, :3]))),
        increment_rad=None if step is None else float(np.max(np.abs(step[:, 3:]))),
        converged_by=("residual" if not state.by_step else "step") if step is not None
        else "start")


class SteadyTracker:
    """Steady states of one blade at many speeds, each continued from the nearest solved one
    (in Omega^2): a fan plot continues the steady state from speed to speed."""

    def __init__(self, blade: NonlinearBlade, tol: float | None = None) -> None:
        self.blade = blade
        self.tol = tol
        self.states: dict[float, SteadyState] = {}
        self._models: dict[float, BladeModel] = {}

    def state(self, omega_rad_s: float) -> SteadyState:
        """The converged state at a speed (solved on first use).

        The nearest solved speed (in Omega^2) is the start; with solved speeds behind it (away
        from the new one), the state is first extrapolated in Omega^2 through up to three of
        them (quadratically: the guess is then good to the third power of the step).
        """
        w = float(omega_rad_s)
        if w not in self.states:
            start = guess = tangent = None
            if self.states:
                order = sorted(self.states, key=lambda v: abs(v * v - w * w))
                start = self.states[order[0]]
                a2 = order[0] ** 2
                # solved speeds beyond the nearest one, away from the new one: extrapolate
                # (Lagrange in Omega^2 through up to three states, the nearest first)
                behind = [v for v in order[1:] if (v * v - a2) * (w * w - a2) < 0.0][:2]
                if behind:
                    nodes = [order[0], *behind]
                    x2 = np.array([v * v for v in nodes])
                    weights = [float(np.prod((w * w - np.delete(x2, i)) / (x2[i] - np.delete(
                        x2, i)))) for i in range(len(nodes))]
                    guess = sum(c * self.states[v].q for c, v in zip(weights, nodes,
                                                                     strict=True))
                    tangent = self._tangent(nodes, weights)
            self.states[w] = solve_steady(self.blade, w, start, guess, self.tol, tangent)
        return self.states[w]

    def _tangent(self, nodes: list[float], weights: list[float]) -> sp.csr_matrix | None:
        """The tangents of solved states extrapolated with the state's Lagrange weights: the
        chord iterations from the guess then contract by the extrapolation's error, the cube
        of the speed step, rather than by the step itself. None unless every state's tangent
        is on the blade's layout."""
        lay = self.blade.tangent_layout
        tangents = [self.states[v].jacobian for v in nodes]
        if not all(isinstance(J, sp.csr_matrix) and lay.holds(J) for J in tangents):
            return None
        data = sum(c * J.data for c, J in zip(weights, tangents, strict=True))  # type: ignore[union-attr]
        return sp.csr_matrix((data, lay.indices, lay.indptr), shape=tangents[0].shape)  # type: ignore[union-attr]

    def model(self, omega_rad_s: float) -> BladeModel:
        """The linear model about the steady state at a speed (built once per speed)."""
        w = float(omega_rad_s)
        if w not in self._models:
            self._models[w] = modal_model(self.blade, self.state(w))
        return self._models[w]


def _full_tangent(blade: NonlinearBlade, q: np.ndarray, omega2: float,
                  jacobian: sp.csr_matrix | None = None) -> sp.csr_matrix:
    """-R^T (dr/dq) T of `bladecli.model.nonlinear.linearize`, on all DOFs."""
    J = blade.jacobian(q, omega2) if jacobian is None else jacobian
    return -(blade.row_transform(q) @ J @ blade.local_transform(q)).tocsr()


DIRECTION_STEP = 3e-4
"""Size of the state change along dq/dp used to differentiate the tangent (the largest
rotation, rad, or displacement per blade length). Central differences at this step and half of
it, Richardson-extrapolated: measured on decks/coned-hingeless.yaml, the central difference
alone has a truncation error of 2e-6 (relative, on d omega/dp) at 3e-4 and a round-off error
of 2e-6 at 1e-5; the extrapolation removes the first to ~1e-9 and keeps the second below 1e-7."""


def steady_derivatives(blade: NonlinearBlade, state: SteadyState, param: Parameter
                       ) -> MatrixDerivatives:
    """dM/dp and dK/dp of the model about a steady state, with the change of the state.

    The model about the state is K(q(p), p), M(q(p), p), with q(p) the equilibrium
    r(q, p) = 0. So

        dq/dp = -(dr/dq)^-1 dr/dp,    dK/dp = dK/dp|_q + (dK/dq)[dq/dp]

    (the same for M). The residual is linear in the section stiffness D and in the bodies'
    mass, first moment and inertia (`bladecli.model.nonlinear.body_loads`), so dr/dp at fixed q
    is the residual of the blade whose D and bodies are their derivatives (eq. 39-44, on the
    deflected geometry; root springs do not depend on p), and dK/dp|_q is its complex-step
    tangent: both exact. The change of the tangent along the change of the state, (dK/dq)[v],
    is a Richardson-extrapolated central difference of the (exact) tangents at q +- eps v
    (`DIRECTION_STEP`).

    Args:
        blade: the geometrically exact blade.
        state: its steady state (with its Jacobian).
        param: the parameter.

    In hinge coordinates (a free root DOF, `bladecli.model.nonlinear.linearize`) the
    derivatives are transformed with the T of the state, ``T^T dA T``: T moves with the state
    too, but its change adds ``dT^T (K - lam M) T x + ...``, zero on an eigenpair, to every
    eigenvalue derivative, so a T held fixed gives the same derivatives (every matrix must hold
    it fixed alike: `bladecli.solvers.complex_sensitivity` does).

    Returns:
        The derivatives on the free DOFs, in the coordinates of `modal_model`; ``dK0`` holds
        dK/dp at the state's speed (``dK2`` is empty: the model is valid at that speed only).
    """
    w2 = state.omega_rad_s**2
    q = state.q
    free = blade.free
    blade_p = parameter_blade(blade, param)
    v = state_derivative(blade, state, blade_p)
    basis = blade.root_basis(q)
    if basis.identity:
        K_p = _full_tangent(blade_p, q, w2)[free][:, free]
    else:
        # dK/dp|_q: its material part (dD) annihilates the rigid hinge motions of the state
        # as K's does, so it is assembled on the relative coordinates (`linearize`)
        J_m, J_r = blade_p.jacobian(q, w2, None, True)
        K_p = (basis.material(blade_p.local_tangent(q, J_m))
               + basis.congruence(blade_p.local_tangent(q, J_r)))
    M_p = blade_p.mass_matrix(q)
    dK_q = along_state(lambda x: _full_tangent(blade, x, w2), blade, q, v)
    if dK_q is not None:
        K_p = K_p + basis.congruence(dK_q[free][:, free])
        M_p = M_p + along_state(blade.mass_matrix, blade, q, v)
    dK = sp.csr_matrix(K_p)
    dM = basis.congruence(M_p[free][:, free])
    return MatrixDerivatives(parameter=param, dM=dM, dK0=dK, dK2=sp.csr_matrix(dK.shape))


def parameter_blade(blade: NonlinearBlade, param: Parameter) -> NonlinearBlade:
    """The blade whose section stiffness and bodies are their derivatives with respect to a
    parameter (eq. 39-44 on the deflected geometry), root springs 0 and no external loads
    (they do not depend on a section property): its residual is dr/dp at
    fixed q, its tangent dK/dp|_q (`steady_derivatives`)."""
    spec, mesh = blade.spec, blade.mesh
    dD = evaluation_stiffness_derivatives(spec, mesh, param)
    db = body_derivative_arrays((spec, mesh), param, blade.axis.stretch)
    return dataclasses.replace(
        blade, spec=dataclasses.replace(spec, root_springs=(0.0,) * NDOF), D=dD, bodies=db,
        external=())


def state_derivative(blade: NonlinearBlade, state: SteadyState,
                     blade_p: NonlinearBlade) -> np.ndarray:
    """dq/dp = -(dr/dq)^-1 dr/dp of the steady state, (n_dof,) (zero on fixed DOFs).

    Args:
        blade: the blade. state: its steady state (with its Jacobian).
        blade_p: `parameter_blade` of the parameter.
    """
    w2 = state.omega_rad_s**2
    q, free = state.q, blade.free
    J = state.jacobian if state.jacobian is not None else blade.jacobian(q, w2)
    r_p = blade_p.residual(q, w2)
    v = np.zeros_like(q)
    v[free] = spla.splu(J[free][:, free].tocsc()).solve(-r_p[free])  # type: ignore[index]
    return v


def along_state(f: Callable[[np.ndarray], sp.csr_matrix], blade: NonlinearBlade,
                q: np.ndarray, v: np.ndarray) -> sp.csr_matrix | None:
    """(df/dq)[v] of a matrix-valued function of the state (`DIRECTION_STEP`), or None when
    v = 0: central differences at eps and eps/2, Richardson-extrapolated."""
    rot = np.zeros(q.size, dtype=bool)
    rot.reshape(-1, NDOF)[:, 3:] = True
    size = max(float(np.max(np.abs(v[rot]), initial=0.0)),
               float(np.max(np.abs(v[~rot]), initial=0.0)) / blade.spec.length)
    if size == 0.0:
        return None

    def central(eps: float) -> sp.csr_matrix:
        return (f(q + eps * v) - f(q - eps * v)) / (2.0 * eps)

    eps = DIRECTION_STEP / size
    return (4.0 * central(0.5 * eps) - central(eps)) / 3.0
