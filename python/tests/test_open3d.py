"""crass.from_open3d / to_open3d: against a stand-in module with Open3D's API and
against Open3D itself (open3d-cpu 0.20, in python/requirements.txt)."""

import subprocess
import sys
import types

import numpy as np
import pytest

import crass


def fake_open3d():
    """The part of Open3D's API the helpers use, recording what they were given."""
    o3d = types.ModuleType("open3d")

    class Tensor:
        def __init__(self, array):
            self.array = array

        @classmethod
        def from_numpy(cls, array):
            assert array.flags.c_contiguous  # Open3D's requirement
            return cls(array)

        def numpy(self):
            return self.array

    class TensorMap(dict):
        pass

    class TensorPointCloud:
        def __init__(self, positions):
            self.point = TensorMap(positions=positions)
            self.is_cpu = True

    class Vector3dVector(np.ndarray):
        def __new__(cls, array):
            assert array.dtype == np.float64
            return np.asarray(array).view(cls)

    class LegacyPointCloud:
        def __init__(self, points=None):
            self.points = points if points is not None else Vector3dVector(np.zeros((0, 3)))
            self.normals = Vector3dVector(np.zeros((0, 3)))

        def has_normals(self):
            return len(self.normals) > 0

    o3d.core = types.SimpleNamespace(Tensor=Tensor)
    o3d.t = types.SimpleNamespace(geometry=types.SimpleNamespace(PointCloud=TensorPointCloud))
    o3d.geometry = types.SimpleNamespace(PointCloud=LegacyPointCloud)
    o3d.utility = types.SimpleNamespace(Vector3dVector=Vector3dVector)
    return o3d


@pytest.fixture
def result(scan):
    cloud = crass.read_cloud(scan)
    return crass.fill(cloud.points, cloud.normals)


def test_round_trip_through_the_tensor_api(monkeypatch, result):
    monkeypatch.setitem(sys.modules, "open3d", fake_open3d())
    pcd = crass.to_open3d(result)
    assert pcd.point["cavity"].numpy().shape == (len(result), 1)
    assert pcd.point["cavity"].numpy().dtype == np.int32
    assert np.array_equal(pcd.point["cavity"].numpy()[:, 0], result.cavity)
    points, normals = crass.from_open3d(pcd)
    assert np.array_equal(points, result.points) and np.array_equal(normals, result.normals)
    again = crass.fill(*crass.from_open3d(pcd))
    assert again.report["summary"] == crass.fill(result.points, result.normals).report["summary"]


def test_round_trip_through_the_legacy_api(monkeypatch, result):
    monkeypatch.setitem(sys.modules, "open3d", fake_open3d())
    pcd = crass.to_open3d(result, legacy=True)
    assert np.asarray(pcd.points).dtype == np.float64 and pcd.has_normals()
    points, normals = crass.from_open3d(pcd)
    assert np.array_equal(points, result.points.astype(np.float64))
    assert np.array_equal(normals, result.normals.astype(np.float64))
    bare = sys.modules["open3d"].geometry.PointCloud(pcd.points)
    assert crass.from_open3d(bare)[1] is None
    with pytest.raises(TypeError, match="from_open3d takes an open3d.t.geometry.PointCloud .* got ndarray"):
        crass.from_open3d(result.points)


def test_without_open3d(monkeypatch, result):
    monkeypatch.setitem(sys.modules, "open3d", None)  # import open3d raises ImportError
    with pytest.raises(ImportError, match=r"need Open3D \(pip install open3d\)"):
        crass.to_open3d(result)
    with pytest.raises(ImportError, match="need Open3D"):
        crass.from_open3d(object())


def test_open3d_is_imported_only_when_called(scan):
    """`import crass` and a fill leave Open3D out; the first helper call brings it in."""
    code = ("import sys, crass; cloud = crass.read_cloud(sys.argv[1]); r = crass.fill(cloud.points); "
            "print('open3d' in sys.modules); crass.to_open3d(r); print('open3d' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code, str(scan)], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "True"], done.stderr


def test_with_open3d(result, tmp_path):
    import open3d as o3d  # python/requirements.txt installs it (open3d-cpu)

    pcd = crass.to_open3d(result)
    assert isinstance(pcd, o3d.t.geometry.PointCloud)
    o3d.t.io.write_point_cloud(str(tmp_path / "filled.ply"), pcd)
    back = o3d.t.io.read_point_cloud(str(tmp_path / "filled.ply"))
    assert np.array_equal(back.point["cavity"].numpy()[:, 0], result.cavity)
    assert np.array_equal(back.point["positions"].numpy(), result.points)
    assert np.array_equal(crass.read_cloud(tmp_path / "filled.ply").cavity, result.cavity)
    legacy = crass.to_open3d(result, legacy=True)
    points, normals = crass.from_open3d(legacy)
    assert points.dtype == np.float64 and normals is not None
    assert np.array_equal(crass.fill(*crass.from_open3d(back)).points, crass.fill(result.points,
                                                                                  result.normals).points)
