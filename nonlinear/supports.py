"""Support structure: bearing housings (level 2) and casing (level 3), and the bearing connection.

System DOF vector (SI; m, rad), in this order:

    q = [ rotor (4 n_stations: x, y, theta_x, theta_y per station)
          | flexible housings (x_h, y_h per housing, in bearing order)
          | casing (x_c, y_c, theta_xc, theta_yc at its centre of mass z_cg) ]

Frame and signs as in `tpjb.nonlinear.rotor` (z along the shaft, station 0 at z = 0; theta_x,
theta_y right-handed). A point of the rigid casing at axial position z moves by

    u(z) = P(z) q_c,   P(z) = [[1, 0, 0, +d], [0, 1, -d, 0]],   d = z - z_cg,

(theta_y turns +z towards +x, theta_x turns +z towards -y).

Housings (`Housing` of each `BearingSupport`):
  * mass > 0 and stiffness given: a flexible housing, 2 DOF, tied to the casing point at the bearing's
    axial position (or to ground without casing) by diag(k_x, k_y) and diag(c_x, c_y);
  * stiffness None: rigidly attached to the casing (or ground); its mass is added to the casing as a
    point mass at the bearing's z (ignored with no casing: it cannot move);
  * mass = 0 with a stiffness: rejected (a massless flexible housing has no state; fold it into the
    bearing coefficients as a series spring instead).
Casing: diag(m, m, I, I) on (x_c, y_c, theta_xc, theta_yc); each `CasingSupport` at z_s adds
P(z_s)^T diag(k, k) P(z_s) to K and likewise c to C.

Bearing connection: bearing b at station s acts between the journal (x, y of station s) and its
housing point h_b (the housing DOFs, or the casing point, or ground). With the relative motion
r_b = D_b q = J_b q - H_b q, the bearing force on the journal is -(K_b r_b + C_b r_b') and the
reaction acts on the housing, so the bearing adds D_b^T K_b D_b to K and D_b^T C_b D_b to C, for full
2 x 2 (possibly cross-coupled, speed-dependent) K_b, C_b [N/m, N s/m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import Machine


def casing_point(z: float, z_cg: float) -> np.ndarray:
    """P(z) (2, 4): displacement (x, y) of the casing point at axial position z [m]."""
    d = z - z_cg
    return np.array([[1.0, 0.0, 0.0, d], [0.0, 1.0, -d, 0.0]])


@dataclass(frozen=True)
class SupportLayout:
    """Where everything sits in the system DOF vector.

    n_rotor: rotor DOFs (4 n_stations); n_dof: total; housing_index[b]: index of the first of the
    (x_h, y_h) DOFs of bearing b's housing, or -1 when it is rigid; casing_index: first casing DOF
    or -1; journal[b], housing[b] (2, n_dof): selection of the journal and the housing-point
    displacement of bearing b; relative[b] = journal[b] - housing[b]; bearing_z[b] [m].
    """

    n_rotor: int
    n_dof: int
    housing_index: tuple[int, ...]
    casing_index: int
    journal: tuple[np.ndarray, ...]
    housing: tuple[np.ndarray, ...]
    relative: tuple[np.ndarray, ...]
    bearing_z: tuple[float, ...]
    names: tuple[str, ...]


@dataclass(frozen=True)
class SupportMatrices:
    """Support-side M, C, K (n_dof, n_dof) over the system DOF vector (zero in the rotor block):
    housing masses and ties, casing mass and inertia, casing ties to ground. Bearings not included
    (see `bearing_matrices`)."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    layout: SupportLayout


def layout(machine: Machine) -> SupportLayout:
    """DOF layout of `machine` (see module docstring)."""
    rotor = machine.rotor
    nr = 4 * rotor.n_stations
    z = rotor.station_z
    idx = []
    n = nr
    for b in machine.bearings:
        if not 0 <= b.station < rotor.n_stations:
            raise InputError(f"bearing {b.name!r} station", b.station, f"0 <= station < {rotor.n_stations}")
        h = b.housing
        if h.stiffness is not None:
            if not h.mass > 0:
                raise InputError(f"bearing {b.name!r} housing.mass", h.mass,
                                 "> 0 kg for a flexible housing (stiffness given)")
            idx.append(n)
            n += 2
        else:
            idx.append(-1)
    ci = n if machine.casing is not None else -1
    if machine.casing is not None:
        n += 4
    journal, housing, relative = [], [], []
    for b, hi in zip(machine.bearings, idx):
        J = np.zeros((2, n))
        J[0, 4 * b.station] = 1.0
        J[1, 4 * b.station + 1] = 1.0
        H = np.zeros((2, n))
        if hi >= 0:
            H[0, hi] = 1.0
            H[1, hi + 1] = 1.0
        elif ci >= 0:
            H[:, ci:ci + 4] = casing_point(z[b.station], machine.casing.z_cg)
        journal.append(J)
        housing.append(H)
        relative.append(J - H)
    return SupportLayout(n_rotor=nr, n_dof=n, housing_index=tuple(idx), casing_index=ci,
                         journal=tuple(journal), housing=tuple(housing), relative=tuple(relative),
                         bearing_z=tuple(z[b.station] for b in machine.bearings),
                         names=tuple(b.name for b in machine.bearings))


def assemble_supports(machine: Machine) -> SupportMatrices:
    """Support-side mass, damping and stiffness matrices (see module docstring)."""
    lay = layout(machine)
    n = lay.n_dof
    M = np.zeros((n, n))
    C = np.zeros((n, n))
    K = np.zeros((n, n))
    cas = machine.casing
    ci = lay.casing_index
    if cas is not None:
        if not (cas.mass > 0 and cas.inertia > 0):
            raise InputError("casing mass/inertia", (cas.mass, cas.inertia), "both > 0 (kg, kg m^2)")
        sl = slice(ci, ci + 4)
        M[sl, sl] += np.diag([cas.mass, cas.mass, cas.inertia, cas.inertia])
        for s in cas.supports:
            if s.stiffness < 0 or s.damping < 0:
                raise InputError("casing support stiffness/damping", (s.stiffness, s.damping), ">= 0")
            P = casing_point(s.z, cas.z_cg)
            K[sl, sl] += s.stiffness * (P.T @ P)
            C[sl, sl] += s.damping * (P.T @ P)
    for b, hi, zb in zip(machine.bearings, lay.housing_index, lay.bearing_z):
        h = b.housing
        if hi >= 0:
            # housing DOFs relative to their attachment point (casing point or ground)
            D = np.zeros((2, n))
            D[0, hi] = 1.0
            D[1, hi + 1] = 1.0
            if cas is not None:
                D[:, ci:ci + 4] -= casing_point(zb, cas.z_cg)
            M[hi:hi + 2, hi:hi + 2] += h.mass * np.eye(2)
            K += D.T @ np.diag(h.stiffness) @ D
            C += D.T @ np.diag(h.damping) @ D
        elif cas is not None and h.mass > 0:
            P = np.zeros((2, n))
            P[:, ci:ci + 4] = casing_point(zb, cas.z_cg)
            M += h.mass * (P.T @ P)
    return SupportMatrices(M=M, C=C, K=K, layout=lay)


def _as_2x2(value, name: str) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.shape == (2,):
        a = np.diag(a)
    if a.shape != (2, 2) or not np.all(np.isfinite(a)):
        raise InputError(name, value, "a finite 2x2 matrix or a pair (xx, yy) of diagonal values")
    return a


def coefficient_pairs(machine: Machine, speed: float, coefficients=None) -> list:
    """Bearing (K_b, C_b) 2x2 pairs [N/m, N s/m] for every bearing of `machine` at `speed` [rad/s].

    coefficients:
      * None: the constant `stiffness` (kxx, kyy) and `damping` (cxx, cyy) of each BearingSupport;
      * a sequence with one (K, C) per bearing (K, C each 2x2 or a pair of diagonal values);
      * a callable speed -> such a sequence (speed-dependent coefficients, e.g. from the linear
        bearing model evaluated at its synchronous frequency);
      * a dict name -> (K, C) or name -> callable(speed) -> (K, C).
    """
    names = [b.name for b in machine.bearings]
    if coefficients is None:
        out = []
        for b in machine.bearings:
            if b.stiffness is None:
                raise InputError(f"bearing {b.name!r} stiffness", None,
                                 "constant coefficients in the case, or pass `coefficients`")
            out.append((b.stiffness, b.damping))
    elif callable(coefficients):
        out = list(coefficients(speed))
    elif isinstance(coefficients, dict):
        missing = [n for n in names if n not in coefficients]
        if missing:
            raise InputError("coefficients", sorted(coefficients), f"an entry for every bearing {names}")
        out = [coefficients[n](speed) if callable(coefficients[n]) else coefficients[n] for n in names]
    else:
        out = list(coefficients)
    if len(out) != len(names):
        raise InputError("coefficients", f"{len(out)} entries", f"one (K, C) per bearing: {names}")
    return [(_as_2x2(k, f"bearing {n!r} K"), _as_2x2(c, f"bearing {n!r} C"))
            for n, (k, c) in zip(names, out)]


def bearing_matrices(lay: SupportLayout, pairs) -> tuple[np.ndarray, np.ndarray]:
    """Bearing stiffness and damping on the system DOFs: sum_b D_b^T K_b D_b, sum_b D_b^T C_b D_b."""
    n = lay.n_dof
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    for D, (kb, cb) in zip(lay.relative, pairs):
        K += D.T @ kb @ D
        C += D.T @ cb @ D
    return K, C
