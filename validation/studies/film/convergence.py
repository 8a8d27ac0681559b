"""Study `film-convergence`: the 1-D film's force error against its cell count.

The loaded pad of the Table-1 geometry (D = 5 in, L = 4 in, arc 75 deg, C_b = 4 mil, preload 0.2,
centred pivot, 3600 rpm, 3e-6 reyn) with the journal displaced 0.5 C_b towards the pivot, a small
tilt and squeeze velocities, so every term of the cell balance is active. The reference is the same
pad at 4096 cells; errors of the radial force at N = 16 ... 256 cells are fitted on a log-log scale.

`observed_order`: slope of the fit with the cavitation bound off (p_cav = -inf): the pressure is
smooth and the scheme (face fluxes with central differences, midpoint rule for the leakage, squeeze
and force integrals) is second order, so the slope must be 2 within 0.15 (the spread of a log-log
fit over four doublings in the asymptotic range; a first-order defect would give 1). With the bound
at p_cav = 0 (the pressure is only C^1 at the film rupture) the order is reported as
`observed_order_cavitated` and held to >= 1.5 (tolerance 0.5 below the target 2): the rupture cell
moves discretely with N, which adds an O(dtheta^2)-sized oscillation but no first-order error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tpjb.nonlinear.bearing import Bearing, Lubricant
from tpjb.nonlinear.film import FilmModel
from tpjb.reference.units import INCH as IN, MIL
from tpjb.validation.plots import film as plots_film
from tpjb.validation.registry import StudyResult, check, study

SPEED = 3600.0 * 2.0 * math.pi / 60.0


def _bearing(cells: int, p_cav: float) -> Bearing:
    return Bearing("table-1 pad", 4, 5.0 * IN, 4.0 * IN, math.radians(75.0), 4.0 * MIL,
                   Lubricant(0.02068, cavitation_pressure=p_cav), preload=0.2, pivot_offset=0.5,
                   pad_thickness=1.0 * IN, cells=cells)


def radial_force(cells: int, p_cav: float) -> float:
    """Radial film force [N] on pad 0 at the fixed loaded state described in the module docstring."""
    b = _bearing(cells, p_cav)
    phi = b.pivot_angles_rad[0]
    e = 0.5 * b.set_clearance
    journal = (e * math.cos(phi), e * math.sin(phi), 1e-4 * math.cos(phi + 0.4), 1e-4 * math.sin(phi + 0.4))
    pads = np.zeros((b.n_pads, 4))
    pads[0] = (2.0e-6, 1.0e-4, 2e-5, -1e-3)        # xi [m], delta [rad], xidot [m/s], deltadot [rad/s]
    return float(FilmModel(b).evaluate(SPEED, journal, pads).radial_force[0])


@dataclass(frozen=True)
class Convergence:
    """The study's result for its figure: cells per pad (n,), relative radial-force errors (n,)
    with the cavitation bound off and at p_cav = 0, and the fitted order (bound off)."""

    cells: tuple[int, ...]
    rel_error: np.ndarray
    rel_error_cavitated: np.ndarray
    observed_order: float


def observed_order(p_cav: float, cells=(16, 32, 64, 128, 256), reference_cells: int = 4096):
    ref = radial_force(reference_cells, p_cav)
    errors = np.array([abs(radial_force(n, p_cav) - ref) / abs(ref) for n in cells])
    slope = -np.polyfit(np.log(cells), np.log(errors), 1)[0]
    return float(slope), errors, ref


@study("film-convergence", "1-D film force error vs cell count: observed order of accuracy",
       plot=plots_film.film_convergence_figure)
def run(quick: bool = False) -> StudyResult:
    cells = (16, 32, 64, 128, 256)
    order, errors, ref = observed_order(-math.inf, cells)
    order_cav, errors_cav, ref_cav = observed_order(0.0, cells)
    rows = [{"cells": n, "rel_error": float(e), "rel_error_cavitated": float(ec)}
            for n, e, ec in zip(cells, errors, errors_cav)]
    metrics = {"observed_order": order, "observed_order_cavitated": order_cav,
               "rel_error_32_cells": float(errors[1]), "rel_error_32_cells_cavitated": float(errors_cav[1])}
    tolerances = {"observed_order": 0.15}
    targets = {"observed_order": 2.0}
    passed, message = check(metrics, tolerances, targets)
    if order_cav < 1.5:
        passed = False
        message += f"; observed_order_cavitated = {order_cav:.3f} < 1.5"
    data = Convergence(tuple(cells), errors, errors_cav, order)
    return StudyResult("film-convergence", passed, metrics, tolerances, rows, targets=targets,
                       message=f"{message}; reference {ref:.6g} N at 4096 cells", data=data)
