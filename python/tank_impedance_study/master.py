"""The project's one fmpy master: every Python co-simulation of the FMUs (the
study engine, the tests, the examples and the benchmarks) runs through it.

- `Fmu`: one instance of an FMU, FMI 2.0 or 3.0, with variables by name.
- `Loop`: the paper's three FMUs, wired as the experiment wires them, in the
  native runner's order (sim/src/runner.rs): at each communication point the
  controller's inputs are set from the scenario's and the plant's outputs,
  the controller's force is read and set into the plant, and the three FMUs
  step. Time is the running sum of the steps (`step_length`), so a run here
  reproduces `tank-impedance simulate` bit for bit.
- `run`: one run of an `Experiment` (fmus/src/experiment/: components,
  parameters, connections, as data) in the same order, returning the native
  runner's JSON summary: the study's fmu engine.
- `run_like_libcosim`: libcosim's fixed-step algorithm, for comparing with it.
"""

from __future__ import annotations

import functools
import math
import os
import shutil
import weakref
from collections import deque
from ctypes import byref
from dataclasses import dataclass, field

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi1 import printLogMessage
from fmpy.logging import addLoggerProxy

DIVERGENCE_LIMIT = 1000.0  # m, as sim::DIVERGENCE_LIMIT
LOW_TANK = "the tank is below T_min"  # the controller FMU's warning, once per episode
REFERENCE_JUMP = "the reference jumped"  # its info (category logEvents), once per discontinuity

# fmpy formats an FMI 2.0 log message (the text is a vararg behind "%s") in a
# native proxy that has ONE slot for the Python logger, for the whole
# process: every addLoggerProxy call retargets every proxied callback
# struct, fmpy's defaults included. A logger made per run would be freed
# while the slot still points at it, and the next message from any FMU in the
# process would crash it (it did: a test's logger, then another test's
# warning). So there is one logger per process, never freed, that hands each
# message to the list registered for its instance name, and prints the rest
# as fmpy's default logger does.
SINKS: dict[str, list] = {}


def _log(env, instance, status, category, message):
    name = instance.decode(errors="replace") if instance else ""
    sink = SINKS.get(name)
    if sink is None:
        printLogMessage(env, instance, status, category, message)
    else:
        sink.append((status, category.decode(errors="replace"), message.decode(errors="replace")))


CALLBACKS = fmi2CallbackFunctions()
CALLBACKS.logger = fmi2CallbackLoggerTYPE(_log)
CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(byref(CALLBACKS))


def step_count(t_end: float, dt: float) -> int:
    return math.ceil((t_end / dt) * (1.0 - 1e-12))


def step_length(k: int, steps: int, t_end: float, dt: float) -> float:
    if k + 1 < steps:
        return dt
    last = t_end - (steps - 1) * dt
    return dt if abs(last - dt) <= 1e-9 * dt else last


def rust_display(x: float) -> str:
    """A float as Rust's `{}` prints it (shortest round trip, never exponential)."""
    return np.format_float_positional(x, trim="-")


def rust_exp4(x: float) -> str:
    """A float as Rust's `{:.4e}` prints it (`1.2345e3`)."""
    mantissa, exponent = f"{x:.4e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def dist_dir(fmi: int = 2) -> str:
    """Where the FMUs are: $FMU_DIR, else the repository's dist/ (this package
    is installed from the repository's python/ folder); dist/fmi3/ for FMI 3.0."""
    root = os.environ.get("FMU_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "dist"))
    return root if fmi == 2 else os.path.join(root, "fmi3")


def fmu_path(ident: str, fmi: int = 2) -> str:
    return os.path.join(dist_dir(fmi), f"{ident}.fmu")


def enumeration_codes(model: str, type_name: str) -> dict:
    """{item name: code} of an enumeration type, from the FMU's XML: the codes
    are declared once, in the Rust `Choice`s, and reach Python only this way."""
    md = read_model_description(os.path.join(dist_dir(), f"{model}.fmu"))
    (t,) = [t for t in md.typeDefinitions if t.name == type_name]
    return {item.name: int(item.value) for item in t.items}


@functools.lru_cache(maxsize=None)
def _codes(name: str) -> dict:
    if name == "CONTROLLERS":
        return enumeration_codes("TankImpedanceController", "ControllerKind")
    if name == "UPDATES":
        return enumeration_codes("TankImpedanceController", "TankUpdate")
    if name == "FORCES":
        return enumeration_codes("ImpedanceScenario", "ForceKind")
    forces = _codes("FORCES")
    # the scenario FMU starts at the `step` preset; these change it into the others
    return {
        "free": {"force.kind": forces["none"], "force.magnitude": 0.0, "force.time": 0.0},
        "step": {"force.kind": forces["step"], "force.magnitude": 5.0, "force.time": 20.0},
        "random": {"force.kind": forces["random"], "force.magnitude": 5.0, "force.time": 0.0},
    }


def __getattr__(name: str):
    """CONTROLLERS, UPDATES, FORCES ({name: code}) and PRESETS (the scenario
    FMU's start values of each preset), read from the FMUs in dist_dir() when
    first used, so that importing this module needs no FMUs."""
    if name in ("CONTROLLERS", "UPDATES", "FORCES", "PRESETS"):
        return _codes(name)
    raise AttributeError(name)


COLUMNS = ["time", "x", "v", "x_d", "v_d", "e", "F_tau", "F_ext", "T", "x_t", "sigma", "valve"]


class Fmu:
    """One instance of an FMU, FMI 2.0 or 3.0, with variables by name.

    In FMI 2.0 an N-vector `x` is N scalars `x[1]`..`x[N]`; in FMI 3.0 it is
    one array variable `x` with N values. `vrs`, `get` and `set` hide that:
    both give and take the same flat lists of values.
    """

    def __init__(
        self,
        model: str,
        instance: str,
        n: int = 1,
        logger=None,
        fmi: int = 2,
        logging_on: bool = False,
        path: str | None = None,
        unzipped: str | None = None,
        messages: list | None = None,
        validate: bool = True,
    ):
        """`model`'s FMU from dist_dir() (its N = n variant), or the FMU at
        `path` (already extracted into `unzipped`, if given). With `messages`,
        the instance's log goes into that list as (status, category, text)
        (FMI 2.0; see SINKS)."""
        self.n = n
        self.fmi = fmi
        self.instance = instance
        self.messages = messages
        if path is None:
            path = fmu_path(model if n == 1 else f"{model}{n}", fmi)
        self.md = read_model_description(path, validate=validate)
        self.unzipped = unzipped or extract(path)
        if unzipped is None:
            # our own copy of the FMU's files: removed when the instance goes
            # (or at exit), not left in the temporary directory
            weakref.finalize(self, shutil.rmtree, self.unzipped, True)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self._elements: dict[str, list[str]] = {}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        # values per value reference (FMI 3.0 arrays hold several)
        self.size = {
            v.valueReference: math.prod(int(d.start) for d in getattr(v, "dimensions", []) or [])
            for v in self.md.modelVariables
        }
        slave = FMU2Slave if fmi == 2 else FMU3Slave
        self.slave = slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance,
        )
        if messages is not None:
            SINKS[instance] = messages
            logger = CALLBACKS
        if fmi == 2:
            self.slave.instantiate(loggingOn=logging_on, callbacks=logger)
        else:
            self.slave.instantiate(loggingOn=logging_on, logMessage=logger)

    def names(self, base: str) -> list[str]:
        """`base` itself (a scalar, or an FMI 3.0 array), else its elements
        `base[i]` / `base[i,j]` in the XML's (row-major) order, whatever their
        number (PandaJoints has 7- and 3-vectors)."""
        if base in self.vr:
            return [base]
        if base not in self._elements:
            self._elements[base] = [n for n in self.vr if n.startswith(base + "[")]
        return self._elements[base]

    def vrs(self, *bases: str) -> list[int]:
        return [self.vr[name] for b in bases for name in self.names(b)]

    def get(self, vrs: list[int]) -> list[float]:
        """The Real / Float64 values behind `vrs`, flattened."""
        if self.fmi == 2:
            return self.slave.getReal(vrs)
        return self.slave.getFloat64(vrs, nValues=sum(self.size[v] for v in vrs))

    def set(self, vrs: list[int], values: list[float]):
        if self.fmi == 2:
            self.slave.setReal(vrs, values)
        else:
            self.slave.setFloat64(vrs, values)

    def set_start(self, values: dict):
        for name, value in values.items():
            vr = [self.vr[name]]
            kind = self.types[name]
            if self.fmi == 2 and kind in ("Integer", "Enumeration"):
                self.slave.setInteger(vr, [int(value)])
            elif kind == "Enumeration":
                self.slave.setInt64(vr, [int(value)])
            elif kind == "Int32":
                self.slave.setInt32(vr, [int(value)])
            else:
                self.set(vr, list(value) if isinstance(value, (list, tuple)) else [float(value)])

    def initialize(self, values: dict | None = None):
        if self.fmi == 2:
            self.slave.setupExperiment(startTime=0.0)
            if values:
                self.set_start(values)
            self.slave.enterInitializationMode()
        else:
            if values:
                self.set_start(values)
            self.slave.enterInitializationMode(startTime=0.0)
        self.slave.exitInitializationMode()

    def free(self):
        try:
            self.slave.terminate()
            self.slave.freeInstance()
        finally:
            if self.messages is not None:
                SINKS.pop(self.instance, None)


@dataclass
class Loop:
    """The three FMUs wired as in the paper's experiments."""

    controller: str = "exponential"
    preset: str = "step"
    n: int = 1
    dt: float = 1e-3
    controller_params: dict = field(default_factory=dict)
    scenario_params: dict = field(default_factory=dict)
    name: str = ""
    fmi: int = 2

    def __post_init__(self):
        tag = self.name or f"{self.preset}-{self.controller}"
        self.sc = Fmu("ImpedanceScenario", f"scenario-{tag}", self.n, fmi=self.fmi)
        self.ctrl = Fmu("TankImpedanceController", f"controller-{tag}", self.n, fmi=self.fmi)
        self.plant = Fmu("ImpedancePlant", f"plant-{tag}", self.n, fmi=self.fmi)
        self.sc.initialize({**_codes("PRESETS")[self.preset], **self.scenario_params})
        self.ctrl.initialize(
            {"controller": _codes("CONTROLLERS")[self.controller], "step_size_hint": self.dt, **self.controller_params}
        )
        self.plant.initialize()
        sc, c, p = self.sc, self.ctrl, self.plant
        self.sc_out = sc.vrs("x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext")
        self.c_in = c.vrs("x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext")
        self.p_out = p.vrs("x", "v")
        self.c_state_in = c.vrs("x", "v")
        self.c_out = c.vrs("F_tau", "e", "T", "x_t", "sigma", "valve", "passivity_margin")
        self.p_in = p.vrs("F_tau", "F_ext")
        self.time = 0.0

    def sample(self):
        """Exchange values at the current communication point; returns one row."""
        n = self.n
        s = self.sc.get(self.sc_out)
        xv = self.plant.get(self.p_out)
        self.ctrl.set(self.c_in + self.c_state_in, s + xv)
        out = self.ctrl.get(self.c_out)
        f_tau, f_ext = out[:n], s[-n:]
        self.plant.set(self.p_in, f_tau + f_ext)
        x, v = xv[:n], xv[n:]
        x_d, v_d = s[:n], s[n : 2 * n]
        e = out[n : 2 * n]
        tank, x_t, sigma, valve, margin = out[2 * n :]
        return [self.time, *x, *v, *x_d, *v_d, *e, *f_tau, *f_ext, tank, x_t, sigma, valve, margin]

    def step(self, h: float):
        for f in (self.sc, self.ctrl, self.plant):
            f.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def run(self, t_end: float) -> np.ndarray:
        """Rows as the native CSV has them (plus passivity_margin), stopping on divergence."""
        steps = step_count(t_end, self.dt)
        rows = []
        n = self.n
        for k in range(steps + 1):
            row = self.sample()
            rows.append(row)
            e = row[1 + 4 * n : 1 + 5 * n]
            if not all(math.isfinite(v) for v in row) or max(abs(v) for v in e) > DIVERGENCE_LIMIT:
                break
            if k == steps:
                break
            self.step(step_length(k, steps, t_end, self.dt))
        return np.array(rows)

    def free(self):
        for f in (self.sc, self.ctrl, self.plant):
            f.free()


def run_like_libcosim(f: dict, wires: list, record: list, steps: int, dt: float) -> np.ndarray:
    """libcosim's fixed-step algorithm in fmpy, on instances `f` ({name: Fmu},
    after setupExperiment and their start values): outputs are transferred to
    inputs during initialization and after every step (all FMUs step first,
    then all transfers happen), with libcosim's time in integer nanoseconds.
    Frees the instances; returns the `record`ed (name, variable) per step."""

    def transfer():
        values = [f[a].slave.getReal([f[a].vr[va]])[0] for a, va, _, _ in wires]
        for (_, _, b, vb), v in zip(wires, values):
            f[b].slave.setReal([f[b].vr[vb]], [v])

    for m in f.values():
        m.slave.enterInitializationMode()
    for _ in range(3):  # until the initial values have propagated through the loop
        transfer()
    for m in f.values():
        m.slave.exitInitializationMode()
    rows, t = [], 0.0
    step_ns = int(round(dt * 1e9))
    for k in range(steps):
        # a time is a count of nanoseconds over 1e9, a step the difference of two such times
        t_next = (k + 1) * step_ns / 1e9
        for m in f.values():
            m.slave.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        t = t_next
        rows.append([f[m].slave.getReal([f[m].vr[n]])[0] for m, n in record])
        transfer()
    for m in f.values():
        m.free()
    return np.array(rows)


def _component(spec: dict, n: int, path: str, unzipped: str, tag: str, messages: list) -> Fmu:
    """One component of an experiment with `n` axes, its parameters set, initialized."""
    name = spec["name"]
    # logging on for the controller's info on reference jumps (logEvents)
    c = Fmu(
        name,
        f"{name}-{tag}-{id(messages):x}",
        n,
        path=path,
        unzipped=unzipped,
        messages=messages,
        logging_on=True,
        validate=False,
    )
    values = {}
    for p in spec["parameters"]:
        values[p["name"]] = float(p["value"]["real"]) if "real" in p["value"] else int(p["value"]["integer"])
    c.initialize(values)
    return c


def _free_all(comps: dict):
    """Frees every instance; one that fails to free does not keep the others."""
    for c in comps.values():
        try:
            c.free()
        except Exception:
            pass


# The pose controller's outputs a pose run records, and the columns of the
# native runner's pose CSV (`tank-impedance pose`) that hold the same values.
POSE_RECORD = [("controller", v) for v in ("tau", "xi", "T", "valve", "passivity_margin")]
POSE_COLUMNS = [f"tau[{i}]" for i in range(1, 8)] + [f"xi[{i}]" for i in range(1, 7)] + ["T", "valve", "passivity_margin"]


def native_pose_rows(path) -> np.ndarray:
    """A native pose run's CSV, its POSE_COLUMNS at every sample: what
    `run_in_order` with POSE_RECORD gives, bit for bit."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    return data[:, [names.index(c) for c in POSE_COLUMNS]]


def _feeds(experiment: dict, comps: dict, dests) -> dict:
    """Each destination's inputs, grouped by source: {destination:
    [(source Fmu, source vrs, destination vrs)]}."""
    feeds = {}
    for dest in dests:
        by_source: dict[str, tuple[list[int], list[int]]] = {}
        for w in experiment["connections"]:
            (a, va), (b, vb) = w["from"], w["to"]
            if b == dest:
                src, dst = by_source.setdefault(a, ([], []))
                src.append(comps[a].vr[va])
                dst.append(comps[b].vr[vb])
        feeds[dest] = [(comps[a], src, dst) for a, (src, dst) in by_source.items()]
    return feeds


def run_in_order(experiment: dict, fmus: dict[str, tuple[str, str]], record: list[tuple[str, str]], tag: str = "run") -> np.ndarray:
    """Runs `experiment` with `fmus` as the native runner orders a sample:
    each component's inputs are set from their sources' current outputs, in
    the components' order (a pose experiment's scenario reads the arm's
    contact force, then the controller reads both, then the arm the
    controller's torque), then every FMU steps. Returns the `record`ed
    (component, variable) values of every sample, each variable's entries
    in the XML's order; it stops (with the rows so far) where an FMU refuses."""
    dt, t_end = experiment["dt"], experiment["t_end"]
    messages: list[tuple] = []
    comps = {}
    try:
        for spec in experiment["components"]:
            path, unzipped = fmus[spec["model_identifier"]]
            comps[spec["name"]] = _component(spec, 1, path, unzipped, tag, messages)
        order = [spec["name"] for spec in experiment["components"]]
        feeds = _feeds(experiment, comps, order)
        recorded = [(comps[c], comps[c].vrs(v)) for c, v in record]
        steps = step_count(t_end, dt)
        rows, t = [], 0.0
        for k in range(steps + 1):
            for dest in order:
                for source, src_vrs, dst_vrs in feeds[dest]:
                    comps[dest].slave.setReal(dst_vrs, source.slave.getReal(src_vrs))
            rows.append([x for c, vrs in recorded for x in c.slave.getReal(vrs)])
            if k == steps:
                break
            h = step_length(k, steps, t_end, dt)
            for name in order:
                comps[name].slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        return np.array(rows)
    finally:
        _free_all(comps)


def run(
    experiment: dict,
    fmus: dict[str, tuple[str, str]],
    controller: str,
    scenario: str,
    tag: str = "run",
    master: str = "native",
    actuation_delay: int = 0,
) -> dict:
    """Runs `experiment` with `fmus` ({model identifier: (fmu path, unzipped
    dir)}) and returns the native runner's JSON summary keys. `true_tank_min`
    needs the plant's own port work, which the plant FMU does not output: it
    is None here (the native engine has it).

    `master`: "native" sets the controller's inputs, reads its outputs, then
    sets the plant's and steps every FMU (the native runner's order, bit for
    bit); "jacobi" reads every output after a step, then sets every input
    and steps (fmpy's SSP loop, libcosim: the plant holds F_tau a step late,
    which the controller detects). `actuation_delay`: the plant holds each
    F_tau that many more samples late (0 before the first arrives), and the
    controller is told so by its parameter `actuation_delay`
    (`tank-impedance simulate --master jacobi --actuation-delay D`)."""
    n, dt, t_end = experiment["dof"], experiment["dt"], experiment["t_end"]
    messages: list[tuple] = []
    comps = {}
    jacobi = master == "jacobi"
    if master not in ("native", "jacobi"):
        raise ValueError(f"master must be native or jacobi, not {master!r}")
    try:
        for spec in experiment["components"]:
            path, unzipped = fmus[spec["model_identifier"]]
            if actuation_delay and spec["name"] == "controller":
                spec = {**spec, "parameters": [*spec["parameters"], {"name": "actuation_delay", "value": {"integer": actuation_delay}}]}
            comps[spec["name"]] = _component(spec, n, path, unzipped, tag, messages)
        sc, ctrl, plant = comps["scenario"], comps["controller"], comps["plant"]
        feeds = _feeds(experiment, comps, ("controller", "plant"))
        e_vr = ctrl.vrs("e")
        f_vr = ctrl.vrs("F_tau")
        mon_vr = ctrl.vrs("T", "passivity_margin", "model_error_energy", "reference_energy")
        # the plant's outputs the controller takes as x and v (the point
        # mass's x, v; an arm's q, dq or p, dp)
        xv_vr = [
            comps[w["from"][0]].vr[w["from"][1]]
            for base in ("x", "v")
            for w in experiment["connections"]
            if w["to"][0] == "controller" and w["to"][1].split("[", 1)[0] == base
        ]
        has_tank = controller != "conventional"
        summary = {
            "controller": controller,
            "scenario": scenario,
            "dt": dt,
            "t_end": t_end,
            "diverged": False,
            "t_diverged": None,
            "rms_error": 0.0,
            "max_abs_error": 0.0,
            "tank_energy_min": None,
            "tank_energy_max": None,
            "tank_energy_final": None,
            "passivity_margin_min": math.inf,
            "reason": None,
            "model_error_energy": None,
            "tank_low_episodes": 0 if has_tank else None,
            "true_tank_min": None,
            "reference_energy": 0.0,
            "reference_jumps": 0,
        }
        steps = step_count(t_end, dt)
        t, sum_sq, samples = 0.0, 0.0, 0
        # the controller's forces on their way to the plant
        in_flight = deque()

        def late(source, values):
            if source is not ctrl or not actuation_delay:
                return values
            in_flight.append(values)
            return in_flight.popleft() if len(in_flight) > actuation_delay else [0.0] * len(values)

        for k in range(steps + 1):
            try:
                if jacobi:
                    # every output as the last step left it, then every input
                    out = ctrl.slave.getReal(e_vr + f_vr + mon_vr)
                    xv = plant.slave.getReal(xv_vr)
                    passed = {
                        dest: [(src_vrs, dst_vrs, late(source, source.slave.getReal(src_vrs))) for source, src_vrs, dst_vrs in feeds[dest]]
                        for dest in ("controller", "plant")
                    }
                    for dest, wires in passed.items():
                        for _, dst_vrs, values in wires:
                            comps[dest].slave.setReal(dst_vrs, values)
                else:
                    for dest in ("controller", "plant"):
                        target = comps[dest]
                        for source, src_vrs, dst_vrs in feeds[dest]:
                            target.slave.setReal(dst_vrs, late(source, source.slave.getReal(src_vrs)))
                        if dest == "controller":
                            out = ctrl.slave.getReal(e_vr + f_vr + mon_vr)
                    xv = plant.slave.getReal(xv_vr)
            except Exception as err:  # the FMU refused: as the runner's controller error
                summary.update(diverged=True, t_diverged=t, reason=f"the FMU failed at t = {rust_display(t)} s: {err}")
                break
            e, f_tau = out[:n], out[n : 2 * n]
            tank, margin, error_energy, reference_energy = out[2 * n :]
            summary["reference_energy"] = reference_energy
            samples += 1
            sum_sq += sum(x * x for x in e)
            amax = max(abs(x) for x in e)
            summary["max_abs_error"] = max(summary["max_abs_error"], amax)
            summary["passivity_margin_min"] = min(summary["passivity_margin_min"], margin)
            if has_tank:
                lo, hi = summary["tank_energy_min"], summary["tank_energy_max"]
                summary["tank_energy_min"] = tank if lo is None else min(lo, tank)
                summary["tank_energy_max"] = tank if hi is None else max(hi, tank)
                summary["tank_energy_final"] = tank
                summary["model_error_energy"] = error_energy
            finite = all(math.isfinite(x) for x in [*e, *f_tau, *xv, margin]) and (not has_tank or math.isfinite(tank))
            if not finite or amax > DIVERGENCE_LIMIT:
                summary.update(diverged=True, t_diverged=t)
                summary["reason"] = (
                    f"|e| = {rust_exp4(amax)} m exceeds {rust_display(DIVERGENCE_LIMIT)} m at t = {rust_display(t)} s"
                    if finite
                    else f"a state or output became non-finite at t = {rust_display(t)} s"
                )
                break
            if k == steps:
                break
            h = step_length(k, steps, t_end, dt)
            try:
                for c in (sc, ctrl, plant):
                    c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except Exception as err:
                summary.update(diverged=True, t_diverged=t, reason=f"the FMU failed at t = {rust_display(t)} s: {err}")
                break
            t += h
        summary["rms_error"] = math.sqrt(sum_sq / max(samples, 1))
        if not math.isfinite(summary["passivity_margin_min"]):
            summary["passivity_margin_min"] = 0.0
        if has_tank:
            summary["tank_low_episodes"] = sum(1 for st, _, text in messages if st == 1 and LOW_TANK in text)
        summary["reference_jumps"] = sum(1 for st, _, text in messages if st == 0 and REFERENCE_JUMP in text)
        return summary
    finally:
        _free_all(comps)
