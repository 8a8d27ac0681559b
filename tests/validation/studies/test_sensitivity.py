"""Quick versions of the sensitivity studies pass, carry their key checks, and plot from their tables."""

import math
from pathlib import Path

import pytest

from tpjb.reference.units import LBF
from tpjb.validation import registry as study


def _judged(r):
    """Every tolerance belongs to a metric and the metric meets it (the study's own rule)."""
    assert set(r.tolerances) <= set(r.metrics)
    for k, tol in r.tolerances.items():
        assert abs(r.metrics[k] - r.targets.get(k, 0.0)) <= tol, k


@pytest.fixture(scope="module")
def pivot():
    return study.run_study("pivot-sensitivity", quick=True)


@pytest.fixture(scope="module")
def cavitation():
    return study.run_study("cavitation-sensitivity", quick=True)


@pytest.fixture(scope="module")
def inputs():
    return study.run_study("input-sensitivity", quick=True)


def test_pivot_sensitivity_passes_with_its_checks(pivot):
    assert pivot.passed, pivot.message
    _judged(pivot)
    for key in ("table1_hertz_k0yy_order_violations", "table1_flexure_k0xx_order_violations",
                "table1_series_static", "table1_series_sync", "table1_rigid_limit_order",
                "table1_rigid_limit_ratio"):
        assert key in pivot.tolerances, key
    # the headline is reported, not judged
    assert "table1_sphere1in_vs_default_kyy_pct" in pivot.metrics
    assert "table1_sphere1in_vs_default_kyy_pct" not in pivot.tolerances
    labels = {r["pivot"] for r in pivot.table}
    assert {"rigid", "default", "sphere R=1 in"} <= labels


def test_one_inch_sphere_deflects_about_1p3_mil_at_1000_lbf(pivot):
    # The design estimate: a 1-in steel sphere on a flat deflects about 1.3 mil at 1000 lbf. The row reports
    # the approach at the loaded pad's own load; Hertz a ~ f^(2/3) carries it to 1000 lbf
    # (independent of the study: only the law's exponent). 10 % band: "about".
    row = next(r for r in pivot.table if r["pivot"] == "sphere R=1 in")
    a_1000 = row["approach_mil"] * (1000.0 * LBF / row["pad_load"]) ** (2.0 / 3.0)
    assert a_1000 == pytest.approx(1.3, rel=0.1)


def test_cavitation_sensitivity_passes_with_its_checks(cavitation):
    assert cavitation.passed, cavitation.message
    _judged(cavitation)
    for state in ("static", "squeeze25"):
        for key in ("pressure_monotone_violation", "pressure_lipschitz_violation",
                    "cavitated_set_not_nested", "capacity_decrease", "no_cavitation_limit_film",
                    "force_lipschitz_ratio", "pad_load_increase"):
            assert f"{state}_{key}" in cavitation.tolerances, (state, key)
    assert "eq1000lbf_no_cavitation_limit_equilibrium" in cavitation.tolerances
    p = sorted({r["p_cav_bar"] for r in cavitation.table if r["kind"] == "equilibrium"})
    assert p[0] == -math.inf and 0.0 in p


def test_suction_pulls_unloaded_pads_inward_during_whirl(cavitation):
    # Armentrout 2022: suction is the mechanism that pulls pads off their pivots. At the whirl instant the
    # unloaded pads' film load must fall as p_cav falls (exact, LCP comparison principle) and be
    # negative (pulling) once suction is allowed: the Reynolds film (p >= 0) cannot pull.
    m = cavitation.metrics
    assert m["squeeze25_unloaded_pad_film_load_0bar"] >= 0.0
    assert m["squeeze25_unloaded_pad_film_load_1bar"] < 0.0
    assert m["squeeze25_unloaded_pad_film_load_inf"] < m["squeeze25_unloaded_pad_film_load_1bar"]


def test_input_sensitivity_passes_with_its_invariants(inputs):
    assert inputs.passed, inputs.message
    _judged(inputs)
    for key in ("speed_viscosity_invariance_2", "speed_viscosity_invariance_1p37",
                "load_viscosity_invariance_2", "load_viscosity_invariance_1p37",
                "clearance_similarity_invariance", "zero_frequency_thickness_invariance",
                "cells_change_40_80"):
        assert key in inputs.tolerances, key
    names = {r["input"] for r in inputs.table}
    assert {"set clearance", "viscosity", "preload", "pad thickness", "pad density",
            "pivot offset", "cells"} <= names


def test_figures_are_drawn(pivot, cavitation, inputs, tmp_path):
    from tpjb.validation.plots import sensitivity as ps

    paths = (ps.pivot_sensitivity_figures(pivot, tmp_path)
             + ps.cavitation_sensitivity_figures(cavitation, tmp_path)
             + ps.input_sensitivity_figures(inputs, tmp_path))
    assert len(paths) == 5
    for p in paths:
        assert Path(p).parent == tmp_path and Path(p).stat().st_size > 1000   # a real PNG
