# The layering of the source tree, checked from its #include lines and CMake
# files (check_layering.cmake says which layer may use which), and a self-test
# on a miniature tree that breaks every rule once.
add_test(NAME layout/the_source_tree_keeps_its_layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
add_test(NAME layout/the_layering_check_reports_every_break
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake
                 -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_selftest.cmake)

# The host is plant-neutral: no double-tank name, unit or set point in the
# text core/ and capi/ show users (check_plant_neutral.cmake says where it
# looks), and a self-test on a miniature tree with a hit of each kind.
add_test(NAME layout/the_host_names_no_particular_plant
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plant_neutral.cmake)
add_test(NAME layout/the_plant_neutral_check_reports_every_hit
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_plant_neutral.cmake
                 -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/neutral_bad_tree
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plant_neutral_selftest.cmake)

# No Catch2 test case name holds a ';', which CTest would split, leaving
# the test registered under a name that runs nothing (check_test_names.sh),
# and a self-test on a file with both forms of such a name.
add_test(NAME layout/no_test_name_holds_a_semicolon
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh ${PROJECT_SOURCE_DIR}/tests)
add_test(NAME layout/the_test_name_check_finds_both_forms
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh --expect 2
                 ${CMAKE_CURRENT_SOURCE_DIR}/names_bad_tree)
