"""Model values of the calibration items C1-C6 (`paper_evidence`) for a set of cases.

One function per group of evidence, each taking the cases it needs (built from a reading by
`paper_readings`, or loaded from case files), so that the fit and the `paper-calibration` study
compute every item by the same code:

* `rotor_items(original, reduced)`: C1 (weight, gravity loads from the model's own statics) and C2
  (classical undamped critical speeds on the 1987 bearing stiffnesses, rigid ground, planar).
* `loads_1987_items(original, reduced)`: C3, the 1987 linear response -- 4.5 oz in at the impeller
  (the cases' "linear_1987" unbalance), each bearing an isotropic spring with the 1987 stiffness
  and the damping of the case's `[supports]` table, rotor + casing, at 6300 rpm: the change of the
  peak dynamic bearing load (semi-major axis of the load ellipse, F = (K + j Omega C) r) from the
  original to the reduced shaft, in %.
* `response_items(case, fidelity)`: the first-mode peak of the impeller-end response to the first
  "startup" unbalance (5 oz in) of the linear pad-DOF model (the transient's own film, pivots and pad
  DOFs, linearised at the gravity statics with the pads' weight; `linear.padded_system`), whether
  it falls off from its peak to 6930 rpm (`falls_off`), and the least log decrement of the damped modes
  from 1000 to 6930 rpm with the onset speed of instability (C4 for the original, C5 for the
  reduced rotor).
* `table1_items(case, fidelity)`: C6, the periodic orbit of the Table-1 bearing under its first
  rotating load (1000 lbf) from its static equilibrium (`pipeline.bearing_runs`).

The peak speed is the largest sampled response refined by the vertex of the parabola through it
and its two neighbours (error O(step^3) for a smooth peak), so that the fit's objective does not
move in steps of the speed grid. The onset is found by bisection on the least log decrement
(full) or by linear interpolation between the sampled speeds (quick).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from tpjb.reference.units import LB, LBF, RPM

STANDARD_GRAVITY = 9.80665
TOP_RPM = 6930.0                    # the paper's top speed (about 10 % over 6300 rpm)
RATED_RPM = 6300.0


@dataclass(frozen=True)
class Fidelity:
    """Speed grids of the response and stability items [rpm]; onset by bisection steps (0:
    interpolation only); Table-1 revolutions."""

    response_step: float = 50.0
    stability_rpm: tuple = (1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0, TOP_RPM)
    onset_bisections: int = 7
    table1_revolutions: int = 40


FULL = Fidelity()
FIT = Fidelity(response_step=100.0, stability_rpm=(TOP_RPM,), onset_bisections=0)
STAGE2 = Fidelity(response_step=100.0, stability_rpm=(2000.0, 4000.0, 5500.0, TOP_RPM), onset_bisections=3)
QUICK = Fidelity(response_step=150.0, stability_rpm=(2000.0, 4000.0, 5500.0, TOP_RPM),
                 onset_bisections=0, table1_revolutions=16)


# ---- C1, C2 ---------------------------------------------------------------------------------------
def rotor_items(original, reduced) -> dict:
    """C1 and C2 values of two MachineCases (original and reduced shaft)."""
    from tpjb.nonlinear.rotor import rotor_mass
    from tpjb.validation.calibration.compressor_fit import criticals, static_bearing_loads

    loads = static_bearing_loads(original.machine)
    f0, f1 = criticals(original.machine), criticals(reduced.machine)
    return {"C1.weight": rotor_mass(original.machine.rotor) / LB,
            "C1.load_impeller": loads["impeller_end"] / LBF,
            "C1.load_coupling": loads["coupling_end"] / LBF,
            "C2.shift1": 100.0 * (1.0 - f1[0] / f0[0]), "C2.shift2": 100.0 * (1.0 - f1[1] / f0[1]),
            "criticals_original_rpm": (f0 / RPM).tolist(), "criticals_reduced_rpm": (f1 / RPM).tolist()}


# ---- C3 -------------------------------------------------------------------------------------------
def loads_1987(case, rpm: float = RATED_RPM) -> dict:
    """{bearing: peak dynamic load [lbf]} of the 1987 response of a MachineCase at `rpm`."""
    from tpjb.linear.statespace import unbalance_response

    ub = case.unbalance("linear_1987").unbalance()
    r = unbalance_response(case.machine, [ub], np.array([rpm * RPM]))
    return {b: float(r.load_amplitude(b)[0] / LBF) for b in r.bearings}


def loads_1987_items(original, reduced) -> dict:
    """C3 values: the reduced shaft's change of each bearing's 6300 rpm dynamic load [%]."""
    lo, lr = loads_1987(original), loads_1987(reduced)
    return {"C3.impeller": 100.0 * (lr["impeller_end"] / lo["impeller_end"] - 1.0),
            "C3.coupling": 100.0 * (lr["coupling_end"] / lo["coupling_end"] - 1.0),
            "loads_1987_original_lbf": lo, "loads_1987_reduced_lbf": lr}


def with_1987_damping(case, damping: dict):
    """The MachineCase with its constant-coefficient supports given isotropic `damping`
    {bearing: [N s/m]} (the 1987 response's bearing damping)."""
    sups = tuple(dataclasses.replace(s, damping=(damping[s.name],) * 2) for s in case.machine.bearings)
    return dataclasses.replace(case, machine=dataclasses.replace(case.machine, bearings=sups))


def bearing_model_damping(case, rpm: float = RATED_RPM) -> dict:
    """{bearing: mean synchronous direct damping (C_xx + C_yy)/2 [N s/m]} of the case's bearing
    models at `rpm`, linearised at the gravity statics with the pads' weight."""
    from tpjb.linear.padded_system import BearingModels

    models = BearingModels(case.machine, pad_gravity=STANDARD_GRAVITY)
    pairs = models.synchronous(rpm * RPM)
    return {s.name: float(np.trace(c)) / 2.0 for s, (_, c) in zip(case.machine.bearings, pairs)}


# ---- C4, C5 ---------------------------------------------------------------------------------------
def refined_peak(speeds: np.ndarray, a: np.ndarray) -> tuple[float, float]:
    """(speed, value) of the largest sample refined by the vertex of the parabola through it and
    its neighbours (the sample itself at an end of the grid)."""
    i = int(np.argmax(a))
    if i == 0 or i == len(a) - 1:
        return float(speeds[i]), float(a[i])
    ds = speeds[i - 1:i + 2] - speeds[i]            # local abscissa: a well-conditioned fit
    c2, c1, c0 = np.polyfit(ds, a[i - 1:i + 2], 2)   # three points: the parabola exactly
    if not c2 < 0:
        return float(speeds[i]), float(a[i])
    v = -c1 / (2.0 * c2)
    return float(speeds[i] + v), float(c0 + c1 * v + c2 * v * v)


@dataclass
class ResponseItems:
    """Impeller-end first-mode response of a machine case (linear pad-DOF model)."""

    speeds_rpm: np.ndarray
    amplitude_mil: np.ndarray           # semi-major axis of the relative journal orbit
    peak_rpm: float
    peak_mil: float
    falls_off: bool                     # monotone decrease from the sampled peak to 6930 rpm
    end_over_peak: float                # response at 6930 rpm / peak
    stability_rpm: np.ndarray
    least_logdec: np.ndarray
    onset_rpm: float                    # inf: stable up to 6930 rpm
    stable: bool
    bearing_damping: dict               # synchronous direct damping at 6300 rpm [N s/m]

    def to_dict(self) -> dict:
        return {"speeds_rpm": self.speeds_rpm.tolist(), "amplitude_mil": self.amplitude_mil.tolist(),
                "peak_rpm": self.peak_rpm, "peak_mil": self.peak_mil, "falls_off": self.falls_off,
                "end_over_peak": self.end_over_peak, "stability_rpm": self.stability_rpm.tolist(),
                "least_logdec": self.least_logdec.tolist(),
                "onset_rpm": None if math.isinf(self.onset_rpm) else self.onset_rpm,
                "stable": self.stable, "bearing_damping_N_s_m": self.bearing_damping}


FALLOFF_END = 0.9        # response at 6930 rpm / peak at most: "falling off" is a visible drop
FALLOFF_RIPPLE = 0.02    # a rise after the peak below 2 % of it is a ripple a response plot's line hides


def falls_off(tail: np.ndarray) -> bool:
    """C4's "falling off past the peak through 6930 rpm" for the response from its peak (tail[0])
    to 6930 rpm: the end is at most FALLOFF_END of the peak and no rise above the running minimum
    exceeds FALLOFF_RIPPLE of the peak (a second mode climbing towards 6930 rpm fails it)."""
    rise = float(np.max(tail - np.minimum.accumulate(tail)))
    return bool(tail[-1] <= FALLOFF_END * tail[0] and rise <= FALLOFF_RIPPLE * tail[0])


def _least_logdec(machine, models, rpm) -> np.ndarray:
    from tpjb.linear.padded_system import campbell_pad_dofs

    c = campbell_pad_dofs(machine, np.atleast_1d(rpm) * RPM, models, n_modes=4)
    return c.log_decrement.min(axis=1)


def _onset(machine, models, rpm, ld, bisections: int) -> float:
    """Lowest speed [rpm] where the least log decrement crosses zero (inf if it never does)."""
    bad = np.nonzero(ld <= 0.0)[0]
    if bad.size == 0:
        return math.inf
    k = int(bad[0])
    if k == 0:
        return float(rpm[0])
    lo, hi, flo, fhi = rpm[k - 1], rpm[k], ld[k - 1], ld[k]
    for _ in range(bisections):
        mid = 0.5 * (lo + hi)
        fm = float(_least_logdec(machine, models, [mid])[0])
        lo, hi, flo, fhi = (mid, hi, fm, fhi) if fm > 0 else (lo, mid, flo, fm)
    return float(lo + (hi - lo) * flo / (flo - fhi))


_POINTS: dict = {}        # (bearing, speed, load) -> BearingPoint, shared by the fit's evaluations


def shared_models(machine):
    """BearingModels whose linearisations are shared between machines (the fit varies the rotor
    layout, which leaves each bearing's model, speed and static load unchanged: the statics are
    closed to 770 / -145 lbf for every layout). The load enters the key rounded to 1 mN (3e-7 of
    the lighter load), so layouts whose statics agree to round-off share the coefficients; the
    result then depends on which layout computed them first only at the Newton tolerance."""
    from tpjb.linear.padded_system import BearingModels

    class Shared(BearingModels):
        def points(self, speed):
            key = float(speed)
            if key not in self._points:
                keys = [(sup.bearing, key, tuple(np.round(w, 3)))
                        for sup, w in zip(self.machine.bearings, self.loads)]
                if all(k in _POINTS for k in keys):
                    self._points[key] = tuple(_POINTS[k] for k in keys)
                else:
                    self.loads = np.round(self.loads, 3)
                    pts = BearingModels.points(self, speed)
                    _POINTS.update(zip(keys, pts))
            return self._points[key]

    return Shared(machine, pad_gravity=STANDARD_GRAVITY)


def response_items(case, fidelity: Fidelity = FULL, share: bool = False) -> ResponseItems:
    """C4/C5 quantities of a MachineCase (module docstring); share: reuse bearing linearisations
    across calls (`shared_models`, for the fit)."""
    from tpjb.linear.padded_system import BearingModels, unbalance_response_pad_dofs

    m = case.machine
    models = shared_models(m) if share else BearingModels(m, pad_gravity=STANDARD_GRAVITY)
    speeds = np.arange(1000.0, 7000.0 + 0.5 * fidelity.response_step, fidelity.response_step)
    speeds = np.union1d(speeds, [TOP_RPM])
    ub = case.unbalance("startup").unbalance()
    r = unbalance_response_pad_dofs(m, [ub], speeds * RPM, models)
    a = r.orbit("impeller_end")[0] / (0.001 * 0.0254)
    win = speeds <= TOP_RPM
    i = int(np.argmax(np.where(win, a, -1.0)))
    pk, pv = refined_peak(speeds[win], a[win])
    tail = a[i:np.nonzero(win)[0][-1] + 1]
    srpm = np.asarray(fidelity.stability_rpm, dtype=float)
    ld = _least_logdec(m, models, srpm)
    onset = _onset(m, models, srpm, ld, fidelity.onset_bisections)
    pairs = models.synchronous(RATED_RPM * RPM)
    damping = {s.name: float(np.trace(c)) / 2.0 for s, (_, c) in zip(m.bearings, pairs)}
    return ResponseItems(speeds, a, pk, pv, falls_off(tail),
                         float(a[np.argmin(np.abs(speeds - TOP_RPM))] / a[i]), srpm, ld, onset,
                         bool(np.all(ld > 0.0)) and math.isinf(onset), damping)


# ---- C6 -------------------------------------------------------------------------------------------
def table1_orbit(case, fidelity: Fidelity = FULL):
    """orbit_summary of the last revolution of the Table-1 bearing case under its first rotating
    load, from its static equilibrium, run until periodic (1e-4 C_b)."""
    from tpjb.nonlinear.results import orbit_summary
    from tpjb.nonlinear.system import BearingSystem
    from tpjb.validation.pipeline.bearing_runs import orbit_from_equilibrium

    name, b = next(iter(case.bearings.items()))
    op = case.operating
    sysm = BearingSystem(b, op.journal_masses[name], op.static_loads[name], op.speed,
                         op.rotating_loads[0])
    r = orbit_from_equilibrium(sysm, revolutions=fidelity.table1_revolutions, min_revolutions=6,
                               periodic_tol=1e-4, samples_per_rev=360, progress=False)
    return orbit_summary(r, 1)


def table1_items(case, fidelity: Fidelity = FULL) -> dict:
    """C6 values of a Table-1 BearingCase: largest radius [% C_b], the largest fraction of the
    revolution a pivot is unloaded, and the orbit's other measures for the record."""
    s = table1_orbit(case, fidelity)
    return {"C6.radius": 100.0 * s["max_radius"], "C6.loaded": float(max(s["unloaded_fraction"])),
            "table1_half_pp_pct": 100.0 * s["half_pp"],
            "table1_mean_y_pct": 100.0 * s["mean_y"],
            "table1_unloaded_fraction": list(s["unloaded_fraction"]),
            "table1_min_pivot_lbf": [v / LBF for v in s["min_pivot_load"]]}


def all_items(original, reduced, table1, fidelity: Fidelity = FULL) -> dict:
    """Every item's model value (keys of `paper_evidence.EVIDENCE`) and the details behind them
    ("response_original", "response_reduced": ResponseItems; other keys plain values)."""
    out = {**rotor_items(original, reduced), **loads_1987_items(original, reduced)}
    ro, rr = response_items(original, fidelity), response_items(reduced, fidelity)
    out.update({"C4.peak": ro.peak_rpm, "C4.falloff": ro.falls_off, "C4.stable": ro.stable,
                "C5.peak": rr.peak_rpm, "response_original": ro, "response_reduced": rr})
    out.update(table1_items(table1, fidelity))
    return out
