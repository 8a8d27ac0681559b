"""Quick versions of the coefficient studies: each judged metric against an expected value and a
bound stated here (not the study's own tolerance table), and the fixed-geometry study's model
coefficients against the short-bearing closed form written out in this file."""

import functools
import math

import numpy as np
import pytest

from tpjb.validation import registry as study


@functools.lru_cache(maxsize=None)
def quick(name):
    """Each quick study runs once per test session (several tests read its result)."""
    return study.run_study(name, quick=True)


@pytest.mark.parametrize("name", ["coeff-consistency", "coeff-tilting-pad", "coeff-fixed-geometry",
                                  "coeff-vs-2d"])
def test_quick_study_passes(name):
    r = quick(name)
    assert r.passed, r.message
    assert r.tolerances and set(r.tolerances) <= set(r.metrics)
    for k, tol in r.tolerances.items():
        assert abs(r.metrics[k]) <= tol, k
    assert r.table


def test_consistency_metrics_meet_bounds_stated_here():
    """Expected value 0 for every metric, with this test's own bounds:
    * impedance errors: the Schur complement Z_jj - Z_jp Z_pp^-1 Z_pj is exact algebra, so the
      reduced impedance equals the full pad-DOF solve to roundoff of the pad solve, ~ n cond(Z_pp)
      eps (n the pad unknowns); 1e-9 relative is allowed, and the premise is checked here: that
      roundoff estimate is below 1e-11 at every judged whirl ratio (a margin of 100);
    * static slope: central load steps of 1e-3 W have truncation (1e-3)^2 = 1e-6 relative, the
      equilibria are solved to 1e-9 W, i.e. 1e-6 of the step: K(0) = slope to 1e-4 (margin 1e2)."""
    from tpjb.linear import coefficients as co
    from tpjb.reference import cases

    m = quick("coeff-consistency").metrics
    t1 = cases.load("table1_bearing")
    full = co.bearing_coefficients(t1.bearing(), t1.operating.speed,
                                   t1.operating.static_loads["example"]).full
    act = co.coupled_dofs(full.K, full.C)
    for ratio in (0.0, 0.5, 1.0, 2.0):
        omega = max(ratio * full.equilibrium.speed, 1e-6 * full.equilibrium.speed)
        zpp = full.impedance(omega)[np.ix_(act, act)][2:, 2:]
        assert zpp.shape[0] * np.linalg.cond(zpp) * np.finfo(float).eps <= 1e-11, ratio
        k = f"impedance_error_table1_w{ratio:g}"
        assert 0.0 <= m[k] <= 1e-9, (k, m[k])
    assert 0.0 <= m["static_slope_error_table1"] <= 1e-4


def test_tilting_pad_symmetry_and_cross_coupling_bounds_stated_here():
    """Four identical pads 90 deg apart: a quarter turn R maps the unloaded bearing onto itself, so
    R K R^T = K, and a 2x2 matrix commuting with a quarter turn is a I + b J: Kxx = Kyy exactly. The
    finite-difference coefficients reproduce that to their noise (truncation ~ step^2, roundoff
    ~ eps / step, both below 1e-8 at the 1e-4 C step): bound 1e-6. Under load, centred rigid pivots
    carry no pad moment, so the cross-coupling stays small: 1 % of the direct terms, the tight end of
    the engineering statement that centred-pivot tilting pads are free of cross-coupling to within a
    few per cent (a limit, not a closed form: the study's metric is the measured ratio)."""
    r = quick("coeff-tilting-pad")
    m = r.metrics
    for k in ("kxx_kyy_zero_load_hertz", "kxx_kyy_zero_load_rigid"):
        assert 0.0 <= m[k] <= 1e-6, (k, m[k])
    for k in ("cross_k_rigid", "cross_c_rigid", "cross_k_rigid_zero_load", "cross_c_rigid_zero_load"):
        assert 0.0 <= m[k] <= 0.01, (k, m[k])
    # and the rows carry positive direct stiffness and damping (a film resists and dissipates)
    for row in r.table:
        assert row["kxx"] > 0 and row["kyy"] > 0 and row["cxx"] > 0 and row["cyy"] > 0


def _short_bearing_invariants(eps, mu, omega, radius, length, clearance):
    """Trace and determinant of the half-Sommerfeld short-bearing K and C (independent of the frame).

    Short-bearing Reynolds with p(+-L/2) = 0 gives p = -(6 mu / h^3)(L^2/4 - z^2) g with
    g = (omega/2) dh/dtheta + dh/dt, h = C (1 - eps cos theta), theta from the line of centres; the
    pressure acts where g < 0 (pi film). Integrating F = mu R L^3 int g e_r / h^3 dtheta with
    int_0^pi sin cos /(1 - eps cos)^3 = 2 eps/(1 - eps^2)^2 and
    int_0^pi sin^2 /(1 - eps cos)^3 = pi/(2 (1 - eps^2)^(3/2)):
        F_r = -A eps^2/(1 - eps^2)^2,  F_t = B eps/(1 - eps^2)^(3/2),
        A = mu omega R L^3 / C^2,  B = pi A / 4   (|F_t| sign depends on the rotation).
    Stiffness in the (r, t) frame of the line of centres (e = eps C; a tangential step rotates the
    force by dt / e): K_rr = -dF_r/de, K_tt = -F_r/e, K_rt = F_t/e, K_tr = -dF_t/de, hence
        tr K = -(F_r' + F_r/e),   det K = F_r' F_r / e + F_t F_t' / e.
    Damping: dh/dt = -v . e(theta) enters g linearly; C_ij = mu R L^3 / C^3 int_0^pi e_i e_j /
    (1 - eps cos)^3 with int 1/(..)^3 = pi (2 + eps^2)/(2 (1 - eps^2)^(5/2)),
    int cos^2/(..)^3 = pi (1 + 2 eps^2)/(2 (1 - eps^2)^(5/2)), int sin cos/(..)^3 = 2 eps/(1 - eps^2)^2.
    Returns (tr K, det K, tr C, det C, the (r, t) matrices K, C) in SI."""
    e = eps * clearance
    a = mu * omega * radius * length**3 / clearance**2
    b = math.pi * a / 4
    s = 1.0 - eps**2
    f_r = -a * eps**2 / s**2
    f_r_e = -a * 2 * eps * (1 + eps**2) / s**3 / clearance          # dF_r/de
    f_t = b * eps / s**1.5
    f_t_e = b * (1 + 2 * eps**2) / s**2.5 / clearance               # dF_t/de
    K = np.array([[-f_r_e, f_t / e], [-f_t_e, -f_r / e]])
    c0 = mu * radius * length**3 / clearance**3
    c_rr = c0 * math.pi * (1 + 2 * eps**2) / (2 * s**2.5)
    c_tt = c0 * math.pi / (2 * s**1.5)
    c_rt = c0 * 2 * eps / s**2
    C = np.array([[c_rr, c_rt], [c_rt, c_tt]])
    return K, C


def _det_bound(M, delta):
    """|det(M + E) - det M| for |E_ij| <= delta: first order sum_ij |cofactor_ij| delta, plus the
    second-order term 2 delta^2 (a 2x2 determinant is bilinear in its rows)."""
    return delta * float(np.sum(np.abs(M))) + 2 * delta**2


def test_fixed_geometry_model_matches_the_closed_form_short_bearing():
    """The 1-D model's coefficients of the plain L/D = 0.05 journal against the closed form above,
    evaluated at the model's own eccentricity (so the equilibrium's own error does not enter). The
    invariants (trace, determinant) avoid the frame: they hold for either rotation and attitude.

    Bound: the 1-D film differs from the short bearing by the circumferential pressure flow,
    relatively (L/D)^2 times an eps-dependent factor of 1 ... 4 (0.25 ... 1 %), plus the
    finite-volume error of 360 cells (second order; the cavitation boundary inside a cell makes the
    derivatives first order in the cell size, 2 pi / 360 ~ 0.6 %). Each entry is therefore within
    delta = 2 % of the largest closed-form entry of its kind; the trace within 2 delta of that entry,
    the determinant within the first-order bound of `_det_bound`."""
    from tpjb.validation.studies.coefficients import fixed_geometry as fg

    row = quick("coeff-fixed-geometry").table[0]
    assert row["L_over_D"] == 0.05
    eps = row["eps_1d"]
    assert abs(eps - fg.EPS) <= 0.02       # the load was chosen for eps = 0.5 (Ocvirk)
    K, C = _short_bearing_invariants(eps, fg.MU, fg.SPEED, fg.D / 2, 0.05 * fg.D, fg.C)
    Km = np.array([[row["kxx_1d"], row["kxy_1d"]], [row["kyx_1d"], row["kyy_1d"]]])
    Cm = np.array([[row["cxx_1d"], row["cxy_1d"]], [row["cyx_1d"], row["cyy_1d"]]])
    for model, ref in ((Km, K), (Cm, C)):
        delta = 0.02 * np.max(np.abs(ref))
        assert abs(np.trace(model) - np.trace(ref)) <= 2 * delta, (np.trace(model), np.trace(ref))
        assert abs(np.linalg.det(model) - np.linalg.det(ref)) <= _det_bound(ref, delta), (
            np.linalg.det(model), np.linalg.det(ref))
    # the film damping is symmetric (self-adjoint squeeze operator) in any frame
    assert abs(Cm[0, 1] - Cm[1, 0]) <= 0.02 * np.max(np.abs(C))


def test_fixed_geometry_error_is_the_short_bearing_truncation():
    # The 1-D vs Ocvirk difference must scale like (L/D)^2: doubling L/D multiplies it by ~4
    # (accepted 2.5 ... 6: the eps-dependent factor and the grid error shift it a little).
    from tpjb.validation.studies.coefficients import fixed_geometry as fg

    a, b = fg.compare(0.05, 720), fg.compare(0.1, 720)
    assert 2.5 <= b["k_error"] / a["k_error"] <= 6.0
    assert 2.5 <= b["c_error"] / a["c_error"] <= 6.0


def test_vs_2d_metrics_meet_bounds_stated_here():
    """1-D one-term axial film vs the 2-D finite-volume reference on Table-1 (expected difference 0):
    the film stiffness ~ mu Omega L^3 / C^3 moves by +-19 % over the +-0.25 mil clearance tolerance
    of the bearing, which is the accuracy a one-term axial profile is asked for, so 20 % on every
    coefficient and the eccentricity; the pad loads to 15 % (the +-16 % load spread over the
    clearance and viscosity tolerances). The quick 2-D grid's own error (~1-2 %, second order) is
    inside both. Both films give positive direct coefficients and a journal inside the clearance."""
    r = quick("coeff-vs-2d")
    m = r.metrics
    for k in ("kdirect_error", "cdirect_error", "kcross_error", "ccross_error", "eccentricity_error"):
        assert 0.0 <= m[k] <= 0.20, (k, m[k])
    assert 0.0 <= m["pad_load_error"] <= 0.15
    one, two = r.table
    for row in (one, two):
        assert row["kxx"] > 0 and row["kyy"] > 0 and row["cxx"] > 0 and row["cyy"] > 0
        assert 0.0 < row["eps"] < 1.0 and row["min_film_m"] > 0.0
