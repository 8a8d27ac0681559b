"""Hypothesis invariants of the finite-element rotor (tpjb.nonlinear.rotor) on random shafts.

Each property compares the assembled matrices or modes with something computed independently:
closed-form rigid-body mass properties of the stepped shaft and its disks, the rigid motions the
documented sign convention implies (x-z plane: theta_y = +dx/dz; y-z plane: theta_x = -dy/dz),
and the exact similarity law of a Timoshenko beam.

Tolerances: matrix identities are sums of O(n) rounded products of entries up to max|K| or max|M|,
so they hold to ~n eps of that scale; 1e-10 relative leaves a wide margin for n <= 60 DOF. The
mass-property integrals are exact for the cubic shape functions (4-point Gauss is exact to degree
7), so they match the closed forms to rounding: 1e-11 relative. Modes: eigh returns vectors
M-orthonormal to round-off among themselves, and `rotor.planar_modes` projects them M-orthogonal
to the exact rigid pair it substitutes (without that projection a shaft with thin and stubby
elements together showed 1e-8, pinned below as an example), so Phi^T M Phi = I and Phi^T K Phi =
diag(omega^2) hold to 1e-12 (of 1 and of the largest omega^2). The similarity law compares two
eigen-solutions: a symmetric-definite eigen-solver's eigenvalue error is absolute, about
eps ||K|| in the M-norm, i.e. a few eps omega_max^2 for every mode (relative error eps
(omega_max / omega_i)^2, up to 5e-8 for the lowest mode of the worst shafts drawn). The bound
used, |(s omega_1)^2 - omega_0^2| <= 100 eps omega_max^2, allows 50 eps for each solution.
"""

import math

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from tpjb.nonlinear.rotor import Disk, Material, Rotor, ShaftElement, assemble, modes, rotor_mass

SETTINGS = settings(max_examples=20, deadline=None)
STEEL = Material()


@st.composite
def rotors(draw, max_elements=12):
    n = draw(st.integers(1, max_elements))
    elements = []
    for _ in range(n):
        do = draw(st.floats(0.02, 0.3))
        di = draw(st.sampled_from([0.0, 0.3, 0.6])) * do
        elements.append(ShaftElement(length=draw(st.floats(0.01, 0.4)), outer_diameter=do,
                                     inner_diameter=di, material=STEEL))
    disks = []
    for _ in range(draw(st.integers(0, 3))):
        m = draw(st.floats(0.0, 200.0))
        disks.append(Disk(station=draw(st.integers(0, n)), mass=m,
                          diametral_inertia=draw(st.floats(0.0, 5.0)),
                          polar_inertia=draw(st.floats(0.0, 10.0))))
    return Rotor(name="random", elements=tuple(elements), disks=tuple(disks))


def _rigid_motions(rotor, zc):
    """Full-DOF rigid motions (n, 4): x and y translation, pitch in the x-z plane (x = z - zc,
    theta_y = +1) and in the y-z plane (y = z - zc, theta_x = -1), per the module convention."""
    z = np.asarray(rotor.station_z) - zc
    ns = z.size
    u = np.zeros((4 * ns, 4))
    u[0::4, 0] = 1.0
    u[1::4, 1] = 1.0
    u[0::4, 2], u[3::4, 2] = z, 1.0
    u[1::4, 3], u[2::4, 3] = z, -1.0
    return u


def _closed_form_mass_properties(rotor):
    """(mass, centre of mass z, pitch inertia about it): shaft elements as uniform tubes (rotary
    inertia rho I L included, as the Timoshenko consistent mass carries it), disks as given."""
    m = zm = 0.0
    z0 = 0.0
    for e in rotor.elements:
        a = math.pi * (e.outer_diameter**2 - e.inner_diameter**2) / 4.0
        me = e.material.density * a * e.length
        m += me
        zm += me * (z0 + 0.5 * e.length)
        z0 += e.length
    zs = rotor.station_z
    for d in rotor.disks:
        m += d.mass
        zm += d.mass * zs[d.station]
    zc = zm / m
    j = 0.0
    z0 = 0.0
    for e in rotor.elements:
        a = math.pi * (e.outer_diameter**2 - e.inner_diameter**2) / 4.0
        i_area = math.pi * (e.outer_diameter**4 - e.inner_diameter**4) / 64.0
        rho = e.material.density
        j += rho * a * ((z0 + e.length - zc)**3 - (z0 - zc)**3) / 3.0 + rho * i_area * e.length
        z0 += e.length
    for d in rotor.disks:
        j += d.mass * (zs[d.station] - zc)**2 + d.diametral_inertia
    return m, zc, j


@SETTINGS
@given(rotors())
def test_matrix_symmetries_and_rigid_null_space(rotor):
    mats = assemble(rotor)
    M, K, G = mats.M, mats.K, mats.G
    assert np.allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    assert np.allclose(K, K.T, rtol=0, atol=1e-12 * np.abs(K).max())
    assert np.allclose(G, -G.T, rtol=0, atol=1e-12 * max(np.abs(G).max(), 1e-300))
    assert np.linalg.eigvalsh(M).min() > 0                  # consistent mass: positive definite
    u = _rigid_motions(rotor, 0.0)
    scale = np.abs(K).max() * max(1.0, max(rotor.station_z))
    assert np.abs(K @ u).max() <= 1e-10 * scale              # rigid motions store no strain energy


@SETTINGS
@given(rotors())
def test_rigid_body_mass_properties_match_the_closed_form(rotor):
    mats = assemble(rotor)
    m, zc, j = _closed_form_mass_properties(rotor)
    u = _rigid_motions(rotor, zc)
    Mu = u.T @ mats.M @ u
    assert math.isclose(Mu[0, 0], m, rel_tol=1e-11) and math.isclose(Mu[1, 1], m, rel_tol=1e-11)
    assert math.isclose(rotor_mass(rotor), m, rel_tol=1e-12)
    # pitching about the centre of mass is decoupled from translation, with the pitch inertia j
    assert abs(Mu[0, 2]) <= 1e-11 * m * max(rotor.station_z) and abs(Mu[1, 3]) <= 1e-11 * m * max(rotor.station_z)
    assert math.isclose(Mu[2, 2], j, rel_tol=1e-11) and math.isclose(Mu[3, 3], j, rel_tol=1e-11)
    # the weight vector carries exactly the rotor weight, along -y
    assert math.isclose(mats.gravity[1::4].sum(), -rotor.gravity * m, rel_tol=1e-11)
    assert abs(mats.gravity[0::4].sum()) <= 1e-12 * rotor.gravity * m


_ILL_CONDITIONED = Rotor(
    name="found by hypothesis in CI",
    elements=tuple(ShaftElement(le, d, 0.0, STEEL) for le, d in (
        (0.25, 0.25), (0.0625, 0.25), (0.125, 0.25), (0.25, 0.125), (0.25, 0.25), (0.25, 0.021484375),
        (0.01171875, 0.25))),
    disks=(Disk(0, 0.0, 1.0, 0.0), Disk(6, 65.0, 4.5, 0.0)))


@SETTINGS
@given(rotors())
@example(_ILL_CONDITIONED)
def test_modes_are_mass_normalised_with_four_rigid_modes(rotor):
    mats = assemble(rotor)
    mr = modes(rotor, matrices=mats)
    Phi, w = mr.shapes, mr.frequencies
    assert mr.n_rigid == 4 and np.all(w[:4] == 0.0) and np.all(w[4:] > 0)
    assert np.allclose(Phi.T @ mats.M @ Phi, np.eye(w.size), rtol=0, atol=1e-12)
    Kq = Phi.T @ mats.K @ Phi
    assert np.allclose(Kq, np.diag(w**2), rtol=0, atol=1e-12 * max(w.max()**2, 1.0))


@SETTINGS
@given(rotors(max_elements=8), st.floats(0.25, 4.0))
def test_geometric_similarity_scales_frequencies_inversely(rotor, s):
    """Scaling every length by s (disk mass by s^3, inertias by s^5) at the same material scales
    every free-free frequency of the Timoshenko model by exactly 1/s (the shear coefficient
    depends only on d/D and nu)."""
    scaled = Rotor(
        name="scaled",
        elements=tuple(ShaftElement(e.length * s, e.outer_diameter * s, e.inner_diameter * s,
                                    e.material) for e in rotor.elements),
        disks=tuple(Disk(d.station, d.mass * s**3, d.diametral_inertia * s**5,
                         d.polar_inertia * s**5) for d in rotor.disks))
    w0 = modes(rotor).frequencies[4:]
    w1 = modes(scaled).frequencies[4:]
    err = np.abs((w1 * s) ** 2 - w0**2)
    assert np.all(err <= 100 * np.finfo(float).eps * w0.max() ** 2), err.max() / w0.max() ** 2
