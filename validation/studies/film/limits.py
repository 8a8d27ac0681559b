"""Study `film-limits`: the 1-D film in its two closed-form limits.

* Short limit, L/D = 0.01, cavitation bound p_cav = 0: the 1-D model of a plain 360-degree journal
  against Ocvirk's short-bearing force with the pi-film (half-Sommerfeld) condition. In the short
  limit the circumferential pressure flow is O((L/D)^2) = 1e-4 of the axial flow, so the bounded
  problem decouples cell by cell and the LCP gives exactly max(P_Ocvirk, 0).
* Long limit, L/D = 100, cavitation off (p_cav = -inf): against the full-Sommerfeld load. The
  side leakage is O((D/L)^2) = 1e-4 of the circumferential flow, and the parabolic profile's load
  (2L/3) P equals Sommerfeld's exactly in the limit.

Metrics: `ocvirk_rel_error` and `sommerfeld_rel_error`, the largest relative vector error
|F_1D - F_ref| / |F_ref| over eps in {0.2, 0.5, 0.8}. Tolerance 0.5 % each: the residual (L/D)^2
terms (1e-4) and the discretisation error at 400 cells (second order, about 1e-5 of the force, see
film-convergence) sit well below it, while a wrong term of the cell balance does not (without the
axial-leakage term the short-limit force is the long-bearing one, orders of magnitude above
Ocvirk's; without the 2/3 factor of the parabolic profile on the pressure flow the long-limit load
is a third low).
(The long limit is taken without cavitation on purpose: an ungrooved 360-degree film whose side
leakage vanishes has no pressure datum, so with p_cav = 0 the whole field simply floats up until it
is non-negative and carries the full-Sommerfeld force again; a Swift-Stieber comparison needs a
supply groove, which a plain journal of this study does not have.)
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.nonlinear.bearing import Bearing, Lubricant
from tpjb.nonlinear.film import FilmModel
from tpjb.reference import analytic
from tpjb.validation.registry import StudyResult, check, study

ECCENTRICITIES = (0.2, 0.5, 0.8)
TOLERANCE = 0.005
DIAMETER, CLEARANCE, VISCOSITY = 0.127, 1.016e-4, 0.02068
SPEED = 3600.0 * 2.0 * math.pi / 60.0
ANGLE = -0.5 * math.pi + math.radians(34.0)


def plain_force(ld: float, eps: float, p_cav: float, cells: int) -> np.ndarray:
    """1-D film force (F_x, F_y) [N] on a plain journal displaced by eps C towards ANGLE."""
    b = Bearing("plain", 1, DIAMETER, ld * DIAMETER, 2.0 * math.pi, CLEARANCE,
                Lubricant(VISCOSITY, cavitation_pressure=p_cav), kind="plain", cells=cells)
    x, y = eps * CLEARANCE * math.cos(ANGLE), eps * CLEARANCE * math.sin(ANGLE)
    return FilmModel(b).evaluate(SPEED, (x, y, 0.0, 0.0)).force


def _rel_error(f: np.ndarray, ref) -> float:
    return float(math.hypot(f[0] - ref.fx, f[1] - ref.fy) / ref.load)


@study("film-limits", "1-D film vs Ocvirk (L/D = 0.01) and Sommerfeld (L/D = 100)")
def run(quick: bool = False) -> StudyResult:
    cells = 200 if quick else 400
    rows, errs_short, errs_long = [], [], []
    common = dict(clearance=CLEARANCE, radius=0.5 * DIAMETER, viscosity=VISCOSITY, omega=SPEED,
                  angle=ANGLE)
    for eps in ECCENTRICITIES:
        f_short = plain_force(0.01, eps, 0.0, cells)
        ocv = analytic.ocvirk_forces(eps=eps, length=0.01 * DIAMETER, film="half", **common)
        f_long = plain_force(100.0, eps, -math.inf, cells)
        som = analytic.sommerfeld_forces(eps=eps, length=100.0 * DIAMETER, film="full", **common)
        errs_short.append(_rel_error(f_short, ocv))
        errs_long.append(_rel_error(f_long, som))
        rows.append({"eps": eps, "ocvirk_load_N": ocv.load, "short_1d_load_N": float(np.hypot(*f_short)),
                     "ocvirk_rel_error": errs_short[-1], "sommerfeld_load_N": som.load,
                     "long_1d_load_N": float(np.hypot(*f_long)), "sommerfeld_rel_error": errs_long[-1]})
    metrics = {"ocvirk_rel_error": max(errs_short), "sommerfeld_rel_error": max(errs_long)}
    tolerances = {"ocvirk_rel_error": TOLERANCE, "sommerfeld_rel_error": TOLERANCE}
    passed, message = check(metrics, tolerances)
    return StudyResult("film-limits", passed, metrics, tolerances, table=rows,
                       message=f"{message}; {cells} cells")
