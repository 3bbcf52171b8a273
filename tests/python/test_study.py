"""`tank-impedance-study` (python/tank_impedance_study): parameter studies on
dask.distributed. The same study gives the same rows on one worker, on two,
and on a scheduler with two workers started as separate processes; a worker
killed in the middle, or an interrupted client, loses no row and repeats none;
bad study files are refused before any run; and the FMU engine's rows are the
native runner's.
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest

from conftest import NATIVE, ROOT

BIN = os.path.dirname(sys.executable)
STUDY_CMD = os.path.join(BIN, "tank-impedance-study")
DASK = os.path.join(BIN, "dask")

# 60 runs of 2 s: 3 controllers x 4 tank sizes x 5 step sizes
STUDY = """
base = "random"
t_end = 2.0
[axes]
controller = ["conventional", "quadratic", "exponential"]
"tank.T_max" = [2.0, 5.0, 10.0, 20.0]
dt = [0.001, 0.002, 0.005, 0.01, 0.02]
"""
RUNS = 60


def study(tmp_path, out, *extra, text=STUDY, wait=True):
    path = tmp_path / "study.toml"
    path.write_text(text)
    cmd = [STUDY_CMD, str(path), "--out", str(out), "--runner", NATIVE, "--fmus", os.path.join(ROOT, "dist"), "--no-progress", *extra]
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def rows(path):
    return pq.read_table(path).to_pylist()


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The study on a LocalCluster of two workers."""
    d = tmp_path_factory.mktemp("reference")
    done = study(d, d / "local2.parquet", "--workers", "2")
    assert done.returncode == 0, done.stderr
    return d / "local2.parquet"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def cluster(tmp_path):
    """`dask scheduler` and two `dask worker`s, separate processes on loopback."""
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    log = open(tmp_path / "cluster.log", "w")
    procs = [subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], stdout=log, stderr=log)]
    workers = []
    for name in ("w1", "w2"):
        workers.append(
            subprocess.Popen(
                [DASK, "worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", name],
                stdout=log,
                stderr=log,
                cwd=str(tmp_path),  # nothing of the repository on the path
            )
        )
    procs += workers
    from distributed import Client

    with Client(address, timeout="60s") as c:
        c.wait_for_workers(2, timeout=60)
    yield address, workers
    for p in reversed(procs):
        p.kill()
        p.wait()
    log.close()


def test_the_plan_is_every_combination_and_the_rows_hold_axes_and_summary(reference):
    r = rows(reference)
    assert len(r) == RUNS
    assert [x["run"] for x in r] == list(range(RUNS))
    first = r[0]
    assert (first["controller"], first["tank.T_max"], first["dt"]) == ("conventional", 2.0, 0.001)
    for key in ["rms_error", "max_abs_error", "tank_energy_min", "passivity_margin_min", "diverged", "reason", "model_error_energy", "tank_low_episodes"]:
        assert key in first
    assert first["tank_energy_min"] is None and r[-1]["tank_energy_min"] is not None
    assert os.path.getsize(reference.with_suffix(".png")) > 1000  # the stability map


def test_one_worker_gives_the_rows_of_two(tmp_path, reference):
    done = study(tmp_path, tmp_path / "local1.parquet", "--workers", "1")
    assert done.returncode == 0, done.stderr
    assert pq.read_table(tmp_path / "local1.parquet").equals(pq.read_table(reference))


def test_a_scheduler_with_two_worker_processes_gives_the_same_rows(tmp_path, reference, cluster):
    address, _ = cluster
    done = study(tmp_path, tmp_path / "cluster.parquet", "--scheduler", address)
    assert done.returncode == 0, done.stderr
    assert pq.read_table(tmp_path / "cluster.parquet").equals(pq.read_table(reference))


def parts_rows(out):
    parts = str(out) + ".parts"
    if not os.path.isdir(parts):
        return 0
    return sum(pq.read_metadata(os.path.join(parts, p)).num_rows for p in os.listdir(parts) if p.endswith(".parquet"))


def wait_for_rows(out, n, proc, timeout=120):
    end = time.monotonic() + timeout
    while parts_rows(out) < n:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < end, "no rows came"
        time.sleep(0.05)


def test_a_worker_killed_in_the_middle_loses_no_row_and_repeats_none(tmp_path, reference, cluster):
    address, workers = cluster
    out = tmp_path / "killed.parquet"
    client = study(tmp_path, out, "--scheduler", address, wait=False)
    wait_for_rows(out, 1, client)
    workers[0].send_signal(signal.SIGKILL)
    assert parts_rows(out) < RUNS, "killed in the middle"
    workers[0].wait()
    _, err = client.communicate(timeout=600)
    assert client.returncode == 0, err
    assert parts_rows(out) == 0, "merged"
    table = pq.read_table(out)
    assert table.num_rows == RUNS
    assert len(set(table.column("run_key").to_pylist())) == RUNS
    assert table.equals(pq.read_table(reference))


GATED_RUNNER = """#!/bin/sh
# the native runner, letting {passed} simulate runs through and holding every
# later one until {release} exists: the study cannot finish before the test
# lets it, however fast or loaded the machine is
if [ "$1" = simulate ]; then
    mktemp {started}/run.XXXXXX > /dev/null
    if [ "$(ls {started} | wc -l)" -gt {passed} ]; then
        while [ ! -e {release} ]; do sleep 0.05; done
    fi
fi
exec {native} "$@"
"""


def test_an_interrupted_study_finishes_only_the_missing_runs(tmp_path):
    """Ctrl-C stops a study, deterministically: the runs after the fifth are
    held by the runner until the client has been interrupted, so the client
    cannot finish first. The interrupted client exits 130 with at most the
    five finished runs kept, and the rerun runs only the missing ones and
    gives the uninterrupted study's rows."""
    started, release = tmp_path / "started", tmp_path / "release"
    started.mkdir()
    gated = tmp_path / "gated-runner"
    gated.write_text(GATED_RUNNER.format(passed=5, started=started, release=release, native=NATIVE))
    gated.chmod(0o755)
    out = tmp_path / "interrupted.parquet"
    client = study(tmp_path, out, "--workers", "1", "--engine", "native", "--runner", str(gated), wait=False)
    end = time.monotonic() + 120
    while len(os.listdir(started)) <= 5:  # five ran, the sixth is held
        assert client.poll() is None, client.communicate()
        assert time.monotonic() < end, "no run started"
        time.sleep(0.05)
    client.send_signal(signal.SIGINT)
    try:
        _, err = client.communicate(timeout=120)
    finally:
        release.touch()
    assert client.returncode == 130, err
    assert "interrupted; the finished runs are kept" in err
    kept = parts_rows(out)
    assert kept <= 5, err
    done = study(tmp_path, out, "--workers", "2", "--engine", "native")
    assert done.returncode == 0, done.stderr
    assert f"{kept} already in {out}, {RUNS - kept} to run" in done.stderr, done.stderr
    assert f"ran {RUNS - kept} runs" in done.stderr
    whole = study(tmp_path, tmp_path / "whole.parquet", "--workers", "2", "--engine", "native")
    assert whole.returncode == 0, whole.stderr
    assert pq.read_table(out).equals(pq.read_table(tmp_path / "whole.parquet"))
    # and a third time there is nothing left to run
    again = study(tmp_path, out, "--workers", "1", "--engine", "native")
    assert f"{RUNS} already in {out}, 0 to run" in again.stderr, again.stderr


@pytest.mark.parametrize(
    "text, key",
    [
        ('base = "step"\ncontroller = "exponential"\n[axes]\n"tank.T_mx" = [1.0, 2.0]\n', "tank.T_mx"),
        ('base = "step"\ncontroller = "exponential"\n[axes]\n"tank.T_max" = []\n', "axes.tank.T_max"),
        ('base = "step"\ncontroller = "exponential"\n[axes]\n"impedance.inertia_floor" = [0.1, 1.5]\n', "inertia_floor"),
        ('base = "step"\ncontroller = "exponential"\n[axes]\nmodel_error_gain = [0.5, 3.0]\n', "model_error_gain"),
        ('base = "step"\ncontroler = "exponential"\n', "controler"),
    ],
    ids=["unknown key", "empty axis", "scenario range", "FMU range", "unknown flag"],
)
def test_bad_input_is_refused_before_any_run_naming_the_key(tmp_path, text, key):
    out = tmp_path / "bad.parquet"
    done = study(tmp_path, out, "--workers", "1", text=text)
    assert done.returncode == 2, done.stderr
    assert key in done.stderr, done.stderr
    assert "to run" not in done.stderr  # refused before any run
    assert not out.exists() and not os.path.exists(str(out) + ".parts")


def test_the_fmu_engine_gives_the_native_runners_rows(tmp_path):
    text = """
base = "step"
t_end = 50.0
[axes]
controller = ["conventional", "exponential"]
dt = [0.001, 0.01]
"""
    fmu = study(tmp_path, tmp_path / "fmu.parquet", "--workers", "2", text=text)
    native = study(tmp_path, tmp_path / "native.parquet", "--workers", "2", "--engine", "native", text=text)
    assert fmu.returncode == 0 and native.returncode == 0, fmu.stderr + native.stderr
    a, b = rows(tmp_path / "fmu.parquet"), rows(tmp_path / "native.parquet")
    # the rows hold exactly the native summary's keys (the runner's JSON is their source)
    summary = subprocess.run([NATIVE, "simulate", "--controller", "exponential", "--scenario", "step", "--t-end", "0.01", "--json", "/dev/stdout"], capture_output=True, text=True, check=True)
    keys = list(json.loads(summary.stdout))
    assert list(a[0])[-len(keys):] == keys
    assert any(r["diverged"] for r in a), "the conventional controller diverges (Lambda_d crosses 0 at 47 s)"
    for x, y in zip(a, b):
        for k in x:
            if k in ("run_key", "engine", "true_tank_min"):  # the plant FMU has no port work output
                continue
            assert x[k] == y[k], (x["run"], k, x[k], y[k])


def test_a_three_axis_study_runs_the_n3_fmus_as_the_native_runner(tmp_path):
    text = """
base = "random"
t_end = 2.0
dof = 3
[axes]
controller = ["quadratic", "exponential"]
"""
    fmu = study(tmp_path, tmp_path / "fmu3.parquet", "--workers", "1", text=text)
    native = study(tmp_path, tmp_path / "native3.parquet", "--workers", "1", "--engine", "native", text=text)
    assert fmu.returncode == 0 and native.returncode == 0, fmu.stderr + native.stderr
    for x, y in zip(rows(tmp_path / "fmu3.parquet"), rows(tmp_path / "native3.parquet")):
        for k in x:
            if k not in ("run_key", "engine", "true_tank_min"):
                assert x[k] == y[k], (x["run"], k, x[k], y[k])
