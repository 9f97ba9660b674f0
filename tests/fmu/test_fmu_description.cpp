// modelDescription.xml as the plugin reads it (FMI 2.0 and 3.0): the
// variables with units through declaredType, the interfaces, the default
// experiment and the ME states; malformed files named with their line;
// the variable selection's suggestions and the ranges' defaults.
#include "test_fmu_support.hpp"

#include "fmu_archive.hpp"
#include "fmu_config.hpp"
#include "fmu_ranges.hpp"
#include "fmu_simulation.hpp"
#include "model_description.hpp"
#include "variable_selection.hpp"

#include <aidrl/sdk/error.hpp>

#include <catch2/catch.hpp>

#include <functional>
#include <string>

using Catch::Matchers::Contains;
using namespace aidrl::fmu;

namespace {

ModelDescription description_of(const std::string &name, aidrl_test::TempDir &cache) {
  return read_model_description(unpack_fmu(fmu_test::fmu(name), cache.path()).folder);
}

std::string error_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const aidrl::sdk::Error &e) {
    return e.what();
  }
  return "(no error)";
}

const char *const kSmallFmi2 = R"(<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="small" guid="{1}">
  <CoSimulation modelIdentifier="small"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="level" valueReference="1" initial="exact"><Real start="3" nominal="4"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="input"><Integer start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
)";

}  // namespace

TEST_CASE("FMI 2.0 co-simulation: variables, units through declaredType, the default step", "[fmu][xml]") {
  aidrl_test::TempDir cache("fmu-cache");
  const ModelDescription md = description_of("double_tank_cs2", cache);
  CHECK(md.fmi_major == 2);
  CHECK(md.model_name == "double_tank_cs2");
  CHECK(md.co_simulation.present);
  CHECK(md.co_simulation.model_identifier == "double_tank_cs2");
  CHECK_FALSE(md.model_exchange.present);
  REQUIRE(md.default_step_size);
  CHECK(*md.default_step_size == 2.0);
  const Variable *x1 = md.find("x1");
  REQUIRE(x1 != nullptr);
  CHECK(x1->value_reference == 1);
  CHECK(x1->causality == "local");
  CHECK(x1->initial == "exact");
  CHECK(x1->declared_type == "Level");
  CHECK(x1->unit == "cm");
  CHECK(x1->min == 0.0);
  CHECK_FALSE(x1->max);
  CHECK(x1->nominal == 5.0);
  CHECK(x1->line > 20);
  const Variable *u = md.find("u");
  REQUIRE(u != nullptr);
  CHECK(u->causality == "input");
  CHECK(u->max == 10.0);
  CHECK(md.find("nothing") == nullptr);
}

TEST_CASE("FMI 2.0 model exchange: the continuous states behind Derivatives", "[fmu][xml]") {
  aidrl_test::TempDir cache("fmu-cache");
  const ModelDescription me = description_of("double_tank_me2", cache);
  CHECK(me.model_exchange.present);
  REQUIRE(me.continuous_states.size() == 2);
  CHECK(me.variables[me.continuous_states[0]].name == "x1");
  CHECK(me.variables[me.continuous_states[1]].name == "x2");
  const ModelDescription ov = description_of("overflow_tank_me2", cache);
  CHECK(ov.n_event_indicators == 1);
  REQUIRE(ov.continuous_states.size() == 1);
  CHECK(ov.variables[ov.continuous_states[0]].name == "h");
}

TEST_CASE("FMI 3.0 co-simulation: Float64 variables and the instantiation token", "[fmu][xml]") {
  aidrl_test::TempDir cache("fmu-cache");
  const ModelDescription md = description_of("double_tank_cs3", cache);
  CHECK(md.fmi_major == 3);
  CHECK_FALSE(md.token.empty());
  CHECK(md.co_simulation.present);
  const Variable *x2 = md.find("x2");
  REQUIRE(x2 != nullptr);
  CHECK(x2->type == "Float64");
  CHECK(x2->unit == "cm");
  CHECK(x2->min == 0.0);
}

TEST_CASE("malformed descriptions are refused naming the file and the line", "[fmu][xml]") {
  CHECK_THAT(
      error_of([] { parse_model_description("<fmiModelDescription fmiVersion=\"2.0\">\n<Model", "m.xml"); }),
      Contains("m.xml:2: malformed XML"));
  CHECK_THAT(error_of([] { parse_model_description("<fmiModelDescription fmiVersion=\"1.0\"/>", "m.xml"); }),
             Contains("m.xml:1: fmiVersion=\"1.0\" is not supported"));
  CHECK_THAT(error_of([] { parse_model_description("<other/>", "m.xml"); }),
             Contains("not <fmiModelDescription>"));
  std::string bad_number = kSmallFmi2;
  bad_number.replace(bad_number.find("start=\"3\""), 9, "start=\"x\"");
  CHECK_THAT(error_of([&] { parse_model_description(bad_number, "m.xml"); }),
             Contains("m.xml:6: attribute start=\"x\" of <Real> is not a number"));
  std::string no_vr = kSmallFmi2;
  no_vr.replace(no_vr.find("valueReference=\"1\""), 18, "");
  CHECK_THAT(error_of([&] { parse_model_description(no_vr, "m.xml"); }),
             Contains("m.xml:6: <ScalarVariable> has no valueReference attribute"));
}

TEST_CASE("the selection refuses other types and suggests the model's own names", "[fmu][xml]") {
  const ModelDescription md = parse_model_description(kSmallFmi2, "small.xml");
  SelectionText text{"u", "level", "level", ""};
  const Selection s = select_variables(md, text);
  REQUIRE(s.inputs.size() == 1);
  CHECK(s.inputs[0]->name == "u");
  text.inputs = "n";
  CHECK_THAT(error_of([&] { select_variables(md, text); }),
             Contains("inputs: 'n' is of type Integer (small.xml:7)") && Contains("only Real"));
  text.inputs = "u";
  text.states = "levle";
  CHECK_THAT(error_of([&] { select_variables(md, text); }), Contains("did you mean 'level'?"));
  CHECK(did_you_mean("x3", {"x1", "x2", "u"}) == "; did you mean 'x1' or 'x2'?");
  CHECK(did_you_mean("completely_else", {"x1", "x2"}).empty());
  CHECK(split_names(" a[1,2], b ", "inputs") == std::vector<std::string>{"a[1,2]", "b"});
  CHECK_THAT(error_of([] { split_names("a,,b", "inputs"); }), Contains("has an empty name"));
}

TEST_CASE("ranges default from min, max and nominal, and inputs need bounds", "[fmu][xml]") {
  const ModelDescription md = parse_model_description(kSmallFmi2, "small.xml");
  const Selection s = select_variables(md, SelectionText{"u", "level", "level", ""});
  FmuConfig c;
  CHECK_THAT(error_of([&] { resolve_ranges(s, c); }),
             Contains("input 'u' has no min in modelDescription.xml; give input_min in [plant]"));
  c.input_min = std::vector<double>{0.0};
  c.input_max = std::vector<double>{2.0};
  const PlantRanges r = resolve_ranges(s, c);
  CHECK(r.input_safe[0] == 1.0);  // its start, inside the range
  CHECK(r.state_min[0] == 0.0);   // no min: 0
  CHECK(r.state_max[0] == 8.0);   // 0 + 2*nominal
  CHECK(r.state_start[0] == 3.0);
  c.input_min = std::vector<double>{1.5};
  CHECK(resolve_ranges(s, c).input_safe[0] == 1.5);  // start outside: input_min
}

TEST_CASE("the interface and the sample time follow the description, or say why not", "[fmu][xml]") {
  const char *const me3 = R"(<fmiModelDescription fmiVersion="3.0" modelName="m3" instantiationToken="{t}">
  <ModelExchange modelIdentifier="m3"/>
  <ModelVariables><Float64 name="u" valueReference="0" causality="input"/></ModelVariables>
</fmiModelDescription>)";
  const ModelDescription md = parse_model_description(me3, "m3.xml");
  FmuConfig c;
  c.interface = "auto";
  CHECK(use_model_exchange(c, md));  // auto: the only interface there is
  c.interface = "co_simulation";
  CHECK_THAT(error_of([&] { use_model_exchange(c, md); }), Contains("offers model exchange only"));
  SimulationSetup setup;
  setup.md = &md;
  setup.model_exchange = true;
  CHECK_THAT(error_of([&] { open_simulation(setup); }), Contains("FMI 3.0 model exchange is not supported"));
  CHECK_THAT(error_of([&] { sample_time_of(c, md); }),
             Contains("no DefaultExperiment stepSize; set sample_time (s) in [plant]"));
  c.sample_time = 0.5;
  CHECK(sample_time_of(c, md) == 0.5);
}
