"""Study `step-convergence`: the Table-1 orbit does not change when the integration step is halved.

The transient integrator (`tpjb.nonlinear.integrate`, L-stable Rosenbrock 2(3) with error control)
sets its step from the local error estimate, err ~ h^3; `Tolerance.halved()` divides the error
target by 8 and the largest step by 2, which halves the step. Each rotating load is run twice from
the same static equilibrium for the same number of revolutions, at the default tolerance and at the
halved one, and the last revolution is compared:

* ``orbit_change_<F>`` = |r_max(h/2) / r_max(h) - 1| (largest journal radius) and
  ``halfpp_change_<F>`` (largest half peak-to-peak excursion): tolerance 0.005 (the orbit studies
  report orbit sizes and pivot loads to about three figures; a result that moves by less than 0.5 %
  when the step is halved is converged at that precision; the measured changes are ~1e-5);
* ``pivot_change_<F>`` = |P_max(h/2) / P_max(h) - 1|, peak pivot load over all pads (includes the
  rattle spikes at closure): tolerance 0.005;
* ``spike_change_<F>`` = the largest |S_k(h/2) / S_k(h) - 1| over the pads with a rattle spike S_k
  (first local maximum of the pivot load after a closure, `results.orbit_summary`): shows the
  closures are resolved by the accepted steps; tolerance 0.005 (0 when no pad separates);
* ``step_ratio_error_<F>`` = |mean step(h) / mean step(h/2) - 2| / 2: shows that the halved run
  really used half the step, tolerance 0.25 (the step follows the error estimate, whose ratio is
  2 only asymptotically; a quarter of the factor still means 'about half').

Reported (not judged): the fast eigenvalues of the system at the static equilibrium
(``lambda_max_abs`` [1/s], largest |eigenvalue| of the finite-difference Jacobian), the mean and
smallest accepted steps, and ``explicit_stability_ratio`` = mean step * |lambda_max| / 2.785 (how many
times the classical RK4 stability limit the implicit method's mean step is; > 1 means an explicit
method would have been unstable at that step).
quick: 2000 lbf only, 6 revolutions; full: 1000, 2000, 3000 lbf, 10 revolutions.
"""

from __future__ import annotations

import numpy as np

from tpjb.nonlinear.integrate import Tolerance
from tpjb.nonlinear.results import orbit_summary
from tpjb.nonlinear.runs import run_orbit
from tpjb.reference.units import LBF
from tpjb.validation.pipeline.bearing_runs import static_equilibrium, table1_system
from tpjb.validation.registry import StudyResult, check, study

RK4_REAL_LIMIT = 2.785  # |h lambda| limit of classical RK4 on the negative real axis


def fast_eigenvalues(system, y0) -> np.ndarray:
    """Eigenvalues [1/s] of the Jacobian at y0, sorted by decreasing modulus."""
    ev = np.linalg.eigvals(system.jacobian(0.0, y0))
    return ev[np.argsort(-np.abs(ev))]


def _run(system, y0, revolutions, tol):
    r = run_orbit(system, y0, revolutions=revolutions, min_revolutions=revolutions,
                  periodic_tol=1e-300, samples_per_rev=360, tolerance=tol, progress=False)
    s = orbit_summary(r, 1)
    solver = r.metadata["solver"]
    mean_step = solver["t_end_s"] / solver["steps"]
    return s, mean_step, r


def compare(rotating_lbf: float, revolutions: int, tol: Tolerance = Tolerance()) -> dict:
    """Metrics of one rotating load (see module docstring)."""
    system = table1_system(rotating_lbf * LBF)
    y0, _ = static_equilibrium(system)
    a, step_a, ra = _run(system, y0, revolutions, tol)
    b, step_b, rb = _run(system, y0, revolutions, tol.halved())
    pa, pb = max(a["peak_pivot_load"]), max(b["peak_pivot_load"])
    spikes = [abs(sb / sa - 1.0) for sa, sb in zip(a["rattle_spike"], b["rattle_spike"]) if sa > 0]
    return {
        "orbit_change": abs(b["max_radius"] / a["max_radius"] - 1.0),
        "halfpp_change": abs(b["half_pp"] / a["half_pp"] - 1.0),
        "pivot_change": abs(pb / pa - 1.0),
        "spike_change": max(spikes, default=0.0),
        "step_ratio_error": abs(step_a / step_b - 2.0) / 2.0,
        "mean_step_s": step_a, "mean_step_halved_s": step_b,
        "max_radius": a["max_radius"], "half_pp": a["half_pp"], "peak_pivot_N": pa,
        "steps_per_rev": ra.metadata["solver"]["steps"] / revolutions,
        "wall_s": ra.timing.get("wall_s", np.nan) + rb.timing.get("wall_s", np.nan),
    }


@study("step-convergence", "Table-1 orbit and peak pivot load change < 0.5 % when the step is halved")
def run(quick: bool = False) -> StudyResult:
    loads = (2000.0,) if quick else (1000.0, 2000.0, 3000.0)
    revolutions = 6 if quick else 10
    system = table1_system(0.0)
    y0, _ = static_equilibrium(system)
    ev = fast_eigenvalues(system, y0)
    lam = float(np.abs(ev[0]))
    metrics = {"lambda_max_abs": lam,
               "lambda_fast_real_1": float(ev[0].real), "lambda_fast_real_2": float(ev[1].real)}
    tolerances = {}
    table = []
    for F in loads:
        m = compare(F, revolutions)
        tag = f"{int(F)}lbf"
        for k in ("orbit_change", "halfpp_change", "pivot_change", "spike_change"):
            metrics[f"{k}_{tag}"] = m[k]
            tolerances[f"{k}_{tag}"] = 0.005
        metrics[f"step_ratio_error_{tag}"] = m["step_ratio_error"]
        tolerances[f"step_ratio_error_{tag}"] = 0.25
        metrics[f"mean_step_{tag}_s"] = m["mean_step_s"]
        metrics[f"explicit_stability_ratio_{tag}"] = m["mean_step_s"] * lam / RK4_REAL_LIMIT
        table.append({"rotating_load_lbf": F, **m})
    passed, msg = check(metrics, tolerances)
    return StudyResult("step-convergence", passed, metrics=metrics, tolerances=tolerances,
                       table=table, message=msg)
