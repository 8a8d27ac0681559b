"""Dependencies point one way.

Between the top-level packages: reference and nonlinear depend on nothing of ours (reference may
read types and errors from nonlinear), linear uses nonlinear only, validation uses all.

Inside validation: the pipeline uses only the models and references; the calibration tools use
the models, references and the pipeline (they evaluate the evidence with the same runs the studies
make; the pipeline never imports them); neither uses a study, plot, command or the registry; plots
draw results and never import a study; the command line imports no study internals (only the
registry, the report, the provenance, the progress display, the pipeline, the plots and the
models); the registry imports no study (it discovers them); the progress display imports nothing
of tpjb.
"""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ALLOWED = {
    "nonlinear": {"nonlinear"},
    "reference": {"reference", "nonlinear"},
    "linear": {"linear", "nonlinear"},
    "validation": {"validation", "linear", "nonlinear", "reference"},
}
MODELS = {"tpjb.nonlinear", "tpjb.linear", "tpjb.reference"}
# validation part -> the parts of tpjb it may import (prefixes of module names)
VALIDATION_ALLOWED = {
    "pipeline": MODELS | {"tpjb.validation.pipeline"},
    "calibration": MODELS | {"tpjb.validation.calibration", "tpjb.validation.pipeline"},
    "plots": MODELS | {"tpjb.validation.plots"},
    "cli": MODELS | {"tpjb.validation.cli", "tpjb.validation.registry", "tpjb.validation.report",
                     "tpjb.validation.pipeline", "tpjb.validation.plots",
                     "tpjb.validation.progress", "tpjb.validation.provenance"},
    # the studies package only, to discover its modules; the error type of bad extras
    "registry.py": {"tpjb.validation.studies", "tpjb.nonlinear.errors"},
    "report.py": MODELS | {"tpjb.validation.registry", "tpjb.validation.provenance"},
    "provenance.py": MODELS,
    "progress.py": set(),
    "studies": MODELS | {"tpjb.validation.studies", "tpjb.validation.registry",
                         "tpjb.validation.pipeline", "tpjb.validation.calibration",
                         "tpjb.validation.plots", "tpjb.validation.progress"},
}


def _imports(path: Path):
    """(line, module, names) of every tpjb import in the module (also inside functions); names is
    () for `import tpjb.x`, the imported names for `from tpjb.x import a, b`."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("tpjb."):
                    yield node.lineno, a.name, ()
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0 \
                and node.module.startswith("tpjb."):
            yield node.lineno, node.module, tuple(a.name for a in node.names)


def _allowed(module: str, prefixes) -> bool:
    return any(module == p or module.startswith(p + ".") for p in prefixes)


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_imports_follow_the_layering(package):
    bad = [f"{p.relative_to(ROOT)}:{line} imports {mod}"
           for p in sorted((ROOT / package).rglob("*.py"))
           for line, mod, _ in _imports(p) if mod.split(".")[1] not in ALLOWED[package]]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("part", sorted(VALIDATION_ALLOWED))
def test_validation_parts_follow_the_layering(part):
    where = ROOT / "validation" / part
    files = [where] if where.suffix == ".py" else sorted(where.rglob("*.py"))
    assert files and all(f.exists() for f in files)
    allowed = VALIDATION_ALLOWED[part]
    bad = []
    for p in files:
        for line, mod, names in _imports(p):
            # `from tpjb.validation.plots import film` imports the module tpjb.validation.plots.film
            ok = _allowed(mod, allowed) or (names and all(_allowed(f"{mod}.{n}", allowed) for n in names))
            if not ok:
                bad.append(f"{p.relative_to(ROOT)}:{line} imports {mod} {names}")
    assert not bad, "\n".join(bad)


def test_cli_and_registry_know_no_study_by_name():
    # the command line and the registry reach studies only through the registry's discovery
    for p in [ROOT / "validation" / "registry.py", *sorted((ROOT / "validation" / "cli").rglob("*.py"))]:
        for line, mod, names in _imports(p):
            assert not mod.startswith("tpjb.validation.studies."), f"{p.relative_to(ROOT)}:{line} imports {mod}"
            assert not (mod == "tpjb.validation.studies" and names), f"{p.relative_to(ROOT)}:{line}"
