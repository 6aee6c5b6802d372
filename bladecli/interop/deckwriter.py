"""Commented YAML decks written by the importers.

The importers build the deck as plain data (the structure of :class:`bladecli.deck.Deck`),
validate it with the deck schema, and render it here as YAML with a header saying where every
value came from. Numbers are written so that any YAML 1.1 or 1.2 reader sees a float (``1.0e+08``,
never ``1e+08``), and with ``repr`` precision, so reading the deck back gives the same floats.
Text is written as a YAML double-quoted string in which every character the deck reader
(:mod:`bladecli.textio`) would refuse, and every line break, is an escape (``\x85``,
``\u2028``), so the written deck reads back to the same text; comments are kept on one line
the same way.
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from bladecli.deck.schema import Deck
from bladecli.errors import DeckError

Path_ = tuple[str | int, ...]
"""Location of a value in the deck data, e.g. ``("rotor", "rpm")`` or ``("sections", 3)``."""

COMMENT_COLUMN = 30
"""Trailing comments start at this column (or two spaces after a longer line)."""

_TOP_ORDER = (
    "schema_version",
    "name",
    "description",
    "rotor",
    "root_springs",
    "root_dampers",
    "mesh",
    "sections",
    "masses",
    "physics",
    "aero",
)


@dataclass(frozen=True)
class ConvertedDeck:
    """A deck produced by an importer.

    Attributes:
        deck: the validated deck.
        text: its commented YAML text, ready to be written.
        notes: one line per interpretation or conversion the importer made (also in the header).
        warnings: what a user must not miss (a source file read as Windows-1252); also among
            the notes.
    """

    deck: Deck
    text: str
    notes: tuple[str, ...]
    warnings: tuple[str, ...] = ()


def number(value: float | int) -> str:
    """A number as YAML text that every YAML reader resolves to the same float (or integer).

    Args:
        value: a finite number.

    Returns:
        ``repr`` of the float with a ``.0`` inserted before an exponent that has no decimal
        point (``1e-05`` -> ``1.0e-05``); integers unchanged.
    """
    if isinstance(value, bool):
        raise TypeError("a boolean is not a deck number")
    if isinstance(value, int):
        return str(value)
    text = repr(float(value) + 0.0)  # + 0.0 turns -0.0 into 0.0
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        text = f"{mantissa}e{exponent}"
    return text


_ESCAPED = re.compile(
    '[^\x20-\x7e\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]|["\\\\\u2028\u2029\ufeff]'
)
"""Characters written as escapes: outside the printable set of YAML, the quote, the backslash,
the Unicode line and paragraph separators and the byte-order mark."""

_SHORT_ESCAPES = {'"': '\\"', "\\": "\\\\", "\n": "\\n", "\t": "\\t", "\r": "\\r"}


def _escape(match: re.Match[str]) -> str:
    char = match.group()
    code = ord(char)
    if char in _SHORT_ESCAPES:
        return _SHORT_ESCAPES[char]
    return f"\\x{code:02X}" if code <= 0xFF else f"\\u{code:04X}"


def quoted(text: str) -> str:
    """Text as a YAML double-quoted scalar that reads back to the same string.

    Args:
        text: any string (even one holding control characters or unpaired surrogates).

    Returns:
        ``"..."`` with only printable characters, the others escaped.
    """
    return '"' + _ESCAPED.sub(_escape, text) + '"'


def one_line(text: str) -> str:
    """Comment text with line breaks and unprintable characters escaped (``\\n``)."""
    return _ESCAPED.sub(lambda m: m.group() if m.group() in '"\\' else _escape(m), text)


def _scalar(value: Any) -> str:
    if isinstance(value, str):
        return quoted(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_scalar(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {_scalar(v)}" for k, v in value.items()) + "}"
    return number(value)


def _line(text: str, comment: str | None) -> str:
    if not comment:
        return text
    pad = max(COMMENT_COLUMN - len(text), 2)
    return text + " " * pad + "# " + one_line(comment)


def render_deck(
    data: Mapping[str, Any],
    *,
    header: Sequence[str],
    comments: Mapping[Path_, str],
) -> str:
    """YAML text of a deck with a comment header and trailing comments.

    Args:
        data: deck-shaped plain data (mappings, lists, numbers, strings).
        header: comment lines written at the top (without ``#``).
        comments: trailing comments keyed by the location of a value; a list item's comment goes
            on its first line.

    Returns:
        The YAML text, ending with a newline.
    """
    out = [("# " + one_line(line)).rstrip() for line in header]
    for key in _TOP_ORDER:
        if key not in data:
            continue
        value = data[key]
        if isinstance(value, Mapping):
            out.append(_line(f"{key}:", comments.get((key,))))
            for sub, item in value.items():
                if _is_table(item):  # e.g. aero.sections
                    out.append(_line(f"  {sub}:", comments.get((key, sub))))
                    out += _table_lines(item, (key, sub), "    ", comments)
                else:
                    out.append(_line(f"  {sub}: {_scalar(item)}", comments.get((key, sub))))
        elif _is_table(value):
            out.append(_line(f"{key}:", comments.get((key,))))
            out += _table_lines(value, (key,), "  ", comments)
        else:
            out.append(_line(f"{key}: {_scalar(value)}", comments.get((key,))))
    return "\n".join(out) + "\n"


def _is_table(value: Any) -> bool:
    """Whether ``value`` is a non-empty list of mappings (rendered one key per line)."""
    return isinstance(value, list | tuple) and bool(value) and isinstance(value[0], Mapping)


def _table_lines(rows: Sequence[Mapping[str, Any]], where: Path_, indent: str,
                 comments: Mapping[Path_, str]) -> list[str]:
    """A list of mappings, one key per line, each row's comment on its first line."""
    out = []
    for index, row in enumerate(rows):
        for k, (sub, item) in enumerate(row.items()):
            lead = f"{indent}- " if k == 0 else f"{indent}  "
            note = comments.get((*where, index)) if k == 0 else comments.get((*where, index, sub))
            out.append(_line(f"{lead}{sub}: {_scalar(item)}", note))
    return out


def build_deck(
    data: Mapping[str, Any],
    *,
    source: Path,
    kind: str,
    header: Sequence[str],
    notes: Sequence[str],
    comments: Mapping[Path_, str],
    warnings: Sequence[str] = (),
) -> ConvertedDeck:
    """Validate deck data produced by an importer and render it.

    Args:
        data: deck-shaped plain data.
        source: the file it was converted from (for messages).
        kind: name of the source format, e.g. ``"BModes"``.
        header: first header lines (what the file is).
        notes: conversions and interpretations, added to the header.
        comments: trailing comments (see :func:`render_deck`).
        warnings: sentences a user must not miss (added to the notes as well).

    Returns:
        The validated deck and its text.

    Raises:
        DeckError: the converted deck does not satisfy the deck schema (the message names the
            source file and the deck field).
    """
    try:
        deck = Deck.model_validate(dict(data))
    except ValidationError as exc:
        problems = "; ".join(f"{_dotted(tuple(e['loc']))}: {e['msg']}" for e in exc.errors()[:5])
        raise DeckError(
            f"Cannot import {kind} file `{source}`: the converted deck would be invalid "
            f"({problems}). Check the corresponding values in the {kind} file."
        ) from None
    notes = [*warnings, *notes]
    lines = [*header, "", "Conversions and interpretations:"]
    for note in notes:
        lines += textwrap.wrap(note, width=96, initial_indent="  - ", subsequent_indent="    ")
    lines += ["", "Units: SI (m, kg, N, s), angles in degrees, rotor speed in rev/min.", ""]
    text = render_deck(data, header=lines, comments=comments)
    return ConvertedDeck(deck=deck, text=text, notes=tuple(notes), warnings=tuple(warnings))


def _dotted(loc: tuple[Any, ...]) -> str:
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"
