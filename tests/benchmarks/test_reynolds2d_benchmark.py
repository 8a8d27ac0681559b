"""Benchmark: the 2-D Reynolds reference on one pad of the Table-1 bearing, cavitation active.

Table 1 (Armentrout 2022): 4 pads LBP, D = 5 in, L = 4 in, arc 75 deg, C_b = 4 mil, preload 0.2,
offset 0.5, mu = 3.0e-6 reyn, 3600 rpm. Pad 0 (pivot at -45 deg, a loaded pad under a downward
load); journal 2.1 mil towards the pivot with a small downward velocity, pad tilted 1e-5 rad:
a representative loaded state with a cavitated zone near the trailing edge.

The 64 x 16 grid gives ~1 % force accuracy: its F_r is within 1 % of the Richardson-extrapolated
value from 128 x 32 and 256 x 64 (checked in the benchmark itself; measured 0.9 %). Run with
`pytest tests/benchmarks --benchmark-only`.
"""

from __future__ import annotations

import math

import pytest

from tpjb.nonlinear.bearing import Bearing, Lubricant
from tpjb.reference import reynolds2d as r2
from tpjb.reference.units import INCH as IN, MIL, REYN

OMEGA = 3600.0 * 2.0 * math.pi / 60.0     # rad/s

BEARING = Bearing(name="Table 1", n_pads=4, diameter=5.0 * IN, length=4.0 * IN,
                  pad_arc=math.radians(75.0), set_clearance=4.0 * MIL, preload=0.2,
                  pivot_offset=0.5, lubricant=Lubricant(viscosity=3.0e-6 * REYN), orientation="LBP")
STATE = dict(x=1.5 * MIL, y=-1.5 * MIL, delta=1.0e-5, vy=-1.0e-3)


def _solve(n_theta, n_z):
    return r2.solve_bearing_pad(BEARING, 0, omega=OMEGA, n_theta=n_theta, n_z=n_z, **STATE)


def test_reynolds2d_one_pad_1pct_grid(benchmark):
    res = benchmark(_solve, 64, 16)
    assert res.n_cavitated > 0
    # accuracy of this grid: against Richardson (second order) from the two finer grids
    f2, f3 = _solve(128, 32).f_radial, _solve(256, 64).f_radial
    f_ref = f3 + (f3 - f2) / 3.0
    assert abs(res.f_radial / f_ref - 1.0) < 1.0e-2


@pytest.mark.parametrize("n_theta", [16, 32, 64, 128])
def test_reynolds2d_one_pad_scaling(benchmark, n_theta):
    # Same pad at n_theta circumferential cells (the 1-D film benchmark's N) and n_theta/4 axial
    # cells over the length, for the 1-D/2-D cost ratio.
    res = benchmark(_solve, n_theta, max(2, n_theta // 4))
    assert res.n_cavitated > 0
