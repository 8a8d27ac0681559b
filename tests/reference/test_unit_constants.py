"""The exact unit constants of tpjb.reference.units agree with the pint conversions of the same units.

The constants are the defining values written out (1 in = 0.0254 m, 1 lb = 0.45359237 kg,
1 lbf = 1 lb x 9.80665 m/s^2, 1 rpm = 2 pi / 60 rad/s); pint derives its conversions through its own
unit chain, so the two agree to a few ulp (rel 1e-15), not bitwise.
"""

import math

import pytest

from tpjb.reference import units

ULP = 1e-15


@pytest.mark.parametrize("name, text, dimension", [
    ("INCH", "1 in", "length"), ("MIL", "1 mil", "length"), ("LB", "1 lb", "mass"),
    ("LBF", "1 lbf", "force"), ("RPM", "1 rpm", "speed"), ("DEG", "1 deg", "angle"),
    ("REYN", "1 reyn", "dynamic_viscosity"), ("OZ", "1 oz", "mass"), ("PSI", "1 psi", "pressure"),
    ("OZ_IN", "1 oz*in", "unbalance"), ("ATM", "1 atm", "pressure"),
    ("STANDARD_GRAVITY", "1 standard_gravity", "acceleration"),
    ("LBF_PER_IN", "1 lbf/in", "stiffness"), ("LBF_S_PER_IN", "1 lbf*s/in", "damping"),
])
def test_constant_matches_pint(name, text, dimension):
    assert getattr(units, name) == pytest.approx(units.to_si(text, dimension), rel=ULP)


def test_constants_are_the_definitions():
    assert units.MIL == pytest.approx(units.INCH / 1000, rel=ULP)
    assert units.LBF == pytest.approx(units.LB * 9.80665, rel=ULP)
    assert units.RPM == pytest.approx(2 * math.pi / 60, rel=ULP)
    assert units.REYN == pytest.approx(units.LBF / units.INCH**2, rel=ULP)
    assert (units.INCH, units.LB, units.STANDARD_GRAVITY, units.ATM) == (0.0254, 0.45359237, 9.80665, 101325.0)
    assert units.OZ == units.LB / 16
    assert units.PSI == units.REYN                         # lbf / in^2, in Pa (reyn: times 1 s)
    assert units.OZ_IN == pytest.approx(units.OZ * units.INCH, rel=ULP)
    assert units.LBF_PER_IN == units.LBF_S_PER_IN == pytest.approx(units.LBF / units.INCH, rel=ULP)
