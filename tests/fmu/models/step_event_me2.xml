<?xml version="1.0" encoding="UTF-8"?>
<!-- An integrator that switches its mode at the n-th completed integrator
     step (a step event), FMI 2.0 model exchange (aidrl test model; the
     equations are in step_event_fmi2.c). -->
<fmiModelDescription fmiVersion="2.0" modelName="@FMU_NAME@" guid="@FMU_GUID@"
    description="dx/dt = u + 1 + mode, mode switching from 0 to 1 at the n-th integrator step (test FMU)"
    generationTool="aidrl tests/fmu" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="@FMU_MODEL_IDENTIFIER@" completedIntegratorStepNotNeeded="false"/>
  <LogCategories>
    <Category name="logEvents" description="state events and event iterations"/>
    <Category name="logStatusError" description="calls that returned fmi2Error"/>
    <Category name="logCalls" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"
        description="added rate">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x" valueReference="1" causality="local" variability="continuous" initial="exact"
        description="the integrated value">
      <Real min="0" nominal="50" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous"
        description="rate of x">
      <Real derivative="2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"
        description="x">
      <Real min="0" nominal="50"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="mode" valueReference="4" causality="output" variability="discrete" initial="calculated"
        description="0 until the step event, then 1">
      <Real min="0" max="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="steps" valueReference="5" causality="output" variability="discrete" initial="calculated"
        description="fmi2CompletedIntegratorStep calls since the start">
      <Real min="0" nominal="50"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="n" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="the integrator step that raises the step event">
      <Real min="1" start="25"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="1" dependenciesKind="dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
