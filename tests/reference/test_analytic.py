"""Closed forms vs quadrature of their own pressure, frame signs, limits of the 2-D solver, Hertz."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from tpjb.nonlinear.errors import InputError
from tpjb.reference import analytic as an, reynolds2d as r2

C, R, MU, OMEGA = 1.0e-4, 0.05, 0.01, 100.0
GEOM = dict(clearance=C, radius=R, viscosity=MU, omega=OMEGA)


def _quad_forces(p_line, angle, rotation, width):
    """(F_x, F_y) = -int p_line(theta) (cos, sin) R dtheta * width, by adaptive quadrature over one
    turn split at psi = 0, pi (where the cavitated profiles have kinks). ~1e-12 relative
    (pressures here are 1e4-1e7 Pa, so the 1e-9 Pa rad absolute floor is negligible)."""
    pts = [angle - math.pi, angle, angle + math.pi]
    out = []
    for trig in (math.cos, math.sin):
        tot = 0.0
        for lo, hi in zip(pts[:-1], pts[1:]):
            tot += integrate.quad(lambda t: p_line(t) * trig(t), lo, hi, epsabs=1e-9,
                                  epsrel=1e-12, limit=200)[0]
        out.append(-R * width * tot)
    return out


@pytest.mark.parametrize("film", ["full", "half"])
@pytest.mark.parametrize("rotation", [1, -1])
@pytest.mark.parametrize("eps,angle", [(0.3, 0.4), (0.8, -2.0)])
def test_ocvirk_closed_form_matches_quadrature(film, rotation, eps, angle):
    L = 0.3 * R
    # axial integral by quadrature too (the closed form uses int (L^2/4 - z^2) dz = L^3/6)
    zint = integrate.quad(lambda z: 0.25 * L**2 - z**2, -0.5 * L, 0.5 * L)[0]

    def p_line(t):
        return float(an.ocvirk_pressure(t, 0.0, eps=eps, length=L, rotation=rotation,
                                        angle=angle, film=film, **GEOM)) / (0.25 * L**2)

    fx, fy = _quad_forces(p_line, angle, rotation, zint)
    f = an.ocvirk_forces(eps=eps, length=L, rotation=rotation, angle=angle, film=film, **GEOM)
    scale = f.load
    assert f.fx == pytest.approx(fx, abs=1e-10 * scale)
    assert f.fy == pytest.approx(fy, abs=1e-10 * scale)
    if film == "half":
        assert math.tan(f.attitude) == pytest.approx(
            math.pi * math.sqrt(1 - eps**2) / (4 * eps), rel=1e-12)


@pytest.mark.parametrize("film", ["full", "half"])
@pytest.mark.parametrize("rotation", [1, -1])
@pytest.mark.parametrize("eps,angle", [(0.3, 0.4), (0.7, 2.5)])
def test_sommerfeld_closed_form_matches_quadrature(film, rotation, eps, angle):
    L = 2.0 * R

    def p_line(t):
        return float(an.sommerfeld_pressure(t, eps=eps, rotation=rotation, angle=angle,
                                            film=film, **GEOM))

    fx, fy = _quad_forces(p_line, angle, rotation, L)
    f = an.sommerfeld_forces(eps=eps, length=L, rotation=rotation, angle=angle, film=film, **GEOM)
    assert f.fx == pytest.approx(fx, abs=1e-10 * f.load)
    assert f.fy == pytest.approx(fy, abs=1e-10 * f.load)
    if film == "full":
        assert f.attitude == pytest.approx(0.5 * math.pi, abs=1e-12)


def test_sommerfeld_pressure_solves_long_bearing_equation():
    # d/dzeta(h^3 dp/dzeta) = 6 mu Omega R^2 dh/dzeta, checked by finite differences (step 1e-4 rad,
    # truncation ~1e-8 relative; tolerance 1e-6 of the source term's scale).
    eps, a, rot = 0.6, 0.3, -1
    zeta = np.linspace(0.1, 6.1, 50)
    theta = a + rot * (zeta - math.pi)
    d = 1e-4

    def flux(zt):
        th = a + rot * (zt - math.pi)
        h = C * (1 + eps * np.cos(zt))
        dp = (an.sommerfeld_pressure(th + rot * d, eps=eps, rotation=rot, angle=a, **GEOM)
              - an.sommerfeld_pressure(th - rot * d, eps=eps, rotation=rot, angle=a, **GEOM)) / (2 * d)
        return h**3 * dp

    lhs = (flux(zeta + d) - flux(zeta - d)) / (2 * d)
    rhs = 6 * MU * OMEGA * R**2 * (-C * eps * np.sin(zeta))
    assert np.allclose(lhs, rhs, atol=1e-6 * np.max(np.abs(rhs)))
    assert theta.shape == zeta.shape


def test_frame_sign_case_ccw_rotation_downward_displacement():
    # Journal displaced straight down (a = -90 deg), ccw rotation. The converging film is the arc
    # the surface runs through towards the minimum film at the bottom: the left side (x < 0).
    # Positive pressure on the left pushes the journal towards +x, and the Ocvirk half film also
    # pushes it back up (+y, restoring). Check both by direct quadrature of the pressure.
    eps, a, L = 0.5, -0.5 * math.pi, 0.5 * R
    f = an.ocvirk_forces(eps=eps, length=L, rotation=1, angle=a, film="half", **GEOM)
    th = np.linspace(-math.pi, math.pi, 4001)
    p = an.ocvirk_pressure(th, 0.0, eps=eps, length=L, rotation=1, angle=a, **GEOM)
    assert np.all(p[np.cos(th) > 1e-9] == 0.0) and p[np.cos(th) < -1e-9].min() >= 0.0
    assert f.fx > 0.0 and f.fy > 0.0
    # and the 2-D solver agrees in sign and roughly in size (L/D = 0.25: short-bearing model error)
    res = r2.solve_plain(clearance=C, radius=R, length=L, viscosity=MU, omega=OMEGA,
                         y=-eps * C, n_theta=72, n_z=12)
    assert res.fx > 0.0 and res.fy > 0.0
    assert res.load == pytest.approx(f.load, rel=0.3)


def test_long_reynolds_boundary_conditions():
    # p(zeta_in) = 0 by construction; p(zeta_c) = int p' = 0 and p' (zeta_c) = 0 (Swift-Stieber).
    eps = 0.6
    f = an.long_reynolds_forces(eps=eps, length=R, **GEOM)
    zc = f.extra["cavitation_angle"]
    assert math.pi < zc < 2 * math.pi
    hc = 1 + eps * math.cos(zc)
    p_end = integrate.quad(lambda z: (1 + eps * math.cos(z) - hc) / (1 + eps * math.cos(z))**3,
                           0.0, zc, epsabs=1e-12, epsrel=0.0)[0]
    assert abs(p_end) < 1e-10
    # load lies between Gumbel (half Sommerfeld) and full Sommerfeld tangential force, attitude < 90
    g = an.sommerfeld_forces(eps=eps, length=R, film="half", **GEOM)
    s = an.sommerfeld_forces(eps=eps, length=R, film="full", **GEOM)
    assert g.f_perp < f.f_perp < s.f_perp
    assert 0.0 < f.attitude < 0.5 * math.pi


def test_long_reynolds_rotation_and_inlet():
    # Reversing rotation mirrors the force about the displacement line; moving the inlet downstream
    # of h_max (into the converging film) shortens the pressure arc and lowers the load.
    kw = dict(eps=0.7, length=R, angle=0.3, **GEOM)
    p, m = an.long_reynolds_forces(rotation=1, **kw), an.long_reynolds_forces(rotation=-1, **kw)
    assert m.f_eps == pytest.approx(p.f_eps, rel=1e-12)
    assert m.f_perp == pytest.approx(-p.f_perp, rel=1e-12)
    late = an.long_reynolds_forces(rotation=1, zeta_in=0.5, **kw)
    assert late.load < p.load


# ---- 2-D solver limits (cavitation off unless stated) ---------------------------------------

def _plain(L, eps, angle, p_cav, n_theta, n_z, rotation=1):
    return r2.solve_plain(clearance=C, radius=R, length=L, viscosity=MU, omega=OMEGA,
                          x=eps * C * math.cos(angle), y=eps * C * math.sin(angle),
                          rotation=rotation, cavitation_pressure=p_cav, n_theta=n_theta, n_z=n_z)


def _richardson_z(L, eps, angle, p_cav, n_theta, n_z):
    """2-D force (fx, fy) with the O(dz^2) axial grid error removed by Richardson (n_z, 2 n_z)."""
    a = _plain(L, eps, angle, p_cav, n_theta, n_z)
    b = _plain(L, eps, angle, p_cav, n_theta, 2 * n_z)
    return np.array([b.fx + (b.fx - a.fx) / 3, b.fy + (b.fy - a.fy) / 3])


def test_2d_tends_to_ocvirk_at_small_LD():
    # Cavitation off. The short-bearing model error is O((L/D)^2): measured -0.23 % at L/D = 0.05
    # for eps = 0.5. With the axial grid error removed (Richardson in n_z; theta error < 0.02 % at 240
    # cells) we require |error| < 0.4 % at L/D = 0.05, and the error ratio between L/D = 0.1 and 0.05
    # to be 4 +- 1 (quadratic approach to the Ocvirk limit).
    eps, a = 0.5, 0.7
    errs = []
    for LD in (0.1, 0.05):
        L = LD * 2 * R
        f2d = _richardson_z(L, eps, a, -math.inf, 240, 16)
        o = an.ocvirk_forces(eps=eps, length=L, angle=a, film="full", **GEOM)
        errs.append(np.hypot(*f2d) / o.load - 1.0)
        # full film: force exactly perpendicular to the displacement in both models
        assert f2d @ [math.cos(a), math.sin(a)] == pytest.approx(0.0, abs=1e-9 * o.load)
    assert abs(errs[1]) < 4e-3
    assert errs[0] / errs[1] == pytest.approx(4.0, abs=1.0)


def test_2d_with_cavitation_tends_to_half_ocvirk():
    # p_cav = 0: as L/D -> 0 the circumferential coupling vanishes and the bounded solution becomes
    # the pointwise clipped short-bearing pressure (the pi film). At L/D = 0.05, eps = 0.5: measured
    # deviation ~0.3 % (Ocvirk model error plus the rupture/reformation zones); tolerance 1 %.
    eps, a, L = 0.5, 0.7, 0.1 * R
    f2d = _richardson_z(L, eps, a, 0.0, 240, 16)
    o = an.ocvirk_forces(eps=eps, length=L, angle=a, film="half", **GEOM)
    assert f2d[0] == pytest.approx(o.fx, rel=1e-2)
    assert f2d[1] == pytest.approx(o.fy, rel=1e-2)


def _long_extrapolated(eps, a, p_cav, LDs=(8, 16), n_theta=120, per_D=8):
    """2-D force at L/D -> inf: the end-leakage deficit of a long bearing is an end boundary layer
    of fixed width, so F(L)/L = F_inf/L (1 - k D/L) + exponentially small terms. Extrapolate linearly
    in D/L from two lengths (L/D = 8, 16). For p_cav = 0 the film is a 360-degree pad from h_max
    (inlet at p = 0), as in the long-bearing Reynolds solution."""
    out = []
    for LD in LDs:
        L = LD * 2 * R
        if p_cav == 0.0:
            h, hd = r2.plain_film(clearance=C, x=eps * C * math.cos(a), y=eps * C * math.sin(a))
            res = r2.solve(h, hd, theta_start=a + math.pi, theta_end=a + 3 * math.pi, radius=R,
                           length=L, viscosity=MU, omega=OMEGA, cavitation_pressure=0.0,
                           n_theta=n_theta, n_z=per_D * LD)
        else:
            res = _plain(L, eps, a, p_cav, n_theta, per_D * LD)
        out.append(np.array([res.fx, res.fy]) / L)
    (f1, f2), (LD1, LD2) = out, LDs
    return (f2 * LD2 - f1 * LD1) / (LD2 - LD1)     # per unit length, at D/L = 0


def test_2d_tends_to_sommerfeld_at_large_LD():
    # Cavitation off, periodic. Extrapolated per-length force vs the Sommerfeld full film. Measured
    # extrapolated deviation 0.01 %; grid error (120 cells, 16 per D axially) ~0.05 %; tolerance 0.3 %.
    eps, a = 0.5, 0.7
    f = _long_extrapolated(eps, a, -math.inf)
    s = an.sommerfeld_forces(eps=eps, length=1.0, angle=a, film="full", **GEOM)
    assert f[0] == pytest.approx(s.fx, rel=3e-3)
    assert f[1] == pytest.approx(s.fy, rel=3e-3)


def test_2d_tends_to_long_reynolds_at_large_LD():
    # p_cav = 0, film from h_max: the extrapolated 2-D force vs the semi-analytic Swift-Stieber long
    # bearing. Measured deviation 0.02 %; the cavitated grid error is larger (rupture line), ~0.1 %;
    # tolerance 0.5 %.
    eps, a = 0.5, 0.7
    f = _long_extrapolated(eps, a, 0.0)
    lr = an.long_reynolds_forces(eps=eps, length=1.0, angle=a, **GEOM)
    assert f[0] == pytest.approx(lr.fx, rel=5e-3)
    assert f[1] == pytest.approx(lr.fy, rel=5e-3)


def test_bad_eccentricity_rejected():
    with pytest.raises(InputError, match="eps"):
        an.ocvirk_forces(eps=1.0, length=R, **GEOM)
    with pytest.raises(InputError, match="film"):
        an.sommerfeld_forces(eps=0.5, length=R, film="pi", **GEOM)


# ---- Hertz ------------------------------------------------------------------------------------

E_STEEL, NU = 2.07e11, 0.3


def test_hertz_relations_are_consistent():
    # Johnson (1985) sec. 4.2: a^2 = R d, f = 4 E* a^3/(3R), p0 = 3 f/(2 pi a^2).
    es, Rp = an.effective_modulus(E_STEEL, NU, E_STEEL, NU), 0.0127
    d = np.array([1e-7, 1e-6, 3e-5])
    f = an.hertz_force(d, e_star=es, radius=Rp)
    a = an.hertz_contact_radius(f, e_star=es, radius=Rp)
    assert np.allclose(a, np.sqrt(Rp * d), rtol=1e-12)
    assert np.allclose(f, 4 * es * a**3 / (3 * Rp), rtol=1e-12)
    assert np.allclose(an.hertz_peak_pressure(f, e_star=es, radius=Rp), 3 * f / (2 * math.pi * a**2),
                       rtol=1e-12)
    assert np.allclose(an.hertz_approach(f, e_star=es, radius=Rp), d, rtol=1e-12)
    # stiffness vs central difference (relative step 1e-6: truncation ~1e-12, round-off ~1e-10)
    k_fd = (an.hertz_force(d * (1 + 1e-6), e_star=es, radius=Rp)
            - an.hertz_force(d * (1 - 1e-6), e_star=es, radius=Rp)) / (2e-6 * d)
    assert np.allclose(an.hertz_stiffness(d, e_star=es, radius=Rp), k_fd, rtol=1e-8)


def test_hertz_steel_coefficient_and_separation():
    # identical steel bodies, nu = 0.3: (4/3) E* = (4/3) E / (2 (1 - nu^2)) = 0.7326 E (the 0.732 of Armentrout 2022, Eq. 4)
    es = an.effective_modulus(E_STEEL, NU, E_STEEL, NU)
    f = an.hertz_force(1e-6, e_star=es, radius=0.0254)
    assert f / (E_STEEL * math.sqrt(0.0254) * 1e-9) == pytest.approx(0.732, abs=1e-3)
    assert an.hertz_force(-1e-6, e_star=es, radius=0.0254) == 0.0
    assert an.hertz_stiffness(0.0, e_star=es, radius=0.0254) == 0.0
    # the design estimate: a 1-in steel sphere on a flat deflects about 1.3 mil at 1000 lbf (R = 1 in: the
    # figure fits a 1-in radius, 1.27 mil; a 1-in diameter would give 1.60 mil)
    d = an.hertz_approach(4448.22, e_star=es, radius=0.0254)
    assert d / 2.54e-5 == pytest.approx(1.3, abs=0.15)


def test_conformal_radius():
    assert an.conformal_radius(0.0127, 0.013) == pytest.approx(0.0127 * 0.013 / 0.0003, rel=1e-14)
    assert an.conformal_radius(0.0127, 1e9) == pytest.approx(0.0127, rel=1e-6)   # socket -> flat
    with pytest.raises(InputError):
        an.conformal_radius(0.013, 0.0127)
