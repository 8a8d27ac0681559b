"""`tpjb branch`: a branch of synchronous periodic orbits, its stability and its folds (thin:
parse, call `tpjb.validation.pipeline.branch_runs`, print, write files).

    tpjb branch CASE --unbalance "20 oz*in @ impeller" --speed 500:6930 [--out DIR]
                [--json FILE] [--plot] [--ramps FILE,...] [--points N] [--segments N]
                [--cells N] [--rtol R] [--resume] [--no-progress] [--cavitation-pressure P]
        machine case, continuation in the running speed at fixed unbalance (speeds in rpm unless
        a unit follows);
    tpjb branch CASE --param unbalance --unbalance "1:20 oz*in @ impeller" --speed 4000rpm ...
        continuation in the unbalance at one speed ("B oz*in" alone: from B / 20 to B);
    tpjb branch BEARING_CASE --rotating-load 2000lbf --speed 1800:5400 ...
        bearing-only case: the journal under a rotating load F_u = a Omega^2 that grows with the
        speed like an unbalance, F_u = the given load at the case's speed (--param unbalance:
        "--rotating-load 500:4000lbf", loads at the case's speed, at one --speed).

The branch starts on the linear steady synchronous orbit at the low end (the exact small-amplitude
limit), follows the orbits through folds and writes DIR/branch_<case>_<amount>ozin.npz (or
..._<speed>rpm.npz for a branch in the unbalance; for a bearing case ..._<load>lbf.npz): speed,
orbit measures per bearing (half peak-to-peak, largest radius, dynamic load, pivot load max/min,
least film), Floquet multipliers, stability, folds. The file is written after every point and is
the checkpoint: `--resume` continues it (the same bytes as an uninterrupted run); a finished file
is reported as it is. A continuation that loses convergence stops with its last good point kept
(exit status 1; resumable, e.g. with more --segments). `--plot` draws DIR/branch_<...>.png
(amplitude against speed, stable solid, unstable dashed, folds marked, the linear pad-DOF
response dotted, and the ramps of `--ramps`: `tpjb startup` result files, up and down).
"""

from __future__ import annotations

import json
import math
import os
import re
import sys

import numpy as np

from tpjb.reference.units import LBF, MIL, OZ_IN

RPM = 30.0 / math.pi


def _range(text: str, flag: str, dimension: str, default_unit: str) -> tuple[float, float | None]:
    """"A:B [unit]" -> (A, B) in SI; "B [unit]" -> (B, None). Unit after the numbers."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import units

    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*(?::\s*([-+0-9.eE]+))?\s*([A-Za-z].*)?", text or "")
    if not m:
        raise InputError(flag, text, f"A:B or one value, in {default_unit} unless a unit follows")
    unit = (m.group(3) or default_unit).strip()
    try:
        a = float(m.group(1))
        b = float(m.group(2)) if m.group(2) is not None else None
    except ValueError:
        raise InputError(flag, text, "numbers") from None
    for v in (a, b):
        if v is not None and not math.isfinite(v):
            raise InputError(flag, text, "finite numbers")
    conv = [units.to_si(f"{v} {unit}", dimension, flag) if v is not None else None for v in (a, b)]
    return conv[0], conv[1]


def _unbalance(text: str) -> tuple[float, float | None, str]:
    """"A[:B] oz*in @ station" -> (A, B or None, station) [kg m]; amounts must be > 0."""
    from tpjb.nonlinear.errors import InputError

    left, at, station = (text or "").partition("@")
    station = station.strip()
    if at and not station:
        raise InputError("--unbalance", text, "a station after '@', e.g. '20 oz*in @ impeller'")
    a, b = _range(left, "--unbalance", "unbalance", "oz*in")
    for v in (a, b):
        if v is not None and not v > 0:
            raise InputError("--unbalance", text, "amounts > 0 (an unbalance of the wrong sign "
                             "or zero has no branch to follow)")
    return a, b, station or "impeller"


def _file(out: str, case: str, tag: str) -> str:
    return os.path.join(out, f"branch_{os.path.splitext(os.path.basename(case))[0]}_{tag}.npz")


def _ramp_curves(paths: str | None):
    """[(label, speed [rad/s], half_pp [m], bearing)] of the startup files listed in --ramps."""
    from tpjb.nonlinear.results import MachineResult, speed_response

    out = []
    for path in [p.strip() for p in (paths or "").split(",") if p.strip()]:
        r = MachineResult.load(path)
        down = r.speed.shape[0] > 1 and r.speed[-1] < r.speed[0]
        for b in range(len(r.bearings)):
            s = speed_response(r, b)
            rate = abs(r.metadata["input"]["speed_profile"]["alpha_rad_s2"]) * RPM
            out.append((f"{'run-down' if down else 'run-up'} {rate:.0f} rpm/s", s["speed"],
                        s["half_pp"], b))
    return out


def _summary(result, tag: str) -> dict:
    meta = result.metadata
    speed = meta["parameter"] == "speed"
    folds = []
    for f in result.folds():
        i = f["index"]
        mu = result.multipliers[i]
        mu = mu[np.isfinite(mu)]
        folds.append({("speed_rpm" if speed else "unbalance_oz_in"):
                      f["p"] * RPM if speed else f["p"] / OZ_IN,
                      "direction": f["direction"],
                      "multiplier_nearest_1": float(mu[np.argmin(np.abs(mu - 1.0))].real),
                      "half_pp_mil": {n: float(result.measures["half_pp"][i, b] / MIL)
                                      for b, n in enumerate(meta["bearings"])}})
    return {"case": meta["case"], "parameter": meta["parameter"], "status": result.status,
            "message": result.message, "points": int(result.p.size), "branch": tag,
            "folds": folds, "events": meta.get("events", []),
            "unstable_points": int(np.sum(result.stable == 0))}


def _cmd_branch(args) -> int:
    from tpjb.nonlinear.errors import InputError
    from tpjb.nonlinear.integrate import Tolerance
    from tpjb.reference import cases
    from tpjb.validation.cli.transient import _cavitation_pressure, _check_station, _progress
    from tpjb.validation.pipeline import branch_runs
    from tpjb.validation.pipeline.machine_runs import MACHINE_TOLERANCE

    kind = getattr(cases.load(args.case), "kind", "")
    by_speed = args.param == "speed"
    w0, w1 = _range(args.speed, "--speed", "speed", "rpm")
    if by_speed and w1 is None:
        raise InputError("--speed", args.speed, "a range A:B for a branch in speed, e.g. 500:6930")
    if not by_speed and w1 is not None:
        raise InputError("--speed", args.speed, "one speed for a branch in the unbalance")
    if not (w0 > 0 and (w1 is None or w1 > w0)):
        raise InputError("--speed", args.speed, "speeds > 0, the range increasing")
    if args.rtol is not None and not (1e-9 <= args.rtol <= 1e-2):
        raise InputError("--rtol", args.rtol, "1e-9 <= rtol <= 1e-2")
    common = dict(checkpoint=None, resume=args.resume, progress=_progress(args))
    if kind == "machine":
        if args.rotating_load is not None or args.unbalance is None:
            raise InputError("--unbalance", args.unbalance, "an unbalance 'AMOUNT @ STATION' for "
                             "a machine case (--rotating-load is for bearing cases)")
        a0, a1, station = _unbalance(args.unbalance)
        _check_station(args.case, station)
        lo, hi = branch_runs.speed_range(args.case)
        branch_runs.check_range("--speed", w0, w1 if by_speed else w0 * (1 + 1e-12), lo, hi,
                                "speeds")
        p_cav = _cavitation_pressure(args)
        tol = MACHINE_TOLERANCE if args.rtol is None else Tolerance(
            rtol=args.rtol, h_max_fraction=MACHINE_TOLERANCE.h_max_fraction)
        if by_speed:
            if a1 is not None:
                raise InputError("--unbalance", args.unbalance, "one amount for a branch in speed")
            start, end, tag = w0, w1, f"{a0 / OZ_IN:g}ozin"
        else:
            start, end = (a0 / 20.0, a0) if a1 is None else (a0, a1)
            tag = f"{w0 * RPM:.0f}rpm"
        settings = branch_runs.default_settings(start, end, tol, max_points=args.points,
                                                segments=args.segments)
        path = _file(args.out, args.case, tag)
        os.makedirs(args.out, exist_ok=True)
        common["checkpoint"] = path
        result = branch_runs.machine_branch(
            getattr(args, "request", args.case), a0, start, end, parameter=args.param,
            speed=None if by_speed else w0,
            station=station, cells=args.cells, tolerance=tol, settings=settings,
            cavitation_pressure=p_cav, **common)
    elif kind == "bearing":
        if args.unbalance is not None or args.rotating_load is None:
            raise InputError("--rotating-load", args.rotating_load, "a rotating load for a "
                             "bearing case, e.g. 2000lbf (--unbalance is for machine cases)")
        f0, f1 = _range(args.rotating_load, "--rotating-load", "force", "lbf")
        if not (f0 > 0 and (f1 is None or f1 > f0)):
            raise InputError("--rotating-load", args.rotating_load, "loads > 0, a range increasing")
        w_case = float(cases.load(args.case).operating.speed)
        if by_speed:
            if f1 is not None:
                raise InputError("--rotating-load", args.rotating_load, "one load for a branch "
                                 "in speed")
            amount = f0 / w_case**2
            start, end, tag = w0, w1, f"{f0 / LBF:g}lbf"
        else:
            f0, f1 = (f0 / 20.0, f0) if f1 is None else (f0, f1)
            amount = f1 / w_case**2
            start, end, tag = f0 / w_case**2, f1 / w_case**2, f"{w0 * RPM:.0f}rpm"
        tol = Tolerance(rtol=1e-5 if args.rtol is None else args.rtol)
        settings = branch_runs.default_settings(start, end, tol, max_points=args.points,
                                                segments=args.segments)
        path = _file(args.out, args.case, tag)
        os.makedirs(args.out, exist_ok=True)
        common["checkpoint"] = path
        result = branch_runs.bearing_branch(args.case, amount, start, end, parameter=args.param,
                                            speed=None if by_speed else w0, cells=args.cells,
                                            tolerance=tol, settings=settings, **common)
    else:
        raise InputError("CASE", args.case, "a machine or bearing case")
    summary = _summary(result, tag)
    unit = "rpm" if by_speed else "oz in"
    print(f"{summary['case']}: branch in {args.param}, {summary['points']} points, "
          f"{summary['unstable_points']} unstable; {result.status}: {result.message}")
    for f in summary["folds"]:
        at = f.get("speed_rpm", f.get("unbalance_oz_in"))
        how = "a slow increase jumps here" if f["direction"] == "max" else \
            "a slow decrease jumps here"
        amps = ", ".join(f"{n} {v:.3f} mil" for n, v in f["half_pp_mil"].items())
        print(f"  fold at {at:.1f} {unit} ({how}; half pk-pk {amps}; multiplier "
              f"{f['multiplier_nearest_1']:.4f})")
    for e in summary["events"]:
        if not e["located"]:
            lo, hi = sorted((e["p_before"], e["p_after"]))
            sc = RPM if by_speed else 1.0 / OZ_IN
            print(f"  stability change ({e['kind']}) between {lo * sc:.1f} and {hi * sc:.1f} {unit}")
    print(f"branch written to {path}")
    if args.json:
        from tpjb.nonlinear.results import write_atomic

        write_atomic(args.json, json.dumps({**summary, "file": path}, indent=2) + "\n")
        print(f"summary written to {args.json}")
    if args.plot:
        from tpjb.validation.plots.branch import branch_figure

        linear = None
        if kind == "machine" and by_speed:
            speeds = np.linspace(start, end, 80)
            lin = branch_runs.machine_linear_response(args.case, a0, speeds, station,
                                                      cavitation_pressure=p_cav)
            linear = {b: (speeds, np.max(np.abs(lin.relative[:, b, :]), axis=1))
                      for b in range(len(lin.bearings))}
        fig = branch_figure(result, path[:-4] + ".png", linear=linear,
                            ramps=_ramp_curves(args.ramps),
                            title=f"{summary['case']}: synchronous orbits, branch in {args.param}")
        print(f"figure written to {fig}")
    return 0 if result.status == "finished" else 1


def register(subparsers) -> None:
    p = subparsers.add_parser("branch", help="branch of periodic orbits: continuation in speed "
                                             "or unbalance, Floquet stability, folds")
    p.add_argument("case", metavar="CASE", help="machine or bearing case name or .toml path")
    p.add_argument("--unbalance", help="machine case: 'AMOUNT @ STATION', e.g. "
                   "'20 oz*in @ impeller' (with --param unbalance a range '1:20 oz*in @ impeller')")
    p.add_argument("--rotating-load", help="bearing case: rotating load at the case speed, "
                   "growing as speed^2, e.g. 2000lbf (with --param unbalance a range)")
    p.add_argument("--speed", required=True, help="speed range A:B (rpm unless a unit follows), "
                   "or one speed with --param unbalance")
    p.add_argument("--param", choices=("speed", "unbalance"), default="speed",
                   help="continuation parameter (default speed)")
    p.add_argument("--out", default="branch", metavar="DIR", help="output folder (default branch)")
    p.add_argument("--json", metavar="FILE", help="write the summary (folds, status) as JSON")
    p.add_argument("--plot", action="store_true", help="write the branch figure into DIR")
    p.add_argument("--ramps", metavar="FILE,...", help="startup result files to overlay on the "
                   "figure (run-up and run-down)")
    p.add_argument("--points", type=int, default=200, help="at most N points (default 200)")
    p.add_argument("--segments", type=int, default=1, choices=range(1, 17), metavar="N",
                   help="shooting segments per period (default 1; more where one period is too "
                        "sensitive)")
    p.add_argument("--cells", type=int, default=None, help="film cells per pad (default: case)")
    p.add_argument("--rtol", type=float, default=None, help="integrator relative tolerance "
                   "(default 1e-4 machine, 1e-5 bearing)")
    p.add_argument("--resume", action="store_true", help="continue the branch file in DIR")
    p.add_argument("--no-progress", action="store_true", help="no progress display (a bar on a "
                   "terminal, plain lines in a log)")
    p.add_argument("--cavitation-pressure", default=None, metavar="P",
                   help="what-if: replace every bearing's film cavitation pressure (gauge, <= 0)")
    p.set_defaults(func=_cmd_branch)
