"""Many scans on Dask distributed: crass.batch, and the command
`python -m crass.batch` / `crass-dask` (crass/batch.py). One scan is one Dask task;
the scheduling, the retries and the progress display are Dask's."""

import json
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

from . import _core
from ._api import _threads
from ._config import ConfigSource, resolve
from ._errors import Error

#: The extensions of the files a directory input contributes (crass's readers).
SCAN_SUFFIXES = (".ply", ".pcd", ".obj", ".xyz", ".txt", ".pts")

#: The name of the combined JSON in the output directory.
SUMMARY_NAME = "crass_batch.json"


@dataclass(frozen=True)
class ScanPlan:
    """One scan of a batch: its input and the two outputs it writes."""

    input: str
    cloud: str
    report: str


def expand_inputs(inputs) -> List[str]:
    """Absolute paths of the scans: files as given, directories searched
    recursively for SCAN_SUFFIXES (sorted); a file given twice counts once."""
    if isinstance(inputs, (str, os.PathLike)):
        inputs = [inputs]
    found, seen = [], set()
    for item in inputs:
        path = os.path.abspath(os.fspath(item))
        if os.path.isdir(path):
            names = sorted(os.path.join(d, f) for d, _, files in os.walk(path) for f in files
                           if f.lower().endswith(SCAN_SUFFIXES))
        else:
            names = [path]
        for name in names:
            key = os.path.realpath(name)
            if key not in seen:
                seen.add(key)
                found.append(name)
    return found


def plan_outputs(inputs: Sequence[str], output_dir, output_format: str = "ply") -> List[ScanPlan]:
    """Where each input's outputs go: OUTPUT_DIR/REL/STEM_filled.FORMAT and
    OUTPUT_DIR/REL/STEM_report.json, REL the input's folder relative to the folder
    common to all inputs. Inputs of one folder sharing a stem (a.ply, a.pcd) keep
    their extension in the name (a_ply_filled.ply). Raises ValueError when two
    outputs would still be one file, or an output would be an input."""
    output_dir = os.path.abspath(os.fspath(output_dir))
    output_format = output_format.lstrip(".").lower()
    if "." + output_format not in SCAN_SUFFIXES:
        raise ValueError(f"output format {output_format!r}: expected one of ply, pcd, xyz, obj")
    if not inputs:
        return []
    root = os.path.commonpath([os.path.dirname(p) for p in inputs])
    bases = []
    for path in inputs:
        rel = os.path.relpath(os.path.dirname(path), root)
        bases.append(os.path.normpath(os.path.join(output_dir, rel, os.path.splitext(os.path.basename(path))[0])))
    counts: Dict[str, int] = {}
    for base in bases:
        counts[base] = counts.get(base, 0) + 1
    plans = []
    for path, base in zip(inputs, bases):
        if counts[base] > 1:
            base += "_" + os.path.splitext(path)[1].lstrip(".")
        plans.append(ScanPlan(path, f"{base}_filled.{output_format}", f"{base}_report.json"))
    outputs: Dict[str, str] = {}
    sources = {os.path.realpath(p) for p in inputs}
    for plan in plans:
        for out in (plan.cloud, plan.report):
            key = os.path.realpath(out)
            if key in outputs:
                raise ValueError(f"{plan.input} and {outputs[key]} would both write {out}")
            if key in sources:
                raise ValueError(f"{plan.input}: its output {out} is an input of the batch")
            outputs[key] = plan.input
    return plans


def _row(plan: ScanPlan, status: str, **extra) -> Dict[str, Any]:
    row = {"input": plan.input, "status": status, "cloud": plan.cloud, "report": plan.report, "error": None}
    row.update(extra)
    return row


def _counts(report: Dict[str, Any]) -> Dict[str, Any]:
    summary = report.get("summary", {})
    return {"points": report.get("input", {}).get("points"), "added": report.get("output", {}).get("points_added"),
            "cavities": summary.get("cavities"), "filled": summary.get("filled")}


def fill_task(plan: ScanPlan, source: ConfigSource, threads: int) -> Dict[str, Any]:
    """One Dask task: fills one scan as `crass fill` would. A scan that crass
    refuses (unreadable, corrupt, too few points) is a "failed" row, not an
    exception, since trying it again cannot help; anything else raises, for Dask
    to retry."""
    start = time.perf_counter()
    try:
        from distributed import get_worker
        worker = get_worker().address
    except (ImportError, ValueError):  # not on a Dask worker
        worker = None
    try:
        os.makedirs(os.path.dirname(plan.cloud), exist_ok=True)
        _core.fill_file(plan.input, plan.cloud, plan.report, source.load(), threads)
        with open(plan.report, encoding="utf-8") as f:
            report = json.load(f)
    except Error as e:
        return _row(plan, "failed", error=str(e), seconds=time.perf_counter() - start, worker=worker)
    return _row(plan, "ok", seconds=time.perf_counter() - start, worker=worker, run_report=report,
                **_counts(report))


@dataclass
class BatchResult:
    """What crass.batch returns: one row per scan, in input order, with input,
    status ("ok", "failed" or "skipped"), cloud, report, error (the one-line
    message of a failure), seconds, worker, points, added, cavities, filled and,
    for scans run now, run_report (the scan's report as a dict); and the path of the
    combined JSON (`summary_path`), which holds the same."""

    rows: List[Dict[str, Any]]
    summary_path: str
    root: str = ""
    seconds: float = 0.0
    scheduler: str = ""
    counts: Dict[str, int] = field(default_factory=dict)

    @property
    def failed(self) -> List[Dict[str, Any]]:
        return [r for r in self.rows if r["status"] == "failed"]

    @property
    def ok(self) -> bool:
        """True when no scan failed."""
        return not self.failed

    def table(self) -> str:
        """The summary table (as `crass run` prints it), one line per scan."""
        lines = [f"{'input':<40} {'status':<7} {'points':>9} {'added':>8} {'found':>6} {'filled':>6} "
                 f"{'time s':>7}  output / error"]
        for r in self.rows:
            name = os.path.relpath(r["input"], self.root) if self.root else r["input"]
            cell = {key: "-" if r.get(key) is None else str(r[key]) for key in ("points", "added", "cavities", "filled")}
            seconds = "-" if r.get("seconds") is None else f"{r['seconds']:.2f}"
            tail = r["error"] if r["status"] == "failed" else r["cloud"]
            lines.append(f"{name:<40} {r['status']:<7} {cell['points']:>9} {cell['added']:>8} {cell['cavities']:>6} "
                         f"{cell['filled']:>6} {seconds:>7}  {tail}")
        c = self.counts
        lines.append(f"{len(self.rows)} scans: {c.get('ok', 0)} ok, {c.get('skipped', 0)} skipped, "
                     f"{c.get('failed', 0)} failed; {self.seconds:.1f} s")
        return "\n".join(lines)


def _connect(scheduler, workers: Optional[int]):
    """(client, things to close): a LocalCluster for None / "local", a running
    Client as it is, else a Client of the scheduler at that address."""
    import distributed
    if isinstance(scheduler, distributed.Client):
        return scheduler, []
    if scheduler in (None, "local"):
        import logging
        cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                           dashboard_address=":0", silence_logs=logging.ERROR)
        client = distributed.Client(cluster)
        return client, [client, cluster]
    client = distributed.Client(scheduler)
    return client, [client]


def _serves_dashboard(scheduler) -> bool:
    """A LocalCluster serves its dashboard only with bokeh installed; a remote
    scheduler is taken to serve one."""
    if scheduler not in (None, "local"):
        return True
    import importlib.util
    return importlib.util.find_spec("bokeh") is not None


def _write_json(path: str, document: Dict[str, Any]) -> None:
    """Atomically: a reader never sees half a summary."""
    temporary = f"{path}.tmp{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as f:
        json.dump(document, f, indent=2)
        f.write("\n")
    os.replace(temporary, path)


def batch(config, inputs, output_dir, *, overrides=None, scheduler="local", workers: Optional[int] = None,
          threads: int = 1, overwrite: bool = False, retries: int = 2, output_format: str = "ply",
          progress: bool = True, summary: Optional[str] = None) -> BatchResult:
    """Fills many scans on Dask distributed, one task per scan.

    Args:
        config: as for crass.fill (None, a YAML path, a YAML string or a dict),
            validated here before anything is submitted; the workers get its text.
        inputs: scan paths, or directories (searched recursively for .ply, .pcd,
            .obj, .xyz, .txt, .pts). The workers must see the same paths (one
            machine, or a shared file system).
        output_dir: where the outputs go, mirroring the inputs' folders relative to
            the folder common to all of them: OUTPUT_DIR/REL/STEM_filled.ply and
            STEM_report.json. Two inputs never share an output.
        overrides: "stage.key=value" strings or a dict, as for crass.fill.
        scheduler: "local" (default; a LocalCluster of `workers` processes with one
            thread each), a scheduler address ("tcp://host:8786"), or a running
            distributed.Client (e.g. of a dask_jobqueue.SLURMCluster).
        workers: processes of the LocalCluster (default: one per core).
        threads: threads inside each scan's stages (default 1: the parallelism is
            the workers'). The output does not depend on it.
        overwrite: fill scans whose output cloud exists already (default: skip them,
            so an interrupted batch resumes).
        retries: Dask's retries of a task that raised (a worker lost, an unexpected
            error); a scan crass refuses (IoError, RunError) fails at once.
        output_format: ply (default), pcd, xyz or obj (obj keeps no cavity labels).
        progress: Dask's progress bar on a terminal (else one line per scan on
            stderr), and the dashboard link when Dask serves one.
        summary: the combined JSON; default OUTPUT_DIR/crass_batch.json.

    Returns:
        BatchResult (rows, table(), ok, failed, summary_path). Failed scans do not
        stop the others and do not raise: look at result.ok / result.failed.

    Raises:
        ConfigError: a bad configuration. ValueError: no inputs, or outputs that
        would collide.
    """
    started = time.perf_counter()
    source, _ = resolve(config, overrides)
    threads = _threads(threads)
    if workers is not None and not (isinstance(workers, int) and workers >= 1):
        raise ValueError(f"workers must be a whole number of at least 1, got {workers!r}")
    paths = expand_inputs(inputs)
    if not paths:
        raise ValueError("batch: no inputs")
    plans = plan_outputs(paths, output_dir, output_format)
    output_dir = os.path.abspath(os.fspath(output_dir))
    os.makedirs(output_dir, exist_ok=True)
    summary = summary or os.path.join(output_dir, SUMMARY_NAME)
    root = os.path.commonpath([os.path.dirname(p) for p in paths])

    rows: List[Optional[Dict[str, Any]]] = [None] * len(plans)
    todo = []
    for k, plan in enumerate(plans):
        if not overwrite and os.path.exists(plan.cloud):
            rows[k] = _row(plan, "skipped", error=None, seconds=None, worker=None, **_skipped_counts(plan))
        else:
            todo.append(k)

    client, owned = (None, [])
    address = "" if not todo else None
    try:
        if todo:
            from distributed import as_completed
            client, owned = _connect(scheduler, workers)
            address = client.scheduler.address
            futures = client.map(fill_task, [plans[k] for k in todo], source=source, threads=threads,
                                 retries=retries, pure=False,
                                 key=[f"crass-fill-{k}-{os.path.basename(plans[k].input)}" for k in todo])
            index = {f.key: k for f, k in zip(futures, todo)}
            interactive = progress and sys.stderr.isatty()
            if progress and _serves_dashboard(scheduler) and getattr(client, "dashboard_link", None):
                print(f"crass batch: {len(todo)} scans on {address}, dashboard {client.dashboard_link}",
                      file=sys.stderr)
            if interactive:
                from distributed import progress as progress_bar
                progress_bar(futures)
            for future in as_completed(futures):
                k = index[future.key]
                try:
                    rows[k] = future.result()
                except Exception as e:  # raised by the task after Dask's retries, or a lost worker
                    rows[k] = _row(plans[k], "failed", error=f"{type(e).__name__}: {e}", seconds=None, worker=None)
                if progress and not interactive:
                    r = rows[k]
                    print(f"{os.path.relpath(r['input'], root)}: "
                          f"{'done' if r['status'] == 'ok' else 'FAILED: ' + r['error']}", file=sys.stderr)
    finally:
        for thing in owned:
            thing.close()

    counts = {s: sum(r["status"] == s for r in rows) for s in ("ok", "skipped", "failed")}
    result = BatchResult(rows=rows, summary_path=summary, root=root, seconds=time.perf_counter() - started,
                         scheduler=address or "", counts=counts)
    _write_json(summary, {"crass_version": _core.__version__, "config": source.name,
                          "overrides": list(source.sets), "scheduler": result.scheduler, "root": root,
                          "output_dir": output_dir, "seconds": result.seconds, "scans": len(rows), **counts,
                          "rows": rows})
    return result


def _skipped_counts(plan: ScanPlan) -> Dict[str, Any]:
    """The counts of an earlier run's report, when it is there."""
    try:
        with open(plan.report, encoding="utf-8") as f:
            return _counts(json.load(f))
    except (OSError, ValueError):
        return {}


def main(argv=None) -> int:
    """python -m crass.batch / crass-dask; returns the exit status (0 all ok, 1 a
    scan failed, 2 a usage or configuration error)."""
    import argparse
    parser = argparse.ArgumentParser(
        prog="crass-dask",
        description="Fill a batch of scans on Dask distributed, one task per scan. Outputs go to "
                    "OUTPUT_DIR/REL/STEM_filled.ply and STEM_report.json (REL: the input's folder relative "
                    "to the folder common to all inputs); existing outputs are skipped unless --overwrite; "
                    "a summary table is printed and the combined JSON written to OUTPUT_DIR/" + SUMMARY_NAME
                    + ". Exit status 1 when a scan failed, 2 for a usage or configuration error.")
    parser.add_argument("config", help="YAML configuration (as crass run CONFIG), or 'default' for the built-in one")
    parser.add_argument("inputs", nargs="+", help="scan files, or directories searched recursively")
    parser.add_argument("--output-dir", "-o", required=True, help="where the outputs go")
    parser.add_argument("--scheduler", default="local",
                        help="'local' (a LocalCluster, default) or a scheduler address such as tcp://host:8786")
    parser.add_argument("--workers", type=int, default=None, help="LocalCluster processes (default: one per core)")
    parser.add_argument("--threads", type=int, default=1, help="threads inside each scan (default 1)")
    parser.add_argument("--set", action="append", default=[], metavar="STAGE.KEY=VALUE", dest="sets",
                        help="override a configuration key, as crass fill --set (repeatable)")
    parser.add_argument("--overwrite", action="store_true", help="fill scans whose output exists already")
    parser.add_argument("--retries", type=int, default=2, help="Dask retries of a task that raised (default 2)")
    parser.add_argument("--format", default="ply", choices=["ply", "pcd", "xyz", "obj"], help="output format")
    parser.add_argument("--summary", default=None, help=f"combined JSON (default OUTPUT_DIR/{SUMMARY_NAME})")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress output")
    args = parser.parse_args(argv)
    config = None if args.config == "default" and not os.path.exists(args.config) else args.config
    try:
        result = batch(config, args.inputs, args.output_dir, overrides=args.sets, scheduler=args.scheduler,
                       workers=args.workers, threads=args.threads, overwrite=args.overwrite, retries=args.retries,
                       output_format=args.format, progress=not args.quiet, summary=args.summary)
    except (Error, ValueError, TypeError) as e:
        print(f"crass-dask: {e}", file=sys.stderr)
        return 2
    print(result.table())
    print(f"summary: {result.summary_path}")
    return 0 if result.ok else 1
