"""Study `redesign-sweep` (quick): the local pool and a 2-worker distributed.LocalCluster give the
same table bit for bit, the overlapping designs are the ones counted from the inputs, the paper's
alternate design is in the space and its screen equals the one of the paper's own machine case."""

import math

from tpjb.validation.registry import run_study


def test_redesign_sweep_quick_passes():
    r = run_study("redesign-sweep", quick=True)
    assert r.passed, r.message
    for k, tol in r.tolerances.items():
        assert abs(r.metrics[k] - r.targets.get(k, 0.0)) <= tol, k
    assert r.metrics["table_mismatch"] == 0 and r.metrics["csv_mismatch"] == 0
    assert r.metrics["designs"] == 16 and r.metrics["invalid_designs"] == 4
    assert 1 <= r.metrics["alternate_rank"] <= r.metrics["ranked_designs"]
    # the base design (original bearings, reduced rotor) is linearly unstable in this model
    assert r.metrics["base_least_log_dec"] < 0 and math.isfinite(r.metrics["alternate_least_log_dec"])
    assert any(row.get("part") == "main effect" for row in r.table)
