<?xml version="1.0" encoding="UTF-8"?>
<!-- An integrator that asks to terminate the simulation at t_stop, FMI 2.0
     model exchange (aidrl test model; the equations are in terminate_fmi2.c). -->
<fmiModelDescription fmiVersion="2.0" modelName="@FMU_NAME@" guid="@FMU_GUID@"
    description="dx/dt = u, terminateSimulation at t_stop (test FMU)"
    generationTool="aidrl tests/fmu" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="@FMU_MODEL_IDENTIFIER@"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state events and event iterations"/>
    <Category name="logStatusError" description="calls that returned fmi2Error"/>
    <Category name="logCalls" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous" description="rate">
      <Real min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x" valueReference="1" causality="local" variability="continuous" initial="exact"
        description="the integrated value">
      <Real min="-50" max="50" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous"
        description="rate of x">
      <Real derivative="2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"
        description="x">
      <Real min="-50" max="50"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="t_stop" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="time at which the model asks to terminate">
      <Real unit="s" min="0" start="3.5"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="via_step" valueReference="5" causality="parameter" variability="fixed"
        initial="exact" description="0: ask in fmi2NewDiscreteStates (a time event); 1: in fmi2CompletedIntegratorStep">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="1" dependenciesKind="dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
