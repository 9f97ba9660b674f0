<?xml version="1.0" encoding="UTF-8"?>
<!-- The double tank as an FMI 2.0 co-simulation FMU whose input u has no
     min or max: the manifest must give input_min / input_max (aidrl test
     model, the binary of double_tank_cs2).
     Filled in by aidrl_add_test_fmu: @FMU_NAME@ is the fixture's name,
     @FMU_MODEL_IDENTIFIER@ its library, @FMU_GUID@ the GUID compiled in. -->
<fmiModelDescription fmiVersion="2.0" modelName="@FMU_NAME@" guid="@FMU_GUID@"
    description="Cascaded double tank of aidrl's canonical task (test FMU)"
    generationTool="aidrl tests/fmu" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="@FMU_MODEL_IDENTIFIER@" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="cm"><BaseUnit m="1" factor="0.01"/></Unit>
    <Unit name="cm/s2"><BaseUnit m="1" s="-2" factor="0.01"/></Unit>
    <Unit name="cm/(V.s)"><BaseUnit kg="-1" m="-1" s="2" A="1" factor="0.01"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Level"><Real quantity="Length" unit="cm" min="0" nominal="5"/></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state events and event iterations"/>
    <Category name="logStatusError" description="calls that returned fmi2Error"/>
    <Category name="logCalls" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="2"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous" description="pump voltage">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x1" valueReference="1" causality="local" variability="continuous" initial="exact"
        description="upper tank level">
      <Real declaredType="Level" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x2" valueReference="2" causality="local" variability="continuous" initial="exact"
        description="lower tank level">
      <Real declaredType="Level" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y" valueReference="3" causality="output" variability="continuous" initial="calculated"
        description="lower tank level (= x2)">
      <Real declaredType="Level"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="c1" valueReference="4" causality="parameter" variability="fixed" initial="exact"
        description="outlet area over cross-section, upper tank">
      <Real min="0" max="1" start="0.0019"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="c2" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="outlet area over cross-section, lower tank">
      <Real min="0" max="1" start="0.0019"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="g" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="gravitational acceleration">
      <Real unit="cm/s2" min="0" start="981"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="k" valueReference="7" causality="parameter" variability="fixed" initial="exact"
        description="pump constant over cross-section">
      <Real unit="cm/(V.s)" min="0" start="0.12"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
