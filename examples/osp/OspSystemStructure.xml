<?xml version="1.0" encoding="UTF-8"?>
<!-- ElectricShip driven by a bridge telegraph (Telegraph.py, a pythonfmu FMU), connected by
     OSP-IS variable groups: the telegraph's commands to the pods' set-point groups, pod 1's
     shaft signals (torque, speed: a Generic group) to the telegraph. Paths are relative to this file: build the
     FMUs first (scripts/build-fmu; python -m pythonfmu build -f examples/osp/Telegraph.py
     -d target/examples). Run: python examples/libcosim_osp.py -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.5</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="ship" source="../../target/fmu/ElectricShip.fmu"/>
    <Simulator name="telegraph" source="../../target/examples/Telegraph.fmu">
      <InitialValues>
        <InitialValue variable="alpha"><Real value="0.3"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="telegraph" name="pod1_command"/>
      <VariableGroup simulator="ship" name="pod1_setpoints"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="telegraph" name="pod2_command"/>
      <VariableGroup simulator="ship" name="pod2_setpoints"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="ship" name="pod1_shaft"/>
      <VariableGroup simulator="telegraph" name="pod1_shaft"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
