<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="puma560_Rmrc" guid="{e95a321d-bd91-d9fe-85a2-a9cb65841c66}" description="Resolved motion rate controller: vd = J(q)^+ (xd_dot + K (xd - x)) + (I - J^+ J) k0 (q_rest - q) for robot &apos;puma560&apos; (6 DoF, chain base_link -&gt; tool0, task pose)" generationTool="robofmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="puma560_Rmrc" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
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
    <ScalarVariable name="q[1]" valueReference="0" description="joint position, joint_1" causality="input" variability="continuous">
      <Real unit="rad" start="-0.595593607243065" />
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="joint position, joint_2" causality="input" variability="continuous">
      <Real unit="rad" start="0.8009122011929536" />
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="joint position, joint_3" causality="input" variability="continuous">
      <Real unit="rad" start="-2.794509497221193" />
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="joint position, joint_4" causality="input" variability="continuous">
      <Real unit="rad" start="-0.1731081666263763" />
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="joint position, joint_5" causality="input" variability="continuous">
      <Real unit="rad" start="-0.9055780476538573" />
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="joint position, joint_6" causality="input" variability="continuous">
      <Real unit="rad" start="-0.24470199309663604" />
    </ScalarVariable>
    <ScalarVariable name="xd[1]" valueReference="6" description="desired task coordinates, x" causality="input" variability="continuous">
      <Real unit="m" start="0.48370586910804847" />
    </ScalarVariable>
    <ScalarVariable name="xd[2]" valueReference="7" description="desired task coordinates, y" causality="input" variability="continuous">
      <Real unit="m" start="-0.5090615568123571" />
    </ScalarVariable>
    <ScalarVariable name="xd[3]" valueReference="8" description="desired task coordinates, z" causality="input" variability="continuous">
      <Real unit="m" start="0.11434159349404605" />
    </ScalarVariable>
    <ScalarVariable name="xd[4]" valueReference="9" description="desired task coordinates, roll" causality="input" variability="continuous">
      <Real unit="rad" start="-2.927718379884137" />
    </ScalarVariable>
    <ScalarVariable name="xd[5]" valueReference="10" description="desired task coordinates, pitch" causality="input" variability="continuous">
      <Real unit="rad" start="0.18778361256665607" />
    </ScalarVariable>
    <ScalarVariable name="xd[6]" valueReference="11" description="desired task coordinates, yaw" causality="input" variability="continuous">
      <Real unit="rad" start="2.901340104639983" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[1]" valueReference="12" description="desired task velocity, x" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[2]" valueReference="13" description="desired task velocity, y" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[3]" valueReference="14" description="desired task velocity, z" causality="input" variability="continuous">
      <Real unit="m/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[4]" valueReference="15" description="desired task velocity, roll" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[5]" valueReference="16" description="desired task velocity, pitch" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[6]" valueReference="17" description="desired task velocity, yaw" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="vd[1]" valueReference="18" description="desired joint velocity, joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="vd[2]" valueReference="19" description="desired joint velocity, joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="vd[3]" valueReference="20" description="desired joint velocity, joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="vd[4]" valueReference="21" description="desired joint velocity, joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="vd[5]" valueReference="22" description="desired joint velocity, joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="vd[6]" valueReference="23" description="desired joint velocity, joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="24" description="task coordinates h(q), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="25" description="task coordinates h(q), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="26" description="task coordinates h(q), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="27" description="task coordinates h(q), roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="28" description="task coordinates h(q), pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="29" description="task coordinates h(q), yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="x_err[1]" valueReference="30" description="task error xd - x (angles wrapped to (-pi, pi]), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x_err[2]" valueReference="31" description="task error xd - x (angles wrapped to (-pi, pi]), y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x_err[3]" valueReference="32" description="task error xd - x (angles wrapped to (-pi, pi]), z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="x_err[4]" valueReference="33" description="task error xd - x (angles wrapped to (-pi, pi]), roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="x_err[5]" valueReference="34" description="task error xd - x (angles wrapped to (-pi, pi]), pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="x_err[6]" valueReference="35" description="task error xd - x (angles wrapped to (-pi, pi]), yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="K[1]" valueReference="36" description="diagonal task gain (&gt; 0), x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="K[2]" valueReference="37" description="diagonal task gain (&gt; 0), y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="K[3]" valueReference="38" description="diagonal task gain (&gt; 0), z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="K[4]" valueReference="39" description="diagonal task gain (&gt; 0), roll" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="K[5]" valueReference="40" description="diagonal task gain (&gt; 0), pitch" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="K[6]" valueReference="41" description="diagonal task gain (&gt; 0), yaw" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="20" />
    </ScalarVariable>
    <ScalarVariable name="k0" valueReference="42" description="null-space gain (&gt;= 0): (I - J^+ J) k0 (q_rest - q) holds a redundant arm near q_rest" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[1]" valueReference="43" description="joint position the null-space term moves towards, joint_1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="-0.595593607243065" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[2]" valueReference="44" description="joint position the null-space term moves towards, joint_2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.8009122011929536" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[3]" valueReference="45" description="joint position the null-space term moves towards, joint_3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="-2.794509497221193" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[4]" valueReference="46" description="joint position the null-space term moves towards, joint_4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="-0.1731081666263763" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[5]" valueReference="47" description="joint position the null-space term moves towards, joint_5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="-0.9055780476538573" />
    </ScalarVariable>
    <ScalarVariable name="q_rest[6]" valueReference="48" description="joint position the null-space term moves towards, joint_6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="-0.24470199309663604" />
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="49" description="damped least squares factor (0 = exact pseudoinverse)" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable name="near_singularity" valueReference="0" description="the last output used a damped inverse" causality="local" variability="discrete" initial="calculated">
      <Boolean />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" />
      <Unknown index="25" dependencies="1 2 3 4 5 6" />
      <Unknown index="26" dependencies="1 2 3 4 5 6" />
      <Unknown index="27" dependencies="1 2 3 4 5 6" />
      <Unknown index="28" dependencies="1 2 3 4 5 6" />
      <Unknown index="29" dependencies="1 2 3 4 5 6" />
      <Unknown index="30" dependencies="1 2 3 4 5 6" />
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19" />
      <Unknown index="20" />
      <Unknown index="21" />
      <Unknown index="22" />
      <Unknown index="23" />
      <Unknown index="24" />
      <Unknown index="25" />
      <Unknown index="26" />
      <Unknown index="27" />
      <Unknown index="28" />
      <Unknown index="29" />
      <Unknown index="30" />
      <Unknown index="31" />
      <Unknown index="32" />
      <Unknown index="33" />
      <Unknown index="34" />
      <Unknown index="35" />
      <Unknown index="36" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
