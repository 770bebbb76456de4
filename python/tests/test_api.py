"""The package's surface: stubs that match the code, docstrings, the command, the
version."""

import ast
import dataclasses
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


def stub_signature(node):
    """[(name, default or None, keyword-only)] of a stub's arguments (self left out)."""
    args, kwonly = node.args.args, node.args.kwonlyargs
    defaults = [None] * (len(args) - len(node.args.defaults)) + node.args.defaults
    return [(a.arg, None if d is None else ast.literal_eval(d), False) for a, d in zip(args, defaults)
            if a.arg != "self"] + [(a.arg, None if d is None else ast.literal_eval(d), True)
                                   for a, d in zip(kwonly, node.args.kw_defaults)]


def runtime_signature(thing):
    return [(p.name, None if p.default is p.empty else p.default, p.kind is p.KEYWORD_ONLY)
            for p in inspect.signature(thing).parameters.values() if p.name != "self"]


def test_stubs_match_the_code():
    """Names, defaults and keyword-only markers of every function and constructor,
    the fields and properties of every class."""
    stubs = stub_functions(PACKAGE / "__init__.pyi")
    assert set(stubs) == set(crass.__all__)
    for name, node in stubs.items():
        runtime = getattr(crass, name)
        if isinstance(node, ast.FunctionDef):
            assert stub_signature(node) == runtime_signature(runtime), name
            continue
        members = {m.name: m for m in node.body if isinstance(m, ast.FunctionDef)}
        fields = {m.target.id for m in node.body if isinstance(m, ast.AnnAssign)}
        if "__init__" in members:
            assert stub_signature(members["__init__"]) == runtime_signature(runtime), name
        for member in set(members) - {"__init__"}:
            assert callable(getattr(runtime, member, None)) or isinstance(getattr(runtime, member), property), \
                f"{name}.{member}"
        if dataclasses.is_dataclass(runtime):
            assert fields == {f.name for f in dataclasses.fields(runtime)}, name
    core = stub_functions(PACKAGE / "_core.pyi")
    assert {n for n in core} == {n for n in dir(crass._core) if not n.startswith("_")}


def test_every_argument_is_documented():
    """help(crass.X) names every argument of every function, as a word of its own."""
    for name in crass.__all__:
        thing = getattr(crass, name)
        assert inspect.getdoc(thing), name
        if inspect.isfunction(thing):
            doc = inspect.getdoc(thing)
            for parameter in inspect.signature(thing).parameters:
                assert re.search(rf"\b{parameter}\b", doc), f"{name}: {parameter}"
    fill = inspect.getdoc(crass.fill)
    for parameter in ("points", "normals", "config", "overrides", "threads"):
        assert re.search(rf"^    {parameter}: ", fill, re.M), f"crass.fill's Args: {parameter}"
    assert "estimate them" in fill and "0 uses all cores" in fill and "YAML string" in fill
    assert "(with file, line, stage and key)" in fill and "RunError" in fill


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
