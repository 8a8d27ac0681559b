"""Tests of tpjb.nonlinear.film: oracle agreement, analytic limits, symmetry, scaling, errors."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from numba import njit

from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing, Lubricant, ModelOptions, Taper
from tpjb.nonlinear.errors import InputError, SimulationError
from tpjb.reference.units import MIL


def example_bearing(**kw) -> Bearing:
    """Table-1-like 4-pad bearing (Armentrout 2022, Table 1) with edge tapers, 32 cells."""
    args = dict(name="ex", n_pads=4, diameter=0.127, length=0.1016, pad_arc=math.radians(75),
                set_clearance=4 * MIL, lubricant=Lubricant(0.0207), preload=0.2, cells=32,
                leading_taper=Taper(math.radians(5), 5 * MIL),
                trailing_taper=Taper(math.radians(3), 2 * MIL))
    args.update(kw)
    return Bearing(**args)


def plain_bearing(length=0.05, p_cav=0.0, cells=64, rotation=1) -> Bearing:
    return Bearing("plain", 1, 0.1, length, 2 * math.pi, 1e-4,
                   Lubricant(0.02, cavitation_pressure=p_cav), kind="plain", cells=cells,
                   rotation=rotation)


C = 4 * MIL
PADS = np.array([[0.1 * C, 1e-4, 0.01, 0.2], [-0.1 * C, -2e-4, -0.01, 0.1],
                 [0.0, 0.0, 0.0, 0.0], [0.05 * C, 3e-4, 0.0, -0.3]])


MODELS = [ModelOptions(), ModelOptions(film="literal"), ModelOptions(cavitation="none"),
          ModelOptions(film="literal", cavitation="none")]


@pytest.mark.parametrize("model", MODELS, ids=lambda m: f"{m.film}-{m.cavitation}")
@pytest.mark.parametrize("p_cav", [0.0, -5e4, -math.inf])
@pytest.mark.parametrize("rotation", [1, -1])
def test_tilting_pads_match_oracle(p_cav, rotation, model, film_matches_oracle):
    b = example_bearing(lubricant=Lubricant(0.0207, cavitation_pressure=p_cav), rotation=rotation,
                        model=model)
    film_matches_oracle(b, 377.0, (0.2 * C, -0.5 * C, 1e-3, -2e-3), PADS)


@pytest.mark.parametrize("model", MODELS, ids=lambda m: f"{m.film}-{m.cavitation}")
def test_fixed_pads_match_oracle(model, film_matches_oracle):
    b = example_bearing(kind="fixed", orientation="LOP", cells=24, model=model)
    film_matches_oracle(b, 500.0, (-0.3 * C, -0.4 * C, 0.0, 5e-3))


@pytest.mark.parametrize("p_cav", [0.0, -3e4, -math.inf])
def test_plain_periodic_matches_oracle(p_cav, film_matches_oracle):
    for rotation in (1, -1):
        for cavitation in ("bounded", "none"):
            b = dataclasses.replace(plain_bearing(p_cav=p_cav, rotation=rotation),
                                    model=ModelOptions(cavitation=cavitation))
            film_matches_oracle(b, 100.0, (0.5e-4, 0.2e-4, 1e-3, -4e-4))


def test_ocvirk_short_bearing_limit():
    """L/D = 1e-4, no cavitation: mid-plane P = (3 mu Omega / c^2)(L^2/4) eps sin(th)/(1 + eps cos th)^3
    for h = c (1 + eps cos th) (Ocvirk; e.g. Hamrock, Fundamentals of Fluid Film Lubrication, ch. 11)."""
    n, eps, c, omega = 360, 0.6, 1e-4, 200.0
    b = Bearing("short", 1, 0.1, 1e-5, 2 * math.pi, c, Lubricant(0.02, cavitation_pressure=-math.inf),
                kind="plain", cells=n)
    res = film.FilmModel(b).evaluate(omega, (-eps * c, 0.0, 0.0, 0.0))   # h = c + eps c cos th
    th = res.theta[0]
    exact = (3 * 0.02 * omega / c**2) * (b.length**2 / 4) * eps * np.sin(th) / (1 + eps * np.cos(th))**3
    err = np.max(np.abs(res.pressure[0] - exact)) / np.max(np.abs(exact))
    # The discrete leakage-dominated balance gives P_j from the face difference of h, i.e. the exact
    # derivative times 2 sin(dth/2)/dth = 1 - dth^2/24 + ...; the neglected circumferential flow is
    # (L/D)^2/3 ~ 3e-9 relative. Bound: 1.5 * dth^2/24.
    dth = 2 * math.pi / n
    assert err < 1.5 * dth**2 / 24


def _sommerfeld_error(n: int, eps: float) -> tuple[float, float]:
    c, omega, mu, D = 1e-4, 100.0, 0.02, 0.1
    b = Bearing("long", 1, D, 1e4 * D, 2 * math.pi, c, Lubricant(mu, cavitation_pressure=-math.inf),
                kind="plain", cells=n)
    res = film.FilmModel(b).evaluate(omega, (-eps * c, 0.0, 0.0, 0.0))
    R, U = D / 2, omega * D / 2
    # Full-Sommerfeld load, perpendicular to the line of centres:
    # W = 12 pi mu U R^2 L eps / (c^2 (2 + eps^2) sqrt(1 - eps^2)).
    w = 12 * math.pi * mu * U * R**2 * b.length * eps / (c**2 * (2 + eps**2) * math.sqrt(1 - eps**2))
    fx, fy = res.force
    return abs(math.hypot(fx, fy) / w - 1.0), abs(fx) / abs(fy)


def test_sommerfeld_long_bearing_load():
    """L/D = 1e4: the load is Sommerfeld's (the 2/3 profile factor times 3/2 pressure), second order."""
    e1, a1 = _sommerfeld_error(200, 0.5)
    e2, a2 = _sommerfeld_error(400, 0.5)
    order = math.log2(e1 / e2)
    assert 1.8 < order < 2.2          # midpoint/central differences: second order
    assert e2 < 2e-5                  # ~ (pi/400)^2/3; leakage (D/L)^2 effect ~1e-8
    # Load perpendicular to the line of centres (x): |Fx/Fy| at rounding level of the
    # nearly-singular long-bearing system (condition ~ (L/ds)^2 ~ 1e12 times eps).
    assert a2 < 1e-6


@pytest.mark.parametrize("rotation", [1, -1])
def test_half_frequency_whirl_carries_no_load(rotation):
    """A journal whirling about the bearing centre at Omega/2 in the direction of rotation has
    U/2 dh/ds + dh/dt = 0 (the squeeze cancels the wedge; the classical half-frequency-whirl
    result). Discretely the wedge uses the face difference 2 sin(dth/2) h'(theta) and the squeeze the
    centre value dth h'(theta) (h is a first harmonic), so without cavitation the pressure is exactly
    (1 - dth / (2 sin(dth/2))) times the pressure of rotation alone: O(dth^2/24) -> 0. This checks
    the squeeze sign against the Couette sign, including for reversed rotation."""
    n = 48
    b = plain_bearing(p_cav=-math.inf, cells=n, rotation=rotation)
    m = film.FilmModel(b)
    omega, x, y = 150.0, 0.3e-4, -0.5e-4
    w = 0.5 * omega * rotation
    p_rot = m.evaluate(omega, (x, y, 0.0, 0.0)).pressure
    p_whirl = m.evaluate(omega, (x, y, -w * y, w * x)).pressure
    dth = 2 * math.pi / n
    factor = 1.0 - dth / (2.0 * math.sin(dth / 2.0))
    assert abs(factor) < dth**2 / 20
    # rounding only: the right-hand side is a cancellation of two terms ~1/factor ~ 1400 times larger,
    # so its relative rounding is ~ 1e-16 * 1400 * (condition ~ 1e3) ~ 1e-10 at worst.
    np.testing.assert_allclose(p_whirl, factor * p_rot, rtol=0,
                               atol=1e-10 * abs(factor) * np.max(np.abs(p_rot)))


def test_pad_force_converges_at_second_order():
    """Pad forces without cavitation converge as dth^2 (central fluxes, midpoint quadrature):
    the observed order from successive differences at N = 20, 40, 80, 160 lies in [1.8, 2.2]."""
    forces = []
    for n in (20, 40, 80, 160):
        b = example_bearing(lubricant=Lubricant(0.0207, cavitation_pressure=-math.inf), cells=n,
                            leading_taper=Taper(), trailing_taper=Taper())
        r = film.FilmModel(b).evaluate(377.0, (0.2 * C, -0.5 * C, 1e-3, -2e-3), PADS)
        forces.append(np.concatenate([r.radial_force, r.tangential_force]))     # all in N
    f = np.array(forces)
    d1 = np.linalg.norm(f[1] - f[0])
    d2 = np.linalg.norm(f[2] - f[1])
    d3 = np.linalg.norm(f[3] - f[2])
    assert 1.8 < math.log2(d1 / d2) < 2.2
    assert 1.8 < math.log2(d2 / d3) < 2.2


def test_centred_symmetric_pad_no_speed_no_force():
    b = example_bearing(leading_taper=Taper(), trailing_taper=Taper())
    res = film.FilmModel(b).evaluate(0.0, (0.0, 0.0, 0.0, 0.0))
    assert np.all(res.pressure == 0.0)
    assert np.all(res.force == 0.0)


def _reflect(v, phi):
    e = np.array([math.cos(phi), math.sin(phi)])
    return 2.0 * np.dot(v, e) * e - v


@pytest.mark.parametrize("p_cav", [0.0, -math.inf])
def test_mirror_symmetry_about_pivot_line(p_cav):
    """Reversing rotation and reflecting the journal state about a centred pivot's line mirrors the
    pressure field of that pad (tapers follow leading/trailing); F_t and M change sign."""
    lub = Lubricant(0.0207, cavitation_pressure=p_cav)
    bp = example_bearing(lubricant=lub, rotation=1)
    bm = example_bearing(lubricant=lub, rotation=-1)
    assert bp.pivot_angles_rad == bm.pivot_angles_rad
    k = 0
    phi = bp.pivot_angles_rad[k]
    pos, vel = np.array([0.2 * C, -0.5 * C]), np.array([1e-3, -2e-3])
    pads = PADS.copy()
    rp = film.FilmModel(bp).evaluate(377.0, (*pos, *vel), pads)
    mirrored = pads.copy()
    mirrored[:, 1] *= -1
    mirrored[:, 3] *= -1
    rm = film.FilmModel(bm).evaluate(377.0, (*_reflect(pos, phi), *_reflect(vel, phi)), mirrored)
    scale = np.max(np.abs(rp.pressure[k]))
    # rounding only: the two evaluations differ in the order of trigonometric arguments.
    np.testing.assert_allclose(rm.pressure[k][::-1], rp.pressure[k], rtol=0, atol=1e-11 * scale)
    f = abs(rp.radial_force[k])
    assert rm.radial_force[k] == pytest.approx(rp.radial_force[k], rel=1e-11)
    assert rm.tangential_force[k] == pytest.approx(-rp.tangential_force[k], abs=1e-11 * f)
    assert rm.moment[k] == pytest.approx(-rp.moment[k], abs=1e-11 * f * bp.radius)


def test_pressure_scales_with_mu_speed_and_clearance():
    """P ~ mu Omega R^2 / C^2 at fixed eccentricity ratios (with cavitation at 0, which is
    positively homogeneous): double mu and speed, halve all clearances and positions."""
    b1 = example_bearing()
    b2 = example_bearing(lubricant=Lubricant(2 * 0.0207), set_clearance=2 * MIL,
                         leading_taper=Taper(math.radians(5), 2.5 * MIL),
                         trailing_taper=Taper(math.radians(3), 1 * MIL))
    j = np.array([0.2 * C, -0.5 * C, 0.0, 0.0])
    pads = PADS.copy()
    pads[:, 2:] = 0.0
    r1 = film.FilmModel(b1).evaluate(300.0, j, pads)
    pads2 = pads.copy()
    pads2[:, :2] *= 0.5
    r2 = film.FilmModel(b2).evaluate(600.0, 0.5 * j, pads2)
    # 2 (mu) * 2 (speed) * 4 (1/C^2) = 16; rounding of the scaled geometry only.
    np.testing.assert_allclose(r2.pressure, 16 * r1.pressure, rtol=0,
                               atol=1e-12 * np.max(np.abs(16 * r1.pressure)))


@pytest.mark.parametrize("rotation", [1, -1])
def test_flows_balance_and_power_positive(rotation):
    b = example_bearing(lubricant=Lubricant(0.0207, cavitation_pressure=-math.inf),
                        rotation=rotation)
    res = film.FilmModel(b).evaluate(377.0, (0.1 * C, -0.3 * C, 0.0, 0.0), details=True)
    # steady, no cavitation: leading inflow = trailing outflow + side leakage (rounding only)
    np.testing.assert_allclose(res.leading_flow, res.trailing_flow + res.side_flow, rtol=1e-12)
    assert np.all(res.leading_flow > 0)          # the journal drags oil in at the leading edge
    assert np.all(res.power_loss > 0)
    d = res.to_dict()
    assert isinstance(d["pressure"], list) and d["status"] == 0


def test_petroff_power_of_centred_plain_journal():
    """Centred plain journal: no pressure, shear power mu U^2 (2 pi R L) / C (Petroff)."""
    b = plain_bearing()
    omega = 300.0
    res = film.FilmModel(b).evaluate(omega, (0.0, 0.0, 0.0, 0.0), details=True)
    assert np.all(res.pressure == 0.0)
    R, L, c, mu = b.radius, b.length, b.set_clearance, b.lubricant.viscosity
    petroff = mu * (omega * R) ** 2 * 2 * math.pi * R * L / c
    assert res.power_loss[0] == pytest.approx(petroff, rel=1e-13)   # a sum of N equal terms


def test_unconverged_active_set_raises_with_partial(monkeypatch):
    """The wrapper turns kernel status 2 into SimulationError carrying the partial result."""
    m = film.FilmModel(example_bearing())
    kernel = film.bearing_film

    def fake(*args):
        kernel(*args)
        args[-4][1, film.OUT_STATUS] = film.STATUS_NOT_CONVERGED    # out2 (before ke, sigma, mu_b)
        return film.STATUS_NOT_CONVERGED

    monkeypatch.setattr(film, "bearing_film", fake)
    with pytest.raises(SimulationError, match="pad 1.*not converged") as ei:
        m.evaluate(377.0, (0.0, -0.3 * C, 0.0, 0.0))
    assert isinstance(ei.value.partial, film.BearingFilmResult)
    assert ei.value.partial.status == film.STATUS_NOT_CONVERGED


def test_warm_start_converges_in_one_pass():
    b = example_bearing()
    m = film.FilmModel(b)
    r1 = m.evaluate(377.0, (0.2 * C, -0.5 * C, 0.0, 0.0))
    assert np.any(r1.cavitated)
    r2 = m.evaluate(377.0, (0.2 * C, -0.5 * C, 0.0, 0.0))
    assert np.all(r2.passes == 1)
    np.testing.assert_array_equal(r1.pressure, r2.pressure)


def test_contact_raises_naming_pad():
    b = example_bearing()
    with pytest.raises(SimulationError, match="pad 0") as ei:
        film.FilmModel(b).evaluate(377.0, (0.0, -1.6 * C, 0.0, 0.0))   # beyond pad 0/3 clearance
    assert "h_min" in str(ei.value)


def test_bad_inputs():
    m = film.FilmModel(example_bearing(kind="fixed"))
    with pytest.raises(InputError, match="pad_states"):
        m.evaluate(100.0, (0, 0, 0, 0), PADS)
    with pytest.raises(InputError, match="journal_state"):
        m.evaluate(100.0, (0, 0, 0))
    with pytest.raises(InputError, match="speed"):
        m.evaluate(math.nan, (0, 0, 0, 0))
    with pytest.raises(InputError, match="cells"):
        film.pad_stations(example_bearing(), 0, 2)


# Not cached: numba does not invalidate a cached caller when the callee (film.pad_film) changes,
# so a cached copy could silently keep an old kernel.
@njit
def _from_compiled(stations, dtheta, R, L, arm, mu, U, p_cav, p, active, work, out):
    s = film.pad_film(stations, dtheta, R, L, arm, mu, U, p_cav, 0.0, 0.0, False, 2.0 / 3.0, 1.0,
                      0.0, -1e-5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, p, active, work, out, 0.0, 1.0,
                      0.0)
    return s


def test_kernel_callable_from_njit_code():
    b = example_bearing()
    m = film.FilmModel(b)
    st, dth = film.pad_stations(b, 0)
    p = np.zeros(b.cells)
    act = np.zeros(b.cells, dtype=np.int64)
    out = np.zeros(film.OUT_SIZE)
    s = _from_compiled(st, dth, m.R, m.L, m.arm, m.mu, 377.0 * m.R, 0.0, p, act, film.make_work(b.cells),
                       out)
    assert s == film.STATUS_OK
    r = m.evaluate(377.0, (0.0, -1e-5, 0.0, 0.0))
    # same equations compiled inside another function: LLVM may order operations differently,
    # so agreement is to rounding (a few ulp), not bitwise.
    np.testing.assert_array_equal(p, r.pressure[0])
    assert out[film.OUT_FX] == pytest.approx(r.journal_fx[0], rel=1e-13)
