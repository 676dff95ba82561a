"""One ElectricShip instance driven directly through fmpy's FMU2Slave, by variable name.

Used by the master loops of scripts/electricship/andes_grid.py (ANDES as the external grid) and
scripts/sweep (the parameter atlas on Dask): both need an instance that stays alive across
runs (fmi2Reset between them) and exchanges signals at every communication step.
"""
from __future__ import annotations

import os
import shutil
import tempfile
import weakref

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import fmpy
from fmpy.fmi2 import FMU2Slave


class ShipFmu:
    """An instantiated ElectricShip (fmpy FMU2Slave) with get/set by variable name (SI units,
    as the model description declares them)."""

    def __init__(self, fmu: str, name: str = "ship", workdir: str | None = None):
        """`workdir`: where the FMU is unpacked (a fresh folder inside it; default the system's
        temporary folder). The folder goes with close(), or with the instance or the process
        where close() is never called (a Dask worker's kept instance)."""
        self.md = fmpy.read_model_description(fmu, validate=False)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self._dir = tempfile.mkdtemp(prefix="electricship_", dir=workdir)
        self._cleanup = weakref.finalize(self, shutil.rmtree, self._dir, True)
        fmpy.extract(fmu, self._dir)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self._dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()
        self.t = 0.0

    def start(self, name: str) -> float:
        """The declared start value of a variable."""
        return float(self.vars[name].start)

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def set(self, name: str, value) -> None:
        v = self.vars[name]
        if v.type == "Real":
            self.slave.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            self.slave.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.slave.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name}: type {v.type} not settable here")

    def get(self, name: str):
        v = self.vars[name]
        if v.type == "Real":
            return self.slave.getReal([v.valueReference])[0]
        if v.type == "Integer":
            return self.slave.getInteger([v.valueReference])[0]
        return self.slave.getBoolean([v.valueReference])[0]

    def get_reals(self, vrs: list[int]) -> list[float]:
        return self.slave.getReal(vrs)

    def initialize(self, values: dict | None = None, stop: float | None = None) -> None:
        """setupExperiment at t = 0, the parameters and start values `values`, then
        initialization mode and its exit."""
        self.slave.setupExperiment(startTime=0.0, stopTime=stop)
        for name, value in (values or {}).items():
            self.set(name, value)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.t = 0.0

    def step(self, h: float) -> None:
        self.slave.doStep(self.t, h)
        self.t += h

    def reset(self) -> None:
        """fmi2Reset: back to the state after instantiation (every start value again)."""
        self.slave.reset()
        self.t = 0.0

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        self._cleanup()


def default_fmu() -> str:
    from electricship.paths import ROOT

    return os.environ.get("ELECTRIC_SHIP_FMU", os.path.join(ROOT, "target", "fmu", "ElectricShip.fmu"))
