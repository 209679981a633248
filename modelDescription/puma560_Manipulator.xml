<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="puma560_Manipulator" guid="{9a527883-4acc-4e11-b7a2-0f27a80ebeb3}" description="Manipulator with drive trains (M(q) + diag(armature)) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau for robot &apos;puma560&apos; (6 DoF, chain base_link -&gt; tool0, task pose)" generationTool="robofmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="puma560_Manipulator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: the call failed and why" />
    <Category name="logStatusWarning" description="warnings: singularities, joint limits, clipped values" />
    <Category name="logEvents" description="state changes of the instance" />
    <Category name="logAll" description="everything" />
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="tau[1]" valueReference="0" description="joint torque (force), joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="1" description="joint torque (force), joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="2" description="joint torque (force), joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="3" description="joint torque (force), joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="4" description="joint torque (force), joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="5" description="joint torque (force), joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="6" description="joint position, joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="7" description="joint position, joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="8" description="joint position, joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="9" description="joint position, joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="10" description="joint position, joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="11" description="joint position, joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="12" description="joint velocity, joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="13" description="joint velocity, joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="14" description="joint velocity, joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="15" description="joint velocity, joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="16" description="joint velocity, joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="17" description="joint velocity, joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="18" description="initial joint position, joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.595593607243065" />
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="19" description="initial joint position, joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.8009122011929536" />
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="20" description="initial joint position, joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-2.794509497221193" />
    </ScalarVariable>
    <ScalarVariable name="q0[4]" valueReference="21" description="initial joint position, joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.1731081666263763" />
    </ScalarVariable>
    <ScalarVariable name="q0[5]" valueReference="22" description="initial joint position, joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.9055780476538573" />
    </ScalarVariable>
    <ScalarVariable name="q0[6]" valueReference="23" description="initial joint position, joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.24470199309663604" />
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="24" description="initial joint velocity, joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="25" description="initial joint velocity, joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd0[3]" valueReference="26" description="initial joint velocity, joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd0[4]" valueReference="27" description="initial joint velocity, joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd0[5]" valueReference="28" description="initial joint velocity, joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd0[6]" valueReference="29" description="initial joint velocity, joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="30" description="gravity acceleration in the base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="31" description="gravity acceleration in the base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="32" description="gravity acceleration in the base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.81" />
    </ScalarVariable>
    <ScalarVariable name="armature[1]" valueReference="33" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.784029968642" />
    </ScalarVariable>
    <ScalarVariable name="armature[2]" valueReference="34" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2.324814845" />
    </ScalarVariable>
    <ScalarVariable name="armature[3]" valueReference="35" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.576873331938" />
    </ScalarVariable>
    <ScalarVariable name="armature[4]" valueReference="36" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.19079062612368" />
    </ScalarVariable>
    <ScalarVariable name="armature[5]" valueReference="37" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.17070629165700002" />
    </ScalarVariable>
    <ScalarVariable name="armature[6]" valueReference="38" description="reflected rotor inertia G^2 Jm added to M&apos;s diagonal (&gt;= 0), joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.19406450566800004" />
    </ScalarVariable>
    <ScalarVariable name="viscous[1]" valueReference="39" description="viscous friction at the joint (&gt;= 0), joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="5.8018217679508" />
    </ScalarVariable>
    <ScalarVariable name="viscous[2]" valueReference="40" description="viscous friction at the joint (&gt;= 0), joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="9.496868641825001" />
    </ScalarVariable>
    <ScalarVariable name="viscous[3]" valueReference="41" description="viscous friction at the joint (&gt;= 0), joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="3.9804259903721997" />
    </ScalarVariable>
    <ScalarVariable name="viscous[4]" valueReference="42" description="viscous friction at the joint (&gt;= 0), joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.41164522969715195" />
    </ScalarVariable>
    <ScalarVariable name="viscous[5]" valueReference="43" description="viscous friction at the joint (&gt;= 0), joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.42728302093540005" />
    </ScalarVariable>
    <ScalarVariable name="viscous[6]" valueReference="44" description="viscous friction at the joint (&gt;= 0), joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2158232532732" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[1]" valueReference="45" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="25.9836065" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[2]" valueReference="46" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="10.6197775" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[3]" valueReference="47" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="6.36419655" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[4]" valueReference="48" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1.06831142" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[5]" valueReference="49" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.85444524" />
    </ScalarVariable>
    <ScalarVariable name="coulomb[6]" valueReference="50" description="Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (&gt;= 0), joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.55443978" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[1]" valueReference="51" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[2]" valueReference="52" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[3]" valueReference="53" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[4]" valueReference="54" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[5]" valueReference="55" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="coulomb_width[6]" valueReference="56" description="joint speed below which Coulomb friction fades out (&gt; 0), joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01" />
    </ScalarVariable>
    <ScalarVariable name="payload_mass" valueReference="57" description="mass of a payload fixed to the tip link (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_com[1]" valueReference="58" description="the payload&apos;s centre of mass in the tip link frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_com[2]" valueReference="59" description="the payload&apos;s centre of mass in the tip link frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_com[3]" valueReference="60" description="the payload&apos;s centre of mass in the tip link frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[1]" valueReference="61" description="the payload&apos;s inertia about its centre of mass, tip frame axes, ixx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[2]" valueReference="62" description="the payload&apos;s inertia about its centre of mass, tip frame axes, iyy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[3]" valueReference="63" description="the payload&apos;s inertia about its centre of mass, tip frame axes, izz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[4]" valueReference="64" description="the payload&apos;s inertia about its centre of mass, tip frame axes, ixy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[5]" valueReference="65" description="the payload&apos;s inertia about its centre of mass, tip frame axes, ixz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="payload_inertia[6]" valueReference="66" description="the payload&apos;s inertia about its centre of mass, tip frame axes, iyz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" />
    </ScalarVariable>
    <ScalarVariable name="limit_torque" valueReference="0" description="clip the input tau to +-tau_max (the drive&apos;s limit)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="67" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="100" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="68" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="200" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="69" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="100" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="70" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="71" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="72" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25" />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[1]" valueReference="1" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[2]" valueReference="2" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[3]" valueReference="3" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[4]" valueReference="4" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[5]" valueReference="5" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="over_tau_max[6]" valueReference="6" description="the joint&apos;s torque is beyond tau_max" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="73" description="largest internal RK4 step (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[1]" valueReference="7" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[2]" valueReference="8" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[3]" valueReference="9" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[4]" valueReference="10" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[5]" valueReference="11" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="outside_limits[6]" valueReference="12" description="joint is beyond its URDF position limits" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="74" description="local error tolerance of an internal ROS2 step, taken where the friction is too stiff for RK4 at max_step, relative to 1 + |y| (0: fixed steps of max_step)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.000002" />
    </ScalarVariable>
    <ScalarVariable name="next_substep" valueReference="75" description="the internal step the next communication step starts with" causality="local" variability="continuous" initial="calculated">
      <Real unit="s" />
    </ScalarVariable>
    <ScalarVariable name="friction_substep" valueReference="76" description="the largest RK4 step that damps the friction, from M(q) at initialization (inf: no friction)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="" />
      <Unknown index="8" dependencies="" />
      <Unknown index="9" dependencies="" />
      <Unknown index="10" dependencies="" />
      <Unknown index="11" dependencies="" />
      <Unknown index="12" dependencies="" />
      <Unknown index="13" dependencies="" />
      <Unknown index="14" dependencies="" />
      <Unknown index="15" dependencies="" />
      <Unknown index="16" dependencies="" />
      <Unknown index="17" dependencies="" />
      <Unknown index="18" dependencies="" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" />
      <Unknown index="8" />
      <Unknown index="9" />
      <Unknown index="10" />
      <Unknown index="11" />
      <Unknown index="12" />
      <Unknown index="13" />
      <Unknown index="14" />
      <Unknown index="15" />
      <Unknown index="16" />
      <Unknown index="17" />
      <Unknown index="18" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
