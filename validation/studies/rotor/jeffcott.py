"""Study `rotor-jeffcott`: unbalance response (amplitude and phase vs speed) of a Jeffcott rotor
through `tpjb.linear.statespace` (python-control `control.ss` models, one per speed, evaluated at
j Omega) against the closed form of `tpjb.reference.analytic_rotor.jeffcott_response`.

Model: a short symmetric rotor (2 Timoshenko elements of 0.25 m, D = 0.1 m) made effectively
rigid (E x 1e4, so the shaft is ~4e5 times stiffer than the bearings) and light (density 1 kg/m^3),
a disk of 50 kg at the middle station with the unbalance m e = 1e-4 kg m there, and two identical
bearings at the ends (k = 5e6 N/m, c = 2e3 N s/m each) on rigid ground. By symmetry the central
unbalance excites only the rigid translation: a Jeffcott rotor with m = total mass, k = 2 k_b,
c = 2 c_b (damping ratio ~0.045). Speeds: 0.2 to 3 times the critical sqrt(k/m).

Metrics and tolerances
* max relative amplitude error at the disk: <= 1e-4 (the residual shaft flexibility, ~3e-6 of the
  bearing compliance, is amplified near resonance by Q ~ 11: ~3e-5 < 1e-4);
* max phase error [rad] at the disk: <= 1e-4 (same reason);
* journal orbit: max |semi_minor / semi_major - 1| at a bearing and max |Y + i X| / |X| at the disk
  <= 1e-6 (isotropic: circular forward orbit, y lagging x by 90 degrees; round-off only);
* backward orbits: 0.
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.linear.statespace import unbalance_response
from tpjb.nonlinear.rotor import (BearingSupport, Disk, Machine, Material, Rotor, ShaftElement, Unbalance,
                                  rotor_mass)
from tpjb.reference.analytic_rotor import jeffcott_response
from tpjb.validation.registry import StudyResult, check, study

KB, CB, M_DISK, ME = 5e6, 2e3, 50.0, 1e-4


def jeffcott_machine() -> Machine:
    mat = Material(density=1.0, youngs_modulus=2.07e15)
    rotor = Rotor("jeffcott", (ShaftElement(0.25, 0.1, material=mat), ShaftElement(0.25, 0.1, material=mat)),
                  disks=(Disk(1, M_DISK, 0.5, 0.8, name="disk"),))
    bearings = tuple(BearingSupport(n, s, stiffness=(KB, KB), damping=(CB, CB)) for n, s in (("left", 0), ("right", 2)))
    return Machine("jeffcott", rotor, bearings, stations={"disk": 1})


@study("rotor-jeffcott", "Jeffcott rotor unbalance response (python-control) vs closed form")
def rotor_jeffcott(quick: bool = False) -> StudyResult:
    machine = jeffcott_machine()
    m = rotor_mass(machine.rotor)
    wn = math.sqrt(2 * KB / m)
    speeds = wn * np.linspace(0.2, 3.0, 15 if quick else 141)
    res = unbalance_response(machine, [Unbalance(1, ME)], speeds, method="control", rotor_damping=0.0)
    amp, ph = jeffcott_response(speeds, m, 2 * KB, 2 * CB, ME)
    X = res.stations[:, 1, 0]
    Y = res.stations[:, 1, 1]
    amp_err = np.abs(np.abs(X) / amp - 1.0)
    ph_err = np.abs(np.angle(X * np.exp(-1j * ph)))
    # y lags x by 90 degrees for a forward circular orbit: Y = -i X
    major, minor, _, fwd = res.orbit("left")
    metrics = {"max_amplitude_rel_error": float(np.max(amp_err)), "max_phase_error_rad": float(np.max(ph_err)),
               "max_orbit_ellipticity": float(np.max(np.abs(minor / major - 1.0))),
               "max_y_vs_x_error": float(np.max(np.abs(Y + 1j * X) / np.abs(X))),
               "backward_orbits": float(np.sum(~fwd))}
    tol = {"max_amplitude_rel_error": 1e-4, "max_phase_error_rad": 1e-4, "max_orbit_ellipticity": 1e-6,
           "max_y_vs_x_error": 1e-6, "backward_orbits": 0.0}
    table = [{"speed_ratio": s / wn, "analytic_amplitude_m": a, "model_amplitude_m": abs(x),
              "analytic_phase_deg": math.degrees(p), "model_phase_deg": math.degrees(np.angle(x))}
             for s, a, p, x in zip(speeds, amp, ph, X)]
    targets = {}
    ok, msg = check(metrics, tol, targets)
    return StudyResult(name="rotor-jeffcott", passed=ok, metrics=metrics, tolerances=tol, targets=targets,
                       table=table, message=msg)
