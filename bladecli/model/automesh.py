"""The automatic mesh and its nested family of similar meshes (issue 22).

A frequency's error estimate is only as good as the assumption behind it: that the meshes
compared are in the asymptotic regime of the element's second order, omega^2(h) = omega^2 +
c h^2. That needs the section properties smooth inside every element (element boundaries on
every table row, where the linear interpolation kinks) and meshes that are *similar*: each a
uniform subdivision of the same intervals in the same proportions, so that h ~ 1 / n.

The automatic mesh (`mesh: auto`, or a deck with no `mesh.elements`) is built for that:

* a base mesh B: element boundaries on every break point with every table row one
  (`bladecli.model.assembly.breakpoints` with ``align_rows``), and every interval of span
  length l_i cut into c_i = max(1, ceil(l_i / h_max)) equal elements, h_max = 1 /
  `BASE_ELEMENTS` of the span: graded, since a table is dense where its properties change fast
  (root transitions, spar-cap ends), and each interval stays uniform;
* the analysis mesh F = B x `REFINEMENT` (every base element cut in 4), and its family C = B x 2
  (nested in F, the Richardson partner) and T = B (the third mesh, for the observed order).

An explicit mesh whose intervals all have counts divisible by 4 on the rows belongs to the
family of its own quarter (`family_base`); any other explicit mesh does not, and its error is
bounded against the automatic mesh (`bladecli.cases.accuracy`).
"""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from bladecli.model.assembly import Mesh, breakpoints
from bladecli.model.spec import BladeSpec

BASE_ELEMENTS = 10
"""The longest base element is 1/10 of the span (the base of a uniform blade has 10 elements,
its analysis mesh 40). The gallery's tables are denser than that (29 to 73 row intervals), so
there the rows alone set the base."""

REFINEMENT = 4
"""The analysis mesh is the base cut 4 times: its half and quarter are the family's C and T."""


def _aligned(spec: BladeSpec) -> BladeSpec:
    return spec if spec.align_rows else dataclasses.replace(spec, align_rows=True)


def base_counts(spec: BladeSpec, base_elements: int = BASE_ELEMENTS) -> np.ndarray:
    """(intervals,) element count of every interval between the row-aligned break points in the
    base mesh: ceil(length / h_max), at least 1, h_max = 1 / ``base_elements`` of the span."""
    # a reference axis beyond the floating-point range (sweep = 1e300) is reported when the
    # blade is built (`bladecli.model.nonlinear.NonlinearBlade.of`): one element per interval
    # here, without numpy warnings
    with np.errstate(over="ignore", invalid="ignore"):
        lengths = np.diff(breakpoints(_aligned(spec)))
        scaled = np.ceil(lengths * base_elements - 1e-9)
    scaled = np.where(np.isfinite(scaled), scaled, 1.0)
    return np.maximum(1, scaled).astype(int)


def auto_spec(spec: BladeSpec, base: np.ndarray | None = None) -> BladeSpec:
    """The spec on the automatic mesh: rows aligned, ``REFINEMENT`` x the base counts.

    Args:
        spec: the blade (its ``elements`` is ignored).
        base: (intervals,) base counts; default `base_counts`.
    """
    counts = REFINEMENT * (base_counts(spec) if base is None else np.asarray(base, dtype=int))
    return dataclasses.replace(spec, align_rows=True, elements=int(counts.sum()),
                               mesh_counts=tuple(int(c) for c in counts))


def interval_counts(spec: BladeSpec, mesh: Mesh) -> np.ndarray | None:
    """(intervals,) element count of every interval between the row-aligned break points, or
    None when a table row (or break point) falls inside an element or an interval is not
    uniformly divided."""
    bp = breakpoints(_aligned(spec))
    ends = mesh.span[0::2]
    idx = np.searchsorted(ends, bp - 1e-12)
    if np.any(idx >= ends.size) or np.any(np.abs(ends[np.minimum(idx, ends.size - 1)] - bp)
                                          > 1e-9):
        return None
    counts = np.diff(idx)
    if np.any(counts < 1):
        return None
    for a, b in itertools.pairwise(idx):
        h = np.diff(ends[a:b + 1])
        if np.max(h) - np.min(h) > 1e-9 * max(float(np.max(h)), 1e-300):
            return None
    return counts


def family_base(spec: BladeSpec, mesh: Mesh) -> np.ndarray | None:
    """The base counts B whose ``REFINEMENT``-fold mesh is ``mesh`` (its family: B, 2B, 4B),
    or None when ``mesh`` is not row-aligned with every interval's count divisible by 4."""
    counts = interval_counts(spec, mesh)
    if counts is None or np.any(counts % REFINEMENT):
        return None
    return counts // REFINEMENT


def family_spec(spec: BladeSpec, counts: np.ndarray) -> BladeSpec:
    """The spec on the row-aligned mesh of ``counts`` elements per interval."""
    counts = np.asarray(counts, dtype=int)
    return dataclasses.replace(spec, align_rows=True, elements=int(counts.sum()),
                               mesh_counts=tuple(int(c) for c in counts))


def is_auto(spec: BladeSpec) -> bool:
    """Whether the spec's mesh is the automatic one."""
    if spec.mesh_counts is None:
        return False
    auto = REFINEMENT * base_counts(spec)
    return len(spec.mesh_counts) == auto.size and bool(np.all(np.array(spec.mesh_counts) == auto))


def refined_base(base: np.ndarray, factor: float) -> np.ndarray:
    """Base counts multiplied by ``factor`` (at least one more element in total)."""
    out = np.maximum(1, np.ceil(base * factor - 1e-9)).astype(int)
    if out.sum() <= base.sum():
        out = base + 1
    return out


__all__ = ["BASE_ELEMENTS", "REFINEMENT", "auto_spec", "base_counts", "family_base",
           "family_spec", "interval_counts", "is_auto", "refined_base"]
