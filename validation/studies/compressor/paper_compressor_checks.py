"""The blind checks of study `paper-compressor`: one named check per qualitative statement
Armentrout 2022 makes about its compressor case study, judged from the model's runs by direction
and monotonicity, never by the paper's digits (which are not in this code). Each check is a `registry.PaperCheck`
(name, statement, verdict: "agrees" | "disagrees" | "not evaluable", numbers: {name_with_unit:
value}, reason); "not evaluable" names the run that is missing, stopped early, or whose peak lies
at the edge of its window.

Terms. Roles: "original" (original rotor and bearings), "reduced" (reduced rotor, original
bearings), "alternate" (reduced rotor, alternate bearings). Judged bearing: the impeller end (the
paper's figures); the coupling end's numbers are in the study's table. Levels u_1 < ... < u_n: the
case's startup unbalances; the lower half L = u_1 .. u_(n//2), the upper half H = the rest (the
paper's "<= 10 oz in" and "15-20 oz in" of its four levels; the halves keep the amounts out of the
code). For a startup at u: A(u) peak half peak-to-peak response, F(u) peak dynamic load, N(u)
critical speed (speed of A's peak), P(u) peak pivot load (largest over the pads and the ramp),
f(u) fraction of the swept speed range with some pivot unloaded, J(u) jumps of the run-up: where
a finished branch of periodic orbits in speed over the whole startup range exists for (role, u)
(`PaperCompressorResult.branches`), its folds at which the speed is a local maximum along the
branch (a slow run-up leaves the branch there, up or down: `nonlinear.branch_results`); else the
ramp's rule (speed_response: a drop of more than 30 % that lasts 3 revolutions, which sees only
jumps down); gains g(u) = A(u) / u and h(u) = F(u) / u.
A startup is usable when it was run, completed its window and has the judged bearing; its peak is
located when N(u) lies inside the analysed window by at least EDGE = 2 % of the speed at either
end (a maximum at an end is the end of the sweep, not a peak). Quantities over the whole speed
range (f, P, the absence of jumps) need a window equal to the case's startup range. A steady run
is usable when it completed, with at least its window of revolutions; over the window: a(role)
the largest half peak-to-peak orbit, q_k the fraction of the time pad k's pivot is unloaded.

Thresholds, fixed before any run and not tuned to a result:
* BAND = 15 %: "nearly linear", "proportional" mean a gain within 15 % of the gain at u_1,
  "escalates" a gain more than 15 % above it. The numerical error of a gain ratio is far smaller
  (the ramp lag at 300 rpm/s, 1.9 % of the peak, the modal cut-off, 1.7 %, and the film cells,
  1.2 %, are common to both levels and largely cancel in a ratio); 15 % is the bend a reader of a
  peak-vs-unbalance plot sees at once, small against the escalation the paper describes.
* RES = 0.5 %: the reading resolution of a critical speed (film cells move the linear peak by
  20 rpm of ~4000, the ramp lag alpha / (zeta omega) by ~0.3 %, one revolution is < 0.1 %); a
  step down smaller than that is not a fall.
* RISE = 2 % = 4 RES: "rising" means N(u_n) above N(u_1) by more than 2 %; "nearly stationary"
  means every N(u) within 2 % of N(u_1): the boundary between the two readings is one number.
* BRIEF = 0.5: "separates briefly" means unloaded for part of the time, less than half of it.
* ALMOST = 5 %: "loaded almost everywhere" means f(u) <= 5 % of the speed range.
* ABOUT_HALF = (0.25, 0.75): "about half" means a ratio nearer 1/2 than 0 or 1.
* LARGE = 2: "by a large factor" means at least a halving.

The checks (name: statement -> rule):
1. original_nearly_linear_low: the original stays nearly linear at the lower unbalances ->
   for every u in L after u_1: |g(u)/g(u_1) - 1| <= BAND and |h(u)/h(u_1) - 1| <= BAND
   (needs >= 2 levels in L, located peaks).
2. original_escalates_high: the original escalates at the upper unbalances -> for every u in H:
   g(u)/g(u_1) > 1 + BAND (located peaks).
3. original_critical_rises: the original's critical speed rises with unbalance -> N(u_k+1) >=
   N(u_k) (1 - RES) for every k and N(u_n) / N(u_1) - 1 > RISE (all levels, located peaks).
4. original_jump_at_highest: ... until a jump at the highest unbalance -> J(u_n) >= 1 and
   J(u) = 0 for every u in L (all levels, whole range).
5. original_high_peak_loads: very high peak dynamic loads -> F(u_n) > (1 + BAND) times the
   linear model's peak load at u_n (located peak).
6. reduced_escalates_less: the reduced rotor escalates less -> g(u_n)/g(u_1) of the reduced
   below that of the original (located peaks, both).
7. reduced_critical_stationary: its critical nearly stationary -> |N(u)/N(u_1) - 1| <= RISE for
   every level (all levels, located peaks).
8. alternate_critical_stationary: the alternate's critical stationary -> as 7.
9. alternate_proportional: the alternate's response and load proportional to unbalance -> for
   every level |g(u)/g(u_1) - 1| <= BAND and |h(u)/h(u_1) - 1| <= BAND (located peaks).
10. alternate_no_jumps: no jumps -> J(u) = 0 at every level (whole range).
11. alternate_pivots_loaded: pivots loaded almost everywhere -> f(u) <= ALMOST at every level
    (whole range).
12. original_steady_pivots_separate_briefly: at the rated speed with the steady unbalance the
    original's orbit separates every pivot briefly -> 0 < q_k < BRIEF for every pad.
13. reduced_steady_pivots_in_contact: the reduced rotor's pivots stay in contact -> q_k = 0 for
    every pad.
14. reduced_steady_orbit_about_half: ... at about half the original's orbit -> ABOUT_HALF[0] <
    a(reduced) / a(original) < ABOUT_HALF[1].
15. alternate_steady_pivots_in_contact: the alternate's pivots stay in contact -> q_k = 0.
16. peak_pivot_load_falls: peak pivot load falls from original to reduced to alternate, the
    alternate by a large factor -> P_orig(u_n) > P_red(u_n) > P_alt(u_n) and P_red / P_alt >= LARGE
    (whole range).
17. unloading_fraction_falls: the pivot-unloading fraction falls likewise -> f_orig(u_n) >
    f_red(u_n) > f_alt(u_n) and f_alt <= f_red / LARGE (whole range).
"""

from __future__ import annotations

import math

from tpjb.reference.units import LBF, MIL, OZ_IN, RPM
from tpjb.validation.registry import VERDICTS, PaperCheck

ROLES = ("original", "reduced", "alternate")
BAND = 0.15
RES = 0.005
RISE = 0.02
EDGE = 0.02
BRIEF = 0.5
ALMOST = 0.05
ABOUT_HALF = (0.25, 0.75)
LARGE = 2.0


class NotEvaluable(Exception):
    """Raised inside a check: a run it needs is missing, stopped early, or its peak not located."""


def _oz(u: float) -> str:
    return f"{u / OZ_IN:g}ozin"


def _rpm(w: float) -> float:
    return w / RPM


def _split(levels):
    n = len(levels)
    return tuple(levels[:n // 2]), tuple(levels[n // 2:])


class _Evidence:
    """What the checks read from a PaperCompressorResult, with the usability rules."""

    def __init__(self, result):
        self.r = result
        self.judged = result.judged

    def case(self, role: str) -> str:
        if role not in self.r.roles:
            raise NotEvaluable(f"no {role} configuration in the study")
        return self.r.roles[role]

    def levels(self, role: str) -> tuple:
        levels = tuple(sorted(self.r.levels.get(self.case(role), ())))
        if not levels:
            raise NotEvaluable(f"{self.case(role)} has no startup unbalances")
        return levels

    def startups(self, role: str, amounts, numbers: dict, peak: bool = True,
                 whole_range: bool = False) -> list:
        """The judged bearing's BearingCurve of each startup (role, u); NotEvaluable (after
        recording the stop speeds in `numbers`) when one is not usable (module docstring)."""
        case = self.case(role)
        out, problems = [], []
        missing = [u for u in amounts if self.r.startup(case, u) is None]
        if missing:
            problems.append(f"{case} startups at {', '.join(f'{u / OZ_IN:g}' for u in missing)}"
                            f" oz in not run ({self.r.drops or 'not planned'})")
        for u in amounts:
            s = self.r.startup(case, u)
            if s is None:
                continue
            lo, hi = s.window
            if not s.completed:
                numbers[f"{role}_{_oz(u)}_stopped_at_rpm"] = _rpm(s.reached)
                problems.append(f"{case} {u / OZ_IN:g} oz in startup {s.status} at "
                                f"{_rpm(s.reached):.0f} rpm, before the end of its window "
                                f"{_rpm(hi):.0f} rpm ({s.reason.splitlines()[0] if s.reason else ''})")
                continue
            b = s.bearing(self.judged)
            if b is None:
                problems.append(f"{case} {u / OZ_IN:g} oz in startup has no {self.judged} record")
                continue
            if whole_range and not _same_range(s.window, self.r.ranges.get(case)):
                problems.append(f"{case} {u / OZ_IN:g} oz in startup swept {_rpm(lo):.0f}-"
                                f"{_rpm(hi):.0f} rpm, not the case's whole startup range"
                                + (f" ({self.r.drops})" if self.r.drops else ""))
                continue
            if peak:
                a = s.analysed_from
                if not (a * (1 + EDGE) < b.peak_speed < hi * (1 - EDGE)):
                    numbers[f"{role}_{_oz(u)}_critical_rpm"] = _rpm(b.peak_speed)
                    problems.append(f"{case} {u / OZ_IN:g} oz in: response peak at "
                                    f"{_rpm(b.peak_speed):.0f} rpm is at the edge of the analysed "
                                    f"window {_rpm(a):.0f}-{_rpm(hi):.0f} rpm")
                    continue
            out.append(b)
        if problems:
            raise NotEvaluable("; ".join(problems))
        return out

    def steady(self, role: str, numbers: dict):
        """The judged bearing's SteadyBearing of a role's steady run; NotEvaluable if unusable."""
        case = self.case(role)
        s = self.r.steady_run(case)
        if s is None:
            raise NotEvaluable(f"{case} steady run not planned")
        if not s.completed or s.revolutions_done < s.window_revolutions:
            numbers[f"{role}_steady_revolutions_done"] = float(s.revolutions_done)
            raise NotEvaluable(f"{case} steady run at {_rpm(s.speed):.0f} rpm {s.status} after "
                               f"{s.revolutions_done} of {s.revolutions} revolutions "
                               f"({s.reason.splitlines()[0] if s.reason else ''})")
        b = s.bearing(self.judged)
        if b is None:
            raise NotEvaluable(f"{case} steady run has no {self.judged} record")
        return b

    def linear_peak_load(self, role: str) -> float:
        """Peak over the linear grid of the judged bearing's dynamic load per unit unbalance."""
        lin = self.r.linear.get(self.case(role))
        if lin is None or self.judged not in lin.bearings:
            raise NotEvaluable(f"no linear response of {self.case(role)}")
        return float(lin.load[:, lin.bearings.index(self.judged)].max())


def _same_range(window, whole) -> bool:
    return whole is not None and all(math.isclose(a, b, rel_tol=1e-9) for a, b in zip(window, whole))


def _peaks(role, amounts, curves, numbers):
    for u, c in zip(amounts, curves):
        numbers[f"{role}_{_oz(u)}_critical_rpm"] = _rpm(c.peak_speed)
        numbers[f"{role}_{_oz(u)}_peak_mil"] = c.peak_half_pp / MIL
        numbers[f"{role}_{_oz(u)}_peak_load_lbf"] = c.peak_dynamic_load / LBF


def _gain_ratios(role, amounts, curves, numbers, load=True):
    """{u: (g(u)/g(u_1), h(u)/h(u_1))}, recorded in numbers."""
    g1 = curves[0].peak_half_pp / amounts[0]
    h1 = curves[0].peak_dynamic_load / amounts[0]
    out = {}
    for u, c in zip(amounts[1:], curves[1:]):
        rg = (c.peak_half_pp / u) / g1
        rh = (c.peak_dynamic_load / u) / h1
        numbers[f"{role}_{_oz(u)}_response_gain_ratio"] = rg
        if load:
            numbers[f"{role}_{_oz(u)}_load_gain_ratio"] = rh
        out[u] = (rg, rh)
    return out


# ---- the checks: each fills `numbers` and returns (agrees, reason) ---------------------------------
def original_nearly_linear_low(ev, numbers):
    low, _ = _split(ev.levels("original"))
    if len(low) < 2:
        raise NotEvaluable("the case has fewer than two levels in the lower half")
    curves = ev.startups("original", low, numbers)
    _peaks("original", low, curves, numbers)
    ratios = _gain_ratios("original", low, curves, numbers)
    ok = all(abs(rg - 1) <= BAND and abs(rh - 1) <= BAND for rg, rh in ratios.values())
    return ok, (f"gains at {', '.join(f'{u / OZ_IN:g}' for u in ratios)} oz in relative to "
                f"{low[0] / OZ_IN:g} oz in: " + ", ".join(f"{rg:.3f} / {rh:.3f}" for rg, rh in
                                                          ratios.values())
                + f" (response / load; nearly linear within {BAND:.0%})")


def original_escalates_high(ev, numbers):
    levels = ev.levels("original")
    low, high = _split(levels)
    amounts = (levels[0],) + high
    curves = ev.startups("original", amounts, numbers)
    _peaks("original", amounts, curves, numbers)
    ratios = _gain_ratios("original", amounts, curves, numbers)
    ok = all(rg > 1 + BAND for rg, _ in ratios.values())
    return ok, ("response gain relative to the smallest unbalance: " +
                ", ".join(f"{u / OZ_IN:g} oz in {rg:.3f}" for u, (rg, _) in ratios.items())
                + f" (escalation: > {1 + BAND:.2f})")


def _critical_speeds(ev, role, numbers):
    levels = ev.levels(role)
    curves = ev.startups(role, levels, numbers)
    _peaks(role, levels, curves, numbers)
    return levels, [c.peak_speed for c in curves]


def original_critical_rises(ev, numbers):
    levels, n = _critical_speeds(ev, "original", numbers)
    rise = n[-1] / n[0] - 1
    numbers["original_critical_rise_pct"] = 100 * rise
    steps_ok = all(b >= a * (1 - RES) for a, b in zip(n, n[1:]))
    ok = steps_ok and rise > RISE
    return ok, (f"critical speeds {', '.join(f'{_rpm(w):.0f}' for w in n)} rpm: "
                f"{'non-decreasing' if steps_ok else 'falls between levels'}, "
                f"rise {100 * rise:+.1f} % (rising: > {100 * RISE:.0f} %)")


def _stationary(ev, role, numbers):
    levels, n = _critical_speeds(ev, role, numbers)
    dev = max(abs(w / n[0] - 1) for w in n)
    numbers[f"{role}_critical_largest_change_pct"] = 100 * dev
    return dev <= RISE, (f"critical speeds {', '.join(f'{_rpm(w):.0f}' for w in n)} rpm, "
                         f"largest change {100 * dev:.1f} % (nearly stationary: <= "
                         f"{100 * RISE:.0f} %)")


def reduced_critical_stationary(ev, numbers):
    return _stationary(ev, "reduced", numbers)


def alternate_critical_stationary(ev, numbers):
    return _stationary(ev, "alternate", numbers)


def _branch_jumps(branch) -> list:
    """Speeds [rad/s] of a branch's folds where a run-up jumps (direction "max"), ascending."""
    return sorted(f["p"] for f in branch.folds() if f["direction"] == "max")


def _jump_counts(ev, role, numbers):
    """J(u) at every level (module docstring): folds of the branch where one exists, else the
    ramp's jumps; `<role>_<u>_jumps_from_branch` 1 or 0 says which."""
    levels = ev.levels(role)
    counts = {}
    ramp_levels = []
    for u in levels:
        b = ev.r.branch(ev.case(role), u)
        if b is None:
            ramp_levels.append(u)
            continue
        js = _branch_jumps(b)
        counts[u] = len(js)
        numbers[f"{role}_{_oz(u)}_jumps"] = float(len(js))
        numbers[f"{role}_{_oz(u)}_jumps_from_branch"] = 1.0
        if js:
            numbers[f"{role}_{_oz(u)}_first_jump_rpm"] = _rpm(js[0])
    if ramp_levels:
        curves = ev.startups(role, ramp_levels, numbers, peak=False, whole_range=True)
        for u, c in zip(ramp_levels, curves):
            counts[u] = len(c.jumps)
            numbers[f"{role}_{_oz(u)}_jumps"] = float(len(c.jumps))
            numbers[f"{role}_{_oz(u)}_jumps_from_branch"] = 0.0
            if c.jumps:
                w, before, after = c.jumps[0]
                numbers[f"{role}_{_oz(u)}_first_jump_rpm"] = _rpm(w)
                numbers[f"{role}_{_oz(u)}_first_jump_drop_mil"] = (before - after) / MIL
    return levels, {u: counts[u] for u in levels}


def original_jump_at_highest(ev, numbers):
    levels, counts = _jump_counts(ev, "original", numbers)
    low, _ = _split(levels)
    ok = counts[levels[-1]] >= 1 and all(counts[u] == 0 for u in low)
    return ok, ("jumps per level: " + ", ".join(f"{u / OZ_IN:g} oz in {k}" for u, k in
                                                counts.items()))


def alternate_no_jumps(ev, numbers):
    levels, counts = _jump_counts(ev, "alternate", numbers)
    return all(k == 0 for k in counts.values()), (
        "jumps per level: " + ", ".join(f"{u / OZ_IN:g} oz in {k}" for u, k in counts.items()))


def original_high_peak_loads(ev, numbers):
    u = ev.levels("original")[-1]
    (c,) = ev.startups("original", (u,), numbers)
    lin = ev.linear_peak_load("original") * u
    ratio = c.peak_dynamic_load / lin
    numbers[f"original_{_oz(u)}_peak_load_lbf"] = c.peak_dynamic_load / LBF
    numbers[f"original_{_oz(u)}_linear_peak_load_lbf"] = lin / LBF
    numbers[f"original_{_oz(u)}_load_over_linear_ratio"] = ratio
    return ratio > 1 + BAND, (f"peak dynamic load {c.peak_dynamic_load / LBF:.0f} lbf at "
                              f"{u / OZ_IN:g} oz in, {ratio:.2f} x the linear model's "
                              f"{lin / LBF:.0f} lbf (very high: > {1 + BAND:.2f} x)")


def reduced_escalates_less(ev, numbers):
    growth = {}
    for role in ("original", "reduced"):
        levels = ev.levels(role)
        amounts = (levels[0], levels[-1])
        curves = ev.startups(role, amounts, numbers)
        _peaks(role, amounts, curves, numbers)
        growth[role] = _gain_ratios(role, amounts, curves, numbers)[amounts[1]][0]
    return growth["reduced"] < growth["original"], (
        f"response gain, highest over smallest unbalance: reduced {growth['reduced']:.3f}, "
        f"original {growth['original']:.3f}")


def alternate_proportional(ev, numbers):
    levels = ev.levels("alternate")
    curves = ev.startups("alternate", levels, numbers)
    _peaks("alternate", levels, curves, numbers)
    ratios = _gain_ratios("alternate", levels, curves, numbers)
    worst = max(max(abs(rg - 1), abs(rh - 1)) for rg, rh in ratios.values())
    numbers["alternate_largest_gain_change_pct"] = 100 * worst
    return worst <= BAND, (f"response and load gains within {100 * worst:.1f} % of those at "
                           f"{levels[0] / OZ_IN:g} oz in (proportional: <= {BAND:.0%})")


def alternate_pivots_loaded(ev, numbers):
    levels = ev.levels("alternate")
    curves = ev.startups("alternate", levels, numbers, peak=False, whole_range=True)
    for u, c in zip(levels, curves):
        numbers[f"alternate_{_oz(u)}_unloaded_range_pct"] = 100 * c.unloaded_speed_fraction
    worst = max(c.unloaded_speed_fraction for c in curves)
    return worst <= ALMOST, (f"a pivot unloaded over at most {100 * worst:.1f} % of the speed "
                             f"range (almost everywhere loaded: <= {ALMOST:.0%})")


def _steady_fractions(ev, role, numbers):
    b = ev.steady(role, numbers)
    for k, q in enumerate(b.unloaded_fraction):
        numbers[f"{role}_steady_pad{k}_unloaded_pct"] = 100 * float(q)
    numbers[f"{role}_steady_orbit_mil"] = b.half_pp / MIL
    numbers[f"{role}_steady_orbit_clearance_pct"] = 100 * b.half_pp / b.clearance
    return b


def original_steady_pivots_separate_briefly(ev, numbers):
    b = _steady_fractions(ev, "original", numbers)
    q = [float(v) for v in b.unloaded_fraction]
    ok = all(0 < v < BRIEF for v in q)
    return ok, (f"time unloaded per pad {', '.join(f'{100 * v:.1f}' for v in q)} % "
                f"(briefly: > 0 and < {100 * BRIEF:.0f} % for every pad)")


def _in_contact(ev, role, numbers):
    b = _steady_fractions(ev, role, numbers)
    q = [float(v) for v in b.unloaded_fraction]
    return all(v == 0 for v in q), (f"time unloaded per pad {', '.join(f'{100 * v:.2f}' for v in q)}"
                                    f" % (in contact: 0 for every pad)")


def reduced_steady_pivots_in_contact(ev, numbers):
    return _in_contact(ev, "reduced", numbers)


def alternate_steady_pivots_in_contact(ev, numbers):
    return _in_contact(ev, "alternate", numbers)


def reduced_steady_orbit_about_half(ev, numbers):
    a = {role: _steady_fractions(ev, role, numbers).half_pp for role in ("original", "reduced")}
    ratio = a["reduced"] / a["original"]
    numbers["reduced_over_original_orbit_ratio"] = ratio
    lo, hi = ABOUT_HALF
    return lo < ratio < hi, (f"orbit ratio reduced / original {ratio:.2f} (about half: "
                             f"between {lo} and {hi})")


def _highest_runs(ev, numbers):
    out = {}
    for role in ROLES:
        u = ev.levels(role)[-1]
        (c,) = ev.startups(role, (u,), numbers, peak=False, whole_range=True)
        out[role] = (u, c)
    return out


def peak_pivot_load_falls(ev, numbers):
    runs = _highest_runs(ev, numbers)
    p = {}
    for role, (u, c) in runs.items():
        p[role] = c.peak_pivot_load
        numbers[f"{role}_{_oz(u)}_peak_pivot_load_lbf"] = c.peak_pivot_load / LBF
    factor = p["reduced"] / p["alternate"]
    numbers["reduced_over_alternate_peak_pivot_ratio"] = factor
    ok = p["original"] > p["reduced"] > p["alternate"] and factor >= LARGE
    return ok, (f"peak pivot load {p['original'] / LBF:.0f} > {p['reduced'] / LBF:.0f} > "
                f"{p['alternate'] / LBF:.0f} lbf? reduced / alternate {factor:.2f} (large: >= "
                f"{LARGE:g})")


def unloading_fraction_falls(ev, numbers):
    runs = _highest_runs(ev, numbers)
    f = {}
    for role, (u, c) in runs.items():
        f[role] = c.unloaded_speed_fraction
        numbers[f"{role}_{_oz(u)}_unloaded_range_pct"] = 100 * c.unloaded_speed_fraction
    ok = f["original"] > f["reduced"] > f["alternate"] and f["alternate"] <= f["reduced"] / LARGE
    return ok, (f"speed range with a pivot unloaded {100 * f['original']:.1f} > "
                f"{100 * f['reduced']:.1f} > {100 * f['alternate']:.1f} %? (the alternate at most "
                f"1/{LARGE:g} of the reduced)")


CHECKS = (
    (original_nearly_linear_low, "The original machine stays nearly linear at the lower unbalances (<= 10 oz in)."),
    (original_escalates_high, "The original machine escalates at the upper unbalances (15-20 oz in)."),
    (original_critical_rises, "The original machine's critical speed rises with unbalance."),
    (original_jump_at_highest, "The original machine's response jumps at the highest unbalance (20 oz in)."),
    (original_high_peak_loads, "The original machine has very high peak dynamic loads."),
    (reduced_escalates_less, "The reduced rotor escalates less than the original."),
    (reduced_critical_stationary, "The reduced rotor's critical speed is nearly stationary."),
    (alternate_critical_stationary, "The alternate bearings keep the critical speed stationary."),
    (alternate_proportional, "With the alternate bearings response and load are proportional to unbalance."),
    (alternate_no_jumps, "With the alternate bearings there are no jumps."),
    (alternate_pivots_loaded, "With the alternate bearings the pivots stay loaded almost everywhere."),
    (original_steady_pivots_separate_briefly, "At 6300 rpm, 20 oz in, the original's large orbit separates all its pivots briefly."),
    (reduced_steady_pivots_in_contact, "At 6300 rpm, 20 oz in, the reduced rotor's pivots stay in contact."),
    (reduced_steady_orbit_about_half, "At 6300 rpm, 20 oz in, the reduced rotor's orbit is about half the original's."),
    (alternate_steady_pivots_in_contact, "At 6300 rpm, 20 oz in, the alternate's pivots stay in contact."),
    (peak_pivot_load_falls, "Peak pivot load falls from original to reduced to alternate, the alternate by a large factor."),
    (unloading_fraction_falls, "The pivot-unloading fraction falls from original to reduced to alternate, the alternate by a large factor."),
)


def evaluate(result) -> list[PaperCheck]:
    """Every check of CHECKS on a PaperCompressorResult, in order."""
    ev = _Evidence(result)
    out = []
    for func, statement in CHECKS:
        numbers: dict = {}
        try:
            ok, reason = func(ev, numbers)
            verdict = "agrees" if ok else "disagrees"
        except NotEvaluable as exc:
            verdict, reason = "not evaluable", str(exc)
        out.append(PaperCheck(func.__name__, statement, verdict,
                              {k: float(v) for k, v in numbers.items()}, reason))
    return out


__all__ = ["evaluate", "CHECKS", "VERDICTS", "ROLES", "BAND", "RES", "RISE", "EDGE", "BRIEF",
           "ALMOST", "ABOUT_HALF", "LARGE", "NotEvaluable"]
