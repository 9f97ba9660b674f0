# The ONNX writer on models built by hand, checked with the export's own
# script (onnx.checker and its numpy interpreter of the file) against the
# reference runner. Without python3-onnx the tests print "SKIP:" and are
# reported skipped (export/onnx ...).
add_executable(test_onnx_export
  "${CMAKE_CURRENT_SOURCE_DIR}/test_onnx_support.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_onnx_export.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_onnx_faults.cpp")
target_link_libraries(test_onnx_export PRIVATE aidrl_core aidrl_test_support Catch2::Catch2WithMain)
target_compile_options(test_onnx_export PRIVATE ${AIDRL_WARNINGS})
catch_discover_tests(test_onnx_export TEST_PREFIX "export/" PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP: ")
