"""An SSP 1.0 package of ours, read with ElementTree (not fmpy.ssp): its
components, wires, default experiment and parameter sets, and each set as
the `Experiment` that `master.run` runs in the native runner's order.

    package = Package("dist/PandaJointExperiment.ssp")
    summary = master.run(package.experiment("inputs"), package.fmus(), "exponential", "panda-joints")
"""

from __future__ import annotations

import os
import shutil
import tempfile
import weakref
import xml.etree.ElementTree as ET
import zipfile

from fmpy import extract

from .master import Fmu

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


class Package:
    def __init__(self, path: str):
        self.path = path
        self.dir = tempfile.mkdtemp()
        # the package and its FMUs' files, removed with the package (or at exit)
        weakref.finalize(self, shutil.rmtree, self.dir, True)
        zipfile.ZipFile(path).extractall(self.dir)
        root = ET.parse(os.path.join(self.dir, "SystemStructure.ssd")).getroot()
        self.components = []  # (name, FMU path, [(connector, kind)])
        for c in root.find("ssd:System/ssd:Elements", NS):
            connectors = [(k.get("name"), k.get("kind")) for k in c.find("ssd:Connectors", NS)]
            self.components.append((c.get("name"), os.path.join(self.dir, c.get("source")), connectors))
        self.wires = [
            (w.get("startElement"), w.get("startConnector"), w.get("endElement"), w.get("endConnector"))
            for w in root.find("ssd:System/ssd:Connections", NS)
        ]
        experiment = root.find("ssd:DefaultExperiment", NS)
        self.stop = float(experiment.get("stopTime"))
        self.step = float(experiment.find(".//osp:FixedStepAlgorithm", NS).get("baseStepSize"))
        self.sets = sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(self.dir, "resources")) if f.endswith(".ssv"))

    def parameters(self, name: str) -> dict:
        """{component: {variable: value}} of resources/<name>.ssv."""
        root = ET.parse(os.path.join(self.dir, "resources", f"{name}.ssv")).getroot()
        out = {}
        for p in root.find("ssv:Parameters", NS):
            component, variable = p.get("name").split(".", 1)
            real, integer = p.find("ssv:Real", NS), p.find("ssv:Integer", NS)
            out.setdefault(component, {})[variable] = float(real.get("value")) if real is not None else int(integer.get("value"))
        return out

    def instances(self, name: str, tag: str) -> dict:
        """{component: Fmu} after setupExperiment, with set `name`'s values."""
        params = self.parameters(name)
        made = {}
        for component, path, _ in self.components:
            ident = os.path.splitext(os.path.basename(path))[0]
            f = Fmu(ident, f"{tag}-{component}")
            made[component] = f
            f.slave.setupExperiment(startTime=0.0)
            f.set_start(params.get(component, {}))
        return made

    def fmus(self) -> dict:
        """{model identifier: (FMU path, unzipped dir)} for `master.run`."""
        out = {}
        for _, path, _ in self.components:
            ident = os.path.splitext(os.path.basename(path))[0]
            out[ident] = (path, extract(path, unzipdir=tempfile.mkdtemp(dir=self.dir)))
        return out

    def experiment(self, name: str, t_end: float | None = None) -> dict:
        """Set `name` as an `Experiment` (fmus/src/experiment): components
        with their parameters, the wires, the step and the stop time."""
        params = self.parameters(name)
        components = []
        for component, path, _ in self.components:
            values = params.get(component, {})
            components.append(
                {
                    "name": component,
                    "model_identifier": os.path.splitext(os.path.basename(path))[0],
                    "parameters": [
                        {"name": k, "value": {"real": v} if isinstance(v, float) else {"integer": v}} for k, v in values.items()
                    ],
                }
            )
        dof = sum(1 for _, _, b, vb in self.wires if b == "controller" and vb.split("[", 1)[0] == "x")
        return {
            "t_end": self.stop if t_end is None else t_end,
            "dt": self.step,
            "dof": dof,
            "components": components,
            "connections": [{"from": [a, va], "to": [b, vb]} for a, va, b, vb in self.wires],
        }


def libcosim_run(package: Package, parameters: dict | None, record: list, t_end: float, dt: float):
    """Runs `package` in OSP libcosim (`CosimExecution.from_ssp_file`) with
    `parameters` ({component: {variable: value}}, e.g. a set's) as initial
    values: libcosim does not apply the SSD's system-level parameter binding,
    so without them the FMUs run at their start values. Returns the
    `record`ed (component, variable) after each step, until t_end or the
    step that failed."""
    import numpy as np
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(package.path, step_size=int(round(dt * 1e9)))
    index = {name: ex.slave_index_from_instance_name(name) for name, _, _ in package.components}
    vrs = {}
    for name, path, _ in package.components:
        vrs[name] = {v.name: (v.valueReference, v.type) for v in read_model_description(path).modelVariables}
    for component, values in (parameters or {}).items():
        for variable, value in values.items():
            vr, kind = vrs[component][variable]
            if kind == "Real":
                assert ex.real_initial_value(index[component], vr, float(value))
            else:
                assert ex.integer_initial_value(index[component], vr, int(value))
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    rows = []
    for _ in range(int(round(t_end / dt))):
        if not ex.step():
            break
        rows.append([obs.last_real_values(index[m], [vrs[m][n][0]])[0] for m, n in record])
    return np.array(rows)
