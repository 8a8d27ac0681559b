"""Typed results of study `paper-compressor`, read from its run files: per startup the response of
every bearing against speed, per steady run the orbit and pivot loads of its last revolutions, and
the study's whole result (`PaperCompressorResult`, what the figures are drawn from). SI throughout.

    startup_curves(outcome, window, skip_time) -> StartupCurves
    steady_orbit(outcome, machine, window_revolutions) -> SteadyOrbit

Startup post-processing is `tpjb.nonlinear.results.speed_response` (per revolution: half the
peak-to-peak journal motion, the larger of x and y; half the peak-to-peak film force; each pad's
largest and smallest pivot load; the unloaded time; jumps: a drop of half_pp by more than 30 % from
one revolution to the next that lasts 3 revolutions) on the revolutions from `skip_time` after the
start of the ramp on: the unbalance is applied as a step at the start speed, and its free
transient is left out (study `startup-vs-linear`: 0.7 s leaves e^-4.8 of it with the least-damped
mode of the alternate machine). A run that stopped is read up to its stop, from the start of the
ramp if it stopped within the skipped time.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from tpjb.nonlinear.results import MachineResult, speed_response


@dataclass(frozen=True)
class BearingCurve:
    """Per-revolution response of one bearing in one startup (arrays (n,)): speed [rad/s],
    half_pp [m], dynamic_load [N], pivot_max / pivot_min [N] (largest / smallest over the bearing's
    pads), any_unloaded (some pivot unloaded during the revolution); summary: peak_speed [rad/s]
    (of the largest half_pp: the critical speed), peak_half_pp [m], peak_dynamic_load [N],
    peak_pivot_load / min_pivot_load [N] (over the run), unloaded_speed_fraction (of the swept
    speed range with some pivot unloaded), jumps ((speed [rad/s], half_pp before, after [m]), ...);
    clearance C_b [m]."""

    name: str
    clearance: float
    speed: np.ndarray
    half_pp: np.ndarray
    dynamic_load: np.ndarray
    pivot_max: np.ndarray
    pivot_min: np.ndarray
    any_unloaded: np.ndarray
    peak_speed: float
    peak_half_pp: float
    peak_dynamic_load: float
    peak_pivot_load: float
    min_pivot_load: float
    unloaded_speed_fraction: float
    jumps: tuple = ()


class _RunOutcome:
    """What a startup and a steady run share: `status` ("completed" or why it stopped) and
    `bearings` (per-bearing results with a `name`)."""

    @property
    def completed(self) -> bool:
        return self.status == "completed"

    def bearing(self, name: str):
        """The bearing's result by name, None when the run has none (no file)."""
        return next((b for b in self.bearings if b.name == name), None)


@dataclass(frozen=True)
class StartupCurves(_RunOutcome):
    """One startup of the study: config (case), amount [kg m], window (start, end) [rad/s] of the
    ramp, analysed_from [rad/s] (start + skip), status ("completed" | "stopped" | "error"),
    reason, reached [rad/s] (speed of the last record; nan without a file), path, reused,
    wall_s, bearings (BearingCurve per bearing; empty without a file)."""

    config: str
    amount: float
    window: tuple
    analysed_from: float
    status: str
    reason: str
    reached: float
    path: str = ""
    reused: bool = False
    wall_s: float = math.nan
    bearings: tuple = ()


@dataclass(frozen=True)
class SteadyBearing:
    """One bearing of a steady run over its last revolutions: t (n,) [s] from the window's start,
    x, y (n,) journal centre relative to the housing [m], pivot_load (n, n_pads) [N]; pivot_angles
    (n_pads,) [rad] and pad_edges (n_pads, 2) [rad] of the bearing (for the drawing); per revolution
    of the window: half_pp [m] (largest), per pad: unloaded_fraction (of the window's time),
    peak_pivot_load, min_pivot_load [N]; clearance C_b [m]."""

    name: str
    clearance: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    pivot_load: np.ndarray
    pivot_angles: np.ndarray
    pad_edges: np.ndarray
    half_pp: float
    unloaded_fraction: np.ndarray
    peak_pivot_load: np.ndarray
    min_pivot_load: np.ndarray


@dataclass(frozen=True)
class SteadyOrbit(_RunOutcome):
    """The constant-speed run of a configuration: speed [rad/s], amount [kg m], revolutions
    planned and revolutions_done (complete ones), window_revolutions (the last ones analysed),
    status, reason, path, reused, wall_s, bearings (SteadyBearing each; empty without a file)."""

    config: str
    amount: float
    speed: float
    revolutions: int
    revolutions_done: int
    window_revolutions: int
    status: str
    reason: str
    path: str = ""
    reused: bool = False
    wall_s: float = math.nan
    bearings: tuple = ()


@dataclass(frozen=True)
class PaperCompressorResult:
    """The study's result, what its figures are drawn from: roles {"original" | "reduced" |
    "alternate": case}; levels {case: the case's startup unbalances [kg m], ascending}; ranges
    {case: the case's startup range (start, end) [rad/s]};
    startups (StartupCurves, by case then amount), steady (SteadyOrbit per case), linear
    (runs.LinearResponse per case: the straight line), linear_1987 {"speed_rpm": (n,),
    "<shaft>_<bearing>_lbf": (n,)}, checks (the blind checks, registry.PaperCheck), judged (the bearing the
    checks judge), quick, drops (what the quick version leaves out, '' when full), folder (run
    files)."""

    roles: dict
    levels: dict
    ranges: dict
    startups: tuple
    steady: tuple
    linear: dict
    linear_1987: dict
    checks: list = field(default_factory=list)
    judged: str = "impeller_end"
    quick: bool = False
    drops: str = ""
    folder: str = ""
    branches: dict = field(default_factory=dict)

    def startup(self, case: str, amount: float) -> StartupCurves | None:
        return next((s for s in self.startups if s.config == case and
                     math.isclose(s.amount, amount, rel_tol=1e-9)), None)

    def branch(self, case: str, amount: float):
        """The branch found for the startup (case, amount), or None."""
        return next((b for (c, a), b in self.branches.items()
                     if c == case and math.isclose(a, amount, rel_tol=1e-9)), None)

    def steady_run(self, case: str) -> SteadyOrbit | None:
        return next((s for s in self.steady if s.config == case), None)


# ---- from run files -----------------------------------------------------------------------------
def _from_revolution(result: MachineResult, first: int) -> MachineResult:
    """The result with its per-revolution statistics from revolution `first` on (records kept)."""
    return dataclasses.replace(result, rev_time=result.rev_time[first:],
                               rev_speed=result.rev_speed[first:],
                               rev_journal=result.rev_journal[first:],
                               rev_pads=result.rev_pads[:, first:])


def _bearing_curve(result: MachineResult, b: int) -> BearingCurve:
    s = speed_response(result, b)
    any_unl = np.any(s["unloaded"] > 0, axis=1)
    pmax = s["pivot_max"].max(axis=1) if s["pivot_max"].size else np.zeros(0)
    pmin = s["pivot_min"].min(axis=1) if s["pivot_min"].size else np.zeros(0)
    return BearingCurve(
        name=result.bearings[b], clearance=float(result.metadata["clearances_m"][b]),
        speed=s["speed"], half_pp=s["half_pp"], dynamic_load=s["dynamic_load"], pivot_max=pmax,
        pivot_min=pmin, any_unloaded=any_unl, peak_speed=s["peak_speed"],
        peak_half_pp=s["peak_half_pp"], peak_dynamic_load=s["peak_dynamic_load"],
        peak_pivot_load=float(pmax.max()) if pmax.size else math.nan,
        min_pivot_load=float(pmin.min()) if pmin.size else math.nan,
        unloaded_speed_fraction=s["unloaded_speed_fraction"], jumps=tuple(s["jumps"]))


def startup_curves(outcome, window: tuple, skip_time: float) -> StartupCurves:
    """StartupCurves of a startup's RunOutcome; revolutions before `skip_time` [s] left out."""
    spec = outcome.spec
    start = window[0]
    base = dict(config=spec.config, amount=spec.amount, window=tuple(window),
                analysed_from=start + skip_time * spec.rate, status=outcome.status,
                reason=outcome.reason, path=outcome.path, reused=outcome.reused,
                wall_s=outcome.wall_s)
    if not outcome.path:
        return StartupCurves(reached=math.nan, **base)
    r = MachineResult.load(outcome.path)
    first = int(np.searchsorted(r.rev_time, skip_time))
    if r.rev_time.shape[0] - first < 2 and outcome.status != "completed":
        first = 0             # stopped within the start transient: shown from the start
        base["analysed_from"] = start
    trimmed = _from_revolution(r, first)
    curves = tuple(_bearing_curve(trimmed, b) for b in range(len(r.bearings))) \
        if trimmed.rev_time.shape[0] >= 2 else ()
    return StartupCurves(reached=float(r.speed[-1]), bearings=curves, **base)


def steady_orbit(outcome, machine, window_revolutions: int) -> SteadyOrbit:
    """SteadyOrbit of a steady RunOutcome over its last `window_revolutions` (fewer if it stopped
    earlier); `machine` gives the bearings' pivot angles and pad edges for the drawing."""
    spec = outcome.spec
    base = dict(config=spec.config, amount=spec.amount, speed=spec.speed,
                revolutions=spec.revolutions, window_revolutions=window_revolutions,
                status=outcome.status, reason=outcome.reason, path=outcome.path,
                reused=outcome.reused, wall_s=outcome.wall_s)
    if not outcome.path:
        return SteadyOrbit(revolutions_done=0, **base)
    r = MachineResult.load(outcome.path)
    T = 2 * math.pi / spec.speed
    mask = r.t >= r.t[-1] - window_revolutions * T * (1 + 1e-9)
    sups = {s.name: s.bearing for s in machine.bearings}
    out, done = [], 0
    for b, name in enumerate(r.bearings):
        s = speed_response(r, b)
        done = int(s["half_pp"].size)
        w = slice(max(0, done - window_revolutions), done)
        sl = r.pad_slice(b)
        brg = sups[name]
        n = brg.n_pads
        out.append(SteadyBearing(
            name=name, clearance=float(r.metadata["clearances_m"][b]),
            t=r.t[mask] - r.t[mask][0], x=r.journal[mask, 2 * b], y=r.journal[mask, 2 * b + 1],
            pivot_load=r.pivot_load[mask][:, sl],
            pivot_angles=np.asarray(brg.pivot_angles_rad),
            pad_edges=np.array([brg.pad_edges(k) for k in range(n)]),
            half_pp=float(s["half_pp"][w].max()) if done else math.nan,
            unloaded_fraction=s["unloaded"][w].mean(axis=0) if done else np.full(n, math.nan),
            peak_pivot_load=s["pivot_max"][w].max(axis=0) if done else np.full(n, math.nan),
            min_pivot_load=s["pivot_min"][w].min(axis=0) if done else np.full(n, math.nan)))
    return SteadyOrbit(revolutions_done=done, bearings=tuple(out), **base)


__all__ = ["BearingCurve", "StartupCurves", "SteadyBearing", "SteadyOrbit",
           "PaperCompressorResult", "startup_curves", "steady_orbit"]
