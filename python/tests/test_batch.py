"""crass.batch and `python -m crass.batch` on a Dask LocalCluster."""

import json
import os
import subprocess
import sys

import distributed  # python/requirements.txt: dask[distributed]
import pytest
from conftest import make_scan

import crass
from crass._batch import expand_inputs, plan_outputs


@pytest.fixture(scope="module")
def inputs(crass_binary, tmp_path_factory):
    """Six scans under in/: a/scan.ply and b/scan.ply (one stem, two folders),
    c/one.pcd, c/two.xyz (no normals), c/three.ply, and c/broken.ply (truncated)."""
    root = tmp_path_factory.mktemp("batch")
    work = root / "work"
    work.mkdir()
    files = {}
    for k, (rel, fmt) in enumerate([("a/scan", "ply"), ("b/scan", "ply"), ("c/one", "pcd"), ("c/two", "xyz"),
                                    ("c/three", "ply")]):
        made = make_scan(crass_binary, work, f"s{k}", 6000, seed=k + 1, cavities=2)
        target = root / "in" / f"{rel}.{fmt}"
        target.parent.mkdir(parents=True, exist_ok=True)
        cloud = crass.read_cloud(made)
        crass.write_cloud(target, cloud.points, None if fmt == "xyz" else cloud.normals)
        files[rel] = target
    broken = root / "in" / "c" / "broken.ply"
    broken.write_bytes(files["a/scan"].read_bytes()[:3000])
    files["c/broken"] = broken
    return root, files


def test_outputs_mirror_the_input_folders(tmp_path):
    for rel in ("x/a/scan.ply", "x/b/scan.ply", "x/b/scan.pcd", "x/b/other.xyz"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text("")
    paths = expand_inputs([tmp_path / "x", tmp_path / "x" / "a" / "scan.ply"])
    assert [os.path.relpath(p, tmp_path) for p in paths] == ["x/a/scan.ply", "x/b/other.xyz", "x/b/scan.pcd",
                                                              "x/b/scan.ply"]
    plans = plan_outputs(paths, tmp_path / "out")
    assert [os.path.relpath(p.cloud, tmp_path / "out") for p in plans] == [
        "a/scan_filled.ply", "b/other_filled.ply", "b/scan_pcd_filled.ply", "b/scan_ply_filled.ply"]
    assert [os.path.relpath(p.report, tmp_path / "out") for p in plans][0] == "a/scan_report.json"
    assert os.path.relpath(plan_outputs(paths[:1], tmp_path / "o", "pcd")[0].cloud, tmp_path) == "o/scan_filled.pcd"
    # An output that is another input is refused, so are two inputs onto one file.
    (tmp_path / "x" / "b" / "other_filled.ply").write_text("")
    with pytest.raises(ValueError, match="is an input of the batch"):
        plan_outputs(expand_inputs(tmp_path / "x"), tmp_path / "x")
    (tmp_path / "y").mkdir()
    (tmp_path / "y" / "scan_ply.pcd").write_text("")
    (tmp_path / "y" / "scan.ply").write_text("")
    (tmp_path / "y" / "scan.pcd").write_text("")
    with pytest.raises(ValueError, match="would both write"):
        plan_outputs(expand_inputs(tmp_path / "y"), tmp_path / "out2")


def test_batch_command_on_a_local_cluster(inputs, tmp_path):
    root, files = inputs
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "crass.batch", "default", str(root / "in"), "--output-dir", str(out),
                           "--workers", "2"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 1, done.stderr
    expected = ["a/scan_filled.ply", "b/scan_filled.ply", "c/one_filled.ply", "c/two_filled.ply",
                "c/three_filled.ply"]
    for rel in expected:
        assert (out / rel).is_file(), rel
        assert (out / rel.replace("_filled.ply", "_report.json")).is_file(), rel
    assert not (out / "c" / "broken_filled.ply").exists()
    assert (out / "a/scan_filled.ply").read_bytes() != (out / "b/scan_filled.ply").read_bytes()

    table = done.stdout
    assert "6 scans: 5 ok, 0 skipped, 1 failed" in table
    broken_line = next(line for line in table.splitlines() if line.startswith("c/broken.ply"))
    assert "failed" in broken_line and str(files["c/broken"]) in broken_line
    assert "c/broken.ply: FAILED: " in done.stderr and "a/scan.ply: done" in done.stderr  # progress

    with open(out / "crass_batch.json") as f:
        summary = json.load(f)
    assert (summary["ok"], summary["failed"], summary["skipped"], summary["scans"]) == (5, 1, 0, 6)
    assert summary["config"] == "built-in default"
    failed = [r for r in summary["rows"] if r["status"] == "failed"]
    assert len(failed) == 1 and failed[0]["input"] == str(files["c/broken"])
    with pytest.raises(crass.IoError) as e:
        crass.fill_file(files["c/broken"], tmp_path / "x.ply")
    assert failed[0]["error"] == str(e.value)
    ok = [r for r in summary["rows"] if r["status"] == "ok"]
    assert all(r["run_report"]["summary"]["filled"] >= 1 for r in ok)
    assert len({r["worker"] for r in ok}) >= 1

    # Each output is what crass.fill_file writes for that scan.
    crass.fill_file(files["c/one"], tmp_path / "one.ply")
    assert (tmp_path / "one.ply").read_bytes() == (out / "c/one_filled.ply").read_bytes()


def test_batch_function_skips_existing_outputs(inputs, tmp_path):
    root, files = inputs
    out = tmp_path / "out"
    scans = [files["a/scan"], files["c/broken"]]
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=":0") as cluster:
        first = crass.batch(None, scans, out, scheduler=cluster.scheduler_address, progress=False,
                            overrides={"fill.degree": 3})
        assert not first.ok and [r["status"] for r in first.rows] == ["ok", "failed"]
        assert first.rows[0]["run_report"]["parameters"]["3 fill"]["degree"] == [3, 3]
        again = crass.batch(None, scans, out, scheduler=cluster.scheduler_address, progress=False)
        assert [r["status"] for r in again.rows] == ["skipped", "failed"]
        assert again.rows[0]["filled"] == first.rows[0]["filled"]
        assert "1 ok" not in again.table() and "1 skipped" in again.table()
        with distributed.Client(cluster) as client:
            redo = crass.batch(None, scans[:1], out, scheduler=client, overwrite=True, progress=False,
                               summary=str(tmp_path / "s.json"))
        assert redo.ok and redo.rows[0]["status"] == "ok" and (tmp_path / "s.json").is_file()
        # An error that is not crass's (here: the output folder is a file) is raised in
        # the task, retried by Dask, then reported.
        (tmp_path / "blocked").mkdir()
        (tmp_path / "blocked" / "a").write_text("")
        lost = crass.batch(None, [files["a/scan"], files["b/scan"]], tmp_path / "blocked", retries=1,
                           scheduler=cluster.scheduler_address, progress=False)
        assert [r["status"] for r in lost.rows] == ["failed", "ok"]
        assert lost.rows[0]["error"].startswith(("FileExistsError", "NotADirectoryError"))


def test_batch_refuses_a_bad_configuration_before_submitting(inputs, tmp_path):
    root, files = inputs
    with pytest.raises(crass.ConfigError):
        crass.batch({"pipeline": [{"stage": "fill", "degree": 9}]}, [files["a/scan"]], tmp_path / "o")
    done = subprocess.run([sys.executable, "-m", "crass.batch", str(tmp_path / "nothere.yaml"), str(files["a/scan"]),
                           "-o", str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "cannot read the configuration file" in done.stderr
    with pytest.raises(ValueError, match="no inputs"):
        crass.batch(None, [], tmp_path / "o")
    with pytest.raises(ValueError, match="output format 'abc'"):
        crass.batch(None, [files["a/scan"]], tmp_path / "o", output_format="abc")
    with pytest.raises(ValueError, match="workers must be a whole number of at least 1"):
        crass.batch(None, [files["a/scan"]], tmp_path / "o", workers=0)
    assert not (tmp_path / "o").exists()


def test_crass_batch_is_callable_after_importing_the_module():
    import crass.batch as module
    assert callable(crass.batch) and callable(module)
    assert module.main is crass._batch.main
