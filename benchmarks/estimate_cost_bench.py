"""Benchmark: the cost of the error estimate of ``blade modes`` (issue 16), side by side.

Run: ``python benchmarks/estimate_cost_bench.py [--repeat N] [--count N]``

Timed, in this process, median of ``--repeat`` calls after one untimed call, the two calls
interleaved: ``run_modes(deck, count=10)`` (``blade modes --no-estimate`` without the files:
the model, with the steady state of a coned blade, and the polished solve) against
``run_modes(deck, count=10, estimate=True)`` (``blade modes``: the same plus the half mesh's
model and an unpolished solve of 4 more modes, and the matching of the modes by MAC and label,
`bladecli.cases.accuracy.estimate`). Then the parts, each timed alone the same way: the deck
mesh's model and solve, the half mesh's model and solve, the matching.

Goal of issue 16: the estimate costs at most 1.3x one solve (the coarse mesh is half the size).
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
from collections.abc import Callable
from pathlib import Path

import _common  # sets the BLAS threads: keep before numpy
import numpy as np

from bladecli.cases import accuracy
from bladecli.cases.runner import modal_model, run_modes
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.solvers.eigen import modes as solve_modes
from bladecli.solvers.extrapolate import COARSE_MARGIN, coarsen_mesh, error_estimates

ROOT = Path(__file__).resolve().parents[1]
DECKS = (
    "decks/paper-table1.yaml",
    "decks/uniform-hingeless.yaml",
    "decks/reference/iea22.yaml",
    "decks/reference/nrel5mw.yaml",
    "decks/reference/iea15.yaml",
)
GOAL = 1.3


def interleaved(calls: dict[str, Callable[[], object]], repeat: int) -> dict[str, float]:
    """Median wall time of every call, s (`_common.interleaved_times`)."""
    return {name: statistics.median(t)
            for name, t in _common.interleaved_times(calls, repeat).items()}


def parts(deck_path: Path, count: int, repeat: int) -> dict[str, float]:
    """Median times of the parts of the estimate, s (see the module docstring)."""
    spec = to_spec(load_deck(deck_path))
    model, steady = modal_model(spec, None)
    fine = dataclasses.replace(solve_modes(model, rpm=None, count=count), steady=steady)
    mesh, ratio = coarsen_mesh(spec, model.mesh)
    coarse_model, _ = modal_model(spec, None, mesh=mesh)
    n_mass = int(np.count_nonzero(np.abs(coarse_model.M).sum(axis=1).A1 > 0.0))
    coarse_count = min(count + COARSE_MARGIN, n_mass)
    coarse = solve_modes(coarse_model, rpm=None, count=coarse_count, refine=False)
    return interleaved({
        "model": lambda: modal_model(spec, None),
        "solve": lambda: solve_modes(model, rpm=None, count=count),
        "half model": lambda: modal_model(spec, None, mesh=mesh),
        "half solve": lambda: solve_modes(coarse_model, rpm=None, count=coarse_count,
                                          refine=False),
        "matching": lambda: error_estimates(fine, model, coarse, ratio),
        "estimate": lambda: accuracy.estimate(spec, None, fine, model),
    }, repeat)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    parser.add_argument("--count", type=int, default=10)
    args = parser.parse_args()
    print(f"cost of the error estimate, {_common.conditions()}, median of {args.repeat} "
          f"calls, {args.count} modes, ms\n")
    rows, detail = [], []
    for deck in DECKS:
        d = load_deck(ROOT / deck)
        t = interleaved({
            "plain": lambda d=d: run_modes(d, count=args.count),
            "estimate": lambda d=d: run_modes(d, count=args.count, estimate=True),
        }, args.repeat)
        kind = "coned (steady state)" if to_spec(d).needs_steady_solve else "straight"
        rows.append([deck, d.mesh.elements, kind, f"{t['plain'] * 1e3:.1f}",
                     f"{t['estimate'] * 1e3:.1f}", f"{t['estimate'] / t['plain']:.2f}x"])
        p = parts(ROOT / deck, args.count, args.repeat)
        detail.append([deck, *(f"{p[k] * 1e3:.1f}" for k in (
            "model", "solve", "half model", "half solve", "matching", "estimate"))])
    print(_common.table(["deck", "elements", "blade", "modes --no-estimate", "modes",
                         "ratio"], rows))
    print(f"\ngoal: at most {GOAL}x\n")
    print(_common.table(["deck", "model", "solve", "half model", "half solve", "matching",
                         "estimate (sum)"], detail))
    print(f"\nafter the run: {_common.conditions()}")


if __name__ == "__main__":
    main()
