"""Benchmarks of the transient (run with `pytest tests/benchmarks --benchmark-only`).

* one right-hand-side evaluation of the Table-1 system (4 pads x 40 cells), called from Python;
* the Table-1 orbit under 2000 lbf, 50 revolutions (no early periodic stop): budget <= 10 s wall;
* cost per simulated revolution vs pad count (3, 4, 5, 6 pads) and cells per pad (20, 40, 80);
* one machine right-hand side (compressor, two 5-pad bearings), budget <= 15 us;
* the compressor startup 500 -> 6930 rpm, budget <= 3 min wall.

The budgets are the project's performance targets: they keep the validation studies that run
many such transients (Table-1 orbits at three loads and halved steps, startups at four
unbalances on three machines) within minutes to an hour on one core.
"""

import math

import numpy as np
import pytest

from tpjb.nonlinear.bearing import Bearing, Lubricant, Pivot
from tpjb.nonlinear.runs import run_orbit
from tpjb.nonlinear.system import BearingSystem
from tpjb.reference.units import INCH, LBF, OZ_IN, RPM
from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system


def test_rhs_evaluation(benchmark):
    system = table1_system(2000 * LBF)
    y0, _ = static_equilibrium(system)
    dy = np.empty_like(y0)
    benchmark(system.rhs_into, 0.0, y0, dy)


def test_table1_orbit_50_revolutions(benchmark):
    system = table1_system(2000 * LBF)
    y0, _ = static_equilibrium(system)
    run_orbit(system, y0, revolutions=1, progress=False)    # compile outside the timing

    def go():
        return run_orbit(system, y0, revolutions=50, min_revolutions=50, periodic_tol=1e-300,
                         progress=False)

    r = benchmark.pedantic(go, rounds=1, iterations=1)
    benchmark.extra_info["steps_per_rev"] = r.metadata["solver"]["steps"] / 50
    assert benchmark.stats.stats.max <= 10.0      # budget (module docstring): 50 revolutions <= 10 s


def _bearing(n_pads, cells):
    arc = math.radians(75) * 4 / n_pads * 0.95 if n_pads > 4 else math.radians(75)
    return Bearing(name=f"{n_pads}pad", n_pads=n_pads, diameter=5 * INCH, length=4 * INCH,
                   pad_arc=arc, set_clearance=0.004 * INCH,
                   lubricant=Lubricant(viscosity=0.0207), preload=0.2, pad_thickness=0.75 * INCH,
                   cells=cells,
                   pivot=Pivot(kind="ball_socket", radius=0.5 * INCH, socket_radius=0.51 * INCH))


@pytest.mark.parametrize("n_pads, cells", [(3, 40), (4, 40), (5, 40), (6, 40), (4, 20), (4, 80)])
def test_cost_per_revolution(benchmark, n_pads, cells):
    system = BearingSystem(_bearing(n_pads, cells), 453.6, (0.0, -1000 * LBF), 377.0, 2000 * LBF)
    y0, _ = static_equilibrium(system)
    run_orbit(system, y0, revolutions=1, progress=False)

    def go():
        return run_orbit(system, y0, revolutions=5, min_revolutions=5, periodic_tol=1e-300,
                         progress=False)

    r = benchmark.pedantic(go, rounds=1, iterations=1)
    benchmark.extra_info["seconds_per_rev"] = benchmark.stats.stats.mean / 5
    benchmark.extra_info["steps_per_rev"] = r.metadata["solver"]["steps"] / 5


def test_machine_rhs_two_5pad_bearings(benchmark):
    """Compressor (original rotor, two 5-pad bearings x 40 cells, modes up to 3 x 6300 rpm, casing):
    one RHS evaluation, budget <= 15 us (module docstring)."""
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.rotor import Unbalance
    from tpjb.reference import cases

    mach = cases.load("compressor_original").machine
    w = 6300 * 2 * math.pi / 60
    # 3 x the speed (6-8 modes), stated explicitly: the timing is that of the bearing blocks
    ms = MachineSystem(mach, w, cutoff=3.0 * w,
                       unbalances=(Unbalance(mach.stations["impeller"], 20 * OZ_IN),))
    y = np.zeros(ms.layout.size)
    dy = np.empty_like(y)
    ms.rhs_into(0.0, y, dy)
    benchmark(ms.rhs_into, 0.0, y, dy)
    benchmark.extra_info["n_state"] = ms.layout.size
    benchmark.extra_info["n_modes"] = ms.layout.n_modes


def test_compressor_startup(benchmark):
    """Compressor (reduced rotor, alternate bearings), 20 oz in at the impeller, 500 -> 6930 rpm at
    300 rpm/s (21.4 s simulated; quasi-steady: the sweep rate alpha / omega_n^2 ~ 1e-4 at the
    ~3500 rpm critical), from the static equilibrium at 500 rpm. Budget (module docstring):
    <= 3 min wall."""
    from tpjb.validation.pipeline.machine_runs import machine_equilibrium, startup_run

    machine_equilibrium("compressor_alternate", 500 * RPM, top_speed=6930 * RPM)  # not timed

    def go():
        return startup_run("compressor_alternate", 20 * OZ_IN, 500 * RPM, 6930 * RPM, 300 * RPM)

    r = benchmark.pedantic(go, rounds=1, iterations=1)
    n_rev = r.rev_time.shape[0]
    benchmark.extra_info["revolutions"] = n_rev
    benchmark.extra_info["seconds_per_rev"] = benchmark.stats.stats.mean / n_rev
    benchmark.extra_info["steps"] = r.metadata["solver"]["steps"]
    assert benchmark.stats.stats.max <= 180.0
