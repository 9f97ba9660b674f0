# The core: a C++17 library that loads plugins and runs the loops. It
# depends on abi/ and on no plugin.
add_library(aidrl_core SHARED
  src/components.cpp
  src/closed_loop.cpp
  src/evaluation.cpp
  src/export/controller_model.cpp src/export/controller_runner.cpp src/export/export_verification.cpp src/export/export_check.cpp src/export/export_name.cpp src/export/c_export.cpp src/export/c_build.cpp src/export/matlab_export.cpp src/export/octave_controller.cpp src/export/onnx_export.cpp src/export/onnx_check.cpp src/export/protobuf_writer.cpp
  src/experiment.cpp src/experiment_grid.cpp src/experiment_spec.cpp src/run_folder.cpp src/worker_pool.cpp
  src/io.cpp
  src/logging.cpp
  src/manifest.cpp
  src/metrics.cpp
  src/params.cpp
  src/plugin_host.cpp
  src/check/check_report.cpp src/check/check_support.cpp src/check/checker.cpp src/check/elf_symbols.cpp src/check/instances.cpp src/check/isolation.cpp src/check/learner_checks.cpp src/check/learner_state_checks.cpp src/check/plant_checks.cpp src/check/prior_checks.cpp src/check/schema_check.cpp src/check/static_checks.cpp
  src/plugin_library.cpp
  src/quote.cpp
  src/report.cpp src/report/aggregate.cpp src/report/controller_runs.cpp src/report/gnuplot_plots.cpp src/report/markdown_page.cpp src/report/run_folders.cpp src/report/summary_files.cpp
  src/run_lock.cpp
  src/safety.cpp
  src/session.cpp src/training_schema.cpp src/tuning_schema.cpp
  src/task.cpp
  src/units.cpp
  src/tracking.cpp
  src/tuning.cpp
  src/trainer.cpp src/training_log.cpp src/checkpoint_file.cpp src/checkpoint_setup.cpp)
add_library(aidrl::core ALIAS aidrl_core)
target_include_directories(aidrl_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aidrl_core PUBLIC aidrl_sdk PRIVATE aidrl_compiled_controller tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_options(aidrl_core PRIVATE ${AIDRL_WARNINGS})
target_compile_definitions(aidrl_core PRIVATE
  AIDRL_BUILD_PLUGIN_DIR="${AIDRL_BUILD_PLUGIN_DIR}"
  AIDRL_BUILD_CORE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_target_properties(aidrl_core PROPERTIES EXPORT_NAME core OUTPUT_NAME aidrl_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN")
install(TARGETS aidrl_core EXPORT aidrlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aidrl/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aidrl)

add_subdirectory(cli)
