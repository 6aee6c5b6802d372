"""Reader of the blade of a WindIO turbine-ontology file (IEA Wind Task 37).

Two layouts of ``components.<blade>`` (mapping table in docs/interop.md), told apart by their
keys and checked against ``windIO_version`` when the file gives one:

* windIO 1.x: ``outer_shape_bem`` (with ``reference_axis`` and ``twist``, rad) and
  ``elastic_properties_mb``, holding ``six_x_six`` (its own ``reference_axis``, ``twist``,
  ``stiff_matrix`` and ``inertia_matrix`` as 21 upper-triangle values per grid point, row by
  row, in the BeamDyn order and axes) or the simpler ``timoschenko_hawc`` form (E, G, A, I_x,
  I_y, K, k_x, k_y, dm, ri_x, ri_y, centres and structural pitch, as in a HAWC2 structural
  file); angles in radians;
* windIO 2.x: ``reference_axis`` on the blade itself, ``outer_shape`` (``twist`` in degrees) and
  ``structure.elastic_properties`` with ``stiffness_matrix`` (``K11`` ... ``K66``),
  ``inertia_matrix`` (``mass, cm_x, cm_y, i_edge, i_flap, i_plr, i_cp``) and
  ``structural_damping`` (``mu``, kept in the deck's header: the deck has no damping yet). The
  named entries are the 1.x matrices in the same (BeamDyn) order and axes: windIO's own
  converter ``windIO2windIO.py`` copies the 21 values into K11..K66 unchanged and sets
  cm_x = M26 / m, cm_y = -M16 / m, i_edge = M44, i_flap = M55, i_plr = M66, i_cp = -M45 (the
  schema's words "x points to the trailing edge" for K11 and K44 disagree with that converter
  and with the data: in the IEA-15-240-RWT file K44 follows ElastoDyn's EdgStff, K55 FlpStff).

WindIO axes are BeamDyn's: x towards the suction side (flapwise), y towards the trailing edge, z
along the blade; :mod:`bladecli.interop.transform` maps them to the deck's. The same holds for the
blade root frame of ``reference_axis`` (z the pitch axis, x towards the suction side, i.e.
downwind, y towards the trailing edge), so the axis maps to the deck's coned root frame as

    span = (z - z(0)) / L,   prebend = x,   sweep = -y,   L = z(1) - z(0),

evaluated at every row (x, y and z each interpolated linearly on its own grid), and the rows are
placed on the union of the section grids and the axis grids, so the deck's piecewise-linear axis
is the file's. ``rotor.radius`` = hub radius + L: both along the (coned) pitch axis, as ElastoDyn's
``HubRad`` and ``TipRad``. The hub ``cone_angle`` is positive away from the tower for upwind and
downwind rotors alike, the deck's precone positive toward the angular velocity (downwind):
``precone = -cone_angle`` on an upwind rotor (``assembly.rotor_orientation``, default Upwind),
``+cone_angle`` on a downwind one. ``straighten=True`` instead imports a curved blade as straight
along the arc length of its axis and a coned rotor as radial, and records what it dropped.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from yaml.events import AliasEvent
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from bladecli.deck.schema import definiteness_problem, inertia_problem
from bladecli.errors import DeckError
from bladecli.interop.deckwriter import ConvertedDeck, Path_, build_deck, number
from bladecli.interop.transform import (
    inertia_about_cg,
    section_row,
    stiffness_at_reference,
    wt_section_matrix,
    wt_tensor,
    wt_vector,
)
from bladecli.model.sections import rotate_stiffness, twist_rotation
from bladecli.textio import BoundedLoader, read_text

STRAIGHT_RTOL = 1.0e-6
"""Fraction of the blade length below which an offset of the reference axis is round-off: with
``--straighten`` such prebend or sweep is not reported as neglected, and a root point this close
to the pitch axis is taken as on it."""

STRUCTURE_RTOL = 1.0e-6
"""Relative tolerance of the rigid-section structure checks of a 6x6 inertia matrix."""

_UPPER = [(i, j) for i in range(6) for j in range(i, 6)]
"""Index pairs of the 21 upper-triangle values, row by row."""

Loc = tuple[str | int, ...]


class _Loader(BoundedLoader):
    """Bounded safe loader (:mod:`bladecli.textio`) that lets an anchor be defined again (later
    definition wins), as several published WindIO files need."""

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:  # type: ignore[override]
        event = self.peek_event()
        anchor = getattr(event, "anchor", None)
        if anchor is not None and not isinstance(event, AliasEvent) and anchor in self.anchors:
            del self.anchors[anchor]
        return super().compose_node(parent, index)


@dataclass(frozen=True)
class _Source:
    """The parsed file and the line of every key and list item."""

    path: Path
    data: Any
    lines: dict[Loc, int]
    encoding_note: str | None = None

    def fail(self, loc: Loc, problem: str) -> DeckError:
        line = None
        for end in range(len(loc), -1, -1):
            if loc[:end] in self.lines:
                line = self.lines[loc[:end]]
                break
        where = f" (line {line})" if line is not None else ""
        return DeckError(f"Invalid WindIO file `{self.path}`, {_dotted(loc)}{where}: {problem}.")


def _dotted(loc: Loc) -> str:
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


def _collect(node: Node, path: Loc, lines: dict[Loc, int], seen: set[int]) -> None:
    if id(node) in seen:
        return
    seen.add(id(node))
    if isinstance(node, MappingNode):
        for key, value in node.value:
            if isinstance(key, ScalarNode):
                sub = (*path, key.value)
                lines.setdefault(sub, key.start_mark.line + 1)
                _collect(value, sub, lines, seen)
    elif isinstance(node, SequenceNode):
        for i, item in enumerate(node.value):
            sub = (*path, i)
            lines.setdefault(sub, item.start_mark.line + 1)
            _collect(item, sub, lines, seen)
    seen.discard(id(node))


def _load(path: Path) -> _Source:
    source = read_text(path, "WindIO file", fallback=True)
    loader = _Loader(source.text, path, "WindIO file")
    try:
        node = loader.get_single_node()
        lines: dict[Loc, int] = {}
        if node is not None:
            _collect(node, (), lines, set())
        data = loader.construct_document(node) if node is not None else None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise DeckError(
            f"Cannot parse WindIO file `{path}`: broken YAML{where}: {exc.problem}."
        ) from None
    except (yaml.YAMLError, ValueError, TypeError) as exc:  # e.g. a date 2001-02-30
        raise DeckError(f"Cannot parse WindIO file `{path}`: broken YAML: {exc}.") from None
    finally:
        loader.dispose()
    if not isinstance(data, dict):
        raise DeckError(
            f"Invalid WindIO file `{path}`: the top level must be a mapping with `components`."
        )
    return _Source(path, data, lines, source.note)


def _get(src: _Source, loc: Loc, kind: type | tuple[type, ...] = dict) -> Any:
    value: Any = src.data
    for k, part in enumerate(loc):
        if isinstance(part, int):
            if not isinstance(value, list) or part >= len(value):
                raise src.fail(loc[:k], f"must be a list with an item {part}")
            value = value[part]
        else:
            if not isinstance(value, dict) or part not in value:
                raise src.fail(loc[:k] or loc, f"the key `{part}` is missing")
            value = value[part]
    if not isinstance(value, kind):
        names = kind.__name__ if isinstance(kind, type) else " or ".join(t.__name__ for t in kind)
        raise src.fail(loc, f"must be a {names}, got {type(value).__name__}")
    return value


def _numbers(src: _Source, loc: Loc, value: Any, size: int | None = None) -> np.ndarray:
    if not isinstance(value, list) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) for v in value
    ):
        raise src.fail(loc, "must be a list of numbers")
    try:
        arr = np.array(value, dtype=float)
    except OverflowError:  # an integer beyond the float range
        arr = np.array([np.inf])
    if not np.all(np.isfinite(arr)):
        raise src.fail(loc, "must hold finite numbers")
    if size is not None and arr.size != size:
        raise src.fail(loc, f"must have {size} values (one per grid point), got {arr.size}")
    return arr


def _number(src: _Source, loc: Loc, value: Any, what: str) -> float:
    """A finite number of the file (an integer beyond the float range is not one)."""
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise src.fail(loc, f"must be a number ({what})")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise src.fail(loc, f"must be a finite number ({what})")
    return number


def _grid_values(src: _Source, loc: Loc) -> tuple[np.ndarray, np.ndarray]:
    block = _get(src, loc)
    grid = _grid(src, (*loc, "grid"), block.get("grid"))
    values = _numbers(src, (*loc, "values"), block.get("values"), grid.size)
    return grid, values


def _grid(src: _Source, loc: Loc, value: Any) -> np.ndarray:
    grid = _numbers(src, loc, value)
    if grid.size < 2 or grid[0] != 0.0 or grid[-1] != 1.0 or np.any(np.diff(grid) < 0):
        raise src.fail(
            loc, "must be a non-decreasing list from 0 (root) to 1 (tip) with at least two values"
        )
    return grid


@dataclass(frozen=True)
class _Stations:
    """Section data on one grid, in WindIO (BeamDyn) axes and order."""

    grid: np.ndarray
    K: np.ndarray  # (n, 6, 6) stiffness about the reference axis, BeamDyn order
    M: np.ndarray  # (n, 6, 6) mass matrix about the reference axis, BeamDyn order
    twist_deg: np.ndarray  # (n,) section twist, wind-turbine sign (positive towards feather)
    loc: Loc
    form: str
    k_where: tuple[Loc, np.ndarray, bool]  # stiffness block, its grid, one item per station
    m_where: tuple[Loc, np.ndarray, bool]  # inertia block, its grid, one item per station

    def where(self, k: int, stiffness: bool) -> Loc:
        """Location of station k's stiffness (or inertia) entry, for messages."""
        base, grid, per_item = self.k_where if stiffness else self.m_where
        label = f"station at grid {self.grid[k]:.6g}"
        hits = np.flatnonzero(grid == self.grid[k])
        if per_item and hits.size:
            return (*base, "values", int(hits[0]))
        return (*base, label)


def _blade_key(src: _Source, name: str | None) -> str:
    comps = _get(src, ("components",))
    blades = [k for k, v in comps.items() if str(k).startswith("blade") and isinstance(v, dict)]
    if name is not None:
        if name not in comps or not isinstance(comps[name], dict):
            listed = ", ".join(blades) or "none"
            raise src.fail(
                ("components",), f"no blade component `{name}`; blade components found: {listed}"
            )
        return name
    if not blades:
        raise src.fail(("components",), "no blade component (expected `components.blade`)")
    if len(blades) > 1:
        raise src.fail(
            ("components",),
            f"several blade components ({', '.join(blades)}); choose one with --blade NAME",
        )
    return blades[0]


@dataclass(frozen=True)
class _Layout:
    """Which windIO layout the blade follows.

    Attributes:
        major: 1 or 2.
        shape: the outer-shape block (``outer_shape_bem`` in 1.x, ``outer_shape`` in 2.x).
        unit: ``"rad"`` (1.x) or ``"deg"`` (2.x), for twist, pitch and the hub cone angle.
        reason: the keys (and version) it was told from, for the header.
    """

    major: int
    shape: str
    unit: str
    reason: str


_MARKERS: dict[int, tuple[str, ...]] = {
    1: ("outer_shape_bem", "elastic_properties_mb", "internal_structure_2d_fem"),
    2: ("outer_shape", "structure", "reference_axis"),
}
"""Keys of ``components.<blade>`` found only in one layout."""


def _layout(src: _Source, blade: str) -> _Layout:
    """The layout from the blade's keys, checked against ``windIO_version`` when given."""
    comp = _get(src, ("components", blade))
    found = {major: [k for k in keys if k in comp] for major, keys in _MARKERS.items()}
    version = src.data.get("windIO_version")
    stated = None
    if version is not None:
        stated = str(version).strip().split(".")[0]
        if stated not in ("1", "2"):
            raise src.fail(
                ("windIO_version",),
                f"is {version!r}; bladecli reads the windIO 1.x and 2.x layouts",
            )
    if found[1] and found[2]:
        raise src.fail(
            ("components", blade),
            f"mixes the windIO 1.x keys ({', '.join(found[1])}) with the 2.x keys "
            f"({', '.join(found[2])}); a blade follows one layout",
        )
    by_content = 1 if found[1] else 2 if found[2] else None
    if by_content is None and stated is None:
        raise src.fail(
            ("components", blade),
            f"has none of the keys of windIO 1.x ({', '.join(_MARKERS[1])}) or 2.x "
            f"({', '.join(_MARKERS[2])})",
        )
    major = by_content if by_content is not None else int(str(stated))
    if stated is not None and int(stated) != major:
        raise src.fail(
            ("windIO_version",),
            f"is {version!r}, but the blade has the windIO {major}.x layout "
            f"({', '.join(found[major])}); correct windIO_version or the blade's keys",
        )
    keys = ", ".join(found[major]) or "no layout keys"
    reason = f"windIO {major}.x layout ({keys}" + (
        f"; windIO_version {version})" if version is not None else "; no windIO_version)"
    )
    shape = "outer_shape_bem" if major == 1 else "outer_shape"
    return _Layout(major, shape, "rad" if major == 1 else "deg", reason)


def _elastic_block(src: _Source, blade: str, layout: _Layout) -> tuple[Loc, dict[str, Any]]:
    base: Loc = ("components", blade)
    comp = _get(src, base)
    places = (
        ((*base, "elastic_properties_mb"),)
        if layout.major == 1
        else ((*base, "structure", "elastic_properties"), (*base, "elastic_properties"))
    )
    for loc in places:
        node: Any = comp
        for part in loc[2:]:
            node = node.get(part) if isinstance(node, dict) else None
        if isinstance(node, dict):
            return loc, node
    block = "elastic_properties_mb" if layout.major == 1 else "structure.elastic_properties"
    raise src.fail(
        base,
        f"no `{block}` block ({layout.reason}): bladecli needs the beam properties of the "
        "blade (6x6 matrices"
        + (" or the timoschenko_hawc form" if layout.major == 1 else "")
        + "); the composite lay-up alone is not imported",
    )


def _matrices_21(src: _Source, loc: Loc, size: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    block = _get(src, loc)
    grid = _grid(src, (*loc, "grid"), block.get("grid"))
    values = block.get("values")
    if not isinstance(values, list) or len(values) != grid.size:
        raise src.fail(
            (*loc, "values"),
            f"must be a list of {grid.size} rows (one per grid point) of 21 numbers",
        )
    out = np.zeros((grid.size, 6, 6))
    for k, row in enumerate(values):
        arr = _numbers(src, (*loc, "values", k), row, 21)
        for (i, j), v in zip(_UPPER, arr, strict=True):
            out[k, i, j] = out[k, j, i] = v
    return grid, out


def _named_stiffness(src: _Source, loc: Loc) -> tuple[np.ndarray, np.ndarray]:
    block = _get(src, loc)
    grid = _grid(src, (*loc, "grid"), block.get("grid"))
    out = np.zeros((grid.size, 6, 6))
    for i in range(6):
        for j in range(i, 6):
            names = [f"K{i + 1}{j + 1}", f"K{j + 1}{i + 1}"] if i != j else [f"K{i + 1}{i + 1}"]
            given = [n for n in names if n in block]
            if not given:
                continue
            arrays = [_numbers(src, (*loc, n), block[n], grid.size) for n in given]
            if len(arrays) == 2 and not np.allclose(arrays[0], arrays[1]):
                raise src.fail(
                    (*loc, given[1]), f"differs from {given[0]}; the stiffness matrix is symmetric"
                )
            out[:, i, j] = out[:, j, i] = arrays[0]
    return grid, out


def _named_inertia(src: _Source, loc: Loc) -> tuple[np.ndarray, np.ndarray]:
    block = _get(src, loc)
    grid = _grid(src, (*loc, "grid"), block.get("grid"))
    req = ("mass", "cm_x", "cm_y", "i_edge", "i_flap", "i_plr")
    vals = {}
    for name in (*req, "i_cp"):
        if name not in block:
            if name == "i_cp":
                vals[name] = np.zeros(grid.size)
                continue
            raise src.fail(loc, f"the key `{name}` is missing (need {', '.join(req)}, i_cp)")
        vals[name] = _numbers(src, (*loc, name), block[name], grid.size)
    m, x, y = vals["mass"], vals["cm_x"], vals["cm_y"]
    out = np.zeros((grid.size, 6, 6))
    for k in range(grid.size):
        M = np.zeros((6, 6))
        M[:3, :3] = m[k] * np.eye(3)
        M[0, 5] = -m[k] * y[k]
        M[1, 5] = m[k] * x[k]
        M[2, 3] = m[k] * y[k]
        M[2, 4] = -m[k] * x[k]
        M[3, 3] = vals["i_edge"][k]
        M[3, 4] = -vals["i_cp"][k]
        M[4, 4] = vals["i_flap"][k]
        M[5, 5] = vals["i_plr"][k]
        out[k] = np.triu(M) + np.triu(M, 1).T
    return grid, out


def _interp(grid_from: np.ndarray, values: np.ndarray, grid_to: np.ndarray) -> np.ndarray:
    flat = values.reshape(values.shape[0], -1)
    cols = [np.interp(grid_to, grid_from, flat[:, c]) for c in range(flat.shape[1])]
    return np.stack(cols, axis=1).reshape((grid_to.size, *values.shape[1:]))


def _six_x_six(
    src: _Source, loc: Loc, block: dict[str, Any], blade: str, extra: np.ndarray, layout: _Layout
) -> _Stations:
    unit = layout.unit
    if "six_x_six" in block:
        loc = (*loc, "six_x_six")
        block = _get(src, loc)
        kg, K = _matrices_21(src, (*loc, "stiff_matrix"))
        if "inertia_matrix" not in block:
            raise src.fail(
                loc,
                "the key `inertia_matrix` is missing: the deck needs the mass "
                "and inertia of every section",
            )
        mg, M = _matrices_21(src, (*loc, "inertia_matrix"))
        form = "six_x_six (21 values per station)"
        k_where = ((*loc, "stiff_matrix"), kg, True)
        m_where = ((*loc, "inertia_matrix"), mg, True)
    else:
        kg, K = _named_stiffness(src, (*loc, "stiffness_matrix"))
        if "inertia_matrix" not in block:
            raise src.fail(loc, "the key `inertia_matrix` is missing")
        mg, M = _named_inertia(src, (*loc, "inertia_matrix"))
        form = "stiffness_matrix K11..K66 and named inertia_matrix"
        k_where = ((*loc, "stiffness_matrix"), kg, False)
        m_where = ((*loc, "inertia_matrix"), mg, False)
    grid = np.union1d(np.union1d(kg, mg), extra)
    K = _interp(kg, K, grid)
    M = _interp(mg, M, grid)
    if "twist" in block:
        tg, tv = _grid_values(src, (*loc, "twist"))
    else:
        tg, tv = _grid_values(src, ("components", blade, layout.shape, "twist"))
    tw = np.interp(grid, tg, tv)
    twist_deg = np.rad2deg(tw) if unit == "rad" else tw
    return _Stations(grid, K, M, twist_deg, loc, form, k_where, m_where)


def _timoschenko(
    src: _Source, loc: Loc, blade: str, extra: np.ndarray
) -> tuple[np.ndarray, list[dict[str, Any]]]:
    """Rows from the HAWC2-style block of windIO 1.x (axes and signs as documented in
    docs/interop.md; angles in radians)."""
    unit = "rad"
    names = (
        "A",
        "E",
        "G",
        "I_x",
        "I_y",
        "K",
        "dm",
        "k_x",
        "k_y",
        "pitch",
        "ri_x",
        "ri_y",
        "x_cg",
        "x_e",
        "x_sh",
        "y_cg",
        "y_e",
        "y_sh",
    )
    raw = {n: _grid_values(src, (*loc, n)) for n in names}
    grid = np.unique(np.concatenate([*(g for g, _ in raw.values()), extra]))
    v = {n: np.interp(grid, g, val) for n, (g, val) in raw.items()}
    tg, tv = _grid_values(src, ("components", blade, "outer_shape_bem", "twist"))
    twist = np.interp(grid, tg, tv)
    to_deg = np.rad2deg if unit == "rad" else (lambda a: a)
    rows = []
    for k in range(grid.size):
        EA, GA = v["E"][k] * v["A"][k], v["G"][k] * v["A"][k]
        # principal axes: I_x about x (flapwise axis): edgewise bending; I_y about y: flap
        D_p = np.diag(
            [
                EA,
                v["k_y"][k] * GA,
                v["k_x"][k] * GA,
                v["G"][k] * v["K"][k],
                v["E"][k] * v["I_y"][k],
                v["E"][k] * v["I_x"][k],
            ]
        )
        pitch = -float(np.deg2rad(to_deg(v["pitch"][k])))
        D_c = rotate_stiffness(D_p, pitch)

        def yz(x: float, y: float) -> np.ndarray:
            return wt_vector([x, y, 0.0])[1:]

        cg, ec, sc = (yz(v[f"x_{c}"][k], v[f"y_{c}"][k]) for c in ("cg", "e", "sh"))
        D = stiffness_at_reference(D_c, (float(ec[0]), float(ec[1])), (float(sc[0]), float(sc[1])))
        m = v["dm"][k]
        # radii of gyration about the elastic centre, principal axes; to the reference line
        Rp = twist_rotation(pitch)
        J_e = Rp @ np.diag([0.0, m * v["ri_y"][k] ** 2, m * v["ri_x"][k] ** 2]) @ Rp.T
        c = np.array([0.0, *cg])
        e = np.array([0.0, *ec])

        def par(d: np.ndarray) -> np.ndarray:
            return float(d @ d) * np.eye(3) - np.outer(d, d)

        J = J_e - m * par(c - e) + m * par(c)
        J[0, 0] = J[1, 1] + J[2, 2]
        row: dict[str, Any] = {"span": float(grid[k]), "m": float(m)}
        row.update(
            section_row(
                D=D, J=J, cg=(float(cg[0]), float(cg[1])), twist_deg=-float(to_deg(twist[k]))
            )
        )
        rows.append(row)
    return grid, rows


def _axis(
    src: _Source, locs: Sequence[Loc]
) -> tuple[Loc, dict[str, tuple[np.ndarray, np.ndarray]]]:
    for loc in locs:
        node: Any = src.data
        for part in loc:
            node = node.get(part) if isinstance(node, dict) else None
        if isinstance(node, dict):
            return loc, {c: _grid_values(src, (*loc, c)) for c in ("x", "y", "z")}
    raise src.fail(locs[0][:-1], "no `reference_axis` (x, y, z with grid and values)")


@dataclass(frozen=True)
class _Geometry:
    """Where the rows go, as deck values.

    Attributes:
        span: (n,) span fractions of the rows (along the pitch axis, or the arc when
            straightened).
        prebend: (n,) out-of-plane offsets, m (None: a straight axis, no keys written).
        sweep: (n,) in-plane offsets, m (None as prebend).
        length: blade length of the deck, m.
        comments: (n,) trailing comment of every row.
        notes: header notes.
    """

    span: np.ndarray
    prebend: np.ndarray | None
    sweep: np.ndarray | None
    length: float
    comments: tuple[str, ...]
    notes: tuple[str, ...]


def _axis_shape(
    axis: dict[str, tuple[np.ndarray, np.ndarray]],
) -> tuple[np.ndarray, np.ndarray, float, float, float]:
    """The axis's own grid points, its points there, arc length, largest prebend and sweep."""
    fine = np.union1d(np.union1d(axis["x"][0], axis["y"][0]), axis["z"][0])
    pts = np.stack([np.interp(fine, *axis[c]) for c in ("x", "y", "z")], axis=1)
    arc = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
    chord_dev = pts[:, :2] - pts[0, :2]
    bend = float(np.max(np.abs(chord_dev[:, 0])))
    sweep = float(np.max(np.abs(chord_dev[:, 1])))
    return fine, pts, arc, bend, sweep


def _straightened(grid: np.ndarray, arc: float, bend: float, sweep: float) -> _Geometry:
    """Rows along the arc length of the axis, offsets dropped (``--straighten``)."""
    notes = []
    if max(bend, sweep) > STRAIGHT_RTOL * arc:
        notes.append(
            f"STRAIGHTENED: prebend up to {bend:.4g} m and sweep up to {sweep:.4g} m "
            "neglected; the span is measured along the curved axis"
        )
    return _Geometry(
        grid.copy(), None, None, arc, tuple(f"grid {g:.6g}" for g in grid), tuple(notes)
    )


def _native(
    src: _Source,
    aloc: Loc,
    axis: dict[str, tuple[np.ndarray, np.ndarray]],
    shape: tuple[np.ndarray, np.ndarray, float, float, float],
    grid: np.ndarray,
) -> _Geometry:
    """Rows at the positions the reference axis gives (module docstring for the mapping)."""
    zg, zv = axis["z"]
    if np.any(np.diff(zv) <= 0) or np.any(np.diff(zg) <= 0):
        raise src.fail(
            (*aloc, "z"),
            "must rise strictly from root to tip (z is the pitch axis, and the deck's span is "
            "the fraction of its length); found a value not above the one before",
        )
    length = float(zv[-1] - zv[0])
    fine, pts, arc, _, _ = shape
    root = np.array([np.interp(0.0, *axis[c]) for c in ("x", "y")])
    if np.any(np.abs(root) > STRAIGHT_RTOL * length):
        raise src.fail(
            aloc,
            f"the reference axis starts at x = {root[0]:.6g} m, y = {root[1]:.6g} m; it must start "
            "at the blade root on the pitch axis (x = y = 0 at grid 0), where the deck's "
            "offsets are measured from",
        )
    zn = (zv - zv[0]) / length
    eps = np.finfo(float).eps
    # z proportional to its grid (the usual case): the rows keep the grid's own numbers
    span = grid.copy() if np.all(np.abs(zn - zg) <= 4 * eps) else np.interp(grid, zg, zn)
    x = np.interp(grid, *axis["x"]) - root[0]
    y = np.interp(grid, *axis["y"]) - root[1]
    curved = bool(np.any(x != 0.0) or np.any(y != 0.0))
    z = zv[0] + span * length
    comments = tuple(
        f"grid {g:.6g}" + (f"; axis x, y, z = {a:.6g}, {b:.6g}, {c:.6g} m" if curved else "")
        for g, a, b, c in zip(grid, x, y, z, strict=True)
    )
    arc_fraction = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    drift = float(np.max(np.abs(arc_fraction / arc - fine)))
    notes = [
        "reference axis (blade root frame: z the pitch axis, x towards the suction side, y "
        "towards the trailing edge) -> deck coned root frame: span = (z - z(0)) / L, "
        f"prebend = x, sweep = -y at every row, L = z(1) - z(0) = {length:.6g} m along the "
        f"pitch axis (arc length {arc:.6g} m); rows on the union of the section and axis grids; "
        "section properties per unit arc length as given",
    ]
    if curved:
        notes.append(
            f"prebend {float(x.min()) + 0.0:.4g} .. {float(x.max()) + 0.0:.4g} m, sweep "
            f"{float(-y.max()) + 0.0:.4g} .. {float(-y.min()) + 0.0:.4g} m; windIO defines the "
            "grid as the nondimensional arc length: here it differs from that of the "
            f"piecewise-linear axis by up to {drift:.2g} (the rows sit where x, y, z put them, "
            "whatever the grid's parametrisation)"
        )
    if zv[0] != 0.0:
        notes.append(f"the reference axis starts at z = {zv[0]:.6g} m; span measured from there")
    return _Geometry(
        span, x if curved else None, -y if curved else None, length, comments, tuple(notes)
    )


def _precone(src: _Source, cone: Any, unit: str, straighten: bool) -> tuple[float, list[str], str]:
    """``rotor.precone`` (deg) from the hub's ``cone_angle`` and the rotor orientation, with
    the header notes and the value's trailing comment."""
    loc: Loc = ("components", "hub", "cone_angle")
    if cone is None or cone == 0.0:
        return 0.0, [], ""
    cone = _number(src, loc, cone, "the rotor precone")
    cone_deg = float(np.rad2deg(cone)) if unit == "rad" else cone
    if straighten:
        return (
            0.0,
            [f"STRAIGHTENED: hub cone angle {cone_deg:.4g} deg neglected (radial blade)"],
            "",
        )
    assembly = src.data.get("assembly")
    orientation = assembly.get("rotor_orientation") if isinstance(assembly, dict) else None
    given = orientation is not None
    kind = str(orientation).lower() if given else "upwind"
    if kind not in ("upwind", "downwind"):
        raise src.fail(
            ("assembly", "rotor_orientation"), f"must be Upwind or Downwind, got {orientation!r}"
        )
    precone = -cone_deg if kind == "upwind" else cone_deg
    if not abs(precone) < 45.0:
        raise src.fail(loc, f"is {cone_deg:.4g} deg; a deck's precone must lie within +-45 deg")
    sign = "-" if kind == "upwind" else "+"
    note = (
        f"precone = {sign}cone_angle = {precone:.6g} deg: windIO's cone_angle is positive away "
        "from the tower, the deck's precone positive toward the angular velocity (downwind); "
        f"{kind} rotor"
        + ("" if given else " (assembly.rotor_orientation absent: windIO's default Upwind)")
    )
    comment = f"{sign}components.hub.cone_angle" + (" (rad -> deg)" if unit == "rad" else "")
    return precone, [note], comment


# overflowing products of huge values are refused by the deck validation of build_deck, naming
# the field; numpy's warnings would only clutter that message
def windio_to_deck(path: str | Path, **options: Any) -> ConvertedDeck:
    """Convert the blade of a WindIO turbine file to a deck (the structure only; with its
    ``aero`` block: `bladecli.interop.windio_aero.windio_aero_to_deck`).

    Args:
        path: the WindIO ``.yaml`` file.
        options: ``blade``, ``rpm``, ``elements``, ``straighten``, as `windio_parts`.

    Returns:
        The validated deck, its commented YAML text and the list of conversions made.

    Raises:
        DeckError: as `windio_parts`.
    """
    return windio_parts(path, **options).build()


@dataclass
class WindioParts:
    """The deck of a WindIO file as plain data, before it is validated and rendered.

    Attributes:
        src: the parsed file.  blade: the blade component's key.  layout: its windIO layout.
        data: the deck-shaped data.  notes, comments: the header notes and trailing comments.
        header: the first header lines.  grid: the windIO grid coordinate (0 root, 1 tip) of
        every row of ``data["sections"]``.
    """

    src: _Source
    blade: str
    layout: _Layout
    data: dict[str, Any]
    notes: list[str]
    comments: dict[Path_, str]
    header: list[str]
    grid: np.ndarray

    def build(self) -> ConvertedDeck:
        """Validate and render the deck (`bladecli.interop.deckwriter.build_deck`)."""
        src = self.src
        return build_deck(self.data, source=src.path, kind="WindIO", header=self.header,
                          notes=self.notes, comments=self.comments,
                          warnings=[src.encoding_note] if src.encoding_note else [])


@np.errstate(over="ignore", invalid="ignore")
def windio_parts(
    path: str | Path,
    *,
    blade: str | None = None,
    rpm: float = 0.0,
    elements: int | None = None,
    straighten: bool = False,
) -> WindioParts:
    """The deck of the blade of a WindIO turbine file as data, before it is validated and
    rendered (`WindioParts.build`, `windio_to_deck`).

    Args:
        path: the WindIO ``.yaml`` file.
        blade: name of the blade component under ``components`` (default: the only one).
        rpm: rotor speed written to the deck, rev/min (WindIO does not give one per blade).
        elements: number of 3-node elements of the deck's mesh.
        straighten: import a curved reference axis (prebend, sweep) and a coned hub as a
            straight, radial blade along the arc length of its axis, recording what is dropped
            in the deck's header. Without it they become ``sections[i].prebend`` /
            ``.sweep`` and ``rotor.precone``.

    Raises:
        DeckError: the file cannot be read, lacks the beam properties, or holds something the
            deck cannot express; the message names the file, the field and its line.
    """
    src = _load(Path(path))
    name = _blade_key(src, blade)
    layout = _layout(src, name)
    eloc, eblock = _elastic_block(src, name, layout)
    notes: list[str] = [layout.reason]
    comments: dict[Path_, str] = {}
    outer_axis: Loc = ("components", name, "outer_shape_bem", "reference_axis")
    if layout.major == 2:
        if "stiffness_matrix" not in eblock:
            raise src.fail(
                eloc,
                "the key `stiffness_matrix` is missing (windIO 2.x gives the beam as "
                "stiffness_matrix K11..K66 and inertia_matrix)",
            )
        sloc = eloc
        axis_locs = [("components", name, "reference_axis")]
        matrices = True
    elif "six_x_six" in eblock or "stiffness_matrix" in eblock:
        sloc = (*eloc, "six_x_six") if "six_x_six" in eblock else eloc
        axis_locs = [(*sloc, "reference_axis"), (*eloc, "reference_axis"), outer_axis]
        matrices = True
    elif "timoschenko_hawc" in eblock:
        sloc = (*eloc, "timoschenko_hawc")
        axis_locs = [(*sloc, "reference_axis"), outer_axis]
        matrices = False
    else:
        raise src.fail(
            eloc,
            "neither `six_x_six`, `stiffness_matrix` nor `timoschenko_hawc` "
            "is given; bladecli imports one of these beam descriptions",
        )
    aloc, axis = _axis(src, axis_locs)
    shape = _axis_shape(axis)
    fine, _, arc, bend, sweep = shape
    if arc <= 0:
        raise src.fail(aloc, "the reference axis has zero length")
    # a curved axis imported as such: rows also at its own grid points, so the deck's
    # piecewise-linear axis is the file's
    extra = fine if max(bend, sweep) > 0.0 and not straighten else np.zeros(0)
    if matrices:
        st = _six_x_six(src, eloc, eblock, name, extra, layout)
        grid = st.grid
        rows = _rows_from_matrices(src, st)
        notes.append(
            f"sections from {_dotted(st.loc)}: {st.form}; BeamDyn axes (x flapwise, "
            "y to the trailing edge, z spanwise) -> deck axes (x = z, y = -y, z = x)"
        )
        notes.append(
            "stiffness and inertia are about the reference axis, as in the deck; "
            "cg = [-cm_y, cm_x]; an inertia product i_cp turns the row's axes to the "
            "principal inertia axes (stiffness and cg rotated with them)"
        )
    else:
        grid, rows = _timoschenko(src, sloc, name, extra)
        notes.append(
            f"sections from {_dotted(sloc)} (HAWC2-style): EA = E A, EIy = E I_y, "
            "EIz = E I_x, GJ = G K, GAz = k_x G A, GAy = k_y G A, Jy = dm ri_y^2, "
            "Jz = dm ri_x^2 (about the elastic centre, moved to the reference line); "
            "x/y offsets in WindIO blade axes; principal axes at twist + pitch"
        )
    unit = layout.unit
    notes.extend(_damping_notes(src, eloc, eblock))
    notes.append(
        f"angles read in {'radians (windIO 1.x)' if unit == 'rad' else 'degrees (windIO 2.x)'}; "
        "twist = -twist (WindIO twist is positive towards feather, the deck's "
        "positive nose-up about x)"
    )
    geo = (
        _straightened(grid, arc, bend, sweep)
        if straighten
        else _native(src, aloc, axis, shape, grid)
    )
    notes.extend(geo.notes)
    for k, row in enumerate(rows):
        row["span"] = float(geo.span[k])
        if geo.prebend is not None and geo.sweep is not None:
            row["prebend"] = float(geo.prebend[k]) + 0.0
            row["sweep"] = float(geo.sweep[k]) + 0.0
        comments[("sections", k)] = geo.comments[k]
    hub = src.data["components"].get("hub", {})
    root_radius = 0.0
    if isinstance(hub, dict) and "diameter" in hub:
        loc = ("components", "hub", "diameter")
        d = _number(src, loc, hub["diameter"], "the hub diameter, m")
        if d < 0:
            raise src.fail(loc, "must be a number >= 0")
        root_radius = 0.5 * d
        comments[("rotor", "root_radius")] = "components.hub.diameter / 2"
        notes.append(f"root_radius = hub diameter / 2 = {root_radius:g} m")
    precone, cone_notes, cone_comment = _precone(
        src, hub.get("cone_angle") if isinstance(hub, dict) else None, unit, straighten
    )
    notes.extend(cone_notes)
    rotor: dict[str, Any] = {
        "radius": root_radius + geo.length,
        "root_radius": root_radius,
        "rpm": float(rpm),
        "root": "hingeless",
        "pitch": 0.0,
    }
    if precone != 0.0:
        rotor["precone"] = precone
        comments[("rotor", "precone")] = cone_comment
    blades = _blade_count(src)
    if blades is not None:
        rotor["blades"] = blades
        comments[("rotor", "blades")] = "assembly.number_of_blades"
    rotor["kind"] = "wind"
    comments[("rotor", "kind")] = "a windIO file describes a wind turbine"
    data: dict[str, Any] = {
        "schema_version": 1,
        "name": str(src.data.get("name", Path(path).stem)) + f" ({name})",
        "description": f"Imported from WindIO file {Path(path).name}, component {name}.",
        "rotor": rotor,
        "mesh": "auto" if elements is None else {"elements": int(elements)},
        "sections": rows,
    }
    comments[("rotor", "radius")] = (
        "root_radius + length of the reference axis"
        if straighten
        else "root_radius + z(1) - z(0) of the reference axis (along the pitch axis)"
    )
    comments[("rotor", "rpm")] = "from --rpm (WindIO gives no blade speed)"
    comments[("rotor", "root")] = "wind-turbine blade: cantilevered at the hub"
    mesh_note = ("mesh: auto (element boundaries on the table rows)" if elements is None
                 else f"{elements} elements")
    notes.append(f"rotor speed {rpm:g} rpm from the command line; root cantilevered; {mesh_note}")
    header = [
        f"bladecli deck imported from WindIO file {Path(path).name} (component {name})",
        "by `blade import windio`.",
    ]
    return WindioParts(src, name, layout, data, notes, comments, header, np.asarray(grid))


def _blade_count(src: _Source) -> int | None:
    """``assembly.number_of_blades`` (an integer 1..100), or None when the file has none."""
    assembly = src.data.get("assembly")
    value = assembly.get("number_of_blades") if isinstance(assembly, dict) else None
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 100:
        raise src.fail(("assembly", "number_of_blades"),
                       f"must be an integer from 1 to 100 (the rotor's blade count), got {value!r}")
    return value


def _damping_notes(src: _Source, eloc: Loc, eblock: dict[str, Any]) -> list[str]:
    """The windIO 2.x ``structural_damping`` as a header note (the deck has no damping yet)."""
    damping = eblock.get("structural_damping")
    if damping is None:
        return []
    loc = (*eloc, "structural_damping")
    if not isinstance(damping, dict) or "mu" not in damping:
        raise src.fail(loc, "must be a mapping with `mu` (six damping coefficients)")
    mu = _numbers(src, (*loc, "mu"), damping["mu"], 6)
    values = ", ".join(number(float(v)) for v in mu)
    return [
        f"{_dotted(loc)}.mu = [{values}] s (viscous damping proportional to the strain rates, "
        "in the order of K11..K66): kept here as data; the deck has no damping field yet "
        "and the normal modes are undamped"
    ]


def _rows_from_matrices(src: _Source, st: _Stations) -> list[dict[str, Any]]:
    rows = []
    for k in range(st.grid.size):
        K, M = st.K[k], st.M[k]
        where = st.where(k, stiffness=False)
        _check_mass(src, where, M)
        m = float(M[0, 0])
        x_cm, y_cm = M[1, 5] / m, -M[0, 5] / m
        D = wt_section_matrix(K)
        kwhere = st.where(k, stiffness=True)
        for i, label in enumerate(
            (
                "K33 (EA)",
                "K22 (edgewise shear)",
                "K11 (flapwise shear)",
                "K66 (GJ)",
                "K55 (flap EI)",
                "K44 (edge EI)",
            )
        ):
            if not D[i, i] > 0:
                raise src.fail(
                    kwhere,
                    f"{label} = {D[i, i]:g} must be > 0 (the deck needs every "
                    "diagonal stiffness; give a large value for a rigid one)",
                )
        problem = definiteness_problem(D)
        if problem is not None:
            raise src.fail(kwhere, f"the 6x6 stiffness matrix is not positive definite: {problem}")
        J = wt_tensor(M[3:, 3:])
        cg = wt_vector([x_cm, y_cm, 0.0])
        problem = inertia_problem(inertia_about_cg(m, J, (float(cg[1]), float(cg[2]))))
        if problem is not None:
            raise src.fail(
                where,
                "the inertia (i_edge, i_flap, i_plr, i_cp, about the reference "
                f"axis) less the parallel-axis terms of the centre of mass {problem}",
            )
        row: dict[str, Any] = {"span": float(st.grid[k]), "m": m}
        row.update(
            section_row(
                D=D, J=J, cg=(float(cg[1]), float(cg[2])), twist_deg=-float(st.twist_deg[k])
            )
        )
        rows.append(row)
    return rows


def _check_mass(src: _Source, where: Loc, M: np.ndarray) -> None:
    """Refuse a 6x6 mass matrix that is not that of a rigid section in its plane."""
    m = float(M[0, 0])
    if not m > 0:
        raise src.fail(where, f"the mass per length M11 = {m:g} must be > 0")
    scale = m
    tol = STRUCTURE_RTOL
    if abs(M[1, 1] - m) > tol * scale or abs(M[2, 2] - m) > tol * scale:
        raise src.fail(
            where,
            f"M11, M22, M33 = {m:g}, {M[1, 1]:g}, {M[2, 2]:g} must be equal (one mass per length)",
        )
    trans = [(0, 1), (0, 2), (1, 2), (0, 3), (0, 4), (1, 3), (1, 4), (2, 5)]
    length = np.sqrt(max(abs(M[3, 3]), abs(M[4, 4]), abs(M[5, 5]), 1e-300) / m)
    for i, j in trans:
        if abs(M[i, j]) > tol * m * max(length, 1.0):
            raise src.fail(
                where,
                f"M{i + 1}{j + 1} = {M[i, j]:g} must be 0 for a rigid section "
                "(only M16, M26, M34, M35 couple translation and rotation)",
            )
    x_cm, y_cm = M[1, 5] / m, -M[0, 5] / m
    if abs(M[2, 3] - m * y_cm) > tol * m * max(length, 1.0) or abs(
        M[2, 4] + m * x_cm
    ) > tol * m * max(length, 1.0):
        raise src.fail(
            where,
            "the couplings M34, M35 do not match M16, M26 (centre of mass "
            f"x = {x_cm:g}, y = {y_cm:g} m from M26 / M11 and -M16 / M11)",
        )
    for i, j in ((3, 5), (4, 5)):
        if abs(M[i, j]) > tol * max(abs(M[5, 5]), 1e-300):
            raise src.fail(
                where,
                f"M{i + 1}{j + 1} = {M[i, j]:g}: a product of inertia with the "
                "spanwise axis cannot be expressed in a deck (section inertia is "
                "Jx, Jy, Jz in the section's principal axes)",
            )


def blade_names(path: str | Path) -> list[str]:
    """Names of the blade components of a WindIO file (for messages and tests)."""
    src = _load(Path(path))
    comps = src.data.get("components", {})
    return [k for k, v in comps.items() if str(k).startswith("blade") and isinstance(v, Mapping)]
