<?xml version="1.0" encoding="UTF-8"?>
<!-- One tank with a rim, FMI 2.0 model exchange with one state event (aidrl
     test model; the equations and the crossing time are in
     overflow_tank_fmi2.c and tests/fmu/test_fmus.hpp). -->
<fmiModelDescription fmiVersion="2.0" modelName="@FMU_NAME@" guid="@FMU_GUID@"
    description="Tank that overflows at its rim: a state event at h = rim (test FMU)"
    generationTool="aidrl tests/fmu" variableNamingConvention="flat" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="@FMU_MODEL_IDENTIFIER@"/>
  <UnitDefinitions>
    <Unit name="cm"><BaseUnit m="1" factor="0.01"/></Unit>
    <Unit name="cm/s"><BaseUnit m="1" s="-1" factor="0.01"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state events and event iterations"/>
    <Category name="logStatusError" description="calls that returned fmi2Error"/>
    <Category name="logCalls" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="q_in" valueReference="0" causality="input" variability="continuous"
        description="inflow (level rate)">
      <Real unit="cm/s" min="0" max="2" start="0.7"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="h" valueReference="1" causality="local" variability="continuous" initial="exact"
        description="level">
      <Real unit="cm" min="0" nominal="5" start="2"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous"
        description="rate of the level">
      <Real derivative="2" unit="cm/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"
        description="level (= h)">
      <Real unit="cm" min="0" nominal="5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rim" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="level at which the tank overflows">
      <Real unit="cm" min="0" start="8"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="c" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="outflow coefficient (outflow c*sqrt(h)); 0: no outflow">
      <Real min="0" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="overflowing" valueReference="6" causality="local" variability="discrete"
        initial="calculated" description="1 while the tank overflows, else 0">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="1 2" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
