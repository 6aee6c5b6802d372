"""Benchmark: work-precision on the Wright et al. rotating cantilever, bladecli against pyBModes.

Run: ``python benchmarks/workprecision_bench.py [--repeat N]``
(pyBModes is optional: ``pip install pybmodes==1.19.1``; without it its rows are skipped with a
message. It is not a dependency of bladecli.)

Case: Wright, Smith, Thresher & Wang (1982) as tabulated by Bir (2009), reference-data.md 3.1:
uniform cantilever, L = 31.623 m, m = 100 kg/m, EI_flap = 1e8, EI_lag = 1e9, GJ = 1e5 N m^2,
no hub, at lambda = Omega = 12 rad/s; the first three flap frequencies.

Truth: the Euler-Bernoulli continuum, computed here by an independent cubic-Hermite finite
element model (consistent mass, exact geometric stiffness of the centrifugal tension; fourth
order) at 120 elements, converged to ~1e-8 (60 elements differ by 1.5e-7, printed). For
L = sqrt(1000) m, where the table's nondimensional values are rad/s exactly, it gives 13.17015,
37.60311, 79.61448 (Bir's table: 13.170, 37.603, 79.615); for the deck's 31.623 m the
frequencies are up to 1e-5 lower (79.61380), and that is the truth used here.
bladecli runs with stiff EA, GA (1e13) so that its Timoshenko element is
Euler-Bernoulli to 1e-8.

Timed: the whole computation of one speed from the blade in memory, median of ``--repeat``
runs, all in this process: for bladecli ``assemble`` (per mesh) + ``modes(count=5,
refine=False)`` (the 5 lowest modes hold the three flap ones; the 1e-7 Newton polish is far
below the errors compared here); for pyBModes ``RotatingBlade.run(n_modes=6)`` on a blade read
once (section properties and mesh in memory), with its default model checks. A second table
times the solve alone for a sweep, where bladecli assembles once per mesh and pyBModes
re-assembles at every speed (it has no other path).

What a user pays (issue 16), the last table: from the deck file on disk to the frequencies, and
the solve alone from the deck in memory, both tools interleaved run by run. bladecli reads
decks/uniform-hingeless.yaml (the same blade) at lambda = 12 and runs `run_modes` as
``blade modes`` does (Newton polish on): ``--elements n`` without the estimate, ``--elements
n --extrapolate`` (the estimate's Richardson value from n and n/2), ``--tol 1e-4`` (the finest
mesh) and ``--tol 1e-4 --extrapolate``; pyBModes the ``RotatingBlade`` constructor on its .bmi
file + ``run(n_modes=6)``, or ``run`` alone on the blade in memory.
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import shutil
import statistics
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path

import _common  # sets the BLAS threads: keep before numpy
import numpy as np

from bladecli.cases.runner import run_modes
from bladecli.deck.load import load_deck
from bladecli.model.assembly import assemble
from bladecli.model.spec import uniform_spec
from bladecli.solvers.eigen import modes
from bladecli.solvers.extrapolate import richardson_weights
from bladecli.verification.hermite import hermite_flap_frequencies

L, MASS, EI_FLAP, EI_LAG, GJ = 31.623, 100.0, 1.0e8, 1.0e9, 1.0e5
OMEGA = 12.0
RPM = OMEGA * 30.0 / np.pi
TARGET = 1.0e-4
LABELS = ("1F", "2F", "3F")


def hermite_reference(elements: int) -> np.ndarray:
    """First three flap frequencies (rad/s) of the continuum by cubic-Hermite elements."""
    return hermite_flap_frequencies(elements, length=L, mass=MASS, ei=EI_FLAP,
                                    omega_rad_s=OMEGA)


def bladecli_spec(elements: int, lumping: str):
    return uniform_spec(length=L, m=MASS, EIy=EI_FLAP, EIz=EI_LAG, GJ=GJ, EA=1e13, GA=1e13,
                        Jx=0.01, elements=elements, lumping=lumping)


def flap_lambda(result) -> np.ndarray:
    return np.array([result.by_label(lab).omega_squared for lab in LABELS])


def bladecli_run(meshes: tuple[int, ...], lumping: str):
    """A callable for one speed (assembly of every mesh + solves) and its frequencies."""
    specs = [bladecli_spec(n, lumping) for n in meshes]
    w = richardson_weights(meshes) if len(meshes) > 1 else np.ones(1)

    def run() -> np.ndarray:
        lam = np.array([flap_lambda(modes(assemble(s), rpm=RPM, count=5, refine=False))
                        for s in specs])
        return np.sqrt(w @ lam)

    models = [assemble(s) for s in specs]

    def solve_only() -> np.ndarray:
        lam = np.array([flap_lambda(modes(m, rpm=RPM, count=5, refine=False)) for m in models])
        return np.sqrt(w @ lam)

    return run, solve_only


BMI = """==========================   Main Input File   ==========================
Wright et al. 1982 / Bir 2009 Table 3a, written by bladecli's benchmark

--------- General parameters ---------------------------------------------------------------------
false     Echo        Echo input file contents to *.echo file if true.
1         beam_type   1: blade, 2: tower (-)
{rpm:.9f} rot_rpm:    rotor speed (rpm)
1.0       rpm_mult:   rotor speed multiplicative factor (-)
{radius}    radius:     blade tip radius (m)
0.0       hub_rad:    hub radius (m)
0.        precone:    built-in precone angle (deg)
0.        bl_thp:     blade pitch setting (deg)
1         hub_conn:   1 = cantilevered root
20        modepr:     number of modes to be printed (-)
t         TabDelim    (true: tab-delimited output tables)
f         mid_node_tw  (false: no mid-node twist outputs)

--------- Blade-tip or tower-top mass properties --------------------------------------------
0.        tip_mass    blade-tip mass (kg)
0.        cm_loc      tip-mass c.m. transverse offset (m)
0.        cm_axial    tip-mass c.m. axial offset (m)
0.        ixx_tip     (kg-m^2)
0.        iyy_tip     (kg-m^2)
0.        izz_tip     (kg-m^2)
0.        ixy_tip     (kg-m^2)
0.        izx_tip     (kg-m^2)
0.        iyz_tip     (kg-m^2)

--------- Distributed-property identifiers --------------------------------------------------------
1         id_mat:     material_type [1: isotropic]
'sec_props.dat' sec_props_file   name of beam section properties file (-)

Property scaling factors..............................
1.0       sec_mass_mult:   mass density multiplier (-)
1.0       flp_iner_mult:   blade flap inertia multiplier (-)
1.0       lag_iner_mult:   blade lag inertia multiplier (-)
1.0       flp_stff_mult:   blade flap bending stiffness multiplier (-)
1.0       edge_stff_mult:  blade lag bending stiffness multiplier (-)
1.0       tor_stff_mult:   torsion stiffness multiplier (-)
1.0       axial_stff_mult: axial stiffness multiplier (-)
1.0       cg_offst_mult:   cg offset multiplier (-)
1.0       sc_offst_mult:   shear center multiplier (-)
1.0       tc_offst_mult:   tension center multiplier (-)

--------- Finite element discretization --------------------------------------------------
{nselt}        nselt:     number of beam elements (-)
Distance of element boundary nodes from blade root (normalized wrt blade length), el_loc()
{el_loc}

END of Main Input File Data *********************************************************************
"""

SEC = """Wright et al. 1982 section properties
2         n_secs:     number of stations at which properties are specified (-)

sec_loc  str_tw  tw_iner   mass_den  flp_iner  edge_iner  flp_stff   edge_stff   tor_stff   axial_stff  cg_offst  sc_offst tc_offst
(-)      (deg)   (deg)     (kg/m)    (kg-m)    (kg-m)     (Nm^2)     (Nm^2)      (Nm^2)     (N)         (m)       (m)      (m)
0.0      0.0     0.0       100.0     1.0e-3    1.0e-3     1.0e8      1.0e9       1.0e5      1.0e10      0.0       0.0      0.0
1.0      0.0     0.0       100.0     1.0e-3    1.0e-3     1.0e8      1.0e9       1.0e5      1.0e10      0.0       0.0      0.0
"""  # noqa: E501


def pybmodes_file(elements: int, folder: Path) -> Path:
    """The pyBModes input (.bmi and its section file) of ``elements`` uniform elements."""
    el_loc = " ".join(f"{v:.6f}" for v in np.linspace(0.0, 1.0, elements + 1))
    path = folder / f"wright_{elements}.bmi"
    path.write_text(BMI.format(rpm=RPM, radius=L, nselt=elements, el_loc=el_loc))
    (folder / "sec_props.dat").write_text(SEC)
    return path


def pybmodes_read(path: Path):
    from pybmodes.models import RotatingBlade

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return RotatingBlade(path)


def pybmodes_solve(blade) -> np.ndarray:
    """pyBModes' first three flap frequencies, rad/s, of a blade in memory."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = blade.run(n_modes=6)
    w = 2.0 * np.pi * np.asarray(r.frequencies)
    flap = [np.linalg.norm(s.flap_disp) > np.linalg.norm(s.lag_disp) for s in r.shapes]
    return w[np.array(flap)][:3]


def pybmodes_run(elements: int, folder: Path):
    """A callable for one pyBModes solve at ``elements`` elements, and the flap frequencies."""
    blade = pybmodes_read(pybmodes_file(elements, folder))
    return lambda: pybmodes_solve(blade)


def wright_deck(folder: Path) -> Path:
    """decks/uniform-hingeless.yaml (the Wright blade) at lambda = Omega = 12 rad/s."""
    text = (Path(__file__).resolve().parents[1] / "decks" / "uniform-hingeless.yaml").read_text(
        encoding="utf-8")
    text, n = re.subn(r"(?m)^(\s+rpm:\s*)[-+0-9.eE]+.*$",
                      rf"\g<1>{RPM!r}  # rev/min, Omega = 12 rad/s (lambda = 12)", text)
    assert n == 1
    path = folder / "wright-lambda12.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def deck_flap(result, extrapolated: bool) -> np.ndarray:
    """The three flap frequencies, rad/s, of a `run_modes` result (or its extrapolation)."""
    out = []
    for lab in LABELS:
        j = next(i for i, m in enumerate(result.modes) if m.label == lab)
        hz = result.accuracy.extrapolated_hz[j] if extrapolated else result.modes[j].frequency_hz
        out.append(2.0 * np.pi * hz)
    return np.array(out)


def user_cases(path: Path, ref: np.ndarray) -> list[tuple[str, float, object]]:
    """``blade modes`` ways to 1e-4 on the deck file: (name, max error, run_modes keywords)."""
    deck = load_deck(path)
    cases = []

    def add(name: str, extrapolated: bool, **kw) -> float:
        err = float(np.abs(deck_flap(run_modes(deck, count=5, **kw), extrapolated) / ref - 1
                           ).max())
        cases.append((name, err, (extrapolated, kw)))
        return err

    for n in (24, 28, 32, 36, 40):  # the coarsest uniform mesh below the target
        if add(f"--elements {n} --no-estimate", False, elements=n) <= TARGET:
            break
    for n in (8, 10, 12, 14, 16, 20):  # even: the half mesh is nested
        if add(f"--elements {n} --extrapolate", True, elements=n, estimate=True) <= TARGET:
            break
    add(f"--tol {TARGET:g}", False, tol=TARGET)
    add(f"--tol {TARGET:g} --extrapolate", True, tol=TARGET)
    add(f"--tol {10 * TARGET:g} --extrapolate", True, tol=10 * TARGET)
    return cases


def user_table(ref: np.ndarray, repeat: int, have_pybmodes: bool, tmp: Path) -> None:
    """What a user pays: deck file -> frequencies and the solve alone, interleaved."""
    path = wright_deck(tmp)
    deck = load_deck(path)
    cases = [c for c in user_cases(path, ref) if c[1] <= TARGET]
    fns: dict[str, Callable[[], object]] = {}
    for name, _, (_, kw) in cases:
        fns[f"{name}|file"] = lambda kw=kw: run_modes(load_deck(path), count=5, **kw)
        fns[f"{name}|solve"] = lambda kw=kw: run_modes(deck, count=5, **kw)
    fns["read|file"] = lambda: load_deck(path)
    pyb_name = None
    if have_pybmodes:
        for n in (10, 11, 12, 13, 14):
            p_path = pybmodes_file(n, tmp)
            blade = pybmodes_read(p_path)
            err = float(np.abs(pybmodes_solve(blade) / ref - 1).max())
            if err <= TARGET:
                pyb_name = f"pyBModes, {n} elements"
                cases.append((pyb_name, err, None))
                fns[f"{pyb_name}|file"] = lambda p=p_path: pybmodes_solve(pybmodes_read(p))
                fns[f"{pyb_name}|solve"] = lambda b=blade: pybmodes_solve(b)
                fns["pyread|file"] = lambda p=p_path: pybmodes_read(p)
                break
    times = _common.interleaved_times(fns, repeat, cpu=True)
    med = {k: statistics.median(times[k]) for k in fns}
    cpu = {k: statistics.median(times[f"{k} cpu"]) for k in fns}
    print(f"## what a user pays: deck file -> frequencies, and the solve alone (interleaved, "
          f"median of {repeat}; conditions: {_common.conditions()})")
    print(f"reading the deck: bladecli load_deck {1e3 * med['read|file']:.2f} ms" + (
        f", pyBModes RotatingBlade(.bmi) {1e3 * med['pyread|file']:.2f} ms" if pyb_name else ""))
    for clock, t in (("wall clock", med), ("processor time", cpu)):
        rows = []
        for name, err, _ in cases:
            f, s_ = t[f"{name}|file"], t[f"{name}|solve"]
            ratio = ("", "") if pyb_name is None else (
                f"{t[f'{pyb_name}|file'] / f:.2f}x", f"{t[f'{pyb_name}|solve'] / s_:.2f}x")
            rows.append((name if name.startswith("pyBModes") else f"bladecli {name}",
                         f"{err:.1e}", f"{1e3 * f:.2f}", f"{1e3 * s_:.2f}", *ratio))
        print(f"\n{clock}:\n")
        print(_common.table(("way", "max err", "file ms", "solve ms", "pyBModes / it, file",
                             "pyBModes / it, solve"), rows))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15, help="timed runs of each (median)")
    args = parser.parse_args()
    ref60, ref = hermite_reference(60), hermite_reference(120)
    print("# Work-precision: Wright et al. rotating cantilever, lambda = 12, flap 1-3")
    print(f"conditions: {_common.conditions()}; median of {args.repeat} runs")
    print(f"truth (cubic Hermite, 120 elements): {', '.join(f'{v:.7f}' for v in ref)} rad/s; "
          f"60 elements differ by {np.abs(ref60 / ref - 1).max():.1e}")
    print()

    families: list[tuple[str, list[tuple[int, ...]], str]] = [
        ("bladecli, finite-volume", [(n,) for n in (4, 6, 8, 12, 16, 24, 32, 48)], "finite-volume"),
        ("bladecli, Simpson", [(n,) for n in (4, 6, 8, 12, 16, 24, 32, 48)], "simpson"),
        ("bladecli, finite-volume, Richardson n, 2n",
         [(n, 2 * n) for n in (3, 4, 5, 6, 7, 8, 10, 12)], "finite-volume"),
        ("bladecli, Simpson, Richardson n, 2n",
         [(n, 2 * n) for n in (4, 5, 6, 7, 8, 10, 12)], "simpson"),
        ("bladecli, finite-volume, Richardson n, n+1, n+2",
         [(n, n + 1, n + 2) for n in (2, 3, 4, 5, 6, 8)], "finite-volume"),
    ]
    rows = []
    best: dict[str, tuple[float, str, float]] = {}
    sweep_rows = []
    for name, meshes_list, lumping in families:
        for meshes in meshes_list:
            run, solve_only = bladecli_run(meshes, lumping)
            freq = run()
            err = np.abs(freq / ref - 1.0)
            t = _common.median_time(run, args.repeat)
            ts = _common.median_time(solve_only, args.repeat)
            label = "+".join(map(str, meshes))
            rows.append((name, label, *(f"{e:.1e}" for e in err), f"{err.max():.1e}",
                         f"{1e3 * t:.2f}"))
            sweep_rows.append((name, label, err.max(), t, ts))
            if err.max() <= TARGET and (name not in best or t < best[name][0]):
                best[name] = (t, label, float(err.max()))

    have_pybmodes = importlib.util.find_spec("pybmodes") is not None
    pyb_sweep = []
    if have_pybmodes:
        import pybmodes

        name = f"pyBModes {pybmodes.__version__}"
        with tempfile.TemporaryDirectory() as tmp:
            for n in (6, 8, 10, 11, 12, 13, 14, 16, 20, 30, 40):
                run = pybmodes_run(n, Path(tmp))
                freq = run()
                err = np.abs(freq / ref - 1.0)
                t = _common.median_time(run, args.repeat)
                rows.append((name, str(n), *(f"{e:.1e}" for e in err), f"{err.max():.1e}",
                             f"{1e3 * t:.2f}"))
                pyb_sweep.append((n, err.max(), t))
                if err.max() <= TARGET and (name not in best or t < best[name][0]):
                    best[name] = (t, str(n), float(err.max()))
    print(_common.table(("tool", "elements", "err 1F", "err 2F", "err 3F", "max err",
                         "time ms"), rows))
    print()
    if not have_pybmodes:
        print("pyBModes is not installed: its rows are skipped (pip install pybmodes==1.19.1 "
              "to compare in the same run).")
    exe = shutil.which("bmodes") or shutil.which("BModes") or shutil.which("bmodes.exe")
    print("NREL BModes executable: " + (f"found at {exe} but not driven by this script"
                                        if exe else "not on PATH, skipped."))
    print()
    print(f"## time to reach {TARGET:.0e} relative error on all three flap frequencies "
          "(one speed, from the blade in memory)")
    trows = [(k, v[1], f"{v[2]:.1e}", f"{1e3 * v[0]:.2f}") for k, v in best.items()]
    print(_common.table(("tool", "elements", "max err", "time ms"), trows))
    pyb = next((v for k, v in best.items() if k.startswith("pyBModes")), None)
    if pyb is not None:
        print()
        for k, v in best.items():
            if not k.startswith("pyBModes"):
                print(f"pyBModes / {k}: {pyb[0] / v[0]:.2f}x")
    print()
    print("## a sweep: solve only, each mesh assembled once (pyBModes re-assembles per speed)")
    srows = []
    for name, label, e, t, ts in sweep_rows:
        if e <= TARGET:
            srows.append((name, label, f"{e:.1e}", f"{1e3 * t:.2f}", f"{1e3 * ts:.2f}"))
    print(_common.table(("tool", "elements", "max err", "one speed ms", "per sweep speed ms"),
                        srows[:12]))
    print()
    with tempfile.TemporaryDirectory() as tmp:
        user_table(ref, args.repeat, have_pybmodes, Path(tmp))


if __name__ == "__main__":
    main()
