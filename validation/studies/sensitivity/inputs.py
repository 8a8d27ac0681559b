"""Study `input-sensitivity`: one-at-a-time sensitivity of the Table-1 synchronous coefficients.

The Table-1 bearing (3600 rpm, 1000 lbf down, the case-file pivot) is recomputed with one input
changed at a time: set clearance -10 / +10 % (preload kept), viscosity -10 / +10 %, preload 0.1 and
0.3 (0.2 given), pad thickness 0.5, 1.0, 1.25 in (0.75 chosen), pad density x0.5 and x2 (pad mass
and inertia scale with it), pivot offset 0.6 (0.5 given) and cells 20 / 80 (40 used; 160 in the full
version). Each row reports the synchronous Kxx, Kyy, Cxx, Cyy, their change from the baseline in %,
e/C_b, minimum film, and the Sommerfeld-scaled K C_b / W and C C_b Omega / W. The sensitivities are
reported, not judged. Pass/fail rests on exact invariants of the model equations, which hold
whatever the code computes elsewhere, so they are strong tests of the whole chain (film, pivot,
pad inertia, equilibrium, coefficients, reduction):

* ``speed_viscosity_invariance_<lam>``: Omega -> Omega / lam, mu -> lam mu, pad density -> lam^2 rho.
  The film depends on mu U and mu hdot only (Reynolds: the flow terms scale with 1/mu, the sources
  with U and hdot), so the static state is unchanged, the film stiffness K (~ mu Omega) is unchanged
  and the damping C (~ mu) is multiplied by lam; with omega = Omega / lam the impedance
  K + i omega C - omega^2 M is unchanged when M -> lam^2 M. Hence the equilibrium and the reduced
  K are identical and the reduced C is lam times the baseline. Metric: max relative difference
  over Kxx, Kxy, Kyx, Kyy, C / lam (all four), e/C_b, h_min and the pad loads; lam = 2 (binary: the
  products are exact, so the result should be bit-identical) and lam = 1.37; tolerance 1e-9
  (round-off amplified by the Newton iterations and central differences; a broken scaling is O(lam - 1)).
* ``load_viscosity_invariance_<lam>``: W -> lam W, mu -> lam mu, pivot moduli -> lam E (Hertz force
  at a given approach ~ E*), pad density -> lam rho. All forces scale by lam at the same positions,
  so the Sommerfeld number and e/C_b are unchanged, K and C scale by lam, and omega^2 M scales by
  lam with M: the dimensionless K C_b / W and C C_b Omega / W are unchanged. Metric and tolerance as above.
* ``clearance_similarity_invariance``: C_b -> lam C_b (preload kept, so C_p scales too) with
  mu -> lam^2 mu at fixed W and Omega: S = (R/C_b)^2 mu N L D / W is unchanged. In the film equation
  h -> lam h makes the conductances h^3 / mu, the Couette term U h and the leakage h^3 / mu all scale
  by lam, so the pressure at homologous positions (journal and pad translations x lam, tilts x lam)
  is unchanged: e/C_b, h_min / C_b and the pad loads are unchanged and K C_b / W, C C_b Omega / W are
  unchanged, provided the pivot approach scales by lam (Hertz coefficient x lam^-3/2, i.e. the moduli
  x lam^-3/2) and the pad inertia is negligible (pad mass 1e-9 kg, inertia 1e-12 kg m^2 in both: the
  geometric pad mass depends on C_p itself). lam = 1.25; tolerance 1e-9.
* ``zero_frequency_thickness_invariance``: the film sees the pad tilt only through (R + t) delta
  together with the tangential journal motion (bearing.py), and pad inertia does not act at zero
  frequency, so the zero-frequency reduced K(0), C(0) and the static state do not depend on the pad
  thickness t or density. Metric: max relative difference of K(0), C(0) over the thickness and
  density variants; tolerance 1e-6 (each equilibrium is converged to 1e-9 in its own tilt
  coordinate, and K, C are central differences with ~1e-8 noise).
* ``cells_change_40_80``: grid convergence of the film (a numerical check): the relative change
  of Kxx, Kyy, Cxx, Cyy, e/C_b between 40 cells (the case file) and 80; tolerance 1 %, an order below
  the input uncertainties studied here (5-30 %). The observed order log2(|q20 - q40| / |q40 - q80|)
  is reported (2 expected for the second-order finite volumes, less where the cavitation boundary
  or a lifting pad moves by whole cells).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from tpjb.linear import coefficients as co
from tpjb.nonlinear.bearing import Bearing
from tpjb.reference import cases
from tpjb.reference.units import INCH
from tpjb.validation.plots import sensitivity as plots_sensitivity
from tpjb.validation.registry import StudyResult, check, study

INVARIANCE_TOL = 1e-9
ZERO_FREQ_TOL = 1e-6
CELLS_TOL = 0.01
COEFFS = ("kxx", "kyy", "cxx", "cyy")
MASSLESS = {"pad_mass": 1e-9, "pad_inertia": 1e-12}


def _lub(b: Bearing, **kw) -> Bearing:
    return dataclasses.replace(b, lubricant=dataclasses.replace(b.lubricant, **kw))


def _moduli(b: Bearing, factor: float) -> Bearing:
    p = b.pivot
    return dataclasses.replace(b, pivot=dataclasses.replace(
        p, modulus=p.modulus * factor, housing_modulus=p.housing_modulus * factor))


def variants(b: Bearing, quick: bool = False) -> list[tuple[str, str, Bearing]]:
    """[(input, value label, Bearing)]: the one-at-a-time changes of the module docstring."""
    r = dataclasses.replace
    mu = b.lubricant.viscosity
    out = [("set clearance", "-10 %", r(b, set_clearance=0.9 * b.set_clearance)),
           ("set clearance", "+10 %", r(b, set_clearance=1.1 * b.set_clearance)),
           ("viscosity", "-10 %", _lub(b, viscosity=0.9 * mu)),
           ("viscosity", "+10 %", _lub(b, viscosity=1.1 * mu)),
           ("preload", "0.1", r(b, preload=0.1)),
           ("preload", "0.3", r(b, preload=0.3)),
           ("pad thickness", "0.5 in", r(b, pad_thickness=0.5 * INCH)),
           ("pad thickness", "1.0 in", r(b, pad_thickness=1.0 * INCH)),
           ("pad density", "x0.5", r(b, pad_density=0.5 * b.pad_density)),
           ("pad density", "x2", r(b, pad_density=2.0 * b.pad_density)),
           ("pivot offset", "0.6", r(b, pivot_offset=0.6)),
           ("cells", "20", r(b, cells=20)),
           ("cells", "80", r(b, cells=80))]
    if not quick:
        out += [("pad thickness", "1.25 in", r(b, pad_thickness=1.25 * INCH)),
                ("cells", "160", r(b, cells=160))]
    return out


def point(b: Bearing, speed: float, load) -> dict:
    """Synchronous and zero-frequency reduced coefficients and the equilibrium summary (SI)."""
    pt = co.bearing_coefficients(b, speed, load)
    eq = pt.equilibrium
    z = pt.full.reduce(0.0)
    w = float(np.hypot(*load))
    d = {**pt.reduced.as_dict(), "eccentricity_ratio": eq.eccentricity_ratio,
         "min_film": eq.min_film, "pad_loads": eq.pivot_load.copy(),
         "k0": z.K.copy(), "c0": z.C.copy(), "K": pt.reduced.K.copy(), "C": pt.reduced.C.copy()}
    d["kyy_dimensionless"] = d["kyy"] * b.set_clearance / w
    d["cyy_dimensionless"] = d["cyy"] * b.set_clearance * speed / w
    return d


def _rel(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def _compare(p, q, k_factor: float, c_factor: float, length_factor: float = 1.0) -> float:
    """Max relative difference between state p and q scaled back by the invariance's factors."""
    return max(_rel(p["K"] / k_factor, q["K"]), _rel(p["C"] / c_factor, q["C"]),
               abs(p["eccentricity_ratio"] - q["eccentricity_ratio"]) / q["eccentricity_ratio"],
               abs(p["min_film"] / length_factor - q["min_film"]) / q["min_film"],
               _rel(p["pad_loads"] / (k_factor * length_factor), q["pad_loads"]))


def invariance_metrics(b: Bearing, speed: float, load, base: dict) -> dict:
    """The three exact scaling invariants of the module docstring."""
    m = {}
    for lam in (2.0, 1.37):
        tag = f"{lam:g}".replace(".", "p")
        v = _lub(dataclasses.replace(b, pad_density=b.pad_density * lam**2), viscosity=b.lubricant.viscosity * lam)
        m[f"speed_viscosity_invariance_{tag}"] = _compare(point(v, speed / lam, load), base, 1.0, lam)
        v = _moduli(_lub(dataclasses.replace(b, pad_density=b.pad_density * lam),
                         viscosity=b.lubricant.viscosity * lam), lam)
        m[f"load_viscosity_invariance_{tag}"] = _compare(
            point(v, speed, lam * np.asarray(load)), base, lam, lam)
    lam = 1.25
    light = dataclasses.replace(b, **MASSLESS)
    ref = point(light, speed, load)
    v = _moduli(_lub(dataclasses.replace(light, set_clearance=lam * b.set_clearance),
                     viscosity=b.lubricant.viscosity * lam**2), lam**-1.5)
    m["clearance_similarity_invariance"] = _compare(point(v, speed, load), ref, 1.0 / lam,
                                                    1.0 / lam, lam)
    return m


@study("input-sensitivity", "One-at-a-time sensitivity of the Table-1 coefficients to clearance, "
       "viscosity, preload, pad thickness/density, offset, cells; exact scaling invariants",
       plot=plots_sensitivity.input_sensitivity_figures)
def run(quick: bool = False) -> StudyResult:
    case = cases.load("table1_bearing")
    b = case.bearing()
    speed = case.operating.speed
    load = np.asarray(case.operating.static_loads["example"], dtype=float)
    base = point(b, speed, load)

    def row(name, value, p):
        r = {"input": name, "value": value,
             **{k: p[k] for k in COEFFS + ("eccentricity_ratio", "min_film",
                                           "kyy_dimensionless", "cyy_dimensionless")}}
        for k in COEFFS:
            r[f"{k}_change_pct"] = 100.0 * (p[k] / base[k] - 1.0)
        return r

    table = [row("baseline", "Table 1 + case file", base)]
    pts = {}
    for name, value, bb in variants(b, quick):
        p = point(bb, speed, load)
        pts[(name, value)] = p
        table.append(row(name, value, p))
    metrics = invariance_metrics(b, speed, load, base)
    zf = [pts[k] for k in pts if k[0] in ("pad thickness", "pad density")]
    metrics["zero_frequency_thickness_invariance"] = max(
        max(_rel(p["k0"], base["k0"]), _rel(p["c0"], base["c0"])) for p in zf)
    q20, q80 = pts[("cells", "20")], pts[("cells", "80")]
    keys = COEFFS + ("eccentricity_ratio",)
    metrics["cells_change_40_80"] = max(abs(q80[k] - base[k]) / abs(q80[k]) for k in keys)
    orders = [math.log2(abs(q20[k] - base[k]) / abs(base[k] - q80[k])) for k in keys
              if abs(base[k] - q80[k]) > 0]
    metrics["cells_observed_order_min"] = min(orders) if orders else math.nan
    if not quick:
        q160 = pts[("cells", "160")]
        metrics["cells_change_80_160"] = max(abs(q160[k] - q80[k]) / abs(q160[k]) for k in keys)
    for name in dict.fromkeys(n for n, _ in pts):
        if name == "cells":
            continue
        for k in ("kyy", "cyy"):
            metrics[f"swing_{k}_{name.replace(' ', '_')}_pct"] = max(
                abs(r[f"{k}_change_pct"]) for r in table if r["input"] == name)
    tol = {k: INVARIANCE_TOL for k in metrics if k.endswith(("_2", "_1p37", "similarity_invariance"))}
    tol["zero_frequency_thickness_invariance"] = ZERO_FREQ_TOL
    tol["cells_change_40_80"] = CELLS_TOL
    ok, msg = check(metrics, tol)
    swings = sorted(((v, k) for k, v in metrics.items() if k.startswith("swing_kyy")), reverse=True)
    head = ", ".join(f"{k[len('swing_kyy_'):-4].replace('_', ' ')} {v:.1f} %" for v, k in swings[:4])
    return StudyResult(name="input-sensitivity", passed=ok, metrics=metrics, tolerances=tol,
                       table=table, message=f"{msg}. Largest Kyy swings: {head}")
