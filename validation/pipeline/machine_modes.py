"""The least-stable mode of a machine by the transient's own equations: the rightmost oscillatory
eigenvalue of the Jacobian of the machine right-hand side at its Newton static equilibrium.

    MODES_CUTOFF_FACTOR                  modal cut-off of these evaluations, x the speed
    rightmost_mode(ms, y) -> (lambda, vector)
    transient_mode(case, speed, cavitation_pressure=None) -> (system, y_eq, lambda, vector)

lambda = sigma + i omega [1/s] (sigma > 0: growing); the vector is the eigenvector in the
machine's state layout (`tpjb.nonlinear.machine_system`). The Jacobian is the structured forward
difference of `tpjb.nonlinear.machine_derivatives` at the equilibrium `machine_runs.
machine_equilibrium` finds by Newton on the transient's statics (`tpjb.linear.machine_statics`);
an equilibrium that Newton does not reach is a `SimulationError` (a damped settle would not give
the stationary point the eigenvalues belong to). The modal rotor is cut at the model's own
default (`machine_system.DEFAULT_CUTOFF_FACTOR` x the speed), not at the validation runs' cheaper
`machine_runs.MACHINE_CUTOFF_FACTOR`: a stability comparison with the linear model needs the
response the finer cut-off holds. Used by the stability studies and the film-suction what-if.
"""

from __future__ import annotations

import numpy as np

from tpjb.linear.machine_statics import jacobian_modes
from tpjb.nonlinear.errors import SimulationError
from tpjb.nonlinear.machine_system import DEFAULT_CUTOFF_FACTOR
from tpjb.reference.units import RPM
from tpjb.validation.pipeline.machine_runs import machine_equilibrium, machine_system
from tpjb.validation.pipeline.request import as_request

MODES_CUTOFF_FACTOR = DEFAULT_CUTOFF_FACTOR


def rightmost_mode(ms, y) -> tuple[complex, np.ndarray]:
    """(eigenvalue, eigenvector) of the transient's Jacobian at y with the largest real part among
    the oscillatory ones (Im > 1e-6 of the largest |lambda|: leaves out the exact zeros of dry
    pads)."""
    lam, vec = jacobian_modes(ms, y)
    k = int(np.flatnonzero(lam.imag > 1e-6 * np.abs(lam).max())[0])   # rightmost first
    return complex(lam[k]), vec[:, k]


def transient_mode(case, speed: float, cavitation_pressure: float | None = None):
    """(system, equilibrium state, eigenvalue, eigenvector) of the rightmost oscillatory
    eigenvalue of the transient's Jacobian at its Newton equilibrium at `speed` [rad/s]
    (`case`: a case or a run request; cavitation_pressure [Pa, gauge]: the
    `machine_runs.machine_case` what-if)."""
    req = as_request(case, cavitation_pressure)
    ms = machine_system(req, speed, cutoff_factor=MODES_CUTOFF_FACTOR)
    y, info = machine_equilibrium(req, speed, cutoff_factor=MODES_CUTOFF_FACTOR)
    if not (info["converged"] and info["method"].startswith("Newton")):
        raise SimulationError(f"{req.name} at {speed / RPM:.0f} rpm: the Newton statics of the "
                              f"machine did not converge ({info['method']}), so its modes are "
                              "not defined; try a nearer speed or check the case's bearings")
    lam, vec = rightmost_mode(ms, y)
    return ms, y, lam, vec
