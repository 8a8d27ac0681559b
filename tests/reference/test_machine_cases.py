"""Machine case files (kind = "machine"): the three compressor cases and the parser's checks.

Expected values are the published inputs (Armentrout 2022, Tables 2-4 and its compressor description)
converted with the exact unit constants of `tpjb.reference.units` (1 in = 0.0254 m,
1 lbf = 4.4482216152605 N, 1 lb = 0.45359237 kg, 1 oz = 0.028349523125 kg; plain numbers, checked
against those definitions in tests/reference/test_unit_constants.py), not through its text parser.
"""

import copy
import math
import tomllib
from pathlib import Path

import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases
from tpjb.reference.cases.machine import MachineCase, load_machine
from tpjb.reference.units import INCH as IN, LB, LBF, OZ

CASES = Path(cases.__file__).parent
NAMES = ("compressor_original", "compressor_reduced", "compressor_alternate")
REL = 1e-12   # exact unit factors: only round-off of a few multiplications


def raw(name="compressor_original"):
    return tomllib.loads((CASES / f"{name}.toml").read_text())


def parse(doc, name="compressor_original"):
    return load_machine(doc, str(CASES / f"{name}.toml"))


@pytest.mark.parametrize("name", NAMES)
def test_compressor_cases_load_with_the_published_inputs(name):
    case = cases.load(name)
    assert isinstance(case, MachineCase) and case.kind == "machine" and case.name == name
    m = case.machine
    assert set(m.stations) >= {"impeller", "coupling", "impeller_end", "coupling_end"}
    assert [b.name for b in m.bearings] == ["coupling_end", "impeller_end"]
    z = m.rotor.station_z
    span = z[m.stations["impeller_end"]] - z[m.stations["coupling_end"]]
    assert span == pytest.approx(17.5 * IN, rel=REL)
    assert m.rated_speed == pytest.approx(6300 * math.pi / 30, rel=REL)
    k = {b.name: b.stiffness for b in m.bearings}
    assert k["impeller_end"] == pytest.approx((450_000 * LBF / IN,) * 2, rel=REL)
    assert k["coupling_end"] == pytest.approx((350_000 * LBF / IN,) * 2, rel=REL)
    assert m.casing.mass == pytest.approx(50_000 * LB, rel=REL)
    assert all(s.stiffness == pytest.approx(5.0e6 * LBF / IN, rel=REL) for s in m.casing.supports)
    assert all(s.damping == pytest.approx(1000 * LBF / IN, rel=REL) for s in m.casing.supports)
    assert case.unbalance("linear_1987").amounts == pytest.approx((4.5 * OZ * IN,), rel=REL)
    assert case.unbalance("startup").amounts == pytest.approx(tuple(a * OZ * IN for a in (5, 10, 15, 20)), rel=REL)
    assert case.operating.startup[1] == pytest.approx(6930 * math.pi / 30, rel=REL)
    imp, cpl = (b.bearing for b in m.bearings[::-1])
    assert imp.diameter == pytest.approx(5.0 * IN, rel=REL)
    assert cpl.diameter == pytest.approx(4.0 * IN, rel=REL)
    if name == "compressor_alternate":            # Table 4
        assert (imp.n_pads, imp.length, imp.set_clearance) == pytest.approx((4, 5.0 * IN, 6e-3 * IN), rel=REL)
        assert imp.leading_taper.depth == pytest.approx(0.005 * IN, rel=REL)
    else:                                          # Table 3
        assert (imp.n_pads, imp.length, imp.preload) == pytest.approx((5, 3.5 * IN, 0.3), rel=REL)
        assert (cpl.length, cpl.set_clearance) == pytest.approx((2.8 * IN, 4e-3 * IN), rel=REL)
    # every value carries a citation
    assert len(case.sources) > 40
    assert all(text.strip() for text in case.sources.values())


def test_original_and_reduced_differ_only_in_the_body_between_the_journals():
    o, r = (cases.load(n).machine.rotor for n in NAMES[:2])
    diam_o = {round(e.outer_diameter / IN, 6) for e in o.elements}
    diam_r = {round(e.outer_diameter / IN, 6) for e in r.elements}
    assert 2.8 in diam_r and 2.8 not in diam_o
    assert diam_r - diam_o == {2.8}
    assert o.station_z[-1] == pytest.approx(r.station_z[-1], rel=REL)
    assert [d.mass for d in o.disks] == [d.mass for d in r.disks]


def test_inline_bearing_tables_give_the_same_bearings_as_the_bearing_file():
    doc = raw()
    bearings = tomllib.loads((CASES / "compressor_original_bearings.toml").read_text())
    del doc["machine"]
    doc["lubricant"] = bearings["lubricant"]
    doc["bearing"] = bearings["bearing"]
    inline = parse(doc)
    ref = cases.load("compressor_original")
    assert [b.bearing for b in inline.machine.bearings] == [b.bearing for b in ref.machine.bearings]


def _err(doc, *needles):
    with pytest.raises(InputError) as exc:
        parse(doc)
    text = str(exc.value)
    assert "compressor_original.toml" in text
    for n in needles:
        assert n in text, text
    return text


def test_unknown_key_names_file_key_and_suggestion():
    doc = raw()
    doc["rotor"]["modal_dampin"] = 0.01
    _err(doc, "rotor.modal_dampin", "modal_damping")


def test_wrong_dimension_and_range_name_the_key():
    doc = raw()
    doc["rotor"]["shaft"][0]["length"] = "4 lbf"
    _err(doc, "rotor.shaft[0].length", "4 lbf")
    doc = raw()
    doc["rotor"]["shaft"][2]["outer_diameter"] = "-3 in"
    _err(doc, "rotor.shaft[2].outer_diameter", "-3 in", ">")
    doc = raw()
    doc["casing"]["supports"][0]["z"] = "400 ft"
    _err(doc, "casing.supports[0].z", "400 ft")
    doc = raw()
    doc["operating"]["startup_end"] = "100 rpm"
    _err(doc, "operating.startup_end", "above startup_start")


def test_station_references_are_checked():
    doc = raw()
    doc["rotor"]["disks"][0]["station"] = "impeler"
    _err(doc, "rotor.disks[0].station", "impeler", "impeller")
    doc = raw()
    doc["operating"]["unbalance"][0]["station"] = "nowhere"
    _err(doc, "operating.unbalance[0].station", "nowhere")
    doc = raw()
    doc["rotor"]["shaft"][1]["end"] = "coupling"
    _err(doc, "rotor.shaft[1].end", "not used before")


def test_duplicates_are_rejected():
    doc = raw()
    doc["rotor"]["disks"][1]["name"] = "impeller"
    _err(doc, "rotor.disks[1].name", "impeller")
    doc = raw()
    doc["supports"]["impeller_end"]["station"] = "coupling_end"
    _err(doc, "supports.impeller_end.station", "another bearing")


def test_bearing_models_and_housings_are_checked():
    doc = raw()
    doc["supports"]["impeller_end"]["model"] = "thrust"
    _err(doc, "supports.impeller_end.model", "thrust")
    doc = raw()
    doc["machine"]["bearing_file"] = "missing_bearings.toml"
    _err(doc, "machine.bearing_file", "missing_bearings.toml")
    doc = raw()
    doc["supports"]["coupling_end"]["housing"] = {"kind": "flexible", "mass": "100 lb"}
    _err(doc, "supports.coupling_end.housing.stiffness")
    doc = raw()
    doc["supports"]["coupling_end"]["housing"] = {"kind": "flexible", "mass": "100 lb",
                                                  "stiffness": ["1e6 lbf/in", "2e6 lbf/in"],
                                                  "damping": "10 lbf*s/in"}
    h = parse(doc).machine.bearings[0].housing
    assert h.stiffness == pytest.approx((1e6 * LBF / IN, 2e6 * LBF / IN), rel=REL)
    assert h.damping == pytest.approx((10 * LBF / IN,) * 2, rel=REL)


def test_coefficient_only_support_needs_a_stiffness():
    doc = raw()
    doc["supports"]["impeller_end"]["model"] = "none"
    case = parse(copy.deepcopy(doc))
    assert case.machine.bearings[1].bearing is None
    del doc["supports"]["impeller_end"]["stiffness"]
    _err(doc, "supports.impeller_end.stiffness")


def test_bearing_only_case_is_not_a_machine():
    assert cases.load("compressor_original_bearings").kind == "bearing"
