"""Benchmark: the cost of the error statement of ``blade modes`` (issues 16 and 22), side by side.

Run: ``python benchmarks/estimate_cost_bench.py [--repeat N] [--count N]``

Timed, in this process, median of ``--repeat`` calls after one untimed call, the two calls
interleaved: ``run_modes(deck, count=10)`` (``blade modes --no-estimate`` without the files:
the model, with the steady state of a coned blade, and the polished solve) against
``run_modes(deck, count=10, estimate=True)`` (``blade modes``: the same plus the error bound
and estimate of every mode, `bladecli.cases.accuracy.estimate`: the models and unpolished solves
of the half and the quarter of the automatic mesh, the matching of the modes, the round-off
bound). Then the parts, each timed alone the same way.

Goal of issue 16 (one half mesh): at most 1.3x one solve. Issue 22 adds the quarter mesh (the
observed order) and the round-off bound: the half and quarter have 0.75 of the elements of the
mesh, so about 1.75x is the floor of the model-plus-solve cost; the default mesh itself is the
automatic one (40 elements on a uniform blade, 116 to 292 on the gallery).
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
from bladecli.model.automesh import base_counts, family_base, family_spec
from bladecli.solvers.eigen import modes as solve_modes
from bladecli.solvers.extrapolate import COARSE_MARGIN
from bladecli.solvers.roundoff import roundoff_bounds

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
    base = family_base(spec, model.mesh)
    if base is None:  # an explicit mesh outside the family: time the automatic mesh's parts
        base = base_counts(spec)
    half, quarter = family_spec(spec, 2 * base), family_spec(spec, base)
    half_model, _ = modal_model(half, None)
    quarter_model, _ = modal_model(quarter, None)
    coarse_count = min(count + COARSE_MARGIN, half_model.n_inertial)
    quarter_count = min(count + COARSE_MARGIN, quarter_model.n_inertial)
    X = model.coordinates(np.stack([m.shape.ravel()[model.free] for m in fine.modes], axis=1))
    lam = np.array([m.omega_squared for m in fine.modes])
    K = model.stiffness(fine.omega_rad_s)
    return interleaved({
        "model": lambda: modal_model(spec, None),
        "solve": lambda: solve_modes(model, rpm=None, count=count),
        "half": lambda: solve_modes(modal_model(half, None)[0], rpm=None,
                                    count=coarse_count, refine=False),
        "quarter": lambda: solve_modes(modal_model(quarter, None)[0], rpm=None,
                                       count=quarter_count, refine=False),
        "round-off": lambda: roundoff_bounds(K, model.M, X, lam),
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
        rows.append([deck, to_spec(d).elements, kind, f"{t['plain'] * 1e3:.1f}",
                     f"{t['estimate'] * 1e3:.1f}", f"{t['estimate'] / t['plain']:.2f}x"])
        p = parts(ROOT / deck, args.count, args.repeat)
        detail.append([deck, *(f"{p[k] * 1e3:.1f}" for k in (
            "model", "solve", "half", "quarter", "round-off", "estimate"))])
    print(_common.table(["deck", "elements", "blade", "modes --no-estimate", "modes",
                         "ratio"], rows))
    print(f"\ngoal: at most {GOAL}x\n")
    print(_common.table(["deck", "model", "solve", "half (model + solve)",
                         "quarter (model + solve)", "round-off bound", "estimate (all)"],
                        detail))
    print(f"\nafter the run: {_common.conditions()}")


if __name__ == "__main__":
    main()
