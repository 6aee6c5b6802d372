"""Benchmark: reading a deck (issue 16), the three YAML readers of bladecli/textio.py side by side.

Run: ``python benchmarks/deck_reading_bench.py [--repeat N] [--against SRC]``

Timed: ``load_deck`` (read, decode and check the file, parse the YAML, validate the schema) of
the shipped decks, in this process, median and minimum of ``--repeat`` calls after one untimed
call, the readers interleaved call by call so that a change of the machine's load hits them
alike; the wall time and, in a second table, the processor time of the process (which leaves
out the waits of a machine with more runnable processes than cores):

* ``libyaml``: the default, libyaml composes and the bounds are checked on the node graph;
* ``events``: libyaml's events composed in Python (bladecli's reader before issue 16, and its
  reader today of files over `bladecli.textio.C_COMPOSE_MAX_CHARS` characters);
* ``python``: PyYAML without libyaml (its pure Python scanner), in a child process that hides
  libyaml from PyYAML, the same loop;
* ``--against SRC``: ``load_deck`` of another bladecli source tree (e.g. a checkout of the
  commit before), in a child process, the same loop.

Beside them ``CSafeLoader``: ``yaml.load(text, Loader=yaml.CSafeLoader)`` of the decoded text,
PyYAML's fastest safe loader, without bladecli's checks (duplicate keys, bounds, floats such
as ``1e5``) nor the schema validation; the last column, bladecli's reader over it, is the
measure that does not depend on how fast the machine is at the time (on the shared benchmark
machine the same call took from 10 to 19 ms within an hour).

Goal of issue 16: a 60-row deck (decks/reference/iea22.yaml, the IEA 22 MW BModes deck, 59
rows) reads in under 10 ms.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

import _common

ROOT = Path(__file__).resolve().parents[1]
DECKS = (
    "decks/reference/iea22.yaml",
    "decks/reference/nrel5mw-bmodes.yaml",
    "decks/reference/iea15.yaml",
    "decks/paper-table1.yaml",
)
GOAL_S = 0.010
GOAL_DECK = DECKS[0]

CHILD = """
import json, sys
if {pure!r}:
    sys.modules["yaml._yaml"] = None  # PyYAML without libyaml
sys.path.insert(0, {src!r})
sys.path.insert(0, {bench!r})
import bladecli
assert bladecli.__file__.startswith({src!r}), bladecli.__file__
from deck_reading_bench import timings
print(json.dumps(timings({decks!r}, {repeat!r}, ["default"])))
"""


def timings(decks: list[str], repeat: int, readers: list[str]) -> dict[str, dict[str, list]]:
    """{reader: {deck: sorted times, s}} of ``load_deck``, the readers interleaved.

    Readers: ``default`` (this tree's reader as it is), ``libyaml``, ``events`` and
    ``CSafeLoader`` (see the module docstring).
    """
    import yaml

    from bladecli import textio
    from bladecli.deck.load import load_deck

    def reader(name: str, path: Path):
        if name == "CSafeLoader":
            text = path.read_text(encoding="utf-8")
            return lambda: yaml.load(text, Loader=yaml.CSafeLoader)

        def run() -> None:
            before = getattr(textio, "C_COMPOSE", None)
            if name != "default":
                textio.C_COMPOSE = name == "libyaml"
            try:
                load_deck(path)
            finally:
                if before is not None:
                    textio.C_COMPOSE = before

        return run

    out: dict[str, dict[str, list]] = {}
    for deck in decks:
        times = _common.interleaved_times({name: reader(name, ROOT / deck) for name in readers},
                                          repeat, cpu=True)
        for name, t in times.items():
            out.setdefault(name, {})[deck] = t
    return out


def child(decks: list[str], repeat: int, src: Path, pure: bool) -> dict[str, list]:
    """`timings` of the ``default`` reader in a child process (``pure``: without libyaml)."""
    code = CHILD.format(pure=pure, src=str(src), bench=str(Path(__file__).parent),
                        decks=decks, repeat=repeat)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True, cwd=src, env=env)
    return json.loads(result.stdout)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30)
    parser.add_argument("--against", type=Path, default=None,
                        help="another bladecli source tree to time the same way")
    args = parser.parse_args()
    decks = list(DECKS)
    print(f"deck reading, {_common.conditions()}, median (min) of {args.repeat} calls, ms\n")
    results = timings(decks, args.repeat, ["libyaml", "events", "CSafeLoader"])
    for name, src, pure in (("python", ROOT, True), ("against", args.against, False)):
        if src is not None:
            times = child(decks, args.repeat, src.resolve(), pure=pure)
            results[name], results[f"{name} cpu"] = times["default"], times["default cpu"]
    names = ["libyaml", "events", "python", *(["against"] if args.against else []),
             "CSafeLoader"]
    rows = []
    for deck in decks:
        rows_of = (ROOT / deck).read_text(encoding="utf-8").count("\n  - span:")
        cells = [deck, str(rows_of)]
        for name in names:
            t = results[name][deck]
            cells.append(f"{statistics.median(t) * 1e3:.2f} ({t[0] * 1e3:.2f})")
        base = statistics.median(results["libyaml"][deck])
        for name in ("events", "python", *(["against"] if args.against else [])):
            cells.append(f"{statistics.median(results[name][deck]) / base:.1f}x")
        cells.append(f"{base / statistics.median(results['CSafeLoader'][deck]):.2f}")
        rows.append(cells)
    ratios = ["events / libyaml", "python / libyaml",
              *(["against / libyaml"] if args.against else []), "libyaml / CSafeLoader"]
    print(_common.table(["deck", "rows", *names, *ratios], rows))
    print("\nprocessor time of this process, median (min), ms:\n")
    cpu_rows = [[deck, *(f"{statistics.median(results[f'{n} cpu'][deck]) * 1e3:.2f} "
                         f"({results[f'{n} cpu'][deck][0] * 1e3:.2f})" for n in names)]
                for deck in decks]
    print(_common.table(["deck", *names], cpu_rows))
    for what in ("", " cpu"):
        best = statistics.median(results["libyaml" + what][GOAL_DECK])
        verdict = "met" if best < GOAL_S else "NOT met"
        print(f"\ngoal: {GOAL_DECK} in under {GOAL_S * 1e3:.0f} ms: {best * 1e3:.2f} ms "
              f"({'processor' if what else 'wall'} time, median), {verdict}")
    print(f"after the run: {_common.conditions()}")


if __name__ == "__main__":
    main()
