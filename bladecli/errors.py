"""Exception hierarchy of bladecli.

The library raises these; only ``bladecli.cli`` turns them into exit codes
(DeckError, SelectionError, UsageError -> 2; ModelError/SolverError -> 1).
"""

from __future__ import annotations


class BladeError(Exception):
    """Base class of every error bladecli raises on purpose."""


class DeckError(BladeError):
    """The deck file cannot be read or does not satisfy the schema.

    The message is a complete paragraph: file, field (and line where known), and what is allowed.
    """


class ModelError(BladeError):
    """The deck is valid but the model cannot be built from it (e.g. no free DOF)."""


class SolverError(BladeError):
    """The eigen-solver failed or returned something that cannot be trusted."""


class SelectionError(BladeError):
    """A requested item does not exist: an unknown sensitivity parameter or span range, or a
    mode label or index that was not computed. The message lists what is allowed. The CLI
    treats it as a usage error (exit code 2)."""


class UsageError(BladeError):
    """A command-line option that cannot be used (a malformed ``--vary`` or ``--scatter``, an
    unreachable ``--scheduler``, a missing optional dependency). The CLI exits with code 2."""


class ToleranceError(SolverError):
    """A mesh tolerance (``--tol``, ``mesh.tol``) could not be met within the element limit.
    The message states the tolerance, the limit, the mesh reached and its largest error bound."""
