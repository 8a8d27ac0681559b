"""Per-part cost of a transient step (issue 20, item 1): a test-side helper, not package code.

The tests run with --import-mode=importlib, so a test loads this file by its path
(importlib.util.spec_from_file_location, as tests/test_golden.py loads tests/golden/golden_runs.py).

    unit_costs(integ, h, target_s=0.02, repeats=5) -> dict [s per call]
    counts(solver, n_records, problem, integrator) -> dict
    breakdown(units, result, integrator, problem, run_wall_s=None, revolutions=None) -> dict
    profile(integ, result, integrator, run_wall_s=None, ...) -> dict (JSON types)

Unit costs. `integ` is a built driver (`tpjb.nonlinear.runs.MachineIntegrator`,
`BearingIntegrator`, or anything with `.problem` of a registered kind, `.y` and `.counters`) at
a representative state (t = integ.counters[C_T], y = integ.y); each part is called N times in a
compiled loop (numba, through the problem-interface hook stubs, so the calls are the direct
kernel calls the step loop makes), the loop timed with time.perf_counter, N doubled until one
loop takes >= target_s, the least of `repeats` loops divided by N. The parts, with the calls the
step loop makes for them (`tpjb.nonlinear.integrate.rosenbrock`):

    rhs              problem_rhs(problem, t, y, dy)                            (both paths)
    jacobian         problem_begin (reference) / problem_begin_fast (fast): J, F0 (and its
                     evaluations: bearing-only 9 / 5 right-hand sides, machine 1), T = df/dt;
                     the fast path refreshes J within a call by problem_jacobian_fast (the
                     machine: J alone, without F0 and T; bearing-only: its begin_fast), timed
                     as jacobian_fast_refresh
    factor           reference: W = I - h d J (`ode23s_step._build_w`) and `lu_factor` of the
                     full W; fast: `kinematic_factor` (W_R built from J and factored, nr rows)
    kinematic_rows   fast: `kinematic_rows` (once after every Jacobian)
    solve            reference: `lu_solve` (full); fast: `kinematic_solve` (one right-hand
                     side, copied in before each solve: the copy is part of the unit)
    step_stats       problem_step_stats(problem, t, h, y)   (after an rhs at (t, y))
    record           problem_record(problem, 1, t, y)

Counts (from the run's solver metadata S = steps, R = rejected, E = rhs_evaluations,
J = jacobians and the result's records):

    exact     steps S, rejected R, attempts A = S + R, jacobians J, rhs_evaluations E,
              rhs_in_jacobian = J x (evaluations its begin counts: `problems`
              BEARING_JACOBIAN_EVALUATIONS(_STRUCTURED), 1 for the machine and the linear
              problem; the fast path's machine Jacobians count none: only the one at a call's
              start adds F0, one per chunk, left out), rhs_stages = E - rhs_in_jacobian (every other evaluation: the stages,
              the fast path's step-end and dense-output evaluations), step_stats = S,
              records = len(result.t) - 1 (record 0 is written in Python, outside the loop);
              reference path: factorisations = A (one W and LU per attempt);
    derived   solves = stages x A (reference 3, fast 4: ROS34PW2): an upper bound, exact when
              no attempt was cut short by a film contact in a stage (such an attempt solves
              fewer stages); fast path: factorisations <= A (W is refactored only when J is new
              or the step left the band [W_BAND_LO, W_BAND_HI] of its last factorisation, which
              the run does not count) and >= J: the breakdown uses the upper bound A and gives
              the lower bound J as factorisations_at_least (and "bounds": the LU part and the
              remainder at both ends, [J, A] factorisations); records_dense =
              rhs_stages - 3 A - S, the records interpolated inside a step (one evaluation each;
              exact with no contact-cut attempts), between 0 and records.

Breakdown (seconds of the run = count x unit cost): rhs = rhs_stages x rhs, jacobian = J x
jacobian, lu = factorisations x factor (+ J x kinematic_rows, fast), solves = solves x solve,
stats_records = S x step_stats + records x record, remainder = loop wall - those (the stage
vector arithmetic, the error norm, step control and the loop's bookkeeping; with the fast
path's upper bound on the factorisations it is a lower bound), and, when the run's own wall is
given, outside_loop = run wall - loop wall (Python between the loop's calls: chunks,
checkpoints, periodicity checks, result assembly). The unit costs are the least of several
loops, the run is timed once: on a machine whose cores are shared the run's wall carries the
contention and the remainder grows; unit costs timed under more contention than the run can
make it negative (so can the fast path's upper bound on the factorisations). The factorisation's
cost does not depend on h (dense elimination; only the zeros of J skip work), nor do the others. The loop wall is the result's
timing["wall_s"] (`runs.Integrator.advance`: the time inside `rosenbrock`). Reported as
fractions of the total wall and in microseconds per accepted step and per revolution.

Unit costs are taken at one state, the run at many: the breakdown is an estimate. Nothing here
is a timed assertion.
"""

from __future__ import annotations

import math
import time

import numpy as np
from numba import njit

from tpjb.nonlinear.integrate import C_T
from tpjb.nonlinear.linear_solve import (kinematic_factor, kinematic_rows, kinematic_solve,
                                         lu_factor, lu_solve)
from tpjb.nonlinear.ode23s_step import _D, _build_w
from tpjb.nonlinear.problem_interface import (problem_begin, problem_begin_fast,
                                              problem_jacobian_fast, problem_record,
                                              problem_rhs, problem_step_stats)
from tpjb.nonlinear.problems import (BEARING_JACOBIAN_EVALUATIONS,
                                     BEARING_JACOBIAN_EVALUATIONS_STRUCTURED, BearingProblem,
                                     MachineProblem)
from tpjb.nonlinear.tableaus import H_GAMMA, H_STAGES, TB_HEAD, packed

REFERENCE_STAGES = 3                       # ode23s: k1, k2, k3, one solve each
FAST_TABLEAU = packed("ROS34PW2")
FAST_STAGES = int(FAST_TABLEAU[TB_HEAD, H_STAGES])
FAST_GAMMA = float(FAST_TABLEAU[TB_HEAD, H_GAMMA])
PARTS = ("rhs", "jacobian", "lu", "solves", "stats_records", "remainder")


# ---- the compiled loops: part `part` called n times (a checksum keeps the calls observable);
# one loop per problem kind and one for the linear algebra, so that the hooks' kernels are linked
# and compiled once
PART_RHS, PART_BEGIN, PART_BEGIN_FAST, PART_STEP_STATS, PART_RECORD, PART_JAC_FAST = range(6)
LA_FULL_FACTOR, LA_FULL_SOLVE, LA_KIN_ROWS, LA_KIN_FACTOR, LA_KIN_SOLVE = range(5)


@njit
def _loop_problem(part, problem, t, h, y, dy, jac, f0, dfdt, counters, n):
    s = 0.0
    if part == PART_RHS:
        for _ in range(n):
            problem_rhs(problem, t, y, dy)
            s += dy[0]
    elif part == PART_BEGIN or part == PART_BEGIN_FAST or part == PART_JAC_FAST:
        for _ in range(n):      # the branch costs ~ns against a Jacobian's ~10-100 us
            if part == PART_BEGIN:
                problem_begin(problem, t, y, jac, f0, dfdt, counters)
            elif part == PART_BEGIN_FAST:
                problem_begin_fast(problem, t, y, jac, f0, dfdt, counters)
            else:
                problem_jacobian_fast(problem, t, y, jac, f0, dfdt, counters)
            s += jac[0, 0]
    elif part == PART_STEP_STATS:
        for _ in range(n):
            s += problem_step_stats(problem, t, h, y)
    elif part == PART_RECORD:
        for _ in range(n):
            s += problem_record(problem, 1, t, y)
    return s


@njit
def _copy(b0, b):
    for i in range(b.shape[0]):
        b[i] = b0[i]


@njit
def _loop_linalg(part, wmat, piv, jac, hg, kin, order, nr, rpos, b0, b, work, n):
    """hg: h d (the reference path's W) or h gamma (the fast path's)."""
    s = 0.0
    if part == LA_FULL_FACTOR:
        for _ in range(n):
            _build_w(wmat, jac, hg / _D)
            lu_factor(wmat, piv)
            s += wmat[0, 0]
    elif part == LA_FULL_SOLVE:
        for _ in range(n):
            _copy(b0, b)
            lu_solve(wmat, piv, b)
            s += b[0]
    elif part == LA_KIN_ROWS:
        for _ in range(n):
            s += kinematic_rows(jac, kin, order)
    elif part == LA_KIN_FACTOR:
        for _ in range(n):
            kinematic_factor(wmat, piv, jac, hg, kin, order, nr, rpos)
            s += wmat[0, 0]
    elif part == LA_KIN_SOLVE:
        for _ in range(n):
            _copy(b0, b)
            kinematic_solve(wmat, piv, kin, order, nr, hg, b, work)
            s += b[0]
    return s


def _per_call(loop, args, target_s: float, repeats: int) -> float:
    """Seconds per call of `loop(*args, n)` (module docstring: N doubled to >= target_s, the least
    of `repeats` loops)."""
    loop(*args, 1)                                   # compile and warm
    n = 1
    while True:
        w0 = time.perf_counter()
        loop(*args, n)
        dt = time.perf_counter() - w0
        if dt >= target_s or n >= 1 << 30:
            break
        n *= 2
    best = dt
    for _ in range(repeats - 1):
        w0 = time.perf_counter()
        loop(*args, n)
        best = min(best, time.perf_counter() - w0)
    return best / n


def unit_costs(integ, h: float, target_s: float = 0.02, repeats: int = 5) -> dict:
    """Seconds per call of every part (module docstring) at integ's state; h [s] the step of the
    factorisations and of the statistics. Also "n_y", "nr" (the reduced size of the fast
    path's W) and "t_s" (the state's time). Changes the problem's work, statistics and record 1."""
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"h = {h!r}: a finite step > 0 s")
    p = integ.problem
    t = float(integ.counters[C_T])
    y = np.array(integ.y, dtype=float)
    ny = y.size
    dy = np.empty(ny)
    jac, f0, dfdt = np.zeros((ny, ny)), np.empty(ny), np.empty(ny)
    cnt = np.zeros_like(integ.counters)
    wmat, piv = np.zeros((ny, ny)), np.zeros(ny, dtype=np.int64)
    kin, order = np.zeros(ny, dtype=np.int64), np.arange(ny, dtype=np.int64)
    rpos = np.zeros(ny, dtype=np.int64)
    b, work = np.empty(ny), np.empty(ny)

    def prob(part):
        return _per_call(_loop_problem, (part, p, t, h, y, dy, jac, f0, dfdt, cnt), target_s,
                         repeats)

    def la(part, hg, nr, b0):
        return _per_call(_loop_linalg, (part, wmat, piv, jac, hg, kin, order, nr, rpos, b0, b,
                                        work), target_s, repeats)

    out = {"t_s": t, "n_y": ny}
    out["rhs"] = prob(PART_RHS)
    out["jacobian_reference"] = prob(PART_BEGIN)            # J of the reference path in jac
    b0 = h * f0
    out["factor_reference"] = la(LA_FULL_FACTOR, h * _D, ny, b0)
    out["solve_reference"] = la(LA_FULL_SOLVE, h * _D, ny, b0)
    out["jacobian_fast_refresh"] = prob(PART_JAC_FAST)
    out["jacobian_fast"] = prob(PART_BEGIN_FAST)            # the fast path's J in jac
    out["kinematic_rows"] = la(LA_KIN_ROWS, 0.0, ny, b0)
    nr = int(kinematic_rows(jac, kin, order))
    out["nr"] = nr
    hg = h * FAST_GAMMA
    out["factor_fast"] = la(LA_KIN_FACTOR, hg, nr, b0)
    out["solve_fast"] = la(LA_KIN_SOLVE, hg, nr, b0)
    prob(PART_RHS)                          # the statistics read the evaluation at (t, y)
    out["step_stats"] = prob(PART_STEP_STATS)
    out["record"] = prob(PART_RECORD)
    return out


def _evaluations_per_jacobian(problem, integrator: str) -> float:
    """Right-hand-side evaluations a begin hook adds to the counters (module docstring)."""
    if isinstance(problem, BearingProblem):
        return (BEARING_JACOBIAN_EVALUATIONS if integrator == "reference"
                else BEARING_JACOBIAN_EVALUATIONS_STRUCTURED)
    return 0.0 if integrator == "fast" and isinstance(problem, MachineProblem) else 1.0


def counts(solver: dict, n_records: int, problem, integrator: str) -> dict:
    """The counts of a run (module docstring: exact and derived) from its solver metadata, its
    loop-written records and its problem kind."""
    if integrator not in ("reference", "fast"):
        raise ValueError(f"integrator = {integrator!r}: 'reference' or 'fast'")
    s, r = int(solver["steps"]), int(solver["rejected"])
    e, j = int(solver["rhs_evaluations"]), int(solver["jacobians"])
    a = s + r
    in_jac = int(round(j * _evaluations_per_jacobian(problem, integrator)))
    out = {"steps": s, "rejected": r, "attempts": a, "jacobians": j, "rhs_evaluations": e,
           "rhs_in_jacobian": in_jac, "rhs_stages": e - in_jac, "step_stats": s,
           "records": int(n_records)}
    if integrator == "reference":
        out["factorisations"] = a
        out["solves"] = REFERENCE_STAGES * a
    else:
        out["factorisations"] = a
        out["factorisations_at_least"] = j
        out["solves"] = FAST_STAGES * a
        out["records_dense"] = out["rhs_stages"] - (FAST_STAGES - 1) * a - s
    return out


def breakdown(units: dict, result, integrator: str, problem, run_wall_s: float | None = None,
              revolutions: int | None = None) -> dict:
    """The cost breakdown (module docstring) of `result` (a TransientResult or MachineResult of
    path `integrator`, of a problem of the kind of `problem`) from unit costs `units`
    (`unit_costs`): JSON types. revolutions: default the result's (rev_time rows of a machine
    run, metadata "revolutions" of an orbit)."""
    meta = result.metadata
    c = counts(meta["solver"], result.t.size - 1, problem, integrator)
    if revolutions is None:
        revolutions = (int(result.rev_time.shape[0]) if hasattr(result, "rev_time")
                       else int(meta["revolutions"]))
    path = "reference" if integrator == "reference" else "fast"
    sec = {"rhs": c["rhs_stages"] * units["rhs"],
           "jacobian": c["jacobians"] * units["jacobian_fast_refresh" if path == "fast"
                                             else "jacobian_reference"],
           "lu": c["factorisations"] * units[f"factor_{path}"],
           "solves": c["solves"] * units[f"solve_{path}"],
           "stats_records": c["step_stats"] * units["step_stats"] + c["records"] * units["record"]}
    if path == "fast":
        sec["lu"] += c["jacobians"] * units["kinematic_rows"]
    # the one uncounted number, the fast path's factorisations: the LU part and the remainder
    # between its bounds (reference path: exact, both bounds equal)
    lu_least = c.get("factorisations_at_least", c["factorisations"])
    lu_lo = sec["lu"] - (c["factorisations"] - lu_least) * units[f"factor_{path}"]
    loop_wall = float(result.timing["wall_s"])
    sec["remainder"] = loop_wall - sum(sec.values())
    bounds = {"lu_s": [lu_lo, sec["lu"]],
              "remainder_s": [sec["remainder"], sec["remainder"] + sec["lu"] - lu_lo]}
    total = loop_wall
    if run_wall_s is not None:
        sec["outside_loop"] = float(run_wall_s) - loop_wall
        total = float(run_wall_s)
    us = 1e6
    steps = max(c["steps"], 1)
    return {"integrator": integrator,
            "state": {k: units[k] for k in ("t_s", "n_y", "nr")},
            "unit_us": {k: v * us for k, v in units.items() if k not in ("t_s", "n_y", "nr")},
            "counts": c, "revolutions": revolutions, "loop_wall_s": loop_wall, "wall_s": total,
            "bounds": bounds,
            "parts_s": sec,
            "fraction": {k: v / total for k, v in sec.items()},
            "per_step_us": {k: v * us / steps for k, v in sec.items()},
            "per_revolution_us": {k: v * us / max(revolutions, 1) for k, v in sec.items()}}


def profile(integ, result, integrator: str, run_wall_s: float | None = None,
            target_s: float = 0.02, repeats: int = 5, revolutions: int | None = None) -> dict:
    """`breakdown` of `result` with unit costs measured at integ's state, h the run's mean step
    (simulated time / accepted steps)."""
    solver = result.metadata["solver"]
    t0 = float(result.t[0])
    h = (float(solver["t_end_s"]) - t0) / max(int(solver["steps"]), 1)
    return breakdown(unit_costs(integ, h, target_s, repeats), result, integrator, integ.problem,
                     run_wall_s, revolutions)
