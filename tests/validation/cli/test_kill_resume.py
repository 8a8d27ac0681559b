"""Faults in long runs: `tpjb startup` killed with SIGKILL partway, or inside the write of a
checkpoint, then `--resume`; a full disk or a read-only folder met while writing.

The claims, each checked against an uninterrupted run of the same command (bytes, not values):

* kill -9 of the command after its first checkpoint: its worker ends too (it watches its parent),
  the file under the result's name is a complete checkpoint (status "running", checksum good), and
  `--resume` writes a file identical byte for byte to the uninterrupted run's;
* SIGKILL of the worker in the middle of writing a checkpoint (half of the bytes written and
  fsynced into the temporary file): the result's name still holds the previous complete
  checkpoint, the partial bytes are only in a hidden ``.<name>.tmp-<pid>-*`` file that no result
  name matches, `--resume` continues from the complete checkpoint to the identical file and
  removes the stray temporary file;
* an OSError(ENOSPC) or OSError(EROFS) in a write: one line naming the file, exit status 2, and
  no file (or the previous one, unchanged) under the final name.

The faults are injected into child processes through a `sitecustomize` module on PYTHONPATH
(imported by every interpreter at start, so also by the spawned workers), which wraps
`tpjb.nonlinear.results.write_npz` when TPJB_FAULT is set.

Ramp: compressor_alternate 6000 -> 6300 rpm at 3000 rpm/s (0.1 s simulated), 12 film cells: about
3 s of integration after a few seconds of start-up on an idle 2-core machine, 20 checkpoints.
The files compared carry the git revision of the source tree (provenance), so the tree must not
change while the tests run.
"""

import errno
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from tpjb.nonlinear.results import MachineResult

ARGS = ["startup", "compressor_alternate", "--unbalance", "10 oz*in @ impeller", "--from",
        "6000rpm", "--to", "6300rpm", "--rate", "3000rpm/s", "--cells", "12", "--settle", "0.05s",
        "--jobs", "1"]
NAME = "startup_compressor_alternate_10ozin.npz"
# generous: the machine may be shared (and its other processes paused and resumed)
TIMEOUT_S = 900

SITECUSTOMIZE = '''
import os

_fault = os.environ.get("TPJB_FAULT", "")
if _fault:
    import io
    import signal

    import tpjb.nonlinear.results as _res

    _kind, _at = _fault.split(":")
    _calls = [0]
    _write_npz = _res.write_npz

    def write_npz(fh, arrays):
        _calls[0] += 1
        if _calls[0] < int(_at):
            return _write_npz(fh, arrays)
        buf = io.BytesIO()
        _write_npz(buf, arrays)
        data = buf.getvalue()
        fh.write(data[:len(data) // 2])
        fh.flush()
        os.fsync(fh.fileno())
        if _kind == "kill":
            os.kill(os.getpid(), signal.SIGKILL)
        raise OSError(int(_kind), os.strerror(int(_kind)))

    _res.write_npz = write_npz
'''


def _env(tmp_path, fault: str = "") -> dict:
    site = tmp_path / "site"
    site.mkdir(exist_ok=True)
    (site / "sitecustomize.py").write_text(textwrap.dedent(SITECUSTOMIZE))
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(site), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env.pop("TPJB_FAULT", None)
    if fault:
        env["TPJB_FAULT"] = fault
    return env


def _start(out, env, *extra):
    return subprocess.Popen([sys.executable, "-m", "tpjb.validation", *ARGS, "--out", str(out),
                             *extra], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def _run(out, env, *extra):
    p = _start(out, env, *extra)
    stdout, stderr = p.communicate(timeout=TIMEOUT_S)
    return p.returncode, stdout, stderr


def _children(pid: int) -> list[int]:
    """Pids whose parent is `pid` (Linux /proc)."""
    kids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as fh:
                    stat = fh.read()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(entry))
    return kids


def _running(pid: int) -> bool:
    """The process exists and is not a zombie (ended, not yet reaped)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _wait_gone(pids, timeout: float) -> list[int]:
    """The pids still running after at most `timeout` seconds."""
    end = time.monotonic() + timeout
    alive = list(pids)
    while alive and time.monotonic() < end:
        alive = [p for p in alive if _running(p)]
        time.sleep(0.1)
    return alive


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted run's result file (bytes)."""
    out = tmp_path_factory.mktemp("uninterrupted")
    code, _, err = _run(out, _env(out))
    assert code == 0, err
    return (out / NAME).read_bytes()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc for the worker")
def test_kill_9_then_resume_gives_the_same_bytes(tmp_path, reference):
    out = tmp_path / "run"
    env = _env(tmp_path)
    p = _start(out, env)
    end = time.monotonic() + TIMEOUT_S
    while not (out / NAME).exists():          # the first checkpoint, after 1/20 of the ramp
        assert p.poll() is None, p.communicate()[1]
        assert time.monotonic() < end, "no checkpoint appeared"
        time.sleep(0.02)
    workers = _children(p.pid)
    p.send_signal(signal.SIGKILL)
    p.communicate()
    # the orphaned worker notices within its poll interval (0.2 s) and ends itself
    assert _wait_gone(workers, 60.0) == [], "a worker outlived the killed command"
    ck = MachineResult.load(out / NAME)
    assert ck.metadata["checksum_verified"] and ck.status == "running", ck.message
    assert ck.t[-1] < 0.1 * (1 - 1e-9)                   # killed partway through the ramp
    code, stdout, err = _run(out, env, "--resume")
    assert code == 0, err
    assert (out / NAME).read_bytes() == reference
    assert MachineResult.load(out / NAME).timing == {}   # timing stays in its sidecar
    assert sorted(f.name for f in out.iterdir()) == [NAME, NAME[:-4] + ".timing.json"]


def test_killed_inside_a_checkpoint_write_leaves_the_previous_one(tmp_path, reference):
    out = tmp_path / "run"
    # the worker's second write (the second checkpoint) is cut after half of its bytes
    code, _, err = _run(out, _env(tmp_path, "kill:2"))
    assert code == 1 and "--resume" in err, err
    ck = MachineResult.load(out / NAME)                  # complete, checksum verified
    assert ck.metadata["checksum_verified"] and ck.status == "running"
    assert ck.message.startswith("checkpoint at t = ")
    dt = ck.metadata["dt_out_s"]
    first = round(round(0.1 / dt) / 20) * dt             # the first chunk's end (run_machine)
    assert abs(ck.t[-1] - first) <= 1e-9 * dt            # the first checkpoint, 1/20 of the ramp
    stray = [f for f in out.iterdir() if f.name != NAME and not f.name.endswith(".timing.json")]
    assert len(stray) == 1 and stray[0].name.startswith(f".{NAME}.tmp-"), stray
    assert not stray[0].name.endswith(".npz")            # never taken for a result
    code, _, err = _run(out, _env(tmp_path), "--resume")
    assert code == 0, err
    assert (out / NAME).read_bytes() == reference
    assert not stray[0].exists()                         # cleaned by the next write


@pytest.mark.parametrize("err", [errno.ENOSPC,
                                 pytest.param(errno.EROFS, marks=pytest.mark.slow)])
def test_full_or_read_only_folder_in_a_run(tmp_path, err):
    """The first checkpoint write fails (half written): one line naming the file, status 2."""
    out = tmp_path / "run"
    code, stdout, stderr = _run(out, _env(tmp_path, f"{err}:1"))
    assert code == 2, stderr
    lines = stderr.strip().splitlines()
    assert lines[-1] == (f"tpjb startup: cannot write or read a file ({os.strerror(err)}): "
                         f"{out / NAME}")
    assert "Traceback" not in stderr
    assert not (out / NAME).exists()
    assert [f.name for f in out.iterdir()] == []         # the temporary file was removed


@pytest.mark.parametrize("err", [errno.ENOSPC, errno.EROFS])
def test_orbit_out_into_a_full_or_read_only_folder(tmp_path, capsys, monkeypatch, err):
    """A write that fails after part of its bytes (in this process): one line naming the file,
    status 2, the previous file under the name unchanged, no temporary file left."""
    from tpjb.nonlinear import results as res
    from tpjb.validation.cli import main

    out = tmp_path / "orbit.npz"
    out.write_bytes(b"the previous file")

    def failing(fh, arrays):
        fh.write(b"PK\x03\x04 part of a zip")
        raise OSError(err, os.strerror(err))

    monkeypatch.setattr(res, "write_npz", failing)
    code = main(["orbit", "table1_bearing", "--speed", "3600rpm", "--rotating-load", "2000lbf",
                 "--revolutions", "2", "--cells", "16", "--no-progress", "--out", str(out)])
    assert code == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert lines[-1] == f"tpjb orbit: cannot write or read a file ({os.strerror(err)}): {out}"
    assert out.read_bytes() == b"the previous file"
    assert [f.name for f in tmp_path.iterdir()] == ["orbit.npz"]
