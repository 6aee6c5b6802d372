"""The linear part of an airfoil polar: what quasi-steady strip theory takes from a table of
Cl, Cd and Cm against the angle of attack (the deck's `aero.sections` row: lift_slope, alpha0,
cd0, cd1, cd2, cm0).

The fit (docs/aeroelastic.md, "Airfoil polars"):

1. the zero-lift angle alpha_z: the root of Cl, linear between the table's rows, at the
   sign change from - to + nearest to alpha = 0 within +-20 deg;
2. the rows with alpha_z + lo <= alpha <= alpha_z + hi (`FIT_WINDOW_DEG`, deg) are fitted by
   least squares: Cl = a (alpha - alpha0) (a straight line: lift_slope a, 1/rad, and alpha0,
   deg, its zero), Cd = cd0 + cd1 alpha + cd2 alpha^2 (alpha in rad), Cm = cm0 (a constant,
   the mean);
3. a polar without lift (every |Cl| below `NO_LIFT`, a cylinder) gives a = 0, alpha0 = 0,
   cd1 = cd2 = 0 and cd0, cm0 its Cd and Cm at alpha = 0 (linear between rows).

No I/O: the readers (`bladecli.interop.windio`, decks/reference/build.py) give the arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FIT_WINDOW_DEG: tuple[float, float] = (-2.0, 8.0)
"""The angles fitted, deg from the zero-lift angle: the attached flow on the lifting side,
where a wind turbine's sections work (about 6 to 10 deg above the zero-lift angle below rated
wind speed). On the NREL 5MW polars the lift of this window is a line to an rms residual of
0.004 to 0.008 in Cl, except the 40%-thick DU40 at the root (0.08)."""

NO_LIFT = 1.0e-3
"""|Cl| below which a polar has no lift (a cylinder; the IEA-15 windIO file gives its root
cylinder Cl = 1e-4 at every angle)."""


class PolarError(ValueError):
    """A polar whose linear part cannot be fitted (too few rows, no zero lift)."""


@dataclass(frozen=True)
class LinearPolar:
    """The linear part of a polar (the deck's units: 1/rad, deg, -, 1/rad, 1/rad^2, -).

    Attributes:
        lift_slope: dCl/dalpha, 1/rad.  alpha0: zero-lift angle of the fitted line, deg.
        cd0, cd1, cd2: Cd = cd0 + cd1 alpha + cd2 alpha^2, alpha in rad.
        cm0: pitching-moment coefficient (about the table's reference point).
        rows: number of table rows fitted.  window: the fitted angles (deg, absolute).
        rms_cl: root-mean-square residual of the lift fit.
    """

    lift_slope: float
    alpha0: float
    cd0: float
    cd1: float
    cd2: float
    cm0: float
    rows: int
    window: tuple[float, float]
    rms_cl: float


def zero_lift_angle(alpha_deg: np.ndarray, cl: np.ndarray) -> float | None:
    """The root of Cl (deg), linear between rows, at the - to + sign change nearest to 0 within
    +-20 deg; None without one."""
    a, c = np.asarray(alpha_deg, dtype=float), np.asarray(cl, dtype=float)
    best: float | None = None
    for i in range(a.size - 1):
        if c[i] < 0.0 <= c[i + 1] and abs(a[i]) <= 20.0 and abs(a[i + 1]) <= 20.0:
            root = a[i] - c[i] * (a[i + 1] - a[i]) / (c[i + 1] - c[i])
            if best is None or abs(root) < abs(best):
                best = float(root)
    return best


def linear_polar(alpha_deg: np.ndarray, cl: np.ndarray, cd: np.ndarray, cm: np.ndarray,
                 window_deg: tuple[float, float] = FIT_WINDOW_DEG) -> LinearPolar:
    """Least-squares linear part of a polar (module doc).

    Raises:
        PolarError: the table's angles do not increase, it lifts but has no zero-lift angle,
            or fewer than 3 rows lie in the window.
    """
    a = np.asarray(alpha_deg, dtype=float)
    cl, cd, cm = (np.asarray(x, dtype=float) for x in (cl, cd, cm))
    if a.size < 2 or np.any(np.diff(a) <= 0.0):
        raise PolarError("the polar's angles of attack must increase")
    if not np.any(np.abs(cl) > NO_LIFT):
        return LinearPolar(0.0, 0.0, float(np.interp(0.0, a, cd)), 0.0, 0.0,
                           float(np.interp(0.0, a, cm)), a.size, (float(a[0]), float(a[-1])),
                           0.0)
    centre = zero_lift_angle(a, cl)
    if centre is None:
        raise PolarError("the polar's lift has no zero (no sign change from - to + within "
                         "+-20 deg)")
    lo, hi = centre + window_deg[0], centre + window_deg[1]
    pick = (a >= lo) & (a <= hi)
    if int(pick.sum()) < 3:
        raise PolarError(f"fewer than 3 rows of the polar lie in the fitted window "
                         f"{lo:.3g} .. {hi:.3g} deg")
    x = np.deg2rad(a[pick])
    slope, intercept = np.polyfit(x, cl[pick], 1)
    rms = float(np.sqrt(np.mean((np.polyval((slope, intercept), x) - cl[pick]) ** 2)))
    cd2, cd1, cd0 = np.polyfit(x, cd[pick], 2)
    return LinearPolar(float(slope), float(np.rad2deg(-intercept / slope)), float(cd0),
                       float(cd1), float(cd2), float(np.mean(cm[pick])), int(pick.sum()),
                       (float(lo), float(hi)), rms)
