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
def test_committed_case_files_are_the_fitted_layout(variant):
    path = fc.CASES_DIR / f"compressor_{variant}.toml"
    assert path.read_text() == fc.to_toml(fc.raw_case(fc.FITTED, variant), fc.HEADER)


def test_toml_writer_round_trips(tmp_path):
    paths = fc.write_cases(tmp_path)
    for p in paths:
        doc = tomllib.loads(Path(p).read_text())
        assert doc == fc.raw_case(fc.FITTED, doc["case"]["name"].split("_", 1)[1])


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
    # FITTED rounds masses to 0.01 lbm and lengths to 0.01 in
    assert lay.m_c == pytest.approx(fc.FITTED.m_c, abs=0.01)
    assert lay.m_i == pytest.approx(fc.FITTED.m_i, abs=0.01)
    assert lay.reduced_length == pytest.approx(fc.FITTED.reduced_length, abs=0.01)
    assert ev["shift1"] == pytest.approx(0.21, abs=1e-3)
