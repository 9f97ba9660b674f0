<?xml version="1.0" encoding="UTF-8"?>
<!-- An integrator whose rate switches at a time event t_e, FMI 2.0 model
     exchange (aidrl test model; the equations are in time_event_fmi2.c).
     Also the description of endless_events_me2 and stale_time_event_me2,
     the same model with a broken event iteration. -->
<fmiModelDescription fmiVersion="2.0" modelName="@FMU_NAME@" guid="@FMU_GUID@"
    description="dx/dt = u + a, a switching from 1 to -1 at the time event t_e (test FMU)"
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
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"
        description="added rate">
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
    <ScalarVariable name="a" valueReference="4" causality="output" variability="discrete" initial="calculated"
        description="the switched rate: 1 before t_e, -1 from t_e on">
      <Real min="-1" max="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="t_e" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="time of the switch">
      <Real unit="s" min="0" start="3.3"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="1" dependenciesKind="dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
