"""The computations of study `jump-map` (registers nothing): branch jobs, their summaries, the
ramps of the hysteresis loop and their jumps.

    BranchJob(label, case, unbalance_ozin, start, end, parameter="speed", speed_rpm=None,
              problem="machine", max_points=400)
        start, end: the range, in rpm for a branch in speed, in oz in for one in unbalance
    run_branches(jobs, folder, n_jobs) -> {label: BranchResult}   (files in folder: resumable)
    branch_summary(result) -> dict        status, folds, peaks per bearing, neutral, unloaded
    ramp(case, unbalance_ozin, start_rpm, end_rpm, rate_rpm_s, folder) -> MachineResult
        a run-up or run-down, kept in folder (resumed)
    ramp_departure(result, bearing, level) -> speed [rad/s] or NaN
        where a ramp's per-revolution half peak-to-peak first exceeds `level` (interpolated)
    fold_from_ramps(rates, jump_speeds) -> (fold estimate, error estimate)
        the zero-rate limit of ramp jump speeds under the slow-passage law (below)

A branch job writes `<folder>/<label>.npz` after every point (`pipeline.branch_runs`): an
interrupted study resumes every branch where it stopped, and a finished one is read back.
"""

from __future__ import annotations

import math
import os
from dataclasses import asdict, dataclass

import numpy as np

from tpjb.reference.units import LBF, OZ_IN, RPM


@dataclass(frozen=True)
class BranchJob:
    """One branch of the study (module docstring). problem "machine": `unbalance_ozin` at the
    impeller (for a branch in speed); "bearing": a rotating load growing as the speed squared,
    `unbalance_ozin` read as the load in lbf at the case's speed."""

    label: str
    case: str
    unbalance_ozin: float
    start: float
    end: float
    parameter: str = "speed"
    speed_rpm: float | None = None
    problem: str = "machine"
    max_points: int = 400

    def path(self, folder: str) -> str:
        return os.path.join(folder, f"{self.label}.npz")


def _run_one(job: BranchJob, folder: str) -> str:
    """Run (or resume, or read) one branch job; returns its file. A branch that cannot start
    leaves no file (the caller reports it)."""
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.nonlinear.integrate import Tolerance
    from tpjb.validation.pipeline import branch_runs
    from tpjb.validation.pipeline.machine_runs import MACHINE_TOLERANCE

    path = job.path(folder)
    try:
        if job.problem == "machine":
            if job.parameter == "speed":
                a, lo, hi, w = job.unbalance_ozin * OZ_IN, job.start * RPM, job.end * RPM, None
            else:
                a, lo, hi, w = (job.end * OZ_IN, job.start * OZ_IN, job.end * OZ_IN,
                                job.speed_rpm * RPM)
            settings = branch_runs.default_settings(lo, hi, MACHINE_TOLERANCE,
                                                    max_points=job.max_points)
            branch_runs.machine_branch(job.case, a, lo, hi, parameter=job.parameter, speed=w,
                                       settings=settings, checkpoint=path, resume=True)
        else:
            from tpjb.reference import cases

            w_case = float(cases.load(job.case).operating.speed)
            tol = Tolerance(rtol=1e-5)
            a = job.unbalance_ozin * LBF / w_case**2
            lo, hi = job.start * RPM, job.end * RPM
            settings = branch_runs.default_settings(lo, hi, tol, max_points=job.max_points)
            branch_runs.bearing_branch(job.case, a, lo, hi, settings=settings, tolerance=tol,
                                       checkpoint=path, resume=True)
    except SimulationError as exc:
        if not os.path.isfile(path):
            with open(path[:-4] + ".failed.txt", "w", encoding="utf-8") as fh:
                fh.write(str(exc) + "\n")
    return path


def _job_worker(args) -> str:
    job, folder = args
    return _run_one(BranchJob(**job), folder)


def run_branches(jobs, folder: str, n_jobs: int | None = 1) -> dict:
    """{label: BranchResult or the reason text} of every job, run in n_jobs processes
    (`sweep.engine.local_pool`, single-threaded workers) or in this one; n_jobs None: the cores
    this process may use (`pipeline.jobs.default_jobs`, as `tpjb validate` without --jobs)."""
    from tpjb.nonlinear.branch_results import BranchResult
    from tpjb.validation.pipeline.jobs import default_jobs

    os.makedirs(folder, exist_ok=True)
    jobs = list(jobs)
    n_jobs = max(1, default_jobs() if n_jobs is None else int(n_jobs))
    if n_jobs > 1 and len(jobs) > 1:
        from tpjb.validation.sweep.engine import local_pool

        with local_pool(min(n_jobs, len(jobs))) as pool:
            list(pool.map(_job_worker, [(asdict(j), folder) for j in jobs]))
    else:
        for j in jobs:
            _run_one(j, folder)
    out = {}
    for j in jobs:
        p = j.path(folder)
        if os.path.isfile(p):
            out[j.label] = BranchResult.load(p)
        else:
            failed = p[:-4] + ".failed.txt"
            out[j.label] = open(failed, encoding="utf-8").read().strip() \
                if os.path.isfile(failed) else "no result"
    return out


def branch_summary(result) -> dict:
    """Status, folds and the peak of every bearing's response along a branch (plain types):
    status, message, points, reached (the last parameter), folds [{p, direction, half_pp per
    bearing}], peak_p / peak_half_pp per bearing (largest half_pp on the branch), unstable
    points, largest neutral count (dry pads), largest unloaded fraction per bearing, largest
    |Floquet multiplier| on the branch (multiplier_abs_max)."""
    half = result.measures["half_pp"]
    out = {"status": result.status, "message": result.message, "points": int(result.p.size),
           "reached": float(result.p[-1]), "unstable_points": int(np.sum(result.stable == 0)),
           "neutral_max": int(result.neutral.max()),
           "losses": sorted(set(result.metadata.get("losses", [])) - {"stable"})}
    out["folds"] = [{"p": f["p"], "direction": f["direction"],
                     "half_pp": half[f["index"]].tolist()} for f in result.folds()]
    i = np.argmax(half, axis=0)
    out["peak_p"] = [float(result.p[k]) for k in i]
    out["peak_half_pp"] = [float(half[k, b]) for b, k in enumerate(i)]
    out["unloaded_max"] = result.measures["unloaded"].max(axis=0).tolist()
    # how near the branch comes to losing stability (1: on the unit circle; a fold crosses at +1)
    mu = np.abs(result.multipliers_re + 1j * result.multipliers_im)
    out["multiplier_abs_max"] = float(np.nanmax(mu)) if np.isfinite(mu).any() else float("nan")
    return out


def ramp_departure(result, bearing: int, level: float) -> float:
    """Speed [rad/s] at which a ramp's half peak-to-peak response (`results.speed_response`)
    first rises above `level` [m], linearly interpolated between the two revolutions; NaN if it
    never does. Near a fold the jump is not one revolution's step (the orbit leaves the fold's
    bottleneck slowly), so a ramp's jump is read as this crossing of a level past the fold orbit."""
    from tpjb.nonlinear.results import speed_response

    s = speed_response(result, bearing)
    h, sp = s["half_pp"], s["speed"]
    above = np.flatnonzero(h > level)
    if above.size == 0 or above[0] == 0:
        return math.nan
    i = int(above[0])
    f = (level - h[i - 1]) / (h[i] - h[i - 1])
    return float(sp[i - 1] + f * (sp[i] - sp[i - 1]))


def ramp(case: str, unbalance_ozin: float, start_rpm: float, end_rpm: float, rate_rpm_s: float,
         folder: str):
    """A startup ramp (up or down) of the study, kept as `<folder>/ramp_<...>.npz` (resumed)."""
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.nonlinear.results import MachineResult
    from tpjb.validation.pipeline.machine_runs import startup_run

    path = os.path.join(folder, f"ramp_{case}_{unbalance_ozin:g}ozin_{start_rpm:.0f}_"
                                f"{end_rpm:.0f}_{rate_rpm_s:g}.npz")
    if os.path.isfile(path):
        r = MachineResult.load(path)
        if r.status == "finished":
            return r
    try:
        r = startup_run(case, unbalance_ozin * OZ_IN, start_rpm * RPM, end_rpm * RPM,
                        rate_rpm_s * RPM, checkpoint=path, resume=True)
    except SimulationError as exc:
        r = exc.partial
    r.save(path)
    return r


# The lag of a slow ramp's jump behind the fold it jumps at: a saddle-node passed at a slow rate r
# is left only after a delay in the parameter of order r^(2/3) (the state must drift through the
# fold's bottleneck, whose width and passage time scale as r^(1/3) and r^(-1/3): Haberman, SIAM J.
# Appl. Math. 37 (1979) 69), plus the transit to the other branch, of order r. So
# jump(r) = fold + c r^(2/3) + O(r), not a lag linear in r as on a smooth part of a branch.
SLOW_PASSAGE_EXPONENT = 2.0 / 3.0


def fold_from_ramps(rates, jump_speeds) -> tuple[float, float]:
    """(fold, error): the zero-rate limit of ramp jump speeds at rates r_1 > r_2 > ... (halved or
    not), eliminating the leading c r^(2/3) term between the two slowest ramps; error: the change
    of that estimate from the pair before it (the size of the O(r) remainder left in it), NaN
    with only two ramps. NaN fold when fewer than two jump speeds are finite."""
    r = np.asarray(rates, dtype=float)
    j = np.asarray(jump_speeds, dtype=float)
    order = np.argsort(-r)
    r, j = r[order], j[order]
    ok = np.isfinite(j)
    r, j = r[ok], j[ok]
    if r.size < 2:
        return math.nan, math.nan

    def limit(a, b):                  # from (r_a, j_a), (r_b, j_b), r_a > r_b
        q = (r[a] / r[b]) ** SLOW_PASSAGE_EXPONENT
        return (q * j[b] - j[a]) / (q - 1.0)

    est = limit(-2, -1)
    err = abs(est - limit(-3, -2)) if r.size >= 3 else math.nan
    return float(est), float(err)
