"""Study `coeff-tilting-pad`: symmetry properties of a 4-pad load-between-pad bearing, centred pivots.

* ``kxx_kyy_zero_load``: |Kxx - Kyy| / Kxx at zero load (synchronous). Four identical pads 90 deg
  apart make the bearing invariant under a quarter turn, so K(omega) is isotropic at zero load;
  the bound is finite-difference noise: 1e-6. Both for the Table-1 (Hertz) pivots and rigid ones.
* ``cross_k_rigid`` and ``cross_c_rigid``: max(|Kxy|, |Kyx|) / min(Kxx, Kyy) and the same for C at
  synchronous whirl with rigid pivots under the Table-1 static load (1000 lbf down): tilting pads
  on centred pivots carry no moment, so the cross-coupling is small; bound 1 %, the tight end of the
  usual engineering statement that centred-pivot tilting pads are free of destabilising
  cross-coupling to within a few per cent of the direct terms (measured 0.1-0.4 %).
* ``cross_k_rigid_zero_load``: the same at zero load (1 %).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tpjb.linear import coefficients as co
from tpjb.nonlinear.bearing import Pivot
from tpjb.reference import cases
from tpjb.validation.registry import StudyResult, check, study

ISO_TOL = 1e-6
CROSS_TOL = 0.01


def _cross(m):
    return float(max(abs(m[0, 1]), abs(m[1, 0])) / min(m[0, 0], m[1, 1]))


@study("coeff-tilting-pad", "4-pad LBP centred pivots: Kxx = Kyy at zero load, cross terms < 1 %")
def run(quick: bool = False) -> StudyResult:
    case = cases.load("table1_bearing")
    b = case.bearing()
    rigid = dataclasses.replace(b, pivot=Pivot(kind="rigid"))
    speed = case.operating.speed
    load = case.operating.static_loads["example"]
    metrics, table = {}, []
    for label, bb in (("hertz", b), ("rigid", rigid)):
        r0 = co.bearing_coefficients(bb, speed, (0.0, 0.0)).reduced
        metrics[f"kxx_kyy_zero_load_{label}"] = abs(r0.K[0, 0] - r0.K[1, 1]) / r0.K[0, 0]
        table.append({"pivots": label, "load_N": 0.0, **r0.as_dict()})
        if label == "rigid":
            metrics["cross_k_rigid_zero_load"] = _cross(r0.K)
            metrics["cross_c_rigid_zero_load"] = _cross(r0.C)
    r1 = co.bearing_coefficients(rigid, speed, load).reduced
    metrics["cross_k_rigid"] = _cross(r1.K)
    metrics["cross_c_rigid"] = _cross(r1.C)
    table.append({"pivots": "rigid", "load_N": float(np.hypot(*load)), **r1.as_dict()})
    tols = {k: (ISO_TOL if k.startswith("kxx_kyy") else CROSS_TOL) for k in metrics}
    ok, msg = check(metrics, tols)
    return StudyResult(name="coeff-tilting-pad", passed=ok, metrics=metrics,
                       tolerances=tols, table=table, message=msg)
