# The `aidrl` command-line program.
add_executable(aidrl
  main.cpp
  arguments.cpp
  commands_check.cpp
  commands_eval_set.cpp
  commands_info.cpp
  commands_experiment.cpp
  commands_export.cpp
  commands_report.cpp
  commands_run.cpp
  commands_tune.cpp
  output.cpp
  progress.cpp)
target_link_libraries(aidrl PRIVATE aidrl_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(aidrl PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(aidrl PRIVATE AIDRL_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(aidrl PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS aidrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
