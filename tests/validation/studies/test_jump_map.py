"""Study `jump-map`: registered; the quick study passes with its judged metrics pinned here; its
figures draw from its result; the full study (hours of branches, ramps and the fold map) is
marked slow and runs in the full validation."""

import functools

import numpy as np
import pytest

from tpjb.reference.duffing import Duffing
from tpjb.validation.registry import available, run_study
from tpjb.validation.studies.transient import jump_map as jm


@functools.lru_cache(maxsize=None)
def quick():
    """The quick study runs once per test session."""
    return run_study("jump-map", quick=True)


# The Duffing reference of the study must be the one whose folds tests/nonlinear checks: zeta
# 0.02, gamma 0.05, F 0.08 (hardening; balance folds at w = 1.051 and 1.066, amplitudes 1.09
# and 1.85).
DUFFING = (0.02, 0.05, 0.08)

PINNED = {
    # folds against the first-order harmonic balance: issue 18 asks for 0.1 %; the balance's own
    # frequency error at the fold amplitudes, (3/256) (gamma A^2)^2 + (gamma A^2 / 32)^2, is
    # 4.5e-5 and 3.7e-4 (below the bound), so a correct continuation meets it
    "duffing_fold_*_error": (0.0, 1e-3),
    # a hardening Duffing branch at this forcing has exactly two folds (the S of the response)
    "duffing_folds": (2.0, 0.0),
    # the quick branch's start and two steps converge: three points, none lost (exact count)
    "quick_branch_points": (3.0, 0.0),
}


def test_jump_map_is_registered():
    assert "jump-map" in available()
    assert available()["jump-map"].plot is not None


def test_quick_reference_is_the_tested_duffing_oscillator():
    assert jm.DUFFING == DUFFING
    d = Duffing(*DUFFING)
    # the bound above holds the balance's own error order at both folds
    for _, A in d.harmonic_balance_folds():
        assert 2.0 * d.harmonic_balance_error(A) < PINNED["duffing_fold_*_error"][1]


def test_quick_jump_map_passes(meets_pinned):
    r = quick()
    assert r.passed, r.message
    meets_pinned(r, PINNED)
    row = next(row for row in r.table if row["branch"] == jm.QUICK.label)
    assert row["points"] == 3 and row["status"] != "stopped"
    # the branch moves towards the end of its range (speed rises from the start)
    assert jm.QUICK.start < r.metrics["quick_branch_reached_rpm"] <= jm.QUICK.end


def test_quick_jump_map_figures(tmp_path):
    r = quick()
    paths = available()["jump-map"].plot(r, tmp_path)
    names = {p.rsplit("/", 1)[-1] for p in map(str, paths)}
    assert {"jump_map_duffing.png", "jump_map_quick.png"} <= names
    for p in paths:
        assert (tmp_path / str(p).rsplit("/", 1)[-1]).stat().st_size > 0


@pytest.mark.slow
def test_full_jump_map_passes(tmp_path):
    """The full study (module docstring of the study): every judged check, the hysteresis loop's
    extrapolated jump speeds within 1 % of the folds and the refinement of the fold orbit."""
    r = run_study("jump-map", quick=False, output_dir=str(tmp_path))
    assert r.status != "error", r.message
    assert r.passed, r.message
    assert r.metrics["jump_case_folds"] >= 1.0


def test_run_branches_takes_the_default_job_count(tmp_path):
    """`tpjb validate` without --jobs passes jobs=None (the cores): accepted, not compared with
    an int (the main job's jump-map failed so)."""
    from tpjb.validation.studies.transient.jump_map_runs import run_branches

    assert run_branches([], str(tmp_path / "b"), None) == {}


@pytest.mark.slow
def test_original_machine_folds_and_slow_run_downs_converge_to_the_fold(tmp_path):
    """Issue 18 item 4 on a machine with a jump: the original compressor's branch in the
    unbalance at the jump speed folds (a real multiplier through +1), and slow run-downs at the
    fold's unbalance jump up at speeds that converge to the fold speed as the rate goes to zero:
    extrapolated by the slow-passage law (checked on the Duffing reference,
    tests/reference/test_duffing_ramp.py), within 1 % of the fold speed (the issue's bar; the
    estimate's own error, from the faster pair of ramps, is reported beside it)."""
    job = jm.jump_jobs()[0]
    data = jm.JumpMapData()
    br = jm.run_branches([job], str(tmp_path), 1)[job.label]
    assert not isinstance(br, str), br
    data.branches[job.label] = br
    folds = [f for f in br.folds() if f["direction"] == "max"]
    assert folds, "the small-orbit branch has no fold"
    i = folds[0]["index"]
    mu = np.abs(br.multipliers[i])
    assert np.nanmax(mu) == pytest.approx(1.0, abs=0.05)      # the fold's +1 multiplier
    metrics, table = {}, []
    jm.hysteresis(data, str(tmp_path), job.label, metrics, table)
    downs = [metrics[f"hysteresis_down_jump_{r:g}rpm_s_rpm"] for r in jm.RAMP_RATES]
    assert all(np.isfinite(downs)), table
    # every run-down jumps below the fold speed, the slower ones nearer to it
    assert all(d < jm.JUMP_SPEED_RPM for d in downs)
    assert downs[0] < downs[1] < downs[2]
    assert metrics["hysteresis_down_error"] <= 0.01, metrics


def _made_up_fold_branch():
    """A BranchResult in the unbalance at 4300 rpm with one fold (made-up orbits: half_pp rising
    to a turning point, then back on the unstable side)."""
    from tpjb.nonlinear.branch_results import KINDS, BranchResult
    from tpjb.reference.units import MIL, OZ_IN, RPM

    u = np.array([10.0, 30.0, 40.0, 42.0, 41.5, 40.0]) * OZ_IN
    h = np.array([0.3, 0.8, 1.2, 1.5, 1.8, 2.1])[:, None] * np.array([4.0, 3.5]) * MIL
    n = u.size
    kinds = ["start", "regular", "regular", "fold", "regular", "regular"]
    return BranchResult(
        p=u, x0=np.zeros((n, 2)), multipliers_re=np.full((n, 1), 0.5),
        multipliers_im=np.zeros((n, 1)), neutral=np.zeros(n, dtype=np.int64),
        stable=np.array([1, 1, 1, 1, 0, 0], dtype=np.int8),
        kind=np.array([KINDS.index(k) for k in kinds], dtype=np.int8),
        tangent_p=np.array([1.0, 0.5, 0.2, 0.0, -0.2, -0.3]), iterations=np.ones(n, np.int64),
        ds=np.ones(n), resume_u=np.zeros(3), resume_t=np.zeros(3), measures={"half_pp": h},
        metadata={"parameter": "unbalance", "bearings": ["coupling_end", "impeller_end"],
                  "clearances_m": [4.0 * MIL, 3.5 * MIL],
                  "identity": {"speed_rad_s": 4300.0 * RPM}})


def test_jump_case_figures_draw_the_fold_and_the_ramps(tmp_path):
    from tpjb.nonlinear.integrate import MJ_RMAX, MJ_XMAX, MJ_XMIN, MJ_YMAX, MJ_YMIN
    from tpjb.nonlinear.results import MachineResult
    from tpjb.validation.plots.jump_map import hysteresis_figure, jump_case_figure
    from tpjb.validation.studies.transient.jump_map_runs import ramp_departure

    br = _made_up_fold_branch()
    assert [f["direction"] for f in br.folds()] == ["max"]
    # a made-up run-down: one record per revolution, half_pp from the journal extremes
    w = np.linspace(4550.0, 4050.0, 200) * 2 * np.pi / 60
    h = np.where(w > 4250 * 2 * np.pi / 60, 1.2e-4, 2.4e-4)
    rj = np.zeros((w.size, 2, 9))
    for b in range(2):
        rj[:, b, MJ_RMAX], rj[:, b, MJ_XMAX], rj[:, b, MJ_XMIN] = h, h, -h
        rj[:, b, MJ_YMAX], rj[:, b, MJ_YMIN] = h, -h
    t = np.arange(w.size) * 0.014
    r = MachineResult(t=t, speed=w, state=np.zeros((w.size, 1)), journal=np.zeros((w.size, 4)),
                      pivot_load=np.zeros((w.size, 2)), h_min=np.ones((w.size, 2)),
                      film_force=np.zeros((w.size, 4)), rev_time=t, rev_speed=w, rev_journal=rj,
                      rev_pads=np.zeros((7, w.size, 2)),
                      metadata={"bearings": ["coupling_end", "impeller_end"],
                                "pad_counts": [1, 1], "clearances_m": [4e-3 / 39.37] * 2})

    # the made-up run-down steps up between the revolutions at 4250 rpm's two sides
    d = ramp_departure(r, 0, 1.8e-4) * 60 / (2 * np.pi)
    assert 4245 < d < 4255
    assert np.isnan(ramp_departure(r, 0, 1.0))
    for path in (jump_case_figure(br, {"run-down": r}, tmp_path / "case.svg"),
                 hysteresis_figure({"run-down": r}, br, tmp_path / "loop.png")):
        assert (tmp_path / path.rsplit("/", 1)[-1]).stat().st_size > 0
    assert "<svg" in (tmp_path / "case.svg").read_text()
