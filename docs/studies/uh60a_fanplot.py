"""UH-60A fan plot against Bowen-Davies' digitized one; the EI check.

Run from the repository root (writes docs/img/uh60a-fanplot.png, prints the tables of
docs/reference-rotorcraft.md)::

    python docs/studies/uh60a_fanplot.py            # EI check, fan-plot table, figure

The model is the shipped deck decks/reference/uh60a.yaml as rotorcraft.py builds it; the
digitized curves are tests/data/uh60a/ (fanplot_uh60a_bowen-davies-PhD.txt at 0, 0.1, ..., 1 of
the nominal speed; Fanplot_Bowen_Davies_Diss.csv, the digitized points, for the figure).
"""

from __future__ import annotations

import importlib.util
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from bladecli.cases.runner import run_modes  # noqa: E402
from bladecli.deck.schema import Deck  # noqa: E402

CURVES = (("l1", "1L", "Lag 1"), ("f1", "1F", "Flap 1"), ("f2", "2F", "Flap 2"),
          ("f3", "3F", "Flap 3"), ("t1", "1T", "Torsion 1"))
"""Digitized curve, the model label of its kind, name. Bowen-Davies' Flap 1 is the rigid flap
(the model's 1F). The model mode compared with a curve is the one of the same rank
(`fan_table`); where its label differs (veering pairs share their character) the table says so."""


def rotorcraft() -> Any:
    """decks/reference/rotorcraft.py as a module."""
    spec = importlib.util.spec_from_file_location("rotorcraft", ROOT / "decks" / "reference"
                                                  / "rotorcraft.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def frequencies(deck: Deck, rpm: float, count: int = 12) -> dict[str, float]:
    """Hz by label at one speed (no error estimate)."""
    result = run_modes(deck, rpm=rpm, count=count)
    return {m.label: m.frequency_hz for m in result.modes}


def deck_of(data: dict[str, Any]) -> Deck:
    return Deck.model_validate(data)


def ei_check(rc: Any) -> list[tuple[str, float, float, float]]:
    """Non-rotating elastic flap modes 2F, 3F of the Davis and the Dymore EI against f2, f3."""
    fan = rc.fanplot_table()
    davis = frequencies(deck_of(rc.uh60a(ei_scale=1.0)[0]), 0.0)  # as transcribed
    dymore = frequencies(deck_of(rc.uh60a()[0]), 0.0)  # the shipped deck: Dymore's EI
    return [(label, float(fan[curve][0]), davis[label], dymore[label])
            for curve, label in (("f2", "2F"), ("f3", "3F"))]


def curve_order(fan: dict[str, np.ndarray]) -> list[str]:
    """The digitized curves lowest first. They never cross (the same order at every tabulated
    speed), so the k-th is compared with the model's k-th lowest mode.

    Raises:
        ValueError: two curves change places between speeds.
    """
    names = [n for n in fan if n != "x"]
    orders = {tuple(sorted(names, key=lambda n: fan[n][i])) for i in range(len(fan["x"]))}
    if len(orders) != 1:
        raise ValueError(f"the digitized curves cross: {sorted(orders)}")
    return list(orders.pop())


def ranked_modes(deck: Deck, rpm: float, count: int) -> list[tuple[float, str]]:
    """(Hz, label) of the ``count`` lowest modes, lowest first."""
    modes = sorted(run_modes(deck, rpm=rpm, count=count + 3).modes,
                   key=lambda m: m.frequency_hz)
    return [(m.frequency_hz, m.label) for m in modes[:count]]


def fan_table(rc: Any, ratios: Sequence[float] | None = None,
              ) -> tuple[np.ndarray, dict[str, np.ndarray], dict[str, list[str]],
                         dict[str, np.ndarray]]:
    """Model and digitized Hz at the tabulated speed ratios (or those of ``ratios``, which
    must be tabulated), by curve name: the model's k-th lowest mode against the k-th lowest
    digitized curve (`curve_order`), with the model mode's label (largest kinetic energy)."""
    fan = rc.fanplot_table()
    order = curve_order(fan)
    deck = deck_of(rc.uh60a()[0])
    rows = (range(len(fan["x"])) if ratios is None else
            [int(np.flatnonzero(np.isclose(fan["x"], r))[0]) for r in ratios])
    x = fan["x"][list(rows)]
    model: dict[str, list[float]] = {c: [] for c in order}
    labels: dict[str, list[str]] = {c: [] for c in order}
    for ratio in x:
        for curve, (hz, label) in zip(order, ranked_modes(deck, ratio * rc.UH60A_RPM,
                                                          len(order)), strict=True):
            model[curve].append(hz)
            labels[curve].append(label)
    return (x, {c: np.array(v) for c, v in model.items()}, labels,
            {c: fan[c][list(rows)] for c in order})


def figure(rc: Any, path: Path) -> None:
    """Both sets of curves: digitized points and the model's curves (21 speeds)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    deck = deck_of(rc.uh60a()[0])
    ratios = np.linspace(0.0, 1.0, 21)
    solved = [run_modes(deck, rpm=r * rc.UH60A_RPM, count=12) for r in ratios]
    points = rc.fanplot_points()
    fig, ax = plt.subplots(figsize=(8, 6), dpi=110)
    colours = {"l": "tab:green", "f": "tab:blue", "t": "tab:red"}
    for curve, pts in points.items():
        ax.plot(pts[:, 0], pts[:, 1], ".", ms=3, color=colours[curve[0]], alpha=0.6)
    kinds = {"lag": "tab:green", "flap": "tab:blue", "torsion": "tab:red", "axial": "k"}
    # the k-th lowest mode at every speed: veering curves do not cross; the markers give each
    # point's kind (largest kinetic energy), so a curve changing colour is a veering pair
    count = min(len(s.modes) for s in solved)
    for k in range(count):
        f = np.array([s.modes[k].frequency_hz for s in solved])
        if f.min() > 36:
            continue
        ax.plot(ratios, f, "-", color="0.35", lw=1.0)
        ax.scatter(ratios, f, s=14, c=[kinds[s.modes[k].kind] for s in solved], zorder=3)
        if f[-1] < 36:
            ax.annotate(solved[-1].modes[k].label, (ratios[-1], f[-1]), xytext=(4, 0),
                        textcoords="offset points", fontsize=8, va="center")
    for n in range(1, 9):
        ax.plot(ratios, n * ratios * rc.UH60A_RPM / 60.0, ":", color="0.6", lw=0.8)
    ax.plot([], [], ".", color="0.3", ms=3,
            label="Bowen-Davies 2015, Fig. 3.13, digitized (colour: the digitizer's name)")
    ax.plot([], [], "o-", color="0.35", ms=4,
            label="bladecli, decks/reference/uh60a.yaml (colour: kind of each mode)")
    ax.set_xlim(0, 1.08)
    ax.set_ylim(0, 36)
    ax.set_xlabel("rotor speed / nominal (258 rev/min)")
    ax.set_ylabel("frequency, Hz")
    ax.set_title("UH-60A blade: fan plot (green lag, blue flap, red torsion; dotted n/rev)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)


def main(argv: list[str]) -> int:
    rc = rotorcraft()
    del argv
    print("| mode | digitized, Hz | Davis EI, Hz | diff | Dymore EI, Hz | diff |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, ref, davis, dymore in ei_check(rc):
        print(f"| {label} | {ref:.3f} | {davis:.3f} | {100 * (davis / ref - 1):+.1f}% | "
              f"{dymore:.3f} | {100 * (dymore / ref - 1):+.1f}% |")
    x, model, labels, digitized = fan_table(rc)
    print()
    print("| speed | " + " | ".join(f"{name} digitized / model, Hz (diff)"
                                     for _, _, name in CURVES) + " |")
    print("| --- |" + " --- |" * len(CURVES))
    for i, ratio in enumerate(x):
        cells = []
        for curve, label, _ in CURVES:
            ref, val = digitized[curve][i], model[curve][i]
            other = ("" if labels[curve][i] == label or val == 0.0  # rigid: free hinges
                     else f", its {labels[curve][i]}")
            cells.append(f"{ref:.3f} / {val:.3f} ({100 * (val / ref - 1):+.1f}%{other})")
        print(f"| {ratio:.1f} | " + " | ".join(cells) + " |")
    print()
    ev = rc.uh60a_datum_evidence(rc.uh60a_data())
    print("Datums: " + ", ".join(f"{k} {v:g}" for k, v in ev.items()))
    figure(rc, ROOT / "docs" / "img" / "uh60a-fanplot.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
