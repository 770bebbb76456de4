"""The package's surface: stubs that match the code, docstrings, the command, the
version."""

import ast
import inspect
import re
import subprocess
import sys

from conftest import REPO

import crass

PACKAGE = REPO / "python" / "crass"


def stub_functions(path):
    tree = ast.parse(path.read_text())
    return {node.name: node for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}


def test_stubs_match_the_code():
    stubs = stub_functions(PACKAGE / "__init__.pyi")
    assert set(stubs) == set(crass.__all__)
    for name, node in stubs.items():
        if isinstance(node, ast.FunctionDef):
            runtime = list(inspect.signature(getattr(crass, name)).parameters)
            assert [a.arg for a in node.args.args + node.args.kwonlyargs] == runtime, name
    core = stub_functions(PACKAGE / "_core.pyi")
    assert {n for n in core} == {n for n in dir(crass._core) if not n.startswith("_")}


def test_every_argument_is_documented():
    for name in crass.__all__:
        thing = getattr(crass, name)
        assert inspect.getdoc(thing), name
        if inspect.isfunction(thing):
            doc = inspect.getdoc(thing)
            for parameter in inspect.signature(thing).parameters:
                if name not in ("amd", "write_cloud", "to_open3d", "read_cloud"):
                    assert parameter in doc, f"{name}: {parameter}"
    assert "normals estimated" in inspect.getdoc(crass.fill) or "estimate them" in inspect.getdoc(crass.fill)


def test_version_is_the_projects():
    version = re.search(r"project\(crass VERSION ([0-9.]+)", (REPO / "CMakeLists.txt").read_text())[1]
    assert crass.__version__ == version
    assert crass.fill.__module__ == "crass._api"


def test_batch_command_help():
    done = subprocess.run([sys.executable, "-m", "crass.batch", "--help"], capture_output=True, text=True)
    assert done.returncode == 0
    for option in ("--scheduler", "--output-dir", "--overwrite", "--retries", "--workers", "--set"):
        assert option in done.stdout
    assert 'crass-dask = "crass.batch:main"' in (REPO / "pyproject.toml").read_text()
