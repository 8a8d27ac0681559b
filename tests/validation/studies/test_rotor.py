"""The quick rotor validation studies pass, with every judged metric within its tolerance."""

import functools
import math

import pytest

from tpjb.validation.registry import available, run_study


@pytest.mark.parametrize("name", ["rotor-beam", "rotor-gyroscopic", "rotor-jeffcott"])
def test_rotor_study_quick_passes(name):
    assert name in available()
    r = quick(name)
    assert r.passed, r.message
    assert r.tolerances, "a study must judge its metrics"
    for key, tol in r.tolerances.items():
        assert abs(r.metrics[key] - r.targets.get(key, 0.0)) <= tol, key
    assert r.table
    r.to_dict()
    assert r.seconds < 30.0  # "quick" means seconds; 30 s is generous for a shared 2-core machine


def test_rotor_beam_reports_the_observed_order():
    r = quick("rotor-beam")
    # shear-deformable beam: eigenvalue error O(h^2) (see the study docstring)
    assert 1.7 <= r.metrics["observed_order"] <= 2.3
    assert any(row["case"].startswith("convergence") for row in r.table)


@functools.lru_cache(maxsize=None)
def quick(name):
    """Each quick study runs once per test session."""
    return run_study(name, quick=True)


def _euler_bernoulli_free_roots(n):
    """beta_k L of a free-free Euler-Bernoulli beam: the roots of cos(x) cosh(x) = 1 above 0, one
    in each interval (k pi, (k + 1) pi), k = 1..n, near (k + 1/2) pi (cos(x) cosh(x) - 1 is
    (-1)^k cosh(k pi) - 1 at the ends: a sign change), found here by bracketing."""
    from scipy.optimize import brentq

    f = lambda x: math.cos(x) * math.cosh(x) - 1.0    # noqa: E731
    return [brentq(f, k * math.pi, (k + 1.0) * math.pi, xtol=1e-14) for k in range(1, n + 1)]


def test_rotor_beam_slender_free_free_matches_euler_bernoulli_roots():
    """Independent of the study's reference module: the FE model of a slender steel shaft (L/D =
    100) against omega_k = (beta_k L)^2 sqrt(E I / (rho A)) / L^2 with beta_k L from the frequency
    equation cos cosh = 1 (4.7300, 7.8532, 10.9956, 14.1372). Bound: the FE O(h^2) error at 40
    elements (about 1e-3, the study's convergence run) plus the physical shear and rotary-inertia
    lowering, to first order (beta_k r)^2 (1 + E / (kappa G)) / 2 with r = D / 4, which is computed
    here and is below 2.5e-3 for the 4th mode: |FE / EB - 1| <= 1e-3 + that term (x 1.5 for the
    neglected higher orders)."""
    from tpjb.nonlinear.rotor import Material, shear_coefficient
    from tpjb.validation.studies.rotor import beam as bm

    L, D = 1.0, 0.01
    mat = Material()
    A, I = math.pi * D**2 / 4, math.pi * D**4 / 64
    roots = _euler_bernoulli_free_roots(4)
    assert roots[0] == pytest.approx(4.730040745, rel=1e-9)      # the classical first root
    eb = [(x / L) ** 2 * math.sqrt(mat.youngs_modulus * I / (mat.density * A)) for x in roots]
    fe = bm.fe_frequencies(L, D, 40, "free")
    kappa = shear_coefficient(D, 0.0, mat.poisson)
    for k, (w_fe, w_eb, x) in enumerate(zip(fe, eb, roots)):
        shear = 0.5 * (x / L * D / 4) ** 2 * (1 + mat.youngs_modulus / (kappa * mat.shear_modulus))
        assert shear < 2.5e-3
        assert abs(w_fe / w_eb - 1.0) <= 1e-3 + 1.5 * shear, k


def test_rotor_beam_pinned_frequencies_follow_the_first_order_timoshenko_correction():
    """The study's L/D = 10 pinned-pinned FE frequencies (its table) against a route other than its
    reference: Euler-Bernoulli (k pi / L)^2 sqrt(E I / (rho A)) lowered by the first-order Rayleigh
    and shear correction, omega ~ omega_EB (1 - (k pi r / L)^2 (1 + E / (kappa G)) / 2), r = D / 4.
    Bound: FE error 5e-3 (the study's target at 40 elements) plus the neglected second-order term,
    bounded by 2 c^2 with c the first-order correction (c <= 0.1 here)."""
    from tpjb.nonlinear.rotor import Material, shear_coefficient

    r = quick("rotor-beam")
    rows = [row for row in r.table if row["case"] == "pinned-pinned L/D=10"]
    assert [row["mode"] for row in rows] == [1, 2, 3, 4]
    L, D, mat = 1.0, 0.10, Material()
    A, I = math.pi * D**2 / 4, math.pi * D**4 / 64
    kappa = shear_coefficient(D, 0.0, mat.poisson)
    for row in rows[:2]:
        k = row["mode"]
        w_eb = (k * math.pi / L) ** 2 * math.sqrt(mat.youngs_modulus * I / (mat.density * A))
        c = 0.5 * (k * math.pi * D / 4 / L) ** 2 * (1 + mat.youngs_modulus / (kappa * mat.shear_modulus))
        assert c <= 0.1
        w_fe = 2 * math.pi * row["fe_hz"]
        assert abs(w_fe / (w_eb * (1 - c)) - 1.0) <= 5e-3 + 2 * c**2, k


def test_rotor_jeffcott_response_is_the_textbook_closed_form():
    """The study's table against |X| = m e Omega^2 / sqrt((k - M Omega^2)^2 + (c Omega)^2) and
    phase -atan2(c Omega, k - M Omega^2), written here with M = disk 50 kg + shaft (0.5 m of
    D = 0.1 m at 1 kg/m^3), k = 2 x 5e6 N/m, c = 2 x 2e3 N s/m, m e = 1e-4 kg m (the study's
    docstring inputs). Bound: the study's 1e-4 (its residual shaft flexibility x resonance Q)."""
    r = quick("rotor-jeffcott")
    M = 50.0 + 1.0 * math.pi * 0.1**2 / 4 * 0.5
    k, c, me = 2 * 5e6, 2 * 2e3, 1e-4
    wn = math.sqrt(k / M)
    assert len(r.table) == 15
    for row in r.table:
        w = row["speed_ratio"] * wn
        amp = me * w**2 / math.hypot(k - M * w**2, c * w)
        phase = -math.atan2(c * w, k - M * w**2)
        assert abs(row["model_amplitude_m"] / amp - 1.0) <= 1e-4
        assert abs(math.radians(row["model_phase_deg"]) - phase) <= 1e-4
