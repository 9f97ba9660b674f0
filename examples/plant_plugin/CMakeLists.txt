# An aidrl plant plugin built outside the aidrl source tree, against the
# installed package:
#
#   cmake -S examples/plant_plugin -B build-tank -DCMAKE_PREFIX_PATH=<aidrl prefix>
#   cmake --build build-tank
#   aidrl train examples/plant_plugin/single_tank.toml --plugin-path build-tank
cmake_minimum_required(VERSION 3.16)
project(single_tank_plugin VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# aidrl::sdk (plugin.h and the header-only C++ SDK) and aidrl_add_plugin(),
# which builds aidrl_single_tank.so against it, exporting only the entry
# symbol.
find_package(aidrl 0.1 REQUIRED)

aidrl_add_plugin(single_tank SOURCES single_tank.cpp)
target_compile_options(aidrl_single_tank PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

# To make it available to every manifest, install it next to aidrl's own
# plugins (or keep it in a folder named by AIDRL_PLUGIN_PATH):
#   install(TARGETS aidrl_single_tank LIBRARY DESTINATION "${AIDRL_PLUGIN_DIR}")
