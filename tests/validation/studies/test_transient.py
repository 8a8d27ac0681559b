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


@pytest.mark.parametrize("name", ["step-convergence", "solve-ivp-crosscheck", "table1-orbits",
                                  "linear-vs-nonlinear", "startup-vs-linear",
                                  "compressor-suction"])
def test_quick_study_passes(name):
    assert name in available()
    r = quick(name)
    assert r.passed, r.message
    for k, tol in r.tolerances.items():
        assert abs(r.metrics[k] - r.targets.get(k, 0.0)) <= tol, k
    assert r.table, "the study reports its table"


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
