"""FE rotor: element matrices, sign conventions, assembly, unbalance loads, free-free modal basis."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import (Disk, Material, Rotor, ShaftElement, Unbalance, assemble, dof,
                                  element_matrices, modal_damping_matrix, modes, point_mass, rotor_mass,
                                  section_properties, shear_coefficient, unbalance_force, unbalance_phasor)

STEEL = Material()


def uniform_rotor(n=10, length=1.0, d=0.1, di=0.0, disks=()):
    return Rotor("u", tuple(ShaftElement(length / n, d, di) for _ in range(n)), disks=disks)


def test_shear_coefficient_cowper_limits():
    # Cowper (1966), table 1: solid 6(1+nu)/(7+6nu); thin-walled tube 2(1+nu)/(4+3nu)
    nu = 0.3
    assert shear_coefficient(1.0, 0.0, nu) == pytest.approx(6 * 1.3 / 8.8, rel=1e-14)
    assert shear_coefficient(1.0, 0.999999, nu) == pytest.approx(2.6 / 4.9, rel=1e-5)


def test_element_stiffness_equals_closed_form_timoshenko():
    e = ShaftElement(0.3, 0.08, 0.03)
    K, _, _ = element_matrices(e)
    sp = section_properties(e)
    L, p = e.length, sp["phi"]
    EI = e.material.youngs_modulus * sp["inertia"]
    Kc = EI / ((1 + p) * L**3) * np.array([
        [12, 6 * L, -12, 6 * L], [6 * L, (4 + p) * L**2, -6 * L, (2 - p) * L**2],
        [-12, -6 * L, 12, -6 * L], [6 * L, (2 - p) * L**2, -6 * L, (4 + p) * L**2]])
    # quadrature is exact for these polynomials: only round-off remains
    np.testing.assert_allclose(K, Kc, rtol=1e-12, atol=1e-12 * np.abs(Kc).max())


def test_element_mass_reproduces_rigid_body_inertia():
    e = ShaftElement(0.4, 0.1)
    _, M, R = element_matrices(e)
    sp = section_properties(e)
    rho, L, A, I = e.material.density, e.length, sp["area"], sp["inertia"]
    t = np.array([1.0, 0.0, 1.0, 0.0])                      # rigid translation
    r = np.array([-L / 2, 1.0, L / 2, 1.0])                 # rigid rotation about the middle
    # rigid motions are interpolated exactly, so the kinetic energies are exact (round-off only)
    assert t @ M @ t == pytest.approx(rho * A * L, rel=1e-12)
    assert r @ M @ r == pytest.approx(rho * A * L**3 / 12 + rho * I * L, rel=1e-12)
    assert r @ R @ r == pytest.approx(2 * rho * I * L, rel=1e-12)
    K, _, _ = element_matrices(e)
    assert np.abs(K @ t).max() < 1e-6 * np.abs(K).max() and np.abs(K @ r).max() < 1e-6 * np.abs(K).max()


def test_assembled_matrices_symmetry_gravity_and_disk_gyroscopics():
    r = uniform_rotor(disks=(Disk(5, 30.0, 0.4, 0.7),))
    m = assemble(r)
    np.testing.assert_allclose(m.M, m.M.T, atol=0)
    np.testing.assert_allclose(m.K, m.K.T, atol=1e-9 * np.abs(m.K).max())
    np.testing.assert_allclose(m.G, -m.G.T, atol=0)
    assert m.gravity[1::4].sum() == pytest.approx(-r.gravity * rotor_mass(r), rel=1e-12)
    assert np.all(m.gravity[0::4] == 0)
    # the disk's polar inertia plus the distributed shaft polar inertia at station 5
    shaft = m.G[dof(4, "theta_x"), dof(4, "theta_y")]
    assert m.G[dof(5, "theta_x"), dof(5, "theta_y")] == pytest.approx(0.7 + shaft, rel=1e-12)
    assert m.G[dof(5, "theta_y"), dof(5, "theta_x")] == pytest.approx(-(0.7 + shaft), rel=1e-12)


def test_sign_conventions_of_a_static_cantilever():
    """Clamped at station 0: a tip force +x gives theta_y > 0 (= dx/dz), a tip force +y gives
    theta_x < 0 (theta_x = -dy/dz), a tip moment about +x turns the tip towards -y; the deflection
    equals F L^3 / (3 E I) + F L / (kappa G A) (Timoshenko cantilever, exact for this element)."""
    n, L, d = 5, 0.5, 0.05
    r = uniform_rotor(n, L, d)
    K = assemble(r).K[4:, 4:]
    tip = 4 * n - 4
    sp = section_properties(r.elements[0])
    EI = STEEL.youngs_modulus * sp["inertia"]
    kGA = sp["kappa"] * STEEL.shear_modulus * sp["area"]
    f = np.zeros(K.shape[0])
    f[tip] = 100.0
    q = np.linalg.solve(K, f)
    assert q[tip] == pytest.approx(100 * L**3 / (3 * EI) + 100 * L / kGA, rel=1e-10)
    assert q[tip + 3] == pytest.approx(100 * L**2 / (2 * EI), rel=1e-10) and q[tip + 2] == pytest.approx(0, abs=1e-14)
    f[:] = 0
    f[tip + 1] = 100.0
    q = np.linalg.solve(K, f)
    assert q[tip + 2] == pytest.approx(-100 * L**2 / (2 * EI), rel=1e-10)
    f[:] = 0
    f[tip + 2] = 10.0                                     # moment about +x
    q = np.linalg.solve(K, f)
    assert q[tip + 1] == pytest.approx(-10 * L**2 / (2 * EI), rel=1e-10)


def test_free_free_modes_mass_normalised_with_four_rigid_body_modes():
    r = uniform_rotor(20, disks=(Disk(3, 10.0, 0.1, 0.2), point_mass(17, 4.0)))
    mats = assemble(r)
    md = modes(r, damping=0.02)
    P = md.shapes
    np.testing.assert_allclose(P.T @ mats.M @ P, np.eye(md.n_modes), atol=1e-9)
    np.testing.assert_allclose(P.T @ mats.K @ P, np.diag(md.frequencies**2),
                               atol=1e-9 * md.frequencies.max() ** 2)
    assert md.n_rigid == 4 and np.all(md.frequencies[:4] == 0) and np.all(md.frequencies[4:] > 0)
    assert np.all(md.damping[:4] == 0) and np.all(md.damping[4:] == 0.02)
    # x translation rigid mode: uniform x / sqrt(total mass)
    tx = P[:, md.plane == 0][:, 0]
    np.testing.assert_allclose(tx[0::4], 1 / math.sqrt(rotor_mass(r)), rtol=1e-10)
    np.testing.assert_allclose(md.gyroscopic, -md.gyroscopic.T, atol=1e-14)
    np.testing.assert_allclose(md.gravity, P.T @ mats.gravity, rtol=1e-14)
    f = np.zeros(mats.n_dof)
    f[dof(7, "x")], f[dof(7, "y")] = 3.0, -2.0
    np.testing.assert_allclose(md.station_force(7, 3.0, -2.0), md.to_modal(f), atol=1e-14)
    np.testing.assert_allclose(md.station_rows(7) @ md.to_modal(mats.M @ P[:, 5]), P[[28, 29], 5], atol=1e-12)


def test_modes_cutoff_keeps_rigid_modes_and_validates():
    r = uniform_rotor(20)
    full = modes(r)
    cut = modes(r, cutoff=full.frequencies[6] * 1.0001)
    assert cut.n_modes == 8 and np.all(cut.frequencies <= cut.cutoff)
    assert modes(r, cutoff=1e-3).n_modes == 4
    with pytest.raises(InputError):
        modes(r, cutoff=0.0)
    with pytest.raises(InputError):
        modes(r, cutoff=1e-3, damping=[0.1, 0.2])


def test_modal_damping_matrix_is_diagonal_in_the_modes():
    r = uniform_rotor(12)
    r = Rotor(r.name, r.elements, modal_damping=0.03)
    C = modal_damping_matrix(r)
    md = modes(r)
    np.testing.assert_allclose(md.shapes.T @ C @ md.shapes, np.diag(2 * 0.03 * md.frequencies),
                               atol=1e-9 * md.frequencies.max())


def test_unbalance_force_is_minus_mass_times_acceleration():
    """F = -m a of the unbalance mass on e (cos phi, sin phi), phi = phi0 + W t + a t^2 / 2,
    differentiated numerically by central differences, h = 1e-5 s. Error bound of the difference
    (e = 1 m): truncation h^2 / 12 times the largest fourth derivative of e^{i phi}, which is
    (w^4 - 3 a^2 - 6 i a w^2) e^{i phi} (w = phi' = W + a t, phi'' = a), plus roundoff 4 eps / h^2 of
    the three samples. The mean-value form of the remainder holds per component (each with its own
    intermediate time), hence sqrt(2) on the vector norm; checked on the vector (a component near a
    zero of cos or sin has no relative accuracy)."""
    ub = [Unbalance(2, 0.01, 0.3)]
    W, alpha, t = 300.0, 50.0, 0.013
    phi = lambda s: W * s + 0.5 * alpha * s**2  # noqa: E731
    pos = lambda s: np.array([math.cos(phi(s) + 0.3), math.sin(phi(s) + 0.3)])  # noqa: E731 (e = 1 m)
    h = 1e-5
    acc = (pos(t + h) - 2 * pos(t) + pos(t - h)) / h**2
    f = unbalance_force(ub, 4, W + alpha * t, phi(t), alpha)
    w, eps = W + alpha * t, np.finfo(float).eps
    bound = math.sqrt(2) * (h**2 / 12 * (w**4 + 6 * alpha * w**2 + 3 * alpha**2) + 4 * eps / h**2)
    assert np.linalg.norm(f[8:10] + 0.01 * acc) <= 0.01 * bound + 8 * eps * np.linalg.norm(f[8:10])
    assert np.count_nonzero(f) == 2


def test_unbalance_phasor_matches_time_force():
    ub = [Unbalance(1, 0.02, 1.1), Unbalance(3, 0.01, -0.4)]
    W, t = 120.0, 0.0371
    ph = unbalance_phasor(ub, 4)
    np.testing.assert_allclose(np.real(ph * W**2 * np.exp(1j * W * t)), unbalance_force(ub, 4, W, W * t),
                               atol=1e-12)


def test_bad_geometry_raises_input_error():
    with pytest.raises(InputError, match="inner_diameter"):
        ShaftElement(0.1, 0.05, 0.06)
    with pytest.raises(InputError, match="station"):
        uniform_rotor(3, disks=(Disk(9, 1.0),))


def test_compiled_unbalance_kernel_equals_reference():
    from tpjb.nonlinear.rotor import unbalance_arrays, unbalance_force_kernel
    ub = [Unbalance(1, 0.02, 1.1), Unbalance(3, 0.01, -0.4), Unbalance(1, 0.005, 2.0)]
    out = np.empty(16)
    unbalance_force_kernel(*unbalance_arrays(ub), 250.0, 3.7, -40.0, out)
    np.testing.assert_allclose(out, unbalance_force(ub, 4, 250.0, 3.7, -40.0), rtol=1e-15, atol=1e-12)


def test_hollow_shaft_pinned_frequencies_match_timoshenko():
    """Hollow section (d_i/d_o = 0.7, Cowper kappa of the tube): 40 elements reproduce the
    closed-form pinned-pinned Timoshenko frequencies; the element's O(h^2) error is below 0.1 % for
    the first three modes at this mesh (see the rotor-beam study), tolerance 0.3 %."""
    from scipy.linalg import eigh

    from tpjb.reference.analytic_rotor import timoshenko_pinned
    n, L, do, di = 40, 1.0, 0.12, 0.084
    r = uniform_rotor(n, L, do, di)
    m = assemble(r)
    keep = [i for i in range(2 * r.n_stations) if i not in (0, 2 * n)]
    lam = eigh(m.planar_K[np.ix_(keep, keep)], m.planar_M[np.ix_(keep, keep)], eigvals_only=True)
    ref = timoshenko_pinned(L, do, STEEL.youngs_modulus, STEEL.shear_modulus, STEEL.density,
                            shear_coefficient(do, di, STEEL.poisson), 3, inner_diameter=di)
    np.testing.assert_allclose(np.sqrt(lam[:3]), ref, rtol=3e-3)
