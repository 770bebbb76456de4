"""Benchmark of the Python package (docs/benchmarks.md, "Python and Dask"):

1. crass.fill on the 1M-point synthetic torso against `crass fill` on its file: the
   overhead of the copy into PCL's layout and of the views out;
2. crass.batch of N scans on a LocalCluster of 1 and of 2 workers.

    PYTHONPATH=build/python .venv/bin/python python/bench/bench_python.py \\
        --crass build/tools/crass [--points 1000000] [--runs 5] [--scans 8] [--scan-points 200000]

Prints Markdown tables of medians over --runs runs (the rows of a table interleaved
run by run, so a change of the machine's load falls on all of them), each with its
ratio to the baseline row (`crass fill`; one worker), and the machine with its load
average before and after.
"""

import argparse
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import crass


def median_time(runs, call):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def run(binary, *args):
    subprocess.run([binary, *map(str, args)], check=True, capture_output=True)


def make_scan(binary, folder: Path, name: str, points: int, cavities: int, seed: int) -> Path:
    body, cut = folder / f"{name}_body.ply", folder / f"{name}.ply"
    run(binary, "synth", "body", "-o", body, "--points", points, "--seed", seed, "--quiet")
    run(binary, "cut", body, "-o", cut, "--truth", folder / f"{name}_truth.ply", "--cavities",
        folder / f"{name}.json", "--random", cavities, "--radius", "5amd:15amd", "--seed", seed, "--quiet")
    return cut


def stage_total(report):
    """Seconds in the pipeline's stages; for the file rows, with "load" and "save"."""
    return report["timings_s"]["total"]


def machine() -> str:
    model = "?"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    return (f"{model}, {os.cpu_count()} CPUs, {memory:.0f} GiB, {platform.system()} {platform.release()}, "
            f"Python {platform.python_version()}, crass {crass.__version__}")


def load() -> str:
    return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg()) + " (1, 5, 15 min)"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--crass", default="build/tools/crass", help="the crass command")
    parser.add_argument("--points", type=int, default=1000000)
    parser.add_argument("--cavities", type=int, default=30)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=0, help="threads of the single-scan rows (0: all cores)")
    parser.add_argument("--scans", type=int, default=8, help="scans of the Dask batch")
    parser.add_argument("--scan-points", type=int, default=200000, help="points per scan of the batch")
    parser.add_argument("--batch-runs", type=int, default=3)
    args = parser.parse_args()
    print(f"Machine: {machine()}\nAt the start: {load()}\n")

    with tempfile.TemporaryDirectory(prefix="crass_bench_py_") as tmp:
        tmp = Path(tmp)
        scan = make_scan(args.crass, tmp, "torso", args.points, args.cavities, 1)
        cloud = crass.read_cloud(scan)
        f64 = cloud.points.astype("float64"), cloud.normals.astype("float64")
        threads = args.threads

        peak = [0.0]

        def cli():
            child = subprocess.Popen([args.crass, "fill", str(scan), "-o", str(tmp / "cli.ply"), "--quiet",
                                      "--threads", str(threads)], stdout=subprocess.DEVNULL)
            _, status, usage = os.wait4(child.pid, 0)
            assert os.waitstatus_to_exitcode(status) == 0
            peak[0] = max(peak[0], usage.ru_maxrss / 1024)
            with open(tmp / "cli_report.json") as f:
                return json.load(f)

        rows = [
            ("`crass fill scan.ply -o out.ply` (a process: load, fill, save)", cli),
            ("`crass.fill_file(scan, out)` (load, fill, save)",
             lambda: crass.fill_file(scan, tmp / "py.ply", threads=threads)),
            ("`crass.fill(points, normals)`, float32 arrays", lambda: crass.fill(cloud.points, cloud.normals,
                                                                                   threads=threads).report),
            ("`crass.fill(points, normals)`, float64 arrays", lambda: crass.fill(*f64, threads=threads).report),
        ]
        print(f"## crass.fill against crass fill ({len(cloud.points)} points, {args.cavities} cavities cut; "
              f"threads {threads or os.cpu_count()}; medians of {args.runs} runs)\n")
        print("| call | wall s | ratio to `crass fill` | pipeline stages s | outside the stages s |")
        print("|---|---:|---:|---:|---:|")
        walls = {name: [] for name, _ in rows}
        inside = {name: [] for name, _ in rows}
        for _ in range(args.runs):
            for name, call in rows:
                start = time.perf_counter()
                report = call()
                walls[name].append(time.perf_counter() - start)
                inside[name].append(stage_total(report))
        base = statistics.median(walls[rows[0][0]])
        for name, _ in rows:
            wall = statistics.median(walls[name])
            outside = statistics.median(w - i for w, i in zip(walls[name], inside[name]))
            print(f"| {name} | {wall:.3f} | {wall / base:.3f} | {statistics.median(inside[name]):.3f} | "
                  f"{outside:.3f} |")
        read = median_time(args.runs, lambda: crass.read_cloud(scan))
        print(f"| `crass.read_cloud(scan)`, for comparison | {read:.3f} | {read / base:.3f} | | |")
        print(f"\nPeak resident memory of `crass fill` on this scan: {peak[0]:.0f} MB.")
        print("\n(The stages of the in-memory rows exclude loading and saving; \"load\" there is the")
        print("check of the finite points, and the copy into PCL's layout is outside the stages.)\n")

        folder = tmp / "batch"
        folder.mkdir()
        scans = [make_scan(args.crass, folder, f"scan{k:02d}", args.scan_points, 8, k + 1) for k in range(args.scans)]
        print(f"\n## crass.batch of {args.scans} scans of {args.scan_points} points on a LocalCluster "
              f"(one thread per worker and per scan; median of {args.batch_runs}, cluster start included)\n")
        print("| workers | wall s | s per scan | ratio to 1 worker | speed-up |")
        print("|---:|---:|---:|---:|---:|")
        times = {1: [], 2: []}
        for _ in range(args.batch_runs):
            for workers in times:
                start = time.perf_counter()
                result = crass.batch(None, scans, tmp / f"out{workers}", workers=workers, overwrite=True,
                                     progress=False)
                times[workers].append(time.perf_counter() - start)
                assert result.ok, result.table()
        base = statistics.median(times[1])
        for workers, runs in times.items():
            wall = statistics.median(runs)
            print(f"| {workers} | {wall:.2f} | {wall / args.scans:.2f} | {wall / base:.2f} | {base / wall:.2f} |")
    print(f"\nAt the end: {load()}")


if __name__ == "__main__":
    main()
