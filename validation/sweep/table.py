"""The sweep's table: one row per design, inputs and scores with units, as CSV and JSON.

    rows(space, designs, base_bearings, linear, startup, ranking) -> (rows, units)
    write_csv(path, rows, units) / write_json(path, rows, units, extra)
    same_rows(a, b) -> bool            bit-for-bit equality (NaN equal to NaN)

Columns (display units are US customary, as the other `tpjb` commands print; `units` maps every
column to its unit, '' for dimensionless and text): design id, rank, the stage it was ranked on,
the screen verdict and its reasons, the axis levels, every input an axis varies for every bearing
(the design's value or the base case's, `space.PARAMETERS` units), the linear record's values and
score, and, for designs that were started, the startup summary (design-level worst values, then per
bearing). A column a design has no value for holds NaN (numbers) or '' (text). Values are the
records' SI numbers divided by the exact unit constants of `tpjb.reference.units`, so equal
records give equal rows bit for bit; no timing is in the table.
"""

from __future__ import annotations

import csv
import io
import json
import math

from tpjb.reference.units import DEG, INCH, LBF, LBF_PER_IN, MIL, RPM

NAN = math.nan
SCALE = {"": 1.0, "deg": DEG, "in": INCH, "mil": MIL, "lbf": LBF, "lbf/in": LBF_PER_IN,
         "rpm": RPM, "cpm": RPM, "kW": 1e3, "%": 0.01}


def _si_to(value, unit: str):
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value) / SCALE[unit] if unit in SCALE and unit else value
    return value


def _varied(space) -> list[tuple[str, str]]:
    from tpjb.validation.sweep.space import PARAMETERS

    touched = set().union(*(a.touches() for a in space.axes)) if space.axes else set()
    return [(b, p) for b in space.bearings for p in PARAMETERS if (b, p) in touched]


def rows(space, designs, base_bearings: dict, linear: dict, startup: dict, ranking: dict):
    """(rows: list of dicts in design-id order, units: {column: unit}) (module docstring)."""
    from tpjb.validation.sweep.space import PARAMETERS

    varied = _varied(space)
    names = list(space.bearings)
    units: dict = {"design": "", "rank": "", "ranked_on": "", "screen_passed": "",
                   "screen_reasons": "", "status": "", "reason": "", "levels": ""}
    for b, p in varied:
        units[f"{b}.{p}"] = PARAMETERS[p].unit
    units.update({"linear_score": "", "least_log_dec": "", "least_log_dec_speed": "rpm",
                  "least_log_dec_frequency": "cpm", "min_film": "mil", "min_film_bearing": "",
                  "min_film_speed": "rpm", "power_loss": "kW"})
    for b in names:
        units.update({f"{b}.static_load": "lbf", f"{b}.static_pivot_load": "lbf",
                      f"{b}.peak_response": "mil", f"{b}.peak_response_speed": "rpm",
                      f"{b}.peak_dynamic_load": "lbf", f"{b}.rated_dynamic_load": "lbf"})
    units.update({"startup_status": "", "startup_reason": "", "acceptable": "", "pareto_layer": "",
                  "peak_pivot_load": "lbf", "unloaded_fraction": "%", "jumps": "",
                  "startup_min_film": "mil", "peak_half_pp": "mil"})
    for b in names:
        units.update({f"{b}.startup_peak_pivot_load": "lbf", f"{b}.startup_min_pivot_load": "lbf",
                      f"{b}.startup_unloaded_fraction": "%", f"{b}.startup_jumps": "",
                      f"{b}.startup_peak_half_pp": "mil", f"{b}.startup_peak_speed": "rpm",
                      f"{b}.startup_min_film": "mil"})
    out = []
    for d in sorted(designs, key=lambda d: d.id):
        lin = linear[d.id]
        rk = ranking.get(d.id)
        row = {"design": d.id, "rank": rk.rank if rk else 0,
               "ranked_on": rk.stage if rk else "", "screen_passed": bool(rk.screen_passed) if rk else False,
               "screen_reasons": rk.screen_reasons if rk else "", "status": lin.status,
               "reason": lin.reason,
               "levels": "; ".join(f"{k}={v}" for k, v in space.level_labels(d).items()) or "base"}
        for b, p in varied:
            row[f"{b}.{p}"] = d.value(b, p, base_bearings[b])
        row.update({"linear_score": rk.linear_score if rk else NAN,
                    "least_log_dec": lin.least_log_dec, "least_log_dec_speed": lin.least_log_dec_speed,
                    "least_log_dec_frequency": lin.least_log_dec_frequency, "min_film": lin.min_film,
                    "min_film_bearing": lin.min_film_bearing, "min_film_speed": lin.min_film_speed,
                    "power_loss": lin.power_loss})
        for b in names:
            i = lin.bearings.index(b) if b in lin.bearings else None
            for col, vals in (("static_load", lin.static_load), ("static_pivot_load", lin.static_pivot_load),
                              ("peak_response", lin.peak_response),
                              ("peak_response_speed", lin.peak_response_speed),
                              ("peak_dynamic_load", lin.peak_dynamic_load),
                              ("rated_dynamic_load", lin.rated_dynamic_load)):
                row[f"{b}.{col}"] = vals[i] if i is not None else NAN
        st = startup.get(d.id)
        row.update({"startup_status": st.status if st else "", "startup_reason": st.reason if st else "",
                    "acceptable": bool(rk.acceptable) if rk else False,
                    "pareto_layer": rk.pareto_layer if rk else 0,
                    "peak_pivot_load": st.peak_pivot_load if st else NAN,
                    "unloaded_fraction": st.unloaded_fraction if st else NAN,
                    "jumps": st.jumps if st else 0, "startup_min_film": st.min_film if st else NAN,
                    "peak_half_pp": st.peak_half_pp if st else NAN})
        for b in names:
            per = _per_bearing(st, b)
            for col, v in per.items():
                row[f"{b}.startup_{col}"] = v
        out.append({k: _si_to(v, units[k]) for k, v in row.items()})
    return out, units


def _per_bearing(st, b: str) -> dict:
    """The worst over a design's runs at bearing b (NaN without startups)."""
    keys = ("peak_pivot_load", "min_pivot_load", "unloaded_fraction", "jumps", "peak_half_pp",
            "peak_speed", "min_film")
    if st is None or b not in st.bearings or not st.runs:
        return {k: (0 if k == "jumps" else NAN) for k in keys}
    i = st.bearings.index(b)

    def worst(attr, pick):
        vals = [getattr(r, attr)[i] for r in st.runs if len(getattr(r, attr)) > i]
        vals = [v for v in vals if math.isfinite(v)]
        return pick(vals) if vals else NAN

    runs = [r for r in st.runs if len(r.peak_half_pp) > i and math.isfinite(r.peak_half_pp[i])]
    top = max(runs, key=lambda r: r.peak_half_pp[i]) if runs else None
    return {"peak_pivot_load": worst("peak_pivot_load", max),
            "min_pivot_load": worst("min_pivot_load", min),
            "unloaded_fraction": worst("unloaded_fraction", max),
            "jumps": sum(len(r.jump_speeds[i]) for r in st.runs if len(r.jump_speeds) > i),
            "peak_half_pp": top.peak_half_pp[i] if top else NAN,
            "peak_speed": top.peak_speed[i] if top else NAN,
            "min_film": worst("min_film", min)}


def header(column: str, unit: str) -> str:
    return f"{column} [{unit}]" if unit else column


def _cell(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def csv_text(rows: list, units: dict) -> str:
    """CSV text: a header of `column [unit]`, then the rows; floats by `repr` (exact)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    cols = list(units)
    w.writerow([header(c, units[c]) for c in cols])
    for r in rows:
        w.writerow([_cell(r.get(c, "")) for c in cols])
    return buf.getvalue()


def write_csv(path, rows: list, units: dict) -> str:
    from tpjb.nonlinear.results import write_atomic

    return write_atomic(path, csv_text(rows, units))


def _json_safe(obj):
    if isinstance(obj, dict):
        return {str(k): _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def write_json(path, rows: list, units: dict, extra: dict | None = None) -> str:
    """{"units": {column: unit}, "rows": [...], **extra} as standard JSON (NaN and inf -> null)."""
    from tpjb.nonlinear.results import write_atomic

    doc = {"units": units, "rows": rows, **(extra or {})}
    return write_atomic(path, json.dumps(_json_safe(doc), indent=1))


def same_rows(a: list, b: list) -> bool:
    """Bit-for-bit equality of two tables (NaN equals NaN, -0.0 differs from 0.0)."""
    from tpjb.validation.sweep.cache import canonical_json

    return len(a) == len(b) and all(canonical_json(x) == canonical_json(y) and
                                    _floats_identical(x, y) for x, y in zip(a, b))


def _floats_identical(x: dict, y: dict) -> bool:
    import struct

    for k in x:
        u, v = x[k], y.get(k)
        if isinstance(u, float) and isinstance(v, float):
            if struct.pack("<d", u) != struct.pack("<d", v):
                return False
    return True
