"""Shared set-ups of the transient tests: a fast Table-1-like bearing-only system and its start,
and the film kernel's comparison with its NumPy oracle (test_film, test_film_inlet)."""

import math

import numpy as np
import pytest

from tpjb.nonlinear import film
from tpjb.nonlinear import film_numpy as fn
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


# Oracle tolerance: kernel and oracle solve the same discrete equations by different routes
# (Thomas/Sherman-Morrison vs dense LU, block active set vs Murty pivoting); their difference is
# rounding amplified by the condition number of the cell system (~1e3-1e4 at these N), so 1e-12
# relative to the largest pressure / force leaves a factor ~10 over the observed ~1e-15.
FILM_ORACLE_RTOL = 1e-12


def _assert_film_matches_oracle(b: Bearing, speed, journal, pads=None):
    """Every pad of `film.FilmModel(b).evaluate(speed, journal, pads)` equals
    `film_numpy.pad_film_numpy`: pressures and forces to FILM_ORACLE_RTOL of their largest value,
    the cavitated cells exactly, the moment to FILM_ORACLE_RTOL of (R + t_p) |F|, h_min to 1e-14."""
    res = film.FilmModel(b).evaluate(speed, journal, pads)
    for k in range(b.n_pads):
        pad = (0.0, 0.0, 0.0, 0.0) if pads is None else pads[k]
        o = fn.pad_film_numpy(b, k, b.cells, speed, journal, pad)
        pscale = np.max(np.abs(o["pressure"]))
        assert pscale > 0
        assert np.max(np.abs(res.pressure[k] - o["pressure"])) <= FILM_ORACLE_RTOL * pscale
        np.testing.assert_array_equal(res.cavitated[k], o["active"])
        mine = np.array([res.radial_force[k], res.tangential_force[k], res.journal_fx[k],
                         res.journal_fy[k]])
        theirs = np.array([o["Fr"], o["Ft"], o["Fx"], o["Fy"]])
        assert np.max(np.abs(mine - theirs)) <= FILM_ORACLE_RTOL * np.max(np.abs(theirs))
        assert res.moment[k] == pytest.approx(o["M"], rel=FILM_ORACLE_RTOL, abs=FILM_ORACLE_RTOL * abs(
            (b.radius + b.pad_thickness) * np.max(np.abs(theirs))))
        assert res.h_min[k] == pytest.approx(o["hmin"], rel=1e-14)


@pytest.fixture
def film_matches_oracle():
    """Function: film_matches_oracle(bearing, speed, journal, pads=None) asserts the film kernel
    equals the NumPy oracle pad by pad (`_assert_film_matches_oracle`)."""
    return _assert_film_matches_oracle
