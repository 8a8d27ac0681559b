"""Quick versions of the coefficient studies must pass; each metric within its stated tolerance."""

import pytest

from tpjb.validation import registry as study


@pytest.mark.parametrize("name", ["coeff-consistency", "coeff-tilting-pad", "coeff-fixed-geometry",
                                  "coeff-vs-2d"])
def test_quick_study_passes(name):
    r = study.run_study(name, quick=True)
    assert r.passed, r.message
    assert r.tolerances and set(r.tolerances) <= set(r.metrics)
    for k, tol in r.tolerances.items():
        assert abs(r.metrics[k]) <= tol, k
    assert r.table


def test_fixed_geometry_error_is_the_short_bearing_truncation():
    # The 1-D vs Ocvirk difference must scale like (L/D)^2: doubling L/D multiplies it by ~4
    # (accepted 2.5 ... 6: the eps-dependent factor and the grid error shift it a little).
    from tpjb.validation.studies.coefficients import fixed_geometry as fg

    a, b = fg.compare(0.05, 720), fg.compare(0.1, 720)
    assert 2.5 <= b["k_error"] / a["k_error"] <= 6.0
    assert 2.5 <= b["c_error"] / a["c_error"] <= 6.0
