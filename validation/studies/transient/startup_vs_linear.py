"""Study `startup-vs-linear`: is a startup ramp quasi-steady, and does it converge to the linear
unbalance response as the ramp rate goes to zero?

Question. `tpjb startup` sweeps the speed at a finite rate (the README uses 300 rpm/s) and reads
the response per revolution. Reading that as "the response at this speed" needs the ramp to be
quasi-steady. A sweep through a lightly damped resonance lags and flattens the peak. To first
order in the rate alpha the lag is linear in it (adiabatic expansion), A(Omega; alpha) = A_qs(Omega)
+ alpha A_1(Omega) + O(alpha^2), and A_qs is the steady synchronous response.

Test. The alternate-bearing compressor (stable; pivots stay loaded) with a small impeller
unbalance (1 oz in: orbit about 1 % of C_b, the linear regime of `linear-vs-nonlinear`), swept
through its first response peak (about 3300 rpm) at alpha and alpha / 2 with the full transient
(`machine_runs.startup_run`, modal cut-off 80 x top speed). Per revolution: half the
peak-to-peak journal motion (the larger of x and y, `results.speed_response`) at each bearing,
interpolated onto a common speed grid inside the window. Reference: the linear pad-DOF response
at the same speeds (`tpjb.linear.padded_system.unbalance_response_pad_dofs`: max(|X|, |Y|)),
assembled separately (bearing-by-bearing perturbation, full FE rotor).

Metrics (errors normalised by the linear peak of that bearing, so that small amplitudes away from
the peak do not dominate):
* err_rate, err_half: largest |A_ramp - A_lin| at alpha and alpha / 2 (reported: this is the
  ramp's lag, what "quasi-steady" means in numbers);
* rate_order = log2(err_rate / err_half): the lag must be first order in the rate; judged
  |order - 1| <= 0.3 (a second-order term of relative size alpha A_2 / A_1 ~ 0.3 shifts the
  observed order by ~0.2 at this sweep parameter, alpha / (zeta omega)^2 ~ 0.3);
* err_extrapolated: largest |(2 A_half - A_rate) - A_lin| (Richardson extrapolation to zero
  rate); judged <= 2 %, the linear-vs-nonlinear bound: what is left is the modal truncation
  (<= 1 %, machine_system DEFAULT_CUTOFF_FACTOR), the amplitude nonlinearity at 1 % C_b (~0.2 %,
  linear-vs-nonlinear onset study) and the O(alpha^2) remainder;
* peak speeds of both ramps and of the linear response (reported).
The first 0.7 s of each ramp are left out: the unbalance is applied as a step at the start speed,
and its free transient must die out first. The least-damped mode decays at about 6.9 1/s
(alternate bearings, 4000 rpm, `instability-growth` routine), so e^-4.8 = 0.8 % of the start
transient is left.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from tpjb.linear.statespace import unbalance_at
from tpjb.nonlinear.results import speed_response
from tpjb.reference.units import MIL, OZ_IN, RPM
from tpjb.validation.pipeline.machine_runs import machine_case, startup_run
from tpjb.validation.plots.transient import startup_linear_figures
from tpjb.validation.registry import StudyResult, check, study

CASE = "compressor_alternate"
UNBALANCE = 1.0 * OZ_IN
SKIP_TIME = 0.7               # s of free transient left out at the start of a ramp
CUTOFF_FACTOR = 80.0


@dataclass(frozen=True)
class RampCurves:
    """The study's result for its figure, per bearing (every 4th point of the common grid):
    speed_rpm {bearing: (n,)}, and curves {bearing: {label: (n,) half pk-pk [mil]}} with the labels
    "linear", "ramp_<rate>", "ramp_<rate/2>" and "extrapolated" (2 A_half - A_rate)."""

    speed_rpm: dict
    curves: dict


def ramp_response(start_rpm: float, end_rpm: float, rate_rpm_s: float, cells: int | None):
    """(speeds [rad/s], half_pp (n_rev, n_b) [m]) of one startup, first SKIP_TIME s left out."""
    r = startup_run(CASE, UNBALANCE, start_rpm * RPM, end_rpm * RPM, rate_rpm_s * RPM,
                    cells=cells, cutoff_factor=CUTOFF_FACTOR, settle_time=0.5)
    per = [speed_response(r, b) for b in range(len(r.bearings))]
    sp = per[0]["speed"]
    keep = sp >= (start_rpm + SKIP_TIME * rate_rpm_s) * RPM
    return sp[keep], np.stack([p["half_pp"][keep] for p in per], axis=1), list(r.bearings)


def linear_response(speeds: np.ndarray) -> np.ndarray:
    """(n, n_b) max(|X|, |Y|) of the linear pad-DOF unbalance response [m]."""
    from tpjb.linear.padded_system import unbalance_response_pad_dofs

    c = machine_case(CASE)
    res = unbalance_response_pad_dofs(c.machine, [unbalance_at(c.machine, "impeller", UNBALANCE)], speeds)
    return np.max(np.abs(res.relative), axis=2)


@study("startup-vs-linear", "startup ramps at two rates against the linear unbalance response: "
       "first-order ramp lag and zero-rate extrapolation (alternate compressor, 1 oz in)",
       plot=startup_linear_figures)
def run(quick: bool = False) -> StudyResult:
    t0 = time.perf_counter()
    rate = 300.0                                  # rpm/s, the README's startup rate
    lo, hi = (2800.0, 3700.0) if quick else (2500.0, 4500.0)
    cells = None                                  # the case's cells: the linear model uses them too
    sp1, a1, names = ramp_response(lo, hi, rate, cells)
    sp2, a2, _ = ramp_response(lo, hi, rate / 2, cells)
    grid = np.linspace(max(sp1[0], sp2[0]), min(sp1[-1], sp2[-1]), 41 if quick else 81)
    lin = linear_response(grid)
    metrics, table = {}, []
    speed_rpm, curves = {}, {}
    worst = {"rate": 0.0, "half": 0.0, "extrapolated": 0.0}
    for b, name in enumerate(names):
        A1 = np.interp(grid, sp1, a1[:, b])
        A2 = np.interp(grid, sp2, a2[:, b])
        A0 = 2 * A2 - A1
        ref = float(lin[:, b].max())
        errs = {"rate": np.abs(A1 - lin[:, b]) / ref, "half": np.abs(A2 - lin[:, b]) / ref,
                "extrapolated": np.abs(A0 - lin[:, b]) / ref}
        for k, e in errs.items():
            metrics[f"err_{k}_{name}"] = float(e.max())
            worst[k] = max(worst[k], float(e.max()))
        metrics[f"peak_rpm_linear_{name}"] = float(grid[np.argmax(lin[:, b])] / RPM)
        metrics[f"peak_rpm_ramp_{name}"] = float(sp1[np.argmax(a1[:, b])] / RPM)
        metrics[f"peak_rpm_half_rate_{name}"] = float(sp2[np.argmax(a2[:, b])] / RPM)
        metrics[f"linear_peak_mil_{name}"] = ref / MIL
        for g, l_, x1, x2 in zip(grid[::4], lin[::4, b], A1[::4], A2[::4]):
            table.append({"bearing": name, "speed_rpm": g / RPM, "linear_mil": l_ / MIL,
                          f"ramp_{rate:.0f}_mil": x1 / MIL,
                          f"ramp_{rate / 2:.0f}_mil": x2 / MIL,
                          "extrapolated_mil": (2 * x2 - x1) / MIL})
        speed_rpm[name] = grid[::4] / RPM
        curves[name] = {"linear": lin[::4, b] / MIL, f"ramp_{rate:.0f}": A1[::4] / MIL,
                        f"ramp_{rate / 2:.0f}": A2[::4] / MIL,
                        "extrapolated": (2 * A2[::4] - A1[::4]) / MIL}
    metrics["err_rate"] = worst["rate"]
    metrics["err_half_rate"] = worst["half"]
    metrics["err_extrapolated"] = worst["extrapolated"]
    metrics["rate_order"] = math.log2(worst["rate"] / worst["half"])
    metrics["seconds"] = time.perf_counter() - t0
    tolerances = {"rate_order": 0.3, "err_extrapolated": 0.02}
    targets = {"rate_order": 1.0}
    passed, msg = check(metrics, tolerances, targets)
    return StudyResult("startup-vs-linear", passed, metrics, tolerances, table, targets=targets,
                       data=RampCurves(speed_rpm, curves),
                       message=f"{msg}; ramp lag at {rate:.0f} rpm/s: {100 * worst['rate']:.2f} % "
                               f"of the linear peak")
