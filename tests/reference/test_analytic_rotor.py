"""Analytic rotor references checked against published tables, limits and independent routes."""

import math

import numpy as np
import pytest
from scipy.linalg import eigh
from scipy.optimize import brentq

from tpjb.reference import analytic_rotor as ar

E, G, RHO, KAPPA = 2.07e11, 2.07e11 / 2.6, 7850.0, 0.886


def test_free_free_roots_match_blevins_table():
    # Blevins (1979) table 8-1, free-free beta L: 4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597
    np.testing.assert_allclose(ar.free_free_roots(5), [4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597],
                               rtol=1e-8)


def test_timoshenko_tends_to_euler_bernoulli_for_slender_beams():
    """(d/L)^2 = 1e-8: shear and rotary-inertia corrections ~ n^2 pi^2 (d/L)^2 ~ 1e-6 relative."""
    L, d = 1.0, 1e-4
    for boundary, f in (("pinned", ar.timoshenko_pinned), ("free", ar.timoshenko_free)):
        eb = ar.euler_bernoulli(L, d, E, RHO, 3, boundary)
        np.testing.assert_allclose(f(L, d, E, G, RHO, KAPPA, 3), eb, rtol=2e-6)


def test_timoshenko_pinned_closed_form_solves_the_transfer_matrix_equation():
    """Independent route: pinned ends (w = M = 0) <=> det T[[0, 2], [1, 3]] = 0 of the exact
    transfer matrix; the closed-form root is bracketed within 1e-9 relative by a sign change."""
    L, d = 1.0, 0.15
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    det = lambda w: np.linalg.det(ar._timoshenko_transfer(w, L, E, G, RHO, KAPPA, A, I)[np.ix_([0, 2], [1, 3])])  # noqa: E731
    for w in ar.timoshenko_pinned(L, d, E, G, RHO, KAPPA, 3):
        root = brentq(det, w * (1 - 1e-3), w * (1 + 1e-3), xtol=1e-14 * w)
        assert root == pytest.approx(w, rel=1e-9)
    # and the stocky beam is clearly below Euler-Bernoulli (shear + rotary inertia)
    assert np.all(ar.timoshenko_pinned(L, d, E, G, RHO, KAPPA, 3) < ar.euler_bernoulli(L, d, E, RHO, 3, "pinned"))


def test_cantilever_tip_stiffness_closed_form():
    L, d = 0.5, 0.04
    EI = E * math.pi * d**4 / 64
    np.testing.assert_allclose(ar.cantilever_tip_stiffness(L, d, E),
                               EI * np.array([[12 / L**3, -6 / L**2], [-6 / L**2, 4 / L]]), rtol=1e-12)


def test_overhung_whirl_limits():
    K = ar.cantilever_tip_stiffness(0.4, 0.05, E)
    m, Id, Ip = 20.0, 0.2, 0.35
    fwd, bwd = ar.overhung_whirl(K, m, Id, Ip, 0.0)
    # at rest: the two undamped frequencies of the 2-DOF (translation, tilt) system
    ref = np.sqrt(eigh(K, np.diag([m, Id]), eigvals_only=True))
    np.testing.assert_allclose(fwd, ref, rtol=1e-10)
    np.testing.assert_allclose(bwd, ref, rtol=1e-10)
    # at high speed the upper forward root tends to the nutation Ip W / Id (relative O(Id k / (Ip W)^2))
    W = 1e6
    fwd, bwd = ar.overhung_whirl(K, m, Id, Ip, W)
    assert fwd[-1] == pytest.approx(Ip * W / Id, rel=1e-3)
    # and the lower forward root to the translation with the tilt locked, w0 = sqrt(k_rr / m). It
    # solves k_rr - m w^2 = k_rt^2 / (k_tt - Id w^2 + Ip W w) exactly, so w / w0 = sqrt(1 - 2 d) with
    # d = k_rt^2 / (2 k_rr (k_tt - Id w^2 + Ip W w)): w / w0 - 1 = -d1 with d1 = d(w0), up to
    # d^2 / 2 from the root and d^2 from d's own w-dependence (1.5 d1^2; 3 d1^2 allowed).
    # Here d1 = 8.8e-4: the plain limit is NOT within 1e-3 by a bound, only by 12 %.
    w0 = math.sqrt(K[0, 0] / m)
    d1 = K[0, 1] ** 2 / (2 * K[0, 0] * (K[1, 1] - Id * w0**2 + Ip * W * w0))
    assert abs(fwd[0] / w0 - 1 + d1) <= 3 * d1**2


def test_jeffcott_resonance_and_high_speed_limits():
    m, k, c, me = 10.0, 1e6, 200.0, 1e-4
    wn = math.sqrt(k / m)
    a, p = ar.jeffcott_response([wn, 1e3 * wn], m, k, c, me)
    assert a[0] == pytest.approx(me * wn / c, rel=1e-12) and p[0] == pytest.approx(-math.pi / 2, rel=1e-12)
    # far above resonance the mass centre stays put: |Z| -> m_u e / m, phase -> -pi
    assert a[1] == pytest.approx(me / m, rel=1e-5) and abs(abs(p[1]) - math.pi) < 1e-4
