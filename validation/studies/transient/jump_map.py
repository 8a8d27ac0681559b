"""Study `jump-map`: where the model jumps. Branches of synchronous periodic orbits continued in
speed (and unbalance), their folds and stability, the hysteresis loop of slow ramps around a
fold, and the direction of the bending (stiffening or softening) explained from the backbone.

Question (issue 18, item 5). Armentrout 2022 says the compressor's response under high unbalance
stiffens "until a point of multiple solutions" and then jumps. A ramp only hints at that; a jump
is a fold of the branch of periodic orbits (`tpjb.nonlinear.continuation`: a real Floquet
multiplier through +1 where the speed component of the tangent changes sign).

Full run:
* the three compressor configurations (original rotor and bearings, reduced rotor on the original
  bearings, reduced rotor on the alternate bearings) at 5, 10, 15, 20 oz in at the impeller,
  500 -> 6930 rpm (`BRANCHES`): status (a branch of the original bearings stops where its orbit
  brings the journal onto a dry coupling-end pad, as the startups do), folds, the speed and size
  of every bearing's response peak, and the peak speed against unbalance (falling: the response
  bends to lower speed, softening; rising: stiffening);
* the Table-1 bearing under a rotating load that grows as the speed squared (1000 lbf at 3600
  rpm), 3000 -> 5400 rpm;
* the jump case (`JUMP_CASE`, the constants' comment says how it was found): the original
  machine in the unbalance at JUMP_SPEED_RPM, 10 -> 50 oz in, from the linear orbit: the
  small-orbit branch ends at a fold u* (the unbalance at which the machine first has more than
  one orbit at that speed); the fold map: the same at FOLD_MAP_SPEEDS (fold unbalance against
  speed); the loop in speed at u* (`hysteresis`): run-downs at `RAMP_RATES` from above the fold
  speed jump up near it, their jump speeds against the rate extrapolated to zero rate by the
  slow-passage law of a fold, jump = fold + c rate^(2/3) + O(rate) (`jump_map_runs.fold_from_ramps`,
  checked on the Duffing reference in tests/reference/test_duffing_ramp.py; on a smooth part of a
  branch the lag is first order in the rate, `startup-vs-linear`, but not at a fold) and
  compared with the fold speed: judged within 1 % (issue 18, item 4); one run-up from
  RUN_UP_FROM_RPM shows the other, large orbit at the same speeds;
* why it bends that way: study `backbone` (first-harmonic K_eff of each bearing against orbit
  size, split into film and pivot parts, with the pivots' unloaded fraction for the separation
  part); this study does not recompute it (a study does not import another study).
* refinement near the jump case's fold (REFINE_AT): the orbit there with the integrator tolerance halved
  and with the film cells doubled (`orbit_refinement`): its half peak-to-peak changes by less
  than 1 % (judged).

Quick run (the main job, about 30 s): the Duffing reference (folds against harmonic balance,
judged within twice the balance's own error order, `Duffing.harmonic_balance_error`) and the first
three points of a compressor branch (alternate, 20 oz in, from 2000 rpm towards 2400 rpm; judged:
all three converge: none lost, the branch not stopped).

Outputs: one branch file per branch in `output_dir` (resumed by a rerun), the table (one row per
branch), metrics, and the figures of `tpjb.validation.plots.jump_map`.
"""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field

import numpy as np

from tpjb.reference.units import MIL, OZ_IN, RPM
from tpjb.validation.registry import StudyResult, check, study
from tpjb.validation.studies.transient.jump_map_runs import (BranchJob, branch_summary,
                                                             fold_from_ramps, ramp,
                                                             ramp_departure, run_branches)

CONFIGURATIONS = {"original": "compressor_original", "reduced": "compressor_reduced",
                  "alternate": "compressor_alternate"}
UNBALANCES_OZIN = (5.0, 10.0, 15.0, 20.0)
SPEED_RANGE_RPM = (500.0, 6930.0)
TABLE1 = BranchJob("table1_1000lbf", "table1_bearing", 1000.0, 3000.0, 5400.0, problem="bearing")
# the jump case: more unbalance on the original machine (its calibrated, frozen case). Searched
# (default branch settings, `tpjb branch` / `tpjb startup`, reported in README): the alternate
# configuration at 60 / 80 oz in stiffens steeply without a fold; the original in speed at 30 oz in
# peaks at about 3670 rpm (1.1 C_b impeller end) without a fold, at 35 and 40 oz in its branch
# from the low end climbs past 1.5 C_b on a stiffening large-orbit branch (at 40 oz in a run-up
# follows it until a pad wipes at 4779 rpm), while a run-down at 40 oz in stays on a small orbit
# and jumps up near 4200 rpm: two stable orbits at one speed. The branch in the unbalance at
# JUMP_SPEED_RPM follows the small orbit from 10 oz in and folds where it ends.
JUMP_CASE = "compressor_original"
JUMP_SPEED_RPM = 4300.0
JUMP_UNBALANCE_OZIN = (10.0, 50.0)
# the ramps at the fold's unbalance: run-downs from +RAMP_SPAN_RPM above the fold speed to
# -RAMP_SPAN_RPM below it (they jump up near the fold), one run-up from RUN_UP_FROM_RPM (the
# large-orbit branch, as a startup reaches it) to +RAMP_SPAN_RPM
RAMP_SPAN_RPM = 250.0
RUN_UP_FROM_RPM = 3000.0
# a run-down has jumped once its first bearing's orbit exceeds DEPARTURE x the orbit at the fold
# (`jump_map_runs.ramp_departure`): well past the fold's bottleneck, well below the large orbit
# (about twice the fold's at the jump case)
DEPARTURE = 1.5
FOLD_MAP_SPEEDS = (4500.0, 4700.0)
# points per branch in the unbalance: the fold at 4300 rpm is point 47 of the branch from 10 oz in (measured);
# a few dozen more follow the unstable orbits beyond it, where pads reach their tilt stops and the
# steps shrink
JUMP_POINTS = 80
RAMP_RATES = (100.0, 50.0, 25.0)         # rpm/s: halved twice, for fold_from_ramps' error estimate
# the quick branch: its first three points (the start on the linear orbit and two pseudo-arclength
# steps, about 8 s of CPU each), enough to show the continuation advancing on the 64-state machine
QUICK = BranchJob("quick_alternate_20ozin", "compressor_alternate", 20.0, 2000.0, 2400.0,
                  max_points=3)
DUFFING = (0.02, 0.05, 0.08)             # zeta, gamma, F of the reference (tests/nonlinear)


def speed_jobs() -> list[BranchJob]:
    jobs = [BranchJob(f"{name}_{u:g}ozin", case, u, *SPEED_RANGE_RPM)
            for name, case in CONFIGURATIONS.items() for u in UNBALANCES_OZIN]
    return jobs + [TABLE1]


def jump_jobs() -> list[BranchJob]:
    return [BranchJob(f"jump_original_{JUMP_SPEED_RPM:.0f}rpm", JUMP_CASE, 0.0,
                      *JUMP_UNBALANCE_OZIN, parameter="unbalance", speed_rpm=JUMP_SPEED_RPM,
                      max_points=JUMP_POINTS)]


def fold_map_jobs() -> list[BranchJob]:
    return [BranchJob(f"foldmap_original_{w:.0f}rpm", JUMP_CASE, 0.0, *JUMP_UNBALANCE_OZIN,
                      parameter="unbalance", speed_rpm=w, max_points=JUMP_POINTS)
            for w in FOLD_MAP_SPEEDS]


@dataclass
class JumpMapData:
    """What the figures draw: branches {label: BranchResult}, failed {label: reason}, ramps
    {label: MachineResult}, duffing (continuation of the reference), fold_map rows."""

    branches: dict = field(default_factory=dict)
    failed: dict = field(default_factory=dict)
    ramps: dict = field(default_factory=dict)
    duffing: object = None
    fold_map: list = field(default_factory=list)
    jump_label: str = ""


# ---- parts ---------------------------------------------------------------------------------------
def duffing_folds():
    """The Duffing reference continued in frequency (scipy flow): (continuation, [(w, A) HB folds])."""
    from tpjb.nonlinear.continuation import Settings, continue_branch
    from tpjb.reference.duffing import Duffing, DuffingFlow

    d = Duffing(*DUFFING)
    c = continue_branch(DuffingFlow(d), d.linear_state(0.95), 0.95, 1.15,
                        Settings(ds=0.05, ds_max=0.3, max_points=300, parameter_scale=0.1))
    return d, c


def _row(label: str, result) -> dict:
    s = branch_summary(result)
    speed = result.metadata["parameter"] == "speed"
    conv = (lambda v: v / RPM) if speed else (lambda v: v / OZ_IN)
    names = result.metadata["bearings"]
    C = result.metadata["clearances_m"]
    row = {"branch": label, "parameter": result.metadata["parameter"], "status": s["status"],
           "points": s["points"], "reached": conv(s["reached"]),
           "folds": "; ".join(f"{conv(f['p']):.1f} ({f['direction']})" for f in s["folds"]) or
           "none", "unstable_points": s["unstable_points"], "neutral_states": s["neutral_max"],
           "multiplier_abs_max": s["multiplier_abs_max"]}
    for b, n in enumerate(names):
        row[f"{n}_peak_at"] = conv(s["peak_p"][b])
        row[f"{n}_peak_half_pp_mil"] = s["peak_half_pp"][b] / MIL
        row[f"{n}_peak_half_pp_over_C"] = s["peak_half_pp"][b] / C[b]
        row[f"{n}_unloaded_max"] = s["unloaded_max"][b]
    row["message"] = s["message"]
    return row


def hysteresis(data: JumpMapData, folder: str, label: str, metrics: dict, table: list) -> None:
    """The jump case's loop in speed at the unbalance u* of its fold in the unbalance at
    JUMP_SPEED_RPM: on the small-orbit branch the fold (u*, w*) is where that branch ends, so at u*
    the small orbits exist down to w* and a slow run-down jumps up there. Run-downs from
    w* + RAMP_SPAN_RPM to w* - RAMP_SPAN_RPM at RAMP_RATES: their jump speeds, extrapolated to zero
    rate (`fold_from_ramps`), against w*. One run-up from RUN_UP_FROM_RPM at the fastest rate shows
    the other stable orbit over the same speeds (or where it ends)."""
    br = data.branches[label]
    ups = [f for f in br.folds() if f["direction"] == "max"]
    if not ups:
        return
    u = ups[0]["p"] / OZ_IN
    level = DEPARTURE * float(br.measures["half_pp"][ups[0]["index"], 0])
    w_fold = float(br.metadata["identity"]["speed_rad_s"]) / RPM
    hi, lo = w_fold + RAMP_SPAN_RPM, w_fold - RAMP_SPAN_RPM
    metrics["hysteresis_unbalance_ozin"] = u
    jumps = []
    for rate in RAMP_RATES:
        r = ramp(JUMP_CASE, u, hi, lo, rate, folder)
        data.ramps[f"run-down {rate:g} rpm/s"] = r
        sp = ramp_departure(r, 0, level) / RPM
        jumps.append(sp)
        metrics[f"hysteresis_down_jump_{rate:g}rpm_s_rpm"] = sp
        table.append({"branch": f"run-down {rate:g} rpm/s at {u:.2f} oz in", "parameter": "speed",
                      "status": r.status, "points": int(r.rev_time.size),
                      "reached": float(r.speed[-1] / RPM),
                      "folds": f"jump at {sp:.1f} rpm" if math.isfinite(sp) else "no jump"})
    up = ramp(JUMP_CASE, u, RUN_UP_FROM_RPM, hi, RAMP_RATES[0], folder)
    data.ramps[f"run-up {RAMP_RATES[0]:g} rpm/s"] = up
    table.append({"branch": f"run-up {RAMP_RATES[0]:g} rpm/s at {u:.2f} oz in",
                  "parameter": "speed", "status": up.status, "points": int(up.rev_time.size),
                  "reached": float(up.speed[-1] / RPM), "message": up.message})
    zero, err = fold_from_ramps(RAMP_RATES, jumps)
    metrics["hysteresis_down_jump_extrapolated_rpm"] = zero
    metrics["hysteresis_down_extrapolation_error_rpm"] = err              # reported
    metrics["hysteresis_down_fold_rpm"] = w_fold
    metrics["hysteresis_down_error"] = abs(zero - w_fold) / w_fold
    metrics["hysteresis_up_reached_rpm"] = float(up.speed[-1] / RPM)     # reported


# where along the stable side of the fold the orbit is refined: at the branch point nearest
# REFINE_AT x the fold's parameter. Not next to the fold itself: there the orbit's sensitivity to the
# parameter is unbounded, and a refinement that moves the fold by a hair can leave that point with no
# orbit at all (measured: the film cells doubled at the point before the 42.13 oz in fold, Newton
# finds none; halving the tolerance moves the orbit by 0.06 %)
REFINE_AT = 0.95


def orbit_refinement(result, fold_index: int) -> dict:
    """The orbit at the branch point nearest REFINE_AT x the fold's parameter on its stable side,
    shot again with the integrator tolerance halved and with the film cells doubled: relative
    change of every bearing's half_pp (NaN when Newton finds no orbit)."""
    from tpjb.linear.statespace import unbalance_at
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.orbit_problems import MachineOrbits
    from tpjb.nonlinear.periodic import shoot
    from tpjb.validation.pipeline.machine_runs import MACHINE_TOLERANCE, machine_case

    ident = result.metadata["identity"]
    target = REFINE_AT * float(result.p[fold_index])
    i = int(np.argmin(np.abs(result.p[:fold_index] - target))) if fold_index > 0 else 0
    if result.metadata["parameter"] == "speed":
        w, amount, top = float(result.p[i]), ident["unbalance_kg_m"], float(ident["end"])
    else:                                   # a branch in the unbalance at one speed
        w, amount = float(ident["speed_rad_s"]), float(result.p[i])
        top = w
    mach = machine_case(ident["case"]).machine
    unb = unbalance_at(mach, ident["station"], amount, ident["phase_rad"])
    base = result.measures["half_pp"][i]
    out = {}
    for tag, tol, cells in (("halved_tolerance", MACHINE_TOLERANCE.halved(), None),
                            ("doubled_cells", MACHINE_TOLERANCE, 2 * mach.bearings[0].bearing.cells
                             if mach.bearings[0].bearing.cells else 80)):
        ms = MachineSystem(mach, top, (unb,), cells=cells, cutoff=ident["cutoff_factor"] * top)
        pr = MachineOrbits(ms, "speed", tol)
        pr.set_template(result.x0[i])
        o = shoot(pr, pr.reduce(result.x0[i]), w, tol=1e-5, max_iter=12)
        m = pr.measures(o.x0, w) if o.converged else {"half_pp": np.full(base.shape, np.nan)}
        out[tag] = float(np.max(np.abs(m["half_pp"] - base) / base))
    return out


# ---- the study ---------------------------------------------------------------------------------
def jump_map(quick: bool = False, output_dir: str | None = None, jobs: int = 1):
    folder = os.path.join(output_dir or tempfile.mkdtemp(prefix="tpjb-jump-map-"), "jump_map")
    data = JumpMapData()
    metrics, tolerances, table = {}, {}, []
    d, c = duffing_folds()
    data.duffing = c
    folds = sorted(pt.p for pt in c.points if pt.kind == "fold")
    for (w_hb, A_hb), w, tag in zip(d.harmonic_balance_folds(), folds, ("lower", "upper")):
        metrics[f"duffing_fold_{tag}_error"] = abs(w - w_hb) / w_hb
        tolerances[f"duffing_fold_{tag}_error"] = 2.0 * d.harmonic_balance_error(A_hb)
    metrics["duffing_folds"] = float(len(folds))
    tolerances["duffing_folds"] = 0.0
    metrics_targets = {"duffing_folds": 2.0}
    all_jobs = [QUICK] if quick else speed_jobs() + jump_jobs() + fold_map_jobs()
    results = run_branches(all_jobs, folder, jobs)
    for label, r in results.items():
        if isinstance(r, str):
            data.failed[label] = r
            table.append({"branch": label, "status": "cannot start", "message": r})
        else:
            data.branches[label] = r
            table.append(_row(label, r))
    if quick:
        r = data.branches.get(QUICK.label)
        ok = r is not None and not isinstance(r, str) and r.status != "stopped"
        metrics["quick_branch_points"] = float(r.p.size) if ok else 0.0
        tolerances["quick_branch_points"] = 0.0
        metrics_targets["quick_branch_points"] = float(QUICK.max_points)
        if ok:
            metrics["quick_branch_reached_rpm"] = float(r.p[-1] / RPM)        # reported
    else:
        _full_metrics(data, folder, metrics, tolerances, table)
    passed, msg = check(metrics, tolerances, metrics_targets)
    return data, StudyResult("jump-map", passed, metrics=metrics, tolerances=tolerances,
                             targets=metrics_targets, table=table, data=data, message=msg)


def _full_metrics(data: JumpMapData, folder: str, metrics: dict, tolerances: dict,
                  table: list) -> None:
    for name in CONFIGURATIONS:
        peaks = []
        for u in UNBALANCES_OZIN:
            r = data.branches.get(f"{name}_{u:g}ozin")
            peaks.append(r.p[np.argmax(r.measures["half_pp"][:, 0])] / RPM
                         if r is not None and r.status == "finished" else math.nan)
            metrics[f"{name}_{u:g}ozin_folds"] = float(len(r.folds())) if r is not None else math.nan
        metrics[f"{name}_impeller_peak_rpm_5ozin"] = peaks[0]
        metrics[f"{name}_impeller_peak_rpm_20ozin"] = peaks[-1]
    jumps = [lab for lab in (j.label for j in jump_jobs())
             if lab in data.branches and data.branches[lab].folds()]
    metrics["jump_case_folds"] = float(len(jumps))
    if jumps:
        data.jump_label = jumps[0]
        br = data.branches[jumps[0]]
        for k, f in enumerate(br.folds()):
            metrics[f"jump_fold_{k}_ozin"] = f["p"] / OZ_IN
        hysteresis(data, folder, jumps[0], metrics, table)
        if "hysteresis_down_error" in metrics:
            tolerances["hysteresis_down_error"] = 0.01
        upper = [f["index"] for f in br.folds() if f["direction"] == "max"]
        if upper:
            ref = orbit_refinement(br, upper[0])
            for k, v in ref.items():
                metrics[f"refinement_{k}"] = v
                tolerances[f"refinement_{k}"] = 0.01
    for label in (j.label for j in jump_jobs() + fold_map_jobs()):
        r = data.branches.get(label)
        if r is None:
            continue
        w = r.metadata["identity"]["speed_rad_s"]
        for f in r.folds():
            data.fold_map.append({"speed_rpm": w / RPM, "unbalance_ozin": f["p"] / OZ_IN,
                                  "direction": f["direction"]})


def _figures(result, directory) -> list:
    from tpjb.validation.plots.jump_map import jump_map_figures

    return jump_map_figures(result.data, directory)


@study("jump-map", "Branches of periodic orbits of the compressor and Table-1 cases: folds, "
       "stability, the hysteresis loop of slow ramps at a fold, and the direction of bending",
       plot=_figures)
def run(quick: bool = False, output_dir: str | None = None, jobs: int = 1) -> StudyResult:
    _, result = jump_map(quick, output_dir, jobs)
    return result
