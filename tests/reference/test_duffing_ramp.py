"""Slow frequency ramps of the Duffing reference through its folds (scipy's solve_ivp, no
continuation): their jumps converge to the folds of the continuation as the rate goes to zero,
along the slow-passage law jump(r) = fold + c r^(2/3) + O(r) that `jump_map_runs.fold_from_ramps`
extrapolates. This is the check of the extrapolation rule the study `jump-map` applies to the
machine's ramps, on a system whose folds are known independently."""

from __future__ import annotations

import numpy as np
import pytest

from tpjb.reference.duffing import Duffing, ramp_amplitudes, steady_state
from tpjb.validation.studies.transient.jump_map_runs import fold_from_ramps

# a hardening oscillator with a bistable band of about 3 % (folds near w = 1.13 and 1.16)
D = Duffing(0.05, 0.1, 0.25)
RATES = (4e-4, 2e-4, 1e-4)           # frequency per unit time: 4e-4 crosses the band in ~12 cycles


@pytest.fixture(scope="module")
def folds(hardening_duffing_branch):
    d, c = hardening_duffing_branch
    assert d == D
    return sorted(pt.p for pt in c.points if pt.kind == "fold")


def _jump(w0, w1, rate):
    """Frequency of the ramp's jump: the middle of the cycle pair with the largest change of the
    cycle's peak |x| (the jump is the steepest change of the response)."""
    x0, _ = steady_state(D, w0, D.linear_state(w0))
    w, peaks = ramp_amplitudes(D, w0, w1, rate, x0, rtol=1e-8, atol=1e-10)
    i = int(np.argmax(np.abs(np.diff(peaks))))
    return 0.5 * (w[i] + w[i + 1])


@pytest.mark.parametrize("way", ["up", "down"])
def test_ramp_jumps_converge_to_the_folds(folds, way):
    lower, upper = folds
    fold = upper if way == "up" else lower
    w0, w1 = (lower - 0.1, upper + 0.1) if way == "up" else (upper + 0.1, lower - 0.1)
    jumps = np.array([_jump(w0, w1, r) for r in RATES])
    lag = jumps - fold
    # a run-up jumps above the upper fold, a run-down below the lower one, later when faster
    assert np.all(lag * (1 if way == "up" else -1) > 0)
    assert np.all(np.abs(np.diff(lag)) > 0) and np.all(np.abs(lag[1:]) < np.abs(lag[:-1]))
    est, err = fold_from_ramps(RATES, jumps)
    # the estimate's error is the O(r) remainder the two slowest ramps leave; the change of the
    # estimate from the faster pair bounds it (that remainder halves with the rate, so the faster
    # pair's one is twice the size), and the bar for the machine is 1 % of the fold
    assert abs(est - fold) <= err
    assert abs(est - fold) <= 0.01 * fold
    # the linear law the study used before leaves a larger error from the same two ramps
    linear = 2.0 * jumps[-1] - jumps[-2]
    assert abs(est - fold) < abs(linear - fold)


def test_fold_from_ramps_is_exact_on_the_law():
    r = np.array([0.4, 0.2, 0.1])
    j = 3.0 + 0.7 * r ** (2.0 / 3.0)
    est, err = fold_from_ramps(r, j)
    assert est == pytest.approx(3.0, abs=1e-12) and err == pytest.approx(0.0, abs=1e-12)
    assert np.isnan(fold_from_ramps([0.1], [3.0])[0])
