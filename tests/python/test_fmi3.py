"""The FMI 3.0 FMUs in fmpy: validation, the same co-simulation as their FMI 2.0
twins and the native runner (bit for bit), arrays, FMU state, and the
capabilities they declare false."""

import glob
import math
import os
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from tank_impedance_study.master import CONTROLLERS, Fmu, Loop, dist_dir, fmu_path

FMI2 = sorted(glob.glob(os.path.join(dist_dir(2), "*.fmu")))
FMI3 = sorted(glob.glob(os.path.join(dist_dir(3), "*.fmu")))
# FMI 2.0 platform folder -> the FMI 3.0 platform tuples of the same libraries
TUPLES = {
    "linux64": ["x86_64-linux"],
    "win64": ["x86_64-windows"],
    "aarch64-linux": ["aarch64-linux"],
    "darwin64": ["x86_64-darwin", "aarch64-darwin"],
    "aarch64-darwin": ["aarch64-darwin"],
}


def test_every_model_has_an_fmi3_twin():
    assert [os.path.basename(f) for f in FMI3] == [os.path.basename(f) for f in FMI2]
    assert len(FMI3) == 13
    for path in FMI3:
        assert read_model_description(path).fmiVersion == "3.0"


@pytest.mark.parametrize("path", FMI3, ids=os.path.basename)
def test_fmpy_validate_finds_no_problems(path):
    assert validate_fmu(path) == []


def folders(path):
    with zipfile.ZipFile(path) as z:
        return {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/")}


@pytest.mark.parametrize("path", FMI3, ids=os.path.basename)
def test_binaries_cover_every_platform_of_the_fmi2_twin(path):
    twin = os.path.join(dist_dir(2), os.path.basename(path))
    expected = {t for f in folders(twin) for t in TUPLES[f]}
    assert folders(path) == expected
    with zipfile.ZipFile(path) as z:
        assert "documentation/index.html" in z.namelist()
        assert "FMI 3.0 Co-Simulation" in z.read("documentation/index.html").decode()


def test_vectors_and_matrices_are_arrays():
    md = read_model_description(fmu_path("TankImpedanceController3", 3))
    by_name = {v.name: v for v in md.modelVariables}
    assert [int(d.start) for d in by_name["x"].dimensions] == [3]
    assert [int(d.start) for d in by_name["K_c"].dimensions] == [3, 3]
    assert by_name["K_c"].declaredType.name == "Stiffness"
    assert by_name["K_c"].declaredType.unit == "N/m"
    assert by_name["time"].causality == "independent"
    assert not any("[" in name for name in by_name)
    # N = 1: scalars, no dimensions
    md1 = read_model_description(fmu_path("TankImpedanceController", 3))
    assert all(not v.dimensions for v in md1.modelVariables)
    enum = {v.name: v for v in md1.modelVariables}["controller"]
    assert enum.type == "Enumeration" and enum.declaredType.name == "ControllerKind"


def exact(a: np.ndarray, b: np.ndarray):
    """Equal to the bit. A column that is all nan in `b` is skipped: the native
    CSV leaves T, x_t, sigma empty for the conventional controller, which has
    no tank (the FMU outputs 0 there)."""
    assert a.shape == b.shape, (a.shape, b.shape)
    tankless = np.all(np.isnan(b), axis=0)
    differ = (a != b) & ~(np.isnan(a) & np.isnan(b)) & ~tankless
    assert not differ.any(), f"{differ.sum()} values differ, first at {np.argwhere(differ)[0]}"


@pytest.mark.parametrize("preset", ["free", "step", "random"])
@pytest.mark.parametrize("controller", ["conventional", "quadratic", "exponential"])
def test_fmi3_cosimulation_equals_the_native_runner_bit_for_bit(native, preset, controller):
    loop = Loop(controller=controller, preset=preset, fmi=3)
    rows = loop.run(100.0)
    loop.free()
    reference = native(controller, preset)
    exact(rows[:, : reference.shape[1]], reference)


@pytest.mark.parametrize("n, preset, t_end", [(1, "step", 100.0), (3, "random", 20.0)])
def test_fmi3_cosimulation_equals_its_fmi2_twin_bit_for_bit(native, n, preset, t_end):
    runs = {}
    for fmi in (2, 3):
        loop = Loop(controller="exponential", preset=preset, n=n, fmi=fmi, name=f"twin-{fmi}")
        runs[fmi] = loop.run(t_end)
        loop.free()
    exact(runs[3], runs[2])
    if n == 3:
        reference = native("exponential", preset, "--dof", "3", "--t-end", str(t_end))
        exact(runs[3][:, : reference.shape[1]], reference)


def test_serialized_fmi3_state_continues_bit_identically():
    loop = Loop(controller="exponential", preset="random", n=3, fmi=3, name="state3")
    for _ in range(500):
        loop.sample()
        loop.step(1e-3)
    saved = {}
    for key, f in (("sc", loop.sc), ("ctrl", loop.ctrl), ("plant", loop.plant)):
        state = f.slave.getFMUState()
        saved[key] = f.slave.serializeFMUState(state)
        f.slave.freeFMUState(state)
    t_saved = loop.time
    ahead = []
    for _ in range(300):
        ahead.append(loop.sample())
        loop.step(1e-3)
    for key, f in (("sc", loop.sc), ("ctrl", loop.ctrl), ("plant", loop.plant)):
        state = f.slave.deserializeFMUState(saved[key])
        f.slave.setFMUState(state)
        f.slave.freeFMUState(state)
    loop.time = t_saved
    again = []
    for _ in range(300):
        again.append(loop.sample())
        loop.step(1e-3)
    loop.free()
    exact(np.array(again), np.array(ahead))


def test_states_do_not_cross_fmi_versions_or_models():
    two = Fmu("TankImpedanceController", "state-fmi2", fmi=2)
    three = Fmu("TankImpedanceController", "state-fmi3", fmi=3)
    plant = Fmu("ImpedancePlant", "state-plant", fmi=3)
    for f in (two, three, plant):
        f.initialize()
    s2 = two.slave.getFMUState()
    blob2 = two.slave.serializeFMUState(s2)
    s3 = three.slave.getFMUState()
    blob3 = three.slave.serializeFMUState(s3)
    three.slave.freeFMUState(s3)
    with pytest.raises(FMICallException):
        three.slave.deserializeFMUState(blob2)  # an FMI 2.0 state
    with pytest.raises(FMICallException):
        plant.slave.deserializeFMUState(blob3)  # another model's state
    for f in (two, three, plant):
        f.slave.freeInstance()


def test_declared_false_capabilities_are_errors_with_a_message():
    messages = []

    def logger(env, status, category, message):
        messages.append(message.decode())

    f = Fmu("TankImpedanceController", "capabilities", fmi=3, logger=logger)
    f.initialize({"controller": CONTROLLERS["exponential"]})
    with pytest.raises(FMICallException):
        f.slave.enterEventMode()
    assert "hasEventMode = false" in messages[-1]
    f.slave.reset()
    with pytest.raises(FMICallException):
        f.slave.enterConfigurationMode()
    assert "no structural parameters" in messages[-1]
    f.slave.freeInstance()


def test_nvalues_must_match_the_arrays():
    f = Fmu("TankImpedanceController", "nvalues", n=3, fmi=3)
    f.initialize()
    (vr,) = f.vrs("x")
    assert f.size[vr] == 3
    with pytest.raises(FMICallException):
        f.slave.getFloat64([vr], nValues=1)
    assert f.slave.getFloat64([0], nValues=1) == [0.0]  # time
    f.slave.freeInstance()


def test_time_is_the_communication_point():
    loop = Loop(controller="exponential", preset="free", fmi=3, name="time")
    for _ in range(10):
        loop.sample()
        loop.step(1e-3)
    assert loop.ctrl.slave.getFloat64([0])[0] == loop.time
    assert math.isclose(loop.time, 0.01)
    loop.free()
