"""Benchmark: the reduced Monte Carlo sweep against the full one (issue 24, item 3), in one run.

Run: ``python benchmarks/reduced_sweep_bench.py [--full N] [--reduced N] [--deck NAME]
[--repeat N] [--against TREE]``

Case (issue 24's table, "Monte Carlo / sweep variants of a 40-element straight blade"): a
Monte Carlo sweep of EIy, m and GJ (5%, 2%, 5% standard deviation, seed 1), 10 tracked modes,
40 elements, no per-variant error bound (``blade sweep --no-estimate``), serial, on
decks/paper-table1.yaml and decks/tm4760.yaml (the shipped straight blades with real modes;
every straight gallery blade has damping, so complex modes, or a curved axis). Timed in one
process, interleaved per deck, as ``blade sweep`` runs it (`run_sweep`: variants, reference
solve, solves, journal; not the CSV/JSON/PNG):

* full: ``--exact``, every variant validated as a deck and solved fully;
* reduced: the default, end to end (the family's corner decks validated, the members solved
  fully for the basis, the batched reduced solves, the residual check, the fallbacks);
* reduced solves alone: the batched solve and check of the variants (`Plan.solve`), the part
  that grows with the number of variants;
* against: with ``--against TREE`` (another checkout, e.g. /work/main), the same reduced sweep
  end to end with that tree's bladecli, in a child process started right after the reduced
  sweep of this tree (the same deck, samples and thread setting), so old and new are timed
  in one run, interleaved; ``--repeat`` such pairs, the best of each kept (wall and process
  CPU time: on the shared machine the other sessions' load changes the wall time by 2x-3x
  from one run to the next, the CPU time less).

The full sweep solves the first ``--full`` samples; the reduced one ``--reduced`` samples, whose
first ``--full`` are the same draws, so the frequencies are compared there (largest relative
difference, labels and kinds identical). Goal of the issue: >= 10,000 variants per s, serial.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _common  # single-threaded BLAS, before numpy
import numpy as np

from bladecli.cases import sweep_reduced
from bladecli.cases.sweep import SweepResult, build_reference, run_sweep
from bladecli.cases.variants import nominal_deck, parse_scatter, samples
from bladecli.deck import deck_sha256, load_deck

DECKS = Path(__file__).resolve().parents[1] / "decks"
SCATTER = "EIy=5%,m=2%,GJ=5%"
SEED = 1
GOAL = 10_000.0


def sweep(path: Path, n: int, exact: bool, count: int,
          elements: int) -> tuple[float, float, SweepResult]:
    """Wall and CPU time (s) and result of one sweep in a fresh output folder."""
    deck = load_deck(path)
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), time.process_time()
        result = run_sweep(deck, str(path), deck_sha256(path), Path(tmp),
                           scatter=parse_scatter(SCATTER), sample_count=n, seed=SEED,
                           count=count, elements=elements, estimate=False, exact=exact)
        return time.perf_counter() - t0, time.process_time() - c0, result


AGAINST = """
import json, sys, tempfile, time
from pathlib import Path
from bladecli.cases.sweep import run_sweep
from bladecli.cases.variants import parse_scatter
from bladecli.deck import deck_sha256, load_deck
path, n, count, elements = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
deck = load_deck(path)
with tempfile.TemporaryDirectory() as tmp:
    t0, c0 = time.perf_counter(), time.process_time()
    r = run_sweep(deck, str(path), deck_sha256(path), Path(tmp), scatter=parse_scatter(sys.argv[5]),
                  sample_count=n, seed=int(sys.argv[6]), count=count, elements=elements,
                  estimate=False, exact=False)
    print(json.dumps({"seconds": time.perf_counter() - t0, "cpu": time.process_time() - c0,
                      "fell_back": r.fallback_solves}))
"""


def against(tree: Path, path: Path, n: int, count: int,
            elements: int) -> tuple[float, float, int]:
    """Wall and CPU time (s) of the reduced sweep of n variants with the bladecli of another
    tree, in a child process (its import time excluded), and its fallbacks."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run([sys.executable, "-c", AGAINST, str(path), str(n), str(count),
                          str(elements), SCATTER, str(SEED)], env=env, check=True,
                         capture_output=True, text=True, cwd=tree).stdout
    row = json.loads(out.strip().splitlines()[-1])
    return float(row["seconds"]), float(row["cpu"]), int(row["fell_back"])


def solves_alone(path: Path, n: int, count: int, elements: int) -> tuple[float, int]:
    """Wall time (s) of the batched reduced solves and checks of n variants alone, and the
    number of columns of the Ritz basis."""
    deck = load_deck(path)
    settings, values = samples(deck, parse_scatter(SCATTER), n, SEED)
    plan = sweep_reduced.plan(deck, settings, values, count, elements, str(path))
    if plan is None:
        raise SystemExit(f"{path.name}: the reduced path does not apply")
    ref = build_reference(nominal_deck(deck, settings), count, elements)
    t0 = time.perf_counter()
    plan.solve(values, ref.shapes, ref.M, count)
    return time.perf_counter() - t0, plan.basis_size


def compare(full: SweepResult, reduced: SweepResult) -> tuple[float, bool]:
    """Largest relative frequency difference over the common variants, labels identical."""
    worst, same = 0.0, True
    for a, b in zip(full.variants, reduced.variants, strict=False):
        fa, fb = np.array(a.frequency_hz, float), np.array(b.frequency_hz, float)
        worst = max(worst, float(np.max(np.abs(fb - fa) / fa)))
        same &= (a.kinds == b.kinds and a.variant_labels == b.variant_labels
                 and a.mode_index == b.mode_index)
    return worst, same


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", type=int, default=100, help="variants of the full sweep")
    parser.add_argument("--reduced", type=int, default=10_000,
                        help="variants of the reduced sweep")
    parser.add_argument("--count", type=int, default=10, help="tracked modes")
    parser.add_argument("--elements", type=int, default=40, help="3-node elements")
    parser.add_argument("--deck", action="append", help="deck name (default both)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="interleaved runs of the reduced sweeps (best kept)")
    parser.add_argument("--against", type=Path,
                        help="another checkout whose reduced sweep is timed in the same run")
    args = parser.parse_args()
    print(f"reduced sweep benchmark: Monte Carlo {SCATTER}, seed {SEED}, {args.elements} "
          f"elements, {args.count} modes, --no-estimate, serial; {_common.conditions()}")
    print()
    extra = (" against: variants/s (cpu) | this / against, wall (cpu) | against fell back |"
             if args.against else "")
    print(f"(reduced and against: best of {args.repeat} interleaved runs; cpu: variants per s "
          "of process CPU time, which the other sessions' load disturbs less than the wall "
          "time)")
    print()
    print("| deck | full: variants/s | reduced, end to end: variants/s (cpu) | reduced solves "
          "alone: variants/s | ratio end to end | ratio solves alone | basis columns | "
          "reduced / fell back / basis solves | max rel diff | labels identical |" + extra)
    print("|---|---|---|---|---|---|---|---|---|---|" + "---|" * (3 if args.against else 0))
    for name in args.deck or ("paper-table1", "tm4760"):
        path = DECKS / f"{name}.yaml"
        tf, _, full = sweep(path, args.full, True, args.count, args.elements)
        runs, others = [], []
        for _ in range(args.repeat):
            runs.append(sweep(path, args.reduced, False, args.count, args.elements))
            if args.against:
                others.append(against(args.against, path, args.reduced, args.count,
                                      args.elements))
        tr, cr, red = min(runs, key=lambda r: r[0])[0], min(r[1] for r in runs), runs[0][2]
        ts, k = solves_alone(path, args.reduced, args.count, args.elements)
        worst, same = compare(full, red)
        rf, rr, rs = args.full / tf, args.reduced / tr, args.reduced / ts
        tail = ""
        if args.against:
            ta, ca = min(o[0] for o in others), min(o[1] for o in others)
            tail = (f" {args.reduced / ta:.0f} ({args.reduced / ca:.0f}) | {ta / tr:.2f} "
                    f"({ca / cr:.2f}) | {others[0][2]} |")
        print(f"| {name} | {rf:.0f} | {rr:.0f} ({args.reduced / cr:.0f}) | {rs:.0f} | "
              f"{rr / rf:.1f} | {rs / rf:.1f} | {k} | {red.reduced_solves} / "
              f"{red.fallback_solves} / {red.basis_solves} | {worst:.1e} | {same} |" + tail,
              flush=True)
    print()
    print(f"goal: >= {GOAL:,.0f} variants per s, serial; every frequency within 1e-7 relative")


if __name__ == "__main__":
    main()
