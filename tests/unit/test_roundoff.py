"""The round-off bound of `bladecli.solvers.roundoff` against its model of rounding.

The bound promises |d lambda| <= u_e sqrt(2 ln(2/delta)) sqrt(sum (K_ij x_i x_j)^2 + ...) for
independent, zero-mean entry errors |dK_ij| <= u_e |K_ij| (Hoeffding). Here the entry errors are
drawn from that model (uniform in [-u_e, u_e] |K_ij|, symmetric pairs equal) 400 times on a
stiff cantilever (EA = GA = 1e12 N against EI = 1e5 N m^2, 60 elements), and the first-order
eigenvalue change x^T dK x of every draw must stay inside the bound; the bound itself must sit
below the worst case u_e |x|^T |K| |x| (the point of the probabilistic form) and above the
draws' spread (it is not a standard deviation).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from bladecli.model.assembly import assemble
from bladecli.model.spec import uniform_spec
from bladecli.solvers.eigen import modes
from bladecli.solvers.roundoff import ENTRY_ROUNDOFF, roundoff_bounds


def test_bound_holds_for_draws_of_its_rounding_model() -> None:
    spec = uniform_spec(length=10.0, m=10.0, EIy=1e5, EIz=1e6, GJ=1e5, EA=1e12, GA=1e12,
                        Jx=0.01, rpm=60.0, elements=60)
    model = assemble(spec)
    result = modes(model, rpm=60.0, count=4)
    K = sp.coo_matrix(model.stiffness(result.omega_rad_s))
    X = np.stack([m.shape.ravel()[model.free] for m in result.modes], axis=1)
    X /= np.sqrt(np.sum(X * (model.M @ X), axis=0))
    lam = np.array([m.omega_squared for m in result.modes])
    bound = roundoff_bounds(K, model.M, X, lam)
    rng = np.random.default_rng(1)
    # one error per stored pair (i, j), (j, i): symmetric perturbations
    key = np.minimum(K.row, K.col) * K.shape[0] + np.maximum(K.row, K.col)
    _, pair = np.unique(key, return_inverse=True)
    terms = K.data[:, None] * X[K.row] * X[K.col]  # (entries, modes)
    worst = ENTRY_ROUNDOFF * np.abs(terms).sum(axis=0) / (2 * lam)
    draws = np.empty((400, lam.size))
    for k in range(draws.shape[0]):
        e = rng.uniform(-1.0, 1.0, pair.max() + 1)[pair] * ENTRY_ROUNDOFF
        draws[k] = (e[:, None] * terms).sum(axis=0) / (2 * lam)
    assert np.all(np.abs(draws) <= bound)
    assert np.all(bound < worst)
    assert np.all(bound > 3 * draws.std(axis=0))
