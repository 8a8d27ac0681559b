"""Study `paper-compressor` resumes an interrupted run: killed with SIGKILL (no clean-up of any
kind) after some run files exist, a rerun into the same folder reuses the finished runs (their
files untouched, byte for byte), continues the startup that was cut from its checkpoint, and ends
with the metrics of an uninterrupted run and run files whose arrays are bitwise those of the
uninterrupted run.

Why bitwise: every run of the study is computed in a process with one BLAS / numba thread (the
interrupted child is started so; the job pool spawns its workers so), with the same code and the
same inputs, so a run is a deterministic sequence of floating-point operations; a checkpoint holds
the integrator's whole state (the records so far, the per-revolution statistics, the counters and
the state vector), so continuing from it repeats the same operations. Only a file's metadata differs (wall times),
and with it the file's checksum over its metadata and arrays: both are left out of the
comparison.

Default run: the tiny study of test_paper_compressor (the alternate machine, its two end
unbalances over a short ramp near the critical, three steady revolutions) driven through
`paper_compressor`, the interrupted one in a child process. Slow: the command itself,
``tpjb validate paper-compressor --quick --report DIR``, killed and rerun, against an
uninterrupted command into another folder: results.json metrics equal, and its stderr log obeys
the console rules (no carriage return, no line over 300 characters, one line per finished job).
"""

import dataclasses
import io
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from tpjb.validation.studies.compressor.paper_compressor import Settings, paper_compressor

TINY = Settings(levels="ends", skip_time=0.3, steady_revolutions=3, steady_window=2,
                study_1987=None, settle_time=0.5)
SINGLE_THREAD = {k: "1" for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
                                  "NUMBA_NUM_THREADS")}
KILL_TIMEOUT_S = 900.0


def _env() -> dict:
    return {**os.environ, **SINGLE_THREAD}


def kill_when(proc, ready, what: str) -> None:
    """SIGKILL `proc` as soon as `ready()` is true; fail if it ended first (nothing to resume)."""
    t0 = time.monotonic()
    while not ready():
        assert proc.poll() is None, f"the run ended (code {proc.returncode}) before {what}"
        assert time.monotonic() - t0 < KILL_TIMEOUT_S, f"no {what} after {KILL_TIMEOUT_S} s"
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=60) == -signal.SIGKILL


def snapshot(folder: Path) -> dict:
    """{file name: bytes} of the finished run files (checkpoints left out)."""
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.npz"))
            if ".checkpoint-" not in p.name}


def arrays(path) -> dict:
    with np.load(path, allow_pickle=False) as d:
        return {k: d[k] for k in d.files if k not in ("metadata", "checksum")}


def assert_bitwise_same_runs(folder: Path, reference: Path) -> None:
    names = sorted(snapshot(folder))
    assert names == sorted(snapshot(reference))
    for name in names:
        a, b = arrays(folder / name), arrays(reference / name)
        assert a.keys() == b.keys(), name
        for k in a:
            assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, (name, k)
            assert a[k].tobytes() == b[k].tobytes(), f"{name}: {k} differs"


def same_metrics(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(
        (x == y) or (isinstance(x, float) and isinstance(y, float) and np.isnan(x) and np.isnan(y))
        for x, y in ((a[k], b[k]) for k in a))


CHILD = textwrap.dedent("""
    import io, sys
    from tpjb.validation.studies.compressor.paper_compressor import Settings, paper_compressor
    settings = Settings(levels="ends", skip_time=0.3, steady_revolutions=3, steady_window=2,
                        study_1987=None, settle_time=0.5)
    paper_compressor(settings, roles={{"alternate": {case!r}}}, folder={folder!r}, jobs=1,
                     log=sys.stderr, quick=True)
""")


@pytest.fixture(scope="module")
def tiny_reference(tmp_path_factory, case_copy):
    """(case path, run folder, StudyResult) of an uninterrupted tiny study."""
    root = tmp_path_factory.mktemp("tiny_reference")
    case = str(case_copy(root / "case"))
    reference = paper_compressor(TINY, roles={"alternate": case}, folder=root / "runs", jobs=2,
                                 log=io.StringIO(), quick=True)
    assert reference.metrics["runs_unaccounted"] == 0, reference.message
    return case, root / "runs", reference


def test_a_killed_tiny_study_resumes_with_the_same_results(tmp_path, tiny_reference):
    case, ref_dir, reference = tiny_reference
    run_dir = tmp_path / "runs"

    # interrupted: the first startup finished, the second one cut after a checkpoint
    first = run_dir / "startup_compressor_alternate_5ozin.npz"
    with open(tmp_path / "child.log", "w") as log:
        child = subprocess.Popen([sys.executable, "-c", CHILD.format(case=case,
                                                                     folder=str(run_dir))],
                                 stderr=log, stdout=log, env=_env())
        kill_when(child, lambda: first.is_file() and any(run_dir.glob(
            "startup_compressor_alternate_20ozin.checkpoint-*.npz")),
            "a finished startup and a checkpoint of the next")
    before = snapshot(run_dir)
    assert list(before) == [first.name]

    log = io.StringIO()
    resumed = paper_compressor(TINY, roles={"alternate": case}, folder=run_dir, jobs=2, log=log,
                               quick=True)
    assert {row["file"].rsplit("/", 1)[-1]: row["reused"] for row in resumed.table} == {
        "startup_compressor_alternate_5ozin.npz": True,
        "startup_compressor_alternate_20ozin.npz": False,
        "steady_compressor_alternate_20ozin.npz": False}
    assert "startup compressor_alternate 5 oz in: completed (reused)" in log.getvalue()
    after = snapshot(run_dir)
    assert after[first.name] == before[first.name]              # untouched, byte for byte
    assert not list(run_dir.glob("*.checkpoint-*"))               # the resumed one cleaned up
    assert same_metrics(resumed.metrics, reference.metrics)
    assert [c.verdict for c in resumed.checks] == [c.verdict for c in reference.checks]
    assert_bitwise_same_runs(run_dir, ref_dir)


def test_the_readme_figure_is_redrawn_from_the_run_files_alone(tmp_path, tiny_reference):
    """The README figure's command reads the finished runs as they are (nothing is run): the
    same curves as the study's own result, the same bytes when drawn twice; a plan whose runs
    are not in the folder (another ramp rate) is refused."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.validation.plots.readme_figure import readme_figure
    from tpjb.validation.studies.compressor.paper_compressor_readme import result_from_folder

    case, ref_dir, reference = tiny_reference
    data, note = result_from_folder(ref_dir, TINY, roles={"alternate": case})
    assert [(s.amount, s.status, s.reused) for s in data.startups] == [
        (s.amount, s.status, True) for s in reference.data.startups]
    for mine, theirs in zip(data.startups, reference.data.startups):
        for a, b in zip(mine.bearings, theirs.bearings):
            assert a.name == b.name and np.array_equal(a.half_pp, b.half_pp)
    assert np.array_equal(data.linear[case].response, reference.data.linear[case].response)
    assert note.startswith("tpjb paper-compressor (full): startups at 300 rpm/s") and "source " in note
    one = readme_figure(data, tmp_path / "one.svg", note)
    two = readme_figure(result_from_folder(ref_dir, TINY, roles={"alternate": case})[0],
                        tmp_path / "two.svg", note)
    assert Path(one).read_bytes() == Path(two).read_bytes()
    other = dataclasses.replace(TINY, rate=2 * TINY.rate)               # another plan
    with pytest.raises(InputError, match="run file"):
        result_from_folder(ref_dir, other, roles={"alternate": case})


def _validate(report: Path, log: Path):
    return subprocess.Popen([sys.executable, "-m", "tpjb.validation", "validate",
                             "paper-compressor", "--quick", "--jobs", "2", "--report", str(report)],
                            stdout=subprocess.DEVNULL, stderr=open(log, "w"), env=_env())


def _metrics(report: Path) -> dict:
    doc = json.loads((report / "results.json").read_text())
    (study,) = [s for s in doc["studies"] if s["name"] == "paper-compressor"]
    return study["metrics"]


@pytest.mark.slow
def test_a_killed_quick_command_resumes_with_the_same_results(tmp_path):
    ref, out = tmp_path / "reference", tmp_path / "out"
    assert _validate(ref, tmp_path / "reference.log").wait(timeout=3600) == 0
    runs = out / "paper-compressor" / "quick"
    proc = _validate(out, tmp_path / "killed.log")
    kill_when(proc, lambda: len(snapshot(runs)) >= 4 if runs.is_dir() else False,
              "four finished run files")
    before = snapshot(runs)
    assert _validate(out, tmp_path / "resumed.log").wait(timeout=3600) == 0
    after = snapshot(runs)
    assert all(after[name] == data for name, data in before.items())     # reused untouched
    resumed_log = (tmp_path / "resumed.log").read_text()
    assert resumed_log.count("(reused)") >= sum(not n.startswith("linear_") for n in before)
    assert same_metrics(_metrics(out), _metrics(ref))
    assert_bitwise_same_runs(runs, ref / "paper-compressor" / "quick")
    for log in ("reference.log", "resumed.log"):
        text = (tmp_path / log).read_text()
        assert "\r" not in text and max(map(len, text.splitlines())) <= 300
        jobs = [ln for ln in text.splitlines() if ln.startswith("paper-compressor [")]
        done, total = jobs[-1].split("[")[1].split("]")[0].split("/")
        assert int(done) == int(total) == len(jobs)      # one line per finished job, no more
