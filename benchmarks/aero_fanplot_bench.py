"""Benchmark: the aeroelastic fan plot (issue 25) against the complex fan plot without air.

Run: ``python benchmarks/aero_fanplot_bench.py [--repeat N] [--points N] [--elements N]
[--count N] [--no-wind]``

Cases, all measured in one run, single-threaded BLAS (`_common`), interleaved, best of
``--repeat`` (on a shared machine the best run is the least disturbed one):

1. Hover: decks/hover-articulated.yaml at 40 elements, 101 rotor speeds 0-280 rpm, 10 tracked
   modes, Coriolis forces on. The aeroelastic fan plot (`cases.fanplot.run_fanplot` as
   ``blade fanplot --aero --coriolis`` runs it: the loaded steady state, the momentum inflow
   and the strips' Ca and Ka at every speed) against the complex fan plot of the same deck and
   mesh without air (``--no-aero --coriolis``: the straight blade, one quadratic model, the
   continuation sweep). Goal (issue 25): ratio under 3. A third row times the deck without air
   but with ``physics.steady_state: nonlinear`` (a steady state per speed, as the air needs),
   to split the ratio into the steady state's share and the air's.
2. Wind (unless ``--no-wind``): decks/reference/nrel5mw-aero.yaml at 40 elements,
   ``blade fanplot --wind`` over 101 wind speeds 3-25 m/s (`cases.windfan.run_wind_fanplot`:
   steady state, BEM and polished complex modes at every wind speed) against the complex fan
   plot without air over 101 rotor speeds spanning the schedule's (the same number of solves
   of the same mesh).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import _common
import numpy as np

from bladecli.cases.fanplot import run_fanplot
from bladecli.cases.windfan import run_wind_fanplot, schedule_at
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.deck.schema import Deck

DECKS = Path(__file__).resolve().parents[1] / "decks"
HOVER = DECKS / "hover-articulated.yaml"
WIND = DECKS / "reference" / "nrel5mw-aero.yaml"
GOAL = 3.0


def without_air(deck: Deck, steady_state: str | None = None) -> Deck:
    """The deck in vacuum (``--no-aero``), optionally with another physics.steady_state."""
    update: dict[str, object] = {"aerodynamics": "none"}
    if steady_state is not None:
        update["steady_state"] = steady_state
    return deck.model_copy(update={"physics": deck.physics.model_copy(update=update),
                                   "aero": None})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="timed runs of each (best kept)")
    parser.add_argument("--points", type=int, default=101, help="speeds of every fan plot")
    parser.add_argument("--elements", type=int, default=40)
    parser.add_argument("--count", type=int, default=10, help="tracked modes")
    parser.add_argument("--no-wind", action="store_true", help="the hover case only")
    args = parser.parse_args()
    print(_common.conditions())
    n, k = args.elements, args.count

    hover = load_deck(HOVER)
    rpm = np.linspace(0.0, 280.0, args.points)
    calls = {
        "hover, air": lambda: run_fanplot(hover, rpm, count=k, elements=n, coriolis=True),
        "hover, no air": lambda: run_fanplot(without_air(hover), rpm, count=k, elements=n,
                                             coriolis=True),
        "hover, no air, nonlinear": lambda: run_fanplot(
            without_air(hover, "nonlinear"), rpm, count=k, elements=n, coriolis=True),
    }
    if not args.no_wind:
        wind = load_deck(WIND)
        speeds = np.linspace(3.0, 25.0, args.points)
        sched, _ = schedule_at(to_spec(wind, elements=n), speeds)
        wind_rpm = np.linspace(float(sched.min()), float(sched.max()), args.points)
        calls["wind, air"] = lambda: run_wind_fanplot(wind, speeds, count=k, elements=n,
                                                      coriolis=True)
        calls["wind, no air"] = lambda: run_fanplot(without_air(wind), wind_rpm, count=k,
                                                    elements=n, coriolis=True)
    times = _common.interleaved_times(calls, args.repeat, cpu=True)
    best = {name: t[0] for name, t in times.items()}

    def row(case: str, air: str, base: str, goal: str) -> tuple[str, ...]:
        return (case, f"{best[base]:.2f}", f"{best[air]:.2f}", f"{best[air] / best[base]:.2f}",
                f"{best[air + ' cpu'] / best[base + ' cpu']:.2f}", goal)

    rows = [
        row(f"hover, {args.points} speeds 0-280 rpm, {k} modes, {n} elements", "hover, air",
            "hover, no air", f"< {GOAL:g}"),
        row("the same against the nonlinear steady state without air", "hover, air",
            "hover, no air, nonlinear", ""),
        row("nonlinear steady state without air against the straight blade",
            "hover, no air, nonlinear", "hover, no air", ""),
    ]
    if not args.no_wind:
        rows.append(row(f"wind, {args.points} wind speeds 3-25 m/s against {args.points} "
                        f"speeds {wind_rpm[0]:.3g}-{wind_rpm[-1]:.3g} rpm, {k} modes, "
                        f"{n} elements", "wind, air", "wind, no air", ""))
    print(f"best of {args.repeat}, interleaved; ratio of wall times and of processor times")
    print(_common.table(("case", "without, s", "with, s", "ratio", "cpu ratio", "goal"), rows))


if __name__ == "__main__":
    main()
