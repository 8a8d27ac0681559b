"""Rotor + housings + casing + tilting-pad bearings with the pad DOFs kept in the state.

Equations (SI; DOF layout of `tpjb.nonlinear.supports`, bearing DOFs of `tpjb.linear.bearing_model`)
----------------------------------------------------------------------------------------------------
System vector Q = [ q (n: rotor | flexible housings | casing) | p_0 | p_1 | ... ], p_b the active pad
DOFs of bearing b: xi_k (pad translation along its pivot direction e_k = (cos phi_k, sin phi_k),
ABSOLUTE, i.e. in the ground frame) and delta_k (tilt; housings do not rotate about z, so absolute =
relative). The full linearised bearing model (`tpjb.linear.coefficients.FullCoefficients`) is written
in the bearing's own coordinates, all relative to the housing point h_b:

    q_b = (r_b, xi_rel, delta) = T_b Q,   r_b = D_b q (journal - housing point, `supports`),
    xi_rel,k = xi_k - e_k^T H_b q,        delta_k = delta_k,

and its reaction on those coordinates is dQ_b = -K_b q_b - C_b q_b' (journal rows: film force on the
journal; xi rows: film radial force minus pivot load, the Hertz pivot stiffness included on the xi
diagonal exactly as the full model has it; delta rows: film moment about the pivot). By virtual work
the forces on Q are T_b^T dQ_b, so the bearing adds T_b^T K_b T_b and T_b^T C_b T_b. The pad inertia
acts on absolute accelerations: M_b (diag(0, 0, m_pad, I_eff, ...)) is added on the absolute pad
DOFs. Hence the pad equations read m_k (xi_rel,k'' + e_k^T H_b q'') = Q_xi,k, the transient's pad
equation (`tpjb.nonlinear.system.pad_derivatives` with the housing acceleration). The pads have no
tangential DOF: their tangential mass (and the radial one on rigid pivots) moves with the housing
point, H_b^T M_carried H_b (`carried_pad_mass`, as `tpjb.nonlinear.machine_system`). So

    M_Q Q'' + (C_Q + s Omega G) Q' + K_Q Q = F,      M_Q = blkdiag(M + sum_b H_b^T M_carried,b H_b, M_pads),
    C_Q = C + sum_b T_b^T C_b T_b,  K_Q = K + sum_b T_b^T K_b T_b

(M, C, K, G of `tpjb.linear.rotordynamics.build_system`, s the turning sense of the bearings, +1 for
counter-clockwise). Reaction on the housing point (rows H_b^T of T_b^T): -(journal film force) -
sum_k e_k Q_xi,k = sum_k e_k f_pivot,k + sum_k t_k F_t,k: the pivot loads plus the pads' tangential
film forces (F_t,k = -M_k/(R+t) in the 1-D film), carried by the pivots tangentially -- the
force path of the transient (`tpjb.nonlinear.machine_system`). Pads whose film and pivot carry
nothing (all K, C rows and columns zero) are dropped, as in `FullCoefficients.reduced_impedance`
(their mass is then not carried either).

Eliminating the pad DOFs of a harmonic motion e^{s t} gives exactly the Schur complement
Z_b(s) = Z_jj - Z_jp Z_pp^-1 Z_pj of Z(s) = K_b + s C_b + s^2 M_b (`BearingDofs.reduced_impedance`), so the
synchronous response of this system equals the impedance-reduced response at s = j Omega, and its
eigenvalues lambda are the roots of det(K + lambda C + lambda^2 M + sum_b D_b^T Z_b(lambda) D_b) = 0
(`tpjb.linear.rotordynamics.campbell_frequency(..., complex_frequency=True)`, the independent route).

Bearing coefficients per speed: `BearingModels` solves each bearing's static equilibrium at the
static load from the model's own gravity statics (`rotordynamics.static_loads`) and linearises it
(`tpjb.linear.coefficients.bearing_coefficients`), cached per speed, each new speed started from the
nearest cached equilibrium. Refs.: Lund, "Spring and damping coefficients for the tilting-pad
journal bearing", ASLE Trans. 7 (1964) 342-352; Allaire, Parsell & Barrett, Wear 72 (1981) 29-44.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import control
import numpy as np

from tpjb.linear.coefficients import coupled_dofs, reduced_impedance
from tpjb.linear.rotordynamics import (CampbellResult, LinearSystem, build_system, campbell_loop,
                                       state_matrix, static_loads)
from tpjb.linear.statespace import (UnbalanceResponse, _check_unbalances, _input_phasor, force_input,
                                    output_matrix, response_from_outputs)
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.machine_system import pad_housing_mass
from tpjb.nonlinear.rotor import Machine
from tpjb.nonlinear.system import BearingBlock


@dataclass(frozen=True)
class BearingDofs:
    """Linearised bearing in its own coordinates (x, y relative to the housing, active pad DOFs).

    K, C, M (n, n) [SI per DOF pair]; kinds (n - 2,) 'xi' or 'delta'; directions (n - 2, 2) e_k for
    xi rows (zero for delta rows); names (n,) DOF names; housing_mass (2, 2) [kg]: the pads' mass
    that moves with the housing point, sum_k m_pad (e_t e_t^T + l e_r e_r^T) (tangential always,
    radial when the translation is locked, l = 1), as in `tpjb.nonlinear.machine_system`."""

    name: str
    K: np.ndarray
    C: np.ndarray
    M: np.ndarray
    kinds: tuple[str, ...]
    directions: np.ndarray
    names: tuple[str, ...]
    housing_mass: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((2, 2)))

    @property
    def n_pad(self) -> int:
        return self.K.shape[0] - 2

    def impedance(self, s: complex) -> np.ndarray:
        """K + s C + s^2 M (complex (n, n)) at the Laplace variable s [1/s]."""
        return self.K + s * self.C + s * s * self.M

    def reduced_impedance(self, s: complex) -> np.ndarray:
        """Z_b(s) = Z_jj - Z_jp Z_pp^-1 Z_pj, complex (2, 2) [N/m], of Z = `impedance(s)`
        (`tpjb.linear.coefficients.reduced_impedance`); s = j omega gives K(omega) + j omega C(omega)
        of the frequency-reduced coefficients."""
        return reduced_impedance(self.impedance(s))


def bearing_dofs(name: str, full, bearing) -> BearingDofs:
    """BearingDofs from a `FullCoefficients` of `bearing` (its pivot angles give e_k)."""
    act = coupled_dofs(full.K, full.C)
    names = tuple(n for n, a in zip(full.dof_names, act) if a)
    phi = bearing.pivot_angles_rad
    kinds, dirs = [], []
    for n in names[2:]:
        kind, k = n.split("_")
        kinds.append(kind)
        dirs.append((np.cos(phi[int(k)]), np.sin(phi[int(k)])) if kind == "xi" else (0.0, 0.0))
    ix = np.ix_(act, act)
    return BearingDofs(name=name, K=full.K[ix].copy(), C=full.C[ix].copy(), M=full.M[ix].copy(),
                       kinds=tuple(kinds), directions=np.array(dirs, dtype=float).reshape(-1, 2),
                       names=names, housing_mass=carried_pad_mass(bearing))


def carried_pad_mass(bearing) -> np.ndarray:
    """sum_k m_pad (e_t e_t^T + l e_r e_r^T)(phi_k) (2, 2) [kg]: pad mass moving with the housing
    (l = 1 when the pad translation is locked: rigid pivot or fixed pads); zero for plain bearings.
    The transient's own matrix (`tpjb.nonlinear.machine_system.pad_housing_mass`) of this bearing
    with the housing point's identity map H = I."""
    if bearing.kind == "plain":
        return np.zeros((2, 2))
    return pad_housing_mass([BearingBlock(bearing)], np.eye(2)[None])


def constant_dofs(name: str, K, C) -> BearingDofs:
    """A bearing without pad DOFs: constant 2x2 (K, C) [N/m, N s/m]."""
    return BearingDofs(name=name, K=np.asarray(K, float), C=np.asarray(C, float), M=np.zeros((2, 2)),
                       kinds=(), directions=np.zeros((0, 2)), names=("x", "y"))


def turning_sense(machine: Machine) -> int:
    """+1 / -1: the common rotation of the machine's bearing models (+1 when none has a model)."""
    senses = {b.bearing.rotation for b in machine.bearings if b.bearing is not None}
    if len(senses) > 1:
        raise InputError("bearing rotation", sorted(senses), "the same turning sense for every bearing")
    return senses.pop() if senses else 1


class BearingModels:
    """The machine's bearing models linearised per speed at the gravity static loads (cached).

    machine: with a `bearing` model on every support (supports with only constant coefficients keep
    them, without pad DOFs); loads: (n_b, 2) static loads on the journals [N] (default: the model's
    own gravity statics, `static_loads`, with rigid bearing supports; with two bearings they do not
    depend on the stiffness used); rel_step, film_backend, pad_gravity (pads' own weight in the
    statics, default off): as `bearing_coefficients`.
    Attributes after use: seconds (time spent in equilibrium + coefficients), solves (count).
    """

    def __init__(self, machine: Machine, loads=None, rel_step: float = 1e-4, film_backend=None,
                 pad_gravity: float = 0.0):
        self.machine = machine
        if loads is None:
            stiff = None if all(b.stiffness is not None for b in machine.bearings) else 1e8
            loads = static_loads(machine, stiff).bearing_loads
        self.loads = np.asarray(loads, dtype=float).reshape(len(machine.bearings), 2)
        self.rel_step = rel_step
        self.film_backend = film_backend
        self.pad_gravity = float(pad_gravity)
        self._points: dict[float, tuple] = {}
        self._dofs: dict[float, tuple] = {}
        self.seconds = 0.0
        self.solves = 0

    def points(self, speed: float) -> tuple:
        """BearingPoint per bearing (None for constant-coefficient supports) at `speed` [rad/s]."""
        from tpjb.linear.coefficients import bearing_coefficients

        key = float(speed)
        if key in self._points:
            return self._points[key]
        if not key > 0:
            raise InputError("speed", speed, "> 0 rad/s for bearing-model coefficients")
        near = min(self._points, key=lambda s: abs(s - key)) if self._points else None
        t0 = time.perf_counter()
        out = []
        for b, sup in enumerate(self.machine.bearings):
            if sup.bearing is None:
                out.append(None)
                continue
            start = None if near is None else self._points[near][b].equilibrium.q
            out.append(bearing_coefficients(sup.bearing, key, self.loads[b], start=start,
                                            rel_step=self.rel_step, film_backend=self.film_backend,
                                            pad_gravity=self.pad_gravity))
        self.seconds += time.perf_counter() - t0
        self.solves += 1
        self._points[key] = tuple(out)
        return self._points[key]

    def dofs(self, speed: float) -> tuple[BearingDofs, ...]:
        """BearingDofs per bearing at `speed` (constant supports: their case (K, C))."""
        key = float(speed)
        if key not in self._dofs:
            out = []
            for sup, p in zip(self.machine.bearings, self.points(key)):
                if p is None:
                    out.append(constant_dofs(sup.name, np.diag(sup.stiffness), np.diag(sup.damping)))
                else:
                    out.append(bearing_dofs(sup.name, p.full, sup.bearing))
            self._dofs[key] = tuple(out)
        return self._dofs[key]

    def impedance(self, speed: float, s: complex | None = None) -> list[np.ndarray]:
        """Z_b(s) per bearing at `speed` (s default j speed: the synchronous impedance)."""
        s = 1j * speed if s is None else s
        return [b.reduced_impedance(s) for b in self.dofs(speed)]

    def synchronous(self, speed: float) -> list:
        """[(K(Omega), C(Omega))] per bearing: the synchronously reduced 2x2 coefficients (the
        `coefficients` callable of `campbell` / `unbalance_response`)."""
        return self.reduced(speed, speed)

    def reduced(self, speed: float, omega: float) -> list:
        """[(K(omega), C(omega))] per bearing at whirl frequency omega > 0 [rad/s]."""
        out = []
        for z in self.impedance(speed, 1j * omega):
            out.append((z.real.copy(), z.imag / omega))
        return out


# ---- assembly ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class PaddedSystem:
    """M, C (with gyroscopics at `speed`), K (N, N) of rotor + supports + bearings with pad DOFs.

    n_base: DOFs of the rotor/support part (`LinearSystem.layout.n_dof`); pad_slices[b]: bearing b's
    pad DOFs in Q; transforms[b] (n_b, N): T_b (module docstring); bearings: the BearingDofs."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    n_base: int
    pad_slices: tuple[slice, ...]
    transforms: tuple[np.ndarray, ...]
    bearings: tuple[BearingDofs, ...]
    speed: float
    system: LinearSystem

    def dynamic_stiffness(self, s: complex) -> np.ndarray:
        """K + s C + s^2 M (complex (N, N))."""
        return self.K + s * self.C + s * s * self.M


def assemble(system: LinearSystem, speed: float, bearings, sense: int = 1) -> PaddedSystem:
    """Padded matrices at `speed` [rad/s] from the speed-independent `system` and one BearingDofs per
    bearing (module docstring). sense: turning sense (+1 ccw) multiplying the gyroscopic matrix."""
    lay = system.layout
    bearings = tuple(bearings)
    if len(bearings) != len(lay.relative):
        raise InputError("bearings", len(bearings), f"one BearingDofs per bearing ({len(lay.relative)})")
    n = lay.n_dof
    N = n + sum(b.n_pad for b in bearings)
    M = np.zeros((N, N))
    C = np.zeros((N, N))
    K = np.zeros((N, N))
    M[:n, :n] = system.M
    C[:n, :n] = system.C + sense * speed * system.G
    K[:n, :n] = system.K
    slices, transforms, i0 = [], [], n
    for D, H, b in zip(lay.relative, lay.housing, bearings):
        sl = slice(i0, i0 + b.n_pad)
        T = np.zeros((2 + b.n_pad, N))
        T[:2, :n] = D
        A = np.zeros_like(T)                         # absolute coordinates (pad inertia)
        for i, kind in enumerate(b.kinds):
            T[2 + i, i0 + i] = 1.0
            A[2 + i, i0 + i] = 1.0
            if kind == "xi":
                T[2 + i, :n] -= b.directions[i] @ H
        K += T.T @ b.K @ T
        C += T.T @ b.C @ T
        M += A.T @ b.M @ A
        M[:n, :n] += H.T @ b.housing_mass @ H
        slices.append(sl)
        transforms.append(T)
        i0 += b.n_pad
    return PaddedSystem(M=M, C=C, K=K, n_base=n, pad_slices=tuple(slices), transforms=tuple(transforms),
                        bearings=bearings, speed=float(speed), system=system)


def pad_fraction(psys: PaddedSystem, vecs: np.ndarray) -> np.ndarray:
    """Share of v^H M v in the pad DOFs for each column of vecs (N, m): ~0 for rotor modes
    (pads follow with ~1 kg against the rotor's hundreds), ~1 for pad modes."""
    Mv = psys.M @ vecs
    tot = np.real(np.sum(np.conj(vecs) * Mv, axis=0))
    n = psys.n_base
    pad = np.real(np.sum(np.conj(vecs[n:]) * Mv[n:], axis=0))
    return pad / np.maximum(tot, 1e-300)


def padded_modes(psys: PaddedSystem, n_modes: int, max_pad_fraction: float = 0.5):
    """Lowest `n_modes` oscillatory (Im > 0) eigenvalues of the padded system whose pad share
    (`pad_fraction`) is <= max_pad_fraction: (lambda (m,), vectors (N, m), pad_fraction (m,))."""
    from scipy.linalg import eig

    N = psys.M.shape[0]
    lam, vec = eig(state_matrix(psys.M, psys.C, psys.K))
    osc = np.nonzero(lam.imag > 1e-9 * np.maximum(np.abs(lam), 1.0))[0]
    osc = osc[np.argsort(lam[osc].imag)]
    v = vec[:N, osc]
    pf = pad_fraction(psys, v)
    keep = np.nonzero(pf <= max_pad_fraction)[0][:n_modes]
    return lam[osc][keep], v[:, keep], pf[keep]


def campbell_pad_dofs(machine: Machine, speeds, models: BearingModels | None = None, n_modes: int = 8,
                      rotor_damping=None, supports: bool = True, track: bool = False,
                      max_pad_fraction: float = 0.5) -> CampbellResult:
    """Damped eigenvalues vs speed of rotor + supports + bearings with pad DOFs (module docstring).

    speeds (s,) [rad/s] > 0; models: the bearing linearisations (default BearingModels(machine));
    pad modes (pad share of v^H M v above max_pad_fraction) are left out; other arguments as
    `tpjb.linear.rotordynamics.campbell`. Whirl and MAC tracking use the rotor/support DOFs."""
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if sp.size == 0 or np.any(~(sp > 0)):
        raise InputError("speeds", speeds, "speeds > 0 rad/s (bearing-model coefficients)")
    models = BearingModels(machine) if models is None else models
    sysm = build_system(machine, rotor_damping, supports)
    sense = turning_sense(machine)

    def eig_at(s, m):
        psys = assemble(sysm, s, models.dofs(s), sense)
        lam, vec, _ = padded_modes(psys, m, max_pad_fraction)
        return lam, vec[:psys.n_base]

    res = campbell_loop(sp, eig_at, n_modes, sysm.layout.n_rotor, track)
    return dataclasses.replace(res, method="pad-dofs")


def pad_dof_starts(machine: Machine, models: BearingModels, n_modes: int = 8, rotor_damping=None,
                   supports: bool = True, max_pad_fraction: float = 0.5):
    """Callable speed -> (lambda (k,), vectors (n_base, k)): the padded system's rotor modes, as
    `starts` for `tpjb.linear.rotordynamics.campbell_frequency` (mode-by-mode comparison)."""
    sysm = build_system(machine, rotor_damping, supports)
    sense = turning_sense(machine)

    def starts(s):
        psys = assemble(sysm, s, models.dofs(s), sense)
        lam, vec, _ = padded_modes(psys, n_modes, max_pad_fraction)
        return lam, vec[:psys.n_base]

    return starts


# ---- synchronous response ---------------------------------------------------------------------
def padded_output_matrix(psys: PaddedSystem) -> np.ndarray:
    """Output matrix (n_out, 2N) of the padded state (Q, Q'): the rows of
    `tpjb.linear.statespace.output_matrix` (zero on the pad DOFs)."""
    base = output_matrix(psys.system)
    n, N = psys.n_base, psys.M.shape[0]
    out = np.zeros((base.shape[0], 2 * N))
    out[:, :n] = base[:, :n]
    out[:, N:N + n] = base[:, n:]
    return out


def padded_state_space(psys: PaddedSystem, stations) -> control.StateSpace:
    """control.ss model of the padded system: state (Q, Q'), inputs (f_x, f_y) [N] at each of
    `stations`, outputs as `tpjb.linear.statespace.output_index` [m, m/s]."""
    N = psys.M.shape[0]
    Minv = np.linalg.inv(psys.M)
    S = np.zeros((N, 2 * len(stations)))
    S[:psys.n_base] = force_input(psys.system, stations)
    A = state_matrix(psys.M, psys.C, psys.K, Minv)
    B = np.vstack([np.zeros_like(S), Minv @ S])
    Cy = padded_output_matrix(psys)
    return control.ss(A, B, Cy, np.zeros((Cy.shape[0], B.shape[1])))


def unbalance_response_pad_dofs(machine: Machine, unbalances, speeds, models: BearingModels | None = None,
                                method: str = "direct", rotor_damping=None,
                                supports: bool = True) -> UnbalanceResponse:
    """Synchronous unbalance response of the padded system at each of `speeds` [rad/s] > 0.

    method "direct": (K_Q + j Omega C_Q - Omega^2 M_Q) Q = F; "control": the `padded_state_space`
    model evaluated at j Omega. Bearing dynamic load (force of the journal on the bearing):
    F_b = [K_b + j Omega C_b - Omega^2 M_b]_journal rows T_b Q. Result as
    `tpjb.linear.statespace.unbalance_response` (method "pad-dofs/<method>")."""
    if method not in ("control", "direct"):
        raise InputError("method", method, "'control' or 'direct'")
    ub = _check_unbalances(machine, unbalances)
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if sp.size == 0 or np.any(~np.isfinite(sp)) or np.any(~(sp > 0)):
        raise InputError("speeds", speeds, "finite speeds > 0 rad/s (bearing-model coefficients)")
    models = BearingModels(machine) if models is None else models
    sysm = build_system(machine, rotor_damping, supports)
    sense = turning_sense(machine)
    stations = sorted({u.station for u in ub})
    u0 = _input_phasor(ub, stations)
    nb = len(sysm.layout.relative)
    n_out = output_matrix(sysm).shape[0]
    Y = np.zeros((sp.size, n_out), dtype=complex)
    load = np.zeros((sp.size, nb, 2), dtype=complex)
    for i, w in enumerate(sp):
        psys = assemble(sysm, w, models.dofs(w), sense)
        N = psys.M.shape[0]
        f = np.zeros(N, dtype=complex)
        f[:psys.n_base] = force_input(sysm, stations) @ (u0 * w**2)
        if method == "control":
            H = padded_state_space(psys, stations)(1j * w)
            Y[i] = np.asarray(H).reshape(n_out, -1) @ (u0 * w**2)
            Q = np.linalg.solve(psys.dynamic_stiffness(1j * w), f)
        else:
            Q = np.linalg.solve(psys.dynamic_stiffness(1j * w), f)
            Y[i] = padded_output_matrix(psys) @ np.concatenate([Q, 1j * w * Q])
        for b, (T, bd) in enumerate(zip(psys.transforms, psys.bearings)):
            load[i, b] = bd.impedance(1j * w)[:2] @ (T @ Q)
    return response_from_outputs(sysm, sp, Y, load, f"pad-dofs/{method}")
