"""Transient commands (thin: parse, call tpjb.validation.pipeline, print, write files).

    tpjb orbit CASE --speed 3600rpm --rotating-load 2000lbf [--revolutions N] [--plot F.png]
               [--out F.npz] [--cells N] [--no-progress] [--integrator fast|reference]
        bearing-only case: static equilibrium, then until periodic or N revolutions; orbit summary
        in US units; result file and orbit / pivot-load figure.
    tpjb simulate CASE --speed 6300rpm --unbalance "20 oz*in @ impeller" [--revolutions N]
               [--plot F.png] [--out F.npz] [--cells N] [--integrator fast|reference]
        machine case at constant speed from its static equilibrium; per-bearing orbit summary and
        the orbit / pivot-load figure at every bearing.
    tpjb startup CASE --unbalance "5,10,15,20 oz*in @ impeller" --from 500rpm --to 6930rpm
               --rate 300rpm/s [--out DIR] [--plot] [--jobs N] [--cells N] [--resume]
               [--integrator fast|reference]
        speed ramp per unbalance level (--to below --from: a run-down, started on the linear
        synchronous orbit at the --from speed), levels in parallel processes; result files in DIR,
        response and dynamic load vs speed (one curve per level) and a summary figure. A level
        whose run stops (film contact, e.g. after a whirl instability) is reported with the speed
        where it stopped, and its response up to there is plotted (exit code 1).

Result files. `startup` writes DIR/startup_<case>_<amount>ozin.npz per level; it is also the
level's checkpoint while the run goes (after every twentieth of the ramp), so `--resume` after
a killed command continues every level from its file (a finished level is returned as it is, a
stopped one runs again) and writes the same bytes as an uninterrupted command. Every level runs
in a single-threaded worker process (`_workers`), also with --jobs 1, so the files do not depend
on --jobs. The bytes of every result file (`startup`, `orbit --out`, `simulate --out`) are a
function of the inputs and the software: no wall time is in them (wall times go to the sidecar
`<run>.timing.json`, which is not a result). A file that cannot be written (full disk,
read-only folder) ends the command with one line naming the path and exit status 2; nothing
partial is left under a result's name.

--integrator selects the integrator path (`tpjb.nonlinear.integrate`): reference (the default:
the ode23s path, its results bit for bit as they were) or fast (selectable; not the default until
its agreement with the reference path is shown on every judged metric).

Progress goes to stderr through `tpjb.validation.progress`: a bar on a terminal; in a log, plain
lines (one per finished run of `startup`, one at the end of an `orbit` / `simulate` run).
"""

from __future__ import annotations

import json
import math
import os
import re
import sys
import time

import numpy as np

from tpjb.reference.units import LBF, MIL, OZ_IN



def _speed(text, flag: str, allow_zero: bool = False) -> float:
    """A shaft speed option in rad/s: finite, > 0 (>= 0 with `allow_zero`), at most 2e4 rad/s
    (about 190,000 rpm, the case files' bound)."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import units

    w = units.to_si(text, "speed", flag)
    if not ((w >= 0.0 if allow_zero else w > 0.0) and w <= 2.0e4):
        raise InputError(flag, text, f"a speed {'>=' if allow_zero else '>'} 0 and at most "
                         "2e4 rad/s (about 190,000 rpm)")
    return w


def _settle(text) -> float:
    """--settle in s, >= 0."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import units

    t = units.to_si(text, "time", "--settle")
    if not t >= 0.0:
        raise InputError("--settle", text, "a time >= 0, e.g. '3s'")
    return t


def _check_station(case: str, station: str) -> None:
    """The unbalance station exists in the machine case (checked before a run starts)."""
    from tpjb.linear.statespace import unbalance_at
    from tpjb.validation.pipeline.machine_runs import machine_case

    unbalance_at(machine_case(case).machine, station, 0.0)


def _progress(args):
    """The `progress` argument of a run: False with --no-progress, else the progress display of
    `tpjb.validation.progress` (a bar on a terminal, plain lines in a log)."""
    from tpjb.validation import progress

    return False if args.no_progress else progress.factory()


def _cmd_orbit(args) -> int:
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.nonlinear.results import orbit_summary
    from tpjb.reference import units
    from tpjb.validation.pipeline.bearing_runs import (bearing_case, orbit_from_equilibrium,
                                                       table1_system)

    speed = _speed(args.speed, "--speed") if args.speed is not None else None   # "" is an error
    load = units.to_si(args.rotating_load, "force", "--rotating-load", default_unit="lbf")
    system = table1_system(load, speed=speed, cells=args.cells, case=args.case)
    try:
        result = orbit_from_equilibrium(system, revolutions=args.revolutions,
                                        progress=_progress(args), integrator=args.integrator)
    except SimulationError as exc:
        print(f"tpjb orbit: {exc}", file=sys.stderr)
        if exc.partial is not None:
            for line in contact_lines(exc.partial):
                print(line, file=sys.stderr)
        if args.out and exc.partial is not None:
            print(f"partial results written to {exc.partial.save(args.out)}", file=sys.stderr)
        return 1
    s = orbit_summary(result, 1)
    print(result.metadata["message"])
    print(f"orbit: max radius {100 * s['max_radius']:.1f} % of C_b, half peak-to-peak "
          f"{100 * s['half_pp']:.1f} % of C_b")
    print(f"{'pad':>4s} {'unloaded':>9s} {'impacts/rev':>11s} {'peak [lbf]':>11s} "
          f"{'spike [lbf]':>11s} {'excess [lbf]':>12s} {'min film [mil]':>14s}")
    for k in range(result.n_pads):
        print(f"{k:4d} {s['unloaded_fraction'][k]:9.3f} {s['impacts_per_rev'][k]:11.1f} "
              f"{s['peak_pivot_load'][k] / LBF:11.1f} {s['rattle_spike'][k] / LBF:11.1f} "
              f"{s['spike_excess'][k] / LBF:12.1f} "
              f"{s['min_film'][k] / MIL:14.3f}")
    for line in contact_lines(result):
        print(line)
    if args.json:
        print(json.dumps(s, indent=2))
    if args.out:
        print(f"results written to {result.save(args.out)}")
    if args.plot:
        from tpjb.validation.plots.transient import orbit_figure

        _, _, bearing = bearing_case(args.case)
        print(f"figure written to {orbit_figure(result, bearing, 3, args.plot)}")
    return 0


def parse_unbalances(text: str) -> tuple[list[float], str]:
    """"5,10,15,20 oz*in @ impeller" -> ([amounts in kg m], "impeller"); the unit follows the last
    number and applies to all; without "@ station" the station is "impeller"."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import units

    left, at, station = text.partition("@")
    station = station.strip()
    if at and not station:
        raise InputError("--unbalance", text, "a station after '@', e.g. '20 oz*in @ impeller'")
    station = station or "impeller"
    m = re.match(r"^\s*([-+0-9.eE,\s]+?)\s*([A-Za-z].*)?$", left)
    if not m:
        raise InputError("--unbalance", text, "e.g. '20 oz*in @ impeller' or '5,10,15,20 oz*in'")
    unit = (m.group(2) or "oz*in").strip()
    try:
        values = [float(v) for v in m.group(1).split(",") if v.strip()]
    except ValueError:
        raise InputError("--unbalance", text, "comma-separated numbers then a unit") from None
    if not values:
        raise InputError("--unbalance", text, "at least one amount")
    if not all(math.isfinite(v) and v >= 0.0 for v in values):
        raise InputError("--unbalance", text, "finite amounts >= 0")
    return [units.to_si(f"{v} {unit}", "unbalance", "--unbalance") for v in values], station


def contact_lines(result) -> list[str]:
    """The contact summary of a run with an asperity contact model (`results.contact_table`):
    a header line (events, damage) and one line per pad that touched; [] for a run without a
    contact model."""
    from tpjb.nonlinear.results import contact_table

    meta = result.metadata.get("contact")
    if meta is None:
        return []
    dmg = meta.get("damage")
    head = (f"asperity contact: {meta['events']} events ({meta['open']} open at the end)"
            + (f"; DAMAGE LIMIT at bearing {dmg['bearing']!r} pad {dmg['pad']}, "
               f"{dmg['peak_asperity_pressure_Pa'] / 1e6:.4g} MPa > flow pressure "
               f"{dmg['flow_pressure_Pa'] / 1e6:.4g} MPa at {dmg['speed_rpm']:.0f} rpm, "
               f"t = {dmg['t_s']:.6g} s" if dmg else "; damage limit not reached"))
    lines = [head]
    rpm = 30.0 / math.pi
    for r in contact_table(result):
        lines.append(f"  {r['bearing_name'] or r['bearing']} pad {r['pad']}: {r['events']} events "
                     f"from {r['first_start_s']:.4g} s ({r['first_start_speed_rad_s'] * rpm:.0f} rpm), "
                     f"least h/sigma {r['h_min_over_sigma']:.3g}, peak asperity pressure "
                     f"{r['peak_asperity_pressure_Pa'] / 1e6:.4g} MPa, peak load "
                     f"{r['peak_load_N'] / LBF:.4g} lbf, impulse {r['impulse_N_s'] / LBF:.4g} "
                     f"lbf s, friction energy {r['friction_energy_J']:.4g} J"
                     + (" (damage)" if r["damage"] else ""))
    return lines


def _machine_summary(result) -> None:
    from tpjb.nonlinear.results import speed_response

    for b, name in enumerate(result.bearings):
        C = result.metadata["clearances_m"][b]
        last = result.t >= result.t[-1] - 2 * math.pi / result.speed[-1] * (1 + 1e-9)
        x, y = result.journal[last, 2 * b], result.journal[last, 2 * b + 1]
        sl = result.pad_slice(b)
        piv = result.pivot_load[last][:, sl]
        s = speed_response(result, b)
        print(f"{name}: orbit max radius {100 * np.hypot(x, y).max() / C:.1f} % of C_b, half pk-pk "
              f"{100 * s['half_pp'][-1] / C:.1f} % of C_b, dynamic load {s['dynamic_load'][-1] / LBF:.0f} lbf, "
              f"pivot load {piv.min() / LBF:.0f} .. {piv.max() / LBF:.0f} lbf, "
              f"min film {result.h_min[last][:, sl].min() / MIL:.3f} mil")


def _cmd_simulate(args) -> int:
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.reference import units
    from tpjb.validation.pipeline.machine_runs import machine_case, steady_run

    speed = _speed(args.speed, "--speed")
    amounts, station = parse_unbalances(args.unbalance)
    if len(amounts) != 1:
        print("tpjb simulate: give one unbalance amount", file=sys.stderr)
        return 2
    _check_station(args.case, station)
    try:
        settle = _settle(args.settle)
        p_cav = _cavitation_pressure(args)
        result = steady_run(getattr(args, "request", args.case), amounts[0], speed, args.revolutions, station, args.cells,
                            progress=_progress(args), settle_time=settle, start=args.start,
                            cavitation_pressure=p_cav, integrator=args.integrator)
    except SimulationError as exc:
        print(f"tpjb simulate: {exc}", file=sys.stderr)
        part = exc.partial
        if part is not None:
            for line in contact_lines(part):
                print(line, file=sys.stderr)
        if args.out and part is not None:
            print(f"partial results written to {part.save(args.out)}", file=sys.stderr)
        if args.plot and part is not None and part.t.shape[0] > 8:
            from tpjb.validation.plots.transient import machine_orbit_figure

            path = machine_orbit_figure(part, machine_case(args.case).machine, 3, args.plot)
            print(f"figure of the run up to the stop written to {path}", file=sys.stderr)
        return 1
    _machine_summary(result)
    for line in contact_lines(result):
        print(line)
    if args.out:
        print(f"results written to {result.save(args.out)}")
    if args.plot:
        from tpjb.validation.plots.transient import machine_orbit_figure

        print(f"figure written to {machine_orbit_figure(result, machine_case(args.case).machine, 3, args.plot)}")
    return 0


def startup_file(out: str, case: str, amount: float) -> str:
    """Run file of one startup in folder `out`: startup_<case stem>_<amount in oz in>ozin.npz. The
    stem, not the case as given: a case given as a path (or the --model variant, a temporary
    file) must not put its folders into the file name."""
    return os.path.join(out, f"startup_{os.path.splitext(os.path.basename(case))[0]}_"
                             f"{amount / OZ_IN:g}ozin.npz")


def _startup_one(job: tuple) -> tuple[str, str, float, float]:
    """Worker (own process, `_workers.pool`): one unbalance level; returns (path written, error
    text or '', wall time [s] of this process, last speed reached [rad/s], NaN when the run
    stopped before its first record)."""
    case, amount, station, start, end, rate, cells, path, settle, resume, p_cav, integrator = job
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.validation.pipeline.machine_runs import startup_run

    t0 = time.perf_counter()
    try:
        r = startup_run(case, amount, start, end, rate, station, cells, checkpoint=path,
                        settle_time=settle, resume=resume, cavitation_pressure=p_cav,
                        integrator=integrator)
    except SimulationError as exc:
        part = exc.partial
        reached = math.nan
        if part is not None and hasattr(part, "rev_time"):
            part.save(path)                 # the message promises the partial results
            reached = float(part.speed[-1]) if part.speed.shape[0] else math.nan
        return path, str(exc), time.perf_counter() - t0, reached
    r.save(path)
    return path, "", time.perf_counter() - t0, float(r.speed[-1])


def _run_line(label: str, start: float, end: float, outcome: tuple) -> str:
    """"startup 10 oz in: 500 -> 6930 rpm done in 57 s (finished)", or "(stopped at 3092 rpm)"."""
    _, err, seconds, reached = outcome
    rpm = 30.0 / math.pi
    how = "finished" if not err else (f"stopped at {reached * rpm:.0f} rpm" if math.isfinite(reached)
                                      else "stopped")
    return (f"startup {label}: {start * rpm:.0f} -> {end * rpm:.0f} rpm done in {seconds:.0f} s "
            f"({how})")


def _cavitation_pressure(args) -> float | None:
    """--cavitation-pressure in Pa (gauge), checked <= 0 here so that the message names the
    option, not a field deep in the bearing model; None when not given."""
    from tpjb.nonlinear.errors import InputError
    from tpjb.reference import units

    if args.cavitation_pressure is None:
        return None
    p = units.to_si(args.cavitation_pressure, "pressure", "--cavitation-pressure")
    if not p <= 0.0:
        raise InputError("--cavitation-pressure", args.cavitation_pressure,
                         "a gauge pressure <= 0 (e.g. '-14.7 psi': cavitation at absolute zero "
                         "with the pad edges at ambient pressure)")
    return p


def _cmd_startup(args) -> int:
    from concurrent.futures import as_completed

    from tpjb.nonlinear.errors import InputError
    from tpjb.nonlinear.results import MachineResult, speed_response
    from tpjb.reference import units
    from tpjb.validation import progress

    amounts, station = parse_unbalances(args.unbalance)
    start = _speed(args.from_speed, "--from", allow_zero=True)
    end = _speed(args.to_speed, "--to", allow_zero=True)
    if start == end:
        raise InputError("--to", args.to_speed, f"a speed other than --from {args.from_speed!r}")
    rate = units.to_si(args.rate, "angular_acceleration", "--rate")
    if not rate > 0:
        print("tpjb startup: --rate must be > 0", file=sys.stderr)
        return 2
    _check_station(args.case, station)
    rate = math.copysign(rate, end - start)
    settle = _settle(args.settle)
    p_cav = _cavitation_pressure(args)
    os.makedirs(args.out, exist_ok=True)
    labels = [f"{a / OZ_IN:g} oz in" for a in amounts]
    jobs = [(getattr(args, "request", args.case), a, station, start, end, rate, args.cells,
             startup_file(args.out, args.case, a), settle,
             args.resume, p_cav, args.integrator)
            for a in amounts]
    n_jobs = max(1, min(args.jobs or (os.cpu_count() or 1), len(jobs)))
    print(f"{len(jobs)} startup runs {start * 30 / math.pi:.0f} -> {end * 30 / math.pi:.0f} rpm "
          f"in {n_jobs} processes")
    outcomes = [None] * len(jobs)
    with progress.bar(len(jobs), desc="startup", unit="runs") as bar:
        def finished(i, outcome):
            outcomes[i] = outcome
            bar.write(_run_line(labels[i], start, end, outcome))
            bar.update(1)

        from concurrent.futures.process import BrokenProcessPool

        from tpjb.validation.cli._workers import pool

        try:
            with pool(n_jobs) as executor:
                futures = {executor.submit(_startup_one, j): i for i, j in enumerate(jobs)}
                for f in as_completed(futures):
                    finished(futures[f], f.result())
        except BrokenProcessPool:
            print(f"tpjb startup: a worker process ended abruptly (killed, or out of memory); "
                  f"the result files in {args.out} keep the last checkpoint of every run: the "
                  f"same command with --resume continues them", file=sys.stderr)
            return 1
    curves = {}
    amount_of = {}
    failed = 0
    for label, amount, (path, err, seconds, _) in zip(labels, amounts, outcomes):
        if err:
            failed += 1
            print(f"{label}: STOPPED: {err} (partial results in {path})", file=sys.stderr)
            if not os.path.isfile(path):
                continue
            r = MachineResult.load(path)
            if r.rev_time.shape[0] < 3:
                continue
            label = f"{label} (stopped at {r.speed[-1] * 30 / math.pi:.0f} rpm)"
        else:
            r = MachineResult.load(path)
        responses = [speed_response(r, b) for b in range(len(r.bearings))]
        curves[label] = (r, responses)
        amount_of[label] = amount
        for b, (name, s) in enumerate(zip(r.bearings, responses)):
            C = r.metadata["clearances_m"][b]
            print(f"{label:>10s} {name:>14s}: peak at {s['peak_speed'] * 30 / math.pi:6.0f} rpm, "
                  f"half pk-pk {100 * s['peak_half_pp'] / C:5.1f} % of C_b, dynamic load "
                  f"{s['peak_dynamic_load'] / LBF:6.0f} lbf, pivot unloaded over "
                  f"{100 * s['unloaded_speed_fraction']:.1f} % of the speed range, "
                  f"{len(s['jumps'])} jumps; wall {seconds:.0f} s")
        for line in contact_lines(r):
            print(f"{label:>10s} {line}")
    if args.plot and curves:
        from tpjb.validation.plots.transient import startup_figure, startup_summary_figure

        p1 = startup_figure(curves, os.path.join(args.out, "startup_response.png"))
        p2 = startup_summary_figure(curves, amount_of, os.path.join(args.out, "startup_summary.png"))
        print(f"figures written to {p1}, {p2}")
    return 1 if failed else 0


def register(subparsers) -> None:
    p = subparsers.add_parser("orbit", help="steady orbit of a bearing case under a rotating load")
    p.add_argument("case", metavar="CASE", help="bearing case name or .toml path")
    p.add_argument("--speed", help="shaft speed with units, e.g. 3600rpm (default: the case's)")
    p.add_argument("--rotating-load", required=True, help="synchronous rotating load, e.g. 2000lbf")
    p.add_argument("--revolutions", type=int, default=50, help="at most N revolutions (default 50)")
    p.add_argument("--cells", type=int, default=None, help="film cells per pad (default: case)")
    p.add_argument("--plot", metavar="F.png", help="write the orbit and pivot-load figure")
    p.add_argument("--out", metavar="F.npz", help="write the result file (npz + JSON metadata)")
    p.add_argument("--json", action="store_true", help="also print the summary as JSON")
    p.add_argument("--no-progress", action="store_true", help="no progress display (a bar on a terminal, plain lines in a log)")
    p.add_argument("--integrator", choices=("fast", "reference"), default="reference",
                   help="integrator path: reference (default; the ode23s path, results as before) "
                        "or fast (ROS34PW2, Jacobian reuse; selectable, not yet the default)")
    p.set_defaults(func=_cmd_orbit)

    p = subparsers.add_parser("simulate", help="machine case at constant speed with unbalance")
    p.add_argument("case", metavar="CASE", help="machine case name or .toml path")
    p.add_argument("--speed", required=True, help="shaft speed, e.g. 6300rpm")
    p.add_argument("--unbalance", required=True, help="e.g. '20 oz*in @ impeller'")
    p.add_argument("--revolutions", type=int, default=40, help="revolutions to run (default 40)")
    p.add_argument("--cells", type=int, default=None, help="film cells per pad (default: case)")
    p.add_argument("--plot", metavar="F.png", help="orbit and pivot-load figure of every bearing")
    p.add_argument("--out", metavar="F.npz", help="write the result file")
    p.add_argument("--settle", default="3s", help="longest settle to the static equilibrium "
                   "(default 3s; stops earlier once converged)")
    p.add_argument("--no-progress", action="store_true", help="no progress display (a bar on a terminal, plain lines in a log)")
    p.add_argument("--start", choices=("synchronous", "rest"), default="synchronous",
                   help="initial state: the linear steady synchronous orbit (default) or rest at "
                        "the static equilibrium (unbalance as a step load)")
    p.add_argument("--cavitation-pressure", default=None, metavar="P",
                   help="what-if: replace every bearing's film cavitation pressure (gauge, <= 0), "
                        "e.g. '-14.7 psi' (default: the case file's)")
    p.add_argument("--integrator", choices=("fast", "reference"), default="reference",
                   help="integrator path: reference (default; the ode23s path, results as before) "
                        "or fast (ROS34PW2, Jacobian reuse; selectable, not yet the default)")
    p.set_defaults(func=_cmd_simulate)

    p = subparsers.add_parser("startup", help="speed ramps of a machine case, one per unbalance")
    p.add_argument("case", metavar="CASE", help="machine case name or .toml path")
    p.add_argument("--unbalance", required=True, help="e.g. '5,10,15,20 oz*in @ impeller'")
    p.add_argument("--from", dest="from_speed", required=True, help="start speed, e.g. 500rpm")
    p.add_argument("--to", dest="to_speed", required=True, help="end speed, e.g. 6930rpm (below "
                   "--from: a run-down)")
    p.add_argument("--rate", required=True, help="ramp rate, e.g. 300rpm/s")
    p.add_argument("--out", default="startup", metavar="DIR", help="output folder (default startup)")
    p.add_argument("--plot", action="store_true", help="write the response and summary figures")
    p.add_argument("--jobs", type=int, default=None, help="parallel processes (default: cores)")
    p.add_argument("--cells", type=int, default=None, help="film cells per pad (default: case)")
    p.add_argument("--settle", default="3s", help="longest settle to the static equilibrium at "
                   "the start speed (default 3s; stops earlier once converged)")
    p.add_argument("--resume", action="store_true",
                   help="continue interrupted runs from their checkpoint files in DIR")
    p.add_argument("--cavitation-pressure", default=None, metavar="P",
                   help="what-if: replace every bearing's film cavitation pressure (gauge, <= 0), "
                        "e.g. '-14.7 psi' (default: the case file's)")
    p.add_argument("--integrator", choices=("fast", "reference"), default="reference",
                   help="integrator path: reference (default; the ode23s path, results as before) "
                        "or fast (ROS34PW2, Jacobian reuse; selectable, not yet the default)")
    p.set_defaults(func=_cmd_startup)
