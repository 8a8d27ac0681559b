"""Study `paper-compressor`, the machinery: a tiny version (one configuration, the two end
unbalances, a short ramp near the critical, 3 steady revolutions) in two processes writes one
result file per run, reuses them on a rerun, computes every check with a verdict and draws its
figures; a run that stops keeps its partial file and is named with its reason; the content key
follows the case text and the run parameters. The quick study itself is a slow test (it is the
main job's version, about 2 minutes on 2 cores)."""

import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

from tpjb.nonlinear.errors import SimulationError
from tpjb.reference.units import OZ_IN, RPM
from tpjb.validation.plots.paper_compressor import paper_compressor_figures
from tpjb.validation.studies.compressor import paper_compressor_checks as pc
from tpjb.validation.studies.compressor.paper_compressor import (Settings, paper_compressor,
                                                                 run_table, steady_spec)
from tpjb.validation.studies.compressor.paper_compressor_results import (
    PaperCompressorResult, steady_orbit)
from tpjb.validation.studies.compressor.paper_compressor_runs import (RunSpec, execute_run,
                                                                      stored_record)

TINY = Settings(levels="ends", skip_time=0.3, steady_revolutions=3, steady_window=2,
                study_1987=None, settle_time=0.5)


def test_tiny_study_writes_reuses_judges_and_draws(tmp_path, case_copy):
    case = str(case_copy(tmp_path / "case"))
    runs = tmp_path / "runs"
    log = io.StringIO()
    r = paper_compressor(TINY, roles={"alternate": case}, folder=runs, jobs=2, log=log,
                         quick=True)
    assert r.metrics["runs_unaccounted"] == 0, r.message
    rows = r.table
    assert [(row["run"], row["unbalance_oz_in"]) for row in rows] == [
        ("startup", pytest.approx(5.0)), ("startup", pytest.approx(20.0)),
        ("steady", pytest.approx(20.0))]                 # in plan order, not finishing order
    files = sorted(p.name for p in runs.glob("*.npz"))
    assert [f for f in files if not f.startswith("linear_")] == [
        "startup_compressor_alternate_20ozin.npz", "startup_compressor_alternate_5ozin.npz",
        "steady_compressor_alternate_20ozin.npz"]                    # no checkpoint left
    linear_files = [f for f in files if f.startswith("linear_compressor_alternate_")]
    assert len(linear_files) == 1          # the linear grid over the (whole) range, by its key
    for row in rows:
        rec = stored_record(row["file"])
        assert rec["outcome"] == row["status"] and len(rec["key"]) == 64
        assert "+src." in rec["code"] and case in rec["case_files"]
    lines = log.getvalue().splitlines()
    assert len(lines) == 4 and all(l.startswith("paper-compressor [") for l in lines)
    assert sum("startup compressor_alternate" in l for l in lines) == 2
    # every check has a verdict; the other configurations' are not evaluable and say why
    assert len(r.checks) == len(pc.CHECKS) and all(c.verdict in pc.VERDICTS for c in r.checks)
    by_name = {c.name: c for c in r.checks}
    assert by_name["original_critical_rises"].reason == "no original configuration in the study"
    assert "quick: only the smallest and largest" in by_name["alternate_critical_stationary"].reason
    steady_check = by_name["alternate_steady_pivots_in_contact"]   # needs only the steady run
    assert steady_check.verdict in ("agrees", "disagrees"), steady_check
    assert set(steady_check.numbers) >= {"alternate_steady_orbit_mil",
                                            "alternate_steady_pad0_unloaded_pct"}
    assert json.loads(json.dumps(r.to_dict()))["checks"][0]["name"] == r.checks[0].name
    assert math.isfinite(r.metrics["linear_vs_nonlinear_impeller_end"])
    # figures from the typed result
    paths = paper_compressor_figures(r, tmp_path / "fig")
    assert len(paths) == 5 and all(Path(p).stat().st_size > 10_000 for p in paths)
    # a rerun with the same inputs reuses every file, whatever the number of processes
    stamps = {p: p.stat().st_mtime_ns for p in runs.glob("*.npz")}
    r2 = paper_compressor(TINY, roles={"alternate": case}, folder=runs, jobs=1, log=io.StringIO(),
                          quick=True)
    assert all(row["reused"] for row in r2.table)
    assert stamps == {p: p.stat().st_mtime_ns for p in runs.glob("*.npz")}
    for a, b in zip(rows, r2.table):
        assert a["impeller_peak_mil" if a["run"] == "startup" else "impeller_orbit_mil"] == \
            b["impeller_peak_mil" if b["run"] == "startup" else "impeller_orbit_mil"]


def test_a_stopped_run_keeps_its_partial_file_and_is_named(tmp_path, monkeypatch, case_copy):
    """A SimulationError from the pipeline (here raised after two real revolutions, as a film
    contact would) is a stop: the partial result is written, reused, read up to the stop, named
    in the table with its reason, and the checks that need the run are not evaluable."""
    from tpjb.validation.pipeline import machine_runs

    real = machine_runs.steady_run

    def stops_after_two(case, amount, speed, revolutions, **kw):
        partial = real(case, amount, speed, 2, **kw)
        raise SimulationError("bearing 'impeller_end' pad 2: film contact at t = 0.019 s; "
                              "results up to that time are kept in .partial", partial=partial,
                              reason="bearing 'impeller_end' pad 2: film contact at t = 0.019 s")

    monkeypatch.setattr(machine_runs, "steady_run", stops_after_two)
    case = str(case_copy(tmp_path / "case"))
    spec = steady_spec(case, TINY)
    out = execute_run(spec, tmp_path / "runs")
    assert (out.status, out.reused) == ("stopped", False)
    assert out.reason.startswith("bearing 'impeller_end' pad 2: film contact")
    again = execute_run(spec, tmp_path / "runs")
    assert (again.status, again.reused, again.reason) == ("stopped", True, out.reason)
    from tpjb.validation.pipeline.machine_runs import machine_case

    orbit = steady_orbit(out, machine_case(case).machine, TINY.steady_window)
    assert orbit.revolutions_done < spec.revolutions and orbit.bearing("impeller_end").x.size
    result = PaperCompressorResult(roles={"alternate": case}, levels={case: ()},
                                   ranges={case: (1.0, 2.0)}, startups=(), steady=(orbit,),
                                   linear={}, linear_1987={})
    (row,) = run_table(result, [out])
    assert row["status"] == "stopped" and "film contact" in row["reason"]
    c = {c.name: c for c in pc.evaluate(result)}["alternate_steady_pivots_in_contact"]
    assert c.verdict == "not evaluable" and "stopped after" in c.reason


def test_the_content_key_follows_the_case_text_and_the_run_parameters(tmp_path, case_copy):
    case = case_copy(tmp_path / "case")
    spec = RunSpec("startup", str(case), 5 * OZ_IN, "impeller", start=3000 * RPM,
                   end=3300 * RPM, rate=300 * RPM)
    key = spec.key()
    assert spec.key() == key
    assert RunSpec("startup", str(case), 10 * OZ_IN, "impeller", start=3000 * RPM,
                   end=3300 * RPM, rate=300 * RPM).key() != key
    assert RunSpec("startup", str(case), 5 * OZ_IN, "impeller", start=3000 * RPM,
                   end=3300 * RPM, rate=300 * RPM, cells=20).key() != key
    fast = RunSpec("startup", str(case), 5 * OZ_IN, "impeller", start=3000 * RPM,
                   end=3300 * RPM, rate=300 * RPM, integrator="fast")
    assert fast.key() != key and fast.parameters()["integrator"] == "fast"
    # the default path stays out of the parameters: the keys of the runs stored before
    assert "integrator" not in spec.parameters()
    bearings = case.parent / "compressor_alternate_bearings.toml"
    bearings.write_text(bearings.read_text() + "\n# an edit of the bearing file\n")
    assert spec.key() != key                 # the bearing file is part of the case's text


def test_run_spec_rejects_a_ramp_without_range():
    from tpjb.nonlinear.errors import InputError

    with pytest.raises(InputError, match="start, end, rate"):
        RunSpec("startup", "compressor_alternate", 1e-3, "impeller", start=300.0, end=200.0,
                rate=30.0)
    with pytest.raises(InputError, match="kind"):
        RunSpec("sweep", "compressor_alternate", 1e-3, "impeller")
    with pytest.raises(InputError, match="integrator"):
        RunSpec("startup", "compressor_alternate", 1e-3, "impeller", start=200.0, end=300.0,
                rate=30.0, integrator="rk4")


@pytest.mark.slow
def test_quick_study_passes_its_software_checks(tmp_path):
    from tpjb.validation.registry import run_study

    r = run_study("paper-compressor", quick=True, output_dir=tmp_path)
    assert r.passed, r.message
    assert (tmp_path / "paper-compressor" / "quick").is_dir()
    assert len(r.checks) == len(pc.CHECKS)
    assert np.isfinite(r.metrics["linear_vs_nonlinear_impeller_end"])
