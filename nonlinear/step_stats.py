"""Per-step statistics and uniform records of a transient run (compiled, allocation-free).

The integrator (`tpjb.nonlinear.integrate.rosenbrock`) calls, after every accepted step, the
problem's statistics kernel with the state at the step end, and at every output time its record
kernel. The right-hand side evaluation that accepted the step was made at exactly that state, so
the film outputs (`out2`, `film.OUT_*` columns), pivot loads and film forces it left in the work
arrays are the ones of (t, y): nothing is re-evaluated here.

Per-revolution statistics (every step, not only at records)
-----------------------------------------------------------
Pads, one column per pad (the machine: bearings in order, their pads in order), array
pads float64[N_PAD_STATS, n_rev, n_pads] with rows P_*:

    P_MAX, P_MIN        largest / smallest pivot load f [N]
    P_UNLOADED          time with the pivot unloaded (f = 0 exactly: Hertz separation) [s]
    P_IMPACTS           closures f = 0 -> f > 0 [count]
    P_SPIKE             the largest rattle spike [N]: the first local maximum of f after a closure
                        (the impact peak), taken at the accepted steps (`pad_episode`)
    P_HMIN              minimum film thickness of the pad [m]
    P_SPIKE_EXCESS      that spike's excess f - F_r over the film's radial load on the pad [N]

Error control resolves the closures: the Hertz law's unbounded curvature at a = 0 forces small
steps there, so the spike is taken from steps of the size the impact needs.
Bearing-only journal, journal float64[n_rev, N_J] (columns J_*: largest radius, x min/max, y
min/max [m]); revolution = floor((t - t0) / T). Machine journals, journal float64[n_rev, n_b,
N_MJ] (columns MJ_*: the same relative to the housing [m], and the film force F_x / F_y min/max
[N]); revolution = floor(shaft angle / 2 pi), with rev_time / rev_speed (n_rev,) the time [s] and
speed [rad/s] of the revolution's first step (rev_time < 0: not reached yet).

Packing (namedtuples: attribute names in Python, unpacked by position in the kernels)
-----------------------------------------------------------------------------------
    PadStats(pads (N_PAD_STATS, n_rev, n_pads), episode int64 (n_pads,) EPISODE_* states,
             episode_max (2, n_pads) rows EM_*)
    BearingStats(t0 [s], period T [s], journal (n_rev, N_J), pads PadStats)
    MachineStats(rev_time (n_rev,), rev_speed (n_rev,), journal (n_rev, n_b, N_MJ), pads PadStats)
    BearingRecords(t (n_rec,), state (n_rec, n_y), pivot_load (n_rec, n_pads),
                   h_min (n_rec, n_pads), film_force (n_rec, 2))
    MachineRecords(t, speed (n_rec,), state, pivot_load, h_min (n_rec, n_pads_total),
                   film_force (n_rec, 2 n_b))

The record fields are named as the fields of the result objects (`tpjb.nonlinear.results`).
`pad_stats`, `bearing_stats`, `machine_stats` build the statistics with the sentinel values the
extrema start from (max -> -inf, min -> +inf, counts -> 0, rev_time -> -1); `records(cls, n_rec,
**columns)` the record buffers.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from tpjb.nonlinear.film import OUT_FR, OUT_FX, OUT_FY, OUT_HMIN
from tpjb.nonlinear.machine_system import journal_state, speed_at
from tpjb.nonlinear.system import FORCE_FX, FORCE_FY, JOURNAL_X, JOURNAL_Y

# per-revolution pad statistics (rows of the 3-D array [stat, rev, pad])
P_MAX, P_MIN, P_UNLOADED, P_IMPACTS, P_SPIKE, P_HMIN, P_SPIKE_EXCESS = range(7)
N_PAD_STATS = 7
# bearing-only journal statistics (columns)
J_RMAX, J_XMIN, J_XMAX, J_YMIN, J_YMAX = range(5)
N_J = 5
# machine: per revolution and bearing, journal (relative to the housing) and film force (columns)
MJ_RMAX, MJ_XMIN, MJ_XMAX, MJ_YMIN, MJ_YMAX, MJ_FXMIN, MJ_FXMAX, MJ_FYMIN, MJ_FYMAX = range(9)
N_MJ = 9
PadStats = namedtuple("PadStats", "pads episode episode_max")
BearingStats = namedtuple("BearingStats", "t0 period journal pads")
MachineStats = namedtuple("MachineStats", "rev_time rev_speed journal pads")
BearingRecords = namedtuple("BearingRecords", "t state pivot_load h_min film_force")
MachineRecords = namedtuple("MachineRecords", "t speed state pivot_load h_min film_force")
# contact-episode states of a pivot (`pad_episode`)
EPISODE_UNLOADED, EPISODE_RISING, EPISODE_LOADED = 0, 1, 2
# rows of episode_max: the previous step's pivot load and film radial load while rising
EM_LOAD, EM_FILM = 0, 1


def pad_stats(n_rev: int, n_pads: int) -> PadStats:
    """Empty pad statistics: extrema at -inf / +inf, counts and times 0, every pivot unloaded."""
    pads = np.zeros((N_PAD_STATS, n_rev, n_pads))
    pads[P_MAX] = -np.inf
    pads[P_MIN] = np.inf
    pads[P_HMIN] = np.inf
    return PadStats(pads, np.zeros(n_pads, dtype=np.int64), np.zeros((2, n_pads)))


def bearing_stats(t0: float, period: float, n_rev: int, n_pads: int) -> BearingStats:
    """Empty bearing-only statistics, revolutions of period T [s] from t0 [s]."""
    journal = np.zeros((n_rev, N_J))
    journal[:, [J_XMIN, J_YMIN]] = np.inf
    journal[:, [J_XMAX, J_YMAX]] = -np.inf
    return BearingStats(float(t0), float(period), journal, pad_stats(n_rev, n_pads))


def machine_stats(n_rev: int, n_bearings: int, n_pads: int) -> MachineStats:
    """Empty machine statistics (rev_time = -1: revolution not reached)."""
    journal = np.zeros((n_rev, n_bearings, N_MJ))
    journal[:, :, [MJ_RMAX, MJ_XMAX, MJ_YMAX, MJ_FXMAX, MJ_FYMAX]] = -np.inf
    journal[:, :, [MJ_XMIN, MJ_YMIN, MJ_FXMIN, MJ_FYMIN]] = np.inf
    return MachineStats(np.full(n_rev, -1.0), np.zeros(n_rev), journal,
                        pad_stats(n_rev, n_pads))


def records(cls, n_rec: int, **columns: int):
    """Zeroed record buffers of the namedtuple class cls (BearingRecords / MachineRecords): field
    f gets shape (n_rec,) or (n_rec, columns[f])."""
    return cls(*(np.zeros((n_rec, columns[f]) if f in columns else n_rec) for f in cls._fields))


# ------------------------------------------------------------------------------------------------
# pad statistics (shared by both problems)
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def pad_episode(f, fr, h, rev, kk, pst, in_episode, episode_max):
    """Contact-episode bookkeeping of pad column kk at an accepted step (pivot load f [N], film
    radial force on the pad fr [N], step h [s], revolution rev).

    in_episode[kk]: EPISODE_UNLOADED pivot unloaded; EPISODE_RISING closed (a closure f = 0 ->
    f > 0 was seen) and the load still rising; EPISODE_LOADED loaded but not tracking (loaded at
    the start, or this episode's spike found). episode_max (2, n): the previous step's f and fr
    (rows EM_LOAD, EM_FILM) while rising.
    Rattle spike = the first local maximum of f after a closure, at the integrator's accepted
    steps: the previous step's load when f first falls (or the pivot unloads again). Its excess
    over the quasi-static load is f - F_r at that instant: with a massless pad the pivot would
    carry exactly the film's radial load F_r, so f - F_r = -M_pad (xi'' + X_H'' + g_p sin phi_k)
    is the pad's inertial (impact) part of the pivot load. pst[P_SPIKE] / pst[P_SPIKE_EXCESS]
    keep the largest spike of the revolution and that spike's excess.
    """
    state = in_episode[kk]
    if f > 0.0:
        if state == EPISODE_UNLOADED:
            in_episode[kk] = EPISODE_RISING
            pst[P_IMPACTS, rev, kk] += 1.0
            episode_max[EM_LOAD, kk] = f
            episode_max[EM_FILM, kk] = fr
        elif state == EPISODE_RISING:
            if f < episode_max[EM_LOAD, kk]:
                _spike(rev, kk, pst, episode_max)
                in_episode[kk] = EPISODE_LOADED
            else:
                episode_max[EM_LOAD, kk] = f
                episode_max[EM_FILM, kk] = fr
    else:
        pst[P_UNLOADED, rev, kk] += h
        if state == EPISODE_RISING:
            _spike(rev, kk, pst, episode_max)
        in_episode[kk] = EPISODE_UNLOADED


@njit(cache=True)
def _spike(rev, kk, pst, episode_max):
    """Record the spike held in episode_max[:, kk] when it is the revolution's largest."""
    if episode_max[EM_LOAD, kk] > pst[P_SPIKE, rev, kk]:
        pst[P_SPIKE, rev, kk] = episode_max[EM_LOAD, kk]
        pst[P_SPIKE_EXCESS, rev, kk] = episode_max[EM_LOAD, kk] - episode_max[EM_FILM, kk]


@njit(cache=True)
def _pad_stats(rev, kk0, h, pivot_f, out2, pads_stats):
    """Pad statistics of one bearing's pads (columns kk0 ...) at an accepted step."""
    pst, in_episode, episode_max = pads_stats
    for k in range(pivot_f.shape[0]):
        kk = kk0 + k
        f = pivot_f[k]
        if f > pst[P_MAX, rev, kk]:
            pst[P_MAX, rev, kk] = f
        if f < pst[P_MIN, rev, kk]:
            pst[P_MIN, rev, kk] = f
        hm = out2[k, OUT_HMIN]
        if hm < pst[P_HMIN, rev, kk]:
            pst[P_HMIN, rev, kk] = hm
        pad_episode(f, out2[k, OUT_FR], h, rev, kk, pst, in_episode, episode_max)


# ------------------------------------------------------------------------------------------------
# bearing-only system
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def bearing_step_stats(t, h, y, stats, pivot_f, out2):
    """Per-revolution statistics (revolution = floor((t - t0) / T)) at an accepted step ending at
    (t, y); pivot_f (n,), out2 (n, OUT_SIZE) the evaluation at (t, y); stats `BearingStats`."""
    t0, period, jst, pads_stats = stats
    n_rev = jst.shape[0]
    rev = int(math.floor((t - t0) / period * (1.0 + 1e-12)))
    if rev < 0 or rev >= n_rev:
        return
    x = y[JOURNAL_X]
    yy = y[JOURNAL_Y]
    r = math.sqrt(x * x + yy * yy)
    if r > jst[rev, J_RMAX]:
        jst[rev, J_RMAX] = r
    if x < jst[rev, J_XMIN]:
        jst[rev, J_XMIN] = x
    if x > jst[rev, J_XMAX]:
        jst[rev, J_XMAX] = x
    if yy < jst[rev, J_YMIN]:
        jst[rev, J_YMIN] = yy
    if yy > jst[rev, J_YMAX]:
        jst[rev, J_YMAX] = yy
    _pad_stats(rev, 0, h, pivot_f, out2, pads_stats)


@njit(cache=True)
def bearing_record(i, t, y, records, pivot_f, out2):
    """Record i of the bearing-only run (`BearingRecords`) from the evaluation at (t, y); False
    (nothing written) when the buffers are full."""
    rec_t, rec_y, rec_piv, rec_hmin, rec_ff = records
    if i >= rec_t.shape[0]:
        return False
    rec_t[i] = t
    for j in range(y.shape[0]):
        rec_y[i, j] = y[j]
    fx = 0.0
    fy = 0.0
    for k in range(pivot_f.shape[0]):
        rec_piv[i, k] = pivot_f[k]
        rec_hmin[i, k] = out2[k, OUT_HMIN]
        fx += out2[k, OUT_FX]
        fy += out2[k, OUT_FY]
    rec_ff[i, FORCE_FX] = fx
    rec_ff[i, FORCE_FY] = fy
    return True


# ------------------------------------------------------------------------------------------------
# machine system
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def machine_step_stats(t, h, y, rotor, hmat, works, journal, stats):
    """Per-revolution statistics (revolution = floor(shaft angle / 2 pi)) at an accepted step
    ending at (t, y). rotor, hmat, works as `machine_system.machine_rhs`; journal (4,) scratch;
    stats `MachineStats`."""
    mp, omega, two_zeta_omega, gyro, grav, unb, phij = rotor
    rev_time, rev_speed, mjst, pads_stats = stats
    w, wdot, angle = speed_at(t, mp)
    rev = int(math.floor(angle / (2.0 * math.pi) * (1.0 + 1e-12)))
    if rev < 0 or rev >= mjst.shape[0]:
        return
    if rev_time[rev] < 0.0:
        rev_time[rev] = t
        rev_speed[rev] = w
    m = phij.shape[2]
    ns = hmat.shape[2]
    kk = 0
    for b in range(phij.shape[0]):
        journal_state(y, phij, hmat, b, m, ns, journal)
        x = journal[JOURNAL_X]
        yy = journal[JOURNAL_Y]
        r = math.sqrt(x * x + yy * yy)
        st = mjst[rev, b]
        if r > st[MJ_RMAX]:
            st[MJ_RMAX] = r
        st[MJ_XMIN] = min(st[MJ_XMIN], x)
        st[MJ_XMAX] = max(st[MJ_XMAX], x)
        st[MJ_YMIN] = min(st[MJ_YMIN], yy)
        st[MJ_YMAX] = max(st[MJ_YMAX], yy)
        p2, active2, work, out2, pivot_f, force = works[b]
        st[MJ_FXMIN] = min(st[MJ_FXMIN], force[FORCE_FX])
        st[MJ_FXMAX] = max(st[MJ_FXMAX], force[FORCE_FX])
        st[MJ_FYMIN] = min(st[MJ_FYMIN], force[FORCE_FY])
        st[MJ_FYMAX] = max(st[MJ_FYMAX], force[FORCE_FY])
        _pad_stats(rev, kk, h, pivot_f, out2, pads_stats)
        kk += pivot_f.shape[0]


@njit(cache=True)
def machine_record(i, t, y, mp, works, records):
    """Record i of the machine run (`MachineRecords`) from the evaluation at (t, y); False
    (nothing written) when the buffers are full."""
    rec_t, rec_w, rec_y, rec_piv, rec_hmin, rec_ff = records
    if i >= rec_t.shape[0]:
        return False
    w, wdot, angle = speed_at(t, mp)
    rec_t[i] = t
    rec_w[i] = w
    for j in range(y.shape[0]):
        rec_y[i, j] = y[j]
    kk = 0
    for b in range(len(works)):
        p2, active2, work, out2, pivot_f, force = works[b]
        rec_ff[i, 2 * b + FORCE_FX] = force[FORCE_FX]
        rec_ff[i, 2 * b + FORCE_FY] = force[FORCE_FY]
        for k in range(pivot_f.shape[0]):
            rec_piv[i, kk] = pivot_f[k]
            rec_hmin[i, kk] = out2[k, OUT_HMIN]
            kk += 1
    return True
