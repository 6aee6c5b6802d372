"""Analyses of a deck: deck -> spec -> model -> solver -> result. No typer, no plotting."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from bladecli.cases.models import modal_model, quadratic_model, require_linear, with_coriolis
from bladecli.deck.convert import to_spec
from bladecli.deck.schema import Deck
from bladecli.errors import ModelError
from bladecli.model.assembly import BladeModel, assemble
from bladecli.model.spec import BladeSpec
from bladecli.results import ModesResult, SteadyResult
from bladecli.solvers.eigen import modes as solve_modes
from bladecli.units import rpm_to_rad_s

if TYPE_CHECKING:
    from bladecli.model.derivatives import Parameter
    from bladecli.results import SensitivityResult

__all__ = ["DeckSummary", "build_model", "modal_model", "quadratic_model", "require_linear",
           "run_modes", "run_sensitivity", "run_static", "summarize", "with_coriolis"]


def build_model(deck: Deck, *, elements: int | None = None, what: str = "this analysis"
                ) -> BladeModel:
    """Assemble the linear model of a validated deck (the straight radial blade).

    Args:
        deck: validated deck.
        elements: override of ``mesh.elements``.
        what: the analysis, for the message of a blade that needs its steady state.

    Raises:
        ModelError: see `require_linear`.
    """
    spec = to_spec(deck, elements=elements)
    require_linear(spec, what)
    return assemble(spec)


@dataclass(frozen=True)
class DeckSummary:
    """What `blade check` prints about a valid deck's model (nothing solved).

    Attributes:
        elements, nodes, free_dofs: the mesh and the number of free DOFs.
        mass_kg: mass of the lumped model (arc length of a curved axis included), kg.
        steady_state: ``"linear"`` or ``"nonlinear"``: what the modes are linearised about.
    """

    elements: int
    nodes: int
    free_dofs: int
    mass_kg: float
    steady_state: str


def summarize(deck: Deck) -> DeckSummary:
    """The model of a deck in numbers, without solving anything (``blade check``)."""
    spec = to_spec(deck)
    if spec.needs_steady_solve:
        from bladecli.model.nonlinear import NonlinearBlade

        blade = NonlinearBlade.of(spec)
        return DeckSummary(blade.mesh.n_elements, blade.mesh.n_nodes, int(blade.free.size),
                           float(blade.bodies.m.sum()), "nonlinear")
    model = build_model(deck)
    return DeckSummary(model.mesh.n_elements, model.mesh.n_nodes, model.n_dof,
                       float(model.body_arrays.m.sum()), "linear")


def run_static(deck: Deck, *, rpm: float | None = None, elements: int | None = None
               ) -> SteadyResult:
    """The steady deflected state of the deck's blade (``blade static``).

    Args:
        deck: validated deck.
        rpm: rotor speed, rev/min; defaults to ``rotor.rpm``.
        elements: override of ``mesh.elements``.
    """
    return modal_model(to_spec(deck, elements=elements), rpm)[1]


def run_modes(
    deck: Deck,
    *,
    rpm: float | None = None,
    count: int = 10,
    elements: int | None = None,
    method: str = "auto",
    coriolis: bool | None = None,
    estimate: bool = False,
    tol: float | None = None,
    max_elements: int | None = None,
) -> ModesResult:
    """Natural modes of the deck's blade; complex modes with Coriolis forces or damping.

    Args:
        deck: validated deck.
        rpm: rotor speed, rev/min; defaults to ``rotor.rpm``.
        count: number of modes.
        elements: override of ``mesh.elements``.
        method: eigen-solver, "auto", "dense" or "sparse".
        coriolis: override of ``physics.coriolis``; None keeps the deck's.
        estimate: add the error bound and estimate of every mode (``result.accuracy``,
            `bladecli.cases.accuracy`), normal or complex.
        tol: refine the mesh until every mode's estimate is below it (default ``mesh.tol``);
            the result's ``accuracy.met`` says whether it was.
        max_elements: element limit of the refinement (default ``mesh.max_elements``).

    Raises:
        ModelError: ``tol`` asked for complex modes (the refinement is on normal modes).
    """
    spec = with_coriolis(to_spec(deck, elements=elements), coriolis)
    tol = deck.mesh.tol if tol is None else tol
    if tol is not None and spec.complex_modes:
        raise ModelError(
            f"{spec.name!r}: --tol / mesh.tol refine the mesh on the error bounds of normal "
            "modes; with Coriolis forces or damping (complex modes) every mode has its bound "
            "on the deck's mesh, but there is no refinement: run the normal modes with --tol "
            "and use the mesh it reports (--elements), or mesh.refinement")
    if estimate and tol is None:
        from bladecli.cases import accuracy

        return accuracy.solve_with_estimate(spec, rpm, count, method)[0]
    if tol is not None and not spec.complex_modes:
        from bladecli.cases import accuracy

        return accuracy.refine_to_tol(
            spec, rpm, count, tol, method=method,
            max_elements=deck.mesh.max_elements if max_elements is None else max_elements)
    if spec.complex_modes:
        from bladecli.solvers.complex_modes import complex_modes

        qm, steady = quadratic_model(spec, rpm)
        result = complex_modes(qm, rpm=rpm, count=count, method=method)
        return dataclasses.replace(result, steady=steady)
    model, steady = modal_model(spec, rpm)
    result = solve_modes(model, rpm=rpm, count=count, method=method)
    return dataclasses.replace(result, steady=steady)


def run_sensitivity(
    deck: Deck,
    *,
    params: str | Sequence[str | Parameter] = ("m", "EIy", "Jx", "GJ", "D45"),
    modes: str | Sequence[str | int] | None = None,
    rpm: float | None = None,
    count: int = 10,
    elements: int | None = None,
    method: str = "bordered",
    coriolis: bool | None = None,
    normalize: str = "mean",
) -> SensitivityResult:
    """Frequency sensitivities of the deck's blade (eq. 37-44); with Coriolis forces or
    damping the sensitivities of the complex eigenvalues (``method`` is then ``"complex"``,
    `bladecli.solvers.complex_sensitivity`).

    Args:
        deck: validated deck.
        params: parameters, as text ``"m,EIy@0.2:0.6,D45"`` or a sequence; default the
            paper's eq. 47 set m, EIy, Jx, GJ, D45.
        modes: mode labels or 1-based indices (text ``"2F,3F,1T"`` or a sequence); None: every
            mode with a positive frequency among the ``count`` lowest.
        rpm: rotor speed, rev/min; defaults to ``rotor.rpm``.
        count: number of modes computed (the selection range).
        elements: override of ``mesh.elements``.
        method: ``"bordered"`` (eq. 37) or ``"left"`` (left-eigenvector formula); complex
            modes always use the left-eigenvector formula.
        coriolis: override of ``physics.coriolis``; None keeps the deck's.
        normalize: ``"mean"``, or ``"log"`` to add every entry's elasticity d ln f / d ln p
            (`bladecli.solvers.sensitivity.frequency_sensitivities`).

    Raises:
        SelectionError: unknown parameter, mode or normalisation (checked before anything is
            solved where possible).
        SolverError: repeated eigenvalue among the selected modes, or a solver failure.
    """
    from bladecli.model.derivatives import check_normalize, parse_parameters
    from bladecli.solvers.sensitivity import frequency_sensitivities

    check_normalize(normalize)
    parsed = parse_parameters(params)
    if isinstance(modes, str):
        modes = [m.strip() for m in modes.split(",") if m.strip()] or None
    if deck.mesh.tol is not None:
        from bladecli.cases.accuracy import tol_deck

        deck, _ = tol_deck(deck, None, rpm=rpm, count=count, elements=elements)
        elements = None
    spec = with_coriolis(to_spec(deck, elements=elements), coriolis)
    if spec.aero is None:
        from bladecli.model.derivatives import require_aero

        for p in parsed:
            require_aero(spec, p)
    if spec.complex_modes:
        return _complex_sensitivity(spec, parsed, modes, rpm, count, normalize)
    if not spec.needs_steady_solve:
        model = build_model(deck, elements=elements, what="sensitivities")
        return frequency_sensitivities(model, parsed, modes, rpm=rpm, count=count,
                                       method=method, normalize=normalize)
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.solvers import steady

    blade = NonlinearBlade.of(spec)
    state = steady.solve_steady(blade, rpm_to_rad_s(spec.rpm if rpm is None else rpm))
    return frequency_sensitivities(
        steady.modal_model(blade, state), parsed, modes, rpm=rpm, count=count, method=method,
        derivatives=lambda p: steady.steady_derivatives(blade, state, p), normalize=normalize)


def _complex_sensitivity(spec: BladeSpec, params: Sequence[Parameter],
                         modes: Sequence[str | int] | None, rpm: float | None,
                         count: int, normalize: str = "mean") -> SensitivityResult:
    """`run_sensitivity` of complex modes: straight, or about the steady state."""
    from bladecli.model.aero import aero_of
    from bladecli.model.quadratic import steady_quadratic, straight_quadratic
    from bladecli.solvers.complex_sensitivity import (
        complex_sensitivities,
        steady_quadratic_derivatives,
    )

    if not spec.needs_steady_solve:
        require_linear(spec, "sensitivities")
        model = assemble(spec)
        return complex_sensitivities(straight_quadratic(model, aero=aero_of(spec, model)),
                                     params, modes, rpm=rpm, count=count, normalize=normalize)
    from bladecli.model.nonlinear import NonlinearBlade
    from bladecli.solvers import steady

    blade = NonlinearBlade.of(spec)
    state = steady.solve_steady(blade, rpm_to_rad_s(spec.rpm if rpm is None else rpm))
    model = steady.modal_model(blade, state)
    air = aero_of(spec, model, blade, state.q, state.omega_rad_s)
    qm = steady_quadratic(blade, state.q, model, aero=air)
    return complex_sensitivities(
        qm, params, modes, rpm=rpm, count=count, normalize=normalize,
        derivatives=lambda p: steady_quadratic_derivatives(blade, state, qm, p))
