<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="puma560_PiDrive" guid="{0cbf0462-4272-fc49-f135-13b3f0d791a9}" description="Joint velocity PI drive: tau = (kp + gamma) v~ + (ki + alpha gamma) xi, alpha = ki/kp for robot &apos;puma560&apos; (6 DoF, chain base_link -&gt; tool0, task pose)" generationTool="robofmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="puma560_PiDrive" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1" />
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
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
    <ScalarVariable name="vd[1]" valueReference="0" description="desired joint velocity, joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[2]" valueReference="1" description="desired joint velocity, joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[3]" valueReference="2" description="desired joint velocity, joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[4]" valueReference="3" description="desired joint velocity, joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[5]" valueReference="4" description="desired joint velocity, joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[6]" valueReference="5" description="desired joint velocity, joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="6" description="measured joint velocity, joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="7" description="measured joint velocity, joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="8" description="measured joint velocity, joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="9" description="measured joint velocity, joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="10" description="measured joint velocity, joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="11" description="measured joint velocity, joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="12" description="joint torque (force), joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="13" description="joint torque (force), joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="14" description="joint torque (force), joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="15" description="joint torque (force), joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="16" description="joint torque (force), joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="17" description="joint torque (force), joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="v_err[1]" valueReference="18" description="velocity error vd - qd, joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="v_err[2]" valueReference="19" description="velocity error vd - qd, joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="v_err[3]" valueReference="20" description="velocity error vd - qd, joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="v_err[4]" valueReference="21" description="velocity error vd - qd, joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="v_err[5]" valueReference="22" description="velocity error vd - qd, joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="v_err[6]" valueReference="23" description="velocity error vd - qd, joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="xi[1]" valueReference="24" description="integral of the velocity error, joint_1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xi[2]" valueReference="25" description="integral of the velocity error, joint_2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xi[3]" valueReference="26" description="integral of the velocity error, joint_3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xi[4]" valueReference="27" description="integral of the velocity error, joint_4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xi[5]" valueReference="28" description="integral of the velocity error, joint_5" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xi[6]" valueReference="29" description="integral of the velocity error, joint_6" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="kp[1]" valueReference="30" description="proportional velocity gain kp (&gt; 0), joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="1161.4803090194055" />
    </ScalarVariable>
    <ScalarVariable name="kp[2]" valueReference="31" description="proportional velocity gain kp (&gt; 0), joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="1355.0766766422405" />
    </ScalarVariable>
    <ScalarVariable name="kp[3]" valueReference="32" description="proportional velocity gain kp (&gt; 0), joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="264.6088334484807" />
    </ScalarVariable>
    <ScalarVariable name="kp[4]" valueReference="33" description="proportional velocity gain kp (&gt; 0), joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="54.12634799150426" />
    </ScalarVariable>
    <ScalarVariable name="kp[5]" valueReference="34" description="proportional velocity gain kp (&gt; 0), joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="48.19120797442771" />
    </ScalarVariable>
    <ScalarVariable name="kp[6]" valueReference="35" description="proportional velocity gain kp (&gt; 0), joint_6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="54.45717321367662" />
    </ScalarVariable>
    <ScalarVariable name="ki[1]" valueReference="36" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="329294.06565792864" />
    </ScalarVariable>
    <ScalarVariable name="ki[2]" valueReference="37" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="386111.3561845255" />
    </ScalarVariable>
    <ScalarVariable name="ki[3]" valueReference="38" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="76914.77948208756" />
    </ScalarVariable>
    <ScalarVariable name="ki[4]" valueReference="39" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="15445.508949869987" />
    </ScalarVariable>
    <ScalarVariable name="ki[5]" valueReference="40" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="13795.033709425634" />
    </ScalarVariable>
    <ScalarVariable name="ki[6]" valueReference="41" description="integral velocity gain ki (&gt;= 0); alpha = ki / kp, joint_6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="15399.624714470985" />
    </ScalarVariable>
    <ScalarVariable name="gamma[1]" valueReference="42" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gamma[2]" valueReference="43" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gamma[3]" valueReference="44" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gamma[4]" valueReference="45" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gamma[5]" valueReference="46" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="gamma[6]" valueReference="47" description="high-gain part gamma (&gt;= 0), added to kp and alpha kp, joint_6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xi0[1]" valueReference="48" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xi0[2]" valueReference="49" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.00008562487625425696" />
    </ScalarVariable>
    <ScalarVariable name="xi0[3]" valueReference="50" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.00010243496116763554" />
    </ScalarVariable>
    <ScalarVariable name="xi0[4]" valueReference="51" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.00000022606216267085812" />
    </ScalarVariable>
    <ScalarVariable name="xi0[5]" valueReference="52" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.00000047440266953036434" />
    </ScalarVariable>
    <ScalarVariable name="xi0[6]" valueReference="53" description="initial integral state (g(q0) / Ki holds the arm against gravity), joint_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.0000000000000000000004505885067047621" />
    </ScalarVariable>
    <ScalarVariable name="limit_torque" valueReference="0" description="clip tau to +-tau_max with anti-windup" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="54" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="100" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="55" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="200" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="56" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="100" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="57" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="58" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25" />
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="59" description="drive torque (force) limit, &gt; 0 (from the drive train or the URDF effort; INF: none), joint_6" causality="parameter" variability="tunable" initial="exact">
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
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" />
      <Unknown index="14" />
      <Unknown index="15" />
      <Unknown index="16" />
      <Unknown index="17" />
      <Unknown index="18" />
      <Unknown index="19" />
      <Unknown index="20" />
      <Unknown index="21" />
      <Unknown index="22" />
      <Unknown index="23" />
      <Unknown index="24" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
