"""The instability-growth study (quick): three routes agree on the original compressor's growing
mode, and the free whirl's end is reported."""

import math

import pytest

from tpjb.validation.studies.stability import instability_growth as ig


@pytest.fixture(scope="module")
def quick_result():
    return ig.run(quick=True)


def test_three_routes_agree_on_the_growing_mode(quick_result):
    r = quick_result
    assert r.passed, r.message
    # the mode grows by every route (sigma > 0), and the fit used several cycles
    for route in ("linear", "jacobian", "transient"):
        assert r.metrics[f"sigma_{route}_6300"] > 0
    assert r.metrics["fit_peaks_6300"] >= 5


def test_free_whirl_outcome_is_reported(quick_result):
    r = quick_result
    out = [row for row in r.table if row["part"] == "outcome"]
    assert out and math.isfinite(r.metrics["outcome_time_s"])
    # the whirl grows past the linear fit window (2e-3 C_b) before the run ends
    assert max(row["max_radius_pct_coupling_end"] for row in out) > 100 * ig.FIT_LIMIT


def test_figure_is_written(quick_result, tmp_path):
    paths = ig.instability_growth_figures(quick_result, tmp_path)
    assert len(paths) == 1 and (tmp_path / "instability_growth.png").stat().st_size > 0
