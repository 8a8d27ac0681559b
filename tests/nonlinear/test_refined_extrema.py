"""The refined per-revolution extrema of the fast path's machine runs
(`step_stats.parabola_extremum`, `step_stats` docstring "Refined extrema"): the vertex of the
parabola through three step-end samples against closed forms."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.step_stats import parabola_extremum


def test_the_vertex_of_a_sampled_parabola_is_exact():
    """Three samples of v = 2 - 3 (t - 0.37)^2 at unequal spacing: the vertex value 2 (maximum)
    and, mirrored, -2 (minimum), to roundoff."""
    f = lambda t: 2.0 - 3.0 * (t - 0.37) ** 2                      # noqa: E731
    ts = (0.0, 0.3, 0.71)
    v = [f(t) for t in ts]
    assert parabola_extremum(ts[0], v[0], ts[1], v[1], ts[2], v[2], 1.0) == pytest.approx(
        2.0, abs=1e-14)
    assert parabola_extremum(ts[0], -v[0], ts[1], -v[1], ts[2], -v[2], -1.0) == pytest.approx(
        -2.0, abs=1e-14)


def test_no_refinement_where_the_middle_sample_is_not_a_strict_extremum():
    """Monotone samples, a flat top (v0 = v1) and a minimum asked for as a maximum return the
    middle sample unchanged."""
    assert parabola_extremum(0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 1.0) == 2.0
    assert parabola_extremum(0.0, 2.0, 1.0, 2.0, 2.0, 1.0, 1.0) == 2.0
    assert parabola_extremum(0.0, 1.0, 1.0, 0.0, 2.0, 1.0, 1.0) == 0.0


@pytest.mark.parametrize("n_per_rev", [25, 50])
def test_refined_maximum_of_a_whirl_meets_the_interpolation_bound(n_per_rev):
    """cos(theta) sampled every d = 2 pi / N with random phase. The quadratic interpolant's error
    is |f - p| <= max|f'''| / 6 |(t - t0)(t - t1)(t - t2)| <= d^3 / (9 sqrt 3) on [t0, t2] for
    equal spacing (|f'''| <= 1), so the refined maximum is within d^3 / (9 sqrt 3) of the true 1
    (d = 0.25 at N = 25: 1.0e-3), where the largest sample alone may miss by 1 - cos(d / 2)
    (7.9e-3). Checked over 200 phases; the error also falls at least eightfold from N to 2 N
    (the bound's d^3; the vertex's own error is O(d^4))."""
    rng = np.random.default_rng(3)
    d = 2.0 * math.pi / n_per_rev
    bound = d ** 3 / (9.0 * math.sqrt(3.0))
    worst, worst_half = 0.0, 0.0
    for phase in rng.uniform(0.0, 2.0 * math.pi, 200):
        for step, acc in ((d, "n"), (d / 2, "2n")):
            k = int(round(phase / step))
            t0, t1, t2 = (k - 1) * step, k * step, (k + 1) * step   # t1 nearest the peak
            v = [math.cos(t - phase) for t in (t0, t1, t2)]
            e = abs(parabola_extremum(t0, v[0], t1, v[1], t2, v[2], 1.0) - 1.0)
            if acc == "n":
                worst = max(worst, e)
            else:
                worst_half = max(worst_half, e)
    assert worst <= bound, (worst, bound)
    assert worst_half <= worst / 8.0, (worst, worst_half)
