"""Study stability-pad-dofs (quick: compressor at 6300 rpm): passes, and its judged metrics and the
reported first forward/backward modes are consistent with the routes' stated properties."""

import math

import pytest

from tpjb.validation.registry import run_study


@pytest.fixture(scope="module")
def result():
    return run_study("stability-pad-dofs", quick=True)


# Expected value and bound of each judged check, written here (a drifting study tolerance fails):
PINNED = {
    # on rigid ground eliminating the pad DOFs of e^{lt} motion is exact: eigen-solver and
    # Newton (1e-11) roundoff of the 504-state padded matrix, 1e-7 relative
    "exact_rigid_max_rel": (0.0, 1e-7),
    # with the casing the reduced route leaves out the pad inertia load on the moving housing:
    # 10 pads of 0.6-1.1 kg against a 22,700 kg casing, a 1e-3 effect at most
    "exact_casing_max_rel": (0.0, 1e-3),
    # classical route = first-order in Re(l) correction; judged only where the predicted
    # |delta l| / |l| <= 0.5 % on lightly damped modes: frequency 0.2 %, log dec 0.01
    "classical_freq_rel": (0.0, 2e-3), "classical_logdec_abs": (0.0, 0.01),
}


def test_quick_passes(result, meets_pinned):
    assert result.passed, result.message
    meets_pinned(result, PINNED)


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
