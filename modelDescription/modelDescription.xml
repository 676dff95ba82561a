<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ElectricShip" guid="{08745348-e844-8d56-acd7-d11fcc0cd687}" description="Transient modes of the propulsion complex with thrusters of an electric ship (Yarovenko et al.), solved with the Runge-Kutta-Merson method" version="0.1.0" license="MIT" generationTool="electric-ship write-model-description" variableNamingConvention="structured" numberOfEventIndicators="35">
  <ModelExchange modelIdentifier="ElectricShip" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ElectricShip" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kWh" factor="2.7777777777777776e-7"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="S">
      <BaseUnit kg="-1" m="-2" s="3" A="2"/>
    </Unit>
    <Unit name="VA">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kVA" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="var">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kvar" factor="0.001"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls of the FMI functions that change the state of the instance, and the model&apos;s events (protective trips, power-management actions, blackout)"/>
    <Category name="logSolver" description="Statistics of the Runge-Kutta-Merson integrator per communication step"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logAll" description="All of the categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="389.36700448579495" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="propulsion[1].alpha_set" valueReference="100" description="Converter frequency set-point of propulsion circuit 1, per unit of rated frequency (sign = direction of rotation)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].alpha_set" valueReference="101" description="Converter frequency set-point of propulsion circuit 2, per unit of rated frequency (sign = direction of rotation)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].azimuth_set" valueReference="102" description="Azimuth set-point of pod 1 (0 = thrust ahead)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].azimuth_set" valueReference="103" description="Azimuth set-point of pod 2 (0 = thrust ahead)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.angle_set" valueReference="104" description="Rudder angle set-point (+ turns the bow to starboard)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.gamma_set" valueReference="105" description="Soft-starter voltage command of the bow thruster, 0 ... 1" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.gamma_set" valueReference="106" description="Soft-starter voltage command of the stern thruster, 0 ... 1" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pitch_set" valueReference="107" description="Pitch ratio P/D set-point of the bow thruster, sign = thrust to starboard (+) or port (-)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pitch_set" valueReference="108" description="Pitch ratio P/D set-point of the stern thruster, sign = thrust to starboard (+) or port (-)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="plant.n_online" valueReference="109" description="Generator sets on the bus" causality="input" variability="discrete">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.start" valueReference="110" description="Marks the start of the maneuver that the maneuver.* indicators measure" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="grid.U_pu" valueReference="111" description="External grid: bus voltage magnitude, per unit of the plant&apos;s rated voltage genset.U_rated (used when grid.external); any finite value &gt;= 0: below grid.U_min or above 1.5 the supply counts as lost (drives blocked, thruster starters dropped out; docs/grid-coupling.md section 4)" causality="input" variability="continuous">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="grid.f_pu" valueReference="112" description="External grid: bus frequency, per unit of the plant&apos;s rated frequency genset.f_rated (used when grid.external); any finite value &gt;= 0: outside [0.8, 1.2] the supply counts as lost (docs/grid-coupling.md section 4)" causality="input" variability="continuous">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plant.hotel_scale" valueReference="150" description="Scale of the hotel load: hotel admittance = hotel_scale * (plant.P_hotel - j plant.Q_hotel) / U_r^2 (constant impedance); a step of it is a load step" causality="input" variability="continuous">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].trip_cmd" valueReference="151" description="Trip command of generator set 1: true opens its breaker (latched; trip function 10), as a fault outside the model would" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].trip_cmd" valueReference="152" description="Trip command of generator set 2: true opens its breaker (latched; trip function 10), as a fault outside the model would" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.u" valueReference="170" description="External hull: the vessel&apos;s surge velocity (body x, forward), or with vessel.velocity_frame = 1 its north velocity; held over the communication step" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="kn" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.v" valueReference="171" description="External hull: the vessel&apos;s sway velocity (body y, + to starboard), or with vessel.velocity_frame = 1 its east velocity; held over the communication step" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="kn" min="-20" max="20" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.r" valueReference="172" description="External hull: the vessel&apos;s yaw rate (+ turns the bow to starboard); held over the communication step" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.psi" valueReference="173" description="External hull: the vessel&apos;s heading (0 = north, + clockwise, may be unwrapped): rotates vessel.u, vessel.v when vessel.velocity_frame = 1 and the forces into actuators.F_north, F_east" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-6283.185307179586" max="6283.185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].thrust_set" valueReference="180" description="Thrust set-point of pod 1 (useful thrust, N, + ahead along the pod&apos;s azimuth), used when plant.thrust_control; beyond the rated bollard thrust (astern: its astern value) it is clamped to it with a warning (docs/model.md section 12a)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].thrust_set" valueReference="181" description="Thrust set-point of pod 2 (useful thrust, N, + ahead along the pod&apos;s azimuth), used when plant.thrust_control; beyond the rated bollard thrust (astern: its astern value) it is clamped to it with a warning (docs/model.md section 12a)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.thrust_set" valueReference="182" description="Thrust set-point of the bow thruster (thrust T_Th, N, + to starboard), used when plant.thrust_control: non-zero starts the motor, the pitch follows; beyond the rated thrust (full pitch at rated speed) it is clamped to it with a warning" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.thrust_set" valueReference="183" description="Thrust set-point of the stern thruster (thrust T_Th, N, + to starboard), used when plant.thrust_control: non-zero starts the motor, the pitch follows; beyond the rated thrust (full pitch at rated speed) it is clamped to it with a warning" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ship.x" valueReference="1000" description="Position of G, earth frame, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ship.y" valueReference="1001" description="Position of G, earth frame, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ship.psi" valueReference="1002" description="Heading, unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ship.u" valueReference="1003" description="Surge velocity, body frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="ship.v" valueReference="1004" description="Sway velocity, body frame (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="ship.r" valueReference="1005" description="Yaw rate (+ turns the bow to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="ship.speed" valueReference="1006" description="Speed through the water" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="ship.drift" valueReference="1007" description="Drift angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ship.T" valueReference="1008" description="Relative time T = t v0 / L" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].omega_pu" valueReference="1100" description="Generator set 1: shaft speed, per unit of rated engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].M_D_pu" valueReference="1101" description="Generator set 1: engine torque, per unit of rated engine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].M_G_pu" valueReference="1102" description="Generator set 1: generator electromagnetic torque, per unit of rated engine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].I_pu" valueReference="1103" description="Generator set 1: stator current, per unit of rated generator current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].P" valueReference="1104" description="Generator set 1: electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].Q" valueReference="1105" description="Generator set 1: electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="var" displayUnit="kvar"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].rack_pu" valueReference="1106" description="Generator set 1: fuel-rack position, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].E_fd_pu" valueReference="1107" description="Generator set 1: field voltage, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].online" valueReference="1108" description="Generator set 1: on the bus" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].omega_pu" valueReference="1120" description="Generator set 2: shaft speed, per unit of rated engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].M_D_pu" valueReference="1121" description="Generator set 2: engine torque, per unit of rated engine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].M_G_pu" valueReference="1122" description="Generator set 2: generator electromagnetic torque, per unit of rated engine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].I_pu" valueReference="1123" description="Generator set 2: stator current, per unit of rated generator current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].P" valueReference="1124" description="Generator set 2: electrical active power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].Q" valueReference="1125" description="Generator set 2: electrical reactive power" causality="output" variability="continuous" initial="calculated">
      <Real unit="var" displayUnit="kvar"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].rack_pu" valueReference="1126" description="Generator set 2: fuel-rack position, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].E_fd_pu" valueReference="1127" description="Generator set 2: field voltage, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].online" valueReference="1128" description="Generator set 2: on the bus" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="bus.U_pu" valueReference="1150" description="Bus voltage, per unit of rated voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bus.f" valueReference="1151" description="Bus frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].omega_pu" valueReference="1200" description="Propulsion motor 1: speed, per unit of rated motor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].M_pu" valueReference="1201" description="Propulsion motor 1: motor torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].M_prop_pu" valueReference="1202" description="Propulsion motor 1: propeller torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].I_pu" valueReference="1203" description="Propulsion motor 1: current, per unit of rated motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].alpha_pu" valueReference="1204" description="Converter 1: output frequency, per unit of rated frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].gamma_pu" valueReference="1205" description="Converter 1: voltage ratio, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].P_shaft" valueReference="1206" description="Propulsion motor 1: shaft power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].P_in" valueReference="1207" description="Converter 1: active power drawn from the bus" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].thrust" valueReference="1208" description="Propeller 1: useful thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].azimuth" valueReference="1209" description="Pod 1: azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].P_loss" valueReference="1210" description="Propulsion circuit 1: motor copper plus converter losses (P_in = P_shaft + P_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].T_prop" valueReference="1211" description="Propeller 1: propeller thrust P_e / (1 - t), before the thrust deduction" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].v_A" valueReference="1212" description="Propeller 1: advance speed (1 - w) u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].I" valueReference="1213" description="Propulsion motor 1: rms line current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].f" valueReference="1214" description="Converter 1: output frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].omega_pu" valueReference="1220" description="Propulsion motor 2: speed, per unit of rated motor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].M_pu" valueReference="1221" description="Propulsion motor 2: motor torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].M_prop_pu" valueReference="1222" description="Propulsion motor 2: propeller torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].I_pu" valueReference="1223" description="Propulsion motor 2: current, per unit of rated motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].alpha_pu" valueReference="1224" description="Converter 2: output frequency, per unit of rated frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].gamma_pu" valueReference="1225" description="Converter 2: voltage ratio, per unit" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].P_shaft" valueReference="1226" description="Propulsion motor 2: shaft power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].P_in" valueReference="1227" description="Converter 2: active power drawn from the bus" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].thrust" valueReference="1228" description="Propeller 2: useful thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].azimuth" valueReference="1229" description="Pod 2: azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].P_loss" valueReference="1230" description="Propulsion circuit 2: motor copper plus converter losses (P_in = P_shaft + P_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].T_prop" valueReference="1231" description="Propeller 2: propeller thrust P_e / (1 - t), before the thrust deduction" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].v_A" valueReference="1232" description="Propeller 2: advance speed (1 - w) u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].I" valueReference="1233" description="Propulsion motor 2: rms line current" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].f" valueReference="1234" description="Converter 2: output frequency" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.omega_pu" valueReference="1300" description="Bow thruster motor: speed, per unit of rated speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.M_pu" valueReference="1301" description="Bow thruster motor: torque, per unit of rated torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.M_prop_pu" valueReference="1302" description="Bow thruster: propeller torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.I_pu" valueReference="1303" description="Bow thruster motor: current, per unit of rated current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pitch" valueReference="1304" description="Bow thruster: pitch ratio P/D (signed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.gamma" valueReference="1305" description="Bow thruster: soft-starter voltage ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.thrust" valueReference="1306" description="Bow thruster: thrust (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.side_force" valueReference="1307" description="Bow thruster: resulting side force on the hull, suction included (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.yaw_moment" valueReference="1308" description="Bow thruster: resulting yaw moment about G (+ bow to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.m_ratio" valueReference="1309" description="Bow thruster: speed ratio m = v / v_s (P17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.P_in" valueReference="1310" description="Bow thruster: active power drawn from the bus" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.P_shaft" valueReference="1311" description="bowThruster: motor shaft power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.P_loss" valueReference="1312" description="bowThruster: motor copper losses (the soft starter is lossless; P_in = P_shaft + P_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.I" valueReference="1313" description="Bow thruster motor: rms line current (A), bowThruster.I_pu times the rated current of the motor as K_TR rates it" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.omega_pu" valueReference="1320" description="Stern thruster motor: speed, per unit of rated speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.M_pu" valueReference="1321" description="Stern thruster motor: torque, per unit of rated torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.M_prop_pu" valueReference="1322" description="Stern thruster: propeller torque, per unit of rated motor torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.I_pu" valueReference="1323" description="Stern thruster motor: current, per unit of rated current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pitch" valueReference="1324" description="Stern thruster: pitch ratio P/D (signed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.gamma" valueReference="1325" description="Stern thruster: soft-starter voltage ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.thrust" valueReference="1326" description="Stern thruster: thrust (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.side_force" valueReference="1327" description="Stern thruster: resulting side force on the hull, suction included (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.yaw_moment" valueReference="1328" description="Stern thruster: resulting yaw moment about G (+ bow to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.m_ratio" valueReference="1329" description="Stern thruster: speed ratio m = v / v_s (P17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.P_in" valueReference="1330" description="Stern thruster: active power drawn from the bus" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.P_shaft" valueReference="1331" description="sternThruster: motor shaft power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.P_loss" valueReference="1332" description="sternThruster: motor copper losses (the soft starter is lossless; P_in = P_shaft + P_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.I" valueReference="1333" description="Stern thruster motor: rms line current (A), sternThruster.I_pu times the rated current of the motor as K_TR rates it" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.angle" valueReference="1400" description="Rudder angle (+ turns the bow to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="hotel.P" valueReference="1405" description="Hotel (ship-wide) load: active power at the bus voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="grid.P" valueReference="1410" description="Active power that the ship&apos;s loads draw from the bus" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="grid.Q" valueReference="1411" description="Reactive power that the ship&apos;s loads draw from the bus (+ = drawn, inductive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="var" displayUnit="kvar"/>
    </ScalarVariable>
    <ScalarVariable name="grid.G" valueReference="1412" description="The ship&apos;s load as an admittance Y = G - jB: conductance G (S, per phase of the star equivalent; grid.P = G U^2 with U the line-to-line voltage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="S"/>
    </ScalarVariable>
    <ScalarVariable name="grid.B" valueReference="1413" description="The ship&apos;s load as an admittance Y = G - jB: susceptance B (S, + = inductive; grid.Q = B U^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="S"/>
    </ScalarVariable>
    <ScalarVariable name="grid.supply_lost" valueReference="1414" description="External grid: supply lost (grid.U_pu &lt; grid.U_min): converters blocked, thruster starters dropped out" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="protection.tripped" valueReference="1420" description="Any protective trip (or trip command) has operated" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pms.blackout" valueReference="1421" description="Bus lost (blackout)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.advance" valueReference="1430" description="Advance at 90 deg of heading change, from maneuver.start; 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.transfer" valueReference="1431" description="Transfer at 90 deg of heading change, from maneuver.start; 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.tactical_diameter" valueReference="1432" description="Tactical diameter (180 deg of heading change), from maneuver.start; 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.turning_diameter" valueReference="1433" description="Turning (circulation) diameter of the steady turn; 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="protection.trip_code" valueReference="1500" description="Code of the first trip, 100 * unit + function (units: 1, 2 generator sets, 11, 12 propulsion converters; functions: 1 I&gt;, 2 I&gt;&gt;, 3 overload, 4 reverse power, 5 under-frequency, 6 over-frequency, 7 under-voltage, 8 over-voltage, 9 rack at its limit, 10 trip command, 11 converter over-current); 0 if none" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="protection.first_trip_time" valueReference="1501" description="Time of the first trip; -1 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="protection.n_trips" valueReference="1502" description="Number of trips (one per unit tripped)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="protection.last_trip_code" valueReference="1503" description="Code of the latest trip (coding as protection.trip_code); 0 if none" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="protection.last_trip_time" valueReference="1504" description="Time of the latest trip; -1 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].tripped" valueReference="1510" description="Generator set 1: breaker opened by a protection or a trip command (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].tripped" valueReference="1511" description="Generator set 2: breaker opened by a protection or a trip command (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].tripped" valueReference="1512" description="Converter 1 tripped by its over-current protection (latched; the drive is disabled)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].tripped" valueReference="1513" description="Converter 2 tripped by its over-current protection (latched; the drive is disabled)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.start_blocked" valueReference="1514" description="Bow thruster: start request held back by the power management (too little spare power)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.start_blocked" valueReference="1515" description="Stern thruster: start request held back by the power management (too little spare power)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_min" valueReference="1520" description="Lowest bus frequency while the bus was live, since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_max" valueReference="1521" description="Highest bus frequency while the bus was live, since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_min_pu" valueReference="1522" description="Lowest bus voltage since the start, per unit of rated voltage (0 after a blackout)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_max_pu" valueReference="1523" description="Highest bus voltage since the start, per unit of rated voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.I_max_pu" valueReference="1524" description="Highest generator current since the start, per unit of rated generator current (the over-current ratio I/I_r)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.rack_max_pu" valueReference="1525" description="Highest fuel-rack position since the start, per unit of rated engine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.P_max_pu" valueReference="1526" description="Highest active power of a set since the start, per unit of the set&apos;s rated power" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.P_min_pu" valueReference="1527" description="Lowest active power of a set since the start, per unit of the set&apos;s rated power (negative = reverse power)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.I_conv_max_pu" valueReference="1528" description="Highest propulsion-motor current since the start, per unit of rated motor current" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_dev_max" valueReference="1529" description="Worst bus-frequency deviation max |f - f_r| / f_r since the start (class limit 0.10)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_dev_max" valueReference="1530" description="Worst bus-voltage deviation max |U - U_r| / U_r since the start (class limits -0.15 / +0.20)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_recovery_time" valueReference="1531" description="Longest time the frequency stayed outside +-quality.f_band (an open excursion counts up to now; class limit 5 s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_recovery_time" valueReference="1532" description="Longest time the voltage stayed outside -quality.U_band_low / +quality.U_band_high (an open excursion counts up to now; class limit 1.5 s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="quality.within_limits" valueReference="1533" description="Frequency and voltage deviations and their recovery times within the class limits, and no blackout, since the start" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pms.available_power" valueReference="1540" description="Available power: pms.P_limit * (sets on the bus) * protection.P_rated" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="pms.spare_power" valueReference="1541" description="Spare power: available power minus the load of all consumers" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="pms.limiting" valueReference="1542" description="The power management&apos;s power limit is acting on the propulsion converters (load above (P_limit - band) of the online capacity)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pms.thruster_blocked" valueReference="1543" description="A thruster start is held back for want of spare power" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pms.standby_starting" valueReference="1544" description="A standby generator set is starting (its start-up delay is running)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="pms.n_online" valueReference="1545" description="Generator sets on the bus" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.t_start" valueReference="1600" description="Time at which maneuver.start turned true: the start of the *_max/*_min extremes; -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].I_max_pu" valueReference="1601" description="Propulsion motor 1: highest current, per unit of rated motor current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].I_max_pu" valueReference="1602" description="Propulsion motor 2: highest current, per unit of rated motor current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].M_max_pu" valueReference="1603" description="Propulsion motor 1: highest |torque|, per unit of rated motor torque, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].M_max_pu" valueReference="1604" description="Propulsion motor 2: highest |torque|, per unit of rated motor torque, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.I_max_pu" valueReference="1605" description="Bow thruster motor: highest current, per unit of rated current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.I_max_pu" valueReference="1606" description="Stern thruster motor: highest current, per unit of rated current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.M_max_pu" valueReference="1607" description="Bow thruster motor: highest |torque|, per unit of rated torque, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.M_max_pu" valueReference="1608" description="Stern thruster motor: highest |torque|, per unit of rated torque, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].I_max_pu" valueReference="1609" description="Generator set 1: highest stator current, per unit of rated generator current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].I_max_pu" valueReference="1610" description="Generator set 2: highest stator current, per unit of rated generator current, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].P_max" valueReference="1611" description="Generator set 1: highest active power, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].P_max" valueReference="1612" description="Generator set 2: highest active power, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="bus.U_min_pu" valueReference="1613" description="Lowest bus voltage, per unit of rated voltage, since maneuver.start (at every accepted step and located event; 0 before); 0 after a blackout" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bus.U_max_pu" valueReference="1614" description="Highest bus voltage, per unit of rated voltage, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bus.f_min_pu" valueReference="1615" description="Lowest bus frequency while the bus was live, per unit of rated frequency, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bus.f_max_pu" valueReference="1616" description="Highest bus frequency while the bus was live, per unit of rated frequency, since maneuver.start (at every accepted step and located event; 0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.time_90" valueReference="1700" description="Time from maneuver.start to 90 deg of heading change (located by the integrator); -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.time_180" valueReference="1701" description="Time from maneuver.start to 180 deg of heading change (located by the integrator); -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.overshoot1" valueReference="1702" description="Zig-zag (maneuver.kind = 1): first overshoot angle beyond maneuver.zigzag_heading (located at the yaw rate&apos;s zero); -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.overshoot2" valueReference="1703" description="Zig-zag (maneuver.kind = 1): second overshoot angle; -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.time_overshoot1" valueReference="1704" description="Zig-zag: time from maneuver.start to the first overshoot&apos;s heading extreme; -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.zigzag_switches" valueReference="1705" description="Zig-zag: number of reversals of the azimuth command so far (each located where the heading change reaches maneuver.zigzag_heading)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.azimuth_cmd" valueReference="1706" description="Azimuth set-point of the pods in force: the zig-zag&apos;s command while maneuver.kind = 1 executes, else propulsion[1].azimuth_set" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.head_reach" valueReference="1707" description="Stop: travel along the initial course from maneuver.start until the surge speed reaches 0 (armed when moving ahead at the start); 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.lateral_deviation" valueReference="1708" description="Stop: offset from the initial course when the surge speed reaches 0 (+ starboard); 0 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.time_to_stop" valueReference="1709" description="Stop: time from maneuver.start until the surge speed reaches 0 (located by the integrator); -1 until known" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].P_brake" valueReference="1710" description="Converter 1: power dissipated in its braking resistor (diode front end, motor generating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].P_brake" valueReference="1711" description="Converter 2: power dissipated in its braking resistor (diode front end, motor generating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.P_brake_max" valueReference="1712" description="Largest power in the propulsion converters&apos; braking resistors (both together) at an accepted integrator step since maneuver.start" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="actuators.X" valueReference="1800" description="Sum of the actuators&apos; forces on the hull (pods, tunnel thrusters, rudder; with hull.model = 1 the MMG screw and rudder), body x (forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="actuators.Y" valueReference="1801" description="Sum of the actuators&apos; forces on the hull, body y (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="actuators.N" valueReference="1802" description="Sum of the actuators&apos; yaw moments about the hull&apos;s reference point, G (hull.model = 1: midship) (+ turns the bow to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="actuators.F_north" valueReference="1803" description="Sum of the actuators&apos; forces, earth frame, towards north (rotated by the heading: vessel.psi with hull.external, else ship.psi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="actuators.F_east" valueReference="1804" description="Sum of the actuators&apos; forces, earth frame, towards east" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].Fx" valueReference="1810" description="Pod 1: force on the hull (thrust and strut), body x (forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].Fy" valueReference="1811" description="Pod 1: force on the hull (thrust and strut), body y (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].x_attack" valueReference="1812" description="Pod 1: point of attack of its force, body x from G (+ forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].y_attack" valueReference="1813" description="Pod 1: point of attack of its force, body y from G (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].Fx" valueReference="1820" description="Pod 2: force on the hull (thrust and strut), body x (forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].Fy" valueReference="1821" description="Pod 2: force on the hull (thrust and strut), body y (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].x_attack" valueReference="1822" description="Pod 2: point of attack of its force, body x from G (+ forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].y_attack" valueReference="1823" description="Pod 2: point of attack of its force, body y from G (+ to starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.x_attack" valueReference="1830" description="Bow thruster: point of attack of bowThruster.side_force, body x from G (+ forward): yaw_moment / side_force, the suction&apos;s shift included; the tunnel&apos;s position while the side force is below 5 % of the thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.x_attack" valueReference="1831" description="Stern thruster: point of attack of sternThruster.side_force, body x from G (+ forward), as bowThruster.x_attack" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].thrust_available" valueReference="1900" description="Pod 1: useful thrust the drive can deliver now in the set-point&apos;s direction (N, &gt;= 0), within the motor&apos;s torque (converter.I_lim) and power (converter.P_lim), the PMS&apos;s spare power and at the present advance; 0 on a dead bus or a tripped converter; 0 unless plant.thrust_control" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].thrust_available" valueReference="1901" description="Pod 2: useful thrust the drive can deliver now in the set-point&apos;s direction (N, &gt;= 0), within the motor&apos;s torque (converter.I_lim) and power (converter.P_lim), the PMS&apos;s spare power and at the present advance; 0 on a dead bus or a tripped converter; 0 unless plant.thrust_control" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.thrust_available" valueReference="1902" description="Bow thruster: thrust T_Th it can deliver now (N, &gt;= 0): the rated thrust at the present motor speed once the motor is up and the pitch released, else 0 (not started, start blocked, dead bus); 0 unless plant.thrust_control" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.thrust_available" valueReference="1903" description="Stern thruster: thrust T_Th it can deliver now (N, &gt;= 0): the rated thrust at the present motor speed once the motor is up and the pitch released, else 0 (not started, start blocked, dead bus, not fitted); 0 unless plant.thrust_control" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="genset[1].E" valueReference="1910" description="Generator set 1: electrical energy delivered since the start of the run, the integral of genset[1].P (trapezoidal rule over every accepted integrator step and located event, independent of the communication step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="genset[2].E" valueReference="1911" description="Generator set 2: electrical energy delivered since the start of the run, the integral of genset[2].P (trapezoidal rule over every accepted integrator step and located event, independent of the communication step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[1].E_in" valueReference="1912" description="Converter 1: energy drawn from the bus since the start of the run, the integral of propulsion[1].P_in (trapezoidal rule over every accepted integrator step and located event)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion[2].E_in" valueReference="1913" description="Converter 2: energy drawn from the bus since the start of the run, the integral of propulsion[2].P_in (trapezoidal rule over every accepted integrator step and located event)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.E_in" valueReference="1914" description="Bow thruster: energy drawn from the bus since the start of the run, the integral of bowThruster.P_in (trapezoidal rule over every accepted integrator step and located event)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.E_in" valueReference="1915" description="Stern thruster: energy drawn from the bus since the start of the run, the integral of sternThruster.P_in (trapezoidal rule over every accepted integrator step and located event)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="hotel.E" valueReference="1916" description="Hotel load: energy drawn from the bus since the start of the run, the integral of hotel.P (trapezoidal rule over every accepted integrator step and located event)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kWh"/>
    </ScalarVariable>
    <ScalarVariable name="ship.L" valueReference="10000" description="Length between perpendiculars L (length base)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="65.1"/>
    </ScalarVariable>
    <ScalarVariable name="ship.v0" valueReference="10001" description="Nominal speed v0 (speed base)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="kn" min="0" start="6.687777777777779"/>
    </ScalarVariable>
    <ScalarVariable name="ship.F_b" valueReference="10002" description="Force base F_b = eta_D * 2 P_M / v0: nominal useful thrust of the main propellers = hull resistance at v0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="ship.B" valueReference="10003" description="Beam B: a particular the default coefficients were estimated from (docs/parameters.md); the hull is re-estimated from it only with hull.estimate = true (docs/mmg.md section 5); used for the ship outline of the plots" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="16.4"/>
    </ScalarVariable>
    <ScalarVariable name="ship.draft" valueReference="10004" description="Mean draft T: a particular the default coefficients were estimated from; the hull is re-estimated from it only with hull.estimate = true (docs/mmg.md section 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.9"/>
    </ScalarVariable>
    <ScalarVariable name="ship.displacement" valueReference="10005" description="Displacement as a mass: the mass the hull equations use is hull.m, estimated from this with hull.estimate = true (docs/mmg.md section 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2043000"/>
    </ScalarVariable>
    <ScalarVariable name="ship.eta_D" valueReference="10006" description="Quasi-propulsive efficiency η_D (1): the force base is F_b = η_D Σ P_M / v0, the useful thrust of both propellers when both motors deliver their rated power at v0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.5985973936899863"/>
    </ScalarVariable>
    <ScalarVariable name="plant.K_TR" valueReference="10100" description="Bow-thruster power share K_TR (paper Table 1): thruster motor power / total propulsion motor power (3240 kW); the thruster is rescaled at constant tip speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.046296296296296294"/>
    </ScalarVariable>
    <ScalarVariable name="plant.K_TR_stern" valueReference="10101" description="Stern-thruster power share (1); 0 = no stern thruster (the example vessel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="plant.P_hotel" valueReference="10102" description="Hotel load active power at rated voltage (W), constant impedance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="plant.Q_hotel" valueReference="10103" description="Hotel load reactive power at rated voltage (var), constant impedance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="var" displayUnit="kvar" start="225000"/>
    </ScalarVariable>
    <ScalarVariable name="plant.omega_set" valueReference="10104" description="Speed set-point of the governors, per unit of rated engine speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plant.U_set" valueReference="10105" description="Voltage set-point of the AVRs, per unit of rated voltage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plant.thr_T_mech" valueReference="10106" description="Mechanical time constant of a thruster drive J ω_r²/P_r (s), kept when K_TR rescales the thruster" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plant.thrust_control" valueReference="10107" description="Thrust control (docs/model.md section 12a): the pods take propulsion[j].thrust_set (N) through a shaft-speed controller and the tunnel thrusters bowThruster/sternThruster.thrust_set (N) through a pitch controller, instead of alpha_set, gamma_set and pitch_set; false (default) = the frequency and pitch set-points" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="grid.external" valueReference="10200" description="true: the generator sets are out and the bus is supplied from outside (grid.U_pu, grid.f_pu)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="grid.U_min" valueReference="10201" description="External grid: under-voltage level, per unit; below it the supply counts as lost (converters block and restart flying, thruster starters drop out and soft-start again, pms.blackout)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.65"/>
    </ScalarVariable>
    <ScalarVariable name="genset.P_rated" valueReference="11000" description="Engine rated power P_D (W)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" start="1950000"/>
    </ScalarVariable>
    <ScalarVariable name="genset.omega_rated" valueReference="11001" description="Rated engine speed (1000 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="genset.J" valueReference="11002" description="Moment of inertia J_D of engine, flywheel, coupling and generator rotor, reduced to the engine shaft (kg·m²)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="738.6314287526426"/>
    </ScalarVariable>
    <ScalarVariable name="genset.T_sp" valueReference="11003" description="Servo-motor time constant T_sp (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="genset.K_fb" valueReference="11004" description="Rigid (static) feedback gain K_fb (per unit speed per unit rack). 0 = isochronous (default); K_fb &gt; 0 gives a static droop of K_fb per unit speed per unit rack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="genset.xi_ref" valueReference="11005" description="Rack position ξ_ref at which the droop characteristic passes through ω̄_set (per unit of rated torque)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="genset.K_is" valueReference="11006" description="Isodromic (flexible) feedback gain K_is (per unit speed per unit rack), the transient droop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="genset.T_is" valueReference="11007" description="Isodromic feedback time constant T_is (s), the reset time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="genset.xi_max" valueReference="11008" description="Upper rack limit ξ_max (per unit of rated torque, the 10 % overload)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="genset.rack_rate" valueReference="11009" description="Rack rate limit (per unit of rated torque per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="genset.S_rated" valueReference="11010" description="Generator rated apparent power S_G (VA)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="VA" displayUnit="kVA" min="0" start="2250000"/>
    </ScalarVariable>
    <ScalarVariable name="genset.U_rated" valueReference="11011" description="Rated line-to-line voltage (V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" start="690"/>
    </ScalarVariable>
    <ScalarVariable name="genset.f_rated" valueReference="11012" description="Rated frequency (Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="genset.pf_rated" valueReference="11013" description="Rated power factor of the generator (informative: the rated electrical power S_G cos phi; the relays and the PMS rate a set by its engine power genset.P_rated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="genset.X_d" valueReference="11014" description="Synchronous d-axis reactance X_d (per unit on S_G and the rated voltage)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="genset.X_dp" valueReference="11015" description="Transient d-axis reactance X&apos;_d (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="genset.T_d0p" valueReference="11016" description="d-axis open-circuit transient time constant T&apos;_d0 (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="genset.T_A" valueReference="11017" description="Exciter time constant T_A (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="genset.K_A" valueReference="11018" description="Regulator (proportional) gain K_A (per unit field voltage per unit voltage error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="genset.avr_PI" valueReference="11019" description="PI regulator (true, default: no steady-state voltage error) or proportional only (false: the paper&apos;s T_A dE_fd/dt = K_A (U_set − U_G) − E_fd, with a steady-state error U_set − U_G = E_fd / K_A)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="genset.T_I" valueReference="11020" description="Integral time T_I of the PI regulator (s): integral gain K_A / T_I. Default 1.0 s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="genset.E_fd_min" valueReference="11021" description="Lower field-voltage ceiling E_fd_min (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="genset.E_fd_max" valueReference="11022" description="Upper field-voltage ceiling E_fd_max (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.P_rated" valueReference="11100" description="Rated shaft power P_r (W)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" start="1620000"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.U_rated" valueReference="11101" description="Rated line-to-line voltage (V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" start="690"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.f_rated" valueReference="11102" description="Rated frequency (Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.omega_rated" valueReference="11103" description="Rated motor speed (247.5 rpm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="25.91813939211579"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.R_s" valueReference="11104" description="Stator resistance R_s (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.X_ls" valueReference="11105" description="Stator leakage reactance X_ls at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.X_m" valueReference="11106" description="Magnetising reactance X_m at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.R_r" valueReference="11107" description="Rotor resistance referred to the stator R_r (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.X_lr" valueReference="11108" description="Rotor leakage reactance X_lr at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.s_r" valueReference="11109" description="Rated slip s_r (per unit of synchronous speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.J" valueReference="11110" description="Moment of inertia J of motor rotor, shaft, propeller and entrained water, on the motor shaft (kg·m²)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="2500"/>
    </ScalarVariable>
    <ScalarVariable name="propulsionMotor.friction" valueReference="11111" description="Viscous friction torque at rated speed (per unit of rated torque), M̄_f = k ω̄. Default 0 (propulsion: bearing and seal losses are inside the propeller torque curve); a thruster typically sets 0.01–0.02" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="converter.eta" valueReference="11200" description="Efficiency η (input active power = motor power / η)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.975"/>
    </ScalarVariable>
    <ScalarVariable name="converter.cos_phi_in" valueReference="11201" description="Displacement power factor of the front end cos φ_in" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="converter.gamma0" valueReference="11202" description="Low-frequency voltage boost γ_0 (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="converter.alpha_rate" valueReference="11203" description="Frequency ramp rate limit |dα/dt| (per unit of rated frequency per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="converter.tau_alpha" valueReference="11204" description="Time constant of the proportional approach to α_set near the set-point (s), so the ramp ends without chattering" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="converter.I_lim" valueReference="11205" description="Motor current limit I_lim (per unit of rated motor current)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="converter.I_band" valueReference="11206" description="Width of the current-limit band as a fraction of I_lim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="converter.regenerative" valueReference="11207" description="Regenerative (active) front end" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="converter.P_lim" valueReference="11208" description="Motor shaft power limit P_lim, per unit of rated motor power, applied like the current limit (the drive&apos;s power limitation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.a_T" valueReference="11300" description="Thrust coefficient a_T (1): per-unit bollard thrust at ω̄ = 1; b_T = a_T − 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1.893"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.a_Q" valueReference="11301" description="Torque coefficient a_Q (1): per-unit bollard torque at ω̄ = 1; b_Q = a_Q − 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1.676"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.wake" valueReference="11302" description="Wake fraction w (1): v_A = (1 − w) v_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.t" valueReference="11303" description="Thrust deduction t (1): useful thrust P_e = (1 − t) × propeller thrust" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.astern_factor" valueReference="11304" description="Astern factor (1): thrust for reverse rotation (ω̄ &lt; 0) relative to the mirrored ahead value; torque is mirrored unscaled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.K_P" valueReference="11305" description="Share K_P of this propeller in the force base F_b = Σ P_ej0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].x" valueReference="11400" description="x̄_pod (1): steering axis along X as a fraction of L, signed (&lt; 0 aft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.45"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].y" valueReference="11401" description="ȳ_pod (1): transverse offset as a fraction of L, signed (+ starboard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0629800307219662"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].C_RY" valueReference="11402" description="C_RY of strut and housing (1): sway force per rad at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.6236841571153648"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].C_RX" valueReference="11403" description="C_RX of strut and housing (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12390691412159135"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].K_R" valueReference="11404" description="K_R (1): effectiveness of the azimuth as a rudder angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].chi_C" valueReference="11405" description="χ_C (1): flow straightening at the pod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].eps" valueReference="11406" description="ε (1): = −x̄_pod (geometric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].slew_rate" valueReference="11407" description="Slewing rate limit (rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.10471975511965978"/>
    </ScalarVariable>
    <ScalarVariable name="pod[1].tau" valueReference="11408" description="Slewing follow-up time constant τ (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].x" valueReference="11420" description="x̄_pod (1): steering axis along X as a fraction of L, signed (&lt; 0 aft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.45"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].y" valueReference="11421" description="ȳ_pod (1): transverse offset as a fraction of L, signed (+ starboard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0629800307219662"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].C_RY" valueReference="11422" description="C_RY of strut and housing (1): sway force per rad at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.6236841571153648"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].C_RX" valueReference="11423" description="C_RX of strut and housing (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12390691412159135"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].K_R" valueReference="11424" description="K_R (1): effectiveness of the azimuth as a rudder angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].chi_C" valueReference="11425" description="χ_C (1): flow straightening at the pod" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].eps" valueReference="11426" description="ε (1): = −x̄_pod (geometric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].slew_rate" valueReference="11427" description="Slewing rate limit (rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.10471975511965978"/>
    </ScalarVariable>
    <ScalarVariable name="pod[2].tau" valueReference="11428" description="Slewing follow-up time constant τ (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.C_RY" valueReference="11500" description="C_RY (1): sway force per rad of β_RP at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.C_RX" valueReference="11501" description="C_RX (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.K_R" valueReference="11502" description="K_R (1): effectiveness of the rudder angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.chi_C" valueReference="11503" description="χ_C (1): flow-straightening influence of hull and propellers on the rudder&apos;s drift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.eps" valueReference="11504" description="ε (1): yaw-rate term of (P35), = l_R/L (geometric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.x" valueReference="11505" description="X̄_R (1): rudder position along X as a fraction of L, signed (&lt; 0 aft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.angle_max" valueReference="11506" description="Rudder angle limit (rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0.6108652381980153"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.rate_max" valueReference="11507" description="Servo rate limit (rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.040516571921296936"/>
    </ScalarVariable>
    <ScalarVariable name="rudder.tau" valueReference="11508" description="Servo follow-up time constant τ (s): proportional band rate_max·τ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.R_s" valueReference="11600" description="Stator resistance R_s (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.X_ls" valueReference="11601" description="Stator leakage reactance X_ls at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.X_m" valueReference="11602" description="Magnetising reactance X_m at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.R_r" valueReference="11603" description="Rotor resistance referred to the stator R_r (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.X_lr" valueReference="11604" description="Rotor leakage reactance X_lr at rated frequency (per unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.s_r" valueReference="11605" description="Rated slip s_r (per unit of synchronous speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="thrusterMotor.friction" valueReference="11606" description="Viscous friction torque at rated speed (per unit of rated torque), M̄_f = k ω̄. Default 0 (propulsion: bearing and seal losses are inside the propeller torque curve); a thruster typically sets 0.01–0.02" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="softStarter.T_ramp" valueReference="11700" description="Ramp time of γ_Th from 0 to 1 (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="softStarter.tau" valueReference="11701" description="Time constant of the proportional approach to the command near it (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.D_ref" valueReference="11800" description="Reference design (rescaled by K_TR at constant tip speed): Propeller (tunnel) diameter D (m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.9631220089198924"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.n0_ref" valueReference="11801" description="Reference design: Rated propeller speed n_0 (rev/s), at rated motor speed (ω̄_Th = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" start="8.26244970096686"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.P_ref" valueReference="11802" description="Reference design: Rated power of the thruster motor (W); with n_0 it sets the torque base" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" start="150000"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.zeta_k" valueReference="11803" description="Tunnel resistance coefficient ζ_k (1), (P6)–(P9): inlet, outlet, grids and wall friction of the tunnel, in dynamic heads of the jet; 0.1 … 0.3 for usual tunnels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.t_Th" valueReference="11804" description="Absorption coefficient t_Th (1), (P16): T_Th = P_Th (1 + t_Th), the share the tunnel and the hull add to the screw&apos;s own thrust; ≈ 0.1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.x_h" valueReference="11805" description="Position of the tunnel along X as a fraction of L, signed (1): bow +0.45, stern −0.42" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.5" max="0.5" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pd_max" valueReference="11806" description="Largest pitch ratio |P/D|: the clamp of the set-point (the K_TR sizing keeps the reference design&apos;s P/D; a larger pd_max loads the motor beyond its rating at full pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pitch_rate" valueReference="11807" description="Pitch servo rate limit (P/D per s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0.13"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pitch_tau" valueReference="11808" description="Pitch servo time constant of the first-order link inside the rate limit (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.k_Q0" valueReference="11809" description="Zero-pitch torque coefficient k_Q0 (1): the drag torque of the blades at P/D = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.pd_blend" valueReference="11810" description="|P/D| at and above which (P11)/(P12) are used as printed (1); below, the C¹ blend to k_p = 0, k_Q = k_Q0 at P/D = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.lambda_max" valueReference="11811" description="Clip of the advance λ to [−lambda_max, +lambda_max] (1): the range of the fits" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.rho" valueReference="11812" description="Water density ρ (kg/m³)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="1025"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.momentum_vs" valueReference="11813" description="true (default): v_s of (P17) is the momentum jet speed √(|T_Th|/(ρ A_0)), the one the published tunnel-thruster data use and the one with which the paper&apos;s 3-5 kn statement holds; false: (P10)&apos;s λ_s n D" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.ready_speed" valueReference="11814" description="Interlock: motor speed at which the pitch servo is released (per unit of rated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.ready_drop_speed" valueReference="11815" description="Interlock with a latch: motor speed below which a released servo is blocked again (per unit of rated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.ready_gamma" valueReference="11816" description="Interlock: soft-starter output γ_Th at which the start counts as finished (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.99"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.m_rec" valueReference="11850" description="Bow thruster: Speed ratio m = v / v_s at and above which the suction force has vanished (1, &gt; 1): above the range m &lt;= 1 of the paper&apos;s fits (19), (21) the suction share 1 - T0 falls smoothly to 0 here (docs/model.md §11.4; 1.5 after Chislett and Bjørheden 1966)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.m_rec" valueReference="11851" description="Stern thruster: Speed ratio m = v / v_s at and above which the suction force has vanished (1, &gt; 1): above the range m &lt;= 1 of the paper&apos;s fits (19), (21) the suction share 1 - T0 falls smoothly to 0 here (docs/model.md §11.4; 1.5 after Chislett and Bjørheden 1966)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.D_ref" valueReference="11900" description="Reference design (rescaled by K_TR at constant tip speed): Propeller (tunnel) diameter D (m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.9631220089198924"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.n0_ref" valueReference="11901" description="Reference design: Rated propeller speed n_0 (rev/s), at rated motor speed (ω̄_Th = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" start="8.26244970096686"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.P_ref" valueReference="11902" description="Reference design: Rated power of the thruster motor (W); with n_0 it sets the torque base" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" start="150000"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.zeta_k" valueReference="11903" description="Tunnel resistance coefficient ζ_k (1), (P6)–(P9): inlet, outlet, grids and wall friction of the tunnel, in dynamic heads of the jet; 0.1 … 0.3 for usual tunnels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.t_Th" valueReference="11904" description="Absorption coefficient t_Th (1), (P16): T_Th = P_Th (1 + t_Th), the share the tunnel and the hull add to the screw&apos;s own thrust; ≈ 0.1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.x_h" valueReference="11905" description="Position of the tunnel along X as a fraction of L, signed (1): bow +0.45, stern −0.42" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-0.5" max="0.5" start="-0.42"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pd_max" valueReference="11906" description="Largest pitch ratio |P/D|: the clamp of the set-point (the K_TR sizing keeps the reference design&apos;s P/D; a larger pd_max loads the motor beyond its rating at full pitch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pitch_rate" valueReference="11907" description="Pitch servo rate limit (P/D per s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0.13"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pitch_tau" valueReference="11908" description="Pitch servo time constant of the first-order link inside the rate limit (s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.k_Q0" valueReference="11909" description="Zero-pitch torque coefficient k_Q0 (1): the drag torque of the blades at P/D = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.pd_blend" valueReference="11910" description="|P/D| at and above which (P11)/(P12) are used as printed (1); below, the C¹ blend to k_p = 0, k_Q = k_Q0 at P/D = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.lambda_max" valueReference="11911" description="Clip of the advance λ to [−lambda_max, +lambda_max] (1): the range of the fits" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.rho" valueReference="11912" description="Water density ρ (kg/m³)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="1025"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.momentum_vs" valueReference="11913" description="true (default): v_s of (P17) is the momentum jet speed √(|T_Th|/(ρ A_0)), the one the published tunnel-thruster data use and the one with which the paper&apos;s 3-5 kn statement holds; false: (P10)&apos;s λ_s n D" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.ready_speed" valueReference="11914" description="Interlock: motor speed at which the pitch servo is released (per unit of rated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.ready_drop_speed" valueReference="11915" description="Interlock with a latch: motor speed below which a released servo is blocked again (per unit of rated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.ready_gamma" valueReference="11916" description="Interlock: soft-starter output γ_Th at which the start counts as finished (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.99"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C11" valueReference="12000" description="C_11 (1): R̄_X at β = 0, v̄ = 1; = 1 by the nominal consistency Σ K_Pj P̄_ej = R̄_X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C12" valueReference="12001" description="C_12 (1): −sin⁴1.5β term of (P32)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C13" valueReference="12002" description="C_13 (1): (2β/π)³ term of (P32); chosen so that R̄_X(90°) = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7071067811865475"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C21" valueReference="12003" description="C_21 (1): sin2β cosβ term of (P33); small-angle sway slope 2 C_21 per rad" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.5647378560860945"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C22" valueReference="12004" description="C_22 (1): sin²β term of (P33) = cross-flow drag, R̄_Y(90°) at v̄ = 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="13.430155325708338"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C23" valueReference="12005" description="C_23 (1): sin⁴2β term of (P33)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7511943260817694"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C24" valueReference="12006" description="C_24 (1): sway force from yaw rate, + C_24 Ω̄ v̄x (force on F_b per Ω̄ on v0/L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.319935615950852"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C61" valueReference="12007" description="C_61 (1): sin2β term of (P34), viscous part of the positional moment (on F_b L/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8730528035467148"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C62" valueReference="12008" description="C_62 (1): sinβ term of (P34)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C63" valueReference="12009" description="C_63 (1): sin³2β term of (P34)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C64" valueReference="12010" description="C_64 (1): sin⁴2β term of (P34)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C65" valueReference="12011" description="C_65 (1): linear yaw damping, − C_65 Ω̄ v̄ (moment on F_b L/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.3761310330975012"/>
    </ScalarVariable>
    <ScalarVariable name="hull.C66" valueReference="12012" description="C_66 (1): quadratic cross-flow yaw damping, − C_66 Ω̄|Ω̄| (moment on F_b L/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.5593"/>
    </ScalarVariable>
    <ScalarVariable name="hull.m" valueReference="12050" description="Ship mass m (kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2043000"/>
    </ScalarVariable>
    <ScalarVariable name="hull.lambda11" valueReference="12051" description="Surge added mass λ11 (kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="206142.00120481846"/>
    </ScalarVariable>
    <ScalarVariable name="hull.lambda22" valueReference="12052" description="Sway added mass λ22 (kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1109648.920685807"/>
    </ScalarVariable>
    <ScalarVariable name="hull.J_z" valueReference="12053" description="Yaw moment of inertia J_Z about G (kg m²)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="541140901.8749999"/>
    </ScalarVariable>
    <ScalarVariable name="hull.lambda66" valueReference="12054" description="Yaw added moment of inertia λ66 (kg m²)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="231952033.05572355"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.fit_T_start" valueReference="12100" description="Start of the circle-fit window, relative time T (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.fit_T_end" valueReference="12101" description="End of the circle-fit window, relative time T (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.kind" valueReference="12200" description="What steers from maneuver.start on: 0 = the inputs (propulsion[j].azimuth_set, rudder.angle_set), 1 = the zig-zag test executed by the FMU (by the pods, or by the rudder when maneuver.zigzag_by_rudder)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.zigzag_azimuth" valueReference="12201" description="Zig-zag: pod azimuth, or rudder angle when maneuver.zigzag_by_rudder, of the first turn (rad; sign = side, + turns the bow to starboard; 10 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.zigzag_heading" valueReference="12202" description="Zig-zag: heading change that reverses the azimuth or rudder command (rad; 10 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="3.141592653589793" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="protection.enabled" valueReference="13000" description="Relays of the generator sets and converters in service (trip commands act regardless)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="protection.I1_pu" valueReference="13001" description="Over-current stage I&gt; pick-up, per unit of rated generator current (ABS 4-8-2/9.11.1: not above 1.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1.15"/>
    </ScalarVariable>
    <ScalarVariable name="protection.I1_delay" valueReference="13002" description="Over-current stage I&gt; delay (definite time)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="protection.I2_pu" valueReference="13003" description="Over-current stage I&gt;&gt; (short-time) pick-up, per unit of rated generator current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="protection.I2_delay" valueReference="13004" description="Over-current stage I&gt;&gt; delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="protection.P_over_pu" valueReference="13005" description="Overload pick-up: active power of a set, per unit of protection.P_rated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="protection.P_over_delay" valueReference="13006" description="Overload delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="protection.P_rev_pu" valueReference="13007" description="Reverse-power pick-up (magnitude): picks up at P &lt;= -P_rev_pu * protection.P_rated (8-15 % for diesels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="protection.P_rev_delay" valueReference="13008" description="Reverse-power delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="protection.f_under_pu" valueReference="13009" description="Under-frequency pick-up, per unit of rated frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="protection.f_under_delay" valueReference="13010" description="Under-frequency delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="protection.f_over_pu" valueReference="13011" description="Over-frequency pick-up, per unit of rated frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1.08"/>
    </ScalarVariable>
    <ScalarVariable name="protection.f_over_delay" valueReference="13012" description="Over-frequency delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="protection.U_under_pu" valueReference="13013" description="Under-voltage pick-up, per unit of rated voltage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="protection.U_under_delay" valueReference="13014" description="Under-voltage delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="protection.U_over_pu" valueReference="13015" description="Over-voltage pick-up, per unit of rated voltage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="protection.U_over_delay" valueReference="13016" description="Over-voltage delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="protection.rack_delay" valueReference="13017" description="Diesel-overload delay: the fuel rack at its limit genset.xi_max (within 0.001) for this long trips the set" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="protection.conv_I_pu" valueReference="13018" description="Converter over-current pick-up, per unit of rated motor current" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="protection.conv_delay" valueReference="13019" description="Converter over-current delay" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="protection.reset_ratio" valueReference="13020" description="Reset ratio of every element: an over-element drops out below reset_ratio * setting, an under-element above (2 - reset_ratio) * setting" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.98"/>
    </ScalarVariable>
    <ScalarVariable name="protection.P_rated" valueReference="13050" description="Rated power P_r of one generator set, the base of the power relays and of the PMS: the engine&apos;s rated power" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="pms.enabled" valueReference="13100" description="Power management in service: propulsion power limit (fast load reduction), thruster start interlock, standby start" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pms.auto_start" valueReference="13101" description="Automatic start of a standby generator set when a set trips or a thruster start is blocked" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="pms.start_delay" valueReference="13102" description="Start-up delay of a standby set, from the start command to its breaker closing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="pms.P_limit" valueReference="13103" description="Share of the online sets&apos; rated power the PMS lets them carry (the propulsion is limited to keep the load below it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pms.band" valueReference="13104" description="Band of the PMS&apos;s power limit, a share of the online capacity: hold from P_limit - band, back off above P_limit, fast above P_limit + band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="pms.fast_rate" valueReference="13105" description="Fast back-off rate of the converter frequency under the PMS&apos;s power limit, per unit of rated frequency per second" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pms.start_margin" valueReference="13106" description="A thruster start needs spare power of its rated power times (1 + start_margin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="pms.T_detect" valueReference="13107" description="Time from a set&apos;s breaker opening to the PMS&apos;s power limit acting on the loss (scan and signalling of the fast load-reduction command)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_band" valueReference="13200" description="Frequency recovery band (+-, per unit of rated frequency): 0.05 = the permanent tolerance of IACS UR E5; 0.01 for a genset load test" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_band_low" valueReference="13201" description="Voltage recovery band below rated (per unit): 0.10 = the permanent tolerance of IACS UR E5; 0.03 for a genset load test" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_band_high" valueReference="13202" description="Voltage recovery band above rated (per unit): 0.06 = the permanent tolerance of IACS UR E5; 0.03 for a genset load test" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_dev_limit" valueReference="13203" description="Class limit of the transient frequency deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_dip_limit" valueReference="13204" description="Class limit of the transient voltage dip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_rise_limit" valueReference="13205" description="Class limit of the transient voltage rise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="quality.f_recovery_limit" valueReference="13206" description="Class limit of the frequency recovery time (outside quality.f_band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="quality.U_recovery_limit" valueReference="13207" description="Class limit of the voltage recovery time (outside quality.U_band_low/high)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.four_quadrant" valueReference="14000" description="Use the four-quadrant Wageningen B-series Fourier characteristics (docs/model.md §10.1) instead of the first-quadrant lines; needed for reversals (crash stop)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.J0" valueReference="14001" description="Advance ratio J_0 of the nominal point (omega = v_A = 1 per unit) of the four-quadrant model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="converter.P_brake_pu" valueReference="14002" description="Largest regenerated shaft power a propulsion drive accepts, per unit of rated motor power: the braking resistor&apos;s rating (diode front end) or the regeneration limit (active front end)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.preset" valueReference="15000" description="Vessel preset: 0 = the example vessel Arcticaborg (paper hull, two pods), 1 = KVLCC2 full scale (MMG standard method, one screw and rudder), 2 = the DP vessel of the OSP dp-ship demo (OSOM: 107 m, two azimuth pods, bow tunnel thruster, plant sized to the demo). Replaces every parameter the user has not set (set values keep precedence in either order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.model" valueReference="15001" description="Hull model: 0 = the paper (P29)-(P34) with pods and rudder (P35); 1 = MMG standard method (Yasukawa &amp; Yoshimura 2015) with its own propeller and rudder" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.u_start" valueReference="15002" description="Surge speed at the start (m/s); &gt; 0 starts straight ahead with the propulsion drives at their alpha_set (approach run). 0 = at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="kn" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.estimate" valueReference="15003" description="Estimate the hull coefficients not set by the user from ship.L, B, draft, displacement, v0 when the FMU is initialized (Clarke et al. 1983, Soding 1982, cross-flow drag, Yoshimura &amp; Masumoto 2012, Lee et al. 1998; docs/mmg.md section 5); the values in use are the calculated parameters effective.*. Default false: the preset&apos;s hull as is" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="hull.external" valueReference="15004" description="External hull (docs/model.md section 13b): the FMU integrates no hull; the vessel&apos;s motion comes in (vessel.u, v, r, psi, held over each communication step) and the actuators&apos; forces go out (actuators.*, propulsion[j].Fx, Fy, the thrusters&apos; side_force; with hull.model = 1 the MMG screw&apos;s and rudder&apos;s loads in actuators.*). Default false: the closed ship" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="vessel.velocity_frame" valueReference="15005" description="Frame of vessel.u, vessel.v: 0 = body frame (surge, sway), 1 = earth frame (north, east velocities), rotated into the body frame by vessel.psi" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="init.steady" valueReference="15020" description="Steady-state initialisation: a run that starts under way (vessel.u_start &gt; 0, a drive commanded) starts in the operating point of its parameters and initial inputs, solved by a Newton method at fmi2ExitInitializationMode (every solved derivative within 1e-9 per unit/s; the speed is solved, vessel.u_start is the first guess; docs/model.md section 16c); an operating point that does not exist is refused. false: the old start (drives at alpha_set, the generator sets carrying the hotel load only). At rest the start is the same either way" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.x_G" valueReference="15100" description="Longitudinal position of G from midship x_G (m, + forward)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.k_zz" valueReference="15101" description="Yaw radius of gyration k_zz / L (1): I_zG = m (k_zz L)^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.m_x" valueReference="15102" description="Surge added mass m&apos;_x on 1/2 rho L^2 d (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.032727485796545545"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.m_y" valueReference="15103" description="Sway added mass m&apos;_y on 1/2 rho L^2 d (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1761699172349355"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.J_z" valueReference="15104" description="Yaw added moment of inertia J&apos;_z on 1/2 rho L^4 d (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00868925138028016"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.R0" valueReference="15105" description="Straight-run resistance coefficient R&apos;_0 on 1/2 rho L d U^2 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.06701337238275998"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.X_vv" valueReference="15106" description="X&apos;_vv (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.04"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.X_vr" valueReference="15107" description="X&apos;_vr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.X_rr" valueReference="15108" description="X&apos;_rr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.X_vvvv" valueReference="15109" description="X&apos;_vvvv (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.771"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_v" valueReference="15110" description="Y&apos;_v (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.34374346602811784"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_r" valueReference="15111" description="Y&apos;_r (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.08845333695298213"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_vvv" valueReference="15112" description="Y&apos;_vvv (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.607"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_vvr" valueReference="15113" description="Y&apos;_vvr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.379"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_vrr" valueReference="15114" description="Y&apos;_vrr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.391"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.Y_rrr" valueReference="15115" description="Y&apos;_rrr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_v" valueReference="15116" description="N&apos;_v on 1/2 rho L^2 d U^2 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.08493621880450138"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_r" valueReference="15117" description="N&apos;_r (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.04610959068421753"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_vvv" valueReference="15118" description="N&apos;_vvv (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_vvr" valueReference="15119" description="N&apos;_vvr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.294"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_vrr" valueReference="15120" description="N&apos;_vrr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.055"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.N_rrr" valueReference="15121" description="N&apos;_rrr (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.013"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.D_P" valueReference="15122" description="Propeller diameter D_P (m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.k0" valueReference="15123" description="Open-water K_T = k0 + k1 J + k2 J^2: k0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.2931"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.k1" valueReference="15124" description="K_T coefficient k1 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.2753"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.k2" valueReference="15125" description="K_T coefficient k2 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.1385"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.KQ_per_KT" valueReference="15126" description="K_Q / K_T (1): not part of the MMG standard; sets the motor load (torque Q = rho n^2 D^5 K_Q)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.t_P" valueReference="15127" description="Thrust deduction t_P (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.w_P0" valueReference="15128" description="Wake fraction at straight run w_P0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.x_P" valueReference="15129" description="Propeller position x&apos;_P on L (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.48"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.C1" valueReference="15130" description="Wake change in maneuvering: C_1 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.C2_pos" valueReference="15131" description="Wake change: C_2 for beta_P &gt; 0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.C2_neg" valueReference="15132" description="Wake change: C_2 for beta_P &lt; 0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.A_R" valueReference="15133" description="Rudder area A_R (m^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.H_R" valueReference="15134" description="Rudder span H_R (m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="15.8"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.f_alpha" valueReference="15135" description="Rudder lift gradient coefficient f_alpha (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.747"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.t_R" valueReference="15136" description="Steering resistance deduction t_R (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.387"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.a_H" valueReference="15137" description="Rudder force increase factor a_H (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.312"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.x_H" valueReference="15138" description="Position of the additional lateral force x&apos;_H on L (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.464"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.x_R" valueReference="15139" description="Rudder position x&apos;_R on L (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.5"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.eps" valueReference="15140" description="Wake ratio propeller/rudder epsilon (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.09"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.kappa" valueReference="15141" description="Constant kappa of the rudder inflow u_R (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.l_R" valueReference="15142" description="Effective rudder position l&apos;_R (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.71"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.gamma_R_pos" valueReference="15143" description="Flow straightening gamma_R for beta_R &gt; 0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.64"/>
    </ScalarVariable>
    <ScalarVariable name="mmg.gamma_R_neg" valueReference="15144" description="Flow straightening gamma_R for beta_R &lt; 0 (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.395"/>
    </ScalarVariable>
    <ScalarVariable name="hull.estimate_nonlinear" valueReference="15160" description="Regression of the nonlinear MMG derivatives X&apos;_vv ... N&apos;_rrr that hull.estimate uses: 0 = Yoshimura &amp; Masumoto 2012 with Lee et al. 1998&apos;s X&apos;_rr, 1 = Lee et al. 1998 (Yoshimura &amp; Masumoto&apos;s where Lee&apos;s form is ambiguous), 2 = as 1 with Yoshimura &amp; Masumoto&apos;s N&apos;_vvr and N&apos;_rrr, 3 = per term the published regression nearest to KVLCC2&apos;s and KCS&apos;s captive values (default; validated out of sample on the S-175); docs/mmg.md sections 5, 5a, 5b" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C11" valueReference="15800" description="hull.C11 in use (1): its estimate from the particulars if hull.estimate is true and hull.C11 was not set, else hull.C11 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C12" valueReference="15801" description="hull.C12 in use (1): its estimate from the particulars if hull.estimate is true and hull.C12 was not set, else hull.C12 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C13" valueReference="15802" description="hull.C13 in use (1): its estimate from the particulars if hull.estimate is true and hull.C13 was not set, else hull.C13 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C21" valueReference="15803" description="hull.C21 in use (1): its estimate from the particulars if hull.estimate is true and hull.C21 was not set, else hull.C21 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C22" valueReference="15804" description="hull.C22 in use (1): its estimate from the particulars if hull.estimate is true and hull.C22 was not set, else hull.C22 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C23" valueReference="15805" description="hull.C23 in use (1): its estimate from the particulars if hull.estimate is true and hull.C23 was not set, else hull.C23 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C24" valueReference="15806" description="hull.C24 in use (1): its estimate from the particulars if hull.estimate is true and hull.C24 was not set, else hull.C24 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C61" valueReference="15807" description="hull.C61 in use (1): its estimate from the particulars if hull.estimate is true and hull.C61 was not set, else hull.C61 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C62" valueReference="15808" description="hull.C62 in use (1): its estimate from the particulars if hull.estimate is true and hull.C62 was not set, else hull.C62 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C63" valueReference="15809" description="hull.C63 in use (1): its estimate from the particulars if hull.estimate is true and hull.C63 was not set, else hull.C63 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C64" valueReference="15810" description="hull.C64 in use (1): its estimate from the particulars if hull.estimate is true and hull.C64 was not set, else hull.C64 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C65" valueReference="15811" description="hull.C65 in use (1): its estimate from the particulars if hull.estimate is true and hull.C65 was not set, else hull.C65 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.C66" valueReference="15812" description="hull.C66 in use (1): its estimate from the particulars if hull.estimate is true and hull.C66 was not set, else hull.C66 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.m" valueReference="15813" description="hull.m in use (kg): its estimate from the particulars if hull.estimate is true and hull.m was not set, else hull.m (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.lambda11" valueReference="15814" description="hull.lambda11 in use (kg): its estimate from the particulars if hull.estimate is true and hull.lambda11 was not set, else hull.lambda11 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.lambda22" valueReference="15815" description="hull.lambda22 in use (kg): its estimate from the particulars if hull.estimate is true and hull.lambda22 was not set, else hull.lambda22 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.J_z" valueReference="15816" description="hull.J_z in use (kg.m2): its estimate from the particulars if hull.estimate is true and hull.J_z was not set, else hull.J_z (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="effective.hull.lambda66" valueReference="15817" description="hull.lambda66 in use (kg.m2): its estimate from the particulars if hull.estimate is true and hull.lambda66 was not set, else hull.lambda66 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.m_x" valueReference="15820" description="mmg.m_x in use (1): its estimate from the particulars if hull.estimate is true and mmg.m_x was not set, else mmg.m_x (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.m_y" valueReference="15821" description="mmg.m_y in use (1): its estimate from the particulars if hull.estimate is true and mmg.m_y was not set, else mmg.m_y (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.J_z" valueReference="15822" description="mmg.J_z in use (1): its estimate from the particulars if hull.estimate is true and mmg.J_z was not set, else mmg.J_z (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.R0" valueReference="15823" description="mmg.R0 in use (1): its estimate from the particulars if hull.estimate is true and mmg.R0 was not set, else mmg.R0 (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.X_vv" valueReference="15824" description="mmg.X_vv in use (1): its estimate from the particulars if hull.estimate is true and mmg.X_vv was not set, else mmg.X_vv (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.X_vr" valueReference="15825" description="mmg.X_vr in use (1): its estimate from the particulars if hull.estimate is true and mmg.X_vr was not set, else mmg.X_vr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.X_rr" valueReference="15826" description="mmg.X_rr in use (1): its estimate from the particulars if hull.estimate is true and mmg.X_rr was not set, else mmg.X_rr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.X_vvvv" valueReference="15827" description="mmg.X_vvvv in use (1): its estimate from the particulars if hull.estimate is true and mmg.X_vvvv was not set, else mmg.X_vvvv (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_v" valueReference="15828" description="mmg.Y_v in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_v was not set, else mmg.Y_v (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_r" valueReference="15829" description="mmg.Y_r in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_r was not set, else mmg.Y_r (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_vvv" valueReference="15830" description="mmg.Y_vvv in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_vvv was not set, else mmg.Y_vvv (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_vvr" valueReference="15831" description="mmg.Y_vvr in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_vvr was not set, else mmg.Y_vvr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_vrr" valueReference="15832" description="mmg.Y_vrr in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_vrr was not set, else mmg.Y_vrr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.Y_rrr" valueReference="15833" description="mmg.Y_rrr in use (1): its estimate from the particulars if hull.estimate is true and mmg.Y_rrr was not set, else mmg.Y_rrr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_v" valueReference="15834" description="mmg.N_v in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_v was not set, else mmg.N_v (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_r" valueReference="15835" description="mmg.N_r in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_r was not set, else mmg.N_r (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_vvv" valueReference="15836" description="mmg.N_vvv in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_vvv was not set, else mmg.N_vvv (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_vvr" valueReference="15837" description="mmg.N_vvr in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_vvr was not set, else mmg.N_vvr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_vrr" valueReference="15838" description="mmg.N_vrr in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_vrr was not set, else mmg.N_vrr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="effective.mmg.N_rrr" valueReference="15839" description="mmg.N_rrr in use (1): its estimate from the particulars if hull.estimate is true and mmg.N_rrr was not set, else mmg.N_rrr (docs/mmg.md section 5)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.rudder_cmd" valueReference="15900" description="Rudder set-point in force: the zig-zag&apos;s command while maneuver.kind = 1 executes on a vessel that steers by its rudder (maneuver.zigzag_by_rudder), else rudder.angle_set" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver.zigzag_by_rudder" valueReference="15901" description="The zig-zag (maneuver.kind = 1) commands the rudder, not the pods: true when the hull model carries its own rudder (hull.model = 1 with mmg.A_R &gt; 0, e.g. vessel.preset = 1 KVLCC2)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="propulsion.thrust_rated" valueReference="16000" description="Rated ahead thrust of a pod (useful thrust, N): the bollard thrust at the speed converter.P_lim and converter.I_lim allow; propulsion[j].thrust_set is clamped to it (docs/model.md section 12a)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion.thrust_rated_astern" valueReference="16001" description="Rated astern thrust of a pod (magnitude, N): propulsion[j].thrust_set is clamped to minus it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="bowThruster.thrust_rated" valueReference="16002" description="Rated thrust T_Th of the bow thruster (N): full pitch at rated speed, at rest; bowThruster.thrust_set is clamped to +- it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="sternThruster.thrust_rated" valueReference="16003" description="Rated thrust T_Th of the stern thruster (N; 0 = none fitted): sternThruster.thrust_set is clamped to +- it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="19000" description="Runge-Kutta-Merson relative tolerance (fmi2SetupExperiment&apos;s tolerance overrides it when defined)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="19001" description="Runge-Kutta-Merson absolute tolerance, on the per-unit state" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_min" valueReference="19002" description="Smallest sub-step; below it the step is refused with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1e-10"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_max" valueReference="19003" description="Largest sub-step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_steps" valueReference="19010" description="Bound on the work of one fmi2DoStep: at most this many integrator step attempts (accepted + rejected sub-steps), then fmi2Discard with a log line; the default 100000 is several times the attempts of the whole paper&apos;s maneuver (389 s; docs/performance.md section 4.2) and ends a call within a second of work" causality="parameter" variability="tunable" initial="exact">
      <Integer min="1" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="19020" description="Integration method: 0 = Runge-Kutta-Merson 4(5), the paper&apos;s (default); 1 = Rosenbrock-W ROS34PW2, linearly implicit, for the stiff electrical and shaft modes (docs/performance.md)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.pi_control" valueReference="19021" description="PI step-size control of RKM (solver.method = 0; default true: fewer rejected steps where stability limits the step); false selects the I law (docs/model.md section 16.3)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="solver.stiff_pi_control" valueReference="19022" description="PI step-size control of ROS34PW2 (solver.method = 1); default false: the I law, which takes fewer steps where accuracy limits the step (docs/model.md section 16.3)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="grid.P_available" valueReference="19800" description="External grid: active power its online generator sets can give the ship&apos;s loads (W: their rating less the grid&apos;s other loads), from the grid model&apos;s power management; the ship&apos;s PMS limits the propulsion to pms.P_limit of it (0 = not given: no limit; used when grid.external)" causality="input" variability="continuous">
      <Real unit="W" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.omega_D" valueReference="20000" description="Generator sets (one aggregate): engine speed, per unit of rated speed (omega_D)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.xi_D" valueReference="20001" description="Generator sets: fuel rack, per unit of the rated engine torque (xi_D)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.y_is" valueReference="20002" description="Generator sets: isodromic feedback of the speed governor, per unit speed (y_is)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.Eq1" valueReference="20003" description="Generator sets: transient EMF E&apos;_q, per unit of rated voltage" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.E_fd" valueReference="20004" description="Generator sets: exciter field voltage E_fd, per unit of the air-gap-line field" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.genset.x_avr" valueReference="20005" description="Generator sets: AVR integrator, per unit field voltage (0 with a P-only AVR)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[1].alpha" valueReference="20006" description="Converter 1 output frequency alpha, per unit of rated frequency" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[2].alpha" valueReference="20007" description="Converter 2 output frequency alpha, per unit of rated frequency" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[1].omega_M" valueReference="20008" description="Propulsion motor 1 speed, per unit of rated motor speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[2].omega_M" valueReference="20009" description="Propulsion motor 2 speed, per unit of rated motor speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[1].azimuth" valueReference="20010" description="Pod 1 azimuth" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.propulsion[2].azimuth" valueReference="20011" description="Pod 2 azimuth" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.bowThruster.gamma" valueReference="20012" description="Bow thruster soft-starter voltage ratio" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.sternThruster.gamma" valueReference="20013" description="Stern thruster soft-starter voltage ratio" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.bowThruster.pitch" valueReference="20014" description="Bow thruster pitch ratio P/D, signed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.sternThruster.pitch" valueReference="20015" description="Stern thruster pitch ratio P/D, signed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.bowThruster.omega" valueReference="20016" description="Bow thruster motor speed, per unit of rated speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.sternThruster.omega" valueReference="20017" description="Stern thruster motor speed, per unit of rated speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.rudder.delta" valueReference="20018" description="Rudder angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.u" valueReference="20019" description="Hull velocity along the body x axis (the per-unit state times v0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.v" valueReference="20020" description="Hull velocity along the body y axis (the per-unit state times v0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.r" valueReference="20021" description="Yaw rate (the per-unit state times v0/L)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.x" valueReference="20022" description="Track of G, earth-frame X (the per-unit state times L)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.y" valueReference="20023" description="Track of G, earth-frame Y (the per-unit state times L)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.ship.psi" valueReference="20024" description="Heading" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.omega_D)" valueReference="20100" description="Time derivative of state.genset.omega_D" causality="local" variability="continuous" initial="calculated">
      <Real derivative="521" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.xi_D)" valueReference="20101" description="Time derivative of state.genset.xi_D" causality="local" variability="continuous" initial="calculated">
      <Real derivative="522" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.y_is)" valueReference="20102" description="Time derivative of state.genset.y_is" causality="local" variability="continuous" initial="calculated">
      <Real derivative="523" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.Eq1)" valueReference="20103" description="Time derivative of state.genset.Eq1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="524" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.E_fd)" valueReference="20104" description="Time derivative of state.genset.E_fd" causality="local" variability="continuous" initial="calculated">
      <Real derivative="525" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.genset.x_avr)" valueReference="20105" description="Time derivative of state.genset.x_avr" causality="local" variability="continuous" initial="calculated">
      <Real derivative="526" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[1].alpha)" valueReference="20106" description="Time derivative of state.propulsion[1].alpha" causality="local" variability="continuous" initial="calculated">
      <Real derivative="527" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[2].alpha)" valueReference="20107" description="Time derivative of state.propulsion[2].alpha" causality="local" variability="continuous" initial="calculated">
      <Real derivative="528" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[1].omega_M)" valueReference="20108" description="Time derivative of state.propulsion[1].omega_M" causality="local" variability="continuous" initial="calculated">
      <Real derivative="529" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[2].omega_M)" valueReference="20109" description="Time derivative of state.propulsion[2].omega_M" causality="local" variability="continuous" initial="calculated">
      <Real derivative="530" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[1].azimuth)" valueReference="20110" description="Time derivative of state.propulsion[1].azimuth" causality="local" variability="continuous" initial="calculated">
      <Real derivative="531" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.propulsion[2].azimuth)" valueReference="20111" description="Time derivative of state.propulsion[2].azimuth" causality="local" variability="continuous" initial="calculated">
      <Real derivative="532" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.bowThruster.gamma)" valueReference="20112" description="Time derivative of state.bowThruster.gamma" causality="local" variability="continuous" initial="calculated">
      <Real derivative="533" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.sternThruster.gamma)" valueReference="20113" description="Time derivative of state.sternThruster.gamma" causality="local" variability="continuous" initial="calculated">
      <Real derivative="534" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.bowThruster.pitch)" valueReference="20114" description="Time derivative of state.bowThruster.pitch" causality="local" variability="continuous" initial="calculated">
      <Real derivative="535" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.sternThruster.pitch)" valueReference="20115" description="Time derivative of state.sternThruster.pitch" causality="local" variability="continuous" initial="calculated">
      <Real derivative="536" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.bowThruster.omega)" valueReference="20116" description="Time derivative of state.bowThruster.omega" causality="local" variability="continuous" initial="calculated">
      <Real derivative="537" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.sternThruster.omega)" valueReference="20117" description="Time derivative of state.sternThruster.omega" causality="local" variability="continuous" initial="calculated">
      <Real derivative="538" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.rudder.delta)" valueReference="20118" description="Time derivative of state.rudder.delta" causality="local" variability="continuous" initial="calculated">
      <Real derivative="539" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.u)" valueReference="20119" description="Time derivative of state.ship.u" causality="local" variability="continuous" initial="calculated">
      <Real derivative="540" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.v)" valueReference="20120" description="Time derivative of state.ship.v" causality="local" variability="continuous" initial="calculated">
      <Real derivative="541" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.r)" valueReference="20121" description="Time derivative of state.ship.r" causality="local" variability="continuous" initial="calculated">
      <Real derivative="542" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.x)" valueReference="20122" description="Time derivative of state.ship.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="543" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.y)" valueReference="20123" description="Time derivative of state.ship.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="544" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.ship.psi)" valueReference="20124" description="Time derivative of state.ship.psi" causality="local" variability="continuous" initial="calculated">
      <Real derivative="545" unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
    </Outputs>
    <Derivatives>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="214"/>
      <Unknown index="395"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
