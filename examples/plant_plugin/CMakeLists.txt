# An aidrl plant plugin built outside the aidrl source tree, against the
# installed package's headers alone (no Eigen, toml++ or aidrl library is
# needed to build a plugin):
#
#   cmake -S examples/plant_plugin -B build-tank -DCMAKE_PREFIX_PATH=<aidrl prefix>
#   cmake --build build-tank
#   aidrl train examples/plant_plugin/single_tank.toml --plugin-path build-tank
#
# or installed next to aidrl's own plugins, where `aidrl` finds it with no
# option (a root-owned prefix such as /usr needs sudo for this step):
#
#   cmake --install build-tank
#   aidrl train examples/plant_plugin/single_tank.toml
cmake_minimum_required(VERSION 3.16)
project(single_tank_plugin VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The plugin component: aidrl::sdk (plugin.h and the header-only C++ SDK),
# aidrl_add_plugin() and AIDRL_PLUGIN_DIR, aidrl's own plugin folder.
find_package(aidrl 0.1 REQUIRED COMPONENTS plugin)

# Builds aidrl_single_tank.so, exporting only the entry symbol. INSTALL
# installs it into AIDRL_PLUGIN_DIR; INSTALL DESTINATION <dir> installs it
# elsewhere instead, a folder then named to aidrl with --plugin-path,
# AIDRL_PLUGIN_PATH or the manifest's [plugins] path.
aidrl_add_plugin(single_tank SOURCES single_tank.cpp INSTALL)
target_compile_options(aidrl_single_tank PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
