"""Throughput of `tank-impedance-study`: runs per second of a fixed study on
LocalClusters of 1 and 2 workers with each engine, against the same runs
called one after the other in this process (the fmu engine's master, or the
native runner as a subprocess). The per-run overhead of Dask is the
one-worker time less the loop's, per run. Cluster start-up is not timed.
Prints medians of --repeat timings as a Markdown table.

    python benchmarks/study_throughput.py [--repeat 3] [--runs 40] [--t-end 2]
"""

import argparse
import logging
import os
import statistics
import sys
import tempfile
import time

from distributed import Client, LocalCluster

from tank_impedance_study import cli, engines, results

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def study_file(runs: int, t_end: float) -> str:
    gains = ", ".join(f"{0.5 * k / max(runs - 1, 1):.6f}" for k in range(runs))
    text = f'base = "step"\ncontroller = "exponential"\nt_end = {t_end}\n[axes]\nmodel_error_gain = [{gains}]\n'
    fd, path = tempfile.mkstemp(suffix=".toml")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    return path


def timed_loop(plan, engine, payload) -> float:
    start = time.perf_counter()
    for run in plan["runs"]:
        engines.execute(run, plan["name"], engine, payload)
    return time.perf_counter() - start


def timed_dask(client, plan, engine, payload) -> float:
    # fresh task keys each time: a key the cluster still holds would not run again
    runs = [dict(r, key=f"{r['key']}-{time.perf_counter_ns()}") for r in plan["runs"]]
    with tempfile.TemporaryDirectory() as d:
        store = results.Store(os.path.join(d, "r.parquet"), results.schema(plan))
        start = time.perf_counter()
        cli.distribute(client, runs, plan, engine, payload, store, progress=False)
        return time.perf_counter() - start


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--runs", type=int, default=40)
    p.add_argument("--t-end", type=float, default=2.0)
    args = p.parse_args()
    runner = cli.runner_path(None)
    path = study_file(args.runs, args.t_end)
    print(f"{args.runs} runs of the step preset, {args.t_end} s at 1 ms, exponential tank; median of {args.repeat}\n")
    print("| engine | loop (runs/s) | 1 worker (runs/s) | 2 workers (runs/s) | Dask overhead per run (ms) | 2 workers / 1 |")
    print("|---|---|---|---|---|---|")
    for engine in ("fmu", "native"):
        plan = cli.make_plan(path, engine, runner)
        for run in plan["runs"]:
            run["key"] = engines.run_key(run, engine)
        payload = cli.payload_of(plan, engine, runner, os.path.join(ROOT, "dist"))
        timed_loop(plan, engine, payload)  # warm: files written and extracted once
        loop = statistics.median(timed_loop(plan, engine, payload) for _ in range(args.repeat))
        on = {}
        for workers in (1, 2):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=logging.ERROR)
            with Client(cluster) as client:
                timed_dask(client, plan, engine, payload)  # warm the workers
                on[workers] = statistics.median(timed_dask(client, plan, engine, payload) for _ in range(args.repeat))
            cluster.close()
        n = len(plan["runs"])
        print(
            f"| {engine} | {n / loop:.1f} | {n / on[1]:.1f} | {n / on[2]:.1f} | {1000 * (on[1] - loop) / n:.1f} | {on[1] / on[2]:.2f} |"
        )
    os.unlink(path)


if __name__ == "__main__":
    sys.exit(main())
