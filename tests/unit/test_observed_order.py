"""The observed convergence order through three meshes (bladecli.cases.accuracy._order)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bladecli.cases.accuracy import _order


@pytest.mark.parametrize("p", [0.5, 1.0, 2.0, 3.7, 6.0])
@pytest.mark.parametrize("n", [(10, 20, 40), (7, 12, 30)])
def test_order_of_an_exact_power_law(p: float, n: tuple[int, int, int]) -> None:
    # lam(h) = 1 + 3 h^p exactly: the root of f is p. Its round-off: f's inputs carry eps
    # relative to lam = 1 while the smaller difference is about 3 h2^p (4.7e-8 at p = 6 on
    # 10/20/40: a relative error of 5e-9 in the ratio), and dp = d(ratio) / (ratio ln(n3/n2))
    # is below 1e-8 for every case here; 1e-6 is that bound with margin
    lam = [1.0 + 3.0 * (1.0 / k) ** p for k in n]
    assert _order(lam, n) == pytest.approx(p, abs=1e-6)


def test_no_order_without_a_monotone_sequence() -> None:
    assert math.isnan(_order([1.0, 1.0, 1.0], (10, 20, 40)))
    assert math.isnan(_order([1.0, 2.0, 1.0], (10, 20, 40)))
    # an order outside [0.2, 12]
    n = (10, 20, 40)
    assert math.isnan(_order([1.0 + (1.0 / k) ** 20 for k in n], n))
    assert np.isfinite(_order([1.0 + (1.0 / k) ** 2 for k in n], n))
