"""Branches of synchronous orbits of the cases: case -> system -> linear start -> continuation.

The first orbit of a branch is found by Newton from the linear steady synchronous state about the
static equilibrium at the low end of the range (`tpjb.linear.machine_statics.synchronous_state` for
a machine; the same construction on the bearing-only system): the exact small-amplitude limit of
the orbit, so that Newton starts inside its basin. The branch then follows the orbits by
pseudo-arclength continuation (`tpjb.nonlinear.continuation`) in the running speed at fixed
unbalance, or in the unbalance at a fixed speed, and writes itself to `checkpoint` after every
point (`tpjb.nonlinear.branch_results.BranchResult`: the file is both the result and the
checkpoint, resumed with `resume=True`; a finished file is returned as it is).

    machine_branch(case, unbalance, start, end, *, parameter="speed", speed=None, ...)
        -> BranchResult
    bearing_branch(case, amount, start, end, *, parameter="speed", speed=None, ...)
        -> BranchResult      (rotating load F_u = amount Omega^2: an unbalance-like load)
    speed_range(case) -> (lowest, highest) [rad/s]: the range a machine case allows

Speeds [rad/s], unbalances [kg m]. For parameter "speed" (start, end) is the speed range and
`unbalance` the fixed amount; for "unbalance" (start, end) is the range of amounts (start > 0:
the linear start needs a load to scale) and `speed` the fixed speed. Bad requests are
`InputError`s (a speed range outside the case's, an unbalance that is not > 0), a branch that
cannot start is a `SimulationError` (with its reason). `case` is a case name or path or a run
request (`request.RunRequest`, loaded once per branch); a request's own changes are part of the
branch's identity (`identity["changes"]`).
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.nonlinear.branch_results import BranchResult
from tpjb.nonlinear.continuation import Continuation, Settings, FINISHED
from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.nonlinear.integrate import Tolerance
from tpjb.validation.pipeline.machine_runs import (MACHINE_CUTOFF_FACTOR, MACHINE_TOLERANCE,
                                                   machine_case, machine_equilibrium)
from tpjb.validation.pipeline.request import as_request

# slack on the case's speed range (a speed given in rpm and converted back)
RANGE_SLACK = 1e-6


def speed_range(case) -> tuple[float, float]:
    """(lowest, highest) speed [rad/s] a branch of machine `case` may span: its startup range
    (`[operating] startup_start .. startup_end`), or (0, 1.1 x rated speed] when it has none."""
    op = machine_case(case).operating
    if op.startup is not None:
        return float(op.startup[0]), float(op.startup[1])
    return 0.0, 1.1 * float(op.rated_speed)


def check_range(flag: str, start: float, end: float, lo: float, hi: float, what: str) -> None:
    """InputError unless 0 < start < end lies within [lo, hi] (RANGE_SLACK)."""
    if not (math.isfinite(start) and math.isfinite(end) and start > 0 and end > start):
        raise InputError(flag, (start, end), f"a range of {what} with 0 < start < end")
    if start < lo * (1 - RANGE_SLACK) or end > hi * (1 + RANGE_SLACK):
        rpm = 30.0 / math.pi
        raise InputError(flag, f"{start * rpm:.0f}:{end * rpm:.0f} rpm",
                         f"a range within the case's {lo * rpm:.0f}:{hi * rpm:.0f} rpm")


# Newton's stopping step, relative to the integrator's rtol: the period map of an adaptive
# integrator is smooth only down to about rtol / 10 of the state scale (a changed step sequence
# moves x(T) by the local error), so Newton steps stall there; rtol / 3 is well above that floor
# and an orbit error of a third of what the integrator itself allows.
NEWTON_TOL_PER_RTOL = 1.0 / 3.0
# largest arclength step: a machine's state has tens of components that move with the orbit, so
# the state part of the arclength is several units across a resonance; a step of 1 then takes
# a few per cent of the range where the orbit changes slowly (the angle control and the corrector
# failures shorten it where it does not)
DS_MAX = 1.0
# Newton iterations the step adaptation aims at: the monodromy's few-per-cent error makes Newton
# converge linearly, and the noise floor sits near tol, so even a tiny step takes 2-3 iterations;
# aiming at 3 would never let the step grow (measured on the alternate compressor at 60 oz in:
# steps of 0.03 to 1.0 all converge in 2-4 iterations, the tangent turning by 1-22 deg)
TARGET_NEWTON = 5
# largest angle between consecutive tangents: on the steep flank of a large-unbalance resonance
# the orbit changes with almost no change of speed and the tangent turns 20-50 deg per 0.5 of
# arclength (measured on the alternate compressor at 60 oz in, 2359 rpm); at the generic 30 deg
# the step fell to 0.005 and the branch crawled (0.002 rpm per point over 40 points). The
# corrector stays on the plane normal to the last tangent and folds are found by the sign of the
# tangent's speed component, so neither depends on this limit.
MAX_TURN_DEG = 60.0


def default_settings(start: float, end: float, tolerance: Tolerance, **changes) -> Settings:
    """Continuation settings for a branch over [start, end]: the parameter scaled by a quarter of
    the range (crossing it is an arclength of about 4 in the parameter alone) and Newton's tol
    NEWTON_TOL_PER_RTOL x rtol, steps up to DS_MAX, TARGET_NEWTON iterations aimed at, tangents
    turning by up to MAX_TURN_DEG;
    `changes` override fields (max_points, segments, ...)."""
    base = {"parameter_scale": abs(end - start) / 4.0,
            "tol": NEWTON_TOL_PER_RTOL * tolerance.rtol, "ds": 0.1, "ds_max": DS_MAX,
            "target_newton": TARGET_NEWTON, "max_turn_deg": MAX_TURN_DEG}
    base.update(changes)
    return Settings(**base)


def _settings(settings: Settings | None, start: float, end: float, tolerance) -> Settings:
    return default_settings(start, end, tolerance) if settings is None else settings


def _run(problem, y_start, start: float, end: float, settings: Settings, meta: dict,
         checkpoint, resume: bool, progress) -> BranchResult:
    """Start (or resume) the continuation, checkpoint every point, return the branch."""
    import os

    cont = None
    if resume and checkpoint and os.path.isfile(checkpoint):
        old = BranchResult.load(checkpoint)
        if old.metadata.get("identity") != meta["identity"]:
            raise InputError("checkpoint", checkpoint, "a branch file of the same case, "
                             "unbalance, range, parameter and model (its identity differs)")
        if old.metadata["resume"]["status"] == FINISHED:
            return old
        cont = Continuation.restore(problem, old.continuation_state(), settings)

    def write(c):
        if checkpoint:
            BranchResult.from_continuation(c, meta).save(checkpoint)

    bar = progress(total=settings.max_points, unit="pt", desc="branch") if progress else None
    rpm = 30.0 / math.pi

    def on_point(c):
        write(c)
        if bar is not None:
            pt = c.points[-1]
            folds = sum(q.kind == "fold" for q in c.points)
            shown = f"{pt.p * rpm:.0f} rpm" if problem.parameter == "speed" else f"{pt.p:.3g} kg m"
            bar.set_postfix_str(f"{shown}, {'stable' if pt.stable else pt.loss}, {folds} folds")
            bar.update(1)

    try:
        if cont is None:
            cont = Continuation(problem, start, end, settings)
            cont.start(problem.reduce(y_start))
            on_point(cont)
        elif bar is not None:
            bar.update(len(cont.points))
        cont.run(on_point)
    finally:
        if bar is not None:
            bar.close()
    result = BranchResult.from_continuation(cont, meta)
    if checkpoint:
        result.save(checkpoint)
    return result


def machine_branch(case, unbalance: float, start: float, end: float, *,
                   parameter: str = "speed", speed: float | None = None,
                   station="impeller", phase: float = 0.0, cells: int | None = None,
                   cutoff_factor: float = MACHINE_CUTOFF_FACTOR,
                   tolerance: Tolerance = MACHINE_TOLERANCE, settings: Settings | None = None,
                   checkpoint: str | None = None, resume: bool = False, progress=None,
                   cavitation_pressure: float | None = None) -> BranchResult:
    """The branch of synchronous orbits of machine `case` (module docstring)."""
    from tpjb.linear.machine_statics import synchronous_state
    from tpjb.linear.statespace import unbalance_at
    from tpjb.nonlinear.machine_system import MP_OMEGA0, MP_OMEGA1, MachineSystem
    from tpjb.nonlinear.orbit_problems import MachineOrbits

    if parameter not in ("speed", "unbalance"):
        raise InputError("parameter", parameter, "'speed' or 'unbalance'")
    given = as_request(case)
    req = as_request(given, cavitation_pressure)
    lo, hi = speed_range(req)
    if parameter == "speed":
        if not (math.isfinite(unbalance) and unbalance > 0):
            raise InputError("--unbalance", unbalance, "an amount > 0 (a branch in speed at "
                             "zero unbalance is the static equilibrium)")
        check_range("--speed", start, end, lo, hi, "speeds")
        w_top, w_start, amount = end, start, unbalance
    else:
        if not (speed is not None and math.isfinite(speed) and speed > 0):
            raise InputError("--speed", speed, "one speed > 0 for a branch in the unbalance")
        check_range("--speed", speed, speed * (1 + 1e-12), lo, hi, "speeds")
        if not (math.isfinite(start) and math.isfinite(end) and 0 < start < end):
            raise InputError("--unbalance", (start, end), "a range of amounts 0 < start < end")
        w_top, w_start, amount = speed, speed, end
    c = machine_case(req)
    mach = c.machine
    unb = unbalance_at(mach, station, amount, phase)
    cutoff = cutoff_factor * w_top
    ms = MachineSystem(mach, w_top, (unb,), cells=cells, cutoff=cutoff)
    balanced = MachineSystem(mach, w_top, (), cells=cells, cutoff=cutoff)
    y_eq, info = machine_equilibrium(req, w_start, cells, top_speed=w_top,
                                     cutoff_factor=cutoff_factor)
    if not info.get("converged"):
        raise SimulationError(f"the branch cannot start: no static equilibrium of {req.name!r} at "
                              f"{w_start * 30 / math.pi:.0f} rpm ({info.get('method')})")
    problem = MachineOrbits(ms, parameter, tolerance)
    for s in (ms, balanced):
        s.mp[MP_OMEGA0] = s.mp[MP_OMEGA1] = w_start
    if parameter == "unbalance":
        problem._set(start)
    y_start = synchronous_state(ms, balanced, y_eq)
    problem.set_template(y_start)
    settings = _settings(settings, start, end, tolerance)
    identity = {"case": req.name, "parameter": parameter, "start": start, "end": end,
                "unbalance_kg_m": unbalance if parameter == "speed" else None,
                "speed_rad_s": speed if parameter == "unbalance" else None,
                "station": unb.station, "phase_rad": phase, "cells": cells,
                "cutoff_factor": cutoff_factor, "tolerance": tolerance.to_dict(),
                "cavitation_pressure_pa": cavitation_pressure,
                "parameter_scale": settings.parameter_scale}
    if given.changes:
        identity["changes"] = given.to_dict()["changes"]
    meta = {"case": req.name, "parameter": parameter, "problem": "machine", "identity": identity,
            "input": ms.to_dict(), "settings": settings.to_dict(),
            "tolerance": tolerance.to_dict(), "bearings": [b.bearing.name for b in ms.blocks],
            "clearances_m": [b.clearance for b in ms.blocks],
            "initial_state": {"equilibrium": info, "start": "linear steady synchronous state "
                              "about the static equilibrium"}}
    return _run(problem, y_start, start, end, settings, meta, checkpoint, resume, progress)


def linear_synchronous_start(system, y_eq: np.ndarray) -> np.ndarray:
    """Bearing-only system: y_eq + Re(Y), (i Omega I - J) Y = F, J the Jacobian at the static
    point (central differences), F the complex amplitude of the rotating load's term of the
    right-hand side (f(0) - i f(T/4), as `machine_statics.synchronous_state`)."""
    w = system.speed
    quiet = system.with_loads(rotating_load=0.0)

    def term(t):
        return system.rhs(t, y_eq) - quiet.rhs(t, y_eq)

    F = term(0.0) - 1j * term(0.5 * math.pi / w)
    J = quiet.jacobian(0.0, y_eq)
    Y = np.linalg.solve(1j * w * np.eye(y_eq.size) - J, F)
    return y_eq + np.real(Y)


def bearing_branch(case: str, amount: float, start: float, end: float, *,
                   parameter: str = "speed", speed: float | None = None, exponent: float = 2.0,
                   cells: int | None = None, tolerance: Tolerance = Tolerance(rtol=1e-5),
                   settings: Settings | None = None, checkpoint: str | None = None,
                   resume: bool = False, progress=None) -> BranchResult:
    """The branch of a bearing-only case under the rotating load F_u = amount Omega^exponent
    (module docstring; exponent 2: an unbalance of `amount` kg m at the journal)."""
    from tpjb.nonlinear.orbit_problems import BearingOrbits
    from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system

    if parameter not in ("speed", "unbalance"):
        raise InputError("parameter", parameter, "'speed' or 'unbalance'")
    if parameter == "speed":
        if not (math.isfinite(amount) and amount > 0):
            raise InputError("amount", amount, "a load amount > 0")
        if not (math.isfinite(start) and math.isfinite(end) and 0 < start < end):
            raise InputError("speeds", (start, end), "a range of speeds 0 < start < end")
        w_top, w_start, a_start = end, start, amount
    else:
        if not (speed is not None and speed > 0 and math.isfinite(start) and 0 < start < end):
            raise InputError("amount", (start, end), "a range 0 < start < end at one speed > 0")
        w_top, w_start, a_start = speed, speed, start
    system = table1_system(a_start * w_top**exponent, speed=w_top, cells=cells, case=case)
    problem = BearingOrbits(system, parameter, exponent, tolerance)
    problem._set(start)
    y_eq, info = static_equilibrium(system.with_loads(speed=w_start, rotating_load=0.0))
    y_start = linear_synchronous_start(system, y_eq)
    problem.set_template(y_start)
    settings = _settings(settings, start, end, tolerance)
    identity = {"case": case, "parameter": parameter, "start": start, "end": end,
                "amount": amount if parameter == "speed" else None,
                "speed_rad_s": speed if parameter == "unbalance" else None,
                "exponent": exponent, "cells": cells, "tolerance": tolerance.to_dict(),
                "parameter_scale": settings.parameter_scale}
    meta = {"case": case, "parameter": parameter, "problem": "bearing", "identity": identity,
            "input": system.to_dict(), "settings": settings.to_dict(),
            "tolerance": tolerance.to_dict(), "bearings": [system.bearing.name],
            "clearances_m": [system.block.clearance],
            "initial_state": {"equilibrium": {k: v for k, v in info.items()
                                              if isinstance(v, (int, float, str, bool))},
                              "start": "linear steady synchronous state about the static "
                                       "equilibrium"}}
    return _run(problem, y_start, start, end, settings, meta, checkpoint, resume, progress)


def machine_linear_response(case, unbalance: float, speeds, station="impeller",
                            phase: float = 0.0, cavitation_pressure: float | None = None,
                            inlet=None):
    """The linear synchronous unbalance response of machine `case` (pad-DOF model,
    `tpjb.linear.padded_system.unbalance_response_pad_dofs`, full FE rotor, with the pads' own
    weight in the bearing statics as the transient has it): an `UnbalanceResponse` at `speeds`
    [rad/s]; its journal phasors relative to the housing are the small-amplitude limit the branch
    is compared with. `case`: a case or a run request; cavitation_pressure, inlet: the what-ifs of
    `machine_runs.machine_case`."""
    from tpjb.linear.machine_statics import GRAVITY
    from tpjb.linear.padded_system import BearingModels, unbalance_response_pad_dofs
    from tpjb.linear.statespace import unbalance_at

    mach = machine_case(case, cavitation_pressure, inlet).machine
    unb = unbalance_at(mach, station, unbalance, phase)
    # the pads' weight at the transient's own gravity (MachineSystem's pad_gravity default)
    return unbalance_response_pad_dofs(mach, [unb], np.asarray(speeds, dtype=float),
                                       BearingModels(mach, pad_gravity=GRAVITY))
