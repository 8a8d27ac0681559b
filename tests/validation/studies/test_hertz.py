"""The quick `hertz` validation study passes, and every judged metric is within its tolerance."""

from tpjb.validation.registry import available, run_study


def test_hertz_study_quick_passes():
    assert "hertz" in available()
    r = run_study("hertz", quick=True)
    assert r.passed, r.message
    for name, tol in r.tolerances.items():
        assert abs(r.metrics[name]) <= tol, name
    # the 1-in sphere deflection estimate is judged (not only reported), and the drop test actually ran
    assert "model_deflection_error_mil" in r.tolerances and "restitution_error" in r.tolerances
    assert any(row["test"] == "drop" for row in r.table)
    assert r.seconds < 30.0  # "quick" means seconds; 30 s is generous for a shared 2-core machine
