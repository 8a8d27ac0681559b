"""The quick rotor validation studies pass, with every judged metric within its tolerance."""

import pytest

from tpjb.validation.registry import available, run_study


@pytest.mark.parametrize("name", ["rotor-beam", "rotor-gyroscopic", "rotor-jeffcott"])
def test_rotor_study_quick_passes(name):
    assert name in available()
    r = run_study(name, quick=True)
    assert r.passed, r.message
    assert r.tolerances, "a study must judge its metrics"
    for key, tol in r.tolerances.items():
        assert abs(r.metrics[key] - r.targets.get(key, 0.0)) <= tol, key
    assert r.table
    r.to_dict()
    assert r.seconds < 30.0  # "quick" means seconds; 30 s is generous for a shared 2-core machine


def test_rotor_beam_reports_the_observed_order():
    r = run_study("rotor-beam", quick=True)
    # shear-deformable beam: eigenvalue error O(h^2) (see the study docstring)
    assert 1.7 <= r.metrics["observed_order"] <= 2.3
    assert any(row["case"].startswith("convergence") for row in r.table)
