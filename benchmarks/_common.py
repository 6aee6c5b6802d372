"""Shared helpers of the speed benchmarks (issue 9): thread setting, timing, tables.

Import this module before numpy: it makes the BLAS single-threaded unless the caller has set
the thread variables. On a shared machine a multithreaded BLAS makes every dense solve erratic
(measured on the 2-core benchmark machine under load: pyBModes at 20 elements 6.6 ms with one
thread, from 0.3 s to 1.2 s with two), and both tools of a comparison get the same setting.
"""

from __future__ import annotations

import os

THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
for _name in THREAD_VARIABLES:
    os.environ.setdefault(_name, "1")

import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable, Sequence  # noqa: E402


def conditions() -> str:
    """One line on the machine and the BLAS threads, for the head of every table."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    threads = os.environ.get("OPENBLAS_NUM_THREADS")
    return (f"{os.cpu_count()} CPUs, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, "
            f"BLAS threads {threads}")


def median_time(fn: Callable[[], object], repeat: int, *, warmup: int = 1) -> float:
    """Median wall time of ``repeat`` calls, s (after ``warmup`` untimed calls)."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def interleaved_times(calls: dict[str, Callable[[], object]], repeat: int, *,
                      cpu: bool = False) -> dict[str, list[float]]:
    """Sorted wall times of every call, s: one untimed call each, then the calls in turn
    ``repeat`` times, so that a change of the machine's load hits them alike. With ``cpu``,
    also the processor time of this process, under ``"<name> cpu"`` (on a machine with more
    runnable processes than cores the wall time includes the waits, the processor time not)."""
    for call in calls.values():
        call()
    times: dict[str, list[float]] = {name: [] for name in calls}
    cpu_times: dict[str, list[float]] = {f"{name} cpu": [] for name in calls}
    for _ in range(repeat):
        for name, call in calls.items():
            c0, t0 = time.process_time(), time.perf_counter()
            call()
            times[name].append(time.perf_counter() - t0)
            cpu_times[f"{name} cpu"].append(time.process_time() - c0)
    out = {name: sorted(t) for name, t in times.items()}
    if cpu:
        out.update({name: sorted(t) for name, t in cpu_times.items()})
    return out


def table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A Markdown table (right-aligned numbers)."""
    cells = [[str(c) for c in row] for row in rows]
    widths = [max(len(h), *(len(r[i]) for r in cells)) if cells else len(h)
              for i, h in enumerate(headers)]
    line = "| " + " | ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)) + " |"
    rule = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    body = ["| " + " | ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) + " |"
            for r in cells]
    return "\n".join([line, rule, *body])
