"""Mode tracking along a scalar parameter (rotor speed, a design path) by the modal assurance
criterion, with an optimal assignment and local refinement where the pairing is ambiguous.

Glossary:
    p        the path parameter (rotor speed in rev/min for a fan plot)
    X_a      (n, k_a) mode shapes on the free DOFs at p_a, columns are modes
    MAC_ij   |x_i^T M y_j|^2 / ((x_i^T M x_i)(y_j^T M y_j)), 0..1; 1 means the same shape
             (with conjugates, x^H, for complex shapes)

Between two neighbouring points the tracked modes at p_a are paired with the modes at p_b by the
assignment that maximises the sum of MAC values (Hungarian method, `max_score_assignment`), not
by a greedy pick: two modes whose shapes are both close to one mode of the other point are then
never sent to the same partner. A pairing is *clear* when every tracked mode has a MAC of at least
``mac_clear`` with its partner; otherwise the step is bisected (a new point is solved half-way)
and each half is paired on its own, down to ``max_depth`` halvings. With small enough steps the
shape of a physical mode changes little from one point to the next, so a curve follows one
physical mode:

* through a *crossing* of two uncoupled modes (say a flap and a lag mode), where the shapes are
  orthogonal and the MAC pairs each with itself although the frequency order changes;
* through a *veering* of two coupled modes, where the shapes rotate into each other continuously
  and the curve keeps its frequency order while its character changes.

The mass matrix is the weight because mode shapes are (nearly) M-orthogonal, so that the MAC of
two different modes is (nearly) 0; the stiffness of the finite-volume model is not symmetric, so
the orthogonality is not exact, which the threshold absorbs.

Pure numpy/scipy; the states being tracked are opaque (any object), the caller supplies how to
solve at a parameter value and how to get the shapes from a state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Generic, TypeVar

import numpy as np
import scipy.sparse as sp

from bladecli.solvers.assignment import max_score_assignment

S = TypeVar("S")

MAC_CLEAR = 0.9
"""Default threshold: a pairing with every MAC at least this is accepted without refinement."""

MAX_DEPTH = 6
"""Default number of halvings of a step where the pairing is ambiguous (steps down to 1/64)."""


class Budget:
    """How many refinement points (bisections) a path may still insert, over all its steps.

    ``MAX_DEPTH`` alone allows 2^MAX_DEPTH - 1 points per step: on a blade whose modes never
    separate (nearly degenerate, or an absurd input) every step would take them all, and a
    three-speed fan plot hundreds of solves.

    Args:
        points: the number of points allowed.
    """

    def __init__(self, points: int) -> None:
        self.left = points

    def take(self) -> bool:
        """Use one point; False (and nothing used) when none is left."""
        if self.left <= 0:
            return False
        self.left -= 1
        return True


def mac_matrix(A: np.ndarray, B: np.ndarray, M: sp.spmatrix | np.ndarray | None = None
               ) -> np.ndarray:
    """Modal assurance criterion between two sets of shapes.

    Args:
        A: (n, k_a) shapes, columns are modes.
        B: (n, k_b) shapes.
        M: (n, n) weight (mass matrix), symmetric positive semi-definite; identity if None.

    Complex shapes (the complex modes of `bladecli.solvers.complex_modes`) use the Hermitian
    form |x_i^H M y_j|^2 / ((x_i^H M x_i)(y_j^H M y_j)), which does not depend on the phase of
    either shape.

    Returns:
        (k_a, k_b) MAC values in [0, 1].
    """
    MB = B if M is None else M @ B
    MA = A if M is None else M @ A
    if np.iscomplexobj(A) or np.iscomplexobj(B):
        C2 = np.abs(np.conj(A).T @ MB) ** 2
        na = np.real(np.einsum("ij,ij->j", np.conj(A), MA))
        nb = np.real(np.einsum("ij,ij->j", np.conj(B), MB))
    else:
        C2 = (A.T @ MB) ** 2
        na = np.einsum("ij,ij->j", A, MA)
        nb = np.einsum("ij,ij->j", B, MB)
    den = np.outer(na, nb)
    with np.errstate(invalid="ignore", divide="ignore"):
        mac = np.where(den > 0.0, C2 / np.where(den > 0.0, den, 1.0), 0.0)
    return np.clip(mac, 0.0, 1.0)


def assign(mac: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Optimal one-to-one pairing of rows (tracked modes) with columns (candidate modes).

    Args:
        mac: (k_a, k_b) MAC matrix with k_a <= k_b.

    Returns:
        partner: (k_a,) column paired with every row.
        value: (k_a,) MAC of every pair.

    Raises:
        ValueError: fewer candidates than tracked modes.
    """
    if mac.shape[0] > mac.shape[1]:
        raise ValueError(
            f"cannot pair {mac.shape[0]} tracked modes with only {mac.shape[1]} candidates"
        )
    partner = max_score_assignment(mac)
    return partner, mac[np.arange(mac.shape[0]), partner]


@dataclass(frozen=True)
class TrackPoint(Generic[S]):
    """One solved point of a tracked path.

    Attributes:
        p: parameter value (e.g. rotor speed, rev/min).
        state: what the caller's solver returned at p.
        indices: (k,) index, among the modes of ``state``, of every tracked mode.
        mac: (k,) MAC of every tracked mode with its partner at the previous point of the path
            (1 at the starting point).
        inserted: True for a point added by refinement (not one of the requested points).
        clear: False when the pairing with the previous point stayed below the threshold at
            the deepest refinement (the assignment's best guess was kept).
    """

    p: float
    state: S
    indices: np.ndarray
    mac: np.ndarray
    inserted: bool
    clear: bool


def track(
    solve_at: Callable[[float], S],
    shapes: Callable[[S], np.ndarray],
    M: sp.spmatrix | np.ndarray | None,
    start: TrackPoint[S],
    targets: Sequence[float],
    *,
    mac_clear: float = MAC_CLEAR,
    max_depth: int = MAX_DEPTH,
    budget: Budget | None = None,
) -> list[TrackPoint[S]]:
    """Follow the tracked modes of ``start`` through the parameter values ``targets``.

    Args:
        solve_at: solver, parameter value -> state (called once per new point).
        shapes: state -> (n, k_state) mode shapes on the same DOFs as M.
        M: (n, n) MAC weight, the mass matrix.
        start: the starting point (its ``indices`` say which modes are tracked).
        targets: parameter values to visit in order, moving away from ``start.p`` (monotonic).
        mac_clear: threshold of a clear pairing (0..1).
        max_depth: largest number of bisections of one step.
        budget: refinement points allowed over the whole path (shared with other paths that
            get the same object); None for no limit but ``max_depth``.

    Returns:
        The points visited after ``start``, in path order, refinement points included
        (``inserted=True``).
    """
    out: list[TrackPoint[S]] = []
    here = start
    budget = Budget(1 << 62) if budget is None else budget
    for p in targets:
        out.extend(_advance(solve_at, shapes, M, here, float(p), None, 0, mac_clear, max_depth,
                            budget))
        here = out[-1]
    return out


def _advance(
    solve_at: Callable[[float], S],
    shapes: Callable[[S], np.ndarray],
    M: sp.spmatrix | np.ndarray | None,
    a: TrackPoint[S],
    p_b: float,
    state_b: S | None,
    depth: int,
    mac_clear: float,
    max_depth: int,
    budget: Budget,
) -> list[TrackPoint[S]]:
    """Pair a with a new point at p_b, bisecting the step while the pairing is ambiguous."""
    if state_b is None:
        state_b = solve_at(p_b)
    Xa = shapes(a.state)[:, a.indices]
    partner, value = assign(mac_matrix(Xa, shapes(state_b), M))
    inserted = depth > 0
    if value.min() >= mac_clear or depth >= max_depth or not budget.take():
        clear = bool(value.min() >= mac_clear)
        return [TrackPoint(p_b, state_b, partner, value, inserted, clear)]
    mid = 0.5 * (a.p + p_b)
    first = _advance(solve_at, shapes, M, a, mid, None, depth + 1, mac_clear, max_depth,
                     budget)
    # the end point keeps the state already solved; only its pairing is redone
    second = _advance(solve_at, shapes, M, first[-1], p_b, state_b, depth + 1, mac_clear,
                      max_depth, budget)
    last = second[-1]
    second[-1] = TrackPoint(last.p, last.state, last.indices, last.mac, inserted, last.clear)
    return first + second
