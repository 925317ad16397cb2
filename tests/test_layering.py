"""Imports point one way: the core below the stages, the stages below analysis, bench on top.

Read from the source (every import, including those inside functions), so a lazy import
cannot hide an upward arrow."""

from __future__ import annotations

import ast

import pytest

from tests.conftest import ROOT

# lowest first; a package may import its own modules and any package of a lower layer,
# never a package of its own layer or above
LAYERS = (
    ("dempipe",),                   # config, naming, atomic I/O, rendering, runner, soil model
    ("meshes",),                    # the tool's mesh
    ("soil_bin", "calibration"),    # the bin and its passes; the virtual tests
    ("analysis",),                  # drafts, study tables, figures, summary, report
    ("bench",),
)
LAYER = {package: level for level, packages in enumerate(LAYERS) for package in packages}


def imported_packages(source: str) -> set[str]:
    """The top-level names of every module ``source`` imports, wherever the import stands."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module.split(".")[0])
    return found


def upward_imports(package: str, source: str) -> list[str]:
    """The project packages ``source`` (a module of ``package``) may not import."""
    return sorted(other for other in imported_packages(source) & set(LAYER)
                  if other != package and LAYER[other] >= LAYER[package])


@pytest.mark.parametrize("package", sorted(LAYER))
def test_imports_point_down(package):
    modules = sorted((ROOT / package).glob("*.py"))
    assert modules, f"no modules in {package}/"
    wrong = {path.name: found for path in modules
             if (found := upward_imports(package, path.read_text()))}
    assert not wrong, f"{package}/ imports its own layer or above: {wrong}"


def test_the_check_sees_lazy_and_sibling_imports():
    lazy = "def f():\n    from analysis.draft import DraftError\n"
    assert upward_imports("soil_bin", lazy) == ["analysis"]
    assert upward_imports("calibration", "import soil_bin.bed\n") == ["soil_bin"]
    assert upward_imports("analysis", "from calibration.mohr import fit_envelope\n") == []


def test_every_package_has_a_layer():
    packages = {path.parent.name for path in ROOT.glob("*/__init__.py")}
    assert packages - {"tests"} == set(LAYER)
