"""Study stability-pad-dofs (quick: compressor at 6300 rpm): passes, and its judged metrics and the
reported first forward/backward modes are consistent with the routes' stated properties."""

import math

import pytest

from tpjb.validation.registry import run_study


@pytest.fixture(scope="module")
def result():
    return run_study("stability-pad-dofs", quick=True)


def test_quick_passes(result):
    assert result.passed, result.message
    for k, tol in result.tolerances.items():
        assert abs(result.metrics[k]) <= tol, k


def test_first_modes_reported_by_every_route(result):
    m = result.metrics
    for label in ("first_forward", "first_backward"):
        for route in ("pad_dofs", "exact_reduced", "classical", "synchronous"):
            assert math.isfinite(m[f"{label}_cpm_{route}"]), (label, route)
            assert math.isfinite(m[f"{label}_logdec_{route}"]), (label, route)
        # exact reduced route = pad DOFs up to the pad-inertia term of the moving casing (study's
        # exact_casing tolerance, 1e-3 of |lambda|; log dec of a mode at ~2000-2500 cpm: 2 pi x 1e-3 / zeta-scale)
        assert abs(m[f"{label}_cpm_exact_reduced"] / m[f"{label}_cpm_pad_dofs"] - 1) <= 1e-3
        assert abs(m[f"{label}_logdec_exact_reduced"] - m[f"{label}_logdec_pad_dofs"]) <= 2 * math.pi * 1e-3
    assert m["first_forward_cpm_pad_dofs"] > 0 and m["first_backward_cpm_pad_dofs"] > 0
    assert len(result.table) >= 4
