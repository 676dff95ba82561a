"""ElectricShip-fmi3.fmu (FMI 3.0 Co-Simulation, the same binary as ElectricShip.fmu) through fmpy:
its modelDescription.xml against the standard's XSD (v3.0.2, tests/data/fmi3-schema) and fmpy's
validation; the paper's maneuver equal to the FMI 2.0 FMU's bit for bit at every communication
point; the FMU state saved, restored, serialized and deserialized (also into another instance, and
from the FMI 2.0 FMU); bad calls refused with fmi3Error and a logged reason; a failed step undone
(fmi3Discard)."""
from __future__ import annotations

import ctypes
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave, fmi3Boolean
from fmpy.validation import validate_fmu
from lxml import etree

from conftest import DISCARD, ERROR, OK, WARNING, status_of

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "tests" / "data" / "fmi3-schema" / "fmi3ModelDescription.xsd"
TABLE = ROOT / "scripts" / "paper-maneuver.csv"
K_TR = 0.15  # the main job's thruster share (scripts/run-maneuver)


@pytest.fixture(scope="module")
def fmu3_path(fmu_path) -> Path:
    """ElectricShip-fmi3.fmu beside the FMI 2.0 FMU (scripts/build-fmu writes both)."""
    path = fmu_path.parent / "ElectricShip-fmi3.fmu"
    assert path.is_file(), f"{path} missing: scripts/build-fmu writes it beside {fmu_path.name}"
    return path


@pytest.fixture(scope="module")
def md3(fmu3_path):
    return read_model_description(str(fmu3_path))


@pytest.fixture(scope="module")
def unzip3(fmu3_path, tmp_path_factory) -> str:
    return str(extract(str(fmu3_path), tmp_path_factory.mktemp("ElectricShip-fmi3")))


class Log:
    """The fmi3LogMessageCallback of an instance: records (status, category, message)."""

    def __init__(self):
        self.records = []

    def __call__(self, env, status, category, message):
        self.records.append((status, category.decode(), message.decode("utf-8", "replace")))

    def messages(self, status):
        return [m for s, _, m in self.records if s == status]


class Sim3:
    """One FMU3Slave with access by name."""

    def __init__(self, md3, unzip3, name="es3", event_mode=False):
        self.vrs = {v.name: v.valueReference for v in md3.modelVariables}
        self.log = Log()
        self.slave = FMU3Slave(guid=md3.guid, unzipDirectory=unzip3,
                               modelIdentifier=md3.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(eventModeUsed=event_mode, logMessage=self.log)

    def get(self, name):
        return self.slave.getFloat64([self.vrs[name]])[0]

    def set(self, name, value):
        self.slave.setFloat64([self.vrs[name]], [value])

    def start(self, t0=0.0, k_tr=K_TR):
        self.set("plant.K_TR", k_tr)
        self.slave.enterInitializationMode(startTime=t0)
        self.slave.exitInitializationMode()

    def free(self):
        self.slave.freeInstance()


@pytest.fixture
def new_sim3(md3, unzip3):
    made = []

    def make(**kw):
        s = Sim3(md3, unzip3, **kw)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


# ----------------------------------------------------------------------------------------------
# The model description and the binary


def test_model_description_is_valid_fmi3_xsd_and_fmpy_validation_is_clean(fmu3_path, md3, md):
    with zipfile.ZipFile(fmu3_path) as z:
        xml = z.read("modelDescription.xml")
    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    doc = etree.fromstring(xml)
    assert schema.validate(doc), schema.error_log
    assert doc.get("fmiVersion") == "3.0"
    assert validate_fmu(str(fmu3_path)) == []
    # one table: the FMI 2.0 FMU's variables, each under its own name and value reference, plus time
    two = {v.name: (v.valueReference, v.causality, v.variability) for v in md.modelVariables}
    three = {v.name: (v.valueReference, v.causality, v.variability) for v in md3.modelVariables}
    assert three.pop("time") == (0, "independent", "continuous")
    assert three == two
    assert md3.guid == md.guid, "instantiationToken = the FMI 2.0 GUID"


def test_both_fmus_carry_the_same_binary(fmu_path, fmu3_path):
    with zipfile.ZipFile(fmu_path) as z2, zipfile.ZipFile(fmu3_path) as z3:
        assert z3.namelist()[:2] == ["modelDescription.xml", "binaries/x86_64-linux/ElectricShip.so"]
        assert z2.read("binaries/linux64/ElectricShip.so") == z3.read("binaries/x86_64-linux/ElectricShip.so")


# ----------------------------------------------------------------------------------------------
# The paper's maneuver: FMI 3.0 = FMI 2.0, bit for bit


def bits(column: np.ndarray) -> np.ndarray:
    """The column as raw bits (so that -0.0 != 0.0 and NaN == NaN of the same payload)."""
    return column.astype(np.float64).view(np.uint64) if column.dtype.kind == "f" else column


def test_paper_maneuver_equals_the_fmi2_fmu_bit_for_bit(fmu_path, fmu3_path, md):
    table = np.genfromtxt(TABLE, delimiter=",", names=True, deletechars="")
    stop = float(table["time"][-1])
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    runs = [simulate_fmu(str(path), start_time=0.0, stop_time=stop, step_size=0.1, output_interval=0.1,
                         start_values={"plant.K_TR": K_TR}, input=table, output=outputs, validate=False)
            for path in (fmu_path, fmu3_path)]
    two, three = runs
    assert len(two) == len(three) > 3800
    assert np.array_equal(bits(two["time"]), bits(three["time"]))
    differ = [n for n in outputs if not np.array_equal(bits(two[n]), bits(three[n]))]
    assert differ == [], f"{len(differ)} of {len(outputs)} outputs differ, e.g. {differ[:5]}"
    # ... and it is the maneuver, not a rest: the bow thruster turned the ship to starboard
    assert three["ship.psi"][-1] > 1.0 and three["ship.y"][-1] > 0.0
    assert 45.0 < three["quality.f_min"][-1] < 50.0


# ----------------------------------------------------------------------------------------------
# The FMU state


def run_steps(sim, t, n, h=0.1, names=("ship.x", "ship.psi", "genset[1].P", "bowThruster.omega_pu")):
    """n steps of h from t; returns (t, the named outputs after each step as one list)."""
    out = []
    for _ in range(n):
        _, terminate, early, t_last = sim.slave.doStep(t, h)
        assert not terminate and not early
        t = t_last
        out += [sim.get(x) for x in names]
    return t, out


def test_state_saved_restored_serialized_and_deserialized_continues_bit_for_bit(new_sim3, fmu_path, md, unzip_dir):
    a = new_sim3(name="a")
    a.start()
    a.slave.setFloat64([a.vrs["bowThruster.gamma_set"], a.vrs["bowThruster.pitch_set"]], [1.0, 1.0])
    t, _ = run_steps(a, 0.0, 50)
    assert t == 5.0 and a.get("time") == 5.0
    state = a.slave.getFMUState()
    blob = a.slave.serializeFMUState(state)
    t1, first = run_steps(a, t, 30)
    # restored in the same instance
    a.slave.setFMUState(state)
    assert a.get("time") == 5.0
    assert run_steps(a, t, 30) == (t1, first)
    a.slave.freeFMUState(state)
    # deserialized in another instance (a fresh one: its own parameters are the blob's)
    b = new_sim3(name="b")
    restored = b.slave.deserializeFMUState(blob)
    b.slave.setFMUState(restored)
    assert b.get("plant.K_TR") == K_TR
    assert run_steps(b, t, 30) == (t1, first)
    # a changed byte is refused (the checksum), the instance unharmed by a retry from its state
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0x10
    assert status_of(b.slave.deserializeFMUState, bytes(bad)) == ERROR
    assert any("serialized state refused" in m for m in b.log.messages(ERROR)), b.log.records
    # the FMI 2.0 FMU's serialized state is the same format: it continues here identically
    from fmpy.fmi2 import FMU2Slave
    two = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir, modelIdentifier="ElectricShip", instanceName="two")
    two.instantiate()
    two.setReal([a.vrs["plant.K_TR"]], [K_TR])
    two.setupExperiment(startTime=0.0)
    two.enterInitializationMode()
    two.exitInitializationMode()
    two.setReal([a.vrs["bowThruster.gamma_set"], a.vrs["bowThruster.pitch_set"]], [1.0, 1.0])
    for k in range(50):
        two.doStep(k * 0.1, 0.1)
    blob2 = two.serializeFMUstate(two.getFMUstate())
    two.terminate()
    two.freeInstance()
    c = new_sim3(name="c")
    c.slave.setFMUState(c.slave.deserializeFMUState(blob2))
    assert run_steps(c, t, 30) == (t1, first)


def test_a_failed_step_is_discarded_and_undone(new_sim3):
    s = new_sim3()
    s.start()
    s.slave.setInt32([s.vrs["solver.max_steps"]], [3])  # tunable: a bound no 10 s step meets
    x0, t0 = s.get("ship.x"), s.get("time")
    assert status_of(s.slave.doStep, 0.0, 10.0) == DISCARD
    assert any("solver.max_steps = 3" in m and "the step is undone" in m for m in s.log.messages(DISCARD)), s.log.records
    assert (s.get("time"), s.get("ship.x")) == (t0, x0), "fmi3Discard: the state before the call"
    s.slave.setInt32([s.vrs["solver.max_steps"]], [100000])
    assert s.slave.doStep(0.0, 10.0)[3] == 10.0  # Step Mode: the host retries from the same point


# ----------------------------------------------------------------------------------------------
# Bad calls


def refused(sim, call, *args, message):
    """`call(*args)` returns fmi3Error and logs `message`; the instance is reset to go on."""
    assert status_of(call, *args) == ERROR
    assert any(message in m for m in sim.log.messages(ERROR)), (message, sim.log.records[-3:])


def test_unknown_value_references_nan_and_wrong_counts_are_refused(new_sim3):
    s = new_sim3()
    s.start()
    alpha = s.vrs["propulsion[1].alpha_set"]
    s.set("propulsion[1].alpha_set", 0.3)
    state = s.slave.getFMUState()
    refused(s, s.slave.getFloat64, [999999], message="fmi3GetFloat64: unknown value reference 999999")
    s.slave.setFMUState(state)
    refused(s, s.slave.setFloat64, [alpha, s.vrs["propulsion[2].alpha_set"]], [0.5, math.nan],
            message="propulsion[2].alpha_set = NaN: not a finite number")
    assert s.get("propulsion[1].alpha_set") == 0.3, "a refused batch changes nothing (read in the error state)"
    s.slave.setFMUState(state)
    refused(s, s.slave.getFloat64, [alpha], 2, message="nValues = 2 but nValueReferences = 1")
    s.slave.setFMUState(state)
    refused(s, s.slave.setFloat64, [0], [1.0], message="time, the independent variable: it cannot be set")
    s.slave.setFMUState(state)
    refused(s, s.slave.getInt32, [alpha], message="is propulsion[1].alpha_set (type Real), not of type Integer")
    s.slave.setFMUState(state)
    refused(s, s.slave.getFloat32, [alpha], message="fmi3GetFloat32: value reference")
    s.slave.setFMUState(state)
    # an fmi3Boolean other than 0 or 1 (a careless C host), through the raw entry point
    trip = s.vrs["genset[1].trip_cmd"]
    raw = ctypes.cast((ctypes.c_uint8 * 1)(2), ctypes.POINTER(fmi3Boolean))
    refused(s, s.slave.fmi3SetBoolean, s.slave.component, (ctypes.c_uint32 * 1)(trip), 1, raw, 1,
            message="an fmi3Boolean must be fmi3True (1) or fmi3False (0)")
    s.slave.setFMUState(state)
    assert s.slave.getBoolean([trip]) == [False]
    s.slave.freeFMUState(state)
    # after the restores the instance steps on as if nothing happened
    assert s.slave.doStep(0.0, 0.1)[3] == 0.1


def test_calls_in_the_wrong_state_and_functions_not_provided_are_refused(new_sim3):
    s = new_sim3()
    refused(s, s.slave.doStep, 0.0, 0.1, message="fmi3DoStep: illegal call in state Instantiated")
    s.slave.reset()
    refused(s, s.slave.exitInitializationMode, message="fmi3ExitInitializationMode: illegal call in state Instantiated")
    s.slave.reset()
    s.start()
    refused(s, s.slave.enterInitializationMode, message="fmi3EnterInitializationMode: illegal call in state Step Mode")
    s.slave.reset()
    s.start()
    refused(s, s.slave.fmi3EnterEventMode, s.slave.component, message="fmi3EnterEventMode: this FMU has no Event Mode")
    s.slave.reset()
    s.start()
    refused(s, s.slave.fmi3SetTime, s.slave.component, 1.0, message="fmi3SetTime: a Model Exchange function")
    s.slave.reset()
    s.start()
    s.slave.terminate()
    refused(s, s.slave.doStep, 0.0, 0.1, message="fmi3DoStep: illegal call in state Terminated")
    assert s.get("time") == 0.0, "values stay readable"
    s.slave.reset()
    s.start()
    assert s.slave.doStep(0.0, 0.1)[3] == 0.1


def test_instantiation_refuses_a_wrong_token_event_mode_and_other_interface_types(md3, unzip3):
    log = Log()
    for guid, event_mode, message in (("{00000000-0000-8000-8000-000000000000}", False, "does not match this binary's"),
                                      (md3.guid, True, "this FMU has no Event Mode")):
        slave = FMU3Slave(guid=guid, unzipDirectory=unzip3, modelIdentifier="ElectricShip", instanceName="x")
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave.instantiate(eventModeUsed=event_mode, logMessage=log)
        assert any(message in m for m in log.messages(ERROR)), log.records
        slave.freeLibrary()
    slave = FMU3Slave(guid=md3.guid, unzipDirectory=unzip3, modelIdentifier="ElectricShip", instanceName="x")
    cb = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)(log)
    me = slave.dll.fmi3InstantiateModelExchange
    me.restype = ctypes.c_void_p
    assert me(b"x", md3.guid.encode(), None, False, False, None, cb) is None
    assert any("this FMU provides only Co-Simulation" in m for m in log.messages(ERROR))
    slave.freeLibrary()


def test_every_function_of_the_header_is_exported(fmu3_path, unzip3):
    """Hosts resolve every symbol: the 75 functions of fmi3Functions.h (v3.0.2) are all there."""
    header = ("GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation InstantiateScheduledExecution "
              "FreeInstance EnterInitializationMode ExitInitializationMode EnterEventMode Terminate Reset "
              + " ".join(f"{g}{t}" for g in ("Get", "Set") for t in
                         "Float32 Float64 Int8 UInt8 Int16 UInt16 Int32 UInt32 Int64 UInt64 Boolean String Binary Clock".split())
              + " GetNumberOfVariableDependencies GetVariableDependencies GetFMUState SetFMUState FreeFMUState "
              "SerializedFMUStateSize SerializeFMUState DeserializeFMUState GetDirectionalDerivative "
              "GetAdjointDerivative EnterConfigurationMode ExitConfigurationMode GetIntervalDecimal GetIntervalFraction "
              "GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction SetShiftDecimal SetShiftFraction "
              "EvaluateDiscreteStates UpdateDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime "
              "SetContinuousStates GetContinuousStateDerivatives GetEventIndicators GetContinuousStates "
              "GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates EnterStepMode "
              "GetOutputDerivatives DoStep ActivateModelPartition").split()
    assert len(header) == 75
    lib = ctypes.CDLL(str(Path(unzip3) / "binaries" / "x86_64-linux" / "ElectricShip.so"))
    missing = [f for f in header if not hasattr(lib, "fmi3" + f)]
    assert missing == []
    lib.fmi3GetVersion.restype = ctypes.c_char_p
    assert lib.fmi3GetVersion() == b"3.0"
