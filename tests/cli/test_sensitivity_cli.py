"""CLI tests of ``blade sensitivity`` with typer's CliRunner: outputs, JSON contract, bad input
(exit 2, one paragraph, no traceback, no files) and the repeated-eigenvalue error (exit 1)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

import bladecli
from bladecli.cli import app
from bladecli.results import SensitivityResult

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "decks" / "paper-table1.yaml"
DECKS = sorted((ROOT / "decks").glob("*.y*ml")) + sorted((ROOT / "decks").glob("*.toml"))

runner = CliRunner()


def _run(*args: str):
    return runner.invoke(app, ["sensitivity", *args])


def test_paper_deck_writes_csv_json_png(tmp_path: Path) -> None:
    res = _run(str(PAPER), "--params", "m,EIy,Jx,GJ,D45", "--modes", "2F,3F,1T", "--out",
               str(tmp_path))
    assert res.exit_code == 0, res.output
    assert {p.name for p in tmp_path.iterdir()} == {"sensitivity.csv", "sensitivity.json",
                                                    "sensitivity.png", "manifest.json"}
    assert (tmp_path / "sensitivity.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = (tmp_path / "sensitivity.csv").read_text().splitlines()
    assert lines[0] == ("mode,label,parameter,span_start,span_end,d_omega_dp,d_freq_hz_dp,"
                        "normalized")
    assert len(lines) == 1 + 3 * 5
    assert lines[1].startswith("3,2F,m,0,1,")
    assert "1T" in res.output and "wrote" in res.output


def test_json_contract_on_stdout(tmp_path: Path) -> None:
    res = _run(str(PAPER), "--modes", "2F,3F,1T", "--json", "--no-plot", "--out",
               str(tmp_path))
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)  # stdout holds the JSON document and nothing else
    assert doc["rpm"] == pytest.approx(387.0)
    assert not (tmp_path / "sensitivity.png").exists()
    entries = doc["entries"]
    assert len(entries) == 15
    for e in entries:
        for key in ("label", "parameter", "span", "d_omega_dp", "d_freq_hz_dp", "normalized"):
            assert key in e
    by = {(e["label"], e["parameter"]): e for e in entries}
    assert by[("2F", "EIy")]["span"] == [0.0, 1.0]
    # regression snapshot (not a reference): paper Table 1 blade, its automatic mesh (40
    # elements), 387 RPM (at 20 elements: 0.019759, -0.070281)
    assert by[("2F", "EIy")]["normalized"] == pytest.approx(0.019743, abs=2e-6)
    assert by[("3F", "m")]["normalized"] == pytest.approx(-0.070185, abs=2e-6)
    assert by[("1T", "Jx")]["normalized"] == pytest.approx(-0.5, abs=1e-9)
    assert by[("1T", "GJ")]["normalized"] == pytest.approx(0.47782, abs=2e-5)
    assert abs(by[("2F", "D45")]["d_omega_dp"]) < 1e-20  # zero by symmetry at D45 = 0
    assert json.loads((tmp_path / "sensitivity.json").read_text()) == doc


def test_span_ranges_and_indices(tmp_path: Path) -> None:
    res = _run(str(PAPER), "--params", "EIy@0.2:0.6,m@0.5:1", "--modes", "3,5", "--json",
               "--no-plot", "--out", str(tmp_path), "--elements", "12", "--rpm", "300")
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["rpm"] == pytest.approx(300.0) and doc["elements"] == 12
    assert [m["index"] for m in doc["modes"]] == [3, 5]
    assert doc["entries"][0]["span"] == [0.2, 0.6]
    assert doc["entries"][1]["parameter"] == "m"
    assert doc["entries"][1]["parameter_label"] == "m@0.5:1"


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.name)
def test_every_shipped_deck_runs_with_defaults(deck: Path, tmp_path: Path) -> None:
    res = _run(str(deck), "--out", str(tmp_path), "--no-plot", "--count", "6")
    assert res.exit_code == 0, res.output
    assert (tmp_path / "sensitivity.csv").exists()


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--params", "m,Foo"], "unknown parameter 'Foo'"),
        (["--params", "EIy@0.7:0.2"], "0 <= a < b <= 1"),
        (["--params", "EIy@x"], "NAME@a:b"),
        (["--params", "D54"], "use D45"),
        (["--modes", "2F,9F"], "unknown mode '9F'"),
        (["--modes", "42"], "out of range"),
        (["--modes", "1F", "--rpm", "0"], "rigid mode"),
    ],
)
def test_bad_selection_exits_2_without_files(args: list[str], fragment: str,
                                             tmp_path: Path) -> None:
    out = tmp_path / "out"
    res = _run(str(PAPER), *args, "--out", str(out))
    assert res.exit_code == 2, res.output
    assert fragment in res.stderr
    assert "Traceback" not in res.output
    assert not out.exists()


def test_error_lists_what_is_allowed(tmp_path: Path) -> None:
    res = _run(str(PAPER), "--params", "Foo", "--out", str(tmp_path / "x"))
    for name in ("m", "Jx", "EIy", "GJ", "Dij"):
        assert name in res.stderr
    res = _run(str(PAPER), "--modes", "9F", "--out", str(tmp_path / "x"))
    assert "1 1L" in res.stderr and "3 2F" in res.stderr


def test_bad_deck_exits_2(tmp_path: Path) -> None:
    res = _run(str(tmp_path / "missing.yaml"), "--out", str(tmp_path / "out"))
    assert res.exit_code == 2
    assert not (tmp_path / "out").exists()


def test_repeated_eigenvalue_exits_1_naming_the_modes(tmp_path: Path) -> None:
    deck = tmp_path / "twin.yaml"
    deck.write_text(
        "name: equal stiffness\nrotor: {radius: 4.0, rpm: 0.0, root: hingeless}\n"
        "mesh: {elements: 10}\n"
        "sections:\n  - {span: 0.0, m: 5.0, Jx: 1.0e-6, EA: 1.0e10, GAy: 1.0e10, GAz: 1.0e10, "
        "GJ: 1.0e9, EIy: 2.0e5, EIz: 2.0e5}\n"
    )
    res = _run(str(deck), "--modes", "1F", "--out", str(tmp_path / "out"))
    assert res.exit_code == 1, res.output
    assert "repeated" in res.stderr and "1F" in res.stderr and "1L" in res.stderr
    assert not (tmp_path / "out").exists()


def test_python_api() -> None:
    deck = bladecli.load_deck(str(PAPER))
    s = bladecli.sensitivities(deck, "m,EIy,Jx,GJ,D45", "2F,3F,1T")
    assert isinstance(s, SensitivityResult)
    assert s.matrix("d_omega_dp").shape == (3, 5)
    assert s.entry("1T", "GJ").d_omega_dp > 0
    t = bladecli.sensitivities(deck, ["GJ"], [5], method="left")
    assert t.entry("1T", "GJ").d_omega_dp == pytest.approx(s.entry("1T", "GJ").d_omega_dp,
                                                           rel=1e-8)


def test_normalize_log_adds_elasticity(tmp_path: Path) -> None:
    """--normalize log: a CSV column, a JSON key per entry and a console column; on the
    uniform Table 1 blade the whole-blade elasticity equals the normalised value (p is its own
    mean: the additive and proportional changes coincide), to the round-off of the two
    derivative solves (1e-9 of the largest value)."""
    res = _run(str(PAPER), "--params", "m,EIy,D45", "--modes", "2F,3F", "--normalize", "log",
               "--out", str(tmp_path), "--no-plot")
    assert res.exit_code == 0, res.output
    assert "elasticity" in res.output
    header = (tmp_path / "sensitivity.csv").read_text().splitlines()[0]
    assert header.endswith(",normalized,elasticity")
    doc = json.loads((tmp_path / "sensitivity.json").read_text())
    assert doc["normalize"] == "log"
    for e in doc["entries"]:
        if e["parameter"] == "D45":
            assert e["elasticity"] == 0.0
        else:
            assert e["elasticity"] == pytest.approx(e["normalized"], abs=1e-9)
    plain = _run(str(PAPER), "--params", "EIy", "--modes", "2F", "--out", str(tmp_path / "p"),
                 "--no-plot", "--json")
    assert all("elasticity" not in e for e in json.loads(plain.stdout)["entries"])


def test_normalize_unknown_is_a_usage_error(tmp_path: Path) -> None:
    res = _run(str(PAPER), "--normalize", "ln", "--out", str(tmp_path / "o"), "--no-plot")
    assert res.exit_code == 2, res.output
    assert "unknown normalisation 'ln'" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "o").exists()
