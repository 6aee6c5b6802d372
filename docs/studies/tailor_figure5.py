"""Study behind docs/tailoring.md, "Figure 5": the paper's tailoring problem under variations.

Runs the minimum-norm path to K = 0.4 GJ on decks/paper-table1.yaml for the formulation and data
choices the paper leaves open, and prints, for each, the relative changes Delta p / p_ref at the
end, the largest drift of a kept frequency (relative), the smallest ratio of singular values of
the scaled sensitivity matrix A~ along the path, and the solver time. Every number in that
section of the docs comes from one run of this script:

    python docs/studies/tailor_figure5.py          # about 2 minutes on 2 cores
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from bladecli.deck.convert import to_spec
from bladecli.deck.load import load_deck
from bladecli.deck.schema import Deck
from bladecli.solvers.continuation import Tailor, integrate_eq53, parse_kmax, tailor_path

DECK = Path(__file__).resolve().parents[2] / "decks" / "paper-table1.yaml"
PATH_TOL = 1e-4
"""Tighter than the command's default 1e-3: the ill-conditioned variants are sensitive to the
accuracy of the path, and these numbers should be the paths themselves (error ~1e-4)."""


def deck_with(**section: float) -> Deck:
    raw = load_deck(DECK).model_dump()
    raw["sections"][0].update(section)
    return Deck.model_validate(raw)


def run(title: str, deck: Deck, *, elements: int | None = None, **options) -> None:
    spec = to_spec(deck, elements=elements)
    t0 = time.perf_counter()
    t = Tailor(spec, **options)
    res = tailor_path(t, parse_kmax("0.4GJ", spec, t.vary), path_tol=PATH_TOL)
    seconds = time.perf_counter() - t0
    last = res.path[-1]
    changes = ", ".join(f"{lab} {100 * q:+.1f}%" for lab, q in
                        zip(res.free, last.delta_rel, strict=True))
    lowest = ", ".join(f"{lab} {100 * min(pt.delta_rel[i] for pt in res.path):+.1f}%"
                       for i, lab in enumerate(res.free))
    drift = max(pt.drift for pt in res.path)
    cond = min(pt.conditioning for pt in res.path)
    state = "" if res.complete else f"  INCOMPLETE: {res.reason}"
    print(f"{title:<44} {changes}\n{'':<44} drift {drift:.1e}, min sv ratio {cond:.1e}, "
          f"{len(res.path) - 1} steps, {seconds:.1f} s{state}\n{'':<44} lowest along the path: "
          f"{lowest}")


def integrate_eq53_only() -> None:
    """The paper's method: integrate eq. 53 from K = 0 without a corrector, here by scipy's
    DOP853 at rtol 1e-10, and report where it ends and how far the kept frequencies drift."""
    t = Tailor(to_spec(load_deck(DECK)))
    kmax = parse_kmax("0.4GJ", t.spec, t.vary)
    q_end, nfev = integrate_eq53(t, kmax)
    state = t.evaluate(kmax, q_end, t.start, warm=False)
    drift = abs(t.kept_omega(state) - t.target).max() / t.omega
    changes = ", ".join(f"{p.label} {100 * q:+.2f}%" for p, q in zip(t.free, state.q, strict=True))
    print(f"{'eq. 53 integrated alone (DOP853)':<44} {changes}\n{'':<44} "
          f"largest drift of a kept frequency {drift:.1e} /rev, {nfev} evaluations")


def weak_direction() -> None:
    """A~ at K = 0, its SVD, and the K^2 drift of the kept frequencies with nothing changed."""
    t = Tailor(to_spec(load_deck(DECK)))
    At = t.scaled_sensitivities(t.start)
    U, sv, Vt = np.linalg.svd(At)
    np.set_printoptions(precision=4, suppress=True)
    print("A~ at K = 0 (rad/s per unit relative change; rows 2F, 3F, 1T; m, EIy, Jx, GJ)")
    print(At)
    print("singular values", sv, f"ratio {sv[-1] / sv[0]:.2e}")
    print("weak left singular vector (2F, 3F, 1T)", U[:, -1])
    print("weak right singular vector (m, EIy, Jx, GJ)", Vt[2])
    K = 600.0
    c = (t.kept_omega(t.evaluate(K, np.zeros(4), t.start, warm=False)) - t.target) / K**2
    k_end = parse_kmax("0.4GJ", t.spec, t.vary)
    along = float(U[:, -1] @ c) * k_end**2
    print(f"omega - omega_0 = c K^2, c = {c * 1e9} e-9; 3F/2F {c[1] / c[0]:.4f}, "
          f"EIy column 3F/2F {At[1, 1] / At[0, 1]:.4f}")
    print(f"at 0.4 GJ, mismatch along the weak direction {along:.4f} rad/s -> first-order "
          f"change {abs(along) / sv[-1]:.2f} along the weak right singular vector\n")


def main() -> None:
    weak_direction()
    integrate_eq53_only()
    base = deck_with()
    print("paper Figure 5 at 0.4 GJ: m down, EIy, Jx, GJ up; m and EIy move most\n")
    run("exact (default, rcond 0)", base)
    run("exact, 40 elements", base, elements=40)
    run("truncated, rcond 1e-3", base, rcond=1e-3)
    run("truncated, rcond 1e-3, 40 elements", base, elements=40, rcond=1e-3)
    run("truncated, rcond 1e-2", base, rcond=1e-2)
    run("exact, Jy = 0.008 (flap rotary inertia)", deck_with(Jy=0.008))
    run("exact, Jy = 0.04", deck_with(Jy=0.04))
    run("exact, Jz = 0 (no propeller moment)", deck_with(Jz=0.0))
    run("truncated 1e-3, Jz = 0", deck_with(Jz=0.0), rcond=1e-3)
    run("exact, m in two span halves", base, free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    run("exact, m split at 0.4", base, free="m@0:0.4,m@0.4:1,EIy,Jx,GJ")
    run("exact, m halves, 40 elements", base, elements=40, free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    run("exact, m halves, Jz = 0", deck_with(Jz=0.0), free="m@0:0.5,m@0.5:1,EIy,Jx,GJ")
    run("exact, m and EIy in halves", base,
        free="m@0:0.5,m@0.5:1,EIy@0:0.5,EIy@0.5:1,Jx,GJ")


if __name__ == "__main__":
    main()
