"""A design's case file: the flat base loads to the base machine, a design changes only its
inputs (and the file not the id), a pivot-kind change drops the keys the new kind lacks."""

import dataclasses

import numpy as np

from tpjb.reference import cases
from tpjb.reference.units import INCH, MIL
from tpjb.validation.sweep.space import Design
from tpjb.validation.sweep.variant import base_machine, check_design, variant_case, variant_text


def _design(id_, *entries):
    return Design(id_, (0,), tuple(sorted((b, p, v, None) for b, p, v in entries)))


def _same_machine(a, b):
    assert a.bearings == b.bearings
    assert a.rotor.station_z == b.rotor.station_z if hasattr(a.rotor, "station_z") else True
    assert a.casing == b.casing
    assert a.stations == b.stations


def test_flat_base_loads_to_the_case_machine():
    for name in ("compressor_reduced", "compressor_original", "compressor_alternate"):
        ref = cases.load(name).machine
        with variant_case(Design("base", (), ()), base_machine(name)) as (mc, _):
            _same_machine(mc.machine, ref)
            assert np.array_equal(np.asarray(mc.machine.rotor.station_z), np.asarray(ref.rotor.station_z))


def test_a_design_changes_only_its_inputs_and_its_id_is_not_in_the_file():
    base = base_machine("compressor_reduced")
    ref = cases.load("compressor_reduced").machine
    d = _design("d0007", ("coupling_end", "set_clearance", "6 mil"), ("coupling_end", "length", "4.0 in"))
    assert variant_text(d, base) == variant_text(dataclasses.replace(d, id="other"), base)
    with variant_case(d, base) as (mc, _):
        got = {s.name: s.bearing for s in mc.machine.bearings}
    old = {s.name: s.bearing for s in ref.bearings}
    assert got["impeller_end"] == old["impeller_end"]
    ce = got["coupling_end"]
    # pint's conversion of "6 mil" and 6 x the exact constant agree to the last bit or so
    assert abs(ce.set_clearance / (6 * MIL) - 1) < 1e-15 and abs(ce.length / (4 * INCH) - 1) < 1e-15
    assert ce == dataclasses.replace(old["coupling_end"], set_clearance=ce.set_clearance, length=ce.length)
    assert ce.set_clearance != old["coupling_end"].set_clearance and ce.length != old["coupling_end"].length


def test_pivot_kind_change_and_invalid_taper():
    base = base_machine("compressor_reduced")
    rigid = _design("r", ("impeller_end", "pivot_kind", "rigid"))
    with variant_case(rigid, base) as (mc, _):
        pivot = {s.name: s.bearing for s in mc.machine.bearings}["impeller_end"].pivot
    assert pivot.kind == "rigid"
    flex = _design("f", ("impeller_end", "pivot_kind", "flexure"), ("impeller_end", "pivot_stiffness", "2e6 lbf/in"))
    with variant_case(flex, base) as (mc, _):
        pivot = {s.name: s.bearing for s in mc.machine.bearings}["impeller_end"].pivot
    assert pivot.kind == "flexure" and abs(pivot.stiffness / (2e6 * 4.4482216152605 / 0.0254) - 1) < 1e-12
    long_taper = _design("t", ("impeller_end", "leading_taper_arc", "40 deg"),
                         ("impeller_end", "leading_taper_depth", "5 mil"))
    msg = check_design(long_taper, base)
    assert "leading_taper.arc" in msg and "half the pad arc" in msg
    # the base pivots are spheres on a flat: a ball-in-socket design needs a socket larger than its ball
    tight = _design("s", ("impeller_end", "pivot_kind", "ball_socket"),
                    ("impeller_end", "pivot_radius", "0.6 in"),
                    ("impeller_end", "pivot_socket_radius", "0.51 in"))
    assert "socket_radius" in check_design(tight, base)
    socket = _design("b", ("impeller_end", "pivot_kind", "ball_socket"),
                     ("impeller_end", "pivot_radius", "0.6 in"),
                     ("impeller_end", "pivot_socket_radius", "0.63 in"))
    assert check_design(socket, base) == ""
