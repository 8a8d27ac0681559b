"""`--model KEY=VALUE[,KEY=VALUE]` on every subcommand that takes a case: the paper-literal model
options (`tpjb.nonlinear.bearing.ModelOptions`: film parabolic|literal, cavitation bounded|none,
pad_inertia contact|literal) and the leading-edge inlet pressure (`tpjb.nonlinear.bearing.Inlet`:
supply_pressure, a gauge pressure with units, and ram_fraction, a number) for every bearing of the
case (the inlet keys for every bearing with pad edges, i.e. not a plain one).

The options become changes of a run request (`tpjb.validation.pipeline.request`: a
`ModelOption` per [model] key, an `InletValue` per inlet key), `args.request`; a command that
reads a case file gets the request's serialised form, a small TOML file that `extends` the case and
sets its `[model]` table and, for the inlet keys, each bearing's `[bearing.<name>]`
supply_pressure / ram_fraction (the same thing a user writes by hand, see `tpjb.reference.cases`;
a machine whose bearings live in a bearing file gets a bearing variant that extends that file, and
its `[machine] bearing_file` points at it), in a temporary folder that lives as long as the
command (`args.case`). Both load to the same bearings (tested), so the options reach the transient
and the linear models alike.
"""

from __future__ import annotations

import atexit
import dataclasses
import math
import shutil
import tempfile
from pathlib import Path

from tpjb.nonlinear.bearing import MAX_RAM_FRACTION, MAX_SUPPLY_PRESSURE, Inlet, ModelOptions
from tpjb.nonlinear.errors import InputError

HELP = ("model options for every bearing, e.g. 'film=literal,cavitation=none' or "
        "'supply_pressure=20psi,ram_fraction=0.1' (film: parabolic | literal; cavitation: bounded | "
        "none; pad_inertia: contact | literal; supply_pressure: leading-edge oil pressure, gauge, "
        "0-1 MPa; ram_fraction: part of rho U^2/2 added to it, 0-1; default: the case's)")
INLET_FIELDS = ("supply_pressure", "ram_fraction")
_DIR: list[Path] = []


def parse(text: str) -> dict:
    """{option: value} of a --model text; InputError naming the option, the value and the allowed
    set or range (model options checked by ModelOptions itself, the inlet keys by their units and
    `Inlet`'s range)."""
    fields = {f.name for f in dataclasses.fields(ModelOptions)} | set(INLET_FIELDS)
    out = {}
    for part in (p.strip() for p in text.split(",")):
        key, sep, value = part.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or key not in fields:
            raise InputError("--model", part, f"KEY=VALUE with KEY one of {', '.join(sorted(fields))}")
        if key in out:
            raise InputError(f"--model {key}", part, "each KEY at most once")
        out[key] = value
    ModelOptions(**{k: v for k, v in out.items() if k not in INLET_FIELDS})   # allowed sets
    _inlet(out)
    return out


def _inlet(options: dict) -> Inlet:
    """The `Inlet` of the inlet keys of parsed options (checked: units, range)."""
    from tpjb.reference import units

    args = {}
    if "supply_pressure" in options:
        text = options["supply_pressure"]
        try:
            p = units.to_si(text, "pressure", "--model supply_pressure")
        except InputError as exc:
            raise InputError("--model supply_pressure", text, exc.allowed) from None
        if not (math.isfinite(p) and 0.0 <= p <= MAX_SUPPLY_PRESSURE):
            raise InputError("--model supply_pressure", text,
                             f"a gauge pressure in [0, {MAX_SUPPLY_PRESSURE:g}] Pa (e.g. '20psi')")
        args["supply_pressure"] = p
    if "ram_fraction" in options:
        text = options["ram_fraction"]
        try:
            k = float(text)
        except ValueError:
            k = math.nan
        if not (math.isfinite(k) and 0.0 <= k <= MAX_RAM_FRACTION):
            raise InputError("--model ram_fraction", text, f"a number in [0, {MAX_RAM_FRACTION:g}]")
        args["ram_fraction"] = k
    return Inlet(**args)


def _folder() -> Path:
    if not _DIR:
        _DIR.append(Path(tempfile.mkdtemp(prefix="tpjb-model-")))
        atexit.register(shutil.rmtree, _DIR[0], True)
    return _DIR[0]


def request(case, options: dict):
    """The run request (`tpjb.validation.pipeline.request.RunRequest`) of `case` (a name, a path
    or a request) with the parsed options: a `ModelOption` per [model] key, an `InletValue` per
    inlet key (its SI value and the text as written), in sorted key order."""
    from tpjb.validation.pipeline.request import InletValue, ModelOption, as_request

    inlet = _inlet(options)
    changes = [InletValue(k, getattr(inlet, k), options[k] if k == "supply_pressure" else None)
               if k in INLET_FIELDS else ModelOption(k, v) for k, v in sorted(options.items())]
    return as_request(case).with_changes(*changes)


def variant(case: str, options: dict) -> str:
    """Path of the serialised form of `request(case, options)`: a variant case file of `case`
    with the options (module docstring), in a temporary folder that lives as long as the
    process."""
    return request(case, options).write_toml(_folder())


def apply(args) -> None:
    """With --model: `args.request` (`args.requests`) the run request(s) of the case(s) with the
    options, and `args.case` (`args.cases`) the path of its serialised form, for the commands
    that read a case file (no-op without --model)."""
    text = getattr(args, "model", None)
    if not text:
        return
    options = parse(text)
    if hasattr(args, "case"):
        args.request = request(args.case, options)
        args.case = args.request.write_toml(_folder())
    if hasattr(args, "cases"):
        args.requests = [request(c, options) for c in args.cases]
        args.cases = [r.write_toml(_folder()) for r in args.requests]
