"""Variational equations along the integrator's steps with the Jacobian re-evaluated at the
midpoint stage: a second-order monodromy and parameter sensitivity for stiff problems, compiled.

Why not the integrator's own tangent alone. `tpjb.nonlinear.tangent` advances Z' = J Z + G over
each accepted ode23s step with the step's Jacobian J_n frozen, which makes the propagated tangent
first order in the step for a nonlinear problem. On the tilting-pad systems that first order is
large: J carries the pads' squeeze-film rates (|lambda| ~ 1e5-1e6 1/s) and varies by a few per
cent of itself around even a small orbit, so the frozen-J defect (h^2 / 2) J' Z per step is not
small. Measured on the Table-1 bearing at 1800 rpm under 250 lbf (253 steps per period, rtol
1e-5): the frozen-J monodromy differs from a converged finite-difference one by 0.25 in its
largest scaled entry (0.064 at rtol 1e-6, 0.024 at 1e-7: first order), enough to stop Newton.

What is propagated here. The same ode23s step applied to the variational equation, with the
stage's own Jacobian at the midpoint instead of the frozen one (the method applied to (1) as it
applies itself to the state, whose F1 = f(t + h/2, y_s) is evaluated at the midpoint):

    W  = I - h d J_n,                    d = 1 / (2 + sqrt 2),  J_n = J(t_n, y_n)
    K1 = W^-1 (J_n Z_n + G_0)
    K2 = W^-1 (J_s (Z_n + h K1 / 2) + G_1 - K1) + K1,     J_s = J(t_n + h/2, y_s)
    Z_{n+1} = Z_n + h K2,                                                           (1)

G_0, G_1 the explicit forcing df/dp at the step's start and midpoint stage (zero for the
state-transition columns). For the linear variational equation this is the ode23s W-method
(Shampine and Reichelt 1997, sec. 3: order 2 for any W), so the tangent is second order in the
step; W keeps the method's L-stability for the stiff pad modes (R(-inf) = 0), which a
trapezoidal update would lose. Cost per accepted step: one Jacobian at y_s (the state's step
costs one, too), one LU of W (n^3 / 3), two products and two multi-column solves.

How it plugs into the integrator (no edit of `integrate`): a problem kind of this module wraps
the driver's problem (`base`) and keeps its own tangent Z and scratch. Its `begin` hook calls the
base's and copies J_n and t_n; its `tangent_forcing` hook, which the loop calls after every
accepted step at (t_n, y_n) and then at (t_n + h/2, y_s), stores G_0 at the first call and, at
the second (h = 2 (t_s - t_n)), evaluates J_s and G_1 and advances Z by (1). The integrator's own
tangent is kept at one dummy column (only so that the loop calls the forcing hook), forced by
zero. `propagate(system, y0, duration, t0, columns, parameter, ...)` runs it. Both kinds are
served by the same hooks: the base's own hooks through the interface's stubs
(`tpjb.nonlinear.problem_interface`), J_s and df/dp of the base through `_stage_jacobian` and
`_dfdp` (numba overloads resolved on the kind at compile time).

Kinds (namedtuples: the class is the integrator's dispatch key):

    MachineVariationalProblem(base, z, jn, js, wm, piv, work, g0, g1, tn, forcing)
    BearingVariationalProblem(base, z, jn, js, wm, piv, work, g0, g1, tn, forcing, fvec)

z (n_y, n_t) the tangent, jn / js (n_y, n_y) J_n and J_s, wm (n_y, n_y) and piv the LU of W,
work (3, n_y, n_t) K1, Z_s, K2, g0 / g1 (n_y,) the parameter column's forcing at the two points
(the other columns are unforced), tn float64[1] the step's start time, forcing the parameter
scratch of `tpjb.nonlinear.parameter_forcing` (kind PARAM_NONE: no parameter column).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit
from numba.extending import overload

from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.nonlinear.integrate import ProblemHooks, Tolerance, lu_factor, register_problem
from tpjb.nonlinear.machine_derivatives import machine_jacobian
from tpjb.nonlinear.parameter_forcing import (PARAM_NONE, bearing_dfdp, bearing_forcing_scratch,
                                              machine_dfdp, machine_forcing_scratch)
from tpjb.nonlinear.problem_interface import (problem_begin, problem_contact, problem_record,
                                              problem_rhs, problem_step_stats)
from tpjb.nonlinear import problems as _problems  # noqa: F401  (registers the base kinds)
from tpjb.nonlinear.system import bearing_jacobian
from tpjb.nonlinear.tangent import lu_solve_columns, matmul_add

_D = 1.0 / (2.0 + math.sqrt(2.0))

MachineVariationalProblem = namedtuple("MachineVariationalProblem",
                                       "base z jn js wm piv work g0 g1 tn forcing")
BearingVariationalProblem = namedtuple("BearingVariationalProblem",
                                       "base z jn js wm piv work g0 g1 tn forcing fvec")


@njit(cache=True)
def midpoint_tangent_step(z, jn, js, wm, piv, h, g0, g1, forced, work):
    """Advance z (n_y, n_t) in place by (1) of the module docstring over a step h [s]; g0, g1
    (n_y,) the forcing of the last column (read when `forced`), work (3, n_y, n_t). wm is
    overwritten by the LU of W. Returns 1 when W is singular (z untouched), else 0."""
    ny = z.shape[0]
    nt = z.shape[1]
    for i in range(ny):
        for j in range(ny):
            wm[i, j] = -h * _D * jn[i, j]
        wm[i, i] += 1.0
    if lu_factor(wm, piv) != 0:
        return 1
    k1 = work[0]
    zs = work[1]
    k2 = work[2]
    last = nt - 1
    for i in range(ny):
        for c in range(nt):
            k1[i, c] = 0.0
        if forced:
            k1[i, last] = g0[i]
    matmul_add(k1, jn, z)
    lu_solve_columns(wm, piv, k1)
    for i in range(ny):
        for c in range(nt):
            zs[i, c] = z[i, c] + 0.5 * h * k1[i, c]
            k2[i, c] = -k1[i, c]
        if forced:
            k2[i, last] += g1[i]
    matmul_add(k2, js, zs)
    lu_solve_columns(wm, piv, k2)
    for i in range(ny):
        for c in range(nt):
            z[i, c] += h * (k2[i, c] + k1[i, c])
    return 0


@njit(cache=True)
def _copy(dst, src):
    for i in range(src.shape[0]):
        for j in range(src.shape[1]):
            dst[i, j] = src[i, j]


# ---- the hooks of both kinds ---------------------------------------------------------------------
def _stage_jacobian(p, t, y):
    """Stub (compiled code only): J_s of the base problem at (t, y) into p.js."""
    raise NotImplementedError("called from compiled code")


def _dfdp(p, t, y, out):
    """Stub (compiled code only): out (n_y,) = df/dp of the base problem at (t, y)."""
    raise NotImplementedError("called from compiled code")


@overload(_stage_jacobian)
def _ol_stage_jacobian(p, t, y):
    kind = getattr(p, "instance_class", None)
    if kind is MachineVariationalProblem:
        def machine(p, t, y):
            b = p.base
            machine_jacobian(t, y, p.js, b.rotor, b.supports, b.pad_off, b.blocks, b.works,
                             b.jac_scratch)
        return machine
    if kind is BearingVariationalProblem:
        def bearing(p, t, y):
            b = p.base
            bearing_jacobian(t, y, p.js, p.fvec, b.params, b.block, b.work, b.jac_scratch)
        return bearing


@overload(_dfdp)
def _ol_dfdp(p, t, y, out):
    kind = getattr(p, "instance_class", None)
    if kind is MachineVariationalProblem:
        return lambda p, t, y, out: machine_dfdp(p.base, p.forcing, t, y, out)
    if kind is BearingVariationalProblem:
        return lambda p, t, y, out: bearing_dfdp(p.base, p.forcing, t, y, out)


@njit(cache=True)
def _v_begin(p, t, y, jac, f0, dfdt, counters):
    ok = problem_begin(p.base, t, y, jac, f0, dfdt, counters)
    _copy(p.jn, jac)
    p.tn[0] = t
    return ok


@njit(cache=True)
def _v_rhs(p, t, y, dy):
    return problem_rhs(p.base, t, y, dy)


@njit(cache=True)
def _v_contact(p, counters):
    return problem_contact(p.base, counters)


@njit(cache=True)
def _v_step_stats(p, t, h, y):
    return problem_step_stats(p.base, t, h, y)


@njit(cache=True)
def _v_record(p, i, t, y):
    return problem_record(p.base, i, t, y)


@njit(cache=True)
def _v_forcing(p, t, y, G):
    """The tangent forcing hook (module docstring): G = 0; at a step's first call store G_0, at
    its second (the midpoint stage) evaluate J_s and G_1 and advance Z by (1) (NaN when W is
    singular)."""
    for i in range(G.shape[0]):
        for c in range(G.shape[1]):
            G[i, c] = 0.0
    forced = p.forcing.kind != PARAM_NONE
    if t == p.tn[0]:                       # first call of the step: (t_n, y_n)
        if forced:
            _dfdp(p, t, y, p.g0)
        return True
    h = 2.0 * (t - p.tn[0])
    _stage_jacobian(p, t, y)
    if forced:
        _dfdp(p, t, y, p.g1)
    if midpoint_tangent_step(p.z, p.jn, p.js, p.wm, p.piv, h, p.g0, p.g1, forced, p.work) != 0:
        for i in range(p.z.shape[0]):
            for c in range(p.z.shape[1]):
                p.z[i, c] = math.nan
    return True


_HOOKS = ProblemHooks(_v_begin, _v_rhs, _v_contact, _v_step_stats, _v_record, _v_forcing)
register_problem(MachineVariationalProblem, _HOOKS)
register_problem(BearingVariationalProblem, _HOOKS)


# ---- Python ------------------------------------------------------------------------------------
def propagate(system, y0, duration: float, z0, *, t0: float = 0.0, parameter: str | None = None,
              tolerance: Tolerance = Tolerance(), exponent: float = 2.0,
              reference_amount: float = 1.0):
    """Integrate a `system.BearingSystem` or `machine_system.MachineSystem` from (t0, y0) over
    `duration` [s] with the tangent Z (n_y, n_t) of the module docstring from Z(t0) = z0.

    parameter None: no column is forced; "speed" / "unbalance": the last column is forced by
    df/dp (`tpjb.nonlinear.parameter_forcing`; exponent: the bearing-only load law F_u = a
    Omega^k; reference_amount [kg m]: the machine's unbalance rows are scaled by a /
    reference_amount). Returns (y, Z, solver counters) like `runs.propagate`; SimulationError on
    a film contact, a NaN state or a non-finite tangent."""
    from tpjb.nonlinear import runs

    z0 = np.array(z0, dtype=float, order="C")
    ny = system.layout.size
    if z0.ndim != 2 or z0.shape[0] != ny or z0.shape[1] < 1 or not np.all(np.isfinite(z0)):
        raise InputError("z0", np.shape(z0), f"a finite matrix of shape ({ny}, n_t >= 1)")
    machine = hasattr(system, "blocks")
    holder = {}

    def wrap(base):
        nt = z0.shape[1]
        common = (z0.copy(), np.zeros((ny, ny)), np.zeros((ny, ny)), np.zeros((ny, ny)),
                  np.zeros(ny, dtype=np.int64), np.zeros((3, ny, nt)), np.zeros(ny),
                  np.zeros(ny), np.zeros(1))
        if machine:
            forcing = machine_forcing_scratch(base, parameter, reference_amount)
            prob = MachineVariationalProblem(base, *common, forcing)
        else:
            forcing = bearing_forcing_scratch(base, parameter, exponent)
            prob = BearingVariationalProblem(base, *common, forcing, np.zeros(ny))
        holder["problem"] = prob
        return prob

    y, _, solver = runs.propagate(system, y0, duration, t0=t0, tangent=np.zeros((ny, 1)),
                                  tolerance=tolerance, problem=wrap)
    Z = holder["problem"].z.copy()
    if not np.all(np.isfinite(Z)):
        raise SimulationError(f"non-finite tangent over [{t0:.6g}, {t0 + duration:.6g}] s (a "
                              "film contact in a Jacobian or forcing evaluation, or a singular "
                              "iteration matrix)")
    return y, Z, solver
