"""Compiled LU against NumPy, and the Rosenbrock integrator's measured order of accuracy on the
bearing system against a tight scipy Radau reference (an independent implicit method); the step
helpers of the loop against the NumPy formula and an exact local error."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.integrate import C_STEPS, Tolerance, lu_factor, lu_solve, state_scales
from tpjb.nonlinear.runs import RUN_DONE, BearingIntegrator
from tpjb.reference.units import INCH

C = 0.004 * INCH


@pytest.mark.parametrize("n", [1, 3, 20])
def test_lu_matches_numpy(n):
    rng = np.random.default_rng(n)
    a = rng.normal(size=(n, n)) + np.diag(rng.uniform(0, 0.1, n))
    b = rng.normal(size=n)
    x = b.copy()
    f = a.copy()
    piv = np.zeros(n, dtype=np.int64)
    assert lu_factor(f, piv) == 0
    lu_solve(f, piv, x)
    # partial pivoting, condition numbers ~1e2-1e3 here: agreement ~1e-13, checked at 1e-10
    assert np.allclose(x, np.linalg.solve(a, b), rtol=1e-10, atol=1e-10)


def test_lu_reports_singular():
    piv = np.zeros(2, dtype=np.int64)
    assert lu_factor(np.zeros((2, 2)), piv) == 1


def _run(system, y0, t_end, tol):
    integ = BearingIntegrator(system, y0, tolerance=tol, samples_per_rev=40, max_revolutions=2)
    assert integ.advance(t_end) == RUN_DONE
    return integ


def test_error_decreases_at_second_order_against_radau(small_system, start_state):
    system = small_system()
    y0 = start_state(system)
    t_end = 0.25 * 2 * math.pi / system.speed   # a quarter revolution: start transient, closures
    scale = state_scales(system)
    ref = solve_ivp(system.rhs, (0, t_end), y0, method="Radau", rtol=1e-10, atol=1e-10 * scale,
                    jac=system.jacobian)
    assert ref.status == 0
    errs, steps = [], []
    tol = Tolerance(rtol=1e-3)
    for _ in range(3):
        integ = _run(system, y0, t_end, tol)
        errs.append(np.max(np.abs(integ.y[:2] - ref.y[:2, -1])) / C)
        steps.append(t_end / integ.counters[C_STEPS])
        tol = tol.halved()
    order = np.polyfit(np.log(steps), np.log(errs), 1)[0]
    # ode23s is second order; the global error against a 1e-10 reference should fall with slope
    # ~2 in the mean step (pivot closures in the window can lower it locally): accept 1.5 .. 3
    assert 1.5 <= order <= 3.0, (order, errs, steps)
    assert errs[-1] < 1e-4       # and the finest run agrees with Radau to 1e-4 of C_b


def test_step_is_not_held_to_the_explicit_stability_limit(small_system, start_state):
    system = small_system(0.0)
    y0 = start_state(system)
    T = 2 * math.pi / system.speed
    integ = _run(system, y0, T, Tolerance())
    lam = np.max(np.abs(np.linalg.eigvals(system.jacobian(0.0, integ.y))))
    mean_step = T / integ.counters[C_STEPS]
    # L-stable implicit method: late in the settle the mean step exceeds RK4's 2.785/|lambda|
    assert mean_step * lam > 2.785


def test_tolerance_validation():
    with pytest.raises(InputError):
        Tolerance(rtol=0.0)
    with pytest.raises(InputError):
        Tolerance(h_max_fraction=0.5)
    t = Tolerance(rtol=1e-4).halved()
    assert t.rtol == pytest.approx(1.25e-5) and t.h_max_fraction == pytest.approx(1 / 400)


def _episodes(loads, film):
    """Feed a pivot-load history (one pad, one revolution) through the step bookkeeping."""
    from tpjb.nonlinear.step_stats import N_PAD_STATS, pad_episode

    pst = np.zeros((N_PAD_STATS, 1, 1))
    state = np.zeros(1, dtype=np.int64)
    prev = np.zeros((2, 1))
    for f, fr in zip(loads, film):
        pad_episode(f, fr, 1.0, 0, 0, pst, state, prev)
    return pst[:, 0, 0]


def test_rattle_spike_is_the_first_peak_after_a_closure_not_the_episode_peak():
    """Manufactured history: closure, impact peak 10 N, dip to 5 N, slow rise to the episode peak
    20 N, separation, a second gentler closure peaking at 8 N. The spike is the impact peak
    (10 N), not the peak load (20 N); its excess over the film load (4 N at that step) is 6 N.
    Exact bookkeeping: tolerance zero."""
    from tpjb.nonlinear.step_stats import P_IMPACTS, P_SPIKE, P_SPIKE_EXCESS, P_UNLOADED

    loads = [0.0, 3.0, 10.0, 5.0, 12.0, 20.0, 6.0, 0.0, 0.0, 2.0, 8.0, 0.0]
    film = [0.0, 5.0, 4.0, 5.0, 12.0, 19.0, 6.0, 0.0, 0.0, 2.0, 7.0, 0.0]
    s = _episodes(loads, film)
    assert s[P_IMPACTS] == 2
    assert s[P_SPIKE] == 10.0
    assert s[P_SPIKE_EXCESS] == 6.0
    assert s[P_UNLOADED] == 4.0


def test_no_spike_without_a_closure():
    """A pivot loaded from the start (EPISODE_LOADED) and never separating has no closure, so no spike."""
    from tpjb.nonlinear.step_stats import (EPISODE_LOADED, N_PAD_STATS, P_IMPACTS, P_SPIKE,
                                           pad_episode)

    pst = np.zeros((N_PAD_STATS, 1, 1))
    state = np.full(1, EPISODE_LOADED, dtype=np.int64)
    prev = np.zeros((2, 1))
    for f in (5.0, 9.0, 4.0, 7.0):
        pad_episode(f, f, 1.0, 0, 0, pst, state, prev)
    assert pst[P_IMPACTS, 0, 0] == 0 and pst[P_SPIKE, 0, 0] == 0


# ---- the Rosenbrock step helpers of the loop ---------------------------------------------------------
def _helper_step(f, dfdt, jac, t, y, h):
    """One ode23s step from (t, y) composed of the compiled helpers the loop calls.
    Returns (k1, k2, k3, yn, err) with err the error norm for rtol = 1, s_i = 1."""
    from tpjb.nonlinear.integrate import (_build_w, _error_norm, _stage_k1, _stage_k2,
                                          _stage_k3)

    n = y.shape[0]
    wmat = np.zeros((n, n))
    piv = np.zeros(n, dtype=np.int64)
    k1, k2, k3, ys, yn = (np.zeros(n) for _ in range(5))
    F0, T = f(t, y), dfdt(t, y)
    _build_w(wmat, jac, h)
    assert lu_factor(wmat, piv) == 0
    _stage_k1(wmat, piv, y, F0, T, h, k1, ys)
    F1 = f(t + 0.5 * h, ys)
    _stage_k2(wmat, piv, y, F1, k1, h, k2, yn)
    F2 = f(t + h, yn)
    _stage_k3(wmat, piv, F0, F1, F2, k1, k2, T, h, k3)
    return k1, k2, k3, yn, _error_norm(k1, k2, k3, y, yn, np.ones(n), 1.0, h)


def test_step_helpers_match_the_numpy_formula():
    """The helpers against the ode23s formula (module docstring) written with np.linalg.solve, on a
    linear forced system y' = A y + b sin(w t) (J = A, T = b w cos(w t))."""
    rng = np.random.default_rng(3)
    n = 5
    a = rng.normal(size=(n, n)) - 50.0 * np.eye(n)
    b = rng.normal(size=n)
    w = 7.0

    def f(t, y):
        return a @ y + b * math.sin(w * t)

    def dfdt(t, y):
        return b * w * math.cos(w * t)

    t, h = 0.3, 0.02
    y = rng.normal(size=n)
    k1, k2, k3, yn, err = _helper_step(f, dfdt, a, t, y, h)
    d, e32 = 1.0 / (2.0 + math.sqrt(2.0)), 6.0 + math.sqrt(2.0)
    wm = np.eye(n) - h * d * a
    F0, T = f(t, y), dfdt(t, y)
    r1 = np.linalg.solve(wm, F0 + h * d * T)
    F1 = f(t + h / 2, y + h * r1 / 2)
    r2 = np.linalg.solve(wm, F1 - r1) + r1
    rn = y + h * r2
    F2 = f(t + h, rn)
    r3 = np.linalg.solve(wm, F2 - e32 * (r2 - F1) - 2.0 * (r1 - F0) + h * d * T)
    est = h / 6.0 * (r1 - 2.0 * r2 + r3)
    ref_err = np.max(np.abs(est) / np.maximum(1.0, np.maximum(np.abs(y), np.abs(rn))))
    # W = I - h d J has condition ~1.03 here; two LU implementations of the same formula agree to
    # a few ulps of the stage sizes (measured <= 3e-17): checked at 1e-12 relative
    for got, ref in ((k1, r1), (k2, r2), (k3, r3), (yn, rn)):
        assert np.allclose(got, ref, rtol=1e-12, atol=1e-12 * np.max(np.abs(ref)))
    # the estimate is a difference of stages (k1 - 2 k2 + k3 ~ |k1| / 7 here, so ulp errors are
    # amplified ~10x): checked at 1e-11 relative
    assert err == pytest.approx(ref_err, rel=1e-11)


def test_error_estimate_is_the_local_error_to_leading_order():
    """y' = lam (y - sin t) + cos t has the exact solution sin t + (y0 - sin t0) e^{lam (t - t0)}.
    The helpers' error estimate equals the true local error of y_{n+1} to leading order
    (ratio 1 + O(h)), and the local error falls like h^3."""
    lam, t0, y0 = -3.0, 0.4, 1.0

    def f(t, y):
        return lam * (y - math.sin(t)) + math.cos(t)

    def dfdt(t, y):
        return np.array([-lam * math.cos(t) - math.sin(t)])

    ratios, errs = [], []
    for h in (0.04, 0.02, 0.01, 0.005):
        k1, k2, k3, yn, err = _helper_step(lambda t, y: np.array([f(t, y[0])]), dfdt,
                                           np.array([[lam]]), t0, np.array([y0]), h)
        exact = math.sin(t0 + h) + (y0 - math.sin(t0)) * math.exp(lam * h)
        ratios.append(err / abs(exact - yn[0]))
        errs.append(err)
    dev = np.abs(np.array(ratios) - 1.0)
    # ratio - 1 = O(h): the deviation halves with h (measured factor 1.91-1.98; accept 1.6-2.4)
    # and is below 1 % at the finest step (measured 5e-4)
    assert np.all((dev[:-1] / dev[1:] > 1.6) & (dev[:-1] / dev[1:] < 2.4)), ratios
    assert dev[-1] < 0.01, ratios
    # local error O(h^3): halving h divides the estimate by ~8 (measured 7.49-7.87, the O(h)
    # correction; accept 7-9)
    assert np.all((np.array(errs[:-1]) / errs[1:] > 7.0) & (np.array(errs[:-1]) / errs[1:] < 9.0))


def test_step_clipping_and_size_update():
    """Landing on outputs / t_end, and the step-size rules of the module docstring (exact)."""
    from tpjb.nonlinear.integrate import _clip_step, _next_step, _retry_step

    # proposal limited to h_max, then cut to land on the output time 1.0 + 0.25 (h = t_out - t)
    assert _clip_step(1.0, 0.5, 0.3, 1.25, 2.0, 1e-12) == (0.3, 1.25 - 1.0, True)
    # a step that ends within tiny of t_end is cut to t_end exactly
    assert _clip_step(1.0, 0.1, 0.3, 1.5, 1.1 + 1e-13, 1e-12) == (0.1, (1.1 + 1e-13) - 1.0, True)
    assert _clip_step(1.0, 0.1, 0.3, 1.5, 2.0, 1e-12) == (0.1, 0.1, False)
    # accepted: growth factor 0.8 err^-1/3 within [0.2, 5]; 5 at err = 0
    assert _next_step(1e-3, 1.0, 0.0, False) == 5e-3
    assert _next_step(1e-3, 1.0, 0.512, False) == pytest.approx(1e-3)     # 0.8 / 0.8 = 1
    # a cut step keeps the earlier proposal unless its own error asks for less
    assert _next_step(1e-3, 4e-3, 1e-6, True) == 4e-3
    assert _next_step(1e-3, 4e-3, 1.0, True) == pytest.approx(0.8e-3)
    # rejected: h max(0.2, 0.8 err^-1/3); a NaN error norm quarters the step
    assert _retry_step(1e-3, 1000.0) == pytest.approx(0.2e-3)
    assert _retry_step(1e-3, math.nan) == 0.25e-3


def test_step_cap_follows_the_revolution_of_the_moment_on_a_ramp():
    """`_step_cap`: h <= min(CTL_H_MAX, CTL_H_REV 2 pi / |Omega(t)|), Omega(t) = Omega_0 + alpha t
    held at Omega_1 (closed form); CTL_H_REV = 0 leaves the fixed cap alone. Equality to 1 ulp-level
    round-off of the same formula (rel 1e-15)."""
    from tpjb.nonlinear.integrate import (CTL_ALPHA, CTL_H_MAX, CTL_H_REV, CTL_SIZE, CTL_W0, CTL_W1,
                                          _step_cap)

    c = np.zeros(CTL_SIZE)
    c[CTL_H_MAX], c[CTL_H_REV] = 1.0, 0.01
    c[CTL_W0], c[CTL_ALPHA], c[CTL_W1] = 52.36, 31.42, 725.7        # 500 -> 6930 rpm at 300 rpm/s
    for t in (0.0, 3.0, 21.0):
        assert _step_cap(c, t) == pytest.approx(0.01 * 2 * math.pi / (52.36 + 31.42 * t), rel=1e-15)
    # past the end of the ramp the speed is held: the cap of the top speed
    assert _step_cap(c, 40.0) == pytest.approx(0.01 * 2 * math.pi / 725.7, rel=1e-15)
    # a ramp's bottom revolution is 13.9x the top one's: 13.9x the top-speed cap there
    assert _step_cap(c, 0.0) / _step_cap(c, 40.0) == pytest.approx(725.7 / 52.36, rel=1e-14)
    # the fixed cap binds when smaller; off when CTL_H_REV = 0
    c[CTL_H_MAX] = 1e-4
    assert _step_cap(c, 0.0) == 1e-4
    c[CTL_H_REV] = 0.0
    assert _step_cap(c, 0.0) == 1e-4
