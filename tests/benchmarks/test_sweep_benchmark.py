"""Throughput of the redesign sweep (run with `pytest tests/benchmarks/test_sweep_benchmark.py
--benchmark-only -s`): designs per minute for the linear stage and startups per minute for the
nonlinear stage, on 2 local worker processes (the timed run) and on 1, and the scaling ratio
(throughput on 2 / on 1; ideal 2).

Workloads (from the built-in space `compressor_redesign`, no cache): linear, 8 designs (pad count
5 / 4 x clearance original / 6 mil x taper none / 5 deg x 5 mil at the original arc, length and
preload) and the base design with the space's own screen (5 stability speeds, 14 response speeds);
startups, 4 designs that run through (4 pads, 6 mil, long pads, no preload, tapers; arc 68 / 80 deg
x clearance 5 / 6 mil), each a 2000 -> 2600 rpm ramp at 300 rpm/s (2 s of the 21.4 s full startup)
with 20 oz in and the case's 40 cells. Workers are started and warmed up (models imported,
compiled film loaded, the stage run once on each worker) before the timing, so the figures are
steady-state throughput; on a shared machine they also measure what the other jobs leave.
"""

import dataclasses
import time

import pytest

from tpjb.reference.units import RPM
from tpjb.validation.sweep.engine import evaluate, local_pool, warm_up
from tpjb.validation.sweep.run import sweep_case
from tpjb.validation.sweep.space import load_space

LINEAR_LEVELS = {"pad_count": [0, 1], "pad_arc": [0], "clearance": [0, 2], "length": [0],
                 "preload": [0], "taper": [0, 1]}
STARTUP_LEVELS = {"pad_count": [1], "pad_arc": [0, 1], "clearance": [1, 2], "length": [1],
                  "preload": [1], "taper": [1]}


def _warm(pool, jobs, stage, designs, case):
    """Every worker started and warm: `warm_up` until `jobs` distinct worker processes have
    answered (a worker that starts late would otherwise pay its imports inside the timing), then
    the stage itself once per worker (its own imports and compiled kernels)."""
    pids = set()
    for _ in range(20 * jobs):
        pids.update(f.result() for f in [pool.submit(warm_up) for _ in range(jobs)])
        if len(pids) >= jobs:
            break
    assert len(pids) == jobs, pids
    evaluate(stage, designs[:jobs], case, executor=pool, progress=False)


def _throughput(stage, designs, case, jobs):
    with local_pool(jobs) as pool:
        _warm(pool, jobs, stage, designs, case)
        t0 = time.perf_counter()
        ev = evaluate(stage, designs, case, executor=pool, progress=False)
        dt = time.perf_counter() - t0
    assert all(r.status in ("ok", "invalid") for r in ev.records.values()), \
        {k: r.reason for k, r in ev.records.items()}
    return ev, dt


def _report(benchmark, unit, n, times):
    rate = {j: 60.0 * n / t for j, t in times.items()}
    benchmark.extra_info.update({f"{unit}_per_min_{j}_workers": rate[j] for j in rate})
    benchmark.extra_info["scaling_1_to_2"] = rate[2] / rate[1]
    print(f"\n{unit}: {n} in {times[1]:.1f} s on 1 worker ({rate[1]:.2f}/min), {times[2]:.1f} s on "
          f"2 workers ({rate[2]:.2f}/min); scaling {rate[2] / rate[1]:.2f}")


@pytest.mark.parametrize("stage", ["linear"])
def test_linear_stage_designs_per_minute(benchmark, stage):
    space = load_space("compressor_redesign").restrict(LINEAR_LEVELS)
    case = sweep_case(space)
    designs = space.designs()
    times = {}
    _, times[1] = _throughput(stage, designs, case, 1)
    holder = {}

    def on_two():
        holder["ev"], times[2] = _throughput(stage, designs, case, 2)

    benchmark.pedantic(on_two, rounds=1, iterations=1)
    _report(benchmark, "designs", len(designs), times)


@pytest.mark.parametrize("integrator", ["reference", "fast"])
def test_startup_stage_startups_per_minute(benchmark, integrator):
    """On both integrator paths (the space file's [startup] integrator)."""
    space = load_space("compressor_redesign").restrict(STARTUP_LEVELS)
    startup = dataclasses.replace(space.startup, start=2000 * RPM, end=2600 * RPM,
                                  integrator=integrator)
    space = dataclasses.replace(space, startup=startup)
    case = sweep_case(space)
    designs = space.designs()[1:]
    times = {}
    _, times[1] = _throughput("startup", designs, case, 1)

    def on_two():
        _, times[2] = _throughput("startup", designs, case, 2)

    benchmark.pedantic(on_two, rounds=1, iterations=1)
    _report(benchmark, "startups", len(designs) * len(startup.amounts), times)
