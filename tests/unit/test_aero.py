"""Quasi-steady strip aerodynamics (`bladecli.model.aero`, issue 25): the analytic Jacobian of
the strip loads against central differences, the deck's aero block and its errors, and the
CLI's --aero/--no-aero.

Glossary:
    z        (n, 12) node states (u, phi, du, dphi), hub frame (m, rad, m/s, rad/s)
    f(z)     (n, 6) strip loads on the nodes (N, N m), `strip_loads`
    J        (n, 6, 12) df/dz at z = 0, `strip_jacobian`
    h        finite-difference step

Tolerance of the twin: a central difference of step h errs by h^2/6 |f'''| (truncation) plus
eps |f| / h (round-off); with f smooth on the scale of the air speed (|f'''| ~ |f| / V^3 per
velocity unit, |f| per rad^3) and h = 1e-5 both are below 1e-9 of |J|; 1e-7 leaves a margin.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from bladecli.cli import app
from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.errors import DeckError
from bladecli.model.aero import strip_jacobian, strip_loads, strips_of
from bladecli.model.assembly import build_mesh
from bladecli.model.spec import AeroSpec, AeroTable, uniform_spec

ROOT = Path(__file__).resolve().parents[2]
HOVER = ROOT / "decks" / "hover-articulated.yaml"
runner = CliRunner()


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    a = axis / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def _twisted(inflow: float | None = 0.05):
    """A twisted, tapered blade in hover with every coefficient non-zero (inflow ratio given,
    or None: momentum)."""
    spec = uniform_spec(length=6.0, m=10.0, EIy=1e5, EIz=1e6, root_radius=0.5, elements=4)
    table = AeroTable(span=np.array([0.0, 1.0]), chord=np.array([0.6, 0.3]),
                      ac=np.array([0.05, -0.02]), lift_slope=np.array([6.0, 5.5]),
                      alpha0_deg=np.array([-2.0, 1.0]), cd0=np.array([0.01, 0.02]),
                      cd1=np.array([0.02, -0.01]), cd2=np.array([0.5, 0.8]),
                      cm0=np.array([-0.02, 0.01]), twist_deg=np.array([12.0, -3.0]))
    aero = AeroSpec(density=1.2, kind="hover", pitch_deg=5.0, inflow_ratio=inflow,
                    wind_speed=0.0, induction="none", table=table, blades=3)
    return dataclasses.replace(spec, aero=aero)


def _strips(frames: bool):
    """Strips of the twisted blade (`_twisted`); with ``frames`` at tilted positions and node
    frames (as about a steady state)."""
    spec = _twisted()
    mesh = build_mesh(spec)
    if not frames:
        return strips_of(spec, mesh)
    rng = np.random.default_rng(7)
    n = mesh.n_nodes
    pos = np.stack([mesh.radius, 0.1 * rng.standard_normal(n), 0.2 * mesh.x / 6.0], axis=1)
    R = np.array([_rotation(rng.standard_normal(3), 0.15) for _ in range(n)])
    return strips_of(spec, mesh, pos, R)


@pytest.mark.parametrize("frames", [False, True])
@pytest.mark.parametrize("air", [(0.0, 0.0, -4.0), (0.0, 0.0, 6.0), (1.5, -2.0, 3.0)])
def test_jacobian_matches_central_differences(frames: bool, air: tuple[float, float, float]):
    strips = _strips(frames)
    n = strips.dr.size
    omega = 30.0
    v = np.tile(np.array(air), (n, 1))
    J = strip_jacobian(strips, 1.2, omega, v)
    h = 1e-5
    fd = np.zeros_like(J)
    for k in range(12):
        z = np.zeros((n, 12))
        z[:, k] = h
        fd[:, :, k] = (strip_loads(strips, 1.2, omega, v, z)
                       - strip_loads(strips, 1.2, omega, v, -z)) / (2 * h)
    scale = np.abs(J).max()
    assert scale > 0
    assert np.abs(J - fd).max() <= 1e-7 * scale


def test_no_air_speed_gives_no_matrices():
    """At rest in still air the loads are quadratic in the velocity: J = 0 (no NaN)."""
    strips = _strips(False)
    J = strip_jacobian(strips, 1.2, 0.0, np.zeros((strips.dr.size, 3)))
    assert np.all(J == 0.0)


def test_lift_points_up_and_drag_back_in_hover():
    """Signs: positive pitch in hover makes thrust (+z) and a drag against the rotation (-y)."""
    strips = _strips(False)
    v = np.zeros((strips.dr.size, 3))
    f = strip_loads(strips, 1.2, 30.0, v)
    assert f[:, 2].sum() > 0
    assert f[:, 1].sum() < 0


# --- the deck ---------------------------------------------------------------------------------

def _deck_text(physics: str = "quasi-steady", aero: str | None = None, blades: str = "4") -> str:
    text = HOVER.read_text(encoding="utf-8")
    text = text.replace("aerodynamics: quasi-steady", f"aerodynamics: {physics}")
    text = text.replace("blades: 4 ", f"blades: {blades} ")
    if aero is not None:
        start = text.index("aero:\n")
        end = text.index("mesh: auto")
        text = text[:start] + aero + text[end:]
    return text


def _load(tmp_path: Path, text: str):
    p = tmp_path / "d.yaml"
    p.write_text(text, encoding="utf-8")
    return load_deck(p)


AERO_OK = """aero:
  density: 1.2
  operation: {kind: hover, collective: 6.0}
  sections:
    - {span: 0.0, chord: 0.5, lift_slope: 5.7, cd0: 0.01}
    - {span: 1.0, chord: 0.3, lift_slope: 5.7, cd0: 0.01, twist: -8.0}
"""


def test_deck_aero_block_converts(tmp_path: Path):
    spec = to_spec(_load(tmp_path, _deck_text(aero=AERO_OK)))
    assert spec.aero is not None and spec.aero.kind == "hover"
    assert spec.aero.inflow_ratio is None and spec.aero.pitch_deg == 6.0
    assert np.isnan(spec.aero.table.twist_deg[0]) and spec.aero.table.twist_deg[1] == -8.0
    assert to_spec(_load(tmp_path, _deck_text(physics="none", aero=""))).aero is None


@pytest.mark.parametrize(("physics", "aero", "blades", "field", "words"), [
    ("none", None, "4", "aero", "physics.aerodynamics is none"),
    ("quasi-steady", "", "4", "physics.aerodynamics", "has no aero block"),
    ("quasi-steady", AERO_OK.replace("span: 1.0", "span: 0.0"), "4", "aero.sections[1].span",
     "must increase"),
    ("quasi-steady", AERO_OK.replace("chord: 0.5", "chord: 0.0"), "4",
     "aero.sections[0].chord", "must be > 0"),
    ("quasi-steady", AERO_OK, "null", "aero.operation.inflow", "needs the rotor's number"),
    ("quasi-steady", AERO_OK.replace("collective: 6.0", "collective: 6.0, wind_speed: 3"),
     "4", "aero.operation.wind_speed", "field of a wind operation"),
    ("quasi-steady", AERO_OK.replace("collective: 6.0", "inflow: 0.05"), "4",
     "aero.operation.collective", "required but missing"),
    ("quasi-steady", AERO_OK.replace("kind: hover, collective: 6.0", "kind: wind, pitch: 2"),
     "4", "aero.operation.wind_speed", "required but missing"),
])
def test_deck_aero_errors(tmp_path: Path, physics: str, aero: str | None, blades: str,
                          field: str, words: str):
    with pytest.raises(DeckError) as err:
        _load(tmp_path, _deck_text(physics, aero, blades))
    text = str(err.value)
    assert "d.yaml" in text and field in text and words in text, text
    assert "\n" not in text.strip() or "problems" in text


# --- the CLI ---------------------------------------------------------------------------------

def _modes(deck: Path, out: Path, *extra: str):
    return runner.invoke(app, ["modes", str(deck), "--json", "--no-plot", "--no-estimate",
                               "--count", "4", "--out", str(out), *extra])


def test_cli_aero_json_and_no_aero_is_the_blade_in_vacuum(tmp_path: Path):
    res = _modes(HOVER, tmp_path / "a")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    aero = doc["aero"]
    assert aero["kind"] == "hover" and aero["inflow"] == "momentum"
    assert aero["inflow_ratio"] == pytest.approx(np.sqrt(aero["ct"] / 2), rel=1e-12)
    assert 7.5 < aero["lock_number"] < 8.5
    assert all(m["damping_ratio"] > 0 for m in doc["modes"])
    # --no-aero: exactly the deck without its aero block
    off = _modes(HOVER, tmp_path / "b", "--no-aero")
    plain = tmp_path / "plain.yaml"
    plain.write_text(_deck_text(physics="none", aero=""), encoding="utf-8")
    ref = _modes(plain, tmp_path / "c")
    assert off.exit_code == 0 and ref.exit_code == 0
    a, b = json.loads(off.stdout), json.loads(ref.stdout)
    assert "aero" not in a
    assert a["modes"] == b["modes"]


def test_cli_aero_without_aero_block_is_a_usage_error(tmp_path: Path):
    res = _modes(ROOT / "decks" / "paper-table1.yaml", tmp_path / "o", "--aero")
    assert res.exit_code == 2
    assert "has no aero block" in res.output and "Traceback" not in res.output


def test_cli_wind_bem_and_none_run(tmp_path: Path):
    """A wind deck runs with BEM induction (the default) and without; the JSON names the
    inflow model; BEM without rotor.blades is a deck error naming the field (exit 2)."""
    wind = _deck_text(aero=AERO_OK.replace("kind: hover, collective: 6.0",
                                           "kind: wind, wind_speed: 10.0, induction: bem"))
    p = tmp_path / "w.yaml"
    p.write_text(wind.replace("root: articulated", "root: hingeless")
                 .replace("root_dampers:\n  rz: 4.0e3", "#"), encoding="utf-8")
    res = _modes(p, tmp_path / "o")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["aero"]["inflow"] == "bem" and doc["aero"]["iterations"] > 0
    none = p.read_text(encoding="utf-8").replace("induction: bem", "induction: none")
    p.write_text(none, encoding="utf-8")
    res = _modes(p, tmp_path / "o3")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["aero"]["kind"] == "wind" and doc["aero"]["lock_number"] is None
    assert doc["aero"]["inflow"] == "none" and doc["aero"]["iterations"] == 0
    bladeless = p.read_text(encoding="utf-8").replace("induction: none", "induction: bem")
    assert "blades:" in bladeless
    p.write_text("\n".join(line for line in bladeless.splitlines()
                           if not line.strip().startswith("blades:")) + "\n", encoding="utf-8")
    res = _modes(p, tmp_path / "o4")
    assert res.exit_code == 2, res.output
    assert "aero.operation.induction" in res.output and "rotor.blades" in res.output
    assert not (tmp_path / "o4" / "modes.json").exists()


def test_sensitivity_of_aeroelastic_modes(tmp_path: Path):
    """`blade sensitivity` of the hover deck: the aeroelastic d zeta/dp and d f/dp of the aero
    section data, about the loaded steady state (the deck's default) and about the straight
    blade (physics.steady_state: linear); their values are checked against finite differences
    in tests/verification/test_aero_sensitivity.py. --no-aero refuses them (exit 2)."""
    linear = tmp_path / "hover-linear.yaml"
    text = HOVER.read_text(encoding="utf-8")
    assert "  aerodynamics: quasi-steady\n" in text
    linear.write_text(text.replace("  aerodynamics: quasi-steady\n",
                                   "  aerodynamics: quasi-steady\n  steady_state: linear\n"),
                      encoding="utf-8")
    docs = {}
    for deck in (HOVER, linear):
        args = ["sensitivity", str(deck), "--params", "chord,lift_slope@0.5:1,ac,m", "--modes",
                "1F", "--count", "4", "--elements", "12", "--json"]
        res = runner.invoke(app, [*args, "--out", str(tmp_path / deck.stem)])
        assert res.exit_code == 0, res.output
        doc = json.loads(res.stdout)
        rows = {e["parameter_label"]: e for e in doc["entries"]}
        assert set(rows) == {"chord", "lift_slope@0.5:1", "ac", "m"}
        assert rows["chord"]["d_damping_ratio_dp"] > 0.0  # more chord, more lift damping
        assert rows["chord"]["unit"] == "m" and rows["lift_slope@0.5:1"]["unit"] == "1/rad"
        docs[deck.stem] = rows
        res = runner.invoke(app, [*args, "--no-aero", "--out", str(tmp_path / "v")])
        assert res.exit_code == 2
        assert "aerodynamic section data" in res.output and "Traceback" not in res.output
    # the coning under thrust changes the flap mode's damping derivative, but not its sign
    loaded, straight = docs[HOVER.stem]["chord"], docs[linear.stem]["chord"]
    assert loaded["d_damping_ratio_dp"] != straight["d_damping_ratio_dp"]


def test_min_damping_gate_reads_the_aeroelastic_damping(tmp_path: Path):
    """The rigid flap mode of the hover deck is damped by about 43% (docs/aeroelastic.md): a
    gate at 40% passes, one at 50% fails (exit 1)."""
    cases = ("analysis:\n  - {name: m, kind: modes, options: {count: 4, estimate: false}}\n"
             "checks:\n  - {mode: 1F, case: m, min_damping: LIMIT}\n")
    for limit, code in (("0.4", 0), ("0.5", 1)):
        deck = tmp_path / f"gate{limit}.yaml"
        deck.write_text(HOVER.read_text(encoding="utf-8") + cases.replace("LIMIT", limit),
                        encoding="utf-8")
        res = runner.invoke(app, ["run", str(deck), "--out", str(tmp_path / limit)])
        assert res.exit_code == code, res.output
        (check,) = json.loads((tmp_path / limit / "summary.json").read_text())["checks"]
        assert 0.42 < check["value"] < 0.44, check


@pytest.mark.parametrize("inflow", [0.05, None])
def test_steady_aero_loads_tangent_matches_central_differences(inflow: float | None):
    """`AeroLoads.tangent` (A9) against central differences of `AeroLoads.loads` in the node
    positions and rotation vectors (frames R(theta) R0), at a tilted, turned state. With a
    given inflow the tangent is exact (1e-7 of |J|, the twin's tolerance above); with
    momentum inflow the loads re-solve lambda at every state while the tangent holds it (it
    leaves out the non-local rank-one term dF/dlambda dlambda/dz): it is then the exact
    tangent of the loads with the state's own lambda given."""
    from bladecli.model.aero import AeroLoads
    from bladecli.model.geometry import rotation_and_tangent

    spec = _twisted(inflow)
    aero = spec.aero
    mesh = build_mesh(spec)
    loads = AeroLoads.of(spec, mesh)
    rng = np.random.default_rng(11)
    n = mesh.n_nodes
    x = np.stack([mesh.radius, 0.1 * rng.standard_normal(n), 0.3 * mesh.x / 6.0], axis=1)
    R0 = np.array([_rotation(rng.standard_normal(3), 0.1) for _ in range(n)])
    theta = 0.1 * rng.standard_normal((n, 3))
    omega2 = 30.0**2

    def at(xs: np.ndarray, th: np.ndarray) -> np.ndarray:
        R, _ = rotation_and_tangent(th)
        return loads.loads(xs[None], (R @ R0)[None], omega2)[0]

    R, T = rotation_and_tangent(theta)
    K = loads.tangent(x, R @ R0, T, omega2)
    h = 1e-6
    fd = np.zeros_like(K)
    for k in range(6):
        d = np.zeros((n, 3))
        d[:, k % 3] = h
        if k < 3:
            fd[:, :, k] = (at(x + d, theta) - at(x - d, theta)) / (2 * h)
        else:
            fd[:, :, k] = (at(x, theta + d) - at(x, theta - d)) / (2 * h)
    scale = np.abs(K).max()
    assert scale > 0
    if inflow is not None:
        assert np.abs(K - fd).max() <= 1e-7 * scale
        return
    # momentum: the loads re-solve lambda at every state and the tangent holds it (A9): it
    # is the exact tangent of the loads with the state's own lambda given as a number
    _, _, lam, _, _ = loads.air(x, R @ R0, omega2)
    assert lam is not None and lam > 0.0
    held = AeroLoads.of(dataclasses.replace(
        spec, aero=dataclasses.replace(aero, inflow_ratio=lam)), mesh)
    assert np.abs(held.tangent(x, R @ R0, T, omega2) - K).max() <= 1e-12 * scale
    assert np.allclose(held.loads(x[None], (R @ R0)[None], omega2),
                       loads.loads(x[None], (R @ R0)[None], omega2), rtol=1e-12, atol=0.0)


def test_cross_is_numpy_cross_to_the_bit():
    """`model.aero.cross` (the BEM's speed-up, benchmarks/aero_fanplot_bench.py) gives the
    numbers of np.cross exactly, broadcast as the strips use it."""
    from bladecli.model.aero import cross

    rng = np.random.default_rng(3)
    a, b = rng.standard_normal((50, 3)) * 1e3, rng.standard_normal((50, 3))
    ez = np.array([0.0, 0.0, 1.0])
    assert np.array_equal(cross(a, b), np.cross(a, b))
    assert np.array_equal(cross(ez, a), np.cross(ez, a))
    assert np.array_equal(cross(a, ez), np.cross(a, ez))


@pytest.mark.parametrize("frames", [False, True])
@pytest.mark.parametrize("omega", [0.0, 27.0])
def test_strip_loads_at_rest_is_the_zero_motion(frames: bool, omega: float):
    """The loads of the strips at rest in their state (z None, the short path the BEM
    bisection takes) equal those with the zero motion added, value for value."""
    strips = _strips(frames)
    v = np.tile([0.5, -1.0, 3.0], (strips.dr.size, 1))
    at_rest = strip_loads(strips, 1.2, omega, v)
    zero = strip_loads(strips, 1.2, omega, v, np.zeros((strips.dr.size, 12)))
    assert np.array_equal(at_rest, zero)


def _coned_air_loads():
    """`AeroLoads` of the twisted blade with momentum inflow (iterated at every state), a
    coned state of its nodes (x, R) and the blade's spec and mesh."""
    from bladecli.model.aero import AeroLoads

    spec = _twisted(None)
    mesh = build_mesh(spec)
    n = mesh.n_nodes
    x = np.stack([mesh.radius, np.zeros(n), 0.3 * mesh.x / 6.0], axis=1)
    R = np.tile(np.eye(3), (n, 1, 1))
    return AeroLoads.of(spec, mesh), x, R, spec, mesh


def test_steady_air_of_a_state_is_remembered_not_stale():
    """`AeroLoads.air` solves the inflow once per state (the loads and the tangent of a Newton
    step ask for the same state) and again for any other state, even one written into the
    same array."""
    from bladecli.model.aero import AeroLoads

    loads, x, R, spec, mesh = _coned_air_loads()
    first = loads.air(x, R, 900.0)
    assert loads.air(x, R, 900.0) is first
    x[:, 0] *= 1.1  # another state in the same array
    again = loads.air(x, R, 900.0)
    fresh = AeroLoads.of(spec, mesh).air(x, R, 900.0)
    assert again is not first and again[2] == fresh[2] and np.array_equal(again[1], fresh[1])
    assert again[2] != first[2]


def test_a_copy_with_other_strips_does_not_share_the_remembered_air():
    """A copy of `AeroLoads` with other section data (`dataclasses.replace`, as the
    sensitivities perturb the chord at a fixed state) solves its own inflow: with the cache
    shared it returned the original blade's, and the aeroelastic sensitivities about the
    steady state came out 15x too small (d omega/d chord of the hover deck's 1L -0.050
    against -0.769)."""
    import dataclasses

    loads, x, R, _, _ = _coned_air_loads()
    first = loads.air(x, R, 900.0)
    wider = dataclasses.replace(
        loads, template=dataclasses.replace(loads.template, chord=1.2 * loads.template.chord))
    other = wider.air(x, R, 900.0)
    assert other is not first and other[2] != first[2]
    assert loads.air(x, R, 900.0) is first
