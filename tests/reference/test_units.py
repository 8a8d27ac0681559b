"""Units at the boundary: text with units -> SI, the bearing-engineering 'mil', ASTM D2161 SSU.

Expected values are exact unit definitions (1 in = 0.0254 m, 1 lbf = 4.4482216152605 N,
1 lb = 0.45359237 kg: the module's unit constants, themselves checked against those definitions in
tests/reference/test_unit_constants.py), published conversion factors and a published
conversion table, never outputs of the text parser under test. Tolerances of 1e-12 relative are
floating-point round-off only.
"""

from __future__ import annotations

import math

import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.reference import units
from tpjb.reference.units import INCH, LB, LBF, PSI

RTOL = 1e-12               # floating-point round-off only


@pytest.mark.parametrize("text, dimension, expected", [
    ("4.0 in", "length", 4.0 * INCH),
    ("5.0 inch", "length", 5.0 * INCH),
    ("1000 lbf", "force", 1000 * LBF),
    ("3600 rpm", "speed", 3600 * 2 * math.pi / 60),
    ("60 rev/s", "speed", 120 * math.pi),
    ("377 rad/s", "speed", 377.0),
    ("100 rpm/s", "angular_acceleration", 100 * 2 * math.pi / 60),
    ("3.0e-6 reyn", "dynamic_viscosity", 3.0e-6 * LBF / INCH**2),
    ("3.0e-6 lbf*s/in**2", "dynamic_viscosity", 3.0e-6 * LBF / INCH**2),
    ("68 deg", "angle", 68 * math.pi / 180),
    ("1000 lb", "mass", 1000 * LB),
    ("30.0e6 psi", "modulus", 30.0e6 * PSI),
    ("850 kg/m**3", "density", 850.0),
    ("150 degF", "temperature", (150 - 32) * 5 / 9 + 273.15),
    ("20 oz*in", "unbalance", 20 * LB / 16 * INCH),
    ("32 cSt", "kinematic_viscosity", 32e-6),
])
def test_to_si_matches_unit_definitions(text, dimension, expected):
    assert units.to_si(text, dimension) == pytest.approx(expected, rel=RTOL)


@pytest.mark.parametrize("text", ["1 mil", "1 mils", "1.0 thou"])
def test_mil_is_a_thousandth_of_an_inch_not_an_angular_mil(text):
    # pint's own "mil" is the angular mil (2 pi / 6400 rad); in bearing work it is 1e-3 in.
    assert units.to_si(text, "length") == pytest.approx(1e-3 * INCH, rel=RTOL)
    assert units.to_si("3.5 mil", "length") == pytest.approx(3.5e-3 * INCH, rel=RTOL)


def test_from_si_reports_in_mil_and_other_units():
    assert units.from_si(2.54e-5, "length", "mil") == pytest.approx(1.0, rel=RTOL)
    assert units.from_si(1000 * LBF, "force", "lbf") == pytest.approx(1000.0, rel=RTOL)
    assert units.from_si(120 * math.pi, "speed", "rpm") == pytest.approx(3600.0, rel=RTOL)


@pytest.mark.parametrize("text", ["60 Hz", "60 1/s", "60 / second"])
def test_angular_speed_needs_an_angle_unit(text):
    # pint reads Hz as rad/s; a shaft speed in Hz usually means rev/s: refuse the ambiguity.
    with pytest.raises(InputError, match="ambiguous"):
        units.to_si(text, "speed", field="operating.speed")


def test_plain_numbers():
    assert units.to_si(0.2, "dimensionless") == 0.2
    assert units.to_si(4.0, "length", default_unit="inch") == pytest.approx(4 * INCH, rel=RTOL)
    assert units.to_si(300.0, "temperature") == 300.0  # a bare temperature is kelvin
    with pytest.raises(InputError, match="length"):
        units.to_si(4.0, "length")  # a bare number is not a length


@pytest.mark.parametrize("text, dimension", [
    ("4 lbf", "length"), ("3600 in", "speed"), ("3.0e-6 in", "dynamic_viscosity"),
    ("150 degF", "length"), ("5 in", "temperature"),
])
def test_wrong_dimension_names_field_value_and_dimension(text, dimension):
    with pytest.raises(InputError) as info:
        units.to_si(text, dimension, field="geometry.diameter")
    msg = str(info.value)
    assert "geometry.diameter" in msg and repr(text) in msg and dimension.split("_")[0] in msg


@pytest.mark.parametrize("bad", ["4 furlongz", "in 4 ++", "nan in", "inf lbf", True, None])
def test_unparseable_or_non_finite_values_are_input_errors(bad):
    with pytest.raises(InputError):
        units.to_si(bad, "length" if not isinstance(bad, str) or "lbf" not in bad else "force")


def test_temperature_below_absolute_zero_is_rejected():
    with pytest.raises(InputError, match="absolute zero"):
        units.to_si("-500 degF", "temperature")


# ---- Saybolt Universal Seconds (ASTM D2161) -----------------------------------------------------
# Hydraulic Institute Engineering Data Book viscosity-conversion table, SSU at 100 F -> cSt (as
# tabulated in the `fluids` library, CalebBell/fluids, viscosity_scales['saybolt universal']).
# The table is printed to three significant figures (rounding up to 0.25 % at >= 20 cSt and 0.7 %
# at 7.4 cSt) and is a separate engineering compilation, not the D2161 equation itself (the
# equation's 100 SUS is 20.52 cSt; the table says 20.6, the approximation 0.226 t - 195/t says
# 20.65). 1 % is what a 3-figure, independently compiled table supports.
HI_TABLE = [(50.0, 7.4), (60.0, 10.3), (80.0, 15.7), (100.0, 20.6), (150.0, 32.1), (200.0, 43.2),
            (300.0, 65.0)]


@pytest.mark.parametrize("sus, cst", HI_TABLE)
def test_sus_to_cst_against_hydraulic_institute_table(sus, cst):
    assert units.cst_from_sus(sus, 100.0) == pytest.approx(cst, rel=0.01)


def test_d2161_linear_factors_above_75_cst():
    # ASTM D2161 section 5.2: above the table, SUS = B * cSt with B = 4.632 at 100 F and 4.664 at
    # 210 F. B is printed to three decimals, so one unit in the last place (1e-3) is allowed.
    nu = 1000.0
    assert units.sus_from_cst(nu, 100.0) / nu == pytest.approx(4.632, abs=1e-3)
    assert units.sus_from_cst(nu, 210.0) / nu == pytest.approx(4.664, abs=1e-3)


def test_d2161_equation_and_inverse():
    # The D2161 equation at 100 F, written out independently of the module:
    def sus100(nu):
        return 4.6324 * nu + (1.0 + 0.03264 * nu) / (
            (3930.2 + 262.7 * nu + 23.97 * nu**2 + 1.646 * nu**3) * 1e-5)
    for nu in (1.81, 5.0, 20.0, 31.89, 75.0, 500.0):
        assert units.sus_from_cst(nu, 100.0) == pytest.approx(sus100(nu), rel=RTOL)
        # inverse: brentq with xtol 1e-12 cSt, so 1e-10 relative is the solver's own accuracy
        assert units.cst_from_sus(sus100(nu), 100.0) == pytest.approx(nu, rel=1e-10)
    # other temperatures: SUS_t = (1 + 6.1e-5 (t - 100)) SUS_100
    t = 150.0
    nu = units.cst_from_sus(150.0, t)
    assert (1 + 6.1e-5 * (t - 100)) * sus100(nu) == pytest.approx(150.0, rel=1e-10)


def test_kinematic_text_to_si():
    nu_150f = units.cst_from_sus(150.0, 150.0) * 1e-6
    assert units.kinematic_to_si("150 SSU", "nu", "150 degF") == pytest.approx(nu_150f, rel=RTOL)
    assert units.kinematic_to_si("150 SUS", "nu", "150 degF") == pytest.approx(nu_150f, rel=RTOL)
    kelvin = (150 - 32) * 5 / 9 + 273.15
    assert units.kinematic_to_si("150 SSU", "nu", kelvin) == pytest.approx(nu_150f, rel=1e-9)
    assert units.kinematic_to_si("32 cSt", "nu", None) == pytest.approx(32e-6, rel=RTOL)


@pytest.mark.parametrize("sus, temperature", [(20.0, 100.0), (32.0, 150.0), (math.nan, 100.0)])
def test_sus_outside_d2161_range_is_rejected(sus, temperature):
    with pytest.raises(InputError, match="D2161"):
        units.cst_from_sus(sus, temperature)


def test_ssu_text_errors():
    with pytest.raises(InputError, match="SSU"):
        units.kinematic_to_si("abc SSU", "lubricant.kinematic_viscosity", "150 degF")
    with pytest.raises(InputError, match="temperature"):
        units.kinematic_to_si("150 SSU", "lubricant.kinematic_viscosity", "150 in")
