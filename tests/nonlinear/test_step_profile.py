"""The step profiler of the fast-path benchmark (tests/benchmarks/step_profile.py, issue 20
item 1): its count bookkeeping against the counters of real short runs of both integrator paths
(the Table-1 orbit, 2 revolutions from the static equilibrium), and the arithmetic of its
breakdown. No timing is asserted (the machine's cores are shared): only that every unit cost is
a positive finite time and that the parts account for the wall they are given, whatever it is.
"""

from __future__ import annotations

import importlib.util
import math
import os
import sys

import numpy as np
import pytest

from tpjb.nonlinear.integrate import C_FEV, C_JAC, N_COUNTERS
from tpjb.reference.units import LBF

REVOLUTIONS = 2
SAMPLES = 360


def _step_profile():
    """tests/benchmarks/step_profile.py (loaded by path: --import-mode=importlib)."""
    name = "step_profile"
    if name not in sys.modules:
        path = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                            "benchmarks", "step_profile.py")
        spec = importlib.util.spec_from_file_location(name, path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


@pytest.fixture(scope="module")
def table1():
    """(system, {path: result}, integrator at the reference run's last record, unit costs)."""
    from tpjb.nonlinear.runs import BearingIntegrator, run_orbit
    from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system

    sp = _step_profile()
    system = table1_system(2000 * LBF)
    y0, _ = static_equilibrium(system)
    runs = {path: run_orbit(system, y0, revolutions=REVOLUTIONS, min_revolutions=REVOLUTIONS,
                            periodic_tol=1e-300, samples_per_rev=SAMPLES, progress=False,
                            integrator=path)
            for path in ("reference", "fast")}
    ref = runs["reference"]
    integ = BearingIntegrator(system, ref.state[-1], t0=float(ref.t[-1]), max_revolutions=1)
    solver = ref.metadata["solver"]
    h = solver["t_end_s"] / solver["steps"]
    units = sp.unit_costs(integ, h, target_s=1e-4, repeats=1)
    return system, runs, integ, units


def test_the_jacobian_evaluation_counts_are_the_hooks_own(table1):
    """The evaluations the profiler charges to a Jacobian (problems.BEARING_JACOBIAN_EVALUATIONS
    and _STRUCTURED) are those the begin hooks add to the counters: one call of each hook,
    through the profiler's own loop, on fresh counters."""
    sp = _step_profile()
    _, _, integ, _ = table1
    p, y = integ.problem, integ.y.copy()
    ny = y.size
    for part, path in ((sp.PART_BEGIN, "reference"), (sp.PART_BEGIN_FAST, "fast")):
        cnt = np.zeros(N_COUNTERS)
        sp._loop_problem(part, p, integ.t, 1e-6, y, np.empty(ny), np.zeros((ny, ny)),
                         np.empty(ny), np.empty(ny), cnt, 1)
        assert cnt[C_JAC] == 1.0
        assert cnt[C_FEV] == sp._evaluations_per_jacobian(p, path), path


@pytest.mark.parametrize("path", ["reference", "fast"])
def test_counts_reproduce_the_run_counters(table1, path):
    """The derived counts against the run: the right-hand sides split into the Jacobians' and
    the stages' add up to the counter, with each attempt of the reference path making its two
    stage evaluations (no film contact on this orbit, so none is cut short) and one Jacobian
    per accepted step; the fast path's stage evaluations are 3 per attempt, 1 per accepted step
    (its end) and one per record inside a step, of which there are at most the records less
    the revolution ends (every `run_orbit` chunk ends on an output time, a step end); the records
    are the orbit's samples (independent: revolutions x samples per revolution); factorisations
    between the Jacobians and the attempts, solves = stages x attempts."""
    sp = _step_profile()
    _, runs, integ, _ = table1
    r = runs[path]
    solver = r.metadata["solver"]
    c = sp.counts(solver, r.t.size - 1, integ.problem, path)
    assert c["attempts"] == solver["steps"] + solver["rejected"]
    assert c["records"] == REVOLUTIONS * SAMPLES
    assert c["rhs_in_jacobian"] + c["rhs_stages"] == solver["rhs_evaluations"]
    if path == "reference":
        assert c["jacobians"] == c["steps"]
        assert c["rhs_stages"] == 2 * c["attempts"]
        assert c["factorisations"] == c["attempts"]
        assert c["solves"] == 3 * c["attempts"]
    else:
        assert c["rhs_stages"] == 3 * c["attempts"] + c["steps"] + c["records_dense"]
        assert 0 <= c["records_dense"] <= c["records"] - REVOLUTIONS
        assert c["factorisations_at_least"] == c["jacobians"] <= c["factorisations"]
        assert c["factorisations"] == c["attempts"]
        assert c["solves"] == 4 * c["attempts"]


@pytest.mark.parametrize("path", ["reference", "fast"])
def test_breakdown_accounts_for_the_wall(table1, path):
    """Every unit cost is a positive finite time; the parts (count x unit cost, the remainder
    and the time outside the loop) add up to the wall the breakdown is given, their fractions to
    1, and the per-step and per-revolution figures are the parts over the run's steps and
    revolutions; the Jacobian part is the Jacobians times the unit cost of this path's hook (the
    fast path's: its refresh within a call, `problem_jacobian_fast`); the
    LU part's bounds are one factorisation per attempt (the part itself) and, for the fast
    path, one per Jacobian, the remainder's the same interval shifted."""
    sp = _step_profile()
    _, runs, integ, units = table1
    r = runs[path]
    for k, v in units.items():
        if k not in ("t_s", "n_y", "nr"):
            assert math.isfinite(v) and v > 0.0, k
    assert 0 < units["nr"] < units["n_y"] == integ.y.size
    run_wall = 1.5 * r.timing["wall_s"]        # any wall >= the loop's: only the arithmetic
    b = sp.breakdown(units, r, path, integ.problem, run_wall_s=run_wall)
    parts = b["parts_s"]
    assert set(parts) == set(sp.PARTS) | {"outside_loop"}
    assert math.isclose(sum(parts.values()), run_wall, rel_tol=1e-12)
    assert math.isclose(parts["outside_loop"], run_wall - r.timing["wall_s"], rel_tol=1e-12)
    assert math.isclose(sum(b["fraction"].values()), 1.0, rel_tol=1e-12)
    assert b["revolutions"] == REVOLUTIONS == r.metadata["revolutions"]
    hook = "jacobian_fast_refresh" if path == "fast" else "jacobian_reference"
    assert math.isclose(parts["jacobian"], b["counts"]["jacobians"] * units[hook], rel_tol=1e-12)
    lo, hi = b["bounds"]["lu_s"]
    assert hi == parts["lu"] and lo <= hi and b["bounds"]["remainder_s"][0] == parts["remainder"]
    assert math.isclose(b["bounds"]["remainder_s"][1] - parts["remainder"], hi - lo,
                        rel_tol=1e-12, abs_tol=1e-15)
    if path == "reference":                    # one W and LU per attempt: exact
        assert lo == hi
    else:                                      # between one per Jacobian and one per attempt
        assert math.isclose(hi - lo, (b["counts"]["attempts"] - b["counts"]["jacobians"])
                            * units["factor_fast"], rel_tol=1e-12)
    for k, v in parts.items():
        assert math.isclose(b["per_step_us"][k] * b["counts"]["steps"], 1e6 * v, rel_tol=1e-12,
                            abs_tol=1e-9)
        assert math.isclose(b["per_revolution_us"][k] * REVOLUTIONS, 1e6 * v, rel_tol=1e-12,
                            abs_tol=1e-9)
