"""The assignment problem: pair every row of a small score matrix with its own column.

Mode matching (MAC pairing across speeds, `bladecli.solvers.tracking`, and between the deck mesh
and its half for the error estimate, `bladecli.solvers.extrapolate`) needs the pairing of
maximum total score, as ``scipy.optimize.linear_sum_assignment(score, maximize=True)`` gives it.
Importing scipy.optimize takes about 0.25 s (measured, after numpy and scipy.sparse are loaded),
a third of the cold start of ``blade modes``, for matrices of a few dozen modes: so here is the
Hungarian method in the shortest-augmenting-path form (Kuhn 1955, Munkres 1957; the O(n^2 m)
version with row and column potentials), its inner loop over the columns in numpy. The test
checks it against scipy's on random and tied matrices.
"""

from __future__ import annotations

import numpy as np


def max_score_assignment(score: np.ndarray) -> np.ndarray:
    """The column of every row in the pairing of maximum total score.

    Args:
        score: (n, m) finite scores, n <= m.

    Returns:
        (n,) distinct column indices: row i is paired with column ``result[i]``.

    Raises:
        ValueError: more rows than columns, or a score that is not finite.
    """
    cost = -np.asarray(score, dtype=float)
    n, m = cost.shape
    if n > m:
        raise ValueError(f"cannot pair {n} rows with only {m} columns")
    if not np.all(np.isfinite(cost)):
        raise ValueError("the scores must be finite")
    best = np.argmin(cost, axis=1)
    if np.unique(best).size == n:
        return best  # every row has its best column: no pairing scores more (the usual case)
    # 1-based as in the textbook form: column 0 is the virtual start of every augmenting path
    u = np.zeros(n + 1)  # row potentials
    v = np.zeros(m + 1)  # column potentials
    owner = np.zeros(m + 1, dtype=int)  # row (1-based) paired with each column, 0: none
    way = np.zeros(m + 1, dtype=int)  # previous column on the shortest path
    for row in range(1, n + 1):
        owner[0] = row
        j0 = 0
        reach = np.full(m + 1, np.inf)  # shortest reduced distance to each column
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[j0] = True
            i0 = owner[j0]
            free = ~used[1:]
            reduced = cost[i0 - 1] - u[i0] - v[1:]
            closer = free & (reduced < reach[1:])
            reach[1:][closer] = reduced[closer]
            way[1:][closer] = j0
            candidates = np.where(free, reach[1:], np.inf)
            j1 = int(np.argmin(candidates)) + 1
            delta = candidates[j1 - 1]
            u[owner[used]] += delta  # distinct rows: the columns on the tree have one each
            v[used] -= delta
            reach[1:][free] -= delta
            j0 = j1
            if owner[j0] == 0:
                break
        while j0:  # augment along the path
            j1 = way[j0]
            owner[j0] = owner[j1]
            j0 = j1
    result = np.empty(n, dtype=int)
    paired = np.flatnonzero(owner[1:])
    result[owner[1:][paired] - 1] = paired
    return result
