"""The runs of study `paper-compressor`: what each run is, where its file goes, whether a file on
disk still belongs to the current inputs, and running many of them in parallel processes.

A job is one of

* `RunSpec` (kind "startup" or "steady"): a machine transient through the pipeline
  (`tpjb.validation.pipeline.machine_runs.startup_run` / `steady_run`), written to its own result
  file; `execute` returns a `RunOutcome`;
* `LinearJob`: the linear pad-DOF synchronous response of a configuration to a unit unbalance
  (`tpjb.linear.padded_system.unbalance_response_pad_dofs`), returns a `LinearResponse`; kept in
  `<folder>/linear_<case>_<key12>.npz` under the same kind of content key, and reused;
* `Linear1987Job`: the study `compressor-linear-1987` (its own StudyResult).

Result files (one per RunSpec, `<folder>/<kind>_<case>_<amount>ozin.npz`, `MachineResult.save`:
written atomically, with a content checksum) carry `metadata["paper_compressor"]` = {key,
parameters, code, case_files, outcome ("completed" | "stopped"), reason}; the run's wall time is in
the file's timing sidecar (`tpjb.nonlinear.results.timing_path`, key "study_wall_s"). The key is
the project's content key (`tpjb.validation.pipeline.store.content_key`) of

* the content (sha256) of every file the case is read from (the case file, the files it extends,
  its bearing file and the files that one extends), in that order,
* the run parameters (`RunSpec.parameters`: kind, case, unbalance, station, speeds, rate,
  revolutions, film cells, settle time, modal cut-off factor),
* the code version (`code_version`: `store.code_version` with this module as its extra file: the
  models, the case files, the pipeline and this module; a change of the study's post-processing or
  plots does not invalidate a run).

A file whose key equals the spec's key and whose checksum holds (`store.run_metadata`) is reused
instead of run, a stopped run's file as well (the stop follows from the same inputs). A startup
writes a checkpoint `<stem>.checkpoint-<key12>.npz` (`store.checkpoint_file`) after every
twentieth of its ramp; a rerun with the same key continues it (the pipeline's `resume`), one with
another key deletes it and starts afresh; the checkpoint is deleted once the result file is
written. Steady runs (about a second of simulated time) keep no checkpoint: an interrupted one is
run again. The outcome words are the study's own ("completed" is the project's run status
"finished", `tpjb.validation.pipeline.jobs.VOCABULARIES`).

`JobPool(folder, n_jobs, log)` (and `run_jobs(jobs, folder, n_jobs, log)`) runs jobs in the
project's worker pool (`tpjb.validation.pipeline.jobs.worker_pool`: spawn-started processes with
one BLAS / OpenMP / numba thread each, the parallelism across runs, ending with this process), in
the calling process when n_jobs == 1; it returns the results in the order the jobs were given,
never in the order they finished. Its progress goes to
`log` (default stderr) through `tpjb.validation.progress`: on a terminal a bar over the jobs (its
total grows as jobs are submitted) with each finished job's line printed above it; in a log no
bar and no carriage return, just one plain line per finished job,
``paper-compressor [3/19] startup compressor_alternate 5 oz in: completed in 212 s``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import math
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.integrate import check_integrator
from tpjb.nonlinear.results import read_timing
from tpjb.reference.units import OZ_IN
from tpjb.validation.pipeline import jobs as _jobs
from tpjb.validation.pipeline import store

KINDS = ("startup", "steady")
# the study's outcome words, by the project's run status (`jobs.VOCABULARIES["paper run"]`); an
# input refused inside a run is a fault of the study's own inputs: "error"
OUTCOMES = ("completed", "stopped", "error")
_OUTCOME = {_jobs.FINISHED: "completed", _jobs.STOPPED: "stopped", _jobs.INVALID: "error",
            _jobs.ERROR: "error"}
LINEAR_FORMAT = "tpjb-linear-response-1"
LINE_LIMIT = 300          # characters of a finished job's progress line
default_jobs = _jobs.default_jobs


# ---- inputs and their fingerprint ---------------------------------------------------------------
def case_files(case: str) -> list[str]:
    """Every file a machine case is read from: the case file, the files it extends (nearest
    first), its bearing file and the files that one extends."""
    from tpjb.reference import cases

    c = cases.load(case)
    files = [c.source, *c.bases]
    if getattr(c, "bearing_source", "") and c.bearing_source not in files:
        _, src, bases = cases.read_chain(c.bearing_source)
        files += [f for f in (src, *bases) if f not in files]
    return [str(f) for f in files]


def code_version() -> str:
    """The code version of the study's runs (module docstring): `store.code_version` with this
    module as its extra file; computed once per process."""
    return store.code_version([__file__])


def content_key(parameters: dict, files) -> str:
    """The identity of a run's result (module docstring): `store.content_key` of the run
    parameters and the content of the case files, with the code version."""
    return store.content_key({"parameters": parameters, "case_files": store.file_digests(files)},
                             code_version())


def _file_sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---- machine runs -------------------------------------------------------------------------------
@dataclass(frozen=True)
class RunSpec:
    """One machine run of the study (SI). kind "startup": ramp start -> end [rad/s] at `rate`
    [rad/s^2]; kind "steady": constant `speed` [rad/s] for `revolutions`. config: machine case
    name or path; amount: unbalance [kg m] at `station`; cells: film cells per pad (None: the
    case's); settle_time [s]: longest settle to the static equilibrium; integrator: the path
    (`tpjb.nonlinear.integrate.INTEGRATORS`; part of the content key unless the default)."""

    kind: str
    config: str
    amount: float
    station: str
    start: float = 0.0
    end: float = 0.0
    rate: float = 0.0
    speed: float = 0.0
    revolutions: int = 0
    cells: int | None = None
    settle_time: float = 3.0
    integrator: str = "reference"

    def __post_init__(self):
        if self.kind not in KINDS:
            raise InputError("kind", self.kind, f"one of {KINDS}")
        check_integrator(self.integrator)
        if not self.amount >= 0.0:
            raise InputError("amount", self.amount, "an unbalance >= 0 kg m")
        if self.kind == "startup" and not (self.start > 0 and self.end > self.start
                                           and self.rate > 0):
            raise InputError("start, end, rate", (self.start, self.end, self.rate),
                             "0 < start < end [rad/s] and rate > 0 [rad/s^2]")
        if self.kind == "steady" and not (self.speed > 0 and self.revolutions >= 1):
            raise InputError("speed, revolutions", (self.speed, self.revolutions),
                             "speed > 0 rad/s and at least one revolution")

    @property
    def amount_oz_in(self) -> float:
        return self.amount / OZ_IN

    def label(self) -> str:
        """e.g. 'startup compressor_alternate 5 oz in'."""
        return f"{self.kind} {Path(self.config).stem} {self.amount_oz_in:g} oz in"

    def stem(self) -> str:
        """File name stem: <kind>_<case>_<amount>ozin."""
        return f"{self.kind}_{Path(self.config).stem}_{self.amount_oz_in:g}ozin"

    def parameters(self) -> dict:
        """The run's parameters as JSON types (part of its content key)."""
        from tpjb.validation.pipeline.machine_runs import MACHINE_CUTOFF_FACTOR

        p = dataclasses.asdict(self)
        p["cutoff_factor"] = MACHINE_CUTOFF_FACTOR
        if self.integrator == "reference":      # the keys of the runs of before
            p.pop("integrator")
        if self.kind == "startup":
            for k in ("speed", "revolutions"):
                p.pop(k)
        else:
            for k in ("start", "end", "rate"):
                p.pop(k)
        return p

    def key(self) -> str:
        return content_key(self.parameters(), case_files(self.config))

    def execute(self, folder) -> "RunOutcome":
        return execute_run(self, folder)


@dataclass(frozen=True)
class RunOutcome:
    """What became of a RunSpec: path of its result file ('' when none was written), status
    "completed" | "stopped" (SimulationError: film contact, NaN; partial result kept) | "error"
    (any other exception: a fault of the software, no file), reason (the stop's or error's text,
    '' when completed), reused (the file was already there with the same key), wall_s of the
    run (the stored one when reused)."""

    spec: RunSpec
    path: str
    status: str
    reason: str
    reused: bool
    wall_s: float

    def describe(self) -> str:
        text = self.status + (" (reused)" if self.reused else f" in {self.wall_s:.0f} s")
        return f"{text}: {self.reason}" if self.reason else text


def stored_record(path) -> dict | None:
    """metadata["paper_compressor"] of a result file, None if there is no whole one whose
    checksum holds (`store.run_metadata`)."""
    meta = store.run_metadata(path)
    return None if meta is None else meta.get("paper_compressor")


def stored_outcome(spec: RunSpec, path, rec: dict) -> RunOutcome:
    """The RunOutcome of the run stored in `path` (its `stored_record` rec), marked reused, with
    the wall time from the file's timing sidecar (nan without one)."""
    return RunOutcome(spec, str(path), rec["outcome"], rec.get("reason", ""), True,
                      float(read_timing(path).get("study_wall_s", math.nan)))


def execute_run(spec: RunSpec, folder) -> RunOutcome:
    """Run `spec` (or reuse its file; module docstring) and write its result file."""
    from tpjb.validation.pipeline.machine_runs import startup_run, steady_run

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    key = spec.key()
    path = folder / f"{spec.stem()}.npz"
    rec = stored_record(path) if path.is_file() else None
    if rec is not None and rec.get("key") == key:
        return stored_outcome(spec, path, rec)
    ckpt = store.checkpoint_file(folder, spec.stem(), key)
    store.clear_checkpoints(folder, spec.stem(), keep=ckpt)
    t0 = time.perf_counter()
    status, reason, result = _OUTCOME[_jobs.FINISHED], "", None
    try:
        if spec.kind == "startup":
            result = startup_run(spec.config, spec.amount, spec.start, spec.end, spec.rate,
                                 station=spec.station, cells=spec.cells, checkpoint=str(ckpt),
                                 settle_time=spec.settle_time, resume=True,
                                 integrator=spec.integrator)
        else:
            result = steady_run(spec.config, spec.amount, spec.speed, spec.revolutions,
                                station=spec.station, cells=spec.cells,
                                settle_time=spec.settle_time, integrator=spec.integrator)
    except Exception as exc:
        status = _OUTCOME[_jobs.run_status(exc)]
        if status != "stopped":   # a fault of the software: reported as an error, never a stop
            return RunOutcome(spec, "", status, f"{type(exc).__name__}: {exc}\n"
                              f"{traceback.format_exc()}", False, time.perf_counter() - t0)
        reason = exc.reason
        result = exc.partial if hasattr(exc.partial, "rev_time") else None
    wall = time.perf_counter() - t0
    if result is None:      # stopped before anything was recorded (e.g. in the settle)
        return RunOutcome(spec, "", status, reason, False, wall)
    result.metadata["paper_compressor"] = {
        "key": key, "parameters": spec.parameters(), "code": code_version(),
        "case_files": {f: _file_sha256(f) for f in case_files(spec.config)},
        "outcome": status, "reason": reason}
    # the wall time is not a result: it goes to the file's timing sidecar, so that the same run
    # gives the same file
    result.timing = {**result.timing, "study_wall_s": wall}
    result.save(path)
    store.clear_checkpoints(folder, spec.stem())
    return RunOutcome(spec, str(path), status, reason, False, wall)


# ---- linear jobs --------------------------------------------------------------------------------
@dataclass(frozen=True)
class LinearResponse:
    """Linear pad-DOF synchronous response of a configuration to a unit unbalance (1 kg m) at
    `station`: speeds (n,) [rad/s]; bearings: names (n_b,); response (n, n_b): max(|X|, |Y|) of
    the journal motion relative to the housing [m per kg m] (the linear twin of the transient's
    half peak-to-peak, the larger of x and y); load (n, n_b): max(|F_x|, |F_y|) of the bearing
    dynamic load [N per kg m] (twin of the half peak-to-peak film force); linear in the
    unbalance, so A(u) = u response."""

    config: str
    station: str
    speeds: np.ndarray
    bearings: tuple
    response: np.ndarray
    load: np.ndarray


@dataclass(frozen=True)
class LinearJob:
    """`LinearResponse` of `config` at `speeds` [rad/s] (a tuple), film cells per pad `cells`
    (None: the case's)."""

    config: str
    station: str
    speeds: tuple
    cells: int | None = None

    def label(self) -> str:
        return f"linear {Path(self.config).stem} ({len(self.speeds)} speeds)"

    def parameters(self) -> dict:
        return {"kind": "linear pad-DOF response", "config": self.config,
                "station": self.station, "speeds": list(self.speeds), "cells": self.cells}

    def compute(self) -> LinearResponse:
        from tpjb.linear.padded_system import unbalance_response_pad_dofs
        from tpjb.linear.statespace import unbalance_at
        from tpjb.validation.pipeline.machine_runs import machine_case
        from tpjb.validation.pipeline.what_if import with_bearings

        mach = machine_case(self.config).machine
        if self.cells is not None:
            mach = with_bearings(mach, lambda b: dataclasses.replace(b, cells=self.cells))
        sp = np.asarray(self.speeds, dtype=float)
        res = unbalance_response_pad_dofs(mach, [unbalance_at(mach, self.station, 1.0)], sp)
        return LinearResponse(self.config, self.station, sp, tuple(res.bearings),
                              np.max(np.abs(res.relative), axis=2),
                              np.max(np.abs(res.load), axis=2))

    def execute(self, folder=None) -> LinearResponse:
        """The response, from `<folder>/linear_<case>_<key12>.npz` when it holds this job's
        content key (same case text, speeds, cells and code) and its checksum holds, else
        computed and written there."""
        if folder is None:
            return self.compute()
        from tpjb.nonlinear.results import save_arrays

        key = content_key(self.parameters(), case_files(self.config))
        path = Path(folder) / f"linear_{Path(self.config).stem}_{key[:12]}.npz"
        meta = store.run_metadata(path) if path.is_file() else None
        if meta is not None and meta.get("key") == key:
            return load_linear(path, self.config, self.station)[1]
        out = self.compute()
        meta = {"format": LINEAR_FORMAT, "key": key, "parameters": self.parameters(),
                "code": code_version(), "bearings": list(out.bearings)}
        # save_arrays: written atomically, bytes set by the content alone, with its checksum
        save_arrays(path, {"speeds": out.speeds, "response": out.response, "load": out.load}, meta,
                    {"speeds": "rad/s", "response": "m per kg m", "load": "N per kg m"})
        return out


def load_linear(path, config: str, station: str) -> tuple[dict, LinearResponse]:
    """(metadata, LinearResponse) of a linear job's file `path` (written by LinearJob.execute)."""
    with np.load(path, allow_pickle=False) as d:
        meta = json.loads(str(d["metadata"]))
        return meta, LinearResponse(config, station, np.array(d["speeds"]),
                                    tuple(meta["bearings"]), np.array(d["response"]),
                                    np.array(d["load"]))


@dataclass(frozen=True)
class Linear1987Job:
    """The study `compressor-linear-1987` (quick or full), run as one job."""

    quick: bool
    NAME = "compressor-linear-1987"

    def label(self) -> str:
        return self.NAME + (" (quick)" if self.quick else "")

    def execute(self, folder=None):
        """The study's StudyResult, through the registry (a study does not import another)."""
        from tpjb.validation import registry

        return registry.available()[self.NAME].func(quick=self.quick)


# ---- running many -------------------------------------------------------------------------------
def _run_job(job, folder):
    """Worker: (the job's result, wall seconds)."""
    t0 = time.perf_counter()
    out = job.execute(folder)
    return out, time.perf_counter() - t0


def _line(done: int, total: int, job, out, seconds: float) -> str:
    """The line of a finished job, at most LINE_LIMIT characters (a long stop reason is cut: the
    whole text is in the run's file and the study's table)."""
    what = out.describe() if isinstance(out, RunOutcome) else f"done in {seconds:.0f} s"
    line = f"paper-compressor [{done}/{total}] {job.label()}: {what.splitlines()[0]}"
    return line if len(line) <= LINE_LIMIT else line[:LINE_LIMIT - 3] + "..."


class JobPool:
    """Jobs run in `n_jobs` processes (module docstring), in this process when n_jobs == 1.

    `submit(job)` starts a job and returns its future; `gather(futures)` waits for them and
    returns their results in the order given. Progress goes to `log` (module docstring): a bar
    on a terminal, one line per finished job in a log. The finished-job callbacks of the process
    pool run in its management thread, so the counts and the display are updated under a lock."""

    def __init__(self, folder, n_jobs: int | None = None, log=None):
        self.folder = folder
        self.n_jobs = max(1, default_jobs() if n_jobs is None else int(n_jobs))
        self.log = sys.stderr if log is None else log
        self.submitted = 0
        self.finished = 0
        self._pool = None
        self._stack = contextlib.ExitStack()
        self._bar = None
        self._lock = threading.Lock()

    def __enter__(self):
        from tpjb.validation.progress import bar

        self._bar = bar(0, desc="paper-compressor", unit="jobs", stream=self.log,
                        closing_line=False)
        if self.n_jobs > 1:
            self._pool = self._stack.enter_context(_jobs.worker_pool(self.n_jobs))
        return self

    def __exit__(self, *exc):
        try:
            if self._pool is not None and exc[0] is None:
                self._pool.shutdown(wait=True)      # finish every job before the pool goes
            self._stack.__exit__(*exc)              # (on an error: pending jobs cancelled)
        finally:
            if self._bar is not None:
                self._bar.close()
        return False

    def _report(self, job, out, seconds: float) -> None:
        with self._lock:
            self.finished += 1
            line = _line(self.finished, self.submitted, job, out, seconds)
            if self._bar is None:           # used outside its `with`
                print(line, file=self.log, flush=True)
                return
            self._bar.write(line)           # then the count: no interim line after a job's line
            self._bar.update(1)

    def submit(self, job):
        from concurrent.futures import Future

        with self._lock:
            self.submitted += 1
            if self._bar is not None:
                self._bar.add(1)
        if self._pool is None:
            fut = Future()
            out, sec = _run_job(job, self.folder)
            self._report(job, out, sec)
            fut.set_result((out, sec))
            return fut
        fut = self._pool.submit(_run_job, job, self.folder)

        def done(f):
            if not f.cancelled() and f.exception() is None:
                self._report(job, *f.result())

        fut.add_done_callback(done)
        return fut

    def gather(self, futures) -> list:
        return [f.result()[0] for f in futures]


def run_jobs(jobs, folder, n_jobs: int | None = None, log=None) -> list:
    """Results of `job.execute(folder)` for every job, in the order of `jobs` (module docstring);
    n_jobs parallel processes (default: the cores available), one line per finished job to
    `log` (default stderr)."""
    jobs = list(jobs)
    n = min(default_jobs() if n_jobs is None else int(n_jobs), max(1, len(jobs)))
    with JobPool(folder, n, log) as pool:
        return pool.gather([pool.submit(j) for j in jobs])


__all__ = ["RunSpec", "RunOutcome", "LinearJob", "LinearResponse", "Linear1987Job", "JobPool",
           "run_jobs", "execute_run", "content_key", "code_version", "case_files", "stored_record",
           "default_jobs", "stored_outcome", "load_linear"]
