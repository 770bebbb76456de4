"""Every error path: the right exception, the right one-line message, the CLI's
message for the same mistake."""

import pickle

import numpy as np
import pytest
from conftest import run_cli

import crass

POINTS = np.random.default_rng(3).normal(size=(200, 3))


@pytest.mark.parametrize("points, error, message", [
    ("abc", TypeError, "points must be an (N, 3) float32 or float64 array: could not convert"),
    ([[1, 2], [3, 4]], ValueError, "points must have shape (N, 3), got (2, 2)"),
    (np.zeros((10, 3), dtype=np.int64), TypeError, "points must be float32 or float64, got int64"),
    (np.zeros((10, 2)), ValueError, "points must have shape (N, 3), got (10, 2)"),
    (np.zeros(30), ValueError, "points must have shape (N, 3), got (30,)"),
    (np.zeros((2, 5, 3)), ValueError, "points must have shape (N, 3), got (2, 5, 3)"),
    ([[0, 0, 0], [1, 2]], TypeError, "points must be an (N, 3) float32 or float64 array"),
])
def test_bad_arrays(points, error, message):
    with pytest.raises(error) as e:
        crass.fill(points)
    assert message in str(e.value)


@pytest.mark.parametrize("row, value, message", [
    (7, np.nan, "points[7] = (nan, "),
    (0, np.inf, "points[0] = (inf, "),
    (199, 1e300, "points[199] = (1e+300, "),
])
def test_non_finite_points_name_the_row(row, value, message):
    points = POINTS.copy()
    points[row, 0] = value
    for call in (crass.fill, crass.boundary, crass.amd):
        with pytest.raises(ValueError) as e:
            call(points)
        assert str(e.value).startswith(message)
        assert str(e.value).endswith("is not finite in float32" if value == 1e300 else "is not finite")


def test_bad_normals():
    with pytest.raises(ValueError, match=r"normals must have as many rows as points \(200\), got 10"):
        crass.fill(POINTS, np.zeros((10, 3)))
    with pytest.raises(TypeError, match="normals must be float32 or float64, got int32"):
        crass.fill(POINTS, np.zeros((200, 3), dtype=np.int32))
    normals = np.ones((200, 3))
    normals[5, 2] = np.nan
    with pytest.raises(ValueError, match=r"^normals\[5\] = \(1, 1, nan\) is not finite$"):
        crass.fill(POINTS, normals)


@pytest.mark.parametrize("threads, error", [(-1, ValueError), (5000, ValueError), (1.5, TypeError),
                                            (True, ValueError), ("2", TypeError)])
def test_bad_thread_counts(threads, error):
    with pytest.raises(error, match="threads must be a whole number"):
        crass.fill(POINTS, threads=threads)


def test_runs_that_cannot_run():
    with pytest.raises(crass.RunError, match=r"^<numpy>: 5 finite points; at least 10 are needed$"):
        crass.fill(POINTS[:5])
    with pytest.raises(crass.RunError, match="0 finite points"):
        crass.fill(np.zeros((0, 3)))
    with pytest.raises(crass.RunError, match="cannot estimate the average minimum distance"):
        crass.fill(np.ones((50, 3)))
    with pytest.raises(crass.RunError, match="cannot estimate the average minimum distance"):
        crass.amd(np.ones((50, 3)))
    with pytest.raises(ValueError, match="sample_size must be at least 1"):
        crass.amd(POINTS, sample_size=0)


BAD_CONFIGS = [
    ("pipeline:\n  - stage: fil\n", "c.yaml:2: unknown stage 'fil'", 2, "fil", None),
    ("pipeline:\n  - stage: fill\n    degre: 3\n", "c.yaml:3: stage 'fill': unknown key 'degre'", 3, "fill", "degre"),
    ("pipeline:\n  - stage: fill\n    degree: 9\n", "c.yaml:3: stage 'fill': key 'degree':", 3, "fill", "degree"),
    ("pipeline:\n  - stage: fill\n    sampling_step: 1 parsec\n", "c.yaml:3: stage 'fill': key 'sampling_step':",
     3, "fill", "sampling_step"),
    ("amd:\n  sample_size: 0\npipeline:\n  - stage: fill\n", "c.yaml:2: amd: key 'sample_size': '0' is out of range",
     2, "amd", "sample_size"),
    ("colour: red\npipeline:\n  - stage: fill\n", "c.yaml:1: unknown section 'colour'", 1, None, "colour"),
    ("pipeline: [\n", "c.yaml:2: not valid YAML", 2, None, None),
    ("pipeline: []\n", "c.yaml:1: 'pipeline' must be a non-empty list of stages", 1, None, None),
    ("- 1\n", "c.yaml: the configuration must be a map", None, None, None),
    ("inputs: {a: 1}\npipeline:\n  - stage: fill\n", "c.yaml:1: inputs: expected a path", 1, "inputs", None),
    ("pipeline:\n  - stage: fill\n    deg'ree: 3\n", "c.yaml:3: stage 'fill': unknown key 'deg'ree'", 3, "fill",
     "deg'ree"),
    ("pipeline:\n  - stage: fill\n    degree: 2\n    degree: 3\n", "c.yaml:4: stage 'fill': key 'degree' given twice",
     4, "fill", "degree"),
    ("pipeline:\n  - stage: fill\ncavities:\n  - id: 2\n    degree: 9\n", "c.yaml:5: cavities entry: key 'degree':",
     5, "cavities", "degree"),
    ("pipeline:\n  - stage: fill\ncavities:\n  - sphere: {centre: [0, 0, 0], radius: -1}\n",
     "c.yaml:4: cavities entry sphere: key 'radius': a length cannot be negative", 4, "cavities", "radius"),
    ("pipeline:\n  - stage: fill\ncavities:\n  - degree: 3\n",
     "c.yaml:4: cavities entry: needs exactly one of 'id', 'sphere' or 'box'", 4, "cavities", None),
]


@pytest.mark.parametrize("text, start, line, stage, key", BAD_CONFIGS, ids=[b[1].split(": ", 1)[1][:30]
                                                                              for b in BAD_CONFIGS])
def test_config_errors_are_the_clis(crass_binary, scan, tmp_path, text, start, line, stage, key):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    cli = run_cli(crass_binary, "fill", scan, "-o", tmp_path / "o.ply", "-c", path, check=False)
    assert cli.returncode == 2
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, config=path)
    message = str(e.value)
    assert cli.stderr == f"crass fill: {message}\n"
    assert message.startswith(str(tmp_path / start)) and "\n" not in message
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == (str(path), line, stage, key)
    assert isinstance(e.value, ValueError) and isinstance(e.value, crass.Error)
    with pytest.raises(crass.ConfigError) as as_string:
        crass.fill(POINTS, config=text)
    assert str(as_string.value) == message.replace(str(path), "<string>")
    assert (as_string.value.file, as_string.value.line, as_string.value.stage, as_string.value.key) == (
        "<string>", line, stage, key)


def test_config_error_attributes_are_the_librarys_not_parsed_from_the_message(tmp_path):
    """A path with ": " in it and a key with a quote: the attributes are what the C++
    error carries, whatever the message looks like."""
    path = tmp_path / "odd: name 'x'.yaml"
    path.write_text("pipeline:\n  - stage: fill\n    max_degree: 7\n")
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, config=path)
    assert str(e.value).startswith(f"{path}:3: stage 'fill': key 'max_degree': '7' is out of range")
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == (str(path), 3, "fill", "max_degree")


def test_a_length_out_of_range_for_the_scans_amd_names_its_place():
    """Checked once the AMD is known, inside the run: the place still comes along."""
    config = "pipeline:\n  - stage: voxel_grid\n    leaf_size: 0\n  - stage: fill\n"
    with pytest.raises(crass.ConfigError, match=r"^<string>:3: stage 'voxel_grid': key 'leaf_size': 0 \(0 amd") as e:
        crass.fill(POINTS, config=config)
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == ("<string>", 3, "voxel_grid", "leaf_size")


@pytest.mark.parametrize("overrides, start, place", [
    (["fill.degre=3"], "--set 'fill.degre=3': stage 'fill': unknown key 'degre'", (None, None, "fill", "degre")),
    ({"amd.seed": -1}, "--set 'amd.seed=-1': amd: key 'seed': '-1' is out of range", (None, None, "amd", "seed")),
    (["fill.degree=[2"], "--set 'fill.degree=[2': the value is not valid YAML", (None, None, "fill", "degree")),
    ({"fill.degree": 9}, "--set 'fill.degree=9': stage 'fill': key 'degree':", (None, None, "fill", "degree")),
    (["fill"], "--set 'fill': expected stage.key=value", (None, None, None, None)),
    ({"colour.x": 1}, "--set 'colour.x=1': unknown stage or section 'colour'", (None, None, "colour", "x")),
    (["voxel_grid.leaf_size=1"], "--set 'voxel_grid.leaf_size=1': the pipeline of built-in default has no stage",
     ("built-in default", None, "voxel_grid", "leaf_size")),
])
def test_override_errors_name_stage_and_key(overrides, start, place):
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, overrides=overrides)
    assert str(e.value).startswith(start)
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == place


def test_dict_configs_and_overrides(crass_binary, scan, tmp_path):
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, config={"pipeline": [{"stage": "fill", "degree": 9}]})
    assert str(e.value).startswith("<dict>: stage 'fill': key 'degree': ")
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == ("<dict>", None, "fill", "degree")
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, config={"pipeline": [{"stage": "fill"}], "cavities": [{"id": 1, "sampling_step": "-1 amd"}]})
    assert str(e.value).startswith("<dict>: cavities entry: key 'sampling_step': a length cannot be negative")
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == ("<dict>", None, "cavities", "sampling_step")
    with pytest.raises(TypeError, match="config: object values cannot go into a configuration"):
        crass.fill(POINTS, config={"pipeline": [{"stage": "fill", "degree": object()}]})
    with pytest.raises(TypeError, match="config must be None, a YAML path, a YAML string or a dict, got int"):
        crass.fill(POINTS, config=3)

    cli = run_cli(crass_binary, "fill", scan, "-o", tmp_path / "o.ply", "--set", "fill.degre=3", check=False)
    with pytest.raises(crass.ConfigError) as e:
        crass.fill(POINTS, overrides=["fill.degre=3"])
    assert cli.stderr == f"crass fill: {e.value}\n"
    assert (e.value.stage, e.value.key) == ("fill", "degre")
    with pytest.raises(TypeError, match="overrides must be a dict"):
        crass.fill(POINTS, overrides="fill.degree=3")
    with pytest.raises(TypeError, match="expected 'stage.key=value' strings"):
        crass.fill(POINTS, overrides=[3])


def test_missing_config_file(tmp_path):
    with pytest.raises(crass.ConfigError, match=r"nothere.yaml: cannot read the configuration file$") as e:
        crass.fill(POINTS, config=str(tmp_path / "nothere.yaml"))
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == (str(tmp_path / "nothere.yaml"), None, None,
                                                                        None)


def test_boundary_needs_a_boundary_stage():
    with pytest.raises(crass.ConfigError, match=r"^<dict>: the pipeline has no stage 'boundary_selection'") as e:
        crass.boundary(POINTS, config={"pipeline": [{"stage": "fill"}]})
    assert (e.value.file, e.value.line, e.value.stage, e.value.key) == ("<dict>", None, "boundary_selection", None)


def test_file_errors_are_the_clis(crass_binary, scan, tmp_path):
    broken = tmp_path / "broken.ply"
    broken.write_bytes(scan.read_bytes()[:2000])
    empty = tmp_path / "empty.xyz"
    empty.write_text("")
    for path in (tmp_path / "nothere.ply", broken, empty, tmp_path / "scan.abc"):
        cli = run_cli(crass_binary, "fill", path, "-o", tmp_path / "o.ply", check=False)
        assert cli.returncode == 1
        with pytest.raises(crass.IoError) as e:
            crass.fill_file(path, tmp_path / "o.ply")
        assert cli.stderr == f"crass fill: {e.value}\n"
        assert e.value.file == str(path) and isinstance(e.value, OSError)
        assert not (tmp_path / "o.ply").exists()
    with pytest.raises(crass.IoError, match=r"\.abc") as e:
        crass.fill_file(scan, tmp_path / "o.abc")
    assert e.value.file == str(tmp_path / "o.abc")
    # A path with ": " in it is named whole.
    odd = tmp_path / "a: b.ply"
    with pytest.raises(crass.IoError) as e:
        crass.fill_file(odd, tmp_path / "o.ply")
    assert e.value.file == str(odd)
    with pytest.raises(crass.IoError):
        crass.fill_file(scan, tmp_path / "no" / "such" / "dir" / "o.ply")
    with pytest.raises(crass.RunError, match="refusing to write an output over the input"):
        crass.fill_file(scan, scan)
    with pytest.raises(crass.IoError):
        crass.read_cloud(tmp_path / "nothere.ply")


def test_write_cloud_checks_its_arrays(tmp_path):
    with pytest.raises(ValueError, match=r"cavity must have shape \(200,\), got \(3,\)"):
        crass.write_cloud(tmp_path / "a.ply", POINTS, cavity=np.zeros(3, dtype=np.int32))
    with pytest.raises(TypeError, match="cavity must be an integer array, got float64"):
        crass.write_cloud(tmp_path / "a.ply", POINTS, cavity=np.zeros(200))
    with pytest.raises(ValueError, match=r"cavity\[0\] does not fit in int32"):
        crass.write_cloud(tmp_path / "a.ply", POINTS, cavity=np.full(200, 2**40))
    with pytest.raises(crass.IoError):
        crass.write_cloud(tmp_path / "a.abc", POINTS)


def test_errors_survive_pickling():
    """Dask sends a worker's exceptions back pickled."""
    for error in (crass.ConfigError("c.yaml:3: stage 'fill': key 'degree': bad", "c.yaml", 3, "fill", "degree"),
                  crass.ConfigError("--set 'fill': expected stage.key=value"), crass.IoError("a.ply: bad", "a.ply"),
                  crass.IoError("unknown point cloud format 'abc'"),
                  crass.RunError("a.ply: 3 finite points")):
        back = pickle.loads(pickle.dumps(error))
        assert type(back) is type(error) and str(back) == str(error)
        assert vars(back) == vars(error)
