<?xml version="1.0" encoding="UTF-8"?>
<!-- The double tank as an FMI 3.0 co-simulation FMU (aidrl test model).
     Filled in by aidrl_add_test_fmu: @FMU_NAME@ is the fixture's name,
     @FMU_MODEL_IDENTIFIER@ its library, @FMU_GUID@ the token compiled in. -->
<fmiModelDescription fmiVersion="3.0" modelName="@FMU_NAME@" instantiationToken="@FMU_GUID@"
    description="Cascaded double tank of aidrl's canonical task (test FMU)"
    generationTool="aidrl tests/fmu" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="@FMU_MODEL_IDENTIFIER@" canHandleVariableCommunicationStepSize="true"
      hasEventMode="false" providesIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="cm"><BaseUnit m="1" factor="0.01"/></Unit>
    <Unit name="cm/s2"><BaseUnit m="1" s="-2" factor="0.01"/></Unit>
    <Unit name="cm/(V.s)"><BaseUnit kg="-1" m="-1" s="2" A="1" factor="0.01"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Level" quantity="Length" unit="cm" min="0" nominal="5"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="calls that returned fmi3Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="u" valueReference="1" causality="input" variability="continuous" description="pump voltage"
        unit="V" min="0" max="10" start="0"/>
    <Float64 name="x1" valueReference="2" causality="local" variability="continuous" initial="exact"
        description="upper tank level" declaredType="Level" start="0"/>
    <Float64 name="x2" valueReference="3" causality="local" variability="continuous" initial="exact"
        description="lower tank level" declaredType="Level" start="0"/>
    <Float64 name="y" valueReference="4" causality="output" variability="continuous" initial="calculated"
        description="lower tank level (= x2)" declaredType="Level"/>
    <Float64 name="c1" valueReference="5" causality="parameter" variability="fixed" initial="exact"
        description="outlet area over cross-section, upper tank" min="0" max="1" start="0.0019"/>
    <Float64 name="c2" valueReference="6" causality="parameter" variability="fixed" initial="exact"
        description="outlet area over cross-section, lower tank" min="0" max="1" start="0.0019"/>
    <Float64 name="g" valueReference="7" causality="parameter" variability="fixed" initial="exact"
        description="gravitational acceleration" unit="cm/s2" min="0" start="981"/>
    <Float64 name="k" valueReference="8" causality="parameter" variability="fixed" initial="exact"
        description="pump constant over cross-section" unit="cm/(V.s)" min="0" start="0.12"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4"/>
    <InitialUnknown valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
