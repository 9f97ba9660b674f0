find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests of each plugin's internals live beside each other in tests/<plugin>/.
foreach(dir IN ITEMS double_tank ppo)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(AIDRL_BUILD_CORE)
  include(core_tests.cmake OPTIONAL)
endif()
