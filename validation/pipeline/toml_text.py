"""TOML text of a parsed TOML document (the inverse of `tomllib.loads` for case files).

    dumps(document) -> str        tomllib.loads(dumps(d)) == d for every document tomllib returns
                                  (tables, arrays, arrays of tables, strings, integers, floats,
                                  booleans; dates and times are not written)

Layout: a table's plain values first (`key = value`), then its sub-tables (`[a.b]`) and arrays of
tables (`[[a.b]]`), recursively, so that every key lands in the table it came from. A table with a
`value` key (a cited value, ``{ value = "4.0 in", source = "..." }``) and every table inside an array
of plain values are written inline, as case files write them. Strings are TOML basic strings with
\\, " and control characters escaped; floats are written by `repr` (shortest text that reads back to
the same float; inf and nan as TOML's inf and nan).

Used to write the serialised form of a run request (`request.RunRequest.write_toml`) and by the
sweep to write a design's self-contained machine case (`tpjb.validation.sweep.variant`): the file
the pipeline loads is then exactly the document the sweep built and hashed.
"""

from __future__ import annotations

import math
import re

from tpjb.nonlinear.errors import InputError

_BARE = re.compile(r"[A-Za-z0-9_-]+")          # whole key (fullmatch: "$" would pass "0\n")
_ESCAPES = {"\\": "\\\\", '"': '\\"', "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f",
            "\r": "\\r"}


def _key(k) -> str:
    if not isinstance(k, str):
        raise InputError("TOML key", k, "a string")
    return k if _BARE.fullmatch(k) else _string(k)


def _string(s: str) -> str:
    out = []
    for ch in s:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04X}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _is_inline_table(v) -> bool:
    """Cited values are written inline, the way case files write them."""
    return isinstance(v, dict) and "value" in v


def _is_table_array(v) -> bool:
    return isinstance(v, list) and len(v) > 0 and all(isinstance(e, dict) for e in v)


def _value(v) -> str:
    """One value in inline form."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, list):
        return "[" + ", ".join(_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }" if v else "{}"
    raise InputError("TOML value", repr(v), "a string, number, boolean, array or table")


def _table(lines: list[str], path: tuple[str, ...], table: dict, header: str | None) -> None:
    if header is not None:
        lines.append("")
        lines.append(header)
    subs = []
    for k, v in table.items():
        if isinstance(v, dict) and not _is_inline_table(v):
            subs.append((k, v, False))
        elif _is_table_array(v):
            subs.append((k, v, True))
        else:
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v, is_array in subs:
        p = path + (_key(k),)
        if is_array:
            for element in v:
                _table(lines, p, element, f"[[{'.'.join(p)}]]")
        else:
            _table(lines, p, v, f"[{'.'.join(p)}]")


def dumps(document: dict) -> str:
    """TOML text of `document` (module docstring)."""
    if not isinstance(document, dict):
        raise InputError("TOML document", type(document).__name__, "a table (dict)")
    lines: list[str] = []
    _table(lines, (), document, None)
    return "\n".join(lines).lstrip("\n") + "\n"
