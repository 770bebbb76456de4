"""Arrays out of crass are views of its cloud (no copy), valid for as long as they
are referenced; read_cloud / write_cloud keep the cavity labels."""

import gc
import tracemalloc

import numpy as np

import crass


def test_results_are_views_that_outlive_the_result(scan):
    cloud = crass.read_cloud(scan)
    result = crass.fill(cloud.points, cloud.normals)
    points, cavity = result.points, result.cavity
    assert not points.flags.owndata and points.strides == (48, 4)  # pcl::PointXYZRGBNormal rows
    assert result.normals.ctypes.data - points.ctypes.data == 16  # normal_x, 16 bytes after x
    assert points.flags.writeable
    expected = points.copy()
    del result
    gc.collect()
    _ = [np.ones(100000) for _ in range(20)]  # reuse freed memory, if any was freed
    assert np.array_equal(points, expected) and cavity.dtype == np.int32
    assert repr(crass.fill(cloud.points, cloud.normals)).startswith(f"FillResult({len(points)} points, ")


def test_write_and_read_keep_the_labels(scan, tmp_path):
    result = crass.fill(crass.read_cloud(scan).points)
    for name in ("f.ply", "f.pcd", "f.xyz"):
        crass.write_cloud(tmp_path / name, result.points, result.normals, result.cavity)
        back = crass.read_cloud(tmp_path / name)
        assert np.array_equal(back.points, result.points), name
        assert np.array_equal(back.normals, result.normals), name
        assert np.array_equal(back.cavity, result.cavity), name
    assert crass.read_cloud(tmp_path / "f.ply").format == "ply binary_little_endian"
    crass.write_cloud(tmp_path / "a.ply", result.points, binary=False, cavity=result.cavity.astype(np.int16))
    back = crass.read_cloud(tmp_path / "a.ply")
    assert back.format == "ply ascii" and back.normals is None and back.cavity is not None
    crass.write_cloud(tmp_path / "plain.obj", result.points)
    assert crass.read_cloud(tmp_path / "plain.obj").cavity is None
    assert crass.read_cloud(tmp_path / "plain.obj").points.shape == result.points.shape


def test_no_copy_of_the_input_in_python():
    """The arrays reach C++ as they are: neither crass nor nanobind makes a numpy copy
    (float32 or float64, a strided slice or Fortran order); the one copy is into PCL's
    layout, in C++. numpy's allocations are what tracemalloc sees."""
    wide = np.random.default_rng(5).normal(size=(300000, 6))
    for points in (wide[:, :3], np.asfortranarray(wide[:, 3:]), wide[:, :3].astype(np.float32)):
        tracemalloc.start()
        try:
            crass.amd(points)
            small = points[:20000]
            crass.fill(small, small)
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        assert peak < small.nbytes / 4, f"{peak} bytes allocated in Python for {points.strides}-strided input"
