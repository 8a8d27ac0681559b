"""The two compressor studies (`compressor-reconstruction`, `compressor-linear-1987`): their own
metric/tolerance verdicts, and the published shift they reproduce.
"""

import math

from tpjb.validation.registry import run_study


def _judge(result):
    for k, tol in result.tolerances.items():
        assert abs(result.metrics[k] - result.targets.get(k, 0.0)) <= tol, k


def test_compressor_reconstruction_quick_passes():
    r = run_study("compressor-reconstruction", quick=True)
    assert r.passed, r.message
    _judge(r)
    # the second-critical shift is within its reading tolerance of the published 27 %
    assert abs(r.metrics["shift2_pct"] - 27.0) <= 3.0


def test_compressor_linear_1987_quick_passes():
    r = run_study("compressor-linear-1987", quick=True)
    assert r.passed, r.message
    _judge(r)
    for side in ("impeller", "coupling"):
        assert math.isfinite(r.metrics[f"change_{side}_6300_pct"])
