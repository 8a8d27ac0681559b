"""Study `rotor-beam`: FE beam frequencies against the analytic Euler-Bernoulli and Timoshenko values.

A uniform solid steel shaft (L = 1.0 m, D = 0.10 m, L/D = 10, stocky enough that shear and rotary
inertia lower the 4th free-free frequency by about 17 %) is meshed with n equal Timoshenko
elements (`tpjb.nonlinear.rotor`). Free-free: the planar free-free problem (4 rigid-body modes
excluded); pinned-pinned: both end deflections fixed. References (`tpjb.reference.analytic_rotor`):
Timoshenko pinned-pinned closed form, Timoshenko free-free exact transfer-matrix roots, and the
Euler-Bernoulli values of a slender beam (L/D = 100, where shear and rotary inertia lower the
first four frequencies by 0.03-0.25 %, so the FE model must approach the EB formula).

Metrics and tolerances
* max relative error of the first 4 free-free and 4 pinned-pinned Timoshenko frequencies at
  n = 40 elements: <= 0.5 % (an accuracy target at a practical mesh: 0.5 % is 12 rpm at the
  compressor's 2450 rpm first critical, below the uncertainty of its reconstructed rotor; the O(h^2)
  error at 40 elements, about 0.1 %, sits inside it);
* the same against Euler-Bernoulli for the slender beam: <= 0.5 % (the physical EB/Timoshenko
  difference of up to 0.25 % is inside this budget);
* observed order of convergence p from the log-log slope of the error of the 2nd free-free mode
  over n = 8..64: the element's shear strain is constant per element, so the eigenvalue error is
  O(h^2) for a shear-deformable beam (O(h^4) in the Euler-Bernoulli limit); target 2, |p - 2| <= 0.3.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import eigh

from tpjb.nonlinear.rotor import Material, Rotor, ShaftElement, assemble, planar_modes, shear_coefficient
from tpjb.reference import analytic_rotor as ar
from tpjb.validation.registry import StudyResult, check, study

N_MODES = 4


def fe_frequencies(length: float, diameter: float, n_elements: int, boundary: str,
                   material: Material = Material()) -> np.ndarray:
    """First N_MODES flexural frequencies [rad/s] of the FE beam ('free' or 'pinned')."""
    rotor = Rotor("beam", tuple(ShaftElement(length / n_elements, diameter, material=material)
                                for _ in range(n_elements)))
    m = assemble(rotor)
    if boundary == "free":
        om, _ = planar_modes(m.planar_M, m.planar_K, m.station_z)
        return om[2:2 + N_MODES]
    keep = [i for i in range(2 * rotor.n_stations) if i not in (0, 2 * n_elements)]
    lam = eigh(m.planar_K[np.ix_(keep, keep)], m.planar_M[np.ix_(keep, keep)], eigvals_only=True)
    return np.sqrt(lam[:N_MODES])


def analytic(length: float, diameter: float, boundary: str, theory: str,
             material: Material = Material()) -> np.ndarray:
    E, G, rho = material.youngs_modulus, material.shear_modulus, material.density
    if theory == "eb":
        return ar.euler_bernoulli(length, diameter, E, rho, N_MODES, boundary)
    kappa = shear_coefficient(diameter, 0.0, material.poisson)
    f = ar.timoshenko_free if boundary == "free" else ar.timoshenko_pinned
    return f(length, diameter, E, G, rho, kappa, N_MODES)


@study("rotor-beam", "FE Timoshenko beam vs analytic EB/Timoshenko frequencies (free-free, pinned-pinned)")
def rotor_beam(quick: bool = False) -> StudyResult:
    L, D = 1.0, 0.10
    table, metrics = [], {}
    for boundary in ("free", "pinned"):
        ref = analytic(L, D, boundary, "timoshenko")
        fe = fe_frequencies(L, D, 40, boundary)
        err = fe / ref - 1.0
        metrics[f"timoshenko_{boundary}_max_rel_error"] = float(np.max(np.abs(err)))
        ref_eb = analytic(L, D / 10, boundary, "eb")
        fe_eb = fe_frequencies(L, D / 10, 40, boundary)
        metrics[f"eb_slender_{boundary}_max_rel_error"] = float(np.max(np.abs(fe_eb / ref_eb - 1.0)))
        for i in range(N_MODES):
            table.append({"case": f"{boundary}-{boundary} L/D=10", "mode": i + 1, "n_elements": 40,
                          "analytic_hz": ref[i] / (2 * np.pi), "fe_hz": fe[i] / (2 * np.pi),
                          "rel_error": err[i],
                          "eb_hz": analytic(L, D, boundary, "eb")[i] / (2 * np.pi)})
    ns = (8, 16, 32) if quick else (8, 16, 32, 64)
    ref2 = analytic(L, D, "free", "timoshenko")[1]
    errs = []
    for n in ns:
        e = abs(fe_frequencies(L, D, n, "free")[1] / ref2 - 1.0)
        errs.append(e)
        table.append({"case": "convergence free-free mode 2", "mode": 2, "n_elements": n, "rel_error": e})
    order = -np.polyfit(np.log(ns), np.log(errs), 1)[0]
    metrics["observed_order"] = float(order)
    tol = {"timoshenko_free_max_rel_error": 5e-3, "timoshenko_pinned_max_rel_error": 5e-3,
           "eb_slender_free_max_rel_error": 5e-3, "eb_slender_pinned_max_rel_error": 5e-3,
           "observed_order": 0.3}
    targets = {"observed_order": 2.0}
    ok, msg = check(metrics, tol, targets)
    return StudyResult(name="rotor-beam", passed=ok, metrics=metrics, tolerances=tol, targets=targets,
                       table=table, message=msg)
