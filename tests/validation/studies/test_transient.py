"""The quick transient studies pass, with every judged metric within its tolerance."""

import functools
import math

import pytest

from tpjb.reference.units import STANDARD_GRAVITY
from tpjb.validation.registry import available, run_study


@functools.lru_cache(maxsize=None)
def quick(name):
    """Each quick study runs once per test session (several tests look at its result)."""
    return run_study(name, quick=True)


# Expected value and bound of every judged metric, written here (module docstrings of the studies
# derive the same numbers; a study whose tolerance or target drifts fails against these).
PINNED = {
    # halving the step (error target / 8 for the h^3 local error of Rosenbrock 2(3)) moves a
    # converged orbit by O(err) ~ 1e-5; orbit sizes and pivot loads are reported to ~3 figures,
    # so a converged result moves by < 0.5 %. Expected change 0.
    # The fast path (ROS34PW2, suffix _fast) is judged alike: its embedded estimate is also
    # err ~ h^3, so the same target / 8 halves its step; its patterns come first (the first
    # matching pattern applies) so that a fast-path metric that drops out fails the test.
    "step-convergence": {"orbit_change_*_fast": (0.0, 0.005), "halfpp_change_*_fast": (0.0, 0.005),
                         "pivot_change_*_fast": (0.0, 0.005), "spike_change_*_fast": (0.0, 0.005),
                         "step_ratio_error_*_fast": (0.0, 0.25),
                         "orbit_change_*": (0.0, 0.005), "halfpp_change_*": (0.0, 0.005),
                         "pivot_change_*": (0.0, 0.005), "spike_change_*": (0.0, 0.005),
                         # local error ~ h^3: a target / 8 halves the step, asymptotically
                         # exactly; the controller's safety factors and rejected steps leave it
                         # within a quarter of the factor 2
                         "step_ratio_error_*": (0.0, 0.25)},
    # a different route: scipy Radau IIA at rtol = atol = 1e-8 of the state scales (its own error
    # orders of magnitude below 0.5 %) against the default-tolerance run, which the step study
    # shows converged to ~1e-5 relative: expected difference 0, allowed 0.5 % (three figures)
    "solve-ivp-crosscheck": {"journal_diff_*": (0.0, 0.005), "pivot_diff_*": (0.0, 0.005),
                             "peak_pivot_diff_*": (0.0, 0.005), "hmin_diff_*": (0.0, 0.005)},
    # periodicity: the run's own stop rule (1e-4 C_b per revolution); force balance: a
    # conservation law (over a period the journal momentum returns, so the mean film force
    # carries the static load; the rotating load averages to 0 over 360 phase-locked samples);
    # monotonicity: a larger synchronous load gives a larger orbit (count 0)
    "table1-orbits": {"periodicity_*": (0.0, 1e-4), "force_balance_*": (0.0, 1e-3),
                      "monotonic_error": (0.0, 0.0)},
    # a different route (linear frequency response): a 2 % C_b orbit has a nonlinear part of
    # ~1 % (the onset sweep puts 5 % at ~10 % C_b): amplitude 2 %, phase 2 deg; mean position
    # shifted by the pad weight (~3e-4 C_b) and the rectified film force (~4e-4 C_b): 1 % C_b;
    # python-control vs the direct complex solve: roundoff, 1e-9
    # transient's own Jacobian (synchronous state) vs the linear pad-DOF response: only the modal
    # truncation at 80 x speed differs, which holds the journal response to 1 %
    "linear-vs-nonlinear": {"*amp_err_max": (0.0, 0.02), "*phase_err_max_deg": (0.0, 2.0),
                            "*mean_err_max": (0.0, 0.01), "ss_vs_direct": (0.0, 1e-9),
                            "*jacobian_vs_linear_max": (0.0, 0.01)},
    # the ramp's lag is first order in the rate (adiabatic expansion): order 1, +-0.3 for the
    # second-order term at alpha / (zeta omega)^2 ~ 0.3; Richardson extrapolation to zero rate
    # against the linear response: modal truncation (1 %) + amplitude nonlinearity (0.2 %) +
    # O(alpha^2): 2 %
    "startup-vs-linear": {"rate_order": (1.0, 0.3), "err_extrapolated": (0.0, 0.02)},
    # transient Jacobian vs the linear pad-DOF eigenvalue (modal truncation at 80 x speed holds the
    # journal response to 1 %; finite-difference steps ~1e-4): sigma 1 %, omega 0.5 %; the small
    # orbit against the linear response as in linear-vs-nonlinear
    "compressor-suction": {"jacobian_vs_linear_*sigma_rel_*": (0.0, 0.01),
                           "jacobian_vs_linear_*omega_rel_*": (0.0, 0.005),
                           "suction_amp_err_max": (0.0, 0.02),
                           "suction_phase_err_max_deg": (0.0, 2.0),
                           "suction_mean_err_max": (0.0, 0.01)},
}


@pytest.mark.parametrize("name", sorted(PINNED))
def test_quick_study_passes(name, meets_pinned):
    assert name in available()
    r = quick(name)
    assert r.passed, r.message
    meets_pinned(r, PINNED[name])
    assert r.table, "the study reports its table"


def test_linear_vs_nonlinear_reports_the_inlet_fed_original_case_unjudged():
    """The frozen original case (leading-edge inlet) is reported beside the judged inlet-free
    what-if: its transient-vs-linear difference is not judged (the study's docstring: amplitude
    nonlinearity of the inlet-fed bottom coupling-end pads), its linearisation check is."""
    r = quick("linear-vs-nonlinear")
    for key in ("original_inlet_amp_err_max", "original_inlet_phase_err_max_deg"):
        assert math.isfinite(r.metrics[key]) and key not in r.tolerances
    assert "original_inlet_jacobian_vs_linear_max" in r.tolerances
    assert "original_amp_err_max" in r.tolerances
    kinds = {row["kind"] for row in r.table}
    assert {"compressor_original", "compressor_original without the leading-edge inlet"} <= kinds


def test_step_convergence_reports_the_paths_difference_unjudged():
    """Both paths' rows per load in the table; fast_vs_reference_<F> = |r_max(fast) /
    r_max(reference) - 1| of those rows (default tolerance), reported, not judged; every judged
    reference metric has its fast-path twin, judged at the same tolerance."""
    r = quick("step-convergence")
    rows = {row["integrator"]: row for row in r.table if row["rotating_load_lbf"] == 2000.0}
    assert set(rows) == {"reference", "fast"}
    key = "fast_vs_reference_2000lbf"
    assert key not in r.tolerances
    assert r.metrics[key] == abs(rows["fast"]["max_radius"] / rows["reference"]["max_radius"]
                                 - 1.0)
    judged_ref = [k for k in r.tolerances if not k.endswith("_fast")]
    assert judged_ref and all(r.tolerances[k + "_fast"] == r.tolerances[k] for k in judged_ref)


def test_table1_orbits_grow_with_load_and_report_every_pad():
    r = quick("table1-orbits")
    assert r.metrics["max_radius_pct_3000lbf"] > r.metrics["max_radius_pct_1000lbf"]
    rows = [row for row in r.table if row["rotating_load_lbf"] == 3000.0]
    assert len(rows) == 4
    for row in rows:
        assert 0.0 <= row["unloaded_fraction"] <= 1.0
        assert row["min_film_mil"] > 0.0
        assert row["rattle_spike_lbf"] <= row["peak_pivot_lbf"] + 1e-9
        # the spike's excess over the film load is part of the spike (it cannot exceed it)
        assert abs(row["spike_excess_lbf"]) <= row["rattle_spike_lbf"] + 1e-9
        # a pad that separates closes at least once, and then has a spike
        assert (row["impacts_per_rev"] > 0) == (row["rattle_spike_lbf"] > 0)


def test_linear_vs_nonlinear_quick_reports_onsets():
    r = quick("linear-vs-nonlinear")
    # the small orbits stay below 5 % of clearance (the regime the study is for), and the nonlinearity onset is
    # found inside the swept loads (5 % difference before the 20 % one)
    assert r.metrics["orbit_pct_max"] < 5.0
    assert 0 < r.metrics["onset_5pct_orbit_pct"] < r.metrics["onset_20pct_orbit_pct"]


def test_machine_linear_start_holds_journals_at_the_bearing_equilibria():
    """The machine start state puts every journal (relative to its housing) where that bearing's
    linear static equilibrium under the rotor-weight load puts it, pads (and their own weight, at
    the system's pad gravity) included."""
    import numpy as np

    from tpjb.linear.equilibrium import solve_equilibrium
    from tpjb.linear.rotordynamics import static_loads
    from tpjb.validation.pipeline.machine_runs import machine_linear_start, machine_system

    w = 5000 * math.pi / 30
    ms = machine_system("compressor_alternate", w, (), None, 80.0)   # 28 modes: ill-conditioned
    y = machine_linear_start(ms, w)
    assert y is not None
    loads = static_loads(ms.machine).bearing_loads
    jp = ms.journal_positions(y)
    for b, (sup, load) in enumerate(zip(ms.machine.bearings, loads)):
        eq = solve_equilibrium(sup.bearing, w, load, pad_gravity=STANDARD_GRAVITY)
        # constraint solved by least squares in the null-space method: roundoff of O(1) rows
        assert np.allclose(jp[b], eq.journal, atol=1e-6 * sup.bearing.set_clearance)
        off, n = ms.layout.pad_offsets[b], ms.layout.pad_counts[b]
        assert np.allclose(y[off:off + 4 * n].reshape(n, 4)[:, 0], eq.xi)


def test_startup_ramp_lag_shrinks_with_the_rate():
    """The ramp's departure from the linear response is a lag that halves with the rate: the
    half-rate error is below the full-rate one at each bearing (the judged order check is in the
    study; this is the per-bearing monotonicity behind it)."""
    r = quick("startup-vs-linear")
    for b in ("coupling_end", "impeller_end"):
        assert r.metrics[f"err_half_{b}"] < r.metrics[f"err_rate_{b}"]
        assert r.metrics[f"err_extrapolated_{b}"] < r.metrics[f"err_half_{b}"]


def test_suction_changes_the_original_compressor_run_at_6300_rpm():
    """The study's reported outcome is internally consistent: each steady run either ran its
    revolutions or stopped early, and a run that stopped ended at a film of (nearly) zero."""
    r = quick("compressor-suction")
    for tag in ("pcav0atm", "pcavm1atm"):
        stopped = r.metrics[f"steady20_stopped_{tag}"] == 1.0
        revs = r.metrics[f"steady20_revolutions_{tag}"]
        assert (revs < 30 - 1e-6) if stopped else math.isclose(revs, 30, rel_tol=1e-6)
        if stopped:
            assert r.metrics[f"steady20_min_film_mil_{tag}"] < 0.05
