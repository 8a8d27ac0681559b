"""State layout and compiled right-hand side of the bearing block and of the bearing-only system.

Bearing block (reused by `tpjb.nonlinear.machine_system`)
---------------------------------------------------------
One bearing = n pads, each with the state row (xi_k, delta_k, xidot_k, deltadot_k) [m, rad, m/s,
rad/s] (`tpjb.nonlinear.bearing` conventions: xi outward along e_r(phi_k), relative to the housing;
delta counter-clockwise about the pivot contact). Given the journal state relative to the housing,
(x, y, vx, vy), the block

1. solves every pad's film (`tpjb.nonlinear.film.bearing_film`, from the instantaneous positions
   and velocities: squeeze included),
2. evaluates every pivot load f_k = f(a_k), a_k = xi_k (approach; `tpjb.nonlinear.pivot`, Hertz with
   exact separation), and the total force of the pads on the housing,

       H = sum_k [ f_k e_r(phi_k) + F_t,k e_t(phi_k) ],    e_t(phi) = (-sin phi, cos phi),

   F_t,k the film's tangential force on pad k (`film.OUT_FT`; M_film = -(R + t) F_t). A pad has
   no tangential DOF: its pivot (with the retainer / anti-rotation pin) holds it tangentially, so
   the film's tangential force reaches the housing through that constraint. With an asperity
   contact model (`Bearing.contact`) F_r, F_t, M and the journal force include the asperity
   pressure and its boundary friction (`tpjb.nonlinear.asperity`): the friction drag on a pad,
   mu_b p_a along the sliding, enters F_t and so reaches the housing by the same route, and its
   moment about the pivot (lever R - (R + t) cos(theta - phi)) enters M. Since the film force
   on the journal is exactly -sum_k (F_r,k e_r + F_t,k e_t) (same pressures, same quadrature),
   journal + pads + housing exchange no net force. The pad's own tangential inertia and weight
   (constraint force - M_pad (a_H + g_p y) . e_t) are the caller's: `machine_system` adds the
   pads' tangential mass to the housing mass matrix and their weight to the housing load,
3. given the housing acceleration (ax_H, ay_H) [m/s^2], writes the pad derivatives
   (xidot, deltadot, xiddot, deltaddot) with `tpjb.nonlinear.pad.pad_accelerations`:

       M_pad xiddot = F_r - f(xi) - M_pad (ax_H cos phi_k + ay_H sin phi_k),
       I_eff deltaddot = M_film.

Pad tilt stop (optional, `Bearing.pad_stop_film`). A pad whose film carries no pressure (an
unloaded pad of a zero-preload bearing under a load pointing away from it) has neither tilt
stiffness nor tilt damping in this model: whatever tilt rate it picks up it keeps, until its edge
reaches the journal and the run stops on a film contact. A real pad is caught first by its
retainer (anti-rotation pin, pad stop, or the side plates), which bounds its tilt travel. When
the bearing states a stop, the tilt equation gains the one-sided moment

    M_stop = -k_s (delta - delta_max) - c_s deltadot  for delta > delta_max   (pushing back only),
    M_stop = -k_s (delta - delta_min) - c_s deltadot  for delta < delta_min,   0 in between,

with (delta_min, delta_max) = `Bearing.tilt_stop_angles` (the tilts leaving pad_stop_film at an
edge, journal centred), k_s = I_eff w_s^2 and c_s = 2 zeta_s I_eff w_s: the pad rings on its stop
at w_s = 2 pi x 2 kHz (`STOP_FREQUENCY`; steel pin contact, above the pad's film tilt modes,
~1e3 rad/s, and resolved by the error-controlled implicit step) with damping ratio 0.3
(`STOP_DAMPING_RATIO`; oil-immersed contact, a restitution of about 0.37). These two are model
choices, not data; the stop is off unless the case file sets it (with its reason). A stop that
engages during a run is a sign that the pad is dry and drifting, not a property of the film.

Steps 1-2 (`bearing_forces`) need positions and velocities only, step 3 (`pad_derivatives`) the
housing acceleration, which itself depends on the pivot forces: a caller with a moving housing
evaluates 1-2, solves its housing/casing equations, then 3. No allocation in either kernel.
Locked DOFs (`pad.dof_locks`): a locked translation (rigid pivot) keeps xi = 0 and reports the
bilateral reaction f_k = F_r (the locked pad's radial inertia and weight are then also the
caller's: `machine_system` adds them to the housing like the tangential ones); a locked tilt
keeps delta constant.

Bearing-only system (Table-1 study)
-----------------------------------
A rigid journal of mass m_j in a fixed housing, loaded by the static load W = (W_x, W_y) [N] (the
total static load applied to the journal, weight included, `reference.cases.Operating`) and by a
synchronous rotating load of amplitude F_u [N] turning with the shaft:

    F_u(t) = F_u (cos psi, sin psi),  psi = rotation * Omega t + psi_0,
    m_j xddot = F_x,film + W_x + F_u cos psi,   m_j yddot = F_y,film + W_y + F_u sin psi.

The pads carry their own weight (gravity g_p along -y, default 9.80665 m/s^2): in the pad equation
it enters exactly like an upward housing acceleration, so `pad_derivatives` is called with
(ax_H, ay_H) = (0, +g_p): M_pad xiddot = F_r - f - M_pad g_p sin(phi_k). Without it a pad whose
film is fully cavitated and whose pivot is unloaded would float with zero stiffness.

State vector y (float64[4 + 4 n]), layout ``BearingLayout``:

    y = [ x, y, vx, vy | xi_0, delta_0, xidot_0, deltadot_0 | xi_1 ... ]

so that y[4:] viewed as (n, 4) is exactly the `pads` array of `film.bearing_film`.

Kernels (numba, cache=True): ``bearing_forces``, ``pad_derivatives`` (one block, flat arrays),
``bearing_rhs`` (the system right-hand side, writing dy), ``bearing_time_derivative``,
``bearing_jacobian``. The system kernels take the block packed in two plain tuples (cheap to pass
from Python, cacheable), unpacked by position at the top of each kernel:

    blk = (bp float64[BP_SIZE], bi int64[4], stations3, cosphi (n,), sinphi (n,))
    wk  = (p2, active2, work, out2 (n, OUT_SIZE): film work arrays, pivot_f (n,), force (4,))

(`BearingBlock.kernel_args`, `BearingBlock.kernel_work`); entries of force are FORCE_*, of a
journal state JOURNAL_*, columns of a pad row PAD_*.
Python: ``BearingSystem`` (set-up from a `Bearing`), ``BearingSystem.rhs(t, y)`` for scipy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from tpjb.nonlinear.bearing import Bearing
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.film import (OUT_FR, OUT_FT, OUT_FX, OUT_FY, OUT_HMIN, OUT_M, OUT_SIZE,
                                 STATUS_OK, FilmModel, bearing_film)
from tpjb.nonlinear.pad import dof_locks, pad_accelerations, pad_inertia
from tpjb.nonlinear.pivot import LAW_RIGID, PIVOT_PARAMS, law_record, pivot_force, pivot_parameters

# Scalar parameters of the bearing block, packed in one float64 array (index names). Slot 8 is
# free (it held the pivot's one coefficient; the other indices keep their places).
(BP_DTHETA, BP_R, BP_L, BP_ARM, BP_MU, BP_PCAV, BP_MASS, BP_INERTIA, BP_FREE_8, BP_ROT,
 BP_STOP_LO, BP_STOP_HI, BP_STOP_K, BP_STOP_C) = range(14)
# Film-model coefficients c_q, c_l of `film.film_coefficients` (`Bearing.model.film`).
BP_FLOW, BP_LEAK = 14, 15
# Leading-edge inlet pressure (`Bearing.inlet`): p_supply [Pa], k_ram [-], oil density rho [kg/m^3];
# p_in = p_supply + k_ram rho U^2 / 2 is formed in `bearing_forces` at the evaluation's speed.
BP_SUPPLY, BP_RAM, BP_RHO = 16, 17, 18
# Asperity contact (`Bearing.contact`, `tpjb.nonlinear.asperity`; all 0 without a contact
# model): K E' [Pa] (0 = off), composite roughness sigma [m], boundary friction mu_b [-], the
# damage limit (babbitt flow pressure) [Pa]; 23-29 spare.
BP_CONTACT_KE, BP_CONTACT_SIGMA, BP_CONTACT_MU, BP_CONTACT_FLOW = 19, 20, 21, 22
# The pivot law's packed parameters (`pivot_laws.PIVOT_LAWS[kind].pack`, zero-padded):
# bp[BP_PIVOT:BP_PIVOT_END] is the `params` vector of the `pivot` kernels.
BP_PIVOT = 30
BP_PIVOT_END = BP_PIVOT + PIVOT_PARAMS
BP_SIZE = BP_PIVOT_END
# Pad tilt stop (module docstring): natural frequency of the pad on its stop and damping ratio.
STOP_FREQUENCY = 2.0 * math.pi * 2000.0   # [rad/s]
STOP_DAMPING_RATIO = 0.3
# Integer parameters (int64 array).
BI_LAW, BI_TRANS_LOCK, BI_TILT_LOCK, BI_PERIODIC = range(4)
# Scalar parameters of the bearing-only system.
SP_MASS, SP_WX, SP_WY, SP_FU, SP_PSI0, SP_SPEED, SP_PAD_G = range(7)
SP_SIZE = 7
JOURNAL = 4  # journal states x, y, vx, vy
# Entries of a journal state (x, y, vx, vy) [m, m/s], of the block force (F_x, F_y of the film on
# the journal, H_x, H_y of the pads on the housing) [N], and columns of a pad state row.
JOURNAL_X, JOURNAL_Y, JOURNAL_VX, JOURNAL_VY = range(4)
FORCE_FX, FORCE_FY, FORCE_HX, FORCE_HY = range(4)
N_FORCE = 4
PAD_XI, PAD_DELTA, PAD_XIDOT, PAD_DELTADOT = range(4)
PAD_STATES = 4
# positions in the packed block tuples blk (`BearingBlock.kernel_args`) and wk (`kernel_work`)
BLK_BP, BLK_BI, BLK_STATIONS, BLK_COSPHI, BLK_SINPHI = range(5)
W_P2, W_ACTIVE, W_WORK, W_OUT, W_PIVOT_F, W_FORCE = range(6)
# rows of the bearing Jacobian's per-pad scratch pscr (3, n): base film force, column step;
# `bearing_jacobian_structured` uses PS_ROWS_STRUCTURED rows: also the base F_r, F_t, M and the
# film-output derivatives with respect to each pad state (rows PS_DER + PS_NDOUT c + o, o in the
# order DOUT_*: F_r, F_t, M, F_x, F_y; `machine_derivatives` stores them in the same order)
PS_FX, PS_FY, PS_STEP = range(3)
PS_FR, PS_FT, PS_M, PS_DER = 3, 4, 5, 6
DOUT_FR, DOUT_FT, DOUT_M, DOUT_FX, DOUT_FY = range(5)
PS_NDOUT = 5
PS_ROWS_STRUCTURED = PS_DER + 4 * PS_NDOUT
# Forward-difference Jacobians: step h_i = sqrt(eps) max(|y_i|, s_i), s_i = FD_FLOOR_POSITION for
# positions [m, rad] and FD_FLOOR_VELOCITY for velocities [m/s, rad/s]; FD_EPS = 2^-26.
FD_EPS = 1.4901161193847656e-08
FD_FLOOR_POSITION = 1e-6
FD_FLOOR_VELOCITY = 1e-3


# ------------------------------------------------------------------------------------------------
# compiled kernels
# ------------------------------------------------------------------------------------------------
@njit(cache=True)
def bearing_forces(bp, bi, stations3, cosphi, sinphi, speed, journal, pads, p2, active2, work,
                   out2, pivot_f, force):
    """Films and pivots of one bearing (module docstring, steps 1-2).

    bp float64[BP_SIZE], bi int64[4] (BP_*/BI_* indices); stations3 film station tables; cosphi, sinphi
    (n,) of the pivot angles; speed Omega [rad/s]; journal float64[4] relative to the housing;
    pads float64[n, 4]; p2, active2, work, out2 film work arrays (`film.bearing_film`);
    pivot_f (n,) out: compressive pivot loads [N]; force float64[4] out: (F_x, F_y) of the film on
    the journal and (H_x, H_y) of the pads on the housing [N] (pivot loads plus the film's
    tangential pad forces, module docstring). The leading-edge inlet pressure
    p_in = p_supply + k_ram rho U^2 / 2 (BP_SUPPLY, BP_RAM, BP_RHO) is formed here from `speed`, so a
    speed ramp carries its ram part along; it goes to the start face for rotation +1 and to the
    end face for rotation -1 (`tpjb.nonlinear.film`). Returns the film status.
    """
    U = bp[BP_ROT] * speed * bp[BP_R]
    p_in = bp[BP_SUPPLY] + bp[BP_RAM] * bp[BP_RHO] * 0.5 * U * U
    p_start = p_in if bp[BP_ROT] > 0.0 else 0.0
    p_end = 0.0 if bp[BP_ROT] > 0.0 else p_in
    status = bearing_film(stations3, bp[BP_DTHETA], bp[BP_R], bp[BP_L], bp[BP_ARM], bp[BP_MU], U,
                          bp[BP_PCAV], p_start, p_end, bi[BI_PERIODIC] != 0, bp[BP_FLOW],
                          bp[BP_LEAK], journal, pads, p2, active2, work, out2, bp[BP_CONTACT_KE],
                          bp[BP_CONTACT_SIGMA], bp[BP_CONTACT_MU])
    fx = 0.0
    fy = 0.0
    hx = 0.0
    hy = 0.0
    law = bi[BI_LAW]
    for k in range(pads.shape[0]):
        fx += out2[k, OUT_FX]
        fy += out2[k, OUT_FY]
        if bi[BI_TRANS_LOCK] != 0 or law == LAW_RIGID:
            f = out2[k, OUT_FR]
        else:
            f = pivot_force(pads[k, 0], law, bp[BP_PIVOT:BP_PIVOT_END])
        pivot_f[k] = f
        ft = out2[k, OUT_FT]
        hx += f * cosphi[k] - ft * sinphi[k]
        hy += f * sinphi[k] + ft * cosphi[k]
    force[0] = fx
    force[1] = fy
    force[2] = hx
    force[3] = hy
    return status


@njit(cache=True)
def tilt_stop_moment(delta, delta_dot, lo, hi, k, c):
    """Moment [N m] of the pad tilt stop on a pad at tilt delta [rad], rate delta_dot [rad/s]
    (module docstring): -k p - c delta_dot for the penetration p = delta - hi > 0 or
    delta - lo < 0, limited to push the pad back only (never pull it onto the stop); 0 between
    the stops."""
    if delta > hi:
        m = -k * (delta - hi) - c * delta_dot
        return m if m < 0.0 else 0.0
    if delta < lo:
        m = -k * (delta - lo) - c * delta_dot
        return m if m > 0.0 else 0.0
    return 0.0


@njit(cache=True)
def pad_derivatives(bp, bi, cosphi, sinphi, pads, out2, ahx, ahy, dpads):
    """Pad derivatives (module docstring, step 3) into dpads float64[n, 4]:
    (xidot, deltadot, xiddot, deltaddot); (ahx, ahy) housing acceleration [m/s^2]."""
    law = bi[BI_LAW]
    if bi[BI_TRANS_LOCK] != 0:
        law = LAW_RIGID
    for k in range(pads.shape[0]):
        a_r = ahx * cosphi[k] + ahy * sinphi[k]
        xdd, ddd = pad_accelerations(out2[k, OUT_FR], out2[k, OUT_M], pads[k, 0], a_r,
                                     bp[BP_MASS], bp[BP_INERTIA], law, bp[BP_PIVOT:BP_PIVOT_END],
                                     bi[BI_TILT_LOCK])
        if bp[BP_STOP_K] > 0.0 and bi[BI_TILT_LOCK] == 0:
            ddd += tilt_stop_moment(pads[k, 1], pads[k, 3], bp[BP_STOP_LO], bp[BP_STOP_HI],
                                    bp[BP_STOP_K], bp[BP_STOP_C]) / bp[BP_INERTIA]
        dpads[k, 0] = pads[k, 2] if law != LAW_RIGID else 0.0
        dpads[k, 1] = pads[k, 3] if bi[BI_TILT_LOCK] == 0 else 0.0
        dpads[k, 2] = xdd
        dpads[k, 3] = ddd


@njit(cache=True)
def bearing_rhs(t, y, dy, sp, blk, wk):
    """dy = f(t, y) of the bearing-only system (module docstring). Returns the film status.

    y, dy float64[4 + 4n]; sp float64[SP_SIZE] (SP_* indices: journal mass [kg], static load
    W_x, W_y [N], rotating-load amplitude F_u [N], its phase psi_0 [rad] at t = 0, speed [rad/s],
    pad gravity g_p [m/s^2]); blk = (bp, bi, stations3, cosphi, sinphi) the block parameters
    (`BearingBlock.kernel_args`), wk = (p2, active2, work, out2, pivot_f, force) its work arrays
    and outputs (`BearingBlock.kernel_work`), as in `bearing_forces`. On a film contact (h <= 0)
    dy is filled with NaN.
    """
    bp, bi, stations3, cosphi, sinphi = blk
    p2, active2, work, out2, pivot_f, force = wk
    n = pivot_f.shape[0]
    pads = y[JOURNAL:].reshape((n, PAD_STATES))
    dpads = dy[JOURNAL:].reshape((n, PAD_STATES))
    speed = sp[SP_SPEED]
    status = bearing_forces(bp, bi, stations3, cosphi, sinphi, speed, y[:JOURNAL], pads, p2,
                            active2, work, out2, pivot_f, force)
    if status == 1:
        for i in range(dy.shape[0]):
            dy[i] = math.nan
        return status
    psi = bp[BP_ROT] * speed * t + sp[SP_PSI0]
    m = sp[SP_MASS]
    dy[JOURNAL_X] = y[JOURNAL_VX]
    dy[JOURNAL_Y] = y[JOURNAL_VY]
    dy[JOURNAL_VX] = (force[FORCE_FX] + sp[SP_WX] + sp[SP_FU] * math.cos(psi)) / m
    dy[JOURNAL_VY] = (force[FORCE_FY] + sp[SP_WY] + sp[SP_FU] * math.sin(psi)) / m
    pad_derivatives(bp, bi, cosphi, sinphi, pads, out2, 0.0, sp[SP_PAD_G], dpads)
    return status


# ------------------------------------------------------------------------------------------------
# set-up (Python)
# ------------------------------------------------------------------------------------------------
class BearingBlock:
    """Compiled-call arrays of one bearing: film tables and work arrays, packed parameters.

    `BearingBlock(bearing, cells=None)`. Attributes: bearing, film (`film.FilmModel`), n_pads,
    phi (n,) pivot angles [rad], cosphi, sinphi, bp float64[BP_SIZE], bi int64[4] (BP_*/BI_* indices),
    pivot_f (n,), force (4,), pad (`pad.PadInertia`), law, pivot_params (the pivot law's kernel
    code and packed parameters, `pivot.pivot_parameters`; bp[BP_PIVOT:BP_PIVOT_END] holds them
    zero-padded), clearance C_b [m].
    A plain bearing (no pads) is not a block: it has no pad states.
    """

    def __init__(self, bearing: Bearing, cells: int | None = None):
        if not isinstance(bearing, Bearing):
            raise InputError("bearing", bearing, "a tpjb.nonlinear.bearing.Bearing")
        if bearing.kind == "plain":
            raise InputError("bearing.kind", bearing.kind, "'tilting' or 'fixed' (pads with states)")
        self.bearing = bearing
        self.film = FilmModel(bearing, cells)
        self.n_pads = bearing.n_pads
        self.cells = self.film.cells
        self.phi = np.asarray(bearing.pivot_angles_rad, dtype=float)
        self.cosphi = np.cos(self.phi)
        self.sinphi = np.sin(self.phi)
        self.pad = pad_inertia(bearing)
        self.law, self.pivot_params = pivot_parameters(bearing.pivot)
        trans_lock, tilt_lock = dof_locks(bearing)
        f = self.film
        stops = bearing.tilt_stop_angles
        if stops is None:
            stops, k_stop, c_stop = (-math.inf, math.inf), 0.0, 0.0
        else:
            k_stop = self.pad.inertia_eff * STOP_FREQUENCY**2
            c_stop = 2.0 * STOP_DAMPING_RATIO * self.pad.inertia_eff * STOP_FREQUENCY
        self.bp = np.zeros(BP_SIZE)
        self.bp[:BP_LEAK + 1] = [f.dtheta, f.R, f.L, f.arm, f.mu, f.p_cav, self.pad.mass,
                                 self.pad.inertia_eff, 0.0, float(f.rotation), stops[0],
                                 stops[1], k_stop, c_stop, f.flow_factor, f.leak_factor]
        self.bp[BP_SUPPLY:BP_RHO + 1] = [bearing.inlet.supply_pressure, bearing.inlet.ram_fraction,
                                         bearing.lubricant.density]
        if bearing.contact is not None:
            self.bp[BP_CONTACT_KE], self.bp[BP_CONTACT_SIGMA], self.bp[BP_CONTACT_MU] = \
                f.contact_args()
            self.bp[BP_CONTACT_FLOW] = bearing.contact.flow_pressure
        self.bp[BP_PIVOT:BP_PIVOT + self.pivot_params.size] = self.pivot_params
        self.bi = np.array([self.law, trans_lock, tilt_lock, int(f.periodic)], dtype=np.int64)
        self.pivot_f = np.zeros(self.n_pads)
        self.force = np.zeros(4)
        self.clearance = bearing.set_clearance

    def kernel_args(self) -> tuple:
        """(bp, bi, stations3, cosphi, sinphi): the block parameters of the compiled kernels."""
        return self.bp, self.bi, self.film.stations, self.cosphi, self.sinphi

    def work_args(self) -> tuple:
        """(p2, active2, work, out2) film work arrays."""
        f = self.film
        return f.pressure, f.active, f.work, f.out

    def kernel_work(self) -> tuple:
        """(p2, active2, work, out2, pivot_f, force): film work arrays and the block outputs, the
        work tuple of the packed kernels (`bearing_rhs`, `machine_system.machine_rhs`)."""
        return (*self.work_args(), self.pivot_f, self.force)

    def reset(self) -> None:
        """Forget the film's warm-start active sets."""
        self.film.reset()


@dataclass(frozen=True)
class BearingLayout:
    """Index map of the bearing-only state vector (module docstring): journal 0..3, pad k at
    4 + 4k + (0: xi, 1: delta, 2: xidot, 3: deltadot)."""

    n_pads: int

    @property
    def size(self) -> int:
        return JOURNAL + 4 * self.n_pads

    def pad(self, k: int, what: str = "xi") -> int:
        return JOURNAL + 4 * k + ("xi", "delta", "xidot", "deltadot").index(what)

    def pads(self, y: np.ndarray) -> np.ndarray:
        """(..., n, 4) view of the pad states of y (..., size)."""
        return y[..., JOURNAL:].reshape(y.shape[:-1] + (self.n_pads, 4))

    def names(self) -> list[str]:
        out = ["x", "y", "vx", "vy"]
        for k in range(self.n_pads):
            out += [f"xi{k}", f"delta{k}", f"xidot{k}", f"deltadot{k}"]
        return out


class BearingSystem:
    """Rigid journal of stated mass in one bearing, with static and rotating loads (module docstring).

    BearingSystem(bearing, journal_mass [kg], static_load (W_x, W_y) [N] applied to the journal,
    speed Omega [rad/s] > 0, rotating_load F_u [N] >= 0, rotating_phase psi_0 [rad], cells=None,
    pad_gravity g_p [m/s^2] >= 0).
    Attributes: block (`BearingBlock`), layout (`BearingLayout`), sp float64[SP_SIZE].
    `rhs(t, y)` -> new dy array (for scipy); `rhs_into(t, y, dy)` -> film status (no allocation).
    """

    def __init__(self, bearing: Bearing, journal_mass: float, static_load, speed: float,
                 rotating_load: float = 0.0, rotating_phase: float = 0.0,
                 cells: int | None = None, pad_gravity: float = 9.80665):
        self.block = BearingBlock(bearing, cells)
        if bearing.kind != "tilting":
            raise InputError("bearing.kind", bearing.kind, "'tilting' for the bearing-only transient")
        if not (math.isfinite(journal_mass) and journal_mass > 0):
            raise InputError("journal_mass", journal_mass, "a finite mass > 0 kg")
        w = np.asarray(static_load, dtype=float)
        if w.shape != (2,) or not np.all(np.isfinite(w)):
            raise InputError("static_load", static_load, "a finite pair (W_x, W_y) [N]")
        if not (math.isfinite(speed) and speed > 0):
            raise InputError("speed", speed, "a finite speed > 0 rad/s")
        if not (math.isfinite(rotating_load) and rotating_load >= 0):
            raise InputError("rotating_load", rotating_load, "a finite amplitude >= 0 N")
        if not (math.isfinite(pad_gravity) and pad_gravity >= 0):
            raise InputError("pad_gravity", pad_gravity, "a finite acceleration >= 0 m/s^2")
        if not math.isfinite(rotating_phase):
            raise InputError("rotating_phase", rotating_phase, "a finite angle [rad]")
        self.bearing = bearing
        self.journal_mass = float(journal_mass)
        self.static_load = (float(w[0]), float(w[1]))
        self.speed = float(speed)
        self.rotating_load = float(rotating_load)
        self.rotating_phase = float(rotating_phase)
        self.pad_gravity = float(pad_gravity)
        self.layout = BearingLayout(bearing.n_pads)
        self.sp = np.array([self.journal_mass, w[0], w[1], self.rotating_load,
                            self.rotating_phase, self.speed, self.pad_gravity])
        self._args = self.kernel_args()

    def kernel_args(self) -> tuple:
        """Arguments of `bearing_rhs` after (t, y, dy): (sp, block parameters, block work)."""
        return self.sp, self.block.kernel_args(), self.block.kernel_work()

    def state_scales(self) -> np.ndarray:
        """Characteristic magnitudes s_i (n_y,) of the state: C_b [m] for x, y, xi; C_b / (R + t)
        [rad] for tilts; those times Omega for the velocities (error-control weights)."""
        c = self.block.clearance
        arm = self.block.film.arm
        w = self.speed
        s = np.empty(self.layout.size)
        s[:JOURNAL] = [c, c, c * w, c * w]
        self.layout.pads(s)[:] = [c, c / arm, c * w, c / arm * w]
        return s

    def with_loads(self, speed: float | None = None, rotating_load: float | None = None,
                   cells: int | None = None):
        """A copy with another speed, rotating-load amplitude and/or cell count (fresh arrays)."""
        return BearingSystem(self.bearing, self.journal_mass, self.static_load,
                             self.speed if speed is None else speed,
                             self.rotating_load if rotating_load is None else rotating_load,
                             self.rotating_phase, self.block.cells if cells is None else cells,
                             self.pad_gravity)

    def rhs_into(self, t: float, y: np.ndarray, dy: np.ndarray) -> int:
        return bearing_rhs(float(t), y, dy, *self._args)

    def rhs(self, t: float, y) -> np.ndarray:
        """dy/dt as a new array (scipy `solve_ivp` signature); NaN on film contact."""
        y = np.ascontiguousarray(y, dtype=float)
        dy = np.empty_like(y)
        bearing_rhs(float(t), y, dy, *self._args)
        return dy

    def jacobian(self, t: float, y, rel: float = 1e-7) -> np.ndarray:
        """Central-difference Jacobian df/dy (n_y, n_y) at (t, y): steps rel * scale, scale C_b for
        positions, C_b (for angles C_b / arm) times Omega for velocities."""
        y = np.asarray(y, dtype=float)
        c = self.block.clearance
        arm = self.block.film.arm
        scale = np.empty(y.size)
        scale[:4] = [c, c, c * self.speed, c * self.speed]
        for k in range(self.layout.n_pads):
            i = self.layout.pad(k)
            scale[i:i + 4] = [c, c / arm, c * self.speed, c / arm * self.speed]
        J = np.empty((y.size, y.size))
        for j in range(y.size):
            h = rel * scale[j]
            yp = y.copy()
            ym = y.copy()
            yp[j] += h
            ym[j] -= h
            J[:, j] = (self.rhs(t, yp) - self.rhs(t, ym)) / (2 * h)
        return J

    def film_state(self, t: float, y) -> dict:
        """Per-pad film and pivot quantities at (t, y): h_min [m], pivot load [N], film force on the
        journal (F_x, F_y) [N], pad radial force F_r [N] and moment [N m]."""
        self.rhs(t, y)
        out = self.block.film.out
        return {"h_min": out[:, OUT_HMIN].copy(), "pivot_load": self.block.pivot_f.copy(),
                "film_force": self.block.force[:2].copy(), "radial_force": out[:, OUT_FR].copy(),
                "moment": out[:, OUT_M].copy()}

    def to_dict(self) -> dict:
        """Inputs as plain types (SI) for results metadata."""
        return {"bearing": _bearing_dict(self.bearing), "journal_mass_kg": self.journal_mass,
                "static_load_N": list(self.static_load), "speed_rad_s": self.speed,
                "rotating_load_N": self.rotating_load, "rotating_phase_rad": self.rotating_phase,
                "pad_gravity_m_s2": self.pad_gravity,
                "cells": self.block.cells, "pad_mass_kg": self.block.pad.mass,
                "pad_inertia_eff_kg_m2": self.block.pad.inertia_eff,
                **law_record(self.block.law, self.block.pivot_params)}


def _bearing_dict(bearing: Bearing) -> dict:
    """A Bearing (nested frozen dataclasses) as plain JSON types. The inlet pressure inputs
    (`Bearing.inlet`) are recorded only when set and the asperity contact only when the bearing
    has one, so that results without them keep the record they had before the inputs existed."""
    from dataclasses import asdict

    d = asdict(bearing)
    d["pivot"] = bearing.pivot.record()
    if bearing.inlet.is_default:
        d.pop("inlet")
    if d.get("contact", 0) is None:
        del d["contact"]
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in d.items()}


_ = (OUT_SIZE, STATUS_OK)  # re-exported names used by callers


@njit(cache=True)
def bearing_time_derivative(t, y, sp, bp, dfdt):
    """Explicit time derivative df/dt (n_y,) of the bearing-only right-hand side (only the rotating
    load depends on t): d/dt (F_u (cos psi, sin psi) / m_j), psi' = rotation * Omega."""
    for i in range(dfdt.shape[0]):
        dfdt[i] = 0.0
    w = bp[BP_ROT] * sp[SP_SPEED]
    psi = w * t + sp[SP_PSI0]
    dfdt[JOURNAL_VX] = -sp[SP_FU] * w * math.sin(psi) / sp[SP_MASS]
    dfdt[JOURNAL_VY] = sp[SP_FU] * w * math.cos(psi) / sp[SP_MASS]


@njit(cache=True)
def _jacobian_base(t, y, jac, f0, sp, blk, wk, pscr, structured):
    """The base evaluation of both bearing Jacobians: f0 = f(t, y), the per-pad base film
    outputs into pscr (rows PS_FX, PS_FY; with `structured` also PS_FR, PS_FT, PS_M) and jac
    zeroed. Returns its film status."""
    out2 = wk[W_OUT]
    st = bearing_rhs(t, y, f0, sp, blk, wk)
    for k in range(wk[W_PIVOT_F].shape[0]):
        pscr[PS_FX, k] = out2[k, OUT_FX]
        pscr[PS_FY, k] = out2[k, OUT_FY]
        if structured:
            pscr[PS_FR, k] = out2[k, OUT_FR]
            pscr[PS_FT, k] = out2[k, OUT_FT]
            pscr[PS_M, k] = out2[k, OUT_M]
    for i in range(y.shape[0]):
        for j in range(y.shape[0]):
            jac[i, j] = 0.0
    return st


@njit(cache=True)
def _jacobian_pad_columns(t, y, jac, f0, sp, blk, wk, scratch, structured):
    """The pad columns of both bearing Jacobians from the base of `_jacobian_base`: column c
    (PAD_*) of every pad perturbed at once (4 evaluations), pad k's own rows and its share of the
    journal force rows read from its film outputs; with `structured` also the film outputs'
    pad-state derivatives (pscr rows PS_DER + PS_NDOUT c + DOUT_*). Returns the worst status."""
    ytmp, ftmp, pscr = scratch
    out2 = wk[W_OUT]
    ny = y.shape[0]
    n = wk[W_PIVOT_F].shape[0]
    m = sp[SP_MASS]
    worst = 0
    for c in range(PAD_STATES):
        for i in range(ny):
            ytmp[i] = y[i]
        for k in range(n):
            idx = JOURNAL + PAD_STATES * k + c
            h = FD_EPS * max(abs(y[idx]), FD_FLOOR_POSITION if c < PAD_XIDOT else FD_FLOOR_VELOCITY)
            pscr[PS_STEP, k] = h
            ytmp[idx] = y[idx] + h
        st = bearing_rhs(t, ytmp, ftmp, sp, blk, wk)
        if st > worst:
            worst = st
        r0 = PS_DER + PS_NDOUT * c
        for k in range(n):
            col = JOURNAL + PAD_STATES * k + c
            h = pscr[PS_STEP, k]
            for r in range(PAD_STATES):
                row = JOURNAL + PAD_STATES * k + r
                jac[row, col] = (ftmp[row] - f0[row]) / h
            jac[JOURNAL_VX, col] = (out2[k, OUT_FX] - pscr[PS_FX, k]) / (m * h)
            jac[JOURNAL_VY, col] = (out2[k, OUT_FY] - pscr[PS_FY, k]) / (m * h)
            if structured:
                pscr[r0 + DOUT_FR, k] = (out2[k, OUT_FR] - pscr[PS_FR, k]) / h
                pscr[r0 + DOUT_FT, k] = (out2[k, OUT_FT] - pscr[PS_FT, k]) / h
                pscr[r0 + DOUT_M, k] = (out2[k, OUT_M] - pscr[PS_M, k]) / h
                pscr[r0 + DOUT_FX, k] = (out2[k, OUT_FX] - pscr[PS_FX, k]) / h
                pscr[r0 + DOUT_FY, k] = (out2[k, OUT_FY] - pscr[PS_FY, k]) / h
    return worst


@njit(cache=True)
def bearing_jacobian(t, y, jac, f0, sp, blk, wk, scratch):
    """Forward-difference Jacobian jac = df/dy (float64[n_y, n_y] out) of `bearing_rhs` at (t, y),
    and f0 = f(t, y) (float64[n_y] out, the base evaluation).

    Block structure: pad k's film depends only on the journal and on pad k, so column j of every
    pad (j = xi, delta, xidot, deltadot) is perturbed in all pads at once and each pad's own
    contribution to the journal rows is read from the per-pad film outputs: 1 base + 4 journal +
    4 shared pad evaluations. Step h_i = FD_EPS * max(|y_i|, s_i) with s = FD_FLOOR_POSITION for
    positions and FD_FLOOR_VELOCITY for velocities. sp, blk, wk as in `bearing_rhs`; scratch =
    (ytmp, ftmp float64[n_y], pscr float64[3, n_pads] rows PS_*). On return out2/pivot_f hold the
    last perturbed evaluation (callers re-evaluate at y when they need them). Returns the worst
    film status met.
    """
    ytmp, ftmp, pscr = scratch
    ny = y.shape[0]
    worst = _jacobian_base(t, y, jac, f0, sp, blk, wk, pscr, False)
    for c in range(JOURNAL):
        for i in range(ny):
            ytmp[i] = y[i]
        h = FD_EPS * max(abs(y[c]), FD_FLOOR_POSITION if c < JOURNAL_VX else FD_FLOOR_VELOCITY)
        ytmp[c] = y[c] + h
        st = bearing_rhs(t, ytmp, ftmp, sp, blk, wk)
        if st > worst:
            worst = st
        for i in range(ny):
            jac[i, c] = (ftmp[i] - f0[i]) / h
    st = _jacobian_pad_columns(t, y, jac, f0, sp, blk, wk, scratch, False)
    return st if st > worst else worst


@njit(cache=True)
def pad_dofs_free(bi):
    """(translation free, tilt free) of the pads of a block with integer parameters bi: the
    translation is frozen by BI_TRANS_LOCK or a rigid pivot, the tilt by BI_TILT_LOCK."""
    return bi[BI_TRANS_LOCK] == 0 and bi[BI_LAW] != LAW_RIGID, bi[BI_TILT_LOCK] == 0


@njit(cache=True)
def film_journal_derivatives(der, row0, k, jc, ck, sk, arm):
    """The derivatives of pad k's film outputs (F_r, F_t, M, F_x, F_y) with respect to journal
    state jc (JOURNAL_*), from their pad-state derivatives der[row0 + PS_NDOUT c + o, k] (c the
    pad state PAD_*, o the output DOUT_*) through the thickness pattern of
    `bearing_jacobian_structured`: d/dx = a_xi d/dxi + a_de d/ddelta with (a_xi, a_de) =
    (-cos phi_k, -sin phi_k / (R + t)) for x, (-sin phi_k, cos phi_k / (R + t)) for y (the rates
    from the rate columns alike); ck, sk = cos, sin phi_k, arm = R + t [m]."""
    if jc == JOURNAL_X or jc == JOURNAL_VX:
        a_xi, a_de = -ck, -sk / arm
    else:
        a_xi, a_de = -sk, ck / arm
    r_xi = row0 + PS_NDOUT * (0 if jc < JOURNAL_VX else PAD_XIDOT)
    r_de = r_xi + PS_NDOUT
    return (a_xi * der[r_xi + DOUT_FR, k] + a_de * der[r_de + DOUT_FR, k],
            a_xi * der[r_xi + DOUT_FT, k] + a_de * der[r_de + DOUT_FT, k],
            a_xi * der[r_xi + DOUT_M, k] + a_de * der[r_de + DOUT_M, k],
            a_xi * der[r_xi + DOUT_FX, k] + a_de * der[r_de + DOUT_FX, k],
            a_xi * der[r_xi + DOUT_FY, k] + a_de * der[r_de + DOUT_FY, k])


@njit(cache=True)
def bearing_jacobian_structured(t, y, jac, f0, sp, blk, wk, scratch):
    """`bearing_jacobian` from 5 right-hand-side evaluations instead of 9 (the fast integrator
    path's Jacobian): 1 base + the 4 shared pad columns, with the journal columns derived from
    the same evaluations. A pad's film sees the journal only through its thickness and squeeze
    rate, where the journal's pattern over pad k is that of the pad's own states
    (`tpjb.nonlinear.film` thickness formula):

        dh/dx = -cos(phi_k) dh/dxi_k - sin(phi_k) / (R + t) dh/ddelta_k,
        dh/dy = -sin(phi_k) dh/dxi_k + cos(phi_k) / (R + t) dh/ddelta_k   (rates alike),

    so the journal derivatives of pad k's film outputs (F_r, F_t, M, F_x, F_y) are those
    combinations of their pad-state differences; they reach the journal rows through the film
    force and pad k's rows through F_r / M_pad (free translation) and M / I_eff (free tilt); the
    pivot law and the tilt stop act on the pad states alone. The journal's own kinematic rows
    are exact (x' = vx). scratch = (ytmp, ftmp (n_y,), pscr (PS_ROWS_STRUCTURED, n_pads));
    steps and the rest as `bearing_jacobian`. Returns the worst film status met."""
    ytmp, ftmp, pscr = scratch
    bp, bi, stations3, cosphi, sinphi = blk
    n = wk[W_PIVOT_F].shape[0]
    m = sp[SP_MASS]
    worst = _jacobian_base(t, y, jac, f0, sp, blk, wk, pscr, True)
    jac[JOURNAL_X, JOURNAL_VX] = 1.0
    jac[JOURNAL_Y, JOURNAL_VY] = 1.0
    st = _jacobian_pad_columns(t, y, jac, f0, sp, blk, wk, scratch, True)
    if st > worst:
        worst = st
    arm = bp[BP_ARM]
    trans_free, tilt_free = pad_dofs_free(bi)
    for k in range(n):
        for jc in range(JOURNAL):
            d_fr, d_ft, d_m, d_fx, d_fy = film_journal_derivatives(pscr, PS_DER, k, jc, cosphi[k],
                                                                   sinphi[k], arm)
            jac[JOURNAL_VX, jc] += d_fx / m
            jac[JOURNAL_VY, jc] += d_fy / m
            base = JOURNAL + PAD_STATES * k
            if trans_free:
                jac[base + PAD_XIDOT, jc] = d_fr / bp[BP_MASS]
            if tilt_free:
                jac[base + PAD_DELTADOT, jc] = d_m / bp[BP_INERTIA]
    return worst
