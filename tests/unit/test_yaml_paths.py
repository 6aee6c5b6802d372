"""The three ways a deck's YAML is read give the same data, lines and messages (issue 16).

bladecli/textio.py reads YAML (1) composed by libyaml with the bounds checked on the node graph
(the default for files of up to `C_COMPOSE_MAX_CHARS` characters), (2) from libyaml's events
with the Python composer checking the bounds as it reads (long files, libyaml older than 0.2.6,
and the fallback that names the line of a bound exceeded in (1)), or (3) with PyYAML's pure
Python scanner when PyYAML has no libyaml. bladecli/deck/load.py then builds plain documents
directly and leaves the others (merge keys, unusual tags) to PyYAML's constructor.

Every text of `CORPUS`, good and bad, is read the three ways; (1) and (2) must agree exactly
(data, the line of every key, the message), and so must (3) except for the wording and column
of a syntax error, where the two scanners differ: there both must refuse the file, naming it
and the same line.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from bladecli import textio
from bladecli.deck.load import _DeckLoader, _parse, load_deck
from bladecli.errors import DeckError
from bladecli.limits import MAX_NESTING
from tests.unit.deck_helpers import VALID_YAML, edit

ROOT = Path(__file__).resolve().parents[2]


def _bomb(levels: int, fan: int) -> str:
    text = "a: &a [" + ", ".join(['"x"'] * fan) + "]\n"
    for level in range(1, levels):
        text += (
            f"l{level}: &l{level} ["
            + ", ".join([f"*{'a' if level == 1 else f'l{level - 1}'}"] * fan)
            + "]\n"
        )
    return text


def _nested(depth: int) -> str:
    return "name: " + "[" * depth + "]" * depth + "\n"


def _block(depth: int) -> str:
    return "".join("  " * level + f"k{level}:\n" for level in range(depth)) + "  " * depth + "v\n"


_MERGED = edit(
    edit(VALID_YAML, "  - span: 0.0\n", "  - &row\n    span: 0.0\n"),
    "  - span: 1.0\n    m: 8.0\n",
    "  - <<: *row\n    span: 1.0\n    m: 8.0\n",
)

CORPUS: dict[str, str] = {
    "valid deck": VALID_YAML,
    "valid deck, CR LF": VALID_YAML.replace("\n", "\r\n"),
    "flow style": "{name: b, rotor: {radius: 5, rpm: 1e2}, sections: [{span: 0, m: 1}]}\n",
    "merge keys": _MERGED,
    "merge of a list": "a: &a {x: 1}\nb: &b {y: 2}\nc:\n  <<: [*a, *b]\n  z: 3\n",
    "duplicate key": VALID_YAML + "name: again\n",
    "duplicate key in a row": edit(VALID_YAML, "    Jx: 0.05\n", "    Jx: 0.05\n    Jx: 0.06\n"),
    "duplicate key beside a merge": edit(_MERGED, "    m: 8.0\n", "    m: 8.0\n    m: 9.0\n"),
    "1 and 1.0 are one key": "1: a\n1.0: b\n",
    "true and 1 are one key": "1: a\ntrue: b\n",
    "alias bomb": _bomb(9, 9),
    "aliases within the bounds": _bomb(3, 10),
    "alias of a scalar": "a: &x 5\nb: [*x, *x, *x]\n",
    "recursive alias": "a: &x [1, *x]\n",
    "recursive alias in a mapping": "a: &x {b: *x}\n",
    "undefined alias": "a: *nowhere\n",
    "duplicate anchor": "a: &x 1\nb: &x 2\nc: *x\n",
    f"nesting {MAX_NESTING - 1}": _nested(MAX_NESTING - 1),
    f"nesting {MAX_NESTING}": _nested(MAX_NESTING),
    "nesting 100": _nested(100),
    "nesting 100000 (libyaml's limit)": _nested(100_000),
    f"block nesting {MAX_NESTING}": _block(MAX_NESTING - 1),
    f"block nesting {MAX_NESTING + 1}": _block(MAX_NESTING),
    "alias beyond the nesting bound": "a: &x "
    + "[" * 40
    + "]" * 40
    + "\nb: "
    + "[" * 30
    + "*x"
    + "]" * 30
    + "\n",
    "two documents": "a: 1\n---\nb: 2\n",
    "empty": "",
    "comments only": "# nothing\n",
    "a scalar": "just text\n",
    "a list": "- 1\n- 2\n",
    "a point, an underscore, an exponent": "a: [._e5, .5e-3, 1_e5]\n",
    "numbers": (
        "a: [1e5, 1.0e+4, 13e6, -0.0, +12, 1_000, 1_0.5, 017, 0o17, 0x1f, 0b101, 1:30, "
        "190:20:30.15, .inf, -.inf, .NaN, 08, 1__0, 1.5_, 00, -0_0]\n"
    ),
    "words": (
        "a: [yes, No, on, OFF, ~, null, Null, '', \"\", 'quoted 1', \"2\", true, FALSE, y, n]\n"
    ),
    "explicit tags": (
        "a: [!!float 1, !!int '0x1F', !!str 12, !!bool yes, !!null x, !!float '.inf',"
        " !!int 1_000, !!binary aGk=, !!timestamp 2001-12-14]\n"
    ),
    "a set and an omap": "a: !!set {x}\nb: !!omap [x: 1, y: 2]\n",  # one item: set order
    "!!int 1.5": "a: !!int 1.5\n",
    "!!bool maybe": "a: !!bool maybe\n",
    "unknown tag": "a: !foo 1\n",
    "python tag": "a: !!python/object/apply:os.system ['true']\n",
    "an integer of 5000 digits": "a: " + "7" * 5000 + "\n",
    "keys that are not text": "1: a\n2.5: b\nnull: c\nfalse: d\n",
    "a list as a key": "[a, b]: 1\n",
    "a mapping as a key": "? {a: 1}\n: 2\n",
    "the = key": "=: 1\n",
    "unicode": 'näme: "blåde — ok"\nπ: 3.14\n',
    "broken: unclosed list": edit(VALID_YAML, "  rpm: 300\n", "  rpm: [300\n"),
    "broken: indentation": edit(VALID_YAML, "    Jx: 0.05\n", "   Jx: 0.05\n"),
    "broken: tab indentation": "a:\n\tb: 1\n",
    "broken: alias bomb, then a syntax error": _bomb(9, 9) + "z: [\n",
}
"""Good and bad YAML texts, by what they show."""

SYNTAX = frozenset(
    [name for name in CORPUS if name.startswith("broken")] + ["nesting 100000 (libyaml's limit)"]
)
"""Texts whose message is the scanner's own (its wording differs between libyaml and Python;
libyaml stops at 1000 levels while it looks ahead for a key, before the composer's bound)."""


def _outcome(text: str, folder: Path) -> dict[str, object]:
    """What reading ``text`` as a deck's YAML gives: its data and lines, or the message."""
    path = folder / "deck.yaml"
    try:
        data, lines_of = _parse(path, text)
    except DeckError as exc:
        return {"error": str(exc).replace(str(path), "<deck>")}
    lines = sorted([repr(loc), line] for loc, line in lines_of().items())
    return {"data": repr(data), "lines": lines}


_PURE_PYTHON = """
import json, sys
sys.modules["yaml._yaml"] = None  # PyYAML without libyaml
import yaml
from pathlib import Path
from bladecli import textio
from tests.unit.test_yaml_paths import CORPUS, _outcome
assert not yaml.__with_libyaml__ and textio._EventParser is None
folder = Path(sys.argv[1])
print(json.dumps({name: _outcome(text, folder) for name, text in CORPUS.items()}))
"""


def _line(message: str) -> int | None:
    """The first line number a message names."""
    words = message.replace(",", " ").split()
    numbers = [words[i + 1] for i, word in enumerate(words[:-1]) if word == "line"]
    return int(numbers[0]) if numbers and numbers[0].isdigit() else None


@pytest.fixture(scope="module")
def libyaml_composed(tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict[str, object]]:
    assert textio.C_COMPOSE, "these tests need PyYAML with libyaml 0.2.6 or newer"
    folder = tmp_path_factory.mktemp("c")
    return {name: _outcome(text, folder) for name, text in CORPUS.items()}


def test_libyaml_composer_reads_as_the_python_composer(
    libyaml_composed: dict[str, dict[str, object]],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(textio, "C_COMPOSE", False)
    for name, text in CORPUS.items():
        assert _outcome(text, tmp_path) == libyaml_composed[name], name


def test_pure_python_reads_as_libyaml(
    libyaml_composed: dict[str, dict[str, object]], tmp_path: Path
) -> None:
    result = subprocess.run(
        [sys.executable, "-c", _PURE_PYTHON, str(tmp_path)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    pure = json.loads(result.stdout)
    for name, expected in libyaml_composed.items():
        got = pure[name]
        if name in SYNTAX:
            assert "error" in got and "error" in expected, name
            assert "<deck>" in got["error"] and _line(got["error"]) == _line(expected["error"]), (
                name,
                got,
                expected,
            )
        else:
            assert got == expected, name


def test_the_corpus_covers_each_outcome(libyaml_composed: dict[str, dict[str, object]]) -> None:
    """The texts meant to fail fail, with the message of their kind; the others are read."""
    errors = {name: o["error"] for name, o in libyaml_composed.items() if "error" in o}
    expected = {
        "duplicate key": "duplicate key `name` at line 32 (already given at line 1)",
        "duplicate key in a row": "duplicate key `Jx` at line 15",
        "duplicate key beside a merge": "duplicate key `m` at line 25 (already given at line 24)",
        "1 and 1.0 are one key": "duplicate key `1.0` at line 2",
        "true and 1 are one key": "duplicate key `True` at line 2",
        "alias bomb": "line 7, column 10: the alias `*l5` here takes the YAML document beyond",
        "recursive alias": "the alias `*x` is inside the value it refers to",
        "recursive alias in a mapping": "the alias `*x` is inside the value it refers to",
        "undefined alias": "found undefined alias 'nowhere'",
        "duplicate anchor": "found duplicate anchor",
        f"nesting {MAX_NESTING}": f"more than {MAX_NESTING} levels deep",
        "nesting 100": "line 1, column 70:",  # the 64th [ is the 65th level
        "nesting 100000 (libyaml's limit)": "maximum nesting depth",
        f"block nesting {MAX_NESTING + 1}": f"line {MAX_NESTING}, column 127:",  # the key k63
        "alias beyond the nesting bound": "line 2, column 34:",
        "two documents": "expected a single document",
        "empty": "the file is empty",
        "comments only": "the file is empty",
        "!!int 1.5": "invalid literal for int()",
        "!!bool maybe": "`maybe` is not a boolean",
        "unknown tag": "could not determine a constructor for the tag '!foo'",
        "python tag": "could not determine a constructor",
        "an integer of 5000 digits": "integer string conversion",
        "a list as a key": "found unhashable key",
        "a mapping as a key": "found unhashable key",
        "the = key": "constructor for the tag 'tag:yaml.org,2002:value'",
        "broken: unclosed list": "line 6",
        "broken: indentation": "line 14",
        "broken: tab indentation": "line 2",
        "broken: alias bomb, then a syntax error": "line 7, column 10: the alias `*l5`",
    }
    assert set(errors) == set(expected)
    for name, needle in expected.items():
        assert needle in errors[name], (name, errors[name])


def test_numbers_and_words_are_pyyaml_safe_values(
    libyaml_composed: dict[str, dict[str, object]],
) -> None:
    """The direct construction of plain documents gives PyYAML's values (spot checks of
    `CORPUS`; the comparison above covers the rest)."""
    numbers = eval(libyaml_composed["numbers"]["data"], {"nan": math.nan, "inf": math.inf})["a"]
    assert numbers[:7] == [1e5, 1e4, 13e6, -0.0, 12, 1000, 10.5]
    assert numbers[7:13] == [15, "0o17", 31, 5, 90, 685230.15]
    assert numbers[13:15] == [math.inf, -math.inf] and math.isnan(numbers[15])
    assert numbers[16:] == ["08", 10, 1.5, 0, 0]
    assert eval(libyaml_composed["a point, an underscore, an exponent"]["data"])["a"] == [
        "._e5",  # no digit after the point: text, as PyYAML could not read it as a float
        5e-4,
        1e5,
    ]
    words = eval(libyaml_composed["words"]["data"])["a"]
    assert words == [
        True,
        False,
        True,
        False,
        None,
        None,
        None,
        "",
        "",
        "quoted 1",
        "2",
        True,
        False,
        "y",
        "n",
    ]


def test_a_long_file_is_composed_in_python(monkeypatch: pytest.MonkeyPatch) -> None:
    """Beyond `C_COMPOSE_MAX_CHARS` libyaml does not compose (it would build every node before
    the bounds are checked); the Python composer stops at the node limit as it reads."""
    monkeypatch.setattr(textio, "C_COMPOSE_MAX_CHARS", 100)
    monkeypatch.setattr(textio, "MAX_YAML_NODES", 50)
    composed = []
    original = textio.within_bounds
    monkeypatch.setattr(textio, "within_bounds", lambda node: composed.append(1) or original(node))
    with pytest.raises(DeckError, match="grows beyond 50 values") as info:
        _parse(Path("long.yaml"), "a: [" + ", ".join(["1"] * 200) + "]\n")
    assert "line 1, column 146" in str(info.value) and not composed  # the 50th node


def test_the_shipped_decks_read_alike(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    decks = sorted((ROOT / "decks").rglob("*.yaml"))
    fast = [load_deck(path) for path in decks]
    monkeypatch.setattr(textio, "C_COMPOSE", False)
    assert [load_deck(path) for path in decks] == fast


_NUMBERISH = st.text(alphabet="0123456789._-+eE:xobfinaINA", max_size=9)
"""Texts that look like numbers: most spellings of YAML 1.1 ints and floats, and near misses."""

_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | _NUMBERISH | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(_NUMBERISH, inner, max_size=4),
    max_leaves=20,
)


@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(_VALUES, st.sampled_from([False, True]))
def test_direct_construction_is_pyyamls(value: object, flow: bool) -> None:
    """`construct_plain` gives what PyYAML's constructor gives from the same nodes, for
    documents written by yaml.safe_dump (plain scalars wherever PyYAML can, so the deck's own
    float rule, 1e5, meets every number-like text)."""
    text = yaml.safe_dump(value, default_flow_style=flow)
    node = _DeckLoader(text).get_single_node()
    assert _built(lambda: _DeckLoader(text).construct_plain(node)) == _built(
        lambda: _DeckLoader(text).get_single_data()
    )


def _built(build: Callable[[], object]) -> str:
    """The repr of what ``build`` returns, or of the exception it raises."""
    try:
        return repr(build())
    except (yaml.YAMLError, ValueError) as exc:
        return f"{type(exc).__name__}: {exc}"
