"""Quick versions of the sensitivity studies pass, carry their key checks, and plot from their tables."""

import math
from pathlib import Path

import pytest

from tpjb.reference.units import LBF
from tpjb.validation import registry as study


# Expected value and bound of every judged metric, written here (the studies' docstrings derive the
# same), so that a study whose tolerance or target drifts fails.
PINNED = {
    "pivot-sensitivity": {
        # a stiffer pivot gives a stiffer series spring at zero frequency: d kappa / d k_p =
        # (k_f / (k_f + k_p))^2 > 0, so no ordering violation (count 0)
        "*_k0xx_order_violations": (0.0, 0.0), "*_k0yy_order_violations": (0.0, 0.0),
        # series-spring identity Z_r = sum_k Z_f,k k_p,k / (Z_f,k + k_p,k) e_r e_r^T (exact for
        # massless pads); both sides are O(h^2) central differences of the same film (h = 1e-4
        # C_b, ~1e-7 apart): 1e-5
        "*_series_static": (0.0, 1e-5), "*_series_sync": (0.0, 1e-5),
        # Z = Z_f - Z_f^2 / k_p + O(k_p^-2): first-order approach to the rigid pivot (order 1 +-
        # 0.1 between k_p = 1e12 and 1e13 N/m) with an O(1) constant (0 ... 5)
        "*_rigid_limit_order": (1.0, 0.1), "*_rigid_limit_ratio": (2.5, 2.5)},
    "cavitation-sensitivity": {
        # LCP comparison principle: lowering p_cav lowers the pressure pointwise (monotone) and by
        # at most the change of p_cav (Lipschitz), with nested cavitated sets; roundoff 1e-9
        "*_pressure_monotone_violation": (0.0, 1e-9), "*_pressure_lipschitz_violation": (0.0, 1e-9),
        "*_cavitated_set_not_nested": (0.0, 0.0), "*_loaded_pads_cavitated_cells": (0.0, 0.0),
        # forces are sums of the pressures: the same signs, to force roundoff 1e-12 of the load
        "*_pad_load_increase": (0.0, 1e-12), "*_capacity_decrease": (0.0, 1e-12),
        "*_no_cavitation_limit_film": (0.0, 1e-12),
        # force change over p_cav change in [0, 1] (+ roundoff): target 0.5, half-width 0.5
        "*_force_lipschitz_ratio": (0.5, 0.5 + 1e-9),
        # a p_cav below every film pressure is the no-cavitation film: equilibria solved to 1e-9
        # of the load, compared to 1e-6
        "*_no_cavitation_limit_equilibrium": (0.0, 1e-6)},
    "input-sensitivity": {
        # exact similarity invariants of the film, pivot and pad equations: roundoff amplified by
        # Newton and central differences, 1e-9 (a broken scaling is O(lam - 1))
        "*_invariance_2": (0.0, 1e-9), "*_invariance_1p37": (0.0, 1e-9),
        "clearance_similarity_invariance": (0.0, 1e-9),
        # K(0), C(0) do not see pad thickness or density (no inertia at zero frequency): each
        # equilibrium is converged to 1e-9 in its tilt and K, C carry ~1e-8 difference noise: 1e-6
        "zero_frequency_thickness_invariance": (0.0, 1e-6),
        # grid convergence 40 -> 80 cells (second order): 1 %, an order below the 5-30 % input
        # uncertainties the study ranks
        "cells_change_40_80": (0.0, 0.01)},
}


@pytest.fixture(scope="module")
def pivot():
    return study.run_study("pivot-sensitivity", quick=True)


@pytest.fixture(scope="module")
def cavitation():
    return study.run_study("cavitation-sensitivity", quick=True)


@pytest.fixture(scope="module")
def inputs():
    return study.run_study("input-sensitivity", quick=True)


def test_pivot_sensitivity_passes_with_its_checks(pivot, meets_pinned):
    assert pivot.passed, pivot.message
    meets_pinned(pivot, PINNED["pivot-sensitivity"])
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


def test_cavitation_sensitivity_passes_with_its_checks(cavitation, meets_pinned):
    assert cavitation.passed, cavitation.message
    meets_pinned(cavitation, PINNED["cavitation-sensitivity"])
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


def test_input_sensitivity_passes_with_its_invariants(inputs, meets_pinned):
    assert inputs.passed, inputs.message
    meets_pinned(inputs, PINNED["input-sensitivity"])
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
