"""Records cached by content: the same design on the same case with the same code is computed once.

    code_version() -> str                          tpjb version + hash of the model source files
    record_key(stage, design_text, settings, base_text, code) -> str    sha256 hex digest
    RecordCache(folder): get(stage, key) -> dict | None, put(stage, key, record_dict)

Key. sha256 of the canonical JSON (sorted keys, no whitespace, `repr` floats) of
{stage, design case file text, stage settings, base case document, code version}. The design's case
file (`variant.variant_text`) holds every input of the design (the base case with the design's
changes), so two designs that change the same inputs share a key whatever their ids; the base
document is included as well so that the key names the base explicitly. The code version is the
installed tpjb version and the sha256 of every source file that computes a record: the packages
nonlinear, linear, reference (with its case files; not the design-space files, whose content
reaches the key through the design and the settings), validation's pipeline, and the sweep modules
that build a design's case and compute its record (`SWEEP_FILES`; not the engine, ranking or
table, which only move and order records), read in sorted order; any edit to them makes a new key (a git revision would miss uncommitted edits).

Store. One JSON file per record, `<folder>/<stage>/<key[:2]>/<key>.json`, written atomically
(`tpjb.nonlinear.results.write_atomic`), so an interrupted sweep leaves whole records or none. NaN
is written as JSON's non-standard NaN token (Python's json reads it back exactly); floats keep all
their digits (`repr`), so a record read back equals the one written bit for bit.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
from pathlib import Path

CODE_PARTS = ("nonlinear", "linear", "reference", "validation/pipeline")
# the sweep's own modules that build a design's case and compute its record (the space parser,
# engine, ranking and table do not: a design's content reaches the key through its case file)
SWEEP_FILES = ("toml_text.py", "variant.py", "linear_stage.py", "nonlinear_stage.py")
_SUFFIXES = (".py", ".toml")


def canonical_json(obj) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=True)


@functools.lru_cache(maxsize=1)
def code_version() -> str:
    """'<tpjb version>+src.<sha256 of the record-computing sources, 16 hex digits>'."""
    from tpjb.nonlinear.results import software_version

    h = hashlib.sha256()
    for part in CODE_PARTS:
        folder = _folder(part)
        for p in sorted(folder.rglob("*")):
            rel = p.relative_to(folder).parts
            if p.suffix in _SUFFIXES and p.is_file() and "__pycache__" not in rel \
                    and "spaces" not in rel:
                h.update(p.relative_to(folder).as_posix().encode())
                h.update(b"\0")
                h.update(p.read_bytes())
                h.update(b"\0")
    folder = Path(__file__).resolve().parent
    for name in SWEEP_FILES:
        h.update(f"sweep/{name}".encode() + b"\0" + (folder / name).read_bytes() + b"\0")
    return f"{software_version()}+src.{h.hexdigest()[:16]}"


def _folder(part: str) -> Path:
    """The installed folder of a code part (editable installs map tpjb.x to ./x)."""
    import importlib

    mod = importlib.import_module("tpjb." + part.replace("/", "."))
    return Path(mod.__file__).resolve().parent


def record_key(stage: str, design_text: str, settings: dict, base_text: str, code: str) -> str:
    """sha256 hex digest of the canonical JSON of the record's inputs (module docstring)."""
    doc = {"stage": stage, "design": design_text, "settings": settings, "base": base_text,
           "code": code}
    return hashlib.sha256(canonical_json(doc).encode()).hexdigest()


class RecordCache:
    """JSON records under `folder` (module docstring); `folder=None` caches nothing."""

    def __init__(self, folder: str | os.PathLike | None):
        self.folder = None if folder is None else Path(folder)

    def _path(self, stage: str, key: str) -> Path:
        return self.folder / stage / key[:2] / f"{key}.json"

    def get(self, stage: str, key: str) -> dict | None:
        if self.folder is None:
            return None
        p = self._path(stage, key)
        if not p.is_file():
            return None
        try:
            return json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):   # a damaged file is recomputed, not trusted
            return None

    def put(self, stage: str, key: str, record: dict) -> None:
        if self.folder is None:
            return
        from tpjb.nonlinear.results import write_atomic

        write_atomic(self._path(stage, key), json.dumps(record, sort_keys=True, allow_nan=True))

    def count(self, stage: str) -> int:
        if self.folder is None or not (self.folder / stage).is_dir():
            return 0
        return sum(1 for _ in (self.folder / stage).rglob("*.json"))
