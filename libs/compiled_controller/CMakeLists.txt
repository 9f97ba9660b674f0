# Loading a compiled C export (aidrl export --format c, built with cc
# -shared) and stepping it from C++: the exported_c prior, the tests and
# `aidrl export --verify`. Needs only libc and libdl: no core, no SDK.
add_library(aidrl_compiled_controller STATIC compiled_controller.cpp)
add_library(aidrl::compiled_controller ALIAS aidrl_compiled_controller)
target_include_directories(aidrl_compiled_controller PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(aidrl_compiled_controller PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(aidrl_compiled_controller PROPERTIES ${AIDRL_LIB_PROPERTIES})
target_compile_options(aidrl_compiled_controller PRIVATE ${AIDRL_WARNINGS})
