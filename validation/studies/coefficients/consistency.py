"""Study `coeff-consistency`: the reduced coefficients against two independent routes.

1. ``impedance_error_*``: the reduced impedance Z_r(omega) = K(omega) + i omega C(omega) applied to a
   journal motion equals the journal force of the FULL pad-DOF model solved with the pads free
   (Z [q_j; q_p] = [F; 0]), at whirl ratios 0, 0.5, 1, 2. Both are linear algebra on the same
   matrices; the Schur complement is exact, so the bound is roundoff: 1e-9 relative.
2. ``static_slope_error_*``: the zero-frequency reduced stiffness K(0) equals the slope of the
   load-deflection curve obtained by re-solving the full nonlinear equilibrium under load
   increments of +-0.1 % in x and y (central difference). The difference quotient has truncation
   error ~ (1e-3)^2 relative and the equilibria are converged to 1e-9 of the load, i.e. ~1e-6 of
   the increment; the perturbation Jacobian's own error is ~1e-8. Tolerance 1e-4 of max|K(0)|.
Bearings: Table-1 (Hertz ball-in-socket pivots) and the compressor's original impeller-end bearing
(5 pads, quick: Table-1 only).
"""

from __future__ import annotations

import numpy as np

from tpjb.linear import coefficients as co
from tpjb.linear import equilibrium as eqm
from tpjb.reference import cases
from tpjb.validation.registry import StudyResult, check, study

IMPEDANCE_TOL = 1e-9
SLOPE_TOL = 1e-4


def _impedance_error(full, ratio):
    speed = full.equilibrium.speed
    omega = max(ratio * speed, 1e-6 * speed)
    Z = full.impedance(omega)
    act = co.coupled_dofs(full.K, full.C)
    Z = Z[np.ix_(act, act)]
    worst = 0.0
    for qj in (np.array([1.0, 0.0]), np.array([0.0, 1.0])):
        qp = np.linalg.solve(Z[2:, 2:], -Z[2:, :2] @ qj) if Z.shape[0] > 2 else np.zeros(0)
        f_full = Z[:2, :2] @ qj + Z[:2, 2:] @ qp
        red = full.reduce(ratio)
        f_red = (red.K + 1j * omega * red.C) @ qj
        worst = max(worst, float(np.max(np.abs(f_red - f_full)) / np.max(np.abs(f_full))))
    return worst


def _slope_error(bearing, speed, load, point):
    load = np.asarray(load, dtype=float)
    dW = 1e-3 * float(np.linalg.norm(load))
    flex = np.zeros((2, 2))
    for i in range(2):
        e = np.zeros(2)
        e[i] = dW
        flex[:, i] = (eqm.solve_equilibrium(bearing, speed, load + e).journal
                      - eqm.solve_equilibrium(bearing, speed, load - e).journal) / (2 * dW)
    K0 = point.full.reduce(0.0).K
    return float(np.max(np.abs(np.linalg.inv(flex) - K0)) / np.max(np.abs(K0))), K0


@study("coeff-consistency", "reduced impedance = full pad model; K(0) = load-deflection slope")
def run(quick: bool = False) -> StudyResult:
    t1 = cases.load("table1_bearing")
    items = [("table1", t1.bearing(), t1.operating.speed, t1.operating.static_loads["example"])]
    if not quick:
        comp = cases.load("compressor_original_bearings")
        items.append(("impeller_end", comp.bearing("impeller_end"), comp.operating.speed,
                      comp.operating.static_loads["impeller_end"]))
    metrics, tols, table = {}, {}, []
    for label, b, speed, load in items:
        p = co.bearing_coefficients(b, speed, load)
        for ratio in (0.0, 0.5, 1.0, 2.0):
            name = f"impedance_error_{label}_w{ratio:g}"
            metrics[name] = _impedance_error(p.full, ratio)
            tols[name] = IMPEDANCE_TOL
        err, K0 = _slope_error(b, speed, load, p)
        metrics[f"static_slope_error_{label}"] = err
        tols[f"static_slope_error_{label}"] = SLOPE_TOL
        table.append({"bearing": label, "kxx0_N_per_m": K0[0, 0], "kyy0_N_per_m": K0[1, 1],
                      **{k: v for k, v in p.reduced.as_dict().items()}})
    ok, msg = check(metrics, tols)
    return StudyResult(name="coeff-consistency", passed=ok, metrics=metrics,
                       tolerances=tols, table=table, message=msg)
