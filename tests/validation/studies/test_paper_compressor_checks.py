"""The blind checks of `paper-compressor` on made-up runs: synthetic startups (a resonance curve per
unbalance whose peak speed, gain, jumps and pivot unloading are chosen here) written as result
files and read back through the study's post-processing (`speed_response`), so each rule is
exercised from a speed response to its verdict: a rising critical must agree with the rising-critical
check and disagree with the stationary one, a stopped run must make a check "not evaluable" and
name the stop, and so on."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.integrate import (MJ_FXMAX, MJ_FXMIN, MJ_FYMAX, MJ_FYMIN, MJ_RMAX, MJ_XMAX,
                                      MJ_XMIN, MJ_YMAX, MJ_YMIN, P_MAX, P_MIN, P_UNLOADED)
from tpjb.nonlinear.results import MachineResult
from tpjb.reference.units import LBF, MIL, OZ_IN, RPM
from tpjb.validation.registry import PaperCheck
from tpjb.validation.studies.compressor import paper_compressor_checks as pc
from tpjb.validation.studies.compressor.paper_compressor_results import (
    PaperCompressorResult, SteadyBearing, SteadyOrbit, startup_curves)
from tpjb.validation.studies.compressor.paper_compressor_runs import (LinearResponse, RunOutcome,
                                                                      RunSpec)

LEVELS = tuple(u * OZ_IN for u in (5.0, 10.0, 15.0, 20.0))
LO, HI = 500 * RPM, 6930 * RPM
RATE = 300 * RPM
BEARINGS = ["coupling_end", "impeller_end"]
C = 4 * MIL
N_PADS = 5
ZETA = 0.1
STIFF = 2.0e8            # N/m: made-up dynamic load per journal motion
STATIC = 4000.0          # N: made-up static pivot load


def resonance(w, n):
    """|1 / (1 - r^2 + 2 j zeta r)|, r = w / n: unit peak gain ~1 / (2 zeta) near n."""
    r = w / n
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (2 * ZETA * r) ** 2)


def synthetic_startup(path, amount, critical, gain, lo=LO, hi=HI, stop_at=None, jump_at=None,
                      unloaded_below=None):
    """Write a MachineResult of a made-up ramp lo -> hi (one revolution per record): half
    peak-to-peak = amount * gain * resonance(speed, critical) at both bearings, dynamic load =
    STIFF times that, halved for good from `jump_at` on, cut at `stop_at`; every pivot unloaded
    during the revolutions below `unloaded_below` [rad/s]."""
    w = [lo]
    while w[-1] < hi:
        w.append(w[-1] + RATE * 2 * math.pi / w[-1])
    w = np.array(w)
    if stop_at is not None:
        w = w[w <= stop_at]
    t = (w - lo) / RATE
    h = amount * gain * resonance(w, critical)
    if jump_at is not None:
        h = np.where(w >= jump_at, 0.5 * h, h)
    n = w.size
    rj = np.zeros((n, 2, 9))
    for b in range(2):
        rj[:, b, MJ_RMAX] = h
        rj[:, b, MJ_XMIN], rj[:, b, MJ_XMAX] = -h, h
        rj[:, b, MJ_YMIN], rj[:, b, MJ_YMAX] = -h, h
        rj[:, b, MJ_FXMIN], rj[:, b, MJ_FXMAX] = -STIFF * h, STIFF * h
        rj[:, b, MJ_FYMIN], rj[:, b, MJ_FYMAX] = -STIFF * h, STIFF * h
    rp = np.zeros((7, n, 2 * N_PADS))
    rp[P_MAX] = (STATIC + STIFF * h)[:, None]
    rp[P_MIN] = np.maximum(STATIC - STIFF * h, 0.0)[:, None]
    if unloaded_below is not None:
        dur = np.diff(np.append(t, t[-1] + 2 * math.pi / w[-1]))
        rp[P_UNLOADED] = np.where(w < unloaded_below, 0.5 * dur, 0.0)[:, None]
    r = MachineResult(t=t, speed=w, state=np.zeros((n, 1)), journal=np.zeros((n, 4)),
                      pivot_load=np.zeros((n, 2 * N_PADS)), h_min=np.ones((n, 2 * N_PADS)),
                      film_force=np.zeros((n, 4)), rev_time=t, rev_speed=w, rev_journal=rj,
                      rev_pads=rp, metadata={"bearings": BEARINGS, "pad_counts": [N_PADS] * 2,
                                             "clearances_m": [C, C]})
    return r.save(path)


def startup(tmp_path, case, amount, critical, gain=1e-2, status="completed", **kw):
    lo, hi = kw.pop("lo", LO), kw.pop("hi", HI)
    path = synthetic_startup(tmp_path / f"{case}_{amount / OZ_IN:g}.npz", amount, critical, gain,
                             lo, hi, **kw)
    spec = RunSpec("startup", case, amount, "impeller", start=lo, end=hi, rate=RATE)
    reason = "" if status == "completed" else "bearing 'coupling_end' pad 3: film contact"
    return startup_curves(RunOutcome(spec, path, status, reason, False, 1.0), (lo, hi), 0.0)


def steady(case, fractions, orbit, status="completed", done=10):
    q = np.asarray(fractions, dtype=float)
    b = SteadyBearing(name="impeller_end", clearance=C, t=np.zeros(2), x=np.zeros(2),
                      y=np.zeros(2), pivot_load=np.zeros((2, q.size)),
                      pivot_angles=np.zeros(q.size), pad_edges=np.zeros((q.size, 2)),
                      half_pp=orbit, unloaded_fraction=q, peak_pivot_load=np.ones(q.size),
                      min_pivot_load=np.zeros(q.size))
    return SteadyOrbit(case, 20 * OZ_IN, 6300 * RPM, 100, done, 10, status,
                       "" if status == "completed" else "film contact", bearings=(b,))


def linear(case, per_unit_load):
    sp = np.linspace(LO, HI, 5)
    return LinearResponse(case, "impeller", sp, tuple(BEARINGS), np.ones((5, 2)) * 1e-4,
                          np.ones((5, 2)) * per_unit_load)


ROLES = {"original": "compressor_original", "reduced": "compressor_reduced",
         "alternate": "compressor_alternate"}


def study_result(startups, steady_runs=(), linear_lines=None, drops="", roles=ROLES):
    return PaperCompressorResult(
        roles=roles, levels={c: LEVELS for c in roles.values()},
        ranges={c: (LO, HI) for c in roles.values()}, startups=tuple(startups),
        steady=tuple(steady_runs), linear=linear_lines or {}, linear_1987={}, drops=drops)


def verdicts(result) -> dict:
    return {c.name: c for c in pc.evaluate(result)}


def test_every_check_has_a_verdict_numbers_and_a_reason_even_without_runs():
    out = pc.evaluate(study_result([]))
    assert [c.name for c in out] == [f.__name__ for f, _ in pc.CHECKS]
    assert len({c.name for c in out}) == len(out) == 17
    for c in out:
        assert isinstance(c, PaperCheck)
        assert c.verdict == "not evaluable" and c.reason


def test_rising_critical_agrees_with_rising_and_disagrees_with_stationary(tmp_path):
    # critical 3000 -> 3300 rpm (+10 %) with unbalance: rising; the same curves as "reduced" are
    # not nearly stationary
    crit = {u: (3000 + 100 * k) * RPM for k, u in enumerate(LEVELS)}
    runs = [startup(tmp_path, case, u, crit[u]) for case in ("compressor_original",
                                                             "compressor_reduced")
            for u in LEVELS]
    v = verdicts(study_result(runs))
    assert v["original_critical_rises"].verdict == "agrees", v["original_critical_rises"]
    assert v["reduced_critical_stationary"].verdict == "disagrees"
    n = v["original_critical_rises"].numbers
    assert n["original_5ozin_critical_rpm"] < n["original_20ozin_critical_rpm"]
    assert n["original_critical_rise_pct"] == pytest.approx(10.0, abs=0.5)


def test_stationary_critical_agrees_with_stationary_and_not_with_rising(tmp_path):
    runs = [startup(tmp_path, case, u, 3300 * RPM) for case in ("compressor_original",
                                                                "compressor_alternate")
            for u in LEVELS]
    v = verdicts(study_result(runs))
    assert v["alternate_critical_stationary"].verdict == "agrees"
    assert v["original_critical_rises"].verdict == "disagrees"
    # a critical that falls by 5 % between levels is not a rise even if the last is higher
    crit = dict(zip(LEVELS, np.array([3000, 2850, 3100, 3200]) * RPM))
    (tmp_path / "b").mkdir()
    runs = [startup(tmp_path / "b", "compressor_original", u, crit[u]) for u in LEVELS]
    assert verdicts(study_result(runs))["original_critical_rises"].verdict == "disagrees"


def test_proportional_response_is_linear_and_an_escalating_one_is_not(tmp_path):
    prop = [startup(tmp_path, "compressor_alternate", u, 3300 * RPM) for u in LEVELS]
    # gain grows 40 % from 5 to 20 oz in at the original: escalation
    gains = dict(zip(LEVELS, (1e-2, 1.05e-2, 1.3e-2, 1.4e-2)))
    esc = [startup(tmp_path, "compressor_original", u, 3300 * RPM, gains[u]) for u in LEVELS]
    v = verdicts(study_result(prop + esc))
    assert v["alternate_proportional"].verdict == "agrees"
    assert v["original_nearly_linear_low"].verdict == "agrees"      # 5 % at 10 oz in
    assert v["original_escalates_high"].verdict == "agrees"         # 30 %, 40 % at 15, 20
    assert v["original_escalates_high"].numbers["original_20ozin_response_gain_ratio"] == \
        pytest.approx(1.4, rel=1e-6)
    # the same escalating curves under the alternate's name are not proportional
    (tmp_path / "a").mkdir()
    esc_alt = [startup(tmp_path / "a", "compressor_alternate", u, 3300 * RPM, gains[u])
               for u in LEVELS]
    assert verdicts(study_result(esc_alt))["alternate_proportional"].verdict == "disagrees"


def test_reduced_escalates_less_compares_the_two_gain_growths(tmp_path):
    g_orig = dict(zip(LEVELS, (1e-2, 1e-2, 1.3e-2, 1.6e-2)))
    g_red = dict(zip(LEVELS, (1e-2, 1e-2, 1.1e-2, 1.2e-2)))
    runs = [startup(tmp_path, "compressor_original", u, 3300 * RPM, g_orig[u]) for u in LEVELS]
    runs += [startup(tmp_path, "compressor_reduced", u, 3300 * RPM, g_red[u]) for u in LEVELS]
    assert verdicts(study_result(runs))["reduced_escalates_less"].verdict == "agrees"
    swapped = study_result(runs, roles={"original": "compressor_reduced",
                                        "reduced": "compressor_original",
                                        "alternate": "compressor_alternate"})
    assert verdicts(swapped)["reduced_escalates_less"].verdict == "disagrees"


def test_a_stopped_run_makes_its_checks_not_evaluable_and_names_the_stop(tmp_path):
    runs = [startup(tmp_path, "compressor_original", u, 3300 * RPM) for u in LEVELS[:3]]
    runs.append(startup(tmp_path, "compressor_original", LEVELS[3], 3300 * RPM,
                        status="stopped", stop_at=2208 * RPM))
    v = verdicts(study_result(runs))
    c = v["original_critical_rises"]
    assert c.verdict == "not evaluable"
    stop = runs[-1].reached / RPM                 # the last revolution before 2208 rpm
    assert 2195 < stop <= 2208
    assert f"20 oz in startup stopped at {stop:.0f} rpm" in c.reason
    assert "film contact" in c.reason
    assert c.numbers["original_20ozin_stopped_at_rpm"] == pytest.approx(stop)
    # a check that needs only the lower levels is still judged
    assert v["original_nearly_linear_low"].verdict == "agrees"


def test_quick_drops_and_window_edges_make_checks_not_evaluable(tmp_path):
    ends = [startup(tmp_path, "compressor_alternate", u, 3300 * RPM, lo=2900 * RPM,
                    hi=3700 * RPM) for u in (LEVELS[0], LEVELS[-1])]
    v = verdicts(study_result(ends, drops="quick: only the smallest and largest"))
    assert v["alternate_critical_stationary"].verdict == "not evaluable"
    assert "startups at 10, 15 oz in not run (quick" in v["alternate_critical_stationary"].reason
    assert v["alternate_no_jumps"].verdict == "not evaluable"
    assert "not the case's whole startup range" in v["alternate_no_jumps"].reason
    # a critical above the window is at its edge: not located
    (tmp_path / "e").mkdir()
    edge = [startup(tmp_path / "e", "compressor_alternate", u, 5000 * RPM, lo=2900 * RPM,
                    hi=3700 * RPM) for u in LEVELS]
    c = verdicts(study_result(edge))["alternate_critical_stationary"]
    assert c.verdict == "not evaluable" and "at the edge of the analysed window" in c.reason


def test_jumps_unloading_and_peak_pivot_loads(tmp_path):
    runs = []
    for u in LEVELS:                        # original: a jump at the highest level only
        runs.append(startup(tmp_path, "compressor_original", u, 3300 * RPM,
                            jump_at=3500 * RPM if u == LEVELS[-1] else None,
                            unloaded_below=3000 * RPM))
        runs.append(startup(tmp_path, "compressor_reduced", u, 3300 * RPM, gain=0.6e-2,
                            unloaded_below=1500 * RPM))
        runs.append(startup(tmp_path, "compressor_alternate", u, 3300 * RPM, gain=0.2e-2))
    v = verdicts(study_result(runs))
    assert v["original_jump_at_highest"].verdict == "agrees", v["original_jump_at_highest"]
    n = v["original_jump_at_highest"].numbers
    assert n["original_20ozin_jumps"] == 1 and n["original_5ozin_jumps"] == 0
    assert n["original_20ozin_first_jump_rpm"] == pytest.approx(3500, abs=10)
    assert v["alternate_no_jumps"].verdict == "agrees"
    assert v["alternate_pivots_loaded"].verdict == "agrees"
    assert v["unloading_fraction_falls"].verdict == "agrees", v["unloading_fraction_falls"]
    # peak pivot load STATIC + STIFF * peak: falls, reduced / alternate > 2
    assert v["peak_pivot_load_falls"].verdict == "agrees", v["peak_pivot_load_falls"]
    p = v["peak_pivot_load_falls"].numbers
    expected = (STATIC + STIFF * LEVELS[-1] * 0.6e-2 / (2 * ZETA * math.sqrt(1 - ZETA**2))) / LBF
    assert p["reduced_20ozin_peak_pivot_load_lbf"] == pytest.approx(expected, rel=1e-3)
    # pivots unloaded over the alternate's whole range: not loaded almost everywhere
    (tmp_path / "u").mkdir()
    runs_alt = [startup(tmp_path / "u", "compressor_alternate", u, 3300 * RPM,
                        unloaded_below=1000 * RPM) for u in LEVELS]
    c = verdicts(study_result(runs_alt))["alternate_pivots_loaded"]
    assert c.verdict == "disagrees"
    assert c.numbers["alternate_5ozin_unloaded_range_pct"] == pytest.approx(
        100 * 500 / 6430, abs=0.5)


def test_high_peak_loads_are_judged_against_the_linear_line(tmp_path):
    u = LEVELS[-1]
    run = startup(tmp_path, "compressor_original", u, 3300 * RPM)
    peak = run.bearing("impeller_end").peak_dynamic_load
    for per_unit, verdict in ((peak / u / 1.5, "agrees"), (peak / u / 1.05, "disagrees")):
        lines = {"compressor_original": linear("compressor_original", per_unit)}
        c = verdicts(study_result([run], linear_lines=lines))["original_high_peak_loads"]
        assert c.verdict == verdict, c


def test_steady_checks():
    runs = [steady("compressor_original", [0.1, 0.2, 0.1, 0.05, 0.3], 2.0 * MIL),
            steady("compressor_reduced", [0, 0, 0, 0, 0], 1.0 * MIL),
            steady("compressor_alternate", [0, 0, 0, 0, 0], 0.5 * MIL)]
    v = verdicts(study_result([], runs))
    for name in ("original_steady_pivots_separate_briefly", "reduced_steady_pivots_in_contact",
                 "reduced_steady_orbit_about_half", "alternate_steady_pivots_in_contact"):
        assert v[name].verdict == "agrees", v[name]
    assert v["reduced_steady_orbit_about_half"].numbers[
        "reduced_over_original_orbit_ratio"] == pytest.approx(0.5)
    runs = [steady("compressor_original", [0.1, 0.0, 0.1, 0.6, 0.3], 2.0 * MIL),
            steady("compressor_reduced", [0, 0.01, 0, 0, 0], 1.8 * MIL),
            steady("compressor_alternate", [0, 0, 0, 0, 0], 0.5 * MIL, status="stopped", done=3)]
    v = verdicts(study_result([], runs))
    for name in ("original_steady_pivots_separate_briefly", "reduced_steady_pivots_in_contact",
                 "reduced_steady_orbit_about_half"):
        assert v[name].verdict == "disagrees", v[name]
    c = v["alternate_steady_pivots_in_contact"]
    assert c.verdict == "not evaluable" and "stopped after 3 of 100 revolutions" in c.reason


@pytest.fixture(scope="module")
def folded_branch(hardening_duffing_branch):
    """A real branch with two folds (the Duffing reference, hardening, continued in frequency):
    one fold where the parameter is a local maximum along the branch (a run-up jumps there), one
    where it is a minimum (a run-down jumps there)."""
    from tpjb.nonlinear.branch_results import BranchResult

    _, c = hardening_duffing_branch
    return BranchResult.from_continuation(c, {"parameter": "frequency"})


def test_jumps_come_from_the_folds_of_a_branch_where_one_exists(tmp_path, folded_branch):
    # ramps without a jump at every level; a branch at the original's highest level with one
    # "max" fold: the check counts that fold (from the branch), the other levels from the ramps
    runs = [startup(tmp_path, "compressor_original", u, 3300 * RPM) for u in LEVELS]
    directions = sorted(f["direction"] for f in folded_branch.folds())
    assert directions == ["max", "min"]
    without = verdicts(study_result(runs))["original_jump_at_highest"]
    assert without.verdict == "disagrees"
    assert without.numbers["original_20ozin_jumps_from_branch"] == 0.0
    r = study_result(runs)
    r = PaperCompressorResult(**{**r.__dict__, "branches": {("compressor_original", LEVELS[-1]):
                                                             folded_branch}})
    c = verdicts(r)["original_jump_at_highest"]
    assert c.verdict == "agrees", c
    assert c.numbers["original_20ozin_jumps"] == 1.0
    assert c.numbers["original_20ozin_jumps_from_branch"] == 1.0
    assert c.numbers["original_5ozin_jumps_from_branch"] == 0.0
    fold_max = next(f["p"] for f in folded_branch.folds() if f["direction"] == "max")
    assert c.numbers["original_20ozin_first_jump_rpm"] == pytest.approx(fold_max / RPM)


def test_find_branch_matches_the_identity(tmp_path, folded_branch):
    from dataclasses import replace as dreplace

    from tpjb.validation.pipeline.branch_lookup import find_branch, finished_branches

    ident = {"case": "compressor_original", "parameter": "speed", "start": LO, "end": HI,
             "unbalance_kg_m": LEVELS[-1], "station": 7, "cavitation_pressure_pa": None}

    def write(name, **changes):
        b = dreplace(folded_branch, metadata={**folded_branch.metadata,
                                              "identity": {**ident, **changes}})
        b.save(tmp_path / name)

    write("other_unbalance.npz", unbalance_kg_m=LEVELS[0])
    write("what_if.npz", cavitation_pressure_pa=-1e5)
    write("model_option.npz", changes=[{"kind": "model", "key": "film", "value": "literal"}])
    write("short_range.npz", end=0.5 * HI)
    assert find_branch(finished_branches(tmp_path), "compressor_original", LEVELS[-1], 7, LO, HI) is None
    write("match.npz", case="/somewhere/compressor_original.toml")
    (tmp_path / "junk.npz").write_bytes(b"not a result")
    found = find_branch(finished_branches(tmp_path), "compressor_original", LEVELS[-1], 7, LO, HI)
    assert found is not None and found.metadata["identity"]["end"] == HI
    assert find_branch(finished_branches(tmp_path), "compressor_original", LEVELS[-1], 8, LO, HI) is None
    assert find_branch(finished_branches(None), "compressor_original", LEVELS[-1], 7, LO, HI) is None
