"""Open3D in and out; Open3D is imported only when these are called."""

from typing import Optional, Tuple

import numpy as np


def _open3d():
    try:
        import open3d
    except ImportError as e:
        raise ImportError("crass.from_open3d and crass.to_open3d need Open3D (pip install open3d)") from e
    return open3d


def from_open3d(pcd) -> Tuple[np.ndarray, Optional[np.ndarray]]:
    """(points, normals) of an Open3D point cloud, for crass.fill(*from_open3d(pcd)).

    Takes the tensor API's open3d.t.geometry.PointCloud (positions, and normals when
    the cloud has them; moved to the CPU when on another device) or the legacy
    open3d.geometry.PointCloud (points, normals when has_normals()). The arrays are
    numpy views of Open3D's memory, not copies; normals is None when there are none.
    """
    o3d = _open3d()
    if isinstance(pcd, o3d.t.geometry.PointCloud):
        if not pcd.is_cpu:
            pcd = pcd.cpu()
        normals = pcd.point["normals"].numpy() if "normals" in pcd.point else None
        return pcd.point["positions"].numpy(), normals
    if isinstance(pcd, o3d.geometry.PointCloud):
        return np.asarray(pcd.points), np.asarray(pcd.normals) if pcd.has_normals() else None
    raise TypeError(f"from_open3d takes an open3d.t.geometry.PointCloud or open3d.geometry.PointCloud, "
                    f"got {type(pcd).__name__}")


def to_open3d(result, legacy: bool = False):
    """An Open3D point cloud of a crass.fill result.

    Args:
        result: a FillResult, or any object with points, normals and cavity arrays
            (normals and cavity may be None or missing), such as crass.read_cloud's.
        legacy: False (default) gives an open3d.t.geometry.PointCloud with the
            attributes positions, normals and cavity (Int32, shape (N, 1)), which
            open3d.t.io.write_point_cloud stores as a PLY property; True gives an
            open3d.geometry.PointCloud (float64 points and normals), which has no
            place for the cavity labels.

    The strided rows of a result are copied once into contiguous tensors.
    """
    o3d = _open3d()
    normals = getattr(result, "normals", None)
    if legacy:
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(result.points, dtype=np.float64)))
        if normals is not None:
            pcd.normals = o3d.utility.Vector3dVector(np.asarray(normals, dtype=np.float64))
        return pcd

    def tensor(array):
        return o3d.core.Tensor.from_numpy(np.ascontiguousarray(array))

    pcd = o3d.t.geometry.PointCloud(tensor(result.points))
    if normals is not None:
        pcd.point["normals"] = tensor(normals)
    cavity = getattr(result, "cavity", None)
    if cavity is not None:
        pcd.point["cavity"] = tensor(np.asarray(cavity, dtype=np.int32).reshape(-1, 1))
    return pcd
