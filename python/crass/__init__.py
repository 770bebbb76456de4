"""crass: fill cavities (holes) in 3D point clouds of body scans with Bezier patches.

numpy in, numpy out, on the same pipeline runner as the `crass` command:

    >>> import crass
    >>> result = crass.fill(points)                 # (N, 3) float32/float64
    >>> result.points, result.normals, result.cavity, result.report

Functions: fill, fill_file, boundary, amd, stages, default_config, read_cloud,
write_cloud, from_open3d / to_open3d (Open3D imported only when called) and batch
(many scans on Dask distributed; `python -m crass.batch`). Errors: ConfigError,
IoError, RunError (all crass.Error). Guide: docs/python.md, docs/batch.md.
"""

from ._errors import ConfigError, Error, IoError, RunError  # before _core, which raises them
from . import _core
from ._api import (Cloud, FillResult, amd, boundary, default_config, fill, fill_file, read_cloud, stages,
                   write_cloud)
from ._batch import BatchResult, batch
from ._open3d import from_open3d, to_open3d

__version__ = _core.__version__

__all__ = [
    "BatchResult", "Cloud", "ConfigError", "Error", "FillResult", "IoError", "RunError", "amd", "batch",
    "boundary", "default_config", "fill", "fill_file", "from_open3d", "read_cloud", "stages", "to_open3d",
    "write_cloud",
]
