"""Case inheritance: a variant file names its base in ``[case] extends`` and holds only its overrides.

    merge(base, override)                 -> dict   (deep merge of two parsed TOML documents)
    resolve(raw, source, locate)          -> (dict, bases)   (follow the extends chain, merge)

Merge rule (the variant wins):
* a table present in both files is merged key by key, recursively;
* every other value is replaced whole by the variant's: numbers, strings, arrays, arrays of tables
  (``[[rotor.shaft]]``: the variant's list, all of it; arrays are never merged element by element,
  since their entries have no names to match), and cited values ``{ value = ..., source = ... }``
  (a value and its citation belong together: overriding the value drops the base's citation);
* a key cannot be deleted, only overridden;
* ``[case]``: a variant names itself, so its ``name`` and ``summary`` are required and replace the
  base's; ``description`` and ``references`` are inherited unless given; ``extends`` is consumed.

Base lookup: ``extends`` is a built-in case name (``"table1_bearing"``) or a path to a TOML file
(it ends in ``.toml`` or contains a ``/``), relative to the variant's own file. A base may extend
another (a chain); a cycle is an InputError naming the chain. A relative file reference written in
a base (``[machine] bearing_file``) is made absolute against the base's own folder before the
merge, so that a variant in another folder still finds it; the variant's own references stay
relative to the variant's file.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

from tpjb.nonlinear.errors import InputError

# (table, key) of values that are paths relative to the file that writes them.
PATH_KEYS = (("machine", "bearing_file"),)


def _is_cited(value) -> bool:
    """A cited value ``{ value = ..., source = ... }`` is one value, not a table to merge."""
    return isinstance(value, dict) and "value" in value


def merge(base: dict, override: dict) -> dict:
    """Deep merge of two parsed TOML tables (module docstring); new dict, inputs untouched."""
    out = copy.deepcopy(base)
    for key, value in override.items():
        old = out.get(key)
        if (isinstance(old, dict) and isinstance(value, dict)
                and not _is_cited(old) and not _is_cited(value)):
            out[key] = merge(old, value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _absolute_paths(raw: dict, source: str) -> dict:
    """`raw` with the relative PATH_KEYS made absolute against the folder of `source`."""
    out = copy.deepcopy(raw)
    folder = Path(source).parent
    for table, key in PATH_KEYS:
        t = out.get(table)
        if not isinstance(t, dict) or key not in t:
            continue
        holder, name = (t[key], "value") if _is_cited(t[key]) else (t, key)
        if isinstance(holder[name], str) and not Path(holder[name]).expanduser().is_absolute():
            holder[name] = str(folder / holder[name])
    return out


def _key(source: str) -> str:
    return os.path.realpath(source)


def resolve(raw: dict, source: str, locate) -> tuple[dict, tuple[str, ...]]:
    """Follow ``[case] extends`` from the document `raw` read from `source` and merge the chain.

    locate(text, source) -> (raw, source) reads the base named `text` by the file `source` (a
    built-in name, or a path relative to it) and raises InputError when there is none.
    Returns (merged document without `extends`, the base files nearest first); a document without
    `extends` comes back unchanged with no bases.
    """
    chain = [source]
    docs = [raw]
    while True:
        case = docs[-1].get("case")
        if not isinstance(case, dict) or "extends" not in case:
            break
        here = chain[-1]
        text = case["extends"]
        if _is_cited(text):
            text = text["value"]
        if not isinstance(text, str) or not text.strip():
            raise InputError("case.extends", text, "a built-in case name or a path to a TOML file "
                             "relative to this file", here)
        for key in ("name", "summary"):
            if key not in case:
                raise InputError(f"case.{key}", "<missing>", "a variant's own name and summary "
                                 "(required with [case] extends)", here)
        try:
            base_raw, base_source = locate(text, here)
        except InputError as exc:
            raise InputError("case.extends", text, exc.allowed, here) from None
        if _key(base_source) in {_key(s) for s in chain}:
            names = " -> ".join(Path(s).name for s in chain + [base_source])
            raise InputError("case.extends", text, f"a chain of bases without a cycle ({names})",
                             here)
        chain.append(base_source)
        docs.append(base_raw)
    merged = docs[-1]
    for i in range(len(docs) - 2, -1, -1):      # docs[i] extends docs[i + 1], read from chain[i + 1]
        merged = merge(_absolute_paths(merged, chain[i + 1]), _without_extends(docs[i]))
    return merged, tuple(chain[1:])


def _without_extends(doc: dict) -> dict:
    out = dict(doc)
    if isinstance(out.get("case"), dict):
        out["case"] = {k: v for k, v in out["case"].items() if k != "extends"}
    return out
