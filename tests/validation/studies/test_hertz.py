"""The quick `hertz` validation study passes, and every judged metric is within its tolerance."""

import functools
import math

from tpjb.validation.registry import available, run_study


@functools.lru_cache(maxsize=None)
def quick():
    """The quick study runs once per test session."""
    return run_study("hertz", quick=True)


def test_hertz_study_quick_passes():
    assert "hertz" in available()
    r = quick()
    assert r.passed, r.message
    for name, tol in r.tolerances.items():
        assert abs(r.metrics[name]) <= tol, name
    # the 1-in sphere deflection estimate is judged (not only reported), and the drop test actually ran
    assert "model_deflection_error_mil" in r.tolerances and "restitution_error" in r.tolerances
    assert any(row["test"] == "drop" for row in r.table)
    assert r.seconds < 30.0  # "quick" means seconds; 30 s is generous for a shared 2-core machine


def test_hertz_rows_match_closed_forms_written_here():
    """The study's table against closed forms derived here, not taken from the study or the model.

    Sphere (radius R) on a flat, both steel (E = 2.07e11 Pa, nu = 0.3; the study's inputs):
    approach delta = (9 F^2 / (16 R E*^2))^(1/3) with E* = E / (2 (1 - nu^2)) (Hertz); both sides
    evaluate closed forms, so round-off only: 1e-12.
    Drop of a mass m at speed v0 onto F = K a^1.5 (no damping): energy 1/2 m v^2 + 2/5 K a^2.5 is
    conserved, so a_max = (5 m v0^2 / (4 K))^(2/5) and the contact lasts
    t_c = 2 (a_max / v0) int_0^1 dx / sqrt(1 - x^2.5), a Beta function (below); bound: the
    study's integrator tolerance 1e-9 (its event location and step error)."""
    import pytest
    from scipy.special import beta

    from tpjb.reference.units import INCH, LBF, MIL

    r = quick()
    E, nu = 2.07e11, 0.3
    e_star = E / (2 * (1 - nu**2))
    rows = [row for row in r.table if row["test"] == "sphere R = 1 in on flat, steel"]
    assert len(rows) == 5
    for row in rows:
        f = row["load_lbf"] * LBF
        delta = (9 * f**2 / (16 * INCH * e_star**2)) ** (1 / 3)
        assert abs(row["approach_mil"] * MIL / delta - 1.0) <= 1e-12
    # int_0^1 (1 - x^p)^(-1/2) dx = B(1/p, 1/2) / p (substitute u = x^p), p = 5/2; 2 x it = 2.943
    integral = beta(0.4, 0.5) / 2.5
    assert 2 * integral == pytest.approx(2.9432, abs=1e-4)     # the classical Hertz impact factor
    drops = [row for row in r.table if row["test"] == "drop"]
    assert drops
    for row in drops:
        m, v0, K = row["mass_kg"], row["v0_m_s"], row["K_N_m1.5"]
        a_max = (5 * m * v0**2 / (4 * K)) ** 0.4
        assert abs(row["a_max_um"] * 1e-6 / a_max - 1.0) <= 1e-9
        assert abs(row["contact_time_us"] * 1e-6 / (2 * a_max / v0 * integral) - 1.0) <= 1e-9
