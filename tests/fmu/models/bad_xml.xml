<?xml version="1.0" encoding="UTF-8"?>
<!-- bad_xml.fmu: double_tank_cs2.xml cut off in the middle of an element, on purpose. -->
<!-- The double tank as an FMI 2.0 co-simulation FMU (aidrl test model).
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
      <Real unit="V" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x1" valueReference="1" causality="local" variability="continuous" initial="exact"
        description="upper tank level">
      <Real declaredType="Level" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x2" valueReference