"""The compressor calibration (`tpjb.validation.calibration.compressor_fit`): layout, statics,
impeller inertia model, fit and the case files it writes.

Independent routes: statics by the hand lever rule over element and disk weights
(`tpjb.reference.analytic_rotor.simple_support_loads`); a thin uniform annulus for the impeller
inertia model; the committed case files against the text the fit's layout generates.
"""

import math
import tomllib
from dataclasses import replace
from pathlib import Path

import pytest

from tpjb.nonlinear.rotor import rotor_mass
from tpjb.reference import cases
from tpjb.reference.analytic_rotor import simple_support_loads
from tpjb.reference.units import LB, LBF
from tpjb.validation.calibration import compressor_fit as fc


@pytest.mark.parametrize("name", ["compressor_original", "compressor_reduced"])
def test_fe_statics_equal_the_lever_rule(name):
    # determinate supports and a consistent load vector: equal to round-off (1e-9 relative)
    mach = cases.load(name).machine
    fe = fc.static_bearing_loads(mach)
    hand = simple_support_loads(mach)           # negative = downward
    for k in hand:
        assert fe[k] == pytest.approx(-hand[k], rel=1e-9)


def test_impeller_inertia_model_reproduces_a_thin_uniform_annulus():
    # backplate only (no cover/blades: eye beyond the tip), constant thickness, negligible hub
    t, ro, ri = 0.5, 19.75, 2.0
    shape = fc.ImpellerShape(eye_diameter=50.0, hub_od=2 * ri, bore=2 * ri - 1e-9, hub_length=1e-9,
                             t_hub=t, t_tip=t)
    m, ip, idd = shape.properties(n=400)
    m_exact = fc.STEEL_DENSITY_LB_IN3 * math.pi * (ro**2 - ri**2) * t
    # midpoint rule on rings of width 0.044 in: relative error ~ (h/r)^2 / 12 < 1e-5
    assert m == pytest.approx(m_exact, rel=1e-9)
    assert ip == pytest.approx(0.5 * m_exact * (ro**2 + ri**2), rel=1e-5)
    assert idd == pytest.approx(m_exact * ((ro**2 + ri**2) / 4 + t**2 / 12), rel=1e-5)


def test_solve_impeller_closes_weight_and_static_load():
    lay = fc.solve_impeller(replace(fc.Layout(), a_c=9.0, m_c=40.0))
    mach = fc.build_case(lay, "original").machine
    loads = fc.static_bearing_loads(mach)
    # brentq xtol 1e-5 in on the overhang; case files carry 6 significant digits
    assert rotor_mass(mach.rotor) / LB == pytest.approx(fc.TARGET_WEIGHT_LBM, abs=0.05)
    assert loads["impeller_end"] / LBF == pytest.approx(770.0, abs=0.1)
    assert loads["coupling_end"] / LBF == pytest.approx(-145.0, abs=0.1)


@pytest.mark.parametrize("variant", ["original", "reduced", "alternate"])
def test_committed_case_files_are_the_recorded_layouts(variant):
    """The built-in files are the text the generator writes for the calibrated record, and the
    prior variants, merged onto them, the full document of the reconstructed layout."""
    from tpjb.reference.cases.inherit import merge
    from tpjb.validation.calibration import paper_record as rec

    cal = rec.calibrated_provenance()
    path = fc.CASES_DIR / f"compressor_{variant}.toml"
    assert path.read_text() == fc.to_toml(fc.raw_case(fc.FITTED, variant, cal), fc.HEADER)
    prior = tomllib.loads((fc.CASES_DIR / f"compressor_{variant}_prior.toml").read_text())
    full = merge(fc.raw_case(fc.FITTED, variant, cal), {k: v for k, v in prior.items() if k != "case"})
    want = fc.raw_case(fc.RECONSTRUCTED, variant, rec.prior_provenance())
    assert {k: v for k, v in full.items() if k != "case"} == {k: v for k, v in want.items() if k != "case"}


def test_toml_writer_round_trips(tmp_path):
    paths = fc.write_cases(tmp_path, fc.RECONSTRUCTED)
    for p in paths:
        doc = tomllib.loads(Path(p).read_text())
        assert doc == fc.raw_case(fc.RECONSTRUCTED, doc["case"]["name"].split("_", 1)[1])


@pytest.mark.parametrize("a_c, a_i, length, position", [(9.0, 13.0, 6.0, 0.0), (11.24, 17.5, 12.52, 0.33),
                                                          (12.5, 15.0, 14.35, 0.0)])
def test_solve_masses_closes_the_statics_like_the_nested_root_search(a_c, a_i, length, position):
    """The closed-form masses close 625 lbm and 770 / -145 lbf on the FE statics, and agree with
    the independent route of `solve_coupling_mass` (two nested Brent searches on the overhang and
    the coupling mass, xtol 1e-5 in / 1e-4 lbm: masses to 0.01 lbm). The case text carries the
    masses to 6-7 significant digits (at most 5e-5 lbm off each), so the rebuilt rotor closes the
    weight to 1e-3 lbm and the loads to 1e-3 lbf (each mass's error times a lever arm below 2)."""
    lay = fc.solve_masses(replace(fc.Layout(), a_c=a_c, a_i=a_i, reduced_length=length,
                                  reduced_position=position))
    mach = fc.build_case(lay, "original").machine
    loads = fc.static_bearing_loads(mach)
    assert rotor_mass(mach.rotor) / LB == pytest.approx(625.0, abs=1e-3)
    assert loads["impeller_end"] / LBF == pytest.approx(770.0, abs=1e-3)
    assert loads["coupling_end"] / LBF == pytest.approx(-145.0, abs=1e-3)
    other = fc.solve_coupling_mass(replace(fc.Layout(), a_c=a_c, reduced_length=length,
                                           reduced_position=position), a_i)
    assert other.m_c == pytest.approx(lay.m_c, abs=0.01)
    assert other.m_i == pytest.approx(lay.m_i, abs=0.01)


def test_solve_masses_refuses_a_layout_without_positive_masses():
    with pytest.raises(ValueError, match="must be > 0"):
        fc.solve_masses(replace(fc.Layout(), a_c=13.0, a_i=10.0))   # impeller too close: m_c < 0


def test_criticals_are_mesh_converged():
    # halving the ~1 in elements must not move the shifts by more than 0.01 percentage point
    # (Timoshenko cubic elements converge as h^4; measured change < 1e-5 pp)
    a = fc.evaluate(fc.FITTED)
    b = fc.evaluate(replace(fc.FITTED, element_length=0.5))
    assert abs(a["shift1"] - b["shift1"]) < 1e-4
    assert abs(a["shift2"] - b["shift2"]) < 1e-4


@pytest.mark.slow
def test_fit_reproduces_the_committed_layout():
    lay, ev = fc.fit()
    # RECONSTRUCTED rounds masses to 0.01 lbm and lengths to 0.01 in
    assert lay.m_c == pytest.approx(fc.RECONSTRUCTED.m_c, abs=0.01)
    assert lay.m_i == pytest.approx(fc.RECONSTRUCTED.m_i, abs=0.01)
    assert lay.reduced_length == pytest.approx(fc.RECONSTRUCTED.reduced_length, abs=0.01)
    assert ev["shift1"] == pytest.approx(0.21, abs=1e-3)
