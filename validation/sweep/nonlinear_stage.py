"""Stage 2, nonlinear startups of one design: (design, case) -> StartupRecord.

For each unbalance amount of the settings, a speed ramp start -> end at `rate` with the unbalance
at `station`, from the static equilibrium at the start speed (`tpjb.validation.pipeline.
machine_runs.startup_run` on the run request of the design's case file, parsed once per design).
Per run and bearing,
from the per-revolution statistics (`tpjb.nonlinear.results.speed_response`, every integration
step counted):

* peak pivot load: max over revolutions and pads of the largest pivot load [N], and its speed;
* minimum pivot load: min over revolutions and pads of the smallest pivot load [N] (0 when a
  pivot separates);
* unloaded fraction: the fraction of the swept speed range in which some pivot of the bearing is
  unloaded (`unloaded_speed_fraction`);
* jumps: persistent drops of the half peak-to-peak response by more than 30 % from one revolution
  to the next (`speed_response`'s definition), their speeds;
* peak response: the largest half peak-to-peak journal motion [m] and its speed, and the largest
  dynamic load [N] (half peak-to-peak film force);
* minimum film: the smallest film thickness of any pad of the bearing at any step [m];
* curves: the largest pivot load, the smallest pivot load and the half peak-to-peak response per
  speed bin (`CURVE_BINS` equal bins over the ramp; max, min, max over the revolutions in a bin),
  for the startup figures.

A run that stops (film contact, e.g. a dry pad swinging onto the journal) is a "stopped" run: the
record holds what the partial result shows up to the stop speed, and the stop's reason. The
design's summary is the worst over its runs and bearings (largest peak pivot load and unloaded
fraction, all jumps, smallest film). Records hold SI values.

Checkpoints (`StartupSettings.checkpoint_dir`, `resume`) let an interrupted sweep continue a run
where it stopped (a finished run's checkpoint is removed: its record is what the sweep keeps);
they are run options, not inputs: they are not part of a record's identity. An InputError while
the design's case is read makes an "invalid" record; any other exception propagates (the engine
reports it as an "error" record).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.validation.sweep.settings import StartupSettings

CURVE_BINS = 48


@dataclass(frozen=True)
class RunRecord:
    """One startup (module docstring): unbalance [kg m], status "ok" | "stopped", reason,
    stop_speed [rad/s] (NaN when it ran through); per bearing (tuples): peak_pivot_load [N],
    peak_pivot_speed [rad/s], min_pivot_load [N], unloaded_fraction, jump_speeds (tuple of speeds
    [rad/s]), peak_half_pp [m], peak_speed [rad/s], peak_dynamic_load [N], min_film [m]; curves:
    bin-centre speeds [rad/s] and per bearing the binned max / min pivot load [N] and half pk-pk [m]."""

    amount: float
    status: str
    reason: str
    stop_speed: float
    peak_pivot_load: tuple[float, ...]
    peak_pivot_speed: tuple[float, ...]
    min_pivot_load: tuple[float, ...]
    unloaded_fraction: tuple[float, ...]
    jump_speeds: tuple[tuple[float, ...], ...]
    peak_half_pp: tuple[float, ...]
    peak_speed: tuple[float, ...]
    peak_dynamic_load: tuple[float, ...]
    min_film: tuple[float, ...]
    curve_speed: tuple[float, ...]
    curve_pivot_max: tuple[tuple[float, ...], ...]
    curve_pivot_min: tuple[tuple[float, ...], ...]
    curve_half_pp: tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class StartupRecord:
    """The startups of one design: status "ok" (every run through), "stopped" (some run stopped),
    "invalid" (case rejected) or "failed"/"error"; bearings; runs (RunRecord per amount) and the
    design's worst values over runs and bearings: peak_pivot_load [N], unloaded_fraction, jumps
    (count), min_film [m], peak_half_pp [m]; seconds: wall time (not part of the result)."""

    design: str
    status: str
    reason: str = ""
    bearings: tuple[str, ...] = ()
    runs: tuple[RunRecord, ...] = ()
    peak_pivot_load: float = math.nan
    unloaded_fraction: float = math.nan
    jumps: int = 0
    min_film: float = math.nan
    peak_half_pp: float = math.nan
    seconds: float = field(default=0.0, compare=False)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "StartupRecord":
        runs = tuple(RunRecord(**{k: _tuples(v) for k, v in r.items()}) for r in d.get("runs", ()))
        rest = {k: _tuples(v) for k, v in d.items() if k != "runs"}
        return cls(runs=runs, **rest)


def _tuples(v):
    """JSON lists back to (nested) tuples."""
    return tuple(_tuples(x) for x in v) if isinstance(v, list) else v


def startup_stage(design, case) -> StartupRecord:
    """Stage 2 for `design` (a `space.Design`) on `case` (a `run.SweepCase`)."""
    from tpjb.validation.pipeline.request import RunRequest
    from tpjb.validation.sweep.variant import design_error, variant_file

    t0 = time.perf_counter()
    s = case.startup
    with variant_file(case.text_of(design)) as path:
        try:
            req = RunRequest.load(path)         # the design's case, parsed once for every run
            names = tuple(sup.name for sup in req.changed.machine.bearings)
        except InputError as exc:     # the case parser rejects the design
            rec = StartupRecord(design=design.id, status="invalid", reason=design_error(exc))
            return replace(rec, seconds=float(time.perf_counter() - t0))
        runs = tuple(_run(req, a, s, _checkpoint(s, case.key_of(design, "startup"), a))
                     for a in s.amounts)
    rec = summarise(design.id, names, runs)
    return replace(rec, seconds=float(time.perf_counter() - t0))


def _checkpoint(s: StartupSettings, key: str, amount: float) -> str | None:
    if not s.checkpoint_dir:
        return None
    os.makedirs(s.checkpoint_dir, exist_ok=True)
    return os.path.join(s.checkpoint_dir, f"{key[:24]}_{amount:.6e}.npz")


def _run(req, amount: float, s: StartupSettings, checkpoint: str | None) -> RunRecord:
    from tpjb.validation.pipeline.machine_runs import startup_run

    rate = math.copysign(s.rate, s.end - s.start)
    try:
        r = startup_run(req, amount, s.start, s.end, rate, station=s.station, cells=s.cells,
                        settle_time=s.settle_time, checkpoint=checkpoint, resume=s.resume,
                        integrator=s.integrator)
    except SimulationError as exc:
        part = exc.partial if exc.partial is not None and hasattr(exc.partial, "rev_time") else None
        if part is None or part.rev_time.shape[0] < 3:
            n = 0 if part is None else len(part.bearings)
            nan = (math.nan,) * n
            rec = RunRecord(amount, "stopped", exc.reason, math.nan, nan, nan, nan, nan,
                            ((),) * n, nan, nan, nan, nan, (), ((),) * n, ((),) * n, ((),) * n)
        else:
            rec = run_record(part, amount, s, "stopped", exc.reason)
    else:
        rec = run_record(r, amount, s, "ok", "")
    if checkpoint and os.path.isfile(checkpoint):
        os.remove(checkpoint)       # the record holds what the sweep keeps (and is cached)
    return rec


def run_record(r, amount: float, s: StartupSettings, status: str, reason: str) -> RunRecord:
    """RunRecord of a MachineResult (module docstring)."""
    from tpjb.nonlinear.integrate import P_HMIN
    from tpjb.nonlinear.results import speed_response

    lo, hi = sorted((s.start, s.end))
    edges = np.linspace(lo, hi, CURVE_BINS + 1)
    centres = tuple(float(x) for x in 0.5 * (edges[1:] + edges[:-1]))
    cols = {k: [] for k in ("pk", "pk_at", "mn", "unl", "jumps", "hpp", "hpp_at", "dyn", "film",
                            "c_max", "c_min", "c_hpp")}
    for b in range(len(r.bearings)):
        sr = speed_response(r, b)
        sp, pmax, pmin = sr["speed"], sr["pivot_max"], sr["pivot_min"]
        rev_max = pmax.max(axis=1) if pmax.size else np.zeros(0)
        i = int(np.argmax(rev_max)) if rev_max.size else 0
        cols["pk"].append(float(rev_max[i]) if rev_max.size else math.nan)
        cols["pk_at"].append(float(sp[i]) if rev_max.size else math.nan)
        cols["mn"].append(float(pmin.min()) if pmin.size else math.nan)
        cols["unl"].append(float(sr["unloaded_speed_fraction"]))
        cols["jumps"].append(tuple(float(j[0]) for j in sr["jumps"]))
        cols["hpp"].append(float(sr["peak_half_pp"]))
        cols["hpp_at"].append(float(sr["peak_speed"]))
        cols["dyn"].append(float(sr["peak_dynamic_load"]))
        film = r.rev_pads[P_HMIN][:, r.pad_slice(b)]
        cols["film"].append(float(np.nanmin(film)) if film.size else math.nan)
        k = np.clip(np.searchsorted(edges, sp, side="right") - 1, 0, CURVE_BINS - 1)
        for name, data, red in (("c_max", rev_max, np.max), ("c_min", pmin.min(axis=1) if pmin.size
                                                           else np.zeros(0), np.min),
                                ("c_hpp", sr["half_pp"], np.max)):
            cols[name].append(tuple(float(red(data[k == m])) if np.any(k == m) else math.nan
                                    for m in range(CURVE_BINS)))
    stop = float(r.speed[-1]) if status == "stopped" else math.nan
    t = {k: tuple(v) for k, v in cols.items()}
    return RunRecord(amount=float(amount), status=status, reason=reason, stop_speed=stop,
                     peak_pivot_load=t["pk"], peak_pivot_speed=t["pk_at"], min_pivot_load=t["mn"],
                     unloaded_fraction=t["unl"], jump_speeds=t["jumps"], peak_half_pp=t["hpp"],
                     peak_speed=t["hpp_at"], peak_dynamic_load=t["dyn"], min_film=t["film"],
                     curve_speed=centres, curve_pivot_max=t["c_max"], curve_pivot_min=t["c_min"],
                     curve_half_pp=t["c_hpp"])


def _worst(values, pick):
    vals = [v for v in values if math.isfinite(v)]
    return float(pick(vals)) if vals else math.nan


def summarise(design_id: str, bearings: tuple[str, ...], runs: tuple[RunRecord, ...]) -> StartupRecord:
    """The design's record: worst values over its runs and bearings (module docstring)."""
    status = "ok" if all(r.status == "ok" for r in runs) else "stopped"
    reason = "; ".join(f"{r.amount:.4g} kg m: {r.reason}" for r in runs if r.status != "ok")
    return StartupRecord(
        design=design_id, status=status, reason=reason, bearings=bearings, runs=runs,
        peak_pivot_load=_worst([v for r in runs for v in r.peak_pivot_load], max),
        unloaded_fraction=_worst([v for r in runs for v in r.unloaded_fraction], max),
        jumps=int(sum(len(j) for r in runs for j in r.jump_speeds)),
        min_film=_worst([v for r in runs for v in r.min_film], min),
        peak_half_pp=_worst([v for r in runs for v in r.peak_half_pp], max))
