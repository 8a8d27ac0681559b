"""The leading-edge inlet pressure through the transient and the linear model.

* The bearing-only right-hand side with an inlet equals an independent NumPy assembly (the film
  oracle forms p_in itself), both rotations; p_in is formed at the evaluation's speed (the ram part).
* The recorded inputs carry the inlet only when it is set (result files without one unchanged).
* Statics: an unloaded pad of a zero-preload bearing has, with p_in > 0, a unique loaded tilt
  (Newton converges to the same state from different starts) where it had none.
* K and C of the linear model (central differences of the generalised forces) equal the blocks of
  the transient's Jacobian (central differences of the right-hand side: d(accelerations)/d(state)),
  with the inlet on -- two independent routes through the same film and pivot laws.
* The pressureless range of a pad fed at p_in (`BearingForceModel.dry_tilt` with the speed):
  just inside it the discrete film carries nothing, just outside it carries pressure.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tpjb.linear.bearing_model import BearingForceModel
from tpjb.linear.equilibrium import solve_equilibrium
from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing, Inlet, Lubricant, Pivot
from tpjb.nonlinear.pad import pad_inertia
from tpjb.nonlinear.system import BearingSystem, _bearing_dict
from tpjb.reference.units import INCH, LBF, PSI, RPM

C = 0.004 * INCH
SPEED = 3600 * RPM
INLET = Inlet(supply_pressure=10 * PSI, ram_fraction=0.1)


def unloaded(**kw) -> Bearing:
    """Table-1 geometry (Armentrout 2022 Table 1) with zero preload and LBP: under a downward load
    the two upper pads carry no pressure without an inlet."""
    args = dict(name="t1", n_pads=4, diameter=5 * INCH, length=4 * INCH, pad_arc=math.radians(75),
                set_clearance=C, lubricant=Lubricant(viscosity=0.0207, density=860.0),
                preload=0.0, pad_thickness=0.75 * INCH, cells=24,
                pivot=Pivot(kind="ball_socket", radius=0.5 * INCH, socket_radius=0.51 * INCH),
                inlet=INLET)
    args.update(kw)
    return Bearing(**args)


W = (0.0, -1000 * LBF)


@pytest.mark.parametrize("rotation", [1, -1])
def test_rhs_with_inlet_matches_numpy_assembly(rotation, reference_bearing_rhs):
    system = BearingSystem(unloaded(rotation=rotation), 450.0, W, SPEED)
    rng = np.random.default_rng(4)
    y = np.zeros(system.layout.size)
    y[:4] = [0.1 * C, -0.3 * C, 0.02, -0.01]
    pads = system.layout.pads(y)
    pads[:, 0] = rng.uniform(0.0, 0.05, 4) * C
    pads[:, 1] = rng.uniform(-0.2, 0.2, 4) * C / system.block.film.arm
    pads[:, 3] = rng.uniform(-0.05, 0.05, 4)
    dy, ref = system.rhs(0.0, y), reference_bearing_rhs(system, 0.0, y)
    # the same discrete equations by two routes: ~1e-9 of each component's scale (test_system)
    assert np.allclose(dy, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    # and the inlet does act: without it the film forces differ
    plain = BearingSystem(unloaded(rotation=rotation, inlet=Inlet()), 450.0, W, SPEED)
    assert np.max(np.abs(plain.rhs(0.0, y) - dy)) > 1e-3 * np.abs(dy).max()


def test_inlet_recorded_only_when_set():
    assert "inlet" not in _bearing_dict(unloaded(inlet=Inlet()))
    d = _bearing_dict(unloaded())
    assert d["inlet"] == {"supply_pressure": 10 * PSI, "ram_fraction": 0.1}


def test_unloaded_pads_get_a_unique_loaded_tilt():
    b = unloaded()
    dry = solve_equilibrium(dataclasses.replace(b, inlet=Inlet()), SPEED, W)
    assert np.all(dry.film_load[[1, 2]] == 0.0)            # upper pads pressureless without it
    eq = solve_equilibrium(b, SPEED, W)
    assert np.all(eq.film_load > 0.0)
    # Newton from another start (journal lower, pads untilted) ends in the same state
    start = np.zeros(eq.q.size)
    start[:2] = [0.0, -0.5 * C]
    again = solve_equilibrium(b, SPEED, W, start=start)
    scale = np.where([n.startswith("delta") for n in eq.dof_names], C / (b.radius + b.pad_thickness), C)
    assert np.max(np.abs(again.q - eq.q) / scale) < 1e-6
    # each upper pad is tilted with its leading edge away from the journal (ccw, rotation +1)
    assert np.all(eq.delta[[1, 2]] * b.rotation > dry.delta[[1, 2]] * b.rotation)


@pytest.mark.parametrize("rotation", [1, -1])
def test_kc_equal_the_transient_jacobian_blocks_with_the_inlet(rotation):
    b = unloaded(rotation=rotation)
    eq = solve_equilibrium(b, SPEED, W)
    sysm = BearingForceModel(b)
    K, Cm = sysm.derivative_matrices(SPEED, eq.q)
    system = BearingSystem(b, 450.0, W, SPEED, pad_gravity=0.0)
    y = np.zeros(system.layout.size)
    y[:2] = eq.journal
    pads = system.layout.pads(y)
    pads[:, 0], pads[:, 1] = eq.xi, eq.delta
    J = system.jacobian(0.0, y)
    pad = pad_inertia(b)
    # q = (x, y, xi_0, delta_0, ...) in the linear model; in the state vector positions are
    # (x, y | xi_k, delta_k), rates (vx, vy | xidot_k, deltadot_k). Acceleration rows are
    # -K/m, -C/m with m the journal mass, the pad mass or its inertia about the contact.
    pos = [0, 1] + [system.layout.pad(k, w) for k in range(4) for w in ("xi", "delta")]
    vel = [2, 3] + [system.layout.pad(k, w) for k in range(4) for w in ("xidot", "deltadot")]
    mass = np.array([450.0, 450.0] + [pad.mass, pad.inertia_eff] * 4)
    JK = -J[np.ix_(vel, pos)] * mass[:, None]
    JC = -J[np.ix_(vel, vel)] * mass[:, None]
    # Both are central differences of the same film at relative steps 1e-4 (linear) and 1e-7
    # (transient) of the natural scales: truncation O(1e-8) relative, rounding of the 1e-7 step
    # ~1e-9; the cavitation boundary moving within a step is the largest term (~1e-6 of the
    # column where a cell flips, `bearing_model`), so columns agree to 1e-5 of their scale.
    for A, B in ((K, JK), (Cm, JC)):
        for j in range(A.shape[1]):
            s = np.abs(A[:, j]).max()
            assert np.max(np.abs(A[:, j] - B[:, j])) <= 1e-5 * s, j
    # the upper pads now have tilt stiffness (a nonzero diagonal of their own tilt rows)
    for k in (1, 2):
        i = sysm.delta_index[k]
        assert K[i, i] > 0.0


def test_dry_range_of_an_inlet_fed_pad_ends_where_its_leading_cell_wets():
    # A small p_in (1.45 psi) on a strongly diverging pad: the discrete film is dry up to
    # dry_tilt(speed), which the inlet moves away from the geometric bound of the film without it.
    b = unloaded(inlet=Inlet(supply_pressure=1e4), cells=40)
    sysm = BearingForceModel(b)
    q = np.zeros(sysm.n_dof)
    q[1] = -0.5 * C                                  # journal down: upper pads' films diverge
    k = 1
    edge = sysm.dry_tilt(q, k, SPEED)
    geometric = BearingForceModel(dataclasses.replace(b, inlet=Inlet())).dry_tilt(q, k)
    s = b.rotation
    assert s * edge < s * geometric                  # the inlet shrinks the pressureless range
    step = 1e-6 * C / sysm.arm
    for delta, wet in ((edge - s * step, False), (edge + s * step, True)):
        qq = q.copy()
        qq[sysm.delta_index[k]] = delta
        out, status = sysm.film(SPEED, qq)
        assert status == film.STATUS_OK
        assert (out[k, film.OUT_FR] > 0.0) == wet
    with pytest.raises(Exception, match="speed"):
        sysm.dry_tilt(q, k)                          # an inlet needs the speed
