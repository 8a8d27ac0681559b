"""Study `compressor-reconstruction`: the reconstructed overhung compressor rotor (case files
compressor_original / compressor_reduced, built by `tpjb.validation.calibration.compressor_fit`)
against the published numbers of Armentrout 2022 (Tables 2 and 3, and the 1987 linear study).

Computed from the case files through the project's models:
* rotating weight: `tpjb.nonlinear.rotor.rotor_mass` of the original rotor;
* static bearing loads: gravity statics of `tpjb.linear.rotordynamics.static_loads` (rotor on the
  bearing springs; two supports are statically determinate, so the loads do not depend on the
  stiffness), signed downward as in Table 3 (+770 lbf down, -145 lbf = 145 lbf up). The lever rule
  on two simple (pinned) supports over the element and disk weights
  (`tpjb.reference.analytic_rotor.simple_support_loads`) is reported beside it (second route,
  ``load_*_pinned_lbf``);
* first two undamped critical speeds, original and reduced, with the 1987 bearing stiffnesses
  (450,000 lbf/in impeller end, 350,000 lbf/in coupling end; planar, no gyroscopics, rigid ground:
  `tpjb.linear.rotordynamics.critical_speeds`), and the shifts 1 - f_reduced / f_original.

Targets and tolerances
* weight 625 lbm, tolerance 0.5 lbm: the published figure's last digit (the fit closes it exactly;
  the case files round masses to 0.01 lbm);
* static loads 770 lbf and -145 lbf, tolerance 3 % of each: the source gives them as approximate
  ("about"), and 3 % of each load (3 points of each shift, below) is the reading of "about" used
  here; the fit closes the weight and the impeller-end load exactly;
* first-critical shift 21 %, tolerance 3 percentage points (the source: "about 21 %");
* second-critical shift 27 %, tolerance 3 percentage points: the published value is rounded
  ("about 27 %") to the same precision as the first, and the design-space search
  (`compressor_fit.search`) shows 27 % is physically reachable, so the same reading tolerance is
  meaningful (not a widened one). The search also shows what it costs: the second shift needs a
  long coupling-end overhang (12 in to the coupling centre of mass with an outboard thrust collar)
  and, through the statics, a 15 in impeller overhang; a compact coupling end (7.5 in, 25-40 lbm) gives
  only 8-15 % (table rows of the full study).
Reported, not judged: the third critical, the reduced rotor's statics, and the forward synchronous
criticals with gyroscopics (`synchronous="forward"`; the impeller's I_p/I_d = 1.9 stiffens them), whose
shifts are a few points smaller (about 17 % / 25 %) -- the 1987 "undamped criticals" are taken as the
classical planar ones. The full (non-quick) study adds the trade-off table over coupling overhang and
mass.
"""

from __future__ import annotations

import math
from tpjb.linear.rotordynamics import critical_speeds, static_loads
from tpjb.nonlinear.rotor import rotor_mass
from tpjb.reference import cases
from tpjb.reference.analytic_rotor import simple_support_loads
from tpjb.reference.units import from_si, to_si
from tpjb.validation.calibration import compressor_fit as fc
from tpjb.validation.registry import StudyResult, check, study

TOL_WEIGHT_LBM = 0.5
TOL_LOAD_FRACTION = 0.03
TOL_SHIFT_PCT = 3.0


def stiffness_1987(machine) -> list[float]:
    """The 1987 bearing stiffnesses [N/m] in the machine's bearing order."""
    return [to_si(f"{fc.STIFFNESS_1987_LBF_IN[b.name]} lbf/in", "stiffness") for b in machine.bearings]


def reconstruction_metrics(original, reduced) -> dict:
    """Weight [lbm], static loads [lbf, signed downward], criticals [rpm] and shifts [%] of the
    original and reduced machines (see module docstring)."""
    m0, m1 = original.machine, reduced.machine
    out = {"weight_lbm": from_si(rotor_mass(m0.rotor), "mass", "lb"),
           "weight_reduced_lbm": from_si(rotor_mass(m1.rotor), "mass", "lb")}
    st = static_loads(m0, stiffness_1987(m0))
    pinned = simple_support_loads(m0)
    for b, name in enumerate(st.bearings):
        side = name.split("_")[0]
        out[f"load_{side}_lbf"] = from_si(-st.bearing_loads[b, 1], "force", "lbf")
        out[f"load_{side}_pinned_lbf"] = from_si(-pinned[name], "force", "lbf")
    st1 = static_loads(m1, stiffness_1987(m1))
    for b, name in enumerate(st1.bearings):
        out[f"load_{name.split('_')[0]}_reduced_lbf"] = from_si(-st1.bearing_loads[b, 1], "force", "lbf")
    f0 = critical_speeds(m0, stiffness_1987(m0), n=3, supports=False)
    f1 = critical_speeds(m1, stiffness_1987(m1), n=3, supports=False)
    for i in range(3):
        out[f"critical{i + 1}_original_rpm"] = f0[i] * 30.0 / math.pi
        out[f"critical{i + 1}_reduced_rpm"] = f1[i] * 30.0 / math.pi
    out["shift1_pct"] = 100.0 * (1.0 - f1[0] / f0[0])
    out["shift2_pct"] = 100.0 * (1.0 - f1[1] / f0[1])
    out["shift3_pct"] = 100.0 * (1.0 - f1[2] / f0[2])
    # reported only: forward synchronous criticals with the impeller's gyroscopic stiffening
    g0 = critical_speeds(m0, stiffness_1987(m0), n=2, supports=False, synchronous="forward")
    g1 = critical_speeds(m1, stiffness_1987(m1), n=2, supports=False, synchronous="forward")
    for i in range(2):
        out[f"forward{i + 1}_original_rpm"] = g0[i] * 30.0 / math.pi
        out[f"forward{i + 1}_reduced_rpm"] = g1[i] * 30.0 / math.pi
        out[f"forward_shift{i + 1}_pct"] = 100.0 * (1.0 - g1[i] / g0[i])
    return out


def tradeoff_rows() -> list[dict]:
    """Second-critical shift vs coupling overhang and mass at a 21 % first shift (a slice of
    `compressor_fit.search`, reduced part next to the coupling journal)."""
    rows = []
    for r in fc.search(a_c_values=(7.5, 9.0, 10.5, 12.0), m_c_values=(25.0, 40.0),
                       positions=(0.0,), verbose=False):
        rows.append({k: (float(v) if not isinstance(v, tuple) else [float(x) for x in v])
                     for k, v in r.items()})
    return rows


@study("compressor-reconstruction",
       "Reconstructed overhung compressor: 625 lbm, 770/-145 lbf statics, 21 %/27 % critical shifts")
def compressor_reconstruction(quick: bool = False) -> StudyResult:
    original = cases.load("compressor_original")
    reduced = cases.load("compressor_reduced")
    m = reconstruction_metrics(original, reduced)
    targets = {"weight_lbm": fc.TARGET_WEIGHT_LBM,
               "load_impeller_lbf": fc.TARGET_LOAD_LBF["impeller_end"],
               "load_coupling_lbf": fc.TARGET_LOAD_LBF["coupling_end"],
               "shift1_pct": 100.0 * fc.TARGET_SHIFT[0], "shift2_pct": 100.0 * fc.TARGET_SHIFT[1]}
    tolerances = {"weight_lbm": TOL_WEIGHT_LBM,
                  "load_impeller_lbf": TOL_LOAD_FRACTION * abs(targets["load_impeller_lbf"]),
                  "load_coupling_lbf": TOL_LOAD_FRACTION * abs(targets["load_coupling_lbf"]),
                  "shift1_pct": TOL_SHIFT_PCT, "shift2_pct": TOL_SHIFT_PCT}
    # the committed files must be what the fit's layout generates (no hand edits drifting away)
    fitted = fc.evaluate(fc.FITTED)
    m["case_vs_fit_shift2_pct"] = 100.0 * fitted["shift2"] - m["shift2_pct"]
    tolerances["case_vs_fit_shift2_pct"] = 1e-6       # identical model: round-off only
    m["pinned_vs_spring_statics_lbf"] = max(abs(m["load_impeller_pinned_lbf"] - m["load_impeller_lbf"]),
                                            abs(m["load_coupling_pinned_lbf"] - m["load_coupling_lbf"]))
    tolerances["pinned_vs_spring_statics_lbf"] = 1e-6  # determinate supports: same loads to round-off
    table = [{"quantity": k, "value": v, "target": targets.get(k), "tolerance": tolerances.get(k)}
             for k, v in m.items()]
    if not quick:
        table += tradeoff_rows()
    passed, msg = check(m, tolerances, targets)
    layout = fc.FITTED
    msg += (f"; layout: coupling overhang {layout.a_c} in ({layout.m_c} lbm + thrust collar "
            f"{layout.thrust_collar_mass} lbm), impeller overhang {layout.a_i} in ({layout.m_i} lbm), "
            f"{layout.reduced_length} of {layout.body_length:.2f} in of the body at 2.8 in")
    return StudyResult(name="compressor-reconstruction", passed=passed, metrics=m,
                       tolerances=tolerances, targets=targets, table=table, message=msg)


__all__ = ["compressor_reconstruction", "reconstruction_metrics", "stiffness_1987"]
