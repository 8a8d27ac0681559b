"""Derivatives of the machine right-hand side (`tpjb.nonlinear.machine_system.machine_rhs`):
the structured Jacobian df/dy and the explicit time derivative df/dt, compiled.

Structured Jacobian (``machine_jacobian``)
------------------------------------------
Write the bearing block of bearing b as outputs
g_b = (F_b, h_b, direct pad derivatives d_b) of its inputs (r_b, pads_b), r_b = P_b y (journal
relative position and velocity, linear in y) and pads_b = S_b y (a selection). With the linear
parts L_eta (modal stiffness, damping, gyroscopic at the current Omega) and L_s (-K_s, -C_s):

    J[eta', :]   = I on eta'              J[q', :] = I on q'
    J[etad', :]  = L_eta + sum_b Phi_b^T dF_b/d(r, pads) (P_b; S_b)
    J[qd', :]    = M_s^-1 ( L_s + sum_b H_b^T dh_b/d(r, pads) (P_b; S_b) )
    J[pads_b', :] = dd_b/d(r, pads) (P_b; S_b) - A_b J[qd', :],   A_b: the housing-acceleration
                   term of the pad rows (xi rows: (cos phi_k, sin phi_k) . H_b).

The local derivatives d g_b / d(r_b, pads_b) are forward differences of the bearing block alone
(`bearing_local_jacobian`: 1 base + 4 journal + 4 shared pad-column evaluations, the pads of one
bearing perturbed together and separated through the per-pad film outputs), so a Jacobian costs
9 bearing-block evaluations per bearing, not one full right-hand side per state.

Forward-difference steps as `system.bearing_jacobian`: h = FD_EPS max(|x|, floor), floors
FD_FLOOR_POSITION for positions and FD_FLOOR_VELOCITY for velocities.

Time derivative (``machine_time_derivative``): only the unbalance load depends on t explicitly
(through the shaft angle and the speed of the ramp); its modal force is differenced centrally in t.

Packing: the arguments are the packed tuples of `tpjb.nonlinear.machine_system` (rotor, supports,
pad_off, blocks, works), plus the Jacobian scratch

    scratch = (jscr (n_b, 4 + 4 n_max, 4) journal derivatives,
               gscr (GS_ROWS, max(4 + 4 n_max, m, n_s)) rows GS_* (two output vectors, pad and
               journal copies (the latter also a row of derivatives over the modes or supports),
               the journal, pad derivatives, then the N_BASE per-pad base values BASE_*),
               dps (one (4 + 4n, 4n) pad-derivative array per bearing), tmpq (n_s, n_y))

built by `jacobian_scratch`. Bearing-block outputs g (4 + 4n): g[FORCE_*] the block force, then
the pad derivatives from G_PADS on (pad-major, PAD_* columns).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from tpjb.nonlinear.film import OUT_FR, OUT_FT, OUT_FX, OUT_FY, OUT_M
from tpjb.nonlinear.machine_system import (MP_PAD_G, MP_SENSE, add_unbalance_modal,
                                           journal_state, speed_at)
from tpjb.nonlinear.system import (BLK_BI, BLK_BP, BLK_COSPHI, BLK_SINPHI, BP_ARM, BP_INERTIA,
                                   BP_MASS, DOUT_FR, DOUT_FT, DOUT_FX, DOUT_FY, DOUT_M, FD_EPS,
                                   FD_FLOOR_POSITION, FD_FLOOR_VELOCITY, FORCE_FX, FORCE_FY,
                                   FORCE_HX, FORCE_HY, JOURNAL, JOURNAL_VX, JOURNAL_X, JOURNAL_Y,
                                   N_FORCE, PAD_DELTADOT, PAD_STATES, PAD_XIDOT, PS_NDOUT,
                                   W_PIVOT_F, bearing_forces, film_journal_derivatives,
                                   pad_derivatives, pad_dofs_free)

# bearing-block outputs g: block force (FORCE_*), then the pad derivatives from G_PADS on
G_PADS = N_FORCE
# rows of the Jacobian scratch gscr: two output vectors, the pad and journal copies, the journal,
# the pad derivatives, then the N_BASE per-pad base values (rows BASE_* from GS_BASE)
GS_OUT0, GS_OUT1, GS_PADS_COPY, GS_JOURNAL_COPY, GS_JOURNAL, GS_DPADS, GS_BASE = range(7)
BASE_FX, BASE_FY, BASE_PIVOT, BASE_FT, BASE_M, BASE_STEP = range(6)
N_BASE = 6
# the structured local Jacobian (`bearing_local_jacobian_structured`) adds the base F_r and the
# per-pad film-output derivatives with respect to each pad state, rows BASE_DER + N_DOUT c + o
# (o: `system.DOUT_*`, the order `system.film_journal_derivatives` reads them in)
BASE_FR, BASE_DER = N_BASE, N_BASE + 1
N_DOUT = PS_NDOUT
N_BASE_STRUCTURED = BASE_DER + PAD_STATES * N_DOUT
GS_ROWS = GS_BASE + N_BASE_STRUCTURED


def jacobian_scratch(layout) -> tuple:
    """The scratch tuple of `machine_jacobian` for a `machine_system.MachineLayout`."""
    counts = layout.pad_counts
    ng = N_FORCE + PAD_STATES * max(counts)
    # gscr rows also hold one row of derivatives over the modes or the support DOFs
    width = max(ng, layout.n_modes, layout.n_support)
    return (np.zeros((len(counts), ng, JOURNAL)), np.zeros((GS_ROWS, width)),
            tuple(np.zeros((N_FORCE + PAD_STATES * n, PAD_STATES * n)) for n in counts),
            np.zeros((layout.n_support, layout.size)))


@njit(cache=True)
def _block_outputs(blk, wk, speed, pad_g, journal, pads, dpads, g):
    """g = (F_x, F_y, H_x, H_y, direct pad derivatives (n, 4) flattened) of one bearing block
    (layout G_*); blk, wk as `system.bearing_rhs`."""
    bp, bi, stations3, cosphi, sinphi = blk
    p2, active2, work, out2, pivot_f, force = wk
    st = bearing_forces(bp, bi, stations3, cosphi, sinphi, speed, journal, pads, p2, active2, work,
                        out2, pivot_f, force)
    pad_derivatives(bp, bi, cosphi, sinphi, pads, out2, 0.0, pad_g, dpads)
    for i in range(N_FORCE):
        g[i] = force[i]
    n = pads.shape[0]
    for k in range(n):
        for c in range(PAD_STATES):
            g[G_PADS + PAD_STATES * k + c] = dpads[k, c]
    return st


@njit(cache=True)
def _local_base(blk, wk, speed, pad_g, journal, pads, scratch, structured):
    """The base evaluation of both local Jacobians: g0 = g(journal, pads) and the per-pad base
    film outputs (rows BASE_*; with `structured` also BASE_FR). Returns its film status."""
    dpads, jtmp, ptmp, g0, g1, base = scratch
    p2, active2, work, out2, pivot_f, force = wk
    st = _block_outputs(blk, wk, speed, pad_g, journal, pads, dpads, g0)
    for k in range(pads.shape[0]):
        base[BASE_FX, k] = out2[k, OUT_FX]
        base[BASE_FY, k] = out2[k, OUT_FY]
        base[BASE_PIVOT, k] = pivot_f[k]
        base[BASE_FT, k] = out2[k, OUT_FT]
        base[BASE_M, k] = out2[k, OUT_M]
        if structured:
            base[BASE_FR, k] = out2[k, OUT_FR]
    return st


@njit(cache=True)
def _local_pad_columns(blk, wk, speed, pad_g, journal, pads, scratch, dp, structured):
    """The pad columns dp (4 + 4n, 4n) of both local Jacobians, forward differences from the
    base of `_local_base`: column c of every pad perturbed at once (4 evaluations), each pad's
    share of the block force and pivot reaction read from its own film outputs; with
    `structured` also the per-pad film-output derivatives (rows BASE_DER + N_DOUT c + DOUT_*).
    Returns the worst film status."""
    dpads, jtmp, ptmp, g0, g1, base = scratch
    p2, active2, work, out2, pivot_f, force = wk
    cosphi = blk[BLK_COSPHI]
    sinphi = blk[BLK_SINPHI]
    n = pads.shape[0]
    worst = 0
    for i in range(dp.shape[0]):
        for j in range(dp.shape[1]):
            dp[i, j] = 0.0
    for c in range(PAD_STATES):
        for k in range(n):
            for i in range(PAD_STATES):
                ptmp[k, i] = pads[k, i]
            h = FD_EPS * max(abs(pads[k, c]), FD_FLOOR_POSITION if c < PAD_XIDOT else FD_FLOOR_VELOCITY)
            base[BASE_STEP, k] = h
            ptmp[k, c] += h
        st = _block_outputs(blk, wk, speed, pad_g, journal, ptmp, dpads, g1)
        if st > worst:
            worst = st
        row0 = BASE_DER + N_DOUT * c
        for k in range(n):
            h = base[BASE_STEP, k]
            col = PAD_STATES * k + c
            dp[FORCE_FX, col] = (out2[k, OUT_FX] - base[BASE_FX, k]) / h
            dp[FORCE_FY, col] = (out2[k, OUT_FY] - base[BASE_FY, k]) / h
            dfp = (pivot_f[k] - base[BASE_PIVOT, k]) / h
            dft = (out2[k, OUT_FT] - base[BASE_FT, k]) / h
            dp[FORCE_HX, col] = dfp * cosphi[k] - dft * sinphi[k]
            dp[FORCE_HY, col] = dfp * sinphi[k] + dft * cosphi[k]
            for r in range(PAD_STATES):
                row = G_PADS + PAD_STATES * k + r
                dp[row, col] = (g1[row] - g0[row]) / h
            if structured:
                base[row0 + DOUT_FR, k] = (out2[k, OUT_FR] - base[BASE_FR, k]) / h
                base[row0 + DOUT_FT, k] = dft
                base[row0 + DOUT_M, k] = (out2[k, OUT_M] - base[BASE_M, k]) / h
                base[row0 + DOUT_FX, k] = dp[FORCE_FX, col]
                base[row0 + DOUT_FY, k] = dp[FORCE_FY, col]
    return worst


@njit(cache=True)
def bearing_local_jacobian(blk, wk, speed, pad_g, journal, pads, scratch, dj, dp):
    """Forward-difference derivatives of the bearing-block outputs g (4 + 4n, layout G_*) with
    respect to the journal-relative state r (4) -> dj (4 + 4n, 4) and the pad states (n, 4) ->
    dp (4 + 4n, 4n). blk, wk as `system.bearing_rhs`; scratch = (dpads (n, 4), jtmp (4,),
    ptmp (n, 4), g0, g1 (4 + 4n,), base (6, n) rows BASE_*). Steps as `system.bearing_jacobian`.
    Evaluation order: base, the 4 journal columns, the 4 shared pad columns. Returns the worst
    film status."""
    dpads, jtmp, ptmp, g0, g1, base = scratch
    worst = _local_base(blk, wk, speed, pad_g, journal, pads, scratch, False)
    for c in range(JOURNAL):
        for i in range(JOURNAL):
            jtmp[i] = journal[i]
        h = FD_EPS * max(abs(journal[c]), FD_FLOOR_POSITION if c < JOURNAL_VX else FD_FLOOR_VELOCITY)
        jtmp[c] += h
        st = _block_outputs(blk, wk, speed, pad_g, jtmp, pads, dpads, g1)
        if st > worst:
            worst = st
        for i in range(g0.shape[0]):
            dj[i, c] = (g1[i] - g0[i]) / h
    st = _local_pad_columns(blk, wk, speed, pad_g, journal, pads, scratch, dp, False)
    return st if st > worst else worst


@njit(cache=True)
def bearing_local_jacobian_structured(blk, wk, speed, pad_g, journal, pads, scratch, dj, dp):
    """`bearing_local_jacobian` from 5 block evaluations instead of 9 (the fast path's Jacobian):
    the pad columns dp as there (1 base + 4 evaluations, the pads perturbed together), and the
    journal columns dj derived from the same evaluations. A pad's film sees the journal only
    through its thickness h and squeeze rate hdot (`film` docstring), where the journal's
    pattern over the pad is that of the pad's own states:

        dh/dx = -cos(phi) dh/dxi - sin(phi) / (R + t) dh/ddelta,
        dh/dy = -sin(phi) dh/dxi + cos(phi) / (R + t) dh/ddelta   (the same for the rates),

    so the film outputs' journal derivatives are those combinations of their pad-state
    derivatives (the pivot law and the tilt stop act on the pad states only and do not enter).
    scratch as `bearing_local_jacobian` but base (N_BASE_STRUCTURED, n) rows BASE_*, BASE_DER.
    Returns the worst film status."""
    dpads, jtmp, ptmp, g0, g1, base = scratch
    bp = blk[BLK_BP]
    bi = blk[BLK_BI]
    cosphi = blk[BLK_COSPHI]
    sinphi = blk[BLK_SINPHI]
    n = pads.shape[0]
    worst = _local_base(blk, wk, speed, pad_g, journal, pads, scratch, True)
    st = _local_pad_columns(blk, wk, speed, pad_g, journal, pads, scratch, dp, True)
    if st > worst:
        worst = st
    for i in range(dj.shape[0]):
        for j in range(JOURNAL):
            dj[i, j] = 0.0
    arm = bp[BP_ARM]
    trans_free, tilt_free = pad_dofs_free(bi)
    for k in range(n):
        ck = cosphi[k]
        sk = sinphi[k]
        for jc in range(JOURNAL):
            d_fr, d_ft, d_m, d_fx, d_fy = film_journal_derivatives(base, BASE_DER, k, jc, ck, sk,
                                                                   arm)
            dj[FORCE_FX, jc] += d_fx
            dj[FORCE_FY, jc] += d_fy
            d_piv = 0.0 if trans_free else d_fr         # a locked pad's pivot carries F_r
            dj[FORCE_HX, jc] += d_piv * ck - d_ft * sk
            dj[FORCE_HY, jc] += d_piv * sk + d_ft * ck
            if trans_free:
                dj[G_PADS + PAD_STATES * k + PAD_XIDOT, jc] = d_fr / bp[BP_MASS]
            if tilt_free:
                dj[G_PADS + PAD_STATES * k + PAD_DELTADOT, jc] = d_m / bp[BP_INERTIA]
    return worst


@njit(cache=True)
def machine_jacobian(t, y, jac, rotor, supports, pad_off, blocks, works, scratch,
                     structured=False):
    """Jacobian df/dy (n_y, n_y) of `machine_rhs` at (t, y), assembled from the per-bearing local
    derivatives (module docstring; `structured`: from `bearing_local_jacobian_structured`, 5
    block evaluations per bearing, the fast integrator path's). rotor, supports, pad_off,
    blocks, works as `machine_rhs`;
    scratch = (jscr (n_b, 4 + 4 n_max, 4) journal derivatives, gscr (GS_ROWS, width) (rows
    GS_*), dps (tuple per bearing of (4 + 4n, 4n)), tmpq (n_s, n_y)). Returns the worst film
    status."""
    mp, omega, two_zeta_omega, gyro, grav, unb, phij = rotor
    hmat, minv_s, c_s, k_s = supports
    jscr, gscr, dps, tmpq = scratch
    m = omega.shape[0]
    ns = minv_s.shape[0]
    nb = phij.shape[0]
    ny = y.shape[0]
    w, wdot, angle = speed_at(t, mp)
    sense = mp[MP_SENSE]
    o_etad = m
    o_q = 2 * m
    o_qd = 2 * m + ns
    for i in range(ny):
        for j in range(ny):
            jac[i, j] = 0.0
    for i in range(m):
        jac[i, o_etad + i] = 1.0
        jac[o_etad + i, i] = -omega[i] * omega[i]
        jac[o_etad + i, o_etad + i] -= two_zeta_omega[i]
        for j in range(m):
            jac[o_etad + i, o_etad + j] -= sense * w * gyro[i, j]
    for i in range(ns):
        jac[o_q + i, o_qd + i] = 1.0
    # support generalised force rows, before M_s^-1: tmpq (ns, ny)
    for i in range(ns):
        for j in range(ny):
            tmpq[i, j] = 0.0
        for j in range(ns):
            tmpq[i, o_q + j] = -k_s[i, j]
            tmpq[i, o_qd + j] = -c_s[i, j]
    worst = 0
    journal = gscr[GS_JOURNAL]
    for b in range(nb):
        n = works[b][W_PIVOT_F].shape[0]
        ng = G_PADS + PAD_STATES * n
        journal_state(y, phij, hmat, b, m, ns, journal)
        off = pad_off[b]
        pads = y[off:off + PAD_STATES * n].reshape((n, PAD_STATES))
        dj = jscr[b]
        dp = dps[b]
        if structured:
            local = (gscr[GS_DPADS, :PAD_STATES * n].reshape((n, PAD_STATES)),
                     gscr[GS_JOURNAL_COPY, :JOURNAL],
                     gscr[GS_PADS_COPY, :PAD_STATES * n].reshape((n, PAD_STATES)),
                     gscr[GS_OUT0, :ng], gscr[GS_OUT1, :ng],
                     gscr[GS_BASE:GS_BASE + N_BASE_STRUCTURED, :n])
            st = bearing_local_jacobian_structured(blocks[b], works[b], w, mp[MP_PAD_G], journal,
                                                   pads, local, dj, dp)
        else:
            local = (gscr[GS_DPADS, :PAD_STATES * n].reshape((n, PAD_STATES)),
                     gscr[GS_JOURNAL_COPY, :JOURNAL],
                     gscr[GS_PADS_COPY, :PAD_STATES * n].reshape((n, PAD_STATES)),
                     gscr[GS_OUT0, :ng], gscr[GS_OUT1, :ng], gscr[GS_BASE:GS_BASE + N_BASE, :n])
            st = bearing_local_jacobian(blocks[b], works[b], w, mp[MP_PAD_G], journal, pads,
                                        local, dj, dp)
        if st > worst:
            worst = st
        # chain rule: r = (Phi_b eta - H_b q, Phi_b etad - H_b qd); outputs rows g. The block
        # output gi lands in the modal rows through Phi_b^T (gi < FORCE_HX), the support rows
        # through H_b^T (gi < G_PADS), or its own pad row: rank-one updates of whole rows
        # (`_add_outer`), each entry summed in the order of (gi, c) then (gi, pad column)
        vrow = gscr[GS_JOURNAL_COPY]
        for gi in range(ng):
            for c in range(JOURNAL):
                d = dj[gi, c]
                if d == 0.0:
                    continue
                vel = c >= JOURNAL_VX
                r = c - JOURNAL_VX if vel else c
                for i in range(m):
                    vrow[i] = d * phij[b, r, i]
                _add_row(jac, tmpq, gi, (o_etad if vel else 0), vrow[:m], b, phij, hmat, m, ns,
                         o_etad, off)
                for j in range(ns):
                    vrow[j] = -d * hmat[b, r, j]
                _add_row(jac, tmpq, gi, (o_qd if vel else o_q), vrow[:ns], b, phij, hmat, m, ns,
                         o_etad, off)
            for pc in range(PAD_STATES * n):
                d = dp[gi, pc]
                if d != 0.0:
                    vrow[0] = d
                    _add_row(jac, tmpq, gi, off + pc, vrow[:1], b, phij, hmat, m, ns, o_etad,
                             off)
    # q'' rows = M_s^-1 tmpq
    for i in range(ns):
        for j in range(ny):
            a = 0.0
            for k in range(ns):
                a += minv_s[i, k] * tmpq[k, j]
            jac[o_qd + i, j] = a
    # housing-acceleration term of every pad xi row: - (cos, sin) . H_b q''
    if ns > 0:
        for b in range(nb):
            cph_b = blocks[b][BLK_COSPHI]
            sph_b = blocks[b][BLK_SINPHI]
            off = pad_off[b]
            for k in range(cph_b.shape[0]):
                row = off + PAD_STATES * k + PAD_XIDOT
                cph = cph_b[k]
                sph = sph_b[k]
                for j in range(ns):
                    coef = cph * hmat[b, JOURNAL_X, j] + sph * hmat[b, JOURNAL_Y, j]
                    if coef != 0.0:
                        for col in range(ny):
                            jac[row, col] -= coef * jac[o_qd + j, col]
    return worst


@njit(cache=True)
def _add_row(jac, tmpq, gi, col0, vals, b, phij, hmat, m, ns, o_etad, off):
    """Add the derivatives `vals` (k,) of bearing-block output gi (layout G_*; w.r.t. the states
    col0 ... col0 + k - 1) where they belong: F_b -> modal rows through Phi_b^T, h_b -> support
    rows through H_b^T, pad rows directly (each entry once: row coefficient times vals[i])."""
    k = vals.shape[0]
    if gi < FORCE_HX:
        for i in range(m):
            coef = phij[b, gi - FORCE_FX, i]
            row = jac[o_etad + i]
            for c in range(k):
                row[col0 + c] += coef * vals[c]
    elif gi < G_PADS:
        for j in range(ns):
            coef = hmat[b, gi - FORCE_HX, j]
            row = tmpq[j]
            for c in range(k):
                row[col0 + c] += coef * vals[c]
    else:
        row = jac[off + gi - G_PADS]
        for c in range(k):
            row[col0 + c] += vals[c]


@njit(cache=True)
def machine_time_derivative(t, y, rotor, dfdt):
    """Explicit time derivative of `machine_rhs` (n_y,): only the unbalance load depends on t
    (through the shaft angle and speed); zero elsewhere. Central difference in t of the modal
    unbalance force (its only t-dependence), step 1e-7 of a revolution."""
    mp, omega, two_zeta_omega, gyro, grav, unb, phij = rotor
    m = omega.shape[0]
    for i in range(dfdt.shape[0]):
        dfdt[i] = 0.0
    if unb.shape[0] == 0:
        return
    w, wdot, angle = speed_at(t, mp)
    h = 1e-7 * 2.0 * math.pi / max(w, 1e-6)
    sense = mp[MP_SENSE]
    for sgn in (1.0, -1.0):
        w2, wd2, a2 = speed_at(t + sgn * h, mp)
        add_unbalance_modal(unb, w2, wd2, a2, sense, m, dfdt, m, sgn, 2.0 * h)


# ---- a MachineSystem's Jacobian (Python side) -------------------------------------------------------
def jacobian_args(ms) -> tuple:
    """Arguments of `machine_jacobian` after (t, y, jac) for the `machine_system.MachineSystem`
    `ms`: (rotor, supports, pad_off, blocks, works, scratch) -- its kernel arguments with the
    Jacobian's scratch (`jacobian_scratch`) in place of the right-hand side's, made once per system."""
    args = getattr(ms, "_jacobian_args", None)
    if args is None:
        args = (*ms.kernel_args()[:-1], jacobian_scratch(ms.layout))
        ms._jacobian_args = args
    return args


def jacobian_into(ms, t: float, y: np.ndarray, jac: np.ndarray) -> int:
    """Structured forward-difference Jacobian of `ms`'s right-hand side at (t, y) into jac
    (n_y, n_y); returns the film status."""
    return machine_jacobian(float(t), y, jac, *jacobian_args(ms))
