"""The console's steady-state lines (bladecli.outputs.console.steady_lines)."""

from __future__ import annotations

import numpy as np

from bladecli.outputs.console import ROUNDOFF_RESIDUAL, steady_lines
from bladecli.results import SteadyResult


def _steady(residual: float, kind: str = "nonlinear") -> SteadyResult:
    nodes = np.zeros((3, 3))
    return SteadyResult(kind=kind, rpm=100.0, omega_rad_s=10.47, span=np.array([0.0, 0.5, 1.0]),
                        position=nodes, displacement=nodes, rotation=nodes,
                        root_force=np.zeros(3), root_moment=np.zeros(3), iterations=6,
                        residual=residual)


def test_a_round_off_residual_is_explained() -> None:
    # a converged state of a stiff-EA deck on a fine mesh (pyBModes' NREL 5MW at 1000
    # elements: 1.4) must not read as a failure
    head = steady_lines(_steady(1.4))[0]
    assert "relative residual 1.4" in head and "converged" in head and "round-off" in head


def test_a_small_residual_is_reported_as_it_is() -> None:
    head = steady_lines(_steady(ROUNDOFF_RESIDUAL / 10))[0]
    assert "converged" not in head
    linear = steady_lines(_steady(0.3, kind="linear"))[0]
    assert "out-of-balance" in linear and "converged" not in linear
