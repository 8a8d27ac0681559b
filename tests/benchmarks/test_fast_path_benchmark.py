"""Both integrator paths side by side in one run (issue 20; run with
`pytest tests/benchmarks --benchmark-only -k fast_path`): pytest-benchmark times the fast path
(`integrator="fast"`, `tpjb.nonlinear.integrate` docstring "The fast path"), the same test times
the reference path (`integrator="reference"`, the default) once with the same clock, and the
extra info gives both wall times, their ratio (reference / fast), both paths' solver counts and
the largest difference of the outputs:

* the compressor startup of `test_transient_benchmark.test_compressor_startup` (reduced rotor,
  alternate bearings, 20 oz in at the impeller, 500 -> 6930 rpm at 300 rpm/s): the per-revolution
  largest journal radius (the response the startup studies judge) and the recorded journal
  positions, as fractions of each bearing's clearance;
* the Table-1 orbit under 2000 lbf, 50 revolutions from the static equilibrium (of the reference
  path, the same start for both): the recorded journal positions (fraction of the clearance) and
  pivot loads (fraction of the largest).

The extra info also gives, for each path, the per-part cost breakdown of its run (issue 20,
item 1: `profile_reference`, `profile_fast`, from tests/benchmarks/step_profile.py, whose
docstring defines the parts, which counts are exact and which derived): RHS, Jacobian, LU,
solves, statistics and records and the remainder, as fractions of the run's wall and in
microseconds per step and per revolution, from unit costs timed (compiled loops) at the
reference run's last recorded state, with the system of the run, after both runs.

Targets of issue 20 (not asserted: the machine's two cores are shared): startup <= 10 s with a
ratio >= 4, Table-1 50 revolutions <= 0.25 s. The accuracy at which the paths are compared is
that of their common default tolerance, at which the fast path's error is the larger one
(`integrate` docstring): the differences reported are mostly the fast path's error.
"""

import importlib.util
import os
import sys
import time

import numpy as np

from tpjb.nonlinear.step_stats import MJ_RMAX
from tpjb.reference.units import LBF, OZ_IN, RPM


def _step_profile():
    """tests/benchmarks/step_profile.py as a module (test modules cannot import each other under
    --import-mode=importlib)."""
    name = "step_profile"
    if name not in sys.modules:
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "step_profile.py")
        spec = importlib.util.spec_from_file_location(name, path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


def _profiles(info, integ, ref, fast, wall_ref, wall_fast) -> None:
    """info["profile_reference"], info["profile_fast"]: the breakdowns of both runs from one set
    of unit costs at integ's state (h: the reference run's mean step)."""
    sp = _step_profile()
    s = ref.metadata["solver"]
    units = sp.unit_costs(integ, (s["t_end_s"] - float(ref.t[0])) / s["steps"], repeats=9)
    for path, r, wall in (("reference", ref, wall_ref), ("fast", fast, wall_fast)):
        info[f"profile_{path}"] = sp.breakdown(units, r, path, integ.problem, run_wall_s=wall)


def _solver_info(r) -> dict:
    s = r.metadata["solver"]
    return {k: s[k] for k in ("steps", "rejected", "rhs_evaluations", "jacobians")}


def test_fast_path_compressor_startup(benchmark):
    from tpjb.validation.pipeline.machine_runs import machine_equilibrium, startup_run

    args = ("compressor_alternate", 20 * OZ_IN, 500 * RPM, 6930 * RPM, 300 * RPM)
    for path in ("reference", "fast"):       # the equilibria (cached), not timed
        machine_equilibrium("compressor_alternate", 500 * RPM, top_speed=6930 * RPM,
                            integrator=path)
    w0 = time.perf_counter()
    ref = startup_run(*args, integrator="reference")
    wall_ref = time.perf_counter() - w0
    fast = benchmark.pedantic(lambda: startup_run(*args, integrator="fast"), rounds=1,
                              iterations=1)
    wall_fast = benchmark.stats.stats.mean
    assert ref.status == fast.status == "finished", (ref.message, fast.message)
    assert ref.rev_time.shape == fast.rev_time.shape
    C = np.array(ref.metadata["clearances_m"])
    d_rev = np.abs(fast.rev_journal[:, :, MJ_RMAX] - ref.rev_journal[:, :, MJ_RMAX]) / C
    n = min(ref.t.size, fast.t.size)
    assert np.allclose(ref.t[:n], fast.t[:n], rtol=0.0, atol=1e-9)   # same record times
    nb = C.size
    d_rec = np.abs(fast.journal[:n] - ref.journal[:n]).reshape(n, nb, 2).max(axis=2) / C
    info = benchmark.extra_info
    info["reference_s"] = wall_ref
    info["fast_s"] = wall_fast
    info["ratio"] = wall_ref / wall_fast
    info["revolutions"] = int(ref.rev_time.shape[0])
    info["reference_solver"] = _solver_info(ref)
    info["fast_solver"] = _solver_info(fast)
    info["max_rev_radius_difference_over_C"] = float(d_rev.max())
    info["max_rev_radius_over_C"] = float((ref.rev_journal[:, :, MJ_RMAX] / C).max())
    info["max_record_difference_over_C"] = float(d_rec.max())
    # the breakdown: unit costs at the reference run's last record, the system of the run
    from tpjb.linear.statespace import unbalance_at
    from tpjb.nonlinear.runs import MachineIntegrator
    from tpjb.validation.pipeline.machine_runs import machine_case, machine_system

    unb = (unbalance_at(machine_case(args[0]).machine, "impeller", args[1]),)
    ms = machine_system(args[0], args[2:], unb)
    assert ms.layout.size == ref.state.shape[1]
    t_last = float(ref.t[-1])
    integ = MachineIntegrator(ms, ref.state[-1], t_last + 1.0, t0=t_last)
    _profiles(info, integ, ref, fast, wall_ref, wall_fast)


def test_fast_path_table1_orbit_50_revolutions(benchmark):
    from tpjb.nonlinear.runs import run_orbit
    from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system

    system = table1_system(2000 * LBF)
    y0, _ = static_equilibrium(system)

    def go(path):
        return run_orbit(system, y0, revolutions=50, min_revolutions=50, periodic_tol=1e-300,
                         progress=False, integrator=path)

    for path in ("reference", "fast"):        # compile outside the timing
        run_orbit(system, y0, revolutions=1, progress=False, integrator=path)
    w0 = time.perf_counter()
    ref = go("reference")
    wall_ref = time.perf_counter() - w0
    fast = benchmark.pedantic(lambda: go("fast"), rounds=1, iterations=1)
    wall_fast = benchmark.stats.stats.mean
    # the same record times (each path computes t_origin + k dt_out in its own order: roundoff)
    assert ref.t.shape == fast.t.shape and np.allclose(ref.t, fast.t, rtol=0.0, atol=1e-12)
    C = system.block.clearance
    info = benchmark.extra_info
    info["reference_s"] = wall_ref
    info["fast_s"] = wall_fast
    info["ratio"] = wall_ref / wall_fast
    info["reference_solver"] = _solver_info(ref)
    info["fast_solver"] = _solver_info(fast)
    info["max_journal_difference_over_C"] = float(np.abs(fast.state[:, :2]
                                                         - ref.state[:, :2]).max() / C)
    info["max_pivot_load_difference_over_max"] = float(
        np.abs(fast.pivot_load - ref.pivot_load).max() / np.abs(ref.pivot_load).max())
    # the breakdown: unit costs at the reference run's last record
    from tpjb.nonlinear.runs import BearingIntegrator

    integ = BearingIntegrator(system, ref.state[-1], t0=float(ref.t[-1]), max_revolutions=1)
    _profiles(info, integ, ref, fast, wall_ref, wall_fast)
