"""crass.fill, fill_file, boundary, amd and stages against the crass command: the
same runner, so the same bits."""

import json

import numpy as np
import pytest
import yaml
from conftest import read_binary_ply, run_cli, without_run_details

import crass


def cli_fill(binary, scan, out, *args):
    run_cli(binary, "fill", scan, "-o", out, "--quiet", *args)
    with open(out.parent / (out.stem + "_report.json")) as f:
        return crass.read_cloud(out), json.load(f)


def assert_same_bits(result, cloud):
    """Points, normals and labels equal bit for bit (not just as numbers)."""
    assert result.points.shape == cloud.points.shape
    assert np.array_equal(result.points.view(np.uint32), cloud.points.view(np.uint32))
    assert np.array_equal(result.normals.view(np.uint32), cloud.normals.view(np.uint32))
    assert np.array_equal(result.cavity, cloud.cavity)


@pytest.mark.parametrize("with_normals", [True, False], ids=["file normals", "estimated normals"])
def test_fill_is_bit_identical_to_the_cli(crass_binary, scan, scan_without_normals, tmp_path, with_normals):
    path = scan if with_normals else scan_without_normals
    cloud, report = cli_fill(crass_binary, path, tmp_path / "cli.ply", "--threads", "2")
    scan_cloud = crass.read_cloud(path)
    result = crass.fill(scan_cloud.points, scan_cloud.normals, threads=1)
    assert result.report["summary"]["filled"] > 0
    assert_same_bits(result, cloud)
    assert without_run_details(result.report) == without_run_details(report)
    assert result.report["input"]["path"] == "<numpy>"
    assert result.report["input"]["normals"] == ("file" if with_normals else "estimated")
    assert result.cavity.dtype == np.int32 and result.points.dtype == np.float32
    assert (result.cavity[: len(scan_cloud.points)] == -1).all()
    assert np.array_equal(result.points[: len(scan_cloud.points)], scan_cloud.points)


def test_float64_lists_and_strided_arrays_give_the_same_output(scan):
    cloud = crass.read_cloud(scan)
    reference = crass.fill(cloud.points, cloud.normals)
    wide = np.zeros((len(cloud.points), 7), dtype=np.float64)  # rows of 7: strided columns
    wide[:, 1:4], wide[:, 4:7] = cloud.points, cloud.normals
    fortran = np.asfortranarray(cloud.points.astype(np.float64))
    for points, normals in ((wide[:, 1:4], wide[:, 4:7]), (fortran, cloud.normals),
                            (cloud.points.tolist(), cloud.normals.tolist())):
        assert_same_bits(crass.fill(points, normals), reference)


def test_fill_file_writes_what_the_cli_writes(crass_binary, scan, tmp_path):
    run_cli(crass_binary, "fill", scan, "-o", tmp_path / "cli.ply", "--quiet")
    report = crass.fill_file(scan, tmp_path / "py.ply", threads=1)
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()
    assert (tmp_path / "py_report.json").is_file()
    with open(tmp_path / "cli_report.json") as f:
        assert without_run_details(report) == without_run_details(json.load(f))
    assert report["input"]["path"] == str(scan)
    crass.fill_file(str(scan), str(tmp_path / "out.pcd"), report=tmp_path / "r.json")
    assert (tmp_path / "r.json").is_file() and (tmp_path / "out.pcd").is_file()


def test_config_forms_match_the_cli(crass_binary, scan, tmp_path):
    yaml_text = crass.default_config().replace("degree: [2, 2]", "degree: [3, 3]")
    (tmp_path / "c.yaml").write_text(yaml_text)
    cloud, report = cli_fill(crass_binary, scan, tmp_path / "cli.ply", "-c", tmp_path / "c.yaml",
                             "--set", "fill.sampling_step=0.8 amd", "--set", "amd.seed=7")
    points, normals = crass.read_cloud(scan).points, crass.read_cloud(scan).normals
    sets = ["fill.sampling_step=0.8 amd", "amd.seed=7"]
    as_dict = {"fill.sampling_step": "0.8 amd", "amd.seed": 7}
    config_dict = yaml.safe_load(yaml_text)  # PyYAML comes with dask
    for config, overrides in ((tmp_path / "c.yaml", sets), (str(tmp_path / "c.yaml"), as_dict),
                              (yaml_text, sets), (config_dict, as_dict)):
        result = crass.fill(points, normals, config=config, overrides=overrides)
        assert_same_bits(result, cloud)
        assert result.report["amd"]["seed"] == 7
        assert result.report["cavities"] == report["cavities"]
    assert crass.fill(points, normals, config=tmp_path / "c.yaml", overrides=sets).report["config"] == str(
        tmp_path / "c.yaml")
    assert crass.fill(points, normals, config=yaml_text).report["config"] == "<string>"


def test_boundary_gives_the_maps_the_cli_writes(crass_binary, scan, tmp_path):
    maps_path = tmp_path / "maps.ply"
    run_cli(crass_binary, "fill", scan, "-o", tmp_path / "out.ply", "--quiet", "--set", f"outputs.maps={maps_path}")
    written = read_binary_ply(maps_path)
    cloud = crass.read_cloud(scan)
    maps = crass.boundary(cloud.points, cloud.normals)
    assert maps["method"] == "robust" and maps["amd"] > 0
    assert maps["boundary"].dtype == np.bool_ and maps["strength"].dtype == np.uint8
    assert np.array_equal(maps["boundary"], written["boundary"] == 1)
    for key in ("alpha_max", "empty_circle", "local_spacing", "strength"):
        assert np.array_equal(maps[key], written[key], equal_nan=True), key
    assert np.array_equal(maps["points"][:, 0], written["x"])
    assert maps["void_direction"].shape == (len(cloud.points), 3)
    paper = crass.boundary(cloud.points, cloud.normals, overrides={"boundary_selection.method": "paper"})
    assert paper["method"] == "paper" and "empty_circle" not in paper
    assert np.isfinite(paper["centroid_offset"]).any() and paper["boundary"].any()


def test_amd_matches_the_cli(crass_binary, scan):
    printed = run_cli(crass_binary, "amd", scan).stdout
    value = float(printed.split("AMD ")[1].split()[0])
    points = crass.read_cloud(scan).points
    assert crass.amd(points) == pytest.approx(value, rel=1e-5)
    assert crass.amd(points.astype(np.float64)) == crass.amd(points)
    assert crass.amd(points, sample_size=100, seed=3) != crass.amd(points)


def test_stages_is_the_parameter_table(crass_binary):
    listed = run_cli(crass_binary, "stages").stdout
    table = crass.stages()
    names = [s["name"] for s in table]
    assert names[-1] == "cavities" and "fill" in names and "boundary_selection" in names
    for stage in table:
        assert stage["doc"] and stage["keys"]
        assert stage["name"] in listed
        for key in stage["keys"]:
            assert set(key) == {"name", "type", "default", "unit", "range", "choices", "symbol", "reference", "doc"}
            assert f" {key['name']} " in listed
    fill = {k["name"]: k for k in table[names.index("fill")]["keys"]}
    assert fill["sampling_step"]["default"] == "1 amd" and fill["sampling_step"]["type"] == "length"
    assert "amd" in fill["sampling_step"]["unit"]
    assert fill["sampling_step"]["range"] and fill["max_extension_distance"]["symbol"] == "d_maxExtnd"
    assert all(k["range"] for k in fill.values() if k["type"] in ("length", "angle", "integer", "number"))
