"""Rotor + bearings with pad DOFs in the state (tpjb.linear.padded_system) against independent routes:
the Schur-reduced impedance (synchronous response, exact roots at complex lambda), constant
coefficients (no pad DOFs), and the classical real-frequency iteration in the small-damping limit."""

import math

import numpy as np
import pytest

from tpjb.linear import padded_system as ps
from tpjb.linear.rotordynamics import campbell, campbell_frequency
from tpjb.linear.statespace import unbalance_at, unbalance_response
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import (BearingSupport, Casing, CasingSupport, Disk, Machine, Rotor,
                                  ShaftElement)
from tpjb.reference.units import LBF, OZ_IN


def machine(casing: bool = False, k=5e7, c=2e3) -> Machine:
    """Steel shaft 1 m, 10 elements, 50 kg disk (polar > diametral: gyroscopic) at mid-span."""
    rotor = Rotor("r", tuple(ShaftElement(0.1, 0.08) for _ in range(10)),
                  disks=(Disk(station=5, mass=50.0, diametral_inertia=0.5, polar_inertia=0.9),))
    b = (BearingSupport("a", 0, stiffness=(k, 0.8 * k), damping=(c, c)),
         BearingSupport("b", 10, stiffness=(k, k), damping=(c, c)))
    cas = Casing(mass=400.0, inertia=60.0, z_cg=0.5,
                 supports=(CasingSupport(0.0, 2e8, 1e4), CasingSupport(1.0, 2e8, 1e4))) if casing else None
    return Machine("m", rotor, b, casing=cas, stations={"disk": 5})


def pad_block(name, kf=6e7, cf=4e4, kp=2e8, mp=2.0, kc=1.5e7, phi=(-0.6, 1.2, 2.9), scale_c=1.0):
    """Manufactured pad-like bearing: pads at angles phi, each a film spring/damper (kf, cf) between
    the journal's component along e_k and the pad translation xi_k, a pivot spring kp to the
    housing, pad mass mp; a skew (cross-coupled) journal stiffness kc. K, C, M as the full model."""
    n = len(phi)
    K = np.zeros((2 + n, 2 + n))
    C = np.zeros_like(K)
    M = np.zeros_like(K)
    dirs = np.array([(math.cos(p), math.sin(p)) for p in phi])
    for i, e in enumerate(dirs):
        G = np.zeros(2 + n)
        G[:2], G[2 + i] = e, -1.0
        K += kf * np.outer(G, G)
        C += scale_c * cf * np.outer(G, G)
        K[2 + i, 2 + i] += kp
        M[2 + i, 2 + i] = mp
    K[0, 1] += kc
    K[1, 0] -= kc
    return ps.BearingDofs(name=name, K=K, C=C, M=M, kinds=("xi",) * n, directions=dirs,
                          names=("x", "y") + tuple(f"xi_{i}" for i in range(n)))


class Fixed:
    """A BearingModels stand-in with speed-independent blocks."""

    def __init__(self, blocks):
        self.blocks = tuple(blocks)

    def dofs(self, speed):
        return self.blocks

    def impedance(self, speed, s=None):
        s = 1j * speed if s is None else s
        return [b.reduced_impedance(s) for b in self.blocks]


SPEEDS = np.array([150.0, 400.0, 900.0])


def test_synchronous_response_equals_reduced_impedance_route():
    """Rigid ground: eliminating the pad DOFs of a synchronous motion is exact, so the pad-DOF
    response equals the Schur-reduced-impedance response (`unbalance_response(impedance=)`) to
    round-off of two complex solves (condition ~1e4 near the criticals: 1e-10)."""
    mach = machine()
    mod = Fixed([pad_block("a"), pad_block("b", kp=1e8)])
    u = [unbalance_at(mach, "disk", 1e-3)]
    a = ps.unbalance_response_pad_dofs(mach, u, SPEEDS, mod, supports=False)
    b = unbalance_response(mach, u, SPEEDS, impedance=mod.impedance, supports=False)
    for x, y in ((a.relative, b.relative), (a.load, b.load), (a.stations, b.stations)):
        assert np.max(np.abs(x - y)) <= 1e-10 * np.max(np.abs(y))
    c = ps.unbalance_response_pad_dofs(mach, u, SPEEDS, mod, method="control", supports=False)
    # python-control's frequency response of the same state-space model: same round-off bound
    assert np.max(np.abs(c.relative - a.relative)) <= 1e-9 * np.max(np.abs(a.relative))


def test_massless_pads_on_moving_casing_equal_reduced_route():
    """With a casing the pad inertia acts on absolute accelerations (the reduced 2x2 route uses
    housing-relative ones); with massless pads the two formulations coincide exactly (1e-10)."""
    mach = machine(casing=True)
    mod = Fixed([pad_block("a", mp=0.0), pad_block("b", mp=0.0)])
    u = [unbalance_at(mach, "disk", 1e-3)]
    a = ps.unbalance_response_pad_dofs(mach, u, SPEEDS, mod)
    b = unbalance_response(mach, u, SPEEDS, impedance=mod.impedance)
    assert np.max(np.abs(a.relative - b.relative)) <= 1e-10 * np.max(np.abs(b.relative))
    assert np.max(np.abs(a.casing - b.casing)) <= 1e-10 * np.max(np.abs(b.casing))


def test_pad_reactions_reach_the_casing():
    """Force balance at zero frequency (static load at the disk): the casing ties carry the whole
    load, i.e. the pad (pivot) reactions are passed to the casing (tolerance: round-off, 1e-9)."""
    mach = machine(casing=True)
    sysm = ps.build_system(mach, 0.0, True)
    psys = ps.assemble(sysm, 0.0, [pad_block("a", kc=0.0), pad_block("b", kc=0.0)])
    f = np.zeros(psys.M.shape[0])
    f[4 * 5 + 1] = -1000.0
    q = np.linalg.solve(psys.K, f)
    ci = sysm.layout.casing_index
    P = [np.array([[1, 0, 0, z - 0.5], [0, 1, -(z - 0.5), 0]]) for z in (0.0, 1.0)]
    tie = sum(2e8 * Pz @ q[ci:ci + 4] for Pz in P)
    np.testing.assert_allclose(tie, [0.0, -1000.0], atol=1e-9 * 1000)


def test_eigenvalues_equal_exact_reduced_roots():
    """Pad-DOF eigenvalues = roots of det(K + l C + l^2 M + sum D^T Z(l) D) (campbell_frequency,
    complex_frequency=True, Newton to 1e-12): agreement to 1e-8 relative (eigen-solver round-off of
    the padded state matrix, condition of the pad block ~1e4). Seeded with the pad-DOF modes, root
    by root; from the synchronous starts alone, every root found is a pad-DOF eigenvalue."""
    mach = machine()
    mod = Fixed([pad_block("a"), pad_block("b", kp=1e8)])
    a = ps.campbell_pad_dofs(mach, SPEEDS, mod, n_modes=4, supports=False)
    b = campbell_frequency(mach, SPEEDS, mod.impedance, n_modes=4, supports=False, complex_frequency=True,
                           tol=1e-12, start_ratios=(), starts=ps.pad_dof_starts(mach, mod, 4, supports=False))
    lam_a = a.real + 1j * a.frequencies
    lam_b = b.real + 1j * b.frequencies
    assert np.all(np.isfinite(lam_a))
    assert np.max(np.abs(lam_a - lam_b) / np.abs(lam_a)) <= 1e-8
    np.testing.assert_allclose(a.whirl, b.whirl, atol=1e-6)   # shapes: same eigenvector, round-off
    assert a.method == "pad-dofs" and b.method == "frequency-complex"
    many = ps.campbell_pad_dofs(mach, SPEEDS, mod, n_modes=12, supports=False)
    own = campbell_frequency(mach, SPEEDS, mod.impedance, n_modes=4, supports=False, complex_frequency=True)
    for i in range(SPEEDS.size):
        ref = many.real[i] + 1j * many.frequencies[i]
        for lam in own.real[i] + 1j * own.frequencies[i]:
            if np.isfinite(lam):
                assert np.min(np.abs(ref - lam)) <= 1e-8 * abs(lam)


def test_classical_iteration_converges_to_pad_dofs_as_damping_vanishes():
    """The real-frequency iteration evaluates Z at j Im(l) instead of l: the eigenvalue error is
    Re(l) dZ/ds-sized, and for this block dZ/ds's frequency dependence itself scales with the film
    damping, so cutting the damping by 4 must cut the error by at least 4 (first order is the
    bound stated in `campbell_frequency`); below ~1e-6 relative the two routes' round-off (close
    forward/backward pair) dominates, hence the absolute floor 1e-5 at the smallest damping."""
    mach = machine(c=0.0)
    errs = []
    for eps in (1.0, 0.25, 0.0625):
        mod = Fixed([pad_block("a", scale_c=eps, kc=0.0), pad_block("b", kp=1e8, scale_c=eps, kc=0.0)])
        a = ps.campbell_pad_dofs(mach, SPEEDS[1:2], mod, n_modes=2, supports=False, rotor_damping=0.0)
        b = campbell_frequency(mach, SPEEDS[1:2], mod.impedance, n_modes=2, supports=False,
                               rotor_damping=0.0)
        la = a.real[0, 0] + 1j * a.frequencies[0, 0]
        lb = b.real[0, 0] + 1j * b.frequencies[0, 0]
        errs.append(abs(la - lb) / abs(la))
    assert errs[0] > 1e-5                       # the routes do differ with damping
    assert errs[1] <= errs[0] / 4
    assert errs[2] <= 1e-5


def test_constant_bearings_all_routes_equal_campbell():
    """Constant (K, C) bearings (no pad DOFs; BearingModels keeps a support's constants when it has
    no bearing model): pad-DOF and frequency routes reproduce `campbell` (same matrices:
    round-off, 1e-9)."""
    mach = machine()
    blocks = [ps.constant_dofs(b.name, np.diag(b.stiffness), np.diag(b.damping)) for b in mach.bearings]
    ref = campbell(mach, SPEEDS, n_modes=4, supports=False)
    a = ps.campbell_pad_dofs(mach, SPEEDS, ps.BearingModels(mach), n_modes=4, supports=False)
    b = campbell_frequency(mach, SPEEDS, Fixed(blocks).impedance, n_modes=4, supports=False)
    for r in (a, b):
        np.testing.assert_allclose(r.frequencies, ref.frequencies, rtol=1e-9)
        np.testing.assert_allclose(r.real, ref.real, rtol=1e-7, atol=1e-9 * np.max(np.abs(ref.real)))


def test_bad_input():
    mach = machine()
    mod = Fixed([pad_block("a"), pad_block("b")])
    with pytest.raises(InputError):
        ps.campbell_pad_dofs(mach, [0.0], mod)
    with pytest.raises(InputError):
        ps.unbalance_response_pad_dofs(mach, [unbalance_at(mach, "disk", 1e-3)], [100.0], mod, method="x")
    with pytest.raises(InputError):
        ps.assemble(ps.build_system(mach), 10.0, [pad_block("a")])


def test_compressor_bearing_models_pad_dofs_match_reduced_at_rated_speed():
    """The compressor's own bearing models at the gravity static loads: pad-DOF synchronous
    response = impedance-reduced response on rigid ground (1e-10), static loads ~ 770 / -145 lbf."""
    from tpjb.reference import cases

    mach = cases.load("compressor_original").machine
    mod = ps.BearingModels(mach)
    loads = dict(zip([b.name for b in mach.bearings], mod.loads[:, 1] / LBF))
    assert abs(loads["impeller_end"] + 770) <= 0.03 * 770       # the paper's "about": 3 %, as compressor-reconstruction
    assert abs(loads["coupling_end"] - 145) <= 0.03 * 145
    w = [6300 * math.pi / 30]
    u = [unbalance_at(mach, "impeller", 4.5 * OZ_IN)]
    a = ps.unbalance_response_pad_dofs(mach, u, w, mod, supports=False)
    b = unbalance_response(mach, u, w, impedance=mod.impedance, supports=False)
    assert np.max(np.abs(a.relative - b.relative)) <= 1e-10 * np.max(np.abs(b.relative))
    assert mod.solves == 1                                       # cached per speed
    sync = mod.synchronous(w[0])
    z = mod.impedance(w[0])
    np.testing.assert_allclose(sync[0][0] + 1j * w[0] * sync[0][1], z[0], rtol=1e-12)


def test_carried_pad_mass_of_equally_spaced_pads():
    """Tangential pad mass carried by the housing: for n >= 3 equally spaced pads sum_k e_t e_t^T =
    (n/2) I exactly (round-off 1e-12); with a rigid pivot the radial part adds the other n/2."""
    import dataclasses as dc

    from tpjb.nonlinear.pad import pad_inertia
    from tpjb.nonlinear.bearing import Pivot
    from tpjb.reference import cases

    b = cases.load("compressor_original").machine.bearings[0].bearing
    m = pad_inertia(b, 0).mass
    np.testing.assert_allclose(ps.carried_pad_mass(b), 0.5 * b.n_pads * m * np.eye(2), atol=1e-12 * m)
    rigid = dc.replace(b, pivot=Pivot(kind="rigid"))
    np.testing.assert_allclose(ps.carried_pad_mass(rigid), b.n_pads * m * np.eye(2), atol=1e-12 * m)
