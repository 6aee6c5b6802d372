"""The rotorcraft gallery decks (UH-60A, SA 330 Puma) against closed forms and published data.

Glossary: e hinge radius (m); S1 = int m (r - e) dr, I = int m (r - e)^2 dr about the hinge
(kg m, kg m^2); nu = omega / Omega (per rev); h element length, L blade length.

* Puma rigid blade on its separate hinges (closed form, docs/theory.md "Hubs", zero precone):
  nu_b^2 = 1 + e_b S1_b / I_b (flap), nu_z^2 = e_z S1_z / (I_z + int Jz cos^2 twist dr) (lag:
  the sections' own inertia about z adds to I), each about its own hinge, from the deck's own
  tables and point mass (the tables' mass between the hinges), on the deck made near-rigid
  (stiffnesses x 1e4). Tolerance: the finite-volume lumping of a mass linear over an element
  (0.2113 : 0.5774 : 0.2113 of it at its nodes) integrates S1 exactly and I with the error
  0.0224 m h^3 per element, so |dI / I| <= 0.067 (h/L)^2 summed over the blade; nu_z^2 ~ 1/I
  gives |d nu_z / nu_z| <= 0.034 (h/L)^2 and nu_b the same times (nu_b^2 - 1) / nu_b^2. With
  h/L <= 1/40 (the automatic mesh), and a factor 4 for the mass steps inside elements, the
  bounds are 8.4e-5 (lag) and 4.8e-6 (flap); the residual elasticity, (Omega / omega_elastic)^2
  x 1e-4, is below 1e-7.
* UH-60A non-rotating elastic flap modes 2F, 3F (no hinge spring moves them) against
  Bowen-Davies' fan plot at zero speed (fanplot_uh60a_bowen-davies-PhD.txt). Digitizing error:
  the digitized points are quantized at 0.037 Hz (one pixel; Fanplot_Bowen_Davies_Diss.csv),
  1.2% of 2F. The deck is 4.0% (2F) and 2.7% (3F) below the digitized values, beyond that
  (docs/reference-rotorcraft.md: the Dymore stiffness that the deck uses, the root cuff);
  tolerance 5% = the pixel plus that measured offset. The Davis values as transcribed (x 1.45)
  are 16-17% above: outside it, which is the EI decision.
* UH-60A fan plot at 0, 0.2, 0.5, 0.8 and 1 of the speed: the model's k-th lowest mode against
  the k-th lowest digitized curve (they never cross), within one pixel (0.037 Hz) plus 4%, the
  largest documented difference of the elastic modes (the non-rotating flap modes' 3-4%, the
  torsion's 2.6-3.5% with the assumed rigid pitch link); Lag 1 and Flap 1 with the digitized
  hinge stiffness added, sqrt(model^2 + digitized(0)^2) (a hinge spring adds a constant to
  omega^2 of a rigid blade), from 0.2 on. The deck that took cg.dat from the swept line put the
  torsion rank 9% low at rest: outside.
* UH-60A offsets, recomputed from the raw tables: ea y = ea.dat + 131.8 mm (the leading edge a
  quarter of the 527.2 mm chord ahead of the quarter chord) from 1588 mm out, cg y = cg.dat -
  sweep (cg.dat from the straight axis), sweep the quarter line; to the deck's 9 digits. And the
  datum evidence: the Dymore table's centre of mass is cg.dat at its stations (within 0.1 mm,
  the tables' last digit, at all but its last two), its shear centre and centroid are 0, and
  131.8 mm is a quarter of its airfoil chord (within 0.05 mm, ea.dat's last digit).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from bladecli.cases.runner import run_modes
from bladecli.cli import app
from bladecli.deck.schema import Deck

ROOT = Path(__file__).resolve().parents[2]
STUDIES = ROOT / "docs" / "studies"


def _module(path: Path, name: str) -> Any:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def rc() -> Any:
    return _module(ROOT / "decks" / "reference" / "rotorcraft.py", "rotorcraft")


@pytest.fixture(scope="module")
def checks() -> Any:
    sys.path.insert(0, str(STUDIES))
    return _module(STUDIES / "puma_checks.py", "puma_checks")


LUMPING = 0.067 * (1 / 40) ** 2 * 4
"""|dI / I| bound of the lumped inertia on the automatic mesh (module docstring)."""


@pytest.mark.parametrize("swept", [False, True], ids=["rectangular", "swept"])
def test_puma_rigid_hinge_frequencies_match_the_closed_form(rc: Any, checks: Any,
                                                            swept: bool) -> None:
    data = rc.puma(swept)[0]
    nu_b, nu_z = checks.closed_form(data)
    modes = {m.label: m for m in run_modes(Deck.model_validate(checks.rigid(data)),
                                           count=4).modes}
    flap, lag = modes["1F"].frequency_per_rev, modes["1L"].frequency_per_rev
    assert flap == pytest.approx(nu_b, rel=LUMPING / 2 * (nu_b**2 - 1) / nu_b**2)
    assert lag == pytest.approx(nu_z, rel=LUMPING / 2)
    assert 1.02 < nu_b < 1.04 and 0.22 < nu_z < 0.25  # the issue's ~1.03/rev and ~0.24/rev


@pytest.mark.slow
def test_uh60a_non_rotating_flap_modes_match_the_digitized_fan_plot(rc: Any) -> None:
    fan = rc.fanplot_table()
    shipped = {m.label: m.frequency_hz
               for m in run_modes(Deck.model_validate(rc.uh60a()[0]), rpm=0.0, count=6).modes}
    davis = {m.label: m.frequency_hz
             for m in run_modes(Deck.model_validate(rc.uh60a(ei_scale=1.0)[0]), rpm=0.0,
                                count=6).modes}
    for curve, label in (("f2", "2F"), ("f3", "3F")):
        digitized = float(fan[curve][0])
        assert shipped[label] == pytest.approx(digitized, rel=0.05), label
        assert davis[label] > 1.10 * digitized, label  # the Davis EI as transcribed: too stiff


def test_uh60a_bending_tables_differ_by_one_constant(rc: Any) -> None:
    ratio = rc.ei_ratio(rc.uh60a_data())
    # every station but one lag station (a station offset between the tables) within 1e-3
    assert np.mean(np.abs(ratio - 1.4503) < 1e-3) > 0.95


@pytest.mark.slow  # 20-120 s each on a shared machine (complex modes on 200-700 elements)
@pytest.mark.parametrize("name", ["uh60a.yaml", "puma.yaml", "puma-swept.yaml"])
def test_rotorcraft_deck_runs_modes_without_a_warning(name: str, tmp_path: Path) -> None:
    res = CliRunner().invoke(app, ["modes", str(ROOT / "decks" / "reference" / name), "--out",
                                   str(tmp_path), "--no-plot"])
    assert res.exit_code == 0, res.output
    assert "warning" not in res.output.lower(), res.output


PIXEL = 0.037
"""Hz: the quantization of the digitized fan plot (Fanplot_Bowen_Davies_Diss.csv)."""

DOCUMENTED = 0.04
"""The largest documented difference of the elastic modes (module docstring)."""


@pytest.fixture(scope="module")
def fan(rc: Any) -> Any:
    sys.path.insert(0, str(STUDIES))
    study = _module(STUDIES / "uh60a_fanplot.py", "uh60a_fanplot")
    return study.fan_table(rc, (0.0, 0.2, 0.5, 0.8, 1.0))


@pytest.mark.parametrize("curve", ["l1", "f1", "f2", "f3", "t1"])
def test_uh60a_fan_plot_matches_the_digitized_one(fan: Any, curve: str) -> None:
    x, model, _, digitized = fan
    hz, ref = model[curve], digitized[curve]
    if curve in ("l1", "f1"):  # the digitized hub's hinge stiffness, added in quadrature
        hz, ref, x = np.sqrt(hz**2 + ref[0] ** 2)[1:], ref[1:], x[1:]
    for ratio, value, expected in zip(x, hz, ref, strict=True):
        assert abs(value - expected) <= PIXEL + DOCUMENTED * expected, (curve, ratio)


def _dat(name: str) -> np.ndarray:
    return np.loadtxt(ROOT / "tests" / "data" / "uh60a" / f"{name}.dat", comments="#")


def test_uh60a_offsets_recomputed_from_the_raw_tables() -> None:
    import yaml

    deck = yaml.safe_load((ROOT / "decks" / "reference" / "uh60a.yaml").read_text())
    r0, tip = deck["rotor"]["root_radius"], deck["rotor"]["radius"]
    rows = {round((r0 + row["span"] * (tip - r0)) * 1000, 1): row for row in deck["sections"]}
    ea, cg, quarter = _dat("ea"), _dat("cg"), _dat("quarter_line")
    for r_mm in (2543.0, 6421.0, 7521.0, 7784.0, 7979.0):  # stations of ea.dat and cg.dat
        row = rows[r_mm]
        sweep = 0.0 if r_mm <= 7605.54 else np.interp(r_mm, quarter[:, 0], quarter[:, 1])
        k = np.flatnonzero(cg[:, 0] == r_mm)[0]
        assert row["sweep"] == pytest.approx(sweep / 1000, abs=1e-9)
        assert row["ea"][0] == pytest.approx((ea[k, 1] + 131.8) / 1000, abs=1e-9)
        assert row["cg"][0] == pytest.approx((cg[k, 1] - sweep) / 1000, abs=1e-9)
    assert rows[6421.0]["ea"][0] == pytest.approx(-0.0099, abs=1e-9)  # the trim-tab chord
    assert rows[7979.0]["cg"][0] == pytest.approx((-80.81 + 127.72) / 1000, abs=1e-5)


def test_uh60a_datums_from_the_dymore_table() -> None:
    import re

    text = (ROOT / "tests" / "data" / "uh60a" / "dymore_uh60a_rotor_blade.dat").read_text()
    s = np.array([float(v) for v in re.findall(
        r"@CURVILINEAR_COORDINATE\s*\{\s*([-+0-9.e]+)\s*\}\s*\{", text)])
    com = np.array([float(v.split(",")[0]) for v in re.findall(
        r"@CENTRE_OF_MASS_LOCATION\s*\{([^}]*)\}", text)])
    centres = re.findall(r"@(?:SHEAR_CENTRE|CENTROID)_LOCATION\s*\{([^}]*)\}", text)
    chord = [float(v) for v in re.findall(r"@CHORD_LENGTH \{\s*([-+0-9.e]+)", text)]
    cg = _dat("cg")
    r = s + _dat("mass")[-1, 0] / 1000 - s[-1]  # the Dymore beam ends at the tables' tip
    assert len(s) == len(com) == 46 and len(centres) == 92
    assert all(float(v) == 0.0 for c in centres for v in c.split(","))
    assert np.max(np.abs(np.interp(r[:-2] * 1000, cg[:, 0], cg[:, 1]) - com[:-2] * 1000)) < 0.1
    assert max(chord, key=chord.count) * 1000 / 4 == pytest.approx(131.8, abs=0.05)
