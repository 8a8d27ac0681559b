"""Linear rotordynamics of rotor + bearings + housings + casing: undamped modes, critical-speed
maps, damped eigenvalues vs speed (Campbell diagram, log decrement, whirl direction).

System (DOF layout of `tpjb.nonlinear.supports`, SI):

    M q'' + (C_r + C_s + C_b(Omega) + Omega G) q' + (K_r + K_s + K_b(Omega)) q = f

with rotor M, K_r, G from `tpjb.nonlinear.rotor.assemble` (G per unit spin speed, Omega > 0
counter-clockwise about +z), C_r the rotor's modal damping (`modal_damping_matrix`), support
(housing, casing) matrices C_s, K_s and bearings C_b, K_b = sum_b D_b^T (C_b, K_b) D_b
(`tpjb.nonlinear.supports`).

Bearing coefficients are given as in `tpjb.nonlinear.supports.coefficient_pairs`: None (the
constant values of the case), one (K, C) per bearing, a dict by bearing name, or a callable
speed [rad/s] -> list of (K 2x2, C 2x2) per bearing (the hook for the linear bearing model: its
synchronously reduced K(omega), C(omega) evaluated at omega = Omega).

Undamped modes and critical-speed maps (the classical "undamped critical speed" report):
K phi = omega^2 M phi with bearing stiffness only (no damping, no gyroscopics, Omega = 0).
Damped modes: eigenvalues lambda of the first-order form at each speed; damped natural frequency
omega_d = Im(lambda) > 0, log decrement delta = -2 pi Re(lambda) / Im(lambda), damping ratio
zeta = -Re(lambda) / |lambda|. Whirl: with station phasors X_s, Y_s of the journal translations,
w = 2 sum_s Im(X_s conj(Y_s)) / sum_s (|X_s|^2 + |Y_s|^2) in [-1, 1]; w > 0 forward (in the sense of
rotation), w < 0 backward (x = cos, y = sin is w = +1).
Frequency-dependent bearings (Z_b(s) = K_b(omega) + j omega C_b(omega) at s = j omega):
`campbell` takes one (K, C) per speed (e.g. synchronously reduced, omega = Omega, for every mode);
`campbell_frequency` finds each mode with the coefficients at its own frequency (classical
iteration at omega = Im(lambda), or exactly at the complex lambda); the pad DOFs in the state are
`tpjb.linear.padded_system.campbell_pad_dofs`.
Refs.: Friswell et al., "Dynamics of Rotating Machines", CUP 2010, ch. 3-6; Lund, "Stability and
damped critical speeds of a flexible rotor in fluid-film bearings", J. Eng. Ind. 96 (1974) 509-517.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eig, eigh

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import Machine, assemble, expand_planar, modal_damping_matrix
from tpjb.nonlinear.supports import (SupportLayout, assemble_supports, coefficient_pairs,
                                     bearing_matrices)


@dataclass(frozen=True)
class LinearSystem:
    """Speed-independent parts of the linear model (n = layout.n_dof):
    M, C (rotor modal + support damping), K (rotor + support), G (gyroscopic per unit speed, zero
    outside the rotor block), gravity (n,) [N] on the rotor; `layout` of the DOFs."""

    machine: Machine
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    G: np.ndarray
    gravity: np.ndarray
    layout: SupportLayout
    M_inv: np.ndarray | None = None
    polar: np.ndarray | None = None     # (n, n) polar-inertia matrix: G's planar blocks on the diagonal

    def matrices(self, speed: float, pairs) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C_total + speed G, K_total) at `speed` [rad/s] with bearing (K, C) `pairs`."""
        kb, cb = bearing_matrices(self.layout, pairs)
        return self.M, self.C + cb + speed * self.G, self.K + kb

    def pairs(self, speed: float, coefficients=None) -> list:
        return coefficient_pairs(self.machine, speed, coefficients)


def without_supports(machine: Machine) -> Machine:
    """The machine with its bearings tied to rigid ground (no housing DOFs, no casing)."""
    from tpjb.nonlinear.rotor import Housing

    bearings = tuple(dataclasses.replace(b, housing=Housing()) for b in machine.bearings)
    return dataclasses.replace(machine, bearings=bearings, casing=None)


def build_system(machine: Machine, rotor_damping=None, supports: bool = True) -> LinearSystem:
    """Assemble the speed-independent matrices of `machine`. supports=False ties the bearings to
    rigid ground. rotor_damping: modal damping ratio of the free-free rotor modes
    (default machine.rotor.modal_damping)."""
    if not supports:
        machine = without_supports(machine)
    rm = assemble(machine.rotor)
    sm = assemble_supports(machine)
    nr = sm.layout.n_rotor
    M, C, K = sm.M.copy(), sm.C.copy(), sm.K.copy()
    G = np.zeros_like(M)
    M[:nr, :nr] += rm.M
    K[:nr, :nr] += rm.K
    C[:nr, :nr] += modal_damping_matrix(machine.rotor, rotor_damping, rm)
    G[:nr, :nr] = rm.G
    grav = np.zeros(M.shape[0])
    grav[:nr] = rm.gravity
    polar = np.zeros_like(M)
    polar[:nr, :nr] = expand_planar(rm.planar_R, rm.planar_R, None, machine.rotor.n_stations)
    return LinearSystem(machine=machine, M=M, C=C, K=K, G=G, gravity=grav, layout=sm.layout,
                        M_inv=np.linalg.inv(M), polar=polar)


def _stiffness_pairs(machine: Machine, bearing_stiffness) -> list:
    """(K, 0) pairs from a stiffness spec: None (case values), a scalar [N/m] for every bearing in
    both directions, a sequence per bearing (scalar, (kxx, kyy) or 2x2), or a dict by name."""
    names = [b.name for b in machine.bearings]
    if bearing_stiffness is None:
        return [(k, np.zeros((2, 2))) for k, _ in coefficient_pairs(machine, 0.0, None)]
    if np.ndim(bearing_stiffness) == 0 and not isinstance(bearing_stiffness, dict):
        spec = [bearing_stiffness] * len(names)
    elif isinstance(bearing_stiffness, dict):
        missing = [n for n in names if n not in bearing_stiffness]
        if missing:
            raise InputError("bearing_stiffness", sorted(bearing_stiffness), f"a value for every bearing {names}")
        spec = [bearing_stiffness[n] for n in names]
    else:
        spec = list(bearing_stiffness)
    if len(spec) != len(names):
        raise InputError("bearing_stiffness", spec, f"one value per bearing {names}")
    out = []
    for n, k in zip(names, spec):
        if np.ndim(k) == 0:
            if not k >= 0:
                raise InputError(f"bearing {n!r} stiffness", k, ">= 0 N/m")
            k = (float(k), float(k))
        out.append((k, (0.0, 0.0)))
    return coefficient_pairs(machine, 0.0, out)


@dataclass(frozen=True)
class ModesResult:
    """Undamped modes for given bearing stiffnesses.

    frequencies (m,) [rad/s] ascending; shapes (n_dof, m), mass-normalised; plane (m,) 0 when the
    mode moves in x-z, 1 in y-z, -1 mixed (the x-fraction of the rotor translational amplitude
    decides at 0.99); station_z (n_stations,) [m]; bearing_stiffness: the (K) per bearing used.
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    plane: np.ndarray
    station_z: np.ndarray
    bearing_stiffness: list
    layout: SupportLayout

    def criticals(self, plane: int = 0, n: int | None = None) -> np.ndarray:
        """Frequencies [rad/s] of the modes in `plane` (0 = x-z), lowest first."""
        f = self.frequencies[self.plane == plane]
        return f if n is None else f[:n]

    def station_shape(self, i: int) -> np.ndarray:
        """Rotor shape of mode i: (n_stations, 4) columns x, y, theta_x, theta_y, scaled so that the
        largest translation is +1."""
        s = self.shapes[:self.layout.n_rotor, i].reshape(-1, 4)
        t = s[:, :2].ravel()
        scale = t[np.argmax(np.abs(t))]
        return s / scale if scale != 0 else s

    def to_dict(self) -> dict:
        return {"frequencies_rad_s": self.frequencies.tolist(),
                "frequencies_rpm": (self.frequencies * 30.0 / math.pi).tolist(),
                "plane": self.plane.tolist(),
                "station_z_m": self.station_z.tolist(),
                "shapes": [self.station_shape(i).tolist() for i in range(self.frequencies.size)]}


def _planar_split(vals: np.ndarray, vecs: np.ndarray, xdofs: np.ndarray, ydofs: np.ndarray):
    """Rotate each pair of (numerically) repeated eigenvalues (relative gap <= 1e-5, e.g. isotropic
    bearings; ill-conditioned stiff models split exact pairs by ~1e-6) so that the first vector has
    no y- and the second no x-translation; return vecs and plane labels."""
    n = vals.size
    i = 0
    while i < n - 1:
        if abs(vals[i + 1] - vals[i]) <= 1e-5 * max(abs(vals[i]), 1.0):
            V = vecs[:, i:i + 2]
            _, _, vh = np.linalg.svd(V[ydofs, :])
            a, b = vh[-1], vh[0]      # a: least y content; b orthogonal to it (V is M-orthonormal)
            vecs[:, i], vecs[:, i + 1] = V @ a, V @ b
            i += 2
        else:
            i += 1
    ex = np.sum(vecs[xdofs, :] ** 2, axis=0)
    ey = np.sum(vecs[ydofs, :] ** 2, axis=0)
    frac = ex / np.maximum(ex + ey, 1e-300)
    plane = np.where(frac >= 0.99, 0, np.where(frac <= 0.01, 1, -1))
    return vecs, plane


def undamped_modes(machine: Machine, bearing_stiffness=None, n_modes: int | None = None,
                   supports: bool = True, system: LinearSystem | None = None,
                   synchronous: str | None = None) -> ModesResult:
    """Undamped modes K phi = omega^2 M phi of rotor + bearing springs (+ housings + casing).

    bearing_stiffness: see `_stiffness_pairs` (None: the case's constant stiffness); supports:
    False ties the bearings to rigid ground; n_modes: keep the lowest n (default all). Only the
    symmetric part of a cross-coupled bearing stiffness enters (undamped modes of a conservative
    system; use `campbell` for the full coefficients).
    synchronous: None (no gyroscopics, the classical planar critical-speed calculation), "forward"
    or "backward": synchronous whirl omega = +-Omega of an isotropic system, where the gyroscopic
    moments act as an inertia -+omega^2 R (R the polar-inertia matrix, I_d -> I_d -+ I_p for a
    disk), i.e. K phi = omega^2 (M -+ R) phi; M - R may be indefinite (I_p > I_d), so only the real
    positive roots are returned and the shapes are scaled to unit maximum, not mass-normalised.
    Exact for isotropic bearings and supports; otherwise read the crossings of `campbell`.
    Example: undamped_modes(machine, {"impeller": 7.88e7, "coupling": 6.13e7}).criticals(n=2).
    """
    sysm = build_system(machine, rotor_damping=0.0, supports=supports) if system is None else system
    pairs = _stiffness_pairs(sysm.machine, bearing_stiffness)
    kb, _ = bearing_matrices(sysm.layout, pairs)
    Ks = 0.5 * (sysm.K + kb + (sysm.K + kb).T)
    if synchronous is None:
        lam, vec = eigh(Ks, sysm.M)
    elif synchronous in ("forward", "backward"):
        sign = 1.0 if synchronous == "forward" else -1.0
        lam, vec = eig(Ks, sysm.M - sign * sysm.polar)
        ok = np.isfinite(lam) & (np.abs(lam.imag) <= 1e-9 * np.abs(lam)) & (lam.real > 0)
        lam, vec = lam.real[ok], vec[:, ok].real
        order = np.argsort(lam)
        lam, vec = lam[order], vec[:, order]
        vec = vec / np.max(np.abs(vec), axis=0)
    else:
        raise InputError("synchronous", synchronous, "None, 'forward' or 'backward'")
    om = np.sqrt(np.maximum(lam, 0.0))
    nr = sysm.layout.n_rotor
    vec, plane = _planar_split(lam, vec, np.arange(0, nr, 4), np.arange(1, nr, 4))
    if n_modes is not None:
        om, vec, plane = om[:n_modes], vec[:, :n_modes], plane[:n_modes]
    return ModesResult(frequencies=om, shapes=vec, plane=plane,
                       station_z=np.asarray(sysm.machine.rotor.station_z),
                       bearing_stiffness=[k for k, _ in pairs], layout=sysm.layout)


def critical_speeds(machine: Machine, bearing_stiffness=None, n: int = 4, supports: bool = False,
                    synchronous: str | None = None) -> np.ndarray:
    """The lowest `n` undamped critical speeds [rad/s] (x-z plane modes) for given bearing
    stiffnesses; by default with rigid bearing supports and without gyroscopics (the classical
    undamped critical-speed calculation); synchronous="forward" includes the gyroscopic
    stiffening of forward synchronous whirl (see `undamped_modes`). A scalar per bearing means
    isotropic stiffness."""
    return undamped_modes(machine, bearing_stiffness, supports=supports,
                          synchronous=synchronous).criticals(0, n)


@dataclass(frozen=True)
class CriticalMapResult:
    """Undamped critical-speed map: stiffness (k,) [N/m] (the reference bearing's value, others
    scaled by `ratios`), criticals (k, n) [rad/s] in the x-z plane."""

    stiffness: np.ndarray
    criticals: np.ndarray
    ratios: tuple

    def to_dict(self) -> dict:
        return {"stiffness_N_m": self.stiffness.tolist(), "criticals_rad_s": self.criticals.tolist(),
                "criticals_rpm": (self.criticals * 30.0 / math.pi).tolist(), "ratios": list(self.ratios)}


def critical_speed_map(machine: Machine, stiffness, n_modes: int = 4, ratios=None,
                       supports: bool = False) -> CriticalMapResult:
    """Undamped criticals vs bearing stiffness. stiffness: (k,) values [N/m]; bearing b gets
    stiffness * ratios[b] in both directions (default ratios 1: equal stiffness at all bearings).
    supports: include housings and casing (default: rigid ground, the classical map)."""
    k = np.atleast_1d(np.asarray(stiffness, dtype=float))
    if np.any(~(k > 0)):
        raise InputError("stiffness", stiffness, "bearing stiffnesses > 0 N/m")
    nb = len(machine.bearings)
    ratios = tuple([1.0] * nb) if ratios is None else tuple(float(r) for r in ratios)
    if len(ratios) != nb or any(r < 0 for r in ratios):
        raise InputError("ratios", ratios, f"{nb} non-negative factors, one per bearing")
    sysm = build_system(machine, rotor_damping=0.0, supports=supports)
    out = np.full((k.size, n_modes), np.nan)
    for i, kv in enumerate(k):
        c = undamped_modes(machine, [kv * r for r in ratios], system=sysm).criticals(0, n_modes)
        out[i, :c.size] = c
    return CriticalMapResult(stiffness=k, criticals=out, ratios=ratios)


# ---- damped eigenvalues --------------------------------------------------------------------------

def state_matrix(M: np.ndarray, C: np.ndarray, K: np.ndarray, M_inv: np.ndarray | None = None) -> np.ndarray:
    """First-order form s' = A s, s = (q, q'): A = [[0, I], [-M^-1 K, -M^-1 C]] (2n, 2n).
    M_inv: a precomputed inverse of M (M is speed-independent), else M is solved."""
    n = M.shape[0]
    if M_inv is None:
        MiK, MiC = np.linalg.solve(M, K), np.linalg.solve(M, C)
    else:
        MiK, MiC = M_inv @ K, M_inv @ C
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -MiK
    A[n:, n:] = -MiC
    return A


def whirl_ratio(vec: np.ndarray, n_rotor: int) -> float:
    """w in [-1, 1] of a complex mode shape (see module docstring); > 0 forward."""
    X = vec[0:n_rotor:4]
    Y = vec[1:n_rotor:4]
    den = np.sum(np.abs(X) ** 2 + np.abs(Y) ** 2)
    return float(2.0 * np.sum(np.imag(X * np.conj(Y))) / den) if den > 0 else 0.0


@dataclass(frozen=True)
class CampbellResult:
    """Damped modes vs speed. speeds (s,) [rad/s]; frequencies (s, m) damped natural frequencies
    [rad/s], lowest first at each speed, or branch by branch when tracked (`campbell(track=True)`); real (s, m) Re(lambda) [1/s];
    log_decrement (s, m); damping_ratio (s, m); whirl (s, m) in [-1, 1] (> 0 forward); method: the
    bearing route ("coefficients": one (K, C) per speed; "frequency", "frequency-complex",
    "pad-dofs"); shapes (s, n, m) complex eigenvectors over the rotor/support DOFs (columns as
    frequencies; for MAC comparisons between routes)."""

    speeds: np.ndarray
    frequencies: np.ndarray
    real: np.ndarray
    log_decrement: np.ndarray
    damping_ratio: np.ndarray
    whirl: np.ndarray
    method: str = "coefficients"
    shapes: np.ndarray | None = None

    @property
    def forward(self) -> np.ndarray:
        return self.whirl > 0

    def synchronous_crossings(self, forward_only: bool = True) -> list[float]:
        """Speeds [rad/s] where a mode's frequency crosses the 1X line (omega_d = Omega),
        linearly interpolated between the sampled speeds (modes taken by sorted index)."""
        out = []
        d = self.frequencies - self.speeds[:, None]
        for j in range(d.shape[1]):
            for i in range(d.shape[0] - 1):
                if np.isfinite(d[i, j]) and np.isfinite(d[i + 1, j]) and d[i, j] * d[i + 1, j] < 0:
                    if forward_only and not (self.whirl[i, j] > 0 and self.whirl[i + 1, j] > 0):
                        continue
                    t = d[i, j] / (d[i, j] - d[i + 1, j])
                    out.append(float(self.speeds[i] + t * (self.speeds[i + 1] - self.speeds[i])))
        return sorted(out)

    def to_dict(self) -> dict:
        return {"speeds_rad_s": self.speeds.tolist(), "frequencies_rad_s": self.frequencies.tolist(),
                "real_1_s": self.real.tolist(), "log_decrement": self.log_decrement.tolist(),
                "damping_ratio": self.damping_ratio.tolist(), "whirl": self.whirl.tolist(),
                "method": self.method}


def damped_modes(system: LinearSystem, speed: float, pairs, n_modes: int):
    """Lowest `n_modes` oscillatory eigenvalues (Im > 0) at `speed`: (lambda (m,), vectors (n, m))."""
    M, C, K = system.matrices(speed, pairs)
    n = M.shape[0]
    lam, vec = eig(state_matrix(M, C, K, system.M_inv))
    osc = np.nonzero(lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0))[0]
    osc = osc[np.argsort(lam[osc].imag)][:n_modes]
    return lam[osc], vec[:n, osc]


def _mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion |a_i^H b_j|^2 / (|a_i|^2 |b_j|^2) between columns, (ma, mb)."""
    num = np.abs(a.conj().T @ b) ** 2
    return num / np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))


def campbell_loop(speeds: np.ndarray, eig_at, n_modes: int, n_rotor: int, track: bool) -> CampbellResult:
    """CampbellResult from `eig_at(speed, m) -> (lambda (k,), vectors (n, k))`, the k <= m lowest
    oscillatory modes at each speed (vectors over the rotor/support DOFs); `campbell`'s tracking
    (track=True asks eig_at for n_modes + 4 candidates and follows the branches by MAC)."""
    from scipy.optimize import linear_sum_assignment

    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    shape = (sp.size, n_modes)
    fr, re, wh = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    prev, shapes = None, None
    for i, s in enumerate(sp):
        lam, vec = eig_at(s, n_modes + (4 if track else 0))
        if track and prev is not None and lam.size:
            rows, cols = linear_sum_assignment(-_mac(prev, vec))
            order = np.full(prev.shape[1], -1)
            order[rows] = cols
            keep = order[order >= 0]
            lam, vec = lam[keep], vec[:, keep]
        else:
            lam, vec = lam[:n_modes], vec[:, :n_modes]
        prev = vec
        m = lam.size
        fr[i, :m], re[i, :m] = lam.imag, lam.real
        wh[i, :m] = [whirl_ratio(vec[:, j], n_rotor) for j in range(m)]
        if shapes is None:
            shapes = np.full((sp.size, vec.shape[0], n_modes), np.nan, dtype=complex)
        shapes[i, :, :m] = vec
    mag = np.hypot(fr, re)
    return CampbellResult(speeds=sp, frequencies=fr, real=re, log_decrement=-2.0 * math.pi * re / fr,
                          damping_ratio=-re / mag, whirl=wh, shapes=shapes)


def campbell(machine: Machine, speeds, coefficients=None, n_modes: int = 8, rotor_damping=None,
             supports: bool = True, track: bool = False) -> CampbellResult:
    """Damped eigenvalues vs speed with speed-dependent bearing coefficients.

    speeds: (s,) [rad/s], ascending for tracking; coefficients: see module docstring (callable
    speed -> [(K, C), ...]); n_modes: oscillatory modes kept per speed (padded with NaN when fewer
    exist). track: False sorts by frequency at each speed (column j = j-th lowest); True follows
    each mode from speed to speed by its shape (the assignment maximising the summed MAC with the
    previous speed's shapes among the n_modes + 4 lowest candidates), so that columns are branches
    through crossings (the first speed's order starts the branches).
    The coefficients are the same for every mode at a speed (e.g. synchronously reduced, omega =
    Omega); for frequency-dependent bearings see `campbell_frequency` and
    `tpjb.linear.padded_system.campbell_pad_dofs`.
    """
    sysm = build_system(machine, rotor_damping, supports)

    def eig_at(s, m):
        return damped_modes(sysm, s, sysm.pairs(s, coefficients), m)

    return campbell_loop(speeds, eig_at, n_modes, sysm.layout.n_rotor, track)


def _newton_mode(T, dT, lam: complex, v: np.ndarray, tol: float, max_iter: int):
    """Inverse-iteration Newton for T(lambda) v = 0 (normalisation c^H v = 1, c = v0 / |v0|^2):
    u = T^-1 T' v, lambda <- lambda - c^H v / c^H u, v <- u / c^H u. Converged when the step is
    <= tol |lambda|, or when it has reached the round-off floor of an ill-conditioned T (a step
    <= 1e-6 |lambda| that no longer halves). Returns (lambda, v, iterations, converged)."""
    c = v / np.vdot(v, v)
    prev = math.inf
    for it in range(1, max_iter + 1):
        u = np.linalg.solve(T(lam), dT(lam) @ v)
        cu = np.vdot(c, u)
        new = lam - np.vdot(c, v) / cu
        v = u / cu
        step = abs(new - lam)
        if step <= tol * abs(new) or (step <= 1e-6 * abs(new) and step > 0.5 * prev):
            return new, v, it, True
        lam, prev = new, step
    return lam, v, max_iter, False


def _bearing_sum(lay: SupportLayout, zs) -> np.ndarray:
    """sum_b D_b^T Z_b D_b (n, n) complex."""
    out = np.zeros((lay.n_dof, lay.n_dof), dtype=complex)
    for D, z in zip(lay.relative, zs):
        out += D.T @ z @ D
    return out


def _follow_mode(K0, C0, M, impedance, z_start, lam, v, steps: int, complex_frequency: bool,
                 lay: SupportLayout, tol: float, max_iter: int):
    """One eigenpair of the frequency-dependent problem (see `campbell_frequency`) from the guess
    (lam, v): along the homotopy Z_t = Z_start + t (Z - Z_start), t = 1/steps ... 1 (z_start None:
    t = 1 directly). impedance: s -> [Z_b(s)]. Returns (lambda, v, converged)."""
    t_now = [1.0]

    def imp(x):
        zs = impedance(x)
        if z_start is None:
            return zs
        t = t_now[0]
        return [a + t * (z - a) for a, z in zip(z_start, zs)]

    if complex_frequency:
        def T(x):
            return K0 + x * C0 + x * x * M + _bearing_sum(lay, imp(x))

        def dT(x):
            h = 1e-6 * abs(x)
            dz = [(a - b) / (2 * h) for a, b in zip(imp(x + h), imp(x - h))]
            return C0 + 2 * x * M + _bearing_sum(lay, dz)
    else:
        def reduced(x):
            w = abs(x.imag)
            zs = imp(1j * w)
            return _bearing_sum(lay, [z.real for z in zs]), _bearing_sum(lay, [z.imag / w for z in zs])

        def T(x):
            kb, cb = reduced(x)
            return K0 + kb + x * (C0 + cb) + x * x * M

        def dT(x):
            return C0 + reduced(x)[1] + 2 * x * M

    ok = True
    for t in (np.linspace(0.0, 1.0, steps + 1)[1:] if z_start is not None else (1.0,)):
        t_now[0] = t
        lam, v, _, ok = _newton_mode(T, dT, lam, v, tol if t == 1.0 else 1e-6, max_iter)
        if not ok:
            break
    return lam, v, ok


def campbell_frequency(machine: Machine, speeds, impedance, n_modes: int = 8, rotor_damping=None,
                       supports: bool = True, track: bool = False, complex_frequency: bool = False,
                       sense: int = 1, tol: float = 1e-11, max_iter: int = 100,
                       steps: int = 8, start_ratios=(1.0,), starts=None) -> CampbellResult:
    """Damped eigenvalues with frequency-dependent bearings, each mode at its own frequency.

    impedance: callable (speed [rad/s], s complex [1/s]) -> [Z_b(s)] complex 2x2 per bearing, the
    bearing dynamic stiffness at the Laplace variable s (s = j omega: K(omega) + j omega C(omega);
    e.g. `tpjb.linear.padded_system.BearingModels.impedance`).
    complex_frequency=False (the classical iteration): each eigenvalue lambda is found with the
    reduced 2x2 coefficients K(omega) = Re Z(j omega), C(omega) = Im Z(j omega) / omega evaluated at
    its own damped natural frequency omega = Im(lambda) (fixed point in omega); exact for harmonic
    motion at omega, so it differs from the pad-DOF eigenvalue only through Re(lambda) != 0:
    Z(lambda) - Z(j omega) ~ Re(lambda) dZ/ds, first order in the damping.
    complex_frequency=True: the roots of det(K + lambda C + lambda^2 M + sum D^T Z(lambda) D) = 0,
    Z at the complex eigenvalue itself, which are exactly the eigenvalues of the system with the
    bearings' internal (pad) DOFs in the state.
    Both start from the eigenvalues with the coefficients at omega_g = r Omega for each r of
    start_ratios (the synchronous ones among them; one start set cannot reach every mode when Z
    varies strongly with frequency, e.g. near a pad resonance) and follow each along the homotopy
    Z_t = Z(j omega_g) + t (Z - Z(j omega_g)), t = 1/steps ... 1 (so that a mode
    cannot jump to a neighbour when the coefficients change strongly with frequency), with the
    Newton iteration of `_newton_mode` at each t (dZ/ds by a central difference, step 1e-6 |s|;
    |delta lambda| <= 1e-6 |lambda| on the way, tol at t = 1). Modes that do not converge within
    max_iter, and duplicates (two starts reaching one root with one shape, MAC > 0.99), are left
    out. starts: optional
    callable speed -> (lambda (k,), vectors (n, k)) of further guesses, refined by Newton at t = 1
    directly (e.g. the pad-DOF eigenvalues, to compare the routes mode by mode).
    sense: turning sense (+1 ccw) of the gyroscopic term. Other arguments as `campbell`.
    """
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if sp.size == 0 or np.any(~(sp > 0)):
        raise InputError("speeds", speeds, "speeds > 0 rad/s (frequency-dependent bearings)")
    sysm = build_system(machine, rotor_damping, supports)
    lay = sysm.layout

    def eig_at(s, m):
        K0, C0, M = sysm.K, sysm.C + sense * s * sysm.G, sysm.M
        seeds = []                          # (Z_start per bearing or None, lambda0, v0, homotopy steps)
        for ratio in start_ratios:
            z_start = impedance(s, 1j * ratio * s)
            pairs = [(z.real, z.imag / (ratio * s)) for z in z_start]
            lam0, vec0 = damped_modes(dataclasses.replace(sysm, C=C0, G=0 * sysm.G), 0.0, pairs, m + 2)
            seeds += [(z_start, lam0[j], vec0[:, j], steps) for j in range(lam0.size)]
        if starts is not None:
            lam0, vec0 = starts(s)
            seeds += [(None, lam0[j], vec0[:, j], 1) for j in range(np.size(lam0))]
        lams, vecs = [], []
        for z_start, lam, v, nsteps in seeds:
            lam, v, ok = _follow_mode(K0, C0, M, lambda x: impedance(s, x), z_start, complex(lam),
                                      np.asarray(v, dtype=complex), nsteps, complex_frequency, lay,
                                      tol, max_iter)
            if not ok or not lam.imag > 0 or any(abs(lam - o) <= 1e-7 * abs(lam) and
                                                 _mac(v[:, None], w[:, None])[0, 0] > 0.99
                                                 for o, w in zip(lams, vecs)):
                continue                    # (a repeated root with another shape is kept)
            lams.append(lam)
            vecs.append(v)
        order = np.argsort([x.imag for x in lams])[:m]
        if not lams:
            return np.zeros(0, complex), np.zeros((M.shape[0], 0), complex)
        return np.array(lams)[order], np.array(vecs).T[:, order]

    res = campbell_loop(sp, eig_at, n_modes, lay.n_rotor, track)
    return dataclasses.replace(res, method="frequency-complex" if complex_frequency else "frequency")


# ---- statics --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class StaticResult:
    """Static deflection under gravity. deflection (n_dof,) [m, rad]; bearing_loads (n_b, 2) [N]:
    the static load each bearing carries, in the convention of `tpjb.nonlinear.bearing` (the load
    on the journal, (0, -W) for a downward load W; the bearing pushes back with the opposite);
    journal_relative (n_b, 2) [m] journal displacement relative to its housing."""

    deflection: np.ndarray
    bearing_loads: np.ndarray
    journal_relative: np.ndarray
    bearings: tuple[str, ...]

    def to_dict(self) -> dict:
        return {"bearings": list(self.bearings), "bearing_loads_N": self.bearing_loads.tolist(),
                "journal_relative_m": self.journal_relative.tolist()}


def static_loads(machine: Machine, bearing_stiffness=None, supports: bool = False,
                 point_loads: dict | None = None) -> StaticResult:
    """Gravity statics of rotor on bearing springs: (K + K_b) q = f_gravity + f_point, bearing load
    L_b = K_b D_b q (so that sum_b L_b = total rotor weight vector (0, -m g) plus the point loads).
    With two bearings the loads do not depend on the stiffness values (statically determinate);
    stiffness spec as in `undamped_modes` (None: the case's constant stiffness). Only the rotor
    weight is applied (housing and casing weight go straight to ground). point_loads: optional
    {station index: (f_x, f_y)} [N] extra forces on the rotor (e.g. (0, -W) for a weight W)."""
    sysm = build_system(machine, rotor_damping=0.0, supports=supports)
    pairs = _stiffness_pairs(sysm.machine, bearing_stiffness)
    kb, _ = bearing_matrices(sysm.layout, pairs)
    f = sysm.gravity.copy()
    for station, (fx, fy) in (point_loads or {}).items():
        if not 0 <= int(station) < machine.rotor.n_stations:
            raise InputError("point load station", station, f"0 <= station < {machine.rotor.n_stations}")
        f[4 * int(station)] += fx                 # rotor DOFs (x, y, theta_x, theta_y) per station
        f[4 * int(station) + 1] += fy
    q = np.linalg.solve(sysm.K + kb, f)
    rel = np.array([D @ q for D in sysm.layout.relative])
    loads = np.array([k @ r for (k, _), r in zip(pairs, rel)])
    return StaticResult(deflection=q, bearing_loads=loads, journal_relative=rel, bearings=sysm.layout.names)
