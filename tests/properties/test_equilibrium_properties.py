"""Hypothesis: random valid tilting-pad geometries and loads within capacity -> the equilibrium
residual holds and the synchronous coefficients are finite and independent of the FD step."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st

from tpjb.linear import coefficients as co
from tpjb.linear import equilibrium as eqm
from tpjb.linear.bearing_model import BearingForceModel
from tpjb.nonlinear.bearing import Bearing, Lubricant, Pivot


def _bearing(n, d, length, arc, cb, mu, offset, preload, orientation, rotation):
    return Bearing("random", n, d, length, arc, cb, Lubricant(mu),
                   pivot=Pivot(kind="ball_socket", radius=0.1 * d, socket_radius=0.102 * d),
                   pivot_offset=offset, preload=preload, pad_thickness=0.15 * d,
                   orientation=orientation, rotation=rotation, cells=24)


@st.composite
def cases(draw):
    n = draw(st.integers(3, 6))
    arc = math.radians(draw(st.floats(0.55, 0.85)) * 360.0 / n)
    d = draw(st.floats(0.05, 0.3))
    # Preload from 0: zero-preload pads start concentric (parallel films, no pressure) and, with 3
    # pads loaded near one pivot, only one pad is loaded until the journal has slid along its
    # tangent (`equilibrium` docstring, `slide`).
    b = _bearing(n, d, draw(st.floats(0.3, 1.0)) * d, arc, draw(st.floats(1.0e-3, 2.0e-3)) * d / 2,
                 draw(st.floats(0.005, 0.05)), draw(st.floats(0.5, 0.6)), draw(st.floats(0.0, 0.5)),
                 draw(st.sampled_from(["LBP", "LOP"])), draw(st.sampled_from([1, -1])))
    speed = draw(st.floats(100.0, 1000.0))
    # Within capacity: Sommerfeld number between 0.2 and 5 (light to moderate loads).
    s = draw(st.floats(0.2, 5.0))
    w = eqm.reference_load(b, speed) / s
    ang = draw(st.floats(0.0, 2 * math.pi))
    return b, speed, (w * math.cos(ang), w * math.sin(ang))


# Former counterexamples, always run: (1) an upper pad floated off its pivot onto the parallel-film
# kink (load residual 1.05e-9 W, step-dependent C); (2) the same with a 6-pad bearing (K, C off by
# 1e-3); (3) a cell of a loaded pad on the edge of the cavitated set within one step (K off 1 %);
# (4), (5) an offset-pivot pad whose loaded tilt folds as the load grows (continuation stalled at
# 92 % and 99 %).
FORMER = [
    (_bearing(3, 0.25, 0.25, 1.3089969389957472, 2.44140625e-4, 0.015625, 0.5, 0.15625, "LBP", -1),
     100.0, (4074.3665431525205, 0.0)),
    (_bearing(6, 0.25, 0.25, 0.7853981633974483, 2.44140625e-4, 0.01171875, 0.5, 0.140625, "LBP",
              1), 572.0, (86050.62139138124, 0.0)),
    (_bearing(3, 0.25, 0.075, 1.1519173063162578, 2.44140625e-4, 0.03125, 0.5, 0.25, "LBP", 1),
     100.0, (12223.076315752603, 23.873226285589038)),
    (_bearing(3, 0.25, 0.25, 1.5707963267948966, 1.25e-4, 0.03125, 0.59375, 0.25, "LBP", 1),
     100.0, (124339.79929054323, 0.0)),
    (_bearing(3, 0.25, 0.25, 1.5707963267948966, 1.25e-4, 0.046875, 0.59765625, 0.4375, "LBP", 1),
     183.0, (170656.37452627058, 0.0)),
]


def _check(case):
    b, speed, load = case
    w = math.hypot(*load)
    try:
        p = co.bearing_coefficients(b, speed, load)
    except eqm.EquilibriumError as err:
        if "alone carries the load" not in str(err):
            raise
        # The documented exception (no unique, smooth equilibrium): check its premise
        # independently -- one pad's film carries everything and, being a radial force (moment
        # balance about the pivot: F_t = 0), the load is along that pad's pivot line (to 1e-8 rad: the
        # residuals are 1e-9 of the load).
        k = err.partial["pad"]
        out, _ = BearingForceModel(b).film(speed, err.partial["q"])
        assert np.count_nonzero(np.any(out[:, :3] != 0.0, axis=1)) == 1 and np.any(out[k, :3])
        phi = b.pivot_angles_rad[k]
        assert abs(load[0] * math.sin(phi) - load[1] * math.cos(phi)) <= 1e-8 * w
        return
    assert p.equilibrium.load_residual <= 1e-9 * w
    assert np.all(np.isfinite(p.full.K)) and np.all(np.isfinite(p.full.C))
    r2 = co.full_coefficients(p.equilibrium, BearingForceModel(b), rel_step=1e-5).reduce()
    # Step independence: 1e-4 vs 1e-5 agree to 1e-3 of the largest coefficient of each kind
    # (truncation ~ step^2, roundoff ~ 1e-16 / step; the cavitation kinks of the LCP film are
    # not straddled: the steps are reduced per pad below the distance to an active-set change,
    # and unloaded pads sit inside their pressureless range). Measured after the fix: < 1e-6.
    assert np.max(np.abs(r2.K - p.reduced.K)) <= 1e-3 * np.max(np.abs(p.reduced.K))
    assert np.max(np.abs(r2.C - p.reduced.C)) <= 1e-3 * np.max(np.abs(p.reduced.C))


# derandomize: the default run draws the same 25 cases every time (no flaky CI). Random
# exploration (e.g. 400 examples, --hypothesis-seed) still finds the zero-preload 3-pad
# near-pivot family of the strict xfail below (seeds 3 and 4 of 1..5 at 400 examples).
@settings(max_examples=25, deadline=None, derandomize=True)
@given(cases())
@example(FORMER[0])
@example(FORMER[1])
@example(FORMER[2])
@example(FORMER[3])
@example(FORMER[4])
def test_residual_and_step_independence(case):
    _check(case)


# Still unsolved (400 examples, seed 3): zero preload, 3 centred pads, load ~18 deg off a pivot,
# rotation -1, LBP (the family of tests/linear/test_equilibrium.py's strict xfail): after the
# journal slides along the loaded pad's tangent, a pressureless pad is wetted and Newton does not
# settle. Strict: a fix turns this into an XPASS failure, and it then belongs in FORMER.
@pytest.mark.xfail(raises=eqm.EquilibriumError, strict=True,
                   reason="zero preload, 3 pads, load near a pivot: Newton does not settle")
def test_known_unsolved_zero_preload_near_pivot():
    _check((_bearing(3, 0.25, 0.25, 1.5707963267948966, 2.44140625e-4, 0.03125, 0.5, 0.0, "LBP",
                     -1), 100.0, (2569.4777673021945, 7733.02236613746)))
