"""Study `cavitation-sensitivity`: the cavitation pressure p_cav and the Table-1 bearing.

p_cav = 0 (Swift-Stieber, the case default), -0.1, -0.3, -1 bar and -inf (no cavitation): the
static equilibrium, synchronous coefficients, and the pivot loads of the unloaded pads (those facing
away from the load, e_r . W <= 0), because film suction is the mechanism that pulls pads off their
pivots. Reported per p_cav ("equilibrium" rows): Kxx, Kyy, Cxx, Cyy, e/C_b, attitude, minimum film,
every pad's pivot load, the unloaded pads' mean pivot load, the number of lifted pads and the
cavitated fraction of the film area (cells at p_cav / all cells; equal cell areas).

Exact properties used by the checks (derivations)
-------------------------------------------------
Per pad the film solves the LCP  u >= 0, A u - q >= 0, u.(A u - q) = 0  with u = P - p_cav and
q = b - p_cav A 1 (`tpjb.nonlinear.film`: A is an M-matrix with positive row sums A 1 > 0). Its
solution is the least element of the feasible set {u >= 0, A u >= q} (Cottle, Pang & Stone, *The
Linear Complementarity Problem*, 1992, sec. 3.11), so it increases with q. For p2 < p1 at fixed
film geometry, q2 = q1 + (p1 - p2) A 1 >= q1 gives u2 >= u1, i.e. P2 >= P1 - (p1 - p2); and
u1 + (p1 - p2) 1 is feasible for q2, so u2 <= u1 + (p1 - p2), i.e. P2 <= P1. Hence, cell by cell,

    0 <= P(p1) - P(p2) <= p1 - p2          (monotone, 1-Lipschitz in p_cav)            (1)

and {cells with u2 = 0} is a subset of {cells with u1 = 0} (cavitated set nested).          (2)
A pad without a cavitated cell at p1 keeps its pressure for every p2 < p1 (the same P is feasible
and complementary; the solution is unique).                                                  (3)

Checks (all at the fixed geometry of the p_cav = 0 equilibrium -- journal and pads frozen -- where
(1)-(3) are exact; tolerances are round-off of the active-set solver, whose comparisons carry a
1e-13 relative tolerance):
* ``pressure_monotone_violation``, ``pressure_lipschitz_violation``: the worst violation of (1) over
  a p_cav grid (0 ... -1 bar, 321 values) divided by the pressure scale; tolerance 1e-9.
* ``cavitated_set_not_nested``: cells cavitated at the lower p_cav but not at the higher; 0.
  So the cavitated area fraction falls monotonically as p_cav falls.
* ``force_lipschitz_ratio``: film forces are continuous in p_cav: by (1) |dF| <= |dp_cav| *
  sum |w| dA for any force F = sum P w dA; the worst ratio over neighbours of the grid; bound 1
  (+1e-9). The bound is attained (ratio -> 1) by a pad that is cavitated over its whole arc, whose
  pressure follows p_cav cell for cell; a jump would show as a ratio growing with the grid density.
* ``pad_load_increase``: by (1) and cos(theta - phi) > 0 on a pad of arc < 180 deg, every pad's
  radial film force (its pivot load at fixed geometry) cannot rise as p_cav falls; worst rise / W,
  tolerance 1e-12.
* ``capacity_decrease``: load capacity at fixed eccentricity. The upward film force on the journal
  is W_y = -sum int P sin(theta) dA. On a pad where sin(theta) > 0 throughout (above the x axis),
  lower P raises W_y; on a pad below it lowers W_y. The loaded pads (below) have no cavitated cell at
  p_cav = 0 (checked: ``loaded_pads_cavitated_cells``, 0), so by (3) they do not change, and W_y must
  not fall as p_cav falls: W(0) <= W(-0.1 bar) <= ... <= W(-inf). Worst fall / W; tolerance 1e-12.
* ``no_cavitation_limit``: once p_cav is below every pressure of the p_cav = -inf solution (here 2x
  its most negative pressure) the active set is empty and the problem is the p_cav = -inf one: at
  fixed geometry the forces agree to round-off (``no_cavitation_limit_film``, 1e-12 relative) and
  the equilibrium and synchronous coefficients to the solver tolerance
  (``no_cavitation_limit_equilibrium``: max relative difference of Kxx, Kyy, Cxx, Cyy, e/C_b;
  1e-6, the Newton tolerance 1e-9 amplified by the finite-difference coefficients).
The sensitivities themselves (how much suction changes K, C and the pad loads) are reported only.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from tpjb.linear import coefficients as co
from tpjb.nonlinear.bearing import Bearing
from tpjb.nonlinear.film import FilmModel
from tpjb.reference import cases
from tpjb.validation.plots import sensitivity as plots_sensitivity
from tpjb.validation.registry import StudyResult, check, study

BAR = 1.0e5
P_CAV_BAR = (0.0, -0.1, -0.3, -1.0, -math.inf)
P_CAV_EXTRA_BAR = (-0.03, -0.5, -2.0, -5.0)        # full version only, reported
GRID = 320
ROUNDOFF = 1e-9
FORCE_ROUNDOFF = 1e-12
EQ_TOL = 1e-6


def with_p_cav(bearing: Bearing, p_cav: float) -> Bearing:
    """The bearing with its lubricant's cavitation pressure set to p_cav [Pa] (-inf: no cavitation)."""
    return dataclasses.replace(bearing, lubricant=dataclasses.replace(
        bearing.lubricant, cavitation_pressure=p_cav))


def unloaded_pads(bearing: Bearing, load) -> np.ndarray:
    """Pads facing away from the static load W on the journal: e_r(phi_k) . W <= 0 (bool, n_pads)."""
    w = np.asarray(load, dtype=float)
    return np.array([math.cos(p) * w[0] + math.sin(p) * w[1] <= 0.0
                     for p in bearing.pivot_angles_rad])


def equilibrium_row(bearing: Bearing, speed: float, load) -> tuple[dict, object]:
    """(row, BearingPoint) of one p_cav: coefficients, equilibrium and pad loads (SI)."""
    pt = co.bearing_coefficients(bearing, speed, load)
    eq = pt.equilibrium
    res = FilmModel(bearing).evaluate(speed, np.r_[eq.journal, 0.0, 0.0],
                                      np.c_[eq.xi, eq.delta, np.zeros((bearing.n_pads, 2))])
    up = unloaded_pads(bearing, load)
    att = eq.attitude_angle
    row = {"kind": "equilibrium", "p_cav_bar": bearing.lubricant.cavitation_pressure / BAR,
           **{k: v for k, v in pt.reduced.as_dict().items() if k in ("kxx", "kyy", "cxx", "cyy")},
           "eccentricity_ratio": eq.eccentricity_ratio,
           "attitude_deg": math.degrees(att) if math.isfinite(att) else math.nan,
           "min_film": eq.min_film,
           "unloaded_pad_load": float(np.mean(eq.pivot_load[up])),
           "loaded_pad_load": float(np.mean(eq.pivot_load[~up])),
           "lifted_pads": int(np.sum(eq.lifted)),
           "cavitated_fraction": float(np.mean(res.cavitated)),
           "min_pressure_bar": float(np.min(res.pressure)) / BAR,
           **{f"pad{k}_load": float(v) for k, v in enumerate(eq.pivot_load)}}
    return row, pt


def frozen_state(bearing: Bearing, eq, whirl_radius: float = 0.0, speed: float = 0.0):
    """(journal (x, y, vx, vy), pads (n, 4)) at the equilibrium `eq`, the journal moving straight
    down (away from the upper pads) at Omega * whirl_radius [m/s]: the instant of a synchronous
    circular whirl orbit of that radius when it passes through the equilibrium point."""
    journal = np.r_[eq.journal, 0.0, -speed * whirl_radius]
    return journal, np.c_[eq.xi, eq.delta, np.zeros((bearing.n_pads, 2))]


def fixed_geometry(bearing: Bearing, speed: float, state, p_cav: float) -> dict:
    """Film at the frozen `state` (`frozen_state`) with cavitation pressure p_cav: pressures
    (n_pads, N) [Pa], cavitated (n_pads, N), radial forces (n_pads,), W_y = F_y on the journal [N],
    per-pad F_x, F_y, cell-centre angles."""
    res = FilmModel(with_p_cav(bearing, p_cav)).evaluate(speed, state[0], state[1])
    return {"p": res.pressure, "cav": res.cavitated, "fr": res.radial_force, "fy": res.journal_fy,
            "fx": res.journal_fx, "wy": float(res.force[1]), "theta": res.theta}


def _weights(bearing: Bearing, theta: np.ndarray) -> dict:
    """sum |w| dA per pad for w = cos(theta - phi) (F_r) and sin(theta) (F_y), dA = R dtheta 2L/3."""
    dth = bearing.pad_arc / theta.shape[1]
    da = bearing.radius * dth * 2.0 * bearing.length / 3.0
    phi = np.asarray(bearing.pivot_angles_rad)[:, None]
    return {"fr": np.sum(np.abs(np.cos(theta - phi)), axis=1) * da,
            "fy": np.sum(np.abs(np.sin(theta)), axis=1) * da}


def fixed_geometry_checks(bearing: Bearing, speed: float, state, load, label: str
                          ) -> tuple[dict, list]:
    """Metrics (1)-(3), the capacity ordering and the no-cavitation limit over a p_cav grid at a
    frozen `state`; table rows (kind "fixed geometry, <label>") for the p_cav values of the study."""
    w = float(np.hypot(*load))
    grid = np.linspace(0.0, -1.0 * BAR, GRID + 1)
    sols = [fixed_geometry(bearing, speed, state, p) for p in grid]
    scale = max(float(np.max(np.abs(s["p"]))) for s in sols)
    wts = _weights(bearing, sols[0]["theta"])
    mono = lip = nest = rise = ratio = 0.0
    for a, b, dp in ((sols[i], sols[i + 1], grid[i] - grid[i + 1]) for i in range(GRID)):
        d = a["p"] - b["p"]
        mono = max(mono, float(np.max(-d)) / scale)
        lip = max(lip, float(np.max(d - dp)) / scale)
        nest += float(np.sum(b["cav"] & ~a["cav"]))
        rise = max(rise, float(np.max(b["fr"] - a["fr"])) / w)
        ratio = max(ratio, float(np.max(np.abs(a["fr"] - b["fr"]) / (dp * wts["fr"]))),
                    float(np.max(np.abs(a["fy"] - b["fy"]) / (dp * wts["fy"]))))
    up = unloaded_pads(bearing, load)
    m = {"pressure_monotone_violation": mono, "pressure_lipschitz_violation": lip,
         "cavitated_set_not_nested": nest, "force_lipschitz_ratio": ratio,
         "pad_load_increase": rise,
         "loaded_pads_cavitated_cells": float(np.sum(sols[0]["cav"][~up]))}
    rows, caps = [], []
    for pb in P_CAV_BAR:
        s = fixed_geometry(bearing, speed, state, pb * BAR)
        caps.append(s["wy"])
        rows.append({"kind": f"fixed geometry, {label}", "p_cav_bar": pb, "load_capacity_Wy": s["wy"],
                     "cavitated_fraction": float(np.mean(s["cav"])),
                     "unloaded_pad_film_load": float(np.mean(s["fr"][up])),
                     **{f"pad{k}_film_load": float(v) for k, v in enumerate(s["fr"])}})
    m["capacity_decrease"] = max(0.0, max((caps[i] - caps[i + 1]) / w for i in range(len(caps) - 1)))
    m["capacity_gain_no_cavitation_pct"] = 100.0 * (caps[-1] - caps[0]) / caps[0]
    m["unloaded_pad_film_load_0bar"] = rows[0]["unloaded_pad_film_load"]
    m["unloaded_pad_film_load_1bar"] = rows[P_CAV_BAR.index(-1.0)]["unloaded_pad_film_load"]
    m["unloaded_pad_film_load_inf"] = rows[-1]["unloaded_pad_film_load"]
    inf = fixed_geometry(bearing, speed, state, -math.inf)
    p_big = 2.0 * min(float(np.min(inf["p"])), -1.0)
    big = fixed_geometry(bearing, speed, state, p_big)
    m["no_cavitation_limit_film"] = float(
        max(np.max(np.abs(big["fr"] - inf["fr"])), np.max(np.abs(big["fy"] - inf["fy"]))) / w)
    return m, rows


# metric suffix -> (tolerance, target); a metric without an entry is reported, not judged
JUDGED = {"pressure_monotone_violation": (ROUNDOFF, 0.0),
          "pressure_lipschitz_violation": (ROUNDOFF, 0.0),
          "cavitated_set_not_nested": (0.0, 0.0), "pad_load_increase": (FORCE_ROUNDOFF, 0.0),
          "loaded_pads_cavitated_cells": (0.0, 0.0), "capacity_decrease": (FORCE_ROUNDOFF, 0.0),
          "no_cavitation_limit_film": (FORCE_ROUNDOFF, 0.0),
          "force_lipschitz_ratio": (0.5 + ROUNDOFF, 0.5),         # 0 <= ratio <= 1 (+ round-off)
          "no_cavitation_limit_equilibrium": (EQ_TOL, 0.0)}


@study("cavitation-sensitivity", "Cavitation pressure 0 ... -1 bar, -inf on the Table-1 bearing: "
       "coefficients, unloaded pad loads; LCP monotonicity, continuity, no-cavitation limit",
       plot=plots_sensitivity.cavitation_sensitivity_figures)
def run(quick: bool = False) -> StudyResult:
    """Quick: equilibria at the Table-1 load (1000 lbf) for the five p_cav values; fixed-geometry
    checks at the equilibrium and at the squeeze instant of a 0.25 C_b synchronous whirl. Full: also
    the extra p_cav values, 3000 lbf static (the largest Table-1 rotating load as a static load) and
    a 0.5 C_b whirl."""
    case = cases.load("table1_bearing")
    base = case.bearing()
    speed = case.operating.speed
    load1 = np.asarray(case.operating.static_loads["example"], dtype=float)
    values = P_CAV_BAR if quick else tuple(sorted(P_CAV_BAR + P_CAV_EXTRA_BAR, reverse=True))
    loads = (("1000lbf", load1),) if quick else (("1000lbf", load1), ("3000lbf", 3.0 * load1))
    table, metrics, tol, tgt = [], {}, {}, {}

    def judge(prefix, m):
        for key, v in m.items():
            metrics[f"{prefix}_{key}"] = v
            if key in JUDGED:
                tol[f"{prefix}_{key}"], tgt[f"{prefix}_{key}"] = JUDGED[key]

    eq0 = None
    for ltag, load in loads:
        points = {}
        for pb in values:
            row, pt = equilibrium_row(with_p_cav(base, pb * BAR), speed, load)
            row["load"] = ltag
            table.append(row)
            points[pb] = (row, pt)
        if eq0 is None:
            eq0 = points[0.0][1].equilibrium
        r_inf = points[-math.inf][0]
        p_big = 2.0 * min(r_inf["min_pressure_bar"] * BAR, -1.0)
        r_big, _ = equilibrium_row(with_p_cav(base, p_big), speed, load)
        r_big.update(kind="equilibrium (p_cav = 2 x min pressure of -inf)", load=ltag)
        table.append(r_big)
        m = {"no_cavitation_limit_equilibrium": max(
            abs(r_big[k] - r_inf[k]) / abs(r_inf[k])
            for k in ("kxx", "kyy", "cxx", "cyy", "eccentricity_ratio"))}
        r0 = points[0.0][0]
        for pb in (-0.1, -0.3, -1.0, -math.inf):
            r = points[pb][0]
            tag = "inf" if not math.isfinite(pb) else f"{-pb:g}bar"
            for k in ("kyy", "cyy", "eccentricity_ratio"):
                m[f"{k}_change_pct_{tag}"] = 100.0 * (r[k] / r0[k] - 1.0)
            m[f"unloaded_pad_load_{tag}"] = r["unloaded_pad_load"]
            m[f"lifted_pads_{tag}"] = float(r["lifted_pads"])
        m["unloaded_pad_load_0bar"] = r0["unloaded_pad_load"]
        m["cavitated_fraction_0bar"] = r0["cavitated_fraction"]
        frac = [points[pb][0]["cavitated_fraction"] for pb in values]
        m["cavitated_fraction_rises"] = float(sum(1 for a, b in zip(frac, frac[1:]) if b > a))
        judge(f"eq{ltag}", m)
    c = base.set_clearance
    states = [("static", 0.0), ("squeeze25", 0.25 * c)] + ([] if quick else [("squeeze50", 0.5 * c)])
    for label, radius in states:
        state = frozen_state(base, eq0, radius, speed)
        m, rows = fixed_geometry_checks(base, speed, state, load1, label)
        table += rows
        judge(label, m)
    ok, msg = check(metrics, tol, tgt)
    head = (f"static 1000 lbf: {100 * metrics['eq1000lbf_cavitated_fraction_0bar']:.3g} % of the "
            f"film cavitated at p_cav = 0, Kyy {metrics['eq1000lbf_kyy_change_pct_inf']:+.2g} % "
            f"without cavitation; 0.25 C_b whirl instant: unloaded pads' film load "
            f"{metrics['squeeze25_unloaded_pad_film_load_0bar']:.4g} N at p_cav = 0, "
            f"{metrics['squeeze25_unloaded_pad_film_load_1bar']:.4g} N at -1 bar, "
            f"{metrics['squeeze25_unloaded_pad_film_load_inf']:.4g} N without cavitation")
    return StudyResult(name="cavitation-sensitivity", passed=ok, metrics=metrics, tolerances=tol,
                       targets=tgt, table=table, message=f"{msg}. {head}")
