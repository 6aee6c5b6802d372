"""``blade import ...`` and ``blade export ...``: typer sub-apps registered by :mod:`bladecli.cli`.

Thin commands: read and convert with :mod:`bladecli.interop`, then write the outputs atomically
(all of them computed before the first is written, so a failure leaves no file behind). Exit
codes as in the main CLI: 0 success, 1 analysis failure, 2 bad input (one paragraph naming the
file and the line or field).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from bladecli.cli_runs import LazyConsole
from bladecli.errors import BladeError, DeckError, SelectionError, UsageError

if TYPE_CHECKING:
    from bladecli.interop.deckwriter import ConvertedDeck
    from bladecli.interop.elastodyn import ElastoDynExport

EXIT_FAILURE = 1
EXIT_USAGE = 2

_out = LazyConsole()
_err = LazyConsole(stderr=True, highlight=False, soft_wrap=True)

import_app = typer.Typer(
    name="import",
    help=("Convert other tools' blade files into bladecli decks (commented YAML).\n\n"
          "Example: blade import bmodes blade.bmi -o decks/my-blade.yaml"),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
export_app = typer.Typer(
    name="export",
    help=("Write the modes of a deck in other tools' formats.\n\n"
          "Example: blade export elastodyn decks/paper-table1.yaml -o blade_modes.dat"),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _fail(exc: BladeError) -> typer.Exit:
    """Print one clear paragraph on stderr and pick the exit code."""
    _err.print(f"error: {exc}", markup=False)
    usage = isinstance(exc, DeckError | SelectionError | UsageError)
    return typer.Exit(EXIT_USAGE if usage else EXIT_FAILURE)


def _deck_output(source: Path, out: Path | None) -> Path:
    """Where an imported deck goes: -o, or <source stem>.yaml beside the source
    (<source stem>_deck.yaml for a .yaml source), never over an existing file unless -o names
    it."""
    if out is not None:
        return out
    suffix = "_deck.yaml" if source.suffix.lower() in (".yaml", ".yml") else ".yaml"
    target = source.with_name(source.stem + suffix)
    if target.exists():
        raise DeckError(
            f"Not writing `{target}`: the file exists. Give the output with -o FILE (an existing "
            "file named there is replaced)."
        )
    return target


def _write_deck(converted: ConvertedDeck, target: Path, kind: str) -> None:
    from bladecli.outputs.tables import write_text_files

    write_text_files({target: converted.text})
    for warning in converted.warnings:
        _err.print(f"warning: {warning}", markup=False)
    _out.print(f"wrote {target} ({kind} import; {len(converted.notes)} conversions noted in its "
               "header)")


OutDeck = Annotated[
    Path | None,
    typer.Option(
        "-o",
        "--out",
        help="Deck to write. Default: <input stem>.yaml beside the "
        "input (<input stem>_deck.yaml for a WindIO .yaml).",
    ),
]


@import_app.command("bmodes")
def import_bmodes(
    bmi: Annotated[Path, typer.Argument(help="BModes main input file (.bmi).", show_default=False)],
    out: OutDeck = None,
    auto_mesh: Annotated[bool, typer.Option(
        "--auto-mesh", help="Write mesh: auto (element boundaries on every table row, with "
        "error estimates) instead of the file's nselt elements.")] = False,
) -> None:
    """Convert a BModes blade (main file and its section-property file) to a deck.

    Example: blade import bmodes blade.bmi -o blade.yaml
    """
    from bladecli.interop.bmodes import bmodes_to_deck

    try:
        target = _deck_output(bmi, out)
        converted = bmodes_to_deck(bmi, auto_mesh=auto_mesh)
    except BladeError as exc:
        raise _fail(exc) from None
    _write_deck(converted, target, "BModes")


@import_app.command("windio")
def import_windio(
    source: Annotated[
        Path, typer.Argument(help="WindIO turbine ontology file (.yaml).", show_default=False)
    ],
    blade: Annotated[
        str | None,
        typer.Option(help="Blade component under `components` (default: the only one)."),
    ] = None,
    out: OutDeck = None,
    rpm: Annotated[
        float,
        typer.Option(
            min=0.0, help="Rotor speed written to the deck, rev/min (WindIO has none per blade)."
        ),
    ] = 0.0,
    elements: Annotated[int | None, typer.Option(
        min=1, help="Number of 3-node elements. Default: mesh: auto (element boundaries on "
        "every table row).")] = None,
    straighten: Annotated[
        bool,
        typer.Option(
            "--straighten",
            help="Import a prebent or swept blade as straight along its arc length and a "
            "coned rotor as radial (what is neglected is recorded in the deck's header); "
            "without it they become sections[].prebend/sweep and rotor.precone.",
        ),
    ] = False,
    aero: Annotated[
        bool,
        typer.Option(
            "--aero",
            help="Also fill aero: (chord, twist, ac and the linear part of the airfoil polars "
            "from the outer shape, density, a wind operation at the rated wind speed) and set "
            "physics.aerodynamics: quasi-steady (docs/interop.md). With --rpm 0 the deck "
            "takes the file's rated rotor speed.",
        ),
    ] = False,
) -> None:
    """Convert the blade of a WindIO turbine file to a deck.

    Example: blade import windio IEA-15-240-RWT.yaml --rpm 7.56 -o iea15.yaml
    """
    from bladecli.interop.windio import windio_to_deck
    from bladecli.interop.windio_aero import windio_aero_to_deck

    try:
        target = _deck_output(source, out)
        converted = (windio_aero_to_deck if aero else windio_to_deck)(
            source, blade=blade, rpm=rpm, elements=elements, straighten=straighten
        )
    except BladeError as exc:
        raise _fail(exc) from None
    _write_deck(converted, target, "WindIO")


@import_app.command("elastodyn")
def import_elastodyn(
    source: Annotated[
        Path,
        typer.Argument(
            help="ElastoDyn main file (it names the blade file in BldFile(1)), or a blade "
            "file alone with --tip-radius and --hub-radius.",
            show_default=False,
        ),
    ],
    out: OutDeck = None,
    tip_radius: Annotated[
        float | None,
        typer.Option(
            min=0.0,
            help="Blade-tip radius along the blade axis from the rotor apex, m (ElastoDyn's "
            "TipRad). Required for a blade file alone; overrides the main file's.",
        ),
    ] = None,
    hub_radius: Annotated[
        float | None,
        typer.Option(
            min=0.0,
            help="Blade-root radius along the blade axis, m (HubRad). Required for a blade "
            "file alone; overrides the main file's.",
        ),
    ] = None,
    rpm: Annotated[
        float | None,
        typer.Option(
            min=0.0,
            help="Rotor speed, rev/min (RotSpeed). Default: the main file's, or 0 for a "
            "blade file alone.",
        ),
    ] = None,
    precone: Annotated[
        float | None,
        typer.Option(help="Precone of a blade file imported alone, deg (PreCone(1)); default 0."),
    ] = None,
    elements: Annotated[int | None, typer.Option(
        min=1, help="Number of 3-node elements. Default: mesh: auto (element boundaries on "
        "every table row).")] = None,
) -> None:
    """Convert the blade of an OpenFAST ElastoDyn deck to a deck.

    Example: blade import elastodyn NRELOffshrBsline5MW_Onshore_ElastoDyn.dat -o nrel5mw.yaml
    """
    from bladecli.interop.elastodyn_input import elastodyn_to_deck

    try:
        target = _deck_output(source, out)
        converted = elastodyn_to_deck(
            source,
            tip_radius=tip_radius,
            hub_radius=hub_radius,
            rpm=rpm,
            precone=precone,
            elements=elements,
        )
    except BladeError as exc:
        raise _fail(exc) from None
    _write_deck(converted, target, "ElastoDyn")


@export_app.command("elastodyn")
def export_elastodyn(
    ctx: typer.Context,
    deck: Annotated[Path, typer.Argument(help="Blade deck, YAML or TOML.", show_default=False)],
    rpm: Annotated[
        float | None,
        typer.Option(min=0.0, help="Rotor speed of the modes, rev/min. Default: rotor.rpm."),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--out",
            help="ElastoDyn file to write. Default: "
            "results/<deck stem>/export-elastodyn/<deck stem>_ElastoDyn_modes.dat, or the "
            "--patch file's name there (a folder with a manifest.json, under the rules of "
            "--out of the other commands). A file named here is replaced, unless its folder "
            "holds another run's manifest.json.",
        ),
    ] = None,
    patch: Annotated[
        Path | None,
        typer.Option(
            help="Existing ElastoDyn blade file, or the main file naming it in BldFile(1): "
            "write a copy of the blade file with only its 15 mode-shape values replaced."
        ),
    ] = None,
    elements: Annotated[
        int | None, typer.Option(min=1, help="Number of elements (overrides mesh.elements).")
    ] = None,
    count: Annotated[int, typer.Option(min=3, help="Modes computed to find 1F, 2F, 1L.")] = 12,
    json_out: Annotated[
        bool,
        typer.Option("--json", help="Print the fit report <out stem>_fit.json on stdout and "
                                    "nothing else (warnings also on stderr)."),
    ] = False,
    no_plot: Annotated[bool, typer.Option("--no-plot", help="Do not draw the fit PNG.")] = False,
    force: Annotated[bool, typer.Option(
        "--force", help="Write into a folder that holds another run: the files its "
        "manifest.json lists are removed first (nothing else is).")] = False,
) -> None:
    """Fit ElastoDyn's BldFl1Sh, BldFl2Sh and BldEdgSh polynomials to the deck's modes.

    Writes the ElastoDyn file (a mode-shape fragment, or the patched --patch file), a fit
    report <out stem>_fit.json beside it and a plot <out stem>_fit.png.

    Example: blade export elastodyn decks/uniform-hingeless.yaml --rpm 12 -o blade_modes.dat
    """
    from bladecli.cases.runner import run_modes
    from bladecli.cli_runs import default_folder, run_folder
    from bladecli.deck.convert import to_spec
    from bladecli.deck.load import load_deck
    from bladecli.interop import elastodyn as ed
    from bladecli.outputs import tables
    from bladecli.outputs.runfolder import read_manifest

    try:
        d = load_deck(deck)
        blade_file = _blade_file(patch) if patch is not None else None
        original = _read_patch(blade_file) if blade_file is not None else None
        if out is None:
            out = default_folder(deck, "export elastodyn") / (
                blade_file.name if blade_file is not None else f"{deck.stem}_ElastoDyn_modes.dat"
            )
            managed = True
        else:  # a file named by the user: a manifest only in a folder that has one
            managed = read_manifest(out.parent) is not None
        rf = run_folder(ctx, "export elastodyn", out.parent, force=force, deck=deck,
                        manifest=managed, include={"out"})
        result = run_modes(d, rpm=rpm, count=count, elements=elements)
        spec = to_spec(d)
        hub = ed.elastodyn_hub(spec.root_radius, spec.length, spec.precone_deg,
                               spec.precone_origin)
        export = ed.elastodyn_shapes(result, root_fixed=spec.root_fixed, deck=str(deck),
                                     hub=hub)
        if original is not None and blade_file is not None:
            data = ed.patch_blade_file(original, export, path=str(blade_file))
        else:
            data = ed.fragment_text(export).encode("utf-8")
    except BladeError as exc:
        raise _fail(exc) from None
    report = out.with_name(f"{out.stem}_fit.json")
    report_text = tables.to_json_text(ed.export_document(export, deck=str(deck), output=str(out)))
    png = None
    if not no_plot:
        from bladecli.outputs.elastodyn_plot import elastodyn_fit_png

        png = elastodyn_fit_png(export)
    files: dict[str, bytes | str] = {out.name: data, report.name: report_text}
    if png is not None:
        files[f"{out.stem}_fit.png"] = png
    rf.begin(files)
    rf.write(files)
    rf.finish()
    written = [out.parent / name for name in files]
    if json_out:
        sys.stdout.write(report_text)
    else:
        _print_export(export)
    for warning in export.warnings:
        _err.print(f"warning: {warning}", markup=False)
    for note in export.notes:
        _err.print(f"note: {note}", markup=False)
    if not json_out:
        _out.print("wrote " + ", ".join(str(p) for p in written))


def _blade_file(patch: Path) -> Path:
    """The blade file to patch: --patch itself, or the BldFile(1) of an ElastoDyn main file."""
    from bladecli.interop.elastodyn_input import blade_file_of, is_main_file, read_input

    if patch.is_file() and is_main_file(patch):
        return blade_file_of(read_input(patch, "main file", stop="OutList"))
    return patch


def _read_patch(path: Path) -> bytes:
    """The --patch file's bytes, checked by the common reader (the patch keeps its encoding)."""
    from bladecli.textio import decode, read_bytes

    what = "ElastoDyn file (--patch)"
    data = read_bytes(path, what)
    decode(data, path, what, fallback=True)
    return data


def _print_export(export: ElastoDynExport) -> None:
    from rich.table import Table

    table = Table(title=f"{export.name}: ElastoDyn shapes at {export.rpm:.4g} RPM")
    for col in ("shape", "mode", "f (Hz)", "named", "torsion", "R^2", "max dev"):
        table.add_column(col, justify="left" if col == "shape" else "right")
    for s in export.shapes:
        share = s.energy.as_dict()
        table.add_row(
            s.spec.name,
            f"{s.index} {s.spec.label}",
            f"{s.frequency_hz:.4f}",
            f"{100 * share[s.spec.kind]:.1f}%",
            f"{100 * share['torsion']:.2f}%",
            f"{s.fit.r_squared:.6f}",
            f"{100 * s.fit.max_deviation:.3f}%",
        )
    _out.print(table)
    _out.print(
        "named: kinetic-energy share of the motion the shape is named for (flap or edge); "
        "max dev: largest |shape - polynomial|, % of the tip deflection."
    )
