"""What every `tpjb` command that shows progress writes on stderr, seen from outside the process.

Each command runs in a child process, its file descriptor 2 redirected the way a user redirects
it: once to a file (a log) and once to a pseudo-terminal (python's `pty`). In a log there must be
no carriage return (no redrawn bar), no line longer than MAX_LINE characters, and one plain line
per finished run or study (plus the display's closing line where the command has one); on the
terminal a tqdm bar must be drawn (redrawn in place: a carriage return, a count "n/total").

The commands are the short versions of the other CLI tests (two revolutions, a 300 rpm ramp, the
tiny design space's linear stage, two quick studies). `tpjb validate paper-compressor` itself is
the 2-minute quick study, too long for the default run: here its job pool (the only progress
output it adds) runs two real linear jobs in two processes; the whole command's log is checked by
the slow resume test (tests/validation/studies/test_paper_compressor_resume.py).

To pay the import and compiled-kernel loading once per mode, one child runs all commands in turn
through `tpjb.validation.cli.main` (what the `tpjb` script calls) and writes a marker line
"@@ <name>" on stderr before each, which splits the stream per command.
"""

import fcntl
import os
import pty
import re
import struct
import subprocess
import sys
import termios
import textwrap

import pytest

MAX_LINE = 300
INTERIM = re.compile(r"^[^:]+: \d+/\d+ \w+ after \d+ s(, .*)?$")   # progress.Progress.update
BAR = re.compile(r"\r[^\r\n]*\d+/\d+ \[")       # tqdm's redrawn "... 1/2 [00:01<00:01, ...]"

COMMANDS = {
    "orbit": ["orbit", "table1_bearing", "--speed", "3600rpm", "--rotating-load", "2000lbf",
              "--revolutions", "2", "--cells", "8"],
    "simulate": ["simulate", "compressor_alternate", "--speed", "6300rpm", "--unbalance",
                 "20 oz*in @ impeller", "--revolutions", "2", "--cells", "8", "--settle", "0.05s"],
    "startup": ["startup", "compressor_alternate", "--unbalance", "10,20 oz*in @ impeller",
                "--from", "6000rpm", "--to", "6300rpm", "--rate", "3000rpm/s", "--out", "{tmp}/st",
                "--jobs", "2", "--cells", "8", "--settle", "0.05s"],
    "sweep": ["sweep", "{space}", "--out", "{tmp}/sw", "--jobs", "1", "--stage", "linear"],
    "validate": ["validate", "film-limits", "rotor-jeffcott", "--quick"],
}

# the paper-compressor job pool: two real (short) linear jobs in two spawned processes
POOL = textwrap.dedent("""
    from tpjb.reference.units import RPM
    from tpjb.validation.studies.compressor.paper_compressor_runs import LinearJob, run_jobs
    jobs = [LinearJob("compressor_alternate", "impeller", (3000 * RPM, 3500 * RPM)),
            LinearJob("compressor_reduced", "impeller", (3000 * RPM,))]
    run_jobs(jobs, {folder!r}, n_jobs=2)
""")

DRIVER = textwrap.dedent("""
    import sys
    from tpjb.validation.cli import main
    for name, argv in {commands!r}:         # on a terminal the marker starts a fresh line
        print(("\\n" if sys.stderr.isatty() else "") + "@@ " + name, file=sys.stderr, flush=True)
        if name == "paper-compressor pool":
            exec(argv)
        else:
            code = main(argv)
            assert code == 0, (name, code)
""")


def _driver(tmp_path, space) -> str:
    commands = [(name, [a.format(tmp=tmp_path, space=space) for a in argv])
                for name, argv in COMMANDS.items()]
    commands.append(("paper-compressor pool", POOL.format(folder=str(tmp_path / "pc"))))
    return DRIVER.format(commands=commands)


def _env() -> dict:
    env = dict(os.environ)
    env.update(OPENBLAS_NUM_THREADS="1", NUMBA_NUM_THREADS="1", COLUMNS="120")
    return env


def _split(text: str) -> dict:
    """{command name: its stderr text} from the marker lines."""
    parts = re.split(r"^@@ (.+)$\n?", text, flags=re.M)
    return dict(zip(parts[1::2], parts[2::2]))


def run_logged(tmp_path, space) -> dict:
    """The commands with stderr redirected to a file."""
    err = tmp_path / "stderr.log"
    with open(err, "w") as fh, open(tmp_path / "stdout.log", "w") as out:
        proc = subprocess.run([sys.executable, "-c", _driver(tmp_path, space)], stderr=fh,
                              stdout=out, env=_env(), cwd=tmp_path, timeout=1200)
    text = err.read_text()
    assert proc.returncode == 0, text[-3000:]
    return _split(text)


def run_on_terminal(tmp_path, space) -> dict:
    """The commands with stderr on a pseudo-terminal (stdout to a file); what it received."""
    master, slave = pty.openpty()
    # a terminal of 24 x 120 characters (a new pty is 0 x 0, where tqdm draws nothing)
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
    with open(tmp_path / "stdout.tty.log", "w") as out:
        proc = subprocess.Popen([sys.executable, "-c", _driver(tmp_path, space)], stderr=slave,
                                stdout=out, stdin=subprocess.DEVNULL, env=_env(), cwd=tmp_path)
    os.close(slave)
    chunks = []
    while True:                  # read while it runs: a full terminal buffer would block it
        try:
            data = os.read(master, 65536)
        except OSError:          # EIO: every writer has closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    assert proc.wait(timeout=1200) == 0, b"".join(chunks)[-3000:]
    return _split(b"".join(chunks).decode(errors="replace").replace("\r\n", "\n"))


@pytest.fixture(scope="module")
def logged(tmp_path_factory, tiny_space_file):
    return run_logged(tmp_path_factory.mktemp("console_log"), tiny_space_file)


@pytest.fixture(scope="module")
def on_terminal(tmp_path_factory, tiny_space_file):
    return run_on_terminal(tmp_path_factory.mktemp("console_tty"), tiny_space_file)


def _plain(text: str) -> list[str]:
    """The lines of a log, checked plain and short, without the interim count lines a run slower
    than the display's interval (30 s) writes ("linear stage: 1/4 designs after 95 s": on a
    loaded machine any run can be that slow, so they are allowed, but only in that form)."""
    assert "\r" not in text, repr(text[:500])
    lines = text.splitlines()
    too_long = [ln for ln in lines if len(ln) > MAX_LINE]
    assert not too_long, too_long
    return [ln for ln in lines if not INTERIM.match(ln)]


def test_every_command_ran(logged):
    assert set(logged) == set(COMMANDS) | {"paper-compressor pool"}


def test_orbit_and_simulate_write_one_line_per_run_in_a_log(logged):
    (orbit,) = _plain(logged["orbit"])
    assert orbit.startswith("orbit ") and " 2/2 rev done in " in orbit and orbit.endswith("(finished)")
    (machine,) = _plain(logged["simulate"])
    assert machine.startswith("machine: ") and machine.endswith("(finished)")


def test_startup_writes_one_line_per_finished_level_in_a_log(logged):
    lines = _plain(logged["startup"])
    runs = sorted(ln.split(":")[0] for ln in lines if "6000 -> 6300 rpm done in " in ln)
    assert runs == ["startup 10 oz in", "startup 20 oz in"], lines   # one per finished level
    assert lines[-1].startswith("startup: 2/2 runs done in ") and lines[-1].endswith("(finished)")
    assert len(lines) == 3, lines


def test_sweep_writes_one_line_per_stage_in_a_log(logged):
    lines = _plain(logged["sweep"])
    assert len(lines) == 1 and lines[0].startswith("linear stage: ") and "designs done" in lines[0]


def test_validate_writes_one_line_per_study_in_a_log(logged):
    lines = _plain(logged["validate"])
    assert [ln.split(" (")[0] for ln in lines[:2]] == ["[1/2] PASS film-limits",
                                                        "[2/2] PASS rotor-jeffcott"]
    assert lines[2].startswith("validate: 2/2 studies done in ") and len(lines) == 3


def test_the_paper_compressor_pool_writes_one_line_per_finished_job_in_a_log(logged):
    text = logged["paper-compressor pool"]
    lines = _plain(text)
    assert lines == text.splitlines() and len(lines) == 2, text   # no closing, no interim lines
    assert sorted(ln.split(": ")[0].split("] ")[1] for ln in lines) == [
        "linear compressor_alternate (2 speeds)", "linear compressor_reduced (1 speeds)"]
    assert sorted(ln.split(" ")[1] for ln in lines) == ["[1/2]", "[2/2]"]


@pytest.mark.parametrize("name", [*COMMANDS, "paper-compressor pool"])
def test_on_a_terminal_a_bar_is_drawn(on_terminal, name):
    text = on_terminal[name]
    assert BAR.search(text), repr(text[:500])
