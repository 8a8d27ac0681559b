"""The paper calibration: the evidence's residual rules, the peak refinement and fall-off rule the
items are read with, and that the case files carry exactly the recorded readings.

Independent references: closed-form parabolas and a Lorentzian peak (the refinement's error order),
hand-made response tails (the fall-off rule), the case files themselves against the record, and
the bearing model recomputed against the recorded 1987 damping.
"""

import math

import numpy as np
import pytest

from tpjb.reference import cases
from tpjb.validation.calibration import paper_items as pi
from tpjb.validation.calibration import paper_record as rec
from tpjb.validation.calibration.paper_evidence import BY_KEY, EVIDENCE, FLAG_MISS, Evidence, objective
from tpjb.validation.studies.compressor.paper_calibration import BUILT_IN, differences, frozen_differences


def test_residual_rules_of_values_bands_and_flags():
    v = Evidence("v", "", "value", 21.0, 2.0, "%")
    assert v.residual(25.0) == pytest.approx(2.0) and v.residual(20.0) == pytest.approx(-0.5)
    b = Evidence("b", "", "band", (4000.0, 4300.0), 150.0, "rpm")
    assert b.residual(4100.0) == 0.0 and b.residual(4000.0) == 0.0
    assert b.residual(3700.0) == pytest.approx(-2.0) and b.residual(4450.0) == pytest.approx(1.0)
    f = Evidence("f", "", "flag", True, 1.0, "")
    assert f.residual(True) == 0.0 and f.residual(False) == FLAG_MISS
    assert math.isnan(v.residual(None))
    assert objective({"C2.shift1": 25.0, "C4.stable": False, "C6.loaded": 0.1}) == pytest.approx(
        2.0**2 + FLAG_MISS**2 + 2.0**2)
    assert len(BY_KEY) == len(EVIDENCE)            # unique keys


def test_refined_peak_is_exact_for_a_parabola_and_third_order_for_a_smooth_peak():
    s = np.arange(3000.0, 5001.0, 100.0)
    assert pi.refined_peak(s, 5.0 - 1e-6 * (s - 4123.4) ** 2) == pytest.approx((4123.4, 5.0), rel=1e-12)

    def err(h):
        g = np.arange(3000.0, 5000.0 + h / 2, h)
        return abs(pi.refined_peak(g, 1.0 / ((g - 4037.0) ** 2 + 300.0**2))[0] - 4037.0)

    e1, e2 = err(100.0), err(50.0)
    # the vertex of the local parabola is off by O(h^3) (the cubic term of the peak's expansion):
    # halving the step must gain at least a factor 2^2.5
    assert e2 < e1 / 2**2.5 and e1 < 5.0
    assert pi.refined_peak(s, s) == (5000.0, 5000.0)          # a peak at the end stays there


def test_fall_off_rule():
    peak = 1.0
    assert pi.falls_off(np.linspace(peak, 0.6, 20))
    assert not pi.falls_off(np.linspace(peak, 0.95, 20))                    # no visible drop
    tail = np.linspace(peak, 0.6, 20)
    tail[10:12] += 0.05          # a bump 2.9 % above the running minimum (steps of 2.1 %)
    assert not pi.falls_off(tail)
    tail = np.linspace(peak, 0.6, 20)
    tail[10] += 0.03             # a ripple 0.9 % above the running minimum
    assert pi.falls_off(tail)
    assert not pi.falls_off(np.r_[np.linspace(peak, 0.5, 10), np.linspace(0.5, 0.89, 10)])


def test_differences_compare_to_a_relative_tolerance():
    assert differences({"a": (1.0, 2.0)}, {"a": (1.0, 2.0 * (1 + 1e-12))}) == []
    assert differences({"a": (1.0, 2.0)}, {"a": (1.0, 2.1)}) == ["[a][1]: 2.0 vs 2.1"]
    assert differences({"a": 1}, {"b": 1}) == ["[a] missing", "[b] missing"]


@pytest.mark.parametrize("reading, names", [(rec.CALIBRATED, BUILT_IN),
                                             (rec.PRIOR, tuple(f"{n}_prior" for n in BUILT_IN))])
def test_case_files_carry_the_recorded_readings(reading, names):
    """The built-in cases are what the calibrated record builds and the prior variants what the
    prior record builds: no input differs beyond 1e-9 relative."""
    assert frozen_differences(reading, names) == []
    assert frozen_differences(rec.CALIBRATED if reading is rec.PRIOR else rec.PRIOR, names) != []


def test_prior_variants_extend_the_built_in_cases():
    for n in BUILT_IN + ("compressor_alternate", "compressor_original_bearings",
                         "compressor_alternate_bearings"):
        c = cases.load(f"{n}_prior")
        assert c.bases and c.bases[0].endswith(f"{n}.toml")


def test_recorded_1987_damping_is_the_calibrated_bearing_models():
    """The 1987 response's damping in the case files is the calibrated bearing model's own
    synchronous direct damping at 6300 rpm, to the recorded rounding (0.05 lbf s/in) plus the
    Newton/finite-difference reproducibility of the coefficients (1e-6 relative)."""
    got = pi.bearing_model_damping(cases.load("compressor_original"))
    for name, lbf_s_in in rec.CALIBRATED.damping_1987_values.items():
        assert got[name] / 175.126835246 == pytest.approx(lbf_s_in, abs=0.05 + 1e-6 * lbf_s_in)


def test_quick_study_reports_every_item_for_both_readings():
    """The study computes every item from the case files for both readings; its software checks
    pass (the files are the record; the committed fit does not worsen J), and its calibration rows
    carry each item's residual in the item's unit = normalised residual x tolerance."""
    from tpjb.validation.studies.compressor.paper_calibration import run

    r = run(quick=True)
    assert r.passed, r.message
    # the judged checks with their expected values written here: the case files are the record
    # (no input differs, counts 0) and the committed fit does not worsen J (gain min(0, J_p - J_c) = 0)
    assert set(r.tolerances) == {"frozen_mismatches", "prior_frozen_mismatches", "objective_gain"}
    assert r.metrics["frozen_mismatches"] == 0.0 and r.metrics["prior_frozen_mismatches"] == 0.0
    assert r.metrics["objective_gain"] == 0.0
    # and J is the sum of the squared normalised residuals the study reports, an item that could
    # not be computed (NaN) counting 10^2 (a sum of 13 squares: rounding ~13 eps, checked at 1e-12)
    res = [r.metrics[f"residual_{e.key}"] for e in EVIDENCE]
    assert r.metrics["objective_calibrated"] == pytest.approx(
        sum(100.0 if math.isnan(v) else v * v for v in res), rel=1e-12)
    assert [row.item.split(" ")[0] for row in r.calibration] == [e.key for e in EVIDENCE]
    items = {row["item"]: row for row in r.table if row["part"] == "items"}
    for row in r.calibration:
        key = row.item.split(" ")[0]
        e = BY_KEY[key]
        if e.kind != "flag":
            assert row.residual["calibrated"] == pytest.approx(items[key]["residual_calibrated"] * e.tolerance,
                                                               abs=1e-3 * e.tolerance)
    assert r.metrics["objective_calibrated"] <= r.metrics["objective_prior"]
