"""Issue 22: the error statement against an independent code, pyBModes, converged.

Reference: pyBModes 1.19.1 (a 15-DOF Euler-Bernoulli element, Hermite cubic) on the same BModes
files as the gallery decks (tests/data/pybmodes_converged.json, with how it was run): meshes
with a node on every section station, 4, 8 and 16 elements per station interval, at the
deck's speed and at rest. pyBModes 1.19.1 reads the precone but does not use it, so the
comparison is of the radial blade (precone 0 here too). Its own convergence there is second
order (its section properties are held at the element midpoints); the reference value is the
fourth-order Richardson value of the two finest meshes, known to u_ref, the difference to that
of the two coarser ones.

Checked, for the first six modes:

* bladecli converged (its automatic family refined 2, 4, 8 times, extrapolated) agrees with
  pyBModes converged within their two uncertainties plus 5e-6: the difference of the two
  models, whose beams differ by shear flexibility (GA = 1e8 EI / L^2 here: below 1e-7) and the
  rotary inertia of bending (Jy, Jz: measured below 3e-6 on these blades);
* bladecli on the shipped automatic mesh: |f / f_ref - 1| <= error_bound + u_ref + 5e-6, and
  the bound is not uselessly loose, error_bound <= 10 (|t| + u_ref) + 1e-5.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from bladecli.cases.accuracy import solve_with_estimate
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from tests.verification.gallery_truth import converged

ROOT = Path(__file__).resolve().parents[2]
DATA = json.loads((ROOT / "tests" / "data" / "pybmodes_converged.json").read_text())
DECKS = {"01_nrel5mw_land_blade": "nrel5mw-bmodes", "04_iea10_monopile_blade": "iea10",
         "06_iea22_monopile_blade": "iea22"}
MODEL_DIFFERENCE = 5e-6
"""Shear flexibility and bending rotary inertia, absent from pyBModes' beam (module doc)."""
ORDINAL = {"1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5, "6th": 6}
KIND = {"flap": "F", "edge": "L", "torsion": "T"}


def _reference(blade: str, case: str) -> dict[str, tuple[float, float]]:
    """pyBModes' converged frequency (Hz) and its relative uncertainty, by bladecli label."""
    runs = DATA["blades"][blade][case]
    f4, f8, f16 = (np.array(runs[k]["frequency_hz"]) for k in ("4", "8", "16"))
    fine = f16 + (f16 - f8) / 3.0
    coarse = f8 + (f8 - f4) / 3.0
    out = {}
    for j, name in enumerate(runs["16"]["labels"]):
        order, kind = name.split()
        out[f"{ORDINAL[order]}{KIND[kind]}"] = (fine[j], abs(fine[j] / coarse[j] - 1.0))
    return out


def _check(blade: str, case: str) -> None:
    deck = load_deck(ROOT / "decks" / "reference" / f"{DECKS[blade]}.yaml")
    spec = dataclasses.replace(to_spec(deck), precone_deg=0.0)
    rpm = None if case == "deck" else 0.0
    ref = _reference(blade, case)
    result, _ = solve_with_estimate(spec, rpm, 6)
    ours = converged(spec, result, rpm)
    acc = result.accuracy
    for j, mode in enumerate(result.modes):
        f_ref, u_ref = ref[mode.label]
        agree = abs(ours.hz[j] / f_ref - 1.0)
        assert agree <= u_ref + ours.uncertainty[j] + MODEL_DIFFERENCE, (mode.label, agree)
        t = abs(mode.frequency_hz / f_ref - 1.0)
        bound = acc.error_bound[j]
        assert t <= bound + u_ref + MODEL_DIFFERENCE, (mode.label, t, bound)
        assert bound <= 10 * (t + u_ref) + 1e-5, (mode.label, t, bound)


@pytest.mark.parametrize(("blade", "case"), [("04_iea10_monopile_blade", "rest")])
def test_against_pybmodes(blade: str, case: str) -> None:
    _check(blade, case)


@pytest.mark.slow
@pytest.mark.parametrize(("blade", "case"), [
    ("04_iea10_monopile_blade", "deck"), ("01_nrel5mw_land_blade", "deck"),
    ("01_nrel5mw_land_blade", "rest"), ("06_iea22_monopile_blade", "deck"),
    ("06_iea22_monopile_blade", "rest")])
def test_against_pybmodes_slow(blade: str, case: str) -> None:
    _check(blade, case)
