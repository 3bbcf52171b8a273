"""`tank-impedance-study STUDY.toml --out RESULTS.parquet`: every run of a
parameter study on dask.distributed, one Parquet row per run, and a
stability map. See docs/pipelines.md and src/study.rs.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from . import engines, results, stability_map

REPO = Path(__file__).resolve().parents[2]
NUMERIC = [k for k, t in results.SUMMARY_TYPES.items() if t in (results.pa.float64(), results.pa.int64())]


class Refused(Exception):
    """The study cannot start (a message for the user, exit status 2)."""


def runner_path(given: str | None) -> str:
    for candidate in (given, os.environ.get("TANK_IMPEDANCE_RUNNER"), str(REPO / "target" / "release" / "tank-impedance")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("tank-impedance")
    if not found:
        raise Refused("no tank-impedance runner: build it (./run-paper.sh) or pass --runner")
    return found


def make_plan(study: str, engine: str, runner: str) -> dict:
    """The runs of `study`, each checked by the runner before any starts."""
    done = subprocess.run([runner, "plan", study, "--engine", engine], capture_output=True, text=True)
    if done.returncode != 0:
        raise Refused(done.stderr.strip().removeprefix("tank-impedance: "))
    plan = json.loads(done.stdout)
    if not plan["runs"]:
        raise Refused(f"{study}: the study has no runs")
    return plan


def payload_of(plan: dict, engine: str, runner: str, fmu_dir: str) -> dict:
    """What every worker needs: the FMUs the runs use, or the runner."""
    if engine == "native":
        return {"runner": Path(runner).read_bytes()}
    idents = sorted({c["model_identifier"] for r in plan["runs"] for c in r["experiment"]["components"]})
    payload = {}
    for ident in idents:
        path = Path(fmu_dir) / f"{ident}.fmu"
        if not path.exists():
            raise Refused(f"{path}: no such FMU (build them with ./run-paper.sh, or pass --fmus)")
        payload[ident] = path.read_bytes()
    return payload


def map_axes(plan: dict, given: str | None) -> tuple[str, str | None]:
    axes = plan["axes"]
    if given:
        chosen = [a.strip() for a in given.split(",")]
        for a in chosen:
            if a not in axes:
                raise Refused(f"--map-axes: {a} is not an axis of the study ({', '.join(axes)})")
        if len(chosen) not in (1, 2):
            raise Refused("--map-axes: one or two axes, comma-separated")
        return chosen[0], chosen[1] if len(chosen) == 2 else None
    return axes[0], axes[1] if len(axes) > 1 else None


def connect(scheduler: str | None, workers: int | None):
    """A client of `scheduler`, or of a LocalCluster of `workers` processes."""
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )
    return Client(cluster), cluster


class CtrlC:
    """Ctrl-C while the runs are distributed: remembered, and raised as
    KeyboardInterrupt. A library on the way (dask, pyarrow, tqdm) could catch
    and drop that exception; the flag stays set, and `distribute` checks it
    at every finished run and at the end, so an interrupt is never lost."""

    def __init__(self):
        self.event = threading.Event()
        self.previous = None

    def __enter__(self):
        self.previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc):
        signal.signal(signal.SIGINT, self.previous)
        return False

    def _handle(self, signum, frame):
        self.event.set()
        raise KeyboardInterrupt

    def check(self):
        if self.event.is_set():
            raise KeyboardInterrupt


def distribute(client, todo: list[dict], plan: dict, engine: str, payload: dict, store, progress: bool, ctrl_c: CtrlC) -> int:
    """Runs `todo` on the cluster, keeping rows as they finish; returns how
    many ran. Raises KeyboardInterrupt on Ctrl-C, after keeping what finished."""
    import cloudpickle
    from distributed import as_completed
    from tqdm import tqdm

    import tank_impedance_study

    # the workers get this package's code with each task, not from an install
    cloudpickle.register_pickle_by_value(tank_impedance_study)
    # a key of its own (hash=False): a same-content scatter being released cannot take it along
    (shared,) = client.scatter([payload], broadcast=True, hash=False)
    futures = [
        client.submit(engines.execute, run, plan["name"], engine, shared, key=f"tank-impedance-{run['key']}", pure=False)
        for run in todo
    ]
    kept, last = [], time.monotonic()
    ran = 0
    bar = tqdm(total=len(todo), unit="run", disable=not progress, file=sys.stderr, dynamic_ncols=True)
    try:
        for future in as_completed(futures):
            ctrl_c.check()
            kept.append(future.result())
            ran += 1
            bar.update()
            if len(kept) >= 64 or time.monotonic() - last > 1.0:
                store.add(kept)
                kept, last = [], time.monotonic()
        ctrl_c.check()
    finally:
        store.add(kept)
        bar.close()
        for f in futures:
            f.cancel()
    return ran


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="tank-impedance-study",
        description="Run every combination of a study's axes (FMUs in fmpy, or the native runner) on dask.distributed",
    )
    p.add_argument("study", help="the study file: base, overrides, [axes] (src/study.rs)")
    p.add_argument("--out", required=True, help="the Parquet file: one row per run (resumed if it exists)")
    p.add_argument("--engine", choices=["fmu", "native"], default="fmu", help="fmu: the FMUs in fmpy (default); native: tank-impedance simulate")
    p.add_argument("--scheduler", help="tcp://HOST:PORT of a running dask scheduler (default: a LocalCluster here)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--map", help="the stability map's PNG (default: OUT with .png)")
    p.add_argument("--map-axes", help="X[,Y]: the map's axes (default: the study's first two)")
    p.add_argument("--metric", default="max_abs_error", choices=NUMERIC, help="what the map shows (default: max_abs_error)")
    p.add_argument("--runner", help="the tank-impedance executable (default: target/release/tank-impedance)")
    p.add_argument("--fmus", default=os.environ.get("FMU_DIR", str(REPO / "dist")), help="where the FMUs are (default: dist/)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    try:
        if args.workers is not None and args.workers < 1:
            raise Refused("--workers: at least 1")
        runner = runner_path(args.runner)
        plan = make_plan(args.study, args.engine, runner)
        x, y = map_axes(plan, args.map_axes)
        payload = payload_of(plan, args.engine, runner, args.fmus)
        for run in plan["runs"]:
            run["key"] = engines.run_key(run, args.engine)
        store = results.Store(args.out, results.schema(plan))
        done = store.done()
        keys = [r["key"] for r in plan["runs"]]
        foreign = set(done) - set(keys)
        if foreign:
            raise Refused(f"{args.out} holds {len(foreign)} runs that are not this study's: give another --out")
    except Refused as e:
        print(f"tank-impedance-study: {e}", file=sys.stderr)
        return 2
    todo = [r for r in plan["runs"] if r["key"] not in done]
    print(
        f"tank-impedance-study: {len(plan['runs'])} runs ({args.engine}): {len(plan['runs']) - len(todo)} already in {args.out}, {len(todo)} to run",
        file=sys.stderr,
    )
    if todo:
        with CtrlC() as ctrl_c:
            try:
                client, cluster = connect(args.scheduler, args.workers)
                try:
                    ran = distribute(client, todo, plan, args.engine, payload, store, not args.no_progress, ctrl_c)
                finally:
                    client.close()
                    if cluster is not None:
                        cluster.close()
                ctrl_c.check()
            except KeyboardInterrupt:
                print(f"tank-impedance-study: interrupted; the finished runs are kept ({store.parts}): run the same command to finish", file=sys.stderr)
                return 130
        print(f"tank-impedance-study: ran {ran} runs", file=sys.stderr)
    table = store.finish(keys)
    picture = args.map or str(Path(args.out).with_suffix(".png"))
    stability_map.draw(table.to_pylist(), plan, x, y, args.metric, picture)
    print(f"tank-impedance-study: wrote {args.out} ({table.num_rows} rows) and {picture}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
