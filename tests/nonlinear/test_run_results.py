"""The two result types share their names (status, message, success, solver, to_dict, records,
statistics); status uses one vocabulary; files written before that vocabulary still load."""

import json

import numpy as np
import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.results import (FORMAT, MachineResult, TransientResult, normalize_status)
from tpjb.nonlinear.step_stats import N_J, N_MJ, N_PAD_STATS

SHARED = ("status", "message", "success", "solver", "metadata", "to_dict", "save", "load", "t",
          "state", "pivot_load", "h_min", "film_force", "rev_journal", "rev_pads")


def _transient(status="finished"):
    n, p, r = 5, 3, 2
    return TransientResult(
        t=np.arange(n) * 0.1, state=np.zeros((n, 4 + 4 * p)), pivot_load=np.ones((n, p)),
        h_min=np.ones((n, p)), film_force=np.zeros((n, 2)), rev_start=np.arange(r) * 0.2,
        rev_journal=np.zeros((r, N_J)), rev_pads=np.zeros((N_PAD_STATS, r, p)),
        state_names=[f"s{i}" for i in range(4 + 4 * p)],
        metadata={"kind": "bearing-orbit", "status": status, "message": "periodic after 2",
                  "solver": {"steps": 12, "rejected": 1}, "revolution_period_s": 0.2,
                  "clearance_m": 1e-4})


def _machine(status="finished"):
    n, p, b, r = 4, 5, 2, 3
    return MachineResult(
        t=np.arange(n) * 0.1, speed=np.full(n, 600.0), state=np.zeros((n, 30)),
        journal=np.zeros((n, 2 * b)), pivot_load=np.ones((n, p)), h_min=np.ones((n, p)),
        film_force=np.zeros((n, 2 * b)), rev_time=np.arange(r) * 0.01, rev_speed=np.full(r, 600.0),
        rev_journal=np.zeros((r, b, N_MJ)), rev_pads=np.zeros((N_PAD_STATS, r, p)),
        metadata={"kind": "machine", "status": status, "message": "reached t = 0.3 s",
                  "solver": {"steps": 40}, "bearings": ["a", "b"], "pad_counts": [2, 3]})


@pytest.mark.parametrize("make", [_transient, _machine])
def test_both_results_carry_the_shared_names_and_a_plain_to_dict(make):
    r = make()
    for name in SHARED:
        assert hasattr(r, name), name
    d = r.to_dict()
    assert json.loads(json.dumps(d)) == d               # plain JSON types only
    assert (d["status"], d["message"], d["success"]) == ("finished", r.message, True)
    assert d["solver"] == r.metadata["solver"] and d["kind"] == r.metadata["kind"]
    assert d["shapes"]["rev_pads"] == list(r.rev_pads.shape)
    assert make("stopped").success is False and make("running").status == "running"


@pytest.mark.parametrize("make, legacy, new", [(_transient, "ok", "finished"),
                                               (_transient, "failed", "stopped"),
                                               (_machine, "ok", "finished"),
                                               (_machine, "failed", "stopped")])
def test_files_written_with_the_old_status_names_load(tmp_path, make, legacy, new):
    """A file laid out exactly as the save() before the status vocabulary wrote it (np.savez of the
    arrays plus the metadata as one JSON string, status "ok" / "failed") loads, and reads its
    status in the new names."""
    r = make(legacy)
    meta = dict(r.metadata, format=FORMAT, software_version="0.1.0", units={})
    if isinstance(r, TransientResult):
        meta["state_names"] = r.state_names
    path = tmp_path / "old.npz"
    np.savez(path, metadata=np.array(json.dumps(meta)),
             **{k: getattr(r, k) for k in r.ARRAY_FIELDS})
    back = type(r).load(path)
    assert back.status == new and back.success == (new == "finished")
    assert back.metadata["status"] == legacy              # the file itself is not rewritten
    for k in r.ARRAY_FIELDS:
        assert np.array_equal(getattr(back, k), getattr(r, k)), k


def test_status_names_are_checked():
    assert normalize_status("ok") == "finished" and normalize_status("stopped") == "stopped"
    with pytest.raises(InputError) as e:
        normalize_status("done")
    assert e.value.field == "status"


def test_a_real_run_reports_finished(small_system, start_state):
    from tpjb.nonlinear.runs import run_orbit

    system = small_system(2000.0)
    r = run_orbit(system, start_state(system), revolutions=2, min_revolutions=2,
                  samples_per_rev=40, progress=False)
    assert r.status == "finished" and r.success and r.message == r.metadata["message"]
    assert r.solver["steps"] > 0 and r.to_dict()["solver"] == r.solver
