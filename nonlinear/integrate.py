"""Time integration of the transient: L-stable Rosenbrock methods with error control, compiled; two
paths through one step loop, the reference one (ode23s, the default, bit for bit as before) and
the fast one (selectable: `integrator="fast"`).

Why this method
---------------
The pad equations are stiff: at the Table-1 static equilibrium the Jacobian of the bearing-only
system has real eigenvalues down to about -5e5 1/s (pad inertia against squeeze-film damping, an
overdamped pair whose fast root is ~ -c_squeeze / M_pad), while the motion of interest has time
scales of 1e-4 .. 1e-2 s (synchronous whirl, pad tilt modes at ~1.3e3 rad/s). Under large rotating
loads the film thins and the squeeze damping grows like h^-3: the fast eigenvalues reach ~ -3e6 1/s
at 3000 lbf. An explicit method would be held to h < 2.8 / |lambda_max| (~1 us) everywhere by a
mode that carries no response. A linearly implicit, L-stable method removes that limit; the step
is then set by accuracy alone, through error control, which also shrinks the step automatically
through each pivot closure (impact) and separation, where the Hertz law f ~ a^{3/2} has an
unbounded second derivative.

The reference path (control[CTL_METHOD] = METHOD_REFERENCE; `integrator="reference"`), kept
exactly as it was so that its results stay bit for bit (tests/golden). Method (Shampine &
Reichelt, "The MATLAB ODE suite", SIAM J. Sci. Comput. 18 (1997) 1-22, sec. 3; the formula of
MATLAB's ode23s). With J = df/dy, T = df/dt at (t_n, y_n), d = 1/(2 + sqrt 2),
e32 = 6 + sqrt 2, W = I - h d J:

    F0 = f(t_n, y_n)
    k1 = W^-1 (F0 + h d T)
    F1 = f(t_n + h/2, y_n + h k1 / 2)
    k2 = W^-1 (F1 - k1) + k1
    y_{n+1} = y_n + h k2                                        (order 2, L-stable)
    F2 = f(t_n + h, y_{n+1})                                    (first evaluation of the next step)
    k3 = W^-1 (F2 - e32 (k2 - F1) - 2 (k1 - F0) + h d T)
    err = h (k1 - 2 k2 + k3) / 6                                (local error estimate, O(h^3))

Two right-hand-side evaluations, one Jacobian (bearing-only: `system.bearing_jacobian`, 9
evaluations using the pad/journal block structure; machine: `machine_derivatives.machine_jacobian`,
9 bearing-block evaluations per bearing) and one LU factorisation of W per step. Error norm
max_i |err_i| / (rtol * max(s_i, |y_i|, |y_{n+1,i}|)) with s_i the characteristic magnitude of
component i (clearance C_b for positions, C_b / (R + t) for tilts, times Omega for velocities);
accept when <= 1; h_new = h min(5, max(0.2, 0.8 err^{-1/3})). A step that meets a film contact
(h <= 0 at some station) in a stage is rejected and retried with h/4; if that drives the step
below h_min the run stops as a film contact, naming the pad. The step is cut to land
exactly on every output time (uniform recording) and on t_end. Halving the step at fixed error
control corresponds to rtol / 8 (err ~ h^3); the step-convergence study checks this.

The fast path (control[CTL_METHOD] = 1 + index into `tableaus.METHODS`; `integrator="fast"`):
* the method: ROS34PW2 (`tpjb.nonlinear.tableaus`), an L-stable Rosenbrock-W pair of order 3
  with an embedded order-2 estimate (err ~ h^3, so rtol / 8 still halves the step), stages and
  controller in `tpjb.nonlinear.tableau_step`. Being a W-method it keeps its order with any
  matrix in W = I - h gamma A: the Jacobian (`problem_begin_fast`: the structured 5-evaluation
  Jacobians `system.bearing_jacobian_structured`, `machine_derivatives.machine_jacobian(...,
  structured=True)`) is kept over up to control[CTL_JAC_AGE] accepted steps, and refreshed
  after a rejected step that used an older one and at the start of every call (so that a run
  resumed from a checkpoint steps exactly as the uninterrupted one); the LU of W is kept while
  the step stays within [W_BAND_LO, W_BAND_HI] of the step it was factored for;
* the solve of W: the kinematic reduction (`tpjb.nonlinear.linear_solve`): the position rows of
  J (eta' = eta_dot, q' = q_dot, xi' = xi_dot, ...) are eliminated exactly, the LU is of the
  velocities' half;
* step control: Gustafsson's predictive controller, no growth right after a rejection; a step
  rejected with a kept Jacobian and err <= STALE_RETRY_ERR (10) is tried again at the same size
  with a fresh Jacobian, not cut to h max(0.2, 0.9 err^(-1/3)): part of its error is the kept
  Jacobian's (a W-method's order holds for any matrix, its error constants do not), which the
  cut would pay for in smaller steps. Measured on the compressor startup (cap 1/25 revolution):
  82 613 steps + 27 304 rejected -> 71 404 + 31 216, RHS evaluations -7 %, the statistics'
  differences from a converged reference-path run within the same 3e-3 as before (README
  performance notes); above err 10 the cut is kept (a rejection that large is the step's own);
* no cuts at the output times: the step's last evaluation is at its end (t + h, y_{n+1}) (the
  statistics, the record at the step end and the next step's F0 come from it), and the records
  at output times inside the step are the cubic Hermite interpolant of (y, f) at its two ends
  (error O(h^4), the order of the local error), each evaluated there for its film outputs;
* accuracy: control[CTL_RTOL] is the driver's rtol times FAST_RTOL_FACTOR (`path_control`; 1:
  the same per-step target as the reference path). It is NOT the reference path's accuracy at
  the same rtol: on the Table-1 orbit (2000 lbf, 10 revolutions from the static equilibrium)
  the journal's largest error against a converged reference-path run (rtol / 512) is 1.7e-4 C
  for the fast path and 2.0e-5 C for the reference path at rtol 1e-4; the fast path reaches
  the reference path's 2e-5 C near rtol 1e-5 (with 4282 steps against the reference path's
  3977). The excess error enters in the steps right after a pivot closes (Hertz onset,
  f ~ a^{3/2}; README performance notes): halving the step cap does not reduce it. That is why
  the reference path stays the default (tests/nonlinear/test_fast_path.py
  checks the fast path's error bound; tests/benchmarks/test_fast_path_benchmark.py times both);
* the step cap of machine runs: FAST_MACHINE_CAP_FACTOR (4) times the tolerance's (1/100 ->
  1/25 of a revolution), with the per-revolution extrema refined between steps (`step_stats`,
  "Refined extrema"): the cap of 1/100 guarded the sampling of those extrema; at 1/25 the error
  control sets the step (the compressor startup takes the same steps with a cap of 1/10).
  Measured on that startup against a converged reference-path run (README performance notes;
  with the same-size retry below): records 1.5e-4 C (reference path 2.4e-4 C), per-revolution
  largest radius 1.3e-3 C (6.4e-4 C), peak pivot loads 2.6e-3 of the largest (9.5e-4), least
  film 2.8e-3 C (7.7e-4 C), the largest differences in the start transient's first 20
  revolutions (after them 8.0e-4 C and 6.5e-4 C for radius and film); a run's steps depend
  on the ends of its calls (a fresh Jacobian and no controller memory at each call; a call's
  end cuts a step): a resumed run equals the uninterrupted one through the same chunk ends;
* a record that does not fit its buffer stops the run after the step that contained its time
  (RUN_BUFFER_FULL; the reference path stops on that time).

Problem interface (the method written once, the problem passed in)
-----------------------------------------------------------------
`rosenbrock(problem, y, t_end, control, scale, counters, linalg)` holds the step loop of both
paths: stages, error control, step clipping, the contact retry with h/4, rejection, the
bookkeeping of counters, the calls of the recording hooks and the tangent (`tpjb.nonlinear.
tangent`). Everything that depends on the system is the *problem*: a namedtuple whose class names
the problem kind and whose fields carry its packed arrays. The loop reaches the problem only
through five hooks and an optional sixth,

    problem_begin(problem, t, y, jac, f0, dfdt, counters) -> bool
        J = df/dy into jac, F0 = f(t, y) into f0, T = df/dt into dfdt at a step start, adding its
        evaluation counts to counters[C_JAC], counters[C_FEV]; False (a film contact or a
        non-finite F0, located in counters[C_FAIL_PAD], counters[C_FAIL_HMIN]) stops the run;
    problem_rhs(problem, t, y, dy) -> film status (1: contact, dy NaN);
    problem_contact(problem, counters) -> bool: locate the contact a stage just met;
    problem_step_stats(problem, t, h, y) -> int: per-step statistics after an accepted step
        ending at (t, y) (the last stage evaluation was made there); 0 goes on, any other value
        stops the run right after this step (its record, if it lands on an output time, is
        written first) with RUN_DAMAGE, y and counters holding the accepted state (a problem's
        damage limit: the problem keeps what it needs to say why);
    problem_record(problem, i, t, y) -> bool: record i at an output time (False: buffer full),
    problem_tangent_forcing(problem, t, y, G) (optional): the explicit forcing G float64[n_y, n_t]
        of the tangent columns at (t, y) (`tpjb.nonlinear.tangent`: e.g. df/dp for a parameter
        sensitivity), called only when the tangent is on, after the step's statistics and
        record (it may overwrite the problem's work arrays); a kind without it has G = 0,
    problem_begin_fast(problem, t, y, jac, f0, dfdt, counters) (optional): `problem_begin` for
        the fast path, whose W-method needs an accurate approximation of J only (a kind
        without it: its begin),
    problem_jacobian_fast(problem, t, y, jac, f0, dfdt, counters) (optional): J alone, for a
        W-method's Jacobian refreshed within a call, where f0 already holds f(t, y) (a kind
        without it: its begin_fast; the machine's skips begin's F0 and T),

and `register_problem(cls, ProblemHooks(...))` maps a namedtuple class to its compiled hooks
(`tpjb.nonlinear.problem_interface`; `tpjb.nonlinear.problems` registers the bearing-only,
machine and linear test problems). Dispatch is by
the type of `problem`, at compile time (numba overloads of the hook stubs): each kind gets its own
compiled loop, with direct calls to its kernels. The compiled loop is cacheable (cache=True)
because its cache key is the problem's namedtuple type, a module-level class. Passing the kernels
themselves as first-class function arguments would not be: numba keys such a specialisation by
the dispatcher objects, which are new in every process, so every new process recompiled the loop
(measured with numba 0.68: a cache miss and a new cache file per run). A problem class used with
the cached `rosenbrock` must be importable by every process that loads the cache (a module-level
class of tpjb); others (tests, experiments) use `rosenbrock_uncached`, the same loop compiled
without the cache.

Packing
-------
    control   float64[CTL_SIZE]: CTL_RTOL relative error target, CTL_H_MAX / CTL_H_MIN step bounds
              [s], CTL_DT_OUT recording interval [s], CTL_T_ORIGIN [s] (output times are
              t_origin + k dt_out, k = counters[C_TOUT], an integer index so they do not drift),
              CTL_TINY [s] the coincidence tolerance of times (a time within tiny of an output
              time or of t_end is on it); CTL_H_REV (0: off) with the speed profile CTL_W0 [rad/s],
              CTL_ALPHA [rad/s^2], CTL_W1 [rad/s] (Omega_0 + alpha t, held at Omega_1): the step
              is also limited to CTL_H_REV revolutions at the speed of its start,
              h <= CTL_H_REV 2 pi / |Omega(t)| (`_step_cap`): on a speed ramp a fixed cap set by
              the top speed would spend several times the steps a revolution needs at the
              bottom of the ramp; CTL_METHOD the path, CTL_JAC_AGE the fast path's Jacobian
              age (`path_control` fills both)
    scale     float64[n_y]: the characteristic magnitudes s_i of the error norm
    counters  float64[N_COUNTERS] (C_*): time, step to try, counts, failure location, the next
              output index and records filled; the loop's whole state between calls
    linalg    (jac (n_y, n_y), wmat (n_y, n_y), piv int64[n_y], vec (N_VEC, n_y), tangent
              (n_y, n_t)): the Jacobian, the iteration matrix and its LU, the stage vectors (rows
              V_*), and the tangent matrix Z advanced in place after every accepted step
              (`tpjb.nonlinear.tangent`; n_t = 0: off, nothing computed)

Compiled API: ``rosenbrock`` (and ``rosenbrock_uncached``), ``_step_cap``, ``_clip_step``; re-exported
here: ``lu_factor``, ``lu_solve`` (`linear_solve`) and the reference step helpers (`_build_w`,
`_stage_k1`, `_stage_k2`, `_stage_k3`, `_error_norm`, `_next_step`, `_retry_step`:
`ode23s_step`). Python: ``Tolerance``, ``state_scales(system)``, ``register_problem``,
``ProblemHooks``, ``INTEGRATORS``, ``check_integrator``, ``path_control``. The per-step statistics
index names (P_*, J_*, MJ_*) live in `tpjb.nonlinear.step_stats` and are re-exported here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.linear_solve import lu_factor, lu_solve  # noqa: F401  (importable from here)
from tpjb.nonlinear.machine_system import speed_at
from tpjb.nonlinear.ode23s_step import (_D, _E32, _build_w, _error_norm,  # noqa: F401
                                        _next_step, _retry_step, _stage_k1, _stage_k2, _stage_k3)
from tpjb.nonlinear.problem_interface import (ProblemHooks, problem_begin,  # noqa: F401
                                              problem_begin_fast, problem_jacobian_fast,
                                              problem_contact, problem_record, problem_rhs,
                                              problem_step_stats, problem_tangent_forcing,
                                              register_problem)
from tpjb.nonlinear.linear_solve import kinematic_factor, kinematic_rows
from tpjb.nonlinear.tableau_step import (accepted_step, error_exponent, hermite, rejected_step,
                                         stage_combine, stage_solve, stage_state,
                                         tableau_error_norm, tangent_combine, tangent_stage)
from tpjb.nonlinear.tableaus import H_GAMMA, H_STAGES, H_W, S_MAX, TB_ALPHA, TB_HEAD, all_packed
from tpjb.nonlinear.tangent import reference_tangent_step
from tpjb.nonlinear.step_stats import (  # noqa: F401  (index names, importable from here too)
    J_RMAX, J_XMAX, J_XMIN, J_YMAX, J_YMIN, MJ_FXMAX, MJ_FXMIN, MJ_FYMAX, MJ_FYMIN, MJ_RMAX,
    MJ_XMAX, MJ_XMIN, MJ_YMAX, MJ_YMIN, N_J, N_MJ, N_PAD_STATS, P_HMIN, P_IMPACTS, P_MAX, P_MIN,
    P_SPIKE, P_SPIKE_EXCESS, P_UNLOADED, pad_episode as _pad_episode)

# rosenbrock return codes
RUN_DONE, RUN_CONTACT, RUN_STEP_UNDERFLOW, RUN_BUFFER_FULL, RUN_SINGULAR, RUN_DAMAGE = range(6)
RUN_MESSAGES = {RUN_DONE: "reached the end time", RUN_CONTACT: "film thickness <= 0 or NaN state",
                RUN_STEP_UNDERFLOW: "step size fell below h_min",
                RUN_BUFFER_FULL: "record buffer full", RUN_SINGULAR: "singular iteration matrix",
                RUN_DAMAGE: "damage limit reached"}
# counters (float64 array) entries
C_T, C_H, C_STEPS, C_REJECT, C_FEV, C_JAC, C_NREC, C_FAIL_PAD, C_FAIL_HMIN, C_TOUT = range(10)
N_COUNTERS = 10
# control (float64 array) entries; CTL_W0, CTL_ALPHA, CTL_W1 in the order of the machine's speed
# profile (machine_system.MP_OMEGA0, MP_ALPHA, MP_OMEGA1 = 0, 1, 2), read by `speed_at`
CTL_RTOL, CTL_H_MAX, CTL_H_MIN, CTL_DT_OUT, CTL_T_ORIGIN, CTL_TINY, CTL_H_REV, CTL_W0, CTL_ALPHA, \
    CTL_W1, CTL_METHOD, CTL_JAC_AGE = range(12)
CTL_SIZE = 12
# CTL_METHOD: METHOD_REFERENCE (ode23s, the reference path), or 1 + the index of a fast-path
# tableau in tableaus.METHODS
METHOD_REFERENCE = 0
_TABLEAUS = all_packed()
# the fast path refactors W = I - h gamma J only when J is new or a W-method's step left this
# band around the step of its last factorisation (a W-method keeps its order for any matrix)
W_BAND_LO, W_BAND_HI = 0.8, 1.25
# a W-method's step rejected with a kept (older) Jacobian and err <= STALE_RETRY_ERR is tried
# again at the same size with a fresh Jacobian (module docstring, "The fast path")
STALE_RETRY_ERR = 10.0
# rows of the stage vectors vec (N_VEC, n_y); V_Y0 keeps the step's start state for the tangent
V_F0, V_F1, V_F2, V_K1, V_K2, V_K3, V_YN, V_YS, V_T, V_Y0 = range(10)
N_VEC = 10
# tangent work of the reference path (TW_SIZE, n_y, n_t): three scratch matrices, then the
# forcing at the two stage points; the fast path's: S_MAX + 3 (its stages, two scratch, forcing)
TW_SCRATCH, TW_G0, TW_G1 = 0, 3, 4
TW_SIZE = 5


# ------------------------------------------------------------------------------------------------
# one Rosenbrock step: the helpers of the loop
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def _step_cap(control, t):
    """Largest step [s] from t: CTL_H_MAX, and with CTL_H_REV > 0 at most CTL_H_REV revolutions
    at the speed of the step's start, CTL_H_REV 2 pi / |Omega(t)| (speed profile in control)."""
    cap = control[CTL_H_MAX]
    if control[CTL_H_REV] > 0.0:
        w = abs(speed_at(t, control[CTL_W0:CTL_W1 + 1])[0])
        if w > 0.0:
            cap = min(cap, control[CTL_H_REV] * 2.0 * math.pi / w)
    return cap


@njit(cache=True)
def _clip_step(t, hp, h_max, t_out, t_end, tiny):
    """The step to take from t [s]: the proposal hp limited to h_max, then cut to land exactly on
    the next output time t_out and on t_end (tiny [s]: the coincidence tolerance).
    Returns (hp, h, clipped): the limited proposal, the step taken, whether it was cut."""
    hp = min(hp, h_max)
    h = hp
    clipped = False
    if t + h >= t_out - tiny:
        h = t_out - t
        clipped = True
    if t + h >= t_end - tiny:
        h = t_end - t
        clipped = True
    return hp, h, clipped


@njit(cache=True)
def _load_state(counters, t_origin, dt_out):
    """Loop state from counters: (t [s], hp [s] step to try, k_out output index, t_out =
    t_origin + k_out dt_out [s] next output time, nrec records filled)."""
    k_out = counters[C_TOUT]
    return counters[C_T], counters[C_H], k_out, t_origin + k_out * dt_out, int(counters[C_NREC])


@njit(cache=True)
def _store_state(counters, t, hp, k_out, nrec):
    """Write the loop state back to counters (C_T, C_H, C_TOUT, C_NREC) on return."""
    counters[C_T] = t
    counters[C_H] = hp
    counters[C_TOUT] = k_out
    counters[C_NREC] = nrec


# ------------------------------------------------------------------------------------------------
# the step loop, written once
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def rosenbrock(problem, y, t_end, control, scale, counters, linalg):
    """Integrate `problem` from (counters[C_T], y) to t_end [s]; y is updated in place.

    control (CTL_*), scale, counters (C_*, C_H holds the step to try and is updated), linalg =
    (jac, wmat, piv, vec, tangent) as in the module docstring (the tangent advanced in place);
    the problem's hooks evaluate, record and keep its statistics (a record at the start time is
    the caller's job). Returns a RUN_* code;
    on RUN_CONTACT, counters[C_FAIL_PAD] / counters[C_FAIL_HMIN] locate the contact as the
    problem's hooks report it, y and counters[C_T] are the last accepted state; on RUN_DAMAGE
    (the step-statistics hook asked to stop) they are the state of the step that asked.
    """
    rtol = control[CTL_RTOL]
    h_min = control[CTL_H_MIN]
    dt_out = control[CTL_DT_OUT]
    t_origin = control[CTL_T_ORIGIN]
    tiny = control[CTL_TINY]
    method = int(control[CTL_METHOD])
    jac, wmat, piv, vec, tangent = linalg
    t, hp, k_out, t_out, nrec = _load_state(counters, t_origin, dt_out)
    F0, F1, F2 = vec[V_F0], vec[V_F1], vec[V_F2]
    k1, k2, k3 = vec[V_K1], vec[V_K2], vec[V_K3]
    yn, ys, T, y0 = vec[V_YN], vec[V_YS], vec[V_T], vec[V_Y0]
    n = y.shape[0]
    n_t = tangent.shape[1]
    code = RUN_DONE
    contact = False
    if method == METHOD_REFERENCE:
        tw = np.empty((TW_SIZE, n, n_t))
        while t < t_end - tiny:
            # Jacobian, F0 = f(t, y) and T = df/dt at the step start
            if not problem_begin(problem, t, y, jac, F0, T, counters):
                code = RUN_CONTACT
                break
            accepted = False
            while not accepted:
                # hp: the step error control proposes; h: the step taken (cut to outputs, t_end)
                hp, h, clipped = _clip_step(t, hp, _step_cap(control, t), t_out, t_end, tiny)
                if hp < h_min:
                    # a step driven to h_min by film contacts in its stages is a contact failure
                    code = RUN_CONTACT if contact else RUN_STEP_UNDERFLOW
                    break
                _build_w(wmat, jac, h)
                if lu_factor(wmat, piv) != 0:
                    code = RUN_SINGULAR
                    break
                _stage_k1(wmat, piv, y, F0, T, h, k1, ys)
                s1 = problem_rhs(problem, t + 0.5 * h, ys, F1)
                counters[C_FEV] += 1.0
                if s1 == 1:
                    hp = 0.25 * h
                    counters[C_REJECT] += 1.0
                    contact = problem_contact(problem, counters)
                    continue
                _stage_k2(wmat, piv, y, F1, k1, h, k2, yn)
                s2 = problem_rhs(problem, t + h, yn, F2)
                counters[C_FEV] += 1.0
                if s2 == 1:
                    hp = 0.25 * h
                    counters[C_REJECT] += 1.0
                    contact = problem_contact(problem, counters)
                    continue
                _stage_k3(wmat, piv, F0, F1, F2, k1, k2, T, h, k3)
                err = _error_norm(k1, k2, k3, y, yn, scale, rtol, h)
                if err <= 1.0:
                    accepted = True
                    contact = False
                    t_start = t
                    if n_t > 0:
                        y0[:] = y
                    t = t + h
                    y[:] = yn
                    counters[C_STEPS] += 1.0
                    # the last evaluation was at (t, y): statistics and records from it
                    stop = problem_step_stats(problem, t, h, y)
                    recorded = True
                    if abs(t - t_out) <= tiny:
                        recorded = problem_record(problem, nrec, t, y)
                        if recorded:
                            nrec += 1
                            k_out += 1.0
                            t_out = t_origin + k_out * dt_out
                    if n_t > 0:
                        # after the statistics and the record: the forcing may reuse the work
                        # arrays
                        forced = problem_tangent_forcing(problem, t_start, y0, tw[TW_G0])
                        if forced:
                            problem_tangent_forcing(problem, t_start + 0.5 * h, ys, tw[TW_G1])
                        reference_tangent_step(tangent, jac, wmat, piv, h, tw[TW_G0], tw[TW_G1],
                                               forced, tw[TW_SCRATCH:TW_SCRATCH + 3])
                    if not recorded:
                        code = RUN_BUFFER_FULL
                        break
                    hp = _next_step(h, hp, err, clipped)
                    if stop != 0:
                        code = RUN_DAMAGE
                        break
                else:
                    counters[C_REJECT] += 1.0
                    hp = _retry_step(h, err)
            if code != RUN_DONE:
                break
        _store_state(counters, t, hp, k_out, nrec)
        return code
    # ---- the fast path: a tableau (`tableau_step`), J kept over up to CTL_JAC_AGE accepted
    # steps by a W-method, the kinematically reduced solve of W; the step's last evaluation is
    # at its end (t + h, y_{n+1}) and is the next step's F0
    tab = _TABLEAUS[method - 1]
    inv_q = error_exponent(tab)
    gam = tab[TB_HEAD, H_GAMMA]
    n_st = int(tab[TB_HEAD, H_STAGES])
    # the tangent needs the J of every step (its error is that of J along the step)
    age_max = control[CTL_JAC_AGE] if tab[TB_HEAD, H_W] != 0.0 and n_t == 0 else 1.0
    kst = np.empty((S_MAX, n))
    kin = np.empty(n, dtype=np.int64)
    order = np.empty(n, dtype=np.int64)
    rpos = np.empty(n, dtype=np.int64)
    work = k1
    errv = k3
    fs = F1
    fn = F2
    ttw = np.empty((S_MAX + 3, n, n_t))
    need_jac = True           # every call starts from a fresh J: a resumed run steps the same
    call_start = True
    age = 0.0
    nr = n
    h_prev = 0.0              # the predictive controller's memory (this call's accepted steps)
    err_prev = 0.0
    rejected = False
    f_start = k2
    w_method = tab[TB_HEAD, H_W] != 0.0
    h_w = 0.0                 # the step of the current factorisation of W (0: none)
    while t < t_end - tiny:
        if need_jac:
            # at a call's start J, F0 and T; later F0 is the last step's end evaluation and a
            # W-method needs J alone (`problem_jacobian_fast`)
            if call_start or not w_method:
                ok = problem_begin_fast(problem, t, y, jac, F0, T, counters)
            else:
                ok = problem_jacobian_fast(problem, t, y, jac, F0, T, counters)
            call_start = False
            if not ok:
                code = RUN_CONTACT
                break
            nr = kinematic_rows(jac, kin, order)
            need_jac = False
            age = 0.0
            h_w = 0.0
        # not cut to the output times (records by dense output), only to t_end
        hp, h, clipped = _clip_step(t, hp, _step_cap(control, t), t_end, t_end, tiny)
        if hp < h_min:
            code = RUN_CONTACT if contact else RUN_STEP_UNDERFLOW
            break
        # W = I - h gamma J factored anew unless a W-method's last factorisation is within the
        # reuse band (a W-method keeps its order for W = I - h gamma A with any A)
        if not (h_w > 0.0 and (h == h_w or (w_method and W_BAND_LO * h_w <= h <= W_BAND_HI * h_w))):
            if kinematic_factor(wmat, piv, jac, h * gam, kin, order, nr, rpos) != 0:
                code = RUN_SINGULAR
                break
            h_w = h
        hg_w = h_w * gam
        void = False
        err = math.inf
        for i in range(n_st):
            if i == 0:
                stage_solve(0, tab, h, hg_w, F0, T, kst, wmat, piv, kin, order, nr, work)
            else:
                stage_state(i, tab, y, kst, ys)
                st = problem_rhs(problem, t + tab[TB_ALPHA, i] * h, ys, fs)
                counters[C_FEV] += 1.0
                if st == 1:
                    void = True
                    break
                stage_solve(i, tab, h, hg_w, fs, T, kst, wmat, piv, kin, order, nr, work)
        if not void:
            stage_combine(tab, y, kst, yn, errv)
            err = tableau_error_norm(errv, y, yn, scale, rtol)
            if err <= 1.0:
                # the step's end evaluation: statistics, records and the next F0 from it
                st = problem_rhs(problem, t + h, yn, fn)
                counters[C_FEV] += 1.0
                if st == 1 or not _finite(fn):
                    void = True
        if void:
            # a film contact (or NaN) in a stage or at the end: retry with h / 4
            hp = 0.25 * h
            counters[C_REJECT] += 1.0
            contact = problem_contact(problem, counters)
            need_jac = age > 0.0
            h_prev = 0.0
            rejected = True
            continue
        if err > 1.0:
            counters[C_REJECT] += 1.0
            # with a kept Jacobian and a moderate error, the same step again with a fresh one
            hp = h if age > 0.0 and err <= STALE_RETRY_ERR else rejected_step(h, err, inv_q)
            need_jac = age > 0.0
            h_prev = 0.0
            rejected = True
            continue
        contact = False
        t_start = t
        y0[:] = y
        f_start[:] = F0
        t = t + h
        y[:] = yn
        F0[:] = fn
        counters[C_STEPS] += 1.0
        age += 1.0
        stop = problem_step_stats(problem, t, h, y)
        # records of the output times in (t_start, t]: the one at the step end (within tiny)
        # from its evaluation, first; those inside by the step's dense output (cubic Hermite
        # of y, f at both ends), each evaluated there (after the statistics: they reuse the
        # work arrays)
        n_in = 0
        while t_origin + (k_out + n_in) * dt_out < t - tiny:
            n_in += 1
        at_end = abs(t_origin + (k_out + n_in) * dt_out - t) <= tiny
        recorded = True
        written = n_in
        if at_end:
            if problem_record(problem, nrec + n_in, t, y):
                written += 1
            else:
                recorded = False
        for j in range(n_in):
            tk = t_origin + (k_out + j) * dt_out
            hermite(tk, t_start, h, y0, f_start, y, F0, ys)
            problem_rhs(problem, tk, ys, fs)
            counters[C_FEV] += 1.0
            if not problem_record(problem, nrec + j, tk, ys):
                recorded = False
                written = j
                break
        nrec += written
        k_out += written
        t_out = t_origin + k_out * dt_out
        if n_t > 0:
            for i in range(n_st):
                stage_state(i, tab, y0, kst, ys)
                gf = ttw[S_MAX + 2]
                forced = problem_tangent_forcing(problem, t_start + tab[TB_ALPHA, i] * h, ys, gf)
                tangent_stage(i, tab, h, hg_w, tangent, jac, gf, forced, ttw[:S_MAX + 2], wmat,
                              piv, kin, order, nr)
            tangent_combine(tab, tangent, ttw[:S_MAX + 2])
        if not recorded:
            code = RUN_BUFFER_FULL
            break
        hp_new = accepted_step(h, hp, err, clipped, h_prev, err_prev, inv_q)
        if rejected:               # no growth right after a rejection
            hp_new = min(hp_new, max(h, hp) if clipped else h)
        if not clipped:
            h_prev = h
            err_prev = err
        hp = hp_new
        rejected = False
        if age >= age_max:
            need_jac = True
        if stop != 0:
            code = RUN_DAMAGE
            break
    _store_state(counters, t, hp, k_out, nrec)
    return code


@njit(cache=True)
def _finite(v):
    """True when every entry of v is finite."""
    for i in range(v.shape[0]):
        if not math.isfinite(v[i]):
            return False
    return True


# The same loop without the on-disk cache, for problem kinds defined outside tpjb (tests,
# experiments): numba keeps every cached specialisation of `rosenbrock` in one index file that a
# process unpickles whole, so a problem class another process cannot import (a test module) would
# make loading the cache fail there for every problem kind.
rosenbrock_uncached = njit(rosenbrock.py_func)


# ------------------------------------------------------------------------------------------------
# Python helpers
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tolerance:
    """Error control of `rosenbrock`.

    rtol: relative local-error target per step (of max(s_i, |y_i|)); h_max_fraction: largest step
    as a fraction of the revolution period (on a speed ramp: of the revolution at the step's
    start, `_step_cap`); h_min [s]: smallest step before the run is declared
    failed; h_first [s]: first trial step.
    """

    rtol: float = 1e-4
    h_max_fraction: float = 1.0 / 200.0
    h_min: float = 1e-13
    h_first: float = 1e-7

    def __post_init__(self):
        if not (math.isfinite(self.rtol) and 1e-12 <= self.rtol <= 0.1):
            raise InputError("rtol", self.rtol, "1e-12 <= rtol <= 0.1")
        if not (0 < self.h_max_fraction <= 0.25):
            raise InputError("h_max_fraction", self.h_max_fraction, "0 < fraction <= 0.25 of a revolution")
        if not (0 < self.h_min < self.h_first):
            raise InputError("h_min", self.h_min, f"0 < h_min < h_first = {self.h_first} s")

    def halved(self) -> "Tolerance":
        """The tolerance that halves the step: rtol / 8 (local error ~ h^3), h_max / 2."""
        return Tolerance(self.rtol / 8.0, self.h_max_fraction / 2.0, self.h_min, self.h_first / 2.0)

    def to_dict(self) -> dict:
        return dict(self.__dict__)


# ---- the integrator paths ----------------------------------------------------------------------
INTEGRATORS = ("fast", "reference")
# the fast path: its tableau (tableaus.METHODS), the most accepted steps one Jacobian serves, and
# the factor on the tolerance's rtol of its error control (1: none; module docstring, "The fast
# path", for the accuracy this gives)
FAST_METHOD = "ROS34PW2"
FAST_JAC_AGE = 8.0
FAST_RTOL_FACTOR = 1.0
# the fast path's step cap on machine runs: this factor times the tolerance's h_max_fraction
# (1/100 -> 1/25 of a revolution): its per-step extrema are refined between steps
# (`step_stats.machine_step_stats`), so the cap no longer guards their sampling (README
# performance notes: the step is then set by the error control)
FAST_MACHINE_CAP_FACTOR = 4.0
METHOD_DESCRIPTIONS = {
    "reference": "ode23s (Rosenbrock 2(3), L-stable, error control)",
    "fast": f"{FAST_METHOD} (Rosenbrock-W 3(2), L-stable, error control at "
            f"{FAST_RTOL_FACTOR:g} x rtol, Jacobian kept over up to {FAST_JAC_AGE:g} steps, "
            f"kinematically reduced W, predictive step control, dense-output records; machine "
            f"runs: step cap {FAST_MACHINE_CAP_FACTOR:g} x the tolerance's, per-revolution "
            f"extrema refined between steps)"}


def check_integrator(name) -> str:
    """The integrator path `name` ("fast" or "reference"), or InputError."""
    if name not in INTEGRATORS:
        raise InputError("integrator", name, "'fast' or 'reference' (the ode23s path of before)")
    return name


def path_control(control: np.ndarray, integrator: str) -> np.ndarray:
    """The control array (CTL_SIZE,) of integrator path `integrator` from a driver's first
    CTL_METHOD entries (rtol, steps, outputs, speed profile): CTL_METHOD and CTL_JAC_AGE added,
    and for the fast path rtol times FAST_RTOL_FACTOR."""
    from tpjb.nonlinear.tableaus import METHODS

    out = np.zeros(CTL_SIZE)
    out[:CTL_METHOD] = control
    if check_integrator(integrator) == "reference":
        out[CTL_METHOD], out[CTL_JAC_AGE] = METHOD_REFERENCE, 1.0
    else:
        out[CTL_METHOD] = 1 + METHODS.index(FAST_METHOD)
        out[CTL_JAC_AGE] = FAST_JAC_AGE
        out[CTL_RTOL] *= FAST_RTOL_FACTOR
    return out


def state_scales(system) -> np.ndarray:
    """Characteristic magnitudes s_i (n_y,) of the state of a system (`system.BearingSystem` or
    `machine_system.MachineSystem`): its own `state_scales()` (clearance-based)."""
    return system.state_scales()
