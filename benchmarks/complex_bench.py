"""Benchmark: complex modes with Coriolis forces and damping (issue 15), against normal modes.

Run: ``python benchmarks/complex_bench.py [--repeat N] [--elements N] [--points N]``

Cases, all measured in one run, single-threaded BLAS (`_common`), median of ``--repeat``:

1. One solve, 10 modes: the Wright blade (lambda = 12, EA = GA = 1e9 N) at 200 elements,
   `solvers.complex_modes.complex_modes` with Coriolis forces and structural damping (refined,
   as ``blade modes``), against `solvers.eigen.modes` on the same model. Goal (issue 15): ratio
   under 3. The unrefined solve (as a fan-plot sweep uses) is listed too.
2. Complex fan plot: the same blade, 101 speeds 0-12 rad/s, 10 tracked modes, against the
   normal-mode fan plot. Goal (issue 15): under 10 s. The sweep's solver is
   `solvers.complex_sweep.ComplexSweep` (ARPACK at the first speed, continuation after, as
   ``blade fanplot`` runs it); the per-speed ARPACK solve it replaced is timed beside it.
"""

from __future__ import annotations

import argparse
import dataclasses

import _common
import numpy as np

from bladecli.model.assembly import assemble
from bladecli.model.quadratic import straight_quadratic
from bladecli.model.spec import uniform_spec
from bladecli.solvers.complex_modes import complex_modes
from bladecli.solvers.complex_sweep import ComplexSweep
from bladecli.solvers.eigen import modes
from bladecli.solvers.sweep import fan_plot
from bladecli.units import rad_s_to_rpm


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--elements", type=int, default=200)
    parser.add_argument("--points", type=int, default=101)
    args = parser.parse_args()
    print(_common.conditions())

    rpm = rad_s_to_rpm(12.0)
    spec = dataclasses.replace(
        uniform_spec(length=31.623, m=100.0, EIy=1.0e8, EIz=1.0e9, GJ=1.0e5, EA=1e9, GA=1e9,
                     Jx=0.01, elements=args.elements, rpm=rpm),
        coriolis=True, damping_mu=(1e-4,) * 6)
    model = assemble(spec)
    qm = straight_quadratic(model)
    t_n = _common.median_time(lambda: modes(model, count=10), args.repeat)
    t_c = _common.median_time(lambda: complex_modes(qm, count=10), args.repeat)
    t_u = _common.median_time(lambda: complex_modes(qm, count=10, refine=False), args.repeat)
    t_nu = _common.median_time(lambda: modes(model, count=10, refine=False), args.repeat)
    rows = [
        (f"10 modes, {args.elements} elements ({model.n_dof} DOFs), refined",
         f"{t_n * 1e3:.1f}", f"{t_c * 1e3:.1f}", f"{t_c / t_n:.2f}", "< 3"),
        ("the same, unrefined (fan-plot sweeps)", f"{t_nu * 1e3:.1f}", f"{t_u * 1e3:.1f}",
         f"{t_u / t_nu:.2f}", ""),
    ]
    speeds = np.linspace(0.0, rpm, args.points)
    t_fn = _common.median_time(lambda: fan_plot(model, speeds, count=10), 1, warmup=0)
    t_fc = _common.median_time(
        lambda: fan_plot(model, speeds, count=10, modes_at=ComplexSweep(lambda r: qm)),
        1, warmup=0)
    t_fa = _common.median_time(
        lambda: fan_plot(model, speeds, count=10,
                         modes_at=lambda r, k: complex_modes(qm, rpm=r, count=k, refine=False)),
        1, warmup=0)
    rows.append((f"fan plot, {args.points} speeds, 10 modes, {args.elements} elements",
                 f"{t_fn:.2f} s", f"{t_fc:.2f} s", f"{t_fc / t_fn:.2f}", "< 10 s"))
    rows.append(("the same, ARPACK at every speed (before)", f"{t_fn:.2f} s", f"{t_fa:.2f} s",
                 f"{t_fa / t_fn:.2f}", ""))
    print(_common.table(("case", "normal modes, ms", "complex modes, ms", "ratio", "goal"),
                        rows))


if __name__ == "__main__":
    main()
