"""Richardson extrapolation of the natural frequencies over two or three meshes.

The finite-volume element converges at second order: on a mesh of element length h (docs/
verification.md, docs/performance.md)

    omega^2(h) = omega^2 + c2 h^2 + c4 h^4 + ...

with c2, c4 depending on the mode. Solving the same blade on meshes of n_1 < n_2 (< n_3)
elements and fitting that polynomial in h^2 through the eigenvalues eliminates the leading
error terms: two meshes give an O(h^4) estimate of omega^2, three meshes O(h^6). On the Wright
et al. rotating cantilever at lambda = 12 (first three flap modes), two meshes of 7 and 14
elements give 5e-5 relative error against 1.5e-4 for 24 elements alone, and three meshes of 4,
5 and 6 elements 7e-6 (docs/performance.md).

Assumptions, which the caller must respect for the extrapolation to be meaningful:

* the meshes are similar: each is a uniform subdivision of the same intervals in the same
  proportions (a blade without table steps or point masses, or element counts that are
  multiples of the number of intervals), so that h is proportional to 1 / n;
* each mode is the same mode on every mesh: modes are matched by label (``2F`` with ``2F``),
  which needs a mode's kind and its order among its kind to be the same on every mesh; a
  mesh too coarse to resolve a mode breaks that and is reported.

The mode shapes, energies and labels are those of the finest mesh; only the eigenvalues are
extrapolated. ``estimate_hz`` (|extrapolated - finest|) estimates the finest mesh's error.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Sequence

import numpy as np

from bladecli.errors import SolverError
from bladecli.model.assembly import BladeModel, Mesh, assemble, breakpoints
from bladecli.model.spec import BladeSpec
from bladecli.results import ErrorEstimate, ExtrapolatedModes, Mode, ModesResult
from bladecli.solvers.assignment import max_score_assignment
from bladecli.solvers.eigen import modes
from bladecli.units import per_rev, rad_s_to_hz


def richardson_weights(elements: Sequence[int]) -> np.ndarray:
    """Weights w with omega^2 = sum_i w_i omega^2(h_i) exact for a polynomial in h^2.

    Args:
        elements: (m,) element counts, h_i = 1 / n_i; 2 or 3 distinct counts.

    Returns:
        (m,) weights (they sum to 1): the value at h = 0 of the interpolating polynomial of
        degree m - 1 in h^2.
    """
    h2 = 1.0 / np.asarray(elements, dtype=float) ** 2
    V = np.vander(h2, increasing=True)
    # omega^2(h) = V a, a[0] = e0^T V^-1 omega^2(h): the weights are the first row of V^-1
    return np.linalg.solve(V.T, np.eye(h2.size)[:, 0])


def extrapolated_modes(
    spec: BladeSpec,
    rpm: float | None = None,
    count: int = 10,
    *,
    elements: Sequence[int] | None = None,
    method: str = "auto",
    refine: bool = True,
) -> ExtrapolatedModes:
    """Natural modes with frequencies extrapolated over meshes (Richardson, see module).

    Args:
        spec: the blade (its ``elements`` is ignored).
        rpm: rotor speed, rev/min; defaults to the deck's nominal speed.
        count: number of modes.
        elements: 2 or 3 increasing element counts, coarse to fine; default
            ``(spec.elements, 2 spec.elements)``.
        method: eigen-solver, "auto", "dense" or "sparse".
        refine: Newton-polish the eigenpairs on every mesh (see `bladecli.solvers.eigen`).
            The extrapolation error is far above the ~1e-7 the polish removes, so ``False`` is
            faster at no cost in accuracy unless the meshes are very fine.

    Returns:
        The extrapolated modes.

    Raises:
        SolverError: fewer than 2 or more than 3 meshes, counts not increasing, the solver
            failed, or a mode of the finest mesh has no partner of the same label on a
            coarser one.
    """
    counts = tuple(int(n) for n in (elements or (spec.elements, 2 * spec.elements)))
    if not 2 <= len(counts) <= 3 or any(b <= a for a, b in itertools.pairwise(counts)):
        raise SolverError(
            f"Richardson extrapolation needs 2 or 3 increasing element counts, got {counts}")
    results = [modes(assemble(spec, n), rpm=rpm, count=count, method=method, refine=refine)
               for n in counts]
    used = tuple(r.elements for r in results)
    if any(b <= a for a, b in itertools.pairwise(used)):
        raise SolverError(f"the meshes have {used} elements (table steps and point masses add "
                          "elements): choose counts that stay increasing")
    fine = results[-1]
    lam = np.empty((len(results), len(fine.modes)))
    for i, res in enumerate(results):
        labels = {m.label: m for m in res.modes}
        for j, mode in enumerate(fine.modes):
            partner = labels.get(mode.label)
            if partner is None:
                raise SolverError(
                    f"mode {mode.label} of the {used[-1]}-element mesh has no partner on the "
                    f"{used[i]}-element mesh (its modes: "
                    f"{', '.join(m.label for m in res.modes)}): use finer meshes or more modes")
            lam[i, j] = partner.omega_squared
    w = richardson_weights(used)
    lam_ex = w @ lam
    omega = fine.omega_rad_s
    out: list[Mode] = []
    for mode, value in zip(fine.modes, lam_ex, strict=True):
        # a rigid 0 Hz mode stays exactly 0
        l_ex = 0.0 if mode.omega_squared == 0.0 else float(value)
        wx = float(np.sqrt(max(l_ex, 0.0)))
        out.append(dataclasses.replace(
            mode, omega_squared=l_ex, omega_rad_s=wx, frequency_hz=rad_s_to_hz(wx),
            frequency_per_rev=per_rev(wx, omega)))
    result: ModesResult = dataclasses.replace(
        fine, modes=tuple(out),
        solver=f"{fine.solver}, Richardson over {', '.join(map(str, used))} elements")
    freq = np.array([[m.frequency_hz for m in partner_modes(res, fine)] for res in results])
    estimate = np.abs(np.array([m.frequency_hz for m in out]) - fine.frequencies_hz)
    return ExtrapolatedModes(result=result, elements=used, frequency_hz=freq,
                             estimate_hz=estimate)


def partner_modes(result: ModesResult, reference: ModesResult) -> tuple[Mode, ...]:
    """The modes of ``result`` with the labels of ``reference``'s modes, in that order.

    Raises:
        KeyError: a label of ``reference`` is missing from ``result``.
    """
    return tuple(result.by_label(m.label) for m in reference.modes)


# --- error estimate of every mode from the mesh and its half (issue 16) ------------------------

MAC_MIN = 0.8
"""Smallest MAC between a mode and its partner on the coarse mesh for an estimate: below it the
mode is not resolved (or has changed character) on the coarse mesh and has no estimate."""

COARSE_MARGIN = 4
"""Modes solved on the coarse mesh beyond those asked for: a mode that crosses the last one
between the meshes still finds its partner."""


def coarsen_mesh(spec: BladeSpec, mesh: Mesh) -> tuple[Mesh, np.ndarray]:
    """The mesh with pairs of neighbouring elements merged, inside every interval between
    break points (`bladecli.model.assembly.breakpoints`).

    Every coarse node is a node of ``mesh`` (the meshes are nested). An interval with an odd
    number of elements keeps its last element unmerged, one with a single element keeps it.

    Args:
        spec: the blade (for its break points).
        mesh: the fine mesh (the deck's).

    Returns:
        The coarse mesh and (n_elements,) the ratio of coarse to fine element length over every
        element of ``mesh`` (2 where merged, 1 where kept).
    """
    ends = mesh.span[0::2]
    bp = breakpoints(spec)
    boundary = np.isin(np.round(ends, 12), np.round(bp, 12))
    boundary[[0, -1]] = True
    keep = np.zeros(ends.size, dtype=bool)
    ratio = np.ones(ends.size - 1)
    marks = np.flatnonzero(boundary)
    for a, b in itertools.pairwise(marks):
        keep[a] = True
        pairs = (b - a) // 2
        keep[a:a + 2 * pairs + 1:2] = True
        ratio[a:a + 2 * pairs] = 2.0
    keep[-1] = True
    coarse = ends[keep]
    span = np.empty(2 * coarse.size - 1)
    span[0::2] = coarse
    span[1::2] = 0.5 * (coarse[:-1] + coarse[1:])
    ne = coarse.size - 1
    conn = np.stack([2 * np.arange(ne), 2 * np.arange(ne) + 1, 2 * np.arange(ne) + 2], axis=1)
    x = span * spec.length
    return Mesh(span=span, x=x, radius=spec.root_radius + x, connectivity=conn), ratio


def _mac_matrix(fine: ModesResult, coarse: ModesResult, length: float) -> np.ndarray:
    """(fine modes, coarse modes) MAC of the shapes at the coarse nodes (rotations times the
    blade length, so that both motions count)."""
    scale = np.array([1.0, 1.0, 1.0, length, length, length])
    # np.interp of every mode and component at once (its formula: the same numbers)
    xp, x = fine.span, np.clip(coarse.span, fine.span[0], fine.span[-1])
    j = np.clip(np.searchsorted(xp, x, side="right") - 1, 0, xp.size - 2)
    t = ((x - xp[j]) / (xp[j + 1] - xp[j]))[None, :, None]
    S = np.stack([m.shape for m in fine.modes])  # (fine modes, fine nodes, 6)
    A = ((S[:, j + 1] - S[:, j]) * t + S[:, j]) * scale
    A = A.reshape(len(fine.modes), -1)
    B = np.stack([(m.shape * scale).ravel() for m in coarse.modes])
    # a shape beyond the floating-point range (a deck at its limits: a damper of 1e300) has no
    # partner: MAC 0, without numpy warnings
    with np.errstate(over="ignore", invalid="ignore"):
        num = (A @ B.T) ** 2
        den = np.outer(np.sum(A * A, axis=1), np.sum(B * B, axis=1))
        mac = np.divide(num, den, out=np.zeros_like(num), where=den > 0)
    mac[~np.isfinite(mac)] = 0.0
    return mac


def match_modes(fine: ModesResult, coarse: ModesResult, length: float
                ) -> tuple[np.ndarray, np.ndarray]:
    """Partner on the coarse mesh of every mode of the fine one, by MAC and label.

    The pairing maximises the total of MAC + 0.1 (same label) (an assignment, so two fine modes
    never share a partner); a mode crossing another between the meshes keeps its partner since
    the MAC follows the shape, not the order. Modes of one repeated eigenvalue (a cluster on the
    fine mesh) are matched as a subspace: the MAC of a mode is that with the coarse modes of the
    partners of its cluster, summed, and inside a cluster the partners are taken in order of
    frequency.

    Args:
        fine, coarse: the modes on the two meshes.
        length: blade length, m.

    Returns:
        (fine modes,) index of the partner in ``coarse.modes`` (-1: none with MAC >= `MAC_MIN`)
        and (fine modes,) the MAC with it.
    """
    mac = _mac_matrix(fine, coarse, length)
    same = np.array([[f.label == c.label for c in coarse.modes] for f in fine.modes], float)
    score = mac + 0.1 * same
    if score.shape[0] <= score.shape[1]:
        rows, cols = np.arange(score.shape[0]), max_score_assignment(score)
    else:  # fewer coarse modes: each gets a fine one
        rows, cols = max_score_assignment(score.T), np.arange(score.shape[1])
    partner = np.full(len(fine.modes), -1)
    partner[rows] = cols
    best = np.zeros(len(fine.modes))
    best[rows] = mac[rows, cols]
    lam = np.array([m.omega_squared for m in fine.modes])
    scale = max(float(np.max(np.abs(lam))), 1e-300)
    # clusters: eigenvalues equal to 1e-6 of the largest (a repeated pair split by round-off)
    i = 0
    while i < lam.size:
        j = i + 1
        while j < lam.size and abs(lam[j] - lam[i]) <= 1e-6 * max(abs(lam[i]), 1e-9 * scale):
            j += 1
        if j - i > 1 and np.all(partner[i:j] >= 0):
            group = np.sort(partner[i:j])
            sub = mac[i:j][:, group].sum(axis=1)
            by_freq = sorted(group, key=lambda c: coarse.modes[c].omega_squared)
            partner[i:j] = by_freq
            best[i:j] = sub
        i = j
    partner[best < MAC_MIN] = -1
    return partner, best


def _element_weights(fine: ModesResult, model: BladeModel) -> np.ndarray:
    """(modes, n_elements) share of the discretisation error of every mode by element: its
    kinetic energy on the element (ends halved) times h^2 (second-order error)."""
    X = model.coordinates(np.stack([mode.shape.ravel()[model.free] for mode in fine.modes],
                                   axis=1))
    node_energy = np.zeros((model.mesh.n_nodes, X.shape[1]))
    np.add.at(node_energy, model.free // 6, X * (model.M @ X))
    conn = model.mesh.connectivity
    e = 0.5 * node_energy[conn[:, 0]] + node_energy[conn[:, 1]] + 0.5 * node_energy[conn[:, 2]]
    h = model.mesh.x[conn[:, 2]] - model.mesh.x[conn[:, 0]]
    w = (np.abs(e) * (h**2)[:, None]).T
    total = w.sum(axis=1, keepdims=True)
    uniform = np.full_like(w, 1.0 / w.shape[1])
    return np.divide(w, total, out=uniform, where=total > 0)


def error_estimates(fine: ModesResult, model: BladeModel, coarse: ModesResult,
                    ratio: np.ndarray) -> ErrorEstimate:
    """Discretisation error of every mode of ``fine`` from the mode on the coarse mesh.

    Second order: omega^2(h) = omega^2 + c h^2, so with r the ratio of the element lengths
    omega^2 = omega^2_fine - (omega^2_coarse - omega^2_fine) / (r^2 - 1). Where some elements
    were not merged (``ratio`` 1 there), r^2 - 1 is the average of the elements' r_e^2 - 1
    weighted by the mode's share of the error on them (`_element_weights`); on a mesh halved
    everywhere it is exactly 3.

    Args:
        fine: the modes on the deck's mesh (shapes, mass-normalised).
        model: the model they were solved on (its mesh and mass matrix).
        coarse: modes on the coarse mesh (`coarsen_mesh`), more than ``fine`` has.
        ratio: (n_elements,) ratio of coarse to fine element length, from `coarsen_mesh`.

    Returns:
        The estimates; a mode without a partner has NaN and a note.
    """
    partner, mac = match_modes(fine, coarse, model.spec.length)
    n = len(fine.modes)
    est = np.full(n, np.nan)
    f_ex = np.full(n, np.nan)
    f_c = np.array([coarse.modes[p].frequency_hz if p >= 0 else np.nan for p in partner])
    notes: list[str] = []
    weights = _element_weights(fine, model)
    for j, mode in enumerate(fine.modes):
        if partner[j] < 0:
            notes.append(f"mode {mode.label}: no partner on the {coarse.elements}-element mesh "
                         f"(MAC {mac[j]:.2f} < {MAC_MIN}); no error estimate")
            continue
        if mode.omega_squared == 0.0:
            est[j], f_ex[j] = 0.0, 0.0
            continue
        factor = float(weights[j] @ (ratio**2 - 1.0))
        if factor <= 0.0:
            notes.append(f"mode {mode.label}: the coarse mesh is the deck's; no error estimate")
            continue
        lam_f = mode.omega_squared
        lam_ex = lam_f - (coarse.modes[partner[j]].omega_squared - lam_f) / factor
        if lam_f <= 0.0 or lam_ex <= 0.0:
            notes.append(f"mode {mode.label}: omega^2 changes sign between the meshes; no "
                         "error estimate")
            continue
        est[j] = float(np.sqrt(lam_f / lam_ex) - 1.0)
        f_ex[j] = rad_s_to_hz(float(np.sqrt(lam_ex)))
    if np.any(ratio == 1.0):
        notes.append(f"{int(np.count_nonzero(ratio == 1.0))} elements have no partner to merge "
                     "with (an odd number of elements between break points): the half mesh is "
                     "not similar to this one and the estimates are only indicative; use an "
                     "even number per interval, or --tol")
    return ErrorEstimate(elements=(fine.elements, coarse.elements), error_estimate=est,
                         extrapolated_hz=f_ex, mac=mac, coarse_hz=f_c, notes=tuple(notes))
