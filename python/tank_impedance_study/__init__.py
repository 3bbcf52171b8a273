"""Parameter studies of the tank-impedance controller on Dask.

`tank-impedance plan` (Rust) expands and checks a study file; this package
distributes its runs over a dask.distributed cluster, runs each one as a
co-simulation of the FMUs in fmpy (`engine="fmu"`) or with the native runner
(`engine="native"`), and keeps one Parquet row per run.

* `master`: the FMU master of one run (the native runner's step order).
* `engines`: what a worker does with one run; the FMUs or the runner come
  from the client as bytes.
* `results`: the Parquet file, written as runs finish, and resumed.
* `stability_map`: the PNG over two axes.
* `cli`: the `tank-impedance-study` command.
"""
