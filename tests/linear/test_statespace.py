"""Synchronous unbalance response: control.ss route vs direct solve, physical balances, orbit ellipses."""

import json
import math

import numpy as np
import pytest

from tpjb.linear.rotordynamics import build_system
from tpjb.linear.statespace import (orbit_ellipse, output_index, unbalance_at, unbalance_response,
                                    unbalance_state_space)
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.rotor import (BearingSupport, Casing, CasingSupport, Disk, Housing, Machine, Rotor,
                                  ShaftElement, Unbalance)


def full_machine():
    rotor = Rotor("r", tuple(ShaftElement(0.05, 0.08) for _ in range(16)),
                  disks=(Disk(14, 40.0, 0.6, 1.0),), modal_damping=0.01)
    b = (BearingSupport("drive", 2, stiffness=(8e7, 1e8), damping=(2e4, 3e4),
                        housing=Housing(60.0, (4e8, 5e8), (2e3, 2e3))),
         BearingSupport("outboard", 10, stiffness=(8e7, 1e8), damping=(2e4, 3e4), housing=Housing(mass=30.0)))
    cas = Casing(800.0, 90.0, 0.4, (CasingSupport(0.0, 1e9, 1e4), CasingSupport(0.8, 1e9, 1e4)))
    return Machine("full", rotor, b, casing=cas, stations={"disk": 14})


CROSS = [(np.array([[8e7, 2e7], [-3e7, 1e8]]), np.array([[2e4, 1e3], [1e3, 3e4]]))] * 2


def test_direct_equals_control_state_space():
    """The fast direct solve and the control.ss frequency response agree to round-off (1e-9
    relative to the largest response) with cross-coupled coefficients, gyroscopics, housings, casing."""
    m = full_machine()
    ub = [unbalance_at(m, "disk", 1e-3, 0.4), Unbalance(5, 5e-4, -1.0)]
    sp = np.linspace(50.0, 2500.0, 9)
    a = unbalance_response(m, ub, sp, coefficients=CROSS, method="control")
    b = unbalance_response(m, ub, sp, coefficients=CROSS, method="direct")
    for name in ("relative", "housing", "load", "casing", "stations"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-9 * np.abs(x).max())


def test_control_model_is_a_statespace_with_expected_ports():
    import control
    m = full_machine()
    sysm = build_system(m)
    ss = unbalance_state_space(sysm, 300.0, sysm.pairs(300.0), [14])
    assert isinstance(ss, control.StateSpace)
    assert ss.nstates == 2 * sysm.layout.n_dof and ss.ninputs == 2
    idx = output_index(sysm)
    assert ss.noutputs == idx["stations"].stop
    # its frequency response through control's own API equals calling the model at j w
    resp = control.frequency_response(ss, [300.0], squeeze=False)
    H = ss(300j)
    np.testing.assert_allclose(np.asarray(resp.complex)[:, :, 0], H, rtol=1e-12, atol=1e-12 * np.abs(H).max())


def test_housing_and_casing_dynamic_balance():
    """Newton's law on each support body at the phasor level (independent of the solver): flexible
    housing: (-w^2 m_h) X_h = F_bearing - (k_h + j w c_h)(X_h - X_casing point); casing: -w^2 M_c Q_c =
    sum of forces and moments from housing ties, rigid housing (bearing load + its inertia) and ground ties."""
    m = full_machine()
    w = 900.0
    r = unbalance_response(m, [Unbalance(14, 1e-3)], [w], method="direct")
    Fb = r.load[0]                                   # (2, 2) force on each bearing (housing side)
    Xh = r.housing[0]
    cas = m.casing
    Qc = r.casing[0]
    zb = [m.rotor.station_z[b.station] for b in m.bearings]
    P = lambda z: np.array([[1, 0, 0, z - cas.z_cg], [0, 1, -(z - cas.z_cg), 0]])  # noqa: E731
    kh = np.diag(m.bearings[0].housing.stiffness) + 1j * w * np.diag(m.bearings[0].housing.damping)
    tie = kh @ (Xh[0] - P(zb[0]) @ Qc)
    np.testing.assert_allclose(-w**2 * 60.0 * Xh[0], Fb[0] - tie, rtol=1e-8, atol=1e-8 * abs(Fb).max())
    # casing generalised force: P^T f summed over the tie from housing 0, bearing 1 through its
    # rigid housing (minus that housing's inertia), and the two ground ties
    f = P(zb[0]).T @ tie + P(zb[1]).T @ (Fb[1] + w**2 * 30.0 * Xh[1])
    for s in cas.supports:
        f -= (s.stiffness + 1j * w * s.damping) * (P(s.z).T @ P(s.z) @ Qc)
    Mc = np.diag([cas.mass, cas.mass, cas.inertia, cas.inertia])
    np.testing.assert_allclose(-w**2 * Mc @ Qc, f, rtol=1e-8, atol=1e-8 * abs(f).max())


def test_phase_shift_and_linearity():
    m = full_machine()
    sp = [400.0, 1200.0]
    a = unbalance_response(m, [Unbalance(14, 1e-3)], sp)
    b = unbalance_response(m, [Unbalance(14, 2e-3, 0.7)], sp)
    np.testing.assert_allclose(b.relative, 2 * np.exp(0.7j) * a.relative, rtol=1e-10)
    np.testing.assert_allclose(b.load_amplitude("drive"), 2 * a.load_amplitude("drive"), rtol=1e-10)


def test_callable_coefficients_equal_constant_ones():
    m = full_machine()
    sp = [300.0, 700.0]
    a = unbalance_response(m, [Unbalance(14, 1e-3)], sp, coefficients=CROSS)
    b = unbalance_response(m, [Unbalance(14, 1e-3)], sp, coefficients=lambda w: CROSS)
    np.testing.assert_allclose(a.relative, b.relative, rtol=1e-14)
    c = unbalance_response(m, [Unbalance(14, 1e-3)], sp, coefficients=lambda w: [(K * (1 + w / 700), C) for K, C in CROSS])
    assert not np.allclose(c.relative[1], a.relative[1])


def test_orbit_ellipse_cases():
    # forward circle, line along x, backward circle
    maj, mnr, ang, fwd = orbit_ellipse(np.array([1.0, 1.0, 1.0]), np.array([-1j, 0.0, 1j]))
    np.testing.assert_allclose(maj, [1.0, 1.0, 1.0])
    np.testing.assert_allclose(mnr, [1.0, 0.0, 1.0], atol=1e-15)
    assert list(fwd) == [True, False, False]
    # X = 2, Y = i: x = 2 cos, y = -sin: backward ellipse 2 x 1 along x
    maj, mnr, ang, fwd = orbit_ellipse(np.array([2.0]), np.array([1j]))
    assert maj[0] == pytest.approx(2.0) and mnr[0] == pytest.approx(1.0) and not fwd[0]
    assert math.cos(ang[0]) ** 2 == pytest.approx(1.0)
    # line at 45 degrees
    maj, mnr, ang, _ = orbit_ellipse(np.array([1.0]), np.array([1.0]))
    assert maj[0] == pytest.approx(math.sqrt(2)) and mnr[0] == pytest.approx(0, abs=1e-15)
    assert math.tan(ang[0]) == pytest.approx(1.0)


def test_to_dict_and_input_errors():
    m = full_machine()
    r = unbalance_response(m, [Unbalance(14, 1e-3)], [100.0, 200.0])
    d = r.to_dict()
    json.dumps(d)
    assert set(d["bearings"]) == {"drive", "outboard"} and "casing" in d
    with pytest.raises(InputError, match="station"):
        unbalance_at(m, "nowhere", 1e-3)
    with pytest.raises(InputError, match="method"):
        unbalance_response(m, [Unbalance(14, 1e-3)], [100.0], method="magic")
    with pytest.raises(InputError, match="speeds"):
        unbalance_response(m, [Unbalance(14, 1e-3)], [-1.0])
    with pytest.raises(InputError, match="unbalance"):
        unbalance_response(m, [], [1.0])


def test_reduced_impedance_equals_explicit_internal_dof():
    """A bearing k1 on a flexible housing (m_h, k_h, c_h) to ground, modelled (a) with the housing as
    explicit DOFs and (b) with rigid ground and the condensed 2x2 impedance of the 4-DOF
    journal-housing pair: the rotor response is identical (round-off, 1e-9 relative). This is the
    route for a pad-DOF bearing model."""
    import dataclasses

    from tpjb.linear.coefficients import reduced_impedance
    k1, c1, mh, kh, ch = 8e7, 2e4, 60.0, 4e8, 2e3
    rotor = Rotor("r", tuple(ShaftElement(0.05, 0.08) for _ in range(16)), disks=(Disk(14, 40.0, 0.6, 1.0),),
                  modal_damping=0.01)
    hous = Housing(mh, (kh, kh), (ch, ch))
    a = Machine("a", rotor, (BearingSupport("p", 2, stiffness=(k1, k1), damping=(c1, c1), housing=hous),
                             BearingSupport("q", 10, stiffness=(k1, k1), damping=(c1, c1), housing=hous)))
    b = dataclasses.replace(a, bearings=tuple(dataclasses.replace(x, housing=Housing()) for x in a.bearings))
    I2 = np.eye(2)

    def imp(w):
        zb = (k1 + 1j * w * c1) * I2
        zh = (kh + 1j * w * ch - w**2 * mh) * I2
        Z = np.block([[zb, -zb], [-zb, zb + zh]])      # DOFs: journal (x, y), housing (x, y)
        return [reduced_impedance(Z)] * 2

    sp = np.linspace(100.0, 3000.0, 7)
    ra = unbalance_response(a, [Unbalance(14, 1e-3)], sp)
    rb = unbalance_response(b, [Unbalance(14, 1e-3)], sp, impedance=imp)
    np.testing.assert_allclose(rb.stations, ra.stations, rtol=0, atol=1e-9 * np.abs(ra.stations).max())
    # the condensed bearing's load Z_red R_journal is the journal-to-housing bearing force of (a)
    np.testing.assert_allclose(rb.load, ra.load, rtol=0, atol=1e-9 * np.abs(ra.load).max())
    with pytest.raises(InputError, match="method"):
        unbalance_response(b, [Unbalance(14, 1e-3)], sp, impedance=imp, method="control")
