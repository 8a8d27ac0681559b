"""Study `compressor-stability`: is the original compressor linearly unstable, and on which inputs
does that depend?

Question. With the case-file inputs the linear model with pad DOFs (`tpjb.linear.padded_system`)
predicts a growing subsynchronous backward mode (about 2034 cpm at 6300 rpm) on the ORIGINAL
compressor (original 5.5 in rotor, original 5-pad LBP bearings: coupling end preload 0 under a
145 lbf UPWARD static load, impeller end preload 0.3 under 770 lbf down), whereas the field history
(Armentrout 2022) has the original machine running. This study states what the model predicts and
how that prediction depends on the inputs the paper does not give.

Model (all SI; rotor + rigid housings + casing, bearings linearised per speed at the model's own
gravity static loads, pad DOFs in the state, `assemble` / `padded_modes`):

    M_Q Q'' + (C_Q + s Omega G) Q' + K_Q Q = 0,   Q = [rotor | casing | pad DOFs],

lambda = sigma + j omega the eigenvalues (omega > 0), log decrement delta = -2 pi sigma / omega
(delta < 0: growing). "Least stable" = smallest delta among the 8 lowest rotor modes (pad modes,
pad share of v^H M v > 0.5, are left out: they lie in the kHz range and are heavily damped).

Parts (tables, `part` column):
1. "campbell": frequency, log dec and whirl (F/B) of the two least stable modes vs speed for
   compressor_original / compressor_reduced / compressor_alternate (full 2000..7000 rpm by 500 and 6300;
   quick 3000, 4500, 6300 rpm).
2. "sensitivity": least-stable log dec at 6300 rpm (original) for: pivot (case default ball in a
   socket R2/R1 = 1.02; stiffer socket 1.005; softer socket 1.10; 1-in-radius sphere on a flat;
   rigid), coupling-end preload 0.1 / 0.2 (WHAT-IF: the paper gives 0), pad mass and inertia x0.5 /
   x2, rotor modal damping 0 / 0.5 % / 2 %, cavitation pressure -0.3 bar (both bearings), rigid
   supports (no casing), and two hybrids that replace ONE bearing's pad DOFs by its synchronously
   reduced 2x2 K(Omega), C(Omega) (which bearing's frequency dependence matters).
3. "energy": where the mode's damping comes from (exact split below), per element and per pad.

Exact log-decrement split (energy identity). For an eigenpair, V^H (lambda^2 M + lambda C + K) V = 0
with m = V^H M V (real), c_e = V^H C_e V, k_e = V^H K_e V for each element e. Multiplying by
conj(lambda) and taking the real part:

    sigma (|lambda|^2 m + Re k) = - sum_e (|lambda|^2 Re c_e + omega Im k_e),

so delta = sum_e delta_e with delta_e = 2 pi (|lambda|^2 Re c_e + omega Im k_e) / (omega D),
D = |lambda|^2 m + Re k. The gyroscopic matrix (skew) and the symmetric rotor/casing stiffness give
Re c = Im k = 0; what remains is the rotor modal damping, the casing ties and each bearing (film
damping Re c and the circulatory, non-symmetric stiffness Im k). A bearing's term is further split
per pad: pads are independent given the journal, so K_b = sum_k K_b,k with pad k's block on
(x, y, xi_k, delta_k); the pad parts come from the full K, C, the per-pad journal-journal blocks
from central differences of each pad's film forces F_x,k, F_y,k (same film, same step as
`BearingForceModel.derivative_matrices`); their sum must reproduce the bearing's journal block
(reported: per_pad_block_residual).

Judged checks (independent routes, tolerances):
* free_decay_logdec_abs, free_decay_freq_rel: the linear second-order system M q'' + C q' + K q = 0
  (its own first-order form, built here) integrated in time by the trapezoidal rule (A-stable, one
  scipy LU, step T/400) from the real part of the least-stable eigenvector for 4 periods; log dec
  from successive maxima of the journal coordinate with the largest amplitude (a pure mode's maxima
  are exactly one period apart with ratio e^(sigma T)), frequency from their spacing (parabolic
  peak interpolation). Tolerances 0.002 in log dec and 1e-4 in frequency: the trapezoidal rule's
  relative error in lambda is (2 pi / 400)^2 / 12 = 2e-5 (measured 2.0e-5 in frequency, 1.8e-5 in
  log dec), peak interpolation ~1e-6 of T; a wrong eigenpair would show as beating of several
  modes and unequal peak ratios.
* energy_split_residual: |sum_e delta_e - delta| <= 1e-6 (the identity holds to round-off of the
  eigenvector; 1e-6 covers the 496-state eigen-solver's ~1e-10 relative accuracy times the
  cancellation between the large positive impeller-end and negative coupling-end terms).
* harmonic_work_sign: the work per cycle of all non-conservative forces on the mode's harmonic
  shape at its real frequency, W = -pi sum_e Im(V^H Z_e(j omega) V), Z_e = K_e + j omega C_e, must be
  positive exactly when delta < 0 (energy fed in -> growth); counted mismatches over the least
  stable mode of every case of the sensitivity table must be 0. (First-order energy method,
  independent of sigma; its estimate delta_W = -W / (2 E), E = (omega^2 V^H M V + V^H K_s V) / 4 with
  K_s the symmetric part of K, is reported: it differs from delta at O(zeta).)
* rigid_limit_rel: the rotor made 1e4 times stiffer (Young's modulus), rigid supports, no rotor
  damping, compared with a hand-built rigid rotor on the same bearings (Ritz projection of the padded
  system on the four rigid-body motions, the null space of the free-free rotor stiffness, plus the
  pad DOFs): the least-stable eigenvalue must agree within 1e-3 relative (the flexible modes lie
  above 100x the mode frequency, so the residual flexibility is ~1e-4). Reported: the rigid rotor's
  least-stable log dec -- the stability the bearings alone give the rotor.

Not judged (results): the log decrements themselves, the onset speed and the sensitivities.

Results (full run, case-file inputs; quick reproduces the 6300 rpm numbers exactly):
* The model predicts the ORIGINAL compressor UNSTABLE at 6300 rpm: backward mode 2034 cpm
  (whirl ratio 0.32), log dec -0.429, growth +14.5 1/s; least-stable log dec crosses zero at about
  4150 rpm (+0.068 at 4000, -0.156 at 4500). Reduced rotor (same bearings): also unstable, backward
  1212 cpm, -0.102, onset about 3780 rpm. Alternate bearings: stable at every speed (least +0.163,
  a ~2470 cpm mode damped by the casing ties).
* Driver: the coupling-end bearing, -0.538 of the log dec (impeller end +0.094, rotor damping
  +0.006, casing +0.008). Its 145 lbf upward load with zero preload leaves the two lower pads
  (234, 306 deg) unloaded (no film) and the side pads (18, 162 deg) at 39 lbf: the pads at 18, 90
  and 162 deg contribute -0.273, -0.131, -0.134. Their tilt relaxes at k_dd / (c_dd Omega) = 0.11
  (side pads) and 0.32 (top pad) of the running speed, at or below the 0.32 whirl ratio, so the tilt
  lags the journal and the frequency-reduced direct damping at the mode frequency is NEGATIVE
  (Cxx -1749, Cyy -528 lbf s/in at 0.32 Omega vs +1205 / +882 synchronous): the coeff-frequency
  mechanism, here without needing a compliant pivot (rigid pivots: -0.439). Replacing only the
  coupling end's pad DOFs by its synchronous 2x2 makes the machine stable (+0.163); doing so at the
  impeller end does not (-0.348). The rigid rotor on rigid supports is unstable too (-0.424 at
  2749 cpm): a bearing-driven instability, not a shaft-flexibility one.
* Sensitivity at 6300 rpm (original): pivot -0.36 (1-in sphere) to -0.44 (rigid / stiffer socket);
  pad inertia x0.5 / x2 -0.427 / -0.433; pad thickness 0.25 D -0.433; rotor damping 0 / 2 % -0.434 /
  -0.415; p_cav -0.3 bar -0.429; rigid supports -0.458; coupling end rotated to LBP for its upward
  load -0.514; viscosity / 2.3 -0.147; coupling-end load x2 -0.104. None of these plausible choices
  makes it stable. What-ifs that do: coupling-end preload 0.1 (+0.135; all five pads loaded,
  130-235 lbf) or 0.2 (+0.162), or the two load-side uncertainties together (viscosity / 2.3 and
  coupling-end load x2: +0.164): the instability is set by how lightly the coupling end is loaded
  (its Sommerfeld number), not by the pivot or pad-mass choices. In the stable variants the least
  stable mode becomes the ~2455 cpm forward mode (+0.16, damped by the casing ties), so +0.16 is a
  floor set by that mode, not the backward mode's own damping.
Not modelled here (limits of the linear model): pivot friction and pad-tilt damping at the
pivot, thermal effects on the lightly loaded pads, misalignment/coupling loads (a larger coupling-end
load stabilises, see the what-if), and the nonlinear limit cycle (the transient bounds the growth).
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from tpjb.reference.units import INCH, LBF, RPM
from tpjb.validation.plots import stability as plots_stability
from tpjb.linear.padded_system import BearingModels
from tpjb.validation.registry import StudyResult, check, study
from tpjb.validation.pipeline.what_if import cavitation_change, with_bearings

RATED_RPM = 6300.0
N_MODES = 8
CASES = ("compressor_original", "compressor_reduced", "compressor_alternate")
SPEEDS_FULL_RPM = tuple(sorted({float(s) for s in range(2000, 7001, 500)} | {6300.0}))
SPEEDS_QUICK_RPM = (3000.0, 4500.0, 6300.0)
TOL = {"free_decay_logdec_abs": 0.002, "free_decay_freq_rel": 1e-4,
       "energy_split_residual": 1e-6, "harmonic_work_sign_mismatches": 0.0,
       "rigid_limit_rel": 1e-3}
STIFF_ROTOR = 1e4


# ---- input variants -----------------------------------------------------------------------------
def _pivot(kind: str, conformity: float | None = None):
    from tpjb.nonlinear.bearing import Pivot

    def change(b):
        p = b.pivot
        base = dict(modulus=p.modulus, poisson=p.poisson, housing_modulus=p.housing_modulus,
                    housing_poisson=p.housing_poisson)
        if kind == "rigid":
            new = Pivot(kind="rigid", **base)
        elif kind == "sphere":
            new = Pivot(kind="sphere", radius=1.0 * INCH, **base)
        else:
            new = Pivot(kind="ball_socket", radius=p.radius, socket_radius=conformity * p.radius, **base)
        return dataclasses.replace(b, pivot=new)

    return change


def _pad_inertia_scaled(f: float):
    from tpjb.nonlinear.pad import pad_inertia

    def change(b):
        pi = pad_inertia(b, 0)
        return dataclasses.replace(b, pad_mass=f * pi.mass, pad_inertia=f * pi.inertia_cm)

    return change


def _viscosity(f: float):
    def change(b):
        return dataclasses.replace(b, lubricant=dataclasses.replace(b.lubricant,
                                                                    viscosity=f * b.lubricant.viscosity))

    return change


def _thickness(frac: float):
    """Pad thickness frac * D, pad mass and inertia from the geometry (case: 0.15 D)."""
    return lambda b: dataclasses.replace(b, pad_thickness=frac * b.diameter, pad_mass=None, pad_inertia=None)


def _preload(m: float):
    return lambda b: dataclasses.replace(b, preload=m)


def sensitivity_variants():
    """[(label, group, machine change or None, options)]; options: rotor_damping, supports,
    synchronous (name of the bearing reduced to its synchronous 2x2), seeded (equilibria started
    from the case's, `SeededModels`), coupling_load (factor on the coupling end's static load)."""
    return [
        ("case default", "baseline", None, {}),
        ("pivot: stiffer socket R2/R1=1.005", "pivot", _pivot("ball_socket", 1.005), {}),
        ("pivot: softer socket R2/R1=1.10", "pivot", _pivot("ball_socket", 1.10), {}),
        ("pivot: 1-in-radius sphere on flat", "pivot", _pivot("sphere"), {}),
        ("pivot: rigid", "pivot", _pivot("rigid"), {}),
        ("WHAT-IF coupling-end preload 0.1", "preload", ("coupling_end", _preload(0.1)), {}),
        ("WHAT-IF coupling-end preload 0.2", "preload", ("coupling_end", _preload(0.2)), {}),
        ("pad mass+inertia x0.5", "pad inertia", _pad_inertia_scaled(0.5), {}),
        ("pad mass+inertia x2", "pad inertia", _pad_inertia_scaled(2.0), {}),
        ("rotor modal damping 0", "rotor damping", None, {"rotor_damping": 0.0}),
        ("rotor modal damping 0.5 % (case)", "rotor damping", None, {"rotor_damping": 0.005}),
        ("rotor modal damping 2 %", "rotor damping", None, {"rotor_damping": 0.02}),
        ("cavitation pressure -0.3 bar", "cavitation", cavitation_change(-0.3e5), {"seeded": True}),
        ("rigid supports (no casing)", "supports", None, {"supports": False}),
        ("viscosity / 2.3 (150 SSU read as the 100 F grade)", "oil", _viscosity(1 / 2.3), {}),
        ("pad thickness 0.25 D (case 0.15 D)", "pad geometry", _thickness(0.25), {}),
        ("coupling end LBP for its upward load (rotated 36 deg)", "orientation",
         ("coupling_end", lambda b: dataclasses.replace(b, orientation="LOP")), {}),
        ("WHAT-IF coupling-end static load x2 (290 lbf up)", "load", None, {"coupling_load": 2.0}),
        ("WHAT-IF viscosity / 2.3 and coupling-end load x2", "combined", _viscosity(1 / 2.3),
         {"coupling_load": 2.0}),
        ("coupling end synchronous 2x2", "hybrid", None, {"synchronous": "coupling_end"}),
        ("impeller end synchronous 2x2", "hybrid", None, {"synchronous": "impeller_end"}),
    ]


class SeededModels(BearingModels):
    """Bearing linearisations of `machine`, each equilibrium started from the matching bearing's
    equilibrium of `seeds` (BearingModels of neighbouring input sets, tried in order, per bearing).

    Needed for the suction (p_cav < 0) variant: the equilibrium solver's load continuation from the
    centred journal finds no equilibrium for the zero-preload coupling end with suction, and from
    the p_cav = 0 equilibrium reached by speed continuation (3000 -> 4500 -> 6300 rpm) neither, but
    it converges from the p_cav = 0 equilibrium solved directly at 6300 rpm (a robustness limit of
    `tpjb.linear.equilibrium`, reported). Only `points` differs from BearingModels."""

    def __init__(self, machine, seeds):
        super().__init__(machine, loads=seeds[0].loads, rel_step=seeds[0].rel_step)
        self.seeds = tuple(seeds)

    def _point(self, b, sup, speed):
        """Bearing b's point, from the first seed whose equilibrium leads to a converged solve."""
        from tpjb.linear.coefficients import bearing_coefficients
        from tpjb.nonlinear.errors import SimulationError

        err = None
        for seed in self.seeds:
            try:
                return bearing_coefficients(sup.bearing, speed, self.loads[b],
                                            start=seed.points(speed)[b].equilibrium.q,
                                            rel_step=seed.rel_step)
            except SimulationError as exc:
                err = exc
        raise err

    def points(self, speed):
        key = float(speed)
        if key not in self._points:
            self._points[key] = tuple(None if sup.bearing is None else self._point(b, sup, speed)
                                      for b, sup in enumerate(self.machine.bearings))
        return self._points[key]


def _apply(machine, change):
    if change is None:
        return machine
    if isinstance(change, tuple):
        return with_bearings(machine, change[1], (change[0],))
    return with_bearings(machine, change)


# ---- modes ----------------------------------------------------------------------------------------
@dataclasses.dataclass
class Modes:
    """Rotor modes of the padded system at one speed: lam (m,), vec (N, m) full Q, psys."""

    psys: object
    lam: np.ndarray
    vec: np.ndarray
    models: object

    @property
    def logdec(self) -> np.ndarray:
        return -2.0 * math.pi * self.lam.real / self.lam.imag

    def order(self) -> np.ndarray:
        """Mode indices, least stable first."""
        return np.argsort(self.logdec)

    def whirl(self, j: int) -> float:
        from tpjb.linear.rotordynamics import whirl_ratio

        return whirl_ratio(self.vec[:self.psys.n_base, j], self.psys.system.layout.n_rotor)


def modes_at(machine, speed: float, models=None, rotor_damping=None, supports: bool = True,
             synchronous: str | None = None, system=None) -> Modes:
    """Padded-system rotor modes at `speed` [rad/s]; synchronous: a bearing name whose pad DOFs
    are replaced by its synchronously reduced 2x2 (K, C)."""
    from tpjb.linear.padded_system import assemble, constant_dofs, padded_modes, turning_sense
    from tpjb.linear.rotordynamics import build_system

    models = BearingModels(machine) if models is None else models
    sysm = build_system(machine, rotor_damping, supports) if system is None else system
    dofs = list(models.dofs(speed))
    if synchronous is not None:
        red = models.synchronous(speed)
        dofs = [constant_dofs(d.name, *red[i]) if d.name == synchronous else d
                for i, d in enumerate(dofs)]
    psys = assemble(sysm, speed, dofs, turning_sense(machine))
    lam, vec, _ = padded_modes(psys, N_MODES)
    return Modes(psys, lam, vec, models)


# ---- energy split ---------------------------------------------------------------------------------
def _pad_journal_blocks(point, bearing, speed: float, rel_step: float = 1e-4):
    """Per-pad journal-journal stiffness and damping (n_pads, 2, 2) [N/m, N s/m]: -dF_k/d(x, y) and
    -dF_k/d(x', y') by central differences of each pad's film force at the equilibrium."""
    from tpjb.linear.bearing_model import BearingForceModel
    from tpjb.nonlinear import film

    sysm = BearingForceModel(bearing)
    q0 = point.equilibrium.q
    n = bearing.n_pads
    Kj, Cj = np.zeros((n, 2, 2)), np.zeros((n, 2, 2))
    zero = np.zeros_like(q0)
    for j in range(2):
        dq = np.zeros_like(q0)
        dq[j] = rel_step * sysm.scale[j]
        op, _ = sysm.film(speed, q0 + dq)
        om, _ = sysm.film(speed, q0 - dq)
        dv = dq * abs(speed)
        vp, _ = sysm.film(speed, q0, zero + dv)
        vm, _ = sysm.film(speed, q0, zero - dv)
        for r, col in ((0, film.OUT_FX), (1, film.OUT_FY)):
            Kj[:, r, j] = -(op[:, col] - om[:, col]) / (2 * dq[j])
            Cj[:, r, j] = -(vp[:, col] - vm[:, col]) / (2 * dv[j])
    return Kj, Cj


def _bearing_c(ps) -> np.ndarray:
    """sum_b T_b^T C_b T_b restricted to the rotor/support block (n_base, n_base)."""
    n = ps.n_base
    out = np.zeros((n, n))
    for T, bd in zip(ps.transforms, ps.bearings):
        out += (T.T @ bd.C @ T)[:n, :n]
    return out


def energy_split(modes: Modes, j: int, machine, rotor_damping=None, per_pad: bool = True) -> dict:
    """Exact log-decrement contributions (module docstring) of mode j: {element: delta_e}, plus
    'sum', 'logdec', per-pad entries '<bearing> pad k' and 'per_pad_block_residual'."""
    from tpjb.nonlinear.rotor import assemble as rotor_assemble, modal_damping_matrix

    ps = modes.psys
    lam, V = modes.lam[j], modes.vec[:, j]
    w, a2 = lam.imag, abs(lam) ** 2
    sysm = ps.system
    nr, n = sysm.layout.n_rotor, ps.n_base
    rm = rotor_assemble(sysm.machine.rotor)
    C_rot = np.zeros((n, n))
    C_rot[:nr, :nr] = modal_damping_matrix(sysm.machine.rotor, rotor_damping, rm)
    C_sup = sysm.C - C_rot
    vb = V[:n]
    den = a2 * np.real(np.conj(V) @ ps.M @ V) + np.real(np.conj(V) @ ps.K @ V)

    def term(c, k):
        return 2 * math.pi * (a2 * np.real(c) + w * np.imag(k)) / (w * den)

    out = {"rotor damping": term(np.conj(vb) @ C_rot @ vb, 0.0),
           "casing ties": term(np.conj(vb) @ C_sup @ vb, np.conj(vb) @ sysm.K @ vb),
           "gyroscopic": term(np.conj(vb) @ (ps.C[:n, :n] - sysm.C - _bearing_c(ps)) @ vb, 0.0)}
    resid = 0.0
    points = modes.models.points(ps.speed)
    for T, bd, pt, sup in zip(ps.transforms, ps.bearings, points, sysm.machine.bearings):
        v = T @ V
        out[bd.name] = term(np.conj(v) @ bd.C @ v, np.conj(v) @ bd.K @ v)
        if not per_pad or pt is None:
            continue
        Kj, Cj = _pad_journal_blocks(pt, sup.bearing, ps.speed)
        resid = max(resid, float(np.max(np.abs(Kj.sum(0) - bd.K[:2, :2])) / np.max(np.abs(bd.K[:2, :2]))),
                    float(np.max(np.abs(Cj.sum(0) - bd.C[:2, :2])) / np.max(np.abs(bd.C[:2, :2]))))
        for k in range(sup.bearing.n_pads):
            idx = [0, 1] + [i for i, nm in enumerate(bd.names) if nm in (f"xi_{k}", f"delta_{k}")]
            Kk, Ck = bd.K[np.ix_(idx, idx)].copy(), bd.C[np.ix_(idx, idx)].copy()
            Kk[:2, :2], Ck[:2, :2] = Kj[k], Cj[k]
            vk = v[idx]
            out[f"{bd.name} pad {k}"] = term(np.conj(vk) @ Ck @ vk, np.conj(vk) @ Kk @ vk)
    elems = ["rotor damping", "casing ties", "gyroscopic"] + [bd.name for bd in ps.bearings]
    out["sum"] = float(sum(out[e] for e in elems))
    out["logdec"] = float(modes.logdec[j])
    out["per_pad_block_residual"] = resid
    return out


def harmonic_work(modes: Modes, j: int) -> tuple[float, float]:
    """(W, delta_W): work per cycle [J per unit mode amplitude^2] of all non-conservative forces on
    the harmonic shape Re(V e^{j omega t}), W = -pi Im(V^H (K + j omega C) V), and the first-order
    energy estimate delta_W = -W / (2 E), E = (omega^2 V^H M V + V^H K_s V) / 4."""
    ps = modes.psys
    V, w = modes.vec[:, j], modes.lam[j].imag
    Z = ps.K + 1j * w * ps.C
    W = -math.pi * float(np.imag(np.conj(V) @ Z @ V))
    Ks = 0.5 * (ps.K + ps.K.T)
    E = 0.25 * float(np.real(w * w * np.conj(V) @ ps.M @ V + np.conj(V) @ Ks @ V))
    return W, -W / (2 * E)


# ---- judged checks --------------------------------------------------------------------------------
def peaks(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(times, values) of the local maxima of a uniformly sampled signal x(t), each refined by the
    parabola through the sample and its two neighbours (error ~ (omega dt)^2 / 12 of the period
    for a sinusoid, 1e-6 T at 400 samples per period)."""
    h = float(t[1] - t[0])
    k = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    tp, xp = [], []
    for m in k:
        y1, y2, y3 = x[m - 1], x[m], x[m + 1]
        d = 0.5 * (y1 - y3) / (y1 - 2 * y2 + y3)
        tp.append(t[m] + d * h)
        xp.append(y2 - 0.25 * (y1 - y3) * d)
    return np.array(tp), np.array(xp)


def free_decay(modes: Modes, j: int, periods: float = 4.0, per_period: int = 400) -> tuple[float, float]:
    """(log dec, frequency [rad/s]) of mode j from a time integration of M q'' + C q' + K q = 0
    started on the real part of its eigenvector (module docstring).

    Integrator: the trapezoidal rule (A-stable, so the kHz pad modes need no small step), fixed
    step h = T / per_period, (I - h A / 2) y_n+1 = (I + h A / 2) y_n with one LU (scipy.linalg);
    for y' = lambda y it advances by (1 + lambda h / 2) / (1 - lambda h / 2) = exp(lambda h (1 +
    O((lambda h)^2 / 12))), i.e. a relative error of (2 pi / per_period)^2 / 12 = 2e-5 in lambda."""
    from scipy.linalg import lu_factor, lu_solve

    ps = modes.psys
    N = ps.M.shape[0]
    A = np.zeros((2 * N, 2 * N))
    A[:N, N:] = np.eye(N)
    A[N:, :N] = -np.linalg.solve(ps.M, ps.K)
    A[N:, N:] = -np.linalg.solve(ps.M, ps.C)
    lam, V = modes.lam[j], modes.vec[:, j]
    i = int(np.argmax(np.abs(V[:ps.n_base])))
    V = V / V[i]
    y = np.real(np.concatenate([V, lam * V]))
    T = 2 * math.pi / lam.imag
    h = T / per_period
    steps = int(periods * per_period)
    I = np.eye(2 * N)
    lu = lu_factor(I - 0.5 * h * A)
    B = I + 0.5 * h * A
    x = np.empty(steps + 1)
    x[0] = y[i]
    for n in range(steps):
        y = lu_solve(lu, B @ y)
        x[n + 1] = y[i]
    tp, xp = peaks(h * np.arange(steps + 1), x)
    dec = float(np.mean(np.log(xp[:-1] / xp[1:])))
    freq = 2 * math.pi / float(np.mean(np.diff(tp)))
    return dec, freq


def rigid_rotor_limit(machine, speed: float, models) -> dict:
    """Least-stable eigenvalue of (a) the FE rotor 1e4 x stiffer and (b) the rigid-rotor Ritz model,
    both on rigid supports without rotor damping (module docstring)."""
    from scipy.linalg import eig, null_space

    from tpjb.linear.padded_system import assemble, turning_sense
    from tpjb.linear.rotordynamics import build_system, state_matrix
    from tpjb.nonlinear.rotor import assemble as rotor_assemble

    rot = machine.rotor
    stiff_rotor = dataclasses.replace(rot, elements=tuple(
        dataclasses.replace(e, material=dataclasses.replace(
            e.material, youngs_modulus=STIFF_ROTOR * e.material.youngs_modulus))
        for e in rot.elements))
    stiff = dataclasses.replace(machine, rotor=stiff_rotor)
    fe = modes_at(stiff, speed, models, rotor_damping=0.0, supports=False)
    jf = int(fe.order()[0])
    # rigid rotor: Ritz projection of the padded system (flexible rotor, same bearings) on the
    # rigid-body motions and the pad DOFs
    sysm = build_system(machine, 0.0, supports=False)
    ps = assemble(sysm, speed, models.dofs(speed), turning_sense(machine))
    rm = rotor_assemble(rot)
    Kr = rm.K / np.max(np.abs(rm.K))
    phi = null_space(Kr, rcond=1e-9)
    n, N = ps.n_base, ps.M.shape[0]
    P = np.zeros((N, phi.shape[1] + N - n))
    P[:n, :phi.shape[1]] = phi
    P[n:, phi.shape[1]:] = np.eye(N - n)
    Mr, Cr, Kr = P.T @ ps.M @ P, P.T @ ps.C @ P, P.T @ ps.K @ P
    lam, vec = eig(state_matrix(Mr, Cr, Kr))
    nr = Mr.shape[0]
    Mv = Mr @ vec[:nr]
    tot = np.real(np.sum(np.conj(vec[:nr]) * Mv, axis=0))
    pad = np.real(np.sum(np.conj(vec[phi.shape[1]:nr]) * Mv[phi.shape[1]:], axis=0))
    ok = (lam.imag > 1e-6 * np.abs(lam)) & (pad / tot <= 0.5)
    lam = lam[ok]
    dec = -2 * math.pi * lam.real / lam.imag
    jr = int(np.argmin(dec))
    lf = fe.lam[jf]
    return {"rigid_limit_rel": float(abs(lf - lam[jr]) / abs(lam[jr])),
            "rigid_rotor_logdec": float(dec[jr]), "rigid_rotor_cpm": float(lam[jr].imag / RPM),
            "stiff_fe_logdec": float(fe.logdec[jf]), "rigid_rotor_modes": int(phi.shape[1])}


def mechanism_rows(models, machine, speed: float, omega: float) -> list[dict]:
    """Per bearing: frequency-reduced K, C at the mode's frequency omega and at Omega (lbf/in,
    lbf s/in), and per pad: static pivot load [lbf] and tilt relaxation ratio k_dd / (c_dd Omega)
    (film + pivot tilt stiffness over tilt damping, journal held; a pad whose tilt relaxes slower
    than the whirl lags it, coeff-frequency study)."""
    rows = []
    lbf_in = INCH / LBF                  # N/m -> lbf/in and N s/m -> lbf s/in
    for sup, pt, bd, (km, cm), (ks, cs_) in zip(machine.bearings, models.points(speed), models.dofs(speed),
                                                 models.reduced(speed, omega), models.synchronous(speed)):
        if pt is None:
            continue
        for tag, K, C in (("mode", km, cm), ("sync", ks, cs_)):
            rows.append({"part": "mechanism", "bearing": sup.name, "at": tag,
                         "whirl_ratio": omega / speed if tag == "mode" else 1.0,
                         "kxx_lbf_in": K[0, 0] * lbf_in, "kxy_lbf_in": K[0, 1] * lbf_in,
                         "kyx_lbf_in": K[1, 0] * lbf_in, "kyy_lbf_in": K[1, 1] * lbf_in,
                         "cxx_lbf_s_in": C[0, 0] * lbf_in, "cxy_lbf_s_in": C[0, 1] * lbf_in,
                         "cyx_lbf_s_in": C[1, 0] * lbf_in, "cyy_lbf_s_in": C[1, 1] * lbf_in})
        phi = sup.bearing.pivot_angles_rad
        for k in range(sup.bearing.n_pads):
            name = f"delta_{k}"
            r = math.nan
            if name in bd.names:
                i = bd.names.index(name)
                r = float(bd.K[i, i] / (bd.C[i, i] * speed)) if bd.C[i, i] != 0 else math.nan
            rows.append({"part": "mechanism", "bearing": sup.name, "pad": k,
                         "pivot_angle_deg": math.degrees(phi[k]) % 360.0,
                         "pivot_load_lbf": float(pt.equilibrium.pivot_load[k]) / LBF,
                         "tilt_relaxation_ratio": r})
    return rows


# ---- the study ------------------------------------------------------------------------------------
def _campbell_rows(name, machine, speeds_rpm):
    from tpjb.linear.rotordynamics import build_system

    models = BearingModels(machine)
    rows, sysm = [], build_system(machine)
    for s in speeds_rpm:
        md = modes_at(machine, s * RPM, models, system=sysm)
        for rank, j in enumerate(md.order()[:2]):
            rows.append({"part": "campbell", "case": name, "speed_rpm": s, "rank": rank + 1,
                         "freq_cpm": md.lam[j].imag / RPM, "logdec": float(md.logdec[j]),
                         "whirl": "F" if md.whirl(j) > 0 else "B"})
    return rows, models


def _onset(rows, name):
    """Lowest sampled speed [rpm] whose least-stable log dec is < 0 (nan if none), and the speed
    interpolated linearly to delta = 0 from the previous sample."""
    r = sorted((x for x in rows if x["case"] == name and x["rank"] == 1), key=lambda x: x["speed_rpm"])
    for a, b in zip(r[:-1], r[1:]):
        if a["logdec"] >= 0 > b["logdec"]:
            return a["speed_rpm"] + a["logdec"] / (a["logdec"] - b["logdec"]) * (b["speed_rpm"] - a["speed_rpm"])
    if r and r[0]["logdec"] < 0:
        return r[0]["speed_rpm"]
    return math.nan


@study("compressor-stability", "compressor least-stable modes with pad DOFs: three configurations vs "
       "speed, input sensitivity at 6300 rpm, energy split per bearing and pad",
       plot=plots_stability.compressor_stability_figures)
def run(quick: bool = False) -> StudyResult:
    from tpjb.reference import cases

    t0 = time.perf_counter()
    speeds = SPEEDS_QUICK_RPM if quick else SPEEDS_FULL_RPM
    machines = {n: cases.load(n).machine for n in CASES}
    table, metrics = [], {}
    base_models = None
    for n in CASES:
        sp = speeds if (n == "compressor_original" or not quick) else (RATED_RPM,)
        rows, models = _campbell_rows(n, machines[n], sp)
        table += rows
        if n == "compressor_original":
            base_models = models
        r6 = [x for x in rows if x["speed_rpm"] == RATED_RPM and x["rank"] == 1][0]
        tag = n.replace("compressor_", "")
        metrics[f"{tag}_6300_logdec"] = r6["logdec"]
        metrics[f"{tag}_6300_cpm"] = r6["freq_cpm"]
        metrics[f"{tag}_onset_rpm"] = _onset(rows, n)
    metrics["seconds_campbell"] = time.perf_counter() - t0

    # sensitivity at 6300 rpm, original configuration
    t1 = time.perf_counter()
    w = RATED_RPM * RPM
    orig = machines["compressor_original"]
    mismatches, base, failed = 0, None, []
    for label, group, change, opts in sensitivity_variants():
        mach = _apply(orig, change)
        models = base_models if change is None else None
        if "coupling_load" in opts:
            loads = base_models.loads.copy()
            loads[[s.name for s in mach.bearings].index("coupling_end")] *= opts["coupling_load"]
            models = BearingModels(mach, loads=loads)
        if opts.get("seeded"):
            models = SeededModels(mach, (base_models, BearingModels(orig)))
        tv = time.perf_counter()
        try:
            md = modes_at(mach, w, models, rotor_damping=opts.get("rotor_damping"),
                          supports=opts.get("supports", True), synchronous=opts.get("synchronous"))
        except (ArithmeticError, ValueError, RuntimeError) as exc:   # no equilibrium / contact
            table.append({"part": "sensitivity", "variant": label, "group": group,
                          "freq_cpm": math.nan, "logdec": math.nan, "stable": None,
                          "error": f"{type(exc).__name__}: {str(exc)[:160]}"})
            failed.append(label)
            continue
        j = int(md.order()[0])
        W, dW = harmonic_work(md, j)
        mismatches += int((W > 0) != (md.logdec[j] < 0))
        split = energy_split(md, j, mach, opts.get("rotor_damping"), per_pad=False)
        pts = md.models.points(w)
        ce = [p for p, s in zip(pts, mach.bearings) if s.name == "coupling_end"][0]
        row = {"part": "sensitivity", "variant": label, "group": group,
               "freq_cpm": md.lam[j].imag / RPM, "logdec": float(md.logdec[j]),
               "whirl": "F" if md.whirl(j) > 0 else "B", "logdec_energy_estimate": dW,
               "logdec_coupling_end": split["coupling_end"], "logdec_impeller_end": split["impeller_end"],
               "coupling_end_pad_loads_lbf": [round(float(x) / LBF, 1) for x in ce.equilibrium.pivot_load],
               "stable": bool(md.logdec[j] > 0), "seconds": time.perf_counter() - tv}
        table.append(row)
        if label == "case default":
            base = (md, j, mach)
    metrics["seconds_sensitivity"] = time.perf_counter() - t1
    metrics["harmonic_work_sign_mismatches"] = float(mismatches)
    metrics["n_failed_variants"] = float(len(failed))

    # energy split of the baseline least-stable mode, per element and per pad
    md, j, mach = base
    split = energy_split(md, j, mach)
    for k, v in split.items():
        if k not in ("sum", "logdec", "per_pad_block_residual"):
            table.append({"part": "energy", "element": k, "logdec_contribution": float(v)})
    metrics["energy_split_residual"] = abs(split["sum"] - split["logdec"])
    metrics["per_pad_block_residual"] = split["per_pad_block_residual"]
    metrics["logdec_share_coupling_end"] = split["coupling_end"]
    metrics["logdec_share_impeller_end"] = split["impeller_end"]
    metrics["logdec_share_rotor_damping"] = split["rotor damping"]
    metrics["logdec_share_casing"] = split["casing ties"]
    table += mechanism_rows(md.models, mach, w, float(md.lam[j].imag))

    # judged: free decay and rigid limit
    dec, fr = free_decay(md, j)
    metrics["free_decay_logdec"] = dec
    metrics["free_decay_logdec_abs"] = abs(dec - md.logdec[j])
    metrics["free_decay_freq_rel"] = abs(fr / md.lam[j].imag - 1.0)
    metrics["growth_rate_1_s"] = float(md.lam[j].real)
    metrics.update(rigid_rotor_limit(orig, w, base_models))
    metrics["seconds_total"] = time.perf_counter() - t0

    passed, msg = check(metrics, TOL)
    sens = [r for r in table if r["part"] == "sensitivity"]
    stable = [r["variant"] for r in sens if r["stable"]]
    verdict = ("UNSTABLE" if metrics["original_6300_logdec"] < 0 else "stable")
    head = (f"with the case-file inputs the model predicts the original compressor {verdict} at 6300 rpm "
            f"(least-stable {metrics['original_6300_cpm']:.0f} cpm, log dec {metrics['original_6300_logdec']:.3f}; "
            f"coupling end contributes {split['coupling_end']:+.3f}, impeller end {split['impeller_end']:+.3f}); "
            f"reduced {metrics['reduced_6300_logdec']:.3f}, alternate {metrics['alternate_6300_logdec']:.3f}; "
            f"stable variants: {', '.join(stable) if stable else 'none'}"
            + (f"; no equilibrium: {', '.join(failed)}" if failed else ""))
    return StudyResult("compressor-stability", passed, metrics, dict(TOL), table, message=f"{msg}; {head}")
