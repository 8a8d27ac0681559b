"""The bearing-only and machine systems (and a linear test system) as problems of the integrator
(`integrate.rosenbrock`).

A problem is a namedtuple: its class is the problem kind (the integrator dispatches on it at
compile time, `integrate.register_problem`), its fields the packed arrays its hooks need.

    BearingProblem(params, block, work, jac_scratch, stats, records)
        params       sp float64[SP_SIZE] of `system.BearingSystem`
        block, work  the block tuples of `system.bearing_rhs` (`BearingBlock.kernel_args`,
                     `BearingBlock.kernel_work`)
        jac_scratch  (ytmp (n_y,), ftmp (n_y,), pscr (3, n_pads)) of `system.bearing_jacobian`
        stats        `step_stats.BearingStats`, records `step_stats.BearingRecords`

    MachineProblem(rotor, supports, pad_off, blocks, works, rhs_scratch, jac_scratch, stats,
                   records)
        rotor ... rhs_scratch   the packed arguments of `machine_system.machine_rhs`
        jac_scratch             the scratch of `machine_derivatives.machine_jacobian`
        stats        `step_stats.MachineStats`, records `step_stats.MachineRecords`

Hooks of each kind (the contract of `integrate`):

* begin: bearing-only, `system.bearing_jacobian` gives J and, as its base evaluation, F0 (9
  right-hand-side evaluations counted); a non-finite F0 is a contact, located at the last pad
  whose film reports h <= 0 in the Jacobian's last evaluation (C_FAIL_PAD = -1: NaN without a
  film contact). Machine: `machine_jacobian`, then F0 by one `machine_rhs` (1 evaluation counted:
  the Jacobian's block evaluations are not right-hand sides); a film contact in F0 is located at
  the first bearing/pad in contact, C_FAIL_PAD = 1000 b + k. Then T = df/dt.
* contact after a stage: the first pad (bearing-only: k; machine: 1000 b + k) whose film reports
  h <= 0, with its h_min (C_FAIL_HMIN); C_FAIL_PAD = -1 when no film reports one.
    LinearProblem(a, c, s, omega, amplitude, forced_column, t_rec, y_rec)
        y' = A y + p (c cos(omega t) + s sin(omega t)): a linear system with an exact solution
        (matrix exponentials), the integrator's and the tangent's test problem; its tangent
        forcing is the sensitivity to the amplitude p in column `forced_column` (-1: none)

* step statistics and records: `tpjb.nonlinear.step_stats`; the step-statistics hooks of both
  kinds return the asperity contact's damage flag (`step_stats.contact_step`: 1 when a pad's
  peak asperity pressure exceeds its bearing's flow pressure, which stops the run with
  RUN_DAMAGE; always 0 without a contact model).

Numba caches the compiled loop per problem kind with the integrator's source file
(`integrate.py`): after editing a hook here, delete the caches (`*.nbi`, `*.nbc`).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from tpjb.nonlinear.film import OUT_HMIN, OUT_STATUS
from tpjb.nonlinear.integrate import (C_FAIL_HMIN, C_FAIL_PAD, C_FEV, C_JAC, ProblemHooks,
                                      register_problem)
from tpjb.nonlinear.machine_derivatives import (jacobian_args, machine_jacobian,
                                               machine_time_derivative)
from tpjb.nonlinear.machine_system import machine_rhs
from tpjb.nonlinear.step_stats import (bearing_record, bearing_step_stats, machine_record,
                                       machine_step_stats)
from tpjb.nonlinear.system import (BLK_BP, PS_ROWS_STRUCTURED, SP_SPEED, W_OUT, W_PIVOT_F,
                                   bearing_jacobian, bearing_jacobian_structured, bearing_rhs,
                                   bearing_time_derivative)

BearingProblem = namedtuple("BearingProblem", "params block work jac_scratch stats records")
MachineProblem = namedtuple("MachineProblem", "rotor supports pad_off blocks works rhs_scratch "
                                              "jac_scratch stats records")
# machine contact location: C_FAIL_PAD = CONTACT_BEARING_STRIDE * bearing + pad
CONTACT_BEARING_STRIDE = 1000
# right-hand-side evaluations of one bearing-only Jacobian: 1 base + 4 journal + 4 pad columns;
# of the structured one (the fast path's): 1 base + 4 pad columns
BEARING_JACOBIAN_EVALUATIONS = 9.0
BEARING_JACOBIAN_EVALUATIONS_STRUCTURED = 5.0


@njit(cache=True)
def _contact_pad(out2, counters):
    """Note the first pad whose film thickness went <= 0 (counters C_FAIL_PAD, C_FAIL_HMIN)."""
    for k in range(out2.shape[0]):
        if out2[k, OUT_STATUS] == 1.0:
            counters[C_FAIL_PAD] = k
            counters[C_FAIL_HMIN] = out2[k, OUT_HMIN]
            return True
    return False


# ---- bearing-only system ----------------------------------------------------------------------
@njit(cache=True)
def _bearing_begin_with(p, t, y, jac, f0, dfdt, counters, structured):
    """begin of both paths (module docstring): J and F0 by `bearing_jacobian` (9 evaluations
    counted) or, `structured`, by `bearing_jacobian_structured` (5); a non-finite F0 is a contact
    at the last pad whose film reports h <= 0 (C_FAIL_PAD = -1: none); else T = df/dt."""
    if structured:
        bearing_jacobian_structured(t, y, jac, f0, p.params, p.block, p.work, p.jac_scratch)
        evaluations = BEARING_JACOBIAN_EVALUATIONS_STRUCTURED
    else:
        bearing_jacobian(t, y, jac, f0, p.params, p.block, p.work, p.jac_scratch)
        evaluations = BEARING_JACOBIAN_EVALUATIONS
    counters[C_JAC] += 1.0
    counters[C_FEV] += evaluations
    bad = False
    for i in range(y.shape[0]):
        if not math.isfinite(f0[i]):
            bad = True
    if bad:
        out2 = p.work[W_OUT]
        counters[C_FAIL_PAD] = -1.0
        for k in range(out2.shape[0]):
            if out2[k, OUT_STATUS] == 1.0:
                counters[C_FAIL_PAD] = k
                counters[C_FAIL_HMIN] = out2[k, OUT_HMIN]
        return False
    bearing_time_derivative(t, y, p.params, p.block[BLK_BP], dfdt)
    return True


@njit(cache=True)
def _bearing_begin(p, t, y, jac, f0, dfdt, counters):
    return _bearing_begin_with(p, t, y, jac, f0, dfdt, counters, False)


@njit(cache=True)
def _bearing_begin_fast(p, t, y, jac, f0, dfdt, counters):
    return _bearing_begin_with(p, t, y, jac, f0, dfdt, counters, True)


@njit(cache=True)
def _bearing_rhs(p, t, y, dy):
    return bearing_rhs(t, y, dy, p.params, p.block, p.work)


@njit(cache=True)
def _bearing_contact(p, counters):
    return _contact_pad(p.work[W_OUT], counters)


@njit(cache=True)
def _bearing_step_stats(p, t, h, y):
    return bearing_step_stats(t, h, y, p.stats, p.work[W_PIVOT_F], p.work[W_OUT],
                              p.params[SP_SPEED])


@njit(cache=True)
def _bearing_record(p, i, t, y):
    return bearing_record(i, t, y, p.records, p.work[W_PIVOT_F], p.work[W_OUT])


# ---- machine system ---------------------------------------------------------------------------
@njit(cache=True)
def _machine_contact_location(works, counters):
    """Note the first bearing/pad in film contact: counters[C_FAIL_PAD] = 1000 b + k (-1: none)."""
    for b in range(len(works)):
        if _contact_pad(works[b][W_OUT], counters):
            counters[C_FAIL_PAD] += CONTACT_BEARING_STRIDE * b
            return True
    counters[C_FAIL_PAD] = -1.0
    return True


@njit(cache=True)
def _machine_begin_with(p, t, y, jac, f0, dfdt, counters, structured):
    """begin of both paths (module docstring): J by `machine_jacobian` (`structured`: the fast
    path's), F0 by one `machine_rhs` (1 evaluation counted), a film contact in F0 located at the
    first bearing/pad in contact; else T = df/dt."""
    machine_jacobian(t, y, jac, p.rotor, p.supports, p.pad_off, p.blocks, p.works, p.jac_scratch,
                     structured)
    counters[C_JAC] += 1.0
    s0 = machine_rhs(t, y, f0, p.rotor, p.supports, p.pad_off, p.blocks, p.works, p.rhs_scratch)
    counters[C_FEV] += 1.0
    if s0 == 1:
        _machine_contact_location(p.works, counters)
        return False
    machine_time_derivative(t, y, p.rotor, dfdt)
    return True


@njit(cache=True)
def _machine_begin(p, t, y, jac, f0, dfdt, counters):
    return _machine_begin_with(p, t, y, jac, f0, dfdt, counters, False)


@njit(cache=True)
def _machine_begin_fast(p, t, y, jac, f0, dfdt, counters):
    return _machine_begin_with(p, t, y, jac, f0, dfdt, counters, True)


@njit(cache=True)
def _machine_jacobian_fast(p, t, y, jac, f0, dfdt, counters):
    """The fast path's J where f0 = f(t, y) is known (`problem_interface.problem_jacobian_fast`):
    `machine_jacobian(..., structured=True)` alone, without begin's F0 and T (one right-hand
    side and the unbalance's time derivative saved per Jacobian)."""
    machine_jacobian(t, y, jac, p.rotor, p.supports, p.pad_off, p.blocks, p.works, p.jac_scratch,
                     True)
    counters[C_JAC] += 1.0
    return True


@njit(cache=True)
def _machine_rhs(p, t, y, dy):
    return machine_rhs(t, y, dy, p.rotor, p.supports, p.pad_off, p.blocks, p.works, p.rhs_scratch)


@njit(cache=True)
def _machine_contact(p, counters):
    return _machine_contact_location(p.works, counters)


@njit(cache=True)
def _machine_step_stats(p, t, h, y):
    hmat, minv_s, c_s, k_s = p.supports
    fm, fs, journal = p.rhs_scratch
    return machine_step_stats(t, h, y, p.rotor, hmat, p.works, journal, p.stats)


@njit(cache=True)
def _machine_record(p, i, t, y):
    mp, omega, two_zeta_omega, gyro, grav, unb, phij = p.rotor
    return machine_record(i, t, y, mp, p.works, p.records)


# ---- a linear test problem with an exact solution -----------------------------------------------
LinearProblem = namedtuple("LinearProblem", "a c s omega amplitude forced_column t_rec y_rec")


@njit(cache=True)
def _linear_rhs(p, t, y, dy):
    cw = math.cos(p.omega * t)
    sw = math.sin(p.omega * t)
    n = y.shape[0]
    for i in range(n):
        v = p.amplitude * (p.c[i] * cw + p.s[i] * sw)
        for j in range(n):
            v += p.a[i, j] * y[j]
        dy[i] = v
    return 0


@njit(cache=True)
def _linear_begin(p, t, y, jac, f0, dfdt, counters):
    jac[:, :] = p.a
    _linear_rhs(p, t, y, f0)
    counters[C_JAC] += 1.0
    counters[C_FEV] += 1.0
    w = p.omega
    for i in range(y.shape[0]):
        dfdt[i] = p.amplitude * w * (-p.c[i] * math.sin(w * t) + p.s[i] * math.cos(w * t))
    return True


@njit(cache=True)
def _linear_contact(p, counters):
    return False


@njit(cache=True)
def _linear_step_stats(p, t, h, y):
    return 0


@njit(cache=True)
def _linear_record(p, i, t, y):
    if i >= p.t_rec.shape[0]:
        return False
    p.t_rec[i] = t
    p.y_rec[i, :] = y
    return True


@njit(cache=True)
def _linear_tangent_forcing(p, t, y, G):
    """d/dp of the right-hand side into column forced_column, zero elsewhere."""
    cw = math.cos(p.omega * t)
    sw = math.sin(p.omega * t)
    for i in range(G.shape[0]):
        for k in range(G.shape[1]):
            G[i, k] = (p.c[i] * cw + p.s[i] * sw) if k == p.forced_column else 0.0


def linear_problem(a, c, s, omega: float, amplitude: float, n_rec: int = 2,
                   forced_column: int = -1) -> LinearProblem:
    """The LinearProblem y' = A y + p (c cos(omega t) + s sin(omega t)), records buffers of
    n_rec rows."""
    a = np.ascontiguousarray(a, dtype=float)
    n = a.shape[0]
    return LinearProblem(a, np.asarray(c, dtype=float).reshape(n), np.asarray(s, dtype=float)
                         .reshape(n), float(omega), float(amplitude), int(forced_column),
                         np.zeros(n_rec), np.zeros((n_rec, n)))


register_problem(LinearProblem, ProblemHooks(_linear_begin, _linear_rhs, _linear_contact,
                                             _linear_step_stats, _linear_record,
                                             _linear_tangent_forcing))
register_problem(BearingProblem, ProblemHooks(_bearing_begin, _bearing_rhs, _bearing_contact,
                                              _bearing_step_stats, _bearing_record,
                                              begin_fast=_bearing_begin_fast))
register_problem(MachineProblem, ProblemHooks(_machine_begin, _machine_rhs, _machine_contact,
                                              _machine_step_stats, _machine_record,
                                              begin_fast=_machine_begin_fast,
                                              jacobian_fast=_machine_jacobian_fast))


# ---- building the problems (Python) -----------------------------------------------------------
def bearing_problem(system, stats, records) -> BearingProblem:
    """The BearingProblem of a `system.BearingSystem` with these statistics and record buffers."""
    sp, blk, wk = system.kernel_args()
    ny = system.layout.size
    scratch = (np.zeros(ny), np.zeros(ny),
               np.zeros((PS_ROWS_STRUCTURED, system.layout.n_pads)))
    return BearingProblem(sp, blk, wk, scratch, stats, records)


def machine_problem(system, stats, records) -> MachineProblem:
    """The MachineProblem of a `machine_system.MachineSystem` with these statistics and records."""
    rotor, supports, pad_off, blocks, works, rhs_scratch = system.kernel_args()
    jac_scratch = jacobian_args(system)[-1]
    return MachineProblem(rotor, supports, pad_off, blocks, works, rhs_scratch, jac_scratch,
                          stats, records)

