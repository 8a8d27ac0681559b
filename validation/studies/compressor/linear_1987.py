"""Study `compressor-linear-1987`: the 1987 linear comparison of Armentrout 2022 -- bearing dynamic
loads vs speed of the original (5.5 in) and reduced (2.8 in) shafts with 4.5 oz in of unbalance at the
impeller and constant bearing stiffnesses (450,000 lbf/in impeller end, 350,000 lbf/in coupling end,
no bearing damping, as in the case files), rotor + rigid housings + casing (50,000 lbm on
5.0e6 lbf/in and 1000 lbf s/in at each end), 0.5 % modal damping of the free-free rotor.

Model: `tpjb.linear.statespace.unbalance_response` (python-control `control.ss` model at each speed,
evaluated at j Omega), bearing dynamic load F_b = K_b R_b, R_b the journal motion relative to the
bearing housing; reported as the semi-major axis of the load ellipse (peak load) [lbf].

Reported (no published values to judge them by; the paper states only that the loads were compared):
peak dynamic load at 6300 rpm at each bearing for both shafts and its change (reduced / original - 1)
in %, and the speeds of the response peaks.

Judged checks (independent routes):
* python-control route vs the direct complex solve of the same equations at 6300 rpm: relative
  difference <= 1e-6 (round-off of two linear solves of a well-conditioned system);
* quasi-static limit: at 60 rpm (0.025 of the first critical, so inertia and casing effects are
  (60/2400)^2 ~ 6e-4 of the load) the bearing loads must follow the lever rule of the unbalance
  force m e Omega^2 on the two supports, F_i = F (z_u - z_c)/(z_i - z_c), F_c = F - F_i, within 1 %
  (bounds the 6e-4 inertia term with margin);
* the sum of the two 6300-rpm changes is finite (the response exists: no critical exactly at 6300).
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.linear.statespace import unbalance_response
from tpjb.reference import cases
from tpjb.reference.units import from_si
from tpjb.validation.registry import StudyResult, check, study

RATED_RPM = 6300.0
TOL_ROUTES = 1e-6
TOL_LEVER = 0.01
QUASI_STATIC_RPM = 60.0


def rpm(values) -> np.ndarray:
    return np.asarray(values, dtype=float) * math.pi / 30.0


def response(case, speeds_rpm, method: str = "direct"):
    """UnbalanceResponse of `case` with its 1987 unbalance at `speeds_rpm`."""
    ub = case.unbalance("linear_1987").unbalance()
    return unbalance_response(case.machine, [ub], rpm(speeds_rpm), method=method)


def lever_rule_error(case) -> float:
    """Max relative error of the quasi-static bearing loads against the lever rule (see docstring)."""
    mach = case.machine
    ub = case.unbalance("linear_1987").unbalance()
    res = unbalance_response(mach, [ub], rpm([QUASI_STATIC_RPM]))
    z = mach.rotor.station_z
    zb = {b.name: z[b.station] for b in mach.bearings}
    force = ub.amount * rpm(QUASI_STATIC_RPM) ** 2
    zu = z[ub.station]
    expected = {"impeller_end": force * (zu - zb["coupling_end"]) / (zb["impeller_end"] - zb["coupling_end"])}
    expected["coupling_end"] = force - expected["impeller_end"]
    return max(abs(res.load_amplitude(name)[0] / abs(expected[name]) - 1.0) for name in expected)


@study("compressor-linear-1987",
       "1987 linear study: bearing dynamic loads vs speed, original vs reduced shaft, 4.5 oz in")
def compressor_linear_1987(quick: bool = False) -> StudyResult:
    step = 250.0 if quick else 25.0
    speeds = np.union1d(np.arange(500.0, 7000.0 + 0.5 * step, step), [RATED_RPM])
    original = cases.load("compressor_original")
    reduced = cases.load("compressor_reduced")
    metrics, tolerances, table = {}, {}, []
    i_rated = int(np.argmin(np.abs(speeds - RATED_RPM)))
    loads = {}
    for label, case in (("original", original), ("reduced", reduced)):
        res = response(case, speeds)
        for name in res.bearings:
            amp = from_si(1.0, "force", "lbf") * res.load_amplitude(name)
            loads[(label, name)] = amp
            side = name.split("_")[0]
            metrics[f"load_{side}_{label}_6300_lbf"] = float(amp[i_rated])
            metrics[f"peak_{side}_{label}_rpm"] = float(speeds[int(np.argmax(amp))])
        ctrl = response(case, [RATED_RPM], method="control")
        metrics[f"routes_{label}_rel"] = float(np.max(np.abs(ctrl.load[0] - res.load[i_rated]))
                                               / np.max(np.abs(res.load[i_rated])))
        tolerances[f"routes_{label}_rel"] = TOL_ROUTES
        metrics[f"lever_rule_{label}_rel"] = lever_rule_error(case)
        tolerances[f"lever_rule_{label}_rel"] = TOL_LEVER
    for side in ("impeller", "coupling"):
        o, r = metrics[f"load_{side}_original_6300_lbf"], metrics[f"load_{side}_reduced_6300_lbf"]
        metrics[f"change_{side}_6300_pct"] = 100.0 * (r / o - 1.0)
    for i, s in enumerate(speeds):
        table.append({"speed_rpm": float(s), **{f"{lab}_{name}_lbf": float(loads[(lab, name)][i])
                                                 for lab, name in loads}})
    passed, msg = check(metrics, tolerances)
    finite = all(math.isfinite(metrics[f"change_{s}_6300_pct"]) for s in ("impeller", "coupling"))
    passed = passed and finite
    msg += (f"; at 6300 rpm the reduced shaft changes the dynamic load by "
            f"{metrics['change_impeller_6300_pct']:+.1f} % (impeller end) and "
            f"{metrics['change_coupling_6300_pct']:+.1f} % (coupling end)")
    return StudyResult(name="compressor-linear-1987", passed=passed, metrics=metrics,
                       tolerances=tolerances, table=table, message=msg)


__all__ = ["compressor_linear_1987", "response", "lever_rule_error"]
