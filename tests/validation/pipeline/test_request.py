"""The run request (`tpjb.validation.pipeline.request`): immutable and keyed by content, one case
load per request, and the same bearings whichever route builds it (--model, the what-if keywords,
the serialised TOML form)."""

from __future__ import annotations

import dataclasses
import pickle

import numpy as np
import pytest

from tpjb.nonlinear.bearing import Inlet
from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases, units
from tpjb.reference.units import OZ_IN, RPM
from tpjb.validation.cli import _model_option
from tpjb.validation.pipeline import machine_runs
from tpjb.validation.pipeline.request import (CavitationPressure, InletOverride, InletValue,
                                              ModelOption, RunRequest, as_request)
from tpjb.validation.pipeline.what_if import cavitation_change, inlet_change, with_bearings


def _bearings(case):
    if hasattr(case, "machine"):
        return [s.bearing for s in case.machine.bearings]
    return list(case.bearings.values())


def test_request_is_immutable_and_keyed_by_content():
    a = RunRequest("compressor_original", (ModelOption("film", "literal"),))
    b = RunRequest.load("compressor_original").with_changes(ModelOption("film", "literal"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.case = "compressor_alternate"
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.changes = ()
    assert isinstance(a.changes, tuple)
    # equal, hashed and keyed by (case, changes), whether or not the case is parsed yet
    assert a == b and hash(a) == hash(b) and a.key == b.key and len({a, b}) == 1
    other = a.with_changes(CavitationPressure(-101325.0))
    assert other != a and other.key != a.key
    assert a.changes == (ModelOption("film", "literal"),)       # with_changes made a new one
    # order is part of the content: changes apply in order
    c1 = RunRequest("table1_bearing", (InletValue("ram_fraction", 0.1), ModelOption("film", "literal")))
    c2 = RunRequest("table1_bearing", (ModelOption("film", "literal"), InletValue("ram_fraction", 0.1)))
    assert c1 != c2
    # a pickled request (a worker's) carries (case, changes), not the parsed case
    back = pickle.loads(pickle.dumps(b))
    assert back == b and back._base is None and b._base is not None


def test_bad_changes_are_input_errors():
    with pytest.raises(InputError, match="film"):
        ModelOption("film", "sideways")
    with pytest.raises(InputError):
        ModelOption("no_such_option", "x")
    with pytest.raises(InputError):
        InletValue("ram_fraction", 2.0)
    with pytest.raises(InputError):
        RunRequest(RunRequest("table1_bearing"))
    # the object-only changes have no case-file form
    with pytest.raises(InputError, match="CavitationPressure"):
        as_request("table1_bearing", cavitation_pressure=-1e4).toml_documents("/tmp")


def test_the_case_is_parsed_once_and_changes_applied_once(monkeypatch):
    calls = []
    real = cases.load
    monkeypatch.setattr(cases, "load", lambda name: calls.append(name) or real(name))
    req = RunRequest("compressor_original", (CavitationPressure(-101325.0),))
    assert req.changed is req.changed
    assert machine_runs.machine_case(req) is req.changed
    assert calls == ["compressor_original"]
    # the unchanged case is the file's, the changed one differs only in its bearing models
    assert req.base.machine.rotor is req.changed.machine.rotor
    assert all(b.lubricant.cavitation_pressure == -101325.0 for b in _bearings(req.changed))


@pytest.mark.parametrize("case", ["compressor_original", "table1_bearing"])
def test_model_route_whatif_route_and_toml_form_give_the_same_bearings(case, tmp_path):
    """--model supply_pressure=..,ram_fraction=.. sets both inlet fields on every bearing with
    pads: the what-if route (`inlet=Inlet(...)`, the `InletOverride` change, `what_if.inlet_change`
    on the loaded machine) must give equal Bearing objects, and so must the serialised form loaded
    by the case parser."""
    options = _model_option.parse("supply_pressure=20psi,ram_fraction=0.1,film=literal")
    by_model = _model_option.request(case, options)
    inlet = Inlet(units.to_si("20psi", "pressure", "p"), 0.1)
    by_whatif = as_request(case, inlet=inlet).with_changes(ModelOption("film", "literal"))
    assert _bearings(by_model.changed) == _bearings(by_whatif.changed)
    assert all(b.inlet == inlet and b.model.film == "literal" for b in _bearings(by_model.changed))
    from_file = cases.load(by_model.write_toml(tmp_path))
    assert _bearings(from_file) == _bearings(by_model.changed)
    base = cases.load(case)
    if hasattr(base, "machine"):
        by_hand = with_bearings(base.machine, inlet_change(inlet))
        assert [s.bearing.inlet for s in by_hand.bearings] == [
            b.inlet for b in _bearings(by_model.changed)]


def test_model_and_whatif_requests_build_identical_systems():
    """The same inlet change by --model and by the what-if keyword: the machine systems hold
    the same bearing objects and bit-identical parameter arrays."""
    options = _model_option.parse("supply_pressure=0psi,ram_fraction=0")
    by_model = _model_option.request("compressor_original", options)
    w = 3000 * RPM
    a = machine_runs.machine_system(by_model, w)
    b = machine_runs.machine_system("compressor_original", w, inlet=Inlet())
    assert [blk.bearing for blk in a.blocks] == [blk.bearing for blk in b.blocks]
    assert np.array_equal(a.mp, b.mp) and np.array_equal(a.omega, b.omega)


def test_keyword_what_ifs_are_request_changes():
    p = -0.3e5
    old = with_bearings(cases.load("compressor_alternate").machine, cavitation_change(p))
    new = machine_runs.machine_case("compressor_alternate", cavitation_pressure=p).machine
    assert new == old
    req = as_request("compressor_alternate", p, Inlet())
    assert req.changes == (CavitationPressure(p), InletOverride(Inlet()))
    assert as_request(req) is req


@pytest.mark.parametrize("ramp", [(500 * RPM, 600 * RPM), (600 * RPM, 500 * RPM)])
def test_startup_and_steady_runs_load_the_case_once(monkeypatch, ramp):
    """startup_run (a run-up and a run-down, which builds two more systems for its start) and
    steady_run parse the case file once per call: every step gets the one request. The
    integration itself is stubbed out; the equilibrium cache is emptied so that it is built."""
    calls = []
    real = cases.load
    monkeypatch.setattr(cases, "load", lambda name: calls.append(name) or real(name))
    monkeypatch.setattr(machine_runs, "_MEQ_CACHE", {})
    seen = []
    monkeypatch.setattr(machine_runs, "_run_recorded",
                        lambda ms, y0, t_end, meta, **kw: seen.append(meta) or meta)
    start, end = ramp
    machine_runs.startup_run("compressor_alternate", 20 * OZ_IN, start, end, 300 * RPM,
                             cells=8, settle_time=0.0)
    assert calls == ["compressor_alternate"]
    assert seen[-1]["case"] == "compressor_alternate" and "changes" not in seen[-1]
    calls.clear()
    machine_runs.steady_run("compressor_alternate", 20 * OZ_IN, start, cells=8, settle_time=0.0,
                            cavitation_pressure=-1e4)
    assert calls == ["compressor_alternate"]
    assert seen[-1]["changes"] == [{"change": "cavitation_pressure", "value": -1e4}]
