"""An SSP 1.0 package of ours, read with ElementTree (not fmpy.ssp): its
components, wires, default experiment and parameter sets, and each set as
the `Experiment` that `master.run` runs in the native runner's order.

    package = Package("dist/PandaJointExperiment.ssp")
    summary = master.run(package.experiment("inputs"), package.fmus(), "exponential", "panda-joints")
"""

from __future__ import annotations

import os
import tempfile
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
            out[ident] = (path, extract(path))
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
