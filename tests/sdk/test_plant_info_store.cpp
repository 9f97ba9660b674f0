// PlantInfoStore owns copies of the names and units it is given, so a plant
// may pass them in any form, braced temporaries included (the host reads
// them long after link() returned), and declares its start state or leaves
// it to the host.
#include <aidrl/sdk/plant_info.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <memory>
#include <string>

namespace {

using Store = aidrl::sdk::PlantInfoStore<2, 1, 1>;

/** Links names built at run time from strings that die before the caller
 *  reads the info, as a plant that formats its names would. */
std::unique_ptr<Store> linked_with_temporaries() {
  auto store = std::make_unique<Store>();
  // Longer than the small-string buffer, so each temporary lives on the heap.
  const std::string level = std::string("upper_tank_") + "level";
  store->link(AIDRL_PLANT_FLAG_SIMULATOR, 2.0,
              {{(level + "_1").c_str(), (level + "_2").c_str()},
               {std::string("cm").c_str(), "cm"},
               {(level + "_2").c_str()},
               {"cm"},
               {std::string("pump").c_str()},
               {std::string("V").c_str()}});
  // Reuse the freed heap blocks, as the host's next allocations would.
  std::string reuse[8];
  for (std::string &r : reuse) r.assign(level.size() + 2, 'X');
  return store;
}

}  // namespace

TEST_CASE("PlantInfoStore copies names and units passed as braced temporaries", "[sdk][plant_info]") {
  const std::unique_ptr<Store> store = linked_with_temporaries();
  const aidrl_plant_info &info = store->info;
  CHECK(std::string(info.state_names[0]) == "upper_tank_level_1");
  CHECK(std::string(info.state_names[1]) == "upper_tank_level_2");
  CHECK(std::string(info.state_units[0]) == "cm");
  CHECK(std::string(info.output_names[0]) == "upper_tank_level_2");
  CHECK(std::string(info.output_units[0]) == "cm");
  CHECK(std::string(info.input_names[0]) == "pump");
  CHECK(std::string(info.input_units[0]) == "V");
  CHECK(info.struct_size == sizeof(aidrl_plant_info));
  CHECK(info.struct_size >= AIDRL_PLANT_INFO_SIZE_V1_1);
}

TEST_CASE("PlantInfoStore maps a NULL name to an empty string", "[sdk][plant_info]") {
  Store store;
  const char *const states[2] = {"x1", nullptr};
  store.link(0, 1.0, {states, {"", ""}, {"y"}, {""}, {"u"}, {""}});
  CHECK(std::string(store.info.state_names[1]).empty());
}

TEST_CASE("PlantInfoStore leaves the start state to the host until the plant declares it",
          "[sdk][plant_info]") {
  Store store;
  store.link(AIDRL_PLANT_FLAG_SIMULATOR, 1.0, {{"a", "b"}, {"", ""}, {"b"}, {""}, {"u"}, {""}});
  CHECK(store.info.state_start == nullptr);
  store.set_state_start({20.0, 21.5});
  REQUIRE(store.info.state_start == store.state_start);
  CHECK(store.info.state_start[0] == 20.0);
  CHECK(store.info.state_start[1] == 21.5);
}
