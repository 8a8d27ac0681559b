"""Study `coeff-fixed-geometry`: a plain short journal (no pad DOFs: the tilt-locked limit) against
closed-form short-bearing (Ocvirk) coefficients.

Closed form (independent of the 1-D film code). Short-bearing Reynolds, d/dz(h^3/(12 mu) dp/dz) =
g(theta), g = (U/2) dh/ds + dh/dt, p(+-L/2) = 0, gives p = -(6 mu / h^3)(L^2/4 - z^2) g, and with
cavitation at p_cav = 0 (Gumbel) p is set to 0 where g > 0. The force on the journal is
F = -int int p e_r R dtheta dz = mu R L^3 int_{g<0} g e_r / h^3 dtheta.
* Stiffness: K = -dF/d(x, y) of `tpjb.reference.analytic.ocvirk_forces(film="half")` (the closed
  form above integrated by Ocvirk), by central differences with step 1e-6 C (the closed form is
  smooth: truncation ~1e-12, roundoff ~1e-10 relative).
* Damping: dh/dt = -(vx cos theta + vy sin theta) enters g linearly; the moving cavitation boundary
  contributes nothing because p = 0 there, so C_ij = -dF_i/dv_j = mu R L^3 int_{g<0} e_i e_j / h^3
  dtheta (e = (cos theta, sin theta)), a single quadrature (scipy quad, rtol 1e-12) over the
  pressure half of the film; e.g. C_rr = mu R L^3 pi (1 + 2 eps^2) / (2 C^3 (1 - eps^2)^(5/2)),
  C_tt = mu R L^3 pi / (2 C^3 (1 - eps^2)^(3/2)) in the eccentricity frame.
The 1-D model: a kind="plain" bearing (one periodic film, only journal DOFs) at L/D = 0.05, its
equilibrium under a load that puts the Ocvirk journal at eps = 0.5, coefficients by the same
perturbation code as the tilting pads, closed forms evaluated at the 1-D equilibrium position.
Tolerances: the 1-D model differs from Ocvirk by the circumferential pressure flow, relatively
~ (L/D)^2 (times an eps-dependent factor of order 1 to 4), i.e. 0.25 - 1 % at L/D = 0.05, plus the
finite-volume error (second order, 720 cells; the cavitation boundary falls inside a cell, first
order in the cell size for derivatives, ~0.3 %). Tolerance 2 % of the largest coefficient of each
kind, and 1 % on the eccentricity ratio (`eps_error`, |eps_1d - eps_ocvirk|). At L/D = 0.1
(`*_LD0.1`, reported) the errors should be about four times larger: a check that the difference is
the short-bearing truncation and not a bug.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate, optimize

from tpjb.linear import coefficients as co
from tpjb.nonlinear.bearing import Bearing, Lubricant, Pivot
from tpjb.reference import analytic
from tpjb.validation.registry import StudyResult, check, study

D, C, MU = 0.127, 1.016e-4, 0.02068
SPEED = 3600 * math.pi / 30
EPS = 0.5
COEFF_TOL = 0.02
EPS_TOL = 0.01


def _bearing(ld, cells):
    return Bearing("short plain journal", 1, D, ld * D, 2 * math.pi, C, Lubricant(MU),
                   kind="plain", pivot=Pivot(kind="rigid"), cells=cells)


def _forces(b, x, y):
    e = math.hypot(x, y)
    f = analytic.ocvirk_forces(eps=e / C, clearance=C, radius=b.radius, length=b.length,
                               viscosity=MU, omega=SPEED, rotation=b.rotation,
                               angle=math.atan2(y, x), film="half")
    return np.array([f.fx, f.fy])


def ocvirk_coefficients(b, x, y):
    """(K, C) 2x2 of the short bearing (module docstring), journal at (x, y) [m]."""
    h = 1e-6 * C
    K = np.zeros((2, 2))
    for j, d in enumerate((np.array([h, 0]), np.array([0, h]))):
        K[:, j] = -(_forces(b, x + d[0], y + d[1]) - _forces(b, x - d[0], y - d[1])) / (2 * h)
    a = math.atan2(y, x)
    eps = math.hypot(x, y) / C
    Cm = np.zeros((2, 2))
    # pressure (g < 0) where rotation * sin(theta - a) < 0
    lo, hi = (a - math.pi, a) if b.rotation == 1 else (a, a + math.pi)
    for i in range(2):
        for j in range(2):
            def f(th, i=i, j=j):
                e = (math.cos(th), math.sin(th))
                return e[i] * e[j] / (C * (1 - eps * math.cos(th - a))) ** 3
            Cm[i, j] = MU * b.radius * b.length**3 * integrate.quad(f, lo, hi, epsrel=1e-12)[0]
    return K, Cm


def _ocvirk_eps(b, load):
    def res(e):
        return analytic.ocvirk_forces(eps=e, clearance=C, radius=b.radius, length=b.length,
                                      viscosity=MU, omega=SPEED, film="half").load - load
    return optimize.brentq(res, 1e-6, 0.999, xtol=1e-14)


def compare(ld, cells):
    b = _bearing(ld, cells)
    w = analytic.ocvirk_forces(eps=EPS, clearance=C, radius=b.radius, length=b.length,
                               viscosity=MU, omega=SPEED, film="half").load
    p = co.bearing_coefficients(b, SPEED, (0.0, -w))
    x, y = p.equilibrium.journal
    K, Cm = ocvirk_coefficients(b, x, y)
    r = p.reduced
    return {"k_error": float(np.max(np.abs(r.K - K)) / np.max(np.abs(K))),
            "c_error": float(np.max(np.abs(r.C - Cm)) / np.max(np.abs(Cm))),
            "eps_error": abs(p.equilibrium.eccentricity_ratio - _ocvirk_eps(b, w)),
            "row": {"L_over_D": ld, "eps_1d": p.equilibrium.eccentricity_ratio,
                    **{f"{k}_1d": v for k, v in r.as_dict().items()},
                    "kxx_ocvirk": K[0, 0], "kxy_ocvirk": K[0, 1], "kyx_ocvirk": K[1, 0],
                    "kyy_ocvirk": K[1, 1], "cxx_ocvirk": Cm[0, 0], "cxy_ocvirk": Cm[0, 1],
                    "cyx_ocvirk": Cm[1, 0], "cyy_ocvirk": Cm[1, 1]}}


@study("coeff-fixed-geometry", "plain short journal: perturbed coefficients vs closed-form Ocvirk")
def run(quick: bool = False) -> StudyResult:
    metrics, tols, table = {}, {}, []
    cells = 360 if quick else 720
    for ld in ((0.05,) if quick else (0.05, 0.1)):
        c = compare(ld, cells)
        suffix = "" if ld == 0.05 else f"_LD{ld:g}"
        for k in ("k_error", "c_error", "eps_error"):
            metrics[k + suffix] = c[k]
            if not suffix:
                tols[k] = EPS_TOL if k == "eps_error" else COEFF_TOL
        table.append(c["row"])
    ok, msg = check(metrics, tols)
    return StudyResult(name="coeff-fixed-geometry", passed=ok, metrics=metrics,
                       tolerances=tols, table=table, message=msg)
