"""Shared fixtures: the crass command (CRASS_BINARY, set by ctest), synthetic scans
made with `crass synth` and `crass cut`, and a small independent PLY reader."""

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import crass

REPO = Path(__file__).resolve().parents[2]


def find_binary():
    for candidate in (os.environ.get("CRASS_BINARY"), REPO / "build" / "tools" / "crass", shutil.which("crass")):
        if candidate and Path(candidate).is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    return None


@pytest.fixture(scope="session")
def crass_binary():
    binary = find_binary()
    if binary is None:
        pytest.fail("the crass command is not built (CRASS_BINARY, build/tools/crass or PATH): the tests compare "
                    "with it and make their scans with it")
    return binary


def run_cli(binary, *args, check=True):
    """Runs `crass ARGS...`; returns the CompletedProcess (text)."""
    done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"crass {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
    return done


def make_scan(binary, folder: Path, name: str, points: int, seed: int, cavities: int = 4) -> Path:
    """A synthetic torso of `points` points with `cavities` cut out (with normals)."""
    body = folder / f"{name}_body.ply"
    cut = folder / f"{name}.ply"
    run_cli(binary, "synth", "body", "-o", body, "--points", points, "--seed", seed, "--quiet")
    run_cli(binary, "cut", body, "-o", cut, "--truth", folder / f"{name}_truth.ply", "--cavities",
            folder / f"{name}_cavities.json", "--random", cavities, "--radius", "5amd:9amd", "--seed", seed,
            "--quiet")
    return cut


@pytest.fixture(scope="session")
def scan(crass_binary, tmp_path_factory) -> Path:
    """A 20,000-point synthetic torso with four cavities, normals in the file."""
    return make_scan(crass_binary, tmp_path_factory.mktemp("scan"), "cut", 20000, 1)


@pytest.fixture(scope="session")
def scan_without_normals(scan, tmp_path_factory) -> Path:
    """The same points in a 3-column XYZ file (normals to be estimated)."""
    path = tmp_path_factory.mktemp("xyz") / "cut.xyz"
    crass.write_cloud(path, crass.read_cloud(scan).points)
    return path


_PLY_TYPES = {"float": "f4", "float32": "f4", "double": "f8", "float64": "f8", "uchar": "u1", "uint8": "u1",
              "char": "i1", "int8": "i1", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
              "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2"}


def read_binary_ply(path) -> np.ndarray:
    """The vertex element of a binary little-endian PLY with scalar properties, as a
    numpy structured array: a reader independent of crass's."""
    data = Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    fields, count = [], None
    for line in data[:end].decode("ascii").splitlines():
        words = line.split()
        if words[:2] == ["format", "ascii"]:
            raise ValueError("ascii PLY")
        if words[:2] == ["element", "vertex"]:
            count = int(words[2])
        elif words and words[0] == "property" and count is not None:
            fields.append((words[2], "<" + _PLY_TYPES[words[1]]))
    return np.frombuffer(data, dtype=np.dtype(fields), count=count, offset=end)


def without_run_details(report: dict) -> dict:
    """A report without what differs between two runs of the same input: timings,
    the input's path and format, the output's path."""
    report = {k: v for k, v in report.items() if k != "timings_s"}
    report["input"] = {k: v for k, v in report["input"].items() if k not in ("path", "format")}
    report["output"] = {k: v for k, v in report["output"].items() if k != "cloud"}
    return report
