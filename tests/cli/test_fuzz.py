"""Fuzzing (issue 17): mutated decks and import files never crash or hang a command.

Every example draws a valid file (decks/*.yaml and *.toml, tests/data/bmodes, windio and
elastodyn), one to three mutations of it and a command that reads it (tests/cli/fuzz_helpers.py
lists them), runs the command through CliRunner and checks that the only outcomes are a result
or a one-paragraph error with exit code 2 (bad input) or 1 (the model or the solver failed on a
valid deck, e.g. a 1e8 m blade whose modes are not separated in double precision): no uncaught
exception, no traceback, no output file on failure, and at most `CPU_LIMIT_S` of processor time.

Two modes:

* default suite: a fixed set of examples per family (``derandomize``: the same examples on every
  run, about 30 s in all);
* ``pytest -m slow tests/cli/test_fuzz.py``: new random examples on every run,
  ``BLADECLI_FUZZ_EXAMPLES`` per family (default 1000), plus every number of every small seed
  file replaced by every special number in turn (`SPECIAL_NUMBERS`), the search that found most
  of the crashes fixed with this test.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.cli.fuzz_helpers import (
    COMMANDS,
    FAMILIES,
    NUMBER,
    SPECIAL_NUMBERS,
    Family,
    describe_mutation,
    fuzz_one,
)

QUICK_EXAMPLES = {"deck": 150, "bmodes": 100, "windio": 60, "elastodyn": 60, "patch": 30}
"""Examples per family in the default suite."""

LONG_EXAMPLES = int(os.environ.get("BLADECLI_FUZZ_EXAMPLES", "1000"))
"""Examples per family in the slow mode."""

_HEALTH = [HealthCheck.too_slow, HealthCheck.data_too_large]


def test_a_failure_message_names_the_mutation() -> None:
    """Every changed line with its old and new bytes (1-based lines of the seed), enough to
    rebuild the mutated file from the message alone."""
    seed = b"a: 1\nb: 2.5e8\nc: 3\n"
    assert describe_mutation("x.yaml", seed, seed.replace(b"2.5e8", b"1e400")) == (
        "x.yaml, line 2: b'b: 2.5e8\\n' -> b'b: 1e400\\n'"
    )
    assert describe_mutation("x.yaml", seed, b"a: 1\nb: 2.5e8\nb: 2.5e8\nc: 3\n") == (
        "x.yaml, before line 3: b'' -> b'b: 2.5e8\\n'"
    )
    assert describe_mutation("x.yaml", seed, b"a: 1\nb") == (
        "x.yaml, lines 2-3: b'b: 2.5e8\\nc: 3\\n' -> b'b'"
    )
    assert describe_mutation("x.yaml", seed, seed) == "x.yaml unchanged"


@pytest.mark.parametrize("family", FAMILIES, ids=lambda f: f.name)
def test_mutated_inputs(family: Family) -> None:
    @settings(
        max_examples=QUICK_EXAMPLES[family.name],
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=_HEALTH,
    )
    @given(data=st.data())
    def run(data: st.DataObject) -> None:
        fuzz_one(family, data)

    run()


@pytest.mark.slow
@pytest.mark.parametrize("family", FAMILIES, ids=lambda f: f.name)
def test_mutated_inputs_long(family: Family) -> None:
    @settings(max_examples=LONG_EXAMPLES, deadline=None, suppress_health_check=_HEALTH)
    @given(data=st.data())
    def run(data: st.DataObject) -> None:
        fuzz_one(family, data)

    run()


SMALL_SEEDS = [
    (family, seed)
    for family in FAMILIES
    for seed in family.seeds
    if seed.stat().st_size < 4000  # tm4760.yaml has 700 numbers: hours
]


@pytest.mark.slow
@pytest.mark.parametrize(("family", "seed"), SMALL_SEEDS, ids=lambda v: getattr(v, "name", str(v)))
def test_every_number_replaced_by_every_special_number(family: Family, seed: Path) -> None:
    data = seed.read_bytes()
    for match in NUMBER.finditer(data):
        line_start = data.rfind(b"\n", 0, match.start()) + 1
        if b"#" in data[line_start : match.start()]:
            continue  # a number in a comment
        for new in SPECIAL_NUMBERS:
            mutation = data[: match.start()] + new + data[match.end() :]
            for command in COMMANDS[family.name]:
                with tempfile.TemporaryDirectory(prefix="bladecli-fuzz-") as folder:
                    family.run(seed, mutation, Path(folder), command)
