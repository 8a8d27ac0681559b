"""Bearing block and bearing-only right-hand side vs an independent NumPy assembly (film oracle,
pivot and pad references), the block-structured Jacobian vs central differences, and bad input."""

import math

import numpy as np
import pytest

from tpjb.nonlinear.bearing import Bearing, Lubricant, Pivot
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.pivot import pivot_force_reference, pivot_parameters
from tpjb.nonlinear.system import (BearingSystem, bearing_jacobian, bearing_time_derivative)
from tpjb.reference.units import INCH

C = 0.004 * INCH


def table1(**kw):
    args = dict(name="t1", n_pads=4, diameter=5 * INCH, length=4 * INCH, pad_arc=math.radians(75),
                set_clearance=C, lubricant=Lubricant(viscosity=0.0207), preload=0.2,
                pad_thickness=0.75 * INCH, cells=16,
                pivot=Pivot(kind="ball_socket", radius=0.5 * INCH, socket_radius=0.51 * INCH))
    args.update(kw)
    return Bearing(**args)


def a_state(system, rng):
    """A state with the journal off-centre and pads displaced/tilted, some pivots separated."""
    y = np.zeros(system.layout.size)
    y[:4] = [0.1 * C, -0.3 * C, 0.02, -0.01]
    pads = system.layout.pads(y)
    pads[:, 0] = rng.uniform(-0.05, 0.1, pads.shape[0]) * C
    pads[:, 1] = rng.uniform(-0.2, 0.2, pads.shape[0]) * C / system.block.film.arm
    pads[:, 2] = rng.uniform(-0.01, 0.01, pads.shape[0])
    pads[:, 3] = rng.uniform(-0.1, 0.1, pads.shape[0])
    return y


@pytest.mark.parametrize("rotation", [1, -1])
def test_rhs_matches_numpy_assembly(rotation, reference_bearing_rhs):
    system = BearingSystem(table1(rotation=rotation), 450.0, (0.0, -4448.0), 377.0, 8000.0, 0.3)
    rng = np.random.default_rng(1)
    for _ in range(3):
        y = a_state(system, rng)
        t = rng.uniform(0, 0.02)
        dy = system.rhs(t, y)
        ref = reference_bearing_rhs(system, t, y)
        # same discrete equations solved two ways (Thomas + active set vs dense + Murty pivoting):
        # agreement to ~1e-9 of each component's scale (roundoff of a 16-cell LCP, 1e3 headroom)
        assert np.allclose(dy, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_pivot_loads_are_hertz_with_exact_separation():
    system = BearingSystem(table1(), 450.0, (0.0, -4448.0), 377.0)
    y = np.zeros(system.layout.size)
    pads = system.layout.pads(y)
    pads[:, 0] = [2e-6, -1e-6, 0.0, 5e-6]
    fs = system.film_state(0.0, y)
    law, coeff = pivot_parameters(system.bearing.pivot)
    ref = pivot_force_reference(pads[:, 0], law, coeff)
    assert np.allclose(fs["pivot_load"], ref, rtol=1e-14)
    assert fs["pivot_load"][1] == 0.0 and fs["pivot_load"][2] == 0.0   # exactly unloaded


def test_block_jacobian_matches_central_differences():
    system = BearingSystem(table1(), 450.0, (0.0, -4448.0), 377.0, 4000.0)
    y = a_state(system, np.random.default_rng(2))
    ny = y.size
    jac, f0 = np.zeros((ny, ny)), np.zeros(ny)
    st = bearing_jacobian(0.01, y, jac, f0, *system.kernel_args(),
                          (np.zeros(ny), np.zeros(ny), np.zeros((3, 4))))
    assert st == 0
    # the base evaluation is f(t, y) itself: equal up to roundoff (the film solve warm-starts
    # from the previous active set, which can only change the order of the same operations)
    assert np.allclose(f0, system.rhs(0.01, y), rtol=1e-12, atol=0.0)
    ref = system.jacobian(0.01, y)
    # forward (h ~ 1.5e-8 relative) vs central differences: agreement ~1e-6 of the column scale
    # (truncation error of the forward difference), checked at 1e-4
    for j in range(ny):
        s = max(np.abs(ref[:, j]).max(), 1e-30)
        assert np.max(np.abs(jac[:, j] - ref[:, j])) <= 1e-4 * s, j


def test_time_derivative_is_the_rotating_load_rate():
    system = BearingSystem(table1(), 450.0, (0.0, -4448.0), 377.0, 8000.0, 0.7)
    y = a_state(system, np.random.default_rng(3))
    d = np.zeros(y.size)
    t, h = 0.003, 1e-7
    bearing_time_derivative(t, y, system.sp, system.block.bp, d)
    fd = (system.rhs(t + h, y) - system.rhs(t - h, y)) / (2 * h)
    # central difference, O(h^2 Omega^2) ~ 1e-9 relative; the film does not depend on t
    assert np.allclose(d, fd, rtol=1e-6, atol=1e-6 * np.abs(d).max())


def test_contact_gives_nan_and_status():
    system = BearingSystem(table1(), 450.0, (0.0, -4448.0), 377.0)
    y = np.zeros(system.layout.size)
    y[1] = -2.0 * C   # journal through the bottom pads
    dy = np.zeros_like(y)
    assert system.rhs_into(0.0, y, dy) == 1
    assert np.all(np.isnan(dy))


@pytest.mark.parametrize("kw, field", [({"journal_mass": -1.0}, "journal_mass"),
                                       ({"speed": 0.0}, "speed"),
                                       ({"static_load": (1.0,)}, "static_load"),
                                       ({"rotating_load": -5.0}, "rotating_load")])
def test_bad_input(kw, field):
    args = dict(bearing=table1(), journal_mass=450.0, static_load=(0.0, -1.0), speed=377.0)
    args.update(kw)
    with pytest.raises(InputError) as e:
        BearingSystem(**args)
    assert e.value.field == field


# ---- machine system ---------------------------------------------------------------------------
def _machine_case():
    from tpjb.reference import cases

    return cases.load("compressor_original").machine


def test_speed_ramp_angle_is_the_integral_of_speed():
    from scipy.integrate import quad

    from tpjb.nonlinear.machine_system import speed_at

    mp = np.array([50.0, 400.0, 700.0, 1.0, 9.81])
    for t in (0.5, 1.625, 3.0):
        w, wdot, ang = speed_at(t, mp)
        ref, _ = quad(lambda s: speed_at(s, mp)[0], 0.0, t, points=[1.625], epsabs=1e-12)
        # piecewise-linear speed, adaptive quadrature exact to ~1e-12
        assert ang == pytest.approx(ref, rel=1e-10)
    assert speed_at(1.0, mp)[:2] == (450.0, 400.0) and speed_at(2.0, mp)[:2] == (700.0, 0.0)


def test_machine_rhs_matches_python_assembly(random_machine_state):
    """Modal accelerations, support accelerations and pad derivatives of `machine_rhs` against an
    assembly from FilmModel.evaluate, rotor.unbalance_force and the support matrices (NumPy)."""
    from tpjb.nonlinear.film import FilmModel
    from tpjb.nonlinear.machine_system import MachineSystem, speed_at
    from tpjb.nonlinear.rotor import Unbalance, unbalance_force
    from tpjb.nonlinear.supports import assemble_supports

    mach = _machine_case()
    unb = (Unbalance(mach.stations["impeller"], 1e-3, 0.4),)
    ms = MachineSystem(mach, (300.0, 600.0, 150.0), unbalances=unb, cells=12, cutoff=1800.0)
    lay = ms.layout
    m, ns = lay.n_modes, lay.n_support
    y = random_machine_state(lay, 5)
    t = 0.7
    dy = ms.rhs(t, y)
    w, wdot, ang = speed_at(t, ms.mp)
    Phi = ms.modal.shapes
    eta, etad = y[:m], y[m:2 * m]
    q, qd = y[2 * m:2 * m + ns], y[2 * m + ns:2 * m + 2 * ns]
    f_phys = unbalance_force(unb, mach.rotor.n_stations, w, ang, wdot)
    fm = (ms.modal.gravity + Phi.T @ f_phys - ms.modal.frequencies**2 * eta
          - 2 * ms.modal.damping * ms.modal.frequencies * etad - w * ms.modal.gyroscopic @ etad)
    sup = assemble_supports(mach)
    sl = slice(sup.layout.n_rotor, sup.layout.n_dof)
    fs = -sup.C[sl, sl] @ qd - sup.K[sl, sl] @ q
    m_pads = np.zeros((ns, ns))
    pad_results = []
    for b, supb, off, n in zip(ms.blocks, mach.bearings, lay.pad_offsets, lay.pad_counts):
        H = sup.layout.housing[mach.bearings.index(supb)][:, sl]
        J = Phi[[4 * supb.station, 4 * supb.station + 1]]
        rel = np.concatenate([J @ eta - H @ q, J @ etad - H @ qd])
        pads = y[off:off + 4 * n].reshape(n, 4)
        res = FilmModel(supb.bearing, 12).evaluate(w, rel, pads)
        fm += J.T @ res.force
        law_f = np.array([b.pivot_params[0] * max(a, 0.0) ** 1.5 for a in pads[:, 0]])
        # pivot loads along e_r, film tangential force minus the pads' weight along e_t
        ft = res.tangential_force - b.pad.mass * 9.80665 * b.cosphi
        fs += H.T @ np.array([np.sum(law_f * b.cosphi - ft * b.sinphi),
                              np.sum(law_f * b.sinphi + ft * b.cosphi)])
        et = np.stack([-b.sinphi, b.cosphi])
        m_pads += H.T @ (b.pad.mass * et @ et.T) @ H       # pads move tangentially with H
        pad_results.append((H, res, law_f, pads, b, off, n))
    qdd = np.linalg.solve(sup.M[sl, sl] + m_pads, fs)
    # same equations through different code (dense NumPy, FilmModel wrapper): roundoff level,
    # 1e-9 relative to each block's largest entry leaves ample headroom
    assert np.allclose(dy[m:2 * m], fm, rtol=1e-9, atol=1e-9 * np.abs(fm).max())
    assert np.allclose(dy[2 * m + ns:2 * m + 2 * ns], qdd, rtol=1e-9, atol=1e-9 * np.abs(qdd).max())
    for H, res, law_f, pads, b, off, n in pad_results:
        a_h = H @ qdd
        a_r = a_h[0] * b.cosphi + (a_h[1] + 9.80665) * b.sinphi
        xdd = (res.radial_force - law_f) / b.pad.mass - a_r
        ddd = res.moment / b.pad.inertia_eff
        got = dy[off:off + 4 * n].reshape(n, 4)
        assert np.allclose(got[:, 0], pads[:, 2]) and np.allclose(got[:, 1], pads[:, 3])
        assert np.allclose(got[:, 2], xdd, rtol=1e-9, atol=1e-9 * np.abs(xdd).max())
        assert np.allclose(got[:, 3], ddd, rtol=1e-9, atol=1e-9 * np.abs(ddd).max())


@pytest.mark.parametrize("contact", [False, True])
def test_machine_momentum_balance_with_moving_housings(random_machine_state, contact):
    """Total linear momentum rate of rotor + pads + supports equals the external forces (unbalance,
    gravity on rotor and pads, support ties to ground) on the compressor with its moving casing,
    during a ramp (angular-acceleration term on). The film forces, pivot loads and tangential pad
    constraint forces are internal and must cancel to round-off: tolerance 1e-9 of the largest
    pivot load (double-precision sums of O(10) terms of that size). With an asperity contact
    model and pad 0 of the first bearing pushed into the journal (h < 0 at its pivot): the
    asperity pressure and the boundary friction on pads and journal are internal too (the pads'
    friction reaches the housing through F_t); the scale then includes the asperity load."""
    import dataclasses

    from tpjb.nonlinear.bearing import AsperityContact
    from tpjb.nonlinear.film import OUT_CONTACT
    from tpjb.nonlinear.machine_system import MachineSystem, speed_at
    from tpjb.nonlinear.rotor import Unbalance, assemble, unbalance_force
    from tpjb.nonlinear.supports import assemble_supports

    mach = _machine_case()
    if contact:
        ct = AsperityContact(roughness=0.5e-6, eta_beta_sigma=0.04, sigma_over_beta=1e-3,
                             friction=0.12, flow_pressure=1e8, pad_modulus=5.2e10,
                             pad_poisson=0.33)
        mach = dataclasses.replace(mach, bearings=tuple(
            dataclasses.replace(s, bearing=dataclasses.replace(s.bearing, contact=ct))
            for s in mach.bearings))
    assert mach.casing is not None            # the housings move with the casing
    unb = (Unbalance(mach.stations["impeller"], 2e-3, 0.4),)
    ms = MachineSystem(mach, (300.0, 600.0, 150.0), unbalances=unb, cells=12, cutoff=1800.0)
    lay = ms.layout
    m, ns = lay.n_modes, lay.n_support
    y = random_machine_state(lay, 11)
    if contact:
        y[lay.pad_offsets[0]] = -(ms.blocks[0].clearance + 1e-6)       # pad 0 into the journal
    t = 0.7
    dy = ms.rhs(t, y)
    if contact:
        assert ms.blocks[0].film.out[0, OUT_CONTACT] > 0.0
    assert np.all(np.isfinite(dy))
    w, wdot, ang = speed_at(t, ms.mp)
    mats = assemble(mach.rotor)
    sup = assemble_supports(mach)
    sl = slice(sup.layout.n_rotor, sup.layout.n_dof)
    Ms = sup.M[sl, sl]
    qdd = dy[2 * m + ns:2 * m + 2 * ns]
    q, qd = y[2 * m:2 * m + ns], y[2 * m + ns:2 * m + 2 * ns]
    g = 9.80665
    for axis in (0, 1):
        tr = np.zeros(mats.M.shape[0])          # rigid translation of the rotor along axis
        tr[axis::4] = 1.0
        ts = np.zeros(ns)                       # of every housing and of the casing
        for hi in sup.layout.housing_index:
            if hi >= 0:
                ts[hi - sup.layout.n_rotor + axis] = 1.0
        if sup.layout.casing_index >= 0:
            ts[sup.layout.casing_index - sup.layout.n_rotor + axis] = 1.0
        rate = tr @ mats.M @ (ms.modal.shapes @ dy[m:2 * m]) + ts @ Ms @ qdd
        pad_weight = 0.0
        for blk, H, off, n in zip(ms.blocks, ms.hmat, lay.pad_offsets, lay.pad_counts):
            a_h = H @ qdd
            xdd = dy[off:off + 4 * n].reshape(n, 4)[:, 2]
            e_r = blk.cosphi if axis == 0 else blk.sinphi
            rate += blk.pad.mass * np.sum(xdd * e_r + a_h[axis])
            pad_weight += blk.pad.mass * n * g
        external = (tr @ (mats.gravity + unbalance_force(unb, mach.rotor.n_stations, w, ang, wdot))
                    + ts @ (-sup.K[sl, sl] @ q - sup.C[sl, sl] @ qd)
                    - (pad_weight if axis == 1 else 0.0))
        scale = max(max(np.abs(b.pivot_f).max(), b.film.out[:, OUT_CONTACT].max())
                    for b in ms.blocks)
        assert abs(rate - external) <= 1e-9 * scale, (axis, rate, external, scale)


@pytest.mark.parametrize("case", ["compressor_original", "compressor_reduced"])
def test_default_modal_cutoff_matches_full_fe_response_at_the_journals(case):
    """MachineSystem's default modal basis against the full FE rotor: linear synchronous response
    at both journals to an impeller unbalance at 6300 rpm, rotor on the bearings' synchronous
    coefficients (tpjb.linear, at the gravity loads), gyroscopics on. Tolerance 1 %, the criterion
    DEFAULT_CUTOFF_FACTOR was chosen by; a 3 x cut-off (6-8 modes, the basis a first guess of
    "a few modes above the running speed" gives) must fail it (> 10 %), so the test
    discriminates."""
    from tpjb.linear.coefficients import bearing_coefficients
    from tpjb.linear.rotordynamics import static_loads
    from tpjb.nonlinear.machine_system import MachineSystem
    from tpjb.nonlinear.rotor import assemble, modes
    from tpjb.reference import cases

    mach = cases.load(case).machine
    w = 6300 * math.pi / 30
    mats = assemble(mach.rotor)
    n = mats.M.shape[0]
    Z = mats.K - w**2 * mats.M + 1j * w * w * mats.G
    for sup, load in zip(mach.bearings, static_loads(mach).bearing_loads):
        red = bearing_coefficients(sup.bearing, w, load).reduced
        i = [4 * sup.station, 4 * sup.station + 1]
        Z[np.ix_(i, i)] += red.K + 1j * w * red.C
    f = np.zeros(n, complex)
    s_imp = mach.stations["impeller"]
    f[4 * s_imp], f[4 * s_imp + 1] = 1.0, -1j
    full = np.linalg.solve(Z, f)

    def error(Phi):
        u = Phi @ np.linalg.solve(Phi.T @ Z @ Phi, Phi.T @ f)
        return max(abs(u[4 * b.station] - full[4 * b.station]) / abs(full[4 * b.station])
                   for b in mach.bearings)

    ms = MachineSystem(mach, w)
    assert error(ms.modal.shapes) <= 0.01
    assert error(modes(mach.rotor, cutoff=3.0 * w).shapes) > 0.10


# ---- pad tilt stop ----------------------------------------------------------------------------
def test_tilt_stop_angles_leave_the_stated_edge_film():
    """At either stop tilt, journal centred and pad seated, the film code's own minimum film of
    the pad (at the closing edge) equals pad_stop_film; checked for an offset pivot and both turning
    senses (independent route: the film-thickness stations). Tolerance 1e-12 m: the same closed
    form evaluated at the edge station."""
    from tpjb.nonlinear.film import FilmModel

    for rotation in (1, -1):
        b = table1(pad_stop_film=0.3 * C, pivot_offset=0.6, rotation=rotation)
        lo, hi = b.tilt_stop_angles
        assert lo < 0 < hi
        for d in (lo, hi):
            pads = np.zeros((b.n_pads, 4))
            pads[:, 1] = d
            res = FilmModel(b, 16).evaluate(300.0, np.zeros(4), pads)
            assert np.allclose(res.h_min, 0.3 * C, rtol=0, atol=1e-12)
    assert table1().tilt_stop_angles is None
    with pytest.raises(InputError, match="pad_stop_film"):
        table1(pad_stop_film=2 * C)       # above the untilted edge film: no stop possible


def test_tilt_stop_moment_is_one_sided_and_restoring():
    """Zero between the stops; beyond a stop it pushes back (-k p - c v) and never pulls the pad
    onto the stop (a pad leaving the stop fast sees zero, not a suction). """
    from tpjb.nonlinear.system import tilt_stop_moment

    lo, hi, k, c = -1e-3, 2e-3, 1e4, 2.0
    assert tilt_stop_moment(0.0, 5.0, lo, hi, k, c) == 0.0
    # penetrations computed as differences of the stop angle: roundoff of 1e-16 rad
    assert tilt_stop_moment(hi + 1e-4, 0.0, lo, hi, k, c) == pytest.approx(-k * 1e-4, rel=1e-12)
    assert tilt_stop_moment(lo - 1e-4, -0.1, lo, hi, k, c) == pytest.approx(k * 1e-4 + c * 0.1,
                                                                          rel=1e-12)
    assert tilt_stop_moment(hi + 1e-4, -10.0, lo, hi, k, c) == 0.0   # leaving fast: no pull
    assert tilt_stop_moment(lo - 1e-4, 10.0, lo, hi, k, c) == 0.0


def _dry_pad_run(stop_film):
    """Zero-preload 5-pad bearing (the compressor coupling end: 4 in, 2.8 in long, 4 mil, 68 deg)
    loaded upward by 145 lbf at 500 rpm, so the bottom pads carry no film; pad 0 given a tilt rate
    of 0.2 rad/s (what a settling rotor leaves behind). The film takes most of it at first, then
    the pad drifts at the rate (~0.011 rad/s) at which its squeeze just keeps the film
    pressureless: no restoring moment anywhere. Integrated 0.36 s (three revolutions)."""
    from tpjb.nonlinear.errors import SimulationError
    from tpjb.nonlinear.runs import BearingIntegrator, RUN_DONE

    b = Bearing(name="ce", n_pads=5, diameter=4 * INCH, length=2.8 * INCH,
                pad_arc=math.radians(68), set_clearance=C, lubricant=Lubricant(viscosity=0.0264),
                preload=0.0, pad_thickness=0.6 * INCH, cells=16, pad_stop_film=stop_film)
    s = BearingSystem(b, 30.0, (0.0, 645.0), 500 * math.pi / 30)
    y = np.zeros(s.layout.size)
    y[1] = 0.45 * C                                   # journal near its static position
    pads = s.layout.pads(y)
    pads[:, 0] = 1e-8                                 # seated
    pads[0, 3] = -0.2                                 # dry pad 0 tilting its leading edge in
    it = BearingIntegrator(s, y, max_revolutions=4)
    code = it.advance(0.36)
    return code, it, s, b, SimulationError, RUN_DONE


def test_dry_pad_drifts_into_contact_without_a_stop_and_is_caught_by_one():
    """Without a stop the dry pad keeps its tilt rate (no film moment) until its leading edge
    touches the journal: the run stops on a film contact. With a stop (edge film 1 mil) it rings
    on the stop and the run completes, the tilt staying within the stop plus a small penetration
    (5 % of the stop tilt: the stop is stiff against the pad's momentum) and the pad film clear of
    the journal (above 0.2 C_b: the stop leaves 0.25 C_b with the journal centred, and the journal
    sits away from this pad)."""
    from tpjb.nonlinear.runs import RUN_CONTACT

    code, it, s, b, _, RUN_DONE = _dry_pad_run(None)
    assert code == RUN_CONTACT
    code, it, s, b, _, RUN_DONE = _dry_pad_run(0.25 * C)
    assert code == RUN_DONE
    lo, hi = b.tilt_stop_angles
    r = it.result("finished", "")
    tilt = s.layout.pads(r.state)[:, 0, 1]
    assert tilt.min() < 0.95 * lo                 # it reached the stop (records: 1/360 rev)
    assert tilt.min() > 1.05 * lo
    assert tilt[-1] > tilt.min()                  # and was sent back
    assert np.all(r.h_min[:, 0] > 0.2 * C)


def test_case_files_set_the_tilt_stop_only_on_the_dry_pad_bearing():
    """Only the zero-preload, upward-loaded coupling end of the original bearings states a stop
    (its reason is cited in the case file); every other bearing keeps the default (no stop)."""
    from tpjb.reference import cases

    for name in ("compressor_original", "compressor_reduced", "compressor_alternate"):
        for sup in cases.load(name).machine.bearings:
            has = sup.bearing.pad_stop_film is not None
            assert has == (name != "compressor_alternate" and sup.name == "coupling_end")
    assert all(b.pad_stop_film is None for b in cases.load("table1_bearing").bearings.values())
