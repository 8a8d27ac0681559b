"""A run request: one case and the ordered changes a run makes to it, applied once.

    RunRequest(case, changes=())                  immutable; hashable and equal by content
    RunRequest.load(case)                         the same, with the case parsed now
    as_request(case, cavitation_pressure=None, inlet=None) -> RunRequest
                                                  a case name, a path or a request, at a pipeline
                                                  function's boundary (the old what-if keywords
                                                  become changes)
    request.with_changes(*changes) -> RunRequest  a new request, the changes appended
    request.base                                  the parsed case as its file says (loaded once)
    request.changed                               the case with every change applied (once)
    request.key                                   content key: sha256 of `to_dict()`
    request.to_dict()                             provenance: case and changes, JSON-ready
    request.toml_documents()                      the serialised form: variant case documents
    request.write_toml(folder) -> path            ... written as files (for workers, caches and
                                                  commands that read a case file)

A change is a frozen dataclass with `bearing(b) -> Bearing` (a `dataclasses.replace` of the
inputs it alters), `names` (the bearings or supports it applies to; None: every bearing; only
bearings with pads for the inlet keys) and `to_dict()`:

    ModelOption(key, value)       a `tpjb.nonlinear.bearing.ModelOptions` field (film, cavitation,
                                  pad_inertia) on every bearing: the case file's [model] key
    InletValue(key, value, text)  an `Inlet` field (supply_pressure [Pa, gauge], ram_fraction [-])
                                  on every bearing with pads: the [bearing.<n>] key; `text` is
                                  the value as the user wrote it (e.g. "20psi"), kept for the
                                  serialised form
    CavitationPressure(value)     every bearing's film cavitation pressure [Pa, gauge]
    InletOverride(inlet)          every bearing's whole leading-edge inlet (`Inlet`)

Changes apply in their order to the parsed case's bearing models (`what_if.with_bearings` for a
machine, the bearing map for a bearing-only case); nothing else of the case changes. The request
compares, hashes and pickles by (case, changes) only: the parsed case is a cache (a worker that
receives a request parses the case once itself).

Serialised form. The changes that have a case-file key (ModelOption, InletValue) are written as a
variant case file that `extends` the case and sets those keys, the route a user takes by hand
(`tpjb.reference.cases`): a machine whose bearings live in a bearing file gets a bearing variant
that extends that file, and its `[machine] bearing_file` points at it. The file then loads to the
same bearings as `changed` (tested). CavitationPressure and InletOverride have no case-file form
here; `toml_documents` refuses a request that holds them.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import re
from pathlib import Path

from tpjb.nonlinear.errors import InputError


# ---- changes ------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class ModelOption:
    """A `ModelOptions` field `key` set to `value` on every bearing (the case's [model] key)."""

    key: str
    value: str
    names = None

    def __post_init__(self):
        from tpjb.nonlinear.bearing import ModelOptions

        fields = [f.name for f in dataclasses.fields(ModelOptions)]
        if self.key not in fields:
            raise InputError("model option", self.key, f"one of {', '.join(fields)}")
        ModelOptions(**{self.key: self.value})             # the allowed set of the value

    def bearing(self, b):
        return dataclasses.replace(b, model=dataclasses.replace(b.model, **{self.key: self.value}))

    def to_dict(self) -> dict:
        return {"change": "model", "key": self.key, "value": self.value}


INLET_FIELDS = ("supply_pressure", "ram_fraction")


@dataclasses.dataclass(frozen=True)
class InletValue:
    """An `Inlet` field `key` (supply_pressure [Pa, gauge] or ram_fraction [-]) set to `value` on
    every bearing with pads; `text`: the value as written (units), for the serialised form."""

    key: str
    value: float
    text: str | None = None
    names = None

    def __post_init__(self):
        from tpjb.nonlinear.bearing import Inlet

        if self.key not in INLET_FIELDS:
            raise InputError("inlet key", self.key, f"one of {', '.join(INLET_FIELDS)}")
        Inlet(**{self.key: self.value})                    # the allowed range

    def bearing(self, b):
        if b.kind == "plain":                              # no pad edges, no inlet
            return b
        return dataclasses.replace(b, inlet=dataclasses.replace(b.inlet,
                                                                **{self.key: self.value}))

    def toml_value(self):
        if self.key == "supply_pressure":
            return self.text if self.text is not None else f"{self.value!r} Pa"
        return float(self.value)

    def to_dict(self) -> dict:
        return {"change": "inlet", "key": self.key, "value": self.value, "text": self.text}


@dataclasses.dataclass(frozen=True)
class CavitationPressure:
    """Every bearing's film cavitation pressure p_cav [Pa, gauge] (`what_if.cavitation_change`)."""

    value: float
    names = None

    def bearing(self, b):
        from tpjb.validation.pipeline.what_if import cavitation_change

        return cavitation_change(self.value)(b)

    def to_dict(self) -> dict:
        return {"change": "cavitation_pressure", "value": self.value}


@dataclasses.dataclass(frozen=True)
class InletOverride:
    """Every bearing's leading-edge inlet replaced by `inlet` (`tpjb.nonlinear.bearing.Inlet`;
    Inlet(): every pad edge at gauge 0; `what_if.inlet_change`)."""

    inlet: object
    names = None

    def bearing(self, b):
        from tpjb.validation.pipeline.what_if import inlet_change

        return inlet_change(self.inlet)(b)

    def to_dict(self) -> dict:
        return {"change": "inlet_override", "supply_pressure": self.inlet.supply_pressure,
                "ram_fraction": self.inlet.ram_fraction}


_TOML_CHANGES = (ModelOption, InletValue)


def map_bearings(case, change, names=None):
    """`case` (a MachineCase or a BearingCase) with `change(bearing)` for the bearings (support
    names of a machine, bearing names of a bearing case) in `names`, default all."""
    if hasattr(case, "machine"):
        from tpjb.validation.pipeline.what_if import with_bearings

        return dataclasses.replace(case, machine=with_bearings(case.machine, change, names))
    from tpjb.reference.cases.bearings import FrozenMap

    return dataclasses.replace(case, bearings=FrozenMap(
        {n: (change(b) if names is None or n in names else b) for n, b in case.bearings.items()}))


# ---- the request --------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class RunRequest:
    """One case (`case`: a built-in name or a .toml path, as given) and its ordered `changes`
    (module docstring). Equal, hashed and pickled by (case, changes)."""

    case: str
    changes: tuple = ()
    _base: object = dataclasses.field(default=None, compare=False, hash=False, repr=False)

    def __post_init__(self):
        if isinstance(self.case, RunRequest) or not isinstance(self.case, str):
            raise InputError("case", repr(self.case), "a case name or .toml path (a string)")
        object.__setattr__(self, "changes", tuple(self.changes))

    def __reduce__(self):
        return (RunRequest, (self.case, self.changes))

    @classmethod
    def load(cls, case: str, *changes) -> RunRequest:
        """The request with its case parsed now (its errors raised here)."""
        req = cls(case, changes)
        req.base                                            # noqa: B018 (parse now)
        return req

    @property
    def name(self) -> str:
        """The case as given (what result metadata records)."""
        return self.case

    @property
    def base(self):
        """The parsed case, unchanged (`tpjb.reference.cases.load`, once per request)."""
        if self._base is None:
            from tpjb.reference import cases

            object.__setattr__(self, "_base", cases.load(self.case))
        return self._base

    @functools.cached_property
    def changed(self):
        """The case with every change applied, in order (computed once)."""
        c = self.base
        for ch in self.changes:
            c = map_bearings(c, ch.bearing, ch.names)
        return c

    def with_changes(self, *changes) -> RunRequest:
        """A new request with `changes` after this one's (the parsed case is shared)."""
        if not changes:
            return self
        return RunRequest(self.case, self.changes + tuple(changes), self._base)

    def to_dict(self) -> dict:
        return {"case": self.case, "changes": [c.to_dict() for c in self.changes]}

    @property
    def key(self) -> str:
        """sha256 of the canonical JSON of `to_dict()`: the same for the same case and changes."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def tag(self) -> str:
        """Short text of the changes, e.g. 'film=literal+supply_pressure=20psi' ('' for none)."""
        parts = []
        for c in self.changes:
            if isinstance(c, ModelOption):
                parts.append(f"{c.key}={c.value}")
            elif isinstance(c, InletValue):
                parts.append(f"{c.key}={c.text if c.text is not None else repr(c.value)}")
            else:
                parts.append("+".join(f"{k}={v}" for k, v in c.to_dict().items()))
        return "+".join(sorted(parts))

    # ---- serialised form ------------------------------------------------------------------------
    def toml_documents(self, folder: str | Path) -> dict[str, dict]:
        """{file name: case document} of the variant case file(s) that set the changes (module
        docstring); the first is the case itself, the other (if any) the bearing file it points
        at, in `folder`."""
        from tpjb.reference import cases

        bad = [c for c in self.changes if not isinstance(c, _TOML_CHANGES)]
        if bad:
            raise InputError("run request change", type(bad[0]).__name__,
                             "a change with a case-file key (ModelOption, InletValue) for the "
                             "TOML form; pass the request itself")
        folder = Path(folder)
        base = self.case if not self.case.endswith(".toml") else str(Path(self.case).resolve())
        stem = Path(self.case).stem
        tag = self.tag()
        file_tag = re.sub(r"[^A-Za-z0-9=+._-]", "_", tag)
        model = {c.key: c.value for c in self.changes if isinstance(c, ModelOption)}
        inlet = {c.key: c.toml_value() for c in self.changes if isinstance(c, InletValue)}
        doc: dict = {"case": _header(f"{stem}+{tag}", base,
                                     f"{stem} with model options {tag} (tpjb --model)")}
        out = {}
        if model:
            doc["model"] = dict(sorted(model.items()))
        if inlet:
            raw, source = cases.read(self.case)
            bearing_file = _cited_value((raw.get("machine") or {}).get("bearing_file"))
            if isinstance(bearing_file, str):          # the bearings live in a bearing case file
                bearing_file = Path(source).parent / Path(bearing_file).expanduser()
                braw, _ = cases.read(str(bearing_file))
                bname = f"{bearing_file.stem}+{file_tag}.toml"
                out[bname] = {"case": _header(f"{bearing_file.stem}+{tag}",
                                              str(bearing_file.resolve()),
                                              f"bearings with {tag} (tpjb --model)"),
                              "bearing": _inlet_tables(braw, inlet)}
                doc["machine"] = {"bearing_file": str(folder / bname)}
            else:
                doc["bearing"] = _inlet_tables(raw, inlet)
        return {f"{stem}+{file_tag}.toml": doc, **out}

    def write_toml(self, folder: str | Path) -> str:
        """Write the serialised form into `folder`; the path of the case file."""
        from tpjb.validation.pipeline.toml_text import dumps

        docs = self.toml_documents(folder)
        for name, doc in docs.items():
            (Path(folder) / name).write_text(dumps(doc))
        return str(Path(folder) / next(iter(docs)))


def _header(name: str, base: str, summary: str) -> dict:
    return {"name": name, "extends": base, "summary": summary}


def _cited_value(v):
    return v["value"] if isinstance(v, dict) and "value" in v else v


def _inlet_tables(raw: dict, inlet: dict) -> dict:
    """{bearing name: {inlet keys}} for every bearing of document `raw` with pads."""
    out = {}
    for name, table in (raw.get("bearing") or {}).items():
        if isinstance(table, dict) and _cited_value(table.get("kind", "tilting")) != "plain":
            out[name] = dict(inlet)
    return out


def as_request(case, cavitation_pressure: float | None = None, inlet=None) -> RunRequest:
    """`case` as a RunRequest (a request is kept, a name or path becomes one); the what-if
    keywords of the pipeline functions become changes after the request's own: cavitation
    pressure [Pa, gauge] first, then the inlet (`tpjb.nonlinear.bearing.Inlet`)."""
    req = case if isinstance(case, RunRequest) else RunRequest(str(case))
    extra = []
    if cavitation_pressure is not None:
        extra.append(CavitationPressure(float(cavitation_pressure)))
    if inlet is not None:
        extra.append(InletOverride(inlet))
    return req.with_changes(*extra)
