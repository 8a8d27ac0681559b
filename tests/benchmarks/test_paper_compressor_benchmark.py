"""Benchmarks of study `paper-compressor` (run with `pytest tests/benchmarks --benchmark-only`).

* one startup at the full study's settings (the alternate machine, its largest startup unbalance,
  the case's whole startup range at the study's 300 rpm/s, the case's film cells), through the
  study's own run path (static equilibrium, ramp with checkpoints, result file). Target <= 150 s
  wall: the full study's 15 minutes on 2 cores are 30 core-minutes, of which the 3 steady runs,
  the linear responses and the 1987 study take about 2; 28 / 12 startups = 2.3 minutes each;
* the quick study (the main job's version) end to end in 2 processes. Target <= 120 s wall;
* the full study end to end in 2 processes (12 startups, 3 steady runs, the linear lines and the
  1987 study, from an empty run folder). Target <= 900 s wall (measured 533 s for the study, 907
  CPU-s, on this 2-core machine with the other jobs stopped).
All are measured on a machine whose two cores are shared; the targets assume they are not.
"""

import math


from tpjb.validation.studies.compressor.paper_compressor import (FULL, startup_specs, window_of)
from tpjb.validation.studies.compressor.paper_compressor_runs import execute_run


def test_paper_compressor_startup(benchmark, tmp_path):
    case = "compressor_alternate"
    spec = startup_specs(case, FULL, window_of(case, FULL, None))[-1]

    def go():
        return execute_run(spec, tmp_path / "runs")

    out = benchmark.pedantic(go, rounds=1, iterations=1)
    assert out.status == "completed", out.reason
    benchmark.extra_info["simulated_s"] = (spec.end - spec.start) / spec.rate
    benchmark.extra_info["unbalance_oz_in"] = spec.amount_oz_in
    assert benchmark.stats.stats.max <= 150.0


def test_paper_compressor_quick(benchmark, tmp_path):
    from tpjb.validation.registry import run_study

    r = benchmark.pedantic(lambda: run_study("paper-compressor", quick=True, output_dir=tmp_path,
                                             jobs=2), rounds=1, iterations=1)
    assert r.status != "error", r.message
    benchmark.extra_info["checks"] = {c.name: c.verdict for c in r.checks}
    assert math.isfinite(r.seconds)
    assert benchmark.stats.stats.max <= 120.0


def test_paper_compressor_full(benchmark, tmp_path):
    from tpjb.validation.registry import run_study

    r = benchmark.pedantic(lambda: run_study("paper-compressor", quick=False, output_dir=tmp_path,
                                             jobs=2), rounds=1, iterations=1)
    assert r.status != "error", r.message
    benchmark.extra_info["checks"] = {c.name: c.verdict for c in r.checks}
    assert benchmark.stats.stats.max <= 900.0
