"""The installed layout: every code folder is a package listed in pyproject.toml (a regular,
non-editable install copies only the listed packages), mapped to its folder, and imports."""

import importlib
import pkgutil
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TOP = ("nonlinear", "linear", "reference", "validation")


def _config():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_package_folder_is_listed_with_its_folder():
    cfg = _config()
    listed, dirs = set(cfg["packages"]), cfg["package-dir"]
    found = {"tpjb." + ".".join(p.parent.relative_to(ROOT).parts)
             for top in TOP for p in (ROOT / top).rglob("__init__.py")}
    assert found == listed, f"missing {sorted(found - listed)}, stale {sorted(listed - found)}"
    for name in listed:
        assert dirs[name] == "/".join(name.split(".")[1:]), name


def test_every_module_imports():
    names = []
    for top in TOP:
        pkg = importlib.import_module(f"tpjb.{top}")
        for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{pkg.__name__}."):
            if not info.name.endswith("__main__"):
                importlib.import_module(info.name)
                names.append(info.name)
    assert "tpjb.validation.studies.film.film_2d" in names and len(names) > 80
