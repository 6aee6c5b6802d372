"""Result files are written atomically and get the permissions of an ordinary new file."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from bladecli.outputs import tables


def test_atomic_files_follow_the_umask(tmp_path: Path) -> None:
    text, data = tmp_path / "a.json", tmp_path / "b.png"
    tables.write_atomic(text, lambda fh: fh.write("{}\n"))
    tables.write_bytes_atomic(data, b"\x89PNG")
    plain = tmp_path / "plain.txt"
    plain.write_text("x")  # what open() gives under this process's umask
    want = stat.S_IMODE(os.stat(plain).st_mode)
    for p in (text, data):
        assert stat.S_IMODE(os.stat(p).st_mode) == want, p
    assert text.read_text() == "{}\n" and data.read_bytes() == b"\x89PNG"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "b.png", "plain.txt"]
