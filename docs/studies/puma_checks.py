"""SA 330 Puma decks: rigid-blade hinge frequencies, the lag damper, the swept tip.

Run from the repository root; prints the tables of docs/reference-rotorcraft.md::

    python docs/studies/puma_checks.py

Closed forms (docs/theory.md "Hubs", the rigid blade on separate hinges, at zero precone): each
hinge about its own point, whatever their order: on the flap hinge at e_b,
nu_b^2 = 1 + e_b S1_b / I_b; on the lag hinge at e_z, nu_z^2 = e_z S1_z / I_z, with
S1_h = int m (r - e_h) dr and I_h = int m (r - e_h)^2 dr about the hinge h, over the blade (from
rotor.root_radius, the flap hinge) and the deck's point masses (the tables' mass on the link
between the hinges, at the blade root). With a lag damper c the lag root is
I_z s^2 + c s + W^2 e_z S1_z = 0, damping ratio c / (2 sqrt(I_z W^2 e_z S1_z)).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "docs" / "studies"))

from uh60a_fanplot import rotorcraft  # noqa: E402

from bladecli.cases.runner import run_modes  # noqa: E402
from bladecli.deck.schema import Deck  # noqa: E402

RIGID = 1.0e4
"""Factor on every stiffness of the near-rigid blade (elastic flap 2F and lag 2L move far up,
their coupling into the rigid modes ~ (W / w_elastic)^2 drops below 1e-6)."""


def moments(rows: list[dict[str, Any]], e: float, tip: float,
            pivot: float) -> tuple[float, float, float]:
    """S1, I about ``pivot`` (m) of the piecewise-linear mass of deck rows, exactly (kg m,
    kg m^2), and the sections' own lag inertia int Jz cos^2(twist) dr (kg m^2, Simpson's rule
    per row interval: it is 0.07% of I).
    """
    r = e + np.array([row["span"] for row in rows]) * (tip - e)
    m = np.array([row["m"] for row in rows])
    jz = np.array([row["Jz"] for row in rows])
    twist = np.radians([row.get("twist", 0.0) for row in rows])
    s1 = inertia = own = 0.0
    for k in range(len(r) - 1):
        a, b = r[k] - pivot, r[k + 1] - pivot
        if b <= a:
            continue
        slope = (m[k + 1] - m[k]) / (b - a)
        # int_a^b (m_k + slope (x - a)) x^n dx, exactly
        s1 += (m[k] - slope * a) * (b**2 - a**2) / 2 + slope * (b**3 - a**3) / 3
        inertia += (m[k] - slope * a) * (b**3 - a**3) / 3 + slope * (b**4 - a**4) / 4
        t = np.array([0.0, 0.5, 1.0])
        f = (jz[k] + t * (jz[k + 1] - jz[k])) * np.cos(twist[k] + t * (twist[k + 1] - twist[k]))**2
        own += (b - a) * (f[0] + 4 * f[1] + f[2]) / 6
    return s1, inertia, own


def rigid_free(data: dict[str, Any]) -> dict[str, Any]:
    """The deck without the lag damper (normal modes)."""
    hub = data["rotor"]["hub"]
    hub = {**hub, "hinges": [{k: v for k, v in h.items() if k != "damper"}
                             for h in hub["hinges"]]}
    return {**data, "rotor": {**data["rotor"], "hub": hub}}


def rigid(data: dict[str, Any]) -> dict[str, Any]:
    """The deck made near-rigid and without the damper."""
    stiff = ("EA", "GAy", "GAz", "GJ", "EIy", "EIz")
    rows = [{k: (v * RIGID if k in stiff else v) for k, v in row.items()}
            for row in data["sections"]]
    return {**rigid_free(data), "sections": rows}


def hinges(data: dict[str, Any]) -> tuple[float, float]:
    """The radii of the deck's flap and lag hinges (rotor.hub), m."""
    radius = {h["axis"]: h["radius"] for h in data["rotor"]["hub"]["hinges"]}
    return radius["flap"], radius["lag"]


def deck_moments(data: dict[str, Any], pivot: float) -> tuple[float, float, float]:
    """`moments` of the deck's tables about ``pivot`` (m), its point masses included."""
    e = data["rotor"]["root_radius"]
    tip = data["rotor"]["radius"]
    s1, inertia, own = moments(data["sections"], e, tip, pivot)
    for p in data.get("masses", []):
        arm = e + p["span"] * (tip - e) - pivot
        s1, inertia = s1 + p["m"] * arm, inertia + p["m"] * arm**2
    return s1, inertia, own


def lag_moments(data: dict[str, Any]) -> tuple[float, float, float]:
    """e_z, S1_z and I_z (the sections' own Jz included) about the lag hinge, with the point
    masses (at the blade root: span 0)."""
    e_lag = hinges(data)[1]
    s1, inertia, own = deck_moments(data, e_lag)
    return e_lag, s1, inertia + own


def closed_form(data: dict[str, Any]) -> tuple[float, float]:
    """Rigid flap and lag per rev of the deck on its hinges (each about its own point): the
    lag inertia includes the sections' own Jz (the flap one has Jy = 0)."""
    e_flap = hinges(data)[0]
    s1b, ib, _ = deck_moments(data, e_flap)
    e_lag, s1z, iz = lag_moments(data)
    return float(np.sqrt(1 + e_flap * s1b / ib)), float(np.sqrt(e_lag * s1z / iz))


def stiffen_inboard(data: dict[str, Any], radius: float,
                    factor: float = RIGID) -> dict[str, Any]:
    """The deck with its rows inboard of ``radius`` (m) stiffened by ``factor``: MBDyn's rigid
    blade between the hinges and the pitch bearing (a row pair at ``radius``, the tables
    interpolated there; mass and inertia unchanged)."""
    e, tip = data["rotor"]["root_radius"], data["rotor"]["radius"]
    cut = (radius - e) / (tip - e)
    rows = data["sections"]
    k = next(i for i, row in enumerate(rows) if row["span"] > cut)
    a, b = rows[k - 1], rows[k]
    t = (cut - a["span"]) / (b["span"] - a["span"])
    mid = {key: (a[key] + t * (b[key] - a[key]) if isinstance(a[key], float) else a[key])
           for key in a}
    stiff = ("EA", "GAy", "GAz", "GJ", "EIy", "EIz")
    inner = [{key: (v * factor if key in stiff else v) for key, v in row.items()}
             for row in [*rows[:k], {**mid, "span": cut}]]
    return {**data, "sections": [*inner, {**mid, "span": cut}, *rows[k:]]}


def bearing_root_closed_form(data: dict[str, Any], radius: float) -> tuple[float, float]:
    """Rigid flap and lag per rev if the blade started at the pitch bearing (``radius``, m):
    the deck's mass inboard of it (the tables' and the point masses) lumped at the new root,
    the only place ``rotor.hub`` can carry it (its link between hinges and root is massless)."""
    e, tip = data["rotor"]["root_radius"], data["rotor"]["radius"]
    cut = (radius - e) / (tip - e)
    rows = stiffen_inboard(data, radius, 1.0)["sections"]
    inner = rows[:next(i for i, row in enumerate(rows) if row["span"] >= cut) + 1]
    r = e + np.array([row["span"] for row in inner]) * (tip - e)
    m = np.array([row["m"] for row in inner])
    points = data.get("masses", [])
    mass = float(np.sum((m[1:] + m[:-1]) * np.diff(r)) / 2) + sum(p["m"] for p in points)
    e_flap, e_lag = hinges(data)
    out = []
    for pivot in (e_flap, e_lag):
        s1, inertia, own = deck_moments(data, pivot)
        s1_in, i_in, _ = moments(inner, e, tip, pivot)
        for p in points:
            arm = e + p["span"] * (tip - e) - pivot
            s1_in, i_in = s1_in + p["m"] * arm, i_in + p["m"] * arm**2
        arm = radius - pivot
        out.append((s1 - s1_in + mass * arm, inertia - i_in + mass * arm**2, own))
    (s1b, ib, _), (s1z, iz, own) = out
    return float(np.sqrt(1 + e_flap * s1b / ib)), float(np.sqrt(e_lag * s1z / (iz + own)))


def pitch_bearing_checks(rc: Any) -> None:
    """Print what following MBDyn's hub (rigid blade from the hinges to the pitch bearing, or
    the elastic blade starting there) changes against the deck, at 265 rev/min."""
    print("Pitch bearing: the deck against MBDyn's rigid blade up to the bearing (265 rev/min)")
    print("| deck | variant | 1L | 1F | 2F | 2L | 3F | 1T | 1L damped zeta |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for swept in (False, True):
        data = rc.puma(swept)[0]
        bearing = rc.matlab_scalar(rc.puma_sources()[1], "l_pitch_bearing_x")
        for name, variant in (("deck", data), ("rigid to the bearing",
                                               stiffen_inboard(data, bearing))):
            normal = {m.label: m.frequency_per_rev for m in run_modes(
                Deck.model_validate(rigid_free(variant)), rpm=265.0, count=8).modes}
            lag = next(m for m in run_modes(Deck.model_validate(variant), rpm=265.0,
                                            count=6).modes if m.label == "1L")
            cells = " | ".join(f"{normal[k]:.5f}" for k in ("1L", "1F", "2F", "2L", "3F", "1T"))
            print(f"| {'swept' if swept else 'rect.'} | {name} | {cells} | "
                  f"{lag.damping_ratio:.4f} |")
        nb, nz = closed_form(data)
        nb_a, nz_a = bearing_root_closed_form(data, bearing)
        print(f"  rigid closed form, {'swept' if swept else 'rect.'}: flap {nb:.6f} (deck) "
              f"{nb_a:.6f} (root at {bearing:g} m, inboard mass lumped there: "
              f"{nb_a / nb - 1:+.1e}); lag {nz:.6f} {nz_a:.6f} ({nz_a / nz - 1:+.1e})")


def main() -> int:
    rc = rotorcraft()
    print("| deck | flap, lag hinge, m | 1F model /rev | 1F closed form | 1L model /rev "
          "| 1L closed form |")
    print("| --- | --- | --- | --- | --- | --- |")
    for swept in (False, True):
        data = rc.puma(swept)[0]
        e_flap, e_lag = hinges(data)
        for refinement in (1, 2):
            deck = Deck.model_validate({**rigid(data), "mesh": {"refinement": refinement}})
            res = run_modes(deck, count=4)
            f = {m.label: m.frequency_per_rev for m in res.modes}
            nb, nz = closed_form(data)
            print(f"| {'swept' if swept else 'rect.'} x{refinement} ({res.elements} el.) | "
                  f"{e_flap:g}, {e_lag:g} | {f['1F']:.6f} | {nb:.6f} | {f['1L']:.6f} | "
                  f"{nz:.6f} |")
    print()
    print("Lag damper: 1L of the elastic deck (complex modes) against the rigid closed form")
    for swept in (False, True):
        data = rc.puma(swept)[0]
        deck = Deck.model_validate(data)
        e, s1, inertia = lag_moments(data)
        c = next(h["damper"] for h in data["rotor"]["hub"]["hinges"] if h["axis"] == "lag")
        for rpm in (265.0, data["rotor"]["rpm"]):
            w = rpm * np.pi / 30.0
            mode = next(m for m in run_modes(deck, rpm=rpm, count=6).modes if m.label == "1L")
            zeta_cf = c / (2 * np.sqrt(inertia * w * w * e * s1))
            print(f"  {'swept' if swept else 'rect.'} {rpm:g} rpm: 1L {mode.frequency_per_rev:.4f}"
                  f"/rev damped, zeta {mode.damping_ratio:.4f}; rigid closed form zeta "
                  f"{zeta_cf:.4f}")
    print()
    print("Swept against rectangular tip, normal modes (no damper) at the nominal speed")
    table = {}
    for swept in (False, True):
        data = rc.puma(swept)[0]
        deck = Deck.model_validate(rigid_free(data))
        table[swept] = {m.label: m for m in run_modes(deck, count=12).modes}
    print("| mode | rect. /rev | torsion % | swept /rev | torsion % | shift |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, mode in table[False].items():
        other = table[True].get(label)
        if other is None or mode.frequency_hz <= 0:
            continue
        print(f"| {label} | {mode.frequency_per_rev:.3f} | {100 * mode.energy.torsion:.1f} | "
              f"{other.frequency_per_rev:.3f} | {100 * other.energy.torsion:.1f} | "
              f"{100 * (other.frequency_hz / mode.frequency_hz - 1):+.1f}% |")
    print()
    pitch_bearing_checks(rc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
