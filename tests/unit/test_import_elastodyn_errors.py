"""ElastoDyn input the deck cannot express, or that is malformed: a clear error naming the file,
the line and the parameter; never a silently dropped value."""

from __future__ import annotations

from pathlib import Path

import pytest

from bladecli.errors import DeckError
from bladecli.interop.elastodyn_input import elastodyn_to_deck

DATA = Path(__file__).resolve().parents[1] / "data" / "elastodyn"
BLADE = (DATA / "synthetic_blade.dat").read_text()
NREL = DATA / "reference" / "nrel5mw_land"
MAIN = (NREL / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat").read_text()
NREL_BLADE = (NREL / "NRELOffshrBsline5MW_Blade.dat").read_text()


def _edit(text: str, old: str, new: str) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


def _line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if needle in line)


def _blade(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "case_blade.dat"
    path.write_text(text)
    return path


def _main(tmp_path: Path, text: str, blade: str = NREL_BLADE) -> Path:
    (tmp_path / "NRELOffshrBsline5MW_Blade.dat").write_text(blade)
    path = tmp_path / "case_main.dat"
    path.write_text(text)
    return path


BLADE_CASES = {
    "adjustment_zero": ("1.0   AdjFlSt", "0.0   AdjFlSt", "`AdjFlSt` = 0 must be > 0", "AdjFlSt"),
    "not_a_number": ("1.0   AdjBlMs", "one   AdjBlMs", "`AdjBlMs` must be a number", "AdjBlMs"),
    "twice": (
        "        1.0   AdjEdSt",
        "        1.0   AdjEdSt\n        1.0   AdjEdSt",
        "`AdjEdSt` is given twice",
        None,
    ),
    "count": ("3   NBlInpSt", "4   NBlInpSt", "NBlInpSt = 4 rows announced, only 3", "NBlInpSt"),
    "count_not_integer": ("3   NBlInpSt", "3.5   NBlInpSt", "must be an integer", "NBlInpSt"),
    "unknown_column": ("PitchAxis      StrcTwst", "AeroCent      StrcTwst", "AeroCent", "BlFract"),
    "short_row": (
        "  5.000E-01      2.500E-01      0.000E+00      1.000E+02      1.000E+08      1.000E+09",
        "  5.000E-01      2.500E-01      0.000E+00      1.000E+02      1.000E+08",
        "row 2 of NBlInpSt = 3 must be 6 numbers",
        "5.000E-01",
    ),
    "fraction": (
        "  5.000E-01      2.500E-01",
        "  1.500E+00      2.500E-01",
        "BlFract = 1.5 must be within [0, 1]",
        "1.500E+00",
    ),
    # slow fuzz finding: 1e300 x FlpStff was an overflow warning and an infinite stiffness
    "adjustment_overflow": (
        "1.0   AdjFlSt",
        "1e305   AdjFlSt",
        "FlpStff x its adjustment factor AdjFlSt = 1e+305 overflows the floating-point range",
        "0.000E+00      2.500E-01",
    ),
    "negative_mass": (
        "  5.000E-01      2.500E-01      0.000E+00      1.000E+02",
        "  5.000E-01      2.500E-01      0.000E+00     -1.000E+02",
        "BMassDen x its adjustment factor = -100 must be > 0",
        "-1.000E+02",
    ),
}


@pytest.mark.parametrize("case", sorted(BLADE_CASES))
def test_blade_file_refusals_name_file_line_and_parameter(case: str, tmp_path: Path) -> None:
    old, new, needle, label = BLADE_CASES[case]
    text = _edit(BLADE, old, new)
    with pytest.raises(DeckError) as info:
        elastodyn_to_deck(_blade(tmp_path, text), tip_radius=31.623, hub_radius=0.0)
    message = str(info.value)
    assert "case_blade.dat" in message and needle in message
    line = _line_of(text, label) if label else _line_of(text, "AdjEdSt") + 1
    assert f"line {line}" in message


def test_missing_parameter_names_it(tmp_path: Path) -> None:
    text = "\n".join(line for line in BLADE.splitlines() if "AdjBlMs" not in line)
    with pytest.raises(DeckError, match=r"case_blade.dat.*parameter `AdjBlMs` is missing"):
        elastodyn_to_deck(_blade(tmp_path, text), tip_radius=31.623, hub_radius=0.0)


def test_missing_column(tmp_path: Path) -> None:
    text = _edit(BLADE, "BMassDen        FlpStff", "FlpStff")
    with pytest.raises(DeckError, match=r"line 15: the column\(s\) BMassDen are missing"):
        elastodyn_to_deck(_blade(tmp_path, text), tip_radius=31.623, hub_radius=0.0)


def test_blade_file_alone_needs_the_radii(tmp_path: Path) -> None:
    with pytest.raises(DeckError, match="give --tip-radius and --hub-radius"):
        elastodyn_to_deck(_blade(tmp_path, BLADE), tip_radius=31.623)


def test_radii_must_be_ordered(tmp_path: Path) -> None:
    with pytest.raises(DeckError, match="need TipRad > HubRad >= 0, got 1 m and 2 m"):
        elastodyn_to_deck(_blade(tmp_path, BLADE), tip_radius=1.0, hub_radius=2.0)


MAIN_CASES = {
    "precone": ("     -2.5   PreCone(1)", "    -50.0   PreCone(1)", "PreCone(1) = -50 deg"),
    "tip_mass": ("      0   TipMass(1)", "     -5   TipMass(1)", "TipMass(1) = -5 kg"),
    "not_a_number": ("        63   TipRad", "     sixty   TipRad", "`TipRad` must be a number"),
}


@pytest.mark.parametrize("case", sorted(MAIN_CASES))
def test_main_file_refusals_name_file_line_and_parameter(case: str, tmp_path: Path) -> None:
    old, new, needle = MAIN_CASES[case]
    text = _edit(MAIN, old, new)
    with pytest.raises(DeckError) as info:
        elastodyn_to_deck(_main(tmp_path, text))
    message = str(info.value)
    assert "case_main.dat" in message and needle in message
    assert f"line {_line_of(text, new.split()[1])}" in message


def test_main_file_names_a_missing_blade_file(tmp_path: Path) -> None:
    old = '"NRELOffshrBsline5MW_Blade.dat"    BldFile(1)'
    text = _edit(MAIN, old, '"nowhere.dat"    BldFile(1)')
    message = r"Cannot read ElastoDyn blade file `.*nowhere.dat`: the file does not exist"
    with pytest.raises(DeckError, match=message):
        elastodyn_to_deck(_main(tmp_path, text))


def test_precone_option_only_for_a_blade_file(tmp_path: Path) -> None:
    with pytest.raises(DeckError, match="--precone is for a blade file imported alone"):
        elastodyn_to_deck(_main(tmp_path, MAIN), precone=2.0)


def test_neither_main_nor_blade_file(tmp_path: Path) -> None:
    path = tmp_path / "other.dat"
    path.write_text("---- some file ----\ntitle\n   1   Echo   - flag\n")
    with pytest.raises(DeckError, match=r"other.dat`: neither an ElastoDyn main file"):
        elastodyn_to_deck(path, tip_radius=10.0, hub_radius=1.0)


def test_latin1_file_is_read_and_noted(tmp_path: Path) -> None:
    text = BLADE.replace("(deg)", "(\u00b0)")
    path = tmp_path / "latin1_blade.dat"
    path.write_bytes(text.encode("latin-1"))  # 0xB0: not UTF-8
    converted = elastodyn_to_deck(path, tip_radius=31.623, hub_radius=0.0)
    assert converted.notes[0].startswith("latin1_blade.dat is not UTF-8 (byte ")
    assert "read as Windows-1252" in converted.notes[0]
    assert converted.warnings == converted.notes[:1]  # also a warning on stderr
