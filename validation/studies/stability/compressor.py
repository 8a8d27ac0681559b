"""Study `compressor-stability`: is the original compressor linearly unstable, and on which inputs
does that depend?

Question. With the case-file inputs the linear model with pad DOFs (`tpjb.linear.padded_system`)
predicts a growing subsynchronous backward mode (about 2034 cpm at 6300 rpm) on the ORIGINAL
compressor (original 5.5 in rotor, original 5-pad LBP bearings: coupling end preload 0 under a
145 lbf UPWARD static load, impeller end preload 0.3 under 770 lbf down), whereas the field history
(Armentrout 2022) has the original machine running. This study states what the model predicts and
how that prediction depends on the inputs the paper does not give.

Model (all SI; rotor + rigid housings + casing, bearings linearised per speed at the model's own
gravity static loads, pad DOFs in the state, `assemble` / `padded_modes`):

    M_Q Q'' + (C_Q + s Omega G) Q' + K_Q Q = 0,   Q = [rotor | casing | pad DOFs],

lambda = sigma + j omega the eigenvalues (omega > 0), log decrement delta = -2 pi sigma / omega
(delta < 0: growing). "Least stable" = smallest delta among the 8 lowest rotor modes (pad modes,
pad share of v^H M v > 0.5, are left out: they lie in the kHz range and are heavily damped).

Parts (tables, `part` column):
1. "campbell": frequency, log dec and whirl (F/B) of the two least stable modes vs speed for
   compressor_original / compressor_reduced / compressor_alternate (full 2000..7000 rpm by 500 and 6300;
   quick 3000, 4500, 6300 rpm).
2. "sensitivity": least-stable log dec at 6300 rpm (original) for: pivot (case default ball in a
   socket R2/R1 = 1.02; stiffer socket 1.005; softer socket 1.10; 1-in-radius sphere on a flat;
   rigid), coupling-end preload 0.1 / 0.2 (WHAT-IF: the paper gives 0), pad mass and inertia x0.5 /
   x2, rotor modal damping 0 / 0.5 % / 2 %, cavitation pressure -0.3 bar (both bearings), rigid
   supports (no casing), and two hybrids that replace ONE bearing's pad DOFs by its synchronously
   reduced 2x2 K(Omega), C(Omega) (which bearing's frequency dependence matters).
3. "energy": where the mode's damping comes from (exact split below), per element and per pad.

Exact log-decrement split: the energy identity of `padded_modes.energy_split` (its docstring), per
element and per pad; their sum must reproduce the bearing's journal block (reported:
per_pad_block_residual).

Judged checks (independent routes, tolerances):
* free_decay_logdec_abs, free_decay_freq_rel: the linear second-order system M q'' + C q' + K q = 0
  (its own first-order form, built here) integrated in time by the trapezoidal rule (A-stable, one
  scipy LU, step T/400) from the real part of the least-stable eigenvector for 4 periods; log dec
  from successive maxima of the journal coordinate with the largest amplitude (a pure mode's maxima
  are exactly one period apart with ratio e^(sigma T)), frequency from their spacing (parabolic
  peak interpolation). Tolerances 0.002 in log dec and 1e-4 in frequency: the trapezoidal rule's
  relative error in lambda is (2 pi / 400)^2 / 12 = 2e-5 (measured 2.0e-5 in frequency, 1.8e-5 in
  log dec), peak interpolation ~1e-6 of T; a wrong eigenpair would show as beating of several
  modes and unequal peak ratios.
* energy_split_residual: |sum_e delta_e - delta| <= 1e-6 (the identity holds to round-off of the
  eigenvector; 1e-6 covers the 496-state eigen-solver's ~1e-10 relative accuracy times the
  cancellation between the large positive impeller-end and negative coupling-end terms).
* harmonic_work_sign: the work per cycle of all non-conservative forces on the mode's harmonic
  shape at its real frequency, W = -pi sum_e Im(V^H Z_e(j omega) V), Z_e = K_e + j omega C_e, must be
  positive exactly when delta < 0 (energy fed in -> growth); counted mismatches over the least
  stable mode of every case of the sensitivity table must be 0. (First-order energy method,
  independent of sigma; its estimate delta_W = -W / (2 E), E = (omega^2 V^H M V + V^H K_s V) / 4 with
  K_s the symmetric part of K, is reported: it differs from delta at O(zeta).)
* rigid_limit_rel: the rotor made 1e4 times stiffer (Young's modulus), rigid supports, no rotor
  damping, compared with a hand-built rigid rotor on the same bearings (Ritz projection of the padded
  system on the four rigid-body motions, the null space of the free-free rotor stiffness, plus the
  pad DOFs): the least-stable eigenvalue must agree within 1e-3 relative (the flexible modes lie
  above 100x the mode frequency, so the residual flexibility is ~1e-4). Reported: the rigid rotor's
  least-stable log dec -- the stability the bearings alone give the rotor.

Not judged (results): the log decrements themselves, the onset speed and the sensitivities.

Results (full run, case-file inputs; quick reproduces the 6300 rpm numbers exactly):
* The model predicts the ORIGINAL compressor UNSTABLE at 6300 rpm: backward mode 2034 cpm
  (whirl ratio 0.32), log dec -0.429, growth +14.5 1/s; least-stable log dec crosses zero at about
  4150 rpm (+0.068 at 4000, -0.156 at 4500). Reduced rotor (same bearings): also unstable, backward
  1212 cpm, -0.102, onset about 3780 rpm. Alternate bearings: stable at every speed (least +0.163,
  a ~2470 cpm mode damped by the casing ties).
* Driver: the coupling-end bearing, -0.538 of the log dec (impeller end +0.094, rotor damping
  +0.006, casing +0.008). Its 145 lbf upward load with zero preload leaves the two lower pads
  (234, 306 deg) unloaded (no film) and the side pads (18, 162 deg) at 39 lbf: the pads at 18, 90
  and 162 deg contribute -0.273, -0.131, -0.134. Their tilt relaxes at k_dd / (c_dd Omega) = 0.11
  (side pads) and 0.32 (top pad) of the running speed, at or below the 0.32 whirl ratio, so the tilt
  lags the journal and the frequency-reduced direct damping at the mode frequency is NEGATIVE
  (Cxx -1749, Cyy -528 lbf s/in at 0.32 Omega vs +1205 / +882 synchronous): the coeff-frequency
  mechanism, here without needing a compliant pivot (rigid pivots: -0.439). Replacing only the
  coupling end's pad DOFs by its synchronous 2x2 makes the machine stable (+0.163); doing so at the
  impeller end does not (-0.348). The rigid rotor on rigid supports is unstable too (-0.424 at
  2749 cpm): a bearing-driven instability, not a shaft-flexibility one.
* Sensitivity at 6300 rpm (original): pivot -0.36 (1-in sphere) to -0.44 (rigid / stiffer socket);
  pad inertia x0.5 / x2 -0.427 / -0.433; pad thickness 0.25 D -0.433; rotor damping 0 / 2 % -0.434 /
  -0.415; p_cav -0.3 bar -0.429; rigid supports -0.458; coupling end rotated to LBP for its upward
  load -0.514; viscosity / 2.3 -0.147; coupling-end load x2 -0.104. None of these plausible choices
  makes it stable. What-ifs that do: coupling-end preload 0.1 (+0.135; all five pads loaded,
  130-235 lbf) or 0.2 (+0.162), or the two load-side uncertainties together (viscosity / 2.3 and
  coupling-end load x2: +0.164): the instability is set by how lightly the coupling end is loaded
  (its Sommerfeld number), not by the pivot or pad-mass choices. In the stable variants the least
  stable mode becomes the ~2455 cpm forward mode (+0.16, damped by the casing ties), so +0.16 is a
  floor set by that mode, not the backward mode's own damping.
Not modelled here (limits of the linear model): pivot friction and pad-tilt damping at the
pivot, thermal effects on the lightly loaded pads, misalignment/coupling loads (a larger coupling-end
load stabilises, see the what-if), and the nonlinear limit cycle (the transient bounds the growth).
"""

from __future__ import annotations

import dataclasses
import math
import time

from tpjb.linear.padded_system import BearingModels
from tpjb.reference.units import INCH, LBF, RPM
from tpjb.validation.pipeline.what_if import cavitation_change, with_bearings
from tpjb.validation.plots import stability as plots_stability
from tpjb.validation.registry import StudyResult, check, study
from tpjb.validation.studies.stability.padded_modes import (energy_split, free_decay, harmonic_work,
                                                             modes_at, rigid_rotor_limit)

RATED_RPM = 6300.0
CASES = ("compressor_original", "compressor_reduced", "compressor_alternate")
SPEEDS_FULL_RPM = tuple(sorted({float(s) for s in range(2000, 7001, 500)} | {6300.0}))
SPEEDS_QUICK_RPM = (3000.0, 4500.0, 6300.0)
TOL = {"free_decay_logdec_abs": 0.002, "free_decay_freq_rel": 1e-4,
       "energy_split_residual": 1e-6, "harmonic_work_sign_mismatches": 0.0,
       "rigid_limit_rel": 1e-3}


# ---- input variants -----------------------------------------------------------------------------
def _pivot(kind: str, conformity: float | None = None):
    from tpjb.nonlinear.bearing import Pivot

    def change(b):
        p = b.pivot
        base = dict(modulus=p.modulus, poisson=p.poisson, housing_modulus=p.housing_modulus,
                    housing_poisson=p.housing_poisson)
        if kind == "rigid":
            new = Pivot(kind="rigid", **base)
        elif kind == "sphere":
            new = Pivot(kind="sphere", radius=1.0 * INCH, **base)
        else:
            new = Pivot(kind="ball_socket", radius=p.radius, socket_radius=conformity * p.radius, **base)
        return dataclasses.replace(b, pivot=new)

    return change


def _pad_inertia_scaled(f: float):
    from tpjb.nonlinear.pad import pad_inertia

    def change(b):
        pi = pad_inertia(b, 0)
        return dataclasses.replace(b, pad_mass=f * pi.mass, pad_inertia=f * pi.inertia_cm)

    return change


def _viscosity(f: float):
    def change(b):
        return dataclasses.replace(b, lubricant=dataclasses.replace(b.lubricant,
                                                                    viscosity=f * b.lubricant.viscosity))

    return change


def _thickness(frac: float):
    """Pad thickness frac * D, pad mass and inertia from the geometry (case: 0.15 D)."""
    return lambda b: dataclasses.replace(b, pad_thickness=frac * b.diameter, pad_mass=None, pad_inertia=None)


def _preload(m: float):
    return lambda b: dataclasses.replace(b, preload=m)


def sensitivity_variants():
    """[(label, group, machine change or None, options)]; options: rotor_damping, supports,
    synchronous (name of the bearing reduced to its synchronous 2x2), seeded (equilibria started
    from the case's, `SeededModels`), coupling_load (factor on the coupling end's static load)."""
    return [
        ("case default", "baseline", None, {}),
        ("pivot: stiffer socket R2/R1=1.005", "pivot", _pivot("ball_socket", 1.005), {}),
        ("pivot: softer socket R2/R1=1.10", "pivot", _pivot("ball_socket", 1.10), {}),
        ("pivot: 1-in-radius sphere on flat", "pivot", _pivot("sphere"), {}),
        ("pivot: rigid", "pivot", _pivot("rigid"), {}),
        ("WHAT-IF coupling-end preload 0.1", "preload", ("coupling_end", _preload(0.1)), {}),
        ("WHAT-IF coupling-end preload 0.2", "preload", ("coupling_end", _preload(0.2)), {}),
        ("pad mass+inertia x0.5", "pad inertia", _pad_inertia_scaled(0.5), {}),
        ("pad mass+inertia x2", "pad inertia", _pad_inertia_scaled(2.0), {}),
        ("rotor modal damping 0", "rotor damping", None, {"rotor_damping": 0.0}),
        ("rotor modal damping 0.5 % (case)", "rotor damping", None, {"rotor_damping": 0.005}),
        ("rotor modal damping 2 %", "rotor damping", None, {"rotor_damping": 0.02}),
        ("cavitation pressure -0.3 bar", "cavitation", cavitation_change(-0.3e5), {"seeded": True}),
        ("rigid supports (no casing)", "supports", None, {"supports": False}),
        ("viscosity / 2.3 (150 SSU read as the 100 F grade)", "oil", _viscosity(1 / 2.3), {}),
        ("pad thickness 0.25 D (case 0.15 D)", "pad geometry", _thickness(0.25), {}),
        ("coupling end LBP for its upward load (rotated 36 deg)", "orientation",
         ("coupling_end", lambda b: dataclasses.replace(b, orientation="LOP")), {}),
        ("WHAT-IF coupling-end static load x2 (290 lbf up)", "load", None, {"coupling_load": 2.0}),
        ("WHAT-IF viscosity / 2.3 and coupling-end load x2", "combined", _viscosity(1 / 2.3),
         {"coupling_load": 2.0}),
        ("coupling end synchronous 2x2", "hybrid", None, {"synchronous": "coupling_end"}),
        ("impeller end synchronous 2x2", "hybrid", None, {"synchronous": "impeller_end"}),
    ]


class SeededModels(BearingModels):
    """Bearing linearisations of `machine`, each equilibrium started from the matching bearing's
    equilibrium of `seeds` (BearingModels of neighbouring input sets, tried in order, per bearing).

    Needed for the suction (p_cav < 0) variant: the equilibrium solver's load continuation from the
    centred journal finds no equilibrium for the zero-preload coupling end with suction, and from
    the p_cav = 0 equilibrium reached by speed continuation (3000 -> 4500 -> 6300 rpm) neither, but
    it converges from the p_cav = 0 equilibrium solved directly at 6300 rpm (a robustness limit of
    `tpjb.linear.equilibrium`, reported). Only `points` differs from BearingModels."""

    def __init__(self, machine, seeds):
        super().__init__(machine, loads=seeds[0].loads, rel_step=seeds[0].rel_step)
        self.seeds = tuple(seeds)

    def _point(self, b, sup, speed):
        """Bearing b's point, from the first seed whose equilibrium leads to a converged solve."""
        from tpjb.linear.coefficients import bearing_coefficients
        from tpjb.nonlinear.errors import SimulationError

        err = None
        for seed in self.seeds:
            try:
                return bearing_coefficients(sup.bearing, speed, self.loads[b],
                                            start=seed.points(speed)[b].equilibrium.q,
                                            rel_step=seed.rel_step)
            except SimulationError as exc:
                err = exc
        raise err

    def points(self, speed):
        key = float(speed)
        if key not in self._points:
            self._points[key] = tuple(None if sup.bearing is None else self._point(b, sup, speed)
                                      for b, sup in enumerate(self.machine.bearings))
        return self._points[key]


def _apply(machine, change):
    if change is None:
        return machine
    if isinstance(change, tuple):
        return with_bearings(machine, change[1], (change[0],))
    return with_bearings(machine, change)


def mechanism_rows(models, machine, speed: float, omega: float) -> list[dict]:
    """Per bearing: frequency-reduced K, C at the mode's frequency omega and at Omega (lbf/in,
    lbf s/in), and per pad: static pivot load [lbf] and tilt relaxation ratio k_dd / (c_dd Omega)
    (film + pivot tilt stiffness over tilt damping, journal held; a pad whose tilt relaxes slower
    than the whirl lags it, coeff-frequency study)."""
    rows = []
    lbf_in = INCH / LBF                  # N/m -> lbf/in and N s/m -> lbf s/in
    for sup, pt, bd, (km, cm), (ks, cs_) in zip(machine.bearings, models.points(speed), models.dofs(speed),
                                                 models.reduced(speed, omega), models.synchronous(speed)):
        if pt is None:
            continue
        for tag, K, C in (("mode", km, cm), ("sync", ks, cs_)):
            rows.append({"part": "mechanism", "bearing": sup.name, "at": tag,
                         "whirl_ratio": omega / speed if tag == "mode" else 1.0,
                         "kxx_lbf_in": K[0, 0] * lbf_in, "kxy_lbf_in": K[0, 1] * lbf_in,
                         "kyx_lbf_in": K[1, 0] * lbf_in, "kyy_lbf_in": K[1, 1] * lbf_in,
                         "cxx_lbf_s_in": C[0, 0] * lbf_in, "cxy_lbf_s_in": C[0, 1] * lbf_in,
                         "cyx_lbf_s_in": C[1, 0] * lbf_in, "cyy_lbf_s_in": C[1, 1] * lbf_in})
        phi = sup.bearing.pivot_angles_rad
        for k in range(sup.bearing.n_pads):
            name = f"delta_{k}"
            r = math.nan
            if name in bd.names:
                i = bd.names.index(name)
                r = float(bd.K[i, i] / (bd.C[i, i] * speed)) if bd.C[i, i] != 0 else math.nan
            rows.append({"part": "mechanism", "bearing": sup.name, "pad": k,
                         "pivot_angle_deg": math.degrees(phi[k]) % 360.0,
                         "pivot_load_lbf": float(pt.equilibrium.pivot_load[k]) / LBF,
                         "tilt_relaxation_ratio": r})
    return rows


# ---- the study ------------------------------------------------------------------------------------
def _campbell_rows(name, machine, speeds_rpm):
    from tpjb.linear.rotordynamics import build_system

    models = BearingModels(machine)
    rows, sysm = [], build_system(machine)
    for s in speeds_rpm:
        md = modes_at(machine, s * RPM, models, system=sysm)
        for rank, j in enumerate(md.order()[:2]):
            rows.append({"part": "campbell", "case": name, "speed_rpm": s, "rank": rank + 1,
                         "freq_cpm": md.lam[j].imag / RPM, "logdec": float(md.logdec[j]),
                         "whirl": "F" if md.whirl(j) > 0 else "B"})
    return rows, models


def _onset(rows, name):
    """Lowest sampled speed [rpm] whose least-stable log dec is < 0 (nan if none), and the speed
    interpolated linearly to delta = 0 from the previous sample."""
    r = sorted((x for x in rows if x["case"] == name and x["rank"] == 1), key=lambda x: x["speed_rpm"])
    for a, b in zip(r[:-1], r[1:]):
        if a["logdec"] >= 0 > b["logdec"]:
            return a["speed_rpm"] + a["logdec"] / (a["logdec"] - b["logdec"]) * (b["speed_rpm"] - a["speed_rpm"])
    if r and r[0]["logdec"] < 0:
        return r[0]["speed_rpm"]
    return math.nan


@study("compressor-stability", "compressor least-stable modes with pad DOFs: three configurations vs "
       "speed, input sensitivity at 6300 rpm, energy split per bearing and pad",
       plot=plots_stability.compressor_stability_figures)
def run(quick: bool = False) -> StudyResult:
    from tpjb.reference import cases

    t0 = time.perf_counter()
    speeds = SPEEDS_QUICK_RPM if quick else SPEEDS_FULL_RPM
    machines = {n: cases.load(n).machine for n in CASES}
    table, metrics = [], {}
    base_models = None
    for n in CASES:
        sp = speeds if (n == "compressor_original" or not quick) else (RATED_RPM,)
        rows, models = _campbell_rows(n, machines[n], sp)
        table += rows
        if n == "compressor_original":
            base_models = models
        r6 = [x for x in rows if x["speed_rpm"] == RATED_RPM and x["rank"] == 1][0]
        tag = n.replace("compressor_", "")
        metrics[f"{tag}_6300_logdec"] = r6["logdec"]
        metrics[f"{tag}_6300_cpm"] = r6["freq_cpm"]
        metrics[f"{tag}_onset_rpm"] = _onset(rows, n)
    metrics["seconds_campbell"] = time.perf_counter() - t0

    # sensitivity at 6300 rpm, original configuration
    t1 = time.perf_counter()
    w = RATED_RPM * RPM
    orig = machines["compressor_original"]
    mismatches, base, failed = 0, None, []
    for label, group, change, opts in sensitivity_variants():
        mach = _apply(orig, change)
        models = base_models if change is None else None
        if "coupling_load" in opts:
            loads = base_models.loads.copy()
            loads[[s.name for s in mach.bearings].index("coupling_end")] *= opts["coupling_load"]
            models = BearingModels(mach, loads=loads)
        if opts.get("seeded"):
            models = SeededModels(mach, (base_models, BearingModels(orig)))
        tv = time.perf_counter()
        try:
            md = modes_at(mach, w, models, rotor_damping=opts.get("rotor_damping"),
                          supports=opts.get("supports", True), synchronous=opts.get("synchronous"))
        except (ArithmeticError, ValueError, RuntimeError) as exc:   # no equilibrium / contact
            table.append({"part": "sensitivity", "variant": label, "group": group,
                          "freq_cpm": math.nan, "logdec": math.nan, "stable": None,
                          "error": f"{type(exc).__name__}: {str(exc)[:160]}"})
            failed.append(label)
            continue
        j = int(md.order()[0])
        W, dW = harmonic_work(md, j)
        mismatches += int((W > 0) != (md.logdec[j] < 0))
        split = energy_split(md, j, mach, opts.get("rotor_damping"), per_pad=False)
        pts = md.models.points(w)
        ce = [p for p, s in zip(pts, mach.bearings) if s.name == "coupling_end"][0]
        row = {"part": "sensitivity", "variant": label, "group": group,
               "freq_cpm": md.lam[j].imag / RPM, "logdec": float(md.logdec[j]),
               "whirl": "F" if md.whirl(j) > 0 else "B", "logdec_energy_estimate": dW,
               "logdec_coupling_end": split["coupling_end"], "logdec_impeller_end": split["impeller_end"],
               "coupling_end_pad_loads_lbf": [round(float(x) / LBF, 1) for x in ce.equilibrium.pivot_load],
               "stable": bool(md.logdec[j] > 0), "seconds": time.perf_counter() - tv}
        table.append(row)
        if label == "case default":
            base = (md, j, mach)
    metrics["seconds_sensitivity"] = time.perf_counter() - t1
    metrics["harmonic_work_sign_mismatches"] = float(mismatches)
    metrics["n_failed_variants"] = float(len(failed))

    # energy split of the baseline least-stable mode, per element and per pad
    md, j, mach = base
    split = energy_split(md, j, mach)
    for k, v in split.items():
        if k not in ("sum", "logdec", "per_pad_block_residual"):
            table.append({"part": "energy", "element": k, "logdec_contribution": float(v)})
    metrics["energy_split_residual"] = abs(split["sum"] - split["logdec"])
    metrics["per_pad_block_residual"] = split["per_pad_block_residual"]
    metrics["logdec_share_coupling_end"] = split["coupling_end"]
    metrics["logdec_share_impeller_end"] = split["impeller_end"]
    metrics["logdec_share_rotor_damping"] = split["rotor damping"]
    metrics["logdec_share_casing"] = split["casing ties"]
    table += mechanism_rows(md.models, mach, w, float(md.lam[j].imag))

    # judged: free decay and rigid limit
    dec, fr = free_decay(md, j)
    metrics["free_decay_logdec"] = dec
    metrics["free_decay_logdec_abs"] = abs(dec - md.logdec[j])
    metrics["free_decay_freq_rel"] = abs(fr / md.lam[j].imag - 1.0)
    metrics["growth_rate_1_s"] = float(md.lam[j].real)
    metrics.update(rigid_rotor_limit(orig, w, base_models))
    metrics["seconds_total"] = time.perf_counter() - t0

    passed, msg = check(metrics, TOL)
    sens = [r for r in table if r["part"] == "sensitivity"]
    stable = [r["variant"] for r in sens if r["stable"]]
    verdict = ("UNSTABLE" if metrics["original_6300_logdec"] < 0 else "stable")
    head = (f"with the case-file inputs the model predicts the original compressor {verdict} at 6300 rpm "
            f"(least-stable {metrics['original_6300_cpm']:.0f} cpm, log dec {metrics['original_6300_logdec']:.3f}; "
            f"coupling end contributes {split['coupling_end']:+.3f}, impeller end {split['impeller_end']:+.3f}); "
            f"reduced {metrics['reduced_6300_logdec']:.3f}, alternate {metrics['alternate_6300_logdec']:.3f}; "
            f"stable variants: {', '.join(stable) if stable else 'none'}"
            + (f"; no equilibrium: {', '.join(failed)}" if failed else ""))
    return StudyResult("compressor-stability", passed, metrics, dict(TOL), table, message=f"{msg}; {head}")
