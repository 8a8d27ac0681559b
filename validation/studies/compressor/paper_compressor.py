"""Study `paper-compressor`: the case study of Armentrout 2022 as one command, predicted blind.

Configurations (machine case files; every input of the runs comes from them): the roles
"original" = compressor_original (original rotor and bearings), "reduced" = compressor_reduced
(reduced rotor, original bearings), "alternate" = compressor_alternate (reduced rotor, alternate
bearings). From each case's [operating] table: the startup range (startup_start, startup_end),
the rated speed, and the unbalance sets "startup" (the ramps), "steady" (the rated-speed run) and
"linear_1987" (the 1987 study), each with its station.

Runs (`paper_compressor_runs`: result files, content keys, reuse, checkpoints, parallel processes):
* per configuration and startup unbalance: a ramp over the startup range at RAMP_RATE = 300 rpm/s
  from the static equilibrium at the start speed. 300 rpm/s is a choice: at that rate the study
  `startup-vs-linear` measures the ramp's lag at 1.9 % of the response peak, so the ramp reads as
  the steady response at each speed;
* per configuration: a constant-speed run at the rated speed with the steady unbalance, from the
  linear synchronous state, 100 revolutions (Settings.steady_revolutions), analysed over the
  last 10 (Settings.steady_window).
  100 revolutions at 6300 rpm are 0.95 s; what the synchronous start leaves of a free transient
  decays at about 6.9 1/s with the least-damped mode of the alternate machine (study
  `startup-vs-linear`), to e^-6.6 by the end;
* per configuration: the linear pad-DOF synchronous response to a unit unbalance
  (`tpjb.linear.padded_system.unbalance_response_pad_dofs`) every 50 rpm over the startup range
  (Settings.linear_step; a peak of half-power band B read on a grid of step h is low by at most
  about (h / B)^2 / 2: below 1 % for B > 350 rpm, i.e. a damping ratio above 5 % at 3500 rpm,
  and the compressor's synchronous peaks are broader). It is proportional to the unbalance: the
  "straight line" beside the nonlinear points is A_lin(u) = u max_speed |response|,
  F_lin(u) = u max_speed |load| and a constant critical speed;
* the study `compressor-linear-1987` (its metrics prefixed `linear_1987_`, its judged ones judged
  here as well), and its loads against speed for the figure.
* branches of periodic orbits are not run here: where study `jump-map` has left a finished branch
  in speed over a startup's whole range at its unbalance (`<output_dir>/jump_map`, looked up by
  the identity the file records: `find_branches`), the jump checks count that branch's folds
  instead of the ramp's jumps (`paper_compressor_checks`, J(u)).
Post-processing: `paper_compressor_results`; the blind checks of the paper's statements and their
exact rules: `paper_compressor_checks`. A run stopped on a film contact gets the anatomy of its
touching pad in the run table (`contact_anatomy`: film load, edge films, how much of the run the
pad was pressureless, how far its tilt moved; kind "pressureless pad, leading-edge closure" or
"loaded pad, film squeezed out"), and the counts by kind are metrics `stops_<kind>`.

Output folder: `<output_dir>/paper-compressor/<full|quick>/` when the study is given an output
folder (`tpjb validate paper-compressor --report DIR` gives DIR: the run files land next to the
report), else `<system temp dir>/tpjb-paper-compressor/<full|quick>/`. A rerun with unchanged
inputs reuses the files; an interrupted one resumes.

Quick version (the main job): keeps each configuration's smallest and largest startup unbalance
(drops the middle ones), sweeps only a window around the linear model's impeller-end critical
speed N_lin, from (1 - 0.10) N_lin (less the start-transient skip) to (1 + 0.10) N_lin, clipped to
the startup range (drops the rest of the range), runs 30 steady revolutions analysed over the last
5 (a shorter settling), puts 31 linear points in the window after a 25-point coarse scan, and runs
the quick 1987 study. The checks that need the middle unbalances or the whole range are then "not
evaluable", and a critical speed outside the window cannot be located.

Judged (the study's `passed` is about the software, not about the paper's statements: a check
that disagrees is a finding):
* `runs_unaccounted`: planned runs whose outcome is neither "completed" nor "stopped" with a
  reason (a stop is an honest outcome; an exception other than SimulationError is a fault): 0;
* `coverage_shortfall_rev`: the largest, over completed startups, of (window end - speed of the
  last analysed revolution) in revolutions' worth of speed gain at the end speed,
  rate * 2 pi / end: <= 3 (speed_response leaves out the last, cut revolution and reads each
  revolution's speed at its start: 2 by construction, and one of margin);
* `linear_vs_nonlinear_<bearing>`: compressor_alternate at its smallest startup unbalance, the
  largest over the analysed window of |A_nl - A_lin| / max A_lin (half peak-to-peak per
  revolution against the linear response at the same speeds): <= TOL_LINEAR = 0.09, the sum of
  the ramp lag (1.9 %, `startup-vs-linear`; linear in the amplitude, so the same fraction of the
  peak at any unbalance), the modal cut-off (1.7 %, `machine_runs.MACHINE_CUTOFF_FACTOR`) and the
  amplitude nonlinearity (below 5 % while the linear orbit stays under 10 % of C_b, the onset
  measured by `linear-vs-nonlinear`). Judged when that run completed and its linear peak orbit is
  below ONSET = 10 % of C_b; reported otherwise;
* the judged metrics of `compressor-linear-1987` with their tolerances.
"""

from __future__ import annotations

import math
import sys
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from tpjb.reference.units import LBF, MIL, OZ_IN, RPM
from tpjb.validation.plots.paper_compressor import paper_compressor_figures
from tpjb.validation.registry import StudyResult, check, study
from tpjb.validation.studies.compressor import paper_compressor_checks as checks
from tpjb.validation.studies.compressor.contact_anatomy import KINDS, contact_anatomy
from tpjb.validation.studies.compressor.paper_compressor_results import (
    PaperCompressorResult, startup_curves, steady_orbit)
from tpjb.validation.studies.compressor.paper_compressor_runs import (
    JobPool, Linear1987Job, LinearJob, LinearResponse, RunSpec)

NAME = "paper-compressor"
ROLE_CASES = {"original": "compressor_original", "reduced": "compressor_reduced",
              "alternate": "compressor_alternate"}
LINEAR_REFERENCE_ROLE = "alternate"
JUDGED_BEARING = "impeller_end"
RAMP_RATE = 300.0 * RPM              # rad/s^2 (module docstring: the reason)
TOL_LINEAR = 0.09
ONSET = 0.10
TOL_COVERAGE_REV = 3.0


@dataclass(frozen=True)
class Settings:
    """How much the study runs. rate [rad/s^2]; cells: film cells per pad (None: the case's);
    levels: "all" startup unbalances or the two "ends"; window: None (the whole startup range) or
    (below, above): sweep (1 - below) N_lin .. (1 + above) N_lin; skip_time [s] of start transient
    left out; steady_revolutions, steady_window (analysed); linear_step [rad/s] of the whole-range
    grid; coarse_points, window_points of the windowed linear grid; study_1987: None (not run),
    "quick" or "full"; settle_time [s]: longest settle to the static equilibrium; integrator: the
    machine runs' integrator path (`tpjb.nonlinear.integrate.INTEGRATORS`; the study's results
    are judged on the default, "reference": "fast" is for timing and what-if runs)."""

    rate: float = RAMP_RATE
    cells: int | None = None
    levels: str = "all"
    window: tuple | None = None
    skip_time: float = 0.7
    steady_revolutions: int = 100
    steady_window: int = 10
    linear_step: float = 50.0 * RPM
    coarse_points: int = 25
    window_points: int = 31
    study_1987: str | None = "full"
    settle_time: float = 3.0
    integrator: str = "reference"

    def drops(self) -> str:
        """What these settings leave out of the full study ('' for none)."""
        out = []
        if self.levels == "ends":
            out.append("quick: only the smallest and largest startup unbalance")
        if self.window is not None:
            out.append(f"quick: startups sweep only {100 * (1 - self.window[0]):.0f}-"
                       f"{100 * (1 + self.window[1]):.0f} % of the linear critical speed")
        return "; ".join(out)


FULL = Settings()
QUICK = Settings(levels="ends", window=(0.10, 0.10), steady_revolutions=30, steady_window=5,
                 study_1987="quick")


def output_folder(output_dir, quick: bool) -> Path:
    """Where the run files go (module docstring)."""
    base = Path(output_dir) / NAME if output_dir else Path(tempfile.gettempdir()) / f"tpjb-{NAME}"
    return base / ("quick" if quick else "full")


# ---- plan --------------------------------------------------------------------------------------
def _case(config):
    from tpjb.validation.pipeline.machine_runs import machine_case

    return machine_case(config)


def startup_levels(case, settings: Settings) -> tuple:
    amounts = tuple(sorted(case.unbalance("startup").amounts))
    return amounts if settings.levels == "all" or len(amounts) <= 2 else (amounts[0], amounts[-1])


def steady_spec(config, settings: Settings) -> RunSpec:
    c = _case(config)
    ub = c.unbalance("steady")
    return RunSpec("steady", config, ub.amounts[0], ub.station_name,
                   speed=c.operating.rated_speed, revolutions=settings.steady_revolutions,
                   cells=settings.cells, settle_time=settings.settle_time,
                   integrator=settings.integrator)


def window_of(config, settings: Settings, linear: LinearResponse | None) -> tuple:
    """(start, end) [rad/s] of a configuration's startups: the case's range, or the quick window
    around the linear critical speed of the judged bearing (Settings.window)."""
    lo, hi = _case(config).operating.startup
    if settings.window is None:
        return (lo, hi)
    b = linear.bearings.index(JUDGED_BEARING)
    n_lin = float(linear.speeds[int(np.argmax(linear.response[:, b]))])
    below, above = settings.window
    start = max(lo, (1 - below) * n_lin - settings.skip_time * settings.rate)
    return (start, min(hi, max((1 + above) * n_lin, start + settings.skip_time * settings.rate * 2)))


def startup_specs(config, settings: Settings, window: tuple) -> list[RunSpec]:
    c = _case(config)
    station = c.unbalance("startup").station_name
    return [RunSpec("startup", config, u, station, start=window[0], end=window[1],
                    rate=settings.rate, cells=settings.cells, settle_time=settings.settle_time,
                    integrator=settings.integrator)
            for u in startup_levels(c, settings)]


def _grid(lo: float, hi: float, step: float) -> tuple:
    n = max(2, int(math.ceil((hi - lo) / step - 1e-9)) + 1)
    return tuple(np.linspace(lo, hi, n))


def _merge(a: LinearResponse, b: LinearResponse) -> LinearResponse:
    sp = np.concatenate([a.speeds, b.speeds])
    order = np.argsort(sp)
    return replace(a, speeds=sp[order], response=np.concatenate([a.response, b.response])[order],
                   load=np.concatenate([a.load, b.load])[order])


# ---- branches of periodic orbits ------------------------------------------------------------------
# where `tpjb validate --report DIR` finds the branches of study `jump-map` (its run folder; the
# studies run in name order, so jump-map's branches are there when this study is judged)
BRANCH_FOLDER = "jump_map"


def find_branches(folder, configs) -> dict:
    """{(case, amount): BranchResult} of the startups (every configuration's startup amounts)
    that have a finished branch over the case's whole startup range in `folder`
    (`pipeline.branch_lookup.find_branch`); {} when folder is None."""
    from tpjb.validation.pipeline.branch_lookup import find_branch, finished_branches

    out = {}
    branches = finished_branches(folder)
    if not branches:
        return out
    for c in configs:
        us = _case(c).unbalance("startup")
        lo, hi = _case(c).operating.startup
        for u in us.amounts:
            b = find_branch(branches, c, float(u), us.station, float(lo), float(hi))
            if b is not None:
                out[(c, float(u))] = b
    return out


# ---- the study ---------------------------------------------------------------------------------
def paper_compressor(settings: Settings = FULL, roles: dict | None = None, folder=None,
                     jobs: int | None = None, log=None, quick: bool = False,
                     branch_folder=None) -> StudyResult:
    """Run (or reuse) every run of the study and judge it; `roles` {role: case name or path}
    (default ROLE_CASES), run files in `folder`, `jobs` parallel processes (default: the cores),
    one line per finished run to `log` (default stderr); `branch_folder`: where to look for
    computed branches of periodic orbits of the startups (`find_branches`; None: nowhere)."""
    roles = dict(ROLE_CASES if roles is None else roles)
    folder = Path(folder if folder is not None else output_folder(None, quick))
    configs = list(roles.values())
    station = {c: _case(c).unbalance("startup").station_name for c in configs}
    windowed = settings.window is not None
    with JobPool(folder, jobs, sys.stderr if log is None else log) as pool:
        linear, later = {}, []
        if windowed:        # the window needs the linear critical first; the rest fills the wait
            coarse = [pool.submit(LinearJob(c, station[c], tuple(np.linspace(
                *_case(c).operating.startup, settings.coarse_points)), settings.cells))
                for c in configs]
            later = _side_jobs(pool, configs, settings)
            linear = dict(zip(configs, pool.gather(coarse)))
        windows = {c: window_of(c, settings, linear.get(c)) for c in configs}
        specs = [s for c in configs for s in startup_specs(c, settings, windows[c])]
        startup_f = [pool.submit(s) for s in specs]        # the long jobs first
        if not windowed:
            later = _side_jobs(pool, configs, settings)
        steady_f, f1987 = later
        lin_grid = {c: (tuple(np.linspace(*windows[c], settings.window_points)) if windowed
                        else _grid(*windows[c], settings.linear_step)) for c in configs}
        lin_f = [pool.submit(LinearJob(c, station[c], lin_grid[c], settings.cells)) for c in configs]
        startups = pool.gather(startup_f)
        steady = pool.gather(steady_f)
        for c, lr in zip(configs, pool.gather(lin_f)):
            linear[c] = _merge(linear[c], lr) if c in linear else lr
        study_1987 = pool.gather([f1987])[0] if f1987 is not None else None
    result = PaperCompressorResult(
        roles=roles, levels={c: tuple(sorted(_case(c).unbalance("startup").amounts))
                             for c in configs},
        ranges={c: tuple(_case(c).operating.startup) for c in configs},
        startups=tuple(startup_curves(o, windows[o.spec.config], settings.skip_time)
                       for o in startups),
        steady=tuple(steady_orbit(o, _case(o.spec.config).machine, settings.steady_window)
                     for o in steady),
        linear=linear, linear_1987=_loads_1987(study_1987), judged=JUDGED_BEARING, quick=quick,
        drops=settings.drops(), folder=str(folder),
        branches=find_branches(branch_folder, configs))
    result = replace(result, checks=checks.evaluate(result))
    return _study_result(result, startups + steady, study_1987, settings)


def _side_jobs(pool, configs, settings: Settings):
    """Submit the steady runs and the 1987 study: ([futures], future or None)."""
    steady_f = [pool.submit(steady_spec(c, settings)) for c in configs]
    f1987 = pool.submit(Linear1987Job(settings.study_1987 == "quick")) \
        if settings.study_1987 else None
    return steady_f, f1987


def _loads_1987(r) -> dict:
    """{"speed_rpm": (n,), "<shaft>_<bearing>_lbf": (n,)} from the 1987 study's table."""
    if r is None or not r.table:
        return {}
    keys = list(r.table[0])
    return {k: np.array([row[k] for row in r.table], dtype=float) for k in keys}


def linear_error(result: PaperCompressorResult, case: str, amount: float, bearing: str):
    """(largest |A_nl - A_lin| / max A_lin over the analysed window, linear peak orbit / C_b) of
    one completed startup; (nan, nan) when it did not complete."""
    s = result.startup(case, amount)
    lin = result.linear.get(case)
    if s is None or not s.completed or lin is None or s.bearing(bearing) is None:
        return math.nan, math.nan
    b = s.bearing(bearing)
    j = lin.bearings.index(bearing)
    a_lin = amount * np.interp(b.speed, lin.speeds, lin.response[:, j])
    ref = amount * float(lin.response[:, j].max())
    return float(np.max(np.abs(b.half_pp - a_lin)) / ref), ref / b.clearance


def _study_result(result: PaperCompressorResult, outcomes, study_1987, settings) -> StudyResult:
    metrics, tolerances = {}, {}
    ok_status = {"completed", "stopped"}
    metrics["runs_unaccounted"] = float(sum(1 for o in outcomes if o.status not in ok_status or
                                            (o.status == "stopped" and not o.reason)))
    tolerances["runs_unaccounted"] = 0.0
    short = [_shortfall(s, settings.rate) for s in result.startups if s.completed]
    metrics["coverage_shortfall_rev"] = float(max(short)) if short else 0.0
    tolerances["coverage_shortfall_rev"] = TOL_COVERAGE_REV
    ref_case = result.roles.get(LINEAR_REFERENCE_ROLE)
    notes = []
    if ref_case is not None:
        u = result.levels[ref_case][0]
        for bearing in result.linear[ref_case].bearings:
            err, orbit = linear_error(result, ref_case, u, bearing)
            key = f"linear_vs_nonlinear_{bearing}"
            metrics[key] = err
            metrics[f"linear_peak_orbit_{bearing}_clearance_pct"] = 100 * orbit
            if math.isfinite(err) and orbit < ONSET:
                tolerances[key] = TOL_LINEAR
            else:
                notes.append(f"{key} reported, not judged (run not completed or linear orbit "
                             f"above {ONSET:.0%} C_b)")
    for case, lin in result.linear.items():
        role = next(r for r, c in result.roles.items() if c == case)
        for j, name in enumerate(lin.bearings):
            i = int(np.argmax(lin.response[:, j]))
            metrics[f"linear_{role}_{name}_critical_rpm"] = float(lin.speeds[i] / RPM)
            metrics[f"linear_{role}_{name}_peak_mil_per_ozin"] = float(
                lin.response[:, j].max() * OZ_IN / MIL)
            metrics[f"linear_{role}_{name}_peak_load_lbf_per_ozin"] = float(
                lin.load[:, j].max() * OZ_IN / LBF)
    if study_1987 is not None:
        for k, v in study_1987.metrics.items():
            metrics[f"linear_1987_{k}"] = v
        for k, v in study_1987.tolerances.items():
            tolerances[f"linear_1987_{k}"] = v
    verdicts = [c.verdict for c in result.checks]
    for v in checks.VERDICTS:
        metrics[f"checks_{v.replace(' ', '_')}"] = float(verdicts.count(v))
    passed, msg = check(metrics, tolerances)
    stopped = [o.spec.label() for o in outcomes if o.status == "stopped"]
    table = run_table(result, outcomes)
    counts = contact_counts(table)
    kinds = {k: n for k, n in counts.items() if n}
    for k, n in counts.items():
        metrics["stops_" + k.replace(",", "").replace(" ", "_").replace("-", "_")] = float(n)
    msg = (f"{msg}; paper statements: {verdicts.count('agrees')} agree, "
           f"{verdicts.count('disagrees')} disagree, {verdicts.count('not evaluable')} not "
           f"evaluable; {len(stopped)} of {len(outcomes)} runs stopped"
           + (f" ({', '.join(stopped)})" if stopped else "")
           + (f"; film contacts: {', '.join(f'{n} {k}' for k, n in kinds.items())}" if kinds
              else "")
           + (f"; {'; '.join(notes)}" if notes else ""))
    res = StudyResult(NAME, passed, metrics, tolerances, table=table,
                      message=msg, data=result, checks=list(result.checks),
                      cases=sorted(set(result.roles.values())))
    return res


def _shortfall(s, rate: float) -> float:
    """Window end minus the last analysed revolution's speed, in revolutions of speed gain."""
    if not s.bearings or s.bearings[0].speed.size == 0:
        return math.inf
    end = s.window[1]
    return float((end - s.bearings[0].speed[-1]) / (rate * 2 * math.pi / end))


def _side(name: str) -> str:
    return name.split("_")[0]


def _contact_columns(run) -> dict:
    """What the touching pad of a run stopped on a film contact was doing
    (`contact_anatomy`); {} for a run that did not stop on one."""
    if run.completed or not run.path or "film contact" not in (run.reason or ""):
        return {}
    a = contact_anatomy(run.path, _case(run.config).machine, run.reason)
    if a is None:
        return {}
    return {"contact": a.kind, "contact_pad": f"{a.bearing} {a.pad}",
            "contact_film_load_lbf": a.film_load / LBF,
            "contact_leading_film_mil": a.leading_film / MIL,
            "contact_trailing_film_mil": a.trailing_film / MIL,
            "contact_journal_toward_pad_clearance_pct": 100 * a.journal_offset / a.clearance,
            "contact_pad_pressureless_pct": 100 * a.pressureless_fraction,
            "contact_pad_tilt_range_urad": 1e6 * a.tilt_range}


def contact_counts(rows: list[dict]) -> dict:
    """{kind: number of runs of the run table that stopped on that kind of film contact}."""
    return {k: sum(1 for r in rows if r.get("contact") == k) for k in KINDS}


def run_table(result: PaperCompressorResult, outcomes) -> list[dict]:
    """One row per run (startups, then steady runs), every bearing's numbers in its columns; a
    stopped run names the speed and the reason of its stop."""
    rows = []
    role_of = {c: r for r, c in result.roles.items()}
    for s in result.startups:
        row = {"run": "startup", "configuration": role_of[s.config], "case": s.config,
               "unbalance_oz_in": s.amount / OZ_IN,
               "window_rpm": f"{s.window[0] / RPM:.0f}-{s.window[1] / RPM:.0f}",
               "status": s.status, "stopped_at_rpm": math.nan if s.completed else s.reached / RPM,
               "reason": s.reason.splitlines()[0] if s.reason else ""}
        for b in s.bearings:
            k = _side(b.name)
            row.update({f"{k}_critical_rpm": b.peak_speed / RPM,
                        f"{k}_peak_mil": b.peak_half_pp / MIL,
                        f"{k}_peak_clearance_pct": 100 * b.peak_half_pp / b.clearance,
                        f"{k}_peak_load_lbf": b.peak_dynamic_load / LBF,
                        f"{k}_peak_pivot_lbf": b.peak_pivot_load / LBF,
                        f"{k}_min_pivot_lbf": b.min_pivot_load / LBF,
                        f"{k}_unloaded_range_pct": 100 * b.unloaded_speed_fraction,
                        f"{k}_jumps": len(b.jumps),
                        f"{k}_first_jump_rpm": b.jumps[0][0] / RPM if b.jumps else math.nan,
                        f"{k}_first_jump_drop_mil": (b.jumps[0][1] - b.jumps[0][2]) / MIL
                        if b.jumps else math.nan})
        row.update(_contact_columns(s))
        row.update({"wall_s": s.wall_s, "reused": s.reused, "file": s.path})
        rows.append(row)
    for s in result.steady:
        row = {"run": "steady", "configuration": role_of[s.config], "case": s.config,
               "unbalance_oz_in": s.amount / OZ_IN, "speed_rpm": s.speed / RPM,
               "status": s.status, "revolutions_done": s.revolutions_done,
               "reason": s.reason.splitlines()[0] if s.reason else ""}
        for b in s.bearings:
            k = _side(b.name)
            row.update({f"{k}_orbit_mil": b.half_pp / MIL,
                        f"{k}_orbit_clearance_pct": 100 * b.half_pp / b.clearance,
                        f"{k}_max_pad_unloaded_pct": 100 * float(np.max(b.unloaded_fraction)),
                        f"{k}_pads_unloaded": int(np.sum(b.unloaded_fraction > 0)),
                        f"{k}_peak_pivot_lbf": float(np.max(b.peak_pivot_load)) / LBF,
                        f"{k}_min_pivot_lbf": float(np.min(b.min_pivot_load)) / LBF})
        row.update(_contact_columns(s))
        row.update({"wall_s": s.wall_s, "reused": s.reused, "file": s.path})
        rows.append(row)
    return rows


@study(NAME, "Armentrout 2022's case study predicted blind: 12 startups, 3 steady 6300 rpm runs "
       "and the 1987 linear study of the three compressor configurations, the paper's "
       "qualitative statements judged", plot=paper_compressor_figures,
       headline="paper_compressor_startup_response")
def run(quick: bool = False, output_dir=None, jobs: int | None = None) -> StudyResult:
    """The study (module docstring); `output_dir`: the report folder (run files below it; the
    branches of study `jump-map` are looked for in its `jump_map` folder), `jobs`: parallel
    processes (default: the cores)."""
    return paper_compressor(QUICK if quick else FULL, folder=output_folder(output_dir, quick),
                            jobs=jobs, quick=quick,
                            branch_folder=Path(output_dir) / BRANCH_FOLDER if output_dir else None)


__all__ = ["run", "paper_compressor", "Settings", "FULL", "QUICK", "ROLE_CASES", "RAMP_RATE",
           "output_folder", "linear_error", "run_table", "contact_counts", "window_of", "startup_specs",
           "steady_spec"]
