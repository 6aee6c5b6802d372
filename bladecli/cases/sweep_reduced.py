"""The reduced path of ``blade sweep``: a family of section-property factors solved as batched
small eigenproblems on a Ritz basis, every member checked in the full model
(`bladecli.solvers.family`), the members that fail the check solved fully by the caller.

When it applies (`plan`): every setting is a factor of a section-property column (m, Jx, Jy,
Jz, EA, GAy, GAz, GJ, EIy, EIz, Dij), the blade is straight and radial with real modes (no
steady state, no Coriolis or damping), its element count is fixed (``--elements`` or
``mesh.elements``; an automatic mesh may change with the values), no ``mesh.tol``, and the
per-variant error bound is off (``--no-estimate``; the bound needs the half and quarter mesh
of every variant). Otherwise `plan` returns None and every variant is solved as before.

Validation once for the family (equivalent to validating every variant deck): the deck checks
that depend on a section value are, row by row, m, Jx, Jy, Jz, GJ, EIy, EIz > 0 or >= 0,
EA, GAy, GAz > 0, the default Jz = Jx - Jy >= 0, the inertias about the centre of mass
Jx - m (y^2 + z^2), Jy - m z^2, Jz - m y^2 >= 0 (linear inequalities in the factors) and the
positive definiteness of the 6x6 stiffness with couplings (a convex cone, the matrix affine in
the factors); the other checks (spans, axis offsets, rigid entries, rotor, analysis) do not
depend on the values. Each such set is convex in the factors, so a variant inside the box
[min, max] of every factor is valid when the box's 2^P corners are: the corners are validated
as decks (`MAX_CORNERS` at most), and where one fails every variant is validated as before,
so the error names the variant as it does today. The family's affinity is checked as well: the
two extreme corners, assembled from their decks, must equal the affine model to `AFFINE_RTOL`.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from bladecli.cases.variants import (
    FACTOR,
    SECTION_PROPERTIES,
    Setting,
    build_variants,
    nominal_deck,
)
from bladecli.deck.convert import to_spec
from bladecli.deck.schema import Deck
from bladecli.errors import UsageError
from bladecli.model.assembly import BladeModel, assemble
from bladecli.results import KIND_LETTER, KINDS
from bladecli.solvers import eigen
from bladecli.solvers.family import (
    AFFINE_RTOL,
    AffineFamily,
    ReducedFamily,
    left_apply,
    ritz_basis,
)
from bladecli.solvers.reduced import GUARD, GUARD_RTOL, REDUCED_RTOL, Factorised
from bladecli.solvers.tracking import MAC_CLEAR
from bladecli.units import rad_s_to_hz, rpm_to_rad_s

MAX_CORNERS = 1024
"""Most corner decks validated for a family (P <= 10 factors); more factors: every variant is
validated."""

CHUNK = 512
"""Members per batched solve (bounds the memory of the stacked (B, k, k) arrays)."""


@dataclass(frozen=True)
class Member:
    """The accepted reduced answer of one variant: its tracked modes.

    Attributes:
        index: (count,) 0-based position of the mode matched to every label among the
            member's modes in ascending frequency.
        mac: (count,) MAC of the pairing with the nominal shape.
        frequency_hz: (count,) Hz.
        kinds: (count,) kind of every matched mode.
        labels: (count,) the member's own label of it (kind and number by frequency).
        bound: (count,) first-order bound on its relative frequency error.
    """

    index: tuple[int, ...]
    mac: tuple[float, ...]
    frequency_hz: tuple[float, ...]
    kinds: tuple[str, ...]
    labels: tuple[str, ...]
    bound: tuple[float, ...]


@dataclass
class Plan:
    """A sweep family ready to be solved reduced.

    Attributes:
        family: the projected family with its residual check.
        model: the nominal member's model (MAC weight and classification masks).
        omega: rotor speed, rad/s.
        settings: the varied factors, in column order.
        full_solves: members solved fully to build the basis.
        basis_size: columns of the Ritz basis.
        rigid_modes: the blade may have 0 Hz modes (no accepted mode may be one).
    """

    family: ReducedFamily
    model: BladeModel
    omega: float
    settings: tuple[Setting, ...]
    full_solves: int
    basis_size: int
    rigid_modes: bool
    rtol: float = REDUCED_RTOL

    def solve(self, values: Sequence[Sequence[float]], shapes: np.ndarray, M: object,
              count: int) -> list[Member | None]:
        """The reduced answer of every variant (None: it failed the check, solve it fully).

        Args:
            values: the variants' factors, one tuple per variant.
            shapes: (n, count) the nominal shapes the modes are tracked to.
            M: (n, n) the MAC weight (the nominal mass matrix).
            count: tracked modes.
        """
        fam = self.family
        size = min(count + GUARD, fam.Q.shape[1])
        G = fam.weight(M @ shapes).T  # (count, k): shapes^T M Q
        na = np.einsum("ij,ij->j", shapes, M @ shapes)
        energy = fam.energy([eigen._KIND_TABLE[i][self.model.free % 6]
                             for i in range(len(KINDS))])
        p = np.asarray(values, dtype=float).reshape(len(values), -1) - 1.0
        out: list[Member | None] = []
        for lo in range(0, p.shape[0], CHUNK):
            out.extend(self._chunk(p[lo:lo + CHUNK], G, na, energy, size))
        return out

    def _chunk(self, p: np.ndarray, G: np.ndarray, na: np.ndarray, energy: np.ndarray,
               size: int) -> list[Member | None]:
        fam = self.family
        batch = fam.solve(p, size)
        c, _, Mr = fam.matrices(p)
        S = batch.s  # (B, k, size)
        C = left_apply(G, S)  # (B, count, size)
        nb = np.sum(S * left_apply(fam.Mr[0], S), axis=1)  # the nominal M weighs the MAC
        mac = np.clip(C**2 / (na[None, :, None] * nb[:, None, :]), 0.0, 1.0)
        total = np.sum(S * (Mr @ S), axis=1)
        kinds, J, k, _ = energy.shape
        # the member's matrices of every kind first (B kinds k^2 J), then the quadratic forms
        Ep = (c @ np.transpose(energy, (1, 0, 2, 3)).reshape(J, -1)).reshape(-1, kinds, k, k)
        parts = np.sum((Ep @ S[:, None]) * S[:, None], axis=2)  # (B, kinds, size)
        parts = np.clip(parts / np.where(total == 0.0, 1.0, total)[:, None, :], 0.0, None)
        dominant = np.argmax(parts, axis=1)  # (B, size), first of equal maxima as `dominant`
        return self._accept(batch.omega2, batch.bound, batch.real, mac, dominant)

    def _accept(self, lam: np.ndarray, bound: np.ndarray, real: np.ndarray, mac: np.ndarray,
                dominant: np.ndarray) -> list[Member | None]:
        """The checked members of a batch, the checks evaluated for all members at once.

        Args:
            lam: (B, size) reduced eigenvalues, ascending, (rad/s)^2.
            bound: (B, size) their relative frequency bounds.
            real: (B,) every eigenvalue of the member real and positive.
            mac: (B, count, size) MAC of every nominal shape with every reduced mode.
            dominant: (B, size) index in `KINDS` of every reduced mode's dominant kind.
        """
        size = lam.shape[1]
        partner = np.argmax(mac, axis=2)  # (B, count)
        best = np.take_along_axis(mac, partner[:, :, None], axis=2)[:, :, 0]
        number = np.cumsum(dominant[:, :, None] == np.arange(len(KINDS)), axis=1)
        floor = eigen.ZERO_RTOL * abs(self.family.family.sigma)
        top = partner.max(axis=1)  # (B,) the highest paired mode
        rank = np.arange(size)
        paired = rank[None, :] <= top[:, None]  # the modes up to the highest paired one
        # those within rtol, the guard modes above within GUARD_RTOL; distinct eigenvalues up
        # to the one above the highest paired mode; no 0 Hz mode among the paired ones
        fine = np.where(paired, bound <= self.rtol, bound <= GUARD_RTOL)
        apart = np.diff(lam, axis=1) > eigen.CLUSTER_RTOL * np.abs(lam[:, 1:])
        zero = paired & (np.abs(lam) <= floor) if self.rigid_modes else np.zeros_like(paired)
        accept = (real & (top + 1 < size) & np.all(best >= MAC_CLEAR, axis=1)
                  & np.all(np.diff(np.sort(partner, axis=1), axis=1) > 0, axis=1)
                  & np.all(fine, axis=1) & np.all(apart | ~paired[:, :-1], axis=1)
                  & ~np.any(zero, axis=1))
        hz = rad_s_to_hz(np.sqrt(np.where(accept[:, None], lam, 1.0)))
        out: list[Member | None] = []
        for b in range(lam.shape[0]):
            if not accept[b]:
                out.append(None)
                continue
            picks = partner[b].tolist()
            kinds = tuple(KINDS[i] for i in dominant[b, picks].tolist())
            counts = number[b, picks, dominant[b, picks]].tolist()
            out.append(Member(
                index=tuple(picks),
                mac=tuple(best[b].tolist()),
                frequency_hz=tuple(hz[b, picks].tolist()),
                kinds=kinds,
                labels=tuple(f"{n}{KIND_LETTER[k]}" for n, k in zip(counts, kinds, strict=True)),
                bound=tuple(bound[b, picks].tolist())))
        return out


def _applies(deck: Deck, settings: Sequence[Setting], elements: int | None) -> bool:
    if not all(s.name in SECTION_PROPERTIES and s.kind == FACTOR for s in settings):
        return False
    if deck.mesh.tol is not None or (elements is None and deck.mesh.elements is None):
        return False
    if not deck.physics.reduced:
        return False
    spec = to_spec(deck, elements=elements)
    return not (spec.needs_steady_solve or spec.complex_modes or spec.precone_deg != 0.0
                or spec.sections.curved)


def _model(deck: Deck, elements: int | None) -> BladeModel:
    return assemble(to_spec(deck, elements=elements))


def _stiffness(model: BladeModel, omega: float):
    return (model.K0 + omega**2 * model.K2).tocsr()


def _corner_decks(deck: Deck, settings: Sequence[Setting], lo: np.ndarray, hi: np.ndarray,
                  deck_label: str) -> dict[tuple[float, ...], Deck] | None:
    """The validated decks of the corners of the box [lo, hi], None if one is invalid (every
    variant is then validated, as before) or there are more than `MAX_CORNERS`."""
    if 2 ** len(settings) > MAX_CORNERS:
        return None
    corners = sorted({tuple(float(x) for x in c)
                      for c in itertools.product(*zip(lo, hi, strict=True))})
    try:
        variants = build_variants(deck, settings, corners, deck_label)
    except UsageError:
        return None
    return {c: v.deck for c, v in zip(corners, variants, strict=True)}


def _same_mesh(a: BladeModel, b: BladeModel) -> bool:
    return np.array_equal(a.free, b.free) and np.array_equal(a.mesh.x, b.mesh.x)


def plan(deck: Deck, settings: Sequence[Setting], values: Sequence[tuple[float, ...]],
         count: int, elements: int | None, deck_label: str) -> Plan | None:
    """The reduced family of a sweep, or None when the reduced path does not apply (module
    docstring): the caller then validates and solves every variant as before.

    ``deck`` is the validated deck the variants are built from (as for `build_variants`).
    """
    if not values or not _applies(deck, settings, elements):
        return None
    V = np.asarray(values, dtype=float).reshape(len(values), len(settings))
    lo, hi = V.min(axis=0), V.max(axis=0)
    corners = _corner_decks(deck, settings, lo, hi, deck_label)
    if corners is None:
        return None
    P = len(settings)
    # per factor, the end of its range farther from 1 (the others nominal), then the other end
    ends = [float(hi[i] if abs(hi[i] - 1.0) >= abs(lo[i] - 1.0) else lo[i]) for i in range(P)]
    others = [float(lo[i] if ends[i] == hi[i] else hi[i]) for i in range(P)]
    axis = [tuple(e if j == i else 1.0 for j in range(P)) for ends_ in (ends, others)
            for i, e in enumerate(ends_)]
    decks = dict(zip(axis, (v.deck for v in build_variants(deck, settings, axis, deck_label)),
                     strict=True))
    extremes = {tuple(float(x) for x in lo), tuple(float(x) for x in hi)}
    decks.update({c: corners[c] for c in extremes})  # the other corners: validated only
    omega = rpm_to_rad_s(deck.rotor.rpm)
    model0 = _model(nominal_deck(deck, settings), elements)
    models = {key: _model(d, elements) for key, d in decks.items() if any(v != 1.0 for v in key)}
    if not all(_same_mesh(m, model0) for m in models.values()):
        return None
    K0, M0 = _stiffness(model0, omega), model0.M.tocsr()
    Ks, Ms = [K0], [M0]
    for i in range(P):
        step = ends[i] - 1.0
        m = models.get(axis[i])
        if m is None:  # a factor that stays 1
            Ks.append(K0 * 0.0)
            Ms.append(M0 * 0.0)
            continue
        Ks.append(((_stiffness(m, omega) - K0) / step).tocsr())
        Ms.append(((m.M - M0) / step).tocsr())
    op = Factorised.at(model0, omega)
    affine = AffineFamily(tuple(Ks), tuple(Ms), op.sigma, op.lu.solve)
    for c in extremes:
        m = models.get(c, model0)
        if affine.affine_error(np.asarray(c) - 1.0, _stiffness(m, omega), m.M) > AFFINE_RTOL:
            return None
    size = min(count + GUARD, model0.n_inertial)
    vectors = [eigen.solve(m, omega, size, refine=False).vectors
               for m in (model0, *models.values())]
    Q = ritz_basis(vectors)
    return Plan(family=ReducedFamily(affine, Q), model=model0, omega=omega,
                settings=tuple(settings), full_solves=len(vectors), basis_size=Q.shape[1],
                rigid_modes=eigen.may_have_rigid_modes(model0.spec))
