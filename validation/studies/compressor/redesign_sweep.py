"""Study `redesign-sweep`: the paper's parametric study as a sweep, run on two engines.

Question. Armentrout 2022 found its alternate bearings (Table 4) by a parametric study of pad
count, length, clearance, preload and edge tapers. The built-in design space `compressor_redesign`
(`tpjb/reference/cases/spaces/compressor_redesign.toml`: 144 designs around the original bearings
of Table 3 on the reduced rotor, 108 of them possible) contains that design. Where does it rank,
and which inputs drive the ranking? And does the sweep give the same table on the local process
pool and on a Dask cluster?

Runs. quick: a 16-design sub-grid (pad count 5 / 4 x arc 68 / 80 deg x clearance original / 6 mil
x taper none / 5 deg x 5 mil, with the long pads and no preload of Table 4; 4 of them overlap),
linear stage only, stability at 6930 rpm (the top of the range, where the base design's least
log decrement is smallest), response at 3000, 5000 and 6300 rpm. full: the
whole space with its own settings, both stages (the 8 best by the linear score, the base design
and the paper's alternate design started 500 -> 6930 rpm at 300 rpm/s with 20 oz in: the last two
whatever their screen, to compare against). Each is run twice from empty caches:
a local pool of 2 processes, and a `distributed.LocalCluster` of 2 single-threaded worker
processes (`tpjb.validation.sweep.engine`).

Judged checks:
* table_mismatch: rows of the two tables that differ in any value, bit for bit (`table.same_rows`;
  NaN equals NaN). Tolerance 0: both routes run the same task function on the same inputs with one
  BLAS thread per process, in a fixed order inside each task, and sort by design id, so nothing
  but the code and the inputs decides a value. csv_mismatch: the two sweep.csv files differ (0/1),
  tolerance 0.
* invalid_mismatch: |designs the case parser rejected - designs with count x arc >= 360 deg|,
  the overlap condition counted here from the grid's inputs alone. Tolerance 0.
* alternate_found: designs whose built bearings equal the paper's alternate bearings
  (compressor_alternate_bearings.toml, every Bearing field but the pad tilt stop, which the base
  case's coupling end has and Table 4's file does not), target 1, tolerance 0.
* alternate_route_diff: the largest |difference| between the alternate design's linear record and
  the same screen computed on the paper's own machine case `compressor_alternate` (min film, power
  loss, least log decrement, peak responses and loads, each relative to its size). The two machines
  are built by different routes (design variables applied to the original bearings vs the Table-4
  case file) but hold equal inputs; the stop is not read by the linear model, so the same floating-
  point operations run on both (the direct screen runs in a single-thread worker process like the
  sweep's records: a multi-threaded BLAS in this process would sum in another order): tolerance 0.

Reported (not judged): the rank of the alternate design (linear ranking in quick, final ranking in
full), its scores against the base design's, the number of designs that pass the screen, and the
main effects: per axis, the mean linear score of the designs at each level (the inputs that move
the score most drive the ranking).
"""

from __future__ import annotations

import dataclasses
import logging
import math
import tempfile
import time

import numpy as np

from tpjb.reference.units import RPM
from tpjb.validation.registry import StudyResult, check, study

SPACE = "compressor_redesign"
QUICK_LEVELS = {"pad_count": [0, 1], "pad_arc": [0, 1], "clearance": [0, 2], "length": [1],
                "preload": [1], "taper": [0, 1]}
QUICK_STABILITY_RPM = (6930.0,)
QUICK_RESPONSE_RPM = (3000.0, 5000.0)
JOBS = 2
ROUTE_FIELDS = ("min_film", "power_loss", "least_log_dec", "least_log_dec_frequency",
                "peak_response", "peak_dynamic_load", "rated_dynamic_load", "static_pivot_load")


@dataclasses.dataclass
class RedesignSweep:
    """Result data for the figures: the local route's table rows and the designs to mark."""

    rows: list
    marks: dict
    min_log_dec: float
    started: bool


def quick_space():
    from tpjb.validation.sweep.space import load_space

    space = load_space(SPACE).restrict(QUICK_LEVELS)
    screen = dataclasses.replace(space.screen,
                                 stability_speeds=tuple(r * RPM for r in QUICK_STABILITY_RPM),
                                 response_speeds=tuple(r * RPM for r in QUICK_RESPONSE_RPM))
    return dataclasses.replace(space, screen=screen)


def alternate_designs(space) -> list[str]:
    """Ids of the designs whose built bearings equal the paper's alternate bearings (module
    docstring). Candidates first by their inputs (each parameter's value, the design's or the base
    case's, equal to the paper's bearing attribute; a design that differs in one cannot build equal
    bearings), then confirmed by building the candidate's case."""
    from tpjb.reference import cases
    from tpjb.validation.sweep.space import PARAMETERS, bearing_input
    from tpjb.validation.sweep.variant import base_machine, variant_case

    paper = cases.load("compressor_alternate_bearings").bearings
    base = {s.name: s.bearing for s in cases.load(space.machine).machine.bearings}

    def same_inputs(d, b):
        return all(d.value(b, p, base[b]) == bearing_input(paper[b], p) for p in PARAMETERS)

    found = []
    flat = base_machine(space.machine)
    for d in space.designs():
        if not all(b in base and same_inputs(d, b) for b in paper):
            continue
        with variant_case(d, flat) as (mc, _):
            built = {s.name: s.bearing for s in mc.machine.bearings}
        if all(dataclasses.replace(built[n], pad_stop_film=None)
               == paper[n] for n in paper):
            found.append(d.id)
    return found


def expected_invalid(space, base_bearings) -> int:
    """Designs with count x arc >= 360 deg, from the grid's inputs and the base case's values."""
    n = 0
    for d in space.designs():
        for b, bearing in base_bearings.items():
            count = d.si(b, "pad_count") or bearing.n_pads
            arc = d.si(b, "pad_arc") or bearing.pad_arc
            if count * arc >= 2 * math.pi:
                n += 1
                break
    return n


def route_difference(rec, direct) -> float:
    """Largest relative |difference| of ROUTE_FIELDS between two LinearRecords."""
    worst = 0.0
    for f in ROUTE_FIELDS:
        a = np.atleast_1d(np.asarray(getattr(rec, f), float))
        b = np.atleast_1d(np.asarray(getattr(direct, f), float))
        if a.shape != b.shape:
            return math.inf
        scale = np.maximum(np.abs(b), 1e-300)
        worst = max(worst, float(np.max(np.abs(a - b) / scale)))
    return worst


def main_effects(space, rows) -> list[dict]:
    """Per axis and level: the mean linear score and mean least log dec of the screened designs."""
    by_id = {d.id: d for d in space.designs()}
    out = []
    ok = [r for r in rows if r["status"] == "ok" and r["design"] != "base"]
    for a_i, axis in enumerate(space.axes):
        means = []
        for k, label in enumerate(axis.labels):
            sel = [r for r in ok if by_id[r["design"]].levels[a_i] == k]
            s = [r["linear_score"] for r in sel if math.isfinite(r["linear_score"])]
            ld = [r["least_log_dec"] for r in sel if math.isfinite(r["least_log_dec"])]
            means.append((label, len(sel), float(np.mean(s)) if s else math.nan,
                          float(np.mean(ld)) if ld else math.nan))
        spread = max(m[2] for m in means) - min(m[2] for m in means) if len(means) > 1 else 0.0
        for label, n, s, ld in means:
            out.append({"part": "main effect", "axis": axis.name, "level": label, "designs": n,
                        "mean_linear_score": s, "mean_least_log_dec": ld,
                        "axis_score_spread": spread})
    return out


def _local_cluster():
    from tpjb.validation.sweep.engine import local_cluster

    return local_cluster(JOBS, dashboard_address=None, silence_logs=logging.ERROR)


def _run_both(space, stages, always):
    from tpjb.validation.sweep.run import run_sweep
    from tpjb.validation.sweep.table import csv_text

    times = {}
    with tempfile.TemporaryDirectory(prefix="tpjb-sweep-local-") as d1:
        t0 = time.perf_counter()
        local = run_sweep(space, d1, jobs=JOBS, stages=stages, progress=False, always=always)
        times["local"] = time.perf_counter() - t0
    with tempfile.TemporaryDirectory(prefix="tpjb-sweep-dask-") as d2, _local_cluster() as cluster:
        t0 = time.perf_counter()
        dask = run_sweep(space, d2, scheduler=cluster.scheduler_address, stages=stages,
                         progress=False, always=always)
        times["dask"] = time.perf_counter() - t0
    return local, dask, times, csv_text(local.rows, local.units) != csv_text(dask.rows, dask.units)


def sweep_figures(result: StudyResult, directory) -> list:
    from pathlib import Path

    from tpjb.validation.plots.sweep import linear_tradeoff_figure, pareto_figure

    data = result.data
    if data is None:
        return []
    figs = [linear_tradeoff_figure(data.rows, Path(directory) / "redesign_sweep_linear.png",
                                   marks=data.marks, min_log_dec=data.min_log_dec)]
    if data.started:
        figs.append(pareto_figure(data.rows, Path(directory) / "redesign_sweep_pareto.png",
                                  marks=data.marks))
    return figs


@study("redesign-sweep", "bearing redesign sweep of the compressor (paper's parametric study): "
       "rank of the alternate design, local pool vs Dask LocalCluster bit for bit",
       plot=sweep_figures)
def run(quick: bool = False) -> StudyResult:
    from tpjb.reference import cases
    from tpjb.validation.sweep.engine import local_pool
    from tpjb.validation.sweep.linear_stage import screen_machine
    from tpjb.validation.sweep.space import load_space
    from tpjb.validation.sweep.table import same_rows

    space = quick_space() if quick else load_space(SPACE)
    stages = ("linear",) if quick else ("linear", "startup")
    alts = alternate_designs(space)
    alt = alts[0] if alts else None
    # the base design and the paper's design are started whatever their screen (for comparison)
    local, dask, times, csv_differs = _run_both(space, stages, ("base",) + tuple(alts))
    mismatch = sum(1 for a, b in zip(local.rows, dask.rows) if not same_rows([a], [b]))
    mismatch += abs(len(local.rows) - len(dask.rows))
    invalid = sum(1 for r in local.linear.values() if r.status == "invalid")
    expected = expected_invalid(space, local.base_bearings)
    with local_pool(1) as pool:                 # in a single-thread worker, as the records are
        direct = pool.submit(screen_machine, cases.load("compressor_alternate").machine,
                             space.screen).result()
    diff = route_difference(local.linear[alt], direct) if alt else math.inf
    row = local.row(alt) if alt else {}
    base = local.row("base")
    n_ranked = sum(1 for r in local.rows if r["rank"])
    passing = sum(1 for r in local.rows if r["screen_passed"])
    metrics = {
        "table_mismatch": float(mismatch), "csv_mismatch": float(csv_differs),
        "invalid_mismatch": float(abs(invalid - expected)), "alternate_found": float(len(alts)),
        "alternate_route_diff": diff,
        "designs": float(len(space.designs()) - 1), "invalid_designs": float(invalid),
        "screen_passed": float(passing), "ranked_designs": float(n_ranked),
        "alternate_rank": float(row.get("rank", math.nan)),
        "alternate_linear_score": float(row.get("linear_score", math.nan)),
        "alternate_least_log_dec": float(row.get("least_log_dec", math.nan)),
        "base_rank": float(base["rank"]), "base_linear_score": float(base["linear_score"]),
        "base_least_log_dec": float(base["least_log_dec"]),
        "local_seconds": times["local"], "dask_seconds": times["dask"],
    }
    if not quick:
        metrics.update({"alternate_peak_pivot_load_lbf": float(row.get("peak_pivot_load", math.nan)),
                        "alternate_unloaded_pct": float(row.get("unloaded_fraction", math.nan)),
                        "base_peak_pivot_load_lbf": float(base["peak_pivot_load"]),
                        "started": float(len(local.startup))})
    tolerances = {"table_mismatch": 0.0, "csv_mismatch": 0.0, "invalid_mismatch": 0.0,
                  "alternate_found": 0.0, "alternate_route_diff": 0.0}
    targets = {"alternate_found": 1.0}
    passed, msg = check(metrics, tolerances, targets)
    keep = ("design", "rank", "ranked_on", "screen_passed", "levels", "linear_score", "least_log_dec",
            "min_film", "peak_pivot_load", "unloaded_fraction", "jumps", "startup_min_film")
    table = [{"part": "design", **{k: r[k] for k in keep}}
             for r in sorted(local.rows, key=lambda r: (r["rank"] == 0, r["rank"], r["design"]))]
    table += main_effects(space, local.rows)
    where = (f"the paper's alternate design {alt} ranks {row.get('rank')} of {n_ranked} "
             f"({'final' if not quick else 'linear screen'} ranking)") if alt else \
        "the paper's alternate design is not in the space"
    read = [space.machine, "compressor_alternate", "compressor_alternate_bearings"]
    return StudyResult("redesign-sweep", passed, metrics, tolerances, table, targets=targets,
                       cases=read,
                       data=RedesignSweep(local.rows, {"base": "base (Table 3)", **({alt: "paper's alternate"} if alt else {})},
                                          space.rules.min_log_dec, bool(local.startup)),
                       message=f"{msg}; {where}; local {times['local']:.0f} s, "
                               f"LocalCluster {times['dask']:.0f} s")
