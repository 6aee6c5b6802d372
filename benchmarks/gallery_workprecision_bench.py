"""Benchmark: work-precision on the reference-turbine gallery, bladecli against pyBModes (issue 16).

Run (pyBModes lives in its own virtual environment, never a dependency of bladecli; see
benchmarks/reference_turbines.py for how it is made):

    PYTHONPATH=. /work/venv-bench/bin/python benchmarks/gallery_workprecision_bench.py \\
        [--blades nrel5mw,iea15] [--target 1e-3] [--repeat 7] [--coned]

Both tools run in this one process with the same single-threaded BLAS (`_common`), on the
gallery decks (decks/reference/) and the sources pyBModes reads for the same blades
(`reference_turbines.PYB_SOURCE`: the BModes deck, the ElastoDyn deck or the windIO file).

The blade: pyBModes 1.19.1 reads the precone and does not use it, so by default bladecli solves
the radial blade too: the gallery deck with ``precone: 0`` written to a temporary file (the
IEA-15 deck keeps its prebend, so bladecli still solves its steady state). ``--coned`` runs the
decks as shipped (a steady-state solve on every mesh): what a user of the deck pays.

Truth, each tool its own converged answer (the IEA-15 windIO beam of pyBModes is another model,
5 to 15% away from bladecli's, docs/reference-turbines.md):

* bladecli: element boundaries on every table row (``mesh.align_rows``), 2, 4 and 8 elements per
  row interval; truth = Richardson (order 2) of the 4 and 8 meshes; its error is stated as the
  difference of the two Richardson values (2/4 and 4/8), a bound on it;
* pyBModes: 640 elements (641 nodes, uniform); its error is stated as |f(640) - f(320)|, since
  pyBModes' own convergence on these tables is not monotone (no extrapolation is valid).

Scanned: bladecli on uniform meshes (``--elements n``) and with ``--tol`` (the refinement on the
rows with its error estimate, what a user who asks for an accuracy pays); pyBModes on uniform
meshes (``n_nodes``). The error is the largest relative error of the first six frequencies
(ascending; bladecli's labels are checked against the truth's). The mesh each tool needs is the
coarsest of its scan at and above which every scanned mesh meets the target (the convergence of
both on uniform meshes over piecewise-linear tables is not monotone).

Timed, median of ``--repeat`` runs, both tools interleaved run by run, by the wall clock and
by the process's processor time (the work, without the waits for a core on a shared machine):

* from the deck file on disk to the frequencies: bladecli ``load_deck`` + ``run_modes(count=6,
  elements=n)`` (as ``blade modes --no-estimate`` in-process; the Newton polish included);
  pyBModes the ``RotatingBlade`` constructor on its file + ``run(n_modes=6)`` with its default
  model checks;
* the solve alone: bladecli ``run_modes`` on the deck in memory (spec, assembly, solve);
  pyBModes ``run(n_modes=6)`` on the blade in memory (it has no other path).
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import statistics
import sys
import tempfile
import warnings
from pathlib import Path

import _common  # sets the BLAS threads: keep before numpy
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from reference_turbines import GALLERY, PYB_SOURCE, pybmodes_model  # noqa: E402

from bladecli.cases.runner import run_modes  # noqa: E402
from bladecli.deck.convert import to_spec  # noqa: E402
from bladecli.deck.load import load_deck  # noqa: E402
from bladecli.model.assembly import breakpoints  # noqa: E402

COUNT = 6
BLADECLI_MESHES = (8, 10, 12, 14, 16, 18, 20, 24, 28, 32, 40, 48, 64, 80)
PYB_NODES = (11, 16, 21, 26, 31, 41, 51, 61, 71, 81, 101, 121, 141, 161, 201, 241, 321)
PYB_TRUTH_NODES = 641


def radial_copy(name: str, folder: Path) -> Path:
    """The gallery deck with ``precone: 0`` (the blade pyBModes solves), as a file."""
    text = (GALLERY / f"{name}.yaml").read_text(encoding="utf-8")
    text, n = re.subn(r"(?m)^(\s+precone:\s*)[-+0-9.eE]+", r"\g<1>0.0", text)
    if n != 1:
        raise SystemExit(f"{name}: expected one precone line, found {n}")
    path = folder / f"{name}-radial.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def bladecli_truth(deck) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Richardson on 4 and 8 elements per row interval, its error bound, and the labels."""
    spec = dataclasses.replace(to_spec(deck), align_rows=True)
    intervals = breakpoints(spec).size - 1
    f = {}
    labels: list[str] = []
    for k in (2, 4, 8):
        result = run_modes(deck.model_copy(update={"mesh": deck.mesh.model_copy(
            update={"elements": k * intervals, "align_rows": True})}), count=COUNT)
        f[k] = result.frequencies_hz
        labels = [m.label for m in result.modes]
    rich_fine = f[8] + (f[8] - f[4]) / 3.0
    rich_coarse = f[4] + (f[4] - f[2]) / 3.0
    return rich_fine, np.abs(rich_fine - rich_coarse) / rich_fine, labels


def needed(errors: dict[int, float], target: float) -> int | None:
    """Coarsest mesh at and above which every scanned mesh meets the target."""
    best = None
    for n in sorted(errors, reverse=True):
        if errors[n] > target:
            break
        best = n
    return best


def pyb_frequencies(kind: str, source: Path, rpm: float, nodes: int) -> np.ndarray:
    model = pybmodes_model(kind, source, rpm, nodes)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return np.asarray(model.run(n_modes=COUNT).frequencies[:COUNT])


def blade(name: str, args: argparse.Namespace, folder: Path) -> list[tuple]:
    kind, source = PYB_SOURCE[name]
    path = GALLERY / f"{name}.yaml" if args.coned else radial_copy(name, folder)
    deck = load_deck(path)
    rpm = deck.rotor.rpm
    print(f"### {deck.name}\n")
    print(f"`{path.name}` ({'as shipped' if args.coned else 'precone 0'}), {rpm:g} rpm; "
          f"pyBModes reads {source.name} ({kind}).\n")

    truth, truth_err, labels = bladecli_truth(deck)
    p_truth = pyb_frequencies(kind, source, rpm, PYB_TRUTH_NODES)
    p_half = pyb_frequencies(kind, source, rpm, (PYB_TRUTH_NODES + 1) // 2)
    p_truth_err = np.abs(p_truth - p_half) / p_truth
    print(f"truth bladecli (Richardson 4/8 per row interval): "
          f"{', '.join(f'{v:.5f}' for v in truth)} Hz ({', '.join(labels)}), "
          f"error bound {truth_err.max():.1e}")
    print(f"truth pyBModes ({PYB_TRUTH_NODES - 1} el.): {', '.join(f'{v:.5f}' for v in p_truth)}"
          f" Hz, |f640 - f320| / f {p_truth_err.max():.1e}; pyBModes / bladecli - 1: "
          f"{', '.join(f'{v:+.1e}' for v in p_truth / truth - 1)}\n")

    rows = []
    b_err: dict[int, float] = {}
    for n in BLADECLI_MESHES:
        result = run_modes(deck, count=COUNT, elements=n)
        same = [m.label for m in result.modes] == labels
        e = float(np.max(np.abs(result.frequencies_hz / truth - 1)))
        b_err[result.elements] = e if same else np.inf
        t = _common.median_time(lambda n=n: run_modes(deck, count=COUNT, elements=n),
                                args.repeat)
        rows.append(("bladecli", f"{result.elements} uniform", f"{e:.1e}" + ("" if same else
                     " (labels differ)"), f"{1e3 * t:.2f}"))
    tol_result = run_modes(deck, count=COUNT, tol=args.target)
    tol_err = float(np.max(np.abs(tol_result.frequencies_hz / truth - 1)))
    t_tol = _common.median_time(lambda: run_modes(deck, count=COUNT, tol=args.target),
                                args.repeat)
    acc = tol_result.accuracy
    rows.append(("bladecli", f"--tol {args.target:g}: {tol_result.elements} on the rows "
                 f"(+{acc.elements[1]})", f"{tol_err:.1e}", f"{1e3 * t_tol:.2f}"))

    p_err: dict[int, float] = {}
    p_models = {}
    for nodes in PYB_NODES:
        model = pybmodes_model(kind, source, rpm, nodes)
        p_models[nodes] = model

        def run(model=model) -> np.ndarray:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                return np.asarray(model.run(n_modes=COUNT).frequencies[:COUNT])

        e = float(np.max(np.abs(run() / p_truth - 1)))
        p_err[nodes - 1] = e
        # the finest meshes take a second a solve: fewer repeats there
        t = _common.median_time(run, args.repeat if nodes <= 161 else 3)
        rows.append(("pyBModes", f"{nodes - 1} uniform", f"{e:.1e}", f"{1e3 * t:.2f}"))
    print(_common.table(("tool", "mesh", "max error, first 6", "solve ms"), rows))
    print()

    nb, npb = needed(b_err, args.target), needed(p_err, args.target)
    if nb is None or npb is None:
        print(f"target {args.target:g} not reached by the scan (bladecli {nb}, pyBModes {npb})\n")
        return []
    p_model = p_models[npb + 1]

    def b_file() -> object:
        return run_modes(load_deck(path), count=COUNT, elements=nb)

    def b_solve() -> object:
        return run_modes(deck, count=COUNT, elements=nb)

    def b_tol_file() -> object:
        return run_modes(load_deck(path), count=COUNT, tol=args.target)

    def b_read() -> object:
        return load_deck(path)

    def p_file() -> object:
        model = pybmodes_model(kind, source, rpm, npb + 1)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return model.run(n_modes=COUNT)

    def p_solve() -> object:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return p_model.run(n_modes=COUNT)

    def p_read() -> object:
        return pybmodes_model(kind, source, rpm, npb + 1)

    calls = {"b_file": b_file, "p_file": p_file, "b_solve": b_solve, "p_solve": p_solve,
             "b_tol_file": b_tol_file, "b_read": b_read, "p_read": p_read}
    times = _common.interleaved_times(calls, args.repeat, cpu=True)
    t = {k: statistics.median(times[k]) for k in calls}
    c = {k: statistics.median(times[f"{k} cpu"]) for k in calls}
    print(f"to {args.target:g} on the first six modes: bladecli {nb} uniform elements "
          f"(error {b_err[nb]:.1e}), pyBModes {npb} (error {p_err[npb]:.1e}); interleaved, "
          f"median of {args.repeat}:\n")
    def line(what: str, b: str, p: str) -> tuple[str, ...]:
        return (what, f"{1e3 * t[b]:.1f}", f"{1e3 * t[p]:.1f}", f"{t[p] / t[b]:.1f}x",
                f"{1e3 * c[b]:.1f}", f"{1e3 * c[p]:.1f}", f"{c[p] / c[b]:.1f}x")

    side = [line("deck file -> frequencies", "b_file", "p_file"),
            line("  of which reading the file", "b_read", "p_read"),
            line("solve alone (deck / blade in memory)", "b_solve", "p_solve"),
            line(f"bladecli --tol {args.target:g} from the file (error {tol_err:.1e})",
                 "b_tol_file", "p_file")]
    print(_common.table(("ms", "bladecli", "pyBModes", "pyBModes / bladecli",
                         "bladecli CPU", "pyBModes CPU", "CPU ratio"), side))
    print()
    return [(deck.name, nb, npb, *(t[k] for k in ("b_file", "p_file", "b_solve", "p_solve",
                                                   "b_tol_file")),
             *(c[k] for k in ("b_file", "p_file", "b_solve", "p_solve", "b_tol_file")))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blades", default=",".join(PYB_SOURCE),
                        help="comma-separated gallery decks (default all six)")
    parser.add_argument("--target", type=float, default=1e-3, help="relative accuracy")
    parser.add_argument("--repeat", type=int, default=7, help="timed runs of each (median)")
    parser.add_argument("--coned", action="store_true",
                        help="bladecli on the decks as shipped (coned: steady state)")
    args = parser.parse_args()
    try:
        import pybmodes
    except ImportError:
        raise SystemExit("pyBModes is not installed in this interpreter: run with "
                         "/work/venv-bench/bin/python (benchmarks/reference_turbines.py)") from None
    print(f"# Work-precision on the gallery to {args.target:g}, first {COUNT} modes: bladecli "
          f"against pyBModes {pybmodes.__version__}")
    print(f"conditions: {_common.conditions()}; median of {args.repeat} runs\n")
    summary = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.blades.split(","):
            summary += blade(name.strip(), args, Path(tmp))
    print("## summary\n")
    for clock, part in (("wall clock", slice(3, 8)), ("processor time", slice(8, 13))):
        print(f"{clock}:\n")
        print(_common.table(
            ("blade", "bladecli el.", "pyBModes el.", "file: bladecli ms", "file: pyBModes ms",
             "file ratio", "solve: bladecli ms", "solve: pyBModes ms", "solve ratio",
             "--tol file ms", "--tol ratio"),
            [(row[0], row[1], row[2], f"{1e3 * bf:.1f}", f"{1e3 * pf:.1f}", f"{pf / bf:.1f}x",
              f"{1e3 * bs:.1f}", f"{1e3 * ps:.1f}", f"{ps / bs:.1f}x", f"{1e3 * bt:.1f}",
              f"{pf / bt:.1f}x") for row in summary
             for bf, pf, bs, ps, bt in [row[part]]]))
        print()
    print(f"\nconditions at the end: {_common.conditions()}")


if __name__ == "__main__":
    main()
