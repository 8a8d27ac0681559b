"""Study `coeff-vs-2d`: Table-1 synchronous coefficients from the 1-D film vs the 2-D reference film.

The same equilibrium and perturbation code (`tpjb.linear.bearing_model.BearingForceModel`) runs once
with the compiled 1-D parabolic-profile film and once with the 2-D finite-volume Reynolds solver
(`Reynolds2DFilm`, a sparse LCP solve per pad and evaluation). Quick: 2-D grid 30 x 10 cells per
pad; full: 120 x 24.

Metrics (relative to the 2-D values): ``kdirect_error`` = max over xx, yy of |K_1d - K_2d| / K_2d,
``cdirect_error`` likewise for C; ``kcross_error`` = max |Kxy_1d - Kxy_2d| (and yx) / min(Kxx_2d,
Kyy_2d), ``ccross_error`` likewise; ``eccentricity_error`` = |eps_1d / eps_2d - 1|;
``pad_load_error`` = max |P_1d - P_2d| / max P_2d over the pivot loads.
Tolerances, and why: the 1-D film is a one-term axial approximation, not a discretisation of the
2-D problem; study `film-2d` holds its loads to 15 % of the 2-D loads, the accuracy justified there
by the input uncertainty (clearance +-6 % and viscosity +-10 % move the load by about +-16 %). The
coefficients here are derivatives of those loads at the operating point; the same +-0.25 mil
clearance tolerance moves a film stiffness (~ mu Omega L^3 / C^3 in the short limit) by about
+-19 % and damping by the same order, so 0.20 is allowed on every coefficient error and on the
eccentricity, 0.15 on the pad loads (the film-2d criterion). The 2-D grid error of the quick grid
(~1-2 % in forces, second order) is well inside these bounds.
"""

from __future__ import annotations

import numpy as np

from tpjb.linear import coefficients as co
from tpjb.linear.bearing_model import BearingForceModel
from tpjb.reference import cases
from tpjb.reference.reynolds2d_film import Reynolds2DFilm
from tpjb.validation.registry import StudyResult, check, study

COEFF_TOL = 0.20
LOAD_TOL = 0.15


@study("coeff-vs-2d", "Table-1 synchronous coefficients: 1-D film vs 2-D reference film")
def run(quick: bool = False) -> StudyResult:
    case = cases.load("table1_bearing")
    b = case.bearing()
    speed = case.operating.speed
    load = case.operating.static_loads["example"]
    grid = (30, 10) if quick else (120, 24)
    p1 = co.bearing_coefficients(b, speed, load)
    p2 = co.bearing_coefficients(b, speed, load,
                                 system=BearingForceModel(b, Reynolds2DFilm(b, *grid)))
    k1, k2, c1, c2 = p1.reduced.K, p2.reduced.K, p1.reduced.C, p2.reduced.C
    d = np.array([0, 1])
    metrics = {
        "kdirect_error": float(np.max(np.abs(k1[d, d] - k2[d, d]) / k2[d, d])),
        "cdirect_error": float(np.max(np.abs(c1[d, d] - c2[d, d]) / c2[d, d])),
        "kcross_error": float(max(abs(k1[0, 1] - k2[0, 1]), abs(k1[1, 0] - k2[1, 0]))
                              / min(k2[0, 0], k2[1, 1])),
        "ccross_error": float(max(abs(c1[0, 1] - c2[0, 1]), abs(c1[1, 0] - c2[1, 0]))
                              / min(c2[0, 0], c2[1, 1])),
        "eccentricity_error": abs(p1.equilibrium.eccentricity_ratio
                                  / p2.equilibrium.eccentricity_ratio - 1.0),
        "pad_load_error": float(np.max(np.abs(p1.equilibrium.pivot_load
                                              - p2.equilibrium.pivot_load))
                                / np.max(p2.equilibrium.pivot_load)),
    }
    tols = {k: (LOAD_TOL if k == "pad_load_error" else COEFF_TOL) for k in metrics}
    table = [{"film": "1-D", "eps": p1.equilibrium.eccentricity_ratio,
              "min_film_m": p1.equilibrium.min_film, **p1.reduced.as_dict()},
             {"film": f"2-D {grid[0]}x{grid[1]}", "eps": p2.equilibrium.eccentricity_ratio,
              "min_film_m": p2.equilibrium.min_film, **p2.reduced.as_dict()}]
    ok, msg = check(metrics, tols)
    return StudyResult(name="coeff-vs-2d", passed=ok, metrics=metrics,
                       tolerances=tols, table=table, message=msg)
