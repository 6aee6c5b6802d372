"""Build the reference-turbine gallery ``decks/reference/*.yaml`` from public files.

Every deck is converted by one of bladecli's importers from a file copied unchanged into
``tests/data`` (with its licence and a README naming where it came from), and gets a header
naming the turbine, the source, its version and licence, and the command that converts it.
The deck's ``name`` is set here (the source files' titles are generator banners or hold
characters a deck name should not), and so is the rotor's operation, which the structural
files do not give or give only as a simulation's initial speed: the rated speed
``rotor.rpm``, the operating range ``rotor.rpm_range`` (cut-in to rated rotor speed), the
blade count ``rotor.blades`` and ``rotor.kind: wind`` (`OPERATION`, each value with its
source). Run from the repository root:

    python decks/reference/build.py            # write the decks
    python decks/reference/build.py --check    # exit 1 if a committed deck differs

``tests/verification/test_gallery.py`` runs the check. The rotorcraft decks (UH-60A, SA 330
Puma) are written from their source tables by the sibling module ``rotorcraft.py`` (no importer
reads those formats); this script builds and checks them with the turbines.
"""

from __future__ import annotations

import json
import sys
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent

PYBMODES = (
    "pyBModes 1.19.1 (PyPI pybmodes==1.19.1, wheel sha256 84377718f7e94b14..., "
    "https://github.com/SMI-Lab-Inha/pybmodes)"
)
WINDIO = (
    "windIO 2.1.1 (PyPI windIO==2.1.1, wheel sha256 333820957a0b3865..., "
    "https://github.com/IEAWindSystems/windIO)"
)


@dataclass(frozen=True)
class Operation:
    """How a reference turbine's rotor runs, each value with its source.

    Attributes:
        rated_rpm: rated rotor speed, rev/min (the deck's ``rotor.rpm``).
        min_rpm: lowest operating rotor speed (cut-in), rev/min.
        blades: number of blades.
        source: where the rated and the lowest speed come from (one sentence for the header
            and the comments).
    """

    rated_rpm: float
    min_rpm: float
    blades: int
    source: str


ROTOR_KEYS = ("rpm", "blades", "kind", "rpm_range")
"""The ``rotor`` keys `build` sets from an `Operation`, in this order after ``precone``."""


@dataclass(frozen=True)
class GalleryDeck:
    """One gallery deck: what it is and how it is converted.

    Attributes:
        file: deck file name in decks/reference/.
        name: the deck's ``name``.
        importer: ``"elastodyn"``, ``"windio"`` or ``"bmodes"``.
        source: the converted file, relative to the repository root.
        options: keyword arguments of the importer (and the CLI options they stand for).
        provenance: header lines: turbine and reference, source and version, licence.
    """

    file: str
    name: str
    importer: str
    source: str
    options: dict[str, Any] = field(default_factory=dict)
    provenance: tuple[str, ...] = ()


ED = "tests/data/elastodyn/reference"
BM = "tests/data/bmodes/reference"

GALLERY: tuple[GalleryDeck, ...] = (
    GalleryDeck(
        "nrel5mw.yaml",
        "NREL 5MW reference turbine blade (land-based, ElastoDyn deck)",
        "elastodyn",
        f"{ED}/nrel5mw_land/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat",
        {},
        (
            "Turbine: NREL 5MW reference turbine (Jonkman, Butterfield, Musial, Scott 2009, "
            "NREL/TP-500-38060).",
            f"Source: {PYBMODES}, pybmodes/_examples/reference_decks/nrel5mw_land/ (ElastoDyn "
            "main and blade file; structural blocks as in OpenFAST r-test dd5feaaa), copied in "
            f"{ED}/nrel5mw_land/.",
            f"Licence: Apache License 2.0 ({ED}/LICENSE, README.md).",
        ),
    ),
    GalleryDeck(
        "nrel5mw-bmodes.yaml",
        "NREL 5MW reference turbine blade (land-based, BModes deck)",
        "bmodes",
        f"{BM}/01_nrel5mw_land_blade.bmi",
        {"auto_mesh": True},
        (
            "Turbine: NREL 5MW reference turbine (Jonkman, Butterfield, Musial, Scott 2009, "
            "NREL/TP-500-38060); the same blade as nrel5mw.yaml through its BModes deck, which "
            "pyBModes generates from the ElastoDyn deck without its AdjBlMs = 1.04536 "
            "(`blade verify`, problem nrel5mw).",
            f"Source: {PYBMODES}, pybmodes/_examples/sample_inputs/reference_turbines/"
            "01_nrel5mw_land_blade.bmi and _sec_props.dat; copied in "
            f"{BM}/.",
            f"Licence: Apache License 2.0 ({BM}/LICENSE, README.md).",
        ),
    ),
    GalleryDeck(
        "iea34.yaml",
        "IEA-3.4-130-RWT blade (land-based, ElastoDyn deck)",
        "elastodyn",
        f"{ED}/iea34_land/IEA-3.4-130-RWT_ElastoDyn.dat",
        {},
        (
            "Turbine: IEA Wind Task 37 3.4 MW land-based reference turbine IEA-3.4-130-RWT "
            "(Bortolotti et al. 2019, NREL/TP-5000-73492).",
            f"Source: {PYBMODES}, pybmodes/_examples/reference_decks/iea34_land/ (ElastoDyn "
            "main and blade file; structural blocks as in the IEA Wind Task 37 RWT repository "
            f"824f8d6), copied in {ED}/iea34_land/.",
            f"Licence: Apache License 2.0 ({ED}/LICENSE, README.md).",
        ),
    ),
    GalleryDeck(
        "iea10.yaml",
        "IEA-10.0-198-RWT blade (monopile, BModes deck)",
        "bmodes",
        f"{BM}/04_iea10_monopile_blade.bmi",
        {"auto_mesh": True},
        (
            "Turbine: IEA Wind Task 37 10 MW offshore reference turbine IEA-10.0-198-RWT "
            "(Bortolotti et al. 2019).",
            f"Source: {PYBMODES}, pybmodes/_examples/sample_inputs/reference_turbines/"
            "04_iea10_monopile_blade.bmi and _sec_props.dat, generated by pyBModes from the "
            f"turbine's ElastoDyn deck; copied in {BM}/.",
            f"Licence: Apache License 2.0 ({BM}/LICENSE, README.md).",
        ),
    ),
    GalleryDeck(
        "iea15.yaml",
        "IEA-15-240-RWT blade (windIO 2.1.1 file)",
        "windio",
        "tests/data/windio/reference/IEA-15-240-RWT.yaml",
        {"rpm": 7.55},
        (
            "Turbine: IEA Wind Task 37 15 MW offshore reference turbine IEA-15-240-RWT "
            "(Gaertner et al. 2020, NREL/TP-5000-75698).",
            f"Source: {WINDIO}, windIO/examples/turbine/IEA-15-240-RWT.yaml (windIO 2.0 layout: "
            "6x6 stiffness and inertia, prebend, 4 deg cone), copied in "
            "tests/data/windio/reference/. Imported at 7.55 rpm, the RotSpeed of the turbine's "
            "ElastoDyn deck; the deck runs at the rated speed of the file's control block "
            "(Operation below).",
            "Licence: Apache License 2.0 (tests/data/windio/reference/LICENSE, README.md).",
        ),
    ),
    GalleryDeck(
        "iea22.yaml",
        "IEA-22-280-RWT blade (monopile, BModes deck)",
        "bmodes",
        f"{BM}/06_iea22_monopile_blade.bmi",
        {"auto_mesh": True},
        (
            "Turbine: IEA Wind Task 55 22 MW offshore reference turbine IEA-22-280-RWT "
            "(Zahle et al. 2024).",
            f"Source: {PYBMODES}, pybmodes/_examples/sample_inputs/reference_turbines/"
            "06_iea22_monopile_blade.bmi and _sec_props.dat, generated by pyBModes from the "
            f"turbine's ElastoDyn deck; copied in {BM}/.",
            f"Licence: Apache License 2.0 ({BM}/LICENSE, README.md).",
        ),
    ),
)


_NREL5MW = Operation(
    12.1, 6.9, 3,
    "Jonkman et al. 2009, NREL/TP-500-38060, Table 1-1 (cut-in and rated rotor speed 6.9 and "
    "12.1 rpm); the same in the baseline controller: VS_CtInSp = 70.16224 rad/s and "
    "PC_RefSpd = 122.9096 rad/s generator speed over the gearbox ratio 97; NumBl = 3",
)
OPERATION: dict[str, Operation] = {
    "nrel5mw.yaml": _NREL5MW,
    "nrel5mw-bmodes.yaml": _NREL5MW,
    "iea34.yaml": Operation(
        11.75, 3.54, 3,
        "rated 11.75 rpm: Bortolotti et al. 2019, NREL/TP-5000-73492, and the turbine's 2019 "
        "feedback controller (IEAWindTask37/IEA-3.4-130-RWT, controller/Uni Flensburg - David "
        "Schlipf/FBv1_discon.in: Omega_g_rated = 119.3848 rad/s over the gearbox ratio 97 = "
        "11.753 rpm); lowest 3.54 rpm: the repository's ROSCO 2.7.0 file "
        "openfast/IEA-3.4-130-RWT_DISCON.IN (VS_MinOMSpd = 35.94451 rad/s / 97 = 3.539 rpm; "
        "its VS_RefSpd = 118.17541 rad/s / 97 = 11.634 rpm, a 2023 retuning); NumBl = 3",
    ),
    "iea10.yaml": Operation(
        8.68, 6.0, 3,
        "Bortolotti et al. 2019, NREL/TP-5000-73492; the turbine's windIO file "
        "(IEAWindTask37/IEA-10.0-198-RWT, yaml/IEA-10-198-RWT.yaml, control.torque: VS_minspd "
        "= 0.6283 rad/s = 6.0 rpm, VS_maxspd = 0.90939 rad/s = 8.684 rpm; "
        "assembly.number_of_blades = 3)",
    ),
    "iea15.yaml": Operation(
        7.56, 5.0, 3,
        "Gaertner et al. 2020, NREL/TP-5000-75698; the imported windIO file's control block "
        "(min_rotor_speed = 5.00001 rpm, rated_rotor_speed = 7.55999 rpm; "
        "assembly.number_of_blades = 3)",
    ),
    "iea22.yaml": Operation(
        7.06, 1.85, 3,
        "Zahle et al. 2024, IEA Wind TCP Task 55 22-MW report; the turbine's ROSCO file "
        "(IEAWindSystems/IEA-22-280-RWT, OpenFAST/IEA-22-280-RWT-Monopile/"
        "IEA-22-280-RWT_DISCON.IN, direct drive: VS_RefSpd = 0.73944 rad/s = 7.061 rpm, "
        "VS_MinOMSpd = 0.19331 rad/s = 1.846 rpm); NumBl = 3",
    ),
}
"""Rated speed, operating range and blade count of every gallery turbine, with sources."""


def _set_rotor(lines: list[str], values: dict[str, str], file: str) -> list[str]:
    """The deck's lines with the ``rotor`` keys of ``values`` set (replaced where the importer
    wrote them, else added after the block's last key), each ``values[key]`` a YAML line
    body such as ``"rpm: 7.56   # ..."``."""
    start = lines.index("rotor:\n")
    end = start + 1
    while end < len(lines) and lines[end].startswith("  "):
        end += 1
    block = lines[start + 1:end]
    for key in ROTOR_KEYS:
        if key not in values:
            continue
        text = f"  {values[key]}\n"
        at = [i for i, line in enumerate(block) if line.startswith(f"  {key}:")]
        if len(at) > 1:
            raise RuntimeError(f"{file}: rotor.{key} appears {len(at)} times")
        if at:
            block[at[0]] = text
        else:
            block.append(text)
    return [*lines[:start + 1], *block, *lines[end:]]


def _operation_lines(op: Operation) -> dict[str, str]:
    return {
        "rpm": f"{'rpm: ' + repr(op.rated_rpm):<28}# rated rotor speed (decks/reference/build.py)",
        "blades": f"{'blades: ' + str(op.blades):<28}# three-bladed rotor",
        "kind": f"{'kind: wind':<28}# fan plot lines 1P, 3P, 6P, 9P",
        "rpm_range": (f"{f'rpm_range: [{op.min_rpm!r}, {op.rated_rpm!r}]':<28}# cut-in to "
                      "rated rotor speed"),
    }


def command(entry: GalleryDeck) -> str:
    """The ``blade import`` command line equivalent to the conversion."""
    flags = " ".join(f"--{k.replace('_', '-')}" + ("" if v is True else f" {v:g}")
                     for k, v in entry.options.items())
    return (
        f"blade import {entry.importer} {entry.source}"
        + (f" {flags}" if flags else "")
        + f" -o decks/reference/{entry.file}"
    )


def build(entry: GalleryDeck) -> str:
    """The gallery deck's text: provenance header, then the importer's deck with its name."""
    source = ROOT / entry.source
    if entry.importer == "elastodyn":
        from bladecli.interop.elastodyn_input import elastodyn_to_deck

        converted = elastodyn_to_deck(source, **entry.options)
    elif entry.importer == "windio":
        from bladecli.interop.windio import windio_to_deck

        converted = windio_to_deck(source, **entry.options)
    else:
        from bladecli.interop.bmodes import bmodes_to_deck

        converted = bmodes_to_deck(source, **entry.options)
    lines = converted.text.splitlines(keepends=True)
    names = [i for i, line in enumerate(lines) if line.startswith("name: ")]
    if len(names) != 1:
        raise RuntimeError(f"{entry.file}: expected one `name:` line, found {len(names)}")
    lines[names[0]] = f"name: {json.dumps(entry.name)}\n"
    op = OPERATION.get(entry.file)
    set_here = "`name`"
    operation: list[str] = []
    if op is not None:
        lines = _set_rotor(lines, _operation_lines(op), entry.file)
        set_here = "`name` and the rotor's operation (rpm, rpm_range, blades, kind)"
        operation = [f"Operation: rated rotor speed {op.rated_rpm:g} rpm (rotor.rpm), "
                     f"operating range {op.min_rpm:g}-{op.rated_rpm:g} rpm (rotor.rpm_range, "
                     f"cut-in to rated), {op.blades} blades; sources: {op.source}."]
    paragraphs = [
        f"bladecli reference-turbine gallery: {entry.name}.",
        *entry.provenance,
        *operation,
        f"Converted by: {command(entry)}; then {set_here} set by decks/reference/build.py, "
        "which rebuilds this file.",
    ]
    header = [
        line
        for text in paragraphs
        for line in textwrap.wrap(
            text,
            width=96,
            subsequent_indent="  ",
            break_on_hyphens=False,
            break_long_words=False,
        )
    ]
    return "".join(f"# {h}\n" for h in [*header, ""]).replace("# \n", "#\n") + "".join(lines)


ROUNDOFF = 1e-10
"""Numbers of a rebuilt deck may differ from the committed ones by the round-off of the
conversion (the windIO 6x6 turned to principal axes: a few operations per entry, ~1e-15 of the
largest entry it mixes, different on another BLAS kernel): this much, relative to the larger of
the two values and of the quantities the conversion mixes into it (the row's 6x6 stiffness for
an entry of it, the row's inertias for an inertia), is allowed. A change of a conversion moves
numbers far more."""

_STIFFNESS = {"EA", "GAy", "GAz", "GJ", "EIy", "EIz",
              *(f"D{i}{j}" for i in range(1, 7) for j in range(i + 1, 7))}
_INERTIA = {"Jx", "Jy", "Jz"}


def _numbers(value: object) -> object:
    """The YAML data with every number (or number-like string, 1e-05 in YAML 1.1) a float."""
    if isinstance(value, dict):
        return {k: _numbers(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_numbers(v) for v in value]
    if isinstance(value, bool) or value is None:
        return value
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return value


def _group_scale(row: dict, key: str) -> float:
    """The largest magnitude among the values the conversion mixes into ``row[key]``."""
    group = _STIFFNESS if key in _STIFFNESS else _INERTIA if key in _INERTIA else {key}
    return max((abs(v) for k, v in row.items() if k in group and isinstance(v, float)),
               default=0.0)


def _close(a: object, b: object, scale: float = 0.0) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(
            _close(a[k], b[k], max(_group_scale(a, k), _group_scale(b, k))) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        local = max((abs(v) for v in a if isinstance(v, float)), default=scale)
        return len(a) == len(b) and all(_close(x, y, local) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= ROUNDOFF * max(scale, abs(a), abs(b))
    return a == b


def same_deck(committed: str, built: str) -> bool:
    """Whether a committed deck is the rebuilt one: the same comments and keys, the same
    numbers to the round-off of the conversion (`ROUNDOFF`)."""
    import yaml

    def comments(text: str) -> list[str]:
        return [line for line in text.splitlines() if line.lstrip().startswith("#")]

    if comments(committed) != comments(built):
        return False
    return _close(_numbers(yaml.safe_load(committed)), _numbers(yaml.safe_load(built)))


def rotorcraft() -> Any:
    """The sibling module decks/reference/rotorcraft.py (UH-60A and Puma decks)."""
    return _sibling("rotorcraft")


def _sibling(name: str) -> Any:
    """A sibling module of decks/reference/ (``rotorcraft.py``, ``windaero.py``)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(f"gallery_{name}", HERE / f"{name}.py")
    if spec is None or spec.loader is None:
        raise RuntimeError(f"cannot load decks/reference/{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def all_decks() -> list[tuple[str, Any]]:
    """Every gallery deck: (file name, function making its text); the NREL 5MW wind deck is
    the structural nrel5mw.yaml with the aerodynamics of ``windaero.py``."""
    rc = rotorcraft()
    nrel5mw = next(e for e in GALLERY if e.file == "nrel5mw.yaml")
    return ([(e.file, lambda e=e: build(e)) for e in GALLERY]
            + [(e.file, lambda e=e: rc.build(e)) for e in rc.DECKS]
            + [("nrel5mw-aero.yaml", lambda: _sibling("windaero").build(build(nrel5mw)))])


def main(argv: list[str]) -> int:
    """Write the gallery, or with ``--check`` compare it with the committed files."""
    sys.path.insert(0, str(ROOT))
    check = "--check" in argv
    stale = []
    for file, make in all_decks():
        text = make()
        target = HERE / file
        if check:
            if not target.is_file() or not same_deck(target.read_text(encoding="utf-8"), text):
                stale.append(file)
        else:
            target.write_text(text, encoding="utf-8")
            print(f"wrote {target.relative_to(ROOT)}")
    if stale:
        print("out of date: " + ", ".join(stale) + " (run python decks/reference/build.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
