"""Helpers shared by test folders (the tests run with --import-mode=importlib, so test modules
cannot import each other: what two folders share is a fixture here).

    wall_budget(seconds, what)  context manager: TimeoutError in the main thread after `seconds`
                                of wall time (SIGALRM), so a hang fails the test instead of the run
    run_cli(argv, seconds)      -> CliOutcome: one in-process `tpjb` command under `wall_budget`,
                                stdout and stderr captured, argparse's SystemExit read as the code
    CliOutcome.check(allowed, prefix)   the command line's contract: the exit status is one of
                                `allowed`; status 2 (refused) prints exactly one stderr line that
                                starts with `prefix`; status 0 prints nothing on stderr
    reference_rhs(system, t, y) -> dy/dt of a bearing-only `BearingSystem` assembled with the
                                NumPy film oracle, pivot and pad references (static and rotating load)
    fixtures: `cli_outcome` (session) -> run_cli, `wall_budget_cm` (session) -> wall_budget,
              `reference_bearing_rhs` (session) -> reference_rhs,
              `hardening_duffing_branch` (session) -> (Duffing, Continuation): the Duffing
              reference x'' + 0.1 x' + x + 0.1 x^3 = 0.25 cos(w t) continued in w over 1.0-1.3
              (two folds, near 1.13 and 1.17), for tests that need a real folded branch
"""

from __future__ import annotations

import contextlib
import io
import math
import signal
import time
from dataclasses import dataclass

import numpy as np
import pytest


@contextlib.contextmanager
def wall_budget(seconds: float, what: str = "no answer"):
    """Raise TimeoutError(f"{what} within {seconds} s") in the main thread after `seconds`."""
    def _alarm(signum, frame):
        raise TimeoutError(f"{what} within {seconds:g} s")

    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


@dataclass(frozen=True)
class CliOutcome:
    """Exit status, captured stderr and stdout, and wall seconds of one `tpjb` command."""

    argv: tuple
    code: object
    stderr: str
    stdout: str
    seconds: float

    def check(self, allowed=(0, 2), prefix: str = "tpjb") -> None:
        """Assert the command-line contract (module docstring)."""
        lines = self.stderr.strip().splitlines()
        assert self.code in allowed, (self.argv, self.code, self.stderr)
        if self.code == 2:
            assert len(lines) == 1 and lines[0].startswith(prefix), (self.argv, self.stderr)
        elif self.code == 0:
            assert not lines, (self.argv, self.stderr)


def run_cli(argv, seconds: float, what: str = "not refused") -> CliOutcome:
    """Run `tpjb.validation.cli.main(argv)` in-process under `wall_budget(seconds, what)`."""
    from tpjb.validation.cli import main

    err, out = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with wall_budget(seconds, what), contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            code = main(list(argv))
        except SystemExit as exc:          # argparse's usage error
            code = exc.code
    return CliOutcome(tuple(argv), code, err.getvalue(), out.getvalue(), time.perf_counter() - t0)


@pytest.fixture(scope="session")
def cli_outcome():
    """`run_cli` (module docstring), for tests in any folder."""
    return run_cli


@pytest.fixture(scope="session")
def wall_budget_cm():
    """`wall_budget` (module docstring), for tests in any folder."""
    return wall_budget


def reference_rhs(system, t, y):
    """dy/dt of a bearing-only `BearingSystem` assembled with the NumPy film oracle, pivot and pad
    reference implementations: pad rows [x_dot, delta_dot, x_ddot, delta_ddot], journal rows
    [x_dot, y_dot, (F_film + W + F_u (cos psi, sin psi)) / m] with psi = rotation Omega t + psi_0."""
    from tpjb.nonlinear.film_numpy import pad_film_numpy
    from tpjb.nonlinear.pad import pad_accelerations_reference, pad_inertia
    from tpjb.nonlinear.pivot import pivot_parameters

    b = system.bearing
    n = b.n_pads
    pads = y[4:].reshape(n, 4)
    law, coeff = pivot_parameters(b.pivot)
    pad = pad_inertia(b)
    fx = fy = 0.0
    dy = np.zeros_like(y)
    for k in range(n):
        f = pad_film_numpy(b, k, system.block.cells, system.speed, y[:4], pads[k])
        fx += f["Fx"]
        fy += f["Fy"]
        phi = b.pivot_angles_rad[k]
        # pad weight: like an upward housing acceleration g_p (system docstring)
        xdd, ddd = pad_accelerations_reference(f["Fr"], f["M"], pads[k, 0],
                                               system.pad_gravity * math.sin(phi), pad.mass,
                                               pad.inertia_eff, law, coeff, 0)
        dy[4 + 4 * k: 8 + 4 * k] = [pads[k, 2], pads[k, 3], xdd, ddd]
    psi = b.rotation * system.speed * t + system.rotating_phase
    m = system.journal_mass
    dy[:4] = [y[2], y[3], (fx + system.static_load[0] + system.rotating_load * math.cos(psi)) / m,
              (fy + system.static_load[1] + system.rotating_load * math.sin(psi)) / m]
    return dy


@pytest.fixture(scope="session")
def reference_bearing_rhs():
    """`reference_rhs` (module docstring): the independent bearing-only assembly that
    tests/nonlinear/test_system.py and tests/linear/test_inlet_linear.py compare the rhs with."""
    return reference_rhs


@pytest.fixture(scope="session")
def hardening_duffing_branch():
    from tpjb.nonlinear.continuation import Settings, continue_branch
    from tpjb.reference.duffing import Duffing, DuffingFlow

    d = Duffing(0.05, 0.1, 0.25)
    c = continue_branch(DuffingFlow(d), d.linear_state(1.0), 1.0, 1.3,
                        Settings(ds=0.05, ds_max=0.3, max_points=300, parameter_scale=0.1))
    return d, c
