"""Which designs pass the linear screen, which go on to the startups, and the final order.

    screen_verdict(record, rules) -> (passed, reasons)
    linear_score(record) -> float                 lower is better
    select_for_startup(records, rules, always=("base",)) -> [design id]
    pareto_layers(points) -> [layer]              non-dominated sorting, both objectives minimised
    rank(linear, startup, rules) -> {design id: Ranking}

Screen (the gates of [screen]): a design passes when its linear record is "ok", its least log
decrement over the stability speeds is at least `min_log_dec` (API 617 asks 0.1 of a machine's
first forward mode; a negative value is a growing mode) and its smallest static film over the
screen's speeds is at least `min_film`.

Linear score: S = max over bearings of F_dyn / W, the peak linear dynamic bearing load over the
response speeds at the study unbalance divided by the bearing's static load. It is the linear
stand-in for what the startups judge: a pad unloads when the dynamic load at its pivot exceeds its
static share (S > 1 means the linear response already takes a bearing's load through zero), and
the peak pivot load grows with F_dyn. The `top` passing designs with the lowest S (ties: the larger
least log decrement, then the id) go to the startup stage, together with the `always` designs
(the base design, to compare against) whatever their screen.

Final order, for designs with startups: first the acceptable ones (every run through without a
film contact, no jump, minimum film over the startups at least `min_film_startup`), then the rest;
inside each group by Pareto layer on (peak pivot load, unloaded fraction) -- layer 1 is the designs
no other design of the group beats on both -- then by peak pivot load, then id. Then the designs
screened but not started, by (screen passed first, S, id); invalid and failed designs are not
ranked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Rules:
    """Gates and selection: min_film [m] and min_log_dec of the screen, top (designs to the
    startup stage), min_film_startup [m] (the acceptability gate over the startups)."""

    min_film: float = 0.0
    min_log_dec: float = 0.0
    top: int = 8
    min_film_startup: float = 0.0

    def identity(self) -> dict:
        return {"min_film": self.min_film, "min_log_dec": self.min_log_dec, "top": self.top,
                "min_film_startup": self.min_film_startup}


@dataclass(frozen=True)
class Ranking:
    """A design's place: rank (1 = best), stage it was judged on ("startup" or "linear"),
    screen verdict and reasons, linear score, Pareto layer (startup-judged designs, else 0) and
    whether it met the startup gates (`acceptable`)."""

    rank: int
    stage: str
    screen_passed: bool
    screen_reasons: str
    linear_score: float
    pareto_layer: int = 0
    acceptable: bool = False


def screen_verdict(rec, rules: Rules) -> tuple[bool, str]:
    """(passed, '; '-joined reasons for failing) of a LinearRecord."""
    if rec.status != "ok":
        return False, f"{rec.status}: {rec.reason}"
    reasons = []
    if not rec.least_log_dec >= rules.min_log_dec:
        reasons.append(f"least log dec {rec.least_log_dec:.3f} < {rules.min_log_dec:g}")
    if not rec.min_film >= rules.min_film:
        reasons.append(f"min film {rec.min_film:.3e} m < {rules.min_film:.3e} m")
    return not reasons, "; ".join(reasons)


def linear_score(rec) -> float:
    """S = max_b F_dyn,b / W_b (module docstring); inf for a record that is not "ok"."""
    if rec.status != "ok":
        return math.inf
    return float(max(f / w for f, w in zip(rec.peak_dynamic_load, rec.static_load)))


def select_for_startup(records: dict, rules: Rules, always=("base",)) -> list[str]:
    """Design ids for the startup stage (module docstring), sorted."""
    passing = [r for r in records.values() if screen_verdict(r, rules)[0]]
    passing.sort(key=lambda r: (linear_score(r), -r.least_log_dec, r.design))
    chosen = {r.design for r in passing[:rules.top]}
    chosen |= {d for d in always if d in records and records[d].status == "ok"}
    return sorted(chosen)


def pareto_layers(points: dict) -> dict:
    """{id: layer} of points {id: (a, b)}, both minimised: layer 1 are the points no other point
    dominates (<= in both, < in one); layer k those left after removing layers 1..k-1. NaN
    coordinates go to a last layer."""
    finite = {k: p for k, p in points.items() if all(math.isfinite(v) for v in p)}
    out = {k: 0 for k in points}
    rest = dict(finite)
    layer = 0
    while rest:
        layer += 1
        front = [k for k, p in rest.items()
                 if not any(q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1])
                            for j, q in rest.items() if j != k)]
        for k in front:
            out[k] = layer
            del rest[k]
    for k in points:
        if k not in finite:
            out[k] = layer + 1
    return out


def acceptable(rec, rules: Rules) -> bool:
    """A StartupRecord meets the startup gates (module docstring)."""
    return (rec.status == "ok" and rec.jumps == 0 and math.isfinite(rec.min_film)
            and rec.min_film >= rules.min_film_startup)


def rank(linear: dict, startup: dict, rules: Rules) -> dict:
    """{design id: Ranking} (module docstring); invalid / failed designs are left out."""
    verdicts = {k: screen_verdict(r, rules) for k, r in linear.items()}
    scores = {k: linear_score(r) for k, r in linear.items()}
    started = {k: r for k, r in startup.items() if r.status in ("ok", "stopped")}
    groups = {True: {}, False: {}}
    for k, r in started.items():
        groups[acceptable(r, rules)][k] = (r.peak_pivot_load, r.unloaded_fraction)
    order, layers = [], {}
    for ok in (True, False):
        lay = pareto_layers(groups[ok])
        layers.update(lay)
        order += sorted(groups[ok], key=lambda k: (lay[k], _nan_last(started[k].peak_pivot_load), k))
    rest = [k for k, r in linear.items() if r.status == "ok" and k not in started]
    order += sorted(rest, key=lambda k: (not verdicts[k][0], scores[k], k))
    out = {}
    for i, k in enumerate(order):
        judged = "startup" if k in started else "linear"
        out[k] = Ranking(rank=i + 1, stage=judged, screen_passed=verdicts[k][0],
                         screen_reasons=verdicts[k][1], linear_score=scores[k],
                         pareto_layer=layers.get(k, 0),
                         acceptable=judged == "startup" and acceptable(started[k], rules))
    return out


def _nan_last(v: float) -> float:
    return v if math.isfinite(v) else math.inf
