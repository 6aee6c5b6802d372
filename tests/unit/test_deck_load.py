"""Loading decks: the shipped decks, YAML/TOML twins, number parsing, hashes."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from bladecli.deck import Deck, deck_sha256, load_deck, to_spec
from bladecli.deck.load import _DeckLoader
from bladecli.errors import DeckError
from bladecli.model.spec import BladeSpec
from tests.unit.deck_helpers import TOML_AS_YAML, VALID_TOML, VALID_YAML, edit, write

DECKS = Path(__file__).resolve().parents[2] / "decks"
SHIPPED = sorted(DECKS.glob("*.yaml")) + sorted(DECKS.glob("*.toml"))


def test_the_expected_decks_are_shipped() -> None:
    names = {path.name for path in SHIPPED}
    assert {
        "uniform-hingeless.yaml",
        "uniform-hingeless.toml",
        "uniform-articulated.yaml",
        "paper-table1.yaml",
    } <= names


@pytest.mark.parametrize("path", SHIPPED, ids=lambda path: path.name)
def test_shipped_deck_loads_and_converts(path: Path) -> None:
    deck = load_deck(path)
    spec = to_spec(deck)
    assert isinstance(spec, BladeSpec)
    assert spec.length > 0
    assert spec.sections.D.shape == (spec.sections.rows, 6, 6)


def test_paper_table1_numbers() -> None:
    deck = load_deck(DECKS / "paper-table1.yaml")
    spec = to_spec(deck)
    row = deck.sections[0]
    assert deck.name == "Gazelle-like articulated blade (paper Table 1)"
    assert (spec.radius, spec.rpm, spec.elements) == (5.25, 387.0, 40)  # mesh: auto
    assert spec.root_fixed == (True, True, True, True, False, False)
    assert (row.m, row.Jx, row.Jy, row.Jz) == (11.0, 0.08, 0.0, 0.08)
    assert np.diag(spec.sections.D[0]).tolist() == [1e10, 1e10, 1e10, 3e4, 1e4, 13e6]


def test_uniform_hingeless_numbers() -> None:
    spec = to_spec(load_deck(DECKS / "uniform-hingeless.yaml"))
    omega = spec.rpm * 2.0 * np.pi / 60.0
    assert omega == pytest.approx(6.0, rel=1e-6)
    assert spec.length == pytest.approx(31.623)
    assert spec.root_fixed == (True,) * 6
    assert np.diag(spec.sections.D[0]).tolist() == [1e13, 1e13, 1e13, 1e5, 1e8, 1e9]


def test_uniform_articulated_hinge_offset() -> None:
    spec = to_spec(load_deck(DECKS / "uniform-articulated.yaml"))
    assert spec.root_radius / spec.radius == pytest.approx(0.05)
    assert spec.root_fixed == (True, True, True, True, False, False)


def _assert_same_spec(a: BladeSpec, b: BladeSpec) -> None:
    for name in (
        "name",
        "radius",
        "root_radius",
        "rpm",
        "root_fixed",
        "root_springs",
        "pitch_deg",
        "elements",
        "masses",
    ):
        assert getattr(a, name) == getattr(b, name), name
    for name in ("span", "m", "Jx", "Jy", "Jz", "D", "twist_deg", "cg"):
        np.testing.assert_array_equal(getattr(a.sections, name), getattr(b.sections, name))


def test_yaml_and_toml_twins_are_equal() -> None:
    from_yaml = load_deck(DECKS / "uniform-hingeless.yaml")
    from_toml = load_deck(DECKS / "uniform-hingeless.toml")
    assert from_yaml == from_toml
    _assert_same_spec(to_spec(from_yaml), to_spec(from_toml))


def test_small_yaml_and_toml_decks_agree(tmp_path: Path) -> None:
    from_yaml = load_deck(write(tmp_path, "a.yaml", TOML_AS_YAML))
    from_toml = load_deck(write(tmp_path, "a.toml", VALID_TOML))
    assert from_yaml == from_toml


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("1.0e4", 1.0e4),
        ("13e6", 13e6),
        ("1e-3", 1e-3),
        ("-2E+5", -2e5),
        ("+3.5e2", 350.0),
        (".5e1", 5.0),
        ("1_000.0e1", 1.0e4),
        ("1.0e+4", 1.0e4),
        ("2.5", 2.5),
    ],
)
def test_exponent_numbers_load_as_floats(tmp_path: Path, text: str, value: float) -> None:
    path = write(tmp_path, "n.yaml", edit(VALID_YAML, "EIz: 13e5", f"EIz: 13e5\n    twist: {text}"))
    loaded = load_deck(path).sections[1].twist
    assert isinstance(loaded, float)
    assert loaded == value


def test_exponent_without_sign_in_stiffness(tmp_path: Path) -> None:
    deck = load_deck(write(tmp_path, "a.yaml", VALID_YAML))
    assert deck.sections[1].EIz == 13e5
    assert to_spec(deck).sections.D[1, 5, 5] == 1.3e6


def test_integers_and_words_are_unchanged() -> None:
    data = yaml.load("a: 20\nb: e5\nc: 1e\nd: '1.0e4'\ne: 1.0e4\n", Loader=_DeckLoader)
    assert data == {"a": 20, "b": "e5", "c": "1e", "d": "1.0e4", "e": 1.0e4}
    assert isinstance(data["a"], int)


def test_global_safe_loader_is_untouched() -> None:
    assert yaml.safe_load("x: 1.0e4") == {"x": "1.0e4"}


@settings(max_examples=200, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False))
def test_any_float_spelling_round_trips(value: float) -> None:
    for text in (repr(value), f"{value:e}", f"{value:E}".replace("E+", "E")):
        loaded = yaml.load(f"v: {text}", Loader=_DeckLoader)["v"]
        assert isinstance(loaded, float | int)
        assert float(loaded) == float(text)


def test_deck_is_frozen(tmp_path: Path) -> None:
    deck = load_deck(write(tmp_path, "a.yaml", VALID_YAML))
    assert isinstance(deck, Deck)
    with pytest.raises(ValueError, match="frozen"):
        deck.name = "other"  # type: ignore[misc]


def test_yml_extension_and_upper_case_suffix(tmp_path: Path) -> None:
    assert load_deck(write(tmp_path, "a.yml", VALID_YAML)).name == "test blade"
    assert load_deck(write(tmp_path, "b.YAML", VALID_YAML)).name == "test blade"


def test_defaults(tmp_path: Path) -> None:
    deck = load_deck(write(tmp_path, "a.toml", VALID_TOML))
    row = deck.sections[0]
    assert deck.schema_version == 1
    assert deck.mesh.elements is None and deck.mesh.auto  # mesh: auto
    assert deck.root_springs is None
    assert deck.masses == ()
    assert deck.rotor.pitch == 0.0
    assert (row.Jy, row.Jz, row.twist, row.cg, row.D45) == (0.0, 0.05, 0.0, (0.0, 0.0), 0.0)


def test_utf8_bom_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + VALID_YAML.encode())
    assert load_deck(path).name == "test blade"


def test_deck_sha256(tmp_path: Path) -> None:
    path = write(tmp_path, "a.yaml", VALID_YAML)
    assert deck_sha256(path) == hashlib.sha256(VALID_YAML.encode()).hexdigest()
    with pytest.raises(DeckError, match=r"missing\.yaml"):
        deck_sha256(tmp_path / "missing.yaml")
