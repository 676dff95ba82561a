<?xml version="1.0" encoding="UTF-8"?>
<!-- OSP-IS groups of the Telegraph example FMU (examples/osp/Telegraph.py). -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.1" version="1.0">
  <VariableGroups>
    <Generic name="pod1_command">
      <Variable ref="pod1_alpha" unit="1"/>
      <Variable ref="pod1_azimuth" unit="rad"/>
    </Generic>
    <Generic name="pod2_command">
      <Variable ref="pod2_alpha" unit="1"/>
      <Variable ref="pod2_azimuth" unit="rad"/>
    </Generic>
    <!-- ElectricShip's shaft signals are an observation (a Generic group of outputs: the FMU
         integrates its shafts), so the telegraph receives them in a Generic group of inputs -->
    <Generic name="pod1_shaft">
      <Variable ref="pod1_torque" unit="1"/>
      <Variable ref="pod1_speed" unit="1"/>
    </Generic>
  </VariableGroups>
</OspModelDescription>
