"""Study `step-convergence`: the Table-1 orbit does not change when the integration step is halved,
on both integrator paths.

The transient integrator (`tpjb.nonlinear.integrate`) sets its step from the local error estimate.
On the reference path (L-stable Rosenbrock 2(3), ode23s, the default) err ~ h^3; on the fast path
(`integrator="fast"`: ROS34PW2, an L-stable Rosenbrock-W 3(2) pair with the Jacobian kept over
several steps, predictive step control and dense-output records, the `integrate` docstring "The
fast path") the embedded estimate is also err ~ h^3. For both, `Tolerance.halved()` divides the
error target by 8 and the largest step by 2, which halves the step. Each rotating load is run on
each path twice from the same static equilibrium for the same number of revolutions, at the
default tolerance and at the halved one, and the last revolution is compared:

* ``orbit_change_<F>`` = |r_max(h/2) / r_max(h) - 1| (largest journal radius) and
  ``halfpp_change_<F>`` (largest half peak-to-peak excursion): tolerance 0.005 (the orbit studies
  report orbit sizes and pivot loads to about three figures; a result that moves by less than 0.5 %
  when the step is halved is converged at that precision; the measured changes are ~1e-5);
* ``pivot_change_<F>`` = |P_max(h/2) / P_max(h) - 1|, peak pivot load over all pads (includes the
  rattle spikes at closure): tolerance 0.005;
* ``spike_change_<F>`` = the largest |S_k(h/2) / S_k(h) - 1| over the pads with a rattle spike S_k
  (first local maximum of the pivot load after a closure, `results.orbit_summary`): shows the
  closures are resolved by the accepted steps; tolerance 0.005 (0 when no pad separates). A pad
  whose pivot separates in one run of the pair but not in the other, where its least pivot load
  is at most MARGINAL_LOAD (2e-3) of its peak, is left out and counted in ``marginal_pads_<F>``
  (reported): whether such a pivot touches zero is not decided at the integrators' precision
  (their pivot-load errors at the default tolerance reach 1.3e-3 of the largest load); measured:
  the fast path at the default tolerance separates Table-1 pads whose least load on the
  reference path is 0.36 N (2000 lbf, of a 14 kN peak) and 4e-4 N (1000 lbf), the halved run
  does not;
* ``step_ratio_error_<F>`` = |mean step(h) / mean step(h/2) - 2| / 2: shows that the halved run
  really used half the step, tolerance 0.25 (the step follows the error estimate, whose ratio is
  2 only asymptotically; a quarter of the factor still means 'about half');
* the same five for the fast path, named with the suffix ``_fast`` (``orbit_change_<F>_fast``,
  ...), judged at the same tolerances (the same precision of the reported results; the same
  h^3 estimate, so the same factor 2 of the step).

Reported (not judged): ``fast_vs_reference_<F>`` = |r_max(fast) / r_max(reference) - 1| at the
default tolerance (the two paths' difference on the orbit size; at the same rtol the fast path's
error is the larger one, `integrate` docstring); the fast eigenvalues of the system at the static
equilibrium (``lambda_max_abs`` [1/s], largest |eigenvalue| of the finite-difference Jacobian),
the mean accepted steps (``mean_step_<F>_s``, ``mean_step_<F>_fast_s``), and
``explicit_stability_ratio_<F>`` (and ``_fast``) = mean step * |lambda_max| / 2.785 (how many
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


def _run(system, y0, revolutions, tol, integrator="reference"):
    r = run_orbit(system, y0, revolutions=revolutions, min_revolutions=revolutions,
                  periodic_tol=1e-300, samples_per_rev=360, tolerance=tol, progress=False,
                  integrator=integrator)
    s = orbit_summary(r, 1)
    solver = r.metadata["solver"]
    mean_step = solver["t_end_s"] / solver["steps"]
    return s, mean_step, r


# the judged metrics of each path (module docstring) and their tolerances
JUDGED = {"orbit_change": 0.005, "halfpp_change": 0.005, "pivot_change": 0.005,
          "spike_change": 0.005, "step_ratio_error": 0.25}
PATH_SUFFIX = {"reference": "", "fast": "_fast"}
# a pad whose pivot separates in one run of a pair and whose least pivot load in the other is at
# most this fraction of its peak is marginal (module docstring): above the larger of the two
# paths' pivot-load errors on the Table-1 orbit at the default tolerance (fast path 1.3e-3 of the
# largest load, reference path 1.9e-4: README performance notes)
MARGINAL_LOAD = 2e-3


def compare(rotating_lbf: float, revolutions: int, tol: Tolerance = Tolerance(),
            integrator: str = "reference", start=None) -> dict:
    """Metrics of one rotating load on one integrator path (see module docstring); start: the
    (system, y0) of that load, default built here (the static equilibrium)."""
    if start is None:
        system = table1_system(rotating_lbf * LBF)
        y0, _ = static_equilibrium(system)
    else:
        system, y0 = start
    a, step_a, ra = _run(system, y0, revolutions, tol, integrator)
    b, step_b, rb = _run(system, y0, revolutions, tol.halved(), integrator)
    pa, pb = max(a["peak_pivot_load"]), max(b["peak_pivot_load"])
    spikes, marginal = [], 0
    for k, (sa, sb) in enumerate(zip(a["rattle_spike"], b["rattle_spike"])):
        if sa <= 0:
            continue
        if sb <= 0 and b["min_pivot_load"][k] <= MARGINAL_LOAD * b["peak_pivot_load"][k]:
            marginal += 1         # separates in one run only, within the paths' accuracy of 0
            continue
        spikes.append(abs(sb / sa - 1.0))
    return {
        "integrator": integrator,
        "orbit_change": abs(b["max_radius"] / a["max_radius"] - 1.0),
        "halfpp_change": abs(b["half_pp"] / a["half_pp"] - 1.0),
        "pivot_change": abs(pb / pa - 1.0),
        "spike_change": max(spikes, default=0.0),
        "marginal_pads": marginal,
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
        tag = f"{int(F)}lbf"
        system_f = table1_system(F * LBF)
        start = (system_f, static_equilibrium(system_f)[0])
        by_path = {}
        for path, suffix in PATH_SUFFIX.items():
            m = by_path[path] = compare(F, revolutions, integrator=path, start=start)
            for k, tol_k in JUDGED.items():
                metrics[f"{k}_{tag}{suffix}"] = m[k]
                tolerances[f"{k}_{tag}{suffix}"] = tol_k
            metrics[f"mean_step_{tag}{suffix}_s"] = m["mean_step_s"]
            metrics[f"marginal_pads_{tag}{suffix}"] = m["marginal_pads"]
            metrics[f"explicit_stability_ratio_{tag}{suffix}"] = (m["mean_step_s"] * lam
                                                                  / RK4_REAL_LIMIT)
            table.append({"rotating_load_lbf": F, **m})
        metrics[f"fast_vs_reference_{tag}"] = abs(by_path["fast"]["max_radius"]
                                                  / by_path["reference"]["max_radius"] - 1.0)
    passed, msg = check(metrics, tolerances)
    return StudyResult("step-convergence", passed, metrics=metrics, tolerances=tolerances,
                       table=table, message=msg)
