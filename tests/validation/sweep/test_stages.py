"""The startup stage on a short ramp: its record agrees with the run's own records (the
per-step statistics bound the sampled ones), its curves with its summary, and the same record
comes out of a worker process bit for bit."""

import dataclasses
import math

import numpy as np

from tpjb.validation.sweep.engine import evaluate, local_pool, run_task
from tpjb.validation.sweep.nonlinear_stage import startup_stage
from tpjb.validation.sweep.run import sweep_case


def _without_seconds(rec):
    d = dataclasses.asdict(rec)
    d.pop("seconds")
    return repr(d)


def test_startup_record_of_a_short_ramp(tiny_space, monkeypatch):
    from tpjb.validation.pipeline import machine_runs

    # the run the stage makes, kept to compare its record with (one ramp, not two)
    runs = []
    startup_run = machine_runs.startup_run

    def keep(*args, **kwargs):
        runs.append(startup_run(*args, **kwargs))
        return runs[-1]

    monkeypatch.setattr(machine_runs, "startup_run", keep)
    case = sweep_case(tiny_space)
    alt = tiny_space.designs()[1]
    rec = startup_stage(alt, case)
    monkeypatch.undo()
    assert rec.status == "ok", rec.reason
    assert len(runs) == 1 == len(rec.runs)
    run, r = rec.runs[0], runs[0]
    for b in range(len(r.bearings)):
        sl = r.pad_slice(b)
        # statistics are taken at every step, the records at every 1/8 revolution: the per-step
        # extremes bound the sampled ones (the last, cut revolution is left out of speed_response)
        keep = r.t < r.rev_time[-1]
        assert run.peak_pivot_load[b] >= r.pivot_load[keep][:, sl].max() * (1 - 1e-12)
        assert run.min_film[b] <= r.h_min[:, sl].min() * (1 + 1e-12)
        assert run.min_pivot_load[b] <= r.pivot_load[keep][:, sl].min() * (1 + 1e-12) + 1e-9
        # the binned curves hold the same extremes
        assert np.nanmax(run.curve_pivot_max[b]) == run.peak_pivot_load[b]
        assert np.nanmax(run.curve_half_pp[b]) == run.peak_half_pp[b]
        assert 0.0 <= run.unloaded_fraction[b] <= 1.0
    assert rec.peak_pivot_load == max(run.peak_pivot_load) and rec.jumps == 0
    assert math.isnan(run.stop_speed)
    # the same record from two separately started single-thread worker processes, bit for bit:
    # the record does not depend on the process that computes it. (Not compared with this
    # process's record: its BLAS may run several threads, which sum in another order -- engine
    # docstring -- and the pivots' impacts make the binned pivot-load curves sensitive to that;
    # setting OPENBLAS_NUM_THREADS later in a process does not change a BLAS already loaded.)
    ev = evaluate("startup", [alt], case, jobs=1, progress=False)
    with local_pool(1) as pool:
        want = pool.submit(run_task, "startup", alt, case).result()
    assert _without_seconds(ev.records[alt.id]) == _without_seconds(want)
