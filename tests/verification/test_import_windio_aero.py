"""`blade import windio --aero`: the deck's `aero` block from a windIO file's outer shape and
airfoil polars (issue 25), checked against the raw file.

Sources and tolerances:
* tests/data/windio/reference/IEA-15-240-RWT.yaml (windIO 2.1.1, as shipped) [exact]: at a few
  grid points of the outer shape, chord, twist (minus the file's), ac (section_offset_y minus
  the airfoil's aerodynamic_center x chord, both linear between their own grid points and the
  airfoil positions) and the polars' linear part (an independent least-squares fit of the
  file's Cl and Cd rows from -2 to +8 deg about the zero-lift angle found here by linear
  interpolation, interpolated linearly between the airfoil positions) are recomputed from
  the yaml read by yaml.safe_load: equal to 1e-9 relative (round-off of two least-squares
  solves by different algorithms); the operation's wind speed is the file's rated rotor speed
  x rotor radius / optimal TSR to round-off; the deck runs `blade modes --aero` with no
  warning.
* Without --aero the deck is the structural one, unchanged.
* The Wright test files have no chord: --aero is refused with a message naming the field.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from bladecli.cli import app
from bladecli.errors import DeckError
from bladecli.interop.windio import windio_to_deck
from bladecli.interop.windio_aero import windio_aero_to_deck

DATA = Path(__file__).resolve().parents[1] / "data" / "windio"
IEA15 = DATA / "reference" / "IEA-15-240-RWT.yaml"
runner = CliRunner()


@pytest.fixture(scope="module")
def raw() -> dict:
    return yaml.safe_load(IEA15.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def converted():
    return windio_aero_to_deck(IEA15)


def _curve(block: dict) -> tuple[np.ndarray, np.ndarray]:
    return np.array(block["grid"], dtype=float), np.array(block["values"], dtype=float)


def _fit(foil: dict) -> dict[str, float]:
    """The linear part of an airfoil's first polar, fitted here independently."""
    rs = foil["polars"][0]["re_sets"][0]
    a_cl, cl = _curve(rs["cl"])
    a_cd, cd = _curve(rs["cd"])
    a_cm, _ = _curve(rs["cm"])
    if np.all(np.abs(cl) < 1e-3):
        return {"lift_slope": 0.0, "alpha0": 0.0, "cd0": float(np.interp(0.0, a_cd, cd)),
                "cd1": 0.0, "cd2": 0.0}
    # zero lift: the - to + sign change of Cl nearest to 0 deg
    roots = [a_cl[i] - cl[i] * (a_cl[i + 1] - a_cl[i]) / (cl[i + 1] - cl[i])
             for i in range(a_cl.size - 1) if cl[i] < 0.0 <= cl[i + 1] and abs(a_cl[i]) <= 20]
    z = min(roots, key=abs)
    alpha = np.union1d(np.union1d(a_cl, a_cd), a_cm)
    alpha = alpha[(alpha >= z - 2.0) & (alpha <= z + 8.0)]
    x = np.deg2rad(alpha)
    A1 = np.stack([x, np.ones_like(x)], axis=1)
    slope, icpt = np.linalg.lstsq(A1, np.interp(alpha, a_cl, cl), rcond=None)[0]
    A2 = np.stack([np.ones_like(x), x, x**2], axis=1)
    c0, c1, c2 = np.linalg.lstsq(A2, np.interp(alpha, a_cd, cd), rcond=None)[0]
    return {"lift_slope": slope, "alpha0": np.rad2deg(-icpt / slope), "cd0": c0, "cd1": c1,
            "cd2": c2}


@pytest.mark.parametrize("k", [0, 4, 15, 25, 35, 45, -1])
def test_iea15_aero_rows_recomputed_from_the_raw_file(raw, converted, k: int) -> None:
    blade = raw["components"]["blade"]
    shape = blade["outer_shape"]
    g = shape["chord"]["grid"][k]  # a grid point of the outer shape
    chord = np.interp(g, *_curve(shape["chord"]))
    twist = np.interp(g, *_curve(shape["twist"]))
    offset = np.interp(g, *_curve(shape["section_offset_y"]))
    foils = {f["name"]: f for f in raw["airfoils"]}
    pos = np.array([p["spanwise_position"] for p in shape["airfoils"]])
    names = [p["name"] for p in shape["airfoils"]]
    centre = np.interp(g, pos, [foils[n]["aerodynamic_center"] for n in names])
    fits = [_fit(foils[n]) for n in names]
    want = {k: np.interp(g, pos, [f[k] for f in fits]) for k in fits[0]}
    # the deck span of grid point g: (z(g) - z(0)) / (z(1) - z(0)) of the reference axis
    zg, zv = _curve(blade["reference_axis"]["z"])
    span = (np.interp(g, zg, zv) - zv[0]) / (zv[-1] - zv[0])
    rows = converted.deck.aero.sections
    row = min(rows, key=lambda r: abs(r.span - span))
    assert row.span == pytest.approx(span, abs=1e-12)
    assert row.chord == pytest.approx(chord, rel=1e-12)
    assert row.ac == pytest.approx(offset - centre * chord, abs=1e-12 * chord)
    assert row.twist == pytest.approx(-twist, abs=1e-9)
    for key, value in want.items():
        scale = max(abs(value), 1e-3 if key.startswith("cd") else 1.0)
        assert getattr(row, key) == pytest.approx(value, abs=1e-9 * scale), key


def test_iea15_operation_density_and_blades(raw, converted) -> None:
    deck = converted.deck
    control = raw["control"]
    radius = raw["assembly"]["rotor_diameter"] / 2
    wind = control["rated_rotor_speed"] * np.pi / 30 * radius / control["optimal_tsr"]
    op = deck.aero.operation
    assert (op.kind, op.induction) == ("wind", "bem")
    assert op.wind_speed == pytest.approx(wind, rel=1e-14)
    assert 10.5 < op.wind_speed < 10.7  # the IEA-15's published rated wind speed: 10.59 m/s
    pitch = np.interp(wind, control["min_pitch_table"]["wind_speed"],
                      control["min_pitch_table"]["min_pitch"])
    assert op.pitch == pytest.approx(pitch, rel=1e-14)
    assert deck.aero.density == 1.225  # the file has no environment.air_density
    assert deck.rotor.blades == raw["assembly"]["number_of_blades"]
    assert deck.rotor.rpm == control["rated_rotor_speed"]  # --rpm 0: the rated speed
    assert deck.physics.aerodynamics == "quasi-steady"


def test_without_aero_the_deck_is_the_structural_one() -> None:
    plain = windio_to_deck(IEA15, rpm=7.56)
    assert plain.deck.aero is None and plain.deck.physics.aerodynamics == "none"
    aero = windio_aero_to_deck(IEA15, rpm=7.56)
    assert aero.deck.rotor.rpm == 7.56  # an explicit --rpm is kept
    assert aero.deck.sections == plain.deck.sections
    assert aero.text.startswith(plain.text.split("#   - aero from")[0].rsplit("\n#   -", 1)[0])


@pytest.mark.parametrize("name", ["wright_six_x_six.yaml", "wright_v2.yaml"])
def test_aero_refused_without_an_outer_shape_chord(name: str, tmp_path: Path) -> None:
    with pytest.raises(DeckError, match="chord"):
        windio_aero_to_deck(DATA / name)
    res = runner.invoke(app, ["import", "windio", str(DATA / name), "--aero", "-o",
                              str(tmp_path / "d.yaml")])
    assert res.exit_code == 2, res.output  # a bad input file, as every importer's
    assert "chord" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "d.yaml").exists()


def test_imported_deck_runs_modes_aero_without_warning(tmp_path: Path) -> None:
    out = tmp_path / "iea15.yaml"
    res = runner.invoke(app, ["import", "windio", str(IEA15), "--aero", "--elements", "30",
                              "-o", str(out)])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["modes", str(out), "--aero", "--count", "4", "--no-plot",
                              "--no-estimate", "--json", "--out", str(tmp_path / "m")])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output.lower()
    doc = json.loads(res.stdout)
    assert doc["aero"]["kind"] == "wind" and doc["aero"]["thrust_n"] > 0
