"""Progress of long runs: a bar on a terminal, plain lines in a log.

    bar(total, desc="", unit="it", stream=None, min_interval=30.0, closing_line=True) -> Progress
    factory(stream=None, min_interval=30.0) -> callable(total=, unit=, desc=) -> Progress
    is_terminal(stream=None) -> bool

A `Progress` has the part of tqdm's interface the runs use -- ``update(n=1)``,
``set_postfix_str(text)``, ``write(line)``, ``close()`` -- and is a context manager. When the
stream (default ``sys.stderr``) is a terminal (``on_terminal``) it draws a tqdm bar that is
removed when it closes; otherwise nothing is redrawn and no carriage return is written: one plain
line when the run ends, e.g. ``machine: 40/40 chunk done in 57 s, 6300 rpm, t = 0.3810 s
(finished)`` or ``... 12/40 chunk ... (stopped)``, and, for a long run, a line of the count so
far at most every `min_interval` seconds. ``write`` prints a line above the bar (terminal) or as
it is (log). ``add(n=1)`` raises the total by n, for a display over work that is handed out
while it runs (a pool of jobs submitted one after another). With ``closing_line=False`` the
closing line is left out of a log, for a caller that writes its own line per finished step.

`factory()` is what `tpjb.nonlinear.runs` takes as its `progress` argument (any callable
``progress(total=, unit=, desc=)`` returning such an object); everything in tpjb that shows
progress goes through this module.
"""

from __future__ import annotations

import sys
import time


def is_terminal(stream=None) -> bool:
    """True when `stream` (default sys.stderr) is an interactive terminal."""
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):        # no isatty, or a closed stream
        return False


class Progress:
    """Progress of one run of `total` steps (module docstring)."""

    def __init__(self, total: int, desc: str = "", unit: str = "it", stream=None,
                 min_interval: float = 30.0, closing_line: bool = True):
        self.total = int(total)
        self.closing_line = bool(closing_line)
        self.desc = desc
        self.unit = unit
        self.stream = sys.stderr if stream is None else stream
        self.min_interval = float(min_interval)
        self.n = 0
        self.postfix = ""
        self.closed = False
        self._t0 = time.perf_counter()
        self._last_line = self._t0
        self._bar = None
        self.on_terminal = is_terminal(self.stream)
        if self.on_terminal:
            from tqdm import tqdm

            self._bar = tqdm(total=self.total, desc=desc, unit=unit, leave=False,
                             file=self.stream)

    # -- the tqdm-like interface ------------------------------------------------------------
    def update(self, n: int = 1) -> None:
        self.n += n
        if self._bar is not None:
            self._bar.update(n)
            return
        now = time.perf_counter()
        if now - self._last_line >= self.min_interval and self.n < self.total:
            self._line(f"{self._count()} after {now - self._t0:.0f} s{self._tail()}")

    def add(self, n: int = 1) -> None:
        """Raise the total by `n` steps (work handed out after the display started)."""
        self.total += n
        if self._bar is not None:
            self._bar.total = self.total
            self._bar.refresh()

    def set_postfix_str(self, text: str) -> None:
        self.postfix = text
        if self._bar is not None:
            self._bar.set_postfix_str(text)

    def write(self, line: str) -> None:
        """One line of text: above the bar on a terminal, as it is in a log."""
        if self._bar is not None:
            self._bar.write(line, file=self.stream)
        else:
            self._line(line, prefix=False)

    def close(self) -> None:
        """End the run: remove the bar (terminal) or write its one closing line (log)."""
        if self.closed:
            return
        self.closed = True
        if self._bar is not None:
            self._bar.close()
            return
        if not self.closing_line:
            return
        outcome = "finished" if self.n >= self.total else "stopped"
        self._line(f"{self._count()} done in {time.perf_counter() - self._t0:.0f} s"
                   f"{self._tail()} ({outcome})")

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- plain lines --------------------------------------------------------------------------
    def _count(self) -> str:
        return f"{self.n}/{self.total} {self.unit}"

    def _tail(self) -> str:
        return f", {self.postfix}" if self.postfix else ""

    def _line(self, text: str, prefix: bool = True) -> None:
        self._last_line = time.perf_counter()
        head = f"{self.desc}: " if (prefix and self.desc) else ""
        print(f"{head}{text}", file=self.stream, flush=True)


def bar(total: int, desc: str = "", unit: str = "it", stream=None,
        min_interval: float = 30.0, closing_line: bool = True) -> Progress:
    """A `Progress` of `total` steps (module docstring)."""
    return Progress(total, desc, unit, stream, min_interval, closing_line)


def factory(stream=None, min_interval: float = 30.0):
    """``progress(total=, unit=, desc=) -> Progress`` for the `progress` argument of
    `tpjb.nonlinear.runs.run_orbit` / `run_machine` (and of the pipeline runs that pass it on)."""

    def make(total: int, unit: str = "it", desc: str = "") -> Progress:
        return Progress(total, desc, unit, stream, min_interval)

    return make
