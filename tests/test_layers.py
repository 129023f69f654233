"""The package's layers (core ← controllers ← application) on the package as it installs, and its one namespace.

The contract itself lives in ``pyproject.toml`` (``[tool.importlinter]``) and is checked with import-linter. An
editable install maps ``nsamt_mj.controllers`` onto the top-level ``controllers/`` folder, which import-linter's
graph builder (it walks the package's folder) cannot follow, so the tests lay the package out as a wheel installs
it — every source folder of ``[tool.setuptools.package-dir]`` copied to its package path — and check that copy.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


def _layers() -> list[list[str]]:
    """The modules of each layer, top first, without the optional-marker parentheses."""
    contract = PYPROJECT["tool"]["importlinter"]["contracts"][0]
    return [[m.strip().strip("()") for m in layer.replace("|", ":").split(":")] for layer in contract["layers"]]


def _source_folder(package: str) -> Path:
    """Where setuptools takes ``package`` from: the longest ``package-dir`` prefix, then the rest of the name."""
    mapping = PYPROJECT["tool"]["setuptools"]["package-dir"]
    prefix = max((p for p in mapping if package == p or package.startswith(p + ".")), key=len)
    return ROOT / mapping[prefix] / Path(*package[len(prefix):].lstrip(".").split(".") if package != prefix else ())


@pytest.fixture(scope="module")
def installed_layout(tmp_path_factory) -> Path:
    """The package's sources laid out as the wheel installs them: each listed package's modules, nothing else."""
    root = tmp_path_factory.mktemp("site")
    for package in PYPROJECT["tool"]["setuptools"]["packages"]:
        dest = root.joinpath(*package.split("."))
        dest.mkdir(parents=True, exist_ok=True)
        for src in _source_folder(package).glob("*.py"):
            shutil.copy2(src, dest / src.name)
    return root


def test_every_source_folder_is_a_listed_package():
    """A subpackage missing from ``[tool.setuptools] packages`` would be left out of the wheel."""
    listed = {_source_folder(p).resolve() for p in PYPROJECT["tool"]["setuptools"]["packages"]}
    folders = {f.parent.resolve() for top in ("nsamt_mj", "controllers") for f in (ROOT / top).rglob("*.py")}
    assert not folders - listed, f"source folders that the wheel would leave out: {sorted(folders - listed)}"


def _run(code: str, site: Path) -> subprocess.CompletedProcess:
    env = {"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-c", code], cwd=site, env=env, capture_output=True, text=True,
                          timeout=120)


def _lint(site: Path) -> subprocess.CompletedProcess:
    code = textwrap.dedent(f"""
        import sys
        from importlinter.cli import lint_imports
        sys.exit(lint_imports(config_filename={str(ROOT / "pyproject.toml")!r}, no_cache=True))
    """)
    return _run(code, site)


def test_import_contract_holds(installed_layout):
    result = _lint(installed_layout)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "2 kept, 0 broken" in result.stdout


def test_a_controller_importing_the_plant_breaks_the_contract(installed_layout, tmp_path):
    """The controllers may not import the loop, the model, the environment or MuJoCo (what a TCU cannot see)."""
    for plant in ("nsamt_mj.environment", "mujoco"):
        site = tmp_path / plant
        shutil.copytree(installed_layout, site)
        tcu = site / "nsamt_mj" / "controllers" / "tcu.py"
        tcu.write_text(tcu.read_text() + f"\nimport {plant}  # noqa\n")
        result = _lint(site)
        assert result.returncode != 0, plant
        assert "the controllers see neither the plant nor its environment BROKEN" in result.stdout, result.stdout


def test_an_upward_import_breaks_the_contract(installed_layout, tmp_path):
    """The check can fail: a core module importing the application is caught."""
    site = tmp_path / "site"
    shutil.copytree(installed_layout, site)
    geometry = site / "nsamt_mj" / "geometry.py"
    geometry.write_text(geometry.read_text() + "\nfrom nsamt_mj import shift  # noqa\n")
    result = _lint(site)
    assert result.returncode != 0
    assert "nsamt_mj.geometry -> nsamt_mj.shift" in result.stdout


def test_every_module_has_a_layer(installed_layout):
    result = _run("import grimp; print('\\n'.join(sorted(grimp.build_graph('nsamt_mj').modules)))", installed_layout)
    assert result.returncode == 0, result.stderr
    modules = [m for m in result.stdout.split() if m != "nsamt_mj"]
    assert any(m.startswith("nsamt_mj.controllers.") for m in modules)
    layered = [m for layer in _layers() for m in layer]
    orphans = [m for m in modules if not any(m == name or m.startswith(name + ".") for name in layered)]
    assert not orphans, f"modules without a layer in pyproject.toml's import contract: {orphans}"


def test_controllers_only_under_the_package_namespace():
    """``import controllers`` fails even from the repository root (where the folder is on sys.path)."""
    bad = subprocess.run([sys.executable, "-c", "import controllers"], cwd=ROOT, capture_output=True, text=True)
    assert bad.returncode != 0
    assert "nsamt_mj.controllers" in bad.stderr
    good = subprocess.run([sys.executable, "-c", "import nsamt_mj.controllers.eso as m; print(m.__name__)"],
                          cwd=ROOT, capture_output=True, text=True)
    assert good.returncode == 0, good.stderr
    assert good.stdout.strip() == "nsamt_mj.controllers.eso"
