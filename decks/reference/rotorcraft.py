"""The rotorcraft decks of the gallery: UH-60A and SA 330 Research Puma main-rotor blades.

Called by ``decks/reference/build.py`` (the gallery's single build script). Every number of a
deck is read from a file copied unchanged into ``tests/data/uh60a/`` or ``tests/data/puma/``
(their PROVENANCE.md names repository, commit, path, report and licence); the only numbers
written here are stated assumptions (`ASSUMED`), each with its reason.

The hub: the true hub of each blade (hinge radii and order, pitch bearing, lag damper) is kept
as data (`Hub`, read from the sources) and written in the deck header; `rotor_mapping` turns it
into the deck's ``rotor.hub``: each hinge at its own radius and in its order, the lag damper on
the lag hinge, the elastic blade (``rotor.root_radius``) starting at the outermost hinge.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
UH60A = ROOT / "tests" / "data" / "uh60a"
PUMA = ROOT / "tests" / "data" / "puma"

MM = 1000.0
"""Millimetres per metre (the Davis tables are in mm)."""

UH60A_RPM = 258.0
"""Nominal speed of the UH-60A rotor, rev/min (27.0 rad/s; issue 26). No copied file gives it:
the fan plot is against the ratio to it."""

ASSUMED_RIGID_PITCH_LINK = None
"""Pitch-link stiffness of every rotorcraft deck: None, a rigid link (pitch fixed at the root,
``root: articulated``). No copied file gives it. For the UH-60A the rigid link puts the torsion
mode 2.6-3.5% above the digitized one at 0.5-0.8 of the speed (docs/reference-rotorcraft.md); a
finite link lowers it (about 3e5 N m/rad would meet the digitized curve at 0.5), but that value
would be a fit to the curve the deck is checked against, so the rigid link stays; MBDyn's Puma
model marks its pitch-link length FIXME."""


# ---------------------------------------------------------------- reading the copied files


def read_columns(path: Path) -> np.ndarray:
    """Numeric rows of a whitespace table, lines starting with ``#`` skipped.

    Returns:
        (rows, columns) array.
    """
    rows = [
        [float(v) for v in line.split()]
        for line in path.read_text(encoding="utf-8").splitlines()
        if line.strip() and not line.lstrip().startswith("#")
    ]
    return np.array(rows, dtype=float)


def matlab_table(text: str, name: str) -> np.ndarray:
    """The numeric matrix ``name = [ ... ];`` of an Octave script (``%`` comments skipped)."""
    match = re.search(rf"^{re.escape(name)}\s*=\s*\[(.*?)\];", text, re.S | re.M)
    if match is None:
        raise ValueError(f"no table {name} in the Octave script")
    rows = [
        [float(v) for v in line.split()]
        for line in match.group(1).splitlines()
        if line.strip() and not line.lstrip().startswith("%")
    ]
    return np.array(rows, dtype=float)


def matlab_scalar(text: str, name: str) -> float:
    """The number of ``name = 0.269;`` (Octave) or ``set: real name = 0.269;`` (MBDyn)."""
    match = re.search(rf"^(?:set:\s*real\s+)?{re.escape(name)}\s*=\s*([-+0-9.eE]+)\s*;",
                      text, re.M)
    if match is None:
        raise ValueError(f"no scalar {name}")
    return float(match.group(1))


def dymore_sections(path: Path) -> dict[str, np.ndarray]:
    """The sectional table of a Dymore beam property (``@CURVILINEAR_COORDINATE`` blocks).

    Returns:
        arrays by name: ``s`` (m along the beam), ``EA``, ``EI_flap``, ``EI_lag``, ``GJ``,
        ``GA`` (the first shearing stiffness), ``m``, ``cg`` (first coordinate of the centre of
        mass, m).
    """
    text = path.read_text(encoding="utf-8")
    body = text[text.index("@BEAM_PROPERTY_DEFINITION"):text.index("AERODYNAMIC_DEFINITION")]
    number = r"([-+]?[0-9.]+e[-+][0-9]+)"
    blocks = re.findall(
        r"@CURVILINEAR_COORDINATE\s*\{\s*" + number + r"\s*\}\s*\{(.*?)\n\s*\}", body, re.S)
    out: dict[str, list[float]] = {k: [] for k in ("s", "EA", "EI_flap", "EI_lag", "GJ", "GA",
                                                   "m", "cg")}

    def field(block: str, key: str) -> list[float]:
        found = re.search(rf"@{key}\s*\{{([^}}]*)\}}", block)
        if found is None:
            raise ValueError(f"Dymore block without {key}")
        return [float(v) for v in found.group(1).split(",")]

    for s, block in blocks:
        out["s"].append(float(s))
        out["EA"].append(field(block, "AXIAL_STIFFNESS")[0])
        flap, lag, _ = field(block, "BENDING_STIFFNESSES")
        out["EI_flap"].append(flap)
        out["EI_lag"].append(lag)
        out["GJ"].append(field(block, "TORSIONAL_STIFFNESS")[0])
        out["GA"].append(field(block, "SHEARING_STIFFNESSES")[0])
        out["m"].append(field(block, "MASS_PER_UNIT_SPAN")[0])
        out["cg"].append(field(block, "CENTRE_OF_MASS_LOCATION")[0])
    return {k: np.array(v) for k, v in out.items()}


# ---------------------------------------------------------------- tables with steps


@dataclass(frozen=True)
class Table:
    """A spanwise property: linear between its points, a repeated station is a step.

    Attributes:
        x: stations, m, non-decreasing (a station listed twice: inboard value first).
        v: values at the stations.
        source: the file (and column) it comes from, for the header.
    """

    x: np.ndarray
    v: np.ndarray
    source: str

    @classmethod
    def of(cls, columns: np.ndarray, source: str, x_div: float = 1.0, v_div: float = 1.0,
           column: int = 1, v_scale: float = 1.0) -> Table:
        """Column 0 over ``x_div`` (1000: mm to m), ``column`` times ``v_scale`` over
        ``v_div``."""
        return cls(columns[:, 0] / x_div, columns[:, column] * v_scale / v_div, source)

    def _at(self, r: float, side: str) -> float:
        """Value at r approached from the ``left`` or the ``right``; constant beyond the ends."""
        x, v = self.x, self.v
        if r <= x[0]:
            return float(v[0])
        if r >= x[-1]:
            return float(v[-1])
        hits = np.flatnonzero(np.isclose(x, r, rtol=0.0, atol=1e-9))
        if hits.size:
            return float(v[hits[0]] if side == "left" else v[hits[-1]])
        k = int(np.searchsorted(x, r, side="right"))
        t = (r - x[k - 1]) / (x[k] - x[k - 1])
        return float(v[k - 1] + t * (v[k] - v[k - 1]))

    def left(self, r: float) -> float:
        return self._at(r, "left")

    def right(self, r: float) -> float:
        return self._at(r, "right")


def section_rows(tables: dict[str, Table], derived: Callable[[dict[str, float]], dict[str, Any]],
                 r0: float, tip: float) -> tuple[list[dict[str, Any]], list[float]]:
    """Deck rows on the union of the tables' stations, two rows where any property steps.

    Args:
        tables: property tables by name (m of radius).
        derived: turns one station's table values (and its radius ``r``) into a deck row
            (without ``span``).
        r0: radius of the blade root (span 0), m.
        tip: radius of the tip (span 1), m.

    Returns:
        The rows (with ``span``) and the radius of each row, m.
    """
    stations = sorted({round(float(x), 9) for t in tables.values() for x in t.x
                       if r0 < x < tip} | {r0, tip})
    rows: list[dict[str, Any]] = []
    radii: list[float] = []
    for r in stations:
        left = {k: t.left(r) for k, t in tables.items()}
        right = {k: t.right(r) for k, t in tables.items()}
        sides = [right] if r == r0 else [left] if r == tip else (
            [left] if left == right else [left, right])
        for values in sides:
            span = round((r - r0) / (tip - r0), 12)
            rows.append({"span": span, **derived({**values, "r": r})})
            radii.append(r)
    return rows, radii


# ---------------------------------------------------------------- hubs


@dataclass(frozen=True)
class Hinge:
    """One hinge of a hub: its axis (``flap``, ``lag``) and radius from the shaft, m."""

    axis: str
    radius: float


@dataclass(frozen=True)
class Hub:
    """A hub as the sources give it, ready for a hub description of the deck.

    Attributes:
        hinges: inboard to outboard.
        pitch_bearing: radius of the pitch bearing, m, or None where no file gives it.
        lag_damper: linear lag damper on the lag hinge, N m s/rad (0: none given).
        pitch_link: pitch-link (root torsion) stiffness, N m/rad, None for a rigid link (no
            pitch bearing in the deck: the pitch fixed at the blade root).
        root_radius: where the elastic blade starts (``rotor.root_radius``), m: the
            outermost hinge.
        note: how the hub was read and what the deck makes of it.
    """

    hinges: tuple[Hinge, ...]
    pitch_bearing: float | None
    lag_damper: float
    pitch_link: float | None
    root_radius: float
    note: str


def rotor_mapping(hub: Hub, radius: float, rpm: float) -> dict[str, Any]:
    """The deck's ``rotor`` with its ``hub``: the hinges inboard to outboard, the lag damper
    on the lag hinge, a pitch bearing only with a pitch-link stiffness.

    Raises:
        ValueError: a hinge, or a pitch bearing with a stiffness, outboard of the blade root
            (``rotor.hub`` has them between the rotation axis and the root).
    """
    hinges = []
    for h in hub.hinges:
        if h.radius > hub.root_radius:
            raise ValueError(f"{h.axis} hinge at {h.radius:g} m outboard of the blade root")
        hinge: dict[str, Any] = {"axis": h.axis, "radius": h.radius}
        if h.axis == "lag" and hub.lag_damper > 0:
            hinge["damper"] = hub.lag_damper
        hinges.append(hinge)
    rotor_hub: dict[str, Any] = {"hinges": hinges}
    if hub.pitch_link is not None:
        if hub.pitch_bearing is None or hub.pitch_bearing > hub.root_radius:
            raise ValueError("a pitch-link stiffness needs a pitch bearing inboard of the root")
        rotor_hub["pitch_bearing"] = {"radius": hub.pitch_bearing, "stiffness": hub.pitch_link}
    return {
        "rotor": {"radius": radius, "root_radius": hub.root_radius, "rpm": rpm,
                  "root": "articulated", "hub": rotor_hub, "pitch": 0.0, "blades": 4,
                  "kind": "rotorcraft", "precone_origin": "root"},
    }


def hub_lines(hub: Hub) -> list[str]:
    """Header text recording the true hub."""
    hinges = ", ".join(f"{h.axis} hinge at r = {h.radius:g} m" for h in hub.hinges)
    bearing = ("pitch bearing at r = " + f"{hub.pitch_bearing:g} m" if hub.pitch_bearing
               else "pitch bearing radius not given by the sources")
    return [f"Hub (inboard to outboard): {hinges}; {bearing}. {hub.note}"]


# ---------------------------------------------------------------- the UH-60A


def uh60a_data() -> dict[str, Any]:
    """Every table of the UH-60A deck, read from tests/data/uh60a/."""
    def dat(name: str) -> np.ndarray:
        return read_columns(UH60A / f"{name}.dat")

    mass = dat("mass")
    return {
        "mass": mass,
        "flap": dat("flapping_stiffness"),
        "lag": dat("edgewise_stiffness2"),
        "gj": dat("torsional_stiffness"),
        "jt": dat("torsional_inertia"),
        "cg": dat("cg"),
        "ea": dat("ea"),
        "twist": dat("twist"),
        "chord": dat("chord"),
        "quarter": dat("quarter_line"),
        "dymore": dymore_sections(UH60A / "dymore_uh60a_rotor_blade.dat"),
        "fan": fanplot_table(),
    }


def fanplot_table() -> dict[str, np.ndarray]:
    """The fan plot of Bowen-Davies' thesis (Fig. 3.13) tabulated at 0, 0.1, ..., 1 of the
    nominal speed (fanplot_uh60a_bowen-davies-PhD.txt), Hz by curve name (``x``: speed ratio)."""
    lines = (UH60A / "fanplot_uh60a_bowen-davies-PhD.txt").read_text(encoding="utf-8").split()
    names = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    return {n: values[:, i] for i, n in enumerate(names)}


def fanplot_points() -> dict[str, np.ndarray]:
    """The digitized points of Bowen-Davies' fan plot (Fanplot_Bowen_Davies_Diss.csv): one
    block per curve headed ``x <name>``; (points, 2) arrays of speed ratio and Hz."""
    curves: dict[str, list[list[float]]] = {}
    name = ""
    for line in (UH60A / "Fanplot_Bowen_Davies_Diss.csv").read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "x":
            name = parts[1]
            curves[name] = []
        else:
            curves[name].append([float(parts[0]), float(parts[1])])
    return {k: np.array(v) for k, v in curves.items()}


def ei_ratio(data: dict[str, Any]) -> np.ndarray:
    """Davis' bending stiffnesses over the Dymore table's at the Dymore stations inside the
    Davis tables (flap and lag), (2, n): the constant factor the issue names."""
    dym = data["dymore"]
    r = dym["s"] + dymore_offset(data)
    flap = Table.of(data["flap"], "", MM)
    lag = Table.of(data["lag"], "", MM)
    inside = (r > 1.3) & (r < 8.0)  # clear of the root and tip steps (stations differ there)
    return np.array([[flap.right(x) for x in r[inside]] / dym["EI_flap"][inside],
                     [lag.right(x) for x in r[inside]] / dym["EI_lag"][inside]])


def dymore_offset(data: dict[str, Any]) -> float:
    """Radius of the Dymore beam's first station, m: its beam ends at the Davis tables' tip."""
    return float(data["mass"][-1, 0] / MM - data["dymore"]["s"][-1])


def uh60a_quarter_chord_depth(ea: np.ndarray) -> float:
    """The leading edge's distance ahead of the blade's quarter-chord line, m: ea.dat's value
    on the straight blade (its most frequent one, 131.8 mm = a quarter of the 527.2 mm chord)."""
    values, counts = np.unique(ea[:, 1], return_counts=True)
    return float(-values[np.argmax(counts)] / MM)


def uh60a_ea(ea: np.ndarray) -> Table:
    """Elastic-axis offset from the deck's reference line (the quarter-chord line), m, y
    forward: ea.dat (mm from the leading edge, negative aft) plus the leading edge's distance
    ahead of the quarter chord; 0 inboard of the table's first station on the blade value (the
    cuff, where ea.dat is a quarter of the cuff's own chord from its own leading edge)."""
    depth = uh60a_quarter_chord_depth(ea)
    blade = int(np.flatnonzero(np.isclose(ea[:, 1] / MM, -depth))[0])
    return Table(ea[blade:, 0] / MM, ea[blade:, 1] / MM + depth, "ea.dat")


def uh60a_datum_evidence(data: dict[str, Any]) -> dict[str, float]:
    """Numbers that fix the datums of ea.dat and cg.dat (the deck header, docs): the leading
    edge's depth ahead of the quarter chord and the Dymore chord, the largest difference of
    the Dymore centre of mass from cg.dat at its stations (the last two, between cg.dat's tip
    stations, left out), and the Dymore lifting line's offset from its beam axis on the
    straight blade (its most frequent value) with the number of airstations there."""
    dym = data["dymore"]
    r = dym["s"] + dymore_offset(data)
    cg = Table.of(data["cg"], "cg.dat", MM, MM)
    text = (UH60A / "dymore_uh60a_rotor_blade.dat").read_text(encoding="utf-8")
    zero = re.findall(r"@(?:SHEAR_CENTRE|CENTROID)_LOCATION\s*\{([^}]*)\}", text)
    if any(float(v) != 0.0 for z in zero for v in z.split(",")):
        raise ValueError("a Dymore shear centre or centroid off its beam axis")
    active = re.search(r"^ {8}@AIRSTATION_POSITION \{(.*?)^ {8}\}", text, re.S | re.M)
    chords = re.findall(r"@CHORD_LENGTH \{\s*([-+0-9.e]+)\s*\}", text)
    if active is None:
        raise ValueError("no lifting line in the Dymore table")
    y = np.round([float(c.split(",")[1]) for c in
                  re.findall(r"@COORDINATES \{([^}]*)\}", active.group(1))], 5)
    values, counts = np.unique(y, return_counts=True)
    chord_values, chord_counts = np.unique(np.array(chords, dtype=float), return_counts=True)
    depth = uh60a_quarter_chord_depth(data["ea"])
    return {"depth": depth, "chord": 4 * depth,
            "dymore_chord": float(chord_values[np.argmax(chord_counts)]),
            "cg_max": float(np.max(np.abs([cg.right(x) for x in r[:-2]] - dym["cg"][:-2]))),
            "stations": float(len(r)), "lifting_line": float(values[np.argmax(counts)]),
            "lifting_count": float(counts.max()), "airstations": float(len(y)),
            "ea_start": float(uh60a_ea(data["ea"]).x[0])}


UH60A_HUB_NOTE = (
    "The Davis tables start at the hinge, r = {r0:g} m (mass.dat, flapping_stiffness.dat: "
    "the first row), where the UH-60A's elastomeric bearing carries coincident flap and lag "
    "hinges: rotor.hub has both there (flap, then lag; the order matters only at finite "
    "angles) and the blade starts there (rotor.root_radius). The bearing is also the pitch "
    "bearing, at the same point (no copied file gives a separate radius). The tables' first "
    "interval, "
    "{r0:g} to {r1:g} m, has zero mass, stiffness and inertia (the bearing gap): the deck "
    "gives it the values of the next interval (its {gap:.2g} kg at the hinge has no arm "
    "about it). No file gives hinge springs or a lag damper: none (the normal modes are "
    "undamped). Pitch: fixed at the root, a rigid pitch link (ASSUMED: no file gives its "
    "stiffness; the rigid link, the stiffest, puts the torsion mode 3% above the digitized one, "
    "docs/reference-rotorcraft.md)."
)


def uh60a(ei_scale: float | None = None) -> tuple[dict[str, Any], list[str], dict[Any, str]]:
    """Deck data, header lines and comments of the UH-60A blade.

    Args:
        ei_scale: factor on both bending stiffnesses of the Davis tables; default (the shipped
            deck) 1 / the median of `ei_ratio`, i.e. the Dymore table's values; 1 gives the
            Davis tables as transcribed (for the EI check).
    """
    d = uh60a_data()
    ratio = ei_ratio(d)
    if ei_scale is None:
        ei_scale = 1.0 / float(np.median(ratio))
    r0 = float(d["mass"][0, 0] / MM)
    tip = round(float(d["mass"][-1, 0] / MM), 9)
    gap_end = float(d["mass"][1, 0] / MM)
    offset = dymore_offset(d)
    dym = d["dymore"]

    def from_gap(t: Table) -> Table:
        """Inside the zero gap at the hinge, the values of the next interval."""
        v = t.v.copy()
        first = int(np.flatnonzero(v > 0)[0])
        v[:first] = v[first]
        return Table(t.x, v, t.source)

    quarter = d["quarter"]
    straight = quarter[np.isclose(quarter[:, 1], 0.0)]
    sweep_x = quarter[:, 0] >= straight[0, 0]
    tables = {
        "m": from_gap(Table.of(d["mass"], "mass.dat", MM)),
        "EIy": from_gap(Table.of(d["flap"], "flapping_stiffness.dat", MM, v_scale=ei_scale)),
        "EIz": from_gap(Table.of(d["lag"], "edgewise_stiffness2.dat", MM, v_scale=ei_scale)),
        "GJ": Table.of(d["gj"], "torsional_stiffness.dat", MM),
        "Jt": from_gap(Table.of(d["jt"], "torsional_inertia.dat", MM)),
        "cg": Table.of(d["cg"], "cg.dat", MM, MM),
        "ea": uh60a_ea(d["ea"]),
        "twist": Table.of(d["twist"], "twist.dat", MM),
        "sweep": Table(np.concatenate([[r0], quarter[sweep_x, 0] / MM]),
                       np.concatenate([[0.0], quarter[sweep_x, 1] / MM]), "quarter_line.dat"),
        "EA": Table(dym["s"] + offset, dym["EA"], "dymore_uh60a_rotor_blade.dat"),
        "GA": Table(dym["s"] + offset, dym["GA"], "dymore_uh60a_rotor_blade.dat"),
    }

    def row(v: dict[str, float]) -> dict[str, Any]:
        cg = v["cg"] - v["sweep"]  # cg.dat is from the straight axis, the reference is swept
        jx = v["Jt"] + v["m"] * cg**2
        return {"m": v["m"], "Jx": jx, "Jy": 0.0, "Jz": jx, "EA": v["EA"], "GAy": v["GA"],
                "GAz": v["GA"], "GJ": v["GJ"], "EIy": v["EIy"], "EIz": v["EIz"],
                "twist": v["twist"], "cg": [round(cg, 9), 0.0], "ea": [round(v["ea"], 9), 0.0],
                "sweep": v["sweep"]}

    rows, _ = section_rows(tables, row, r0, tip)
    hub = Hub((Hinge("flap", r0), Hinge("lag", r0)), None, 0.0, ASSUMED_RIGID_PITCH_LINK, r0,
              UH60A_HUB_NOTE.format(r0=r0, r1=gap_end, gap=tables["m"].right(r0) * (gap_end - r0)))
    rpm = UH60A_RPM
    data = {"schema_version": 1, "name": "UH-60A Black Hawk main-rotor blade (Davis 1981)",
            "description": ("UH-60A main-rotor blade, 4 blades, articulated, swept tip; "
                            "tables of Davis 1981 (NASA) as in SONATA."),
            **rotor_mapping(hub, tip, rpm), "mesh": "auto", "sections": rows}
    chord = d["chord"]
    ev = uh60a_datum_evidence(d)
    header = [
        "bladecli rotorcraft gallery: UH-60A Black Hawk main-rotor blade.",
        "Rotor: Sikorsky UH-60A, 4 blades, articulated (elastomeric bearing), "
        f"R = {tip:g} m (the tables' last station), swept tip.",
        "Source: S. J. Davis, \"Predesign study for a modern 4-bladed rotor for the RSRA\", "
        "NASA (1981), tables as transcribed in ptrbortolotti/SONATA commit "
        "38c9c9cd65788fea378e86841d0881d43ad1e973, jobs/VariSpeed/uh60a_data_blade/uh60a_blade/"
        "*.dat, copied unchanged in tests/data/uh60a/ (PROVENANCE.md); EA and shear "
        "stiffness from the 46-station Dymore table of the same folder "
        "(dymore_uh60a_rotor_blade.dat, credited to Yeo; its beam starts at "
        f"r = {offset:.5f} m, so that it ends at the tip; constant inboard of it).",
        "Licence: GNU LGPL 3.0 (tests/data/uh60a/LICENSE).",
        *hub_lines(hub),
        f"Speed: {rpm:g} rev/min = 27.0 rad/s, the nominal speed of the UH-60A (issue 26); "
        "Bowen-Davies' fan plot is against the ratio to it.",
        "EI: flapping_stiffness.dat and edgewise_stiffness2.dat (Davis) times "
        f"{ei_scale:.6g}: the Dymore table's bending stiffnesses are Davis' over a constant "
        f"{np.median(ratio):.4f} (median of flap and lag at its {ratio.shape[1]} stations inside "
        f"the blade; {np.mean(np.abs(ratio - np.median(ratio)) < 1e-3):.0%} of them within 1e-3 of "
        "it, about 10/6.8948, a psi-to-kPa slip), and the fan plot decides for the lower: the "
        "non-rotating elastic flap modes, which no hinge spring moves, are 16-17% above the "
        "digitized ones with the Davis values and 3-4% below with the lower ones "
        "(docs/reference-rotorcraft.md, docs/studies/uh60a_fanplot.py).",
        "Axes and signs: the reference line is the blade's quarter-chord line, y forward "
        "(toward the leading edge, the direction of rotation), z up; straight to "
        f"{straight[-1, 0]:g} mm, then the swept tip's quarter line as sweep (quarter_line.dat: "
        f"{quarter[-1, 1]:g} mm at {quarter[-1, 0]:g} mm; its root offset, 50 mm at 1220 mm, "
        "the cuff fairing, is left out). The datums were read from the sources as follows.",
        "ea.dat is the elastic axis from the local leading edge, mm, negative aft, and every "
        f"value is a quarter of a chord: {ev['depth'] * MM:g} mm = {ev['chord'] * MM:.1f} / 4 (the "
        f"Dymore airfoil chord {ev['dymore_chord'] * MM:.1f} mm), 141.7 mm = 566.8 / 4 over "
        "6018-6825 mm (the chord with the trim tab: Dymore 565.7-570.6 mm there) and 52.71 mm "
        "= 210.8 / 4 at the cuff: the elastic axis lies on the local quarter chord. With the "
        "leading edge on a straight line (the tab extends the trailing edge), ea y = (ea.dat + "
        f"{ev['depth'] * MM:g}) / 1000: 0, and -9.9 mm over the tab; 0 inboard of "
        f"{ev['ea_start'] * MM:g} mm (the cuff, its own chord and leading edge); on the swept tip "
        "0 (the tip's own quarter chord); z = 0. The Dymore beam agrees on the straight blade: "
        f"shear centre and centroid 0 at all {ev['stations']:.0f} stations, its lifting line "
        f"{ev['lifting_line'] * MM:.1f} mm from the beam axis at {ev['lifting_count']:.0f} of "
        f"{ev['airstations']:.0f} airstations (it moves the lifting line over the tab, not "
        "the beam).",
        "cg.dat is the centre of mass in mm, negative aft, from the straight blade's elastic "
        "axis extended to the tip (the straight beam of the tables): the Dymore table's centre "
        "of mass about its straight beam axis is cg.dat interpolated, within "
        f"{ev['cg_max'] * MM:.2f} mm at {ev['stations'] - 2:.0f} of its "
        f"{ev['stations']:.0f} stations "
        "(the last two lie between cg.dat's tip stations); negative is aft as the Dymore "
        "lifting line goes to -162 mm on the aft-swept tip. The datum is straight over the "
        "tip: from the straight line the tip's centre of mass lies at 0.16 c behind the local "
        "leading edge (8178 mm: -145.49 mm, the quarter line -195.79 mm), from a swept elastic "
        "axis it would lie at 0.52 c. So cg y = cg.dat / 1000 - sweep (+50.3 mm at the tip), "
        "z = 0.",
        "Twist: twist.dat (deg, nose up positive, as the deck), constant inboard of its "
        f"first station ({d['twist'][0, 0]:g} mm). Chord (not a deck field): chord.dat, "
        f"{chord[0, 1]:g} mm at {chord[0, 0]:g} mm, {chord[1, 1]:g} to {chord[-1, 1]:g} mm "
        "outboard.",
        "Inertia: Jx = torsional_inertia.dat (about the centre of mass) + m cg^2 (cg from the "
        "reference line), about the reference line; Jz = Jx, Jy = 0 (thin section). The "
        "torsional inertia is zero from "
        "381.0 to 591.8 mm in the table: the first non-zero value is used there (ASSUMED; "
        "inertia of the hinge region in pitch).",
        "Built by: python decks/reference/build.py (decks/reference/rotorcraft.py), which "
        "rebuilds this file.",
    ]
    comments = {("rotor", "radius"): "m, mass.dat last station",
                ("rotor", "root_radius"): "m, flap and lag hinges (mass.dat first station)",
                ("rotor", "rpm"): "rev/min, 27.0 rad/s"}
    return data, header, comments


# ---------------------------------------------------------------- the Puma


def puma_sources() -> tuple[str, str, str]:
    """Text of puma_blade.m, blade.set and puma.set."""
    return tuple((PUMA / n).read_text(encoding="utf-8")
                 for n in ("puma_blade.m", "blade.set", "puma.set"))  # type: ignore[return-value]


def puma_rpm(puma_set: str) -> float:
    """The rotor speed of puma.set, ``Omega = (267.4/60)*2*pi``, rev/min."""
    match = re.search(r"Omega\s*=\s*\(([0-9.]+)/60\)\*2\*pi", puma_set)
    if match is None:
        raise ValueError("no Omega in puma.set")
    return float(match.group(1))


def puma_lag_damper(script: str) -> float:
    """The lag damper of puma_blade.m: ``linear viscous, 7000`` on the lag hinge, N m s/rad."""
    match = re.search(r"lag hinge damper.*?linear viscous,\s*([0-9.eE+]+)", script, re.S)
    if match is None:
        raise ValueError("no lag damper in puma_blade.m")
    return float(match.group(1))


def _integral(table: Table, a: float, b: float) -> float:
    """int_a^b of a piecewise-linear table (trapezoids on its stations inside [a, b])."""
    x = sorted({a, b} | {float(v) for v in table.x if a < v < b})
    return float(sum((table.right(x0) + table.left(x1)) * (x1 - x0) / 2.0
                     for x0, x1 in itertools.pairwise(x)))


def puma(swept: bool) -> tuple[dict[str, Any], list[str], dict[Any, str]]:
    """Deck data, header lines and comments of the Puma blade (rectangular or swept tip)."""
    script, blade_set, puma_set = puma_sources()
    tag = "s" if swept else "u"
    tip = matlab_scalar(script, f"l_blade_radius_{tag}")
    chord = matlab_scalar(blade_set, "l_blade_chord")
    lag_x = matlab_scalar(blade_set, "l_lag_hinge_axis_x")
    flap_x = matlab_scalar(blade_set, "l_flap_hinge_axis_x")
    bearing_x = matlab_scalar(blade_set, "l_pitch_bearing_x")

    def t(name: str, column: int = 1, scale: float = 1.0) -> Table:
        return Table.of(matlab_table(script, f"blade_{name}_{tag}"), f"blade_{name}_{tag}",
                        1.0, 1.0, column, scale)

    inertia = t("torsional_inertia")
    nonzero = inertia.v[inertia.v > 0]
    jt = Table(inertia.x, np.where(inertia.v > 0, inertia.v, nonzero[0]), inertia.source)
    tables = {"m": t("mass"), "cg": t("cg_offset", 1, chord), "EA": t("extensional_stiffness"),
              "EIy": t("flap_chord_stiffness", 1), "EIz": t("flap_chord_stiffness", 2),
              "GJ": t("torsional_stiffness"), "Jx": jt, "twist": t("twist")}
    first = float(tables["m"].x[0])
    r0 = flap_x  # the elastic blade starts at the flap hinge, the outer one
    link_mass = _integral(tables["m"], first, r0)

    raised: list[float] = []

    def row(v: dict[str, float]) -> dict[str, Any]:
        jx = v["Jx"]
        if jx < v["m"] * v["cg"] ** 2:  # the table's I_Theta below the offset mass's own
            jx = v["m"] * v["cg"] ** 2
            raised.append(v["r"])
        return {"m": v["m"], "Jx": jx, "Jy": 0.0, "Jz": jx, "EA": v["EA"],
                "GAy": v["EA"], "GAz": v["EA"], "GJ": v["GJ"], "EIy": v["EIy"],
                "EIz": v["EIz"], "twist": v["twist"], "cg": [v["cg"], 0.0]}

    rows, _ = section_rows(tables, row, r0, tip)
    raised_text = ", ".join(f"{r:g}" for r in sorted(set(raised)))
    damper = puma_lag_damper(script)
    hub = Hub((Hinge("lag", lag_x), Hinge("flap", flap_x)), bearing_x, damper,
              ASSUMED_RIGID_PITCH_LINK, r0,
              f"rotor.hub has both hinges at their radii (blade.set). The tables start at "
              f"r = {first:g} m, between the hinges: the elastic blade starts at the flap hinge "
              f"(rotor.root_radius = {r0:g} m, the tables interpolated there); the hub between "
              f"the lag and the flap hinge is a rigid link, and the tables' mass on it, "
              f"{first:g} to {r0:g} m ({link_mass:.4g} kg), is a point mass at the blade root "
              "(masses[0]; its arm about the lag hinge is then 0.02 m instead of 0.011-0.02 m: "
              "1e-5 of the static moment about the lag hinge, 5e-6 on the rigid lag "
              "frequency; about the flap hinge it has no arm, as on the link). "
              f"Lag damper: linear, {damper:g} N m s/rad on the lag hinge (puma_blade.m, "
              "`linear viscous, 7000`, MBDyn's linear lag damper). "
              "No file gives hinge springs: none. Pitch fixed at the blade root (rigid pitch "
              "link, as MBDyn's model; its pitch-link length is marked FIXME). MBDyn models the "
              f"blade from the lag hinge to the pitch bearing at {bearing_x:g} m as rigid; the "
              f"deck keeps the tables' stiffness from {r0:g} m and no pitch bearing (with a rigid "
              "link its radius changes nothing in the linear model). Following MBDyn instead "
              f"(root_radius {bearing_x:g} m, the bearing on the hub) would put the tables' "
              f"{first:g}-{bearing_x:g} m mass on the hub's link, which rotor.hub holds rigid "
              "and massless: lumped at the new root it moves the rigid lag frequency by "
              "+1.1e-3 to +1.3e-3 (flap +6e-5 to +7.5e-5; swept and rectangular tip), while the "
              "rigid blade to the bearing itself changes 1T by +0.17 to +0.21% and the other "
              "modes and the lag damping at 265 rev/min by 0.13% or less "
              "(docs/reference-rotorcraft.md, docs/studies/puma_checks.py).")
    rpm = puma_rpm(puma_set)
    kind = "swept-tip research blade" if swept else "rectangular-tip blade"
    name = f"SA 330 Research Puma main-rotor blade, {kind} (Bousman et al. 1996)"
    data = {"schema_version": 1, "name": name,
            "description": (f"SA 330 Research Puma {kind}, 4 blades, articulated, lag damper; "
                            "tables of NASA TM 110421 as in MBDyn's puma example."),
            **rotor_mapping(hub, tip, rpm), "mesh": "auto", "sections": rows,
            "masses": [{"span": 0.0, "m": round(link_mass, 9)}]}
    header = [
        f"bladecli rotorcraft gallery: {name}.",
        f"Rotor: SA 330 (AS330) Research Puma, 4 blades, articulated, {kind}, "
        f"R = {tip:g} m (l_blade_radius_{tag}).",
        "Source: W. G. Bousman, C. Young, F. Toulmay, N. E. Gilbert, R. C. Strawn, J. V. Miller, "
        "T. H. Maier, M. Costes, P. Beaumier, \"A Comparison of Lifting-Line and CFD Methods "
        "with Flight Test Data from a Research Puma Helicopter\", NASA TM 110421 (1996), "
        "tables as transcribed by G. Quaranta and P. Masarati in MBDyn's puma example "
        "(mmorandi/MBDyn-web commit c171de81df082a664e03c61d09522eb4897bf3fe, "
        "userfiles/documents/examples/puma.tar.gz: puma/blade/puma_blade.m, blade.set, "
        "puma/var/puma.set), copied unchanged in tests/data/puma/ (PROVENANCE.md).",
        "Licence: GNU GPL (version 2 in the files' headers; the repository's LICENSE is "
        "version 3: tests/data/puma/LICENSE).",
        *hub_lines(hub),
        f"Speed: {rpm:g} rev/min, puma.set's Omega = (267.4/60)*2*pi (issue 26 names 265 rev/min; "
        "the damping at both is in docs/reference-rotorcraft.md).",
        f"Tables: blade_*_{tag} of puma_blade.m (the {kind}'s own tables, also its "
        "centre of mass: the generator reuses the rectangular tip's cg for the swept blade, "
        "this deck does not), one row per station, two where a property steps.",
        "Axes and signs: the reference line is the feathering axis, taken as the elastic axis "
        "and the quarter chord (puma_blade.m's stated assumptions). Centre of mass: the table "
        "is x/c \"wrt. quarter chord, positive forward\"; y is forward (toward the leading "
        f"edge, the direction of rotation), so cg y = (x/c) x {chord:g} m (l_blade_chord), "
        "z = 0. (MBDyn flips its sign because its rotor turns the other way.)",
        "Inertia: Jx = I_Theta about the feathering axis (body.m takes the mass's m ycg^2 out of "
        "it for the inertia about the centre of mass); Jz = Jx, Jy = 0 (thin section). I_Theta "
        "is 0 from 0.280 to 0.604 m in the table: its first non-zero value is used there "
        "(ASSUMED). Where I_Theta is below the offset mass's own m cg^2 (the inertia about the "
        f"centre of mass would be negative: the rows at r = {raised_text} m), Jx = m cg^2. "
        "Shear: GAy = GAz = EA, as MBDyn's beam.m (no table gives them).",
        ("Sweep: the swept tip's planform (its quarter-chord line) is in no copied file, so "
         "the reference axis is straight; the tip acts through its own tables (mass and "
         "centre of mass moving aft, GJ, I_Theta, twist, radius)." if swept else
         "Twist: blade_twist_u (deg, nose up positive, as the deck)."),
        "Built by: python decks/reference/build.py (decks/reference/rotorcraft.py), which "
        "rebuilds this file.",
    ]
    comments = {("rotor", "radius"): f"m, l_blade_radius_{tag}",
                ("rotor", "root_radius"): "m, the flap hinge: the elastic blade starts here",
                ("rotor", "rpm"): "rev/min, puma.set Omega"}
    return data, header, comments


# ---------------------------------------------------------------- text


@dataclass(frozen=True)
class RotorcraftDeck:
    """A rotorcraft gallery deck: file name and the function making its data."""

    file: str
    make: Callable[[], tuple[dict[str, Any], list[str], dict[Any, str]]]


DECKS: tuple[RotorcraftDeck, ...] = (
    RotorcraftDeck("uh60a.yaml", uh60a),
    RotorcraftDeck("puma.yaml", lambda: puma(swept=False)),
    RotorcraftDeck("puma-swept.yaml", lambda: puma(swept=True)),
)


def wrap_header(paragraphs: Sequence[str]) -> list[str]:
    import textwrap

    lines: list[str] = []
    for text in paragraphs:
        lines += textwrap.wrap(text, width=96, subsequent_indent="  ", break_on_hyphens=False,
                               break_long_words=False)
    return [*lines, "", "Units: SI (m, kg, N, s), angles in degrees, rotor speed in rev/min.", ""]


def deck_text(data: dict[str, Any], header: Sequence[str], comments: dict[Any, str]) -> str:
    """The validated deck's YAML text."""
    from bladecli.deck.schema import Deck
    from bladecli.interop.deckwriter import render_deck

    Deck.model_validate(data)
    return render_deck(data, header=wrap_header(header), comments=comments)


def build(entry: RotorcraftDeck) -> str:
    return deck_text(*entry.make())

