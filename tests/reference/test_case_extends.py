"""Case inheritance ([case] extends): deep merge, chains, cycles, missing bases, path rebasing, and
machine variants that change their bearings. Expected cases are built from the base case itself
(dataclasses.replace of exactly the fields a variant changes), so each test checks that a variant
changes what it says and nothing else.
"""

from __future__ import annotations

import dataclasses
import shutil
from importlib import resources
from pathlib import Path

import pytest

from tpjb.nonlinear.bearing import ModelOptions
from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases
from tpjb.reference.cases import inherit
from tpjb.reference.cases.machine import load_machine
from tpjb.reference.units import LBF, MIL

HEADER = '[case]\nextends = "{base}"\nname = "{name}"\nsummary = "a variant"\n'
FOLDER = Path(str(resources.files("tpjb.reference.cases")))


def _variant(folder: Path, file: str, base: str, body: str = "", name: str = "variant") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / file
    path.write_text(HEADER.format(base=base, name=name) + body, encoding="utf-8")
    return path


def _error(path) -> str:
    with pytest.raises(InputError) as info:
        cases.load(path)
    return str(info.value)


def _same_but_header(variant, base):
    """`variant` with the [case] header fields of `base` (name, summary, source, bases)."""
    out = dataclasses.replace(variant, name=base.name, summary=base.summary, source=base.source,
                              bases=base.bases)
    if hasattr(out, "machine"):
        out = dataclasses.replace(out, machine=dataclasses.replace(out.machine,
                                                                   name=base.machine.name))
    return out


# ---- merge rule ---------------------------------------------------------------------------------
def test_merge_is_deep_for_tables_and_whole_for_everything_else():
    base = {"a": {"x": 1, "y": {"p": 1, "q": 2}}, "arr": [1, 2, 3],
            "tabs": [{"k": 1}, {"k": 2}], "cited": {"value": "4 in", "source": "paper", "note": "n"},
            "keep": "base"}
    over = {"a": {"y": {"q": 20}, "z": 3}, "arr": [9], "tabs": [{"k": 7}],
            "cited": {"value": "5 in", "source": "variant"}}
    frozen = repr(base), repr(over)
    out = inherit.merge(base, over)
    assert out == {"a": {"x": 1, "y": {"p": 1, "q": 20}, "z": 3}, "arr": [9], "tabs": [{"k": 7}],
                   "cited": {"value": "5 in", "source": "variant"}, "keep": "base"}
    assert (repr(base), repr(over)) == frozen                   # inputs untouched
    # a plain value over a cited one, and a table over a scalar, replace it whole
    assert inherit.merge({"c": {"value": 1, "source": "s"}}, {"c": 2}) == {"c": 2}
    assert inherit.merge({"c": 1}, {"c": {"d": 2}}) == {"c": {"d": 2}}


# ---- variants of built-in cases -----------------------------------------------------------------
@pytest.mark.parametrize("base", ["table1_bearing", "compressor_original_bearings",
                                  "compressor_original", "compressor_alternate"])
def test_variant_without_overrides_equals_its_base(tmp_path, base):
    """A variant in another folder, extending a built-in by name, with no overrides: the same case
    (machine cases find their base's bearing_file relative to the base, not to the variant)."""
    path = _variant(tmp_path / "elsewhere", "v.toml", base)
    v, b = cases.load(path), cases.load(base)
    assert v.name == "variant" and v.summary == "a variant" and v.source == str(path)
    assert v.bases == (str(FOLDER / f"{base}.toml"),)
    assert v.description == b.description and v.references == b.references
    assert _same_but_header(v, b) == b


def test_one_override_changes_exactly_that_field(tmp_path):
    path = _variant(tmp_path, "v.toml", "table1_bearing",
                    '[bearing.example.geometry]\nset_clearance = "4.5 mil"\n')
    v, b = cases.load(path), cases.load("table1_bearing")
    bv, bb = v.bearing(), b.bearing()
    assert bv.set_clearance == pytest.approx(4.5 * MIL, rel=1e-12)
    assert bv == dataclasses.replace(bb, set_clearance=bv.set_clearance)
    assert v.operating == b.operating
    # the overridden value was written without a citation: the base's citation goes with it
    key = "bearing.example.geometry.set_clearance"
    assert key in b.sources and key not in v.sources
    assert dict(v.sources) == {k: s for k, s in b.sources.items() if k != key}


def test_arrays_and_arrays_of_tables_are_replaced_whole(tmp_path):
    path = _variant(tmp_path, "v.toml", "table1_bearing",
                    '[operating]\nrotating_loads = ["500 lbf"]\n')
    assert cases.load(path).operating.rotating_loads == pytest.approx((500 * LBF,), rel=1e-12)
    base = cases.load("compressor_original")
    assert len(base.operating.unbalances) > 1
    first = next(iter(base.operating.unbalances.values()))
    body = (f'[[operating.unbalance]]\nname = "only"\nstation = "{first.station_name}"\n'
            'amounts = ["1 oz*in"]\n')
    m = cases.load(_variant(tmp_path, "m.toml", "compressor_original", body))
    assert list(m.operating.unbalances) == ["only"]
    assert m.machine == dataclasses.replace(base.machine, name="variant")


def test_builtin_name_and_relative_path_give_the_same_case(tmp_path):
    shutil.copy(FOLDER / "table1_bearing.toml", tmp_path / "base.toml")
    by_name = cases.load(_variant(tmp_path / "v", "a.toml", "table1_bearing"))
    by_path = cases.load(_variant(tmp_path / "v", "b.toml", "../base.toml"))
    assert by_path.bases == (str(tmp_path / "v" / ".." / "base.toml"),)
    assert dataclasses.replace(by_path, source=by_name.source, bases=by_name.bases) == by_name


def test_chain_of_two(tmp_path):
    """v2 -> v1 -> built-in: overrides accumulate, the nearer one wins, bases nearest first."""
    v1 = _variant(tmp_path, "v1.toml", "table1_bearing",
                  '[bearing.example.geometry]\nset_clearance = "4.5 mil"\npreload = 0.3\n'
                  '[model]\nfilm = "literal"\n', name="v1")
    v2 = _variant(tmp_path / "sub", "v2.toml", "../v1.toml",
                  '[bearing.example.geometry]\npreload = 0.1\n[model]\ncavitation = "none"\n',
                  name="v2")
    case, base = cases.load(v2), cases.load("table1_bearing")
    assert case.name == "v2"
    assert [Path(p).resolve() for p in case.bases] == [v1.resolve(),
                                                       (FOLDER / "table1_bearing.toml").resolve()]
    b = case.bearing()
    assert b == dataclasses.replace(base.bearing(), set_clearance=b.set_clearance, preload=0.1,
                                    model=ModelOptions(film="literal", cavitation="none"))
    assert b.set_clearance == pytest.approx(4.5 * MIL, rel=1e-12)


# ---- errors -------------------------------------------------------------------------------------
def test_cycle_is_an_input_error_naming_the_chain(tmp_path):
    _variant(tmp_path, "a.toml", "b.toml", name="a")
    _variant(tmp_path, "b.toml", "a.toml", name="b")
    msg = _error(tmp_path / "a.toml")
    assert "case.extends" in msg and "a.toml -> b.toml -> a.toml" in msg
    self_loop = _variant(tmp_path, "c.toml", "c.toml", name="c")
    assert "c.toml -> c.toml" in _error(self_loop)


def test_missing_base_names_file_and_key(tmp_path):
    path = _variant(tmp_path, "v.toml", "table1_bearings")
    msg = _error(path)
    assert str(path) in msg and "case.extends = 'table1_bearings'" in msg
    assert "did you mean 'table1_bearing'" in msg
    path = _variant(tmp_path, "w.toml", "missing/base.toml")
    msg = _error(path)
    assert str(path) in msg and "case.extends" in msg and str(tmp_path / "missing" / "base.toml") in msg


def test_a_variant_names_itself(tmp_path):
    path = tmp_path / "v.toml"
    path.write_text('[case]\nextends = "table1_bearing"\nsummary = "no name"\n', encoding="utf-8")
    msg = _error(path)
    assert str(path) in msg and "case.name" in msg and "extends" in msg
    path.write_text('[case]\nextends = 3\nname = "x"\nsummary = "y"\n', encoding="utf-8")
    assert "case.extends = 3" in _error(path)


def test_unresolved_extends_passed_to_a_parser_is_refused():
    raw, source = cases.read("compressor_original")
    raw["case"]["extends"] = "compressor_reduced"
    with pytest.raises(InputError, match=r"case\.extends.*tpjb\.reference\.cases\.load"):
        load_machine(raw, source)


# ---- machine variants and their bearings --------------------------------------------------------
def test_machine_variant_points_bearing_file_at_a_bearing_variant(tmp_path):
    """Bearing inputs of a machine variant change through a bearing variant, named relative to the
    machine variant: exactly that bearing value changes in the machine's supports."""
    bearing = _variant(tmp_path / "bearings", "tight.toml", "compressor_original_bearings",
                       '[bearing.impeller_end.geometry]\nset_clearance = "3.0 mil"\n', name="tight")
    machine = _variant(tmp_path, "m.toml", "compressor_original",
                       '[machine]\nbearing_file = "bearings/tight.toml"\n', name="m")
    m, base = cases.load(machine), cases.load("compressor_original")
    assert m.bearing_source == str(bearing)
    for got, want in zip(m.machine.bearings, base.machine.bearings):
        if got.name == "impeller_end":
            assert got.bearing.set_clearance == pytest.approx(3.0 * MIL, rel=1e-12)
            want = dataclasses.replace(want, bearing=dataclasses.replace(
                want.bearing, set_clearance=got.bearing.set_clearance))
        assert got == want


def test_machine_model_table_applies_to_its_bearings_key_by_key(tmp_path):
    """[model] of a machine variant reaches every bearing, over the bearing file's own [model]."""
    bearing = _variant(tmp_path, "b.toml", "compressor_original_bearings",
                       '[model]\nfilm = "literal"\npad_inertia = "literal"\n', name="b")
    machine = _variant(tmp_path, "m.toml", "compressor_original",
                       f'[machine]\nbearing_file = "{bearing.name}"\n'
                       '[model]\npad_inertia = "contact"\ncavitation = "none"\n', name="m")
    m = cases.load(machine)
    want = ModelOptions(film="literal", cavitation="none", pad_inertia="contact")
    assert all(s.bearing.model == want for s in m.machine.bearings)
    msg = _error(_variant(tmp_path, "bad.toml", "compressor_original",
                          '[model]\nfilm = "linear"\n', name="bad"))
    assert "model.film = 'linear'" in msg and "'parabolic', 'literal'" in msg and "bad.toml" in msg


def test_inline_machine_bearings_take_the_model_table():
    """A machine case with inline [bearing.<n>] tables (no bearing_file) and a [model] table."""
    raw, source = cases.read("compressor_original")
    braw, _ = cases.read("compressor_original_bearings")
    del raw["machine"]
    raw["lubricant"], raw["bearing"] = braw["lubricant"], braw["bearing"]
    raw["model"] = {"film": "literal"}
    m = load_machine(raw, source)
    base = cases.load("compressor_original")
    for got, want in zip(m.machine.bearings, base.machine.bearings):
        assert got.bearing == dataclasses.replace(want.bearing, model=ModelOptions(film="literal"))


def test_machine_variant_with_inline_bearings_over_a_bearing_file_says_what_to_do(tmp_path):
    path = _variant(tmp_path, "m.toml", "compressor_original",
                    '[bearing.impeller_end.geometry]\nset_clearance = "3.0 mil"\n')
    msg = _error(path)
    assert "bearing_file" in msg and "variant bearing file" in msg


def test_the_documented_example_loads(tmp_path):
    """The variant example in the tpjb.reference.cases docstring is a working case file."""
    doc = cases.__doc__
    block = doc[doc.index("    [case]\n    extends"):doc.index("A machine variant")]
    text = "\n".join(line[4:] for line in block.rstrip().splitlines())
    path = tmp_path / "my_variant.toml"
    path.write_text(text + "\n", encoding="utf-8")
    case, base = cases.load(path), cases.load("table1_bearing")
    b = case.bearing()
    assert b.model == ModelOptions(film="literal", cavitation="none", pad_inertia="literal")
    assert b == dataclasses.replace(base.bearing(), set_clearance=b.set_clearance, model=b.model)
    assert b.set_clearance == pytest.approx(4.5 * MIL, rel=1e-12)
