"""Study compressor-stability (quick): passes its judged checks, reports every sensitivity variant
the study promises, and its reported numbers are mutually consistent."""

import math

import pytest

from tpjb.validation.registry import run_study
from tpjb.validation.studies.stability.compressor import sensitivity_variants

EXPECTED = ("case default", "pivot: rigid", "pivot: 1-in-radius sphere on flat",
            "pivot: stiffer socket R2/R1=1.005", "pivot: softer socket R2/R1=1.10",
            "WHAT-IF coupling-end preload 0.1", "WHAT-IF coupling-end preload 0.2",
            "pad mass+inertia x0.5", "pad mass+inertia x2", "rotor modal damping 0",
            "rotor modal damping 0.5 % (case)", "rotor modal damping 2 %",
            "cavitation pressure -0.3 bar")


@pytest.fixture(scope="module")
def result():
    return run_study("compressor-stability", quick=True)


# Expected value and bound of each judged check, written here (a drifting study tolerance fails):
PINNED = {
    # a different route, time integration of M q'' + C q' + K q = 0 by the trapezoidal rule at
    # T/400: relative error in lambda (2 pi / 400)^2 / 12 = 2.1e-5, peak interpolation ~1e-6 T;
    # frequency to 1e-4 (5x that), log dec (O(0.1 ... 1) here) to 0.002
    "free_decay_logdec_abs": (0.0, 0.002), "free_decay_freq_rel": (0.0, 1e-4),
    # the exact energy split sums to the log dec: eigenvector roundoff (~1e-10) times the
    # cancellation of the bearings' opposite terms: 1e-6
    "energy_split_residual": (0.0, 1e-6),
    # energy method: work fed in per cycle > 0 exactly when the mode grows (count 0)
    "harmonic_work_sign_mismatches": (0.0, 0.0),
    # a rotor 1e4 x stiffer against a hand-built rigid rotor: flexible modes above 100 x the mode
    # frequency leave a residual flexibility ~1e-4: 1e-3
    "rigid_limit_rel": (0.0, 1e-3),
}


def test_quick_passes(result, meets_pinned):
    assert result.passed, result.message
    meets_pinned(result, PINNED)


def test_sensitivity_table_has_the_variants(result):
    labels = [r["variant"] for r in result.table if r["part"] == "sensitivity"]
    for name in EXPECTED:
        assert name in labels, name
    assert labels == [v[0] for v in sensitivity_variants()]
    ok = [r for r in result.table if r["part"] == "sensitivity" and not r.get("error")]
    assert all(math.isfinite(r["logdec"]) for r in ok)


def test_consistency(result):
    m = result.metrics
    sens = {r["variant"]: r for r in result.table if r["part"] == "sensitivity"}
    # the case-default row is the rated-speed least-stable mode of the Campbell part (same model,
    # same bearing linearisation): equal to round-off of the eigen-solver (1e-9 in log dec)
    assert abs(sens["case default"]["logdec"] - m["original_6300_logdec"]) <= 1e-9
    # rotor modal damping 0.5 % is the case's own value: same model as the default
    assert abs(sens["rotor modal damping 0.5 % (case)"]["logdec"] - m["original_6300_logdec"]) <= 1e-9
    # more structural damping cannot make the mode less stable (the rotor term of the exact split
    # is V^H C_r V >= 0 and grows with zeta); allow eigen round-off
    assert (sens["rotor modal damping 0"]["logdec"] <= sens["rotor modal damping 0.5 % (case)"]["logdec"]
            <= sens["rotor modal damping 2 %"]["logdec"])
    # per-element split sums to the log dec (judged metric) and the per-bearing terms are in the table
    en = {r["element"]: r["logdec_contribution"] for r in result.table if r["part"] == "energy"}
    assert abs(en["coupling_end"] - m["logdec_share_coupling_end"]) <= 1e-12
    assert abs(sum(v for k, v in en.items() if k.startswith("coupling_end pad")) - en["coupling_end"]) <= 1e-3
