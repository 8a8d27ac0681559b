"""Linear rotordynamics: undamped modes, critical-speed map, damped eigenvalues and whirl."""

import dataclasses
import json
import math

import numpy as np
import pytest

from tpjb.linear.rotordynamics import (build_system, campbell, critical_speed_map, critical_speeds, static_loads,
                                       undamped_modes)
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import (BearingSupport, Casing, CasingSupport, Disk, Housing, Machine, Material,
                                  Rotor, ShaftElement, rotor_mass, section_properties, shear_coefficient)
from tpjb.reference.analytic_rotor import timoshenko_pinned

# shaft 1e5 x stiffer than steel: a "rigid" rotor. Its compliance is ~2e-6 of the bearings' (1e7 N/m),
# and eigen-solver round-off grows with the stiffness ratio: the worst case n eps lambda_max / lambda
# is ~8e-5 for the undamped modes (`rigid_error_bound` computes both terms; the undamped checks use
# it). The damped (first-order form) checks keep 1e-5: measured errors 1e-6 ... 2e-6 (margin 5-25),
# a bound for the non-symmetric solver would need each eigenvalue's condition number.
RIGID = Material(youngs_modulus=2.07e16)


def rigid_rotor_machine(k=1e7, c=0.0, n=10, length=1.0, d=0.1):
    rotor = Rotor("rigid", tuple(ShaftElement(length / n, d, material=RIGID) for _ in range(n)))
    b = tuple(BearingSupport(name, s, stiffness=(k, k), damping=(c, c)) for name, s in (("a", 0), ("b", n)))
    return Machine("rigid", rotor, b)


def rigid_error_bound(m: Machine) -> tuple[float, float]:
    """(physics, roundoff) bounds on the relative error of the rigid-rotor formulas for the modes of
    `m` (a uniform RIGID shaft on two springs k at its ends).

    physics: the springs act in series with the shaft; an inertial load spread along the shaft bends
    its middle relative to its ends by no more than the same total load at mid-span does (Euler-
    Bernoulli L^3 / (48 E I) plus Timoshenko shear L / (4 kappa G A)), so with c = k (L^3 / (48 E I)
    + L / (4 kappa G A)) the 2-spring stiffness 2k falls to no less than 2k / (1 + 2c): omega^2 is
    off by at most 2c, omega by c. roundoff: a backward-stable symmetric eigen-solver moves each
    eigenvalue by at most p(n) eps lambda_max (Weyl), p(n) = n: relative n eps lambda_max /
    lambda_min on the smallest flexible-free one (bounce), half that on omega. Returns (c, r) with
    r = n eps lambda_max / lambda_min; omega bound c + r / 2, omega^2 bound 2 c + r."""
    e = m.rotor.elements[0]
    mat = e.material
    L = sum(el.length for el in m.rotor.elements)
    sp = section_properties(e)
    k = m.bearings[0].stiffness[0]
    kappa = shear_coefficient(e.outer_diameter, e.inner_diameter, mat.poisson)
    c = k * (L**3 / (48 * mat.youngs_modulus * sp["inertia"]) + L / (4 * kappa * mat.shear_modulus * sp["area"]))
    lam = undamped_modes(m).frequencies ** 2
    return c, lam.size * np.finfo(float).eps * lam.max() / lam.min()


def rigid_pitch_inertia(m: Machine) -> float:
    e = m.rotor.elements[0]
    sp = section_properties(e)
    L = sum(el.length for el in m.rotor.elements)
    return rotor_mass(m.rotor) * L**2 / 12 + e.material.density * sp["inertia"] * L


def test_rigid_rotor_bounce_and_pitch():
    """Rigid rotor on end springs: bounce sqrt(2k/m), pitch sqrt(2 k (L/2)^2 / I_t) (tolerance: see RIGID).

    The x- and y-bounce modes are an exactly degenerate pair (isotropic springs): only the plane
    they span is determined, not one eigenvector's components. So the shape check is on the pair's
    M-orthogonal projector P = V V^T M (independent of the basis the eigen-solver returns): each
    rigid translation T must lie in it, |(I - P) T|_M / |T|_M <= bound. The bound has two parts:
    the shaft's own bending in the bounce mode, at most the compliance ratio k / (48 E I / L^3) =
    2e-6; and the eigenvector round-off, by Davis-Kahan at most p(n) eps lambda_max / gap with the
    gap to the pitch pair and p(n) = n for LAPACK's backward error. The same bound holds for the
    other plane's translation left in each mode of the planar split (a rotation within the pair).
    """
    m = rigid_rotor_machine()
    res = undamped_modes(m, n_modes=4)
    mass = rotor_mass(m.rotor)
    c, r = rigid_error_bound(m)
    np.testing.assert_allclose(res.criticals(0), [math.sqrt(2e7 / mass), math.sqrt(2e7 * 0.25 / rigid_pitch_inertia(m))],
                               rtol=c + r / 2)
    assert list(res.plane) == [0, 1, 0, 1]

    full = undamped_modes(m)
    lam = full.frequencies**2
    n = lam.size
    section = section_properties(m.rotor.elements[0])
    compliance = 1e7 / (48 * RIGID.youngs_modulus * section["inertia"] / 1.0**3)
    bound = compliance + n * np.finfo(float).eps * lam.max() / (lam[2] - lam[1])
    assert bound < 1e-4          # the check below still tells a rigid translation from a bent shape

    M = build_system(m, rotor_damping=0.0).M
    V = res.shapes[:, :2]
    T = np.zeros((M.shape[0], 2))
    T[0:res.layout.n_rotor:4, 0] = 1.0          # uniform x translation, no rotation
    T[1:res.layout.n_rotor:4, 1] = 1.0          # uniform y translation
    R = T - V @ np.linalg.solve(V.T @ M @ V, V.T @ M @ T)
    off_subspace = np.sqrt(np.diag(R.T @ M @ R) / np.diag(T.T @ M @ T))
    assert np.all(off_subspace <= bound), (off_subspace, bound)

    shape = res.station_shape(0)
    np.testing.assert_allclose(shape[:, 0], 1.0, atol=bound)     # bounce: uniform x
    np.testing.assert_allclose(shape[:, 1], 0.0, atol=bound)     # ... and no y
    json.dumps(res.to_dict())


def test_critical_map_limits_pinned_beam_and_rigid_body():
    """Stiff bearings at the ends: the pinned-pinned Timoshenko beam (FE discretisation error of 20
    elements < 0.1 %, bearing compliance 1e-5 relative: tolerance 0.2 %); soft bearings: the rigid
    bounce sqrt(2k/m) (k / (48 E I / L^3) ~ 3e-5 at k = 100 N/m: tolerance 1e-4)."""
    steel = Material()
    n, L, d = 20, 1.0, 0.05
    rotor = Rotor("beam", tuple(ShaftElement(L / n, d) for _ in range(n)))
    mach = Machine("beam", rotor, (BearingSupport("a", 0, stiffness=(1.0, 1.0)),
                                   BearingSupport("b", n, stiffness=(1.0, 1.0))))
    cmap = critical_speed_map(mach, [1e2, 1e13], n_modes=4)
    ref = timoshenko_pinned(L, d, steel.youngs_modulus, steel.shear_modulus, steel.density,
                            shear_coefficient(d, 0, steel.poisson), 2)
    np.testing.assert_allclose(cmap.criticals[1, 0:2], ref, rtol=2e-3)
    assert cmap.criticals[0, 0] == pytest.approx(math.sqrt(2e2 / rotor_mass(rotor)), rel=1e-4)
    assert np.all(np.diff(cmap.criticals, axis=0) > 0)    # criticals rise with bearing stiffness
    np.testing.assert_allclose(critical_speeds(mach, 1e13, n=4), cmap.criticals[1], rtol=1e-12)
    json.dumps(cmap.to_dict())
    with pytest.raises(InputError):
        critical_speed_map(mach, [-1.0])


def test_per_bearing_stiffness_by_name():
    m = rigid_rotor_machine()
    a = undamped_modes(m, {"a": 1e7, "b": 4e7}).criticals(0, 2)
    b = undamped_modes(m, [1e7, 4e7]).criticals(0, 2)
    np.testing.assert_allclose(a, b, rtol=1e-14)
    # sum of the two squared frequencies of a 2-DOF rigid rotor = trace(M^-1 K): (k1+k2)/m + (k1+k2)(L/2)^2/I
    mass, It = rotor_mass(m.rotor), rigid_pitch_inertia(m)
    c, r = rigid_error_bound(dataclasses.replace(m, bearings=tuple(
        dataclasses.replace(b, stiffness=(4e7, 4e7)) for b in m.bearings)))   # the stiffer spring's c
    assert np.sum(a**2) == pytest.approx(5e7 / mass + 5e7 * 0.25 / It, rel=2 * c + r)
    with pytest.raises(InputError):
        undamped_modes(m, {"a": 1e7})


def test_damped_bounce_mode_log_decrement():
    """Rigid rotor with damped bearings: bounce mode lambda = -zeta w_n +- i w_n sqrt(1 - zeta^2),
    zeta = c_tot / (2 sqrt(k_tot m)); log decrement 2 pi zeta / sqrt(1 - zeta^2). Tolerance 1e-5
    (see RIGID)."""
    m = rigid_rotor_machine(k=1e7, c=2e3)
    mass = rotor_mass(m.rotor)
    zeta = 4e3 / (2 * math.sqrt(2e7 * mass))
    wn = math.sqrt(2e7 / mass)
    res = campbell(m, [0.0], n_modes=4, rotor_damping=0.0)
    bounce = int(np.argmin(np.abs(res.frequencies[0] - wn * math.sqrt(1 - zeta**2))))
    assert res.frequencies[0, bounce] == pytest.approx(wn * math.sqrt(1 - zeta**2), rel=1e-5)
    assert res.log_decrement[0, bounce] == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=1e-5)
    assert res.damping_ratio[0, bounce] == pytest.approx(zeta, rel=1e-5)


def test_gyroscopic_split_forward_above_backward_and_speed_dependent_bearings():
    """A disk near one end: spin splits each pitch-dominated pair, the forward branch rising.
    Speed-dependent coefficients via a callable: the bounce frequency follows sqrt(2 k(W) / m)."""
    rotor = Rotor("d", tuple(ShaftElement(0.1, 0.05) for _ in range(10)),
                  disks=(Disk(10, 20.0, 0.3, 0.5),))
    m = Machine("d", rotor, (BearingSupport("a", 0, stiffness=(5e6, 5e6)),
                             BearingSupport("b", 7, stiffness=(5e6, 5e6))))
    res = campbell(m, [0.0, 1500.0], n_modes=4)
    f = res.frequencies[1]
    w = res.whirl[1]
    for j in (0, 2):                       # each split pair: the lower backward, the upper forward
        assert f[j] < f[j + 1] and w[j] < -0.9 and w[j + 1] > 0.9
    assert res.forward[1].sum() == 2
    json.dumps(res.to_dict())

    rigid = rigid_rotor_machine()
    mass = rotor_mass(rigid.rotor)
    kfun = lambda W: [((1e7 * (1 + W / 1000), 1e7 * (1 + W / 1000)), (0.0, 0.0))] * 2  # noqa: E731
    sp = np.array([0.0, 500.0, 1000.0])
    res = campbell(rigid, sp, coefficients=kfun, n_modes=1)
    np.testing.assert_allclose(res.frequencies[:, 0], np.sqrt(2e7 * (1 + sp / 1000) / mass), rtol=1e-5)


def test_synchronous_crossing_of_a_constant_mode():
    m = rigid_rotor_machine(k=1e7, c=1.0)
    wn = math.sqrt(2e7 / rotor_mass(m.rotor))
    res = campbell(m, np.linspace(0.5 * wn, 1.5 * wn, 11), n_modes=2)
    # bounce modes are speed-independent (no gyroscopic coupling of a translation), so the linear
    # interpolation is exact up to the rigid-rotor approximation: tolerance 1e-5 (see RIGID)
    cross = res.synchronous_crossings(forward_only=False)
    assert cross and cross[0] == pytest.approx(wn, rel=1e-5)


def test_supports_option_and_casing_lowers_criticals():
    base = rigid_rotor_machine(k=1e8)
    cas = Casing(200.0, 20.0, 0.5, (CasingSupport(0.0, 1e8), CasingSupport(1.0, 1e8)))
    import dataclasses
    m = dataclasses.replace(base, casing=cas,
                            bearings=tuple(dataclasses.replace(b, housing=Housing(10.0, (1e8, 1e8)))
                                           for b in base.bearings))
    with_sup = undamped_modes(m).criticals(0, 1)[0]
    rigid = undamped_modes(m, supports=False).criticals(0, 1)[0]
    assert with_sup < rigid                     # series compliance lowers the first critical
    assert rigid == pytest.approx(undamped_modes(base).criticals(0, 1)[0], rel=1e-12)
    assert build_system(m).layout.n_dof == 44 + 4 + 4


def test_static_loads_lever_rule_for_an_overhung_disk():
    """Massless-ish shaft (density 1e-6 of steel's) on two bearings at z = 0.1 and 0.7 m with a
    50 kg disk overhung at z = 1.0 m: lever rule R_far = W (1.0 - 0.1) / 0.6 down at the near
    bearing, W (1.0 - 0.7)/0.6 up at the other; independent of the (finite) stiffnesses. Tolerance
    1e-5: the residual shaft weight is ~2e-6 of the disk's."""
    mat = Material(density=7.85e-3)
    rotor = Rotor("oh", tuple(ShaftElement(0.1, 0.05, material=mat) for _ in range(10)),
                  disks=(Disk(10, 50.0, 0.1, 0.2),))
    m = Machine("oh", rotor, (BearingSupport("a", 1, stiffness=(1e8, 1e8)), BearingSupport("b", 7, stiffness=(1e8, 1e8))))
    W = 50.0 * rotor.gravity
    for k in ([1e8, 1e8], [3e7, 9e8]):
        res = static_loads(m, k)
        np.testing.assert_allclose(res.bearing_loads[:, 1], [W * 0.3 / 0.6, -W * 0.9 / 0.6], rtol=1e-5)
        np.testing.assert_allclose(res.bearing_loads[:, 0], 0.0, atol=1e-9 * W)
    json.dumps(res.to_dict())


def test_synchronous_forward_criticals_equal_campbell_crossings():
    """Independent routes: the forward synchronous critical speeds from K phi = w^2 (M - R) phi
    equal the speeds where the forward branches of the Campbell diagram (undamped, gyroscopic)
    cross the 1X line. Campbell sampled every 1 rad/s near each critical: linear interpolation of
    a smooth branch, error ~ (1 rad/s)^2 curvature ~ 1e-6 relative: tolerance 1e-5."""
    rotor = Rotor("oh", tuple(ShaftElement(0.08, 0.06) for _ in range(10)),
                  disks=(Disk(10, 25.0, 0.25, 0.45),))        # strongly gyroscopic overhung disk
    m = Machine("oh", rotor, (BearingSupport("a", 0, stiffness=(2e7, 2e7)), BearingSupport("b", 6, stiffness=(2e7, 2e7))))
    fwd = critical_speeds(m, n=2, synchronous="forward")
    plain = critical_speeds(m, n=2)
    assert fwd[1] > 1.05 * plain[1]          # gyroscopic stiffening of the pitch-dominated mode
    for w in fwd:
        res = campbell(m, np.arange(w - 5.0, w + 5.5, 1.0), n_modes=6, rotor_damping=0.0)
        cross = [c for c in res.synchronous_crossings() if abs(c - w) < 5]
        assert len(cross) == 1 and cross[0] == pytest.approx(w, rel=1e-5)
    bwd = critical_speeds(m, n=2, synchronous="backward")
    assert bwd[1] < plain[1]
    with pytest.raises(InputError):
        critical_speeds(m, synchronous="sideways")


def test_tracked_campbell_follows_branches_through_a_crossing():
    """Overhung gyroscopic disk: near 12000 rad/s a forward and a backward branch cross at
    ~1800 rad/s (4th/5th modes). Tracked columns keep one whirl direction each (|w| > 0.9 and
    constant sign above rest), while the sorted columns change direction at the crossing."""
    rotor = Rotor("oh", tuple(ShaftElement(0.08, 0.06) for _ in range(10)),
                  disks=(Disk(10, 25.0, 0.25, 0.45),))
    m = Machine("oh", rotor, (BearingSupport("a", 0, stiffness=(2e7, 2e7)), BearingSupport("b", 6, stiffness=(2e7, 2e7))))
    sp = np.linspace(20.0, 20000.0, 100)
    tr = campbell(m, sp, n_modes=6, rotor_damping=0.0, track=True)
    so = campbell(m, sp, n_modes=6, rotor_damping=0.0)
    assert np.all(np.abs(tr.whirl[1:]) > 0.9)
    assert all(len(set(np.sign(tr.whirl[1:, j]))) == 1 for j in range(6))
    assert len(set(np.sign(so.whirl[1:, 3]))) > 1
    # the tracked values are eigenvalues of the same problem (from the n_modes + 4 lowest), only assigned differently
    wide = campbell(m, sp, n_modes=10, rotor_damping=0.0).frequencies
    dist = np.min(np.abs(tr.frequencies[:, :, None] - wide[:, None, :]), axis=2)
    assert np.all(dist <= 1e-9 * tr.frequencies)


def test_frequency_route_on_isotropic_constant_bearings_is_campbell():
    """Symmetric rotor on isotropic constant bearings, Z(s) = K + s C independent of frequency: the
    frequency-dependent route (each mode at its own omega, real or complex) must give `campbell`'s
    eigenvalues (same roots; the stiff RIGID shaft limits both solvers' round-off to ~1e-6 of
    |lambda|: tolerance 1e-5, see RIGID), and the bounce pair stays a degenerate forward/backward
    pair (translation has no gyroscopic coupling)."""
    from tpjb.linear.rotordynamics import campbell_frequency

    m = rigid_rotor_machine(k=1e7, c=2e3)
    sp = np.array([100.0, 800.0])
    ref = campbell(m, sp, n_modes=4)
    K, C = 1e7 * np.eye(2), 2e3 * np.eye(2)
    imp = lambda W, s: [K + s * C] * 2     # noqa: E731
    for cplx in (False, True):
        r = campbell_frequency(m, sp, imp, n_modes=4, complex_frequency=cplx)
        lam, lam_ref = r.real + 1j * r.frequencies, ref.real + 1j * ref.frequencies
        assert np.max(np.abs(lam - lam_ref) / np.abs(lam_ref)) <= 1e-5
    bounce = ref.frequencies[:, :2]
    np.testing.assert_allclose(bounce[:, 0], bounce[:, 1], rtol=1e-5)
