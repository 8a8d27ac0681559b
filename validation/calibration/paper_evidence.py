"""The calibration set: Armentrout 2022's linear-regime evidence, item by item, as numbers.

Armentrout 2022 leaves many model inputs open (pivot geometry, pad thickness, the Table-1 journal
mass, the compressor rotor's station geometry, the oil's operating viscosity, the cavitation
treatment, ...). They are inferred here from the paper's own *linear-regime* statements only --
what the machine does at small amplitude, where a linear model and the transient agree -- so that
its *nonlinear* results (orbit growth and pivot separation at large rotating loads, critical speed
against unbalance, jumps, peak loads and amplitudes, the 6300 rpm orbits, pivot-unloading
fractions) stay an independent, blind validation set (`paper-compressor` study).

Each item states the paper's words, the number they are read as, and a tolerance: the residual of
an item is r = (model - paper) / tolerance, |r| <= 1 is "reproduced". The tolerances read the
paper's own precision ("about 21 %" is quoted to the integer; a speed band "4000-4300 rpm" is
exact at its ends but read off a response plot) plus what a reconstruction of unpublished inputs
can claim:

* C1 (rotor weight and gravity loads): given to three digits; 0.5 lbm and 3 % of each load
  (the reconstruction closes them exactly by construction, so this only guards the generator).
* C2 (1987 undamped critical-speed shifts, quoted "about 21 % / 27 %"): +-2 percentage points.
* C3 (1987 6300 rpm dynamic-load reductions, "about 48 % / 72 %"): +-10 points. The 1987 response
  needs a damping the paper does not give (see `paper_readings`), so the item is read more loosely
  than C2.
* C4 (original machine, 5 and 10 oz in): the impeller-end response peaks at 4000-4300 rpm (band;
  a speed outside it counts by its distance to the nearer end over 150 rpm, half the band width),
  falls off past the peak through 6930 rpm (flag: at 6930 rpm the response is at most 0.9 of the
  peak and it never rises by more than 2 % of the peak on the way, `paper_items.falls_off`), and the machine is stable there (flag: every damped mode has a positive
  log decrement up to 6930 rpm) -- the responses are "substantially linear", which a growing mode
  would contradict. A flag that fails counts as r = 2 (a clear miss, twice a tolerance).
* C5 (reduced rotor on the original bearings): first-mode peak "about 2600 rpm": +-5 % (130 rpm).
* C6 (Table-1 bearing, 1000 lbf rotating load): "a nearly circular orbit within about 35 % of the
  bearing radial clearance, offset slightly downward, all four pivots loaded". "% of clearance" is
  read as the largest distance of the journal centre from the bearing centre over a revolution
  ("within" a circle of that radius), target 35 % +- 5 points; half the peak-to-peak excursion
  (the compressor section's zero-to-peak reading) is reported beside it. "All four pivots loaded"
  is read as the largest fraction of the revolution any pivot is unloaded, 0 +- 0.05: a pivot
  load that only touches zero for a moment (a top pad whose film is just fully cavitated at one
  instant, as with a rigid pivot here) would not be called unloaded on a plotted load history.
"""

from __future__ import annotations

from dataclasses import dataclass

FLAG_MISS = 2.0        # residual of a failed flag: two tolerances


@dataclass(frozen=True)
class Evidence:
    """One calibration item. kind: "value" (target +- tolerance), "band" (target = (low, high);
    inside: residual 0, outside: distance to the nearer end / tolerance) or "flag" (model value
    True/False; residual 0 or FLAG_MISS). unit: of target and tolerance."""

    key: str
    statement: str
    kind: str
    target: object
    tolerance: float
    unit: str
    reading: str = ""

    def residual(self, value) -> float:
        """(model - paper) / tolerance for values; see the class docstring for bands and flags."""
        if value is None:
            return float("nan")
        if self.kind == "flag":
            return 0.0 if bool(value) else FLAG_MISS
        if self.kind == "band":
            lo, hi = self.target
            off = min(0.0, value - lo) + max(0.0, value - hi)
            return off / self.tolerance
        return (float(value) - float(self.target)) / self.tolerance

    def paper_text(self) -> str:
        if self.kind == "flag":
            return "yes"
        if self.kind == "band":
            return f"{self.target[0]:g}-{self.target[1]:g} {self.unit}"
        return f"{self.target:g} {self.unit}"


EVIDENCE = (
    Evidence("C1.weight", "rotating weight 625 lbm (Table 2)", "value", 625.0, 0.5, "lbm"),
    Evidence("C1.load_impeller", "gravity load on the impeller-end bearing about 770 lbf down",
             "value", 770.0, 23.1, "lbf"),
    Evidence("C1.load_coupling", "gravity load on the coupling-end bearing about 145 lbf up",
             "value", -145.0, 4.35, "lbf", "signed downward"),
    Evidence("C2.shift1", "1987 study, 450,000 / 350,000 lbf/in: the reduced shaft lowers the first "
             "undamped critical by about 21 %", "value", 21.0, 2.0, "%"),
    Evidence("C2.shift2", "... and the second by about 27 %", "value", 27.0, 2.0, "%"),
    Evidence("C3.impeller", "1987 response, 4.5 oz in at the impeller: at 6300 rpm the reduced shaft "
             "lowers the impeller-end dynamic bearing load by about 48 %", "value", -48.0, 10.0, "%"),
    Evidence("C3.coupling", "... and the coupling-end load by about 72 %", "value", -72.0, 10.0, "%"),
    Evidence("C4.peak", "original rotor and bearings, 5 and 10 oz in: first-mode peak of the "
             "impeller-end response at 4000-4300 rpm", "band", (4000.0, 4300.0), 150.0, "rpm"),
    Evidence("C4.falloff", "... falling off past the peak through about 6930 rpm", "flag", True, 1.0,
             "", "at 6930 rpm at most 0.9 of the peak, no rise over 2 % of the peak after it"),
    Evidence("C4.stable", "... substantially linear, i.e. no growing mode up to 6930 rpm", "flag",
             True, 1.0, "", "every damped mode of the linear pad-DOF model has a positive log "
             "decrement from 1000 to 6930 rpm"),
    Evidence("C5.peak", "reduced rotor on the original bearings, 5 and 10 oz in: first-mode peak "
             "about 2600 rpm", "value", 2600.0, 130.0, "rpm"),
    Evidence("C6.radius", "Table-1 bearing, 1000 lbf rotating load: a nearly circular orbit within "
             "about 35 % of the bearing radial clearance", "value", 35.0, 5.0, "% C_b",
             "largest distance of the journal centre from the bearing centre"),
    Evidence("C6.loaded", "... all four pivots loaded", "value", 0.0, 0.05, "of a revolution",
             "the largest fraction of the revolution a pivot carries no load"),
)

BY_KEY = {e.key: e for e in EVIDENCE}


def objective(values: dict, keys=None) -> float:
    """Sum of squared residuals over `keys` (default all items with a value); NaN residuals
    (an item the evaluation could not compute) count as 10 (a computation that fails is worse
    than any miss)."""
    total = 0.0
    for e in EVIDENCE:
        if (keys is not None and e.key not in keys) or e.key not in values:
            continue
        r = e.residual(values[e.key])
        total += 100.0 if r != r else r * r
    return total
