"""Benchmarks: modal analysis of a ~40-station rotor <= 50 ms; synchronous unbalance
response at 200 speeds with constant coefficients <= 2 s (targets: fast enough that a study's
sweeps, dozens of speeds and critical maps of 41 stiffnesses, take seconds), rotor of ~40 stations with 2 bearings,
flexible housings and a casing. The rotor is built here (the compressor case is built elsewhere):
an overhung-compressor-like shaft, 41 stations, 1.2 m, steps from 0.14 to 0.07 m, impeller disk
at the overhung end, coupling mass at the other.

BLAS threads: these dense problems (n <= 340) gain nothing from BLAS threads, and on the shared
2-core machine OpenBLAS's spinning threads oversubscribe the cores and inflate the times 10-30x
(measured: modal 45 ms vs 5 ms, response 3-6 s vs 0.16 s). The targeted benchmarks therefore run
with single-threaded BLAS (set here through OpenBLAS's own C entry points, restored afterwards);
`test_unbalance_response_200_speeds_default_threads` records the unlimited figure (no target).
"""

import ctypes

import numpy as np
import pytest

from tpjb.linear.statespace import unbalance_response
from tpjb.nonlinear.rotor import (BearingSupport, Casing, CasingSupport, Disk, Housing, Machine, Rotor,
                                  ShaftElement, Unbalance, modes)


def _openblas_thread_setters():
    """(set, get) function pairs of every OpenBLAS loaded in this process (numpy's and scipy's)."""
    try:
        paths = {line.split()[-1] for line in open("/proc/self/maps") if "openblas" in line.lower()}
    except OSError:
        return []
    out = []
    for path in sorted(paths):
        lib = ctypes.CDLL(path)
        for prefix in ("scipy_openblas", "openblas"):
            for suffix in ("64_", ""):
                set_, get_ = (getattr(lib, f"{prefix}_{v}_num_threads{suffix}", None) for v in ("set", "get"))
                if set_ is not None and get_ is not None:
                    out.append((set_, get_))
                    break
            else:
                continue
            break
    return out


@pytest.fixture()
def single_thread_blas():
    import scipy.linalg  # noqa: F401  (load scipy's OpenBLAS too)
    setters = _openblas_thread_setters()
    saved = [get_() for _, get_ in setters]
    for set_, _ in setters:
        set_(1)
    yield len(setters)
    for (set_, _), n in zip(setters, saved):
        set_(n)


def bench_machine() -> Machine:
    diam = [0.07] * 4 + [0.10] * 6 + [0.14] * 20 + [0.10] * 6 + [0.09] * 4
    rotor = Rotor("bench", tuple(ShaftElement(0.03, d) for d in diam),
                  disks=(Disk(40, 150.0, 3.0, 5.5, "impeller"), Disk(0, 20.0, 0.05, 0.08, "coupling")),
                  modal_damping=0.01)
    housing = Housing(80.0, (5e8, 5e8), (5e3, 5e3))
    bearings = (BearingSupport("coupling", 8, stiffness=(6.1e7, 6.1e7), damping=(5e4, 5e4), housing=housing),
                BearingSupport("impeller", 32, stiffness=(7.9e7, 7.9e7), damping=(6e4, 6e4), housing=housing))
    casing = Casing(22680.0, 6000.0, 0.6, (CasingSupport(0.0, 8.76e8, 1.75e5), CasingSupport(1.2, 8.76e8, 1.75e5)))
    return Machine("bench", rotor, bearings, casing=casing, stations={"impeller": 40})


def test_modal_analysis_40_stations(benchmark, single_thread_blas):
    m = bench_machine()
    res = benchmark(modes, m.rotor, 2 * np.pi * 5000.0)
    assert res.n_rigid == 4 and res.n_modes > 4
    assert benchmark.stats.stats.mean <= 0.050   # target (module docstring)


def test_unbalance_response_200_speeds(benchmark, single_thread_blas):
    m = bench_machine()
    speeds = np.linspace(50.0, 800.0, 200)
    res = benchmark.pedantic(unbalance_response, args=(m, [Unbalance(40, 1e-3)], speeds),
                             rounds=3, iterations=1)
    assert res.relative.shape == (200, 2, 2)
    assert benchmark.stats.stats.mean <= 2.0     # target (module docstring; default direct method)


def test_unbalance_response_200_speeds_control(benchmark, single_thread_blas):
    """The same through one control.ss model per speed (reported; target applies to the default)."""
    m = bench_machine()
    speeds = np.linspace(50.0, 800.0, 200)
    res = benchmark.pedantic(unbalance_response, args=(m, [Unbalance(40, 1e-3)], speeds),
                             kwargs={"method": "control"}, rounds=1, iterations=1)
    assert res.relative.shape == (200, 2, 2)


def test_unbalance_response_200_speeds_default_threads(benchmark):
    """The default route with whatever BLAS threading the environment gives (recorded, no target)."""
    m = bench_machine()
    speeds = np.linspace(50.0, 800.0, 200)
    res = benchmark.pedantic(unbalance_response, args=(m, [Unbalance(40, 1e-3)], speeds), rounds=1, iterations=1)
    assert res.relative.shape == (200, 2, 2)
