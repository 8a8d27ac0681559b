"""Study `table1-orbits`: steady orbits of the Table-1 bearing under 1000, 2000, 3000 lbf rotating load.

Armentrout 2022, Table 1 bearing (case `table1_bearing`: 4-pad LBP, 3600 rpm, 1000 lbf static load,
rigid journal of 1000 lbm), started at its static equilibrium with the synchronous rotating load
switched on at t = 0 and run until periodic (orbit change between consecutive revolutions below
1e-4 C_b, twice) or 40 revolutions. Reported per load (last revolution, `results.orbit_summary`):
orbit size both ways as % of the set clearance -- the largest distance of the journal centre from
the bearing centre, and half the largest peak-to-peak excursion over all directions -- and per pad:
fraction of the revolution with the pivot unloaded, closures (impacts) per revolution, peak pivot
load, peak at closure (rattle spike: the impact peak, i.e. the first local maximum of the pivot
load after a closure, taken at the integrator's accepted steps; the largest over the revolution's
closures), the spike's excess over the film's radial load on the pad at that instant (the pad's
inertial part of the impact; what a massless, quasi-static pad would not carry) and the minimum
film thickness.

Measured (full run, 40 revolutions max): after every closure the pivot load rises smoothly (the
squeeze film cushions the re-contact; the pad mode is overdamped), so each episode's first local
maximum is also its largest, and the spike equals the peak pivot load on every pad that
separates; the excess over the film load is below 7 lbf (0.1 %) at 3000 lbf. Pads 0 and 3 at
2000-3000 lbf show two closures per revolution: a brief touch (about 30 lbf) and the main episode.

Judged (each an error with its tolerance):
* ``periodicity_<F>``: last change of the orbit between revolutions / C_b <= 1e-4 (the run reached
  its periodic state);
* ``force_balance_<F>``: |mean film force over the last revolution + W| / |W| <= 1e-3. Over one
  period of a periodic orbit the journal's momentum returns to its value, so the mean film force
  must carry exactly the static load (the rotating load averages to zero over the 360 uniform,
  phase-locked samples); what remains is the sampling of the film force's harmonics (spectrally
  small) and the residual non-periodicity, both far below 1e-3;
* ``monotonic_error``: the number of times an orbit measure (max radius, half peak-to-peak, peak
  pivot load) fails to grow with the rotating load: 0 (a larger synchronous load on the same
  bearing must give a larger orbit and pivot load).
quick: 1000 and 3000 lbf, at most 16 revolutions.
"""

from __future__ import annotations

import numpy as np

from tpjb.nonlinear.results import orbit_summary
from tpjb.reference.units import LBF, MIL
from tpjb.validation.pipeline.bearing_runs import orbit_from_equilibrium, table1_system
from tpjb.validation.registry import StudyResult, check, study

PERIODIC_TOL = 1e-4


def orbit(rotating_lbf: float, revolutions: int = 40):
    """(TransientResult, orbit_summary) of the Table-1 bearing at `rotating_lbf`."""
    system = table1_system(rotating_lbf * LBF)
    r = orbit_from_equilibrium(system, revolutions=revolutions, min_revolutions=6,
                               periodic_tol=PERIODIC_TOL, samples_per_rev=360, progress=False)
    return r, orbit_summary(r, 1)


def force_balance(result, static_load) -> float:
    """|mean film force over the last revolution + W| / |W|."""
    s = int(result.metadata["samples_per_rev"])
    f = result.film_force[-s:].mean(axis=0)
    w = np.asarray(static_load)
    return float(np.hypot(*(f + w)) / np.hypot(*w))


@study("table1-orbits", "Table-1 bearing steady orbits, pivot unloading and rattle at 1-3 klbf rotating load")
def run(quick: bool = False) -> StudyResult:
    loads = (1000.0, 3000.0) if quick else (1000.0, 2000.0, 3000.0)
    revolutions = 16 if quick else 40
    metrics, tolerances, table = {}, {}, []
    sizes = []
    for F in loads:
        r, s = orbit(F, revolutions)
        tag = f"{int(F)}lbf"
        metrics[f"periodicity_{tag}"] = r.metadata["periodicity"]
        tolerances[f"periodicity_{tag}"] = PERIODIC_TOL
        w = r.metadata["input"]["static_load_N"]
        metrics[f"force_balance_{tag}"] = force_balance(r, w)
        tolerances[f"force_balance_{tag}"] = 1e-3
        metrics[f"max_radius_pct_{tag}"] = 100 * s["max_radius"]
        metrics[f"half_pp_pct_{tag}"] = 100 * s["half_pp"]
        metrics[f"peak_pivot_lbf_{tag}"] = max(s["peak_pivot_load"]) / LBF
        metrics[f"min_film_mil_{tag}"] = min(s["min_film"]) / MIL
        sizes.append((s["max_radius"], s["half_pp"], max(s["peak_pivot_load"])))
        for k in range(r.n_pads):
            table.append({
                "rotating_load_lbf": F, "pad": k,
                "pivot_angle_deg": float(np.degrees(table1_system().block.phi[k])),
                "orbit_max_radius_pct": 100 * s["max_radius"], "orbit_half_pp_pct": 100 * s["half_pp"],
                "unloaded_fraction": s["unloaded_fraction"][k],
                "impacts_per_rev": s["impacts_per_rev"][k],
                "peak_pivot_lbf": s["peak_pivot_load"][k] / LBF,
                "rattle_spike_lbf": s["rattle_spike"][k] / LBF,
                "spike_excess_lbf": s["spike_excess"][k] / LBF,
                "min_pivot_lbf": s["min_pivot_load"][k] / LBF,
                "min_film_mil": s["min_film"][k] / MIL,
                "revolutions_run": r.metadata["revolutions"],
                "wall_s": r.timing.get("wall_s", np.nan)})
    sizes = np.array(sizes)
    metrics["monotonic_error"] = float(np.sum(np.diff(sizes, axis=0) <= 0))
    tolerances["monotonic_error"] = 0.0
    passed, msg = check(metrics, tolerances)
    return StudyResult("table1-orbits", passed, metrics=metrics, tolerances=tolerances,
                       table=table, message=msg)
