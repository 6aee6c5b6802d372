"""The ``aero`` block of a deck from a WindIO file (``blade import windio --aero``, issue 25).

Mapping (docs/interop.md, "Aerodynamics from windIO"), on the union of the outer shape's grids
and the airfoil positions, each row placed at the deck span of its grid coordinate (as the
structural rows: `bladecli.interop.windio.windio_parts`):

* ``chord``: the outer shape's chord (m), linear between its grid points;
* ``twist``: minus the outer shape's twist (windIO: + toward feather; the deck: + nose up),
  written on the rows where it differs from the deck's structural twist at that span by more
  than `TWIST_TOL` deg (rows without one take the structural twist);
* ``ac``: the aerodynamic centre from the reference axis, m, + toward the leading edge:
  ``ac = d_LE - x_ac c``, with d_LE the distance from the reference axis forward to the leading
  edge (windIO 2.x ``section_offset_y``, m; windIO 1.x ``pitch_axis`` x chord) and x_ac the
  airfoil's ``aerodynamic_center`` (chord fraction from the leading edge);
* ``lift_slope, alpha0, cd0, cd1, cd2, cm0``: the linear part of each airfoil's polar
  (`bladecli.interop.polars.linear_polar`: around the zero-lift angle, the window
  `~bladecli.interop.polars.FIT_WINDOW_DEG`), of the configuration the position names and the
  first Reynolds-number set, linear in span between two airfoil positions (as are
  ``aerodynamic_center``; windIO recommends PCHIP between airfoils: linear is what the deck
  does between rows);
* ``density``: ``environment.air_density`` if the file gives it, else 1.225 kg/m^3;
* ``operation``: wind, BEM induction, at the rated wind speed V = Omega_rated R / TSR
  (``control.rated_rotor_speed``, rev/min, and ``control.optimal_tsr``; R the rotor radius
  ``assembly.rotor_diameter / 2``, else the deck's ``rotor.radius``), with the pitch of
  ``control.min_pitch_table`` at V (else 0). Without a rated rotor speed the operation is at the
  deck's rotor speed (``--rpm``) and the tip speed ratio `DEFAULT_TSR` (or the file's
  optimal_tsr), which the deck's header says. ``rotor.rpm`` is ``--rpm``, or the rated rotor
  speed when ``--rpm`` is 0.

No numerics beyond the polar fit; the deck is validated by the deck schema.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from bladecli.interop.deckwriter import ConvertedDeck
from bladecli.interop.polars import LinearPolar, PolarError, linear_polar
from bladecli.interop.windio import (
    Loc,
    WindioParts,
    _dotted,
    _get,
    _grid_values,
    _number,
    _numbers,
    _Source,
    windio_parts,
)

DEFAULT_DENSITY = 1.225
"""Air density without ``environment.air_density``, kg/m^3 (sea level, ISA)."""

DEFAULT_TSR = 7.0
"""Tip speed ratio of the operation of a file without ``control.optimal_tsr`` and rated rotor
speed (a typical three-bladed design value)."""

TWIST_TOL = 1.0e-6
"""deg: an aerodynamic twist within this of the structural one is not written."""


def windio_aero_to_deck(path: str | Path, **options: Any) -> ConvertedDeck:
    """`bladecli.interop.windio.windio_to_deck` (the same ``options``) with the ``aero`` block
    of the file's outer shape and airfoil polars and ``physics.aerodynamics: quasi-steady``
    (module doc).

    Raises:
        DeckError: as windio_to_deck, or the outer shape, an airfoil or its polar is missing or
            cannot be fitted (the message names the file, the field and its line).
    """
    parts = windio_parts(path, **options)
    add_aero(parts, float(options.get("rpm", 0.0)))
    return parts.build()


def add_aero(parts: WindioParts, rpm: float) -> None:
    """Put ``physics`` and ``aero`` (and the rated ``rotor.rpm``) into ``parts`` (module doc)."""
    src, layout = parts.src, parts.layout
    shape: Loc = ("components", parts.blade, layout.shape)
    deg = np.rad2deg if layout.unit == "rad" else (lambda v: np.asarray(v, dtype=float))
    cg, chord = _grid_values(src, (*shape, "chord"))
    tg, twist = _grid_values(src, (*shape, "twist"))
    if layout.major == 2:
        og, offset = _grid_values(src, (*shape, "section_offset_y"))
        offset_note = "section_offset_y (m from the reference axis forward to the leading edge)"
    else:
        og, frac = _grid_values(src, (*shape, "pitch_axis"))
        offset = frac * np.interp(og, cg, chord)
        offset_note = "pitch_axis x chord (the reference axis's chord fraction from the LE)"
    positions, names, where = _positions(src, shape, layout.major)
    fits, centres = _airfoils(src, names, where, layout.unit)
    grid = np.unique(np.concatenate([cg, tg, og, positions]))
    rows_span = np.array([row["span"] for row in parts.data["sections"]])
    rows_twist = np.array([row.get("twist", 0.0) for row in parts.data["sections"]])
    span = np.interp(grid, parts.grid, rows_span)
    aero_twist = -deg(np.interp(grid, tg, twist))
    structural = np.interp(span, rows_span, rows_twist)
    c = np.interp(grid, cg, chord)
    x_ac = np.interp(grid, positions, centres)

    def coefficient(name: str) -> np.ndarray:
        return np.interp(grid, positions, [getattr(f, name) for f in fits])

    coef = {name: coefficient(name)
            for name in ("lift_slope", "alpha0", "cd0", "cd1", "cd2", "cm0")}
    ac = np.interp(grid, og, offset) - x_ac * c
    rows: list[dict[str, Any]] = []
    for k in range(grid.size):
        row: dict[str, Any] = {"span": float(span[k]), "chord": float(c[k]), "ac": float(ac[k])}
        if abs(aero_twist[k] - structural[k]) > TWIST_TOL:
            row["twist"] = float(aero_twist[k])
        row.update({name: float(v[k]) + 0.0 for name, v in coef.items()})
        rows.append(row)
    operation, op_notes, rotor_rpm = _operation(src, parts, rpm)
    if rotor_rpm is not None:
        parts.data["rotor"]["rpm"] = rotor_rpm
        parts.comments[("rotor", "rpm")] = "control.rated_rotor_speed (--rpm 0)"
        parts.notes[:] = [n.replace("rotor speed 0 rpm from the command line",
                                    f"rotor speed {rotor_rpm:.6g} rpm, the file's rated one "
                                    "(--rpm 0 with --aero)") for n in parts.notes]
    density, density_note = _density(src)
    parts.data["physics"] = {"aerodynamics": "quasi-steady"}
    parts.data["aero"] = {"density": density, "operation": operation, "sections": rows}
    parts.comments[("aero", "density")] = density_note
    for k, g in enumerate(grid):
        parts.comments[("aero", "sections", k)] = f"windIO grid {g:.6g}"
    fitted = "; ".join(f"{n}: a = {f.lift_slope:.4g}/rad, alpha0 = {f.alpha0:.3g} deg, "
                       f"{f.rows} rows, rms {f.rms_cl:.2g}" for n, f in _unique(names, fits))
    parts.notes += [
        f"aero from {_dotted(shape)}: chord; twist = -twist where it differs from the "
        f"structural twist; ac = d_LE - aerodynamic_center x chord (m, + toward the leading "
        f"edge), d_LE = {offset_note}",
        "polars: the linear part of each airfoil's first Reynolds-number set around its "
        "zero-lift angle (lift from -2 to +8 deg about it: Cl = lift_slope (alpha - alpha0), "
        "Cd quadratic, Cm its mean; docs/interop.md), linear in span between airfoil "
        f"positions; {fitted}",
        *op_notes,
    ]


def _unique(names: list[str], fits: list[LinearPolar]) -> list[tuple[str, LinearPolar]]:
    seen: dict[str, LinearPolar] = {}
    for n, f in zip(names, fits, strict=True):
        seen.setdefault(n, f)
    return list(seen.items())


def _positions(src: _Source, shape: Loc, major: int
               ) -> tuple[np.ndarray, list[str], list[tuple[Loc, str]]]:
    """The airfoil positions (grid), names and (location, configuration) of every one."""
    if major == 1:
        loc: Loc = (*shape, "airfoil_position")
        block = _get(src, loc)
        grid = _numbers(src, (*loc, "grid"), block.get("grid"))
        labels = block.get("labels")
        if not isinstance(labels, list) or len(labels) != grid.size or not all(
                isinstance(x, str) for x in labels):
            raise src.fail((*loc, "labels"), f"must be {grid.size} airfoil names, one per "
                                             "grid point")
        where = [((*loc, "labels", i), "default") for i in range(grid.size)]
        names = list(labels)
    else:
        loc = (*shape, "airfoils")
        items = _get(src, loc, list)
        grid_list, names, where = [], [], []
        for i, item in enumerate(items):
            iloc = (*loc, i)
            if not isinstance(item, dict) or not isinstance(item.get("name"), str):
                raise src.fail(iloc, "must be a mapping with `name` and `spanwise_position`")
            grid_list.append(_number(src, (*iloc, "spanwise_position"),
                                     item.get("spanwise_position"), "grid coordinate, 0 to 1"))
            config = item.get("configuration") or ["default"]
            names.append(item["name"])
            where.append((iloc, str(config[0]) if isinstance(config, list) else str(config)))
        grid = np.array(grid_list)
    if grid.size < 1 or np.any(np.diff(grid) <= 0.0) or grid[0] < 0.0 or grid[-1] > 1.0:
        raise src.fail(loc, "the airfoil positions must increase strictly from 0 to 1 (one "
                            "airfoil per position; the deck is linear between them)")
    return grid, names, where


def _airfoils(src: _Source, names: list[str], where: list[tuple[Loc, str]], unit: str
              ) -> tuple[list[LinearPolar], np.ndarray]:
    """The fitted polar and the aerodynamic centre of every position's airfoil."""
    table = _get(src, ("airfoils",), list)
    by_name = {a.get("name"): i for i, a in enumerate(table) if isinstance(a, dict)}
    fits, centres = [], []
    cache: dict[tuple[str, str], LinearPolar] = {}
    for name, (loc, config) in zip(names, where, strict=True):
        if name not in by_name:
            raise src.fail(loc, f"names the airfoil {name!r}, which the top-level `airfoils` "
                                "does not hold")
        aloc: Loc = ("airfoils", by_name[name])
        foil = table[by_name[name]]
        centres.append(_number(src, (*aloc, "aerodynamic_center"),
                               foil.get("aerodynamic_center"),
                               "chord fraction from the leading edge"))
        if (name, config) not in cache:
            cache[(name, config)] = _fit(src, aloc, foil, config, unit)
        fits.append(cache[(name, config)])
    return fits, np.array(centres)


def _fit(src: _Source, aloc: Loc, foil: dict[str, Any], config: str, unit: str) -> LinearPolar:
    """The linear part of the airfoil's polar of ``config`` (first Reynolds-number set)."""
    polars = _get(src, (*aloc, "polars"), list)
    index = next((i for i, p in enumerate(polars)
                  if isinstance(p, dict) and str(p.get("configuration", "default")) == config),
                 0)
    ploc: Loc = (*aloc, "polars", index)
    if unit == "deg":  # windIO 2.x: re_sets of cl, cd, cm in degrees
        ploc = (*ploc, "re_sets", 0)
        keys = ("cl", "cd", "cm")
    else:  # windIO 1.x: c_l, c_d, c_m in radians
        keys = ("c_l", "c_d", "c_m")
    curves = []
    for key in keys:
        loc = (*ploc, key)
        block = _get(src, loc)
        grid = _numbers(src, (*loc, "grid"), block.get("grid"))
        curves.append((grid, _numbers(src, (*loc, "values"), block.get("values"), grid.size)))
    scale = 1.0 if unit == "deg" else 180.0 / np.pi
    alpha = np.unique(np.concatenate([g for g, _ in curves])) * scale
    values = [np.interp(alpha, g * scale, v) for g, v in curves]
    try:
        return linear_polar(alpha, *values)
    except PolarError as exc:
        raise src.fail(ploc, f"{exc} ({foil.get('name')!r})") from None


def _density(src: _Source) -> tuple[float, str]:
    env = src.data.get("environment")
    if isinstance(env, dict) and "air_density" in env:
        value = _number(src, ("environment", "air_density"), env["air_density"], "kg/m^3")
        return value, "environment.air_density"
    return DEFAULT_DENSITY, "the file gives no environment.air_density: sea level"


def _operation(src: _Source, parts: WindioParts, rpm: float
               ) -> tuple[dict[str, Any], list[str], float | None]:
    """The wind operation (module doc), its notes and the rated rotor speed for rotor.rpm
    (None: keep ``--rpm``)."""
    control = src.data.get("control")
    control = control if isinstance(control, dict) else {}
    assembly = src.data.get("assembly")
    radius = float(parts.data["rotor"]["radius"])
    radius_note = "rotor.radius"
    if isinstance(assembly, dict) and "rotor_diameter" in assembly:
        radius = 0.5 * _number(src, ("assembly", "rotor_diameter"), assembly["rotor_diameter"],
                               "m")
        radius_note = "assembly.rotor_diameter / 2"
    tsr = DEFAULT_TSR
    tsr_note = f"tip speed ratio {DEFAULT_TSR:g} (the file gives no control.optimal_tsr)"
    if "optimal_tsr" in control:
        tsr = _number(src, ("control", "optimal_tsr"), control["optimal_tsr"], "tip speed ratio")
        tsr_note = "control.optimal_tsr"
    rated = None
    if "rated_rotor_speed" in control:
        rated = _number(src, ("control", "rated_rotor_speed"), control["rated_rotor_speed"],
                        "rev/min")
    speed = rated if rated is not None else rpm
    if not speed > 0.0 or not tsr > 0.0:
        raise src.fail(("control",), "gives no rated_rotor_speed (rev/min): give the rotor "
                                     "speed of the aerodynamic operation with --rpm")
    wind = speed * np.pi / 30.0 * radius / tsr
    pitch, pitch_note = 0.0, "pitch 0 (the file gives no control.min_pitch_table)"
    table = control.get("min_pitch_table")
    if isinstance(table, dict):
        loc: Loc = ("control", "min_pitch_table")
        ws = _numbers(src, (*loc, "wind_speed"), table.get("wind_speed"))
        pitch = float(np.interp(wind, ws, _numbers(src, (*loc, "min_pitch"),
                                                   table.get("min_pitch"), ws.size)))
        pitch_note = "pitch from control.min_pitch_table at that wind speed"
    what = ("the rated wind speed, control.rated_rotor_speed" if rated is not None
            else "the wind speed of --rpm")
    induction = "bem" if parts.data["rotor"].get("blades") else "none"
    notes = [f"aero.operation: wind {wind:.4g} m/s = Omega R / TSR, {what} ({speed:.6g} rpm), "
             f"R = {radius_note} ({radius:.6g} m), {tsr_note} ({tsr:g}); {pitch_note} "
             f"({pitch:.4g} deg); induction {induction}"
             + ("" if induction == "bem" else " (no assembly.number_of_blades)")]
    operation = {"kind": "wind", "wind_speed": float(wind), "pitch": pitch + 0.0,
                 "induction": induction}
    return operation, notes, (rated if rated is not None and rpm == 0.0 else None)
