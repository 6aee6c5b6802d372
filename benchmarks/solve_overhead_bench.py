"""Benchmark: the fixed per-solve cost, Python beyond LAPACK/ARPACK (issue 16).

Run: ``python benchmarks/solve_overhead_bench.py [--repeat N] [--deck PATH]``

Times ``assemble(spec)`` + ``modes(model, count=6)`` (the Newton polish on, as ``blade modes``;
and off, as a fan-plot sweep) at 12, 20 and 40 elements of a gallery blade (default the NREL
5MW deck with precone 0, a straight radial blade: no steady state), and the time spent inside
the compiled LAPACK and ARPACK calls of the solve (``dgbtrf``, ``dgbtrs``, ARPACK's
``dnaupd``/``dneupd``, the dense ``eig``/``lu_factor``/``lu_solve``), by wrapping them with a
timer; the rest is Python (numpy and scipy.sparse calls included). Median of ``--repeat`` runs.

The clock is the thread's processor time (``time.thread_time``), not the wall clock: the BLAS is
single-threaded, so it is the work of the solve, and on a shared machine it does not count the
time the process waits for a core (the wall-clock medians of this table moved by 2 to 3 times
between runs at load average 2 on 2 cores; the processor times by a few per cent).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import _common  # sets the BLAS threads: keep before numpy
import scipy.linalg as la
from scipy.linalg import lapack
from scipy.sparse.linalg._eigen.arpack import arpack

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.solvers import eigen

ROOT = Path(__file__).resolve().parents[1]
COMPILED = [0.0]
CLOCK = time.thread_time


def _timed(fn):
    def wrapper(*args, **kwargs):
        t0 = CLOCK()
        try:
            return fn(*args, **kwargs)
        finally:
            COMPILED[0] += CLOCK() - t0

    return wrapper


class _Namespace:
    """A module stand-in whose named functions are timed and the rest passed through."""

    def __init__(self, module, names: tuple[str, ...]) -> None:
        self._module = module
        self._timed = {n: _timed(getattr(module, n)) for n in names}

    def __getattr__(self, name: str):
        return self._timed.get(name) or getattr(self._module, name)


def instrument() -> None:
    """Time the compiled calls the eigen-solver makes (in this process only)."""
    eigen.lapack = _Namespace(lapack, ("dgbtrf", "dgbtrs"))
    eigen.la = _Namespace(la, ("eig", "lu_factor", "lu_solve", "eigh"))
    lib = arpack._arpacklib
    for name in ("dnaupd_wrap", "dneupd_wrap"):
        setattr(lib, name, _timed(getattr(lib, name)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=41, help="timed runs of each (median)")
    parser.add_argument("--deck", type=Path, default=ROOT / "decks/reference/nrel5mw.yaml")
    args = parser.parse_args()
    deck = load_deck(args.deck)
    deck = deck.model_copy(update={"rotor": deck.rotor.model_copy(update={"precone": 0.0})})
    instrument()
    print(f"# Fixed per-solve cost: {deck.name}, precone 0, 6 modes at {deck.rotor.rpm:g} rpm")
    print(f"conditions: {_common.conditions()}; median of {args.repeat} runs, thread "
          "processor time\n")
    rows = []
    for elements in (12, 20, 40):
        spec = to_spec(deck, elements=elements)
        for refine in (True, False):
            def run(spec=spec, refine=refine):
                return eigen.modes(assemble(spec), count=6, refine=refine)

            result = run()
            total, compiled, asm = [], [], []
            for _ in range(args.repeat):
                COMPILED[0] = 0.0
                t0 = CLOCK()
                model = assemble(spec)
                t1 = CLOCK()
                eigen.modes(model, count=6, refine=refine)
                t2 = CLOCK()
                total.append(t2 - t0)
                asm.append(t1 - t0)
                compiled.append(COMPILED[0])
            t, c, a = (1e3 * statistics.median(v) for v in (total, compiled, asm))
            rows.append((result.elements, result.n_dof, result.solver,
                         "on" if refine else "off", f"{a:.2f}", f"{t - a:.2f}", f"{t:.2f}",
                         f"{c:.2f}", f"{t - c:.2f}"))
    print(_common.table(("elements", "DOFs", "solver", "polish", "assemble ms", "modes ms",
                         "total ms", "LAPACK/ARPACK ms", "Python ms"), rows))
    print(f"\nconditions at the end: {_common.conditions()}")


if __name__ == "__main__":
    main()
