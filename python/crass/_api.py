"""numpy in, numpy out: the functions of `import crass` (re-exported there)."""

import json
import operator
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from . import _core
from ._config import load
from ._errors import RunError

_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))


def _rows(array, name: str) -> np.ndarray:
    """`array` as an (N, 3) float32/float64 array, never copying a numpy array (a
    list or tuple is converted to float64)."""
    if not isinstance(array, np.ndarray):
        try:
            array = np.asarray(array, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise TypeError(f"{name} must be an (N, 3) float32 or float64 array: {e}") from None
    if array.dtype not in _FLOATS:
        raise TypeError(f"{name} must be float32 or float64, got {array.dtype} "
                        f"(convert with {name}.astype(numpy.float64))")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3), got {array.shape}")
    return array


def _clouds(points, normals):
    p = _rows(points, "points")
    if normals is None:
        return p, None
    n = _rows(normals, "normals")
    if len(n) != len(p):
        raise ValueError(f"normals must have as many rows as points ({len(p)}), got {len(n)}")
    return p, n


def _threads(threads) -> int:
    try:
        count = operator.index(threads)
    except TypeError:
        raise TypeError(f"threads must be a whole number, got {threads!r}") from None
    if isinstance(threads, bool) or not 0 <= count <= 4096:
        raise ValueError(f"threads must be a whole number from 0 to 4096 (0: all cores), got {threads!r}")
    return count


@dataclass(frozen=True)
class FillResult:
    """What crass.fill returns.

    Attributes:
        points: (M, 3) float32, the input points in their order (non-finite ones
            cannot occur: they are refused), then the patch points.
        normals: (M, 3) float32 unit normals (the input's, or estimated).
        cavity: (M,) int32, -1 for measured points, the cavity id for patch points.
        report: the run report, the same JSON document `crass fill` writes (input,
            amd, parameters resolved, timings_s, output, summary, cavities, notes).

    The arrays are views of the filled cloud in PCL's layout (no copy out); use
    numpy.ascontiguousarray where a library needs contiguous rows.
    """

    points: np.ndarray
    normals: Optional[np.ndarray]
    cavity: np.ndarray
    report: Dict[str, Any]

    @property
    def added(self) -> np.ndarray:
        """Boolean mask of the patch points (cavity >= 0)."""
        return self.cavity >= 0

    def __len__(self) -> int:
        return len(self.points)

    def __repr__(self) -> str:
        s = self.report.get("summary", {})
        return (f"FillResult({len(self.points)} points, {int(self.added.sum())} added, "
                f"cavities {s.get('cavities')}, filled {s.get('filled')})")


@dataclass(frozen=True)
class Cloud:
    """A cloud read by crass.read_cloud: points (N, 3) float32, normals (N, 3) float32
    or None, cavity (N,) int32 or None (the file's `cavity` field), and the format
    ("ply binary_little_endian", "pcd ascii", "xyz 7 columns", ...)."""

    points: np.ndarray
    normals: Optional[np.ndarray]
    cavity: Optional[np.ndarray]
    format: str


def fill(points, normals=None, config=None, overrides=None, threads=0) -> FillResult:
    """Fills the cavities of a scan held in numpy arrays.

    Runs the same pipeline runner as `crass fill`, so the same points give the same
    output, bit for bit, as `crass fill` on a file holding them.

    Args:
        points: (N, 3) array of float32 or float64 (any strides; a list is taken as
            float64). Coordinates are converted to float32, PCL's layout; every
            value must be finite there.
        normals: (N, 3) float32/float64 unit normals, or None to estimate them (PCA,
            oriented outward, as the CLI does for a file without normals).
        config: None (the built-in default, config/default.yaml), the path of a YAML
            file (a str ending in .yaml/.yml or naming a file, or an os.PathLike),
            a YAML string, or a dict with the same structure. Validated as
            `crass fill -c` does; its `outputs` section is ignored here.
        overrides: "stage.key=value" strings (a list), or a dict
            {"fill.degree": 3, "amd.seed": 7}, applied like `--set`.
        threads: threads inside the stages; 0 uses all cores. The output does not
            depend on it.

    Returns:
        FillResult with points, normals, cavity (int32, -1 for measured points) and
        report (a dict, the JSON of the CLI's report; its input path is "<numpy>").

    Raises:
        TypeError, ValueError: a wrong type, shape or dtype, a non-finite value (the
            message names the array and the row).
        ConfigError: a bad configuration (with file, line, stage and key).
        RunError: the pipeline cannot run (fewer than 10 points, no AMD).

    The GIL is released while the points are copied in and the pipeline runs.
    """
    p, n = _clouds(points, normals)
    out_points, out_normals, cavity, report = _core.fill(p, n, load(config, overrides), _threads(threads),
                                                          "<numpy>")
    return FillResult(out_points, out_normals, cavity, json.loads(report))


def _report_path(output: str) -> str:
    """The CLI's default: OUT_STEM_report.json next to the output."""
    head, name = os.path.split(output)
    return os.path.join(head, os.path.splitext(name)[0] + "_report.json")


def fill_file(input, output, config=None, overrides=None, threads=0, report=None) -> Dict[str, Any]:
    """Fills one scan file into another, exactly as `crass fill INPUT -o OUTPUT`.

    Args:
        input: the scan (.ply, .pcd, .obj, .xyz/.txt/.pts); str or os.PathLike.
        output: the filled cloud; its extension picks the format. Written
            atomically; a failed run leaves none. Never the input.
        config, overrides, threads: as for crass.fill.
        report: the report's path; default OUTPUT_STEM_report.json next to output.

    Returns:
        The run report (a dict, as written to `report`).

    Raises:
        IoError: the input cannot be read or an output cannot be written.
        RunError, ConfigError: as for crass.fill.
    """
    input, output = os.fspath(input), os.fspath(output)
    report = _report_path(output) if report is None else os.fspath(report)
    _core.fill_file(input, output, report, load(config, overrides), _threads(threads))
    with open(report, encoding="utf-8") as f:
        return json.load(f)


def boundary(points, normals=None, config=None, overrides=None, threads=0) -> Dict[str, Any]:
    """The per-point maps of the boundary selection.

    Runs the configured pipeline up to and including its boundary_selection stage
    (normals estimated when None, pre-processing stages included) and returns what
    the maps file of `outputs.maps` holds, as arrays indexed like the cloud the
    selection saw (the input, unless a pre-processing stage changed it):

        points, normals      (N, 3) float32, that cloud
        boundary             (N,) bool, the selected boundary points
        alpha_max            (N,) float32, the largest angular gap, radians
        centroid_offset      (N,) float32, the paper's centroid distance (cloud
                             units; NaN for the robust method)
        empty_circle         (N,) float32, robust: empty-circle radius in spacings
        local_spacing        (N,) float32, robust: local spacing h, cloud units
        strength             (N,) uint8, robust: 0 none, 1 weak, 2 strong
        void_direction       (N, 3) float32, robust: unit direction into the hole
        method               "robust" or "paper"
        amd                  the AMD, cloud units

    The arguments points, normals, config, overrides and threads are those of
    crass.fill (e.g. overrides={"boundary_selection.method": "paper"}). Raises as
    crass.fill, and ConfigError when the pipeline has no boundary_selection stage.
    """
    p, n = _clouds(points, normals)
    return _core.boundary(p, n, load(config, overrides), _threads(threads), "<numpy>")


def amd(points, sample_size: int = 5000, seed: int = 5489) -> float:
    """The average minimum distance (AMD) of a cloud: the mean nearest-neighbour
    distance over a sample of points (paper Sec. 4.2), duplicates skipped, in cloud
    units. The same as `crass amd` and the AMD a fill resolves every "amd" length
    against.

    Args:
        points: (N, 3) float32/float64 array, as for crass.fill.
        sample_size: points sampled (all of them when there are fewer); at least 1.
        seed: seed of the sample: the same seed gives the same AMD (the built-in
            default 5489 is the one `crass fill` uses unless amd.seed is set).

    Raises RunError when it cannot be estimated (all points duplicated)."""
    p = _rows(points, "points")
    size = operator.index(sample_size)
    if size < 1:
        raise ValueError(f"sample_size must be at least 1, got {sample_size!r}")
    value = _core.amd(p, size, operator.index(seed) & (2**64 - 1))
    if not value > 0.0:
        raise RunError(f"<numpy>: cannot estimate the average minimum distance ({len(p)} points)")
    return value


def stages() -> List[Dict[str, Any]]:
    """The built-in stages and every key, as `crass stages` lists them: a list of
    {"name", "doc", "keys"}, each key {"name", "type", "default", "unit", "range"
    (admissible values, e.g. "(0, 20] amd"; None for text and booleans), "choices",
    "symbol" (the paper's), "reference" (the reference range), "doc"}, the last entry the keys of per-cavity overrides
    ("cavities")."""
    return _core.stages()


def default_config() -> str:
    """The YAML text of the built-in default configuration (config/default.yaml)."""
    return _core.default_config_text()


def read_cloud(path) -> Cloud:
    """Reads a cloud with crass's readers, keeping the per-point `cavity` field of a
    filled cloud.

    Args:
        path: a .ply (ascii or binary), .pcd, .obj or .xyz/.txt/.pts file; str or
            os.PathLike.

    Returns a Cloud (points, normals or None, cavity or None, format). Raises IoError."""
    data = _core.read_cloud(os.fspath(path))
    return Cloud(data["points"], data["normals"], data["cavity"], data["format"])


def write_cloud(path, points, normals=None, cavity=None, binary: bool = True) -> None:
    """Writes a cloud with crass's writers, atomically.

    Args:
        path: the file; its extension picks the format (.ply, .pcd, .obj, .xyz).
        points: (N, 3) float32/float64 array.
        normals: (N, 3) array or None (no normals written).
        cavity: (N,) int32/int64 labels (e.g. a FillResult's) or None; PLY, PCD and
            XYZ keep them as a `cavity` field, OBJ has no place for them.
        binary: PLY and PCD binary (True) or ascii (False).

    Raises IoError, TypeError or ValueError."""
    p, n = _clouds(points, normals)
    labels = None
    if cavity is not None:
        labels = np.asarray(cavity)
        if labels.dtype.kind not in "iu":
            raise TypeError(f"cavity must be an integer array, got {labels.dtype}")
        if labels.dtype not in (np.dtype(np.int32), np.dtype(np.int64)):
            labels = labels.astype(np.int64)
    _core.write_cloud(os.fspath(path), p, n, labels, bool(binary))
