"""Mutations of valid input files and the contract every command must keep on them.

Used by tests/cli/test_fuzz.py. A mutation starts from a shipped deck (decks/*.yaml, *.toml) or
an import file (tests/data/bmodes, windio, elastodyn) and applies one to three edits drawn by
hypothesis: a byte set to any value, a truncation, inserted bytes (among them NUL, C1 controls,
a UTF-8 em dash, byte-order marks, YAML anchors and aliases), a deleted line (a deleted key), a
duplicated line (a duplicated key), a number replaced by a huge, tiny or malformed one, and a
value replaced by one of another type.

The contract (:func:`check_outcome`): the command returns within `CPU_LIMIT_S` (run, as the
``blade`` console script runs it, with single-threaded BLAS); it raises no
exception out of the library (CliRunner records one as ``result.exception``); it exits 0, or 1
(the analysis failed: model or solver) or 2 (bad input) with one ``error:`` paragraph on
stderr, no traceback, and no file in its output folder; and it issues no RuntimeWarning (numpy's
overflow warnings would clutter that paragraph, or sit above a result computed from infinities).
"""

from __future__ import annotations

import difflib
import re
import shlex
import signal
import tempfile
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from hypothesis import strategies as st
from typer.testing import CliRunner, Result

from bladecli.cases.parallel import single_thread_blas
from bladecli.cli import app

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"

CPU_LIMIT_S = 10.0
"""Most processor time a command may take on one mutated file. The slowest legitimate case is a
mutated mesh size just under the limit (10 000 elements: about 5 s of `blade modes` here); a
hang is minutes. Processor time, not wall time, so that a loaded machine does not fail it; and
with single-threaded BLAS, since a second thread's spinning counts as processor time and grows
with the load."""

WALL_LIMIT_S = 120.0
"""Most wall time a command may take on one mutated file (a loaded machine runs slower)."""

SPECIAL_NUMBERS: tuple[bytes, ...] = (
    b"0",
    b"-0.0",
    b"-1",
    b"3",
    b"1e-9",
    b"1e-300",
    b"5e-324",
    b"1e300",
    b"1.7976931348623157e308",
    b"1e400",
    b"100000000",
    b"9223372036854775808",
    b"-9223372036854775809",
    b"nan",
    b".nan",
    b"inf",
    b"-.inf",
    b"0x1F",
    b"1_000",
    b"1" + b"0" * 400,
    b"1" + b"0" * 5000,
)
"""Numbers a mutation writes in place of a valid one."""

OTHER_TYPES: tuple[bytes, ...] = (
    b'"text"',
    b"text",
    b"''",
    b"[1, 2]",
    b"[]",
    b"{a: 1}",
    b"{}",
    b"true",
    b"null",
    b"~",
    b"2001-02-30",
    b"'1.0'",
)
"""Values of another type a mutation writes in place of a value."""

INSERTS: tuple[bytes, ...] = (
    b"\x00",
    b"\x7f",
    b"\xc2\x80",
    b"\xc2\x85",
    b"\xe2\x80\x94",
    b"\xe2\x80\xa8",
    b"\xef\xbb\xbf",
    b"\xff\xfe",
    b"\xff",
    b"\x80",
    b"\x81",
    b"\t",
    b"\r",
    b"\n",
    b"&a ",
    b"*a",
    b"<<: ",
    b"[",
    b"{",
    b"- ",
    b": ",
    b"#",
    b'"',
    b"\\",
    b"!!python/object:os.system ",
)
"""Byte sequences a mutation inserts."""

NUMBER = re.compile(rb"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?(?![\w.])")
_VALUE = re.compile(rb"(?m)(?<=[:=] )[^\s#,\]}]+|^\s*[^\s]+(?=\s+\w)")


_KINDS = (
    "number",
    "number",
    "number",
    "type",
    "type",
    "delete",
    "duplicate",
    "byte",
    "insert",
    "truncate",
)
"""The kinds of edit, the ones that reach past the parser more often."""


def _lines(data: bytes) -> list[bytes]:
    return data.splitlines(keepends=True) or [b""]


@st.composite
def mutated(draw: st.DrawFn, seed: bytes) -> bytes:
    """A mutation of ``seed``: one to three edits (see the module docstring)."""
    data = seed
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(_KINDS))
        size = max(len(data), 1)
        if kind == "byte":
            at = draw(st.integers(0, size - 1))
            data = data[:at] + bytes([draw(st.integers(0, 255))]) + data[at + 1 :]
        elif kind == "truncate":
            data = data[: draw(st.integers(0, size - 1))]
        elif kind == "insert":
            at = draw(st.integers(0, len(data)))
            piece = draw(st.sampled_from(INSERTS) | st.binary(min_size=1, max_size=6))
            data = data[:at] + piece + data[at:]
        elif kind in ("delete", "duplicate"):
            lines = _lines(data)
            i = draw(st.integers(0, len(lines) - 1))
            lines[i : i + 1] = [] if kind == "delete" else [lines[i], lines[i]]
            data = b"".join(lines)
        else:
            pattern = NUMBER if kind == "number" else _VALUE
            matches = list(pattern.finditer(data))
            if not matches:
                continue
            m = matches[draw(st.integers(0, len(matches) - 1))]
            new = draw(st.sampled_from(SPECIAL_NUMBERS if kind == "number" else OTHER_TYPES))
            data = data[: m.start()] + new + data[m.end() :]
    return data


_SHOWN_CHARS = 300
"""Most characters of one changed piece a failure message quotes."""


def _quoted(piece: bytes) -> str:
    text = repr(piece)
    if len(text) <= _SHOWN_CHARS:
        return text
    return f"{text[:_SHOWN_CHARS]}... ({len(piece)} bytes)"


def describe_mutation(name: str, seed: bytes, data: bytes) -> str:
    """Where ``data`` differs from ``seed``, line by line, for a failure message.

    One entry per changed run of lines (1-based line numbers of the seed), each giving the
    seed's bytes and the mutation's, so that the mutation can be rebuilt from the message: a
    number replaced reads ``line 27: b'    EA: 1.0e9           # N\\n' -> b'    EA: 1e400 ...'``.

    Args:
        name: the seed file's name.
        seed: the seed file's bytes.
        data: the mutated bytes.

    Returns:
        ``"<name>, line 27: <old> -> <new>; ..."``, or ``"<name> unchanged"``.
    """
    old, new = _lines(seed), _lines(data)
    changes = []
    matcher = difflib.SequenceMatcher(None, old, new, autojunk=False)
    for tag, i1, i2, j1, j2 in matcher.get_opcodes():
        if tag == "equal":
            continue
        where = f"line {i1 + 1}" if i2 - i1 <= 1 else f"lines {i1 + 1}-{i2}"
        if tag == "insert":
            where = f"before line {i1 + 1}"
        was, now = (_quoted(b"".join(part)) for part in (old[i1:i2], new[j1:j2]))
        changes.append(f"{where}: {was} -> {now}")
    return f"{name}, " + "; ".join(changes) if changes else f"{name} unchanged"


def _command_line(args: list[str], folder: Path) -> str:
    """``blade ...`` as a user would type it, the temporary folder written as ``./``."""
    words = [arg.replace(f"{folder}/", "./").replace(str(folder), ".") for arg in args]
    return shlex.join(["blade", *words])


class HangError(Exception):
    """A command ran longer than `CPU_LIMIT_S` of processor or `WALL_LIMIT_S` of wall time."""


@contextmanager
def time_limit(cpu_s: float = CPU_LIMIT_S, wall_s: float = WALL_LIMIT_S) -> Iterator[None]:
    """Raise `HangError` in the main thread when the block takes longer than either limit."""

    def _alarm(signum: int, frame: object) -> None:
        which = "processor" if signum == signal.SIGPROF else "wall"
        limit = cpu_s if signum == signal.SIGPROF else wall_s
        raise HangError(f"no result after {limit:g} s of {which} time")

    previous = {sig: signal.signal(sig, _alarm) for sig in (signal.SIGPROF, signal.SIGALRM)}
    signal.setitimer(signal.ITIMER_PROF, cpu_s)
    signal.setitimer(signal.ITIMER_REAL, wall_s)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0.0)
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def check_outcome(result: Result, out: Path, what: str) -> None:
    """Assert the contract of the module docstring on one command's result.

    Args:
        result: from CliRunner.invoke.
        out: the command's output folder (or the folder of its output file).
        what: the command and the mutation (`describe_mutation`), for the failure message.
    """
    if isinstance(result.exception, HangError):
        raise AssertionError(f"{what}: hangs ({result.exception})")
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"{what}: uncaught {type(result.exception).__name__}") from (
            result.exception
        )
    assert result.exit_code in (0, 1, 2), (what, result.exit_code, result.output)
    if result.exit_code != 0:
        assert "Traceback" not in result.output, (what, result.output)
        assert result.stderr.startswith("error: "), (what, result.stderr)
        written = sorted(p.name for p in out.rglob("*")) if out.exists() else []
        assert not written, (what, "files written on failure", written)


@dataclass(frozen=True)
class Family:
    """One kind of input file and the command that reads it.

    Attributes:
        name: for the test id.
        seeds: the valid files mutations start from.
        run: writes the mutated bytes into a folder, invokes the command and checks the
            outcome (and, for an import, that the written deck loads back).
    """

    name: str
    seeds: tuple[Path, ...]
    run: Callable[[Path, bytes, Path, str], None]


runner = CliRunner()


def _invoke(args: list[str], folder: Path, what: str) -> Result:
    """Run ``blade args`` and check `check_outcome`'s contract.

    Args:
        args: the command line after ``blade``.
        folder: the temporary folder holding the mutated file and the output folder ``out``.
        what: the mutation (`describe_mutation`); the failure message adds the command line.
    """
    what = f"{_command_line(args, folder)} on {what}"
    # single-threaded BLAS, as the `blade` console script runs it (`bladecli.cli.main`): with
    # two threads on a loaded 2-core machine the spinning of the idle thread doubles or
    # triples the processor time the limit measures (ARPACK's Ritz vectors of a fan plot of
    # coned-hingeless.yaml with Jy = 4000 at the tip: 5.2 s instead of 1.6 s)
    with warnings.catch_warnings(record=True) as caught, time_limit(), single_thread_blas():
        warnings.simplefilter("always")
        result = runner.invoke(app, args)
    noise = [
        f"{w.filename}:{w.lineno}: {w.message}"
        for w in caught
        if issubclass(w.category, RuntimeWarning)
    ]
    assert not noise, (what, "numpy warnings on stderr", noise)
    check_outcome(result, folder / "out", what)
    return result


def _run_deck(seed: Path, data: bytes, folder: Path, command: str) -> None:
    deck = folder / seed.name
    deck.write_bytes(data)
    out = folder / "out"
    args = {
        "check": ["check", str(deck)],
        "static": ["static", str(deck), "--out", str(out)],
        "modes": ["modes", str(deck), "--no-plot", "--out", str(out)],
        "fanplot": [
            "fanplot",
            str(deck),
            "--rpm",
            "0:100:50",
            "--count",
            "4",
            "--no-plot",
            "--out",
            str(out),
        ],
    }[command]
    _invoke(args, folder, describe_mutation(seed.name, seed.read_bytes(), data))


def _run_import(kind: str, seed: Path, data: bytes, folder: Path, command: str) -> None:
    from bladecli.deck.load import load_deck

    source, companions, extra = _import_files(kind, seed)
    for path in companions:
        (folder / path.name).write_bytes(path.read_bytes())
    (folder / seed.name).write_bytes(data)
    out = folder / "out"
    args = ["import", kind, str(folder / source), "-o", str(out / "deck.yaml"), *extra]
    if command == "straighten":
        args.append("--straighten")
    result = _invoke(args, folder, describe_mutation(seed.name, seed.read_bytes(), data))
    if result.exit_code == 0:  # the written deck reads back
        load_deck(out / "deck.yaml")


def _import_files(kind: str, seed: Path) -> tuple[str, list[Path], list[str]]:
    """The file an import reads first, the files it reads with it, and its extra options."""
    if kind == "bmodes":  # a main file and its section-property file, one of them mutated
        base = seed.name.split("_sec_props")[0].removesuffix(".bmi")
        return f"{base}.bmi", sorted(seed.parent.glob(base + "*")), []
    if kind == "elastodyn" and seed.parent.name != "elastodyn":  # a main file and its blade
        files = sorted(seed.parent.glob("*.dat"))
        return next(p.name for p in files if "_ElastoDyn" in p.name), files, []
    if kind == "elastodyn":  # a blade file alone
        return seed.name, [], ["--tip-radius", "31.623", "--hub-radius", "0"]
    return seed.name, [], []


def patch_args(patch: Path, output: Path) -> list[str]:
    """``blade export elastodyn`` of the shipped uniform blade with ``--patch``, 8 elements."""
    deck = ROOT / "decks" / "uniform-hingeless.yaml"
    return ["export", "elastodyn", str(deck), "--patch", str(patch), "-o", str(output),
            "--no-plot", "--elements", "8"]  # fmt: skip


def _run_patch(seed: Path, data: bytes, folder: Path, command: str) -> None:
    patch = folder / seed.name
    patch.write_bytes(data)
    args = patch_args(patch, folder / "out" / "blade.dat")
    _invoke(args, folder, describe_mutation(seed.name, seed.read_bytes(), data))


def _importer(kind: str) -> Callable[[Path, bytes, Path, str], None]:
    return lambda seed, data, folder, command: _run_import(kind, seed, data, folder, command)


FAMILIES: tuple[Family, ...] = (
    Family(
        "deck",
        tuple(sorted((ROOT / "decks").glob("*.yaml")) + sorted((ROOT / "decks").glob("*.toml"))),
        _run_deck,
    ),
    Family(
        "bmodes",
        tuple(sorted([*(DATA / "bmodes").rglob("*.bmi"), *(DATA / "bmodes").rglob("*.dat")])),
        _importer("bmodes"),
    ),
    Family("windio", tuple(sorted((DATA / "windio").rglob("*.yaml"))), _importer("windio")),
    Family("elastodyn", tuple(sorted((DATA / "elastodyn").rglob("*.dat"))), _importer("elastodyn")),
    Family(
        "patch",
        tuple(
            sorted(
                [
                    DATA / "elastodyn" / "synthetic_blade.dat",
                    *(DATA / "elastodyn").rglob("*_Blade.dat"),
                ]
            )
        ),
        _run_patch,
    ),
)

COMMANDS: dict[str, tuple[str, ...]] = {
    "deck": ("check", "modes", "fanplot", "static"),
    "bmodes": ("import",),
    "windio": ("import", "straighten"),
    "elastodyn": ("import",),
    "patch": ("patch",),
}
"""The command variants of each family (drawn per example)."""


def fuzz_one(family: Family, data: st.DataObject) -> None:
    """Draw a seed, a mutation and a command of ``family``, run it and check the contract."""
    seed = data.draw(st.sampled_from(family.seeds), label="seed")
    mutation = data.draw(mutated(seed.read_bytes()), label="mutation")
    command = data.draw(st.sampled_from(COMMANDS[family.name]), label="command")
    with tempfile.TemporaryDirectory(prefix="bladecli-fuzz-") as folder:
        family.run(seed, mutation, Path(folder), command)
