"""A design's machine: the base machine case with the design's bearing inputs changed, as one
self-contained case file that the project's own parser reads and checks.

    base_machine(case) -> BaseMachine          the base case flattened into one TOML document
    variant_document(design, base) -> dict     that document with the design's inputs set
    variant_text(design, base) -> str          its TOML text (`toml_text.dumps`)
    check_design(design, base) -> str          '' if the case parser accepts it, else its message
    variant_request(text)                      context manager: the run request of that text
                                               (`tpjb.validation.pipeline.request.RunRequest`,
                                               parsed once, on a temporary file)
    variant_case(design, base)                 context manager: (MachineCase, path of the file)

Flattening. A machine case that names a bearing file ([machine] bearing_file) and may extend
another case is read with its whole `extends` chain merged (`tpjb.reference.cases.read`); the
bearing file likewise. The flat document is the machine document without [machine], with the
bearing file's [bearing.<n>] tables and [lubricant] inline and its [model] under the machine's
(`tpjb.reference.cases.inherit.merge`: the machine's keys win, as `load_machine` applies them). The
machine parser reads inline bearing tables the same way it reads a bearing file's, so the flat base
loads to the same Machine (tested).

A design changes values inside [bearing.<n>] (`space.PARAMETERS` gives the key path of each input);
each changed value is written as a cited value whose source says it is a sweep input. Changing the
pivot kind also removes the pivot keys the new kind does not have (the law table's keys of each
kind, `pivot_keys`: a rigid pivot has none, a flexure only its stiffness, a sphere no socket radius
and no contact length), since the parser rejects unused keys. The file does
not depend on the design's id, so two designs that change the same inputs have the same file (and
the same cache key, `cache.record_key`). Everything else (rotor, casing, operating data, the other
bearing inputs and their citations) is the base case's, unchanged.

The document travels with the task as text: a worker on another machine needs neither the base
case file nor a shared folder to build the design's case.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import tomllib
from dataclasses import dataclass
from pathlib import Path

from tpjb.nonlinear.errors import InputError
from tpjb.nonlinear.pivot_laws import law_of
from tpjb.validation.sweep.space import PARAMETERS, Design
from tpjb.validation.pipeline.toml_text import dumps

SOURCE = "sweep design input (replaces the base case's value)"
_ANNOTATIONS = {"kind", "source", "note", "notes"}


@dataclass(frozen=True)
class BaseMachine:
    """The base machine as one flat TOML document (`text`), the case it came from (`case`: name or
    path as given) and the names of its bearings with a bearing model (`bearings`)."""

    case: str
    text: str
    bearings: tuple[str, ...]

    def document(self) -> dict:
        return tomllib.loads(self.text)


def base_machine(case: str) -> BaseMachine:
    """Flatten the machine case `case` (built-in name or path) into one document (module docstring)."""
    from tpjb.reference import cases
    from tpjb.reference.cases.inherit import merge

    doc, source = cases.read(case)
    if doc.get("case", {}).get("kind") != "machine":
        raise InputError("case", case, "a machine case (kind = 'machine')", source)
    mach = doc.pop("machine", None)
    if mach is not None:
        file = mach.get("bearing_file")
        file = file["value"] if isinstance(file, dict) else file
        extra = sorted(set(mach) - {"bearing_file"})
        if extra:
            raise InputError(f"machine.{extra[0]}", mach[extra[0]], "only bearing_file", source)
        if file is not None:
            if "bearing" in doc:
                raise InputError("bearing", "<inline tables>", "either [machine].bearing_file or "
                                 "inline [bearing.<n>] tables, not both", source)
            bdoc, _ = cases.read(str(Path(source).parent / file))
            doc["bearing"] = bdoc["bearing"]
            if "lubricant" in bdoc:
                doc["lubricant"] = bdoc["lubricant"]
            if "model" in bdoc or "model" in doc:
                doc["model"] = merge(bdoc.get("model", {}), doc.get("model", {}))
    names = tuple(sorted(doc.get("bearing", {})))
    return BaseMachine(case=str(case), text=dumps(doc), bearings=names)


def _set(table: dict, keys: tuple[str, ...], value) -> None:
    for k in keys[:-1]:
        sub = table.get(k)
        if not isinstance(sub, dict) or "value" in sub:
            sub = table[k] = {}
        table = sub
    table[keys[-1]] = {"value": value, "source": SOURCE}


def pivot_keys(kind: str) -> tuple[str, ...]:
    """The [pivot] keys a pivot kind reads (the law table, `tpjb.nonlinear.pivot_laws`); the rest
    are removed when a design changes the kind."""
    return law_of(kind).key_names


def variant_document(design: Design, base: BaseMachine) -> dict:
    """The base document with the design's inputs set (module docstring)."""
    doc = base.document()
    bearings = doc.get("bearing", {})
    for b, changes in design.changes().items():
        if b not in bearings:
            raise InputError("bearing", b, f"a bearing of the base machine ({', '.join(base.bearings)})")
        table = bearings[b]
        kind = changes.get("pivot_kind")
        if kind is not None and isinstance(table.get("pivot"), dict):
            keep = set(pivot_keys(kind)) | _ANNOTATIONS
            table["pivot"] = {k: v for k, v in table["pivot"].items() if k in keep}
        for p, v in sorted(changes.items()):
            for keys in PARAMETERS[p].keys:
                _set(table, keys, v)
    head = doc.setdefault("case", {})
    listed = "; ".join(f"{b}.{p} = {v}" for b, p, v, _ in design.overrides) or "no change"
    head["name"] = f"{head.get('name', 'machine')}_variant"
    head["summary"] = f"design-space variant of {base.case}: {listed}"
    return doc


def variant_text(design: Design, base: BaseMachine) -> str:
    """TOML text of `variant_document`."""
    return dumps(variant_document(design, base))


@contextlib.contextmanager
def variant_file(text: str):
    """Path of a temporary case file holding `text` (removed on exit)."""
    with tempfile.TemporaryDirectory(prefix="tpjb-design-") as folder:
        path = os.path.join(folder, "machine.toml")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
        yield path


@contextlib.contextmanager
def variant_request(text: str):
    """The run request (`tpjb.validation.pipeline.request.RunRequest`) of the case file `text`,
    parsed once, valid inside the `with` block (its case is a temporary file); an InputError of
    the parser (pads that overlap, a taper too long, ...) propagates."""
    from tpjb.validation.pipeline.request import RunRequest

    with variant_file(text) as path:
        yield RunRequest.load(path)


@contextlib.contextmanager
def variant_case(design: Design, base: BaseMachine, text: str | None = None):
    """(MachineCase, path) of the design's case file, valid inside the `with` block; an
    InputError of the parser (pads that overlap, a taper too long, ...) propagates."""
    with variant_request(variant_text(design, base) if text is None else text) as req:
        yield req.changed, req.case


def check_design(design: Design, base: BaseMachine) -> str:
    """'' when the case parser accepts the design's case, else its one-line message."""
    try:
        with variant_case(design, base):
            return ""
    except InputError as exc:
        return design_error(exc)


def design_error(exc: InputError) -> str:
    """The parser's message without the temporary file's path (the same text on every worker)."""
    return str(InputError(exc.field, exc.value, exc.allowed, None, exc.kind))
