"""Reference-turbine gallery against pyBModes: the tables of docs/reference-turbines.md.

Runs bladecli (this checkout) and pyBModes 1.19.1 in the same process, from a separate virtual
environment that has pyBModes installed (it is never a dependency of bladecli):

    python -m venv /work/venv-bench && /work/venv-bench/bin/pip install pybmodes==1.19.1 \\
        numpy scipy pyyaml typer pydantic rich matplotlib
    PYTHONPATH=. /work/venv-bench/bin/python benchmarks/reference_turbines.py > tables.md

Tables (Markdown on stdout):

1. per gallery blade, the first eight frequencies: bladecli at the deck's mesh and at 40, 80,
   160, 320 elements (the 320-element answer with |f320 - f160| as its error estimate and the
   observed order log2(|f80 - f160| / |f160 - f320|)), coned and radial; pyBModes at the mesh
   it ships (the BModes deck's nselt, ElastoDyn's NBlInpSt - 1, windIO's n_span) and refined
   (161 and 321 nodes). pyBModes 1.19.1 reads the precone and does not use it (no occurrence in
   pybmodes/fem or models/_pipeline.py): its frequencies are those of the radial blade, so the
   converged comparison is made with bladecli's radial blade;
2. the ElastoDyn mode-shape polynomials of the three reference ElastoDyn decks: the
   coefficients the files ship (pyBModes' regenerated ones), those pyBModes regenerates now,
   and those `blade export elastodyn` fits, each as the RMS of (polynomial - shape) over the
   nodes of a tip-normalised mode shape, the measure of pyBModes' validation_report.txt;
3. the IEA-15 blade through its ElastoDyn deck and its windIO 2.1.1 file, split into the
   difference of the data and the physics the ElastoDyn beam lacks.
"""

from __future__ import annotations

import copy
import sys
import warnings
from pathlib import Path

import _common
import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from typing import Any  # noqa: E402

from bladecli.cases.runner import run_modes  # noqa: E402
from bladecli.deck.load import load_deck  # noqa: E402
from bladecli.deck.schema import Deck  # noqa: E402
from bladecli.interop import elastodyn as ed  # noqa: E402
from bladecli.interop.elastodyn_input import elastodyn_to_deck, read_input  # noqa: E402
from bladecli.interop.windio import windio_to_deck  # noqa: E402

GALLERY = ROOT / "decks" / "reference"
DATA = ROOT / "tests" / "data"
ED_DECKS = {
    "nrel5mw": DATA / "elastodyn/reference/nrel5mw_land/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat",
    "iea34": DATA / "elastodyn/reference/iea34_land/IEA-3.4-130-RWT_ElastoDyn.dat",
    "iea15-elastodyn": DATA
    / "elastodyn/reference/iea15mw_umainesemi/IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat",
}
WINDIO = DATA / "windio/reference/IEA-15-240-RWT.yaml"
# gallery deck -> how pyBModes reads the same source
PYB_SOURCE = {
    "nrel5mw": ("elastodyn", ED_DECKS["nrel5mw"]),
    "nrel5mw-bmodes": ("bmi", DATA / "bmodes/reference/01_nrel5mw_land_blade.bmi"),
    "iea34": ("elastodyn", ED_DECKS["iea34"]),
    "iea10": ("bmi", DATA / "bmodes/reference/04_iea10_monopile_blade.bmi"),
    "iea15": ("windio", WINDIO),
    "iea22": ("bmi", DATA / "bmodes/reference/06_iea22_monopile_blade.bmi"),
}
MESHES = (40, 80, 160, 320)
COUNT = 8


def _radial(deck: Deck) -> Deck:
    return deck.model_copy(update={"rotor": deck.rotor.model_copy(update={"precone": 0.0})})


def bladecli_frequencies(deck: Deck, elements: int | None) -> tuple[np.ndarray, list[str], int]:
    """Frequencies, labels and element count; ``elements`` None: the deck's mesh (auto)."""
    result = run_modes(deck, count=COUNT, elements=elements)
    return result.frequencies_hz, [m.label for m in result.modes], result.elements


def pybmodes_model(kind: str, path: Path, rpm: float, nodes: int | None):
    from pybmodes.models import RotatingBlade

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if kind in ("bmi", "elastodyn"):
            blade = (RotatingBlade(path, n_nodes=nodes) if kind == "bmi" else
                     RotatingBlade.from_elastodyn(path, elastodyn_compatible=False,
                                                  n_nodes=nodes))
            # the file's speed is a simulation's initial one (BModes rot_rpm, ElastoDyn
            # RotSpeed: 5 rpm for the IEA-3.4 and IEA-10, 3 for the IEA-22); the deck runs at
            # rated (docs/reference-turbines.md), so pyBModes is set to the deck's speed
            # (its parsed BMI's rot_rpm: pyBModes 1.19.1 has no public setter)
            blade._bmi.rot_rpm = float(rpm)
            return blade
        blade = RotatingBlade.from_windio(
            path, rot_rpm=rpm, elastic="file", n_span=nodes if nodes else 30
        )
        return blade


def pybmodes_frequencies(kind: str, path: Path, rpm: float, nodes: int | None) -> np.ndarray:
    model = pybmodes_model(kind, path, rpm, nodes)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = model.run(n_modes=COUNT + 4)
    return np.asarray(result.frequencies[:COUNT])


def shipped_elements(kind: str, path: Path) -> int:
    model = pybmodes_model(kind, path, 0.0, None)
    return int(model._bmi.n_elements)


def fmt(values: np.ndarray, digits: int = 4) -> list[str]:
    return [f"{v:.{digits}f}" for v in values]


def table_frequencies() -> None:
    for name, (kind, source) in PYB_SOURCE.items():
        deck = load_deck(GALLERY / f"{name}.yaml")
        coned = {n: bladecli_frequencies(deck, n) for n in (None, *MESHES)}
        radial = {n: bladecli_frequencies(_radial(deck), n) for n in (None, *MESHES)}
        mesh_name = f"{coned[None][2]} el. ({(deck.mesh.elements and 'deck') or 'auto mesh'})"
        labels = coned[320][1]
        f320 = coned[320][0]
        r320 = radial[320][0]
        est = np.abs(coned[320][0] - coned[160][0]) / f320
        with np.errstate(divide="ignore", invalid="ignore"):
            order = np.log2(
                np.abs(coned[80][0] - coned[160][0]) / np.abs(coned[160][0] - coned[320][0])
            )
        ship = shipped_elements(kind, source)
        p_ship = pybmodes_frequencies(kind, source, deck.rotor.rpm, None)
        p161 = pybmodes_frequencies(kind, source, deck.rotor.rpm, 161)
        p321 = pybmodes_frequencies(kind, source, deck.rotor.rpm, 321)
        p641 = pybmodes_frequencies(kind, source, deck.rotor.rpm, 641)
        print(f"### {deck.name}\n")
        print(
            f"`decks/reference/{name}.yaml`, {deck.rotor.rpm:g} rpm, precone "
            f"{deck.rotor.precone:g} deg; pyBModes reads {source.name} ({kind}).\n"
        )
        head = ["", *labels]
        rows = [
            [f"bladecli {mesh_name}, coned", *fmt(coned[None][0])],
            ["bladecli 320 el., coned", *fmt(f320)],
            ["  change 160 -> 320 el.", *(f"{e:.1e}" for e in est)],
            ["  observed order 80/160/320", *(f"{p:.1f}" for p in order)],
            ["  deck mesh vs 320 el.", *(f"{v:+.3%}" for v in coned[None][0] / f320 - 1)],
            [f"bladecli {mesh_name}, radial", *fmt(radial[None][0])],
            ["bladecli 320 el., radial", *fmt(r320)],
            ["  coning: coned / radial - 1", *(f"{v:+.3%}" for v in f320 / r320 - 1)],
            [f"pyBModes {ship} el. (shipped)", *fmt(p_ship)],
            ["pyBModes 320 el.", *fmt(p321)],
            ["  change 160 -> 320 el.", *(f"{e:.1e}" for e in np.abs(p321 - p161) / p321)],
            ["  shipped mesh vs 320 el.", *(f"{v:+.3%}" for v in p_ship / p321 - 1)],
            ["pyBModes 320 / bladecli 320 radial - 1", *(f"{v:+.3%}" for v in p321 / r320 - 1)],
            ["pyBModes 640 / bladecli 320 radial - 1", *(f"{v:+.3%}" for v in p641 / r320 - 1)],
        ]
        if kind == "windio":  # pyBModes' windIO beam is Euler-Bernoulli: bladecli's, rigid in shear
            stiff = _rigid_shear(_radial(deck))
            s320 = bladecli_frequencies(stiff, 320)[0]
            rows.append(["bladecli 320 el., radial, GAy, GAz x 1e4", *fmt(s320)])
            rows.append(["pyBModes 640 / that - 1", *(f"{v:+.3%}" for v in p641 / s320 - 1)])
        print(_common.table(head, rows))
        print()


def _rigid_shear(deck: Deck) -> Deck:
    data = deck.model_dump(exclude_unset=True)
    for row in data["sections"]:
        row["GAy"] *= 1e4
        row["GAz"] *= 1e4
    return Deck.model_validate(data)


# ----------------------------------------------------------------------------------------------
# ElastoDyn polynomials


def _poly(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    return sum(ci * x**p for ci, p in zip(c, (2, 3, 4, 5, 6), strict=True))


def shipped_coefficients(main: Path) -> dict[str, np.ndarray]:
    m = read_input(main, "main file", stop="OutList")
    from bladecli.interop.elastodyn_input import blade_file_of

    blade = read_input(blade_file_of(m), "blade file")
    out = {}
    for name in ("BldFl1Sh", "BldFl2Sh", "BldEdgSh"):
        out[name] = np.array([float(blade.entry(f"{name}({p})").text) for p in range(2, 7)])
    return out


def bladecli_shapes(deck: Deck, elements: int) -> dict[str, tuple[np.ndarray, np.ndarray, Any]]:
    result = run_modes(deck, count=12, elements=elements)
    export = ed.elastodyn_shapes(result, root_fixed=(True,) * 6, deck=deck.name)
    return {s.spec.name: (s.x, s.shape, s.fit) for s in export.shapes}


def pybmodes_shapes(main: Path) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray, float]]:
    from pybmodes.elastodyn.params import _sorted_modes, compute_blade_params
    from pybmodes.models import RotatingBlade

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        modal = RotatingBlade.from_elastodyn(main).run(n_modes=10)
        params = compute_blade_params(modal)
    flap = _sorted_modes(modal.shapes, fa_dominated=True)
    edge = _sorted_modes(modal.shapes, fa_dominated=False)
    out = {}
    for name, mode, disp in (
        ("BldFl1Sh", flap[0], flap[0].flap_disp),
        ("BldFl2Sh", flap[1], flap[1].flap_disp),
        ("BldEdgSh", edge[0], edge[0].lag_disp),
    ):
        fit = getattr(params, name)
        x = np.asarray(mode.span_loc, dtype=float)
        y = np.asarray(disp, dtype=float)
        coeffs = np.array([fit.c2, fit.c3, fit.c4, fit.c5, fit.c6])
        out[name] = (x, y / y[-1], coeffs, float(fit.rms_residual))
    return out


def _written(c: np.ndarray) -> np.ndarray:
    """The coefficients as `blade export elastodyn` writes them (6 decimals, sum 1)."""
    return np.array([float(v) for v in ed.written_coefficients(c)])


def _rms(c: np.ndarray, x: np.ndarray, y: np.ndarray) -> float:
    return float(np.sqrt(np.mean((_poly(c, x) - y) ** 2)))


def table_polynomials() -> None:
    for main in ED_DECKS.values():
        deck = elastodyn_to_deck(main).deck
        untwisted = copy.deepcopy(deck.model_dump(exclude_unset=True))
        for row in untwisted["sections"]:
            row["twist"] = 0.0
        flat = Deck.model_validate(untwisted)
        ours = bladecli_shapes(deck, deck.mesh.elements)
        ours_flat = bladecli_shapes(flat, deck.mesh.elements)
        pyb = pybmodes_shapes(main)
        shipped = shipped_coefficients(main)
        print(f"### {main.name}\n")
        head = [
            "shape",
            "bladecli fit RMS",
            "shipped vs bladecli shape",
            "pyBModes now vs bladecli shape",
            "bladecli untwisted fit RMS",
            "shipped vs untwisted shape",
            "pyBModes fit RMS (its shape)",
            "shipped vs pyBModes shape",
            "bladecli vs pyBModes shape",
        ]
        rows = []
        for shape in ("BldFl1Sh", "BldFl2Sh", "BldEdgSh"):
            x, y, fit = ours[shape]
            xf, yf, fitf = ours_flat[shape]
            px, py, pc, prms = pyb[shape]
            c_ours = _written(fit.coefficients)
            rows.append(
                [
                    shape,
                    f"{_rms(c_ours, x, y):.4f}",
                    f"{_rms(shipped[shape], x, y):.4f}",
                    f"{_rms(pc, x, y):.4f}",
                    f"{_rms(_written(fitf.coefficients), xf, yf):.4f}",
                    f"{_rms(shipped[shape], xf, yf):.4f}",
                    f"{prms:.4f}",
                    f"{_rms(shipped[shape], px, py):.4f}",
                    f"{_rms(c_ours, px, py):.4f}",
                ]
            )
        print(_common.table(head, rows))
        print()
        coeff_rows = []
        for shape in ("BldFl1Sh", "BldFl2Sh", "BldEdgSh"):
            c_ours = _written(ours[shape][2].coefficients)
            coeff_rows.append([f"{shape} shipped", *(f"{v:.4f}" for v in shipped[shape])])
            coeff_rows.append([f"{shape} pyBModes now", *(f"{v:.4f}" for v in pyb[shape][2])])
            coeff_rows.append([f"{shape} bladecli", *(f"{v:.4f}" for v in c_ours)])
        print(_common.table(["", "x^2", "x^3", "x^4", "x^5", "x^6"], coeff_rows))
        print()


# ----------------------------------------------------------------------------------------------
# IEA-15: ElastoDyn deck against the windIO file


def _windio_raw_beam(rpm: float, precone: float) -> Deck:
    """The windIO file's mass, K55 (flap) and K44 (edge) in ElastoDyn's beam (rigid shear,
    extension and torsion, no offsets, no rotary inertia, straight), read from the file."""
    from bladecli.interop import elastodyn_input as ei

    raw = yaml.safe_load(WINDIO.read_text())
    blade = raw["components"]["blade"]
    block = blade["structure"]["elastic_properties"]
    K, M = block["stiffness_matrix"], block["inertia_matrix"]
    twist = blade["outer_shape"]["twist"]
    length = 117.0
    rows = []
    for k, g in enumerate(K["grid"]):
        m = float(np.interp(g, M["grid"], M["mass"]))
        e = max(K["K55"][k], K["K44"][k])
        rows.append(
            {
                "span": float(g),
                "m": m,
                "Jx": m * (ei.TORSION_RADIUS * length) ** 2,
                "Jy": 0.0,
                "Jz": 0.0,
                "EA": ei.AXIAL_RIGIDITY * e / length**2,
                "GAy": ei.SHEAR_RIGIDITY * e / length**2,
                "GAz": ei.SHEAR_RIGIDITY * e / length**2,
                "GJ": ei.TORSION_RIGIDITY * e,
                "EIy": float(K["K55"][k]),
                "EIz": float(K["K44"][k]),
                "twist": -float(np.interp(g, twist["grid"], twist["values"])),
            }
        )
    return Deck.model_validate(
        {
            "schema_version": 1,
            "name": "IEA-15 windIO data in ElastoDyn's beam",
            "rotor": {
                "radius": 120.97,
                "root_radius": 3.97,
                "rpm": rpm,
                "root": "hingeless",
                "pitch": 0.0,
                "precone": precone,
            },
            "mesh": {"elements": 80},
            "sections": rows,
        }
    )


def table_iea15() -> None:
    labels = ("1F", "1L", "2F", "2L", "3F")
    e_deck = elastodyn_to_deck(ED_DECKS["iea15-elastodyn"], elements=80).deck
    rpm, pc = e_deck.rotor.rpm, e_deck.rotor.precone
    steps = [
        ("ElastoDyn deck", e_deck),
        ("windIO data (mass, K55, K44) in ElastoDyn's beam", _windio_raw_beam(rpm, pc)),
        (
            "windIO import, straightened (6x6, offsets, inertia)",
            windio_to_deck(WINDIO, rpm=rpm, elements=80, straighten=True).deck.model_copy(
                update={"rotor": e_deck.rotor}
            ),
        ),
        (
            "windIO import (with prebend): decks/reference/iea15.yaml at 80 el.",
            windio_to_deck(WINDIO, rpm=rpm, elements=80).deck,
        ),
    ]
    values = []
    for _, deck in steps:
        result = run_modes(deck, count=COUNT)
        values.append([result.by_label(lab).frequency_hz for lab in labels])
    rows = []
    for i, (title, _) in enumerate(steps):
        cells = [
            f"{v:.4f}" + ("" if i == 0 else f" ({v / values[i - 1][j] - 1:+.1%})")
            for j, v in enumerate(values[i])
        ]
        rows.append([title, *cells])
    print(
        f"IEA-15 at {rpm:g} rpm, precone {pc:g} deg, 80 elements (Hz; in brackets the "
        "change from the row above)\n"
    )
    print(_common.table(["", *labels], rows))
    print()


def main() -> None:
    import pybmodes

    print(f"# Reference turbines: bladecli against pyBModes {pybmodes.__version__}\n")
    print(f"conditions: {_common.conditions()}\n")
    print("## Frequencies (Hz)\n")
    table_frequencies()
    print("## ElastoDyn mode-shape polynomials (RMS of polynomial - shape, tip = 1)\n")
    table_polynomials()
    print("## IEA-15: ElastoDyn deck and windIO file\n")
    table_iea15()


if __name__ == "__main__":
    main()
