"""The quick coeff-frequency study passes, carries its judged checks, and draws its figures."""

import math

import pytest

from tpjb.validation import registry as study
from tpjb.validation.plots.coefficients import coeff_frequency_figures


@pytest.fixture(scope="module")
def result():
    return study.run_study("coeff-frequency", quick=True)


def test_quick_study_passes_with_its_checks(result):
    assert result.passed, result.message
    assert set(result.tolerances) <= set(result.metrics)
    for k, tol in result.tolerances.items():
        assert abs(result.metrics[k] - result.targets.get(k, 0.0)) <= tol, k
    # the brief's minimum: >= 4 whirl ratios for the default and the rigid pivot, an order check
    for tag in ("default", "rigid"):
        judged = [k for k in result.tolerances if k.startswith(f"td_{tag}_r") and k.endswith("_z_err")]
        assert len(judged) >= 4, judged
        assert any(k.startswith(f"td_{tag}_r") and k.endswith("_order") for k in result.tolerances)
        assert f"td_{tag}_sign_mismatches" in result.tolerances
        assert f"{tag}_series_c0" in result.tolerances


def test_reduced_table_covers_every_pivot_and_ratio(result):
    rows = [r for r in result.table if r["part"] == "reduced"]
    for tag in ("default", "rigid", "sphere1in"):
        ratios = sorted(r["whirl_ratio"] for r in rows if r["pivot"] == tag)
        assert ratios == [0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]


def test_zero_crossing_is_a_sign_change_of_the_reduced_damping(result):
    # Independent of the root finder: Cxx from the table rows on either side of the crossing.
    rows = {r["whirl_ratio"]: r for r in result.table
            if r["part"] == "reduced" and r["pivot"] == "default"}
    r0 = result.metrics["default_cxx_zero_crossing_ratio"]
    below = max(r for r in rows if r < r0)
    above = min(r for r in rows if r > r0)
    assert rows[below]["cxx"] < 0.0 < rows[above]["cxx"]
    assert result.metrics["rigid_cxx_crossings"] == 0.0


def test_time_domain_work_has_the_sign_of_the_damping(result):
    # W = -pi A^2 omega Cxx for a straight x orbit: at 0.1 Omega the default-pivot film feeds the
    # journal (W > 0), the rigid-pivot film absorbs energy (W < 0). Signs only: magnitudes are judged
    # in the study through the impedance error.
    row = {r["pivot"]: r for r in result.table
           if r["part"] == "time-domain" and math.isclose(r["whirl_ratio"], 0.1)}
    assert row["default"]["work_x_td"] > 0.0 and row["default"]["cxx_td"] < 0.0
    assert row["rigid"]["work_x_td"] < 0.0 and row["rigid"]["cxx_td"] > 0.0


def test_figures_are_drawn(result, tmp_path):
    paths = coeff_frequency_figures(result, tmp_path)
    assert len(paths) == 2
    for p in paths:
        assert (tmp_path / p.split("/")[-1]).stat().st_size > 10_000
