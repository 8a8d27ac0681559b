"""Synchronous unbalance response of rotor + bearings + housings + casing with python-control.

At each speed Omega [rad/s] the linear system of `tpjb.linear.rotordynamics` (bearing
coefficients and gyroscopics evaluated at Omega) is written as a state-space model
(`control.ss`), state s = (q, q'):

    s' = A s + B u,   A = [[0, I], [-M^-1 K, -M^-1 (C + Omega G)]],   B = [[0], [M^-1 S]]
    y  = C_y s

u: the forces (f_x, f_y) at each unbalance station (S (n, 2 n_u) places them on the DOFs);
y: the journal motion relative to its housing at each bearing (x, y), the same relative velocity,
the housing-point displacement, the casing DOFs (x_c, y_c, theta_xc, theta_yc) and the x, y of every
rotor station. The model is evaluated at s = j Omega (its frequency response at the running
speed): the unbalance m e at phase phi loads the shaft with f_x = Re(m e Omega^2 e^{j phi} e^{j Omega t}),
f_y = Re(-j m e Omega^2 e^{j phi} e^{j Omega t}) (see `tpjb.nonlinear.rotor.unbalance_phasor`), so every
output is a phasor Y with y(t) = Re(Y e^{j Omega t}). Bearing dynamic load (force on the bearing from
the journal): F_b = (K_b + j Omega C_b) R_b with R_b the relative-motion phasor.

method="direct" solves the same equations as (K + j Omega (C + Omega G) - Omega^2 M) Q = F; the tests
show it equals the control.ss frequency response to round-off. It is the faster route.

Phase: phasor argument [rad] relative to the unbalance reference mark (response x = |X| cos(Omega t +
arg X)); a lagging response has arg < 0. Orbit ellipse of (X, Y): z = x + i y = A e^{i Omega t} +
B e^{-i Omega t}, A = (X + iY)/2, B = (conj X + i conj Y)/2; semi-major |A| + |B|, semi-minor ||A| - |B||,
forward (in the sense of rotation) when |A| > |B|, major axis at angle (arg A + arg B)/2 from +x.

Bearing coefficient hook: `coefficients` as in `tpjb.nonlinear.supports.coefficient_pairs`,
in particular a callable speed -> [(K 2x2, C 2x2) per bearing]. A bearing with pad degrees of
freedom enters a synchronous response exactly through its frequency-reduced coefficients at
omega = Omega: eliminating the pad DOFs p from [Z_jj Z_jp; Z_pj Z_pp] (Z = K + j omega C - omega^2 M)
gives Z_red(omega) = Z_jj - Z_jp Z_pp^-1 Z_pj = K(omega) + j omega C(omega), so the linear-bearing model
should supply its reduced K(Omega), C(Omega) through that callable, or the complex Z_red(Omega)
directly through `unbalance_response(..., impedance=...)` (`tpjb.linear.coefficients.reduced_impedance`
forms it; the tests
show this equals modelling the internal DOF explicitly, on rigid ground). The pad DOFs kept in the
state instead -- needed for eigenvalues, and exact also on moving housings, where the pad inertia
acts on absolute accelerations -- are `tpjb.linear.padded_system` (`unbalance_response_pad_dofs`,
`padded_state_space`, `campbell_pad_dofs`); `padded_system.BearingModels` supplies the bearing
models' coefficients per speed (`.synchronous` for `coefficients`, `.impedance` for `impedance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from tpjb.linear.rotordynamics import LinearSystem, build_system, state_matrix
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import Machine, Unbalance


def unbalance_at(machine: Machine, where, amount: float, phase: float = 0.0) -> Unbalance:
    """Unbalance m e [kg m] at a station index or a named station of `machine` (machine.stations)."""
    if isinstance(where, str):
        if where not in machine.stations:
            raise InputError("unbalance station", where, f"one of {sorted(machine.stations)} or an index")
        where = machine.stations[where]
    if not 0 <= int(where) < machine.rotor.n_stations:
        raise InputError("unbalance station", where, f"0 <= station < {machine.rotor.n_stations}")
    return Unbalance(station=int(where), amount=float(amount), phase=float(phase))


def _check_unbalances(machine: Machine, unbalances) -> tuple[Unbalance, ...]:
    ub = tuple(unbalances)
    if not ub:
        raise InputError("unbalances", ub, "at least one Unbalance")
    for u in ub:
        if not 0 <= u.station < machine.rotor.n_stations:
            raise InputError("unbalance station", u.station, f"0 <= station < {machine.rotor.n_stations}")
    return ub


def output_matrix(system: LinearSystem) -> np.ndarray:
    """C_y (n_out, 2n) of the state-space model, rows as listed in `output_index`."""
    lay = system.layout
    n = lay.n_dof
    rows = []
    for D in lay.relative:
        rows.append(np.hstack([D, np.zeros_like(D)]))
    for D in lay.relative:
        rows.append(np.hstack([np.zeros_like(D), D]))
    for H in lay.housing:
        rows.append(np.hstack([H, np.zeros_like(H)]))
    if lay.casing_index >= 0:
        E = np.zeros((4, 2 * n))
        E[:, lay.casing_index:lay.casing_index + 4] = np.eye(4)
        rows.append(E)
    ns = lay.n_rotor // 4
    S = np.zeros((2 * ns, 2 * n))
    S[0::2, 0:lay.n_rotor:4] = np.eye(ns)
    S[1::2, 1:lay.n_rotor:4] = np.eye(ns)
    rows.append(S)
    return np.vstack(rows)


def output_index(system: LinearSystem) -> dict:
    """Slices of the output vector: relative, relative_velocity, housing (2 n_b each, x/y per
    bearing), casing (4, or absent), stations (2 n_stations, x/y per station)."""
    nb = len(system.layout.relative)
    idx, i = {}, 0
    for key, size in (("relative", 2 * nb), ("relative_velocity", 2 * nb), ("housing", 2 * nb),
                      ("casing", 4 if system.layout.casing_index >= 0 else 0),
                      ("stations", 2 * (system.layout.n_rotor // 4))):
        if size:
            idx[key] = slice(i, i + size)
        i += size
    return idx


def force_input(system: LinearSystem, stations) -> np.ndarray:
    """S (n, 2 n_u): forces (f_x, f_y) at each of `stations` onto the system DOFs."""
    S = np.zeros((system.layout.n_dof, 2 * len(stations)))
    for j, s in enumerate(stations):
        S[4 * s, 2 * j] = 1.0
        S[4 * s + 1, 2 * j + 1] = 1.0
    return S


def unbalance_state_space(system: LinearSystem, speed: float, pairs, stations) -> control.StateSpace:
    """control.ss model at `speed` [rad/s] with bearing (K, C) `pairs`: inputs (f_x, f_y) [N] at each
    of `stations`, outputs as in `output_index` [m, m/s]."""
    M, C, K = system.matrices(speed, pairs)
    A = state_matrix(M, C, K, system.M_inv)
    n = M.shape[0]
    B = np.vstack([np.zeros((n, 2 * len(stations))), system.M_inv @ force_input(system, stations)])
    Cy = output_matrix(system)
    return control.ss(A, B, Cy, np.zeros((Cy.shape[0], B.shape[1])))


def _input_phasor(unbalances, stations) -> np.ndarray:
    """Force phasor per unit Omega^2 on the inputs (2 n_u,) [kg m]."""
    u = np.zeros(2 * len(stations), dtype=complex)
    for ub in unbalances:
        j = stations.index(ub.station)
        u[2 * j] += ub.amount * np.exp(1j * ub.phase)
        u[2 * j + 1] += -1j * ub.amount * np.exp(1j * ub.phase)
    return u


def orbit_ellipse(X, Y):
    """Orbit ellipse of phasors X, Y (arrays of equal shape): (semi_major, semi_minor, angle [rad],
    forward bool); see module docstring."""
    X = np.asarray(X)
    Y = np.asarray(Y)
    A = 0.5 * (X + 1j * Y)
    B = 0.5 * (np.conj(X) + 1j * np.conj(Y))
    a, b = np.abs(A), np.abs(B)
    return a + b, np.abs(a - b), 0.5 * (np.angle(A) + np.angle(B)), a > b


@dataclass(frozen=True)
class UnbalanceResponse:
    """Synchronous response phasors vs speed (y(t) = Re(Y e^{j Omega t})).

    speeds (s,) [rad/s]; bearings: names (n_b,); relative (s, n_b, 2) complex journal motion
    relative to the housing [m]; housing (s, n_b, 2) housing-point motion [m]; load (s, n_b, 2)
    complex bearing dynamic load [N]; casing (s, 4) complex (x_c, y_c [m], theta_xc, theta_yc
    [rad]) or None; stations (s, n_stations, 2) complex rotor x, y [m]; method used.
    """

    speeds: np.ndarray
    bearings: tuple[str, ...]
    relative: np.ndarray
    housing: np.ndarray
    load: np.ndarray
    casing: np.ndarray | None
    stations: np.ndarray
    method: str

    def orbit(self, bearing: int | str):
        """(semi_major, semi_minor, angle, forward) of the relative journal orbit at a bearing, (s,) each."""
        b = self.bearings.index(bearing) if isinstance(bearing, str) else bearing
        return orbit_ellipse(self.relative[:, b, 0], self.relative[:, b, 1])

    def load_amplitude(self, bearing: int | str) -> np.ndarray:
        """Peak dynamic load [N] (semi-major axis of the force ellipse) at a bearing, (s,)."""
        b = self.bearings.index(bearing) if isinstance(bearing, str) else bearing
        return orbit_ellipse(self.load[:, b, 0], self.load[:, b, 1])[0]

    def to_dict(self) -> dict:
        out = {"speeds_rad_s": self.speeds.tolist(), "speeds_rpm": (self.speeds * 30 / math.pi).tolist(),
               "method": self.method, "bearings": {}}
        for b, name in enumerate(self.bearings):
            major, minor, ang, fwd = self.orbit(b)
            r = self.relative[:, b, :]
            out["bearings"][name] = {
                "amplitude_x_m": np.abs(r[:, 0]).tolist(), "amplitude_y_m": np.abs(r[:, 1]).tolist(),
                "phase_x_rad": np.angle(r[:, 0]).tolist(), "phase_y_rad": np.angle(r[:, 1]).tolist(),
                "semi_major_m": major.tolist(), "semi_minor_m": minor.tolist(),
                "major_axis_angle_rad": ang.tolist(), "forward": fwd.tolist(),
                "load_amplitude_N": self.load_amplitude(b).tolist(),
                "load_x_N": np.abs(self.load[:, b, 0]).tolist(), "load_y_N": np.abs(self.load[:, b, 1]).tolist()}
        if self.casing is not None:
            out["casing"] = {"amplitude_x_m": np.abs(self.casing[:, 0]).tolist(),
                             "amplitude_y_m": np.abs(self.casing[:, 1]).tolist(),
                             "amplitude_theta_x_rad": np.abs(self.casing[:, 2]).tolist(),
                             "amplitude_theta_y_rad": np.abs(self.casing[:, 3]).tolist()}
        return out


def unbalance_response(machine: Machine, unbalances, speeds, coefficients=None, method: str = "direct",
                       rotor_damping=None, supports: bool = True,
                       system: LinearSystem | None = None, impedance=None) -> UnbalanceResponse:
    """Synchronous unbalance response at each of `speeds` [rad/s].

    unbalances: Unbalance objects (see `unbalance_at`); coefficients: bearing (K, C) source (see
    module docstring); method: "control" (a control.ss model per speed, evaluated at j Omega) or
    "direct" (same equations, one complex solve per speed); rotor_damping: modal damping ratio of
    the free-free rotor modes (default the rotor's); supports=False ties the bearings to ground.
    impedance: optional callable speed -> [Z_b] complex 2x2 bearing dynamic stiffness at
    omega = Omega (e.g. `coefficients.reduced_impedance` of a pad-DOF model); replaces K_b + j Omega C_b, "direct"
    method only; the bearing load is then Z_b R_b.
    """
    if method not in ("control", "direct"):
        raise InputError("method", method, "'control' or 'direct'")
    if impedance is not None and method != "direct":
        raise InputError("method", method, "'direct' when an impedance callable is given")
    ub = _check_unbalances(machine, unbalances)
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if np.any(~np.isfinite(sp)) or np.any(sp < 0):
        raise InputError("speeds", speeds, "finite speeds >= 0 rad/s")
    sysm = build_system(machine, rotor_damping, supports) if system is None else system
    stations = sorted({u.station for u in ub})
    u0 = _input_phasor(ub, stations)
    Cy = output_matrix(sysm)
    S = force_input(sysm, stations)
    Y = np.zeros((sp.size, Cy.shape[0]), dtype=complex)
    loads_pairs = []
    nb = len(sysm.layout.relative)
    for i, w in enumerate(sp):
        if impedance is not None:
            Zb = [np.asarray(z, dtype=complex) for z in impedance(w)]
            if len(Zb) != nb or any(z.shape != (2, 2) for z in Zb):
                raise InputError("impedance", f"{len(Zb)} entries", f"{nb} complex 2x2 matrices, one per bearing")
            zero = [(np.zeros((2, 2)), np.zeros((2, 2)))] * nb
            M, C, K = sysm.matrices(w, zero)
            Zs = K - w**2 * M + 1j * w * C
            for D, z in zip(sysm.layout.relative, Zb):
                Zs = Zs + D.T @ z @ D
            q = np.linalg.solve(Zs, S @ (u0 * w**2))
            Y[i] = Cy @ np.concatenate([q, 1j * w * q])
            loads_pairs.append(Zb)
            continue
        pairs = sysm.pairs(w, coefficients)
        loads_pairs.append([kb + 1j * w * cb for kb, cb in pairs])
        if method == "control":
            H = unbalance_state_space(sysm, w, pairs, stations)(1j * w)
            Y[i] = np.asarray(H).reshape(Cy.shape[0], -1) @ (u0 * w**2)
        else:
            M, C, K = sysm.matrices(w, pairs)
            q = np.linalg.solve(K - w**2 * M + 1j * w * C, S @ (u0 * w**2))
            Y[i] = Cy @ np.concatenate([q, 1j * w * q])
    rel = Y[:, output_index(sysm)["relative"]].reshape(sp.size, nb, 2)
    load = np.empty_like(rel)
    for i in range(sp.size):
        for b, zb in enumerate(loads_pairs[i]):
            load[i, b] = zb @ rel[i, b]
    return response_from_outputs(sysm, sp, Y, load, method)


def response_from_outputs(sysm: LinearSystem, speeds: np.ndarray, Y: np.ndarray, load: np.ndarray,
                          method: str) -> UnbalanceResponse:
    """UnbalanceResponse from the output phasors Y (n_speeds, n_outputs) in the rows of
    `output_matrix(sysm)` and the bearing load phasors load (n_speeds, n_b, 2)."""
    idx = output_index(sysm)
    nb = len(sysm.layout.relative)
    n = speeds.size
    return UnbalanceResponse(
        speeds=speeds, bearings=sysm.layout.names, relative=Y[:, idx["relative"]].reshape(n, nb, 2),
        housing=Y[:, idx["housing"]].reshape(n, nb, 2), load=load,
        casing=Y[:, idx["casing"]] if "casing" in idx else None,
        stations=Y[:, idx["stations"]].reshape(n, -1, 2), method=method)
