"""Unit handling at the boundary: text with units in, SI floats out (and back for reports).

Everything inside tpjb is SI. Case files and the command line carry units ("4.0 in", "3.5 mil",
"1000 lbf", "3600 rpm", "20 oz*in", "150 SSU"); this module is the only place they are read.

Saybolt Universal Seconds follow ASTM D2161 (kinematic viscosity nu in cSt, at 100 F):

    SUS_100F = 4.6324 nu + (1.0 + 0.03264 nu) / ((3930.2 + 262.7 nu + 23.97 nu^2 + 1.646 nu^3) 1e-5)

and at another temperature t [F]: SUS_t = (1 + 0.000061 (t - 100)) SUS_100F. The conversion from SUS to
cSt inverts this (monotone for nu >= 1.81 cSt, i.e. SUS >= 32 at 100 F). A plain number given
for a temperature is read as kelvin; every converted value must be finite. Angular speeds and
accelerations must carry an angle unit ("rpm", "rad/s", "rev/s", "deg/s"): pint would read "Hz"
as rad/s, a silent factor 2 pi for a shaft speed meant in revolutions per second.

Unit constants (INCH, MIL, LB, OZ, LBF, PSI, REYN, OZ_IN, ATM, RPM, DEG, LBF_PER_IN, ...): the SI
value of one unit by its exact definition, for code that converts fixed numbers without parsing
text. These are the only unit constants of the package; tpjb.nonlinear and tpjb.linear need none
(SI inside).
"""

from __future__ import annotations

import functools
import math
import re

import pint
from scipy.optimize import brentq

from tpjb.nonlinear.errors import InputError

ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
ureg.define("reyn = lbf * second / inch**2")
ureg.define("rev = turn")
# Angular speeds must carry an angle unit: pint takes "Hz" and "1/s" as radians per second,
# a silent 2 pi error for a shaft speed meant in revolutions per second.
_ANGULAR = ("speed", "angular_acceleration")
Q_ = ureg.Quantity
# pint's "mil" is an angular mil; in bearing work a mil is a thousandth of an inch.
_MIL = re.compile(r"\bmils?\b")

# Exact unit definitions in SI, for code that needs a number rather than a parse (expected values in
# tests, report scales, fixed US-customary inputs of studies). Each is the defining value, written
# out independently of pint. Multiply a number in the unit by the constant to get SI; divide an SI
# value by it to get the number in the unit.
INCH = 0.0254                 # m, international inch (exact)
MIL = 2.54e-5                 # m, a thousandth of an inch (exact)
LB = 0.45359237               # kg, avoirdupois pound (exact)
OZ = 0.028349523125           # kg, avoirdupois ounce = LB / 16 (exact)
STANDARD_GRAVITY = 9.80665    # m/s^2 (exact)
LBF = 4.4482216152605         # N, pound-force = 1 lb x 9.80665 m/s^2 (exact)
PSI = LBF / INCH**2           # Pa, lbf / in^2
REYN = LBF / INCH**2          # Pa s per reyn (lbf s / in^2)
OZ_IN = INCH * OZ             # kg m, unbalance of 1 oz at 1 in
ATM = 101325.0                # Pa, standard atmosphere (exact)
RPM = math.pi / 30.0          # rad/s per revolution per minute
DEG = math.pi / 180.0         # rad per degree
LBF_PER_IN = LBF / INCH       # N/m per lbf/in (stiffness)
LBF_S_PER_IN = LBF / INCH     # N s/m per lbf s/in (damping)

# Named dimensions accepted by `to_si`, with the SI unit each converts to.
DIMENSIONS = {
    "length": "m",
    "angle": "rad",
    "force": "N",
    "mass": "kg",
    "inertia": "kg*m**2",
    "density": "kg/m**3",
    "pressure": "Pa",
    "modulus": "Pa",
    "dynamic_viscosity": "Pa*s",
    "kinematic_viscosity": "m**2/s",
    "speed": "rad/s",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "unbalance": "kg*m",
    "time": "s",
    "temperature": "K",
    "dimensionless": "",
    "acceleration": "m/s**2",
    "angular_acceleration": "rad/s**2",
}


def _parse(value):
    if isinstance(value, bool):
        raise TypeError("bool")
    if isinstance(value, (int, float)):
        return Q_(float(value), "")
    if isinstance(value, str):
        return Q_(_MIL.sub("thou", value.replace("·", "*")))
    raise TypeError(type(value).__name__)


def to_si(value, dimension: str, field: str = "value", *, default_unit: str | None = None) -> float:
    """Convert `value` (text with units, or a plain number) to an SI float of `dimension`.

    A plain number is taken in `default_unit` when one is given, else it must be dimensionless
    (or an angle in radians). Raises InputError naming `field` when the text does not parse or has
    the wrong dimension ("4 lbf" for a length).
    """
    target = DIMENSIONS[dimension]
    try:
        q = _parse(value)
    except Exception as exc:  # pint raises several unrelated types for bad text
        raise InputError(field, value, f"a quantity with units of {dimension} ({exc})") from None
    if q.dimensionless and not isinstance(value, str):
        if default_unit is not None:
            q = Q_(q.magnitude, default_unit)
        elif dimension == "temperature":
            q = Q_(q.magnitude, "kelvin")  # a plain number is an absolute temperature in K
    if dimension == "temperature":
        try:
            si = float(q.to("kelvin").magnitude)
        except pint.DimensionalityError:
            raise InputError(field, value, "a temperature, e.g. '150 degF'") from None
        if not (math.isfinite(si) and si > 0.0):
            raise InputError(field, value, "a finite temperature above absolute zero")
        return si
    if dimension in _ANGULAR and not q.dimensionless and \
            "radian" not in str(ureg.get_root_units(q.units)[1]):
        raise InputError(field, value, f"an angular {dimension.replace('_', ' ')} with an angle "
                         "unit (rpm, rad/s, rev/s, deg/s); 'Hz' and '1/s' are ambiguous "
                         "(revolutions or radians)")
    try:
        si = float(q.to(target).magnitude) if target else float(q.to("").magnitude)
    except pint.DimensionalityError:
        raise InputError(field, value,
                         f"a quantity of dimension {dimension} (convertible to '{target or '1'}')"
                         ) from None
    if not math.isfinite(si):
        raise InputError(field, value, f"a finite quantity of dimension {dimension}")
    return si


def from_si(value: float, dimension: str, unit: str) -> float:
    """Express an SI value of `dimension` in `unit` (for reports; 'mil' means 1e-3 inch)."""
    return float(Q_(value, DIMENSIONS[dimension]).to(_MIL.sub("thou", unit)).magnitude)


def sus_from_cst(nu_cst: float, temperature_f: float = 100.0) -> float:
    """Saybolt Universal Seconds of a kinematic viscosity `nu_cst` [cSt] at `temperature_f` [F]
    (ASTM D2161)."""
    nu = nu_cst
    sus100 = 4.6324 * nu + (1.0 + 0.03264 * nu) / (
        (3930.2 + 262.7 * nu + 23.97 * nu**2 + 1.646 * nu**3) * 1e-5)
    return (1.0 + 0.000061 * (temperature_f - 100.0)) * sus100


@functools.lru_cache(maxsize=256)
def cst_from_sus(sus: float, temperature_f: float = 100.0) -> float:
    """Kinematic viscosity [cSt] of `sus` Saybolt Universal Seconds at `temperature_f` [F]
    (inverse of `sus_from_cst`)."""
    # The D2161 equation is monotone for nu >= 1.81 cSt (32.0 SUS at 100 F); at other temperatures
    # the lower end of the range moves with the temperature factor.
    lowest, highest = sus_from_cst(1.81, temperature_f), sus_from_cst(1.0e5, temperature_f)
    if not (math.isfinite(sus) and lowest <= sus <= highest):
        raise InputError("viscosity", f"{sus} SSU",
                         f"{lowest:.2f} to {highest:.6g} SSU at {temperature_f:g} F (ASTM D2161 "
                         f"range, 1.81 cSt <= nu <= 1e5 cSt)")
    return brentq(lambda nu: sus_from_cst(nu, temperature_f) - sus, 1.81, 1.0e5, xtol=1e-12)


def kinematic_to_si(value, field: str, temperature) -> float:
    """Kinematic viscosity text ('32 cSt', '150 SSU', '3.2e-5 m**2/s') to m^2/s.
    SSU needs the temperature (text or kelvin float) it was measured at."""
    if isinstance(value, str) and value.strip().upper().endswith(("SSU", "SUS")):
        try:
            sus = float(value.strip()[:-3])
        except ValueError:
            raise InputError(field, value, "a number followed by SSU, e.g. '150 SSU'") from None
        t_k = to_si(temperature, "temperature", f"{field} temperature")
        t_f = (t_k - 273.15) * 9.0 / 5.0 + 32.0
        return cst_from_sus(sus, t_f) * 1e-6
    return to_si(value, "kinematic_viscosity", field)
