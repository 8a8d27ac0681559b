"""The paper-literal film and the unbounded film (ModelOptions film = "literal", cavitation = "none")
against closed forms, and their path through the transient and linear models.

Closed forms (tpjb.reference.analytic, frame: journal centre at e (cos a, sin a), h = C (1 + eps cos
zeta), zeta = rotation (theta - a) + pi, so zeta = 0 at the thickest film):
* full Sommerfeld pressure p_S(zeta): zero at zeta = 0 and zeta = pi, so on a pad spanning exactly
  zeta in [0, pi] (edges at supply pressure) the long-bearing pressure is p_S itself, positive there;
  its load is the half-Sommerfeld (Gumbel) load, which integrates p_S over the same half;
* Swift-Stieber (Reynolds condition) long-bearing film starting at zeta_in and rupturing at zeta_c:
  the bounded long-bearing pressure of a pad whose leading edge is at zeta_in and whose trailing
  edge lies beyond zeta_c.
A pad spanning zeta in [0, pi] has an arc of pi, but identical pads must not overlap (n_pads * arc <
2 pi), so the two-pad fixed bearing used here has arc pi (1 - 1e-12); moving an edge by 3e-12 rad
changes the pressure by ~3e-12 of its peak, far below the O(dtheta^2) discretisation error tested.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tpjb.linear.bearing_model import BearingForceModel as LinearSystem
from tpjb.nonlinear import film
from tpjb.nonlinear.bearing import Bearing, Lubricant, ModelOptions, Pivot
from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.system import BP_FLOW, BP_INERTIA, BP_LEAK, BP_PCAV, BearingBlock, BearingSystem
from tpjb.nonlinear.pad import pad_inertia
from tpjb.reference import analytic as an
from tpjb.reference.units import INCH, MIL

C, D, MU, OMEGA = 1e-4, 0.1, 0.02, 200.0
EPS, ANGLE = 0.6, -1.2
LITERAL = ModelOptions(film="literal")
JOURNAL = (EPS * C * math.cos(ANGLE), EPS * C * math.sin(ANGLE), 0.0, 0.0)


def long_pad(length, cells, zeta_in=0.0, arc=math.pi * (1 - 1e-12), rotation=1,
             model=LITERAL, p_cav=0.0) -> Bearing:
    """Two fixed pads, preload 0 (h = C - x cos - y sin), pad 0's leading edge at zeta_in."""
    if rotation == 1:
        phi = ANGLE - math.pi + zeta_in + 0.5 * arc      # leading edge = start, centred pivot
    else:
        phi = ANGLE + math.pi - zeta_in - 0.5 * arc      # leading edge = end
    return Bearing("long pad", 2, D, length, arc, C, Lubricant(MU, cavitation_pressure=p_cav),
                   kind="fixed", pivot_angles=(phi, phi + math.pi), rotation=rotation,
                   cells=cells, model=model)


def _pad0(b: Bearing):
    return film.FilmModel(b).evaluate(OMEGA, JOURNAL)


# ---- literal film: long-bearing pressure for any L, load (2/3) L x long-bearing load per length ----
@pytest.mark.parametrize("rotation", [1, -1])
@pytest.mark.parametrize("cavitation", ["bounded", "none"])
def test_literal_pressure_is_sommerfeld_for_any_length(rotation, cavitation):
    """Pad on zeta in [0, pi]: P = p_S at second order. The cell balance is the central-difference
    long-bearing equation; its truncation error is O(ds^2) in the pressure (observed order 2 between
    N = 100 and 200, and |P - p_S| / max p_S < dtheta^2: a first-order error would be ~ dtheta,
    60 times larger at N = 200). p_S > 0 on the pad, so the cavitation bound is inactive."""
    model = ModelOptions(film="literal", cavitation=cavitation)
    errs = []
    for n in (100, 200):
        r = _pad0(long_pad(0.07, n, rotation=rotation, model=model))
        ps = an.sommerfeld_pressure(r.theta[0], eps=EPS, clearance=C, radius=D / 2, viscosity=MU,
                                    omega=OMEGA, rotation=rotation, angle=ANGLE)
        errs.append(np.max(np.abs(r.pressure[0] - ps)) / np.max(ps))
        assert not r.cavitated[0].any()
    assert 1.9 < math.log2(errs[0] / errs[1]) < 2.1
    assert errs[1] < (math.pi / 200) ** 2
    # L enters neither the conductances (c_q = 1) nor the diagonal (c_l = 0): P is the same,
    # bit for bit, for a short, a square and a very long pad.
    p = [_pad0(long_pad(L, 64, rotation=rotation, model=model)).pressure for L in (1e-3, 0.07, 1e3)]
    np.testing.assert_array_equal(p[0], p[1])
    np.testing.assert_array_equal(p[0], p[2])


@pytest.mark.parametrize("rotation", [1, -1])
def test_literal_load_is_two_thirds_of_long_bearing_load_times_length(rotation):
    """Load of the [0, pi] pad = (2/3) L x the half-Sommerfeld load per unit length, independent of
    L/D: proportional to L to rounding, and the Richardson extrapolation of N = 200, 400 (midpoint
    quadrature of a second-order pressure) matches the closed form far below the O(dtheta^2) error
    of each (the next term is O(dtheta^4) ~ 4e-9 at N = 200; bound 1e-7)."""
    forces = {}
    for length in (0.1 * D, 0.7 * D, 10.0 * D):
        f = []
        for n in (200, 400):
            r = _pad0(long_pad(length, n, rotation=rotation))
            f.append(np.array([r.journal_fx[0], r.journal_fy[0]]))
        forces[length] = f
        exact = an.sommerfeld_forces(eps=EPS, clearance=C, radius=D / 2, length=length,
                                     viscosity=MU, omega=OMEGA, rotation=rotation, angle=ANGLE,
                                     film="half")
        target = (2.0 / 3.0) * np.array([exact.fx, exact.fy])
        scale = np.linalg.norm(target)
        assert np.linalg.norm(f[1] - target) < 0.5 * (math.pi / 400) ** 2 * scale
        rich = (4.0 * f[1] - f[0]) / 3.0
        assert np.linalg.norm(rich - target) < 1e-7 * scale
    per_length = [forces[L][1] / L for L in forces]
    np.testing.assert_allclose(per_length[0], per_length[1], rtol=1e-14)
    np.testing.assert_allclose(per_length[0], per_length[2], rtol=1e-14)


def _swift_stieber_pressure(theta, zeta_in, rotation):
    """Long-bearing pressure with the Reynolds condition from zeta_in [Pa] at theta, by quadrature of
    dp/dzeta = 6 mu Omega (R/C)^2 (h - h_c)/h^3 (h/C = 1 + eps cos zeta) up to zeta_c, 0 beyond."""
    from scipy.integrate import quad

    zc = an._reynolds_cavitation_angle(EPS, zeta_in)
    hc = 1.0 + EPS * math.cos(zc)
    coef = 6.0 * MU * OMEGA * (D / 2 / C) ** 2

    def dp(z):
        h = 1.0 + EPS * math.cos(z)
        return coef * (h - hc) / h**3

    zeta = rotation * (np.asarray(theta) - ANGLE) + math.pi
    zeta = np.mod(zeta, 2 * math.pi)
    return np.array([quad(dp, zeta_in, z, epsabs=1e-13 * coef, epsrel=1e-12)[0] if z < zc else 0.0
                     for z in zeta]), zc


@pytest.mark.parametrize("rotation", [1, -1])
def test_literal_bounded_film_is_swift_stieber(rotation):
    """Pad from zeta_in = pi/2 over 0.98 pi, p_cav = 0: the bounded literal film is the long-bearing
    Swift-Stieber film (rupture inside the pad), its load (2/3) L x the Swift-Stieber load per unit
    length. Error bound dtheta^2 (relative to the peak pressure / load): second-order cell balance,
    and the discrete rupture point lies within a cell of the exact one, where p ~ (zeta - zeta_c)^2,
    so its misplacement is also O(dtheta^2); a first-order error would be ~100 dtheta^2 at N = 400."""
    zeta_in, arc, n, length = 0.5 * math.pi, 0.98 * math.pi, 400, 0.07
    r = _pad0(long_pad(length, n, zeta_in=zeta_in, arc=arc, rotation=rotation))
    p_ss, zc = _swift_stieber_pressure(r.theta[0], zeta_in, rotation)
    assert zc < zeta_in + arc                          # test set-up: the film ruptures on the pad
    assert r.cavitated[0].any()
    dth = arc / n
    assert np.max(np.abs(r.pressure[0] - p_ss)) < dth**2 * np.max(p_ss)
    exact = an.long_reynolds_forces(eps=EPS, clearance=C, radius=D / 2, length=length,
                                    viscosity=MU, omega=OMEGA, rotation=rotation, angle=ANGLE,
                                    zeta_in=zeta_in)
    target = (2.0 / 3.0) * np.array([exact.fx, exact.fy])
    got = np.array([r.journal_fx[0], r.journal_fy[0]])
    assert np.linalg.norm(got - target) < dth**2 * np.linalg.norm(target)


def test_parabolic_film_tends_to_three_halves_of_literal_pressure_for_long_pads():
    """As L/D -> inf the parabolic film's leakage vanishes and its (2/3)-scaled flow gives
    P = (3/2) p_long: the two options then carry loads in the ratio 3/2. The leakage term relative
    to the circumferential one is ~ 12 (R/L)^2 / (pad arc)^2 ~ 3e-8 at L = 1e4 D: bound 1e-6."""
    lit = _pad0(long_pad(1e4 * D, 64)).pressure[0]
    par = _pad0(long_pad(1e4 * D, 64, model=ModelOptions())).pressure[0]
    np.testing.assert_allclose(par, 1.5 * lit, rtol=0, atol=1e-6 * np.max(lit))
    # and for a short pad the literal film, which has no side leakage, carries far more load
    f_lit = np.hypot(*_pad0(long_pad(0.1 * D, 64)).force)
    f_par = np.hypot(*_pad0(long_pad(0.1 * D, 64, model=ModelOptions())).force)
    assert f_lit > 10 * f_par


@pytest.mark.parametrize("rotation", [1, -1])
def test_literal_flows_balance_without_side_flow(rotation):
    """Steady, no cavitation: nothing leaves through the sides (no leakage term), so the leading
    inflow equals the trailing outflow (rounding of a sum of O(N) flows: rtol 1e-12)."""
    b = long_pad(0.07, 48, zeta_in=0.3, arc=0.6 * math.pi, rotation=rotation,
                 model=ModelOptions(film="literal", cavitation="none"))
    r = film.FilmModel(b).evaluate(OMEGA, JOURNAL, details=True)
    assert np.all(r.side_flow == 0.0)
    np.testing.assert_allclose(r.leading_flow, r.trailing_flow, rtol=1e-12)
    assert np.all(r.leading_flow > 0)


# ---- cavitation "none" -------------------------------------------------------------------------
def _plain(length, cells, p_cav=0.0, cavitation="none", rotation=1) -> Bearing:
    return Bearing("plain", 1, D, length, 2 * math.pi, C, Lubricant(MU, cavitation_pressure=p_cav),
                   kind="plain", cells=cells, rotation=rotation,
                   model=ModelOptions(cavitation=cavitation))


@pytest.mark.parametrize("p_cav", [0.0, -5e4])
def test_cavitation_none_is_the_unbounded_solve(p_cav):
    """"none" ignores the lubricant's p_cav: the same film as p_cav = -inf, bit for bit."""
    on = _plain(0.05, 64, p_cav=p_cav)
    off = _plain(0.05, 64, p_cav=-math.inf, cavitation="bounded")
    assert on.film_cavitation_pressure == -math.inf
    assert off.film_cavitation_pressure == -math.inf
    assert _plain(0.05, 64, p_cav=p_cav, cavitation="bounded").film_cavitation_pressure == p_cav
    state = (0.5 * C * math.cos(ANGLE), 0.5 * C * math.sin(ANGLE), 1e-3, -4e-4)
    r_on = film.FilmModel(on).evaluate(OMEGA, state)
    np.testing.assert_array_equal(r_on.pressure, film.FilmModel(off).evaluate(OMEGA, state).pressure)
    assert np.min(r_on.pressure) < p_cav                     # the film carries tension


@pytest.mark.parametrize("rotation", [1, -1])
def test_cavitation_none_short_bearing_is_full_ocvirk(rotation):
    """L/D = 1e-4: the unbounded film is the full (2 pi) Ocvirk film: mid-plane pressure to
    1.5 dtheta^2/24 (the face difference of h is the derivative times 1 - dtheta^2/24; neglected
    circumferential flow (L/D)^2/3 ~ 3e-9), and a load with no component along the line of centres
    (antisymmetric pressure), F_perp of the closed form to the same bound."""
    n, length = 360, 1e-4 * D
    r = film.FilmModel(_plain(length, n, rotation=rotation)).evaluate(OMEGA, JOURNAL)
    exact = an.ocvirk_pressure(r.theta[0], 0.0, eps=EPS, clearance=C, radius=D / 2, length=length,
                               viscosity=MU, omega=OMEGA, rotation=rotation, angle=ANGLE,
                               film="full")
    bound = 1.5 * (2 * math.pi / n) ** 2 / 24
    assert np.max(np.abs(r.pressure[0] - exact)) < bound * np.max(np.abs(exact))
    f = an.ocvirk_forces(eps=EPS, clearance=C, radius=D / 2, length=length, viscosity=MU,
                         omega=OMEGA, rotation=rotation, angle=ANGLE, film="full")
    er = np.array([math.cos(ANGLE), math.sin(ANGLE)])
    et = np.array([-math.sin(ANGLE), math.cos(ANGLE)])
    assert abs(r.force @ er) < bound * abs(f.f_perp)
    assert r.force @ et == pytest.approx(f.f_perp, rel=bound)


def test_cavitation_none_long_bearing_is_full_sommerfeld():
    """L/D = 1e4, unbounded: full Sommerfeld, whose antisymmetric pressure carries no load along the
    line of centres; F_perp to second order (~ (pi/400)^2 / 3 < 2e-5; leakage ~1e-8)."""
    r = film.FilmModel(_plain(1e4 * D, 400)).evaluate(OMEGA, JOURNAL)
    f = an.sommerfeld_forces(eps=EPS, clearance=C, radius=D / 2, length=1e4 * D, viscosity=MU,
                             omega=OMEGA, angle=ANGLE, film="full")
    er = np.array([math.cos(ANGLE), math.sin(ANGLE)])
    et = np.array([-math.sin(ANGLE), math.cos(ANGLE)])
    # rounding of the nearly singular long-bearing system (condition ~ (L/ds)^2 ~ 1e12 x eps)
    assert abs(r.force @ er) < 1e-6 * abs(f.f_perp)
    assert r.force @ et == pytest.approx(f.f_perp, rel=2e-5)


# ---- options carried through the transient and linear models -----------------------------------
def _tilting(model: ModelOptions, p_cav=0.0) -> Bearing:
    return Bearing(name="t1", n_pads=4, diameter=5 * INCH, length=4 * INCH,
                   pad_arc=math.radians(75), set_clearance=4 * MIL,
                   lubricant=Lubricant(viscosity=0.0207, cavitation_pressure=p_cav), preload=0.2,
                   pad_thickness=0.75 * INCH, cells=16, pivot_offset=0.6, model=model,
                   pivot=Pivot(kind="ball_socket", radius=0.5 * INCH, socket_radius=0.51 * INCH))


ALL_LITERAL = ModelOptions(film="literal", cavitation="none", pad_inertia="literal")
STATE = np.array([0.2 * 4 * MIL, -0.4 * 4 * MIL, 1e-3, -2e-3])
PADS = np.array([[1e-6, 1e-4, 0.01, 0.2], [-1e-6, -2e-4, -0.01, 0.1],
                 [0.0, 0.0, 0.0, 0.0], [5e-7, 3e-4, 0.0, -0.3]])


@pytest.mark.parametrize("model", [ModelOptions(), ALL_LITERAL])
def test_transient_block_carries_the_options(model):
    """BearingBlock packs the film coefficients, the cavitation bound and the pad inertia of the
    options, and the bearing-only right-hand side applies the film of FilmModel: m_j a = F_film + W
    (different code paths, same kernel: rounding only)."""
    b = _tilting(model, p_cav=-2e4)
    blk = BearingBlock(b)
    assert (blk.bp[BP_FLOW], blk.bp[BP_LEAK]) == film.film_coefficients(b)
    assert blk.bp[BP_PCAV] == b.film_cavitation_pressure
    assert blk.bp[BP_INERTIA] == pad_inertia(b).inertia_eff
    mass, w = 450.0, np.array([0.0, -4448.0])
    s = BearingSystem(b, mass, w, 377.0, 0.0)
    y = np.concatenate([STATE, PADS.ravel()])
    dy = s.rhs(0.0, y)
    f = film.FilmModel(b).evaluate(377.0, STATE, PADS).force
    np.testing.assert_allclose(mass * dy[2:4] - w, f, rtol=1e-12, atol=1e-12 * np.max(np.abs(f)))


def test_linear_model_perturbs_the_same_film():
    """The linear model's generalised forces come from the very film of the options."""
    b = _tilting(ALL_LITERAL, p_cav=-2e4)
    sysm = LinearSystem(b)
    q = np.zeros(sysm.n_dof)
    q[:2] = STATE[:2]
    out, status = sysm.film(377.0, q)
    ref = film.FilmModel(b).evaluate(377.0, (*STATE[:2], 0.0, 0.0))
    assert status == film.STATUS_OK
    np.testing.assert_array_equal(out[:, film.OUT_FX], ref.journal_fx)
    np.testing.assert_array_equal(out[:, film.OUT_M], ref.moment)
    default = LinearSystem(_tilting(ModelOptions(), p_cav=-2e4)).film(377.0, q)[0]
    assert not np.allclose(out[:, film.OUT_FX], default[:, film.OUT_FX])


# ---- option validation -----------------------------------------------------------------------
def test_options_are_validated():
    with pytest.raises(InputError, match=r"model\.film = 'Literal'.*'parabolic', 'literal'"):
        ModelOptions(film="Literal")
    with pytest.raises(InputError, match=r"model\.cavitation = 'off'.*'bounded', 'none'"):
        ModelOptions(cavitation="off")
    with pytest.raises(InputError, match=r"model\.pad_inertia"):
        ModelOptions(pad_inertia=None)
    with pytest.raises(InputError, match=r"model\.film.*plain"):
        Bearing("p", 1, D, 0.05, 2 * math.pi, C, Lubricant(MU), kind="plain", model=LITERAL)
    with pytest.raises(InputError, match="model"):
        _tilting(model="literal")
    assert ModelOptions().is_default and not LITERAL.is_default
    assert film.film_coefficients(_tilting(ModelOptions())) == (2.0 / 3.0, 1.0)
    assert film.film_coefficients(_tilting(LITERAL)) == (1.0, 0.0)
