"""Records cached by content: the same design on the same case with the same code is computed once.

    code_version() -> str                          the sweep's code version (`pipeline.store`)
    record_key(stage, design_text, settings, base_text, code) -> str    sha256 hex digest
    RecordCache(folder): get(stage, key) -> dict | None, put(stage, key, record_dict)

The store, the key and the code version are the project's one run store
(`tpjb.validation.pipeline.store`); this module says what of a sweep goes into them.

Key. `store.content_key` of {stage, design case file text, stage settings, base case document}
with the code version. The design's case file (`variant.variant_text`) holds every input of the
design (the base case with the design's changes), so two designs that change the same inputs share
a key whatever their ids; the base document is included as well so that the key names the base
explicitly. The code version (`store.code_version`) covers the models, the case files and the
pipeline, and the sweep modules that build a design's case and compute its record (`SWEEP_FILES`;
not the engine, ranking or table, which only move and order records).

Store. `store.RecordStore` below the cache folder: one checksummed JSON file per record, by stage
and key, written atomically; a damaged record is computed again, never trusted.
"""

from __future__ import annotations

from pathlib import Path

from tpjb.validation.pipeline.store import RecordStore, canonical_json, content_key
from tpjb.validation.pipeline.store import code_version as _code_version

# the sweep's own modules that build a design's case and compute its record (the space parser,
# engine, ranking and table do not: a design's content reaches the key through its case file)
SWEEP_FILES = ("variant.py", "settings.py", "linear_stage.py", "nonlinear_stage.py")


def code_version() -> str:
    """The code version of a sweep's records (module docstring)."""
    here = Path(__file__).resolve().parent
    return _code_version([here / name for name in SWEEP_FILES])


def record_key(stage: str, design_text: str, settings: dict, base_text: str, code: str) -> str:
    """The content key of one stage of one design (module docstring)."""
    return content_key({"stage": stage, "design": design_text, "settings": settings,
                        "base": base_text}, code)


__all__ = ["SWEEP_FILES", "code_version", "record_key", "RecordCache", "canonical_json"]


class RecordCache(RecordStore):
    """The sweep's records by stage and key (`store.RecordStore`); `folder=None` caches nothing."""
