# Type stubs of the public API of crass (the implementation: _api.py, _batch.py,
# _open3d.py, _errors.py; docstrings there).
import os
from typing import Any, Dict, Iterable, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike[str]]
ArrayLike = npt.ArrayLike
Config = Union[None, str, os.PathLike[str], Mapping[str, Any]]
Overrides = Union[None, Sequence[str], Mapping[str, Any]]

class Error(Exception):
    message: str
    def __init__(self, message: str) -> None: ...

class ConfigError(Error, ValueError):
    file: Optional[str]
    line: Optional[int]
    stage: Optional[str]
    key: Optional[str]
    def __init__(self, message: str, file: Optional[str] = None, line: Optional[int] = None,
                 stage: Optional[str] = None, key: Optional[str] = None) -> None: ...

class IoError(Error, OSError):
    file: Optional[str]
    def __init__(self, message: str, file: Optional[str] = None) -> None: ...

class RunError(Error, RuntimeError): ...

class FillResult:
    points: npt.NDArray[np.float32]
    normals: Optional[npt.NDArray[np.float32]]
    cavity: npt.NDArray[np.int32]
    report: Dict[str, Any]
    def __init__(self, points: npt.NDArray[np.float32], normals: Optional[npt.NDArray[np.float32]],
                 cavity: npt.NDArray[np.int32], report: Dict[str, Any]) -> None: ...
    @property
    def added(self) -> npt.NDArray[np.bool_]: ...
    def __len__(self) -> int: ...

class Cloud:
    points: npt.NDArray[np.float32]
    normals: Optional[npt.NDArray[np.float32]]
    cavity: Optional[npt.NDArray[np.int32]]
    format: str
    def __init__(self, points: npt.NDArray[np.float32], normals: Optional[npt.NDArray[np.float32]],
                 cavity: Optional[npt.NDArray[np.int32]], format: str) -> None: ...

class BatchResult:
    rows: List[Dict[str, Any]]
    summary_path: str
    root: str
    seconds: float
    scheduler: str
    counts: Dict[str, int]
    @property
    def failed(self) -> List[Dict[str, Any]]: ...
    @property
    def ok(self) -> bool: ...
    def table(self) -> str: ...

def fill(points: ArrayLike, normals: Optional[ArrayLike] = None, config: Config = None,
         overrides: Overrides = None, threads: int = 0) -> FillResult: ...
def fill_file(input: PathLike, output: PathLike, config: Config = None, overrides: Overrides = None,
              threads: int = 0, report: Optional[PathLike] = None) -> Dict[str, Any]: ...
def boundary(points: ArrayLike, normals: Optional[ArrayLike] = None, config: Config = None,
             overrides: Overrides = None, threads: int = 0) -> Dict[str, Any]: ...
def amd(points: ArrayLike, sample_size: int = 5000, seed: int = 5489) -> float: ...
def stages() -> List[Dict[str, Any]]: ...
def default_config() -> str: ...
def read_cloud(path: PathLike) -> Cloud: ...
def write_cloud(path: PathLike, points: ArrayLike, normals: Optional[ArrayLike] = None,
                cavity: Optional[ArrayLike] = None, binary: bool = True) -> None: ...
def from_open3d(pcd: Any) -> Tuple[np.ndarray, Optional[np.ndarray]]: ...
def to_open3d(result: Any, legacy: bool = False) -> Any: ...
def batch(config: Config, inputs: Union[PathLike, Iterable[PathLike]], output_dir: PathLike, *,
          overrides: Overrides = None, scheduler: Any = "local", workers: Optional[int] = None, threads: int = 1,
          overwrite: bool = False, retries: int = 2, output_format: Literal["ply", "pcd", "xyz", "obj"] = "ply",
          progress: bool = True, summary: Optional[str] = None) -> BatchResult: ...
