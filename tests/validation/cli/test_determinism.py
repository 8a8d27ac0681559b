"""Determinism: the same command gives the same result files, byte for byte.

* `tpjb startup` with --jobs 1 and with --jobs 2 (every level in a single-threaded worker either
  way): identical per-run .npz files;
* `tpjb orbit --out` and `tpjb simulate --out` run twice in this process, with the pipeline's
  equilibrium caches cleared in between (so that the second run recomputes its start as well):
  identical .npz files;
* `tpjb validate --report` twice: identical results.json and CSV tables (the wall times are in
  timing.json, which is allowed to differ);
* the .npz bytes do not depend on the time of writing (np.savez stamped it into every member).

Bitwise, not allclose: the claim is that nothing but the inputs and the software enter a file.
"""

import json
import zipfile

import numpy as np

from tpjb.nonlinear import results as res
from tpjb.validation.cli import main

STARTUP = ["startup", "compressor_alternate", "--unbalance", "10,20 oz*in @ impeller", "--from",
           "6000rpm", "--to", "6150rpm", "--rate", "3000rpm/s", "--cells", "12", "--settle",
           "0.05s"]


def _clear_caches():
    from tpjb.validation.pipeline import bearing_runs, machine_runs

    bearing_runs._EQ_CACHE.clear()
    machine_runs._MEQ_CACHE.clear()


def test_npz_bytes_do_not_depend_on_the_time_of_writing(tmp_path, monkeypatch):
    import time

    arrays = {"t": np.linspace(0.0, 1.0, 7), "state": np.arange(12.0).reshape(6, 2)}
    a = res.save_arrays(tmp_path / "a.npz", arrays, {"kind": "test"}, {"t": "s"})
    # a clock two days later: zipfile reads time.localtime / time.time for a member's date
    later = time.time() + 2 * 86400
    monkeypatch.setattr(time, "time", lambda: later)
    b = res.save_arrays(tmp_path / "b.npz", arrays, {"kind": "test"}, {"t": "s"})
    assert open(a, "rb").read() == open(b, "rb").read()
    with zipfile.ZipFile(a) as z:
        assert {i.date_time for i in z.infolist()} == {res.ZIP_DATE}
    got, _ = res.load_arrays(a, ("t", "state"))
    np.testing.assert_array_equal(got["state"], arrays["state"])


def test_startup_files_do_not_depend_on_jobs(tmp_path, capsys):
    one, two = tmp_path / "one", tmp_path / "two"
    assert main([*STARTUP, "--jobs", "1", "--out", str(one)]) == 0
    assert main([*STARTUP, "--jobs", "2", "--out", str(two)]) == 0
    capsys.readouterr()
    names = sorted(p.name for p in one.glob("*.npz"))
    assert names == ["startup_compressor_alternate_10ozin.npz",
                     "startup_compressor_alternate_20ozin.npz"]
    for name in names:
        assert (one / name).read_bytes() == (two / name).read_bytes(), name
        # the wall time is beside the file, not in it
        meta = res.MachineResult.load(one / name).metadata
        assert "wall_s" not in meta["solver"] and "wall_s" not in meta["resume"]
        timing = res.read_timing(one / name)
        assert timing["wall_s"] > 0 and timing["result_file"] == name


def test_orbit_and_simulate_files_are_identical_when_run_twice(tmp_path, capsys):
    orbit = ["orbit", "table1_bearing", "--speed", "3600rpm", "--rotating-load", "2000lbf",
             "--revolutions", "3", "--cells", "16", "--no-progress"]
    simulate = ["simulate", "compressor_alternate", "--speed", "6300rpm", "--unbalance",
                "20 oz*in @ impeller", "--revolutions", "2", "--cells", "12", "--no-progress",
                "--settle", "0.05s"]
    for label, args in (("orbit", orbit), ("simulate", simulate)):
        paths = []
        for k in range(2):
            _clear_caches()
            paths.append(tmp_path / f"{label}{k}.npz")
            assert main([*args, "--out", str(paths[-1])]) == 0
        assert paths[0].read_bytes() == paths[1].read_bytes(), label
        assert res.read_timing(paths[0])["wall_s"] > 0
    capsys.readouterr()


def test_validate_report_files_are_identical_when_run_twice(tmp_path, capsys):
    # film-limits: closed-form limits, with a table; step-convergence would add wall-time columns
    # but runs for minutes; the wall-time split itself is checked on a made-up result below
    dirs = [tmp_path / "r0", tmp_path / "r1"]
    for d in dirs:
        assert main(["validate", "film-limits", "--quick", "--report", str(d)]) == 0
    capsys.readouterr()
    files = sorted(p.name for p in dirs[0].iterdir() if p.suffix in (".json", ".csv"))
    assert "results.json" in files and "timing.json" in files
    for name in files:
        if name != "timing.json":
            assert (dirs[0] / name).read_bytes() == (dirs[1] / name).read_bytes(), name
    timing = json.loads((dirs[0] / "timing.json").read_text())
    assert timing["studies"]["film-limits"]["seconds"] > 0 and timing["wall_seconds"] > 0


def test_wall_times_leave_results_json_and_csv():
    from tpjb.validation.registry import StudyResult
    from tpjb.validation.report import is_wall_time, results_json, table_csv, timing_json

    r = StudyResult("x", True, {"err": 0.1, "wall_s": 3.0, "local_seconds": 2.0},
                    {"err": 1.0}, table=[{"case": "a", "wall_s": 1.5, "steps": 10},
                                         {"case": "b", "wall_s": 2.5, "steps": 12}],
                    seconds=4.0)
    doc = json.loads(results_json([r]))["studies"][0]
    assert "seconds" not in doc and set(doc["metrics"]) == {"err"}
    assert doc["table"] == [{"case": "a", "steps": 10}, {"case": "b", "steps": 12}]
    assert table_csv(r.table) == "case,steps\na,10\nb,12\n"
    t = json.loads(timing_json([r], 9.0))
    assert t["wall_seconds"] == 9.0
    assert t["studies"]["x"] == {"seconds": 4.0, "metrics": {"wall_s": 3.0, "local_seconds": 2.0},
                                 "table": {"0": {"wall_s": 1.5}, "1": {"wall_s": 2.5}}}
    assert json.loads(results_json([r], timing=True))["studies"][0]["seconds"] == 4.0
    assert not any(is_wall_time(k) for k in ("t_end_s", "settle_time_s", "steps", "seconds_x"))
