"""Coefficients: step independence, Schur reduction vs the full solve, static limit vs load steps,
sign conventions, plain-journal symmetry."""

import dataclasses
import math

import numpy as np
import pytest

from tpjb.linear import coefficients as co
from tpjb.linear import equilibrium as eqm
from tpjb.linear.bearing_model import BearingForceModel
from tpjb.nonlinear.bearing import Pivot
from tpjb.nonlinear.errors import InputError
from tpjb.reference import cases

CASE = cases.load("table1_bearing")
B = CASE.bearing()
SPEED = CASE.operating.speed
W = np.array(CASE.operating.static_loads["example"])


@pytest.fixture(scope="module")
def point():
    return co.bearing_coefficients(B, SPEED, W)


def test_flat_over_perturbation_steps(point):
    # Central differences: truncation ~ step^2, roundoff ~ eps / step. Over steps 1e-6 ... 1e-3 of
    # the clearance every reduced coefficient agrees with the 1e-4 value to 1e-3 of the largest
    # coefficient of its kind (measured: < 2e-6 for K, C), i.e. the result is flat.
    sysm = BearingForceModel(B)
    ref = point.reduced
    for step in (1e-6, 1e-5, 1e-3):
        r = co.full_coefficients(point.equilibrium, sysm, rel_step=step).reduce()
        assert np.max(np.abs(r.K - ref.K)) <= 1e-3 * np.max(np.abs(ref.K))
        assert np.max(np.abs(r.C - ref.C)) <= 1e-3 * np.max(np.abs(ref.C))


@pytest.mark.parametrize("ratio", [0.0, 0.5, 1.0, 2.0])
def test_reduction_equals_full_solve(point, ratio):
    # Apply a harmonic journal motion, solve the pads' full equations (no force on the pads) and
    # compare the journal force with the reduced impedance: roundoff-level (1e-9 relative).
    full = point.full
    omega = max(ratio * SPEED, 1e-6 * SPEED)
    Z = full.impedance(omega)
    qj = np.array([1.0, 0.3j])
    qp = np.linalg.solve(Z[2:, 2:], -Z[2:, :2] @ qj)
    f_full = Z[:2, :2] @ qj + Z[:2, 2:] @ qp
    red = full.reduce(ratio)
    f_red = (red.K + 1j * omega * red.C) @ qj
    np.testing.assert_allclose(f_red, f_full, rtol=1e-9, atol=1e-9 * np.max(np.abs(f_full)))


def test_static_limit_is_load_deflection_slope(point):
    # Independent route: re-solve the equilibrium under load increments +-0.1 % and difference the
    # journal position. Central difference error ~ (1e-3)^2 relative; equilibrium tolerance 1e-9
    # of the load over a 1e-3 increment ~ 1e-6. Agreement to 1e-4 of |K|.
    dW = 1e-3 * np.linalg.norm(W)
    flex = np.zeros((2, 2))
    for i in range(2):
        e = np.zeros(2)
        e[i] = dW
        flex[:, i] = (eqm.solve_equilibrium(B, SPEED, W + e).journal
                      - eqm.solve_equilibrium(B, SPEED, W - e).journal) / (2 * dW)
    K0 = point.full.reduce(0.0).K
    # The load W applied to the journal moves it by dq = K^-1 dW (the film reaction is -K dq).
    np.testing.assert_allclose(np.linalg.inv(flex), K0, atol=1e-4 * np.max(np.abs(K0)))


def test_signs_and_symmetry(point):
    r = point.reduced
    assert r.K[0, 0] > 0 and r.K[1, 1] > 0 and r.C[0, 0] > 0 and r.C[1, 1] > 0
    # Four pads at +-45, +-135 degrees: sum of k e_r e_r^T over a symmetric pair is k I, so
    # Kxx = Kyy under a load between the pads (to FD noise, 1e-6).
    assert math.isclose(r.K[0, 0], r.K[1, 1], rel_tol=1e-6)
    # Full damping matrix of a film is symmetric (Reynolds' squeeze operator is self-adjoint):
    C = point.full.C
    np.testing.assert_allclose(C, C.T, atol=1e-6 * np.max(np.abs(C)))
    # Pivot stiffness from the Hertz law at the static pivot load sits on the xi diagonal.
    eq = point.equilibrium
    film_only, _ = BearingForceModel(B).derivative_matrices(SPEED, eq.q, film_only=True)
    i = eq.dof_names.index("xi_0")
    assert math.isclose(point.full.K[i, i] - film_only[i, i], eq.pivot_stiffness[0], rel_tol=1e-12)


def test_mass_matrix_and_to_dict(point):
    M = point.full.M
    assert np.all(M[:2] == 0) and np.all(np.diag(M)[2:] > 0)
    d = point.to_dict()
    assert set(co.COEFF_NAMES) <= set(d) and d["units"]["k"] == "N/m"
    with pytest.raises(InputError):
        point.full.reduce(-1.0)


def test_plain_journal_damping_is_symmetric():
    plain = dataclasses.replace(B, kind="plain", n_pads=1, pad_arc=2 * math.pi, preload=0.0,
                                pivot=Pivot(kind="rigid"))
    p = co.bearing_coefficients(plain, SPEED, W)
    C = p.reduced.C
    assert math.isclose(C[0, 1], C[1, 0], rel_tol=1e-6)
    assert p.reduced.K[0, 1] * p.reduced.K[1, 0] < 0     # cross-coupled stiffness of opposite sign


def test_steps_stay_on_the_cavitation_piece():
    # A hypothesis counterexample: the cavitation boundary of pad 1 sits within 1e-4 C_b of a cell
    # (cell 22 enters the cavitated set under a 1e-4 step), a kink of the discrete LCP film. The
    # plain central difference (min_shrink=1: no step reduction) then straddles it and K moves by
    # more than 1e-3 of its largest entry between steps 1e-3 and 1e-4; with the step reduced below
    # the distance to the active-set change the full K and C are flat to 1e-4 over 1e-3 ... 1e-6
    # (measured: 2e-5 at 1e-3, the step^2 truncation; 2e-7 below; the plain difference 2.3e-3).
    b = dataclasses.replace(
        B, name="three", n_pads=3, diameter=0.25, length=0.075, pad_arc=1.1519173063162578,
        set_clearance=2.44140625e-4, lubricant=dataclasses.replace(B.lubricant, viscosity=0.03125),
        pivot=Pivot(kind="ball_socket", radius=0.025, socket_radius=0.0255), pivot_offset=0.5,
        preload=0.25, pad_thickness=0.0375, orientation="LBP", rotation=1, cells=24,
        leading_taper=dataclasses.replace(B.leading_taper, arc=0.0, depth=0.0),
        trailing_taper=dataclasses.replace(B.trailing_taper, arc=0.0, depth=0.0))
    eq = eqm.solve_equilibrium(b, 100.0, (12223.076315752603, 23.873226285589038))
    sysm = BearingForceModel(b)
    sc = sysm.scale[None, :]                     # compare in force per natural DOF scale
    plain = [sysm.derivative_matrices(100.0, eq.q, rel_step=h, min_shrink=1.0) for h in (1e-3, 1e-4)]
    big = np.max(np.abs(plain[1][0] * sc))
    assert np.max(np.abs((plain[0][0] - plain[1][0]) * sc)) > 1e-3 * big
    kc = [sysm.derivative_matrices(100.0, eq.q, rel_step=h) for h in (1e-3, 1e-4, 1e-5, 1e-6)]
    for K, C in kc[:1] + kc[2:]:
        assert np.max(np.abs((K - kc[1][0]) * sc)) <= 1e-4 * big
        assert np.max(np.abs((C - kc[1][1]) * sc)) <= 1e-4 * np.max(np.abs(kc[1][1] * sc))
