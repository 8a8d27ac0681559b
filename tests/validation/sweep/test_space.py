"""Design spaces: the built-in grid (size, order, the overlapping designs, the paper's alternate),
ranges, shorthands and the errors a bad space file gets."""

import dataclasses
import math

import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases
from tpjb.reference.units import DEG, INCH, MIL
from tpjb.validation.sweep.space import available_spaces, load_space
from tpjb.validation.sweep.variant import base_machine, check_design, variant_case


@pytest.fixture(scope="module")
def space():
    return load_space("compressor_redesign")


def test_builtin_space_is_listed_and_has_144_designs_after_the_base(space):
    assert "compressor_redesign" in dict(available_spaces())
    designs = space.designs()
    assert space.size == 144 and len(designs) == 145
    assert designs[0].id == "base" and designs[0].overrides == ()
    assert [d.id for d in designs[1:4]] == ["d0001", "d0002", "d0003"]
    # the last axis (taper) varies fastest, the first (pad count) slowest
    assert designs[2].levels == (0, 0, 0, 0, 0, 1) and designs[-1].levels == (1, 1, 2, 1, 2, 1)


def test_overlapping_designs_are_the_five_pads_of_80_deg(space):
    # counted from the inputs alone: count x arc >= 360 deg (Table 3 base: 5 pads of 68 deg)
    counted = set()
    for d in space.designs():
        count = d.si("impeller_end", "pad_count") or 5
        arc = d.si("impeller_end", "pad_arc") or 68 * DEG
        if count * arc >= 2 * math.pi:
            counted.add(d.id)
    assert len(counted) == 36
    # the case parser rejects exactly those: one design of each (count, arc) pair and clearance
    base = base_machine(space.machine)
    sample = {}
    for d in space.designs()[1:]:
        sample.setdefault(d.levels[:3], d)
    for d in sample.values():
        msg = check_design(d, base)
        assert bool(msg) == (d.id in counted), d.id
        if msg:
            assert "pads.arc" in msg and "do not overlap" in msg and "tpjb-design-" not in msg


def test_the_papers_alternate_design_is_one_grid_point(space):
    from tpjb.validation.sweep.space import PARAMETERS, bearing_input

    paper = cases.load("compressor_alternate_bearings").bearings
    base = {s.name: s.bearing for s in cases.load(space.machine).machine.bearings}

    def inputs(d, b):
        return {p: d.value(b, p, base[b]) for p in PARAMETERS}

    # the designs whose every input equals Table 4's (exact floats: both sides parse the same text
    # or the same unit constant; pad_count and pad_arc checked first)
    hits = [d for d in space.designs()
            if all(inputs(d, b) == {p: bearing_input(paper[b], p) for p in PARAMETERS}
                   for b in paper)]
    assert [d.id for d in hits] == ["d0142"]
    # and the case parser builds Table 4's bearings from it (but the base case's pad tilt stop)
    with variant_case(hits[0], base_machine(space.machine)) as (mc, _):
        built = {s.name: s.bearing for s in mc.machine.bearings}
    assert all(dataclasses.replace(built[n], pad_stop_film=None) == paper[n] for n in paper)


def test_design_values_are_the_inputs_of_the_bearings_its_case_builds(space):
    # the design writes each input to its case-file key (PARAMETERS keys); the case parser reads it
    # back into the Bearing; the attribute path (PARAMETERS attribute) must find that same value
    # (an input the design leaves alone: the base case's). Exact floats: the design's SI value and
    # the parser's come from the same text through the same unit conversion.
    from tpjb.validation.sweep.space import PARAMETERS, bearing_input

    base = {s.name: s.bearing for s in cases.load(space.machine).machine.bearings}
    flat = base_machine(space.machine)
    designs = {d.id: d for d in space.designs()}
    # d0002: the taper only; d0142: the paper's alternate; d0144: every axis at its last level
    assert all(designs["d0144"].si("impeller_end", p) is not None for p in
               ("pad_count", "pad_arc", "set_clearance", "length", "preload", "trailing_taper_depth"))
    for d in (designs["d0002"], designs["d0142"], designs["d0144"]):
        with variant_case(d, flat) as (mc, _):
            built = {s.name: s.bearing for s in mc.machine.bearings}
        for b in base:
            for p in PARAMETERS:
                assert bearing_input(built[b], p) == d.value(b, p, base[b]), (d.id, b, p)
    # a sphere-on-flat pivot has no socket radius and no stiffness: None, not an error
    assert bearing_input(base["impeller_end"], "pivot_socket_radius") is None
    assert bearing_input(base["impeller_end"], "pivot_kind") == base["impeller_end"].pivot.kind
    with pytest.raises(InputError, match="pad_size"):
        bearing_input(base["impeller_end"], "pad_size")


def test_range_values_and_per_bearing_tables(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('''
[space]
name = "r"
machine = "compressor_reduced"
[[axis]]
parameter = "set_clearance"
values = { from = "4 mil", to = "6 mil", step = "0.5 mil" }
[[axis]]
parameter = "length"
values = [{ impeller_end = "5 in" }, "4 in"]
[[axis]]
name = "edges"
levels = ["base", { taper_arc = "5 deg", taper_depth = { coupling_end = "5 mil" } }]
''')
    s = load_space(str(f))
    assert s.size == 5 * 2 * 2
    c = [a for a in s.axes if a.name == "set_clearance"][0]
    got = [lvl[0][3] for lvl in c.levels]
    assert got == pytest.approx([x * MIL for x in (4, 4.5, 5, 5.5, 6)], rel=1e-12)
    d = s.designs()[1 + 2 + 1]          # clearance 4 mil, length level 1, edges level 1
    assert d.si("impeller_end", "length") == pytest.approx(4 * INCH, rel=1e-12)
    assert d.si("coupling_end", "trailing_taper_depth") == pytest.approx(5 * MIL, rel=1e-12)
    assert d.si("impeller_end", "trailing_taper_depth") is None
    assert d.si("impeller_end", "leading_taper_arc") == pytest.approx(5 * DEG, rel=1e-12)
    # a sub-grid keeps the chosen levels in order
    r = s.restrict({"set_clearance": [4, 0]})
    assert r.size == 2 * 2 * 2 and r.axes[0].labels[0].startswith("0.0001524")


@pytest.mark.parametrize("body, field", [
    ('[[axis]]\nparameter = "pad_size"\nvalues = [1]', "axis[0].parameter"),
    ('[[axis]]\nparameter = "length"\nvalues = ["4 lbf"]', "axis[0].values[0]"),
    ('[[axis]]\nparameter = "preload"\nvalues = [0.1]\n[[axis]]\nname = "p2"\nlevels = [{ preload = 0.2 }]',
     "axis[1].parameter"),
    ('[[axis]]\nparameter = "length"\nvalues = [{ thrust_end = "4 in" }]', "axis[0].values[0].thrust_end"),
    ('[[axis]]\nparameter = "pivot_kind"\nvalues = ["hinge"]', "axis[0].values[0]"),
    ('[[axis]]\nparameter = "preload"\nvalues = [0.1]\n[screen]\ntop = -1', "screen.top"),
    ('[[axis]]\nparameter = "preload"\nvalues = [0.1]\n[startup]\nintegrator = "rk4"',
     "startup.integrator"),
])
def test_bad_space_files_name_the_key(tmp_path, body, field):
    f = tmp_path / "bad.toml"
    f.write_text('[space]\nname = "b"\nmachine = "compressor_reduced"\n' + body + "\n")
    with pytest.raises(InputError) as exc:
        load_space(str(f))
    assert exc.value.field.startswith(field), str(exc.value)


def test_unknown_space_is_an_input_error():
    with pytest.raises(InputError, match="compressor_redesign"):
        load_space("no_such_space")


def test_the_startup_integrator_is_read_and_in_the_identity_only_when_not_the_default(tmp_path):
    """[startup] integrator = "fast" reaches StartupSettings and the records' identity; the
    default path stays out of the identity (the keys of the records computed before)."""
    f = tmp_path / "s.toml"
    body = ('[space]\nname = "i"\nmachine = "compressor_reduced"\n'
            '[[axis]]\nparameter = "preload"\nvalues = [0.1]\n')
    f.write_text(body + '[startup]\nintegrator = "fast"\n')
    fast = load_space(str(f)).startup
    assert fast.integrator == "fast" and fast.identity()["integrator"] == "fast"
    f.write_text(body)
    default = load_space(str(f)).startup
    assert default.integrator == "reference" and "integrator" not in default.identity()
