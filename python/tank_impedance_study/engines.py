"""What a worker does with one run. The FMUs (fmu engine) or the native
runner (native engine) arrive from the client as bytes, once per worker: they
are written to the worker's temporary directory under their SHA-256, so that
a worker needs nothing installed beyond the Python packages.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import tempfile

from . import master, results

# the native runner's JSON summary keys, in its order
SUMMARY_KEYS = list(results.SUMMARY_TYPES)


def _cache_dir() -> str:
    d = os.path.join(tempfile.gettempdir(), f"tank-impedance-study-{os.getuid()}")
    os.makedirs(d, exist_ok=True)
    return d


def materialize(blob: bytes, suffix: str, executable: bool = False) -> str:
    """`blob` as a file named by its hash (written once, atomically)."""
    digest = hashlib.sha256(blob).hexdigest()[:32]
    path = os.path.join(_cache_dir(), digest + suffix)
    if not os.path.exists(path):
        fd, tmp = tempfile.mkstemp(dir=_cache_dir())
        with os.fdopen(fd, "wb") as f:
            f.write(blob)
        os.chmod(tmp, 0o755 if executable else 0o644)
        os.replace(tmp, path)
    return path


def _unzipped(path: str) -> str:
    """The FMU at `path` extracted beside it (once)."""
    from fmpy import extract

    target = path + ".d"
    if not os.path.isdir(target):
        tmp = tempfile.mkdtemp(dir=_cache_dir())
        extract(path, unzipdir=tmp)
        try:
            os.replace(tmp, target)
        except OSError:  # another process extracted it first
            pass
    return target


def run_key(run: dict, engine: str) -> str:
    """What identifies a run across study files: its whole scenario, flags and engine."""
    text = json.dumps({"scenario": run["scenario"], "args": run["args"], "engine": engine}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def controller_of(run: dict) -> str:
    args = run["args"]
    return args[args.index("--controller") + 1]


def run_fmu(run: dict, name: str, fmus: dict[str, bytes]) -> dict:
    """One co-simulation of the FMUs in fmpy: the summary of `run`."""
    paths = {}
    for ident, blob in fmus.items():
        path = materialize(blob, f"-{ident}.fmu")
        paths[ident] = (path, _unzipped(path))
    return master.run(run["experiment"], paths, controller_of(run), name, tag=str(run["index"]))


def run_native(run: dict, name: str, runner: bytes) -> dict:
    """One run of `tank-impedance simulate`: its JSON summary."""
    exe = materialize(runner, "-tank-impedance", executable=True)
    with tempfile.TemporaryDirectory(dir=_cache_dir()) as d:
        scenario = os.path.join(d, f"{name}.toml")  # the summary's `scenario` is the file's stem
        with open(scenario, "w") as f:
            f.write(run["scenario"])
        out = os.path.join(d, "summary.json")
        done = subprocess.run(
            [exe, "simulate", "--scenario-file", scenario, *run["args"], "--json", out],
            capture_output=True,
            text=True,
        )
        if done.returncode != 0:
            raise RuntimeError(f"run {run['index']}: tank-impedance simulate failed: {done.stderr.strip()}")
        with open(out) as f:
            return json.load(f)


def execute(run: dict, name: str, engine: str, payload: dict) -> dict:
    """The task a worker runs: one run, as one result row (the axes, then the summary)."""
    summary = run_fmu(run, name, payload) if engine == "fmu" else run_native(run, name, payload["runner"])
    row = {"run": run["index"], "run_key": run_key(run, engine), "engine": engine}
    row.update(run["axes"])
    for key in SUMMARY_KEYS:
        if key in run["axes"] and run["axes"][key] != summary[key]:
            raise RuntimeError(f"run {run['index']}: axis {key} = {run['axes'][key]!r}, summary {summary[key]!r}")
        row[key] = summary[key]
    return row
