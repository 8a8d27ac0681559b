"""`--model KEY=VALUE[,KEY=VALUE]` on every subcommand that takes a case: the paper-literal model
options (`tpjb.nonlinear.bearing.ModelOptions`: film parabolic|literal, cavitation bounded|none,
pad_inertia contact|literal) for every bearing of the case.

It is sugar for a variant case file: the option writes a two-table TOML file that `extends` the
case and sets its `[model]` table (the same thing a user writes by hand, see
`tpjb.reference.cases`), in a temporary folder that lives as long as the command, and the command
runs on that file. So the options reach the transient and the linear models by the one route
every case input takes.
"""

from __future__ import annotations

import atexit
import dataclasses
import shutil
import tempfile
from pathlib import Path

from tpjb.nonlinear.bearing import ModelOptions
from tpjb.nonlinear.errors import InputError

HELP = ("model options for every bearing, e.g. 'film=literal,cavitation=none' (film: parabolic | "
        "literal; cavitation: bounded | none; pad_inertia: contact | literal; default: the case's)")
_DIR: list[Path] = []


def parse(text: str) -> dict:
    """{option: value} of a --model text; InputError naming the option, the value and the allowed
    set (checked by ModelOptions itself)."""
    fields = {f.name for f in dataclasses.fields(ModelOptions)}
    out = {}
    for part in (p.strip() for p in text.split(",")):
        key, sep, value = part.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or key not in fields:
            raise InputError("--model", part, f"KEY=VALUE with KEY one of {', '.join(sorted(fields))}")
        out[key] = value
    ModelOptions(**out)                           # every value checked against its allowed set
    return out


def variant(case: str, options: dict) -> str:
    """Path of a variant of `case` (a built-in name or a TOML path) with the `[model]` options."""
    if not _DIR:
        _DIR.append(Path(tempfile.mkdtemp(prefix="tpjb-model-")))
        atexit.register(shutil.rmtree, _DIR[0], True)
    base = case if not case.endswith(".toml") else str(Path(case).resolve())
    stem = Path(case).stem
    tag = "+".join(f"{k}={v}" for k, v in sorted(options.items()))
    lines = ["[case]", f'name = "{stem}+{tag}"', f"extends = {base!r}".replace("'", '"'),
             f'summary = "{stem} with model options {tag} (tpjb --model)"', "", "[model]"]
    lines += [f'{k} = "{v}"' for k, v in sorted(options.items())]
    path = _DIR[0] / f"{stem}+{tag}.toml"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def apply(args) -> None:
    """Replace the case(s) of parsed arguments by their --model variants (no-op without --model)."""
    text = getattr(args, "model", None)
    if not text:
        return
    options = parse(text)
    if hasattr(args, "case"):
        args.case = variant(args.case, options)
    if hasattr(args, "cases"):
        args.cases = [variant(c, options) for c in args.cases]
