"""Benchmark: ``blade tailor decks/paper-table1.yaml`` as a user runs it, and the cost of the
path accuracy.

Run: ``python benchmarks/tailor_bench.py [--repeat N]``

1. The whole process (interpreter start, imports, deck, the path, tailor.csv, tailor.json and
   tailor.png into a temporary folder), median of ``--repeat`` runs after one untimed run, for
   the default (exact) path, ``--rcond 1e-3`` and the split-mass formulation; beside it the
   solver part the command reports (``solver.seconds`` of tailor.json: deck to path). Goal of
   issue 5: the default run under 5 s.
2. In process: solver time and accuracy of the path against ``--path-tol`` on the split-mass
   problem, the accuracy measured against an independent integration of eq. 53 (scipy's DOP853,
   rtol 1e-10, no corrector), in Delta p / p_ref.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import _common  # sets the BLAS threads: keep before numpy
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DECK = ROOT / "decks" / "paper-table1.yaml"
GOAL = 5.0
ENTRY = "import sys; from bladecli.cli import main; sys.exit(main())"
VARIANTS = (
    ("default (exact)", []),
    ("--rcond 1e-3", ["--rcond", "1e-3"]),
    ("--free m@0:0.5,m@0.5:1,EIy,Jx,GJ", ["--free", "m@0:0.5,m@0.5:1,EIy,Jx,GJ"]),
)


def process_times(extra: list[str], repeat: int) -> tuple[float, float, dict]:
    blade = shutil.which("blade")
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ([blade] if blade else [sys.executable, "-c", ENTRY]) + [
            "tailor", str(DECK), "--out", tmp, *extra]
        subprocess.run(cmd, capture_output=True, check=True)
        walls, solver = [], []
        for _ in range(repeat):
            t0 = time.perf_counter()
            subprocess.run(cmd, capture_output=True, check=True)
            walls.append(time.perf_counter() - t0)
            doc = json.loads((Path(tmp) / "tailor.json").read_text())
            solver.append(doc["solver"]["seconds"])
    return statistics.median(walls), statistics.median(solver), doc["solver"]


def path_accuracy(repeat: int) -> list[tuple[str, ...]]:
    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck
    from bladecli.solvers.continuation import Tailor, integrate_eq53, parse_kmax, tailor_path

    spec = to_spec(load_deck(DECK))
    t = Tailor(spec, free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    kmax = parse_kmax("0.4GJ", spec, t.vary)
    ref, _ = integrate_eq53(t, kmax)
    rows = []
    for tol in (3e-3, 1e-3, 1e-4, 1e-5):
        seconds = _common.median_time(lambda tol=tol: tailor_path(t, kmax, path_tol=tol),
                                      repeat, warmup=0)
        res = tailor_path(t, kmax, path_tol=tol)
        err = float(np.max(np.abs(np.asarray(res.path[-1].delta_rel) - ref)))
        rows.append((f"{tol:g}", str(len(res.path) - 1), str(res.rejected_steps),
                     f"{seconds:.2f}", f"{err:.1e}", f"{err / tol:.2f}"))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="timed runs (median)")
    args = parser.parse_args()
    print("# blade tailor decks/paper-table1.yaml --kmax 0.4GJ (plots included)")
    print(f"conditions: {_common.conditions()}; median of {args.repeat} runs")
    print()
    rows, default_wall = [], None
    for name, extra in VARIANTS:
        wall, solver, info = process_times(extra, args.repeat)
        default_wall = wall if default_wall is None else default_wall
        rows.append((name, f"{wall:.2f}", f"{solver:.2f}", f"{wall / GOAL:.2f}",
                     str(info["accepted_points"]), str(info["eigen_solves"])))
    print(_common.table(("run", "whole process s", "solver s", "whole / 5 s goal", "points",
                         "eigen-solves"), rows))
    print()
    verdict = "meets" if default_wall < GOAL else "MISSES"
    print(f"default run {default_wall:.2f} s: {verdict} the goal < {GOAL} s")
    print()
    print("# path accuracy against --path-tol (split-mass problem, in process)")
    print(_common.table(("--path-tol", "steps", "redone", "solver s",
                         "end-point error vs DOP853", "error / path-tol"),
                        path_accuracy(max(1, args.repeat // 2))))


if __name__ == "__main__":
    main()
