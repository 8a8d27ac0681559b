"""Machine system: modal rotor + gyroscopics + gravity + unbalance + every bearing's pads + housings
+ casing, one state vector and one compiled right-hand side (MODEL.md 1.4-1.5).

Equations (SI; frames of `tpjb.nonlinear.rotor` and `tpjb.nonlinear.supports`)
-------------------------------------------------------------------------------
Rotor, truncated free-free modal basis q = Phi eta (`rotor.modes`, mass-normalised):

    eta'' = -2 zeta_i omega_i eta_i' - omega_i^2 eta_i - s Omega G_m eta'
            + Phi^T f_g + Phi^T f_u(t) + sum_b Phi_b^T F_b,

s = the shaft's turning sense (+1: counter-clockwise about +z, equal to every bearing's
`rotation`), G_m = Phi^T G Phi (skew), f_g gravity, f_u the unbalance load with the
angular-acceleration term (`rotor.unbalance_force`: m e (Omega^2 [cos, sin] - Omegadot [-sin, cos])
at phi = s angle + phase, angle = int Omega dt), Phi_b (2, m) the x, y rows of bearing b's journal
station and F_b the film force on that journal (`system.bearing_forces`).

Supports (housings with mass, casing), DOFs q_s (n_s) = the non-rotor part of the
`supports.layout` vector, with M_s, C_s, K_s the support block of `supports.assemble_supports`:

    (M_s + M_pads) q_s'' + C_s q_s' + K_s q_s = sum_b H_b^T (h_b + w_b),

H_b (2, n_s) the housing-point displacement of bearing b (its housing DOFs, the casing point, or
nothing for a fixed housing) and h_b the force of the pads on that housing (`system.bearing_forces`:
pivot loads f_k e_r plus the film's tangential pad forces F_t,k e_t, which the pivot constraint
passes on because a pad has no tangential DOF). The pads move with their housing tangentially
(and radially too when the pivot is rigid), so their inertia along those directions is housing
inertia and their weight a housing load:

    M_pads = sum_b H_b^T [ sum_k M_pad (e_t e_t^T + l e_r e_r^T)(phi_k) ] H_b,
    w_b    = -M_pad g_p sum_k [ cos(phi_k) e_t(phi_k) + l sin(phi_k) e_r(phi_k) ],

l = 1 for a locked translation (rigid pivot), else 0 (a free pad's radial inertia and weight are
in its own equation and reach the housing through f_k). With the film force on the journal equal
to -sum_k (F_r e_r + F_t e_t), the total linear momentum of rotor + pads + supports changes only
by the external forces: unbalance, gravity on rotor and pads, support ties to ground (tested).
Not carried (as in `tpjb.nonlinear.pad`): the pad centre of mass's motion from tilt.
Journal relative to its housing: r_b = Phi_b eta - H_b q_s (and velocities alike).
Pads of bearing b: `system.pad_derivatives` with the housing acceleration H_b q_s'' plus the pad
weight (an upward acceleration g_p, as in `tpjb.nonlinear.system`).

Speed: Omega(t) = Omega_0 + alpha t until Omega_1 is reached (alpha = 0: constant speed), the
shaft angle its exact integral (`speed_at`).

State vector (float64[n_y]), layout `MachineLayout`:

    y = [ eta (m) | eta' (m) | q_s (n_s) | q_s' (n_s) | pads of bearing 0 (n_0, 4) | bearing 1 ... ]

Jacobian (``machine_jacobian``).  Write the bearing block of bearing b as outputs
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

Kernels (numba, cache=True): ``speed_at``, ``machine_rhs``, ``bearing_local_jacobian``,
``machine_jacobian``, ``machine_time_derivative``. Per-bearing arrays are passed as homogeneous
tuples (one entry per bearing). Python: ``MachineSystem``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import Machine, modes
from tpjb.nonlinear.supports import assemble_supports
from tpjb.nonlinear.film import OUT_FT, OUT_FX, OUT_FY, OUT_M
from tpjb.nonlinear.pivot import LAW_RIGID
from tpjb.nonlinear.system import (BI_LAW, BI_TRANS_LOCK, BP_MASS, BearingBlock, bearing_forces,
                                   pad_derivatives)

# Default modal cut-off, as a multiple of the top speed. Chosen by convergence of the linear
# synchronous unbalance response at the bearing journals (impeller unbalance, 6300 rpm, rotor +
# the bearings' synchronous K, C from `tpjb.linear.coefficients` at the gravity loads, gyroscopics
# on), truncated modal basis against the full FE model, measured on the three compressor cases
# (largest of the two journals): 3 x: 53 % / 131 % / 107 % (original / reduced / alternate;
# 6-8 modes); 10 x: 6.7 / 6.2 / 4.7 %; 40 x (18 modes): 1.4 / 1.7 / 1.3 %; 80 x (30 modes):
# 0.65 / 0.43 / 0.30 %. 80 x is the smallest of these factors within 1 % everywhere (test in
# tests/nonlinear/test_system.py). Free-free modes converge slowly at the journals because the
# bearing-constrained shapes need many of them (no residual-flexibility correction is made). The
# cost per step grows ~30 % from 40 x to 80 x (the implicit integrator is not held by the stiff
# high modes). The RHS benchmark uses 3 x explicitly.
DEFAULT_CUTOFF_FACTOR = 80.0

# scalar parameters (float64 array)
MP_OMEGA0, MP_ALPHA, MP_OMEGA1, MP_SENSE, MP_PAD_G = range(5)
MP_SIZE = 5


@njit(cache=True)
def speed_at(t, mp):
    """(Omega [rad/s], Omegadot [rad/s^2], angle [rad]) at t [s] of the ramp Omega_0 + alpha t,
    held at Omega_1 once reached (alpha = 0: constant Omega_0)."""
    w0 = mp[MP_OMEGA0]
    a = mp[MP_ALPHA]
    if a == 0.0:
        return w0, 0.0, w0 * t
    t1 = (mp[MP_OMEGA1] - w0) / a
    if t <= t1:
        return w0 + a * t, a, w0 * t + 0.5 * a * t * t
    return mp[MP_OMEGA1], 0.0, w0 * t1 + 0.5 * a * t1 * t1 + mp[MP_OMEGA1] * (t - t1)


@njit(cache=True)
def _add_unbalance_modal(unb, w, wdot, angle, sense, m, out, offset, sign, divisor):
    """out[offset + i] += sign * Q_i / divisor, Q_i the modal unbalance force of mode i.

    unb rows: (m e [kg m], phase [rad], x-shape of the mode at the station (m), y-shape (m)).
    F = m e (w^2 [cos ph, sin ph] + sense wdot [sin ph, -cos ph]), ph = sense angle + phase
    (see `tpjb.nonlinear.rotor.unbalance_force`). sign = divisor = 1 adds the force itself; the
    time derivative uses sign = +-1 and divisor = 2 h (central difference).
    """
    for u in range(unb.shape[0]):
        ph = sense * angle + unb[u, 1]
        c = math.cos(ph)
        s = math.sin(ph)
        fx = unb[u, 0] * (w * w * c + sense * wdot * s)
        fy = unb[u, 0] * (w * w * s - sense * wdot * c)
        for i in range(m):
            out[offset + i] += sign * (fx * unb[u, 2 + i] + fy * unb[u, 2 + m + i]) / divisor


@njit(cache=True)
def _journal_state(y, phij, hmat, b, m, ns, journal):
    """journal (4,) = (x, y, vx, vy) of bearing b's journal relative to its housing [m, m/s]:
    r = Phi_b eta - H_b q_s, v = Phi_b eta' - H_b q_s' (state layout of `MachineLayout`)."""
    for r in range(2):
        pos = 0.0
        vel = 0.0
        for i in range(m):
            pos += phij[b, r, i] * y[i]
            vel += phij[b, r, i] * y[m + i]
        for j in range(ns):
            pos -= hmat[b, r, j] * y[2 * m + j]
            vel -= hmat[b, r, j] * y[2 * m + ns + j]
        journal[r] = pos
        journal[2 + r] = vel


@njit(cache=True)
def machine_rhs(t, y, dy, mp, omega, two_zeta_omega, gyro, grav, unb, phij, hmat, minv_s, c_s,
                k_s, pad_off, bps, bis, stations, cosphis, sinphis, p2s, actives, works, out2s,
                pivot_fs, forces, fm, fs, journal):
    """dy = f(t, y) of the machine system (module docstring). Returns the worst film status.

    mp float64[MP_SIZE]; omega, two_zeta_omega (m,) [rad/s]; gyro (m, m) G_m [-]; grav (m,)
    Phi^T f_g; unb (n_u, 2 + 2m): per unbalance (m e [kg m], phase [rad], Phi x row (m), Phi y row
    (m)); phij (n_b, 2, m) journal rows; hmat (n_b, 2, n_s); minv_s, c_s, k_s (n_s, n_s);
    pad_off int64[n_b] first pad-state index of each bearing; per-bearing tuples as in
    `system.bearing_forces`; scratch fm (m,), fs (n_s,), journal (4,).
    """
    m = omega.shape[0]
    ns = minv_s.shape[0]
    nb = phij.shape[0]
    w, wdot, angle = speed_at(t, mp)
    sense = mp[MP_SENSE]
    o_eta = 0
    o_etad = m
    o_q = 2 * m
    o_qd = 2 * m + ns
    # rotor modal forces: gravity, unbalance, gyroscopic, modal stiffness/damping
    for i in range(m):
        fm[i] = grav[i] - omega[i] * omega[i] * y[o_eta + i] - two_zeta_omega[i] * y[o_etad + i]
        g = 0.0
        for j in range(m):
            g += gyro[i, j] * y[o_etad + j]
        fm[i] -= sense * w * g
    _add_unbalance_modal(unb, w, wdot, angle, sense, m, fm, 0, 1.0, 1.0)
    for i in range(ns):
        f = 0.0
        for j in range(ns):
            f -= c_s[i, j] * y[o_qd + j] + k_s[i, j] * y[o_q + j]
        fs[i] = f
    worst = 0
    for b in range(nb):
        _journal_state(y, phij, hmat, b, m, ns, journal)
        n = pivot_fs[b].shape[0]
        pads = y[pad_off[b]:pad_off[b] + 4 * n].reshape((n, 4))
        st = bearing_forces(bps[b], bis[b], stations[b], cosphis[b], sinphis[b], w, journal, pads,
                            p2s[b], actives[b], works[b], out2s[b], pivot_fs[b], forces[b])
        if st > worst:
            worst = st
        fb = forces[b]
        if ns > 0:
            _pad_weight_on_housing(bps[b], bis[b], cosphis[b], sinphis[b], mp[MP_PAD_G], fb)
        for i in range(m):
            fm[i] += phij[b, 0, i] * fb[0] + phij[b, 1, i] * fb[1]
        for j in range(ns):
            fs[j] += hmat[b, 0, j] * fb[2] + hmat[b, 1, j] * fb[3]
    if worst == 1:
        for i in range(dy.shape[0]):
            dy[i] = math.nan
        return worst
    for i in range(m):
        dy[o_eta + i] = y[o_etad + i]
        dy[o_etad + i] = fm[i]
    for i in range(ns):
        dy[o_q + i] = y[o_qd + i]
        a = 0.0
        for j in range(ns):
            a += minv_s[i, j] * fs[j]
        dy[o_qd + i] = a
    for b in range(nb):
        ax = 0.0
        ay = 0.0
        for j in range(ns):
            ax += hmat[b, 0, j] * dy[o_qd + j]
            ay += hmat[b, 1, j] * dy[o_qd + j]
        n = pivot_fs[b].shape[0]
        pads = y[pad_off[b]:pad_off[b] + 4 * n].reshape((n, 4))
        dpads = dy[pad_off[b]:pad_off[b] + 4 * n].reshape((n, 4))
        pad_derivatives(bps[b], bis[b], cosphis[b], sinphis[b], pads, out2s[b], ax,
                        ay + mp[MP_PAD_G], dpads)
    return worst


@njit(cache=True)
def _pad_weight_on_housing(bp, bi, cosphi, sinphi, pad_g, force):
    """Add w_b (module docstring), the pads' weight carried by the housing through the tangential
    constraint (and the radial one of a rigid pivot), to the housing force force[2:4] [N]."""
    wgt = bp[BP_MASS] * pad_g
    locked = bi[BI_TRANS_LOCK] != 0 or bi[BI_LAW] == LAW_RIGID
    for k in range(cosphi.shape[0]):
        c = cosphi[k]
        s = sinphi[k]
        force[2] += wgt * c * s          # -W cos(phi) e_t, e_t = (-sin, cos)
        force[3] -= wgt * c * c
        if locked:
            force[2] -= wgt * s * c      # -W sin(phi) e_r
            force[3] -= wgt * s * s


def pad_housing_mass(blocks, hmat) -> np.ndarray:
    """M_pads (n_s, n_s) [kg] of the module docstring: the pads' tangential mass (and the radial
    mass of pads on rigid pivots) carried by their housings. hmat (n_b, 2, n_s)."""
    ns = hmat.shape[2]
    out = np.zeros((ns, ns))
    for blk, H in zip(blocks, hmat):
        locked = blk.bi[BI_TRANS_LOCK] != 0 or blk.law == LAW_RIGID
        m2 = np.zeros((2, 2))
        for c, s in zip(blk.cosphi, blk.sinphi):
            et = np.array([-s, c])
            er = np.array([c, s])
            m2 += blk.pad.mass * (np.outer(et, et) + (np.outer(er, er) if locked else 0.0))
        out += H.T @ m2 @ H
    return out


@njit(cache=True)
def _block_outputs(bp, bi, stations3, cosphi, sinphi, speed, pad_g, journal, pads, p2, active2,
                   work, out2, pivot_f, force, dpads, g):
    """g = (F_x, F_y, H_x, H_y, direct pad derivatives (n, 4) flattened) of one bearing block."""
    st = bearing_forces(bp, bi, stations3, cosphi, sinphi, speed, journal, pads, p2, active2, work,
                        out2, pivot_f, force)
    pad_derivatives(bp, bi, cosphi, sinphi, pads, out2, 0.0, pad_g, dpads)
    for i in range(4):
        g[i] = force[i]
    n = pads.shape[0]
    for k in range(n):
        for c in range(4):
            g[4 + 4 * k + c] = dpads[k, c]
    return st


@njit(cache=True)
def bearing_local_jacobian(bp, bi, stations3, cosphi, sinphi, speed, pad_g, journal, pads, p2,
                           active2, work, out2, pivot_f, force, dpads, jtmp, ptmp, g0, g1, base,
                           dj, dp):
    """Forward-difference derivatives of the bearing-block outputs g (4 + 4n) with respect to the
    journal-relative state r (4) -> dj (4 + 4n, 4) and the pad states (n, 4) -> dp (4 + 4n, 4n).
    Scratch: jtmp (4,), ptmp (n, 4), dpads (n, 4), g0, g1 (4 + 4n,), base (6, n). Returns the
    worst film status."""
    n = pads.shape[0]
    eps = 1.4901161193847656e-08
    worst = _block_outputs(bp, bi, stations3, cosphi, sinphi, speed, pad_g, journal, pads, p2,
                           active2, work, out2, pivot_f, force, dpads, g0)
    for k in range(n):
        base[0, k] = out2[k, OUT_FX]
        base[1, k] = out2[k, OUT_FY]
        base[2, k] = pivot_f[k]
        base[3, k] = out2[k, OUT_FT]
        base[4, k] = out2[k, OUT_M]
    for c in range(4):
        for i in range(4):
            jtmp[i] = journal[i]
        h = eps * max(abs(journal[c]), 1e-6 if c < 2 else 1e-3)
        jtmp[c] += h
        st = _block_outputs(bp, bi, stations3, cosphi, sinphi, speed, pad_g, jtmp, pads, p2,
                            active2, work, out2, pivot_f, force, dpads, g1)
        if st > worst:
            worst = st
        for i in range(g0.shape[0]):
            dj[i, c] = (g1[i] - g0[i]) / h
    for i in range(dp.shape[0]):
        for j in range(dp.shape[1]):
            dp[i, j] = 0.0
    for c in range(4):
        for k in range(n):
            for i in range(4):
                ptmp[k, i] = pads[k, i]
            h = eps * max(abs(pads[k, c]), 1e-6 if c < 2 else 1e-3)
            base[5, k] = h
            ptmp[k, c] += h
        st = _block_outputs(bp, bi, stations3, cosphi, sinphi, speed, pad_g, journal, ptmp, p2,
                            active2, work, out2, pivot_f, force, dpads, g1)
        if st > worst:
            worst = st
        for k in range(n):
            h = base[5, k]
            col = 4 * k + c
            dp[0, col] = (out2[k, OUT_FX] - base[0, k]) / h
            dp[1, col] = (out2[k, OUT_FY] - base[1, k]) / h
            dfp = (pivot_f[k] - base[2, k]) / h
            dft = (out2[k, OUT_FT] - base[3, k]) / h
            dp[2, col] = dfp * cosphi[k] - dft * sinphi[k]
            dp[3, col] = dfp * sinphi[k] + dft * cosphi[k]
            for r in range(4):
                row = 4 + 4 * k + r
                dp[row, col] = (g1[row] - g0[row]) / h
    return worst


@njit(cache=True)
def machine_jacobian(t, y, jac, mp, omega, two_zeta_omega, gyro, phij, hmat, minv_s, c_s, k_s,
                     pad_off, bps, bis, stations, cosphis, sinphis, p2s, actives, works, out2s,
                     pivot_fs, forces, jscr, gscr, dps, tmpq):
    """Jacobian df/dy (n_y, n_y) of `machine_rhs` at (t, y), assembled from the per-bearing local
    derivatives (module docstring). Scratch: jscr (n_b, 4 + 4 n_max, 4) journal derivatives,
    gscr (14, 4 + 4 n_max) (rows 0-1 outputs, 4 pad copy, 5 journal copy, 6 journal, 7 pad
    derivatives, 8-13 per-pad base values), dps (tuple per bearing of (4 + 4n, 4n)), tmpq (ns, n_y).
    Returns the worst film status."""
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
    journal = gscr[6]
    for b in range(nb):
        n = pivot_fs[b].shape[0]
        ng = 4 + 4 * n
        _journal_state(y, phij, hmat, b, m, ns, journal)
        off = pad_off[b]
        pads = y[off:off + 4 * n].reshape((n, 4))
        dj = jscr[b]
        dp = dps[b]
        st = bearing_local_jacobian(
            bps[b], bis[b], stations[b], cosphis[b], sinphis[b], w, mp[MP_PAD_G], journal, pads,
            p2s[b], actives[b], works[b], out2s[b], pivot_fs[b], forces[b],
            gscr[7, :4 * n].reshape((n, 4)), gscr[5, :4], gscr[4, :4 * n].reshape((n, 4)),
            gscr[0, :ng], gscr[1, :ng], gscr[8:14, :n],
            dj, dp)
        if st > worst:
            worst = st
        # chain rule: r = (Phi_b eta - H_b q, Phi_b etad - H_b qd); outputs rows g
        for gi in range(ng):
            # target row in the Jacobian / support scratch
            for c in range(4):
                d = dj[gi, c]
                if d == 0.0:
                    continue
                r = c % 2
                vel = c >= 2
                for i in range(m):
                    col = (o_etad + i) if vel else i
                    val = d * phij[b, r, i]
                    _scatter(jac, tmpq, gi, col, val, b, phij, hmat, m, ns, o_etad, off)
                for j in range(ns):
                    col = (o_qd + j) if vel else (o_q + j)
                    val = -d * hmat[b, r, j]
                    _scatter(jac, tmpq, gi, col, val, b, phij, hmat, m, ns, o_etad, off)
            for pc in range(4 * n):
                d = dp[gi, pc]
                if d != 0.0:
                    _scatter(jac, tmpq, gi, off + pc, d, b, phij, hmat, m, ns, o_etad, off)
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
            n = pivot_fs[b].shape[0]
            off = pad_off[b]
            for k in range(n):
                row = off + 4 * k + 2
                cph = cosphis[b][k]
                sph = sinphis[b][k]
                for j in range(ns):
                    coef = cph * hmat[b, 0, j] + sph * hmat[b, 1, j]
                    if coef != 0.0:
                        for col in range(ny):
                            jac[row, col] -= coef * jac[o_qd + j, col]
    return worst


@njit(cache=True)
def _scatter(jac, tmpq, gi, col, val, b, phij, hmat, m, ns, o_etad, off):
    """Add the derivative `val` of bearing-block output gi (w.r.t. state `col`) where it belongs:
    F_b -> modal rows through Phi_b^T, h_b -> support rows through H_b^T, pad rows directly."""
    if gi < 2:
        for i in range(m):
            jac[o_etad + i, col] += phij[b, gi, i] * val
    elif gi < 4:
        for j in range(ns):
            tmpq[j, col] += hmat[b, gi - 2, j] * val
    else:
        jac[off + gi - 4, col] += val


@njit(cache=True)
def machine_time_derivative(t, y, mp, unb, m, dfdt):
    """Explicit time derivative of `machine_rhs` (n_y,): only the unbalance load depends on t
    (through the shaft angle and speed); zero elsewhere. Central difference in t of the modal
    unbalance force (its only t-dependence), step 1e-7 of a revolution."""
    for i in range(dfdt.shape[0]):
        dfdt[i] = 0.0
    if unb.shape[0] == 0:
        return
    w, wdot, angle = speed_at(t, mp)
    h = 1e-7 * 2.0 * math.pi / max(w, 1e-6)
    sense = mp[MP_SENSE]
    for sgn in (1.0, -1.0):
        w2, wd2, a2 = speed_at(t + sgn * h, mp)
        _add_unbalance_modal(unb, w2, wd2, a2, sense, m, dfdt, m, sgn, 2.0 * h)


@dataclass(frozen=True)
class MachineLayout:
    """Index map of the machine state vector (module docstring)."""

    n_modes: int
    n_support: int
    pad_counts: tuple[int, ...]

    @property
    def pad_offsets(self) -> tuple[int, ...]:
        off, out = 2 * self.n_modes + 2 * self.n_support, []
        for n in self.pad_counts:
            out.append(off)
            off += 4 * n
        return tuple(out)

    @property
    def size(self) -> int:
        return 2 * self.n_modes + 2 * self.n_support + 4 * sum(self.pad_counts)


class MachineSystem:
    """Compiled-call arrays of a `rotor.Machine` with full bearing models at every support.

    MachineSystem(machine, speed [rad/s] or (omega_0, omega_1, alpha) ramp, unbalances=(),
    cutoff=None [rad/s] (default DEFAULT_CUTOFF_FACTOR = 80 x the top speed: linear response at
    the journals within 1 % of the full FE model, see DEFAULT_CUTOFF_FACTOR), cells=None,
    pad_gravity=9.80665).
    Attributes: modal (`rotor.ModalRotor`), blocks (one `system.BearingBlock` per bearing),
    layout (`MachineLayout`); `rhs(t, y)`, `rhs_into(t, y, dy)`, `kernel_args()`.
    Fixed housings and rigid casings are allowed; constant-coefficient supports are not (every
    support needs its `bearing` model).
    """

    def __init__(self, machine: Machine, speed, unbalances=(), cutoff: float | None = None,
                 cells: int | None = None, pad_gravity: float = 9.80665):
        if not isinstance(machine, Machine):
            raise InputError("machine", machine, "a tpjb.nonlinear.rotor.Machine")
        if np.ndim(speed) == 0:
            w0, w1, alpha = float(speed), float(speed), 0.0
        else:
            w0, w1, alpha = (float(v) for v in speed)
        if not (w0 > 0 and w1 > 0 and math.isfinite(alpha) and (alpha == 0 or (w1 - w0) / alpha > 0)):
            raise InputError("speed", speed, "Omega > 0, or (Omega_0 > 0, Omega_1 > 0, alpha) with "
                             "alpha of the sign of Omega_1 - Omega_0")
        for b in machine.bearings:
            if b.bearing is None:
                raise InputError(f"bearing {b.name!r}", None, "a full bearing model for the transient")
        senses = {b.bearing.rotation for b in machine.bearings}
        if len(senses) != 1:
            raise InputError("bearing rotation", senses, "the same turning sense at every bearing")
        self.machine = machine
        top = max(w0, w1)
        self.cutoff = DEFAULT_CUTOFF_FACTOR * top if cutoff is None else float(cutoff)
        self.modal = modes(machine.rotor, cutoff=self.cutoff)
        sup = assemble_supports(machine)
        lay = sup.layout
        nr = lay.n_rotor
        sl = slice(nr, lay.n_dof)
        ns = lay.n_dof - nr
        self.c_s = np.ascontiguousarray(sup.C[sl, sl])
        self.k_s = np.ascontiguousarray(sup.K[sl, sl])
        self.blocks = [BearingBlock(b.bearing, cells) for b in machine.bearings]
        Phi = self.modal.shapes
        self.phij = np.ascontiguousarray(np.stack(
            [Phi[[4 * b.station, 4 * b.station + 1], :] for b in machine.bearings]))
        self.hmat = np.ascontiguousarray(np.stack([h[:, sl] for h in lay.housing])) if ns else \
            np.zeros((len(machine.bearings), 2, 0))
        # supports' mass with the pads' tangential (and rigid-pivot radial) mass (module docstring)
        self.m_s = sup.M[sl, sl] + pad_housing_mass(self.blocks, self.hmat)
        self.minv_s = np.linalg.inv(self.m_s) if ns else np.zeros((0, 0))
        m = self.modal.n_modes
        rows = []
        for u in unbalances:
            rows.append(np.concatenate([[u.amount, u.phase], Phi[4 * u.station], Phi[4 * u.station + 1]]))
        self.unb = np.array(rows).reshape(len(rows), 2 + 2 * m)
        self.unbalance_stations = tuple(int(u.station) for u in unbalances)
        self.omega = np.ascontiguousarray(self.modal.frequencies)
        self.two_zeta_omega = 2.0 * self.modal.damping * self.modal.frequencies
        self.gyro = np.ascontiguousarray(self.modal.gyroscopic)
        self.grav = np.ascontiguousarray(self.modal.gravity)
        self.layout = MachineLayout(m, ns, tuple(b.n_pads for b in self.blocks))
        self.pad_off = np.array(self.layout.pad_offsets, dtype=np.int64)
        self.mp = np.array([w0, alpha, w1, float(senses.pop()), float(pad_gravity)])
        self.fm = np.zeros(m)
        self.fs = np.zeros(ns)
        self.journal = np.zeros(4)
        bl = self.blocks
        self._tuples = (tuple(b.bp for b in bl), tuple(b.bi for b in bl),
                        tuple(b.film.stations for b in bl), tuple(b.cosphi for b in bl),
                        tuple(b.sinphi for b in bl), tuple(b.film.pressure for b in bl),
                        tuple(b.film.active for b in bl), tuple(b.film.work for b in bl),
                        tuple(b.film.out for b in bl), tuple(b.pivot_f for b in bl),
                        tuple(b.force for b in bl))

    def kernel_args(self) -> tuple:
        """Arguments of `machine_rhs` after (t, y, dy)."""
        return (self.mp, self.omega, self.two_zeta_omega, self.gyro, self.grav, self.unb,
                self.phij, self.hmat, self.minv_s, self.c_s, self.k_s, self.pad_off,
                *self._tuples, self.fm, self.fs, self.journal)

    def rhs_into(self, t: float, y: np.ndarray, dy: np.ndarray) -> int:
        return machine_rhs(float(t), y, dy, *self.kernel_args())

    def rhs(self, t: float, y) -> np.ndarray:
        y = np.ascontiguousarray(y, dtype=float)
        dy = np.empty_like(y)
        machine_rhs(float(t), y, dy, *self.kernel_args())
        return dy

    def jacobian_args(self) -> tuple:
        """Arguments of `machine_jacobian` after (t, y, jac)."""
        if not hasattr(self, "_jac_scratch"):
            nmax = max(self.layout.pad_counts)
            nb = len(self.blocks)
            self._jac_scratch = (np.zeros((nb, 4 + 4 * nmax, 4)), np.zeros((14, 4 + 4 * nmax)),
                                 tuple(np.zeros((4 + 4 * b.n_pads, 4 * b.n_pads))
                                       for b in self.blocks),
                                 np.zeros((self.layout.n_support, self.layout.size)))
        return (self.mp, self.omega, self.two_zeta_omega, self.gyro, self.phij, self.hmat,
                self.minv_s, self.c_s, self.k_s, self.pad_off, *self._tuples, *self._jac_scratch)

    def jacobian_into(self, t: float, y: np.ndarray, jac: np.ndarray) -> int:
        """Structured forward-difference Jacobian into jac (n_y, n_y); returns the film status."""
        return machine_jacobian(float(t), y, jac, *self.jacobian_args())

    def jacobian(self, t: float, y, rel: float = 1e-7) -> np.ndarray:
        """Plain central-difference Jacobian (reference for tests; one RHS pair per column)."""
        y = np.asarray(y, dtype=float)
        C = min(b.clearance for b in self.blocks)
        w = self.mp[MP_OMEGA0]
        scale = np.full(y.size, C)
        m, ns = self.layout.n_modes, self.layout.n_support
        scale[m:2 * m] = C * w
        scale[2 * m + ns:2 * m + 2 * ns] = C * w
        for off, n in zip(self.layout.pad_offsets, self.layout.pad_counts):
            scale[off:off + 4 * n].reshape(n, 4)[:, 2:] *= w
            scale[off:off + 4 * n].reshape(n, 4)[:, 1::2] /= self.blocks[0].film.arm
        J = np.empty((y.size, y.size))
        for j in range(y.size):
            h = rel * scale[j]
            yp, ym = y.copy(), y.copy()
            yp[j] += h
            ym[j] -= h
            J[:, j] = (self.rhs(t, yp) - self.rhs(t, ym)) / (2 * h)
        return J

    def to_dict(self) -> dict:
        """Inputs as plain types (SI) for results metadata."""
        from tpjb.nonlinear.system import _bearing_dict

        m = self.machine
        return {"machine": m.name, "rotor": m.rotor.name, "n_stations": m.rotor.n_stations,
                "bearings": {b.name: {"station": b.station, **_bearing_dict(b.bearing)}
                             for b in m.bearings},
                "speed_profile": {"omega0_rad_s": float(self.mp[MP_OMEGA0]),
                                  "omega1_rad_s": float(self.mp[MP_OMEGA1]),
                                  "alpha_rad_s2": float(self.mp[MP_ALPHA])},
                "unbalances": [{"amount_kg_m": float(r[0]), "phase_rad": float(r[1])}
                               for r in self.unb],
                "unbalance_stations": list(self.unbalance_stations),
                "cutoff_rad_s": self.cutoff, "modes_rad_s": self.omega.tolist(),
                "modal_damping": self.modal.damping.tolist(), "pad_gravity_m_s2": float(self.mp[MP_PAD_G]),
                "cells": [b.cells for b in self.blocks], "casing": m.casing is not None}

    def journal_matrix(self) -> np.ndarray:
        """(n_b, 2, n_y) map J of the state to the journal centres relative to their housings:
        r_b = Phi_b eta - H_b q_s (modal and casing rows; zero elsewhere), r = J y [m]."""
        if not hasattr(self, "_jmat"):
            m, ns = self.layout.n_modes, self.layout.n_support
            jmat = np.zeros((len(self.blocks), 2, self.layout.size))
            jmat[:, :, :m] = self.phij
            jmat[:, :, 2 * m:2 * m + ns] = -self.hmat
            self._jmat = jmat
        return self._jmat

    def journal_positions(self, y) -> np.ndarray:
        """(n_b, 2) journal centre relative to its housing [m] (`journal_matrix` applied to y)."""
        return self.journal_matrix() @ np.asarray(y, dtype=float)
