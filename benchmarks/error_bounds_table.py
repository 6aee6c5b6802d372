"""The error statement of the gallery decks against the converged decks (issue 22).

Run from the repository root: ``python benchmarks/error_bounds_table.py``

For each deck of decks/reference/ as shipped (its automatic mesh), the first six modes: the true
relative error (against the deck converged by `tests/verification/gallery_truth.converged`),
the signed estimate, the bound, bound / true, how well the truth is known, and the same deck at
20 uniform elements (error and bound); then the wall time of `run_modes` with the bounds on the
automatic mesh and on 20 uniform elements, and without them (median of 5, in this process).
Prints Markdown tables (docs/performance.md, "Error bounds and the automatic mesh").
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import _common

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bladecli.cases.accuracy import solve_with_estimate  # noqa: E402
from bladecli.cases.runner import run_modes  # noqa: E402
from bladecli.deck.convert import to_spec  # noqa: E402
from bladecli.deck.load import load_deck  # noqa: E402
from tests.verification.gallery_truth import converged  # noqa: E402

NAMES = ("nrel5mw", "nrel5mw-bmodes", "iea34", "iea10", "iea15", "iea22")


def main() -> None:
    cost = []
    for name in NAMES:
        deck = load_deck(ROOT / "decks" / "reference" / f"{name}.yaml")
        spec = to_spec(deck)
        result, _ = solve_with_estimate(spec, None, 6)
        r20, _ = solve_with_estimate(to_spec(deck, elements=20), None, 6)
        truth = converged(spec, result)
        acc, acc20 = result.accuracy, r20.accuracy
        times: dict[str, list[float]] = {"auto": [], "20": [], "plain": []}
        for _ in range(5):
            for key, kw in (("auto", {"estimate": True}),
                            ("20", {"elements": 20, "estimate": True}),
                            ("plain", {"elements": 20})):
                t = time.perf_counter()
                run_modes(deck, count=6, **kw)
                times[key].append(time.perf_counter() - t)
        cost.append((name, result.elements, *(statistics.median(times[k])
                                              for k in ("auto", "20", "plain"))))
        print(f"\n**{name}** (automatic mesh {result.elements} elements; truth from "
              f"{'/'.join(map(str, truth.elements))} elements)\n")
        print("| mode | true error | estimate | bound | bound/true | truth known to | "
              "20 el: true | 20 el: bound |")
        print("|---|---|---|---|---|---|---|---|")
        for j, m in enumerate(result.modes):
            true = m.frequency_hz / truth.hz[j] - 1
            k = next(i for i, mm in enumerate(r20.modes) if mm.label == m.label)
            t20 = r20.modes[k].frequency_hz / truth.hz[j] - 1
            print(f"| {m.label} | {true:+.2e} | {acc.error_estimate[j]:+.2e} | "
                  f"{acc.error_bound[j]:.2e} | {acc.error_bound[j] / abs(true):.1f} | "
                  f"{truth.uncertainty[j]:.0e} | {t20:+.2e} | {acc20.error_bound[k]:.2e} |")
    print(f"\n{_common.conditions()}, median of 5\n")
    print("| deck | automatic mesh | auto, with bounds, ms | 20 uniform, with bounds, ms | "
          "20 uniform, --no-estimate, ms | auto / 20 uniform (both with bounds) |")
    print("|---|---|---|---|---|---|")
    for name, n, ta, t20, tp in cost:
        print(f"| {name} | {n} | {ta * 1e3:.0f} | {t20 * 1e3:.0f} | {tp * 1e3:.0f} | "
              f"{ta / t20:.2f}x |")


if __name__ == "__main__":
    main()
