"""Support structure: casing kinematics, DOF layout, casing rigid-body frequencies, bearing connection."""

import math

import numpy as np
import pytest
from scipy.linalg import eigh

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import (BearingSupport, Casing, CasingSupport, Housing, Machine, Rotor,
                                  ShaftElement)
from tpjb.nonlinear.supports import (assemble_supports, coefficient_pairs, bearing_matrices,
                                     casing_point, layout)


def machine(housing_b=Housing(), casing=None, nb_stiffness=(1e7, 2e7)):
    rotor = Rotor("r", tuple(ShaftElement(0.1, 0.05) for _ in range(10)))
    b = (BearingSupport("left", 1, stiffness=nb_stiffness, damping=(10.0, 20.0)),
         BearingSupport("right", 9, stiffness=nb_stiffness, damping=(10.0, 20.0), housing=housing_b))
    return Machine("m", rotor, b, casing=casing)


CASING = Casing(mass=1000.0, inertia=200.0, z_cg=0.5,
                supports=(CasingSupport(0.0, 1e8, 1e3), CasingSupport(1.0, 1e8, 1e3)))


def test_casing_point_follows_right_handed_rotations():
    # theta_y about +y turns +z towards +x; theta_x about +x turns +z towards -y
    np.testing.assert_allclose(casing_point(1.5, 0.5) @ [0, 0, 0, 0.01], [0.01, 0.0])
    np.testing.assert_allclose(casing_point(1.5, 0.5) @ [0, 0, 0.01, 0], [0.0, -0.01])


def test_layout_counts_housing_and_casing_dofs():
    lay = layout(machine(Housing(50.0, (1e8, 1e8), (1e3, 1e3)), CASING))
    assert lay.n_rotor == 44 and lay.n_dof == 44 + 2 + 4
    assert lay.housing_index == (-1, 44) and lay.casing_index == 46
    # the rigidly mounted left housing is the casing point at z = 0.1
    np.testing.assert_allclose(lay.housing[0][:, 46:], casing_point(0.1, 0.5))


def test_casing_bounce_and_pitch_frequencies():
    """Symmetric ties at +-0.5 m about the centre of mass: bounce sqrt(2k/m), pitch sqrt(2 k d^2 / I)."""
    s = assemble_supports(machine(casing=CASING))
    sl = slice(s.layout.casing_index, s.layout.casing_index + 4)
    lam = eigh(s.K[sl, sl], s.M[sl, sl], eigvals_only=True)
    expect = sorted([2e8 / 1000.0] * 2 + [2e8 * 0.25 / 200.0] * 2)
    np.testing.assert_allclose(lam, expect, rtol=1e-12)


def test_rigid_housing_mass_moves_with_the_casing():
    s = assemble_supports(machine(Housing(mass=80.0), CASING))
    ci = s.layout.casing_index
    u = np.zeros(s.layout.n_dof)
    u[ci] = 1.0                                   # unit casing translation in x
    assert u @ s.M @ u == pytest.approx(1080.0, rel=1e-14)


def test_flexible_housing_tie_and_bearing_connection_forces():
    m = machine(Housing(50.0, (3e8, 4e8), (5e3, 6e3)), CASING)
    s = assemble_supports(m)
    lay = s.layout
    hi = lay.housing_index[1]
    K, C = bearing_matrices(lay, coefficient_pairs(m, 0.0))
    # unit relative journal displacement in x at the right bearing: force -k on the journal, +k on the housing
    q = np.zeros(lay.n_dof)
    q[4 * 9] = 1.0
    f = -(K @ q)
    assert f[4 * 9] == pytest.approx(-1e7) and f[hi] == pytest.approx(1e7)
    assert np.sum(f) == pytest.approx(0.0, abs=1e-6)
    # housing displaced alone in y: its tie (4e8) and the bearing (2e7) both pull it back
    q[:] = 0
    q[hi + 1] = 1.0
    assert ((s.K + K) @ q)[hi + 1] == pytest.approx(4e8 + 2e7)
    assert (s.C @ q)[hi + 1] == pytest.approx(6e3)


def test_bearing_coefficient_forms():
    m = machine()
    K0 = np.diag([1e7, 2e7])
    const = coefficient_pairs(m, 100.0)
    np.testing.assert_allclose(const[0][0], K0)
    cross = [(np.array([[1e7, 3e6], [-3e6, 2e7]]), (1.0, 2.0))] * 2
    assert coefficient_pairs(m, 0.0, cross)[1][0][0, 1] == 3e6
    f = coefficient_pairs(m, 50.0, lambda w: [((w, w), (0, 0))] * 2)
    np.testing.assert_allclose(f[0][0], 50.0 * np.eye(2))
    d = coefficient_pairs(m, 7.0, {"left": ((1, 1), (0, 0)), "right": lambda w: ((w, 2 * w), (0, 0))})
    np.testing.assert_allclose(d[1][0], np.diag([7.0, 14.0]))
    with pytest.raises(InputError, match="coefficients"):
        coefficient_pairs(m, 0.0, [((1, 1), (0, 0))])
    with pytest.raises(InputError, match="2x2"):
        coefficient_pairs(m, 0.0, [((1, 1, 1), (0, 0))] * 2)
    with pytest.raises(InputError, match="coefficients"):
        coefficient_pairs(m, 0.0, {"left": ((1, 1), (0, 0))})


def test_massless_flexible_housing_is_rejected():
    with pytest.raises(InputError, match="housing.mass"):
        layout(machine(Housing(0.0, (1e8, 1e8))))


def test_missing_constant_stiffness_is_reported():
    m = machine(nb_stiffness=None)
    with pytest.raises(InputError, match="stiffness"):
        coefficient_pairs(m, 0.0)
    assert math.isfinite(layout(m).n_dof)


def test_support_types_reject_unphysical_values():
    import pytest

    from tpjb.nonlinear.errors import InputError
    from tpjb.nonlinear.rotor import Casing, CasingSupport, Housing

    with pytest.raises(InputError, match="stiffness"):
        Housing(mass=10.0, stiffness=(-1.0, 1e8))
    with pytest.raises(InputError, match="damping"):
        Housing(damping=(0.0, -5.0))
    with pytest.raises(InputError, match="stiffness"):
        CasingSupport(z=0.0, stiffness=0.0)
    with pytest.raises(InputError, match="mass"):
        Casing(mass=-1.0, inertia=1.0, z_cg=0.0)


def test_unbalance_on_a_missing_station_is_a_clear_error():
    import pytest

    from tpjb.nonlinear.errors import InputError
    from tpjb.nonlinear.rotor import Unbalance, unbalance_force

    with pytest.raises(InputError, match=r"unbalance station = 12 .*\[0, 9\]"):
        unbalance_force([Unbalance(station=12, amount=1e-3)], 10, 100.0, 0.0)
