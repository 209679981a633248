<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="puma560_Trajectory" guid="{6a850417-369d-da36-0040-7b60a21573cd}" description="Task-space trajectory source (xd, xd_dot, xd_ddot) for robot &apos;puma560&apos; (6 DoF, chain base_link -&gt; tool0, task pose)" generationTool="robofmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="puma560_Trajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1" />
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
    <ScalarVariable name="xd[1]" valueReference="0" description="desired task coordinates, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="xd[2]" valueReference="1" description="desired task coordinates, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="xd[3]" valueReference="2" description="desired task coordinates, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="xd[4]" valueReference="3" description="desired task coordinates, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xd[5]" valueReference="4" description="desired task coordinates, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xd[6]" valueReference="5" description="desired task coordinates, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[1]" valueReference="6" description="desired task velocity, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[2]" valueReference="7" description="desired task velocity, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[3]" valueReference="8" description="desired task velocity, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[4]" valueReference="9" description="desired task velocity, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[5]" valueReference="10" description="desired task velocity, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_dot[6]" valueReference="11" description="desired task velocity, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[1]" valueReference="12" description="desired task acceleration, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[2]" valueReference="13" description="desired task acceleration, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[3]" valueReference="14" description="desired task acceleration, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[4]" valueReference="15" description="desired task acceleration, roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[5]" valueReference="16" description="desired task acceleration, pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable name="xd_ddot[6]" valueReference="17" description="desired task acceleration, yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable name="shape" valueReference="0" description="0 = constant x0, 1 = circle about x0, 2 = quintic move x0 -&gt; x1, 3 = the table exported with the FMU" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" />
    </ScalarVariable>
    <ScalarVariable name="x0[1]" valueReference="18" description="constant pose, circle centre, or start of the move, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.48370586910804847" />
    </ScalarVariable>
    <ScalarVariable name="x0[2]" valueReference="19" description="constant pose, circle centre, or start of the move, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.5090615568123571" />
    </ScalarVariable>
    <ScalarVariable name="x0[3]" valueReference="20" description="constant pose, circle centre, or start of the move, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.11434159349404605" />
    </ScalarVariable>
    <ScalarVariable name="x0[4]" valueReference="21" description="constant pose, circle centre, or start of the move, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-2.927718379884137" />
    </ScalarVariable>
    <ScalarVariable name="x0[5]" valueReference="22" description="constant pose, circle centre, or start of the move, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.18778361256665607" />
    </ScalarVariable>
    <ScalarVariable name="x0[6]" valueReference="23" description="constant pose, circle centre, or start of the move, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="2.901340104639983" />
    </ScalarVariable>
    <ScalarVariable name="x1[1]" valueReference="24" description="end of the quintic move, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.48370586910804847" />
    </ScalarVariable>
    <ScalarVariable name="x1[2]" valueReference="25" description="end of the quintic move, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.5090615568123571" />
    </ScalarVariable>
    <ScalarVariable name="x1[3]" valueReference="26" description="end of the quintic move, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.11434159349404605" />
    </ScalarVariable>
    <ScalarVariable name="x1[4]" valueReference="27" description="end of the quintic move, roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-2.927718379884137" />
    </ScalarVariable>
    <ScalarVariable name="x1[5]" valueReference="28" description="end of the quintic move, pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.18778361256665607" />
    </ScalarVariable>
    <ScalarVariable name="x1[6]" valueReference="29" description="end of the quintic move, yaw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="2.901340104639983" />
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="30" description="circle radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" />
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="31" description="circle period (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="4" />
    </ScalarVariable>
    <ScalarVariable name="ramp" valueReference="32" description="time over which the circle&apos;s radius grows smoothly from 0 (0 = at once)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="4" />
    </ScalarVariable>
    <ScalarVariable name="circle_axis1" valueReference="1" description="first task coordinate of the circle plane (1-based)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" />
    </ScalarVariable>
    <ScalarVariable name="circle_axis2" valueReference="2" description="second task coordinate of the circle plane (1-based)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" />
    </ScalarVariable>
    <ScalarVariable name="t_start" valueReference="33" description="time the motion starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="34" description="duration of the quintic move (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="2" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="" />
      <Unknown index="2" dependencies="" />
      <Unknown index="3" dependencies="" />
      <Unknown index="4" dependencies="" />
      <Unknown index="5" dependencies="" />
      <Unknown index="6" dependencies="" />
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
      <Unknown index="1" />
      <Unknown index="2" />
      <Unknown index="3" />
      <Unknown index="4" />
      <Unknown index="5" />
      <Unknown index="6" />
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
