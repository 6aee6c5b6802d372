"""Reader of BModes blade input: the v3 main file (``.bmi``) and its section-property file.

BModes (NREL; its Python port pyBModes) reads the main file line by line, each data line holding
a value followed by its label (``60.0  rot_rpm: rotor speed (rpm)``). This reader keys every value
by its label (accepting the older names ``romg`` and ``romg_mult``, and files without ``cm_axial``)
so that an error can name the parameter and its line. The section-property file has a title, a
``n_secs`` line, a column-name line, a units line, and one row of 13 columns per station:

    sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff tor_stff axial_stff
    cg_offst sc_offst tc_offst

The conversion to a deck (mapping table, sign conventions and the offset transformation in
docs/interop.md):

* rotor speed ``rot_rpm * rpm_mult``; ``radius``, ``hub_rad``; ``bl_thp`` -> ``rotor.pitch`` and
  ``str_tw`` -> ``twist`` with the sign changed (wind-turbine twist is positive towards feather,
  the deck's positive nose-up about x); ``precone`` -> ``rotor.precone`` with the same sign
  (both radii are measured along the coned blade axis, as the deck's);
  ``hub_conn`` 1 -> hingeless, 3 -> root ux and rx fixed, the rest free; 2 (free-free) and
  towers (``beam_type`` 2) are refused;
* every property multiplied by its scaling factor; ``flp_iner`` -> Jy, ``edge_iner`` -> Jz,
  Jx = Jy + Jz (BModes's section inertias are about the reference axis, as the deck's);
* chordwise offsets (positive towards the trailing edge) -> y = -offset: the centre of mass
  becomes ``cg``, the tension and shear centres become the coupled 6x6 stiffness about the
  reference line (:func:`bladecli.interop.transform.stiffness_at_reference`);
* BModes is an Euler-Bernoulli model: the shear stiffnesses are made rigid,
  GA = SHEAR_RIGIDITY * max(EIy, EIz, GJ) / L^2 per row;
* the tip mass becomes a point mass at span 1 with its full inertia about its own centre (the
  BModes inertias are about the tip-section reference axes: the parallel-axis terms of the
  offset ``cm_loc`` are removed); an axial offset ``cm_axial`` is refused.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from bladecli.deck.schema import inertia_problem
from bladecli.errors import DeckError
from bladecli.interop.deckwriter import ConvertedDeck, Path_, build_deck
from bladecli.interop.transform import (
    inertia_about_cg,
    section_row,
    stiffness_at_reference,
    wt_tensor,
    wt_vector,
)
from bladecli.limits import elements_problem
from bladecli.model.sections import twist_rotation
from bladecli.textio import read_text

SHEAR_RIGIDITY = 1.0e6
"""GA L^2 / max(EI, GJ) given to the (rigid) shear stiffness of an imported Euler-Bernoulli row:
the shear flexibility changes the frequencies by about (beta_n L)^2 / SHEAR_RIGIDITY."""

PRECONE_LIMIT_DEG = 45.0
"""Largest |precone| a deck accepts (``rotor.precone``), deg."""

SECTION_COLUMNS: tuple[str, ...] = (
    "sec_loc",
    "str_tw",
    "tw_iner",
    "mass_den",
    "flp_iner",
    "edge_iner",
    "flp_stff",
    "edge_stff",
    "tor_stff",
    "axial_stff",
    "cg_offst",
    "sc_offst",
    "tc_offst",
)
"""Columns of a BModes section-property file, in order."""

_SYNONYMS = {"romg": "rot_rpm", "romg_mult": "rpm_mult"}
_FLOATS = (
    "rot_rpm",
    "rpm_mult",
    "radius",
    "hub_rad",
    "precone",
    "bl_thp",
    "tip_mass",
    "cm_loc",
    "ixx_tip",
    "iyy_tip",
    "izz_tip",
    "ixy_tip",
    "izx_tip",
    "iyz_tip",
    "sec_mass_mult",
    "flp_iner_mult",
    "lag_iner_mult",
    "flp_stff_mult",
    "edge_stff_mult",
    "tor_stff_mult",
    "axial_stff_mult",
    "cg_offst_mult",
    "sc_offst_mult",
    "tc_offst_mult",
)
_INTS = ("beam_type", "hub_conn", "id_mat", "nselt")
_OPTIONAL = {"cm_axial": "0.0"}
_IGNORED = ("echo", "modepr", "tabdelim", "mid_node_tw")
"""Output controls of BModes: they do not describe the blade."""

_KNOWN = (*_FLOATS, *_INTS, *_OPTIONAL, "sec_props_file")


def _canonical(label_token: str) -> str:
    """The parameter name of a label token (``romg:`` -> ``rot_rpm``)."""
    label = label_token.rstrip(":")
    return _SYNONYMS.get(label.lower(), label)


_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$")
_BOOLEAN = re.compile(r"^['\"]?(t|f|true|false)['\"]?$", re.IGNORECASE)
_LABEL = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*:?$")


@dataclass(frozen=True)
class Entry:
    """One value of the main file.

    Attributes:
        text: the value as written (first field of its line, quotes removed).
        line: 1-based line number.
    """

    text: str
    line: int


@dataclass(frozen=True)
class MainFile:
    """The parsed main file (values still as text, keyed by canonical label).

    Attributes:
        path: the file.
        title: its second line.
        entries: label -> value and line.
        el_loc: element boundary positions (fractions of the blade length).
        el_loc_line: line of el_loc.
        encoding_note: None for a UTF-8 file, else how it was decoded (`bladecli.textio`).
    """

    path: Path
    title: str
    entries: dict[str, Entry]
    el_loc: tuple[float, ...]
    el_loc_line: int
    encoding_note: str | None = None


@dataclass(frozen=True)
class SectionFile:
    """The parsed section-property file.

    Attributes:
        path: the file.
        title: its first line.
        table: (n, 13) values in the order of SECTION_COLUMNS (SI, degrees).
        lines: (n,) 1-based line number of every row.
        encoding_note: None for a UTF-8 file, else how it was decoded (`bladecli.textio`).
    """

    path: Path
    title: str
    table: np.ndarray
    lines: tuple[int, ...]
    encoding_note: str | None = None


def _fail(path: Path, line: int | None, problem: str) -> DeckError:
    where = f", line {line}" if line is not None else ""
    return DeckError(f"Invalid BModes file `{path}`{where}: {problem}.")


def _read_lines(path: Path, what: str) -> tuple[list[str], str | None]:
    """The lines of a BModes file (UTF-8, or Windows-1252 with a note) and the note."""
    source = read_text(path, f"BModes {what}", fallback=True)
    return source.lines(), source.note


def _float(text: str) -> float:
    return float(text.strip("'\"").replace("d", "e").replace("D", "E"))


def _element_count(path: Path, entry: Entry) -> int:
    """The number of elements ``nselt`` (needed to read el_loc), within the mesh limit."""
    try:
        value = _float(entry.text)
    except ValueError:
        value = math.nan
    if not (value.is_integer() and value >= 1):
        raise _fail(path, entry.line, f"`nselt` must be an integer >= 1, got `{entry.text}`")
    problem = elements_problem(int(value))
    if problem is not None:
        raise _fail(path, entry.line, f"nselt: {problem}")
    return int(value)


def _first_field(line: str) -> tuple[str, str] | None:
    """(value, rest of the line) when the line is ``value label ...``, else None."""
    stripped = line.strip()
    if not stripped:
        return None
    if stripped[0] in "'\"":
        end = stripped.find(stripped[0], 1)
        if end < 0:
            return None
        return stripped[1:end], stripped[end + 1 :]
    parts = stripped.split(None, 1)
    if len(parts) < 2 or not (_NUMBER.match(parts[0]) or _BOOLEAN.match(parts[0])):
        return None
    return parts[0], parts[1]


def read_main(path: Path) -> MainFile:
    """Parse a BModes main file (v3, or v1 without ``cm_axial``).

    Args:
        path: the ``.bmi`` file.

    Returns:
        The values by label, with their line numbers.

    Raises:
        DeckError: unreadable file, a parameter missing or given twice, an unknown parameter,
            or a bad ``el_loc`` list; the message names the file, the line and the parameter.
    """
    lines, note = _read_lines(path, "main file")
    if len(lines) < 3:
        raise _fail(path, None, "the file is too short to be a BModes main input file")
    entries: dict[str, Entry] = {}
    el_loc: tuple[float, ...] | None = None
    el_loc_line = 0
    index = 2  # line 1 is the banner, line 2 the title
    while index < len(lines):
        text = lines[index]
        number = index + 1
        index += 1
        if "el_loc" in text and _first_field(text) is None:
            if "nselt" not in entries:
                raise _fail(path, number, "el_loc comes before nselt (number of elements)")
            count = _element_count(path, entries["nselt"]) + 1
            while index < len(lines) and not lines[index].strip():
                index += 1
            if index >= len(lines):
                raise _fail(path, number, "the el_loc values are missing after this line")
            el_loc_line = index + 1
            tokens = lines[index].split()
            index += 1
            try:
                values = [_float(t) for t in tokens[:count]]
            except ValueError:
                raise _fail(
                    path,
                    el_loc_line,
                    f"el_loc must be {count} numbers, got `{lines[el_loc_line - 1].strip()}`",
                ) from None
            if len(values) < count:
                raise _fail(
                    path,
                    el_loc_line,
                    f"el_loc must list nselt + 1 = {count} element boundaries, got {len(values)}",
                )
            el_loc = tuple(values)
            break  # what follows (tower support) does not apply to a blade
        field = _first_field(text)
        tokens = text.split()
        if field is None and len(tokens) >= 2 and _canonical(tokens[1]) in _KNOWN:
            field = (tokens[0].strip("'\""), " ".join(tokens[1:]))  # e.g. an unquoted file name
        if field is None:
            continue
        value, rest = field
        label_token = rest.split()[0] if rest.split() else ""
        if not _LABEL.match(label_token):
            continue
        label = label_token.rstrip(":")
        key = _canonical(label_token)
        if key.lower() in _IGNORED:
            continue
        if key not in _KNOWN:
            raise _fail(
                path,
                number,
                f"unknown parameter `{label}`; a BModes blade main file has {', '.join(_KNOWN)}",
            )
        if key in entries:
            raise _fail(path, number, f"`{key}` is given twice (first at line {entries[key].line})")
        entries[key] = Entry(value, number)
    for key in (*_FLOATS, *_INTS, "sec_props_file"):
        if key not in entries:
            raise _fail(
                path,
                None,
                f"the parameter `{key}` is missing (each data line is a "
                "value followed by its label, e.g. `1  hub_conn`)",
            )
    if el_loc is None:
        raise _fail(
            path,
            None,
            "the element boundaries el_loc are missing (the line after "
            "`Distance of element boundary nodes ... el_loc()`)",
        )
    return MainFile(path, lines[1].strip(), entries, el_loc, el_loc_line, note)


def read_section_file(path: Path) -> SectionFile:
    """Parse a BModes section-property file.

    Args:
        path: the file named by ``sec_props_file``.

    Returns:
        The table of stations.

    Raises:
        DeckError: unreadable file, missing ``n_secs``, unexpected columns, or a row that is not
            13 numbers; the message names the file and the line.
    """
    lines, note = _read_lines(path, "section-property file")
    n_secs = None
    start = 0
    for i, text in enumerate(lines[1:], start=2):
        field = _first_field(text)
        if field and field[1].split() and field[1].split()[0].rstrip(":") == "n_secs":
            try:
                n_secs = int(field[0])
            except ValueError:
                raise _fail(path, i, f"n_secs must be an integer, got `{field[0]}`") from None
            start = i
            break
    if n_secs is None or n_secs < 1:
        raise _fail(
            path,
            None,
            "no `n_secs` line (number of stations, e.g. `21  n_secs`) with a positive count",
        )
    header_line = None
    for i in range(start, len(lines)):
        tokens = lines[i].split()
        if tokens and tokens[0] in ("sec_loc", "span_loc"):
            header_line = i + 1
            names = [t.lower() for t in tokens[1:13]]
            if names != list(SECTION_COLUMNS[1:]):
                raise _fail(
                    path,
                    header_line,
                    f"the columns must be {' '.join(SECTION_COLUMNS)}, got `{lines[i].strip()}`",
                )
            break
    if header_line is None:
        raise _fail(path, None, "no column-name line starting with `sec_loc`")
    rows: list[list[float]] = []
    numbers: list[int] = []
    i = header_line
    while i < len(lines) and len(rows) < n_secs:
        tokens = lines[i].split()
        i += 1
        if not tokens or tokens[0].startswith("("):
            continue  # blank line or the units line
        try:
            values = [_float(t) for t in tokens[:13]]
        except ValueError:
            values = []
        if len(values) != 13:
            raise _fail(
                path,
                i,
                f"station {len(rows) + 1} of n_secs = {n_secs} must be 13 "
                f"numbers ({' '.join(SECTION_COLUMNS)}), got `{lines[i - 1].strip()}`",
            )
        rows.append(values)
        numbers.append(i)
    if len(rows) < n_secs:
        raise _fail(path, None, f"n_secs = {n_secs} stations announced, only {len(rows)} found")
    return SectionFile(path, lines[0].strip(), np.array(rows), tuple(numbers), note)


def _get_float(main: MainFile, key: str) -> float:
    entry = main.entries.get(key) or Entry(_OPTIONAL[key], 0)
    try:
        value = _float(entry.text)
    except ValueError:
        raise _fail(
            main.path, entry.line, f"`{key}` must be a number, got `{entry.text}`"
        ) from None
    if not np.isfinite(value):
        raise _fail(main.path, entry.line, f"`{key}` must be finite, got `{entry.text}`")
    return value


def _get_int(main: MainFile, key: str) -> int:
    entry = main.entries[key]
    try:
        return int(entry.text)
    except ValueError:
        raise _fail(
            main.path, entry.line, f"`{key}` must be an integer, got `{entry.text}`"
        ) from None


def _check_sections(sec: SectionFile) -> None:
    """Spans and signs of the raw table, with line numbers."""
    spans = sec.table[:, 0]
    for k, (span, line) in enumerate(zip(spans, sec.lines, strict=True)):
        if not 0.0 <= span <= 1.0:
            raise _fail(
                sec.path,
                line,
                f"sec_loc = {span:g} must be within [0, 1] (fraction of "
                "the blade length from the root)",
            )
        if k and span < spans[k - 1]:
            raise _fail(
                sec.path,
                line,
                f"sec_loc = {span:g} is below the previous station's "
                f"{spans[k - 1]:g}; stations must go from root to tip",
            )
        if k >= 2 and span == spans[k - 1] == spans[k - 2]:
            raise _fail(
                sec.path,
                line,
                f"third station at sec_loc = {span:g}; at most two may "
                "share a position (a step change)",
            )
    if spans.size > 1 and (spans[0] != 0.0 or spans[-1] != 1.0):
        bad = sec.lines[0] if spans[0] != 0.0 else sec.lines[-1]
        raise _fail(
            sec.path,
            bad,
            "the stations must start at sec_loc = 0 and end at 1, got "
            f"{spans[0]:g} ... {spans[-1]:g}",
        )


# a value such as 1e300 times its multiplier overflows: the deck validation of build_deck
# refuses the result, naming the field, and numpy's warnings would only clutter that message
@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def bmodes_to_deck(path: str | Path, *, auto_mesh: bool = False) -> ConvertedDeck:
    """Convert a BModes blade (main file and section-property file) to a deck.

    Args:
        path: the BModes main file (``.bmi``).
        auto_mesh: write ``mesh: auto`` (element boundaries on every table row) instead of
            the file's ``nselt`` elements.

    Returns:
        The validated deck, its commented YAML text and the list of conversions made.

    Raises:
        DeckError: a file cannot be read or parsed, or it describes something the deck cannot
            express (tower, |precone| >= 45 deg, free-free root, axial tip-mass offset,
            composite material);
            the message names the file, the line and the parameter.
    """
    main = read_main(Path(path))
    p = main.path
    e = main.entries

    def at(key: str) -> int | None:
        return e[key].line if key in e else None

    beam_type = _get_int(main, "beam_type")
    if beam_type != 1:
        raise _fail(
            p,
            at("beam_type"),
            f"beam_type = {beam_type}: "
            + ("a tower" if beam_type == 2 else "unknown type")
            + "; bladecli models rotating blades only (beam_type 1)",
        )
    id_mat = _get_int(main, "id_mat")
    if id_mat != 1:
        raise _fail(
            p,
            at("id_mat"),
            f"id_mat = {id_mat}; only isotropic sections (id_mat 1) are defined in BModes",
        )
    precone = _get_float(main, "precone")
    if not abs(precone) < PRECONE_LIMIT_DEG:
        raise _fail(
            p,
            at("precone"),
            f"precone = {precone:g} deg; a deck's precone must lie strictly between "
            f"-{PRECONE_LIMIT_DEG:g} and {PRECONE_LIMIT_DEG:g} deg",
        )
    hub_conn = _get_int(main, "hub_conn")
    root: Any
    if hub_conn == 1:
        root = "hingeless"
    elif hub_conn == 3:
        root = {
            "ux": "fixed",
            "uy": "free",
            "uz": "free",
            "rx": "fixed",
            "ry": "free",
            "rz": "free",
        }
    else:
        raise _fail(
            p,
            at("hub_conn"),
            f"hub_conn = {hub_conn}"
            + ("" if hub_conn != 2 else " (free-free)")
            + "; a rotating blade needs its root to carry the centrifugal force: "
            "allowed are 1 (cantilevered) and 3 (axial and torsion constraints)",
        )
    rot_rpm, rpm_mult = _get_float(main, "rot_rpm"), _get_float(main, "rpm_mult")
    rpm = rot_rpm * rpm_mult
    if rpm < 0:
        raise _fail(
            p, at("rot_rpm"), f"the rotor speed rot_rpm x rpm_mult = {rpm:g} rpm must be >= 0"
        )
    radius, hub_rad = _get_float(main, "radius"), _get_float(main, "hub_rad")
    if not radius > hub_rad >= 0.0:
        raise _fail(
            p,
            at("radius"),
            f"need radius > hub_rad >= 0, got radius = {radius:g} m and hub_rad = {hub_rad:g} m",
        )
    length = radius - hub_rad
    nselt = _get_int(main, "nselt")
    loc = np.array(main.el_loc)
    if nselt < 1 or loc[0] != 0.0 or loc[-1] != 1.0 or np.any(np.diff(loc) <= 0):
        raise _fail(
            p,
            main.el_loc_line,
            f"el_loc must rise strictly from 0 to 1 over nselt + 1 = {nselt + 1} values",
        )
    mult = {k: _get_float(main, k) for k in _FLOATS if k.endswith("_mult") and k != "rpm_mult"}
    for key in (
        "sec_mass_mult",
        "flp_stff_mult",
        "edge_stff_mult",
        "tor_stff_mult",
        "axial_stff_mult",
    ):
        if mult[key] <= 0:
            raise _fail(p, at(key), f"`{key}` = {mult[key]:g} must be > 0")
    for key in ("flp_iner_mult", "lag_iner_mult"):
        if mult[key] < 0:
            raise _fail(p, at(key), f"`{key}` = {mult[key]:g} must be >= 0")

    sec_name = e["sec_props_file"].text
    sec_path = Path(sec_name) if Path(sec_name).is_absolute() else p.parent / sec_name
    sec = read_section_file(sec_path)
    _check_sections(sec)
    t = sec.table
    rows: list[dict[str, Any]] = []
    comments: dict[Path_, str] = {}
    for k in range(t.shape[0]):
        line = sec.lines[k]
        m = t[k, 3] * mult["sec_mass_mult"]
        flp = t[k, 4] * mult["flp_iner_mult"]
        edge = t[k, 5] * mult["lag_iner_mult"]
        ei_flap = t[k, 6] * mult["flp_stff_mult"]
        ei_edge = t[k, 7] * mult["edge_stff_mult"]
        gj = t[k, 8] * mult["tor_stff_mult"]
        ea = t[k, 9] * mult["axial_stff_mult"]
        checks = (
            ("mass_den", m),
            ("flp_stff", ei_flap),
            ("edge_stff", ei_edge),
            ("tor_stff", gj),
            ("axial_stff", ea),
        )
        for name, value in checks:
            if not value > 0:
                raise _fail(sec.path, line, f"{name} x its multiplier = {value:g} must be > 0")
        if flp < 0 or edge < 0:
            raise _fail(sec.path, line, "flp_iner and edge_iner must be >= 0")
        if flp + edge <= 0:
            raise _fail(
                sec.path,
                line,
                "flp_iner + edge_iner = 0: bladecli needs a torsional "
                "inertia Jx = flp_iner + edge_iner > 0 at every station",
            )
        ga = SHEAR_RIGIDITY * max(ei_flap, ei_edge, gj) / (length * length)  # inf, not raise
        D_centres = np.diag([ea, ga, ga, gj, ei_flap, ei_edge])
        # chordwise offsets, positive towards the trailing edge: y = -offset
        y_cg = -t[k, 10] * mult["cg_offst_mult"]
        y_sc = -t[k, 11] * mult["sc_offst_mult"]
        y_tc = -t[k, 12] * mult["tc_offst_mult"]
        D = stiffness_at_reference(D_centres, (y_tc, 0.0), (y_sc, 0.0))
        theta_s, theta_i = -t[k, 1], -t[k, 2]
        R = twist_rotation(np.deg2rad(theta_i - theta_s))
        J = R @ np.diag([flp + edge, flp, edge]) @ R.T
        problem = inertia_problem(inertia_about_cg(m, J, (y_cg, 0.0)))
        if problem is not None:
            raise _fail(
                sec.path,
                line,
                "the section inertias are about the reference axis; "
                f"less the parallel-axis term of cg_offst = {t[k, 10]:g} m the inertia "
                f"about the centre of mass {problem} (edge_iner must be at least "
                "mass_den * cg_offst^2)",
            )
        row: dict[str, Any] = {"span": float(t[k, 0]), "m": float(m)}
        row.update(section_row(D=D, J=J, cg=(y_cg, 0.0), twist_deg=theta_s))
        rows.append(row)
        comments[("sections", len(rows) - 1)] = f"{sec.path.name} line {line}"

    masses, mass_notes = _tip_mass(main, float(t[-1, 1]), float(rows[-1]["twist"]))
    data: dict[str, Any] = {
        "schema_version": 1,
        "name": main.title or p.stem,
        "description": f"Imported from BModes main file {p.name} and section properties "
        f"{sec.path.name}.",
        "rotor": {
            "radius": radius,
            "root_radius": hub_rad,
            "rpm": rpm,
            "root": root,
            "pitch": -_get_float(main, "bl_thp"),
            "precone": precone,
        },
        "mesh": "auto" if auto_mesh else {"elements": nselt},
        "sections": rows,
    }
    if masses:
        data["masses"] = masses
        comments[("masses", 0)] = f"{p.name} tip-mass block, lines {at('tip_mass')}-{at('iyz_tip')}"
    comments.update(
        {
            ("rotor", "radius"): f"radius, line {at('radius')}",
            ("rotor", "root_radius"): f"hub_rad, line {at('hub_rad')}",
            ("rotor", "rpm"): f"rot_rpm x rpm_mult = {rot_rpm:g} x {rpm_mult:g}",
            ("rotor", "root"): f"hub_conn = {hub_conn}, line {at('hub_conn')}",
            ("rotor", "pitch"): f"-bl_thp, line {at('bl_thp')}",
            ("rotor", "precone"): f"precone, line {at('precone')}",
        }
    )
    if auto_mesh:
        comments[("mesh",)] = f"--auto-mesh: instead of nselt = {nselt}, line {at('nselt')}"
    else:
        comments[("mesh", "elements")] = f"nselt, line {at('nselt')} (el_loc spacing not kept)"
    notes = [
        f"rotor speed = rot_rpm x rpm_mult = {rot_rpm:g} x {rpm_mult:g} = {rpm:g} rpm",
        f"precone = {precone:g} deg, same sign as BModes' (and ElastoDyn's PreCone): positive "
        "lifts the blade axis toward the rotor's angular velocity (downwind on a wind turbine); "
        "radius and hub_rad are measured along the coned blade axis, as the deck's",
        "twist = -str_tw and pitch = -bl_thp: BModes angles are positive towards feather, "
        "the deck's positive nose-up about x (leading edge towards +z)",
        "chordwise offsets (positive towards the trailing edge) become y = -offset; the cg "
        "offset becomes `cg`, the tension-centre and shear-centre offsets the couplings "
        "D16 = -EA y_tc, D66 = EIz + EA y_tc^2, D34 = GAz y_sc, D44 = GJ + GAz y_sc^2 "
        "(docs/interop.md)",
        "Jy = flp_iner, Jz = edge_iner, Jx = flp_iner + edge_iner (about the reference axis)",
        f"Euler-Bernoulli source: GAy = GAz = {SHEAR_RIGIDITY:.0e} max(EIy, EIz, GJ) / L^2 "
        "(rigid in shear)",
        "scaling factors (sec_mass_mult ... tc_offst_mult) applied to every station",
        (f"mesh: auto (--auto-mesh; element boundaries on every table row), not nselt = "
         f"{nselt}" if auto_mesh else
         f"mesh: nselt = {nselt} elements; bladecli spaces them uniformly between table "
         "steps, the el_loc positions are not kept"),
        "BModes output controls (Echo, modepr, TabDelim, mid_node_tw) are not part of the deck",
        *mass_notes,
    ]
    header = [
        f"bladecli deck imported from BModes main file {p.name}",
        f"(section properties {sec.path.name}) by `blade import bmodes`.",
    ]
    warnings = [n for n in (main.encoding_note, sec.encoding_note) if n is not None]
    return build_deck(
        data,
        source=p,
        kind="BModes",
        header=header,
        notes=notes,
        comments=comments,
        warnings=warnings,
    )


def _tip_mass(
    main: MainFile, str_tw_tip: float, deck_twist_tip: float
) -> tuple[list[dict[str, Any]], list[str]]:
    """The BModes tip-mass block as deck point masses (none when tip_mass and inertias are 0)."""
    p = main.path
    e = main.entries
    mass = _get_float(main, "tip_mass")
    names = ("ixx_tip", "iyy_tip", "izz_tip", "ixy_tip", "izx_tip", "iyz_tip")
    ixx, iyy, izz, ixy, izx, iyz = (_get_float(main, k) for k in names)
    cm_loc, cm_axial = _get_float(main, "cm_loc"), _get_float(main, "cm_axial")
    if mass == 0.0:
        if any((ixx, iyy, izz, ixy, izx, iyz)):
            raise _fail(
                p,
                e["tip_mass"].line,
                "tip_mass = 0 but tip inertias are given; a point mass needs a mass > 0",
            )
        return [], []
    if mass < 0:
        raise _fail(p, e["tip_mass"].line, f"tip_mass = {mass:g} kg must be >= 0")
    if cm_axial != 0.0:
        raise _fail(
            p,
            e["cm_axial"].line,
            f"cm_axial = {cm_axial:g} m: a tip mass beyond the "
            "blade tip cannot be expressed in a deck (point masses sit on the blade, "
            "with a cg offset [y, z] in the section plane); only 0 can be imported",
        )
    # tensor in BModes tip-section axes (x flapwise, y chordwise to the trailing edge, z span),
    # about the reference axes; off-diagonals are minus the products of inertia
    J_ref_wt = np.array([[ixx, -ixy, -izx], [-ixy, iyy, -iyz], [-izx, -iyz, izz]])
    f_wt = np.array([0.0, cm_loc, 0.0])
    # from the BModes tip-section axes (twisted by str_tw) to the deck's axes at the tip
    R = twist_rotation(np.deg2rad(-str_tw_tip - deck_twist_tip))
    J_ref = R @ wt_tensor(J_ref_wt) @ R.T
    f = R @ wt_vector(f_wt)
    J_cm = J_ref - mass * (float(f @ f) * np.eye(3) - np.outer(f, f))
    J_cm = 0.5 * (J_cm + J_cm.T)
    problem = inertia_problem(J_cm)
    if problem is not None:
        raise _fail(
            p,
            e["ixx_tip"].line,
            "the tip inertias (ixx_tip .. iyz_tip, from this "
            "line) are about the tip-section "
            "reference axes; less the parallel-axis terms of the offset cm_loc = "
            f"{cm_loc:g} m the inertia about the mass's own centre {problem}",
        )
    # the subtraction leaves round-off (-1e-18) on a moment that is exactly 0
    np.fill_diagonal(J_cm, np.maximum(np.diag(J_cm), 0.0))
    entry: dict[str, Any] = {"span": 1.0, "m": mass, "cg": [float(f[1]), float(f[2])]}
    off = J_cm - np.diag(np.diag(J_cm))
    if np.any(np.abs(off) > 1e-12 * max(float(np.abs(J_cm).max()), 1e-300)):
        entry["inertia"] = [[float(v) for v in r] for r in J_cm]
    else:
        entry.update({"Jx": float(J_cm[0, 0]), "Jy": float(J_cm[1, 1]), "Jz": float(J_cm[2, 2])})
    notes = [
        "tip mass: cm_loc (chordwise, towards the trailing edge) -> cg y = -cm_loc; the tip "
        "inertias, about the tip-section reference axes (ixx lag, iyy flap, izz torsion, "
        "products ixy, izx, iyz), become the tensor about the mass's own centre in deck axes "
        "(x = z_tip, y = -y_tip, z = x_tip; off-diagonal entries = minus the products; "
        "parallel-axis terms of cm_loc removed)",
    ]
    return [entry], notes
