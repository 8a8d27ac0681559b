"""A machine's synchronous response by the transient and by the linear model, about the same
static equilibrium: the check that the two models agree where the motion is small.

    synchronous_comparison(speed, amount, case, run_time, cutoff_factor, cavitation_pressure, inlet)
        -> [row per bearing]

Transient: `machine_runs.steady_run` at constant speed with the unbalance `amount` [kg m] at the
impeller, started on the linearised machine's synchronous orbit about its Newton static
equilibrium, run `run_time` (at least 20 revolutions); the synchronous component of each
journal's motion relative to its housing over the last revolution (64 phase-locked samples: the
DFT bin 1 is exact for a periodic orbit), X = (2/s) sum_j z_j e^{-i Omega t_j}, and the same over
the revolution before (`last_rev_change`: how far the orbit still moves). Linear:
`tpjb.linear.statespace.unbalance_response` of the full FE rotor and casing with each bearing as
the Schur-reduced pad-DOF impedance Z_r(Omega) of `tpjb.linear.coefficients` (exact for
synchronous harmonic motion), each bearing linearised about its static equilibrium under the
static load the transient's films carry at its equilibrium, with the pads' own weight as in the
transient (`pad_gravity`), so that the two statics coincide. Between the two, the transient's own
linearisation: its synchronous state (j Omega I - J) Y = F about the same equilibrium
(`tpjb.linear.machine_statics.synchronous_state`, the state the run starts on), journal rows
Y_j = y(0) - y_eq - j (y(T/4) - y_eq); it differs from the linear route only by the transient's
modal truncation, so a transient that departs from both is nonlinear (or unsettled), not
inconsistent.

A row per bearing: speed_rpm, bearing, orbit_nl_pct (largest |X| as % of the set clearance C_b),
amp_err_x / amp_err_y (|X_nl| / |X_lin| - 1), phase_err_x_deg / phase_err_y_deg (arg X_nl / X_lin),
mean_err (largest journal position difference of the two equilibria / C_b), last_rev_change
(|X - X_prev| / |X|), jacobian_vs_linear (max over x, y of |Y_j / X_lin - 1|), static_load_N (x, y),
revolutions. Used by studies `linear-vs-nonlinear`
and `compressor-suction`.
"""

from __future__ import annotations

import math

import numpy as np

from tpjb.linear.coefficients import bearing_coefficients
from tpjb.linear.machine_statics import synchronous_state
from tpjb.linear.statespace import unbalance_at, unbalance_response
from tpjb.nonlinear.machine_system import MP_PAD_G
from tpjb.reference.units import OZ_IN, RPM
from tpjb.validation.pipeline.machine_runs import (machine_case, machine_equilibrium,
                                                   machine_system, steady_run)
from tpjb.validation.pipeline.request import as_request


def synchronous_comparison(speed: float, amount: float = 2 * OZ_IN,
                           case: str = "compressor_alternate", run_time: float = 2.0,
                           cutoff_factor: float = 80.0,
                           cavitation_pressure: float | None = None, inlet=None) -> list[dict]:
    """Per bearing (rows, module docstring): transient vs linear synchronous journal response at
    `speed` [rad/s] for an impeller unbalance `amount` [kg m]; the transient runs at least
    `run_time` [s] (and 20 revolutions) with its modes cut at `cutoff_factor` x the speed;
    `case`: a case or a run request (`request.RunRequest`, loaded once for both routes);
    cavitation_pressure, inlet: the `machine_runs.machine_case` what-ifs, applied to both routes."""
    req = as_request(case, cavitation_pressure, inlet)
    y0, _ = machine_equilibrium(req, speed, cutoff_factor=cutoff_factor)
    quiet = machine_system(req, speed, (), None, cutoff_factor)
    quiet.rhs(0.0, y0)
    loads = [-blk.force[:2].copy() for blk in quiet.blocks]
    journals = quiet.journal_positions(y0)
    mc = machine_case(req)
    mach = mc.machine
    g_pad = float(quiet.mp[MP_PAD_G])             # the pads' own weight, as in the transient
    points = [bearing_coefficients(sup.bearing, speed, w, pad_gravity=g_pad)
              for sup, w in zip(mach.bearings, loads)]
    unb = unbalance_at(mach, "impeller", amount)
    lin = unbalance_response(mach, [unb], [speed],
                             impedance=lambda w: [p.full.reduced_impedance(w) for p in points])
    forced = machine_system(req, speed, (unb,), None, cutoff_factor)
    jac_y = (quiet.journal_positions(synchronous_state(forced, quiet, y0)) - journals
             - 1j * (quiet.journal_positions(synchronous_state(forced, quiet, y0,
                                                               0.5 * math.pi / speed))
                     - journals))
    revs = max(20, int(run_time * speed / (2 * math.pi)))
    r = steady_run(req, amount, speed, revs, cutoff_factor=cutoff_factor)
    s = 64
    ph = np.exp(-1j * speed * r.t[-s:])
    ph0 = np.exp(-1j * speed * r.t[-2 * s:-s])
    rows = []
    for b, (sup, p) in enumerate(zip(mach.bearings, points)):
        C = sup.bearing.set_clearance
        X = 2.0 / s * (r.journal[-s:, 2 * b:2 * b + 2] * ph[:, None]).sum(axis=0)
        Xp = 2.0 / s * (r.journal[-2 * s:-s, 2 * b:2 * b + 2] * ph0[:, None]).sum(axis=0)
        L = lin.relative[0, b]
        amp = np.abs(X) / np.abs(L) - 1.0
        phase = np.degrees(np.angle(X / L))
        rows.append({"speed_rpm": speed / RPM, "bearing": sup.name,
                     "orbit_nl_pct": 100 * float(np.max(np.abs(X))) / C,
                     "amp_err_x": float(amp[0]), "amp_err_y": float(amp[1]),
                     "phase_err_x_deg": float(phase[0]), "phase_err_y_deg": float(phase[1]),
                     "mean_err": float(np.max(np.abs(p.equilibrium.journal - journals[b])) / C),
                     "last_rev_change": float(np.max(np.abs(X - Xp)) / np.max(np.abs(X))),
                     "jacobian_vs_linear": float(np.max(np.abs(jac_y[b] / L - 1.0))),
                     "static_load_N": loads[b].tolist(), "revolutions": revs})
    return rows
