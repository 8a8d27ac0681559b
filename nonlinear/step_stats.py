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

Refined extrema (machine runs of the fast integrator path; MachineStats.refine on)
----------------------------------------------------------------------------------
Taken at the accepted steps only, a maximum is missed by up to v (1 - cos(pi / N)) for a whirl
sampled N times a revolution (7.9e-3 v at N = 25): that sampling, not the error control, is
what a step cap of 1/100 revolution guarded. With the refinement on, each quantity's last three
step-end samples (journal radius, x, y and film force x, y per bearing; pivot load and least
film per pad) are kept, and where the middle one is a strict sampled extremum the extremum of
the parabola through the three (`parabola_extremum`) raises the revolution's maximum (or lowers
its minimum; a pivot load's minimum is kept >= 0, the Hertz law's range). A quadratic
interpolant is within max|v'''| d^3 / (9 sqrt 3) of a smooth v over samples spaced d (1.0e-3 of
a whirl's amplitude at N = 25; the vertex's own error is O(d^4):
tests/nonlinear/test_refined_extrema.py). The refined value belongs to the revolution of the
middle sample. The rattle spike, the unloaded time and the impact count are not refined (error
control makes the steps small at closures and separations). Off (the reference path, bearing-only
runs): the statistics are bit for bit those of the step ends. A checkpoint of a run with the
refinement on carries the two held samples (`runs.MachineIntegrator`).

Packing (namedtuples: attribute names in Python, unpacked by position in the kernels)
-----------------------------------------------------------------------------------
    PadStats(pads (N_PAD_STATS, n_rev, n_pads), episode int64 (n_pads,) EPISODE_* states,
             episode_max (2, n_pads) rows EM_*)
    BearingStats(t0 [s], period T [s], journal (n_rev, N_J), pads PadStats)
    MachineStats(rev_time (n_rev,), rev_speed (n_rev,), journal (n_rev, n_b, N_MJ), pads PadStats,
                 contact ContactStats, refine (flags (N_RF,), values (3, n_q)): "Refined extrema")
    BearingRecords(t (n_rec,), state (n_rec, n_y), pivot_load (n_rec, n_pads),
                   h_min (n_rec, n_pads), film_force (n_rec, 2))
    MachineRecords(t, speed (n_rec,), state, pivot_load, h_min (n_rec, n_pads_total),
                   film_force (n_rec, 2 n_b))

The record fields are named as the fields of the result objects (`tpjb.nonlinear.results`).
`pad_stats`, `bearing_stats`, `machine_stats` build the statistics with the sentinel values the
extrema start from (max -> -inf, min -> +inf, counts -> 0, rev_time -> -1); `records(cls, n_rec,
**columns)` the record buffers.

Asperity contact events (pads of bearings with `Bearing.contact`; `contact_step`)
-------------------------------------------------------------------------------
A contact event of a pad is an unbroken run of accepted steps at which its asperity load
(`film.OUT_CONTACT`, int p_a dA) is above zero (the law is exactly zero for h > 6 sigma:
`tpjb.nonlinear.asperity`). Per event: bearing and pad, start and end (the first and the last
accepted step in contact: time [s] and shaft speed [rad/s]), least film thickness over sigma
h_min / sigma (negative: the mean planes interpenetrate), peak asperity pressure [Pa] and its
time, peak asperity load [N], contact impulse int (int p_a dA) dt [N s], friction energy
int mu_b |U| (int p_a dA) dt [J] (|U| = Omega R, the sliding speed), peak friction torque on the
journal R mu_b int p_a dA [N m]; the integrals by the trapezoidal rule over the accepted steps,
from the last step before the event to the first after it (the load is zero at both). Columns
EV_* of `events`; an event still in contact when the run ends (or stops) is reported with
EV_OPEN = 1, the one that reached the damage limit with EV_DAMAGE = 1.
Damage limit: at an accepted step where a pad's peak asperity pressure exceeds its bearing's
flow pressure (`AsperityContact.flow_pressure`, a wiped babbitt) `contact_step` returns 1 (the
integrator's stop hook: RUN_DAMAGE) and `damage` (rows DMG_*) names the pad, time, speed and
pressures.

    ContactStats(params (N_CP, n_pads) rows CP_*, open (N_OPEN, n_pads) rows O_* (the event in
                 progress of every pad), events (max_events, N_EV), count int64[2] (events
                 completed, of them stored), damage (N_DMG,))

built by `contact_stats(blocks, max_events)` (no pad with a contact model: params CP_ON = 0
everywhere, nothing is ever recorded).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from tpjb.nonlinear.film import (OUT_CONTACT, OUT_FR, OUT_FRICTION, OUT_FX, OUT_FY, OUT_HMIN,
                                 OUT_PA_MAX)
from tpjb.nonlinear.machine_system import journal_state, speed_at
from tpjb.nonlinear.system import (BP_CONTACT_FLOW, BP_CONTACT_KE, BP_CONTACT_SIGMA, BP_R,
                                   FORCE_FX, FORCE_FY, JOURNAL_X, JOURNAL_Y, W_OUT)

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
BearingStats = namedtuple("BearingStats", "t0 period journal pads contact")
MachineStats = namedtuple("MachineStats", "rev_time rev_speed journal pads contact refine")
# refinement of the sampled extrema (`machine_step_stats`, "Refined extrema" in the module
# docstring): refine = (flags float64[N_RF], values float64[3, n_q]); flags RF_ON (1: on),
# RF_COUNT (samples held, 0..2), RF_T0 / RF_T1 the times [s] of the two held samples, RF_REV1
# the revolution of the later one; values rows: the samples k-1, k and the new one k+1; per
# bearing b the quantities 5 b + Q_* (journal radius, x, y, film force x, y), then per pad
# column kk 5 n_b + 2 kk + (Q_PIVOT, Q_HMIN)
RF_ON, RF_COUNT, RF_T0, RF_T1, RF_REV1 = range(5)
N_RF = 5
Q_R, Q_X, Q_Y, Q_FX, Q_FY = range(5)
N_QB = 5
Q_PIVOT, Q_HMIN = range(2)
N_QP = 2
ContactStats = namedtuple("ContactStats", "params open events count damage")
# contact statistics: per-pad parameters (rows of params): contact model on (1) / off (0), flow
# pressure [Pa], journal radius [m], roughness sigma [m], bearing index, pad index in the bearing
CP_ON, CP_FLOW, CP_RADIUS, CP_SIGMA, CP_BEARING, CP_PAD = range(6)
N_CP = 6
# the event in progress (rows of open): in contact (1/0), start time [s] and speed [rad/s], last
# time and speed in contact, least h [m], peak p_a [Pa] and its time, peak load [N], impulse
# [N s], friction energy [J], peak friction torque [N m], load [N] and friction power [W] at the
# previous accepted step
(O_ACTIVE, O_T_START, O_W_START, O_T_LAST, O_W_LAST, O_HMIN, O_PMAX, O_T_PEAK, O_FMAX, O_IMPULSE,
 O_ENERGY, O_TORQUE, O_F_PREV, O_P_PREV) = range(14)
N_OPEN = 14
# columns of an event row
(EV_BEARING, EV_PAD, EV_T_START, EV_T_END, EV_SPEED_START, EV_SPEED_END, EV_HSIG_MIN, EV_PA_MAX,
 EV_T_PEAK, EV_FORCE_MAX, EV_IMPULSE, EV_FRICTION_ENERGY, EV_TORQUE_MAX, EV_OPEN,
 EV_DAMAGE) = range(15)
N_EV = 15
EVENT_COLUMNS = ("bearing", "pad", "t_start_s", "t_end_s", "speed_start_rad_s", "speed_end_rad_s",
                 "h_min_over_sigma", "peak_asperity_pressure_Pa", "t_peak_s", "peak_load_N",
                 "impulse_N_s", "friction_energy_J", "peak_friction_torque_N_m", "open",
                 "damage")
# damage record: reached (0/1), pad column, time [s], speed [rad/s], peak p_a [Pa], flow pressure
DMG_FLAG, DMG_COLUMN, DMG_T, DMG_SPEED, DMG_PMAX, DMG_FLOW = range(6)
N_DMG = 6
# event rows kept per run (beyond, events are counted but not stored)
MAX_EVENTS = 20000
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


def contact_stats(blocks, max_events: int = MAX_EVENTS) -> ContactStats:
    """Empty contact statistics of the pads of `blocks` (`system.BearingBlock`s, in order: the
    pad columns of the statistics); a pad counts when its bearing has a contact model
    (BP_CONTACT_KE > 0)."""
    cols = []
    for b, blk in enumerate(blocks):
        on = blk.bp[BP_CONTACT_KE] > 0.0
        for k in range(blk.n_pads):
            cols.append((1.0 if on else 0.0, blk.bp[BP_CONTACT_FLOW], blk.bp[BP_R],
                         blk.bp[BP_CONTACT_SIGMA] if on else 1.0, float(b), float(k)))
    params = np.ascontiguousarray(np.array(cols, dtype=float).reshape(-1, N_CP).T)
    n = params.shape[1]
    return ContactStats(params, np.zeros((N_OPEN, n)), np.zeros((int(max_events), N_EV)),
                        np.zeros(2, dtype=np.int64), np.zeros(N_DMG))


def has_contact(cst: ContactStats) -> bool:
    """True when some pad of the statistics has a contact model."""
    return bool(np.any(cst.params[CP_ON] != 0.0))


def bearing_stats(t0: float, period: float, n_rev: int, n_pads: int,
                  contact: ContactStats | None = None) -> BearingStats:
    """Empty bearing-only statistics, revolutions of period T [s] from t0 [s]; `contact` the
    contact statistics (`contact_stats`; default none)."""
    journal = np.zeros((n_rev, N_J))
    journal[:, [J_XMIN, J_YMIN]] = np.inf
    journal[:, [J_XMAX, J_YMAX]] = -np.inf
    return BearingStats(float(t0), float(period), journal, pad_stats(n_rev, n_pads),
                        _contact_or_none(contact, n_pads))


def machine_stats(n_rev: int, n_bearings: int, n_pads: int,
                  contact: ContactStats | None = None, refine: bool = False) -> MachineStats:
    """Empty machine statistics (rev_time = -1: revolution not reached); `refine`: the sampled
    extrema refined between steps (module docstring, "Refined extrema")."""
    journal = np.zeros((n_rev, n_bearings, N_MJ))
    journal[:, :, [MJ_RMAX, MJ_XMAX, MJ_YMAX, MJ_FXMAX, MJ_FYMAX]] = -np.inf
    journal[:, :, [MJ_XMIN, MJ_YMIN, MJ_FXMIN, MJ_FYMIN]] = np.inf
    flags = np.zeros(N_RF)
    flags[RF_ON] = 1.0 if refine else 0.0
    values = np.zeros((3, N_QB * n_bearings + N_QP * n_pads))
    return MachineStats(np.full(n_rev, -1.0), np.zeros(n_rev), journal,
                        pad_stats(n_rev, n_pads), _contact_or_none(contact, n_pads),
                        (flags, values))


def _contact_or_none(contact, n_pads: int) -> ContactStats:
    if contact is not None:
        return contact
    params = np.zeros((N_CP, n_pads))
    params[CP_SIGMA] = 1.0
    return ContactStats(params, np.zeros((N_OPEN, n_pads)), np.zeros((1, N_EV)),
                        np.zeros(2, dtype=np.int64), np.zeros(N_DMG))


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
# asperity contact events (shared by both problems)
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def _close_event(cst, kk):
    """Store the event in progress of pad column kk (if there is room) and count it."""
    params, op, events, count, damage = cst
    if count[1] < events.shape[0]:
        _event_row(cst, kk, events[count[1]], 0.0)
        count[1] += 1
    count[0] += 1
    op[O_ACTIVE, kk] = 0.0


@njit(cache=True)
def _event_row(cst, kk, row, still_open):
    """Write the event in progress of pad column kk into `row` (EV_* columns)."""
    params, op, events, count, damage = cst
    row[EV_BEARING] = params[CP_BEARING, kk]
    row[EV_PAD] = params[CP_PAD, kk]
    row[EV_T_START] = op[O_T_START, kk]
    row[EV_T_END] = op[O_T_LAST, kk]
    row[EV_SPEED_START] = op[O_W_START, kk]
    row[EV_SPEED_END] = op[O_W_LAST, kk]
    row[EV_HSIG_MIN] = op[O_HMIN, kk] / params[CP_SIGMA, kk]
    row[EV_PA_MAX] = op[O_PMAX, kk]
    row[EV_T_PEAK] = op[O_T_PEAK, kk]
    row[EV_FORCE_MAX] = op[O_FMAX, kk]
    row[EV_IMPULSE] = op[O_IMPULSE, kk]
    row[EV_FRICTION_ENERGY] = op[O_ENERGY, kk]
    row[EV_TORQUE_MAX] = op[O_TORQUE, kk]
    row[EV_OPEN] = still_open
    row[EV_DAMAGE] = 1.0 if damage[DMG_FLAG] != 0.0 and damage[DMG_COLUMN] == kk else 0.0


@njit(cache=True)
def contact_step(t, h, w, kk0, out2, cst):
    """Contact-event bookkeeping (module docstring) of one bearing's pads (columns kk0 ...) at
    an accepted step of length h [s] ending at t [s], shaft speed w [rad/s], from the film
    outputs out2 (n, OUT_SIZE) of (t, y). Returns 1 when a pad's peak asperity pressure exceeds
    its flow pressure (the damage limit; recorded in cst.damage, first pad only), else 0."""
    params, op, events, count, damage = cst
    stop = 0
    for k in range(out2.shape[0]):
        kk = kk0 + k
        if params[CP_ON, kk] == 0.0:
            continue
        f = out2[k, OUT_CONTACT]
        p = out2[k, OUT_PA_MAX]
        torque = params[CP_RADIUS, kk] * out2[k, OUT_FRICTION]
        power = torque * abs(w)
        if op[O_ACTIVE, kk] != 0.0:
            op[O_IMPULSE, kk] += 0.5 * (op[O_F_PREV, kk] + f) * h
            op[O_ENERGY, kk] += 0.5 * (op[O_P_PREV, kk] + power) * h
        elif f > 0.0:
            op[O_ACTIVE, kk] = 1.0
            op[O_T_START, kk] = t
            op[O_W_START, kk] = w
            op[O_HMIN, kk] = math.inf
            op[O_PMAX, kk] = 0.0
            op[O_T_PEAK, kk] = t
            op[O_FMAX, kk] = 0.0
            op[O_TORQUE, kk] = 0.0
            op[O_IMPULSE, kk] = 0.5 * (op[O_F_PREV, kk] + f) * h
            op[O_ENERGY, kk] = 0.5 * (op[O_P_PREV, kk] + power) * h
        op[O_F_PREV, kk] = f
        op[O_P_PREV, kk] = power
        if op[O_ACTIVE, kk] == 0.0:
            continue
        if not f > 0.0:                     # left contact at this step: the event ends
            _close_event(cst, kk)
            continue
        op[O_T_LAST, kk] = t
        op[O_W_LAST, kk] = w
        hm = out2[k, OUT_HMIN]
        if hm < op[O_HMIN, kk]:
            op[O_HMIN, kk] = hm
        if p > op[O_PMAX, kk]:
            op[O_PMAX, kk] = p
            op[O_T_PEAK, kk] = t
        if f > op[O_FMAX, kk]:
            op[O_FMAX, kk] = f
        if torque > op[O_TORQUE, kk]:
            op[O_TORQUE, kk] = torque
        if p > params[CP_FLOW, kk] and damage[DMG_FLAG] == 0.0:
            damage[DMG_FLAG] = 1.0
            damage[DMG_COLUMN] = kk
            damage[DMG_T] = t
            damage[DMG_SPEED] = w
            damage[DMG_PMAX] = p
            damage[DMG_FLOW] = params[CP_FLOW, kk]
            stop = 1
    return stop


def contact_events(cst: ContactStats) -> np.ndarray:
    """Every event so far (n, N_EV): the completed ones stored, then the events in progress
    (EV_OPEN = 1), in pad-column order."""
    stored = cst.events[:int(cst.count[1])].copy()
    open_cols = np.flatnonzero(cst.open[O_ACTIVE] != 0.0)
    rows = np.zeros((open_cols.size, N_EV))
    for i, kk in enumerate(open_cols):
        _event_row.py_func(cst, int(kk), rows[i], 1.0)     # plain Python: no extra compile
    return np.concatenate([stored, rows]) if rows.size else stored


# ------------------------------------------------------------------------------------------------
# bearing-only system
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def bearing_step_stats(t, h, y, stats, pivot_f, out2, speed):
    """Per-revolution statistics (revolution = floor((t - t0) / T)) at an accepted step ending at
    (t, y); pivot_f (n,), out2 (n, OUT_SIZE) the evaluation at (t, y); stats `BearingStats`;
    speed Omega [rad/s]. Contact events (`contact_step`) at every step; returns its damage flag
    (1: stop)."""
    t0, period, jst, pads_stats, cst = stats
    stop = contact_step(t, h, speed, 0, out2, cst)
    n_rev = jst.shape[0]
    rev = int(math.floor((t - t0) / period * (1.0 + 1e-12)))
    if rev < 0 or rev >= n_rev:
        return stop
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
    return stop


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
    stats `MachineStats`. Contact events (`contact_step`) at every step; with the refinement on,
    the extrema of the step before are refined (`_refine_extrema`). Returns the damage flag
    (1: stop)."""
    mp, omega, two_zeta_omega, gyro, grav, unb, phij = rotor
    rev_time, rev_speed, mjst, pads_stats, cst, refine = stats
    w, wdot, angle = speed_at(t, mp)
    stop = 0
    kk = 0
    for b in range(len(works)):
        out2 = works[b][W_OUT]
        if contact_step(t, h, w, kk, out2, cst) != 0:
            stop = 1
        kk += out2.shape[0]
    rev = int(math.floor(angle / (2.0 * math.pi) * (1.0 + 1e-12)))
    if rev < 0 or rev >= mjst.shape[0]:
        return stop
    if rev_time[rev] < 0.0:
        rev_time[rev] = t
        rev_speed[rev] = w
    m = phij.shape[2]
    ns = hmat.shape[2]
    flags, qv = refine
    nb = phij.shape[0]
    kk = 0
    for b in range(nb):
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
        if flags[RF_ON] != 0.0:
            q = N_QB * b
            qv[2, q + Q_R] = r
            qv[2, q + Q_X] = x
            qv[2, q + Q_Y] = yy
            qv[2, q + Q_FX] = force[FORCE_FX]
            qv[2, q + Q_FY] = force[FORCE_FY]
            for k in range(pivot_f.shape[0]):
                q = N_QB * nb + N_QP * (kk + k)
                qv[2, q + Q_PIVOT] = pivot_f[k]
                qv[2, q + Q_HMIN] = out2[k, OUT_HMIN]
        kk += pivot_f.shape[0]
    if flags[RF_ON] != 0.0:
        _refine_extrema(t, rev, nb, kk, flags, qv, mjst, pads_stats[0])
    return stop


@njit(cache=True)
def parabola_extremum(t0, v0, t1, v1, t2, v2, sense):
    """The extremum of the parabola through (t0, v0), (t1, v1), (t2, v2) (t0 < t1 < t2) when v1
    is a strict sampled extremum of that kind (sense = 1: v1 > v0, v1 >= v2, concave parabola, a
    maximum; sense = -1: the mirror, a minimum) and the parabola's vertex lies in [t0, t2];
    else v1. Newton form: p(t) = v0 + d1 (t - t0) + a (t - t0)(t - t1), d1 = (v1 - v0) / (t1 -
    t0), a = ((v2 - v1) / (t2 - t1) - d1) / (t2 - t0); vertex t* = (t0 + t1) / 2 - d1 / (2 a)."""
    u0 = sense * v0
    u1 = sense * v1
    u2 = sense * v2
    if not (u1 > u0 and u1 >= u2):
        return v1
    d1 = (v1 - v0) / (t1 - t0)
    a = ((v2 - v1) / (t2 - t1) - d1) / (t2 - t0)
    if not sense * a < 0.0:
        return v1
    ts = 0.5 * (t0 + t1) - d1 / (2.0 * a)
    if ts < t0 or ts > t2:
        return v1
    return v0 + d1 * (ts - t0) + a * (ts - t0) * (ts - t1)


@njit(cache=True)
def _refine_extrema(t, rev, nb, npads, flags, qv, mjst, pst):
    """With the samples k-1, k (held) and k + 1 (this step, qv row 2): where sample k is a
    strict extremum of a quantity, the extremum of the parabola through the three
    (`parabola_extremum`) raises (lowers) its revolution's maximum (minimum); then the samples
    shift (k, k+1 held)."""
    if flags[RF_COUNT] >= 2.0:
        t0 = flags[RF_T0]
        t1 = flags[RF_T1]
        r1 = int(flags[RF_REV1])
        if 0 <= r1 < mjst.shape[0] and t0 < t1 < t:
            for b in range(nb):
                q = N_QB * b
                st = mjst[r1, b]
                st[MJ_RMAX] = max(st[MJ_RMAX], _vertex(q + Q_R, t0, t1, t, qv, 1.0))
                st[MJ_XMAX] = max(st[MJ_XMAX], _vertex(q + Q_X, t0, t1, t, qv, 1.0))
                st[MJ_XMIN] = min(st[MJ_XMIN], _vertex(q + Q_X, t0, t1, t, qv, -1.0))
                st[MJ_YMAX] = max(st[MJ_YMAX], _vertex(q + Q_Y, t0, t1, t, qv, 1.0))
                st[MJ_YMIN] = min(st[MJ_YMIN], _vertex(q + Q_Y, t0, t1, t, qv, -1.0))
                st[MJ_FXMAX] = max(st[MJ_FXMAX], _vertex(q + Q_FX, t0, t1, t, qv, 1.0))
                st[MJ_FXMIN] = min(st[MJ_FXMIN], _vertex(q + Q_FX, t0, t1, t, qv, -1.0))
                st[MJ_FYMAX] = max(st[MJ_FYMAX], _vertex(q + Q_FY, t0, t1, t, qv, 1.0))
                st[MJ_FYMIN] = min(st[MJ_FYMIN], _vertex(q + Q_FY, t0, t1, t, qv, -1.0))
            for kk in range(npads):
                q = N_QB * nb + N_QP * kk
                pst[P_MAX, r1, kk] = max(pst[P_MAX, r1, kk],
                                         _vertex(q + Q_PIVOT, t0, t1, t, qv, 1.0))
                pst[P_MIN, r1, kk] = min(pst[P_MIN, r1, kk],
                                         max(0.0, _vertex(q + Q_PIVOT, t0, t1, t, qv, -1.0)))
                pst[P_HMIN, r1, kk] = min(pst[P_HMIN, r1, kk],
                                          _vertex(q + Q_HMIN, t0, t1, t, qv, -1.0))
    for q in range(qv.shape[1]):
        qv[0, q] = qv[1, q]
        qv[1, q] = qv[2, q]
    flags[RF_T0] = flags[RF_T1]
    flags[RF_T1] = t
    flags[RF_REV1] = rev
    flags[RF_COUNT] = min(2.0, flags[RF_COUNT] + 1.0)


@njit(cache=True)
def _vertex(q, t0, t1, t2, qv, sense):
    return parabola_extremum(t0, qv[0, q], t1, qv[1, q], t2, qv[2, q], sense)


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
