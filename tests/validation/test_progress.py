"""Progress display (`tpjb.validation.progress`): a redrawn bar only on a terminal; in a log, plain
lines with no carriage return -- one when a run ends, at most one per `min_interval` before."""

import io

import pytest

from tpjb.validation import progress


class Terminal(io.StringIO):
    """A text stream that says it is a terminal."""

    def isatty(self):
        return True


def test_a_log_gets_one_plain_line_per_finished_run():
    log = io.StringIO()
    with progress.bar(40, desc="machine", unit="chunk", stream=log) as bar:
        assert not bar.on_terminal
        for i in range(40):
            bar.set_postfix_str(f"{6300} rpm, t = {i * 0.01:.4f} s")
            bar.update(1)
    text = log.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("machine: 40/40 chunk done in ")
    assert lines[0].endswith(", 6300 rpm, t = 0.3900 s (finished)")


def test_a_run_closed_early_says_it_stopped():
    log = io.StringIO()
    with pytest.raises(RuntimeError):
        with progress.bar(10, desc="startup", unit="chunk", stream=log) as bar:
            bar.update(3)
            raise RuntimeError("film contact")
    assert log.getvalue().splitlines() == [log.getvalue().strip()]
    assert "3/10 chunk" in log.getvalue() and log.getvalue().rstrip().endswith("(stopped)")


def test_a_long_run_writes_interim_lines_no_more_often_than_asked():
    log = io.StringIO()
    bar = progress.bar(5, desc="d", stream=log, min_interval=0.0)     # every update may write
    for _ in range(5):
        bar.update(1)
    bar.write("a line of the caller")
    bar.close()
    bar.close()                                                         # closing twice is harmless
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue()
    assert [ln.split(" after ")[0] for ln in lines[:4]] == [f"d: {k}/5 it" for k in range(1, 5)]
    assert lines[4] == "a line of the caller" and lines[5].endswith("(finished)")
    assert len(lines) == 6
    quiet = io.StringIO()
    bar = progress.bar(5, desc="d", stream=quiet, min_interval=3600.0)
    for _ in range(5):
        bar.update(1)
    bar.close()
    assert len(quiet.getvalue().splitlines()) == 1


def test_a_terminal_gets_a_bar_that_is_redrawn_in_place():
    tty = Terminal()
    with progress.bar(4, desc="machine", unit="chunk", stream=tty) as bar:
        assert bar.on_terminal
        for _ in range(4):
            bar.update(1)
    assert "\r" in tty.getvalue() and "machine" in tty.getvalue()


def test_the_runs_take_the_display_and_write_no_bar_into_a_log(capsys):
    """A transient run with the display of this module writes one closing line into a log, and
    the models' own default (progress=True) draws nothing when stderr is not a terminal."""
    from tpjb.nonlinear.runs import run_orbit
    from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system

    system = table1_system(4000.0, cells=8)
    y0, _ = static_equilibrium(system)
    log = io.StringIO()
    run_orbit(system, y0, revolutions=2, min_revolutions=2, samples_per_rev=16,
              progress=progress.factory(stream=log))
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and len(lines) == 1
    assert lines[0].startswith("orbit example: 2/2 rev done in ") and "(finished)" in lines[0]
    capsys.readouterr()
    run_orbit(system, y0, revolutions=2, min_revolutions=2, samples_per_rev=16, progress=True)
    assert capsys.readouterr().err == ""                    # tqdm disabled off a terminal


def test_is_terminal_is_false_for_streams_without_a_terminal():
    assert not progress.is_terminal(io.StringIO())
    assert progress.is_terminal(Terminal())
    closed = io.StringIO()
    closed.close()
    assert not progress.is_terminal(closed)
    assert not progress.is_terminal(object())


def test_a_display_over_work_handed_out_while_it_runs():
    """`add` raises the total as work is handed out; with closing_line=False a log holds only the
    caller's lines: a line written just before an update leaves no interim line (the interval
    counts from the last line written)."""
    log = io.StringIO()
    bar = progress.bar(0, desc="pool", unit="jobs", stream=log, closing_line=False)
    bar.add(2)
    for name in ("a", "b"):
        bar.write(f"job {name} done")
        bar.update(1)
    bar.add(1)
    bar.write("job c done")
    bar.update(1)
    bar.close()
    assert (bar.n, bar.total) == (3, 3)
    assert log.getvalue().splitlines() == ["job a done", "job b done", "job c done"]
    tty = Terminal()
    with progress.bar(0, desc="pool", unit="jobs", stream=tty) as bar:
        bar.add(2)
        bar.update(1)
    assert "0/2 [" in tty.getvalue() and "\r" in tty.getvalue()      # the raised total redrawn


class _Job:
    """A job of the paper-compressor pool's interface: label() and execute(folder)."""

    def __init__(self, name):
        self.name = name

    def label(self):
        return self.name

    def execute(self, folder):
        return f"{self.name} in {folder}"


def test_the_paper_compressor_pool_draws_through_this_module():
    from tpjb.validation.studies.compressor.paper_compressor_runs import run_jobs

    log = io.StringIO()
    assert run_jobs([_Job("first"), _Job("second")], "F", n_jobs=1, log=log) == [
        "first in F", "second in F"]
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and len(lines) == 2
    assert lines[0].startswith("paper-compressor [1/1] first: done in ")
    assert lines[1].startswith("paper-compressor [2/2] second: done in ")   # in-process: one at a time
    tty = Terminal()
    run_jobs([_Job("first"), _Job("second")], "F", n_jobs=1, log=tty)
    text = tty.getvalue()
    assert "paper-compressor [2/2] second: done in " in text and "\r" in text
    assert "/2 [" in text                                        # the bar over the jobs
