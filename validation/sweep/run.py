"""A whole sweep: space -> linear screen of every design -> startups of the best -> ranked table.

    SweepCase(base, screen, startup, code)       what every design of a sweep shares
    run_sweep(space, out=None, jobs=1, scheduler=None, stages=("linear", "startup"), ...) -> SweepResult

Steps: (1) the space's designs (`space.Design`, base design first); (2) the linear stage
(`linear_stage.linear_screen`) for every design: its case is built and checked by the case parser
in the worker, and one the parser rejects is an "invalid" record carrying the parser's message
(reported, and skipped by the later steps); (3) with "startup" in `stages`, the
nonlinear stage (`nonlinear_stage.startup_stage`) for the designs `ranking.select_for_startup`
picks (the `top` passing the screen by the linear score, and the base design); (4) the ranking
(`ranking.rank`) and the table (`table.rows`). With `out`, the records are cached in
`<out>/cache` (`cache.RecordCache`: a repeated or interrupted sweep into the same folder computes
only what it has not computed before), startups checkpoint into `<out>/checkpoints` (`resume`
continues them), and `<out>/sweep.csv` and `<out>/sweep.json` are written. Figures are drawn by
the callers (`tpjb.validation.plots.sweep`), from the result.
"""

from __future__ import annotations

import dataclasses
import functools
import os
from dataclasses import dataclass, field

from tpjb.validation.sweep.cache import RecordCache, code_version, record_key
from tpjb.validation.sweep.engine import evaluate
from tpjb.validation.sweep.ranking import rank, select_for_startup
from tpjb.validation.sweep.table import rows as table_rows
from tpjb.validation.sweep.table import write_csv, write_json
from tpjb.validation.sweep.variant import BaseMachine, base_machine, variant_text


@dataclass(frozen=True)
class SweepCase:
    """The base machine (flat document), the stage settings and the code version: the `case` of
    the stage functions (design, case) -> record. `text_of(design)` is the design's case file,
    `key_of(design, stage)` its record key (`cache.record_key`)."""

    base: BaseMachine
    screen: object
    startup: object
    code: str

    def text_of(self, design) -> str:
        return _text(design, self.base)

    def settings_of(self, stage: str) -> dict:
        return self.screen.identity() if stage == "linear" else self.startup.identity()

    def key_of(self, design, stage: str) -> str:
        return record_key(stage, self.text_of(design), self.settings_of(stage), self.base.text,
                          self.code)


@functools.lru_cache(maxsize=4096)
def _text(design, base: BaseMachine) -> str:
    return variant_text(design, base)


@dataclass
class SweepResult:
    """A finished sweep: the space, its designs, the records by design id (`linear`, `startup`),
    the ranking, the table (`rows`, `units`), per-stage counts and times (`stages`: name ->
    {"designs", "computed", "cached", "seconds", and "invalid" for the linear stage}), the base case's bearings (name -> Bearing),
    the SweepCase, and the files written."""

    space: object
    designs: tuple
    linear: dict
    startup: dict
    ranking: dict
    rows: list
    units: dict
    stages: dict = field(default_factory=dict)
    base_bearings: dict = field(default_factory=dict)
    case: object = None
    files: list = field(default_factory=list)

    def row(self, design_id: str) -> dict:
        return next(r for r in self.rows if r["design"] == design_id)

    def to_dict(self) -> dict:
        """Summary for JSON (the rows are written by `table.write_json`)."""
        return {"space": self.space.name, "machine": self.space.machine,
                "designs": len(self.designs) - 1, "stages": self.stages, "files": self.files}


def sweep_case(space, out: str | None = None, resume: bool = False) -> SweepCase:
    """The SweepCase of `space`; with `out`, startups checkpoint into `<out>/checkpoints`."""
    ck = os.path.join(os.fspath(out), "checkpoints") if out is not None else None
    startup = dataclasses.replace(space.startup, checkpoint_dir=ck, resume=bool(resume))
    return SweepCase(base=base_machine(space.machine), screen=space.screen, startup=startup,
                     code=code_version())


def run_sweep(space, out=None, *, jobs: int = 1, scheduler=None, stages=("linear", "startup"),
              resume: bool = False, progress: bool = True, cache_dir=None, top: int | None = None,
              on_record=None, always=("base",)) -> SweepResult:
    """Run the sweep of `space` (a `space.Space`) (module docstring). jobs / scheduler: the route
    (`engine.evaluate`); cache_dir: the record cache (default `<out>/cache`, none without out);
    top: overrides the space's number of designs for the startup stage (its [screen] top), a whole
    number >= 0; on_record: passed to `engine.evaluate`; always: designs started whatever their
    screen."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import cases

    if top is not None and (isinstance(top, bool) or not isinstance(top, int) or top < 0):
        raise InputError("top", top, "a whole number >= 0 of designs for the startup stage")
    rules = space.rules if top is None else dataclasses.replace(space.rules, top=top)
    case = sweep_case(space, out, resume)
    if cache_dir is None and out is not None:
        cache_dir = os.path.join(os.fspath(out), "cache")
    cache = RecordCache(cache_dir)
    designs = space.designs()
    ev = evaluate("linear", designs, case, jobs=jobs, scheduler=scheduler, cache=cache,
                  progress=progress, on_record=on_record)
    linear = dict(ev.records)
    info = {"linear": {"designs": len(designs), "computed": ev.computed, "cached": ev.cached,
                       "invalid": sum(1 for r in linear.values() if r.status == "invalid"),
                       "seconds": ev.seconds}}
    startup = {}
    if "startup" in stages:
        chosen = select_for_startup(linear, rules, always)
        by_id = {d.id: d for d in designs}
        ev2 = evaluate("startup", [by_id[k] for k in chosen], case, jobs=jobs, scheduler=scheduler,
                       cache=cache, progress=progress, on_record=on_record)
        startup = dict(ev2.records)
        info["startup"] = {"designs": len(chosen), "computed": ev2.computed, "cached": ev2.cached,
                           "seconds": ev2.seconds, "runs_per_design": len(space.startup.amounts)}
    ranking = rank(linear, startup, rules)
    mc = cases.load(space.machine)
    base_bearings = {s.name: s.bearing for s in mc.machine.bearings if s.bearing is not None}
    rows, units = table_rows(space, designs, base_bearings, linear, startup, ranking)
    result = SweepResult(space=space, designs=designs, linear=linear, startup=startup,
                         ranking=ranking, rows=rows, units=units, stages=info,
                         base_bearings=base_bearings, case=case)
    if out is not None:
        os.makedirs(out, exist_ok=True)
        result.files.append(write_csv(os.path.join(out, "sweep.csv"), rows, units))
        extra = {"space": space.name, "machine": space.machine, "source": space.source,
                 "rules": rules.identity(), "screen": space.screen.identity(),
                 "startup": case.startup.identity(), "code": case.code,
                 "startup_runs": {k: _runs_json(r) for k, r in startup.items()}}
        result.files.append(write_json(os.path.join(out, "sweep.json"), rows, units, extra))
    return result


def _runs_json(rec) -> list:
    """The per-run records of a design (curves included), SI, for sweep.json."""
    return [dataclasses.asdict(r) for r in rec.runs]
