# Tests of the quadruple-tank plant: the model against the paper and its
# numerics (linked directly), and the plugin through the C ABI.
add_executable(test_quadruple_tank_model test_quadruple_tank_model.cpp linearisation.cpp)
target_link_libraries(test_quadruple_tank_model PRIVATE aidrl::quadruple_tank_model Catch2::Catch2WithMain)
target_compile_options(test_quadruple_tank_model PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_quadruple_tank_model)

if(TARGET aidrl_core)
  add_executable(test_quadruple_tank_abi test_quadruple_tank_abi.cpp)
  target_link_libraries(test_quadruple_tank_abi PRIVATE aidrl_core aidrl::quadruple_tank_model aidrl_test_support
                        Catch2::Catch2WithMain)
  target_compile_definitions(test_quadruple_tank_abi PRIVATE
    AIDRL_QUADRUPLE_TANK_PLUGIN="$<TARGET_FILE:aidrl_quadruple_tank>")
  target_compile_options(test_quadruple_tank_abi PRIVATE ${AIDRL_WARNINGS})
  add_dependencies(test_quadruple_tank_abi aidrl_quadruple_tank)
  catch_discover_tests(test_quadruple_tank_abi)
endif()

# The plugin's dynamic symbol table holds the entry symbol and nothing else.
add_test(NAME quadruple_tank_exports_only_entry
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DPLUGIN=$<TARGET_FILE:aidrl_quadruple_tank>
                 -P "${PROJECT_SOURCE_DIR}/tests/double_tank/check_exports.cmake")
