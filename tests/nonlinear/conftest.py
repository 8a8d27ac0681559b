"""Shared set-ups of the transient tests: a fast Table-1-like bearing-only system and its start."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.bearing import Bearing, Lubricant, Pivot
from tpjb.nonlinear.system import BearingSystem
from tpjb.reference.units import INCH

C = 0.004 * INCH


def _small_system(rotating=6000.0):
    """Table-1-like bearing with 12 cells per pad (fast), 450 kg journal, 1000 lbf down."""
    b = Bearing(name="t1", n_pads=4, diameter=5 * INCH, length=4 * INCH, pad_arc=math.radians(75),
                set_clearance=C, lubricant=Lubricant(viscosity=0.0207), preload=0.2,
                pad_thickness=0.75 * INCH, cells=12,
                pivot=Pivot(kind="ball_socket", radius=0.5 * INCH, socket_radius=0.51 * INCH))
    return BearingSystem(b, 450.0, (0.0, -4448.0), 377.0, rotating)


def _start_state(system):
    """Journal 0.25 C below centre, bottom pads pressed onto their pivots."""
    y = np.zeros(system.layout.size)
    y[1] = -0.25 * C
    system.layout.pads(y)[:, 0] = [1e-5, 2e-6, 2e-6, 1e-5]
    return y


@pytest.fixture
def small_system():
    """Factory: small_system(rotating_load_N=6000.0) -> BearingSystem."""
    return _small_system


@pytest.fixture
def start_state():
    """Function: start_state(system) -> initial state vector."""
    return _start_state


def _random_machine_state(layout, seed, pads_positive=False):
    """A random small machine state: modal coordinates/velocities, support motions, pad states
    (radial, tilt and their rates, at realistic scales; made positive with pads_positive)."""
    m, ns = layout.n_modes, layout.n_support
    rng = np.random.default_rng(seed)
    y = np.zeros(layout.size)
    y[:m] = rng.normal(size=m) * 1e-5
    y[m:2 * m] = rng.normal(size=m) * 1e-3
    y[2 * m:2 * m + ns] = rng.normal(size=ns) * 1e-7
    y[2 * m + ns:2 * m + 2 * ns] = rng.normal(size=ns) * 1e-5
    for off, n in zip(layout.pad_offsets, layout.pad_counts):
        r = rng.normal(size=(n, 4))
        y[off:off + 4 * n].reshape(n, 4)[:] = (np.abs(r) if pads_positive else r) * [
            2e-6, 5e-5, 1e-4, 1e-3]
    return y


@pytest.fixture
def random_machine_state():
    """Function: random_machine_state(layout, seed, pads_positive=False) -> state vector."""
    return _random_machine_state
